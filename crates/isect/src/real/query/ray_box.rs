//! Ray/box intersection (RTR4 §22.7): the slabs method for AABBs and OBBs (§22.7.1), its
//! generalization to k-DOPs and convex polyhedra (Cyrus–Beck clipping), and the ray slope
//! method of Eisemann et al. (§22.7.2).
//!
//! ## Convention
//! Every box here is a closed solid; the ray is the closed segment
//! `{o + t·d : t ∈ [t_min, t_max]}` (ends may be infinite; `d` need not be unit length). A hit
//! is the first point of the solid on the segment, `t = max(t_enter, t_min)`: a segment that
//! starts inside or on the boundary hits at `t_min`, and a grazing ray (along a face or an
//! edge, or touching a corner) hits. The `*_interval` forms return the whole clipped interval
//! `[t_lo, t_hi]`, whose upper end is the book's exit point for an origin inside.
//!
//! ## Which methods are exact
//! * [`slabs`] / [`slabs_interval`] follow a prescribed, **conservative** floating-point rule
//!   (shared with the batch kernels): each slab's entry/exit parameter is widened by the
//!   relative factor [`SLAB_WIDENING`] `= 2γ₃`, which covers the three roundings of
//!   `(bound − o)·(1/d)`. They never miss a true hit (touching included) and may report a hit
//!   for a segment passing within `11u·|bound − oᵢ|` of a face (`u` the unit roundoff). The
//!   reported `t` is never later than the exact entry and within `11u·|t_exact|` of it.
//!   [`slabs_exact`] is the exact decision beside it.
//! * [`slope`] / [`slope_hit`] (the ray slope method) are conservative with a documented
//!   margin, see [`SlopeRay`].
//! * [`slabs_obb`], [`kdop`], [`convex_polyhedron`] and their `*_interval` forms are **exact
//!   decisions**: each plane crossing is computed with a forward error bound, the interval is
//!   clipped twice (widened: a certain miss if empty; narrowed: a certain hit if not empty), and
//!   only the rare cases in between are decided in rational arithmetic. Their `t` is never
//!   later than the exact entry: `0 ≤ t_exact − t ≤ 20u·K`, where `K` is the largest, over the
//!   bounding planes the ray crosses, of `(P_num + |t_exact|·Σ|nⱼdⱼ|)/|n·d|`, `n` the plane
//!   normal and `P_num` the sum of the absolute values of the terms of the plane's offset from
//!   the origin (`Σ|nⱼ(cⱼ − oⱼ)| + h` for an OBB slab, `|bound| + Σ|nⱼoⱼ|` for a k-DOP slab,
//!   `Σ|nⱼoⱼ| + |d|` for a polyhedron plane) — a few ulps of the problem's scale divided by the
//!   sine of the crossing angle. Planes the ray crosses at a grazing angle (`|n·d|` within about
//!   `16u·Σ|nⱼdⱼ|` of zero, but not exactly zero) hand the whole query to the exact path, which then also supplies
//!   `t` (the exact entry rounded down).
//!
//! ## Degenerate and non-finite input
//! A flat box (`min = max` on an axis) is a rectangle, segment or point and is hit only by
//! segments that touch it. A zero direction makes the segment the point `o`. For the exact
//! methods an inverted box (`min > max`) is empty, and a NaN or infinite coordinate anywhere,
//! or an empty interval (`t_min > t_max`, `t_min = +∞` or `t_max = −∞`), gives no hit. The
//! slab rule's own treatment (an inverted box is the box spanned by its corners) is
//! documented on [`slabs`].

use super::super::geom::{Aabb, ConvexPolyhedron, Kdop, Obb, Ray, RayHit};
use super::super::{Real, Vec3};
use super::RayCast;
use crate::exact::{rational, sign_rational, Rational};

/// Unit roundoff of this twin.
const U: Real = Real::EPSILON * 0.5;
/// `γ₃ = 3u/(1 − 3u)`: the relative error bound of three roundings.
const GAMMA3: Real = 3.0 * U / (1.0 - 3.0 * U);

/// The relative widening `G = 2γ₃` (`γ₃ = 3u/(1 − 3u)`, `u = Real::EPSILON / 2`) that the
/// conservative slab rule applies to every slab parameter: `lo − |lo|·G`, `hi + |hi|·G`
/// (RTR4 §22.7.1; the same factor pbrt and Ize use to make slab tests watertight).
pub const SLAB_WIDENING: Real = 2.0 * GAMMA3;

/// `max` / `min` that keep the second argument when the comparison fails (NaN).
#[inline(always)]
fn fmax(x: Real, y: Real) -> Real {
    if x > y {
        x
    } else {
        y
    }
}
#[inline(always)]
fn fmin(x: Real, y: Real) -> Real {
    if x < y {
        x
    } else {
        y
    }
}

// ---------------------------------------------------------------------------------------------
// Slabs (AABB), the prescribed conservative rule.

/// One slab of the prescribed rule (scalar form). Returns false when the slab certainly
/// excludes the ray (parallel and outside the slab between `mn` and `mx`) or produced a NaN.
#[inline(always)]
fn slab_axis(
    o: Real,
    inv: Real,
    mn: Real,
    mx: Real,
    par: bool,
    tn: &mut Real,
    tf: &mut Real,
) -> bool {
    if par {
        // The slab between the two values, in either order (as on a moving axis); a NaN
        // bound lands in `lo` or `hi` and fails its comparison.
        let (lo, hi) = (fmin(mn, mx), fmax(mx, mn));
        return (lo <= o) & (o <= hi);
    }
    let a = (mn - o) * inv;
    let b = (mx - o) * inv;
    // One of lo/hi is NaN when a or b is: caught by `lo <= hi`.
    let (lo, hi) = if a < b { (a, b) } else { (b, a) };
    let lo = lo - lo.abs() * SLAB_WIDENING;
    let hi = hi + hi.abs() * SLAB_WIDENING;
    *tn = if lo > *tn { lo } else { *tn };
    *tf = if hi < *tf { hi } else { *tf };
    lo <= hi
}

/// Per-component `min`/`max` with the x86 `MINPS`/`MAXPS` semantics of the batch kernels'
/// `min_sel`/`max_sel` (`min_sel(a, b) = if a < b { a } else { b }`: a NaN in either operand,
/// or a tie, gives `b`), for this twin's vector type. On `Vec3A` these are single `minps` /
/// `maxps` instructions; `DVec3`'s own `min`/`max` follow IEEE `minNum`, so the `f64` twin
/// spells the selects out.
trait SelMinMax: Copy {
    /// True when the three components are one vector register (`Vec3A`): per-axis work is
    /// then one instruction, so the rule's per-axis widening is applied as written; the
    /// scalar `DVec3` widens the two reduced values instead (the same bits, see
    /// [`slabs_core`]).
    const SIMD: bool;
    fn min_sel(self, other: Self) -> Self;
    fn max_sel(self, other: Self) -> Self;
}

