//! Plain references for the bounding-volume tests (RTR4 §22.3–22.4), written from the
//! definitions and sharing no code with the library:
//! - containment of points in spheres, boxes and k-DOPs, in exact rationals;
//! - the exact minimum enclosing sphere of a small set, by brute force over every support
//!   set of at most four points (circumcentre in the affine hull, solved in rationals);
//! - the book's simple spheres and Ritter's, written out literally;
//! - corners of an intersection of half-spaces by enumerating plane triples, the 2D convex
//!   hull (monotone chain) and projected areas/widths for the Monte Carlo checks.
#![allow(dead_code)]
#![allow(clippy::needless_range_loop)]

use crate::support::q::*;
use num_traits::{Signed, Zero};

/// `|p − c|² ≤ r²` exactly (a negative `r` contains nothing).
pub fn sphere_contains(c: [f64; 3], r: f64, p: [f64; 3]) -> bool {
    if r < 0.0 {
        return false;
    }
    let d = sub(&q3(p), &q3(c));
    dot(&d, &d) <= q(r) * q(r)
}

/// Fast exact containment for large sets: an `f64` filter with a forward error bound, and
/// rationals only when the filter cannot decide.
pub fn sphere_contains_filtered(c: [f64; 3], r: f64, p: [f64; 3]) -> bool {
    let d = [p[0] - c[0], p[1] - c[1], p[2] - c[2]];
    let s = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    let rr = r * r;
    let eps = 1e-12;
    if s.is_finite() && rr.is_finite() && s > 1e-280 && rr > 1e-280 {
        if s * (1.0 + eps) < rr * (1.0 - eps) {
            return true;
        }
        if s * (1.0 - eps) > rr * (1.0 + eps) {
            return false;
        }
    }
    sphere_contains(c, r, p)
}

/// The ball `(c, r)` contains the ball `(cc, cr)` exactly: `r − cr ≥ 0` and
/// `|cc − c|² ≤ (r − cr)²`.
pub fn sphere_contains_sphere(c: [f64; 3], r: f64, cc: [f64; 3], cr: f64) -> bool {
    let slack = q(r) - q(cr.max(0.0));
    if slack.is_negative() {
        return false;
    }
    let d = sub(&q3(cc), &q3(c));
    dot(&d, &d) <= &slack * &slack
}

/// `lo ≤ n · p ≤ hi` exactly.
pub fn slab_contains(n: [f64; 3], lo: f64, hi: f64, p: [f64; 3]) -> bool {
    let s = dot(&q3(n), &q3(p));
    q(lo) <= s && s <= q(hi)
}

/// As [`slab_contains`], with an `f64` filter first (forward error bound of the 3-term sum).
pub fn slab_contains_filtered(n: [f64; 3], lo: f64, hi: f64, p: [f64; 3]) -> bool {
    let s = n[0] * p[0] + n[1] * p[1] + n[2] * p[2];
    let m = n[0].abs() * p[0].abs() + n[1].abs() * p[1].abs() + n[2].abs() * p[2].abs();
    let err = 4.0 * f64::EPSILON * m;
    if s.is_finite() && s - err >= lo && s + err <= hi {
        return true;
    }
    slab_contains(n, lo, hi, p)
}

/// The exact projection `n · p`.
pub fn proj(n: [f64; 3], p: [f64; 3]) -> Q {
    dot(&q3(n), &q3(p))
}

/// Solves `a x = b` (k × k, rationals) by Gaussian elimination; `None` when singular.
fn solve(mut a: Vec<Vec<Q>>, mut b: Vec<Q>) -> Option<Vec<Q>> {
    let k = b.len();
    for col in 0..k {
        let piv = (col..k).find(|&r| !a[r][col].is_zero())?;
        a.swap(col, piv);
        b.swap(col, piv);
        for r in 0..k {
            if r != col && !a[r][col].is_zero() {
                let f = &a[r][col] / &a[col][col];
                for c in col..k {
                    let t = &f * &a[col][c];
                    a[r][c] -= t;
                }
                let t = &f * &b[col];
                b[r] -= t;
            }
        }
    }
    Some((0..k).map(|i| &b[i] / &a[i][i]).collect())
}

