//! Oriented bounding boxes (RTR4 §22.3.4).
//!
//! Every construction here picks three orthonormal axes by some heuristic or search, then
//! makes one final pass over **all** points that fixes the centre and the half-extents along
//! those axes. The fitting is approximate (it decides only how good the box is); the final pass
//! is exact: the stored axes are re-orthonormalized first, then the extents are computed with a
//! bound on their rounding error and rounded outward, so every input point `p` satisfies
//! `|(p − c)·a_i| ≤ h_i` in exact rational arithmetic on the stored `c`, `a_i` and `h_i`.
//!
//! Axis components smaller than 2⁻⁴⁰ are flushed to zero before the final pass. A point set
//! whose coordinates are all equal along some world axis (the flat meshes with `z = 0`) thus
//! gets a box with a half-extent of exactly zero along that axis whenever the fit finds the
//! plane's normal (every method here does); a flat set in a tilted plane gets a half-extent of
//! a few ulps along the normal, since no stored axis is exactly normal to such a plane.
//!
//! Quality is compared by surface area (RTR4 §22.4: a box's chance of being hit by a random ray
//! is proportional to its area), except for [`tight`], which minimizes volume.
//!
//! All internal fitting runs in `f64` in both twins; only the final pass runs in the twin's
//! precision (with its error bound).

use super::super::geom::{Kdop, Obb};
use super::super::{to_f64x3, Real, Vec3};
use super::hull::{quickhull, Hull};
use super::BoundError;
use glam::DVec3;

/// An OBB construction, by name.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ObbMethod {
    /// PCA of the points.
    Pca,
    /// PCA of the hull surface (Gottschalk).
    PcaHull,
    /// Larsson–Källberg DiTO with the 14-DOP directions.
    Dito14,
    /// Larsson–Källberg DiTO with the 26-DOP directions.
    Dito26,
    /// The documented default linear-time OBB.
    Fast,
    /// A tight box: seeded search with local refinement on the hull (least volume).
    Tight,
}

impl ObbMethod {
    /// Every method, in table order.
    pub const ALL: [ObbMethod; 6] = [
        ObbMethod::Pca,
        ObbMethod::PcaHull,
        ObbMethod::Dito14,
        ObbMethod::Dito26,
        ObbMethod::Fast,
        ObbMethod::Tight,
    ];

    /// The method's name as the front ends spell it (`"pca"`, `"dito14"`, …).
    pub fn name(self) -> &'static str {
        match self {
            ObbMethod::Pca => "pca",
            ObbMethod::PcaHull => "pca_hull",
            ObbMethod::Dito14 => "dito14",
            ObbMethod::Dito26 => "dito26",
            ObbMethod::Fast => "fast",
            ObbMethod::Tight => "tight",
        }
    }

    /// The method with this name, if any.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|m| m.name() == name)
    }
}

/// What a tight-box search minimizes (RTR4 §22.4).
///
/// Ties (for instance every box of a flat set has volume zero) are broken by the other
/// measure, so the least-volume box of a flat set is its least-area rectangle.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ObbCriterion {
    /// Volume: a random point's chance of being inside.
    Volume,
    /// Surface area: a random ray's chance of hitting the box.
    Area,
}

/// The OBB of `points` by `method`.
///
/// Dispatches to [`pca`], [`pca_hull`], [`dito14`], [`dito26`], [`fast`] and [`tight`]; see
/// each for its quality and cost. Containment is exact for every method (module docs). Errors:
/// [`BoundError::Empty`] for no points, [`BoundError::NonFinite`] for the first point with a
/// NaN or infinite coordinate, [`BoundError::Overflow`] when the box's centre or extents do
/// not fit the precision (coordinates near the largest finite value). RTR4 §22.3.4.
pub fn obb(points: &[Vec3], method: ObbMethod) -> Result<Obb, BoundError> {
    match method {
        ObbMethod::Pca => pca(points),
        ObbMethod::PcaHull => pca_hull(points),
        ObbMethod::Dito14 => dito14(points),
        ObbMethod::Dito26 => dito26(points),
        ObbMethod::Fast => fast(points),
        ObbMethod::Tight => tight(points),
    }
}

// =============================================================================================
// Input scan and the exact final pass.

/// The precision's name, for [`BoundError::Overflow`].
const PRECISION: &str = if Real::EPSILON > 1e-10 { "f32" } else { "f64" };

/// Axis components below this are flushed to zero (so axis-aligned flat sets get a zero
/// half-extent, and no product with an axis component can underflow: see [`TINY`]).
const AXIS_SNAP: f64 = 9.094947017729282e-13; // 2^-40

/// Products of an axis component of at least [`AXIS_SNAP`] with a coordinate difference of
/// at least this are normal numbers (2⁻⁸⁰ in `f32`, 2⁻⁹¹⁸ in `f64`: `MIN_POSITIVE / ε²`).
const TINY: Real = Real::MIN_POSITIVE / (Real::EPSILON * Real::EPSILON);

/// Coordinates (and reference coordinates) of at least this magnitude, or zero, have
/// differences that are zero or at least [`TINY`] (2⁻⁵⁷ in `f32`, 2⁻⁸⁶⁶ in `f64`).
const TINY_COORD: Real = TINY / Real::EPSILON;

/// The AABB of the input and whether any coordinate is tiny but non-zero (products with such
/// a coordinate may underflow, which the final pass's error bound must then cover).
#[derive(Clone, Copy, Debug)]
struct Scan {
    lo: Vec3,
    hi: Vec3,
    tiny: bool,
}

/// Checks the input (empty, non-finite) and computes its AABB.
fn scan(points: &[Vec3]) -> Result<Scan, BoundError> {
    if points.is_empty() {
        return Err(BoundError::Empty);
    }
    let mut lo = Vec3::splat(Real::INFINITY);
    let mut hi = Vec3::splat(Real::NEG_INFINITY);
    // `p * 0` is NaN exactly when `p` has a NaN or infinite coordinate.
    let mut nan = Vec3::ZERO;
    // Least non-zero magnitude of any coordinate.
    let mut least = Vec3::splat(Real::INFINITY);
    let mut rest = points;
    if let Some(flat) = super::sphere::packed_f64(points) {
        // The `f64` twin: whole groups of four points by the vectorized pass, the rest below.
        #[cfg(target_arch = "x86_64")]
        let (lo3, hi3, z3, m3) = if super::simd_ok() {
            // SAFETY: `simd_ok` checked that this CPU runs AVX2.
            unsafe { scan_packed_avx2(flat) }
        } else {
            scan_packed(flat)
        };
        #[cfg(not(target_arch = "x86_64"))]
        let (lo3, hi3, z3, m3) = scan_packed(flat);
        let v = |a: [f64; 3]| Vec3::new(a[0] as Real, a[1] as Real, a[2] as Real);
        lo = v(lo3);
        hi = v(hi3);
        nan = v(z3);
        least = v(m3);
        rest = &points[points.len() / 4 * 4..];
    }
    for &p in rest {
        lo = lo.min(p);
        hi = hi.max(p);
        nan += p * 0.0;
        let a = p.abs();
        least = least.min(Vec3::select(
            a.cmpeq(Vec3::ZERO),
            Vec3::splat(Real::INFINITY),
            a,
        ));
    }
    if !nan.is_finite() {
        if let Some(i) = points.iter().position(|p| !p.is_finite()) {
            return Err(BoundError::NonFinite { index: i });
        }
    }
    Ok(Scan {
        lo,
        hi,
        tiny: least.min_element() < TINY_COORD,
    })
}

/// [`scan`]'s pass over the `f64` twin's packed points (`x0 y0 z0 x1 …`), four points at a
/// time as 12 values (slot `j` holds coordinate `j mod 3`), so it vectorizes: per coordinate
/// the least and greatest value, the sum of `v·0` (NaN exactly when some value is not
/// finite) and the least non-zero magnitude, over the whole points of `flat` (a last
/// partial group of 12 is left to the caller). Minima and maxima are exact, so the result
/// is the same as point by point.
#[inline(always)]
#[allow(clippy::type_complexity)]
fn scan_packed(flat: &[f64]) -> ([f64; 3], [f64; 3], [f64; 3], [f64; 3]) {
    const W: usize = 12;
    let (mut l, mut h, mut z, mut m) = (
        [f64::INFINITY; W],
        [f64::NEG_INFINITY; W],
        [0.0f64; W],
        [f64::INFINITY; W],
    );
    let blocks = flat.chunks_exact(W);
    for b in blocks {
        for j in 0..W {
            let v = b[j];
            l[j] = if v < l[j] { v } else { l[j] };
            h[j] = if v > h[j] { v } else { h[j] };
            z[j] += v * 0.0;
            let a = v.abs();
            let a = if a == 0.0 { f64::INFINITY } else { a };
            m[j] = if a < m[j] { a } else { m[j] };
        }
    }
    let f = |acc: &[f64; W], pick: fn(f64, f64) -> f64, init: f64| {
        let mut out = [init; 3];
        for (j, &v) in acc.iter().enumerate() {
            out[j % 3] = pick(out[j % 3], v);
        }
        out
    };
    let lo3 = f(&l, f64::min, f64::INFINITY);
    let hi3 = f(&h, f64::max, f64::NEG_INFINITY);
    let z3 = f(&z, |a, b| a + b, 0.0);
    let m3 = f(&m, f64::min, f64::INFINITY);
    (lo3, hi3, z3, m3)
}

/// [`scan_packed`] compiled for AVX2.
///
/// # Safety
/// The CPU must support AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[allow(clippy::type_complexity)]
unsafe fn scan_packed_avx2(flat: &[f64]) -> ([f64; 3], [f64; 3], [f64; 3], [f64; 3]) {
    scan_packed(flat)
}

#[inline(always)]
fn d3(v: Vec3) -> DVec3 {
    let a = to_f64x3(v);
    DVec3::new(a[0], a[1], a[2])
}

