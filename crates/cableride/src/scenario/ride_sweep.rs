//! The rocking-robot ride as a [`crate::sweep`] model: [`RideSweep`] sets scenario keys and
//! runs [`super::simulate`], one [`RideRecord`] per run. It lives with the scenario (which it
//! drives) so that the sweep engine stays generic and knows nothing about scenarios.

use super::{Scenario, ShaperChoice, simulate};
use crate::error::Error;
use crate::sweep::{Cell, SweepModel};

/// One row of a ride sweep: one run (unshaped or shaped) of a scenario, with the summary
/// metrics of `cableride simulate --json`. Angles in rad (the table shows degrees).
#[derive(Debug, Clone, PartialEq)]
pub struct RideRecord {
    /// The run's shaper (`None`: the unshaped command).
    pub shaper: Option<super::ShaperName>,
    /// Linearised natural frequency at the riding l_act, Hz.
    pub natural_frequency_hz: f64,
    /// Duration of the ride command, s.
    pub command_duration: f64,
    /// The shaper's time penalty, s.
    pub time_penalty: f64,
    /// Largest |θ − θ_eq| while the command runs, rad.
    pub transient_peak: f64,
    /// Residual semi-amplitude, rad.
    pub residual_amplitude: f64,
    /// Residual peak-to-peak, rad.
    pub residual_peak_to_peak: f64,
    /// Linearised closed-form residual semi-amplitude, rad.
    pub linear_residual_amplitude: f64,
}

/// The rocking-robot ride ([`crate::scenario`], the module holding it) as a sweep model: one [`RideRecord`] per run
/// (unshaped and/or shaped).
#[derive(Debug, Clone, Copy, Default)]
pub struct RideSweep;

impl SweepModel for RideSweep {
    type Scenario = Scenario;
    type Record = RideRecord;

    fn set(&self, scenario: &mut Self::Scenario, key: &str, value: &str) -> Result<(), Error> {
        scenario.set(key, value)
    }

    fn columns(&self) -> Vec<(String, String)> {
        [
            ("shaper", ""),
            ("natural_frequency_hz", "Hz"),
            ("command_duration_s", "s"),
            ("time_penalty_s", "s"),
            ("transient_peak_deg", "deg"),
            ("residual_amplitude_deg", "deg"),
            ("residual_peak_to_peak_deg", "deg"),
            ("linear_residual_amplitude_deg", "deg"),
        ]
        .into_iter()
        .map(|(n, u)| (n.to_owned(), u.to_owned()))
        .collect()
    }

    fn run(&self, scenario: &Self::Scenario) -> Result<Vec<RideRecord>, Error> {
        let result = simulate(scenario)?;
        Ok(result
            .runs
            .iter()
            .map(|run| {
                let m = &run.metrics;
                RideRecord {
                    shaper: run.shaper,
                    natural_frequency_hz: result.natural_frequency_hz,
                    command_duration: m.command_duration,
                    time_penalty: run.time_penalty,
                    transient_peak: m.transient_peak,
                    residual_amplitude: m.residual_amplitude,
                    residual_peak_to_peak: m.residual_peak_to_peak,
                    linear_residual_amplitude: run.linear_residual_amplitude,
                }
            })
            .collect())
    }

    /// One record per run: the unshaped one (unless a shaper runs without comparison) and
    /// the shaped one (unless `shaper.kind = "none"`), as [`super::ResolvedScenario::simulate`]
    /// runs them. None when the kind is not a valid name (such a point fails).
    fn expected_records(&self, scenario: &Scenario) -> Option<usize> {
        let shaped = !matches!(scenario.shaper.kind().ok()?, ShaperChoice::None);
        Some(usize::from(!shaped || scenario.shaper.compare_unshaped) + usize::from(shaped))
    }

