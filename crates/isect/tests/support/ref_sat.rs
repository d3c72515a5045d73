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
//!
//! Directions are deduplicated up to scale. `overlap_bruteforce` decides the same question
//! from the definition (0 in the hull of the differences) for small inputs, to check this one.

use super::q::*;
use num_bigint::BigInt;
use num_traits::{Signed, Zero};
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

// The axis computations run in integers: both point sets are scaled by the same power of two
// (every float is a dyadic rational), which changes no sign and no direction.

type Z = BigInt;
type Z3 = [Z; 3];

fn zsub(a: &Z3, b: &Z3) -> Z3 {
    [&a[0] - &b[0], &a[1] - &b[1], &a[2] - &b[2]]
}
fn zcross(a: &Z3, b: &Z3) -> Z3 {
    [
        &a[1] * &b[2] - &a[2] * &b[1],
        &a[2] * &b[0] - &a[0] * &b[2],
        &a[0] * &b[1] - &a[1] * &b[0],
    ]
}
fn zdot(a: &Z3, b: &Z3) -> Z {
    &a[0] * &b[0] + &a[1] * &b[1] + &a[2] * &b[2]
}

/// Both shapes' points as integers, scaled by one common power of two.
fn scaled(a: &RShape, b: &RShape) -> (Vec<Z3>, Vec<Z3>) {
    let bits =
        a.v.iter()
            .chain(&b.v)
            .flatten()
            .map(|x| x.denom().bits())
            .max()
            .unwrap_or(1)
            .saturating_sub(1);
    let m = Q::from_integer(BigInt::from(1) << bits);
    let conv = |s: &RShape| -> Vec<Z3> {
        s.v.iter()
            .map(|p| p.clone().map(|x| (x * &m).to_integer()))
            .collect()
    };
    (conv(a), conv(b))
}

/// Canonical form of a direction up to non-zero scale: divided by the gcd of its components,
/// first non-zero component positive.
fn canon(d: &Z3) -> Option<Z3> {
    let gcd = |a: Z, b: &Z| {
        let (mut a, mut b) = (a.abs(), b.abs());
        while !b.is_zero() {
            let r = &a % &b;
            a = b;
            b = r;
        }
        a
    };
    let g = d.iter().fold(Z::zero(), gcd);
    if g.is_zero() {
        return None;
    }
    let mut c = d.clone().map(|x| x / &g);
    if c.iter()
        .find(|x| !x.is_zero())
        .is_some_and(|x| x.is_negative())
    {
        c = c.map(|x| -x);
    }
    Some(c)
}

fn push_dir(set: &mut HashSet<Z3>, out: &mut Vec<Z3>, d: Z3) {
    if let Some(c) = canon(&d) {
        if set.insert(c.clone()) {
            out.push(c);
        }
    }
}

fn dirs(v: &[Z3]) -> Vec<Z3> {
    let (mut set, mut out) = (HashSet::new(), Vec::new());
    for i in 0..v.len() {
        for j in i + 1..v.len() {
            push_dir(&mut set, &mut out, zsub(&v[j], &v[i]));
        }
    }
    out
}

fn faces(v: &[Z3]) -> Vec<Z3> {
    let (mut set, mut out) = (HashSet::new(), Vec::new());
    for i in 0..v.len() {
        for j in i + 1..v.len() {
            for k in j + 1..v.len() {
                push_dir(
                    &mut set,
                    &mut out,
                    zcross(&zsub(&v[j], &v[i]), &zsub(&v[k], &v[i])),
                );
            }
        }
    }
    out
}

/// Affine dimension of a point set.
fn zdim(v: &[Z3]) -> usize {
    let ds = dirs(v);
    if ds.is_empty() {
        return 0;
    }
    let mut best = 1;
    for i in 0..ds.len() {
        for j in i + 1..ds.len() {
            let c = zcross(&ds[i], &ds[j]);
            if c.iter().any(|x| !x.is_zero()) {
                best = 2;
                if ds.iter().any(|k| !zdot(&c, k).is_zero()) {
                    return 3;
                }
            }
        }
    }
    best
}

/// Affine dimension of the hull.
pub fn dim(s: &RShape) -> usize {
    zdim(&scaled(s, s).0)
}

