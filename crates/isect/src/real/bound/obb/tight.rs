//! Tight boxes: a seeded search on the convex hull (RTR4 §22.3.4).

use super::super::measure::Measure;
use super::*;

/// A tight OBB: the least-volume box found by a seeded search on the convex hull (RTR4
/// §22.3.4).
///
/// Computes the hull with [`quickhull`] and runs [`tight_of`] with
/// [`ObbCriterion::Volume`]. See there for the search and its guarantees. A set flat up to
/// rounding (no thicker along its least principal axis than `64·ε` times its largest
/// coordinate magnitude) skips the hull, whose exact orientation tests are slowest on nearly
/// coplanar points, and gets at once the answer the search gives such a thin hull: the
/// least-area rectangle of its projection on that plane, times its thickness.
pub fn tight(points: &[Vec3]) -> Result<Obb, BoundError> {
    tight_by(points, ObbCriterion::Volume)
}

/// A tight OBB by surface area: as [`tight`], minimizing area (RTR4 §22.3.4, §22.4).
pub fn tight_area(points: &[Vec3]) -> Result<Obb, BoundError> {
    tight_by(points, ObbCriterion::Area)
}

/// [`tight`] and [`tight_area`]: a set flat up to rounding gets its box without a hull (see
/// [`flat_axes`]); any other, [`tight_of`] on its [`quickhull`].
fn tight_by(points: &[Vec3], crit: ObbCriterion) -> Result<Obb, BoundError> {
    let sc = scan(points)?;
    if let Some(axes) = flat_axes(points, &sc, crit) {
        return fit_or_aabb(points, &sc, axes, crit);
    }
    let hull = quickhull(points)?;
    tight_of(points, &hull, crit)
}

/// The box with `axes` fitted exactly to `points`, or their AABB if it scores better.
fn fit_or_aabb(
    points: &[Vec3],
    sc: &Scan,
    axes: [DVec3; 3],
    crit: ObbCriterion,
) -> Result<Obb, BoundError> {
    let f = finalize_with(points, sc, axes, true)?;
    let aabb_len = d3(sc.hi) - d3(sc.lo);
    if less(score_of(aabb_len, crit), score_of(f.len, crit)) {
        Ok(finalize_with(points, sc, [DVec3::X, DVec3::Y, DVec3::Z], true)?.obb)
    } else {
        Ok(f.obb)
    }
}

/// The axes for a set flat up to rounding, found before any hull: no thicker along its least
/// principal axis than `64·ε·s` (`s` its largest coordinate magnitude, `ε` the twin's
/// epsilon), the threshold [`thin_axes`] applies to a hull, with at least three points not on
/// one line in that plane. The axes are that normal and the least rectangle of all points
/// projected on the plane (rotating calipers on their 2-D hull); `None` otherwise.
///
/// Nearly coplanar points are the exact hull's worst case (every orientation test near zero
/// goes to the exact expansions: a rotated alligator, 3208 points, took 8.7 ms), and such a
/// slab's thickness is rounding noise that the search would trade in-plane area for, so it
/// gets the flat answer at once, as [`thin_axes`] gives it after the hull.
fn flat_axes(points: &[Vec3], sc: &Scan, crit: ObbCriterion) -> Option<[DVec3; 3]> {
    if points.len() < 3 {
        return None;
    }
    let m = d3(sc.lo.abs().max(sc.hi.abs())).max_element();
    let e = sym_eigen(covariance(points.iter().map(|&p| d3(p)), pow2_scale(m)));
    let n = e[2];
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for &p in points {
        let s = d3(p).dot(n);
        lo = lo.min(s);
        hi = hi.max(s);
    }
    if !(hi - lo <= 64.0 * (Real::EPSILON as f64) * m) {
        return None;
    }
    let all: Vec<DVec3> = points.iter().map(|&p| d3(p)).collect();
    let mut sc2 = Scratch::default();
    let (_, axes) = rotate_about(Shape::Points(&all), &[n, e[0], e[1]], 0, crit, &mut sc2);
    // The projection's hull, left in the scratch: collinear in the plane is not flat.
    (sc2.hull.len() >= 3).then_some(axes)
}

