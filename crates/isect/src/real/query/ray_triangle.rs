//! Ray/triangle intersection (RTR4 §22.8): Möller–Trumbore (two-sided and culling), the
//! stored-normal variant of §22.8.1 (Eq. 22.16), and the watertight test of Woop, Benthin and
//! Wald (2013) with an exact hit decision.
//!
//! Every method returns `(t, u, v)` with the hit point `(1 − u − v)·v0 + u·v1 + v·v2`
//! (Eq. 22.11), closed triangles (edges and vertices belong to the triangle) and the ray's
//! closed interval `[t_min, t_max]`. A ray lying in the triangle's plane never hits, and a
//! zero-area triangle is never hit.
//!
//! ## Which one to use
//! - [`watertight`] / [`watertight_pre`] (the [`RayCast`] default): the hit decision is exact
//!   (it agrees with rational arithmetic on every finite input), so a ray can never slip
//!   between two triangles that share an edge or a vertex, and a ray through a shared edge
//!   hits both. Fast float filters decide almost every case; only rays within a few ulps of
//!   an edge, a vertex or an interval end fall back to exact predicates.
//! - [`moller_trumbore`], [`moller_trumbore_culling`], [`with_normal`]: plain float
//!   arithmetic. They agree with the exact answer except within a documented distance of the
//!   triangle's boundary or of the interval ends (see [`moller_trumbore`]).

use super::super::geom::{Ray, Triangle, TriangleHit};
use super::super::{to_f64x3, Real, Vec3};
use super::RayCast;
use crate::exact::{orient3d, rational, sign_rational, triple_sign, Rational};
use glam::Vec3Swizzles;

// ---------------------------------------------------------------------------------------------
// Möller–Trumbore
// ---------------------------------------------------------------------------------------------

/// Möller–Trumbore ray/triangle intersection, two-sided (RTR4 §22.8.1–22.8.2, Eq. 22.15).
///
/// Solves `o + t·d = (1 − u − v)·v0 + u·v1 + v·v2` by Cramer's rule with the division
/// deferred: with `e1 = v1 − v0`, `e2 = v2 − v0`, `q = d × e2`, `a = e1·q`, `s = o − v0`,
/// `r = s × e1`, the scaled unknowns are `u_ = s·q`, `v_ = d·r`, `t_ = e2·r`. When `a < 0` all
/// four are negated (so back faces hit too), and the hit test is
/// `u_ ≥ 0 ∧ v_ ≥ 0 ∧ u_ + v_ ≤ a ∧ t_min·a ≤ t_ ≤ t_max·a`; only then is `1/a` taken. This
/// exact sequence of operations is the prescribed formulation that the SIMD batch kernel
/// follows too, so the two agree bit for bit.
///
/// Degenerate input: `a = 0` (the ray is parallel to or lies in the triangle's plane, or the
/// triangle has zero area) is a miss; so is a NaN reaching `a` or the scaled unknowns (every
/// comparison fails); other non-finite data gives an unspecified answer, never a panic. No
/// epsilon is used: the book's `|a| < ε` rejection is replaced by the exact `a ≠ 0`, and the
/// bounds below say what the rounding costs. Inputs whose products overflow (coordinates
/// beyond about `1e19` in `f32`) or underflow give an unspecified hit/miss (never a panic).
///
/// **Bound (not exact).** Let `u = Real::EPSILON / 2`, `γ_k = k·u / (1 − k·u)`, and for each
/// of the triple products `A = e1·(d×e2)`, `U = s·(d×e2)`, `V = d·(s×e1)`, `T = e2·(s×e1)`
/// (exact values of the float inputs) let `P_X` be its permanent: the sum of the absolute
/// values of its six monomials. Absent underflow and overflow, the computed values satisfy
/// `|â − A| ≤ γ7·P_A`, `|û_ − U| ≤ γ7·P_U`, `|v̂_ − V| ≤ γ7·P_V`, `|t̂_ − T| ≤ γ8·P_T`. The hit
/// decision therefore equals the exact one unless the exact barycentrics `u = U/A`,
/// `v = V/A`, `w = 1 − u − v` or `t = T/A` lie within
/// `|u| ≤ γ7·P_U/|A|`, `|v| ≤ γ7·P_V/|A|`, `|w| ≤ γ8·(P_A + P_U + P_V)/|A|`,
/// `|t − t_min| ≤ γ9·(P_T + |t_min|·P_A)/|A|` (same for `t_max`), or `|A| ≤ γ7·P_A`: the error
/// is confined to a thin band around the boundary, in either direction (a miss or a hit may
/// be wrong there). When the products are exact (coordinates on a coarse grid) the decision
/// is exact. For a hit with `|A| > γ7·P_A`, the returned values satisfy
/// `|û − u| ≤ (γ7·P_U + |u|·γ7·P_A)/(|A| − γ7·P_A)·(1 + γ2) + γ2·|u|`, the same for `v` with
/// `P_V`, and for `t` with `γ8·P_T` in place of `γ7·P_U`.
#[inline]
pub fn moller_trumbore(ray: &Ray, tri: &Triangle) -> Option<TriangleHit> {
    let e1 = tri.v1 - tri.v0;
    let e2 = tri.v2 - tri.v0;
    let q = ray.dir().cross(e2);
    let mut a = e1.dot(q);
    if !(a != 0.0) {
        return None;
    }
    let s = ray.origin - tri.v0;
    let r = s.cross(e1);
    let mut u = s.dot(q);
    let mut v = ray.dir().dot(r);
    let mut t = e2.dot(r);
    if a < 0.0 {
        a = -a;
        u = -u;
        v = -v;
        t = -t;
    }
    mt_accept(a, u, v, t, ray)
}

