//! The separating axis test for convex polyhedra (RTR4 §22.2), with temporal coherence
//! (§22.5, Gregorius): remember the axis that separated a pair last frame and try it first.
//!
//! Two convex polyhedra are disjoint exactly when some axis separates their projections, and
//! the axes worth trying are the face normals of each and the cross products of an edge of one
//! with an edge of the other. [`SatShape`] exposes those candidates for a shape plus its
//! projection onto an axis; [`overlap`] runs the whole set, [`overlap_cached`] starts from the
//! axis a [`SatCache`] remembers, and [`overlap_exact`] decides with exact arithmetic.
//!
//! ## The axis set
//! In order: the face normals of `a`, the face normals of `b`, then every
//! `edge(a) × edge(b)` (zero products are skipped). A triangle's "faces" are its normal and its
//! three in-plane edge normals `n × e`, so two coplanar triangles are decided too. When a shape
//! reports [`SatShape::maybe_low_dimensional`] (a segment or a point: a zero-area triangle, a
//! box flat on two axes), the set grows by the completion axes (coordinate axes, the edges
//! themselves, face × edge, `(e_a × e_b) × e_a`, `(e_a × e_b) × e_b`, edge × coordinate
//! axis) that separate the flat and collinear arrangements the book's set misses.
//!
//! ## Rounding
//! Every "separated" answer is certified: a projection computed in floating point is within
//! `SAT_TOL · |axis| · rounding_radius` of the exact projection of the exact set onto the same
//! (float) axis, so a gap wider than that bound is real; a float gap inside the bound is
//! re-checked exactly in rationals on that axis. So the tests never report "separated" when
//! the exact sets touch (closed sets). They may report "overlap" for sets apart by less than the
//! rounding of the axes themselves (a float cross product is not the exact one); the exact
//! sibling [`overlap_exact`] builds every axis exactly.

use super::super::geom::{Aabb, ConvexPolyhedron, Frustum, Obb, Triangle};
use super::super::{Real, Vec3};
use crate::exact::Rational;
use std::collections::HashMap;

// ---------------------------------------------------------------------------------------------
// Exact arithmetic with a floating-point filter, shared by this file and `frustum.rs`.
// ---------------------------------------------------------------------------------------------

/// A number type for formulas evaluated twice: first as [`Fe`] (an `f64` value with a rigorous
/// running error bound), then, only when the filter cannot decide a sign, as an exact
/// [`Rational`].
pub(crate) trait Num: Clone {
    /// The exact value of a finite float (callers check finiteness first).
    fn of(x: f64) -> Self;
    fn add(&self, o: &Self) -> Self;
    fn sub(&self, o: &Self) -> Self;
    fn mul(&self, o: &Self) -> Self;
    fn neg(&self) -> Self;
    fn abs(&self) -> Self;
    fn min(&self, o: &Self) -> Self;
    fn max(&self, o: &Self) -> Self;
    /// The sign of the exact value, when certain (`None` when the filter cannot tell).
    fn sign(&self) -> Option<i8>;
}

/// Half an ulp of 1 in `f64`: the relative error of one rounding to nearest.
const U64: f64 = f64::EPSILON / 2.0;
/// Smallest positive subnormal: bounds the absolute error of a product that underflows.
const ETA64: f64 = 5e-324;

/// An `f64` value `v` with a bound `e` on its distance from the exact value of the expression
/// it approximates (running error analysis, Higham §3.3): `|v − exact| ≤ e`.
///
/// Each operation adds its own rounding, `u·|result|` (`u = 2⁻⁵³`, valid because
/// `|fl(x) − x| ≤ u·|fl(x)|` for round to nearest), plus `2⁻¹⁰⁷⁴` for a product that may have
/// underflowed (sums that underflow are exact). The bound itself is computed in rounded
/// arithmetic; [`Fe::sign`] inflates it by `1 + 10⁻⁹`, which covers the `(1 + u)^k` drift of up
/// to a million operations. Infinity or NaN anywhere makes the sign uncertain.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Fe {
    v: f64,
    e: f64,
}

impl Fe {
    /// The approximate value (for heuristics, never for a decision).
    #[inline(always)]
    pub(crate) fn approx(&self) -> f64 {
        self.v
    }
}

impl Num for Fe {
    #[inline(always)]
    fn of(x: f64) -> Self {
        Fe { v: x, e: 0.0 }
    }
    #[inline(always)]
    fn add(&self, o: &Self) -> Self {
        let v = self.v + o.v;
        Fe {
            v,
            e: self.e + o.e + U64 * v.abs(),
        }
    }
    #[inline(always)]
    fn sub(&self, o: &Self) -> Self {
        let v = self.v - o.v;
        Fe {
            v,
            e: self.e + o.e + U64 * v.abs(),
        }
    }
    #[inline(always)]
    fn mul(&self, o: &Self) -> Self {
        let v = self.v * o.v;
        let under = if v.abs() < f64::MIN_POSITIVE && self.v != 0.0 && o.v != 0.0 {
            ETA64
        } else {
            0.0
        };
        Fe {
            v,
            e: self.v.abs() * o.e + o.v.abs() * self.e + self.e * o.e + U64 * v.abs() + under,
        }
    }
    #[inline(always)]
    fn neg(&self) -> Self {
        Fe {
            v: -self.v,
            e: self.e,
        }
    }
    #[inline(always)]
    fn abs(&self) -> Self {
        Fe {
            v: self.v.abs(),
            e: self.e,
        }
    }
    #[inline(always)]
    fn min(&self, o: &Self) -> Self {
        Fe {
            v: self.v.min(o.v),
            e: self.e.max(o.e),
        }
    }
    #[inline(always)]
    fn max(&self, o: &Self) -> Self {
        Fe {
            v: self.v.max(o.v),
            e: self.e.max(o.e),
        }
    }
    #[inline(always)]
    fn sign(&self) -> Option<i8> {
        if !(self.v.is_finite() && self.e.is_finite()) {
            return None;
        }
        if self.e == 0.0 || self.v.abs() > self.e * (1.0 + 1e-9) {
            Some(if self.v > 0.0 {
                1
            } else if self.v < 0.0 {
                -1
            } else {
                0
            })
        } else {
            None
        }
    }
}

