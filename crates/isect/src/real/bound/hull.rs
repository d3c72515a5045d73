//! Convex hulls by Quickhull (RTR4 §22.3.3), exactly convex.
//!
//! [`quickhull`] builds the convex hull of a point set by the Quickhull algorithm of Barber,
//! Dobkin and Huhdanpaa: start from a tetrahedron, keep for every face the points strictly
//! outside it (its *conflict list*), and repeatedly add the farthest point of some face, which
//! replaces the faces it sees by a cone of new faces over their horizon.
//!
//! **Every decision is exact.** Each "is this point outside this face?" is the sign of the
//! orientation determinant of four input points, computed with a floating-point filter (a
//! static error bound per face) and, when the filter cannot decide, Shewchuk's adaptive exact
//! arithmetic (or rationals for `f64` inputs whose magnitudes span more than about 1e90). So
//! the hull is exactly convex for the stored coordinates: every input point lies on or behind
//! every face, and only *strictly* extreme points become vertices (a point inside a face or
//! on an edge of the hull, or a duplicate, is not a vertex). Flat, collinear and single-point
//! inputs give hulls of dimension 2, 1 and 0.
//!
//! The face planes ([`Hull::planes`]) are floating-point; they are rounded *outward* with a
//! proven bound, so every input point satisfies `normal · p + d ≤ 0` exactly for every plane
//! of a solid hull.

use super::super::geom::{ConvexPolyhedron, Plane};
use super::super::{Real, Vec3};
use super::measure::Measure;
use super::v3::{cross, dot, sub};
use super::BoundError;
use crate::exact::{rational, sign_rational, Rational};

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

/// The convex hull of `points` by Quickhull (RTR4 §22.3.3).
///
/// - `dim == 3`: `vertices` are the strictly extreme points (in input order), `faces` a closed
///   triangulated surface, counter-clockwise seen from outside, each edge shared by exactly
///   two faces (coplanar facets are triangulated with their own vertices only), and `planes`
///   one outward plane per face (faces of one flat facet share one plane).
/// - `dim == 2` (all points exactly coplanar, not collinear): `vertices` the convex polygon in
///   counter-clockwise order seen from the side `planes[0].normal` points to, `faces` a fan
///   `(0, i, i + 1)`, `planes[0]` the supporting plane.
/// - `dim == 1` (collinear): the two end points, lexicographically smallest first; `dim == 0`
///   (all equal): the one point. No faces or planes.
///
/// Duplicated points give one vertex, whose `input_index` is the smallest among them.
///
/// **Exact decision**: the vertex set, the faces and the dimension are those of the exact
/// convex hull of the stored coordinates (orientation signs by a floating-point filter with a
/// static error bound, then adaptive exact arithmetic; rationals for `f64` inputs whose
/// nonzero magnitudes span more than about 2^300). **Planes are approximate but
/// conservative** for `dim == 3`: the normal is the face normal rounded (within about
/// `8·ε + ε_Real` radians for a well-shaped face), and `d` is rounded outward by that error
/// times the diameter of the input's bounding box, so `normal · p + d ≤ 0` holds exactly for
/// every input point and every plane. For `dim == 2` the plane passes through the first vertex
/// up to rounding (points may be an ulp off it on either side).
///
/// Errors: [`BoundError::Empty`] for no points, [`BoundError::NonFinite`] for the first point
/// with a NaN or infinite coordinate, [`BoundError::TooMany`] above `u32::MAX` points, and
/// [`BoundError::Overflow`] when a padded plane offset is not finite (coordinates within a few
/// ulps of the largest finite value).
///
/// Cost: expected `O(n log h)` orientation tests for `n` points and `h` hull vertices.
pub fn quickhull(points: &[Vec3]) -> Result<Hull, BoundError> {
    build(points, PREFILTER_MIN)
}

/// [`quickhull`] without its interior-point prefilter: the same answer (bit for bit: the
/// output is canonical), computed by plain Quickhull from a tetrahedron over all points.
/// Slower on large inputs; kept so the prefilter can be checked against it (RTR4 §22.3.3).
///
/// **Exact decision**, with the same guarantees, errors and plane bounds as [`quickhull`].
pub fn quickhull_unfiltered(points: &[Vec3]) -> Result<Hull, BoundError> {
    build(points, usize::MAX)
}

/// [`quickhull`] with its prefilter tried from 1024 points on, instead of only on large
/// inputs: the same answer (bit for bit). For the tests, which check the prefilter on sets of
/// a few thousand points; not part of the supported API.
#[doc(hidden)]
pub fn quickhull_prefiltered(points: &[Vec3]) -> Result<Hull, BoundError> {
    build(points, 1024)
}

/// Inputs below this size skip the prefilter: measured on the shared meshes, it saves 10–28%
/// from about 30,000 points on and costs up to 35% on meshes of a few thousand points.
const PREFILTER_MIN: usize = 16384;
/// About this many points form the prefilter's sample.
const SAMPLE: usize = 512;

fn build(points: &[Vec3], prefilter_min: usize) -> Result<Hull, BoundError> {
    if points.is_empty() {
        return Err(BoundError::Empty);
    }
    if u32::try_from(points.len()).is_err() {
        return Err(BoundError::TooMany { got: points.len() });
    }
    let ctx = Ctx::new(points)?;
    let n = ctx.p.len();
    if ctx.robust && n >= prefilter_min {
        // A strided sample; when it spans a solid, its exact hull P (a polytope of input
        // points) seeds Quickhull, and the other points are located against P.
        let stride = n / SAMPLE;
        if let Start::Solid(t) = start(&ctx, (0..n).step_by(stride)) {
            let mut qh = Quickhull::new(&ctx);
            qh.init(t, (0..n).step_by(stride))?;
            qh.run()?;
            // A sample whose points are mostly hull vertices (points on a sphere) says the
            // prefilter would drop little and cost a walk per point: plain Quickhull then.
            // A closed triangulated hull with V vertices has 2V - 4 faces.
            let faces = qh.faces.iter().filter(|f| f.alive).count();
            let sampled = n.div_ceil(stride);
            if faces <= sampled {
                // All other points, located against the sample's hull.
                qh.distribute(1, stride)?;
                qh.run()?;
                return solid_hull(&ctx, points, qh);
            }
        }
    }
    match start(&ctx, 0..n) {
        Start::Point(i0) => Ok(Hull {
            dim: 0,
            vertices: vec![points[i0]],
            input_index: vec![i0 as u32],
            faces: Vec::new(),
            planes: Vec::new(),
        }),
        Start::Line(i0, i1) => Ok(Hull {
            dim: 1,
            vertices: vec![points[i0], points[i1]],
            input_index: vec![i0 as u32, i1 as u32],
            faces: Vec::new(),
            planes: Vec::new(),
        }),
        Start::Flat(t) => flat_hull(&ctx, points, t),
        Start::Solid(t) => {
            let mut qh = Quickhull::new(&ctx);
            qh.init(t, 0..n)?;
            qh.run()?;
            solid_hull(&ctx, points, qh)
        }
    }
}

/// How the points indexed by a set start a hull.
enum Start {
    /// All equal to this one (the smallest index).
    Point(usize),
    /// Collinear: the lexicographic extremes.
    Line(usize, usize),
    /// Coplanar: a non-collinear triple.
    Flat([usize; 3]),
    /// A non-coplanar quadruple.
    Solid([usize; 4]),
}

/// The starting simplex of the points `idx` (increasing indices): lexicographic extremes, the
/// point farthest from their line and the one farthest from that plane (float distances,
/// ties to the smallest index), each checked exactly, with an exact search when the float
/// choice is degenerate.
fn start<I: Iterator<Item = usize> + Clone>(ctx: &Ctx, idx: I) -> Start {
    let mut it = idx.clone();
    let Some(first) = it.next() else {
        return Start::Point(0);
    };
    // Lexicographic extremes (ties: the smallest index).
    let (mut i0, mut i1) = (first, first);
    for i in it {
        if lex_less(&ctx.p[i], &ctx.p[i0]) {
            i0 = i;
        }
        if lex_less(&ctx.p[i1], &ctx.p[i]) {
            i1 = i;
        }
    }
    if ctx.p[i0] == ctx.p[i1] {
        return Start::Point(i0);
    }

    // The point farthest from the line i0 i1 (by float distance), checked exactly.
    let d01 = sub(ctx.p[i1], ctx.p[i0]);
    let mut i2 = usize::MAX;
    let mut best = -1.0;
    for i in idx.clone() {
        let c = cross(sub(ctx.p[i], ctx.p[i0]), d01);
        let m = dot(c, c);
        if m > best {
            best = m;
            i2 = i;
        }
    }
    if i2 == usize::MAX || ctx.collinear(i0, i1, i2) {
        i2 = match idx.clone().find(|&i| !ctx.collinear(i0, i1, i)) {
            Some(i) => i,
            None => return Start::Line(i0, i1),
        };
    }

    // The point farthest from the plane i0 i1 i2, checked exactly.
    let base = ctx.plane_of(i0 as u32, i1 as u32, i2 as u32);
    let bv = [i0 as u32, i1 as u32, i2 as u32];
    let mut i3 = usize::MAX;
    let mut best = -1.0;
    for i in idx.clone() {
        let s = base.eval(&ctx.p[i]).abs();
        if s > best {
            best = s;
            i3 = i;
        }
    }
    if i3 == usize::MAX || ctx.side(&base, &bv, i3 as u32).0 == 0 {
        i3 = match idx.clone().find(|&i| ctx.side(&base, &bv, i as u32).0 != 0) {
            Some(i) => i,
            None => return Start::Flat([i0, i1, i2]),
        };
    }
    Start::Solid([i0, i1, i2, i3])
}

