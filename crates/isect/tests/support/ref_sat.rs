//! Exact rational reference for the separating axis test.
//!
//! A shape is the convex hull of exact rational points. Two hulls are disjoint iff some axis of
//! the full set separates their projections (open gap between closed intervals):
//! - every face normal of each hull: the cross products of all vertex triples (a superset of
//!   the facet normals), and
//! - every edge × edge cross product, with edges taken as all vertex pairs (a superset of the
//!   hull edges), and
//! - when both hulls are flat (affine dimension ≤ 2), the completions for flat and collinear
//!   Minkowski differences: face × edge, `(e_a × e_b) × e_a`, `(e_a × e_b) × e_b`, the edges,
//!   the coordinate axes and edge × coordinate axis.
//! Directions are deduplicated up to scale. `overlap_bruteforce` decides the same question
//! from the definition (0 in the hull of the differences) for small inputs, to check this one.

use super::q::*;
use std::collections::HashSet;

/// A convex hull of exact points.
#[derive(Clone, Debug)]
pub struct RShape {
    pub v: Vec<Q3>,
}

pub fn from_points(p: &[[f64; 3]]) -> RShape {
    RShape {
        v: p.iter().map(|&x| q3(x)).collect(),
    }
}

pub fn aabb(lo: [f64; 3], hi: [f64; 3]) -> RShape {
    let mut v = Vec::new();
    for k in 0..8 {
        v.push([0, 1, 2].map(|i| q(if k & (1 << i) != 0 { hi[i] } else { lo[i] })));
    }
    RShape { v }
}

/// The parallelepiped `c + Σ tᵢaᵢ`, `|tᵢ| ≤ |hᵢ|`.
pub fn obb(c: [f64; 3], a: [[f64; 3]; 3], h: [f64; 3]) -> RShape {
    let mut v = Vec::new();
    for k in 0..8 {
        let mut p = q3(c);
        for i in 0..3 {
            let hi = abs(&q(h[i]));
            let s = if k & (1 << i) != 0 { hi } else { -hi };
            p = add(&p, &scale(&q3(a[i]), &s));
        }
        v.push(p);
    }
    RShape { v }
}

/// Canonical form of a direction up to non-zero scale (first non-zero component = 1).
fn canon(d: &Q3) -> Option<Q3> {
    let f = d.iter().find(|x| sgn(x) != 0)?.clone();
    Some([&d[0] / &f, &d[1] / &f, &d[2] / &f])
}

fn push_dir(set: &mut HashSet<Q3>, out: &mut Vec<Q3>, d: Q3) {
    if let Some(c) = canon(&d) {
        if set.insert(c.clone()) {
            out.push(c);
        }
    }
}

fn dirs(s: &RShape) -> Vec<Q3> {
    let (mut set, mut out) = (HashSet::new(), Vec::new());
    for i in 0..s.v.len() {
        for j in i + 1..s.v.len() {
            push_dir(&mut set, &mut out, sub(&s.v[j], &s.v[i]));
        }
    }
    out
}

fn faces(s: &RShape) -> Vec<Q3> {
    let (mut set, mut out) = (HashSet::new(), Vec::new());
    let v = &s.v;
    for i in 0..v.len() {
        for j in i + 1..v.len() {
            for k in j + 1..v.len() {
                push_dir(
                    &mut set,
                    &mut out,
                    cross(&sub(&v[j], &v[i]), &sub(&v[k], &v[i])),
                );
            }
        }
    }
    out
}

/// Affine dimension of the hull.
pub fn dim(s: &RShape) -> usize {
    let ds = dirs(s);
    if ds.is_empty() {
        return 0;
    }
    let mut best = 1;
    for i in 0..ds.len() {
        for j in i + 1..ds.len() {
            let c = cross(&ds[i], &ds[j]);
            if !is_zero3(&c) {
                best = 2;
                for k in ds.iter() {
                    if sgn(&dot(&c, k)) != 0 {
                        return 3;
                    }
                }
            }
        }
    }
    best
}

