//! Specified-insensitivity (SI) shapers (Singhose, Seering & Singer 1996, "Input shaping for
//! vibration reduction with specified insensitivity to modeling errors", Japan–USA Symp. on
//! Flexible Automation): the shortest shaper with positive impulses whose residual vibration
//! stays ≤ V_tol over a whole frequency band [f_lo, f_hi].
//!
//! Method (fast, `no_std`):
//! 1. A shaper designed at frequency f_d for a fixed ζ has V(f) = V₁(f/f_d) where V₁ is the
//!    curve of the same shaper designed at 1 Hz. So the shaper covers the band iff the band,
//!    in ratios, fits inside one interval where V₁ ≤ V_tol
//!    ([`crate::analysis::low_vibration_bands`]), and the shortest choice is
//!    f_d = f_lo / (lower edge of that interval) ([`crate::analysis::best_placement`]).
//! 2. Candidates: ZV, MZV, ZVD, ZVDD, ZVDDD placed this way, and the EI family with **free hump
//!    height** h: EI(h), EI2(h), EI3(h) solved exactly (`exact`), each placed on the band. The
//!    duration D(h) of the placed shaper is minimised over h ∈ [V_tol/20, min(4 V_tol, 0.9)] on
//!    a geometric grid, then by golden-section search around the best grid point. (The EI
//!    family with h = V_tol is the standard EI; h → 0 gives ZVD, ZVDD, ZVDDD; h slightly above
//!    V_tol lets a narrow band sit between the humps.) Choosing the family chooses the number
//!    of impulses (3, 4 or 5; 2 for ZV) automatically.
//! 3. The winner is verified with [`max_residual_over_band`] (dense grid + golden-section
//!    refinement of every local maximum): V ≤ V_tol (1 + 1e-9) everywhere on the band.
//! 4. A band too wide for any single structure is halved at its geometric centre, each half
//!    designed (recursively, up to 4 sub-bands) and the halves' shapers convolved: V of a
//!    convolution is the product of the factors' V (each ≤ 1), so the result is valid, though
//!    longer than a true many-impulse optimum would be.
//!
//! This searches the EI-type impulse structures, not every positive impulse train; with the
//! `std` feature `si_general::si_general` runs a general COBYLA optimisation (slow) that the
//! tests compare against.

use crate::analysis::{
    TOLERANCE_SLACK, bands_in, best_placement, max_residual_over_band, validate_band,
};
use crate::error::{ShapingError, require_unit_open};
use crate::exact::{EiFamily, EiSolution, solve_ei_from};
use crate::kind::ShaperKind;
use crate::math;
use crate::mode::Mode;
use crate::recommend::{PLACEMENT_MAX_RATIO, PLACEMENT_STEP, place_standard};
use crate::shaper::{Impulse, Shaper};
use alloc::vec::Vec;

/// A verified SI design.
#[derive(Debug, Clone, PartialEq)]
pub struct SiDesign {
    /// The shaper.
    pub shaper: Shaper,
    /// Largest V over the band, verified on a dense grid (≤ V_tol (1 + 1e-9)).
    pub max_residual_vibration: f64,
    /// `Some(kind)` if a placed standard shaper won (it is returned as is).
    pub standard_kind: Option<ShaperKind>,
    /// Hump height h of the winning EI-type structure (`None` for ZV/MZV/ZVD-type winners).
    pub hump_height: Option<f64>,
}

impl Shaper {
    /// Specified-insensitivity shaper (Singhose, Seering & Singer 1996): the shortest
    /// positive shaper found with V ≤ `v_tol` for every frequency in [band_lo_hz,
    /// band_hi_hz] (Hz) at damping `damping` (see the `si` module docs for the method).
    pub fn si(
        band_lo_hz: f64,
        band_hi_hz: f64,
        damping: f64,
        v_tol: f64,
    ) -> Result<Shaper, ShapingError> {
        si_design(band_lo_hz, band_hi_hz, damping, v_tol).map(|d| d.shaper)
    }
}

/// Grid of hump heights (geometric, through V_tol) and golden-section refinement steps.
const GRID_BELOW: usize = 4;
const GRID_ABOVE: usize = 4;
const GOLDEN_ITERATIONS: usize = 10;
/// Newton tolerance inside the search: the winner is verified on the band anyway, and its
/// amplitudes are renormalised to Σ A = 1.
const SEARCH_TOLERANCE: f64 = 1e-10;

/// The low-vibration bands of a unit (1 Hz) shaper, scanned as [`place_standard`] does.
fn unit_bands(
    unit: &Shaper,
    unit_mode: Mode,
    v_tol: f64,
    needed_ratio: f64,
) -> Vec<crate::analysis::Insensitivity> {
    let step = PLACEMENT_STEP.min(1.0 / (128.0 * unit.duration().max(1e-9)));
    bands_in(
        unit,
        unit_mode,
        v_tol,
        PLACEMENT_MAX_RATIO,
        step,
        needed_ratio,
    )
}

