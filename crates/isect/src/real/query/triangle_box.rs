//! Triangle/AABB overlap by the separating-axis test on 13 axes (RTR4 §22.12,
//! Akenine-Möller 2001).
//!
//! [`sat`] is the book's optimized form in the twin's arithmetic, made conservative: it
//! reports "separated" only when rounding cannot have produced the gap, and decides the few
//! cases inside its error band exactly. [`sat_exact`] decides every case exactly with
//! orientation predicates.

use super::super::geom::{Aabb, Triangle};
use super::super::{to_f64x3, Real, Vec3};
use super::triangle_triangle::pred::{self, Filtered, Pred, Rationals, P2, P3};
use super::Overlaps;
use glam::Vec3Swizzles;

/// True for the `f32` twin (every `f32` is in the exact predicates' fast range).
const IS_F32: bool = (Real::EPSILON as f64) > 1e-10;

/// Widening factor of the error band: 12 units of roundoff (see [`sat`]).
const K: Real = 6.0 * Real::EPSILON;
/// Absolute slack for products that underflow.
const TAU: Real = Real::MIN_POSITIVE;
/// Largest translated coordinate or half-extent for which no value of the test overflows
/// (`2^40` for `f32`; `10^99 < 2^330` for `f64`); beyond it [`sat`] decides exactly.
const LIMIT: Real = if IS_F32 {
    1_099_511_627_776.0
} else {
    1.0e99_f64 as Real
};

/// The separation gaps `max(min p − r, −r − max p)` of one box axis `e_j` crossed with the
/// three edges, one edge per lane, and their error bands. `pa`, `pb`: the projections of the
/// edge's start vertex and of the opposite vertex; `ra`, `rb`: the two non-zero axis
/// components in absolute value; `(h1, h2)`, `(w1, w2)`: the matching half extents and
/// widenings.
#[inline(always)]
fn gaps(pa: Vec3, pb: Vec3, ra: Vec3, rb: Vec3, h: (Real, Real), w: (Real, Real)) -> (Vec3, Vec3) {
    let r = ra * h.0 + rb * h.1;
    let e = ra * w.0 + rb * w.1 + Vec3::splat(TAU);
    let (lo, hi) = (pa.min(pb), pa.max(pb));
    ((lo - r).max(-r - hi), e)
}

/// The float test: `Some(false)` when a separating axis is certain, `Some(true)` when no
/// axis separates in floating point, `None` when a gap lies inside its error band or a value
/// could overflow (the caller then decides exactly).
#[inline(always)]
fn sat_float(tri: &Triangle, b: &Aabb) -> Option<bool> {
    let (u0, u1, u2) = (tri.v0, tri.v1, tri.v2);
    let finite = u0.is_finite()
        && u1.is_finite()
        && u2.is_finite()
        && b.min.is_finite()
        && b.max.is_finite();
    if !finite || b.min.cmpgt(b.max).any() {
        return Some(false);
    }
    // 1. The box normals: the triangle's bounding box against the box, exact comparisons.
    let tmin = u0.min(u1).min(u2);
    let tmax = u0.max(u1).max(u2);
    if tmin.cmpgt(b.max).any() || tmax.cmplt(b.min).any() {
        return Some(false);
    }
    // Translate to the box centre.
    let c = (b.min + b.max) * 0.5;
    let h = (b.max - b.min) * 0.5;
    let (v0, v1, v2) = (u0 - c, u1 - c, u2 - c);
    let m = v0.abs().max(v1.abs()).max(v2.abs());
    if !(m.max(h).max_element() <= LIMIT) {
        return None;
    }
    let w = (h + c.abs() + m) * K + Vec3::splat(Real::MIN_POSITIVE);
    // The vertices transposed: lane i of `ux` is the x of vertex i.
    let ux = Vec3::new(u0.x, u1.x, u2.x);
    let uy = Vec3::new(u0.y, u1.y, u2.y);
    let uz = Vec3::new(u0.z, u1.z, u2.z);
    let (vx, vy, vz) = (
        ux - Vec3::splat(c.x),
        uy - Vec3::splat(c.y),
        uz - Vec3::splat(c.z),
    );
    // Edge k runs from vertex k to vertex k+1 (f0 = u1 − u0, f1 = u2 − u1, f2 = u0 − u2),
    // from the untranslated coordinates so each edge is within one rounding of exact.
    let (fx, fy, fz) = (ux.yzx() - ux, uy.yzx() - uy, uz.yzx() - uz);
    // 2. The triangle normal, projecting all three vertices.
    let n = Vec3::new(fx.x, fy.x, fz.x).cross(Vec3::new(fx.y, fy.y, fz.y));
    let pn = vx * n.x + vy * n.y + vz * n.z;
    let an = n.abs();
    let rn = h.dot(an);
    let dn = (pn.min_element() - rn).max(-rn - pn.max_element());
    let en = w.dot(an) + TAU;
    // 3. The nine axes e_j × f_k: the opposite vertex of edge k is vertex k+2.
    let (ox, oy, oz) = (vx.zxy(), vy.zxy(), vz.zxy());
    let (ax, ay, az) = (fx.abs(), fy.abs(), fz.abs());
    // e_x × f = (0, −f_z, f_y)
    let (dx, ex) = gaps(
        fy * vz - fz * vy,
        fy * oz - fz * oy,
        az,
        ay,
        (h.y, h.z),
        (w.y, w.z),
    );
    // e_y × f = (f_z, 0, −f_x)
    let (dy, ey) = gaps(
        fz * vx - fx * vz,
        fz * ox - fx * oz,
        az,
        ax,
        (h.x, h.z),
        (w.x, w.z),
    );
    // e_z × f = (−f_y, f_x, 0)
    let (dz, ez) = gaps(
        fx * vy - fy * vx,
        fx * oy - fy * ox,
        ay,
        ax,
        (h.x, h.y),
        (w.x, w.y),
    );
    if dn > en || (dx.cmpgt(ex) | dy.cmpgt(ey) | dz.cmpgt(ez)).any() {
        return Some(false);
    }
    let zero = Vec3::ZERO;
    if dn > 0.0 || (dx.cmpgt(zero) | dy.cmpgt(zero) | dz.cmpgt(zero)).any() {
        return None;
    }
    Some(true)
}

