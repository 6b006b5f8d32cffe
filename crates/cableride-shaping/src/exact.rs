//! Exact (numerical) designs of the damped EI family and of the UM-ZV shaper.
//!
//! Every design is solved at ω_n = 1 rad/s (so all unknowns are O(1)) and scaled afterwards:
//! for a fixed damping ratio a shaper's times scale exactly with 1/ω_n.
//!
//! With c = ζ + i√(1 − ζ²), the residual vibration of impulses (A_k, t_k) at frequency ω is
//! V(ω) = |Z(ω)|, Z(ω) = Σ A_k exp(c ω (t_k − t_n)) (the physics.md §6 formula up to a
//! unimodular factor). Defining conditions are written on Z:
//! - a **zero** at ω: Re Z(ω) = Im Z(ω) = 0;
//! - a **hump** at ω: |Z(ω)| = V_tol and d|Z|/dω = Re(Z̄ Z′)/|Z| = 0.
//!
//! The EI family (Singhose, Seering & Singer 1994; multi-hump: Singhose, Seering & Singer
//! 1997) fixes one feature at the design frequency and places the others at unknown
//! frequencies, which are extra unknowns of the square system:
//!
//! | shaper | impulses | at ω_n | free features |
//! |---|---|---|---|
//! | EI | 3 | hump | 2 zeros |
//! | two-hump EI | 4 | zero | 2 humps, 2 zeros |
//! | three-hump EI | 5 | hump | 2 humps, 4 zeros |
//!
//! Unknowns: n amplitudes, n − 1 times, one frequency per free feature; equations: Σ A = 1,
//! two per feature. The system is solved by Newton's method with continuation in ζ from the
//! closed-form undamped solution.

use crate::error::ShapingError;
use crate::math;
use crate::solve::newton;
use alloc::vec;
use alloc::vec::Vec;
use core::f64::consts::PI;

/// Z(ω) and dZ/dω as (re, im, d_re, d_im) for amplitudes `a`, times `t` (t[0] = 0).
pub(crate) fn z_and_derivative(a: &[f64], t: &[f64], omega: f64, zeta: f64) -> [f64; 4] {
    let cr = zeta;
    let ci = math::sqrt(1.0 - zeta * zeta);
    let tn = t[t.len() - 1];
    let (mut zr, mut zi, mut dr, mut di) = (0.0, 0.0, 0.0, 0.0);
    for (&ak, &tk) in a.iter().zip(t) {
        let tau = tk - tn;
        let mag = ak * math::exp(cr * omega * tau);
        let (s, c) = math::sin_cos(ci * omega * tau);
        let (er, ei) = (mag * c, mag * s);
        zr += er;
        zi += ei;
        // d/dω of A e^{cωτ} = c τ A e^{cωτ}.
        dr += tau * (cr * er - ci * ei);
        di += tau * (cr * ei + ci * er);
    }
    [zr, zi, dr, di]
}

/// A constraint feature of the sensitivity curve.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Feature {
    Zero,
    Hump,
}

/// Appends the two residuals of `feature` at `omega` to `out`.
fn feature_residuals(
    feature: Feature,
    a: &[f64],
    t: &[f64],
    omega: f64,
    zeta: f64,
    v_tol: f64,
    out: &mut [f64],
) {
    let [zr, zi, dr, di] = z_and_derivative(a, t, omega, zeta);
    match feature {
        Feature::Zero => {
            out[0] = zr;
            out[1] = zi;
        }
        Feature::Hump => {
            let m = math::sqrt(zr * zr + zi * zi);
            out[0] = m - v_tol;
            out[1] = if m > 0.0 {
                (zr * dr + zi * di) / m
            } else {
                0.0
            };
        }
    }
}

/// Which EI-family member.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum EiFamily {
    One,
    Two,
    Three,
}

impl EiFamily {
    fn name(self) -> &'static str {
        match self {
            EiFamily::One => "ei",
            EiFamily::Two => "ei2",
            EiFamily::Three => "ei3",
        }
    }
    fn impulses(self) -> usize {
        match self {
            EiFamily::One => 3,
            EiFamily::Two => 4,
            EiFamily::Three => 5,
        }
    }
    fn center(self) -> Feature {
        match self {
            EiFamily::Two => Feature::Zero,
            _ => Feature::Hump,
        }
    }
    /// (humps per side, zeros per side) besides the centre feature.
    fn per_side(self) -> (usize, usize) {
        match self {
            EiFamily::One => (0, 1),
            EiFamily::Two => (1, 1),
            EiFamily::Three => (1, 2),
        }
    }

    /// Closed-form undamped solution at ω_n = 1 rad/s (period 2π): (amplitudes, times).
    ///
    /// EI: Singhose, Seering & Singer 1994; two- and three-hump EI: Singhose, Seering & Singer
    /// 1997 (closed forms for ζ = 0). Impulses are T/2 = π apart.
    fn undamped(self, v: f64) -> (Vec<f64>, Vec<f64>) {
        let times: Vec<f64> = (0..self.impulses()).map(|k| k as f64 * PI).collect();
        let amps = match self {
            EiFamily::One => vec![(1.0 + v) / 4.0, (1.0 - v) / 2.0, (1.0 + v) / 4.0],
            EiFamily::Two => {
                let v2 = v * v;
                let x = math::cbrt(v2 * (math::sqrt(1.0 - v2) + 1.0));
                let a1 = (3.0 * x * x + 2.0 * x + 3.0 * v2) / (16.0 * x);
                vec![a1, 0.5 - a1, 0.5 - a1, a1]
            }
            EiFamily::Three => {
                let a1 = (1.0 + 3.0 * v + 2.0 * math::sqrt(2.0 * v * (v + 1.0))) / 16.0;
                let a2 = (1.0 - v) / 4.0;
                let a3 = 1.0 - 2.0 * (a1 + a2);
                vec![a1, a2, a3, a2, a1]
            }
        };
        (amps, times)
    }
}

