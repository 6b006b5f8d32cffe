//! Simulation of the rocking robot riding a cable (thesis §3.3–3.4, physics.md §8).
//!
//! The pivot P moves along a [`TravelPath`] by arc length s(t) (travel coordinates: s grows in
//! the direction of travel), driven by a piecewise-constant path-acceleration
//! [`Command`] (shaped or not). With slope φ and signed curvature κ of the path in the robot's
//! frame (x forward, y up), the pivot's absolute acceleration is (physics.md §8)
//!
//! Ẍ = a cos φ − v² κ sin φ,  Ÿ = a sin φ + v² κ cos φ,
//!
//! with a = s̈ the commanded path acceleration and v = ṡ. The counterweight follows its own
//! piecewise-constant acceleration command (transition and lowering phases), so l_act(t) is
//! piecewise quadratic. Both inputs are evaluated in closed form inside each smooth piece; the
//! integrator ([`crate::ode`]) restarts at every step of either command and never steps over
//! a jump. The robot's equation of motion is in [`crate::robot`].
//!
//! | state | unit | meaning |
//! |---|---|---|
//! | θ | rad | body rotation, counter-clockwise, 0 with the l_up link vertical |
//! | θ' | rad/s | its rate |
//!
//! **Metrics** ([`RunMetrics`]). δ(t) = θ(t) − θ_eq(l_act(t)). The transient peak is the
//! largest |δ| while the ride command runs. After the *quiet time* (the last step of any
//! command) the pivot is at rest and l_act constant, so the motion is conservative (without
//! damping) and the residual semi-amplitude follows exactly from the energy at that instant
//! ([`RobotParameters::amplitude_from_energy`]); the potential is even in δ, so the
//! peak-to-peak residual is exactly twice that. Both are cross-checked by the extrema of δ
//! found over a window after the quiet time (turning points located on the dense output).
//! With damping the energy-based values are those at the quiet time, and the window values
//! are smaller.
//!
//! **Fast path** ([`linear_residual`]): the linearised model δ'' + 2ζωδ' + ω²δ = −(ω²/g) u(t)
//! (physics.md §8) with u = a cos φ̄ (φ̄ the slope at mid-ride, curvature terms dropped) has a
//! closed-form response to a piecewise-constant command.

use crate::cable::Catenary;
use crate::error::ParameterError;
use crate::ode::{self, DenseStep, Integration, OdeError, Statistics, System};
use crate::path::{Path, StraightPath};
use crate::robot::RobotParameters;
use cableride_shaping::{AccelerationStep, Command};
use core::f64::consts::PI;
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// Direction of travel along the cable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Direction {
    /// Toward the right support (increasing arc length from the left support).
    #[default]
    Forward,
    /// Toward the left support.
    Backward,
}

/// The curve the pivot follows.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PathModel {
    /// A catenary cable between two supports (arc length from the left support).
    Catenary(Catenary),
    /// A straight line (zero curvature), for tests and rigid rails.
    Straight(StraightPath),
}

impl PathModel {
    /// Total arc length, m.
    pub fn length(&self) -> f64 {
        match self {
            PathModel::Catenary(c) => c.length(),
            PathModel::Straight(s) => s.length,
        }
    }
}

/// A path seen by the travelling robot: arc length `s` from the end it starts toward the end
/// it travels to, slope and curvature in the robot's frame (x forward). Travelling backward
/// is the mirror image: s = S − σ, slope φ → −φ, curvature unchanged (the centre of curvature
/// stays on the same side).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TravelPath {
    model: PathModel,
    direction: Direction,
    length: f64,
    // Catenary fast path: sinh m = offset + rate·s in travel coordinates (sinh m(σ) =
    // σ/a − sinh b with σ = s forward, S − s backward), 1/a, and the slope's sign.
    sinh_offset: f64,
    sinh_rate: f64,
    inv_a: f64,
    slope_sign: f64,
}