/// Triangle/AABB overlap by the separating-axis test (RTR4 §22.12): true when the closed
/// triangle and the closed box share a point.
///
/// The book's optimized form: the box's three normals are the triangle's bounding box
/// against the box; the triangle is translated to the box centre; the triangle normal is a
/// plane/box test; each of the nine axes `e_j × f_k` (box axis × triangle edge) projects only
/// two vertices, since the edge's two end points project alike. The nine are evaluated three
/// at a time, one edge per SIMD lane. One deviation: the normal axis projects all three
/// vertices, because the rounded normal is not exactly perpendicular to the triangle.
///
/// Degenerate input: a zero-area triangle is a segment or a point; its zero cross products
/// give zero axes, which separate nothing, and the axes a segment needs (the box normals and
/// `e_j × f` for its direction `f`) are among the thirteen, so the test stays correct (the
/// Minkowski difference of a box and a segment has exactly those face normals). A flat box
/// (`min = max` on an axis) is a closed rectangle, segment or point. A box with `min > max`
/// on an axis is empty (false); NaN or infinite coordinates give false.
///
/// Conservative, never "separated" for sets that touch or overlap. Each axis test computes
/// the gap `g = max(min p − r, −r − max p)` between the triangle's and the box's
/// projections on the axis `a` as computed (the box normals exactly; `f̃0 × f̃1` and
/// `e_j × f̃_k` from the edges `f̃_k = fl(u_k+1 − u_k)`). With `u` the unit roundoff and, per
/// component, `m_j` the largest translated vertex coordinate, `h_j` the half extent and `c_j`
/// the centre, the rounding of the centre, the translation, the skipped vertex and the dot
/// products moves `g` by at most `Σ_j |a_j|·(7u·m_j + 4u·h_j + u·|c_j|) + O(MIN_POSITIVE)`.
/// An axis counts as separating only when `g > e = Σ_j |a_j|·w_j + MIN_POSITIVE`, with the
/// widening `w_j = 12u·(h_j + |c_j| + m_j) + MIN_POSITIVE` computed once per call; a gap in
/// `(0, e]` is decided by [`sat_exact`]. So a `false` is always right, and a `true` for
/// separated sets means that on each of the 13 computed axes the triangle's exact projection
/// meets that of the box widened by `2w` (per component), up to an absolute `MIN_POSITIVE`
/// on the axis (products that underflow). Where the arithmetic is exact
/// (small dyadic coordinates) the answer is exact. The computed axes are within rounding of
/// the exact ones relative to the edges, except the normal of a sliver, whose direction is
/// only as good as `f̃0 × f̃1`. Coordinates or extents above `2^40` (`f32`) or `10^99`
/// (`f64`), where a product could overflow, are decided by [`sat_exact`].
pub fn sat(tri: &Triangle, b: &Aabb) -> bool {
    match sat_float(tri, b) {
        Some(r) => r,
        None => exact_core(tri, b),
    }
}