/// Locates the free features of an undamped closed-form shaper on a fine grid of ω (rad/s,
/// ω_n = 1), ordered as the unknown vector expects: humps (below, above) then zeros (inner
/// below, inner above, outer below, outer above).
fn locate_features(fam: EiFamily, a: &[f64], t: &[f64]) -> Option<Vec<f64>> {
    let v = |w: f64| {
        let [zr, zi, _, _] = z_and_derivative(a, t, w, 0.0);
        math::sqrt(zr * zr + zi * zi)
    };
    let step = 4e-3;
    let count = (1.9 / step) as usize;
    let mut minima_below = Vec::new();
    let mut minima_above = Vec::new();
    let mut maxima_below = Vec::new();
    let mut maxima_above = Vec::new();
    let mut prev2 = v(0.05);
    let mut prev1 = v(0.05 + step);
    for k in 2..count {
        let w = 0.05 + k as f64 * step;
        let cur = v(w);
        let wm = w - step;
        if math::abs(wm - 1.0) > 0.01 {
            if prev1 < prev2 && prev1 <= cur {
                if wm < 1.0 {
                    minima_below.push(wm);
                } else {
                    minima_above.push(wm);
                }
            } else if prev1 > prev2 && prev1 >= cur {
                if wm < 1.0 {
                    maxima_below.push(wm);
                } else {
                    maxima_above.push(wm);
                }
            }
        }
        prev2 = prev1;
        prev1 = cur;
    }
    // Nearest to the design frequency first.
    minima_below.reverse();
    maxima_below.reverse();
    let (humps, zeros) = fam.per_side();
    let mut out = Vec::new();
    for i in 0..humps {
        out.push(*maxima_below.get(i)?);
        out.push(*maxima_above.get(i)?);
    }
    for i in 0..zeros {
        out.push(*minima_below.get(i)?);
        out.push(*minima_above.get(i)?);
    }
    Some(out)
}

/// Solution of an exact EI-family design at ω_n = 1 rad/s.
#[derive(Debug, Clone)]
pub(crate) struct EiSolution {
    /// Impulse amplitudes.
    pub amplitudes: Vec<f64>,
    /// Impulse times, s·rad (divide by ω_n for seconds).
    pub times: Vec<f64>,
    /// Frequencies (rad/s, ω_n = 1) of the free humps then zeros, see [`locate_features`]
    /// (kept for debugging and future reporting of the constraint frequencies).
    #[allow(dead_code)]
    pub feature_frequencies: Vec<f64>,
    /// The full unknown vector, to warm-start a neighbouring design.
    state: Vec<f64>,
}

/// Initial continuation step in ζ for the exact designs (adapted: halved on failure down to
/// [`ZETA_STEP_MIN`], grown by 1.5× after a success up to [`ZETA_STEP_MAX`]).
const ZETA_STEP: f64 = 0.02;
const ZETA_STEP_MIN: f64 = 1e-4;
const ZETA_STEP_MAX: f64 = 0.05;

/// Follows the solution `x` of `f(x, ζ) = 0` from ζ = `from` (already solved) to `to`,
/// intermediate steps to 1e-8 and the last to `tolerance`. `None` if the step had to shrink
/// below [`ZETA_STEP_MIN`] (the branch ends or turns back).
fn continue_in_zeta(
    x: &mut [f64],
    from: f64,
    to: f64,
    tolerance: f64,
    mut f: impl FnMut(&[f64], &mut [f64], f64),
) -> Option<()> {
    let mut z = from;
    let mut dz = ZETA_STEP;
    let mut saved = x.to_vec();
    while z < to {
        let next = (z + dz).min(to);
        let tol = if next == to { tolerance } else { 1e-8 };
        saved.copy_from_slice(x);
        if newton(x, |xv, r| f(xv, r, next), tol, 40).is_some() {
            z = next;
            dz = (dz * 1.5).min(ZETA_STEP_MAX);
        } else {
            x.copy_from_slice(&saved);
            dz *= 0.5;
            if dz < ZETA_STEP_MIN {
                return None;
            }
        }
    }
    Some(())
}

/// Solves the damped EI-family design exactly (see the module docs).
pub(crate) fn solve_ei(fam: EiFamily, zeta: f64, v_tol: f64) -> Result<EiSolution, ShapingError> {
    solve_ei_from(fam, zeta, v_tol, None, 1e-13)
}