/// The shared acceptance step of the Möller–Trumbore family: the closed tests on the scaled
/// unknowns (with `a > 0`), then the one division.
#[inline(always)]
fn mt_accept(a: Real, u: Real, v: Real, t: Real, ray: &Ray) -> Option<TriangleHit> {
    if u >= 0.0 && v >= 0.0 && u + v <= a && t >= ray.t_min * a && t <= ray.t_max * a {
        let f = 1.0 / a;
        Some(TriangleHit {
            t: t * f,
            u: u * f,
            v: v * f,
        })
    } else {
        None
    }
}

/// Möller–Trumbore with back-face culling (RTR4 §22.8.2, the one-sided branch).
///
/// Only front faces hit: those for which `a = e1·(d × e2) > 0`, i.e. the ray sees
/// `v0, v1, v2` counter-clockwise (`d · ((v1 − v0) × (v2 − v0)) < 0`). Otherwise identical
/// to [`moller_trumbore`] (same operations, same closed tests, division deferred), without
/// the sign flip.
///
/// Degenerate input: `a ≤ 0` or NaN (back face, parallel, in-plane, zero-area) is a miss.
///
/// **Bound (not exact):** the bounds of [`moller_trumbore`] hold unchanged; a decision can
/// additionally be wrong when `|A| ≤ γ7·P_A` (the face orientation itself is in doubt).
#[inline]
pub fn moller_trumbore_culling(ray: &Ray, tri: &Triangle) -> Option<TriangleHit> {
    let e1 = tri.v1 - tri.v0;
    let e2 = tri.v2 - tri.v0;
    let q = ray.dir().cross(e2);
    let a = e1.dot(q);
    if !(a > 0.0) {
        return None;
    }
    let s = ray.origin - tri.v0;
    let r = s.cross(e1);
    let u = s.dot(q);
    let v = ray.dir().dot(r);
    let t = e2.dot(r);
    mt_accept(a, u, v, t, ray)
}

/// A triangle with its first vertex, both edges and its unnormalized normal stored, for the
/// stored-normal Möller–Trumbore variant (RTR4 §22.8.1, Eq. 22.16).
///
/// Costs 48 (`f32`) or 96 (`f64`) bytes instead of 36/72, and saves a cross product per test.
/// Build it with [`PrecomputedTriangle::new`]; the fields are public for custom layouts and
/// must stay consistent (`n = e1 × e2`), else the answers are those of the inconsistent data.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PrecomputedTriangle {
    /// The first vertex `v0`.
    pub v0: Vec3,
    /// `e1 = v1 − v0`.
    pub e1: Vec3,
    /// `e2 = v2 − v0`.
    pub e2: Vec3,
    /// The unnormalized normal `n = e1 × e2` (front face: the side it points to).
    pub n: Vec3,
}

impl PrecomputedTriangle {
    /// Precomputes `v0`, `e1`, `e2` and `n = e1 × e2` from a triangle (rounded float
    /// arithmetic; a zero-area triangle gets a zero or tiny normal and is then never hit, or
    /// hit only within the bounds of [`with_normal`]).
    #[inline]
    pub fn new(tri: &Triangle) -> Self {
        let e1 = tri.v1 - tri.v0;
        let e2 = tri.v2 - tri.v0;
        Self {
            v0: tri.v0,
            e1,
            e2,
            n: e1.cross(e2),
        }
    }
}

