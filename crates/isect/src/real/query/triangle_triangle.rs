//! Triangle/triangle overlap and the set where two triangles meet (RTR4 §22.11).
//!
//! [`guigue_devillers`] is the book's method: the signs of the vertices of each triangle
//! against the other's plane, then two "screw" determinants comparing the two intervals on
//! the planes' common line, and a 2D test in the coplanar case. Every decision is the sign of
//! an orientation determinant, taken exactly (floating-point filters with proven error bounds,
//! then Shewchuk's adaptive arithmetic, then rationals for out-of-range `f64` input), so the
//! answer is exact on every finite input, touching included. [`intersection`] makes the
//! same decisions and also returns the point, segment or coplanar polygon they share.
//! [`moller`] is Möller's 1997 interval test, in plain floating point, for comparison.

use super::super::geom::{Segment, Triangle};
use super::super::{to_f64x3, Real, Vec3};
use super::Overlaps;
use pred::{Filtered, Pred, Rationals, P2, P3};

/// Exact orientation signs for the triangle tests (shared with `triangle_box`).
///
/// Inputs are `f64` (the `f32` twin converts without rounding). [`Filtered`] is exact when
/// every coordinate is zero or has magnitude in `[2^-250, 2^250]` (always true for `f32`
/// values): in that range no product of differences up to degree 3 underflows or overflows,
/// so the filter bound holds and Shewchuk's expansions are exact. [`Rationals`] is exact on
/// every finite input and is used outside that range.
pub(crate) mod pred {
    use crate::exact::{orient2d, orient3d, rational, sign_rational, Rational};
    use num_traits::Zero;

    /// A point in `f64`.
    pub(crate) type P3 = [f64; 3];
    /// A point of a coordinate plane.
    pub(crate) type P2 = [f64; 2];

    /// Unit roundoff of `f64`.
    const U: f64 = f64::EPSILON * 0.5;
    /// Forward error bound of a 3×3 determinant of coordinate differences, relative to its
    /// permanent: each of the three terms `x·(y·z − w·v)` goes through at most 8 roundings
    /// (5 differences or products, the subtraction, the product by `x`, two sums), so
    /// `|det − fl(det)| ≤ γ₈·permanent`; 10u covers that and the rounding of the permanent.
    pub(crate) const O3_BOUND: f64 = 10.0 * U;
    /// The same for a 2×2 determinant of differences (at most 4 roundings per term).
    const O2_BOUND: f64 = 6.0 * U;
    /// `2^-250`.
    pub(crate) const RANGE_LO: f64 = 5.527147875260445e-76;
    /// `2^250`.
    pub(crate) const RANGE_HI: f64 = 1.8092513943330656e75;

    /// True when every coordinate is zero or of magnitude in `[2^-250, 2^250]` (false on NaN).
    #[inline(always)]
    pub(crate) fn in_range(p: &P3) -> bool {
        p.iter().all(|&x| {
            let a = x.abs();
            a == 0.0 || (RANGE_LO..=RANGE_HI).contains(&a)
        })
    }

    /// Orientation signs, each the exact sign of a polynomial in the coordinates.
    pub(crate) trait Pred {
        /// Sign of `((b − a) × (c − a)) · (d − a)` (the book's `[a, b, c, d]`, Eq. 22.20):
        /// positive when `d` is on the side the normal of `a b c` points to.
        fn vol(a: P3, b: P3, c: P3, d: P3) -> i8;
        /// Sign of `(b − a) × (c − a)`: positive when `a b c` turn counter-clockwise.
        fn orient2(a: P2, b: P2, c: P2) -> i8;
        /// `vol(q0, q1, q2, p_i)` for the three points, sharing the plane's normal.
        #[inline]
        fn plane_signs(q: &[P3; 3], p: &[P3; 3]) -> [i8; 3] {
            [
                Self::vol(q[0], q[1], q[2], p[0]),
                Self::vol(q[0], q[1], q[2], p[1]),
                Self::vol(q[0], q[1], q[2], p[2]),
            ]
        }
        /// The point where the segment `a b` meets the plane of `q`, for `a` and `b` on
        /// opposite closed sides with at least one strictly off the plane.
        fn plane_point(q: &[P3; 3], a: P3, b: P3) -> P3;
    }

    /// Filter, then Shewchuk's adaptive predicates; exact for in-range input.
    pub(crate) struct Filtered;
    /// Rational arithmetic; exact for every finite input.
    pub(crate) struct Rationals;

