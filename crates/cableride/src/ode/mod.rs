//! Small explicit ODE integrators for low-dimensional models.
//!
//! A model implements [`System`] (y' = f(t, y) on a fixed-size state `[f64; N]`, kept on the
//! stack so a 2-state model costs a few nanoseconds per evaluation). Integrators live here,
//! apart from the models:
//!
//! - [`Method::DormandPrince54`]: the Dormand–Prince 5(4) pair (Dormand & Prince 1980,
//!   *J. Comput. Appl. Math.* 6, 19–26) with local extrapolation (the 5th-order solution is
//!   propagated), FSAL, adaptive steps and Hairer's 4th-order continuous extension (Hairer,
//!   Nørsett & Wanner, *Solving ODEs I*, 2nd ed., §II.5–II.6, code DOPRI5).
//! - [`Method::DormandPrince54Fixed`]: the same tableau on a fixed step (for order checks).
//! - [`Method::Rk4`]: classical 4th-order Runge–Kutta on a fixed step, with cubic Hermite dense
//!   output.
//!
//! [`integrate`] advances over one interval on which f is smooth. Callers with a
//! discontinuous input (a command's acceleration steps) call it once per smooth piece, so a
//! step never straddles a jump; [`Integration`] carries the step size and statistics across
//! those restarts. After each accepted step an observer receives a [`DenseStep`] that
//! interpolates the solution anywhere inside the step.

mod dop853;
mod dopri5;
pub mod rk4;

use crate::error::{Error, ParameterError, require_positive};
use core::cell::OnceCell;
use serde::{Deserialize, Serialize};

/// An ODE y' = f(t, y) with an `N`-component state.
pub trait System<const N: usize> {
    /// The derivative f(t, y).
    fn derivative(&self, t: f64, y: &[f64; N]) -> [f64; N];
}

/// Which integrator to use and how.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Method {
    /// Adaptive Dormand–Prince 5(4) with error control and dense output.
    DormandPrince54,
    /// Dormand–Prince 5th-order solution on a fixed step (no error control).
    DormandPrince54Fixed,
    /// Classical RK4 on a fixed step.
    Rk4,
    /// Adaptive Dormand–Prince 8(5,3) (Hairer's DOP853) with 7th-order dense output.
    Dop853,
}

/// Largest step budget [`Settings::max_steps`] may hold: 1e8 steps take minutes even in a
/// release build; a budget of 1e12 was an endless run in practice (issue 13, item 5).
pub const MAX_STEPS_LIMIT: u64 = 100_000_000;

/// Smallest [`Settings::absolute_tolerance`].
pub const MIN_ABSOLUTE_TOLERANCE: f64 = 1e-20;

/// Integrator settings.
///
/// | field | unit | domain | meaning |
/// |---|---|---|---|
/// | `relative_tolerance` | – | (0, 1) | per-step error tolerance relative to \|y\| (adaptive) |
/// | `absolute_tolerance` | state units | [1e-20, 1] | per-step absolute error tolerance (adaptive) |
/// | `fixed_step` | s | (0, ∞) | step of the fixed-step methods (shortened to hit interval ends) |
/// | `max_step` | s | (0, ∞] | upper bound on the adaptive step |
/// | `max_steps` | – | [1, 1e8] | budget of accepted + rejected steps over a whole integration |
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    /// The integrator.
    pub method: Method,
    /// Relative tolerance (adaptive method only).
    pub relative_tolerance: f64,
    /// Absolute tolerance (adaptive method only).
    pub absolute_tolerance: f64,
    /// Step of the fixed-step methods, s.
    pub fixed_step: f64,
    /// Largest adaptive step, s.
    pub max_step: f64,
    /// Largest number of steps (accepted + rejected) before giving up.
    pub max_steps: u64,
}

