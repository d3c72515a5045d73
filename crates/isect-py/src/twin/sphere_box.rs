//! `sphere_box`: sphere/AABB by Arvo's method and Larsson et al.'s variants, sphere/OBB, and
//! the exact siblings (RTR4 §22.13.2).

use super::dec::{Aabbs, Obbs, Spheres};
use super::m::batch;
use super::m::geom::{Aabb, Sphere};
use super::m::query::sphere_box as q;
use super::m::Vec3;
use super::{batch_pairs, col, inputs, Obj};
use pyo3::prelude::*;

type Any<'py> = Bound<'py, PyAny>;

macro_rules! vs_aabb {
    ($name:ident, $f:path) => {
        /// Spheres against boxes given by corners.
        pub fn $name<'py>(
            py: Python<'py>,
            centers: &Any<'py>,
            radii: &Any<'py>,
            box_min: &Any<'py>,
            box_max: &Any<'py>,
        ) -> Obj<'py> {
            inputs!(centers, radii, box_min, box_max);
            let d = (
                Spheres::new(&centers, &radii)?,
                Aabbs::new(&box_min, &box_max)?,
            );
            col(py, &d, |(s, b)| $f(&s, &b))
        }
    };
}

/// Arvo's test. With batching on (the default) it runs the SIMD slice drivers
/// `batch::sphere_aabb_pairs_many` / `batch::sphere_aabb_many`, which evaluate exactly the
/// arithmetic of `query::sphere_box::arvo` (its prescribed form), so the answers are the same.
pub fn sphere_box_arvo<'py>(
    py: Python<'py>,
    centers: &Any<'py>,
    radii: &Any<'py>,
    box_min: &Any<'py>,
    box_max: &Any<'py>,
) -> Obj<'py> {
    inputs!(centers, radii, box_min, box_max);
    let (s, b) = (
        Spheres::new(&centers, &radii)?,
        Aabbs::new(&box_min, &box_max)?,
    );
    if !crate::use_batch() {
        return col(py, &(s, b), |(s, b)| q::arvo(&s, &b));
    }
    let zs = Sphere {
        center: Vec3::ZERO,
        radius: 0.0,
    };
    let zb = Aabb {
        min: Vec3::ZERO,
        max: Vec3::ZERO,
    };
    batch_pairs(py, &s, &b, zs, zb, |s, s_one, b, _, out| {
        if s_one {
            batch::sphere_aabb_many(&s[0], b, out).is_ok()
        } else {
            batch::sphere_aabb_pairs_many(s, b, out).is_ok()
        }
    })
}

vs_aabb!(sphere_box_quick_reject, q::quick_reject);
vs_aabb!(sphere_box_branchless, q::branchless);
vs_aabb!(sphere_box_sphere_aabb_exact, q::sphere_aabb_exact);

macro_rules! vs_obb {
    ($name:ident, $f:path) => {
        /// Spheres against oriented boxes.
        pub fn $name<'py>(
            py: Python<'py>,
            centers: &Any<'py>,
            radii: &Any<'py>,
            box_centers: &Any<'py>,
            box_axes: &Any<'py>,
            box_halves: &Any<'py>,
        ) -> Obj<'py> {
            inputs!(centers, radii, box_centers, box_axes, box_halves);
            let d = (
                Spheres::new(&centers, &radii)?,
                Obbs::new(&box_centers, &box_axes, &box_halves)?,
            );
            col(py, &d, |(s, b)| $f(&s, &b))
        }
    };
}

vs_obb!(sphere_box_sphere_obb, q::sphere_obb);
vs_obb!(sphere_box_sphere_obb_exact, q::sphere_obb_exact);