impl Num for Rational {
    #[inline]
    fn of(x: f64) -> Self {
        Rational::from_float(x).unwrap_or_else(|| Rational::from_integer(0.into()))
    }
    #[inline]
    fn add(&self, o: &Self) -> Self {
        self + o
    }
    #[inline]
    fn sub(&self, o: &Self) -> Self {
        self - o
    }
    #[inline]
    fn mul(&self, o: &Self) -> Self {
        self * o
    }
    #[inline]
    fn neg(&self) -> Self {
        -self
    }
    #[inline]
    fn abs(&self) -> Self {
        num_traits::Signed::abs(self)
    }
    #[inline]
    fn min(&self, o: &Self) -> Self {
        if self <= o {
            self.clone()
        } else {
            o.clone()
        }
    }
    #[inline]
    fn max(&self, o: &Self) -> Self {
        if self >= o {
            self.clone()
        } else {
            o.clone()
        }
    }
    #[inline]
    fn sign(&self) -> Option<i8> {
        Some(crate::exact::sign_rational(self))
    }
}

/// A 3-vector of [`Num`].
pub(crate) type N3<T> = [T; 3];

#[inline(always)]
pub(crate) fn n3<T: Num>(a: [f64; 3]) -> N3<T> {
    [T::of(a[0]), T::of(a[1]), T::of(a[2])]
}
#[inline(always)]
pub(crate) fn ndot<T: Num>(a: &N3<T>, b: &N3<T>) -> T {
    a[0].mul(&b[0]).add(&a[1].mul(&b[1])).add(&a[2].mul(&b[2]))
}
#[inline(always)]
pub(crate) fn ncross<T: Num>(a: &N3<T>, b: &N3<T>) -> N3<T> {
    [
        a[1].mul(&b[2]).sub(&a[2].mul(&b[1])),
        a[2].mul(&b[0]).sub(&a[0].mul(&b[2])),
        a[0].mul(&b[1]).sub(&a[1].mul(&b[0])),
    ]
}
#[inline(always)]
pub(crate) fn nsub<T: Num>(a: &N3<T>, b: &N3<T>) -> N3<T> {
    [a[0].sub(&b[0]), a[1].sub(&b[1]), a[2].sub(&b[2])]
}
#[inline(always)]
pub(crate) fn nadd<T: Num>(a: &N3<T>, b: &N3<T>) -> N3<T> {
    [a[0].add(&b[0]), a[1].add(&b[1]), a[2].add(&b[2])]
}
#[inline(always)]
pub(crate) fn nscale<T: Num>(a: &N3<T>, s: &T) -> N3<T> {
    [a[0].mul(s), a[1].mul(s), a[2].mul(s)]
}

/// True when every component is finite.
#[inline(always)]
pub(crate) fn finite3(a: [f64; 3]) -> bool {
    a[0].is_finite() && a[1].is_finite() && a[2].is_finite()
}

// ---------------------------------------------------------------------------------------------
// The shape interface.
// ---------------------------------------------------------------------------------------------

/// Relative rounding bound of the projections: every [`SatShape::project`] of this module
/// returns endpoints within `γ₇ · (|axis| · rounding_radius)` of the exact projection of the
/// exact set (at most 7 roundings per term: the OBB's `L·c ± Σ hᵢ|L·aᵢ|`). The comparison
/// `hi_a + tol < lo_b` itself rounds by at most `u·(|hi_a| + tol)`, and `|hi_a|` is at most
/// `|axis| · rounding_radius`; `8ε = 16u ≥ γ₇ + 2u` with room for the rounding of `tol`.
pub const SAT_TOL: Real = 8.0 * Real::EPSILON;

/// A convex shape for the separating axis test: its candidate axes and its projection.
///
/// Implemented for [`Aabb`], [`Obb`], [`Triangle`], [`ConvexPolyhedron`] (the convex hull of
/// its `vertices`; its `planes` give the face normals) and [`Frustum`] (the hull of its 8
/// `corners`; its planes give the face normals, its 12 edges come from the corner indices).
/// An index out of range returns the zero vector, which the tests skip (RTR4 §22.2).
pub trait SatShape {
    /// Number of face-normal candidate axes.
    fn face_count(&self) -> usize;
    /// The `i`-th face normal (any length; zero when `i` is out of range).
    fn face_normal(&self, i: usize) -> Vec3;
    /// Number of edge directions.
    fn edge_count(&self) -> usize;
    /// The `i`-th edge direction (any length; zero when `i` is out of range).
    fn edge_direction(&self, i: usize) -> Vec3;
    /// The closed interval `(min, max)` of `axis · x` over the shape, computed in floating
    /// point within `γ₇ · (|axis| · rounding_radius())` of the exact interval of the exact set
    /// (see [`SAT_TOL`]).
    fn project(&self, axis: Vec3) -> (Real, Real);
    /// A componentwise non-negative vector `R` bounding the magnitudes that enter
    /// [`SatShape::project`]: `|axis · x| ≤ |axis| · R` for every point `x` used. Infinite
    /// when the shape is unknown (a polyhedron without vertices).
    fn rounding_radius(&self) -> Vec3;
    /// True when the shape may be a point or a segment (it may say true spuriously; that only
    /// adds axes). Then [`overlap`] also tests the completion axes.
    fn maybe_low_dimensional(&self) -> bool {
        false
    }
    /// The shape's exact data for [`overlap_exact`] and for re-checking a near-tie exactly;
    /// `None` for a shape without exact data (then no near-tie is resolved as "separated",
    /// and [`overlap_exact`] answers `true`, conservatively).
    fn exact_data(&self) -> Option<SatExactData> {
        None
    }
}

/// The exact description of a [`SatShape`] (a box, an oriented parallelepiped, a triangle or
/// the convex hull of points), with every float taken as the exact rational it is.
#[derive(Clone, Debug, PartialEq)]
pub struct SatExactData {
    kind: Kind,
}

#[derive(Clone, Debug, PartialEq)]
enum Kind {
    Aabb {
        lo: [f64; 3],
        hi: [f64; 3],
    },
    Obb {
        c: [f64; 3],
        a: [[f64; 3]; 3],
        h: [f64; 3],
    },
    Triangle([[f64; 3]; 3]),
    Points(Vec<[f64; 3]>),
}

