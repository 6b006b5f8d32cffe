//! Levenberg–Marquardt fit of the damped-mode model on the record's own (possibly
//! non-uniform) samples, and the covariance that follows from its Jacobian.

use super::Sensor;
use super::model::{PER_MODE, evaluate};
use nalgebra::{DMatrix, DVector};

/// Iteration limit of the Levenberg–Marquardt loop.
const MAX_ITERATIONS: usize = 100;

/// Outcome of [`levenberg_marquardt`].
#[derive(Debug, Clone)]
pub(crate) struct FitOutcome {
    pub parameters: Vec<f64>,
    pub residual: Vec<f64>,
    pub rss: f64,
    /// Jacobian at the solution, row-major (n × p).
    pub jacobian: Vec<f64>,
    pub iterations: usize,
    pub converged: bool,
}

fn rss(r: &[f64]) -> f64 {
    r.iter().map(|v| v * v).sum()
}

/// Keeps the nonlinear parameters in their domain (f > 0, −0.5 < ζ < 0.95).
fn clamp(p: &mut [f64]) {
    let modes = (p.len() - 2) / PER_MODE;
    for k in 0..modes {
        p[k * PER_MODE] = p[k * PER_MODE].max(1e-6);
        p[k * PER_MODE + 1] = p[k * PER_MODE + 1].clamp(-0.5, 0.95);
    }
}

/// Fits `start` to (τ, y) by Levenberg–Marquardt with Marquardt's diagonal scaling.
pub(crate) fn levenberg_marquardt(
    sensor: Sensor,
    tau: &[f64],
    y: &[f64],
    start: &[f64],
) -> FitOutcome {
    let n = tau.len();
    let np = start.len();
    let mut p = start.to_vec();
    let mut model = vec![0.0; n];
    let mut jac = vec![0.0; n * np];
    evaluate(sensor, &p, tau, &mut model, Some(&mut jac));
    let mut r: Vec<f64> = y.iter().zip(&model).map(|(a, b)| a - b).collect();
    let mut cost = rss(&r);
    let mut mu = 1e-3;
    let mut converged = false;
    let mut iterations = 0;
    let mut trial = vec![0.0; np];
    while iterations < MAX_ITERATIONS {
        iterations += 1;
        let (jtj, jtr) = normal_equations(&jac, &r, np);
        let mut step_taken = false;
        for _ in 0..30 {
            let mut a = jtj.clone();
            for i in 0..np {
                a[(i, i)] += mu * jtj[(i, i)].max(1e-300);
            }
            let Some(chol) = a.cholesky() else {
                mu *= 10.0;
                continue;
            };
            let delta = chol.solve(&jtr);
            for i in 0..np {
                trial[i] = p[i] + delta[i];
            }
            clamp(&mut trial);
            evaluate(sensor, &trial, tau, &mut model, None);
            let trial_cost: f64 = y.iter().zip(&model).map(|(a, b)| (a - b) * (a - b)).sum();
            if trial_cost.is_finite() && trial_cost <= cost {
                let relative = (cost - trial_cost) / cost.max(f64::MIN_POSITIVE);
                let small_step = (0..np).all(|i| delta[i].abs() <= 1e-10 * (p[i].abs() + 1e-10));
                p.copy_from_slice(&trial);
                cost = trial_cost;
                mu = (mu / 3.0).max(1e-12);
                step_taken = true;
                if relative < 1e-12 || small_step {
                    converged = true;
                }
                break;
            }
            mu *= 4.0;
        }
        evaluate(sensor, &p, tau, &mut model, Some(&mut jac));
        for i in 0..n {
            r[i] = y[i] - model[i];
        }
        if !step_taken {
            // No decrease at any damping: the gradient vanishes to round-off, a minimum.
            converged = true;
        }
        if converged {
            break;
        }
    }
    FitOutcome {
        parameters: p,
        rss: rss(&r),
        residual: r,
        jacobian: jac,
        iterations,
        converged,
    }
}

/// JᵀJ and Jᵀr of a row-major Jacobian.
pub(crate) fn normal_equations(jac: &[f64], r: &[f64], np: usize) -> (DMatrix<f64>, DVector<f64>) {
    let mut jtj = DMatrix::zeros(np, np);
    let mut jtr = DVector::zeros(np);
    for (row, ri) in jac.chunks_exact(np).zip(r) {
        for a in 0..np {
            jtr[a] += row[a] * ri;
            for b in a..np {
                jtj[(a, b)] += row[a] * row[b];
            }
        }
    }
    for a in 0..np {
        for b in 0..a {
            jtj[(a, b)] = jtj[(b, a)];
        }
    }
    (jtj, jtr)
}

/// (JᵀJ)⁻¹, computed with Jacobi scaling (the columns' sizes differ by orders of magnitude);
/// `None` if it is singular.
pub(crate) fn inverse_normal_matrix(jac: &[f64], np: usize) -> Option<DMatrix<f64>> {
    let zeros = vec![0.0; jac.len() / np];
    let (jtj, _) = normal_equations(jac, &zeros, np);
    let d: Vec<f64> = (0..np).map(|i| jtj[(i, i)].sqrt().max(1e-300)).collect();
    let scaled = DMatrix::from_fn(np, np, |i, j| jtj[(i, j)] / (d[i] * d[j]));
    let inv = scaled.cholesky()?.inverse();
    Some(DMatrix::from_fn(np, np, |i, j| inv[(i, j)] / (d[i] * d[j])))
}

/// Newey–West (Bartlett-kernel) covariance of the least-squares parameters for correlated
/// residuals: (JᵀJ)⁻¹ S (JᵀJ)⁻¹ with S = Σ_ℓ w_ℓ Σ_i (g_i g_{i−ℓ}ᵀ + g_{i−ℓ} g_iᵀ), g_i = J_i r_i.
pub(crate) fn newey_west(
    jac: &[f64],
    r: &[f64],
    np: usize,
    inv: &DMatrix<f64>,
    lags: usize,
) -> DMatrix<f64> {
    let n = r.len();
    let g: Vec<f64> = jac
        .chunks_exact(np)
        .zip(r)
        .flat_map(|(row, ri)| row.iter().map(move |v| v * ri))
        .collect();
    let mut s = DMatrix::zeros(np, np);
    for lag in 0..=lags.min(n - 1) {
        let w = if lag == 0 {
            1.0
        } else {
            1.0 - lag as f64 / (lags as f64 + 1.0)
        };
        for i in lag..n {
            let gi = &g[i * np..(i + 1) * np];
            let gj = &g[(i - lag) * np..(i - lag + 1) * np];
            for a in 0..np {
                for b in 0..np {
                    let v = gi[a] * gj[b];
                    s[(a, b)] += if lag == 0 {
                        w * v
                    } else {
                        w * (v + gi[b] * gj[a])
                    };
                }
            }
        }
    }
    inv * s * inv
}
