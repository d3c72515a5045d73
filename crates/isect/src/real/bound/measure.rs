//! Measures of bounding volumes and geometric probability (RTR4 §22.4).
//!
//! For a convex body `K`, three numbers say how likely a random point, line and plane are to
//! meet it: the volume `V`, the surface area `S` (Cauchy–Crofton: the measure of lines meeting
//! `K` is proportional to `S`, and the mean projected area over all directions is `S/4`), and
//! the *geometric* mean width `b` (the mean over all directions of the extent of `K` along the
//! direction; the measure of planes meeting `K` is proportional to it). For a convex polytope
//! `b = (1/4π) Σ_edges length × exterior dihedral angle`: a unit cube has `b = 1.5`, a sphere
//! its diameter.
//!
//! The book's box "mean width", the sum of the three extents (unit cube: 3), is twice the
//! geometric one; it is [`aabb_extent_sum`] and [`obb_extent_sum`] here, and comparing it with a
//! sphere's diameter would be off by that factor of 2.
//!
//! All measures are computed in `f64` and rounded once to the twin; a k-DOP or convex
//! polyhedron is first turned into its faces (clipping the planes against each other), so its
//! measures carry a relative error of about 1e-12 (more where faces nearly coincide).

use super::super::geom::{Aabb, ConvexPolyhedron, Kdop, Obb, Sphere};
use super::super::{to_f64x3, Real};
use super::v3::{add, cross, dot, mul, sub, P};
use std::collections::HashMap;

/// Volume, surface area and mean width of a closed convex body.
pub trait Measure {
    /// Volume (zero for a flat body).
    fn volume(&self) -> Real;
    /// Surface area (both sides of a flat body).
    fn area(&self) -> Real;
    /// The geometric mean width: the mean, over all directions, of the body's extent along
    /// the direction. A sphere's is its diameter; a box's is half the sum of its extents.
    fn mean_width(&self) -> Real;
}

/// For a convex body inside another: how likely a random point, line (ray) and plane that
/// meet the outer one also meet the inner one.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HitProbability {
    /// Volume ratio.
    pub point: Real,
    /// Surface-area ratio (Cauchy–Crofton).
    pub ray: Real,
    /// Mean-width ratio.
    pub plane: Real,
}

/// The relative hit probabilities of `inner` given `outer` (`inner` inside `outer`), RTR4
/// §22.4: a uniformly random point in `outer` lies in `inner` with probability
/// `V(inner)/V(outer)`; a uniformly random line (ray) meeting `outer` meets `inner` with
/// probability `S(inner)/S(outer)` (Cauchy–Crofton); a random plane meeting `outer` meets
/// `inner` with probability `b(inner)/b(outer)` (mean widths).
///
/// Valid when both bodies are convex and `inner ⊆ outer`; otherwise the ratios are only ratios
/// of measures (not clamped, possibly above 1). When an outer measure is 0 (a flat or
/// degenerate outer body) that ratio is undefined and returned as NaN; an infinite outer
/// measure (an unbounded polyhedron) gives 0 for a finite inner one. As exact as the measures
/// (one rounding each, plus the division).
pub fn relative_hit_probability(inner: &dyn Measure, outer: &dyn Measure) -> HitProbability {
    let ratio = |a: Real, b: Real| {
        if b == 0.0 {
            Real::NAN
        } else {
            a / b
        }
    };
    HitProbability {
        point: ratio(inner.volume(), outer.volume()),
        ray: ratio(inner.area(), outer.area()),
        plane: ratio(inner.mean_width(), outer.mean_width()),
    }
}

/// The book's "mean width" of a box (RTR4 §22.4): the sum of its three extents. A unit cube
/// gives 3, a 1×2×3 box 6. It is proportional to the chance that a random plane meets the
/// box, but twice the geometric mean width ([`Measure::mean_width`]), so compare it only with
/// other boxes. An inverted box (min > max on an axis, built through the fields) is empty
/// and gives 0. One rounding.
pub fn aabb_extent_sum(b: &Aabb) -> Real {
    let e = box_extents(b);
    if e.iter().any(|&x| x < 0.0) {
        return 0.0;
    }
    (e[0] + e[1] + e[2]) as Real
}

