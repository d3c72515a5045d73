//! The chapter's pairwise tests, one file per pair, each method by the book's name.
//!
//! `ls query` reads like RTR4 chapter 22's table of contents. Every method the book names is
//! a free function; one per pair is the documented default behind the small traits below, for
//! generic code.

use super::geom::Ray;

pub mod aabb_aabb;
pub mod frustum;
pub mod kdop_kdop;
pub mod obb_obb;
pub mod plane_box;
pub mod ray_box;
pub mod ray_polygon;
pub mod ray_sphere;
pub mod ray_triangle;
pub mod sat;
pub mod sphere_box;
pub mod sphere_sphere;
pub mod triangle_box;
pub mod triangle_triangle;

/// A shape a ray can hit; `ray_cast` is the pair's default method.
pub trait RayCast {
    /// The hit record (`RayHit`, or `TriangleHit` with barycentrics).
    type Hit;
    /// The first hit with `t` in the ray's closed interval `[t_min, t_max]`, if any.
    fn ray_cast(&self, ray: &Ray) -> Option<Self::Hit>;
}

/// Overlap of two closed volumes (touching counts) by the pair's default method.
pub trait Overlaps<T: ?Sized> {
    /// True when the two closed sets share a point.
    fn overlaps(&self, other: &T) -> bool;
}

/// Where a volume lies against a plane or a frustum, by the pair's default method.
pub trait Classify<T: ?Sized> {
    /// Outside / Inside / Intersecting, as the implementing pair documents.
    fn classify(&self, volume: &T) -> super::Classification;
}
