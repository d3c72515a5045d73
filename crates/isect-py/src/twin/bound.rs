//! Bounding volumes of a point set (RTR4 §22.3) and their measures (§22.4), in this twin's
//! precision.
//!
//! `src/bound.rs` hands over the borrowed `points` array (read in place; a mesh's referenced
//! vertices already picked out by the Python layer), and the constructions here return the
//! finished frozen result objects (`isect.Sphere`, …) with read-only arrays, so a call costs
//! one pass of the library over the points plus a fixed cost of a few tenths of a µs (the
//! array read in place, the result object and its small arrays). The library's errors
//! (`BoundError`) become a `ValueError` that names `points`. Inputs of at least
//! [`RELEASE_GIL_AT`] points are bounded with the GIL released.

// `as f64` is a conversion in the f32 twin and a no-op in the f64 one.
#![allow(clippy::unnecessary_cast)]

use super::m::bound::aabb::{aabb as aabb_of, kdop as kdop_of, KdopExtremes};
use super::m::bound::hull::{quickhull, Hull};
use super::m::bound::measure::{relative_hit_probability, Measure};
use super::m::bound::obb::{obb as obb_of, ObbMethod};
use super::m::bound::sphere::{bounding_sphere as sphere_of, SphereMethod};
use super::m::geom::{Aabb, Kdop, Obb, Plane, Sphere};
use super::m::Vec3;
use super::{Obj, T};
use crate::arrays::{input, value_error};
use crate::bound::{frozen, np_scalar, Registry, Shape, View};
use isect::BoundError;
use numpy::PyUntypedArrayMethods;
use pyo3::intern;
use pyo3::prelude::*;
use pyo3::types::PyTuple;

type Any<'py> = Bound<'py, PyAny>;

/// Point sets at least this large are bounded with the GIL released (other Python threads
/// run meanwhile); smaller ones keep it, since releasing and taking it back costs about as
/// much as bounding a few hundred points.
pub const RELEASE_GIL_AT: usize = 4096;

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

/// `data` (rows of three values) as this twin's vectors, read in place when the vector type
/// is three packed scalars (`DVec3`), else copied (`Vec3A` is 16 bytes).
fn with_vectors<R>(data: &[T], f: impl FnOnce(&[Vec3]) -> R) -> R {
    const PACKED: bool = std::mem::size_of::<Vec3>() == 3 * std::mem::size_of::<T>()
        && std::mem::align_of::<Vec3>() <= std::mem::align_of::<T>();
    let n = data.len() / 3;
    if PACKED {
        // SAFETY: when PACKED holds, `Vec3` is glam's `DVec3`, a `#[repr(C)]` struct of
        // exactly the three scalars `x, y, z` (size 3·8, alignment 8): `n` such vectors are
        // the first `3n` scalars of `data`, which is aligned for `T` and outlives the borrow.
        let v = unsafe { std::slice::from_raw_parts(data.as_ptr().cast::<Vec3>(), n) };
        f(v)
    } else {
        let v: Vec<Vec3> = data
            .chunks_exact(3)
            .map(|c| Vec3::new(c[0], c[1], c[2]))
            .collect();
        f(&v)
    }
}

/// Runs a construction over the `(N, 3)` array `points`: checks the shape and that there is
/// at least one point, then bounds them (with the GIL released for large inputs, which the
/// view holds a rust-numpy borrow for).
fn build<R: Send>(
    py: Python<'_>,
    points: &View<'_, T>,
    f: impl FnOnce(&[Vec3]) -> Result<R, BoundError> + Send,
) -> PyResult<R> {
    let rows = match points.shape() {
        Shape::Rows(r) => *r,
        Shape::Other(shape) => {
            return Err(value_error(format!(
                "points: expected an (N, 3) array of points, got shape {shape:?}"
            )))
        }
    };
    if rows == 0 {
        return Err(value_error(
            "points: no points (N = 0); a bounding volume needs at least one".into(),
        ));
    }
    let data = points.values();
    let run = || with_vectors(data, |p| f(p).map_err(|e| bound_error(e, p)));
    if points.releases_gil() {
        py.allow_threads(run)
    } else {
        run()
    }
}

/// A read-only `(3,)` array.
fn v3<'py>(py: Python<'py>, v: Vec3) -> Any<'py> {
    frozen(py, &[3], &v.to_array())
}

/// `points (N, 3)` → `isect.Aabb(min, max)`.
pub fn bound_aabb<'py>(py: Python<'py>, reg: &Registry, points: &View<'py, T>) -> Obj<'py> {
    let b = build(py, points, aabb_of)?;
    reg.make(
        py,
        &reg.aabb,
        &[
            (intern!(py, "min"), v3(py, b.min)),
            (intern!(py, "max"), v3(py, b.max)),
        ],
    )
}

