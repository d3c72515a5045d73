//! `aabb_aabb`: overlap of two closed boxes (RTR4 §22.13.3).

use super::dec::{Aabbs, Points};
use super::m::batch;
use super::m::geom::Aabb;
use super::m::query::aabb_aabb as q;
use super::m::Vec3;
use super::{arr, batch_pairs, col, inputs, Obj, T};
use crate::arrays::{bad_row, decoded_len, first_bad, run_chunks, value_error, Decode, Rows};
use pyo3::prelude::*;

type Any<'py> = Bound<'py, PyAny>;

/// Min/max form. With batching on (the default) it runs the SIMD row drivers
/// `batch::aabb_aabb_pairs_rows` / `batch::aabb_aabb_rows` straight on the `(N, 3)` arrays
/// (comparisons only, the same answers as `query::aabb_aabb::overlap`; they also report
/// whether every box is valid, so the input is read once); mixed broadcasting of a box's
/// two corners goes through the slice drivers on decoded boxes instead.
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
    let rows = [
        a_min.rows(&[3])?,
        a_max.rows(&[3])?,
        b_min.rows(&[3])?,
        b_max.rows(&[3])?,
    ];
    if let Some(r) = overlap_rows(py, &a, &b, &rows) {
        return r;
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

/// Which row driver serves a call (by the inputs' row counts).
#[derive(Clone, Copy)]
enum RowsMode {
    /// Every corner array has the common length: pairs.
    Pairs,
    /// `a` is one box (both corners one row) against the `b` rows.
    AOne,
    /// `b` is one box against the `a` rows.
    BOne,
}

/// `3·len` values of rows `base..base + len` (empty when out of range, which the driver then
/// refuses).
#[inline(always)]
fn rows3<'r>(r: &'r Rows<'_, T>, base: usize, len: usize) -> &'r [T] {
    r.data.get(3 * base..3 * (base + len)).unwrap_or(&[])
}

/// The row-driver path of [`aabb_aabb_overlap`], or `None` when the corner arrays broadcast
/// in a way it does not serve (one corner of a side broadcast, the other not) or the CPU has
/// no vector backend.
fn overlap_rows<'py>(
    py: Python<'py>,
    a: &Aabbs<'_>,
    b: &Aabbs<'_>,
    r: &[Rows<'_, T>; 4],
) -> Option<Obj<'py>> {
    let both = (a, b);
    let n = match decoded_len(&both) {
        Ok(n) => n,
        Err(e) => return Some(Err(e)),
    };
    // Without a vector backend the row drivers run row by row, slower than the slice
    // drivers on decoded boxes: keep those there.
    if batch::best_backend() == batch::Backend::Scalar {
        return None;
    }
    let full = |x: &Rows<'_, T>| x.n == n && x.width == 3;
    let one = |x: &Rows<'_, T>| x.n == 1 && x.width == 3;
    let mode = if r.iter().all(full) {
        RowsMode::Pairs
    } else if one(&r[0]) && one(&r[1]) && full(&r[2]) && full(&r[3]) {
        RowsMode::AOne
    } else if full(&r[0]) && full(&r[1]) && one(&r[2]) && one(&r[3]) {
        RowsMode::BOne
    } else {
        return None;
    };
    let (abox, a_ok) = a.get(0);
    let (bbox, b_ok) = b.get(0);
    let res = py.allow_threads(|| {
        run_chunks::<(Vec<bool>,)>(n, |base, out| {
            let len = out.len();
            let ok = match mode {
                RowsMode::Pairs => batch::aabb_aabb_pairs_rows(
                    rows3(&r[0], base, len),
                    rows3(&r[1], base, len),
                    rows3(&r[2], base, len),
                    rows3(&r[3], base, len),
                    out,
                ),
                // Closed interval overlap is symmetric in its two boxes.
                RowsMode::AOne => batch::aabb_aabb_rows(
                    &abox,
                    rows3(&r[2], base, len),
                    rows3(&r[3], base, len),
                    out,
                )
                .map(|v| v & a_ok),
                RowsMode::BOne => batch::aabb_aabb_rows(
                    &bbox,
                    rows3(&r[0], base, len),
                    rows3(&r[1], base, len),
                    out,
                )
                .map(|v| v & b_ok),
            };
            if ok == Ok(true) {
                None
            } else {
                first_bad(&both, base, len).or(Some(base))
            }
        })
    });
    Some(match res {
        Ok((out,)) => Ok(arr(py, out)),
        Err(i) => Err(value_error(bad_row(&both, i))),
    })
}
