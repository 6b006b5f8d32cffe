//! Reference cases, defined once: the thesis's cable and load (Tables 1, 2, 4, 9), and two
//! real conductors (ASTER 570, ACSR Drake). Tests, benches, `reproduce`, the CLI presets
//! ([`crate::cable::conductor::presets`]) and the examples all take their numbers from here.
//!
//! # The 450 ft span
//!
//! The thesis's first span is 450 ft = 137.16 m exactly (450 × 0.3048). It prints it three
//! ways, each tied to its own results, so three constants keep those results reproducible:
//!
//! | constant | value | where the thesis prints it |
//! |---|---|---|
//! | [`TABLE1_SPAN`] | 137.0 m | Table 1, "450 ft ≈ 137 m" (Figs. 22, 25; the `table1` preset) |
//! | [`TABLE2_SET1_SPAN`] | 137.1 m | Table 2 / Table 9 set 1, "137.1 m" (Fig. 23, Fig. 68) |
//! | [`ACROBATIC_SPAN`] | 137.16 m | §2.4, "137.16 m (450 ft)" (Figs. 32–37) |
//!
//! # Density
//!
//! Table 1 gives no density; Table 4 gives steel's weight density 76 980 N/m³, i.e.
//! ρ = 76 980 / 9.81 = 7847.09 kg/m³ ([`THESIS_STEEL_MASS_DENSITY`]). `cableride catenary`'s
//! default mass per length was written with the rounded 7847 kg/m³
//! ([`ROUNDED_STEEL_MASS_DENSITY`]); both are named so neither is a bare literal.

use crate::STANDARD_GRAVITY;
use crate::cable::conductor::{Conductor, MovingLoad};
use crate::cable::elastic::CableProperties;
use std::f64::consts::PI;

/// Table 1 span as printed, "450 ft ≈ 137 m", m.
pub const TABLE1_SPAN: f64 = 137.0;
/// Table 2 (= Table 9) set 1 span as printed, m (450 ft).
pub const TABLE2_SET1_SPAN: f64 = 137.1;
/// §2.4's acrobatic-mode span, "137.16 m (450 ft)", m: 450 ft exactly.
pub const ACROBATIC_SPAN: f64 = 137.16;
/// Table 1 sag, "8.1 ft ≈ 2.5 m", m.
pub const TABLE1_SAG: f64 = 2.5;
/// Table 1 load (robot) mass, kg.
pub const TABLE1_LOAD_MASS: f64 = 90.0;
/// Table 1 radius of the solid steel rod, m.
pub const TABLE1_RADIUS: f64 = 0.025;
/// Young's modulus of Tables 1 and 4, Pa.
pub const THESIS_YOUNGS_MODULUS: f64 = 180e9;
/// Table 4 weight density of steel, N/m³.
pub const THESIS_STEEL_WEIGHT_DENSITY: f64 = 76980.0;
/// Steel mass density implied by Table 4, 76 980 N/m³ / 9.81 m/s² = 7847.09 kg/m³.
pub const THESIS_STEEL_MASS_DENSITY: f64 = THESIS_STEEL_WEIGHT_DENSITY / STANDARD_GRAVITY;
/// The same density rounded to 7847 kg/m³ (the default of `cableride catenary`).
pub const ROUNDED_STEEL_MASS_DENSITY: f64 = 7847.0;
/// The thesis's lowest robot speed (Table 5), m/s.
pub const THESIS_LOWEST_SPEED: f64 = 0.3;
/// Table 5 speeds, m/s.
pub const TABLE5_SPEEDS: [f64; 3] = [0.3, 0.38, 0.43];
/// Table 2 (§2.2) span/sag sets as printed, m: (span, sag). Table 9 (§3) repeats them.
pub const TABLE2_SETS: [(f64, f64); 7] = [
    (TABLE2_SET1_SPAN, 2.5),
    (198.1, 5.0),
    (228.6, 6.8),
    (259.0, 8.2),
    (289.6, 10.2),
    (350.5, 15.3),
    (457.2, 23.8),
];
/// Table 9 (§3) span/sag sets, m: the same seven IEEE sets as Table 2.
pub const TABLE9_SETS: [(f64, f64); 7] = TABLE2_SETS;
/// Table 4 span, m.
pub const TABLE4_SPAN: f64 = 131.0;
/// Table 4 radius of the solid steel rod, m.
pub const TABLE4_RADIUS: f64 = 0.05;
/// Table 4 gives no sag; the two spring-mass model needs one, so Table 1's sag-to-span ratio
/// (2.5 / 137) is used: 131 × 2.5 / 137 = 2.39 m.
pub const TABLE4_SAG: f64 = TABLE4_SPAN * TABLE1_SAG / TABLE1_SPAN;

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
/// results recorded with it, [`ROUNDED_STEEL_MASS_DENSITY`].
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_450_ft_span_is_printed_three_ways() {
        // 450 ft × 0.3048 m/ft = 137.16 m; Table 1 rounds it to 137, Table 2 truncates it to
        // 137.1 (checked at compile time: all are constants).
        const {
            assert!((450.0 * 0.3048 - ACROBATIC_SPAN).abs() < 1e-12);
            assert!((ACROBATIC_SPAN - TABLE1_SPAN).abs() < 0.5);
            assert!(ACROBATIC_SPAN - TABLE2_SET1_SPAN > 0.0);
            assert!(ACROBATIC_SPAN - TABLE2_SET1_SPAN < 0.1);
            // Table 4's assumed sag: 131 × 2.5 / 137 = 2.3905 m.
            assert!((TABLE4_SAG - 2.3905).abs() < 1e-4);
        }
    }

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
}
