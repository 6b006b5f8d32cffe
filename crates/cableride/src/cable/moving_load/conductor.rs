//! Conductor and moving-load inputs shared by every cable-under-moving-load model, with the
//! thesis's named presets (thesis §2.2 Tables 1–2, §2.3.1 Table 4; physics.md §2–4).
//!
//! A [`Conductor`] is the cable: level span, mid-span sag, cross-section, material and a
//! structural damping ratio. A [`MovingLoad`] is the robot riding it: mass, horizontal speed,
//! where it starts and how far it travels (toward the right support), and g. Every model
//! (two spring-mass, beam, string, and later the elastic and lumped-mass cables) takes
//! `(&Conductor, &MovingLoad)` so one set of inputs drives every comparison.
//!
//! | field | unit | domain |
//! |---|---|---|
//! | `span` L | m | [0.1, 1e5] |
//! | `sag` s (mid-span, level supports) | m | [1e-7 L, L] |
//! | `area` A | m² | [1e-8, 1] |
//! | `second_moment_of_area` I (beam bending) | m⁴ | [1e-20, 1] |
//! | `youngs_modulus` E | Pa | [1e3, 1e13] |
//! | `mass_density` ρ (kg/m³, not a weight density) | kg/m³ | [1, 1e5] |
//! | `damping_ratio` ζ (viscous, of the model's fundamental mode) | – | [0, 1) |
//! | `mass` m of the load | kg | [1e-9, 1e6] |
//! | `speed` v (horizontal) | m/s | [1e-6, 1e4] |
//! | `start_x` x₀ (from the left support) | m | 0 or [1e-9 L, L) |
//! | `distance` (horizontal, toward the right support) | m | (0, L − x₀] |
//! | `gravity` g | m/s² | [0.01, 1000] |
//!
//! The ranges are physical (a 10 cm to 100 km span, a sag from a micro-strain-taut wire to one
//! span, areas from a 0.1 mm wire to a 1 m² bar, moduli from rubber to diamond and beyond) and
//! wide; outside them the models' numbers overflow or underflow (a sag of 1e-200 m, a mass of
//! 1e308 kg/m gave inf, NaN and aborted eigen solves, issue 13). They are [`RANGES`].
//!
//! The thesis gives weight densities (Table 4: 76980 N/m³ for steel); convert them with
//! [`mass_density_from_weight_density`] (76980 / 9.81 = 7847 kg/m³).

use crate::STANDARD_GRAVITY;
use crate::cable::catenary::Catenary;
use crate::cable::elastic::CableProperties;
use crate::error::Error;
use crate::error::{ParameterError, require_non_negative, require_positive};
use std::f64::consts::PI;

/// Steel mass density implied by the thesis's Table 4 weight density, kg/m³
/// (76980 N/m³ / 9.81 m/s², physics.md §3; defined in [`crate::reference`]).
pub use crate::reference::THESIS_STEEL_MASS_DENSITY;

/// Mass density ρ = γ / g, kg/m³, from a weight density γ (N/m³) and gravity g (m/s²).
///
/// ```
/// use cableride::cable::conductor::mass_density_from_weight_density;
/// let rho = mass_density_from_weight_density(76980.0, 9.81).unwrap();
/// assert!((rho - 7847.1).abs() < 0.1);
/// ```
pub fn mass_density_from_weight_density(
    weight_density: f64,
    gravity: f64,
) -> Result<f64, ParameterError> {
    require_positive("weight_density", weight_density, "N/m³")?;
    require_positive("gravity", gravity, "m/s²")?;
    Ok(weight_density / gravity)
}

pub use crate::cable::ranges::{
    MAX_LOAD_WEIGHT_N, MIN_START_FRACTION, RANGES, SAG_TO_SPAN, require_physical,
};

