//! The `Scalar` backend: every lane through the plain formula of [`super::scalar`], one lane
//! after the other. It needs no CPU feature and is what an unavailable backend falls back to.

use super::super::geom::{Aabb, Ray, Sphere, Triangle};
use super::super::Real;
use super::lanes::{lane3, AabbLanes, SphereLanes, TriangleHitLanes, TriangleLanes, WidthCheck};
use super::scalar::{aabb_aabb_raw, box_valid, ray_aabb_raw, ray_triangle_raw, sphere_aabb_raw};

pub(super) fn ray_aabb<const W: usize>(ray: &Ray, b: &AabbLanes<W>, t_out: &mut [Real; W]) -> u32 {
    #[allow(clippy::let_unit_value)]
    let () = WidthCheck::<W>::OK;
    let mut m = 0;
    for (l, t_out) in t_out.iter_mut().enumerate() {
        let (h, t) = ray_aabb_raw(ray, lane3(&b.min, l), lane3(&b.max, l));
        *t_out = t;
        m |= (h as u32) << l;
    }
    m
}

pub(super) fn ray_triangle<const W: usize>(
    ray: &Ray,
    tr: &TriangleLanes<W>,
    out: &mut TriangleHitLanes<W>,
) -> u32 {
    #[allow(clippy::let_unit_value)]
    let () = WidthCheck::<W>::OK;
    let (o, d) = (ray.origin.to_array(), ray.dir().to_array());
    let mut m = 0;
    for l in 0..W {
        let (h, t, u, v) = ray_triangle_raw(
            o,
            d,
            ray.t_min,
            ray.t_max,
            lane3(&tr.v0, l),
            lane3(&tr.v1, l),
            lane3(&tr.v2, l),
        );
        out.t[l] = t;
        out.u[l] = u;
        out.v[l] = v;
        m |= (h as u32) << l;
    }
    m
}

pub(super) fn sphere_aabb<const W: usize>(s: &Sphere, b: &AabbLanes<W>) -> u32 {
    #[allow(clippy::let_unit_value)]
    let () = WidthCheck::<W>::OK;
    let c = s.center.to_array();
    let mut m = 0;
    for l in 0..W {
        let h = sphere_aabb_raw(c, s.radius, lane3(&b.min, l), lane3(&b.max, l));
        m |= (h as u32) << l;
    }
    m
}

pub(super) fn sphere_aabb_pairs<const W: usize>(s: &SphereLanes<W>, b: &AabbLanes<W>) -> u32 {
    #[allow(clippy::let_unit_value)]
    let () = WidthCheck::<W>::OK;
    let mut m = 0;
    for l in 0..W {
        let h = sphere_aabb_raw(
            lane3(&s.center, l),
            s.radius[l],
            lane3(&b.min, l),
            lane3(&b.max, l),
        );
        m |= (h as u32) << l;
    }
    m
}

pub(super) fn aabb_aabb<const W: usize>(a: &Aabb, b: &AabbLanes<W>) -> u32 {
    #[allow(clippy::let_unit_value)]
    let () = WidthCheck::<W>::OK;
    let (amin, amax) = (a.min.to_array(), a.max.to_array());
    let mut m = 0;
    for l in 0..W {
        let h = aabb_aabb_raw(amin, amax, lane3(&b.min, l), lane3(&b.max, l));
        m |= (h as u32) << l;
    }
    m
}

pub(super) fn aabb_aabb_pairs<const W: usize>(a: &AabbLanes<W>, b: &AabbLanes<W>) -> u32 {
    #[allow(clippy::let_unit_value)]
    let () = WidthCheck::<W>::OK;
    let mut m = 0;
    for l in 0..W {
        let h = aabb_aabb_raw(
            lane3(&a.min, l),
            lane3(&a.max, l),
            lane3(&b.min, l),
            lane3(&b.max, l),
        );
        m |= (h as u32) << l;
    }
    m
}

// Slice drivers of the `Scalar` backend: the plain formula per element, no lanes at all.
// Lengths are checked by the caller.

pub(super) fn ray_aabb_many(ray: &Ray, boxes: &[Aabb], hit: &mut [bool], t: &mut [Real]) {
    for ((b, h), t) in boxes.iter().zip(hit.iter_mut()).zip(t.iter_mut()) {
        (*h, *t) = ray_aabb_raw(ray, b.min.to_array(), b.max.to_array());
    }
}

