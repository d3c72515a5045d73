//! The `#[pyfunction]`s of bounding volumes (RTR4 §22.3–22.4) and meshes: each construction
//! picks the twin by the dtype of its point array and calls `src/twin/bound.rs`; measures run
//! in the `f64` twin; meshes are `f32` only. The Python layer (`python/isect/_bound.py`,
//! `_mesh.py`) holds the result classes, defaults and docstrings.

use numpy::{IntoPyArray, PyArrayMethods, PyReadonlyArray2, PyUntypedArrayMethods};
use pyo3::exceptions::{PyOSError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyTuple;
use std::path::PathBuf;

pyo3::create_exception!(
    isect,
    MeshFileError,
    PyValueError,
    "A mesh file that exists but cannot be read as a mesh (unknown format, corrupt or \
     truncated data, a bad index). The message starts with the file's path."
);

type Any<'py> = Bound<'py, PyAny>;

/// The AABB of points (see `isect.aabb`).
#[pyfunction]
pub fn bound_aabb<'py>(py: Python<'py>, points: &Any<'py>) -> PyResult<Any<'py>> {
    crate::twin!(points, |m, T, k| { k::bound::bound_aabb(py, points) })
}

/// The k-DOP of points with extremal indices (see `isect.kdop`).
#[pyfunction]
pub fn bound_kdop<'py>(py: Python<'py>, points: &Any<'py>, k: usize) -> PyResult<Any<'py>> {
    crate::twin!(points, |m, T, kk| { kk::bound::bound_kdop(py, points, k) })
}

/// A bounding sphere of points (see `isect.bounding_sphere`).
#[pyfunction]
pub fn bound_sphere<'py>(py: Python<'py>, points: &Any<'py>, method: &str) -> PyResult<Any<'py>> {
    crate::twin!(points, |m, T, k| {
        k::bound::bound_sphere(py, points, method)
    })
}

/// An oriented bounding box of points (see `isect.obb`).
#[pyfunction]
pub fn bound_obb<'py>(py: Python<'py>, points: &Any<'py>, method: &str) -> PyResult<Any<'py>> {
    crate::twin!(points, |m, T, k| {
        k::bound::bound_obb(py, points, method)
    })
}

/// The convex hull of points (see `isect.convex_hull`).
#[pyfunction]
pub fn bound_hull<'py>(py: Python<'py>, points: &Any<'py>) -> PyResult<Any<'py>> {
    crate::twin!(points, |m, T, k| { k::bound::bound_hull(py, points) })
}

/// `(volume, area, mean_width)` of a bounding volume given by kind and fields, in the `f64`
/// twin (the Python layer widens `float32` fields exactly; `"obb_f32"` keeps a `float32` box,
/// checked by the `f32` rule, then widened).
#[pyfunction]
pub fn bound_measures<'py>(
    py: Python<'py>,
    kind: &str,
    args: &Bound<'py, PyTuple>,
) -> PyResult<Any<'py>> {
    crate::t64::bound::bound_measures(py, kind, args)
}

/// `(point, ray, plane)` relative hit probabilities, in the `f64` twin like
/// [`bound_measures`].
#[pyfunction]
pub fn bound_hit_probability<'py>(
    py: Python<'py>,
    inner_kind: &str,
    inner: &Bound<'py, PyTuple>,
    outer_kind: &str,
    outer: &Bound<'py, PyTuple>,
) -> PyResult<Any<'py>> {
    crate::t64::bound::bound_hit_probability(py, inner_kind, inner, outer_kind, outer)
}

