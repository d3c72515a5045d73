//! Wide bodies of the slice drivers: groups of `W` array-of-structures inputs are gathered
//! into lanes on the stack, run through the wide kernel, and the mask is spread back into
//! the output slices. A short tail is run as one padded group. `#[inline(always)]`, so the
//! whole loop is compiled inside the caller's `#[target_feature]` function.

use super::super::geom::{Aabb, Ray, Sphere, Triangle};
use super::super::Real;
use super::lanes::{AabbLanes, SphereLanes, TriangleHitLanes, TriangleLanes};
use super::wide;

/// Copies the first `out.len()` lane answers into `out` (no panic on any length).
#[inline(always)]
fn unpack<const W: usize>(hits: [bool; W], out: &mut [bool]) {
    match <&mut [bool; W]>::try_from(&mut *out) {
        Ok(whole) => *whole = hits,
        Err(_) => {
            for (o, h) in out.iter_mut().zip(hits) {
                *o = h;
            }
        }
    }
}

/// Copies the first `dst.len()` lanes of `src` (no panic on any length).
#[inline(always)]
fn copy_head(src: &[Real], dst: &mut [Real]) {
    for (d, s) in dst.iter_mut().zip(src) {
        *d = *s;
    }
}

#[inline(always)]
pub(super) fn ray_aabb_many<const W: usize>(
    ray: &Ray,
    boxes: &[Aabb],
    hit: &mut [bool],
    t: &mut [Real],
) {
    let mut bc = boxes.chunks_exact(W);
    let mut hc = hit.chunks_exact_mut(W);
    let mut tc = t.chunks_exact_mut(W);
    for ((b, h), t) in (&mut bc).zip(&mut hc).zip(&mut tc) {
        let (Ok(b), Ok(t)) = (<&[Aabb; W]>::try_from(b), <&mut [Real; W]>::try_from(t)) else {
            continue;
        };
        unpack(wide::ray_aabb_hits(ray, &AabbLanes::gather(b), t), h);
    }
    let rest = bc.remainder();
    if !rest.is_empty() {
        let mut tt = [Real::INFINITY; W];
        let m = wide::ray_aabb_hits(ray, &AabbLanes::gather_padded(rest), &mut tt);
        unpack(m, hc.into_remainder());
        copy_head(&tt, tc.into_remainder());
    }
}

#[inline(always)]
pub(super) fn ray_triangle_many<const W: usize>(
    ray: &Ray,
    tris: &[Triangle],
    hit: &mut [bool],
    t: &mut [Real],
    u: &mut [Real],
    v: &mut [Real],
) {
    let mut xc = tris.chunks_exact(W);
    let mut hc = hit.chunks_exact_mut(W);
    let mut tc = t.chunks_exact_mut(W);
    let mut uc = u.chunks_exact_mut(W);
    let mut vc = v.chunks_exact_mut(W);
    let outs = (&mut hc).zip(&mut tc).zip(&mut uc).zip(&mut vc);
    for (x, (((h, t), u), v)) in (&mut xc).zip(outs) {
        let Ok(x) = <&[Triangle; W]>::try_from(x) else {
            continue;
        };
        let mut out = TriangleHitLanes::<W>::MISS;
        unpack(
            wide::ray_triangle_hits(ray, &TriangleLanes::gather(x), &mut out),
            h,
        );
        copy_head(&out.t, t);
        copy_head(&out.u, u);
        copy_head(&out.v, v);
    }
    let rest = xc.remainder();
    if !rest.is_empty() {
        let mut out = TriangleHitLanes::<W>::MISS;
        let m = wide::ray_triangle_hits(ray, &TriangleLanes::gather_padded(rest), &mut out);
        unpack(m, hc.into_remainder());
        copy_head(&out.t, tc.into_remainder());
        copy_head(&out.u, uc.into_remainder());
        copy_head(&out.v, vc.into_remainder());
    }
}

#[inline(always)]
pub(super) fn sphere_aabb_many<const W: usize>(s: &Sphere, boxes: &[Aabb], out: &mut [bool]) {
    let mut bc = boxes.chunks_exact(W);
    let mut oc = out.chunks_exact_mut(W);
    for (b, o) in (&mut bc).zip(&mut oc) {
        let Ok(b) = <&[Aabb; W]>::try_from(b) else {
            continue;
        };
        unpack(wide::sphere_aabb_hits(s, &AabbLanes::gather(b)), o);
    }
    let rest = bc.remainder();
    if !rest.is_empty() {
        let m = wide::sphere_aabb_hits(s, &AabbLanes::<W>::gather_padded(rest));
        unpack(m, oc.into_remainder());
    }
}

#[inline(always)]
pub(super) fn sphere_aabb_pairs_many<const W: usize>(
    spheres: &[Sphere],
    boxes: &[Aabb],
    out: &mut [bool],
) {
    let mut sc = spheres.chunks_exact(W);
    let mut bc = boxes.chunks_exact(W);
    let mut oc = out.chunks_exact_mut(W);
    for ((s, b), o) in (&mut sc).zip(&mut bc).zip(&mut oc) {
        let (Ok(s), Ok(b)) = (<&[Sphere; W]>::try_from(s), <&[Aabb; W]>::try_from(b)) else {
            continue;
        };
        let m = wide::sphere_aabb_pairs_hits(&SphereLanes::gather(s), &AabbLanes::gather(b));
        unpack(m, o);
    }
    let (rs, rb) = (sc.remainder(), bc.remainder());
    if !rs.is_empty() {
        let m = wide::sphere_aabb_pairs_hits(
            &SphereLanes::<W>::gather_padded(rs),
            &AabbLanes::<W>::gather_padded(rb),
        );
        unpack(m, oc.into_remainder());
    }
}

#[inline(always)]
pub(super) fn aabb_aabb_many<const W: usize>(a: &Aabb, boxes: &[Aabb], out: &mut [bool]) {
    let mut bc = boxes.chunks_exact(W);
    let mut oc = out.chunks_exact_mut(W);
    for (b, o) in (&mut bc).zip(&mut oc) {
        let Ok(b) = <&[Aabb; W]>::try_from(b) else {
            continue;
        };
        unpack(wide::aabb_aabb_hits(a, &AabbLanes::gather(b)), o);
    }
    let rest = bc.remainder();
    if !rest.is_empty() {
        let m = wide::aabb_aabb_hits(a, &AabbLanes::<W>::gather_padded(rest));
        unpack(m, oc.into_remainder());
    }
}

#[inline(always)]
pub(super) fn aabb_aabb_pairs_many<const W: usize>(a: &[Aabb], b: &[Aabb], out: &mut [bool]) {
    let mut ac = a.chunks_exact(W);
    let mut bc = b.chunks_exact(W);
    let mut oc = out.chunks_exact_mut(W);
    for ((a, b), o) in (&mut ac).zip(&mut bc).zip(&mut oc) {
        let (Ok(a), Ok(b)) = (<&[Aabb; W]>::try_from(a), <&[Aabb; W]>::try_from(b)) else {
            continue;
        };
        unpack(
            wide::aabb_aabb_pairs_hits(&AabbLanes::gather(a), &AabbLanes::gather(b)),
            o,
        );
    }
    let (ra, rb) = (ac.remainder(), bc.remainder());
    if !ra.is_empty() {
        let m = wide::aabb_aabb_pairs_hits(
            &AabbLanes::<W>::gather_padded(ra),
            &AabbLanes::<W>::gather_padded(rb),
        );
        unpack(m, oc.into_remainder());
    }
}
