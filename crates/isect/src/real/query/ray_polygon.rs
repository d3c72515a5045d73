//! Ray/polygon intersection (RTR4 §22.9): the ray meets the polygon's plane (Eq. 22.17), the
//! point and the polygon are projected to the coordinate plane that drops the axis of the
//! largest `|normal|` component, and a 2D point-in-polygon test decides: the crossings
//! (even-odd) test of §22.9.1, or the winding number (nonzero rule) for concave and
//! self-intersecting outlines. The 2D tests are offered on their own as
//! [`point_in_polygon_crossings`] and [`winding_number_2d`].
//!
//! ## Definition and exactness
//! For a ray `o + t·d` and a polygon with plane `n·x + d_p = 0` (its `plane` field) the hit
//! point is `p = o + t·d` with `t = −(n·o + d_p)/(n·d)`, exactly, for the float inputs. The
//! axis `k` of the largest `|n_k|` (ties to the lower index) is dropped from `p` and from
//! every vertex; the polygon is the closed region (boundary included) of the projected
//! outline under the chosen rule. Vertices need not lie exactly in the plane: only their
//! projections matter. All three functions decide this definition **exactly** (they agree
//! with rational arithmetic on every finite input): a float evaluation of the book's steps
//! with a forward error bound on every sign it uses, and, when a sign is within its bound
//! (the point is within a few ulps of an edge, a vertex's height or an interval end), an
//! exact rational evaluation of the same definition.
//!
//! Closed boundary: in the exact path, a point on an edge (the edge's 2D cross product with
//! the point is zero and the point lies between its ends) is inside at once; otherwise the
//! crossings are counted with the book's half-open rule (a vertex at the point's height counts
//! as above it). In the float path, every vertex height and every crossing orientation is
//! certified non-zero, so the point is on no edge and the half-open rule never comes into
//! play.

use super::super::geom::{Polygon, Ray, RayHit};
use super::super::{to_f64x3, Real, Vec3};
use super::ray_triangle::{q3, qdot};
use super::RayCast;
use crate::exact::{orient2d, rational, sign_rational, Rational};

const EPS: Real = Real::EPSILON;
/// Absolute term of the bounds covering underflow: an underflowing product errs by at most
/// half the smallest subnormal; the smallest normal number is used instead (still negligible)
/// so that the filters never compute with subnormals (slow microcode assists on x86).
const ETA: Real = Real::MIN_POSITIVE;

#[derive(Clone, Copy, PartialEq, Eq)]
enum Rule {
    EvenOdd,
    NonZero,
}

/// Ray/polygon intersection by the crossings (even-odd) test (RTR4 §22.9, §22.9.1): **exact
/// decision** of the definition in the [module docs](self), closed boundary.
///
/// Degenerate input: a ray parallel to the plane or lying in it (`n·d = 0` exactly) misses;
/// fewer than 3 vertices miss; NaN or infinite data, NaN interval ends, `t_min = +∞` or
/// `t_max = −∞` miss. A self-intersecting outline follows the even-odd rule (regions covered
/// twice are outside, Figure 22.16); see [`winding_number`] for the nonzero rule.
///
/// **Bound on `t`:** with `P_D = |n|·|d|`, `P_N = |n|·|o| + |d_p|` (sums of absolute products),
/// `D = n·d` exact and `ε = Real::EPSILON`: when `|D| > 2ε·P_D`,
/// `|t̂ − t| ≤ (3ε·P_N + 2ε·|t|·P_D)/(|D| − 2ε·P_D) + ε·|t|` (plus underflow terms of a few
/// `Real::MIN_POSITIVE`); when the exact path decided, `t` is the rational value rounded. `t` is
/// clamped to `[t_min, t_max]`.
#[inline]
pub fn crossings(ray: &Ray, poly: &Polygon) -> Option<RayHit> {
    polygon_cast(ray, poly, Rule::EvenOdd)
}