impl TravelPath {
    /// `model` travelled in `direction`.
    pub fn new(model: PathModel, direction: Direction) -> Self {
        let length = model.length();
        let slope_sign = match direction {
            Direction::Forward => 1.0,
            Direction::Backward => -1.0,
        };
        let (sinh_offset, sinh_rate, inv_a) = match (&model, direction) {
            (PathModel::Catenary(c), Direction::Forward) => {
                (-c.b().sinh(), 1.0 / c.a(), 1.0 / c.a())
            }
            (PathModel::Catenary(c), Direction::Backward) => {
                (length / c.a() - c.b().sinh(), -1.0 / c.a(), 1.0 / c.a())
            }
            (PathModel::Straight(_), _) => (f64::NAN, f64::NAN, f64::NAN),
        };
        Self {
            length,
            model,
            direction,
            sinh_offset,
            sinh_rate,
            inv_a,
            slope_sign,
        }
    }

    /// The underlying path.
    pub fn model(&self) -> &PathModel {
        &self.model
    }

    /// Direction of travel.
    pub fn direction(&self) -> Direction {
        self.direction
    }

    /// Total arc length, m.
    pub fn length(&self) -> f64 {
        self.length
    }

    /// Arc length from the left support (cable coordinates) of travel coordinate `s`, m.
    pub fn cable_arc_length(&self, s: f64) -> f64 {
        match self.direction {
            Direction::Forward => s,
            Direction::Backward => self.length - s,
        }
    }

    /// (cos φ, sin φ, κ) at travel coordinate `s` (m) in the robot's frame (x forward):
    /// φ the slope (positive uphill ahead), κ the curvature along the upward-left normal
    /// (1/m, positive on a sagging cable). Extrapolated analytically beyond the ends.
    #[inline]
    pub fn slope_and_curvature(&self, s: f64) -> (f64, f64, f64) {
        match &self.model {
            PathModel::Catenary(_) => {
                // Catenary::point_at_arc_length's formulas without x and y: cos φ = 1/cosh m,
                // sin φ = tanh m, κ = 1/(a cosh² m); one division and one square root.
                let sinh_m = self.sinh_offset + self.sinh_rate * s;
                let inv_cosh2 = 1.0 / (1.0 + sinh_m * sinh_m);
                let inv_cosh = inv_cosh2.sqrt();
                (
                    inv_cosh,
                    self.slope_sign * sinh_m * inv_cosh,
                    inv_cosh2 * self.inv_a,
                )
            }
            PathModel::Straight(p) => {
                let q = p.point_at(self.cable_arc_length(s));
                (q.cos_slope, self.slope_sign * q.sin_slope, q.curvature)
            }
        }
    }

    /// Pivot acceleration (Ẍ, Ÿ), m/s², in the robot's frame at travel coordinate `s` (m) with
    /// path speed `v` (m/s) and path acceleration `a` (m/s²).
    #[inline]
    pub fn pivot_acceleration(&self, s: f64, v: f64, a: f64) -> (f64, f64) {
        let (c, sn, k) = self.slope_and_curvature(s);
        let centripetal = v * v * k;
        (a * c - centripetal * sn, a * sn + centripetal * c)
    }
}

/// Where on the path the ride happens.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Placement {
    /// The ride ends at the support it travels toward (the suspension clamp at the tower: the
    /// thesis's acrobatic case).
    EndAtFarSupport,
    /// The ride starts at this arc length from the **left** support, m.
    StartArcLength(f64),
    /// The ride is centred on mid-span (mid arc length).
    MidSpan,
}

impl Placement {
    /// Start of a ride of `distance` metres in travel coordinates, m, checking that it fits.
    /// Errors name `command.distance` or `command.start_arc_length`.
    pub fn start(&self, path: &TravelPath, distance: f64) -> Result<f64, ParameterError> {
        let length = path.length();
        if !(distance > 0.0 && distance <= length) {
            return Err(ParameterError::new(
                "command.distance",
                distance,
                "m",
                format!("(0, {length}] m (the cable's arc length)"),
            ));
        }
        match *self {
            Placement::EndAtFarSupport => Ok(length - distance),
            Placement::MidSpan => Ok(0.5 * (length - distance)),
            Placement::StartArcLength(sigma) => {
                let (lo, hi) = match path.direction() {
                    Direction::Forward => (0.0, length - distance),
                    Direction::Backward => (distance, length),
                };
                if !(sigma.is_finite() && sigma >= lo && sigma <= hi) {
                    return Err(ParameterError::new(
                        "command.start_arc_length",
                        sigma,
                        "m",
                        format!("[{lo}, {hi}] m (the ride must stay on the cable)"),
                    ));
                }
                Ok(match path.direction() {
                    Direction::Forward => sigma,
                    Direction::Backward => length - sigma,
                })
            }
        }
    }
}

