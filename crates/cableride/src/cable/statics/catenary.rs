//! Inextensible catenary statics (thesis §2.1.1, eqs. 1–5; physics.md §1).
//!
//! A uniform, perfectly flexible, inextensible cable hangs between a left support at (0, 0) and
//! a right support at (L, h) (y up, h = `height_difference`, zero for a level span):
//!
//! y(x) = a cosh(x/a − b) + c,  c = −a cosh b,
//!
//! with the catenary parameter a = H / w (H horizontal tension, w weight per length) and b
//! fixing the lowest point (the vertex, where the slope is zero) at x = a b. Writing
//! m(x) = x/a − b:
//!
//! | quantity | formula |
//! |---|---|
//! | height y(x) | a [cosh m(x) − cosh b] = 2a sinh(x/2a) sinh(x/2a − b) |
//! | arc length x_i → x_f | a [sinh m(x_f) − sinh m(x_i)] (thesis eq. 5) |
//! | inverse x(σ), σ from the left support | a [b + asinh(σ/a − sinh b)] |
//! | slope angle φ(x) | atan(sinh m(x)) |
//! | radius of curvature ρ(x) | a cosh² m(x) |
//! | tension T(x) | w a cosh m(x) = H / cos φ |
//!
//! The product forms are used where the plain ones would cancel catastrophically (very shallow
//! cables have a ≫ L), so every quantity keeps full relative precision for sag/span from 1e-6
//! up to beyond 1.
//!
//! **Sag convention.** For a level span the sag s is the drop of the mid-span point below the
//! supports (thesis Fig. 18). For an inclined span (h ≠ 0), [`Catenary::sag`] is the largest
//! vertical distance between the chord joining the supports and the cable, which occurs where
//! the cable is parallel to the chord; it reduces to the mid-span sag when h = 0.
//! [`Catenary::midspan_sag`] is the chord-to-cable distance at x = L/2.

use crate::error::Error;
use crate::error::{ParameterError, require_finite, require_positive};
use crate::numerics::brent;

/// Position, direction and curvature of the cable at one arc length, in cable coordinates
/// (x horizontal from the left support, y up), travelling toward the right support: the
/// tangent is (cos φ, sin φ) and the signed curvature κ is taken along the left normal
/// (−sin φ, cos φ), so κ > 0 on a sagging cable. A plain geometric value: the robot side
/// (`robot::path`) converts it into its own path point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CatenaryPoint {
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

/// A solved inextensible catenary: an immutable shape (see the module docs for the
/// equations and the sag convention).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Catenary {
    span: f64,
    height_difference: f64,
    a: f64,
    b: f64,
    /// sinh b and cosh b, cached: the robot model evaluates the path millions of times.
    sinh_b: f64,
    cosh_b: f64,
}

impl Catenary {
    /// Level span of `span` metres with mid-span sag `sag` metres (both finite and > 0).
    ///
    /// Solves s = a (cosh(L/2a) − 1) for a, in the variable u = L/(2a), with Brent's method on
    /// 2 sinh²(u/2)/u = 2s/L, whose left side is increasing from 0 (a unique root).
    ///
    /// ```
    /// use cableride::cable::Catenary;
    /// // Thesis Table 1: 137 m span, 2.5 m sag. The parabolic estimate is a ≈ L²/(8s).
    /// let c = Catenary::from_span_sag(137.0, 2.5).unwrap();
    /// assert!((c.a() / (137.0f64.powi(2) / 20.0) - 1.0).abs() < 1e-3);
    /// assert!((c.sag() - 2.5).abs() < 1e-12);
    /// ```
    pub fn from_span_sag(span: f64, sag: f64) -> Result<Self, Error> {
        Self::inclined_from_span_sag(span, 0.0, sag)
    }

    /// Level span of `span` metres holding a cable of total arc length `length` metres
    /// (`length` > `span`). Solves sinh(u)/u = S/L, u = L/(2a).
    pub fn from_span_length(span: f64, length: f64) -> Result<Self, Error> {
        Self::inclined_from_span_length(span, 0.0, length)
    }

