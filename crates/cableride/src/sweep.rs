//! Parameter sweeps: a base scenario plus axes over scenario keys, run as a cartesian
//! product in parallel.
//!
//! Each point is a pure function of its scenario, so a sweep gives the same rows in the same
//! order whatever the thread count, and any point can be replayed on its own from its index.
//! Points are numbered row-major: the **last** axis varies fastest. A point whose model run
//! fails becomes a [`PointResult`] carrying its error (a table row with `status = error` and
//! the message), not an aborted sweep. Points return typed records (`scenario::RideRecord` for
//! the ride); tables are made from them at the edge ([`SweepModel::cells`]).
//!
//! The engine knows nothing about files: it hands each finished point to a callback (the CLI
//! journals it to disk so an interrupted sweep keeps its finished points and can resume).

use crate::error::Error;
use rayon::prelude::*;
use std::fmt;

/// One value of an axis: a number, or text (e.g. a shaper kind).
#[derive(Debug, Clone, PartialEq)]
pub enum AxisValue {
    /// A number, in the key's SI unit.
    Number(f64),
    /// A text value, such as `zvd`.
    Text(String),
}

impl fmt::Display for AxisValue {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            // Shortest round-trip form, so the value set is exactly the one reported.
            Self::Number(x) => write!(f, "{x:?}"),
            Self::Text(s) => f.write_str(s),
        }
    }
}

/// One sweep axis: a scenario key and its values, in order.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    /// Dotted scenario key, e.g. `command.distance`.
    pub key: String,
    /// Values in sweep order (never empty).
    pub values: Vec<AxisValue>,
}

pub use crate::error::EmptyAxis;

fn empty(key: &str, reason: EmptyAxis) -> Error {
    Error::EmptyAxis {
        key: key.into(),
        reason,
    }
}

pub use crate::error::MAX_AXIS_VALUES;

/// Largest number of points a whole sweep may have (several long axes multiply fast; this keeps
/// the point count far from `usize` overflow and a sweep within what a journal can hold).
pub const MAX_SWEEP_POINTS: usize = 100_000_000;

impl Axis {
    /// An axis with explicit values.
    pub fn values(key: &str, values: Vec<AxisValue>) -> Result<Self, Error> {
        if values.is_empty() {
            return Err(empty(key, EmptyAxis::NoValues));
        }
        if let Some(bad) = values.iter().find_map(|v| match v {
            AxisValue::Number(x) if !x.is_finite() => Some(*x),
            _ => None,
        }) {
            return Err(empty(key, EmptyAxis::NotFinite { value: bad }));
        }
        Ok(Self {
            key: key.into(),
            values,
        })
    }

    /// `from, from + step, …` up to `to` inclusive (a last value within 1e-9 step of `to`
    /// counts as reaching it; values are computed as from + i·step, not accumulated).
    pub fn range_step(key: &str, from: f64, to: f64, step: f64) -> Result<Self, Error> {
        check_ends(key, from, to)?;
        if !(step.is_finite() && step > 0.0) {
            return Err(empty(key, EmptyAxis::BadStep { step }));
        }
        let count = ((to - from) / step + 1e-9).floor() + 1.0;
        if count > MAX_AXIS_VALUES as f64 {
            return Err(empty(key, EmptyAxis::TooManyValues { count }));
        }
        let values = decimal_grid(from, step, count as usize)
            .into_iter()
            .map(AxisValue::Number)
            .collect();
        Self::values(key, values)
    }