/// The book's sum-of-extents "mean width" of an OBB (RTR4 §22.4): `2·(h_x + h_y + h_z)`. See
/// [`aabb_extent_sum`]. A negative half-extent (built through the fields) gives 0.
pub fn obb_extent_sum(b: &Obb) -> Real {
    let e = obb_extents(b);
    if e.iter().any(|&x| x < 0.0) {
        return 0.0;
    }
    (e[0] + e[1] + e[2]) as Real
}

fn box_extents(b: &Aabb) -> [f64; 3] {
    let (lo, hi) = (to_f64x3(b.min), to_f64x3(b.max));
    [hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]]
}

fn obb_extents(b: &Obb) -> [f64; 3] {
    let h = to_f64x3(b.half);
    [2.0 * h[0], 2.0 * h[1], 2.0 * h[2]]
}

/// Volume, area and geometric mean width of an `a × b × c` box (empty when an extent is
/// negative; NaN stays NaN).
fn box_measures(e: [f64; 3]) -> Measures {
    if e.iter().any(|&x| x < 0.0) {
        return Measures::ZERO;
    }
    let [a, b, c] = e;
    Measures {
        volume: a * b * c,
        area: 2.0 * (a * b + b * c + c * a),
        mean_width: 0.5 * (a + b + c),
    }
}

/// Measures of a box (RTR4 §22.4): volume `abc`, area `2(ab + bc + ca)`, geometric mean
/// width `(a + b + c)/2` (half the book's extent sum). A flat box has volume 0 and area twice
/// its face; an inverted box (built through the fields) is empty (all 0). One rounding each.
impl Measure for Aabb {
    fn volume(&self) -> Real {
        box_measures(box_extents(self)).volume as Real
    }
    fn area(&self) -> Real {
        box_measures(box_extents(self)).area as Real
    }
    fn mean_width(&self) -> Real {
        box_measures(box_extents(self)).mean_width as Real
    }
}

/// Measures of an OBB (RTR4 §22.4): those of the box of extents `2·half` (the axes are taken
/// as orthonormal). A negative half-extent gives an empty box (all 0).
impl Measure for Obb {
    fn volume(&self) -> Real {
        box_measures(obb_extents(self)).volume as Real
    }
    fn area(&self) -> Real {
        box_measures(obb_extents(self)).area as Real
    }
    fn mean_width(&self) -> Real {
        box_measures(obb_extents(self)).mean_width as Real
    }
}

/// Measures of a sphere (RTR4 §22.4): volume `4πr³/3`, area `4πr²`, mean width `2r` (the
/// same extent in every direction). A negative radius (built through the fields) is empty.
impl Measure for Sphere {
    fn volume(&self) -> Real {
        let r = (self.radius as f64).max(0.0);
        (4.0 / 3.0 * core::f64::consts::PI * r * r * r) as Real
    }
    fn area(&self) -> Real {
        let r = (self.radius as f64).max(0.0);
        (4.0 * core::f64::consts::PI * r * r) as Real
    }
    fn mean_width(&self) -> Real {
        (2.0 * (self.radius as f64).max(0.0)) as Real
    }
}

/// Measures of a k-DOP (RTR4 §22.2, §22.4): its `2N` slab planes are clipped against each
/// other into faces (in `f64`), and volume, area and mean width (edges × exterior angles)
/// follow. A flat k-DOP has volume 0, area twice its polygon and mean width a quarter of its
/// perimeter; one reduced to a segment has mean width half its length. A k-DOP with
/// `min > max` on a slab (built through the fields) is empty (all 0). Relative error about
/// 1e-12.
impl<const N: usize> Measure for Kdop<N> {
    fn volume(&self) -> Real {
        kdop_measures(self).volume as Real
    }
    fn area(&self) -> Real {
        kdop_measures(self).area as Real
    }
    fn mean_width(&self) -> Real {
        kdop_measures(self).mean_width as Real
    }
}