#[inline(always)]
fn r3(v: DVec3) -> Vec3 {
    Vec3::new(v.x as Real, v.y as Real, v.z as Real)
}

/// A unit vector perpendicular to the unit vector `n`.
fn any_perp(n: DVec3) -> DVec3 {
    let a = n.abs();
    let r = if a.x <= a.y && a.x <= a.z {
        DVec3::new(0.0, -n.z, n.y)
    } else if a.y <= a.z {
        DVec3::new(-n.z, 0.0, n.x)
    } else {
        DVec3::new(-n.y, n.x, 0.0)
    };
    let l = r.length();
    if l > 0.0 && l.is_finite() {
        r / l
    } else {
        DVec3::X
    }
}

fn snap(v: DVec3) -> DVec3 {
    let f = |x: f64| if x.abs() < AXIS_SNAP { 0.0 } else { x };
    let s = DVec3::new(f(v.x), f(v.y), f(v.z));
    let l = s.length();
    if l > 0.0 && l.is_finite() {
        s / l
    } else {
        DVec3::X
    }
}

/// Unit, mutually orthogonal axes close to `axes` (Gram–Schmidt from `axes[0]`, then
/// `axes[1]`; the third is their cross product), with tiny components flushed to zero.
fn orthonormalize(axes: [DVec3; 3]) -> [DVec3; 3] {
    let a0 = {
        let l = axes[0].length();
        if l > 0.0 && l.is_finite() {
            snap(axes[0] / l)
        } else {
            DVec3::X
        }
    };
    let mut a1 = axes[1] - a0 * a0.dot(axes[1]);
    let l1 = a1.length();
    a1 = if l1 > 1e-9 * axes[1].length() && l1.is_finite() && l1 > 0.0 {
        a1 / l1
    } else {
        any_perp(a0)
    };
    let a1 = snap(a1);
    let a1 = snap(a1 - a0 * a0.dot(a1));
    let a2 = snap(a0.cross(a1));
    [a0, a1, a2]
}

/// The stored box and, for each axis, the indices of a point at its lower and upper end.
struct Final {
    obb: Obb,
    lo_idx: [usize; 3],
    hi_idx: [usize; 3],
    /// Full lengths along the axes (as fitted, before the outward rounding).
    len: DVec3,
}

/// Rounds a non-negative `f64` up to the twin's precision.
#[inline]
fn round_up(x: f64) -> Real {
    let r = x as Real;
    if (r as f64) < x {
        r.next_up()
    } else {
        r
    }
}

/// The first index of block `b` (indices `b·size ..`, clipped to `len`) for which `hit`
/// holds, or the block's start when none does: the end of the extreme passes, which record
/// the block that first reached an extreme and search it once.
fn first_in_block(b: usize, size: usize, len: usize, hit: impl Fn(usize) -> bool) -> usize {
    let start = b * size;
    (start..(start + size).min(len))
        .find(|&i| hit(i))
        .unwrap_or(start)
}

/// Running extremes of the projections `s = R (p − o)` over blocks of points, with the index
/// of the first point at each end.
///
/// The main loop keeps, per axis, the running extremes and the block that first reached each
/// (branch-free selects: the vertices of a mesh often come sorted along some axis, which moves
/// an extreme in nearly every block); the recorded blocks are searched once at the end, by the
/// same expression, so the value found is the one recorded.
fn project_extremes(
    points: &[Vec3],
    o: Vec3,
    a: &[Vec3; 3],
) -> (Vec3, Vec3, [usize; 3], [usize; 3]) {
    let rx = Vec3::new(a[0].x, a[1].x, a[2].x);
    let ry = Vec3::new(a[0].y, a[1].y, a[2].y);
    let rz = Vec3::new(a[0].z, a[1].z, a[2].z);
    let proj = |p: Vec3| {
        let d = p - o;
        rx * d.x + ry * d.y + rz * d.z
    };
    let mut lob = [0usize; 3];
    let mut hib = [0usize; 3];
    let mut vlo = Vec3::splat(Real::INFINITY);
    let mut vhi = Vec3::splat(Real::NEG_INFINITY);
    const B: usize = 64;
    for (bi, block) in points.chunks(B).enumerate() {
        let mut blo = Vec3::splat(Real::INFINITY);
        let mut bhi = Vec3::splat(Real::NEG_INFINITY);
        for &p in block {
            let s = proj(p);
            blo = blo.min(s);
            bhi = bhi.max(s);
        }
        for k in 0..3 {
            let (nl, nh) = (blo[k] < vlo[k], bhi[k] > vhi[k]);
            lob[k] = if nl { bi } else { lob[k] };
            hib[k] = if nh { bi } else { hib[k] };
        }
        vlo = Vec3::select(blo.cmplt(vlo), blo, vlo);
        vhi = Vec3::select(bhi.cmpgt(vhi), bhi, vhi);
    }
    let n = points.len();
    let find = |k: usize, b: usize, v: Real| first_in_block(b, B, n, |i| proj(points[i])[k] == v);
    let lo_idx = core::array::from_fn(|k| find(k, lob[k], vlo[k]));
    let hi_idx = core::array::from_fn(|k| find(k, hib[k], vhi[k]));
    (vlo, vhi, lo_idx, hi_idx)
}

/// The exact final pass: the box with (re-orthonormalized) `axes` around all `points`.
///
/// The pass computes `s = (p − o)·a_k` in the twin's precision, `o` the AABB's centre rounded
/// to the twin (so the error scales with the box, not with the distance to the origin). Its
/// error is at most `5u·Σ_j D_j |a_kj|` (`D_j` the largest `|p_j − o_j|` as rounded, `u` the
/// unit roundoff), plus a few of the smallest subnormals when a coordinate is tiny
/// (underflow). The centre `c` is rounded to the twin and `(c − o)·a_k` computed in `f64` with
/// its own bound. Each half-extent is the larger reach plus both bounds, inflated for the
/// `f64` arithmetic and rounded up, so containment holds exactly. A coordinate that is the
/// same for every point and an axis along it give exactly zero error, hence a zero
/// half-extent for flat axis-aligned input.
fn finalize(points: &[Vec3], sc: &Scan, axes: [DVec3; 3]) -> Result<Final, BoundError> {
    finalize_with(points, sc, axes, false)
}

/// [`finalize`]; with `precise`, the pass runs in `f64` in both twins (in the `f32` twin this
/// takes the error bound from about `5·2⁻²⁴` to `5·2⁻⁵³` of the box's size, for a slower
/// pass; the extreme indices are then not tracked).
fn finalize_with(
    points: &[Vec3],
    sc: &Scan,
    axes: [DVec3; 3],
    precise: bool,
) -> Result<Final, BoundError> {
    let overflow = BoundError::Overflow {
        precision: PRECISION,
    };
    let ax = orthonormalize(axes);
    let a = [r3(ax[0]), r3(ax[1]), r3(ax[2])];
    let o = r3((d3(sc.lo) + d3(sc.hi)) * 0.5);
    if !o.is_finite() {
        return Err(overflow);
    }
    let precise = precise && Real::EPSILON > 1e-10;
    let (vlo, vhi, lo_idx, hi_idx, u) = if precise {
        let od = d3(o);
        let af = [d3(a[0]), d3(a[1]), d3(a[2])];
        let mut lo = DVec3::splat(f64::INFINITY);
        let mut hi = DVec3::splat(f64::NEG_INFINITY);
        for &p in points {
            let d = d3(p) - od;
            let s = DVec3::new(d.dot(af[0]), d.dot(af[1]), d.dot(af[2]));
            lo = lo.min(s);
            hi = hi.max(s);
        }
        (lo, hi, [0; 3], [0; 3], f64::EPSILON * 0.5)
    } else {
        let (lo, hi, li, hi_i) = project_extremes(points, o, &a);
        (d3(lo), d3(hi), li, hi_i, Real::EPSILON as f64 * 0.5)
    };
    if !(vlo.is_finite() && vhi.is_finite()) {
        return Err(overflow);
    }
    let od = d3(o);
    // Bounds every |p_j − o_j| as rounded in the pass (the rounding is monotone).
    let dmax = (d3(sc.lo) - od).abs().max((d3(sc.hi) - od).abs());
    let o_tiny = (0..3).any(|j| od[j] != 0.0 && od[j].abs() < TINY_COORD as f64);
    let tiny = sc.tiny || o_tiny;
    let sub = if precise {
        f64::from_bits(1)
    } else {
        Real::from_bits(1) as f64
    };
    let e64 = f64::EPSILON * 0.5;
    let af = [d3(a[0]), d3(a[1]), d3(a[2])];
    // Centre: o + Σ a_k · mid_k.
    let mut cf = od;
    for k in 0..3 {
        cf += af[k] * (0.5 * vlo[k] + 0.5 * vhi[k]);
    }
    let c = r3(cf);
    if !c.is_finite() {
        return Err(overflow);
    }
    let cd = d3(c);
    let c_tiny = (0..3).any(|j| cd[j] != 0.0 && cd[j].abs() < TINY_COORD as f64);
    let tiny_t = tiny || c_tiny;
    let co = cd - od; // c − o, rounded in f64 (error ≤ e64 |c − o| per component)
    let mut half = [0.0 as Real; 3];
    for k in 0..3 {
        let e_pass = 5.0 * u * dmax.dot(af[k].abs()) + if tiny { 4.0 * sub } else { 0.0 };
        let t = co.dot(af[k]);
        let e_t = 5.0 * e64 * co.abs().dot(af[k].abs())
            + if tiny_t { 4.0 * f64::from_bits(1) } else { 0.0 };
        let reach = (vhi[k] - t).max(t - vlo[k]).max(0.0);
        let need = (reach + e_pass + e_t) * (1.0 + 8.0 * e64);
        let h = round_up(need);
        if !h.is_finite() || !need.is_finite() {
            return Err(overflow);
        }
        half[k] = h;
    }
    let len = vhi - vlo;
    Ok(Final {
        obb: Obb {
            center: c,
            axes: a,
            half: Vec3::new(half[0], half[1], half[2]),
        },
        lo_idx,
        hi_idx,
        len,
    })
}

