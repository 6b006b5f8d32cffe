//! Move planning (docs/planning.md, physics.md §11): the fastest rest-to-rest move whose
//! residual rocking stays below a tolerance over an uncertain frequency band.
//!
//! The residual of the linearised rocking is linear in the acceleration profile, so for a
//! fixed duration T the question "is there a command within the limits whose residual is
//! ≤ tol at every sampled band frequency?" is a convex feasibility problem: the limits and the
//! rest-to-rest distance are linear constraints, each band sample's residual a
//! second-order cone ‖M_i a‖ ≤ t. The conic solver (clarabel; the choice is recorded in
//! docs/performance.md) minimises t; the duration is bisected. Every result is checked on
//! 10× denser band samples before it counts as feasible.
//!
//! Beside the optimum the planner always computes the candidates an engineer would try
//! ([`candidates()`]): bang-coast-bang with each standard shaper designed at the band centre,
//! the SI shaper for the band, the unshaped move, and the unshaped move with its speed tuned
//! to a residual zero. The optimum is the faster of the grid optimum and any candidate within
//! the limits that meets the tolerance, so it is never slower than the best candidate.
//!
//! | module | contents |
//! |---|---|
//! | [`band`] | [`BandMap`] (band vs position), [`ConstantBand`], [`BandTable`] |
//! | [`model`] | the linear model: transition matrices, residuals, the grid's response rows |
//! | [`optimum`] | the conic formulation and the duration bisection ([`plan`]) |
//! | [`candidates`](mod@candidates) | the candidate moves |
//! | [`verify`] | a scenario's robot: gain, nonlinear verification ([`plan_for_scenario`]) |
//! | [`study`](mod@study) | the Table 7 study over distances and band widths |

pub mod band;
pub mod candidates;
pub mod model;
pub mod optimum;
pub mod study;
pub mod verify;

pub use band::{BandMap, BandTable, ConstantBand};
pub use candidates::{CandidateKind, candidates};
pub use model::{LinearRocking, residual_over_band};
pub use optimum::{all_moves, plan};
pub use study::{StudyRow, study};
pub use verify::{
    NonlinearCheck, PlanRequest, ScenarioPlan, nonlinear_residual, plan_for_scenario, scenario_gain,
};

use crate::error::{Error, ParameterError, require_positive};
use cableride_shaping::Command;

/// The move and its limits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MoveLimits {
    /// Rest-to-rest distance, m (> 0).
    pub distance: f64,
    /// Largest |velocity|, m/s (> 0).
    pub max_velocity: f64,
    /// Largest |acceleration|, m/s² (> 0).
    pub max_acceleration: f64,
    /// Largest jerk, m/s³ (> 0), or `None`. On the piecewise-constant grid it bounds each
    /// jump of the acceleration (including the first and last) by max_jerk × h.
    pub max_jerk: Option<f64>,
}

impl MoveLimits {
    /// Checks every limit.
    ///
    /// # Errors
    /// [`Error::Parameter`] naming `distance`, `max_velocity`, `max_acceleration` or
    /// `max_jerk` when it is not finite and > 0.
    pub fn validate(&self) -> Result<(), Error> {
        require_positive("distance", self.distance, "m")?;
        require_positive("max_velocity", self.max_velocity, "m/s")?;
        require_positive("max_acceleration", self.max_acceleration, "m/s²")?;
        if let Some(j) = self.max_jerk {
            require_positive("max_jerk", j, "m/s³")?;
        }
        Ok(())
    }

    /// Duration of the rigid-body time-optimal move (bang-coast-bang, or the triangle when
    /// v_max is not reached), s: no command within the limits is faster (a jerk limit only
    /// lengthens it).
    pub fn rigid_time_optimal(&self) -> f64 {
        let (d, v, a) = (self.distance, self.max_velocity, self.max_acceleration);
        if d < v * v / a {
            2.0 * (d / a).sqrt()
        } else {
            d / v + v / a
        }
    }
}

/// The residual tolerance.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ResidualTolerance {
    /// Rocking semi-amplitude after the stop, degrees (≥ 0).
    Degrees(f64),
    /// Dimensionless V: the residual relative to that of a single acceleration step of
    /// max_acceleration, G a_max (≥ 0).
    Dimensionless(f64),
}

impl ResidualTolerance {
    /// The tolerance in rad for gain `gain` (rad per m/s²) and `max_acceleration` (m/s²).
    ///
    /// # Errors
    /// [`Error::Parameter`] naming `residual_deg` or `residual_v` when negative or not finite.
    pub fn radians(self, gain: f64, max_acceleration: f64) -> Result<f64, Error> {
        let (name, value, unit) = match self {
            ResidualTolerance::Degrees(d) => ("residual_deg", d, "°"),
            ResidualTolerance::Dimensionless(v) => ("residual_v", v, ""),
        };
        if !(value.is_finite() && value >= 0.0) {
            return Err(ParameterError::new(name, value, unit, "[0, ∞)").into());
        }
        Ok(match self {
            ResidualTolerance::Degrees(d) => d.to_radians(),
            ResidualTolerance::Dimensionless(v) => v * gain * max_acceleration,
        })
    }
}

