//! General specified-insensitivity optimisation with COBYLA (needs the `std` feature): the
//! reference the fast design of [`crate::si`] is checked against.
//!
//! 1. Frequencies are normalised by the band's upper edge, so every unknown is O(1).
//! 2. For n = 2..=5 impulses, the variables are the first n − 1 amplitudes (the last is
//!    1 − Σ, constrained ≥ 0) and the n − 1 gaps between impulses (≥ 0); the objective is the
//!    duration Σ gaps; the constraints are V(ω_j) ≤ V_tol on a grid of the band.
//! 3. COBYLA (Powell 1994) starts from the best standard shaper with n impulses placed on the
//!    band (see [`mod@crate::recommend`]); it only ever sees the grid, so every answer is then
//!    checked by [`max_residual_over_band`] (dense grid + golden-section refinement of every
//!    local maximum). A violated answer gets the offending frequency added to the grid and a
//!    slightly lower target, and is re-optimised (an exchange method).
//! 4. The number of impulses is chosen automatically: the shortest verified design over all
//!    n wins; placed standard shapers compete too, so the result is never longer than the
//!    best standard shaper that meets the tolerance.

use crate::analysis::{max_residual_over_band, validate_band};
use crate::error::{ShapingError, require_unit_open};
use crate::exact::z_and_derivative;
use crate::kind::ShaperKind;
use crate::mode::Mode;
use crate::recommend::place_standard;
use crate::shaper::{Impulse, Shaper};
use crate::si::SiDesign;
use alloc::vec::Vec;
use core::f64::consts::PI;

/// Most impulses an SI design may use.
pub const SI_MAX_IMPULSES: usize = 5;

/// Starting shapers for each impulse count.
fn starts(n: usize) -> &'static [ShaperKind] {
    match n {
        2 => &[ShaperKind::Zv],
        3 => &[ShaperKind::Ei, ShaperKind::Zvd, ShaperKind::Mzv],
        4 => &[ShaperKind::Ei2, ShaperKind::Zvdd],
        _ => &[ShaperKind::Ei3, ShaperKind::Zvddd],
    }
}

/// General SI optimisation with COBYLA (reference implementation, slow: 20–400 ms): see the
/// module docs. [`crate::si::si_design`] is the fast design used by [`Shaper::si`].
pub fn si_general(
    band_lo_hz: f64,
    band_hi_hz: f64,
    damping: f64,
    v_tol: f64,
) -> Result<SiDesign, ShapingError> {
    validate_band(band_lo_hz, band_hi_hz)?;
    require_unit_open("v_tol", v_tol)?;
    Mode::new(1.0, damping)?;
    let w_ref = 2.0 * PI * band_hi_hz;
    let r_lo = band_lo_hz / band_hi_hz;
    let mut best: Option<SiDesign> = None;
    let consider = |d: SiDesign, best: &mut Option<SiDesign>| {
        if best
            .as_ref()
            .is_none_or(|b| d.shaper.duration() < b.shaper.duration())
        {
            *best = Some(d);
        }
    };
    for n in 2..=SI_MAX_IMPULSES {
        let mut start: Option<(Shaper, bool)> = None;
        for &kind in starts(n) {
            let Ok(c) = place_standard(kind, band_lo_hz, band_hi_hz, damping, v_tol) else {
                continue;
            };
            if c.meets_tolerance {
                consider(
                    SiDesign {
                        shaper: c.shaper.clone(),
                        max_residual_vibration: c.max_residual_vibration,
                        standard_kind: Some(kind),
                        hump_height: None,
                    },
                    &mut best,
                );
            }
            let better = match &start {
                None => true,
                Some((s, feasible)) => {
                    (c.meets_tolerance && !feasible)
                        || (c.meets_tolerance == *feasible && c.duration_s < s.duration())
                }
            };
            if better {
                start = Some((c.shaper, c.meets_tolerance));
            }
        }
        let Some((start, _)) = start else { continue };
        if let Some(d) = optimise(
            &start, n, w_ref, r_lo, band_lo_hz, band_hi_hz, damping, v_tol,
        ) {
            consider(d, &mut best);
        }
    }
    best.ok_or(ShapingError::DesignFailed {
        shaper: "si",
        damping,
        reason: "no shaper of up to 5 positive impulses keeps V ≤ v_tol over this band; \
                 widen v_tol, narrow the band, or convolve shapers designed for sub-bands",
    })
}

/// Problem data shared by the COBYLA callbacks (normalised units: ω_ref = 1).
struct Problem {
    n: usize,
    zeta: f64,
    grid: Vec<f64>,
    target: f64,
}

