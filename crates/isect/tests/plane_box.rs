//! Plane/AABB, plane/OBB and plane/sphere classification (RTR4 §22.10), both twins, against the
//! exact rational reference in `support::ref_plane_box`.
mod support;

use isect::Classification::{self, Inside, Intersecting, Outside};
use proptest::prelude::*;
use support::gen;
use support::gen::{aabb_any, aabb_grid, quaternion, signed_permutation, vec3_hard};
use support::q::*;
use support::ref_plane_box as rf;

// ---------------------------------------------------------------------------------------------
// Generators (f64 values exactly representable in f32, so one case serves both twins).

/// A dyadic normal (not unit length in general; the tests classify `n·x + d` as given) whose
/// products with grid coordinates are exact: components in `{0, ±1/4, ±1/2, ±3/4, ±1}`, plus
/// the axis normals and `(3/4, 1, 0)` (the direction of `(0.6, 0.8, 0)`).
fn normal_grid() -> impl Strategy<Value = [f64; 3]> {
    let c = || (-4i32..=4).prop_map(|k| k as f64 / 4.0);
    prop_oneof![
        [c(), c(), c()].prop_filter("non-zero", |n| n.iter().any(|&x| x != 0.0)),
        Just([1.0, 0.0, 0.0]),
        Just([0.0, 0.0, -1.0]),
        Just([0.75, 1.0, 0.0]),
        Just([0.0, -1.0, 0.0]),
    ]
}

/// A unit normal rounded to `f32` (so not exactly unit), including `(0.6, 0.8, 0)` as floats.
fn normal_random() -> impl Strategy<Value = [f64; 3]> {
    prop_oneof![
        gen::direction().prop_map(|d| {
            let l = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
            [
                (d[0] / l) as f32 as f64,
                (d[1] / l) as f32 as f64,
                (d[2] / l) as f32 as f64,
            ]
        }),
        Just([0.6f32 as f64, 0.8f32 as f64, 0.0]),
        Just([0.0, -0.6f32 as f64, 0.8f32 as f64]),
    ]
}

fn normal_any() -> impl Strategy<Value = [f64; 3]> {
    prop_oneof![normal_grid(), normal_random()]
}

/// How the plane offset is chosen: free, or through a box corner (the plane then touches or
/// nearly touches the volume), or through the centre.
#[derive(Clone, Copy, Debug)]
enum Offset {
    Free(f64),
    Corner(usize),
    Centre,
}

fn offset() -> impl Strategy<Value = Offset> {
    prop_oneof![
        gen::coord().prop_map(Offset::Free),
        (0usize..8).prop_map(Offset::Corner),
        Just(Offset::Centre),
    ]
}

fn offset_grid() -> impl Strategy<Value = Offset> {
    prop_oneof![
        gen::grid().prop_map(Offset::Free),
        (0usize..8).prop_map(Offset::Corner),
    ]
}

/// The exact tolerance pieces, as rationals.
fn qeps(eps: f64) -> Q {
    q(eps)
}

/// `Σ|n_k|·|v_k|` exactly.
fn absdot(n: &Q3, v: &Q3) -> Q {
    abs(&n[0]) * abs(&v[0]) + abs(&n[1]) * abs(&v[1]) + abs(&n[2]) * abs(&v[2])
}

/// The documented bound of the fast methods: `24ε·M + η` with `η = MIN_POSITIVE`.
fn bound(eps: f64, min_pos: f64, m: &Q) -> Q {
    qeps(24.0 * eps) * m + q(min_pos)
}

/// Checks a fast answer against the exact one: equal, or Intersecting where the exact answer
/// clears the plane by at most the bound (`lo`/`hi` are the exact extremes).
fn check_conservative(
    fast: Classification,
    exact: Classification,
    lo: &Q,
    hi: &Q,
    b: &Q,
) -> Result<(), TestCaseError> {
    if fast == exact {
        return Ok(());
    }
    prop_assert_eq!(fast, Intersecting, "fast {:?} but exact {:?}", fast, exact);
    match exact {
        Outside => prop_assert!(lo <= b, "Outside by {} > bound {}", to_f64(lo), to_f64(b)),
        Inside => prop_assert!(
            &-hi <= b,
            "Inside by {} > bound {}",
            to_f64(&-hi),
            to_f64(b)
        ),
        Intersecting => unreachable!(),
    }
    Ok(())
}

