//! Irvine's linear theory of a shallow, level, elastic cable (Irvine & Caughey 1974; Irvine,
//! *Cable Structures*, 1981, §§3.2, 4.2–4.4; physics.md §5).
//!
//! For a cable with horizontal tension H, mass per length μ, weight per length w = μ g, span L,
//! sag s and axial stiffness EA:
//!
//! | quantity | formula |
//! |---|---|
//! | effective length | L_e = L [1 + 8 (s/L)²] |
//! | Irvine parameter | λ² = (wL/H)² · L / (H L_e / EA) |
//! | wave speed | c = √(H/μ) |
//! | in-plane antisymmetric | f_n = n c / L, n = 1, 2, … |
//! | in-plane symmetric | ŵ = ω L / c solves tan(ŵ/2) = ŵ/2 − (4/λ²)(ŵ/2)³ |
//! | out-of-plane | f_n = n c / (2L) |
//!
//! The first symmetric mode crosses over the first antisymmetric one at λ² = 4π² (ŵ = 2π).
//!
//! **Point load** P at x = ξ (linearised about the parabolic profile, Irvine §3.2, re-derived
//! here): the additional horizontal tension h and the deflection under the load are
//!
//! h/H = [λ²/(1 + λ²/12)] · (P/(wL)) · (ξ/L)(1 − ξ/L)/2,
//! v(ξ) = [P/H − h w/(2H²) · L] · ξ (L − ξ)/L,
//!
//! valid when P/(wL) and h/H are small and the sag is flat (s/L ≲ 1/8). [`LinearTheoryCheck`]
//! compares it with the exact [`ElasticCatenary`], which is what tells the user when linear
//! theory is outside its range: on a light conductor under a 90 kg robot it is not.

use crate::cable::ElasticCatenary;
use crate::error::Error;
use crate::error::{ParameterError, require_non_negative, require_positive};
use crate::numerics::brent;
use std::f64::consts::PI;

/// Largest sag-to-span ratio for which Irvine's flat-sag theory is used without a warning
/// (Irvine 1981 §4.2 states the theory for sag/span up to about 1:8).
pub const MAX_SAG_TO_SPAN: f64 = 1.0 / 8.0;

/// Inputs of Irvine's theory for a level span.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IrvineCable {
    /// Span L, m (> 0).
    pub span: f64,
    /// Mid-span sag s, m (> 0).
    pub sag: f64,
    /// Horizontal tension H, N (> 0).
    pub horizontal_tension: f64,
    /// Mass per length μ, kg/m (> 0).
    pub mass_per_length: f64,
    /// Axial stiffness EA, N (> 0).
    pub axial_stiffness: f64,
    /// Gravitational acceleration g, m/s² (> 0).
    pub gravity: f64,
}

/// Linear-theory answer for a point load.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearPointLoad {
    /// Deflection under the load, m (positive down).
    pub deflection_down: f64,
    /// Additional horizontal tension h, N.
    pub tension_increment: f64,
}

/// The largest relative error of linear theory's point-load deflection, against the exact
/// elastic catenary, at which the CLI still calls linear theory "in range" (10 %).
pub const LINEAR_THEORY_TOLERANCE: f64 = 0.1;

/// Linear theory against the exact elastic catenary for one point load.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearTheoryCheck {
    /// Sag-to-span ratio s/L of the unloaded cable.
    pub sag_to_span: f64,
    /// Irvine parameter λ² of the unloaded cable.
    pub lambda_squared: f64,
    /// Load relative to the cable's weight, P/(wL).
    pub load_to_cable_weight: f64,
    /// Linear-theory deflection under the load, m (positive down).
    pub linear_deflection: f64,
    /// Exact (elastic catenary) deflection under the load, m (positive down).
    pub exact_deflection: f64,
    /// |linear − exact| / |exact|.
    pub relative_error: f64,
    /// True when s/L ≤ [`MAX_SAG_TO_SPAN`] and the relative error is within the tolerance.
    pub within_range: bool,
}

impl IrvineCable {
    /// Irvine inputs of a level elastic catenary (its H, sag and material).
    pub fn from_elastic(cable: &ElasticCatenary) -> Self {
        let p = cable.properties();
        Self {
            span: cable.span(),
            sag: cable.sag(),
            horizontal_tension: cable.horizontal_tension(),
            mass_per_length: p.mass_per_length,
            axial_stiffness: p.axial_stiffness,
            gravity: p.gravity,
        }
    }

    /// Check every field, naming the first one out of its domain.
    pub fn validate(&self) -> Result<(), ParameterError> {
        require_positive("span", self.span, "m")?;
        require_positive("sag", self.sag, "m")?;
        require_positive("horizontal_tension", self.horizontal_tension, "N")?;
        require_positive("mass_per_length", self.mass_per_length, "kg/m")?;
        require_positive("axial_stiffness", self.axial_stiffness, "N")?;
        require_positive("gravity", self.gravity, "m/s²")?;
        Ok(())
    }

    /// Effective length L_e = L [1 + 8 (s/L)²], m.
    pub fn effective_length(&self) -> f64 {
        let r = self.sag / self.span;
        self.span * (1.0 + 8.0 * r * r)
    }

