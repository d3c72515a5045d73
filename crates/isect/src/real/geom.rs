//! Plain geometric data (RTR4 §22.2): rays, planes and every bounding volume of the chapter.
//!
//! Fields are public for the hot path; the constructors validate and return `Result`. A value
//! built through the fields skips validation: each query's doc comment says what it does with
//! degenerate or non-finite data (never a panic).

use super::{GeomError, Mat4, Real, Vec3};

/// Square root of machine epsilon: the tolerance of the constructors' unit-length and
/// orthogonality checks (about 3.5e-4 for `f32`, 1.5e-8 for `f64`).
pub const UNIT_TOLERANCE: Real = if Real::EPSILON > 1e-10 {
    3.5e-4
} else {
    1.5e-8
};

#[inline]
fn finite3(v: Vec3, what: &'static str) -> Result<(), GeomError> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(GeomError::NonFinite { what })
    }
}

#[inline]
fn finite(x: Real, what: &'static str) -> Result<(), GeomError> {
    if x.is_finite() {
        Ok(())
    } else {
        Err(GeomError::NonFinite { what })
    }
}

/// A ray `r(t) = origin + t·dir` restricted to the closed interval `[t_min, t_max]` (RTR4
/// §22.2, Eq. 22.1; `t_max` is the book's current distance *l*).
///
/// It carries what the tests precompute per ray (§22.5, "precomputation"): the reciprocal
/// direction, a mask of the axes on which the ray is parallel, i.e. where `1/dir` is not
/// finite (a zero component, or one so small that its reciprocal overflows), whether any axis
/// is, and `dir·dir`. Slab code uses the mask where it would otherwise multiply `0 × ∞` (the
/// `f32` query's vector path lets that NaN appear and then takes the per-axis form); the
/// sphere tests use `dir·dir`. `dir` need not be unit length: `t` is measured in multiples of
/// `dir`.
///
/// The direction and the values derived from it ([`Ray::dir`], [`Ray::inv_dir`],
/// [`Ray::parallel`], [`Ray::any_parallel`], [`Ray::dir_len2`]) are read through methods and
/// set only by the constructors, so they always agree; `origin`, `t_min` and `t_max` are
/// public fields and may be written freely.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ray {
    /// Where the ray starts (at `t = 0`).
    pub origin: Vec3,
    /// The direction (read it with [`Ray::dir`]).
    dir: Vec3,
    /// `1 / dir` per component (`±∞` on parallel axes).
    inv_dir: Vec3,
    /// `parallel[i]` is true when `inv_dir[i]` is not finite.
    parallel: [bool; 3],
    /// Start of the closed interval of `t` that counts as the ray.
    pub t_min: Real,
    /// End of the closed interval; `+∞` for an unbounded ray.
    pub t_max: Real,
    /// `dir·dir`, as the vector unit computes it.
    dir_len2: Real,
    /// `parallel[0] | parallel[1] | parallel[2]`.
    any_parallel: bool,
}

impl Ray {
    /// A ray over `[0, ∞)`. Errors on a non-finite origin or direction, or a zero direction.
    pub fn new(origin: Vec3, dir: Vec3) -> Result<Self, GeomError> {
        Self::with_interval(origin, dir, 0.0, Real::INFINITY)
    }

    /// A ray over `[t_min, t_max]`. The bounds may be infinite (`t_min = −∞` makes a line) but
    /// not NaN, and `t_min ≤ t_max`.
    pub fn with_interval(
        origin: Vec3,
        dir: Vec3,
        t_min: Real,
        t_max: Real,
    ) -> Result<Self, GeomError> {
        finite3(origin, "ray origin")?;
        finite3(dir, "ray direction")?;
        if dir == Vec3::ZERO {
            return Err(GeomError::ZeroVector {
                what: "ray direction",
            });
        }
        if t_min.is_nan() || t_max.is_nan() || t_min > t_max {
            return Err(GeomError::BadInterval);
        }
        Ok(Self::new_unchecked(origin, dir, t_min, t_max))
    }

    /// Builds the ray without validation (the derived fields are still computed). With a
    /// zero or non-finite direction every query answers "no hit" or a documented value, never
    /// panics.
    #[inline]
    pub fn new_unchecked(origin: Vec3, dir: Vec3, t_min: Real, t_max: Real) -> Self {
        let inv_dir = Vec3::ONE / dir;
        let parallel = [
            !inv_dir.x.is_finite(),
            !inv_dir.y.is_finite(),
            !inv_dir.z.is_finite(),
        ];
        Self {
            origin,
            dir,
            inv_dir,
            parallel,
            t_min,
            t_max,
            dir_len2: dir.dot(dir),
            any_parallel: parallel[0] | parallel[1] | parallel[2],
        }
    }

