//! The `#[pyfunction]`s of bounding volumes (RTR4 §22.3–22.4) and meshes: each construction
//! picks the twin by the dtype of its point array and calls `src/twin/bound.rs`; measures run
//! in the `f64` twin; meshes are `f32` only. The Python layer (`python/isect/_bound.py`,
//! `_mesh.py`) holds the result classes, defaults and docstrings.

use isect::f64::bound::obb::ObbMethod;
use isect::f64::bound::sphere::SphereMethod;
use numpy::npyffi::{
    NPY_ARRAY_ALIGNED, NPY_ARRAY_C_CONTIGUOUS, NPY_ARRAY_WRITEABLE, NPY_TYPES, PY_ARRAY_API,
};
use numpy::{
    Element, IntoPyArray, PyArray, PyArrayDescrMethods, PyArrayDyn, PyArrayMethods,
    PyReadonlyArray2, PyReadonlyArrayDyn, PyUntypedArrayMethods,
};
use pyo3::exceptions::{PyOSError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyString, PyTuple, PyType};
use std::os::raw::c_int;
use std::path::PathBuf;
use std::sync::atomic::{AtomicPtr, Ordering};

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
/// that turns any other accepted argument into a point array, and the method names as
/// interned strings (a name written in Python source is that same object, so dispatch is a
/// pointer comparison).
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
    /// The sphere method names, interned, in `SphereMethod::ALL` order.
    pub sphere_names: Vec<Py<PyString>>,
    /// The OBB method names, interned, in `ObbMethod::ALL` order.
    pub obb_names: Vec<Py<PyString>>,
}

/// The registry: set by [`bound_register`], never freed (a reload registers a new one and
/// leaks the old, a few objects), so a shared reference to it lives for the whole program.
static REGISTRY: AtomicPtr<Registry> = AtomicPtr::new(std::ptr::null_mut());

/// The registry, or an error if `_bound.py` has not registered (it does at import).
#[inline]
pub fn registry() -> PyResult<&'static Registry> {
    let p = REGISTRY.load(Ordering::Acquire);
    if p.is_null() {
        return Err(pyo3::exceptions::PyRuntimeError::new_err(
            "isect: the bounding-volume classes are not registered (import isect first)",
        ));
    }
    // SAFETY: a non-null pointer was made by `Box::into_raw` in `bound_register` (published
    // with Release) and is never freed, so it is valid and immutable for 'static.
    Ok(unsafe { &*p })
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
    let intern = |n: &str| PyString::intern(py, n).unbind();
    let reg = Registry {
        aabb,
        kdop,
        sphere,
        hull,
        obb,
        as_points,
        sphere_names: SphereMethod::ALL.iter().map(|m| intern(m.name())).collect(),
        obb_names: ObbMethod::ALL.iter().map(|m| intern(m.name())).collect(),
    };
    REGISTRY.store(Box::into_raw(Box::new(reg)), Ordering::Release);
    Ok(())
}

