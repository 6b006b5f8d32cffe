//! The conic formulation at a fixed duration and the bisection on the duration (see
//! docs/planning.md for the derivation).
//!
//! Variables x = (a_0 … a_{N−1}, v_1 … v_{N−1}, t): the acceleration on each of N grid
//! intervals of length h = T/N, the velocity at the inner grid points, and the worst residual
//! t in units of G a_max. Constraints (clarabel's form A x + s = b, s in a cone):
//!
//! * zero cone: v_j = v_{j−1} + h a_{j−1} (v_0 = 0), v_N = 0, Σ_k (h v_k + h² a_k / 2) = d;
//! * non-negative cone: |a_k| ≤ a_max, |v_j| ≤ v_max (v is piecewise linear, so its grid
//!   values bound it), and with a jerk limit |a_k − a_{k−1}| ≤ j_max h (a_{−1} = a_N = 0);
//! * one second-order cone per band sample: ‖M_i a‖ ≤ t, M_i the two response rows of
//!   [`super::model`] scaled by 1/(G a_max).
//!
//! Objective: minimise t. The problem is convex, so the solver's t* is the best residual at
//! the sampled frequencies for this T; T is feasible when the solution meets the tolerance at
//! the check samples (10× denser). Bisection between the rigid-body lower bound and an upper
//! bound (the best candidate meeting the tolerance, or growing multiples of the period).

use super::band::{check_band, sample_fractions};
use super::model::{grid_command, response_rows, worst_residual};
use super::{
    CandidateKind, OptimumSource, Plan, PlanProblem, PlannedMove, assess, candidates,
    check_samples, meets,
};
use crate::error::{Error, ParameterError, format_value};
use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettingsBuilder, DefaultSolver, IPSolver, SolverStatus, SupportedConeT,
};

