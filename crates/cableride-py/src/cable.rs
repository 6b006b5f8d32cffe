//! Catenary statics (vectorised over numpy x arrays) and the cable models' moving-load
//! responses.

use crate::{array, slice, value_error};
use cableride::cable::Catenary;
use cableride::cable::case::{Case, CaseOverrides};
use cableride::cable::irvine::{IrvineCable, LINEAR_THEORY_TOLERANCE};
use cableride::cable::response::{ResponseModel, ResponseOptions, respond};
use cableride::cable::study::compare_models;
use numpy::{PyArray1, PyReadonlyArray1};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use std::collections::HashMap;

/// A catenary y(x) = a cosh(x/a − b) + c, x from the left support, y up (m).
#[pyclass(module = "cableride._core", name = "Catenary", frozen)]
pub struct PyCatenary {
    catenary: Catenary,
    /// Constructor name and arguments, for pickling.
    recipe: (&'static str, Vec<f64>),
}

fn finite_x<'a>(name: &str, x: &'a PyReadonlyArray1<'_, f64>) -> PyResult<&'a [f64]> {
    let v = slice(name, x)?;
    if let Some(i) = v.iter().position(|x| !x.is_finite()) {
        return Err(PyValueError::new_err(format!(
            "{name}[{i}] = {} m is not finite",
            v[i]
        )));
    }
    Ok(v)
}

fn construct(name: &str, args: &[f64]) -> PyResult<(Catenary, &'static str)> {
    let c = match (name, args) {
        ("from_span_sag", [s, d]) => ("from_span_sag", Catenary::from_span_sag(*s, *d)),
        ("from_span_length", [s, l]) => ("from_span_length", Catenary::from_span_length(*s, *l)),
        ("from_length_sag", [l, d]) => ("from_length_sag", Catenary::from_length_sag(*l, *d)),
        ("inclined_from_span_sag", [s, h, d]) => (
            "inclined_from_span_sag",
            Catenary::inclined_from_span_sag(*s, *h, *d),
        ),
        ("inclined_from_span_length", [s, h, l]) => (
            "inclined_from_span_length",
            Catenary::inclined_from_span_length(*s, *h, *l),
        ),
        _ => {
            return Err(PyValueError::new_err(format!(
                "unknown catenary constructor {name} with {} arguments",
                args.len()
            )));
        }
    };
    Ok((c.1.map_err(value_error)?, c.0))
}

/// Builds a catenary with the named constructor (`from_span_sag`, `from_span_length`,
/// `from_length_sag`, `inclined_from_span_sag`, `inclined_from_span_length`).
#[pyfunction]
fn catenary(name: &str, args: Vec<f64>) -> PyResult<PyCatenary> {
    let (catenary, name) = construct(name, &args)?;
    Ok(PyCatenary {
        catenary,
        recipe: (name, args),
    })
}

fn made(name: &'static str, args: Vec<f64>) -> PyResult<PyCatenary> {
    let (catenary, name) = construct(name, &args)?;
    Ok(PyCatenary {
        catenary,
        recipe: (name, args),
    })
}

#[pymethods]
impl PyCatenary {
    /// A level span from its span and sag, m.
    #[staticmethod]
    fn from_span_sag(span_m: f64, sag_m: f64) -> PyResult<Self> {
        made("from_span_sag", vec![span_m, sag_m])
    }
    /// A level span from its span and arc length, m.
    #[staticmethod]
    fn from_span_length(span_m: f64, length_m: f64) -> PyResult<Self> {
        made("from_span_length", vec![span_m, length_m])
    }
    /// A level span from its arc length and sag, m.
    #[staticmethod]
    fn from_length_sag(length_m: f64, sag_m: f64) -> PyResult<Self> {
        made("from_length_sag", vec![length_m, sag_m])
    }
    /// An inclined span (right support `height_difference_m` above the left) from its sag, m.
    #[staticmethod]
    fn inclined_from_span_sag(span_m: f64, height_difference_m: f64, sag_m: f64) -> PyResult<Self> {
        made(
            "inclined_from_span_sag",
            vec![span_m, height_difference_m, sag_m],
        )
    }
    /// An inclined span from its arc length, m.
    #[staticmethod]
    fn inclined_from_span_length(
        span_m: f64,
        height_difference_m: f64,
        length_m: f64,
    ) -> PyResult<Self> {
        made(
            "inclined_from_span_length",
            vec![span_m, height_difference_m, length_m],
        )
    }
    /// Horizontal span L, m.
    #[getter]
    fn span_m(&self) -> f64 {
        self.catenary.span()
    }