/// The stored-normal Möller–Trumbore variant, two-sided (RTR4 §22.8.1, Eq. 22.16).
///
/// With `n = e1 × e2` stored and `m = s × d` (`s = o − v0`): `a = −n·d`, `u_ = m·e2`,
/// `v_ = −m·e1`, `t_ = n·s`; these equal the scaled unknowns of [`moller_trumbore`] in exact
/// arithmetic. The same sign flip, closed tests and deferred division follow.
///
/// Degenerate input: `a = 0` or NaN (parallel, in-plane, zero normal) is a miss.
///
/// **Bound (not exact):** exactly those of [`moller_trumbore`] (the same triple products,
/// grouped differently, each monomial carrying at most 7 roundings, 8 for `t_`; the rounding
/// of the stored `n = e1 × e2` is among them), the exact values being those of the triangle
/// the [`PrecomputedTriangle`] was built from.
#[inline]
pub fn with_normal(ray: &Ray, tri: &PrecomputedTriangle) -> Option<TriangleHit> {
    let mut a = -tri.n.dot(ray.dir());
    if !(a != 0.0) {
        return None;
    }
    let s = ray.origin - tri.v0;
    let m = s.cross(ray.dir());
    let mut u = m.dot(tri.e2);
    let mut v = -m.dot(tri.e1);
    let mut t = tri.n.dot(s);
    if a < 0.0 {
        a = -a;
        u = -u;
        v = -v;
        t = -t;
    }
    mt_accept(a, u, v, t, ray)
}

// ---------------------------------------------------------------------------------------------
// Watertight (Woop, Benthin, Wald 2013) with exact decisions
// ---------------------------------------------------------------------------------------------

/// Machine epsilon of this twin.
const EPS: Real = Real::EPSILON;
/// Edge-function bound `δ = EDGE_K · M²` (see [`watertight_pre`]).
const EDGE_K: Real = 64.0 * EPS;
/// Bound factor of the sheared `T` and of `T − t_bound·det`.
const T_K: Real = 512.0 * EPS;
/// Absolute (underflow) term of the `T` bound. An underflowing product errs by at most half
/// the smallest subnormal; the bound uses the smallest *normal* number instead (far larger,
/// still negligible) so that the filter itself never computes with subnormals, which cost a
/// microcode assist of ~100 cycles on x86.
const ETA_K: Real = 32.0 * Real::MIN_POSITIVE;
/// The float filter is used only when `M_LO ≤ M ≤ M_HI` (`M` the largest translated
/// coordinate): `2^-60 … 2^60` in `f32`, `2^-500 … 2^500` in `f64`. Inside, no edge function
/// overflows and underflow errors are far below the bound; outside, exact predicates decide.
const M_LO: Real = if Real::EPSILON > 1e-10 {
    8.673617379884035e-19_f64 as Real
} else {
    3.054936363499605e-151_f64 as Real
};
/// See [`M_LO`].
const M_HI: Real = if Real::EPSILON > 1e-10 {
    1.152921504606847e18_f64 as Real
} else {
    3.273390607896142e150_f64 as Real
};
/// Marks an edge sign the float filter could not decide.
const UNDECIDED: i8 = 2;

/// A ray prepared for [`watertight_pre`] (Woop, Benthin, Wald 2013; RTR4 §22.8, "watertight"):
/// the per-ray work done once for many triangles (RTR4 §22.5, precomputation per ray).
///
/// `kz` is the axis of the largest `|d|` component, `kx = kz + 1`, `ky = kz + 2` (mod 3),
/// swapped when `d[kz] < 0` so the winding of the triangles is preserved; the shear is
/// `Sz = 1/d[kz]`, `Sx = d[kx]·Sz`, `Sy = d[ky]·Sz` (one division), which maps the ray to the
/// `+z` axis. [`watertight_pre`] dispatches once on the permutation to a kernel with static
/// swizzles, which computes the sheared coordinates of the three vertices side by side (one
/// SIMD lane per vertex). It also keeps the original
/// origin and direction for the exact fallbacks, and which ends of `[t_min, t_max]` need a
/// test.
///
/// Degenerate rays (zero or non-finite direction or origin via `Ray::new_unchecked`, NaN
/// interval ends, `t_min = +∞` or `t_max = −∞`) are accepted; every triangle then misses.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WatertightRay {
    origin: Vec3,
    dir: Vec3,
    /// The axes `(kx, ky, kz)`, each `< 3`.
    kx: u8,
    ky: u8,
    kz: u8,
    /// `Sx`, `Sy`, `Sz`, splatted.
    sx: Vec3,
    sy: Vec3,
    sz: Vec3,
    /// `T_K·|Sz|`, and `T_K·|t_min| + ETA_K`, `T_K·|t_max| + ETA_K`: the `t` filter's
    /// bound is `M²·(M·tk_sz + tk_lo) + ETA_K` (resp. `tk_hi`).
    tk_sz: Real,
    tk_lo: Real,
    tk_hi: Real,
    t_min: Real,
    t_max: Real,
    check_lo: bool,
    check_hi: bool,
    empty: bool,
}