/// The box of the AABB (identity axes), exact.
fn aabb_box(points: &[Vec3], sc: &Scan) -> Result<Obb, BoundError> {
    Ok(finalize(points, sc, [DVec3::X, DVec3::Y, DVec3::Z])?.obb)
}

// =============================================================================================
// Scores: (primary, tie-break).

type Score = (f64, f64);

#[inline]
fn score_of(len: DVec3, crit: ObbCriterion) -> Score {
    let v = len.x * len.y * len.z;
    let a = len.x * len.y + len.y * len.z + len.z * len.x;
    match crit {
        ObbCriterion::Volume => (v, a),
        ObbCriterion::Area => (a, v),
    }
}

#[inline]
fn less(a: Score, b: Score) -> bool {
    a.0 < b.0 || (a.0 == b.0 && a.1 < b.1)
}

/// `a` improves on `b` by more than a relative `1e-10` (so local searches terminate).
#[inline]
fn improves(a: Score, b: Score) -> bool {
    a.0 < b.0 - 1e-10 * b.0.abs() || (a.0 <= b.0 && a.1 < b.1 - 1e-10 * b.1.abs())
}

/// Lengths of the box with `axes` around `pts`.
fn lengths(pts: &[DVec3], axes: &[DVec3; 3]) -> DVec3 {
    let mut lo = DVec3::splat(f64::INFINITY);
    let mut hi = DVec3::splat(f64::NEG_INFINITY);
    let (rx, ry, rz) = (
        DVec3::new(axes[0].x, axes[1].x, axes[2].x),
        DVec3::new(axes[0].y, axes[1].y, axes[2].y),
        DVec3::new(axes[0].z, axes[1].z, axes[2].z),
    );
    for &p in pts {
        let s = rx * p.x + ry * p.y + rz * p.z;
        lo = lo.min(s);
        hi = hi.max(s);
    }
    if pts.is_empty() {
        DVec3::ZERO
    } else {
        hi - lo
    }
}

fn score_axes(pts: &[DVec3], axes: &[DVec3; 3], crit: ObbCriterion) -> Score {
    score_of(lengths(pts, axes), crit)
}

// =============================================================================================
// A robust symmetric 3×3 eigen-solver (cyclic Jacobi).

/// Eigenvectors of the symmetric matrix `m` (columns of an orthonormal matrix), sorted by
/// decreasing eigenvalue. Cyclic Jacobi rotations: unconditionally convergent, exact on
/// repeated eigenvalues (any orthonormal basis of the eigenspace), fine on rank-deficient
/// matrices (flat and collinear sets).
fn sym_eigen(m: [[f64; 3]; 3]) -> [DVec3; 3] {
    let mut a = m;
    let mut v = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let scale: f64 = a.iter().flatten().map(|x| x.abs()).fold(0.0, f64::max);
    if !(scale > 0.0) || !scale.is_finite() {
        return [DVec3::X, DVec3::Y, DVec3::Z];
    }
    for _sweep in 0..64 {
        let off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
        if off <= (1e-34 * scale) * scale {
            break;
        }
        for &(p, q) in &[(0usize, 1usize), (0, 2), (1, 2)] {
            let apq = a[p][q];
            if apq == 0.0 {
                continue;
            }
            let theta = (a[q][q] - a[p][p]) / (2.0 * apq);
            let t = if theta.abs() > 1e150 {
                0.5 / theta
            } else {
                theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt())
            };
            let c = 1.0 / (t * t + 1.0).sqrt();
            let s = t * c;
            // A ← JᵀAJ with J the rotation in the (p, q) plane.
            for row in a.iter_mut() {
                let akp = row[p];
                let akq = row[q];
                row[p] = c * akp - s * akq;
                row[q] = s * akp + c * akq;
            }
            let (rp, rq) = (a[p], a[q]);
            for k in 0..3 {
                a[p][k] = c * rp[k] - s * rq[k];
                a[q][k] = s * rp[k] + c * rq[k];
            }
            a[p][q] = 0.0;
            a[q][p] = 0.0;
            for row in v.iter_mut() {
                let vp = row[p];
                let vq = row[q];
                row[p] = c * vp - s * vq;
                row[q] = s * vp + c * vq;
            }
        }
    }
    let mut idx = [0usize, 1, 2];
    idx.sort_by(|&i, &j| a[j][j].total_cmp(&a[i][i]));
    let col = |j: usize| DVec3::new(v[0][j], v[1][j], v[2][j]);
    [col(idx[0]), col(idx[1]), col(idx[2])]
}

/// A power-of-two scale that brings the largest coordinate near 1 (so squares and products
/// neither overflow nor underflow in the moment sums).
fn pow2_scale(max_abs: f64) -> f64 {
    if !(max_abs > 0.0) || !max_abs.is_finite() {
        return 1.0;
    }
    let e = max_abs.log2().floor() as i32;
    2f64.powi(-e.clamp(-1000, 1000))
}

/// Covariance (scaled) of `pts` about their mean.
fn covariance<I: Iterator<Item = DVec3> + Clone>(pts: I, s: f64) -> [[f64; 3]; 3] {
    let mut n = 0.0;
    let mut mean = DVec3::ZERO;
    for p in pts.clone() {
        mean += p * s;
        n += 1.0;
    }
    if n == 0.0 {
        return [[0.0; 3]; 3];
    }
    mean /= n;
    let mut c = [[0.0; 3]; 3];
    for p in pts {
        let d = p * s - mean;
        for i in 0..3 {
            for j in i..3 {
                c[i][j] += d[i] * d[j];
            }
        }
    }
    c[1][0] = c[0][1];
    c[2][0] = c[0][2];
    c[2][1] = c[1][2];
    c
}

// =============================================================================================
// PCA.

/// The OBB whose axes are the principal components of the points (RTR4 §22.3.4).
///
/// The axes are the eigenvectors of the points' covariance matrix (computed in `f64` on
/// power-of-two-scaled coordinates, eigenvectors by cyclic Jacobi); the box is then fitted to
/// all points along them. Repeated eigenvalues (a cube's corners, a sphere) leave the axes
/// within the eigenspace arbitrary but orthonormal; a flat set gets its plane's normal as the
/// third axis, a collinear set its line as the first. Linear time, two passes plus the final
/// one. Quality: often loose (RTR4 §22.3.4 cites area ratios around 1.1–1.3 to the tightest
/// box); the fit is approximate, containment exact (module docs).
pub fn pca(points: &[Vec3]) -> Result<Obb, BoundError> {
    let sc = scan(points)?;
    let s = pow2_scale(d3(sc.lo.abs().max(sc.hi.abs())).max_element());
    let cov = covariance(points.iter().map(|&p| d3(p)), s);
    let axes = sym_eigen(cov);
    Ok(finalize(points, &sc, axes)?.obb)
}

// =============================================================================================
// PCA of the hull surface (Gottschalk).

/// The OBB whose axes are the principal components of the convex hull's surface (Gottschalk's
/// method, RTR4 §22.3.4).
///
/// Computes the hull with [`quickhull`], then the covariance of the hull's surface as a
/// uniform area density: each hull triangle contributes its exact second moment (area-weighted,
/// integrated over the triangle), so interior points and clustered vertices no longer bias
/// the axes. A flat set (hull of dimension 2) uses the polygon's area; a collinear set or a
/// single point (no area) falls back to [`pca`] of the hull's vertices. The fit is approximate
/// (quality like [`pca`], usually a little better); containment is exact (module docs). Time:
/// the hull's, plus linear.
pub fn pca_hull(points: &[Vec3]) -> Result<Obb, BoundError> {
    scan(points)?;
    let hull = quickhull(points)?;
    pca_hull_of(points, &hull)
}

/// [`pca_hull`] with a hull the caller already has (RTR4 §22.3.4).
///
/// `hull` should be the convex hull of `points` (as [`quickhull`] returns it); it only steers
/// the axes, so a wrong hull gives a looser box, never a box that misses a point: the box is
/// fitted to every one of `points` and containment is exact.
pub fn pca_hull_of(points: &[Vec3], hull: &Hull) -> Result<Obb, BoundError> {
    let sc = scan(points)?;
    let axes = if hull.vertices.is_empty() {
        pca_axes_of(&points.iter().map(|&p| d3(p)).collect::<Vec<_>>())
    } else {
        hull_surface_axes(hull).unwrap_or_else(|| {
            pca_axes_of(&hull.vertices.iter().map(|&v| d3(v)).collect::<Vec<_>>())
        })
    };
    Ok(finalize(points, &sc, axes)?.obb)
}

fn pca_axes_of(pts: &[DVec3]) -> [DVec3; 3] {
    let m = pts.iter().fold(0.0f64, |m, p| m.max(p.abs().max_element()));
    sym_eigen(covariance(pts.iter().copied(), pow2_scale(m)))
}