/// The tight-box search on a hull the caller already has (RTR4 §22.3.4).
///
/// Candidate orientations, all evaluated on the hull's vertices:
/// - seeds: the AABB, DiTO-26's frames, PCA of the hull vertices and of the hull surface;
/// - every distinct hull-face normal as a box axis, with the best rotation about it found
///   exactly by rotating calipers on the projected hull (this contains every box with a face
///   flush with a hull face);
/// - for a hull with at most 32 distinct edge directions (a small polytope), the boxes with
///   two adjacent faces each flush with an edge (sampled per pair of edge directions, then
///   bracketed): O'Rourke's other kind of least box, which face-flush candidates and local
///   refinement miss on the regular tetrahedron and octahedron (rotated: 2× and 9/8 of the
///   least volume before);
/// - then local refinement of the best box found: coordinate descent of exact rotations about
///   the box's axes and Nelder–Mead over small rotations (in the box's own frame), alternated
///   until a round does not improve (at most two rounds).
///
/// Speed: the face normals are visited best-first by a lower bound (the hull's exact extent
/// along the normal, found by support ascents from the face, times the best rectangle of a
/// subset of the hull's vertices, extreme along 16 or, for hulls of over 3000 vertices, 64
/// spread directions, whose own small hull is built with exact orientation signs; that
/// rectangle is only computed for normals a cheaper bound, the subset's projected area,
/// cannot rule out; the subset's projection there is its silhouette walk made convex, which
/// lies inside the hull's projection even where rounding misleads the walk, so it needs no
/// check), and the search stops when the next bound cannot beat the best box so
/// far; a projection of the
/// hull is a silhouette walk on its half-edge topology (plus two support ascents), measured
/// first on every few of its vertices. Each walk is checked (every edge of the projected
/// polygon must lie on a supporting line: its first vertex no lower than its neighbours along
/// the edge's outward normal), and a walk that fails the check, or a hull whose faces do not
/// form a closed triangulated surface, falls back to projecting every vertex; so no score
/// rests on a silhouette that rounding made wrong. The `bound_tight` bench times the call
/// against 1/100 of Open3D's `get_minimal_oriented_bounding_box` per shared mesh.
///
/// A solid hull flat up to rounding (no thicker than `64·ε` times its largest coordinate:
/// flat input rotated) is treated as flat input: the least-area rectangle in the plane of
/// its largest face, times its thickness.
///
/// The optimum over face-flush boxes is exact for the given hull (up to `f64` rounding), so
/// the result is never worse than any box with a face flush with a hull face beyond
/// rounding. The refinement only improves on it, but it is a local search, so the result is
/// not certified optimal (O'Rourke's exact algorithm is cubic; the edge-pair candidates
/// cover his second case on small hulls only, by sampling and a bracketed search per pair).
/// Measured against Open3D's minimal box (0.20) on the shared meshes, small solids and
/// random sets of up to 17 points: volume at most 1.00002× it.
///
/// Cost: the hull, plus, per distinct face normal, two support ascents and the cheap bound,
/// for most normals the subset's rectangle, and for the few whose bound beats the best box
/// so far a silhouette walk of the whole hull and calipers; then one refinement (and on a
/// small hull the edge pairs: 92 µs in all on 8 random points, against 19 µs without). Flat input (hull of dimension 2) gets the
/// least-area rectangle of the polygon (rotating calipers) and a zero-thickness box; collinear
/// input a box along its segment. `hull` should be the hull of `points`; it only steers the
/// search: the box is fitted to every one of `points` and containment is exact.
pub fn tight_of(points: &[Vec3], hull: &Hull, crit: ObbCriterion) -> Result<Obb, BoundError> {
    let sc = scan(points)?;
    let hv: Vec<DVec3> = hull.vertices.iter().map(|&v| d3(v)).collect();
    let axes = if hv.len() < 2 {
        [DVec3::X, DVec3::Y, DVec3::Z]
    } else {
        tight_axes(&hv, hull, crit)
    };
    fit_or_aabb(points, &sc, axes, crit)
}