    #[inline(always)]
    fn sub(a: P3, b: P3) -> P3 {
        [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
    }

    /// The normal `e1 × e2` of two edge vectors and the absolute values of its six products.
    #[inline(always)]
    fn normal_and_perm(e1: P3, e2: P3) -> (P3, P3) {
        let (p1, p2) = (e1[1] * e2[2], e1[2] * e2[1]);
        let (p3, p4) = (e1[2] * e2[0], e1[0] * e2[2]);
        let (p5, p6) = (e1[0] * e2[1], e1[1] * e2[0]);
        (
            [p1 - p2, p3 - p4, p5 - p6],
            [
                p1.abs() + p2.abs(),
                p3.abs() + p4.abs(),
                p5.abs() + p6.abs(),
            ],
        )
    }

    /// `d · n` and its permanent `|d| · m`.
    #[inline(always)]
    fn dot_perm(d: P3, n: P3, m: P3) -> (f64, f64) {
        (
            d[0] * n[0] + d[1] * n[1] + d[2] * n[2],
            d[0].abs() * m[0] + d[1].abs() * m[1] + d[2].abs() * m[2],
        )
    }

    /// The filtered sign, or `None` when the bound cannot decide.
    #[inline(always)]
    fn decide(det: f64, perm: f64) -> Option<i8> {
        let bound = O3_BOUND * perm;
        if det > bound {
            Some(1)
        } else if det < -bound {
            Some(-1)
        } else if perm == 0.0 {
            // In range no product of non-zero differences underflows, so a zero permanent
            // means every term has an exactly zero factor.
            Some(0)
        } else {
            None
        }
    }

    impl Pred for Filtered {
        #[inline]
        fn vol(a: P3, b: P3, c: P3, d: P3) -> i8 {
            let (n, m) = normal_and_perm(sub(b, a), sub(c, a));
            let (det, perm) = dot_perm(sub(d, a), n, m);
            match decide(det, perm) {
                Some(s) => s,
                None => {
                    if d == b || d == c || b == c {
                        0
                    } else {
                        orient3d(b, c, d, a)
                    }
                }
            }
        }

        #[inline]
        fn orient2(a: P2, b: P2, c: P2) -> i8 {
            let l = (b[0] - a[0]) * (c[1] - a[1]);
            let r = (b[1] - a[1]) * (c[0] - a[0]);
            let det = l - r;
            let bound = O2_BOUND * (l.abs() + r.abs());
            if det > bound {
                1
            } else if det < -bound {
                -1
            } else if l == 0.0 && r == 0.0 {
                0
            } else {
                orient2d(a, b, c)
            }
        }

        #[inline]
        fn plane_signs(q: &[P3; 3], p: &[P3; 3]) -> [i8; 3] {
            let (n, m) = normal_and_perm(sub(q[1], q[0]), sub(q[2], q[0]));
            let one = |x: P3| -> i8 {
                let (det, perm) = dot_perm(sub(x, q[0]), n, m);
                match decide(det, perm) {
                    Some(s) => s,
                    None => slow_plane_sign(q, x),
                }
            };
            [one(p[0]), one(p[1]), one(p[2])]
        }

        fn plane_point(q: &[P3; 3], a: P3, b: P3) -> P3 {
            let (n, _) = normal_and_perm(sub(q[1], q[0]), sub(q[2], q[0]));
            let (da, _) = dot_perm(sub(a, q[0]), n, [0.0; 3]);
            let (db, _) = dot_perm(sub(b, q[0]), n, [0.0; 3]);
            // da and db have opposite signs (or one is zero), so da − db does not cancel.
            let t = da / (da - db);
            let t = if t >= 0.0 { t.min(1.0) } else { 0.0 };
            [
                a[0] + (b[0] - a[0]) * t,
                a[1] + (b[1] - a[1]) * t,
                a[2] + (b[2] - a[2]) * t,
            ]
        }
    }

    #[cold]
    fn slow_plane_sign(q: &[P3; 3], x: P3) -> i8 {
        if x == q[0] || x == q[1] || x == q[2] {
            0
        } else {
            orient3d(q[1], q[2], x, q[0])
        }
    }

    /// Exact rational 3-vectors for the slow paths.
    pub(crate) mod q {
        use super::{rational, sign_rational, Rational, Zero, P3};
        use num_traits::ToPrimitive;

        /// An exact point.
        pub(crate) type Q3 = [Rational; 3];

        /// The exact value of a finite point (zero in place of a non-finite coordinate, which
        /// the callers exclude beforehand).
        pub(crate) fn q3(p: P3) -> Q3 {
            p.map(|x| rational(x).unwrap_or_else(Rational::zero))
        }
        pub(crate) fn sub(a: &Q3, b: &Q3) -> Q3 {
            [&a[0] - &b[0], &a[1] - &b[1], &a[2] - &b[2]]
        }
        pub(crate) fn add(a: &Q3, b: &Q3) -> Q3 {
            [&a[0] + &b[0], &a[1] + &b[1], &a[2] + &b[2]]
        }
        pub(crate) fn scale(a: &Q3, s: &Rational) -> Q3 {
            [&a[0] * s, &a[1] * s, &a[2] * s]
        }
        pub(crate) fn dot(a: &Q3, b: &Q3) -> Rational {
            &a[0] * &b[0] + &a[1] * &b[1] + &a[2] * &b[2]
        }
        pub(crate) fn cross(a: &Q3, b: &Q3) -> Q3 {
            [
                &a[1] * &b[2] - &a[2] * &b[1],
                &a[2] * &b[0] - &a[0] * &b[2],
                &a[0] * &b[1] - &a[1] * &b[0],
            ]
        }
        pub(crate) fn sgn(x: &Rational) -> i8 {
            sign_rational(x)
        }
        /// The nearest `f64` of each coordinate (correctly rounded).
        pub(crate) fn to_p3(a: &Q3) -> P3 {
            [
                a[0].to_f64().unwrap_or(0.0),
                a[1].to_f64().unwrap_or(0.0),
                a[2].to_f64().unwrap_or(0.0),
            ]
        }
        /// The point `a + t (b − a)`.
        pub(crate) fn lerp(a: &Q3, b: &Q3, t: &Rational) -> Q3 {
            add(a, &scale(&sub(b, a), t))
        }
    }

    impl Pred for Rationals {
        fn vol(a: P3, b: P3, c: P3, d: P3) -> i8 {
            let (a, b, c, d) = (q::q3(a), q::q3(b), q::q3(c), q::q3(d));
            let n = q::cross(&q::sub(&b, &a), &q::sub(&c, &a));
            q::sgn(&q::dot(&n, &q::sub(&d, &a)))
        }

        fn orient2(a: P2, b: P2, c: P2) -> i8 {
            let r = |x: f64| rational(x).unwrap_or_else(Rational::zero);
            let (ax, ay, bx, by, cx, cy) = (r(a[0]), r(a[1]), r(b[0]), r(b[1]), r(c[0]), r(c[1]));
            sign_rational(&((&bx - &ax) * (&cy - &ay) - (&by - &ay) * (&cx - &ax)))
        }

        fn plane_point(q: &[P3; 3], a: P3, b: P3) -> P3 {
            let (q0, q1, q2) = (q::q3(q[0]), q::q3(q[1]), q::q3(q[2]));
            let n = q::cross(&q::sub(&q1, &q0), &q::sub(&q2, &q0));
            let (a, b) = (q::q3(a), q::q3(b));
            let da = q::dot(&n, &q::sub(&a, &q0));
            let db = q::dot(&n, &q::sub(&b, &q0));
            let den = &da - &db;
            if den.is_zero() {
                return q::to_p3(&a);
            }
            q::to_p3(&q::lerp(&a, &b, &(da / den)))
        }
    }
}

type Tri3 = [P3; 3];

/// True for the `f32` twin, whose values are always in the filters' safe range.
const IS_F32: bool = (Real::EPSILON as f64) > 1e-10;

/// The vertices in `f64`, or `None` when a coordinate is NaN or infinite.
#[inline(always)]
fn inputs(a: &Triangle, b: &Triangle) -> Option<(Tri3, Tri3)> {
    let finite = a.v0.is_finite()
        && a.v1.is_finite()
        && a.v2.is_finite()
        && b.v0.is_finite()
        && b.v1.is_finite()
        && b.v2.is_finite();
    if !finite {
        return None;
    }
    Some((
        [to_f64x3(a.v0), to_f64x3(a.v1), to_f64x3(a.v2)],
        [to_f64x3(b.v0), to_f64x3(b.v1), to_f64x3(b.v2)],
    ))
}

/// Whether the filtered predicates are exact for these points.
#[inline(always)]
fn filtered_ok(p: &Tri3, q: &Tri3) -> bool {
    IS_F32 || p.iter().chain(q.iter()).all(pred::in_range)
}

#[inline(always)]
fn strict_same(s: [i8; 3]) -> bool {
    s[0] == s[1] && s[1] == s[2] && s[0] != 0
}

#[inline(always)]
fn rot<T: Copy>(x: [T; 3], i: usize) -> [T; 3] {
    [x[i % 3], x[(i + 1) % 3], x[(i + 2) % 3]]
}

/// The vertex alone on its side of the other plane, and that side: the others lie on the
/// opposite closed side. For a vertex on the plane with the other two strictly on one side,
/// the side is the opposite one.
#[inline(always)]
fn lone(s: [i8; 3]) -> (usize, i8) {
    for i in 0..3 {
        let (a, b) = (s[(i + 1) % 3], s[(i + 2) % 3]);
        if s[i] != 0 && a != s[i] && b != s[i] {
            return (i, s[i]);
        }
    }
    for i in 0..3 {
        if s[i] == 0 {
            return (i, -s[(i + 1) % 3]);
        }
    }
    (0, 1)
}

/// The two triangles in Guigue and Devillers' canonical form: `p[0]` alone on the closed
/// positive side of `q`'s plane with `p[1], p[2]` on the closed negative side, and `q[0]`
/// alone on the closed positive side of `p`'s plane likewise. `sp` and `tq` are the signs of
/// the (reordered) vertices against the other plane.
struct Canon<T> {
    p: [T; 3],
    q: [T; 3],
    sp: [i8; 3],
    tq: [i8; 3],
}

#[inline(always)]
fn canonical<T: Copy>(p: [T; 3], q: [T; 3], s: [i8; 3], t: [i8; 3]) -> Canon<T> {
    let (i, sigma) = lone(s);
    let mut p = rot(p, i);
    let mut sp = rot(s, i);
    let mut q = q;
    let mut tq = t;
    if sigma < 0 {
        // Reversing q flips its normal: p[0] is now on the positive side.
        q.swap(1, 2);
        tq.swap(1, 2);
        sp = sp.map(|x| -x);
    }
    let (j, tau) = lone(tq);
    q = rot(q, j);
    tq = rot(tq, j);
    if tau < 0 {
        p.swap(1, 2);
        sp.swap(1, 2);
        tq = tq.map(|x| -x);
    }
    Canon { p, q, sp, tq }
}

// ---------------------------------------------------------------------------------------
// Degenerate and coplanar cases (exact, orientation predicates only).

/// What a triangle's point set is.
enum Shape {
    Point(P3),
    Seg(P3, P3),
    Tri(Tri3),
}

/// Drops coordinate `k`, keeping the other two in cyclic order, so that the 2D orientation
/// of a dropped triangle is the sign of component `k` of its normal.
#[inline(always)]
fn drop_axis(p: P3, k: usize) -> P2 {
    match k {
        0 => [p[1], p[2]],
        1 => [p[2], p[0]],
        _ => [p[0], p[1]],
    }
}

fn drop3(t: &Tri3, k: usize) -> [P2; 3] {
    [drop_axis(t[0], k), drop_axis(t[1], k), drop_axis(t[2], k)]
}

/// Exactly collinear (every component of the normal is zero).
fn collinear<P: Pred>(a: P3, b: P3, c: P3) -> bool {
    (0..3).all(|k| P::orient2(drop_axis(a, k), drop_axis(b, k), drop_axis(c, k)) == 0)
}

fn shape<P: Pred>(t: Tri3) -> Shape {
    if !collinear::<P>(t[0], t[1], t[2]) {
        return Shape::Tri(t);
    }
    if t[0] == t[1] && t[1] == t[2] {
        return Shape::Point(t[0]);
    }
    // Collinear points are ordered along their line as along any axis on which they differ.
    let k = (0..3)
        .find(|&k| !(t[0][k] == t[1][k] && t[1][k] == t[2][k]))
        .unwrap_or(0);
    let (mut lo, mut hi) = (0, 0);
    for i in 1..3 {
        if t[i][k] < t[lo][k] {
            lo = i;
        }
        if t[i][k] > t[hi][k] {
            hi = i;
        }
    }
    Shape::Seg(t[lo], t[hi])
}

/// An axis whose dropping maps the plane of the non-degenerate `t` one-to-one.
fn plane_axis<P: Pred>(t: &Tri3) -> usize {
    let e1 = [t[1][0] - t[0][0], t[1][1] - t[0][1], t[1][2] - t[0][2]];
    let e2 = [t[2][0] - t[0][0], t[2][1] - t[0][1], t[2][2] - t[0][2]];
    let n = [
        (e1[1] * e2[2] - e1[2] * e2[1]).abs(),
        (e1[2] * e2[0] - e1[0] * e2[2]).abs(),
        (e1[0] * e2[1] - e1[1] * e2[0]).abs(),
    ];
    let k0 = if n[0] >= n[1] && n[0] >= n[2] {
        0
    } else if n[1] >= n[2] {
        1
    } else {
        2
    };
    [k0, (k0 + 1) % 3, (k0 + 2) % 3]
        .into_iter()
        .find(|&k| {
            let d = drop3(t, k);
            P::orient2(d[0], d[1], d[2]) != 0
        })
        .unwrap_or(k0)
}

/// An axis whose dropping is one-to-one on the affine hull of coplanar `pts`.
fn hull_axis<P: Pred>(pts: &[P3; 4]) -> usize {
    for (i, j, l) in [(0, 1, 2), (0, 1, 3), (0, 2, 3), (1, 2, 3)] {
        for k in 0..3 {
            let (a, b, c) = (
                drop_axis(pts[i], k),
                drop_axis(pts[j], k),
                drop_axis(pts[l], k),
            );
            if P::orient2(a, b, c) != 0 {
                return k;
            }
        }
    }
    // All collinear: any axis on which the projections do not all coincide.
    (0..3)
        .find(|&k| {
            let d0 = drop_axis(pts[0], k);
            pts.iter().any(|&p| drop_axis(p, k) != d0)
        })
        .unwrap_or(0)
}

/// `c`, known collinear with `a b`, lies on the closed segment.
#[inline]
fn on_seg_2d(a: P2, b: P2, c: P2) -> bool {
    a[0].min(b[0]) <= c[0]
        && c[0] <= a[0].max(b[0])
        && a[1].min(b[1]) <= c[1]
        && c[1] <= a[1].max(b[1])
}

/// Closed 2D segments (either may be a point) share a point.
fn seg_seg_2d<P: Pred>(a: P2, b: P2, c: P2, d: P2) -> bool {
    let o1 = P::orient2(a, b, c);
    let o2 = P::orient2(a, b, d);
    let o3 = P::orient2(c, d, a);
    let o4 = P::orient2(c, d, b);
    if o1 * o2 < 0 && o3 * o4 < 0 {
        return true;
    }
    (o1 == 0 && on_seg_2d(a, b, c))
        || (o2 == 0 && on_seg_2d(a, b, d))
        || (o3 == 0 && on_seg_2d(c, d, a))
        || (o4 == 0 && on_seg_2d(c, d, b))
}

/// `x` in the closed non-degenerate 2D triangle `t` of orientation `o`.
fn in_tri_2d<P: Pred>(x: P2, t: &[P2; 3], o: i8) -> bool {
    (0..3).all(|i| P::orient2(t[i], t[(i + 1) % 3], x) * o >= 0)
}

/// A closed 2D segment (or point) meets a closed non-degenerate 2D triangle.
fn seg_tri_2d<P: Pred>(a: P2, b: P2, t: &[P2; 3]) -> bool {
    let o = P::orient2(t[0], t[1], t[2]);
    in_tri_2d::<P>(a, t, o)
        || in_tri_2d::<P>(b, t, o)
        || (0..3).any(|i| seg_seg_2d::<P>(a, b, t[i], t[(i + 1) % 3]))
}

/// Two closed non-degenerate 2D triangles meet: the 2D separating-axis theorem with the six
/// edge normals, each decided by orientations (a triangle strictly beyond an edge of the
/// other, seen from that other's interior).
fn tri_tri_2d<P: Pred>(p: &[P2; 3], q: &[P2; 3]) -> bool {
    let beyond = |s: &[P2; 3], t: &[P2; 3]| {
        let o = P::orient2(s[0], s[1], s[2]);
        (0..3).any(|i| {
            let (a, b) = (s[i], s[(i + 1) % 3]);
            t.iter().all(|&x| P::orient2(a, b, x) * o < 0)
        })
    };
    !beyond(p, q) && !beyond(q, p)
}

/// A closed segment (or point) `a b` meets the closed non-degenerate triangle `t`.
fn seg_tri<P: Pred>(a: P3, b: P3, t: &Tri3) -> bool {
    let sa = P::vol(t[0], t[1], t[2], a);
    let sb = P::vol(t[0], t[1], t[2], b);
    if sa == sb && sa != 0 {
        return false;
    }
    if sa == 0 && sb == 0 {
        let k = plane_axis::<P>(t);
        return seg_tri_2d::<P>(drop_axis(a, k), drop_axis(b, k), &drop3(t, k));
    }
    // The segment crosses the plane at one point X; each `[a, b, t_i, t_i+1]` has the sign
    // of the 2D orientation of (X, t_i, t_i+1) times a common non-zero factor.
    let o = [
        P::vol(a, b, t[0], t[1]),
        P::vol(a, b, t[1], t[2]),
        P::vol(a, b, t[2], t[0]),
    ];
    !(o.contains(&1) && o.contains(&-1))
}

/// Two closed segments (either may be a point) share a point.
fn seg_seg<P: Pred>(a: P3, b: P3, c: P3, d: P3) -> bool {
    if P::vol(a, b, c, d) != 0 {
        return false;
    }
    let k = hull_axis::<P>(&[a, b, c, d]);
    seg_seg_2d::<P>(
        drop_axis(a, k),
        drop_axis(b, k),
        drop_axis(c, k),
        drop_axis(d, k),
    )
}

fn ends(s: &Shape) -> (P3, P3) {
    match *s {
        Shape::Point(a) => (a, a),
        Shape::Seg(a, b) => (a, b),
        Shape::Tri(t) => (t[0], t[1]),
    }
}

/// Overlap when one triangle lies in the other's plane or either is degenerate. With two
/// non-degenerate triangles this is only called when they are coplanar.
#[cold]
fn general<P: Pred>(p: Tri3, q: Tri3) -> bool {
    match (shape::<P>(p), shape::<P>(q)) {
        (Shape::Tri(p), Shape::Tri(q)) => {
            let k = plane_axis::<P>(&q);
            tri_tri_2d::<P>(&drop3(&p, k), &drop3(&q, k))
        }
        (Shape::Tri(t), s) | (s, Shape::Tri(t)) => {
            let (a, b) = ends(&s);
            seg_tri::<P>(a, b, &t)
        }
        (s, r) => {
            let ((a, b), (c, d)) = (ends(&s), ends(&r));
            seg_seg::<P>(a, b, c, d)
        }
    }
}

/// The hot path of [`guigue_devillers`] in the twin's own arithmetic (SIMD for `f32`).
///
/// The orientation filter is the one of [`pred`] evaluated in `Real`: a determinant of
/// differences is certain when `|det| > 10u·permanent + τ` (`u` the unit roundoff). Underflow
/// cannot fool it: each component of the edge-product permanent is raised by `2·MIN_POSITIVE`,
/// which covers a product that underflowed and was then multiplied by a difference, and `τ =
/// MIN_POSITIVE·2⁻²⁰` covers the last products and sums. Overflow gives an infinite or NaN
/// bound, which decides nothing. Undecided signs go to the `f64` predicates: Shewchuk's, exact
/// for every `f32` input and for `f64` points in range, else rationals.
mod fast {
    use super::pred::{self, Filtered, Pred, Rationals};
    use super::{canonical, general, to_f64x3, Real, Vec3, IS_F32};
    use glam::Vec3Swizzles;

