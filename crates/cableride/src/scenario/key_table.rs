//! Every scenario key with its unit, allowed range and meaning: the one source behind
//! `cableride keys` and the generated `docs/scenario.md`. Defaults are not written here: they
//! are read from [`Scenario::default`] itself, so the table cannot drift from the code.

use super::Scenario;

/// One scenario key, documented.
#[derive(Debug, Clone, PartialEq)]
pub struct KeyDoc {
    /// Dotted key, e.g. `command.max_velocity`.
    pub key: &'static str,
    /// Unit (SI; empty for dimensionless values, `text` or `bool` for words and switches).
    pub unit: &'static str,
    /// The default as TOML writes it, or how it is derived when the key is unset.
    pub default: String,
    /// Allowed values or range, as the errors state them.
    pub allowed: &'static str,
    /// One-line meaning.
    pub meaning: &'static str,
}

/// (key, unit, allowed, meaning, default when the key is unset in `Scenario::default()`).
type Row = (
    &'static str,
    &'static str,
    &'static str,
    &'static str,
    Option<&'static str>,
);

const ROWS: &[Row] = &[
    (
        "cable.kind",
        "text",
        "catenary, straight",
        "shape of the path",
        None,
    ),
    (
        "cable.span",
        "m",
        "(0, ∞); two of span, length, sag",
        "horizontal span of a catenary",
        Some("derived (see the completion rule)"),
    ),
    (
        "cable.length",
        "m",
        "(0, ∞); two of span, length, sag",
        "arc length of the cable (straight: its length)",
        Some("274 (Table 7) unless span and sag are given"),
    ),
    (
        "cable.sag",
        "m",
        "(0, ∞); two of span, length, sag",
        "sag (mid-span if level; largest chord distance if inclined)",
        Some("9.7 (Table 7) unless two others are given"),
    ),
    (
        "cable.height_difference",
        "m",
        "finite; 0 unless span is given",
        "height of the right support above the left (catenary)",
        None,
    ),
    (
        "cable.slope_deg",
        "deg",
        "(−90, 90)",
        "slope of a straight path, uphill toward increasing arc length",
        None,
    ),
    (
        "cable.model",
        "text",
        "rigid, loaded, coupled",
        "how the cable carries the robot: the unloaded catenary, the elastic catenary sunk by the robot where it stands, or the lumped-mass cable moving with the rocking robot (two-way dynamics)",
        Some("\"rigid\""),
    ),
    (
        "cable.conductor",
        "text",
        "rod, table4, aster570, drake; loaded, coupled and `cableride modes`",
        "conductor preset of the elastic cable",
        Some("rod (with cable.model = \"loaded\" or \"coupled\", and in `cableride modes`)"),
    ),
    (
        "cable.mass_per_length",
        "kg/m",
        "(0, ∞); loaded, coupled and `cableride modes`",
        "mass per length μ of the elastic cable (replaces the preset's)",
        Some("the conductor's"),
    ),
    (
        "cable.axial_stiffness",
        "N",
        "(0, ∞); loaded, coupled and `cableride modes`",
        "axial stiffness EA of the elastic cable (replaces the preset's)",
        Some("the conductor's"),
    ),
    (
        "cable.segments",
        "",
        "[8, 100000]; coupled and `cableride modes`",
        "segments of the lumped-mass cable of the coupled ride and the coupled modes",
        Some(
            "coupled: ⌈2 f_r L₀ / command.max_velocity⌉ in [100, 2000] (node passing at twice the rocking frequency); `cableride modes`: 100",
        ),
    ),
    (
        "cable.damping_ratio",
        "",
        "[0, 1); coupled only (the coupled modes are undamped)",
        "damping ratio of the coupled ride's lumped-mass cable on its first unloaded mode (mass-proportional damping)",
        Some("0"),
    ),
    (
        "robot.m_t",
        "kg",
        "(0, 1e6]",
        "mass of the pulley units away from the cable",
        None,
    ),
    ("robot.m_act", "kg", "(0, 1e6]", "counterweight mass", None),
    (
        "robot.l_up",
        "m",
        "[0, 1000]",
        "upper link length (to m_t)",
        None,
    ),
    (
        "robot.l_low",
        "m",
        "[0, 1000]",
        "lower link length (counterweight's drop below the pivot)",
        None,
    ),
    (
        "robot.l_act",
        "m",
        "[0, 1000], with a restoring moment",
        "counterweight's rearward offset while riding",
        None,
    ),
    (
        "robot.pulley_inertia",
        "kg m²",
        "[0, 1e9]",
        "pulley and frame inertia about the pivot",
        None,
    ),
    (
        "robot.roll_inertia",
        "kg m²",
        "(0, 1e9], ≥ the centre of mass's own (D cos φ)²/M; `cableride modes` only",
        "roll inertia about the cable axis through the pivot (coupled out-of-plane modes, physics.md §15)",
        Some("derived: the point masses about the cable axis + robot.pulley_inertia"),
    ),
    (
        "robot.damping_ratio",
        "",
        "[0, 1)",
        "rotational damping ratio ζ at the riding configuration",
        None,
    ),
    (
        "robot.gravity",
        "m/s²",
        "(0, 1000]",
        "gravitational acceleration",
        None,
    ),
    (
        "command.distance",
        "m",
        "[1e-6, 1e6]",
        "move distance along the cable",
        None,
    ),
    (
        "command.max_velocity",
        "m/s",
        "(0, ∞)",
        "speed limit of the bang-coast-bang move",
        None,
    ),
    (
        "command.max_acceleration",
        "m/s²",
        "(0, ∞)",
        "acceleration limit of the move",
        None,
    ),
    (
        "command.placement",
        "text",
        "end_at_far_support, start_arc_length, mid_span",
        "where the ride happens on the cable",
        None,
    ),
    (
        "command.start_arc_length",
        "m",
        "on the cable",
        "ride start from the left support (placement = start_arc_length)",
        Some("unset (needed by placement = start_arc_length)"),
    ),
    (
        "command.direction",
        "text",
        "forward, backward",
        "toward the right support (forward) or the left",
        None,
    ),
    (
        "command.start_time",
        "s",
        "[0, ∞)",
        "time the ride command starts",
        None,
    ),
    (
        "counterweight.transition",
        "bool",
        "true, false",
        "simulate the transition phase (initial_l_act → robot.l_act)",
        None,
    ),
    (
        "counterweight.initial_l_act",
        "m",
        "[0, 1000], with a restoring moment",
        "counterweight offset before the transition",
        None,
    ),
    (
        "counterweight.transition_start_time",
        "s",
        "[0, ∞)",
        "start of the transition",
        None,
    ),
    (
        "counterweight.max_velocity",
        "m/s",
        "(0, ∞)",
        "counterweight actuator speed limit",
        None,
    ),
    (
        "counterweight.max_acceleration",
        "m/s²",
        "(0, ∞)",
        "counterweight actuator acceleration limit",
        None,
    ),
    (
        "counterweight.lowering",
        "bool",
        "true, false",
        "simulate the lowering phase (robot.l_act → final_l_act)",
        None,
    ),
    (
        "counterweight.lowering_delay",
        "s",
        "[0, ∞)",
        "pause between the ride command's end and the lowering",
        None,
    ),
    (
        "counterweight.final_l_act",
        "m",
        "[0, 1000], with a restoring moment",
        "counterweight offset after the lowering",
        None,
    ),
    (
        "counterweight.shaped",
        "bool",
        "true, false; needs a standard shaper kind",
        "shape the counterweight moves too (shaped run)",
        None,
    ),
    (
        "shaper.kind",
        "text",
        "none, zv, zvd, zvdd, zvddd, mzv, ei, ei2, ei3, umzv, si, custom",
        "input shaper of the ride command",
        None,
    ),
    (
        "shaper.frequency_hz",
        "Hz",
        "[1e-6, 1e6]; not with si",
        "design frequency",
        Some("the robot's linearised frequency at robot.l_act"),
    ),
    (
        "shaper.damping",
        "",
        "[0, 1)",
        "design damping ratio",
        Some("robot.damping_ratio"),
    ),
    (
        "shaper.v_tol",
        "",
        "(0, 1)",
        "vibration tolerance of the EI family and si",
        None,
    ),
    (
        "shaper.compare_unshaped",
        "bool",
        "true, false",
        "also run the unshaped command",
        None,
    ),
    (
        "shaper.band_hz",
        "Hz",
        "[lo, hi], 0 < lo < hi; si only",
        "frequency band an si shaper covers",
        Some("unset (needed by kind = si)"),
    ),
    (
        "shaper.impulses",
        "s, –",
        "[[t, A], …]: t finite, first 0, non-decreasing; Σ A = 1 ± 1e-9; 1 to 1024; custom only",
        "impulses of a custom shaper",
        Some("unset (custom needs it or from_file)"),
    ),
    (
        "shaper.from_file",
        "path",
        "a `cableride shaper … --json` file; custom only",
        "impulses of a custom shaper from a file (relative to the scenario file)",
        Some("unset (custom needs it or impulses)"),
    ),
    (
        "solver.method",
        "text",
        "dop853, dp54, dp54_fixed, rk4, linear",
        "integration method (linear: the closed form)",
        None,
    ),
    (
        "solver.relative_tolerance",
        "",
        "(0, 1)",
        "relative tolerance of the adaptive methods",
        None,
    ),
    (
        "solver.absolute_tolerance",
        "rad, rad/s",
        "[1e-20, 1]",
        "absolute tolerance of the adaptive methods",
        None,
    ),
    (
        "solver.fixed_step",
        "s",
        "(0, ∞)",
        "step of the fixed-step methods",
        None,
    ),
    (
        "solver.max_steps",
        "",
        "[1, 100000000]",
        "integrator step budget",
        None,
    ),
    (
        "solver.residual_window_periods",
        "periods",
        "[0, ∞)",
        "residual window after the quiet time (0: no window cross-check)",
        None,
    ),
    (
        "solver.sample_interval",
        "s",
        "[0, ∞)",
        "sampling interval of the recorded time series (0: none)",
        None,
    ),
];