    /// The direction; non-zero and finite when built by [`Ray::new`] or
    /// [`Ray::with_interval`].
    #[inline]
    pub fn dir(&self) -> Vec3 {
        self.dir
    }

    /// `1 / dir` per component (`±∞` on parallel axes), computed once by the constructor.
    #[inline]
    pub fn inv_dir(&self) -> Vec3 {
        self.inv_dir
    }

    /// `parallel[i]` is true when `inv_dir()[i]` is not finite (a zero component, or one so
    /// small that its reciprocal overflows), computed once by the constructor.
    #[inline]
    pub fn parallel(&self) -> [bool; 3] {
        self.parallel
    }

    /// `dir·dir`, computed once by the constructor (what [`Vec3::dot`] gives, bit for bit).
    #[inline]
    pub fn dir_len2(&self) -> Real {
        self.dir_len2
    }

    /// Whether the ray is parallel to some axis (`parallel` has a true entry), computed once
    /// by the constructor.
    #[inline]
    pub fn any_parallel(&self) -> bool {
        self.any_parallel
    }

    /// The segment from `a` to `b` as a ray over `[0, 1]`.
    pub fn from_segment(segment: &Segment) -> Result<Self, GeomError> {
        Self::with_interval(segment.a, segment.b - segment.a, 0.0, 1.0)
    }

    /// The point at parameter `t`.
    #[inline]
    pub fn at(&self, t: Real) -> Vec3 {
        self.origin + self.dir * t
    }

    /// The same ray with its interval replaced (the BVH shrinks `t_max` as it finds hits).
    #[inline]
    pub fn with_t_max(mut self, t_max: Real) -> Self {
        self.t_max = t_max;
        self
    }
}

/// A hit of a ray on a surface: the parameter `t` in the ray's interval.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RayHit {
    /// The ray parameter of the hit.
    pub t: Real,
}

/// A hit of a ray on a triangle: `t` and the barycentrics `(u, v)` of `v1` and `v2`, so the
/// point is `(1 − u − v)·v0 + u·v1 + v·v2` (RTR4 Eq. 22.15).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TriangleHit {
    /// The ray parameter of the hit.
    pub t: Real,
    /// Barycentric weight of `v1`.
    pub u: Real,
    /// Barycentric weight of `v2`.
    pub v: Real,
}

/// A line segment from `a` to `b` (closed).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Segment {
    /// First end point.
    pub a: Vec3,
    /// Second end point.
    pub b: Vec3,
}

impl Segment {
    /// A segment; errors on non-finite end points (a zero-length segment is allowed: a point).
    pub fn new(a: Vec3, b: Vec3) -> Result<Self, GeomError> {
        finite3(a, "segment start")?;
        finite3(b, "segment end")?;
        Ok(Self { a, b })
    }
}

/// A plane `normal · x + d = 0` with a unit normal (RTR4 §22.2). The side the normal points
/// to (`normal · x + d > 0`) is *outside*.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Plane {
    /// Unit normal, pointing outside.
    pub normal: Vec3,
    /// Offset: `d = −normal · p` for any point `p` on the plane.
    pub d: Real,
}

impl Plane {
    /// A plane from a normal (normalized here) and an offset in the normal's units: the
    /// plane `normal · x + d = 0`, rescaled so the normal is unit length.
    pub fn new(normal: Vec3, d: Real) -> Result<Self, GeomError> {
        finite3(normal, "plane normal")?;
        finite(d, "plane offset")?;
        let len = normal.length();
        if !(len > 0.0) || !len.is_finite() {
            return Err(GeomError::ZeroVector {
                what: "plane normal",
            });
        }
        Ok(Self {
            normal: normal / len,
            d: d / len,
        })
    }

    /// The plane through `point` with the given normal (normalized here).
    pub fn from_point_normal(point: Vec3, normal: Vec3) -> Result<Self, GeomError> {
        finite3(point, "plane point")?;
        let p = Self::new(normal, 0.0)?;
        Ok(Self {
            normal: p.normal,
            d: -p.normal.dot(point),
        })
    }

