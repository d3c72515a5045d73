//! `obb_obb`: the 15-axis separating axis test (RTR4 §22.13.5).

use super::dec::Obbs;
use super::m::query::obb_obb as q;
use super::{col, inputs, Obj};
use pyo3::prelude::*;

type Any<'py> = Bound<'py, PyAny>;

macro_rules! pair {
    ($name:ident, $f:path) => {
        /// Pairs of oriented boxes.
        #[allow(clippy::too_many_arguments)]
        pub fn $name<'py>(
            py: Python<'py>,
            a_centers: &Any<'py>,
            a_axes: &Any<'py>,
            a_halves: &Any<'py>,
            b_centers: &Any<'py>,
            b_axes: &Any<'py>,
            b_halves: &Any<'py>,
        ) -> Obj<'py> {
            inputs!(a_centers, a_axes, a_halves, b_centers, b_axes, b_halves);
            let d = (
                Obbs::new(&a_centers, &a_axes, &a_halves)?,
                Obbs::new(&b_centers, &b_axes, &b_halves)?,
            );
            col(py, &d, |(a, b)| $f(&a, &b))
        }
    };
}

pair!(obb_obb_sat, q::sat);
pair!(obb_obb_sat_exact, q::sat_exact);
