//! From identified numbers to the model and the shaper: the scenario key that makes the
//! model's linear rocking frequency ([`RobotParameters::natural_frequency_hz`]) equal the
//! identified one (one record: a root; several: weighted least squares), the damping, and the
//! robust shaper ranking for the identified interval with the recommended shaper simulated on
//! the user's ride.

use super::IdentifiedMode;
use crate::error::{Error, ParameterError};
use crate::robot::{RobotParameters, simulate_ride};
use crate::scenario::{ResolvedScenario, Scenario, SolverMethod};
use cableride_shaping::{Candidate, Shaper};

/// One record's identified frequency and the scenario keys that describe its configuration
/// (e.g. `robot.l_act = 0.5` for a counterweight position).
#[derive(Debug, Clone, PartialEq)]
pub struct FrequencyObservation {
    /// Keys set for this record, as (dotted key, value).
    pub settings: Vec<(String, f64)>,
    /// Identified frequency, Hz.
    pub frequency_hz: f64,
    /// Its standard error, Hz (the weight is 1/σ²).
    pub frequency_hz_std: f64,
}

/// The fitted key value and how well each record is reproduced.
#[derive(Debug, Clone, PartialEq)]
pub struct KeyFit {
    /// The key.
    pub key: String,
    /// Its fitted value (the key's unit).
    pub value: f64,
    /// Per record: (model frequency Hz, identified Hz, misfit in standard errors).
    pub misfits: Vec<RecordMisfit>,
}

/// How well one record is reproduced by the fitted key.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RecordMisfit {
    /// The model's linear frequency with the fitted key, Hz.
    pub model_hz: f64,
    /// The identified frequency, Hz.
    pub identified_hz: f64,
    /// (model − identified) / standard error.
    pub sigmas: f64,
}

/// The model's linear rocking frequency (Hz) of `scenario` with `key = value` and a record's
/// settings.
fn model_frequency(
    scenario: &Scenario,
    key: &str,
    value: f64,
    settings: &[(String, f64)],
) -> Result<f64, Error> {
    let mut s = scenario.clone();
    for (k, v) in settings {
        s.set_number(k, *v)?;
    }
    s.set_number(key, value)?;
    let robot: RobotParameters = s.robot;
    robot
        .validate()
        .map_err(|e| Error::Parameter(e.prefixed("robot.")))?;
    Ok(robot.natural_frequency_hz(robot.l_act))
}

/// Fits `key` (a `robot.*` key; `robot.J_p` is taken as `robot.pulley_inertia`) so that the model's linear frequency matches `observations` in
/// weighted least squares (for one observation: exactly, when the key can reach it). Searches
/// the key over [10⁻³, 10³] × its scale (its current value, or 1 if that is 0), plus 0.
///
/// # Errors
/// [`Error::FitKeyNotRobot`] for a key outside `[robot]` (the others do not change the
/// frequency); [`Error::FitKeyNoSolution`] when no value in the searched range is valid;
/// errors of [`Scenario::set_number`] for unknown keys.
pub fn fit_key(
    scenario: &Scenario,
    key: &str,
    observations: &[FrequencyObservation],
) -> Result<KeyFit, Error> {
    // The thesis's name for the pulley inertia.
    let key = if key.eq_ignore_ascii_case("robot.J_p") {
        "robot.pulley_inertia"
    } else {
        key
    };
    if !key.starts_with("robot.") || key == "robot.damping_ratio" {
        return Err(Error::FitKeyNotRobot {
            key: key.to_string(),
        });
    }
    let mut probe = scenario.clone();
    probe.set_number(key, 1.0)?;
    let current = current_value(scenario, key).unwrap_or(1.0);
    let scale = if current == 0.0 { 1.0 } else { current.abs() };
    let cost = |v: f64| -> Option<f64> {
        let mut c = 0.0;
        for o in observations {
            let f = model_frequency(scenario, key, v, &o.settings).ok()?;
            c += ((f - o.frequency_hz) / o.frequency_hz_std).powi(2);
        }
        Some(c)
    };
    const GRID: usize = 240;
    let mut grid: Vec<f64> = vec![0.0];
    grid.extend((0..=GRID).map(|i| scale * 10f64.powf(-3.0 + 6.0 * i as f64 / GRID as f64)));
    let costs: Vec<f64> = grid
        .iter()
        .map(|&v| cost(v).unwrap_or(f64::INFINITY))
        .collect();
    let best = (0..grid.len())
        .filter(|&i| costs[i].is_finite())
        .min_by(|&a, &b| costs[a].total_cmp(&costs[b]))
        .ok_or_else(|| Error::FitKeyNoSolution {
            key: key.to_string(),
        })?;
    // Golden-section refinement between the neighbours of the best grid point.
    let (mut a, mut b) = (
        grid[best.saturating_sub(1)],
        grid[(best + 1).min(grid.len() - 1)],
    );
    let phi = 0.5 * (5f64.sqrt() - 1.0);
    let eval = |v: f64| cost(v).unwrap_or(f64::INFINITY);
    let mut x1 = b - phi * (b - a);
    let mut x2 = a + phi * (b - a);
    let (mut f1, mut f2) = (eval(x1), eval(x2));
    for _ in 0..100 {
        if f1 <= f2 {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - phi * (b - a);
            f1 = eval(x1);
        } else {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + phi * (b - a);
            f2 = eval(x2);
        }
        if (b - a).abs() <= 1e-12 * scale {
            break;
        }
    }
    let mut value = 0.5 * (a + b);
    if eval(value) > costs[best] {
        value = grid[best];
    }
    let misfits = observations
        .iter()
        .map(|o| {
            let f = model_frequency(scenario, key, value, &o.settings)?;
            Ok(RecordMisfit {
                model_hz: f,
                identified_hz: o.frequency_hz,
                sigmas: (f - o.frequency_hz) / o.frequency_hz_std,
            })
        })
        .collect::<Result<Vec<_>, Error>>()?;
    Ok(KeyFit {
        key: key.to_string(),
        value,
        misfits,
    })
}

