//! `ray_sphere`: the algebraic and geometric solutions and the exact decision (RTR4 §22.6).

use super::dec::{Rays, Spheres};
use super::m::query::ray_sphere as q;
use super::{col, hits, inputs, intervals, Obj};
use crate::arrays::Cached;
use pyo3::prelude::*;

type Any<'py> = Bound<'py, PyAny>;

macro_rules! rs {
    ($name:ident, $out:ident, $f:path) => {
        /// Rays against spheres.
        #[allow(clippy::too_many_arguments)]
        pub fn $name<'py>(
            py: Python<'py>,
            origins: &Any<'py>,
            dirs: &Any<'py>,
            centers: &Any<'py>,
            radii: &Any<'py>,
            t_min: &Any<'py>,
            t_max: &Any<'py>,
        ) -> Obj<'py> {
            inputs!(origins, dirs, centers, radii, t_min, t_max);
            let d = (
                Cached::new(Rays::new(&origins, &dirs, &t_min, &t_max)?),
                Spheres::new(&centers, &radii)?,
            );
            $out(py, &d, |(r, s)| $f(&r, &s))
        }
    };
}

rs!(ray_sphere_algebraic, hits, q::algebraic);
rs!(
    ray_sphere_algebraic_interval,
    intervals,
    q::algebraic_interval
);
rs!(ray_sphere_geometric, hits, q::geometric);
rs!(ray_sphere_intersects_exact, col, q::intersects_exact);
