//! Errors of the shaping crate. Each variant carries the offending input.

use thiserror::Error;

/// A shaping input outside its domain.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ShapingError {
    /// A named parameter is outside its allowed range (or not finite).
    #[error("{name} = {value} {unit} is outside {allowed}")]
    OutOfRange {
        /// Parameter name as the user would write it (e.g. `frequency_hz`).
        name: &'static str,
        /// The offending value.
        value: f64,
        /// Unit of the value (may be empty for dimensionless values).
        unit: &'static str,
        /// Human-readable allowed domain, e.g. `(0, ∞)`.
        allowed: &'static str,
    },
    /// An impulse list that does not form a valid shaper.
    #[error("invalid impulse list: {reason}")]
    InvalidImpulses {
        /// What is wrong with the list.
        reason: &'static str,
    },
    /// A move whose phase would be too short to keep its steps apart or too long to
    /// represent (see [`crate::command::MIN_PHASE_S`] and [`crate::command::MAX_MOVE_DURATION_S`]).
    #[error(
        "{name} = {value:e} {unit} gives {phase} of {duration_s:e} s, outside [{min_s:e}, {max_s:e}] s"
    )]
    MoveTiming {
        /// The input that sets the phase's length (e.g. `max_acceleration`).
        name: &'static str,
        /// Its value.
        value: f64,
        /// Its unit.
        unit: &'static str,
        /// Which phase, e.g. `an acceleration phase`.
        phase: &'static str,
        /// The phase's duration, s.
        duration_s: f64,
        /// Shortest allowed duration, s.
        min_s: f64,
        /// Longest allowed duration, s.
        max_s: f64,
    },
    /// A move much longer than its acceleration phase: its position, a sum of terms of size
    /// a T², would lose its digits to cancellation (see [`crate::command::MAX_DURATION_TO_RAMP`]).
    #[error(
        "{name} = {value:e} {unit} gives a {duration_s:e} s move with a {ramp_s:e} s acceleration \
         phase; a move may last at most {max_ratio:e} times its acceleration phase"
    )]
    MoveRatio {
        /// The input to change (`max_velocity`).
        name: &'static str,
        /// Its value.
        value: f64,
        /// Its unit.
        unit: &'static str,
        /// The move's duration, s.
        duration_s: f64,
        /// The acceleration phase, s.
        ramp_s: f64,
        /// [`crate::command::MAX_DURATION_TO_RAMP`].
        max_ratio: f64,
    },
    /// A frequency band whose lower edge is not below its upper edge.
    #[error(
        "frequency band [{low_hz}, {high_hz}] Hz is empty: the lower edge must be below the upper edge"
    )]
    InvalidBand {
        /// Lower edge, Hz.
        low_hz: f64,
        /// Upper edge, Hz.
        high_hz: f64,
    },
    /// A shaper name that is not one of the known kinds.
    #[error(
        "unknown shaper kind `{name}` (expected one of zv, zvd, zvdd, zvddd, mzv, ei, ei2, ei3, umzv)"
    )]
    UnknownKind {
        /// The name given.
        name: alloc::string::String,
    },
    /// A numerical design (EI family, UM-ZV, SI) did not converge to a valid shaper.
    #[error("could not design the {shaper} shaper for damping {damping}: {reason}")]
    DesignFailed {
        /// Which shaper was being designed.
        shaper: &'static str,
        /// Damping ratio of the design mode.
        damping: f64,
        /// Why the design failed.
        reason: &'static str,
    },
}

/// Checks that `value` is finite and strictly positive.
pub(crate) fn require_positive(
    name: &'static str,
    value: f64,
    unit: &'static str,
) -> Result<f64, ShapingError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(ShapingError::OutOfRange {
            name,
            value,
            unit,
            allowed: "(0, ∞)",
        })
    }
}

/// Checks that `value` is finite and inside the open interval (0, 1).
pub(crate) fn require_unit_open(name: &'static str, value: f64) -> Result<f64, ShapingError> {
    if value.is_finite() && value > 0.0 && value < 1.0 {
        Ok(value)
    } else {
        Err(ShapingError::OutOfRange {
            name,
            value,
            unit: "",
            allowed: "(0, 1)",
        })
    }
}
