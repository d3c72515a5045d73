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

/// Whether the vector passes may run (AVX2 detected once and cached by the batch module, and
/// not turned off on this thread by [`with_scalar_passes`]): asked by the sphere passes and the
/// fast OBB's passes.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
pub(crate) fn simd_ok() -> bool {
    super::batch::Backend::Avx2.is_available() && !SCALAR_ONLY.with(|c| c.get())
}

std::thread_local! {
    /// Set by [`with_scalar_passes`] for the calls it makes on this thread.
    static SCALAR_ONLY: core::cell::Cell<bool> = const { core::cell::Cell::new(false) };
}

/// Runs `f` with the bounding-volume vector passes (the spheres' scans and distance passes,
/// the fast OBB's extreme scan and box pass) turned off on the calling thread, so that the
/// scalar passes a CPU without AVX2 runs are also run (and compared) where AVX2 is present.
/// For tests; the answers are the same either way, bit for bit.
#[doc(hidden)]
pub fn with_scalar_passes<R>(f: impl FnOnce() -> R) -> R {
    struct Reset(bool);
    impl Drop for Reset {
        fn drop(&mut self) {
            SCALAR_ONLY.with(|c| c.set(self.0));
        }
    }
    let _reset = Reset(SCALAR_ONLY.with(|c| c.replace(true)));
    f()
}
