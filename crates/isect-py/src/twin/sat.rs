//! `sat`: the general separating axis test over AABBs, OBBs, triangles, convex polyhedra and
//! frusta, conservative and exact (RTR4 §22.2, §22.13).
//!
//! The Python layer describes each side as a kind and its arrays; the pairs run through
//! `sat::overlap::<dyn SatShape, dyn SatShape>` so one body serves all 25 combinations.

use super::dec::{v3, Aabbs, Frusta, Obbs, Points, Tris};
use super::m::geom::{Aabb, ConvexPolyhedron, Frustum, Obb, Plane, Triangle};
use super::m::query::sat as q;
use super::m::query::sat::SatShape;
use super::{arr, col, depth_range, tuple, Obj, T};
use crate::arrays::{decoded_len, map, opt_input, value_error, Cached, Decode, Input};
use numpy::{PyReadonlyArrayDyn, PyReadwriteArrayDyn, PyUntypedArrayMethods};
use pyo3::prelude::*;

type Any<'py> = Bound<'py, PyAny>;

/// One convex polyhedron from `normals (P, 3)`, `d (P,)` (the half-spaces `n·x + d ≤ 0`,
/// normals as given), optional `vertices (M, 3)` and `edges (E, 2)` (indices into vertices):
/// `ConvexPolyhedron::from_planes` plus the listed corners.
pub fn polyhedron(
    normals: &Input<'_, T>,
    d: &Input<'_, T>,
    vertices: Option<&Input<'_, T>>,
    edges: &Any<'_>,
) -> PyResult<ConvexPolyhedron> {
    let two_d = |x: &Input<'_, T>, w: usize| {
        if x.shape().len() == 2 && x.shape()[1] == w {
            Ok(())
        } else {
            Err(value_error(format!(
                "{}: expected shape (M, {w}) for one polyhedron, got {:?}",
                x.name(),
                x.shape()
            )))
        }
    };
    two_d(normals, 3)?;
    let (nr, dr) = (normals.finite_rows(&[3])?, d.finite_rows(&[])?);
    if dr.n != nr.n || d.shape().len() != 1 {
        return Err(value_error(format!(
            "{}: expected shape ({},) to match {}, got {:?}",
            d.name(),
            nr.n,
            normals.name(),
            d.shape()
        )));
    }
    let planes: Vec<Plane> = (0..nr.n)
        .map(|i| Plane {
            normal: v3(nr.arr::<3>(i)),
            d: dr.at(i),
        })
        .collect();
    if let Some(i) = planes.iter().position(|p| p.normal == super::m::Vec3::ZERO) {
        return Err(value_error(format!(
            "{}: row {i} is the zero vector; a plane normal must be non-zero",
            normals.name()
        )));
    }
    let mut poly = ConvexPolyhedron::from_planes(planes)
        .map_err(|e| value_error(format!("{}: {e}", normals.name())))?;
    if let Some(v) = vertices {
        two_d(v, 3)?;
        let vr = v.finite_rows(&[3])?;
        poly.vertices = (0..vr.n).map(|i| v3(vr.arr::<3>(i))).collect();
    }
    if !edges.is_none() {
        let e: PyReadonlyArrayDyn<'_, i64> = edges
            .extract()
            .map_err(|_| value_error("edges: expected an integer array of shape (E, 2)".into()))?;
        let shape = e.shape();
        if shape.len() != 2 || shape[1] != 2 {
            return Err(value_error(format!(
                "edges: expected shape (E, 2), got {shape:?}"
            )));
        }
        let flat = e
            .as_slice()
            .map_err(|_| value_error("edges: array must be C-contiguous".into()))?;
        let m = poly.vertices.len() as i64;
        if let Some(k) = flat.iter().position(|&x| !(0..m).contains(&x)) {
            return Err(value_error(format!(
                "edges: row {} refers to vertex {}, but there are {m} vertices",
                k / 2,
                flat[k]
            )));
        }
        poly.edges = flat.chunks(2).map(|p| [p[0] as u32, p[1] as u32]).collect();
    }
    Ok(poly)
}