    /// The plane through three points, normal `(b − a) × (c − a)` (counter-clockwise `a, b, c`
    /// seen from outside). Errors when the points are collinear.
    pub fn from_points(a: Vec3, b: Vec3, c: Vec3) -> Result<Self, GeomError> {
        finite3(a, "plane point a")?;
        finite3(b, "plane point b")?;
        finite3(c, "plane point c")?;
        let n = (b - a).cross(c - a);
        Self::from_point_normal(a, n).map_err(|_| GeomError::Degenerate {
            what: "plane points",
        })
    }

    /// Signed distance of `p` from the plane (positive outside).
    #[inline]
    pub fn signed_distance(&self, p: Vec3) -> Real {
        self.normal.dot(p) + self.d
    }
}

/// A sphere (closed ball) of `center` and `radius`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sphere {
    /// The centre.
    pub center: Vec3,
    /// The radius; zero makes a point.
    pub radius: Real,
}

impl Sphere {
    /// A sphere; errors on non-finite values or a negative radius.
    pub fn new(center: Vec3, radius: Real) -> Result<Self, GeomError> {
        finite3(center, "sphere center")?;
        finite(radius, "sphere radius")?;
        if radius < 0.0 {
            return Err(GeomError::Negative {
                what: "sphere radius",
            });
        }
        Ok(Self { center, radius })
    }
}

/// An axis-aligned box (closed), stored as its `min` and `max` corners (RTR4 §22.2).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Aabb {
    /// Smallest coordinates.
    pub min: Vec3,
    /// Largest coordinates.
    pub max: Vec3,
}

impl Aabb {
    /// A box from its corners; errors on non-finite values or `min > max` on an axis. A flat
    /// box (`min = max` on some axis) is allowed.
    pub fn new(min: Vec3, max: Vec3) -> Result<Self, GeomError> {
        finite3(min, "box min")?;
        finite3(max, "box max")?;
        if min.x > max.x || min.y > max.y || min.z > max.z {
            return Err(GeomError::Inverted { what: "box" });
        }
        Ok(Self { min, max })
    }

    /// A box from its centre and half-extents (the book's centre/half form).
    pub fn from_center_half(center: Vec3, half: Vec3) -> Result<Self, GeomError> {
        finite3(center, "box center")?;
        finite3(half, "box half extents")?;
        if half.x < 0.0 || half.y < 0.0 || half.z < 0.0 {
            return Err(GeomError::Negative {
                what: "box half extents",
            });
        }
        Self::new(center - half, center + half)
    }

    /// The smallest box holding every point; errors on an empty or non-finite input.
    pub fn from_points(points: &[Vec3]) -> Result<Self, GeomError> {
        let first = *points.first().ok_or(GeomError::Empty { what: "points" })?;
        let (mut min, mut max) = (first, first);
        for &p in points {
            finite3(p, "point")?;
            min = min.min(p);
            max = max.max(p);
        }
        Ok(Self { min, max })
    }

    /// The centre `(min + max) / 2`.
    #[inline]
    pub fn center(&self) -> Vec3 {
        (self.min + self.max) * 0.5
    }

    /// The half-extents `(max − min) / 2`.
    #[inline]
    pub fn half_extents(&self) -> Vec3 {
        (self.max - self.min) * 0.5
    }
}

/// An oriented box (closed): a centre, three orthonormal axes and a half-length along each
/// (RTR4 §22.2).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Obb {
    /// The centre.
    pub center: Vec3,
    /// Unit, mutually orthogonal axes.
    pub axes: [Vec3; 3],
    /// Half-length along each axis (non-negative).
    pub half: Vec3,
}

impl Obb {
    /// An OBB; errors on non-finite values, negative half-lengths, or axes that are not
    /// orthonormal within [`UNIT_TOLERANCE`] (either handedness is accepted).
    pub fn new(center: Vec3, axes: [Vec3; 3], half: Vec3) -> Result<Self, GeomError> {
        finite3(center, "OBB center")?;
        for a in axes {
            finite3(a, "OBB axis")?;
        }
        finite3(half, "OBB half lengths")?;
        if half.x < 0.0 || half.y < 0.0 || half.z < 0.0 {
            return Err(GeomError::Negative {
                what: "OBB half lengths",
            });
        }
        for i in 0..3 {
            if (axes[i].length_squared() - 1.0).abs() > 2.0 * UNIT_TOLERANCE {
                return Err(GeomError::NotOrthonormal);
            }
            if axes[i].dot(axes[(i + 1) % 3]).abs() > UNIT_TOLERANCE {
                return Err(GeomError::NotOrthonormal);
            }
        }
        Ok(Self { center, axes, half })
    }