    /// `points` evenly spaced values from `from` to `to` inclusive (`points` ≥ 2, or 1 when
    /// `from` = `to`).
    pub fn range_points(key: &str, from: f64, to: f64, points: usize) -> Result<Self, Error> {
        check_ends(key, from, to)?;
        let ok = (points >= 2 || (points == 1 && from == to)) && points <= MAX_AXIS_VALUES;
        if !ok {
            return Err(empty(key, EmptyAxis::BadPoints { points }));
        }
        let raw: Vec<f64> = (0..points)
            .map(|i| {
                let t = if points == 1 {
                    0.0
                } else {
                    i as f64 / (points - 1) as f64
                };
                if i + 1 == points {
                    to
                } else {
                    from + t * (to - from)
                }
            })
            .collect();
        // The spacing (to − from)/(points − 1) may need a few more decimals than the ends
        // (0:1 in 5 points: 0.25); one that is no short decimal (1/3) leaves the values as
        // computed.
        let ends = written_decimals(from).max(written_decimals(to));
        let values = (ends..=(ends + 6).min(MAX_GRID_DECIMALS))
            .find_map(|d| rounded_if_round_off(&raw, d))
            .unwrap_or(raw);
        Self::values(key, values.into_iter().map(AxisValue::Number).collect())
    }

    /// The values as numbers, if every value is a number.
    pub fn numbers(&self) -> Option<Vec<f64>> {
        self.values
            .iter()
            .map(|v| match v {
                AxisValue::Number(x) => Some(*x),
                AxisValue::Text(_) => None,
            })
            .collect()
    }

    /// Parses the CLI form `KEY=FROM:TO:STEP` or `KEY=V1,V2,...` (numbers or words).
    pub fn parse(spec: &str) -> Result<Self, Error> {
        let Some((key, rest)) = spec.split_once('=') else {
            return Err(Error::AxisSyntax {
                key: spec.into(),
                spec: spec.into(),
                reason: "expected KEY=FROM:TO:STEP or KEY=V1,V2,...",
            });
        };
        let key = key.trim();
        if key.is_empty() {
            return Err(Error::AxisSyntax {
                key: spec.into(),
                spec: spec.into(),
                reason: "the key before '=' is empty",
            });
        }
        let number = |s: &str| {
            s.trim().parse::<f64>().map_err(|_| Error::AxisSyntax {
                key: key.into(),
                spec: rest.into(),
                reason: "FROM, TO and STEP must be numbers",
            })
        };
        let parts: Vec<&str> = rest.split(':').collect();
        match parts.as_slice() {
            [from, to, step] => Self::range_step(key, number(from)?, number(to)?, number(step)?),
            [_] => {
                let values: Vec<AxisValue> = rest
                    .split(',')
                    .map(str::trim)
                    .filter(|v| !v.is_empty())
                    .map(|v| match v.parse::<f64>() {
                        Ok(x) => AxisValue::Number(x),
                        Err(_) => AxisValue::Text(v.to_owned()),
                    })
                    .collect();
                Self::values(key, values)
            }
            _ => Err(Error::AxisSyntax {
                key: key.into(),
                spec: rest.into(),
                reason: "a range is FROM:TO:STEP (three numbers)",
            }),
        }
    }
}

/// Most decimals an axis value is rounded to (beyond ~15 significant digits a decimal no
/// longer names one double).
const MAX_GRID_DECIMALS: usize = 15;

/// Decimals of `x` as Rust writes it shortest (`0.01` → 2, `3` → 0, `1e-20` → 20).
fn written_decimals(x: f64) -> usize {
    let text = format!("{}", x.abs());
    text.split_once('.').map_or(0, |(_, frac)| frac.len())
}

/// `values` rounded to `decimals` decimals, if that moves none of them by more than f64
/// round-off (8 ulp of the largest magnitude): the rounding removes the error of computing
/// `from + i·step`, never changes a value.
fn rounded_if_round_off(values: &[f64], decimals: usize) -> Option<Vec<f64>> {
    let scale = values.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    let tolerance = 8.0 * f64::EPSILON * scale.max(f64::MIN_POSITIVE);
    values
        .iter()
        .map(|&v| {
            // `+ 0.0` turns a rounded −0 (from −1e-17) into 0.
            let r = format!("{v:.decimals$}").parse::<f64>().ok()? + 0.0;
            ((r - v).abs() <= tolerance).then_some(r)
        })
        .collect()
}