/// The smallest sphere through `pts` with its centre in their affine hull (exact), or `None`
/// when they are affinely dependent.
pub fn circumsphere(pts: &[Q3]) -> Option<(Q3, Q)> {
    let q0 = pts.first()?.clone();
    let v: Vec<Q3> = pts[1..].iter().map(|p| sub(p, &q0)).collect();
    let k = v.len();
    if k == 0 {
        return Some((q0, zero()));
    }
    let a: Vec<Vec<Q>> = (0..k)
        .map(|i| (0..k).map(|j| qi(2) * dot(&v[i], &v[j])).collect())
        .collect();
    let b: Vec<Q> = (0..k).map(|i| dot(&v[i], &v[i])).collect();
    let lam = solve(a, b)?;
    let mut c = q0.clone();
    for (l, vi) in lam.iter().zip(&v) {
        c = add(&c, &scale(vi, l));
    }
    let d = sub(&c, &q0);
    let r2 = dot(&d, &d);
    Some((c, r2))
}

/// The exact minimum enclosing sphere of a small set (centre, squared radius), by trying
/// every subset of at most 4 distinct points as the support.
pub fn min_sphere_exact(points: &[[f64; 3]]) -> (Q3, Q) {
    let mut pts: Vec<Q3> = points.iter().map(|p| q3(*p)).collect();
    pts.sort();
    pts.dedup();
    let n = pts.len();
    let mut best: Option<(Q3, Q)> = None;
    let mut idx = Vec::new();
    fn rec(start: usize, idx: &mut Vec<usize>, pts: &[Q3], best: &mut Option<(Q3, Q)>) {
        if !idx.is_empty() {
            let sub_pts: Vec<Q3> = idx.iter().map(|&i| pts[i].clone()).collect();
            if let Some((c, r2)) = circumsphere(&sub_pts) {
                let better = best.as_ref().is_none_or(|b| r2 < b.1);
                if better
                    && pts.iter().all(|p| {
                        let d = sub(p, &c);
                        dot(&d, &d) <= r2
                    })
                {
                    *best = Some((c, r2));
                }
            }
        }
        if idx.len() == 4 {
            return;
        }
        for i in start..pts.len() {
            idx.push(i);
            rec(i + 1, idx, pts, best);
            idx.pop();
        }
    }
    if n == 0 {
        return (zero3(), zero());
    }
    rec(0, &mut idx, &pts, &mut best);
    best.unwrap_or((zero3(), zero()))
}

fn d2(a: [f64; 3], b: [f64; 3]) -> f64 {
    (a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)
}

/// Index of the first point with the smallest / largest coordinate `k`.
pub fn axis_extremes(points: &[[f64; 3]], k: usize) -> (usize, usize) {
    let (mut lo, mut hi) = (0, 0);
    for (i, p) in points.iter().enumerate() {
        if p[k] < points[lo][k] {
            lo = i;
        }
        if p[k] > points[hi][k] {
            hi = i;
        }
    }
    (lo, hi)
}