/// A cable on a level span, seen by the moving-load models (module docs give the table of
/// fields, units and domains).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Conductor {
    /// Horizontal span L between the (level) supports, m.
    pub span: f64,
    /// Mid-span sag s of the unloaded cable, m.
    pub sag: f64,
    /// Cross-sectional area A (metallic area of a stranded conductor), m².
    pub area: f64,
    /// Second moment of area I of the cross-section, m⁴ (used only by the beam model).
    pub second_moment_of_area: f64,
    /// Young's modulus E, Pa (for a stranded conductor, the effective modulus EA / A).
    pub youngs_modulus: f64,
    /// Mass density ρ, kg/m³ (mass per length μ = ρ A).
    pub mass_density: f64,
    /// Viscous damping ratio ζ of the model's fundamental mode, dimensionless, in [0, 1).
    /// Default 0: the thesis never gives a damping value (physics.md §2).
    pub damping_ratio: f64,
}

impl Conductor {
    /// A solid round rod of radius `radius` (m): A = π r², I = π r⁴ / 4. This is how the
    /// thesis models the conductor (Tables 1 and 4). Zero damping.
    pub fn solid_rod(
        span: f64,
        sag: f64,
        radius: f64,
        youngs_modulus: f64,
        mass_density: f64,
    ) -> Result<Self, ParameterError> {
        require_positive("radius", radius, "m")?;
        let conductor = Self {
            span,
            sag,
            area: PI * radius * radius,
            second_moment_of_area: 0.25 * PI * radius.powi(4),
            youngs_modulus,
            mass_density,
            damping_ratio: 0.0,
        };
        conductor.validate()?;
        Ok(conductor)
    }

    /// Checks every field against its domain (module docs), naming the first offender.
    pub fn validate(&self) -> Result<(), ParameterError> {
        require_physical("span", self.span)?;
        require_positive("sag", self.sag, "m")?;
        let (lo, hi) = (SAG_TO_SPAN.0 * self.span, SAG_TO_SPAN.1 * self.span);
        if !(self.sag >= lo && self.sag <= hi) {
            return Err(ParameterError::new(
                "sag",
                self.sag,
                "m",
                format!(
                    "[1e-7 × span, span] = [{}, {}] m",
                    crate::error::format_approx(lo),
                    crate::error::format_approx(hi)
                ),
            ));
        }
        require_physical("area", self.area)?;
        require_physical("second_moment_of_area", self.second_moment_of_area)?;
        require_physical("youngs_modulus", self.youngs_modulus)?;
        require_physical("mass_density", self.mass_density)?;
        require_non_negative("damping_ratio", self.damping_ratio, "")?;
        if self.damping_ratio >= 1.0 {
            return Err(ParameterError::new(
                "damping_ratio",
                self.damping_ratio,
                "",
                "[0, 1) (under-damped)",
            ));
        }
        Ok(())
    }

    /// Same conductor with damping ratio `damping_ratio` (validated by [`Conductor::validate`]).
    #[must_use]
    pub fn with_damping_ratio(mut self, damping_ratio: f64) -> Self {
        self.damping_ratio = damping_ratio;
        self
    }

    /// Radius of the solid round rod with the same area, √(A/π), m.
    pub fn equivalent_radius(&self) -> f64 {
        (self.area / PI).sqrt()
    }

    /// Mass per unit length μ = ρ A, kg/m.
    pub fn mass_per_length(&self) -> f64 {
        self.mass_density * self.area
    }

    /// Weight per unit length w = μ g, N/m.
    pub fn weight_per_length(&self, gravity: f64) -> f64 {
        self.mass_per_length() * gravity
    }

    /// Axial stiffness E A, N.
    pub fn axial_stiffness(&self) -> f64 {
        self.youngs_modulus * self.area
    }

    /// Bending stiffness E I, N·m².
    pub fn bending_stiffness(&self) -> f64 {
        self.youngs_modulus * self.second_moment_of_area
    }

    /// The unloaded cable's shape: the inextensible catenary through both supports with the
    /// given span and sag (thesis eqs. 1–5).
    pub fn catenary(&self) -> Result<Catenary, Error> {
        Catenary::from_span_sag(self.span, self.sag)
    }

