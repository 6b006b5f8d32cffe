//! Input shaping: shapers, residual vibration and sensitivity over numpy frequency arrays,
//! SI design, recommend, exact command shaping and the streaming filter.

use crate::{array, slice, value_error};
use cableride_shaping::analysis::sensitivity_curve;
use cableride_shaping::{
    AccelerationStep, Command, Impulse, Mode, Shaper, ShaperKind, StreamingShaper, recommend,
};
use numpy::{PyArray1, PyReadonlyArray1};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyTuple};

/// Two numpy arrays (frequencies and values of a curve).
type ArrayPair<'py> = (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>);

/// How a shaper was made: enough to make it again (pickling re-designs it, bit for bit).
#[derive(Debug, Clone)]
enum Recipe {
    Standard {
        kind: ShaperKind,
        frequency_hz: f64,
        damping: f64,
        vtol: f64,
    },
    Si {
        low_hz: f64,
        high_hz: f64,
        damping: f64,
        vtol: f64,
    },
    Custom {
        times_s: Vec<f64>,
        amplitudes: Vec<f64>,
    },
}

/// An input shaper: impulse times (s) and amplitudes.
#[pyclass(module = "cableride._core", name = "Shaper", frozen)]
pub struct PyShaper {
    shaper: Shaper,
    recipe: Recipe,
}

fn check_vtol(vtol: f64) -> PyResult<()> {
    if vtol.is_finite() && vtol > 0.0 && vtol < 1.0 {
        Ok(())
    } else {
        Err(PyValueError::new_err(format!(
            "vtol = {vtol} is outside (0, 1)"
        )))
    }
}

fn build(recipe: &Recipe) -> PyResult<Shaper> {
    match recipe {
        Recipe::Standard {
            kind,
            frequency_hz,
            damping,
            vtol,
        } => {
            check_vtol(*vtol)?;
            let mode = Mode::new(*frequency_hz, *damping).map_err(value_error)?;
            Shaper::design(*kind, mode, *vtol).map_err(value_error)
        }
        Recipe::Si {
            low_hz,
            high_hz,
            damping,
            vtol,
        } => {
            check_vtol(*vtol)?;
            Shaper::si(*low_hz, *high_hz, *damping, *vtol).map_err(value_error)
        }
        Recipe::Custom {
            times_s,
            amplitudes,
        } => {
            if times_s.len() != amplitudes.len() {
                return Err(PyValueError::new_err(format!(
                    "times_s has {} values and amplitudes {}: they must have the same length",
                    times_s.len(),
                    amplitudes.len()
                )));
            }
            let impulses = times_s
                .iter()
                .zip(amplitudes)
                .map(|(&time_s, &amplitude)| Impulse { time_s, amplitude })
                .collect();
            Shaper::from_impulses(impulses).map_err(value_error)
        }
    }
}

fn make(recipe: Recipe) -> PyResult<PyShaper> {
    Ok(PyShaper {
        shaper: build(&recipe)?,
        recipe,
    })
}

/// A standard shaper (`zv`, `zvd`, …, `ei`, `umzv`) for a mode; `si` is [`design_si`].
#[pyfunction]
#[pyo3(signature = (kind, frequency_hz, damping = 0.0, vtol = cableride_shaping::DEFAULT_VTOL))]
fn design_shaper(kind: &str, frequency_hz: f64, damping: f64, vtol: f64) -> PyResult<PyShaper> {
    let kind: ShaperKind = kind.parse().map_err(value_error)?;
    make(Recipe::Standard {
        kind,
        frequency_hz,
        damping,
        vtol,
    })
}

/// The specified-insensitivity shaper for the band [low_hz, high_hz].
#[pyfunction]
#[pyo3(signature = (low_hz, high_hz, damping = 0.0, vtol = cableride_shaping::DEFAULT_VTOL))]
fn design_si(low_hz: f64, high_hz: f64, damping: f64, vtol: f64) -> PyResult<PyShaper> {
    make(Recipe::Si {
        low_hz,
        high_hz,
        damping,
        vtol,
    })
}

