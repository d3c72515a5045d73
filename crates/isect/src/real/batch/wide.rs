//! The kernels' wide bodies, generic over a vector token [`Simd`]: the lanes are processed
//! one vector (`S::LANES` lanes) at a time with the operations of [`super::scalar`] in the
//! same order, so every lane rounds exactly like the scalar formula. Lanes left over when
//! `W` is not a multiple of `S::LANES` go through the scalar formula itself.
//!
//! `#[inline(always)]`: they are instantiated inside the `#[target_feature]` functions of
//! `x86.rs`, where each token method becomes one instruction.

// Lane and axis loops index several arrays by the same lane or axis.
#![allow(clippy::needless_range_loop)]

use super::super::geom::{Aabb, Ray, Sphere};
use super::super::Real;
use super::lanes::{lane3, AabbLanes, SphereLanes, TriangleHitLanes, TriangleLanes, WidthCheck};
use super::scalar::{aabb_aabb_raw, ray_aabb_raw, ray_triangle_raw, sphere_aabb_raw, SLAB_WIDEN};
use super::simd::Simd;

/// The ray's constants of the slab rule, splatted once per call.
pub(super) struct SlabRay<S: Simd> {
    ov: [S::V; 3],
    iv: [S::V; 3],
    tmin: S::V,
    tmax: S::V,
    g: S::V,
    inf: S::V,
    parallel: [bool; 3],
}

impl<S: Simd<E = Real>> SlabRay<S> {
    #[inline(always)]
    pub(super) fn new(s: S, ray: &Ray) -> Self {
        let (o, inv) = (ray.origin.to_array(), ray.inv_dir().to_array());
        Self {
            ov: [s.splat(o[0]), s.splat(o[1]), s.splat(o[2])],
            iv: [s.splat(inv[0]), s.splat(inv[1]), s.splat(inv[2])],
            tmin: s.splat(ray.t_min),
            tmax: s.splat(ray.t_max),
            g: s.splat(SLAB_WIDEN),
            inf: s.splat(Real::INFINITY),
            parallel: ray.parallel(),
        }
    }

    /// One register of boxes (corners per axis): the hit mask and `t` (`+∞` on a miss), the
    /// operations of [`super::scalar::ray_aabb`] lane by lane.
    #[inline(always)]
    pub(super) fn test(&self, s: S, mn: [S::V; 3], mx: [S::V; 3]) -> (S::M, S::V) {
        let (mut tnear, mut tfar, mut ok) = (self.tmin, self.tmax, s.all());
        for i in 0..3 {
            if self.parallel[i] {
                // The slab between the two values, in either order (as on a moving axis); a
                // NaN bound lands in `lo` or `hi` and fails its comparison.
                let (lo, hi) = (s.min(mn[i], mx[i]), s.max(mx[i], mn[i]));
                ok = s.and(ok, s.and(s.le(lo, self.ov[i]), s.le(self.ov[i], hi)));
            } else {
                let a = s.mul(s.sub(mn[i], self.ov[i]), self.iv[i]);
                let bb = s.mul(s.sub(mx[i], self.ov[i]), self.iv[i]);
                let lo = s.min(a, bb);
                let hi = s.max(bb, a);
                let lo = s.sub(lo, s.mul(s.abs(lo), self.g));
                let hi = s.add(hi, s.mul(s.abs(hi), self.g));
                ok = s.and(ok, s.ord(lo, hi));
                tnear = s.max(lo, tnear);
                tfar = s.min(hi, tfar);
            }
        }
        let hit = s.and(ok, s.le(tnear, tfar));
        (hit, s.select(hit, tnear, self.inf))
    }
}

