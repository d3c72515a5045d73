//! Plane against box and sphere: which side of `n·x + d = 0` a volume lies (RTR4 §22.10).
//!
//! Every method classifies the closed volume against the plane *as given by its float fields*
//! (`normal` need not be exactly unit length: the sign of `n·x + d` is what counts):
//! [`Classification::Outside`] when `n·x + d > 0` on the whole volume, `Inside` when it is
//! `< 0` on the whole volume, `Intersecting` otherwise (touching included). The book's trick:
//! with `s = n·c + d` at the centre and `e` the extent of the volume along `n`, the volume is
//! Outside when `s − e > 0`, Inside when `s + e < 0`.
//!
//! Two families:
//! - [`plane_aabb`], [`plane_obb`], [`plane_sphere`]: the book's formulas in `Real`, with `e`
//!   widened by a derived bound on the rounding error so that they are **conservative**: they
//!   never say Inside or Outside when the exact answer is Intersecting. They may say
//!   Intersecting for a volume that clears the plane by less than the bound.
//! - [`plane_aabb_exact`], [`plane_obb_exact`], [`plane_sphere_exact`]: exact decisions
//!   (an `f64` filter with a forward error bound, rational arithmetic when it cannot decide).
//!
//! Degenerate input through the public fields: a negative half-extent or radius is used by its
//! magnitude (the corner set of a box is symmetric in the sign of `h`; an inverted [`Aabb`]
//! with `min > max` is classified as the box spanned by its two corners). NaN anywhere gives
//! `Intersecting` (the answer that culls nothing); so does any overflow inside the fast
//! methods.

use super::super::geom::{Aabb, Obb, Plane, Sphere};
use super::super::{to_f64x3, Real, Vec3};
use super::Classify;
use crate::exact::{rational, sign_rational, Rational};
use crate::Classification;

/// Relative slack of the fast methods, `16·ε = 32u` (`u = ε/2`, the unit roundoff), a power of
/// two so that `SLACK · M` is exact. The derivations in the doc comments need at most `13u`.
const SLACK: Real = 16.0 * Real::EPSILON;

/// Absolute slack covering gradual underflow: every operation that lands in the subnormal
/// range errs by at most half a subnormal spacing, `MIN_POSITIVE · ε / 2`, and the fast
/// methods do fewer than 32 operations, so `MIN_POSITIVE` covers them with room to spare. It is
/// the smallest *normal* float on purpose: a subnormal operand costs a microcode assist of
/// about a hundred cycles on x86.
const UNDERFLOW: Real = Real::MIN_POSITIVE;

/// The book's decision with a widened extent `w = e + slack`: Outside if `s − w > 0`, Inside
/// if `s + w < 0`. NaN falls through to Intersecting.
#[inline(always)]
fn decide(s: Real, w: Real) -> Classification {
    if s - w > 0.0 {
        Classification::Outside
    } else if s + w < 0.0 {
        Classification::Inside
    } else {
        Classification::Intersecting
    }
}

/// Classifies an AABB against a plane by the book's centre/extent form (RTR4 §22.10.1,
/// Eq. 22.18): `c = (max + min)/2`, `h = (max − min)/2`, `e = |h|·|n|`, `s = n·c + d`.
///
/// **Conservative, not exact.** `e` is widened by `16ε·M + η`, where
/// `M = |n|·(|c| + |h|) + |d|` (computed) and `η = MIN_POSITIVE` covers underflow. The
/// rounding of `c`, `h`, `s` and `e` moves `s ∓ e` by at most `≈ 9.1u·M` (`u = ε/2`: one
/// rounding in each of `c_k`, `h_k`, a 3-term dot `γ₃` for `e`, a 4-term sum `γ₄` for `s`, one
/// rounding of `e + slack`), so Inside/Outside are only returned when the exact corner
/// extremes of `n·x + d` have that sign. The error is one-sided: it may answer Intersecting
/// for a box whose exact corner extremes clear the plane by less than the slack plus that
/// rounding, `24ε·M + η` (in units of `n·x + d`). On inputs where every step is exact (dyadic
/// grid coordinates and normals such as `(1, 0, 0)`, `(0.75, 1, 0)` or `(0, 0, −1)`) it equals
/// [`plane_aabb_exact`]: there the exact extremes are zero or far above the slack.
///
/// Degenerate input: an inverted box classifies the box spanned by its corners (`|h|`); NaN
/// gives Intersecting; if an intermediate overflows, the slack becomes infinite and the answer
/// is Intersecting.
#[inline]
pub fn plane_aabb(p: &Plane, b: &Aabb) -> Classification {
    let c = (b.max + b.min) * 0.5;
    let h = ((b.max - b.min) * 0.5).abs();
    let an = p.normal.abs();
    let e = h.dot(an);
    let s = p.normal.dot(c) + p.d;
    let m = an.dot(c.abs() + h) + p.d.abs();
    decide(s, e + (SLACK * m + UNDERFLOW))
}

