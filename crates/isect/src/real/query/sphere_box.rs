//! Sphere against box (RTR4 §22.13.2): Arvo's closest-point test and Larsson et al.'s
//! variants (quick rejections intertwined, branch-free), and sphere/OBB by moving the centre
//! into the box's frame.
//!
//! All of them decide `dist²(c, box) ≤ r²` for the closed ball and the closed box. The
//! AABB methods compute the same per-axis gaps (one rounded subtraction each) and so agree with
//! each other and with [`sphere_aabb_exact`] whenever the squared distance and `r²` are not
//! within a few ulps of each other (always, on grid inputs where the arithmetic is exact). They
//! are **not conservative**: near tangency, rounding can go either way; the bound is in each
//! doc comment. The exact siblings are [`sphere_aabb_exact`] and [`sphere_obb_exact`].
//!
//! Degenerate input through the public fields: the radius is used by magnitude (zero radius is
//! a point: inside or on the box overlaps); a flat box (`min = max` on an axis) is a rectangle,
//! segment or point and works as such. The methods assume `min ≤ max`; for an inverted box
//! each doc comment says what happens. NaN in any field gives `false`.

use super::super::geom::{Aabb, Obb, Sphere};
use super::super::{to_f64x3, Real, Vec3};
use super::Overlaps;
use crate::exact::{rational, Rational};

/// Sphere/AABB overlap in Arvo's form as Larsson et al. vectorize it (RTR4 §22.13.2,
/// Eq. 22.25). **Prescribed form** (a SIMD batch kernel implements exactly this arithmetic):
///
/// `eᵢ = max(0, minᵢ − cᵢ) + max(0, cᵢ − maxᵢ)`, `d = Σᵢ eᵢ²` (as `e·e`), hit iff `d ≤ r·r`.
///
/// `max(0, x)` is written with `x` second, so a NaN `x` propagates (glam's `max` and
/// `_mm_max_ps` return the second operand when either is NaN): NaN in the centre, the box or
/// the radius gives `false`.
///
/// **Bound (not conservative).** For a valid box each `eᵢ` is a single rounded subtraction
/// (the other term is exactly zero), so `d` is within `γ₅` (relative) of the exact squared
/// distance and `r·r` within `u` of `r²` (`u = ε/2`). The answer equals the exact one unless
/// `|dist² − r²| ≤ 3ε·max(dist², r²) + 4·MIN_POSITIVE·ε`, and may err in either direction
/// there. If `r·r` overflows to infinity the answer is `true` (the conservative direction).
/// An inverted box (`min > max`) adds both gaps on that axis.
#[inline]
pub fn arvo(s: &Sphere, b: &Aabb) -> bool {
    let c = s.center;
    let e = Vec3::ZERO.max(b.min - c) + Vec3::ZERO.max(c - b.max);
    e.dot(e) <= s.radius * s.radius
}

/// Sphere/AABB overlap with quick rejections intertwined (Larsson et al.'s "QRI", the book's
/// first listing in RTR4 §22.13.2): per axis, if the centre is beyond a face by more than `r`
/// the test ends at once; otherwise the squared gap is accumulated and compared with `r²`.
///
/// **Bound (not conservative)**: the same as [`arvo`], `|dist² − r²| ≤ 3ε·max(dist², r²) +
/// 4·MIN_POSITIVE·ε`. The early rejections are exact: `fl(cᵢ − minᵢ) < −r` implies the exact
/// gap exceeds `r` (rounding is monotone and `−r` is a float), so they never reject a box the
/// accumulated test would accept.
///
/// Comparisons are written so that NaN takes the rejecting branch: NaN anywhere gives `false`.
/// An inverted box is tested against its `min` face first (the gap to `max` is then ignored).
#[inline]
pub fn quick_reject(s: &Sphere, b: &Aabb) -> bool {
    let r = s.radius.abs();
    let (c, lo, hi) = (s.center, b.min, b.max);
    let mut d: Real = 0.0;
    for i in 0..3 {
        let e = c[i] - lo[i];
        if !(e >= 0.0) {
            if !(e >= -r) {
                return false;
            }
            d += e * e;
        } else {
            let e = c[i] - hi[i];
            if !(e <= 0.0) {
                if !(e <= r) {
                    return false;
                }
                d += e * e;
            }
        }
    }
    d <= r * r
}

