//! Exact rational reference for triangle/triangle (RTR4 §22.11), written from the definition.
//!
//! Two closed triangles meet iff some edge of one meets the other (the extreme points of the
//! convex set they share lie on an edge of one of them, and a degenerate triangle is the union
//! of its edges). A closed edge `a + s (b − a)`, `s ∈ [0, 1]`, against a closed triangle is a
//! one-dimensional linear program: "on the plane" is an affine equation in `s`, "inside each
//! edge" an affine inequality; against a degenerate triangle, "on the segment c d" is the
//! affine system `(x − c) × (d − c) = 0`, `0 ≤ (x − c)·(d − c) ≤ |d − c|²`. The end points of
//! every feasible interval are the extreme points of the shared set, so their hull is the
//! exact intersection.

use super::q::*;
use num_traits::{One, Zero};

/// An exact triangle.
pub type T3 = [Q3; 3];

/// The exact triangle of three float points.
pub fn tri(v: [[f64; 3]; 3]) -> T3 {
    [q3(v[0]), q3(v[1]), q3(v[2])]
}

/// `(b − a) × (c − a)` of the triangle.
pub fn normal(t: &T3) -> Q3 {
    cross(&sub(&t[1], &t[0]), &sub(&t[2], &t[0]))
}

/// Zero area.
pub fn is_degenerate(t: &T3) -> bool {
    is_zero3(&normal(t))
}

/// An affine function `alpha + beta·s` of the edge parameter.
type Aff = (Q, Q);

/// The affine function `f(a + s (b − a))` for an affine `f` given by its values at a and b.
fn aff(fa: Q, fb: Q) -> Aff {
    let beta = &fb - &fa;
    (fa, beta)
}

/// The interval of `s ∈ [0, 1]` satisfying every `eq = 0` and `ge ≥ 0`, if not empty.
fn solve(eqs: &[Aff], ges: &[Aff]) -> Option<(Q, Q)> {
    let (mut lo, mut hi) = (Q::zero(), Q::one());
    for (alpha, beta) in eqs {
        if beta.is_zero() {
            if !alpha.is_zero() {
                return None;
            }
        } else {
            let s = -alpha / beta;
            lo = max(&lo, &s);
            hi = min(&hi, &s);
        }
    }
    for (alpha, beta) in ges {
        match sgn(beta) {
            0 => {
                if sgn(alpha) < 0 {
                    return None;
                }
            }
            1 => lo = max(&lo, &(-alpha / beta)),
            _ => hi = min(&hi, &(-alpha / beta)),
        }
    }
    (lo <= hi).then_some((lo, hi))
}

fn at(a: &Q3, b: &Q3, s: &Q) -> Q3 {
    add(a, &scale(&sub(b, a), s))
}

/// The parameter interval of the closed edge `a b` inside the closed segment `c d`.
fn edge_in_segment(a: &Q3, b: &Q3, c: &Q3, d: &Q3) -> Option<(Q, Q)> {
    let v = sub(d, c);
    let wa = sub(a, c);
    let wb = sub(b, c);
    let xa = cross(&wa, &v);
    let xb = cross(&wb, &v);
    let mut eqs: Vec<Aff> = (0..3).map(|i| aff(xa[i].clone(), xb[i].clone())).collect();
    if is_zero3(&v) {
        eqs = (0..3).map(|i| aff(wa[i].clone(), wb[i].clone())).collect();
        return solve(&eqs, &[]);
    }
    let vv = dot(&v, &v);
    let (pa, pb) = (dot(&wa, &v), dot(&wb, &v));
    let ges = [aff(pa.clone(), pb.clone()), aff(&vv - &pa, &vv - &pb)];
    solve(&eqs, &ges)
}

/// The parameter intervals of the closed edge `a b` inside the closed triangle `t`.
fn edge_in_triangle(a: &Q3, b: &Q3, t: &T3) -> Vec<(Q, Q)> {
    let n = normal(t);
    if is_zero3(&n) {
        return (0..3)
            .filter_map(|i| edge_in_segment(a, b, &t[i], &t[(i + 1) % 3]))
            .collect();
    }
    let eqs = [aff(dot(&n, &sub(a, &t[0])), dot(&n, &sub(b, &t[0])))];
    let ges: Vec<Aff> = (0..3)
        .map(|i| {
            let e = sub(&t[(i + 1) % 3], &t[i]);
            let f = |x: &Q3| dot(&cross(&e, &sub(x, &t[i])), &n);
            aff(f(a), f(b))
        })
        .collect();
    solve(&eqs, &ges).into_iter().collect()
}