/// A fully specified ride: robot, path, start, the two commands and the initial state.
#[derive(Debug, Clone, PartialEq)]
pub struct Ride {
    /// The robot (its `l_act` is the riding-phase offset used for the shaper's design).
    pub robot: RobotParameters,
    /// Path and direction of travel.
    pub path: TravelPath,
    /// Start position, travel coordinates, m.
    pub start: f64,
    /// Path-acceleration command in absolute time (s, m/s²), already shaped if shaping is
    /// wanted, starting from rest.
    pub command: Command,
    /// Counterweight offset at t = 0, m.
    pub initial_l_act: f64,
    /// Counterweight acceleration command l̈_act in absolute time (s, m/s²), from rest.
    pub counterweight: Command,
    /// Initial (θ − θ_eq, θ') at t = 0 (rad, rad/s); (0, 0) is rest at equilibrium.
    pub initial_offset: [f64; 2],
}

impl Ride {
    /// Checks the ride's own inputs (the robot is checked by [`RobotParameters::validate`]).
    pub fn validate(&self) -> Result<(), ParameterError> {
        crate::error::require_non_negative("counterweight.initial_l_act", self.initial_l_act, "m")?;
        crate::error::require_finite("start", self.start, "m")?;
        crate::error::require_finite("initial_offset", self.initial_offset[0], "rad")?;
        crate::error::require_finite("initial_rate", self.initial_offset[1], "rad/s")?;
        Ok(())
    }

    /// Counterweight offset, rate and acceleration (m, m/s, m/s²) at time `t`, s.
    pub fn l_act(&self, t: f64) -> (f64, f64, f64) {
        (
            self.initial_l_act + self.counterweight.position(t),
            self.counterweight.velocity(t),
            self.counterweight.acceleration(t),
        )
    }

    /// Commanded path position (travel coordinates), speed and acceleration (m, m/s, m/s²) at
    /// time `t`, s.
    pub fn path_state(&self, t: f64) -> (f64, f64, f64) {
        (
            self.start + self.command.position(t),
            self.command.velocity(t),
            self.command.acceleration(t),
        )
    }

    /// Time of the last step of either command, s: afterwards the pivot rests and l_act is
    /// constant.
    pub fn quiet_time(&self) -> f64 {
        self.command.end_time().max(self.counterweight.end_time())
    }

    /// Start time of the ride command (its first step), s; 0 for an empty command.
    pub fn command_start(&self) -> f64 {
        self.command.steps().first().map_or(0.0, |s| s.time_s)
    }

    /// Duration of the ride command (first to last step), s.
    pub fn command_duration(&self) -> f64 {
        self.command.end_time() - self.command_start()
    }
}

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

/// Metrics of one ride (see the module docs). Angles in rad, times in s.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RunMetrics {
    /// Duration of the ride command, s.
    pub command_duration: f64,
    /// Largest |θ − θ_eq| while the ride command runs, rad.
    pub transient_peak: f64,
    /// Residual semi-amplitude from the energy at the quiet time, rad; π if the body goes
    /// over the top (see `rotates`).
    pub residual_amplitude: f64,
    /// Residual peak-to-peak from the energy (= 2 × semi-amplitude), rad.
    pub residual_peak_to_peak: f64,
    /// Largest |θ − θ_eq| over the window after the quiet time, rad (cross-check).
    pub residual_window_max: f64,
    /// max − min of θ − θ_eq over that window, rad (cross-check).
    pub residual_window_peak_to_peak: f64,
    /// True if the residual energy exceeds the barrier 2 g D (the robot flips over).
    pub rotates: bool,
    /// Time after which no command acts, s.
    pub quiet_time: f64,
}