/// A shaper from its impulses (times from 0 s, sorted; amplitudes summing to 1).
#[pyfunction]
fn shaper_from_impulses(
    times_s: PyReadonlyArray1<'_, f64>,
    amplitudes: PyReadonlyArray1<'_, f64>,
) -> PyResult<PyShaper> {
    make(Recipe::Custom {
        times_s: slice("times_s", &times_s)?.to_vec(),
        amplitudes: slice("amplitudes", &amplitudes)?.to_vec(),
    })
}

/// Rebuilds a pickled shaper from its recipe.
#[pyfunction]
fn _shaper_from_state(state: &Bound<'_, PyTuple>) -> PyResult<PyShaper> {
    let tag: String = state.get_item(0)?.extract()?;
    let recipe = match tag.as_str() {
        "standard" => {
            let name: String = state.get_item(1)?.extract()?;
            Recipe::Standard {
                kind: name.parse().map_err(value_error)?,
                frequency_hz: state.get_item(2)?.extract()?,
                damping: state.get_item(3)?.extract()?,
                vtol: state.get_item(4)?.extract()?,
            }
        }
        "si" => Recipe::Si {
            low_hz: state.get_item(1)?.extract()?,
            high_hz: state.get_item(2)?.extract()?,
            damping: state.get_item(3)?.extract()?,
            vtol: state.get_item(4)?.extract()?,
        },
        "custom" => Recipe::Custom {
            times_s: state.get_item(1)?.extract()?,
            amplitudes: state.get_item(2)?.extract()?,
        },
        other => {
            return Err(PyValueError::new_err(format!(
                "unknown shaper state tag {other:?}"
            )));
        }
    };
    make(recipe)
}

/// V at each frequency of `frequency_hz` for modes of damping `damping`; the first bad
/// frequency is an error naming its index.
fn residuals(shaper: &Shaper, frequency_hz: &[f64], damping: f64) -> PyResult<Vec<f64>> {
    Mode::new(1.0, damping).map_err(value_error)?;
    frequency_hz
        .iter()
        .enumerate()
        .map(|(i, &f)| {
            Mode::new(f, damping)
                .map(|m| shaper.residual_vibration(m))
                .map_err(|e| value_error(format!("frequency_hz[{i}]: {e}")))
        })
        .collect()
}