/// The full axis set.
pub fn axes(a: &RShape, b: &RShape) -> Vec<Q3> {
    let (da, db) = (dirs(a), dirs(b));
    let (fa, fb) = (faces(a), faces(b));
    let (mut set, mut out) = (HashSet::new(), Vec::new());
    for f in fa.iter().chain(&fb) {
        push_dir(&mut set, &mut out, f.clone());
    }
    for x in &da {
        for y in &db {
            push_dir(&mut set, &mut out, cross(x, y));
        }
    }
    if dim(a) <= 2 && dim(b) <= 2 {
        let units: Vec<Q3> = (0..3)
            .map(|i| {
                let mut u = zero3();
                u[i] = qi(1);
                u
            })
            .collect();
        for u in &units {
            push_dir(&mut set, &mut out, u.clone());
        }
        for e in da.iter().chain(&db) {
            push_dir(&mut set, &mut out, e.clone());
            for u in &units {
                push_dir(&mut set, &mut out, cross(e, u));
            }
        }
        for f in fa.iter().chain(&fb) {
            for e in da.iter().chain(&db) {
                push_dir(&mut set, &mut out, cross(f, e));
            }
        }
        for x in &da {
            for y in &db {
                let m = cross(x, y);
                push_dir(&mut set, &mut out, cross(&m, x));
                push_dir(&mut set, &mut out, cross(&m, y));
            }
        }
    }
    out
}

/// Exact projection interval.
pub fn interval(s: &RShape, l: &Q3) -> (Q, Q) {
    let vals: Vec<Q> = s.v.iter().map(|p| dot(l, p)).collect();
    (
        vals.iter().min().unwrap().clone(),
        vals.iter().max().unwrap().clone(),
    )
}

/// Is there an open gap between the closed projections on `l`?
pub fn separated_on(a: &RShape, b: &RShape, l: &Q3) -> bool {
    let (alo, ahi) = interval(a, l);
    let (blo, bhi) = interval(b, l);
    ahi < blo || bhi < alo
}

/// Exact overlap of the closed hulls.
pub fn overlap(a: &RShape, b: &RShape) -> bool {
    !axes(a, b).iter().any(|l| separated_on(a, b, l))
}

/// The largest separation distance over the axis set (0 when overlapping), as `f64`.
pub fn separation(a: &RShape, b: &RShape) -> f64 {
    let mut best = 0.0f64;
    for l in axes(a, b) {
        let (alo, ahi) = interval(a, &l);
        let (blo, bhi) = interval(b, &l);
        let gap = max(&(&blo - &ahi), &(&alo - &bhi));
        if sgn(&gap) > 0 {
            let d2 = &(&gap * &gap) / &dot(&l, &l);
            best = best.max(to_f64(&d2).sqrt());
        }
    }
    best
}

/// Overlap from the definition, for small inputs: 0 ∈ hull(A − B) unless some direction `w`
/// has `w·d > 0` for every difference `d`; the candidates are the directions from the origin
/// to its projection onto the flat of 1, 2 or 3 differences (the nearest point of the hull
/// lies in the relative interior of such a face).
pub fn overlap_bruteforce(a: &RShape, b: &RShape) -> bool {
    let mut d = Vec::new();
    for x in &a.v {
        for y in &b.v {
            d.push(sub(x, y));
        }
    }
    let sep = |w: &Q3| !is_zero3(w) && d.iter().all(|p| sgn(&dot(w, p)) > 0);
    let n = d.len();
    for i in 0..n {
        if sep(&d[i]) {
            return false;
        }
        for j in i + 1..n {
            let e = sub(&d[j], &d[i]);
            if sep(&cross(&e, &cross(&d[i], &e))) {
                return false;
            }
            for k in j + 1..n {
                let m = cross(&e, &sub(&d[k], &d[i]));
                if sep(&m) || sep(&neg(&m)) {
                    return false;
                }
            }
        }
    }
    true
}