    /// `Catenary.from_span_sag(100.0, 2.0)`: the constructor call that makes it.
    fn __repr__(&self) -> String {
        let arguments: Vec<String> = self.recipe.1.iter().map(f64::to_string).collect();
        format!("Catenary.{}({})", self.recipe.0, arguments.join(", "))
    }
    /// Height of the right support above the left one, m.
    #[getter]
    fn height_difference_m(&self) -> f64 {
        self.catenary.height_difference()
    }
    /// Catenary parameter a = H/w, m.
    #[getter]
    fn a_m(&self) -> f64 {
        self.catenary.a()
    }
    /// Shift b (dimensionless): the lowest point is at x = a b.
    #[getter]
    fn b(&self) -> f64 {
        self.catenary.b()
    }
    /// Offset c, m.
    #[getter]
    fn c_m(&self) -> f64 {
        self.catenary.c()
    }
    /// Sag: largest vertical chord-to-cable distance, m.
    #[getter]
    fn sag_m(&self) -> f64 {
        self.catenary.sag()
    }
    /// Chord-to-cable distance at mid-span, m.
    #[getter]
    fn midspan_sag_m(&self) -> f64 {
        self.catenary.midspan_sag()
    }
    /// Arc length between the supports, m.
    #[getter]
    fn length_m(&self) -> f64 {
        self.catenary.length()
    }
    /// x of the lowest point, m (may lie outside the span).
    #[getter]
    fn lowest_point_x_m(&self) -> f64 {
        self.catenary.lowest_point_x()
    }
    /// Slope angles at the left and right supports, deg.
    #[getter]
    fn support_slope_angles_deg(&self) -> (f64, f64) {
        let (l, r) = self.catenary.support_slope_angles();
        (l.to_degrees(), r.to_degrees())
    }
    /// Smallest radius of curvature on the span, m.
    #[getter]
    fn min_radius_of_curvature_m(&self) -> f64 {
        self.catenary.min_radius_of_curvature()
    }
    /// Horizontal tension for a weight per length (N/m), N.
    fn horizontal_tension_n(&self, weight_per_length_n_per_m: f64) -> f64 {
        self.catenary.horizontal_tension(weight_per_length_n_per_m)
    }
    /// Tensions at the left and right supports, N.
    fn support_tensions_n(&self, weight_per_length_n_per_m: f64) -> (f64, f64) {
        self.catenary.support_tensions(weight_per_length_n_per_m)
    }
    /// Height y(x) at each x, m.
    fn y<'py>(
        &self,
        py: Python<'py>,
        x_m: PyReadonlyArray1<'py, f64>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let x = finite_x("x_m", &x_m)?;
        Ok(array(
            py,
            x.iter().map(|&x| self.catenary.height(x)).collect(),
        ))
    }
    /// Slope angle at each x, deg.
    fn slope_deg<'py>(
        &self,
        py: Python<'py>,
        x_m: PyReadonlyArray1<'py, f64>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let x = finite_x("x_m", &x_m)?;
        Ok(array(
            py,
            x.iter()
                .map(|&x| self.catenary.slope_angle(x).to_degrees())
                .collect(),
        ))
    }
    /// Radius of curvature at each x, m.
    fn radius_of_curvature_m<'py>(
        &self,
        py: Python<'py>,
        x_m: PyReadonlyArray1<'py, f64>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let x = finite_x("x_m", &x_m)?;
        Ok(array(
            py,
            x.iter()
                .map(|&x| self.catenary.radius_of_curvature(x))
                .collect(),
        ))
    }
    /// Arc length from the left support to each x, m.
    fn arc_length_m<'py>(
        &self,
        py: Python<'py>,
        x_m: PyReadonlyArray1<'py, f64>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let x = finite_x("x_m", &x_m)?;
        Ok(array(
            py,
            x.iter().map(|&x| self.catenary.arc_length_to(x)).collect(),
        ))
    }
    /// Tension at each x for a weight per length (N/m), N.
    fn tension_n<'py>(
        &self,
        py: Python<'py>,
        x_m: PyReadonlyArray1<'py, f64>,
        weight_per_length_n_per_m: f64,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let x = finite_x("x_m", &x_m)?;
        Ok(array(
            py,
            x.iter()
                .map(|&x| self.catenary.tension(x, weight_per_length_n_per_m))
                .collect(),
        ))
    }
    fn __reduce__<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let f = py.import("cableride._core")?.getattr("catenary")?;
        let args = (self.recipe.0, self.recipe.1.clone()).into_pyobject(py)?;
        Ok((f, args))
    }
}