    /// The OBB equal to an AABB (identity axes).
    pub fn from_aabb(b: &Aabb) -> Self {
        Self {
            center: b.center(),
            axes: [Vec3::X, Vec3::Y, Vec3::Z],
            half: b.half_extents(),
        }
    }
}

/// The slab normals of a k-DOP with `N = K/2` slabs (RTR4 §22.2): the book's fixed, integer,
/// non-normalized directions. `Kdop6` uses the 3 axes; `Kdop14` adds the 4 cube diagonals
/// `(1, ±1, ±1)`; `Kdop18` adds the 6 edge directions `(1, ±1, 0)`, `(1, 0, ±1)`, `(0, 1, ±1)` to
/// the axes; `Kdop26` has axes, diagonals and edge directions.
pub const KDOP_DIAGONALS: [[Real; 3]; 4] = [
    [1.0, 1.0, 1.0],
    [1.0, 1.0, -1.0],
    [1.0, -1.0, 1.0],
    [1.0, -1.0, -1.0],
];
/// The six edge directions of the 18- and 26-DOP.
pub const KDOP_EDGES: [[Real; 3]; 6] = [
    [1.0, 1.0, 0.0],
    [1.0, -1.0, 0.0],
    [1.0, 0.0, 1.0],
    [1.0, 0.0, -1.0],
    [0.0, 1.0, 1.0],
    [0.0, 1.0, -1.0],
];

/// A discrete oriented polytope with `N` slabs (`K = 2N` planes): for each fixed normal
/// `n_i` (see [`Kdop::normal`]) the interval `[min[i], max[i]]` of `n_i · x` over the volume
/// (RTR4 §22.2). Closed. Only `N` of 3, 7, 9 and 13 compile (the 6-, 14-, 18- and 26-DOP).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Kdop<const N: usize> {
    /// Lower end of each slab, `min over the volume of n_i · x`.
    pub min: [Real; N],
    /// Upper end of each slab.
    pub max: [Real; N],
}

/// The 6-DOP (an AABB in slab form).
pub type Kdop6 = Kdop<3>;
/// The 14-DOP: axes and cube diagonals.
pub type Kdop14 = Kdop<7>;
/// The 18-DOP: axes and edge directions.
pub type Kdop18 = Kdop<9>;
/// The 26-DOP: axes, diagonals and edge directions.
pub type Kdop26 = Kdop<13>;

impl<const N: usize> Kdop<N> {
    const SUPPORTED: () = assert!(
        N == 3 || N == 7 || N == 9 || N == 13,
        "k-DOP needs N = K/2 of 3, 7, 9 or 13"
    );

    /// `K`, the number of bounding planes (`2N`).
    pub const K: usize = 2 * N;

    /// The `i`-th slab normal (integer components, not normalized). `i` must be `< N`; a
    /// larger `i` returns the zero vector.
    #[inline]
    pub fn normal(i: usize) -> Vec3 {
        #[allow(clippy::let_unit_value)]
        let () = Self::SUPPORTED;
        let a = match (N, i) {
            (_, 0) => [1.0, 0.0, 0.0],
            (_, 1) => [0.0, 1.0, 0.0],
            (_, 2) => [0.0, 0.0, 1.0],
            (7 | 13, 3..=6) => KDOP_DIAGONALS[i - 3],
            (9, 3..=8) => KDOP_EDGES[i - 3],
            (13, 7..=12) => KDOP_EDGES[i - 7],
            _ => [0.0; 3],
        };
        Vec3::new(a[0], a[1], a[2])
    }

    /// All `N` slab normals.
    pub fn normals() -> [Vec3; N] {
        core::array::from_fn(Self::normal)
    }

    /// A k-DOP from its slab intervals; errors on non-finite values or `min > max`.
    pub fn new(min: [Real; N], max: [Real; N]) -> Result<Self, GeomError> {
        for i in 0..N {
            finite(min[i], "k-DOP min")?;
            finite(max[i], "k-DOP max")?;
            if min[i] > max[i] {
                return Err(GeomError::Inverted { what: "k-DOP" });
            }
        }
        Ok(Self { min, max })
    }