/// Measures of a convex polyhedron (RTR4 §22.4), the intersection of its half-spaces: when
/// `vertices` are given they are taken as its corners and each face is the corners on its
/// plane; otherwise the planes are clipped against each other into faces. Redundant and
/// duplicate planes are harmless. An unbounded intersection has infinite measures; an empty
/// one (infeasible planes) all 0. Relative error about 1e-12 in `f64` (about 1e-6 for
/// corners stored in `f32`).
impl Measure for ConvexPolyhedron {
    fn volume(&self) -> Real {
        polyhedron_measures(self).volume as Real
    }
    fn area(&self) -> Real {
        polyhedron_measures(self).area as Real
    }
    fn mean_width(&self) -> Real {
        polyhedron_measures(self).mean_width as Real
    }
}

// ---------------------------------------------------------------------------------------------
// Convex polytopes in f64.

#[derive(Clone, Copy, Debug)]
struct Measures {
    volume: f64,
    area: f64,
    mean_width: f64,
}

impl Measures {
    const ZERO: Self = Self {
        volume: 0.0,
        area: 0.0,
        mean_width: 0.0,
    };
    const INF: Self = Self {
        volume: f64::INFINITY,
        area: f64::INFINITY,
        mean_width: f64::INFINITY,
    };
    const NAN: Self = Self {
        volume: f64::NAN,
        area: f64::NAN,
        mean_width: f64::NAN,
    };
}

#[inline]
fn norm(a: P) -> f64 {
    dot(a, a).sqrt()
}

/// A half-space `n · x + d ≤ 0` with a unit normal.
#[derive(Clone, Copy)]
struct Half {
    n: P,
    d: f64,
}

/// Two unit vectors completing `n` to a right-handed orthonormal basis (`t1 × t2 = n`).
fn basis(n: P) -> (P, P) {
    let a = if n[0].abs() < 0.6 {
        [1.0, 0.0, 0.0]
    } else if n[1].abs() < 0.6 {
        [0.0, 1.0, 0.0]
    } else {
        [0.0, 0.0, 1.0]
    };
    let t1 = cross(a, n);
    let t1 = mul(t1, 1.0 / norm(t1));
    let t2 = cross(n, t1);
    (t1, t2)
}

fn kdop_measures<const N: usize>(k: &Kdop<N>) -> Measures {
    let mut halves = Vec::with_capacity(2 * N);
    for i in 0..N {
        let (lo, hi) = (k.min[i] as f64, k.max[i] as f64);
        if lo.is_nan() || hi.is_nan() {
            return Measures::NAN;
        }
        if lo > hi {
            return Measures::ZERO;
        }
        let n = to_f64x3(Kdop::<N>::normal(i));
        let len = norm(n);
        let u = mul(n, 1.0 / len);
        halves.push(Half { n: u, d: -hi / len });
        halves.push(Half {
            n: mul(u, -1.0),
            d: lo / len,
        });
    }
    if halves.iter().any(|h| !h.d.is_finite()) {
        return Measures::NAN;
    }
    // The first three slabs are the axes: their box holds the k-DOP.
    let lo: P = core::array::from_fn(|j| k.min.get(j).map_or(0.0, |&x| x as f64));
    let hi: P = core::array::from_fn(|j| k.max.get(j).map_or(0.0, |&x| x as f64));
    let center = mul(add(lo, hi), 0.5);
    let reach = norm(sub(hi, lo));
    match clip_faces(&halves, center, reach) {
        Some(faces) => faces_measures(&halves, &faces, 1e-9),
        None => Measures::INF,
    }
}

