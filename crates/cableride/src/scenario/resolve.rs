//! [`Scenario::resolve`]: each raw section checked and turned into validated library types by
//! its own function, in the order the sections depend on each other (robot → cable → command
//! → counterweight → shaper → solver). Errors name key paths: the library's parameter names
//! are prefixed here, at the scenario edge, and nowhere else.

use super::{
    CableKind, CableModel, CableSection, CableValueSource, CableValues, CommandSection,
    CounterweightSection, PlacementKind, ResolvedScenario, Scenario, ShaperChoice, ShaperName,
    ShaperSection, SolverMethod, SolverSection, TABLE7_CABLE_LENGTH, TABLE7_CABLE_SAG,
};
use crate::cable::Catenary;
use crate::error::{
    Error, ParameterError, format_approx, format_value, require_finite, require_non_negative,
    require_positive,
};
use crate::ode;
use crate::robot::{
    PathModel, Placement, RobotParameters, SimulationOptions, StraightPath, TravelPath,
};
use cableride_shaping::shaper::AMPLITUDE_SUM_TOLERANCE;
use cableride_shaping::{
    AccelerationStep, Command, Impulse, Mode, Shaper, ShaperKind, ShapingError,
};

/// A shaping error at the scenario edge: a parameter out of range gets the key prefix (e.g.
/// `shaper.`), a failed design stays the typed shaping error.
pub(crate) fn shaping_error(e: ShapingError, prefix: &str) -> Error {
    match e {
        ShapingError::OutOfRange {
            name,
            value,
            unit,
            allowed,
        } => ParameterError::new(format!("{prefix}{name}"), value, unit, allowed).into(),
        ShapingError::MoveTiming {
            name,
            value,
            unit,
            phase,
            duration_s,
            min_s,
            max_s,
        } => ParameterError::new(
            format!("{prefix}{name}"),
            value,
            unit,
            format!(
                "the values giving {phase} within [{}, {}] s (this one gives {} s)",
                format_value(min_s),
                format_value(max_s),
                format_approx(duration_s)
            ),
        )
        .into(),
        ShapingError::MoveRatio {
            name,
            value,
            unit,
            duration_s,
            ramp_s,
            max_ratio,
        } => ParameterError::new(
            format!("{prefix}{name}"),
            value,
            unit,
            format!(
                "the values giving a move at most {} times its acceleration phase (this one: a {} s \
                 move, a {} s acceleration phase)",
                format_value(max_ratio),
                format_approx(duration_s),
                format_approx(ramp_s)
            ),
        )
        .into(),
        other => Error::ShaperDesign(other),
    }
}

/// A catenary error at the scenario edge: parameters get the `cable.` prefix; a catenary that
/// cannot be solved is a cable error (it was once reported as a shaper error).
pub(super) fn cable_error(e: Error) -> Error {
    match e {
        Error::Parameter(p) => p.prefixed("cable.").into(),
        Error::CatenaryNoSolution { inputs } => Error::Cable(Box::new(Error::CatenaryNoSolution {
            inputs: inputs
                .into_iter()
                .map(|(name, value)| (format!("cable.{name}"), value))
                .collect(),
        })),
        other => Error::Cable(Box::new(other)),
    }
}

/// A bang-coast-bang move of signed `displacement` (m) starting at `start` (s); empty if zero.
fn signed_move(
    displacement: f64,
    max_velocity: f64,
    max_acceleration: f64,
    start: f64,
    prefix: &str,
) -> Result<Command, Error> {
    if displacement == 0.0 {
        return Ok(Command::default());
    }
    let forward = Command::bang_coast_bang(displacement.abs(), max_velocity, max_acceleration)
        .and_then(|c| c.delayed(start))
        .map_err(|e| shaping_error(e, prefix))?;
    if displacement > 0.0 {
        return Ok(forward);
    }
    let steps: Vec<AccelerationStep> = forward
        .steps()
        .iter()
        .map(|s| AccelerationStep {
            delta_acceleration: -s.delta_acceleration,
            ..*s
        })
        .collect();
    Command::from_steps(steps).map_err(|e| shaping_error(e, prefix))
}

/// The shaper of kind `kind` designed for `mode`, with vibration tolerance `v_tol` for the EI
/// family. Errors name `shaper.v_tol` (or are the typed design failure).
pub fn design_shaper(kind: ShaperKind, mode: Mode, v_tol: f64) -> Result<Shaper, Error> {
    Shaper::design(kind, mode, v_tol).map_err(|e| shaping_error(e, "shaper."))
}

/// `[robot]`: the parameters as given, validated (names prefixed `robot.`).
fn resolve_robot(robot: &RobotParameters) -> Result<RobotParameters, Error> {
    robot.validate().map_err(|e| e.prefixed("robot."))?;
    if let Some(v) = robot.roll_inertia {
        return Err(Error::InvalidValue {
            key: "robot.roll_inertia".into(),
            value: format_value(v),
            reason: "used only by `cableride modes` (the ride is planar: the robot does not roll)"
                .into(),
        });
    }
    Ok(*robot)
}