/// Eigenvectors of the hull's surface covariance, or `None` when the hull has no area.
fn hull_surface_axes(hull: &Hull) -> Option<[DVec3; 3]> {
    let v: Vec<DVec3> = hull.vertices.iter().map(|&p| d3(p)).collect();
    if v.is_empty() {
        return None;
    }
    let m = v.iter().fold(0.0f64, |m, p| m.max(p.abs().max_element()));
    let s = pow2_scale(m);
    // Moments about a reference point (the vertex centroid), on scaled coordinates.
    let r = v.iter().fold(DVec3::ZERO, |a, &p| a + p * s) / v.len() as f64;
    let mut area = 0.0;
    let mut m1 = DVec3::ZERO;
    let mut m2 = [[0.0f64; 3]; 3];
    for f in &hull.faces {
        let get = |i: u32| v.get(i as usize).map(|&p| p * s - r);
        let (Some(p), Some(q), Some(t)) = (get(f[0]), get(f[1]), get(f[2])) else {
            continue;
        };
        let a = 0.5 * (q - p).cross(t - p).length();
        if !(a > 0.0) || !a.is_finite() {
            continue;
        }
        let sum = p + q + t;
        area += a;
        m1 += sum * (a / 3.0);
        for i in 0..3 {
            for j in i..3 {
                m2[i][j] += a / 12.0 * (p[i] * p[j] + q[i] * q[j] + t[i] * t[j] + sum[i] * sum[j]);
            }
        }
    }
    if !(area > 0.0) {
        return None;
    }
    let mu = m1 / area;
    let mut c = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in i..3 {
            c[i][j] = m2[i][j] / area - mu[i] * mu[j];
            c[j][i] = c[i][j];
        }
    }
    Some(sym_eigen(c))
}

// =============================================================================================
// Extremal points.

/// For each of `K` directions, the indices of the first point with the least and the first
/// with the greatest projection. Structure-of-arrays over the directions so the inner loop
/// vectorizes; the main loop records, per direction, the block that first reached each
/// extreme (branch-free, whatever the order of the points), and each recorded block is
/// searched once at the end by the same expression.
fn extremes<const K: usize>(points: &[Vec3], dirs: &[[Real; 3]; K]) -> [(usize, usize); K] {
    let dx: [Real; K] = core::array::from_fn(|j| dirs[j][0]);
    let dy: [Real; K] = core::array::from_fn(|j| dirs[j][1]);
    let dz: [Real; K] = core::array::from_fn(|j| dirs[j][2]);
    let mut lo = [Real::INFINITY; K];
    let mut hi = [Real::NEG_INFINITY; K];
    let mut lob = [0usize; K];
    let mut hib = [0usize; K];
    let proj = |p: Vec3, j: usize| dx[j] * p.x + dy[j] * p.y + dz[j] * p.z;
    const B: usize = 64;
    for (bi, block) in points.chunks(B).enumerate() {
        let mut blo = [Real::INFINITY; K];
        let mut bhi = [Real::NEG_INFINITY; K];
        for &p in block {
            let (x, y, z) = (p.x, p.y, p.z);
            for j in 0..K {
                let s = dx[j] * x + dy[j] * y + dz[j] * z;
                blo[j] = if s < blo[j] { s } else { blo[j] };
                bhi[j] = if s > bhi[j] { s } else { bhi[j] };
            }
        }
        for j in 0..K {
            let (nl, nh) = (blo[j] < lo[j], bhi[j] > hi[j]);
            lob[j] = if nl { bi } else { lob[j] };
            hib[j] = if nh { bi } else { hib[j] };
            lo[j] = if nl { blo[j] } else { lo[j] };
            hi[j] = if nh { bhi[j] } else { hi[j] };
        }
    }
    let n = points.len();
    let find = |j: usize, b: usize, v: Real| first_in_block(b, B, n, |i| proj(points[i], j) == v);
    core::array::from_fn(|j| (find(j, lob[j], lo[j]), find(j, hib[j], hi[j])))
}

/// The first `N` slab normals of the k-DOP as rows, padded to `K` with copies of the first.
fn kdop_dirs<const N: usize, const K: usize>() -> [[Real; 3]; K] {
    core::array::from_fn(|j| {
        let n = Kdop::<N>::normal(if j < N { j } else { 0 });
        [n.x, n.y, n.z]
    })
}

// =============================================================================================
// DiTO (Larsson & Källberg 2011).

/// DiTO-14: the Larsson–Källberg ditetrahedron OBB with the 7 slab normals of the 14-DOP
/// (RTR4 §22.3.4).
///
/// As the paper: extremal points along the 7 normals; the best box starts as the AABB; the
/// base triangle joins the farthest extremal pair with the extremal point farthest from their
/// line; the extremal points lowest and highest along its normal raise two tetrahedra on it;
/// each of the seven triangles gives three candidate boxes (axes: an edge, the normal, their
/// cross product), measured by surface area over the extremal points; the best is fitted to
/// all points and kept only if its area beats the AABB's. Degenerate extremal sets fall back
/// as in the paper: all coincident → the AABB; collinear → a box along their line; coplanar →
/// the base triangle's three boxes only. Linear time; approximate fit (RTR4 and the paper
/// quote a mean area ratio of about 1.08 to the tightest box); containment exact.
pub fn dito14(points: &[Vec3]) -> Result<Obb, BoundError> {
    dito::<7, 8>(points)
}

/// DiTO-26: as [`dito14`] with the 13 slab normals of the 26-DOP (RTR4 §22.3.4).
///
/// More extremal points: slightly tighter boxes on average for a slightly slower first pass.
/// Approximate fit; containment exact.
pub fn dito26(points: &[Vec3]) -> Result<Obb, BoundError> {
    dito::<13, 16>(points)
}

fn dito<const N: usize, const K: usize>(points: &[Vec3]) -> Result<Obb, BoundError> {
    let sc = scan(points)?;
    let ex = extremes(points, &kdop_dirs::<N, K>());
    let sel: Vec<DVec3> = ex[..N]
        .iter()
        .flat_map(|&(a, b)| [d3(points[a]), d3(points[b])])
        .collect();
    let aabb_len = d3(sc.hi) - d3(sc.lo);
    let best = dito_axes(&sel, aabb_len, ObbCriterion::Area);
    let axes = match best {
        DitoAxes::Aabb => return aabb_box(points, &sc),
        DitoAxes::Line(u) => {
            let v = any_perp(u);
            [u, v, u.cross(v)]
        }
        DitoAxes::Box(ax) => ax,
    };
    let f = finalize(points, &sc, axes)?;
    if less(
        score_of(aabb_len, ObbCriterion::Area),
        score_of(d3(f.obb.half) * 2.0, ObbCriterion::Area),
    ) {
        aabb_box(points, &sc)
    } else {
        Ok(f.obb)
    }
}

enum DitoAxes {
    /// The extremal points coincide (or no candidate beat the AABB).
    Aabb,
    /// The extremal points are collinear along this unit direction.
    Line(DVec3),
    /// The best axes and their score over the extremal points.
    Box([DVec3; 3]),
}

fn normalize_or_zero(v: DVec3) -> DVec3 {
    let l = v.length();
    if l > 0.0 && l.is_finite() {
        v / l
    } else {
        DVec3::ZERO
    }
}

/// The paper's candidate evaluation for one triangle: normal `n`, edge directions `e`.
fn dito_triangle(
    sel: &[DVec3],
    n: DVec3,
    e: [DVec3; 3],
    crit: ObbCriterion,
    best: &mut Score,
    best_axes: &mut Option<[DVec3; 3]>,
    all: Option<&mut Vec<(Score, [DVec3; 3])>>,
) {
    if n == DVec3::ZERO {
        return;
    }
    let (mut nlo, mut nhi) = (f64::INFINITY, f64::NEG_INFINITY);
    for &p in sel {
        let s = p.dot(n);
        nlo = nlo.min(s);
        nhi = nhi.max(s);
    }
    let mut all = all;
    for &ei in &e {
        if ei == DVec3::ZERO {
            continue;
        }
        let m = normalize_or_zero(ei.cross(n));
        if m == DVec3::ZERO {
            continue;
        }
        let (mut elo, mut ehi, mut mlo, mut mhi) = (
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
        );
        for &p in sel {
            let a = p.dot(ei);
            let b = p.dot(m);
            elo = elo.min(a);
            ehi = ehi.max(a);
            mlo = mlo.min(b);
            mhi = mhi.max(b);
        }
        let s = score_of(DVec3::new(ehi - elo, nhi - nlo, mhi - mlo), crit);
        if let Some(v) = all.as_deref_mut() {
            v.push((s, [ei, n, m]));
        }
        if less(s, *best) {
            *best = s;
            *best_axes = Some([ei, n, m]);
        }
    }
}

/// The DiTO search over the extremal points `sel` (pairs `[min_i, max_i]` interleaved).
fn dito_axes(sel: &[DVec3], aabb_len: DVec3, crit: ObbCriterion) -> DitoAxes {
    dito_axes_all(sel, aabb_len, crit, None)
}

fn dito_axes_all(
    sel: &[DVec3],
    aabb_len: DVec3,
    crit: ObbCriterion,
    all: Option<&mut Vec<(Score, [DVec3; 3])>>,
) -> DitoAxes {
    let mut all = all;
    let scale = aabb_len.max_element();
    let eps = scale * (Real::EPSILON as f64) * 16.0;
    if sel.len() < 2 || !(scale > 0.0) {
        return DitoAxes::Aabb;
    }
    // Farthest pair among the slab pairs.
    let (mut p0, mut p1, mut dmax) = (sel[0], sel[1], -1.0);
    for pair in sel.chunks_exact(2) {
        let d = (pair[0] - pair[1]).length_squared();
        if d > dmax {
            dmax = d;
            p0 = pair[0];
            p1 = pair[1];
        }
    }
    if dmax.sqrt() <= eps {
        return DitoAxes::Aabb;
    }
    let e0 = (p0 - p1) / dmax.sqrt();
    // Farthest point from the line p0 + t e0.
    let (mut p2, mut d2) = (p0, -1.0);
    for &q in sel {
        let w = q - p0;
        let d = (w - e0 * w.dot(e0)).length_squared();
        if d > d2 {
            d2 = d;
            p2 = q;
        }
    }
    if d2.sqrt() <= eps {
        return DitoAxes::Line(e0);
    }
    let e1 = normalize_or_zero(p1 - p2);
    let e2 = normalize_or_zero(p2 - p0);
    let n = normalize_or_zero(e1.cross(e0));
    let mut best = score_of(aabb_len, crit);
    let mut best_axes = None;
    let mut eval = |n: DVec3, e: [DVec3; 3]| {
        dito_triangle(
            sel,
            n,
            e,
            crit,
            &mut best,
            &mut best_axes,
            all.as_deref_mut(),
        )
    };
    eval(n, [e0, e1, e2]);
    // The two tetrahedra.
    let tri = p0.dot(n);
    let (mut q0, mut q1, mut hi, mut lo) = (p0, p0, f64::NEG_INFINITY, f64::INFINITY);
    for &q in sel {
        let s = q.dot(n);
        if s > hi {
            hi = s;
            q0 = q;
        }
        if s < lo {
            lo = s;
            q1 = q;
        }
    }
    for (q, ok) in [(q0, hi - tri > eps), (q1, tri - lo > eps)] {
        if !ok {
            continue;
        }
        let f0 = normalize_or_zero(q - p0);
        let f1 = normalize_or_zero(q - p1);
        let f2 = normalize_or_zero(q - p2);
        eval(normalize_or_zero(f1.cross(e0)), [e0, f1, f0]);
        eval(normalize_or_zero(f2.cross(e1)), [e1, f2, f1]);
        eval(normalize_or_zero(f0.cross(e2)), [e2, f0, f2]);
    }
    match best_axes {
        Some(ax) => DitoAxes::Box(ax),
        None => DitoAxes::Aabb,
    }
}

