//! The crate's one error type, [`Error`](enum@Error), and the parameter-domain error it carries.
//!
//! Every fallible function of `cableride` returns [`Error`](enum@Error) (through [`Result`]). Variants carry
//! the offending values, never a pre-formatted `String` catch-all. Parameter names are the
//! library's own (`span`, `mass_per_length`, `max_velocity`, or a struct's field path such as
//! `ode.rtol`); the scenario layer, and only it, rewrites them into key paths (`cable.span`,
//! `command.max_velocity`), with [`ParameterError::prefixed`] and its table of ride keys.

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
    /// No catenary satisfies the inputs within the range of f64.
    #[error("no catenary found for {what}: the inputs are outside the range f64 can represent")]
    CatenaryNoSolution {
        /// Which construction failed, e.g. `span and sag`.
        what: &'static str,
    },
    /// The elastic catenary's Newton iteration did not converge.
    #[error(
        "elastic catenary did not converge after {iterations} Newton iterations \
         (end-condition residual {residual_m} m); the inputs are outside the range the \
         solver handles"
    )]
    ElasticNotConverged {
        /// Iterations used.
        iterations: usize,
        /// Remaining end-condition residual, m.
        residual_m: f64,
    },
    /// Newton's method for the lumped-mass cable's static state did not converge.
    #[error(
        "static state did not converge after {iterations} Newton iterations (largest \
         out-of-balance force {residual_n} N); the cable may be slack or the load too large"
    )]
    LumpedStaticNotConverged {
        /// Iterations used.
        iterations: usize,
        /// Largest remaining nodal force imbalance, N.
        residual_n: f64,
    },
    /// A lumped-mass Newton matrix had a zero or non-finite pivot (a slack, unsupported cable).
    #[error(
        "singular stiffness at t = {time_s} s (pivot {row}): part of the cable is slack and \
         carries no load"
    )]
    LumpedSingular {
        /// Simulation time, s (0 for statics).
        time_s: f64,
        /// Row of the zero pivot.
        row: usize,
    },
    /// A lumped-mass time step's Newton iteration did not converge.
    #[error(
        "time step at t = {time_s} s did not converge after {iterations} Newton iterations \
         (last velocity update {update_m_per_s} m/s); try a smaller max_step"
    )]
    LumpedStepNotConverged {
        /// Start time of the failed step, s.
        time_s: f64,
        /// Iterations used.
        iterations: usize,
        /// Size of the last Newton update, m/s.
        update_m_per_s: f64,
    },
    /// The lumped-mass simulation state stopped being finite.
    #[error("the simulation state became non-finite at t = {time_s} s")]
    LumpedNonFinite {
        /// Time, s.
        time_s: f64,
    },
    /// A lumped-mass run would need more steps than allowed.
    #[error(
        "the run needs about {steps} steps, more than the limit {limit}; raise the largest time \
         step (max_step) or shorten the run"
    )]
    LumpedTooManySteps {
        /// Steps the run would take.
        steps: f64,
        /// Allowed maximum.
        limit: usize,
    },
    /// Two load trajectories compared on a common grid do not overlap in load position.
    #[error(
        "the trajectories do not overlap: reference covers x = [{reference_start}, {reference_end}] m, other covers [{other_start}, {other_end}] m"
    )]
    CompareNoOverlap {
        /// First load position of the reference, m.
        reference_start: f64,
        /// Last load position of the reference, m.
        reference_end: f64,
        /// First load position of the other trajectory, m.
        other_start: f64,
        /// Last load position of the other trajectory, m.
        other_end: f64,
    },
    /// A comparison grid with fewer than two points.
    #[error("a comparison grid needs at least 2 points, got {0}")]
    CompareTooFewPoints(usize),
    /// A two spring-mass ride to the support that starts less than one step before it.
    #[error(
        "start_x = {start_x} m leaves no room before the right support at {span} m for a step of {step} m"
    )]
    NoRoomForStep {
        /// Start position of the ride, m.
        start_x: f64,
        /// Span, m.
        span: f64,
        /// Step of the two spring-mass model, m.
        step: f64,
    },
    /// A point of a comparison sweep failed; `source` says why.
    #[error("span {span} m, speed {speed} m/s")]
    StudyPoint {
        /// Span of the failed point, m.
        span: f64,
        /// Speed of the failed point, m/s.
        speed: f64,
        /// The failure.
        #[source]
        source: Box<Error>,
    },
    /// No conductor preset of that name.
    #[error("unknown preset `{name}`; known presets: {known}")]
    UnknownPreset {
        /// The name asked for.
        name: String,
        /// Comma-separated list of the known names.
        known: String,
    },
    // ---- move planning ----------------------------------------------------------------------
    /// A band whose lower edge is above its upper edge.
    #[error(
        "band_low_hz = {low_hz} Hz is above band_high_hz = {high_hz} Hz at position {position_m} m \
         (the band is reversed; allowed: band_low_hz ≤ band_high_hz)"
    )]
    PlanBandReversed {
        /// Lower edge given, Hz.
        low_hz: f64,
        /// Upper edge given, Hz.
        high_hz: f64,
        /// Position along the move where it occurs, m.
        position_m: f64,
    },
    /// No command within the limits meets the residual tolerance up to the longest duration
    /// tried.
    #[error(
        "residual tolerance {tolerance} {unit} is infeasible within the limits: the best \
         achievable worst-case residual over the band is {best_achievable} {unit} (moves up to \
         {max_duration_s} s tried); allowed: a tolerance ≥ the best achievable"
    )]
    PlanInfeasible {
        /// The tolerance asked for, in `unit`.
        tolerance: f64,
        /// The smallest worst-case residual found at the longest duration tried, in `unit`.
        best_achievable: f64,
        /// `°` or `(V)`.
        unit: &'static str,
        /// The longest duration tried, s.
        max_duration_s: f64,
    },
    /// The conic solver stopped without a usable answer.
    #[error("the conic solver stopped at duration {duration_s} s: {status}")]
    PlanSolver {
        /// The duration being tried, s.
        duration_s: f64,
        /// The solver's status, in words.
        status: &'static str,
    },
    // ---- integrators, robot, scenario, sweep -----------------------------------------------
    /// The ODE integrator gave up (see [`IntegrationFailure`]).
    #[error("integration failed: {0}")]
    Integration(IntegrationFailure),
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
    Cable(Box<Error>),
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
    /// A sweep axis without values (see [`EmptyAxis`]).
    #[error("axis {key}: {reason}")]
    EmptyAxis {
        /// The key.
        key: String,
        /// Why the axis has no usable values.
        reason: EmptyAxis,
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
    // ---- identification (issue 16) ---------------------------------------------------------
    /// A record's time and signal columns differ in length.
    #[error("the record's columns differ in length: {times} times, {values} values")]
    RecordLengthMismatch {
        /// Number of times.
        times: usize,
        /// Number of values.
        values: usize,
    },
    /// A record (or its fit window) with too few samples.
    #[error("{samples} samples, fewer than the {minimum} an identification needs")]
    RecordTooShort {
        /// Samples available.
        samples: usize,
        /// Required minimum.
        minimum: usize,
    },
    /// A NaN or infinite value in a record.
    #[error("{column} value {value} at sample {sample} is not finite")]
    RecordNotFinite {
        /// Which column.
        column: RecordColumn,
        /// 0-based sample index.
        sample: usize,
        /// The value.
        value: f64,
    },
    /// Times that do not strictly increase (a duplicate or a step back).
    #[error("time {time_s} s at sample {sample} does not increase (previous {previous_s} s)")]
    RecordTimeNotIncreasing {
        /// 0-based sample index.
        sample: usize,
        /// Time of the sample before, s.
        previous_s: f64,
        /// This sample's time, s.
        time_s: f64,
    },
    /// A fit window not inside the record (or empty).
    #[error(
        "window [{from_s}, {to_s}] s is outside the record [{record_start_s}, {record_end_s}] s \
         or empty"
    )]
    WindowOutsideRecord {
        /// Window start, s.
        from_s: f64,
        /// Window end, s.
        to_s: f64,
        /// First time of the record, s.
        record_start_s: f64,
        /// Last time of the record, s.
        record_end_s: f64,
    },
    /// The motion column moves until the record's end: no free decay to fit.
    #[error("the motion column still moves at the record's end ({end_s} s): no free decay to fit")]
    MotionNeverStops {
        /// Record end, s.
        end_s: f64,
    },
    /// The signal's peak-to-peak range in the window is outside what the fit's normal matrix
    /// (squares of the signal's size) can represent.
    #[error(
        "the signal's peak-to-peak range {peak_to_peak:e} is outside [{min:e}, {max:e}] (signal unit): \
         rescale the column (e.g. another unit)"
    )]
    RecordSignalOutOfRange {
        /// Largest minus smallest sample in the window, signal unit.
        peak_to_peak: f64,
        /// Smallest range accepted.
        min: f64,
        /// Largest range accepted.
        max: f64,
    },
    /// No oscillation stands above the record's noise.
    #[error(
        "no oscillation above the noise (noise floor {noise_std}, {samples} samples): nothing to \
         identify"
    )]
    NoOscillation {
        /// Samples in the window.
        samples: usize,
        /// Noise standard deviation, signal unit.
        noise_std: f64,
    },
    /// Fewer oscillatory modes found than requested.
    #[error("{requested} modes requested, the record shows {found} above its noise")]
    TooFewModes {
        /// Requested modes.
        requested: usize,
        /// Modes found.
        found: usize,
    },
    /// A key to fit outside `[robot]` (only those change the rocking frequency).
    #[error(
        "{key} does not change the model's rocking frequency: fit one of robot.m_t, \
         robot.m_act, robot.l_up, robot.l_low, robot.l_act, robot.pulley_inertia, robot.gravity"
    )]
    FitKeyNotRobot {
        /// The key.
        key: String,
    },
    /// No valid value of the key in the searched range.
    #[error("no valid value of {key} in [10⁻³, 10³] × its scale reproduces the frequency")]
    FitKeyNoSolution {
        /// The key.
        key: String,
    },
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