/// Ray/AABB slabs (see [`super::scalar::ray_aabb`]).
#[inline(always)]
pub(super) fn ray_aabb<S: Simd<E = Real>, const W: usize>(
    s: S,
    ray: &Ray,
    b: &AabbLanes<W>,
    t_out: &mut [Real; W],
) -> u32 {
    #[allow(clippy::let_unit_value)]
    let () = WidthCheck::<W>::OK;
    let sr = SlabRay::new(s, ray);
    let mut mask = 0u32;
    let mut c = 0;
    while c + S::LANES <= W {
        let mn = [0, 1, 2].map(|i| s.load(&b.min[i], c));
        let mx = [0, 1, 2].map(|i| s.load(&b.max[i], c));
        let (hit, t) = sr.test(s, mn, mx);
        s.store(&mut t_out[..], c, t);
        mask |= s.bits(hit) << c;
        c += S::LANES;
    }
    for l in c..W {
        let (h, t) = ray_aabb_raw(ray, lane3(&b.min, l), lane3(&b.max, l));
        t_out[l] = t;
        mask |= (h as u32) << l;
    }
    mask
}

/// `a × b` on vectors, component formula of [`super::scalar`].
#[inline(always)]
fn cross<S: Simd>(s: S, a: [S::V; 3], b: [S::V; 3]) -> [S::V; 3] {
    [
        s.sub(s.mul(a[1], b[2]), s.mul(a[2], b[1])),
        s.sub(s.mul(a[2], b[0]), s.mul(a[0], b[2])),
        s.sub(s.mul(a[0], b[1]), s.mul(a[1], b[0])),
    ]
}

/// `(a.x·b.x + a.y·b.y) + a.z·b.z` on vectors.
#[inline(always)]
fn dot<S: Simd>(s: S, a: [S::V; 3], b: [S::V; 3]) -> S::V {
    s.add(
        s.add(s.mul(a[0], b[0]), s.mul(a[1], b[1])),
        s.mul(a[2], b[2]),
    )
}

#[inline(always)]
fn sub3<S: Simd>(s: S, a: [S::V; 3], b: [S::V; 3]) -> [S::V; 3] {
    [s.sub(a[0], b[0]), s.sub(a[1], b[1]), s.sub(a[2], b[2])]
}

#[inline(always)]
fn load3<S: Simd<E = Real>, const W: usize>(s: S, v: &[[Real; W]; 3], c: usize) -> [S::V; 3] {
    [s.load(&v[0], c), s.load(&v[1], c), s.load(&v[2], c)]
}

/// Ray/triangle Möller–Trumbore (see [`super::scalar::ray_triangle`]).
#[inline(always)]
pub(super) fn ray_triangle<S: Simd<E = Real>, const W: usize>(
    s: S,
    ray: &Ray,
    tr: &TriangleLanes<W>,
    out: &mut TriangleHitLanes<W>,
) -> u32 {
    #[allow(clippy::let_unit_value)]
    let () = WidthCheck::<W>::OK;
    let (o, d) = (ray.origin.to_array(), ray.dir().to_array());
    let ov = [s.splat(o[0]), s.splat(o[1]), s.splat(o[2])];
    let dv = [s.splat(d[0]), s.splat(d[1]), s.splat(d[2])];
    let (tmin, tmax) = (s.splat(ray.t_min), s.splat(ray.t_max));
    let (zero, one, inf) = (s.splat(0.0), s.splat(1.0), s.splat(Real::INFINITY));
    let mut mask = 0u32;
    let mut c = 0;
    while c + S::LANES <= W {
        let v0 = load3(s, &tr.v0, c);
        let e1 = sub3(s, load3(s, &tr.v1, c), v0);
        let e2 = sub3(s, load3(s, &tr.v2, c), v0);
        let q = cross(s, dv, e2);
        let a = dot(s, e1, q);
        let sv = sub3(s, ov, v0);
        let r = cross(s, sv, e1);
        let u = dot(s, sv, q);
        let v = dot(s, dv, r);
        let t = dot(s, e2, r);
        let neg = s.lt(a, zero);
        let a = s.select(neg, s.neg(a), a);
        let u = s.select(neg, s.neg(u), u);
        let v = s.select(neg, s.neg(v), v);
        let t = s.select(neg, s.neg(t), t);
        let hit = s.and(
            s.and(
                s.and(s.ne(a, zero), s.ge(u, zero)),
                s.and(s.ge(v, zero), s.le(s.add(u, v), a)),
            ),
            s.and(s.ge(t, s.mul(tmin, a)), s.le(t, s.mul(tmax, a))),
        );
        let f = s.div(one, a);
        s.store(&mut out.t[..], c, s.select(hit, s.mul(t, f), inf));
        s.store(&mut out.u[..], c, s.select(hit, s.mul(u, f), zero));
        s.store(&mut out.v[..], c, s.select(hit, s.mul(v, f), zero));
        mask |= s.bits(hit) << c;
        c += S::LANES;
    }
    for l in c..W {
        let (h, t, u, v) = ray_triangle_raw(
            o,
            d,
            ray.t_min,
            ray.t_max,
            lane3(&tr.v0, l),
            lane3(&tr.v1, l),
            lane3(&tr.v2, l),
        );
        (out.t[l], out.u[l], out.v[l]) = (t, u, v);
        mask |= (h as u32) << l;
    }
    mask
}

