//! The kernels' wide bodies: branch-free loops over the `W` lanes, axis by axis, written with
//! the same operations in the same order as [`super::scalar`]. They are `#[inline(always)]`
//! and are instantiated inside `#[target_feature]` functions (see `x86.rs`), where LLVM turns
//! each lane loop into AVX2 or AVX-512 instructions. Every operation is an IEEE add,
//! subtract, multiply, divide, compare or select, so the vector code rounds exactly like the
//! scalar formula.

use super::super::geom::{Aabb, Ray, Sphere};
use super::super::Real;
use super::lanes::{AabbLanes, SphereLanes, TriangleHitLanes, TriangleLanes, WidthCheck};
use super::scalar::{max_sel, min_sel, ordered, SLAB_WIDEN};

/// Packs per-lane booleans into the `u32` hit mask (bit `l` = lane `l`).
#[inline(always)]
fn pack<const W: usize>(hit: &[bool; W]) -> u32 {
    let mut m = 0u32;
    for (l, &h) in hit.iter().enumerate() {
        m |= (h as u32) << l;
    }
    m
}

/// Ray/AABB slabs, lane-wise (see [`super::scalar::ray_aabb`]).
#[inline(always)]
pub(super) fn ray_aabb_hits<const W: usize>(
    ray: &Ray,
    b: &AabbLanes<W>,
    t_out: &mut [Real; W],
) -> [bool; W] {
    #[allow(clippy::let_unit_value)]
    let () = WidthCheck::<W>::OK;
    let o = ray.origin.to_array();
    let inv = ray.inv_dir.to_array();
    let mut tnear = [ray.t_min; W];
    let mut tfar = [ray.t_max; W];
    let mut ok = [true; W];
    for i in 0..3 {
        let (min, max) = (&b.min[i], &b.max[i]);
        if ray.parallel[i] {
            for l in 0..W {
                ok[l] &= (min[l] <= o[i]) & (o[i] <= max[l]);
            }
        } else {
            for l in 0..W {
                let a = (min[l] - o[i]) * inv[i];
                let c = (max[l] - o[i]) * inv[i];
                let lo = min_sel(a, c);
                let hi = max_sel(c, a);
                let lo = lo - lo.abs() * SLAB_WIDEN;
                let hi = hi + hi.abs() * SLAB_WIDEN;
                ok[l] &= ordered(lo, hi);
                tnear[l] = max_sel(lo, tnear[l]);
                tfar[l] = min_sel(hi, tfar[l]);
            }
        }
    }
    let mut hit = [false; W];
    for l in 0..W {
        hit[l] = ok[l] & (tnear[l] <= tfar[l]);
        t_out[l] = if hit[l] { tnear[l] } else { Real::INFINITY };
    }
    hit
}

/// Ray/triangle Möller–Trumbore, lane-wise (see [`super::scalar::ray_triangle`]).
#[inline(always)]
pub(super) fn ray_triangle_hits<const W: usize>(
    ray: &Ray,
    tr: &TriangleLanes<W>,
    out: &mut TriangleHitLanes<W>,
) -> [bool; W] {
    #[allow(clippy::let_unit_value)]
    let () = WidthCheck::<W>::OK;
    let o = ray.origin.to_array();
    let d = ray.dir.to_array();
    let (t_min, t_max) = (ray.t_min, ray.t_max);
    let mut hit = [false; W];
    for l in 0..W {
        let e1 = [
            tr.v1[0][l] - tr.v0[0][l],
            tr.v1[1][l] - tr.v0[1][l],
            tr.v1[2][l] - tr.v0[2][l],
        ];
        let e2 = [
            tr.v2[0][l] - tr.v0[0][l],
            tr.v2[1][l] - tr.v0[1][l],
            tr.v2[2][l] - tr.v0[2][l],
        ];
        let q = [
            d[1] * e2[2] - d[2] * e2[1],
            d[2] * e2[0] - d[0] * e2[2],
            d[0] * e2[1] - d[1] * e2[0],
        ];
        let a = e1[0] * q[0] + e1[1] * q[1] + e1[2] * q[2];
        let s = [o[0] - tr.v0[0][l], o[1] - tr.v0[1][l], o[2] - tr.v0[2][l]];
        let r = [
            s[1] * e1[2] - s[2] * e1[1],
            s[2] * e1[0] - s[0] * e1[2],
            s[0] * e1[1] - s[1] * e1[0],
        ];
        let u = s[0] * q[0] + s[1] * q[1] + s[2] * q[2];
        let v = d[0] * r[0] + d[1] * r[1] + d[2] * r[2];
        let t = e2[0] * r[0] + e2[1] * r[1] + e2[2] * r[2];
        let neg = a < 0.0;
        let a = if neg { -a } else { a };
        let u = if neg { -u } else { u };
        let v = if neg { -v } else { v };
        let t = if neg { -t } else { t };
        let h = (a != 0.0)
            & (u >= 0.0)
            & (v >= 0.0)
            & (u + v <= a)
            & (t >= t_min * a)
            & (t <= t_max * a);
        let f = 1.0 / a;
        hit[l] = h;
        out.t[l] = if h { t * f } else { Real::INFINITY };
        out.u[l] = if h { u * f } else { 0.0 };
        out.v[l] = if h { v * f } else { 0.0 };
    }
    hit
}

