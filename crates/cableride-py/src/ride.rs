//! Rides and sweeps: scenarios from TOML text plus `KEY=VALUE` overrides (the CLI's `--set`).

use crate::{array, value_error, with_threads};
use cableride::scenario::{RideResult, RideSweep, Run, Scenario, SweepFile};
use cableride::sweep::{Axis, AxisValue, Cell, Sweep, SweepModel};
use numpy::PyArray1;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

/// The scenario of `text` (or the default) with `overrides` applied, and the file's axes.
pub(crate) fn load(
    text: Option<&str>,
    overrides: &[String],
    sweep_file: bool,
) -> PyResult<(Scenario, Vec<Axis>)> {
    let (mut scenario, axes) = match text {
        Some(t) if sweep_file => {
            let f = SweepFile::from_toml_str(t).map_err(value_error)?;
            (f.scenario, f.axes)
        }
        Some(t) => (Scenario::from_toml_str(t).map_err(value_error)?, Vec::new()),
        None => (Scenario::default(), Vec::new()),
    };
    scenario
        .apply_overrides(overrides.iter().map(String::as_str))
        .map_err(value_error)?;
    Ok((scenario, axes))
}

/// The resolved scenario as TOML (every key, defaults filled in); checks it resolves.
#[pyfunction]
#[pyo3(signature = (text = None, overrides = Vec::new()))]
fn resolved_scenario_toml(text: Option<&str>, overrides: Vec<String>) -> PyResult<String> {
    let (scenario, _) = load(text, &overrides, false)?;
    let resolved = scenario.resolve().map_err(value_error)?;
    resolved.filled.to_toml_string().map_err(value_error)
}

/// `d[key] = value` with `key` an interned string (created and hashed once per process, not
/// per call: per-call key strings were most of a ride's conversion cost).
macro_rules! put {
    ($py:expr, $d:expr, $key:literal, $value:expr) => {
        $d.set_item(pyo3::intern!($py, $key), $value)?
    };
}

fn run_dict<'py>(py: Python<'py>, run: &Run) -> PyResult<Bound<'py, PyDict>> {
    let m = &run.metrics;
    let d = PyDict::new(py);
    put!(py, d, "shaper", run.shaper_name());
    put!(py, d, "command_duration_s", m.command_duration);
    put!(py, d, "time_penalty_s", run.time_penalty);
    put!(py, d, "transient_peak_deg", m.transient_peak.to_degrees());
    put!(
        py,
        d,
        "residual_amplitude_deg",
        m.residual_amplitude.to_degrees()
    );
    put!(
        py,
        d,
        "residual_peak_to_peak_deg",
        m.residual_peak_to_peak.to_degrees()
    );
    put!(
        py,
        d,
        "residual_window_max_deg",
        m.residual_window_max.to_degrees()
    );
    put!(
        py,
        d,
        "residual_window_peak_to_peak_deg",
        m.residual_window_peak_to_peak.to_degrees()
    );
    put!(
        py,
        d,
        "linear_transient_peak_deg",
        run.linear_transient_peak.to_degrees()
    );
    put!(
        py,
        d,
        "linear_residual_amplitude_deg",
        run.linear_residual_amplitude.to_degrees()
    );
    put!(py, d, "rotates", m.rotates);
    put!(py, d, "quiet_time_s", m.quiet_time);
    put!(py, d, "accepted_steps", run.statistics.accepted_steps);
    put!(py, d, "rejected_steps", run.statistics.rejected_steps);
    put!(py, d, "rhs_evaluations", run.statistics.rhs_evaluations);
    // The series flat beside the metrics, so the Python layer fills its dataclass from this
    // dict in one step; absent when the scenario records nothing (the dataclass's defaults,
    // None, apply: 18 fewer insertions per ride).
    let Some(t) = run.series.as_ref() else {
        return Ok(d);
    };
    let deg = |v: &[f64]| v.iter().map(|x| x.to_degrees()).collect::<Vec<_>>();
    put!(py, d, "time_s", array(py, t.time.clone()));
    put!(py, d, "theta_deg", array(py, deg(&t.theta)));
    put!(
        py,
        d,
        "theta_minus_eq_deg",
        array(py, deg(&t.theta_deviation))
    );
    put!(py, d, "theta_rate_deg_per_s", array(py, deg(&t.theta_rate)));
    put!(
        py,
        d,
        "command_acceleration_m_per_s2",
        array(py, t.command_acceleration.clone())
    );
    put!(
        py,
        d,
        "command_velocity_m_per_s",
        array(py, t.command_velocity.clone())
    );
    put!(
        py,
        d,
        "pivot_acceleration_x_m_per_s2",
        array(py, t.pivot_acceleration_x.clone())
    );
    put!(
        py,
        d,
        "pivot_acceleration_y_m_per_s2",
        array(py, t.pivot_acceleration_y.clone())
    );
    put!(py, d, "l_act_m", array(py, t.l_act.clone()));
    Ok(d)
}

