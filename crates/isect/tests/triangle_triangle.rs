//! Triangle/triangle (RTR4 §22.11): `guigue_devillers` must agree with the exact rational
//! reference on every case (random, grid, coarse, constructed contacts, degenerate, extreme
//! scales); `intersection` must make the same decision and return a set whose points match
//! the reference's exact intersection within the documented bound.
mod support;

use proptest::prelude::*;
use support::gen;
use support::q::*;
use support::ref_triangle_triangle as r;

type V3 = [f64; 3];
type Tri = [V3; 3];

/// A triangle with all vertices from one regime.
fn tri_grid() -> impl Strategy<Value = Tri> {
    [gen::vec3_grid(), gen::vec3_grid(), gen::vec3_grid()]
}
fn tri_coarse() -> impl Strategy<Value = Tri> {
    [gen::vec3_coarse(), gen::vec3_coarse(), gen::vec3_coarse()]
}
fn tri_random() -> impl Strategy<Value = Tri> {
    [gen::vec3_random(), gen::vec3_random(), gen::vec3_random()]
}
fn tri_int() -> impl Strategy<Value = Tri> {
    let c = || (-2i32..=2).prop_map(|k| k as f64);
    [[c(), c(), c()], [c(), c(), c()], [c(), c(), c()]]
}
fn tri_any() -> impl Strategy<Value = Tri> {
    prop_oneof![tri_grid(), tri_coarse(), tri_random()]
}

fn lerp(a: V3, b: V3, t: f64) -> V3 {
    [
        a[0] + (b[0] - a[0]) * t,
        a[1] + (b[1] - a[1]) * t,
        a[2] + (b[2] - a[2]) * t,
    ]
}

/// `t0 + α (t1 − t0) + β (t2 − t0)` (exact for grid input and quarter weights).
fn affine(t: &Tri, al: f64, be: f64) -> V3 {
    core::array::from_fn(|i| t[0][i] + al * (t[1][i] - t[0][i]) + be * (t[2][i] - t[0][i]))
}

fn weight() -> impl Strategy<Value = f64> {
    (-4i32..=8).prop_map(|k| k as f64 / 4.0)
}

/// Pairs built to touch or nearly touch: shared vertex, shared edge, vertex on the other's
/// face or edge, coplanar (overlapping, touching or apart), degenerate triangles.
fn pair_constructed() -> impl Strategy<Value = (Tri, Tri)> {
    let base = prop_oneof![tri_grid(), tri_coarse()];
    (
        base,
        tri_grid(),
        0usize..3,
        0usize..10,
        [weight(), weight(), weight(), weight(), weight(), weight()],
    )
        .prop_map(|(t1, t2, k, kind, w)| {
            let mut t2 = t2;
            let mut t1 = t1;
            match kind {
                0 => t2[0] = t1[k],
                1 => {
                    t2[0] = t1[k];
                    t2[1] = t1[(k + 1) % 3];
                }
                2 => t2[0] = affine(&t1, 0.25, 0.5),
                3 => t2[0] = lerp(t1[k], t1[(k + 1) % 3], 0.5),
                4 => {
                    t2 = [
                        affine(&t1, w[0], w[1]),
                        affine(&t1, w[2], w[3]),
                        affine(&t1, w[4], w[5]),
                    ]
                }
                5 => {
                    // Coplanar, sharing the edge t1[k] t1[k+1] or touching it.
                    t2 = [t1[k], t1[(k + 1) % 3], affine(&t1, w[0], -w[1].abs())];
                }
                6 => t1[2] = lerp(t1[0], t1[1], w[0]),
                7 => {
                    t1[1] = t1[0];
                    t1[2] = t1[0];
                    t2[2] = lerp(t2[0], t2[1], w[1]);
                }
                8 => {
                    t1[2] = lerp(t1[0], t1[1], w[0]);
                    t2 = [
                        affine(&t1, w[1], 0.0),
                        affine(&t1, w[2], 0.0),
                        affine(&t1, w[3], 0.0),
                    ];
                }
                _ => {
                    // A vertex of t2 on the plane of t1, the others on one side.
                    t2[0] = affine(&t1, w[0], w[1]);
                }
            }
            (t1, t2)
        })
}

fn scaled(p: (Tri, Tri), s: f64) -> (Tri, Tri) {
    let f = |t: Tri| t.map(|v| v.map(|x| x * s));
    (f(p.0), f(p.1))
}

/// Squared distance of an f64 point from an exact one, as f64.
fn d2(a: V3, b: &Q3) -> f64 {
    dist2(&q3(a), b)
}
fn dist2(a: &Q3, b: &Q3) -> f64 {
    r::dist2(a, b)
}