fn tight_axes(hv: &[DVec3], hull: &Hull, crit: ObbCriterion) -> [DVec3; 3] {
    let mut sc = Scratch::default();
    let ident = [DVec3::X, DVec3::Y, DVec3::Z];
    let mut best = (score_axes(hv, &ident, crit), ident);
    let consider = |s: Score, a: [DVec3; 3], best: &mut (Score, [DVec3; 3])| {
        if less(s, best.0) {
            *best = (s, a);
        }
    };
    // A segment: the box along it.
    if hull.dim <= 1 || hv.len() == 2 {
        let a = hv[0];
        let b = hv
            .iter()
            .copied()
            .max_by(|x, y| {
                (*x - a)
                    .length_squared()
                    .total_cmp(&(*y - a).length_squared())
            })
            .unwrap_or(a);
        let c = hv
            .iter()
            .copied()
            .max_by(|x, y| {
                (*x - b)
                    .length_squared()
                    .total_cmp(&(*y - b).length_squared())
            })
            .unwrap_or(a);
        let u = normalize_or_zero(b - c);
        if u != DVec3::ZERO {
            let v = any_perp(u);
            let ax = [u, v, u.cross(v)];
            consider(score_axes(hv, &ax, crit), ax, &mut best);
        }
        return best.1;
    }
    // A polygon: its normal, and the best rectangle about it.
    if hull.dim == 2 {
        let mut n = DVec3::ZERO;
        for i in 1..hv.len().saturating_sub(1) {
            let c = (hv[i] - hv[0]).cross(hv[i + 1] - hv[0]);
            if c.length_squared() > n.length_squared() {
                n = c;
            }
        }
        let n = normalize_or_zero(n);
        if n != DVec3::ZERO {
            let u0 = any_perp(n);
            let ax = [n, u0, n.cross(u0)];
            let (s, a) = rotate_about(Shape::Points(hv), &ax, 0, crit, &mut sc);
            consider(s, a, &mut best);
        }
        return best.1;
    }
    if let Some(ax) = thin_axes(hv, hull, crit, &mut sc) {
        return ax;
    }
    let topo = Topo::new(hv, &hull.faces);
    let shape = match &topo {
        Some(t) => Shape::Hull(t),
        None => Shape::Points(hv),
    };
    // The best few candidates, for the final local refinement.
    const TOP: usize = 3;
    let mut top: Vec<(Score, [DVec3; 3])> = Vec::new();
    let push_top = |top: &mut Vec<(Score, [DVec3; 3])>, s: Score, a: [DVec3; 3]| {
        if top.len() < TOP || less(s, top[top.len() - 1].0) {
            let pos = top.iter().position(|t| less(s, t.0)).unwrap_or(top.len());
            top.insert(pos, (s, a));
            top.truncate(TOP);
        }
    };
    // Seeds: the AABB, PCA of the vertices and of the surface, DiTO-26 on the vertices; each
    // as is and after a descent.
    let mut seeds: Vec<[DVec3; 3]> = vec![ident, pca_axes_of(hv)];
    if let Some(a) = hull_surface_axes(hull) {
        seeds.push(a);
    }
    {
        let mut sel = Vec::with_capacity(26);
        for d in Kdop::<13>::normals() {
            let d = d3(d);
            let (mut lo, mut hi) = ((f64::INFINITY, hv[0]), (f64::NEG_INFINITY, hv[0]));
            for &p in hv {
                let s = p.dot(d);
                if s < lo.0 {
                    lo = (s, p);
                }
                if s > hi.0 {
                    hi = (s, p);
                }
            }
            sel.push(lo.1);
            sel.push(hi.1);
        }
        if let DitoAxes::Box(a) = dito_axes(&sel, lengths(hv, &ident), crit) {
            seeds.push(a);
        }
    }
    // Each seed scored; only the best descends (it sets the first bound of the face search).
    let mut seed_best: Option<(Score, [DVec3; 3])> = None;
    for a in seeds {
        let s = score_axes(hv, &a, crit);
        push_top(&mut top, s, a);
        if seed_best.is_none_or(|b| less(s, b.0)) {
            seed_best = Some((s, a));
        }
    }
    if let Some((_, a)) = seed_best {
        let (s, b) = descend(shape, a, crit, &mut sc, 12);
        push_top(&mut top, s, b);
    }
    // Face normals, best first by a lower bound: the best rectangle about a normal for a
    // subset of the hull's vertices scores no more than for all of them, so once the subset
    // score of the next normal fails to beat the best box so far, no later normal can.
    let mut normals: Vec<(DVec3, u32)> = Vec::with_capacity(hull.faces.len());
    for f in &hull.faces {
        let (Some(&a), Some(&b), Some(&c)) = (
            hv.get(f[0] as usize),
            hv.get(f[1] as usize),
            hv.get(f[2] as usize),
        ) else {
            continue;
        };
        let n = normalize_or_zero((b - a).cross(c - a));
        if n != DVec3::ZERO {
            // Canonical sign, so that a normal and its opposite dedupe.
            let flip = negative_first(n);
            // The face's vertex is extreme along its outward normal: tag which end it is on
            // (high bit set: the low end along the canonical normal).
            let (n, tag) = if flip { (-n, f[0] | FLIP) } else { (n, f[0]) };
            if f[0] < FLIP {
                normals.push((n, tag));
            }
        }
    }
    // Dedupe on the normals rounded to 1e-9 (keys computed once, not per comparison).
    let mut keyed: Vec<((i64, i64, i64), DVec3, u32)> =
        normals.iter().map(|&(n, t)| (dir_key(n), n, t)).collect();
    keyed.sort_unstable_by_key(|e| e.0);
    keyed.dedup_by_key(|e| e.0);
    normals.clear();
    normals.extend(keyed.iter().map(|e| (e.1, e.2)));
    let frame = |n: DVec3| {
        let u0 = any_perp(n);
        [n, u0, n.cross(u0)]
    };
    // The lower-bound subset: vertices extreme along 16 spread directions, with its own hull
    // topology when it has one (silhouette walks instead of projections and sorts).
    let (small, small_idx) =
        extreme_subset(hv, &sphere_dirs(if hv.len() > 3000 { 64 } else { 16 }));
    let small_topo = small_hull(&small).and_then(|f| Topo::new(&small, &f));
    let small_shape = match &small_topo {
        Some(t) => Shape::Hull(t),
        None => Shape::Points(&small),
    };
    // Two bounds, both with the hull's exact extent `h` along the normal (support ascents on
    // the hull's edge graph, one starting at the face, which is the answer at its end): a
    // cheap one for every normal (the subset's projected area `A`, from its faces' area
    // vectors: a rectangle around the hull's projection has at least that area, and sides
    // summing to at least `2√A`), and `h` times the subset's best rectangle only for the
    // normals the cheap one cannot rule out. Any box about the normal has extent `h` along it
    // and a rectangle containing the subset's projection, so both bound its score from below.
    let map = |j: usize| small_idx.get(j).copied().unwrap_or(0) as u32;
    let mut bound = top.first().map(|t| t.0).unwrap_or(best.0);
    // Stage 1, every normal: the exact extent `h` (with the vertices found, as starts for
    // the exact evaluation's ascents) and the cheap bound.
    let mut cheap: Vec<(Score, usize, [u32; 2], f64)> = Vec::with_capacity(normals.len());
    // The subset's extremes along the normal: by ascents on its own hull from the previous
    // normal's answers when it has one (a few steps instead of a pass over the subset).
    let (mut s_lo, mut s_hi) = (0usize, 0usize);
    for (i, &(n, tag)) in normals.iter().enumerate() {
        let (ext, slo, shi) = match (&small_topo, &topo) {
            (Some(st), Some(_)) => {
                st.support(n, &mut s_hi);
                st.support(-n, &mut s_lo);
                (0.0, s_lo, s_hi)
            }
            _ => extent(small_shape.pts(), n),
        };
        let face = (tag & !FLIP) as usize;
        let (h, ends) = match &topo {
            Some(t) => {
                let (mut a, mut b) = if tag & FLIP != 0 {
                    (map(shi) as usize, face)
                } else {
                    (face, map(slo) as usize)
                };
                let hi = t.support(n, &mut a);
                let lo = -t.support(-n, &mut b);
                ((hi - lo).max(0.0), [a as u32, b as u32])
            }
            None => (ext, [face as u32, map(slo)]),
        };
        let l = match &small_topo {
            Some(t) => area_bound(t, h, n, crit),
            None => (0.0, 0.0),
        };
        if less(l, bound) {
            cheap.push((l, i, ends, h));
        }
    }
    cheap.sort_unstable_by(|a, b| by_score(a.0, b.0));
    // Stage 2, best first over both bounds: the next cheap bound, or the smallest subset
    // bound computed so far; a normal whose subset bound comes first is evaluated exactly.
    // Each bound is below the exact score, so once both fronts fail to beat the best box
    // found, no remaining normal can.
    let mut pending: std::collections::BinaryHeap<Pending> = std::collections::BinaryHeap::new();
    let mut next = 0;
    // The subset's extreme along the frame's first in-plane axis, carried between normals.
    let mut small_u = 0usize;
    // The subset's walks get their own scratch (the face stamps are sized per polytope).
    let mut sc_small = Scratch::default();
    loop {
        let c = cheap.get(next).map(|e| e.0);
        let q = pending.peek().map(|e| e.0);
        let take_pending = match (c, q) {
            (_, Some(q)) if c.is_none_or(|c| less(q, c)) => true,
            (Some(_), _) => false,
            (None, None) => break,
            (None, Some(_)) => true,
        };
        if take_pending {
            let Some(Pending(l, i, hints)) = pending.pop() else {
                break;
            };
            if !less(l, bound) {
                break;
            }
            // Start the support ascents at the answers: the ends found in stage 1 along the
            // normal, the subset's extreme along the frame's first in-plane axis.
            sc.hint = hints[0] as usize;
            sc.hint2 = hints[1] as usize;
            sc.hint_u = hints[2] as usize;
            let ax = frame(normals[i].0);
            let Some((s, a)) = rotate_about_below(shape, &ax, 0, crit, &mut sc, bound) else {
                continue;
            };
            push_top(&mut top, s, a);
            if less(s, bound) {
                bound = s;
            }
        } else {
            let (l, i, ends, h) = cheap[next];
            next += 1;
            if !less(l, bound) {
                // Sorted: every later cheap bound fails too.
                next = cheap.len();
                continue;
            }
            let (l1, hu) = lower_bound(
                small_shape,
                &frame(normals[i].0),
                h,
                crit,
                &mut sc_small,
                &mut small_u,
            );
            if less(l1, bound) {
                pending.push(Pending(l1, i, [ends[0], ends[1], map(hu)]));
            }
        }
    }
    // A small polytope: also the boxes with two adjacent faces each flush with an edge.
    let so_far = top.first().map(|t| t.0).unwrap_or(best.0);
    for (s, a) in edge_pair_boxes(hv, hull, crit, so_far) {
        push_top(&mut top, s, a);
    }
    // Scores from silhouettes are exact up to rounding; re-score on the vertices. Each of the
    // best few is refined (a refinement stops as soon as a round does not improve).
    for &(_, a) in &top {
        consider(score_axes(hv, &a, crit), a, &mut best);
    }
    let r = refine(shape, best.1, crit, &mut sc, 2, 80);
    consider(score_axes(hv, &r.1, crit), r.1, &mut best);
    best.1
}

