//! The plain one-shape-at-a-time formulas the batch kernels evaluate lane by lane: the
//! reference every backend is tested against bit for bit, and the `Scalar` backend itself.
//!
//! # NaN rule
//! `min` and `max` here are selects with the semantics of the x86 `MINPS`/`MAXPS`
//! instructions (`min(a, b) = if a < b { a } else { b }`, so a NaN in either operand returns
//! `b`), never `f32::min`, whose NaN behaviour differs. Operand order is chosen so that a NaN
//! coordinate, radius or interval bound always ends in a miss: **NaN fields → miss**, on
//! every backend alike.

use super::super::geom::{Aabb, Ray, RayHit, Sphere, Triangle, TriangleHit};
use super::super::Real;

/// Unit roundoff `u = ε / 2` of [`Real`].
const UNIT_ROUNDOFF: Real = Real::EPSILON * 0.5;

/// `γ₃ = 3u / (1 − 3u)`: the relative error bound of three rounded operations (Higham).
pub const GAMMA3: Real = 3.0 * UNIT_ROUNDOFF / (1.0 - 3.0 * UNIT_ROUNDOFF);

/// The slab widening `G = 2γ₃`: each slab's entry is moved down by `|lo|·G` and its exit up
/// by `|hi|·G`, which covers the rounding of `(min − o)·(1/d)` (the reciprocal, the
/// difference and the product), so the ray/box test never misses (pbrt, Ize).
pub const SLAB_WIDEN: Real = 2.0 * GAMMA3;

/// `if a < b { a } else { b }`: `MINPS(a, b)`; NaN in either operand gives `b`.
#[inline(always)]
pub(super) fn min_sel(a: Real, b: Real) -> Real {
    if a < b {
        a
    } else {
        b
    }
}

/// `if a > b { a } else { b }`: `MAXPS(a, b)`; NaN in either operand gives `b`.
#[inline(always)]
pub(super) fn max_sel(a: Real, b: Real) -> Real {
    if a > b {
        a
    } else {
        b
    }
}

/// True when neither value is NaN (`CMPORDPS`).
#[inline(always)]
pub(super) fn ordered(a: Real, b: Real) -> bool {
    !(a.is_nan() | b.is_nan())
}

