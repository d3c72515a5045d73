//! `ray_box`: slabs for AABBs (conservative, and exact), OBBs, k-DOPs and convex polyhedra,
//! and the ray slope method (RTR4 §22.7).

use super::dec::{Aabbs, Kdops, Obbs, Rays};
use super::kdop_kdop::slabs;
use super::m::batch;
use super::m::geom::{Aabb, Ray};
use super::m::query::ray_box as q;
use super::m::Vec3;
use super::{arr, col, hits, inputs, intervals, tuple, Obj, One, BLOCK, T};
use crate::arrays::{
    bad_row, decode_block, decoded_len, first_bad, run_chunks, value_error, Cached, Mapped, Rows,
};
use pyo3::prelude::*;

type Any<'py> = Bound<'py, PyAny>;

macro_rules! vs_aabb {
    ($name:ident, $out:ident, $f:path) => {
        /// Rays against boxes given by corners.
        #[allow(clippy::too_many_arguments)]
        pub fn $name<'py>(
            py: Python<'py>,
            origins: &Any<'py>,
            dirs: &Any<'py>,
            box_min: &Any<'py>,
            box_max: &Any<'py>,
            t_min: &Any<'py>,
            t_max: &Any<'py>,
        ) -> Obj<'py> {
            inputs!(origins, dirs, box_min, box_max, t_min, t_max);
            let d = (
                Cached::new(Rays::new(&origins, &dirs, &t_min, &t_max)?),
                Aabbs::new(&box_min, &box_max)?,
            );
            $out(py, &d, |(r, b)| $f(&r, &b))
        }
    };
}

/// The slab rule. One ray against many boxes runs the SIMD row driver `batch::ray_aabb_rows`
/// straight on the `(N, 3)` corner arrays (the same rule bit for bit, the boxes' validity
/// checked in the same pass, the answers written into the result arrays); when only one of
/// the two corner arrays broadcasts, the slice driver `batch::ray_aabb_many` on decoded
/// boxes.
#[allow(clippy::too_many_arguments)]
pub fn ray_box_slabs<'py>(
    py: Python<'py>,
    origins: &Any<'py>,
    dirs: &Any<'py>,
    box_min: &Any<'py>,
    box_max: &Any<'py>,
    t_min: &Any<'py>,
    t_max: &Any<'py>,
) -> Obj<'py> {
    inputs!(origins, dirs, box_min, box_max, t_min, t_max);
    let rays = Cached::new(Rays::new(&origins, &dirs, &t_min, &t_max)?);
    let boxes = Aabbs::new(&box_min, &box_max)?;
    if let (Some(&(ray, ok)), true) = (rays.single(), crate::use_batch()) {
        if !ok {
            return Err(value_error(bad_row(&rays, 0)));
        }
        let (lo, hi) = (box_min.rows(&[3])?, box_max.rows(&[3])?);
        // Without a vector backend the row driver runs row by row, slower than the slice
        // driver on decoded boxes.
        let vector = batch::best_backend() != batch::Backend::Scalar;
        if vector && lo.n == hi.n && lo.width == 3 && hi.width == 3 {
            return many_rows(py, ray, &boxes, &lo, &hi);
        }
        return many(py, ray, &boxes);
    }
    hits(py, &(rays, boxes), |(r, b)| q::slabs(&r, &b))
}

/// Rows per call of the row driver inside a chunk: the outputs just written are still in L1
/// when the misses' `t` is turned into NaN.
const ROWS_BLOCK: usize = 1024;