    /// Level span from the cable's arc length S and mid-span sag s (`length` > 2 `sag`), in
    /// closed form: (S/2)² = s² + 2as gives a = (S²/4 − s²)/(2s), then L = 2a asinh(S/(2a)).
    /// This is how the thesis's Table 7 ("cable length 274 m, sag 9.7 m") is read.
    pub fn from_length_sag(length: f64, sag: f64) -> Result<Self, Error> {
        require_positive("length", length, "m")?;
        require_positive("sag", sag, "m")?;
        if length <= 2.0 * sag {
            // Name the value that is out of scale: a huge sag for an ordinary length (1e308 m
            // gave "length is outside (inf, ∞)"), or a tiny length for an ordinary sag.
            // The value farther from metre scale (in decades) is the one out of scale.
            let decades = |v: f64| v.log10().abs();
            return Err(if decades(sag) > decades(length) {
                ParameterError::new(
                    "sag",
                    sag,
                    "m",
                    format!(
                        "(0, length / 2) = (0, {}) m",
                        crate::error::format_value(0.5 * length)
                    ),
                )
            } else {
                ParameterError::new(
                    "length",
                    length,
                    "m",
                    format!(
                        "(2 × sag, ∞) = ({}, ∞) m",
                        crate::error::format_value(2.0 * sag)
                    ),
                )
            }
            .into());
        }
        let half = 0.5 * length;
        let a = (half - sag) * (half + sag) / (2.0 * sag);
        let span = 2.0 * a * (half / a).asinh();
        Self::from_parameters(span, 0.0, a, span / (2.0 * a))
            .checked(|| vec![("length".to_string(), length), ("sag".to_string(), sag)])
    }

    /// Inclined span: right support `height_difference` metres above the left one (negative
    /// for below), cable arc length `length` > √(L² + h²). Uses √(S² − h²) = 2a sinh(L/2a)
    /// for a and sinh(L/2a − b) = h / (2a sinh(L/2a)) for b.
    pub fn inclined_from_span_length(
        span: f64,
        height_difference: f64,
        length: f64,
    ) -> Result<Self, Error> {
        require_positive("span", span, "m")?;
        require_finite("height_difference", height_difference, "m")?;
        require_positive("length", length, "m")?;
        let chord = span.hypot(height_difference);
        if length <= chord {
            let what = if height_difference == 0.0 {
                format!("(span, ∞) = ({span}, ∞) m")
            } else {
                format!("(chord length, ∞) = ({chord}, ∞) m")
            };
            return Err(ParameterError::new("length", length, "m", what).into());
        }
        // r − 1 with r = √(S² − h²)/L, written without cancellation.
        let d = ((length - height_difference.abs()) * (length + height_difference.abs())).sqrt();
        let excess = (length - chord) * (length + chord) / (span * (d + span));
        let inputs = || {
            let mut inputs = vec![("span".to_string(), span), ("length".to_string(), length)];
            if height_difference != 0.0 {
                inputs.push(("height_difference".to_string(), height_difference));
            }
            inputs
        };
        let Some(u) = solve_increasing(sinhc_minus_one, excess, (6.0 * excess).sqrt()) else {
            return Err(Error::CatenaryNoSolution { inputs: inputs() });
        };
        Self::from_span_u(span, height_difference, u).checked(inputs)
    }

    /// Inclined span: right support `height_difference` metres above the left one, with sag
    /// `sag` measured as the largest vertical chord-to-cable distance (module docs). Reduces
    /// exactly to [`Catenary::from_span_sag`] when `height_difference` = 0.
    pub fn inclined_from_span_sag(
        span: f64,
        height_difference: f64,
        sag: f64,
    ) -> Result<Self, Error> {
        require_positive("span", span, "m")?;
        require_finite("height_difference", height_difference, "m")?;
        require_positive("sag", sag, "m")?;
        let relative = sag / span;
        let inputs = || {
            let mut inputs = vec![("span".to_string(), span), ("sag".to_string(), sag)];
            if height_difference != 0.0 {
                inputs.push(("height_difference".to_string(), height_difference));
            }
            inputs
        };
        let Some(u) = solve_increasing(
            |u| Self::from_span_u(span, height_difference, u).sag() / span,
            relative,
            4.0 * relative,
        ) else {
            return Err(Error::CatenaryNoSolution { inputs: inputs() });
        };
        Self::from_span_u(span, height_difference, u).checked(inputs)
    }

