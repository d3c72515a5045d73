//! Exact rational reference for plane/box and plane/sphere classification (RTR4 §22.10).
//!
//! Written from the definition: the plane is the set `n·x + d = 0` for the float fields as
//! given (the normal need not be unit), its positive side is outside. A closed volume is
//! Outside when `n·x + d > 0` on all of it, Inside when `< 0` on all of it, else Intersecting.
//! For a box the extremes of the affine function are at corners, so the reference evaluates all
//! eight corners; for a ball they are `s ∓ r‖n‖`, compared by squaring.

use super::q::*;
use isect::Classification;

/// The corners `{lo, hi}³` of a box (in the order of the bits of the index).
pub fn aabb_corners(lo: [f64; 3], hi: [f64; 3]) -> Vec<Q3> {
    (0..8)
        .map(|k| {
            let pick = |axis: usize| {
                if k & (1 << axis) != 0 {
                    hi[axis]
                } else {
                    lo[axis]
                }
            };
            q3([pick(0), pick(1), pick(2)])
        })
        .collect()
}

/// The corners `c + Σ ±hᵢ uᵢ` of an OBB given by its fields (exact, any axes).
pub fn obb_corners(c: [f64; 3], axes: [[f64; 3]; 3], h: [f64; 3]) -> Vec<Q3> {
    let c = q3(c);
    let u: Vec<Q3> = axes.iter().map(|a| q3(*a)).collect();
    (0..8)
        .map(|k| {
            let mut p = c.clone();
            for i in 0..3 {
                let hi = q(h[i]);
                let s = if k & (1 << i) != 0 { hi } else { -hi };
                p = add(&p, &scale(&u[i], &s));
            }
            p
        })
        .collect()
}

/// The minimum and maximum of `n·x + d` over the points.
pub fn extremes(n: [f64; 3], d: f64, points: &[Q3]) -> (Q, Q) {
    let (n, d) = (q3(n), q(d));
    let vals: Vec<Q> = points.iter().map(|p| dot(&n, p) + &d).collect();
    let mut lo = vals[0].clone();
    let mut hi = vals[0].clone();
    for v in &vals {
        lo = min(&lo, v);
        hi = max(&hi, v);
    }
    (lo, hi)
}

/// The classification from the exact extremes.
pub fn classify(lo: &Q, hi: &Q) -> Classification {
    if sgn(lo) > 0 {
        Classification::Outside
    } else if sgn(hi) < 0 {
        Classification::Inside
    } else {
        Classification::Intersecting
    }
}

/// Plane/AABB, exactly, over the eight corners.
pub fn plane_aabb(n: [f64; 3], d: f64, lo: [f64; 3], hi: [f64; 3]) -> Classification {
    let (a, b) = extremes(n, d, &aabb_corners(lo, hi));
    classify(&a, &b)
}

/// Plane/OBB, exactly, over the eight corners of the fields as given.
pub fn plane_obb(
    n: [f64; 3],
    d: f64,
    c: [f64; 3],
    axes: [[f64; 3]; 3],
    h: [f64; 3],
) -> Classification {
    let (a, b) = extremes(n, d, &obb_corners(c, axes, h));
    classify(&a, &b)
}

/// Plane/sphere, exactly: with `s = n·c + d`, Outside iff `s > 0 ∧ s² > r²‖n‖²`, Inside iff
/// `s < 0 ∧ s² > r²‖n‖²` (the radius by magnitude).
pub fn plane_sphere(n: [f64; 3], d: f64, c: [f64; 3], r: f64) -> Classification {
    let nq = q3(n);
    let s = dot(&nq, &q3(c)) + q(d);
    let r = abs(&q(r));
    let clear = &s * &s > &r * &r * dot(&nq, &nq);
    match (clear, sgn(&s)) {
        (true, 1) => Classification::Outside,
        (true, -1) => Classification::Inside,
        _ => Classification::Intersecting,
    }
}

/// Whether the sphere's exact signed clearance from the plane, `|s| − r‖n‖`, is at most
/// `slack` (so a conservative method may call it Intersecting).
pub fn sphere_clearance_within(n: [f64; 3], d: f64, c: [f64; 3], r: f64, slack: &Q) -> bool {
    let nq = q3(n);
    let s = abs(&(dot(&nq, &q3(c)) + q(d)));
    let r = abs(&q(r));
    // |s| − r‖n‖ ≤ slack  ⇔  |s| − slack ≤ r‖n‖.
    let lhs = &s - slack;
    sgn(&lhs) <= 0 || &lhs * &lhs <= &r * &r * dot(&nq, &nq)
}