/// One ray against every box by the row driver, reading the corner rows in place; the
/// driver's validity flag replaces a separate check, and misses get NaN.
fn many_rows<'py>(
    py: Python<'py>,
    ray: Ray,
    boxes: &Aabbs<'_>,
    lo: &Rows<'_, T>,
    hi: &Rows<'_, T>,
) -> Obj<'py> {
    let n = decoded_len(boxes)?;
    let r = py.allow_threads(|| {
        run_chunks::<(Vec<bool>, Vec<T>)>(n, |base, (h, t)| {
            let mut ok = true;
            for (j, (h, t)) in h
                .chunks_mut(ROWS_BLOCK)
                .zip(t.chunks_mut(ROWS_BLOCK))
                .enumerate()
            {
                let (b0, len) = (base + j * ROWS_BLOCK, h.len());
                let (mn, mx) = (rows3(lo.data, b0, len), rows3(hi.data, b0, len));
                ok &= batch::ray_aabb_rows(&ray, mn, mx, h, t) == Ok(true);
                // An unconditional select (not a conditional store): it vectorizes, and no
                // branch mispredicts at a 50% hit rate.
                for (hk, tk) in h.iter().zip(t.iter_mut()) {
                    *tk = if *hk { *tk } else { T::NAN };
                }
            }
            if ok {
                None
            } else {
                first_bad(boxes, base, h.len()).or(Some(base))
            }
        })
    });
    let (h, t) = r.map_err(|i| value_error(bad_row(boxes, i)))?;
    tuple(py, [arr(py, h), arr(py, t)])
}

/// `3·len` values of rows `base..base + len` of flat rows (empty when out of range, which the
/// driver then refuses).
#[inline(always)]
fn rows3(data: &[T], base: usize, len: usize) -> &[T] {
    data.get(3 * base..3 * (base + len)).unwrap_or(&[])
}

/// One ray against every box by the batch driver, the boxes checked as they are gathered;
/// misses get NaN.
fn many<'py>(py: Python<'py>, ray: Ray, boxes: &Aabbs<'_>) -> Obj<'py> {
    let n = decoded_len(boxes)?;
    let r = py.allow_threads(|| {
        run_chunks::<(Vec<bool>, Vec<T>)>(n, |base, (h, t)| {
            let mut buf = [Aabb {
                min: Vec3::ZERO,
                max: Vec3::ZERO,
            }; BLOCK];
            let mut ok = true;
            for (j, (h, t)) in h.chunks_mut(BLOCK).zip(t.chunks_mut(BLOCK)).enumerate() {
                let buf = &mut buf[..h.len()];
                ok &= decode_block(boxes, base + j * BLOCK, buf);
                ok &= batch::ray_aabb_many(&ray, buf, h, t).is_ok();
                for (hk, tk) in h.iter().zip(t.iter_mut()) {
                    if !*hk {
                        *tk = T::NAN;
                    }
                }
            }
            if ok {
                None
            } else {
                first_bad(boxes, base, h.len()).or(Some(base))
            }
        })
    });
    let (h, t) = r.map_err(|i| value_error(bad_row(boxes, i)))?;
    tuple(py, [arr(py, h), arr(py, t)])
}

vs_aabb!(ray_box_slabs_interval, intervals, q::slabs_interval);
vs_aabb!(ray_box_slabs_exact, col, q::slabs_exact);

/// The ray slope method's decision (the ray prepared once per ray by `SlopeRay::new`).
#[allow(clippy::too_many_arguments)]
pub fn ray_box_slope<'py>(
    py: Python<'py>,
    origins: &Any<'py>,
    dirs: &Any<'py>,
    box_min: &Any<'py>,
    box_max: &Any<'py>,
    t_min: &Any<'py>,
    t_max: &Any<'py>,
) -> Obj<'py> {
    inputs!(origins, dirs, box_min, box_max, t_min, t_max);
    let rays = Mapped(Rays::new(&origins, &dirs, &t_min, &t_max)?, |r: Ray| {
        q::SlopeRay::new(&r)
    });
    let d = (Cached::new(rays), Aabbs::new(&box_min, &box_max)?);
    col(py, &d, |(r, b)| q::slope(&r, &b))
}

