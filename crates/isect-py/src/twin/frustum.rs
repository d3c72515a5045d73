//! `frustum`: view-frustum classification of spheres, AABBs and OBBs, plane by plane and
//! exact, and the point test (RTR4 §22.14). A frustum comes from a view-projection matrix
//! (`Frustum::from_view_projection_rect`).

use super::dec::{Aabbs, Frusta, Obbs, Points, Spheres};
use super::m::geom::Frustum;
use super::m::query::frustum as q;
use super::{classes, col, depth_range, inputs, tuple, Obj, T};
use crate::arrays::{decoded_len, map, opt_input, value_error, Cached, Input};
use numpy::{IntoPyArray, PyArrayMethods};
use pyo3::prelude::*;

type Any<'py> = Bound<'py, PyAny>;

/// The optional screen rectangle: both or neither.
pub fn rect<'a, 'py>(
    lo: &'a Option<Input<'py, T>>,
    hi: &'a Option<Input<'py, T>>,
) -> PyResult<Option<(&'a Input<'py, T>, &'a Input<'py, T>)>> {
    match (lo, hi) {
        (None, None) => Ok(None),
        (Some(a), Some(b)) => Ok(Some((a, b))),
        _ => Err(value_error(
            "ndc_min and ndc_max go together: give both or neither".into(),
        )),
    }
}

/// Extracts `view_proj`, `ndc_min`, `ndc_max`, `depth` and builds the frusta decoder.
macro_rules! frusta {
    ($view_proj:ident, $ndc_min:ident, $ndc_max:ident, $depth:ident) => {
        let $view_proj = crate::arrays::input::<T>($view_proj, "view_proj")?;
        let $ndc_min = opt_input::<T>($ndc_min, "ndc_min")?;
        let $ndc_max = opt_input::<T>($ndc_max, "ndc_max")?;
        let $view_proj = Cached::new(Frusta::new(
            &$view_proj,
            depth_range($depth)?,
            rect(&$ndc_min, &$ndc_max)?,
        )?);
    };
}

macro_rules! vs_sphere {
    ($name:ident, $f:path) => {
        /// Frusta against spheres.
        #[allow(clippy::too_many_arguments)]
        pub fn $name<'py>(
            py: Python<'py>,
            view_proj: &Any<'py>,
            ndc_min: &Any<'py>,
            ndc_max: &Any<'py>,
            depth: &Any<'py>,
            centers: &Any<'py>,
            radii: &Any<'py>,
        ) -> Obj<'py> {
            frusta!(view_proj, ndc_min, ndc_max, depth);
            inputs!(centers, radii);
            classes(
                py,
                &(view_proj, Spheres::new(&centers, &radii)?),
                |(f, s)| $f(&f, &s),
            )
        }
    };
}

macro_rules! vs_aabb {
    ($name:ident, $f:path) => {
        /// Frusta against boxes given by corners.
        #[allow(clippy::too_many_arguments)]
        pub fn $name<'py>(
            py: Python<'py>,
            view_proj: &Any<'py>,
            ndc_min: &Any<'py>,
            ndc_max: &Any<'py>,
            depth: &Any<'py>,
            box_min: &Any<'py>,
            box_max: &Any<'py>,
        ) -> Obj<'py> {
            frusta!(view_proj, ndc_min, ndc_max, depth);
            inputs!(box_min, box_max);
            classes(
                py,
                &(view_proj, Aabbs::new(&box_min, &box_max)?),
                |(f, b)| $f(&f, &b),
            )
        }
    };
}

macro_rules! vs_obb {
    ($name:ident, $f:path) => {
        /// Frusta against oriented boxes.
        #[allow(clippy::too_many_arguments)]
        pub fn $name<'py>(
            py: Python<'py>,
            view_proj: &Any<'py>,
            ndc_min: &Any<'py>,
            ndc_max: &Any<'py>,
            depth: &Any<'py>,
            centers: &Any<'py>,
            axes: &Any<'py>,
            halves: &Any<'py>,
        ) -> Obj<'py> {
            frusta!(view_proj, ndc_min, ndc_max, depth);
            inputs!(centers, axes, halves);
            classes(
                py,
                &(view_proj, Obbs::new(&centers, &axes, &halves)?),
                |(f, b)| $f(&f, &b),
            )
        }
    };
}

vs_sphere!(frustum_frustum_sphere, q::frustum_sphere);
vs_sphere!(frustum_frustum_sphere_exact, q::frustum_sphere_exact);
vs_aabb!(frustum_frustum_aabb, q::frustum_aabb);
vs_aabb!(frustum_frustum_aabb_exact, q::frustum_aabb_exact);
vs_obb!(frustum_frustum_obb, q::frustum_obb);
vs_obb!(frustum_frustum_obb_exact, q::frustum_obb_exact);

/// Points in the closed frustum (exact).
pub fn frustum_frustum_point<'py>(
    py: Python<'py>,
    view_proj: &Any<'py>,
    ndc_min: &Any<'py>,
    ndc_max: &Any<'py>,
    depth: &Any<'py>,
    points: &Any<'py>,
) -> Obj<'py> {
    frusta!(view_proj, ndc_min, ndc_max, depth);
    inputs!(points);
    col(py, &(view_proj, Points::new(&points)?), |(f, p)| {
        q::frustum_point(&f, p)
    })
}

/// The frusta themselves: `(normals (N, 6, 3), d (N, 6), corners (N, 8, 3))`, planes in the
/// order left, right, bottom, top, near, far with outward normals; corner `k` has bit 0 = x
/// (left/right), bit 1 = y (bottom/top), bit 2 = z (near/far).
pub fn frustum_from_view_projection<'py>(
    py: Python<'py>,
    view_proj: &Any<'py>,
    ndc_min: &Any<'py>,
    ndc_max: &Any<'py>,
    depth: &Any<'py>,
) -> Obj<'py> {
    frusta!(view_proj, ndc_min, ndc_max, depth);
    let n = decoded_len(&view_proj)?;
    type N6 = [[T; 3]; 6];
    type D6 = [T; 6];
    type C8 = [[T; 3]; 8];
    let (nn, dd, cc) = py
        .allow_threads(|| {
            map::<_, (Vec<N6>, Vec<D6>, Vec<C8>)>(n, &view_proj, |f: Frustum| {
                (
                    f.planes.map(|p| p.normal.to_array()),
                    f.planes.map(|p| p.d),
                    f.corners.map(|c| c.to_array()),
                )
            })
        })
        .map_err(value_error)?;
    let nn: Vec<T> = nn
        .iter()
        .flat_map(|r| r.iter().flatten().copied())
        .collect();
    let dd: Vec<T> = dd.iter().flatten().copied().collect();
    let cc: Vec<T> = cc
        .iter()
        .flat_map(|r| r.iter().flatten().copied())
        .collect();
    let nn = nn.into_pyarray(py).reshape([n, 6, 3])?.into_any();
    let dd = dd.into_pyarray(py).reshape([n, 6])?.into_any();
    let cc = cc.into_pyarray(py).reshape([n, 8, 3])?.into_any();
    tuple(py, [nn, dd, cc])
}