#[inline(always)]
fn f64x3(v: Vec3) -> [f64; 3] {
    super::super::to_f64x3(v)
}

#[inline(always)]
fn unit(i: usize) -> Vec3 {
    match i {
        0 => Vec3::X,
        1 => Vec3::Y,
        2 => Vec3::Z,
        _ => Vec3::ZERO,
    }
}

/// Min and max of `axis · p` over points; `(+∞, −∞)` for none.
#[inline]
fn project_points(points: &[Vec3], axis: Vec3) -> (Real, Real) {
    let mut lo = Real::INFINITY;
    let mut hi = Real::NEG_INFINITY;
    for &p in points {
        let s = axis.dot(p);
        // NaN propagates to an interval that separates nothing.
        if s.is_nan() {
            return (Real::NAN, Real::NAN);
        }
        lo = lo.min(s);
        hi = hi.max(s);
    }
    (lo, hi)
}

/// The componentwise largest magnitude, poisoned to NaN by any NaN or infinity (`max` alone
/// would drop a NaN, and a finite radius could then certify a separation of NaN data).
#[inline]
fn abs_max(points: &[Vec3]) -> Vec3 {
    let (m, s) = points.iter().fold((Vec3::ZERO, Vec3::ZERO), |(m, s), &p| {
        (m.max(p.abs()), s + p)
    });
    m + s * 0.0
}

#[inline(always)]
fn inf_norm(v: Vec3) -> Real {
    v.abs().max_element()
}

/// True when the points may be collinear (or fewer than 3): a float test with slack of 16ε on
/// the cross products, so exactly collinear input always says true.
fn maybe_collinear(points: &[Vec3]) -> bool {
    let Some(&p0) = points.first() else {
        return true;
    };
    if points.len() <= 2 {
        return true;
    }
    let mut far = p0;
    let mut far_d = 0.0;
    for &p in points {
        let d = inf_norm(p - p0);
        if !(d <= far_d) {
            far_d = d;
            far = p;
        }
    }
    let e = far - p0;
    points.iter().all(|&p| {
        let q = p - p0;
        let c = q.cross(e);
        !(inf_norm(c) > 16.0 * Real::EPSILON * inf_norm(q) * far_d)
    })
}

impl SatShape for Aabb {
    #[inline]
    fn face_count(&self) -> usize {
        3
    }
    #[inline]
    fn face_normal(&self, i: usize) -> Vec3 {
        unit(i)
    }
    #[inline]
    fn edge_count(&self) -> usize {
        3
    }
    #[inline]
    fn edge_direction(&self, i: usize) -> Vec3 {
        unit(i)
    }
    /// `Σ min(Lᵢ·minᵢ, Lᵢ·maxᵢ)` and the same with max (γ₃). An inverted box (`min > max` on
    /// an axis, public fields) is the box spanned by its two corners.
    #[inline]
    fn project(&self, axis: Vec3) -> (Real, Real) {
        let a = axis * self.min;
        let b = axis * self.max;
        (a.min(b).element_sum(), a.max(b).element_sum())
    }
    #[inline]
    fn rounding_radius(&self) -> Vec3 {
        // `+ (min + max)·0` turns a NaN or infinity into NaN (`max` would drop a NaN).
        self.min.abs().max(self.max.abs()) + (self.min + self.max) * 0.0
    }
    fn maybe_low_dimensional(&self) -> bool {
        let flat = (0..3).filter(|&i| !(self.max[i] > self.min[i])).count();
        flat >= 2
    }
    fn exact_data(&self) -> Option<SatExactData> {
        let (a, b) = (f64x3(self.min), f64x3(self.max));
        if !(finite3(a) && finite3(b)) {
            return None;
        }
        Some(SatExactData {
            kind: Kind::Aabb {
                lo: [a[0].min(b[0]), a[1].min(b[1]), a[2].min(b[2])],
                hi: [a[0].max(b[0]), a[1].max(b[1]), a[2].max(b[2])],
            },
        })
    }
}

impl SatShape for Obb {
    #[inline]
    fn face_count(&self) -> usize {
        3
    }
    /// The axes (exact face normals of an orthonormal box; for float axes that are only
    /// nearly orthogonal, the true normals `aⱼ × aₖ` differ by rounding, which can only make
    /// the test say "overlap", never "separated", wrongly).
    #[inline]
    fn face_normal(&self, i: usize) -> Vec3 {
        self.axes.get(i).copied().unwrap_or(Vec3::ZERO)
    }
    #[inline]
    fn edge_count(&self) -> usize {
        3
    }
    #[inline]
    fn edge_direction(&self, i: usize) -> Vec3 {
        self.axes.get(i).copied().unwrap_or(Vec3::ZERO)
    }
    /// `L·c ± Σ |hᵢ|·|L·aᵢ|` (γ₇). Negative half-lengths (public fields) count as their
    /// absolute values.
    #[inline]
    fn project(&self, axis: Vec3) -> (Real, Real) {
        let p = axis.dot(self.center);
        let h = self.half.abs();
        let r = h.x * axis.dot(self.axes[0]).abs()
            + h.y * axis.dot(self.axes[1]).abs()
            + h.z * axis.dot(self.axes[2]).abs();
        (p - r, p + r)
    }
    #[inline]
    fn rounding_radius(&self) -> Vec3 {
        let h = self.half.abs();
        self.center.abs()
            + self.axes[0].abs() * h.x
            + self.axes[1].abs() * h.y
            + self.axes[2].abs() * h.z
    }
    fn maybe_low_dimensional(&self) -> bool {
        let flat = (0..3)
            .filter(|&i| !(self.half[i].abs() > 0.0) || self.axes[i] == Vec3::ZERO)
            .count();
        flat >= 2
    }
    fn exact_data(&self) -> Option<SatExactData> {
        let c = f64x3(self.center);
        let a = [
            f64x3(self.axes[0]),
            f64x3(self.axes[1]),
            f64x3(self.axes[2]),
        ];
        let h = f64x3(self.half.abs());
        if !(finite3(c) && finite3(h) && a.iter().all(|&v| finite3(v))) {
            return None;
        }
        Some(SatExactData {
            kind: Kind::Obb { c, a, h },
        })
    }
}