/// Plans `problem`: the optimum and the candidates.
///
/// # Errors
/// [`Error::Parameter`] for invalid limits, tolerance or options (named), band errors from
/// ([`Error::PlanBandReversed`], out-of-range edges) at the start, middle or end of the move, and [`Error::PlanInfeasible`] (with the
/// best residual achieved) when no command up to the longest duration tried meets the
/// tolerance.
pub fn plan(problem: &PlanProblem<'_>) -> Result<Plan, Error> {
    let l = problem.limits;
    l.validate()?;
    problem.options.validate()?;
    require_plant(problem)?;
    let band = problem.band;
    for s in [0.0, 0.5 * l.distance, l.distance] {
        let (lo, hi) = band.band_hz(s);
        check_band(lo, hi, Some(s))?;
    }
    let tolerance_rad = problem
        .tolerance
        .radians(problem.plant.gain_rad_per_m_s2, l.max_acceleration)?;
    let lower = l.rigid_time_optimal();
    let geometry = BandGeometry::of(problem);
    // The grid needs `intervals_per_period` intervals per period of the highest band
    // frequency; beyond the largest grid allowed (20 000 intervals at the rigid-body time) no
    // grid can represent the band, and the solves would only fail slowly.
    let finest_grid = lower / geometry.min_period * problem.options.intervals_per_period;
    if finest_grid > MAX_GRID_INTERVALS {
        let resolvable_hz = MAX_GRID_INTERVALS / (lower * problem.options.intervals_per_period);
        return Err(ParameterError::new(
            "band_high_hz",
            geometry.max_hz,
            "Hz",
            format!(
                "(0, {}] Hz for this {} s move (a grid of at most {} intervals, {} per period)",
                format_value(resolvable_hz),
                format_value(lower),
                MAX_GRID_INTERVALS,
                problem.options.intervals_per_period
            ),
        )
        .into());
    }
    let candidates = candidates(problem, tolerance_rad)?;
    let best_candidate = candidates
        .iter()
        .filter(|c| c.within_limits && c.meets_tolerance)
        .min_by(|a, b| a.duration_s.total_cmp(&b.duration_s))
        .cloned();
    let resolution = problem
        .options
        .duration_resolution_s
        .unwrap_or(geometry.min_period / 48.0);
    let max_duration = problem
        .options
        .max_duration_s
        .unwrap_or(lower + 20.0 * geometry.max_period);
    // A search bound below the rigid-body time can try nothing: refuse it, naming the bound.
    if max_duration < lower {
        return Err(ParameterError::new(
            "max_duration_s",
            max_duration,
            "s",
            format!(
                "[{}, ∞) (the rigid-body time of this move)",
                format_value(lower)
            ),
        )
        .into());
    }
    let mut search = Search {
        problem,
        geometry,
        tolerance_rad,
        solves: 0,
    };

    // The rigid-body time-optimal move is unique (bang-coast-bang): the grid can only tie
    // it, and only if it meets the tolerance itself, so T = lower is decided without a solve.
    let mut best_infeasible: Option<Attempt> = None;
    let mut lo_t = lower;
    // g(T_rigid) is known: the only command of that duration is the unshaped move.
    let mut lo_g = candidates[0].worst_residual_rad - search.allowed();
    let unshaped_meets = candidates[0].within_limits && candidates[0].meets_tolerance;
    let allowed = search.allowed();
    // A residual far below the tolerance (zero for one frequency, whenever reachable)
    // says little about where the boundary is: floor the ratio at 1e-3.
    let log_ratio = |g: f64| ((g + allowed) / allowed).max(1e-3).ln();
    let floor_excess = allowed * 1e-3 - allowed;
    // The feasible end of the bracket: its duration, its excess g, the grid attempt there
    // (`None` while it is a candidate's), and the grid size N of the whole search.
    let mut upper: Option<(f64, f64, Option<Attempt>, usize)> = None;
    if !unshaped_meets {
        match &best_candidate {
            // A candidate meeting the tolerance bounds the optimum from above without a
            // solve: the grid, freer than any shaped bang-coast-bang, leaves a residual far
            // below the tolerance there (its excess is taken at the floor), and if no grid
            // attempt below it is feasible, the candidate is the answer.
            Some(c) if c.duration_s <= max_duration => {
                let t = c.duration_s;
                upper = Some((t, floor_excess, None, search.intervals(t)));
            }
            _ => {
                // Otherwise growing steps past the lower bound up to max_duration.
                let mut step = geometry.max_period;
                let mut t = match &best_candidate {
                    Some(_) => max_duration,
                    None => (lower + step).min(max_duration),
                };
                loop {
                    let n = search.intervals(t);
                    let at = search.attempt(t, n)?;
                    if at.feasible {
                        upper = Some((t, at.excess, Some(at), n));
                        break;
                    }
                    lo_t = t;
                    lo_g = at.excess;
                    best_infeasible = Some(at);
                    if t >= max_duration || best_candidate.is_some() {
                        break;
                    }
                    step *= 2.0;
                    t = (t + step).min(max_duration);
                }
            }
        }
    }
    let mut feasible: Option<Attempt> = None;
    if let Some((mut hi_t, mut hi_g, hi_at, n)) = upper {
        // Illinois regula falsi on the logarithm of worst residual / allowed (the residual
        // falls by orders of magnitude across the bracket), on a fixed grid of N intervals
        // (h = T/N, so the family is continuous in T); bisection while g(lo) is unknown (the
        // solver found no command) or after two steps on one side. Stops when the bracket is
        // below the resolution or the feasible end is within 2 % of the tolerance.
        feasible = hi_at;
        let mut side = 0i8;
        let mut repeats = 0;
        while hi_t - lo_t > resolution && hi_g < -0.02 * allowed {
            let width = hi_t - lo_t;
            // Regula falsi stalls on one side when g jumps (a zero tolerance): bisect after
            // two steps on the same side.
            let mut t = if lo_g.is_finite() && repeats < 2 {
                // Aim 1 % inside the tolerance, so a step that lands close lands feasible
                // (within the 2 % stop) rather than just outside.
                let aim = 0.99_f64.ln();
                let (gl, gh) = (log_ratio(lo_g) - aim, log_ratio(hi_g) - aim);
                (lo_t * gh - hi_t * gl) / (gh - gl)
            } else {
                0.5 * (lo_t + hi_t)
            };
            t = t.clamp(lo_t + 0.05 * width, hi_t - 0.05 * width);
            let at = search.attempt(t, n)?;
            let new_side = if at.feasible { 1 } else { -1 };
            repeats = if new_side == side { repeats + 1 } else { 0 };
            if at.feasible {
                hi_t = t;
                hi_g = at.excess;
                feasible = Some(at);
                if side == 1 {
                    lo_g = halve_log(lo_g, allowed);
                }
            } else {
                lo_t = t;
                lo_g = at.excess;
                best_infeasible = Some(at);
                if side == -1 {
                    hi_g = halve_log(hi_g, allowed);
                }
            }
            side = new_side;
        }
    }

    let grid = feasible.map(|at| {
        let intervals = at.accelerations.len();
        let command = grid_command(&at.accelerations, at.h);
        (
            assess(
                problem,
                "optimum".into(),
                CandidateKind::Optimum,
                command,
                tolerance_rad,
            ),
            intervals,
        )
    });
    let solves = search.solves;
    let (optimum, source) = match (grid, best_candidate) {
        (Some((g, _)), Some(c)) if c.duration_s < g.duration_s => {
            let grid_duration_s = g.duration_s;
            (
                c.clone(),
                OptimumSource::Candidate {
                    name: c.name,
                    grid_duration_s,
                    solves,
                },
            )
        }
        (Some((g, intervals)), _) => (g, OptimumSource::Grid { intervals, solves }),
        (None, Some(c)) => (
            c.clone(),
            OptimumSource::Candidate {
                name: c.name,
                grid_duration_s: f64::NAN,
                solves,
            },
        ),
        (None, None) => {
            let best = best_infeasible.map_or(f64::NAN, |a| a.worst_rad);
            let unit_deg = matches!(problem.tolerance, super::ResidualTolerance::Degrees(_));
            let scale = if unit_deg {
                1.0_f64.to_degrees()
            } else {
                1.0 / (problem.plant.gain_rad_per_m_s2 * l.max_acceleration)
            };
            return Err(Error::PlanInfeasible {
                tolerance: tolerance_rad * scale,
                best_achievable: best * scale,
                unit: if unit_deg { "°" } else { "(V)" },
                max_duration_s: max_duration,
            });
        }
    };
    let mut optimum = optimum;
    optimum.name = "optimum".into();
    Ok(Plan {
        optimum,
        source,
        candidates,
        tolerance_rad,
        lower_bound_s: lower,
    })
}