/// Arvo's squared distance of one axis, added to `d`.
#[inline(always)]
fn arvo_axis<S: Simd<E = Real>>(s: S, d: S::V, c: S::V, mn: S::V, mx: S::V) -> S::V {
    let zero = s.splat(0.0);
    let e = s.add(s.max(zero, s.sub(mn, c)), s.max(zero, s.sub(c, mx)));
    s.add(d, s.mul(e, e))
}

/// Arvo's sphere/AABB, one sphere against `W` boxes (see [`super::scalar::sphere_aabb`]).
#[inline(always)]
pub(super) fn sphere_aabb<S: Simd<E = Real>, const W: usize>(
    s: S,
    sp: &Sphere,
    b: &AabbLanes<W>,
) -> u32 {
    #[allow(clippy::let_unit_value)]
    let () = WidthCheck::<W>::OK;
    let c3 = sp.center.to_array();
    let cv = [s.splat(c3[0]), s.splat(c3[1]), s.splat(c3[2])];
    let rr = s.splat(sp.radius * sp.radius);
    let mut mask = 0u32;
    let mut c = 0;
    while c + S::LANES <= W {
        let mut d = s.splat(0.0);
        for i in 0..3 {
            d = arvo_axis(s, d, cv[i], s.load(&b.min[i], c), s.load(&b.max[i], c));
        }
        mask |= s.bits(s.le(d, rr)) << c;
        c += S::LANES;
    }
    for l in c..W {
        let h = sphere_aabb_raw(c3, sp.radius, lane3(&b.min, l), lane3(&b.max, l));
        mask |= (h as u32) << l;
    }
    mask
}

/// Arvo's sphere/AABB, lane `l` sphere against lane `l` box.
#[inline(always)]
pub(super) fn sphere_aabb_pairs<S: Simd<E = Real>, const W: usize>(
    s: S,
    sp: &SphereLanes<W>,
    b: &AabbLanes<W>,
) -> u32 {
    #[allow(clippy::let_unit_value)]
    let () = WidthCheck::<W>::OK;
    let mut mask = 0u32;
    let mut c = 0;
    while c + S::LANES <= W {
        let mut d = s.splat(0.0);
        for i in 0..3 {
            let cv = s.load(&sp.center[i], c);
            d = arvo_axis(s, d, cv, s.load(&b.min[i], c), s.load(&b.max[i], c));
        }
        let r = s.load(&sp.radius, c);
        mask |= s.bits(s.le(d, s.mul(r, r))) << c;
        c += S::LANES;
    }
    for l in c..W {
        let h = sphere_aabb_raw(
            lane3(&sp.center, l),
            sp.radius[l],
            lane3(&b.min, l),
            lane3(&b.max, l),
        );
        mask |= (h as u32) << l;
    }
    mask
}

