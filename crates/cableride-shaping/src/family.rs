//! Named constructors of the standard shaper family, design by [`ShaperKind`], convolution.
//!
//! Conventions: `mode` gives the undamped natural frequency ω_n and damping ratio ζ of the
//! mode to cancel; T_d = 2π/ω_d is its damped period and K = exp(−ζπ/√(1 − ζ²)) (thesis
//! eq. 30 with its sign corrected, physics.md §6).

use crate::error::{ShapingError, require_unit_open};
use crate::exact::{EiFamily, solve_ei, solve_um_zv};
use crate::kind::ShaperKind;
use crate::math;
use crate::mode::Mode;
use crate::shaper::{Impulse, Shaper, zv_k};
use alloc::vec::Vec;

/// Impulses closer in time than this fraction of the longer shaper's duration are merged by
/// [`Shaper::convolve`].
const CONVOLVE_MERGE_RELATIVE: f64 = 1e-12;

impl Shaper {
    /// ZV shaper convolved with itself `power` times: amplitudes C(p, k) K^k / (1 + K)^p at
    /// k T_d / 2, k = 0..=p. p = 1 is ZV, 2 ZVD, 3 ZVDD, 4 ZVDDD. V and its first p − 1
    /// derivatives with respect to ω vanish at the design mode, because V of a convolution
    /// is the product of the factors' V.
    fn zv_power(mode: Mode, power: u32) -> Self {
        let k = zv_k(mode);
        let half = 0.5 * mode.damped_period();
        let p = power as usize;
        let norm = (0..p).fold(1.0, |acc, _| acc * (1.0 + k));
        let mut binom = 1.0;
        let mut kpow = 1.0;
        let mut impulses = Vec::with_capacity(p + 1);
        for j in 0..=p {
            impulses.push(Impulse {
                time_s: j as f64 * half,
                amplitude: binom * kpow / norm,
            });
            binom = binom * (p - j) as f64 / (j + 1) as f64;
            kpow *= k;
        }
        Self::from_trusted(impulses)
    }

    /// Zero-vibration-and-derivative (ZVD) shaper (Singer & Seering 1990, "Preshaping command
    /// inputs to reduce system vibration", ASME J. Dyn. Syst. Meas. Control 112:76–82):
    /// A = [1, 2K, K²]/(1 + K)², t = [0, T_d/2, T_d]. V = dV/dω = 0 at the design mode.
    pub fn zvd(mode: Mode) -> Self {
        Self::zv_power(mode, 2)
    }

    /// ZVDD shaper (Singer & Seering 1990, second-derivative constraint):
    /// A = [1, 3K, 3K², K³]/(1 + K)³ at multiples of T_d/2.
    pub fn zvdd(mode: Mode) -> Self {
        Self::zv_power(mode, 3)
    }

    /// ZVDDD shaper (Singer & Seering 1990, third-derivative constraint):
    /// A = [1, 4K, 6K², 4K³, K⁴]/(1 + K)⁴ at multiples of T_d/2.
    pub fn zvddd(mode: Mode) -> Self {
        Self::zv_power(mode, 4)
    }

    /// Modified ZV (MZV) shaper: three impulses 3T_d/8 apart whose vectors (Singhose,
    /// Seering & Singer 1990, "Shaping inputs to reduce vibration: a vector diagram
    /// approach", IEEE ICRA) at 0°, 135°, 270° cancel: with K₃ = exp(−(3/4)ζπ/√(1 − ζ²)),
    /// A ∝ [1 − 1/√2, (√2 − 1) K₃, (1 − 1/√2) K₃²], t = [0, 3T_d/8, 3T_d/4]. Exact zero
    /// vibration at the design mode for every ζ; duration 3T_d/4 (between ZV and ZVD). This
    /// is the form used by the Klipper and RepRapFirmware printer controllers under the name
    /// "MZV"; that exact form could not be traced to a specific paper here, so the citation is
    /// to the vector-diagram method it follows.
    pub fn mzv(mode: Mode) -> Self {
        let z = mode.damping();
        let k3 = math::exp(-0.75 * z * core::f64::consts::PI / math::sqrt(1.0 - z * z));
        let a1 = 1.0 - core::f64::consts::FRAC_1_SQRT_2;
        let raw = [a1, (core::f64::consts::SQRT_2 - 1.0) * k3, a1 * k3 * k3];
        let sum: f64 = raw.iter().sum();
        let td = mode.damped_period();
        let impulses = raw
            .iter()
            .enumerate()
            .map(|(j, a)| Impulse {
                time_s: j as f64 * 0.375 * td,
                amplitude: a / sum,
            })
            .collect();
        Self::from_trusted(impulses)
    }