/// `count` values `from + i·step` (i = 0, 1, …), each the double nearest to the exact decimal
/// the definition implies: computed as from + i·step, then rounded to the decimals `from` and
/// `step` are written with (0.3 + 3 × 0.01 gives 0.33, not 0.32999999999999996), so a filter
/// `df[df[key] == 0.33]` finds its rows. Definitions written with more than 15 decimals, or
/// whose rounding would move a value by more than round-off, keep the computed values.
pub fn decimal_grid(from: f64, step: f64, count: usize) -> Vec<f64> {
    let raw: Vec<f64> = (0..count).map(|i| from + i as f64 * step).collect();
    let decimals = written_decimals(from).max(written_decimals(step));
    if decimals > MAX_GRID_DECIMALS {
        return raw;
    }
    rounded_if_round_off(&raw, decimals).unwrap_or(raw)
}

fn check_ends(key: &str, from: f64, to: f64) -> Result<(), Error> {
    if !(from.is_finite() && to.is_finite()) {
        return Err(empty(key, EmptyAxis::EndsNotFinite { from, to }));
    }
    if from > to {
        return Err(empty(key, EmptyAxis::Reversed { from, to }));
    }
    Ok(())
}

/// A model that a sweep can drive: it applies `key = value` overrides to a scenario and runs
/// one scenario into typed records (one per output row); [`SweepModel::cells`] turns a record
/// into the cells of a table row, at the edge.
pub trait SweepModel: Sync {
    /// The scenario type (cheap to clone).
    type Scenario: Clone + Send + Sync;

    /// One output row of a point, typed (e.g. `scenario::RideRecord`).
    type Record: Clone + Send + core::fmt::Debug + PartialEq;

    /// Applies `key = value` (the text form a `--set` flag would take) to `scenario`; the
    /// error names the key, the value and the allowed range.
    ///
    /// # Errors
    /// The model's error for an unknown key or a value the key cannot take.
    fn set(&self, scenario: &mut Self::Scenario, key: &str, value: &str) -> Result<(), Error>;

    /// Names and units of the table columns of a record, in order (units empty for text
    /// columns).
    fn columns(&self) -> Vec<(String, String)>;

    /// Runs one scenario into one or more records.
    ///
    /// # Errors
    /// The model's error when the scenario is rejected or the run fails.
    fn run(&self, scenario: &Self::Scenario) -> Result<Vec<Self::Record>, Error>;

    /// The table cells of `record`, one per column of [`SweepModel::columns`].
    fn cells(&self, record: &Self::Record) -> Vec<Cell>;

    /// How many records a successful run of `scenario` gives, if the model knows it without
    /// running (None: any number ≥ 1). A resumed sweep checks stored points against it, so a
    /// journal line that lost or gained a row is re-computed rather than trusted.
    fn expected_records(&self, scenario: &Self::Scenario) -> Option<usize> {
        let _ = scenario;
        None
    }
}

/// One output cell.
#[derive(Debug, Clone, PartialEq)]
pub enum Cell {
    /// A number in the column's unit (NaN when missing).
    Number(f64),
    /// Text.
    Text(String),
}

/// Whether a point ran.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Status {
    /// The model ran and produced rows.
    Ok,
    /// The scenario was rejected or the model failed; see the message.
    Error,
}

impl Status {
    /// `ok` or `error`.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Ok => "ok",
            Self::Error => "error",
        }
    }
}

/// The outcome of one sweep point: its records, or the error that stopped it.
#[derive(Debug, Clone, PartialEq)]
pub struct PointResult<R> {
    /// Index of the point in the full (unsharded) sweep.
    pub point: usize,
    /// The axis values of this point, in axis order.
    pub axis_values: Vec<AxisValue>,
    /// The records (one per output row), or why the point did not run.
    pub outcome: Result<Vec<R>, Error>,
}