impl Hull {
    /// The solid hull as a [`ConvexPolyhedron`] (RTR4 §22.3.3 with §22.2's representation):
    /// one plane per flat facet (coplanar faces merged, decided exactly from the vertices), the
    /// hull's vertices, and its edges (those between faces of different facets; the diagonals
    /// inside a flat facet are left out). `None` unless `dim == 3` and the faces form a closed
    /// surface over `vertices` with one plane per face.
    ///
    /// The planes are [`Hull::planes`]' (conservative: every input point is exactly on or
    /// behind each); the coplanarity decision is exact.
    pub fn to_polyhedron(&self) -> Option<ConvexPolyhedron> {
        if self.dim != 3 || self.planes.len() != self.faces.len() || self.faces.is_empty() {
            return None;
        }
        let pts: Vec<Vec3> = self.vertices.clone();
        let ctx = Ctx::new(&pts).ok()?;
        let adj = edge_pairs(&self.faces, self.vertices.len())?;
        let mut uf = UnionFind::new(self.faces.len());
        let mut flat_edge = vec![false; adj.len()];
        for (k, e) in adj.iter().enumerate() {
            let f = self.faces.get(e.f as usize)?;
            let opp = self.faces.get(e.g as usize)?.get(e.g_opp as usize)?;
            let o = ctx.orient(f[0] as usize, f[1] as usize, f[2] as usize, *opp as usize);
            if o == 0 {
                uf.union(e.f as usize, e.g as usize);
                flat_edge[k] = true;
            }
        }
        let mut planes = Vec::new();
        let mut seen = vec![false; self.faces.len()];
        for f in 0..self.faces.len() {
            let r = uf.find(f);
            if !seen[r] {
                seen[r] = true;
                planes.push(*self.planes.get(f)?);
            }
        }
        let edges = adj
            .iter()
            .zip(&flat_edge)
            .filter(|(_, flat)| !**flat)
            .map(|(e, _)| [e.u, e.v])
            .collect();
        Some(ConvexPolyhedron {
            planes,
            vertices: self.vertices.clone(),
            edges,
        })
    }
}

/// Volume, surface area and mean width of the hull (RTR4 §22.4), computed in `f64` from the
/// vertices and faces and rounded once to `Real` (approximate: relative error a few ulps of
/// `f64` times the conditioning; `f32` results overflow to infinity or underflow to zero when
/// the true value is out of range).
///
/// - `dim == 3`: the enclosed volume, the surface area, and the mean width
///   `(1/4π) Σ_edges length × exterior dihedral angle` (diagonals inside flat facets have
///   angle zero).
/// - `dim == 2`: volume zero, area twice the polygon's (both sides), mean width a quarter of
///   the perimeter.
/// - `dim == 1`: volume and area zero, mean width half the length. `dim == 0`: all zero.
impl Measure for Hull {
    fn volume(&self) -> Real {
        if self.dim != 3 {
            return 0.0;
        }
        let v = self.v64();
        let Some(o) = v.first().copied() else {
            return 0.0;
        };
        let mut vol = 0.0f64;
        for f in &self.faces {
            let (Some(a), Some(b), Some(c)) = (
                v.get(f[0] as usize),
                v.get(f[1] as usize),
                v.get(f[2] as usize),
            ) else {
                continue;
            };
            vol += dot(sub(*a, o), cross(sub(*b, o), sub(*c, o)));
        }
        (vol / 6.0) as Real
    }

    fn area(&self) -> Real {
        let v = self.v64();
        let mut area = 0.0f64;
        for f in &self.faces {
            let (Some(a), Some(b), Some(c)) = (
                v.get(f[0] as usize),
                v.get(f[1] as usize),
                v.get(f[2] as usize),
            ) else {
                continue;
            };
            area += norm(cross(sub(*b, *a), sub(*c, *a))) * 0.5;
        }
        match self.dim {
            3 => area as Real,
            2 => (2.0 * area) as Real,
            _ => 0.0,
        }
    }

    fn mean_width(&self) -> Real {
        let v = self.v64();
        match self.dim {
            0 => 0.0,
            1 => match (v.first(), v.get(1)) {
                (Some(a), Some(b)) => (0.5 * norm(sub(*b, *a))) as Real,
                _ => 0.0,
            },
            2 => {
                let m = v.len();
                let per: f64 = (0..m).map(|i| norm(sub(v[(i + 1) % m], v[i]))).sum();
                (0.25 * per) as Real
            }
            _ => {
                let Some(adj) = edge_pairs(&self.faces, v.len()) else {
                    return Real::NAN;
                };
                let normal = |f: u32| -> [f64; 3] {
                    let t = self.faces[f as usize];
                    let (a, b, c) = (v[t[0] as usize], v[t[1] as usize], v[t[2] as usize]);
                    unit_cross(sub(b, a), sub(c, a))
                };
                let mut sum = 0.0f64;
                for e in &adj {
                    let (n1, n2) = (normal(e.f), normal(e.g));
                    let angle = norm(cross(n1, n2)).atan2(dot(n1, n2));
                    sum += norm(sub(v[e.v as usize], v[e.u as usize])) * angle;
                }
                (sum / (4.0 * std::f64::consts::PI)) as Real
            }
        }
    }
}

impl Hull {
    fn v64(&self) -> Vec<[f64; 3]> {
        self.vertices
            .iter()
            .map(|v| super::super::to_f64x3(*v))
            .collect()
    }
}

// ---------------------------------------------------------------------------------------------
// Small vector helpers on [f64; 3].

/// `|a_j b_k| + |a_k b_j|` per component: the magnitudes the cross product's terms carry.
#[inline(always)]
fn abs_cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        (a[1] * b[2]).abs() + (a[2] * b[1]).abs(),
        (a[2] * b[0]).abs() + (a[0] * b[2]).abs(),
        (a[0] * b[1]).abs() + (a[1] * b[0]).abs(),
    ]
}

/// Euclidean norm without overflow or underflow of the squares.
fn norm(a: [f64; 3]) -> f64 {
    let m = a[0].abs().max(a[1].abs()).max(a[2].abs());
    if !(m > 0.0) || !m.is_finite() {
        return m;
    }
    let s = [a[0] / m, a[1] / m, a[2] / m];
    m * dot(s, s).sqrt()
}

/// The unit vector along `a × b`, computed on rescaled inputs (no overflow); zero when the
/// cross product vanishes.
fn unit_cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    let scale = |v: [f64; 3]| {
        let m = v[0].abs().max(v[1].abs()).max(v[2].abs());
        if m > 0.0 && m.is_finite() {
            [v[0] / m, v[1] / m, v[2] / m]
        } else {
            v
        }
    };
    let c = cross(scale(a), scale(b));
    let l = norm(c);
    if l > 0.0 {
        [c[0] / l, c[1] / l, c[2] / l]
    } else {
        [0.0; 3]
    }
}

#[inline(always)]
fn lex_less(a: &[f64; 3], b: &[f64; 3]) -> bool {
    if a[0] != b[0] {
        return a[0] < b[0];
    }
    if a[1] != b[1] {
        return a[1] < b[1];
    }
    a[2] < b[2]
}

/// Half of `f64::EPSILON`: the unit roundoff of `f64`.
const U: f64 = f64::EPSILON * 0.5;
/// The unit roundoff of `Real`.
const U_REAL: f64 = Real::EPSILON as f64 * 0.5;
/// "No index".
const NONE: u32 = u32::MAX;
/// Longest walk of the prefilter before it tries every face.
const WALK: usize = 24;

/// `2^k` for `k` in `[-1022, 1023]`.
fn pow2(k: i32) -> f64 {
    f64::from_bits(((k + 1023) as u64) << 52)
}

