//! Identification of the rocking mode from a measured record (numpy time and signal arrays).

use crate::{array, slice, value_error};
use cableride::identify::{self, IdentifyOptions, ModeCount, Sensor, WindowChoice, select_window};
use numpy::PyReadonlyArray1;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

/// Frequency, damping and their 95 % intervals from a free decay (matrix pencil +
/// Levenberg–Marquardt; the CLI's `identify --method fit` with an angle or rate column).
#[pyfunction]
#[pyo3(signature = (time_s, signal, from_s = None, to_s = None, sensor = "angle", modes = 1,
                    angle_unit_rad = std::f64::consts::PI / 180.0))]
#[allow(clippy::too_many_arguments)] // keyword arguments of one Python function
fn identify_fit<'py>(
    py: Python<'py>,
    time_s: PyReadonlyArray1<'py, f64>,
    signal: PyReadonlyArray1<'py, f64>,
    from_s: Option<f64>,
    to_s: Option<f64>,
    sensor: &str,
    modes: usize,
    angle_unit_rad: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let t = slice("time_s", &time_s)?;
    let y = slice("signal", &signal)?;
    let sensor = match sensor {
        "angle" => Sensor::Angle,
        "rate" => Sensor::Rate,
        other => {
            return Err(PyValueError::new_err(format!(
                "sensor = {other} is not a sensor; expected angle or rate"
            )));
        }
    };
    let options = IdentifyOptions {
        sensor,
        angle_unit_rad,
        modes: if modes == 0 {
            ModeCount::Auto
        } else {
            ModeCount::Fixed(modes)
        },
    };
    let id = py
        .detach(|| {
            let window = select_window(t, y, &WindowChoice::Between { from_s, to_s })?;
            identify::identify(t, y, window.window_s, &options)
        })
        .map_err(value_error)?;
    let d = PyDict::new(py);
    let list = PyList::empty(py);
    for m in &id.modes {
        let md = PyDict::new(py);
        md.set_item("frequency_hz", m.frequency_hz)?;
        md.set_item("frequency_hz_std", m.frequency_hz_std)?;
        md.set_item("frequency_hz_ci95", m.frequency_hz_ci95.to_vec())?;
        md.set_item("frequency_hz_crb", m.frequency_hz_crb)?;
        md.set_item("damping_ratio", m.damping_ratio)?;
        md.set_item("damping_ratio_std", m.damping_ratio_std)?;
        md.set_item("damping_ratio_ci95", m.damping_ratio_ci95.to_vec())?;
        md.set_item("damping_ratio_crb", m.damping_ratio_crb)?;
        md.set_item("amplitude", m.amplitude)?;
        md.set_item("amplitude_std", m.amplitude_std)?;
        md.set_item("phase_rad", m.phase_rad)?;
        list.append(md)?;
    }
    d.set_item("modes", list)?;
    d.set_item("offset", id.offset)?;
    d.set_item("drift", id.drift)?;
    d.set_item("rms_residual", id.rms_residual)?;
    d.set_item("noise_std", id.noise_std)?;
    d.set_item("window_s", id.window_s.to_vec())?;
    d.set_item("samples", id.samples)?;
    d.set_item("iterations", id.iterations)?;
    d.set_item("reliable", id.reliable())?;
    d.set_item(
        "warnings",
        id.warnings
            .iter()
            .map(ToString::to_string)
            .collect::<Vec<_>>(),
    )?;
    d.set_item("fitted", array(py, id.fitted))?;
    Ok(d)
}

/// The Welch-spectrum peak of a record (the CLI's `identify --method spectrum`): frequency,
/// bin width, half-power bandwidth and damping (None when the peak is narrower than 4 bins).
#[pyfunction]
#[pyo3(signature = (time_s, signal, from_s = None, to_s = None, segment_s = None))]
fn identify_spectrum<'py>(
    py: Python<'py>,
    time_s: PyReadonlyArray1<'py, f64>,
    signal: PyReadonlyArray1<'py, f64>,
    from_s: Option<f64>,
    to_s: Option<f64>,
    segment_s: Option<f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let time = slice("time_s", &time_s)?;
    let values = slice("signal", &signal)?;
    let window = select_window(time, values, &WindowChoice::Between { from_s, to_s })
        .map_err(value_error)?;
    let [from, to] = window.window_s;
    let idx: Vec<usize> = (0..time.len())
        .filter(|&i| time[i] >= from && time[i] <= to)
        .collect();
    if idx.len() < identify::MIN_SAMPLES {
        return Err(PyValueError::new_err(format!(
            "from_s/to_s: window [{from}, {to}] s holds {} samples, fewer than {}",
            idx.len(),
            identify::MIN_SAMPLES
        )));
    }
    let t: Vec<f64> = idx.iter().map(|&i| time[i]).collect();
    let y: Vec<f64> = idx.iter().map(|&i| values[i]).collect();
    let fs = (t.len() - 1) as f64 / (t[t.len() - 1] - t[0]);
    // The CLI's rule: the segment in samples, rounded down to a power of two from 8 on.
    let seg_samples = match segment_s {
        Some(s) if s.is_finite() && s > 0.0 => (s * fs) as usize,
        Some(s) => {
            return Err(PyValueError::new_err(format!(
                "segment_s = {s} s is outside (0, ∞)"
            )));
        }
        None => t.len() / 2,
    };
    let seg = if seg_samples >= 8 {
        1usize << seg_samples.ilog2()
    } else {
        seg_samples
    };
    let (psd, est) = py
        .detach(|| {
            let psd = identify::welch_psd(&y, fs, seg)?;
            let est = identify::spectrum_peak(&psd, 0.5 * psd.bin_width_hz)?;
            Ok::<_, cableride::Error>((psd, est))
        })
        .map_err(value_error)?;
    let d = PyDict::new(py);
    d.set_item("frequency_hz", est.frequency_hz)?;
    d.set_item("bin_width_hz", est.bin_width_hz)?;
    d.set_item("half_power_bandwidth_hz", est.half_power_bandwidth_hz)?;
    d.set_item("damping_ratio", est.damping_ratio)?;
    d.set_item("segments", psd.segments)?;
    d.set_item("window_s", vec![from, to])?;
    d.set_item("psd_frequency_hz", array(py, psd.frequency_hz))?;
    d.set_item("psd_density", array(py, psd.density))?;
    Ok(d)
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(identify_fit, m)?)?;
    m.add_function(wrap_pyfunction!(identify_spectrum, m)?)?;
    Ok(())
}