impl<R> PointResult<R> {
    /// Whether the point ran.
    pub fn status(&self) -> Status {
        match self.outcome {
            Ok(_) => Status::Ok,
            Err(_) => Status::Error,
        }
    }

    /// The error message, empty when the point ran.
    pub fn message(&self) -> String {
        match &self.outcome {
            Ok(_) => String::new(),
            Err(e) => e.to_string(),
        }
    }

    /// The table rows of this point for `model`: one per record, or one row of NaN cells
    /// when the point failed.
    pub fn cells<M: SweepModel<Record = R>>(&self, model: &M) -> Vec<Vec<Cell>> {
        match &self.outcome {
            Ok(records) => records.iter().map(|r| model.cells(r)).collect(),
            Err(_) => vec![vec![Cell::Number(f64::NAN); model.columns().len()]],
        }
    }
}

/// A sweep: base scenario, axes, and an optional shard.
#[derive(Debug, Clone)]
pub struct Sweep<S> {
    base: S,
    axes: Vec<Axis>,
}

impl<S: Clone + Send + Sync> Sweep<S> {
    /// A sweep of `base` over `axes`. Each axis's key and first value are tried on the base
    /// scenario so a misspelt key fails here, naming it, before anything runs.
    pub fn new<M: SweepModel<Scenario = S>>(
        model: &M,
        base: S,
        axes: Vec<Axis>,
    ) -> Result<Self, Error> {
        let points = axes
            .iter()
            .fold(1u128, |p, a| p.saturating_mul(a.values.len() as u128));
        if points > MAX_SWEEP_POINTS as u128 {
            return Err(Error::TooManyPoints {
                keys: axes
                    .iter()
                    .map(|a| a.key.as_str())
                    .collect::<Vec<_>>()
                    .join(", "),
                points,
                limit: MAX_SWEEP_POINTS,
            });
        }
        // One axis per key: a second one silently overrode the first while the table kept
        // both columns (a wrong table with exit 0, issue 13).
        for (i, axis) in axes.iter().enumerate() {
            if axes[..i].iter().any(|a| a.key == axis.key) {
                return Err(Error::DuplicateAxis {
                    key: axis.key.clone(),
                });
            }
        }
        for axis in &axes {
            let mut probe = base.clone();
            model
                .set(&mut probe, &axis.key, &axis.values[0].to_string())
                .map_err(|error| Error::AxisRejected {
                    key: axis.key.clone(),
                    error: Box::new(error),
                })?;
        }
        Ok(Self { base, axes })
    }

    /// The axes.
    pub fn axes(&self) -> &[Axis] {
        &self.axes
    }

    /// Number of points of the full sweep (1 when there are no axes).
    pub fn len(&self) -> usize {
        self.axes.iter().map(|a| a.values.len()).product()
    }

    /// Whether the sweep has no points (never: axes are non-empty).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Axis values of point `index` (row-major, last axis fastest).
    pub fn axis_values(&self, index: usize) -> Vec<AxisValue> {
        let mut rest = index;
        let mut out = vec![AxisValue::Number(f64::NAN); self.axes.len()];
        for (k, axis) in self.axes.iter().enumerate().rev() {
            let n = axis.values.len();
            out[k] = axis.values[rest % n].clone();
            rest /= n;
        }
        out
    }

    /// The point indices of shard `k` of `n` (1-based `k`): contiguous blocks, so a shard's
    /// rows are one slice of the full table and merging is concatenation in shard order.
    pub fn shard_points(&self, k: usize, n: usize) -> std::ops::Range<usize> {
        let total = self.len();
        let n = n.max(1);
        let k = k.clamp(1, n);
        (total * (k - 1) / n)..(total * k / n)
    }