#[pymethods]
impl PyShaper {
    /// Impulse times, s.
    #[getter]
    fn times_s<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        array(
            py,
            self.shaper.impulses().iter().map(|i| i.time_s).collect(),
        )
    }

    /// Impulse amplitudes (sum 1).
    #[getter]
    fn amplitudes<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        array(
            py,
            self.shaper.impulses().iter().map(|i| i.amplitude).collect(),
        )
    }

    /// Time of the last impulse (the delay the shaper adds), s.
    #[getter]
    fn duration_s(&self) -> f64 {
        self.shaper.duration()
    }

    /// `Shaper(kind='zv', frequency_hz=0.4747, damping=0, impulses=2, duration_s=1.053)`.
    fn __repr__(&self) -> String {
        let design = match &self.recipe {
            Recipe::Standard {
                frequency_hz,
                damping,
                ..
            } => format!("frequency_hz={frequency_hz}, damping={damping}, "),
            Recipe::Si {
                low_hz,
                high_hz,
                damping,
                ..
            } => format!("band_hz=({low_hz}, {high_hz}), damping={damping}, "),
            Recipe::Custom { .. } => String::new(),
        };
        format!(
            "Shaper(kind='{}', {design}impulses={}, duration_s={})",
            self.kind(),
            self.shaper.impulses().len(),
            self.shaper.duration()
        )
    }

    /// The kind's short name (`zv`, …, `si`, `custom`).
    #[getter]
    fn kind(&self) -> &'static str {
        match &self.recipe {
            Recipe::Standard { kind, .. } => kind.name(),
            Recipe::Si { .. } => "si",
            Recipe::Custom { .. } => "custom",
        }
    }

    /// Design frequency, Hz (SI: the band's geometric centre; custom: NaN).
    #[getter]
    fn frequency_hz(&self) -> f64 {
        match &self.recipe {
            Recipe::Standard { frequency_hz, .. } => *frequency_hz,
            Recipe::Si {
                low_hz, high_hz, ..
            } => (low_hz * high_hz).sqrt(),
            Recipe::Custom { .. } => f64::NAN,
        }
    }

    /// Damping ratio it was designed for (custom: 0).
    #[getter]
    fn damping(&self) -> f64 {
        match &self.recipe {
            Recipe::Standard { damping, .. } | Recipe::Si { damping, .. } => *damping,
            Recipe::Custom { .. } => 0.0,
        }
    }

    /// Residual vibration V at each frequency (Hz) for modes of damping `damping`.
    #[pyo3(signature = (frequency_hz, damping = 0.0))]
    fn residual_vibration<'py>(
        &self,
        py: Python<'py>,
        frequency_hz: PyReadonlyArray1<'py, f64>,
        damping: f64,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let f = slice("frequency_hz", &frequency_hz)?;
        Ok(array(py, residuals(&self.shaper, f, damping)?))
    }

    /// The sensitivity curve from `from_hz` to `to_hz` on `points` evenly spaced frequencies
    /// (the CLI's `shaper --sensitivity`): (frequency_hz, residual_vibration).
    #[pyo3(signature = (from_hz, to_hz, points = 401, damping = 0.0))]
    fn sensitivity_curve<'py>(
        &self,
        py: Python<'py>,
        from_hz: f64,
        to_hz: f64,
        points: usize,
        damping: f64,
    ) -> PyResult<ArrayPair<'py>> {
        let c = sensitivity_curve(&self.shaper, damping, from_hz, to_hz, points)
            .map_err(value_error)?;
        Ok((array(py, c.frequency_hz), array(py, c.residual_vibration)))
    }

    /// A sampled signal shaped by this shaper (sample time `sample_time_s`; the signal is
    /// taken as constant at its first sample before it starts); same length as the input.
    fn shape_samples<'py>(
        &self,
        py: Python<'py>,
        sample_time_s: f64,
        samples: PyReadonlyArray1<'py, f64>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let x = slice("samples", &samples)?;
        if let Some(i) = x.iter().position(|v| !v.is_finite()) {
            return Err(PyValueError::new_err(format!(
                "samples[{i}] = {} is not finite",
                x[i]
            )));
        }
        let y = cableride_shaping::shape_samples(&self.shaper, sample_time_s, x)
            .map_err(value_error)?;
        Ok(array(py, y))
    }

    fn __reduce__<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let restore = py
            .import("cableride._core")?
            .getattr("_shaper_from_state")?;
        let state = match &self.recipe {
            Recipe::Standard {
                kind,
                frequency_hz,
                damping,
                vtol,
            } => ("standard", kind.name(), *frequency_hz, *damping, *vtol).into_pyobject(py)?,
            Recipe::Si {
                low_hz,
                high_hz,
                damping,
                vtol,
            } => ("si", *low_hz, *high_hz, *damping, *vtol).into_pyobject(py)?,
            Recipe::Custom {
                times_s,
                amplitudes,
            } => ("custom", times_s.clone(), amplitudes.clone()).into_pyobject(py)?,
        };
        Ok((restore, PyTuple::new(py, [state])?))
    }
}

