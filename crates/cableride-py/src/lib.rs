//! `cableride._core`: the compiled half of the Python package `cableride` (python/cableride/).
//!
//! Thin: each function converts Python/numpy inputs, calls the libraries (`cableride`,
//! `cableride-shaping`), and returns numpy arrays, dicts or small classes; the pure-Python
//! package adds result dataclasses, keyword handling, pandas and Dask. Library errors become
//! `ValueError` carrying the library's message (parameter, value, allowed range). Long calls
//! (rides, sweeps, the lumped-mass cable, identification) run with the GIL released.

use numpy::{PyArray1, PyReadonlyArray1};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

mod cable;
mod identify;
mod modes;
mod plan;
mod ride;
mod shaping;

/// A library error as a Python `ValueError` with the library's one-line message.
pub(crate) fn value_error(e: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(e.to_string())
}

/// A contiguous float64 view of a numpy array argument named `name`.
pub(crate) fn slice<'a>(name: &str, a: &'a PyReadonlyArray1<'_, f64>) -> PyResult<&'a [f64]> {
    a.as_slice().map_err(|_| {
        PyValueError::new_err(format!("{name} must be a contiguous 1-D float64 array"))
    })
}

/// A new numpy array owning `v`.
pub(crate) fn array(py: Python<'_>, v: Vec<f64>) -> Bound<'_, PyArray1<f64>> {
    PyArray1::from_vec(py, v)
}

/// Runs `f` on a rayon pool of `threads` threads (the global pool when None).
pub(crate) fn with_threads<T: Send>(
    threads: Option<usize>,
    f: impl FnOnce() -> T + Send,
) -> PyResult<T> {
    match threads {
        None => Ok(f()),
        Some(n) if (1..=1024).contains(&n) => {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(n)
                .build()
                .map_err(value_error)?;
            Ok(pool.install(f))
        }
        Some(n) => Err(PyValueError::new_err(format!(
            "threads = {n} is outside [1, 1024]"
        ))),
    }
}

/// The compiled module.
#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    shaping::register(m)?;
    cable::register(m)?;
    ride::register(m)?;
    identify::register(m)?;
    plan::register(m)?;
    modes::register(m)?;
    Ok(())
}