/// The six `(kx, ky, kz)`: `kz` dominant, `(kx, ky)` cyclic after it or swapped.
const PERMS: [(usize, usize, usize); 6] = [
    (1, 2, 0),
    (2, 1, 0),
    (2, 0, 1),
    (0, 2, 1),
    (0, 1, 2),
    (1, 0, 2),
];

impl WatertightRay {
    /// Prepares a ray: dominant axis, winding swap and shear constants (see the type's doc).
    #[inline]
    pub fn new(ray: &Ray) -> Self {
        let d = ray.dir();
        let ad = d.abs();
        let kz = if ad.x >= ad.y {
            if ad.x >= ad.z {
                0
            } else {
                2
            }
        } else if ad.y >= ad.z {
            1
        } else {
            2
        };
        let da = d.to_array();
        let dz = da[kz];
        let perm = 2 * kz + usize::from(dz < 0.0);
        let (kx, ky, _) = PERMS[perm];
        let sz = 1.0 / dz;
        Self {
            origin: ray.origin,
            dir: d,
            kx: kx as u8,
            ky: ky as u8,
            kz: kz as u8,
            sx: Vec3::splat(da[kx] * sz),
            sy: Vec3::splat(da[ky] * sz),
            sz: Vec3::splat(sz),
            tk_sz: T_K * sz.abs(),
            tk_lo: T_K * ray.t_min.abs() + ETA_K,
            tk_hi: T_K * ray.t_max.abs() + ETA_K,
            t_min: ray.t_min,
            t_max: ray.t_max,
            check_lo: ray.t_min > Real::NEG_INFINITY,
            check_hi: ray.t_max < Real::INFINITY,
            empty: !(ray.t_min < Real::INFINITY)
                || !(ray.t_max > Real::NEG_INFINITY)
                || !ray.origin.is_finite()
                || !d.is_finite(),
        }
    }

    /// The axes `(kx, ky, kz)` of the shear: `kz` is the dominant axis of the direction.
    #[inline]
    pub fn axes(&self) -> (usize, usize, usize) {
        (self.kx as usize, self.ky as usize, self.kz as usize)
    }
}

/// Watertight ray/triangle intersection with an exact hit decision (Woop, Benthin, Wald 2013;
/// RTR4 §22.8). Prepares the ray and calls [`watertight_pre`]; when one ray meets many
/// triangles, build a [`WatertightRay`] once instead.
#[inline]
pub fn watertight(ray: &Ray, tri: &Triangle) -> Option<TriangleHit> {
    watertight_pre(&WatertightRay::new(ray), tri)
}