/// The excess g whose log ratio ln((g + allowed)/allowed) is half that of `g` (Illinois's
/// halving, in the log space the regula falsi works in).
fn halve_log(g: f64, allowed: f64) -> f64 {
    let ratio = ((g + allowed) / allowed).max(1e-300);
    allowed * ratio.sqrt() - allowed
}

fn require_plant(problem: &PlanProblem<'_>) -> Result<(), Error> {
    crate::error::require_positive("gain", problem.plant.gain_rad_per_m_s2, "rad/(m/s²)")?;
    let z = problem.plant.damping;
    if !(z.is_finite() && (0.0..1.0).contains(&z)) {
        return Err(crate::error::ParameterError::new("damping", z, "", "[0, 1)").into());
    }
    Ok(())
}

/// Periods of the band's extreme frequencies (at the start, middle and end of the move).
#[derive(Debug, Clone, Copy)]
struct BandGeometry {
    /// Highest band frequency along the move, Hz.
    max_hz: f64,
    min_period: f64,
    max_period: f64,
}

impl BandGeometry {
    fn of(problem: &PlanProblem<'_>) -> Self {
        let d = problem.limits.distance;
        let (mut f_min, mut f_max) = (f64::INFINITY, 0.0_f64);
        for k in 0..=16 {
            let (lo, hi) = problem.band.band_hz(d * f64::from(k) / 16.0);
            f_min = f_min.min(lo);
            f_max = f_max.max(hi);
        }
        Self {
            max_hz: f_max,
            min_period: 1.0 / f_max,
            max_period: 1.0 / f_min,
        }
    }
}

/// Largest grid any plan may use (the bound of `PlanOptions::max_intervals`).
const MAX_GRID_INTERVALS: f64 = 20_000.0;

/// The result of one fixed-duration attempt.
#[derive(Debug, Clone)]
struct Attempt {
    feasible: bool,
    accelerations: Vec<f64>,
    h: f64,
    /// Worst residual at the check samples, rad (∞ if the solver found no command).
    worst_rad: f64,
    /// `worst_rad` minus the allowed residual (tolerance and slack), rad.
    excess: f64,
}

struct Search<'p, 'a> {
    problem: &'p PlanProblem<'a>,
    geometry: BandGeometry,
    tolerance_rad: f64,
    solves: usize,
}

