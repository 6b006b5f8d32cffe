//! `cable.model = "coupled"`: the scenario's ride on the two-way coupled lumped cable
//! (physics.md §18). The conductor is the elastic cable of `loaded` (same span, supports and
//! unloaded mid-span sag as the rigid path, §13) as a lumped-mass chain of `cable.segments`
//! segments with mass-proportional damping α = 2ζω₁ on its first unloaded mode
//! (ζ = `cable.damping_ratio`); the robot rides it as [`LumpedCable::coupled_ride`].
//!
//! **Travel.** The command moves the robot by arc length along the rigid path; on the coupled
//! cable it moves by material coordinate, scaled by L₀/S (unstretched over rigid arc length:
//! 1 − 6e-4 … 1 for the presets), so the ride starts and ends at the same fraction of the
//! cable. The cable is built in the robot's travel frame (mirrored when it travels toward
//! the left support), so the pivot's x is the robot's forward direction, as in §8.
//!
//! **Segments.** The spread load (§5.3) forces the cable slightly at the rate v/l_r at which
//! it passes nodes (its static deflection varies within a cell at first order), and the
//! harmonics of that rate that fall near the rocking frequency pollute small (shaped)
//! residuals: on the thesis ride on the rod the ZV residual reads 0.0026–0.0038° at 50–400
//! segments (v/l_r = 0.05–0.44 Hz) and 0.00188 / 0.00186° at 600 / 800 (0.66 / 0.88 Hz).
//! Unless `cable.segments` is given, the cable therefore gets
//! N = ⌈[`NODE_PASSING_RATIO`] f_r L₀ / v⌉ segments (v = `command.max_velocity`), at least
//! [`DEFAULT_COUPLED_SEGMENTS`] and at most [`MAX_DEFAULT_COUPLED_SEGMENTS`].
//!
//! **Metrics.** The rocking is no longer conservative on its own after the ride (it trades
//! energy with the cable), so the residual is the largest |δ| over the window of
//! `solver.residual_window_periods` rigid-path periods after the quiet time, at least
//! [`MIN_COUPLED_WINDOW_PERIODS`], sampled every step of [`COUPLED_TIME_STEP`] s and refined by
//! a parabola at each maximum; the peak-to-peak is max − min over the same window. Where two
//! modes share the rocking the residual beats with the period 1/|f₁ − f₂|, and the window must
//! cover it to read the envelope: on ASTER570, 300 m, mid-span (0.47635 / 0.46746 Hz, 112 s)
//! the rigid-path ZV's largest |δ| is 0.0229° over 1.5 periods and 0.0694° over 20 (physics.md
//! §18).

use super::sections::CableSection;
use crate::cable::lumped::{
    CoupledRide, CoupledRideSettings, LoadMotion, LumpedCable, RockingBody,
};
use crate::cable::{Catenary, ElasticCatenary};
use crate::error::{Error, ParameterError, format_approx, format_value};
use crate::ode::Statistics;
use crate::robot::{Direction, Ride, RobotParameters, RunMetrics, TimeSeries};
use cableride_shaping::{AccelerationStep, Command};
use core::f64::consts::PI;

/// Fewest segments of the coupled cable when `cable.segments` is unset.
pub const DEFAULT_COUPLED_SEGMENTS: usize = 100;
/// Most segments of the coupled cable when `cable.segments` is unset.
pub const MAX_DEFAULT_COUPLED_SEGMENTS: usize = 2000;
/// The default segments put the node-passing frequency v/l_r at this multiple of the
/// rigid-path rocking frequency (module docs): the spread load's small periodic forcing at
/// v/l_r and its harmonics then stays above the rocking.
pub const NODE_PASSING_RATIO: f64 = 2.0;
/// Fewest segments of the coupled cable (fewer do not resolve a sagging cable's first modes
/// to a percent).
pub const MIN_COUPLED_SEGMENTS: usize = 8;
/// Most segments of the coupled cable.
pub const MAX_COUPLED_SEGMENTS: usize = 100_000;
/// Time step of the coupled ride, s: the implicit midpoint rule lowers a frequency f by
/// (2π f Δt)²/12 relative, 7.4e-5 at the rocking's 0.47 Hz.
pub const COUPLED_TIME_STEP: f64 = 0.01;
/// Shortest residual window of the coupled ride, rigid-path periods (42 s for Table 7): the
/// rocking beats with the cable modes that share it, and a short window reads the beat's
/// phase, not its envelope (module docs).
pub const MIN_COUPLED_WINDOW_PERIODS: f64 = 20.0;

/// The coupled cable of a resolved scenario.
#[derive(Debug, Clone, PartialEq)]
pub struct CoupledCable {
    /// The lumped cable in the robot's travel frame, with its damping.
    pub cable: LumpedCable,
    /// The robot as the cable carries it (riding l_act).
    pub body: RockingBody,
    /// Material metres per metre of rigid-path travel, L₀/S.
    pub material_per_travel: f64,
    /// `cable.damping_ratio` ζ of the cable's first unloaded mode.
    pub damping_ratio: f64,
    /// The unloaded cable's first frequency f₁, Hz (sets α = 2ζ 2π f₁).
    pub fundamental_frequency_hz: f64,
    /// Segments of the lumped cable (`cable.segments` or the default, module docs).
    pub segments: usize,
    /// Node-passing frequency at `command.max_velocity`, v/l_r, Hz.
    pub node_passing_frequency_hz: f64,
}