/// Watertight ray/triangle intersection for a prepared ray: **exact decision** (Woop, Benthin,
/// Wald 2013; RTR4 §22.8).
///
/// The vertices are translated to the ray origin and sheared (see [`WatertightRay`]) so the
/// ray becomes the `+z` axis; the 2D edge functions of the sheared vertices are
/// `U = d·((v2−o)×(v1−o))/|d[kz]|`, `V = d·((v0−o)×(v2−o))/|d[kz]|`,
/// `W = d·((v1−o)×(v0−o))/|d[kz]|`: triple products up to a positive scale. The ray hits the
/// closed triangle iff `U, V, W` are all `≥ 0` or all `≤ 0`, not all zero, and
/// `t = T/det ∈ [t_min, t_max]` with `det = U + V + W`, `T = U·z0 + V·z1 + W·z2`. Each edge
/// function is antisymmetric in its two vertices, and every sign used is the exact one, so a
/// ray through an edge shared by two triangles sees exactly opposite signs there and hits
/// both (closed), and no ray passes between them.
///
/// How the signs are made exact: the edge functions are computed in float (as the paper
/// does, at most 12 roundings per monomial) with the forward error bound `δ = 64·ε·M²`
/// (`ε = Real::EPSILON`, `M` the largest
/// `|coordinate|` of `v_i − o`; valid for `2^-60 ≤ M ≤ 2^60` in `f32`, `2^-500 … 2^500` in
/// `f64`). A sign is taken from the float value when `|value| > δ`; otherwise (and outside
/// that range) it comes from an exact predicate: Shewchuk's `orient3d` on `(o + d, vi, vj, o)`
/// when `o + d` is exact in `f64`, else [`crate::exact::triple_sign`] (filtered, then
/// rational). Likewise `t ≥ t_min` is the sign of `T − t_min·det`, taken from float when its
/// value exceeds `512·ε·M²·(M/|d[kz]| + |t_min|) + 32·μ·(M² + 1)` (`μ = Real::MIN_POSITIVE`,
/// covering underflow), else from `orient3d(v0, v1, v2, o)` (`t_min = 0`) or rational
/// arithmetic; the same for `t_max`.
///
/// Degenerate input: all three edge functions zero (the ray lies in the triangle's plane and
/// crosses it, or a zero-area triangle is hit edge-on) is a miss, and `det = 0` is only
/// possible in that case; a zero-area triangle is therefore never hit. A zero direction
/// misses. NaN or infinite coordinates, NaN interval ends, `t_min = +∞` or `t_max = −∞` miss.
///
/// **Bound on `(t, u, v)`** (the decision is exact; the values are rounded). Let
/// `Δ = |n·d|/|d[kz]|` with `n = (v1 − v0) × (v2 − v0)` exact, `u, v, t` the exact values and
/// `ε = Real::EPSILON`. When every sign was decided by the float filter,
/// `|û − u| ≤ δ·(1 + 3|u|)/(Δ − 3δ) + 2ε·|u|` (same for `v`) and
/// `|t̂ − t| ≤ (δ_T + 3δ·|t|)/(Δ − 3δ) + 2ε·|t|` with
/// `δ_T = 512·ε·M³/|d[kz]| + 32·μ·(M² + 1)`, whenever `Δ > 3δ`. When any sign needed an
/// exact predicate, `(t, u, v)` are recomputed from the unsheared triple products in `f64`:
/// the same bounds hold with `ε64 = f64::EPSILON` and `δ' = 32·ε64·|d[kz]|·M²`,
/// `δ'_T = 32·ε64·M³`, `Δ' = |n·d|` in place of `ε, δ, δ_T, Δ`, plus `ε·|x|` for the final
/// rounding to `Real` (values out of `f64`'s safe range are computed in rationals and
/// correctly rounded). In every case the result is clamped so that `t ∈ [t_min, t_max]`,
/// `u, v ≥ 0` and `u + v ≤ 1` (the exact values lie there, so clamping only reduces errors);
/// `t` may round to `+∞` when the exact `t` exceeds `Real::MAX` and `t_max = +∞`.
#[inline]
pub fn watertight_pre(r: &WatertightRay, tri: &Triangle) -> Option<TriangleHit> {
    if r.empty {
        return None;
    }
    let a = tri.v0 - r.origin;
    let b = tri.v1 - r.origin;
    let c = tri.v2 - r.origin;
    // Rows over the three vertices (structure of arrays): row k holds coordinate k; picked by
    // index (no branch on the permutation, which varies from ray to ray).
    let rows = [
        Vec3::new(a.x, b.x, c.x),
        Vec3::new(a.y, b.y, c.y),
        Vec3::new(a.z, b.z, c.z),
    ];
    let (rx, ry, rz) = (
        rows[r.kx as usize],
        rows[r.ky as usize],
        rows[r.kz as usize],
    );
    let m = rx.abs().max(ry.abs()).max(rz.abs()).max_element();
    // Sheared x and y of the three vertices, `p[kx] − Sx·p[kz]` lane by lane.
    let x = rx - r.sx * rz;
    let y = ry - r.sy * rz;
    // (U, V, W) = (Cx·By − Cy·Bx, Ax·Cy − Ay·Cx, Bx·Ay − By·Ax).
    let uvw = x.zxy() * y.yzx() - y.zxy() * x.yzx();
    if !(M_LO..=M_HI).contains(&m) {
        // Out of the filter's range, or NaN.
        return watertight_slow(r, tri, [UNDECIDED; 3]);
    }
    let m2 = m * m;
    let err = EDGE_K * m2;
    let pos = uvw.cmpgt(Vec3::splat(err)).bitmask();
    let neg = uvw.cmplt(Vec3::splat(-err)).bitmask();
    if pos != 0 && neg != 0 {
        return None;
    }
    if pos != 7 && neg != 7 {
        let sign = |bit: u32| -> i8 {
            if pos & bit != 0 {
                1
            } else if neg & bit != 0 {
                -1
            } else {
                UNDECIDED
            }
        };
        return watertight_slow(r, tri, [sign(1), sign(2), sign(4)]);
    }
    let sigma: Real = if pos == 7 { 1.0 } else { -1.0 };
    let det = uvw.element_sum();
    let t_num = (uvw * (r.sz * rz)).element_sum();
    if r.check_lo || r.check_hi {
        // The bound 512·ε·M²·(M·|Sz| + |t_bound|) + 32·μ·(M² + 1), regrouped.
        let msz = m * r.tk_sz;
        if r.check_lo {
            let x = (t_num - r.t_min * det) * sigma;
            let ex = m2 * (msz + r.tk_lo) + ETA_K;
            let xa = x.abs();
            if xa > ex && xa < Real::INFINITY {
                if x < 0.0 {
                    return None;
                }
            } else if !t_side_exact(r, tri, sigma > 0.0, r.t_min, false)? {
                return None;
            }
        }
        if r.check_hi {
            let y = (r.t_max * det - t_num) * sigma;
            let ey = m2 * (msz + r.tk_hi) + ETA_K;
            let ya = y.abs();
            if ya > ey && ya < Real::INFINITY {
                if y < 0.0 {
                    return None;
                }
            } else if !t_side_exact(r, tri, sigma > 0.0, r.t_max, true)? {
                return None;
            }
        }
    }
    let f = 1.0 / det;
    let t = t_num * f;
    if !(t.abs() < Real::INFINITY) {
        return Some(outputs_slow(r, tri));
    }
    // Clamps written as selects (the values are not NaN here): plain min/max instructions.
    let bary = uvw * f;
    let hu = if bary.y > 1.0 { 1.0 } else { bary.y };
    let hv = if bary.z > 1.0 - hu { 1.0 - hu } else { bary.z };
    let t = if t < r.t_min { r.t_min } else { t };
    let t = if t > r.t_max { r.t_max } else { t };
    Some(TriangleHit { t, u: hu, v: hv })
}