/// One side of a SAT query, decoded per row.
#[allow(clippy::large_enum_variant)] // one per call
pub enum SatIn<'a> {
    /// Boxes by corners.
    Aabb(Aabbs<'a>),
    /// Oriented boxes.
    Obb(Obbs<'a>),
    /// Triangles.
    Tri(Tris<'a>),
    /// One polyhedron for every row.
    Poly(&'a ConvexPolyhedron),
    /// Frusta.
    Frustum(Cached<Frusta<'a>>),
}

/// One row's shape.
#[derive(Clone, Copy)]
#[allow(clippy::large_enum_variant)] // a stack value per row; boxing would allocate per row
pub enum SatVal<'a> {
    /// A box.
    Aabb(Aabb),
    /// An oriented box.
    Obb(Obb),
    /// A triangle.
    Tri(Triangle),
    /// The polyhedron.
    Poly(&'a ConvexPolyhedron),
    /// A frustum.
    Frustum(Frustum),
}

impl SatVal<'_> {
    /// The shape as a trait object.
    pub fn shape(&self) -> &dyn SatShape {
        match self {
            SatVal::Aabb(x) => x,
            SatVal::Obb(x) => x,
            SatVal::Tri(x) => x,
            SatVal::Poly(x) => *x,
            SatVal::Frustum(x) => x,
        }
    }
}

impl<'a> Decode for SatIn<'a> {
    type Out = SatVal<'a>;
    fn lens(&self, out: &mut Vec<(&'static str, usize)>) {
        match self {
            SatIn::Aabb(d) => d.lens(out),
            SatIn::Obb(d) => d.lens(out),
            SatIn::Tri(d) => d.lens(out),
            SatIn::Poly(_) => {}
            SatIn::Frustum(d) => d.lens(out),
        }
    }
    #[inline]
    fn get(&self, i: usize) -> (SatVal<'a>, bool) {
        match self {
            SatIn::Aabb(d) => {
                let (x, ok) = d.get(i);
                (SatVal::Aabb(x), ok)
            }
            SatIn::Obb(d) => {
                let (x, ok) = d.get(i);
                (SatVal::Obb(x), ok)
            }
            SatIn::Tri(d) => {
                let (x, ok) = d.get(i);
                (SatVal::Tri(x), ok)
            }
            SatIn::Poly(p) => (SatVal::Poly(p), true),
            SatIn::Frustum(d) => {
                let (x, ok) = d.get(i);
                (SatVal::Frustum(x), ok)
            }
        }
    }
    fn diagnose(&self, i: usize) -> Option<String> {
        match self {
            SatIn::Aabb(d) => d.diagnose(i),
            SatIn::Obb(d) => d.diagnose(i),
            SatIn::Tri(d) => d.diagnose(i),
            SatIn::Poly(_) => None,
            SatIn::Frustum(d) => d.diagnose(i),
        }
    }
}

/// The argument names of each kind, prefixed by the side (`a.` or `b.`).
fn names(side: usize, kind: &str) -> PyResult<&'static [&'static str]> {
    const A: [&[&str]; 5] = [
        &["a.box_min", "a.box_max"],
        &["a.centers", "a.axes", "a.halves"],
        &["a.tris"],
        &["a.normals", "a.d", "a.vertices", "a.edges"],
        &["a.view_proj", "a.ndc_min", "a.ndc_max", "a.depth"],
    ];
    const B: [&[&str]; 5] = [
        &["b.box_min", "b.box_max"],
        &["b.centers", "b.axes", "b.halves"],
        &["b.tris"],
        &["b.normals", "b.d", "b.vertices", "b.edges"],
        &["b.view_proj", "b.ndc_min", "b.ndc_max", "b.depth"],
    ];
    let k = match kind {
        "aabb" => 0,
        "obb" => 1,
        "triangle" => 2,
        "polyhedron" => 3,
        "frustum" => 4,
        _ => {
            return Err(value_error(format!(
            "unknown SAT shape kind {kind:?}: expected aabb, obb, triangle, polyhedron or frustum"
        )))
        }
    };
    Ok(if side == 0 { A[k] } else { B[k] })
}

/// The arrays of one side (optional ones `None`), and the extra non-array arguments.
struct Side<'py> {
    kind: String,
    inputs: Vec<Option<Input<'py, T>>>,
    args: Vec<Bound<'py, PyAny>>,
}

fn side<'py>(which: usize, kind: &Any<'py>, args: &Any<'py>) -> PyResult<Side<'py>> {
    let kind: String = kind.extract()?;
    let args: Vec<Bound<'py, PyAny>> = args.extract()?;
    let names = names(which, &kind)?;
    if args.len() != names.len() {
        return Err(value_error(format!(
            "{kind}: expected {} arguments, got {}",
            names.len(),
            args.len()
        )));
    }
    let mut inputs = Vec::new();
    for (x, name) in args.iter().zip(names) {
        let array = !(name.ends_with(".depth") || name.ends_with(".edges"));
        inputs.push(if array {
            opt_input::<T>(x, name)?
        } else {
            None
        });
    }
    Ok(Side { kind, inputs, args })
}

fn need<'a, 'py>(x: &'a Option<Input<'py, T>>, what: &str) -> PyResult<&'a Input<'py, T>> {
    x.as_ref()
        .ok_or_else(|| value_error(format!("{what} is required")))
}

fn decoder<'a>(s: &'a Side<'_>, poly: Option<&'a ConvexPolyhedron>) -> PyResult<SatIn<'a>> {
    let x = &s.inputs;
    Ok(match s.kind.as_str() {
        "aabb" => SatIn::Aabb(Aabbs::new(
            need(&x[0], "box_min")?,
            need(&x[1], "box_max")?,
        )?),
        "obb" => SatIn::Obb(Obbs::new(
            need(&x[0], "centers")?,
            need(&x[1], "axes")?,
            need(&x[2], "halves")?,
        )?),
        "triangle" => SatIn::Tri(Tris::new(need(&x[0], "tris")?)?),
        "polyhedron" => SatIn::Poly(poly.ok_or_else(|| value_error("polyhedron missing".into()))?),
        _ => {
            let rect = super::frustum::rect(&x[1], &x[2])?;
            let f = Frusta::new(need(&x[0], "view_proj")?, depth_range(&s.args[3])?, rect)?;
            SatIn::Frustum(Cached::new(f))
        }
    })
}

