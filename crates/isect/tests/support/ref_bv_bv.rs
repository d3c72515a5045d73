//! Exact rational reference for the bounding-volume overlap tests (RTR4 §22.13).
//!
//! Each function is the definition in rationals for the float fields as given: closed balls,
//! closed boxes, the k-DOP slab test, and the 15-axis separating axis test for OBBs with the
//! axes formed exactly from the float axes (a zero cross product is skipped). Radii and
//! half-lengths are used by magnitude, as the library documents.

use super::q::*;

/// `|c₁ − c₂|² − (|r₁| + |r₂|)²`: non-positive exactly when the closed balls overlap.
pub fn sphere_sphere_gap(c1: [f64; 3], r1: f64, c2: [f64; 3], r2: f64) -> Q {
    let d = sub(&q3(c1), &q3(c2));
    let r = abs(&q(r1)) + abs(&q(r2));
    dot(&d, &d) - &r * &r
}

/// Closed balls overlap.
pub fn sphere_sphere(c1: [f64; 3], r1: f64, c2: [f64; 3], r2: f64) -> bool {
    sgn(&sphere_sphere_gap(c1, r1, c2, r2)) <= 0
}

/// The exact squared distance from `c` to the closed box `[lo, hi]` (valid box): per axis, the
/// distance to the interval.
pub fn point_box_dist2(c: [f64; 3], lo: [f64; 3], hi: [f64; 3]) -> Q {
    let mut d = zero();
    for k in 0..3 {
        let (x, l, h) = (q(c[k]), q(lo[k]), q(hi[k]));
        let g = if x < l {
            &l - &x
        } else if x > h {
            &x - &h
        } else {
            zero()
        };
        d += &g * &g;
    }
    d
}

/// Closed ball and closed box overlap.
pub fn sphere_aabb(c: [f64; 3], r: f64, lo: [f64; 3], hi: [f64; 3]) -> bool {
    let r = q(r);
    point_box_dist2(c, lo, hi) <= &r * &r
}

/// The box frame coordinates `lᵢ = uᵢ·(c − o)` and the squared distance
/// `Σ max(|lᵢ| − |hᵢ|, 0)²` in that frame (the OBB as its fields define it).
pub fn sphere_obb_dist2(c: [f64; 3], o: [f64; 3], axes: [[f64; 3]; 3], h: [f64; 3]) -> Q {
    let p = sub(&q3(c), &q3(o));
    let mut d = zero();
    for i in 0..3 {
        let l = abs(&dot(&q3(axes[i]), &p));
        let g = &l - abs(&q(h[i]));
        if sgn(&g) > 0 {
            d += &g * &g;
        }
    }
    d
}

/// Closed AABBs overlap: intervals overlap on every axis.
pub fn aabb_aabb(lo1: [f64; 3], hi1: [f64; 3], lo2: [f64; 3], hi2: [f64; 3]) -> bool {
    (0..3).all(|k| q(lo1[k]) <= q(hi2[k]) && q(lo2[k]) <= q(hi1[k]))
}

/// The largest per-axis gap `|ca − cb| − (ha + hb)` (non-positive exactly when the boxes in
/// centre/half form overlap).
pub fn center_half_gap(ca: [f64; 3], ha: [f64; 3], cb: [f64; 3], hb: [f64; 3]) -> Q {
    let mut worst: Option<Q> = None;
    for k in 0..3 {
        let g = abs(&(q(ca[k]) - q(cb[k]))) - (q(ha[k]) + q(hb[k]));
        worst = Some(match worst {
            Some(w) => max(&w, &g),
            None => g,
        });
    }
    worst.unwrap()
}

/// The k-DOP slab normals for `n` slabs (3, 7, 9 or 13), from the definition: the axes, then
/// for the 14- and 26-DOP the cube diagonals, then for the 18- and 26-DOP the edge directions.
pub fn kdop_normals(n: usize) -> Vec<[i64; 3]> {
    let axes = vec![[1, 0, 0], [0, 1, 0], [0, 0, 1]];
    let diag = vec![[1, 1, 1], [1, 1, -1], [1, -1, 1], [1, -1, -1]];
    let edges = vec![
        [1, 1, 0],
        [1, -1, 0],
        [1, 0, 1],
        [1, 0, -1],
        [0, 1, 1],
        [0, 1, -1],
    ];
    match n {
        3 => axes,
        7 => [axes, diag].concat(),
        9 => [axes, edges].concat(),
        13 => [axes, diag, edges].concat(),
        _ => panic!("unsupported k-DOP"),
    }
}

/// The signed largest slab gap of `a` and `b` translated by `offset`: per slab, the larger
/// of `b.minᵢ + nᵢ·o − a.maxᵢ` and `a.minᵢ − b.maxᵢ − nᵢ·o`; non-positive on all slabs exactly
/// when the slab test says overlap.
pub fn kdop_gap(
    n: usize,
    amin: &[f64],
    amax: &[f64],
    bmin: &[f64],
    bmax: &[f64],
    offset: [f64; 3],
) -> Q {
    let o = q3(offset);
    let mut worst: Option<Q> = None;
    for (i, nrm) in kdop_normals(n).into_iter().enumerate() {
        let nq = [qi(nrm[0]), qi(nrm[1]), qi(nrm[2])];
        let t = dot(&nq, &o);
        let g1 = q(bmin[i]) + &t - q(amax[i]);
        let g2 = q(amin[i]) - q(bmax[i]) - &t;
        let g = max(&g1, &g2);
        worst = Some(match worst {
            Some(w) => max(&w, &g),
            None => g,
        });
    }
    worst.unwrap()
}

/// An OBB by its fields.
#[derive(Clone, Copy, Debug)]
pub struct ObbF {
    pub c: [f64; 3],
    pub axes: [[f64; 3]; 3],
    pub h: [f64; 3],
}

/// The 15-axis SAT for the boxes as given: returns `(overlap, worst)` where `worst` is the
/// largest `|T·L| − rA − rB` over the non-zero axes (axes not normalized), so `overlap` is
/// `worst ≤ 0`.
pub fn obb_sat(a: &ObbF, b: &ObbF) -> (bool, Q) {
    let t = sub(&q3(b.c), &q3(a.c));
    let ua: Vec<Q3> = a.axes.iter().map(|v| q3(*v)).collect();
    let ub: Vec<Q3> = b.axes.iter().map(|v| q3(*v)).collect();
    let (ha, hb) = (q3(a.h), q3(b.h));
    let mut axes: Vec<Q3> = Vec::new();
    axes.extend(ua.iter().cloned());
    axes.extend(ub.iter().cloned());
    for x in &ua {
        for y in &ub {
            let l = cross(x, y);
            if !is_zero3(&l) {
                axes.push(l);
            }
        }
    }
    let mut worst: Option<Q> = None;
    for l in &axes {
        let c = abs(&dot(&t, l));
        let mut r = zero();
        for k in 0..3 {
            r += abs(&ha[k]) * abs(&dot(&ua[k], l)) + abs(&hb[k]) * abs(&dot(&ub[k], l));
        }
        let g = c - r;
        worst = Some(match worst {
            Some(w) => max(&w, &g),
            None => g,
        });
    }
    let w = worst.unwrap();
    (sgn(&w) <= 0, w)
}