    /// The scenario of point `index`: the base with each axis's value of that point set.
    ///
    /// # Errors
    /// The model's error when a value cannot be set (the point's row then says so).
    pub fn scenario_at<M: SweepModel<Scenario = S>>(
        &self,
        model: &M,
        index: usize,
    ) -> Result<S, Error> {
        self.scenario_with(model, &self.axis_values(index))
    }

    fn scenario_with<M: SweepModel<Scenario = S>>(
        &self,
        model: &M,
        axis_values: &[AxisValue],
    ) -> Result<S, Error> {
        let mut scenario = self.base.clone();
        self.axes
            .iter()
            .zip(axis_values)
            .try_for_each(|(axis, value)| model.set(&mut scenario, &axis.key, &value.to_string()))
            .map(|()| scenario)
    }

    /// Runs one point (pure: depends only on the base scenario, the axes and `index`).
    pub fn run_point<M: SweepModel<Scenario = S>>(
        &self,
        model: &M,
        index: usize,
    ) -> PointResult<M::Record> {
        let axis_values = self.axis_values(index);
        let outcome = self
            .scenario_with(model, &axis_values)
            .and_then(|scenario| model.run(&scenario));
        PointResult {
            point: index,
            axis_values,
            outcome,
        }
    }

    /// Runs the points in `points` in parallel on the current rayon pool, skipping those for
    /// which `skip` is true (already done in an earlier, interrupted run), calling `on_done`
    /// as each finishes (in completion order, from worker threads), and returns the results
    /// sorted by point index.
    pub fn run<M: SweepModel<Scenario = S>>(
        &self,
        model: &M,
        points: std::ops::Range<usize>,
        skip: impl Fn(usize) -> bool + Sync,
        on_done: impl Fn(&PointResult<M::Record>) + Sync,
    ) -> Vec<PointResult<M::Record>> {
        let results = std::sync::Mutex::new(Vec::new());
        self.run_each(model, points, skip, |r| {
            on_done(&r);
            results
                .lock()
                .unwrap_or_else(std::sync::PoisonError::into_inner)
                .push(r);
        });
        let mut results = results
            .into_inner()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        results.sort_by_key(|r| r.point);
        results
    }

    /// Runs the points like [`Sweep::run`] but keeps nothing: each result is handed to
    /// `on_done` (in completion order, from worker threads), so memory does not grow with the
    /// number of points.
    pub fn run_each<M: SweepModel<Scenario = S>>(
        &self,
        model: &M,
        points: std::ops::Range<usize>,
        skip: impl Fn(usize) -> bool + Sync,
        on_done: impl Fn(PointResult<M::Record>) + Sync,
    ) {
        let min_len = batch_len(points.len());
        points
            .into_par_iter()
            .with_min_len(min_len)
            .filter(|&i| !skip(i))
            .for_each(|i| on_done(self.run_point(model, i)));
    }
}

