//! Matrix pencil (Hua & Sarkar 1990) on a uniformly sampled, block-averaged copy of the
//! record: the SVD of a Hankel matrix gives the model order (singular values above the noise
//! floor) and its shift invariance the poles z = e^{λ Δt}; a linear least-squares fit of the
//! damped cosines and sines then gives each pole's amplitude. These are the start values of
//! the nonlinear fit.

use core::f64::consts::PI;
use nalgebra::{DMatrix, DVector};

/// Largest number of samples handed to the pencil (block averages beyond that): keeps the
/// SVD small (≈ 107 × 54) whatever the sampling rate: 240 samples took 5.0 ms per
/// identification, 160 take 2.4 ms (docs/performance.md).
const PENCIL_SAMPLES: usize = 160;
/// Most uniform samples per recorded sample in [`uniform_blocks`] (bounds its memory for a
/// record with long gaps; a uniform record needs one).
const MAX_UNIFORM_PER_SAMPLE: usize = 16;
/// Largest model order (poles) the pencil keeps.
const MAX_ORDER: usize = 12;

/// One oscillatory pole found by the pencil.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct PencilMode {
    pub frequency_hz: f64,
    pub damping: f64,
    /// Cosine and sine coefficients at τ = 0 (record units).
    pub a: f64,
    pub b: f64,
}

impl PencilMode {
    pub(crate) fn amplitude(&self) -> f64 {
        self.a.hypot(self.b)
    }
}

/// Result of the pencil: oscillatory modes, largest amplitude first, and the order it used.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct PencilResult {
    pub modes: Vec<PencilMode>,
    pub order: usize,
}

/// Noise standard deviation of `y` from its second differences (a smooth signal sampled much
/// faster than it changes contributes (ωΔt)² of its amplitude): var(Δ²y) = 6σ² for white noise.
pub(crate) fn noise_from_second_differences(y: &[f64]) -> f64 {
    if y.len() < 4 {
        return 0.0;
    }
    let d2: Vec<f64> = y.windows(3).map(|w| w[0] - 2.0 * w[1] + w[2]).collect();
    let mean = d2.iter().sum::<f64>() / d2.len() as f64;
    (d2.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / d2.len() as f64 / 6.0).sqrt()
}

/// Uniform copy of (t, y): linear interpolation onto steps of the median interval, then block
/// averages of `q` samples so that at most [`PENCIL_SAMPLES`] remain. Returns (t, y, Δt, q).
pub(crate) fn uniform_blocks(t: &[f64], y: &[f64]) -> (Vec<f64>, Vec<f64>, f64, usize) {
    let mut dts: Vec<f64> = t.windows(2).map(|w| w[1] - w[0]).collect();
    dts.sort_by(f64::total_cmp);
    let span = t[t.len() - 1] - t[0];
    // The median step, unless a few huge gaps would make the uniform copy enormous (40 samples
    // 1 µs apart and one at 10⁶ s asked for 8 TB and aborted): at most
    // MAX_UNIFORM_PER_SAMPLE uniform samples per recorded one.
    let cap = (MAX_UNIFORM_PER_SAMPLE * t.len().max(PENCIL_SAMPLES)) as f64;
    let dt = dts[dts.len() / 2].max(span / (cap - 1.0));
    let n = ((span / dt).floor() + 1.0).clamp(2.0, cap) as usize;
    let mut yu = Vec::with_capacity(n);
    let mut j = 0;
    for i in 0..n {
        let ti = t[0] + i as f64 * dt;
        while j + 2 < t.len() && t[j + 1] < ti {
            j += 1;
        }
        let w = ((ti - t[j]) / (t[j + 1] - t[j])).clamp(0.0, 1.0);
        yu.push(y[j] + w * (y[j + 1] - y[j]));
    }
    let q = n.div_ceil(PENCIL_SAMPLES).max(1);
    let blocks = n / q;
    let mut tb = Vec::with_capacity(blocks);
    let mut yb = Vec::with_capacity(blocks);
    for b in 0..blocks {
        let s = &yu[b * q..(b + 1) * q];
        yb.push(s.iter().sum::<f64>() / q as f64);
        // A block average is centred on its middle sample's time.
        tb.push(t[0] + (b * q) as f64 * dt + 0.5 * (q - 1) as f64 * dt);
    }
    (tb, yb, dt * q as f64, q)
}