/// As [`solve_ei`]; with `warm` (a solution of the same family and damping at a nearby
/// V_tol), Newton starts from it instead of continuing in ζ from the undamped closed form.
/// `tolerance` bounds the final residual norm (intermediate continuation steps stop at 1e-8:
/// they only need to land in the next step's basin).
pub(crate) fn solve_ei_from(
    fam: EiFamily,
    zeta: f64,
    v_tol: f64,
    warm: Option<&EiSolution>,
    tolerance: f64,
) -> Result<EiSolution, ShapingError> {
    let fail = |reason| ShapingError::DesignFailed {
        shaper: fam.name(),
        damping: zeta,
        reason,
    };
    let n = fam.impulses();
    let (humps, zeros) = fam.per_side();
    let features: Vec<Feature> = (0..2 * (humps + zeros))
        .map(|i| {
            if i < 2 * humps {
                Feature::Hump
            } else {
                Feature::Zero
            }
        })
        .collect();
    // x = [a_0..a_{n-1}, t_1..t_{n-1}, ω_features...]
    let mut x: Vec<f64> = if let Some(w) = warm {
        w.state.clone()
    } else {
        let (a0, t0) = fam.undamped(v_tol);
        let freqs = locate_features(fam, &a0, &t0).ok_or_else(|| {
            fail("the undamped sensitivity curve lacks the expected zeros and humps")
        })?;
        let mut x: Vec<f64> = a0.iter().copied().chain(t0[1..].iter().copied()).collect();
        x.extend_from_slice(&freqs);
        x
    };
    let center = fam.center();
    let mut times = vec![0.0; n];
    let residual = |x: &[f64], r: &mut [f64], z: f64, times: &mut [f64]| {
        let a = &x[..n];
        times[1..].copy_from_slice(&x[n..2 * n - 1]);
        r[0] = a.iter().sum::<f64>() - 1.0;
        feature_residuals(center, a, times, 1.0, z, v_tol, &mut r[1..3]);
        for (i, &feat) in features.iter().enumerate() {
            let w = x[2 * n - 1 + i];
            feature_residuals(feat, a, times, w, z, v_tol, &mut r[3 + 2 * i..5 + 2 * i]);
        }
    };
    // Polish the start (the grid-located frequencies are only ~1e-3 accurate, a warm start
    // is at another V_tol), then continue in ζ with an adaptive step.
    let z0 = if warm.is_some() { zeta } else { 0.0 };
    let start_tol = if z0 == zeta { tolerance } else { 1e-8 };
    newton(
        &mut x,
        |xv, r| residual(xv, r, z0, &mut times),
        start_tol,
        60,
    )
    .ok_or_else(|| fail("Newton iteration did not converge at the start"))?;
    continue_in_zeta(&mut x, z0, zeta, tolerance, |xv, r, z| {
        residual(xv, r, z, &mut times);
    })
    .ok_or_else(|| {
        fail(
            "the exact design does not exist at this damping: following it from ζ = 0, two \
             impulses merge or an outer zero runs off to infinite frequency (at V_tol = 5 % \
             this happens near ζ = 0.69 for EI, 0.45 for EI2, 0.28 for EI3)",
        )
    })?;
    let amplitudes = x[..n].to_vec();
    let mut t = vec![0.0; n];
    t[1..].copy_from_slice(&x[n..2 * n - 1]);
    if amplitudes.iter().any(|&a| a.is_nan() || a <= 0.0) {
        return Err(fail("the solution has a non-positive impulse"));
    }
    if t.windows(2).any(|w| w[1].is_nan() || w[1] <= w[0]) {
        return Err(fail("the solution's impulse times are not increasing"));
    }
    Ok(EiSolution {
        amplitudes,
        times: t,
        feature_frequencies: x[2 * n - 1..].to_vec(),
        state: x,
    })
}

/// Exact damped UM-ZV at ω_n = 1 rad/s: times [0, t2, t3] of impulses [1, −1, 1] with
/// Z(1) = 0 (Singhose, Seering & Singer 1997; undamped t = [0, T/6, T/3]).
pub(crate) fn solve_um_zv(zeta: f64) -> Result<[f64; 3], ShapingError> {
    let fail = |reason| ShapingError::DesignFailed {
        shaper: "umzv",
        damping: zeta,
        reason,
    };
    let a = [1.0, -1.0, 1.0];
    let mut x = [PI / 3.0, 2.0 * PI / 3.0];
    continue_in_zeta(&mut x, 0.0, zeta, 1e-14, |xv, r, z| {
        let [zr, zi, _, _] = z_and_derivative(&a, &[0.0, xv[0], xv[1]], 1.0, z);
        r[0] = zr;
        r[1] = zi;
    })
    .ok_or_else(|| fail("Newton iteration did not converge"))?;
    if !(x[0] > 0.0 && x[1] > x[0]) {
        return Err(fail("the solution's impulse times are not increasing"));
    }
    Ok([0.0, x[0], x[1]])
}
