//! Bounding volumes of a point set (RTR4 §22.3) and their measures (§22.4), in this twin's
//! precision.
//!
//! The Python layer (`python/isect/_bound.py`) hands over one C-contiguous `(N, 3)` array of
//! points (a mesh's referenced vertices already picked out) and builds the frozen result
//! objects from the arrays returned here. Every construction runs with the GIL released; the
//! library's errors (`BoundError`) become a `ValueError` that names `points`.

// `as f64` is a conversion in the f32 twin and a no-op in the f64 one.
#![allow(clippy::unnecessary_cast)]

use super::m::bound::aabb::{aabb as aabb_of, kdop as kdop_of, KdopExtremes};
use super::m::bound::hull::{quickhull, Hull};
use super::m::bound::measure::{relative_hit_probability, Measure};
use super::m::bound::obb::{obb as obb_of, ObbMethod};
use super::m::bound::sphere::{bounding_sphere as sphere_of, SphereMethod};
use super::m::geom::{Aabb, Kdop, Obb, Plane, Sphere};
use super::m::Vec3;
use super::{arr, tuple, Obj, T};
use crate::arrays::{input, value_error};
use isect::BoundError;
use numpy::{IntoPyArray, PyArrayMethods, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyTuple;

type Any<'py> = Bound<'py, PyAny>;

/// The library's construction error as a `ValueError` naming the argument.
fn bound_error(e: BoundError, points: &[Vec3]) -> PyErr {
    match e {
        BoundError::NonFinite { index } => {
            let p = points.get(index).map(|p| p.to_array()).unwrap_or_default();
            value_error(format!(
                "points: row {index} is not finite ({}, {}, {}); NaN and infinity are not accepted",
                p[0], p[1], p[2]
            ))
        }
        e => value_error(format!("points: {e}")),
    }
}

/// Runs a construction over `points` with the GIL released.
fn build<R: Send>(
    py: Python<'_>,
    points: &Any<'_>,
    f: impl FnOnce(&[Vec3]) -> Result<R, BoundError> + Send,
) -> PyResult<R> {
    let x = input::<T>(points, "points")?;
    let shape = x.shape().to_vec();
    if shape.len() != 2 || shape[1] != 3 {
        return Err(value_error(format!(
            "points: expected an (N, 3) array of points, got shape {shape:?}"
        )));
    }
    let rows = x.rows(&[3])?;
    if rows.n == 0 {
        return Err(value_error(
            "points: no points (N = 0); a bounding volume needs at least one".into(),
        ));
    }
    let data = rows.data;
    py.allow_threads(|| {
        let pts: Vec<Vec3> = data
            .chunks_exact(3)
            .map(|c| Vec3::new(c[0], c[1], c[2]))
            .collect();
        f(&pts).map_err(|e| bound_error(e, &pts))
    })
}

fn v3(v: Vec3) -> Vec<T> {
    v.to_array().to_vec()
}

/// A `(rows, 3)` array from vectors.
fn mat<'py>(py: Python<'py>, rows: impl IntoIterator<Item = Vec3>) -> PyResult<Any<'py>> {
    let flat: Vec<T> = rows.into_iter().flat_map(|v| v.to_array()).collect();
    let n = flat.len() / 3;
    Ok(flat.into_pyarray(py).reshape([n, 3])?.into_any())
}

/// A `(rows, W)` array of `u32`.
fn idx<'py, const W: usize>(py: Python<'py>, rows: &[[u32; W]]) -> PyResult<Any<'py>> {
    let flat: Vec<u32> = rows.iter().flatten().copied().collect();
    Ok(flat.into_pyarray(py).reshape([rows.len(), W])?.into_any())
}

/// `points (N, 3)` → `(min (3,), max (3,))`.
pub fn bound_aabb<'py>(py: Python<'py>, points: &Any<'py>) -> Obj<'py> {
    let b = build(py, points, aabb_of)?;
    tuple(py, [arr(py, v3(b.min)), arr(py, v3(b.max))])
}

fn kdop_arrays<'py, const N: usize>(py: Python<'py>, k: KdopExtremes<N>) -> Obj<'py> {
    tuple(
        py,
        [
            arr(py, k.kdop.min.to_vec()),
            arr(py, k.kdop.max.to_vec()),
            arr(py, k.min_index.to_vec()),
            arr(py, k.max_index.to_vec()),
        ],
    )
}