/// Sampled time series of a ride (all columns the same length).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct TimeSeries {
    /// Time, s.
    pub time: Vec<f64>,
    /// θ, rad.
    pub theta: Vec<f64>,
    /// θ − θ_eq(l_act(t)), rad.
    pub theta_deviation: Vec<f64>,
    /// θ', rad/s.
    pub theta_rate: Vec<f64>,
    /// Commanded path acceleration, m/s².
    pub command_acceleration: Vec<f64>,
    /// Commanded path velocity, m/s.
    pub command_velocity: Vec<f64>,
    /// Pivot acceleration Ẍ (robot frame, forward), m/s².
    pub pivot_acceleration_x: Vec<f64>,
    /// Pivot acceleration Ÿ (up), m/s².
    pub pivot_acceleration_y: Vec<f64>,
    /// Counterweight offset l_act, m.
    pub l_act: Vec<f64>,
}

/// Result of one simulated ride.
#[derive(Debug, Clone, PartialEq)]
pub struct RunOutput {
    /// The metrics.
    pub metrics: RunMetrics,
    /// Integrator statistics.
    pub statistics: Statistics,
    /// State (θ, θ') at the end of the simulation (rad, rad/s).
    pub final_state: [f64; 2],
    /// End time of the simulation, s.
    pub end_time: f64,
    /// Sampled time series if requested.
    pub series: Option<TimeSeries>,
}

/// Why a ride could not be simulated.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum RideError {
    /// An input outside its domain.
    #[error(transparent)]
    Parameter(#[from] ParameterError),
    /// The integrator failed.
    #[error("integration failed: {0}")]
    Integration(OdeError),
}

// Not `#[from]`: that would also make the OdeError the `source`, printed twice by the CLI.
impl From<OdeError> for RideError {
    fn from(e: OdeError) -> Self {
        RideError::Integration(e)
    }
}

/// The equation of motion on one smooth piece of the inputs: the commands are constant
/// accelerations from (t0, s0, v0) and (t0, l0, l̇0). Same equation as
/// [`RobotParameters::angular_acceleration`], with the constant parts precomputed.
struct Piece<'a> {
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
    fn new(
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
        let (mc, inv_inertia, coriolis) = match self.resting {
            Some((mc, inv_i, _)) => (mc, inv_i, 0.0),
            None => {
                let (l, l_dot) = self.l_act(t);
                let mc = self.m_act * l;
                (
                    mc,
                    1.0 / (self.base_inertia + mc * l),
                    -2.0 * mc * l_dot * y[1] + self.m_act_l_low * self.l_ddot,
                )
            }
        };
        let torque = (self.gravity + ay) * (self.upper * sn + mc * cs)
            + ax * (self.upper * cs - mc * sn)
            + coriolis
            - self.c_theta * y[1];
        [y[1], torque * inv_inertia]
    }
}

/// Running extrema of δ over a time window.
#[derive(Debug, Clone, Copy)]
struct Extrema {
    from: f64,
    to: f64,
    min: f64,
    max: f64,
}

impl Extrema {
    fn new(from: f64, to: f64) -> Self {
        Self {
            from,
            to,
            min: f64::INFINITY,
            max: f64::NEG_INFINITY,
        }
    }

    fn include(&mut self, d: f64) {
        self.min = self.min.min(d);
        self.max = self.max.max(d);
    }

    fn semi_amplitude(&self) -> f64 {
        if self.max >= self.min {
            self.max.abs().max(self.min.abs())
        } else {
            0.0
        }
    }

    fn peak_to_peak(&self) -> f64 {
        if self.max >= self.min {
            self.max - self.min
        } else {
            0.0
        }
    }

    /// Includes the extrema of δ = θ − eq(t) on the part of `step` inside the window: the
    /// ends, and the turning points where the dense θ' changes sign (found by Illinois
    /// regula falsi on the interpolant).
    fn observe(&mut self, step: &DenseStep<'_, 2>, eq: impl Fn(f64) -> f64) {
        let lo = step.t0.max(self.from);
        let hi = step.t1.min(self.to);
        if lo > hi {
            return;
        }
        // The step's start was the previous step's end: only include it when it opens the
        // window (or lies inside the step).
        let ya = if lo == step.t0 {
            step.y0
        } else {
            step.eval(lo)
        };
        let yb = if hi == step.t1 {
            step.y1
        } else {
            step.eval(hi)
        };
        if lo > step.t0 || self.max < self.min {
            self.include(ya[0] - eq(lo));
        }
        self.include(yb[0] - eq(hi));
        let (mut a, mut b, mut fa, mut fb) = (lo, hi, ya[1], yb[1]);
        if fa * fb >= 0.0 {
            return;
        }
        let mut side = 0;
        for _ in 0..60 {
            let c = (a * fb - b * fa) / (fb - fa);
            let fc = step.eval_component(c, 1);
            if fc == 0.0 || (b - a) <= 1e-13 * (1.0 + c.abs()) {
                a = c;
                b = c;
                break;
            }
            if fc * fb < 0.0 {
                a = b;
                fa = fb;
                b = c;
                fb = fc;
                side = 0;
            } else {
                b = c;
                fb = fc;
                if side == 1 {
                    fa *= 0.5;
                }
                side = 1;
            }
            if (b - a).abs() <= 1e-13 * (1.0 + b.abs()) {
                break;
            }
        }
        let t = 0.5 * (a + b);
        self.include(step.eval_component(t, 0) - eq(t));
    }
}

