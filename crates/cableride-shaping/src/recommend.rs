//! Ranking shapers for an uncertain frequency band.
//!
//! For each standard kind the design frequency is **placed**, not just put at the band
//! centre: for a fixed damping ratio a shaper's sensitivity curve scales with its design
//! frequency, so the band [f_lo, f_hi] is covered iff the ratio f_hi/f_lo fits inside one of
//! the intervals [r_lo, r_hi] of frequency ratios where the shaper designed at 1 Hz has
//! V ≤ V_tol, and the shortest such shaper is the one designed at f_lo/r_lo (duration ∝
//! 1/f_design). Every candidate is then checked on the band by [`max_residual_over_band`].

use crate::analysis::{
    TOLERANCE_SLACK, bands_in, best_placement, max_residual_over_band, validate_band,
};

/// Scan step (frequency ratio) for placing a shaper on a band.
pub(crate) const PLACEMENT_STEP: f64 = 4e-3;

/// Largest frequency ratio ω/ω_design searched when placing a shaper on a band.
pub(crate) const PLACEMENT_MAX_RATIO: f64 = 2.5;
use crate::error::{ShapingError, require_unit_open};
use crate::kind::ShaperKind;
use crate::mode::Mode;
use crate::shaper::Shaper;
use alloc::vec::Vec;

/// Which design a [`Candidate`] is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CandidateKind {
    /// A standard shaper of this kind, designed at a placed frequency.
    Standard(ShaperKind),
    /// The specified-insensitivity design for the band ([`Shaper::si`]).
    SpecifiedInsensitivity,
}

impl core::fmt::Display for CandidateKind {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            CandidateKind::Standard(k) => k.fmt(f),
            CandidateKind::SpecifiedInsensitivity => f.write_str("si"),
        }
    }
}

/// One ranked shaper.
#[derive(Debug, Clone, PartialEq)]
pub struct Candidate {
    /// Which design.
    pub kind: CandidateKind,
    /// The shaper.
    pub shaper: Shaper,
    /// Frequency it was designed for, Hz (for SI: the geometric centre of the band).
    pub design_frequency_hz: f64,
    /// Duration (added delay), s.
    pub duration_s: f64,
    /// Largest residual vibration over the band (dimensionless).
    pub max_residual_vibration: f64,
    /// Whether V ≤ V_tol over the whole band.
    pub meets_tolerance: bool,
}

/// The shortest shaper of `kind` covering [low_hz, high_hz] with V ≤ `v_tol` (placed as in the
/// module docs, in any of its low-vibration bands up to 2.5× its design frequency), or, if none of that kind can, the one designed at the geometric band centre.
pub fn place_standard(
    kind: ShaperKind,
    low_hz: f64,
    high_hz: f64,
    damping: f64,
    v_tol: f64,
) -> Result<Candidate, ShapingError> {
    validate_band(low_hz, high_hz)?;
    require_unit_open("v_tol", v_tol)?;
    let unit_mode = Mode::new(1.0, damping)?;
    let unit = Shaper::design(kind, unit_mode, v_tol)?;
    let step = PLACEMENT_STEP.min(1.0 / (128.0 * unit.duration().max(1e-9)));
    let bands = bands_in(
        &unit,
        unit_mode,
        v_tol,
        PLACEMENT_MAX_RATIO,
        step,
        high_hz / low_hz,
    );
    let placed = best_placement(&bands, low_hz, high_hz);
    let design_hz = placed.unwrap_or_else(|| crate::math::sqrt(low_hz * high_hz));
    // For a fixed ζ every design scales exactly with 1/f: rescale instead of redesigning.
    let shaper = unit.time_scaled_unchecked(1.0 / design_hz);
    Ok(candidate(
        CandidateKind::Standard(kind),
        shaper,
        design_hz,
        low_hz,
        high_hz,
        damping,
        v_tol,
    ))
}

pub(crate) fn candidate(
    kind: CandidateKind,
    shaper: Shaper,
    design_frequency_hz: f64,
    low_hz: f64,
    high_hz: f64,
    damping: f64,
    v_tol: f64,
) -> Candidate {
    let worst = max_residual_over_band(&shaper, damping, low_hz, high_hz)
        .map_or(f64::INFINITY, |w| w.residual_vibration);
    Candidate {
        kind,
        duration_s: shaper.duration(),
        shaper,
        design_frequency_hz,
        max_residual_vibration: worst,
        meets_tolerance: worst <= v_tol * (1.0 + TOLERANCE_SLACK),
    }
}

/// Ranks the standard family (each placed for the band) and the SI design: first the shapers with V ≤ `v_tol` over [low_hz, high_hz], shortest first, then
/// the others by increasing worst-case V. Shapers with negative impulses (UM-ZV) are
/// included; check [`ShaperKind::has_negative_impulses`] if the actuator cannot follow them.
///
/// ```
/// use cableride_shaping::{recommend, CandidateKind, ShaperKind};
/// // Rocking frequency somewhere in 0.40–0.55 Hz, no damping, 5 % tolerance.
/// let ranking = recommend(0.40, 0.55, 0.0, 0.05)?;
/// let best = &ranking[0];
/// assert!(best.meets_tolerance);
/// // ZV cannot cover a ±16 % band at 5 %: it is ranked among the failures.
/// let zv = ranking.iter().find(|c| c.kind == CandidateKind::Standard(ShaperKind::Zv)).unwrap();
/// assert!(!zv.meets_tolerance && zv.max_residual_vibration > 0.05);
/// # Ok::<(), cableride_shaping::ShapingError>(())
/// ```
pub fn recommend(
    low_hz: f64,
    high_hz: f64,
    damping: f64,
    v_tol: f64,
) -> Result<Vec<Candidate>, ShapingError> {
    validate_band(low_hz, high_hz)?;
    require_unit_open("v_tol", v_tol)?;
    Mode::new(1.0, damping)?;
    let mut out = Vec::new();
    for kind in ShaperKind::ALL {
        // A kind whose exact design does not exist at this damping is simply not a candidate.
        if let Ok(c) = place_standard(kind, low_hz, high_hz, damping, v_tol) {
            out.push(c);
        }
    }
    if let Ok(si) = Shaper::si(low_hz, high_hz, damping, v_tol) {
        out.push(candidate(
            CandidateKind::SpecifiedInsensitivity,
            si,
            crate::math::sqrt(low_hz * high_hz),
            low_hz,
            high_hz,
            damping,
            v_tol,
        ));
    }
    out.sort_by(|a, b| {
        b.meets_tolerance.cmp(&a.meets_tolerance).then_with(|| {
            if a.meets_tolerance {
                a.duration_s.total_cmp(&b.duration_s)
            } else {
                a.max_residual_vibration
                    .total_cmp(&b.max_residual_vibration)
            }
        })
    });
    Ok(out)
}