    /// Extra-insensitive (EI) shaper with tolerance `v_tol` ∈ (0, 1) (Singhose, Seering &
    /// Singer 1994, "Residual vibration reduction using vector diagrams to generate shaped
    /// inputs", ASME J. Mech. Des. 116:654–659). Defining conditions, solved exactly
    /// (numerically, see `exact`): V(ω_n) = V_tol with dV/dω = 0 there (one hump at the
    /// design frequency) and V = 0 at one frequency on each side. Undamped closed form:
    /// A = [(1+V)/4, (1−V)/2, (1+V)/4], t = [0, T/2, T].
    pub fn ei(mode: Mode, v_tol: f64) -> Result<Self, ShapingError> {
        Self::ei_family(EiFamily::One, mode, v_tol)
    }

    /// Two-hump EI shaper (Singhose, Seering & Singer 1997, "Vibration reduction using
    /// multi-hump input shapers", ASME J. Dyn. Syst. Meas. Control 119:320–326): four
    /// impulses; V = 0 at ω_n, two humps of height V_tol (dV/dω = 0) and one more zero beyond
    /// each hump, all solved exactly. Undamped closed form: X = (V²(√(1−V²)+1))^{1/3},
    /// A₁ = A₄ = (3X² + 2X + 3V²)/(16X), A₂ = A₃ = 1/2 − A₁, t = [0, T/2, T, 3T/2].
    pub fn ei2(mode: Mode, v_tol: f64) -> Result<Self, ShapingError> {
        Self::ei_family(EiFamily::Two, mode, v_tol)
    }

    /// Three-hump EI shaper (Singhose, Seering & Singer 1997, as [`Shaper::ei2`]): five
    /// impulses; a hump of height V_tol at ω_n, two more humps and two zeros on each side,
    /// solved exactly. Undamped closed form: A₁ = A₅ = (1 + 3V + 2√(2V(V+1)))/16,
    /// A₂ = A₄ = (1 − V)/4, A₃ = 1 − 2(A₁ + A₂), t = [0, T/2, T, 3T/2, 2T].
    pub fn ei3(mode: Mode, v_tol: f64) -> Result<Self, ShapingError> {
        Self::ei_family(EiFamily::Three, mode, v_tol)
    }

    fn ei_family(fam: EiFamily, mode: Mode, v_tol: f64) -> Result<Self, ShapingError> {
        require_unit_open("v_tol", v_tol)?;
        let sol = solve_ei(fam, mode.damping(), v_tol)?;
        let w = mode.angular_frequency();
        // Σ A = 1 holds to the Newton tolerance; renormalise to round-off.
        let sum: f64 = sol.amplitudes.iter().sum();
        let impulses = sol
            .amplitudes
            .iter()
            .zip(&sol.times)
            .map(|(a, t)| Impulse {
                time_s: t / w,
                amplitude: a / sum,
            })
            .collect();
        Ok(Self::from_trusted(impulses))
    }

    /// Unity-magnitude zero-vibration (UM-ZV) shaper with a negative impulse (Singhose,
    /// Seering & Singer 1997, "Time-optimal negative input shapers", ASME J. Dyn. Syst. Meas.
    /// Control 119:198–205): A = [1, −1, 1]; undamped t = [0, T/6, T/3]; for ζ > 0 the times
    /// are solved exactly from V(ω_n) = 0. Shortest of the family (T/3) but least robust, and
    /// the shaped command momentarily reverses: only for actuators that can follow it.
    pub fn um_zv(mode: Mode) -> Result<Self, ShapingError> {
        let t = solve_um_zv(mode.damping())?;
        let w = mode.angular_frequency();
        let impulses = [1.0, -1.0, 1.0]
            .iter()
            .zip(t)
            .map(|(&a, t)| Impulse {
                time_s: t / w,
                amplitude: a,
            })
            .collect();
        Ok(Self::from_trusted(impulses))
    }

