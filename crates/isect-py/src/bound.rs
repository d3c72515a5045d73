//! The `#[pyfunction]`s of bounding volumes (RTR4 §22.3–22.4) and meshes: each construction
//! picks the twin by the dtype of its point array and calls `src/twin/bound.rs`; measures run
//! in the `f64` twin; meshes are `f32` only. The Python layer (`python/isect/_bound.py`,
//! `_mesh.py`) holds the result classes, defaults and docstrings.

use numpy::npyffi::{NPY_ARRAY_ALIGNED, NPY_ARRAY_C_CONTIGUOUS, NPY_ARRAY_WRITEABLE};
use numpy::{
    Element, IntoPyArray, PyArray, PyArrayDyn, PyArrayMethods, PyReadonlyArray2,
    PyReadonlyArrayDyn, PyUntypedArrayMethods,
};
use pyo3::exceptions::{PyOSError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use std::path::PathBuf;
use std::sync::{Arc, RwLock};

pyo3::create_exception!(
    isect,
    MeshFileError,
    PyValueError,
    "A mesh file that exists but cannot be read as a mesh (unknown format, corrupt or \
     truncated data, a bad index). The message starts with the file's path."
);

type Any<'py> = Bound<'py, PyAny>;

// ---------------------------------------------------------------------------------------------
// Result objects built here
// ---------------------------------------------------------------------------------------------

/// What the constructions need from the Python layer, registered once by `_bound.py` when it
/// is imported ([`bound_register`]): the result classes (frozen dataclasses), the function
/// that turns any other accepted argument into a point array, and the constructors of the
/// result objects' pieces.
pub struct Registry {
    /// `isect.Aabb`.
    pub aabb: Py<PyAny>,
    /// `isect.Kdop`.
    pub kdop: Py<PyAny>,
    /// `isect.Sphere`.
    pub sphere: Py<PyAny>,
    /// `isect.Hull`.
    pub hull: Py<PyAny>,
    /// `isect.Obb`.
    pub obb: Py<PyAny>,
    /// `_bound._as_points`: a mesh, a list, a non-contiguous array… → a C-contiguous,
    /// aligned `(N, 3)` float32/float64 array, or a `ValueError` naming `points`.
    pub as_points: Py<PyAny>,
    /// `object.__new__`: makes an instance without running the frozen `__init__`.
    new: Py<PyAny>,
    /// `numpy.float32`, `numpy.float64`: the radius is a NumPy scalar of the dtype.
    pub f32: Py<PyAny>,
    /// See [`Registry::f32`].
    pub f64: Py<PyAny>,
}

static REGISTRY: RwLock<Option<Arc<Registry>>> = RwLock::new(None);

/// The registry, or an error if `_bound.py` has not registered (it does at import).
pub fn registry() -> PyResult<Arc<Registry>> {
    let r = REGISTRY.read().unwrap_or_else(|e| e.into_inner());
    r.clone().ok_or_else(|| {
        pyo3::exceptions::PyRuntimeError::new_err(
            "isect: the bounding-volume classes are not registered (import isect first)",
        )
    })
}

/// Registers the result classes and `_as_points` (called by `_bound.py` at import; a reload
/// registers the new classes).
#[pyfunction]
#[allow(clippy::too_many_arguments)]
pub fn bound_register(
    py: Python<'_>,
    aabb: Py<PyAny>,
    kdop: Py<PyAny>,
    sphere: Py<PyAny>,
    hull: Py<PyAny>,
    obb: Py<PyAny>,
    as_points: Py<PyAny>,
) -> PyResult<()> {
    let new = py
        .import("builtins")?
        .getattr("object")?
        .getattr("__new__")?
        .unbind();
    let np = py.import("numpy")?;
    let reg = Registry {
        aabb,
        kdop,
        sphere,
        hull,
        obb,
        as_points,
        new,
        f32: np.getattr("float32")?.unbind(),
        f64: np.getattr("float64")?.unbind(),
    };
    let mut w = REGISTRY.write().unwrap_or_else(|e| e.into_inner());
    *w = Some(Arc::new(reg));
    Ok(())
}

impl Registry {
    /// An instance of the frozen dataclass `cls` with these fields, made the way
    /// `dataclasses` itself fills a frozen instance (`object.__setattr__`, here straight into
    /// the instance dict), without the cost of its generated `__init__`. The caller gives
    /// every field of the class.
    pub fn make<'py>(
        &self,
        py: Python<'py>,
        cls: &Py<PyAny>,
        fields: &[(&Bound<'py, pyo3::types::PyString>, Any<'py>)],
    ) -> PyResult<Any<'py>> {
        let obj = self.new.bind(py).call1((cls.bind(py),))?;
        let dict = obj
            .getattr(pyo3::intern!(py, "__dict__"))?
            .downcast_into::<PyDict>()?;
        for (k, v) in fields {
            dict.set_item(k, v)?;
        }
        Ok(obj)
    }
}