impl SatShape for Triangle {
    /// The normal and the three in-plane edge normals `n × eᵢ`.
    #[inline]
    fn face_count(&self) -> usize {
        4
    }
    #[inline]
    fn face_normal(&self, i: usize) -> Vec3 {
        let n = (self.v1 - self.v0).cross(self.v2 - self.v0);
        match i {
            0 => n,
            1..=3 => n.cross(self.edge_direction(i - 1)),
            _ => Vec3::ZERO,
        }
    }
    #[inline]
    fn edge_count(&self) -> usize {
        3
    }
    #[inline]
    fn edge_direction(&self, i: usize) -> Vec3 {
        match i {
            0 => self.v1 - self.v0,
            1 => self.v2 - self.v1,
            2 => self.v0 - self.v2,
            _ => Vec3::ZERO,
        }
    }
    #[inline]
    fn project(&self, axis: Vec3) -> (Real, Real) {
        let (a, b, c) = (axis.dot(self.v0), axis.dot(self.v1), axis.dot(self.v2));
        (a.min(b).min(c), a.max(b).max(c))
    }
    #[inline]
    fn rounding_radius(&self) -> Vec3 {
        abs_max(&[self.v0, self.v1, self.v2])
    }
    fn maybe_low_dimensional(&self) -> bool {
        let (e0, e1) = (self.v1 - self.v0, self.v2 - self.v0);
        let n = e0.cross(e1);
        !(inf_norm(n) > 16.0 * Real::EPSILON * inf_norm(e0) * inf_norm(e1))
    }
    fn exact_data(&self) -> Option<SatExactData> {
        let v = [f64x3(self.v0), f64x3(self.v1), f64x3(self.v2)];
        if !v.iter().all(|&p| finite3(p)) {
            return None;
        }
        Some(SatExactData {
            kind: Kind::Triangle(v),
        })
    }
}

/// The pair `(i, j)`, `i < j`, numbered `k` in row-major order over `n` items.
#[inline]
fn pair_of(mut k: usize, n: usize) -> Option<(usize, usize)> {
    for i in 0..n {
        let row = n - 1 - i;
        if k < row {
            return Some((i, i + 1 + k));
        }
        k -= row;
    }
    None
}

impl SatShape for ConvexPolyhedron {
    /// One per plane.
    #[inline]
    fn face_count(&self) -> usize {
        self.planes.len()
    }
    #[inline]
    fn face_normal(&self, i: usize) -> Vec3 {
        self.planes.get(i).map_or(Vec3::ZERO, |p| p.normal)
    }
    /// The listed `edges`; when none are listed, every pair of vertices (so the set is still
    /// complete, at quadratic cost).
    #[inline]
    fn edge_count(&self) -> usize {
        if self.edges.is_empty() {
            let n = self.vertices.len();
            n * n.saturating_sub(1) / 2
        } else {
            self.edges.len()
        }
    }
    #[inline]
    fn edge_direction(&self, i: usize) -> Vec3 {
        let v = |k: usize| self.vertices.get(k).copied();
        let pair = if self.edges.is_empty() {
            pair_of(i, self.vertices.len())
        } else {
            self.edges.get(i).map(|e| (e[0] as usize, e[1] as usize))
        };
        match pair.and_then(|(a, b)| Some((v(a)?, v(b)?))) {
            Some((a, b)) => b - a,
            None => Vec3::ZERO,
        }
    }
    /// Over `vertices`. Without vertices the extent is unknown: `(−∞, +∞)`, which nothing
    /// separates (the answer is "overlap", conservatively).
    #[inline]
    fn project(&self, axis: Vec3) -> (Real, Real) {
        if self.vertices.is_empty() {
            return (Real::NEG_INFINITY, Real::INFINITY);
        }
        project_points(&self.vertices, axis)
    }
    #[inline]
    fn rounding_radius(&self) -> Vec3 {
        if self.vertices.is_empty() {
            return Vec3::splat(Real::INFINITY);
        }
        abs_max(&self.vertices)
    }
    fn maybe_low_dimensional(&self) -> bool {
        maybe_collinear(&self.vertices)
    }
    fn exact_data(&self) -> Option<SatExactData> {
        if self.vertices.is_empty() {
            return None;
        }
        let v: Vec<[f64; 3]> = self.vertices.iter().map(|&p| f64x3(p)).collect();
        if !v.iter().all(|&p| finite3(p)) {
            return None;
        }
        Some(SatExactData {
            kind: Kind::Points(v),
        })
    }
}

impl SatShape for Frustum {
    /// The six plane normals.
    #[inline]
    fn face_count(&self) -> usize {
        6
    }
    #[inline]
    fn face_normal(&self, i: usize) -> Vec3 {
        self.planes.get(i).map_or(Vec3::ZERO, |p| p.normal)
    }
    /// The 12 edges between corners whose indices differ in one bit.
    #[inline]
    fn edge_count(&self) -> usize {
        12
    }
    #[inline]
    fn edge_direction(&self, i: usize) -> Vec3 {
        if i >= 12 {
            return Vec3::ZERO;
        }
        let bit = i / 4;
        let j = i % 4;
        // The j-th corner index with `bit` clear: insert a zero bit at position `bit`.
        let low = j & ((1 << bit) - 1);
        let high = (j >> bit) << (bit + 1);
        let k = high | low;
        self.corners[k | (1 << bit)] - self.corners[k]
    }
    #[inline]
    fn project(&self, axis: Vec3) -> (Real, Real) {
        project_points(&self.corners, axis)
    }
    #[inline]
    fn rounding_radius(&self) -> Vec3 {
        abs_max(&self.corners)
    }
    fn maybe_low_dimensional(&self) -> bool {
        maybe_collinear(&self.corners)
    }
    fn exact_data(&self) -> Option<SatExactData> {
        let v: Vec<[f64; 3]> = self.corners.iter().map(|&p| f64x3(p)).collect();
        if !v.iter().all(|&p| finite3(p)) {
            return None;
        }
        Some(SatExactData {
            kind: Kind::Points(v),
        })
    }
}