/// The documented coordinate bound for the crossing points, evaluated for every edge that
/// crosses the other triangle's plane (the end point came from one of them).
fn crossing_bound(t1: &Tri, t2: &Tri) -> f64 {
    let u = f64::EPSILON / 2.0;
    let mut worst = 0.0f64;
    for (s, t) in [(t1, t2), (t2, t1)] {
        let qt = r::tri(*t);
        let n = r::normal(&qt);
        let e1 = [t[1][0] - t[0][0], t[1][1] - t[0][1], t[1][2] - t[0][2]];
        let e2 = [t[2][0] - t[0][0], t[2][1] - t[0][1], t[2][2] - t[0][2]];
        let m = [
            (e1[1] * e2[2]).abs() + (e1[2] * e2[1]).abs(),
            (e1[2] * e2[0]).abs() + (e1[0] * e2[2]).abs(),
            (e1[0] * e2[1]).abs() + (e1[1] * e2[0]).abs(),
        ];
        let side = |x: V3| {
            let exact = to_f64(&dot(&n, &sub(&q3(x), &qt[0])));
            let perm: f64 = (0..3).map(|i| (x[i] - t[0][i]).abs() * m[i]).sum();
            (exact, 10.0 * u * perm * 1.01)
        };
        for i in 0..3 {
            let (a, b) = (s[i], s[(i + 1) % 3]);
            let ((sa, ea), (sb, eb)) = (side(a), side(b));
            if sa * sb <= 0.0 && (sa != 0.0 || sb != 0.0) {
                let len = (0..3).map(|k| (b[k] - a[k]).abs()).fold(0.0, f64::max);
                let dt = 2.0 * (ea + eb) / (sa.abs() + sb.abs()) + 3.0 * u;
                worst = worst.max(len * dt.min(1.0) * 2.0);
            }
        }
    }
    worst
}