/// Classifies an OBB against a plane (RTR4 §22.10.2, Eq. 22.19): as [`plane_aabb`] with the
/// extent `e = Σᵢ |hᵢ|·|n·uᵢ|` over the box axes `uᵢ`, and `s = n·c + d`.
///
/// **Conservative, not exact.** `e` is widened by `16ε·M + η` with
/// `M = |n|·|c| + |d| + Σᵢ |hᵢ|·(|n|·|uᵢ|)` (computed), against a rounding error of at most
/// `≈ 12.1u·M` (`γ₄` for `s`, `γ₃` for each `n·uᵢ`, `γ₃` for the weighted sum, one rounding of
/// `e + slack`). The exact reference is the corner set `c + Σ ±hᵢ uᵢ` of the fields as given
/// (the axes need not be exactly orthonormal). One-sided error: it may answer Intersecting when
/// the exact corner extremes clear the plane by less than `24ε·M + η` (slack plus rounding);
/// never Inside/Outside when the exact answer is Intersecting.
///
/// Degenerate input: negative half-lengths are used by magnitude; NaN or overflow gives
/// Intersecting.
#[inline]
pub fn plane_obb(p: &Plane, b: &Obb) -> Classification {
    let n = p.normal;
    let an = n.abs();
    let h = b.half.abs();
    let g = Vec3::new(
        n.dot(b.axes[0]).abs(),
        n.dot(b.axes[1]).abs(),
        n.dot(b.axes[2]).abs(),
    );
    let e = h.dot(g);
    let s = n.dot(b.center) + p.d;
    let ga = Vec3::new(
        an.dot(b.axes[0].abs()),
        an.dot(b.axes[1].abs()),
        an.dot(b.axes[2].abs()),
    );
    let m = an.dot(b.center.abs()) + p.d.abs() + h.dot(ga);
    decide(s, e + (SLACK * m + UNDERFLOW))
}

/// Classifies a sphere against a plane (RTR4 §22.10): `s = n·c + d` against the extent
/// `e = |r|·‖n‖` (so a normal that is not unit length, built through the public field, still
/// classifies the set `n·x + d` correctly).
///
/// **Conservative, not exact.** `e` is widened by `16ε·M + η` with `M = |n|·|c| + |d| + e`,
/// against a rounding error of at most `≈ 10u·M` (`γ₄` for `s`, `≈ 3.6u` relative for
/// `|r|·sqrt(n·n)`, one rounding of `e + slack`). One-sided: never Inside/Outside when the
/// exact answer is Intersecting; Intersecting only if the exact clearance `|s| − |r|·‖n‖` is
/// below `24ε·M + η`.
///
/// Degenerate input: the radius is used by magnitude; radius zero classifies the centre point;
/// NaN or overflow gives Intersecting.
#[inline]
pub fn plane_sphere(p: &Plane, s: &Sphere) -> Classification {
    let n = p.normal;
    let e = s.radius.abs() * n.length();
    let sd = n.dot(s.center) + p.d;
    let m = n.abs().dot(s.center.abs()) + p.d.abs() + e;
    decide(sd, e + (SLACK * m + UNDERFLOW))
}

// ---------------------------------------------------------------------------------------------
// Exact classification.

/// `f64` filter bound for a sum of at most 13 products of at most 3 factors: the value errs by
/// at most `γ₁₅ · Σ|terms| < 16ε₆₄ · Σ|terms|`; `32ε₆₄` leaves a factor two.
const FILTER: f64 = 32.0 * f64::EPSILON;
/// Below this magnitude the filter gives up (gradual underflow could break the relative bound).
const FILTER_TINY: f64 = 1e-280;

/// The exact sign (`-1`, `0`, `1`) of `Σ_t f_t0 · f_t1 · f_t2` over the given terms; `None`
/// when a factor is not finite. Filtered in `f64`; rationals only when the filter is unsure.
fn sign_sum_of_products(terms: &[[f64; 3]]) -> Option<i8> {
    let mut v = 0.0f64;
    let mut perm = 0.0f64;
    for t in terms {
        let x = t[0] * t[1] * t[2];
        v += x;
        perm += x.abs();
    }
    if perm.is_finite() && v.abs() > FILTER * perm + FILTER_TINY {
        return Some(if v > 0.0 { 1 } else { -1 });
    }
    let mut acc = Rational::from_integer(0.into());
    for t in terms {
        acc += rational(t[0])? * rational(t[1])? * rational(t[2])?;
    }
    Some(sign_rational(&acc))
}

