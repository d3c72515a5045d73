//! k-DOP against k-DOP (RTR4 §22.13.4): `k/2` interval tests, one per shared slab normal.
//!
//! **What is decided.** Two k-DOPs of the same kind share their slab normals `nᵢ`; the test
//! says "overlap" when every pair of slabs `[minᵢ, maxᵢ]` overlaps. As a test of the two
//! *polytopes* this is conservative: by the separating axis theorem the edge/edge cross
//! products would also have to be tried, so two k-DOPs can be disjoint while all their slabs
//! overlap (the book omits those axes because they cost more than they save). Every method
//! here decides the slab test (the intersection of the slabs' overlaps), and its exact
//! reference is the slab test in exact arithmetic.
//!
//! Degenerate input through the public fields: a flat slab (`min = max`) is a plane and works
//! as such; an inverted slab (`min > max`) is not treated as empty, the comparisons run as
//! written; NaN gives `false`.

use super::super::geom::Kdop;
use super::super::{to_f64x3, Real, Vec3};
use super::Overlaps;
use crate::exact::{rational, sign_rational, Rational};

/// k-DOP/k-DOP slab test (RTR4 §22.13.4): disjoint as soon as `b.minᵢ > a.maxᵢ` or
/// `a.minᵢ > b.maxᵢ` for some slab `i`. Closed: touching slabs overlap.
///
/// **Exact decision** of the slab test (comparisons only). Conservative as a polytope test: it
/// never reports disjoint for overlapping k-DOPs, and may report overlap for disjoint ones that
/// only an edge/edge axis would separate. Written as `b.minᵢ ≤ a.maxᵢ ∧ a.minᵢ ≤ b.maxᵢ`, so NaN
/// gives `false`.
#[inline]
pub fn overlap<const N: usize>(a: &Kdop<N>, b: &Kdop<N>) -> bool {
    for i in 0..N {
        if !(b.min[i] <= a.max[i] && a.min[i] <= b.max[i]) {
            return false;
        }
    }
    true
}

/// Relative slack of [`overlap_translated`]: `2ε = 4u`, against the `≤ 2.01u` needed on
/// `‖offset‖₁` and `u` on each of the other magnitudes.
const SLACK: Real = 2.0 * Real::EPSILON;
/// Absolute slack for gradual underflow (a normal float: subnormal operands are slow on x86).
const UNDERFLOW: Real = Real::MIN_POSITIVE;

/// k-DOP/k-DOP slab test with `b` translated by `offset` (RTR4 §22.13.4; the form for a moving
/// object whose k-DOP was built once in its own frame): slab `i` of `b` becomes
/// `[b.minᵢ + tᵢ, b.maxᵢ + tᵢ]` with `tᵢ = nᵢ·offset`.
///
/// **Conservative, not exact** (for the slab test; and so, as [`overlap`], conservative as a
/// polytope test). `tᵢ` is a sum of up to three signed components (two roundings, at most
/// `γ₂·‖offset‖₁`), and the shifted ends round once more; each comparison is widened by
/// `wᵢ = 2ε·(‖offset‖₁ + |tᵢ| + |a.minᵢ| + |a.maxᵢ| + |b.minᵢ| + |b.maxᵢ|)` (plus
/// `MIN_POSITIVE` for underflow), which covers those roundings and that of adding `wᵢ`.
/// It never says `false` when the exact translated slabs all overlap; it may say `true` when
/// the exact gap on every separating slab is at most `2wᵢ`. On grid inputs (exact sums) it
/// equals [`overlap_translated_exact`]. NaN gives `false`.
#[inline]
pub fn overlap_translated<const N: usize>(a: &Kdop<N>, b: &Kdop<N>, offset: Vec3) -> bool {
    let norm1 = offset.abs().dot(Vec3::ONE);
    for i in 0..N {
        let t = Kdop::<N>::normal(i).dot(offset);
        let w = SLACK
            * (norm1 + t.abs() + a.min[i].abs() + a.max[i].abs() + b.min[i].abs() + b.max[i].abs())
            + UNDERFLOW;
        let lo = b.min[i] + t;
        let hi = b.max[i] + t;
        if !(lo <= a.max[i] + w && a.min[i] <= hi + w) {
            return false;
        }
    }
    true
}

/// `f64` filter for a sum of at most 5 floats: error `≤ γ₄·Σ|terms|`; `8ε₆₄ = 16u`.
const FILTER: f64 = 8.0 * f64::EPSILON;
/// Absolute filter term, above any underflow error.
const FILTER_TINY: f64 = 1e-290;

/// The exact sign of `Σ terms` (`None` when a term is not finite): filtered in `f64`, rational
/// when the filter cannot decide.
fn sign_sum(terms: &[f64]) -> Option<i8> {
    let v: f64 = terms.iter().sum();
    let perm: f64 = terms.iter().map(|x| x.abs()).sum();
    if perm.is_finite() && v.abs() > FILTER * perm + FILTER_TINY {
        return Some(if v > 0.0 { 1 } else { -1 });
    }
    let mut acc = Rational::from_integer(0.into());
    for &x in terms {
        acc += rational(x)?;
    }
    Some(sign_rational(&acc))
}

/// k-DOP/k-DOP slab test with `b` translated by `offset`, decided exactly: for every slab,
/// `b.minᵢ + nᵢ·offset ≤ a.maxᵢ` and `a.minᵢ ≤ b.maxᵢ + nᵢ·offset` in exact arithmetic on the
/// float fields (RTR4 §22.13.4).
///
/// **Exact decision** of the slab test on every finite input, touching included (each side is a
/// sum of at most five floats, signed by an `f64` filter with a rational fallback).
/// Conservative as a polytope test, like [`overlap`]. NaN or infinite values give `false`.
pub fn overlap_translated_exact<const N: usize>(a: &Kdop<N>, b: &Kdop<N>, offset: Vec3) -> bool {
    let o = to_f64x3(offset);
    for i in 0..N {
        let n = to_f64x3(Kdop::<N>::normal(i));
        let (amin, amax) = (a.min[i] as f64, a.max[i] as f64);
        let (bmin, bmax) = (b.min[i] as f64, b.max[i] as f64);
        // n has components in {−1, 0, 1}: n_k·o_k is exact.
        let t = [n[0] * o[0], n[1] * o[1], n[2] * o[2]];
        let below = sign_sum(&[bmin, t[0], t[1], t[2], -amax]);
        let above = sign_sum(&[amin, -bmax, -t[0], -t[1], -t[2]]);
        match (below, above) {
            (Some(x), Some(y)) if x <= 0 && y <= 0 => {}
            _ => return false,
        }
    }
    true
}

/// The default k-DOP/k-DOP test: [`overlap`] (exact slab test, conservative as a polytope
/// test).
impl<const N: usize> Overlaps<Kdop<N>> for Kdop<N> {
    #[inline]
    fn overlaps(&self, other: &Kdop<N>) -> bool {
        overlap(self, other)
    }
}