/// Every scenario key, in section order, with its default read from [`Scenario::default`].
pub fn scenario_keys() -> Vec<KeyDoc> {
    let defaults = toml::Table::try_from(Scenario::default()).unwrap_or_default();
    ROWS.iter()
        .map(|&(key, unit, allowed, meaning, unset)| {
            let default = match unset {
                Some(text) => text.to_string(),
                None => key
                    .split_once('.')
                    .and_then(|(section, field)| defaults.get(section)?.get(field))
                    .map_or_else(|| "unset".to_string(), toml_value_text),
            };
            KeyDoc {
                key,
                unit,
                default,
                allowed,
                meaning,
            }
        })
        .collect()
}

/// A TOML value as a scenario file writes it (`0.3`, `"zv"`, `true`).
fn toml_value_text(value: &toml::Value) -> String {
    value.to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_key_table_lists_every_scenario_key_once() {
        // Every optional key set, so the TOML form of the scenario holds every field.
        let mut full = Scenario::default();
        full.cable.span = Some(1.0);
        full.cable.length = Some(1.0);
        full.cable.sag = Some(1.0);
        full.cable.model = super::super::CableModel::Loaded;
        full.cable.conductor = Some("rod".into());
        full.cable.mass_per_length = Some(1.0);
        full.cable.axial_stiffness = Some(1.0);
        full.cable.segments = Some(1);
        full.cable.damping_ratio = Some(0.01);
        full.robot.roll_inertia = Some(30.0);
        full.command.start_arc_length = Some(1.0);
        full.shaper.frequency_hz = Some(1.0);
        full.shaper.damping = Some(0.0);
        full.shaper.band_hz = Some([1.0, 2.0]);
        full.shaper.impulses = Some(vec![[0.0, 1.0]]);
        full.shaper.from_file = Some("x.json".into());
        let root = toml::Table::try_from(&full).expect("a scenario serialises");
        let mut fields: Vec<String> = root
            .iter()
            .flat_map(|(section, table)| {
                table
                    .as_table()
                    .into_iter()
                    .flat_map(|t| t.keys())
                    .map(move |field| format!("{section}.{field}"))
            })
            .collect();
        fields.sort();
        let mut listed: Vec<String> = ROWS.iter().map(|row| row.0.to_string()).collect();
        let count = listed.len();
        listed.sort();
        listed.dedup();
        assert_eq!(listed.len(), count, "a key is listed twice");
        assert_eq!(listed, fields);
    }
}