impl Search<'_, '_> {
    /// The residual that still counts as meeting the tolerance, rad.
    fn allowed(&self) -> f64 {
        let p = self.problem;
        self.tolerance_rad * (1.0 + 1e-9)
            + super::RESIDUAL_SLACK_V * p.plant.gain_rad_per_m_s2 * p.limits.max_acceleration
    }

    fn intervals(&self, duration: f64) -> usize {
        let o = &self.problem.options;
        let l = &self.problem.limits;
        // The rigid move's acceleration phase (v/a, or √(d/a) for a triangle) must be
        // resolved too, or the grid alone adds up to an interval to each bang.
        let ramp =
            (l.max_velocity / l.max_acceleration).min((l.distance / l.max_acceleration).sqrt());
        let h =
            (self.geometry.min_period / o.intervals_per_period).min(ramp / o.intervals_per_ramp);
        let n = (duration / h).ceil();
        (n as usize).clamp(8, o.max_intervals)
    }

    /// Solves at duration `duration` (re-linearising a position-dependent band) and checks
    /// the result on the check samples.
    fn attempt(&mut self, duration: f64, n: usize) -> Result<Attempt, Error> {
        let p = self.problem;
        let h = duration / n as f64;
        let d = p.limits.distance;
        // First linearisation: constant speed along the move.
        let mut positions: Vec<f64> = (0..n).map(|k| d * (k as f64 + 0.5) / n as f64).collect();
        let passes = if p.band.is_constant() {
            1
        } else {
            p.options.linearisation_passes
        };
        let mut accelerations = None;
        for _ in 0..passes {
            self.solves += 1;
            let Some(a) = solve_fixed(p, h, &positions)? else {
                break;
            };
            positions = mid_positions(&a, h);
            accelerations = Some(a);
        }
        let Some(accelerations) = accelerations else {
            return Ok(Attempt {
                feasible: false,
                accelerations: Vec::new(),
                h,
                worst_rad: f64::INFINITY,
                excess: f64::INFINITY,
            });
        };
        let samples = check_samples(&p.options, p.band);
        let worst = if p.band.is_constant() {
            grid_worst_residual(p, samples, &accelerations, h)
        } else {
            worst_residual(p.band, samples, p.plant, &grid_command(&accelerations, h)).0
        };
        Ok(Attempt {
            feasible: meets(worst, self.tolerance_rad, p),
            accelerations,
            h,
            worst_rad: worst,
            excess: worst - self.allowed(),
        })
    }
}

/// Worst residual (rad) of the grid command `a` (intervals of `h` s) over `samples` band
/// samples of a constant band: the state propagated interval by interval with the exact
/// transition matrix (no trigonometry per interval; the same numbers as the closed form of
/// [`crate::robot::linear`] to rounding).
fn grid_worst_residual(problem: &PlanProblem<'_>, samples: usize, a: &[f64], h: f64) -> f64 {
    let (lo, hi) = problem.band.band_hz(0.0);
    let g = problem.plant.gain_rad_per_m_s2;
    sample_fractions(samples)
        .into_iter()
        .map(|u| {
            let omega = 2.0 * core::f64::consts::PI * (lo + u * (hi - lo));
            let phi = super::model::transition(omega, problem.plant.damping, h);
            let (mut x0, mut x1) = (0.0, 0.0);
            for &ak in a {
                let xe = -g * ak;
                let d0 = x0 - xe;
                let next0 = xe + phi[0] * d0 + phi[1] * x1;
                x1 = phi[2] * d0 + phi[3] * x1;
                x0 = next0;
            }
            x0.hypot(x1 / omega)
        })
        .fold(0.0, f64::max)
}

/// Mid-interval positions of the grid profile `a` (m).
fn mid_positions(a: &[f64], h: f64) -> Vec<f64> {
    let (mut s, mut v) = (0.0, 0.0);
    a.iter()
        .map(|&ak| {
            let mid = s + v * 0.5 * h + ak * h * h / 8.0;
            s += v * h + 0.5 * ak * h * h;
            v += ak * h;
            mid
        })
        .collect()
}