// =============================================================================================
// 2-D hulls and rotating calipers.

#[inline]
fn cross2(o: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
}

/// Counter-clockwise convex hull (Andrew's monotone chain) of `pts`, collinear points
/// dropped; `pts` is sorted in place. Fewer than 3 points come back when the set is collinear.
fn hull2(pts: &mut [[f64; 2]], out: &mut Vec<[f64; 2]>) {
    out.clear();
    pts.sort_unstable_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    let mut n = 0;
    for i in 0..pts.len() {
        if n == 0 || pts[i] != pts[n - 1] {
            pts[n] = pts[i];
            n += 1;
        }
    }
    let pts = &pts[..n];
    if n < 3 {
        out.extend_from_slice(pts);
        return;
    }
    for &p in pts {
        while out.len() >= 2 && cross2(out[out.len() - 2], out[out.len() - 1], p) <= 0.0 {
            out.pop();
        }
        out.push(p);
    }
    let t = out.len() + 1;
    for &p in pts.iter().rev().skip(1) {
        while out.len() >= t && cross2(out[out.len() - 2], out[out.len() - 1], p) <= 0.0 {
            out.pop();
        }
        out.push(p);
    }
    out.pop();
}

/// The best rectangle around the convex CCW polygon `p` for a box whose third length is `h`:
/// its score and the unit direction of one side. The optimum of `ab·h` and of
/// `ab + h(a + b)` over orientations has a side flush with a polygon edge (both are
/// log-concave in the angle between two such orientations), so the edges are enough; the
/// calipers visit them in linear time.
fn calipers(p: &[[f64; 2]], h: f64, crit: ObbCriterion) -> (Score, [f64; 2]) {
    let m = p.len();
    if m == 0 {
        return (score_of(DVec3::new(0.0, 0.0, h), crit), [1.0, 0.0]);
    }
    if m < 3 {
        let d = [p[m - 1][0] - p[0][0], p[m - 1][1] - p[0][1]];
        let l = (d[0] * d[0] + d[1] * d[1]).sqrt();
        let dir = if l > 0.0 {
            [d[0] / l, d[1] / l]
        } else {
            [1.0, 0.0]
        };
        return (score_of(DVec3::new(l, 0.0, h), crit), dir);
    }
    #[inline(always)]
    fn dot(a: [f64; 2], b: [f64; 2]) -> f64 {
        a[0] * b[0] + a[1] * b[1]
    }
    if m <= CALIPERS_SMALL {
        return calipers_small(p, h, crit);
    }
    // Edge vectors are not normalized: the pointer moves compare projections on one
    // direction (scale-free), and lengths are divided by |d| only where a score is formed.
    let edge = |i: usize| {
        let a = p[i];
        let b = p[if i + 1 == m { 0 } else { i + 1 }];
        [b[0] - a[0], b[1] - a[1]]
    };
    let next = |i: usize| if i + 1 == m { 0 } else { i + 1 };
    let e = edge(0);
    let nrm = [-e[1], e[0]];
    let (mut jmax, mut jmin, mut kn) = (0, 0, 0);
    for i in 1..m {
        if dot(p[i], e) > dot(p[jmax], e) {
            jmax = i;
        }
        if dot(p[i], e) < dot(p[jmin], e) {
            jmin = i;
        }
        if dot(p[i], nrm) > dot(p[kn], nrm) {
            kn = i;
        }
    }
    let mut best = (score_of(DVec3::splat(f64::INFINITY), crit), [1.0, 0.0]);
    for i in 0..m {
        let e = edge(i);
        let l2 = dot(e, e);
        if !(l2 > 0.0) {
            continue;
        }
        let nrm = [-e[1], e[0]];
        let mut steps = 0;
        while steps < m && dot(p[next(jmax)], e) >= dot(p[jmax], e) {
            jmax = next(jmax);
            steps += 1;
        }
        steps = 0;
        while steps < m && dot(p[next(jmin)], e) <= dot(p[jmin], e) {
            jmin = next(jmin);
            steps += 1;
        }
        steps = 0;
        while steps < m && dot(p[next(kn)], nrm) >= dot(p[kn], nrm) {
            kn = next(kn);
            steps += 1;
        }
        let a = dot(p[jmax], e) - dot(p[jmin], e);
        let b = dot(p[kn], nrm) - dot(p[i], nrm);
        consider_edge(&mut best, a, b, l2, e, h, crit);
    }
    best
}

/// The rectangle on edge direction `e` (`l2 = |e|²`) with unnormalized sides `a·|e|` along it and
/// `b·|e|` across it, the box's height `h`: kept in `best` when it scores lower. For the volume
/// the square root is skipped unless this edge can be the best.
#[inline(always)]
fn consider_edge(
    best: &mut (Score, [f64; 2]),
    a: f64,
    b: f64,
    l2: f64,
    e: [f64; 2],
    h: f64,
    crit: ObbCriterion,
) {
    if matches!(crit, ObbCriterion::Volume) && a * b / l2 * h > best.0 .0 {
        return;
    }
    let l = l2.sqrt();
    let s = score_of(DVec3::new(a / l, b / l, h), crit);
    if less(s, best.0) {
        *best = (s, [e[0] / l, e[1] / l]);
    }
}

/// Polygons up to this many vertices go to [`calipers_small`].
const CALIPERS_SMALL: usize = 32;

/// [`calipers`] for a small polygon (at least 3 vertices): each edge's rectangle from the
/// extremes over every vertex, by branch-free minima and maxima instead of moving pointers
/// (on a few dozen vertices the pointers' unpredictable loop exits cost more than the extra
/// products). The same rectangles as the calipers, so the same answer.
fn calipers_small(p: &[[f64; 2]], h: f64, crit: ObbCriterion) -> (Score, [f64; 2]) {
    let m = p.len();
    let mut xs = [0.0f64; CALIPERS_SMALL];
    let mut ys = [0.0f64; CALIPERS_SMALL];
    for (i, q) in p.iter().take(CALIPERS_SMALL).enumerate() {
        xs[i] = q[0];
        ys[i] = q[1];
    }
    let (xs, ys) = (&xs[..m], &ys[..m]);
    let mut best = (score_of(DVec3::splat(f64::INFINITY), crit), [1.0, 0.0]);
    for i in 0..m {
        let j = if i + 1 == m { 0 } else { i + 1 };
        let e = [xs[j] - xs[i], ys[j] - ys[i]];
        let l2 = e[0] * e[0] + e[1] * e[1];
        if !(l2 > 0.0) {
            continue;
        }
        let (mut lo, mut hi, mut top) = (f64::INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY);
        for k in 0..m {
            let s = xs[k] * e[0] + ys[k] * e[1];
            let t = ys[k] * e[0] - xs[k] * e[1];
            lo = if s < lo { s } else { lo };
            hi = if s > hi { s } else { hi };
            top = if t > top { t } else { top };
        }
        let a = hi - lo;
        let b = top - (ys[i] * e[0] - xs[i] * e[1]);
        consider_edge(&mut best, a, b, l2, e, h, crit);
    }
    best
}

/// Scratch buffers for the 2-D steps.
#[derive(Default)]
struct Scratch {
    proj: Vec<[f64; 2]>,
    hull: Vec<[f64; 2]>,
    /// The polytope vertex of each entry of `proj` and of `hull` (silhouette walks only).
    proj_idx: Vec<u32>,
    hull_idx: Vec<u32>,
    stamp: Vec<u32>,
    epoch: u32,
    hint: usize,
    hint2: usize,
    hint_u: usize,
}