impl Settings {
    /// Checks every field against the domain in the type's table, naming the field.
    pub fn validate(&self) -> Result<(), ParameterError> {
        let rtol = self.relative_tolerance;
        if !(rtol.is_finite() && rtol > 0.0 && rtol < 1.0) {
            return Err(ParameterError::new(
                "relative_tolerance",
                rtol,
                "",
                "(0, 1)",
            ));
        }
        // Below 1e-20 the error estimate of a state of size 1 is pure round-off and the step
        // controller shrinks the step to zero (1e-300 ended in "step size 0 s", issue 13);
        // above 1 (rad) every error passes and the result is not a solution.
        crate::error::require_in_range(
            "absolute_tolerance",
            self.absolute_tolerance,
            "",
            (MIN_ABSOLUTE_TOLERANCE, 1.0),
        )?;
        require_positive("fixed_step", self.fixed_step, "s")?;
        if self.max_step.is_nan() || self.max_step <= 0.0 {
            return Err(ParameterError::new(
                "max_step",
                self.max_step,
                "s",
                "(0, ∞]",
            ));
        }
        if self.max_steps == 0 || self.max_steps > MAX_STEPS_LIMIT {
            return Err(ParameterError::new(
                "max_steps",
                self.max_steps as f64,
                "",
                format!("[1, {MAX_STEPS_LIMIT}]"),
            ));
        }
        Ok(())
    }
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            method: Method::DormandPrince54,
            relative_tolerance: 1e-9,
            absolute_tolerance: 1e-12,
            fixed_step: 1e-3,
            max_step: f64::INFINITY,
            max_steps: 1_000_000,
        }
    }
}

/// Counters of an integration.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
pub struct Statistics {
    /// Accepted steps.
    pub accepted_steps: u64,
    /// Rejected steps (error too large, step retried smaller).
    pub rejected_steps: u64,
    /// Evaluations of the right-hand side f.
    pub rhs_evaluations: u64,
    /// Smooth intervals integrated (restarts at input discontinuities + 1).
    pub intervals: u64,
}

pub use crate::error::IntegrationFailure;

/// One accepted step with its continuous extension. For x = (t − t0)/h the interpolant is
/// y0 + x (c0 + (1−x)(c1 + x (c2 + (1−x)(c3 + x (c4 + (1−x)(c5 + x c6)))))) (Hairer's
/// nested form: DOP853's CONTD8 uses all seven rows, DOPRI5's CONTD5 the first four, and with
/// only the first three it is the cubic Hermite interpolant through y0, y1, f0, f1). The
/// coefficients are computed on first use, so a step that is never interpolated costs
/// nothing extra (DOP853 needs three more evaluations of f for them).
pub struct DenseStep<'a, const N: usize> {
    /// Start time of the step, s.
    pub t0: f64,
    /// End time of the step, s.
    pub t1: f64,
    /// State at `t0`.
    pub y0: [f64; N],
    /// State at `t1`.
    pub y1: [f64; N],
    coefficients: OnceCell<[[f64; N]; 7]>,
    make: &'a dyn Fn() -> [[f64; N]; 7],
}

impl<const N: usize> DenseStep<'_, N> {
    fn rows(&self) -> &[[f64; N]; 7] {
        self.coefficients.get_or_init(|| (self.make)())
    }

    #[inline]
    fn nested(&self, x: f64, i: usize) -> f64 {
        let c = self.rows();
        let x1 = 1.0 - x;
        let mut v = c[6][i] * x;
        v = (v + c[5][i]) * x1;
        v = (v + c[4][i]) * x;
        v = (v + c[3][i]) * x1;
        v = (v + c[2][i]) * x;
        v = (v + c[1][i]) * x1;
        v = (v + c[0][i]) * x;
        self.y0[i] + v
    }

    fn fraction(&self, t: f64) -> f64 {
        let h = self.t1 - self.t0;
        if h > 0.0 { (t - self.t0) / h } else { 0.0 }
    }

    /// The interpolated state at time `t` (meant for t in [t0, t1]).
    pub fn eval(&self, t: f64) -> [f64; N] {
        let x = self.fraction(t);
        core::array::from_fn(|i| self.nested(x, i))
    }

    /// One component of the interpolated state at time `t`.
    pub fn eval_component(&self, t: f64, i: usize) -> f64 {
        self.nested(self.fraction(t), i)
    }
}