/// Every shaper ranked for the band (shortest first among those meeting V_tol): a list of
/// dicts with kind, meets_tolerance, design_frequency_hz, duration_s,
/// max_residual_vibration, negative_impulses and the shaper.
#[pyfunction]
#[pyo3(signature = (low_hz, high_hz, damping = 0.0, vtol = cableride_shaping::DEFAULT_VTOL))]
fn recommend_shapers(
    py: Python<'_>,
    low_hz: f64,
    high_hz: f64,
    damping: f64,
    vtol: f64,
) -> PyResult<Bound<'_, PyList>> {
    let ranking = recommend(low_hz, high_hz, damping, vtol).map_err(value_error)?;
    let out = PyList::empty(py);
    for (rank, c) in ranking.into_iter().enumerate() {
        let d = PyDict::new(py);
        d.set_item("rank", rank + 1)?;
        d.set_item("kind", c.kind.to_string())?;
        d.set_item("meets_tolerance", c.meets_tolerance)?;
        d.set_item("design_frequency_hz", c.design_frequency_hz)?;
        d.set_item("duration_s", c.duration_s)?;
        d.set_item("max_residual_vibration", c.max_residual_vibration)?;
        d.set_item(
            "negative_impulses",
            c.shaper.impulses().iter().any(|i| i.amplitude < 0.0),
        )?;
        // The candidate's shaper, kept as its impulses (it re-builds exactly from them).
        let recipe = Recipe::Custom {
            times_s: c.shaper.impulses().iter().map(|i| i.time_s).collect(),
            amplitudes: c.shaper.impulses().iter().map(|i| i.amplitude).collect(),
        };
        d.set_item(
            "shaper",
            PyShaper {
                shaper: c.shaper,
                recipe,
            },
        )?;
        out.append(d)?;
    }
    Ok(out)
}

/// A piecewise-constant acceleration command (exact step list).
#[pyclass(module = "cableride._core", name = "Command", frozen)]
pub struct PyCommand {
    pub(crate) command: Command,
}

fn eval<'py>(
    py: Python<'py>,
    t: &PyReadonlyArray1<'py, f64>,
    f: impl Fn(f64) -> f64,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let t = slice("time_s", t)?;
    if let Some(i) = t.iter().position(|v| !v.is_finite()) {
        return Err(PyValueError::new_err(format!(
            "time_s[{i}] = {} is not finite",
            t[i]
        )));
    }
    Ok(array(py, t.iter().map(|&x| f(x)).collect()))
}

#[pymethods]
impl PyCommand {
    /// Times of the acceleration jumps, s.
    #[getter]
    fn step_times_s<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        array(py, self.command.steps().iter().map(|s| s.time_s).collect())
    }

    /// Jumps of the acceleration, m/s².
    #[getter]
    fn step_accelerations_m_per_s2<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        array(
            py,
            self.command
                .steps()
                .iter()
                .map(|s| s.delta_acceleration)
                .collect(),
        )
    }

    /// Time of the last step, s.
    #[getter]
    fn end_time_s(&self) -> f64 {
        self.command.end_time()
    }

    /// `Command(steps=4, end_time_s=11.3)`.
    fn __repr__(&self) -> String {
        format!(
            "Command(steps={}, end_time_s={})",
            self.command.steps().len(),
            self.command.end_time()
        )
    }

    /// Acceleration at each time, m/s².
    fn acceleration<'py>(
        &self,
        py: Python<'py>,
        time_s: PyReadonlyArray1<'py, f64>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        eval(py, &time_s, |t| self.command.acceleration(t))
    }

    /// Velocity at each time, m/s.
    fn velocity<'py>(
        &self,
        py: Python<'py>,
        time_s: PyReadonlyArray1<'py, f64>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        eval(py, &time_s, |t| self.command.velocity(t))
    }

    /// Position at each time, m.
    fn position<'py>(
        &self,
        py: Python<'py>,
        time_s: PyReadonlyArray1<'py, f64>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        eval(py, &time_s, |t| self.command.position(t))
    }

    /// This command convolved with `shaper` (exact: steps times impulses).
    fn shaped(&self, shaper: &PyShaper) -> PyCommand {
        PyCommand {
            command: self.command.shaped(&shaper.shaper),
        }
    }

    fn __reduce__<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let restore = py
            .import("cableride._core")?
            .getattr("command_from_steps")?;
        let times: Vec<f64> = self.command.steps().iter().map(|s| s.time_s).collect();
        let deltas: Vec<f64> = self
            .command
            .steps()
            .iter()
            .map(|s| s.delta_acceleration)
            .collect();
        let np = py.import("numpy")?;
        let args = (
            np.call_method1("array", (times,))?,
            np.call_method1("array", (deltas,))?,
        );
        Ok((restore, args.into_pyobject(py)?))
    }
}

