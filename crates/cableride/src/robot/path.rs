//! The curve a robot's pivot follows, parametrised by arc length σ.
//!
//! Frame (docs/conventions.md): x horizontal, y up. At each point the path gives the slope
//! angle φ through `(cos φ, sin φ)` (tangent e_t = (cos φ, sin φ), pointing toward increasing
//! σ) and the signed curvature κ along the left normal e_n = (−sin φ, cos φ): κ > 0 when the
//! centre of curvature is on the e_n side, i.e. above a sagging cable. A point moving with
//! speed v and path acceleration a then has the absolute acceleration
//! a e_t + v² κ e_n (physics.md §8).
//!
//! These are cable (world) coordinates. A robot travelling toward the left support sees the
//! path in its own mirrored frame (x forward): [`super::TravelPath`] handles that, flipping the
//! slope's sign and keeping κ (the centre of curvature stays on the same side).

use crate::cable::Catenary;
use crate::cable::catenary::CatenaryPoint;

/// Position, direction and curvature of a path at one arc length.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PathPoint {
    /// Horizontal position, m.
    pub x: f64,
    /// Height, m (y up).
    pub y: f64,
    /// cos φ of the slope angle φ (dimensionless).
    pub cos_slope: f64,
    /// sin φ of the slope angle φ (dimensionless).
    pub sin_slope: f64,
    /// Signed curvature κ along the left normal, 1/m (positive on a sagging cable).
    pub curvature: f64,
}

impl From<CatenaryPoint> for PathPoint {
    /// The same point, field by field (no arithmetic).
    fn from(p: CatenaryPoint) -> Self {
        Self {
            x: p.x,
            y: p.y,
            cos_slope: p.cos_slope,
            sin_slope: p.sin_slope,
            curvature: p.curvature,
        }
    }
}

impl PathPoint {
    /// Slope angle φ, rad (positive uphill in the direction of increasing arc length).
    pub fn slope_angle(&self) -> f64 {
        self.sin_slope.atan2(self.cos_slope)
    }
}

/// A curve parametrised by arc length σ ∈ [0, length()].
pub trait Path {
    /// Total arc length, m.
    fn length(&self) -> f64;
    /// The point at arc length `sigma` (m) from the start. Outside [0, length()] the curve is
    /// extrapolated analytically.
    fn point_at(&self, sigma: f64) -> PathPoint;
}

impl Path for Catenary {
    fn length(&self) -> f64 {
        Catenary::length(self)
    }

    fn point_at(&self, sigma: f64) -> PathPoint {
        self.point_at_arc_length(sigma).into()
    }
}

/// A straight line from `(x0, y0)` at slope angle `slope` (rad), of a given length: the
/// zero-curvature path used in tests and for rigid rails.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StraightPath {
    /// Start x, m.
    pub x0: f64,
    /// Start y, m.
    pub y0: f64,
    /// Slope angle φ, rad (0 = horizontal, positive uphill).
    pub slope: f64,
    /// Length, m.
    pub length: f64,
}

impl StraightPath {
    /// A horizontal line of `length` metres starting at the origin.
    pub fn horizontal(length: f64) -> Self {
        Self {
            x0: 0.0,
            y0: 0.0,
            slope: 0.0,
            length,
        }
    }
}

impl Path for StraightPath {
    fn length(&self) -> f64 {
        self.length
    }

    fn point_at(&self, sigma: f64) -> PathPoint {
        let (s, c) = self.slope.sin_cos();
        PathPoint {
            x: self.x0 + sigma * c,
            y: self.y0 + sigma * s,
            cos_slope: c,
            sin_slope: s,
            curvature: 0.0,
        }
    }
}
