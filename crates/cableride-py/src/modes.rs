//! Coupled modes of a scenario's robot on its conductor (the library's `scenario::modes`, as
//! the CLI's `modes` calls it).

use crate::ride::load;
use crate::{array, value_error};
use cableride::cable::lumped::CoupledMode;
use cableride::scenario::modes::{ModesRequest, coupled_modes_for_scenario};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

/// Frequencies (Hz), robot and cable participations and rocking shares of `modes` as four
/// arrays in `d`.
fn put_modes<'py>(
    py: Python<'py>,
    d: &Bound<'py, PyDict>,
    family: &str,
    modes: &[CoupledMode],
) -> PyResult<()> {
    d.set_item(
        format!("coupled_{family}_hz"),
        array(py, modes.iter().map(|m| m.frequency_hz).collect()),
    )?;
    d.set_item(
        format!("{family}_robot_participation"),
        array(py, modes.iter().map(|m| m.robot_energy_fraction).collect()),
    )?;
    d.set_item(
        format!("{family}_cable_participation"),
        array(py, modes.iter().map(|m| m.cable_energy_fraction).collect()),
    )?;
    d.set_item(
        format!("{family}_rocking_share"),
        array(py, modes.iter().map(|m| m.rocking_share).collect()),
    )?;
    Ok(())
}

/// The CLI's `modes`: the scenario's robot linearised on its loaded conductor at `at_x` (m),
/// at `along_span` positions, or where its ride starts; `count` modes of each family.
#[pyfunction]
#[pyo3(signature = (text, overrides, at_x = None, along_span = None, count = 6))]
fn coupled_modes<'py>(
    py: Python<'py>,
    text: Option<&str>,
    overrides: Vec<String>,
    at_x: Option<f64>,
    along_span: Option<usize>,
    count: usize,
) -> PyResult<Bound<'py, PyDict>> {
    let (scenario, _) = load(text, &overrides, false)?;
    let request = ModesRequest {
        at_x,
        along_span,
        count,
    };
    let study = py
        .detach(|| coupled_modes_for_scenario(&scenario, &request))
        .map_err(value_error)?;
    let d = PyDict::new(py);
    d.set_item("rocking_rigid_path_hz", study.rocking_rigid_path_hz)?;
    d.set_item("conductor", &study.conductor)?;
    d.set_item("mass_per_length_kg_per_m", study.mass_per_length)?;
    d.set_item("axial_stiffness_n", study.axial_stiffness)?;
    d.set_item("span_m", study.span_m)?;
    d.set_item("sag_m", study.sag_m)?;
    d.set_item("unstretched_length_m", study.unstretched_length_m)?;
    d.set_item("horizontal_tension_n", study.horizontal_tension_n)?;
    d.set_item("segments", study.segments)?;
    d.set_item("robot_mass_kg", study.robot_mass_kg)?;
    d.set_item("rocking_moment_kg_m", study.body.moment)?;
    d.set_item("rocking_inertia_kg_m2", study.body.inertia)?;
    d.set_item("roll_inertia_source", study.roll_inertia_source)?;
    d.set_item("position_source", study.position_source.name())?;
    let positions = PyList::empty(py);
    for p in &study.positions {
        let m = &p.modes;
        let e = PyDict::new(py);
        e.set_item("at_x_m", p.x_m)?;
        e.set_item("material_position_m", p.material_position_m)?;
        e.set_item("pivot_x_m", m.pivot[0])?;
        e.set_item("pivot_y_m", m.pivot[1])?;
        e.set_item("axis_slope_deg", m.axis_slope_rad.to_degrees())?;
        e.set_item("roll_inertia_kg_m2", m.roll_inertia)?;
        e.set_item("roll_fixed_pivot_hz", m.roll_fixed_pivot_hz)?;
        put_modes(py, &e, "in_plane", &m.in_plane)?;
        put_modes(py, &e, "out_of_plane", &m.out_of_plane)?;
        let (inp, out) = m.cable_alone_hz.clone().unwrap_or_default();
        e.set_item("cable_alone_in_plane_hz", array(py, inp))?;
        e.set_item("cable_alone_out_of_plane_hz", array(py, out))?;
        positions.append(e)?;
    }
    d.set_item("positions", positions)?;
    Ok(d)
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(coupled_modes, m)?)?;
    Ok(())
}
