//! The default fast OBB (RTR4 §22.3.4).

use super::*;

/// Directions of the fast OBB's extremal pass: the 13 of the 26-DOP, then 11 more between
/// them (so the sampled directions cover the sphere more evenly).
const FAST_DIRS: [[f32; 3]; 24] = [
    [1.0, 0.0, 0.0],
    [0.0, 1.0, 0.0],
    [0.0, 0.0, 1.0],
    [1.0, 1.0, 1.0],
    [1.0, 1.0, -1.0],
    [1.0, -1.0, 1.0],
    [1.0, -1.0, -1.0],
    [1.0, 1.0, 0.0],
    [1.0, -1.0, 0.0],
    [1.0, 0.0, 1.0],
    [1.0, 0.0, -1.0],
    [0.0, 1.0, 1.0],
    [0.0, 1.0, -1.0],
    [2.0, 1.0, 0.0],
    [0.0, 2.0, 1.0],
    [1.0, 0.0, 2.0],
    [2.0, -1.0, 0.0],
    [0.0, 2.0, -1.0],
    [-1.0, 0.0, 2.0],
    [1.0, 2.0, 2.0],
    [2.0, -2.0, 1.0],
    [2.0, 1.0, -2.0],
    [-1.0, 2.0, -2.0],
    [2.0, 2.0, 1.0],
];

/// For each direction, the indices of a point with the least and the greatest projection.
///
/// Blocks of `B` points: the projections of a block are kept, so finding the index of a new
/// extreme is a search of one stored column (no recomputation).
fn extreme_indices<const K: usize>(
    points: &[Vec3],
    sc: &Scan,
    dirs: &[[f32; 3]; K],
) -> [(usize, usize); K] {
    const B: usize = 16;
    let dx: [f32; K] = core::array::from_fn(|j| dirs[j][0]);
    let dy: [f32; K] = core::array::from_fn(|j| dirs[j][1]);
    let dz: [f32; K] = core::array::from_fn(|j| dirs[j][2]);
    // Centred on the AABB and scaled by a power of two to at most about 2 in magnitude, so
    // the f32 projections neither overflow nor lose the shape to the offset.
    let (lo64, hi64) = (d3(sc.lo), d3(sc.hi));
    let o = r3((lo64 + hi64) * 0.5);
    let s = pow2_scale(((hi64 - lo64) * 0.5).max_element()) as Real;
    let s = if s.is_finite() { s } else { 1.0 };
    let mut lo = [f32::INFINITY; K];
    let mut hi = [f32::NEG_INFINITY; K];
    let mut out = [(0usize, 0usize); K];
    let mut buf = [[0.0f32; K]; B];
    for (bi, block) in points.chunks(B).enumerate() {
        let mut blo = [f32::INFINITY; K];
        let mut bhi = [f32::NEG_INFINITY; K];
        for (row, &p) in buf.iter_mut().zip(block) {
            let q = (p - o) * s;
            let (x, y, z) = (q.x as f32, q.y as f32, q.z as f32);
            for j in 0..K {
                let s = dx[j] * x + dy[j] * y + dz[j] * z;
                row[j] = s;
                blo[j] = if s < blo[j] { s } else { blo[j] };
                bhi[j] = if s > bhi[j] { s } else { bhi[j] };
            }
        }
        let mut any = false;
        for j in 0..K {
            any |= (blo[j] < lo[j]) | (bhi[j] > hi[j]);
        }
        if !any {
            continue;
        }
        let rows = &buf[..block.len()];
        for j in 0..K {
            if blo[j] < lo[j] {
                lo[j] = blo[j];
                if let Some(r) = rows.iter().position(|row| row[j] == blo[j]) {
                    out[j].0 = bi * B + r;
                }
            }
            if bhi[j] > hi[j] {
                hi[j] = bhi[j];
                if let Some(r) = rows.iter().position(|row| row[j] == bhi[j]) {
                    out[j].1 = bi * B + r;
                }
            }
        }
    }
    out
}

