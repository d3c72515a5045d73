//! Sphere against sphere (RTR4 §22.13.1): two closed balls overlap when the squared distance of
//! their centres is at most the squared sum of their radii (no square root needed).
//!
//! Degenerate input through the public fields: radii are used by magnitude (a radius of zero
//! is a point, which overlaps a ball that contains it); NaN anywhere gives `false`.

use super::super::geom::Sphere;
use super::super::{to_f64x3, Real};
use super::Overlaps;
use crate::exact::{rational, Rational};

/// Relative widening of `(r₁ + r₂)²`: `1 + 8ε` (`= 1 + 16u`), against the `≈ 9u` that the
/// rounding of both sides can account for (see [`overlap`]).
const WIDEN: Real = 1.0 + 8.0 * Real::EPSILON;

/// Absolute widening for gradual underflow: fewer than 16 operations, each off by at most half
/// a subnormal spacing (`MIN_POSITIVE·ε/2`); the smallest normal float covers them and, unlike a
/// subnormal constant, costs no microcode assist.
const UNDERFLOW: Real = Real::MIN_POSITIVE;

/// Sphere/sphere overlap, `|c₁ − c₂|² ≤ (|r₁| + |r₂|)²` (RTR4 §22.13.1). Closed: touching
/// spheres overlap.
///
/// **Conservative, not exact.** The computed squared distance is within `γ₅` (relative) of the
/// exact one (one rounding per difference, per square, two sums; every term is non-negative so
/// the error is relative), the computed `(r₁ + r₂)²` within `γ₃`; the right side is widened by
/// `(1 + 8ε)` plus `MIN_POSITIVE` for underflow, so the answer is never `false` when the
/// exact answer is `true`. It may say `true` for spheres whose exact `|c₁ − c₂|² − (r₁ + r₂)²`
/// is positive but below `13ε·(r₁ + r₂)²` (plus the underflow term). On grid inputs where every
/// step is exact it equals [`overlap_exact`]. An overflow of `(r₁ + r₂)²` to infinity gives
/// `true` (conservative); NaN gives `false`.
#[inline]
pub fn overlap(a: &Sphere, b: &Sphere) -> bool {
    let d = a.center - b.center;
    let r = a.radius.abs() + b.radius.abs();
    d.dot(d) <= r * r * WIDEN + UNDERFLOW
}

/// `f64` filter: both sides err by at most `γ₅` relative (for `f64` inputs); `16ε₆₄ = 32u`.
const FILTER: f64 = 16.0 * f64::EPSILON;
/// Absolute filter term, far above any underflow error and below anything that matters.
const FILTER_TINY: f64 = 1e-290;

/// Sphere/sphere overlap decided exactly: `|c₁ − c₂|² ≤ (|r₁| + |r₂|)²` for the float fields as
/// given (RTR4 §22.13.1).
///
/// **Exact decision** on every finite input, touching included: evaluated in `f64` with a
/// relative error bound, and in rational arithmetic only when the two sides are within that
/// bound of each other. NaN or infinite fields give `false`.
pub fn overlap_exact(a: &Sphere, b: &Sphere) -> bool {
    let (ca, cb) = (to_f64x3(a.center), to_f64x3(b.center));
    let r = [(a.radius as f64).abs(), (b.radius as f64).abs()];
    if !ca.iter().chain(&cb).chain(&r).all(|x| x.is_finite()) {
        return false;
    }
    let d2: f64 = (0..3).map(|k| (ca[k] - cb[k]) * (ca[k] - cb[k])).sum();
    let rs = r[0] + r[1];
    let r2 = rs * rs;
    if d2.is_finite() && r2.is_finite() {
        if d2 > r2 * (1.0 + FILTER) + FILTER_TINY {
            return false;
        }
        if d2 * (1.0 + FILTER) + FILTER_TINY < r2 {
            return true;
        }
    }
    exact(ca, cb, r).unwrap_or(false)
}

fn exact(ca: [f64; 3], cb: [f64; 3], r: [f64; 2]) -> Option<bool> {
    let mut d2 = Rational::from_integer(0.into());
    for k in 0..3 {
        let g = rational(ca[k])? - rational(cb[k])?;
        d2 += &g * &g;
    }
    let rs = rational(r[0])? + rational(r[1])?;
    Some(d2 <= &rs * &rs)
}

/// The default sphere/sphere test: [`overlap`] (conservative).
impl Overlaps<Sphere> for Sphere {
    #[inline]
    fn overlaps(&self, other: &Sphere) -> bool {
        overlap(self, other)
    }
}
