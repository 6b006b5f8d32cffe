//! [`simulate_ride`]: the nonlinear equation of motion integrated piece by piece between
//! the command steps (see the [module docs](super)).

use super::metrics::{Extrema, RunMetrics, RunOutput, TimeSeries};
use super::parameters::RobotParameters;
use super::ride::{Ride, TravelPath};
use crate::error::{Error, ParameterError};
use crate::ode::{self, DenseStep, Integration, System};
use core::f64::consts::PI;

/// Largest number of samples a recorded time series may hold.
pub const MAX_SAMPLES: f64 = 1e7;

/// Options of one simulation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SimulationOptions {
    /// Integrator and tolerances.
    pub ode: ode::Settings,
    /// Length of the residual window after the quiet time, in linearised periods at the final
    /// l_act (≥ 0). 1.5 periods always contain a maximum and a minimum; 0 skips the window
    /// cross-check (window metrics NaN), about a quarter faster for sweeps.
    pub residual_window_periods: f64,
    /// Sampling interval of the recorded time series, s; `None` records nothing (fastest).
    pub sample_interval: Option<f64>,
}

impl Default for SimulationOptions {
    fn default() -> Self {
        Self {
            ode: ode::Settings::default(),
            residual_window_periods: 1.5,
            sample_interval: None,
        }
    }
}

/// The equation of motion on one smooth piece of the inputs: the commands are constant
/// accelerations from (t0, s0, v0) and (t0, l0, l̇0). Same equation as
/// [`RobotParameters::angular_acceleration`], with the constant parts precomputed.
pub(crate) struct Piece<'a> {
    path: &'a TravelPath,
    t0: f64,
    s0: f64,
    v0: f64,
    a: f64,
    l0: f64,
    l_dot0: f64,
    l_ddot: f64,
    c_theta: f64,
    gravity: f64,
    /// m_t l_up − m_act l_low, kg m.
    upper: f64,
    m_act: f64,
    /// m_act l_low, kg m.
    m_act_l_low: f64,
    /// J_p + m_t l_up² + m_act l_low², kg m².
    base_inertia: f64,
    /// With the counterweight at rest on this piece: (m_act l_act, 1/I_P, θ_eq).
    resting: Option<(f64, f64, f64)>,
}

impl<'a> Piece<'a> {
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn new(
        robot: &RobotParameters,
        path: &'a TravelPath,
        t0: f64,
        (s0, v0, a): (f64, f64, f64),
        (l0, l_dot0, l_ddot): (f64, f64, f64),
        c_theta: f64,
    ) -> Self {
        let resting = (l_dot0 == 0.0 && l_ddot == 0.0).then(|| {
            (
                robot.m_act * l0,
                1.0 / robot.inertia(l0),
                robot.equilibrium_angle(l0),
            )
        });
        Self {
            path,
            t0,
            s0,
            v0,
            a,
            l0,
            l_dot0,
            l_ddot,
            c_theta,
            gravity: robot.gravity,
            upper: robot.m_t * robot.l_up - robot.m_act * robot.l_low,
            m_act: robot.m_act,
            m_act_l_low: robot.m_act * robot.l_low,
            base_inertia: robot.inertia(0.0),
            resting,
        }
    }

    /// The piece of `ride` from `t0` to `t1`. Input values at its start are exact sums over
    /// the command steps; the acceleration on the open piece is taken at its midpoint.
    fn of_ride(ride: &'a Ride, t0: f64, t1: f64, c_theta: f64) -> Self {
        let mid = 0.5 * (t0 + t1);
        let (s0, v0, _) = ride.path_state(t0);
        let (l0, l_dot0, _) = ride.l_act(t0);
        Self::new(
            &ride.robot,
            &ride.path,
            t0,
            (s0, v0, ride.command.acceleration(mid)),
            (l0, l_dot0, ride.counterweight.acceleration(mid)),
            c_theta,
        )
    }

    /// θ_eq(l_act(t)) on this piece, rad.
    #[inline]
    fn equilibrium_angle(&self, robot: &RobotParameters, t: f64) -> f64 {
        match self.resting {
            Some((_, _, eq)) => eq,
            None => robot.equilibrium_angle(self.l_act(t).0),
        }
    }

    #[inline(always)]
    fn l_act(&self, t: f64) -> (f64, f64) {
        let tau = t - self.t0;
        (
            self.l0 + tau * (self.l_dot0 + 0.5 * self.l_ddot * tau),
            self.l_dot0 + self.l_ddot * tau,
        )
    }
}

