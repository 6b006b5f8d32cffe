//! Robustness analysis: sensitivity curves, worst case over a band, insensitivity, time
//! penalty.
//!
//! All functions evaluate the exact residual vibration V(ω, ζ) of physics.md §6 (see
//! [`Shaper::residual_vibration`]); nothing is sampled in time.

use crate::error::{ShapingError, require_positive, require_unit_open};
use crate::math;
use crate::mode::Mode;
use crate::roots::{self, Bracket};
use crate::shaper::Shaper;
use alloc::vec::Vec;

/// Relative slack used when comparing V with a tolerance: the EI family touches V_tol
/// exactly at its humps, so "≤ V_tol" must accept V_tol(1 + 1e-9).
pub const TOLERANCE_SLACK: f64 = 1e-9;

/// A sensitivity curve: V against the actual frequency of the mode, damping fixed.
#[derive(Debug, Clone, PartialEq)]
pub struct SensitivityCurve {
    /// Frequencies of the mode, Hz (evenly spaced).
    pub frequency_hz: Vec<f64>,
    /// Residual vibration at each frequency (dimensionless, 1 = as bad as unshaped).
    pub residual_vibration: Vec<f64>,
}

fn validate_damping(damping: f64) -> Result<(), ShapingError> {
    Mode::new(1.0, damping).map(|_| ())
}

/// Checks a frequency band: both edges finite and within the [`Mode`] range
/// [1e-6, 1e6] Hz, lower below upper.
pub fn validate_band(low_hz: f64, high_hz: f64) -> Result<(), ShapingError> {
    for (name, value) in [("band_low_hz", low_hz), ("band_high_hz", high_hz)] {
        require_positive(name, value, "Hz")?;
        if !(crate::mode::MIN_FREQUENCY_HZ..=crate::mode::MAX_FREQUENCY_HZ).contains(&value) {
            return Err(ShapingError::OutOfRange {
                name,
                value,
                unit: "Hz",
                allowed: "[1e-6, 1e6]",
            });
        }
    }
    if low_hz >= high_hz {
        return Err(ShapingError::InvalidBand { low_hz, high_hz });
    }
    Ok(())
}

/// Most points of a [`sensitivity_curve`] (two 80 MB vectors).
pub const MAX_CURVE_POINTS: usize = 10_000_000;

/// V of `shaper` on modes of damping `damping` and frequency from `from_hz` to `to_hz`
/// (inclusive, `points` ∈ [2, 10⁷] evenly spaced values).
pub fn sensitivity_curve(
    shaper: &Shaper,
    damping: f64,
    from_hz: f64,
    to_hz: f64,
    points: usize,
) -> Result<SensitivityCurve, ShapingError> {
    validate_damping(damping)?;
    validate_band(from_hz, to_hz)?;
    if !(2..=MAX_CURVE_POINTS).contains(&points) {
        return Err(ShapingError::OutOfRange {
            name: "points",
            value: points as f64,
            unit: "",
            allowed: "[2, 10^7]",
        });
    }
    let step = (to_hz - from_hz) / (points - 1) as f64;
    let frequency_hz: Vec<f64> = (0..points)
        .map(|k| {
            if k + 1 == points {
                to_hz
            } else {
                from_hz + k as f64 * step
            }
        })
        .collect();
    let residual_vibration = frequency_hz
        .iter()
        .map(|&f| residual_at(shaper, f, damping))
        .collect();
    Ok(SensitivityCurve {
        frequency_hz,
        residual_vibration,
    })
}

/// V at one frequency (Hz, > 0) and damping (in [0, 1)); callers have validated both.
fn residual_at(shaper: &Shaper, frequency_hz: f64, damping: f64) -> f64 {
    match Mode::new(frequency_hz, damping) {
        Ok(m) => shaper.residual_vibration(m),
        Err(_) => f64::NAN,
    }
}

/// Worst case of V over a band.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BandWorstCase {
    /// Largest residual vibration found in the band (dimensionless).
    pub residual_vibration: f64,
    /// Frequency where it occurs, Hz.
    pub frequency_hz: f64,
}