    /// The tightest k-DOP of a point set (each slab from the extreme projections). Errors on
    /// an empty or non-finite input. Rounding: each `n_i · p` is rounded once per product sum,
    /// so the slabs may be tighter than exact by a few ulps.
    pub fn from_points(points: &[Vec3]) -> Result<Self, GeomError> {
        if points.is_empty() {
            return Err(GeomError::Empty { what: "points" });
        }
        let normals = Self::normals();
        let mut min = [Real::INFINITY; N];
        let mut max = [Real::NEG_INFINITY; N];
        for &p in points {
            finite3(p, "point")?;
            for i in 0..N {
                let s = normals[i].dot(p);
                min[i] = min[i].min(s);
                max[i] = max[i].max(s);
            }
        }
        Ok(Self { min, max })
    }
}

/// A capsule: the points within `radius` of the segment `a`–`b` (a sphere-swept line, RTR4
/// §22.2). Closed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Capsule {
    /// First end of the core segment.
    pub a: Vec3,
    /// Second end of the core segment.
    pub b: Vec3,
    /// Radius around the segment.
    pub radius: Real,
}

impl Capsule {
    /// A capsule; errors on non-finite values or a negative radius (`a = b` is a sphere).
    pub fn new(a: Vec3, b: Vec3, radius: Real) -> Result<Self, GeomError> {
        finite3(a, "capsule a")?;
        finite3(b, "capsule b")?;
        finite(radius, "capsule radius")?;
        if radius < 0.0 {
            return Err(GeomError::Negative {
                what: "capsule radius",
            });
        }
        Ok(Self { a, b, radius })
    }
}

/// A lozenge: the points within `radius` of the rectangle `origin + s·e0 + t·e1`,
/// `s, t ∈ [0, 1]` (a sphere-swept rectangle, RTR4 §22.2). Closed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lozenge {
    /// One corner of the core rectangle.
    pub origin: Vec3,
    /// First edge of the rectangle.
    pub e0: Vec3,
    /// Second edge of the rectangle (perpendicular to `e0`).
    pub e1: Vec3,
    /// Radius around the rectangle.
    pub radius: Real,
}

impl Lozenge {
    /// A lozenge; errors on non-finite values, a negative radius, or edges that are not
    /// perpendicular within [`UNIT_TOLERANCE`] of their lengths' product.
    pub fn new(origin: Vec3, e0: Vec3, e1: Vec3, radius: Real) -> Result<Self, GeomError> {
        finite3(origin, "lozenge origin")?;
        finite3(e0, "lozenge e0")?;
        finite3(e1, "lozenge e1")?;
        finite(radius, "lozenge radius")?;
        if radius < 0.0 {
            return Err(GeomError::Negative {
                what: "lozenge radius",
            });
        }
        if e0.dot(e1).abs() > UNIT_TOLERANCE * e0.length() * e1.length() {
            return Err(GeomError::NotOrthonormal);
        }
        Ok(Self {
            origin,
            e0,
            e1,
            radius,
        })
    }
}

/// A triangle `v0, v1, v2` (closed). Its front face is the one from which the vertices appear
/// counter-clockwise: normal `(v1 − v0) × (v2 − v0)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Triangle {
    /// First vertex.
    pub v0: Vec3,
    /// Second vertex.
    pub v1: Vec3,
    /// Third vertex.
    pub v2: Vec3,
}

impl Triangle {
    /// A triangle; errors on non-finite vertices. A zero-area triangle is allowed (the
    /// queries document what they do with it; [`Triangle::is_degenerate`] tells).
    pub fn new(v0: Vec3, v1: Vec3, v2: Vec3) -> Result<Self, GeomError> {
        finite3(v0, "triangle v0")?;
        finite3(v1, "triangle v1")?;
        finite3(v2, "triangle v2")?;
        Ok(Self { v0, v1, v2 })
    }

    /// Like [`Triangle::new`], and errors on a zero-area triangle.
    pub fn new_nondegenerate(v0: Vec3, v1: Vec3, v2: Vec3) -> Result<Self, GeomError> {
        let t = Self::new(v0, v1, v2)?;
        if t.is_degenerate() {
            return Err(GeomError::Degenerate { what: "triangle" });
        }
        Ok(t)
    }

    /// The unnormalized normal `(v1 − v0) × (v2 − v0)`.
    #[inline]
    pub fn normal(&self) -> Vec3 {
        (self.v1 - self.v0).cross(self.v2 - self.v0)
    }

