//! The lumped-mass cable's response to a case's crossing: the reference every moving-load
//! model is compared with (physics.md §5).
//!
//! The load moves along the cable at the case's speed (the horizontal and along-cable speeds
//! differ by cos φ ≥ 0.99 on these spans). The case's damping ratio ζ becomes mass-proportional
//! damping α = 2ζω₁ on the unloaded lumped cable's first mode, so the first mode decays at ζ.
//! The trajectory under the load covers the ride only; the residual semi-amplitude is measured
//! over the settle time after it, at a stated point (the rule of the beam and string models):
//! under the load's final position if the ride ends inside the span, at the node nearest
//! mid-span if it ends at the right support (where the deflection under the load is zero by
//! construction, so a residual measured there would be a trivial 0).

use super::{LoadMotion, LumpedCable, ShapeSnapshot, SimulationSettings};
use crate::cable::case::Case;
use crate::cable::compare::LoadTrajectory;
use crate::cable::irvine::IrvineCable;
use crate::error::Result;
use std::f64::consts::PI;

/// Discretisation and run length of a lumped-mass crossing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CrossingSettings {
    /// Number of cable segments N (≥ 2).
    pub segments: usize,
    /// Largest time step, s (> 0).
    pub max_step: f64,
    /// Free vibration simulated after the ride, s (≥ 0), for the residual amplitude.
    pub settle_time: f64,
    /// Interval between stored cable shapes, s; `None` stores none but the ends.
    pub snapshot_interval: Option<f64>,
}

impl Default for CrossingSettings {
    fn default() -> Self {
        Self {
            segments: 200,
            max_step: 0.02,
            settle_time: 10.0,
            snapshot_interval: None,
        }
    }
}

/// A lumped-mass crossing.
#[derive(Debug, Clone, PartialEq)]
pub struct Crossing {
    /// Deflection under the load over the ride (settling samples dropped).
    pub trajectory: LoadTrajectory,
    /// Residual semi-amplitude after the ride over the settle time, m, at
    /// [`LumpedDetails::residual_reference_x`] (module docs).
    pub residual_amplitude: f64,
    /// The run's own numbers.
    pub details: LumpedDetails,
}

/// Numbers of a lumped-mass crossing.
#[derive(Debug, Clone, PartialEq)]
pub struct LumpedDetails {
    /// The settings the crossing ran with.
    pub settings: CrossingSettings,
    /// Time steps taken (ride and settling).
    pub steps: usize,
    /// Newton iterations over the run.
    pub newton_iterations: usize,
    /// Static deflection under the load at its end point, m.
    pub final_static_deflection: f64,
    /// Fundamental frequency of the unloaded lumped cable, Hz (sets α = 2ζω₁).
    pub fundamental_frequency_hz: f64,
    /// Irvine's λ² of the unloaded cable.
    pub irvine_lambda_squared: f64,
    /// Rest length of one segment, m.
    pub segment_rest_length: f64,
    /// Rate v / l_r at which the load passes nodes, Hz (keep it away from the cable's
    /// frequencies).
    pub node_passing_frequency_hz: f64,
    /// Stored cable shapes (when a snapshot interval was asked for).
    pub snapshots: Vec<ShapeSnapshot>,
    /// Where the residual is measured, m from the left support: the load's final position, or
    /// the node nearest mid-span when the ride ended at the right support.
    pub residual_reference_x: f64,
    /// True if the ride ended at the right support (the residual is then the mid-span
    /// node's).
    pub left_span: bool,
}

