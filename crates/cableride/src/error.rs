//! The crate's one error type, [`Error`], and the parameter-domain error it carries.
//!
//! Every fallible function of `cableride` returns [`Error`] (through [`Result`]). Variants carry
//! the offending values, never a pre-formatted `String` catch-all. Parameter names are the
//! library's own (`span`, `mass_per_length`, `max_velocity`); the scenario layer, and only it,
//! rewrites them into key paths (`cable.span`, `command.max_velocity`) with
//! [`Error::at_key_prefix`].

use cableride_shaping::ShapingError;
use thiserror::Error;

/// A `Result` whose error is the crate's [`Error`].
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
    /// The ODE integrator gave up (see [`crate::ode::IntegrationFailure`]).
    #[error("integration failed: {0}")]
    Integration(crate::ode::IntegrationFailure),
    /// A scenario's TOML text is malformed, has an unknown key or a value of the wrong type.
    #[error("invalid scenario: {}", toml_message(.key, .line, .message))]
    Toml {
        /// The dotted key of the offending line, if it is a `key = value` or `[section]` line.
        key: Option<String>,
        /// The 1-based line of the error in the text as given, if the parser located it.
        line: Option<usize>,
        /// The TOML parser's message.
        message: String,
    },
    /// A dotted scenario key that does not exist.
    #[error("unknown key `{key}`: {reason}")]
    UnknownKey {
        /// The dotted key.
        key: String,
        /// What was expected.
        reason: String,
    },
    /// A value a scenario key cannot take.
    #[error("{key} = {value}: {reason}")]
    InvalidValue {
        /// The dotted key.
        key: String,
        /// The value as given.
        value: String,
        /// Why it was rejected.
        reason: String,
    },
    /// A key required by another key's value is missing.
    #[error("{key} is required: {reason}")]
    MissingKey {
        /// The dotted key.
        key: String,
        /// Which setting needs it.
        reason: &'static str,
    },
    /// All three of `cable.span`, `cable.length` and `cable.sag` were given.
    #[error("cable: give at most two of cable.span, cable.length, cable.sag (got all three)")]
    OverdeterminedCable,
    /// `shaper.kind` names no shaper.
    #[error("shaper.kind = \"{kind}\" is not a shaper; expected one of: none, {allowed}")]
    UnknownShaper {
        /// The name given.
        kind: String,
        /// The accepted names.
        allowed: String,
    },
    /// The scenario's shaper could not be designed.
    #[error("shaper: {0}")]
    ShaperDesign(ShapingError),
    /// The scenario's cable (a catenary) could not be built.
    #[error("cable: {0}")]
    Cable(crate::cable::CatenaryError),
    /// A sweep axis specification that does not parse.
    #[error("axis {key}: cannot read {spec:?}: {reason}")]
    AxisSyntax {
        /// The key (or the whole spec when no key could be read).
        key: String,
        /// The offending text.
        spec: String,
        /// What is expected.
        reason: &'static str,
    },
    /// A sweep axis without values (see [`crate::sweep::EmptyAxis`]).
    #[error("axis {key}: {reason}")]
    EmptyAxis {
        /// The key.
        key: String,
        /// Why the axis has no usable values.
        reason: crate::sweep::EmptyAxis,
    },
    /// The cartesian product of the sweep axes has more points than a sweep may have.
    #[error("the axes {keys} give {points} points, more than the limit of {limit}")]
    TooManyPoints {
        /// The axis keys, comma-separated.
        keys: String,
        /// The product of the axis lengths (saturated at `u128::MAX`).
        points: u128,
        /// [`crate::sweep::MAX_SWEEP_POINTS`].
        limit: usize,
    },
    /// The sweep's model does not accept an axis key or its first value.
    #[error("axis {key}: {error}")]
    AxisRejected {
        /// The key.
        key: String,
        /// The model's error (names the key, value and allowed range).
        error: Box<Error>,
    },
    /// A sweep file's `[sweep]` table is malformed (the TOML parser accepted it).
    #[error("{}", sweep_file_message(.at, .line, .reason))]
    SweepFile {
        /// Where: `sweep`, `sweep.axes[0]`, `sweep.axes[0] (command.distance)`.
        at: String,
        /// The 1-based line in the file, when known.
        line: Option<usize>,
        /// What is wrong.
        reason: &'static str,
    },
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

fn toml_message(key: &Option<String>, line: &Option<usize>, message: &str) -> String {
    match (key, line) {
        (Some(key), Some(line)) => format!("{key} (line {line}): {message}"),
        (None, Some(line)) => format!("line {line}: {message}"),
        _ => message.to_string(),
    }
}

fn sweep_file_message(at: &str, line: &Option<usize>, reason: &str) -> String {
    match line {
        Some(line) => format!("{at} (line {line}): {reason}"),
        None => format!("{at}: {reason}"),
    }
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