    /// True when the vertices are exactly collinear (exact predicate on the coordinates).
    pub fn is_degenerate(&self) -> bool {
        let (a, b, c) = (
            super::to_f64x3(self.v0),
            super::to_f64x3(self.v1),
            super::to_f64x3(self.v2),
        );
        let drop = |k: usize, p: [f64; 3]| -> [f64; 2] {
            match k {
                0 => [p[1], p[2]],
                1 => [p[0], p[2]],
                _ => [p[0], p[1]],
            }
        };
        (0..3).all(|k| crate::exact::orient2d(drop(k, a), drop(k, b), drop(k, c)) == 0)
    }

    /// The vertices as an array.
    #[inline]
    pub fn vertices(&self) -> [Vec3; 3] {
        [self.v0, self.v1, self.v2]
    }
}

/// A planar polygon of `n ≥ 3` vertices in order (closed region; convex, concave or
/// self-intersecting), with its supporting plane (RTR4 §22.9).
#[derive(Clone, Debug, PartialEq)]
pub struct Polygon {
    /// The vertices in order; the edge from the last back to the first closes it.
    pub vertices: Vec<Vec3>,
    /// The supporting plane; its normal sees the vertices counter-clockwise (for a simple
    /// polygon built by [`Polygon::new`]).
    pub plane: Plane,
}

impl Polygon {
    /// A polygon from its vertices; the plane comes from Newell's method. Errors on fewer than
    /// 3 vertices, non-finite values, a zero Newell normal (all collinear, or a figure whose
    /// signed areas cancel: give its plane with [`Polygon::with_plane`]), or vertices farther
    /// than `UNIT_TOLERANCE × size` from the plane.
    pub fn new(vertices: Vec<Vec3>) -> Result<Self, GeomError> {
        if vertices.len() < 3 {
            return Err(GeomError::TooFewVertices {
                got: vertices.len(),
            });
        }
        let mut n = Vec3::ZERO;
        let mut centroid = Vec3::ZERO;
        for (i, &p) in vertices.iter().enumerate() {
            finite3(p, "polygon vertex")?;
            let q = vertices[(i + 1) % vertices.len()];
            n += Vec3::new(
                (p.y - q.y) * (p.z + q.z),
                (p.z - q.z) * (p.x + q.x),
                (p.x - q.x) * (p.y + q.y),
            );
            centroid += p;
        }
        centroid /= vertices.len() as Real;
        let plane = Plane::from_point_normal(centroid, n)
            .map_err(|_| GeomError::Degenerate { what: "polygon" })?;
        Self::with_plane(vertices, plane)
    }

    /// A polygon with a given plane. Errors on fewer than 3 vertices, non-finite values, or
    /// vertices farther than `UNIT_TOLERANCE × size` from the plane.
    pub fn with_plane(vertices: Vec<Vec3>, plane: Plane) -> Result<Self, GeomError> {
        if vertices.len() < 3 {
            return Err(GeomError::TooFewVertices {
                got: vertices.len(),
            });
        }
        let plane = Plane::new(plane.normal, plane.d)?;
        let bounds = Aabb::from_points(&vertices)?;
        let size = (bounds.max - bounds.min)
            .max_element()
            .max(bounds.max.abs().max_element());
        let max_distance = vertices
            .iter()
            .map(|&p| plane.signed_distance(p).abs())
            .fold(0.0, Real::max);
        if max_distance > UNIT_TOLERANCE * size {
            return Err(GeomError::NotPlanar {
                max_distance: max_distance as f64,
            });
        }
        Ok(Self { vertices, plane })
    }
}

/// A convex polyhedron as the intersection of half-spaces `normal · x + d ≤ 0` (outward unit
/// normals, RTR4 §22.2), optionally with its vertices for the separating-axis tests.
#[derive(Clone, Debug, PartialEq)]
pub struct ConvexPolyhedron {
    /// The bounding planes, normals pointing out.
    pub planes: Vec<Plane>,
    /// The corner points, when known (needed by SAT and projections; empty when not).
    pub vertices: Vec<Vec3>,
    /// Edges as index pairs into `vertices`, when known.
    pub edges: Vec<[u32; 2]>,
}

impl ConvexPolyhedron {
    /// A polyhedron from planes alone. Errors on an empty list or a bad plane.
    pub fn from_planes(planes: Vec<Plane>) -> Result<Self, GeomError> {
        if planes.is_empty() {
            return Err(GeomError::Empty { what: "planes" });
        }
        for p in &planes {
            Plane::new(p.normal, p.d)?;
        }
        Ok(Self {
            planes,
            vertices: Vec::new(),
            edges: Vec::new(),
        })
    }