    const C: Real = 10.0 * (Real::EPSILON * 0.5);
    const M_TINY: Real = Real::MIN_POSITIVE * 2.0;
    const TAU: Real = Real::MIN_POSITIVE / 1048576.0;

    /// `(e1 × e2)` and the per-component sums of the absolute values of its products.
    #[inline(always)]
    fn normal(e1: Vec3, e2: Vec3) -> (Vec3, Vec3) {
        let a = e1.yzx() * e2.zxy();
        let b = e1.zxy() * e2.yzx();
        (a - b, a.abs() + b.abs() + Vec3::splat(M_TINY))
    }

    /// The `f64` predicates: Shewchuk's for in-range points, rationals otherwise.
    #[cold]
    fn slow_vol(a: Vec3, b: Vec3, c: Vec3, d: Vec3) -> i8 {
        let (a, b, c, d) = (to_f64x3(a), to_f64x3(b), to_f64x3(c), to_f64x3(d));
        if IS_F32 || [a, b, c, d].iter().all(pred::in_range) {
            Filtered::vol(a, b, c, d)
        } else {
            Rationals::vol(a, b, c, d)
        }
    }

    /// The coplanar and degenerate cases, with the predicates valid for these points.
    #[cold]
    fn general_any(p: [&Vec3; 3], q: [&Vec3; 3]) -> bool {
        let (p, q) = (p.map(|v| to_f64x3(*v)), q.map(|v| to_f64x3(*v)));
        if IS_F32 || p.iter().chain(q.iter()).all(pred::in_range) {
            general::<Filtered>(p, q)
        } else {
            general::<Rationals>(p, q)
        }
    }

