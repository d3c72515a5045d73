//! Exact rational reference for frustum/volume classification.
//!
//! The frustum is the intersection of its six closed half-spaces `n·x + d ≤ 0`, each float
//! taken as the rational it is. A box is the closed set of its corners' hull (AABB: `[lo, hi]`;
//! OBB: the parallelepiped `c + Σ tᵢaᵢ`, `|tᵢ| ≤ hᵢ`), a sphere the closed ball.
//!
//! - `classify_*`: Outside iff the volume and the frustum are disjoint, Inside iff the volume is
//!   strictly inside every plane, else Intersecting. Boxes: disjointness by Fourier–Motzkin
//!   elimination of the twelve half-spaces (frustum and box faces) in world coordinates.
//!   Spheres: the exact squared distance from the centre to the frustum, the minimum over the
//!   feasible projections of the centre onto the flats of 0–3 planes (Gram adjugates, in
//!   integers after scaling by powers of two).
//! - `pbp_*`: the book's plane-by-plane rule, exactly (per plane, the exact minimum and maximum
//!   of `n·x + d` over the volume).

use super::q::*;
use isect::Classification;

/// Six planes `(n, d)` as exact rationals.
pub struct RPlanes {
    pub n: Vec<Q3>,
    pub d: Vec<Q>,
}

pub fn planes(p: &[([f64; 3], f64)]) -> RPlanes {
    RPlanes {
        n: p.iter().map(|x| q3(x.0)).collect(),
        d: p.iter().map(|x| q(x.1)).collect(),
    }
}

/// A box as plain floats.
#[derive(Clone, Copy, Debug)]
pub enum RBox {
    Aabb {
        lo: [f64; 3],
        hi: [f64; 3],
    },
    Obb {
        c: [f64; 3],
        a: [[f64; 3]; 3],
        h: [f64; 3],
    },
}

/// The eight corners, exactly.
pub fn box_vertices(b: &RBox) -> Vec<Q3> {
    let mut out = Vec::new();
    for k in 0..8 {
        let bit = |i: usize| k & (1 << i) != 0;
        match b {
            RBox::Aabb { lo, hi } => {
                out.push([0, 1, 2].map(|i| q(if bit(i) { hi[i] } else { lo[i] })));
            }
            RBox::Obb { c, a, h } => {
                let mut p = q3(*c);
                for i in 0..3 {
                    let s = if bit(i) { q(h[i]) } else { -q(h[i]) };
                    p = add(&p, &scale(&q3(a[i]), &s));
                }
                out.push(p);
            }
        }
    }
    out
}

/// The box's faces as half-spaces `(m, e)` meaning `m·x + e ≤ 0`.
pub fn box_halfspaces(b: &RBox) -> Vec<(Q3, Q)> {
    let mut out = Vec::new();
    match b {
        RBox::Aabb { lo, hi } => {
            for i in 0..3 {
                let mut u = zero3();
                u[i] = qi(1);
                out.push((u.clone(), -q(hi[i])));
                out.push((neg(&u), q(lo[i])));
            }
        }
        RBox::Obb { c, a, h } => {
            let a = a.map(q3);
            let c = q3(*c);
            let det = dot(&a[0], &cross(&a[1], &a[2]));
            assert!(sgn(&det) != 0, "reference needs independent OBB axes");
            let ad = abs(&det);
            for i in 0..3 {
                let m = cross(&a[(i + 1) % 3], &a[(i + 2) % 3]);
                // |m·(x − c)| ≤ h_i |det|
                let mc = dot(&m, &c);
                let lim = &q(h[i]) * &ad;
                out.push((m.clone(), -&mc - &lim));
                out.push((neg(&m), &mc - &lim));
            }
        }
    }
    out
}