/// The exact path of [`watertight_pre`]: `known` holds the edge signs the float filter
/// decided (`UNDECIDED` elsewhere).
#[cold]
#[inline(never)]
fn watertight_slow(r: &WatertightRay, tri: &Triangle, known: [i8; 3]) -> Option<TriangleHit> {
    let d = to_f64x3(r.dir);
    let o = to_f64x3(r.origin);
    let p = [to_f64x3(tri.v0), to_f64x3(tri.v1), to_f64x3(tri.v2)];
    // U: edge (v2, v1); V: edge (v0, v2); W: edge (v1, v0).
    let pairs = [(2, 1), (0, 2), (1, 0)];
    let mut signs = known;
    let (mut any_pos, mut any_neg) = (false, false);
    for &s in &known {
        any_pos |= s == 1;
        any_neg |= s == -1;
    }
    for (k, &(i, j)) in pairs.iter().enumerate() {
        if signs[k] == UNDECIDED {
            signs[k] = edge_sign_exact(d, p[i], p[j], o)?;
            any_pos |= signs[k] == 1;
            any_neg |= signs[k] == -1;
            if any_pos && any_neg {
                return None;
            }
        }
    }
    if any_pos == any_neg {
        // Mixed signs, or all three zero (ray in the plane, or a zero-area triangle).
        return None;
    }
    if r.check_lo && !t_side_exact(r, tri, any_pos, r.t_min, false)? {
        return None;
    }
    if r.check_hi && !t_side_exact(r, tri, any_pos, r.t_max, true)? {
        return None;
    }
    Some(outputs_slow(r, tri))
}

