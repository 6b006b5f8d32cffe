//! The Table 7 study (docs/planning.md): the optimum against the best candidate over a grid
//! of distances and band widths for the scenario defaults (the thesis's Table 7 robot and
//! cable, 0.3 m/s, 1 m/s², ending at the far support), each checked on the nonlinear ride.

use super::verify::{PlanRequest, plan_for_scenario};
use super::{ConstantBand, MoveLimits, OptimumSource, PlanOptions, ResidualTolerance};
use crate::error::Error;
use crate::scenario::Scenario;
use rayon::prelude::*;

/// One row of the study.
#[derive(Debug, Clone, PartialEq)]
pub struct StudyRow {
    /// Distance, m.
    pub distance_m: f64,
    /// Band half-width relative to the robot's frequency (0.1 for ±10 %).
    pub half_width: f64,
    /// Duration of the optimum, s.
    pub optimum_duration_s: f64,
    /// Its worst linear residual over the band, rad.
    pub optimum_linear_rad: f64,
    /// Its nonlinear residual at the band centre, rad.
    pub optimum_nonlinear_rad: f64,
    /// Whether the optimum is a candidate (named) rather than the grid solution.
    pub optimum_from_candidate: Option<String>,
    /// The best candidate (name, duration s, worst linear residual rad, nonlinear rad).
    pub best_candidate: Option<(String, f64, f64, f64)>,
    /// Rigid-body lower bound, s.
    pub lower_bound_s: f64,
}

/// Plans every (distance, half-width) pair for `base` (a scenario whose `command.distance`
/// is replaced by each distance), band = the robot's frequency × (1 ± half-width), damping the
/// robot's, in parallel.
///
/// # Errors
/// The first point's error.
pub fn study(
    base: &Scenario,
    distances: &[f64],
    half_widths: &[f64],
    tolerance: ResidualTolerance,
    options: PlanOptions,
) -> Result<Vec<StudyRow>, Error> {
    let points: Vec<(f64, f64)> = distances
        .iter()
        .flat_map(|&d| half_widths.iter().map(move |&w| (d, w)))
        .collect();
    points
        .par_iter()
        .map(|&(d, w)| {
            let mut scenario = base.clone();
            scenario.set_number("command.distance", d)?;
            let resolved = scenario.resolve()?;
            let robot = resolved.robot;
            let f = robot.natural_frequency_hz(robot.l_act);
            let band = ConstantBand::relative(f, w)?;
            let sc = &resolved.filled.command;
            let request = PlanRequest {
                limits: MoveLimits {
                    distance: d,
                    max_velocity: sc.max_velocity,
                    max_acceleration: sc.max_acceleration,
                    max_jerk: None,
                },
                band: &band,
                damping: robot.damping_ratio,
                tolerance,
                options,
                verify: true,
            };
            let p = plan_for_scenario(&resolved, &request)?;
            let nl = |c: Option<&super::NonlinearCheck>| c.map_or(f64::NAN, |c| c.residual_rad);
            let best = p
                .plan
                .candidates
                .iter()
                .zip(&p.candidate_checks)
                .filter(|(c, _)| c.within_limits && c.meets_tolerance)
                .min_by(|a, b| a.0.duration_s.total_cmp(&b.0.duration_s))
                .map(|(c, chk)| {
                    (
                        c.name.clone(),
                        c.duration_s,
                        c.worst_residual_rad,
                        nl(chk.as_ref()),
                    )
                });
            Ok(StudyRow {
                distance_m: d,
                half_width: w,
                optimum_duration_s: p.plan.optimum.duration_s,
                optimum_linear_rad: p.plan.optimum.worst_residual_rad,
                optimum_nonlinear_rad: nl(p.optimum_check.as_ref()),
                optimum_from_candidate: match &p.plan.source {
                    OptimumSource::Candidate { name, .. } => Some(name.clone()),
                    OptimumSource::Grid { .. } => None,
                },
                best_candidate: best,
                lower_bound_s: p.plan.lower_bound_s,
            })
        })
        .collect()
}