/// Binary exponent of a finite positive float (floor of log2, within one for subnormals).
fn exponent(x: f64) -> i32 {
    let e = ((x.to_bits() >> 52) & 0x7ff) as i32;
    if e == 0 {
        -1074 + (64 - (x.to_bits() & ((1 << 52) - 1)).leading_zeros() as i32)
    } else {
        e - 1023
    }
}

// ---------------------------------------------------------------------------------------------
// Exact predicates on the input, scaled by a power of two.

/// A finite float as `m · 2^e` with `m` odd (or zero): `(m, e, top, nonzero)`, where
/// `top = e + bit length of |m|`. Branch-free.
#[inline(always)]
fn split(x: f64) -> (i64, i32, i32, bool) {
    let bits = x.to_bits();
    let be = ((bits >> 52) & 0x7ff) as i32;
    let frac = (bits & ((1u64 << 52) - 1)) as i64;
    let hidden = if be == 0 { 0 } else { 1i64 << 52 };
    let m0 = frac | hidden;
    // Subnormals share the exponent of the smallest normals; a zero's shift is capped at 62.
    let tz = (m0 | (1i64 << 62)).trailing_zeros();
    let mk = m0 >> tz;
    let ek = be.max(1) - 1075 + tz as i32;
    let top = ek + (64 - mk.leading_zeros() as i32);
    (if bits >> 63 == 1 { -mk } else { mk }, ek, top, m0 != 0)
}

/// A face's exact record for [`FaceInt::side`]: its first corner and its normal
/// `(b − a) × (c − a)` as integers over `2^lo`, when the nine coordinates are integers of
/// at most 40 bits over that power of two (`ok`).
#[derive(Clone, Copy, Debug)]
struct FaceInt {
    a: [i128; 3],
    n: [i128; 3],
    lo: i32,
    ok: bool,
}

impl FaceInt {
    fn new(a: [f64; 3], b: [f64; 3], c: [f64; 3]) -> FaceInt {
        let xs = [a[0], a[1], a[2], b[0], b[1], b[2], c[0], c[1], c[2]];
        let sp = xs.map(split);
        let (mut lo, mut hi) = (i32::MAX, i32::MIN);
        for &(_, e, top, nz) in &sp {
            lo = if nz { lo.min(e) } else { lo };
            hi = if nz { hi.max(top) } else { hi };
        }
        let ok = lo != i32::MAX && hi - lo <= 40;
        let mut v = [0i128; 9];
        if ok {
            for k in 0..9 {
                // Nonzero entries shift by 0..=40; a zero stays zero.
                v[k] = i128::from(sp[k].0.wrapping_shl((sp[k].1 - lo) as u32));
            }
        }
        let e1 = [v[3] - v[0], v[4] - v[1], v[5] - v[2]];
        let e2 = [v[6] - v[0], v[7] - v[1], v[8] - v[2]];
        // Differences take 41 bits, the products 82, the components 83.
        let n = [
            e1[1] * e2[2] - e1[2] * e2[1],
            e1[2] * e2[0] - e1[0] * e2[2],
            e1[0] * e2[1] - e1[1] * e2[0],
        ];
        FaceInt {
            a: [v[0], v[1], v[2]],
            n,
            lo,
            ok,
        }
    }

    /// Exact sign of `(d − a) · n` ([`Ctx::orient`] of the face's corners and `d`), or `None`
    /// when the twelve coordinates together are not integers of at most 40 bits over `2^lo`
    /// (then [`orient_int`]'s own test applies). The terms take 41 + 83 bits, their sum 126:
    /// no overflow.
    #[inline]
    fn side(&self, d: [f64; 3]) -> Option<i8> {
        if !self.ok {
            return None;
        }
        let sp = d.map(split);
        let mut fits = true;
        let mut w = [0i128; 3];
        for k in 0..3 {
            let (m, e, top, nz) = sp[k];
            fits &= !nz | ((e >= self.lo) & (top - self.lo <= 40));
            let shift = (e - self.lo).clamp(0, 63) as u32;
            w[k] = i128::from(if nz { m.wrapping_shl(shift) } else { 0 }) - self.a[k];
        }
        if !fits {
            return None;
        }
        let det = w[0] * self.n[0] + w[1] * self.n[1] + w[2] * self.n[2];
        Some(det.signum() as i8)
    }
}

/// Exact sign of `(d − a) · ((b − a) × (c − a))` in 128-bit integers when the twelve
/// coordinates are integers of at most 40 bits over one common power of two (typical of
/// `f32` data and of points exactly on a hull plane, where the float filter cannot decide);
/// `None` otherwise. Differences take 41 bits, the triple products 123, their sum 126: no
/// overflow.
fn orient_int(a: [f64; 3], b: [f64; 3], c: [f64; 3], d: [f64; 3]) -> Option<i8> {
    let xs = [
        a[0], a[1], a[2], b[0], b[1], b[2], c[0], c[1], c[2], d[0], d[1], d[2],
    ];
    let mut m = [0i64; 12];
    let mut e = [0i32; 12];
    let (mut lo, mut hi) = (i32::MAX, i32::MIN);
    // Written without data-dependent branches (selects only): this runs for every point
    // exactly on a hull plane.
    for k in 0..12 {
        let bits = xs[k].to_bits();
        let be = ((bits >> 52) & 0x7ff) as i32;
        let frac = (bits & ((1u64 << 52) - 1)) as i64;
        let hidden = if be == 0 { 0 } else { 1i64 << 52 };
        let m0 = frac | hidden;
        // Subnormals share the exponent of the smallest normals.
        let e0 = be.max(1) - 1075;
        // A zero has no bits (its shift is capped at 62; it then stays zero).
        let tz = (m0 | (1i64 << 62)).trailing_zeros();
        let mk = m0 >> tz;
        let ek = e0 + tz as i32;
        let nz = m0 != 0;
        let top = ek + (64 - mk.leading_zeros() as i32);
        lo = if nz { lo.min(ek) } else { lo };
        hi = if nz { hi.max(top) } else { hi };
        m[k] = if bits >> 63 == 1 { -mk } else { mk };
        e[k] = ek;
    }
    if lo == i32::MAX {
        return Some(0);
    }
    if hi - lo > 40 {
        return None;
    }
    let mut v = [0i64; 12];
    for k in 0..12 {
        // Nonzero entries shift by 0..=40; a zero stays zero whatever the (wrapped) shift.
        v[k] = m[k].wrapping_shl((e[k] - lo) as u32);
    }
    let w = |i: usize, j: usize| (v[i + j] - v[j]) as i128;
    let (e1x, e1y, e1z) = (w(3, 0), w(3, 1), w(3, 2));
    let (e2x, e2y, e2z) = (w(6, 0), w(6, 1), w(6, 2));
    let (wx, wy, wz) = (w(9, 0), w(9, 1), w(9, 2));
    let det =
        wx * (e1y * e2z - e1z * e2y) + wy * (e1z * e2x - e1x * e2z) + wz * (e1x * e2y - e1y * e2x);
    Some(det.signum() as i8)
}

/// The input in `f64`, scaled by an exact power of two so that every nonzero magnitude lies in
/// `[1e-45, 1e45]` where possible (orientation signs do not change under positive scaling).
/// There, the floating-point filter's error bound holds (no overflow, no underflow) and the
/// adaptive predicates are exact; otherwise `robust == false` and every sign is computed in
/// rationals.
struct Ctx {
    p: Vec<[f64; 3]>,
    robust: bool,
    /// Per-axis extent of the scaled points, rounded up.
    ext: [f64; 3],
    /// Per-axis largest magnitude of the scaled points.
    mag: [f64; 3],
    /// Diagonal of the scaled points' bounding box, rounded up.
    diam: f64,
    /// Corners of the scaled points' bounding box.
    lo: [f64; 3],
    hi: [f64; 3],
    /// Multiplies scaled lengths back to input units (an exact power of two).
    unscale: f64,
}

