//! `kdop_kdop`: the slab test of two k-DOPs of one kind, plain and translated (RTR4
//! §22.13.4). `K` comes from the arrays' width: 3, 7, 9 or 13 slabs.

use super::dec::{Kdops, Points};
use super::m::query::kdop_kdop as q;
use super::{col, inputs, Obj, T};
use crate::arrays::{value_error, Input};
use pyo3::prelude::*;

type Any<'py> = Bound<'py, PyAny>;

/// The slab count `N = K/2` of a k-DOP argument, or the error naming it.
pub fn slabs(x: &Input<'_, T>) -> PyResult<usize> {
    let (_, w) = x.rows_any_width()?;
    match w {
        3 | 7 | 9 | 13 => Ok(w),
        _ => Err(value_error(format!(
            "{}: a k-DOP has 3, 7, 9 or 13 slabs (K = 6, 14, 18, 26), got rows of {w} values",
            x.name()
        ))),
    }
}

/// Runs `$body` with the const `$n` set to the slab count `$w` (already checked).
macro_rules! with_slabs {
    ($w:expr, |$n:ident| $body:expr) => {
        match $w {
            3 => {
                const $n: usize = 3;
                $body
            }
            7 => {
                const $n: usize = 7;
                $body
            }
            9 => {
                const $n: usize = 9;
                $body
            }
            _ => {
                const $n: usize = 13;
                $body
            }
        }
    };
}
pub(crate) use with_slabs;

/// Pairs of k-DOPs, slab test.
pub fn kdop_kdop_overlap<'py>(
    py: Python<'py>,
    a_min: &Any<'py>,
    a_max: &Any<'py>,
    b_min: &Any<'py>,
    b_max: &Any<'py>,
) -> Obj<'py> {
    inputs!(a_min, a_max, b_min, b_max);
    let w = slabs(&a_min)?;
    with_slabs!(w, |N| {
        let d = (
            Kdops::<N>::new(&a_min, &a_max)?,
            Kdops::<N>::new(&b_min, &b_max)?,
        );
        col(py, &d, |(a, b)| q::overlap(&a, &b))
    })
}

macro_rules! translated {
    ($name:ident, $f:path) => {
        /// Pairs of k-DOPs, `b` translated by `offsets`.
        pub fn $name<'py>(
            py: Python<'py>,
            a_min: &Any<'py>,
            a_max: &Any<'py>,
            b_min: &Any<'py>,
            b_max: &Any<'py>,
            offsets: &Any<'py>,
        ) -> Obj<'py> {
            inputs!(a_min, a_max, b_min, b_max, offsets);
            let w = slabs(&a_min)?;
            with_slabs!(w, |N| {
                let d = (
                    Kdops::<N>::new(&a_min, &a_max)?,
                    Kdops::<N>::new(&b_min, &b_max)?,
                    Points::new(&offsets)?,
                );
                col(py, &d, |(a, b, o)| $f(&a, &b, o))
            })
        }
    };
}

translated!(kdop_kdop_overlap_translated, q::overlap_translated);
translated!(
    kdop_kdop_overlap_translated_exact,
    q::overlap_translated_exact
);