impl SelMinMax for glam::Vec3A {
    const SIMD: bool = true;
    #[inline(always)]
    fn min_sel(self, other: Self) -> Self {
        // glam's SSE2 backend (used whenever SSE2 is enabled, as on every x86-64 target)
        // implements `min` as `_mm_min_ps(self, other)`; elsewhere the select is spelled out.
        #[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
        {
            self.min(other)
        }
        #[cfg(not(all(target_arch = "x86_64", target_feature = "sse2")))]
        {
            glam::Vec3A::select(self.cmplt(other), self, other)
        }
    }
    #[inline(always)]
    fn max_sel(self, other: Self) -> Self {
        #[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
        {
            self.max(other)
        }
        #[cfg(not(all(target_arch = "x86_64", target_feature = "sse2")))]
        {
            glam::Vec3A::select(self.cmpgt(other), self, other)
        }
    }
}

impl SelMinMax for glam::DVec3 {
    const SIMD: bool = false;
    #[inline(always)]
    fn min_sel(self, other: Self) -> Self {
        let m = |a: f64, b: f64| if a < b { a } else { b };
        glam::DVec3::new(m(self.x, other.x), m(self.y, other.y), m(self.z, other.z))
    }
    #[inline(always)]
    fn max_sel(self, other: Self) -> Self {
        let m = |a: f64, b: f64| if a > b { a } else { b };
        glam::DVec3::new(m(self.x, other.x), m(self.y, other.y), m(self.z, other.z))
    }
}

/// The prescribed slab rule: `(hit, t_near, t_far)`.
///
/// The three slabs run at once: `lo = min_sel(a, b)`, `hi = max_sel(b, a)` per axis (a NaN in
/// `a` lands in `hi`, one in `b` in `lo`, so `lo ≤ hi` on every axis is false exactly when a
/// NaN appeared), then `t_near = max_sel(max_sel(lo_z, lo_y), max_sel(lo_x, t_min))` — the
/// rule's sequential `max_sel(lo_z, max_sel(lo_y, max_sel(lo_x, t_min)))` reassociated: both
/// return the earliest (in the order `t_min`, x, y, z) of the largest values, so they agree
/// bit for bit, signed zeros included — and likewise `t_far`.
///
/// On `Vec3A` each axis is widened as the rule says (one vector operation for all three) and
/// the parallel mask is not read: a parallel axis (`1/dᵢ = ±∞`) whose origin lies strictly
/// inside the slab gives `lo = −∞`, `hi = +∞` (no constraint, which is the rule's answer, and
/// `±∞` never changes the bits of `t_near`/`t_far`); every other parallel case makes a NaN
/// (`0·∞` for an origin on a face, `∞ − ∞` when widening `±∞` for an origin outside, or a NaN
/// `1/dᵢ`), so some `lo ≤ hi` fails. That failure — also a NaN input or an overflowed slab
/// parameter — is rare, and only then does the per-axis form run, which applies the parallel
/// mask and gives the rule's answer. On the scalar `DVec3` (with no parallel axis) the two
/// reduced values are widened instead: the widening `x ↦ x − |x|·G` is monotone and keeps the
/// sign of zero, so the earliest largest widened value is the widening of the earliest largest
/// one (same bits), and a NaN from widening `±∞` appears there exactly when it appears on some
/// axis (checked by `lo ≤ hi` after the widening).
#[inline(always)]
fn slabs_core(ray: &Ray, b: &Aabb) -> (bool, Real, Real) {
    if <Vec3 as SelMinMax>::SIMD {
        let (lo, hi) = slab_params(ray, b);
        let lo = lo - lo.abs() * SLAB_WIDENING;
        let hi = hi + hi.abs() * SLAB_WIDENING;
        let tn = fmax(fmax(lo.z, lo.y), fmax(lo.x, ray.t_min));
        let tf = fmin(fmin(hi.z, hi.y), fmin(hi.x, ray.t_max));
        if !lo.cmple(hi).all() {
            return slabs_core_parallel(ray, b);
        }
        // No hit/miss branch: it would be mispredicted about half the time at a 50% hit rate
        // on data the predictor has not learned.
        return (tn <= tf, tn, tf);
    }
    // On the scalar `DVec3` the parameters are computed only once no axis is parallel: ahead
    // of the test they cost the f64 row 60% (4.98 → 8.04 ns at a 50% hit rate).
    if !ray.any_parallel() {
        let (lo, hi) = slab_params(ray, b);
        let ordered = lo.cmple(hi).all();
        let lm = fmax(fmax(lo.z, lo.y), lo.x);
        let hm = fmin(fmin(hi.z, hi.y), hi.x);
        let lm = lm - lm.abs() * SLAB_WIDENING;
        let hm = hm + hm.abs() * SLAB_WIDENING;
        let tn = fmax(lm, ray.t_min);
        let tf = fmin(hm, ray.t_max);
        return (ordered & (lm <= hm) & (tn <= tf), tn, tf);
    }
    slabs_core_parallel(ray, b)
}

/// The unwidened slab parameters of all three axes, ordered per axis: `lo = min_sel(a, b)`,
/// `hi = max_sel(b, a)` with `a = (min − o)·inv`, `b = (max − o)·inv`.
#[inline(always)]
fn slab_params(ray: &Ray, b: &Aabb) -> (Vec3, Vec3) {
    let a = (b.min - ray.origin) * ray.inv_dir();
    let c = (b.max - ray.origin) * ray.inv_dir();
    (a.min_sel(c), c.max_sel(a))
}

/// [`slabs_core`] axis by axis: for a ray with a parallel axis, and (on `Vec3A`) whenever a
/// slab gave a NaN.
///
/// Rare, but inlined all the same: it makes no call, and a call here (even a cold one) would
/// clobber every vector register of the usual calling convention, so a caller's loop keeping
/// a float live across [`slabs`] (a running `t_max`, an accumulator) would have to keep it
/// in memory on every iteration.
#[inline(always)]
fn slabs_core_parallel(ray: &Ray, b: &Aabb) -> (bool, Real, Real) {
    let p = ray.parallel();
    let (o, inv) = (ray.origin, ray.inv_dir());
    let (mut tn, mut tf) = (ray.t_min, ray.t_max);
    let ok = slab_axis(o.x, inv.x, b.min.x, b.max.x, p[0], &mut tn, &mut tf)
        & slab_axis(o.y, inv.y, b.min.y, b.max.y, p[1], &mut tn, &mut tf)
        & slab_axis(o.z, inv.z, b.min.z, b.max.z, p[2], &mut tn, &mut tf);
    (ok & (tn <= tf), tn, tf)
}