    /// The box as a polyhedron with its 6 planes, 8 corners and 12 edges.
    pub fn from_aabb(b: &Aabb) -> Self {
        Self::from_obb(&Obb::from_aabb(b))
    }

    /// The OBB as a polyhedron with its 6 planes, 8 corners and 12 edges.
    pub fn from_obb(b: &Obb) -> Self {
        let mut planes = Vec::with_capacity(6);
        for i in 0..3 {
            let n = b.axes[i];
            let c = n.dot(b.center);
            planes.push(Plane {
                normal: n,
                d: -(c + b.half[i]),
            });
            planes.push(Plane {
                normal: -n,
                d: c - b.half[i],
            });
        }
        let vertices: Vec<Vec3> = (0..8)
            .map(|k| {
                let s = |bit: usize| if k & (1 << bit) != 0 { 1.0 } else { -1.0 };
                b.center
                    + b.axes[0] * (s(0) * b.half.x)
                    + b.axes[1] * (s(1) * b.half.y)
                    + b.axes[2] * (s(2) * b.half.z)
            })
            .collect();
        let mut edges = Vec::with_capacity(12);
        for k in 0u32..8 {
            for bit in 0..3 {
                if k & (1 << bit) == 0 {
                    edges.push([k, k | (1 << bit)]);
                }
            }
        }
        Self {
            planes,
            vertices,
            edges,
        }
    }
}

/// A view frustum: six planes with outward normals, in the order left, right, bottom, top,
/// near, far, and its eight corners (RTR4 §22.14 context, §22.1 picking).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frustum {
    /// Left, right, bottom, top, near, far; normals point out of the frustum.
    pub planes: [Plane; 6],
    /// Corners: index bit 0 is x (0 left, 1 right), bit 1 y (bottom, top), bit 2 z (near, far).
    pub corners: [Vec3; 8],
}

/// The clip-space depth range a projection matrix maps to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DepthRange {
    /// OpenGL: `−w ≤ z ≤ w`.
    NegOneToOne,
    /// Direct3D, Vulkan, Metal, wgpu: `0 ≤ z ≤ w`.
    ZeroToOne,
}

impl Frustum {
    /// The frustum of a view-projection matrix (world → clip), whole screen.
    pub fn from_view_projection(m: Mat4, depth: DepthRange) -> Result<Self, GeomError> {
        Self::from_view_projection_rect(m, depth, [-1.0, -1.0], [1.0, 1.0])
    }

    /// The sub-frustum through a screen rectangle given in normalized device coordinates
    /// (`ndc_min`, `ndc_max` in `[−1, 1]²`, x right, y up): the volume a rectangle selection
    /// covers (RTR4 §22.1). Errors on a non-finite or singular matrix or an empty rectangle.
    pub fn from_view_projection_rect(
        m: Mat4,
        depth: DepthRange,
        ndc_min: [Real; 2],
        ndc_max: [Real; 2],
    ) -> Result<Self, GeomError> {
        if !m.is_finite() {
            return Err(GeomError::NonFinite {
                what: "view-projection matrix",
            });
        }
        for v in ndc_min.iter().chain(ndc_max.iter()) {
            finite(*v, "screen rectangle")?;
        }
        if !(ndc_min[0] < ndc_max[0] && ndc_min[1] < ndc_max[1]) {
            return Err(GeomError::Inverted {
                what: "screen rectangle",
            });
        }
        let r = |i: usize| m.row(i);
        let (r0, r1, r2, r3) = (r(0), r(1), r(2), r(3));
        let near_row = match depth {
            DepthRange::NegOneToOne => r3 + r2,
            DepthRange::ZeroToOne => r2,
        };
        // Each inside condition is `row · (p, 1) ≥ 0`; the outward plane is its negation.
        let inside = [
            r0 - r3 * ndc_min[0],
            r3 * ndc_max[0] - r0,
            r1 - r3 * ndc_min[1],
            r3 * ndc_max[1] - r1,
            near_row,
            r3 - r2,
        ];
        let mut planes = [Plane {
            normal: Vec3::X,
            d: 0.0,
        }; 6];
        for (plane, row) in planes.iter_mut().zip(inside) {
            *plane = Plane::new(-Vec3::new(row.x, row.y, row.z), -row.w).map_err(|_| {
                GeomError::BadMatrix {
                    why: "a frustum plane has a zero normal",
                }
            })?;
        }
        let inv = m.inverse();
        let ndc_z = match depth {
            DepthRange::NegOneToOne => [-1.0, 1.0],
            DepthRange::ZeroToOne => [0.0, 1.0],
        };
        let mut corners = [Vec3::ZERO; 8];
        for (k, c) in corners.iter_mut().enumerate() {
            let x = if k & 1 != 0 { ndc_max[0] } else { ndc_min[0] };
            let y = if k & 2 != 0 { ndc_max[1] } else { ndc_min[1] };
            let z = ndc_z[(k >> 2) & 1];
            let h = inv * <Mat4 as MatCol>::Col::new(x, y, z, 1.0);
            if !(h.w.abs() > 0.0) {
                return Err(GeomError::BadMatrix {
                    why: "a corner lies at infinity (far plane at infinity?)",
                });
            }
            *c = Vec3::new(h.x / h.w, h.y / h.w, h.z / h.w);
            if !c.is_finite() {
                return Err(GeomError::BadMatrix {
                    why: "singular or non-invertible matrix",
                });
            }
        }
        Ok(Self { planes, corners })
    }
}

