//! `sphere_sphere`: overlap of two closed balls (RTR4 §22.13.1).

use super::dec::Spheres;
use super::m::query::sphere_sphere as q;
use super::{col, inputs, Obj};
use pyo3::prelude::*;

type Any<'py> = Bound<'py, PyAny>;

macro_rules! pair {
    ($name:ident, $f:path) => {
        /// Pairs of spheres.
        pub fn $name<'py>(
            py: Python<'py>,
            a_centers: &Any<'py>,
            a_radii: &Any<'py>,
            b_centers: &Any<'py>,
            b_radii: &Any<'py>,
        ) -> Obj<'py> {
            inputs!(a_centers, a_radii, b_centers, b_radii);
            let d = (
                Spheres::new(&a_centers, &a_radii)?,
                Spheres::new(&b_centers, &b_radii)?,
            );
            col(py, &d, |(a, b)| $f(&a, &b))
        }
    };
}

pair!(sphere_sphere_overlap, q::overlap);
pair!(sphere_sphere_overlap_exact, q::overlap_exact);
