//! The default fast OBB, `bound::obb::fast` (RTR4 §22.3.4), both twins.
//!
//! - Containment is exact on every input: `|(p − c)·a_i| ≤ h_i` with the stored values,
//!   checked in rationals (a float filter with a proven error bound decides the clear cases;
//!   anything within the bound goes to `support::q`), zero tolerance. Axes pass `Obb::new`.
//! - Degenerate and extreme inputs: one point, two points, duplicates, collinear, flat (zero
//!   half-extent along an axis-aligned normal), huge, tiny and mixed magnitudes, large clouds
//!   (so the refinement's budget grows), coordinates near the largest finite value (a box or
//!   `BoundError::Overflow`, never a panic).
//! - Quality on the shared meshes (skipped with a message when they are absent): surface area
//!   relative to the tightest box known (`tight_area`, `tight`, `fast` itself), as supplied and
//!   under fixed rotations: mean ≤ 1.04 and every case ≤ 1.12.
#[path = "support/obj_points.rs"]
mod obj_points;
#[path = "support/ref_bound.rs"]
mod ref_bound;
mod support;

use ref_bound::{apply, lcg, obb_axis_within as within, random_rot, rot, star_2d};

macro_rules! twin {
    ($m:ident, $T:ident) => {
        mod $m {
            use super::{apply, lcg, obj_points, random_rot, rot, star_2d, within};
            use isect::$T::bound::obb;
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
            fn area(b: &Obb) -> f64 {
                let h = [b.half.x as f64, b.half.y as f64, b.half.z as f64];
                8.0 * (h[0] * h[1] + h[1] * h[2] + h[2] * h[0])
            }

            /// Valid axes and exact containment of every point.
            fn check(name: &str, b: &Obb, p: &[Vec3]) {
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

            /// The fast box of `a`, checked.
            fn fast_checked(name: &str, a: &[[f64; 3]]) -> Obb {
                let p = pts(a);
                let b = obb::fast(&p).unwrap_or_else(|e| panic!("{name}: {e:?}"));
                check(name, &b, &p);
                b
            }

            proptest! {
                #![proptest_config(ProptestConfig::with_cases(64))]

                #[test]
                fn containment_random(
                    a in proptest::collection::vec(super::support::gen::vec3(), 1..80)
                ) {
                    fast_checked("random", &a);
                }

                #[test]
                fn containment_hard_magnitudes(
                    a in proptest::collection::vec(super::support::gen::vec3_hard(), 1..40)
                ) {
                    fast_checked("hard", &a);
                }

                #[test]
                fn containment_rotated_slabs(
                    q in super::support::gen::quaternion(),
                    e in [0.001f64..5.0, 0.001f64..5.0, 0.0f64..5.0],
                    n in 1usize..400,
                    scale in prop_oneof![Just(1.0f64), Just(1e-20), Just(1e20), Just(3.0e-12)],
                    seed in 0u64..10_000,
                ) {
                    // Needles, slabs and bricks of up to 400 points (the refinement's budget
                    // depends on the count), at several magnitudes.
                    let r = rot(q);
                    let mut s = seed;
                    let a: Vec<[f64; 3]> = (0..n)
                        .map(|_| {
                            let u = [lcg(&mut s) - 0.5, lcg(&mut s) - 0.5, lcg(&mut s) - 0.5];
                            let w = apply(&r, [u[0] * e[0], u[1] * e[1], u[2] * e[2]]);
                            [w[0] * scale, w[1] * scale, w[2] * scale + 7.0 * scale]
                        })
                        .collect();
                    fast_checked("slab", &a);
                }

                #[test]
                fn containment_duplicated_subsets(
                    base in proptest::collection::vec(super::support::gen::vec3(), 1..6),
                    reps in 1usize..60,
                ) {
                    // Few distinct points, many copies: extremal points and face points repeat.
                    let a: Vec<[f64; 3]> =
                        (0..reps * base.len()).map(|i| base[i % base.len()]).collect();
                    fast_checked("duplicates", &a);
                }
            }

            #[test]
            fn errors() {
                assert_eq!(obb::fast(&[]), Err(BoundError::Empty));
                let p = [Vec3::ZERO, Vec3::new(1.0, Real::NAN, 0.0), Vec3::ONE];
                assert_eq!(obb::fast(&p), Err(BoundError::NonFinite { index: 1 }));
                let p = [Vec3::ZERO, Vec3::ONE, Vec3::new(0.0, 0.0, Real::INFINITY)];
                assert_eq!(obb::fast(&p), Err(BoundError::NonFinite { index: 2 }));
            }

            #[test]
            fn degenerate_sets() {
                let line: Vec<[f64; 3]> = (0..50)
                    .map(|i| [i as f64 * 0.25, -0.5 * i as f64, 3.0 + i as f64])
                    .collect();
                let mut s = 5u64;
                let disc: Vec<[f64; 3]> = (0..300)
                    .map(|_| {
                        let t = lcg(&mut s) * std::f64::consts::TAU;
                        let r = lcg(&mut s).sqrt();
                        [r * t.cos() + 4.0, 2.0 * r * t.sin() - 1.0, 0.0]
                    })
                    .collect();
                let cases: Vec<(&str, Vec<[f64; 3]>)> = vec![
                    ("one point", vec![[1.5, -2.0, 3.25]]),
                    ("one point at the origin", vec![[0.0; 3]]),
                    ("duplicates", vec![[1.0, 2.0, 3.0]; 70]),
                    ("two points", vec![[0.0, 0.0, 0.0], [1.0, 2.0, 3.0]]),
                    ("two points, axis", vec![[0.0, 0.0, 0.0], [0.0, 0.0, 5.0]]),
                    ("collinear tilted", line.clone()),
                    ("collinear, repeated", [line.clone(), line.clone()].concat()),
                    ("flat disc z=0", disc.clone()),
                    ("flat x=2", disc.iter().map(|p| [2.0, p[0], p[1]]).collect()),
                    (
                        "flat tilted",
                        disc.iter()
                            .map(|p| [p[0], p[1], 0.5 * p[0] - p[1]])
                            .collect(),
                    ),
                    (
                        "huge",
                        disc.iter()
                            .map(|p| [p[0] * 1e20, p[1] * 1e20, p[0] * 3e19])
                            .collect(),
                    ),
                    (
                        "tiny",
                        disc.iter()
                            .map(|p| [p[0] * 1e-20, p[1] * 1e-20, p[0] * 3e-21])
                            .collect(),
                    ),
                    (
                        "tiny offset from huge",
                        line.iter().map(|p| [1e15 + p[0], p[1], p[2]]).collect(),
                    ),
                    (
                        "mixed magnitudes",
                        vec![
                            [1e-30, 0.0, 0.0],
                            [1e10, 1.0, -1e-25],
                            [0.0, 1e-5, 2.0],
                            [-3.0, 1e12, 1e-40],
                        ],
                    ),
                ];
                for (name, a) in &cases {
                    let b = fast_checked(name, a);
                    let p = pts(a);
                    let flat_z = p.iter().all(|x| x.z == p[0].z);
                    let flat_x = p.iter().all(|x| x.x == p[0].x);
                    if flat_z || flat_x {
                        assert_eq!(b.half.min_element(), 0.0, "{name}: {b:?}");
                    }
                    if p.iter().all(|x| *x == p[0]) {
                        assert_eq!(b.half, Vec3::ZERO, "{name}: {b:?}");
                    }
                }
            }

            /// The box pass's `f32` filter: many points within a few ulps of the box's faces
            /// (each point repeated with nudges of a few `f32` ulps, so the exact pass must
            /// choose among near-ties the `f32` values cannot order), at several magnitudes and
            /// offsets, and a large flat set (most points on two faces: the whole-input path).
            #[test]
            fn near_ties_at_faces() {
                let mut s = 99u64;
                for case in 0..12 {
                    let r = random_rot(&mut s);
                    let scale = [1.0, 1e-9, 1e12, 3.0][case % 4];
                    let off = [0.0, 1e3, -7.5e5, 1e9][case / 4 % 4];
                    let mut a = Vec::new();
                    for _ in 0..1500 {
                        let u = [
                            2.0 * lcg(&mut s) - 1.0,
                            2.0 * lcg(&mut s) - 1.0,
                            2.0 * lcg(&mut s) - 1.0,
                        ];
                        // Half the points pushed onto a face of the unit cube.
                        let mut u = u;
                        if lcg(&mut s) < 0.5 {
                            let k = (lcg(&mut s) * 3.0) as usize % 3;
                            u[k] = u[k].signum();
                        }
                        let w = apply(&r, u);
                        let p = [
                            w[0] * scale + off,
                            w[1] * scale - off,
                            w[2] * scale + 0.5 * off,
                        ];
                        let p = v(p);
                        a.push(f(p));
                        // Nudges of the same point by a few f32 ulps (the f32 pass's own
                        // resolution, so its order of these can be wrong).
                        for _ in 0..2 {
                            let q = f(p)
                                .map(|x| x + x.abs() * 2f64.powi(-24) * 4.0 * (lcg(&mut s) - 0.5));
                            a.push(q);
                        }
                    }
                    fast_checked(&format!("near ties {case}"), &a);
                }
                let flat: Vec<[f64; 3]> = (0..3000)
                    .map(|i| {
                        let t = lcg(&mut s);
                        [t * 5.0, (i % 2) as f64, lcg(&mut s) * 0.5]
                    })
                    .collect();
                fast_checked("two planes", &flat);
            }

            /// Coordinates near the largest finite value: a contained box or `Overflow`.
            #[test]
            fn near_overflow() {
                let m = Real::MAX as f64;
                let cases = [
                    vec![[m, m, m], [-m, -m, -m]],
                    vec![
                        [m * 0.9, 0.0, 0.0],
                        [-m * 0.9, 1.0, 0.0],
                        [0.0, m * 0.5, -m * 0.7],
                    ],
                    vec![
                        [m, 0.0, 0.0],
                        [m * 0.99, 1.0, 2.0],
                        [m * 0.98, -1.0, 0.5],
                        [m, 3.0, 1.0],
                    ],
                ];
                for (i, a) in cases.iter().enumerate() {
                    let p = pts(a);
                    match obb::fast(&p) {
                        Ok(b) => check(&format!("near overflow {i}"), &b, &p),
                        Err(BoundError::Overflow { .. }) => {}
                        Err(e) => panic!("near overflow {i}: {e:?}"),
                    }
                }
            }

            /// A rotated box's corners plus interior points: the corners are extremal, so the
            /// fast box finds the box itself (up to the rounding of the points).
            #[test]
            fn known_optimum_rotated_box() {
                let mut s = 17u64;
                for case in 0..24 {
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
                    for _ in 0..(40 + 150 * (case % 4)) {
                        let u = [
                            (2.0 * lcg(&mut s) - 1.0) * e[0] * 0.9,
                            (2.0 * lcg(&mut s) - 1.0) * e[1] * 0.9,
                            (2.0 * lcg(&mut s) - 1.0) * e[2] * 0.9,
                        ];
                        a.push(apply(&r, u));
                    }
                    let b = fast_checked("rotated box", &a);
                    let ar = 8.0 * (e[0] * e[1] + e[1] * e[2] + e[2] * e[0]);
                    assert!(
                        area(&b) <= ar * 1.001,
                        "case {case}: fast area {} vs {ar}",
                        area(&b)
                    );
                }
            }

            /// Where DiTO's frames all lose to the AABB on the extremal points, the refinement
            /// still runs: on suzanne under this rotation the AABB is 1.156× the least area;
            /// the `f32` twin's fast OBB returned that AABB before (the `f64` twin's input
            /// rounds differently and took the other path), and must now come within 6%.
            #[test]
            fn dito_losing_to_the_aabb_is_still_refined() {
                let Some(path) = obj_points::mesh_files()
                    .into_iter()
                    .find(|p| p.file_name().is_some_and(|n| n == "suzanne.obj"))
                else {
                    println!("skip: suzanne.obj not found, DiTO-versus-AABB case not checked");
                    return;
                };
                let r = rot([
                    -0.3526386017158511,
                    -0.08086038520760556,
                    0.22286868212232946,
                    -0.9052276869456782,
                ]);
                let a: Vec<[f64; 3]> = obj_points::referenced_points(&path)
                    .iter()
                    .map(|&p| apply(&r, p))
                    .collect();
                let p = pts(&a);
                let b = obb::fast(&p).unwrap();
                check("suzanne/r", &b, &p);
                let best = area(&obb::tight_area(&p).unwrap());
                let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
                for q in &p {
                    let q = f(*q);
                    for k in 0..3 {
                        lo[k] = lo[k].min(q[k]);
                        hi[k] = hi[k].max(q[k]);
                    }
                }
                let e = [hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]];
                let aabb = 2.0 * (e[0] * e[1] + e[1] * e[2] + e[2] * e[0]);
                assert!(
                    aabb > 1.1 * best,
                    "the case no longer exercises the path: {aabb} {best}"
                );
                assert!(area(&b) <= 1.06 * best, "area {} vs least {best}", area(&b));
            }

            /// The search works in the points' principal frame, so its answer turns with the
            /// input: on skewed, anisotropic clouds (distinct principal values) the box's areas
            /// under 12 random rotations stay within 1% of each other. (The world axes, also
            /// tried, can only help the cloud as given, which is left out.)
            #[test]
            fn quality_does_not_depend_on_orientation() {
                let mut s = 0x0e1u64;
                for (n, sx, sy, sz) in [(400usize, 3.0, 1.7, 0.8), (3000, 2.0, 1.3, 0.5)] {
                    let base: Vec<[f64; 3]> = (0..n)
                        .map(|_| {
                            let (u, v, w) = (lcg(&mut s), lcg(&mut s), lcg(&mut s));
                            // A lopsided blob: squared coordinates give nonzero third moments.
                            [sx * u * u.abs(), sy * (v - 0.2), sz * w * w.abs()]
                        })
                        .collect();
                    let mut areas = Vec::new();
                    for k in 0..12 {
                        let r = random_rot(&mut s);
                        let a: Vec<[f64; 3]> = base.iter().map(|&p| apply(&r, p)).collect();
                        let p = pts(&a);
                        let b = obb::fast(&p).unwrap();
                        check(&format!("blob {n}/{k}"), &b, &p);
                        areas.push(area(&b));
                    }
                    let lo = areas.iter().copied().fold(f64::INFINITY, f64::min);
                    let hi = areas.iter().copied().fold(0.0, f64::max);
                    assert!(hi <= 1.01 * lo, "n = {n}: areas {areas:?}");
                }
            }

            /// The vector passes (AVX2, where the CPU has it) and the scalar passes give the
            /// same box, bit for bit: random clouds of sizes around the block size (padding),
            /// a mesh-like sorted cloud (extremes moving in every block), and the shared meshes
            /// as supplied and rotated. On a CPU without AVX2 both runs are scalar.
            #[test]
            fn scalar_passes_match_vector_passes() {
                use isect::$T::bound::sphere::with_scalar_passes;
                let mut s = 0x5ca1u64;
                let mut sets: Vec<Vec<[f64; 3]>> = Vec::new();
                for n in [1usize, 7, 31, 32, 33, 95, 200, 1000, 4099] {
                    sets.push(
                        (0..n)
                            .map(|_| [lcg(&mut s), lcg(&mut s), lcg(&mut s)])
                            .collect(),
                    );
                }
                let mut sorted: Vec<[f64; 3]> = (0..3000)
                    .map(|_| [lcg(&mut s) * 4.0, lcg(&mut s), lcg(&mut s) * 0.5])
                    .collect();
                sorted.sort_by(|a, b| a[0].total_cmp(&b[0]));
                sets.push(sorted);
                for path in obj_points::mesh_files().iter().take(6) {
                    let base = obj_points::referenced_points(path);
                    let r = random_rot(&mut s);
                    sets.push(base.iter().map(|&p| apply(&r, p)).collect());
                    sets.push(base);
                }
                for (i, a) in sets.iter().enumerate() {
                    let p = pts(a);
                    let vector = obb::fast(&p);
                    let scalar = with_scalar_passes(|| obb::fast(&p));
                    assert_eq!(vector, scalar, "set {i} ({} points)", p.len());
                }
            }

            /// Flat sets (uneven stars in a plane, with interior points) as supplied and under
            /// random rotations: the box's area is within 1e-4 of twice the least-area rectangle
            /// of the points (by brute force over the direction of every pair of points, which
            /// includes every hull edge). The refinement on an extremal subset alone stopped at
            /// local optima up to 1.22× on a rotated alligator.
            #[test]
            fn flat_sets_get_their_least_rectangle() {
                let mut s = 0xf1a7u64;
                for set in 0..4 {
                    let arms = 5 + set;
                    let q = star_2d(&mut s, arms, 240, 1.0 + 0.2 * set as f64, [0.0, 0.0]);
                    let mut least = f64::INFINITY;
                    for i in 0..q.len() {
                        for j in 0..i {
                            let d = [q[j][0] - q[i][0], q[j][1] - q[i][1]];
                            let l = (d[0] * d[0] + d[1] * d[1]).sqrt();
                            if l == 0.0 {
                                continue;
                            }
                            let (u, w) = ([d[0] / l, d[1] / l], [-d[1] / l, d[0] / l]);
                            let (mut a, mut b) = ([f64::INFINITY, f64::NEG_INFINITY], [f64::INFINITY, f64::NEG_INFINITY]);
                            for p in &q {
                                let (x, y) = (p[0] * u[0] + p[1] * u[1], p[0] * w[0] + p[1] * w[1]);
                                a = [a[0].min(x), a[1].max(x)];
                                b = [b[0].min(y), b[1].max(y)];
                            }
                            least = least.min((a[1] - a[0]) * (b[1] - b[0]));
                        }
                    }
                    for k in 0..5 {
                        let a: Vec<[f64; 3]> = if k == 0 {
                            q.iter().map(|p| [p[0], p[1], 0.0]).collect()
                        } else {
                            let r = random_rot(&mut s);
                            q.iter().map(|p| apply(&r, [p[0], p[1], 0.0])).collect()
                        };
                        let b = fast_checked(&format!("star {set}/{k}"), &a);
                        let ratio = area(&b) / (2.0 * least);
                        assert!(
                            ratio <= 1.0 + 1e-4,
                            "star {set}, orientation {k}: area {} over twice the least rectangle {least}: {ratio}",
                            area(&b)
                        );
                    }
                }
            }

            /// The shared meshes, as supplied and under fixed rotations (two for meshes of up
            /// to 20 000 vertices, sixteen for flat ones): containment, flat meshes flat, and the
            /// surface area within the issue's floor of the tightest box known (mean ≤ 1.04 over
            /// the first three orientations of each mesh, each ≤ 1.12, flat ones ≤ 1.001).
            #[test]
            fn shared_meshes_quality() {
                let files = obj_points::mesh_files();
                if files.is_empty() {
                    println!("skip: no shared meshes, quality not checked");
                    return;
                }
                let mut s = 0x0bbu64;
                let mut ratios = Vec::new();
                for path in &files {
                    let name = path.file_name().unwrap().to_string_lossy().to_string();
                    let base = obj_points::referenced_points(path);
                    let flat = base.iter().all(|x| x[2] == 0.0);
                    // Flat meshes under more rotations: their box must be the least rectangle.
                    let nrot = if flat {
                        16
                    } else if base.len() <= 20_000 {
                        2
                    } else {
                        0
                    };
                    for k in 0..=nrot {
                        let a: Vec<[f64; 3]> = if k == 0 {
                            base.clone()
                        } else {
                            let r = random_rot(&mut s);
                            base.iter().map(|&p| apply(&r, p)).collect()
                        };
                        let p = pts(&a);
                        let b = obb::fast(&p).unwrap();
                        check(&format!("{name}/{k}"), &b, &p);
                        if flat && k == 0 {
                            assert_eq!(b.half.min_element(), 0.0, "{name}: {b:?}");
                        }
                        let best = [obb::tight_area(&p), obb::tight(&p)]
                            .iter()
                            .map(|t| area(t.as_ref().unwrap()))
                            .fold(area(&b), f64::min);
                        let ratio = if best > 0.0 { area(&b) / best } else { 1.0 };
                        assert!(ratio <= 1.12, "{name}, orientation {k}: area ratio {ratio}");
                        assert!(
                            !flat || ratio <= 1.001,
                            "flat {name}, orientation {k}: area ratio {ratio}"
                        );
                        if !flat || k <= 2 {
                            ratios.push(ratio);
                        }
                    }
                }
                let mean = ratios.iter().sum::<f64>() / ratios.len() as f64;
                println!(
                    "fast area ratio over {} cases: mean {mean:.4}",
                    ratios.len()
                );
                assert!(mean <= 1.04, "mean area ratio {mean}");
            }
        }
    };
}

twin!(f32_twin, f32);
twin!(f64_twin, f64);