// thiserror hands the fields to the formatter by reference.
#[allow(clippy::ref_option)]
fn toml_message(key: &Option<String>, line: &Option<usize>, message: &str) -> String {
    match (key, line) {
        (Some(key), Some(line)) => format!("{key} (line {line}): {message}"),
        (None, Some(line)) => format!("line {line}: {message}"),
        _ => message.to_string(),
    }
}

#[allow(clippy::ref_option)]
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

/// Why an integration gave up (carried by [`Error::Integration`]; re-exported as
/// `ode::IntegrationFailure`).
#[derive(Debug, Clone, PartialEq, Error)]
pub enum IntegrationFailure {
    /// The step budget ran out.
    #[error("step budget of {max_steps} steps exhausted at t = {time} s")]
    TooManySteps {
        /// The budget (`max_steps`).
        max_steps: u64,
        /// Time reached, s.
        time: f64,
    },
    /// The adaptive step fell below the round-off limit of t.
    #[error("step size {step} s at t = {time} s is below round-off (stiff or singular problem)")]
    StepTooSmall {
        /// The step, s.
        step: f64,
        /// Time reached, s.
        time: f64,
    },
    /// The right-hand side produced a non-finite value.
    #[error("the state became non-finite at t = {time} s")]
    NonFinite {
        /// Time reached, s.
        time: f64,
    },
}