/// The lumped-mass cable of `case` with `segments` segments and modal damping α = 2ζω₁ on its
/// first mode (ζ the case's damping ratio); also returns f₁ (Hz) of the unloaded cable.
///
/// # Errors
/// [`crate::Error::Parameter`] or a lumped-mass / elastic-catenary solver error.
pub fn modally_damped_cable(case: &Case, segments: usize) -> Result<(LumpedCable, f64)> {
    let elastic = case.elastic_catenary()?;
    let undamped = LumpedCable::from_elastic(&elastic, segments, 0.0, 0.0)?;
    let unloaded = undamped.static_state(None)?;
    let (modes, _) = undamped.natural_modes(&unloaded, None, 1)?;
    let f1 = modes.first().map_or(f64::NAN, |m| m.frequency_hz);
    let zeta = case.conductor.damping_ratio;
    let cable = if zeta > 0.0 {
        LumpedCable::from_elastic(&elastic, segments, 2.0 * zeta * 2.0 * PI * f1, 0.0)?
    } else {
        undamped
    };
    Ok((cable, f1))
}

/// The lumped-mass cable's response to the case's crossing (module docs).
///
/// # Errors
/// [`crate::Error::Parameter`] naming a bad setting, or a lumped-mass solver error.
pub fn simulate_crossing(case: &Case, settings: &CrossingSettings) -> Result<Crossing> {
    // The work budget first, before the cable (whose statics alone cost segments × Newton
    // iterations) is built: segments × time steps ≤ MAX_NODE_STEPS.
    let steps = (case.load.travel_time() + settings.settle_time) / settings.max_step;
    let segments = settings.segments as f64;
    // (A run over the step limit itself is refused by simulate_moving_mass, naming max_step.)
    let step_limit = SimulationSettings::default().max_steps as f64;
    if steps <= step_limit && steps * segments > super::dynamics::MAX_NODE_STEPS {
        let most = (super::dynamics::MAX_NODE_STEPS / steps).floor().max(2.0);
        return Err(crate::error::ParameterError::new(
            "segments",
            segments,
            "",
            format!(
                "[2, {}] for this crossing of about {} steps (segments × steps ≤ {:e})",
                crate::error::format_value(most),
                crate::error::format_approx(steps),
                super::dynamics::MAX_NODE_STEPS
            ),
        )
        .into());
    }
    let elastic = case.elastic_catenary()?;
    let (cable, f1) = modally_damped_cable(case, settings.segments)?;
    let start = elastic.material_at_x(case.load.start_x);
    let end = elastic.material_at_x(case.load.end_x().min(case.conductor.span));
    let motion = LoadMotion::ConstantSpeed {
        start,
        speed: case.load.speed,
        distance: (end - start).max(0.0),
    };
    let simulation = SimulationSettings {
        max_step: settings.max_step,
        settle_time: settings.settle_time,
        snapshot_interval: settings.snapshot_interval.unwrap_or(f64::INFINITY),
        ..SimulationSettings::default()
    };
    let r = cable.simulate_moving_mass(case.load.mass, &motion, &simulation)?;
    let ride = r
        .time
        .iter()
        .take_while(|t| **t <= r.motion_end_time * (1.0 + 1e-12))
        .count();
    let trajectory = LoadTrajectory {
        time: r.time[..ride].to_vec(),
        load_x: r.load_x[..ride].to_vec(),
        deflection_down: r.deflection_under_load[..ride].to_vec(),
    };
    let left_span = case.load.end_x() >= case.conductor.span * (1.0 - 1e-12);
    let (residual_amplitude, residual_reference_x) = if left_span {
        (
            r.residual_semi_amplitude_midspan(),
            r.final_static_midspan[0],
        )
    } else {
        (
            r.residual_semi_amplitude(),
            r.load_x.last().copied().unwrap_or(f64::NAN),
        )
    };
    Ok(Crossing {
        trajectory,
        residual_amplitude,
        details: LumpedDetails {
            settings: *settings,
            steps: r.time.len() - 1,
            newton_iterations: r.newton_iterations,
            final_static_deflection: r.final_static_deflection,
            fundamental_frequency_hz: f1,
            irvine_lambda_squared: IrvineCable::from_elastic(&elastic).lambda_squared(),
            segment_rest_length: cable.segment_rest_length(),
            node_passing_frequency_hz: case.load.speed / cable.segment_rest_length(),
            snapshots: r.snapshots,
            residual_reference_x,
            left_span,
        },
    })
}