/// Projects `pts` on the plane spanned by the unit, orthogonal `u` and `v` and returns the
/// 2-D hull in `sc.hull`; also returns the extent along `w`. Points strictly inside the
/// octagon of the eight extremes in the directions `x`, `y`, `x ± y` are dropped before the
/// sort (Akl–Toussaint).
fn project_hull(pts: &[DVec3], u: DVec3, v: DVec3, w: DVec3, sc: &mut Scratch) -> f64 {
    /// The octagon's keys: `x`, `−x`, `y`, `−y`, `x + y`, `−x − y`, `x − y`, `y − x`.
    #[inline(always)]
    fn keys(q: [f64; 2]) -> [f64; 8] {
        [
            q[0],
            -q[0],
            q[1],
            -q[1],
            q[0] + q[1],
            -q[0] - q[1],
            q[0] - q[1],
            q[1] - q[0],
        ]
    }
    sc.proj.clear();
    if pts.is_empty() {
        sc.hull.clear();
        return 0.0;
    }
    // One branch-free pass: the projections, the extent along `w` and the eight maxima.
    // With each maximum, the first point reaching it (strictly greater keys only move it).
    let (mut wlo, mut whi) = (f64::INFINITY, f64::NEG_INFINITY);
    let mut extv = [f64::NEG_INFINITY; 8];
    let mut at = [0u32; 8];
    for (i, &p) in pts.iter().enumerate() {
        let q = [p.dot(u), p.dot(v)];
        let s = p.dot(w);
        wlo = wlo.min(s);
        whi = whi.max(s);
        let k8 = keys(q);
        for k in 0..8 {
            let up = k8[k] > extv[k];
            extv[k] = if up { k8[k] } else { extv[k] };
            at[k] = if up { i as u32 } else { at[k] };
        }
        sc.proj.push(q);
    }
    if sc.proj.len() > 12 {
        let ext: [[f64; 2]; 8] = at.map(|i| sc.proj[i as usize]);
        // The octagon, counter-clockwise: +x, +x+y, +y, −x+y, −x, −x−y, −y, +x−y.
        let oct = [
            ext[0], ext[4], ext[2], ext[7], ext[1], ext[5], ext[3], ext[6],
        ];
        let mut poly = [[0.0f64; 2]; 8];
        let mut n = 0;
        for &q in &oct {
            if n == 0 || q != poly[n - 1] {
                poly[n] = q;
                n += 1;
            }
        }
        while n > 1 && poly[n - 1] == poly[0] {
            n -= 1;
        }
        if n >= 3 {
            // Edges as (start, direction), cycled to eight (a repeated edge repeats its test):
            // q is strictly inside when strictly left of all. Kept points are compacted in
            // place without a branch.
            let edges: [([f64; 2], [f64; 2]); 8] = core::array::from_fn(|i| {
                let i = i % n;
                let a = poly[i];
                let b = poly[if i + 1 == n { 0 } else { i + 1 }];
                (a, [b[0] - a[0], b[1] - a[1]])
            });
            let proj = &mut sc.proj;
            let mut kept = 0;
            for i in 0..proj.len() {
                let q = proj[i];
                let mut out = false;
                for (a, d) in &edges {
                    out |= d[0] * (q[1] - a[1]) - d[1] * (q[0] - a[0]) <= 0.0;
                }
                proj[kept] = q;
                kept += out as usize;
            }
            proj.truncate(kept);
            proj.extend_from_slice(&poly[..n]);
        }
    }
    let mut proj = std::mem::take(&mut sc.proj);
    hull2(&mut proj, &mut sc.hull);
    sc.proj = proj;
    whi - wlo
}

/// Half-edge topology of a closed, triangulated convex polytope: the silhouette in any
/// direction is then a walk along its edges (no projection of every vertex, no sort).
struct Topo {
    v: Vec<DVec3>,
    f: Vec<[u32; 3]>,
    /// Area normal of each face (outward).
    fnorm: Vec<DVec3>,
    /// The opposite half-edge of each half-edge `3·face + k` (from `f[k]` to `f[k+1]`).
    twin: Vec<u32>,
    /// Vertex adjacency (CSR): neighbours of vertex `i` are `nb[start[i]..start[i + 1]]`.
    start: Vec<u32>,
    nb: Vec<u32>,
    /// Outgoing half-edge of each adjacency entry (`nb[j]` is its head).
    out: Vec<u32>,
    /// The largest coordinate magnitude (for rounding tolerances).
    scale: f64,
}

impl Topo {
    /// The topology of `faces` over `v`; `None` unless every half-edge has exactly one twin.
    fn new(v: &[DVec3], faces: &[[u32; 3]]) -> Option<Topo> {
        let n = v.len();
        if faces.is_empty() || n < 4 || faces.len() > (u32::MAX / 3) as usize {
            return None;
        }
        let mut start = vec![0u32; n + 1];
        for f in faces {
            for k in 0..3 {
                let a = *f.get(k)? as usize;
                if a >= n {
                    return None;
                }
                start[a + 1] += 1;
            }
        }
        for i in 0..n {
            start[i + 1] += start[i];
        }
        // Outgoing half-edges per vertex.
        let mut fill = start.clone();
        let mut out = vec![0u32; 3 * faces.len()];
        for (fi, f) in faces.iter().enumerate() {
            for (k, &a) in f.iter().enumerate() {
                let a = a as usize;
                out[fill[a] as usize] = (3 * fi + k) as u32;
                fill[a] += 1;
            }
        }
        let head = |h: u32| {
            let (fi, k) = ((h / 3) as usize, (h % 3) as usize);
            faces[fi][(k + 1) % 3]
        };
        let mut twin = vec![u32::MAX; 3 * faces.len()];
        let mut nb = vec![0u32; 3 * faces.len()];
        for (fi, f) in faces.iter().enumerate() {
            for k in 0..3 {
                let h = (3 * fi + k) as u32;
                let (a, b) = (f[k], f[(k + 1) % 3]);
                let list = &out[start[b as usize] as usize..start[b as usize + 1] as usize];
                let mut found = u32::MAX;
                for &g in list {
                    if head(g) == a {
                        if found != u32::MAX {
                            return None;
                        }
                        found = g;
                    }
                }
                if found == u32::MAX {
                    return None;
                }
                twin[h as usize] = found;
            }
        }
        for i in 0..n {
            for j in start[i]..start[i + 1] {
                nb[j as usize] = head(out[j as usize]);
            }
        }
        let fnorm = faces
            .iter()
            .map(|f| {
                let (a, b, c) = (v[f[0] as usize], v[f[1] as usize], v[f[2] as usize]);
                (b - a).cross(c - a)
            })
            .collect();
        let scale = v.iter().fold(0.0f64, |m, p| m.max(p.abs().max_element()));
        Some(Topo {
            scale,
            v: v.to_vec(),
            f: faces.to_vec(),
            fnorm,
            twin,
            start,
            nb,
            out,
        })
    }

    /// The largest `p·d` over the vertices, by ascent along edges from `hint` (a linear
    /// function has no local maximum on a convex polytope's edge graph but the global one);
    /// `hint` is updated to the vertex found.
    fn support(&self, d: DVec3, hint: &mut usize) -> f64 {
        let mut cur = (*hint).min(self.v.len() - 1);
        let mut val = self.v[cur].dot(d);
        for _ in 0..self.v.len() {
            let mut moved = false;
            for j in self.start[cur]..self.start[cur + 1] {
                let w = self.nb[j as usize] as usize;
                let s = self.v[w].dot(d);
                if s > val {
                    val = s;
                    cur = w;
                    moved = true;
                }
            }
            if !moved {
                break;
            }
        }
        *hint = cur;
        val
    }

    /// The silhouette seen along `w`, projected on `(u, v)` (with `u × v = w`), counter-
    /// clockwise, made convex; `false` when the walk does not close (the caller falls back).
    /// Only the faces around the silhouette are classified (lazily, stamped per walk): the walk
    /// starts at the vertex extreme along `u`, which is on the silhouette.
    fn silhouette(&self, w: DVec3, u: DVec3, v: DVec3, sc: &mut Scratch) -> bool {
        self.silhouette_walk(w, u, v, sc) && self.supports(u, v, &sc.hull, &sc.hull_idx)
    }

    /// [`Topo::silhouette`] without its final check: the walk's polygon, made convex, in
    /// `sc.hull` (`false` only when the walk does not close). Its vertices are projected
    /// vertices and it is convex, so it lies inside the projection even when rounding misled
    /// the walk: good enough for a lower bound, not for an exact score.
    fn silhouette_walk(&self, w: DVec3, u: DVec3, v: DVec3, sc: &mut Scratch) -> bool {
        let nf = self.f.len();
        if sc.stamp.len() != nf {
            sc.stamp.clear();
            sc.stamp.resize(nf, 0);
            sc.epoch = 0;
        }
        sc.epoch += 1;
        if sc.epoch >= u32::MAX / 2 {
            sc.stamp.iter_mut().for_each(|x| *x = 0);
            sc.epoch = 1;
        }
        let epoch = sc.epoch;
        let fnorm = &self.fnorm;
        let stamp = &mut sc.stamp;
        let mut front = |fi: usize| -> bool {
            let st = stamp[fi];
            if st >> 1 == epoch {
                st & 1 == 1
            } else {
                let f = fnorm[fi].dot(w) > 0.0;
                stamp[fi] = (epoch << 1) | f as u32;
                f
            }
        };
        let face = |h: u32| (h / 3) as usize;
        let next = |h: u32| if h % 3 == 2 { h - 2 } else { h + 1 };
        // A boundary half-edge out of the vertex extreme along u.
        let mut hint = sc.hint_u;
        self.support(u, &mut hint);
        sc.hint_u = hint;
        let mut startp = u32::MAX;
        for j in self.start[hint]..self.start[hint + 1] {
            let g = self.out[j as usize];
            if front(face(g)) && !front(face(self.twin[g as usize])) {
                startp = g;
                break;
            }
        }
        if startp == u32::MAX {
            'find: for fi in 0..nf {
                if front(fi) {
                    for k in 0..3 {
                        let h = (3 * fi + k) as u32;
                        if !front(face(self.twin[h as usize])) {
                            startp = h;
                            break 'find;
                        }
                    }
                }
            }
        }
        if startp == u32::MAX {
            return false;
        }
        sc.proj.clear();
        sc.proj_idx.clear();
        let mut h = startp;
        let limit = 3 * nf;
        let mut steps = 0;
        loop {
            let a = self.f[face(h)][(h % 3) as usize] as usize;
            let p = self.v[a];
            sc.proj.push([p.dot(u), p.dot(v)]);
            sc.proj_idx.push(a as u32);
            let mut g = next(h);
            let mut guard = 0;
            while front(face(self.twin[g as usize])) {
                g = next(self.twin[g as usize]);
                guard += 1;
                if guard > limit {
                    return false;
                }
            }
            h = g;
            steps += 1;
            if h == startp {
                break;
            }
            if steps > limit {
                return false;
            }
        }
        convexify(&sc.proj, &sc.proj_idx, &mut sc.hull, &mut sc.hull_idx);
        // Left turns only, from the lowest vertex; it winds once (so it is convex and simple)
        // exactly when its heights rise and then fall.
        let mut falling = false;
        for i in 1..sc.hull.len() {
            let (a, b) = (sc.hull[i - 1][1], sc.hull[i][1]);
            if b < a {
                falling = true;
            } else if b > a && falling {
                return false;
            }
        }
        sc.hull.len() >= 3
    }

    /// Checks that every edge of the convex CCW polygon `poly` (projections on `(u, v)` of the
    /// vertices `idx`) lies on a supporting line of the polytope's projection: the edge's
    /// first vertex must be at least as far along the edge's outward normal as each of its
    /// neighbours (up to rounding), which on a convex polytope makes it the farthest vertex of
    /// all. Then the polygon is the projection (its vertices are projected vertices, and no
    /// vertex lies outside it). A walk misled by rounding (faces nearly edge-on classified
    /// inconsistently, so the front faces are not one disk) fails this check.
    fn supports(&self, u: DVec3, v: DVec3, poly: &[[f64; 2]], idx: &[u32]) -> bool {
        let m = poly.len();
        if m < 3 || idx.len() != m {
            return false;
        }
        let tol = 64.0 * f64::EPSILON * self.scale;
        for i in 0..m {
            let a = poly[i];
            let b = poly[if i + 1 == m { 0 } else { i + 1 }];
            let d = [b[0] - a[0], b[1] - a[1]];
            let l = (d[0] * d[0] + d[1] * d[1]).sqrt();
            if !(l > 0.0) {
                return false;
            }
            let dir = u * (d[1] / l) - v * (d[0] / l);
            let ia = idx[i] as usize;
            let Some(&pa) = self.v.get(ia) else {
                return false;
            };
            let top = pa.dot(dir) + tol;
            for j in self.start[ia]..self.start[ia + 1] {
                if self.v[self.nb[j as usize] as usize].dot(dir) > top {
                    return false;
                }
            }
        }
        true
    }
}