/// Simulates `ride` with `options`: integrates from t = 0 (rest at θ_eq(l_act(0)) plus the
/// initial offset) through every command step to the quiet time and over the residual
/// window, and returns the metrics (module docs). Pure; no I/O.
pub fn simulate_ride(ride: &Ride, options: &SimulationOptions) -> Result<RunOutput, RideError> {
    ride.robot.validate()?;
    options.ode.validate().map_err(|e| e.prefixed("solver."))?;
    let w = options.residual_window_periods;
    if !(w.is_finite() && w >= 0.0) {
        return Err(ParameterError::new("solver.residual_window_periods", w, "", "[0, ∞)").into());
    }
    if let Some(dt) = options.sample_interval {
        crate::error::require_positive("solver.sample_interval", dt, "s")?;
    }
    let robot = &ride.robot;
    let c_theta = robot.rotational_damping();
    let quiet = ride.quiet_time();
    ride.validate()?;
    let (l_final, _, _) = ride.l_act(quiet);
    let omega_final = robot.natural_angular_frequency(l_final);
    if !(omega_final > 0.0 && l_final >= -1e-9) {
        return Err(ParameterError::new(
            "counterweight.final_l_act",
            l_final,
            "m",
            "[0, ∞) with a restoring moment (m_act l_low ≠ m_t l_up or l_act > 0)",
        )
        .into());
    }
    let period_final = 2.0 * PI / omega_final;
    let end = quiet + w * period_final;
    if let Some(dt) = options.sample_interval {
        // A recorded series is held in memory: refuse sizes that cannot be meant.
        let samples = end / dt;
        if samples > MAX_SAMPLES {
            return Err(ParameterError::new(
                "solver.sample_interval",
                dt,
                "s",
                format!(
                    "[{}, ∞) s for this {end:.3} s ride (at most {MAX_SAMPLES:e} samples)",
                    end / MAX_SAMPLES
                ),
            )
            .into());
        }
    }

    // Breakpoints: every step of both commands, the quiet time and the end.
    let mut breaks: Vec<f64> =
        Vec::with_capacity(ride.command.steps().len() + ride.counterweight.steps().len() + 3);
    breaks.push(0.0);
    breaks.extend(ride.command.steps().iter().map(|s| s.time_s));
    breaks.extend(ride.counterweight.steps().iter().map(|s| s.time_s));
    breaks.push(quiet);
    breaks.push(end);
    breaks.sort_by(f64::total_cmp);
    breaks.dedup_by(|a, b| (*a - *b).abs() <= 1e-12);

    let theta0 = robot.equilibrium_angle(ride.initial_l_act) + ride.initial_offset[0];
    let mut y = [theta0, ride.initial_offset[1]];
    let mut run = Integration::new(options.ode);
    let command_start = ride.command_start();
    let mut transient = Extrema::new(command_start, ride.command.end_time());
    let mut window = Extrema::new(quiet, end);
    let mut series = options.sample_interval.map(|_| TimeSeries::default());
    let dt = options.sample_interval.unwrap_or(f64::INFINITY);
    let mut next_sample_index: u64 = 0;
    let mut energy_at_quiet = None;
    if quiet <= 0.0 {
        energy_at_quiet = Some(robot.energy(y[0], y[1], ride.l_act(0.0).0));
    }

    for pair in breaks.windows(2) {
        let (t0, t1) = (pair[0], pair[1]);
        if t1 <= t0 {
            continue;
        }
        // Input values at the start of the piece: exact sums over the command steps. The
        // acceleration just after t0 (the value on the open piece) is taken at the midpoint.
        let mid = 0.5 * (t0 + t1);
        let (s0, v0, _) = ride.path_state(t0);
        let (l0, l_dot0, _) = ride.l_act(t0);
        let piece = Piece::new(
            robot,
            &ride.path,
            t0,
            (s0, v0, ride.command.acceleration(mid)),
            (l0, l_dot0, ride.counterweight.acceleration(mid)),
            c_theta,
        );
        let in_transient = t1 > transient.from && t0 < transient.to;
        let in_window = t1 > window.from;
        let eq_piece = |t: f64| match piece.resting {
            Some((_, _, eq)) => eq,
            None => robot.equilibrium_angle(piece.l_act(t).0),
        };
        y = ode::integrate(&piece, t0, y, t1, &mut run, |step| {
            if in_transient {
                transient.observe(step, eq_piece);
            }
            if in_window {
                window.observe(step, eq_piece);
            }
            if let Some(ts) = series.as_mut() {
                loop {
                    let t = next_sample_index as f64 * dt;
                    if t > step.t1 || t > end {
                        break;
                    }
                    if t >= step.t0 {
                        let st = step.eval(t);
                        let (s, v, a) = ride.path_state(t);
                        let (ax, ay) = ride.path.pivot_acceleration(s, v, a);
                        let (l, _, _) = ride.l_act(t);
                        ts.time.push(t);
                        ts.theta.push(st[0]);
                        ts.theta_deviation.push(st[0] - robot.equilibrium_angle(l));
                        ts.theta_rate.push(st[1]);
                        // `+ 0.0` turns the −0.0 of cancelled step sums into 0.0.
                        ts.command_acceleration.push(a + 0.0);
                        ts.command_velocity.push(v + 0.0);
                        ts.pivot_acceleration_x.push(ax + 0.0);
                        ts.pivot_acceleration_y.push(ay + 0.0);
                        ts.l_act.push(l);
                    }
                    next_sample_index += 1;
                }
            }
        })?;
        if (t1 - quiet).abs() <= 1e-12 {
            energy_at_quiet = Some(robot.energy(y[0], y[1], l_final));
        }
    }
    let energy = energy_at_quiet.unwrap_or_else(|| robot.energy(y[0], y[1], l_final));
    let amplitude = robot.amplitude_from_energy(energy, l_final);
    let residual_amplitude = amplitude.unwrap_or(PI);
    let metrics = RunMetrics {
        command_duration: ride.command_duration(),
        transient_peak: transient.semi_amplitude(),
        residual_amplitude,
        residual_peak_to_peak: 2.0 * residual_amplitude,
        residual_window_max: if w > 0.0 {
            window.semi_amplitude()
        } else {
            f64::NAN
        },
        residual_window_peak_to_peak: if w > 0.0 {
            window.peak_to_peak()
        } else {
            f64::NAN
        },
        rotates: amplitude.is_none(),
        quiet_time: quiet,
    };
    Ok(RunOutput {
        metrics,
        statistics: run.statistics,
        final_state: y,
        end_time: end,
        series,
    })
}