fn kdop_object<'py, const N: usize>(
    py: Python<'py>,
    reg: &Registry,
    k: usize,
    x: KdopExtremes<N>,
) -> Obj<'py> {
    reg.make(
        py,
        &reg.kdop,
        &[
            (intern!(py, "k"), k.into_pyobject(py)?.into_any()),
            (intern!(py, "min"), frozen(py, &[N], &x.kdop.min)),
            (intern!(py, "max"), frozen(py, &[N], &x.kdop.max)),
            (intern!(py, "min_index"), frozen(py, &[N], &x.min_index)),
            (intern!(py, "max_index"), frozen(py, &[N], &x.max_index)),
        ],
    )
}

/// `points (N, 3)`, `k` in 6/14/18/26 → `isect.Kdop(k, min, max, min_index, max_index)`.
pub fn bound_kdop<'py>(
    py: Python<'py>,
    reg: &Registry,
    points: &View<'py, T>,
    k: usize,
) -> Obj<'py> {
    match k {
        6 => kdop_object(py, reg, k, build(py, points, kdop_of::<3>)?),
        14 => kdop_object(py, reg, k, build(py, points, kdop_of::<7>)?),
        18 => kdop_object(py, reg, k, build(py, points, kdop_of::<9>)?),
        26 => kdop_object(py, reg, k, build(py, points, kdop_of::<13>)?),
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

/// `points (N, 3)`, the index of a method in `SphereMethod::ALL` → `isect.Sphere(center,
/// radius, method)`.
pub fn bound_sphere<'py>(
    py: Python<'py>,
    reg: &Registry,
    points: &View<'py, T>,
    method: usize,
) -> Obj<'py> {
    let (Some(&m), Some(name)) = (SphereMethod::ALL.get(method), reg.sphere_names.get(method))
    else {
        return Err(value_error(format!(
            "method: unknown bounding-sphere method; expected one of {}",
            names(SphereMethod::ALL.map(SphereMethod::name))
        )));
    };
    let s = build(py, points, |p| sphere_of(p, m))?;
    reg.make(
        py,
        &reg.sphere,
        &[
            (intern!(py, "center"), v3(py, s.center)),
            (intern!(py, "radius"), np_scalar::<T>(py, s.radius)?),
            (intern!(py, "method"), name.bind(py).clone().into_any()),
        ],
    )
}

/// `points (N, 3)`, the index of a method in `ObbMethod::ALL` → `isect.Obb(center, axes,
/// half, method)`, `axes[k]` the k-th axis.
pub fn bound_obb<'py>(
    py: Python<'py>,
    reg: &Registry,
    points: &View<'py, T>,
    method: usize,
) -> Obj<'py> {
    let (Some(&m), Some(name)) = (ObbMethod::ALL.get(method), reg.obb_names.get(method)) else {
        return Err(value_error(format!(
            "method: unknown OBB method; expected one of {}",
            names(ObbMethod::ALL.map(ObbMethod::name))
        )));
    };
    let b = build(py, points, |p| obb_of(p, m))?;
    let axes: Vec<T> = b.axes.iter().flat_map(|a| a.to_array()).collect();
    reg.make(
        py,
        &reg.obb,
        &[
            (intern!(py, "center"), v3(py, b.center)),
            (intern!(py, "axes"), frozen(py, &[3, 3], &axes)),
            (intern!(py, "half"), v3(py, b.half)),
            (intern!(py, "method"), name.bind(py).clone().into_any()),
        ],
    )
}

/// `points (N, 3)` → `isect.Hull(dim, vertices (M, 3), faces (F, 3) u32, planes (P, 4),
/// input_index (M,) u32)`, each plane as `(nx, ny, nz, d)`.
pub fn bound_hull<'py>(py: Python<'py>, reg: &Registry, points: &View<'py, T>) -> Obj<'py> {
    let h = build(py, points, quickhull)?;
    let planes: Vec<T> = h
        .planes
        .iter()
        .flat_map(|p| [p.normal.x, p.normal.y, p.normal.z, p.d])
        .collect();
    let verts: Vec<T> = h.vertices.iter().flat_map(|v| v.to_array()).collect();
    let faces: Vec<u32> = h.faces.iter().flatten().copied().collect();
    let (nv, nf, np) = (h.vertices.len(), h.faces.len(), h.planes.len());
    reg.make(
        py,
        &reg.hull,
        &[
            (
                intern!(py, "dim"),
                (h.dim as u32).into_pyobject(py)?.into_any(),
            ),
            (intern!(py, "vertices"), frozen(py, &[nv, 3], &verts)),
            (intern!(py, "faces"), frozen(py, &[nf, 3], &faces)),
            (intern!(py, "planes"), frozen(py, &[np, 4], &planes)),
            (
                intern!(py, "input_index"),
                frozen(py, &[h.input_index.len()], &h.input_index),
            ),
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