/// Marks a freshly made array read-only.
fn freeze<T: Element, D>(a: &Bound<'_, PyArray<T, D>>) {
    // SAFETY: `a` is a valid array object; clearing NPY_ARRAY_WRITEABLE on it is what NumPy's
    // `PyArray_CLEARFLAGS` does. It was made by this module and no view of it exists yet.
    unsafe { (*a.as_array_ptr()).flags &= !NPY_ARRAY_WRITEABLE };
}

/// A new read-only NumPy array of shape `dims` holding `values` (row-major; `values.len()`
/// must be the product of `dims`, else the array is all zeros).
pub fn frozen<'py, T: Element + Copy + Default>(
    py: Python<'py>,
    dims: &[usize],
    values: &[T],
) -> Any<'py> {
    let n: usize = dims.iter().product();
    // SAFETY: `PyArray::new` returns an uninitialised C-contiguous array of `n` elements of a
    // plain-old-data type (`T` is f32, f64 or u32); every element is written below before the
    // array is returned, and nothing else holds it meanwhile.
    unsafe {
        let a = PyArray::<T, _>::new(py, numpy::IxDyn(dims), false);
        let dst = std::slice::from_raw_parts_mut(a.data(), n);
        if values.len() == n {
            dst.copy_from_slice(values);
        } else {
            dst.fill(T::default());
        }
        freeze(&a);
        a.into_any()
    }
}

// ---------------------------------------------------------------------------------------------
// The point argument
// ---------------------------------------------------------------------------------------------

/// The points of a construction: a borrowed C-contiguous, aligned float32 or float64 array.
pub enum Points<'py> {
    /// float32 points (the `f32` twin).
    F32(PyReadonlyArrayDyn<'py, f32>),
    /// float64 points (the `f64` twin).
    F64(PyReadonlyArrayDyn<'py, f64>),
}

/// `x` borrowed as rows of values when it is a NumPy array of `T` that can be read in place
/// (C-contiguous, aligned); `None` otherwise.
fn in_place<'py, T: Element>(x: &Any<'py>) -> PyResult<Option<PyReadonlyArrayDyn<'py, T>>> {
    let Ok(a) = x.downcast::<PyArrayDyn<T>>() else {
        return Ok(None);
    };
    // SAFETY: reading the flags field of a valid array object.
    let flags = unsafe { (*a.as_array_ptr()).flags };
    let need = NPY_ARRAY_C_CONTIGUOUS | NPY_ARRAY_ALIGNED;
    if flags & need != need || !(a.data() as usize).is_multiple_of(std::mem::align_of::<T>()) {
        return Ok(None);
    }
    a.try_readonly()
        .map(Some)
        .map_err(|e| PyValueError::new_err(format!("points: cannot be read ({e})")))
}

fn try_points<'py>(x: &Any<'py>) -> PyResult<Option<Points<'py>>> {
    if let Some(a) = in_place::<f64>(x)? {
        return Ok(Some(Points::F64(a)));
    }
    Ok(in_place::<f32>(x)?.map(Points::F32))
}

/// The `points` argument of a construction: a float32/float64 NumPy array read in place
/// when it can be, else converted by `_bound._as_points` (meshes, lists, other layouts),
/// which raises the documented `ValueError`s.
pub fn points<'py>(reg: &Registry, x: &Any<'py>) -> PyResult<Points<'py>> {
    if let Some(p) = try_points(x)? {
        return Ok(p);
    }
    let y = reg.as_points.bind(x.py()).call1((x,))?;
    try_points(&y)?.ok_or_else(|| {
        PyValueError::new_err("points: expected a C-contiguous (N, 3) float32 or float64 array")
    })
}