macro_rules! twin {
    ($name:ident, $m:ident) => {
        mod $name {
            use super::*;
            use isect::$m::geom::{Aabb, Obb, Plane, Sphere};
            use isect::$m::query::plane_box::*;
            use isect::$m::query::Classify;
            use isect::$m::{Real, Vec3};

            const EPS: f64 = Real::EPSILON as f64;
            const MINP: f64 = Real::MIN_POSITIVE as f64;

            fn v(a: [f64; 3]) -> Vec3 {
                Vec3::new(a[0] as Real, a[1] as Real, a[2] as Real)
            }
            fn f(a: Vec3) -> [f64; 3] {
                [a.x as f64, a.y as f64, a.z as f64]
            }
            fn plane(n: [f64; 3], d: f64) -> Plane {
                Plane { normal: v(n), d: d as Real }
            }
            fn aabb(lo: [f64; 3], hi: [f64; 3]) -> Aabb {
                Aabb { min: v(lo), max: v(hi) }
            }
            /// The plane offset for a normal and a point set (corners): through corner `k`,
            /// through the centre, or free.
            fn offset_for(n: [f64; 3], o: Offset, corners: &[[f64; 3]]) -> f64 {
                let through = |p: [f64; 3]| -> f64 {
                    let nn = v(n);
                    -(nn.dot(v(p)) as f64)
                };
                match o {
                    Offset::Free(d) => d,
                    Offset::Corner(k) => through(corners[k]),
                    Offset::Centre => {
                        let mut c = [0.0; 3];
                        for p in corners {
                            for i in 0..3 {
                                c[i] += p[i] / corners.len() as f64;
                            }
                        }
                        through(c)
                    }
                }
            }
            fn aabb_corner_list(lo: [f64; 3], hi: [f64; 3]) -> Vec<[f64; 3]> {
                (0..8)
                    .map(|k| {
                        let p = |a: usize| if k & (1 << a) != 0 { hi[a] } else { lo[a] };
                        [p(0), p(1), p(2)]
                    })
                    .collect()
            }
            /// `M` of plane_aabb, exactly.
            fn m_aabb(n: [f64; 3], d: f64, lo: [f64; 3], hi: [f64; 3]) -> Q {
                let (l, h) = (q3(lo), q3(hi));
                let half = qi(1) / qi(2);
                let c = scale(&add(&l, &h), &half);
                let e = scale(&sub(&h, &l), &half);
                let nq = q3(n);
                absdot(&nq, &c) + absdot(&nq, &e) + abs(&q(d))
            }
            /// A random rotation built in `Real` from a unit quaternion: axes = columns.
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
            fn obb_corner_list(b: &Obb) -> Vec<[f64; 3]> {
                (0..8)
                    .map(|k| {
                        let s = |i: usize| if k & (1 << i) != 0 { 1.0 } else { -1.0 };
                        let mut p = f(b.center);
                        for i in 0..3 {
                            let a = f(b.axes[i]);
                            for j in 0..3 {
                                p[j] += s(i) * (b.half[i] as f64) * a[j];
                            }
                        }
                        [p[0] as f32 as f64, p[1] as f32 as f64, p[2] as f32 as f64]
                    })
                    .collect()
            }
            fn obb_fields(b: &Obb) -> ([f64; 3], [[f64; 3]; 3], [f64; 3]) {
                (f(b.center), [f(b.axes[0]), f(b.axes[1]), f(b.axes[2])], f(b.half))
            }
            fn m_obb(n: [f64; 3], d: f64, b: &Obb) -> Q {
                let (c, axes, h) = obb_fields(b);
                let nq = q3(n);
                let mut m = absdot(&nq, &q3(c)) + abs(&q(d));
                for i in 0..3 {
                    m += abs(&q(h[i])) * absdot(&nq, &q3(axes[i]));
                }
                m
            }
            fn ref_obb(n: [f64; 3], d: f64, b: &Obb) -> (Classification, Q, Q) {
                let (c, axes, h) = obb_fields(b);
                let (lo, hi) = rf::extremes(n, d, &rf::obb_corners(c, axes, h));
                (rf::classify(&lo, &hi), lo, hi)
            }

            proptest! {
                #![proptest_config(ProptestConfig::with_cases(700))]

                /// The exact AABB method equals the reference on every regime, the fast one is
                /// conservative and within its bound.
                #[test]
                fn aabb_exact_and_conservative(n in normal_any(), (lo, hi) in aabb_any(), o in offset()) {
                    let d = offset_for(n, o, &aabb_corner_list(lo, hi));
                    let (p, b) = (plane(n, d), aabb(lo, hi));
                    let (elo, ehi) = rf::extremes(n, d, &rf::aabb_corners(lo, hi));
                    let exact = rf::classify(&elo, &ehi);
                    prop_assert_eq!(plane_aabb_exact(&p, &b), exact);
                    let m = m_aabb(n, d, lo, hi);
                    check_conservative(plane_aabb(&p, &b), exact, &elo, &ehi, &bound(EPS, MINP, &m))?;
                    prop_assert_eq!(p.classify(&b), plane_aabb(&p, &b));
                }

                /// On grid inputs (dyadic normals, grid boxes, grid or corner offsets) the fast
                /// method equals the exact one.
                #[test]
                fn aabb_grid_agrees(n in normal_grid(), (lo, hi) in aabb_grid(), o in offset_grid()) {
                    let d = offset_for(n, o, &aabb_corner_list(lo, hi));
                    let (p, b) = (plane(n, d), aabb(lo, hi));
                    let exact = rf::plane_aabb(n, d, lo, hi);
                    prop_assert_eq!(plane_aabb(&p, &b), exact);
                    prop_assert_eq!(plane_aabb_exact(&p, &b), exact);
                }

                /// OBBs with signed-permutation axes on the grid: fast equals exact equals
                /// reference.
                #[test]
                fn obb_grid_agrees(n in normal_grid(), c in gen::vec3_grid(), h in [0i32..=8, 0i32..=8, 0i32..=8],
                                   k in 0usize..48, o in offset_grid()) {
                    let ax = signed_permutation(k);
                    let b = Obb {
                        center: v(c),
                        axes: [v(ax[0]), v(ax[1]), v(ax[2])],
                        half: Vec3::new(h[0] as Real / 4.0, h[1] as Real / 4.0, h[2] as Real / 4.0),
                    };
                    let d = offset_for(n, o, &obb_corner_list(&b));
                    let p = plane(n, d);
                    let (exact, _, _) = ref_obb(n, d, &b);
                    prop_assert_eq!(plane_obb(&p, &b), exact);
                    prop_assert_eq!(plane_obb_exact(&p, &b), exact);
                }

                /// OBBs with random rotations (axes as computed in `Real`): exact equals the
                /// reference on the fields as given, fast is conservative within its bound.
                #[test]
                fn obb_random_conservative(n in normal_any(), c in gen::vec3(), h in [gen::extent(), gen::extent(), gen::extent()],
                                           qt in quaternion(), o in offset()) {
                    let b = Obb { center: v(c), axes: rotation(qt), half: v(h) };
                    let d = offset_for(n, o, &obb_corner_list(&b));
                    let p = plane(n, d);
                    let (exact, elo, ehi) = ref_obb(n, d, &b);
                    prop_assert_eq!(plane_obb_exact(&p, &b), exact);
                    check_conservative(plane_obb(&p, &b), exact, &elo, &ehi, &bound(EPS, MINP, &m_obb(n, d, &b)))?;
                    prop_assert_eq!(p.classify(&b), plane_obb(&p, &b));
                }

                /// Spheres: exact equals the reference; fast is conservative within its bound, and
                /// equals exact on grid inputs. Radii are chosen free, or as the (rounded)
                /// distance to the plane, so tangency is frequent.
                #[test]
                fn sphere_exact_and_conservative(n in normal_any(), c in gen::vec3(), r in gen::extent(),
                                                 d in gen::coord(), tangent in any::<bool>()) {
                    let p = plane(n, d);
                    let r = if tangent {
                        let nn = v(n);
                        ((nn.dot(v(c)) + d as Real).abs() / nn.length()) as f64
                    } else {
                        r
                    };
                    let s = Sphere { center: v(c), radius: r as Real };
                    let r = s.radius as f64;
                    let exact = rf::plane_sphere(n, d, c, r);
                    prop_assert_eq!(plane_sphere_exact(&p, &s), exact);
                    let fast = plane_sphere(&p, &s);
                    if fast != exact {
                        prop_assert_eq!(fast, Intersecting);
                        let nq = q3(n);
                        // M = |n|·|c| + |d| + |r|·‖n‖ ≤ … + |r|·‖n‖₁.
                        let m = absdot(&nq, &q3(c)) + abs(&q(d)) + abs(&q(r)) * (abs(&nq[0]) + abs(&nq[1]) + abs(&nq[2]));
                        prop_assert!(rf::sphere_clearance_within(n, d, c, r, &bound(EPS, MINP, &m)));
                    }
                    prop_assert_eq!(p.classify(&s), fast);
                }

                #[test]
                fn sphere_grid_agrees(n in prop_oneof![Just([1.0, 0.0, 0.0]), Just([0.0, 0.0, -1.0]), Just([0.0, -1.0, 0.0])],
                                      c in gen::vec3_grid(), r in (0i32..=8).prop_map(|k| k as f64 / 4.0), d in gen::grid()) {
                    let (p, s) = (plane(n, d), Sphere { center: v(c), radius: r as Real });
                    let exact = rf::plane_sphere(n, d, c, r);
                    prop_assert_eq!(plane_sphere(&p, &s), exact);
                    prop_assert_eq!(plane_sphere_exact(&p, &s), exact);
                }
            }

            proptest! {
                #![proptest_config(ProptestConfig::with_cases(1500))]

                /// Mixed magnitudes, planes through a corner computed in `Real`: the exact
                /// methods equal the reference where `f64` evaluation alone would round.
                #[test]
                fn exact_on_hard_inputs(n in vec3_hard(), p0 in vec3_hard(), ext in vec3_hard(), k in 0usize..8,
                                        qt in quaternion(), tangent in any::<bool>()) {
                    prop_assume!(n.iter().any(|&x| x != 0.0));
                    let lo = v(p0);
                    let hi = lo + v(ext).abs();
                    let (lo, hi) = (f(lo), f(hi));
                    let nn = v(n);
                    let corners = aabb_corner_list(lo, hi);
                    let d = -(nn.dot(v(corners[k])) as f64);
                    let p = plane(n, d);
                    prop_assert_eq!(plane_aabb_exact(&p, &aabb(lo, hi)), rf::plane_aabb(n, d, lo, hi));
                    let b = Obb { center: v(p0), axes: rotation(qt), half: v(ext).abs() };
                    let d = -(nn.dot(v(obb_corner_list(&b)[k])) as f64);
                    let p = plane(n, d);
                    let (exact, _, _) = ref_obb(n, d, &b);
                    prop_assert_eq!(plane_obb_exact(&p, &b), exact);
                    let c = v(p0);
                    let r = if tangent { ((nn.dot(c) + d as Real).abs() / nn.length()) as f64 } else { ext[0].abs() };
                    let s = Sphere { center: c, radius: r as Real };
                    prop_assert_eq!(plane_sphere_exact(&p, &s), rf::plane_sphere(n, d, p0, s.radius as f64));
                }
            }

            fn unit_box() -> Aabb {
                aabb([0.0; 3], [1.0; 3])
            }

            #[test]
            fn aabb_hand_cases() {
                let b = unit_box();
                let all = |p: &Plane, want: Classification| {
                    assert_eq!(plane_aabb(p, &b), want, "{p:?}");
                    assert_eq!(plane_aabb_exact(p, &b), want, "{p:?}");
                };
                // Face touching (x = 1 from outside and from inside), corner touching.
                all(&plane([1.0, 0.0, 0.0], -1.0), Intersecting);
                all(&plane([-1.0, 0.0, 0.0], 0.0), Intersecting);
                all(&plane([1.0, 1.0, 1.0], -3.0), Intersecting);
                all(&plane([1.0, 1.0, 1.0], 0.0), Intersecting);
                all(&plane([1.0, 1.0, 0.0], -2.0), Intersecting); // edge
                all(&plane([1.0, 0.0, 0.0], -1.25), Inside);
                all(&plane([1.0, 0.0, 0.0], 0.25), Outside);
                all(&plane([0.75, 1.0, 0.0], -1.75), Intersecting);
                all(&plane([0.75, 1.0, 0.0], -1.8), Inside);
                // Flat box (a rectangle) lying in the plane; a point box.
                let flat = aabb([0.0, 0.0, 2.0], [1.0, 1.0, 2.0]);
                let p = plane([0.0, 0.0, 1.0], -2.0);
                assert_eq!(plane_aabb(&p, &flat), Intersecting);
                assert_eq!(plane_aabb_exact(&p, &flat), Intersecting);
                let point = aabb([3.0; 3], [3.0; 3]);
                assert_eq!(plane_aabb_exact(&plane([1.0, 0.0, 0.0], -3.0), &point), Intersecting);
                assert_eq!(plane_aabb(&plane([1.0, 0.0, 0.0], -3.0), &point), Intersecting);
                assert_eq!(plane_aabb_exact(&plane([1.0, 0.0, 0.0], -2.0), &point), Outside);
                // Inverted box: the box spanned by its corners.
                let inv = aabb([1.0; 3], [0.0; 3]);
                assert_eq!(plane_aabb(&plane([1.0, 0.0, 0.0], -0.5), &inv), Intersecting);
                assert_eq!(plane_aabb_exact(&plane([1.0, 0.0, 0.0], -0.5), &inv), Intersecting);
                assert_eq!(plane_aabb_exact(&plane([1.0, 0.0, 0.0], -2.0), &inv), Inside);
            }

            #[test]
            fn nan_inf_huge_tiny() {
                let b = unit_box();
                let nan = Real::NAN;
                for p in [plane([1.0, 0.0, 0.0], f64::NAN), Plane { normal: Vec3::new(nan, 0.0, 0.0), d: 5.0 }] {
                    assert_eq!(plane_aabb(&p, &b), Intersecting);
                    assert_eq!(plane_aabb_exact(&p, &b), Intersecting);
                    let o = Obb::from_aabb(&b);
                    assert_eq!(plane_obb(&p, &o), Intersecting);
                    assert_eq!(plane_obb_exact(&p, &o), Intersecting);
                    let s = Sphere { center: Vec3::ZERO, radius: 1.0 };
                    assert_eq!(plane_sphere(&p, &s), Intersecting);
                    assert_eq!(plane_sphere_exact(&p, &s), Intersecting);
                }
                let nb = Aabb { min: Vec3::new(nan, 0.0, 0.0), max: Vec3::ONE };
                let p = plane([1.0, 0.0, 0.0], 10.0);
                assert_eq!(plane_aabb(&p, &nb), Intersecting);
                assert_eq!(plane_aabb_exact(&p, &nb), Intersecting);
                let ns = Sphere { center: Vec3::ZERO, radius: nan };
                assert_eq!(plane_sphere(&p, &ns), Intersecting);
                assert_eq!(plane_sphere_exact(&p, &ns), Intersecting);
                // Infinite box: fast gives Intersecting (infinite slack), exact refuses.
                let ib = Aabb { min: Vec3::splat(-Real::INFINITY), max: Vec3::ONE };
                assert_eq!(plane_aabb(&p, &ib), Intersecting);
                assert_eq!(plane_aabb_exact(&p, &ib), Intersecting);
                // Huge and tiny coordinates: separated by a relative margin far above the bound.
                for scale in [1e20, 1e-20, 1e30, 1e-30] {
                    let sc = scale as Real;
                    let hb = Aabb { min: Vec3::splat(sc), max: Vec3::splat(2.0 * sc) };
                    let p = Plane { normal: Vec3::X, d: -3.0 * sc };
                    assert_eq!(plane_aabb(&p, &hb), Inside, "scale {scale}");
                    assert_eq!(plane_aabb_exact(&p, &hb), Inside);
                    let p = Plane { normal: Vec3::X, d: -0.5 * sc };
                    assert_eq!(plane_aabb(&p, &hb), Outside);
                    assert_eq!(plane_aabb_exact(&p, &hb), Outside);
                    let p = Plane { normal: Vec3::X, d: -sc };
                    assert_eq!(plane_aabb(&p, &hb), Intersecting);
                    assert_eq!(plane_aabb_exact(&p, &hb), Intersecting);
                    let s = Sphere { center: Vec3::splat(sc), radius: sc };
                    let p = Plane { normal: Vec3::X, d: -2.0 * sc };
                    assert_eq!(plane_sphere(&p, &s), Intersecting);
                    assert_eq!(plane_sphere_exact(&p, &s), Intersecting);
                    let p = Plane { normal: Vec3::X, d: -2.5 * sc };
                    assert_eq!(plane_sphere(&p, &s), Inside);
                    assert_eq!(plane_sphere_exact(&p, &s), Inside);
                }
                // Exact answers beyond float reach: a box 1 ulp above the plane.
                let one_up = 1.0 + Real::EPSILON;
                let b = Aabb { min: Vec3::new(one_up, 0.0, 0.0), max: Vec3::new(2.0, 1.0, 1.0) };
                let p = Plane { normal: Vec3::X, d: -1.0 };
                assert_eq!(plane_aabb_exact(&p, &b), Outside);
                assert_eq!(plane_aabb(&p, &b), Intersecting); // within the slack: conservative
                // A corner value 2⁶⁰ + 1 − 2⁶⁰ = 1 that rounds to 0 in f64: exactly Outside.
                let big = (2.0 as Real).powi(60);
                let b = Aabb { min: Vec3::new(big, 1.0, -big), max: Vec3::new(2.0 * big, 2.0, -0.5 * big) };
                let p = Plane { normal: Vec3::ONE, d: 0.0 };
                assert_eq!(plane_aabb_exact(&p, &b), Outside);
                let p = Plane { normal: -Vec3::ONE, d: 0.0 };
                assert_eq!(plane_aabb_exact(&p, &b), Inside);
                let o = Obb::from_aabb(&Aabb { min: Vec3::new(big, 1.0, -big), max: Vec3::new(big, 1.0, -big) });
                assert_eq!(plane_obb_exact(&Plane { normal: Vec3::ONE, d: 0.0 }, &o), Outside);
                let s = Sphere { center: Vec3::new(big, 1.0, -big), radius: 0.5 };
                assert_eq!(plane_sphere_exact(&Plane { normal: Vec3::ONE, d: 0.0 }, &s), Outside);
                // Overflow in the fast path gives Intersecting.
                let big = Real::MAX;
                let b = Aabb { min: Vec3::splat(big * 0.75), max: Vec3::splat(big) };
                let p = Plane { normal: Vec3::X, d: 0.0 };
                assert_eq!(plane_aabb(&p, &b), Intersecting);
                assert_eq!(plane_aabb_exact(&p, &b), Outside);
            }

            #[test]
            fn obb_and_sphere_hand_cases() {
                // A unit cube rotated 45° about z (axes not exactly orthonormal in floats):
                // its corner at distance √2/2 from the centre along x.
                let h = (0.5 as Real).sqrt();
                let o = Obb {
                    center: Vec3::ZERO,
                    axes: [Vec3::new(h, h, 0.0), Vec3::new(-h, h, 0.0), Vec3::Z],
                    half: Vec3::splat(0.5),
                };
                let exact_far = plane_obb_exact(&Plane { normal: Vec3::X, d: -0.75 }, &o);
                assert_eq!(exact_far, Inside);
                assert_eq!(plane_obb(&Plane { normal: Vec3::X, d: -0.75 }, &o), Inside);
                assert_eq!(plane_obb(&Plane { normal: Vec3::X, d: -0.7 }, &o), Intersecting);
                // Flat OBB (zero half-lengths) is its centre point.
                let pt = Obb { center: Vec3::new(1.0, 2.0, 3.0), axes: [Vec3::X, Vec3::Y, Vec3::Z], half: Vec3::ZERO };
                assert_eq!(plane_obb(&Plane { normal: Vec3::Z, d: -3.0 }, &pt), Intersecting);
                assert_eq!(plane_obb_exact(&Plane { normal: Vec3::Z, d: -3.0 }, &pt), Intersecting);
                assert_eq!(plane_obb_exact(&Plane { normal: Vec3::Z, d: -2.0 }, &pt), Outside);
                // Negative half-lengths are used by magnitude.
                let neg = Obb { half: Vec3::splat(-1.0), ..pt };
                assert_eq!(plane_obb(&Plane { normal: Vec3::Z, d: -3.5 }, &neg), Intersecting);
                assert_eq!(plane_obb_exact(&Plane { normal: Vec3::Z, d: -3.5 }, &neg), Intersecting);
                // Sphere: tangent, zero radius, negative radius, non-unit normal.
                let s = Sphere { center: Vec3::new(0.0, 0.0, 2.0), radius: 1.0 };
                for (d, want) in [(-1.0, Intersecting), (-3.0, Intersecting), (-0.5, Outside), (-3.5, Inside)] {
                    let p = Plane { normal: Vec3::Z, d };
                    assert_eq!(plane_sphere(&p, &s), want, "d {d}");
                    assert_eq!(plane_sphere_exact(&p, &s), want, "d {d}");
                    let p2 = Plane { normal: Vec3::new(0.0, 0.0, 2.0), d: 2.0 * d };
                    assert_eq!(plane_sphere(&p2, &s), want, "scaled d {d}");
                    assert_eq!(plane_sphere_exact(&p2, &s), want, "scaled d {d}");
                    let sn = Sphere { radius: -1.0, ..s };
                    assert_eq!(plane_sphere_exact(&p, &sn), want);
                }
                let z = Sphere { center: Vec3::new(0.0, 0.0, 2.0), radius: 0.0 };
                assert_eq!(plane_sphere(&Plane { normal: Vec3::Z, d: -2.0 }, &z), Intersecting);
                assert_eq!(plane_sphere_exact(&Plane { normal: Vec3::Z, d: -2.0 }, &z), Intersecting);
                assert_eq!(plane_sphere_exact(&Plane { normal: Vec3::Z, d: -1.0 }, &z), Outside);
                // 3-4-5: the centre (3, 4, 0) is at distance 5 from the origin along (0.6, 0.8, 0).
                let n = Vec3::new(3.0, 4.0, 0.0);
                let s = Sphere { center: Vec3::ZERO, radius: 5.0 };
                let p = Plane { normal: n, d: -25.0 };
                assert_eq!(plane_sphere_exact(&p, &s), Intersecting);
                assert_eq!(plane_sphere(&p, &s), Intersecting);
                let s2 = Sphere { radius: 5.0 - 4.0 * Real::EPSILON, ..s };
                assert_eq!(plane_sphere_exact(&p, &s2), Inside);
            }
        }
    };
}