    /// Exact sign of `((b − a) × (c − a)) · (d − a)`.
    #[inline(always)]
    pub(super) fn vol(a: Vec3, b: Vec3, c: Vec3, d: Vec3) -> i8 {
        let (n, m) = normal(b - a, c - a);
        let w = d - a;
        let det = w.dot(n);
        let bound = w.abs().dot(m) * C + TAU;
        if det > bound {
            1
        } else if det < -bound {
            -1
        } else {
            slow_vol(a, b, c, d)
        }
    }

    /// Exact signs of the three points `p` against the plane of `q`, as bit masks
    /// `(positive, negative)`: the three determinants are computed side by side, one point
    /// per lane.
    #[inline(always)]
    pub(super) fn plane_masks(q: &[&Vec3; 3], p: &[&Vec3; 3]) -> (u32, u32) {
        let (n, m) = normal(*q[1] - *q[0], *q[2] - *q[0]);
        let dx = Vec3::new(p[0].x, p[1].x, p[2].x) - Vec3::splat(q[0].x);
        let dy = Vec3::new(p[0].y, p[1].y, p[2].y) - Vec3::splat(q[0].y);
        let dz = Vec3::new(p[0].z, p[1].z, p[2].z) - Vec3::splat(q[0].z);
        let det = dx * n.x + dy * n.y + dz * n.z;
        let perm = dx.abs() * m.x + dy.abs() * m.y + dz.abs() * m.z;
        let bound = perm * C + Vec3::splat(TAU);
        let pos = det.cmpgt(bound).bitmask();
        let neg = det.cmplt(-bound).bitmask();
        if pos | neg == 7 {
            return (pos, neg);
        }
        slow_masks(q, p, pos, neg)
    }