/// A convex, counter-clockwise polygon from a counter-clockwise cycle that is convex up to
/// rounding: a Graham scan over the cycle from its lowest vertex (drops repeated, collinear
/// and reflex vertices).
/// `idx` holds a label per cycle vertex (the polytope vertex it projects); the labels of the
/// kept vertices go to `out_idx`.
fn convexify(cyc: &[[f64; 2]], idx: &[u32], out: &mut Vec<[f64; 2]>, out_idx: &mut Vec<u32>) {
    out.clear();
    out_idx.clear();
    let n = cyc.len().min(idx.len());
    if n == 0 {
        return;
    }
    let mut s = 0;
    for i in 1..n {
        if cyc[i][1] < cyc[s][1] || (cyc[i][1] == cyc[s][1] && cyc[i][0] < cyc[s][0]) {
            s = i;
        }
    }
    for j in 0..n {
        let k = (s + j) % n;
        let p = cyc[k];
        while out.len() >= 2 && cross2(out[out.len() - 2], out[out.len() - 1], p) <= 0.0 {
            out.pop();
            out_idx.pop();
        }
        if out.last() != Some(&p) {
            out.push(p);
            out_idx.push(idx[k]);
        }
    }
    while out.len() >= 3 && cross2(out[out.len() - 2], out[out.len() - 1], out[0]) <= 0.0 {
        out.pop();
        out_idx.pop();
    }
}

/// What a local search evaluates rotations on: a point set, or a convex polytope's topology
/// (silhouettes by edge walks).
#[derive(Clone, Copy)]
enum Shape<'a> {
    Points(&'a [DVec3]),
    Hull(&'a Topo),
}

impl Shape<'_> {
    fn pts(&self) -> &[DVec3] {
        match self {
            Shape::Points(p) => p,
            Shape::Hull(t) => &t.v,
        }
    }
}

/// The best rotation of the box about its axis `k` (exact over rotations about that axis, by
/// calipers on the projected hull): the new score and axes.
fn rotate_about(
    sh: Shape,
    axes: &[DVec3; 3],
    k: usize,
    crit: ObbCriterion,
    sc: &mut Scratch,
) -> (Score, [DVec3; 3]) {
    let inf = (f64::INFINITY, f64::INFINITY);
    rotate_about_below(sh, axes, k, crit, sc, inf).unwrap_or((inf, *axes))
}

/// [`rotate_about`], giving up (`None`) as soon as a lower bound shows the result cannot
/// beat `bound`: a large projected hull is first measured on every few of its vertices (a
/// convex polygon inside it, so its best rectangle is no larger).
fn rotate_about_below(
    sh: Shape,
    axes: &[DVec3; 3],
    k: usize,
    crit: ObbCriterion,
    sc: &mut Scratch,
    bound: Score,
) -> Option<(Score, [DVec3; 3])> {
    let w = axes[k];
    let u0 = axes[(k + 1) % 3];
    let v0 = axes[(k + 2) % 3];
    let h = match sh {
        Shape::Hull(t) if t.silhouette(w, u0, v0, sc) => {
            let mut hint = sc.hint;
            let hi = t.support(w, &mut hint);
            let mut hint2 = sc.hint2;
            let lo = -t.support(-w, &mut hint2);
            sc.hint = hint;
            sc.hint2 = hint2;
            hi - lo
        }
        _ => project_hull(sh.pts(), u0, v0, w, sc),
    };
    let m = sc.hull.len();
    if m > 96 && bound.0.is_finite() {
        let step = m / 32;
        sc.proj.clear();
        sc.proj.extend(sc.hull.iter().step_by(step).copied());
        if !less(calipers(&sc.proj, h, crit).0, bound) {
            return None;
        }
    }
    let (s, e) = calipers(&sc.hull, h, crit);
    let u = u0 * e[0] + v0 * e[1];
    let v = v0 * e[0] - u0 * e[1];
    let mut out = *axes;
    out[(k + 1) % 3] = u;
    out[(k + 2) % 3] = v;
    Some((s, out))
}

/// Coordinate descent over rotations about the box's own axes, each step exact (calipers),
/// until no axis improves or `max_steps` steps are taken.
fn descend(
    sh: Shape,
    axes: [DVec3; 3],
    crit: ObbCriterion,
    sc: &mut Scratch,
    max_steps: usize,
) -> (Score, [DVec3; 3]) {
    let mut left = max_steps;
    descend_while(sh, axes, crit, sc, 0, || {
        let go = left > 0;
        left = left.saturating_sub(1);
        go
    })
}

/// [`descend`] starting with the turn about axis `first`, taking a step only while `step()`
/// allows one (it is asked before each step). Starting past axis 0 means the box is already
/// optimal about axis 0.
fn descend_while(
    sh: Shape,
    axes: [DVec3; 3],
    crit: ObbCriterion,
    sc: &mut Scratch,
    first: usize,
    mut step: impl FnMut() -> bool,
) -> (Score, [DVec3; 3]) {
    let mut axes = orthonormalize(axes);
    let mut best = score_axes(sh.pts(), &axes, crit);
    let mut stale = 0;
    let mut k = first;
    // Until one step has improved, all three axes must be tried (two when axis 0 is known
    // optimal); after that, a step leaves the box optimal about its axis, so two failures in a
    // row mean all three are.
    let mut need = if first == 0 { 3 } else { 2 };
    while step() {
        let (s, a) = rotate_about(sh, &axes, k, crit, sc);
        if improves(s, best) {
            best = s;
            axes = orthonormalize(a);
            stale = 0;
            need = 2;
        } else {
            stale += 1;
            if stale >= need {
                break;
            }
        }
        k = (k + 1) % 3;
    }
    (best, axes)
}

/// The convex hull of a small point set (up to about a hundred points) as faces, by
/// incremental insertion with exact orientation signs; `None` for flat sets.
fn small_hull(p: &[DVec3]) -> Option<Vec<[u32; 3]>> {
    let n = p.len();
    if n < 4 {
        return None;
    }
    let a3 = |i: usize| [p[i].x, p[i].y, p[i].z];
    let o3 =
        |a: usize, b: usize, c: usize, d: usize| crate::exact::orient3d(a3(a), a3(b), a3(c), a3(d));
    // Initial tetrahedron.
    let i0 = 0;
    let i1 = (1..n).max_by(|&x, &y| {
        (p[x] - p[i0])
            .length_squared()
            .total_cmp(&(p[y] - p[i0]).length_squared())
    })?;
    let d = p[i1] - p[i0];
    let i2 = (0..n).max_by(|&x, &y| {
        d.cross(p[x] - p[i0])
            .length_squared()
            .total_cmp(&d.cross(p[y] - p[i0]).length_squared())
    })?;
    let nrm = d.cross(p[i2] - p[i0]);
    let i3 = (0..n)
        .filter(|&x| o3(i0, i1, i2, x) != 0)
        .max_by(|&x, &y| {
            nrm.dot(p[x] - p[i0])
                .abs()
                .total_cmp(&nrm.dot(p[y] - p[i0]).abs())
        })?;
    let mut faces: Vec<[u32; 3]> = Vec::new();
    let tet = [i0, i1, i2, i3];
    for &(a, b, c, d) in &[(0, 1, 2, 3), (0, 3, 1, 2), (1, 3, 2, 0), (0, 2, 3, 1)] {
        let (a, b, c, d) = (tet[a], tet[b], tet[c], tet[d]);
        // The fourth vertex must lie below (inside).
        if o3(a, b, c, d) > 0 {
            faces.push([a as u32, b as u32, c as u32]);
        } else {
            faces.push([a as u32, c as u32, b as u32]);
        }
    }
    let mut visible = Vec::new();
    let mut edges: Vec<(u32, u32)> = Vec::new();
    for q in 0..n {
        if tet.contains(&q) {
            continue;
        }
        visible.clear();
        visible.extend(
            faces
                .iter()
                .map(|f| o3(f[0] as usize, f[1] as usize, f[2] as usize, q) < 0),
        );
        if !visible.iter().any(|&x| x) {
            continue;
        }
        edges.clear();
        for (f, _) in faces.iter().zip(&visible).filter(|(_, &v)| v) {
            for k in 0..3 {
                edges.push((f[k], f[(k + 1) % 3]));
            }
        }
        let horizon: Vec<(u32, u32)> = edges
            .iter()
            .copied()
            .filter(|&(a, b)| !edges.contains(&(b, a)))
            .collect();
        let mut keep = Vec::with_capacity(faces.len());
        for (f, &v) in faces.iter().zip(&visible) {
            if !v {
                keep.push(*f);
            }
        }
        faces = keep;
        for (a, b) in horizon {
            faces.push([a, b, q as u32]);
        }
    }
    Some(faces)
}