/// Sphere/AABB overlap in the branch-free SIMD form (RTR4 §22.13.2): clamp the centre to the
/// box, `p = min(max(c, min), max)`, then `|c − p|² ≤ r²`.
///
/// **Bound (not conservative)**: `p` is exact (it is one of `c`, `min`, `max` per axis), so the
/// rounding is that of [`arvo`]: the answer is exact unless `|dist² − r²| ≤ 3ε·max(dist², r²) +
/// 4·MIN_POSITIVE·ε`.
///
/// A clamp cannot carry a NaN of both bounds through, so the box is checked with one vector
/// comparison `min ≤ max`: a NaN or inverted box gives `false` (an inverted box is empty). A
/// NaN centre or radius gives `false` through the arithmetic.
#[inline]
pub fn branchless(s: &Sphere, b: &Aabb) -> bool {
    let c = s.center;
    let p = c.max(b.min).min(b.max);
    let e = c - p;
    (e.dot(e) <= s.radius * s.radius) & b.min.cmple(b.max).all()
}

/// Sphere/OBB overlap (RTR4 §22.13.2): the centre moved into the box's frame,
/// `lᵢ = uᵢ·(c − centre)`, then Arvo's test against `[−|hᵢ|, |hᵢ|]`:
/// `d = Σ max(0, |lᵢ| − |hᵢ|)²`, hit iff `d ≤ r·r`.
///
/// The reference is the same construction in exact arithmetic on the fields as given: with
/// exactly orthonormal axes it is the true ball/box test; with axes that are only nearly
/// orthonormal it is the box in the (slightly skewed) frame they define.
///
/// **Bound (not conservative).** Each `lᵢ` errs by at most `γ₄·Σₖ|uᵢₖ||cₖ − oₖ|` and each gap
/// by one more rounding, so the computed distance is within `δ = 6ε·(‖c − o‖₁ + Σ|hᵢ| + |r|)`
/// of the exact frame distance; the answer is exact unless `|dist − |r|| ≤ δ`, and may err in
/// either direction there. NaN anywhere gives `false` (it propagates through `max(0, x)`).
#[inline]
pub fn sphere_obb(s: &Sphere, b: &Obb) -> bool {
    let p = s.center - b.center;
    let l = Vec3::new(b.axes[0].dot(p), b.axes[1].dot(p), b.axes[2].dot(p));
    let e = Vec3::ZERO.max(l.abs() - b.half.abs());
    e.dot(e) <= s.radius * s.radius
}

/// `f64` filter: relative error of the gap sums, squares and sums, `γ₇` at most; `16ε₆₄ = 32u`.
const FILTER: f64 = 16.0 * f64::EPSILON;
/// Absolute filter term, above any underflow error and below anything the tests can see.
const FILTER_TINY: f64 = 1e-290;

#[inline]
fn all_finite<'a>(v: impl IntoIterator<Item = &'a f64>) -> bool {
    v.into_iter().all(|x| x.is_finite())
}

/// Sphere/AABB overlap decided exactly: Arvo's `Σᵢ (max(0, minᵢ − cᵢ) + max(0, cᵢ − maxᵢ))² ≤
/// r²` evaluated for the float fields as given (RTR4 §22.13.2); for a valid box this is the
/// exact squared distance from the centre to the closed box.
///
/// **Exact decision** on every finite input, touching included: evaluated in `f64` with a
/// relative error bound (`32u`), in rational arithmetic only when `d` and `r²` are that close.
/// NaN or infinite fields give `false`.
pub fn sphere_aabb_exact(s: &Sphere, b: &Aabb) -> bool {
    let c = to_f64x3(s.center);
    let (lo, hi) = (to_f64x3(b.min), to_f64x3(b.max));
    let r = (s.radius as f64).abs();
    if !all_finite(c.iter().chain(&lo).chain(&hi).chain([&r])) {
        return false;
    }
    let mut d = 0.0f64;
    for k in 0..3 {
        let g = 0.0f64.max(lo[k] - c[k]) + 0.0f64.max(c[k] - hi[k]);
        d += g * g;
    }
    let r2 = r * r;
    if d.is_finite() && r2.is_finite() {
        if d > r2 * (1.0 + FILTER) + FILTER_TINY {
            return false;
        }
        if d * (1.0 + FILTER) + FILTER_TINY < r2 {
            return true;
        }
    }
    aabb_rational(c, lo, hi, r).unwrap_or(false)
}