/// Exact test of one end of the interval: with `det > 0` iff `det_positive`, is
/// `t ≥ bound` (`upper = false`) or `t ≤ bound` (`upper = true`)? `t = N/D` with
/// `N = n·(v0 − o)`, `D = n·d`, `n = (v1 − v0) × (v2 − v0)`, and `sign(D) = −sign(det)`.
/// `None` on non-finite data.
fn t_side_exact(
    r: &WatertightRay,
    tri: &Triangle,
    det_positive: bool,
    bound: Real,
    upper: bool,
) -> Option<bool> {
    let o = to_f64x3(r.origin);
    let d = to_f64x3(r.dir);
    let v = [to_f64x3(tri.v0), to_f64x3(tri.v1), to_f64x3(tri.v2)];
    let bound = bound as f64;
    // s = sign(N − bound·D).
    let s = if bound == 0.0 && all_safe(&[o, v[0], v[1], v[2]]) {
        orient3d(v[0], v[1], v[2], o)
    } else {
        let q = |x: [f64; 3]| q3(x);
        let (qo, qd) = (q(o)?, q(d)?);
        let (a, b, c) = (q(v[0])?, q(v[1])?, q(v[2])?);
        let n = qcross(&qsub(&b, &a), &qsub(&c, &a));
        let nn = qdot(&n, &qsub(&a, &qo));
        let dd = qdot(&n, &qd);
        sign_rational(&(nn - rational(bound)? * dd))
    };
    let sd: i8 = if det_positive { -1 } else { 1 };
    let side = if upper { -s } else { s };
    Some(sd * side >= 0)
}

/// `(t, u, v)` of a hit decided on the exact path: the unsheared triple products in `f64`
/// (safe range), else rationals; clamped as [`watertight_pre`] documents.
fn outputs_slow(r: &WatertightRay, tri: &Triangle) -> TriangleHit {
    let o = to_f64x3(r.origin);
    let d = to_f64x3(r.dir);
    let v = [to_f64x3(tri.v0), to_f64x3(tri.v1), to_f64x3(tri.v2)];
    let mut out = None;
    if all_safe(&[o, d, v[0], v[1], v[2]]) {
        let a = sub3(v[0], o);
        let b = sub3(v[1], o);
        let c = sub3(v[2], o);
        let uu = dot3(d, cross3(c, b));
        let vv = dot3(d, cross3(a, c));
        let ww = dot3(d, cross3(b, a));
        let s = uu + vv + ww;
        let n = dot3(a, cross3(b, c));
        let (t, u, w) = (n / -s, vv / s, ww / s);
        if s != 0.0 && t.abs() <= f64::MAX && u.is_finite() && w.is_finite() {
            out = Some((t, u, w));
        }
    }
    let (t, u, w) = out
        .or_else(|| outputs_rational(o, d, v))
        .unwrap_or((r.t_min as f64, 0.0, 0.0));
    // Finite here; `1 − hu ≥ 0`, so neither clamp can panic.
    let hu = (u as Real).clamp(0.0, 1.0);
    let hv = (w as Real).clamp(0.0, 1.0 - hu);
    TriangleHit {
        t: (t as Real).max(r.t_min).min(r.t_max),
        u: hu,
        v: hv,
    }
}

fn outputs_rational(o: [f64; 3], d: [f64; 3], v: [[f64; 3]; 3]) -> Option<(f64, f64, f64)> {
    use num_traits::ToPrimitive;
    let (qo, qd) = (q3(o)?, q3(d)?);
    let a = qsub(&q3(v[0])?, &qo);
    let b = qsub(&q3(v[1])?, &qo);
    let c = qsub(&q3(v[2])?, &qo);
    let uu = qdot(&qd, &qcross(&c, &b));
    let vv = qdot(&qd, &qcross(&a, &c));
    let ww = qdot(&qd, &qcross(&b, &a));
    let s = &uu + &vv + &ww;
    if sign_rational(&s) == 0 {
        return None;
    }
    let n = qdot(&a, &qcross(&b, &c));
    let t = (-n / &s).to_f64()?;
    Some((t, (vv / &s).to_f64()?, (ww / &s).to_f64()?))
}

impl RayCast for Triangle {
    type Hit = TriangleHit;
    /// The default ray/triangle test: [`watertight`] (exact decision, closed triangle).
    #[inline]
    fn ray_cast(&self, ray: &Ray) -> Option<TriangleHit> {
        watertight(ray, self)
    }
}

// ---------------------------------------------------------------------------------------------
// Exact helpers (shared with ray_polygon)
// ---------------------------------------------------------------------------------------------