/// How a partial `[cable]` is completed (docs/scenario.md quotes it).
pub const CABLE_COMPLETION_RULE: &str = "A catenary cable is fixed by two of cable.span, \
cable.length and cable.sag (all three is an error). When fewer than two are given, the missing \
ones are taken from the thesis's Table 7 cable in this order until two are known: sag 9.7 m \
first, then length 274 m. The third value is derived by the catenary. So `--set cable.span=200` \
keeps Table 7's 9.7 m sag and derives the length (201.25 m); `--set cable.length=300` keeps the \
sag and derives the span; `--set cable.sag=5` keeps the 274 m length and derives the span. A \
straight path uses cable.length (or cable.span if only it is given; default 274 m) at \
cable.slope_deg; its span is derived as length × cos(slope) and its sag is 0. `simulate` shows \
each value's source: given, table7 or derived (JSON: cable.sources).";

/// `[cable]`: the path's shape and its values with their sources. Fills the keys actually
/// used into `filled`.
fn resolve_cable(
    c: &CableSection,
    filled: &mut CableSection,
) -> Result<(PathModel, CableValues), Error> {
    // Checked whatever the kind: a value given is a value used or refused, never ignored.
    let slope = require_finite("cable.slope_deg", c.slope_deg, "deg")?;
    if slope.abs() >= 90.0 {
        return Err(ParameterError::new("cable.slope_deg", slope, "deg", "(−90, 90)").into());
    }
    match c.kind {
        CableKind::Catenary => {
            let given = [c.span, c.length, c.sag]
                .iter()
                .filter(|v| v.is_some())
                .count();
            if given == 3 {
                return Err(Error::OverdeterminedCable);
            }
            let h = require_finite("cable.height_difference", c.height_difference, "m")?;
            let mut sag = c.sag;
            let mut length = c.length;
            if given < 2 && sag.is_none() {
                sag = Some(TABLE7_CABLE_SAG);
            }
            if given < 2 && c.span.is_none() && length.is_none() {
                length = Some(TABLE7_CABLE_LENGTH);
            }
            filled.sag = sag;
            filled.length = length;
            let source = |given: Option<f64>, used: Option<f64>| match (given, used) {
                (Some(_), _) => CableValueSource::Given,
                (None, Some(_)) => CableValueSource::Table7,
                (None, None) => CableValueSource::Derived,
            };
            let sources = (
                source(c.span, c.span),
                source(c.length, length),
                source(c.sag, sag),
            );
            let cat = match (c.span, length, sag) {
                (Some(span), None, Some(sag)) => Catenary::inclined_from_span_sag(span, h, sag),
                (Some(span), Some(length), None) => {
                    Catenary::inclined_from_span_length(span, h, length)
                }
                (None, Some(length), Some(sag)) => {
                    if h != 0.0 {
                        return Err(ParameterError::new(
                            "cable.height_difference",
                            h,
                            "m",
                            "0 when the cable is given by length and sag (give span too)",
                        )
                        .into());
                    }
                    Catenary::from_length_sag(length, sag)
                }
                _ => unreachable!("exactly two of span, length, sag are set here"),
            }
            .map_err(cable_error)?;
            // Values given or defaulted are reported as written; only the third is computed.
            let values = CableValues {
                span_m: c.span.unwrap_or_else(|| cat.span()),
                length_m: length.unwrap_or_else(|| cat.length()),
                sag_m: sag.unwrap_or_else(|| cat.sag()),
                span: sources.0,
                length: sources.1,
                sag: sources.2,
            };
            Ok((PathModel::Catenary(cat), values))
        }
        CableKind::Straight => {
            let length = c.length.or(c.span).unwrap_or(TABLE7_CABLE_LENGTH);
            require_positive("cable.length", length, "m")?;
            let slope = require_finite("cable.slope_deg", c.slope_deg, "deg")?;
            if slope.abs() >= 90.0 {
                return Err(
                    ParameterError::new("cable.slope_deg", slope, "deg", "(−90, 90)").into(),
                );
            }
            filled.length = Some(length);
            filled.span = None;
            filled.sag = None;
            let values = CableValues {
                span_m: length * slope.to_radians().cos(),
                length_m: length,
                sag_m: 0.0,
                span: CableValueSource::Derived,
                length: if c.length.is_some() || c.span.is_some() {
                    CableValueSource::Given
                } else {
                    CableValueSource::Table7
                },
                sag: CableValueSource::Derived,
            };
            Ok((
                PathModel::Straight(StraightPath {
                    x0: 0.0,
                    y0: 0.0,
                    slope: slope.to_radians(),
                    length,
                }),
                values,
            ))
        }
    }
}

/// `[command]`: the ride's start on `path` (travel coordinates, m) and its unshaped command.
fn resolve_command(cmd: &CommandSection, path: &TravelPath) -> Result<(f64, Command), Error> {
    // A move shorter than a micrometre is no move (1e-300 m gave a 1e-150 s phase).
    crate::error::require_in_range("command.distance", cmd.distance, "m", (1e-6, 1e6))?;
    require_positive("command.max_velocity", cmd.max_velocity, "m/s")?;
    require_positive("command.max_acceleration", cmd.max_acceleration, "m/s²")?;
    require_non_negative("command.start_time", cmd.start_time, "s")?;
    let placement = match cmd.placement {
        PlacementKind::EndAtFarSupport => Placement::EndAtFarSupport,
        PlacementKind::MidSpan => Placement::MidSpan,
        PlacementKind::StartArcLength => match cmd.start_arc_length {
            Some(s) => Placement::StartArcLength(s),
            None => {
                return Err(Error::MissingKey {
                    key: "command.start_arc_length".into(),
                    reason: "command.placement = \"start_arc_length\" needs the start, m from the left support",
                });
            }
        },
    };
    let start = placement
        .start(path, cmd.distance)
        .map_err(|e| e.prefixed("command."))?;
    let command = signed_move(
        cmd.distance,
        cmd.max_velocity,
        cmd.max_acceleration,
        cmd.start_time,
        "command.",
    )?;
    Ok((start, command))
}