    /// The shaper of `kind` for `mode`; `v_tol` ∈ (0, 1) is used by the EI family (and
    /// validated for every kind so that a bad value is never silently ignored).
    pub fn design(kind: ShaperKind, mode: Mode, v_tol: f64) -> Result<Self, ShapingError> {
        require_unit_open("v_tol", v_tol)?;
        Ok(match kind {
            ShaperKind::Zv => Self::zv(mode),
            ShaperKind::Zvd => Self::zvd(mode),
            ShaperKind::Zvdd => Self::zvdd(mode),
            ShaperKind::Zvddd => Self::zvddd(mode),
            ShaperKind::Mzv => Self::mzv(mode),
            ShaperKind::Ei => Self::ei(mode, v_tol)?,
            ShaperKind::Ei2 => Self::ei2(mode, v_tol)?,
            ShaperKind::Ei3 => Self::ei3(mode, v_tol)?,
            ShaperKind::UmZv => Self::um_zv(mode)?,
        })
    }

    /// The same shaper with every time multiplied by `factor`: for a fixed damping ratio, the
    /// design for the mode's frequency divided by `factor` (every design here scales exactly
    /// with 1/f). `factor` must be finite and > 0; any other value would break the shaper's
    /// invariants, so the shaper is then returned unchanged; use [`Shaper::try_time_scaled`] to
    /// get an error instead.
    #[must_use]
    pub fn time_scaled(&self, factor: f64) -> Shaper {
        self.try_time_scaled(factor)
            .unwrap_or_else(|_| self.clone())
    }

    /// [`Shaper::time_scaled`], with an error if `factor` is not finite and > 0.
    pub fn try_time_scaled(&self, factor: f64) -> Result<Shaper, ShapingError> {
        crate::error::require_positive("factor", factor, "")?;
        Ok(self.time_scaled_unchecked(factor))
    }

    /// [`Shaper::time_scaled`] for a factor the caller has checked.
    pub(crate) fn time_scaled_unchecked(&self, factor: f64) -> Shaper {
        Shaper::from_trusted(
            self.impulses()
                .iter()
                .map(|i| Impulse {
                    time_s: i.time_s * factor,
                    amplitude: i.amplitude,
                })
                .collect(),
        )
    }

    /// Convolution of two shapers (for several modes: shape for each and convolve; Singer &
    /// Seering 1990). Times add, amplitudes multiply; coincident impulses are merged. The
    /// result cancels what either factor cancels: V of the product is the product of the V's
    /// on any mode.
    #[must_use]
    pub fn convolve(&self, other: &Shaper) -> Shaper {
        let mut out = Vec::with_capacity(self.impulses().len() * other.impulses().len());
        for a in self.impulses() {
            for b in other.impulses() {
                out.push(Impulse {
                    time_s: a.time_s + b.time_s,
                    amplitude: a.amplitude * b.amplitude,
                });
            }
        }
        out.sort_by(|x, y| x.time_s.total_cmp(&y.time_s));
        let tol = CONVOLVE_MERGE_RELATIVE * (self.duration() + other.duration());
        let mut merged: Vec<Impulse> = Vec::with_capacity(out.len());
        for imp in out {
            match merged.last_mut() {
                Some(last) if imp.time_s - last.time_s <= tol => last.amplitude += imp.amplitude,
                _ => merged.push(imp),
            }
        }
        merged.retain(|i| i.amplitude != 0.0);
        if merged.is_empty() || merged[0].time_s != 0.0 {
            // Only possible if a factor had cancelling impulses at t = 0; keep t = 0 present.
            merged.insert(
                0,
                Impulse {
                    time_s: 0.0,
                    amplitude: 0.0,
                },
            );
        }
        Shaper::from_trusted(merged)
    }
}