    fn cells(&self, r: &RideRecord) -> Vec<Cell> {
        vec![
            Cell::Text(r.shaper.map_or("none", super::ShaperName::name).to_owned()),
            Cell::Number(r.natural_frequency_hz),
            Cell::Number(r.command_duration),
            Cell::Number(r.time_penalty),
            Cell::Number(r.transient_peak.to_degrees()),
            Cell::Number(r.residual_amplitude.to_degrees()),
            Cell::Number(r.residual_peak_to_peak.to_degrees()),
            Cell::Number(r.linear_residual_amplitude.to_degrees()),
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn expected_records_match_the_runs_simulate_makes() {
        // The reference is the model itself: the count it promises must be the count a run
        // gives, for every combination of shaper kind and comparison.
        for (kind, compare) in [("zv", true), ("zv", false), ("none", true), ("none", false)] {
            let mut s = Scenario::default();
            s.set("solver.method", "linear").unwrap();
            s.set("shaper.kind", kind).unwrap();
            s.set("shaper.compare_unshaped", &compare.to_string())
                .unwrap();
            let runs = RideSweep.run(&s).unwrap().len();
            assert_eq!(
                RideSweep.expected_records(&s),
                Some(runs),
                "{kind} {compare}"
            );
        }
        let mut s = Scenario::default();
        s.shaper.kind = "no-such-shaper".into();
        assert_eq!(RideSweep.expected_records(&s), None);
    }
}

/// The quantity a ride-sweep table column holds, named for a reader, with its unit in
/// parentheses (for plot axes): `residual_amplitude_deg` → `residual semi-amplitude (deg)`.
/// `None` for a column that is not one of [`RideSweep`]'s metrics.
pub fn metric_label(column: &str) -> Option<&'static str> {
    Some(match column {
        "natural_frequency_hz" => "natural frequency f (Hz)",
        "command_duration_s" => "command duration (s)",
        "time_penalty_s" => "shaper time penalty (s)",
        "transient_peak_deg" => "transient peak |θ − θ_eq| (deg)",
        "residual_amplitude_deg" => "residual semi-amplitude (deg)",
        "residual_peak_to_peak_deg" => "residual peak-to-peak (deg)",
        "linear_residual_amplitude_deg" => "linear-model residual semi-amplitude (deg)",
        _ => return None,
    })
}

/// The quantity a numeric scenario key sets, with its unit, for plot axes:
/// `command.max_velocity` → `v_max (m/s)`. `None` for keys without an entry (callers fall
/// back to the key itself).
pub fn key_label(key: &str) -> Option<&'static str> {
    KEY_LABELS
        .iter()
        .find(|(k, _)| *k == key)
        .map(|(_, label)| *label)
}

/// (scenario key, axis label) pairs behind [`key_label`].
pub const KEY_LABELS: &[(&str, &str)] = &[
    ("command.distance", "ride distance (m)"),
    ("command.max_velocity", "v_max (m/s)"),
    ("command.max_acceleration", "a_max (m/s²)"),
    (
        "command.start_arc_length",
        "start arc length from the left support (m)",
    ),
    ("cable.span", "cable span (m)"),
    ("cable.length", "cable arc length (m)"),
    ("cable.sag", "cable sag (m)"),
    ("cable.height_difference", "support height difference (m)"),
    ("cable.slope_deg", "path slope (deg)"),
    ("robot.m_t", "m_t (kg)"),
    ("robot.m_act", "m_act (kg)"),
    ("robot.l_up", "l_up (m)"),
    ("robot.l_low", "l_low (m)"),
    ("robot.l_act", "l_act (m)"),
    ("robot.pulley_inertia", "J_p (kg m²)"),
    ("robot.damping_ratio", "damping ratio ζ"),
    ("robot.gravity", "g (m/s²)"),
    ("shaper.frequency_hz", "shaper design frequency (Hz)"),
    ("shaper.damping", "shaper design damping ratio"),
    ("shaper.v_tol", "V_tol (fraction)"),
    ("counterweight.initial_l_act", "initial l_act (m)"),
    ("counterweight.final_l_act", "final l_act (m)"),
    ("counterweight.max_velocity", "counterweight v_max (m/s)"),
    (
        "counterweight.max_acceleration",
        "counterweight a_max (m/s²)",
    ),
    ("counterweight.lowering_delay", "lowering delay (s)"),
    (
        "counterweight.transition_start_time",
        "transition start (s)",
    ),
];

#[cfg(test)]
mod label_tests {
    use super::*;

    /// Every metric column has a label, and its unit is the one the column declares.
    #[test]
    fn every_metric_column_has_a_label_with_its_unit() {
        for (column, unit) in RideSweep.columns() {
            if column == "shaper" {
                continue;
            }
            let label = metric_label(&column).unwrap_or_else(|| panic!("{column} has no label"));
            assert!(
                label.ends_with(&format!("({unit})")),
                "{column}: {label} vs {unit}"
            );
        }
        assert_eq!(metric_label("shaper"), None);
    }

    /// Every labelled key is a numeric key of the scenario (setting it to 1 parses).
    #[test]
    fn labelled_keys_are_numeric_scenario_keys() {
        for (key, _) in KEY_LABELS {
            let mut s = Scenario::default();
            s.set(key, "0.5").unwrap_or_else(|e| panic!("{key}: {e}"));
        }
        assert_eq!(key_label("command.max_velocity"), Some("v_max (m/s)"));
    }
}
