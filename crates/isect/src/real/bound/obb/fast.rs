//! The default fast OBB (RTR4 §22.3.4).

use super::*;

/// Directions of the fast OBB's extremal pass: the 13 of the 26-DOP, then 11 more between
/// them (so the sampled directions cover the sphere more evenly).
const FAST_DIRS: [[Real; 3]; 24] = [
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

/// The default fast OBB: DiTO seeds refined on an extremal subset, then corrected by passes
/// over all points (RTR4 §22.3.4).
///
/// 1. One pass finds the points extreme along 24 fixed directions (the 26-DOP's 13 and 11
///    more).
/// 2. DiTO's candidate boxes (AABB, the ditetrahedron's 21 triangle-edge frames) are scored by
///    surface area on those points; the best few are refined by coordinate descent, each step
///    the exact best rotation about one box axis (rotating calipers on the projected points).
/// 3. A pass over all points finds the points on the box's six faces; any that were not in the
///    subset join it and the refinement runs again (at most a few times), so the points that
///    fix the final box take part in its fit.
/// 4. The final exact pass, and the AABB if its area is smaller.
///
/// Linear time (a fixed number of passes, the refinement on a subset of bounded size).
/// Approximate fit: on the shared meshes the surface area averages within a few percent of
/// the tightest box found by any method here (see the `bound_obb` bench); containment exact.
/// Degenerate input (one point, collinear, flat) comes out as for [`dito26`], refined.
pub fn fast(points: &[Vec3]) -> Result<Obb, BoundError> {
    let sc = scan(points)?;
    let crit = ObbCriterion::Area;
    let ex = extremes(points, &FAST_DIRS);
    let mut idx: Vec<usize> = ex.iter().flat_map(|&(a, b)| [a, b]).collect();
    // DiTO over the 13 26-DOP pairs (the paper's selection), candidates kept.
    let sel26: Vec<DVec3> = idx[..26].iter().map(|&i| d3(points[i])).collect();
    let aabb_len = d3(sc.hi) - d3(sc.lo);
    let mut cands: Vec<(Score, [DVec3; 3])> = Vec::new();
    let mut subset: Vec<DVec3>;
    idx.sort_unstable();
    idx.dedup();
    subset = idx.iter().map(|&i| d3(points[i])).collect();
    match dito_axes_all(&sel26, aabb_len, crit, Some(&mut cands)) {
        DitoAxes::Aabb => return aabb_box(points, &sc),
        DitoAxes::Line(u) => {
            let v = any_perp(u);
            cands.push((score_of(aabb_len, crit), [u, v, u.cross(v)]));
        }
        DitoAxes::Box(_) => {}
    }
    cands.push((score_of(aabb_len, crit), [DVec3::X, DVec3::Y, DVec3::Z]));
    // Re-score on the subset and refine the best few.
    for c in cands.iter_mut() {
        c.0 = score_axes(&subset, &c.1, crit);
    }
    cands.sort_by(|a, b| a.0 .0.total_cmp(&b.0 .0));
    let mut scratch = Scratch::default();
    let mut best: Option<(Score, [DVec3; 3])> = None;
    for c in cands.iter().take(3) {
        let r = descend(Shape::Points(&subset), c.1, crit, &mut scratch, 30);
        if best.is_none_or(|b| less(r.0, b.0)) {
            best = Some(r);
        }
    }
    let (_, mut axes) = best.unwrap_or((score_of(aabb_len, crit), [DVec3::X, DVec3::Y, DVec3::Z]));
    let mut f = finalize(points, &sc, axes)?;
    for _ in 0..3 {
        let mut added = false;
        for &i in f.lo_idx.iter().chain(f.hi_idx.iter()) {
            if let Err(pos) = idx.binary_search(&i) {
                idx.insert(pos, i);
                added = true;
            }
        }
        if !added {
            break;
        }
        subset = idx.iter().map(|&i| d3(points[i])).collect();
        let (_, a) = descend(Shape::Points(&subset), axes, crit, &mut scratch, 30);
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
