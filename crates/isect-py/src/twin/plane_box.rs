//! `plane_box`: which side of a plane an AABB, an OBB or a sphere lies (RTR4 §22.10).

use super::dec::{Aabbs, Obbs, Planes, Spheres};
use super::m::query::plane_box as q;
use super::{classes, inputs, Obj};
use pyo3::prelude::*;

type Any<'py> = Bound<'py, PyAny>;

macro_rules! vs_aabb {
    ($name:ident, $f:path) => {
        /// Planes against boxes given by corners.
        pub fn $name<'py>(
            py: Python<'py>,
            normals: &Any<'py>,
            d: &Any<'py>,
            box_min: &Any<'py>,
            box_max: &Any<'py>,
        ) -> Obj<'py> {
            inputs!(normals, d, box_min, box_max);
            let dec = (Planes::new(&normals, &d)?, Aabbs::new(&box_min, &box_max)?);
            classes(py, &dec, |(p, b)| $f(&p, &b))
        }
    };
}

macro_rules! vs_obb {
    ($name:ident, $f:path) => {
        /// Planes against oriented boxes.
        pub fn $name<'py>(
            py: Python<'py>,
            normals: &Any<'py>,
            d: &Any<'py>,
            centers: &Any<'py>,
            axes: &Any<'py>,
            halves: &Any<'py>,
        ) -> Obj<'py> {
            inputs!(normals, d, centers, axes, halves);
            let dec = (
                Planes::new(&normals, &d)?,
                Obbs::new(&centers, &axes, &halves)?,
            );
            classes(py, &dec, |(p, b)| $f(&p, &b))
        }
    };
}

macro_rules! vs_sphere {
    ($name:ident, $f:path) => {
        /// Planes against spheres.
        pub fn $name<'py>(
            py: Python<'py>,
            normals: &Any<'py>,
            d: &Any<'py>,
            centers: &Any<'py>,
            radii: &Any<'py>,
        ) -> Obj<'py> {
            inputs!(normals, d, centers, radii);
            let dec = (Planes::new(&normals, &d)?, Spheres::new(&centers, &radii)?);
            classes(py, &dec, |(p, s)| $f(&p, &s))
        }
    };
}

vs_aabb!(plane_box_plane_aabb, q::plane_aabb);
vs_aabb!(plane_box_plane_aabb_exact, q::plane_aabb_exact);
vs_obb!(plane_box_plane_obb, q::plane_obb);
vs_obb!(plane_box_plane_obb_exact, q::plane_obb_exact);
vs_sphere!(plane_box_plane_sphere, q::plane_sphere);
vs_sphere!(plane_box_plane_sphere_exact, q::plane_sphere_exact);
