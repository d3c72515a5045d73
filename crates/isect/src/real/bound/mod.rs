//! Bounding-volume construction and measures (RTR4 §22.3 and §22.4).
//!
//! Every construction takes a point set `&[Vec3]` and returns `Result<_, BoundError>`: an
//! empty set or a non-finite coordinate is an error, never a panic. To bound a mesh, pass
//! [`crate::mesh::TriMesh::referenced_points_f32`] (or `_f64`): a mesh's volume bounds the
//! vertices its triangles use, not unreferenced ones.
//!
//! **Containment is exact.** Each returned sphere, box and hull contains every input point in
//! exact arithmetic on the stored values (the radius, half-extents or slab ends are rounded
//! outward after the fit), so a caller never sees a point poke out by an ulp.
//!
//! - [`aabb`]: the AABB and the k-DOPs, with the extremal point pair of every slab.
//! - [`sphere`]: AABB-centred, two-pass, Ritter, EPOS, Welzl (exact) and the default fast
//!   sphere; spheres around child spheres.
//! - [`hull`]: Quickhull, with lower-dimensional hulls for flat, collinear and single-point
//!   input.
//! - [`obb`]: PCA, PCA on the hull surface, DiTO-14/26, the default fast OBB and a tight OBB.
//! - [`measure`]: volume, surface area, mean widths and relative hit probabilities.

pub mod aabb;
pub mod hull;
pub mod measure;
pub mod obb;
pub mod sphere;
mod v3;

pub use super::BoundError;
