//! Bounding-volume overlap tests (RTR4 §22.13): sphere/sphere, sphere/AABB (Arvo, quick
//! rejection, branch-free), sphere/OBB, AABB/AABB, k-DOP/k-DOP and OBB/OBB (15-axis SAT),
//! both twins, against the exact rational reference in `support::ref_bv_bv`.
mod support;

use proptest::prelude::*;
use support::gen;
use support::gen::{aabb_any, aabb_grid, hard, quaternion, signed_permutation, vec3_hard};
use support::q::*;
use support::ref_bv_bv as rf;

// ---------------------------------------------------------------------------------------------
// Generators (f64 values exactly representable in f32).

fn extent_grid() -> impl Strategy<Value = f64> {
    (0i32..=8).prop_map(|k| k as f64 / 4.0)
}

fn extent3() -> impl Strategy<Value = [f64; 3]> {
    [gen::extent(), gen::extent(), gen::extent()]
}

fn extent3_grid() -> impl Strategy<Value = [f64; 3]> {
    [extent_grid(), extent_grid(), extent_grid()]
}

/// How far from exact contact a generated pair is placed, in units of 2⁻²⁴ of the contact
/// distance (0: at contact as computed in f64).
fn jitter() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(0.0),
        Just(1.0),
        Just(-1.0),
        Just(4.0),
        Just(-4.0),
        Just(64.0),
        Just(-64.0),
        -3.0f64..3.0
    ]
}

/// `max(a, b)` of two rationals.
fn qmax(a: &Q, b: &Q) -> Q {
    max(a, b)
}

