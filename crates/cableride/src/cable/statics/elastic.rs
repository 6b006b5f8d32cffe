//! Elastic catenary statics (Irvine, *Cable Structures*, 1981, §2.3; physics.md §5), with an
//! optional point load: the exact static answer for a robot standing on a real conductor.
//!
//! Lagrangian coordinate s ∈ [0, L₀] along the **unstretched** cable from the left support,
//! w₀ = μ g the weight per unstretched length, EA the axial stiffness, H the horizontal
//! tension (constant along the span) and V the vertical tension component at the left
//! support (positive when the left support holds the cable up). With
//! Q(s) = V − w₀ s − P·1(s > s_p) (a point load P at s_p), the tension is T = √(H² + Q²), the
//! strain T/EA, and integrating dx/ds = H/EA + H/T, dy_down/ds = Q/EA + Q/T gives, on any
//! stretch of cable without a point load (physics.md §5 for P = 0):
//!
//! | quantity | formula |
//! |---|---|
//! | x(s) | H s/EA + (H/w₀)[asinh(V/H) − asinh(Q(s)/H)] |
//! | y_down(s) | (V s − w₀ s²/2)/EA + (1/w₀)[√(H² + V²) − √(H² + Q(s)²)] |
//!
//! and the point load adds a kink where Q drops by P. The two end conditions
//! x(L₀) = L, y(L₀) = h (right support h above the left one, y up) fix H and V; they are solved
//! by Newton's method with the analytic Jacobian (the matrix ∂(x, y_down)/∂(H, V) is symmetric,
//! the flexibility matrix of the cable). As EA → ∞ this tends to the inextensible
//! [`Catenary`] of length L₀.
//!
//! Deflection under a load: the **drop of the loaded point below the unloaded cable at the
//! same x** (positive down, physics.md §0). The load position is given as the horizontal
//! position of the loaded point (`x`); the material point carrying it is found by root finding.

use crate::cable::Catenary;
use crate::cable::ranges::require_physical;
use crate::error::Error;
use crate::error::{ParameterError, require_finite, require_non_negative, require_positive};
use crate::numerics::brent;

/// Material properties of a cable: what the elastic catenary, Irvine's theory and the
/// lumped-mass cable need.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CableProperties {
    /// Mass per unit unstretched length μ, kg/m (> 0).
    pub mass_per_length: f64,
    /// Axial stiffness EA, N (> 0).
    pub axial_stiffness: f64,
    /// Gravitational acceleration g, m/s² (> 0).
    pub gravity: f64,
}

impl CableProperties {
    /// Check every field, naming the first one out of its domain.
    pub fn validate(&self) -> Result<(), ParameterError> {
        // Physical ranges (crate::cable::ranges): μ = 1e-300 kg/m under g = 1e308 m/s² gave
        // infinite wave speeds and frequencies (issue 13).
        require_physical("mass_per_length", self.mass_per_length)?;
        require_physical("axial_stiffness", self.axial_stiffness)?;
        require_physical("gravity", self.gravity)?;
        Ok(())
    }

    /// Weight per unstretched length w₀ = μ g, N/m.
    pub fn weight_per_length(&self) -> f64 {
        self.mass_per_length * self.gravity
    }
}

/// A point load on the cable.
#[derive(Debug, Clone, Copy, PartialEq)]
struct PointLoad {
    /// Unstretched arc length from the left support to the load, m.
    material_position: f64,
    /// Load, N (downward).
    force: f64,
}

/// A solved elastic catenary (module docs), possibly carrying one point load.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ElasticCatenary {
    properties: CableProperties,
    span: f64,
    height_difference: f64,
    unstretched_length: f64,
    horizontal_tension: f64,
    vertical_reaction: f64,
    load: Option<PointLoad>,
}

/// Geometry of one piece of cable without a point load: contribution to the end position and
/// its derivatives with respect to (H, V).
struct Piece {
    dx: f64,
    dy_down: f64,
    /// ∂dx/∂H, ∂dx/∂V (= ∂dy/∂H), ∂dy/∂V.
    jac: [f64; 3],
}