/// Why an axis has no usable values (carried by [`Error::EmptyAxis`], which names the key;
/// re-exported as `sweep::EmptyAxis`).
#[derive(Debug, Clone, Copy, PartialEq, Error)]
pub enum EmptyAxis {
    /// An explicit list with no values.
    #[error("no values given")]
    NoValues,
    /// An explicit value that is not finite.
    #[error("value {value} is not finite")]
    NotFinite {
        /// The value.
        value: f64,
    },
    /// A range step that is not finite and positive.
    #[error("step = {step} is outside (0, ∞)")]
    BadStep {
        /// The step.
        step: f64,
    },
    /// A range with more values than [`MAX_AXIS_VALUES`].
    #[error("{count} values exceed the limit of {MAX_AXIS_VALUES}")]
    TooManyValues {
        /// The number of values the range would have.
        count: f64,
    },
    /// A `points` count outside [2, [`MAX_AXIS_VALUES`]].
    #[error("points = {points} is outside [2, {MAX_AXIS_VALUES}]")]
    BadPoints {
        /// The count.
        points: usize,
    },
    /// A range end that is not finite.
    #[error("from = {from}, to = {to} must be finite")]
    EndsNotFinite {
        /// First value.
        from: f64,
        /// Last value.
        to: f64,
    },
    /// A range whose start is after its end.
    #[error("from = {from} is greater than to = {to}: the range is empty")]
    Reversed {
        /// First value.
        from: f64,
        /// Last value.
        to: f64,
    },
}

/// Which column of a record an error is about (carried by [`Error::RecordNotFinite`];
/// re-exported as `identify::RecordColumn`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RecordColumn {
    /// The time column.
    Time,
    /// The signal column.
    Signal,
    /// The motion (velocity or position) column.
    Motion,
}

impl core::fmt::Display for RecordColumn {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(match self {
            RecordColumn::Time => "time",
            RecordColumn::Signal => "signal",
            RecordColumn::Motion => "motion",
        })
    }
}

/// Largest number of values one range axis may expand to (guards against typos such as a
/// step of 1e-9 that would otherwise try to allocate billions of points). Defined here, next to
/// [`EmptyAxis`] whose messages quote it; re-exported as `sweep::MAX_AXIS_VALUES`.
pub const MAX_AXIS_VALUES: usize = 1_000_000;