impl Problem {
    fn unpack(&self, x: &[f64], a: &mut [f64], t: &mut [f64]) {
        let n = self.n;
        let mut sum = 0.0;
        for k in 0..n - 1 {
            a[k] = x[k];
            sum += x[k];
        }
        a[n - 1] = 1.0 - sum;
        t[0] = 0.0;
        for k in 1..n {
            t[k] = t[k - 1] + x[n - 1 + k - 1];
        }
    }

    /// Constraint j ≥ 0: j = 0 is A_n ≥ 0, j ≥ 1 is V(ω_{j−1}) ≤ target.
    fn constraint(&self, j: usize, x: &[f64]) -> f64 {
        let mut a = [0.0; SI_MAX_IMPULSES];
        let mut t = [0.0; SI_MAX_IMPULSES];
        self.unpack(x, &mut a[..self.n], &mut t[..self.n]);
        if j == 0 {
            return a[self.n - 1];
        }
        let [zr, zi, _, _] =
            z_and_derivative(&a[..self.n], &t[..self.n], self.grid[j - 1], self.zeta);
        self.target - crate::math::sqrt(zr * zr + zi * zi)
    }
}

#[allow(clippy::too_many_arguments)]
fn optimise(
    start: &Shaper,
    n: usize,
    w_ref: f64,
    r_lo: f64,
    lo_hz: f64,
    hi_hz: f64,
    zeta: f64,
    v_tol: f64,
) -> Option<SiDesign> {
    if start.impulses().len() != n {
        return None;
    }
    // Normalised start: times × ω_ref.
    let mut x: Vec<f64> = start.impulses()[..n - 1]
        .iter()
        .map(|i| i.amplitude)
        .collect();
    for w in start.impulses().windows(2) {
        x.push((w[1].time_s - w[0].time_s) * w_ref);
    }
    let grid_points = 8 * n + 8;
    let mut problem = Problem {
        n,
        zeta,
        grid: (0..grid_points)
            .map(|k| r_lo + (1.0 - r_lo) * k as f64 / (grid_points - 1) as f64)
            .collect(),
        target: v_tol,
    };
    let max_gap = 4.0 * PI / r_lo;
    let mut bounds: Vec<(f64, f64)> = (0..n - 1).map(|_| (0.0, 1.0)).collect();
    bounds.extend((0..n - 1).map(|_| (0.0, max_gap)));
    for _round in 0..8 {
        let cons: Vec<_> = (0..=problem.grid.len())
            .map(|j| {
                let p = &problem;
                move |x: &[f64], (): &mut ()| p.constraint(j, x)
            })
            .collect();
        let objective = |x: &[f64], (): &mut ()| x[n - 1..].iter().sum::<f64>();
        let stop = cobyla::StopTols {
            ftol_rel: 1e-10,
            xtol_rel: 1e-10,
            ..Default::default()
        };
        let result = cobyla::minimize(
            objective,
            &x,
            &bounds,
            &cons,
            (),
            4000,
            cobyla::RhoBeg::All(0.05),
            Some(stop),
        );
        let xs = match result {
            Ok((_, xs, _)) | Err((_, xs, _)) => xs,
        };
        drop(cons);
        if xs.iter().any(|v| !v.is_finite()) {
            return None;
        }
        x = xs;
        let shaper = build(&problem, &x, w_ref)?;
        let worst = max_residual_over_band(&shaper, zeta, lo_hz, hi_hz).ok()?;
        if worst.residual_vibration <= v_tol {
            return Some(SiDesign {
                shaper,
                max_residual_vibration: worst.residual_vibration,
                standard_kind: None,
                hump_height: None,
            });
        }
        // Exchange: constrain the worst frequency too, aim a little lower, and retry.
        problem.grid.push(worst.frequency_hz / hi_hz);
        problem.target -= 1.5 * (worst.residual_vibration - v_tol) + 1e-9;
        if problem.target <= 0.0 {
            return None;
        }
    }
    None
}

/// The physical shaper of variables `x` (normalised by ω_ref), if valid.
fn build(problem: &Problem, x: &[f64], w_ref: f64) -> Option<Shaper> {
    let n = problem.n;
    let mut a = [0.0; SI_MAX_IMPULSES];
    let mut t = [0.0; SI_MAX_IMPULSES];
    problem.unpack(x, &mut a[..n], &mut t[..n]);
    if a[..n].iter().any(|&v| v < -1e-12) {
        return None;
    }
    let impulses: Vec<Impulse> = (0..n)
        .map(|k| Impulse {
            time_s: t[k] / w_ref,
            amplitude: a[k].max(0.0),
        })
        .collect();
    let sum: f64 = impulses.iter().map(|i| i.amplitude).sum();
    let impulses: Vec<Impulse> = impulses
        .into_iter()
        .map(|i| Impulse {
            amplitude: i.amplitude / sum,
            ..i
        })
        .collect();
    Shaper::from_impulses(impulses).ok()
}