impl Ctx {
    fn new(points: &[Vec3]) -> Result<Self, BoundError> {
        let mut p = Vec::with_capacity(points.len());
        let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
        let mut min_nz = f64::INFINITY;
        for (index, v) in points.iter().enumerate() {
            let q = super::super::to_f64x3(*v);
            if !(q[0].is_finite() & q[1].is_finite() & q[2].is_finite()) {
                return Err(BoundError::NonFinite { index });
            }
            // Plain comparisons (the operands are finite: no NaN handling needed).
            for k in 0..3 {
                if q[k] < lo[k] {
                    lo[k] = q[k];
                }
                if q[k] > hi[k] {
                    hi[k] = q[k];
                }
                let a = q[k].abs();
                if a > 0.0 && a < min_nz {
                    min_nz = a;
                }
            }
            p.push(q);
        }
        let mut mag = [0.0f64; 3];
        for k in 0..3 {
            mag[k] = lo[k].abs().max(hi[k].abs());
        }
        let max_abs = mag[0].max(mag[1]).max(mag[2]);
        // Scale by a power of two only when the magnitudes leave [1e-45, 1e45] (never for
        // f32 input), centring them; rationals when even that does not fit.
        let (mut robust, mut scale) = (true, 1.0);
        if max_abs > 0.0 && !(max_abs <= 1e45 && min_nz >= 1e-45) {
            let k = -(exponent(max_abs) + exponent(min_nz)).div_euclid(2);
            if (-1022..=1023).contains(&k) {
                scale = pow2(k);
            }
            robust = max_abs * scale <= 1e45 && min_nz * scale >= 1e-45;
            if !robust {
                scale = 1.0;
            }
        }
        if scale != 1.0 {
            for q in &mut p {
                *q = [q[0] * scale, q[1] * scale, q[2] * scale];
            }
            for k in 0..3 {
                lo[k] *= scale;
                hi[k] *= scale;
                mag[k] *= scale;
            }
        }
        let up = 1.0 + 4.0 * U;
        let ext = [
            (hi[0] - lo[0]) * up,
            (hi[1] - lo[1]) * up,
            (hi[2] - lo[2]) * up,
        ];
        let diam = norm(ext) * up;
        Ok(Self {
            p,
            robust,
            ext,
            mag,
            diam,
            lo,
            hi,
            unscale: 1.0 / scale,
        })
    }

    /// Exact sign of `(d − a) · ((b − a) × (c − a))`: `1` when `d` is strictly outside (above)
    /// the counter-clockwise triangle `a b c`, `-1` inside, `0` coplanar.
    fn orient(&self, a: usize, b: usize, c: usize, d: usize) -> i8 {
        self.orient_xyz(self.p[a], self.p[b], self.p[c], self.p[d])
    }

    /// [`Ctx::orient`] on coordinates (any finite points in the scaled range).
    fn orient_xyz(&self, a: [f64; 3], b: [f64; 3], c: [f64; 3], d: [f64; 3]) -> i8 {
        if let Some(s) = orient_int(a, b, c, d) {
            s
        } else if self.robust {
            -crate::exact::orient3d(a, b, c, d)
        } else {
            let q = |v: [f64; 3]| v.map(|x| rational(x).unwrap_or_default());
            let (a, b, c, d) = (q(a), q(b), q(c), q(d));
            let e1 = [&b[0] - &a[0], &b[1] - &a[1], &b[2] - &a[2]];
            let e2 = [&c[0] - &a[0], &c[1] - &a[1], &c[2] - &a[2]];
            let w = [&d[0] - &a[0], &d[1] - &a[1], &d[2] - &a[2]];
            let n = [
                &e1[1] * &e2[2] - &e1[2] * &e2[1],
                &e1[2] * &e2[0] - &e1[0] * &e2[2],
                &e1[0] * &e2[1] - &e1[1] * &e2[0],
            ];
            let s: Rational = &w[0] * &n[0] + &w[1] * &n[1] + &w[2] * &n[2];
            sign_rational(&s)
        }
    }

    /// Exact sign of the `k`-component of `(b − a) × (c − a)`: the orientation of the three
    /// points projected along axis `k` (onto the axes `k + 1`, `k + 2`, cyclically).
    fn orient2(&self, a: usize, b: usize, c: usize, k: usize) -> i8 {
        let (i, j) = ((k + 1) % 3, (k + 2) % 3);
        let (a, b, c) = (self.p[a], self.p[b], self.p[c]);
        if self.robust {
            crate::exact::orient2d([a[i], a[j]], [b[i], b[j]], [c[i], c[j]])
        } else {
            let q = |x: f64| rational(x).unwrap_or_default();
            let s = (q(b[i]) - q(a[i])) * (q(c[j]) - q(a[j]))
                - (q(b[j]) - q(a[j])) * (q(c[i]) - q(a[i]));
            sign_rational(&s)
        }
    }

    /// Exactly collinear (or coincident) points.
    fn collinear(&self, a: usize, b: usize, c: usize) -> bool {
        (0..3).all(|k| self.orient2(a, b, c, k) == 0)
    }

    /// The filter record of the triangle `a b c`.
    #[inline]
    fn plane_of(&self, a: u32, b: u32, c: u32) -> FacePlane {
        self.plane_from(self.p[a as usize], self.p[b as usize], self.p[c as usize])
    }

    /// The filter record of the triangle `pa pb pc`: valid (its bound covers the rounding)
    /// for any three points and query inside the scaled points' bounding box.
    #[inline]
    fn plane_from(&self, pa: [f64; 3], pb: [f64; 3], pc: [f64; 3]) -> FacePlane {
        let e1 = sub(pb, pa);
        let e2 = sub(pc, pa);
        let n = cross(e1, e2);
        let off = dot(n, pa);
        let bound = if self.robust {
            // With A_i = |e1_j e2_k| + |e1_k e2_j|: the computed normal is within 4.1u A_i of
            // the exact cross product on each axis (two roundings of the differences, one
            // product, one subtraction), which moves s by at most 4.1u Σ A_i ext_i; the dot
            // products and the final subtraction round by at most 4.1u Σ |n_i| (|q_i| + |a_i|)
            // with |n_i| ≤ A_i and |q_i| ≤ mag_i. 5u covers both and the rounding of this
            // bound; nothing overflows or underflows in the scaled range.
            let m = abs_cross(e1, e2);
            5.0 * U
                * (m[0] * (self.ext[0] + self.mag[0] + pa[0].abs())
                    + m[1] * (self.ext[1] + self.mag[1] + pa[1].abs())
                    + m[2] * (self.ext[2] + self.mag[2] + pa[2].abs()))
        } else {
            f64::INFINITY
        };
        FacePlane { n, off, bound }
    }

    /// Exact side of point `p` against the face with record `pl` and vertices `v`, and the
    /// float value of the (unnormalized) signed distance.
    #[inline(always)]
    fn side(&self, pl: &FacePlane, v: &[u32; 3], p: u32) -> (i8, f64) {
        let s = pl.eval(&self.p[p as usize]);
        if s > pl.bound {
            (1, s)
        } else if s < -pl.bound {
            (-1, s)
        } else {
            (
                self.orient(v[0] as usize, v[1] as usize, v[2] as usize, p as usize),
                s,
            )
        }
    }

    /// The outward plane of the exact face through the scaled points `a b c` (counter-
    /// clockwise from outside) in input units, rounded to `Real`, its offset pushed outward so
    /// that every input point lies exactly on or behind it. `None` when the offset overflows.
    fn padded_plane(&self, a: u32, b: u32, c: u32) -> Option<Plane> {
        let pa = self.p[a as usize];
        let e1 = sub(self.p[b as usize], pa);
        let e2 = sub(self.p[c as usize], pa);
        let cr = cross(e1, e2);
        // |cr − C| ≤ 4.01u |A| for the exact cross product C of the exact differences;
        // 8u leaves room for the rounding of this bound.
        // In the scaled range (robust mode) the squares neither overflow nor underflow, so
        // the plain `sqrt(x · x)` (within 2.01u) serves; the rescaling `norm` otherwise.
        let nrm = |a: [f64; 3]| {
            if self.robust {
                dot(a, a).sqrt()
            } else {
                norm(a)
            }
        };
        let err = 8.0 * U * nrm(abs_cross(e1, e2));
        let len = nrm(cr);
        // Angle-like error of the computed direction against the exact unit normal N:
        // |x/|x| − X/|X|| ≤ 2|x − X| / |X| and |X| ≥ |x| − |x − X|.
        let (eta_dir, n64) = if self.robust && len > 2.0 * err && len.is_finite() {
            (
                2.0 * err / (len - err) * (1.0 + 8.0 * U),
                [cr[0] / len, cr[1] / len, cr[2] / len],
            )
        } else {
            // A thin face (or the rational mode, where the float cross product may overflow
            // or underflow): the exact cross product, scaled to at most one and rounded
            // (within 2 ulps per component), so the direction is within 16u of N.
            match self.exact_normal(a, b, c) {
                Some(m) => (16.0 * U, m),
                // Unreachable for a non-degenerate face; any unit vector is within 2 of N.
                None => (2.0, unit_cross(e1, e2)),
            }
        };
        let n = Vec3::new(n64[0] as Real, n64[1] as Real, n64[2] as Real);
        let nr = super::super::to_f64x3(n);
        // Normalization (~3.5u), then rounding to Real (u_Real per component).
        let eta = eta_dir + 6.0 * U + 1.01 * U_REAL;
        // For every point v: N·(v − a) ≤ 0 exactly, so n·v ≤ n·a + |n − N| |v − a|.
        let t = dot(nr, pa);
        let t_err = 4.0
            * U
            * (nr[0].abs() * pa[0].abs() + nr[1].abs() * pa[1].abs() + nr[2].abs() * pa[2].abs());
        let m = t + (t_err + eta * self.diam) * (1.0 + 4.0 * U);
        let m = m + 2.0 * U * m.abs() + f64::from_bits(1);
        // Back to input units (exact but for underflow, which the step down covers).
        let d = (-m * self.unscale).next_down();
        let mut dr = d as Real;
        if (dr as f64) > d {
            dr = dr.next_down();
        }
        if !dr.is_finite() || !n.is_finite() {
            return None;
        }
        Some(Plane { normal: n, d: dr })
    }
}