    /// Horizontal tension of the unloaded cable H = w a, N (a from the catenary).
    pub fn horizontal_tension(&self, gravity: f64) -> Result<f64, Error> {
        Ok(self
            .catenary()?
            .horizontal_tension(self.weight_per_length(gravity)))
    }
}

/// The moving load (the robot) and its ride: it starts at rest in static equilibrium at
/// `start_x` and travels `distance` toward the right support at constant horizontal `speed`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MovingLoad {
    /// Mass of the load m, kg (its weight m g is the moving force).
    pub mass: f64,
    /// Constant horizontal speed v, m/s.
    pub speed: f64,
    /// Horizontal start position x₀ from the left support, m.
    pub start_x: f64,
    /// Horizontal distance travelled toward the right support, m.
    pub distance: f64,
    /// Gravitational acceleration g, m/s².
    pub gravity: f64,
}

impl MovingLoad {
    /// A load of `mass` kg crossing the whole span `span` (m) from the left support at
    /// `speed` m/s, standard gravity.
    pub fn whole_span(mass: f64, speed: f64, span: f64) -> Self {
        Self {
            mass,
            speed,
            start_x: 0.0,
            distance: span,
            gravity: STANDARD_GRAVITY,
        }
    }

    /// Same load riding the last `distance` metres before the right support (the thesis's
    /// acrobatic mode, §2.4: 2–3.5 m before the suspension clamp).
    #[must_use]
    pub fn approaching_right_support(mut self, span: f64, distance: f64) -> Self {
        self.start_x = span - distance;
        self.distance = distance;
        self
    }

    /// Weight of the load P = m g, N.
    pub fn weight(&self) -> f64 {
        self.mass * self.gravity
    }

    /// Horizontal end position x₀ + distance, m.
    pub fn end_x(&self) -> f64 {
        self.start_x + self.distance
    }

    /// Travel time distance / v, s.
    pub fn travel_time(&self) -> f64 {
        self.distance / self.speed
    }

    /// Checks the load on a span of `span` metres: positive mass, speed and g, a start point
    /// on the span, and a distance that does not run past the right support.
    pub fn validate(&self, span: f64) -> Result<(), ParameterError> {
        require_physical("load_mass", self.mass)?;
        require_physical("speed", self.speed)?;
        // g itself only positive here (limit tests scale it up while the mass vanishes); the
        // weight must stay a real force. Case::from_preset checks g against RANGES.
        require_positive("gravity", self.gravity, "m/s²")?;
        let weight = self.mass * self.gravity;
        if weight.is_nan() || weight > MAX_LOAD_WEIGHT_N {
            return Err(ParameterError::new(
                "gravity",
                self.gravity,
                "m/s²",
                format!(
                    "values giving a weight m g ≤ {MAX_LOAD_WEIGHT_N:e} N with load_mass = {} kg",
                    crate::error::format_value(self.mass)
                ),
            ));
        }
        // A start within a nanometre per metre of span of the support, but not on it, puts
        // the two spring-mass springs at a stiffness of ~1e300 N/m and the deflection at NaN
        // (issue 13): the start is the support itself (0) or at least 1e-9 span from it.
        let too_close = self.start_x > 0.0 && self.start_x < MIN_START_FRACTION * span;
        if !(self.start_x.is_finite() && self.start_x >= 0.0 && self.start_x < span) || too_close {
            return Err(ParameterError::new(
                "start_x",
                self.start_x,
                "m",
                format!(
                    "0 or [1e-9 × span, span) = [{}, {}) m",
                    crate::error::format_approx(MIN_START_FRACTION * span),
                    crate::error::format_value(span)
                ),
            ));
        }
        let room = span - self.start_x;
        // A relative slack of 1e-12 lets `distance = span − start_x` computed in floating point
        // reach the support exactly.
        if !(self.distance.is_finite()
            && self.distance > 0.0
            && self.distance <= room * (1.0 + 1e-12))
        {
            return Err(ParameterError::new(
                "distance",
                self.distance,
                "m",
                format!("(0, span − start_x] = (0, {room}] m (the load must stay on the span)"),
            ));
        }
        Ok(())
    }
}

