//! Exact rational reference for ray/box, from the definition: a box (AABB, OBB, k-DOP, convex
//! polyhedron) is an intersection of closed half-spaces `n·x ≤ k`; the closed segment
//! `{o + t·d : t ∈ [t_min, t_max]}` meets it iff the set of `t` satisfying every
//! `(n·d)·t ≤ k − n·o` inside `[t_min, t_max]` is not empty. Each constraint is linear in `t`,
//! so that set is an interval, computed exactly.

use super::q::*;
use num_traits::{Signed, Zero};

/// A closed half-space `n·x ≤ k`.
#[derive(Clone, Debug)]
pub struct Hs {
    pub n: Q3,
    pub k: Q,
}

/// The exact parameter interval of the segment inside the solid: `None` when empty, else
/// `(entry, exit)` with `None` meaning −∞ / +∞.
pub type Interval = Option<(Option<Q>, Option<Q>)>;

/// Clips `[t_min, t_max]` (ends may be infinite; an interval holding no finite `t` is empty).
pub fn clip(o: [f64; 3], d: [f64; 3], t_min: f64, t_max: f64, hs: &[Hs]) -> Interval {
    if t_min.is_nan()
        || t_max.is_nan()
        || t_min > t_max
        || t_min == f64::INFINITY
        || t_max == f64::NEG_INFINITY
    {
        return None;
    }
    let (o, d) = (q3(o), q3(d));
    let mut lo = t_min.is_finite().then(|| q(t_min));
    let mut hi = t_max.is_finite().then(|| q(t_max));
    for h in hs {
        let a = dot(&h.n, &d);
        let b = &h.k - dot(&h.n, &o);
        if a.is_zero() {
            if b < zero() {
                return None;
            }
        } else {
            let t = &b / &a;
            if a.is_positive() {
                if hi.as_ref().is_none_or(|x| &t < x) {
                    hi = Some(t);
                }
            } else if lo.as_ref().is_none_or(|x| &t > x) {
                lo = Some(t);
            }
        }
    }
    if let (Some(l), Some(h)) = (&lo, &hi) {
        if l > h {
            return None;
        }
    }
    Some((lo, hi))
}

fn axis(i: usize, s: i64) -> Q3 {
    let mut n = zero3();
    n[i] = qi(s);
    n
}

/// The AABB `[min, max]`.
pub fn aabb(min: [f64; 3], max: [f64; 3]) -> Vec<Hs> {
    let mut v = Vec::new();
    for i in 0..3 {
        v.push(Hs {
            n: axis(i, 1),
            k: q(max[i]),
        });
        v.push(Hs {
            n: axis(i, -1),
            k: -q(min[i]),
        });
    }
    v
}

/// The AABB with each face on an axis where the ray moves (`d_i ≠ 0`) pushed outward by
/// `g·|face − o_i|` (exact rationals), faces on still axes unchanged.
pub fn aabb_grown(min: [f64; 3], max: [f64; 3], o: [f64; 3], d: [f64; 3], g: &Q) -> Vec<Hs> {
    let mut v = Vec::new();
    for i in 0..3 {
        let (mut lo, mut hi) = (q(min[i]), q(max[i]));
        if d[i] != 0.0 {
            let oi = q(o[i]);
            hi = &hi + g * abs(&(&hi - &oi));
            lo = &lo - g * abs(&(&lo - &oi));
        }
        v.push(Hs {
            n: axis(i, 1),
            k: hi,
        });
        v.push(Hs {
            n: axis(i, -1),
            k: -lo,
        });
    }
    v
}

/// The AABB grown by `delta` on every side.
pub fn aabb_expanded(min: [f64; 3], max: [f64; 3], delta: &Q) -> Vec<Hs> {
    let mut v = Vec::new();
    for i in 0..3 {
        v.push(Hs {
            n: axis(i, 1),
            k: q(max[i]) + delta,
        });
        v.push(Hs {
            n: axis(i, -1),
            k: -(q(min[i]) - delta),
        });
    }
    v
}

/// The OBB `{x : |a_i·(x − c)| ≤ h_i}` with the given (float) axes.
pub fn obb(c: [f64; 3], axes: [[f64; 3]; 3], half: [f64; 3]) -> Vec<Hs> {
    let c = q3(c);
    let mut v = Vec::new();
    for i in 0..3 {
        let a = q3(axes[i]);
        let ac = dot(&a, &c);
        let h = q(half[i]);
        v.push(Hs {
            n: a.clone(),
            k: &ac + &h,
        });
        v.push(Hs {
            n: neg(&a),
            k: &h - &ac,
        });
    }
    v
}

/// The k-DOP `min_i ≤ n_i·x ≤ max_i`.
pub fn kdop(normals: &[[f64; 3]], min: &[f64], max: &[f64]) -> Vec<Hs> {
    let mut v = Vec::new();
    for i in 0..normals.len() {
        let n = q3(normals[i]);
        v.push(Hs {
            n: n.clone(),
            k: q(max[i]),
        });
        v.push(Hs {
            n: neg(&n),
            k: -q(min[i]),
        });
    }
    v
}

/// The convex polyhedron `∩ {x : n·x + d ≤ 0}`.
pub fn poly(planes: &[([f64; 3], f64)]) -> Vec<Hs> {
    planes
        .iter()
        .map(|(n, d)| Hs {
            n: q3(*n),
            k: -q(*d),
        })
        .collect()
}
