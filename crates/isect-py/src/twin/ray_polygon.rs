//! `ray_polygon`: the crossings and winding-number tests against one planar polygon, and
//! their 2D forms (RTR4 §22.9).

use super::dec::{v3, Points2, Rays};
use super::m::geom::{Plane, Polygon};
use super::m::query::ray_polygon as q;
use super::{col, hits, inputs, Obj, One, T};
use crate::arrays::{opt_input, value_error, Cached, Input};
use pyo3::prelude::*;

type Any<'py> = Bound<'py, PyAny>;

/// The vertex rows of an `(M, W)` array (one polygon), every value finite.
fn vertex_rows<const W: usize>(x: &Input<'_, T>) -> PyResult<Vec<[T; W]>> {
    if x.shape().len() != 2 || x.shape()[1] != W {
        return Err(value_error(format!(
            "{}: expected shape (M, {W}) for the M vertices of one polygon, got shape {:?}",
            x.name(),
            x.shape()
        )));
    }
    let r = x.finite_rows(&[W])?;
    Ok((0..r.n).map(|i| r.arr::<W>(i)).collect())
}

/// The polygon of `vertices (M, 3)`, with its plane from Newell's method (`Polygon::new`) or,
/// when given, `plane_normal (3,)`, `plane_d ()` (`Polygon::with_plane`).
fn polygon(
    vertices: &Input<'_, T>,
    plane_normal: &Any<'_>,
    plane_d: &Any<'_>,
) -> PyResult<Polygon> {
    let verts: Vec<_> = vertex_rows::<3>(vertices)?.into_iter().map(v3).collect();
    let pn = opt_input::<T>(plane_normal, "plane_normal")?;
    let pd = opt_input::<T>(plane_d, "plane_d")?;
    let made = match (&pn, &pd) {
        (None, None) => Polygon::new(verts),
        (Some(n), Some(d)) => {
            let (n, d) = (n.finite_rows(&[3])?, d.finite_rows(&[])?);
            if n.n != 1 || d.n != 1 {
                return Err(value_error(
                    "plane_normal, plane_d: expected shapes (3,) and () (one plane)".into(),
                ));
            }
            Polygon::with_plane(
                verts,
                Plane {
                    normal: v3(n.arr::<3>(0)),
                    d: d.at(0),
                },
            )
        }
        _ => {
            return Err(value_error(
                "plane_normal and plane_d go together: give both or neither".into(),
            ))
        }
    };
    made.map_err(|e| value_error(format!("vertices: {e}")))
}

macro_rules! ray_poly {
    ($name:ident, $f:path) => {
        /// Rays against one polygon.
        #[allow(clippy::too_many_arguments)]
        pub fn $name<'py>(
            py: Python<'py>,
            origins: &Any<'py>,
            dirs: &Any<'py>,
            vertices: &Any<'py>,
            plane_normal: &Any<'py>,
            plane_d: &Any<'py>,
            t_min: &Any<'py>,
            t_max: &Any<'py>,
        ) -> Obj<'py> {
            inputs!(origins, dirs, vertices, t_min, t_max);
            let poly = polygon(&vertices, plane_normal, plane_d)?;
            let d = (
                Cached::new(Rays::new(&origins, &dirs, &t_min, &t_max)?),
                One(&poly),
            );
            hits(py, &d, |(r, p)| $f(&r, p))
        }
    };
}

ray_poly!(ray_polygon_crossings, q::crossings);
ray_poly!(ray_polygon_winding_number, q::winding_number);

/// 2D points against one outline: even-odd, closed.
pub fn ray_polygon_point_in_polygon_crossings<'py>(
    py: Python<'py>,
    points: &Any<'py>,
    vertices: &Any<'py>,
) -> Obj<'py> {
    inputs!(points, vertices);
    let verts = vertex_rows::<2>(&vertices)?;
    let d = (Points2::new(&points)?, One(&verts));
    col(py, &d, |(p, v)| q::point_in_polygon_crossings(p, v))
}

/// 2D winding numbers of one outline around points.
pub fn ray_polygon_winding_number_2d<'py>(
    py: Python<'py>,
    points: &Any<'py>,
    vertices: &Any<'py>,
) -> Obj<'py> {
    inputs!(points, vertices);
    let verts = vertex_rows::<2>(&vertices)?;
    let d = (Points2::new(&points)?, One(&verts));
    col(py, &d, |(p, v)| q::winding_number_2d(p, v))
}
