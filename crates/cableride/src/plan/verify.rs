//! Planning for a scenario's robot and checking every planned command on the nonlinear ride.
//!
//! The gain of the linear model is the library's ([`crate::robot::linear`]): G = cos φ̄ / g
//! with φ̄ the path slope at mid-ride. The nonlinear check rides the command on the
//! scenario's path with the scenario's robot scaled geometrically
//! ([`RobotParameters::scaled_to_frequency`](crate::robot::RobotParameters::scaled_to_frequency))
//! so its rocking frequency is the band centre at the end of the move (where the residual
//! rocks), with the planner's damping; the residual is the energy-based semi-amplitude at
//! the quiet time ([`crate::robot::RunMetrics::residual_amplitude`]).

use super::{
    BandMap, LinearRocking, MoveLimits, Plan, PlanOptions, PlanProblem, ResidualTolerance,
};
use crate::error::{Error, ParameterError};
use crate::robot::simulate_ride;
use crate::scenario::ResolvedScenario;
use cableride_shaping::{AccelerationStep, Command};

/// A planning request for a scenario's robot and path.
#[derive(Clone, Copy)]
pub struct PlanRequest<'a> {
    /// The move (the scenario's placement decides where on the cable it happens).
    pub limits: MoveLimits,
    /// The band.
    pub band: &'a dyn BandMap,
    /// Damping ratio of the planner's model and of the nonlinear check, [0, 1).
    pub damping: f64,
    /// The tolerance.
    pub tolerance: ResidualTolerance,
    /// Numerical settings.
    pub options: PlanOptions,
    /// Run the nonlinear check of every command.
    pub verify: bool,
}

/// The nonlinear check of one command.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NonlinearCheck {
    /// Rocking frequency of the scaled robot, Hz.
    pub frequency_hz: f64,
    /// Residual semi-amplitude after the stop (energy at the quiet time), rad.
    pub residual_rad: f64,
    /// The residual energy exceeds the barrier (the robot flips over).
    pub rotates: bool,
}

/// A plan for a scenario with its nonlinear checks.
#[derive(Debug, Clone, PartialEq)]
pub struct ScenarioPlan {
    /// The plan.
    pub plan: Plan,
    /// Gain G = cos φ̄ / g used, rad per m/s².
    pub gain_rad_per_m_s2: f64,
    /// Nonlinear check of the optimum (`None` without `verify`).
    pub optimum_check: Option<NonlinearCheck>,
    /// Nonlinear checks of the candidates, in the plan's order.
    pub candidate_checks: Vec<Option<NonlinearCheck>>,
}

/// Plans a move for `resolved`'s robot on its path, starting where its placement puts a ride
/// of `request.limits.distance` (the caller sets `command.distance` to that distance before
/// resolving), and checks every command on the nonlinear ride.
///
/// # Errors
/// As [`super::plan`]; the nonlinear ride's errors.
pub fn plan_for_scenario(
    resolved: &ResolvedScenario,
    request: &PlanRequest<'_>,
) -> Result<ScenarioPlan, Error> {
    request.limits.validate()?;
    let gain = scenario_gain(resolved, request.limits.distance);
    let problem = PlanProblem {
        limits: request.limits,
        band: request.band,
        plant: LinearRocking {
            gain_rad_per_m_s2: gain,
            damping: request.damping,
        },
        tolerance: request.tolerance,
        options: request.options,
    };
    let plan = super::plan(&problem)?;
    let (lo, hi) = request.band.band_hz(request.limits.distance);
    let centre = 0.5 * (lo + hi);
    let check = |c: &Command| -> Result<Option<NonlinearCheck>, Error> {
        if request.verify {
            nonlinear_residual(resolved, c, centre, request.damping).map(Some)
        } else {
            Ok(None)
        }
    };
    let optimum_check = check(&plan.optimum.command)?;
    let candidate_checks = plan
        .candidates
        .iter()
        .map(|c| check(&c.command))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(ScenarioPlan {
        plan,
        gain_rad_per_m_s2: gain,
        optimum_check,
        candidate_checks,
    })
}

/// G = cos φ̄ / g for a ride of `distance` m from the scenario's start (φ̄ at mid-ride).
pub fn scenario_gain(resolved: &ResolvedScenario, distance: f64) -> f64 {
    let (cos, _, _) = resolved
        .path
        .slope_and_curvature(resolved.start + 0.5 * distance);
    cos / resolved.robot.gravity
}

/// Rides `command` (from t = 0; delayed by the scenario's start time) on `resolved`'s path
/// with the robot scaled to rock at `frequency_hz` and damping `damping`; the scenario's
/// counterweight moves are scaled with the robot's lengths.
///
/// # Errors
/// [`Error::Parameter`] naming `frequency_hz` or `damping`; the ride's errors.
pub fn nonlinear_residual(
    resolved: &ResolvedScenario,
    command: &Command,
    frequency_hz: f64,
    damping: f64,
) -> Result<NonlinearCheck, Error> {
    if !(damping.is_finite() && (0.0..1.0).contains(&damping)) {
        return Err(ParameterError::new("damping", damping, "", "[0, 1)").into());
    }
    let (robot, lambda) = resolved.robot.scaled_to_frequency(frequency_hz)?;
    let robot = crate::robot::RobotParameters {
        damping_ratio: damping,
        ..robot
    };
    let start = resolved.command.steps().first().map_or(0.0, |s| s.time_s);
    let mut ride = resolved.ride(command.delayed(start)?)?;
    ride.robot = robot;
    ride.initial_l_act *= lambda;
    ride.counterweight = Command::from_steps(
        ride.counterweight
            .steps()
            .iter()
            .map(|s| AccelerationStep {
                time_s: s.time_s,
                delta_acceleration: s.delta_acceleration * lambda,
            })
            .collect(),
    )?;
    let out = simulate_ride(&ride, &resolved.options)?;
    Ok(NonlinearCheck {
        frequency_hz: robot.natural_frequency_hz(robot.l_act),
        residual_rad: out.metrics.residual_amplitude,
        rotates: out.metrics.rotates,
    })
}