impl Ctx {
    /// The unit normal of the triangle `a b c` from its exact cross product (rationals).
    fn exact_normal(&self, a: u32, b: u32, c: u32) -> Option<[f64; 3]> {
        use num_traits::{Signed, ToPrimitive, Zero};
        let q = |v: [f64; 3]| v.map(|x| rational(x).unwrap_or_default());
        let (a, b, c) = (
            q(self.p[a as usize]),
            q(self.p[b as usize]),
            q(self.p[c as usize]),
        );
        let e1 = [&b[0] - &a[0], &b[1] - &a[1], &b[2] - &a[2]];
        let e2 = [&c[0] - &a[0], &c[1] - &a[1], &c[2] - &a[2]];
        let n = [
            &e1[1] * &e2[2] - &e1[2] * &e2[1],
            &e1[2] * &e2[0] - &e1[0] * &e2[2],
            &e1[0] * &e2[1] - &e1[1] * &e2[0],
        ];
        let m = n.iter().map(|x| x.abs()).max()?;
        if m.is_zero() {
            return None;
        }
        let s = n.map(|x| (x / &m).to_f64().unwrap_or(0.0));
        let l = norm(s);
        if !(l > 0.0) || !l.is_finite() {
            return None;
        }
        Some([s[0] / l, s[1] / l, s[2] / l])
    }
}

/// A face's filter record: `s = n · p − off` with `n = (b − a) × (c − a)` and `off = n · a`
/// in floats; the sign of `s` is the exact side when `|s| > bound`.
#[derive(Clone, Copy, Debug)]
struct FacePlane {
    n: [f64; 3],
    off: f64,
    bound: f64,
}

impl FacePlane {
    const ZERO: FacePlane = FacePlane {
        n: [0.0; 3],
        off: 0.0,
        bound: f64::INFINITY,
    };

    #[inline(always)]
    fn eval(&self, q: &[f64; 3]) -> f64 {
        q[0] * self.n[0] + q[1] * self.n[1] + q[2] * self.n[2] - self.off
    }
}

// ---------------------------------------------------------------------------------------------
// Flat input: a convex polygon by the monotone chain, exact in a projection.

fn flat_hull(ctx: &Ctx, points: &[Vec3], tri: [usize; 3]) -> Result<Hull, BoundError> {
    let [i0, i1, i2] = tri;
    // Project along the axis of the normal's largest component whose exact orientation is
    // nonzero (the projection is then one-to-one on the plane).
    let c = cross(sub(ctx.p[i1], ctx.p[i0]), sub(ctx.p[i2], ctx.p[i0]));
    let mut axes = [0usize, 1, 2];
    axes.sort_by(|&x, &y| c[y].abs().total_cmp(&c[x].abs()));
    let k = axes
        .into_iter()
        .find(|&k| ctx.orient2(i0, i1, i2, k) != 0)
        .unwrap_or(2);
    let (i, j) = ((k + 1) % 3, (k + 2) % 3);
    let mut order: Vec<u32> = (0..ctx.p.len() as u32).collect();
    order.sort_unstable_by(|&x, &y| {
        let (a, b) = (ctx.p[x as usize], ctx.p[y as usize]);
        a[i].partial_cmp(&b[i])
            .unwrap_or(std::cmp::Ordering::Equal)
            .then(a[j].partial_cmp(&b[j]).unwrap_or(std::cmp::Ordering::Equal))
            .then(x.cmp(&y))
    });
    // One point per position: the smallest index (first in the sorted run).
    order.dedup_by(|x, y| {
        let (a, b) = (ctx.p[*x as usize], ctx.p[*y as usize]);
        a[i] == b[i] && a[j] == b[j]
    });
    // Andrew's monotone chain, strict left turns only (collinear points are dropped).
    let mut hull: Vec<u32> = Vec::with_capacity(64);
    let turn = |h: &Vec<u32>, p: u32| -> bool {
        let m = h.len();
        m >= 2 && ctx.orient2(h[m - 2] as usize, h[m - 1] as usize, p as usize, k) <= 0
    };
    for &p in &order {
        while turn(&hull, p) {
            hull.pop();
        }
        hull.push(p);
    }
    let lower = hull.len() + 1;
    for &p in order.iter().rev().skip(1) {
        while hull.len() >= lower && turn(&hull, p) {
            hull.pop();
        }
        hull.push(p);
    }
    hull.pop(); // the first point again
    let m = hull.len();
    let vertices: Vec<Vec3> = hull.iter().map(|&v| points[v as usize]).collect();
    let faces: Vec<[u32; 3]> = (1..m.saturating_sub(1) as u32)
        .map(|t| [0, t, t + 1])
        .collect();
    // Supporting plane: the exact normal of the input triangle i0 i1 i2, turned to the side
    // from which the polygon (counter-clockwise in the projection along +k) is
    // counter-clockwise, rounded; through i0 up to rounding.
    let sigma = ctx.orient2(i0, i1, i2, k) as f64;
    let nrm = ctx
        .exact_normal(i0 as u32, i1 as u32, i2 as u32)
        .unwrap_or_else(|| {
            let p = |i: usize| super::super::to_f64x3(points[i]);
            unit_cross(sub(p(i1), p(i0)), sub(p(i2), p(i0)))
        });
    let nrm = nrm.map(|x| x * sigma);
    let normal = Vec3::new(nrm[0] as Real, nrm[1] as Real, nrm[2] as Real);
    let d = -(dot(
        super::super::to_f64x3(normal),
        super::super::to_f64x3(points[i0]),
    ));
    if !(d as Real).is_finite() {
        return Err(BoundError::Overflow {
            precision: precision_name(),
        });
    }
    Ok(Hull {
        dim: 2,
        vertices,
        input_index: hull,
        faces,
        planes: vec![Plane {
            normal,
            d: d as Real,
        }],
    })
}

fn precision_name() -> &'static str {
    if Real::EPSILON as f64 > 1e-10 {
        "f32"
    } else {
        "f64"
    }
}

// ---------------------------------------------------------------------------------------------
// Solid input: Quickhull with conflict lists.

#[derive(Clone, Copy, Debug)]
struct Face {
    /// Vertices, counter-clockwise from outside.
    v: [u32; 3],
    /// `nb[i]`: the face across the edge `v[i] → v[i + 1]`.
    nb: [u32; 3],
    /// First point of the conflict list (`NONE` when empty).
    head: u32,
    /// The conflict point of largest float distance (ties: smallest index).
    far: u32,
    far_s: f64,
    /// Visit mark of the visibility search, and its answer.
    stamp: u32,
    visible: bool,
    alive: bool,
}

struct Quickhull<'c> {
    ctx: &'c Ctx,
    faces: Vec<Face>,
    planes: Vec<FacePlane>,
    /// Per face, its exact integer record, valid where `has_int` says so (grown on demand:
    /// most faces never need one).
    ints: Vec<FaceInt>,
    has_int: Vec<bool>,
    free: Vec<u32>,
    /// Conflict lists: the next point after each point.
    next: Vec<u32>,
    /// During a step: the new face whose horizon edge starts at each horizon vertex.
    by_start: Vec<u32>,
    /// Faces that may have a nonempty conflict list.
    todo: Vec<u32>,
    visible: Vec<u32>,
    /// Horizon edges `(u, v, outer face, visible face)`.
    horizon: Vec<[u32; 4]>,
    new_faces: Vec<u32>,
    /// The planes of `new_faces`, in the same order (contiguous for [`Quickhull::assign`]).
    cone: Vec<FacePlane>,
    stamp: u32,
    /// The prefilter's interior point, once chosen (`Some(None)`: none found).
    centre: Option<Option<[f64; 3]>>,
}