impl System<2> for Piece<'_> {
    #[inline(always)]
    fn derivative(&self, t: f64, y: &[f64; 2]) -> [f64; 2] {
        let tau = t - self.t0;
        let v = self.v0 + self.a * tau;
        let s = self.s0 + tau * (self.v0 + 0.5 * self.a * tau);
        let (ax, ay) = self.path.pivot_acceleration(s, v, self.a);
        // One shared argument reduction (libm sincos) instead of std's two calls.
        let (sn, cs) = cableride_shaping::math::sin_cos(y[0]);
        let (mc, inv_inertia, coriolis) = if let Some((mc, inv_i, _)) = self.resting {
            (mc, inv_i, 0.0)
        } else {
            let (l, l_dot) = self.l_act(t);
            let mc = self.m_act * l;
            (
                mc,
                1.0 / (self.base_inertia + mc * l),
                -2.0 * mc * l_dot * y[1] + self.m_act_l_low * self.l_ddot,
            )
        };
        let torque = (self.gravity + ay) * (self.upper * sn + mc * cs)
            + ax * (self.upper * cs - mc * sn)
            + coriolis
            - self.c_theta * y[1];
        [y[1], torque * inv_inertia]
    }
}

/// Simulates `ride` with `options`: integrates from t = 0 (rest at θ_eq(l_act(0)) plus the
/// initial offset) through every command step to the quiet time and over the residual
/// window, and returns the metrics (module docs). Pure; no I/O.
///
/// # Errors
/// [`Error::Parameter`] naming the robot's field, the ride's (`initial_l_act`, `start`, …) or
/// the options' (`ode.relative_tolerance`, `residual_window_periods`, `sample_interval`), or
/// `final_l_act` when the counterweight ends without a restoring moment;
/// [`Error::Integration`] when the integrator gives up.
pub fn simulate_ride(ride: &Ride, options: &SimulationOptions) -> Result<RunOutput, Error> {
    ride.robot.validate()?;
    check_options(options)?;
    let robot = &ride.robot;
    let c_theta = robot.rotational_damping();
    let quiet = ride.quiet_time();
    ride.validate()?;
    let (l_final, _, _) = ride.l_act(quiet);
    let omega_final = robot.natural_angular_frequency(l_final);
    if !(omega_final > 0.0 && l_final >= -1e-9) {
        return Err(ParameterError::new(
            "final_l_act",
            l_final,
            "m",
            "[0, ∞) with a restoring moment (m_act l_low ≠ m_t l_up or l_act > 0)",
        )
        .into());
    }
    let w = options.residual_window_periods;
    let period_final = 2.0 * PI / omega_final;
    let end = quiet + w * period_final;
    // Work budget, checked before the first step: a fixed-step method takes end / fixed_step
    // steps whatever happens, so a budget it cannot meet is refused now, not after minutes.
    if matches!(
        options.ode.method,
        ode::Method::Rk4 | ode::Method::DormandPrince54Fixed
    ) {
        // A fixed step must resolve the rocking: at most a tenth of the shortest period
        // (a step of 1e308 s was cut to the command's pieces and gave a wrong answer, exit 0).
        let omega_max = robot
            .natural_angular_frequency(ride.initial_l_act)
            .max(robot.natural_angular_frequency(robot.l_act))
            .max(omega_final);
        let longest = 0.1 * 2.0 * PI / omega_max;
        if options.ode.fixed_step.is_nan() || options.ode.fixed_step > longest {
            return Err(ParameterError::new(
                "ode.fixed_step",
                options.ode.fixed_step,
                "s",
                format!(
                    "(0, {}] s (a tenth of the rocking period)",
                    crate::error::format_approx(longest)
                ),
            )
            .into());
        }
        let steps = end / options.ode.fixed_step;
        if steps.is_nan() || steps > options.ode.max_steps as f64 {
            return Err(ParameterError::new(
                "ode.fixed_step",
                options.ode.fixed_step,
                "s",
                format!(
                    "steps of at least {} s for this {} s ride within max_steps = {}",
                    crate::error::format_approx(end / options.ode.max_steps as f64),
                    crate::error::format_approx(end),
                    options.ode.max_steps
                ),
            )
            .into());
        }
    }
    let mut sampler = options
        .sample_interval
        .map(|dt| Sampler::new(dt, end))
        .transpose()?;

    let theta0 = robot.equilibrium_angle(ride.initial_l_act) + ride.initial_offset[0];
    let mut y = [theta0, ride.initial_offset[1]];
    let mut run = Integration::new(options.ode);
    let mut transient = Extrema::new(ride.command_start(), ride.command.end_time());
    let mut window = Extrema::new(quiet, end);
    let mut energy_at_quiet = None;
    if quiet <= 0.0 {
        energy_at_quiet = Some(robot.energy(y[0], y[1], ride.l_act(0.0).0));
    }

    for pair in breakpoints(ride, quiet, end).windows(2) {
        let (t0, t1) = (pair[0], pair[1]);
        if t1 <= t0 {
            continue;
        }
        let piece = Piece::of_ride(ride, t0, t1, c_theta);
        let in_transient = t1 > transient.from && t0 < transient.to;
        let in_window = t1 > window.from;
        let eq_piece = |t: f64| piece.equilibrium_angle(robot, t);
        y = ode::integrate(&piece, t0, y, t1, &mut run, |step| {
            if in_transient {
                transient.observe(step, eq_piece);
            }
            if in_window {
                window.observe(step, eq_piece);
            }
            if let Some(sampler) = sampler.as_mut() {
                sampler.observe(step, ride);
            }
        })?;
        if (t1 - quiet).abs() <= 1e-12 {
            energy_at_quiet = Some(robot.energy(y[0], y[1], l_final));
        }
    }
    let energy = energy_at_quiet.unwrap_or_else(|| robot.energy(y[0], y[1], l_final));
    let amplitude = robot.amplitude_from_energy(energy, l_final);
    let residual_amplitude = amplitude.unwrap_or(PI);
    let window_metric = |value: f64| if w > 0.0 { value } else { f64::NAN };
    let metrics = RunMetrics {
        command_duration: ride.command_duration(),
        transient_peak: transient.semi_amplitude(),
        residual_amplitude,
        residual_peak_to_peak: 2.0 * residual_amplitude,
        residual_window_max: window_metric(window.semi_amplitude()),
        residual_window_peak_to_peak: window_metric(window.peak_to_peak()),
        rotates: amplitude.is_none(),
        quiet_time: quiet,
    };
    Ok(RunOutput {
        metrics,
        statistics: run.statistics,
        final_state: y,
        end_time: end,
        series: sampler.map(|s| s.series),
    })
}