/// Whether the first nonzero coordinate of `d` is negative: `d` and `-d` are one direction,
/// and the canonical one of the two has this `false`.
fn negative_first(d: DVec3) -> bool {
    d.x < 0.0 || (d.x == 0.0 && (d.y < 0.0 || (d.y == 0.0 && d.z < 0.0)))
}

/// The dedupe key of a unit direction: its coordinates rounded to 1e-9.
fn dir_key(d: DVec3) -> (i64, i64, i64) {
    (
        (d.x * 1e9).round() as i64,
        (d.y * 1e9).round() as i64,
        (d.z * 1e9).round() as i64,
    )
}

/// Hulls with at most this many distinct edge directions get [`edge_pair_boxes`].
const EDGE_PAIR_DIRS: usize = 32;
/// Golden-section steps per bracketed pair: the bracket of 2π/16 shrinks to about 2e-10 rad
/// (at an optimum where the support vertices switch, the score's error is linear in the
/// angle, so the refinement after it cannot be relied on to polish a coarse bracket).
const GOLDEN_STEPS: usize = 44;
/// Pairs, best sample first, that get the bracketed search.
const EDGE_PAIR_BRACKETS: usize = 8;
/// Orientations sampled per edge pair, before the bracketed search.
const EDGE_PAIR_SAMPLES: usize = 16;

