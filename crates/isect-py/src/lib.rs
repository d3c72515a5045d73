//! Python bindings of isect: every pairwise test vectorized over NumPy arrays.
//!
//! Each function takes arrays of rows (`(N, 3)` points, `(N, 3, 3)` triangles, `(N,)` radii…),
//! where an argument with a single row broadcasts against the others; it runs the Rust twin
//! of the arrays' dtype (`float32` → `isect::f32`, `float64` → `isect::f64`) over every row
//! with the GIL released, in parallel, and returns new arrays. The Python layer
//! (`python/isect/__init__.py`) converts arguments and documents each function; this crate
//! holds no algorithm: it translates arrays to the library's types and back.

// The f32 and f64 bindings compile the same files under `src/twin/` on purpose (one body,
// two precisions), as the library does with `src/real/`.
#![allow(clippy::duplicate_mod)]
// `!(a <= b)` is how these files say "not in order, NaN included".
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use numpy::{IntoPyArray, PyArray1};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use std::sync::atomic::{AtomicBool, Ordering};

pub mod arrays;
pub mod bound;
pub mod py;

use arrays::{common_len, fill, input};

/// The `f32` bindings: `src/twin/` with `T = f32`, `m = isect::f32`.
#[path = "twin"]
pub mod t32 {
    /// The scalar of this twin.
    pub type T = f32;
    pub use isect::f32 as m;
    #[path = "mod.rs"]
    mod k;
    pub use k::*;
}

/// The `f64` bindings: `src/twin/` with `T = f64`, `m = isect::f64`.
#[path = "twin"]
pub mod t64 {
    /// The scalar of this twin.
    pub type T = f64;
    pub use isect::f64 as m;
    #[path = "mod.rs"]
    mod k;
    pub use k::*;
}

/// Whether the hot functions use the library's SIMD batch drivers (on by default; the tests
/// turn it off to compare with the one-at-a-time query functions).
static USE_BATCH: AtomicBool = AtomicBool::new(true);

/// Whether the SIMD batch drivers are on (see `USE_BATCH`).
#[inline]
pub fn use_batch() -> bool {
    USE_BATCH.load(Ordering::Relaxed)
}

/// Classification codes returned as `int8` arrays.
pub const OUTSIDE: i8 = 0;
/// See [`OUTSIDE`].
pub const INSIDE: i8 = 1;
/// See [`OUTSIDE`].
pub const INTERSECTING: i8 = 2;

/// Converts a library classification to its code.
pub fn class_code(c: isect::Classification) -> i8 {
    match c {
        isect::Classification::Outside => OUTSIDE,
        isect::Classification::Inside => INSIDE,
        isect::Classification::Intersecting => INTERSECTING,
    }
}

/// `tris (N, 3, 3)` → `bool (N,)`: whether each triangle is exactly degenerate (collinear).
#[pyfunction]
fn triangle_is_degenerate<'py>(
    py: Python<'py>,
    tris: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<bool>>> {
    twin!(tris, |m, T| {
        let tris = input::<T>(tris, "tris")?;
        let t = tris.finite_rows(&[3, 3])?;
        let n = common_len(&[("tris", t.n)])?;
        let out = py.allow_threads(|| {
            fill(n, |i| {
                let r = t.row(i);
                let v = |k: usize| m::Vec3::new(r[3 * k], r[3 * k + 1], r[3 * k + 2]);
                m::geom::Triangle {
                    v0: v(0),
                    v1: v(1),
                    v2: v(2),
                }
                .is_degenerate()
            })
        });
        Ok(out.into_pyarray(py))
    })
}

/// Raises a `ValueError` (used by the Python layer's tests of error plumbing).
#[pyfunction]
fn _raise_value_error(msg: &str) -> PyResult<()> {
    Err(PyValueError::new_err(msg.to_string()))
}

/// Turns the SIMD batch paths of the hot functions on or off; returns the previous setting
/// (for tests comparing them with the one-at-a-time query functions).
#[pyfunction]
fn _set_batch(enabled: bool) -> bool {
    USE_BATCH.swap(enabled, Ordering::Relaxed)
}

/// The SIMD instruction set the library's batch kernels run on this CPU (`"scalar"`,
/// `"avx2"` or `"avx512"`).
#[pyfunction]
fn batch_backend() -> &'static str {
    isect::f32::batch::best_backend().name()
}

/// The native module behind the `isect` Python package.
#[pymodule]
fn _isect(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("OUTSIDE", OUTSIDE)?;
    m.add("INSIDE", INSIDE)?;
    m.add("INTERSECTING", INTERSECTING)?;
    m.add_function(wrap_pyfunction!(triangle_is_degenerate, m)?)?;
    m.add_function(wrap_pyfunction!(_raise_value_error, m)?)?;
    m.add_function(wrap_pyfunction!(_set_batch, m)?)?;
    m.add_function(wrap_pyfunction!(batch_backend, m)?)?;
    m.add("TT_NONE", t32::triangle_triangle::NONE)?;
    m.add("TT_POINT", t32::triangle_triangle::POINT)?;
    m.add("TT_SEGMENT", t32::triangle_triangle::SEGMENT)?;
    m.add("TT_POLYGON", t32::triangle_triangle::POLYGON)?;
    py::register_all(m)?;
    bound::register(m)?;
    Ok(())
}