fn polyhedron_measures(p: &ConvexPolyhedron) -> Measures {
    let mut halves: Vec<Half> = Vec::with_capacity(p.planes.len());
    for pl in &p.planes {
        let n = to_f64x3(pl.normal);
        let d = pl.d as f64;
        if !(n.iter().all(|x| x.is_finite()) && d.is_finite()) {
            return Measures::NAN;
        }
        let len = norm(n);
        if !(len > 0.0) {
            if d > 0.0 {
                return Measures::ZERO; // 0·x + d ≤ 0 with d > 0: nothing satisfies it
            }
            continue; // always satisfied
        }
        let h = Half {
            n: mul(n, 1.0 / len),
            d: d / len,
        };
        // Duplicate planes would count their face twice.
        let dup = halves
            .iter()
            .any(|g| dot(g.n, h.n) > 1.0 - 1e-15 && (g.d - h.d).abs() <= 1e-15 * (1.0 + h.d.abs()));
        if !dup {
            halves.push(h);
        }
    }
    if halves.is_empty() {
        return Measures::INF;
    }
    let verts: Vec<P> = p.vertices.iter().map(|v| to_f64x3(*v)).collect();
    if verts.iter().any(|v| !v.iter().all(|x| x.is_finite())) {
        return Measures::NAN;
    }
    if !verts.is_empty() {
        return vertex_faces_measures(&halves, &verts);
    }
    // No corners: clip, first about the origin at a generous reach, then about the corners
    // found, at their own scale.
    let mut reach = 4.0 * halves.iter().map(|h| h.d.abs()).fold(0.0, f64::max) + 1.0;
    for _ in 0..8 {
        if let Some(faces) = clip_faces(&halves, [0.0; 3], reach) {
            let pts: Vec<P> = faces.iter().flat_map(|f| f.1.iter().copied()).collect();
            if pts.is_empty() {
                return Measures::ZERO;
            }
            let (c, r) = center_reach(&pts);
            return match clip_faces(&halves, c, 2.0 * r) {
                Some(faces) => faces_measures(&halves, &faces, 1e-9),
                None => Measures::INF,
            };
        }
        reach *= 1024.0;
    }
    Measures::INF
}

/// Centroid of the points' bounding box and the distance from it to the farthest point.
fn center_reach(pts: &[P]) -> (P, f64) {
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for p in pts {
        for k in 0..3 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    let c = mul(add(lo, hi), 0.5);
    let r = pts.iter().map(|p| norm(sub(*p, c))).fold(0.0, f64::max);
    (c, r)
}

/// Each half-space's face: a square of half-side `2·reach + ε` about the projection of
/// `center` onto the plane, clipped by every other half-space (Sutherland–Hodgman). `None`
/// when a face still reaches the square's border (the intersection is unbounded, or larger
/// than `reach` about `center`). Faces that vanish are left out.
fn clip_faces(halves: &[Half], center: P, reach: f64) -> Option<Vec<(usize, Vec<P>)>> {
    let l = 2.0 * reach + f64::MIN_POSITIVE;
    let mut faces = Vec::new();
    for (fi, f) in halves.iter().enumerate() {
        let (t1, t2) = basis(f.n);
        let p0 = sub(center, mul(f.n, dot(f.n, center) + f.d));
        let mut poly: Vec<P> = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]
            .iter()
            .map(|&(a, b)| add(p0, add(mul(t1, a * l), mul(t2, b * l))))
            .collect();
        for (gi, g) in halves.iter().enumerate() {
            if gi == fi || poly.is_empty() {
                continue;
            }
            poly = clip(&poly, g);
        }
        if poly.is_empty() {
            continue;
        }
        let edge = 0.999 * l;
        if poly.iter().any(|v| {
            let w = sub(*v, p0);
            dot(w, t1).abs() > edge || dot(w, t2).abs() > edge
        }) {
            return None;
        }
        faces.push((fi, poly));
    }
    Some(faces)
}

/// The part of a convex polygon inside `g` (`n · x + d ≤ 0`).
fn clip(poly: &[P], g: &Half) -> Vec<P> {
    let mut out = Vec::with_capacity(poly.len() + 2);
    let dist = |p: &P| dot(g.n, *p) + g.d;
    for (i, a) in poly.iter().enumerate() {
        let b = &poly[(i + 1) % poly.len()];
        let (da, db) = (dist(a), dist(b));
        if da <= 0.0 {
            out.push(*a);
        }
        if (da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0) {
            let t = da / (da - db);
            out.push(add(*a, mul(sub(*b, *a), t)));
        }
    }
    out
}