/// State carried across the smooth intervals of one integration: the next step size to try,
/// the statistics and the step budget.
#[derive(Debug, Clone)]
pub struct Integration {
    settings: Settings,
    next_step: Option<f64>,
    /// Counters so far.
    pub statistics: Statistics,
}

impl Integration {
    /// A fresh integration with `settings`.
    pub fn new(settings: Settings) -> Self {
        Self {
            settings,
            next_step: None,
            statistics: Statistics::default(),
        }
    }

    /// The settings.
    pub fn settings(&self) -> &Settings {
        &self.settings
    }
}

#[inline(always)]
pub(crate) fn axpy<const N: usize>(y: &[f64; N], h: f64, terms: &[(f64, &[f64; N])]) -> [f64; N] {
    core::array::from_fn(|i| {
        let mut s = 0.0;
        for (c, k) in terms {
            s += c * k[i];
        }
        y[i] + h * s
    })
}

/// Cubic Hermite rows through y0, y1 with slopes f0, f1 (the first three dense rows).
fn hermite_rows<const N: usize>(
    y0: &[f64; N],
    y1: &[f64; N],
    f0: &[f64; N],
    f1: &[f64; N],
    h: f64,
) -> [[f64; N]; 7] {
    let dy: [f64; N] = core::array::from_fn(|i| y1[i] - y0[i]);
    let mut rows = [[0.0; N]; 7];
    rows[0] = dy;
    rows[1] = core::array::from_fn(|i| h * f0[i] - dy[i]);
    rows[2] = core::array::from_fn(|i| 2.0 * dy[i] - h * (f0[i] + f1[i]));
    rows
}

fn all_finite<const N: usize>(y: &[f64; N]) -> bool {
    y.iter().all(|v| v.is_finite())
}

/// The error-weighted RMS norm √(mean((e_i / (atol + rtol max(|y_i|, |ŷ_i|)))²)).
fn weighted_rms<const N: usize>(
    e: &[f64; N],
    y: &[f64; N],
    y_new: &[f64; N],
    rtol: f64,
    atol: f64,
) -> f64 {
    let mut sum = 0.0;
    for i in 0..N {
        let r = e[i] / (atol + rtol * y[i].abs().max(y_new[i].abs()));
        sum += r * r;
    }
    (sum / N as f64).sqrt()
}