/// The first hit of the ray on the closed AABB by the slabs method (Kay–Kajiya, RTR4 §22.7.1),
/// with the conservative rule shared with the batch kernels.
///
/// The rule, exactly: `t_near = t_min`, `t_far = t_max`; for each axis `i`, if
/// `ray.parallel()[i]` the origin must lie in the closed slab between `min_i` and `max_i`
/// (`min_i ≤ o_i ≤ max_i`, or `max_i ≤ o_i ≤ min_i` for an inverted box; false on NaN) and the
/// slab adds no constraint; otherwise `a = (min_i − o_i)·inv_i`, `b = (max_i − o_i)·inv_i`,
/// `lo = min(a, b) − |min(a, b)|·G`, `hi = max(a, b) + |max(a, b)|·G` with
/// `G =` [`SLAB_WIDENING`], `t_near = max(t_near, lo)`, `t_far = min(t_far, hi)`. Hit iff
/// `t_near ≤ t_far`, at `t = t_near`.
///
/// Degenerate input: a segment starting inside the box hits at `t_min` (every `lo` is then at
/// most `t_min`); a zero direction (all axes parallel) hits at `t_min` iff the origin is in the
/// box. A NaN in the box, the origin, `t_min` or `t_max` gives no hit; a NaN direction
/// component is marked parallel by [`Ray`] and so only its origin test applies. A direction
/// component whose reciprocal overflows (`|dᵢ| < 1/Real::MAX`) counts as parallel. A slab
/// whose entry overflows to `+∞` (or exit to `−∞`) makes the widening NaN: no hit. An
/// inverted box (`min > max`, only through the fields) is the box spanned by its corners: on
/// every axis the rule uses the slab between the two values. The rule does not special-case
/// an interval holding no finite `t`: with every axis parallel, `[+∞, +∞]` reports `t = +∞`.
///
/// **Conservative**, not exact: never misses a true hit (for direction components that are
/// zero or have a finite reciprocal, and slab parameters above the subnormal range); may
/// report a hit for a segment that only meets the box grown on each face by
/// `11u·|bound − oᵢ|` (`u = Real::EPSILON / 2`). On a hit of the exact box,
/// `t_exact − 11u·|t_exact| ≤ t ≤ t_exact`. See [`slabs_exact`] for the exact decision.
#[inline]
pub fn slabs(ray: &Ray, b: &Aabb) -> Option<RayHit> {
    let (hit, tn, _) = slabs_core(ray, b);
    if hit {
        Some(RayHit { t: tn })
    } else {
        None
    }
}

/// The clipped interval `[t_near, t_far]` of the ray inside the AABB by the slab rule of
/// [`slabs`] (RTR4 §22.7.1); `t_far` is the exit (the book's answer for an origin inside).
///
/// Degenerate input as [`slabs`]. **Conservative**: the interval contains the exact one
/// (`t_near ≤` exact entry, `t_far ≥` exact exit), each end within `11u·|t|` of the exact end
/// when the exact segment hits.
#[inline]
pub fn slabs_interval(ray: &Ray, b: &Aabb) -> Option<(Real, Real)> {
    let (hit, tn, tf) = slabs_core(ray, b);
    if hit {
        Some((tn, tf))
    } else {
        None
    }
}

// ---------------------------------------------------------------------------------------------
// Exact slabs: division-free comparisons, filtered, with a rational fallback.

/// Relative filter bound of `(x₂ − y₂)k₂ − (x₁ − y₁)k₁` in `f64` (≥ γ₃/(1 − γ₂), rounded up).
const LE_C: f64 = 4.0 * f64::EPSILON * 0.5;
/// Absolute filter slack for products that underflow.
const LE_ETA: f64 = 4.0 * f64::MIN_POSITIVE;

/// Exactly `(x₁ − y₁)·k₁ ≤ (x₂ − y₂)·k₂` for finite inputs: filtered `f64`, then rationals.
fn le_exact(x1: f64, y1: f64, k1: f64, x2: f64, y2: f64, k2: f64) -> bool {
    let p1 = (x1 - y1) * k1;
    let p2 = (x2 - y2) * k2;
    let v = p2 - p1;
    let e = LE_C * (p1.abs() + p2.abs()) + LE_ETA;
    if v > e {
        return true;
    }
    if v < -e {
        return false;
    }
    let q = |x: f64| rational(x).unwrap_or_default();
    let lhs = (q(x1) - q(y1)) * q(k1);
    let rhs = (q(x2) - q(y2)) * q(k2);
    sign_rational(&(rhs - lhs)) >= 0
}

#[inline(always)]
fn finite3(v: [f64; 3]) -> bool {
    v.iter().all(|x| x.is_finite())
}

/// Whether the closed segment meets the closed AABB, decided exactly (RTR4 §22.7.1 without
/// divisions).
///
/// With `nᵢ`/`fᵢ` the near/far bound on a moving axis (`dᵢ ≠ 0`), the segment meets the box iff
/// every near crossing precedes every far crossing and the interval ends:
/// `(nᵢ − oᵢ)·sᵢ·|dⱼ| ≤ (fⱼ − oⱼ)·sⱼ·|dᵢ|`, `t_min·|dⱼ| ≤ (fⱼ − oⱼ)·sⱼ` and
/// `(nⱼ − oⱼ)·sⱼ ≤ t_max·|dⱼ|` (`s = sign(d)`); on a still axis (`dᵢ = 0` exactly, including
/// `−0`) the origin must be in the slab. Each comparison is a filtered `f64` evaluation with a
/// rational fallback.
///
/// Touching counts. A zero direction: whether the origin is in the box. An inverted box
/// (`min > max`) is empty. NaN or infinite coordinates, or an empty interval: `false`.
///
/// A cheap filter runs first: the slab parameters with the reciprocal recomputed from `d`,
/// widened (a certain miss when the widened interval is empty) and narrowed (a certain hit
/// when the narrowed one is not) by their rounding bound; only the cases in between, and rays
/// with a zero or tiny direction component, take the comparisons above.
///
/// **Exact decision** (every finite input, any magnitude, tiny direction components included).
#[inline]
pub fn slabs_exact(ray: &Ray, b: &Aabb) -> bool {
    match slabs_quick(ray, b) {
        Some(hit) => hit,
        None => slabs_exact_full(ray, b),
    }
}