/// Work counter for the refinement: each rotation step costs the number of points it
/// projects; the refinement stops taking optional steps once the budget is spent.
struct Budget {
    left: isize,
}

impl Budget {
    fn take(&mut self, m: usize) -> bool {
        if self.left <= 0 {
            return false;
        }
        self.left -= m as isize;
        true
    }
}

/// Coordinate descent over rotations about the box's own axes on `pts` (each step exact by
/// [`rotate_about`]), until no axis improves or the budget is spent.
fn descend_budget(
    pts: &[DVec3],
    axes: [DVec3; 3],
    crit: ObbCriterion,
    sc: &mut Scratch,
    budget: &mut Budget,
    first: usize,
) -> (Score, [DVec3; 3]) {
    let mut axes = orthonormalize(axes);
    let mut best = score_axes(pts, &axes, crit);
    let mut stale = 0;
    let mut k = first;
    // Starting past axis 0 means the box is already optimal about it.
    let mut need = if first == 0 { 3 } else { 2 };
    while budget.take(1) {
        let (s, a) = rotate_about(Shape::Points(pts), &axes, k, crit, sc);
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

/// Turns every refinement may take, whatever the input's size.
const BASE_TURNS: usize = 20;
/// One more turn per this many input points, up to [`MAX_EXTRA_TURNS`] more.
const POINTS_PER_TURN: usize = 64;
/// The most turns added for large inputs.
const MAX_EXTRA_TURNS: usize = 40;
/// Seeds descended from (the best after their first turn).
const DESCENTS: usize = 3;
/// Rounds of "add the points on the box's faces to the subset, refine again".
const ROUNDS: usize = 2;

/// The default fast OBB: DiTO seeds turned and refined on an extremal subset, then corrected
/// by passes over all points (RTR4 §22.3.4).
///
/// 1. One pass finds the points extreme along 24 fixed directions (the 26-DOP's 13 and 11
///    more), in `f32` on centred coordinates in both twins (the choice of points only steers
///    the fit).
/// 2. Seeds: one frame per triangle of DiTO's ditetrahedron (its normal, as scored by the
///    best of its edge frames) and the world axes. Each seed is turned exactly about its
///    normal (rotating calipers on the subset projected along it); the best few turned seeds
///    are refined by coordinate descent, each step the exact best rotation about one box axis.
/// 3. A pass over all points finds the points on the box's six faces; any that were not in
///    the subset join it and the refinement runs again (at most [`ROUNDS`] times).
/// 4. The final exact pass, and the AABB if its area is smaller.
///
/// Linear time: a fixed number of passes over the input (the scan, the extremal pass, and at
/// most `1 + ROUNDS` box passes), plus a refinement on a subset of at most 60 points that
/// takes at most `20 + min(n/64, 40)` turns (and never fewer than two per descent and
/// round), so its cost is a fixed amount on small inputs and a small fraction of the passes'
/// on large ones; nothing in it depends on the particular input beyond its size.
/// Approximate fit: on the shared meshes the surface area averages within about 1% of the
/// tightest box found by any method here (see the `bound_obb` bench); containment exact.
/// Degenerate input (one point, collinear, flat) comes out as for [`dito26`], refined.
pub fn fast(points: &[Vec3]) -> Result<Obb, BoundError> {
    let sc = scan(points)?;
    let crit = ObbCriterion::Area;
    let ex = extreme_indices(points, &sc, &FAST_DIRS);
    let mut idx: Vec<usize> = ex.iter().flat_map(|&(a, b)| [a, b]).collect();
    let sel26: Vec<DVec3> = idx[..26].iter().map(|&i| d3(points[i])).collect();
    let aabb_len = d3(sc.hi) - d3(sc.lo);
    let mut cands: Vec<(Score, [DVec3; 3])> = Vec::new();
    idx.sort_unstable();
    idx.dedup();
    let mut subset: Vec<DVec3> = idx.iter().map(|&i| d3(points[i])).collect();
    match dito_axes_all(&sel26, aabb_len, crit, Some(&mut cands)) {
        DitoAxes::Aabb => return aabb_box(points, &sc),
        DitoAxes::Line(u) => {
            let v = any_perp(u);
            cands.push((score_of(aabb_len, crit), [u, v, u.cross(v)]));
        }
        DitoAxes::Box(_) => {}
    }
    // One seed per DiTO triangle (its normal; the in-plane turn below subsumes the three edge
    // frames), scored by its best frame; then the world axes.
    let mut seeds: Vec<(Score, [DVec3; 3])> = Vec::new();
    for c in &cands {
        match seeds.last_mut() {
            Some(l) if l.1[1] == c.1[1] => {
                if less(c.0, l.0) {
                    *l = *c;
                }
            }
            _ => seeds.push(*c),
        }
    }
    seeds.sort_by(|a, b| a.0 .0.total_cmp(&b.0 .0));
    seeds.push((score_of(aabb_len, crit), [DVec3::X, DVec3::Y, DVec3::Z]));
    seeds.push((score_of(aabb_len, crit), [DVec3::Y, DVec3::Z, DVec3::X]));
    seeds.push((score_of(aabb_len, crit), [DVec3::Z, DVec3::X, DVec3::Y]));
    // Turns (exact rotations about one axis on the subset) allowed: a few, plus one per
    // `POINTS_PER_TURN` input points, so the refinement's cost is a bounded fraction of the passes.
    let total = BASE_TURNS + (points.len() / POINTS_PER_TURN).min(MAX_EXTRA_TURNS);
    let reserve = 2 * ROUNDS;
    let mut scratch = Scratch::default();
    let mut budget = Budget {
        left: total as isize,
    };
    // Each seed: the best turn about its normal.
    let mut turned: Vec<(Score, [DVec3; 3])> = Vec::new();
    for s in &seeds {
        budget.take(1);
        let ax = orthonormalize([s.1[1], s.1[2], s.1[0]]);
        turned.push(rotate_about(
            Shape::Points(&subset),
            &ax,
            0,
            crit,
            &mut scratch,
        ));
    }
    turned.sort_by(|a, b| a.0 .0.total_cmp(&b.0 .0));
    let mut best: Option<(Score, [DVec3; 3])> = None;
    let ntop = DESCENTS.min(turned.len());
    for (i, c) in turned.iter().take(ntop).enumerate() {
        let share = (budget.left - reserve as isize) / (ntop - i) as isize;
        let mut b = Budget { left: share.max(2) };
        let before = b.left;
        let r = descend_budget(&subset, c.1, crit, &mut scratch, &mut b, 1);
        budget.left -= before - b.left;
        if best.is_none_or(|b| less(r.0, b.0)) {
            best = Some(r);
        }
    }
    let (_, mut axes) = match best.or(turned.first().copied()) {
        Some(b) => b,
        None => return aabb_box(points, &sc),
    };
    let mut f = finalize(points, &sc, axes)?;
    for _ in 0..ROUNDS {
        let mut added = false;
        for &i in f.lo_idx.iter().chain(f.hi_idx.iter()) {
            if let Err(pos) = idx.binary_search(&i) {
                idx.insert(pos, i);
                subset.insert(pos, d3(points[i]));
                added = true;
            }
        }
        if !added {
            break;
        }
        let mut b = Budget {
            left: budget.left.max(2),
        };
        let (_, a) = descend_budget(&subset, axes, crit, &mut scratch, &mut b, 0);
        budget.left = b.left;
        axes = a;
        let g = finalize(points, &sc, axes)?;
        if less(score_of(g.len, crit), score_of(f.len, crit)) {
            f = g;
        }
    }
    if less(score_of(aabb_len, crit), score_of(f.len, crit)) {
        aabb_box(points, &sc)
    } else {
        Ok(f.obb)
    }
}