impl<T: SatShape + ?Sized> SatShape for &T {
    fn face_count(&self) -> usize {
        (**self).face_count()
    }
    fn face_normal(&self, i: usize) -> Vec3 {
        (**self).face_normal(i)
    }
    fn edge_count(&self) -> usize {
        (**self).edge_count()
    }
    fn edge_direction(&self, i: usize) -> Vec3 {
        (**self).edge_direction(i)
    }
    fn project(&self, axis: Vec3) -> (Real, Real) {
        (**self).project(axis)
    }
    fn rounding_radius(&self) -> Vec3 {
        (**self).rounding_radius()
    }
    fn maybe_low_dimensional(&self) -> bool {
        (**self).maybe_low_dimensional()
    }
    fn exact_data(&self) -> Option<SatExactData> {
        (**self).exact_data()
    }
}

// ---------------------------------------------------------------------------------------------
// Exact data in a number type.
// ---------------------------------------------------------------------------------------------

enum XShape<T> {
    Aabb { lo: N3<T>, hi: N3<T> },
    Obb { c: N3<T>, a: [N3<T>; 3], h: N3<T> },
    Triangle([N3<T>; 3]),
    Points(Vec<N3<T>>),
}

impl<T: Num> XShape<T> {
    fn new(d: &SatExactData) -> Self {
        match &d.kind {
            Kind::Aabb { lo, hi } => XShape::Aabb {
                lo: n3(*lo),
                hi: n3(*hi),
            },
            Kind::Obb { c, a, h } => XShape::Obb {
                c: n3(*c),
                a: [n3(a[0]), n3(a[1]), n3(a[2])],
                h: n3(*h),
            },
            Kind::Triangle(v) => XShape::Triangle([n3(v[0]), n3(v[1]), n3(v[2])]),
            Kind::Points(v) => XShape::Points(v.iter().map(|&p| n3(p)).collect()),
        }
    }

    /// Exact projection interval onto `l`.
    fn project(&self, l: &N3<T>) -> (T, T) {
        match self {
            XShape::Aabb { lo, hi } => {
                let mut mn = T::of(0.0);
                let mut mx = T::of(0.0);
                for i in 0..3 {
                    let a = l[i].mul(&lo[i]);
                    let b = l[i].mul(&hi[i]);
                    mn = mn.add(&a.min(&b));
                    mx = mx.add(&a.max(&b));
                }
                (mn, mx)
            }
            XShape::Obb { c, a, h } => {
                let p = ndot(l, c);
                let mut r = T::of(0.0);
                for i in 0..3 {
                    r = r.add(&h[i].mul(&ndot(l, &a[i]).abs()));
                }
                (p.sub(&r), p.add(&r))
            }
            XShape::Triangle(v) => points_interval(v, l),
            XShape::Points(v) => points_interval(v, l),
        }
    }

    /// Exact face normals: complete for the shape's hull.
    fn faces(&self) -> Vec<N3<T>> {
        match self {
            XShape::Aabb { .. } => (0..3).map(|i| unit_n(i)).collect(),
            XShape::Obb { a, .. } => vec![
                ncross(&a[1], &a[2]),
                ncross(&a[2], &a[0]),
                ncross(&a[0], &a[1]),
            ],
            XShape::Triangle(v) => {
                let e = tri_edges(v);
                let n = ncross(&e[0], &nsub(&v[2], &v[0]));
                let mut out = vec![n.clone()];
                for ei in &e {
                    out.push(ncross(&n, ei));
                }
                out
            }
            XShape::Points(v) => {
                let mut out = Vec::new();
                for i in 0..v.len() {
                    for j in i + 1..v.len() {
                        for k in j + 1..v.len() {
                            out.push(ncross(&nsub(&v[j], &v[i]), &nsub(&v[k], &v[i])));
                        }
                    }
                }
                out
            }
        }
    }

    /// Exact edge directions: complete for the shape's hull.
    fn dirs(&self) -> Vec<N3<T>> {
        match self {
            XShape::Aabb { .. } => (0..3).map(|i| unit_n(i)).collect(),
            XShape::Obb { a, .. } => a.to_vec(),
            XShape::Triangle(v) => tri_edges(v).to_vec(),
            XShape::Points(v) => {
                let mut out = Vec::new();
                for i in 0..v.len() {
                    for j in i + 1..v.len() {
                        out.push(nsub(&v[j], &v[i]));
                    }
                }
                out
            }
        }
    }

    /// Vectors whose span is the direction space of the shape's affine hull.
    fn span(&self) -> Vec<N3<T>> {
        match self {
            XShape::Aabb { lo, hi } => (0..3)
                .map(|i| {
                    let mut u = unit_n::<T>(i);
                    u[i] = hi[i].sub(&lo[i]);
                    u
                })
                .collect(),
            XShape::Obb { a, h, .. } => (0..3).map(|i| nscale(&a[i], &h[i])).collect(),
            XShape::Triangle(v) => vec![nsub(&v[1], &v[0]), nsub(&v[2], &v[0])],
            XShape::Points(v) => v.iter().skip(1).map(|p| nsub(p, &v[0])).collect(),
        }
    }
}

fn unit_n<T: Num>(i: usize) -> N3<T> {
    let mut u = [T::of(0.0), T::of(0.0), T::of(0.0)];
    if i < 3 {
        u[i] = T::of(1.0);
    }
    u
}

fn tri_edges<T: Num>(v: &[N3<T>; 3]) -> [N3<T>; 3] {
    [nsub(&v[1], &v[0]), nsub(&v[2], &v[1]), nsub(&v[0], &v[2])]
}

fn points_interval<T: Num>(v: &[N3<T>], l: &N3<T>) -> (T, T) {
    let mut it = v.iter().map(|p| ndot(l, p));
    let Some(first) = it.next() else {
        return (T::of(0.0), T::of(0.0));
    };
    let (mut lo, mut hi) = (first.clone(), first);
    for s in it {
        lo = lo.min(&s);
        hi = hi.max(&s);
    }
    (lo, hi)
}

