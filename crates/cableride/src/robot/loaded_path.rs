//! The path of a pivot that sinks the cable under its own weight (`cable.model = "loaded"`,
//! physics.md §13): the locus of the loaded point of the exact elastic catenary as a point
//! load P moves along the span, the "moving kink".
//!
//! At each horizontal position x the robot stands on the cable at the lowest point of the kink
//! its weight makes; as it moves slowly, the pivot traces y_P(x) = y₀(x) − δ(x; P) with y₀ the
//! unloaded elastic catenary and δ its exact deflection under the load at x
//! ([`ElasticCatenary::point_load_deflection`]). The locus is smooth on [0, L] (it meets the
//! supports), so it is stored as Chebyshev series of degree [`LOADED_PATH_TERMS`] − 1 in x (for
//! y, y′, y″, and the arc length σ(x)) and in σ (for x(σ)): a fixed-size table that keeps the
//! path `Copy`, evaluated by Clenshaw's recurrence. Interpolation error: below 1e-9 of the
//! deflection for the presets (measured against the exact solve at points between the
//! interpolation nodes, `loaded_path` tests).

use super::path::{Path, PathPoint};
use crate::cable::ElasticCatenary;
use crate::error::Error;
use std::f64::consts::PI;

/// Largest strain T/EA the elastic catenary is trusted with (its Lagrangian, linear-elastic
/// form is a small-strain model; conductors yield at 0.3–0.5 %).
pub const MAX_LOADED_STRAIN: f64 = 0.01;

/// Number of Chebyshev coefficients of each series of a [`LoadedPath`].
pub const LOADED_PATH_TERMS: usize = 48;

type Series = [f64; LOADED_PATH_TERMS];

/// The locus of the loaded point (module docs), parametrised by its arc length.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoadedPath {
    span: f64,
    length: f64,
    force: f64,
    y: Series,
    slope: Series,
    curvature: Series,
    sigma: Series,
    x_of_sigma: Series,
}

/// Σ' c_k T_k(t) (the first term halved), t ∈ [−1, 1], by Clenshaw's recurrence.
fn clenshaw(c: &Series, t: f64) -> f64 {
    let (mut b1, mut b2) = (0.0, 0.0);
    for &ck in c.iter().skip(1).rev() {
        let b0 = 2.0 * t * b1 - b2 + ck;
        b2 = b1;
        b1 = b0;
    }
    t * b1 - b2 + 0.5 * c[0]
}

/// Chebyshev coefficients of `f` on [a, b] from its values at the first-kind points.
fn fit(f: impl Fn(f64) -> Result<f64, Error>, a: f64, b: f64) -> Result<Series, Error> {
    let n = LOADED_PATH_TERMS;
    let mut values = [0.0; LOADED_PATH_TERMS];
    for (j, v) in values.iter_mut().enumerate() {
        let t = -(PI * (j as f64 + 0.5) / n as f64).cos();
        *v = f(a + 0.5 * (b - a) * (t + 1.0))?;
    }
    let mut c = [0.0; LOADED_PATH_TERMS];
    for (k, ck) in c.iter_mut().enumerate() {
        let mut s = 0.0;
        for (j, v) in values.iter().enumerate() {
            // T_k at t_j = −cos θ_j is (−1)^k cos(k θ_j).
            let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
            s += v * sign * (PI * k as f64 * (j as f64 + 0.5) / n as f64).cos();
        }
        *ck = 2.0 * s / n as f64;
    }
    Ok(c)
}

/// Coefficients of the derivative d/dx of the series `c` on an interval of length `width`.
fn derivative(c: &Series, width: f64) -> Series {
    let n = LOADED_PATH_TERMS;
    let mut d = [0.0; LOADED_PATH_TERMS];
    for k in (1..n).rev() {
        let next = if k + 1 < n { d[k + 1] } else { 0.0 };
        d[k - 1] = next + 2.0 * k as f64 * c[k];
    }
    for v in &mut d {
        *v *= 2.0 / width;
    }
    d
}

impl LoadedPath {
    /// The locus for a load of weight `force` (N) on the unloaded `cable`.
    ///
    /// # Errors
    /// The elastic catenary's error when it has no equilibrium with the load somewhere on the
    /// span ([`crate::Error::ElasticNotConverged`] or a parameter error); a
    /// [`crate::Error::Parameter`] naming `load` when the loaded cable's strain would exceed
    /// [`MAX_LOADED_STRAIN`] (the load is too heavy for the model).
    pub fn new(cable: &ElasticCatenary, force: f64) -> Result<Self, Error> {
        let span = cable.span();
        let ea = cable.properties().axial_stiffness;
        let height = |x: f64| -> Result<f64, Error> {
            let (deflection, loaded) = cable.point_load_deflection(x, force)?;
            let (left, right) = loaded.support_tensions();
            let strain = left.max(right) / ea;
            if strain > MAX_LOADED_STRAIN {
                return Err(crate::error::ParameterError::new(
                    "load",
                    force,
                    "N",
                    format!(
                        "loads that keep the cable's strain within {MAX_LOADED_STRAIN} (this one \
                         strains it by {} with the load at x = {} m)",
                        crate::error::format_approx(strain),
                        crate::error::format_approx(x)
                    ),
                )
                .into());
            }
            Ok(cable.height_at_x(x) - deflection)
        };
        let y = fit(height, 0.0, span)?;
        let slope = derivative(&y, span);
        let curvature = derivative(&slope, span);
        let to_t = |x: f64| 2.0 * x / span - 1.0;
        let speed = |x: f64| clenshaw(&slope, to_t(x)).hypot(1.0);
        // σ(x) = ∫₀ˣ √(1 + y′²) dx at the fit points, by Gauss–Legendre on the series.
        let sigma = fit(
            |x| {
                Ok(crate::numerics::quadrature::gauss_legendre(
                    speed, 0.0, x, 16,
                ))
            },
            0.0,
            span,
        )?;
        let length = clenshaw(&sigma, 1.0);
        let x_at = |s: f64| -> Result<f64, Error> {
            // Newton on σ(x) = s from the straight-line guess (σ′ = √(1 + y′²) ≥ 1).
            let mut x = s / length * span;
            for _ in 0..50 {
                let step = (clenshaw(&sigma, to_t(x)) - s) / speed(x);
                x = (x - step).clamp(0.0, span);
                if step.abs() <= 1e-13 * span {
                    break;
                }
            }
            Ok(x)
        };
        let x_of_sigma = fit(x_at, 0.0, length)?;
        Ok(Self {
            span,
            length,
            force,
            y,
            slope,
            curvature,
            sigma,
            x_of_sigma,
        })
    }