/// A mesh's arrays: `(vertices (V, 3) float32, faces (F, 3) uint32, unreferenced_count)`.
fn mesh_arrays(py: Python<'_>, mesh: isect::mesh::TriMesh) -> PyResult<Any<'_>> {
    let unreferenced = mesh.unreferenced_count();
    let (nv, nf) = (mesh.vertices.len(), mesh.triangles.len());
    let v: Vec<f32> = mesh.vertices.into_iter().flatten().collect();
    let f: Vec<u32> = mesh.triangles.into_iter().flatten().collect();
    let items = [
        v.into_pyarray(py).reshape([nv, 3])?.into_any(),
        f.into_pyarray(py).reshape([nf, 3])?.into_any(),
        unreferenced.into_pyobject(py)?.into_any(),
    ];
    Ok(PyTuple::new(py, items)?.into_any())
}

/// An `OSError` like Python's own: `(errno, strerror, filename)`, which Python turns into the
/// matching subclass (`FileNotFoundError`, `PermissionError`, ...).
fn os_error(e: &std::io::Error, shown: &str) -> PyErr {
    let msg = e.to_string();
    let msg = match msg.rfind(" (os error") {
        Some(i) => msg[..i].to_string(),
        None => msg,
    };
    PyOSError::new_err((e.raw_os_error().unwrap_or(0), msg, shown.to_string()))
}

/// Loads a mesh file through `isect_io::load`. A path that cannot be opened raises the
/// matching `OSError` (`FileNotFoundError`, `IsADirectoryError`, `PermissionError`, with
/// `filename` set); a file that is not a valid mesh raises [`MeshFileError`] (a
/// `ValueError`) whose message starts with the path.
#[pyfunction]
pub fn load_mesh(py: Python<'_>, path: PathBuf) -> PyResult<Any<'_>> {
    let shown = path.display().to_string();
    match std::fs::metadata(&path) {
        Err(e) => return Err(os_error(&e, &shown)),
        Ok(md) if md.is_dir() => {
            return Err(PyOSError::new_err((21, "Is a directory", shown)));
        }
        Ok(_) => {}
    }
    if let Err(e) = std::fs::File::open(&path) {
        return Err(os_error(&e, &shown));
    }
    let mesh = py
        .allow_threads(|| isect_io::load(&path))
        .map_err(|e| MeshFileError::new_err(e.to_string()))?;
    mesh_arrays(py, mesh)
}

/// Validates a mesh from arrays through `TriMesh::new`: `vertices (V, 3) float32`,
/// `faces (F, 3) uint32`; returns `unreferenced_count`.
#[pyfunction]
pub fn mesh_check(
    py: Python<'_>,
    vertices: PyReadonlyArray2<'_, f32>,
    faces: PyReadonlyArray2<'_, u32>,
) -> PyResult<usize> {
    if vertices.shape()[1] != 3 {
        return Err(PyValueError::new_err(format!(
            "vertices: expected shape (V, 3), got {:?}",
            vertices.shape()
        )));
    }
    if faces.shape()[1] != 3 {
        return Err(PyValueError::new_err(format!(
            "faces: expected shape (F, 3), got {:?}",
            faces.shape()
        )));
    }
    let v = vertices
        .as_slice()
        .map_err(|_| PyValueError::new_err("vertices: array must be C-contiguous"))?;
    let f = faces
        .as_slice()
        .map_err(|_| PyValueError::new_err("faces: array must be C-contiguous"))?;
    let r = py.allow_threads(|| {
        let v: Vec<[f32; 3]> = v.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect();
        let f: Vec<[u32; 3]> = f.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect();
        isect::mesh::TriMesh::new(v, f).map(|m| m.unreferenced_count())
    });
    r.map_err(|e| {
        let arg = match e {
            isect::MeshError::IndexOutOfRange { .. } => "faces",
            _ => "vertices",
        };
        PyValueError::new_err(format!("{arg}: {e}"))
    })
}

/// Adds the bounding-volume and mesh functions to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(bound_aabb, m)?)?;
    m.add_function(wrap_pyfunction!(bound_kdop, m)?)?;
    m.add_function(wrap_pyfunction!(bound_sphere, m)?)?;
    m.add_function(wrap_pyfunction!(bound_obb, m)?)?;
    m.add_function(wrap_pyfunction!(bound_hull, m)?)?;
    m.add_function(wrap_pyfunction!(bound_measures, m)?)?;
    m.add_function(wrap_pyfunction!(bound_hit_probability, m)?)?;
    m.add_function(wrap_pyfunction!(load_mesh, m)?)?;
    m.add_function(wrap_pyfunction!(mesh_check, m)?)?;
    m.add("MeshFileError", m.py().get_type::<MeshFileError>())?;
    Ok(())
}