/// `Some(true)` when the vectors certainly span 3D, `Some(false)` when certainly not, `None`
/// when the filter cannot tell.
fn spans_3d<T: Num>(vs: &[N3<T>]) -> Option<bool> {
    let mut unsure = false;
    for i in 0..vs.len() {
        for j in i + 1..vs.len() {
            let c = ncross(&vs[i], &vs[j]);
            for vk in &vs[j + 1..] {
                match ndot(&c, vk).sign() {
                    Some(0) => {}
                    Some(_) => return Some(true),
                    None => unsure = true,
                }
            }
        }
    }
    if unsure {
        None
    } else {
        Some(false)
    }
}

fn is_flat(d: &SatExactData) -> bool {
    match spans_3d(&XShape::<Fe>::new(d).span()) {
        Some(s) => !s,
        None => !spans_3d(&XShape::<Rational>::new(d).span()).unwrap_or(true),
    }
}

/// The completion axes (see the module docs), from faces and edge directions of both shapes.
fn completion_axes<T: Num>(
    fa: &[N3<T>],
    fb: &[N3<T>],
    ea: &[N3<T>],
    eb: &[N3<T>],
    out: &mut Vec<N3<T>>,
) {
    for i in 0..3 {
        out.push(unit_n(i));
    }
    out.extend(ea.iter().cloned());
    out.extend(eb.iter().cloned());
    for f in fa.iter().chain(fb) {
        for e in ea.iter().chain(eb) {
            out.push(ncross(f, e));
        }
    }
    for x in ea {
        for y in eb {
            let m = ncross(x, y);
            out.push(ncross(&m, x));
            out.push(ncross(&m, y));
        }
    }
    for e in ea.iter().chain(eb) {
        for i in 0..3 {
            out.push(ncross(e, &unit_n(i)));
        }
    }
}

fn exact_axes<T: Num>(a: &XShape<T>, b: &XShape<T>, complete: bool) -> Vec<N3<T>> {
    let (fa, fb, ea, eb) = (a.faces(), b.faces(), a.dirs(), b.dirs());
    let mut out = Vec::with_capacity(fa.len() + fb.len() + ea.len() * eb.len());
    out.extend(fa.iter().cloned());
    out.extend(fb.iter().cloned());
    for x in &ea {
        for y in &eb {
            out.push(ncross(x, y));
        }
    }
    if complete {
        completion_axes(&fa, &fb, &ea, &eb, &mut out);
    }
    out
}

/// `Some(true)`: certainly separated on `l`; `Some(false)`: certainly not; `None`: unsure.
fn exact_gap<T: Num>(a: &XShape<T>, b: &XShape<T>, l: &N3<T>) -> Option<bool> {
    let (alo, ahi) = a.project(l);
    let (blo, bhi) = b.project(l);
    let g1 = blo.sub(&ahi).sign();
    let g2 = alo.sub(&bhi).sign();
    if g1 == Some(1) || g2 == Some(1) {
        return Some(true);
    }
    match (g1, g2) {
        (Some(_), Some(_)) => Some(false),
        _ => None,
    }
}

/// Exact: are the exact sets separated on the exact float axis `axis`?
fn exact_separated_on(a: &SatExactData, b: &SatExactData, axis: [f64; 3]) -> bool {
    if !finite3(axis) {
        return false;
    }
    let (fa, fb) = (XShape::<Fe>::new(a), XShape::<Fe>::new(b));
    match exact_gap(&fa, &fb, &n3(axis)) {
        Some(s) => s,
        None => {
            let (qa, qb) = (XShape::<Rational>::new(a), XShape::<Rational>::new(b));
            exact_gap(&qa, &qb, &n3(axis)).unwrap_or(false)
        }
    }
}

// ---------------------------------------------------------------------------------------------
// The float test.
// ---------------------------------------------------------------------------------------------

/// Which candidate axis separated a pair: the state a [`SatCache`] keeps between frames.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SatAxis {
    /// Face normal `i` of the first shape.
    FaceA(u32),
    /// Face normal `i` of the second shape.
    FaceB(u32),
    /// `edge_direction(i)` of the first × `edge_direction(j)` of the second.
    Edges(u32, u32),
    /// Completion axis `k` (only tested when a shape may be a point or a segment).
    Extra(u32),
}

#[inline]
fn sep_with<A: SatShape + ?Sized, B: SatShape + ?Sized>(
    a: &A,
    b: &B,
    axis: Vec3,
    radius: Vec3,
) -> bool {
    let (alo, ahi) = a.project(axis);
    let (blo, bhi) = b.project(axis);
    let tol = SAT_TOL * axis.abs().dot(radius) + Real::MIN_POSITIVE;
    if ahi + tol < blo || bhi + tol < alo {
        return true;
    }
    if !(ahi < blo || bhi < alo) {
        return false;
    }
    // A float gap inside the rounding bound: decide exactly on this (float) axis.
    match (a.exact_data(), b.exact_data()) {
        (Some(da), Some(db)) => exact_separated_on(&da, &db, f64x3(axis)),
        _ => false,
    }
}

/// True when the projections of `a` and `b` onto `axis` are disjoint closed intervals: an open
/// gap lies strictly between them (touching is not separated). RTR4 §22.2.
///
/// `axis` need not be unit length; the zero axis separates nothing. Never "separated" when the
/// exact projections of the exact sets onto this float axis touch or overlap: a float gap wider
/// than [`SAT_TOL`]`·|axis|·(R_a + R_b)` is certain, a narrower one is re-checked exactly in
/// rationals (shapes without exact data answer "not separated"). So the decision is exact for
/// the given float axis. NaN anywhere answers `false`.
pub fn separated_on_axis<A: SatShape + ?Sized, B: SatShape + ?Sized>(
    a: &A,
    b: &B,
    axis: Vec3,
) -> bool {
    sep_with(a, b, axis, a.rounding_radius() + b.rounding_radius())
}

#[inline]
fn extras_on<A: SatShape + ?Sized, B: SatShape + ?Sized>(a: &A, b: &B) -> bool {
    a.maybe_low_dimensional() || b.maybe_low_dimensional()
}

fn extra_count(fa: usize, fb: usize, na: usize, nb: usize) -> usize {
    3 + na + nb + (fa + fb) * (na + nb) + 2 * na * nb + 3 * (na + nb)
}