    /// Irvine parameter λ² (dimensionless).
    pub fn lambda_squared(&self) -> f64 {
        let w = self.mass_per_length * self.gravity;
        let h = self.horizontal_tension;
        let ratio = w * self.span / h;
        ratio * ratio * self.span * self.axial_stiffness / (h * self.effective_length())
    }

    /// Transverse wave speed c = √(H/μ), m/s.
    pub fn wave_speed(&self) -> f64 {
        (self.horizontal_tension / self.mass_per_length).sqrt()
    }

    /// First `count` in-plane antisymmetric natural frequencies f_n = n c/L, Hz.
    pub fn in_plane_antisymmetric_hz(&self, count: usize) -> Vec<f64> {
        let base = self.wave_speed() / self.span;
        (1..=count).map(|n| n as f64 * base).collect()
    }

    /// First `count` out-of-plane natural frequencies f_n = n c/(2L), Hz.
    pub fn out_of_plane_hz(&self, count: usize) -> Vec<f64> {
        let base = self.wave_speed() / (2.0 * self.span);
        (1..=count).map(|n| n as f64 * base).collect()
    }

    /// First `count` in-plane symmetric natural frequencies, Hz (module docs).
    ///
    /// ```
    /// use cableride::cable::irvine::IrvineCable;
    /// // Choose EA so that λ² = 4π² exactly: the first symmetric mode then coincides with the
    /// // first antisymmetric one (Irvine's crossover).
    /// let mut c = IrvineCable { span: 137.0, sag: 2.5, horizontal_tension: 1.4e5,
    ///     mass_per_length: 15.4, axial_stiffness: 1.0, gravity: 9.81 };
    /// c.axial_stiffness = 4.0 * std::f64::consts::PI.powi(2) / c.lambda_squared();
    /// let (sym, anti) = (c.in_plane_symmetric_hz(1)[0], c.in_plane_antisymmetric_hz(1)[0]);
    /// assert!((sym / anti - 1.0).abs() < 1e-12);
    /// ```
    pub fn in_plane_symmetric_hz(&self, count: usize) -> Vec<f64> {
        let lambda2 = self.lambda_squared();
        let c = self.wave_speed();
        (1..=count)
            .map(|k| symmetric_root(lambda2, k) * c / (2.0 * PI * self.span))
            .collect()
    }

    /// Linear-theory deflection under a point load `force` (N) at horizontal position `x` (m).
    pub fn point_load(&self, x: f64, force: f64) -> LinearPointLoad {
        let l = self.span;
        let h = self.horizontal_tension;
        let w = self.mass_per_length * self.gravity;
        let lambda2 = self.lambda_squared();
        let xi = x / l;
        let dh = h * lambda2 / (1.0 + lambda2 / 12.0) * force / (w * l) * xi * (1.0 - xi) / 2.0;
        LinearPointLoad {
            deflection_down: (force / h - dh * w * l / (2.0 * h * h)) * x * (l - x) / l,
            tension_increment: dh,
        }
    }

    /// Compare linear theory with the exact elastic catenary `exact` (level span) for a load
    /// `force` (N) at horizontal position `x` (m); `tolerance` is the largest acceptable
    /// relative error (e.g. [`LINEAR_THEORY_TOLERANCE`]).
    pub fn check_point_load(
        &self,
        exact: &ElasticCatenary,
        x: f64,
        force: f64,
        tolerance: f64,
    ) -> Result<LinearTheoryCheck, Error> {
        require_non_negative("tolerance", tolerance, "")?;
        let linear = self.point_load(x, force).deflection_down;
        let (exact_deflection, _) = exact.point_load_deflection(x, force)?;
        let relative_error = if exact_deflection == 0.0 {
            0.0
        } else {
            ((linear - exact_deflection) / exact_deflection).abs()
        };
        let sag_to_span = self.sag / self.span;
        Ok(LinearTheoryCheck {
            sag_to_span,
            lambda_squared: self.lambda_squared(),
            load_to_cable_weight: force / (self.mass_per_length * self.gravity * self.span),
            linear_deflection: linear,
            exact_deflection,
            relative_error,
            within_range: sag_to_span <= MAX_SAG_TO_SPAN && relative_error <= tolerance,
        })
    }

    /// True when the sag is flat enough for Irvine's theory (s/L ≤ [`MAX_SAG_TO_SPAN`]).
    pub fn sag_within_range(&self) -> bool {
        self.sag / self.span <= MAX_SAG_TO_SPAN
    }
}