/// A unit (1 Hz) shaper and the duration (s) it has once placed on the band, if it fits.
fn placed_duration(unit: &Shaper, unit_mode: Mode, lo: f64, hi: f64, v_tol: f64) -> Option<f64> {
    let bands = unit_bands(unit, unit_mode, v_tol, hi / lo);
    best_placement(&bands, lo, hi).map(|f_d| unit.duration() / f_d)
}

fn unit_shaper(sol: &EiSolution) -> Shaper {
    let w = 2.0 * core::f64::consts::PI;
    let sum: f64 = sol.amplitudes.iter().sum();
    Shaper::from_trusted(
        sol.amplitudes
            .iter()
            .zip(&sol.times)
            .map(|(a, t)| Impulse {
                time_s: t / w,
                amplitude: a / sum,
            })
            .collect(),
    )
}

/// Shortest placed design of one EI family so far: (h, duration s, unit shaper).
type Best = Option<(f64, f64, Shaper)>;

/// 1/φ = (√5 − 1)/2, the golden-section search's interval ratio.
const GOLDEN_SECTION_RATIO: f64 = 0.618_033_988_749_894_9;

/// Best hump height for one EI family: (h, duration, unit shaper) of the shortest placed
/// design.
///
/// The sweep starts at h = V_tol (the standard EI design, solved from the undamped closed
/// form) and walks down and up the geometric grid, each Newton solve warm-started from its
/// neighbour; golden-section search then refines around the best grid point.
fn search_family(fam: EiFamily, unit_mode: Mode, lo: f64, hi: f64, v_tol: f64) -> Best {
    let z = unit_mode.damping();
    let h_min = v_tol / 20.0;
    let h_max = (4.0 * v_tol).min(0.9);
    let mut best: Best = None;
    let mut eval = |h: f64, warm: &mut Option<EiSolution>| -> f64 {
        // h = V_tol is the standard design: solve it exactly as `Shaper::design` does, so that
        // the SI result can never be longer than the standard shaper.
        let tolerance = if h == v_tol { 1e-13 } else { SEARCH_TOLERANCE };
        let sol = match warm.as_ref() {
            Some(w) => solve_ei_from(fam, z, h, Some(w), tolerance)
                .or_else(|_| solve_ei_from(fam, z, h, None, tolerance)),
            None => solve_ei_from(fam, z, h, None, tolerance),
        };
        let Ok(sol) = sol else { return f64::INFINITY };
        let unit = unit_shaper(&sol);
        *warm = Some(sol);
        let d = placed_duration(&unit, unit_mode, lo, hi, v_tol).unwrap_or(f64::INFINITY);
        if d.is_finite() && best.as_ref().is_none_or(|b| d < b.1) {
            best = Some((h, d, unit));
        }
        d
    };
    // Geometric grid through V_tol: GRID_BELOW points below, GRID_ABOVE above.
    let below = math::ln(v_tol / h_min) / GRID_BELOW as f64;
    let above = math::ln(h_max / v_tol) / GRID_ABOVE as f64;
    let mut hs: Vec<f64> = Vec::with_capacity(GRID_BELOW + GRID_ABOVE + 1);
    for k in (1..=GRID_BELOW).rev() {
        hs.push(v_tol * math::exp(-below * k as f64));
    }
    hs.push(v_tol);
    for k in 1..=GRID_ABOVE {
        hs.push(v_tol * math::exp(above * k as f64));
    }
    let mut ds = alloc::vec![f64::INFINITY; hs.len()];
    let mut start = None;
    ds[GRID_BELOW] = eval(v_tol, &mut start);
    let mut warm = start.clone();
    for k in (0..GRID_BELOW).rev() {
        ds[k] = eval(hs[k], &mut warm);
    }
    let mut warm = start;
    for k in GRID_BELOW + 1..hs.len() {
        ds[k] = eval(hs[k], &mut warm);
    }
    let (best_k, &best_d) = ds.iter().enumerate().min_by(|a, b| a.1.total_cmp(b.1))?;
    if !best_d.is_finite() {
        return None;
    }
    // Golden-section on ln h in the bracket of the best grid point.
    let (mut a, mut b) = (
        math::ln(hs[best_k.saturating_sub(1)]),
        math::ln(hs[(best_k + 1).min(hs.len() - 1)]),
    );
    let mut warm: Option<EiSolution> = None;
    let mut c = b - GOLDEN_SECTION_RATIO * (b - a);
    let mut d = a + GOLDEN_SECTION_RATIO * (b - a);
    let mut fc = eval(math::exp(c), &mut warm);
    let mut fd = eval(math::exp(d), &mut warm);
    for _ in 0..GOLDEN_ITERATIONS {
        if fc < fd {
            b = d;
            d = c;
            fd = fc;
            c = b - GOLDEN_SECTION_RATIO * (b - a);
            fc = eval(math::exp(c), &mut warm);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + GOLDEN_SECTION_RATIO * (b - a);
            fd = eval(math::exp(d), &mut warm);
        }
    }
    best
}