    #[cold]
    fn slow_masks(q: &[&Vec3; 3], p: &[&Vec3; 3], mut pos: u32, mut neg: u32) -> (u32, u32) {
        for (i, &&x) in p.iter().enumerate() {
            if (pos | neg) & (1 << i) == 0 {
                match slow_vol(*q[0], *q[1], *q[2], x) {
                    1 => pos |= 1 << i,
                    -1 => neg |= 1 << i,
                    _ => {}
                }
            }
        }
        (pos, neg)
    }

    #[inline(always)]
    fn signs(pos: u32, neg: u32) -> [i8; 3] {
        core::array::from_fn(|i| ((pos >> i) & 1) as i8 - ((neg >> i) & 1) as i8)
    }

    /// The book's test. Why the two determinants decide: for `a ≥ 0 ≥ b` against the plane of
    /// `q` (not both zero) and `c ≥ 0 ≥ d` against the plane of `p`, let `X` be where `a b` meets
    /// `q`'s plane and `Y` where `c d` meets `p`'s plane; both lie on the common line `L` with
    /// direction `u = n_p × n_q`. The determinant is affine in each argument, so moving `b` (or
    /// `a`) to `X` and `d` (or `c`) to `Y` scales it by positive factors, and the moved
    /// determinant is `μ·|u|²·h·((Y − X)·u)` with `μ, h > 0` (the heights of the strictly-off
    /// vertices). So `sign [a, b, c, d] = sign((Y − X)·u)`. In canonical form `p`'s interval on
    /// `L` is `[X(p0 p2), X(p0 p1)]` and `q`'s is `[Y(q0 q1), Y(q0 q2)]`, and they meet iff
    /// `Y(q0 q1) ≤ X(p0 p1)` and `X(p0 p2) ≤ Y(q0 q2)`: the two signs below.
    #[inline(always)]
    pub(super) fn gd(p: [&Vec3; 3], q: [&Vec3; 3]) -> bool {
        let (sp, sn) = plane_masks(&q, &p);
        if sp == 7 || sn == 7 {
            return false;
        }
        if sp | sn == 0 {
            return general_any(p, q);
        }
        let (tp, tn) = plane_masks(&p, &q);
        if tp == 7 || tn == 7 {
            return false;
        }
        if tp | tn == 0 {
            return general_any(p, q);
        }
        let c = canonical(p, q, signs(sp, sn), signs(tp, tn));
        vol(*c.p[0], *c.p[1], *c.q[0], *c.q[1]) <= 0 && vol(*c.p[0], *c.p[2], *c.q[2], *c.q[0]) <= 0
    }
}

/// Guigue–Devillers triangle/triangle overlap test (RTR4 §22.11): true when the closed
/// triangles share a point.
///
/// Each triangle's vertices are classified against the other's plane; if all lie strictly on
/// one side there is no overlap. Otherwise the vertices are reordered so one vertex of each
/// triangle is alone on its side, and two determinants compare the two intervals the
/// triangles cut on the planes' common line (Eq. 22.21). Coplanar triangles are projected
/// onto a coordinate plane on which the projection is one-to-one and tested with the 2D
/// separating-axis theorem on their six edges, each edge test an orientation sign.
///
/// Degenerate input: a zero-area triangle is treated as the point set it is, a segment (the
/// hull of its collinear vertices) or a point, and tested exactly as segment/triangle,
/// segment/segment or point/… with the same predicates, coplanar and collinear placements
/// included. NaN or infinite coordinates give `false`.
///
/// Exact decision: every branch is the sign of an orientation determinant of the input
/// coordinates, computed exactly: first a filter in the twin's own arithmetic (three
/// determinants per SIMD register for `f32`) with a proven bound that also covers underflow,
/// then an `f64` filter, then Shewchuk's adaptive arithmetic, or rationals for `f64`
/// coordinates of magnitude outside `[2^-250, 2^250]`. So the answer agrees with exact
/// arithmetic on every finite input, touching (shared vertex, vertex on face, edge on edge,
/// coplanar contact) included.
pub fn guigue_devillers(a: &Triangle, b: &Triangle) -> bool {
    let finite = a.v0.is_finite()
        && a.v1.is_finite()
        && a.v2.is_finite()
        && b.v0.is_finite()
        && b.v1.is_finite()
        && b.v2.is_finite();
    finite && fast::gd([&a.v0, &a.v1, &a.v2], [&b.v0, &b.v1, &b.v2])
}

impl Overlaps<Triangle> for Triangle {
    /// [`guigue_devillers`] (exact).
    #[inline]
    fn overlaps(&self, other: &Triangle) -> bool {
        guigue_devillers(self, other)
    }
}

// ---------------------------------------------------------------------------------------
// The intersection set.

/// What two intersecting closed triangles share (RTR4 §22.11; see [`intersection`]).
///
/// Degenerate triangles (segments, points) give `Point` or `Segment`; `Coplanar` is only for
/// two non-degenerate triangles in one plane.
#[derive(Clone, Debug, PartialEq)]
pub enum TriangleIntersection {
    /// A single point: the triangles (or degenerate triangles) touch there.
    Point(Vec3),
    /// A segment of positive exact length: the triangles cross (or touch) along it, not in a
    /// common plane, or a degenerate triangle lies along it. The order of its end points is
    /// unspecified.
    Segment(Segment),
    /// Both triangles are non-degenerate and coplanar: their overlap, a convex polygon with
    /// its vertices in boundary order and no repeated or collinear-middle vertex. It has 1
    /// vertex when they touch at a point, 2 when they touch along a segment, 3 to 6 otherwise.
    Coplanar(Vec<Vec3>),
}

#[inline(always)]
fn to_vec3(p: P3) -> Vec3 {
    Vec3::new(p[0] as Real, p[1] as Real, p[2] as Real)
}

/// The point where the edge `a b` (signs `sa`, `sb` against the plane of `plane`) meets it:
/// the vertex itself when it is on the plane.
#[inline(always)]
fn edge_point<P: Pred>(plane: &Tri3, a: P3, b: P3, sa: i8, sb: i8) -> Vec3 {
    if sb == 0 {
        to_vec3(b)
    } else if sa == 0 {
        to_vec3(a)
    } else {
        to_vec3(P::plane_point(plane, a, b))
    }
}

fn intersection_impl<P: Pred>(p: Tri3, q: Tri3) -> Option<TriangleIntersection> {
    let s = P::plane_signs(&q, &p);
    if strict_same(s) {
        return None;
    }
    if s == [0; 3] {
        return general_set::<P>(p, q);
    }
    let t = P::plane_signs(&p, &q);
    if strict_same(t) {
        return None;
    }
    if t == [0; 3] {
        return general_set::<P>(p, q);
    }
    let c = canonical(p, q, s, t);
    // Interval ends on the common line: i = X(p0 p2) ≤ j = X(p0 p1) from p, k = Y(q0 q1) ≤
    // l = Y(q0 q2) from q; [a, b, c, d] has the sign of the later minus the earlier.
    let kj = P::vol(c.p[0], c.p[1], c.q[0], c.q[1]); // sign(k − j)
    let il = P::vol(c.p[0], c.p[2], c.q[2], c.q[0]); // sign(i − l)
    if kj > 0 || il > 0 {
        return None;
    }
    let x = |a: usize, b: usize| edge_point::<P>(&c.q, c.p[a], c.p[b], c.sp[a], c.sp[b]);
    let y = |a: usize, b: usize| edge_point::<P>(&c.p, c.q[a], c.q[b], c.tq[a], c.tq[b]);
    // Two representations of one point (an edge of p and an edge of q): a vertex on the other
    // plane is taken exactly, whichever triangle it belongs to.
    let either = |(a, b): (usize, usize), (d, e): (usize, usize)| {
        let vertex = |t: &Tri3, s: &[i8; 3]| {
            if s[b] == 0 {
                Some(t[b])
            } else if s[a] == 0 {
                Some(t[a])
            } else {
                None
            }
        };
        let on_q = if c.tq[e] == 0 {
            Some(c.q[e])
        } else if c.tq[d] == 0 {
            Some(c.q[d])
        } else {
            None
        };
        match vertex(&c.p, &c.sp).or(on_q) {
            Some(v) => to_vec3(v),
            None => x(a, b),
        }
    };
    // The overlap [max(i, k), min(j, l)] is a single point iff i = j, k = l, k = j or i = l.
    if c.sp[0] == 0 {
        return Some(TriangleIntersection::Point(to_vec3(c.p[0])));
    }
    if c.tq[0] == 0 {
        return Some(TriangleIntersection::Point(to_vec3(c.q[0])));
    }
    if kj == 0 {
        return Some(TriangleIntersection::Point(either((0, 1), (0, 1))));
    }
    if il == 0 {
        return Some(TriangleIntersection::Point(either((0, 2), (0, 2))));
    }
    let lo = match P::vol(c.p[0], c.p[2], c.q[0], c.q[1]) {
        1 => y(0, 1), // k > i
        -1 => x(0, 2),
        _ => either((0, 2), (0, 1)),
    };
    let hi = match P::vol(c.p[0], c.p[1], c.q[0], c.q[2]) {
        1 => x(0, 1), // l > j
        -1 => y(0, 2),
        _ => either((0, 1), (0, 2)),
    };
    Some(TriangleIntersection::Segment(Segment { a: lo, b: hi }))
}

/// Exact constructions in rationals for the coplanar and degenerate cases.
mod sets {
    use super::pred::q::{self, Q3};
    use super::{to_vec3, TriangleIntersection, P3};
    use crate::exact::Rational;
    use num_traits::{One, Zero};