/// The counterweight phases of a scenario (unshaped).
pub(crate) struct CounterweightPlan {
    /// Offset at t = 0, m.
    pub initial_l_act: f64,
    /// Transition move (absolute time).
    pub transition: Command,
    /// Lowering: (delay after the ride command, s; move from `robot.l_act` to the final).
    pub lowering: Option<(f64, Command)>,
}

/// The error of an offset `l_act` (named `key`) without a restoring moment.
fn check_restoring(robot: &RobotParameters, key: &str, l_act: f64) -> Result<(), Error> {
    let check = RobotParameters { l_act, ..*robot };
    check.validate().map_err(|_| {
        ParameterError::new(
            key,
            l_act,
            "m",
            "values with a restoring moment (m_act l_low ≠ m_t l_up or l_act > 0)",
        )
    })?;
    Ok(())
}

/// `[counterweight]`: the transition and lowering moves.
fn resolve_counterweight(
    cw: &CounterweightSection,
    robot: &RobotParameters,
) -> Result<CounterweightPlan, Error> {
    let mut initial_l_act = robot.l_act;
    let mut transition = Command::default();
    if cw.transition || cw.lowering {
        require_positive("counterweight.max_velocity", cw.max_velocity, "m/s")?;
        require_positive(
            "counterweight.max_acceleration",
            cw.max_acceleration,
            "m/s²",
        )?;
    }
    if cw.transition {
        initial_l_act = crate::robot::parameters::require_length(
            "counterweight.initial_l_act",
            cw.initial_l_act,
        )?;
        let t0 = require_non_negative(
            "counterweight.transition_start_time",
            cw.transition_start_time,
            "s",
        )?;
        transition = signed_move(
            robot.l_act - initial_l_act,
            cw.max_velocity,
            cw.max_acceleration,
            t0,
            "counterweight.",
        )?;
    }
    let lowering = if cw.lowering {
        let delay = require_non_negative("counterweight.lowering_delay", cw.lowering_delay, "s")?;
        let fin =
            crate::robot::parameters::require_length("counterweight.final_l_act", cw.final_l_act)?;
        check_restoring(robot, "counterweight.final_l_act", fin)?;
        Some((
            delay,
            signed_move(
                fin - robot.l_act,
                cw.max_velocity,
                cw.max_acceleration,
                0.0,
                "counterweight.",
            )?,
        ))
    } else {
        None
    };
    if cw.transition {
        check_restoring(robot, "counterweight.initial_l_act", initial_l_act)?;
    }
    Ok(CounterweightPlan {
        initial_l_act,
        transition,
        lowering,
    })
}

/// The shaper of a scenario.
pub(crate) struct ShaperPlan {
    /// Design mode (frequency Hz, damping).
    pub mode: Mode,
    /// The name and the designed shaper, unless `shaper.kind = "none"`.
    pub shaper: Option<(ShaperName, Shaper)>,
}

/// `[shaper]`: the design mode (defaults from the robot) and the shaper. Fills the frequency
/// and damping used into `filled`. A key given is used or refused, never ignored:
/// `band_hz` only with `si`, `impulses` and `from_file` only with `custom` (exactly one), and
/// `frequency_hz` not with `si` (its band sets the design; the mode reported is the band's
/// geometric centre).
fn resolve_shaper(
    sh: &ShaperSection,
    robot: &RobotParameters,
    filled: &mut ShaperSection,
) -> Result<ShaperPlan, Error> {
    let choice = sh.kind()?;
    check_shaper_keys(sh, choice)?;
    let band = match (choice, sh.band_hz) {
        (ShaperChoice::Si, Some([lo, hi])) => {
            cableride_shaping::analysis::validate_band(lo, hi)
                .map_err(|e| band_error(e, lo, hi))?;
            Some((lo, hi))
        }
        (ShaperChoice::Si, None) => {
            return Err(Error::MissingKey {
                key: "shaper.band_hz".into(),
                reason: "shaper.kind = \"si\" needs the band [lo, hi] it covers, Hz",
            });
        }
        _ => None,
    };
    let frequency_hz = match band {
        Some((lo, hi)) => (lo * hi).sqrt(),
        None => sh
            .frequency_hz
            .unwrap_or_else(|| robot.natural_frequency_hz(robot.l_act)),
    };
    let damping = sh.damping.unwrap_or(robot.damping_ratio);
    let mode = Mode::new(frequency_hz, damping).map_err(|e| match e {
        // A frequency the user did not give is the robot's: name the robot value that moved it.
        ShapingError::OutOfRange {
            name: "frequency_hz",
            allowed,
            ..
        } if sh.frequency_hz.is_none() && band.is_none() => {
            derived_frequency_error(robot, frequency_hz, allowed)
        }
        other => shaping_error(other, "shaper."),
    })?;
    if !(sh.v_tol.is_finite() && sh.v_tol > 0.0 && sh.v_tol < 1.0) {
        return Err(ParameterError::new("shaper.v_tol", sh.v_tol, "", "(0, 1)").into());
    }
    if band.is_none() {
        filled.frequency_hz = Some(frequency_hz);
    }
    filled.damping = Some(damping);
    let shaper = match choice {
        ShaperChoice::None => None,
        ShaperChoice::Shaper(kind) => Some((
            ShaperName::Standard(kind),
            design_shaper(kind, mode, sh.v_tol)?,
        )),
        ShaperChoice::Si => {
            let (lo, hi) = band.expect("si has a band here");
            let shaper =
                Shaper::si(lo, hi, damping, sh.v_tol).map_err(|e| shaping_error(e, "shaper."))?;
            Some((ShaperName::Si, shaper))
        }
        ShaperChoice::Custom => {
            let pairs = match (&sh.impulses, &sh.from_file) {
                (Some(pairs), None) => pairs.clone(),
                (None, Some(path)) => read_shaper_file(path)?,
                _ => unreachable!("check_shaper_keys allows exactly one impulse source"),
            };
            Some((
                ShaperName::Custom,
                custom_shaper(&pairs, sh.from_file.is_some())?,
            ))
        }
    };
    Ok(ShaperPlan { mode, shaper })
}