/// The ray slope method with the hit distance.
#[allow(clippy::too_many_arguments)]
pub fn ray_box_slope_hit<'py>(
    py: Python<'py>,
    origins: &Any<'py>,
    dirs: &Any<'py>,
    box_min: &Any<'py>,
    box_max: &Any<'py>,
    t_min: &Any<'py>,
    t_max: &Any<'py>,
) -> Obj<'py> {
    inputs!(origins, dirs, box_min, box_max, t_min, t_max);
    let rays = Mapped(Rays::new(&origins, &dirs, &t_min, &t_max)?, |r: Ray| {
        q::SlopeRay::new(&r)
    });
    let d = (Cached::new(rays), Aabbs::new(&box_min, &box_max)?);
    hits(py, &d, |(r, b)| q::slope_hit(&r, &b))
}

macro_rules! vs_obb {
    ($name:ident, $out:ident, $f:path) => {
        /// Rays against oriented boxes.
        #[allow(clippy::too_many_arguments)]
        pub fn $name<'py>(
            py: Python<'py>,
            origins: &Any<'py>,
            dirs: &Any<'py>,
            centers: &Any<'py>,
            axes: &Any<'py>,
            halves: &Any<'py>,
            t_min: &Any<'py>,
            t_max: &Any<'py>,
        ) -> Obj<'py> {
            inputs!(origins, dirs, centers, axes, halves, t_min, t_max);
            let d = (
                Cached::new(Rays::new(&origins, &dirs, &t_min, &t_max)?),
                Obbs::new(&centers, &axes, &halves)?,
            );
            $out(py, &d, |(r, b)| $f(&r, &b))
        }
    };
}

vs_obb!(ray_box_slabs_obb, hits, q::slabs_obb);
vs_obb!(ray_box_slabs_obb_interval, intervals, q::slabs_obb_interval);

macro_rules! vs_kdop {
    ($name:ident, $out:ident, $f:ident) => {
        /// Rays against k-DOPs (`K` from the arrays' width).
        #[allow(clippy::too_many_arguments)]
        pub fn $name<'py>(
            py: Python<'py>,
            origins: &Any<'py>,
            dirs: &Any<'py>,
            kdop_min: &Any<'py>,
            kdop_max: &Any<'py>,
            t_min: &Any<'py>,
            t_max: &Any<'py>,
        ) -> Obj<'py> {
            inputs!(origins, dirs, kdop_min, kdop_max, t_min, t_max);
            let w = slabs(&kdop_min)?;
            super::kdop_kdop::with_slabs!(w, |N| {
                let d = (
                    Cached::new(Rays::new(&origins, &dirs, &t_min, &t_max)?),
                    Kdops::<N>::new(&kdop_min, &kdop_max)?,
                );
                $out(py, &d, |(r, k)| q::$f::<N>(&r, &k))
            })
        }
    };
}

vs_kdop!(ray_box_kdop, hits, kdop);
vs_kdop!(ray_box_kdop_interval, intervals, kdop_interval);

macro_rules! vs_poly {
    ($name:ident, $out:ident, $f:path) => {
        /// Rays against one convex polyhedron given by its planes.
        #[allow(clippy::too_many_arguments)]
        pub fn $name<'py>(
            py: Python<'py>,
            origins: &Any<'py>,
            dirs: &Any<'py>,
            normals: &Any<'py>,
            d: &Any<'py>,
            t_min: &Any<'py>,
            t_max: &Any<'py>,
        ) -> Obj<'py> {
            inputs!(origins, dirs, normals, d, t_min, t_max);
            let poly = super::sat::polyhedron(&normals, &d, None, py.None().bind(py))?;
            let dec = (
                Cached::new(Rays::new(&origins, &dirs, &t_min, &t_max)?),
                One(&poly),
            );
            $out(py, &dec, |(r, p)| $f(&r, p))
        }
    };
}

vs_poly!(ray_box_convex_polyhedron, hits, q::convex_polyhedron);
vs_poly!(
    ray_box_convex_polyhedron_interval,
    intervals,
    q::convex_polyhedron_interval
);