/// Numerical settings of the planner.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanOptions {
    /// Band samples carrying a residual cone (≥ 1; one sample for a zero-width band).
    pub band_samples: usize,
    /// Each result is checked on `check_density` × more band samples (≥ 1).
    pub check_density: usize,
    /// Grid intervals per period of the band's highest frequency (≥ 1).
    pub intervals_per_period: f64,
    /// Grid intervals per acceleration phase of the rigid move (v_max/a_max, or √(d/a_max)
    /// for a triangle), > 0: the grid resolves the bangs as well as the band.
    pub intervals_per_ramp: f64,
    /// Most grid intervals (the grid coarsens beyond, ≥ 8).
    pub max_intervals: usize,
    /// Bisection stops when the bracket is narrower than this, s (> 0); `None`: 1/48 of the
    /// shortest period.
    pub duration_resolution_s: Option<f64>,
    /// Longest duration tried before the tolerance is declared infeasible, s; `None`: the
    /// rigid-body time plus 20 periods of the band's lowest frequency.
    pub max_duration_s: Option<f64>,
    /// Re-linearisations of a position-dependent band (ω frozen along the previous solution's
    /// path), ≥ 1; a constant band needs one.
    pub linearisation_passes: usize,
}

impl Default for PlanOptions {
    fn default() -> Self {
        Self {
            band_samples: 64,
            check_density: 10,
            intervals_per_period: 12.0,
            intervals_per_ramp: 2.0,
            max_intervals: 400,
            duration_resolution_s: None,
            max_duration_s: None,
            linearisation_passes: 4,
        }
    }
}

impl PlanOptions {
    fn validate(&self) -> Result<(), Error> {
        if self.band_samples == 0 || self.band_samples > 100_000 {
            return Err(ParameterError::new(
                "band_samples",
                self.band_samples as f64,
                "",
                "[1, 100000]",
            )
            .into());
        }
        if self.check_density == 0 || self.check_density > 1000 {
            return Err(ParameterError::new(
                "check_density",
                self.check_density as f64,
                "",
                "[1, 1000]",
            )
            .into());
        }
        require_positive("intervals_per_period", self.intervals_per_period, "")?;
        require_positive("intervals_per_ramp", self.intervals_per_ramp, "")?;
        if !(8..=20_000).contains(&self.max_intervals) {
            return Err(ParameterError::new(
                "max_intervals",
                self.max_intervals as f64,
                "",
                "[8, 20000]",
            )
            .into());
        }
        if let Some(r) = self.duration_resolution_s {
            require_positive("duration_resolution_s", r, "s")?;
        }
        if let Some(m) = self.max_duration_s {
            require_positive("max_duration_s", m, "s")?;
        }
        if self.linearisation_passes == 0 || self.linearisation_passes > 100 {
            return Err(ParameterError::new(
                "linearisation_passes",
                self.linearisation_passes as f64,
                "",
                "[1, 100]",
            )
            .into());
        }
        Ok(())
    }
}

/// One planning problem.
#[derive(Clone, Copy)]
pub struct PlanProblem<'a> {
    /// The move.
    pub limits: MoveLimits,
    /// The band (possibly depending on position).
    pub band: &'a dyn BandMap,
    /// The linear model's gain and damping.
    pub plant: LinearRocking,
    /// The tolerance.
    pub tolerance: ResidualTolerance,
    /// Numerical settings.
    pub options: PlanOptions,
}

impl core::fmt::Debug for PlanProblem<'_> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("PlanProblem")
            .field("limits", &self.limits)
            .field("band_at_start", &self.band.band_hz(0.0))
            .field("plant", &self.plant)
            .field("tolerance", &self.tolerance)
            .field("options", &self.options)
            .finish()
    }
}

/// A planned move: the optimum or a candidate.
#[derive(Debug, Clone, PartialEq)]
pub struct PlannedMove {
    /// Short name: `optimum`, `bcb`, `bcb+zv`, …, `bcb+si`, `bcb-tuned`.
    pub name: String,
    /// What it is.
    pub kind: CandidateKind,
    /// The acceleration command (from t = 0, m/s²).
    pub command: Command,
    /// Duration (last step), s.
    pub duration_s: f64,
    /// Largest linear residual over the check samples (band samples × check density), rad.
    pub worst_residual_rad: f64,
    /// Band frequency at the start of the move where that worst case occurs, Hz.
    pub worst_frequency_hz: f64,
    /// Largest |acceleration| of the command, m/s².
    pub peak_acceleration: f64,
    /// Largest |velocity| of the command, m/s.
    pub peak_velocity: f64,
    /// Whether the command keeps the limits (|a| ≤ a_max, |v| ≤ v_max, 1e-6 relative slack;
    /// under a jerk limit, only the grid optimum, whose jumps are ≤ j_max h).
    pub within_limits: bool,
    /// Whether the worst residual meets the tolerance.
    pub meets_tolerance: bool,
}

