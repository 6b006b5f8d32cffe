//! Physical ranges of cable and load inputs, shared by the statics and the moving-load models
//! (a leaf module: both import it, it imports neither). The ranges are physical and wide (a
//! 10 cm to 100 km span, a 0.1 mm wire to a 1 m² bar, moduli from rubber to beyond diamond);
//! outside them the models' numbers overflow or underflow (a sag of 1e-200 m, a mass of 1e308
//! kg/m gave inf, NaN and aborted eigen solves, issue 13).

use crate::error::{ParameterError, require_positive};

/// The physical ranges of the cable and load inputs (the moving-load module's table), as (name, unit, [lo, hi]).
/// The sag's range is relative to the span (see [`SAG_TO_SPAN`]).
pub const RANGES: &[(&str, &str, (f64, f64))] = &[
    ("span", "m", (0.1, 1e5)),
    ("area", "m²", (1e-8, 1.0)),
    ("second_moment_of_area", "m⁴", (1e-20, 1.0)),
    ("youngs_modulus", "Pa", (1e3, 1e13)),
    ("mass_density", "kg/m³", (1.0, 1e5)),
    ("load_mass", "kg", (1e-9, 1e6)),
    ("speed", "m/s", (1e-6, 1e4)),
    ("gravity", "m/s²", (0.01, 1000.0)),
    ("radius", "m", (1e-4, 1.0)),
    ("weight_density", "N/m³", (10.0, 1e7)),
    ("mass_per_length", "kg/m", (1e-5, 1e5)),
    ("axial_stiffness", "N", (1.0, 1e16)),
];

/// Smallest non-zero start position, as a fraction of the span (see `MovingLoad::validate`).
pub const MIN_START_FRACTION: f64 = 1e-9;

/// Largest load weight m g, N (1e6 kg under 1000 m/s²).
pub const MAX_LOAD_WEIGHT_N: f64 = 1e9;

/// Range of sag / span of a moving-load conductor (module table).
pub const SAG_TO_SPAN: (f64, f64) = (1e-7, 1.0);

/// `value` checked against its entry of [`RANGES`] (a name without an entry only against
/// finiteness and positivity).
///
/// # Errors
/// [`ParameterError`] naming `name`, with its range.
pub fn require_physical(name: &str, value: f64) -> Result<f64, ParameterError> {
    match RANGES.iter().find(|(n, _, _)| *n == name) {
        Some((_, unit, range)) => crate::error::require_in_range(name, value, unit, *range),
        None => require_positive(name, value, ""),
    }
}