/// Refuses shaper keys the kind does not use (a value given is used or refused).
fn check_shaper_keys(sh: &ShaperSection, choice: ShaperChoice) -> Result<(), Error> {
    let refuse = |key: &str, value: String, reason: &str| {
        Err(Error::InvalidValue {
            key: key.into(),
            value,
            reason: reason.into(),
        })
    };
    let is_si = choice == ShaperChoice::Si;
    let is_custom = choice == ShaperChoice::Custom;
    if let Some([lo, hi]) = sh.band_hz
        && !is_si
    {
        return refuse(
            "shaper.band_hz",
            format!("[{}, {}]", format_value(lo), format_value(hi)),
            "used by shaper.kind = \"si\" only (remove it or set the kind)",
        );
    }
    if is_si && let Some(f) = sh.frequency_hz {
        return refuse(
            "shaper.frequency_hz",
            format_value(f),
            "not used by shaper.kind = \"si\": shaper.band_hz sets its design",
        );
    }
    if !is_custom {
        if let Some(pairs) = &sh.impulses {
            return refuse(
                "shaper.impulses",
                format!("{} impulses", pairs.len()),
                "used by shaper.kind = \"custom\" only (remove it or set the kind)",
            );
        }
        if let Some(path) = &sh.from_file {
            return refuse(
                "shaper.from_file",
                format!("\"{path}\""),
                "used by shaper.kind = \"custom\" only (remove it or set the kind)",
            );
        }
    }
    if is_custom {
        match (&sh.impulses, &sh.from_file) {
            (Some(_), Some(path)) => {
                return refuse(
                    "shaper.from_file",
                    format!("\"{path}\""),
                    "give shaper.impulses or shaper.from_file, not both",
                );
            }
            (None, None) => {
                return Err(Error::MissingKey {
                    key: "shaper.impulses".into(),
                    reason: "shaper.kind = \"custom\" needs shaper.impulses = [[t, A], …] or \
                             shaper.from_file = \"PATH\"",
                });
            }
            _ => {}
        }
    }
    Ok(())
}

/// A band error named at `shaper.band_hz`.
fn band_error(e: ShapingError, lo: f64, hi: f64) -> Error {
    match e {
        ShapingError::OutOfRange {
            name,
            value,
            unit,
            allowed,
        } => {
            let edge = if name == "band_low_hz" { "lo" } else { "hi" };
            ParameterError::new(format!("shaper.band_hz {edge}"), value, unit, allowed).into()
        }
        _ => Error::InvalidValue {
            key: "shaper.band_hz".into(),
            value: format!("[{}, {}]", format_value(lo), format_value(hi)),
            reason: "the lower edge must be below the upper edge".into(),
        },
    }
}

/// Largest impulse count of a custom shaper (a controller's table; the SI convolutions stay
/// within 256).
pub const MAX_CUSTOM_IMPULSES: usize = 1024;