/// Merges points closer than `tol` (a hash grid of cell `tol`): returns each point's
/// cluster id and the clusters' representatives.
struct Clusters {
    tol: f64,
    grid: HashMap<[i64; 3], Vec<usize>>,
    reps: Vec<P>,
}

impl Clusters {
    fn new(tol: f64) -> Self {
        Self {
            tol: tol.max(f64::MIN_POSITIVE),
            grid: HashMap::new(),
            reps: Vec::new(),
        }
    }

    fn id(&mut self, p: P) -> usize {
        let cell = |x: f64| (x / self.tol).floor().clamp(-9e18, 9e18) as i64;
        let c = [cell(p[0]), cell(p[1]), cell(p[2])];
        for dx in -1..=1 {
            for dy in -1..=1 {
                for dz in -1..=1 {
                    let key = [c[0] + dx, c[1] + dy, c[2] + dz];
                    if let Some(ids) = self.grid.get(&key) {
                        for &id in ids {
                            if let Some(r) = self.reps.get(id) {
                                if norm(sub(*r, p)) <= self.tol {
                                    return id;
                                }
                            }
                        }
                    }
                }
            }
        }
        let id = self.reps.len();
        self.reps.push(p);
        self.grid.entry(c).or_default().push(id);
        id
    }
}

/// Measures from clipped faces `(half-space index, polygon)`: vertices within `rel_tol` of
/// the scale are merged, so that faces share vertex ids and each edge is found in its two
/// faces; faces left with fewer than three distinct corners are degenerate (they touch the
/// body along an edge or at a point) and are dropped.
fn faces_measures(halves: &[Half], faces: &[(usize, Vec<P>)], rel_tol: f64) -> Measures {
    let pts: Vec<P> = faces.iter().flat_map(|f| f.1.iter().copied()).collect();
    if pts.is_empty() {
        return Measures::ZERO;
    }
    let (_, scale) = center_reach(&pts);
    let mut cl = Clusters::new(rel_tol * scale);
    let loops: Vec<(usize, Vec<usize>)> = faces
        .iter()
        .map(|(fi, poly)| (*fi, poly.iter().map(|&p| cl.id(p)).collect()))
        .collect();
    let reps = cl.reps.clone();
    polytope_from_loops(halves, &reps, loops, rel_tol * scale)
}

/// Measures when the corners are known: each half-space's face is the corners on its plane
/// (within a tolerance fitting the corners' precision), in angular order.
fn vertex_faces_measures(halves: &[Half], verts: &[P]) -> Measures {
    let (c0, scale) = center_reach(verts);
    let tol = 64.0 * (Real::EPSILON as f64) * scale.max(f64::MIN_POSITIVE);
    let mut cl = Clusters::new(tol);
    let ids: Vec<usize> = verts.iter().map(|&v| cl.id(v)).collect();
    let reps = cl.reps.clone();
    let mut loops = Vec::new();
    for (fi, h) in halves.iter().enumerate() {
        let mut on: Vec<usize> = ids
            .iter()
            .copied()
            .filter(|&id| {
                reps.get(id)
                    .is_some_and(|v| (dot(h.n, *v) + h.d).abs() <= tol)
            })
            .collect();
        on.sort_unstable();
        on.dedup();
        if on.len() < 3 {
            continue;
        }
        let (t1, t2) = basis(h.n);
        let cen = mul(
            on.iter()
                .filter_map(|&i| reps.get(i))
                .fold([0.0; 3], |a, v| add(a, *v)),
            1.0 / on.len() as f64,
        );
        let ang = |i: &usize| {
            let w = sub(reps.get(*i).copied().unwrap_or(cen), cen);
            dot(w, t2).atan2(dot(w, t1))
        };
        on.sort_by(|a, b| ang(a).total_cmp(&ang(b)));
        loops.push((fi, on));
    }
    let _ = c0;
    polytope_from_loops(halves, &reps, loops, tol)
}