fn extra_axis<A: SatShape + ?Sized, B: SatShape + ?Sized>(a: &A, b: &B, k: usize) -> Vec3 {
    let (fa, fb, na, nb) = (
        a.face_count(),
        b.face_count(),
        a.edge_count(),
        b.edge_count(),
    );
    let face = |i: usize| {
        if i < fa {
            a.face_normal(i)
        } else {
            b.face_normal(i - fa)
        }
    };
    let edge = |i: usize| {
        if i < na {
            a.edge_direction(i)
        } else {
            b.edge_direction(i - na)
        }
    };
    let mut k = k;
    if k < 3 {
        return unit(k);
    }
    k -= 3;
    if k < na + nb {
        return edge(k);
    }
    k -= na + nb;
    let (nf, ne) = (fa + fb, na + nb);
    if k < nf * ne {
        return face(k / ne).cross(edge(k % ne));
    }
    k -= nf * ne;
    if k < 2 * na * nb {
        let p = k / 2;
        let (x, y) = (a.edge_direction(p / nb), b.edge_direction(p % nb));
        let m = x.cross(y);
        return if k.is_multiple_of(2) {
            m.cross(x)
        } else {
            m.cross(y)
        };
    }
    k -= 2 * na * nb;
    if k < 3 * ne {
        return edge(k / 3).cross(unit(k % 3));
    }
    Vec3::ZERO
}

/// The axis vector of a candidate for the current shapes; `None` when it is not in the
/// current axis set (index out of range, zero, or a completion axis while completions are off).
fn axis_vector<A: SatShape + ?Sized, B: SatShape + ?Sized>(
    a: &A,
    b: &B,
    ax: SatAxis,
) -> Option<Vec3> {
    let v = match ax {
        SatAxis::FaceA(i) if (i as usize) < a.face_count() => a.face_normal(i as usize),
        SatAxis::FaceB(i) if (i as usize) < b.face_count() => b.face_normal(i as usize),
        SatAxis::Edges(i, j) if (i as usize) < a.edge_count() && (j as usize) < b.edge_count() => a
            .edge_direction(i as usize)
            .cross(b.edge_direction(j as usize)),
        SatAxis::Extra(k)
            if extras_on(a, b)
                && (k as usize)
                    < extra_count(
                        a.face_count(),
                        b.face_count(),
                        a.edge_count(),
                        b.edge_count(),
                    ) =>
        {
            extra_axis(a, b, k as usize)
        }
        _ => return None,
    };
    if v == Vec3::ZERO {
        None
    } else {
        Some(v)
    }
}

/// The first axis of the candidate set (in the module's order) that separates `a` and `b`, or
/// `None` when none does (the shapes overlap, or touch). RTR4 §22.2.
///
/// Same rounding guarantee as [`separated_on_axis`]: a returned axis certainly separates the
/// exact sets.
pub fn separating_axis<A: SatShape + ?Sized, B: SatShape + ?Sized>(
    a: &A,
    b: &B,
) -> Option<SatAxis> {
    let r = a.rounding_radius() + b.rounding_radius();
    let (fa, fb) = (a.face_count(), b.face_count());
    for i in 0..fa {
        let n = a.face_normal(i);
        if n != Vec3::ZERO && sep_with(a, b, n, r) {
            return Some(SatAxis::FaceA(i as u32));
        }
    }
    for i in 0..fb {
        let n = b.face_normal(i);
        if n != Vec3::ZERO && sep_with(a, b, n, r) {
            return Some(SatAxis::FaceB(i as u32));
        }
    }
    let (na, nb) = (a.edge_count(), b.edge_count());
    for i in 0..na {
        let ea = a.edge_direction(i);
        for j in 0..nb {
            let l = ea.cross(b.edge_direction(j));
            if l != Vec3::ZERO && sep_with(a, b, l, r) {
                return Some(SatAxis::Edges(i as u32, j as u32));
            }
        }
    }
    if extras_on(a, b) {
        for k in 0..extra_count(fa, fb, na, nb) {
            let l = extra_axis(a, b, k);
            if l != Vec3::ZERO && sep_with(a, b, l, r) {
                return Some(SatAxis::Extra(k as u32));
            }
        }
    }
    None
}

/// Overlap of two closed convex shapes by the separating axis test: face normals of both, then
/// every edge × edge cross product (zero axes skipped), plus the completion axes for points and
/// segments (RTR4 §22.2; the 15-axis OBB/OBB test of §22.13.5 and the 13-axis triangle/box test
/// of §22.12 are instances).
///
/// Conservative: never `false` when the exact sets touch or overlap (see [`separated_on_axis`]).
/// It may say `true` for sets apart by less than the rounding of a float axis (a cross product
/// of nearly parallel edges, or OBB axes that are only nearly orthogonal); [`overlap_exact`]
/// has no such gap. A polyhedron without vertices overlaps everything; NaN answers `true`, and
/// so do coordinates so large that an axis or a projection overflows.
pub fn overlap<A: SatShape + ?Sized, B: SatShape + ?Sized>(a: &A, b: &B) -> bool {
    separating_axis(a, b).is_none()
}

/// The separating axis remembered for one pair of shapes between frames (RTR4 §22.5, temporal
/// coherence), with counters of how often it still separated.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SatCache {
    /// The axis that separated the pair the last time the full test ran; `None` after an
    /// overlap (or before the first test).
    pub last_axis: Option<SatAxis>,
    /// Calls answered by the cached axis alone.
    pub hits: u64,
    /// Calls that ran the full test.
    pub misses: u64,
}

impl SatCache {
    /// An empty cache.
    pub fn new() -> Self {
        Self::default()
    }
}

/// [`overlap`] with temporal coherence: tries the axis in `cache` first (objects that moved
/// little are usually still separated by it, RTR4 §22.5) and stores the axis the full test
/// finds (or `None` when the shapes overlap).
///
/// Always the same answer as [`overlap`]: the cached axis is used only while it belongs to the
/// current candidate set, and any axis of the set that separates makes [`overlap`] false too.
/// The cache is keyed to the order `(a, b)`; pass a pair in the same order every frame.
pub fn overlap_cached<A: SatShape + ?Sized, B: SatShape + ?Sized>(
    a: &A,
    b: &B,
    cache: &mut SatCache,
) -> bool {
    if let Some(ax) = cache.last_axis {
        if let Some(l) = axis_vector(a, b, ax) {
            if sep_with(a, b, l, a.rounding_radius() + b.rounding_radius()) {
                cache.hits += 1;
                return false;
            }
        }
    }
    cache.misses += 1;
    cache.last_axis = separating_axis(a, b);
    cache.last_axis.is_none()
}