fn overrides(values: &HashMap<String, f64>) -> PyResult<CaseOverrides> {
    let mut o = CaseOverrides::default();
    for (name, &v) in values {
        let slot = match name.as_str() {
            "span" => &mut o.span,
            "sag" => &mut o.sag,
            "radius" => &mut o.radius,
            "area" => &mut o.area,
            "second_moment_of_area" => &mut o.second_moment_of_area,
            "youngs_modulus" => &mut o.youngs_modulus,
            "mass_density" => &mut o.mass_density,
            "weight_density" => &mut o.weight_density,
            "mass_per_length" => &mut o.mass_per_length,
            "axial_stiffness" => &mut o.axial_stiffness,
            "damping_ratio" => &mut o.damping_ratio,
            "load_mass" => &mut o.load_mass,
            "speed" => &mut o.speed,
            "start_x" => &mut o.start_x,
            "distance" => &mut o.distance,
            "gravity" => &mut o.gravity,
            other => {
                return Err(PyValueError::new_err(format!(
                    "unknown case parameter {other}; the parameters are span, sag, radius, area, \
                     second_moment_of_area, youngs_modulus, mass_density, weight_density, \
                     mass_per_length, axial_stiffness, damping_ratio, load_mass, speed, start_x, \
                     distance, gravity"
                )));
            }
        };
        *slot = Some(v);
    }
    Ok(o)
}

/// Response options: the library's defaults with the given ones replaced.
fn response_options(
    step_m: Option<f64>,
    modes: Option<usize>,
    points: Option<usize>,
    moving_mass: Option<bool>,
    continuous: Option<bool>,
    segments: Option<usize>,
) -> ResponseOptions {
    let mut options = ResponseOptions::default();
    if let Some(s) = step_m {
        options.step = s;
    }
    if let Some(m) = modes {
        options.modes = m;
    }
    if let Some(p) = points {
        options.points = p;
    }
    if let Some(m) = moving_mass {
        options.moving_mass = m;
    }
    if let Some(c) = continuous {
        options.continuous = c;
    }
    if let Some(n) = segments {
        options.lumped.segments = n;
    }
    options
}

fn model_named(model: &str) -> PyResult<ResponseModel> {
    ResponseModel::from_name(model).ok_or_else(|| {
        let names: Vec<&str> = ResponseModel::ALL.iter().map(|m| m.name()).collect();
        PyValueError::new_err(format!(
            "model = {model} is not a cable model; the models are {}",
            names.join(", ")
        ))
    })
}

/// Two cable models on one case compared on a common grid of load positions (the CLI's
/// `cable compare`): RMSE, its normalisations, the peaks and both deflections on the grid.
#[pyfunction]
#[pyo3(signature = (reference, other, preset, parameters, grid_points = 2001, step_m = None,
                    modes = None, points = None, moving_mass = None, continuous = None,
                    segments = None))]
