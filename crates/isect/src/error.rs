//! Errors of the validating constructors.

use thiserror::Error;

/// Why a geometric value could not be built. Each message says what to change.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum GeomError {
    /// A coordinate, radius, distance or extent was NaN or infinite.
    #[error("{what} must be finite (got NaN or infinity)")]
    NonFinite {
        /// The argument at fault.
        what: &'static str,
    },
    /// A direction or normal had zero length (or underflowed to it).
    #[error("{what} must be a non-zero vector")]
    ZeroVector {
        /// The argument at fault.
        what: &'static str,
    },
    /// A radius, half-extent or similar was negative.
    #[error("{what} must not be negative")]
    Negative {
        /// The argument at fault.
        what: &'static str,
    },
    /// A box or interval had min > max on some axis.
    #[error("{what}: min must not exceed max on any axis")]
    Inverted {
        /// The argument at fault.
        what: &'static str,
    },
    /// A ray's interval was empty or NaN (`t_min > t_max`).
    #[error("ray interval must satisfy t_min <= t_max, neither NaN")]
    BadInterval,
    /// OBB axes were not unit length and mutually orthogonal within tolerance.
    #[error("OBB axes must be orthonormal (unit length, mutually perpendicular)")]
    NotOrthonormal,
    /// A polygon had fewer than three vertices.
    #[error("a polygon needs at least 3 vertices, got {got}")]
    TooFewVertices {
        /// How many were given.
        got: usize,
    },
    /// Points that must span a plane (triangle, polygon) were collinear or coincident.
    #[error("{what} is degenerate: its points are collinear or coincident")]
    Degenerate {
        /// The argument at fault.
        what: &'static str,
    },
    /// A polygon's vertices did not lie in one plane within tolerance.
    #[error(
        "polygon vertices are not coplanar (max distance {max_distance:e} from the fitted plane)"
    )]
    NotPlanar {
        /// The largest distance of a vertex from the fitted plane.
        max_distance: f64,
    },
    /// A matrix could not define a frustum (singular, or its planes have no finite corners).
    #[error("matrix does not define a frustum: {why}")]
    BadMatrix {
        /// What went wrong.
        why: &'static str,
    },
    /// An input collection that must not be empty was empty.
    #[error("{what} must not be empty")]
    Empty {
        /// The argument at fault.
        what: &'static str,
    },
}

/// Why a bounding volume could not be built from a point set (RTR4 §22.3).
#[derive(Clone, Debug, PartialEq, Error)]
pub enum BoundError {
    /// The point set was empty (a mesh with no referenced vertex counts as empty).
    #[error("cannot bound an empty point set")]
    Empty,
    /// A point had a NaN or infinite coordinate.
    #[error("point {index} has a NaN or infinite coordinate")]
    NonFinite {
        /// Index of the first offending point.
        index: usize,
    },
    /// More points than the `u32` indices of the hull and k-DOP records can name.
    #[error("too many points ({got}); at most u32::MAX are supported")]
    TooMany {
        /// How many were given.
        got: usize,
    },
    /// A finite input whose bounding volume overflows the precision (coordinates near the
    /// largest finite value, whose extents or squared distances are infinite).
    #[error("the bounding volume overflows {precision}: coordinates too large")]
    Overflow {
        /// `"f32"` or `"f64"`.
        precision: &'static str,
    },
}

/// Why a triangle mesh could not be built from vertex and index arrays.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum MeshError {
    /// A vertex had a NaN or infinite coordinate.
    #[error("vertex {index} has a NaN or infinite coordinate")]
    NonFiniteVertex {
        /// Index of the first offending vertex.
        index: usize,
    },
    /// A triangle referenced a vertex that does not exist.
    #[error(
        "triangle {triangle} references vertex {index}, but there are only {vertices} vertices"
    )]
    IndexOutOfRange {
        /// Index of the first offending triangle.
        triangle: usize,
        /// The bad vertex index.
        index: u64,
        /// How many vertices the mesh has.
        vertices: usize,
    },
    /// More vertices than `u32` indices can address.
    #[error("too many vertices ({got}); at most u32::MAX are supported")]
    TooManyVertices {
        /// How many were given.
        got: usize,
    },
}