/// Ray/polygon intersection by the winding number (nonzero rule; RTR4 §22.9.1, Haines'
/// variant): **exact decision**, closed boundary.
///
/// Every region the outline winds around (winding number ≠ 0) is inside, so the centre of a
/// pentagram hits here and misses with [`crossings`]. Degenerate input and the bound on `t`
/// are those of [`crossings`].
#[inline]
pub fn winding_number(ray: &Ray, poly: &Polygon) -> Option<RayHit> {
    polygon_cast(ray, poly, Rule::NonZero)
}

impl RayCast for Polygon {
    type Hit = RayHit;
    /// The default ray/polygon test: [`crossings`] (even-odd, exact decision, closed).
    #[inline]
    fn ray_cast(&self, ray: &Ray) -> Option<RayHit> {
        crossings(ray, self)
    }
}

/// The axis dropped by the projection: the largest `|n_k|`, ties to the lower index.
#[inline]
fn dominant_axis(n: Vec3) -> usize {
    let a = n.abs();
    if a.x >= a.y && a.x >= a.z {
        0
    } else if a.y >= a.z {
        1
    } else {
        2
    }
}

/// The two kept axes.
#[inline]
fn kept_axes(k: usize) -> (usize, usize) {
    match k {
        0 => (1, 2),
        1 => (2, 0),
        _ => (0, 1),
    }
}

/// True when the computed `x`, whose error is at most `e + ε|x|/2`, certainly has the sign of
/// its exact value (and is not zero).
#[inline(always)]
fn certain(x: Real, e: Real) -> bool {
    let a = x.abs();
    a * (1.0 - 4.0 * EPS) > e && a < Real::INFINITY
}

fn polygon_cast(ray: &Ray, poly: &Polygon, rule: Rule) -> Option<RayHit> {
    let verts = &poly.vertices;
    let last = *verts.last()?;
    if verts.len() < 3 || !(ray.t_min < Real::INFINITY) || !(ray.t_max > Real::NEG_INFINITY) {
        return None;
    }
    let n = poly.plane.normal;
    let dp = poly.plane.d;
    let (o, d) = (ray.origin, ray.dir());
    let an = n.abs();
    let dd = n.dot(d);
    let e_d = 2.0 * EPS * an.dot(d.abs()) + 4.0 * ETA;
    let add = dd.abs();
    if !(add > e_d) {
        return polygon_exact(ray, poly, rule);
    }
    let nn = -(n.dot(o) + dp);
    let e_n = 3.0 * EPS * (an.dot(o.abs()) + dp.abs()) + 4.0 * ETA;
    let t = nn / dd;
    let t_up = (nn.abs() + e_n) / (add - e_d);
    let e_t = ((e_n + t_up * e_d) / add + EPS * t.abs()) * (1.0 + 8.0 * EPS);
    if !(e_t < Real::INFINITY) {
        return polygon_exact(ray, poly, rule);
    }
    // The interval ends: reject early when certainly outside, remember when in doubt.
    let mut t_in_doubt = false;
    if ray.t_min > Real::NEG_INFINITY {
        let x = t - ray.t_min;
        if certain(x, e_t * (1.0 + 2.0 * EPS)) {
            if x < 0.0 {
                return None;
            }
        } else {
            t_in_doubt = true;
        }
    }
    if ray.t_max < Real::INFINITY {
        let x = ray.t_max - t;
        if certain(x, e_t * (1.0 + 2.0 * EPS)) {
            if x < 0.0 {
                return None;
            }
        } else {
            t_in_doubt = true;
        }
    }
    let (i, j) = kept_axes(dominant_axis(n));
    let oa = o.to_array();
    let da = d.to_array();
    let px = oa[i] + t * da[i];
    let py = oa[j] + t * da[j];
    let dmax = da[i].abs().max(da[j].abs());
    let e_p = (dmax * e_t + EPS * (t.abs() * dmax + px.abs().max(py.abs()))) * (1.0 + 8.0 * EPS)
        + 2.0 * ETA;
    if !(e_p < Real::INFINITY) {
        return polygon_exact(ray, poly, rule);
    }
    let proj = |v: Vec3| -> (Real, Real) {
        let va = v.to_array();
        (va[i] - px, va[j] - py)
    };
    let mut prev = proj(last);
    if !certain(prev.1, e_p) {
        return polygon_exact(ray, poly, rule);
    }
    let mut prev_above = prev.1 > 0.0;
    let mut count: i64 = 0;
    for &v in verts.iter() {
        let cur = proj(v);
        if !certain(cur.1, e_p) {
            return polygon_exact(ray, poly, rule);
        }
        let cur_above = cur.1 > 0.0;
        if cur_above != prev_above {
            let c = prev.0 * cur.1 - prev.1 * cur.0;
            let me = prev
                .0
                .abs()
                .max(prev.1.abs())
                .max(cur.0.abs().max(cur.1.abs()));
            let e = e_p + EPS * me;
            let e_c =
                (4.0 * me * e + 2.0 * e * e + 2.0 * EPS * me * me) * (1.0 + 8.0 * EPS) + 2.0 * ETA;
            if !certain(c, e_c) {
                return polygon_exact(ray, poly, rule);
            }
            if (c > 0.0) == cur_above {
                count += if cur_above { 1 } else { -1 };
            }
        }
        prev = cur;
        prev_above = cur_above;
    }
    let inside = match rule {
        Rule::EvenOdd => count & 1 != 0,
        Rule::NonZero => count != 0,
    };
    if !inside {
        return None;
    }
    if t_in_doubt {
        return polygon_exact(ray, poly, rule);
    }
    Some(RayHit {
        t: t.max(ray.t_min).min(ray.t_max),
    })
}

