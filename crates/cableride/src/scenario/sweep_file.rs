//! Sweep files: an ordinary scenario plus a `[sweep]` table of axes, parsed once, by serde,
//! from the text as written — unknown keys are errors and every error gives the line of that
//! text (the file used to be re-serialised before parsing, which shifted the lines).
//!
//! ```toml
//! [command]
//! max_acceleration = 1.0
//!
//! [sweep]
//! axes = [
//!   { key = "command.distance", from = 2.0, to = 3.5, step = 0.01 },
//!   { key = "command.max_velocity", values = [0.3, 0.4, 0.5, 0.6] },
//!   { key = "shaper.kind", values = ["zv", "zvd"] },
//! ]
//! ```
//!
//! An axis gives either `values` (numbers or words) or `from`, `to` and one of `step` or
//! `points` (see [`Axis::range_step`], [`Axis::range_points`]).

use super::keys::toml_error;
use super::{
    CableSection, CommandSection, CounterweightSection, Scenario, ShaperSection, SolverSection,
};
use crate::error::Error;
use crate::robot::RobotParameters;
use crate::sweep::{Axis, AxisValue};
use serde::Deserialize;
use toml::Spanned;

/// A parsed sweep file: the base scenario and the axes, in file order.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SweepFile {
    /// The scenario sections (defaults for those not given).
    pub scenario: Scenario,
    /// The axes of the `[sweep]` table (empty without one).
    pub axes: Vec<Axis>,
}

/// One axis as a sweep file writes it (before its values are expanded).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AxisSpec {
    /// Dotted scenario key, e.g. `command.distance`.
    pub key: String,
    /// Explicit values (numbers in the key's SI unit, or words).
    pub values: Option<Vec<AxisSpecValue>>,
    /// First value of a range.
    pub from: Option<f64>,
    /// Last value of a range (inclusive).
    pub to: Option<f64>,
    /// Step of a range (exclusive with `points`).
    pub step: Option<f64>,
    /// Number of evenly spaced values of a range (exclusive with `step`).
    pub points: Option<u64>,
}

/// One explicit axis value as written: a number or a word.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(untagged)]
pub enum AxisSpecValue {
    /// A number (integers are read as numbers too).
    Number(f64),
    /// A word, such as a shaper kind.
    Text(String),
}

/// The `[sweep]` table.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
struct SweepSection {
    axes: Vec<Spanned<AxisSpec>>,
}

/// The whole file: the six scenario sections plus `[sweep]`.
#[derive(Debug, Clone, PartialEq, Deserialize, Default)]
#[serde(deny_unknown_fields, default)]
struct RawSweepFile {
    cable: CableSection,
    robot: RobotParameters,
    command: CommandSection,
    counterweight: CounterweightSection,
    shaper: ShaperSection,
    solver: SolverSection,
    sweep: Option<SweepSection>,
}

/// 1-based line of byte `offset` in `text`.
fn line_of(text: &str, offset: usize) -> usize {
    text[..offset.min(text.len())].matches('\n').count() + 1
}

impl AxisSpec {
    /// The axis this specification describes; `at` names it in errors (`sweep.axes[0]`).
    ///
    /// # Errors
    /// [`Error::SweepFile`] for a wrong combination of keys, or the axis's own range errors.
    pub fn to_axis(&self, at: &str, line: Option<usize>) -> Result<Axis, Error> {
        let wrong = |reason: &'static str| Error::SweepFile {
            at: format!("{at} ({})", self.key),
            line,
            reason,
        };
        match (&self.values, self.from, self.to) {
            (Some(values), None, None) => {
                if self.step.is_some() || self.points.is_some() {
                    return Err(wrong(
                        "step and points belong to a from/to range, not to values",
                    ));
                }
                let values = values
                    .iter()
                    .map(|v| match v {
                        AxisSpecValue::Number(x) => AxisValue::Number(*x),
                        AxisSpecValue::Text(s) => AxisValue::Text(s.clone()),
                    })
                    .collect();
                Axis::values(&self.key, values)
            }
            (None, Some(from), Some(to)) => match (self.step, self.points) {
                (Some(step), None) => Axis::range_step(&self.key, from, to, step),
                (None, Some(points)) => {
                    let points = usize::try_from(points).unwrap_or(usize::MAX);
                    Axis::range_points(&self.key, from, to, points)
                }
                _ => Err(wrong("give exactly one of step or points with from/to")),
            },
            _ => Err(wrong(
                "give either values = [...] or from, to and step|points",
            )),
        }
    }
}

impl SweepFile {
    /// Parses a sweep file from its text as written (missing scenario keys take their
    /// defaults; `[sweep]` is optional).
    ///
    /// # Errors
    /// [`Error::Toml`] for malformed TOML, unknown keys and wrong types, with the key and the
    /// line of `text`; [`Error::SweepFile`] (with the line) or an axis error for an axis
    /// that does not describe values.
    pub fn from_toml_str(text: &str) -> Result<Self, Error> {
        let raw: RawSweepFile = toml::from_str(text).map_err(|e| toml_error(text, &e))?;
        let axes = match &raw.sweep {
            None => Vec::new(),
            Some(section) => section
                .axes
                .iter()
                .enumerate()
                .map(|(i, spec)| {
                    let line = line_of(text, spec.span().start);
                    spec.get_ref()
                        .to_axis(&format!("sweep.axes[{i}]"), Some(line))
                })
                .collect::<Result<_, _>>()?,
        };
        Ok(Self {
            scenario: Scenario {
                cable: raw.cable,
                robot: raw.robot,
                command: raw.command,
                counterweight: raw.counterweight,
                shaper: raw.shaper,
                solver: raw.solver,
            },
            axes,
        })
    }
}