/// Builds and solves the conic problem on N = `positions.len()` intervals of `h` seconds;
/// `None` when the solver reports it infeasible (T below what the limits allow).
fn solve_fixed(
    problem: &PlanProblem<'_>,
    h: f64,
    positions: &[f64],
) -> Result<Option<Vec<f64>>, Error> {
    let l = problem.limits;
    let n = positions.len();
    let fractions = if problem.band.is_constant() && {
        let (lo, hi) = problem.band.band_hz(0.0);
        lo == hi
    } {
        vec![0.0]
    } else {
        sample_fractions(problem.options.band_samples.max(2))
    };
    let rows = response_rows(
        problem.band,
        &fractions,
        problem.plant,
        h,
        positions,
        l.distance,
    );
    // The residual rows of all samples are nearly dependent (smooth in frequency): factor
    // them as R = L Q with Q orthonormal (r × N, r ≪ 2 × samples) and give the solver z = Q a
    // as r extra variables, so each cone row is short (r entries of L) instead of N.
    let scale = 1.0 / (problem.plant.gain_rad_per_m_s2 * l.max_acceleration);
    let flat: Vec<Vec<f64>> = rows
        .into_iter()
        .flatten()
        .map(|r| r.into_iter().map(|m| m * scale).collect())
        .collect();
    let (basis, coefficients) = low_rank(&flat, RANK_TOLERANCE);
    let r = basis.len();
    // Variable layout: a_k at k, v_j (j = 1..N−1) at N + j − 1, t at 2N − 1, z at 2N + i.
    let nv = 2 * n + r;
    let a_col = |k: usize| k;
    let v_col = |j: usize| n + j - 1;
    let t_col = 2 * n - 1;
    let z_col = |i: usize| 2 * n + i;
    let mut tri = Triplets::default();
    let mut b = Vec::new();
    let mut cones = Vec::new();
    // Zero cone.
    let zero_start = b.len();
    for j in 1..n {
        // v_j − v_{j−1} − h a_{j−1} = 0.
        tri.push(b.len(), v_col(j), 1.0);
        if j > 1 {
            tri.push(b.len(), v_col(j - 1), -1.0);
        }
        tri.push(b.len(), a_col(j - 1), -h);
        b.push(0.0);
    }
    // v_N = v_{N−1} + h a_{N−1} = 0.
    if n > 1 {
        tri.push(b.len(), v_col(n - 1), 1.0);
    }
    tri.push(b.len(), a_col(n - 1), h);
    b.push(0.0);
    // Position: Σ_k h v_k + h²/2 a_k = d (v_0 = 0), scaled by 1/d.
    for k in 0..n {
        if k > 0 {
            tri.push(b.len(), v_col(k), h / l.distance);
        }
        tri.push(b.len(), a_col(k), 0.5 * h * h / l.distance);
    }
    b.push(1.0);
    // z_i − q_i · a = 0.
    for (i, q) in basis.iter().enumerate() {
        tri.push(b.len(), z_col(i), 1.0);
        for (k, &qk) in q.iter().enumerate() {
            if qk != 0.0 {
                tri.push(b.len(), a_col(k), -qk * l.max_acceleration);
            }
        }
        b.push(0.0);
    }
    cones.push(SupportedConeT::ZeroConeT(b.len() - zero_start));
    // Non-negative cone: bounds, scaled to unit right-hand sides.
    let nonneg_start = b.len();
    for k in 0..n {
        for sign in [1.0, -1.0] {
            tri.push(b.len(), a_col(k), sign / l.max_acceleration);
            b.push(1.0);
        }
    }
    for j in 1..n {
        for sign in [1.0, -1.0] {
            tri.push(b.len(), v_col(j), sign / l.max_velocity);
            b.push(1.0);
        }
    }
    if let Some(jerk) = l.max_jerk {
        let jump = jerk * h;
        for k in 0..=n {
            for sign in [1.0, -1.0] {
                if k < n {
                    tri.push(b.len(), a_col(k), sign / jump);
                }
                if k > 0 {
                    tri.push(b.len(), a_col(k - 1), -sign / jump);
                }
                b.push(1.0);
            }
        }
    }
    cones.push(SupportedConeT::NonnegativeConeT(b.len() - nonneg_start));
    // One second-order cone per band sample: (t, L_i z), z in units of a_max.
    for pair in coefficients.chunks(2) {
        tri.push(b.len(), t_col, -1.0);
        b.push(0.0);
        for row in pair {
            for (i, &c) in row.iter().enumerate() {
                if c != 0.0 {
                    tri.push(b.len(), z_col(i), c);
                }
            }
            b.push(0.0);
        }
        cones.push(SupportedConeT::SecondOrderConeT(3));
    }
    let a_matrix = tri.into_csc(b.len(), nv);
    let p_matrix = CscMatrix::zeros((nv, nv));
    let mut q = vec![0.0; nv];
    q[t_col] = 1.0;
    let settings = DefaultSettingsBuilder::default()
        .verbose(false)
        // Feasibility is decided by the independent check on 10× denser samples, so the
        // solver needs only 1e-7 (its default 1e-8 costs two or three more iterations).
        .tol_gap_abs(1e-7)
        .tol_gap_rel(1e-7)
        .tol_feas(1e-7)
        .build()
        .map_err(|_| Error::PlanSolver {
            duration_s: h * n as f64,
            status: "invalid settings",
        })?;
    let mut solver =
        DefaultSolver::new(&p_matrix, &q, &a_matrix, &b, &cones, settings).map_err(|_| {
            Error::PlanSolver {
                duration_s: h * n as f64,
                status: "invalid problem data",
            }
        })?;
    solver.solve();
    match solver.solution.status {
        SolverStatus::Solved | SolverStatus::AlmostSolved => {
            let mut a = solver.solution.x[..n].to_vec();
            let free = snap(&mut a, l.max_acceleration);
            project_rest_to_rest(&mut a, &free, h, l.distance);
            Ok(Some(a))
        }
        // Infeasible (T below what the limits allow), or short of a solution at the accuracy
        // asked: this duration does not count as feasible rather than trust a half-converged
        // command (the search then moves up).
        SolverStatus::PrimalInfeasible
        | SolverStatus::AlmostPrimalInfeasible
        | SolverStatus::MaxIterations
        | SolverStatus::InsufficientProgress
        | SolverStatus::NumericalError => Ok(None),
        other => Err(Error::PlanSolver {
            duration_s: h * n as f64,
            status: status_name(other),
        }),
    }
}