    fn point_or_segment(a: &Q3, b: &Q3) -> TriangleIntersection {
        if a == b {
            TriangleIntersection::Point(to_vec3(q::to_p3(a)))
        } else {
            TriangleIntersection::Segment(super::Segment {
                a: to_vec3(q::to_p3(a)),
                b: to_vec3(q::to_p3(b)),
            })
        }
    }

    /// The three inner-side functions of a non-degenerate triangle's edges within its
    /// plane: `side_i(x) = (x − t_i) · m_i ≥ 0` inside, `m_i = n × (t_i+1 − t_i)`.
    fn sides(t: &[Q3; 3]) -> [(Q3, Q3); 3] {
        let n = q::cross(&q::sub(&t[1], &t[0]), &q::sub(&t[2], &t[0]));
        core::array::from_fn(|i| {
            let e = q::sub(&t[(i + 1) % 3], &t[i]);
            (t[i].clone(), q::cross(&n, &e))
        })
    }

    fn side(s: &(Q3, Q3), x: &Q3) -> Rational {
        q::dot(&q::sub(x, &s.0), &s.1)
    }

    /// The closed segment (or point) `a b` against the closed non-degenerate triangle `t`.
    pub(super) fn seg_tri(a: P3, b: P3, t: &[P3; 3]) -> Option<TriangleIntersection> {
        let (a, b) = (q::q3(a), q::q3(b));
        let t = t.map(q::q3);
        let n = q::cross(&q::sub(&t[1], &t[0]), &q::sub(&t[2], &t[0]));
        let da = q::dot(&n, &q::sub(&a, &t[0]));
        let db = q::dot(&n, &q::sub(&b, &t[0]));
        if q::sgn(&da) * q::sgn(&db) > 0 {
            return None;
        }
        let sd = sides(&t);
        if da.is_zero() && db.is_zero() {
            let (mut lo, mut hi) = (Rational::zero(), Rational::one());
            for s in &sd {
                let (fa, fb) = (side(s, &a), side(s, &b));
                let (na, nb) = (q::sgn(&fa) < 0, q::sgn(&fb) < 0);
                if na && nb {
                    return None;
                }
                if na || nb {
                    let r = &fa / (&fa - &fb);
                    if na && r > lo {
                        lo = r;
                    } else if nb && r < hi {
                        hi = r;
                    }
                }
            }
            if lo > hi {
                return None;
            }
            return Some(point_or_segment(
                &q::lerp(&a, &b, &lo),
                &q::lerp(&a, &b, &hi),
            ));
        }
        let x = q::lerp(&a, &b, &(&da / (&da - &db)));
        if sd.iter().all(|s| q::sgn(&side(s, &x)) >= 0) {
            Some(TriangleIntersection::Point(to_vec3(q::to_p3(&x))))
        } else {
            None
        }
    }

    /// Two closed segments (either may be a point).
    pub(super) fn seg_seg(a: P3, b: P3, c: P3, d: P3) -> Option<TriangleIntersection> {
        let (a, b, c, d) = (q::q3(a), q::q3(b), q::q3(c), q::q3(d));
        let u = q::sub(&b, &a);
        let v = q::sub(&d, &c);
        let zero3 = |x: &Q3| x.iter().all(|c| c.is_zero());
        // A point against a segment (or a point).
        let point_on = |x: &Q3, c: &Q3, v: &Q3| -> bool {
            let w = q::sub(x, c);
            if zero3(v) {
                return zero3(&w);
            }
            let t = q::dot(&w, v);
            zero3(&q::cross(&w, v)) && q::sgn(&t) >= 0 && t <= q::dot(v, v)
        };
        if zero3(&u) {
            return point_on(&a, &c, &v).then(|| point_or_segment(&a, &a));
        }
        if zero3(&v) {
            return point_on(&c, &a, &u).then(|| point_or_segment(&c, &c));
        }
        let w = q::sub(&c, &a);
        let uv = q::cross(&u, &v);
        if !zero3(&uv) {
            if !q::dot(&w, &uv).is_zero() {
                return None;
            }
            // a + s u = c + t v.
            let nn = q::dot(&uv, &uv);
            let s = q::dot(&q::cross(&w, &v), &uv) / &nn;
            let t = q::dot(&q::cross(&w, &u), &uv) / &nn;
            let unit = |x: &Rational| q::sgn(x) >= 0 && *x <= Rational::one();
            return (unit(&s) && unit(&t))
                .then(|| point_or_segment(&q::lerp(&a, &b, &s), &q::lerp(&a, &b, &s)));
        }
        if !zero3(&q::cross(&w, &u)) {
            return None; // parallel, not collinear
        }
        let uu = q::dot(&u, &u);
        let sc = q::dot(&w, &u) / &uu;
        let sd = q::dot(&q::sub(&d, &a), &u) / &uu;
        let (mn, mx) = if sc <= sd { (sc, sd) } else { (sd, sc) };
        let lo = if mn > Rational::zero() {
            mn
        } else {
            Rational::zero()
        };
        let hi = if mx < Rational::one() {
            mx
        } else {
            Rational::one()
        };
        (lo <= hi).then(|| point_or_segment(&q::lerp(&a, &b, &lo), &q::lerp(&a, &b, &hi)))
    }

