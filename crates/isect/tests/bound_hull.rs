//! Quickhull (RTR4 §22.3.3): exact convexity, closedness and containment, the exact vertex
//! set against a brute force, exact volumes on the grid, degenerate inputs and real meshes.
//!
//! The checks here share no code with the library: orientation signs are a plain float
//! evaluation with a generous error bound that falls back to rationals (`support::q`), and
//! the brute force decides "p is in the convex hull of the others" by Carathéodory (p lies in
//! some point, segment, triangle or tetrahedron of the others) in rationals.

mod support;

#[path = "../benches/common_mesh.rs"]
mod common_mesh;

use num_bigint::BigInt;
use num_traits::Zero;
use proptest::prelude::*;
use std::collections::{HashMap, HashSet};
use std::ops::{Add, Mul, Sub};
use support::q;

// ---------------------------------------------------------------------------------------------
// A twin-independent view of a hull.

#[derive(Clone, Debug)]
pub struct H {
    pub dim: u8,
    pub v: Vec<[f64; 3]>,
    pub idx: Vec<u32>,
    pub faces: Vec<[u32; 3]>,
    pub planes: Vec<([f64; 3], f64)>,
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

// Exact integer arithmetic: a set of floats is a set of integers times one power of two.

/// `x = m · 2^e` with `m` odd (or zero).
fn decompose(x: f64) -> (i64, i32) {
    let bits = x.to_bits();
    let exp = ((bits >> 52) & 0x7ff) as i32;
    let frac = (bits & ((1u64 << 52) - 1)) as i64;
    let (mut m, mut e) = if exp == 0 {
        (frac, -1074)
    } else {
        (frac | (1i64 << 52), exp - 1075)
    };
    if m == 0 {
        return (0, 0);
    }
    let tz = m.trailing_zeros();
    m >>= tz;
    e += tz as i32;
    (if bits >> 63 == 1 { -m } else { m }, e)
}

/// The floats as integers over one common power of two, and the largest bit length.
fn scaled_ints(xs: &[f64]) -> (Vec<BigInt>, u64) {
    let d: Vec<(i64, i32)> = xs.iter().map(|&x| decompose(x)).collect();
    let emin = d
        .iter()
        .filter(|t| t.0 != 0)
        .map(|t| t.1)
        .min()
        .unwrap_or(0);
    let v: Vec<BigInt> = d
        .iter()
        .map(|&(m, e)| {
            if m == 0 {
                BigInt::zero()
            } else {
                BigInt::from(m) << ((e - emin) as usize)
            }
        })
        .collect();
    let bits = v.iter().map(|x| x.bits()).max().unwrap_or(0);
    (v, bits)
}

/// The arithmetic the exact checks need (i128 for small integers, BigInt otherwise).
trait Ex:
    Clone + PartialOrd + Zero + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self>
{
}
impl<T: Clone + PartialOrd + Zero + Add<Output = T> + Sub<Output = T> + Mul<Output = T>> Ex for T {}

fn xsub<T: Ex>(a: &[T; 3], b: &[T; 3]) -> [T; 3] {
    [
        a[0].clone() - b[0].clone(),
        a[1].clone() - b[1].clone(),
        a[2].clone() - b[2].clone(),
    ]
}
fn xcross<T: Ex>(a: &[T; 3], b: &[T; 3]) -> [T; 3] {
    [
        a[1].clone() * b[2].clone() - a[2].clone() * b[1].clone(),
        a[2].clone() * b[0].clone() - a[0].clone() * b[2].clone(),
        a[0].clone() * b[1].clone() - a[1].clone() * b[0].clone(),
    ]
}
fn xdot<T: Ex>(a: &[T; 3], b: &[T; 3]) -> T {
    a[0].clone() * b[0].clone() + a[1].clone() * b[1].clone() + a[2].clone() * b[2].clone()
}
fn xsgn<T: Ex>(x: &T) -> i8 {
    let z = T::zero();
    if *x > z {
        1
    } else if *x < z {
        -1
    } else {
        0
    }
}
fn xzero3<T: Ex>(a: &[T; 3]) -> bool {
    a.iter().all(|x| xsgn(x) == 0)
}
/// Sign of `(p − a) · ((b − a) × (c − a))`.
fn xout<T: Ex>(a: &[T; 3], b: &[T; 3], c: &[T; 3], p: &[T; 3]) -> i8 {
    xsgn(&xdot(&xsub(p, a), &xcross(&xsub(b, a), &xsub(c, a))))
}

/// Points as exact integers (common scale); `Ok` for i128 when degree-4 expressions fit.
fn int_points(pts: &[[f64; 3]]) -> Result<Vec<[i128; 3]>, Vec<[BigInt; 3]>> {
    let flat: Vec<f64> = pts.iter().flatten().copied().collect();
    let (v, bits) = scaled_ints(&flat);
    let big: Vec<[BigInt; 3]> = v
        .chunks_exact(3)
        .map(|c| [c[0].clone(), c[1].clone(), c[2].clone()])
        .collect();
    if bits <= 28 {
        Ok(big
            .iter()
            .map(|c| c.clone().map(|x| i128::try_from(x).unwrap()))
            .collect())
    } else {
        Err(big)
    }
}

/// Exact sign of `(p − a) · ((b − a) × (c − a))`: 1 when `p` is outside the counter-clockwise
/// face `a b c`. Float with a bound of 1e-13 × the permanent (the true error is below 1e-15 ×
/// it), exact integers otherwise.
fn out_sign(a: [f64; 3], b: [f64; 3], c: [f64; 3], p: [f64; 3]) -> i8 {
    if p == a || p == b || p == c {
        return 0;
    }
    let (e1, e2, w) = (sub(b, a), sub(c, a), sub(p, a));
    let s = dot(w, cross(e1, e2));
    let perm = w[0].abs() * ((e1[1] * e2[2]).abs() + (e1[2] * e2[1]).abs())
        + w[1].abs() * ((e1[2] * e2[0]).abs() + (e1[0] * e2[2]).abs())
        + w[2].abs() * ((e1[0] * e2[1]).abs() + (e1[1] * e2[0]).abs());
    if perm.is_finite() && perm > 1e-200 && s.abs() > 1e-13 * perm {
        return if s > 0.0 { 1 } else { -1 };
    }
    match int_points(&[a, b, c, p]) {
        Ok(v) => xout(&v[0], &v[1], &v[2], &v[3]),
        Err(v) => xout(&v[0], &v[1], &v[2], &v[3]),
    }
}

/// Exact sign of `n · p + d` (the stored plane values).
fn plane_sign(n: [f64; 3], d: f64, p: [f64; 3]) -> i8 {
    let t = dot(n, p) + d;
    let mag = (n[0] * p[0]).abs() + (n[1] * p[1]).abs() + (n[2] * p[2]).abs() + d.abs();
    if mag.is_finite() && mag > 1e-200 && t.abs() > 1e-13 * mag {
        return if t > 0.0 { 1 } else { -1 };
    }
    // n_i p_i = m m' 2^(e + e'), d = m_d 2^e_d, summed over a common power of two.
    let mut terms: Vec<(BigInt, i32)> = (0..3)
        .map(|i| {
            let (m1, e1) = decompose(n[i]);
            let (m2, e2) = decompose(p[i]);
            (BigInt::from(m1) * BigInt::from(m2), e1 + e2)
        })
        .collect();
    let (md, ed) = decompose(d);
    terms.push((BigInt::from(md), ed));
    let emin = terms.iter().map(|t| t.1).min().unwrap_or(0);
    let sum: BigInt = terms
        .into_iter()
        .map(|(m, e)| m << ((e - emin) as usize))
        .sum();
    xsgn(&sum)
}

/// Exact sign of the `k` component of `(b − a) × (c − a)`.
fn orient2(a: [f64; 3], b: [f64; 3], c: [f64; 3], k: usize) -> i8 {
    let (i, j) = ((k + 1) % 3, (k + 2) % 3);
    let s = (b[i] - a[i]) * (c[j] - a[j]) - (b[j] - a[j]) * (c[i] - a[i]);
    let perm = ((b[i] - a[i]) * (c[j] - a[j])).abs() + ((b[j] - a[j]) * (c[i] - a[i])).abs();
    if perm.is_finite() && perm > 1e-200 && s.abs() > 1e-13 * perm {
        return if s > 0.0 { 1 } else { -1 };
    }
    let cross_k = |v: &[[BigInt; 3]]| {
        let e1 = xsub(&v[1], &v[0]);
        let e2 = xsub(&v[2], &v[0]);
        xsgn(&xcross(&e1, &e2)[k])
    };
    match int_points(&[a, b, c]) {
        Ok(v) => {
            let e1 = xsub(&v[1], &v[0]);
            let e2 = xsub(&v[2], &v[0]);
            xsgn(&xcross(&e1, &e2)[k])
        }
        Err(v) => cross_k(&v),
    }
}

/// `v` divided by its largest magnitude (for float cross products of huge or tiny vectors).
fn shrink(v: [f64; 3]) -> [f64; 3] {
    let m = v[0].abs().max(v[1].abs()).max(v[2].abs());
    if m > 0.0 {
        v.map(|x| x / m)
    } else {
        v
    }
}

fn key(p: [f64; 3]) -> [u64; 3] {
    p.map(|x| (x + 0.0).to_bits())
}

/// Evenly spaced sample of at most `m` indices of `0..n`.
fn sample(n: usize, m: usize) -> Vec<usize> {
    if n <= m {
        (0..n).collect()
    } else {
        (0..m).map(|k| k * n / m).collect()
    }
}

/// Every property of a correct hull of `pts`; `budget` caps faces × points tested.
fn check_hull(pts: &[[f64; 3]], h: &H, budget: usize) {
    assert_eq!(h.v.len(), h.idx.len());
    // Vertices are input points, distinct, each the smallest index among its duplicates.
    let mut first: HashMap<[u64; 3], u32> = HashMap::new();
    for (i, p) in pts.iter().enumerate() {
        first.entry(key(*p)).or_insert(i as u32);
    }
    let mut seen = HashSet::new();
    for (v, &i) in h.v.iter().zip(&h.idx) {
        assert_eq!(*v, pts[i as usize], "vertex is not input point {i}");
        assert_eq!(
            first[&key(*v)],
            i,
            "vertex {i} is not the first of its duplicates"
        );
        assert!(seen.insert(key(*v)), "duplicate vertex {i}");
    }
    match h.dim {
        0 => {
            assert_eq!(h.v.len(), 1);
            assert!(pts.iter().all(|p| *p == h.v[0]));
            assert!(h.faces.is_empty() && h.planes.is_empty());
        }
        1 => check_segment(pts, h),
        2 => check_polygon(pts, h),
        3 => check_solid(pts, h, budget),
        d => panic!("bad dim {d}"),
    }
}

fn check_segment(pts: &[[f64; 3]], h: &H) {
    assert_eq!(h.v.len(), 2);
    let (a, b) = (q::q3(h.v[0]), q::q3(h.v[1]));
    let ab = q::sub(&b, &a);
    assert!(!q::is_zero3(&ab));
    let len2 = q::dot(&ab, &ab);
    for p in pts {
        let ap = q::sub(&q::q3(*p), &a);
        assert!(
            q::is_zero3(&q::cross(&ab, &ap)),
            "point off the segment's line"
        );
        let t = q::dot(&ap, &ab);
        assert!(q::sgn(&t) >= 0 && t <= len2, "point beyond the segment");
    }
    assert!(h.faces.is_empty() && h.planes.is_empty());
}

fn check_polygon(pts: &[[f64; 3]], h: &H) {
    let m = h.v.len();
    assert!(m >= 3);
    let (v0, v1, v2) = (h.v[0], h.v[1], h.v[2]);
    // All points exactly coplanar with the first three vertices (not collinear).
    let k = (0..3)
        .find(|&k| orient2(v0, v1, v2, k) != 0)
        .expect("first three vertices collinear");
    for p in pts {
        assert_eq!(
            out_sign(v0, v1, v2, *p),
            0,
            "flat hull of non-coplanar points"
        );
    }
    // Strictly convex, counter-clockwise in the projection, every point inside (closed).
    let s = orient2(v0, v1, v2, k);
    for i in 0..m {
        let (a, b, c) = (h.v[i], h.v[(i + 1) % m], h.v[(i + 2) % m]);
        assert_eq!(orient2(a, b, c, k), s, "polygon not strictly convex at {i}");
    }
    for p in pts {
        for i in 0..m {
            let o = orient2(h.v[i], h.v[(i + 1) % m], *p, k);
            assert!(o == 0 || o == s, "point outside the polygon");
        }
    }
    // Fan, and the plane's normal sees the polygon counter-clockwise.
    assert_eq!(h.faces.len(), m - 2);
    for (t, f) in h.faces.iter().enumerate() {
        assert_eq!(*f, [0, t as u32 + 1, t as u32 + 2]);
    }
    assert_eq!(h.planes.len(), 1);
    let (n, d) = h.planes[0];
    assert!((dot(n, n).sqrt() - 1.0).abs() < 1e-5);
    let c = cross(shrink(sub(v1, v0)), shrink(sub(v2, v0)));
    assert!(
        dot(n, c) > 0.0,
        "plane normal against the polygon's orientation"
    );
    let scale =
        h.v.iter()
            .flatten()
            .fold(0.0f64, |m, x| m.max(x.abs()))
            .max(f64::MIN_POSITIVE);
    for v in &h.v {
        assert!(
            (dot(n, *v) + d).abs() <= 1e-5 * scale,
            "plane far from vertex"
        );
    }
}

fn check_solid(pts: &[[f64; 3]], h: &H, budget: usize) {
    let nv = h.v.len();
    let nf = h.faces.len();
    assert!(nv >= 4 && nf >= 4);
    assert_eq!(h.planes.len(), nf);
    // Closed, consistently oriented: each directed edge once, with its reverse.
    let mut directed = HashSet::new();
    let mut used = vec![false; nv];
    for f in &h.faces {
        for k in 0..3 {
            let (u, v) = (f[k], f[(k + 1) % 3]);
            assert!((u as usize) < nv && u != v);
            used[u as usize] = true;
            assert!(directed.insert((u, v)), "directed edge {u}->{v} twice");
        }
    }
    for &(u, v) in &directed {
        assert!(directed.contains(&(v, u)), "edge {u}-{v} in one face only");
    }
    assert!(used.iter().all(|u| *u), "a vertex in no face");
    let e = directed.len() / 2;
    assert_eq!(nv as i64 - e as i64 + nf as i64, 2, "Euler characteristic");
    // No degenerate face.
    for f in &h.faces {
        let (a, b, c) = (h.v[f[0] as usize], h.v[f[1] as usize], h.v[f[2] as usize]);
        assert!((0..3).any(|k| orient2(a, b, c, k) != 0), "degenerate face");
    }
    // Exact convexity and containment: every (sampled) point on or behind every face, and
    // behind every stored plane. Vertices are always tested.
    let m = (budget / nf).max(1);
    let mut test: Vec<[f64; 3]> = sample(pts.len(), m).into_iter().map(|i| pts[i]).collect();
    if test.len() < pts.len() {
        test.extend_from_slice(&h.v);
    }
    for (f, (n, d)) in h.faces.iter().zip(&h.planes) {
        let (a, b, c) = (h.v[f[0] as usize], h.v[f[1] as usize], h.v[f[2] as usize]);
        for p in &test {
            assert!(out_sign(a, b, c, *p) <= 0, "point {p:?} outside face {f:?}");
            assert!(
                plane_sign(*n, *d, *p) <= 0,
                "point {p:?} outside plane {n:?} {d:e}"
            );
        }
        let fnrm = cross(shrink(sub(b, a)), shrink(sub(c, a)));
        let l = dot(fnrm, fnrm).sqrt();
        if l.is_finite() && l > 0.0 {
            assert!(dot(*n, fnrm) / l > 0.0, "plane normal points inward");
        }
        assert!(
            (dot(*n, *n).sqrt() - 1.0).abs() < 1e-5,
            "plane normal not unit"
        );
    }
    // Only strictly extreme points: at least three distinct planes meet at each vertex.
    let mut incident: Vec<Vec<usize>> = vec![Vec::new(); nv];
    for (t, f) in h.faces.iter().enumerate() {
        for v in f {
            incident[*v as usize].push(t);
        }
    }
    for (v, inc) in incident.iter().enumerate() {
        let mut reps: Vec<usize> = Vec::new();
        for &t in inc {
            let g = h.faces[t];
            let coplanar = |r: usize| {
                let f = h.faces[r];
                let (a, b, c) = (h.v[f[0] as usize], h.v[f[1] as usize], h.v[f[2] as usize]);
                g.iter().all(|&x| out_sign(a, b, c, h.v[x as usize]) == 0)
            };
            if !reps.iter().any(|&r| coplanar(r)) {
                reps.push(t);
                if reps.len() >= 3 {
                    break;
                }
            }
        }
        assert!(
            reps.len() >= 3,
            "vertex {v} (input {}) is not strictly extreme",
            h.idx[v]
        );
    }
}

// ---------------------------------------------------------------------------------------------
// Brute force: the strictly extreme points, by Carathéodory in rationals.

fn in_segment<T: Ex>(p: &[T; 3], a: &[T; 3], b: &[T; 3]) -> bool {
    let ab = xsub(b, a);
    let ap = xsub(p, a);
    let t = xdot(&ap, &ab);
    xzero3(&xcross(&ab, &ap)) && xsgn(&t) >= 0 && t <= xdot(&ab, &ab)
}

fn in_triangle<T: Ex>(p: &[T; 3], a: &[T; 3], b: &[T; 3], c: &[T; 3]) -> bool {
    let n = xcross(&xsub(b, a), &xsub(c, a));
    if xzero3(&n) || xsgn(&xdot(&xsub(p, a), &n)) != 0 {
        return false;
    }
    let edge = |x: &[T; 3], y: &[T; 3]| xsgn(&xdot(&xcross(&xsub(y, x), &xsub(p, x)), &n)) >= 0;
    edge(a, b) && edge(b, c) && edge(c, a)
}

fn in_tetra<T: Ex>(p: &[T; 3], a: &[T; 3], b: &[T; 3], c: &[T; 3], d: &[T; 3]) -> bool {
    let o = xout(a, b, c, d);
    if o == 0 {
        return false;
    }
    [
        xout(p, b, c, d),
        xout(a, p, c, d),
        xout(a, b, p, d),
        xout(a, b, c, p),
    ]
    .iter()
    .all(|&s| s == 0 || s == o)
}

/// Carathéodory: `p` is in the hull of `s` iff it is in a point, segment, triangle or
/// tetrahedron of `s`.
fn in_hull_of<T: Ex>(p: &[T; 3], s: &[&[T; 3]]) -> bool {
    let n = s.len();
    for i in 0..n {
        if s[i] == p {
            return true;
        }
        for j in i + 1..n {
            if in_segment(p, s[i], s[j]) {
                return true;
            }
            for k in j + 1..n {
                if in_triangle(p, s[i], s[j], s[k]) {
                    return true;
                }
                for l in k + 1..n {
                    if in_tetra(p, s[i], s[j], s[k], s[l]) {
                        return true;
                    }
                }
            }
        }
    }
    false
}

fn extreme_of<T: Ex>(qs: &[[T; 3]]) -> Vec<bool> {
    (0..qs.len())
        .map(|t| {
            let others: Vec<&[T; 3]> = qs
                .iter()
                .enumerate()
                .filter(|(u, _)| *u != t)
                .map(|(_, x)| x)
                .collect();
            !in_hull_of(&qs[t], &others)
        })
        .collect()
}

/// Input indices of the strictly extreme points (the first of each group of duplicates).
fn brute_vertices(pts: &[[f64; 3]]) -> Vec<u32> {
    let mut reps: Vec<usize> = Vec::new();
    for i in 0..pts.len() {
        if !reps.iter().any(|&r| pts[r] == pts[i]) {
            reps.push(i);
        }
    }
    let rp: Vec<[f64; 3]> = reps.iter().map(|&r| pts[r]).collect();
    let ext = match int_points(&rp) {
        Ok(v) => extreme_of(&v),
        Err(v) => extreme_of(&v),
    };
    reps.iter()
        .zip(ext)
        .filter(|(_, e)| *e)
        .map(|(&r, _)| r as u32)
        .collect()
}

/// Six times the exact volume of the convex hull of grid points (coordinates `k / 4`), as an
/// integer multiple of 1/64: facets by brute force over vertex triples, each polygon ordered
/// around its normal, cones from the origin.
fn brute_volume6_times64(pts: &[[f64; 3]], verts: &[u32]) -> i128 {
    let iv: Vec<[i128; 3]> = verts
        .iter()
        .map(|&i| pts[i as usize].map(|x| (x * 4.0) as i128))
        .collect();
    for (k, &i) in verts.iter().enumerate() {
        for c in 0..3 {
            assert_eq!(
                iv[k][c] as f64,
                pts[i as usize][c] * 4.0,
                "not a grid point"
            );
        }
    }
    let isub = |a: [i128; 3], b: [i128; 3]| [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
    let icross = |a: [i128; 3], b: [i128; 3]| {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    };
    let idot = |a: [i128; 3], b: [i128; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let n = iv.len();
    let mut facets: HashSet<Vec<usize>> = HashSet::new();
    let mut total = 0i128;
    for i in 0..n {
        for j in i + 1..n {
            for k in j + 1..n {
                let mut nrm = icross(isub(iv[j], iv[i]), isub(iv[k], iv[i]));
                if nrm == [0, 0, 0] {
                    continue;
                }
                let sides: Vec<i128> = iv.iter().map(|p| idot(isub(*p, iv[i]), nrm)).collect();
                let pos = sides.iter().any(|s| *s > 0);
                let neg = sides.iter().any(|s| *s < 0);
                if pos && neg {
                    continue;
                }
                if pos {
                    nrm = [-nrm[0], -nrm[1], -nrm[2]];
                }
                let on: Vec<usize> = (0..n).filter(|&t| sides[t] == 0).collect();
                if !facets.insert(on.clone()) {
                    continue;
                }
                let pivot = on[0];
                let mut rest: Vec<usize> = on[1..].to_vec();
                rest.sort_by(|&a, &b| {
                    let s = idot(icross(isub(iv[a], iv[pivot]), isub(iv[b], iv[pivot])), nrm);
                    0.cmp(&s)
                });
                for w in rest.windows(2) {
                    let (a, b, c) = (iv[pivot], iv[w[0]], iv[w[1]]);
                    total += idot(a, icross(b, c));
                }
            }
        }
    }
    total
}

/// Six times the exact volume enclosed by the hull's faces (grid points), ×64.
fn faces_volume6_times64(h: &H) -> i128 {
    let iv: Vec<[i128; 3]> = h.v.iter().map(|p| p.map(|x| (x * 4.0) as i128)).collect();
    h.faces
        .iter()
        .map(|f| {
            let (a, b, c) = (iv[f[0] as usize], iv[f[1] as usize], iv[f[2] as usize]);
            a[0] * (b[1] * c[2] - b[2] * c[1])
                + a[1] * (b[2] * c[0] - b[0] * c[2])
                + a[2] * (b[0] * c[1] - b[1] * c[0])
        })
        .sum()
}

// ---------------------------------------------------------------------------------------------
// Generators.

/// Up to `n` points from one regime, with duplicates likely.
fn small_set(n: usize) -> impl Strategy<Value = Vec<[f64; 3]>> {
    prop_oneof![
        prop::collection::vec(support::gen::vec3_grid(), 1..=n),
        prop::collection::vec(support::gen::vec3_coarse(), 1..=n),
        prop::collection::vec(support::gen::vec3_random(), 1..=n),
        (
            prop::collection::vec(support::gen::vec3(), 1..=4),
            prop::collection::vec(0usize..4, 1..=n)
        )
            .prop_map(|(pool, ix)| ix.iter().map(|&i| pool[i % pool.len()]).collect()),
    ]
}

/// Points `a + s u + t v` with small integers `s, t` (exactly coplanar in f32).
fn flat_set(n: usize) -> impl Strategy<Value = Vec<[f64; 3]>> {
    (
        support::gen::vec3_grid(),
        support::gen::vec3_coarse(),
        support::gen::vec3_coarse(),
        prop::collection::vec((-3i32..=3, -3i32..=3), 1..=n),
    )
        .prop_map(|(a, u, v, st)| {
            st.iter()
                .map(|&(s, t)| {
                    let (s, t) = (s as f64, t as f64);
                    [
                        a[0] + s * u[0] + t * v[0],
                        a[1] + s * u[1] + t * v[1],
                        a[2] + s * u[2] + t * v[2],
                    ]
                })
                .collect()
        })
}

/// Points `a + s u` (exactly collinear).
fn line_set(n: usize) -> impl Strategy<Value = Vec<[f64; 3]>> {
    (
        support::gen::vec3_grid(),
        support::gen::vec3_coarse(),
        prop::collection::vec(-4i32..=4, 1..=n),
    )
        .prop_map(|(a, u, s)| {
            s.iter()
                .map(|&s| {
                    let s = s as f64;
                    [a[0] + s * u[0], a[1] + s * u[1], a[2] + s * u[2]]
                })
                .collect()
        })
}

fn medium_set() -> impl Strategy<Value = Vec<[f64; 3]>> {
    prop_oneof![
        prop::collection::vec(support::gen::vec3_grid(), 4..300),
        prop::collection::vec(support::gen::vec3_coarse(), 4..300),
        prop::collection::vec(support::gen::vec3_random(), 4..300),
    ]
}

/// Sets large enough for the prefilter: grid, coarse grid and random points, some in a
/// thin shell, some repeated.
fn large_set() -> impl Strategy<Value = Vec<[f64; 3]>> {
    let base = prop_oneof![
        prop::collection::vec(support::gen::vec3_grid(), 1100..1600),
        prop::collection::vec(support::gen::vec3_coarse(), 1100..1600),
        prop::collection::vec(support::gen::vec3_random(), 1100..1600),
        prop::collection::vec(support::gen::vec3_coarse(), 40..80).prop_map(|pool| {
            // Copies of a small pool, later copies first in places.
            (0..1200)
                .map(|k| pool[(k * 7 + k / 13) % pool.len()])
                .collect()
        }),
    ];
    (base, 0u32..3).prop_map(|(mut p, shell)| {
        if shell == 1 {
            // Pushed onto a sphere-like shell (rounded): most points near the hull.
            for v in &mut p {
                let l = dot(*v, *v).sqrt();
                if l > 0.0 {
                    *v = v.map(|x| (x / l) as f32 as f64);
                }
            }
        }
        p
    })
}

/// Hand-made sets for the prefilter: cospherical, lattice, copies in every order, flat,
/// collinear, tiny and huge coordinates, all above its size threshold.
fn prefilter_sets() -> Vec<Vec<[f64; 3]>> {
    let mut s = 29u64;
    let mut sets = Vec::new();
    sets.push(sphere_points(2500, 31));
    // Exact lattice spheres (x² + y² + z² = r²), repeated, reversed.
    let mut lat = Vec::new();
    for r2 in [25i32, 50, 81, 169, 289] {
        for x in -17i32..=17 {
            for y in -17i32..=17 {
                for z in -17i32..=17 {
                    if x * x + y * y + z * z == r2 {
                        lat.push([x as f64, y as f64, z as f64]);
                    }
                }
            }
        }
    }
    let mut lat2 = lat.clone();
    lat2.reverse();
    lat2.extend_from_slice(&lat);
    lat2.extend_from_slice(&lat);
    sets.push(lat2);
    // The integer grid [0, 12]³ (most points on faces, edges and inside).
    let mut g = Vec::new();
    for x in 0..13 {
        for y in 0..13 {
            for z in 0..13 {
                g.push([x as f64, y as f64, z as f64]);
            }
        }
    }
    sets.push(g.iter().rev().copied().collect());
    // Random points and the cube's corners, each corner copied late and early.
    let mut c: Vec<[f64; 3]> = (0..2000)
        .map(|_| [lcg(&mut s), lcg(&mut s), lcg(&mut s)].map(|x| (x * 64.0).floor() / 64.0))
        .collect();
    for k in 0..8 {
        let v = [k & 1, (k >> 1) & 1, (k >> 2) & 1].map(|b| b as f64);
        c.push(v);
        c.insert(3 * k + 1, v);
    }
    sets.push(c);
    // Flat (a tilted plane) and collinear.
    sets.push(
        (0..1500)
            .map(|_| {
                let (a, b) = ((lcg(&mut s) * 64.0).floor(), (lcg(&mut s) * 64.0).floor());
                [a, b, a - 2.0 * b]
            })
            .collect(),
    );
    sets.push(
        (0..1500)
            .map(|k| [k as f64, 2.0 * k as f64, -(k as f64)])
            .collect(),
    );
    // A thin slab and tiny and huge scales.
    for scale in [1.0, 1e-20, 1e20] {
        sets.push(
            (0..2000)
                .map(|_| {
                    let v = [lcg(&mut s), lcg(&mut s), 1.0 + 1e-6 * lcg(&mut s)];
                    v.map(|x| (x * scale) as f32 as f64)
                })
                .collect(),
        );
    }
    sets
}

/// Deterministic pseudo-random numbers for the hand-made sets.
fn lcg(seed: &mut u64) -> f64 {
    *seed = seed
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    ((*seed >> 11) as f64) / (1u64 << 53) as f64
}

fn sphere_points(n: usize, seed: u64) -> Vec<[f64; 3]> {
    let mut s = seed;
    (0..n)
        .map(|_| loop {
            let p = [
                2.0 * lcg(&mut s) - 1.0,
                2.0 * lcg(&mut s) - 1.0,
                2.0 * lcg(&mut s) - 1.0,
            ];
            let l = dot(p, p).sqrt();
            if l > 0.1 && l <= 1.0 {
                break p.map(|x| (x / l) as f32 as f64);
            }
        })
        .collect()
}

/// Integer points with x² + y² + z² = 25 (exactly cospherical).
fn lattice_sphere() -> Vec<[f64; 3]> {
    let mut v = Vec::new();
    for x in -5i32..=5 {
        for y in -5i32..=5 {
            for z in -5i32..=5 {
                if x * x + y * y + z * z == 25 {
                    v.push([x as f64, y as f64, z as f64]);
                }
            }
        }
    }
    v
}

/// Cube corners, face centres and edge midpoints of `[-1, 1]³`, and its centre.
fn cube_with_extras() -> Vec<[f64; 3]> {
    let mut v = Vec::new();
    for x in -1i32..=1 {
        for y in -1i32..=1 {
            for z in -1i32..=1 {
                v.push([x as f64, y as f64, z as f64]);
            }
        }
    }
    v
}

const MESHES: [&str; 17] = [
    "alligator.obj",
    "beast.obj",
    "beetle.obj",
    "cheburashka.obj",
    "cow.obj",
    "fandisk.obj",
    "homer.obj",
    "horse.ply",
    "igea.ply",
    "nefertiti.obj",
    "ogre.obj",
    "rocker-arm.obj",
    "spot.obj",
    "stanford-bunny.obj",
    "suzanne.obj",
    "teapot.obj",
    "woody.obj",
];

/// The meshes' referenced points, read once for both twins.
type MeshPoints = Vec<(&'static str, Vec<[f64; 3]>)>;

fn mesh_points() -> &'static [(&'static str, Vec<[f64; 3]>)] {
    static CACHE: std::sync::OnceLock<MeshPoints> = std::sync::OnceLock::new();
    CACHE.get_or_init(|| {
        if common_mesh::mesh_dir().is_none() {
            return Vec::new();
        }
        MESHES
            .iter()
            .filter_map(|&name| {
                let mesh = common_mesh::load(name)?;
                let p = mesh
                    .referenced_points()
                    .iter()
                    .map(|v| v.map(|x| x as f64))
                    .collect();
                Some((name, p))
            })
            .collect()
    })
}

// ---------------------------------------------------------------------------------------------
// The tests, once per twin.

macro_rules! hull_tests {
    ($name:ident, $t:ident, $real:ty) => {
        mod $name {
            use super::*;
            use isect::$t::bound::hull::{quickhull, quickhull_prefiltered, quickhull_unfiltered, Hull};
            use isect::$t::bound::measure::Measure;
            use isect::$t::Vec3;
            use isect::BoundError;

            fn conv(p: &[[f64; 3]]) -> Vec<Vec3> {
                p.iter()
                    .map(|v| Vec3::new(v[0] as $real, v[1] as $real, v[2] as $real))
                    .collect()
            }

            /// The stored input values, exactly.
            fn exact(p: &[Vec3]) -> Vec<[f64; 3]> {
                p.iter().map(|v| [v.x as f64, v.y as f64, v.z as f64]).collect()
            }

            fn view(h: &Hull) -> H {
                H {
                    dim: h.dim,
                    v: exact(&h.vertices),
                    idx: h.input_index.clone(),
                    faces: h.faces.clone(),
                    planes: h
                        .planes
                        .iter()
                        .map(|p| {
                            (
                                [p.normal.x as f64, p.normal.y as f64, p.normal.z as f64],
                                p.d as f64,
                            )
                        })
                        .collect(),
                }
            }

            /// Builds, checks fully and returns the hull of `p` (as stored in this twin).
            fn hull_checked(p: &[[f64; 3]]) -> (Vec<[f64; 3]>, Hull) {
                let pts = conv(p);
                let e = exact(&pts);
                let h = quickhull(&pts).unwrap();
                check_hull(&e, &view(&h), 50_000_000);
                (e, h)
            }

            fn sorted(mut v: Vec<u32>) -> Vec<u32> {
                v.sort_unstable();
                v
            }

            proptest! {
                #![proptest_config(ProptestConfig::with_cases(96))]

                #[test]
                fn vertex_set_is_brute_force(p in small_set(9)) {
                    let (e, h) = hull_checked(&p);
                    prop_assert_eq!(sorted(h.input_index.clone()), brute_vertices(&e));
                }

                #[test]
                fn flat_sets_are_polygons(p in flat_set(12)) {
                    let (e, h) = hull_checked(&p);
                    prop_assert!(h.dim <= 2);
                    prop_assert_eq!(sorted(h.input_index.clone()), brute_vertices(&e));
                }

                #[test]
                fn line_sets_are_segments(p in line_set(10)) {
                    let (e, h) = hull_checked(&p);
                    prop_assert!(h.dim <= 1);
                    prop_assert_eq!(sorted(h.input_index.clone()), brute_vertices(&e));
                }
            }

            proptest! {
                #![proptest_config(ProptestConfig::with_cases(48))]

                #[test]
                fn grid_volume_is_exact(p in prop::collection::vec(support::gen::vec3_coarse(), 4..14)) {
                    let (e, h) = hull_checked(&p);
                    let verts = brute_vertices(&e);
                    prop_assert_eq!(sorted(h.input_index.clone()), verts.clone());
                    if h.dim == 3 {
                        let want = brute_volume6_times64(&e, &verts);
                        prop_assert_eq!(faces_volume6_times64(&view(&h)), want);
                        let v = want as f64 / 384.0;
                        prop_assert!((h.volume() as f64 - v).abs() <= 4.0 * <$real>::EPSILON as f64 * v.abs());
                    } else {
                        prop_assert_eq!(h.volume(), 0.0);
                    }
                }

                #[test]
                fn medium_sets_are_exact_hulls(p in medium_set()) {
                    hull_checked(&p);
                }
            }

            /// The prefilter changes nothing: the same hull, bit for bit, as plain Quickhull
            /// (and a fully checked one).
            fn same_as_unfiltered(p: &[[f64; 3]]) -> Hull {
                let pts = conv(p);
                let a = quickhull_prefiltered(&pts).unwrap();
                let b = quickhull_unfiltered(&pts).unwrap();
                assert_eq!(a, b);
                assert_eq!(a, quickhull(&pts).unwrap());
                a
            }

            proptest! {
                #![proptest_config(ProptestConfig::with_cases(12))]

                #[test]
                fn prefilter_is_invisible(p in large_set()) {
                    let (e, h) = hull_checked(&p);
                    prop_assert_eq!(same_as_unfiltered(&p), h);
                    let _ = e;
                }
            }

            #[test]
            fn prefilter_special_sets() {
                for set in prefilter_sets() {
                    let h = same_as_unfiltered(&set);
                    check_hull(&exact(&conv(&set)), &view(&h), 20_000_000);
                }
                // Powers of two: the same answer at every scale.
                let mut s = 23u64;
                let p: Vec<[f64; 3]> = (0..3000)
                    .map(|_| [lcg(&mut s), lcg(&mut s), lcg(&mut s)].map(|x| (2.0 * x - 1.0) as f32 as f64))
                    .collect();
                let unit = same_as_unfiltered(&p);
                for k in [-100, -60, 60, 100] {
                    let f = 2f64.powi(k);
                    let q: Vec<[f64; 3]> = p.iter().map(|v| v.map(|x| x * f)).collect();
                    let h = same_as_unfiltered(&q);
                    assert_eq!(h.input_index, unit.input_index);
                    assert_eq!(h.faces, unit.faces);
                }
            }

            #[test]
            fn errors() {
                assert_eq!(quickhull(&[]), Err(BoundError::Empty));
                let mut p = conv(&[[0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);
                p.push(Vec3::new(0.0, <$real>::NAN, 0.0));
                p.push(Vec3::new(<$real>::INFINITY, 0.0, 0.0));
                assert_eq!(quickhull(&p), Err(BoundError::NonFinite { index: 4 }));
                p[1].z = <$real>::NEG_INFINITY;
                assert_eq!(quickhull(&p), Err(BoundError::NonFinite { index: 1 }));
            }

            #[test]
            fn largest_finite_values() {
                // Corners of the largest finite cube, and the subnormal scale: a checked hull
                // or a typed Overflow, never a panic.
                let (m, t) = (<$real>::MAX as f64, <$real>::from_bits(1) as f64);
                for (scale, extra) in [(m, 0.0), (m, 0.5 * m), (t, 0.0), (t * 4.0, t)] {
                    let mut p: Vec<[f64; 3]> = (0..8)
                        .map(|k| [k & 1, (k >> 1) & 1, (k >> 2) & 1].map(|b| if b == 1 { scale } else { -scale }))
                        .collect();
                    p.push([extra, 0.0, extra]);
                    let pts = conv(&p);
                    match quickhull(&pts) {
                        Ok(h) => check_hull(&exact(&pts), &view(&h), usize::MAX),
                        Err(e) => assert!(matches!(e, BoundError::Overflow { .. }), "{e:?}"),
                    }
                }
            }

            #[test]
            fn single_and_duplicates() {
                let (_, h) = hull_checked(&[[1.5, -2.0, 3.0]]);
                assert_eq!((h.dim, h.input_index.clone()), (0, vec![0]));
                let (_, h) = hull_checked(&[[1.0, 2.0, 3.0]; 7]);
                assert_eq!((h.dim, h.input_index.clone()), (0, vec![0]));
                // A tetrahedron, every corner repeated, later copies first.
                let t = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
                let mut p = Vec::new();
                for r in 0..5 {
                    for k in 0..4 {
                        p.push(t[(k + r) % 4]);
                    }
                }
                p.push([0.2, 0.2, 0.2]);
                let (_, h) = hull_checked(&p);
                assert_eq!(h.dim, 3);
                assert_eq!(sorted(h.input_index.clone()), vec![0, 1, 2, 3]);
                assert_eq!(h.faces.len(), 4);
                // Signed zeros are one point.
                let (_, h) = hull_checked(&[[0.0, 0.0, 0.0], [-0.0, 0.0, -0.0]]);
                assert_eq!((h.dim, h.input_index.clone()), (0, vec![0]));
            }

            #[test]
            fn collinear_and_flat() {
                let p: Vec<[f64; 3]> = (0..20).map(|k| [k as f64 * 0.5 - 3.0, 1.0, 2.0 - k as f64]).collect();
                let (_, h) = hull_checked(&p);
                assert_eq!((h.dim, h.input_index.clone()), (1, vec![0, 19]));
                let want = 0.5 * (9.5f64 * 9.5 + 19.0 * 19.0).sqrt();
                assert!((h.mean_width() as f64 - want).abs() < 1e-5 * want);
                // A square with points on its edges and inside, tilted.
                let mut p = Vec::new();
                for i in 0..=4 {
                    for j in 0..=4 {
                        let (s, t) = (i as f64 * 0.25, j as f64 * 0.25);
                        p.push([s, t, s + t]);
                    }
                }
                let (_, h) = hull_checked(&p);
                assert_eq!(h.dim, 2);
                assert_eq!(sorted(h.input_index.clone()), vec![0, 4, 20, 24]);
                assert_eq!(h.volume(), 0.0);
                // Area: both sides of a parallelogram |(1,0,1) × (0,1,1)| = √3.
                assert!((h.area() as f64 - 2.0 * 3f64.sqrt()).abs() < 1e-5);
                assert!(h.to_polyhedron().is_none());
            }

            /// Points exactly on the facets of the cube `[-h, h]^3`, `h = 1 + 2^-20` (and just
            /// inside them), whose coordinates span exponents from 2^-10 to 2^-62: the exact
            /// tests of points against coplanar faces take the per-face integer record where
            /// the bits fit (exponents down to 2^-20) and fall back otherwise; either way only
            /// the corners are vertices.
            #[test]
            fn facet_points_of_mixed_exponents() {
                let h0 = 1.0 + (2.0f64).powi(-20);
                let mut p = Vec::new();
                for c in 0..8 {
                    p.push([0, 1, 2].map(|k| if c >> k & 1 == 1 { h0 } else { -h0 }));
                }
                let mut s = 77u64;
                let coord = |s: &mut u64| {
                    let m = 1 + 2 * ((lcg(s) * 511.0) as i64);
                    // Skewed to small exponents, where the integer record applies.
                    let u = lcg(s);
                    let e = 10 + (u * u * 52.0) as i32;
                    let x = m as f64 * (2.0f64).powi(-e);
                    if lcg(s) < 0.5 { -x } else { x }
                };
                for i in 0..3000 {
                    let k = i % 3;
                    let side = if (i / 3) % 2 == 0 { 1.0 } else { -1.0 };
                    let mut q = [coord(&mut s), coord(&mut s), coord(&mut s)];
                    // On the facet, or inside it by 2^-20, 2^-40 or 2^-52 (rounded to the twin).
                    let inset = [0.0, 0.0, (2.0f64).powi(-20), (2.0f64).powi(-40), (2.0f64).powi(-52)];
                    q[k] = side * (h0 - inset[(i / 6) % 5]);
                    p.push(q);
                }
                let (_, h) = hull_checked(&p);
                assert_eq!(h.dim, 3);
                assert_eq!(sorted(h.input_index.clone()), (0..8).collect::<Vec<u32>>());
                assert_eq!(h.faces.len(), 12);
                let pts = conv(&p);
                assert_eq!(quickhull_unfiltered(&pts).unwrap(), h);
                assert_eq!(quickhull_prefiltered(&pts).unwrap(), h);
            }

            #[test]
            fn cube_extras_are_not_vertices() {
                let p = cube_with_extras();
                let (_, h) = hull_checked(&p);
                assert_eq!(h.dim, 3);
                let mut corners: Vec<u32> = (0..27u32)
                    .filter(|&i| p[i as usize].iter().all(|x| x.abs() == 1.0))
                    .collect();
                corners.sort_unstable();
                assert_eq!(sorted(h.input_index.clone()), corners);
                assert_eq!(h.faces.len(), 12);
                assert_eq!(h.volume(), 8.0);
                assert_eq!(h.area(), 24.0);
                assert!((h.mean_width() as f64 - 3.0).abs() < 1e-6);
                let poly = h.to_polyhedron().unwrap();
                assert_eq!((poly.planes.len(), poly.vertices.len(), poly.edges.len()), (6, 8, 12));
                for pl in &poly.planes {
                    assert!(pl.normal.x.abs().max(pl.normal.y.abs()).max(pl.normal.z.abs()) == 1.0);
                }
            }

            #[test]
            fn dense_grids() {
                // Every integer point of [0, 5]³: only the 8 corners are vertices.
                let mut p = Vec::new();
                for x in 0..6 {
                    for y in 0..6 {
                        for z in 0..6 {
                            p.push([x as f64, y as f64, z as f64]);
                        }
                    }
                }
                let (_, h) = hull_checked(&p);
                assert_eq!(h.input_index.len(), 8);
                assert_eq!(h.volume(), 125.0);
                // Only the cube's surface, reversed order, with duplicates.
                let mut q: Vec<[f64; 3]> = p
                    .iter()
                    .rev()
                    .filter(|v| v.iter().any(|&c| c == 0.0 || c == 5.0))
                    .copied()
                    .collect();
                q.extend_from_slice(&q.clone());
                let (_, h) = hull_checked(&q);
                assert_eq!(h.input_index.len(), 8);
                // An octahedron's faces densely sampled (many points on faces and edges).
                let mut o = Vec::new();
                for i in -6i32..=6 {
                    for j in -6i32..=6 {
                        let k = 6 - i.abs() - j.abs();
                        if k >= 0 {
                            o.push([i as f64, j as f64, k as f64]);
                            o.push([i as f64, j as f64, -k as f64]);
                        }
                    }
                }
                let (_, h) = hull_checked(&o);
                assert_eq!(h.input_index.len(), 6);
                assert_eq!(h.faces.len(), 8);
            }

            #[test]
            fn cospherical() {
                let (_, h) = hull_checked(&lattice_sphere());
                assert_eq!(h.dim, 3);
                let poly = h.to_polyhedron().unwrap();
                assert_eq!(poly.vertices.len() as i64 - poly.edges.len() as i64 + poly.planes.len() as i64, 2);
                let p = sphere_points(3000, 7);
                let (_, h) = hull_checked(&p);
                // Inscribed in the unit sphere: a little less than the ball's measures.
                let pi = std::f64::consts::PI;
                let (v, a, w) = (h.volume() as f64, h.area() as f64, h.mean_width() as f64);
                assert!(v < 4.0 * pi / 3.0 && v > 0.99 * 4.0 * pi / 3.0, "volume {v}");
                assert!(a < 4.0 * pi && a > 0.99 * 4.0 * pi, "area {a}");
                assert!(w < 2.0 && w > 0.99 * 2.0, "mean width {w}");
                let poly = h.to_polyhedron().unwrap();
                assert_eq!(poly.vertices.len() as i64 - poly.edges.len() as i64 + poly.planes.len() as i64, 2);
            }

            #[test]
            fn nearly_coplanar() {
                // A plane's points lifted by a few ulps, and large in-plane spread.
                let mut s = 3u64;
                let mut p = Vec::new();
                for k in 0..400 {
                    let (x, y) = (lcg(&mut s) * 1000.0, lcg(&mut s) * 1000.0);
                    let z = match k % 4 {
                        0 => 0.0,
                        1 => 1e-30,
                        2 => -1e-30,
                        _ => (x * 1e-9) as f32 as f64,
                    };
                    p.push([x as f32 as f64, y as f32 as f64, z]);
                }
                hull_checked(&p);
                // A slab of points whose z takes ulp-sized steps around 1.
                let p: Vec<[f64; 3]> = (0..300)
                    .map(|k| {
                        let z = 1.0 + ((k % 5) as f64 - 2.0) * <$real>::EPSILON as f64;
                        [lcg(&mut s) as f32 as f64, lcg(&mut s) as f32 as f64, z]
                    })
                    .collect();
                hull_checked(&p);
            }

            #[test]
            fn tiny_and_huge_scales() {
                for scale in [1e-20, 1e20, 1e-30, 1e30] {
                    let mut s = 11u64;
                    let p: Vec<[f64; 3]> = (0..300)
                        .map(|_| [lcg(&mut s), lcg(&mut s), lcg(&mut s)].map(|x| ((2.0 * x - 1.0) * scale) as f32 as f64))
                        .collect();
                    let (_, h) = hull_checked(&p);
                    assert_eq!(h.dim, 3);
                    let c = cube_with_extras();
                    let c: Vec<[f64; 3]> = c.iter().map(|v| v.map(|x| x * scale as f32 as f64)).collect();
                    let (_, h) = hull_checked(&c);
                    assert_eq!(h.input_index.len(), 8);
                }
                // Scaling by a power of two is exact, and orientation signs do not change
                // under it: the same vertices and faces at every scale.
                let mut s = 13u64;
                let p: Vec<[f64; 3]> = (0..400)
                    .map(|_| [lcg(&mut s), lcg(&mut s), lcg(&mut s)].map(|x| (2.0 * x - 1.0) as f32 as f64))
                    .collect();
                let (_, unit) = hull_checked(&p);
                for k in [-90, -66, 66, 90] {
                    let f = 2f64.powi(k);
                    let q: Vec<[f64; 3]> = p.iter().map(|v| v.map(|x| x * f)).collect();
                    let (_, h) = hull_checked(&q);
                    assert_eq!(h.input_index, unit.input_index);
                    assert_eq!(h.faces, unit.faces);
                }
            }

            #[test]
            fn measures_of_simple_bodies() {
                let cube: Vec<[f64; 3]> = (0..8)
                    .map(|k| [(k & 1) as f64, ((k >> 1) & 1) as f64, ((k >> 2) & 1) as f64])
                    .collect();
                let (_, h) = hull_checked(&cube);
                assert_eq!((h.volume(), h.area()), (1.0, 6.0));
                assert!((h.mean_width() as f64 - 1.5).abs() < 1e-6);
                let (_, h) = hull_checked(&[[0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [1.0, 1.0, 0.0]]);
                assert_eq!((h.dim, h.volume(), h.area()), (2, 0.0, 2.0));
                assert!((h.mean_width() as f64 - 1.0).abs() < 1e-6);
                let (_, h) = hull_checked(&[[0.0; 3], [2.0, 0.0, 0.0], [1.0, 0.0, 0.0]]);
                assert_eq!((h.dim, h.volume(), h.area(), h.mean_width()), (1, 0.0, 0.0, 1.0));
                let (_, h) = hull_checked(&[[3.0; 3]]);
                assert_eq!((h.volume(), h.area(), h.mean_width()), (0.0, 0.0, 0.0));
            }

            #[test]
            fn polyhedron_planes_contain_points() {
                let mut s = 5u64;
                let p: Vec<[f64; 3]> = (0..500)
                    .map(|_| [lcg(&mut s), lcg(&mut s), lcg(&mut s)].map(|x| ((x * 8.0).floor() / 4.0)))
                    .collect();
                let (e, h) = hull_checked(&p);
                let poly = h.to_polyhedron().unwrap();
                assert_eq!(poly.vertices.len() as i64 - poly.edges.len() as i64 + poly.planes.len() as i64, 2);
                for pl in &poly.planes {
                    let n = [pl.normal.x as f64, pl.normal.y as f64, pl.normal.z as f64];
                    for q in &e {
                        assert!(plane_sign(n, pl.d as f64, *q) <= 0);
                    }
                }
            }

            #[test]
            fn meshes() {
                for (name, p) in mesh_points() {
                    let name = *name;
                    let pts = conv(p);
                    let h = quickhull(&pts).unwrap();
                    assert_eq!(h, quickhull_unfiltered(&pts).unwrap(), "{name}");
                    assert_eq!(h, quickhull_prefiltered(&pts).unwrap(), "{name}");
                    let e = exact(&pts);
                    check_hull(&e, &view(&h), 8_000_000);
                    let flat = name == "alligator.obj" || name == "woody.obj";
                    assert_eq!(h.dim, if flat { 2 } else { 3 }, "{name}");
                    if h.dim == 3 {
                        let poly = h.to_polyhedron().unwrap();
                        assert_eq!(
                            poly.vertices.len() as i64 - poly.edges.len() as i64 + poly.planes.len() as i64,
                            2,
                            "{name}"
                        );
                    }
                    println!(
                        "{name}: {} points, dim {}, {} vertices, {} faces",
                        e.len(),
                        h.dim,
                        h.vertices.len(),
                        h.faces.len()
                    );
                }
            }
        }
    };
}

hull_tests!(twin_f32, f32, f32);
hull_tests!(twin_f64, f64, f64);

/// Exact rational mode of the f64 twin: magnitudes 1e-300 to 1e300 in one set.
#[test]
fn f64_extreme_magnitudes() {
    use isect::f64::bound::hull::quickhull;
    use isect::f64::Vec3;
    let base = [
        [0.0, 0.0, 0.0],
        [1e300, 0.0, 0.0],
        [0.0, 1e300, 0.0],
        [0.0, 0.0, 1e300],
        [1e-300, 1e-300, 1e-300],
        [-1e-300, 0.0, 0.0],
        [5e299, 5e299, 0.0],
        [1e300, 1e-300, 0.0],
        [1e300, 0.0, 0.0],
    ];
    let pts: Vec<Vec3> = base.iter().map(|v| Vec3::new(v[0], v[1], v[2])).collect();
    let h = quickhull(&pts).unwrap();
    let hv = H {
        dim: h.dim,
        v: h.vertices.iter().map(|v| [v.x, v.y, v.z]).collect(),
        idx: h.input_index.clone(),
        faces: h.faces.clone(),
        planes: h
            .planes
            .iter()
            .map(|p| ([p.normal.x, p.normal.y, p.normal.z], p.d))
            .collect(),
    };
    check_hull(&base, &hv, usize::MAX);
    let mut got = h.input_index.clone();
    got.sort_unstable();
    assert_eq!(got, brute_vertices(&base));
}

/// Both twins decide exactly on the same values, so on f32-representable input they build the
/// same hull (vertices, faces, dimension); only the planes' precision differs.
#[test]
fn twins_agree() {
    use isect::f32::bound::hull::quickhull as q32;
    use isect::f64::bound::hull::quickhull as q64;
    let mut s = 17u64;
    let sets: Vec<Vec<[f64; 3]>> = vec![
        (0..2000)
            .map(|_| [lcg(&mut s), lcg(&mut s), lcg(&mut s)].map(|x| x as f32 as f64))
            .collect(),
        sphere_points(1000, 3),
        cube_with_extras(),
        lattice_sphere(),
        (0..200)
            .map(|_| [lcg(&mut s), lcg(&mut s), 0.0].map(|x| (x * 8.0).floor() / 4.0))
            .collect(),
    ];
    for p in &sets {
        let a: Vec<glam::Vec3A> = p
            .iter()
            .map(|v| glam::Vec3A::new(v[0] as f32, v[1] as f32, v[2] as f32))
            .collect();
        let b: Vec<glam::DVec3> = p
            .iter()
            .map(|v| glam::DVec3::new(v[0], v[1], v[2]))
            .collect();
        let (ha, hb) = (q32(&a).unwrap(), q64(&b).unwrap());
        assert_eq!(ha.dim, hb.dim);
        assert_eq!(ha.input_index, hb.input_index);
        assert_eq!(ha.faces, hb.faces);
    }
}

/// A flat set in the f64 twin's rational mode: the polygon and its plane.
#[test]
fn f64_extreme_magnitudes_flat() {
    use isect::f64::bound::hull::quickhull;
    use isect::f64::Vec3;
    let base = [
        [0.0, 0.0, 1e-300],
        [1e300, 0.0, 1e-300],
        [0.0, 1e300, 1e-300],
        [1e-300, 1e-300, 1e-300],
        [5e299, 5e299, 1e-300],
        [1e300, 1e300, 1e-300],
        [2e-300, 0.0, 1e-300],
    ];
    let pts: Vec<Vec3> = base.iter().map(|v| Vec3::new(v[0], v[1], v[2])).collect();
    let h = quickhull(&pts).unwrap();
    assert_eq!(h.dim, 2);
    let hv = H {
        dim: h.dim,
        v: h.vertices.iter().map(|v| [v.x, v.y, v.z]).collect(),
        idx: h.input_index.clone(),
        faces: h.faces.clone(),
        planes: h
            .planes
            .iter()
            .map(|p| ([p.normal.x, p.normal.y, p.normal.z], p.d))
            .collect(),
    };
    check_hull(&base, &hv, usize::MAX);
    let mut got = h.input_index.clone();
    got.sort_unstable();
    assert_eq!(got, brute_vertices(&base));
    assert_eq!(h.planes[0].normal, Vec3::new(0.0, 0.0, 1.0));
}
