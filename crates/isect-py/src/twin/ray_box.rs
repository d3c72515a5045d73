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
    bad_row, decode_block, decoded_len, first_bad, run_chunks, value_error, Cached, Mapped,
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

/// The slab rule. One ray against many boxes runs the SIMD slice driver
/// `batch::ray_aabb_many` (the same rule bit for bit).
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
        return many(py, ray, &boxes);
    }
    hits(py, &(rays, boxes), |(r, b)| q::slabs(&r, &b))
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