/// The coupled cable for `c` on the rigid path `cat`, travelled in `direction`: `elastic` is
/// the conductor's elastic cable on the rigid path's supports and sag (§13).
pub(super) fn resolve_coupled(
    c: &CableSection,
    robot: &RobotParameters,
    cat: &Catenary,
    elastic: ElasticCatenary,
    direction: Direction,
    max_velocity: f64,
) -> Result<CoupledCable, Error> {
    let rocking_hz = robot.natural_frequency_hz(robot.l_act);
    let default_segments =
        (NODE_PASSING_RATIO * rocking_hz * elastic.unstretched_length() / max_velocity).ceil();
    let segments = c.segments.unwrap_or(if default_segments.is_finite() {
        (default_segments as usize).clamp(DEFAULT_COUPLED_SEGMENTS, MAX_DEFAULT_COUPLED_SEGMENTS)
    } else {
        MAX_DEFAULT_COUPLED_SEGMENTS
    });
    if !(MIN_COUPLED_SEGMENTS..=MAX_COUPLED_SEGMENTS).contains(&segments) {
        return Err(ParameterError::new(
            "cable.segments",
            segments as f64,
            "",
            format!("[{MIN_COUPLED_SEGMENTS}, {MAX_COUPLED_SEGMENTS}]"),
        )
        .into());
    }
    let zeta = c.damping_ratio.unwrap_or(0.0);
    if !(zeta.is_finite() && (0.0..1.0).contains(&zeta)) {
        return Err(ParameterError::new("cable.damping_ratio", zeta, "", "[0, 1)").into());
    }
    let elastic = match direction {
        Direction::Forward => elastic,
        Direction::Backward => ElasticCatenary::from_unstretched_length(
            elastic.properties(),
            elastic.span(),
            -elastic.height_difference(),
            elastic.unstretched_length(),
        )?,
    };
    let undamped = LumpedCable::from_elastic(&elastic, segments, 0.0, 0.0)?;
    let unloaded = undamped.static_state(None)?;
    let (modes, _) = undamped.natural_modes(&unloaded, None, 1)?;
    let f1 = modes.first().map_or(f64::NAN, |m| m.frequency_hz);
    let cable = if zeta > 0.0 {
        LumpedCable::from_elastic(&elastic, segments, 2.0 * zeta * 2.0 * PI * f1, 0.0)?
    } else {
        undamped
    };
    Ok(CoupledCable {
        cable,
        body: RockingBody {
            mass: robot.m_t + robot.m_act,
            moment: robot.restoring_moment(robot.l_act),
            inertia: robot.inertia(robot.l_act),
        },
        material_per_travel: elastic.unstretched_length() / cat.length(),
        damping_ratio: zeta,
        fundamental_frequency_hz: f1,
        segments,
        node_passing_frequency_hz: max_velocity * segments as f64 / elastic.unstretched_length(),
    })
}

/// `command` with every acceleration scaled by `k`.
fn scaled(command: &Command, k: f64) -> Result<Command, Error> {
    let steps = command
        .steps()
        .iter()
        .map(|s| AccelerationStep {
            time_s: s.time_s,
            delta_acceleration: k * s.delta_acceleration,
        })
        .collect();
    Command::from_steps(steps).map_err(|e| Error::InvalidValue {
        key: "command".into(),
        value: "the ride command".into(),
        reason: e.to_string(),
    })
}