impl<'c> Quickhull<'c> {
    fn new(ctx: &'c Ctx) -> Self {
        let n = ctx.p.len();
        Self {
            ctx,
            faces: Vec::with_capacity(256),
            planes: Vec::with_capacity(256),
            ints: Vec::new(),
            has_int: Vec::with_capacity(256),
            free: Vec::new(),
            next: vec![NONE; n],
            by_start: vec![NONE; n],
            todo: Vec::with_capacity(256),
            visible: Vec::with_capacity(64),
            horizon: Vec::with_capacity(64),
            new_faces: Vec::with_capacity(64),
            cone: Vec::with_capacity(64),
            stamp: 0,
            centre: None,
        }
    }

    fn add_face(&mut self, v: [u32; 3]) -> Result<u32, BoundError> {
        let face = Face {
            v,
            nb: [NONE; 3],
            head: NONE,
            far: NONE,
            far_s: f64::NEG_INFINITY,
            stamp: 0,
            visible: false,
            alive: true,
        };
        let pl = self.ctx.plane_of(v[0], v[1], v[2]);
        if let Some(f) = self.free.pop() {
            self.faces[f as usize] = face;
            self.planes[f as usize] = pl;
            self.has_int[f as usize] = false;
            Ok(f)
        } else {
            let f = self.faces.len();
            if f >= NONE as usize - 1 {
                return Err(BoundError::TooMany {
                    got: self.ctx.p.len(),
                });
            }
            self.faces.push(face);
            self.planes.push(pl);
            self.has_int.push(false);
            Ok(f as u32)
        }
    }

    #[inline(always)]
    fn push_conflict(&mut self, f: u32, p: u32, s: f64) {
        let face = &mut self.faces[f as usize];
        self.next[p as usize] = face.head;
        face.head = p;
        // Non-short-circuit tests and selects (this branch would be unpredictable).
        let better = (face.far == NONE) | (s > face.far_s) | ((s == face.far_s) & (p < face.far));
        face.far = if better { p } else { face.far };
        face.far_s = if better { s } else { face.far_s };
    }

    /// Copies the planes of `new_faces` into `cone`, for [`Quickhull::assign`].
    fn load_cone(&mut self) {
        self.cone.clear();
        for &f in &self.new_faces {
            self.cone.push(self.planes[f as usize]);
        }
    }

    /// Hands `p` to the conflict list of one of `new_faces` (whose planes are in `cone`) it is
    /// strictly outside of; false when it is outside none of them (exact).
    ///
    /// The float filters first, in order, up to the first face that certifies `p` outside
    /// (a function of the coordinates only, so copies of a point stay together); only when
    /// none does are the faces the filter cannot decide tried exactly, in order.
    #[inline(always)]
    fn assign(&mut self, p: u32) -> bool {
        let q = self.ctx.p[p as usize];
        let mut unsure = false;
        for (t, pl) in self.cone.iter().enumerate() {
            let s = pl.eval(&q);
            if s > pl.bound {
                if let Some(&f) = self.new_faces.get(t) {
                    self.push_conflict(f, p, s);
                    return true;
                }
            }
            // NaN (the rational mode's overflowing planes) is left unsure.
            unsure |= !(s < -pl.bound);
        }
        if unsure {
            for t in 0..self.cone.len() {
                let pl = self.cone[t];
                let s = pl.eval(&q);
                if !(s < -pl.bound) {
                    let f = self.new_faces[t];
                    if self.exact_side(f, p) > 0 {
                        self.push_conflict(f, p, s);
                        return true;
                    }
                }
            }
        }
        false
    }

    /// Exact sign of the orientation of face `f`'s corners and point `p` ([`Ctx::orient`]),
    /// through the face's integer record when the coordinates allow it. Out of line: the
    /// float filter decides most tests, and the callers' loops stay small.
    #[inline(never)]
    fn exact_side(&mut self, f: u32, p: u32) -> i8 {
        let ctx = self.ctx;
        let v = self.faces[f as usize].v;
        let fi = if self.has_int[f as usize] {
            self.ints[f as usize]
        } else {
            let fi = FaceInt::new(
                ctx.p[v[0] as usize],
                ctx.p[v[1] as usize],
                ctx.p[v[2] as usize],
            );
            if self.ints.len() <= f as usize {
                self.ints.resize(self.faces.len(), fi);
            }
            self.ints[f as usize] = fi;
            self.has_int[f as usize] = true;
            fi
        };
        match fi.side(ctx.p[p as usize]) {
            Some(s) => s,
            None => ctx.orient(v[0] as usize, v[1] as usize, v[2] as usize, p as usize),
        }
    }

    /// Links the faces in `new_faces` to each other by their shared edges (small sets only).
    fn link_all(&mut self) {
        let fs = self.new_faces.clone();
        for &f in &fs {
            for e in 0..3 {
                let (u, v) = (
                    self.faces[f as usize].v[e],
                    self.faces[f as usize].v[(e + 1) % 3],
                );
                for &g in &fs {
                    let gv = self.faces[g as usize].v;
                    for k in 0..3 {
                        if gv[k] == v && gv[(k + 1) % 3] == u {
                            self.faces[f as usize].nb[e] = g;
                        }
                    }
                }
            }
        }
    }

    /// Starts from the tetrahedron `t` (not coplanar) with the conflict lists of the points
    /// `pts` (the tetrahedron's own corners among them are skipped).
    fn init(&mut self, t: [usize; 4], pts: impl Iterator<Item = usize>) -> Result<(), BoundError> {
        let [a, b, c, d] = t.map(|x| x as u32);
        // Make `d` lie inside (below) the face `a b c`.
        let (b, c) = if self
            .ctx
            .orient(a as usize, b as usize, c as usize, d as usize)
            > 0
        {
            (c, b)
        } else {
            (b, c)
        };
        self.new_faces.clear();
        for v in [[a, b, c], [b, a, d], [a, c, d], [c, b, d]] {
            let f = self.add_face(v)?;
            self.new_faces.push(f);
        }
        self.link_all();
        self.load_cone();
        for p in pts {
            let p = p as u32;
            if p == a || p == b || p == c || p == d {
                continue;
            }
            self.assign(p);
        }
        self.todo.extend_from_slice(&[0, 1, 2, 3]);
        Ok(())
    }

    /// The prefilter: hands every point whose index is a multiple of `stride` but not of
    /// `done` (the multiples of `done` are in the hull P built so far) to a conflict list of
    /// P, or drops it.
    ///
    /// Each point is located in the cone over a face `f` of P from a point `c` strictly inside
    /// P, by a walk across the cones' side planes `(u, v, c)` from the last point's face
    /// (mesh vertices come in spatial order). When the float filter certifies the point
    /// strictly inside that cone and strictly below `f`, the point lies strictly inside the
    /// tetrahedron `c f` and so in the interior of P, a polytope of other input points: it
    /// is no hull vertex and is not a copy of one, and is dropped. When the point is (exactly)
    /// above `f` it joins `f`'s conflict list. Otherwise (the filter cannot place it, or the
    /// walk does not end) every face of P is tried exactly, as Quickhull's own assignment
    /// would. Only signs certified by the filter or computed exactly decide, so the hull is
    /// the exact one; a point on P's boundary that copies a vertex of P with a smaller index
    /// gives that vertex its index.
    fn distribute(&mut self, stride: usize, done: usize) -> Result<(), BoundError> {
        let ctx = self.ctx;
        let alive: Vec<u32> = (0..self.faces.len() as u32)
            .filter(|&f| self.faces[f as usize].alive)
            .collect();
        self.todo.clear();
        if self.centre.is_none() {
            // c: the mean of P's vertices (face corners, with repeats), kept in the box; it
            // stays strictly inside as the hull grows.
            let mut c = [0.0f64; 3];
            for &f in &alive {
                for v in self.faces[f as usize].v {
                    c = super::v3::add(c, ctx.p[v as usize]);
                }
            }
            let w = 1.0 / (3 * alive.len().max(1)) as f64;
            for (k, x) in c.iter_mut().enumerate() {
                *x = (*x * w).clamp(ctx.lo[k], ctx.hi[k]);
            }
            let inside = alive.iter().all(|&f| {
                let v = self.faces[f as usize].v.map(|x| ctx.p[x as usize]);
                ctx.orient_xyz(v[0], v[1], v[2], c) < 0
            });
            self.centre = Some(if inside { Some(c) } else { None });
        }
        let centre = self.centre.flatten();
        let mut side = Vec::new();
        if let Some(c) = centre {
            side.resize(self.faces.len(), [FacePlane::ZERO; 3]);
            for &f in &alive {
                let v = self.faces[f as usize].v.map(|x| ctx.p[x as usize]);
                side[f as usize] = [
                    ctx.plane_from(v[0], v[1], c),
                    ctx.plane_from(v[1], v[2], c),
                    ctx.plane_from(v[2], v[0], c),
                ];
            }
        }
        // Walks are short for points in spatial order; the cap bounds them otherwise.
        let cap = WALK;
        let mut cur = alive.first().copied().unwrap_or(0);
        let n = ctx.p.len();
        let mut p = 0;
        while p < n {
            let this = p;
            p += stride;
            if this % done == 0 {
                continue;
            }
            let q = &ctx.p[this];
            // The walk: Ok(face) when the point is certified inside the face's cone,
            // Err(face) where it stopped.
            let mut at = Err(cur);
            if centre.is_some() {
                let mut f = cur;
                for _ in 0..cap {
                    let sp = &side[f as usize];
                    let e = [sp[0].eval(q), sp[1].eval(q), sp[2].eval(q)];
                    let m = [e[0] + sp[0].bound, e[1] + sp[1].bound, e[2] + sp[2].bound];
                    // Cross the edge whose side plane the point is most certainly beyond.
                    let k = if m[0] <= m[1] && m[0] <= m[2] {
                        0
                    } else if m[1] <= m[2] {
                        1
                    } else {
                        2
                    };
                    if m[k] < 0.0 {
                        f = self.faces[f as usize].nb[k];
                        continue;
                    }
                    at = if e[0] > sp[0].bound && e[1] > sp[1].bound && e[2] > sp[2].bound {
                        Ok(f)
                    } else {
                        Err(f)
                    };
                    break;
                }
            }
            let p = this as u32;
            match at {
                Ok(f) => {
                    cur = f;
                    let (sgn, s) = ctx.side(&self.planes[f as usize], &self.faces[f as usize].v, p);
                    if sgn > 0 {
                        self.push_conflict(f, p, s);
                    }
                    // Otherwise in the closed tetrahedron c f, strictly inside its cone:
                    // inside P and no corner of it; dropped.
                }
                Err(f) => {
                    cur = f;
                    self.place_exactly(&alive, p, f);
                }
            }
        }
        self.todo.extend_from_slice(&alive);
        Ok(())
    }