/// Closed-form response of the linearised model (module docs) to a piecewise-constant
/// forcing u(t) given as steps (Δu_k at t_k, m/s²): δ'' + 2ζωδ' + ω²δ = −(ω²/g) u, from rest
/// at δ = 0. Returns (δ, δ') at time `t` (rad, rad/s). `omega` in rad/s, `zeta` in [0, 1),
/// `gravity` in m/s².
pub fn linear_response(
    omega: f64,
    zeta: f64,
    gravity: f64,
    steps: &[AccelerationStep],
    t: f64,
) -> (f64, f64) {
    let wd = omega * (1.0 - zeta * zeta).sqrt();
    let zw = zeta * omega;
    let (mut d, mut d_dot) = (0.0, 0.0);
    for s in steps.iter().take_while(|s| s.time_s <= t) {
        let tau = t - s.time_s;
        // Undamped (the default): e^0 = 1 exactly, without the call.
        let decay = if zw == 0.0 { 1.0 } else { (-zw * tau).exp() };
        let (sn, cs) = cableride_shaping::math::sin_cos(wd * tau);
        // Unit-step response: δ = −(1/g)[1 − e^{−ζωτ}(cos ω_d τ + (ζω/ω_d) sin ω_d τ)],
        // δ' = −(1/g) e^{−ζωτ} (ω²/ω_d) sin ω_d τ.
        d -= s.delta_acceleration * (1.0 - decay * (cs + zw / wd * sn));
        d_dot -= s.delta_acceleration * decay * omega * omega / wd * sn;
    }
    (d / gravity, d_dot / gravity)
}