impl Registry {
    /// An instance of the frozen dataclass `cls` with these fields, made the way
    /// `dataclasses` itself fills a frozen instance (`object.__new__`, then
    /// `object.__setattr__`, which bypasses the frozen `__setattr__`), without the cost of
    /// its generated `__init__`. The caller gives every field of the class.
    pub fn make<'py>(
        &self,
        py: Python<'py>,
        cls: &Py<PyAny>,
        fields: &[(&Bound<'py, PyString>, Any<'py>)],
    ) -> PyResult<Any<'py>> {
        let ty = cls.bind(py).downcast::<PyType>()?;
        // SAFETY: `PyType_GenericNew` allocates an instance of the (heap, Python-defined)
        // class through its `tp_alloc`, exactly what `object.__new__(cls)` does for a class
        // without its own `__new__`; it ignores the (null) arguments. The result is a new
        // reference or null with an exception set.
        let obj = unsafe {
            let o = pyo3::ffi::PyType_GenericNew(
                ty.as_ptr().cast::<pyo3::ffi::PyTypeObject>(),
                std::ptr::null_mut(),
                std::ptr::null_mut(),
            );
            Bound::from_owned_ptr_or_err(py, o)?
        };
        for (k, v) in fields {
            // SAFETY: valid object, interned name and value; `PyObject_GenericSetAttr` is
            // `object.__setattr__` (stores in the instance dict) and returns -1 with an
            // exception set on failure.
            let r =
                unsafe { pyo3::ffi::PyObject_GenericSetAttr(obj.as_ptr(), k.as_ptr(), v.as_ptr()) };
            if r != 0 {
                return Err(PyErr::fetch(py));
            }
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

/// The points of a construction: a C-contiguous, aligned float32 or float64 array read in
/// place.
pub enum Points<'py> {
    /// float32 points (the `f32` twin).
    F32(View<'py, f32>),
    /// float64 points (the `f64` twin).
    F64(View<'py, f64>),
}

/// A C-contiguous, aligned NumPy array of `T` with native byte order, read in place: its
/// shape and data pointer, the array kept alive by `obj`. Arrays of at least
/// `RELEASE_GIL_AT` points are also borrowed through rust-numpy (`guard`), since they are
/// read with the GIL released; smaller ones are read while this thread holds the GIL
/// throughout, as NumPy's own functions read their arguments.
pub struct View<'py, T: Element> {
    obj: Any<'py>,
    guard: Option<PyReadonlyArrayDyn<'py, T>>,
    data: *const T,
    shape: Shape,
}

/// An array's shape: `(rows, 3)`, or any other (kept for the message).
pub enum Shape {
    /// `(rows, 3)`.
    Rows(usize),
    /// Any other shape.
    Other(Vec<usize>),
}

impl<'py, T: Element> View<'py, T> {
    /// The shape.
    pub fn shape(&self) -> &Shape {
        &self.shape
    }

    /// The values, row-major (`3·rows` of them; empty for another shape).
    pub fn values(&self) -> &[T] {
        let n = match self.shape {
            Shape::Rows(r) => 3 * r,
            Shape::Other(_) => 0,
        };
        if n == 0 {
            return &[];
        }
        // SAFETY: `data` points at the `3·rows` elements of a C-contiguous, aligned array of
        // `T` (checked when the view was made), which `obj` keeps alive for 'py. Small arrays
        // are read with the GIL held for the whole borrow (no Python code runs meanwhile);
        // large ones are also borrowed read-only through rust-numpy (`guard`).
        unsafe { std::slice::from_raw_parts(self.data, n) }
    }

    /// Whether the array is read with the GIL released (it holds a rust-numpy borrow).
    pub fn releases_gil(&self) -> bool {
        self.guard.is_some()
    }

    /// The array object.
    pub fn object(&self) -> &Any<'py> {
        &self.obj
    }
}

/// `x` as a [`View`] when it is a NumPy array of element type number `type_num` (native byte
/// order) that can be read in place (C-contiguous, aligned); `None` otherwise.
fn view<'py, T: Element>(
    x: &Any<'py>,
    type_num: c_int,
    release_at: usize,
) -> PyResult<Option<View<'py, T>>> {
    let py = x.py();
    // SAFETY: `PyArray_Check` takes any object; once it holds, `x` is an ndarray whose
    // object struct (data, nd, dimensions, descr, flags) is laid out as `PyArrayObject`, and
    // whose descr starts as `PyArray_Descr` (the fields read here are in NumPy 1 and 2).
    unsafe {
        if numpy::npyffi::PyArray_Check(py, x.as_ptr()) == 0 {
            return Ok(None);
        }
        let a = x.as_ptr().cast::<numpy::npyffi::PyArrayObject>();
        let d = (*a).descr;
        if d.is_null() || (*d).type_num != type_num {
            return Ok(None);
        }
        let native = match (*d).byteorder as u8 {
            b'=' | b'|' => true,
            b'<' => cfg!(target_endian = "little"),
            b'>' => cfg!(target_endian = "big"),
            _ => false,
        };
        let need = NPY_ARRAY_C_CONTIGUOUS | NPY_ARRAY_ALIGNED;
        let data = (*a).data as *const T;
        if !native
            || (*a).flags & need != need
            || !(data as usize).is_multiple_of(std::mem::align_of::<T>())
        {
            return Ok(None);
        }
        let nd = (*a).nd.max(0) as usize;
        let dims = std::slice::from_raw_parts((*a).dimensions as *const isize, nd);
        let shape = if nd == 2 && dims[1] == 3 && dims[0] >= 0 {
            Shape::Rows(dims[0] as usize)
        } else {
            Shape::Other(dims.iter().map(|&d| d.max(0) as usize).collect())
        };
        let guard = match shape {
            Shape::Rows(r) if r >= release_at => Some(
                x.downcast::<PyArrayDyn<T>>()?
                    .try_readonly()
                    .map_err(|e| PyValueError::new_err(format!("points: cannot be read ({e})")))?,
            ),
            _ => None,
        };
        Ok(Some(View {
            obj: x.clone(),
            guard,
            data,
            shape,
        }))
    }
}