    /// The prefilter's slow path for point `p`: into the conflict list of a face of P (those
    /// of `alive`) it is strictly outside of, trying `near` first, else dropped (it is in P);
    /// a copy of a vertex of P with a smaller index gives that vertex its index.
    fn place_exactly(&mut self, alive: &[u32], p: u32, near: u32) {
        let ctx = self.ctx;
        let q = ctx.p[p as usize];
        let fv = self.faces[near as usize].v;
        let copy = fv.into_iter().find(|&v| ctx.p[v as usize] == q);
        if copy.is_none() {
            let (sgn, s) = ctx.side(&self.planes[near as usize], &fv, p);
            if sgn > 0 {
                self.push_conflict(near, p, s);
                return;
            }
            // The float filter first (exact tests only where it cannot decide).
            let mut unsure = false;
            for &f in alive {
                let pl = &self.planes[f as usize];
                let s = pl.eval(&q);
                if s > pl.bound {
                    self.push_conflict(f, p, s);
                    return;
                }
                unsure |= s >= -pl.bound;
            }
            if unsure {
                for &f in alive {
                    let pl = &self.planes[f as usize];
                    let s = pl.eval(&q);
                    if s >= -pl.bound && ctx.side(pl, &self.faces[f as usize].v, p).0 > 0 {
                        self.push_conflict(f, p, s);
                        return;
                    }
                }
            }
        }
        // In P: a copy of one of its vertices with a smaller index renames it.
        let v = copy.or_else(|| {
            alive
                .iter()
                .flat_map(|&f| self.faces[f as usize].v)
                .find(|&v| ctx.p[v as usize] == q)
        });
        if let Some(v) = v.filter(|&v| p < v) {
            for &f in alive {
                for x in &mut self.faces[f as usize].v {
                    if *x == v {
                        *x = p;
                    }
                }
            }
        }
    }

    fn run(&mut self) -> Result<(), BoundError> {
        let mut at = 0;
        while at < self.todo.len() {
            let f0 = self.todo[at];
            at += 1;
            let face0 = self.faces[f0 as usize];
            if !face0.alive || face0.head == NONE {
                continue;
            }
            let eye = face0.far;
            self.add_point(f0, eye)?;
        }
        Ok(())
    }

    fn add_point(&mut self, f0: u32, eye: u32) -> Result<(), BoundError> {
        // The faces the eye sees (weakly: coplanar counts as visible, so that vertices made
        // non-extreme by the eye disappear), by a search over adjacency from f0.
        self.stamp = self.stamp.wrapping_add(1);
        if self.stamp == 0 {
            for f in &mut self.faces {
                f.stamp = 0;
            }
            self.stamp = 1;
        }
        let stamp = self.stamp;
        self.visible.clear();
        self.horizon.clear();
        {
            let f = &mut self.faces[f0 as usize];
            f.stamp = stamp;
            f.visible = true;
        }
        self.visible.push(f0);
        let mut i = 0;
        while i < self.visible.len() {
            let g = self.visible[i];
            i += 1;
            let gf = self.faces[g as usize];
            for k in 0..3 {
                let h = gf.nb[k];
                let hf = &self.faces[h as usize];
                let vis = if hf.stamp == stamp {
                    hf.visible
                } else {
                    let vis = self.ctx.side(&self.planes[h as usize], &hf.v, eye).0 >= 0;
                    let hf = &mut self.faces[h as usize];
                    hf.stamp = stamp;
                    hf.visible = vis;
                    if vis {
                        self.visible.push(h);
                    }
                    vis
                };
                if !vis {
                    self.horizon.push([gf.v[k], gf.v[(k + 1) % 3], h, g]);
                }
            }
        }
        // The cone of new faces over the horizon.
        self.new_faces.clear();
        for t in 0..self.horizon.len() {
            let [u, v, h, g] = self.horizon[t];
            let nf = self.add_face([u, v, eye])?;
            self.faces[nf as usize].nb[0] = h;
            let hf = &mut self.faces[h as usize];
            for j in 0..3 {
                let hit = (hf.nb[j] == g) & (hf.v[j] == v);
                hf.nb[j] = if hit { nf } else { hf.nb[j] };
            }
            self.by_start[u as usize] = nf;
            self.new_faces.push(nf);
        }
        for t in 0..self.new_faces.len() {
            let nf = self.new_faces[t];
            let v = self.faces[nf as usize].v[1];
            let g = self.by_start[v as usize];
            self.faces[nf as usize].nb[1] = g;
            self.faces[g as usize].nb[2] = nf;
        }
        // Hand the visible faces' conflict points to the new faces; points outside none of
        // them are inside the new hull (or on it) and are dropped.
        self.load_cone();
        let eye_at = self.ctx.p[eye as usize];
        let mut name = eye;
        for t in 0..self.visible.len() {
            let g = self.visible[t];
            let mut p = self.faces[g as usize].head;
            while p != NONE {
                let nxt = self.next[p as usize];
                if p != eye && !self.assign(p) && p < name && self.ctx.p[p as usize] == eye_at {
                    // A copy of the eye with a smaller index, in another conflict list (the
                    // prefilter's walk may part copies): the vertex takes the smaller index.
                    name = p;
                }
                p = nxt;
            }
            let gf = &mut self.faces[g as usize];
            gf.alive = false;
            gf.head = NONE;
            self.free.push(g);
        }
        for t in 0..self.new_faces.len() {
            let nf = self.new_faces[t];
            self.faces[nf as usize].v[2] = name;
            if self.faces[nf as usize].head != NONE {
                self.todo.push(nf);
            }
        }
        Ok(())
    }
}

/// Disjoint sets over face indices.
struct UnionFind {
    parent: Vec<usize>,
}

impl UnionFind {
    fn new(n: usize) -> Self {
        Self {
            parent: (0..n).collect(),
        }
    }
    fn find(&mut self, mut x: usize) -> usize {
        while self.parent[x] != x {
            self.parent[x] = self.parent[self.parent[x]];
            x = self.parent[x];
        }
        x
    }
    fn union(&mut self, a: usize, b: usize) {
        let (ra, rb) = (self.find(a), self.find(b));
        if ra != rb {
            self.parent[ra.max(rb)] = ra.min(rb);
        }
    }
}

/// An edge `u < v` shared by faces `f` (where it runs `u → v` or `v → u`) and `g`, with the
/// position in `g` of `g`'s vertex off the edge.
struct EdgePair {
    u: u32,
    v: u32,
    f: u32,
    g: u32,
    g_opp: u8,
}

