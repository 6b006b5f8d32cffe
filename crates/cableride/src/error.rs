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
    #[error(
        "no catenary found for {}: the inputs are outside the range f64 can represent",
        input_list(.inputs)
    )]
    CatenaryNoSolution {
        /// The inputs of the failed construction as (name, value in m), e.g.
        /// `[("length", 1e308), ("sag", 1.0)]`; the scenario layer prefixes the names.
        inputs: Vec<(String, f64)>,
    },
    /// The elastic catenary's Newton iteration did not converge.
    #[error(
        "elastic catenary did not converge after {iterations} Newton iterations \
         (end-condition residual {} m); the inputs are outside the range the \
         solver handles",
        format_value(*.residual_m)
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
         out-of-balance force {} N); the cable may be slack or the load too large",
        format_value(*.residual_n)
    )]
    LumpedStaticNotConverged {
        /// Iterations used.
        iterations: usize,
        /// Largest remaining nodal force imbalance, N.
        residual_n: f64,
    },
    /// A lumped-mass Newton matrix had a zero or non-finite pivot (a slack, unsupported cable).
    #[error(
        "singular stiffness at t = {} s (pivot {row}): part of the cable is slack and \
         carries no load",
        format_value(*.time_s)
    )]
    LumpedSingular {
        /// Simulation time, s (0 for statics).
        time_s: f64,
        /// Row of the zero pivot.
        row: usize,
    },
    /// A lumped-mass time step's Newton iteration did not converge.
    #[error(
        "time step at t = {} s did not converge after {iterations} Newton iterations \
         (last velocity update {} m/s); try a smaller max_step",
        format_value(*.time_s), format_value(*.update_m_per_s)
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
    #[error(
        "the simulation state became non-finite at t = {} s",
        format_value(*.time_s)
    )]
    LumpedNonFinite {
        /// Time, s.
        time_s: f64,
    },
    /// A lumped-mass run would need more steps than allowed.
    #[error(
        "the run needs about {steps:.3e} steps, more than the limit {limit}; raise the largest \
         time step (max_step) or shorten the run"
    )]
    LumpedTooManySteps {
        /// Steps the run would take.
        steps: f64,
        /// Allowed maximum.
        limit: usize,
    },
    /// Two load trajectories compared on a common grid do not overlap in load position.
    #[error(
        "the trajectories do not overlap: reference covers x = [{}, {}] m, other covers [{}, {}] m",
        format_value(*.reference_start), format_value(*.reference_end), format_value(*.other_start), format_value(*.other_end)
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
        "start_x = {} m leaves no room before the right support at {} m for a step of {} m",
        format_value(*.start_x), format_value(*.span), format_value(*.step)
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
    #[error(
        "span {} m, speed {} m/s",
        format_value(*.span), format_value(*.speed)
    )]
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
    #[error("invalid scenario: {}", toml_message(.key, .value, .line, .message))]
    Toml {
        /// The dotted key of the offending line, if it is a `key = value` or `[section]` line.
        key: Option<String>,
        /// The value as written on that line (cut to 60 characters), if it is a `key = value`
        /// line.
        value: Option<String>,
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
    #[error("{key} = {value}: {}", shorten_numbers(.reason))]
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
    /// `shaper.from_file` could not be read as the JSON `cableride shaper … --json` writes.
    #[error("shaper.from_file = \"{path}\": {reason}")]
    ShaperFile {
        /// The path as resolved (relative paths joined to the scenario file's directory).
        path: String,
        /// What went wrong: the I/O error, or what the JSON lacks.
        reason: String,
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
    /// Two sweep axes with the same key.
    #[error("axis {key} is given twice: each key may be swept by one axis only")]
    DuplicateAxis {
        /// The key.
        key: String,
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
#[error(
    "{name} = {}{} is outside {}",
    format_value(*.value),
    unit_suffix(.unit),
    shorten_numbers(.allowed)
)]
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
fn toml_message(
    key: &Option<String>,
    value: &Option<String>,
    line: &Option<usize>,
    message: &str,
) -> String {
    match (key, line) {
        (Some(key), Some(line)) => match value {
            Some(value) => format!("{key} = {value} (line {line}): {message}"),
            None => format!("{key} (line {line}): {message}"),
        },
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

fn input_list(inputs: &[(String, f64)]) -> String {
    inputs
        .iter()
        .map(|(name, value)| format!("{name} = {} m", format_value(*value)))
        .collect::<Vec<_>>()
        .join(", ")
}

/// A number as an error message shows it: plain decimals between 1e-4 and 1e9, the shortest
/// round-trip exponent form outside (`1e300`, not a 301-digit integer; `1e-300`, not 300
/// zeros), and `NaN`, `inf`, `-inf` as Rust spells them. Both forms read back to the same f64.
pub fn format_value(value: f64) -> String {
    let magnitude = value.abs();
    if value == 0.0 || !value.is_finite() || (1e-4..1e9).contains(&magnitude) {
        format!("{value}")
    } else {
        format!("{value:e}")
    }
}

/// `text` with every number longer than 20 characters (`{}` of 1e100 is a 101-digit integer)
/// rewritten by [`format_value`]: the last defence against unreadable numbers in messages
/// (issue 13, item 10). Shorter numbers and everything else are left as they are.
pub fn shorten_numbers(text: &str) -> String {
    let chars: Vec<char> = text.chars().collect();
    let mut out = String::with_capacity(text.len());
    let mut i = 0;
    while i < chars.len() {
        let boundary = i == 0 || !(chars[i - 1].is_alphanumeric() || chars[i - 1] == '_');
        let starts = chars[i].is_ascii_digit()
            || (chars[i] == '-' && chars.get(i + 1).is_some_and(char::is_ascii_digit));
        if !(boundary && starts) {
            out.push(chars[i]);
            i += 1;
            continue;
        }
        let start = i;
        i += 1;
        while i < chars.len() {
            let c = chars[i];
            let exponent_sign = matches!(c, '-' | '+') && matches!(chars[i - 1], 'e' | 'E');
            if c.is_ascii_digit() || c == '.' || matches!(c, 'e' | 'E') || exponent_sign {
                i += 1;
            } else {
                break;
            }
        }
        let token: String = chars[start..i].iter().collect();
        match token.parse::<f64>() {
            Ok(x) if token.len() > 20 => out.push_str(&format_value(x)),
            _ => out.push_str(&token),
        }
    }
    out
}

/// A derived number (a period, a limit, a duration) as a message shows it: four significant
/// digits (`2.107`, `2.107e5`), since it is computed, not typed, and need not read back exactly.
pub fn format_approx(value: f64) -> String {
    let magnitude = value.abs();
    if value == 0.0 || !value.is_finite() {
        format!("{value}")
    } else if (1e-3..1e6).contains(&magnitude) {
        let decimals = (3 - magnitude.log10().floor() as i32).max(0) as usize;
        let text = format!("{value:.decimals$}");
        if text.contains('.') {
            text.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            text
        }
    } else {
        let text = format!("{value:.3e}");
        match text.split_once('e') {
            Some((mantissa, exponent)) if mantissa.contains('.') => format!(
                "{}e{exponent}",
                mantissa.trim_end_matches('0').trim_end_matches('.')
            ),
            _ => text,
        }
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

/// `value` if it is finite and inside the closed physical range [`range.0`, `range.1`], else an
/// error naming it with the range. Ranges are what the models are built and tested for (a span
/// of 1e-300 m or a mass of 1e308 kg/m is no cable, and gave inf or NaN results).
///
/// # Errors
/// [`ParameterError`] naming `name` when `value` is not finite or outside `range`.
pub fn require_in_range(
    name: &str,
    value: f64,
    unit: &'static str,
    range: (f64, f64),
) -> Result<f64, ParameterError> {
    if value.is_finite() && value >= range.0 && value <= range.1 {
        Ok(value)
    } else {
        Err(ParameterError::new(
            name,
            value,
            unit,
            format!("[{}, {}]", format_value(range.0), format_value(range.1)),
        ))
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
    #[error(
        "step budget of {max_steps} steps exhausted at t = {} s",
        format_value(*.time)
    )]
    TooManySteps {
        /// The budget (`max_steps`).
        max_steps: u64,
        /// Time reached, s.
        time: f64,
    },
    /// The adaptive step fell below the round-off limit of t.
    #[error(
        "step size {} s at t = {} s is below round-off (stiff or singular problem)",
        format_value(*.step), format_value(*.time)
    )]
    StepTooSmall {
        /// The step, s.
        step: f64,
        /// Time reached, s.
        time: f64,
    },
    /// The right-hand side produced a non-finite value.
    #[error(
        "the state became non-finite at t = {} s",
        format_value(*.time)
    )]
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
    #[error(
        "value {} is not finite",
        format_value(*.value)
    )]
    NotFinite {
        /// The value.
        value: f64,
    },
    /// A range step that is not finite and positive.
    #[error(
        "step = {} is outside (0, ∞)",
        format_value(*.step)
    )]
    BadStep {
        /// The step.
        step: f64,
    },
    /// A range with more values than [`MAX_AXIS_VALUES`].
    #[error(
        "{} values exceed the limit of {MAX_AXIS_VALUES}",
        format_value(*.count)
    )]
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
    #[error(
        "from = {}, to = {} must be finite",
        format_value(*.from), format_value(*.to)
    )]
    EndsNotFinite {
        /// First value.
        from: f64,
        /// Last value.
        to: f64,
    },
    /// A range whose start is after its end.
    #[error(
        "from = {} is greater than to = {}: the range is empty",
        format_value(*.from), format_value(*.to)
    )]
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_in_messages_stay_short() {
        // {} of 1e100 and of -1e-300 are 101 and 302 characters.
        let long = format!("(span, ∞) = ({}, ∞) m; t = {} s; 0.5 ok", 1e100, -1e-300);
        assert_eq!(
            shorten_numbers(&long),
            "(span, ∞) = (1e100, ∞) m; t = -1e-300 s; 0.5 ok"
        );
        assert_eq!(
            shorten_numbers("x2 = 12345678901234567890123 m"),
            "x2 = 1.2345678901234568e22 m"
        );
        assert_eq!(format_value(1e300), "1e300");
        assert_eq!(format_value(0.3), "0.3");
        assert_eq!(format_value(f64::NAN), "NaN");
        assert_eq!(format_approx(2.106_537_208_609_699_6), "2.107");
        assert_eq!(format_approx(210_653.72), "210654");
        assert_eq!(format_approx(3.464e6), "3.464e6");
        let e = ParameterError::new("robot.gravity", 1e300, "m/s²", format!("[0, {}]", 1e100));
        assert_eq!(
            e.to_string(),
            "robot.gravity = 1e300 m/s² is outside [0, 1e100]"
        );
    }
}