#[allow(clippy::too_many_arguments)] // keyword arguments of one Python function
fn cable_compare<'py>(
    py: Python<'py>,
    reference: &str,
    other: &str,
    preset: &str,
    parameters: HashMap<String, f64>,
    grid_points: usize,
    step_m: Option<f64>,
    modes: Option<usize>,
    points: Option<usize>,
    moving_mass: Option<bool>,
    continuous: Option<bool>,
    segments: Option<usize>,
) -> PyResult<Bound<'py, PyDict>> {
    let (reference, other) = (model_named(reference)?, model_named(other)?);
    let case = Case::from_preset(preset, &overrides(&parameters)?).map_err(value_error)?;
    let options = response_options(step_m, modes, points, moving_mass, continuous, segments);
    let run = py
        .detach(|| compare_models(&case, reference, other, &options, grid_points))
        .map_err(value_error)?;
    let (r, c) = (run.row, run.comparison);
    let d = PyDict::new(py);
    d.set_item("reference_model", reference.name())?;
    d.set_item("other_model", other.name())?;
    d.set_item("span_m", r.span)?;
    d.set_item("speed_m_per_s", r.speed)?;
    d.set_item("grid_start_x_m", r.grid_start_x)?;
    d.set_item("grid_end_x_m", r.grid_end_x)?;
    d.set_item("rmse_m", r.rmse)?;
    d.set_item(
        "rmse_over_span_percent_as_published",
        r.rmse_over_span_percent_as_published,
    )?;
    d.set_item("rmse_over_reference_peak", r.rmse_over_reference_peak)?;
    d.set_item("reference_peak_m", r.reference_peak)?;
    d.set_item("other_peak_m", r.other_peak)?;
    d.set_item("load_x_m", array(py, c.load_x))?;
    d.set_item(
        "reference_deflection_down_m",
        array(py, c.reference_deflection_down),
    )?;
    d.set_item(
        "other_deflection_down_m",
        array(py, c.other_deflection_down),
    )?;
    Ok(d)
}

/// The moving-load response of one cable model (`two-spring`, `two-spring-corrected`, `beam`,
/// `beam-as-published`, `string`, `lumped-mass`) on a preset case with parameter overrides.
#[pyfunction]
#[pyo3(signature = (model, preset, parameters, step_m = None, modes = None, points = None,
                    moving_mass = None, continuous = None, segments = None))]
#[allow(clippy::too_many_arguments)] // keyword arguments of one Python function
fn cable_response<'py>(
    py: Python<'py>,
    model: &str,
    preset: &str,
    parameters: HashMap<String, f64>,
    step_m: Option<f64>,
    modes: Option<usize>,
    points: Option<usize>,
    moving_mass: Option<bool>,
    continuous: Option<bool>,
    segments: Option<usize>,
) -> PyResult<Bound<'py, PyDict>> {
    let which = model_named(model)?;
    let case = Case::from_preset(preset, &overrides(&parameters)?).map_err(value_error)?;
    let options = response_options(step_m, modes, points, moving_mass, continuous, segments);
    let r = py
        .detach(|| respond(which, &case, &options))
        .map_err(value_error)?;
    let d = PyDict::new(py);
    d.set_item("model", r.model.name())?;
    d.set_item("time_s", array(py, r.trajectory.time.clone()))?;
    d.set_item("load_x_m", array(py, r.trajectory.load_x.clone()))?;
    d.set_item(
        "deflection_down_m",
        array(py, r.trajectory.deflection_down.clone()),
    )?;
    d.set_item(
        "max_deflection_under_load_m",
        r.trajectory.max_deflection_down(),
    )?;
    d.set_item("residual_amplitude_m", r.residual_amplitude)?;
    d.set_item("fundamental_frequency_hz", r.fundamental_frequency_hz())?;
    d.set_item("span_m", case.conductor.span)?;
    d.set_item("speed_m_per_s", case.load.speed)?;
    Ok(d)
}

