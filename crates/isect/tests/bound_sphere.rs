//! Bounding spheres, AABBs and k-DOPs (RTR4 §22.3.1–22.3.2), both twins:
//! - every method contains every point in exact rational arithmetic (zero tolerance);
//! - Welzl's radius matches a brute-force exact minimum sphere (rationals) on small random,
//!   grid, cospherical, coplanar, collinear and duplicate sets, and is never below it;
//! - the book's spheres, Ritter and EPOS-6 agree with literal reference implementations;
//! - k-DOP slab ends are the exact extreme projections rounded outward (tightest);
//! - degenerate input (one point, duplicates, 1e-20 / 1e20 scales, non-finite, empty);
//! - the shared meshes (skipped with a message when the folder is absent).
mod support;

#[path = "support/mesh_files.rs"]
mod mesh_files;
#[path = "support/ref_bound.rs"]
mod ref_bound;

use proptest::prelude::*;
use support::gen;
use support::q::*;

// ---------------------------------------------------------------------------------------------
// Generators (f64 values exactly representable in f32).

/// The 30 integer points at distance 5 from the origin: (0, 0, ±5) and (±3, ±4, 0) in every
/// arrangement. Any subset is cospherical; many are coplanar too.
fn sphere5() -> Vec<[f64; 3]> {
    let mut v = Vec::new();
    for k in 0..3 {
        for s in [-5.0, 5.0] {
            let mut p = [0.0; 3];
            p[k] = s;
            v.push(p);
        }
    }
    for (i, j) in [(0, 1), (1, 0), (0, 2), (2, 0), (1, 2), (2, 1)] {
        for s in [-1.0, 1.0] {
            for t in [-1.0, 1.0] {
                let mut p = [0.0; 3];
                p[i] = 3.0 * s;
                p[j] = 4.0 * t;
                v.push(p);
            }
        }
    }
    v
}

/// Small point sets of every regime: random, grid, coarse (many duplicates), hard
/// magnitudes, cospherical subsets of `sphere5` (shifted), coplanar and collinear.
fn small_set() -> impl Strategy<Value = Vec<[f64; 3]>> {
    let s5 = sphere5();
    prop_oneof![
        prop::collection::vec(gen::vec3_random(), 1..9),
        prop::collection::vec(gen::vec3_grid(), 1..9),
        prop::collection::vec(gen::vec3_coarse(), 1..9),
        prop::collection::vec(gen::vec3_hard(), 1..7),
        (prop::collection::vec(0usize..30, 1..9), gen::vec3_grid()).prop_map(move |(ix, o)| {
            ix.iter()
                .map(|&i| {
                    let p = s5[i];
                    [p[0] / 4.0 + o[0], p[1] / 4.0 + o[1], p[2] / 4.0 + o[2]]
                })
                .collect()
        }),
        (prop::collection::vec(gen::vec3_grid(), 1..9), gen::grid())
            .prop_map(|(v, z)| { v.into_iter().map(|p| [p[0], p[1], z]).collect() }),
        (
            prop::collection::vec(-8i32..8, 1..9),
            gen::vec3_coarse(),
            gen::vec3_grid()
        )
            .prop_map(|(ts, d, o)| {
                ts.iter()
                    .map(|&t| {
                        let t = t as f64;
                        [o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2]]
                    })
                    .collect()
            }),
    ]
}

/// Larger sets for containment only.
fn big_set() -> impl Strategy<Value = Vec<[f64; 3]>> {
    prop_oneof![
        prop::collection::vec(gen::vec3(), 1..120),
        prop::collection::vec(gen::vec3_coarse(), 1..120),
        prop::collection::vec(gen::vec3_hard(), 1..60),
    ]
}

/// `√x` in f64 for a rational far outside the f64 range of its square (scaled by powers of 4).
fn q_sqrt(x: &Q) -> f64 {
    if *x <= zero() {
        return 0.0;
    }
    let mut k = 0i32;
    let mut y = x.clone();
    let four = qi(4);
    let big = q(2f64.powi(600));
    let small = q(2f64.powi(-600));
    while y > big {
        y /= &four;
        k += 1;
    }
    while y < small {
        y *= &four;
        k -= 1;
    }
    to_f64(&y).sqrt() * 2f64.powi(k)
}