/// Outside when the minimum of `n·x + d` is positive, Inside when the maximum is negative.
#[inline]
fn from_signs(min_sign: Option<i8>, max_sign: Option<i8>) -> Classification {
    match (min_sign, max_sign) {
        (Some(1), _) => Classification::Outside,
        (_, Some(-1)) => Classification::Inside,
        _ => Classification::Intersecting,
    }
}

/// True when every value is finite (the exact methods answer Intersecting otherwise).
#[inline]
fn all_finite<'a>(v: impl IntoIterator<Item = &'a f64>) -> bool {
    v.into_iter().all(|x| x.is_finite())
}

/// Classifies an AABB against a plane exactly: the signs of the minimum and maximum of
/// `n·x + d` over the box's eight corners, for the plane and box as given by their float
/// fields (RTR4 §22.10.1).
///
/// **Exact decision**: agrees with rational arithmetic on every finite input, touching
/// included. The extreme corners are picked per axis by the sign of `n_k` (the book's
/// "diagonal most aligned with n"); each value `Σ n_k x_k + d` is signed by an `f64` filter and,
/// only when it is within the filter's bound of zero, by rational arithmetic.
///
/// Degenerate input: an inverted box is the box spanned by its corners; any NaN or infinite
/// field gives Intersecting.
pub fn plane_aabb_exact(p: &Plane, b: &Aabb) -> Classification {
    let n = to_f64x3(p.normal);
    let d = p.d as f64;
    let (lo, hi) = (to_f64x3(b.min), to_f64x3(b.max));
    if !all_finite(n.iter().chain(&lo).chain(&hi).chain([&d])) {
        return Classification::Intersecting;
    }
    let mut tmin = [[d, 1.0, 1.0]; 4];
    let mut tmax = [[d, 1.0, 1.0]; 4];
    for k in 0..3 {
        let (small, big) = if lo[k] <= hi[k] {
            (lo[k], hi[k])
        } else {
            (hi[k], lo[k])
        };
        let (xmin, xmax) = if n[k] >= 0.0 {
            (small, big)
        } else {
            (big, small)
        };
        tmin[k] = [n[k], xmin, 1.0];
        tmax[k] = [n[k], xmax, 1.0];
    }
    let smin = sign_sum_of_products(&tmin);
    if smin == Some(1) {
        return Classification::Outside;
    }
    from_signs(smin, sign_sum_of_products(&tmax))
}

/// Classifies an OBB against a plane exactly: the signs of the minimum and maximum of
/// `n·x + d` over the corners `c + Σ ±hᵢ uᵢ` of the box as given by its float fields
/// (RTR4 §22.10.2). These are `n·c + d ∓ Σ |hᵢ|·|n·uᵢ|`, evaluated exactly (the sign of each
/// `n·uᵢ` first, then a 13-term sum, each filtered in `f64` with a rational fallback).
///
/// **Exact decision** on every finite input, touching included; the axes need not be
/// orthonormal (the reference is the corner set they span).
///
/// Degenerate input: negative half-lengths are used by magnitude; any NaN or infinite field
/// gives Intersecting.
pub fn plane_obb_exact(p: &Plane, b: &Obb) -> Classification {
    let n = to_f64x3(p.normal);
    let d = p.d as f64;
    let c = to_f64x3(b.center);
    let h = to_f64x3(b.half.abs());
    let u = [
        to_f64x3(b.axes[0]),
        to_f64x3(b.axes[1]),
        to_f64x3(b.axes[2]),
    ];
    if !all_finite(
        n.iter()
            .chain(&c)
            .chain(&h)
            .chain(u.iter().flatten())
            .chain([&d]),
    ) {
        return Classification::Intersecting;
    }
    // σᵢ = sign(n·uᵢ) so that |hᵢ|·|n·uᵢ| = Σ_k (σᵢ hᵢ)·n_k·u_ik exactly.
    let mut sigma = [0.0f64; 3];
    for i in 0..3 {
        let t = [
            [n[0], u[i][0], 1.0],
            [n[1], u[i][1], 1.0],
            [n[2], u[i][2], 1.0],
        ];
        sigma[i] = match sign_sum_of_products(&t) {
            Some(s) => s as f64,
            None => return Classification::Intersecting,
        };
    }
    let mut terms = [[0.0f64; 3]; 13];
    let mut extreme = |sgn: f64| {
        terms[0] = [d, 1.0, 1.0];
        for k in 0..3 {
            terms[1 + k] = [n[k], c[k], 1.0];
            for i in 0..3 {
                terms[4 + 3 * i + k] = [sgn * sigma[i] * h[i], n[k], u[i][k]];
            }
        }
        sign_sum_of_products(&terms)
    };
    let smin = extreme(-1.0);
    if smin == Some(1) {
        return Classification::Outside;
    }
    from_signs(smin, extreme(1.0))
}