/// The elastic catenary under the robot's weight at `load_position` (x/L): the exact static
/// deflection under the load, tensions, Irvine's λ² and the linear theory's deflection (the
/// CLI's `cable static`); with `profile_points`, the deflection at evenly spaced x/L.
#[pyfunction]
#[pyo3(signature = (preset, parameters, load_position = 0.5, profile_points = None))]
fn cable_static<'py>(
    py: Python<'py>,
    preset: &str,
    parameters: HashMap<String, f64>,
    load_position: f64,
    profile_points: Option<usize>,
) -> PyResult<Bound<'py, PyDict>> {
    if !(load_position.is_finite() && (0.0..=1.0).contains(&load_position)) {
        return Err(PyValueError::new_err(format!(
            "load_position = {load_position} is outside [0, 1] (fraction of the span, x/L)"
        )));
    }
    let case = Case::from_preset(preset, &overrides(&parameters)?).map_err(value_error)?;
    let elastic = case.elastic_catenary().map_err(value_error)?;
    let irvine = IrvineCable::from_elastic(&elastic);
    let force = case.load.weight();
    let span = case.conductor.span;
    let (deflection, loaded) = elastic
        .point_load_deflection(load_position * span, force)
        .map_err(value_error)?;
    let check = irvine
        .check_point_load(
            &elastic,
            load_position * span,
            force,
            LINEAR_THEORY_TOLERANCE,
        )
        .map_err(value_error)?;
    let (t_left, t_right) = loaded.support_tensions();
    let d = PyDict::new(py);
    d.set_item("deflection_under_load_m", deflection)?;
    d.set_item("horizontal_tension_n", loaded.horizontal_tension())?;
    d.set_item(
        "unloaded_horizontal_tension_n",
        elastic.horizontal_tension(),
    )?;
    d.set_item("unstretched_length_m", elastic.unstretched_length())?;
    d.set_item("support_tension_left_n", t_left)?;
    d.set_item("support_tension_right_n", t_right)?;
    d.set_item("irvine_lambda_squared", irvine.lambda_squared())?;
    d.set_item("linear_deflection_m", check.linear_deflection)?;
    d.set_item("linear_relative_error", check.relative_error)?;
    d.set_item("load_mass_kg", case.load.mass)?;
    d.set_item("span_m", span)?;
    if let Some(points) = profile_points {
        if !(2..=100_000).contains(&points) {
            return Err(PyValueError::new_err(format!(
                "profile_points = {points} is outside [2, 100000]"
            )));
        }
        let xs: Vec<f64> = (0..points)
            .map(|k| k as f64 / (points - 1) as f64)
            .collect();
        let mut deflections = Vec::with_capacity(points);
        let mut linear = Vec::with_capacity(points);
        for &x in &xs {
            let (dk, _) = elastic
                .point_load_deflection(x * span, force)
                .map_err(value_error)?;
            deflections.push(dk);
            linear.push(irvine.point_load(x * span, force).deflection_down);
        }
        d.set_item("profile_x_over_span", array(py, xs))?;
        d.set_item("profile_deflection_m", array(py, deflections))?;
        d.set_item("profile_linear_deflection_m", array(py, linear))?;
    }
    Ok(d)
}

/// Irvine's λ² and the first `count` in-plane symmetric, antisymmetric and out-of-plane
/// natural frequencies of the unloaded cable, Hz (the CLI's `cable modes`).
#[pyfunction]
#[pyo3(signature = (preset, parameters, count = 3))]
fn cable_modes<'py>(
    py: Python<'py>,
    preset: &str,
    parameters: HashMap<String, f64>,
    count: usize,
) -> PyResult<Bound<'py, PyDict>> {
    if !(1..=100).contains(&count) {
        return Err(PyValueError::new_err(format!(
            "count = {count} is outside [1, 100]"
        )));
    }
    let case = Case::from_preset(preset, &overrides(&parameters)?).map_err(value_error)?;
    let elastic = case.elastic_catenary().map_err(value_error)?;
    let irvine = IrvineCable::from_elastic(&elastic);
    let d = PyDict::new(py);
    d.set_item("irvine_lambda_squared", irvine.lambda_squared())?;
    d.set_item(
        "in_plane_symmetric_hz",
        array(py, irvine.in_plane_symmetric_hz(count)),
    )?;
    d.set_item(
        "in_plane_antisymmetric_hz",
        array(py, irvine.in_plane_antisymmetric_hz(count)),
    )?;
    d.set_item("out_of_plane_hz", array(py, irvine.out_of_plane_hz(count)))?;
    d.set_item("horizontal_tension_n", elastic.horizontal_tension())?;
    d.set_item("wave_speed_m_per_s", irvine.wave_speed())?;
    d.set_item("sag_within_range", irvine.sag_within_range())?;
    Ok(d)
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyCatenary>()?;
    m.add_function(wrap_pyfunction!(cable_static, m)?)?;
    m.add_function(wrap_pyfunction!(cable_compare, m)?)?;
    m.add_function(wrap_pyfunction!(cable_modes, m)?)?;
    m.add_function(wrap_pyfunction!(catenary, m)?)?;
    m.add_function(wrap_pyfunction!(cable_response, m)?)?;
    Ok(())
}