/// Closed-form linearised residual semi-amplitude (rad) after a rest-to-rest command whose
/// forcing steps are `steps` (Δu_k at t_k, m/s², Σ Δu_k = 0): √(δ² + (δ'/ω)²) at the last
/// step, the amplitude of the free oscillation that follows (for ζ = 0 it stays constant;
/// with damping it is the amplitude at the end of the command). Cost: one sin/cos per step.
pub fn linear_residual_amplitude(
    omega: f64,
    zeta: f64,
    gravity: f64,
    steps: &[AccelerationStep],
) -> f64 {
    let t_end = steps.last().map_or(0.0, |s| s.time_s);
    let (d, d_dot) = linear_response(omega, zeta, gravity, steps, t_end);
    d.hypot(d_dot / omega)
}

/// Closed-form linearised transient peak (rad): the largest |δ| between the first and last
/// step of the forcing. For ζ = 0 it is exact (on each constant piece δ = c + R cos(ωt − ψ),
/// whose extrema are checked analytically); with damping each piece is sampled at 64 points
/// per period.
pub fn linear_transient_peak(
    omega: f64,
    zeta: f64,
    gravity: f64,
    steps: &[AccelerationStep],
) -> f64 {
    let mut peak: f64 = 0.0;
    for (k, w) in steps.windows(2).enumerate() {
        let (ta, tb) = (w[0].time_s, w[1].time_s);
        let mut check = |t: f64| {
            let (d, _) = linear_response(omega, zeta, gravity, &steps[..=k], t);
            peak = peak.max(d.abs());
        };
        check(ta);
        check(tb);
        if zeta == 0.0 {
            // δ(t) = −U/g + Re(Z e^{−iωt})/g with Z = Σ Δu_k e^{iωt_k}: extrema where
            // ωt − arg Z = mπ.
            let (mut re, mut im) = (0.0, 0.0);
            for s in &steps[..=k] {
                let (sn, cs) = cableride_shaping::math::sin_cos(omega * s.time_s);
                re += s.delta_acceleration * cs;
                im += s.delta_acceleration * sn;
            }
            let psi = im.atan2(re);
            let m_start = ((omega * ta - psi) / PI).ceil() as i64;
            let m_end = ((omega * tb - psi) / PI).floor() as i64;
            // Only the first two interior extrema per sign can matter (the rest repeat them).
            for m in m_start..=m_end.min(m_start + 1) {
                check((psi + m as f64 * PI) / omega);
            }
        } else {
            let n = (((tb - ta) * omega / (2.0 * PI)) * 64.0).ceil().max(1.0) as usize;
            for j in 1..n {
                check(ta + (tb - ta) * j as f64 / n as f64);
            }
        }
    }
    peak
}

/// The linearised fast path for `ride` (module docs): forcing u = a cos φ̄ with φ̄ the slope
/// at mid-ride, robot at its riding l_act, counterweight moves ignored. Returns
/// (transient peak, residual semi-amplitude), rad.
pub fn linear_residual(ride: &Ride) -> (f64, f64) {
    let robot = &ride.robot;
    let omega = robot.natural_angular_frequency(robot.l_act);
    let end = ride.command.end_time();
    let distance = ride.command.position(end);
    let (cos, _, _) = ride.path.slope_and_curvature(ride.start + 0.5 * distance);
    let steps: Vec<AccelerationStep> = ride
        .command
        .steps()
        .iter()
        .map(|s| AccelerationStep {
            time_s: s.time_s,
            delta_acceleration: s.delta_acceleration * cos,
        })
        .collect();
    let z = robot.damping_ratio;
    (
        linear_transient_peak(omega, z, robot.gravity, &steps),
        linear_residual_amplitude(omega, z, robot.gravity, &steps),
    )
}

#[cfg(test)]
mod tests;
