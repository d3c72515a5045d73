//! `triangle_triangle`: Guigue–Devillers (exact), Möller's interval test, and the
//! intersection set (RTR4 §22.11).

use super::dec::Tris;
use super::m::query::triangle_triangle as q;
use super::m::Vec3;
use super::{arr, col, inputs, tuple, Obj, T};
use crate::arrays::{decoded_len, map, value_error};
use numpy::{IntoPyArray, PyArrayMethods};
use pyo3::prelude::*;

type Any<'py> = Bound<'py, PyAny>;

/// Exact overlap of pairs of closed triangles.
pub fn triangle_triangle_guigue_devillers<'py>(
    py: Python<'py>,
    a: &Any<'py>,
    b: &Any<'py>,
) -> Obj<'py> {
    inputs!(a, b);
    col(py, &(Tris::new(&a)?, Tris::new(&b)?), |(a, b)| {
        q::guigue_devillers(&a, &b)
    })
}

/// Möller's interval-overlap test (float, not exact).
pub fn triangle_triangle_moller<'py>(py: Python<'py>, a: &Any<'py>, b: &Any<'py>) -> Obj<'py> {
    inputs!(a, b);
    col(py, &(Tris::new(&a)?, Tris::new(&b)?), |(a, b)| {
        q::moller(&a, &b)
    })
}

/// Kind codes of [`triangle_triangle_intersection`].
pub const NONE: i8 = 0;
/// A single point.
pub const POINT: i8 = 1;
/// A segment.
pub const SEGMENT: i8 = 2;
/// A coplanar convex polygon (1 to 6 vertices).
pub const POLYGON: i8 = 3;

/// Most points an intersection set has (a coplanar overlap of two triangles is a hexagon at
/// most).
const MAX_POINTS: usize = 6;

/// The set two triangles share, per pair: `(kind int8 (N,), points (N, 6, 3), count int8
/// (N,))` with unused point rows NaN.
pub fn triangle_triangle_intersection<'py>(
    py: Python<'py>,
    a: &Any<'py>,
    b: &Any<'py>,
) -> Obj<'py> {
    inputs!(a, b);
    let d = (Tris::new(&a)?, Tris::new(&b)?);
    let n = decoded_len(&d)?;
    type Pts = [[T; 3]; MAX_POINTS];
    let (kind, pts, count) = py
        .allow_threads(|| {
            map::<_, (Vec<i8>, Vec<Pts>, Vec<i8>)>(n, &d, |(a, b)| {
                let mut p: Pts = [[T::NAN; 3]; MAX_POINTS];
                let mut put = |vs: &[Vec3]| {
                    for (slot, v) in p.iter_mut().zip(vs) {
                        *slot = v.to_array();
                    }
                    vs.len().min(MAX_POINTS)
                };
                let (k, c) = match q::intersection(&a, &b) {
                    None => (NONE, 0),
                    Some(q::TriangleIntersection::Point(v)) => (POINT, put(&[v])),
                    Some(q::TriangleIntersection::Segment(s)) => (SEGMENT, put(&[s.a, s.b])),
                    Some(q::TriangleIntersection::Coplanar(vs)) => (POLYGON, put(&vs)),
                };
                (k, p, c as i8)
            })
        })
        .map_err(value_error)?;
    let flat: Vec<T> = pts
        .iter()
        .flat_map(|p| p.iter().flatten().copied())
        .collect();
    let pts = flat.into_pyarray(py).reshape([n, MAX_POINTS, 3])?;
    tuple(py, [arr(py, kind), pts.into_any(), arr(py, count)])
}