    /// The shape if everything derived from it is finite (span, a, b, c, their sinh/cosh, the
    /// arc length, the sag, the curvature and the mid-length point), else [`Error::CatenaryNoSolution`]: inputs near the ends of f64's range
    /// (a length of 1e308, a sag of 1e-301) overflow or underflow on the way and would
    /// otherwise hand NaN spans to every later computation.
    fn checked(self, inputs: impl FnOnce() -> Vec<(String, f64)>) -> Result<Self, Error> {
        // The parameters first: the derived quantities below clamp to [0, span].
        let parameters = [self.span, self.a, self.b, self.sinh_b, self.cosh_b];
        if !(parameters.iter().all(|v| v.is_finite()) && self.span > 0.0 && self.a > 0.0) {
            return Err(Error::CatenaryNoSolution { inputs: inputs() });
        }
        let mid = self.point_at_arc_length(0.5 * self.length());
        let finite = [
            self.span,
            self.a,
            self.b,
            self.sinh_b,
            self.cosh_b,
            self.c(),
            self.length(),
            self.sag(),
            self.min_radius_of_curvature(),
            mid.x,
            mid.y,
            mid.curvature,
        ]
        .iter()
        .all(|v| v.is_finite());
        if finite && self.span > 0.0 && self.a > 0.0 {
            Ok(self)
        } else {
            Err(Error::CatenaryNoSolution { inputs: inputs() })
        }
    }

    /// The catenary through both supports with u = L/(2a).
    fn from_span_u(span: f64, height_difference: f64, u: f64) -> Self {
        let a = span / (2.0 * u);
        let b = u - (height_difference / (2.0 * a * u.sinh())).asinh();
        Self::from_parameters(span, height_difference, a, b)
    }

    fn from_parameters(span: f64, height_difference: f64, a: f64, b: f64) -> Self {
        Self {
            span,
            height_difference,
            a,
            b,
            sinh_b: b.sinh(),
            cosh_b: b.cosh(),
        }
    }

    /// Horizontal span L, m.
    pub fn span(&self) -> f64 {
        self.span
    }

    /// Height of the right support above the left one, h, m.
    pub fn height_difference(&self) -> f64 {
        self.height_difference
    }

    /// Catenary parameter a = H/w, m.
    pub fn a(&self) -> f64 {
        self.a
    }

    /// Dimensionless offset b (the vertex is at x = a b).
    pub fn b(&self) -> f64 {
        self.b
    }

    /// Vertical offset c = −a cosh b, m (so that y(0) = 0).
    pub fn c(&self) -> f64 {
        -self.a * self.cosh_b
    }

    fn m(&self, x: f64) -> f64 {
        x / self.a - self.b
    }

    /// Height y(x), m (y up; the left support is at y = 0).
    pub fn height(&self, x: f64) -> f64 {
        let half = x / (2.0 * self.a);
        2.0 * self.a * half.sinh() * (half - self.b).sinh()
    }

    /// Slope angle φ(x) = atan(dy/dx), rad (positive where the cable rises with x).
    pub fn slope_angle(&self, x: f64) -> f64 {
        self.m(x).sinh().atan()
    }

    /// Radius of curvature ρ(x) = a cosh² m(x), m.
    pub fn radius_of_curvature(&self, x: f64) -> f64 {
        let ch = self.m(x).cosh();
        self.a * ch * ch
    }

    /// Curvature κ(x) = 1/ρ(x), 1/m.
    pub fn curvature(&self, x: f64) -> f64 {
        1.0 / self.radius_of_curvature(x)
    }

    /// Arc length from `x_start` to `x_end`, m (negative if `x_end` < `x_start`):
    /// a [sinh m(x_end) − sinh m(x_start)] = 2a cosh(mean m) sinh((x_end − x_start)/2a).
    pub fn arc_length_between(&self, x_start: f64, x_end: f64) -> f64 {
        let mean = 0.5 * (self.m(x_start) + self.m(x_end));
        2.0 * self.a * mean.cosh() * ((x_end - x_start) / (2.0 * self.a)).sinh()
    }

    /// Arc length σ(x) from the left support to `x`, m.
    pub fn arc_length_to(&self, x: f64) -> f64 {
        self.arc_length_between(0.0, x)
    }

    /// Total arc length S between the supports, m.
    pub fn length(&self) -> f64 {
        self.arc_length_between(0.0, self.span)
    }

    /// Horizontal position x(σ) at arc length `sigma` (m) from the left support, m: the
    /// inverse of [`Catenary::arc_length_to`].
    pub fn x_at_arc_length(&self, sigma: f64) -> f64 {
        self.a * (self.b + (sigma / self.a - self.sinh_b).asinh())
    }