fn try_points<'py>(x: &Any<'py>) -> PyResult<Option<Points<'py>>> {
    let at = crate::t64::bound::RELEASE_GIL_AT;
    if let Some(a) = view::<f64>(x, NPY_TYPES::NPY_DOUBLE as c_int, at)? {
        return Ok(Some(Points::F64(a)));
    }
    Ok(view::<f32>(x, NPY_TYPES::NPY_FLOAT as c_int, at)?.map(Points::F32))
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

/// A NumPy scalar of `T`'s dtype holding `x` (the radius of a sphere).
pub fn np_scalar<'py, T: Element>(py: Python<'py>, x: T) -> PyResult<Any<'py>> {
    let descr = T::get_dtype(py);
    let mut v = x;
    // SAFETY: `PyArray_Scalar` copies one element of `descr`'s type from the pointer (a live
    // local of type `T`, whose dtype `descr` is) into a new scalar object; it returns a new
    // reference or null with an exception set. `descr` is kept alive by the binding above.
    unsafe {
        let o = PY_ARRAY_API.PyArray_Scalar(
            py,
            (&mut v as *mut T).cast(),
            descr.as_dtype_ptr(),
            std::ptr::null_mut(),
        );
        Bound::from_owned_ptr_or_err(py, o)
    }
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
    by_points!(self::points(reg, points)?, |k, p| k::bound::bound_aabb(
        py, reg, &p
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
    let pts = self::points(reg, points)?;
    if ![6, 14, 18, 26].contains(&k) {
        return Err(PyValueError::new_err(format!(
            "k: a k-DOP has K = 6, 14, 18 or 26 planes, got {}",
            k_arg.repr()?
        )));
    }
    by_points!(pts, |kk, p| kk::bound::bound_kdop(py, reg, &p, k as usize))
}

/// The index of `method` among `names` (interned): by identity first, then by value; an
/// unknown name or a non-string raises the `ValueError` naming `method`.
fn method_index(method: &Any<'_>, names: &[Py<PyString>], what: &str) -> PyResult<usize> {
    if let Some(i) = names.iter().position(|n| n.as_ptr() == method.as_ptr()) {
        return Ok(i);
    }
    let list = || {
        names
            .iter()
            .map(|n| format!("{:?}", n.bind(method.py()).to_string_lossy()))
            .collect::<Vec<_>>()
    };
    let Ok(s) = method.downcast::<PyString>() else {
        return Err(PyValueError::new_err(format!(
            "method: expected a method name (one of {}), got {}",
            list()
                .iter()
                .map(|n| n.trim_matches('"'))
                .collect::<Vec<_>>()
                .join(", "),
            method.repr()?
        )));
    };
    let name = s.to_cow()?;
    if let Some(i) = names
        .iter()
        .position(|n| n.bind(method.py()).to_cow().is_ok_and(|c| c == name))
    {
        return Ok(i);
    }
    Err(PyValueError::new_err(format!(
        "method: unknown {what} method {name:?}; expected one of {}",
        list().join(", ")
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
    let pts = self::points(reg, points)?;
    let m = method_index(method, &reg.sphere_names, "bounding-sphere")?;
    by_points!(pts, |k, p| k::bound::bound_sphere(py, reg, &p, m))
}

/// An oriented bounding box of points (see `isect.obb`): an `isect.Obb`.
#[pyfunction]
pub fn bound_obb<'py>(py: Python<'py>, points: &Any<'py>, method: &Any<'py>) -> PyResult<Any<'py>> {
    let reg = registry()?;
    let pts = self::points(reg, points)?;
    let m = method_index(method, &reg.obb_names, "OBB")?;
    by_points!(pts, |k, p| k::bound::bound_obb(py, reg, &p, m))
}

/// The convex hull of points (see `isect.convex_hull`): an `isect.Hull`.
#[pyfunction]
pub fn bound_hull<'py>(py: Python<'py>, points: &Any<'py>) -> PyResult<Any<'py>> {
    let reg = registry()?;
    by_points!(self::points(reg, points)?, |k, p| k::bound::bound_hull(
        py, reg, &p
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

/// The body of a result object whose fields are all float64 arrays (aabb, sphere, obb,
/// kdop), rebuilt and validated as [`bound_measures`] does; `None` for any other (a hull, a
/// float32 volume, a field of another type), which the Python layer then widens and passes to
/// [`bound_measures`].
fn body_of(bv: &Any<'_>) -> PyResult<Option<crate::t64::bound::Body>> {
    let py = bv.py();
    let Ok(kind) = bv.getattr(pyo3::intern!(py, "_kind")) else {
        return Ok(None);
    };
    let Ok(kind) = kind.downcast_into::<PyString>() else {
        return Ok(None);
    };
    let kind = kind.to_cow()?;
    let fields: &[&str] = match &*kind {
        "aabb" | "kdop" => &["min", "max"],
        "obb" => &["center", "axes", "half"],
        "sphere" => &["center"],
        _ => return Ok(None),
    };
    let mut items: Vec<Any<'_>> = Vec::with_capacity(3);
    for f in fields {
        let Ok(x) = bv.getattr(*f) else {
            return Ok(None);
        };
        if x.downcast::<PyArrayDyn<f64>>().is_err() {
            return Ok(None);
        }
        items.push(x);
    }
    if &*kind == "sphere" {
        let Ok(r) = bv
            .getattr(pyo3::intern!(py, "radius"))
            .and_then(|r| r.extract::<f64>())
        else {
            return Ok(None);
        };
        items.push(PyArray::from_slice(py, &[r]).into_any());
    }
    let args = PyTuple::new(py, items)?;
    crate::t64::bound::body(&kind, &args).map(Some)
}

/// `(volume, area, mean_width)` of a result object (a box, sphere or hull), or `None` when the
/// Python layer must take the general path.
#[pyfunction]
pub fn bound_measures_of<'py>(py: Python<'py>, bv: &Any<'py>) -> PyResult<Option<Any<'py>>> {
    let Some(b) = body_of(bv)? else {
        return Ok(None);
    };
    let m = b.measure();
    let (v, a, w) = (m.volume(), m.area(), m.mean_width());
    Ok(Some(PyTuple::new(py, [v, a, w])?.into_any()))
}

/// `(point, ray, plane)` of two result objects (boxes, spheres or hulls), or `None` when the
/// Python layer must take the general path.
#[pyfunction]
pub fn bound_hit_probability_of<'py>(
    py: Python<'py>,
    inner: &Any<'py>,
    outer: &Any<'py>,
) -> PyResult<Option<Any<'py>>> {
    let (Some(a), Some(b)) = (body_of(inner)?, body_of(outer)?) else {
        return Ok(None);
    };
    let h = isect::f64::bound::measure::relative_hit_probability(a.measure(), b.measure());
    Ok(Some(
        PyTuple::new(py, [h.point, h.ray, h.plane])?.into_any(),
    ))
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
    m.add_function(wrap_pyfunction!(bound_measures_of, m)?)?;
    m.add_function(wrap_pyfunction!(bound_hit_probability_of, m)?)?;
    m.add_function(wrap_pyfunction!(load_mesh, m)?)?;
    m.add_function(wrap_pyfunction!(mesh_check, m)?)?;
    m.add("MeshFileError", m.py().get_type::<MeshFileError>())?;
    Ok(())
}