/// Largest V over [low_hz, high_hz] at damping `damping`: a dense grid (spacing well below
/// the width of any hump of the shaper: 64 points per cycle of the longest impulse gap)
/// followed by golden-section refinement of every interior local maximum, so the answer is
/// the true maximum to ~1e-12 relative, not just the grid maximum.
pub fn max_residual_over_band(
    shaper: &Shaper,
    damping: f64,
    low_hz: f64,
    high_hz: f64,
) -> Result<BandWorstCase, ShapingError> {
    validate_damping(damping)?;
    validate_band(low_hz, high_hz)?;
    // V(f) oscillates with period ~1/duration in f; resolve that and the band itself.
    let cycles = (high_hz - low_hz) * shaper.duration();
    let points = (math::ceil(cycles * 64.0) as usize).clamp(256, 200_000);
    let step = (high_hz - low_hz) / (points - 1) as f64;
    let f_at = |k: usize| {
        if k + 1 == points {
            high_hz
        } else {
            low_hz + k as f64 * step
        }
    };
    let values: Vec<f64> = (0..points)
        .map(|k| residual_at(shaper, f_at(k), damping))
        .collect();
    let mut best = BandWorstCase {
        residual_vibration: values[0],
        frequency_hz: low_hz,
    };
    let consider = |v: f64, f: f64, best: &mut BandWorstCase| {
        if v > best.residual_vibration {
            *best = BandWorstCase {
                residual_vibration: v,
                frequency_hz: f,
            };
        }
    };
    consider(values[points - 1], high_hz, &mut best);
    for k in 1..points - 1 {
        if values[k] >= values[k - 1] && values[k] >= values[k + 1] {
            let (f, v) = golden_max(
                |f| residual_at(shaper, f, damping),
                f_at(k - 1),
                f_at(k + 1),
            );
            consider(
                v.max(values[k]),
                if v > values[k] { f } else { f_at(k) },
                &mut best,
            );
        }
    }
    Ok(best)
}

/// Golden-section search for the maximum of a unimodal `g` on [a, b]: (argmax, max).
fn golden_max(g: impl Fn(f64) -> f64, mut a: f64, mut b: f64) -> (f64, f64) {
    const R: f64 = 0.618_033_988_749_894_9;
    let mut c = b - R * (b - a);
    let mut d = a + R * (b - a);
    let (mut gc, mut gd) = (g(c), g(d));
    for _ in 0..60 {
        if gc > gd {
            b = d;
            d = c;
            gd = gc;
            c = b - R * (b - a);
            gc = g(c);
        } else {
            a = c;
            c = d;
            gc = gd;
            d = a + R * (b - a);
            gd = g(d);
        }
        if b - a <= 1e-13 * b {
            break;
        }
    }
    if gc > gd { (c, gc) } else { (d, gd) }
}

/// The band of frequencies around the design frequency where V ≤ V_tol.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Insensitivity {
    /// Lower edge of the band, as a ratio ω/ω_design (dimensionless).
    pub low_ratio: f64,
    /// Upper edge of the band, as a ratio ω/ω_design (dimensionless).
    pub high_ratio: f64,
}

impl Insensitivity {
    /// Insensitivity I(V_tol) = (ω_high − ω_low)/ω_design (dimensionless).
    pub fn width(&self) -> f64 {
        self.high_ratio - self.low_ratio
    }
}

/// Largest frequency ratio searched by [`insensitivity`]; a band reaching it is reported as
/// unbounded (`high_ratio = ∞`).
pub const INSENSITIVITY_MAX_RATIO: f64 = 10.0;

