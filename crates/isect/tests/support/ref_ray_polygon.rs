//! Exact rational reference for ray/polygon (RTR4 §22.9), written from the definition.
//!
//! The hit point is the exact intersection `p = o + t·d`, `t = −(n·o + d_p)/(n·d)`, of the ray
//! with the polygon's stored plane (`n·d = 0`: miss). `t` must lie in the closed interval.
//! The axis of the largest `|n_k|` (ties: lowest index) is dropped from `p` and the vertices;
//! the closed region of the projected outline (boundary included) under the even-odd or the
//! nonzero rule decides. Off the boundary, both rules count signed crossings of the `+x`
//! half-line from the point with the classic PNPOLY condition `(a_y > p_y) ≠ (b_y > p_y)`
//! and the exact intercept.

use super::q::*;

/// Even-odd or nonzero.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Rule {
    EvenOdd,
    NonZero,
}

/// The dropped axis: largest `|n_k|`, ties to the lower index.
pub fn dominant_axis(n: [f64; 3]) -> usize {
    let a = [n[0].abs(), n[1].abs(), n[2].abs()];
    if a[0] >= a[1] && a[0] >= a[2] {
        0
    } else if a[1] >= a[2] {
        1
    } else {
        2
    }
}

/// Is `p` on the closed segment `a b`?
pub fn on_segment(p: &[Q; 2], a: &[Q; 2], b: &[Q; 2]) -> bool {
    if orient2d(a, b, p) != 0 {
        return false;
    }
    let within = |k: usize| min(&a[k], &b[k]) <= p[k] && p[k] <= max(&a[k], &b[k]);
    within(0) && within(1)
}

/// Is `p` on the outline?
pub fn on_boundary(p: &[Q; 2], verts: &[[Q; 2]]) -> bool {
    let n = verts.len();
    (0..n).any(|i| on_segment(p, &verts[i], &verts[(i + 1) % n]))
}

/// Signed crossings of the `+x` half-line from `p` (the winding number when `p` is off the
/// outline): `+1` for an edge going up, `−1` going down.
pub fn winding(p: &[Q; 2], verts: &[[Q; 2]]) -> i64 {
    let n = verts.len();
    let mut w = 0;
    for i in 0..n {
        let a = &verts[i];
        let b = &verts[(i + 1) % n];
        if (a[1] > p[1]) != (b[1] > p[1]) {
            let x = &a[0] + (&p[1] - &a[1]) * (&b[0] - &a[0]) / (&b[1] - &a[1]);
            if p[0] < x {
                w += if b[1] > a[1] { 1 } else { -1 };
            }
        }
    }
    w
}

/// The closed 2D inside test (boundary inside). Fewer than 3 vertices: false.
pub fn inside_2d(p: &[Q; 2], verts: &[[Q; 2]], rule: Rule) -> bool {
    if verts.len() < 3 {
        return false;
    }
    if on_boundary(p, verts) {
        return true;
    }
    let w = winding(p, verts);
    match rule {
        Rule::EvenOdd => w % 2 != 0,
        Rule::NonZero => w != 0,
    }
}

/// The winding number of `p + (2^-400, −2^-900)`: for float inputs of moderate size no
/// feature of the outline lies that close, so this is the number of the region reached by
/// pushing `p` infinitesimally right, then (less) down.
pub fn nudged_winding(p: &[Q; 2], verts: &[[Q; 2]]) -> i64 {
    let two = qi(2);
    let pow = |e: i32| -> Q {
        let mut x = qi(1);
        for _ in 0..e {
            x /= &two;
        }
        x
    };
    let np = [&p[0] + pow(400), &p[1] - pow(900)];
    winding(&np, verts)
}

/// Converts float 2D points.
pub fn q2(p: [f64; 2]) -> [Q; 2] {
    [q(p[0]), q(p[1])]
}

/// The exact ray/polygon hit parameter, if any.
#[allow(clippy::too_many_arguments)]
pub fn ray_polygon(
    o: [f64; 3],
    d: [f64; 3],
    verts: &[[f64; 3]],
    normal: [f64; 3],
    dp: f64,
    lo: Option<f64>,
    hi: Option<f64>,
    rule: Rule,
) -> Option<Q> {
    if verts.len() < 3 {
        return None;
    }
    let (qo, qd, qn) = (q3(o), q3(d), q3(normal));
    let den = dot(&qn, &qd);
    if sgn(&den) == 0 {
        return None;
    }
    let t = -(dot(&qn, &qo) + q(dp)) / &den;
    if !super::ref_ray_triangle::in_interval(&t, lo, hi) {
        return None;
    }
    let p = add(&qo, &scale(&qd, &t));
    let k = dominant_axis(normal);
    let keep = |v: &Q3| -> [Q; 2] {
        let mut out = Vec::new();
        for (i, c) in v.iter().enumerate() {
            if i != k {
                out.push(c.clone());
            }
        }
        [out[0].clone(), out[1].clone()]
    };
    let p2 = keep(&p);
    let v2: Vec<[Q; 2]> = verts.iter().map(|v| keep(&q3(*v))).collect();
    if inside_2d(&p2, &v2, rule) {
        Some(t)
    } else {
        None
    }
}