/// A named set of thesis inputs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Preset {
    /// Name used on the command line (`--preset NAME`).
    pub name: &'static str,
    /// Where the numbers come from and what was assumed.
    pub description: &'static str,
    /// The cable.
    pub conductor: Conductor,
    /// The load, crossing the whole span at the thesis's lowest speed 0.3 m/s (Table 5).
    pub load: MovingLoad,
}

/// Table 2 (thesis §2.2), metres as printed: (span, sag) (defined in [`crate::reference`]).
pub use crate::reference::TABLE2_SETS;
use crate::reference::{
    TABLE1_LOAD_MASS, TABLE1_RADIUS, TABLE1_SAG, TABLE1_SPAN, TABLE4_RADIUS, TABLE4_SAG,
    TABLE4_SPAN, THESIS_LOWEST_SPEED, THESIS_YOUNGS_MODULUS,
};
use thesis_rod as rod;

// ---- The reference conductors and load, built from the numbers in `crate::reference` ----

/// A solid steel rod of the thesis (E = 180 GPa, ρ = 7847.09 kg/m³) of radius `radius` (m)
/// on a level span `span` with sag `sag` (m): A = π r², I = π r⁴/4, no damping.
#[must_use]
pub fn thesis_rod(span: f64, sag: f64, radius: f64) -> Conductor {
    let area = PI * radius * radius;
    Conductor {
        span,
        sag,
        area,
        second_moment_of_area: 0.25 * PI * radius.powi(4),
        youngs_modulus: THESIS_YOUNGS_MODULUS,
        mass_density: THESIS_STEEL_MASS_DENSITY,
        damping_ratio: 0.0,
    }
}

/// The Table 1 conductor: the r = 0.025 m rod on the 137 m span with 2.5 m sag.
#[must_use]
pub fn table1_conductor() -> Conductor {
    thesis_rod(TABLE1_SPAN, TABLE1_SAG, TABLE1_RADIUS)
}

/// The Table 4 conductor: the r = 0.05 m rod on 131 m, sag [`TABLE4_SAG`].
#[must_use]
pub fn table4_conductor() -> Conductor {
    thesis_rod(TABLE4_SPAN, TABLE4_SAG, TABLE4_RADIUS)
}

/// The thesis's 90 kg robot crossing a span of `span` m at its lowest speed, standard g.
#[must_use]
pub fn thesis_load(span: f64) -> MovingLoad {
    MovingLoad::whole_span(TABLE1_LOAD_MASS, THESIS_LOWEST_SPEED, span)
}

/// The Table 1 rod's properties for the elastic and lumped-mass cables (μ = ρ π r², EA,
/// standard g), with density `mass_density` (kg/m³): [`THESIS_STEEL_MASS_DENSITY`] or, for
/// results recorded with it, [`ROUNDED_STEEL_MASS_DENSITY`](crate::reference::ROUNDED_STEEL_MASS_DENSITY).
#[must_use]
pub fn thesis_rod_properties(mass_density: f64) -> CableProperties {
    let area = PI * TABLE1_RADIUS.powi(2);
    CableProperties {
        mass_per_length: mass_density * area,
        axial_stiffness: THESIS_YOUNGS_MODULUS * area,
        gravity: STANDARD_GRAVITY,
    }
}

/// A stranded conductor of metallic area `area` (m²), mass per length `mass_per_length`
/// (kg/m) and final modulus `youngs_modulus` (Pa) on Table 1's span and sag. ρ = μ/A; I is
/// that of the solid rod of the same area (an upper bound, used only by the beam model).
fn stranded(area: f64, mass_per_length: f64, youngs_modulus: f64) -> Conductor {
    Conductor {
        span: TABLE1_SPAN,
        sag: TABLE1_SAG,
        area,
        second_moment_of_area: area * area / (4.0 * PI),
        youngs_modulus,
        mass_density: mass_per_length / area,
        damping_ratio: 0.0,
    }
}