/// The exact path: the same definition in rational arithmetic. The projected vertices are
/// scaled by `|D|` (`D = n·d`) to avoid the division: `Q = sign(D)·(D·(v − o) − N·d)` on the
/// kept axes is `|D|·(v′ − p′)`, with `N = −(n·o + d_p)`.
#[cold]
#[inline(never)]
fn polygon_exact(ray: &Ray, poly: &Polygon, rule: Rule) -> Option<RayHit> {
    use num_traits::ToPrimitive;
    let n = q3(to_f64x3(poly.plane.normal))?;
    let dp = rational(poly.plane.d as f64)?;
    let o = q3(to_f64x3(ray.origin))?;
    let d = q3(to_f64x3(ray.dir()))?;
    let dd = qdot(&n, &d);
    let sd = sign_rational(&dd);
    if sd == 0 {
        return None;
    }
    let nn = -(qdot(&n, &o) + dp);
    if ray.t_min > Real::NEG_INFINITY {
        let tm = rational(ray.t_min as f64)?;
        if sd * sign_rational(&(&nn - &tm * &dd)) < 0 {
            return None;
        }
    }
    if ray.t_max < Real::INFINITY {
        let tm = rational(ray.t_max as f64)?;
        if sd * sign_rational(&(&tm * &dd - &nn)) < 0 {
            return None;
        }
    }
    let (i, j) = kept_axes(dominant_axis(poly.plane.normal));
    let mut pts: Vec<[Rational; 2]> = Vec::with_capacity(poly.vertices.len());
    for v in &poly.vertices {
        let v = q3(to_f64x3(*v))?;
        let mut q = [
            &dd * (&v[i] - &o[i]) - &nn * &d[i],
            &dd * (&v[j] - &o[j]) - &nn * &d[j],
        ];
        if sd < 0 {
            q = [-&q[0], -&q[1]];
        }
        pts.push(q);
    }
    if !exact_inside_2d(&pts, rule) {
        return None;
    }
    let t = (nn / dd).to_f64()? as Real;
    Some(RayHit {
        t: t.max(ray.t_min).min(ray.t_max),
    })
}

/// Exact closed point-in-polygon of the origin against rational vertices.
fn exact_inside_2d(pts: &[[Rational; 2]], rule: Rule) -> bool {
    let Some(mut a) = pts.last() else {
        return false;
    };
    let mut count: i64 = 0;
    for b in pts {
        let c = &a[0] * &b[1] - &a[1] * &b[0];
        let sc = sign_rational(&c);
        if sc == 0 && sign_rational(&(&a[0] * &b[0] + &a[1] * &b[1])) <= 0 {
            return true;
        }
        let a_above = sign_rational(&a[1]) >= 0;
        let b_above = sign_rational(&b[1]) >= 0;
        if a_above != b_above && (sc > 0) == b_above {
            count += if b_above { 1 } else { -1 };
        }
        a = b;
    }
    match rule {
        Rule::EvenOdd => count & 1 != 0,
        Rule::NonZero => count != 0,
    }
}

