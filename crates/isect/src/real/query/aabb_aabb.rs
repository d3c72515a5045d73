//! AABB against AABB (RTR4 §22.13.3): two closed boxes overlap when their intervals overlap on
//! all three axes.
//!
//! Degenerate input through the public fields: flat boxes (`min = max` on an axis) are
//! rectangles, segments or points and work as such; an inverted box (`min > max`) is not
//! treated as empty, the comparisons run as written; NaN gives `false`.

use super::super::geom::Aabb;
use super::super::Vec3;
use super::Overlaps;

/// AABB/AABB overlap in min/max form (RTR4 §22.13.3): disjoint when `a.min > b.max` or
/// `b.min > a.max` on some axis. Closed: boxes sharing a face, an edge or a corner overlap.
///
/// **Exact decision**: comparisons only, no arithmetic, so it agrees with rational arithmetic
/// on every input. Written as `a.min ≤ b.max ∧ b.min ≤ a.max` on all axes (two vector
/// comparisons), so NaN gives `false`. Infinite coordinates compare as such.
#[inline]
pub fn overlap(a: &Aabb, b: &Aabb) -> bool {
    (a.min.cmple(b.max) & b.min.cmple(a.max)).all()
}

/// AABB/AABB overlap in centre/half-extent form: `|ca − cb| ≤ ha + hb` on every axis
/// (RTR4 §22.13.3, the form used when boxes are stored as centre and half-extents).
///
/// **Conservative, not exact, and no widening is needed.** Each side is a single correctly
/// rounded operation on exact inputs: `fl(ca − cb)` (its magnitude is exact) and
/// `fl(ha + hb)`. Rounding is monotone (`x ≤ y ⇒ fl(x) ≤ fl(y)`), so whenever the exact
/// intervals touch or overlap, `|fl(ca − cb)| = fl(|ca − cb|) ≤ fl(ha + hb)` and the test says
/// `true`. It can say `true` wrongly only when the two sides round to the same float: then the
/// exact gap `|ca − cb| − (ha + hb)` is at most `ε·(ha + hb)/(1 − u)` (`u = ε/2`). Overflow
/// follows the same rule (infinity is a rounding result): an overflowing `ha + hb` gives
/// `true`. On grid inputs (exact sums) it equals the exact answer. Negative half-extents are
/// used as given (an exact `ha + hb < 0` can never pass); NaN gives `false`.
#[inline]
pub fn overlap_center_half(ca: Vec3, ha: Vec3, cb: Vec3, hb: Vec3) -> bool {
    (ca - cb).abs().cmple(ha + hb).all()
}

/// The default AABB/AABB test: [`overlap`] (exact).
impl Overlaps<Aabb> for Aabb {
    #[inline]
    fn overlaps(&self, other: &Aabb) -> bool {
        overlap(self, other)
    }
}