/// Exact triangle/AABB overlap (RTR4 §22.12): true when the closed triangle and the closed
/// box share a point, decided exactly.
///
/// The float [`sat`] answers when it is certain of a separating axis; otherwise each of the
/// 13 axes is decided by an exact sign. The box normals are comparisons of coordinates. The
/// triangle normal `n` has exact component signs (the 2D orientations of the triangle's
/// three axis projections), which pick the box corners extreme along `n`; the plane separates
/// iff one of them is strictly beyond it (an exact `orient3d`). An axis `e_j × f_k` is the
/// normal of edge `k` of the triangle projected along `e_j`: it separates iff the projected
/// box lies strictly outside that edge's line, i.e. the box corner farthest inside (picked by
/// the signs of `f_k`) is strictly outside (an exact `orient2d`). Only the outward side of
/// each edge needs testing: if the box is beyond a projected vertex on the inward side, the
/// 2D projections are disjoint and, by the 2D separating-axis theorem for the projected
/// triangle and rectangle, an outward edge normal or a box normal also separates. A
/// projection in which the triangle is a segment has both sides tested.
///
/// Degenerate input as [`sat`]: segments and points are exact too (their axes are a subset
/// of the thirteen). Empty (inverted) boxes and NaN or infinite coordinates give false.
///
/// Exact decision: agrees with rational arithmetic on every finite input, touching (a
/// vertex on a face, an edge on an edge, a triangle lying in a face) included.
pub fn sat_exact(tri: &Triangle, b: &Aabb) -> bool {
    match sat_float(tri, b) {
        Some(false) => false,
        _ => {
            // A vertex inside the closed box settles it at once.
            let inside = |v: Vec3| v.cmpge(b.min).all() && v.cmple(b.max).all();
            inside(tri.v0) || inside(tri.v1) || inside(tri.v2) || exact_core(tri, b)
        }
    }
}

/// The exact 13-axis test; the caller has rejected non-finite and empty input.
#[cold]
fn exact_core(tri: &Triangle, b: &Aabb) -> bool {
    let t = [to_f64x3(tri.v0), to_f64x3(tri.v1), to_f64x3(tri.v2)];
    let (lo, hi) = (to_f64x3(b.min), to_f64x3(b.max));
    if IS_F32 || t.iter().chain([lo, hi].iter()).all(pred::in_range) {
        exact::<Filtered>(&t, lo, hi)
    } else {
        exact::<Rationals>(&t, lo, hi)
    }
}

/// Drops coordinate `k`, keeping the others in cyclic order (so the 2D orientation of a
/// dropped triangle is the sign of component `k` of its normal).
#[inline(always)]
fn drop_axis(p: P3, k: usize) -> P2 {
    [p[(k + 1) % 3], p[(k + 2) % 3]]
}

fn exact<P: Pred>(t: &[P3; 3], lo: P3, hi: P3) -> bool {
    for k in 0..3 {
        if t.iter().all(|v| v[k] > hi[k]) || t.iter().all(|v| v[k] < lo[k]) {
            return false;
        }
    }
    let d = |k: usize| [drop_axis(t[0], k), drop_axis(t[1], k), drop_axis(t[2], k)];
    let o: [i8; 3] = core::array::from_fn(|k| {
        let p = d(k);
        P::orient2(p[0], p[1], p[2])
    });
    // The plane: corners extreme along n (either choice where n_k = 0).
    let cmax: P3 = core::array::from_fn(|k| if o[k] > 0 { hi[k] } else { lo[k] });
    let cmin: P3 = core::array::from_fn(|k| if o[k] > 0 { lo[k] } else { hi[k] });
    if P::vol(t[0], t[1], t[2], cmax) < 0 || P::vol(t[0], t[1], t[2], cmin) > 0 {
        return false;
    }
    // The edges, one projection at a time.
    for (j, &oj) in o.iter().enumerate() {
        let p = d(j);
        let (rlo, rhi) = (drop_axis(lo, j), drop_axis(hi, j));
        for k in 0..3 {
            let (a, bb) = (p[k], p[(k + 1) % 3]);
            // orient2(a, bb, x) grows with x_1 when bb_2 < a_2 and with x_2 when bb_1 > a_1.
            let up1 = bb[1] < a[1];
            let up2 = bb[0] > a[0];
            let xmax = [
                if up1 { rhi[0] } else { rlo[0] },
                if up2 { rhi[1] } else { rlo[1] },
            ];
            let xmin = [
                if up1 { rlo[0] } else { rhi[0] },
                if up2 { rlo[1] } else { rhi[1] },
            ];
            let out_right = oj >= 0 && P::orient2(a, bb, xmax) < 0;
            let out_left = oj <= 0 && P::orient2(a, bb, xmin) > 0;
            if out_right || out_left {
                return false;
            }
        }
    }
    true
}

impl Overlaps<Aabb> for Triangle {
    /// [`sat`] (conservative).
    #[inline]
    fn overlaps(&self, other: &Aabb) -> bool {
        sat(self, other)
    }
}

impl Overlaps<Triangle> for Aabb {
    /// [`sat`] (conservative).
    #[inline]
    fn overlaps(&self, other: &Triangle) -> bool {
        sat(other, self)
    }
}