/// 2D point in polygon by the crossings test (RTR4 §22.9.1), closed: **exact decision**.
///
/// True when `p` lies inside the outline by the even-odd rule or on any edge. Each edge whose
/// box contains `p` is checked with the exact `orient2d` (a zero orientation there means `p`
/// is on the edge: inside at once); the remaining crossings of the `+x` half-line from `p` are
/// counted with the book's half-open rule (a vertex with `y ≥ p_y` is above) and the exact
/// sign of `orient2d(p, a, b)` in place of the book's cross-multiplied comparison. Heights are
/// compared exactly in float.
///
/// Degenerate input: fewer than 3 vertices, or a non-finite coordinate, give `false`.
pub fn point_in_polygon_crossings(p: [Real; 2], verts: &[[Real; 2]]) -> bool {
    if verts.len() < 3 || !finite2(p) || !verts.iter().all(|&v| finite2(v)) {
        return false;
    }
    let pf = f2(p);
    let Some(&last) = verts.last() else {
        return false;
    };
    let mut a = last;
    let mut inside = false;
    for &b in verts {
        let (lo_y, hi_y) = if a[1] <= b[1] {
            (a[1], b[1])
        } else {
            (b[1], a[1])
        };
        if lo_y <= p[1] && p[1] <= hi_y {
            let in_x = a[0].min(b[0]) <= p[0] && p[0] <= a[0].max(b[0]);
            let ya = a[1] >= p[1];
            let yb = b[1] >= p[1];
            if in_x || ya != yb {
                let s = orient2d(pf, f2(a), f2(b));
                if s == 0 && in_x {
                    return true;
                }
                if ya != yb && (s > 0) == yb {
                    inside = !inside;
                }
            }
        }
        a = b;
    }
    inside
}

/// 2D winding number of the outline around `p` (RTR4 §22.9.1, Haines' nonzero variant):
/// **exact** for every finite input.
///
/// Counts signed crossings of the `+x` half-line from `p`: `+1` for an upward edge passing
/// strictly right of `p`, `−1` for a downward one, with the half-open rule (a vertex with
/// `y ≥ p_y` is above) and the exact `orient2d` for "right of". Counter-clockwise outlines
/// give positive numbers.
///
/// On the boundary: for `p` on an edge or a vertex the value returned is the winding number
/// of the point pushed infinitesimally to the right (`+x`) and, by a still smaller amount,
/// down (`−y`): the number of one of the regions adjacent to `p`, which may be 0. Use
/// [`point_in_polygon_crossings`] or the 3D [`winding_number`] for a closed inside test.
/// Degenerate input: any non-finite coordinate gives 0; fewer than 3 vertices give 0.
pub fn winding_number_2d(p: [Real; 2], verts: &[[Real; 2]]) -> i32 {
    if !finite2(p) || !verts.iter().all(|&v| finite2(v)) {
        return 0;
    }
    let pf = f2(p);
    let Some(&last) = verts.last() else {
        return 0;
    };
    let mut a = last;
    let mut w: i64 = 0;
    for &b in verts {
        let ya = a[1] >= p[1];
        let yb = b[1] >= p[1];
        if ya != yb {
            let s = orient2d(pf, f2(a), f2(b));
            if yb && s > 0 {
                w += 1;
            } else if !yb && s < 0 {
                w -= 1;
            }
        }
        a = b;
    }
    w.clamp(i32::MIN as i64, i32::MAX as i64) as i32
}

#[inline(always)]
fn finite2(p: [Real; 2]) -> bool {
    p[0].is_finite() && p[1].is_finite()
}

#[inline(always)]
fn f2(p: [Real; 2]) -> [f64; 2] {
    [p[0] as f64, p[1] as f64]
}