/// A custom shaper from `[t, A]` pairs, each checked with its index: times finite, the first
/// at 0 s, non-decreasing; amplitudes finite and summing to 1 within
/// [`AMPLITUDE_SUM_TOLERANCE`].
fn custom_shaper(pairs: &[[f64; 2]], from_file: bool) -> Result<Shaper, Error> {
    let key = if from_file {
        "shaper.from_file"
    } else {
        "shaper.impulses"
    };
    if pairs.is_empty() || pairs.len() > MAX_CUSTOM_IMPULSES {
        return Err(ParameterError::new(
            format!("{key} impulse count"),
            pairs.len() as f64,
            "",
            format!("[1, {MAX_CUSTOM_IMPULSES}]"),
        )
        .into());
    }
    let mut previous = 0.0;
    for (i, [t, a]) in pairs.iter().copied().enumerate() {
        let allowed = if i == 0 {
            "{0} (the first impulse is at 0 s)".to_string()
        } else {
            format!("[{}, ∞) (times non-decreasing)", format_value(previous))
        };
        if !t.is_finite() || (i == 0 && t != 0.0) || t < previous {
            return Err(ParameterError::new(format!("{key}[{i}] time"), t, "s", allowed).into());
        }
        if !a.is_finite() {
            return Err(ParameterError::new(
                format!("{key}[{i}] amplitude"),
                a,
                "",
                "finite values",
            )
            .into());
        }
        previous = t;
    }
    let sum: f64 = pairs.iter().map(|p| p[1]).sum();
    if (sum - 1.0).abs() > AMPLITUDE_SUM_TOLERANCE {
        return Err(ParameterError::new(
            format!("{key} amplitude sum"),
            sum,
            "",
            format!(
                "[1 − {0}, 1 + {0}] (amplitudes sum to 1)",
                format_value(AMPLITUDE_SUM_TOLERANCE)
            ),
        )
        .into());
    }
    let impulses = pairs
        .iter()
        .map(|&[time_s, amplitude]| Impulse { time_s, amplitude })
        .collect();
    Shaper::from_impulses(impulses).map_err(|e| shaping_error(e, "shaper."))
}

/// The `[t, A]` pairs of the JSON `cableride shaper … --json` writes: one object with
/// `impulses: [{time_s, amplitude}, …]`, or an array holding exactly one such object.
fn read_shaper_file(path: &str) -> Result<Vec<[f64; 2]>, Error> {
    let fail = |reason: String| Error::ShaperFile {
        path: path.to_string(),
        reason,
    };
    let text = std::fs::read_to_string(path).map_err(|e| fail(e.to_string()))?;
    let value: serde_json::Value =
        serde_json::from_str(&text).map_err(|e| fail(format!("not JSON: {e}")))?;
    let object = match &value {
        serde_json::Value::Array(items) if items.len() == 1 => &items[0],
        serde_json::Value::Array(items) => {
            return Err(fail(format!(
                "holds {} shapers; give a file with one (`cableride shaper KIND … --json`)",
                items.len()
            )));
        }
        other => other,
    };
    let Some(impulses) = object.get("impulses").and_then(serde_json::Value::as_array) else {
        return Err(fail(
            "has no \"impulses\" array (expected the JSON of `cableride shaper … --json`)".into(),
        ));
    };
    impulses
        .iter()
        .enumerate()
        .map(|(i, item)| {
            let field = |name: &str| {
                item.get(name)
                    .and_then(serde_json::Value::as_f64)
                    .ok_or_else(|| fail(format!("impulse {i} has no number \"{name}\"")))
            };
            Ok([field("time_s")?, field("amplitude")?])
        })
        .collect()
}

/// The error for a natural frequency (derived from `[robot]`, `shaper.frequency_hz` not given)
/// outside the shapers' range: it names the robot key farthest from Table 7 (in ratio), the
/// likeliest cause, e.g. `robot.gravity = 1e300 m/s² is outside the values giving a natural
/// frequency in [1e-6, 1e6] Hz (these robot values give 1.5e149 Hz; or set shaper.frequency_hz)`.
fn derived_frequency_error(robot: &RobotParameters, frequency_hz: f64, allowed: &str) -> Error {
    let t7 = RobotParameters::table7();
    let fields = [
        ("m_t", robot.m_t, t7.m_t, "kg"),
        ("m_act", robot.m_act, t7.m_act, "kg"),
        ("l_up", robot.l_up, t7.l_up, "m"),
        ("l_low", robot.l_low, t7.l_low, "m"),
        ("l_act", robot.l_act, t7.l_act, "m"),
        ("gravity", robot.gravity, t7.gravity, "m/s²"),
    ];
    let deviation = |value: f64, reference: f64| {
        if value > 0.0 {
            (value / reference).ln().abs()
        } else {
            f64::INFINITY
        }
    };
    let (name, value, _, unit) = fields
        .iter()
        .copied()
        .max_by(|a, b| deviation(a.1, a.2).total_cmp(&deviation(b.1, b.2)))
        .unwrap_or(fields[5]);
    ParameterError::new(
        format!("robot.{name}"),
        value,
        unit,
        format!(
            "the values giving a natural frequency in {allowed} Hz (these robot values give {} Hz; \
             or set shaper.frequency_hz)",
            format_approx(frequency_hz)
        ),
    )
    .into()
}