/// The bang-coast-bang (trapezoidal velocity) move of `distance_m` from rest to rest.
#[pyfunction]
fn bang_coast_bang(
    distance_m: f64,
    max_velocity_m_per_s: f64,
    max_acceleration_m_per_s2: f64,
) -> PyResult<PyCommand> {
    Ok(PyCommand {
        command: Command::bang_coast_bang(
            distance_m,
            max_velocity_m_per_s,
            max_acceleration_m_per_s2,
        )
        .map_err(value_error)?,
    })
}

/// A command from its acceleration jumps (times, s; jumps, m/s²).
#[pyfunction]
fn command_from_steps(
    step_times_s: PyReadonlyArray1<'_, f64>,
    step_accelerations_m_per_s2: PyReadonlyArray1<'_, f64>,
) -> PyResult<PyCommand> {
    let t = slice("step_times_s", &step_times_s)?;
    let a = slice("step_accelerations_m_per_s2", &step_accelerations_m_per_s2)?;
    if t.len() != a.len() {
        return Err(PyValueError::new_err(format!(
            "step_times_s has {} values and step_accelerations_m_per_s2 {}: they must have the same length",
            t.len(),
            a.len()
        )));
    }
    let steps = t
        .iter()
        .zip(a)
        .map(|(&time_s, &delta_acceleration)| AccelerationStep {
            time_s,
            delta_acceleration,
        })
        .collect();
    Ok(PyCommand {
        command: Command::from_steps(steps).map_err(value_error)?,
    })
}

/// A streaming shaper: feed blocks of samples, get shaped blocks (state kept between calls).
#[pyclass(module = "cableride._core")]
pub struct StreamingFilter {
    filter: StreamingShaper,
}

#[pymethods]
impl StreamingFilter {
    #[new]
    #[pyo3(signature = (shaper, sample_time_s, initial_value = 0.0))]
    fn new(shaper: &PyShaper, sample_time_s: f64, initial_value: f64) -> PyResult<Self> {
        Ok(Self {
            filter: StreamingShaper::new(&shaper.shaper, sample_time_s, initial_value)
                .map_err(value_error)?,
        })
    }

    /// Shapes one block of samples.
    fn process<'py>(
        &mut self,
        py: Python<'py>,
        samples: PyReadonlyArray1<'py, f64>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let x = slice("samples", &samples)?;
        if let Some(i) = x.iter().position(|v| !v.is_finite()) {
            return Err(PyValueError::new_err(format!(
                "samples[{i}] = {} is not finite",
                x[i]
            )));
        }
        let mut y = vec![0.0; x.len()];
        self.filter.process_block(x, &mut y);
        Ok(array(py, y))
    }

    /// Forgets the history: the input is taken as constant at `value` before the next sample.
    #[pyo3(signature = (value = 0.0))]
    fn reset(&mut self, value: f64) -> PyResult<()> {
        if !value.is_finite() {
            return Err(PyValueError::new_err(format!(
                "value = {value} is not finite"
            )));
        }
        self.filter.reset(value);
        Ok(())
    }

    /// Number of taps (impulses on the sample grid).
    #[getter]
    fn tap_count(&self) -> usize {
        self.filter.tap_count()
    }
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyShaper>()?;
    m.add_class::<PyCommand>()?;
    m.add_class::<StreamingFilter>()?;
    m.add_function(wrap_pyfunction!(design_shaper, m)?)?;
    m.add_function(wrap_pyfunction!(design_si, m)?)?;
    m.add_function(wrap_pyfunction!(shaper_from_impulses, m)?)?;
    m.add_function(wrap_pyfunction!(_shaper_from_state, m)?)?;
    m.add_function(wrap_pyfunction!(recommend_shapers, m)?)?;
    m.add_function(wrap_pyfunction!(bang_coast_bang, m)?)?;
    m.add_function(wrap_pyfunction!(command_from_steps, m)?)?;
    Ok(())
}
