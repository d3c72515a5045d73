//! `triangle_box`: triangle/AABB overlap by the 13-axis separating axis test (RTR4 §22.12).

use super::dec::{Aabbs, Tris};
use super::m::query::triangle_box as q;
use super::{col, inputs, Obj};
use pyo3::prelude::*;

type Any<'py> = Bound<'py, PyAny>;

macro_rules! pair {
    ($name:ident, $f:path) => {
        /// Triangles against boxes given by corners.
        pub fn $name<'py>(
            py: Python<'py>,
            tris: &Any<'py>,
            box_min: &Any<'py>,
            box_max: &Any<'py>,
        ) -> Obj<'py> {
            inputs!(tris, box_min, box_max);
            let d = (Tris::new(&tris)?, Aabbs::new(&box_min, &box_max)?);
            col(py, &d, |(t, b)| $f(&t, &b))
        }
    };
}

pair!(triangle_box_sat, q::sat);
pair!(triangle_box_sat_exact, q::sat_exact);