/// The box with axes `axes` rotated by the rotation vector `w` (Rodrigues).
fn rotated(axes: &[DVec3; 3], w: DVec3) -> [DVec3; 3] {
    let t = w.length();
    if !(t > 0.0) {
        return *axes;
    }
    let k = w / t;
    let (s, c) = t.sin_cos();
    let r = |v: DVec3| v * c + k.cross(v) * s + k * (k.dot(v) * (1.0 - c));
    [r(axes[0]), r(axes[1]), r(axes[2])]
}

/// Nelder–Mead over small rotations (rotation vectors) of the box: a continuous local search
/// that is not confined to rotations about the box's axes.
fn nelder_mead(
    pts: &[DVec3],
    axes: [DVec3; 3],
    crit: ObbCriterion,
    step: f64,
    max_evals: usize,
) -> (Score, [DVec3; 3]) {
    // Rotation vectors in the box's own frame, so the search does not depend on how the
    // input is oriented.
    let world = |w: DVec3| axes[0] * w.x + axes[1] * w.y + axes[2] * w.z;
    let f = |w: DVec3| score_axes(pts, &rotated(&axes, world(w)), crit);
    let mut xs = [
        DVec3::ZERO,
        DVec3::X * step,
        DVec3::Y * step,
        DVec3::Z * step,
    ];
    let mut fs = [f(xs[0]), f(xs[1]), f(xs[2]), f(xs[3])];
    let mut evals = 4;
    while evals < max_evals {
        // Order.
        let mut idx = [0usize, 1, 2, 3];
        idx.sort_by(|&a, &b| {
            if less(fs[a], fs[b]) {
                std::cmp::Ordering::Less
            } else if less(fs[b], fs[a]) {
                std::cmp::Ordering::Greater
            } else {
                std::cmp::Ordering::Equal
            }
        });
        xs = [xs[idx[0]], xs[idx[1]], xs[idx[2]], xs[idx[3]]];
        fs = [fs[idx[0]], fs[idx[1]], fs[idx[2]], fs[idx[3]]];
        let size = (1..4).map(|i| (xs[i] - xs[0]).length()).fold(0.0, f64::max);
        if size < 1e-10 {
            break;
        }
        let cen = (xs[0] + xs[1] + xs[2]) / 3.0;
        let xr = cen + (cen - xs[3]);
        let fr = f(xr);
        evals += 1;
        if less(fr, fs[0]) {
            let xe = cen + (cen - xs[3]) * 2.0;
            let fe = f(xe);
            evals += 1;
            if less(fe, fr) {
                xs[3] = xe;
                fs[3] = fe;
            } else {
                xs[3] = xr;
                fs[3] = fr;
            }
        } else if less(fr, fs[2]) {
            xs[3] = xr;
            fs[3] = fr;
        } else {
            let (xc, fc) = if less(fr, fs[3]) {
                let xc = cen + (xr - cen) * 0.5;
                (xc, f(xc))
            } else {
                let xc = cen + (xs[3] - cen) * 0.5;
                (xc, f(xc))
            };
            evals += 1;
            if less(fc, fs[3]) && less(fc, fr) || less(fc, fs[3]) {
                xs[3] = xc;
                fs[3] = fc;
            } else {
                for i in 1..4 {
                    xs[i] = xs[0] + (xs[i] - xs[0]) * 0.5;
                    fs[i] = f(xs[i]);
                }
                evals += 3;
            }
        }
    }
    let mut b = 0;
    for i in 1..4 {
        if less(fs[i], fs[b]) {
            b = i;
        }
    }
    (fs[b], orthonormalize(rotated(&axes, world(xs[b]))))
}

/// The points that can fix the box's extents under rotations up to about `phi` radians: those
/// within `2·phi·R` of one of its faces (`R` the largest distance from the box's centre).
fn active_set(pts: &[DVec3], axes: &[DVec3; 3], phi: f64) -> Vec<DVec3> {
    let mut lo = DVec3::splat(f64::INFINITY);
    let mut hi = DVec3::splat(f64::NEG_INFINITY);
    let m = |p: DVec3| DVec3::new(p.dot(axes[0]), p.dot(axes[1]), p.dot(axes[2]));
    for &p in pts {
        let s = m(p);
        lo = lo.min(s);
        hi = hi.max(s);
    }
    let mid = (lo + hi) * 0.5;
    let r = pts
        .iter()
        .map(|&p| (m(p) - mid).length_squared())
        .fold(0.0, f64::max)
        .sqrt();
    let band = 2.0 * phi * r;
    pts.iter()
        .copied()
        .filter(|&p| {
            let s = m(p);
            let slack = (s - lo).min(hi - s);
            slack.min_element() <= band
        })
        .collect()
}

/// Local refinement: exact axis rotations, then Nelder–Mead over small rotations on the
/// points near the box's faces, alternated until neither improves (scores on all of `pts`).
fn refine(
    sh: Shape,
    axes: [DVec3; 3],
    crit: ObbCriterion,
    sc: &mut Scratch,
    rounds: usize,
    nm_evals: usize,
) -> (Score, [DVec3; 3]) {
    let pts = sh.pts();
    let (mut best, mut axes) = descend(sh, axes, crit, sc, 15);
    for _ in 0..rounds {
        let act = active_set(pts, &axes, 0.05);
        let (_, a) = nelder_mead(&act, axes, crit, 0.02, nm_evals);
        let s = score_axes(pts, &a, crit);
        if !improves(s, best) {
            break;
        }
        let (s2, a2) = descend(sh, a, crit, sc, 15);
        if improves(s2, s) {
            best = s2;
            axes = a2;
        } else {
            best = s;
            axes = a;
        }
    }
    (best, axes)
}

/// `n` directions spread over a hemisphere (a Fibonacci spiral), unit length.
fn sphere_dirs(n: usize) -> Vec<DVec3> {
    let golden = std::f64::consts::PI * (3.0 - 5f64.sqrt());
    (0..n)
        .map(|i| {
            let z = 1.0 - (i as f64 + 0.5) / n as f64;
            let r = (1.0 - z * z).max(0.0).sqrt();
            let t = golden * i as f64;
            DVec3::new(r * t.cos(), r * t.sin(), z)
        })
        .collect()
}

/// The points of `pts` extreme along each of `dirs` (both ends), without repeats.
fn extreme_subset(pts: &[DVec3], dirs: &[DVec3]) -> (Vec<DVec3>, Vec<usize>) {
    let mut idx = Vec::with_capacity(2 * dirs.len());
    for &d in dirs {
        let (mut lo, mut hi) = ((f64::INFINITY, 0usize), (f64::NEG_INFINITY, 0usize));
        for (i, &p) in pts.iter().enumerate() {
            let s = p.dot(d);
            if s < lo.0 {
                lo = (s, i);
            }
            if s > hi.0 {
                hi = (s, i);
            }
        }
        idx.push(lo.1);
        idx.push(hi.1);
    }
    idx.sort_unstable();
    idx.dedup();
    (idx.iter().map(|&i| pts[i]).collect(), idx)
}

mod fast;
mod tight;
pub use fast::fast;
pub use tight::{tight, tight_area, tight_of};

#[cfg(test)]
mod tests {
    use super::*;

    /// [`scan`] (groups of four packed points in the `f64` twin, then the rest; with and
    /// without the AVX2 copy) against a plain pass point by point: the same AABB and the
    /// same tiny-coordinate flag, on sets of 1 to 17 points mixing zeros, signed zeros, tiny
    /// and ordinary coordinates.
    #[test]
    fn scan_matches_a_plain_pass() {
        let vals = [
            0.0,
            -0.0,
            1.5,
            -2.25,
            TINY_COORD * 0.5,
            -TINY_COORD * 0.25,
            Real::MIN_POSITIVE,
            7.0,
        ];
        let mut s = 12345u64;
        let mut next = || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (s >> 33) as usize
        };
        for n in 1..=17usize {
            for _ in 0..200 {
                let p: Vec<Vec3> = (0..n)
                    .map(|_| {
                        Vec3::new(
                            vals[next() % vals.len()],
                            vals[next() % vals.len()],
                            vals[next() % vals.len()],
                        )
                    })
                    .collect();
                let got = scan(&p).unwrap();
                let plain = super::super::with_scalar_passes(|| scan(&p).unwrap());
                assert_eq!((got.lo, got.hi, got.tiny), (plain.lo, plain.hi, plain.tiny));
                let (mut lo, mut hi) = (p[0], p[0]);
                let mut least = Real::INFINITY;
                for q in &p {
                    lo = lo.min(*q);
                    hi = hi.max(*q);
                    for c in q.to_array() {
                        if c != 0.0 {
                            least = least.min(c.abs());
                        }
                    }
                }
                assert_eq!(got.lo, lo, "n {n}: {p:?}");
                assert_eq!(got.hi, hi, "n {n}: {p:?}");
                assert_eq!(got.tiny, least < TINY_COORD, "n {n}: {p:?}");
            }
        }
    }
}