/// Insensitivity of `shaper` about `design` (Singhose, Seering & Singer 1994): the connected
/// band of frequency ratios r = ω/ω_design containing r = 1 where V(r ω_design, ζ_design) ≤
/// V_tol (with [`TOLERANCE_SLACK`]), edges located to 1e-12; `high_ratio` is ∞ if the band
/// reaches [`INSENSITIVITY_MAX_RATIO`] (heavily damped shapers). Errors if V > V_tol
/// at the design frequency itself (the shaper does not meet the tolerance there).
pub fn insensitivity(
    shaper: &Shaper,
    design: Mode,
    v_tol: f64,
) -> Result<Insensitivity, ShapingError> {
    require_unit_open("v_tol", v_tol)?;
    let limit = v_tol * (1.0 + TOLERANCE_SLACK);
    let f0 = design.frequency_hz();
    let z = design.damping();
    let v = |r: f64| residual_at(shaper, r * f0, z);
    let at_design = v(1.0);
    if at_design.is_nan() || at_design > limit {
        return Err(ShapingError::OutOfRange {
            name: "v_tol",
            value: v_tol,
            unit: "",
            allowed: "[V(design frequency), 1) for this shaper",
        });
    }
    // Walk outward in small steps (fine against the ~0.1-wide features of a shaper whose
    // duration is a few periods) by complex recurrences, then locate the crossing. Damped
    // shapers whose last impulse is below V_tol never leave the band upward (V → A_n as
    // ω → ∞): beyond INSENSITIVITY_MAX_RATIO the edge is reported as infinite.
    let step = 1e-3 / (1.0 + shaper.duration() * f0);
    let w0 = 2.0 * core::f64::consts::PI * f0;
    let excess = |r: f64| v(r) - limit;
    let edge = |dir: f64| -> f64 {
        let mut sweep = Sweep::starting_at(shaper, z, w0, dir * w0 * step);
        sweep.next_value(); // r = 1, checked above
        let mut inside = 1.0;
        loop {
            let next = inside + dir * step;
            if next <= 0.0 {
                return 0.0;
            }
            if next > INSENSITIVITY_MAX_RATIO {
                return f64::INFINITY;
            }
            let v_next = sweep.next_value();
            if v_next.is_nan() || v_next > limit {
                // Confirm with the direct formula (the recurrence drifts by ~k ε).
                if excess(next) > 0.0 {
                    return crossing(&excess, inside, next);
                }
            }
            inside = next;
        }
    };
    Ok(Insensitivity {
        low_ratio: edge(-1.0),
        high_ratio: edge(1.0),
    })
}

/// Time penalty of a shaper: the delay it adds to any command (its duration, s) expressed in
/// periods of the undamped design mode, duration × f_n (dimensionless). ZV: ≈ 0.5 for light
/// damping, ZVD ≈ 1, EI ≈ 1, UM-ZV ≈ 1/3.
pub fn time_penalty_periods(shaper: &Shaper, design: Mode) -> f64 {
    shaper.duration() * design.frequency_hz()
}

/// Every band of frequency ratios r = ω/ω_design in (0, `max_ratio`] where V ≤ V_tol (with
/// [`TOLERANCE_SLACK`]), edges bisected to 1e-12, found by scanning r with step 1/256 of the
/// shaper's cycle (1/(256 · duration · f_design), at most 2e-3); a band narrower than the step
/// may be missed. A band ending at `max_ratio` is reported as ending there.
pub fn low_vibration_bands(
    shaper: &Shaper,
    design: Mode,
    v_tol: f64,
    max_ratio: f64,
) -> Result<Vec<Insensitivity>, ShapingError> {
    require_unit_open("v_tol", v_tol)?;
    require_positive("max_ratio", max_ratio, "")?;
    let step = (1.0 / (256.0 * (shaper.duration() * design.frequency_hz()).max(1e-9))).min(2e-3);
    Ok(bands_in(shaper, design, v_tol, max_ratio, step, 1.0))
}

/// [`low_vibration_bands`] on (0, max_ratio] with a given scan step (validated inputs).
pub(crate) fn bands_in(
    shaper: &Shaper,
    design: Mode,
    v_tol: f64,
    max_ratio: f64,
    step: f64,
    needed_ratio: f64,
) -> Vec<Insensitivity> {
    let limit = v_tol * (1.0 + TOLERANCE_SLACK);
    let f0 = design.frequency_hz();
    let z = design.damping();
    let excess = |r: f64| residual_at(shaper, r * f0, z) - limit;
    let points = math::ceil(max_ratio / step) as usize;
    let step = max_ratio / points as f64;
    // Coarse scan by recurrence: grid indices of the first and last point of each run of
    // points with V ≤ limit.
    let mut runs: Vec<(usize, usize)> = Vec::new();
    let mut sweep = Sweep::new(shaper, z, 2.0 * core::f64::consts::PI * f0 * step);
    let mut run_start: Option<usize> = None;
    for k in 0..=points {
        let inside = sweep.next_value() <= limit;
        match (inside, run_start) {
            (true, None) => run_start = Some(k),
            (false, Some(s0)) => {
                runs.push((s0, k - 1));
                run_start = None;
            }
            _ => {}
        }
    }
    if let Some(s0) = run_start {
        runs.push((s0, points));
    }
    let mut bands = Vec::new();
    for (first, last) in runs {
        // The true band lies within one grid step outside the run: skip it early if even
        // that cannot reach the needed width.
        let outer_lo = (first as f64 - 1.0).max(0.0) * step;
        let outer_hi = (last as f64 + 1.0) * step;
        if outer_lo > 0.0 && outer_hi < needed_ratio * outer_lo {
            continue;
        }
        let low = if first == 0 {
            0.0
        } else {
            crossing(&excess, first as f64 * step, (first - 1) as f64 * step)
        };
        let high = if last == points {
            max_ratio
        } else {
            crossing(&excess, last as f64 * step, (last + 1) as f64 * step)
        };
        bands.push(Insensitivity {
            low_ratio: low,
            high_ratio: high,
        });
    }
    bands
}

