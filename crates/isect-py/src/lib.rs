//! Python bindings (to be written).
use pyo3::prelude::*;

/// The native module behind the `isect` Python package.
#[pymodule]
fn _isect(_m: &Bound<'_, PyModule>) -> PyResult<()> {
    Ok(())
}