    /// Position, direction and curvature at arc length `sigma` (m) from the left support,
    /// travelling toward the right support (see [`CatenaryPoint`] for the sign conventions).
    pub fn point_at_arc_length(&self, sigma: f64) -> CatenaryPoint {
        let sinh_m = sigma / self.a - self.sinh_b;
        let cosh_m = (1.0 + sinh_m * sinh_m).sqrt();
        let x = self.a * (self.b + sinh_m.asinh());
        CatenaryPoint {
            x,
            // a (cosh m − cosh b) with sinh m + sinh b = σ/a, written without cancellation:
            // y = σ (sinh m − sinh b) / (cosh m + cosh b).
            y: sigma * (sinh_m - self.sinh_b) / (cosh_m + self.cosh_b),
            cos_slope: 1.0 / cosh_m,
            sin_slope: sinh_m / cosh_m,
            curvature: 1.0 / (self.a * cosh_m * cosh_m),
        }
    }

    /// x of the vertex (lowest point, zero slope), m. Lies outside [0, L] on steep spans.
    pub fn lowest_point_x(&self) -> f64 {
        self.a * self.b
    }

    /// Where the cable is parallel to the chord, m: sinh m(x) = h / L.
    fn chord_parallel_x(&self) -> f64 {
        self.a * (self.b + (self.height_difference / self.span).asinh())
    }

    /// Largest vertical distance between the chord and the cable, m (the sag; module docs).
    pub fn sag(&self) -> f64 {
        let x = self.chord_parallel_x();
        self.height_difference * x / self.span - self.height(x)
    }

    /// Vertical chord-to-cable distance at mid-span x = L/2, m.
    pub fn midspan_sag(&self) -> f64 {
        0.5 * self.height_difference - self.height(0.5 * self.span)
    }

    /// Slope angles at the left and right supports, rad (φ(0), φ(L)). For a level span the
    /// left one is negative (the cable falls away from the support) and the right one
    /// positive, equal in magnitude.
    pub fn support_slope_angles(&self) -> (f64, f64) {
        (self.slope_angle(0.0), self.slope_angle(self.span))
    }

    /// Smallest radius of curvature on the span, m: a at the vertex if it lies on the span,
    /// otherwise at the support nearer to it.
    pub fn min_radius_of_curvature(&self) -> f64 {
        let x = self.lowest_point_x().clamp(0.0, self.span);
        self.radius_of_curvature(x)
    }

    /// Horizontal tension H = w a, N, for weight per length `weight_per_length` (N/m).
    pub fn horizontal_tension(&self, weight_per_length: f64) -> f64 {
        weight_per_length * self.a
    }

    /// Tension T(x) = w a cosh m(x), N, for weight per length `weight_per_length` (N/m).
    pub fn tension(&self, x: f64, weight_per_length: f64) -> f64 {
        weight_per_length * self.a * self.m(x).cosh()
    }

    /// Tensions at the left and right supports, N, for weight per length (N/m).
    pub fn support_tensions(&self, weight_per_length: f64) -> (f64, f64) {
        (
            self.tension(0.0, weight_per_length),
            self.tension(self.span, weight_per_length),
        )
    }
}

/// sinh(u)/u − 1, accurate for small u (series below 1e-2, where the direct form would lose
/// digits to cancellation).
fn sinhc_minus_one(u: f64) -> f64 {
    if u.abs() < 1e-2 {
        let u2 = u * u;
        u2 / 6.0 * (1.0 + u2 / 20.0 * (1.0 + u2 / 42.0 * (1.0 + u2 / 72.0)))
    } else {
        u.sinh() / u - 1.0
    }
}

/// Root u > 0 of `f(u) = target` for an increasing `f` with f(0⁺) = 0, starting from a guess:
/// brackets by factors of 4 around the guess, then Brent to full precision.
fn solve_increasing(f: impl Fn(f64) -> f64, target: f64, guess: f64) -> Option<f64> {
    let g = |u: f64| f(u) - target;
    let mut lo = guess.max(f64::MIN_POSITIVE) / 4.0;
    let mut hi = guess.max(f64::MIN_POSITIVE) * 4.0;
    for _ in 0..600 {
        if g(lo) <= 0.0 {
            break;
        }
        lo /= 4.0;
    }
    for _ in 0..600 {
        let v = g(hi);
        if v >= 0.0 || !v.is_finite() {
            break;
        }
        hi *= 4.0;
    }
    // u beyond ~700 overflows cosh; clamp the bracket to where f is finite.
    // Bounded: once lo and hi are adjacent floats the midpoint can round to hi, and the loop
    // never ended (a height difference of -1e308 m hung `catenary`, issue 13).
    for _ in 0..2200 {
        let mid = 0.5 * (lo + hi);
        if g(hi).is_finite()
            || hi.partial_cmp(&lo) != Some(core::cmp::Ordering::Greater)
            || mid == hi
        {
            break;
        }
        hi = mid;
    }
    brent(g, lo, hi, 0.0, 200)
}