/// Integrates `system` from (`t0`, `y0`) to `t_end` (> t0; f must be smooth on the open
/// interval), calling `observer` after every accepted step. Returns the state at `t_end`.
pub fn integrate<const N: usize, S: System<N>>(
    system: &S,
    t0: f64,
    y0: [f64; N],
    t_end: f64,
    run: &mut Integration,
    mut observer: impl FnMut(&DenseStep<'_, N>),
) -> Result<[f64; N], Error> {
    run.statistics.intervals += 1;
    if t_end.is_nan() || t_end <= t0 {
        return Ok(y0);
    }
    let settings = run.settings;
    let mut t = t0;
    let mut y = y0;
    let mut f = system.derivative(t, &y);
    run.statistics.rhs_evaluations += 1;
    let budget_used = |s: &Statistics| s.accepted_steps + s.rejected_steps >= settings.max_steps;
    match settings.method {
        Method::Rk4 | Method::DormandPrince54Fixed => {
            let n = ((t_end - t0) / settings.fixed_step).ceil().max(1.0);
            let h = (t_end - t0) / n;
            let n = n as u64;
            for i in 0..n {
                if budget_used(&run.statistics) {
                    return Err(Error::Integration(IntegrationFailure::TooManySteps {
                        max_steps: settings.max_steps,
                        time: t,
                    }));
                }
                let t_next = if i + 1 == n {
                    t_end
                } else {
                    t0 + (i + 1) as f64 * h
                };
                let hh = t_next - t;
                let (y_new, f_new, stages) = if settings.method == Method::Rk4 {
                    let y_new = rk4::step_fixed(system, t, &y, &f, hh);
                    let f_new = system.derivative(t_next, &y_new);
                    run.statistics.rhs_evaluations += 4;
                    (y_new, f_new, None)
                } else {
                    let (y_new, f_new, _, k) = dopri5::step(system, t, &y, &f, hh);
                    run.statistics.rhs_evaluations += 6;
                    (y_new, f_new, Some(k))
                };
                if !all_finite(&y_new) {
                    return Err(Error::Integration(IntegrationFailure::NonFinite {
                        time: t_next,
                    }));
                }
                run.statistics.accepted_steps += 1;
                let make = || match &stages {
                    Some(k) => dopri5::dense(&y, &y_new, k, hh),
                    None => hermite_rows(&y, &y_new, &f, &f_new, hh),
                };
                observer(&DenseStep {
                    t0: t,
                    t1: t_next,
                    y0: y,
                    y1: y_new,
                    coefficients: OnceCell::new(),
                    make: &make,
                });
                t = t_next;
                y = y_new;
                f = f_new;
            }
            Ok(y)
        }
        Method::DormandPrince54 | Method::Dop853 => {
            let high_order = settings.method == Method::Dop853;
            // Step-size exponent 1/(q+1) with q the order of the error estimate (Hairer).
            let exponent = if high_order { -1.0 / 8.0 } else { -1.0 / 5.0 };
            let (min_factor, max_factor) = if high_order {
                (0.333, 6.0)
            } else {
                (0.2, 10.0)
            };
            let rtol = settings.relative_tolerance;
            let atol = settings.absolute_tolerance;
            let max_step = settings.max_step;
            let mut h = if let Some(h) = run.next_step {
                h
            } else {
                let order = if high_order { 8.0 } else { 5.0 };
                let h = initial_step(system, t, &y, &f, rtol, atol, order);
                run.statistics.rhs_evaluations += 1;
                h
            }
            .min(max_step);
            let mut last_rejected = false;
            // ln of the previous accepted error norm, for the PI step-size controller.
            // (Floored at 1e-4, Hairer's facold floor.)
            const LN_MIN_ERROR: f64 = -9.210340371976182; // ln 1e-4
            let mut ln_previous_error = LN_MIN_ERROR;
            loop {
                if budget_used(&run.statistics) {
                    return Err(Error::Integration(IntegrationFailure::TooManySteps {
                        max_steps: settings.max_steps,
                        time: t,
                    }));
                }
                let remaining = t_end - t;
                // Stretch a step by up to 1 % rather than leave a sliver at the end.
                let last = h >= remaining * 0.99;
                let hh = if last { remaining } else { h };
                // A shrinking step below round-off means trouble; a short final step does not.
                if !last && hh <= 4.0 * f64::EPSILON * t.abs().max(1.0) {
                    return Err(Error::Integration(IntegrationFailure::StepTooSmall {
                        step: hh,
                        time: t,
                    }));
                }
                let (y_new, f_new, error_norm, stages) = if high_order {
                    let (y_new, k, err5, err3) = dop853::step(system, t, &y, &f, hh);
                    run.statistics.rhs_evaluations += 12;
                    // Hairer's DOP853 combined estimate: ‖e5‖² / √(‖e5‖² + 0.01 ‖e3‖²).
                    let e5 = weighted_rms(&err5, &y, &y_new, rtol, atol);
                    let e3 = weighted_rms(&err3, &y, &y_new, rtol, atol);
                    let denom = e5 * e5 + 0.01 * e3 * e3;
                    let norm = if denom > 0.0 {
                        hh.abs() * e5 * e5 / denom.sqrt()
                    } else {
                        0.0
                    };
                    (y_new, k[12], norm, Stages::Dop853(k))
                } else {
                    let (y_new, f_new, err, k) = dopri5::step(system, t, &y, &f, hh);
                    run.statistics.rhs_evaluations += 6;
                    (
                        y_new,
                        f_new,
                        weighted_rms(&err, &y, &y_new, rtol, atol),
                        Stages::Dopri5(k),
                    )
                };
                if !error_norm.is_finite() {
                    // Too large a step produced overflow: retry much smaller.
                    run.statistics.rejected_steps += 1;
                    h = hh * 0.1;
                    last_rejected = true;
                    continue;
                }
                // PI step-size control (Gustafsson 1991; Hairer & Wanner, DOPRI5's beta):
                // factor = 0.9 err^(exponent + 0.75 β) err_prev^β, limited. β = 0.04 damps the
                // accept/reject oscillation of the plain controller on oscillatory solutions.
                const BETA: f64 = 0.04;
                // As one exp of a sum of logs: two `powf` cost twice as much.
                let ln_error = error_norm.ln();
                let factor = if error_norm == 0.0 {
                    max_factor
                } else {
                    (0.9 * ((exponent + 0.75 * BETA) * ln_error + BETA * ln_previous_error).exp())
                        .clamp(min_factor, max_factor)
                };
                if error_norm <= 1.0 {
                    run.statistics.accepted_steps += 1;
                    ln_previous_error = ln_error.max(LN_MIN_ERROR);
                    let t_next = if last { t_end } else { t + hh };
                    let extra_evaluations = core::cell::Cell::new(0u64);
                    let make = || match &stages {
                        Stages::Dopri5(k) => dopri5::dense(&y, &y_new, k, hh),
                        Stages::Dop853(k) => {
                            extra_evaluations.set(3);
                            dop853::dense(system, t, &y, &y_new, k, hh)
                        }
                    };
                    observer(&DenseStep {
                        t0: t,
                        t1: t_next,
                        y0: y,
                        y1: y_new,
                        coefficients: OnceCell::new(),
                        make: &make,
                    });
                    run.statistics.rhs_evaluations += extra_evaluations.get();
                    t = t_next;
                    y = y_new;
                    f = f_new;
                    // After a rejection do not grow the step at once (Hairer et al. §II.4).
                    let grow = if last_rejected {
                        factor.min(1.0)
                    } else {
                        factor
                    };
                    h = (hh * grow).min(max_step);
                    last_rejected = false;
                    if last {
                        // Carry the proposal, not the shortened last step, to the next interval.
                        run.next_step = Some(h.max(hh).min(max_step));
                        return Ok(y);
                    }
                } else {
                    run.statistics.rejected_steps += 1;
                    h = hh * factor.min(1.0);
                    last_rejected = true;
                }
            }
        }
    }
}

/// Stages kept for the dense output of an adaptive step.
enum Stages<const N: usize> {
    Dopri5([[f64; N]; 7]),
    Dop853([[f64; N]; 16]),
}

/// Starting step (Hairer et al. §II.4, algorithm for the initial step size) for a method of
/// order `order`.
fn initial_step<const N: usize, S: System<N>>(
    system: &S,
    t: f64,
    y: &[f64; N],
    f: &[f64; N],
    rtol: f64,
    atol: f64,
    order: f64,
) -> f64 {
    let norm = |v: &[f64; N]| {
        let mut s = 0.0;
        for i in 0..N {
            let r = v[i] / (atol + rtol * y[i].abs());
            s += r * r;
        }
        (s / N as f64).sqrt()
    };
    let d0 = norm(y);
    let d1 = norm(f);
    let h0 = if d0 < 1e-5 || d1 < 1e-5 {
        1e-6
    } else {
        0.01 * d0 / d1
    };
    let y1 = axpy(y, h0, &[(1.0, f)]);
    let f1 = system.derivative(t + h0, &y1);
    let df: [f64; N] = core::array::from_fn(|i| f1[i] - f[i]);
    let d2 = norm(&df) / h0;
    let h1 = if d1.max(d2) <= 1e-15 {
        (h0 * 1e-3).max(1e-6)
    } else {
        (0.01 / d1.max(d2)).powf(1.0 / order)
    };
    (100.0 * h0).min(h1)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Harmonic oscillator x'' = −ω² x, exact solution x = cos ωt, x' = −ω sin ωt.
    struct Oscillator {
        omega: f64,
    }

    impl System<2> for Oscillator {
        fn derivative(&self, _t: f64, y: &[f64; 2]) -> [f64; 2] {
            [y[1], -self.omega * self.omega * y[0]]
        }
    }

    /// y' = cos(t) y (time-dependent), exact y = exp(sin t).
    struct Growth;

    impl System<1> for Growth {
        fn derivative(&self, t: f64, y: &[f64; 1]) -> [f64; 1] {
            [t.cos() * y[0]]
        }
    }

    fn end_error(method: Method, step: f64) -> f64 {
        let osc = Oscillator { omega: 2.0 };
        let settings = Settings {
            method,
            fixed_step: step,
            ..Settings::default()
        };
        let mut run = Integration::new(settings);
        let t_end = 5.0;
        let y = integrate(&osc, 0.0, [1.0, 0.0], t_end, &mut run, |_| {}).unwrap();
        (y[0] - (2.0 * t_end).cos()).hypot(y[1] + 2.0 * (2.0 * t_end).sin())
    }

    #[test]
    fn fixed_step_methods_show_their_order() {
        // Global error ∝ h^p: halving h divides it by 2^p (p = 4 for RK4, 5 for DP5).
        for (method, order) in [(Method::Rk4, 4.0), (Method::DormandPrince54Fixed, 5.0)] {
            let e1 = end_error(method, 0.05);
            let e2 = end_error(method, 0.025);
            let observed = (e1 / e2).log2();
            assert!(
                (observed - order).abs() < 0.15,
                "{method:?}: observed order {observed}"
            );
        }
    }

    #[test]
    fn adaptive_error_follows_tolerance() {
        // Time-dependent RHS with a known solution; global error must be within a small
        // multiple of the tolerance and shrink with it.
        let mut previous = f64::INFINITY;
        for tol in [1e-6, 1e-8, 1e-10, 1e-12] {
            let mut run = Integration::new(Settings {
                relative_tolerance: tol,
                absolute_tolerance: tol,
                ..Settings::default()
            });
            let y = integrate(&Growth, 0.0, [1.0], 20.0, &mut run, |_| {}).unwrap();
            let err = (y[0] - 20f64.sin().exp()).abs();
            assert!(err < 50.0 * tol, "tol {tol}: error {err}");
            assert!(err < previous);
            previous = err;
            assert!(run.statistics.rhs_evaluations >= 6 * run.statistics.accepted_steps);
        }
    }

    #[test]
    fn dop853_error_follows_tolerance_with_fewer_steps() {
        // Same reference problem (exact y = exp(sin t)); at tight tolerances the 8th-order
        // method must be at least as accurate as DP5 with far fewer evaluations.
        for tol in [1e-8, 1e-10, 1e-12] {
            let mut evals = [0u64; 2];
            for (n, method) in [Method::DormandPrince54, Method::Dop853]
                .into_iter()
                .enumerate()
            {
                let mut run = Integration::new(Settings {
                    method,
                    relative_tolerance: tol,
                    absolute_tolerance: tol,
                    ..Settings::default()
                });
                let y = integrate(&Growth, 0.0, [1.0], 20.0, &mut run, |_| {}).unwrap();
                let err = (y[0] - 20f64.sin().exp()).abs();
                // Per-step control: the global error here stays within ~100 × tol for both.
                assert!(err < 100.0 * tol, "{method:?} tol {tol}: error {err}");
                evals[n] = run.statistics.rhs_evaluations;
            }
            assert!(evals[1] < evals[0], "tol {tol}: {evals:?}");
        }
    }

    #[test]
    fn dop853_dense_output_is_accurate_and_lazy() {
        // Interpolate the oscillator inside every step and compare with cos t; the 7th-order
        // extension must be as accurate as the steps. Only interpolated steps pay the three
        // extra evaluations.
        let osc = Oscillator { omega: 1.0 };
        let settings = Settings {
            method: Method::Dop853,
            relative_tolerance: 1e-11,
            absolute_tolerance: 1e-11,
            ..Settings::default()
        };
        let mut run = Integration::new(settings);
        integrate(&osc, 0.0, [1.0, 0.0], 10.0, &mut run, |_| {}).unwrap();
        let plain = run.statistics;
        let mut run = Integration::new(settings);
        let mut worst: f64 = 0.0;
        integrate(&osc, 0.0, [1.0, 0.0], 10.0, &mut run, |s| {
            for frac in [0.1, 0.37, 0.5, 0.81] {
                let t = s.t0 + frac * (s.t1 - s.t0);
                worst = worst.max((s.eval(t)[0] - t.cos()).abs());
            }
        })
        .unwrap();
        assert!(worst < 1e-9, "dense error {worst}");
        assert_eq!(
            run.statistics.rhs_evaluations,
            plain.rhs_evaluations + 3 * plain.accepted_steps
        );
    }

    #[test]
    fn dense_output_is_fourth_order_accurate() {
        // Continuous extension of DOPRI5 is of order 4: the interpolation error inside a step
        // scales as h^5 (local). Compare the worst midpoint error for two fixed steps.
        let osc = Oscillator { omega: 1.0 };
        let worst = |step: f64| {
            let mut run = Integration::new(Settings {
                method: Method::DormandPrince54Fixed,
                fixed_step: step,
                ..Settings::default()
            });
            let mut worst: f64 = 0.0;
            integrate(&osc, 0.0, [1.0, 0.0], 2.0, &mut run, |s| {
                for frac in [0.25, 0.5, 0.75] {
                    let t = s.t0 + frac * (s.t1 - s.t0);
                    // Local error relative to the exact solution through the step's start.
                    let (sn, cs) = (t - s.t0).sin_cos();
                    let exact = s.y0[0] * cs + s.y0[1] * sn;
                    worst = worst.max((s.eval(t)[0] - exact).abs());
                }
            })
            .unwrap();
            worst
        };
        let ratio = worst(0.2) / worst(0.1);
        let order = ratio.log2();
        assert!((order - 5.0).abs() < 0.3, "local dense order {order}");
        assert!(worst(0.1) < 1e-6);
    }

    #[test]
    fn step_budget_is_enforced() {
        let mut run = Integration::new(Settings {
            method: Method::Rk4,
            fixed_step: 1e-3,
            max_steps: 10,
            ..Settings::default()
        });
        let r = integrate(&Growth, 0.0, [1.0], 1.0, &mut run, |_| {});
        assert!(matches!(
            r,
            Err(Error::Integration(IntegrationFailure::TooManySteps { .. }))
        ));
    }

    #[test]
    fn restarts_carry_step_and_count_intervals() {
        let osc = Oscillator { omega: 1.0 };
        let mut run = Integration::new(Settings::default());
        let mut y = [1.0, 0.0];
        for k in 0..4 {
            y = integrate(&osc, f64::from(k), y, f64::from(k) + 1.0, &mut run, |_| {}).unwrap();
        }
        assert_eq!(run.statistics.intervals, 4);
        assert!((y[0] - 4f64.cos()).abs() < 1e-8);
    }
}

#[cfg(test)]
mod short_interval_tests {
    use super::*;

    struct Decay;

    impl System<1> for Decay {
        fn derivative(&self, _t: f64, y: &[f64; 1]) -> [f64; 1] {
            [-y[0]]
        }
    }

    #[test]
    fn tiny_intervals_far_from_zero_are_integrated() {
        // An interval of 1e-13 s at t = 1000 s (shorter than the round-off guard of a
        // shrinking step there) must still be stepped over, not refused.
        for method in [Method::DormandPrince54, Method::Dop853] {
            let mut run = Integration::new(Settings {
                method,
                ..Settings::default()
            });
            let y = integrate(&Decay, 1000.0, [1.0], 1000.0 + 1e-13, &mut run, |_| {}).unwrap();
            assert!((y[0] - 1.0).abs() < 1e-12, "{method:?}");
        }
    }
}