/// `a × b`, component formula (the same products and differences as `glam`'s `cross`).
#[inline(always)]
pub(super) fn cross3(a: [Real; 3], b: [Real; 3]) -> [Real; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// `a · b` summed as `(x + y) + z` (the order of `glam`'s `dot`).
#[inline(always)]
pub(super) fn dot3(a: [Real; 3], b: [Real; 3]) -> Real {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// `a − b` per component.
#[inline(always)]
pub(super) fn sub3(a: [Real; 3], b: [Real; 3]) -> [Real; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// The slab rule on one box given by its corners: `(hit, t)` with `t = +∞` on a miss.
#[inline(always)]
pub(super) fn ray_aabb_raw(ray: &Ray, min: [Real; 3], max: [Real; 3]) -> (bool, Real) {
    let o = ray.origin.to_array();
    let inv = ray.inv_dir().to_array();
    let mut tnear = ray.t_min;
    let mut tfar = ray.t_max;
    let mut ok = true;
    for i in 0..3 {
        if ray.parallel()[i] {
            // The slab between the two values, in either order (as on a moving axis); a NaN
            // bound lands in `lo` or `hi` and fails its comparison.
            let (lo, hi) = (min_sel(min[i], max[i]), max_sel(max[i], min[i]));
            ok &= (lo <= o[i]) & (o[i] <= hi);
        } else {
            let a = (min[i] - o[i]) * inv[i];
            let b = (max[i] - o[i]) * inv[i];
            // NaN in `b` lands in `lo`, NaN in `a` lands in `hi`.
            let lo = min_sel(a, b);
            let hi = max_sel(b, a);
            let lo = lo - lo.abs() * SLAB_WIDEN;
            let hi = hi + hi.abs() * SLAB_WIDEN;
            ok &= ordered(lo, hi);
            // A NaN interval bound stays in the accumulator.
            tnear = max_sel(lo, tnear);
            tfar = min_sel(hi, tfar);
        }
    }
    let hit = ok & (tnear <= tfar);
    (hit, if hit { tnear } else { Real::INFINITY })
}

/// Ray/AABB by the slabs method, widened to be conservative: the formula every batch
/// ray/box kernel evaluates per lane (RTR4 §22.7.1).
///
/// With `tnear = t_min`, `tfar = t_max`, for each axis `i`: on an axis where the ray is
/// parallel (`ray.parallel()[i]`) the box is missed unless `o_i` lies between `min_i` and
/// `max_i` (`min_i ≤ o_i ≤ max_i`, or `max_i ≤ o_i ≤ min_i` for an inverted box); otherwise
/// `a = (min_i − o_i)·inv_i`, `b = (max_i − o_i)·inv_i`, `lo = min(a, b) − |min(a, b)|·G`,
/// `hi = max(a, b) + |max(a, b)|·G` with `G = 2γ₃` ([`SLAB_WIDEN`]), `tnear = max(tnear,
/// lo)`, `tfar = min(tfar, hi)`. Hit iff `tnear ≤ tfar`, at `t = tnear` (so `t = t_min` when
/// the origin is inside).
///
/// Degenerate input: a flat box is a closed rectangle and is hit by a ray lying in its
/// plane; an axis counts as parallel exactly when `ray.parallel()[i]` says so (`1/d_i` not
/// finite, so a subnormal `d_i` is treated as zero); NaN in a box field or the ray → miss
/// (see the module's NaN rule); an overflow to ±∞ in `(min − o)·inv` on huge coordinates
/// may make an `∞ − ∞` and so a miss.
///
/// Bound: conservative. On finite input without overflow it never misses a box the exact
/// ray meets within `[t_min, t_max]`; it may report a hit on a box missed by less than the
/// widening, and `t ≤ t_exact` with `t_exact − t ≤ 5γ₃·|t_exact|`.
#[inline]
pub fn ray_aabb(ray: &Ray, b: &Aabb) -> Option<RayHit> {
    let (hit, t) = ray_aabb_raw(ray, b.min.to_array(), b.max.to_array());
    hit.then_some(RayHit { t })
}

/// Möller–Trumbore on one triangle: `(hit, t, u, v)` with `(+∞, 0, 0)` on a miss.
#[inline(always)]
pub(super) fn ray_triangle_raw(
    o: [Real; 3],
    d: [Real; 3],
    t_min: Real,
    t_max: Real,
    v0: [Real; 3],
    v1: [Real; 3],
    v2: [Real; 3],
) -> (bool, Real, Real, Real) {
    let e1 = sub3(v1, v0);
    let e2 = sub3(v2, v0);
    let q = cross3(d, e2);
    let a = dot3(e1, q);
    let s = sub3(o, v0);
    let r = cross3(s, e1);
    let u = dot3(s, q);
    let v = dot3(d, r);
    let t = dot3(e2, r);
    let neg = a < 0.0;
    let a = if neg { -a } else { a };
    let u = if neg { -u } else { u };
    let v = if neg { -v } else { v };
    let t = if neg { -t } else { t };
    let hit =
        (a != 0.0) & (u >= 0.0) & (v >= 0.0) & (u + v <= a) & (t >= t_min * a) & (t <= t_max * a);
    let f = 1.0 / a;
    if hit {
        (true, t * f, u * f, v * f)
    } else {
        (false, Real::INFINITY, 0.0, 0.0)
    }
}

/// Ray/triangle by Möller–Trumbore, two-sided, with the division deferred: the formula every
/// batch ray/triangle kernel evaluates per lane (RTR4 §22.8.1, §22.8.2).
///
/// `e1 = v1 − v0`, `e2 = v2 − v0`, `q = d × e2`, `a = e1 · q`; miss unless `a ≠ 0`;
/// `s = o − v0`, `r = s × e1`, `u' = s · q`, `v' = d · r`, `t' = e2 · r`; when `a < 0` all four
/// are negated; hit iff `u' ≥ 0`, `v' ≥ 0`, `u' + v' ≤ a`, `t' ≥ t_min·a` and `t' ≤ t_max·a`;
/// then `f = 1/a`, `t = t'·f`, `u = u'·f`, `v = v'·f`. Plain multiplies and adds, no fused
/// multiply-add, so every backend rounds alike.
///
/// Degenerate input: a ray lying in the triangle's plane and a zero-area triangle give
/// `a = 0` and miss; NaN anywhere → miss.
///
/// Bound: the decision is exact whenever the products and sums above are exact (for
/// example coordinates on a grid of `k/4` with `|k| ≤ 16`), and there `t`, `u`, `v` are within
/// `γ₂` relative of the exact values. On general input the decision may err for a ray within
/// rounding of an edge or of the interval's ends (no watertightness is claimed).
#[inline]
pub fn ray_triangle(ray: &Ray, tri: &Triangle) -> Option<TriangleHit> {
    let (hit, t, u, v) = ray_triangle_raw(
        ray.origin.to_array(),
        ray.dir().to_array(),
        ray.t_min,
        ray.t_max,
        tri.v0.to_array(),
        tri.v1.to_array(),
        tri.v2.to_array(),
    );
    hit.then_some(TriangleHit { t, u, v })
}

/// Whether a box's corners make a valid [`Aabb`] in the sense of [`Aabb::new`]: every
/// coordinate finite and `min ≤ max` on every axis. Written as `min ≥ −MAX`, `max ≤ MAX`,
/// `min ≤ max` (each false on NaN), which together say exactly that; the row drivers'
/// validity flag.
#[inline(always)]
pub(super) fn box_valid(min: [Real; 3], max: [Real; 3]) -> bool {
    let mut ok = true;
    for i in 0..3 {
        ok &= (min[i] >= -Real::MAX) & (max[i] <= Real::MAX) & (min[i] <= max[i]);
    }
    ok
}

/// Row `r` of a flat array of 3-element rows (`src[3r .. 3r + 3]`), all NaN when it is not
/// inside `src`.
#[inline(always)]
pub(super) fn row3(src: &[Real], r: usize) -> [Real; 3] {
    match r.checked_mul(3).and_then(|a| src.get(a..a.checked_add(3)?)) {
        Some(&[x, y, z]) => [x, y, z],
        _ => [Real::NAN; 3],
    }
}

/// Arvo's squared distance from a centre to a box, compared with `r²`.
#[inline(always)]
pub(super) fn sphere_aabb_raw(c: [Real; 3], r: Real, min: [Real; 3], max: [Real; 3]) -> bool {
    let mut d = 0.0;
    for i in 0..3 {
        // `max_sel(0, x)` returns `x` when `x` is NaN, so NaN reaches `d` and misses.
        let e = max_sel(0.0, min[i] - c[i]) + max_sel(0.0, c[i] - max[i]);
        d += e * e;
    }
    d <= r * r
}

/// Sphere/AABB overlap by Arvo's method: the formula every batch sphere/box kernel evaluates
/// per lane (RTR4 §22.13.2).
///
/// `e_i = max(min_i − c_i, 0) + max(c_i − max_i, 0)`, `d = (e_0² + e_1²) + e_2²`; overlap iff
/// `d ≤ r·r` (closed: touching overlaps).
///
/// Degenerate input: radius 0 is a point, a flat box a rectangle (both closed); a negative
/// radius (only possible through the public fields) acts as its absolute value, since only
/// `r·r` is used; NaN in any field → false; an infinite box side is handled (a box from `−∞`
/// to `+∞` on an axis contains every centre coordinate there).
///
/// Bound: exact whenever the differences and squares are exact (e.g. grid coordinates).
/// Otherwise `d` carries a relative error of at most `γ₅` and `r·r` one of `u`, so the
/// answer can differ from the exact one only when `|d − r²| ≤ γ₆ · max(d, r²)`.
#[inline]
pub fn sphere_aabb(s: &Sphere, b: &Aabb) -> bool {
    sphere_aabb_raw(
        s.center.to_array(),
        s.radius,
        b.min.to_array(),
        b.max.to_array(),
    )
}

/// Closed interval overlap on all three axes.
#[inline(always)]
pub(super) fn aabb_aabb_raw(
    amin: [Real; 3],
    amax: [Real; 3],
    bmin: [Real; 3],
    bmax: [Real; 3],
) -> bool {
    let mut ok = true;
    for i in 0..3 {
        ok &= (amin[i] <= bmax[i]) & (bmin[i] <= amax[i]);
    }
    ok
}

/// AABB/AABB overlap: `a.min_i ≤ b.max_i` and `b.min_i ≤ a.max_i` on every axis; the
/// formula every batch box/box kernel evaluates per lane (RTR4 §22.13.3).
///
/// Degenerate input: flat boxes are closed rectangles, segments or points and overlap what
/// they touch; NaN in any field → false.
///
/// Exact decision (comparisons only, no arithmetic).
#[inline]
pub fn aabb_aabb(a: &Aabb, b: &Aabb) -> bool {
    aabb_aabb_raw(
        a.min.to_array(),
        a.max.to_array(),
        b.min.to_array(),
        b.max.to_array(),
    )
}
