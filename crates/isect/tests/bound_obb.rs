//! Oriented bounding boxes (RTR4 §22.3.4): PCA, PCA of the hull surface, DiTO-14/26, the
//! default fast OBB and the tight boxes, both twins.
//!
//! - Containment is exact: every point satisfies `|(p − c)·a_i| ≤ h_i` with the stored
//!   values, checked in rationals (a float filter with a proven error bound decides the clear
//!   cases; anything within the bound goes to `support::q`), zero tolerance.
//! - Axes pass `Obb::new`.
//! - Quality: known optima (a rotated box's corners plus interior points), rotation
//!   equivariance of the tight boxes and of PCA, tight ≤ the other methods on the meshes.
//! - Degenerate sets: one point, duplicates, collinear, flat (zero half-extent along the
//!   normal), huge and tiny magnitudes, empty, non-finite.
//!
//! The hull methods get their hull from `bound::hull::quickhull` (through their `*_of` forms,
//! so one hull serves both tight boxes), and are also tested through the plain functions.
#[path = "support/obj_points.rs"]
mod obj_points;
#[path = "support/ref_bound.rs"]
mod ref_bound;
mod support;

use ref_bound::{apply, lcg, obb_axis_within as within, random_rot, rot, star_2d};

macro_rules! twin {
    ($m:ident, $T:ident) => {
        mod $m {
            use super::obj_points;
            use super::{apply, lcg, random_rot, rot, star_2d, within};
            use isect::$T::bound::hull::{quickhull, Hull};
            use isect::$T::bound::obb::{self, ObbCriterion, ObbMethod};
            use isect::$T::geom::Obb;
            use isect::$T::{Real, Vec3};
            use isect::BoundError;
            use proptest::prelude::*;

            fn v(p: [f64; 3]) -> Vec3 {
                Vec3::new(p[0] as Real, p[1] as Real, p[2] as Real)
            }
            fn pts(a: &[[f64; 3]]) -> Vec<Vec3> {
                a.iter().map(|&p| v(p)).collect()
            }
            fn f(p: Vec3) -> [f64; 3] {
                [p.x as f64, p.y as f64, p.z as f64]
            }

            /// The hull the tight and PCA-hull methods get.
            fn hull_of(p: &[Vec3]) -> Hull {
                quickhull(p).unwrap()
            }

            /// Every method's box (hull methods through their `*_of` forms).
            fn all_boxes(p: &[Vec3]) -> Vec<(&'static str, Obb)> {
                let h = hull_of(p);
                vec![
                    ("pca", obb::pca(p).unwrap()),
                    ("pca_hull", obb::pca_hull_of(p, &h).unwrap()),
                    ("dito14", obb::dito14(p).unwrap()),
                    ("dito26", obb::dito26(p).unwrap()),
                    ("fast", obb::fast(p).unwrap()),
                    ("tight", obb::tight_of(p, &h, ObbCriterion::Volume).unwrap()),
                    (
                        "tight_area",
                        obb::tight_of(p, &h, ObbCriterion::Area).unwrap(),
                    ),
                ]
            }

            /// The least-volume box `bv` and the least-area box `ba` contain `p` and are
            /// within `tol` (relative) of the known least volume `vol` and area `ar`.
            fn assert_least(
                what: &str,
                bv: &Obb,
                ba: &Obb,
                p: &[Vec3],
                vol: f64,
                ar: f64,
                tol: f64,
            ) {
                check_box("tight", bv, p);
                check_box("tight_area", ba, p);
                assert!(
                    (volume(bv) - vol).abs() <= tol * vol,
                    "{what}: tight volume {} vs {vol}",
                    volume(bv)
                );
                assert!(
                    (area(ba) - ar).abs() <= tol * ar,
                    "{what}: tight_area area {} vs {ar}",
                    area(ba)
                );
            }

            fn check_box(name: &str, b: &Obb, p: &[Vec3]) {
                assert!(
                    Obb::new(b.center, b.axes, b.half).is_ok(),
                    "{name}: axes or extents invalid: {b:?}"
                );
                let c = f(b.center);
                for (i, &x) in p.iter().enumerate() {
                    for k in 0..3 {
                        assert!(
                            within(f(x), c, f(b.axes[k]), b.half[k] as f64),
                            "{name}: point {i} {x:?} outside along axis {k}: {b:?}"
                        );
                    }
                }
            }

            fn volume(b: &Obb) -> f64 {
                8.0 * b.half.x as f64 * b.half.y as f64 * b.half.z as f64
            }
            fn area(b: &Obb) -> f64 {
                let h = [b.half.x as f64, b.half.y as f64, b.half.z as f64];
                8.0 * (h[0] * h[1] + h[1] * h[2] + h[2] * h[0])
            }

            proptest! {
                #![proptest_config(ProptestConfig::with_cases(96))]

                #[test]
                fn containment_exact(
                    a in proptest::collection::vec(super::support::gen::vec3(), 1..40)
                ) {
                    let p = pts(&a);
                    for (name, b) in all_boxes(&p) {
                        check_box(name, &b, &p);
                    }
                }

                #[test]
                fn containment_hard_magnitudes(
                    a in proptest::collection::vec(super::support::gen::vec3_hard(), 1..24)
                ) {
                    let p = pts(&a);
                    for (name, b) in all_boxes(&p) {
                        check_box(name, &b, &p);
                    }
                }

                #[test]
                fn containment_rotated_clusters(
                    q in super::support::gen::quaternion(),
                    e in [0.01f64..3.0, 0.01f64..3.0, 0.0f64..3.0],
                    seed in 0u64..1000,
                ) {
                    // A random box-shaped cloud, rotated: the rounded f32 values break every
                    // symmetry, the extents vary from needle to slab.
                    let r = rot(q);
                    let mut s = seed;
                    let a: Vec<[f64; 3]> = (0..60)
                        .map(|_| {
                            let u = [lcg(&mut s) - 0.5, lcg(&mut s) - 0.5, lcg(&mut s) - 0.5];
                            apply(&r, [u[0] * e[0], u[1] * e[1], u[2] * e[2]])
                        })
                        .collect();
                    let p = pts(&a);
                    for (name, b) in all_boxes(&p) {
                        check_box(name, &b, &p);
                    }
                }
            }

            /// Points on a lattice of subnormal numbers (products with the axes underflow), 4 to
            /// 12 of them (the scan's groups of four points and the points after them): every
            /// box still contains every point exactly.
            #[test]
            fn subnormal_lattice() {
                let q = Real::MIN_POSITIVE * Real::EPSILON;
                let mut s = 3u64;
                for n in 4..=12usize {
                    for _ in 0..4 {
                        let a: Vec<[f64; 3]> = (0..n)
                            .map(|_| {
                                let mut c = || (lcg(&mut s) * 2000.0).floor() as f64 - 1000.0;
                                [c() * q as f64, c() * q as f64, c() * q as f64]
                            })
                            .collect();
                        let p = pts(&a);
                        for (name, b) in all_boxes(&p) {
                            check_box(name, &b, &p);
                        }
                    }
                }
            }

            #[test]
            fn errors() {
                for m in ObbMethod::ALL {
                    assert_eq!(obb::obb(&[], m), Err(BoundError::Empty), "{m:?}");
                    let p = [Vec3::ZERO, Vec3::new(1.0, Real::NAN, 0.0), Vec3::ONE];
                    assert_eq!(
                        obb::obb(&p, m),
                        Err(BoundError::NonFinite { index: 1 }),
                        "{m:?}"
                    );
                    let p = [Vec3::ZERO, Vec3::ONE, Vec3::new(0.0, 0.0, Real::INFINITY)];
                    assert_eq!(
                        obb::obb(&p, m),
                        Err(BoundError::NonFinite { index: 2 }),
                        "{m:?}"
                    );
                }
                // Every position, coordinate and kind of bad value, in sets of 1 to 13 points:
                // the scan takes whole groups of four points at a time in the f64 twin and the
                // rest one by one, so both parts (and the first bad index when two are bad)
                // are covered.
                for n in 1..=13usize {
                    for i in 0..n {
                        for k in 0..3 {
                            for bad in [Real::NAN, Real::INFINITY, Real::NEG_INFINITY] {
                                let mut p: Vec<Vec3> = (0..n)
                                    .map(|j| Vec3::new(j as Real, (j * j) as Real, 1.0))
                                    .collect();
                                p[i][k] = bad;
                                if i + 1 < n {
                                    p[n - 1][(k + 1) % 3] = Real::NAN;
                                }
                                for m in ObbMethod::ALL {
                                    assert_eq!(
                                        obb::obb(&p, m),
                                        Err(BoundError::NonFinite { index: i }),
                                        "{m:?}, n {n}, index {i}, coordinate {k}, {bad}"
                                    );
                                }
                            }
                        }
                    }
                }
                assert_eq!(obb::tight_area(&[]), Err(BoundError::Empty));
                let p = [Vec3::ONE, Vec3::ZERO, Vec3::new(Real::NAN, 0.0, 0.0)];
                assert_eq!(obb::tight_area(&p), Err(BoundError::NonFinite { index: 2 }));
                let h = hull_of(&[Vec3::ZERO]);
                for crit in [ObbCriterion::Volume, ObbCriterion::Area] {
                    assert_eq!(obb::tight_of(&[], &h, crit), Err(BoundError::Empty));
                }
                assert_eq!(obb::pca_hull_of(&[], &h), Err(BoundError::Empty));
                // Coordinates near the largest finite value: the box does not fit.
                let big = Real::MAX;
                let p = [Vec3::new(-big, -big, -big), Vec3::new(big, big, big)];
                for (name, r) in [
                    ("pca", obb::pca(&p)),
                    ("dito14", obb::dito14(&p)),
                    ("fast", obb::fast(&p)),
                ] {
                    match r {
                        Ok(b) => check_box(name, &b, &p),
                        Err(e) => {
                            assert!(matches!(e, BoundError::Overflow { .. }), "{name}: {e:?}")
                        }
                    }
                }
            }

            #[test]
            fn names_and_dispatch() {
                for m in ObbMethod::ALL {
                    assert_eq!(ObbMethod::from_name(m.name()), Some(m));
                }
                assert_eq!(ObbMethod::from_name("nope"), None);
                let p = pts(&[
                    [0.0, 0.0, 0.0],
                    [1.0, 2.0, 0.5],
                    [-1.0, 0.5, 2.0],
                    [0.3, -1.0, 1.0],
                ]);
                assert_eq!(obb::obb(&p, ObbMethod::Pca), obb::pca(&p));
                assert_eq!(obb::obb(&p, ObbMethod::Dito14), obb::dito14(&p));
                assert_eq!(obb::obb(&p, ObbMethod::Dito26), obb::dito26(&p));
                assert_eq!(obb::obb(&p, ObbMethod::Fast), obb::fast(&p));
            }

            #[test]
            fn hull_methods_through_quickhull() {
                let mut s = 7u64;
                let a: Vec<[f64; 3]> = (0..300)
                    .map(|_| [lcg(&mut s) * 3.0, lcg(&mut s), lcg(&mut s) * 0.5])
                    .collect();
                let p = pts(&a);
                let h = quickhull(&p).unwrap();
                for (name, b) in [
                    ("pca_hull", obb::pca_hull(&p).unwrap()),
                    ("tight", obb::tight(&p).unwrap()),
                    ("tight_area", obb::tight_area(&p).unwrap()),
                    ("obb(Tight)", obb::obb(&p, ObbMethod::Tight).unwrap()),
                    ("obb(PcaHull)", obb::obb(&p, ObbMethod::PcaHull).unwrap()),
                ] {
                    check_box(name, &b, &p);
                }
                assert_eq!(obb::pca_hull(&p), obb::pca_hull_of(&p, &h));
                assert_eq!(obb::tight(&p), obb::tight_of(&p, &h, ObbCriterion::Volume));
            }

            #[test]
            fn degenerate_sets() {
                let cases: Vec<(&str, Vec<[f64; 3]>)> = vec![
                    ("one point", vec![[1.5, -2.0, 3.25]]),
                    ("duplicates", vec![[1.0, 2.0, 3.0]; 5]),
                    ("two points", vec![[0.0, 0.0, 0.0], [1.0, 2.0, 3.0]]),
                    (
                        "collinear x",
                        (0..7).map(|i| [i as f64 * 0.5 - 1.0, 2.0, -1.0]).collect(),
                    ),
                    (
                        "collinear tilted",
                        (0..9)
                            .map(|i| [i as f64, 2.0 * i as f64, -(i as f64)])
                            .collect(),
                    ),
                    (
                        "flat z=0",
                        vec![
                            [0.0, 0.0, 0.0],
                            [3.0, 1.0, 0.0],
                            [1.0, 4.0, 0.0],
                            [-2.0, 2.5, 0.0],
                            [0.5, 0.5, 0.0],
                        ],
                    ),
                    (
                        "flat x=2",
                        vec![
                            [2.0, 0.0, 0.0],
                            [2.0, 1.0, 3.0],
                            [2.0, 4.0, 1.0],
                            [2.0, 2.5, -2.0],
                        ],
                    ),
                    (
                        "flat tilted",
                        vec![
                            [0.0, 0.0, 0.0],
                            [1.0, 1.0, 2.0],
                            [2.0, -1.0, 1.0],
                            [3.0, 0.0, 3.0],
                            [1.0, 0.0, 1.0],
                        ],
                    ),
                    (
                        "square with duplicates",
                        vec![
                            [0.0, 0.0, 0.0],
                            [1.0, 0.0, 0.0],
                            [1.0, 1.0, 0.0],
                            [0.0, 1.0, 0.0],
                            [1.0, 1.0, 0.0],
                            [0.0, 0.0, 0.0],
                        ],
                    ),
                    (
                        "cube corners",
                        (0..8)
                            .map(|i| [(i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64])
                            .collect(),
                    ),
                    (
                        "huge",
                        vec![
                            [1e20, 0.0, -1e20],
                            [-1e20, 3e20, 1e20],
                            [2e20, 1e20, 0.0],
                            [0.0, 0.0, 5e19],
                        ],
                    ),
                    (
                        "tiny",
                        vec![
                            [1e-20, 0.0, -1e-20],
                            [-1e-20, 3e-20, 1e-20],
                            [2e-20, 1e-20, 0.0],
                            [0.0, 0.0, 5e-21],
                        ],
                    ),
                    (
                        "subnormal-ish",
                        vec![
                            [1e-39, 0.0, 0.0],
                            [0.0, 2e-39, 0.0],
                            [0.0, 0.0, 3e-39],
                            [1e-39, 1e-39, 1e-39],
                        ],
                    ),
                ];
                for (what, a) in cases {
                    let p = pts(&a);
                    for (name, b) in all_boxes(&p) {
                        check_box(&format!("{what}/{name}"), &b, &p);
                        if what == "one point" || what == "duplicates" {
                            assert_eq!(b.half, Vec3::ZERO, "{what}/{name}: {b:?}");
                        }
                        if what.starts_with("flat z") || what.starts_with("flat x") {
                            assert!(
                                b.half.min_element() == 0.0,
                                "{what}/{name}: no zero half-extent: {b:?}"
                            );
                        }
                        if what == "collinear x" {
                            let mut h = [b.half.x, b.half.y, b.half.z];
                            h.sort_by(|x, y| x.total_cmp(y));
                            assert!(h[0] == 0.0 && h[1] == 0.0, "{what}/{name}: {b:?}");
                        }
                        if what == "square with duplicates" && name.starts_with("tight") {
                            assert!((area(&b) - 2.0).abs() < 1e-5, "{what}/{name}: {b:?}");
                        }
                        if what == "cube corners" && !name.starts_with("pca") {
                            assert!((volume(&b) - 1.0).abs() < 1e-5, "{what}/{name}: {b:?}");
                        }
                    }
                }
            }

            /// A rotated box's 8 corners plus interior points: the tight boxes find it.
            #[test]
            fn known_optimum_rotated_box() {
                let mut s = 11u64;
                for case in 0..12 {
                    let r = random_rot(&mut s);
                    let e = [
                        0.5 + 3.0 * lcg(&mut s),
                        0.5 + 2.0 * lcg(&mut s),
                        0.2 + lcg(&mut s),
                    ];
                    let mut a = Vec::new();
                    for i in 0..8 {
                        let c = [
                            if i & 1 == 0 { -e[0] } else { e[0] },
                            if i & 2 == 0 { -e[1] } else { e[1] },
                            if i & 4 == 0 { -e[2] } else { e[2] },
                        ];
                        a.push(apply(&r, c));
                    }
                    for _ in 0..40 {
                        let u = [
                            (2.0 * lcg(&mut s) - 1.0) * e[0] * 0.9,
                            (2.0 * lcg(&mut s) - 1.0) * e[1] * 0.9,
                            (2.0 * lcg(&mut s) - 1.0) * e[2] * 0.9,
                        ];
                        a.push(apply(&r, u));
                    }
                    let p = pts(&a);
                    let h = hull_of(&p);
                    let vol = 8.0 * e[0] * e[1] * e[2];
                    let ar = 8.0 * (e[0] * e[1] + e[1] * e[2] + e[2] * e[0]);
                    let tol = 1e-6;
                    let bv = obb::tight_of(&p, &h, ObbCriterion::Volume).unwrap();
                    let ba = obb::tight_of(&p, &h, ObbCriterion::Area).unwrap();
                    assert_least(&format!("case {case}"), &bv, &ba, &p, vol, ar, tol);
                    // The fast box and DiTO find this one too (corners are extremal points).
                    let bf = obb::fast(&p).unwrap();
                    assert!(
                        area(&bf) <= ar * 1.01,
                        "case {case}: fast area {} vs {ar}",
                        area(&bf)
                    );
                }
            }

            /// Least boxes that no face of the hull is flush with (each box face holds an
            /// edge): the regular tetrahedron's is the cube through its vertices (volume 8,
            /// area 24 for vertices at (±1, ±1, ±1) with an even number of minus signs), the
            /// regular octahedron's (vertices ±e_i) a cube of side 4/3 (volume 64/27, area
            /// 32/3; the best face-flush box has volume 8/3). Under rotations, where the
            /// AABB is no help. Without the edge-pair candidates the search stopped at twice
            /// the tetrahedron's volume and 9/8 of the octahedron's.
            #[test]
            fn edge_flush_optima_of_regular_solids() {
                let tetra = [
                    [1.0, 1.0, 1.0],
                    [1.0, -1.0, -1.0],
                    [-1.0, 1.0, -1.0],
                    [-1.0, -1.0, 1.0],
                ];
                let octa = [
                    [1.0, 0.0, 0.0],
                    [-1.0, 0.0, 0.0],
                    [0.0, 1.0, 0.0],
                    [0.0, -1.0, 0.0],
                    [0.0, 0.0, 1.0],
                    [0.0, 0.0, -1.0],
                ];
                let solids: [(&str, &[[f64; 3]], f64, f64); 2] = [
                    ("tetrahedron", &tetra, 8.0, 24.0),
                    ("octahedron", &octa, 64.0 / 27.0, 32.0 / 3.0),
                ];
                let mut s = 29u64;
                for (name, a, vol, ar) in solids {
                    for case in 0..10 {
                        let r = random_rot(&mut s);
                        let p = pts(&a.iter().map(|&c| apply(&r, c)).collect::<Vec<_>>());
                        let bv = obb::tight(&p).unwrap();
                        let ba = obb::tight_area(&p).unwrap();
                        // f32 rounding of the rotated corners moves the optimum by ~1e-7;
                        // in f64 the search itself must get within 1e-7.
                        let tol = if (Real::EPSILON as f64) < 1e-10 {
                            1e-7
                        } else {
                            1e-5
                        };
                        let what = format!("{name} case {case}");
                        assert_least(&what, &bv, &ba, &p, vol, ar, tol);
                    }
                }
            }

            /// On small random sets (4 to 15 points) the tight boxes are no worse than any
            /// other method's box by their own criterion (the octahedron's face-flush box lost
            /// to the fast one before the edge-pair candidates).
            #[test]
            fn tight_beats_every_method_on_small_sets() {
                // The search is local past its exact candidates: on one of these sets the
                // least-area search's box has a 5.6e-6 smaller volume than the least-volume
                // search's.
                const TOLX: f64 = 1e-5;

                let mut s = 41u64;
                for case in 0..60 {
                    let n = 4 + (lcg(&mut s) * 12.0) as usize;
                    let sc = [
                        0.2 + 2.0 * lcg(&mut s),
                        0.2 + 2.0 * lcg(&mut s),
                        0.2 + 2.0 * lcg(&mut s),
                    ];
                    let r = random_rot(&mut s);
                    let a: Vec<[f64; 3]> = (0..n)
                        .map(|_| {
                            apply(
                                &r,
                                [
                                    (lcg(&mut s) - 0.5) * sc[0],
                                    (lcg(&mut s) - 0.5) * sc[1],
                                    (lcg(&mut s) - 0.5) * sc[2],
                                ],
                            )
                        })
                        .collect();
                    let p = pts(&a);
                    let boxes = all_boxes(&p);
                    let (tv, ta) = (
                        volume(&obb::tight(&p).unwrap()),
                        area(&obb::tight_area(&p).unwrap()),
                    );
                    for (name, b) in &boxes {
                        assert!(
                            tv <= volume(b) * (1.0 + TOLX),
                            "case {case} (n = {n}): tight volume {tv} > {name}'s {}",
                            volume(b)
                        );
                        assert!(
                            ta <= area(b) * (1.0 + TOLX),
                            "case {case} (n = {n}): tight_area area {ta} > {name}'s {}",
                            area(b)
                        );
                    }
                }
            }

            /// Rotating the input rotates the box: the tight boxes' measures do not change
            /// (up to the f32 rounding of the rotated points and the local search).
            #[test]
            fn rotation_equivariance() {
                let mut s = 3u64;
                // An irregular blob: anisotropic noise, no symmetry.
                let base: Vec<[f64; 3]> = (0..400)
                    .map(|_| {
                        let u = [lcg(&mut s) - 0.5, lcg(&mut s) - 0.5, lcg(&mut s) - 0.5];
                        let r2 = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
                        let k = 1.0 / (0.3 + r2.sqrt());
                        [u[0] * 4.0 * k, u[1] * 2.0 * k + 0.3 * u[0], u[2] * k]
                    })
                    .collect();
                let p0 = pts(&base);
                let h0 = hull_of(&p0);
                let v0 = volume(&obb::tight_of(&p0, &h0, ObbCriterion::Volume).unwrap());
                let a0 = area(&obb::tight_of(&p0, &h0, ObbCriterion::Area).unwrap());
                let pc0 = volume(&obb::pca(&p0).unwrap());
                for i in 0..6 {
                    let r = random_rot(&mut s);
                    let p: Vec<Vec3> = base.iter().map(|&x| v(apply(&r, x))).collect();
                    let h = hull_of(&p);
                    let v1 = volume(&obb::tight_of(&p, &h, ObbCriterion::Volume).unwrap());
                    let a1 = area(&obb::tight_of(&p, &h, ObbCriterion::Area).unwrap());
                    let pc1 = volume(&obb::pca(&p).unwrap());
                    assert!(
                        (v1 / v0 - 1.0).abs() < 2e-3,
                        "rotation {i}: tight {v1} vs {v0}"
                    );
                    assert!(
                        (a1 / a0 - 1.0).abs() < 2e-3,
                        "rotation {i}: tight_area {a1} vs {a0}"
                    );
                    assert!(
                        (pc1 / pc0 - 1.0).abs() < 1e-3,
                        "rotation {i}: pca {pc1} vs {pc0}"
                    );
                }
            }

            /// Sets flat up to rounding (uneven stars in a plane, rotated in `f64` and stored in
            /// the twin, and the same as supplied) get the flat answer before any hull: the same
            /// area as `tight_of` on the exact hull (whose search treats such a thin hull as
            /// flat too) to 1e-9 relative, or 64 ε of the twin if larger (`f32`: the two
            /// normals differ by rounding), for both criteria, with exact containment.
            #[test]
            fn sets_flat_up_to_rounding_match_the_hull_search() {
                let mut s = 0xf1a7_u64;
                for set in 0..3 {
                    let arms = 5 + set;
                    let q = star_2d(&mut s, arms, 300, 1.0, [3.0, -1.0]);
                    for k in 0..4 {
                        let r = rot([
                            lcg(&mut s) - 0.5,
                            lcg(&mut s) - 0.5,
                            lcg(&mut s) - 0.5,
                            lcg(&mut s) - 0.5,
                        ]);
                        let a: Vec<[f64; 3]> = q
                            .iter()
                            .map(|p| {
                                let p = [p[0], p[1], 0.0];
                                if k == 0 {
                                    p
                                } else {
                                    apply(&r, p)
                                }
                            })
                            .collect();
                        let p = pts(&a);
                        let h = hull_of(&p);
                        for (crit, b) in [
                            (ObbCriterion::Volume, obb::tight(&p).unwrap()),
                            (ObbCriterion::Area, obb::tight_area(&p).unwrap()),
                        ] {
                            let name = format!("star {set}/{k} {crit:?}");
                            check_box(&name, &b, &p);
                            let via_hull = obb::tight_of(&p, &h, crit).unwrap();
                            let ratio = area(&b) / area(&via_hull);
                            let tol = (64.0 * Real::EPSILON as f64).max(1e-9);
                            assert!(
                                (ratio - 1.0).abs() <= tol,
                                "{name}: area {} against {} through the hull",
                                area(&b),
                                area(&via_hull)
                            );
                        }
                    }
                }
            }

            /// The shared meshes under 8 fixed random rotations: the tight boxes' measures do
            /// not depend on the orientation (within 1e-4 relative of the box as supplied):
            /// volume for `tight`, area for `tight_area`; for the flat meshes, whose rotated
            /// copies are slabs of rounding-noise thickness, area for both (a thin slab's
            /// least-volume box is its least-area rectangle times its thickness). The rotated
            /// points are rounded to the twin (not at all in `f64`, so nothing stays exactly
            /// coplanar there).
            #[test]
            fn shared_meshes_rotation_invariant() {
                let files = obj_points::mesh_files();
                let mut s = 0x5eed_u64;
                let rots: Vec<[[f64; 3]; 3]> = (0..8)
                    .map(|_| {
                        rot([
                            lcg(&mut s) - 0.5,
                            lcg(&mut s) - 0.5,
                            lcg(&mut s) - 0.5,
                            lcg(&mut s) - 0.5,
                        ])
                    })
                    .collect();
                let mut checked = 0;
                for path in files {
                    let name = path.file_name().unwrap().to_string_lossy().to_string();
                    let a = obj_points::referenced_points(&path);
                    let flat = a.iter().all(|x| x[2] == 0.0);
                    let measure = |p: &[Vec3]| {
                        let h = hull_of(p);
                        let bv = obb::tight_of(p, &h, ObbCriterion::Volume).unwrap();
                        let ba = obb::tight_of(p, &h, ObbCriterion::Area).unwrap();
                        check_box(&name, &bv, p);
                        check_box(&name, &ba, p);
                        (if flat { area(&bv) } else { volume(&bv) }, area(&ba))
                    };
                    let (v0, a0) = measure(&pts(&a));
                    assert!(v0 > 0.0 && a0 > 0.0, "{name}: {v0} {a0}");
                    for (i, r) in rots.iter().enumerate() {
                        let p: Vec<Vec3> = a.iter().map(|&x| v(apply(r, x))).collect();
                        let (v1, a1) = measure(&p);
                        let what = if flat { "area" } else { "volume" };
                        assert!(
                            (v1 / v0 - 1.0).abs() <= 1e-4,
                            "{name} rotation {i}: tight {what} {v1} vs {v0} as supplied"
                        );
                        assert!(
                            (a1 / a0 - 1.0).abs() <= 1e-4,
                            "{name} rotation {i}: tight_area area {a1} vs {a0} as supplied"
                        );
                        checked += 1;
                    }
                }
                println!("rotated meshes checked: {checked}");
            }

            /// The shared meshes: containment, valid axes, flat meshes flat, tight ≤ others.
            #[test]
            fn shared_meshes() {
                let files = obj_points::mesh_files();
                let count = files.len();
                for path in files {
                    let name = path.file_name().unwrap().to_string_lossy().to_string();
                    let a = obj_points::referenced_points(&path);
                    let p = pts(&a);
                    let flat = a.iter().all(|x| x[2] == 0.0);
                    let boxes = all_boxes(&p);
                    let vmin = boxes
                        .iter()
                        .map(|(_, b)| volume(b))
                        .fold(f64::INFINITY, f64::min);
                    let amin = boxes
                        .iter()
                        .map(|(_, b)| area(b))
                        .fold(f64::INFINITY, f64::min);
                    for (m, b) in &boxes {
                        check_box(&format!("{name}/{m}"), b, &p);
                        if flat {
                            assert_eq!(b.half.min_element(), 0.0, "{name}/{m}: {b:?}");
                        }
                        if *m == "tight" && !flat {
                            assert!(
                                volume(b) <= vmin * (1.0 + 1e-6),
                                "{name}/tight: {} vs {vmin}",
                                volume(b)
                            );
                        }
                        if *m == "tight_area" {
                            assert!(
                                area(b) <= amin * (1.0 + 1e-6),
                                "{name}/tight_area: {} vs {amin}",
                                area(b)
                            );
                        }
                    }
                }
                println!("shared meshes checked: {count}");
            }
        }
    };
}

twin!(f32_twin, f32);
twin!(f64_twin, f64);