/// `2^-200` and `2^200`: inside this range (or zero) no product of up to four `f64` values,
/// and no tail term of Shewchuk's expansions, underflows or overflows, so the `f64` filters
/// and `orient3d` are rigorous. Every `f32` value lies inside.
const SAFE_LO: f64 = 6.223015277861142e-61;
const SAFE_HI: f64 = 1.6069380442589903e60;

#[inline]
pub(super) fn safe(x: f64) -> bool {
    x == 0.0 || (x.abs() >= SAFE_LO && x.abs() <= SAFE_HI)
}

pub(super) fn all_safe(vs: &[[f64; 3]]) -> bool {
    vs.iter().all(|v| v.iter().all(|&x| safe(x)))
}

/// Exact sign of `d · ((a − o) × (b − o))`; `None` when an input is not finite.
///
/// Uses `orient3d(o + d, a, b, o)` when `o + d` is exact in `f64` (Shewchuk's adaptive
/// predicate), else [`triple_sign`] (f64 filter, then rationals); out of the safe range,
/// rationals directly.
pub(super) fn edge_sign_exact(d: [f64; 3], a: [f64; 3], b: [f64; 3], o: [f64; 3]) -> Option<i8> {
    let all = [d, a, b, o];
    if !all.iter().all(|v| v.iter().all(|x| x.is_finite())) {
        return None;
    }
    if !all_safe(&all) {
        let (qd, qa, qb, qo) = (q3(d)?, q3(a)?, q3(b)?, q3(o)?);
        return Some(sign_rational(&qdot(
            &qd,
            &qcross(&qsub(&qa, &qo), &qsub(&qb, &qo)),
        )));
    }
    if let Some(p) = exact_sum3(o, d) {
        return Some(orient3d(p, a, b, o));
    }
    Some(triple_sign(d, a, b, o))
}

/// `x + y` when it is exact in `f64` (Knuth's two-sum error is zero on every component).
#[inline]
pub(super) fn exact_sum3(x: [f64; 3], y: [f64; 3]) -> Option<[f64; 3]> {
    let mut s = [0.0; 3];
    for i in 0..3 {
        let sum = x[i] + y[i];
        let bb = sum - x[i];
        let err = (x[i] - (sum - bb)) + (y[i] - bb);
        if err != 0.0 || !sum.is_finite() {
            return None;
        }
        s[i] = sum;
    }
    Some(s)
}

pub(super) fn q3(v: [f64; 3]) -> Option<[Rational; 3]> {
    Some([rational(v[0])?, rational(v[1])?, rational(v[2])?])
}

pub(super) fn qsub(a: &[Rational; 3], b: &[Rational; 3]) -> [Rational; 3] {
    [&a[0] - &b[0], &a[1] - &b[1], &a[2] - &b[2]]
}

pub(super) fn qcross(a: &[Rational; 3], b: &[Rational; 3]) -> [Rational; 3] {
    [
        &a[1] * &b[2] - &a[2] * &b[1],
        &a[2] * &b[0] - &a[0] * &b[2],
        &a[0] * &b[1] - &a[1] * &b[0],
    ]
}

pub(super) fn qdot(a: &[Rational; 3], b: &[Rational; 3]) -> Rational {
    &a[0] * &b[0] + &a[1] * &b[1] + &a[2] * &b[2]
}

#[inline]
fn sub3(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

#[inline]
fn cross3(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

#[inline]
fn dot3(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: Real, y: Real, z: Real) -> Vec3 {
        Vec3::new(x, y, z)
    }

    #[test]
    fn shared_edge_hits_both() {
        let t1 = Triangle {
            v0: v(0.0, 0.0, 0.0),
            v1: v(1.0, 0.0, 0.0),
            v2: v(0.0, 1.0, 0.0),
        };
        let t2 = Triangle {
            v0: v(1.0, 0.0, 0.0),
            v1: v(1.0, 1.0, 0.0),
            v2: v(0.0, 1.0, 0.0),
        };
        let ray = Ray::new(v(0.5, 0.5, 1.0), v(0.0, 0.0, -1.0)).unwrap();
        assert!(watertight(&ray, &t1).is_some());
        assert!(watertight(&ray, &t2).is_some());
        let h = watertight(&ray, &t1).unwrap();
        assert_eq!(h.t, 1.0);
        assert_eq!((h.u, h.v), (0.5, 0.5));
    }
}