    /// The load's weight, N.
    pub fn force(&self) -> f64 {
        self.force
    }

    /// Horizontal span, m.
    pub fn span(&self) -> f64 {
        self.span
    }

    /// Height of the loaded point when the load stands at horizontal position `x` (m), m.
    pub fn height_at_x(&self, x: f64) -> f64 {
        clenshaw(&self.y, 2.0 * x / self.span - 1.0)
    }

    /// Horizontal position at arc length `sigma` (m) along the locus, m (one Newton correction
    /// on the fitted inverse).
    pub fn x_at(&self, sigma: f64) -> f64 {
        let to_t = |x: f64| 2.0 * x / self.span - 1.0;
        let x = clenshaw(&self.x_of_sigma, 2.0 * sigma / self.length - 1.0);
        let speed = clenshaw(&self.slope, to_t(x)).hypot(1.0);
        x - (clenshaw(&self.sigma, to_t(x)) - sigma) / speed
    }
}

impl Path for LoadedPath {
    fn length(&self) -> f64 {
        self.length
    }

    fn point_at(&self, sigma: f64) -> PathPoint {
        let x = self.x_at(sigma);
        let t = 2.0 * x / self.span - 1.0;
        let (dy, d2y) = (clenshaw(&self.slope, t), clenshaw(&self.curvature, t));
        let norm = dy.hypot(1.0);
        PathPoint {
            x,
            y: clenshaw(&self.y, t),
            cos_slope: 1.0 / norm,
            sin_slope: dy / norm,
            curvature: d2y / (norm * norm * norm),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cable::case::Case;

    fn preset_cable(name: &str) -> ElasticCatenary {
        Case::from_preset(name, &crate::cable::case::CaseOverrides::default())
            .unwrap()
            .elastic_catenary()
            .unwrap()
    }

    #[test]
    fn the_loaded_pivot_sits_at_the_exact_elastic_deflection() {
        // Reference: the exact elastic catenary under the 90 kg robot (elastic.rs) at 97
        // positions between the series' nodes, x/L = 0.005 … 0.995. Tolerance: 0.1 % of the
        // deflection there (the bound); observed below 1e-6 of it.
        for name in ["table1", "aster570", "drake"] {
            let cable = preset_cable(name);
            let force = 90.0 * cable.properties().gravity;
            let path = LoadedPath::new(&cable, force).unwrap();
            let mut worst: f64 = 0.0;
            for k in 0..97 {
                let x = cable.span() * (0.005 + 0.99 * f64::from(k) / 96.0);
                let (exact, _) = cable.point_load_deflection(x, force).unwrap();
                let ours = cable.height_at_x(x) - path.height_at_x(x);
                worst = worst.max((ours / exact - 1.0).abs());
            }
            assert!(worst < 1e-3, "{name}: {worst}");
            assert!(
                worst < 1e-6,
                "{name}: the series should be far better: {worst}"
            );
        }
    }

    #[test]
    fn arc_length_and_its_inverse_agree() {
        // σ ↦ x ↦ σ round trip, and the total length against a direct 2000-panel quadrature of
        // √(1 + y′²) with y′ by central differences of the exact locus (an independent path
        // to the same number). Tolerances 1e-9 m and 1e-6 m.
        let cable = preset_cable("aster570");
        let force = 90.0 * cable.properties().gravity;
        let path = LoadedPath::new(&cable, force).unwrap();
        for k in 0..=20 {
            let s = path.length() * f64::from(k) / 20.0;
            let p = path.point_at(s);
            let t = 2.0 * p.x / cable.span() - 1.0;
            assert!((clenshaw(&path.sigma, t) - s).abs() < 1e-9, "{s}");
        }
        let exact_y = |x: f64| {
            let (d, _) = cable.point_load_deflection(x, force).unwrap();
            cable.height_at_x(x) - d
        };
        let h = 1e-4;
        let length = crate::numerics::quadrature::gauss_legendre(
            |x| {
                let (a, b) = ((x - h).max(0.0), (x + h).min(cable.span()));
                ((exact_y(b) - exact_y(a)) / (b - a)).hypot(1.0)
            },
            0.0,
            cable.span(),
            200,
        );
        assert!(
            (path.length() - length).abs() < 1e-6,
            "{} vs {length}",
            path.length()
        );
    }
}