/// Classifies a sphere against a plane exactly: with `s = n·c + d`, Outside when `s > 0` and
/// `s² > r²·(n·n)`, Inside when `s < 0` and `s² > r²·(n·n)`, else Intersecting; the plane and
/// sphere as given by their float fields (the normal need not be unit length). RTR4 §22.10.
///
/// **Exact decision** on every finite input, touching included: the sign of `s` by an `f64`
/// filter, then `|s|` against `|r|·‖n‖` by an interval filter in `f64`, rationals when either
/// cannot decide.
///
/// Degenerate input: the radius is used by magnitude; any NaN or infinite field gives
/// Intersecting.
pub fn plane_sphere_exact(p: &Plane, s: &Sphere) -> Classification {
    let n = to_f64x3(p.normal);
    let d = p.d as f64;
    let c = to_f64x3(s.center);
    let r = (s.radius as f64).abs();
    if !all_finite(n.iter().chain(&c).chain([&d, &r])) {
        return Classification::Intersecting;
    }
    let terms = [
        [n[0], c[0], 1.0],
        [n[1], c[1], 1.0],
        [n[2], c[2], 1.0],
        [d, 1.0, 1.0],
    ];
    let side = match sign_sum_of_products(&terms) {
        Some(0) | None => return Classification::Intersecting,
        Some(x) => x,
    };
    let beyond = match clears(&terms, n, r) {
        Some(x) => x,
        None => return Classification::Intersecting,
    };
    match (beyond, side) {
        (true, 1) => Classification::Outside,
        (true, _) => Classification::Inside,
        (false, _) => Classification::Intersecting,
    }
}

/// Whether `|s| > r·‖n‖` exactly, with `s` the sum of the given products; `None` on overflow
/// to non-finite rationals (cannot happen for finite input) or non-finite input.
fn clears(terms: &[[f64; 3]; 4], n: [f64; 3], r: f64) -> Option<bool> {
    let mut sv = 0.0f64;
    let mut perm = 0.0f64;
    for t in terms {
        let x = t[0] * t[1] * t[2];
        sv += x;
        perm += x.abs();
    }
    let nn = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
    let rn = r * nn.sqrt();
    if perm.is_finite() && rn.is_finite() {
        // |ŝ − s| ≤ γ₄·perm; r·sqrt(n·n) is within 4u relative of r‖n‖.
        let es = FILTER * perm + FILTER_TINY;
        let (s_lo, s_hi) = (sv.abs() - es, sv.abs() + es);
        let (rn_lo, rn_hi) = (
            rn * (1.0 - FILTER) - FILTER_TINY,
            rn * (1.0 + FILTER) + FILTER_TINY,
        );
        if s_lo > rn_hi {
            return Some(true);
        }
        if s_hi < rn_lo {
            return Some(false);
        }
    }
    // s² against r²·(n·n), exactly.
    let mut s = Rational::from_integer(0.into());
    for t in terms {
        s += rational(t[0])? * rational(t[1])? * rational(t[2])?;
    }
    let (qn, qr) = (
        [rational(n[0])?, rational(n[1])?, rational(n[2])?],
        rational(r)?,
    );
    let nn = &qn[0] * &qn[0] + &qn[1] * &qn[1] + &qn[2] * &qn[2];
    Some(&s * &s > &qr * &qr * nn)
}

/// The default plane/AABB classification: [`plane_aabb`] (the book's form, conservative).
impl Classify<Aabb> for Plane {
    #[inline]
    fn classify(&self, volume: &Aabb) -> Classification {
        plane_aabb(self, volume)
    }
}

/// The default plane/OBB classification: [`plane_obb`] (the book's form, conservative).
impl Classify<Obb> for Plane {
    #[inline]
    fn classify(&self, volume: &Obb) -> Classification {
        plane_obb(self, volume)
    }
}

/// The default plane/sphere classification: [`plane_sphere`] (conservative).
impl Classify<Sphere> for Plane {
    #[inline]
    fn classify(&self, volume: &Sphere) -> Classification {
        plane_sphere(self, volume)
    }
}
