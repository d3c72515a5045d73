//! Ray/sphere (RTR4 §22.6) against the exact rational reference, for both twins.
//!
//! Every method here is an exact decision, so every case (random, grid, coarse) must agree
//! with the reference; every reported `t` must lie within the documented bound of the exact
//! entry (located exactly by the reference), and be `t_min` exactly when the segment starts
//! in the ball.
mod support;

use proptest::prelude::*;
use support::gen;
use support::q::*;
use support::ref_ray_sphere::RefSphere;

#[derive(Clone, Debug)]
struct Case {
    o: [f64; 3],
    d: [f64; 3],
    c: [f64; 3],
    r: f64,
    t_min: f64,
    t_max: f64,
}

fn coord(regime: u8) -> BoxedStrategy<f64> {
    match regime {
        0 => gen::grid().boxed(),
        1 => gen::coarse().boxed(),
        _ => gen::random().boxed(),
    }
}

fn vec3(regime: u8) -> BoxedStrategy<[f64; 3]> {
    let c = coord(regime);
    [c.clone(), c.clone(), c].boxed()
}

fn radius(regime: u8) -> BoxedStrategy<f64> {
    match regime {
        0 => (0i32..=8).prop_map(|k| k as f64 / 4.0).boxed(),
        1 => (0i32..=4).prop_map(|k| k as f64 / 2.0).boxed(),
        _ => (0.0f64..3.0).prop_map(|x| x as f32 as f64).boxed(),
    }
}

fn interval(regime: u8) -> BoxedStrategy<(f64, f64)> {
    let t = coord(regime);
    prop_oneof![
        4 => Just((0.0, f64::INFINITY)),
        1 => Just((f64::NEG_INFINITY, f64::INFINITY)),
        2 => t.clone().prop_map(|a| (a, f64::INFINITY)),
        1 => t.clone().prop_map(|b| (f64::NEG_INFINITY, b)),
        2 => t.clone().prop_map(|b| (0.0f64.min(b), 0.0f64.max(b))),
        3 => (t.clone(), t).prop_map(|(a, b)| (a.min(b), a.max(b))),
    ]
    .boxed()
}

/// A case with every field from one regime (so touching is frequent on the grids).
fn case() -> impl Strategy<Value = Case> {
    (0u8..3).prop_flat_map(|k| {
        (
            vec3(k),
            vec3(k).prop_filter("non-zero direction", |d| d.iter().any(|&x| x != 0.0)),
            vec3(k),
            radius(k),
            interval(k),
        )
            .prop_map(|(o, d, c, r, (t_min, t_max))| Case {
                o,
                d,
                c,
                r,
                t_min,
                t_max,
            })
    })
}

fn reference(c: &Case) -> RefSphere {
    RefSphere::new(c.o, c.d, c.c, c.r, c.t_min, c.t_max)
}