/// With `counterweight.shaped`: the transition and lowering moves shaped, each with a shaper
/// of the scenario's kind designed at the frequency of the configuration it ends in.
#[allow(clippy::type_complexity)]
fn shaped_counterweight(
    cw: &CounterweightSection,
    plan: &CounterweightPlan,
    shaper: &ShaperPlan,
    robot: &RobotParameters,
    v_tol: f64,
) -> Result<Option<(Command, Option<(f64, Command)>)>, Error> {
    if !cw.shaped {
        return Ok(None);
    }
    let kind = match &shaper.shaper {
        Some((ShaperName::Standard(kind), _)) => kind,
        Some((name, _)) => {
            return Err(Error::InvalidValue {
                key: "counterweight.shaped".into(),
                value: "true".into(),
                reason: format!(
                    "needs a standard shaper kind designed per configuration, not shaper.kind = \"{}\"",
                    name.name()
                ),
            });
        }
        None => {
            return Err(Error::InvalidValue {
                key: "counterweight.shaped".into(),
                value: "true".into(),
                reason: "needs a shaper: set shaper.kind to a shaper, not none".into(),
            });
        }
    };
    let damping = shaper.mode.damping();
    let design = |l_act: f64| {
        let mode = Mode::new(robot.natural_frequency_hz(l_act), damping)
            .map_err(|e| shaping_error(e, "shaper."))?;
        design_shaper(*kind, mode, v_tol)
    };
    let t = if cw.transition {
        plan.transition.shaped(&design(robot.l_act)?)
    } else {
        plan.transition.clone()
    };
    let l = match &plan.lowering {
        Some((delay, c)) => Some((*delay, c.shaped(&design(cw.final_l_act)?))),
        None => None,
    };
    Ok(Some((t, l)))
}

/// `[solver]`: the integration method and the simulation options.
fn resolve_solver(
    s: &SolverSection,
    cw: &CounterweightSection,
) -> Result<SimulationOptions, Error> {
    let ode_method = match s.method {
        SolverMethod::Dp54 | SolverMethod::Linear => ode::Method::DormandPrince54,
        SolverMethod::Dp54Fixed => ode::Method::DormandPrince54Fixed,
        SolverMethod::Rk4 => ode::Method::Rk4,
        SolverMethod::Dop853 => ode::Method::Dop853,
    };
    let ode_settings = ode::Settings {
        method: ode_method,
        relative_tolerance: s.relative_tolerance,
        absolute_tolerance: s.absolute_tolerance,
        fixed_step: s.fixed_step,
        max_step: f64::INFINITY,
        max_steps: s.max_steps,
    };
    ode_settings.validate().map_err(|e| e.prefixed("solver."))?;
    let w = s.residual_window_periods;
    if !(w.is_finite() && w >= 0.0) {
        return Err(ParameterError::new("solver.residual_window_periods", w, "", "[0, ∞)").into());
    }
    require_non_negative("solver.sample_interval", s.sample_interval, "s")?;
    if s.method == SolverMethod::Linear && (cw.transition || cw.lowering) {
        return Err(Error::InvalidValue {
            key: "solver.method".into(),
            value: "linear".into(),
            reason: "the closed form needs a constant l_act: disable counterweight.transition and counterweight.lowering".into(),
        });
    }
    Ok(SimulationOptions {
        ode: ode_settings,
        residual_window_periods: w,
        sample_interval: (s.sample_interval > 0.0).then_some(s.sample_interval),
    })
}

/// Consistency of `[command]`: the command as built (after merging near-coincident steps and
/// delaying it) must reach its distance and stop there.
fn check_reaches_distance(cmd: &CommandSection, command: &Command) -> Result<(), Error> {
    // A result that does not is refused, never
    // simulated (issue 13, item 6: limits once gave 0 s "moves" that never moved).
    let end = command.end_time();
    let reached = command.position(end);
    let rest_speed = command.velocity(end);
    if !((reached - cmd.distance).abs() <= 1e-6 * cmd.distance
        && rest_speed.abs() <= 1e-6 * cmd.max_velocity)
    {
        return Err(ParameterError::new(
            "command.distance",
            cmd.distance,
            "m",
            format!(
                "distances the move with command.max_velocity = {} m/s, \
                 command.max_acceleration = {} m/s², command.start_time = {} s reaches within \
                 1e-6 (it reaches {} m at {} m/s)",
                format_value(cmd.max_velocity),
                format_value(cmd.max_acceleration),
                format_value(cmd.start_time),
                format_approx(reached),
                format_approx(rest_speed)
            ),
        )
        .into());
    }
    Ok(())
}

/// Longest simulated time of a scenario, in periods of the robot's rocking at its riding
/// l_act. The time-scale bound behind every duration key: a ride that long needs about
/// 1e7 integrator steps, and times beyond it (a start time of 1e16 s) lose the resolution of
/// the command's steps in f64, silently merging or dropping phases (issue 13, item 6).
pub const MAX_RIDE_PERIODS: f64 = 1e5;

