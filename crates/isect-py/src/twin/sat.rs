//! `sat`: the general separating axis test over AABBs, OBBs, triangles, convex polyhedra and
//! frusta, conservative and exact (RTR4 §22.2, §22.13).
//!
//! The Python layer describes each side as a kind and its arrays; the pairs run through
//! `sat::overlap::<dyn SatShape, dyn SatShape>` so one body serves all 25 combinations.

use super::dec::{v3, Aabbs, Frusta, Obbs, Tris};
use super::m::geom::{Aabb, ConvexPolyhedron, Frustum, Obb, Plane, Triangle};
use super::m::query::sat as q;
use super::m::query::sat::SatShape;
use super::{col, depth_range, Obj, T};
use crate::arrays::{opt_input, value_error, Cached, Decode, Input};
use numpy::{PyReadonlyArrayDyn, PyUntypedArrayMethods};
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

/// The first array among the arguments (for the dtype dispatch).
pub fn first_array<'py>(args: &Any<'py>) -> PyResult<Bound<'py, PyAny>> {
    let v: Vec<Bound<'py, PyAny>> = args.extract()?;
    v.into_iter()
        .next()
        .ok_or_else(|| value_error("a SAT shape needs its arrays".into()))
}