/// The filter of [`slabs_exact`]: `Some(answer)` when certain.
///
/// With `inv = 1/d` a normal number, each slab parameter `(bound − o)·inv` has at most three
/// roundings: `|computed − exact| ≤ γ₃·|exact| + (underflow)`, so moving it by
/// `|t|·G + MIN_POSITIVE` (`G = 2γ₃`, with slack for the moving itself) lands on the safe side.
#[inline(always)]
fn slabs_quick(ray: &Ray, b: &Aabb) -> Option<bool> {
    let inv = Vec3::ONE / ray.dir();
    let tiny = Vec3::splat(Real::MIN_POSITIVE);
    if !(b.min.cmple(b.max).all() & inv.is_finite() & inv.abs().cmpge(tiny).all()) {
        return None;
    }
    let a = (b.min - ray.origin) * inv;
    let c = (b.max - ray.origin) * inv;
    if !(a.is_finite() & c.is_finite()) {
        return None;
    }
    let m = a.cmplt(c);
    let lo = Vec3::select(m, a, c);
    let hi = Vec3::select(m, c, a);
    let el = lo.abs() * SLAB_WIDENING + tiny;
    let eh = hi.abs() * SLAB_WIDENING + tiny;
    let (t0, t1) = (ray.t_min, ray.t_max);
    let wide = fmax((lo - el).max_element(), t0) <= fmin((hi + eh).min_element(), t1);
    if !wide {
        // NaN in t_min or t_max also lands here: no hit, as documented.
        return Some(false);
    }
    let narrow = fmax((lo + el).max_element(), t0) <= fmin((hi - eh).min_element(), t1);
    if narrow {
        return Some(true);
    }
    None
}

#[cold]
#[inline(never)]
fn slabs_exact_full(ray: &Ray, b: &Aabb) -> bool {
    let (t0, t1) = (ray.t_min as f64, ray.t_max as f64);
    if !(t0 <= t1) || t0 == f64::INFINITY || t1 == f64::NEG_INFINITY {
        return false;
    }
    let o = super::super::to_f64x3(ray.origin);
    let d = super::super::to_f64x3(ray.dir());
    let mn = super::super::to_f64x3(b.min);
    let mx = super::super::to_f64x3(b.max);
    if !(finite3(o) && finite3(d) && finite3(mn) && finite3(mx)) {
        return false;
    }
    for i in 0..3 {
        if !(mn[i] <= mx[i]) {
            return false;
        }
        if d[i] == 0.0 && !(mn[i] <= o[i] && o[i] <= mx[i]) {
            return false;
        }
    }
    let s = |i: usize| if d[i] > 0.0 { 1.0 } else { -1.0 };
    let near = |i: usize| if d[i] > 0.0 { mn[i] } else { mx[i] };
    let far = |i: usize| if d[i] > 0.0 { mx[i] } else { mn[i] };
    for i in (0..3).filter(|&i| d[i] != 0.0) {
        for j in (0..3).filter(|&j| j != i && d[j] != 0.0) {
            // near crossing of i ≤ far crossing of j
            if !le_exact(
                near(i),
                o[i],
                s(i) * d[j].abs(),
                far(j),
                o[j],
                s(j) * d[i].abs(),
            ) {
                return false;
            }
        }
        if t0.is_finite() && !le_exact(t0, 0.0, d[i].abs(), far(i), o[i], s(i)) {
            return false;
        }
        if t1.is_finite() && !le_exact(near(i), o[i], s(i), t1, 0.0, d[i].abs()) {
            return false;
        }
    }
    true
}

// ---------------------------------------------------------------------------------------------
// Generalized slabs (OBB, k-DOP, convex polyhedron): certified clipping with an exact path.

/// Largest `|n·d|` whose reciprocal is certainly a normal number.
const BIG_DEN: Real = 0.25 / Real::MIN_POSITIVE;
/// Error factor of a dot product `n·d` of rounded-free inputs (≥ γ₃(1 + u)).
const C_DOT: Real = 4.0 * U;
/// Error factor of `n·p` where `p = c − o` is itself rounded (≥ γ₄/(1 − γ₄)(1 + u)).
const C_DOT1: Real = 5.0 * U;

/// The parameter interval clipped twice: widened by each crossing's error bound (`w*`, a
/// superset of the exact interval) and narrowed by it (`n*`, a subset).
struct Clip {
    wn: Real,
    wf: Real,
    nn: Real,
    nf: Real,
    /// False when some plane certainly excludes the segment.
    wide_ok: bool,
    /// False when some plane could not be certified to admit the narrowed interval.
    narrow_ok: bool,
    /// False when a plane crossed at a grazing angle may bind: `t` must come from the exact
    /// path.
    t_ok: bool,
}

/// The clipping's conclusion.
enum Clipped {
    Miss,
    Hit(Real, Real),
    Exact,
}

impl Clip {
    #[inline(always)]
    fn new(t_min: Real, t_max: Real) -> Self {
        Clip {
            wn: t_min,
            wf: t_max,
            nn: t_min,
            nf: t_max,
            wide_ok: true,
            narrow_ok: true,
            t_ok: true,
        }
    }

    /// Adds the constraint `den·t ≤ num` given computed values with error bounds
    /// `|den − den_exact| ≤ ed`, `|num − num_exact| ≤ en`; `den_zero` tells (exactly, lazily)
    /// whether the exact `den` is zero.
    #[inline(always)]
    fn add(&mut self, den: Real, ed: Real, num: Real, en: Real, den_zero: impl Fn() -> bool) {
        let ad = den.abs();
        if ad > 4.0 * ed && ad <= BIG_DEN {
            let inv = 1.0 / den;
            let t = num * inv;
            let ai = inv.abs();
            // |t − num_exact/den_exact| ≤ (4/3)(1+3u)(en/|den| + |t|(ed/|den| + 2.1u)); the
            // extra covers rounding here and in t ± w.
            let w = 1.5 * (en * ai + t.abs() * (ed * ai + 6.0 * U)) + Real::MIN_POSITIVE;
            if t.abs() + w < Real::INFINITY {
                if den > 0.0 {
                    self.wf = fmin(t + w, self.wf);
                    self.nf = fmin(t - w, self.nf);
                } else {
                    self.wn = fmax(t - w, self.wn);
                    self.nn = fmax(t + w, self.nn);
                }
                return;
            }
        }
        self.grazing(ad, ed, num, en, den_zero);
    }