/// √(H² + a²) − √(H² + b²) without cancellation.
fn hyp_difference(h: f64, a: f64, b: f64) -> f64 {
    (a - b) * (a + b) / (h.hypot(a) + h.hypot(b))
}

impl ElasticCatenary {
    /// Level or inclined span `span` (m), right support `height_difference` (m) above the left
    /// one, holding a cable of unstretched length `unstretched_length` (m). The unstretched
    /// length may be shorter than the chord (the cable is then pre-stretched).
    ///
    /// ```
    /// use cableride::cable::{CableProperties, ElasticCatenary};
    /// // Thesis Table 1 steel rod (r = 0.025 m, E = 180 GPa, ρ = 7847 kg/m³).
    /// let area = std::f64::consts::PI * 0.025f64.powi(2);
    /// let rod = CableProperties { mass_per_length: 7847.0 * area, axial_stiffness: 180e9 * area, gravity: 9.81 };
    /// let c = ElasticCatenary::from_span_sag(&rod, 137.0, 2.5).unwrap();
    /// let again = ElasticCatenary::from_unstretched_length(&rod, 137.0, 0.0, c.unstretched_length()).unwrap();
    /// assert!((again.sag() - 2.5).abs() < 1e-9);
    /// ```
    pub fn from_unstretched_length(
        properties: &CableProperties,
        span: f64,
        height_difference: f64,
        unstretched_length: f64,
    ) -> Result<Self, Error> {
        properties.validate()?;
        require_positive("span", span, "m")?;
        require_finite("height_difference", height_difference, "m")?;
        require_positive("unstretched_length", unstretched_length, "m")?;
        let mut cable = Self {
            properties: *properties,
            span,
            height_difference,
            unstretched_length,
            horizontal_tension: 0.0,
            vertical_reaction: 0.0,
            load: None,
        };
        let (h0, v0) = cable.initial_guess();
        cable.solve_end_conditions(h0, v0)?;
        // A converged solve can still have overflowed on the way (a sag of 1e-300 m puts H
        // near 1e304 N): refuse a shape whose numbers are not finite (issue 13).
        let numbers = [
            cable.horizontal_tension,
            cable.vertical_reaction,
            cable.stretched_length(),
            cable.sag(),
        ];
        if !numbers.iter().all(|v| v.is_finite()) {
            return Err(Error::CatenaryNoSolution {
                inputs: vec![
                    ("span".into(), span),
                    ("unstretched_length".into(), unstretched_length),
                ],
            });
        }
        Ok(cable)
    }

    /// Level span `span` (m) with unloaded mid-span sag `sag` (m): finds the unstretched
    /// length whose elastic catenary sags by `sag` (Brent on L₀; sag increases with L₀).
    pub fn from_span_sag(properties: &CableProperties, span: f64, sag: f64) -> Result<Self, Error> {
        properties.validate()?;
        require_positive("span", span, "m")?;
        require_positive("sag", sag, "m")?;
        let inextensible = Catenary::from_span_sag(span, sag).map_err(|_| {
            ParameterError::new("sag", sag, "m", "(0, ∞) with a representable catenary")
        })?;
        let w = properties.weight_per_length();
        let stretched = inextensible.length();
        let t_max = inextensible.support_tensions(w).0;
        // The stretched length of the answer is ≈ the inextensible length, so L₀ lies just
        // below it; bracket from the strain at the largest tension.
        let hi = stretched;
        let mut lo = stretched / (1.0 + 2.0 * t_max / properties.axial_stiffness);
        let sag_of = |length: f64| -> Result<f64, Error> {
            Ok(Self::from_unstretched_length(properties, span, 0.0, length)?.sag())
        };
        let mut tries = 0;
        while sag_of(lo)? > sag {
            lo *= 0.9;
            tries += 1;
            if tries > 200 {
                return Err(Error::ElasticNotConverged {
                    iterations: tries,
                    residual_m: sag,
                });
            }
        }
        let mut failure = None;
        let length = brent(
            |l| match sag_of(l) {
                Ok(s) => s - sag,
                Err(e) => {
                    failure = Some(e);
                    f64::NAN
                }
            },
            lo,
            hi,
            1e-13 * hi,
            200,
        );
        if let Some(e) = failure {
            return Err(e);
        }
        let length = length.ok_or(Error::ElasticNotConverged {
            iterations: 200,
            residual_m: sag,
        })?;
        Self::from_unstretched_length(properties, span, 0.0, length)
    }

