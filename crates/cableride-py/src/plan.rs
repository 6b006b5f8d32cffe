//! Move planning: the fastest move whose residual rocking stays below a tolerance over an
//! uncertain band (the library's `plan` module, as the CLI's `plan` calls it).

use crate::ride::load;
use crate::shaping::PyCommand;
use crate::value_error;
use cableride::plan::{
    ConstantBand, MoveLimits, NonlinearCheck, OptimumSource, PlanOptions, PlanRequest, PlannedMove,
    ResidualTolerance, plan_for_scenario,
};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

fn nonlinear_deg(check: Option<&NonlinearCheck>) -> f64 {
    check.map_or(f64::NAN, |c| c.residual_rad.to_degrees())
}

fn move_dict<'py>(
    py: Python<'py>,
    m: &PlannedMove,
    check: Option<&NonlinearCheck>,
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("name", &m.name)?;
    d.set_item("duration_s", m.duration_s)?;
    d.set_item("worst_residual_deg", m.worst_residual_rad.to_degrees())?;
    d.set_item("worst_frequency_hz", m.worst_frequency_hz)?;
    d.set_item("nonlinear_residual_deg", nonlinear_deg(check))?;
    d.set_item("peak_acceleration_m_per_s2", m.peak_acceleration)?;
    d.set_item("peak_velocity_m_per_s", m.peak_velocity)?;
    d.set_item("within_limits", m.within_limits)?;
    d.set_item("meets_tolerance", m.meets_tolerance)?;
    d.set_item(
        "command",
        PyCommand {
            command: m.command.clone(),
        },
    )?;
    Ok(d)
}

/// The CLI's `plan` with a constant band: limits default to the scenario's command keys,
/// damping to the robot's; exactly one of `residual_deg`, `residual_v`.
#[pyfunction]
#[pyo3(signature = (text, overrides, band_low_hz, band_high_hz, residual_deg = None,
                    residual_v = None, distance_m = None, max_velocity_m_per_s = None,
                    max_acceleration_m_per_s2 = None, max_jerk_m_per_s3 = None, damping = None,
                    band_samples = 64, max_duration_s = None, verify = true))]
#[allow(clippy::too_many_arguments)] // keyword arguments of one Python function
fn plan_move<'py>(
    py: Python<'py>,
    text: Option<&str>,
    overrides: Vec<String>,
    band_low_hz: f64,
    band_high_hz: f64,
    residual_deg: Option<f64>,
    residual_v: Option<f64>,
    distance_m: Option<f64>,
    max_velocity_m_per_s: Option<f64>,
    max_acceleration_m_per_s2: Option<f64>,
    max_jerk_m_per_s3: Option<f64>,
    damping: Option<f64>,
    band_samples: usize,
    max_duration_s: Option<f64>,
    verify: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let (mut scenario, _) = load(text, &overrides, false)?;
    let limits = MoveLimits {
        distance: distance_m.unwrap_or(scenario.command.distance),
        max_velocity: max_velocity_m_per_s.unwrap_or(scenario.command.max_velocity),
        max_acceleration: max_acceleration_m_per_s2.unwrap_or(scenario.command.max_acceleration),
        max_jerk: max_jerk_m_per_s3,
    };
    limits.validate().map_err(value_error)?;
    let tolerance = match (residual_deg, residual_v) {
        (Some(d), None) => ResidualTolerance::Degrees(d),
        (None, Some(v)) => ResidualTolerance::Dimensionless(v),
        _ => {
            return Err(PyValueError::new_err(
                "give exactly one of residual_deg and residual_v",
            ));
        }
    };
    tolerance.radians(1.0, 1.0).map_err(value_error)?;
    let band = ConstantBand::new(band_low_hz, band_high_hz).map_err(value_error)?;
    scenario
        .set_number("command.distance", limits.distance)
        .and_then(|()| scenario.set_number("command.max_velocity", limits.max_velocity))
        .and_then(|()| scenario.set_number("command.max_acceleration", limits.max_acceleration))
        .map_err(value_error)?;
    let resolved = scenario.resolve().map_err(value_error)?;
    let damping = damping.unwrap_or(resolved.robot.damping_ratio);
    let request = PlanRequest {
        limits,
        band: &band,
        damping,
        tolerance,
        options: PlanOptions {
            band_samples,
            max_duration_s,
            ..PlanOptions::default()
        },
        verify,
    };
    let plan = py
        .detach(|| plan_for_scenario(&resolved, &request))
        .map_err(value_error)?;
    let p = &plan.plan;
    let d = PyDict::new(py);
    let optimum = move_dict(py, &p.optimum, plan.optimum_check.as_ref())?;
    let (source, candidate) = match &p.source {
        OptimumSource::Grid { .. } => ("grid", None),
        OptimumSource::Candidate { name, .. } => ("candidate", Some(name.clone())),
    };
    optimum.set_item("source", source)?;
    optimum.set_item("source_candidate", candidate)?;
    d.set_item("optimum", optimum)?;
    let list = PyList::empty(py);
    for (c, chk) in p.candidates.iter().zip(&plan.candidate_checks) {
        list.append(move_dict(py, c, chk.as_ref())?)?;
    }
    d.set_item("candidates", list)?;
    d.set_item("tolerance_deg", p.tolerance_rad.to_degrees())?;
    d.set_item("lower_bound_s", p.lower_bound_s)?;
    d.set_item("gain_deg_per_m_s2", plan.gain_rad_per_m_s2.to_degrees())?;
    Ok(d)
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(plan_move, m)?)?;
    Ok(())
}