/// The time-scale bound ([`MAX_RIDE_PERIODS`]): the ride's simulated time — command start and
/// duration, the shaper's delay, the counterweight's phases and the residual window — must fit
/// in that many periods. The error names the key contributing the most time.
fn check_time_scale(
    raw: &Scenario,
    robot: &RobotParameters,
    command: &Command,
    counterweight: &CounterweightPlan,
    shaper: &ShaperPlan,
) -> Result<(), Error> {
    let period = 1.0 / robot.natural_frequency_hz(robot.l_act);
    let limit = MAX_RIDE_PERIODS * period;
    let cmd = &raw.command;
    let cw = &raw.counterweight;
    let move_duration = command.end_time() - cmd.start_time;
    let shaper_duration = shaper.shaper.as_ref().map_or(0.0, |(_, s)| s.duration());
    let lowering = counterweight
        .lowering
        .as_ref()
        .map_or(0.0, |(delay, c)| delay + c.end_time());
    let window = raw.solver.residual_window_periods * period;
    // (key, value, unit, seconds it contributes)
    let move_key = if cmd.distance / cmd.max_velocity >= cmd.max_velocity / cmd.max_acceleration {
        ("command.max_velocity", cmd.max_velocity, "m/s")
    } else {
        ("command.max_acceleration", cmd.max_acceleration, "m/s²")
    };
    let parts = [
        ("command.start_time", cmd.start_time, "s", cmd.start_time),
        (move_key.0, move_key.1, move_key.2, move_duration),
        (
            "counterweight.transition_start_time",
            cw.transition_start_time,
            "s",
            counterweight.transition.end_time(),
        ),
        (
            "counterweight.lowering_delay",
            cw.lowering_delay,
            "s",
            lowering,
        ),
        (
            "solver.residual_window_periods",
            raw.solver.residual_window_periods,
            "",
            window,
        ),
    ];
    let total = command.end_time().max(counterweight.transition.end_time())
        + shaper_duration
        + lowering
        + window;
    if total <= limit {
        return Ok(());
    }
    let (key, value, unit, _) = parts
        .iter()
        .copied()
        .max_by(|a, b| a.3.total_cmp(&b.3))
        .unwrap_or(parts[0]);
    Err(ParameterError::new(
        key,
        value,
        unit,
        format!(
            "the values keeping the simulated time within {} periods of the robot's {} s rocking \
             ({} s; this ride needs {} s)",
            format_value(MAX_RIDE_PERIODS),
            format_approx(period),
            format_approx(limit),
            format_approx(total)
        ),
    )
    .into())
}

/// `cable.model` and the conductor keys: the rigid path as it is, the loaded path of the
/// elastic cable that has the same span, supports and mid-span sag unloaded (physics.md §13),
/// or the rigid path for drawing with the coupled lumped cable that carries the ride (§18).
/// A key that the chosen model does not use is refused, not ignored.
fn resolve_cable_model(
    c: &CableSection,
    robot: &RobotParameters,
    rigid: &PathModel,
    direction: crate::robot::Direction,
    max_velocity: f64,
) -> Result<(PathModel, Option<super::coupled::CoupledCable>), Error> {
    let unused = |key: &str, value: String, reason: &str| {
        Err(Error::InvalidValue {
            key: key.into(),
            value,
            reason: reason.into(),
        })
    };
    if c.model != CableModel::Coupled {
        let coupled_only = "used by cable.model = \"coupled\" (the two-way lumped-mass ride) \
                            and by `cableride modes`";
        if let Some(n) = c.segments {
            return unused("cable.segments", n.to_string(), coupled_only);
        }
        if let Some(z) = c.damping_ratio {
            return unused("cable.damping_ratio", format_value(z), coupled_only);
        }
    }
    if c.model == CableModel::Rigid {
        let loaded_only = "used only by cable.model = \"loaded\" or \"coupled\" (the rigid path \
                           has no conductor)";
        if let Some(name) = &c.conductor {
            return unused("cable.conductor", name.clone(), loaded_only);
        }
        if let Some(v) = c.mass_per_length {
            return unused("cable.mass_per_length", format_value(v), loaded_only);
        }
        if let Some(v) = c.axial_stiffness {
            return unused("cable.axial_stiffness", format_value(v), loaded_only);
        }
        return Ok((*rigid, None));
    }
    let model_name = c.model.name();
    let PathModel::Catenary(cat) = *rigid else {
        return unused(
            "cable.model",
            model_name.into(),
            "needs cable.kind = \"catenary\" (a straight path has no sag to load)",
        );
    };
    let (_, elastic) = conductor_cable(c, robot, &cat)?;
    let (mass_per_length, axial_stiffness) = (
        elastic.properties().mass_per_length,
        elastic.properties().axial_stiffness,
    );
    let weight = (robot.m_t + robot.m_act) * robot.gravity;
    // The loaded locus also checks that the cable carries the robot everywhere within the
    // model (strain ≤ 1 %): the coupled model needs the same.
    let path =
        crate::robot::LoadedPath::new(&elastic, weight).map_err(|e| Error::InvalidValue {
            key: "cable.model".into(),
            value: model_name.into(),
            reason: format!(
                "the elastic cable (μ = {} kg/m, EA = {} N) cannot carry the robot's {} N \
                 within the model: {e}",
                format_approx(mass_per_length),
                format_approx(axial_stiffness),
                format_approx(weight)
            ),
        })?;
    if c.model == CableModel::Coupled {
        let coupled =
            super::coupled::resolve_coupled(c, robot, &cat, elastic, direction, max_velocity)?;
        return Ok((*rigid, Some(coupled)));
    }
    Ok((PathModel::Loaded(path), None))
}