/// ASTER 570 all-aluminium-alloy conductor (AAAC, Almelec): 61 wires of 3.45 mm, area
/// 570.22 mm², 1.571 kg/m, final modulus 64 GPa (EA ≈ 3.65e7 N; physics.md §5; the 64 GPa
/// final modulus of 61-wire all-aluminium stranding is the AS/NZS 1531 table value), on
/// Table 1's span and sag.
#[must_use]
pub fn aster570() -> Conductor {
    stranded(570.22e-6, 1.571, 64e9)
}

/// ACSR "Drake", 795 kcmil 26/7: total area 0.7261 in² = 468.45 mm², weight 1.093 lb/ft =
/// 1.6266 kg/m (California PUC General Order 95, Appendix B Table 23); final modulus 77 GPa,
/// the EN 50182 / DIN 48204 value for 26/7 ACSR stranding (EA ≈ 3.61e7 N), on Table 1's span
/// and sag.
#[must_use]
pub fn drake() -> Conductor {
    stranded(
        468.45e-6,
        1.093 * 4.448_221_615_260_5 / 9.80665 / 0.3048,
        77e9,
    )
}

/// A conductor's properties for the elastic and lumped-mass cables (μ = ρA, EA, standard g).
#[must_use]
pub fn properties(conductor: &Conductor) -> CableProperties {
    CableProperties::from_conductor(conductor, STANDARD_GRAVITY)
}

/// Every named preset, in a fixed order:
///
/// - `table1`: thesis Table 1, 137 m span, 2.5 m sag, solid steel rod r = 0.025 m,
///   E = 180 GPa, 90 kg load. Table 1 gives no density; Table 4's steel (7847 kg/m³) is used.
/// - `table2-set1` … `table2-set7`: Table 2's span/sag sets (metres as printed) with Table 1's
///   rod and load.
/// - `table4`: Table 4, 131 m solid steel rod r = 0.05 m, E = 180 GPa, 76980 N/m³ weight
///   density (7847 kg/m³), 90 kg; sag 2.39 m assumed (Table 1's sag/span ratio).
/// - `aster570`, `drake`: real stranded conductors on Table 1's span and sag (see
///   [`real_conductor_presets`] for the datasheet values and their sources).
pub fn presets() -> Vec<Preset> {
    let mut all = vec![Preset {
        name: "table1",
        description: "thesis Table 1: 137 m span, 2.5 m sag, steel rod r = 0.025 m, E = 180 GPa, \
                      90 kg (density 7847 kg/m³ from Table 4)",
        conductor: rod(TABLE1_SPAN, TABLE1_SAG, TABLE1_RADIUS),
        load: thesis_load(TABLE1_SPAN),
    }];
    const SET_NAMES: [&str; 7] = [
        "table2-set1",
        "table2-set2",
        "table2-set3",
        "table2-set4",
        "table2-set5",
        "table2-set6",
        "table2-set7",
    ];
    const SET_DESCRIPTIONS: [&str; 7] = [
        "thesis Table 2 set 1: 137.1 m span, 2.5 m sag, Table 1 rod and load",
        "thesis Table 2 set 2: 198.1 m span, 5 m sag, Table 1 rod and load",
        "thesis Table 2 set 3: 228.6 m span, 6.8 m sag, Table 1 rod and load",
        "thesis Table 2 set 4: 259 m span, 8.2 m sag, Table 1 rod and load",
        "thesis Table 2 set 5: 289.6 m span, 10.2 m sag, Table 1 rod and load",
        "thesis Table 2 set 6: 350.5 m span, 15.3 m sag, Table 1 rod and load",
        "thesis Table 2 set 7: 457.2 m span, 23.8 m sag, Table 1 rod and load",
    ];
    for ((name, description), (span, sag)) in
        SET_NAMES.iter().zip(SET_DESCRIPTIONS).zip(TABLE2_SETS)
    {
        all.push(Preset {
            name,
            description,
            conductor: rod(span, sag, TABLE1_RADIUS),
            load: thesis_load(span),
        });
    }
    all.push(Preset {
        name: "table4",
        description: "thesis Table 4: 131 m steel rod r = 0.05 m, E = 180 GPa, 76980 N/m³ \
                      (7847 kg/m³), 90 kg; sag 2.39 m assumed (Table 1's sag/span ratio)",
        conductor: rod(TABLE4_SPAN, TABLE4_SAG, TABLE4_RADIUS),
        load: thesis_load(TABLE4_SPAN),
    });
    all.extend(real_conductor_presets());
    all
}