macro_rules! twin {
    ($name:ident, $real:ty) => {
        mod $name {
            use super::*;
            use isect::$name::geom::{Ray, RayHit, Sphere};
            use isect::$name::query::ray_sphere::*;
            use isect::$name::query::RayCast;
            use isect::$name::{Real, Vec3};

            const U: f64 = <$real>::EPSILON as f64 / 2.0;

            fn v(a: [f64; 3]) -> Vec3 {
                Vec3::new(a[0] as Real, a[1] as Real, a[2] as Real)
            }

            fn build(c: &Case) -> (Ray, Sphere) {
                (
                    Ray::new_unchecked(v(c.o), v(c.d), c.t_min as Real, c.t_max as Real),
                    Sphere {
                        center: v(c.c),
                        radius: c.r as Real,
                    },
                )
            }

            /// The reported entry is in the interval, `t_min` exactly when starting inside,
            /// else within the documented bound of the exact entry.
            fn check_entry(what: &str, c: &Case, rf: &RefSphere, t: Real) -> Result<(), TestCaseError> {
                let t = t as f64;
                prop_assert!(t >= c.t_min && t <= c.t_max, "{what}: t={t} outside interval {c:?}");
                if rf.start_inside {
                    prop_assert_eq!(t, c.t_min, "{}: start inside must give t_min {:?}", what, c);
                    return Ok(());
                }
                let b = rf.t_bound(U, t);
                let (lo, hi) = (q(t) - q(b), q(t) + q(b));
                prop_assert!(rf.entry_in(&lo, &hi), "{what}: t={t} not within {b} of the entry; {c:?} {}", rf.describe());
                Ok(())
            }

            fn check_exit(what: &str, c: &Case, rf: &RefSphere, t: Real) -> Result<(), TestCaseError> {
                let t = t as f64;
                prop_assert!(t >= c.t_min && t <= c.t_max, "{what}: exit t={t} outside interval {c:?}");
                if rf.end_inside && c.t_max.is_infinite() {
                    prop_assert_eq!(t, c.t_max);
                    return Ok(());
                }
                let b = rf.t_bound(U, t);
                let (lo, hi) = (q(t) - q(b), q(t) + q(b));
                prop_assert!(rf.exit_in(&lo, &hi), "{what}: exit t={t} not within {b}; {c:?} {}", rf.describe());
                Ok(())
            }

            fn check_hit(what: &str, c: &Case, rf: &RefSphere, h: Option<RayHit>) -> Result<(), TestCaseError> {
                prop_assert_eq!(h.is_some(), rf.hit, "{} decision differs: {:?} {}", what, c, rf.describe());
                if let Some(h) = h {
                    check_entry(what, c, rf, h.t)?;
                }
                Ok(())
            }

            proptest! {
                #![proptest_config(ProptestConfig::with_cases(6000))]

                #[test]
                fn exact_agrees_with_reference(c in case()) {
                    let (ray, s) = build(&c);
                    let rf = reference(&c);
                    prop_assert_eq!(intersects_exact(&ray, &s), rf.hit, "{:?} {}", c, rf.describe());
                }

                #[test]
                fn algebraic_exact_and_within_bound(c in case()) {
                    let (ray, s) = build(&c);
                    let rf = reference(&c);
                    check_hit("algebraic", &c, &rf, algebraic(&ray, &s))?;
                }

                #[test]
                fn algebraic_interval_exact_and_within_bound(c in case()) {
                    let (ray, s) = build(&c);
                    let rf = reference(&c);
                    let iv = algebraic_interval(&ray, &s);
                    prop_assert_eq!(iv.is_some(), rf.hit, "{:?} {}", c, rf.describe());
                    if let Some((lo, hi)) = iv {
                        prop_assert!(lo <= hi);
                        check_entry("interval lo", &c, &rf, lo)?;
                        check_exit("interval hi", &c, &rf, hi)?;
                        prop_assert_eq!(Some(lo), algebraic(&ray, &s).map(|h| h.t));
                    }
                }

                #[test]
                fn geometric_exact_and_within_bound(c in case()) {
                    let (ray, s) = build(&c);
                    let rf = reference(&c);
                    check_hit("geometric", &c, &rf, geometric(&ray, &s))?;
                    prop_assert_eq!(s.ray_cast(&ray), geometric(&ray, &s));
                }

                /// A negative radius is an empty ball: no method hits, whatever the ray (the
                /// fast paths square the radius, so this checks that its sign is looked at).
                #[test]
                fn negative_radius_never_hits(c in case()) {
                    let (ray, mut s) = build(&c);
                    s.radius = -s.radius.abs() - 0.25;
                    prop_assert_eq!(geometric(&ray, &s), None);
                    prop_assert_eq!(algebraic(&ray, &s), None);
                    prop_assert!(!intersects_exact(&ray, &s));
                }

                /// A radius of `−0` is the radius 0 (a point), on the fast path and off it: the
                /// same answers as `+0`, and the reference's. Half the rays aim at the centre (exactly
                /// where the rounding to the twin allows), so that some hit.
                #[test]
                fn signed_zero_radius_is_radius_zero(c in case(), aim in any::<bool>()) {
                    let mut c2 = Case { r: 0.0, ..c.clone() };
                    if aim {
                        // Rounded to the twin (the reference sees the values the twin sees).
                        let r = |x: f64| x as Real as f64;
                        c2.d = [r(c.c[0] - c.o[0]), r(c.c[1] - c.o[1]), r(c.c[2] - c.o[2])];
                    }
                    let (ray, mut s) = build(&c2);
                    let rf = reference(&c2);
                    check_hit("geometric r=+0", &c2, &rf, geometric(&ray, &s))?;
                    let plus = (geometric(&ray, &s), algebraic(&ray, &s));
                    s.radius = -0.0;
                    prop_assert_eq!((geometric(&ray, &s), algebraic(&ray, &s)), plus, "{:?}", c2);
                }

                /// `t_min = −0` (same interval as `+0`, but not the fast path's bit pattern)
                /// and bounded intervals agree with the reference through every path.
                #[test]
                fn geometric_signed_zero_and_bounded_intervals(c in case(), t1 in 0.0f64..8.0) {
                    for (t_min, t_max) in [(-0.0, f64::INFINITY), (0.0, t1), (-0.0, t1), (0.0, f64::INFINITY)] {
                        let c2 = Case { t_min, t_max, ..c.clone() };
                        let (ray, s) = build(&c2);
                        let rf = reference(&c2);
                        check_hit("geometric", &c2, &rf, geometric(&ray, &s))?;
                    }
                }

                /// Scaling space by 2^k and the direction by 2^m (exact in floats) changes
                /// nothing but t, by 2^(k−m): the fast path's gates and the slow path must agree.
                #[test]
                fn scale_invariance(c in case(), k in -60i32..60, m in -30i32..30) {
                    let sk = 2f64.powi(k);
                    let sm = 2f64.powi(m);
                    let sc = |a: [f64; 3], s: f64| [a[0] * s, a[1] * s, a[2] * s];
                    let ts = sk / sm;
                    let c2 = Case {
                        o: sc(c.o, sk), d: sc(c.d, sm), c: sc(c.c, sk), r: c.r * sk,
                        t_min: c.t_min * ts, t_max: c.t_max * ts,
                    };
                    let (ray, s) = build(&c2);
                    let rf = reference(&c2);
                    prop_assert_eq!(intersects_exact(&ray, &s), rf.hit, "{:?}", c2);
                    check_hit("geometric scaled", &c2, &rf, geometric(&ray, &s))?;
                    check_hit("algebraic scaled", &c2, &rf, algebraic(&ray, &s))?;
                }
            }

            /// Special values in every field, exactly representable in both twins: signed
            /// zeros, powers of two from subnormal (in `f32`) to huge, origins and centres
            /// that put the origin on the sphere, radius ±0, and NaN or infinite fields. Finite
            /// input must match the rational reference (decision, `t` within the bound, `t_min`
            /// exactly when starting inside); anything non-finite or a negative radius gives no
            /// hit. Every method, with `ray_cast` equal to `geometric`.
            #[test]
            fn special_values_sweep() {
                let p2 = |k: i32| 2f64.powi(k);
                let coords = [0.0, -0.0, 1.0, -1.0, 0.5, 3.0, -2.0, p2(-70), p2(-140), p2(40), -p2(60)];
                let dirs = [0.0, -0.0, 1.0, -1.0, 0.25, p2(-20), p2(-75), -p2(-140), p2(30)];
                let radii = [0.0, -0.0, 1.0, 0.5, 2.0, p2(-70), p2(40), -1.0, f64::NAN, f64::INFINITY];
                let ts = [(0.0, f64::INFINITY), (-0.0, f64::INFINITY), (0.0, 1.0), (1.0, 1.0),
                          (f64::NEG_INFINITY, f64::INFINITY), (-3.0, 0.0), (2.0, 1.0)];
                let mut stream = gen::Pick(0x9e37_79b9_7f4a_7c15u64);
                let mut pick = |n: usize| stream.index(n);
                let mut hits = 0;
                for i in 0..60_000 {
                    let mut c = Case { o: [0.0; 3], d: [0.0; 3], c: [0.0; 3], r: 0.0, t_min: 0.0, t_max: 0.0 };
                    for k in 0..3 {
                        c.o[k] = coords[pick(coords.len())];
                        c.d[k] = dirs[pick(dirs.len())];
                        c.c[k] = coords[pick(coords.len())];
                    }
                    c.r = radii[pick(radii.len())];
                    (c.t_min, c.t_max) = ts[pick(ts.len())];
                    if i % 4 == 0 {
                        // The origin on the sphere: one unit from the centre along an axis.
                        c.r = 1.0;
                        c.o = c.c;
                        c.o[pick(3)] += if pick(2) == 0 { 1.0 } else { -1.0 };
                    }
                    if i % 97 == 0 {
                        c.o[pick(3)] = [f64::NAN, f64::INFINITY][pick(2)];
                    }
                    // The reference sees the values the twin sees (2^40 + 1 is not an f32).
                    let r = |x: &mut f64| *x = *x as Real as f64;
                    c.o.iter_mut().chain(c.d.iter_mut()).chain(c.c.iter_mut()).for_each(r);
                    r(&mut c.r);
                    let (ray, s) = build(&c);
                    let g = geometric(&ray, &s);
                    assert_eq!(s.ray_cast(&ray), g);
                    let finite = c.o.iter().chain(&c.d).chain(&c.c).all(|x| x.is_finite())
                        && c.r.is_finite()
                        && !c.t_min.is_nan()
                        && !c.t_max.is_nan();
                    if !finite || c.r < 0.0 || c.t_min > c.t_max {
                        assert_eq!(g, None, "{c:?}");
                        assert_eq!(algebraic(&ray, &s), None, "{c:?}");
                        assert!(!intersects_exact(&ray, &s), "{c:?}");
                        continue;
                    }
                    let rf = reference(&c);
                    hits += rf.hit as usize;
                    assert_eq!(intersects_exact(&ray, &s), rf.hit, "{c:?}");
                    for (what, h) in [("geometric", g), ("algebraic", algebraic(&ray, &s))] {
                        match h {
                            // An entry beyond the largest finite value rounds to ±∞ (a
                            // subnormal direction on an infinite interval).
                            Some(h) if h.t.is_infinite() && !rf.start_inside => {
                                let big = q(Real::MAX as f64);
                                let huge = big.clone() * big.clone();
                                let (lo, hi) = if h.t < 0.0 { (-huge, -big) } else { (big, huge) };
                                assert!(rf.entry_in(&lo, &hi), "{what}: t={} {c:?} {}", h.t, rf.describe());
                            }
                            _ => check_hit(what, &c, &rf, h).unwrap(),
                        }
                    }
                }
                assert!(hits > 3_000, "{hits} hits");
            }

            fn ray(o: [f64; 3], d: [f64; 3], t_min: f64, t_max: f64) -> Ray {
                Ray::new_unchecked(v(o), v(d), t_min as Real, t_max as Real)
            }
            fn sphere(c: [f64; 3], r: f64) -> Sphere {
                Sphere { center: v(c), radius: r as Real }
            }
            /// All methods' hit t (None = miss); asserts they agree on the decision.
            fn all(r: &Ray, s: &Sphere) -> Option<Real> {
                let a = algebraic(r, s).map(|h| h.t);
                let g = geometric(r, s).map(|h| h.t);
                let e = intersects_exact(r, s);
                assert_eq!(a.is_some(), e, "algebraic vs exact {r:?} {s:?}");
                assert_eq!(g.is_some(), e, "geometric vs exact {r:?} {s:?}");
                assert_eq!(algebraic_interval(r, s).map(|x| x.0), a);
                if let (Some(a), Some(g)) = (a, g) {
                    let tol = 1e-3 * (1.0 + a.abs());
                    assert!(a == g || (a - g).abs() <= tol, "algebraic {a} vs geometric {g}");
                }
                g
            }
            const INF: f64 = f64::INFINITY;

            #[test]
            fn tangent_ray_hits() {
                let s = sphere([0.0; 3], 1.0);
                let t = all(&ray([-5.0, 1.0, 0.0], [1.0, 0.0, 0.0], 0.0, INF), &s).unwrap();
                assert!((t - 5.0).abs() < 1e-2, "{t}");
                let (lo, hi) = algebraic_interval(&ray([-5.0, 1.0, 0.0], [1.0, 0.0, 0.0], 0.0, INF), &s).unwrap();
                assert!(lo <= hi && (hi - lo) < 1e-2);
                // Just outside the tangent: miss (exactly decided).
                let off = 1.0 + <$real>::EPSILON as f64;
                assert_eq!(all(&ray([-5.0, off, 0.0], [1.0, 0.0, 0.0], 0.0, INF), &s), None);
                // Tangent with an unnormalized, skew direction: (3,4,0)/5 at distance 1.
                let t = all(&ray([-3.0, -4.0, 5.0], [3.0, 4.0, 0.0], 0.0, INF), &sphere([0.0, 0.0, 4.0], 1.0));
                assert!(t.is_some());
            }

            #[test]
            fn origin_on_surface_and_inside() {
                let s = sphere([0.0; 3], 1.0);
                assert_eq!(all(&ray([1.0, 0.0, 0.0], [1.0, 0.0, 0.0], 0.0, INF), &s), Some(0.0));
                assert_eq!(all(&ray([1.0, 0.0, 0.0], [-1.0, 0.0, 0.0], 0.0, INF), &s), Some(0.0));
                assert_eq!(all(&ray([0.0, 0.6, 0.0], [1.0, 2.0, 3.0], 0.0, INF), &s), Some(0.0));
                let (lo, hi) = algebraic_interval(&ray([0.0; 3], [2.0, 0.0, 0.0], 0.0, INF), &s).unwrap();
                assert_eq!((lo, hi), (0.0, 0.5));
                // Behind: origin outside moving away.
                assert_eq!(all(&ray([3.0, 0.0, 0.0], [1.0, 0.0, 0.0], 0.0, INF), &s), None);
                // Moving perpendicular from outside.
                assert_eq!(all(&ray([0.0, 2.0, 0.0], [1.0, 0.0, 0.0], 0.0, INF), &s), None);
            }

            #[test]
            fn interval_ends_on_the_surface() {
                let s = sphere([0.0; 3], 1.0);
                // Entry at exactly t = 2.
                assert_eq!(all(&ray([-3.0, 0.0, 0.0], [1.0, 0.0, 0.0], 0.0, 2.0), &s), Some(2.0));
                let below = 2.0 - 2.0 * <$real>::EPSILON as f64;
                assert_eq!(all(&ray([-3.0, 0.0, 0.0], [1.0, 0.0, 0.0], 0.0, below), &s), None);
                // Starting exactly at the exit (t = 4): a hit at t_min.
                assert_eq!(all(&ray([-3.0, 0.0, 0.0], [1.0, 0.0, 0.0], 4.0, INF), &s), Some(4.0));
                let after = 4.0 + 4.0 * <$real>::EPSILON as f64;
                assert_eq!(all(&ray([-3.0, 0.0, 0.0], [1.0, 0.0, 0.0], after, INF), &s), None);
                // A segment strictly inside.
                let (lo, hi) = algebraic_interval(&ray([-3.0, 0.0, 0.0], [1.0, 0.0, 0.0], 2.5, 3.5), &s).unwrap();
                assert_eq!((lo, hi), (2.5, 3.5));
                // A line (t_min = −∞) from beyond the sphere.
                let t = all(&ray([3.0, 0.0, 0.0], [1.0, 0.0, 0.0], f64::NEG_INFINITY, INF), &s).unwrap();
                assert_eq!(t, -4.0);
                // Degenerate interval [t, t] exactly on the surface.
                assert_eq!(all(&ray([-3.0, 0.0, 0.0], [1.0, 0.0, 0.0], 2.0, 2.0), &s), Some(2.0));
            }

            #[test]
            fn zero_radius_and_zero_direction() {
                let p = sphere([1.0, 2.0, 3.0], 0.0);
                assert_eq!(all(&ray([1.0, 2.0, 0.0], [0.0, 0.0, 1.0], 0.0, INF), &p), Some(3.0));
                assert_eq!(all(&ray([1.0, 2.0, 3.0], [0.0, 0.0, 1.0], 0.0, INF), &p), Some(0.0));
                let near = 2.0 + 2.0 * <$real>::EPSILON as f64;
                assert_eq!(all(&ray([1.0, near, 0.0], [0.0, 0.0, 1.0], 0.0, INF), &p), None);
                // Through the centre along a skew direction (exact on these values).
                assert!(all(&ray([0.0, 0.0, 0.0], [1.0, 2.0, 3.0], 0.0, INF), &p).is_some());
                let s = sphere([0.0; 3], 1.0);
                assert_eq!(all(&ray([0.5, 0.0, 0.0], [0.0; 3], 0.25, 2.0), &s), Some(0.25));
                assert_eq!(all(&ray([1.5, 0.0, 0.0], [0.0; 3], 0.0, INF), &s), None);
                assert_eq!(algebraic_interval(&ray([0.5, 0.0, 0.0], [0.0; 3], 0.25, 2.0), &s), Some((0.25, 2.0)));
            }

            #[test]
            fn nan_inf_and_bad_fields_miss() {
                let s = sphere([0.0; 3], 1.0);
                let nan = f64::NAN;
                let rays = [
                    ray([nan, 0.0, 0.0], [1.0, 0.0, 0.0], 0.0, INF),
                    ray([-3.0, 0.0, 0.0], [nan, 0.0, 0.0], 0.0, INF),
                    ray([-3.0, 0.0, 0.0], [1.0, 0.0, 0.0], nan, INF),
                    ray([-3.0, 0.0, 0.0], [1.0, 0.0, 0.0], 0.0, nan),
                    ray([-3.0, 0.0, 0.0], [1.0, 0.0, 0.0], 3.0, 1.0),
                    ray([-3.0, 0.0, 0.0], [1.0, 0.0, 0.0], INF, INF),
                    ray([-3.0, 0.0, 0.0], [1.0, 0.0, 0.0], -INF, -INF),
                    ray([INF, 0.0, 0.0], [-1.0, 0.0, 0.0], -INF, INF),
                    ray([-3.0, 0.0, 0.0], [INF, 0.0, 0.0], 0.0, INF),
                ];
                for r in rays {
                    assert_eq!(all(&r, &s), None, "{r:?}");
                }
                let r = ray([-3.0, 0.0, 0.0], [1.0, 0.0, 0.0], 0.0, INF);
                for s in [
                    sphere([nan, 0.0, 0.0], 1.0),
                    sphere([0.0; 3], nan),
                    sphere([0.0; 3], -1.0),
                    sphere([0.0; 3], INF),
                    sphere([INF, 0.0, 0.0], 1.0),
                ] {
                    assert_eq!(all(&r, &s), None, "{s:?}");
                }
            }

            #[test]
            fn huge_and_tiny_coordinates() {
                for scale in [1e20, 1e-20, 1e30, 1e-30] {
                    let s = sphere([0.0; 3], scale);
                    let r = ray([-3.0 * scale, 0.0, 0.0], [1.0, 0.0, 0.0], 0.0, INF);
                    let t = all(&r, &s).unwrap() as f64;
                    assert!((t / (2.0 * scale) - 1.0).abs() < 1e-5, "{scale}: {t}");
                    // The direction scaled too: t ≈ 2.
                    let r = ray([-3.0 * scale, 0.0, 0.0], [scale, 0.0, 0.0], 0.0, INF);
                    let t = all(&r, &s).unwrap() as f64;
                    assert!((t - 2.0).abs() < 1e-5, "{scale}: {t}");
                    // Tangent at scale: still a hit; just off: a miss.
                    let r = ray([-3.0 * scale, scale, 0.0], [1.0, 0.0, 0.0], 0.0, INF);
                    assert!(all(&r, &s).is_some(), "tangent at {scale}");
                    let off = scale * (1.0 + 2.0 * <$real>::EPSILON as f64);
                    let r = ray([-3.0 * scale, off, 0.0], [1.0, 0.0, 0.0], 0.0, INF);
                    assert_eq!(all(&r, &s), None, "off-tangent at {scale}");
                }
                // A huge sphere far away along a tiny direction.
                let s = sphere([1e20, 0.0, 0.0], 1.0);
                let t = all(&ray([0.0; 3], [1e-20, 0.0, 0.0], 0.0, INF), &s).unwrap() as f64;
                assert!((t / 1e40 - 1.0).abs() < 1e-5 || !t.is_finite() , "{t}");
            }
        }
    };
}

twin!(f32, f32);
twin!(f64, f64);