macro_rules! twin {
    ($name:ident, $m:ident) => {
        mod $name {
            use super::*;
            use isect::$m::geom::{Aabb, Kdop, Obb, Sphere};
            use isect::$m::query::{aabb_aabb, kdop_kdop, obb_obb, sphere_box, sphere_sphere, Overlaps};
            use isect::$m::{Real, Vec3};

            const EPS: f64 = Real::EPSILON as f64;
            const MINP: f64 = Real::MIN_POSITIVE as f64;

            fn v(a: [f64; 3]) -> Vec3 {
                Vec3::new(a[0] as Real, a[1] as Real, a[2] as Real)
            }
            fn f(a: Vec3) -> [f64; 3] {
                [a.x as f64, a.y as f64, a.z as f64]
            }
            fn aabb(lo: [f64; 3], hi: [f64; 3]) -> Aabb {
                Aabb { min: v(lo), max: v(hi) }
            }
            fn sph(c: [f64; 3], r: f64) -> Sphere {
                Sphere { center: v(c), radius: r as Real }
            }
            /// A rotation computed in `Real` from a quaternion: axes = columns.
            fn rotation(qt: [f64; 4]) -> [Vec3; 3] {
                let l = qt.iter().map(|x| x * x).sum::<f64>().sqrt();
                let (w, x, y, z) = (
                    (qt[0] / l) as Real,
                    (qt[1] / l) as Real,
                    (qt[2] / l) as Real,
                    (qt[3] / l) as Real,
                );
                let (xx, yy, zz) = (x * x, y * y, z * z);
                let (xy, xz, yz) = (x * y, x * z, y * z);
                let (wx, wy, wz) = (w * x, w * y, w * z);
                [
                    Vec3::new(1.0 - 2.0 * (yy + zz), 2.0 * (xy + wz), 2.0 * (xz - wy)),
                    Vec3::new(2.0 * (xy - wz), 1.0 - 2.0 * (xx + zz), 2.0 * (yz + wx)),
                    Vec3::new(2.0 * (xz + wy), 2.0 * (yz - wx), 1.0 - 2.0 * (xx + yy)),
                ]
            }
            fn perm_axes(k: usize) -> [Vec3; 3] {
                let a = signed_permutation(k);
                [v(a[0]), v(a[1]), v(a[2])]
            }
            fn obbf(b: &Obb) -> rf::ObbF {
                rf::ObbF {
                    c: f(b.center),
                    axes: [f(b.axes[0]), f(b.axes[1]), f(b.axes[2])],
                    h: f(b.half),
                }
            }
            /// The exact orthonormality defect `max |aᵢ·aₖ − δᵢₖ|`, as f64.
            fn defect(axes: &[Vec3; 3]) -> f64 {
                let mut worst = 0.0f64;
                for i in 0..3 {
                    for k in 0..3 {
                        let d = dot(&q3(f(axes[i])), &q3(f(axes[k]))) - qi((i == k) as i64);
                        worst = worst.max(to_f64(&abs(&d)));
                    }
                }
                worst
            }

            // ---------------------------------------------------------------------------------
            // Sphere/sphere.

            proptest! {
                #![proptest_config(ProptestConfig::with_cases(600))]

                /// overlap_exact equals the reference; overlap is conservative within its bound;
                /// tangency is frequent (the second radius is the rounded contact radius).
                #[test]
                fn sphere_sphere_props(c1 in gen::vec3(), c2 in gen::vec3(), r1 in gen::extent(), r2 in gen::extent(),
                                       tangent in any::<bool>(), neg in any::<bool>()) {
                    let r2 = if tangent {
                        ((v(c1) - v(c2)).length() - r1 as Real) as f64
                    } else { r2 };
                    let r2 = if neg { -r2 } else { r2 };
                    let (a, b) = (sph(c1, r1), sph(c2, r2));
                    let gap = rf::sphere_sphere_gap(c1, r1, c2, b.radius as f64);
                    let exact = sgn(&gap) <= 0;
                    prop_assert_eq!(sphere_sphere::overlap_exact(&a, &b), exact);
                    let fast = sphere_sphere::overlap(&a, &b);
                    if exact {
                        prop_assert!(fast, "conservative: exact overlap but fast says no");
                    } else if fast {
                        let rr = abs(&q(r1)) + abs(&q(b.radius as f64));
                        let bound = q(13.0 * EPS) * &rr * &rr + q(MINP);
                        prop_assert!(gap <= bound, "gap {} above bound", to_f64(&gap));
                    }
                    prop_assert_eq!(a.overlaps(&b), fast);
                }

                #[test]
                fn sphere_sphere_grid(c1 in gen::vec3_grid(), c2 in gen::vec3_grid(), r1 in extent_grid(), r2 in extent_grid()) {
                    let (a, b) = (sph(c1, r1), sph(c2, r2));
                    let exact = rf::sphere_sphere(c1, r1, c2, r2);
                    prop_assert_eq!(sphere_sphere::overlap(&a, &b), exact);
                    prop_assert_eq!(sphere_sphere::overlap_exact(&a, &b), exact);
                }
            }

            // ---------------------------------------------------------------------------------
            // Sphere/AABB and sphere/OBB.

            /// The documented bound of the AABB methods: `3ε·max(d, r²) + 4·MIN_POSITIVE·ε`.
            fn sphere_box_bound_ok(d: &Q, r: f64) -> bool {
                let r2 = q(r) * q(r);
                let diff = abs(&(d - &r2));
                diff <= q(3.0 * EPS) * qmax(d, &r2) + q(4.0 * MINP * EPS)
            }

            proptest! {
                #![proptest_config(ProptestConfig::with_cases(800))]

                /// sphere_aabb_exact equals the reference; arvo, quick_reject and branchless
                /// differ from it only within the documented bound; radii are often the rounded
                /// contact radius.
                #[test]
                fn sphere_aabb_props(c in gen::vec3(), (lo, hi) in aabb_any(), r in gen::extent(), tangent in any::<bool>()) {
                    let b = aabb(lo, hi);
                    let d = rf::point_box_dist2(c, lo, hi);
                    let r = if tangent { to_f64(&d).sqrt() as Real as f64 } else { r };
                    let s = sph(c, r);
                    let exact = d <= q(r) * q(r);
                    prop_assert_eq!(sphere_box::sphere_aabb_exact(&s, &b), exact);
                    for (name, got) in [
                        ("arvo", sphere_box::arvo(&s, &b)),
                        ("quick_reject", sphere_box::quick_reject(&s, &b)),
                        ("branchless", sphere_box::branchless(&s, &b)),
                    ] {
                        if got != exact {
                            prop_assert!(sphere_box_bound_ok(&d, r), "{} outside its bound: d {} r {}", name, to_f64(&d), r);
                        }
                    }
                    prop_assert_eq!(s.overlaps(&b), sphere_box::arvo(&s, &b));
                    prop_assert_eq!(b.overlaps(&s), sphere_box::arvo(&s, &b));
                }

                /// On grid inputs all four AABB methods agree with the reference.
                #[test]
                fn sphere_aabb_grid(c in gen::vec3_grid(), (lo, hi) in aabb_grid(), r in extent_grid()) {
                    let (s, b) = (sph(c, r), aabb(lo, hi));
                    let exact = rf::sphere_aabb(c, r, lo, hi);
                    prop_assert_eq!(sphere_box::arvo(&s, &b), exact);
                    prop_assert_eq!(sphere_box::quick_reject(&s, &b), exact);
                    prop_assert_eq!(sphere_box::branchless(&s, &b), exact);
                    prop_assert_eq!(sphere_box::sphere_aabb_exact(&s, &b), exact);
                }

                /// Sphere/OBB with signed-permutation axes on the grid: both methods equal the
                /// true ball/box reference (the frame distance equals the distance).
                #[test]
                fn sphere_obb_grid(c in gen::vec3_grid(), o in gen::vec3_grid(), h in extent3_grid(), k in 0usize..48, r in extent_grid()) {
                    let b = Obb { center: v(o), axes: perm_axes(k), half: v(h) };
                    let s = sph(c, r);
                    // The box as an AABB: its half-extents permuted by the axes.
                    let ax = signed_permutation(k);
                    let mut he = [0.0; 3];
                    for i in 0..3 {
                        for j in 0..3 {
                            he[j] += h[i] * ax[i][j].abs();
                        }
                    }
                    let lo = [o[0] - he[0], o[1] - he[1], o[2] - he[2]];
                    let hi = [o[0] + he[0], o[1] + he[1], o[2] + he[2]];
                    let exact = rf::sphere_aabb(c, r, lo, hi);
                    prop_assert_eq!(sphere_box::sphere_obb(&s, &b), exact);
                    prop_assert_eq!(sphere_box::sphere_obb_exact(&s, &b), exact);
                    prop_assert_eq!(s.overlaps(&b), exact);
                }

                /// Sphere/OBB with rotations built in `Real`: sphere_obb_exact equals the frame
                /// reference; sphere_obb differs only when `|dist − r| ≤ 6ε·(‖c − o‖₁ + Σh + r)`.
                #[test]
                fn sphere_obb_random(c in gen::vec3(), o in gen::vec3(), h in extent3(), qt in quaternion(),
                                     r in gen::extent(), tangent in any::<bool>()) {
                    let b = Obb { center: v(o), axes: rotation(qt), half: v(h) };
                    let ax = [f(b.axes[0]), f(b.axes[1]), f(b.axes[2])];
                    let d = rf::sphere_obb_dist2(c, o, ax, h);
                    let r = if tangent { to_f64(&d).sqrt() as Real as f64 } else { r };
                    let s = sph(c, r);
                    let exact = d <= q(r) * q(r);
                    prop_assert_eq!(sphere_box::sphere_obb_exact(&s, &b), exact);
                    if sphere_box::sphere_obb(&s, &b) != exact {
                        let l1: f64 = (0..3).map(|k| (c[k] - o[k]).abs()).sum::<f64>() + h.iter().sum::<f64>() + r;
                        let delta = q(6.0 * EPS * l1 * (1.0 + 1e-9));
                        let lo = qmax(&(q(r) - &delta), &zero());
                        let hi = q(r) + &delta;
                        prop_assert!(&lo * &lo <= d && d <= &hi * &hi, "sphere_obb outside its bound");
                    }
                }

                /// Mixed magnitudes: the exact methods equal the references where plain f64
                /// arithmetic would round.
                #[test]
                fn exact_on_hard_inputs(c in vec3_hard(), p in vec3_hard(), e in vec3_hard(), r in hard(), qt in quaternion(),
                                        tangent in any::<bool>()) {
                    let lo = v(p);
                    let hi = lo + v(e).abs();
                    let (lo, hi) = (f(lo), f(hi));
                    let d = rf::point_box_dist2(c, lo, hi);
                    let rr = if tangent { to_f64(&d).sqrt() as Real as f64 } else { r };
                    let s = sph(c, rr);
                    prop_assert_eq!(sphere_box::sphere_aabb_exact(&s, &aabb(lo, hi)), rf::sphere_aabb(c, s.radius as f64, lo, hi));
                    let b = Obb { center: v(p), axes: rotation(qt), half: v(e).abs() };
                    let ob = obbf(&b);
                    let d = rf::sphere_obb_dist2(c, ob.c, ob.axes, ob.h);
                    let rr = if tangent { to_f64(&d).sqrt() as Real as f64 } else { r.abs() };
                    let s = sph(c, rr);
                    prop_assert_eq!(sphere_box::sphere_obb_exact(&s, &b), d <= q(s.radius as f64) * q(s.radius as f64));
                    // Sphere/sphere with the other centre at p.
                    let t = if tangent { ((v(c) - v(p)).length() - s.radius) as f64 } else { e[0] };
                    let s2 = sph(p, t);
                    prop_assert_eq!(sphere_sphere::overlap_exact(&s, &s2), rf::sphere_sphere(c, s.radius as f64, p, s2.radius as f64));
                }
            }

            #[test]
            fn sphere_box_hand_cases() {
                let b = aabb([0.0; 3], [1.0; 3]);
                let all = |s: &Sphere, want: bool| {
                    assert_eq!(sphere_box::arvo(s, &b), want, "arvo {s:?}");
                    assert_eq!(sphere_box::quick_reject(s, &b), want, "qri {s:?}");
                    assert_eq!(sphere_box::branchless(s, &b), want, "branchless {s:?}");
                    assert_eq!(sphere_box::sphere_aabb_exact(s, &b), want, "exact {s:?}");
                    let o = Obb::from_aabb(&b);
                    assert_eq!(sphere_box::sphere_obb(s, &o), want, "obb {s:?}");
                    assert_eq!(sphere_box::sphere_obb_exact(s, &o), want, "obb exact {s:?}");
                };
                all(&sph([2.0, 0.5, 0.5], 1.0), true); // face touching
                all(&sph([2.0, 0.5, 0.5], 0.75), false);
                all(&sph([-0.5, -0.5, 0.5], 0.5), false); // edge: distance √0.5 > 0.5
                all(&sph([-0.75, -1.0, 0.5], 1.25), true); // edge touching: 3-4-5
                all(&sph([-0.75, -1.0, 0.5], 1.0), false);
                // Corner tangency at an irrational radius: only the exact method is asked.
                let rt = 3.0f64.sqrt() as Real as f64;
                assert_eq!(sphere_box::sphere_aabb_exact(&sph([2.0, 2.0, 2.0], rt), &b), q(rt) * q(rt) >= qi(3));
                all(&sph([-1.0, -2.0, -2.0], 3.0), true); // corner touching: distance 3
                all(&sph([0.5, 0.5, 0.5], 0.0), true); // point inside
                all(&sph([1.0, 1.0, 1.0], 0.0), true); // point on the corner
                all(&sph([1.0, 1.0, 1.25], 0.0), false);
                all(&sph([1.0, 1.0, 1.25], -0.25), true); // negative radius: by magnitude
                // Flat box (a square) and a sphere touching it from above.
                let flat = aabb([0.0, 0.0, 0.0], [1.0, 1.0, 0.0]);
                let s = sph([0.5, 0.5, 2.0], 2.0);
                assert!(sphere_box::arvo(&s, &flat) && sphere_box::quick_reject(&s, &flat));
                assert!(sphere_box::branchless(&s, &flat) && sphere_box::sphere_aabb_exact(&s, &flat));
                // Exact beyond float reach: a sphere whose squared distance exceeds r² by an ulp.
                let r = 1.0 as Real + 2.0 * Real::EPSILON;
                let s = Sphere { center: Vec3::new(2.0 + Real::EPSILON * 4.0, 0.5, 0.5), radius: r };
                assert!(!sphere_box::sphere_aabb_exact(&s, &b));
                let s = Sphere { center: Vec3::new(2.0 + Real::EPSILON * 2.0, 0.5, 0.5), radius: r };
                assert!(sphere_box::sphere_aabb_exact(&s, &b));
                assert!(sphere_box::arvo(&s, &b) && sphere_box::quick_reject(&s, &b) && sphere_box::branchless(&s, &b));
                // Huge and tiny scales.
                for sc in [1e15, 1e-15, 1e-20] {
                    let sc = sc as Real;
                    let b = Aabb { min: Vec3::ZERO, max: Vec3::splat(sc) };
                    let t = Sphere { center: Vec3::new(2.0 * sc, 0.5 * sc, 0.5 * sc), radius: sc };
                    let m = Sphere { radius: 0.75 * sc, ..t };
                    for (s, want) in [(t, true), (m, false)] {
                        assert_eq!(sphere_box::arvo(&s, &b), want, "{sc}");
                        assert_eq!(sphere_box::quick_reject(&s, &b), want);
                        assert_eq!(sphere_box::branchless(&s, &b), want);
                        assert_eq!(sphere_box::sphere_aabb_exact(&s, &b), want);
                    }
                }
                // The exact method is exact at 1e20 where r² overflows f32.
                let sc = 1e20 as Real;
                let b = Aabb { min: Vec3::ZERO, max: Vec3::splat(sc) };
                let s = Sphere { center: Vec3::new(2.0 * sc, 0.5 * sc, 0.5 * sc), radius: 0.75 * sc };
                assert!(!sphere_box::sphere_aabb_exact(&s, &b));
                let s = Sphere { radius: sc, ..s };
                assert!(sphere_box::sphere_aabb_exact(&s, &b));
                assert!(sphere_box::arvo(&s, &b)); // true (exact) or by overflow: never a miss
            }

            #[test]
            fn sphere_nan() {
                let b = aabb([0.0; 3], [1.0; 3]);
                let nan = Real::NAN;
                let spheres = [
                    Sphere { center: Vec3::new(nan, 0.5, 0.5), radius: 1.0 },
                    Sphere { center: Vec3::splat(0.5), radius: nan },
                ];
                let boxes = [
                    b,
                    Aabb { min: Vec3::new(nan, 0.0, 0.0), max: Vec3::ONE },
                    Aabb { min: Vec3::ZERO, max: Vec3::new(1.0, nan, 1.0) },
                ];
                for s in &spheres {
                    for bb in &boxes {
                        assert!(!sphere_box::arvo(s, bb));
                        assert!(!sphere_box::quick_reject(s, bb));
                        assert!(!sphere_box::branchless(s, bb));
                        assert!(!sphere_box::sphere_aabb_exact(s, bb));
                    }
                    let o = Obb::from_aabb(&b);
                    assert!(!sphere_box::sphere_obb(s, &o));
                    assert!(!sphere_box::sphere_obb_exact(s, &o));
                    assert!(!sphere_sphere::overlap(s, s));
                    assert!(!sphere_sphere::overlap_exact(s, s));
                }
                let inside = Sphere { center: Vec3::splat(0.5), radius: 1.0 };
                for bb in &boxes[1..] {
                    assert!(!sphere_box::arvo(&inside, bb));
                    assert!(!sphere_box::quick_reject(&inside, bb));
                    assert!(!sphere_box::branchless(&inside, bb));
                    assert!(!sphere_box::sphere_aabb_exact(&inside, bb));
                }
                let no = Obb { half: Vec3::new(nan, 1.0, 1.0), ..Obb::from_aabb(&b) };
                assert!(!sphere_box::sphere_obb(&inside, &no));
                assert!(!sphere_box::sphere_obb_exact(&inside, &no));
                let na = Obb { axes: [Vec3::new(nan, 0.0, 0.0), Vec3::Y, Vec3::Z], ..Obb::from_aabb(&b) };
                assert!(!sphere_box::sphere_obb(&inside, &na));
                // Sphere/sphere: touching, zero radius, huge, tiny.
                let a = Sphere { center: Vec3::ZERO, radius: 1.0 };
                let t = Sphere { center: Vec3::new(3.0, 0.0, 0.0), radius: 2.0 };
                assert!(sphere_sphere::overlap(&a, &t) && sphere_sphere::overlap_exact(&a, &t));
                let p = Sphere { center: Vec3::new(0.6, 0.8, 0.0), radius: 0.0 };
                assert_eq!(sphere_sphere::overlap_exact(&a, &p), rf::sphere_sphere([0.0; 3], 1.0, f(p.center), 0.0));
                let z = Sphere { center: Vec3::ZERO, radius: 0.0 };
                assert!(sphere_sphere::overlap(&z, &z) && sphere_sphere::overlap_exact(&z, &z));
                for sc in [1e20, 1e-20] {
                    let sc = sc as Real;
                    let a = Sphere { center: Vec3::ZERO, radius: sc };
                    let b = Sphere { center: Vec3::new(3.0 * sc, 0.0, 0.0), radius: 2.0 * sc };
                    let c = Sphere { radius: 1.5 * sc, ..b };
                    assert!(sphere_sphere::overlap_exact(&a, &b));
                    assert!(!sphere_sphere::overlap_exact(&a, &c));
                    assert!(sphere_sphere::overlap(&a, &b));
                }
                // An f32 exact decision that f64 arithmetic alone gets right only by luck: the
                // exact method has a rational fallback (hard property above).
            }

            // ---------------------------------------------------------------------------------
            // AABB/AABB.

            proptest! {
                #![proptest_config(ProptestConfig::with_cases(1000))]

                #[test]
                fn aabb_aabb_exact((lo1, hi1) in aabb_any(), (lo2, hi2) in aabb_any(), (g1, g2) in aabb_grid()) {
                    let exact = rf::aabb_aabb(lo1, hi1, lo2, hi2);
                    let (a, b) = (aabb(lo1, hi1), aabb(lo2, hi2));
                    prop_assert_eq!(aabb_aabb::overlap(&a, &b), exact);
                    prop_assert_eq!(a.overlaps(&b), exact);
                    // Grid boxes, often touching.
                    let c = aabb(g1, g2);
                    prop_assert_eq!(aabb_aabb::overlap(&a, &c), rf::aabb_aabb(lo1, hi1, g1, g2));
                }

                /// The centre/half form is conservative within `ε·(ha + hb)/(1 − u)`, exact on
                /// the grid.
                #[test]
                fn aabb_center_half(ca in gen::vec3(), cb in gen::vec3(), ha in extent3(), hb in extent3(), contact in any::<bool>(),
                                    jit in -3i32..=3) {
                    // With `contact`, put cb within a few ulps of the contact distance on x.
                    let cb = if contact {
                        let x = (ca[0] - (ha[0] + hb[0])) * (1.0 + jit as f64 * 2f64.powi(-24));
                        [x as Real as f64, cb[1], cb[2]]
                    } else { cb };
                    let gap = rf::center_half_gap(ca, ha, cb, hb);
                    let exact = sgn(&gap) <= 0;
                    let fast = aabb_aabb::overlap_center_half(v(ca), v(ha), v(cb), v(hb));
                    if exact {
                        prop_assert!(fast);
                    } else if fast {
                        let smax = (0..3).map(|k| q(ha[k]) + q(hb[k])).fold(zero(), |a, b| qmax(&a, &b));
                        prop_assert!(gap <= q(EPS * (1.0 + EPS)) * smax, "gap {}", to_f64(&gap));
                    }
                }

                #[test]
                fn aabb_center_half_grid(ca in gen::vec3_grid(), cb in gen::vec3_grid(), ha in extent3_grid(), hb in extent3_grid()) {
                    let exact = sgn(&rf::center_half_gap(ca, ha, cb, hb)) <= 0;
                    prop_assert_eq!(aabb_aabb::overlap_center_half(v(ca), v(ha), v(cb), v(hb)), exact);
                    // The same boxes in min/max form.
                    let a = Aabb::from_center_half(v(ca), v(ha)).unwrap();
                    let b = Aabb::from_center_half(v(cb), v(hb)).unwrap();
                    prop_assert_eq!(aabb_aabb::overlap(&a, &b), exact);
                }
            }

            #[test]
            fn aabb_hand_cases() {
                let a = aabb([0.0; 3], [1.0; 3]);
                for (lo, hi, want) in [
                    ([1.0, 0.0, 0.0], [2.0, 1.0, 1.0], true),  // face
                    ([1.0, 1.0, 0.0], [2.0, 2.0, 1.0], true),  // edge
                    ([1.0, 1.0, 1.0], [2.0, 2.0, 2.0], true),  // corner
                    ([1.25, 0.0, 0.0], [2.0, 1.0, 1.0], false),
                    ([0.5, 0.5, 0.5], [0.5, 0.5, 0.5], true),  // point box inside
                    ([0.0, 2.0, 0.0], [1.0, 2.0, 1.0], false), // flat box apart
                    ([-1.0, 1.0, -1.0], [2.0, 1.0, 2.0], true), // flat box on the face
                ] {
                    let b = aabb(lo, hi);
                    assert_eq!(aabb_aabb::overlap(&a, &b), want, "{lo:?}");
                    assert_eq!(aabb_aabb::overlap(&b, &a), want);
                    let (ca, ha) = (a.center(), a.half_extents());
                    let (cb, hb) = (b.center(), b.half_extents());
                    assert_eq!(aabb_aabb::overlap_center_half(ca, ha, cb, hb), want);
                }
                let nan = Aabb { min: Vec3::new(Real::NAN, 0.0, 0.0), max: Vec3::ONE };
                assert!(!aabb_aabb::overlap(&a, &nan) && !aabb_aabb::overlap(&nan, &a));
                assert!(!aabb_aabb::overlap_center_half(Vec3::splat(Real::NAN), Vec3::ONE, Vec3::ZERO, Vec3::ONE));
                assert!(!aabb_aabb::overlap_center_half(Vec3::ZERO, Vec3::splat(Real::NAN), Vec3::ZERO, Vec3::ONE));
                // Huge and tiny, and overflowing sums.
                for sc in [1e20, 1e-20, 1e-40] {
                    let sc = sc as Real;
                    let (c, h) = (Vec3::splat(sc), Vec3::splat(sc));
                    assert!(aabb_aabb::overlap_center_half(c, h, Vec3::new(3.0 * sc, sc, sc), h));
                    assert!(!aabb_aabb::overlap_center_half(c, h, Vec3::new(3.5 * sc, sc, sc), h) || sc == 0.0);
                }
                let m = Real::MAX;
                assert!(aabb_aabb::overlap_center_half(Vec3::ZERO, Vec3::splat(m), Vec3::splat(m), Vec3::splat(m)));
                assert!(!aabb_aabb::overlap_center_half(Vec3::splat(-m), Vec3::ZERO, Vec3::splat(m), Vec3::ZERO));
                let inf = aabb([f64::NEG_INFINITY; 3], [f64::INFINITY; 3]);
                assert!(aabb_aabb::overlap(&a, &inf));
            }

            // ---------------------------------------------------------------------------------
            // k-DOP/k-DOP.

            fn kdop<const N: usize>(min: &[f64], max: &[f64]) -> Kdop<N> {
                let mut k = Kdop::<N> { min: [0.0; N], max: [0.0; N] };
                for i in 0..N {
                    k.min[i] = min[i] as Real;
                    k.max[i] = max[i] as Real;
                }
                k
            }

            fn kdop_case<const N: usize>(a: &[(f64, f64)], b: &[(f64, f64)], offset: [f64; 3]) -> Result<(), TestCaseError> {
                let sorted = |s: &[(f64, f64)]| -> (Vec<f64>, Vec<f64>) {
                    (s.iter().map(|p| p.0.min(p.1)).collect(), s.iter().map(|p| p.0.max(p.1)).collect())
                };
                let (amin, amax) = sorted(&a[..N]);
                let (bmin, bmax) = sorted(&b[..N]);
                let (ka, kb) = (kdop::<N>(&amin, &amax), kdop::<N>(&bmin, &bmax));
                let g0 = rf::kdop_gap(N, &amin, &amax, &bmin, &bmax, [0.0; 3]);
                prop_assert_eq!(kdop_kdop::overlap(&ka, &kb), sgn(&g0) <= 0);
                prop_assert_eq!(ka.overlaps(&kb), sgn(&g0) <= 0);
                let g = rf::kdop_gap(N, &amin, &amax, &bmin, &bmax, offset);
                let exact = sgn(&g) <= 0;
                let o = v(offset);
                prop_assert_eq!(kdop_kdop::overlap_translated_exact(&ka, &kb, o), exact);
                let fast = kdop_kdop::overlap_translated(&ka, &kb, o);
                if exact {
                    prop_assert!(fast);
                } else if fast {
                    // Bound: 2wᵢ on the separating slabs; check against the largest w.
                    let norm1: f64 = offset.iter().map(|x| x.abs()).sum();
                    let mut wmax = 0.0f64;
                    for i in 0..N {
                        let w = 2.0 * EPS * (2.0 * norm1 + amin[i].abs() + amax[i].abs() + bmin[i].abs() + bmax[i].abs());
                        wmax = wmax.max(w);
                    }
                    prop_assert!(g <= q(2.0 * wmax * (1.0 + 1e-6) + 2.0 * MINP));
                }
                Ok(())
            }

            fn slabs<S: Strategy<Value = f64>>(points: impl Fn() -> S) -> impl Strategy<Value = Vec<(f64, f64)>> {
                proptest::collection::vec((points(), points()), 13)
            }

            proptest! {
                #![proptest_config(ProptestConfig::with_cases(400))]

                #[test]
                fn kdop_random(a in prop_oneof![slabs(gen::grid), slabs(gen::coarse), slabs(gen::random)],
                               b in prop_oneof![slabs(gen::grid), slabs(gen::coarse), slabs(gen::random)],
                               offset in gen::vec3(), n in 0usize..4) {
                    match n {
                        0 => kdop_case::<3>(&a, &b, offset)?,
                        1 => kdop_case::<7>(&a, &b, offset)?,
                        2 => kdop_case::<9>(&a, &b, offset)?,
                        _ => kdop_case::<13>(&a, &b, offset)?,
                    }
                }

                /// On the grid the translated test equals the exact one.
                #[test]
                fn kdop_grid(a in slabs(gen::grid), b in slabs(gen::coarse), offset in gen::vec3_grid(), n in 0usize..4) {
                    fn check<const N: usize>(a: &[(f64, f64)], b: &[(f64, f64)], offset: [f64; 3]) -> Result<(), TestCaseError> {
                        let lo = |s: &[(f64, f64)]| s[..N].iter().map(|p| p.0.min(p.1)).collect::<Vec<_>>();
                        let hi = |s: &[(f64, f64)]| s[..N].iter().map(|p| p.0.max(p.1)).collect::<Vec<_>>();
                        let (ka, kb) = (kdop::<N>(&lo(a), &hi(a)), kdop::<N>(&lo(b), &hi(b)));
                        let exact = sgn(&rf::kdop_gap(N, &lo(a), &hi(a), &lo(b), &hi(b), offset)) <= 0;
                        prop_assert_eq!(kdop_kdop::overlap_translated(&ka, &kb, v(offset)), exact);
                        prop_assert_eq!(kdop_kdop::overlap_translated_exact(&ka, &kb, v(offset)), exact);
                        Ok(())
                    }
                    match n {
                        0 => check::<3>(&a, &b, offset)?,
                        1 => check::<7>(&a, &b, offset)?,
                        2 => check::<9>(&a, &b, offset)?,
                        _ => check::<13>(&a, &b, offset)?,
                    }
                }

                /// k-DOPs built from point sets (tight slabs), translated by mixed-magnitude
                /// offsets: the exact method equals the reference.
                #[test]
                fn kdop_from_points(pa in proptest::collection::vec(gen::vec3(), 1..6), pb in proptest::collection::vec(gen::vec3(), 1..6),
                                    offset in vec3_hard()) {
                    let pa: Vec<Vec3> = pa.into_iter().map(v).collect();
                    let pb: Vec<Vec3> = pb.into_iter().map(v).collect();
                    let (ka, kb) = (Kdop::<13>::from_points(&pa).unwrap(), Kdop::<13>::from_points(&pb).unwrap());
                    // b placed near contact with a: shift by a's max minus b's min on slab 3.
                    let f64s = |x: &[Real]| x.iter().map(|&y| y as f64).collect::<Vec<_>>();
                    let g = rf::kdop_gap(13, &f64s(&ka.min), &f64s(&ka.max), &f64s(&kb.min), &f64s(&kb.max), f(v(offset)));
                    prop_assert_eq!(kdop_kdop::overlap_translated_exact(&ka, &kb, v(offset)), sgn(&g) <= 0);
                    let shift = Vec3::splat((ka.max[3] - kb.min[3]) / 3.0);
                    let g = rf::kdop_gap(13, &f64s(&ka.min), &f64s(&ka.max), &f64s(&kb.min), &f64s(&kb.max), f(shift));
                    prop_assert_eq!(kdop_kdop::overlap_translated_exact(&ka, &kb, shift), sgn(&g) <= 0);
                    if sgn(&g) <= 0 {
                        prop_assert!(kdop_kdop::overlap_translated(&ka, &kb, shift));
                    }
                }
            }

            #[test]
            fn kdop_hand_cases() {
                // The reference's normal table is the library's.
                for n in [3usize, 7, 9, 13] {
                    let table = rf::kdop_normals(n);
                    for (i, nrm) in table.iter().enumerate() {
                        let lib = match n {
                            3 => Kdop::<3>::normal(i),
                            7 => Kdop::<7>::normal(i),
                            9 => Kdop::<9>::normal(i),
                            _ => Kdop::<13>::normal(i),
                        };
                        assert_eq!(f(lib), [nrm[0] as f64, nrm[1] as f64, nrm[2] as f64]);
                    }
                }
                let unit = Kdop::<7>::from_points(&[Vec3::ZERO, Vec3::ONE]).unwrap();
                // Touching on the diagonal slab (1,1,1): the cube's corner (1,1,1) against a
                // 14-DOP starting at x+y+z = 3.
                let other = Kdop::<7>::from_points(&[Vec3::new(1.0, 1.0, 1.0), Vec3::new(3.0, 3.0, 3.0)]).unwrap();
                assert!(kdop_kdop::overlap(&unit, &other));
                let apart = Kdop::<7>::from_points(&[Vec3::new(0.5, 1.0, 1.75), Vec3::new(3.0, 3.0, 3.0)]).unwrap();
                // Its AABB slabs overlap the cube's but the diagonal slab separates (3.25 > 3).
                assert!(!kdop_kdop::overlap(&unit, &apart));
                let six_a = Kdop::<3>::from_points(&[Vec3::ZERO, Vec3::ONE]).unwrap();
                let six_b = Kdop::<3>::from_points(&[Vec3::new(0.5, 1.0, 1.75), Vec3::new(3.0, 3.0, 3.0)]).unwrap();
                assert!(!kdop_kdop::overlap(&six_a, &six_b)); // z: 1.75 > 1
                // Translation: into the cube, touching (zero offset), out along the diagonal.
                for o in [Vec3::splat(-0.5), Vec3::ZERO] {
                    assert!(kdop_kdop::overlap_translated(&unit, &other, o));
                    assert!(kdop_kdop::overlap_translated_exact(&unit, &other, o));
                }
                let o = Vec3::splat(0.25);
                assert!(!kdop_kdop::overlap_translated(&unit, &other, o));
                assert!(!kdop_kdop::overlap_translated_exact(&unit, &other, o));
                // Exact where the translation rounds: offset 1 ulp past contact along x.
                let tiny = Vec3::new(Real::EPSILON, 0.0, 0.0);
                let b = Kdop::<3> { min: [1.0, 0.0, 0.0], max: [2.0, 1.0, 1.0] };
                let a = Kdop::<3> { min: [0.0; 3], max: [1.0; 3] };
                assert!(kdop_kdop::overlap_translated_exact(&a, &b, Vec3::ZERO));
                assert!(!kdop_kdop::overlap_translated_exact(&a, &b, tiny));
                assert!(kdop_kdop::overlap_translated(&a, &b, tiny)); // within the slack
                let big = (2.0 as Real).powi(60);
                let huge = Vec3::new(big, 1.0, -big);
                let d = Kdop::<9> { min: [0.0; 9], max: [0.0; 9] };
                // Slab 3 (1,1,0): 2⁶⁰ + 1 (rounds to 2⁶⁰ in f64 in the sum 2⁶⁰ + 1 − 2⁶⁰ order).
                let mut e = d;
                e.min[3] = -big;
                e.max[3] = -big;
                for i in [0usize, 1, 2, 4, 5, 6, 7, 8] {
                    e.min[i] = -1e30;
                    e.max[i] = 1e30;
                }
                let g = rf::kdop_gap(9, &d.min.map(|x| x as f64), &d.max.map(|x| x as f64), &e.min.map(|x| x as f64),
                                     &e.max.map(|x| x as f64), f(huge));
                assert_eq!(kdop_kdop::overlap_translated_exact(&d, &e, huge), sgn(&g) <= 0);
                // NaN.
                let mut n = unit;
                n.min[4] = Real::NAN;
                assert!(!kdop_kdop::overlap(&unit, &n) && !kdop_kdop::overlap(&n, &unit));
                assert!(!kdop_kdop::overlap_translated(&unit, &unit, Vec3::new(Real::NAN, 0.0, 0.0)));
                assert!(!kdop_kdop::overlap_translated_exact(&unit, &unit, Vec3::new(Real::NAN, 0.0, 0.0)));
                assert!(!kdop_kdop::overlap_translated_exact(&unit, &n, Vec3::ZERO));
            }

            // ---------------------------------------------------------------------------------
            // OBB/OBB.

            /// `Δ = 256ε·S + MIN_POSITIVE` for the pair, exactly.
            fn sat_slack(a: &rf::ObbF, b: &rf::ObbF) -> Q {
                let mut s = zero();
                for k in 0..3 {
                    s += abs(&(q(b.c[k]) - q(a.c[k]))) + abs(&q(a.h[k])) + abs(&q(b.h[k]));
                }
                q(256.0 * EPS) * s + q(MINP)
            }

            /// Checks sat_exact against the reference and sat for conservativeness and bound.
            fn check_sat(a: &Obb, b: &Obb) -> Result<bool, TestCaseError> {
                let (fa, fb) = (obbf(a), obbf(b));
                let (exact, worst) = rf::obb_sat(&fa, &fb);
                prop_assert_eq!(obb_obb::sat_exact(a, b), exact, "sat_exact");
                let fast = obb_obb::sat(a, b);
                if exact {
                    prop_assert!(fast, "sat separated boxes that overlap or touch (worst {})", to_f64(&worst));
                } else if fast {
                    let bound = sat_slack(&fa, &fb) * qi(2);
                    prop_assert!(worst <= bound, "sat overlap beyond its bound");
                }
                prop_assert_eq!(a.overlaps(b), fast);
                Ok(exact)
            }

            /// Places `b` near contact with `a` along one of the 15 axes (computed in f64 from
            /// the float fields), `jit` units of 2⁻²⁴ of the contact distance away.
            fn near_contact(a: &Obb, b: &Obb, axis: usize, jit: f64) -> Obb {
                let fa: Vec<[f64; 3]> = a.axes.iter().map(|x| f(*x)).collect();
                let fb: Vec<[f64; 3]> = b.axes.iter().map(|x| f(*x)).collect();
                let l = if axis < 3 {
                    fa[axis]
                } else if axis < 6 {
                    fb[axis - 3]
                } else {
                    let (x, y) = (fa[(axis - 6) / 3], fb[(axis - 6) % 3]);
                    [x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]]
                };
                let len = (l[0] * l[0] + l[1] * l[1] + l[2] * l[2]).sqrt();
                if len < 1e-6 {
                    return *b;
                }
                let l = [l[0] / len, l[1] / len, l[2] / len];
                let d3 = |x: [f64; 3]| (x[0] * l[0] + x[1] * l[1] + x[2] * l[2]).abs();
                let ra: f64 = (0..3).map(|k| (a.half[k] as f64).abs() * d3(fa[k])).sum();
                let rb: f64 = (0..3).map(|k| (b.half[k] as f64).abs() * d3(fb[k])).sum();
                let dist = (ra + rb) * (1.0 + jit * 2f64.powi(-24));
                let c = f(a.center);
                Obb { center: v([c[0] + l[0] * dist, c[1] + l[1] * dist, c[2] + l[2] * dist]), ..*b }
            }

            proptest! {
                #![proptest_config(ProptestConfig::with_cases(500))]

                /// Signed-permutation axes on the grid: sat equals sat_exact equals the
                /// reference.
                #[test]
                fn obb_grid(ca in gen::vec3_grid(), cb in gen::vec3_grid(), ha in extent3_grid(), hb in extent3_grid(),
                            ka in 0usize..48, kb in 0usize..48) {
                    let a = Obb { center: v(ca), axes: perm_axes(ka), half: v(ha) };
                    let b = Obb { center: v(cb), axes: perm_axes(kb), half: v(hb) };
                    let (exact, _) = rf::obb_sat(&obbf(&a), &obbf(&b));
                    prop_assert_eq!(obb_obb::sat(&a, &b), exact);
                    prop_assert_eq!(obb_obb::sat_exact(&a, &b), exact);
                    // The same as AABBs.
                    let aa = |o: &Obb, k: usize, h: [f64; 3]| {
                        let ax = signed_permutation(k);
                        let mut he = [0.0; 3];
                        for i in 0..3 { for j in 0..3 { he[j] += h[i] * ax[i][j].abs(); } }
                        let c = f(o.center);
                        ([c[0] - he[0], c[1] - he[1], c[2] - he[2]], [c[0] + he[0], c[1] + he[1], c[2] + he[2]])
                    };
                    let ((l1, h1), (l2, h2)) = (aa(&a, ka, ha), aa(&b, kb, hb));
                    prop_assert_eq!(exact, rf::aabb_aabb(l1, h1, l2, h2));
                }

            }

            proptest! {
                #![proptest_config(ProptestConfig::with_cases(250))]

                /// Random rotations built in `Real` (orthonormal within the documented 16ε):
                /// sat_exact equals the reference; sat is conservative within 2Δ, including
                /// near contact along each of the 15 axes.
                #[test]
                fn obb_random(ca in gen::vec3(), cb in gen::vec3(), ha in extent3(), hb in extent3(),
                              qa in quaternion(), qb in quaternion(), axis in 0usize..16, jit in jitter()) {
                    let a = Obb { center: v(ca), axes: rotation(qa), half: v(ha) };
                    let b = Obb { center: v(cb), axes: rotation(qb), half: v(hb) };
                    prop_assert!(defect(&a.axes) <= 16.0 * EPS && defect(&b.axes) <= 16.0 * EPS);
                    let b = if axis < 15 { near_contact(&a, &b, axis, jit) } else { b };
                    check_sat(&a, &b)?;
                    check_sat(&b, &a)?;
                }

                /// One box axis-aligned, one rotated; flat boxes; permutation vs rotation.
                #[test]
                fn obb_mixed(ca in gen::vec3(), ha in extent3(), hb in extent3(), ka in 0usize..48, qb in quaternion(),
                             flat in 0usize..4, axis in 0usize..15, jit in jitter()) {
                    let mut ha = ha;
                    if flat < 3 { ha[flat] = 0.0; }
                    let a = Obb { center: v(ca), axes: perm_axes(ka), half: v(ha) };
                    let b = Obb { center: Vec3::ZERO, axes: rotation(qb), half: v(hb) };
                    let b = near_contact(&a, &b, axis, jit);
                    check_sat(&a, &b)?;
                }

                /// Mixed magnitudes: sat_exact equals the reference.
                #[test]
                fn obb_hard(ca in vec3_hard(), ha in vec3_hard(), hb in vec3_hard(), qa in quaternion(), qb in quaternion(),
                            axis in 0usize..15, jit in jitter()) {
                    let a = Obb { center: v(ca), axes: rotation(qa), half: v(ha) };
                    let b = Obb { center: Vec3::ZERO, axes: rotation(qb), half: v(hb) };
                    let b = near_contact(&a, &b, axis, jit);
                    let (exact, _) = rf::obb_sat(&obbf(&a), &obbf(&b));
                    prop_assert_eq!(obb_obb::sat_exact(&a, &b), exact);
                }
            }

            fn cube(c: [f64; 3], h: f64) -> Obb {
                Obb { center: v(c), axes: [Vec3::X, Vec3::Y, Vec3::Z], half: Vec3::splat(h as Real) }
            }

            #[test]
            fn obb_hand_cases() {
                let a = cube([0.0; 3], 1.0);
                let both = |b: &Obb, want: bool| {
                    assert_eq!(obb_obb::sat(&a, b), want, "{b:?}");
                    assert_eq!(obb_obb::sat(b, &a), want);
                    assert_eq!(obb_obb::sat_exact(&a, b), want);
                    assert_eq!(obb_obb::sat_exact(b, &a), want);
                    assert_eq!(rf::obb_sat(&obbf(&a), &obbf(b)).0, want);
                };
                both(&cube([2.0, 0.0, 0.0], 1.0), true); // face/face
                both(&cube([2.0, 2.0, 0.0], 1.0), true); // edge/edge
                both(&cube([2.0, 2.0, 2.0], 1.0), true); // corner/corner
                both(&cube([2.25, 0.0, 0.0], 1.0), false);
                both(&cube([0.0, 0.0, 0.0], 0.0), true); // a point at the centre
                both(&cube([1.0, 1.0, 1.0], 0.0), true); // a point on the corner
                both(&cube([1.0, 1.0, 1.25], 0.0), false);
                // A permuted, sign-flipped box touching on a face.
                both(&Obb { center: v([0.0, 3.0, 0.0]), axes: perm_axes(37), half: v([2.0, 0.5, 1.0]) },
                     rf::obb_sat(&obbf(&a), &obbf(&Obb { center: v([0.0, 3.0, 0.0]), axes: perm_axes(37), half: v([2.0, 0.5, 1.0]) })).0);
                // 45° about z with float s = √½: the diamond's vertex edge lies on A's edge
                // (A half (2s, 2s, 1), B centre (4s, 2s, 0)): edge/edge touching, exact.
                let s = (0.5 as Real).sqrt();
                let a2 = Obb { center: Vec3::ZERO, axes: [Vec3::X, Vec3::Y, Vec3::Z], half: Vec3::new(2.0 * s, 2.0 * s, 1.0) };
                let b2 = Obb { center: Vec3::new(4.0 * s, 2.0 * s, 0.0), axes: [Vec3::new(s, s, 0.0), Vec3::new(-s, s, 0.0), Vec3::Z], half: Vec3::ONE };
                assert!(rf::obb_sat(&obbf(&a2), &obbf(&b2)).0);
                assert!(obb_obb::sat(&a2, &b2) && obb_obb::sat_exact(&a2, &b2));
                let mut b3 = b2;
                b3.center.x = next_up(4.0 * s);
                assert!(!rf::obb_sat(&obbf(&a2), &obbf(&b3)).0);
                assert!(!obb_obb::sat_exact(&a2, &b3));
                assert!(obb_obb::sat(&a2, &b3)); // within the slack: conservative
                // Flat boxes: two unit squares in the same plane sharing an edge; in parallel
                // planes.
                let sq = |c: [f64; 3]| Obb { center: v(c), axes: [Vec3::X, Vec3::Y, Vec3::Z], half: Vec3::new(1.0, 1.0, 0.0) };
                assert!(obb_obb::sat(&sq([0.0; 3]), &sq([2.0, 0.0, 0.0])));
                assert!(obb_obb::sat_exact(&sq([0.0; 3]), &sq([2.0, 0.0, 0.0])));
                assert!(!obb_obb::sat_exact(&sq([0.0; 3]), &sq([0.0, 0.0, 0.25])));
                assert!(!obb_obb::sat(&sq([0.0; 3]), &sq([0.0, 0.0, 0.25])));
                // Negative half-lengths by magnitude.
                let neg = Obb { half: Vec3::splat(-1.0), ..cube([2.0, 0.0, 0.0], 1.0) };
                both(&neg, true);
                // Huge and tiny scales.
                for sc in [1e20, 1e-20] {
                    let big = cube([0.0; 3], sc);
                    let t = cube([2.0 * sc, 2.0 * sc, 0.0], sc);
                    let f = cube([2.5 * sc, 0.0, 0.0], sc);
                    assert!(obb_obb::sat(&big, &t) && obb_obb::sat_exact(&big, &t));
                    assert!(!obb_obb::sat(&big, &f) && !obb_obb::sat_exact(&big, &f));
                }
                // NaN in any field gives false.
                let nan = Real::NAN;
                let mut n1 = a;
                n1.center.y = nan;
                let mut n2 = a;
                n2.half.z = nan;
                let mut n3 = a;
                n3.axes[1] = Vec3::new(0.0, nan, 0.0);
                for n in [n1, n2, n3] {
                    assert!(!obb_obb::sat(&a, &n) && !obb_obb::sat(&n, &a));
                    assert!(!obb_obb::sat_exact(&a, &n) && !obb_obb::sat_exact(&n, &a));
                }
            }

            fn next_up(x: Real) -> Real {
                Real::from_bits(x.to_bits() + 1)
            }

            /// A separation only an edge/edge axis detects: found by a fixed search, then
            /// decided by both methods like the reference.
            #[test]
            fn obb_edge_axis_separation() {
                let mut found = 0;
                for k in 0..400u32 {
                    let r = |s: u32| (((k * 7919 + s * 104729) % 2000) as f64 / 1000.0 - 1.0);
                    let a = Obb { center: Vec3::ZERO, axes: rotation([r(1), r(2), r(3), r(4)]), half: v([1.0, 0.25, 2.0]) };
                    let b0 = Obb { center: Vec3::ZERO, axes: rotation([r(5), r(6), r(7), r(8)]), half: v([0.5, 1.5, 0.25]) };
                    let axis = 6 + (k as usize % 9);
                    let b = near_contact(&a, &b0, axis, 2f64.powi(20));
                    let (exact, _) = rf::obb_sat(&obbf(&a), &obbf(&b));
                    // Do the six face axes alone separate?
                    let mut face_sep = false;
                    for l in a.axes.iter().chain(b.axes.iter()) {
                        let t = (b.center - a.center).dot(*l).abs();
                        let ra: Real = (0..3).map(|k| a.half[k] * a.axes[k].dot(*l).abs()).sum();
                        let rb: Real = (0..3).map(|k| b.half[k] * b.axes[k].dot(*l).abs()).sum();
                        face_sep |= t > ra + rb;
                    }
                    if !exact && !face_sep {
                        found += 1;
                        assert!(!obb_obb::sat_exact(&a, &b));
                        assert!(!obb_obb::sat(&a, &b));
                    }
                }
                assert!(found > 10, "only {found} edge-axis separations");
            }
        }
    };
}

twin!(f32_twin, f32);
twin!(f64_twin, f64);