    /// Adds the slab `−nl ≤ den·t − (…) ≤ nu`, i.e. the two constraints `den·t ≤ nu` and
    /// `−den·t ≤ nl` (errors `eu`, `el`), with one division.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn add_slab(
        &mut self,
        den: Real,
        ed: Real,
        nu: Real,
        eu: Real,
        nl: Real,
        el: Real,
        den_zero: impl Fn() -> bool,
    ) {
        let ad = den.abs();
        if ad > 4.0 * ed && ad <= BIG_DEN {
            let inv = 1.0 / den;
            let ai = inv.abs();
            // The two crossings: den·t = nu and (−den)·t = nl, i.e. t = nl·(−inv).
            let tu = nu * inv;
            let tl = -(nl * inv);
            let k = ed * ai + 6.0 * U;
            let wu = 1.5 * (eu * ai + tu.abs() * k) + Real::MIN_POSITIVE;
            let wl = 1.5 * (el * ai + tl.abs() * k) + Real::MIN_POSITIVE;
            if tu.abs() + wu + tl.abs() + wl < Real::INFINITY {
                // den > 0: tu is the exit, tl the entry; den < 0: the other way round.
                let (enter, we, exit, wx) = if den > 0.0 {
                    (tl, wl, tu, wu)
                } else {
                    (tu, wu, tl, wl)
                };
                self.wn = fmax(enter - we, self.wn);
                self.nn = fmax(enter + we, self.nn);
                self.wf = fmin(exit + wx, self.wf);
                self.nf = fmin(exit - wx, self.nf);
                return;
            }
        }
        self.add(den, ed, nu, eu, &den_zero);
        self.add(-den, ed, nl, el, &den_zero);
    }

    /// A plane parallel or nearly parallel to the ray (or with unrepresentable crossing).
    #[cold]
    #[inline(never)]
    fn grazing(&mut self, ad: Real, ed: Real, num: Real, en: Real, den_zero: impl Fn() -> bool) {
        if den_zero() {
            // Exactly parallel: the constraint is `0 ≤ num` for every t.
            if num < -en {
                self.wide_ok = false;
                self.narrow_ok = false;
            } else if !(num > en) {
                self.narrow_ok = false;
            }
            return;
        }
        self.t_ok = false;
        if num > en {
            // Origin strictly inside: the constraint holds for |t| ≤ (num − en)/(|den| + ed).
            let tt = (num - en) / (ad + ed) * (1.0 - 4.0 * U);
            if (0.0..Real::INFINITY).contains(&tt) {
                self.nn = fmax(-tt, self.nn);
                self.nf = fmin(tt, self.nf);
                return;
            }
        }
        self.narrow_ok = false;
    }

    #[inline(always)]
    fn finish(&self) -> Clipped {
        if !(self.wide_ok & (self.wn <= self.wf)) {
            return Clipped::Miss;
        }
        if self.narrow_ok & (self.nn <= self.nf) & self.t_ok {
            return Clipped::Hit(self.wn, self.wf);
        }
        Clipped::Exact
    }
}

/// Whether `n·d` is exactly zero because every product is (a sufficient test; other exact
/// zeros take the exact path).
#[inline(always)]
fn products_zero(n: Vec3, d: Vec3) -> bool {
    (n.x == 0.0 || d.x == 0.0) && (n.y == 0.0 || d.y == 0.0) && (n.z == 0.0 || d.z == 0.0)
}

/// A half-space `n·x ≤ k` in exact arithmetic.
type HalfSpace = ([Rational; 3], Rational);

fn q3(v: Vec3) -> Option<[Rational; 3]> {
    let a = super::super::to_f64x3(v);
    Some([rational(a[0])?, rational(a[1])?, rational(a[2])?])
}

fn qdot(a: &[Rational; 3], b: &[Rational; 3]) -> Rational {
    &a[0] * &b[0] + &a[1] * &b[1] + &a[2] * &b[2]
}

/// The exact clip of the segment against half-spaces: `None` if empty, else the exact entry
/// (`None` inside for −∞) and exit (`None` for +∞).
#[allow(clippy::type_complexity)]
fn exact_clip(ray: &Ray, hs: &[HalfSpace]) -> Option<(Option<Rational>, Option<Rational>)> {
    let (t_min, t_max) = (ray.t_min as f64, ray.t_max as f64);
    if !(t_min <= t_max) || t_min == f64::INFINITY || t_max == f64::NEG_INFINITY {
        return None;
    }
    let o = q3(ray.origin)?;
    let d = q3(ray.dir())?;
    let mut lo = if t_min.is_finite() {
        Some(rational(t_min)?)
    } else {
        None
    };
    let mut hi = if t_max.is_finite() {
        Some(rational(t_max)?)
    } else {
        None
    };
    for (n, k) in hs {
        let den = qdot(n, &d);
        let num = k - qdot(n, &o);
        match sign_rational(&den) {
            0 => {
                if sign_rational(&num) < 0 {
                    return None;
                }
            }
            1 => {
                let t = num / den;
                if hi.as_ref().is_none_or(|h| &t < h) {
                    hi = Some(t);
                }
            }
            _ => {
                let t = num / den;
                if lo.as_ref().is_none_or(|l| &t > l) {
                    lo = Some(t);
                }
            }
        }
    }
    if let (Some(l), Some(h)) = (&lo, &hi) {
        if l > h {
            return None;
        }
    }
    Some((lo, hi))
}

/// The next float below `x` (`x` itself for NaN and −∞).
fn next_down(x: Real) -> Real {
    if x.is_nan() || x == Real::NEG_INFINITY {
        return x;
    }
    if x == 0.0 {
        return -Real::from_bits(1);
    }
    let b = x.to_bits();
    if x > 0.0 {
        Real::from_bits(b - 1)
    } else {
        Real::from_bits(b + 1)
    }
}

/// A rational rounded to the nearest float, then moved down (`up = false`) or up (`up = true`)
/// if needed so that it does not exceed (is not below) the rational.
fn to_real(x: &Rational, up: bool) -> Real {
    use num_traits::ToPrimitive;
    let mut r = x.to_f64().unwrap_or(f64::NAN) as Real;
    if let Some(q) = rational(r as f64) {
        if !up && &q > x {
            r = next_down(r);
        } else if up && &q < x {
            r = -next_down(-r);
        }
    }
    r
}

/// The exact path: the decision and both ends from the exact clip (entry rounded down, exit
/// rounded up), or `None`. `hs` is built lazily (it fails on non-finite data).
#[cold]
#[inline(never)]
fn exact_interval(ray: &Ray, hs: Option<Vec<HalfSpace>>) -> Option<(Real, Real)> {
    let (lo, hi) = exact_clip(ray, &hs?)?;
    let t_lo = lo.map_or(Real::NEG_INFINITY, |l| to_real(&l, false));
    let t_hi = hi.map_or(Real::INFINITY, |h| to_real(&h, true));
    let t_lo = fmin(fmax(t_lo, ray.t_min), ray.t_max);
    Some((t_lo, fmax(fmin(t_hi, ray.t_max), t_lo)))
}