/// A [`SatCache`] per pair of objects, keyed by the pair's ids `(a, b)` (ordered: `(1, 2)` and
/// `(2, 1)` are different pairs, since the cached axis names "first" and "second" shapes).
#[derive(Clone, Debug, Default)]
pub struct SatCacheMap {
    map: HashMap<(u32, u32), SatCache>,
}

impl SatCacheMap {
    /// An empty map.
    pub fn new() -> Self {
        Self::default()
    }

    /// [`overlap_cached`] with the cache of pair `id` (created on first use).
    pub fn overlap<A: SatShape + ?Sized, B: SatShape + ?Sized>(
        &mut self,
        id: (u32, u32),
        a: &A,
        b: &B,
    ) -> bool {
        overlap_cached(a, b, self.map.entry(id).or_default())
    }

    /// The cache of a pair, if it was tested.
    pub fn get(&self, id: (u32, u32)) -> Option<&SatCache> {
        self.map.get(&id)
    }

    /// Forgets a pair (for example when an object is removed).
    pub fn remove(&mut self, id: (u32, u32)) -> Option<SatCache> {
        self.map.remove(&id)
    }

    /// Forgets every pair.
    pub fn clear(&mut self) {
        self.map.clear();
    }

    /// Number of pairs held.
    pub fn len(&self) -> usize {
        self.map.len()
    }

    /// True when no pair is held.
    pub fn is_empty(&self) -> bool {
        self.map.is_empty()
    }

    /// Total `(hits, misses)` over every pair.
    pub fn stats(&self) -> (u64, u64) {
        self.map
            .values()
            .fold((0, 0), |(h, m), c| (h + c.hits, m + c.misses))
    }
}

/// Exact overlap of the closed convex hulls of two shapes' exact data (every float taken as
/// the rational it is). RTR4 §22.2.
///
/// Exact decision for [`Aabb`], [`Obb`] (the parallelepiped `c + Σ tᵢaᵢ`, `|tᵢ| ≤ |hᵢ|`, of
/// the float axes as given), [`Triangle`], [`ConvexPolyhedron`] (the hull of `vertices`) and
/// [`Frustum`] (the hull of `corners`), touching included: every axis is built exactly in
/// rationals: face normals exactly (for point hulls, every vertex triple), edge directions
/// exactly (for point hulls, every vertex pair), their cross products, and, when both shapes are
/// flat, the completion axes. Filtered: the float test first (its separations are certain), then
/// each axis in `f64` with a running error bound, and rationals only for the axes the bound
/// cannot decide. A shape without exact data (a polyhedron without vertices, non-finite values)
/// answers `true`.
pub fn overlap_exact<A: SatShape + ?Sized, B: SatShape + ?Sized>(a: &A, b: &B) -> bool {
    if separating_axis(a, b).is_some() {
        return false;
    }
    let (Some(da), Some(db)) = (a.exact_data(), b.exact_data()) else {
        return true;
    };
    !exact_separated(&da, &db)
}

/// Exact SAT on exact data: true when some axis of the complete set separates.
fn exact_separated(da: &SatExactData, db: &SatExactData) -> bool {
    let complete = is_flat(da) && is_flat(db);
    let (fa, fb) = (XShape::<Fe>::new(da), XShape::<Fe>::new(db));
    let axes = exact_axes(&fa, &fb, complete);
    let mut unsure = Vec::new();
    for (i, l) in axes.iter().enumerate() {
        match exact_gap(&fa, &fb, l) {
            Some(true) => return true,
            Some(false) => {}
            None => unsure.push(i),
        }
    }
    if unsure.is_empty() {
        return false;
    }
    let (qa, qb) = (XShape::<Rational>::new(da), XShape::<Rational>::new(db));
    let axes = exact_axes(&qa, &qb, complete);
    unsure
        .into_iter()
        .any(|i| axes.get(i).and_then(|l| exact_gap(&qa, &qb, l)) == Some(true))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fe_tracks_error() {
        let a = Fe::of(0.1);
        let b = Fe::of(0.2);
        let c = a.add(&b).sub(&Fe::of(0.3));
        // 0.1 + 0.2 − 0.3 is not exactly zero in rationals of the floats; the filter must
        // either certify the right sign or say unsure.
        let q = Rational::of(0.1)
            .add(&Rational::of(0.2))
            .sub(&Rational::of(0.3));
        if let Some(s) = c.sign() {
            assert_eq!(Some(s), q.sign());
        }
        assert_eq!(Fe::of(0.0).mul(&Fe::of(3.0)).sign(), Some(0));
        assert_eq!(Fe::of(f64::NAN).sign(), None);
    }

    #[test]
    fn frustum_edges_cover_all_bit_pairs() {
        let mut f = Frustum {
            planes: [super::super::super::geom::Plane {
                normal: Vec3::X,
                d: 0.0,
            }; 6],
            corners: [Vec3::ZERO; 8],
        };
        for k in 0..8 {
            f.corners[k] = Vec3::new(k as Real, 0.0, 0.0);
        }
        let mut seen = Vec::new();
        for i in 0..12 {
            let d = f.edge_direction(i).x as usize;
            assert!(d == 1 || d == 2 || d == 4);
            seen.push(d);
        }
        assert_eq!(seen.iter().filter(|&&d| d == 1).count(), 4);
        assert_eq!(seen.iter().filter(|&&d| d == 4).count(), 4);
    }

    #[test]
    fn pairs_enumerate() {
        let n = 5;
        let v: Vec<_> = (0..n * (n - 1) / 2)
            .map(|k| pair_of(k, n).unwrap())
            .collect();
        assert_eq!(v[0], (0, 1));
        assert_eq!(v[9], (3, 4));
        assert_eq!(pair_of(10, n), None);
    }
}
