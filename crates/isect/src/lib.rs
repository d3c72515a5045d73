//! # isect — the intersection tests of RTR4 chapter 22
//!
//! Every pairwise test of the chapter, each method by the name the book gives it, in `f32` and
//! `f64` as concrete twins built from one source: [`crate::f32`] and [`crate::f64`] hold the same modules
//! (`geom`, `query`, `batch`) compiled once per precision. There is no generic scalar in the
//! public API, so a caller (or the Python package) picks a precision by path.
//!
//! ## Conventions (held by the tests)
//! - **Closed sets.** Touching is overlap and a grazing ray hits, unless a function's doc
//!   comment says otherwise.
//! - **Ray interval.** A [`f32::geom::Ray`] carries `[t_min, t_max]`, closed, `[0, ∞)` by
//!   default; `t_max` is the book's current distance *l*. An origin on a surface hits at
//!   `t = t_min`. A ray lying in a triangle's plane does not hit the triangle (the book's and
//!   Woop et al.'s convention).
//! - **Plane sides.** A plane is `n·x + d = 0`; its positive side is *outside*. Plane/box
//!   classification is the book's (§22.10): Outside when `s − e > 0`, Inside when `s + e < 0`,
//!   else Intersecting.
//! - **Frustum.** Six planes with outward normals. The book's plane-by-plane classification is
//!   conservative (it may say Intersecting for a volume just outside a corner); `exact`
//!   variants sit beside it under their own names.
//! - **Three kinds of answer.** Overlap → `bool`; classification → [`Classification`]; ray →
//!   `Option` of a hit record. Never a sentinel value.
//! - **Bad input.** Constructors validate and return `Result<_, GeomError>`. The query
//!   functions take validated values and never panic; what they do on a degenerate value
//!   built through public fields (zero-area triangle, zero radius, flat box) is written in
//!   each doc comment.
//! - **Exactness.** Each doc comment says whether its decision is exact (agrees with rational
//!   arithmetic on every input, touching included) or what error bound it meets.
#![deny(missing_docs)]
#![forbid(unsafe_op_in_unsafe_fn)]
// The f32 and f64 twins compile the same files under `src/real/` on purpose (one body, two
// precisions, no generic scalar in the API).
#![allow(clippy::duplicate_mod)]
// In the f64 twin, `x as Real` is a cast to the same type; in the f32 twin it is not.
#![allow(clippy::unnecessary_cast)]
// `!(x > 0.0)` is how these files say "not positive, NaN included".
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod error;
pub mod exact;
pub mod mesh;

pub use error::{BoundError, GeomError, MeshError};

/// The answer of a classification test (plane/box, frustum/volume): which side a volume lies.
///
/// For a plane, `Outside` is the side the normal points to. For a frustum, `Inside` means
/// entirely inside all six planes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Classification {
    /// Entirely on the positive (outer) side; not touching.
    Outside,
    /// Entirely on the negative (inner) side; not touching.
    Inside,
    /// Straddles or touches the boundary (closed sets: touching counts here).
    Intersecting,
}

/// Single precision: every type and test with `Real = f32` and `Vec3 = glam::Vec3A`.
#[path = "real"]
pub mod f32 {
    /// The scalar type of this twin.
    pub type Real = f32;
    /// The vector type of this twin (16-byte aligned for SIMD).
    pub type Vec3 = glam::Vec3A;
    /// The 4×4 matrix type of this twin (column-major, as glam).
    pub type Mat4 = glam::Mat4;
    /// Lanes in this precision's batch kernels (one AVX2 register of `Real`).
    pub const LANES: usize = 8;
    /// Converts a twin vector to `f64` exactly (for the exact predicates).
    #[inline(always)]
    pub(crate) fn to_f64x3(v: Vec3) -> [f64; 3] {
        [v.x as f64, v.y as f64, v.z as f64]
    }

    pub mod batch;
    pub mod bound;
    pub mod geom;
    pub mod query;
    pub use crate::{BoundError, Classification, GeomError};
}

/// Double precision: every type and test with `Real = f64` and `Vec3 = glam::DVec3`.
#[path = "real"]
pub mod f64 {
    /// The scalar type of this twin.
    pub type Real = f64;
    /// The vector type of this twin.
    pub type Vec3 = glam::DVec3;
    /// The 4×4 matrix type of this twin (column-major, as glam).
    pub type Mat4 = glam::DMat4;
    /// Lanes in this precision's batch kernels (one AVX-512 register of `Real`).
    pub const LANES: usize = 8;
    /// Converts a twin vector to `f64` (identity).
    #[inline(always)]
    pub(crate) fn to_f64x3(v: Vec3) -> [f64; 3] {
        [v.x, v.y, v.z]
    }

    pub mod batch;
    pub mod bound;
    pub mod geom;
    pub mod query;
    pub use crate::{BoundError, Classification, GeomError};
}
