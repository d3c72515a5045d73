//! `aabb_aabb`: overlap of two closed boxes (RTR4 §22.13.3).

use super::dec::{Aabbs, Points};
use super::m::batch;
use super::m::geom::Aabb;
use super::m::query::aabb_aabb as q;
use super::m::Vec3;
use super::{batch_pairs, col, inputs, Obj};
use pyo3::prelude::*;

type Any<'py> = Bound<'py, PyAny>;

/// Min/max form. With batching on (the default) it runs the SIMD slice drivers
/// `batch::aabb_aabb_pairs_many` / `batch::aabb_aabb_many` (comparisons only, the same
/// answers as `query::aabb_aabb::overlap`).
pub fn aabb_aabb_overlap<'py>(
    py: Python<'py>,
    a_min: &Any<'py>,
    a_max: &Any<'py>,
    b_min: &Any<'py>,
    b_max: &Any<'py>,
) -> Obj<'py> {
    inputs!(a_min, a_max, b_min, b_max);
    let (a, b) = (Aabbs::new(&a_min, &a_max)?, Aabbs::new(&b_min, &b_max)?);
    if !crate::use_batch() {
        return col(py, &(a, b), |(a, b)| q::overlap(&a, &b));
    }
    let z = Aabb {
        min: Vec3::ZERO,
        max: Vec3::ZERO,
    };
    batch_pairs(py, &a, &b, z, z, |a, a_one, b, b_one, out| {
        if a_one {
            batch::aabb_aabb_many(&a[0], b, out).is_ok()
        } else if b_one {
            // Closed interval overlap is symmetric in its two boxes.
            batch::aabb_aabb_many(&b[0], a, out).is_ok()
        } else {
            batch::aabb_aabb_pairs_many(a, b, out).is_ok()
        }
    })
}

/// Centre/half-extent form.
pub fn aabb_aabb_overlap_center_half<'py>(
    py: Python<'py>,
    a_centers: &Any<'py>,
    a_halves: &Any<'py>,
    b_centers: &Any<'py>,
    b_halves: &Any<'py>,
) -> Obj<'py> {
    inputs!(a_centers, a_halves, b_centers, b_halves);
    let d = (
        (Points::new(&a_centers)?, Points::non_negative(&a_halves)?),
        (Points::new(&b_centers)?, Points::non_negative(&b_halves)?),
    );
    col(py, &d, |((ca, ha), (cb, hb))| {
        q::overlap_center_half(ca, ha, cb, hb)
    })
}