pub(super) fn ray_triangle_many(
    ray: &Ray,
    tris: &[Triangle],
    hit: &mut [bool],
    t: &mut [Real],
    u: &mut [Real],
    v: &mut [Real],
) {
    let (o, d) = (ray.origin.to_array(), ray.dir().to_array());
    let outs = hit
        .iter_mut()
        .zip(t.iter_mut())
        .zip(u.iter_mut())
        .zip(v.iter_mut());
    for (tri, (((h, t), u), v)) in tris.iter().zip(outs) {
        (*h, *t, *u, *v) = ray_triangle_raw(
            o,
            d,
            ray.t_min,
            ray.t_max,
            tri.v0.to_array(),
            tri.v1.to_array(),
            tri.v2.to_array(),
        );
    }
}

pub(super) fn sphere_aabb_many(s: &Sphere, boxes: &[Aabb], out: &mut [bool]) {
    let c = s.center.to_array();
    for (b, o) in boxes.iter().zip(out.iter_mut()) {
        *o = sphere_aabb_raw(c, s.radius, b.min.to_array(), b.max.to_array());
    }
}

pub(super) fn sphere_aabb_pairs_many(spheres: &[Sphere], boxes: &[Aabb], out: &mut [bool]) {
    for ((s, b), o) in spheres.iter().zip(boxes).zip(out.iter_mut()) {
        *o = sphere_aabb_raw(
            s.center.to_array(),
            s.radius,
            b.min.to_array(),
            b.max.to_array(),
        );
    }
}

pub(super) fn aabb_aabb_many(a: &Aabb, boxes: &[Aabb], out: &mut [bool]) {
    let (amin, amax) = (a.min.to_array(), a.max.to_array());
    for (b, o) in boxes.iter().zip(out.iter_mut()) {
        *o = aabb_aabb_raw(amin, amax, b.min.to_array(), b.max.to_array());
    }
}

pub(super) fn aabb_aabb_pairs_many(a: &[Aabb], b: &[Aabb], out: &mut [bool]) {
    for ((a, b), o) in a.iter().zip(b).zip(out.iter_mut()) {
        *o = aabb_aabb_raw(
            a.min.to_array(),
            a.max.to_array(),
            b.min.to_array(),
            b.max.to_array(),
        );
    }
}

// Row drivers of the `Scalar` backend: row by row. Lengths are checked by the caller.

/// The next row of a flat array of 3-element rows.
#[inline(always)]
fn next3(it: &mut core::slice::ChunksExact<'_, Real>) -> Option<[Real; 3]> {
    it.next().map(|c| [c[0], c[1], c[2]])
}

pub(super) fn aabb_aabb_pairs_rows(
    a_min: &[Real],
    a_max: &[Real],
    b_min: &[Real],
    b_max: &[Real],
    out: &mut [bool],
) -> bool {
    let mut ok = true;
    let (mut p, mut q) = (a_min.chunks_exact(3), a_max.chunks_exact(3));
    let (mut r, mut s) = (b_min.chunks_exact(3), b_max.chunks_exact(3));
    for o in out.iter_mut() {
        let (Some(amn), Some(amx), Some(bmn), Some(bmx)) =
            (next3(&mut p), next3(&mut q), next3(&mut r), next3(&mut s))
        else {
            break;
        };
        *o = aabb_aabb_raw(amn, amx, bmn, bmx);
        ok &= box_valid(amn, amx) & box_valid(bmn, bmx);
    }
    ok
}

pub(super) fn aabb_aabb_rows(a: &Aabb, b_min: &[Real], b_max: &[Real], out: &mut [bool]) -> bool {
    let (amin, amax) = (a.min.to_array(), a.max.to_array());
    let mut ok = true;
    let (mut r, mut s) = (b_min.chunks_exact(3), b_max.chunks_exact(3));
    for o in out.iter_mut() {
        let (Some(bmn), Some(bmx)) = (next3(&mut r), next3(&mut s)) else {
            break;
        };
        *o = aabb_aabb_raw(amin, amax, bmn, bmx);
        ok &= box_valid(bmn, bmx);
    }
    ok
}

pub(super) fn ray_aabb_rows(
    ray: &Ray,
    box_min: &[Real],
    box_max: &[Real],
    hit: &mut [bool],
    t: &mut [Real],
) -> bool {
    let mut ok = true;
    let (mut r, mut s) = (box_min.chunks_exact(3), box_max.chunks_exact(3));
    for (h, t) in hit.iter_mut().zip(t.iter_mut()) {
        let (Some(mn), Some(mx)) = (next3(&mut r), next3(&mut s)) else {
            break;
        };
        (*h, *t) = ray_aabb_raw(ray, mn, mx);
        ok &= box_valid(mn, mx);
    }
    ok
}