fn poly_of(s: &Side<'_>) -> PyResult<Option<ConvexPolyhedron>> {
    if s.kind != "polyhedron" {
        return Ok(None);
    }
    let x = &s.inputs;
    polyhedron(
        need(&x[0], "normals")?,
        need(&x[1], "d")?,
        x[2].as_ref(),
        &s.args[3],
    )
    .map(Some)
}

/// SAT overlap of row pairs of two shape sides; `exact` picks `overlap_exact`.
pub fn sat_overlap<'py>(
    py: Python<'py>,
    a_kind: &Any<'py>,
    a_args: &Any<'py>,
    b_kind: &Any<'py>,
    b_args: &Any<'py>,
    exact: bool,
) -> Obj<'py> {
    let (a, b) = (side(0, a_kind, a_args)?, side(1, b_kind, b_args)?);
    let (pa, pb) = (poly_of(&a)?, poly_of(&b)?);
    let d = (decoder(&a, pa.as_ref())?, decoder(&b, pb.as_ref())?);
    if exact {
        col(py, &d, |(x, y)| {
            q::overlap_exact::<dyn SatShape, dyn SatShape>(x.shape(), y.shape())
        })
    } else {
        col(py, &d, |(x, y)| {
            q::overlap::<dyn SatShape, dyn SatShape>(x.shape(), y.shape())
        })
    }
}