/// Fourier–Motzkin: is `{x : a·x ≤ b for every (a, b)}` non-empty? `a` has `nv` entries.
pub fn fm_feasible(cons: Vec<(Vec<Q>, Q)>, nv: usize) -> bool {
    if nv == 0 {
        return cons.iter().all(|(_, b)| sgn(b) >= 0);
    }
    let k = nv - 1;
    let (mut zero, mut pos, mut negs) = (Vec::new(), Vec::new(), Vec::new());
    for (a, b) in cons {
        let s = sgn(&a[k]);
        if s == 0 {
            zero.push((a[..k].to_vec(), b));
        } else {
            let f = abs(&a[k]);
            let row: Vec<Q> = a[..k].iter().map(|x| x / &f).collect();
            let rhs = &b / &f;
            if s > 0 {
                pos.push((row, rhs));
            } else {
                negs.push((row, rhs));
            }
        }
    }
    if k == 0 {
        // x ≤ b (pos), −x ≤ b (neg): feasible iff every zero row holds and max(−b_neg) ≤ min(b_pos).
        if !zero.iter().all(|(_, b)| sgn(b) >= 0) {
            return false;
        }
        let up = pos.iter().map(|(_, b)| b.clone()).min();
        let lo = negs.iter().map(|(_, b)| -b).max();
        return match (lo, up) {
            (Some(l), Some(u)) => l <= u,
            _ => true,
        };
    }
    let mut next = zero;
    for (ap, bp) in &pos {
        for (an, bn) in &negs {
            let row: Vec<Q> = ap.iter().zip(an).map(|(x, y)| x + y).collect();
            next.push((row, bp + bn));
        }
    }
    next.sort();
    next.dedup();
    fm_feasible(next, k)
}

fn fm_row(n: &Q3, d: &Q) -> (Vec<Q>, Q) {
    // n·x + d ≤ 0  ⇔  n·x ≤ −d
    (n.to_vec(), -d)
}

/// Per plane, the exact (min, max) of `n·x + d` over the box.
pub fn box_ranges(p: &RPlanes, b: &RBox) -> Vec<(Q, Q)> {
    let v = box_vertices(b);
    (0..6)
        .map(|k| {
            let vals: Vec<Q> = v.iter().map(|x| dot(&p.n[k], x) + &p.d[k]).collect();
            (
                vals.iter().min().unwrap().clone(),
                vals.iter().max().unwrap().clone(),
            )
        })
        .collect()
}

pub fn box_disjoint(p: &RPlanes, b: &RBox) -> bool {
    let mut cons: Vec<(Vec<Q>, Q)> = (0..6).map(|k| fm_row(&p.n[k], &p.d[k])).collect();
    for (m, e) in box_halfspaces(b) {
        cons.push(fm_row(&m, &e));
    }
    !fm_feasible(cons, 3)
}

/// Exact classification of a box.
pub fn classify_box(p: &RPlanes, b: &RBox) -> Classification {
    let r = box_ranges(p, b);
    if r.iter().all(|(_, mx)| sgn(mx) < 0) {
        return Classification::Inside;
    }
    if box_disjoint(p, b) {
        Classification::Outside
    } else {
        Classification::Intersecting
    }
}

/// The book's plane-by-plane rule, exactly.
pub fn pbp_box(p: &RPlanes, b: &RBox) -> Classification {
    let r = box_ranges(p, b);
    if r.iter().any(|(mn, _)| sgn(mn) > 0) {
        Classification::Outside
    } else if r.iter().all(|(_, mx)| sgn(mx) < 0) {
        Classification::Inside
    } else {
        Classification::Intersecting
    }
}

// ---- spheres, in scaled integers ------------------------------------------------------------
//
// Every float is a dyadic rational, so scaling the normals by 2^a, the centre and radius by 2^b
// and the offsets by 2^(a+b) turns the problem into integers without changing any sign (the
// frustum in the centre's units is scaled by 2^b, the normals' lengths by 2^a). The projection
// onto the flat of planes S uses the Gram matrix G of their normals: with g = det G > 0 and
// A = adj G, the multipliers are ν = A·F_S / g, so `g·p = g·c − Σ (A·F_S)_k n_k` is integral.

use num_bigint::BigInt;

type Z = BigInt;
type Z3 = [Z; 3];

fn zdot(a: &Z3, b: &Z3) -> Z {
    &a[0] * &b[0] + &a[1] * &b[1] + &a[2] * &b[2]
}

fn den_bits(x: f64) -> u64 {
    q(x).denom().bits().saturating_sub(1)
}

fn to_z(x: f64, shift: u64) -> Z {
    let v = q(x) * Q::from_integer(BigInt::from(1) << shift);
    assert!(v.is_integer());
    v.to_integer()
}