#[inline(always)]
fn valid_interval(ray: &Ray) -> bool {
    (ray.t_min <= ray.t_max) & (ray.t_min < Real::INFINITY) & (ray.t_max > Real::NEG_INFINITY)
}

#[inline(always)]
fn finish(
    ray: &Ray,
    cl: &Clip,
    hs: impl FnOnce() -> Option<Vec<HalfSpace>>,
) -> Option<(Real, Real)> {
    match cl.finish() {
        Clipped::Miss => None,
        Clipped::Hit(lo, hi) => Some((lo, hi)),
        Clipped::Exact => exact_interval(ray, hs()),
    }
}

/// The clipped interval of the ray inside the closed OBB by the slabs method, the book's OBB
/// form (RTR4 §22.7.1): with `p = c − o`, for each axis `aᵢ` the slab `|aᵢ·(x − c)| ≤ hᵢ` is
/// crossed at `t = (aᵢ·p ± hᵢ)/(aᵢ·d)`.
///
/// A slab whose projected direction `aᵢ·d` is exactly zero is parallel: the origin must lie in
/// it (`|aᵢ·p| ≤ hᵢ`, decided exactly) and it adds no constraint. The axes are used as given
/// (the set is the parallelepiped `|aᵢ·(x − c)| ≤ hᵢ` even if they are not exactly
/// orthonormal). Degenerate and non-finite input as in the module docs.
///
/// **Exact decision** (certified clipping, rational fallback); the lower end obeys
/// `0 ≤ t_exact − t ≤ 20u·K` (module docs), the upper end the mirror bound.
#[inline]
pub fn slabs_obb_interval(ray: &Ray, b: &Obb) -> Option<(Real, Real)> {
    if !valid_interval(ray) {
        return None;
    }
    let mut cl = Clip::new(ray.t_min, ray.t_max);
    let (o, d) = (ray.origin, ray.dir());
    let p = b.center - o;
    let (pa, da) = (p.abs(), d.abs());
    let half = [b.half.x, b.half.y, b.half.z];
    for (ax, h) in b.axes.iter().zip(half) {
        let axa = ax.abs();
        let e = ax.dot(p);
        let f = ax.dot(d);
        let ee = C_DOT1 * axa.dot(pa) + Real::MIN_POSITIVE;
        let ed = C_DOT * axa.dot(da) + Real::MIN_POSITIVE;
        let up = e + h;
        let lo = h - e;
        let zero = || products_zero(*ax, d);
        // a·(o + t·d − c) ≤ h  ⟺  f·t ≤ e + h;   −a·(o + t·d − c) ≤ h  ⟺  −f·t ≤ h − e.
        cl.add_slab(
            f,
            ed,
            up,
            ee + 2.0 * U * up.abs(),
            lo,
            ee + 2.0 * U * lo.abs(),
            zero,
        );
    }
    finish(ray, &cl, || {
        let c = q3(b.center)?;
        let mut hs = Vec::with_capacity(6);
        for (ax, h) in b.axes.iter().zip(half) {
            let n = q3(*ax)?;
            let h = rational(h as f64)?;
            let nc = qdot(&n, &c);
            let neg = [-n[0].clone(), -n[1].clone(), -n[2].clone()];
            hs.push((n, &nc + &h));
            hs.push((neg, &h - &nc));
        }
        Some(hs)
    })
}

/// The first hit of the ray on the closed OBB by the slabs method (RTR4 §22.7.1, the book's
/// `RayOBBIntersect` with an exact parallel test and the closed interval `[t_min, t_max]`).
///
/// `t = max(t_enter, t_min)`. Degenerate input as [`slabs_obb_interval`].
///
/// **Exact decision**; `0 ≤ t_exact − t ≤ 20u·K` (module docs).
#[inline]
pub fn slabs_obb(ray: &Ray, b: &Obb) -> Option<RayHit> {
    slabs_obb_interval(ray, b).map(|(t, _)| RayHit { t })
}

/// The clipped interval of the ray inside the closed k-DOP by generalized slabs (RTR4
/// §22.7.1, last paragraph): for each fixed normal `nᵢ =` [`Kdop::normal`]`(i)` (integer, not
/// normalized) the slab `min[i] ≤ nᵢ·x ≤ max[i]`.
///
/// A slab with `nᵢ·d = 0` exactly is parallel (origin test, decided exactly). An inverted slab
/// (`min > max`) is empty. Degenerate and non-finite input as in the module docs.
///
/// **Exact decision**; ends within the module's `20u·K` bound (lower end never late).
#[inline]
pub fn kdop_interval<const N: usize>(ray: &Ray, k: &Kdop<N>) -> Option<(Real, Real)> {
    if !valid_interval(ray) {
        return None;
    }
    let mut cl = Clip::new(ray.t_min, ray.t_max);
    let (o, d) = (ray.origin, ray.dir());
    let (oa, da) = (o.abs(), d.abs());
    for i in 0..N {
        let n = Kdop::<N>::normal(i);
        let na = n.abs();
        let no = n.dot(o);
        let nd = n.dot(d);
        let eo = C_DOT * na.dot(oa) + Real::MIN_POSITIVE;
        let ed = C_DOT * na.dot(da) + Real::MIN_POSITIVE;
        let up = k.max[i] - no;
        let lo = no - k.min[i];
        let zero = || products_zero(n, d);
        cl.add_slab(
            nd,
            ed,
            up,
            eo + 2.0 * U * up.abs(),
            lo,
            eo + 2.0 * U * lo.abs(),
            zero,
        );
    }
    finish(ray, &cl, || {
        let mut hs = Vec::with_capacity(2 * N);
        for i in 0..N {
            let n = q3(Kdop::<N>::normal(i))?;
            let neg = [-n[0].clone(), -n[1].clone(), -n[2].clone()];
            hs.push((n, rational(k.max[i] as f64)?));
            hs.push((neg, -rational(k.min[i] as f64)?));
        }
        Some(hs)
    })
}

/// The first hit of the ray on the closed k-DOP by generalized slabs (RTR4 §22.7.1).
///
/// `t = max(t_enter, t_min)`. Degenerate input as [`kdop_interval`].
///
/// **Exact decision**; `0 ≤ t_exact − t ≤ 20u·K` (module docs).
#[inline]
pub fn kdop<const N: usize>(ray: &Ray, k: &Kdop<N>) -> Option<RayHit> {
    kdop_interval(ray, k).map(|(t, _)| RayHit { t })
}