fn current_value(scenario: &Scenario, key: &str) -> Option<f64> {
    let r = &scenario.robot;
    Some(match key {
        "robot.m_t" => r.m_t,
        "robot.m_act" => r.m_act,
        "robot.l_up" => r.l_up,
        "robot.l_low" => r.l_low,
        "robot.l_act" => r.l_act,
        "robot.pulley_inertia" => r.pulley_inertia,
        "robot.gravity" => r.gravity,
        _ => return None,
    })
}

/// The frequency band a shaper must cover: the mode's 95 % interval widened by `margin`
/// (a fraction: 0.1 widens each side by 10 %), Hz.
///
/// # Errors
/// [`Error::Parameter`] naming `margin` outside [0, 1).
pub fn shaper_band(mode: &IdentifiedMode, margin: f64) -> Result<[f64; 2], Error> {
    if !(margin.is_finite() && (0.0..1.0).contains(&margin)) {
        return Err(ParameterError::new("margin", margin, "", "[0, 1)").into());
    }
    let [lo, hi] = mode.frequency_hz_ci95;
    Ok([lo.max(1e-6) * (1.0 - margin), hi * (1.0 + margin)])
}

/// The robust ranking ([`cableride_shaping::recommend()`]) for the identified mode: its widened
/// interval and its damping (negative estimates taken as 0; the lower end of the damping
/// interval is used, the conservative choice for the residual).
///
/// # Errors
/// As [`shaper_band`] and [`cableride_shaping::recommend()`].
pub fn recommend(mode: &IdentifiedMode, margin: f64, v_tol: f64) -> Result<Vec<Candidate>, Error> {
    let [lo, hi] = shaper_band(mode, margin)?;
    let damping = mode.damping_ratio_ci95[0].clamp(0.0, 0.9);
    Ok(cableride_shaping::recommend(lo, hi, damping, v_tol)?)
}

/// Residual semi-amplitudes (rad) of the scenario's ride unshaped and shaped by `shaper`
/// (the scenario's own shaper is ignored): the integrated model, or the linear closed form
/// when the scenario's solver is `linear`.
///
/// # Errors
/// The ride's errors ([`ResolvedScenario::ride`], [`simulate_ride`]).
pub fn residuals_with_shaper(
    resolved: &ResolvedScenario,
    shaper: &Shaper,
) -> Result<[f64; 2], Error> {
    let unshaped = resolved.ride(resolved.command.clone())?;
    let shaped = resolved.shaped_ride(resolved.command.shaped(shaper))?;
    if resolved.method == SolverMethod::Linear {
        return Ok([
            crate::robot::linear::linear_residual(&unshaped).1,
            crate::robot::linear::linear_residual(&shaped).1,
        ]);
    }
    let u = simulate_ride(&unshaped, &resolved.options)?;
    let s = simulate_ride(&shaped, &resolved.options)?;
    Ok([u.metrics.residual_amplitude, s.metrics.residual_amplitude])
}

#[cfg(test)]
mod tests {
    use super::*;

    /// One record: the fitted J_p reproduces the frequency exactly; the closed form
    /// ω² = g D / (J_p + I₀) gives J_p = g D / ω² − I₀ (independent of the search).
    #[test]
    fn fit_pulley_inertia_matches_closed_form() {
        let s = Scenario::default();
        let r = s.robot;
        let f = 0.40;
        let w = 2.0 * core::f64::consts::PI * f;
        let expected = r.gravity * r.restoring_moment(r.l_act) / (w * w) - r.inertia(r.l_act);
        let obs = [FrequencyObservation {
            settings: vec![],
            frequency_hz: f,
            frequency_hz_std: 1e-3,
        }];
        let fit = fit_key(&s, "robot.pulley_inertia", &obs).unwrap();
        assert!(
            (fit.value - expected).abs() < 1e-6 * expected,
            "{} vs {expected}",
            fit.value
        );
        assert!(fit.misfits[0].sigmas.abs() < 1e-3);
    }

    /// Three counterweight positions generated with J_p = 0.8 kg m²: the least-squares fit
    /// recovers 0.8 and every misfit is ~0.
    #[test]
    fn several_records_fit_one_key() {
        let s = Scenario::default();
        let obs: Vec<FrequencyObservation> = [0.3, 0.5, 0.75]
            .iter()
            .map(|&l| {
                let mut r = s.robot;
                r.pulley_inertia = 0.8;
                r.l_act = l;
                FrequencyObservation {
                    settings: vec![("robot.l_act".into(), l)],
                    frequency_hz: r.natural_frequency_hz(l),
                    frequency_hz_std: 1e-3,
                }
            })
            .collect();
        let fit = fit_key(&s, "robot.pulley_inertia", &obs).unwrap();
        assert!((fit.value - 0.8).abs() < 1e-6, "{}", fit.value);
        assert!(fit.misfits.iter().all(|m| m.sigmas.abs() < 1e-3));
    }

    /// A cable key does not change the rocking frequency: refused by name.
    #[test]
    fn non_robot_key_is_refused() {
        let obs = [FrequencyObservation {
            settings: vec![],
            frequency_hz: 0.4,
            frequency_hz_std: 1e-3,
        }];
        let e = fit_key(&Scenario::default(), "cable.span", &obs).unwrap_err();
        assert!(matches!(e, Error::FitKeyNotRobot { ref key } if key == "cable.span"));
    }
}