fn aabb_rational(c: [f64; 3], lo: [f64; 3], hi: [f64; 3], r: f64) -> Option<bool> {
    let zero = Rational::from_integer(0.into());
    let mut d = zero.clone();
    for k in 0..3 {
        let ck = rational(c[k])?;
        let below = rational(lo[k])? - &ck;
        let above = &ck - rational(hi[k])?;
        let g = below.max(zero.clone()) + above.max(zero.clone());
        d += &g * &g;
    }
    let r = rational(r)?;
    Some(d <= &r * &r)
}

/// Sphere/OBB overlap decided exactly for the fields as given: the frame coordinates
/// `lᵢ = uᵢ·(c − centre)` and `Σ max(0, |lᵢ| − |hᵢ|)² ≤ r²` in exact arithmetic (the
/// construction of [`sphere_obb`], RTR4 §22.13.2; with exactly orthonormal axes, the true
/// ball/box test).
///
/// **Exact decision** on every finite input, touching included: an interval filter in `f64`
/// (each `lᵢ` within `32u·Σₖ|uᵢₖ||cₖ − oₖ|`, each gap within one more rounding, squares and sums
/// widened by `32u`), rationals only when `r²` falls inside the interval of `d`. NaN or
/// infinite fields give `false`.
pub fn sphere_obb_exact(s: &Sphere, b: &Obb) -> bool {
    let c = to_f64x3(s.center);
    let o = to_f64x3(b.center);
    let h = to_f64x3(b.half.abs());
    let u = [
        to_f64x3(b.axes[0]),
        to_f64x3(b.axes[1]),
        to_f64x3(b.axes[2]),
    ];
    let r = (s.radius as f64).abs();
    if !all_finite(
        c.iter()
            .chain(&o)
            .chain(&h)
            .chain(u.iter().flatten())
            .chain([&r]),
    ) {
        return false;
    }
    let p = [c[0] - o[0], c[1] - o[1], c[2] - o[2]];
    let (mut d_lo, mut d_hi) = (0.0f64, 0.0f64);
    for i in 0..3 {
        let l = u[i][0] * p[0] + u[i][1] * p[1] + u[i][2] * p[2];
        let perm =
            u[i][0].abs() * p[0].abs() + u[i][1].abs() * p[1].abs() + u[i][2].abs() * p[2].abs();
        let g = l.abs() - h[i];
        let err = FILTER * (perm + l.abs() + h[i]) + FILTER_TINY;
        let (g_lo, g_hi) = ((g - err).max(0.0), (g + err).max(0.0));
        d_lo += g_lo * g_lo;
        d_hi += g_hi * g_hi;
    }
    let r2 = r * r;
    if d_hi.is_finite() && r2.is_finite() {
        if d_lo * (1.0 - FILTER) > r2 * (1.0 + FILTER) + FILTER_TINY {
            return false;
        }
        if d_hi * (1.0 + FILTER) + FILTER_TINY < r2 * (1.0 - FILTER) {
            return true;
        }
    }
    obb_rational(c, o, h, u, r).unwrap_or(false)
}

fn obb_rational(c: [f64; 3], o: [f64; 3], h: [f64; 3], u: [[f64; 3]; 3], r: f64) -> Option<bool> {
    let zero = Rational::from_integer(0.into());
    let mut p = Vec::with_capacity(3);
    for k in 0..3 {
        p.push(rational(c[k])? - rational(o[k])?);
    }
    let mut d = zero.clone();
    for i in 0..3 {
        let mut l = zero.clone();
        for k in 0..3 {
            l += rational(u[i][k])? * &p[k];
        }
        let g = (num_traits::Signed::abs(&l) - rational(h[i])?).max(zero.clone());
        d += &g * &g;
    }
    let r = rational(r)?;
    Some(d <= &r * &r)
}

/// The default sphere/AABB test: [`arvo`] (the prescribed form; not conservative, see its
/// bound).
impl Overlaps<Aabb> for Sphere {
    #[inline]
    fn overlaps(&self, other: &Aabb) -> bool {
        arvo(self, other)
    }
}

/// The default AABB/sphere test: [`arvo`] with the arguments swapped.
impl Overlaps<Sphere> for Aabb {
    #[inline]
    fn overlaps(&self, other: &Sphere) -> bool {
        arvo(other, self)
    }
}

/// The default sphere/OBB test: [`sphere_obb`] (not conservative, see its bound).
impl Overlaps<Obb> for Sphere {
    #[inline]
    fn overlaps(&self, other: &Obb) -> bool {
        sphere_obb(self, other)
    }
}