/// The clipped interval of the ray inside the convex polyhedron `∩ {x : n·x + d ≤ 0}` by
/// Cyrus–Beck clipping, the slabs method generalized to any half-spaces (RTR4 §22.7.1): each
/// plane with `n·dir < 0` is entered at `t = −(n·o + d)/(n·dir)`, each with `n·dir > 0` left
/// there; a plane with `n·dir = 0` exactly needs the origin on its inner side.
///
/// Normals need not be unit length (the half-space is the same). No planes: the whole space
/// (hit at `t_min`). Degenerate and non-finite input as in the module docs.
///
/// **Exact decision**; ends within the module's `20u·K` bound (lower end never late).
#[inline]
pub fn convex_polyhedron_interval(ray: &Ray, p: &ConvexPolyhedron) -> Option<(Real, Real)> {
    if !valid_interval(ray) {
        return None;
    }
    let mut cl = Clip::new(ray.t_min, ray.t_max);
    let (o, d) = (ray.origin, ray.dir());
    let (oa, da) = (o.abs(), d.abs());
    for pl in &p.planes {
        let n = pl.normal;
        let na = n.abs();
        let val = n.dot(o) + pl.d;
        let den = n.dot(d);
        let en = C_DOT1 * (na.dot(oa) + pl.d.abs()) + Real::MIN_POSITIVE;
        let ed = C_DOT * na.dot(da) + Real::MIN_POSITIVE;
        cl.add(den, ed, -val, en, || products_zero(n, d));
    }
    finish(ray, &cl, || {
        p.planes
            .iter()
            .map(|pl| Some((q3(pl.normal)?, -rational(pl.d as f64)?)))
            .collect()
    })
}

/// The first hit of the ray on the closed convex polyhedron (Cyrus–Beck / generalized slabs,
/// RTR4 §22.7.1).
///
/// `t = max(t_enter, t_min)`. Degenerate input as [`convex_polyhedron_interval`].
///
/// **Exact decision**; `0 ≤ t_exact − t ≤ 20u·K` (module docs).
#[inline]
pub fn convex_polyhedron(ray: &Ray, p: &ConvexPolyhedron) -> Option<RayHit> {
    convex_polyhedron_interval(ray, p).map(|(t, _)| RayHit { t })
}

// ---------------------------------------------------------------------------------------------
// The ray slope method (Eisemann et al. 2007).

/// A ray prepared for the ray slope method (RTR4 §22.7.2, Eisemann et al. 2007): the per-ray
/// precomputation that makes each box test a few multiply-adds.
///
/// The ray is classified by the signs of its direction components (`−`, `0`, `+`; 26
/// classes). For each coordinate plane where both components are non-zero it stores the two
/// slopes `dⱼ/dᵢ`, `dᵢ/dⱼ` and the matching line constants `oⱼ − (dⱼ/dᵢ)·oᵢ`, sign-normalized so
/// that each of the (up to) six projection tests reads "reject if `α·P + β·Q + γ` exceeds its
/// margin", `P`, `Q` being the box corner coordinates the class selects (the silhouette
/// corners of the projected box). Axes with a zero component need no projection test: the
/// segment's extent test covers them.
///
/// The original method tests a ray from `t = 0` to `∞` by checking the origin against the box
/// before the projections. Here that check is replaced by the **segment's extent**: the
/// bounding box of `{o + t·d : t ∈ [t_min, t_max]}` (exact for `t = 0`, `±∞` and zero
/// components, otherwise widened by its rounding bound `4u(|oᵢ| + |t·dᵢ|)`). By the separating
/// axis theorem, the segment meets the box iff its extent overlaps the box and its line meets
/// all three projections, so these six tests are the complete SAT for a segment and a box.
///
/// **Conservative**: each projection test rejects only when its rounded value exceeds a
/// bound on its rounding error (`6u((|S| + 1)·B + |S||oᵢ| + |oⱼ|)`, `S` the slope, `B` the largest
/// absolute box coordinate), so a true hit is never missed; a reported hit implies that the
/// exact segment meets the box grown on every side by
/// `16u·(B + max|oᵢ| + T·max|dᵢ|) + 4·Real::MIN_POSITIVE`, `T` the largest finite `|t_min|`,
/// `|t_max|` (0 when there is none).
#[derive(Clone, Copy, Debug)]
pub struct SlopeRay {
    origin: Vec3,
    dir: Vec3,
    inv_dir: Vec3,
    t_min: Real,
    t_max: Real,
    /// Conservative bounds of the segment's extent.
    seg_lo: Vec3,
    seg_hi: Vec3,
    /// Per projection test: indices into `[min.x, min.y, min.z, _, max.x, max.y, max.z, _]`.
    idx: [[u8; 2]; 6],
    /// Per test: `α`, `β`, `γ`.
    coef: [[Real; 3]; 6],
    /// Per test: margin `A·B + M` as `[A, M]`.
    marg: [[Real; 2]; 6],
    /// False for a NaN or non-finite origin or direction, or an empty interval.
    valid: bool,
}

/// The rounding-safe extent `[lo, hi]` of coordinate `o + t·d` at one end `t`.
#[inline]
fn end_extent(o: Real, d: Real, t: Real) -> (Real, Real) {
    if d == 0.0 || t == 0.0 {
        return (o, o);
    }
    if t.is_infinite() {
        let v = if (t > 0.0) == (d > 0.0) {
            Real::INFINITY
        } else {
            Real::NEG_INFINITY
        };
        return (v, v);
    }
    let td = t * d;
    let p = o + td;
    let err = 4.0 * U * (o.abs() + td.abs()) + Real::MIN_POSITIVE;
    (p - err, p + err)
}