/// Arvo's sphere/AABB, one sphere against `W` boxes (see [`super::scalar::sphere_aabb`]).
#[inline(always)]
pub(super) fn sphere_aabb_hits<const W: usize>(s: &Sphere, b: &AabbLanes<W>) -> [bool; W] {
    #[allow(clippy::let_unit_value)]
    let () = WidthCheck::<W>::OK;
    let c = s.center.to_array();
    let rr = s.radius * s.radius;
    let mut d = [0.0; W];
    for i in 0..3 {
        for l in 0..W {
            let e = max_sel(0.0, b.min[i][l] - c[i]) + max_sel(0.0, c[i] - b.max[i][l]);
            d[l] = d[l] + e * e;
        }
    }
    let mut hit = [false; W];
    for l in 0..W {
        hit[l] = d[l] <= rr;
    }
    hit
}

/// Arvo's sphere/AABB, lane `l` sphere against lane `l` box.
#[inline(always)]
pub(super) fn sphere_aabb_pairs_hits<const W: usize>(
    s: &SphereLanes<W>,
    b: &AabbLanes<W>,
) -> [bool; W] {
    #[allow(clippy::let_unit_value)]
    let () = WidthCheck::<W>::OK;
    let mut d = [0.0; W];
    for i in 0..3 {
        for l in 0..W {
            let c = s.center[i][l];
            let e = max_sel(0.0, b.min[i][l] - c) + max_sel(0.0, c - b.max[i][l]);
            d[l] = d[l] + e * e;
        }
    }
    let mut hit = [false; W];
    for l in 0..W {
        hit[l] = d[l] <= s.radius[l] * s.radius[l];
    }
    hit
}

/// AABB/AABB, one box against `W` boxes (see [`super::scalar::aabb_aabb`]).
#[inline(always)]
pub(super) fn aabb_aabb_hits<const W: usize>(a: &Aabb, b: &AabbLanes<W>) -> [bool; W] {
    #[allow(clippy::let_unit_value)]
    let () = WidthCheck::<W>::OK;
    let amin = a.min.to_array();
    let amax = a.max.to_array();
    let mut hit = [true; W];
    for i in 0..3 {
        for l in 0..W {
            hit[l] &= (amin[i] <= b.max[i][l]) & (b.min[i][l] <= amax[i]);
        }
    }
    hit
}

/// AABB/AABB, lane `l` against lane `l`.
#[inline(always)]
pub(super) fn aabb_aabb_pairs_hits<const W: usize>(
    a: &AabbLanes<W>,
    b: &AabbLanes<W>,
) -> [bool; W] {
    #[allow(clippy::let_unit_value)]
    let () = WidthCheck::<W>::OK;
    let mut hit = [true; W];
    for i in 0..3 {
        for l in 0..W {
            hit[l] &= (a.min[i][l] <= b.max[i][l]) & (b.min[i][l] <= a.max[i][l]);
        }
    }
    hit
}

/// Defines the mask-returning form of a `*_hits` body.
macro_rules! masked {
    ($name:ident, $hits:ident, ($($arg:ident: $ty:ty),*)) => {
        /// The `*_hits` body packed into a lane mask.
        #[inline(always)]
        pub(super) fn $name<const W: usize>($($arg: $ty),*) -> u32 {
            pack(&$hits::<W>($($arg),*))
        }
    };
}

masked!(ray_aabb, ray_aabb_hits, (ray: &Ray, b: &AabbLanes<W>, t_out: &mut [Real; W]));
masked!(ray_triangle, ray_triangle_hits, (ray: &Ray, tr: &TriangleLanes<W>, out: &mut TriangleHitLanes<W>));
masked!(sphere_aabb, sphere_aabb_hits, (s: &Sphere, b: &AabbLanes<W>));
masked!(sphere_aabb_pairs, sphere_aabb_pairs_hits, (s: &SphereLanes<W>, b: &AabbLanes<W>));
masked!(aabb_aabb, aabb_aabb_hits, (a: &Aabb, b: &AabbLanes<W>));
masked!(aabb_aabb_pairs, aabb_aabb_pairs_hits, (a: &AabbLanes<W>, b: &AabbLanes<W>));