struct ZProblem {
    n: Vec<Z3>,
    d: Vec<Z>,
    c: Z3,
    r: Z,
}

fn zproblem(p: &RPlanesF, c: [f64; 3], r: f64) -> ZProblem {
    let a =
        p.n.iter()
            .flatten()
            .map(|&x| den_bits(x))
            .max()
            .unwrap_or(0);
    let mut b = c
        .iter()
        .map(|&x| den_bits(x))
        .max()
        .unwrap_or(0)
        .max(den_bits(r));
    let dd = p.d.iter().map(|&x| den_bits(x)).max().unwrap_or(0);
    b = b.max(dd.saturating_sub(a));
    ZProblem {
        n: p.n.iter().map(|v| v.map(|x| to_z(x, a))).collect(),
        d: p.d.iter().map(|&x| to_z(x, a + b)).collect(),
        c: c.map(|x| to_z(x, b)),
        r: to_z(r, b),
    }
}

/// Determinant and adjugate of a k×k integer matrix, k ≤ 3.
fn det_adj(g: &[Vec<Z>]) -> (Z, Vec<Vec<Z>>) {
    let k = g.len();
    match k {
        0 => (Z::from(1), vec![]),
        1 => (g[0][0].clone(), vec![vec![Z::from(1)]]),
        2 => (
            &g[0][0] * &g[1][1] - &g[0][1] * &g[1][0],
            vec![
                vec![g[1][1].clone(), -g[0][1].clone()],
                vec![-g[1][0].clone(), g[0][0].clone()],
            ],
        ),
        _ => {
            let m = |r: usize, c: usize| -> Z {
                // cofactor of (r, c)
                let rows: Vec<usize> = (0..3).filter(|&x| x != r).collect();
                let cols: Vec<usize> = (0..3).filter(|&x| x != c).collect();
                let minor = &g[rows[0]][cols[0]] * &g[rows[1]][cols[1]]
                    - &g[rows[0]][cols[1]] * &g[rows[1]][cols[0]];
                if (r + c).is_multiple_of(2) {
                    minor
                } else {
                    -minor
                }
            };
            let det = &g[0][0] * m(0, 0) + &g[0][1] * m(0, 1) + &g[0][2] * m(0, 2);
            // adj = transpose of the cofactor matrix
            let adj = (0..3).map(|i| (0..3).map(|j| m(j, i)).collect()).collect();
            (det, adj)
        }
    }
}

/// Planes as plain floats (the sphere reference scales them itself).
pub struct RPlanesF {
    pub n: Vec<[f64; 3]>,
    pub d: Vec<f64>,
}

pub fn planes_f(p: &[([f64; 3], f64)]) -> RPlanesF {
    RPlanesF {
        n: p.iter().map(|x| x.0).collect(),
        d: p.iter().map(|x| x.1).collect(),
    }
}

/// The exact squared distance from `c` to the frustum, in the scaled units, as a rational
/// compared against `r²` by the caller; `None` when the frustum is empty. Also returns `r²`.
fn zdist2(z: &ZProblem) -> (Option<Q>, Q) {
    let f: Vec<Z> = (0..6).map(|k| zdot(&z.n[k], &z.c) + &z.d[k]).collect();
    let mut best: Option<Q> = None;
    for s in subsets() {
        let g: Vec<Vec<Z>> = s
            .iter()
            .map(|&i| s.iter().map(|&j| zdot(&z.n[i], &z.n[j])).collect())
            .collect();
        let (det, adj) = det_adj(&g);
        if det == Z::from(0) {
            continue;
        }
        // ν·det = adj · F_S
        let nu: Vec<Z> = (0..s.len())
            .map(|i| (0..s.len()).map(|j| &adj[i][j] * &f[s[j]]).sum())
            .collect();
        let mut gp: Z3 = z.c.clone().map(|x| x * &det);
        for (m, &i) in s.iter().enumerate() {
            for (g, n) in gp.iter_mut().zip(&z.n[i]) {
                *g -= &nu[m] * n;
            }
        }
        // det > 0 (Gram of independent vectors), so signs survive the scaling.
        let feasible = (0..6).all(|k| zdot(&z.n[k], &gp) + &z.d[k] * &det <= Z::from(0));
        if feasible {
            let off: Z3 = [0, 1, 2].map(|t| &gp[t] - &z.c[t] * &det);
            let d2 = Q::new(zdot(&off, &off), &det * &det);
            best = Some(match best {
                Some(b) if b <= d2 => b,
                _ => d2,
            });
        }
    }
    (best, Q::from_integer(&z.r * &z.r))
}