/// The edges of a triangulated closed surface, each with its two faces. `None` when an index
/// is out of range, or some edge is not shared by exactly two consistently oriented faces.
fn edge_pairs(faces: &[[u32; 3]], nv: usize) -> Option<Vec<EdgePair>> {
    // (from, to, face, position of the vertex off the edge).
    let mut half: Vec<(u32, u32, u32, u8)> = Vec::with_capacity(faces.len() * 3);
    for (f, t) in faces.iter().enumerate() {
        for k in 0..3 {
            let (u, v) = (t[k], t[(k + 1) % 3]);
            if u as usize >= nv || v as usize >= nv || u == v {
                return None;
            }
            half.push((u, v, f as u32, ((k + 2) % 3) as u8));
        }
    }
    half.sort_unstable_by_key(|h| (h.0.min(h.1), h.0.max(h.1), h.0));
    if !half.len().is_multiple_of(2) {
        return None;
    }
    let mut out = Vec::with_capacity(half.len() / 2);
    for pair in half.chunks_exact(2) {
        let (a, b) = (pair[0], pair[1]);
        // Same undirected edge, opposite directions.
        if a.0 != b.1 || a.1 != b.0 {
            return None;
        }
        out.push(EdgePair {
            u: a.0.min(a.1),
            v: a.0.max(a.1),
            f: a.2,
            g: b.2,
            g_opp: b.3,
        });
    }
    // Each undirected edge exactly twice.
    for w in out.windows(2) {
        if w[0].u == w[1].u && w[0].v == w[1].v {
            return None;
        }
    }
    Some(out)
}

/// The output of a finished Quickhull, in canonical form: each flat facet (coplanar faces,
/// decided exactly) triangulated as a fan from its smallest vertex index, each triangle
/// rotated to start at its smallest index, the triangles in lexicographic order. So the
/// answer depends only on the vertex set and its indices, not on the order of insertion
/// (nor on the prefilter).
fn solid_hull(ctx: &Ctx, points: &[Vec3], mut qh: Quickhull) -> Result<Hull, BoundError> {
    let n = ctx.p.len();
    let alive: Vec<u32> = (0..qh.faces.len() as u32)
        .filter(|&f| qh.faces[f as usize].alive)
        .collect();
    // Vertices: those of live faces, by input index.
    let mut map = vec![NONE; n];
    for &f in &alive {
        for v in qh.faces[f as usize].v {
            map[v as usize] = 0;
        }
    }
    if !ctx.robust {
        canonical_duplicates(ctx, &mut map, &mut qh, &alive);
    }
    let mut input_index = Vec::new();
    for (i, m) in map.iter_mut().enumerate() {
        if *m != NONE {
            *m = input_index.len() as u32;
            input_index.push(i as u32);
        }
    }
    let vertices: Vec<Vec3> = input_index.iter().map(|&i| points[i as usize]).collect();
    // Flat facets: union of faces across edges whose opposite vertex is coplanar (exact).
    let mut slot = vec![NONE; qh.faces.len()];
    for (t, &f) in alive.iter().enumerate() {
        slot[f as usize] = t as u32;
    }
    let mut uf = UnionFind::new(alive.len());
    let mut flat = false;
    for (t, &f) in alive.iter().enumerate() {
        let face = qh.faces[f as usize];
        for k in 0..3 {
            let h = face.nb[k];
            if h <= f {
                continue;
            }
            let hf = qh.faces[h as usize];
            let u = face.v[(k + 1) % 3];
            // The position in h of the edge back to f (selects, not a search loop).
            let hit = |j: usize| (hf.nb[j] == f) & (hf.v[j] == u);
            if !(hit(0) | hit(1) | hit(2)) {
                continue;
            }
            // The first hit, as a search would find it.
            let j = usize::from(!hit(0)) * (1 + usize::from(!hit(1)));
            let opp = hf.v[(j + 2) % 3];
            if ctx.side(&qh.planes[f as usize], &face.v, opp).0 == 0 {
                uf.union(t, slot[h as usize] as usize);
                flat = true;
            }
        }
    }
    // Triangles (input indices) with their facet's root.
    let mut tris: Vec<([u32; 3], u32)> = Vec::with_capacity(alive.len());
    if flat {
        // Boundary of each facet with more than one face: its edges to other facets, chained
        // (`succ` by start vertex), then a fan from its smallest vertex.
        let mut size = vec![0u32; alive.len()];
        for t in 0..alive.len() {
            size[uf.find(t)] += 1;
        }
        let mut succ = vec![NONE; n];
        let mut members: Vec<Vec<[u32; 2]>> = vec![Vec::new(); alive.len()];
        for (t, &f) in alive.iter().enumerate() {
            let r = uf.find(t);
            let face = qh.faces[f as usize];
            if size[r] == 1 {
                tris.push((face.v, r as u32));
                continue;
            }
            for k in 0..3 {
                let h = face.nb[k];
                if uf.find(slot[h as usize] as usize) != r {
                    members[r].push([face.v[k], face.v[(k + 1) % 3]]);
                }
            }
        }
        for (r, m) in members.iter().enumerate() {
            let Some(v0) = m.iter().map(|e| e[0]).min() else {
                continue;
            };
            for e in m {
                succ[e[0] as usize] = e[1];
            }
            let mut ring = Vec::with_capacity(m.len());
            let mut v = v0;
            // A convex polygon's boundary is one cycle; the bound only guards the loop.
            while ring.len() <= m.len() {
                ring.push(v);
                v = succ[v as usize];
                if v == v0 || v == NONE {
                    break;
                }
            }
            for w in ring[1..].windows(2) {
                tris.push(([v0, w[0], w[1]], r as u32));
            }
        }
    } else {
        for (t, &f) in alive.iter().enumerate() {
            tris.push((qh.faces[f as usize].v, t as u32));
        }
    }
    // Canonical order: rotated to the smallest index, then sorted.
    for (t, _) in &mut tris {
        let m =
            usize::from(t[1] < t[0] && t[1] < t[2]) + 2 * usize::from(t[2] < t[0] && t[2] < t[1]);
        t.rotate_left(m);
    }
    tris.sort_unstable_by_key(|x| {
        (u128::from(x.0[0]) << 64) | (u128::from(x.0[1]) << 32) | u128::from(x.0[2])
    });
    // One padded plane per facet, from its best-shaped triangle (ties: the first).
    let mut best = vec![(f64::NEG_INFINITY, NONE); alive.len()];
    for (k, (t, r)) in tris.iter().enumerate() {
        let pa = ctx.p[t[0] as usize];
        let nn = cross(sub(ctx.p[t[1] as usize], pa), sub(ctx.p[t[2] as usize], pa));
        let w = dot(nn, nn);
        let b = &mut best[*r as usize];
        if w > b.0 || b.1 == NONE {
            *b = (w, k as u32);
        }
    }
    let mut plane_of_root: Vec<Option<Plane>> = vec![None; alive.len()];
    let mut faces = Vec::with_capacity(tris.len());
    let mut planes = Vec::with_capacity(tris.len());
    for (t, r) in &tris {
        let r = *r as usize;
        let pl = match plane_of_root[r] {
            Some(p) => p,
            None => {
                let v = tris[best[r].1 as usize].0;
                let p = ctx
                    .padded_plane(v[0], v[1], v[2])
                    .ok_or(BoundError::Overflow {
                        precision: precision_name(),
                    })?;
                plane_of_root[r] = Some(p);
                p
            }
        };
        faces.push(t.map(|x| map[x as usize]));
        planes.push(pl);
    }
    Ok(Hull {
        dim: 3,
        vertices,
        input_index,
        faces,
        planes,
    })
}

/// Rational mode only (where the float distances that break ties may overflow): renames each
/// hull vertex to the smallest input index with the same coordinates.
fn canonical_duplicates(ctx: &Ctx, map: &mut [u32], qh: &mut Quickhull, alive: &[u32]) {
    use std::collections::HashMap;
    let key = |q: [f64; 3]| q.map(|x| (x + 0.0).to_bits());
    let mut first: HashMap<[u64; 3], u32> = HashMap::new();
    for (i, m) in map.iter().enumerate() {
        if *m != NONE {
            first.insert(key(ctx.p[i]), i as u32);
        }
    }
    for (i, q) in ctx.p.iter().enumerate() {
        if let Some(e) = first.get_mut(&key(*q)) {
            if (i as u32) < *e {
                *e = i as u32;
            }
        }
    }
    let mut rename = vec![NONE; map.len()];
    for (i, m) in map.iter_mut().enumerate() {
        if *m != NONE {
            rename[i] = first.get(&key(ctx.p[i])).copied().unwrap_or(i as u32);
            *m = NONE;
        }
    }
    for &f in alive {
        let face = &mut qh.faces[f as usize];
        face.v = face.v.map(|v| rename[v as usize]);
        for v in face.v {
            map[v as usize] = 0;
        }
    }
}