/// `points (N, 3)`, `k` in 6/14/18/26 → `(min (K/2,), max (K/2,), min_index, max_index)`.
pub fn bound_kdop<'py>(py: Python<'py>, points: &Any<'py>, k: usize) -> Obj<'py> {
    match k {
        6 => kdop_arrays(py, build(py, points, kdop_of::<3>)?),
        14 => kdop_arrays(py, build(py, points, kdop_of::<7>)?),
        18 => kdop_arrays(py, build(py, points, kdop_of::<9>)?),
        26 => kdop_arrays(py, build(py, points, kdop_of::<13>)?),
        _ => Err(value_error(format!(
            "k: a k-DOP has K = 6, 14, 18 or 26 planes, got {k}"
        ))),
    }
}

/// The valid names of an enum's methods, for messages.
fn names<I: IntoIterator<Item = &'static str>>(all: I) -> String {
    all.into_iter()
        .map(|n| format!("{n:?}"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// `points (N, 3)`, a method name → `(center (3,), radius (1,))`.
pub fn bound_sphere<'py>(py: Python<'py>, points: &Any<'py>, method: &str) -> Obj<'py> {
    let m = SphereMethod::from_name(method).ok_or_else(|| {
        value_error(format!(
            "method: unknown bounding-sphere method {method:?}; expected one of {}",
            names(SphereMethod::ALL.map(SphereMethod::name))
        ))
    })?;
    let s = build(py, points, |p| sphere_of(p, m))?;
    tuple(py, [arr(py, v3(s.center)), arr(py, vec![s.radius])])
}

/// `points (N, 3)`, a method name → `(center (3,), axes (3, 3), half (3,))`, `axes[k]` the
/// k-th axis.
pub fn bound_obb<'py>(py: Python<'py>, points: &Any<'py>, method: &str) -> Obj<'py> {
    let m = ObbMethod::from_name(method).ok_or_else(|| {
        value_error(format!(
            "method: unknown OBB method {method:?}; expected one of {}",
            names(ObbMethod::ALL.map(ObbMethod::name))
        ))
    })?;
    let b = build(py, points, |p| obb_of(p, m))?;
    tuple(
        py,
        [arr(py, v3(b.center)), mat(py, b.axes)?, arr(py, v3(b.half))],
    )
}

/// `points (N, 3)` → `(dim, vertices (M, 3), faces (F, 3) u32, planes (P, 4), input_index
/// (M,) u32)`, each plane as `(nx, ny, nz, d)`.
pub fn bound_hull<'py>(py: Python<'py>, points: &Any<'py>) -> Obj<'py> {
    let h = build(py, points, quickhull)?;
    let planes: Vec<T> = h
        .planes
        .iter()
        .flat_map(|p| [p.normal.x, p.normal.y, p.normal.z, p.d])
        .collect();
    let np = h.planes.len();
    let dim = (h.dim as u32).into_pyobject(py)?.into_any();
    tuple(
        py,
        [
            dim,
            mat(py, h.vertices.iter().copied())?,
            idx(py, &h.faces)?,
            planes.into_pyarray(py).reshape([np, 4])?.into_any(),
            arr(py, h.input_index),
        ],
    )
}

// ---------------------------------------------------------------------------------------------
// Measures
// ---------------------------------------------------------------------------------------------

/// A bounding volume rebuilt from the arrays of a Python result object.
pub enum Body {
    /// An AABB.
    Aabb(Aabb),
    /// A sphere.
    Sphere(Sphere),
    /// An OBB.
    Obb(Obb),
    /// A 6-DOP.
    K6(Kdop<3>),
    /// A 14-DOP.
    K14(Kdop<7>),
    /// An 18-DOP.
    K18(Kdop<9>),
    /// A 26-DOP.
    K26(Kdop<13>),
    /// A convex hull.
    Hull(Hull),
}

impl Body {
    /// The body as a measurable convex set.
    pub fn measure(&self) -> &dyn Measure {
        match self {
            Body::Aabb(b) => b,
            Body::Sphere(b) => b,
            Body::Obb(b) => b,
            Body::K6(b) => b,
            Body::K14(b) => b,
            Body::K18(b) => b,
            Body::K26(b) => b,
            Body::Hull(b) => b,
        }
    }
}

/// A fixed-size row of values from argument `name`.
fn fixed<const W: usize>(args: &Bound<'_, PyTuple>, at: usize, name: &str) -> PyResult<[T; W]> {
    let x = args.get_item(at)?;
    let x = input::<T>(&x, "bv")?;
    let shape = x.shape();
    if shape.iter().product::<usize>() != W {
        return Err(value_error(format!(
            "bv: {name} must hold {W} values, got shape {shape:?}"
        )));
    }
    let r = x.rows(shape)?;
    let mut a = [0.0 as T; W];
    a.copy_from_slice(r.data);
    Ok(a)
}

/// Values of a `(rows, W)` array argument, flat.
fn flat<'py>(
    args: &Bound<'py, PyTuple>,
    at: usize,
    name: &str,
    w: usize,
) -> PyResult<(Vec<T>, usize)> {
    let x = args.get_item(at)?;
    let x = input::<T>(&x, "bv")?;
    let shape = x.shape().to_vec();
    if shape.len() != 2 || shape[1] != w {
        return Err(value_error(format!(
            "bv: {name} must have shape (M, {w}), got {shape:?}"
        )));
    }
    let r = x.rows(&[w])?;
    Ok((r.data.to_vec(), shape[0]))
}

fn geom_error(e: isect::GeomError) -> PyErr {
    value_error(format!("bv: {e}"))
}

fn kdop_body<const N: usize>(lo: &[T], hi: &[T]) -> PyResult<Kdop<N>> {
    let mut a = [0.0 as T; N];
    let mut b = [0.0 as T; N];
    a.copy_from_slice(lo);
    b.copy_from_slice(hi);
    Kdop::<N>::new(a, b).map_err(geom_error)
}

/// Rebuilds a body of `kind` (`"aabb"`, `"sphere"`, `"obb"`, `"kdop"`, `"hull"`) from its
/// arrays, validated by the library's constructors.
pub fn body(kind: &str, args: &Bound<'_, PyTuple>) -> PyResult<Body> {
    let v = |a: [T; 3]| Vec3::new(a[0], a[1], a[2]);
    match kind {
        "aabb" => {
            let lo = fixed::<3>(args, 0, "min")?;
            let hi = fixed::<3>(args, 1, "max")?;
            Ok(Body::Aabb(Aabb::new(v(lo), v(hi)).map_err(geom_error)?))
        }
        "sphere" => {
            let c = fixed::<3>(args, 0, "center")?;
            let [r] = fixed::<1>(args, 1, "radius")?;
            Ok(Body::Sphere(Sphere::new(v(c), r).map_err(geom_error)?))
        }
        "obb" => {
            let c = fixed::<3>(args, 0, "center")?;
            let a = fixed::<9>(args, 1, "axes")?;
            let h = fixed::<3>(args, 2, "half")?;
            let axes = [
                Vec3::new(a[0], a[1], a[2]),
                Vec3::new(a[3], a[4], a[5]),
                Vec3::new(a[6], a[7], a[8]),
            ];
            Ok(Body::Obb(Obb::new(v(c), axes, v(h)).map_err(geom_error)?))
        }
        "obb_f32" => {
            // A float32 box measured in this twin: its axes pass the float32 rule of
            // `Obb::new` (orthonormal to float32 precision), then widen exactly.
            let get = |at: usize, name: &str, n: usize| -> PyResult<Vec<f32>> {
                let x = args.get_item(at)?;
                let x = input::<f32>(&x, "bv")?;
                let r = x.rows(x.shape())?;
                if r.data.len() != n {
                    return Err(value_error(format!("bv: {name} must hold {n} values")));
                }
                Ok(r.data.to_vec())
            };
            let (c, a, h) = (get(0, "center", 3)?, get(1, "axes", 9)?, get(2, "half", 3)?);
            let f = |i: usize, x: &[f32]| glam::Vec3A::new(x[i], x[i + 1], x[i + 2]);
            let o = isect::f32::geom::Obb::new(f(0, &c), [f(0, &a), f(3, &a), f(6, &a)], f(0, &h))
                .map_err(geom_error)?;
            let w = |v: glam::Vec3A| Vec3::new(v.x as T, v.y as T, v.z as T);
            Ok(Body::Obb(Obb {
                center: w(o.center),
                axes: o.axes.map(w),
                half: w(o.half),
            }))
        }
        "kdop" => {
            let lo = input::<T>(&args.get_item(0)?, "bv")?;
            let hi = input::<T>(&args.get_item(1)?, "bv")?;
            let (lo, hi) = (
                lo.rows(&[lo.shape().iter().product()])?,
                hi.rows(hi.shape())?,
            );
            if lo.data.len() != hi.data.len() {
                return Err(value_error("bv: k-DOP min and max differ in length".into()));
            }
            match lo.data.len() {
                3 => Ok(Body::K6(kdop_body(lo.data, hi.data)?)),
                7 => Ok(Body::K14(kdop_body(lo.data, hi.data)?)),
                9 => Ok(Body::K18(kdop_body(lo.data, hi.data)?)),
                13 => Ok(Body::K26(kdop_body(lo.data, hi.data)?)),
                w => Err(value_error(format!(
                    "bv: a k-DOP has 3, 7, 9 or 13 slabs, got {w}"
                ))),
            }
        }
        "hull" => {
            let dim: u8 = args.get_item(0)?.extract()?;
            let (vs, m) = flat(args, 1, "vertices", 3)?;
            let faces: Vec<[u32; 3]> = {
                let f = args.get_item(2)?;
                let f = f
                    .extract::<numpy::PyReadonlyArray2<'_, u32>>()
                    .map_err(|_| value_error("bv: faces must be a (F, 3) uint32 array".into()))?;
                let s = f.as_slice().map_err(|_| {
                    value_error("bv: faces must be a C-contiguous (F, 3) uint32 array".into())
                })?;
                if f.shape()[1] != 3 {
                    return Err(value_error("bv: faces must have shape (F, 3)".into()));
                }
                s.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect()
            };
            if let Some(bad) = faces.iter().flatten().find(|&&i| i as usize >= m) {
                return Err(value_error(format!(
                    "bv: a face uses vertex {bad}, but the hull has {m} vertices"
                )));
            }
            let (ps, _) = flat(args, 3, "planes", 4)?;
            let planes = ps
                .chunks_exact(4)
                .map(|c| Plane {
                    normal: Vec3::new(c[0], c[1], c[2]),
                    d: c[3],
                })
                .collect();
            let index: Vec<u32> = {
                let x = args.get_item(4)?;
                let x = x
                    .extract::<numpy::PyReadonlyArray1<'_, u32>>()
                    .map_err(|_| {
                        value_error("bv: input_index must be a (M,) uint32 array".into())
                    })?;
                x.as_slice()
                    .map_err(|_| value_error("bv: input_index must be C-contiguous".into()))?
                    .to_vec()
            };
            if !vs.iter().chain(&ps).all(|x| x.is_finite()) {
                return Err(value_error("bv: hull values must be finite".into()));
            }
            Ok(Body::Hull(Hull {
                dim,
                vertices: vs
                    .chunks_exact(3)
                    .map(|c| Vec3::new(c[0], c[1], c[2]))
                    .collect(),
                input_index: index,
                faces,
                planes,
            }))
        }
        other => Err(value_error(format!(
            "bv: not a bounding volume of isect (kind {other:?})"
        ))),
    }
}

/// `(volume, area, mean_width)` of a body.
pub fn bound_measures<'py>(py: Python<'py>, kind: &str, args: &Bound<'py, PyTuple>) -> Obj<'py> {
    let b = body(kind, args)?;
    let (v, a, w) = py.allow_threads(|| {
        let m = b.measure();
        (m.volume(), m.area(), m.mean_width())
    });
    Ok(PyTuple::new(py, [v as f64, a as f64, w as f64])?.into_any())
}

/// `(point, ray, plane)`: the relative hit probabilities of `inner` given `outer`.
pub fn bound_hit_probability<'py>(
    py: Python<'py>,
    inner_kind: &str,
    inner: &Bound<'py, PyTuple>,
    outer_kind: &str,
    outer: &Bound<'py, PyTuple>,
) -> Obj<'py> {
    let a = body(inner_kind, inner)?;
    let b = body(outer_kind, outer)?;
    let h = py.allow_threads(|| relative_hit_probability(a.measure(), b.measure()));
    Ok(PyTuple::new(py, [h.point as f64, h.ray as f64, h.plane as f64])?.into_any())
}