/// Volume, area and mean width from face loops of vertex ids (any consecutive repeats and
/// collinear corners are removed first).
fn polytope_from_loops(
    halves: &[Half],
    reps: &[P],
    loops: Vec<(usize, Vec<usize>)>,
    tol: f64,
) -> Measures {
    if reps.is_empty() {
        return Measures::ZERO;
    }
    let at = |i: usize| reps.get(i).copied().unwrap_or([0.0; 3]);
    let (o, _) = center_reach(reps);
    let mut area = 0.0;
    let mut volume = 0.0;
    // Ordered, so the edge sum (and the mean width) is the same on every call.
    let mut edges: std::collections::BTreeMap<(usize, usize), Vec<(usize, f64)>> =
        std::collections::BTreeMap::new();
    let mut any_face = false;
    for (fi, ids) in loops {
        let Some(h) = halves.get(fi) else { continue };
        let ids = clean_loop(ids, reps, tol);
        if ids.len() < 3 {
            continue;
        }
        // Newell's area, projected on the plane's normal.
        let mut s = [0.0; 3];
        for (k, &i) in ids.iter().enumerate() {
            let j = ids[(k + 1) % ids.len()];
            s = add(s, cross(sub(at(i), o), sub(at(j), o)));
        }
        let a = 0.5 * dot(s, h.n).abs();
        if !(a > 0.0) {
            continue;
        }
        any_face = true;
        area += a;
        // Height of the pyramid from `o` on this face.
        volume += a * (-(dot(h.n, o) + h.d)) / 3.0;
        for (k, &i) in ids.iter().enumerate() {
            let j = ids[(k + 1) % ids.len()];
            let key = (i.min(j), i.max(j));
            edges.entry(key).or_default().push((fi, 0.0));
        }
    }
    if !any_face {
        // A segment or a point: mean width is half the diameter.
        let mut diam: f64 = 0.0;
        for a in reps {
            for b in reps {
                diam = diam.max(norm(sub(*a, *b)));
            }
        }
        return Measures {
            volume: 0.0,
            area: 0.0,
            mean_width: 0.5 * diam,
        };
    }
    let mut sum = 0.0;
    for ((i, j), fs) in &edges {
        if let [(f, _), (g, _)] = fs.as_slice() {
            if let (Some(hf), Some(hg)) = (halves.get(*f), halves.get(*g)) {
                let angle = dot(hf.n, hg.n).clamp(-1.0, 1.0).acos();
                sum += norm(sub(at(*i), at(*j))) * angle;
            }
        }
    }
    Measures {
        volume: volume.max(0.0),
        area,
        mean_width: sum / (4.0 * core::f64::consts::PI),
    }
}

/// Removes cyclic repeats and corners on the line of their neighbours.
fn clean_loop(mut ids: Vec<usize>, reps: &[P], tol: f64) -> Vec<usize> {
    let at = |i: usize| reps.get(i).copied().unwrap_or([0.0; 3]);
    ids.dedup();
    while ids.len() > 1 && ids.first() == ids.last() {
        ids.pop();
    }
    let mut changed = true;
    while changed && ids.len() >= 3 {
        changed = false;
        let n = ids.len();
        for k in 0..n {
            let (a, b, c) = (at(ids[(k + n - 1) % n]), at(ids[k]), at(ids[(k + 1) % n]));
            let (u, v) = (sub(b, a), sub(c, b));
            // Distance of b from the line a–c, against the tolerance.
            let ac = sub(c, a);
            let lac = norm(ac);
            let off = if lac > 0.0 {
                norm(cross(sub(b, a), ac)) / lac
            } else {
                norm(u)
            };
            if off <= tol || norm(u) <= tol || norm(v) <= tol {
                ids.remove(k);
                changed = true;
                break;
            }
        }
        ids.dedup();
        while ids.len() > 1 && ids.first() == ids.last() {
            ids.pop();
        }
    }
    ids
}