fn status_name(status: SolverStatus) -> &'static str {
    match status {
        SolverStatus::Unsolved => "unsolved",
        SolverStatus::DualInfeasible | SolverStatus::AlmostDualInfeasible => "dual infeasible",
        SolverStatus::MaxTime => "time limit",
        SolverStatus::CallbackTerminated => "terminated",
        _ => "failed",
    }
}

/// Interior-point solutions sit a hair (~1e-8 a_max) inside their bounds: values within
/// 1e-6 a_max of ±a_max or 0 are set to it, so bang and coast phases are exact and steps do
/// not multiply. Returns which intervals were left free.
fn snap(a: &mut [f64], a_max: f64) -> Vec<bool> {
    const SNAP: f64 = 1e-6;
    a.iter_mut()
        .map(|ak| {
            for target in [a_max, -a_max, 0.0] {
                if (*ak - target).abs() <= SNAP * a_max {
                    *ak = target;
                    return false;
                }
            }
            true
        })
        .collect()
}

/// Makes a exactly rest-to-rest with the exact distance: the least-norm correction of the
/// free intervals in span{h, w}, w_k = h (T − (k + ½) h) the position weight of a_k. With
/// fewer than two free intervals every interval takes part.
fn project_rest_to_rest(a: &mut [f64], free: &[bool], h: f64, distance: f64) {
    let n = a.len();
    let big_t = n as f64 * h;
    let all = free.iter().filter(|&&f| f).count() < 2;
    let w: Vec<f64> = (0..n).map(|k| h * (big_t - (k as f64 + 0.5) * h)).collect();
    let (mut s11, mut s12, mut s22) = (0.0, 0.0, 0.0);
    let (mut r1, mut r2) = (0.0, 0.0);
    for k in 0..n {
        r1 += h * a[k];
        r2 += w[k] * a[k];
        if all || free[k] {
            s11 += h * h;
            s12 += h * w[k];
            s22 += w[k] * w[k];
        }
    }
    r2 -= distance;
    // Correction c_k = α h + β w_k on the free intervals, [s11 s12; s12 s22][α β] = −[r1 r2].
    let det = s11 * s22 - s12 * s12;
    if det.abs() <= 1e-14 * s11 * s22 {
        return;
    }
    let alpha = -(s22 * r1 - s12 * r2) / det;
    let beta = -(s11 * r2 - s12 * r1) / det;
    for k in 0..n {
        if all || free[k] {
            a[k] += alpha * h + beta * w[k];
        }
    }
}

