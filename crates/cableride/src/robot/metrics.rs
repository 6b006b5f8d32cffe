//! What a simulated ride reports: [`RunMetrics`] (transient peak, residual amplitude and
//! their cross-checks), the sampled [`TimeSeries`], the whole [`RunOutput`], and the running
//! extrema of δ = θ − θ_eq on the integrator's dense output that the metrics come from.

use crate::ode::{DenseStep, Statistics};
use cableride_shaping::roots::{End, Illinois};
use serde::Serialize;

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
    /// Commanded pivot position, travel coordinates (arc length from the end the ride starts
    /// toward, see [`super::TravelPath`]), m; [`super::TravelPath::world_point`] turns it into
    /// a point of the cable.
    pub travel_position: Vec<f64>,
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

/// Running extrema of δ over a time window.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Extrema {
    pub(crate) from: f64,
    pub(crate) to: f64,
    min: f64,
    max: f64,
}

impl Extrema {
    #[inline]
    pub(crate) fn new(from: f64, to: f64) -> Self {
        Self {
            from,
            to,
            min: f64::INFINITY,
            max: f64::NEG_INFINITY,
        }
    }

    #[inline]
    pub(crate) fn include(&mut self, d: f64) {
        self.min = self.min.min(d);
        self.max = self.max.max(d);
    }

    #[inline]
    pub(crate) fn semi_amplitude(&self) -> f64 {
        if self.max >= self.min {
            self.max.abs().max(self.min.abs())
        } else {
            0.0
        }
    }

    #[inline]
    pub(crate) fn peak_to_peak(&self) -> f64 {
        if self.max >= self.min {
            self.max - self.min
        } else {
            0.0
        }
    }

    /// Includes the extrema of δ = θ − eq(t) on the part of `step` inside the window: the
    /// ends, and the turning points where the dense θ' changes sign (found by Illinois
    /// regula falsi on the interpolant, [`turning_point`]).
    pub(crate) fn observe(&mut self, step: &DenseStep<'_, 2>, eq: impl Fn(f64) -> f64) {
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
        let (fa, fb) = (ya[1], yb[1]);
        if fa * fb >= 0.0 {
            return;
        }
        let (ends, hi_end) = if fa < 0.0 {
            (((lo, fa), (hi, fb)), End::Bad)
        } else {
            (((hi, fb), (lo, fa)), End::Good)
        };
        let t = turning_point(step, Illinois::new(ends.0, ends.1), hi_end);
        self.include(step.eval_component(t, 0) - eq(t));
    }
}

/// The zero of the dense θ' of `step` inside `state`'s bracket, by Illinois regula falsi
/// steps ([`Illinois`]) from the bracket's `hi_end` (its later end). Stops when θ' is exactly
/// 0, when the bracket is narrower than 1e-13 (1 + |t|) s, on the step after the first one
/// that replaced the other end (the bracket has then closed in from both sides), or after 60
/// steps; returns the last secant point in the first three cases and the bracket's midpoint
/// otherwise. (This stopping rule is the simulation's since its first version: the recorded
/// outputs depend on it to the last digit.)
fn turning_point(step: &DenseStep<'_, 2>, mut state: Illinois, hi_end: End) -> f64 {
    let mut closed = false;
    for _ in 0..60 {
        let c = state.secant();
        let fc = step.eval_component(c, 1);
        if fc == 0.0 || closed || state.width() <= 1e-13 * (1.0 + c.abs()) {
            return c;
        }
        closed = state.update(c, fc) != hi_end;
        if state.width() <= 1e-13 * (1.0 + c.abs()) {
            break;
        }
    }
    state.bracket().midpoint()
}