/// As [`Shaper::si`], with the verification details.
pub fn si_design(
    band_lo_hz: f64,
    band_hi_hz: f64,
    damping: f64,
    v_tol: f64,
) -> Result<SiDesign, ShapingError> {
    validate_band(band_lo_hz, band_hi_hz)?;
    require_unit_open("v_tol", v_tol)?;
    Mode::new(1.0, damping)?;
    if let Some(d) = single_structure(band_lo_hz, band_hi_hz, damping, v_tol)? {
        return Ok(d);
    }
    convolved(band_lo_hz, band_hi_hz, damping, v_tol, MAX_SPLIT_DEPTH).ok_or(
        ShapingError::DesignFailed {
            shaper: "si",
            damping,
            reason: "the band is too wide even for a convolution of 4 sub-band shapers at \
                     this v_tol; widen v_tol or narrow the band",
        },
    )
}

/// How many times a too-wide band may be halved (2² = 4 sub-bands at most: the impulse count
/// of a convolution is the product of the factors', so deeper splits explode).
const MAX_SPLIT_DEPTH: u32 = 2;
/// Largest impulse count accepted for a convolved SI design.
const MAX_CONVOLVED_IMPULSES: usize = 256;

/// A band too wide for one structure: split it at its geometric centre, design each half,
/// and convolve. V of a convolution is the product of the factors' V, and V ≤ 1 for positive
/// shapers, so the product stays ≤ V_tol on both halves. Not optimal (a longer shaper than a
/// true many-impulse optimum), but valid; verified on the whole band.
fn convolved(lo: f64, hi: f64, damping: f64, v_tol: f64, depth: u32) -> Option<SiDesign> {
    if depth == 0 {
        return None;
    }
    let mid = math::sqrt(lo * hi);
    let half = |a: f64, b: f64| match single_structure(a, b, damping, v_tol) {
        Ok(Some(d)) => Some(d),
        _ => convolved(a, b, damping, v_tol, depth - 1),
    };
    let low = half(lo, mid)?;
    let high = half(mid, hi)?;
    let shaper = low.shaper.convolve(&high.shaper);
    if shaper.impulses().len() > MAX_CONVOLVED_IMPULSES {
        return None;
    }
    let worst = max_residual_over_band(&shaper, damping, lo, hi).ok()?;
    (worst.residual_vibration <= v_tol * (1.0 + TOLERANCE_SLACK)).then_some(SiDesign {
        shaper,
        max_residual_vibration: worst.residual_vibration,
        standard_kind: None,
        hump_height: None,
    })
}

/// The shortest verified single-structure design (2–5 impulses), if any covers the band.
fn single_structure(
    band_lo_hz: f64,
    band_hi_hz: f64,
    damping: f64,
    v_tol: f64,
) -> Result<Option<SiDesign>, ShapingError> {
    let unit_mode = Mode::new(1.0, damping)?;
    // (duration, design) candidates.
    let mut best: Option<(f64, SiDesign)> = None;
    let offer = |d: SiDesign, best: &mut Option<(f64, SiDesign)>| {
        let dur = d.shaper.duration();
        if best.as_ref().is_none_or(|(b, _)| dur < *b) {
            *best = Some((dur, d));
        }
    };
    for kind in [
        ShaperKind::Zv,
        ShaperKind::Mzv,
        ShaperKind::Zvd,
        ShaperKind::Zvdd,
        ShaperKind::Zvddd,
    ] {
        if let Ok(c) = place_standard(kind, band_lo_hz, band_hi_hz, damping, v_tol)
            && c.meets_tolerance
        {
            offer(
                SiDesign {
                    shaper: c.shaper,
                    max_residual_vibration: c.max_residual_vibration,
                    standard_kind: Some(kind),
                    hump_height: None,
                },
                &mut best,
            );
        }
    }
    for fam in [EiFamily::One, EiFamily::Two, EiFamily::Three] {
        let Some((h, dur, unit)) = search_family(fam, unit_mode, band_lo_hz, band_hi_hz, v_tol)
        else {
            continue;
        };
        if best.as_ref().is_some_and(|(b, _)| dur >= *b) {
            continue;
        }
        let bands = unit_bands(&unit, unit_mode, v_tol, band_hi_hz / band_lo_hz);
        let Some(f_d) = best_placement(&bands, band_lo_hz, band_hi_hz) else {
            continue;
        };
        let shaper = unit.time_scaled_unchecked(1.0 / f_d);
        let worst = max_residual_over_band(&shaper, damping, band_lo_hz, band_hi_hz)?;
        if worst.residual_vibration <= v_tol * (1.0 + TOLERANCE_SLACK) {
            offer(
                SiDesign {
                    shaper,
                    max_residual_vibration: worst.residual_vibration,
                    // h = V_tol exactly is the standard EI-family shaper itself.
                    standard_kind: (h == v_tol).then_some(match fam {
                        EiFamily::One => ShaperKind::Ei,
                        EiFamily::Two => ShaperKind::Ei2,
                        EiFamily::Three => ShaperKind::Ei3,
                    }),
                    hump_height: Some(h),
                },
                &mut best,
            );
        }
    }
    Ok(best.map(|(_, d)| d))
}
