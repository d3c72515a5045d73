//! AABB and k-DOP construction (RTR4 §22.3.1).

use super::super::geom::{Aabb, Kdop};
use super::super::Vec3;
use super::BoundError;

/// A k-DOP with, for every slab, the index of an input point on each of its two planes (the
/// extremal points DiTO and EPOS start from).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KdopExtremes<const N: usize> {
    /// The k-DOP.
    pub kdop: Kdop<N>,
    /// For slab `i`, the index of a point with `n_i · p = kdop.min[i]`.
    pub min_index: [u32; N],
    /// For slab `i`, the index of a point with `n_i · p = kdop.max[i]`.
    pub max_index: [u32; N],
}

/// The AABB of a point set.
pub fn aabb(points: &[Vec3]) -> Result<Aabb, BoundError> {
    let _ = points;
    unimplemented!("SKELETON")
}

/// The k-DOP of a point set with its extremal pairs.
pub fn kdop<const N: usize>(points: &[Vec3]) -> Result<KdopExtremes<N>, BoundError> {
    let _ = points;
    unimplemented!("SKELETON")
}