twin!(f32_twin, f32);
twin!(f64_twin, f64);

/// The two twins classify the same (grid) cases identically.
#[test]
fn twins_agree_on_grid() {
    use isect::{f32, f64};
    let mut n = 0;
    for k in 0..200u32 {
        let g = |s: u32| {
            ((k.wrapping_mul(2654435761).wrapping_add(s * 40503) >> 7) % 33) as f64 / 4.0 - 4.0
        };
        let (lo, hi) = ([g(1), g(2), g(3)], [g(1) + 1.0, g(2) + 0.5, g(3) + 2.0]);
        let nrm = [g(4) / 4.0, g(5) / 4.0, 1.0];
        let d = g(6);
        let a = f32::query::plane_box::plane_aabb(
            &f32::geom::Plane {
                normal: glam::Vec3A::new(nrm[0] as f32, nrm[1] as f32, nrm[2] as f32),
                d: d as f32,
            },
            &f32::geom::Aabb {
                min: glam::Vec3A::new(lo[0] as f32, lo[1] as f32, lo[2] as f32),
                max: glam::Vec3A::new(hi[0] as f32, hi[1] as f32, hi[2] as f32),
            },
        );
        let b = f64::query::plane_box::plane_aabb(
            &f64::geom::Plane {
                normal: glam::DVec3::from_array(nrm),
                d,
            },
            &f64::geom::Aabb {
                min: glam::DVec3::from_array(lo),
                max: glam::DVec3::from_array(hi),
            },
        );
        assert_eq!(a, b);
        assert_eq!(a, rf::plane_aabb(nrm, d, lo, hi));
        n += 1;
    }
    assert_eq!(n, 200);
}