    /// Two coplanar non-degenerate triangles: `p` clipped by the edges of `q`
    /// (Sutherland–Hodgman in rationals), then reduced to its strictly convex hull.
    pub(super) fn coplanar(p: &[P3; 3], qt: &[P3; 3], k: usize) -> Option<TriangleIntersection> {
        let qt = qt.map(q::q3);
        let mut poly: Vec<Q3> = p.iter().map(|&x| q::q3(x)).collect();
        for s in &sides(&qt) {
            let mut out = Vec::with_capacity(poly.len() + 1);
            for i in 0..poly.len() {
                let cur = &poly[i];
                let prev = &poly[(i + poly.len() - 1) % poly.len()];
                let (fc, fp) = (side(s, cur), side(s, prev));
                let (ic, ip) = (q::sgn(&fc) >= 0, q::sgn(&fp) >= 0);
                if ic != ip && !fc.is_zero() && !fp.is_zero() {
                    out.push(q::lerp(prev, cur, &(&fp / (&fp - &fc))));
                }
                if ic {
                    out.push(cur.clone());
                }
            }
            poly = out;
            if poly.is_empty() {
                return None;
            }
        }
        let hull = hull_2d(poly, k);
        Some(TriangleIntersection::Coplanar(
            hull.iter().map(|x| to_vec3(q::to_p3(x))).collect(),
        ))
    }

    /// Andrew's monotone chain on the coordinates other than `k`: the strictly convex hull,
    /// in boundary order.
    fn hull_2d(mut pts: Vec<Q3>, k: usize) -> Vec<Q3> {
        let (i, j) = ((k + 1) % 3, (k + 2) % 3);
        pts.sort_by(|a, b| (&a[i], &a[j]).cmp(&(&b[i], &b[j])));
        pts.dedup();
        if pts.len() <= 2 {
            return pts;
        }
        let turn = |o: &Q3, a: &Q3, b: &Q3| -> i8 {
            q::sgn(&((&a[i] - &o[i]) * (&b[j] - &o[j]) - (&a[j] - &o[j]) * (&b[i] - &o[i])))
        };
        let mut h: Vec<Q3> = Vec::with_capacity(2 * pts.len());
        let chain = |h: &mut Vec<Q3>, x: &Q3, start: usize| {
            while h.len() >= start + 2 && turn(&h[h.len() - 2], &h[h.len() - 1], x) <= 0 {
                h.pop();
            }
            h.push(x.clone());
        };
        for x in pts.iter() {
            chain(&mut h, x, 0);
        }
        h.pop();
        let start = h.len();
        for x in pts.iter().rev() {
            chain(&mut h, x, start);
        }
        h.pop();
        h
    }
}

#[cold]
fn general_set<P: Pred>(p: Tri3, q: Tri3) -> Option<TriangleIntersection> {
    match (shape::<P>(p), shape::<P>(q)) {
        (Shape::Tri(p), Shape::Tri(q)) => {
            let k = plane_axis::<P>(&q);
            sets::coplanar(&p, &q, k)
        }
        (Shape::Tri(t), s) | (s, Shape::Tri(t)) => {
            let (a, b) = ends(&s);
            sets::seg_tri(a, b, &t)
        }
        (s, r) => {
            let ((a, b), (c, d)) = (ends(&s), ends(&r));
            sets::seg_seg(a, b, c, d)
        }
    }
}

/// The set two closed triangles share (RTR4 §22.11, "the actual line segment of
/// intersection"), or `None` when they are disjoint.
///
/// Non-coplanar triangles meet in a [`TriangleIntersection::Segment`] or a
/// [`TriangleIntersection::Point`] on the planes' common line, found with the same canonical
/// ordering as [`guigue_devillers`]: the overlap of the two intervals runs from the later of
/// the two interval starts to the earlier of the two ends, each end the point where an edge of
/// one triangle crosses the other's plane, and which end is later is one more determinant.
/// Coplanar non-degenerate triangles give [`TriangleIntersection::Coplanar`] with their
/// overlap polygon. A degenerate triangle (a segment or point) gives the point or segment it
/// shares with the other.
///
/// Exactness: the decisions (`None` or not, which variant, which vertex or edge makes each
/// end) are exact, with the predicates of [`guigue_devillers`], so `intersection(a, b)` is
/// `None` exactly when `guigue_devillers(a, b)` is false, and a touching contact is a `Point`.
/// Coordinates: an end that is a vertex is that vertex, exactly. An end on edge `e0 e1` is
/// `e0 + t·(e1 − e0)` with `t = s0/(s0 − s1)` from the two signed volumes of the edge's end
/// points against the other plane, evaluated in `f64`; each volume has absolute error at most
/// `E = 10·2⁻⁵³·permanent`, so `|t̃ − t| ≤ 2·(E0 + E1)/(|s0| + |s1|) + 3·2⁻⁵³` and the point is
/// off by at most `|t̃ − t|·|e1 − e0|`, plus the rounding of that `f64` expression (at most
/// `3·2⁻⁵³·max(|e0|, |e1|)` per coordinate) and of the final conversion to `Real` (half an
/// ulp). The error grows as the edge turns parallel to the other plane, where the
/// crossing point is ill-conditioned; the point always lies on its edge up to that rounding.
/// Coplanar polygons and degenerate cases are constructed in exact rationals and each
/// coordinate is then rounded once to `f64` and once to `Real` (within one ulp). `f64`
/// inputs of magnitude outside `[2^-250, 2^250]` are computed in rationals throughout.
/// NaN or infinite coordinates give `None`.
pub fn intersection(a: &Triangle, b: &Triangle) -> Option<TriangleIntersection> {
    let (p, q) = inputs(a, b)?;
    if filtered_ok(&p, &q) {
        intersection_impl::<Filtered>(p, q)
    } else {
        intersection_impl::<Rationals>(p, q)
    }
}

// ---------------------------------------------------------------------------------------
// Möller's interval-overlap test (float).

mod fl {
    use super::{P2, P3};