/// Where the returned optimum comes from.
#[derive(Debug, Clone, PartialEq)]
pub enum OptimumSource {
    /// The bisected conic solution on the time grid.
    Grid {
        /// Grid intervals of the returned solution.
        intervals: usize,
        /// Conic solves used.
        solves: usize,
    },
    /// A candidate (named) was faster than the grid solution (or the grid found none in time),
    /// and meets the tolerance within the limits: it is returned as the optimum.
    Candidate {
        /// The candidate's name.
        name: String,
        /// The grid solution's duration, s (NaN if the grid found none up to the candidate).
        grid_duration_s: f64,
        /// Conic solves used.
        solves: usize,
    },
}

/// A plan: the optimum first, the candidates beside it.
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    /// The minimum-duration command found that meets the tolerance.
    pub optimum: PlannedMove,
    /// Where it comes from.
    pub source: OptimumSource,
    /// The candidates, in a fixed order (unshaped, tuned, the shapers, SI).
    pub candidates: Vec<PlannedMove>,
    /// The tolerance, rad.
    pub tolerance_rad: f64,
    /// The rigid-body time-optimal duration (a lower bound), s.
    pub lower_bound_s: f64,
}

impl Plan {
    /// The fastest candidate within the limits that meets the tolerance.
    pub fn best_candidate(&self) -> Option<&PlannedMove> {
        self.candidates
            .iter()
            .filter(|c| c.within_limits && c.meets_tolerance)
            .min_by(|a, b| a.duration_s.total_cmp(&b.duration_s))
    }
}

/// Relative slack of the limit checks (the solver meets its constraints to ~1e-9).
pub const LIMIT_SLACK: f64 = 1e-6;

/// Absolute slack of the tolerance check in units of G a_max (the conic solver's accuracy):
/// a residual of 1e-7 G a_max (6e-7° for Table 7) counts as zero.
pub const RESIDUAL_SLACK_V: f64 = 1e-7;

/// Evaluates `command` as a [`PlannedMove`] of `problem`.
pub(crate) fn assess(
    problem: &PlanProblem<'_>,
    name: String,
    kind: CandidateKind,
    command: Command,
    tolerance_rad: f64,
) -> PlannedMove {
    let samples = check_samples(&problem.options, problem.band);
    let (worst, u) = model::worst_residual(problem.band, samples, problem.plant, &command);
    let (lo, hi) = problem.band.band_hz(0.0);
    let (peak_a, peak_v) = peaks(&command);
    let l = &problem.limits;
    // A candidate's acceleration steps are instantaneous: no jump bound of a grid interval
    // applies to them, so under a jerk limit only the grid optimum (jumps ≤ j_max h) counts.
    let jerk_ok = l.max_jerk.is_none() || kind == CandidateKind::Optimum;
    let within_limits = peak_a <= l.max_acceleration * (1.0 + LIMIT_SLACK)
        && peak_v <= l.max_velocity * (1.0 + LIMIT_SLACK)
        && jerk_ok;
    PlannedMove {
        name,
        kind,
        duration_s: command.end_time(),
        command,
        worst_residual_rad: worst,
        worst_frequency_hz: lo + u * (hi - lo),
        peak_acceleration: peak_a,
        peak_velocity: peak_v,
        within_limits,
        meets_tolerance: meets(worst, tolerance_rad, problem),
    }
}

/// Whether `residual` (rad) meets `tolerance_rad`, with the solver's slack.
pub(crate) fn meets(residual: f64, tolerance_rad: f64, problem: &PlanProblem<'_>) -> bool {
    residual
        <= tolerance_rad * (1.0 + 1e-9)
            + RESIDUAL_SLACK_V * problem.plant.gain_rad_per_m_s2 * problem.limits.max_acceleration
}

/// Check samples: band samples × density (one for a zero-width constant band).
pub(crate) fn check_samples(options: &PlanOptions, band: &dyn BandMap) -> usize {
    let (lo, hi) = band.band_hz(0.0);
    if band.is_constant() && lo == hi {
        1
    } else {
        (options.band_samples.max(2) - 1) * options.check_density + 1
    }
}

/// Largest |a| and |v| of a command (v is extremal at steps, where a changes sign).
fn peaks(command: &Command) -> (f64, f64) {
    let mut peak_a: f64 = 0.0;
    let mut peak_v: f64 = 0.0;
    let (mut a, mut v, mut t) = (0.0, 0.0, 0.0);
    for s in command.steps() {
        v += a * (s.time_s - t);
        t = s.time_s;
        a += s.delta_acceleration;
        peak_a = peak_a.max(a.abs());
        peak_v = peak_v.max(v.abs());
    }
    (peak_a, peak_v)
}

#[cfg(test)]
mod tests;