/// Runs `ride` on the coupled cable: metrics, statistics (steps, Newton iterations as
/// evaluations) and, with `sample_interval`, the series (module docs).
pub(super) fn run_coupled(
    coupled: &CoupledCable,
    ride: &Ride,
    window_periods: f64,
    sample_interval: Option<f64>,
) -> Result<(RunMetrics, Statistics, Option<TimeSeries>), Error> {
    let robot = &ride.robot;
    if !ride.counterweight.steps().is_empty() {
        return Err(Error::InvalidValue {
            key: "counterweight.transition".into(),
            value: "true".into(),
            reason: "the coupled ride holds the counterweight at robot.l_act (set \
                     counterweight.transition and counterweight.lowering to false)"
                .into(),
        });
    }
    if (ride.initial_l_act - robot.l_act).abs() > 1e-12 {
        return Err(ParameterError::new(
            "counterweight.initial_l_act",
            ride.initial_l_act,
            "m",
            format!(
                "robot.l_act = {} m (the coupled ride holds the counterweight there)",
                format_value(robot.l_act)
            ),
        )
        .into());
    }
    let k = coupled.material_per_travel;
    let motion = LoadMotion::Command {
        start: (ride.start * k).clamp(0.0, coupled.cable.params().unstretched_length),
        command: scaled(&ride.command, k)?,
    };
    let omega = robot.natural_angular_frequency(robot.l_act);
    let period = 2.0 * PI / omega;
    let quiet = ride.quiet_time();
    let window = window_periods.max(MIN_COUPLED_WINDOW_PERIODS) * period;
    let settings = CoupledRideSettings {
        max_step: COUPLED_TIME_STEP,
        settle_time: window + (quiet - motion.end_time()).max(0.0),
        rocking_damping: robot.rotational_damping(),
        ..CoupledRideSettings::default()
    };
    let out = coupled
        .cable
        .coupled_ride(&coupled.body, &motion, &settings)
        .map_err(|e| match e {
            Error::Parameter(p) if p.name == "segments" => p.prefixed("cable.").into(),
            other => other,
        })?;
    let end = quiet + window;
    let in_window: Vec<f64> = out
        .time
        .iter()
        .zip(&out.rocking_angle_rad)
        .filter(|(t, _)| **t >= quiet - 1e-12)
        .map(|(_, d)| *d)
        .collect();
    let (lo, hi) = in_window
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), d| {
            (a.min(*d), b.max(*d))
        });
    let residual = out.peak_rocking_between(quiet, end);
    let transient = out.peak_rocking_between(ride.command_start(), ride.command.end_time());
    let all_finite = out.rocking_angle_rad.iter().all(|d| d.is_finite());
    if !(all_finite && residual.is_finite() && transient.is_finite()) {
        return Err(Error::LumpedNonFinite { time_s: end });
    }
    let metrics = RunMetrics {
        command_duration: ride.command_duration(),
        transient_peak: transient,
        residual_amplitude: residual,
        residual_peak_to_peak: hi - lo,
        residual_window_max: residual,
        residual_window_peak_to_peak: hi - lo,
        rotates: out.rocking_angle_rad.iter().any(|d| d.abs() >= PI),
        quiet_time: quiet,
    };
    let statistics = Statistics {
        accepted_steps: (out.time.len() - 1) as u64,
        rejected_steps: 0,
        rhs_evaluations: out.newton_iterations as u64,
        intervals: 1,
    };
    let series = sample_interval
        .map(|dt| series(&out, ride, dt, end))
        .transpose()?;
    Ok((metrics, statistics, series))
}

/// The coupled ride's rows sampled every `dt` seconds up to `end` (linear interpolation
/// between steps; the pivot's acceleration by central differences of its velocity).
fn series(out: &CoupledRide, ride: &Ride, dt: f64, end: f64) -> Result<TimeSeries, Error> {
    let samples = end / dt;
    if samples > crate::robot::MAX_SAMPLES {
        return Err(ParameterError::new(
            "solver.sample_interval",
            dt,
            "s",
            format!(
                "[{}, ∞) s for this {} s ride (at most {:e} samples)",
                format_approx(end / crate::robot::MAX_SAMPLES),
                format_approx(end),
                crate::robot::MAX_SAMPLES
            ),
        )
        .into());
    }
    let rows = out.time.len();
    let acceleration = |k: usize| -> [f64; 2] {
        let (a, b) = (k.saturating_sub(1), (k + 1).min(rows - 1));
        let h = out.time[b] - out.time[a];
        if h <= 0.0 {
            return [0.0; 2];
        }
        let (va, vb) = (out.pivot_velocity[a], out.pivot_velocity[b]);
        [(vb[0] - va[0]) / h, (vb[1] - va[1]) / h]
    };
    let theta_eq = ride.robot.equilibrium_angle(ride.robot.l_act);
    let mut ts = TimeSeries::default();
    let mut k = 0;
    let mut i = 0u64;
    loop {
        let t = i as f64 * dt;
        if t > end + 1e-12 || t > *out.time.last().unwrap_or(&0.0) + 1e-12 {
            break;
        }
        while k + 2 < rows && out.time[k + 1] < t {
            k += 1;
        }
        let (t0, t1) = (out.time[k], out.time[(k + 1).min(rows - 1)]);
        let x = if t1 > t0 {
            ((t - t0) / (t1 - t0)).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let lerp = |a: f64, b: f64| a + x * (b - a);
        let k1 = (k + 1).min(rows - 1);
        let delta = lerp(out.rocking_angle_rad[k], out.rocking_angle_rad[k1]);
        let (a0, a1) = (acceleration(k), acceleration(k1));
        let (s, v, a) = ride.path_state(t);
        ts.time.push(t);
        ts.theta.push(theta_eq + delta);
        ts.theta_deviation.push(delta);
        ts.theta_rate
            .push(lerp(out.rocking_rate_rad_s[k], out.rocking_rate_rad_s[k1]));
        ts.command_acceleration.push(a + 0.0);
        ts.command_velocity.push(v + 0.0);
        ts.pivot_acceleration_x.push(lerp(a0[0], a1[0]) + 0.0);
        ts.pivot_acceleration_y.push(lerp(a0[1], a1[1]) + 0.0);
        ts.l_act.push(ride.robot.l_act);
        ts.travel_position.push(s);
        i += 1;
    }
    Ok(ts)
}