/// Axis kind codes of [`sat_separating_axis`] and of the cache rows.
pub const AXIS_NONE: i8 = 0;
/// A face normal of the first shape (`i`).
pub const AXIS_FACE_A: i8 = 1;
/// A face normal of the second shape (`i`).
pub const AXIS_FACE_B: i8 = 2;
/// Edge `i` of the first × edge `j` of the second.
pub const AXIS_EDGES: i8 = 3;
/// Completion axis `i`.
pub const AXIS_EXTRA: i8 = 4;

/// `(kind, i, j)` of an axis.
fn axis_code(a: Option<q::SatAxis>) -> (i8, u32, u32) {
    match a {
        None => (AXIS_NONE, 0, 0),
        Some(q::SatAxis::FaceA(i)) => (AXIS_FACE_A, i, 0),
        Some(q::SatAxis::FaceB(i)) => (AXIS_FACE_B, i, 0),
        Some(q::SatAxis::Edges(i, j)) => (AXIS_EDGES, i, j),
        Some(q::SatAxis::Extra(i)) => (AXIS_EXTRA, i, 0),
    }
}

/// The axis of a code (`None` for an unknown kind or an index out of `u32`).
fn axis_of(kind: i64, i: i64, j: i64) -> Option<Option<q::SatAxis>> {
    let (i, j) = (u32::try_from(i).ok()?, u32::try_from(j).ok()?);
    match kind {
        0 => Some(None),
        1 => Some(Some(q::SatAxis::FaceA(i))),
        2 => Some(Some(q::SatAxis::FaceB(i))),
        3 => Some(Some(q::SatAxis::Edges(i, j))),
        4 => Some(Some(q::SatAxis::Extra(i))),
        _ => None,
    }
}

/// The first separating axis of the candidate set per row pair: `(separated, kind, i, j)`.
pub fn sat_separating_axis<'py>(
    py: Python<'py>,
    a_kind: &Any<'py>,
    a_args: &Any<'py>,
    b_kind: &Any<'py>,
    b_args: &Any<'py>,
) -> Obj<'py> {
    let (a, b) = (side(0, a_kind, a_args)?, side(1, b_kind, b_args)?);
    let (pa, pb) = (poly_of(&a)?, poly_of(&b)?);
    let d = (decoder(&a, pa.as_ref())?, decoder(&b, pb.as_ref())?);
    let n = decoded_len(&d)?;
    let (sep, kind, i, j) = py
        .allow_threads(|| {
            map::<_, (Vec<bool>, Vec<i8>, Vec<u32>, Vec<u32>)>(n, &d, |(x, y)| {
                let ax = q::separating_axis::<dyn SatShape, dyn SatShape>(x.shape(), y.shape());
                let (k, i, j) = axis_code(ax);
                (ax.is_some(), k, i, j)
            })
        })
        .map_err(value_error)?;
    tuple(py, [arr(py, sep), arr(py, kind), arr(py, i), arr(py, j)])
}

/// Whether each given axis separates the row pair.
pub fn sat_separated_on_axis<'py>(
    py: Python<'py>,
    a_kind: &Any<'py>,
    a_args: &Any<'py>,
    b_kind: &Any<'py>,
    b_args: &Any<'py>,
    axes: &Any<'py>,
) -> Obj<'py> {
    let (a, b) = (side(0, a_kind, a_args)?, side(1, b_kind, b_args)?);
    let (pa, pb) = (poly_of(&a)?, poly_of(&b)?);
    let axes = crate::arrays::input::<T>(axes, "axes")?;
    let d = (
        decoder(&a, pa.as_ref())?,
        decoder(&b, pb.as_ref())?,
        Points::new(&axes)?,
    );
    col(py, &d, |(x, y, l)| {
        q::separated_on_axis::<dyn SatShape, dyn SatShape>(x.shape(), y.shape(), l)
    })
}