/// The best boxes, for a hull with few distinct edge directions, among those with one axis
/// normal to an edge direction `e1` and a second axis normal to an edge direction `e2`
/// (O'Rourke's characterisation of the least box: two adjacent faces each flush with an edge
/// of the hull, which face-flush boxes do not cover; the regular octahedron's least box is
/// of that kind, 64/27 against 8/3 for the best face-flush one, and a local refinement
/// from the face-flush box does not leave that local optimum).
///
/// For each unordered pair `(e1, e2)` (`e1 = e2` included: the boxes with an axis along
/// `e1`), the first axis `u` turns through half a circle normal to `e1`, the second is
/// `u × e2` normalized, the third completes the frame: [`EDGE_PAIR_SAMPLES`] samples; for
/// the [`EDGE_PAIR_BRACKETS`] pairs with the best samples, a golden-section search between
/// the best sample's neighbours. Returns the three best
/// (scored on the hull's vertices); none when the hull has more than [`EDGE_PAIR_DIRS`]
/// distinct edge directions (a large hull's face-flush boxes are dense enough that the
/// refinement starts near any such optimum), fewer than two vertices, or when `so_far`, the
/// best score found, already meets the hull's own volume (or half area) within 1e-9.
fn edge_pair_boxes(
    hv: &[DVec3],
    hull: &Hull,
    crit: ObbCriterion,
    so_far: Score,
) -> Vec<(Score, [DVec3; 3])> {
    let mut dirs: Vec<((i64, i64, i64), DVec3)> = Vec::new();
    for f in &hull.faces {
        for k in 0..3 {
            let (a, b) = (f[k] as usize, f[(k + 1) % 3] as usize);
            let (Some(&pa), Some(&pb)) = (hv.get(a), hv.get(b)) else {
                continue;
            };
            if a > b {
                continue;
            }
            let d = normalize_or_zero(pb - pa);
            if d == DVec3::ZERO {
                continue;
            }
            let d = if negative_first(d) { -d } else { d };
            let key = dir_key(d);
            if !dirs.iter().any(|e| e.0 == key) {
                if dirs.len() == EDGE_PAIR_DIRS {
                    return Vec::new();
                }
                dirs.push((key, d));
            }
        }
    }
    // No box around the hull has less volume, or less area, than the hull: a best box within
    // 1e-9 of that (a box's corners) is optimal enough. The measure is rounded to the twin's
    // precision, which the margin adds.
    let floor = match crit {
        ObbCriterion::Volume => hull.volume() as f64,
        ObbCriterion::Area => hull.area() as f64 / 2.0,
    };
    if so_far.0 <= floor * (1.0 + 1e-9 + 8.0 * Real::EPSILON as f64) {
        return Vec::new();
    }
    let mut out: Vec<(Score, [DVec3; 3])> = Vec::new();
    // The frame at angle `t` of the family for `e2`, the first axis `p cos t + q sin t`.
    let frame_at = |e2: DVec3, p: DVec3, q: DVec3, t: f64| -> Option<[DVec3; 3]> {
        let u = p * t.cos() + q * t.sin();
        let v = normalize_or_zero(u.cross(e2));
        if v == DVec3::ZERO {
            return None;
        }
        Some([u, v, u.cross(v)])
    };
    let step = std::f64::consts::PI / EDGE_PAIR_SAMPLES as f64;
    // The family of the pair (i, j): its first axis's circle (p, q) and its second edge.
    let family = |i: usize, j: usize| {
        let (e1, e2) = (dirs[i].1, dirs[j].1);
        let p = any_perp(e1);
        (p, e1.cross(p), e2)
    };
    let eval = |(p, q, e2): (DVec3, DVec3, DVec3), t: f64| {
        frame_at(e2, p, q, t).map(|a| (score_axes(hv, &a, crit), a))
    };
    // Every pair sampled; the best sample of each, best first.
    let mut sampled: Vec<(Score, usize, usize, f64)> = Vec::new();
    for i in 0..dirs.len() {
        for j in i..dirs.len() {
            let fam = family(i, j);
            let mut best: Option<(Score, f64)> = None;
            for k in 0..EDGE_PAIR_SAMPLES {
                let t = k as f64 * step;
                if let Some((s, _)) = eval(fam, t) {
                    if best.is_none_or(|b| less(s, b.0)) {
                        best = Some((s, t));
                    }
                }
            }
            if let Some((s, t)) = best {
                sampled.push((s, i, j, t));
            }
        }
    }
    sampled.sort_unstable_by(|a, b| by_score(a.0, b.0));
    // The best few pairs bracketed: a golden-section search on [t0 - step, t0 + step] (the
    // score is continuous in t; a frame that degenerates scores as infinite).
    for &(_, i, j, t0) in sampled.iter().take(EDGE_PAIR_BRACKETS) {
        let fam = family(i, j);
        let g = (5f64.sqrt() - 1.0) / 2.0;
        let score_t = |t: f64| {
            eval(fam, t)
                .map(|e| e.0)
                .unwrap_or((f64::INFINITY, f64::INFINITY))
        };
        let (mut a, mut b) = (t0 - step, t0 + step);
        let (mut c, mut d) = (b - g * (b - a), a + g * (b - a));
        let (mut fc, mut fd) = (score_t(c), score_t(d));
        for _ in 0..GOLDEN_STEPS {
            if less(fc, fd) {
                b = d;
                d = c;
                fd = fc;
                c = b - g * (b - a);
                fc = score_t(c);
            } else {
                a = c;
                c = d;
                fc = fd;
                d = a + g * (b - a);
                fd = score_t(d);
            }
        }
        for t in [t0, c, d] {
            if let Some((s, ax)) = eval(fam, t) {
                out.push((s, ax));
            }
        }
    }
    out.sort_unstable_by(|a, b| by_score(a.0, b.0));
    out.truncate(3);
    out
}