/// Runs `$body` with `$k` bound to the binding module of the points' precision and `$p` to
/// the borrowed array.
macro_rules! by_points {
    ($pts:expr, |$k:ident, $p:ident| $body:expr) => {
        match $pts {
            Points::F32($p) => {
                use crate::t32 as $k;
                $body
            }
            Points::F64($p) => {
                use crate::t64 as $k;
                $body
            }
        }
    };
}

/// The AABB of points (see `isect.aabb`): an `isect.Aabb`.
#[pyfunction]
pub fn bound_aabb<'py>(py: Python<'py>, points: &Any<'py>) -> PyResult<Any<'py>> {
    let reg = registry()?;
    by_points!(self::points(&reg, points)?, |k, p| k::bound::bound_aabb(
        py, &reg, &p
    ))
}

/// The k-DOP of points with extremal indices (see `isect.kdop`): an `isect.Kdop`. `k` is
/// the Python layer's reading of the argument `k_arg` (-1 when it is not an integer).
#[pyfunction]
pub fn bound_kdop<'py>(
    py: Python<'py>,
    points: &Any<'py>,
    k: i64,
    k_arg: &Any<'py>,
) -> PyResult<Any<'py>> {
    let reg = registry()?;
    let pts = self::points(&reg, points)?;
    if ![6, 14, 18, 26].contains(&k) {
        return Err(PyValueError::new_err(format!(
            "k: a k-DOP has K = 6, 14, 18 or 26 planes, got {}",
            k_arg.repr()?
        )));
    }
    by_points!(pts, |kk, p| kk::bound::bound_kdop(py, &reg, &p, k as usize))
}

/// The method name of a construction, or the `ValueError` naming `method`.
fn method_name(method: &Any<'_>, valid: &[&str]) -> PyResult<String> {
    if let Ok(s) = method.downcast::<pyo3::types::PyString>() {
        return Ok(s.to_cow()?.into_owned());
    }
    Err(PyValueError::new_err(format!(
        "method: expected a method name (one of {}), got {}",
        valid.join(", "),
        method.repr()?
    )))
}

/// A bounding sphere of points (see `isect.bounding_sphere`): an `isect.Sphere`.
#[pyfunction]
pub fn bound_sphere<'py>(
    py: Python<'py>,
    points: &Any<'py>,
    method: &Any<'py>,
) -> PyResult<Any<'py>> {
    let reg = registry()?;
    let pts = self::points(&reg, points)?;
    let names = isect::f64::bound::sphere::SphereMethod::ALL.map(|m| m.name());
    let name = method_name(method, &names)?;
    by_points!(pts, |k, p| k::bound::bound_sphere(py, &reg, &p, &name))
}

/// An oriented bounding box of points (see `isect.obb`): an `isect.Obb`.
#[pyfunction]
pub fn bound_obb<'py>(py: Python<'py>, points: &Any<'py>, method: &Any<'py>) -> PyResult<Any<'py>> {
    let reg = registry()?;
    let pts = self::points(&reg, points)?;
    let names = isect::f64::bound::obb::ObbMethod::ALL.map(|m| m.name());
    let name = method_name(method, &names)?;
    by_points!(pts, |k, p| k::bound::bound_obb(py, &reg, &p, &name))
}

/// The convex hull of points (see `isect.convex_hull`): an `isect.Hull`.
#[pyfunction]
pub fn bound_hull<'py>(py: Python<'py>, points: &Any<'py>) -> PyResult<Any<'py>> {
    let reg = registry()?;
    by_points!(self::points(&reg, points)?, |k, p| k::bound::bound_hull(
        py, &reg, &p
    ))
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
    let aligned = (vertices.data() as usize).is_multiple_of(std::mem::align_of::<f32>())
        && (faces.data() as usize).is_multiple_of(std::mem::align_of::<u32>());
    if !vertices.is_c_contiguous() || !faces.is_c_contiguous() || !aligned {
        return Err(PyValueError::new_err(
            "vertices, faces: arrays must be C-contiguous and aligned",
        ));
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
    m.add_function(wrap_pyfunction!(bound_register, m)?)?;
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