impl SlopeRay {
    /// The per-ray precomputation of the slope method (RTR4 §22.7.2): classification by the
    /// direction's signs, the slopes and constants of the three projections, their error
    /// margins, and the segment's conservative extent.
    ///
    /// A NaN or infinite origin or direction component, or an empty interval (`t_min > t_max`,
    /// NaN, `t_min = +∞`, `t_max = −∞`), makes a ray that hits nothing. A zero direction is a
    /// point (hits a box containing the origin).
    pub fn new(ray: &Ray) -> SlopeRay {
        let o = ray.origin.to_array();
        let d = ray.dir().to_array();
        let valid = ray.origin.is_finite()
            && ray.dir().is_finite()
            && ray.t_min <= ray.t_max
            && ray.t_min < Real::INFINITY
            && ray.t_max > Real::NEG_INFINITY;
        let mut lo = [0.0; 3];
        let mut hi = [0.0; 3];
        for i in 0..3 {
            let (a0, a1) = end_extent(o[i], d[i], ray.t_min);
            let (b0, b1) = end_extent(o[i], d[i], ray.t_max);
            lo[i] = fmin(a0, b0);
            hi[i] = fmax(a1, b1);
        }
        let mut idx = [[0u8; 2]; 6];
        let mut coef = [[0.0, 0.0, Real::NEG_INFINITY]; 6];
        let mut marg = [[0.0; 2]; 6];
        for (k, (i, j)) in [(0usize, 1usize), (0, 2), (1, 2)].into_iter().enumerate() {
            if d[i] == 0.0 || d[j] == 0.0 || !valid {
                continue;
            }
            let si: Real = if d[i] > 0.0 { 1.0 } else { -1.0 };
            let sj: Real = if d[j] > 0.0 { 1.0 } else { -1.0 };
            let hi_i = (i + 4) as u8;
            let hi_j = (j + 4) as u8;
            // Test A: the line passes below the silhouette corner that maximizes
            // c(p) = (pᵢ − oᵢ)dⱼ − (pⱼ − oⱼ)dᵢ; value −c/|dᵢ| with slope S = dⱼ/dᵢ.
            let s = d[j] / d[i];
            let c = o[j] - s * o[i];
            idx[2 * k] = [
                if d[j] > 0.0 { hi_i } else { i as u8 },
                if d[i] > 0.0 { j as u8 } else { hi_j },
            ];
            coef[2 * k] = [-si * s, si, -si * c];
            marg[2 * k] = [
                6.0 * U * (s.abs() + 1.0),
                6.0 * U * (s.abs() * o[i].abs() + o[j].abs()) + Real::MIN_POSITIVE,
            ];
            // Test B: the corner minimizing c lies above the line; value c/|dⱼ| with slope
            // S = dᵢ/dⱼ.
            let s = d[i] / d[j];
            let c = o[i] - s * o[j];
            idx[2 * k + 1] = [
                if d[j] > 0.0 { i as u8 } else { hi_i },
                if d[i] > 0.0 { hi_j } else { j as u8 },
            ];
            coef[2 * k + 1] = [sj, -sj * s, -sj * c];
            marg[2 * k + 1] = [
                6.0 * U * (s.abs() + 1.0),
                6.0 * U * (s.abs() * o[j].abs() + o[i].abs()) + Real::MIN_POSITIVE,
            ];
        }
        SlopeRay {
            origin: ray.origin,
            dir: ray.dir(),
            inv_dir: ray.inv_dir(),
            t_min: ray.t_min,
            t_max: ray.t_max,
            seg_lo: Vec3::new(lo[0], lo[1], lo[2]),
            seg_hi: Vec3::new(hi[0], hi[1], hi[2]),
            idx,
            coef,
            marg,
            valid,
        }
    }
}

/// Whether the prepared ray hits the closed AABB, by the ray slope method (RTR4 §22.7.2):
/// the segment's extent against the box, then the line against the box's three projections
/// (two silhouette-corner tests each, skipped for axes with a zero direction component).
///
/// Touching and grazing count. A zero direction: whether the origin is in the box. A NaN in
/// the box: `false` (the extent test fails). An invalid ray ([`SlopeRay::new`]): `false`.
///
/// **Conservative**: never misses a true hit; may report a hit within the margin documented
/// on [`SlopeRay`]. [`slabs_exact`] is the exact decision.
#[inline]
pub fn slope(r: &SlopeRay, b: &Aabb) -> bool {
    if !r.valid || !(r.seg_lo.cmple(b.max).all() & r.seg_hi.cmpge(b.min).all()) {
        return false;
    }
    let c = [
        b.min.x, b.min.y, b.min.z, 0.0, b.max.x, b.max.y, b.max.z, 0.0,
    ];
    let bm = b.min.abs().max(b.max.abs()).max_element();
    let mut reject = false;
    for k in 0..6 {
        let [ia, ib] = r.idx[k];
        let [al, be, ga] = r.coef[k];
        let v = al * c[ia as usize & 7] + be * c[ib as usize & 7] + ga;
        reject |= v > r.marg[k][0] * bm + r.marg[k][1];
    }
    !reject
}

/// The first hit of the prepared ray on the closed AABB by the ray slope method (RTR4
/// §22.7.2): [`slope`], then the distance "at a little additional cost" from the near planes
/// the classification selects, `t = max(t_min, (nearᵢ − oᵢ)·invᵢ)` widened like [`slabs`].
///
/// Degenerate input as [`slope`]; axes whose reciprocal direction is not finite do not
/// contribute to `t`. **Conservative** decision as [`slope`]; on a hit of the exact box,
/// `t_exact − 11u·|t_exact| ≤ t ≤ t_exact` and `t` equals the [`slabs`] hit.
#[inline]
pub fn slope_hit(r: &SlopeRay, b: &Aabb) -> Option<RayHit> {
    if !slope(r, b) {
        return None;
    }
    let near = Vec3::select(r.dir.cmplt(Vec3::ZERO), b.max, b.min);
    let a = (near - r.origin) * r.inv_dir;
    let lo = a - a.abs() * SLAB_WIDENING;
    let lo = Vec3::select(
        r.inv_dir.abs().cmplt(Vec3::splat(Real::INFINITY)),
        lo,
        Vec3::splat(Real::NEG_INFINITY),
    );
    let t = fmin(fmax(lo.max_element(), r.t_min), r.t_max);
    Some(RayHit { t })
}

// ---------------------------------------------------------------------------------------------
// Defaults.

/// Ray/AABB by the default method, [`slabs`] (conservative rule).
impl RayCast for Aabb {
    type Hit = RayHit;
    #[inline]
    fn ray_cast(&self, ray: &Ray) -> Option<RayHit> {
        slabs(ray, self)
    }
}

/// Ray/OBB by the default method, [`slabs_obb`] (exact decision).
impl RayCast for Obb {
    type Hit = RayHit;
    #[inline]
    fn ray_cast(&self, ray: &Ray) -> Option<RayHit> {
        slabs_obb(ray, self)
    }
}

/// Ray/k-DOP by the default method, [`kdop`] (exact decision).
impl<const N: usize> RayCast for Kdop<N> {
    type Hit = RayHit;
    #[inline]
    fn ray_cast(&self, ray: &Ray) -> Option<RayHit> {
        kdop(ray, self)
    }
}

/// Ray/convex polyhedron by the default method, [`convex_polyhedron`] (exact decision).
impl RayCast for ConvexPolyhedron {
    type Hit = RayHit;
    #[inline]
    fn ray_cast(&self, ray: &Ray) -> Option<RayHit> {
        convex_polyhedron(ray, self)
    }
}