/// The preset named `name` (case-sensitive, see [`presets`]).
///
/// ```
/// use cableride::cable::conductor::preset;
/// let table1 = preset("table1").unwrap();
/// assert_eq!(table1.conductor.span, 137.0);
/// assert!(preset("nope").is_err());
/// ```
pub fn preset(name: &str) -> Result<Preset, Error> {
    let all = presets();
    all.iter()
        .find(|p| p.name == name)
        .copied()
        .ok_or_else(|| Error::UnknownPreset {
            name: name.to_string(),
            known: all.iter().map(|p| p.name).collect::<Vec<_>>().join(", "),
        })
}

impl CableProperties {
    /// The properties of a [`Conductor`] (μ = ρA, EA) under gravity `gravity` (m/s²).
    pub fn from_conductor(conductor: &Conductor, gravity: f64) -> Self {
        Self {
            mass_per_length: conductor.mass_per_length(),
            axial_stiffness: conductor.axial_stiffness(),
            gravity,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reference::ROUNDED_STEEL_MASS_DENSITY;

    #[test]
    fn rod_and_conductors_carry_their_source_numbers() {
        let rod = table1_conductor();
        // A = π 0.025² = 1.9635e-3 m²; μ = 7847.09 × A = 15.408 kg/m.
        assert!((rod.area - 1.963_495e-3).abs() < 1e-9);
        assert!((rod.mass_per_length() - 15.408).abs() < 1e-3);
        // 1.571 kg/m, EA = 570.22e-6 × 64e9 = 3.6494e7 N.
        assert!((aster570().mass_per_length() - 1.571).abs() < 1e-12);
        assert!((aster570().axial_stiffness() - 3.649_408e7).abs() < 1.0);
        assert!((drake().mass_per_length() - 1.6266).abs() < 1e-3);
        let p = thesis_rod_properties(ROUNDED_STEEL_MASS_DENSITY);
        assert!((p.mass_per_length - 7847.0 * rod.area).abs() < 1e-12);
    }

    #[test]
    fn presets_validate_and_carry_the_thesis_numbers() {
        for p in presets() {
            p.conductor.validate().unwrap();
            p.load.validate(p.conductor.span).unwrap();
        }
        let t1 = preset("table1").unwrap();
        // Table 1: r = 0.025 m -> A = π 0.025² = 1.9635e-3 m².
        assert!((t1.conductor.area - 1.963_495e-3).abs() < 1e-9);
        assert!((t1.conductor.equivalent_radius() - 0.025).abs() < 1e-15);
        assert_eq!(t1.load.mass, 90.0);
        let t4 = preset("table4").unwrap();
        // Table 4: I = π 0.05⁴ / 4 = 4.9087e-6 m⁴; μ = 7847.1 × π 0.05² = 61.63 kg/m.
        assert!((t4.conductor.second_moment_of_area - 4.908_739e-6).abs() < 1e-12);
        assert!((t4.conductor.mass_per_length() - 61.63).abs() < 0.01);
        assert_eq!(preset("table2-set7").unwrap().conductor.span, 457.2);
        assert_eq!(presets().len(), 9 + real_conductor_presets().len());
    }

    #[test]
    fn bad_inputs_name_the_field() {
        let c = preset("table1").unwrap().conductor;
        let e = Conductor { sag: -1.0, ..c }.validate().unwrap_err();
        assert_eq!(e.name, "sag");
        let e = c.with_damping_ratio(1.0).validate().unwrap_err();
        assert_eq!(e.name, "damping_ratio");
        let load = MovingLoad::whole_span(90.0, 0.3, 137.0);
        assert_eq!(
            MovingLoad { speed: 0.0, ..load }
                .validate(137.0)
                .unwrap_err()
                .name,
            "speed"
        );
        assert_eq!(
            MovingLoad {
                start_x: 137.0,
                ..load
            }
            .validate(137.0)
            .unwrap_err()
            .name,
            "start_x"
        );
        assert_eq!(
            MovingLoad {
                start_x: 1.0,
                ..load
            }
            .validate(137.0)
            .unwrap_err()
            .name,
            "distance"
        );
        let near = load.approaching_right_support(137.0, 2.0);
        near.validate(137.0).unwrap();
        assert_eq!(near.end_x(), 137.0);
        assert!(mass_density_from_weight_density(-1.0, 9.81).is_err());
    }
}

/// Real stranded conductors from public datasheets, on the thesis's Table 1 span and sag
/// (137 m, 2.5 m) with its 90 kg robot, so they compare directly with `table1`:
///
/// - `aster570`: ASTER 570, an all-aluminium-alloy conductor (AAAC, Almelec): 61 wires of
///   3.45 mm, area 570.22 mm², 1.571 kg/m, final modulus 64 GPa (EA ≈ 3.65e7 N; physics.md §5;
///   the 64 GPa final modulus of 61-wire all-aluminium stranding is the AS/NZS 1531 table value).
/// - `drake`: ACSR "Drake", 795 kcmil 26/7: total area 0.7261 in² = 468.45 mm², diameter
///   1.108 in, weight 1.093 lb/ft = 1.6266 kg/m (California PUC General Order 95, Appendix B
///   Table 23); final modulus 77 GPa, the EN 50182 / DIN 48204 value for 26/7 ACSR stranding
///   (EA ≈ 3.61e7 N).
///
/// Density ρ = μ/A over the metallic area. A stranded conductor has no well-defined bending
/// stiffness: I is that of a solid rod of the same area (π r⁴/4 with A = π r²), an upper bound
/// used only by the beam model.
pub fn real_conductor_presets() -> Vec<Preset> {
    vec![
        Preset {
            name: "aster570",
            description: "ASTER 570 all-aluminium-alloy conductor (61 × 3.45 mm, 570.22 mm², \
                          1.571 kg/m, E = 64 GPa) on Table 1's 137 m span, 2.5 m sag, 90 kg",
            conductor: aster570(),
            load: thesis_load(TABLE1_SPAN),
        },
        Preset {
            name: "drake",
            description: "ACSR Drake 795 kcmil 26/7 (468.45 mm², 1.6266 kg/m, E = 77 GPa; \
                          CPUC GO 95 Table 23) on Table 1's 137 m span, 2.5 m sag, 90 kg",
            conductor: drake(),
            load: thesis_load(TABLE1_SPAN),
        },
    ]
}

#[cfg(test)]
mod real_conductor_tests {
    use super::*;

    #[test]
    fn real_conductors_carry_their_datasheet_values() {
        let aster = preset("aster570").unwrap().conductor;
        aster.validate().unwrap();
        // physics.md §5: μ ≈ 1.571 kg/m, EA ≈ 3.65e7 N.
        assert!((aster.mass_per_length() - 1.571).abs() < 1e-12);
        assert!((aster.axial_stiffness() / 3.65e7 - 1.0).abs() < 0.01);
        let drake = preset("drake").unwrap().conductor;
        // 1.093 lb/ft = 1.6266 kg/m (1 lbf = 4.448 N, 1 ft = 0.3048 m, g₀ = 9.80665).
        assert!((drake.mass_per_length() - 1.6266).abs() < 1e-3);
        assert!((drake.axial_stiffness() / 3.607e7 - 1.0).abs() < 0.01);
    }
}