/// Checks the options' own fields (library names: `ode.*`, `residual_window_periods`,
/// `sample_interval`).
fn check_options(options: &SimulationOptions) -> Result<(), Error> {
    options.ode.validate().map_err(|e| e.prefixed("ode."))?;
    let w = options.residual_window_periods;
    if !(w.is_finite() && w >= 0.0) {
        return Err(ParameterError::new("residual_window_periods", w, "", "[0, ∞)").into());
    }
    if let Some(dt) = options.sample_interval {
        crate::error::require_positive("sample_interval", dt, "s")?;
    }
    Ok(())
}

/// Breakpoints of the integration: every step of both commands, the quiet time and the end
/// (sorted, near-duplicates merged), so no integrator step straddles a jump of an input.
fn breakpoints(ride: &Ride, quiet: f64, end: f64) -> Vec<f64> {
    let mut breaks: Vec<f64> =
        Vec::with_capacity(ride.command.steps().len() + ride.counterweight.steps().len() + 3);
    breaks.push(0.0);
    breaks.extend(ride.command.steps().iter().map(|s| s.time_s));
    breaks.extend(ride.counterweight.steps().iter().map(|s| s.time_s));
    breaks.push(quiet);
    breaks.push(end);
    breaks.sort_by(f64::total_cmp);
    breaks.dedup_by(|a, b| (*a - *b).abs() <= 1e-12);
    breaks
}

/// Records the time series at multiples of the sampling interval from the dense output.
struct Sampler {
    dt: f64,
    end: f64,
    next_index: u64,
    series: TimeSeries,
}

impl Sampler {
    /// A sampler every `dt` seconds up to `end`; refuses series that cannot be meant
    /// (more than [`MAX_SAMPLES`] samples held in memory).
    fn new(dt: f64, end: f64) -> Result<Self, Error> {
        let samples = end / dt;
        if samples > MAX_SAMPLES {
            return Err(ParameterError::new(
                "sample_interval",
                dt,
                "s",
                format!(
                    "[{}, ∞) s for this {end:.3} s ride (at most {MAX_SAMPLES:e} samples)",
                    end / MAX_SAMPLES
                ),
            )
            .into());
        }
        Ok(Self {
            dt,
            end,
            next_index: 0,
            series: TimeSeries::default(),
        })
    }

    /// Records every sample time inside `step`.
    fn observe(&mut self, step: &DenseStep<'_, 2>, ride: &Ride) {
        loop {
            let t = self.next_index as f64 * self.dt;
            if t > step.t1 || t > self.end {
                break;
            }
            if t >= step.t0 {
                self.record(t, step.eval(t), ride);
            }
            self.next_index += 1;
        }
    }

    /// Appends the sample at time `t` with state `state` = (θ, θ').
    fn record(&mut self, t: f64, state: [f64; 2], ride: &Ride) {
        let (s, v, a) = ride.path_state(t);
        let (ax, ay) = ride.path.pivot_acceleration(s, v, a);
        let (l, _, _) = ride.l_act(t);
        let ts = &mut self.series;
        ts.time.push(t);
        ts.theta.push(state[0]);
        ts.theta_deviation
            .push(state[0] - ride.robot.equilibrium_angle(l));
        ts.theta_rate.push(state[1]);
        // `+ 0.0` turns the −0.0 of cancelled step sums into 0.0.
        ts.command_acceleration.push(a + 0.0);
        ts.command_velocity.push(v + 0.0);
        ts.pivot_acceleration_x.push(ax + 0.0);
        ts.pivot_acceleration_y.push(ay + 0.0);
        ts.l_act.push(l);
        ts.travel_position.push(s);
    }
}
