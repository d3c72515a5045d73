//! `ray_triangle`: Möller–Trumbore (two-sided, culling), the stored-normal variant and the
//! watertight test (RTR4 §22.8).

use super::dec::{Rays, Tris};
use super::m::batch;
use super::m::geom::{Ray, Triangle};
use super::m::query::ray_triangle as q;
use super::{arr, inputs, tri_hits, tuple, Obj, BLOCK, T};
use crate::arrays::{decode_block, first_bad, run_chunks, value_error, Cached, Mapped};
use pyo3::prelude::*;

type Any<'py> = Bound<'py, PyAny>;

/// Two-sided Möller–Trumbore; one ray against many triangles runs the SIMD batch driver
/// (`batch::ray_triangle_many`, the same arithmetic bit for bit).
pub fn ray_triangle_moller_trumbore<'py>(
    py: Python<'py>,
    origins: &Any<'py>,
    dirs: &Any<'py>,
    tris: &Any<'py>,
    t_min: &Any<'py>,
    t_max: &Any<'py>,
) -> Obj<'py> {
    inputs!(origins, dirs, tris, t_min, t_max);
    let rays = Cached::new(Rays::new(&origins, &dirs, &t_min, &t_max)?);
    let tris = Tris::new(&tris)?;
    if let (Some(&(ray, ok)), true) = (rays.single(), crate::use_batch()) {
        if !ok {
            return Err(value_error(crate::arrays::bad_row(&rays, 0)));
        }
        return many(py, ray, &tris);
    }
    tri_hits(py, &(rays, tris), |(r, t)| q::moller_trumbore(&r, &t))
}

/// One ray against every triangle by the batch driver, checking the triangles as they are
/// gathered; misses get NaN for `t, u, v`.
fn many<'py>(py: Python<'py>, ray: Ray, tris: &Tris<'_>) -> Obj<'py> {
    let n = crate::arrays::decoded_len(tris)?;
    let r = py.allow_threads(|| {
        run_chunks::<(Vec<bool>, Vec<T>, Vec<T>, Vec<T>)>(n, |base, (h, t, u, v)| {
            let zero = Triangle {
                v0: super::m::Vec3::ZERO,
                v1: super::m::Vec3::ZERO,
                v2: super::m::Vec3::ZERO,
            };
            let mut buf = [zero; BLOCK];
            let mut ok = true;
            let blocks = h
                .chunks_mut(BLOCK)
                .zip(t.chunks_mut(BLOCK))
                .zip(u.chunks_mut(BLOCK).zip(v.chunks_mut(BLOCK)));
            for (j, ((h, t), (u, v))) in blocks.enumerate() {
                let b0 = base + j * BLOCK;
                let buf = &mut buf[..h.len()];
                ok &= decode_block(tris, b0, buf);
                ok &= batch::ray_triangle_many(&ray, buf, h, t, u, v).is_ok();
                for k in 0..h.len() {
                    if !h[k] {
                        (t[k], u[k], v[k]) = (T::NAN, T::NAN, T::NAN);
                    }
                }
            }
            if ok {
                None
            } else {
                first_bad(tris, base, h.len()).or(Some(base))
            }
        })
    });
    let (h, t, u, v) = r.map_err(|i| value_error(crate::arrays::bad_row(tris, i)))?;
    tuple(py, [arr(py, h), arr(py, t), arr(py, u), arr(py, v)])
}

/// Möller–Trumbore with back-face culling.
pub fn ray_triangle_moller_trumbore_culling<'py>(
    py: Python<'py>,
    origins: &Any<'py>,
    dirs: &Any<'py>,
    tris: &Any<'py>,
    t_min: &Any<'py>,
    t_max: &Any<'py>,
) -> Obj<'py> {
    inputs!(origins, dirs, tris, t_min, t_max);
    let d = (
        Cached::new(Rays::new(&origins, &dirs, &t_min, &t_max)?),
        Tris::new(&tris)?,
    );
    tri_hits(py, &d, |(r, t)| q::moller_trumbore_culling(&r, &t))
}

/// The stored-normal variant (each triangle precomputed with `PrecomputedTriangle::new`).
pub fn ray_triangle_with_normal<'py>(
    py: Python<'py>,
    origins: &Any<'py>,
    dirs: &Any<'py>,
    tris: &Any<'py>,
    t_min: &Any<'py>,
    t_max: &Any<'py>,
) -> Obj<'py> {
    inputs!(origins, dirs, tris, t_min, t_max);
    let pre = Cached::new(Mapped(Tris::new(&tris)?, |t: Triangle| {
        q::PrecomputedTriangle::new(&t)
    }));
    let d = (
        Cached::new(Rays::new(&origins, &dirs, &t_min, &t_max)?),
        pre,
    );
    tri_hits(py, &d, |(r, t)| q::with_normal(&r, &t))
}

/// The watertight test; the ray is prepared once (`WatertightRay::new`) when it broadcasts.
pub fn ray_triangle_watertight<'py>(
    py: Python<'py>,
    origins: &Any<'py>,
    dirs: &Any<'py>,
    tris: &Any<'py>,
    t_min: &Any<'py>,
    t_max: &Any<'py>,
) -> Obj<'py> {
    inputs!(origins, dirs, tris, t_min, t_max);
    let rays = Mapped(Rays::new(&origins, &dirs, &t_min, &t_max)?, |r: Ray| {
        q::WatertightRay::new(&r)
    });
    let d = (Cached::new(rays), Tris::new(&tris)?);
    tri_hits(py, &d, |(r, t)| q::watertight_pre(&r, &t))
}