/// AABB/AABB, one box against `W` boxes (see [`super::scalar::aabb_aabb`]).
#[inline(always)]
pub(super) fn aabb_aabb<S: Simd<E = Real>, const W: usize>(
    s: S,
    a: &Aabb,
    b: &AabbLanes<W>,
) -> u32 {
    #[allow(clippy::let_unit_value)]
    let () = WidthCheck::<W>::OK;
    let (amin, amax) = (a.min.to_array(), a.max.to_array());
    let lo = [s.splat(amin[0]), s.splat(amin[1]), s.splat(amin[2])];
    let hi = [s.splat(amax[0]), s.splat(amax[1]), s.splat(amax[2])];
    let mut mask = 0u32;
    let mut c = 0;
    while c + S::LANES <= W {
        let mut ok = s.all();
        for i in 0..3 {
            let m = s.and(
                s.le(lo[i], s.load(&b.max[i], c)),
                s.le(s.load(&b.min[i], c), hi[i]),
            );
            ok = s.and(ok, m);
        }
        mask |= s.bits(ok) << c;
        c += S::LANES;
    }
    for l in c..W {
        let h = aabb_aabb_raw(amin, amax, lane3(&b.min, l), lane3(&b.max, l));
        mask |= (h as u32) << l;
    }
    mask
}

/// AABB/AABB, lane `l` against lane `l`.
#[inline(always)]
pub(super) fn aabb_aabb_pairs<S: Simd<E = Real>, const W: usize>(
    s: S,
    a: &AabbLanes<W>,
    b: &AabbLanes<W>,
) -> u32 {
    #[allow(clippy::let_unit_value)]
    let () = WidthCheck::<W>::OK;
    let mut mask = 0u32;
    let mut c = 0;
    while c + S::LANES <= W {
        let ld = |v: &[[Real; W]; 3]| [0, 1, 2].map(|i| s.load(&v[i], c));
        let ok = aabb_aabb_v(s, ld(&a.min), ld(&a.max), ld(&b.min), ld(&b.max));
        mask |= s.bits(ok) << c;
        c += S::LANES;
    }
    for l in c..W {
        let h = aabb_aabb_raw(
            lane3(&a.min, l),
            lane3(&a.max, l),
            lane3(&b.min, l),
            lane3(&b.max, l),
        );
        mask |= (h as u32) << l;
    }
    mask
}

/// One register of box pairs (corners per axis): the overlap mask, the comparisons of
/// [`super::scalar::aabb_aabb`] lane by lane.
#[inline(always)]
pub(super) fn aabb_aabb_v<S: Simd<E = Real>>(
    s: S,
    amin: [S::V; 3],
    amax: [S::V; 3],
    bmin: [S::V; 3],
    bmax: [S::V; 3],
) -> S::M {
    let mut ok = s.all();
    for i in 0..3 {
        let m = s.and(s.le(amin[i], bmax[i]), s.le(bmin[i], amax[i]));
        ok = s.and(ok, m);
    }
    ok
}

/// One register of boxes: the lanes that are valid boxes in the sense of `Aabb::new` (every
/// coordinate finite, `min ≤ max` on every axis), as [`super::scalar::box_valid`]:
/// `min ≥ −MAX`, `max ≤ MAX` and `min ≤ max` (false on NaN), which together say exactly that.
#[inline(always)]
pub(super) fn box_valid_v<S: Simd<E = Real>>(s: S, mn: [S::V; 3], mx: [S::V; 3]) -> S::M {
    let (big, nbig) = (s.splat(Real::MAX), s.splat(-Real::MAX));
    let mut ok = s.all();
    for i in 0..3 {
        let m = s.and(
            s.ge(mn[i], nbig),
            s.and(s.le(mx[i], big), s.le(mn[i], mx[i])),
        );
        ok = s.and(ok, m);
    }
    ok
}
