//! Measures of bounding volumes and geometric probability (RTR4 §22.4).

use super::super::Real;

/// Volume, surface area and mean width of a closed convex body.
pub trait Measure {
    /// Volume (zero for a flat body).
    fn volume(&self) -> Real;
    /// Surface area (both sides of a flat body).
    fn area(&self) -> Real;
    /// The geometric mean width: the mean, over all directions, of the body's extent along
    /// the direction. A sphere's is its diameter; a box's is half the sum of its extents.
    fn mean_width(&self) -> Real;
}

/// For a convex body inside another: how likely a random point, line (ray) and plane that
/// meet the outer one also meet the inner one.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HitProbability {
    /// Volume ratio.
    pub point: Real,
    /// Surface-area ratio (Cauchy–Crofton).
    pub ray: Real,
    /// Mean-width ratio.
    pub plane: Real,
}

/// The relative hit probabilities of `inner` given `outer` (`inner` inside `outer`).
pub fn relative_hit_probability(inner: &dyn Measure, outer: &dyn Measure) -> HitProbability {
    let _ = (inner, outer);
    unimplemented!("SKELETON")
}