/// The full axis set (integer directions, in the scaled units of `scaled`).
fn zaxes(va: &[Z3], vb: &[Z3]) -> Vec<Z3> {
    let (da, db) = (dirs(va), dirs(vb));
    let (fa, fb) = (faces(va), faces(vb));
    let (mut set, mut out) = (HashSet::new(), Vec::new());
    for f in fa.iter().chain(&fb) {
        push_dir(&mut set, &mut out, f.clone());
    }
    for x in &da {
        for y in &db {
            push_dir(&mut set, &mut out, zcross(x, y));
        }
    }
    if zdim(va) <= 2 && zdim(vb) <= 2 {
        let units: Vec<Z3> = (0..3)
            .map(|i| {
                let mut u = [Z::zero(), Z::zero(), Z::zero()];
                u[i] = Z::from(1);
                u
            })
            .collect();
        for u in &units {
            push_dir(&mut set, &mut out, u.clone());
        }
        for e in da.iter().chain(&db) {
            push_dir(&mut set, &mut out, e.clone());
            for u in &units {
                push_dir(&mut set, &mut out, zcross(e, u));
            }
        }
        for f in fa.iter().chain(&fb) {
            for e in da.iter().chain(&db) {
                push_dir(&mut set, &mut out, zcross(f, e));
            }
        }
        for x in &da {
            for y in &db {
                let m = zcross(x, y);
                push_dir(&mut set, &mut out, zcross(&m, x));
                push_dir(&mut set, &mut out, zcross(&m, y));
            }
        }
    }
    out
}

fn zinterval(v: &[Z3], l: &Z3) -> (Z, Z) {
    let vals: Vec<Z> = v.iter().map(|p| zdot(l, p)).collect();
    (
        vals.iter().min().unwrap().clone(),
        vals.iter().max().unwrap().clone(),
    )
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
    let (va, vb) = scaled(a, b);
    !zaxes(&va, &vb).iter().any(|l| {
        let (alo, ahi) = zinterval(&va, l);
        let (blo, bhi) = zinterval(&vb, l);
        ahi < blo || bhi < alo
    })
}

/// The largest separation distance over the axis set (0 when overlapping), as `f64`.
pub fn separation(a: &RShape, b: &RShape) -> f64 {
    let (va, vb) = scaled(a, b);
    let bits =
        a.v.iter()
            .chain(&b.v)
            .flatten()
            .map(|x| x.denom().bits())
            .max()
            .unwrap_or(1)
            .saturating_sub(1);
    let unscale = to_f64(&Q::new(BigInt::from(1), BigInt::from(1) << bits));
    let mut best = 0.0f64;
    for l in zaxes(&va, &vb) {
        let (alo, ahi) = zinterval(&va, &l);
        let (blo, bhi) = zinterval(&vb, &l);
        let gap = (&blo - &ahi).max(&alo - &bhi);
        if gap.is_positive() {
            let d2 = Q::new(&gap * &gap, zdot(&l, &l));
            best = best.max(to_f64(&d2).sqrt() * unscale);
        }
    }
    best
}

/// Overlap from the definition, for small inputs: 0 ∈ hull(A − B) unless some direction `w`
/// has `w·d > 0` for every difference `d`; the candidates are the directions from the origin
/// to its projection onto the flat of 1, 2 or 3 differences (the nearest point of the hull
/// lies in the relative interior of such a face).
pub fn overlap_bruteforce(a: &RShape, b: &RShape) -> bool {
    let (va, vb) = scaled(a, b);
    let mut d = Vec::new();
    for x in &va {
        for y in &vb {
            d.push(zsub(x, y));
        }
    }
    let sep = |w: &Z3| w.iter().any(|x| !x.is_zero()) && d.iter().all(|p| zdot(w, p).is_positive());
    let n = d.len();
    for i in 0..n {
        if sep(&d[i]) {
            return false;
        }
        for j in i + 1..n {
            let e = zsub(&d[j], &d[i]);
            if sep(&zcross(&e, &zcross(&d[i], &e))) {
                return false;
            }
            for k in j + 1..n {
                let m = zcross(&e, &zsub(&d[k], &d[i]));
                if sep(&m) || sep(&m.clone().map(|x| -x)) {
                    return false;
                }
            }
        }
    }
    true
}