/// k-th (1-based) root ŵ of the symmetric-mode equation for Irvine parameter `lambda2`.
///
/// With β = ŵ/2, g(β) = tan β − β + (4/λ²) β³ increases strictly between consecutive poles of
/// tan (g' = tan²β + 12β²/λ² > 0), so the k-th root lies alone in ((k − ½)π, (k + ½)π).
/// Brent is applied to F = cos β · g(β) = sin β − cos β (β − 4β³/λ²), which has no poles and
/// takes the values ±1 of opposite sign at the ends.
pub fn symmetric_root(lambda2: f64, k: usize) -> f64 {
    let k = k.max(1) as f64;
    let (lo, hi) = ((k - 0.5) * PI, (k + 0.5) * PI);
    if lambda2.is_nan() || lambda2 <= 0.0 {
        // Inextensible limit λ² → 0 is the left end (taut-string odd mode) only as a limit;
        // λ² = 0 itself: symmetric modes of a taut string, ŵ = (2k − 1)π.
        return 2.0 * lo;
    }
    let f = |b: f64| b.sin() - b.cos() * (b - 4.0 * b * b * b / lambda2);
    2.0 * brent(f, lo, hi, 1e-15, 200).unwrap_or(f64::NAN)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A cable whose λ² is exactly `lambda2` (EA chosen from the definition).
    fn with_lambda2(lambda2: f64) -> IrvineCable {
        let mut c = IrvineCable {
            span: 137.0,
            sag: 2.5,
            horizontal_tension: 1.4e5,
            mass_per_length: 15.4,
            axial_stiffness: 1.0,
            gravity: 9.81,
        };
        c.axial_stiffness = lambda2 / c.lambda_squared();
        c
    }

    #[test]
    fn crossover_at_four_pi_squared() {
        // Irvine (1981) §4.2: at λ² = 4π² the first symmetric and antisymmetric in-plane
        // frequencies coincide (ŵ = 2π).
        let at = with_lambda2(4.0 * PI * PI);
        let (sym, anti) = (
            at.in_plane_symmetric_hz(1)[0],
            at.in_plane_antisymmetric_hz(1)[0],
        );
        assert!((sym / anti - 1.0).abs() < 1e-12, "{sym} vs {anti}");
        let below = with_lambda2(0.9 * 4.0 * PI * PI);
        assert!(below.in_plane_symmetric_hz(1)[0] < below.in_plane_antisymmetric_hz(1)[0]);
        let above = with_lambda2(1.1 * 4.0 * PI * PI);
        assert!(above.in_plane_symmetric_hz(1)[0] > above.in_plane_antisymmetric_hz(1)[0]);
    }

    #[test]
    fn symmetric_roots_have_the_known_limits() {
        // λ² → 0: taut-string odd modes ŵ = (2k − 1)π; λ² → ∞: tan(ŵ/2) = ŵ/2, first root
        // ŵ/2 = 4.493409457909064 (first positive root of tan x = x, A&S Table 4.19).
        for k in 1..=3 {
            let w = symmetric_root(1e-8, k);
            assert!(
                (w / ((2 * k - 1) as f64 * PI) - 1.0).abs() < 1e-8,
                "k {k}: {w}"
            );
        }
        let w = symmetric_root(1e12, 1);
        assert!((w / 2.0 - 4.493_409_457_909_064).abs() < 1e-9);
        // Second symmetric root at λ² → ∞: 7.725251836937707 (A&S Table 4.19).
        assert!((symmetric_root(1e12, 2) / 2.0 - 7.725_251_836_937_707).abs() < 1e-9);
    }

    #[test]
    fn antisymmetric_and_out_of_plane_follow_the_wave_speed() {
        let c = with_lambda2(10.0);
        let v = c.wave_speed();
        assert!((v - (1.4e5_f64 / 15.4).sqrt()).abs() < 1e-12);
        let anti = c.in_plane_antisymmetric_hz(3);
        let out = c.out_of_plane_hz(3);
        for n in 1..=3 {
            assert!((anti[n - 1] - n as f64 * v / 137.0).abs() < 1e-12);
            assert!((out[n - 1] - n as f64 * v / 274.0).abs() < 1e-12);
        }
    }

    #[test]
    fn linear_point_load_matches_the_exact_elastic_catenary_for_small_loads() {
        // Thesis Table 1 rod; a load of 1 % of the cable weight at x/L = 0.3.
        let props = crate::cable::conductor::thesis_rod_properties(
            crate::reference::ROUNDED_STEEL_MASS_DENSITY,
        );
        let exact = ElasticCatenary::from_span_sag(&props, 137.0, 2.5).unwrap();
        let irvine = IrvineCable::from_elastic(&exact);
        let weight = props.weight_per_length() * 137.0;
        let small = irvine
            .check_point_load(&exact, 0.3 * 137.0, 0.01 * weight, 0.05)
            .unwrap();
        // Linear theory neglects O(P/wL) and O((s/L)²) terms: a few per cent here.
        assert!(small.relative_error < 0.03, "{small:?}");
        assert!(small.within_range);
        // The error grows with the load (first order in P/wL).
        let big = irvine
            .check_point_load(&exact, 0.3 * 137.0, 0.3 * weight, 0.05)
            .unwrap();
        assert!(big.relative_error > small.relative_error, "{big:?}");
    }

    #[test]
    fn sag_range_is_flagged() {
        let mut c = with_lambda2(1.0);
        assert!(c.sag_within_range());
        c.sag = 0.2 * c.span;
        assert!(!c.sag_within_range());
        c.horizontal_tension = -1.0;
        assert_eq!(c.validate().unwrap_err().name, "horizontal_tension");
    }
}
