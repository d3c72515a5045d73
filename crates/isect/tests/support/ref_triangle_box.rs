//! Exact rational reference for triangle/AABB (RTR4 §22.12), written from the definition.
//!
//! The closed triangle meets the closed box iff clipping it by the box's six closed
//! half-spaces leaves a point. The triangle is kept as the loop of its vertices (three
//! collinear or equal points are a segment or a point: the edges of the loop still cover
//! the hull), and each clip keeps the vertices inside and adds the points where an edge of
//! the loop crosses the plane (Sutherland–Hodgman), all in rationals. No separating axes are
//! used, so the reference does not depend on which axes suffice.

use super::q::*;

/// The loop clipped by the closed half-space `f(x) ≥ 0` (f affine).
fn clip(poly: &[Q3], f: impl Fn(&Q3) -> Q) -> Vec<Q3> {
    let mut out = Vec::new();
    let n = poly.len();
    for i in 0..n {
        let cur = &poly[i];
        let prev = &poly[(i + n - 1) % n];
        let (fc, fp) = (f(cur), f(prev));
        let (ic, ip) = (sgn(&fc) >= 0, sgn(&fp) >= 0);
        if ic != ip {
            // The crossing point prev + (cur − prev)·fp/(fp − fc).
            let t = &fp / (&fp - &fc);
            out.push(add(prev, &scale(&sub(cur, prev), &t)));
        }
        if ic {
            out.push(cur.clone());
        }
    }
    out
}

/// The closed triangle `t` meets the closed box `[lo, hi]` (empty when `lo > hi` somewhere).
pub fn overlap_q(t: [[f64; 3]; 3], lo: &Q3, hi: &Q3) -> bool {
    let mut poly: Vec<Q3> = t.iter().map(|v| q3(*v)).collect();
    for k in 0..3 {
        poly = clip(&poly, |x| &x[k] - &lo[k]);
        poly = clip(&poly, |x| &hi[k] - &x[k]);
        if poly.is_empty() {
            return false;
        }
    }
    true
}

/// [`overlap_q`] for a float box.
pub fn overlap(t: [[f64; 3]; 3], lo: [f64; 3], hi: [f64; 3]) -> bool {
    overlap_q(t, &q3(lo), &q3(hi))
}