/// The crossing of `g` between `good` (g ≤ 0) and `bad` (g > 0) by the Illinois variant of
/// regula falsi (superlinear; V is smooth where it crosses V_tol > 0), returned 1e-12 inside
/// the good side, so that g(result) ≤ 0 holds with a margin that survives the rounding of a
/// later rescaling (r → f_d r).
fn crossing(g: &impl Fn(f64) -> f64, good: f64, bad: f64) -> f64 {
    let Bracket { good, bad } = roots::illinois(g, (good, g(good)), (bad, g(bad)), 1e-12, 100);
    let inward = if good > bad { 1e-12 } else { -1e-12 };
    let nudged = good + inward;
    if g(nudged) <= 0.0 { nudged } else { good }
}

/// V(k · Δω) for k = 0, 1, 2, … of one shaper and damping, by complex recurrences: the terms
/// A_i e^{cω(t_i − t_n)}, c = ζ + i√(1 − ζ²), are multiplied by e^{cΔω(t_i − t_n)} per step
/// (modulus ≤ 1, so round-off does not grow faster than linearly in k).
pub(crate) struct Sweep {
    terms: Vec<(f64, f64)>,
    factors: Vec<(f64, f64)>,
    inv_sum: f64,
}

impl Sweep {
    pub(crate) fn new(shaper: &Shaper, zeta: f64, d_omega: f64) -> Self {
        Self::starting_at(shaper, zeta, 0.0, d_omega)
    }

    /// Sweep ω = ω₀ + k Δω (rad/s).
    pub(crate) fn starting_at(shaper: &Shaper, zeta: f64, omega0: f64, d_omega: f64) -> Self {
        let imps = shaper.impulses();
        let tn = shaper.duration();
        let ci = math::sqrt(1.0 - zeta * zeta);
        let expc = |w: f64, tau: f64| {
            let m = math::exp(zeta * w * tau);
            let (sn, cs) = math::sin_cos(ci * w * tau);
            (m * cs, m * sn)
        };
        let terms = imps
            .iter()
            .map(|i| {
                let (re, im) = expc(omega0, i.time_s - tn);
                (i.amplitude * re, i.amplitude * im)
            })
            .collect();
        let factors = imps.iter().map(|i| expc(d_omega, i.time_s - tn)).collect();
        let sum: f64 = imps.iter().map(|i| i.amplitude).sum();
        Self {
            terms,
            factors,
            inv_sum: 1.0 / math::abs(sum),
        }
    }

    /// V at the current frequency; then advances by Δω.
    pub(crate) fn next_value(&mut self) -> f64 {
        let (mut re, mut im) = (0.0, 0.0);
        for (t, f) in self.terms.iter_mut().zip(&self.factors) {
            re += t.0;
            im += t.1;
            *t = (t.0 * f.0 - t.1 * f.1, t.0 * f.1 + t.1 * f.0);
        }
        math::sqrt(re * re + im * im) * self.inv_sum
    }
}

/// The highest design frequency (Hz) at which a shaper designed at 1 Hz with bands `bands`
/// (ratios, from [`low_vibration_bands`]) still covers [low_hz, high_hz]: the band must fit
/// one low-vibration band, f_design = low_hz / low_ratio. `None` if no band is wide enough.
pub fn best_placement(bands: &[Insensitivity], low_hz: f64, high_hz: f64) -> Option<f64> {
    bands
        .iter()
        .filter(|b| b.low_ratio > 0.0 && high_hz * b.low_ratio <= low_hz * b.high_ratio)
        .map(|b| low_hz / b.low_ratio)
        .max_by(f64::total_cmp)
}