fn subsets() -> Vec<Vec<usize>> {
    let mut out = vec![vec![]];
    for a in 0..6 {
        out.push(vec![a]);
        for b in a + 1..6 {
            out.push(vec![a, b]);
            for c in b + 1..6 {
                out.push(vec![a, b, c]);
            }
        }
    }
    out
}

/// Is the ball at distance ≤ r from the frustum (closed)? `None` distance = empty frustum.
pub fn ball_meets(p: &RPlanesF, c: [f64; 3], r: f64) -> bool {
    let z = zproblem(p, c, r);
    match zdist2(&z) {
        (Some(d2), r2) => d2 <= r2,
        (None, _) => false,
    }
}

/// The exact distance from `c` to the frustum, as `f64` (for bound checks); `None` if empty.
pub fn distance(p: &RPlanesF, c: [f64; 3]) -> Option<f64> {
    let z = zproblem(p, c, 0.0);
    let scale = to_f64(&Q::from_integer(BigInt::from(1) << (den_b(p, c))));
    zdist2(&z).0.map(|d2| to_f64(&d2).sqrt() / scale)
}

fn den_b(p: &RPlanesF, c: [f64; 3]) -> u64 {
    let a =
        p.n.iter()
            .flatten()
            .map(|&x| den_bits(x))
            .max()
            .unwrap_or(0);
    let b = c.iter().map(|&x| den_bits(x)).max().unwrap_or(0);
    let dd = p.d.iter().map(|&x| den_bits(x)).max().unwrap_or(0);
    b.max(dd.saturating_sub(a))
}

fn strictly_inside_plane(p: &RPlanes, k: usize, c: &Q3, r2: &Q) -> bool {
    let f = dot(&p.n[k], c) + &p.d[k];
    sgn(&f) < 0 && &f * &f > r2 * &dot(&p.n[k], &p.n[k])
}

/// Exact classification of a ball (planes as floats; see `ball_meets`).
pub fn classify_sphere(pf: &RPlanesF, c: [f64; 3], r: f64) -> Classification {
    let p = planes(
        &pf.n
            .iter()
            .cloned()
            .zip(pf.d.iter().cloned())
            .collect::<Vec<_>>(),
    );
    let r2 = &q(r) * &q(r);
    let cq = q3(c);
    if (0..6).all(|k| strictly_inside_plane(&p, k, &cq, &r2)) {
        return Classification::Inside;
    }
    if ball_meets(pf, c, r) {
        Classification::Intersecting
    } else {
        Classification::Outside
    }
}

/// The book's plane-by-plane rule for a ball, exactly (extent `r·|n|`).
pub fn pbp_sphere(p: &RPlanes, c: [f64; 3], r: f64) -> Classification {
    let r2 = &q(r) * &q(r);
    let cq = q3(c);
    let out = (0..6).any(|k| {
        let f = dot(&p.n[k], &cq) + &p.d[k];
        sgn(&f) > 0 && &f * &f > &r2 * &dot(&p.n[k], &p.n[k])
    });
    if out {
        Classification::Outside
    } else if (0..6).all(|k| strictly_inside_plane(p, k, &cq, &r2)) {
        Classification::Inside
    } else {
        Classification::Intersecting
    }
}

/// Per plane, the exact signed value `n·c + d` (for bound checks).
pub fn center_values(p: &RPlanes, c: [f64; 3]) -> Vec<Q> {
    let c = q3(c);
    (0..6).map(|k| dot(&p.n[k], &c) + &p.d[k]).collect()
}

/// Is `x` in the closed frustum?
pub fn point_in(p: &RPlanes, x: [f64; 3]) -> bool {
    let x = q3(x);
    (0..6).all(|k| sgn(&(dot(&p.n[k], &x) + &p.d[k])) <= 0)
}