/// Runs the pencil on uniform samples `y` (step `dt`, s) with white-noise level `noise`
/// (standard deviation of one sample of `y`). Times of the returned coefficients are relative
/// to `tau0` after the first sample (coefficients are moved there).
pub(crate) fn pencil(y: &[f64], dt: f64, noise: f64, tau0: f64) -> PencilResult {
    let n = y.len();
    // Remove the straight line first: offset and drift would otherwise take two poles at z = 1.
    let (c0, c1) = line_fit(y);
    let yd: Vec<f64> = y
        .iter()
        .enumerate()
        .map(|(i, v)| v - c0 - c1 * i as f64)
        .collect();
    let l = (n / 3).max(2);
    let rows = n - l;
    if rows < 2 {
        return PencilResult {
            modes: Vec::new(),
            order: 0,
        };
    }
    let hankel = DMatrix::from_fn(rows, l + 1, |i, j| yd[i + j]);
    let svd = hankel.svd(false, true);
    let mut order_idx: Vec<usize> = (0..svd.singular_values.len()).collect();
    order_idx.sort_by(|&a, &b| svd.singular_values[b].total_cmp(&svd.singular_values[a]));
    // Largest singular value of an r × c matrix of white noise ≈ σ(√r + √c); keep what stands
    // clearly above it.
    let floor = 1.5 * noise * ((rows as f64).sqrt() + ((l + 1) as f64).sqrt());
    let mut order = order_idx
        .iter()
        .take_while(|&&i| svd.singular_values[i] > floor)
        .count()
        .min(MAX_ORDER);
    if order == 0 {
        return PencilResult {
            modes: Vec::new(),
            order: 0,
        };
    }
    // An odd order would split a conjugate pair; one more real pole is harmless.
    if order % 2 == 1 && order < MAX_ORDER && order < order_idx.len() {
        order += 1;
    }
    let v_t = svd.v_t.expect("requested");
    // V' = the `order` dominant right singular vectors as columns ((l+1) × order).
    let v = DMatrix::from_fn(l + 1, order, |i, k| v_t[(order_idx[k], i)]);
    let v1 = v.rows(0, l).into_owned();
    let v2 = v.rows(1, l).into_owned();
    let gram = v1.transpose() * &v1;
    let Some(gram_inv) = gram.try_inverse() else {
        return PencilResult {
            modes: Vec::new(),
            order,
        };
    };
    let pencil = gram_inv * v1.transpose() * v2;
    let poles = pencil.complex_eigenvalues();
    let nyquist = 0.5 / dt;
    let mut candidates: Vec<(f64, f64)> = Vec::new();
    for z in poles.iter() {
        if z.im <= 0.0 || !z.re.is_finite() {
            continue;
        }
        let sigma = -z.norm().ln() / dt;
        let omega_d = z.im.atan2(z.re) / dt;
        let omega = sigma.hypot(omega_d);
        let f = omega / (2.0 * PI);
        let zeta = sigma / omega;
        // Below half a cycle in the record, or damped out within a cycle (ζ ≥ 0.5), a pole is
        // the trend's, not a mode's.
        let duration = dt * (n - 1) as f64;
        if f * duration >= 0.5 && f < 0.9 * nyquist && zeta > -0.2 && zeta < 0.5 {
            candidates.push((f, zeta));
        }
    }
    let modes = amplitudes(&yd, dt, &candidates, tau0, dt * (n - 1) as f64);
    PencilResult { modes, order }
}

/// Least-squares line c0 + c1·i through `y`.
fn line_fit(y: &[f64]) -> (f64, f64) {
    let n = y.len() as f64;
    let mi = (n - 1.0) / 2.0;
    let my = y.iter().sum::<f64>() / n;
    let (mut sxy, mut sxx) = (0.0, 0.0);
    for (i, v) in y.iter().enumerate() {
        let d = i as f64 - mi;
        sxy += d * (v - my);
        sxx += d * d;
    }
    let c1 = if sxx > 0.0 { sxy / sxx } else { 0.0 };
    (my - c1 * mi, c1)
}

/// Cosine/sine coefficients of each candidate pole by linear least squares (with an offset
/// and a drift column), moved to τ = `tau0`, sorted by their energy over `duration` (s): a
/// heavily damped pole can have a large start amplitude and little else.
fn amplitudes(
    y: &[f64],
    dt: f64,
    candidates: &[(f64, f64)],
    tau0: f64,
    duration: f64,
) -> Vec<PencilMode> {
    if candidates.is_empty() {
        return Vec::new();
    }
    let n = y.len();
    let cols = 2 * candidates.len() + 2;
    if n <= cols {
        return Vec::new();
    }
    let basis = DMatrix::from_fn(n, cols, |i, j| {
        let t = i as f64 * dt;
        if j == cols - 2 {
            return 1.0;
        }
        if j == cols - 1 {
            return t;
        }
        let (f, zeta) = candidates[j / 2];
        let omega = 2.0 * PI * f;
        let wd = omega * (1.0 - zeta * zeta).max(0.0).sqrt();
        let e = (-zeta * omega * t).exp();
        if j % 2 == 0 {
            e * (wd * t).cos()
        } else {
            e * (wd * t).sin()
        }
    });
    let rhs = DVector::from_column_slice(y);
    let Ok(coef) = basis.svd(true, true).solve(&rhs, 1e-12) else {
        return Vec::new();
    };
    let mut modes: Vec<PencilMode> = candidates
        .iter()
        .enumerate()
        .map(|(k, &(f, zeta))| {
            // a cos + b sin at τ, moved by τ0: the complex amplitude (a − ib) e^{λ τ0}.
            let omega = 2.0 * PI * f;
            let wd = omega * (1.0 - zeta * zeta).max(0.0).sqrt();
            let e = (-zeta * omega * tau0).exp();
            let (s, c) = (wd * tau0).sin_cos();
            let (a0, b0) = (coef[2 * k], coef[2 * k + 1]);
            // (a0 − i b0)(c + i s) = (a0 c + b0 s) − i (b0 c − a0 s)
            PencilMode {
                frequency_hz: f,
                damping: zeta,
                a: e * (a0 * c + b0 * s),
                b: e * (b0 * c - a0 * s),
            }
        })
        .collect();
    let energy = |m: &PencilMode| {
        let sigma = m.damping * 2.0 * PI * m.frequency_hz;
        let decay = if (sigma * duration).abs() < 1e-9 {
            duration
        } else {
            (1.0 - (-2.0 * sigma * duration).exp()) / (2.0 * sigma)
        };
        m.amplitude().powi(2) * decay
    };
    modes.sort_by(|x, y| energy(y).total_cmp(&energy(x)));
    modes
}