/// The column vector type of each matrix twin (glam's `Vec4` / `DVec4`).
trait MatCol {
    type Col;
}
impl MatCol for glam::Mat4 {
    type Col = glam::Vec4;
}
impl MatCol for glam::DMat4 {
    type Col = glam::DVec4;
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ray_validation() {
        assert!(Ray::new(Vec3::ZERO, Vec3::ZERO).is_err());
        assert!(Ray::new(Vec3::ZERO, Vec3::new(Real::NAN, 0.0, 1.0)).is_err());
        assert!(Ray::with_interval(Vec3::ZERO, Vec3::X, 2.0, 1.0).is_err());
        let r = Ray::new(Vec3::ZERO, Vec3::X).unwrap();
        assert_eq!(r.parallel, [false, true, true]);
        assert!(r.any_parallel());
        assert_eq!(r.dir_len2(), 1.0);
    }

    #[test]
    fn ray_derived_fields() {
        let dirs = [
            Vec3::new(0.3, -1.7, 2.9),
            Vec3::new(1e-30, 5.0, -1e-20),
            Vec3::new(-0.0, 0.0, 3.0),
            Vec3::new(Real::MIN_POSITIVE, 1.0, 1.0),
            Vec3::new(1e20, -1e20, 7.0),
        ];
        for d in dirs {
            let r = Ray::new_unchecked(Vec3::ONE, d, 0.0, 1.0);
            assert_eq!(r.dir_len2().to_bits(), d.dot(d).to_bits(), "{d:?}");
            assert_eq!(r.any_parallel(), r.parallel.iter().any(|&p| p), "{d:?}");
            assert_eq!(
                r.parallel,
                [
                    !r.inv_dir.x.is_finite(),
                    !r.inv_dir.y.is_finite(),
                    !r.inv_dir.z.is_finite()
                ]
            );
        }
        assert!(!Ray::new(Vec3::ZERO, Vec3::ONE).unwrap().any_parallel());
        // The derived values fit in the padding: a ray is still four 16-byte vectors.
        if std::mem::size_of::<Real>() == 4 {
            assert_eq!(std::mem::size_of::<Ray>(), 64);
        }
    }

    #[test]
    fn kdop_normals() {
        assert_eq!(Kdop14::normals().len(), 7);
        assert_eq!(Kdop18::normal(3), Vec3::new(1.0, 1.0, 0.0));
        assert_eq!(Kdop26::normal(12), Vec3::new(0.0, 1.0, -1.0));
        let k = Kdop14::from_points(&[Vec3::ZERO, Vec3::ONE]).unwrap();
        assert_eq!(k.max[3], 3.0);
    }

    #[test]
    fn frustum_from_matrix() {
        let proj = Mat4::perspective_rh(1.0, 1.0, 0.5, 10.0);
        let f = Frustum::from_view_projection(proj, DepthRange::ZeroToOne).unwrap();
        // Origin-forward point inside, behind camera outside.
        let inside = Vec3::new(0.0, 0.0, -2.0);
        assert!(f.planes.iter().all(|p| p.signed_distance(inside) < 0.0));
        assert!(f.planes[4].signed_distance(Vec3::new(0.0, 0.0, 1.0)) > 0.0);
        for c in f.corners {
            assert!(f.planes.iter().all(|p| p.signed_distance(c) < 1e-3));
        }
    }
}
