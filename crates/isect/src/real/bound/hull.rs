//! Convex hulls by Quickhull (RTR4 §22.3.3).

use super::super::geom::Plane;
use super::super::Vec3;
use super::BoundError;

/// The convex hull of a point set.
#[derive(Clone, Debug, PartialEq)]
pub struct Hull {
    /// Dimension of the hull: 3 (a solid), 2 (flat input: a convex polygon), 1 (collinear: a
    /// segment) or 0 (all points equal).
    pub dim: u8,
    /// Coordinates of the hull's vertices (extreme points only: no point interior to a face
    /// or an edge). For `dim == 2`, in order around the polygon.
    pub vertices: Vec<Vec3>,
    /// For each of `vertices`, the index of the input point it came from (the smallest index
    /// among duplicates).
    pub input_index: Vec<u32>,
    /// Triangles indexing `vertices`, counter-clockwise seen from outside (`dim == 3`); a fan
    /// over the polygon for `dim == 2`; empty otherwise.
    pub faces: Vec<[u32; 3]>,
    /// One outward plane per face (`dim == 3`); the supporting plane for `dim == 2`.
    pub planes: Vec<Plane>,
}

/// The convex hull of `points` by Quickhull.
pub fn quickhull(points: &[Vec3]) -> Result<Hull, BoundError> {
    let _ = points;
    unimplemented!("SKELETON")
}
