//! Exact rational reference for ray/triangle (RTR4 §22.8), written from the definition.
//!
//! The ray `o + t·d`, `t ∈ [t_min, t_max]` (closed; `None` for an infinite end), meets the
//! closed triangle `v0 v1 v2` when the linear system `o + t·d = (1 − u − v)·v0 + u·v1 + v·v2`
//! (Eq. 22.13) has a unique solution with `u ≥ 0`, `v ≥ 0`, `u + v ≤ 1` and `t` in the
//! interval. No unique solution (ray parallel to or in the plane, zero-area triangle) is a
//! miss. Solved by Cramer's rule in rationals.

use super::q::*;

/// The exact solution of the ray/plane-of-triangle system: `(det, t, u, v)` where `det` is the
/// determinant of `[−d, e1, e2]` (zero: no unique solution).
pub fn solve(
    o: [f64; 3],
    d: [f64; 3],
    v0: [f64; 3],
    v1: [f64; 3],
    v2: [f64; 3],
) -> Option<(Q, Q, Q, Q)> {
    let (o, d, p0, p1, p2) = (q3(o), q3(d), q3(v0), q3(v1), q3(v2));
    let e1 = sub(&p1, &p0);
    let e2 = sub(&p2, &p0);
    let s = sub(&o, &p0);
    let nd = neg(&d);
    // det of the matrix with columns a, b, c is a · (b × c).
    let det3 = |a: &Q3, b: &Q3, c: &Q3| dot(a, &cross(b, c));
    let det = det3(&nd, &e1, &e2);
    if sgn(&det) == 0 {
        return None;
    }
    let t = det3(&s, &e1, &e2) / &det;
    let u = det3(&nd, &s, &e2) / &det;
    let v = det3(&nd, &e1, &s) / &det;
    Some((det, t, u, v))
}

/// Is `t` inside the closed interval with optional ends?
pub fn in_interval(t: &Q, lo: Option<f64>, hi: Option<f64>) -> bool {
    let above = match lo {
        Some(l) => &q(l) <= t,
        None => true,
    };
    let below = match hi {
        Some(h) => t <= &q(h),
        None => true,
    };
    above && below
}

/// The exact hit `(t, u, v)`, if any (two-sided).
pub fn ray_triangle(
    o: [f64; 3],
    d: [f64; 3],
    tri: [[f64; 3]; 3],
    lo: Option<f64>,
    hi: Option<f64>,
) -> Option<(Q, Q, Q)> {
    let (_, t, u, v) = solve(o, d, tri[0], tri[1], tri[2])?;
    let w = qi(1) - &u - &v;
    if sgn(&u) >= 0 && sgn(&v) >= 0 && sgn(&w) >= 0 && in_interval(&t, lo, hi) {
        Some((t, u, v))
    } else {
        None
    }
}

/// The exact hit on the front face only: the ray sees `v0, v1, v2` counter-clockwise, i.e.
/// the determinant of `[−d, e1, e2]` (= `e1 · (d × e2)`) is positive.
pub fn ray_triangle_culling(
    o: [f64; 3],
    d: [f64; 3],
    tri: [[f64; 3]; 3],
    lo: Option<f64>,
    hi: Option<f64>,
) -> Option<(Q, Q, Q)> {
    let (det, _, _, _) = solve(o, d, tri[0], tri[1], tri[2])?;
    if sgn(&det) > 0 {
        ray_triangle(o, d, tri, lo, hi)
    } else {
        None
    }
}
