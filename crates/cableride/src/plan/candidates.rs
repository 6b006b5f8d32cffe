//! The candidate moves computed beside the optimum: what an engineer would try by hand.
//!
//! | name | command |
//! |---|---|
//! | `bcb` | the unshaped bang-coast-bang (rigid-body time-optimal) |
//! | `bcb-tuned` | bang-coast-bang at the highest speed ≤ v_max with a residual zero at the band centre: d/v = m T_c (the two pulses cancel) or v/a = k T_c (each pulse cancels itself), T_c the damped period at the centre (the thesis's Fig. 61–65 valleys) |
//! | `bcb+zv` … `bcb+umzv` | bang-coast-bang shaped by each standard shaper designed at the band centre (EI family with V_tol = 5 %) |
//! | `bcb+si` | shaped by the SI shaper for the band at the start, with V_tol chosen so that the shaped move's guaranteed residual, V_tol × the unshaped worst case, is the tolerance (clamped to [1e-3, 0.5]) |
//!
//! A candidate with negative impulses (UM-ZV) can exceed the limits; it is reported with
//! `within_limits = false` and never counts as the best.

use super::{PlanProblem, PlannedMove, assess};
use crate::error::Error;
use cableride_shaping::{Command, DEFAULT_VTOL, Mode, Shaper, ShaperKind};

/// What a [`PlannedMove`] is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum CandidateKind {
    /// The conic optimum on the time grid.
    Optimum,
    /// Unshaped bang-coast-bang.
    Unshaped,
    /// Unshaped bang-coast-bang at a speed tuned to a residual zero, m/s.
    SpeedTuned {
        /// The tuned speed, m/s.
        speed_m_per_s: f64,
    },
    /// Bang-coast-bang shaped by a standard shaper at the band centre.
    Shaped(ShaperKind),
    /// Bang-coast-bang shaped by the SI shaper for the band.
    Si {
        /// The V_tol the SI shaper was designed for.
        v_tol: f64,
    },
}

/// All candidates of `problem` (tolerance `tolerance_rad`, rad), in the order of the module
/// table. A shaper that cannot be designed for these inputs is left out (the SI shaper for a
/// zero-width band is the ZV shaper, so it is left out there).
///
/// # Errors
/// [`Error::Parameter`] for invalid limits.
pub fn candidates(
    problem: &PlanProblem<'_>,
    tolerance_rad: f64,
) -> Result<Vec<PlannedMove>, Error> {
    let l = problem.limits;
    l.validate()?;
    let zeta = problem.plant.damping;
    let (lo, hi) = problem.band.band_hz(0.0);
    let centre = 0.5 * (lo + hi);
    let bcb = Command::bang_coast_bang(l.distance, l.max_velocity, l.max_acceleration)?;
    let mut out = Vec::new();
    out.push(assess(
        problem,
        "bcb".into(),
        CandidateKind::Unshaped,
        bcb.clone(),
        tolerance_rad,
    ));
    let mode = Mode::new(centre, zeta)?;
    if let Some((speed, command)) = tuned(&l, mode.damped_period()) {
        out.push(assess(
            problem,
            "bcb-tuned".into(),
            CandidateKind::SpeedTuned {
                speed_m_per_s: speed,
            },
            command,
            tolerance_rad,
        ));
    }
    for kind in ShaperKind::ALL {
        if let Ok(shaper) = Shaper::design(kind, mode, DEFAULT_VTOL) {
            out.push(assess(
                problem,
                format!("bcb+{}", kind.name()),
                CandidateKind::Shaped(kind),
                bcb.shaped(&shaper),
                tolerance_rad,
            ));
        }
    }
    if hi > lo {
        let unshaped_worst = out[0].worst_residual_rad;
        let v_tol = if unshaped_worst > 0.0 {
            (tolerance_rad / unshaped_worst).clamp(1e-3, 0.5)
        } else {
            DEFAULT_VTOL
        };
        if let Ok(si) = Shaper::si(lo, hi, zeta, v_tol) {
            out.push(assess(
                problem,
                "bcb+si".into(),
                CandidateKind::Si { v_tol },
                bcb.shaped(&si),
                tolerance_rad,
            ));
        }
    }
    Ok(out)
}

/// The fastest bang-coast-bang with speed v ≤ v_max and a residual zero at period `period`
/// (s): either the coast cancels the pulses (d/v = m T, the smallest integer m ≥ d/(v_max T),
/// trapezoid only: v² ≤ a d) or each pulse cancels itself (v/a = k T, the largest k ≥ 1 with
/// k a T ≤ v_max and v² ≤ a d). `None` if neither family has a member.
fn tuned(l: &super::MoveLimits, period: f64) -> Option<(f64, Command)> {
    let (d, v_max, a) = (l.distance, l.max_velocity, l.max_acceleration);
    let mut best: Option<(f64, f64)> = None;
    let mut consider = |v: f64| {
        if v > 0.0 && v <= v_max * (1.0 + 1e-12) && v * v <= a * d {
            let duration = d / v + v / a;
            if best.is_none_or(|(_, t)| duration < t) {
                best = Some((v.min(v_max), duration));
            }
        }
    };
    let m = (d / (v_max * period)).ceil().max(1.0);
    // The smallest m may give a triangle (v² > a d): step up until a trapezoid.
    for extra in 0..64 {
        let v = d / ((m + f64::from(extra)) * period);
        if v * v <= a * d {
            consider(v);
            break;
        }
    }
    let k = (v_max / (a * period)).floor();
    if k >= 1.0 {
        consider(k * a * period);
    }
    let (v, _) = best?;
    Command::bang_coast_bang(d, v, a).ok().map(|c| (v, c))
}