fn result_dict<'py>(py: Python<'py>, r: &RideResult) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    put!(py, d, "natural_frequency_hz", r.natural_frequency_hz);
    put!(
        py,
        d,
        "equilibrium_angle_deg",
        r.equilibrium_angle.to_degrees()
    );
    put!(py, d, "shaper_frequency_hz", r.shaper_mode.frequency_hz());
    put!(py, d, "shaper_damping", r.shaper_mode.damping());
    put!(py, d, "start_arc_length_m", r.start_arc_length);
    let runs = PyList::empty(py);
    for run in &r.runs {
        runs.append(run_dict(py, run)?)?;
    }
    put!(py, d, "runs", runs);
    Ok(d)
}

/// One scenario ridden, unshaped vs shaped (the CLI's `simulate`), with the GIL released.
#[pyfunction]
#[pyo3(signature = (text = None, overrides = Vec::new()))]
fn simulate<'py>(
    py: Python<'py>,
    text: Option<&str>,
    overrides: Vec<String>,
) -> PyResult<Bound<'py, PyDict>> {
    let (scenario, _) = load(text, &overrides, false)?;
    let result = py.detach(|| scenario.resolve().and_then(|r| r.simulate()));
    result_dict(py, &result.map_err(value_error)?)
}

/// The axes of a sweep from (key, values) pairs: numbers, or text (e.g. shaper kinds).
fn axes_from(pairs: &[(String, Bound<'_, PyAny>)]) -> PyResult<Vec<Axis>> {
    pairs
        .iter()
        .map(|(key, values)| {
            // A string is the CLI's spec (FROM:TO:STEP or V1,V2,...), parsed as `--axis` is.
            if let Ok(spec) = values.extract::<String>() {
                return Axis::parse(&format!("{key}={spec}")).map_err(value_error);
            }
            let values: Vec<AxisValue> = if let Ok(v) = values.extract::<Vec<f64>>() {
                v.into_iter().map(AxisValue::Number).collect()
            } else if let Ok(v) = values.extract::<Vec<String>>() {
                v.into_iter().map(AxisValue::Text).collect()
            } else {
                return Err(PyValueError::new_err(format!(
                    "axis {key}: values must be numbers or strings"
                )));
            };
            Axis::values(key, values).map_err(value_error)
        })
        .collect()
}

/// The sweep of `text`'s scenario and axes plus `axes`, checked (base scenario resolves,
/// keys exist).
fn build_sweep(
    text: Option<&str>,
    overrides: &[String],
    axes: &[(String, Bound<'_, PyAny>)],
) -> PyResult<Sweep<Scenario>> {
    let (scenario, mut all) = load(text, overrides, true)?;
    all.extend(axes_from(axes)?);
    if all.is_empty() {
        return Err(PyValueError::new_err(
            "a sweep needs at least one axis: axes={key: values} or a [sweep] axes table in the scenario",
        ));
    }
    scenario.resolve().map_err(value_error)?;
    Sweep::new(&RideSweep, scenario, all).map_err(value_error)
}

/// Number of points of a sweep (the product of the axes' lengths).
#[pyfunction]
#[pyo3(signature = (text, overrides, axes))]
fn sweep_points(
    text: Option<&str>,
    overrides: Vec<String>,
    axes: Vec<(String, Bound<'_, PyAny>)>,
) -> PyResult<usize> {
    Ok(build_sweep(text, &overrides, &axes)?.len())
}

enum Column {
    Number(Vec<f64>),
    Text(Vec<Option<String>>),
}

impl Column {
    fn push(&mut self, cell: &Cell) {
        match (self, cell) {
            (Column::Number(v), Cell::Number(x)) => v.push(*x),
            (Column::Number(v), Cell::Text(_)) => v.push(f64::NAN),
            (Column::Text(v), Cell::Text(s)) => v.push(Some(s.clone())),
            (Column::Text(v), Cell::Number(_)) => v.push(None),
        }
    }
}

/// Points `start..stop` of a sweep as table columns (the CLI's CSV table: point, axis keys,
/// the model's columns, status, message), run on `threads` threads with the GIL released.
#[pyfunction]
#[pyo3(signature = (text, overrides, axes, start = 0, stop = None, threads = None))]
fn sweep_table<'py>(
    py: Python<'py>,
    text: Option<&str>,
    overrides: Vec<String>,
    axes: Vec<(String, Bound<'py, PyAny>)>,
    start: usize,
    stop: Option<usize>,
    threads: Option<usize>,
) -> PyResult<Bound<'py, PyDict>> {
    let sweep = build_sweep(text, &overrides, &axes)?;
    let total = sweep.len();
    let stop = stop.unwrap_or(total);
    if start > stop || stop > total {
        return Err(PyValueError::new_err(format!(
            "points {start}..{stop} are outside the sweep's 0..{total}"
        )));
    }
    let results = py.detach(|| {
        with_threads(threads, || {
            sweep.run(&RideSweep, start..stop, |_| false, |_| {})
        })
    })?;
    let model_columns = RideSweep.columns();
    let mut points: Vec<i64> = Vec::new();
    let mut axis_cols: Vec<Column> = sweep
        .axes()
        .iter()
        .map(|a| match a.values[0] {
            AxisValue::Number(_) => Column::Number(Vec::new()),
            AxisValue::Text(_) => Column::Text(Vec::new()),
        })
        .collect();
    let mut cols: Vec<Column> = model_columns
        .iter()
        .map(|(_, unit)| {
            if unit.is_empty() {
                Column::Text(Vec::new())
            } else {
                Column::Number(Vec::new())
            }
        })
        .collect();
    let mut status = Vec::new();
    let mut message = Vec::new();
    for r in &results {
        let msg = r.message();
        for cells in r.cells(&RideSweep) {
            points.push(r.point as i64);
            for (col, v) in axis_cols.iter_mut().zip(&r.axis_values) {
                match v {
                    AxisValue::Number(x) => col.push(&Cell::Number(*x)),
                    AxisValue::Text(s) => col.push(&Cell::Text(s.clone())),
                }
            }
            for (col, c) in cols.iter_mut().zip(&cells) {
                col.push(c);
            }
            status.push(r.status().as_str());
            message.push(msg.clone());
        }
    }
    let names = PyList::empty(py);
    let data = PyDict::new(py);
    let put = |name: &str, col: Column| -> PyResult<()> {
        names.append(name)?;
        match col {
            Column::Number(v) => data.set_item(name, array(py, v)),
            Column::Text(v) => data.set_item(name, v),
        }
    };
    names.append("point")?;
    data.set_item("point", PyArray1::from_vec(py, points))?;
    for (axis, col) in sweep.axes().iter().zip(axis_cols) {
        put(&axis.key, col)?;
    }
    for ((name, _), col) in model_columns.iter().zip(cols) {
        put(name, col)?;
    }
    names.append("status")?;
    data.set_item("status", status)?;
    names.append("message")?;
    data.set_item("message", message)?;
    let out = PyDict::new(py);
    out.set_item("columns", names)?;
    out.set_item("data", data)?;
    out.set_item("points", total)?;
    Ok(out)
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(resolved_scenario_toml, m)?)?;
    m.add_function(wrap_pyfunction!(simulate, m)?)?;
    m.add_function(wrap_pyfunction!(sweep_points, m)?)?;
    m.add_function(wrap_pyfunction!(sweep_table, m)?)?;
    Ok(())
}