    #[inline(always)]
    pub(super) fn sub(a: P3, b: P3) -> P3 {
        [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
    }
    #[inline(always)]
    pub(super) fn dot(a: P3, b: P3) -> f64 {
        a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
    }
    #[inline(always)]
    pub(super) fn cross(a: P3, b: P3) -> P3 {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    }

    /// One triangle's interval on the common line, scaled to avoid divisions (Möller's
    /// "no division" form): the ends are `a + b/x0` and `a + c/x1`. `None` when all three
    /// distances are zero (coplanar).
    #[inline(always)]
    pub(super) fn interval(vv: P3, d: P3) -> Option<(f64, f64, f64, f64, f64)> {
        let (d0d1, d0d2) = (d[0] * d[1], d[0] * d[2]);
        let alone = |i: usize, j: usize, k: usize| {
            Some((
                vv[i],
                (vv[j] - vv[i]) * d[i],
                (vv[k] - vv[i]) * d[i],
                d[i] - d[j],
                d[i] - d[k],
            ))
        };
        if d0d1 > 0.0 {
            alone(2, 0, 1)
        } else if d0d2 > 0.0 {
            alone(1, 0, 2)
        } else if d[1] * d[2] > 0.0 || d[0] != 0.0 {
            alone(0, 1, 2)
        } else if d[1] != 0.0 {
            alone(1, 0, 2)
        } else if d[2] != 0.0 {
            alone(2, 0, 1)
        } else {
            None
        }
    }

    #[inline(always)]
    fn orient(a: P2, b: P2, c: P2) -> f64 {
        (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
    }

    fn sgn(x: f64) -> i8 {
        (x > 0.0) as i8 - (x < 0.0) as i8
    }

    fn seg_seg(a: P2, b: P2, c: P2, d: P2) -> bool {
        let (o1, o2) = (sgn(orient(a, b, c)), sgn(orient(a, b, d)));
        let (o3, o4) = (sgn(orient(c, d, a)), sgn(orient(c, d, b)));
        if o1 * o2 < 0 && o3 * o4 < 0 {
            return true;
        }
        let on = |a: P2, b: P2, c: P2| {
            a[0].min(b[0]) <= c[0]
                && c[0] <= a[0].max(b[0])
                && a[1].min(b[1]) <= c[1]
                && c[1] <= a[1].max(b[1])
        };
        (o1 == 0 && on(a, b, c))
            || (o2 == 0 && on(a, b, d))
            || (o3 == 0 && on(c, d, a))
            || (o4 == 0 && on(c, d, b))
    }

    fn inside(x: P2, t: &[P2; 3]) -> bool {
        let s = [
            orient(t[0], t[1], x),
            orient(t[1], t[2], x),
            orient(t[2], t[0], x),
        ];
        s.iter().all(|&v| v >= 0.0) || s.iter().all(|&v| v <= 0.0)
    }

    /// The book's coplanar test, in floating point: closed edges against closed edges, then
    /// one vertex of each triangle inside the other.
    pub(super) fn coplanar(p: &[P3; 3], q: &[P3; 3], n: P3) -> bool {
        let an = [n[0].abs(), n[1].abs(), n[2].abs()];
        let k = if an[0] >= an[1] && an[0] >= an[2] {
            0
        } else if an[1] >= an[2] {
            1
        } else {
            2
        };
        let pr = |t: &[P3; 3]| t.map(|v| super::drop_axis(v, k));
        let (a, b) = (pr(p), pr(q));
        for i in 0..3 {
            for j in 0..3 {
                if seg_seg(a[i], a[(i + 1) % 3], b[j], b[(j + 1) % 3]) {
                    return true;
                }
            }
        }
        inside(a[0], &b) || inside(b[0], &a)
    }
}

/// Möller's interval-overlap triangle/triangle test (1997, the "no division" form; RTR4
/// §22.11 mentions it beside Guigue–Devillers): true when the closed triangles are found to
/// share a point.
///
/// The vertices of each triangle are classified by their signed distances to the other's
/// plane; if neither triangle is strictly on one side, the two intervals the triangles cut
/// on the planes' common line are computed, projected on the line direction's largest axis
/// and scaled by the common positive or negative product of denominators so no division is
/// needed, and compared. Coplanar triangles (all distances exactly zero) take the book's 2D
/// test: closed edges against closed edges, then a vertex of each inside the other.
///
/// Degenerate input: an exactly zero normal (a zero-area triangle with exactly zero cross
/// product) is passed to [`guigue_devillers`], which is exact; NaN or infinite coordinates give
/// `false`.
///
/// Not exact, and not conservative in either direction: it is evaluated in `f64` (the `f32`
/// twin converts exactly) with no epsilon. Each plane distance `n·p + d` carries an absolute
/// error of at most `γ₈·(|n|·|p| + |d|)` (`γ₈ ≈ 8·2⁻⁵³`) and each scaled interval end a
/// relative error of at most about `16·2⁻⁵³`; a decision whose deciding quantity is within
/// those bounds of zero (vertices on or near the other's plane, interval ends that touch) may
/// go either way. It is exact whenever every intermediate value is representable, as for small
/// coordinates on a coarse dyadic grid. Use [`guigue_devillers`] where touching matters.
pub fn moller(a: &Triangle, b: &Triangle) -> bool {
    let Some((u, v)) = inputs(a, b) else {
        return false;
    };
    let n2 = fl::cross(fl::sub(v[1], v[0]), fl::sub(v[2], v[0]));
    let d2 = -fl::dot(n2, v[0]);
    let du = u.map(|p| fl::dot(n2, p) + d2);
    if du[0] * du[1] > 0.0 && du[0] * du[2] > 0.0 {
        return false;
    }
    let n1 = fl::cross(fl::sub(u[1], u[0]), fl::sub(u[2], u[0]));
    let d1 = -fl::dot(n1, u[0]);
    let dv = v.map(|p| fl::dot(n1, p) + d1);
    if dv[0] * dv[1] > 0.0 && dv[0] * dv[2] > 0.0 {
        return false;
    }
    if n1 == [0.0; 3] || n2 == [0.0; 3] {
        return guigue_devillers(a, b);
    }
    let dd = fl::cross(n1, n2);
    let ad = dd.map(f64::abs);
    let k = if ad[0] >= ad[1] && ad[0] >= ad[2] {
        0
    } else if ad[1] >= ad[2] {
        1
    } else {
        2
    };
    let up = u.map(|p| p[k]);
    let vp = v.map(|p| p[k]);
    let (Some((a1, b1, c1, x0, x1)), Some((a2, b2, c2, y0, y1))) =
        (fl::interval(up, du), fl::interval(vp, dv))
    else {
        return fl::coplanar(&u, &v, n1);
    };
    let (xx, yy) = (x0 * x1, y0 * y1);
    let xxyy = xx * yy;
    let t = a1 * xxyy;
    let (mut i0, mut i1) = (t + b1 * x1 * yy, t + c1 * x0 * yy);
    let t = a2 * xxyy;
    let (mut j0, mut j1) = (t + b2 * xx * y1, t + c2 * xx * y0);
    if i0 > i1 {
        core::mem::swap(&mut i0, &mut i1);
    }
    if j0 > j1 {
        core::mem::swap(&mut j0, &mut j1);
    }
    !(i1 < j0 || j1 < i0)
}