/// Total order on scores (`less` for non-NaN scores).
fn by_score(a: Score, b: Score) -> std::cmp::Ordering {
    a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1))
}

/// A face normal waiting for its exact evaluation: its subset bound, its index, and the
/// starting vertices of the ascents. Ordered so that a max-heap pops the smallest bound.
struct Pending(Score, usize, [u32; 3]);

impl PartialEq for Pending {
    fn eq(&self, o: &Self) -> bool {
        self.cmp(o) == std::cmp::Ordering::Equal
    }
}
impl Eq for Pending {}
impl PartialOrd for Pending {
    fn partial_cmp(&self, o: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Pending {
    fn cmp(&self, o: &Self) -> std::cmp::Ordering {
        by_score(o.0, self.0).then(o.1.cmp(&self.1))
    }
}

/// The high bit of a face-normal tag: the face is at the low end along the canonical normal.
const FLIP: u32 = 1 << 31;

/// The extent of `pts` along `n`, and the indices of the lowest and highest point.
fn extent(pts: &[DVec3], n: DVec3) -> (f64, usize, usize) {
    let (mut lo, mut hi, mut ilo, mut ihi) = (f64::INFINITY, f64::NEG_INFINITY, 0, 0);
    for (i, p) in pts.iter().enumerate() {
        let s = p.dot(n);
        if s < lo {
            lo = s;
            ilo = i;
        }
        if s > hi {
            hi = s;
            ihi = i;
        }
    }
    ((hi - lo).max(0.0), ilo, ihi)
}

/// A cheap lower bound on the best box about the unit `n`, of extent `h` along it, around
/// any superset of the polytope's vertices: its projected area `A` (a quarter of
/// `Σ |n·N_f|` over the faces' doubled-area normals) gives `ab ≥ A` and `a + b ≥ 2√A` for the
/// rectangle's sides.
fn area_bound(t: &Topo, h: f64, n: DVec3, crit: ObbCriterion) -> Score {
    let a = 0.25 * t.fnorm.iter().map(|f| f.dot(n).abs()).sum::<f64>();
    // Shrink by a few ulps so rounding in the sums cannot lift the bound above the truth.
    let a = (a * (1.0 - 1e-12)).max(0.0);
    let v = h * a;
    let half_area = a + 2.0 * h * a.sqrt();
    match crit {
        ObbCriterion::Volume => (v, half_area),
        ObbCriterion::Area => (half_area, v),
    }
}

/// A lower bound on the best box about `axes[0]`, of extent `h` along it, around any
/// superset of the shape's vertices: the best rectangle of the shape's own projection.
///
/// Also returns the index (into the shape's vertices) of the vertex highest along `axes[1]`,
/// a starting point for the exact evaluation's ascents; `hint_u` is where the search for it
/// starts on a polytope (and is updated to it).
fn lower_bound(
    sh: Shape,
    axes: &[DVec3; 3],
    h: f64,
    crit: ObbCriterion,
    sc: &mut Scratch,
    hint_u: &mut usize,
) -> (Score, usize) {
    let w = axes[0];
    if let Shape::Hull(t) = sh {
        sc.hint_u = *hint_u;
        let ok = t.silhouette_walk(w, axes[1], axes[2], sc);
        *hint_u = sc.hint_u;
        if ok {
            return (calipers(&sc.hull, h, crit).0, *hint_u);
        }
    }
    let pts = sh.pts();
    let (mut iu, mut hu) = (0, f64::NEG_INFINITY);
    for (i, p) in pts.iter().enumerate() {
        let t = p.dot(axes[1]);
        if t > hu {
            hu = t;
            iu = i;
        }
    }
    project_hull(pts, axes[1], axes[2], w, sc);
    (calipers(&sc.hull, h, crit).0, iu)
}

/// The axes for a hull that is flat up to rounding (a flat set rotated, or rounded to the
/// twin: a solid hull no thicker than `64·ε·s`, `s` its largest coordinate magnitude, `ε` the
/// twin's epsilon): the normal of its largest face, and the least-area rectangle of the
/// projection in that plane (rotating calipers). `None` when the hull is thicker.
///
/// Such a slab's thickness is rounding noise; a least-volume search would trade in-plane area
/// for a noise-thin axis, so the box is taken as its least-area rectangle times its thickness,
/// as for exactly flat input.
fn thin_axes(
    hv: &[DVec3],
    hull: &Hull,
    crit: ObbCriterion,
    sc: &mut Scratch,
) -> Option<[DVec3; 3]> {
    let mut n = DVec3::ZERO;
    for f in &hull.faces {
        let (Some(&a), Some(&b), Some(&c)) = (
            hv.get(f[0] as usize),
            hv.get(f[1] as usize),
            hv.get(f[2] as usize),
        ) else {
            continue;
        };
        let m = (b - a).cross(c - a);
        if m.length_squared() > n.length_squared() {
            n = m;
        }
    }
    let n = normalize_or_zero(n);
    if n == DVec3::ZERO {
        return None;
    }
    let (mut lo, mut hi, mut scale) = (f64::INFINITY, f64::NEG_INFINITY, 0.0f64);
    for &p in hv {
        let s = p.dot(n);
        lo = lo.min(s);
        hi = hi.max(s);
        scale = scale.max(p.abs().max_element());
    }
    if !(hi - lo <= 64.0 * (Real::EPSILON as f64) * scale) {
        return None;
    }
    let u0 = any_perp(n);
    let ax = [n, u0, n.cross(u0)];
    Some(rotate_about(Shape::Points(hv), &ax, 0, crit, sc).1)
}