macro_rules! twin {
    ($m:ident, $T:ident) => {
        mod $m {
            use super::*;
            use isect::$T::geom::Triangle;
            use isect::$T::query::triangle_triangle::{
                guigue_devillers, intersection, moller, TriangleIntersection,
            };
            use isect::$T::query::Overlaps;
            use isect::$T::{Real, Vec3};

            fn tri(t: &Tri) -> Triangle {
                let v = |a: V3| Vec3::new(a[0] as Real, a[1] as Real, a[2] as Real);
                Triangle {
                    v0: v(t[0]),
                    v1: v(t[1]),
                    v2: v(t[2]),
                }
            }
            fn back(t: &Triangle) -> Tri {
                let b = |v: Vec3| [v.x as f64, v.y as f64, v.z as f64];
                [b(t.v0), b(t.v1), b(t.v2)]
            }
            fn f(v: Vec3) -> V3 {
                [v.x as f64, v.y as f64, v.z as f64]
            }

            /// Every vertex order of both triangles, both argument orders.
            fn all_orders(a: &Triangle, b: &Triangle) -> Vec<(Triangle, Triangle)> {
                let perms = |t: &Triangle| {
                    let v = t.vertices();
                    [
                        [0, 1, 2],
                        [1, 2, 0],
                        [2, 0, 1],
                        [0, 2, 1],
                        [2, 1, 0],
                        [1, 0, 2],
                    ]
                    .map(|p| Triangle {
                        v0: v[p[0]],
                        v1: v[p[1]],
                        v2: v[p[2]],
                    })
                };
                let (pa, pb) = (perms(a), perms(b));
                let mut out = Vec::new();
                for i in 0..6 {
                    out.push((pa[i], pb[(i * 5 + 1) % 6]));
                    out.push((pb[i], pa[(i + 2) % 6]));
                }
                out
            }

            /// The full check of one pair: decision, symmetric orders, intersection set.
            fn check(t1: &Tri, t2: &Tri) -> Result<(), TestCaseError> {
                let (a, b) = (tri(t1), tri(t2));
                let (t1, t2) = (back(&a), back(&b));
                let (q1, q2) = (r::tri(t1), r::tri(t2));
                let want = r::overlap(&q1, &q2);
                prop_assert_eq!(guigue_devillers(&a, &b), want, "{:?} {:?}", t1, t2);
                prop_assert_eq!(a.overlaps(&b), want);
                for (x, y) in all_orders(&a, &b) {
                    prop_assert_eq!(guigue_devillers(&x, &y), want, "order {:?} {:?}", x, y);
                }
                // Moller is conservative-free float: only check it on exact (grid) data below.
                let _ = moller(&a, &b);
                check_set(&t1, &t2, intersection(&a, &b), want)
            }

            fn check_set(
                t1: &Tri,
                t2: &Tri,
                got: Option<TriangleIntersection>,
                want: bool,
            ) -> Result<(), TestCaseError> {
                let (q1, q2) = (r::tri(*t1), r::tri(*t2));
                prop_assert_eq!(got.is_some(), want, "intersection decision");
                let Some(got) = got else { return Ok(()) };
                let pts = r::points(&q1, &q2);
                let scale = t1
                    .iter()
                    .chain(t2.iter())
                    .flat_map(|v| v.iter())
                    .fold(0.0f64, |m, x| m.max(x.abs()));
                let round = 2.0 * (Real::EPSILON as f64) * scale + 1e-300;
                let cop = r::coplanar(&q1, &q2);
                let degenerate = r::is_degenerate(&q1) || r::is_degenerate(&q2);
                let beta = if cop || degenerate {
                    round
                } else {
                    round + crossing_bound(t1, t2)
                };
                let b2 = beta * beta;
                let vertices: Vec<V3> = t1.iter().chain(t2.iter()).copied().collect();
                match got {
                    TriangleIntersection::Point(p) => {
                        prop_assert!(!cop, "point for coplanar pair");
                        let (e0, e1) = r::extremes(&pts);
                        prop_assert!(e0 == e1, "Point but exact set is a segment");
                        prop_assert!(d2(f(p), &e0) <= b2, "point off by {}", d2(f(p), &e0).sqrt());
                        if vertices.iter().any(|v| q3(*v) == e0) {
                            prop_assert!(q3(f(p)) == e0, "vertex point {:?} not exact", p);
                        }
                    }
                    TriangleIntersection::Segment(s) => {
                        prop_assert!(!cop, "segment for coplanar pair");
                        let (e0, e1) = r::extremes(&pts);
                        prop_assert!(e0 != e1, "Segment but exact set is a point");
                        let (a, b) = (f(s.a), f(s.b));
                        // Each way of matching the returned ends to the exact ones: within
                        // the bound, and an exact end that is an input vertex is returned
                        // exactly. On a segment shorter than the rounding bound the nearer
                        // match need not be the right one, so either may pass.
                        let is_vertex = |e: &Q3| vertices.iter().any(|v| q3(*v) == *e);
                        let fits = |m0: V3, m1: V3| -> Result<(), String> {
                            let err = d2(m0, &e0).max(d2(m1, &e1));
                            if err > b2 {
                                return Err(format!("segment off by {} > {}", err.sqrt(), beta));
                            }
                            for (m, e) in [(m0, &e0), (m1, &e1)] {
                                if is_vertex(e) && q3(m) != *e {
                                    return Err(format!("vertex end {:?} not exact", m));
                                }
                            }
                            Ok(())
                        };
                        if let (Err(x), Err(_)) = (fits(a, b), fits(b, a)) {
                            return Err(TestCaseError::fail(x));
                        }
                    }
                    TriangleIntersection::Coplanar(poly) => {
                        prop_assert!(cop, "Coplanar for a non-coplanar pair");
                        let h = r::hull(&pts, &r::normal(&q2));
                        prop_assert_eq!(poly.len(), h.len(), "{:?} vs {:?}", poly, h);
                        let n = h.len();
                        let fits = (0..n).any(|o| {
                            [1usize, n - 1].iter().any(|&dir| {
                                (0..n).all(|i| d2(f(poly[i]), &h[(o + dir * i) % n]) <= b2)
                            })
                        });
                        prop_assert!(fits, "polygon {:?} vs hull {:?}", poly, h);
                    }
                }
                Ok(())
            }

            /// Two pairs found by `exact_on_huge_and_tiny`: at the `1e-20` scale the rounded
            /// inputs make the exact set a segment shorter than the rounding bound, from an
            /// input vertex (returned exactly) to a computed end a rounding away from it. The
            /// check must match the ends by exactness, not by nearness alone.
            #[test]
            fn tiny_segment_from_a_vertex() {
                let pairs: [(Tri, Tri); 2] = [
                    (
                        [[-0.5, -1.0, -1.0], [1.0, 0.5, 1.0], [1.75, 1.25, 2.0]],
                        [
                            [1.0, 0.5, 1.0],
                            [-1.625, -2.125, -2.5],
                            [-1.25, -1.75, -2.0],
                        ],
                    ),
                    (
                        [[-2.0, -2.0, 1.5], [-2.0, 0.0, 1.5], [-2.0, 0.5, 1.0]],
                        [[-2.0, -0.75, 1.25], [0.0, 0.0, 0.0], [-3.5, 0.0, -2.0]],
                    ),
                ];
                for p in pairs {
                    for s in [1.0, 1e-20, 1e20] {
                        let (t1, t2) = super::scaled(p, s);
                        if let Err(e) = check(&t1, &t2) {
                            panic!("scale {s}: {e}");
                        }
                    }
                }
            }

            proptest! {
                #![proptest_config(ProptestConfig::with_cases(400))]

                #[test]
                fn exact_on_random(t1 in tri_random(), t2 in tri_random()) {
                    check(&t1, &t2)?;
                }

                #[test]
                fn exact_on_grid(t1 in tri_grid(), t2 in tri_grid()) {
                    check(&t1, &t2)?;
                }

                #[test]
                fn exact_on_coarse(t1 in tri_coarse(), t2 in tri_coarse()) {
                    check(&t1, &t2)?;
                }

                #[test]
                fn exact_on_mixed(t1 in tri_any(), t2 in tri_any()) {
                    check(&t1, &t2)?;
                }

                #[test]
                fn exact_on_contacts(p in pair_constructed()) {
                    check(&p.0, &p.1)?;
                }

                #[test]
                fn exact_on_huge_and_tiny(p in pair_constructed(), big in any::<bool>()) {
                    let s = if big { 1e20 } else { 1e-20 };
                    let (t1, t2) = scaled(p, s);
                    check(&t1, &t2)?;
                }

                #[test]
                fn moller_exact_on_small_integers(t1 in tri_int(), t2 in tri_int()) {
                    // Integer coordinates in [-2, 2]: every intermediate value of Moller's
                    // f64 evaluation is an integer below 2^45, so it is exact, and it must
                    // then agree with the reference (non-degenerate pairs; touching included).
                    let (a, b) = (tri(&t1), tri(&t2));
                    let (q1, q2) = (r::tri(t1), r::tri(t2));
                    if !r::is_degenerate(&q1) && !r::is_degenerate(&q2) {
                        prop_assert_eq!(moller(&a, &b), r::overlap(&q1, &q2), "{:?} {:?}", t1, t2);
                    }
                }

                #[test]
                fn moller_agrees_on_random(t1 in tri_random(), t2 in tri_random()) {
                    // Random f32 coordinates are far from contact at f64 precision.
                    let (a, b) = (tri(&t1), tri(&t2));
                    prop_assert_eq!(moller(&a, &b), r::overlap(&r::tri(t1), &r::tri(t2)));
                }
            }

            #[test]
            fn hand_cases() {
                let t = |a: V3, b: V3, c: V3| tri(&[a, b, c]);
                let base = t([0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]);
                // Crossing.
                let cross = t([0.2, 0.2, -1.0], [0.2, 0.2, 1.0], [3.0, 3.0, 0.0]);
                assert!(guigue_devillers(&base, &cross));
                match intersection(&base, &cross) {
                    Some(TriangleIntersection::Segment(s)) => {
                        assert!(s.a.z.abs() < 1e-6 && s.b.z.abs() < 1e-6);
                    }
                    other => panic!("{other:?}"),
                }
                // Vertex on face: a point.
                let poke = t([0.25, 0.25, 0.0], [0.0, 0.0, 1.0], [1.0, 1.0, 1.0]);
                assert!(guigue_devillers(&base, &poke));
                assert_eq!(
                    intersection(&base, &poke),
                    Some(TriangleIntersection::Point(Vec3::new(0.25, 0.25, 0.0)))
                );
                // Just above: no contact.
                let above = t([0.25, 0.25, 1e-30], [0.0, 0.0, 1.0], [1.0, 1.0, 1.0]);
                assert!(!guigue_devillers(&base, &above));
                assert_eq!(intersection(&base, &above), None);
                // Shared edge, coplanar, on opposite sides: touch along the edge.
                let mirror = t([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [1.0, 1.0, 0.0]);
                assert!(guigue_devillers(&base, &mirror));
                match intersection(&base, &mirror) {
                    Some(TriangleIntersection::Coplanar(p)) => assert_eq!(p.len(), 2),
                    other => panic!("{other:?}"),
                }
                // Coplanar, apart.
                let apart = t([1.0, 0.5, 0.0], [2.0, 0.5, 0.0], [1.0, 2.0, 0.0]);
                assert!(!guigue_devillers(&base, &apart));
                // Coplanar, one inside the other.
                let inner = t([0.1, 0.1, 0.0], [0.2, 0.1, 0.0], [0.1, 0.2, 0.0]);
                assert!(guigue_devillers(&base, &inner));
                match intersection(&base, &inner) {
                    Some(TriangleIntersection::Coplanar(p)) => assert_eq!(p.len(), 3),
                    other => panic!("{other:?}"),
                }
                // Degenerate: a segment through the face, a point on it, a point off it.
                let seg = t([0.2, 0.2, -1.0], [0.2, 0.2, 1.0], [0.2, 0.2, 0.5]);
                assert!(guigue_devillers(&base, &seg));
                assert!(guigue_devillers(&seg, &base));
                assert_eq!(
                    intersection(&seg, &base),
                    Some(TriangleIntersection::Point(Vec3::new(0.2, 0.2, 0.0)))
                );
                let pt = t([0.5, 0.5, 0.0], [0.5, 0.5, 0.0], [0.5, 0.5, 0.0]);
                assert!(guigue_devillers(&base, &pt));
                let off = t([0.5, 0.6, 0.0], [0.5, 0.6, 0.0], [0.5, 0.6, 0.0]);
                assert!(!guigue_devillers(&base, &off));
                // Two collinear segments overlapping along a line.
                let s1 = t([0.0, 0.0, 0.0], [2.0, 2.0, 2.0], [1.0, 1.0, 1.0]);
                let s2 = t([1.5, 1.5, 1.5], [3.0, 3.0, 3.0], [3.0, 3.0, 3.0]);
                match intersection(&s1, &s2) {
                    Some(TriangleIntersection::Segment(s)) => {
                        let (lo, hi) = if s.a.x < s.b.x {
                            (s.a, s.b)
                        } else {
                            (s.b, s.a)
                        };
                        assert_eq!((lo, hi), (Vec3::splat(1.5), Vec3::splat(2.0)));
                    }
                    other => panic!("{other:?}"),
                }
                // Non-finite input.
                let nan = t(
                    [Real::NAN as f64, 0.0, 0.0],
                    [1.0, 0.0, 0.0],
                    [0.0, 1.0, 0.0],
                );
                assert!(!guigue_devillers(&base, &nan));
                assert!(!guigue_devillers(&nan, &nan));
                assert_eq!(intersection(&nan, &base), None);
                let inf = t([f64::INFINITY, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]);
                assert!(!guigue_devillers(&base, &inf));
                assert!(!moller(&base, &inf));
                // Nearly-touching beyond naive double precision: exact decision.
                let e = Real::EPSILON as f64;
                let near = t([0.5, 0.5 + e, -1.0], [0.5, 0.5 + e, 1.0], [0.5, 3.0, 0.0]);
                assert!(!guigue_devillers(&base, &near));
                let on = t([0.5, 0.5, -1.0], [0.5, 0.5, 1.0], [0.5, 3.0, 0.0]);
                assert!(guigue_devillers(&base, &on));
                assert!(guigue_devillers(&on, &base));
            }
        }
    };
}

twin!(f32_twin, f32);
twin!(f64_twin, f64);

mod f64_extreme {
    use super::*;
    use isect::f64::geom::Triangle;
    use isect::f64::query::triangle_triangle::{guigue_devillers, intersection};
    use isect::f64::Vec3;

    fn tri(t: &Tri) -> Triangle {
        let v = |a: V3| Vec3::new(a[0], a[1], a[2]);
        Triangle {
            v0: v(t[0]),
            v1: v(t[1]),
            v2: v(t[2]),
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(120))]

        /// Magnitudes outside the filters' range take the rational path: still exact.
        #[test]
        fn exact_out_of_filter_range(p in pair_constructed(), k in 0usize..3) {
            let s = [1e-300, 1e300, 1e-160][k];
            let (t1, t2) = scaled(p, s);
            let (a, b) = (tri(&t1), tri(&t2));
            let want = r::overlap(&r::tri(t1), &r::tri(t2));
            prop_assert_eq!(guigue_devillers(&a, &b), want);
            prop_assert_eq!(intersection(&a, &b).is_some(), want);
        }

        /// One triangle near the origin at a tiny scale against one of unit scale.
        #[test]
        fn exact_mixed_scales(t1 in tri_grid(), t2 in tri_grid()) {
            let t1s = t1.map(|v| v.map(|x| x * 1e-200));
            let (a, b) = (tri(&t1s), tri(&t2));
            let want = r::overlap(&r::tri(t1s), &r::tri(t2));
            prop_assert_eq!(guigue_devillers(&a, &b), want);
        }
    }
}