/// The extreme points of the exact intersection (with repeats): their convex hull is the
/// set the two closed triangles share; empty iff they are disjoint.
pub fn points(t1: &T3, t2: &T3) -> Vec<Q3> {
    let mut out = Vec::new();
    for (s, t) in [(t1, t2), (t2, t1)] {
        for i in 0..3 {
            let (a, b) = (&s[i], &s[(i + 1) % 3]);
            for (lo, hi) in edge_in_triangle(a, b, t) {
                out.push(at(a, b, &lo));
                out.push(at(a, b, &hi));
            }
        }
    }
    out
}

/// True when the closed triangles share a point.
pub fn overlap(t1: &T3, t2: &T3) -> bool {
    for (s, t) in [(t1, t2), (t2, t1)] {
        for i in 0..3 {
            if !edge_in_triangle(&s[i], &s[(i + 1) % 3], t).is_empty() {
                return true;
            }
        }
    }
    false
}

/// Both triangles non-degenerate and in one plane.
pub fn coplanar(t1: &T3, t2: &T3) -> bool {
    let n = normal(t2);
    !is_degenerate(t1)
        && !is_degenerate(t2)
        && t1.iter().all(|p| dot(&n, &sub(p, &t2[0])).is_zero())
}

/// The two extreme points of a collinear point set (equal for a single point).
pub fn extremes(pts: &[Q3]) -> (Q3, Q3) {
    let mut best = (pts[0].clone(), pts[0].clone());
    let mut d = Q::zero();
    for a in pts {
        for b in pts {
            let w = sub(a, b);
            let l = dot(&w, &w);
            if l > d {
                d = l;
                best = (a.clone(), b.clone());
            }
        }
    }
    best
}

/// The strictly convex hull, in boundary order, of coplanar points in a plane with normal
/// `n` (projected along an axis where `n` is non-zero; gift wrapping).
pub fn hull(pts: &[Q3], n: &Q3) -> Vec<Q3> {
    let k = (0..3).max_by(|&i, &j| abs(&n[i]).cmp(&abs(&n[j]))).unwrap();
    let (i, j) = ((k + 1) % 3, (k + 2) % 3);
    let mut u: Vec<Q3> = Vec::new();
    for p in pts {
        if !u.contains(p) {
            u.push(p.clone());
        }
    }
    if u.len() <= 2 {
        return u;
    }
    let turn = |o: &Q3, a: &Q3, b: &Q3| {
        sgn(&((&a[i] - &o[i]) * (&b[j] - &o[j]) - (&a[j] - &o[j]) * (&b[i] - &o[i])))
    };
    let d2 = |a: &Q3, b: &Q3| {
        let w = sub(a, b);
        dot(&w, &w)
    };
    // Start at the lexicographically smallest point (a hull vertex).
    let start = u
        .iter()
        .min_by(|a, b| (&a[i], &a[j]).cmp(&(&b[i], &b[j])))
        .unwrap()
        .clone();
    let mut h = vec![start.clone()];
    let mut cur = start;
    loop {
        // The next vertex: every other point is to its left, or collinear and closer.
        let mut next = if u[0] == cur {
            u[1].clone()
        } else {
            u[0].clone()
        };
        for c in &u {
            if *c == cur {
                continue;
            }
            let t = turn(&cur, &next, c);
            if t < 0 || (t == 0 && d2(&cur, c) > d2(&cur, &next)) {
                next = c.clone();
            }
        }
        if next == h[0] {
            break;
        }
        h.push(next.clone());
        cur = next;
        if h.len() > u.len() {
            break;
        }
    }
    h
}

/// Squared distance between two exact points, as f64.
pub fn dist2(a: &Q3, b: &Q3) -> f64 {
    let w = sub(a, b);
    to_f64(&dot(&w, &w))
}