    fn initial_guess(&self) -> (f64, f64) {
        let w = self.properties.weight_per_length();
        let total = w * self.unstretched_length + self.load.map_or(0.0, |p| p.force);
        // Inextensible catenary of the same length when it exists, else a taut guess.
        let h = if let Ok(c) = Catenary::inclined_from_span_length(
            self.span,
            self.height_difference,
            self.unstretched_length,
        ) {
            c.horizontal_tension(w)
        } else {
            let chord = self.span.hypot(self.height_difference);
            let stretch = self.properties.axial_stiffness * (chord / self.unstretched_length - 1.0);
            stretch.max(total)
        };
        (h, 0.5 * total - h * self.height_difference / self.span)
    }

    /// The pieces of cable between the supports and the load, as (s_start, s_end, Q_start).
    fn pieces(&self, h: f64, v: f64, upto: f64) -> impl Iterator<Item = Piece> + '_ {
        let w = self.properties.weight_per_length();
        let ea = self.properties.axial_stiffness;
        let mut bounds = [(0.0, upto, v); 2];
        let mut count = 1;
        if let Some(load) = self.load
            && load.material_position < upto
        {
            let sp = load.material_position;
            bounds[0] = (0.0, sp, v);
            bounds[1] = (sp, upto, v - w * sp - load.force);
            count = 2;
        }
        bounds.into_iter().take(count).map(move |(sa, sb, qa)| {
            let len = sb - sa;
            let qb = qa - w * len;
            let (ta, tb) = (h.hypot(qa), h.hypot(qb));
            let asinh_diff = (qa / h).asinh() - (qb / h).asinh();
            let ratio_diff = qa / ta - qb / tb;
            let cross = (h / w) * (1.0 / ta - 1.0 / tb);
            Piece {
                dx: h * len / ea + (h / w) * asinh_diff,
                dy_down: 0.5 * (qa + qb) * len / ea + hyp_difference(h, qa, qb) / w,
                jac: [
                    len / ea + (asinh_diff - ratio_diff) / w,
                    cross,
                    len / ea + ratio_diff / w,
                ],
            }
        })
    }

    /// End position (x, y_down) of the material point `s` and its Jacobian for trial (H, V).
    fn end_point(&self, h: f64, v: f64, s: f64) -> (f64, f64, [f64; 3]) {
        self.pieces(h, v, s)
            .fold((0.0, 0.0, [0.0; 3]), |(x, y, j), p| {
                (
                    x + p.dx,
                    y + p.dy_down,
                    [j[0] + p.jac[0], j[1] + p.jac[1], j[2] + p.jac[2]],
                )
            })
    }

    fn solve_end_conditions(&mut self, mut h: f64, mut v: f64) -> Result<(), Error> {
        let target = (self.span, -self.height_difference);
        let scale = self.span.hypot(self.height_difference);
        let residual = |c: &Self, h: f64, v: f64| {
            let (x, y, _) = c.end_point(h, v, c.unstretched_length);
            (x - target.0, y - target.1)
        };
        let norm = |r: (f64, f64)| r.0.hypot(r.1);
        let mut r = residual(self, h, v);
        const MAX_ITER: usize = 100;
        for _ in 0..MAX_ITER {
            if norm(r) <= 1e-12 * scale {
                self.horizontal_tension = h;
                self.vertical_reaction = v;
                return Ok(());
            }
            let (_, _, j) = self.end_point(h, v, self.unstretched_length);
            let det = j[0] * j[2] - j[1] * j[1];
            let dh = -(j[2] * r.0 - j[1] * r.1) / det;
            let dv = -(-j[1] * r.0 + j[0] * r.1) / det;
            // Backtrack until H stays positive and the residual falls.
            let mut step = 1.0;
            let mut accepted = false;
            for _ in 0..60 {
                let (hn, vn) = (h + step * dh, v + step * dv);
                if hn > 0.0 && hn.is_finite() && vn.is_finite() {
                    let rn = residual(self, hn, vn);
                    if norm(rn).is_finite() && norm(rn) < norm(r) {
                        h = hn;
                        v = vn;
                        r = rn;
                        accepted = true;
                        break;
                    }
                }
                step *= 0.5;
            }
            if !accepted {
                break;
            }
        }
        if norm(r) <= 1e-10 * scale {
            self.horizontal_tension = h;
            self.vertical_reaction = v;
            return Ok(());
        }
        Err(Error::ElasticNotConverged {
            iterations: MAX_ITER,
            residual_m: norm(r),
        })
    }

    /// The same cable with a point load `force` (N, downward, ≥ 0) attached at the material
    /// point `material_position` (m of unstretched cable from the left support).
    pub fn with_point_load_at_material(
        &self,
        material_position: f64,
        force: f64,
    ) -> Result<Self, Error> {
        require_non_negative("load_force", force, "N")?;
        if !(material_position.is_finite()
            && material_position >= 0.0
            && material_position <= self.unstretched_length)
        {
            return Err(ParameterError::new(
                "load_material_position",
                material_position,
                "m",
                format!(
                    "[0, {}] m (the unstretched length)",
                    self.unstretched_length
                ),
            )
            .into());
        }
        let mut loaded = Self {
            load: Some(PointLoad {
                material_position,
                force,
            }),
            ..*self
        };
        // Start from this cable's reactions with the load shared by the supports.
        let share = force * (1.0 - material_position / self.unstretched_length);
        let h0 = self.horizontal_tension;
        loaded.solve_end_conditions(h0, self.vertical_reaction + share)?;
        Ok(loaded)
    }

    /// The same cable with a point load `force` (N) whose loaded point lies at horizontal
    /// position `x` (m, in [0, L]). Finds the material point by Brent's method.
    pub fn with_point_load_at_x(&self, x: f64, force: f64) -> Result<Self, Error> {
        require_non_negative("load_force", force, "N")?;
        if !(x.is_finite() && (0.0..=self.span).contains(&x)) {
            return Err(ParameterError::new(
                "load_position",
                x / self.span,
                "",
                "[0, 1] (fraction of the span)",
            )
            .into());
        }
        if x == 0.0 || x == self.span {
            let s = if x == 0.0 {
                0.0
            } else {
                self.unstretched_length
            };
            return self.with_point_load_at_material(s, force);
        }
        let mut failure = None;
        let mut last = None;
        let s = brent(
            |s| match self.with_point_load_at_material(s, force) {
                Ok(c) => {
                    let xs = c.position(s).0;
                    last = Some(c);
                    xs - x
                }
                Err(e) => {
                    failure = Some(e);
                    f64::NAN
                }
            },
            0.0,
            self.unstretched_length,
            1e-12 * self.unstretched_length,
            200,
        );
        if let Some(e) = failure {
            return Err(e);
        }
        let s = s.ok_or(Error::ElasticNotConverged {
            iterations: 200,
            residual_m: f64::NAN,
        })?;
        match last {
            Some(c) if c.load.map(|l| l.material_position) == Some(s) => Ok(c),
            _ => self.with_point_load_at_material(s, force),
        }
    }

    /// Drop of the loaded point below this (unloaded) cable at the same x, m (positive down),
    /// for a point load `force` (N) at horizontal position `x` (m), with the loaded cable.
    pub fn point_load_deflection(
        &self,
        x: f64,
        force: f64,
    ) -> Result<(f64, ElasticCatenary), Error> {
        let loaded = self.with_point_load_at_x(x, force)?;
        let s = loaded.load.map_or(0.0, |l| l.material_position);
        let (_, y_loaded) = loaded.position(s);
        Ok((self.height_at_x(x) - y_loaded, loaded))
    }

    /// Deflection under the load (m, positive down) for each horizontal load position in `xs`
    /// (m): the static profile traced by a load moving slowly along the span.
    pub fn point_load_deflection_profile(&self, xs: &[f64], force: f64) -> Result<Vec<f64>, Error> {
        xs.iter()
            .map(|&x| self.point_load_deflection(x, force).map(|(d, _)| d))
            .collect()
    }

    /// Material properties.
    pub fn properties(&self) -> &CableProperties {
        &self.properties
    }

    /// Horizontal span L, m.
    pub fn span(&self) -> f64 {
        self.span
    }

    /// Height of the right support above the left one, m.
    pub fn height_difference(&self) -> f64 {
        self.height_difference
    }

    /// Unstretched length L₀, m.
    pub fn unstretched_length(&self) -> f64 {
        self.unstretched_length
    }

    /// Horizontal tension H, N.
    pub fn horizontal_tension(&self) -> f64 {
        self.horizontal_tension
    }

    /// Vertical tension component at the left support V, N (positive: the support holds the
    /// cable up).
    pub fn left_vertical_reaction(&self) -> f64 {
        self.vertical_reaction
    }

    /// Point load (material position m, force N), if any.
    pub fn point_load(&self) -> Option<(f64, f64)> {
        self.load.map(|l| (l.material_position, l.force))
    }

    /// Q(s) = V − w₀ s − P·1(s > s_p), the downward-going vertical tension component, N, just
    /// after material point `s`.
    fn vertical_force(&self, s: f64) -> f64 {
        let w = self.properties.weight_per_length();
        let p = self
            .load
            .filter(|l| s > l.material_position)
            .map_or(0.0, |l| l.force);
        self.vertical_reaction - w * s - p
    }

    /// Position (x, y) of material point `s` (m of unstretched length from the left support),
    /// m, with y up (the left support at (0, 0)).
    pub fn position(&self, s: f64) -> (f64, f64) {
        let (x, y_down, _) = self.end_point(self.horizontal_tension, self.vertical_reaction, s);
        (x, -y_down)
    }

    /// Tension T(s) = √(H² + Q(s)²), N, at material point `s` (just past a point load there).
    pub fn tension(&self, s: f64) -> f64 {
        self.horizontal_tension.hypot(self.vertical_force(s))
    }

    /// Tensions at the left and right supports, N.
    pub fn support_tensions(&self) -> (f64, f64) {
        (self.tension(0.0), self.tension(self.unstretched_length))
    }

    /// Stretched length Σ (1 + T/EA) ds, m.
    pub fn stretched_length(&self) -> f64 {
        // ∫ T ds on each load-free piece: ∫√(H² + Q²) dQ / w₀ in closed form.
        let w = self.properties.weight_per_length();
        let h = self.horizontal_tension;
        let prim = |q: f64| 0.5 * (q * h.hypot(q) + h * h * (q / h).asinh());
        let mut total = 0.0;
        let mut pieces = vec![(0.0, self.unstretched_length)];
        if let Some(l) = self.load {
            pieces = vec![
                (0.0, l.material_position),
                (l.material_position, self.unstretched_length),
            ];
        }
        for (sa, sb) in pieces {
            let qa = if sa == 0.0 {
                self.vertical_reaction
            } else {
                self.vertical_force(sa)
            };
            let qb = qa - w * (sb - sa);
            total += (prim(qa) - prim(qb)) / w;
        }
        self.unstretched_length + total / self.properties.axial_stiffness
    }

    /// Material point at horizontal position `x` (m), by Brent's method (x(s) increases).
    pub fn material_at_x(&self, x: f64) -> f64 {
        if x <= 0.0 {
            return 0.0;
        }
        if x >= self.span {
            return self.unstretched_length;
        }
        brent(
            |s| self.position(s).0 - x,
            0.0,
            self.unstretched_length,
            1e-13 * self.unstretched_length,
            200,
        )
        .unwrap_or(f64::NAN)
    }

    /// Height y(x), m (y up), of the cable at horizontal position `x` (m).
    pub fn height_at_x(&self, x: f64) -> f64 {
        self.position(self.material_at_x(x)).1
    }

    /// Mid-span sag, m: vertical distance from the chord to the cable at x = L/2.
    pub fn sag(&self) -> f64 {
        0.5 * self.height_difference - self.height_at_x(0.5 * self.span)
    }

    /// `n` + 1 points (x, y) (m, y up) equally spaced in material coordinate.
    pub fn shape(&self, n: usize) -> Vec<(f64, f64)> {
        let n = n.max(1);
        (0..=n)
            .map(|k| self.position(self.unstretched_length * k as f64 / n as f64))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn thesis_rod() -> CableProperties {
        // Thesis Table 1 steel rod: r = 0.025 m, E = 180 GPa, mass density
        // 76980 N/m³ / 9.81 ≈ 7847 kg/m³ (physics.md §3; reference.rs).
        crate::cable::conductor::thesis_rod_properties(crate::reference::ROUNDED_STEEL_MASS_DENSITY)
    }

    #[test]
    fn tends_to_the_inextensible_catenary_as_ea_grows() {
        // Same unstretched length as the inextensible catenary of the thesis's Table 1 span.
        let cat = Catenary::from_span_sag(137.0, 2.5).unwrap();
        let mut props = thesis_rod();
        let w = props.weight_per_length();
        let mut previous = f64::INFINITY;
        for ea in [1e9, 1e11, 1e13] {
            props.axial_stiffness = ea;
            let c =
                ElasticCatenary::from_unstretched_length(&props, 137.0, 0.0, cat.length()).unwrap();
            // Independent first-order estimate (parabolic cable, length L + 8s²/(3L)): the
            // stretch H L/EA lengthens the cable, raising the sag by ds/s = (3/16)(L/s)² H/EA
            // and lowering H by the same fraction.
            let h_inext = w * cat.a();
            let predicted = 3.0 / 16.0 * (137.0_f64 / 2.5).powi(2) * h_inext / ea;
            let gap = 1.0 - c.horizontal_tension() / h_inext;
            assert!(
                gap > 0.0 && gap < previous,
                "EA = {ea}: relative H gap {gap}"
            );
            if ea > 1e10 {
                assert!(
                    (gap / predicted - 1.0).abs() < 0.02,
                    "EA {ea}: {gap} vs {predicted}"
                );
            }
            previous = gap;
            for k in 1..10 {
                let x = 137.0 * f64::from(k) / 10.0;
                let dy = (c.height_at_x(x) - cat.height(x)).abs();
                assert!(dy < 1.1 * predicted * 2.5 + 1e-10, "EA {ea} x {x}: {dy}");
            }
        }
    }

    #[test]
    fn inclined_span_matches_the_inclined_catenary_when_stiff() {
        // 300 m span, right support 40 m higher, length 320 m (an arbitrary steep span).
        let cat = Catenary::inclined_from_span_length(300.0, 40.0, 320.0).unwrap();
        let props = CableProperties {
            mass_per_length: 1.571,
            axial_stiffness: 1e14,
            gravity: 9.81,
        };
        let c = ElasticCatenary::from_unstretched_length(&props, 300.0, 40.0, 320.0).unwrap();
        let w = props.weight_per_length();
        assert!((c.horizontal_tension() / (w * cat.a()) - 1.0).abs() < 1e-8);
        let (x_end, y_end) = c.position(320.0);
        assert!((x_end - 300.0).abs() < 1e-9 && (y_end - 40.0).abs() < 1e-9);
        for k in 1..10 {
            let x = 30.0 * f64::from(k);
            assert!((c.height_at_x(x) - cat.height(x)).abs() < 1e-6);
        }
    }

    #[test]
    fn from_span_sag_reproduces_the_sag_and_the_stretch() {
        let props = thesis_rod();
        let c = ElasticCatenary::from_span_sag(&props, 137.0, 2.5).unwrap();
        assert!((c.sag() - 2.5).abs() < 1e-9);
        // The stretched length equals the geometric arc length of the (inextensible-shaped)
        // curve with the same span and sag to O(T/EA · sag²/span²), and exceeds L₀ by
        // ≈ H L / EA (independent estimate: mean tension ≈ H for a shallow cable).
        let cat = Catenary::from_span_sag(137.0, 2.5).unwrap();
        let stretch = c.stretched_length() - c.unstretched_length();
        let estimate = c.horizontal_tension() * 137.0 / props.axial_stiffness;
        assert!(
            (stretch / estimate - 1.0).abs() < 0.01,
            "{stretch} vs {estimate}"
        );
        assert!((c.stretched_length() / cat.length() - 1.0).abs() < 1e-6);
        // Vertical equilibrium: V_left + V_right = weight (level span, symmetric: V = W/2).
        let w_total = props.weight_per_length() * c.unstretched_length();
        assert!((c.left_vertical_reaction() / (0.5 * w_total) - 1.0).abs() < 1e-10);
    }

    #[test]
    fn point_load_satisfies_equilibrium_and_symmetry() {
        let props = thesis_rod();
        let c = ElasticCatenary::from_span_sag(&props, 137.0, 2.5).unwrap();
        let p = 90.0 * 9.81;
        let (d_left, loaded_left) = c.point_load_deflection(0.3 * 137.0, p).unwrap();
        let (d_right, loaded_right) = c.point_load_deflection(0.7 * 137.0, p).unwrap();
        // Mirror symmetry of a level span: loads at x/L = 0.3 and 0.7 deflect equally.
        assert!((d_left - d_right).abs() < 1e-9 * d_left.abs().max(1.0));
        assert!(
            (loaded_left.horizontal_tension() - loaded_right.horizontal_tension()).abs()
                < 1e-7 * loaded_left.horizontal_tension()
        );
        // The loaded point sits where it was asked to.
        let (s, _) = loaded_left.point_load().unwrap();
        assert!((loaded_left.position(s).0 - 0.3 * 137.0).abs() < 1e-8);
        // The load raises H, and the deflection is positive (down).
        assert!(loaded_left.horizontal_tension() > c.horizontal_tension());
        assert!(d_left > 0.0);
        // Kink: the slope jumps by P/H at the load (vertical force balance at the point).
        let q_before = loaded_left.vertical_force(s - 1e-12);
        let q_after = loaded_left.vertical_force(s + 1e-12);
        assert!(((q_before - q_after) - p).abs() < 1e-6 * p);
        // Zero load changes nothing.
        let (d0, _) = c.point_load_deflection(0.4 * 137.0, 0.0).unwrap();
        assert!(d0.abs() < 1e-9);
    }

    #[test]
    fn bad_inputs_name_the_parameter() {
        let mut props = thesis_rod();
        props.axial_stiffness = -1.0;
        match ElasticCatenary::from_span_sag(&props, 137.0, 2.5) {
            Err(Error::Parameter(e)) => assert_eq!(e.name, "axial_stiffness"),
            other => panic!("expected a parameter error, got {other:?}"),
        }
        let c = ElasticCatenary::from_span_sag(&thesis_rod(), 137.0, 2.5).unwrap();
        match c.with_point_load_at_x(200.0, 10.0) {
            Err(Error::Parameter(e)) => assert_eq!(e.name, "load_position"),
            other => panic!("expected a parameter error, got {other:?}"),
        }
        assert!(ElasticCatenary::from_span_sag(&thesis_rod(), 137.0, f64::NAN).is_err());
    }
}
