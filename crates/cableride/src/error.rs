//! The crate's one error type, [`Error`](enum@Error), and the parameter-domain error it carries.
//!
//! Every fallible function of `cableride` returns [`Error`](enum@Error) (through [`Result`]). Variants carry
//! the offending values, never a pre-formatted `String` catch-all. Parameter names are the
//! library's own (`span`, `mass_per_length`, `max_velocity`); the scenario layer, and only it,
//! rewrites them into key paths (`cable.span`, `command.max_velocity`) with
//! [`Error::at_key_prefix`].

use cableride_shaping::ShapingError;
use thiserror::Error;

/// A `Result` whose error is the crate's [`Error`](enum@Error).
pub type Result<T, E = Error> = core::result::Result<T, E>;

/// Everything that can go wrong in `cableride`.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum Error {
    /// A named input outside its domain.
    #[error(transparent)]
    Parameter(#[from] ParameterError),
    /// A shaper could not be designed, or a shaping input is invalid.
    #[error(transparent)]
    Shaping(#[from] ShapingError),
    // ---- cable statics and moving-load models ----------------------------------------------
    // (variants of the cable half go here)

    // ---- integrators, robot, scenario, sweep -----------------------------------------------
    // (variants of the robot half go here)
}

impl Error {
    /// The same error with every parameter name it carries prefixed, e.g. `sag` → `cable.sag`.
    /// Used at the scenario edge only, so a library caller sees the library's names.
    #[must_use]
    pub fn at_key_prefix(self, prefix: &str) -> Self {
        match self {
            Self::Parameter(p) => Self::Parameter(p.prefixed(prefix)),
            other => other,
        }
    }
}

/// A named input outside its allowed domain. `name` is the parameter's name as the library
/// spells it (the scenario layer prefixes it with the key path).
#[derive(Debug, Clone, PartialEq, Error)]
#[error("{name} = {value}{} is outside {allowed}", unit_suffix(.unit))]
pub struct ParameterError {
    /// Parameter name, e.g. `span` or `command.max_velocity`.
    pub name: String,
    /// The offending value.
    pub value: f64,
    /// Unit of the value (empty for dimensionless values).
    pub unit: &'static str,
    /// The allowed domain in words, e.g. `(0, ∞)`.
    pub allowed: String,
}

fn unit_suffix(unit: &str) -> String {
    if unit.is_empty() {
        String::new()
    } else {
        format!(" {unit}")
    }
}

impl ParameterError {
    /// A new error for `name = value unit`, allowed domain `allowed`.
    pub fn new(
        name: impl Into<String>,
        value: f64,
        unit: &'static str,
        allowed: impl Into<String>,
    ) -> Self {
        Self {
            name: name.into(),
            value,
            unit,
            allowed: allowed.into(),
        }
    }

    /// Same error with the parameter name prefixed, e.g. `sag` → `cable.sag`.
    #[must_use]
    pub fn prefixed(mut self, prefix: &str) -> Self {
        self.name = format!("{prefix}{}", self.name);
        self
    }
}

/// `value` if it is finite and > 0, else an error naming it.
///
/// # Errors
/// [`ParameterError`] naming `name` when `value` is not finite or not positive.
pub fn require_positive(name: &str, value: f64, unit: &'static str) -> Result<f64, ParameterError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(ParameterError::new(name, value, unit, "(0, ∞)"))
    }
}

/// `value` if it is finite and ≥ 0, else an error naming it.
///
/// # Errors
/// [`ParameterError`] naming `name` when `value` is not finite or negative.
pub fn require_non_negative(
    name: &str,
    value: f64,
    unit: &'static str,
) -> Result<f64, ParameterError> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(ParameterError::new(name, value, unit, "[0, ∞)"))
    }
}

/// `value` if it is finite, else an error naming it.
///
/// # Errors
/// [`ParameterError`] naming `name` when `value` is NaN or infinite.
pub fn require_finite(name: &str, value: f64, unit: &'static str) -> Result<f64, ParameterError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(ParameterError::new(name, value, unit, "(−∞, ∞) (finite)"))
    }
}