/// The per-pair caches of [`sat_overlap_cached`]: an `int64 (N, 5)` array of rows
/// `[kind, i, j, hits, misses]`.
struct CacheRows<'a> {
    data: &'a [i64],
}

impl Decode for CacheRows<'_> {
    type Out = q::SatCache;
    fn lens(&self, out: &mut Vec<(&'static str, usize)>) {
        out.push(("cache", self.data.len() / 5));
    }
    fn get(&self, i: usize) -> (q::SatCache, bool) {
        let r = self.data.get(5 * i..5 * i + 5).unwrap_or(&[-1, 0, 0, 0, 0]);
        match axis_of(r[0], r[1], r[2]) {
            Some(last_axis) if r[3] >= 0 && r[4] >= 0 => (
                q::SatCache {
                    last_axis,
                    hits: r[3] as u64,
                    misses: r[4] as u64,
                },
                true,
            ),
            _ => (q::SatCache::default(), false),
        }
    }
    fn diagnose(&self, i: usize) -> Option<String> {
        (!self.get(i).1).then(|| {
            format!(
                "cache: row {i} is not a cache row [kind 0..=4, i >= 0, j >= 0, hits >= 0, misses >= 0]: {:?}",
                self.data.get(5 * i..5 * i + 5).unwrap_or(&[])
            )
        })
    }
}

/// SAT overlap with temporal coherence: row `k` starts from the axis in `cache[k]` and
/// writes back the axis the test found and its counters (only when every row was valid).
pub fn sat_overlap_cached<'py>(
    py: Python<'py>,
    a_kind: &Any<'py>,
    a_args: &Any<'py>,
    b_kind: &Any<'py>,
    b_args: &Any<'py>,
    cache: &Any<'py>,
) -> Obj<'py> {
    let (a, b) = (side(0, a_kind, a_args)?, side(1, b_kind, b_args)?);
    let (pa, pb) = (poly_of(&a)?, poly_of(&b)?);
    let d = (decoder(&a, pa.as_ref())?, decoder(&b, pb.as_ref())?);
    let n = decoded_len(&d)?;
    let mut cache: PyReadwriteArrayDyn<'py, i64> = cache.extract().map_err(|_| {
        value_error(
            "cache: expected a writable int64 array of shape (N, 5) (isect.sat_cache(N))".into(),
        )
    })?;
    if cache.shape() != [n, 5] {
        return Err(value_error(format!(
            "cache: expected shape ({n}, 5), one row per pair, got {:?}",
            cache.shape()
        )));
    }
    let new = {
        let data = cache
            .as_slice()
            .map_err(|_| value_error("cache: array must be C-contiguous".into()))?;
        let all = (&d, CacheRows { data });
        let (hit, rows) = py
            .allow_threads(|| {
                map::<_, (Vec<bool>, Vec<[i64; 5]>)>(n, &all, |((x, y), mut c)| {
                    let r = q::overlap_cached::<dyn SatShape, dyn SatShape>(
                        x.shape(),
                        y.shape(),
                        &mut c,
                    );
                    let (k, i, j) = axis_code(c.last_axis);
                    (
                        r,
                        [k as i64, i as i64, j as i64, c.hits as i64, c.misses as i64],
                    )
                })
            })
            .map_err(value_error)?;
        (hit, rows)
    };
    let out = cache
        .as_slice_mut()
        .map_err(|_| value_error("cache: array must be C-contiguous".into()))?;
    for (dst, src) in out.chunks_exact_mut(5).zip(&new.1) {
        dst.copy_from_slice(src);
    }
    Ok(arr(py, new.0))
}

/// The first array among the arguments (for the dtype dispatch).
pub fn first_array<'py>(args: &Any<'py>) -> PyResult<Bound<'py, PyAny>> {
    let v: Vec<Bound<'py, PyAny>> = args.extract()?;
    v.into_iter()
        .next()
        .ok_or_else(|| value_error("a SAT shape needs its arrays".into()))
}