/// Rows whose remainder after projection is below this fraction of the largest row norm are
/// taken as dependent (the dropped part changes a residual by at most 1e-10 G a_max per unit
/// a/a_max, far below [`super::RESIDUAL_SLACK_V`]).
const RANK_TOLERANCE: f64 = 1e-10;

/// Factors the rows R (m × N) as R ≈ L Q: Q (r × N) orthonormal rows found by modified
/// Gram–Schmidt with re-orthogonalisation, pivoting on the largest remainder; L = R Qᵀ (m × r).
/// Stops when every remainder is below `tolerance` × the largest row norm.
fn low_rank(rows: &[Vec<f64>], tolerance: f64) -> (Vec<Vec<f64>>, Vec<Vec<f64>>) {
    let norm = |v: &[f64]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
    let largest = rows.iter().map(|r| norm(r)).fold(0.0, f64::max);
    let mut remainder: Vec<Vec<f64>> = rows.to_vec();
    let mut basis: Vec<Vec<f64>> = Vec::new();
    if largest == 0.0 {
        return (basis, vec![Vec::new(); rows.len()]);
    }
    loop {
        let (pivot, size) = remainder
            .iter()
            .map(|r| norm(r))
            .enumerate()
            .fold((0, 0.0), |best, x| if x.1 > best.1 { x } else { best });
        if size <= tolerance * largest || basis.len() == rows[0].len() {
            break;
        }
        let mut q: Vec<f64> = remainder[pivot].iter().map(|x| x / size).collect();
        // Re-orthogonalise against the basis (twice is enough, Giraud et al. 2005).
        for _ in 0..2 {
            for e in &basis {
                let dot: f64 = q.iter().zip(e).map(|(a, b)| a * b).sum();
                for (qk, ek) in q.iter_mut().zip(e) {
                    *qk -= dot * ek;
                }
            }
            let nq = norm(&q);
            for qk in &mut q {
                *qk /= nq;
            }
        }
        for r in &mut remainder {
            let dot: f64 = r.iter().zip(&q).map(|(a, b)| a * b).sum();
            for (rk, qk) in r.iter_mut().zip(&q) {
                *rk -= dot * qk;
            }
        }
        basis.push(q);
    }
    let coefficients = rows
        .iter()
        .map(|r| {
            basis
                .iter()
                .map(|q| r.iter().zip(q).map(|(a, b)| a * b).sum())
                .collect()
        })
        .collect();
    (basis, coefficients)
}

#[derive(Default)]
struct Triplets {
    rows: Vec<usize>,
    cols: Vec<usize>,
    values: Vec<f64>,
}

impl Triplets {
    fn push(&mut self, row: usize, col: usize, value: f64) {
        self.rows.push(row);
        self.cols.push(col);
        self.values.push(value);
    }

    /// The m × n CSC matrix. Entries are pushed row by row with distinct columns in a row, so
    /// bucketing them by column in push order leaves every column's rows sorted: a counting
    /// sort, O(nnz), instead of the comparison sort of `new_from_triplets`.
    fn into_csc(self, m: usize, n: usize) -> CscMatrix<f64> {
        let mut colptr = vec![0usize; n + 1];
        for &c in &self.cols {
            colptr[c + 1] += 1;
        }
        for j in 0..n {
            colptr[j + 1] += colptr[j];
        }
        let mut next = colptr.clone();
        let nnz = self.values.len();
        let (mut rowval, mut nzval) = (vec![0usize; nnz], vec![0.0; nnz]);
        for ((&r, &c), &v) in self.rows.iter().zip(&self.cols).zip(&self.values) {
            rowval[next[c]] = r;
            nzval[next[c]] = v;
            next[c] += 1;
        }
        CscMatrix::new(m, n, colptr, rowval, nzval)
    }
}

/// The candidates and optimum as one list, optimum first (for reports).
pub fn all_moves(plan: &Plan) -> Vec<&PlannedMove> {
    core::iter::once(&plan.optimum)
        .chain(plan.candidates.iter())
        .collect()
}