fn norm(a: [f64; 3]) -> f64 {
    (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt()
}

fn dist(a: [f64; 3], b: [f64; 3]) -> f64 {
    norm([a[0] - b[0], a[1] - b[1], a[2] - b[2]])
}

macro_rules! twin_tests {
    ($m:ident, $tw:ident) => {
        mod $m {
            use super::ref_bound as rb;
            use super::*;
            use isect::$tw::bound::aabb::{aabb, kdop};
            use isect::$tw::bound::sphere::*;
            use isect::$tw::geom::{Kdop, Sphere};
            use isect::$tw::{Real, Vec3};
            use isect::BoundError;

            fn v(p: [f64; 3]) -> Vec3 {
                Vec3::new(p[0] as Real, p[1] as Real, p[2] as Real)
            }
            fn a(p: Vec3) -> [f64; 3] {
                [p.x as f64, p.y as f64, p.z as f64]
            }
            /// The points as the twin stores them (exact for f32-representable input).
            fn pts(ps: &[[f64; 3]]) -> Vec<Vec3> {
                ps.iter().map(|&p| v(p)).collect()
            }
            const EPS: f64 = Real::EPSILON as f64;
            const IS_F32: bool = EPS > 1e-10;

            fn check_contains(s: &Sphere, ps: &[Vec3], what: &str) {
                assert!(s.radius >= 0.0 && s.radius.is_finite(), "{what}: {s:?}");
                // Rationals throughout for small sets; for the meshes an f64 filter with a
                // proven error bound decides the clear cases and rationals the rest.
                let exact = |p: [f64; 3]| {
                    if ps.len() <= 400 {
                        rb::sphere_contains(a(s.center), s.radius as f64, p)
                    } else {
                        rb::sphere_contains_filtered(a(s.center), s.radius as f64, p)
                    }
                };
                for (i, p) in ps.iter().enumerate() {
                    assert!(
                        exact(a(*p)),
                        "{what}: point {i} {p:?} outside {s:?}"
                    );
                }
            }

            /// Welzl's radius against the brute-force exact radius: never below (rationals),
            /// and above by at most the documented rounding.
            fn check_welzl(ps: &[Vec3]) {
                let exact: Vec<[f64; 3]> = ps.iter().map(|&p| a(p)).collect();
                let (c, r2) = rb::min_sphere_exact(&exact);
                let s = welzl(ps).unwrap();
                check_contains(&s, ps, "welzl");
                assert!(q(s.radius as f64) * q(s.radius as f64) >= r2, "below the exact radius");
                let r = q_sqrt(&r2);
                let cabs = q_sqrt(&dot(&c, &c));
                let (rel, abs) = if IS_F32 {
                    (2e-6, 2.0 * EPS * (cabs + r))
                } else {
                    (1e-10, 4.0 * EPS * (cabs + r))
                };
                assert!(
                    s.radius as f64 <= r * (1.0 + rel) + abs,
                    "welzl {} vs exact {r} ({ps:?})",
                    s.radius
                );
            }

            proptest! {
                #![proptest_config(ProptestConfig::with_cases(100))]

                #[test]
                fn every_method_contains_exactly(set in big_set()) {
                    let ps = pts(&set);
                    for m in SphereMethod::ALL {
                        let s = bounding_sphere(&ps, m).unwrap();
                        check_contains(&s, &ps, m.name());
                    }
                    let w = welzl(&ps).unwrap();
                    for m in SphereMethod::ALL {
                        let s = bounding_sphere(&ps, m).unwrap();
                        // The minimum sphere is never beaten (beyond rounding).
                        prop_assert!(
                            w.radius as f64 <= s.radius as f64 * (1.0 + 4e-6) + 4.0 * EPS * norm(a(w.center)),
                            "{} beat welzl: {} < {}", m.name(), s.radius, w.radius
                        );
                    }
                }

                #[test]
                fn welzl_is_the_exact_minimum(set in small_set()) {
                    check_welzl(&pts(&set));
                }

                /// Sets past the vector passes' blocks (4 and 8 points) and their tails, with
                /// the grid's and coarse sets' ties and duplicates: still the exact minimum.
                #[test]
                fn welzl_is_the_exact_minimum_past_one_block(set in prop_oneof![
                    prop::collection::vec(gen::vec3_random(), 9..15),
                    prop::collection::vec(gen::vec3_grid(), 9..15),
                    prop::collection::vec(gen::vec3_coarse(), 9..15),
                ]) {
                    check_welzl(&pts(&set));
                }

                /// The axis-extreme scan (first index on ties, vector blocks of 8 and the
                /// tail) as the references see it: Ritter's and EPOS-6's spheres depend on
                /// which extreme points it picks.
                #[test]
                fn ritter_matches_the_reference_on_ties(set in prop_oneof![
                    prop::collection::vec(gen::vec3_coarse(), 1..70),
                    prop::collection::vec(gen::vec3_grid(), 1..70),
                ]) {
                    let ps = pts(&set);
                    let exact: Vec<[f64; 3]> = ps.iter().map(|&p| a(p)).collect();
                    for (name, s, (c, r)) in [
                        ("ritter", ritter(&ps).unwrap(), rb::ritter_sphere(&exact)),
                        ("two_pass", two_pass(&ps).unwrap(), rb::two_pass_sphere(&exact)),
                    ] {
                        let tol = 1e-5 * (r + norm(c)) + 1e-12;
                        prop_assert!(dist(a(s.center), c) <= tol, "{name} centre {:?} vs {c:?}", s.center);
                        prop_assert!((s.radius as f64 - r).abs() <= tol, "{name} radius {} vs {r}", s.radius);
                        check_contains(&s, &ps, name);
                    }
                }

                #[test]
                fn welzl_on_scaled_sets(set in small_set(), e in prop_oneof![Just(-66i32), Just(66), Just(-20), Just(20)]) {
                    // 2^±66 ≈ 1e±20: exact scaling of the coordinates.
                    let s = 2f64.powi(e);
                    let scaled: Vec<[f64; 3]> = set.iter().map(|p| [p[0] * s, p[1] * s, p[2] * s]).collect();
                    check_welzl(&pts(&scaled));
                }

                #[test]
                fn book_spheres_ritter_and_epos6_match_references(set in prop::collection::vec(gen::vec3(), 7..40)) {
                    let ps = pts(&set);
                    let exact: Vec<[f64; 3]> = ps.iter().map(|&p| a(p)).collect();
                    let cases: [(&str, Sphere, ([f64; 3], f64)); 4] = [
                        ("aabb", aabb_centred(&ps).unwrap(), rb::aabb_sphere(&exact)),
                        ("two_pass", two_pass(&ps).unwrap(), rb::two_pass_sphere(&exact)),
                        ("ritter", ritter(&ps).unwrap(), rb::ritter_sphere(&exact)),
                        ("epos6", epos6(&ps).unwrap(), rb::epos6_sphere(&exact)),
                    ];
                    for (name, s, (c, r)) in cases {
                        let tol = 1e-5 * (r + norm(c)) + 1e-12;
                        prop_assert!(dist(a(s.center), c) <= tol, "{name} centre {:?} vs {c:?}", s.center);
                        prop_assert!((s.radius as f64 - r).abs() <= tol, "{name} radius {} vs {r}", s.radius);
                    }
                }

                #[test]
                fn kdop_slabs_are_tight_and_exact(set in prop_oneof![
                    prop::collection::vec(gen::vec3(), 1..30),
                    prop::collection::vec(gen::vec3_hard(), 1..30),
                ]) {
                    let ps = pts(&set);
                    fn check<const N: usize>(ps: &[Vec3]) {
                        let ke = kdop::<N>(ps).unwrap();
                        for i in 0..N {
                            let n = a(Kdop::<N>::normal(i));
                            let projs: Vec<Q> = ps.iter().map(|&p| rb::proj(n, a(p))).collect();
                            let hi = projs.iter().max().unwrap().clone();
                            let lo = projs.iter().min().unwrap().clone();
                            let (mn, mx) = (ke.kdop.min[i], ke.kdop.max[i]);
                            // Contains every point, and no representable value is tighter.
                            assert!(q(mx as f64) >= hi && q(mx.next_down() as f64) < hi, "max slab {i}");
                            assert!(q(mn as f64) <= lo && q(mn.next_up() as f64) > lo, "min slab {i}");
                            // The recorded points round to the stored ends.
                            let pi = &projs[ke.max_index[i] as usize];
                            assert!(*pi <= q(mx as f64) && *pi > q(mx.next_down() as f64));
                            let pi = &projs[ke.min_index[i] as usize];
                            assert!(*pi >= q(mn as f64) && *pi < q(mn.next_up() as f64));
                        }
                    }
                    check::<3>(&ps);
                    check::<7>(&ps);
                    check::<9>(&ps);
                    check::<13>(&ps);
                    let b = aabb(&ps).unwrap();
                    for p in &ps {
                        prop_assert!(b.min.cmple(*p).all() && b.max.cmpge(*p).all());
                    }
                }

                #[test]
                fn spheres_around_spheres_contain_children(
                    cs in prop::collection::vec((gen::vec3(), gen::extent()), 1..20)
                ) {
                    let kids: Vec<Sphere> = cs.iter().map(|&(c, r)| Sphere::new(v(c), r as Real).unwrap()).collect();
                    let book = around_spheres(&kids).unwrap();
                    let tight = around_spheres_tight(&kids).unwrap();
                    prop_assert!(tight.radius <= book.radius);
                    for (name, s) in [("book", book), ("tight", tight)] {
                        for k in &kids {
                            prop_assert!(
                                rb::sphere_contains_sphere(a(s.center), s.radius as f64, a(k.center), k.radius as f64),
                                "{name}: {k:?} not inside {s:?}"
                            );
                        }
                    }
                    // Equal radii: the minimum is Welzl's sphere of the centres, grown.
                    let r = cs[0].1 as Real;
                    let centres: Vec<Vec3> = kids.iter().map(|k| k.center).collect();
                    let eq = around_equal_spheres(&centres, r, SphereMethod::Welzl).unwrap();
                    let w = welzl(&centres).unwrap();
                    for c in &centres {
                        prop_assert!(rb::sphere_contains_sphere(a(eq.center), eq.radius as f64, a(*c), r as f64));
                    }
                    prop_assert!((eq.radius as f64) <= (w.radius as f64 + r as f64) * (1.0 + 4.0 * EPS) + 1e-30);
                    let same: Vec<Sphere> = centres.iter().map(|&c| Sphere { center: c, radius: r }).collect();
                    let t = around_spheres_tight(&same).unwrap();
                    prop_assert!(t.radius as f64 <= eq.radius as f64 * (1.0 + 1e-5) + 1e-6 * (r as f64));
                }
            }

            #[test]
            fn degenerate_sets() {
                // One point, duplicates: radius 0 about the point, for every method.
                for set in [vec![[1.5, -2.0, 0.25]], vec![[1.5, -2.0, 0.25]; 50]] {
                    let ps = pts(&set);
                    for m in SphereMethod::ALL {
                        let s = bounding_sphere(&ps, m).unwrap();
                        assert_eq!(s.radius, 0.0, "{}", m.name());
                        assert_eq!(s.center, ps[0], "{}", m.name());
                    }
                }
                // Two points: half the distance, centred (exact here).
                let ps = pts(&[[0.0, 0.0, 0.0], [2.0, 0.0, 0.0]]);
                for m in [SphereMethod::Welzl, SphereMethod::Fast, SphereMethod::Ritter] {
                    let s = bounding_sphere(&ps, m).unwrap();
                    assert_eq!(a(s.center), [1.0, 0.0, 0.0], "{}", m.name());
                    assert!(s.radius >= 1.0 && s.radius as f64 <= 1.0 + 8.0 * EPS, "{}", m.name());
                }
                // Cube corners: radius √3/2·side.
                let mut cube = Vec::new();
                for k in 0..8 {
                    cube.push([(k & 1) as f64, ((k >> 1) & 1) as f64, ((k >> 2) & 1) as f64]);
                }
                let s = welzl(&pts(&cube)).unwrap();
                assert!((s.radius as f64 - 0.75f64.sqrt()).abs() <= 8.0 * EPS);
                // Every point of sphere5 (cospherical, 30 points, many coplanar quadruples):
                // the minimum sphere is the radius-5 sphere about the origin.
                let s5 = pts(&sphere5());
                let s = welzl(&s5).unwrap();
                check_contains(&s, &s5, "sphere5");
                assert!(norm(a(s.center)) <= 8.0 * EPS && (s.radius as f64 - 5.0).abs() <= 40.0 * EPS);
                check_welzl(&s5[..10]);
                // Collinear and coplanar grids.
                let line: Vec<[f64; 3]> = (0..40).map(|t| [t as f64 * 0.25, t as f64 * 0.5, -1.0]).collect();
                let s = welzl(&pts(&line)).unwrap();
                assert!((s.radius as f64 - dist(line[0], line[39]) / 2.0).abs() <= 1e-6 * s.radius as f64);
                let plane: Vec<[f64; 3]> = (0..100).map(|k| [(k % 10) as f64, (k / 10) as f64, 3.0]).collect();
                let s = welzl(&pts(&plane)).unwrap();
                assert!((s.radius as f64 - (81.0f64 * 2.0).sqrt() / 2.0).abs() <= 1e-6 * s.radius as f64);
                check_contains(&s, &pts(&plane), "plane");
            }

            #[test]
            fn large_random_and_clustered_sets() {
                // A cube's worth of points, a ball, a thin shell: exact containment, Welzl
                // minimal against the other methods, fast equal to it.
                let mut x: u64 = 12345;
                let mut rnd = || {
                    x ^= x << 13;
                    x ^= x >> 7;
                    x ^= x << 17;
                    (x >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
                };
                let cube: Vec<[f64; 3]> = (0..8000).map(|_| [rnd(), rnd(), rnd()]).collect();
                let shell: Vec<[f64; 3]> = (0..8000)
                    .map(|_| {
                        let p = [rnd(), rnd(), rnd()];
                        let l = norm(p).max(1e-3);
                        [p[0] / l * 3.0 + 7.0, p[1] / l * 3.0, p[2] / l * 3.0]
                    })
                    .collect();
                // Points on the unit sphere (as rounded: cospherical up to an ulp), dense
                // enough that the minimum sphere is the unit sphere to within rounding.
                let round: Vec<[f64; 3]> = (0..10000)
                    .map(|_| {
                        let p = [rnd(), rnd(), rnd()];
                        let l = norm(p).max(1e-3);
                        [p[0] / l, p[1] / l, p[2] / l]
                    })
                    .collect();
                let ps = pts(&round);
                let far = ps.iter().map(|&p| norm(a(p))).fold(0.0, f64::max);
                let w = welzl(&ps).unwrap();
                check_contains(&w, &ps, "welzl on a sphere");
                let tol = if IS_F32 { 1e-6 } else { 1e-12 };
                assert!((w.radius as f64 - far).abs() <= tol * far, "{} vs {far}", w.radius);
                // The coarse grid [-2, 2]³ in steps of 1/2, every point 20 times, shuffled:
                // duplicates and cospherical subsets everywhere; the minimum radius is 2√3.
                let mut grid: Vec<[f64; 3]> = Vec::new();
                for _ in 0..20 {
                    for i in 0..729 {
                        grid.push([(i % 9) as f64 * 0.5 - 2.0, ((i / 9) % 9) as f64 * 0.5 - 2.0, (i / 81) as f64 * 0.5 - 2.0]);
                    }
                }
                for i in (1..grid.len()).rev() {
                    let j = ((rnd() + 1.0) * 0.5 * (i + 1) as f64) as usize % (i + 1);
                    grid.swap(i, j);
                }
                let ps = pts(&grid);
                for m in [SphereMethod::Welzl, SphereMethod::Fast] {
                    let w = bounding_sphere(&ps, m).unwrap();
                    check_contains(&w, &ps, m.name());
                    assert!((w.radius as f64 - 12f64.sqrt()).abs() <= 8.0 * EPS * 4.0, "{} {}", m.name(), w.radius);
                }
                for set in [cube, shell] {
                    let ps = pts(&set);
                    let w = welzl(&ps).unwrap();
                    check_contains(&w, &ps, "welzl");
                    let f = fast(&ps).unwrap();
                    check_contains(&f, &ps, "fast");
                    assert!(f.radius as f64 <= w.radius as f64 * 1.001);
                    for m in SphereMethod::ALL {
                        let s = bounding_sphere(&ps, m).unwrap();
                        check_contains(&s, &ps, m.name());
                        assert!(w.radius as f64 <= s.radius as f64 * (1.0 + 4e-6), "{}", m.name());
                    }
                }
            }

            #[test]
            fn extreme_magnitudes() {
                let base = [[1.0, 2.0, 3.0], [-2.0, 0.5, 1.0], [0.25, -3.0, 2.0], [4.0, 1.0, -1.0], [0.0, 0.0, 0.0]];
                let exps: &[i32] = if IS_F32 { &[-66, 66, -120, 120] } else { &[-66, 66, -600, 600, -1000, 1000] };
                for &e in exps {
                    let s = 2f64.powi(e);
                    let set: Vec<[f64; 3]> = base.iter().map(|p| [p[0] * s, p[1] * s, p[2] * s]).collect();
                    let ps = pts(&set);
                    for m in SphereMethod::ALL {
                        let sp = bounding_sphere(&ps, m).unwrap();
                        assert!(sp.radius > 0.0, "{} at 2^{e}", m.name());
                        for p in &ps {
                            assert!(rb::sphere_contains(a(sp.center), sp.radius as f64, a(*p)), "{} at 2^{e}", m.name());
                        }
                    }
                    check_welzl(&ps);
                }
                // A radius beyond the largest finite value: Overflow, not a panic.
                let m = Real::MAX as f64 * 0.9;
                let ps = pts(&[[m, m, 0.0], [-m, -m, 0.0]]);
                for meth in SphereMethod::ALL {
                    assert!(matches!(bounding_sphere(&ps, meth), Err(BoundError::Overflow { .. })), "{}", meth.name());
                }
                // A k-DOP diagonal beyond it too.
                assert!(matches!(kdop::<7>(&ps), Err(BoundError::Overflow { .. })));
                assert!(kdop::<3>(&ps).is_ok());
            }

            #[test]
            fn errors() {
                let empty: Vec<Vec3> = vec![];
                for m in SphereMethod::ALL {
                    assert_eq!(bounding_sphere(&empty, m), Err(BoundError::Empty));
                }
                assert_eq!(aabb(&empty), Err(BoundError::Empty));
                assert_eq!(kdop::<13>(&empty).err(), Some(BoundError::Empty));
                assert_eq!(around_spheres(&[]), Err(BoundError::Empty));
                for bad in [Real::NAN, Real::INFINITY, Real::NEG_INFINITY] {
                    let ps = vec![v([0.0; 3]), v([1.0, 2.0, 3.0]), Vec3::new(1.0, bad, 0.0), Vec3::new(bad, 0.0, 0.0)];
                    for m in SphereMethod::ALL {
                        assert_eq!(bounding_sphere(&ps, m), Err(BoundError::NonFinite { index: 2 }), "{}", m.name());
                    }
                    assert_eq!(aabb(&ps), Err(BoundError::NonFinite { index: 2 }));
                    assert_eq!(kdop::<9>(&ps).err(), Some(BoundError::NonFinite { index: 2 }));
                    let kids = [Sphere { center: v([0.0; 3]), radius: 1.0 }, Sphere { center: v([0.0; 3]), radius: bad }];
                    assert_eq!(around_spheres(&kids), Err(BoundError::NonFinite { index: 1 }));
                    assert_eq!(around_spheres_tight(&kids), Err(BoundError::NonFinite { index: 1 }));
                    assert_eq!(around_equal_spheres(&ps[..2], bad, SphereMethod::Fast), Err(BoundError::NonFinite { index: 0 }));
                }
                for m in SphereMethod::ALL {
                    assert_eq!(SphereMethod::from_name(m.name()), Some(m));
                }
                assert_eq!(SphereMethod::from_name("nope"), None);
            }

            #[test]
            fn reproducible() {
                let set: Vec<[f64; 3]> = (0..5000).map(|k| {
                    let t = k as f64 * 0.618;
                    [(t.sin() * 3.0) as f32 as f64, ((t * 1.3).cos() * 2.0) as f32 as f64, ((t * 0.7).sin()) as f32 as f64]
                }).collect();
                let ps = pts(&set);
                for m in SphereMethod::ALL {
                    assert_eq!(bounding_sphere(&ps, m), bounding_sphere(&ps, m), "{}", m.name());
                }
            }

            #[test]
            fn shared_meshes() {
                let Some(dir) = mesh_files::mesh_dir("shared_meshes") else { return };
                let meshes = mesh_files::load_all(&dir);
                assert!(meshes.len() >= 10, "only {} meshes loaded from {}", meshes.len(), dir.display());
                for mesh in &meshes {
                    let set: Vec<[f64; 3]> = mesh.referenced().iter().map(|p| [p[0] as f64, p[1] as f64, p[2] as f64]).collect();
                    assert!(!set.is_empty(), "{}", mesh.name);
                    let ps = pts(&set);
                    let w = welzl(&ps).unwrap();
                    for m in SphereMethod::ALL {
                        let s = bounding_sphere(&ps, m).unwrap();
                        check_contains(&s, &ps, &format!("{} {}", mesh.name, m.name()));
                        let ratio = s.radius as f64 / w.radius as f64;
                        assert!(ratio >= 1.0 - 4e-6, "{} {}: {ratio}", mesh.name, m.name());
                        if m == SphereMethod::Fast {
                            assert!(ratio <= 1.01, "{} fast: {ratio}", mesh.name);
                        }
                    }
                    let ke = kdop::<13>(&ps).unwrap();
                    for i in 0..13 {
                        let n = a(Kdop::<13>::normal(i));
                        for p in &ps {
                            assert!(rb::slab_contains_filtered(n, ke.kdop.min[i] as f64, ke.kdop.max[i] as f64, a(*p)));
                        }
                    }
                }
            }
        }
    };
}

twin_tests!(t32, f32);
twin_tests!(t64, f64);

/// The `f64` twin's vector passes (AVX2, where present) and its scalar passes (what a CPU
/// without AVX2 runs) give the same spheres, bit for bit, on every method, on random sets of
/// many sizes (blocks and remainders), with ties, and on the shared meshes.
#[test]
fn f64_scalar_passes_match_vector_passes() {
    use isect::f64::bound::sphere::{bounding_sphere, with_scalar_passes, SphereMethod};
    use isect::f64::Vec3;
    let mut sets: Vec<Vec<Vec3>> = Vec::new();
    let mut seed = 0x5eed_u64;
    let mut next = || ref_bound::lcg(&mut seed) * 2.0 - 1.0;
    for n in [
        1usize, 2, 3, 4, 5, 7, 8, 9, 15, 16, 17, 31, 33, 64, 65, 127, 1000, 4099,
    ] {
        sets.push((0..n).map(|_| Vec3::new(next(), next(), next())).collect());
        // Ties: coordinates on a coarse grid.
        sets.push(
            (0..n)
                .map(|_| {
                    Vec3::new(
                        (next() * 2.0).round(),
                        (next() * 2.0).round(),
                        (next() * 2.0).round(),
                    )
                })
                .collect(),
        );
    }
    if let Some(dir) = mesh_files::mesh_dir("f64_scalar_passes_match_vector_passes") {
        for mesh in mesh_files::load_all(&dir) {
            sets.push(
                mesh.referenced()
                    .iter()
                    .map(|p| Vec3::new(p[0] as f64, p[1] as f64, p[2] as f64))
                    .collect(),
            );
        }
    }
    for ps in &sets {
        for m in SphereMethod::ALL {
            let vector = bounding_sphere(ps, m);
            let scalar = with_scalar_passes(|| bounding_sphere(ps, m));
            assert_eq!(
                format!("{vector:?}"),
                format!("{scalar:?}"),
                "{} on {} points",
                m.name(),
                ps.len()
            );
        }
    }
}

#[test]
fn mesh_reader_handles_every_format() {
    let Some(dir) = mesh_files::mesh_dir("mesh_reader_handles_every_format") else {
        return;
    };
    // The README's counts: unreferenced bunny vertices, quads, and igea's triangle strips.
    let load = |n: &str| mesh_files::load(&dir.join(n)).unwrap_or_else(|| panic!("{n}"));
    let bunny = load("stanford-bunny.obj");
    assert_eq!(
        (bunny.vertices.len(), bunny.triangles.len()),
        (35947, 69451)
    );
    assert_eq!(bunny.referenced().len(), 35947 - 1113);
    assert_eq!(load("suzanne.obj").triangles.len(), 968);
    assert_eq!(load("beast.obj").triangles.len(), 64618);
    let horse = load("horse.ply");
    assert_eq!(
        (horse.vertices.len(), horse.triangles.len()),
        (48485, 96966)
    );
    let igea = load("igea.ply");
    assert_eq!(igea.vertices.len(), 134345);
    assert!(igea.triangles.len() >= 268_000, "{}", igea.triangles.len());
}