/// Smallest batch rayon may hand one thread: up to 64 points (~4 ms of rides) keep its
/// splitting and stealing overhead small, while leaving ≥ 32 batches per thread for load
/// balance.
fn batch_len(points: usize) -> usize {
    (points / (32 * rayon::current_num_threads())).clamp(1, 64)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A toy model: y = a·x² + offset, failing for x < 0, with a text key.
    struct Toy;
    #[derive(Clone, Debug)]
    struct ToyScenario {
        x: f64,
        a: f64,
        label: String,
    }
    impl SweepModel for Toy {
        type Scenario = ToyScenario;
        type Record = (f64, String);
        fn set(&self, s: &mut ToyScenario, key: &str, value: &str) -> Result<(), Error> {
            let num = || {
                value.parse::<f64>().map_err(|_| Error::InvalidValue {
                    key: key.into(),
                    value: value.into(),
                    reason: "not a number".into(),
                })
            };
            match key {
                "x" => s.x = num()?,
                "a" => s.a = num()?,
                "label" => s.label = value.into(),
                _ => {
                    return Err(Error::UnknownKey {
                        key: key.into(),
                        reason: "the keys are x, a, label".into(),
                    });
                }
            }
            Ok(())
        }
        fn columns(&self) -> Vec<(String, String)> {
            vec![("y_m".into(), "m".into()), ("label".into(), String::new())]
        }
        fn run(&self, s: &ToyScenario) -> Result<Vec<(f64, String)>, Error> {
            crate::error::require_non_negative("x", s.x, "")?;
            Ok(vec![(s.a * s.x * s.x, s.label.clone())])
        }
        fn cells(&self, r: &(f64, String)) -> Vec<Cell> {
            vec![Cell::Number(r.0), Cell::Text(r.1.clone())]
        }
    }

    fn base() -> ToyScenario {
        ToyScenario {
            x: 0.0,
            a: 1.0,
            label: "base".into(),
        }
    }

    #[test]
    fn cartesian_order_is_row_major() {
        let axes = vec![
            Axis::parse("a=1,2").unwrap(),
            Axis::parse("x=0:0.2:0.1").unwrap(),
        ];
        let sweep = Sweep::new(&Toy, base(), axes).unwrap();
        assert_eq!(sweep.len(), 6);
        assert_eq!(
            sweep.axis_values(4),
            vec![AxisValue::Number(2.0), AxisValue::Number(0.1)]
        );
        let results = sweep.run(&Toy, 0..6, |_| false, |_| {});
        let y: Vec<f64> = results
            .iter()
            .map(|r| r.outcome.as_ref().map_or(f64::NAN, |rows| rows[0].0))
            .collect();
        // a·x² with x = 0, 0.1, 0.2 computed as 0 + i·0.1.
        let expect = [0.0, 0.01, 0.04, 0.0, 0.02, 0.08];
        for (got, want) in y.iter().zip(expect) {
            assert!((got - want).abs() < 1e-15, "{y:?}");
        }
    }

    #[test]
    fn same_results_with_one_and_two_threads() {
        let axes = vec![
            Axis::parse("x=-1:5:0.25").unwrap(),
            Axis::parse("a=1,3").unwrap(),
        ];
        let sweep = Sweep::new(&Toy, base(), axes).unwrap();
        let run = |threads| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap()
                .install(|| sweep.run(&Toy, 0..sweep.len(), |_| false, |_| {}))
        };
        let (one, two) = (run(1), run(2));
        // NaN cells of failed points compare unequal; compare their debug form instead.
        assert_eq!(format!("{one:?}"), format!("{two:?}"));
        assert_eq!(
            one.iter().filter(|r| r.status() == Status::Error).count(),
            8
        );
    }

    #[test]
    fn failing_point_is_a_row_not_an_abort() {
        let sweep = Sweep::new(&Toy, base(), vec![Axis::parse("x=-1,1").unwrap()]).unwrap();
        let r = sweep.run(&Toy, 0..2, |_| false, |_| {});
        assert_eq!(r[0].status(), Status::Error);
        assert!(r[0].message().contains("x = -1"));
        assert_eq!(r[1].status(), Status::Ok);
        // A failed point is one row of NaN cells in a table.
        let cells = r[0].cells(&Toy);
        assert_eq!(cells.len(), 1);
        assert!(matches!(cells[0][0], Cell::Number(x) if x.is_nan()));
    }

    #[test]
    fn shards_partition_the_points() {
        let sweep = Sweep::new(&Toy, base(), vec![Axis::parse("x=0:10:1").unwrap()]).unwrap();
        let mut all: Vec<usize> = (1..=3).flat_map(|k| sweep.shard_points(k, 3)).collect();
        all.sort_unstable();
        assert_eq!(all, (0..11).collect::<Vec<_>>());
    }

    #[test]
    fn bad_axes_name_their_key() {
        let msg = |r: Result<Axis, Error>| r.unwrap_err().to_string();
        assert!(msg(Axis::parse("command.distance=3:2:0.1")).contains("command.distance"));
        assert!(msg(Axis::parse("command.distance=2:3:0")).contains("step = 0"));
        assert!(msg(Axis::parse("command.distance=2:3:-1")).contains("step = -1"));
        assert!(msg(Axis::parse("command.distance=")).contains("no values"));
        assert!(msg(Axis::parse("command.distance=1:x:1")).contains("numbers"));
        assert!(msg(Axis::parse("=1,2")).contains("key"));
        assert!(msg(Axis::parse("nokey")).contains("KEY="));
        assert!(msg(Axis::range_points("k", 0.0, 1.0, 1)).contains("points = 1"));
        let huge = vec![
            Axis::parse("x=0:1:0.00001").unwrap(),
            Axis::parse("a=0:1:0.00001").unwrap(),
        ];
        let e = Sweep::new(&Toy, base(), huge).unwrap_err();
        assert!(
            e.to_string().contains("x, a give 10000200001 points"),
            "{e}"
        );
        let e = Sweep::new(&Toy, base(), vec![Axis::parse("y=1,2").unwrap()]).unwrap_err();
        assert!(e.to_string().contains("axis y: unknown key `y`"), "{e}");
    }

    #[test]
    fn range_values_are_the_decimals_of_their_definition() {
        // Reference: the decimal literals themselves, parsed by Rust (the double nearest to
        // each decimal), e.g. 0.33 where 0.3 + 3 × 0.01 computes 0.32999999999999996.
        let literal = |text: String| text.parse::<f64>().unwrap();
        let a = Axis::parse("v=0.3:0.6:0.01").unwrap().numbers().unwrap();
        let expected: Vec<f64> = (30..=60).map(|c| literal(format!("0.{c:02}"))).collect();
        assert_eq!(a, expected);
        assert!(a.contains(&0.33) && a.contains(&0.57));
        assert_ne!(0.3 + 3.0 * 0.01, 0.33, "the case this rounding exists for");
        let e = Axis::parse("e=-0.2:0.2:0.01").unwrap().numbers().unwrap();
        let expected: Vec<f64> = (-20..=20_i32)
            .map(|c| literal(format!("{}0.{:02}", if c < 0 { "-" } else { "" }, c.abs())))
            .collect();
        assert_eq!(e, expected);
        assert!(
            e.iter().all(|x| !(*x == 0.0 && x.is_sign_negative())),
            "no −0"
        );
        let d = Axis::parse("d=2:3.5:0.01").unwrap().numbers().unwrap();
        let expected: Vec<f64> = (200..=350)
            .map(|c| literal(format!("{}.{:02}", c / 100, c % 100)))
            .collect();
        assert_eq!(d, expected);
        // A spacing that is a short decimal (0.3 to 0.6 in 31 points: 0.01) gets it too; one that
        // is not (0 to 1 in 4 points: 1/3) keeps the computed values.
        let p = Axis::range_points("p", 0.3, 0.6, 31)
            .unwrap()
            .numbers()
            .unwrap();
        assert_eq!(p, Axis::parse("v=0.3:0.6:0.01").unwrap().numbers().unwrap());
        let thirds = Axis::range_points("t", 0.0, 1.0, 4)
            .unwrap()
            .numbers()
            .unwrap();
        assert_eq!(thirds, vec![0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0]);
        // Explicit values are their literals already.
        assert_eq!(
            Axis::parse("x=0.1,0.33").unwrap().numbers().unwrap(),
            vec![0.1, 0.33]
        );
    }

    #[test]
    fn range_includes_its_end_despite_rounding() {
        // 2 + 150·0.01 = 3.5 must be present although 1.5/0.01 = 149.99999999999997.
        let a = Axis::parse("d=2:3.5:0.01").unwrap();
        assert_eq!(a.values.len(), 151);
        let p = Axis::range_points("d", 0.3, 0.6, 31).unwrap();
        assert_eq!(p.values.last(), Some(&AxisValue::Number(0.6)));
    }
}