/// The conductor of `c` (`cable.conductor`, default the rod, with `cable.mass_per_length` and
/// `cable.axial_stiffness` replacing the preset's) as the elastic cable on the supports of
/// `cat` with its unloaded mid-span sag (physics.md §13), and the conductor's name.
pub(super) fn conductor_cable(
    c: &CableSection,
    robot: &RobotParameters,
    cat: &Catenary,
) -> Result<(String, crate::cable::ElasticCatenary), Error> {
    let name = c.conductor.as_deref().unwrap_or("rod");
    let preset_name = if name == "rod" { "table1" } else { name };
    let conductor = match preset_name {
        "table1" | "table4" | "aster570" | "drake" => {
            crate::cable::conductor::preset(preset_name).map(|p| p.conductor)
        }
        _ => Err(Error::UnknownPreset {
            name: name.into(),
            known: String::new(),
        }),
    }
    .map_err(|_| Error::InvalidValue {
        key: "cable.conductor".into(),
        value: name.into(),
        reason: "unknown conductor; known: rod, table4, aster570, drake".into(),
    })?;
    let mass_per_length = match c.mass_per_length {
        Some(v) => require_positive("cable.mass_per_length", v, "kg/m")?,
        None => conductor.mass_per_length(),
    };
    let axial_stiffness = match c.axial_stiffness {
        Some(v) => require_positive("cable.axial_stiffness", v, "N")?,
        None => conductor.axial_stiffness(),
    };
    let properties = crate::cable::CableProperties {
        mass_per_length,
        axial_stiffness,
        gravity: robot.gravity,
    };
    Ok((name.to_string(), matching_elastic_cable(&properties, cat)?))
}

/// The elastic cable of `properties` on the supports of `cat` whose unloaded mid-span sag is
/// `cat`'s: the unstretched length by Brent's method (the sag grows with it).
fn matching_elastic_cable(
    properties: &crate::cable::CableProperties,
    cat: &Catenary,
) -> Result<crate::cable::ElasticCatenary, Error> {
    use crate::cable::ElasticCatenary;
    let (span, h, sag) = (cat.span(), cat.height_difference(), cat.midspan_sag());
    let no_shape = |reason: String| Error::InvalidValue {
        key: "cable.model".into(),
        value: "loaded".into(),
        reason,
    };
    if h == 0.0 {
        return ElasticCatenary::from_span_sag(properties, span, sag)
            .map_err(|e| no_shape(format!("no elastic cable with this span and sag: {e}")));
    }
    let sag_of = |l0: f64| {
        ElasticCatenary::from_unstretched_length(properties, span, h, l0)
            .map(|c| 0.5 * h - c.height_at_x(0.5 * span) - sag)
    };
    let (lo, hi) = (span.hypot(h), cat.length());
    let l0 = crate::numerics::brent(|l0| sag_of(l0).unwrap_or(f64::NAN), lo, hi, 1e-12 * hi, 200)
        .ok_or_else(|| {
        no_shape(format!(
            "no elastic cable of length in [{}, {}] m has this sag",
            format_value(lo),
            format_value(hi)
        ))
    })?;
    ElasticCatenary::from_unstretched_length(properties, span, h, l0)
        .map_err(|e| no_shape(e.to_string()))
}

/// Checks every section and builds the validated scenario (see [`Scenario::resolve`]).
pub(super) fn resolve(raw: &Scenario) -> Result<ResolvedScenario, Error> {
    let mut filled = raw.clone();
    let robot = resolve_robot(&raw.robot)?;
    let (model, cable) = resolve_cable(&raw.cable, &mut filled.cable)?;
    let (model, coupled) = resolve_cable_model(
        &raw.cable,
        &robot,
        &model,
        raw.command.direction,
        raw.command.max_velocity,
    )?;
    if let Some(c) = &coupled {
        // The segments and damping the coupled ride used, so the written scenario says them.
        filled.cable.segments = Some(c.segments);
        filled.cable.damping_ratio = Some(c.damping_ratio);
    }
    let path = TravelPath::new(model, raw.command.direction);
    let (start, command) = resolve_command(&raw.command, &path)?;
    let counterweight = resolve_counterweight(&raw.counterweight, &robot)?;
    let shaper = resolve_shaper(&raw.shaper, &robot, &mut filled.shaper)?;
    let shaped_counterweight = shaped_counterweight(
        &raw.counterweight,
        &counterweight,
        &shaper,
        &robot,
        raw.shaper.v_tol,
    )?;
    let options = resolve_solver(&raw.solver, &raw.counterweight)?;
    if coupled.is_some() {
        let moving = [
            ("counterweight.transition", raw.counterweight.transition),
            ("counterweight.lowering", raw.counterweight.lowering),
        ];
        if let Some((key, _)) = moving.iter().find(|(_, on)| *on) {
            return Err(Error::InvalidValue {
                key: (*key).into(),
                value: "true".into(),
                reason: "the coupled ride holds the counterweight at robot.l_act (a moving \
                         counterweight on the coupled cable is not built)"
                    .into(),
            });
        }
    }
    if coupled.is_some() && raw.solver.method == SolverMethod::Linear {
        return Err(Error::InvalidValue {
            key: "solver.method".into(),
            value: "linear".into(),
            reason: "the closed form rides the rigid path; cable.model = \"coupled\" is \
                     integrated by its own implicit scheme (use the default method)"
                .into(),
        });
    }
    check_time_scale(raw, &robot, &command, &counterweight, &shaper)?;
    check_reaches_distance(&raw.command, &command)?;
    Ok(ResolvedScenario {
        filled,
        robot,
        path,
        cable,
        start,
        command,
        shaper: shaper.shaper,
        shaper_mode: shaper.mode,
        compare_unshaped: raw.shaper.compare_unshaped,
        initial_l_act: counterweight.initial_l_act,
        transition: counterweight.transition,
        lowering: counterweight.lowering,
        shaped_counterweight,
        method: raw.solver.method,
        options,
        coupled,
    })
}
