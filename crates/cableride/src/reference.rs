//! Reference cases, defined once: the thesis's cable and load (Tables 1, 2, 4, 9), and two
//! real conductors (ASTER 570, ACSR Drake), as plain numbers. Tests, benches, `reproduce`, the
//! CLI presets ([`crate::cable::conductor::presets`]) and the examples all take their numbers
//! from here; the conductors and loads built from them ([`crate::cable::conductor::thesis_rod`],
//! [`crate::cable::conductor::aster570`], …) live with the conductor type, so this module
//! depends on nothing and the cable models depend on it, not the other way round.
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

/// Table 7 (§3.3) cable of the rocking ride: arc length "274 m", m.
pub const TABLE7_CABLE_LENGTH: f64 = 274.0;
/// Table 7 cable: mid-span sag "9.7 m", m.
pub const TABLE7_CABLE_SAG: f64 = 9.7;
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
}