/// The book's AABB-centred sphere, in f64: centre and half-diagonal.
pub fn aabb_sphere(points: &[[f64; 3]]) -> ([f64; 3], f64) {
    let mut lo = points[0];
    let mut hi = points[0];
    for p in points {
        for k in 0..3 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    let c = [
        0.5 * (lo[0] + hi[0]),
        0.5 * (lo[1] + hi[1]),
        0.5 * (lo[2] + hi[2]),
    ];
    (c, 0.5 * d2(lo, hi).sqrt())
}

/// The book's two-pass sphere, in f64: AABB centre, farthest point.
pub fn two_pass_sphere(points: &[[f64; 3]]) -> ([f64; 3], f64) {
    let (c, _) = aabb_sphere(points);
    let r = points.iter().map(|p| d2(*p, c)).fold(0.0, f64::max).sqrt();
    (c, r)
}

/// Ritter's sphere as RTR4 §22.3.2 describes it, in f64.
pub fn ritter_sphere(points: &[[f64; 3]]) -> ([f64; 3], f64) {
    let mut best = (-1.0, 0, 0);
    for k in 0..3 {
        let (a, b) = axis_extremes(points, k);
        let s = d2(points[a], points[b]);
        if s > best.0 {
            best = (s, a, b);
        }
    }
    let (a, b) = (points[best.1], points[best.2]);
    let c = [
        0.5 * (a[0] + b[0]),
        0.5 * (a[1] + b[1]),
        0.5 * (a[2] + b[2]),
    ];
    grow(points, c, 0.5 * best.0.sqrt())
}

/// Ritter's growth pass.
pub fn grow(points: &[[f64; 3]], mut c: [f64; 3], mut r: f64) -> ([f64; 3], f64) {
    for p in points {
        let d = d2(*p, c).sqrt();
        if d > r {
            let nr = 0.5 * (r + d);
            for k in 0..3 {
                c[k] += (nr - r) / d * (p[k] - c[k]);
            }
            r = nr;
        }
    }
    (c, r)
}

/// EPOS-6 as Larsson describes it: the axis extremes' exact minimum sphere, then growth.
pub fn epos6_sphere(points: &[[f64; 3]]) -> ([f64; 3], f64) {
    let mut ext = Vec::new();
    for k in 0..3 {
        let (a, b) = axis_extremes(points, k);
        ext.push(points[a]);
        ext.push(points[b]);
    }
    let (c, r2) = min_sphere_exact(&ext);
    let c = [to_f64(&c[0]), to_f64(&c[1]), to_f64(&c[2])];
    grow(points, c, to_f64(&r2).sqrt())
}

/// Corners of `{x : n_i · x ≤ d_i}` by plane triples, in f64 with a relative tolerance;
/// duplicates merged.
pub fn halfspace_corners(planes: &[([f64; 3], f64)], tol: f64) -> Vec<[f64; 3]> {
    let m = planes.len();
    let mut out: Vec<[f64; 3]> = Vec::new();
    let cr = |a: [f64; 3], b: [f64; 3]| {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    };
    let dt = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    for i in 0..m {
        for j in i + 1..m {
            for k in j + 1..m {
                let (a, b, c) = (planes[i], planes[j], planes[k]);
                let bc = cr(b.0, c.0);
                let det = dt(a.0, bc);
                if det.abs() < 1e-12 {
                    continue;
                }
                let ca = cr(c.0, a.0);
                let ab = cr(a.0, b.0);
                let x: [f64; 3] =
                    std::array::from_fn(|t| (a.1 * bc[t] + b.1 * ca[t] + c.1 * ab[t]) / det);
                if planes.iter().all(|p| dt(p.0, x) <= p.1 + tol)
                    && !out.iter().any(|y| d2(*y, x).sqrt() <= tol)
                {
                    out.push(x);
                }
            }
        }
    }
    out
}

/// Area of the 2D convex hull of `pts` (Andrew's monotone chain).
pub fn hull_area_2d(pts: &mut [[f64; 2]]) -> f64 {
    pts.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    let crs = |o: [f64; 2], a: [f64; 2], b: [f64; 2]| {
        (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    };
    let mut h: Vec<[f64; 2]> = Vec::new();
    for &p in pts.iter() {
        while h.len() >= 2 && crs(h[h.len() - 2], h[h.len() - 1], p) <= 0.0 {
            h.pop();
        }
        h.push(p);
    }
    let lower = h.len() + 1;
    for &p in pts.iter().rev().skip(1) {
        while h.len() >= lower && crs(h[h.len() - 2], h[h.len() - 1], p) <= 0.0 {
            h.pop();
        }
        h.push(p);
    }
    h.pop();
    let n = h.len();
    if n < 3 {
        return 0.0;
    }
    let mut a = 0.0;
    for i in 0..n {
        let (p, r) = (h[i], h[(i + 1) % n]);
        a += p[0] * r[1] - p[1] * r[0];
    }
    0.5 * a.abs()
}

/// Area of the orthographic projection of the convex hull of `verts` along unit `u`, and
/// the extent of `verts` along `u`.
pub fn projection(verts: &[[f64; 3]], u: [f64; 3]) -> (f64, f64) {
    let a = if u[0].abs() < 0.6 {
        [1.0, 0.0, 0.0]
    } else {
        [0.0, 1.0, 0.0]
    };
    let t1 = [
        a[1] * u[2] - a[2] * u[1],
        a[2] * u[0] - a[0] * u[2],
        a[0] * u[1] - a[1] * u[0],
    ];
    let l = (t1[0] * t1[0] + t1[1] * t1[1] + t1[2] * t1[2]).sqrt();
    let t1 = [t1[0] / l, t1[1] / l, t1[2] / l];
    let t2 = [
        u[1] * t1[2] - u[2] * t1[1],
        u[2] * t1[0] - u[0] * t1[2],
        u[0] * t1[1] - u[1] * t1[0],
    ];
    let dt = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let mut pts: Vec<[f64; 2]> = verts.iter().map(|v| [dt(*v, t1), dt(*v, t2)]).collect();
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in verts {
        let s = dt(*v, u);
        lo = lo.min(s);
        hi = hi.max(s);
    }
    (hull_area_2d(&mut pts), hi - lo)
}

/// `|(p − c)·a| ≤ h` exactly, for f64 values (every f32 is one too): the containment of `p`
/// along one OBB axis `a` with centre `c` and half-extent `h`. A float filter with a proven
/// error bound decides the clear cases; the rest are decided in rationals.
pub fn obb_axis_within(p: [f64; 3], c: [f64; 3], a: [f64; 3], h: f64) -> bool {
    let tiny = |x: f64| x != 0.0 && x.abs() < 1e-280;
    let any_tiny = (0..3).any(|j| tiny(p[j]) || tiny(c[j]) || tiny(a[j])) || tiny(h);
    if !any_tiny {
        let mut t = 0.0;
        let mut mag = 0.0;
        for j in 0..3 {
            t += (p[j] - c[j]) * a[j];
            mag += (p[j].abs() + c[j].abs()) * a[j].abs();
        }
        let err = 8.0 * f64::EPSILON * mag;
        if t.is_finite() && err.is_finite() {
            if t.abs() + err <= h {
                return true;
            }
            if t.abs() - err > h {
                return false;
            }
        }
    }
    let v = dot(&sub(&q3(p), &q3(c)), &q3(a));
    abs(&v) <= q(h)
}

/// `n` points of an uneven star in the plane (for flat-set tests): `arms` spikes, every other
/// point on the outline and the rest inside, stretched 1.7× along x, scaled by `scale` and
/// moved by `offset`; drawn from [`lcg`].
#[allow(dead_code)]
pub fn star_2d(s: &mut u64, arms: usize, n: usize, scale: f64, offset: [f64; 2]) -> Vec<[f64; 2]> {
    (0..n)
        .map(|i| {
            let t = lcg(s) * std::f64::consts::TAU;
            let spike = (t * arms as f64 / 2.0).cos().abs().powi(8);
            let r = if i % 2 == 0 { 1.0 } else { lcg(s) };
            let r = r * (0.3 + 2.0 * spike) * scale;
            [r * t.cos() * 1.7 + offset[0], r * t.sin() + offset[1]]
        })
        .collect()
}

/// A deterministic pseudo-random sequence in [0, 1).
pub fn lcg(seed: &mut u64) -> f64 {
    *seed = seed
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    (*seed >> 11) as f64 / (1u64 << 53) as f64
}

/// The rotation matrix of the quaternion `q = [w, x, y, z]` (normalized here).
pub fn rot(q: [f64; 4]) -> [[f64; 3]; 3] {
    let n = q.iter().map(|x| x * x).sum::<f64>().sqrt();
    let [w, x, y, z] = q.map(|c| c / n);
    [
        [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y - w * z),
            2.0 * (x * z + w * y),
        ],
        [
            2.0 * (x * y + w * z),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z - w * x),
        ],
        [
            2.0 * (x * z - w * y),
            2.0 * (y * z + w * x),
            1.0 - 2.0 * (x * x + y * y),
        ],
    ]
}

/// A random rotation from the sequence: the quaternion of four draws centred on zero
/// (drawn again in the rare case that it is nearly zero).
pub fn random_rot(s: &mut u64) -> [[f64; 3]; 3] {
    loop {
        let q = [lcg(s) - 0.5, lcg(s) - 0.5, lcg(s) - 0.5, lcg(s) - 0.5];
        if q.iter().map(|x| x * x).sum::<f64>() > 1e-3 {
            return rot(q);
        }
    }
}

/// `r · p`.
pub fn apply(r: &[[f64; 3]; 3], p: [f64; 3]) -> [f64; 3] {
    let g = |i: usize| r[i][0] * p[0] + r[i][1] * p[1] + r[i][2] * p[2];
    [g(0), g(1), g(2)]
}
