//! Batch kernels: every backend this CPU runs (and `Scalar` always) against the plain
//! per-element formula, bit for bit, on random, grid, coarse and hostile lanes; padding;
//! slice drivers; and an exact rational check on grid cases. One body, both twins.
mod support;

use proptest::prelude::*;
use support::gen;
use support::q::*;

/// Exact rational references written from the definitions (no code shared with the crate).
mod exact {
    use super::support::q::*;

    /// The first parameter of the closed ray `o + t·d`, `t ∈ [t0, t1]` (`t1 = None` for +∞),
    /// inside the closed box, or `None` when the ray misses it.
    pub fn ray_aabb(
        o: [f64; 3],
        d: [f64; 3],
        t0: f64,
        t1: Option<f64>,
        bmin: [f64; 3],
        bmax: [f64; 3],
    ) -> Option<Q> {
        let mut lo = q(t0);
        let mut hi = t1.map(q);
        for i in 0..3 {
            let (mn, mx, oi) = (q(bmin[i]), q(bmax[i]), q(o[i]));
            if d[i] == 0.0 {
                if !(mn <= oi && oi <= mx) {
                    return None;
                }
                continue;
            }
            let di = q(d[i]);
            let a = (&mn - &oi) / &di;
            let b = (&mx - &oi) / &di;
            let (a, b) = if a <= b { (a, b) } else { (b, a) };
            lo = max(&lo, &a);
            hi = Some(match hi {
                None => b,
                Some(h) => min(&h, &b),
            });
        }
        match hi {
            Some(h) if lo > h => None,
            _ => Some(lo),
        }
    }

    /// Solves `o + t·d = v0 + u·(v1 − v0) + v·(v2 − v0)` by Cramer's rule; a hit when the
    /// system is regular (the ray is not in the plane, the triangle not degenerate), the
    /// point is in the closed triangle and `t ∈ [t0, t1]`.
    pub fn ray_triangle(
        o: [f64; 3],
        d: [f64; 3],
        t0: f64,
        t1: Option<f64>,
        v: [[f64; 3]; 3],
    ) -> Option<(Q, Q, Q)> {
        let (o, d) = (q3(o), q3(d));
        let (p0, p1, p2) = (q3(v[0]), q3(v[1]), q3(v[2]));
        let e1 = sub(&p1, &p0);
        let e2 = sub(&p2, &p0);
        let s = sub(&o, &p0);
        let md = neg(&d);
        // Columns e1, e2, −d; unknowns u, v, t.
        let det = dot(&e1, &cross(&e2, &md));
        if sgn(&det) == 0 {
            return None;
        }
        let u = dot(&s, &cross(&e2, &md)) / &det;
        let w = dot(&e1, &cross(&s, &md)) / &det;
        let t = dot(&e1, &cross(&e2, &s)) / &det;
        let one = qi(1);
        let inside = sgn(&u) >= 0 && sgn(&w) >= 0 && (&u + &w) <= one;
        let in_range = t >= q(t0) && t1.is_none_or(|t1| t <= q(t1));
        (inside && in_range).then_some((t, u, w))
    }

    /// Squared distance from `c` to the closed box, against `r²`.
    pub fn sphere_aabb(c: [f64; 3], r: f64, min: [f64; 3], max: [f64; 3]) -> (bool, Q, Q) {
        let mut d = zero();
        for i in 0..3 {
            let (ci, mn, mx) = (q(c[i]), q(min[i]), q(max[i]));
            let e = if ci < mn {
                &mn - &ci
            } else if ci > mx {
                &ci - &mx
            } else {
                zero()
            };
            d += &e * &e;
        }
        let rr = q(r) * q(r);
        (d <= rr, d, rr)
    }

    /// Closed boxes share a point.
    pub fn aabb_aabb(amin: [f64; 3], amax: [f64; 3], bmin: [f64; 3], bmax: [f64; 3]) -> bool {
        (0..3).all(|i| q(amin[i]) <= q(bmax[i]) && q(bmin[i]) <= q(amax[i]))
    }
}

/// A box from two corner points of one regime (flat boxes are frequent on the grids).
fn corners<S: Strategy<Value = [f64; 3]>>(p: fn() -> S) -> impl Strategy<Value = [[f64; 3]; 2]> {
    (p(), p()).prop_map(|(a, b)| {
        [
            [a[0].min(b[0]), a[1].min(b[1]), a[2].min(b[2])],
            [a[0].max(b[0]), a[1].max(b[1]), a[2].max(b[2])],
        ]
    })
}

/// A box of any regime.
fn any_box() -> impl Strategy<Value = [[f64; 3]; 2]> {
    prop_oneof![
        corners(gen::vec3_grid),
        corners(gen::vec3_coarse),
        corners(gen::vec3_random),
    ]
}

/// A ray interval: `[0, ∞)` mostly, sometimes a bounded one on the grid.
fn interval() -> impl Strategy<Value = (f64, Option<f64>)> {
    prop_oneof![
        3 => Just((0.0, None)),
        1 => (gen::grid(), gen::extent()).prop_map(|(a, l)| (a, Some(a + l))),
    ]
}

/// A ray of any regime: origin, direction, interval.
type RayCase = ([f64; 3], [f64; 3], (f64, Option<f64>));

fn any_ray() -> impl Strategy<Value = RayCase> {
    (gen::vec3(), gen::direction(), interval())
}

/// A ray whose every coordinate is on the grid (or the coarse grid).
fn grid_ray() -> impl Strategy<Value = RayCase> {
    let dir = prop_oneof![gen::vec3_grid(), gen::vec3_coarse()]
        .prop_filter("non-zero", |d| d.iter().any(|&x| x != 0.0));
    (
        prop_oneof![gen::vec3_grid(), gen::vec3_coarse()],
        dir,
        interval(),
    )
}

fn any_tri() -> impl Strategy<Value = [[f64; 3]; 3]> {
    prop_oneof![
        [gen::vec3_grid(), gen::vec3_grid(), gen::vec3_grid()],
        [gen::vec3_coarse(), gen::vec3_coarse(), gen::vec3_coarse()],
        [gen::vec3_random(), gen::vec3_random(), gen::vec3_random()],
    ]
}

fn grid_tri() -> impl Strategy<Value = [[f64; 3]; 3]> {
    prop_oneof![
        [gen::vec3_grid(), gen::vec3_grid(), gen::vec3_grid()],
        [gen::vec3_coarse(), gen::vec3_coarse(), gen::vec3_coarse()],
    ]
}

fn any_sphere() -> impl Strategy<Value = ([f64; 3], f64)> {
    (gen::vec3(), gen::extent())
}

fn grid_sphere() -> impl Strategy<Value = ([f64; 3], f64)> {
    (
        prop_oneof![gen::vec3_grid(), gen::vec3_coarse()],
        (0i32..=8).prop_map(|k| k as f64 / 4.0),
    )
}

macro_rules! batch_tests {
    ($twin:ident, $w1:literal, $w2:literal) => {
        mod $twin {
            use super::*;
            use isect::$twin::batch::{self, scalar, *};
            use isect::$twin::geom::{Aabb, Ray, Sphere, Triangle};
            use isect::$twin::{Real, Vec3};

            const W1: usize = $w1;
            const W2: usize = $w2;
            const INF: Real = Real::INFINITY;
            const NAN: Real = Real::NAN;

            fn v3(a: [f64; 3]) -> Vec3 {
                Vec3::new(a[0] as Real, a[1] as Real, a[2] as Real)
            }
            fn ray_of(c: &RayCase) -> Ray {
                let t1 = c.2 .1.map_or(INF, |t| t as Real);
                Ray::with_interval(v3(c.0), v3(c.1), c.2 .0 as Real, t1).unwrap()
            }
            /// The ray of `c` turned toward `target` (its own direction if that is zero).
            fn aimed(c: &RayCase, target: [f64; 3]) -> Ray {
                let d = [0, 1, 2].map(|i| (target[i] - c.0[i]) as Real as f64);
                if d.iter().all(|&x| x == 0.0) {
                    ray_of(c)
                } else {
                    ray_of(&(c.0, d, c.2))
                }
            }
            fn box_of(c: &[[f64; 3]; 2]) -> Aabb {
                Aabb {
                    min: v3(c[0]),
                    max: v3(c[1]),
                }
            }
            fn tri_of(c: &[[f64; 3]; 3]) -> Triangle {
                Triangle {
                    v0: v3(c[0]),
                    v1: v3(c[1]),
                    v2: v3(c[2]),
                }
            }
            fn sphere_of(c: &([f64; 3], f64)) -> Sphere {
                Sphere {
                    center: v3(c.0),
                    radius: c.1 as Real,
                }
            }
            fn f64x3(v: Vec3) -> [f64; 3] {
                [v.x as f64, v.y as f64, v.z as f64]
            }
            /// Same bits, or both NaN.
            fn same(a: Real, b: Real) -> bool {
                a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
            }
            /// `W` items taken cyclically from `items` starting at `start`.
            fn window<T: Copy, const W: usize>(items: &[T], start: usize) -> [T; W] {
                core::array::from_fn(|l| items[(start + l) % items.len()])
            }
            fn gamma(n: Real) -> f64 {
                let u = Real::EPSILON as f64 / 2.0;
                n as f64 * u / (1.0 - n as f64 * u)
            }

            // ---------- lane kernels against the per-element formula ----------

            fn check_ray_aabb<const W: usize>(ray: &Ray, boxes: &[Aabb; W]) -> u32 {
                let lanes = AabbLanes::gather(boxes);
                let mut want = 0u32;
                let mut want_t = [INF; W];
                for l in 0..W {
                    if let Some(h) = scalar::ray_aabb(ray, &boxes[l]) {
                        want |= 1 << l;
                        want_t[l] = h.t;
                    }
                }
                for b in batch::available_backends() {
                    let mut t = [0.0; W];
                    let m = ray_aabb_with(b, ray, &lanes, &mut t);
                    assert_eq!(m, want, "{b:?} ray {ray:?} boxes {boxes:?}");
                    for l in 0..W {
                        assert!(same(t[l], want_t[l]), "{b:?} lane {l}: {} vs {}", t[l], want_t[l]);
                    }
                }
                let mut t = [0.0; W];
                assert_eq!(ray_aabb(ray, &lanes, &mut t), want);
                want
            }

            fn check_ray_triangle<const W: usize>(ray: &Ray, tris: &[Triangle; W]) -> u32 {
                let lanes = TriangleLanes::gather(tris);
                let mut want = 0u32;
                let mut want_h = TriangleHitLanes::<W>::MISS;
                for l in 0..W {
                    if let Some(h) = scalar::ray_triangle(ray, &tris[l]) {
                        want |= 1 << l;
                        want_h.t[l] = h.t;
                        want_h.u[l] = h.u;
                        want_h.v[l] = h.v;
                    }
                }
                for b in batch::available_backends() {
                    let mut h = TriangleHitLanes::<W> { t: [1.0; W], u: [1.0; W], v: [1.0; W] };
                    let m = ray_triangle_with(b, ray, &lanes, &mut h);
                    assert_eq!(m, want, "{b:?} ray {ray:?} tris {tris:?}");
                    for l in 0..W {
                        assert!(same(h.t[l], want_h.t[l]), "{b:?} t lane {l}");
                        assert!(same(h.u[l], want_h.u[l]), "{b:?} u lane {l}");
                        assert!(same(h.v[l], want_h.v[l]), "{b:?} v lane {l}");
                    }
                }
                let mut h = TriangleHitLanes::<W>::MISS;
                assert_eq!(ray_triangle(ray, &lanes, &mut h), want);
                want
            }

            fn check_sphere_aabb<const W: usize>(s: &Sphere, boxes: &[Aabb; W]) -> u32 {
                let lanes = AabbLanes::gather(boxes);
                let mut want = 0u32;
                for l in 0..W {
                    want |= (scalar::sphere_aabb(s, &boxes[l]) as u32) << l;
                }
                for b in batch::available_backends() {
                    assert_eq!(sphere_aabb_with(b, s, &lanes), want, "{b:?} {s:?} {boxes:?}");
                }
                assert_eq!(sphere_aabb(s, &lanes), want);
                want
            }

            fn check_sphere_aabb_pairs<const W: usize>(
                spheres: &[Sphere; W],
                boxes: &[Aabb; W],
            ) -> u32 {
                let (sl, bl) = (SphereLanes::gather(spheres), AabbLanes::gather(boxes));
                let mut want = 0u32;
                for l in 0..W {
                    want |= (scalar::sphere_aabb(&spheres[l], &boxes[l]) as u32) << l;
                }
                for b in batch::available_backends() {
                    assert_eq!(sphere_aabb_pairs_with(b, &sl, &bl), want, "{b:?}");
                }
                assert_eq!(sphere_aabb_pairs(&sl, &bl), want);
                want
            }

            fn check_aabb_aabb<const W: usize>(a: &Aabb, boxes: &[Aabb; W]) -> u32 {
                let lanes = AabbLanes::gather(boxes);
                let mut want = 0u32;
                for l in 0..W {
                    want |= (scalar::aabb_aabb(a, &boxes[l]) as u32) << l;
                }
                for b in batch::available_backends() {
                    assert_eq!(aabb_aabb_with(b, a, &lanes), want, "{b:?} {a:?} {boxes:?}");
                }
                assert_eq!(aabb_aabb(a, &lanes), want);
                want
            }

            fn check_aabb_aabb_pairs<const W: usize>(a: &[Aabb; W], bx: &[Aabb; W]) -> u32 {
                let (al, bl) = (AabbLanes::gather(a), AabbLanes::gather(bx));
                let mut want = 0u32;
                for l in 0..W {
                    want |= (scalar::aabb_aabb(&a[l], &bx[l]) as u32) << l;
                }
                for b in batch::available_backends() {
                    assert_eq!(aabb_aabb_pairs_with(b, &al, &bl), want, "{b:?}");
                }
                assert_eq!(aabb_aabb_pairs(&al, &bl), want);
                want
            }

            proptest! {
                #![proptest_config(ProptestConfig::with_cases(2048))]

                #[test]
                fn ray_aabb_lanes_match_formula(
                    r in any_ray(),
                    aim in any::<bool>(),
                    bs in prop::collection::vec(any_box(), W2),
                ) {
                    // Half the rays aim at the centre of lane 0's box (more hits).
                    let ray = if aim {
                        let c = [0, 1, 2].map(|i| 0.5 * (bs[0][0][i] + bs[0][1][i]));
                        aimed(&r, c)
                    } else {
                        ray_of(&r)
                    };
                    let boxes: Vec<Aabb> = bs.iter().map(box_of).collect();
                    check_ray_aabb::<W1>(&ray, &window(&boxes, 0));
                    check_ray_aabb::<W2>(&ray, &window(&boxes, 0));
                }

                #[test]
                fn ray_triangle_lanes_match_formula(
                    r in any_ray(),
                    aim in any::<bool>(),
                    ts in prop::collection::vec(any_tri(), W2),
                ) {
                    // Half the rays aim at the centroid of lane 0's triangle (more hits).
                    let ray = if aim {
                        let c = [0, 1, 2].map(|i| (ts[0][0][i] + ts[0][1][i] + ts[0][2][i]) / 3.0);
                        aimed(&r, c)
                    } else {
                        ray_of(&r)
                    };
                    let tris: Vec<Triangle> = ts.iter().map(tri_of).collect();
                    check_ray_triangle::<W1>(&ray, &window(&tris, 0));
                    check_ray_triangle::<W2>(&ray, &window(&tris, 0));
                }

                #[test]
                fn sphere_aabb_lanes_match_formula(
                    s in any_sphere(),
                    ss in prop::collection::vec(any_sphere(), W2),
                    bs in prop::collection::vec(any_box(), W2),
                ) {
                    let s = sphere_of(&s);
                    let spheres: Vec<Sphere> = ss.iter().map(sphere_of).collect();
                    let boxes: Vec<Aabb> = bs.iter().map(box_of).collect();
                    check_sphere_aabb::<W1>(&s, &window(&boxes, 0));
                    check_sphere_aabb::<W2>(&s, &window(&boxes, 0));
                    check_sphere_aabb_pairs::<W1>(&window(&spheres, 0), &window(&boxes, 0));
                    check_sphere_aabb_pairs::<W2>(&window(&spheres, 0), &window(&boxes, 0));
                }

                #[test]
                fn aabb_aabb_lanes_match_formula(
                    a in any_box(),
                    as_ in prop::collection::vec(any_box(), W2),
                    bs in prop::collection::vec(any_box(), W2),
                ) {
                    let a = box_of(&a);
                    let aa: Vec<Aabb> = as_.iter().map(box_of).collect();
                    let boxes: Vec<Aabb> = bs.iter().map(box_of).collect();
                    check_aabb_aabb::<W1>(&a, &window(&boxes, 0));
                    check_aabb_aabb::<W2>(&a, &window(&boxes, 0));
                    check_aabb_aabb_pairs::<W1>(&window(&aa, 0), &window(&boxes, 0));
                    check_aabb_aabb_pairs::<W2>(&window(&aa, 0), &window(&boxes, 0));
                }

                // ---------- exact rational checks ----------

                /// Conservative on every regime: an exact hit is never missed, `t` is never
                /// later than the exact entry and within 5γ₃ of it.
                #[test]
                fn ray_aabb_never_misses_exact_hit(r in prop_oneof![grid_ray(), any_ray()], c in any_box()) {
                    let ray = ray_of(&r);
                    let b = box_of(&c);
                    let got = scalar::ray_aabb(&ray, &b);
                    let want = exact::ray_aabb(
                        f64x3(ray.origin), f64x3(ray.dir()), ray.t_min as f64,
                        ray.t_max.is_finite().then_some(ray.t_max as f64),
                        f64x3(b.min), f64x3(b.max),
                    );
                    if let Some(te) = want {
                        let h = got.expect("slabs missed an exact hit");
                        let t = q(h.t as f64);
                        prop_assert!(t <= te, "t {} later than exact {}", h.t, to_f64(&te));
                        let bound = q(5.0 * gamma(3.0)) * abs(&te);
                        prop_assert!(&te - &t <= bound, "t {} vs exact {}", h.t, to_f64(&te));
                    }
                    check_ray_aabb::<1>(&ray, &[b]);
                }

                /// On grid input all of Möller–Trumbore's arithmetic is exact, so its decision
                /// is the exact one and t, u, v are within γ₂.
                #[test]
                fn ray_triangle_exact_on_grid(r in grid_ray(), c in grid_tri()) {
                    let ray = ray_of(&r);
                    let tri = tri_of(&c);
                    let got = scalar::ray_triangle(&ray, &tri);
                    let want = exact::ray_triangle(
                        f64x3(ray.origin), f64x3(ray.dir()), ray.t_min as f64,
                        ray.t_max.is_finite().then_some(ray.t_max as f64),
                        [f64x3(tri.v0), f64x3(tri.v1), f64x3(tri.v2)],
                    );
                    prop_assert_eq!(got.is_some(), want.is_some(), "{:?} {:?}", ray, tri);
                    if let (Some(h), Some((t, u, v))) = (got, want) {
                        let g2 = q(gamma(2.0));
                        for (x, e) in [(h.t, t), (h.u, u), (h.v, v)] {
                            prop_assert!(abs(&(q(x as f64) - &e)) <= &g2 * abs(&e));
                        }
                    }
                    check_ray_triangle::<1>(&ray, &[tri]);
                }

                /// Arvo is exact on grid input.
                #[test]
                fn sphere_aabb_exact_on_grid(s in grid_sphere(), c in prop_oneof![corners(gen::vec3_grid), corners(gen::vec3_coarse)]) {
                    let (s, b) = (sphere_of(&s), box_of(&c));
                    let (want, _, _) = exact::sphere_aabb(f64x3(s.center), s.radius as f64, f64x3(b.min), f64x3(b.max));
                    prop_assert_eq!(scalar::sphere_aabb(&s, &b), want);
                    check_sphere_aabb::<1>(&s, &[b]);
                }

                /// On random input Arvo may err only within its documented bound.
                #[test]
                fn sphere_aabb_within_bound(s in any_sphere(), c in any_box()) {
                    let (s, b) = (sphere_of(&s), box_of(&c));
                    let (want, d, rr) = exact::sphere_aabb(f64x3(s.center), s.radius as f64, f64x3(b.min), f64x3(b.max));
                    if scalar::sphere_aabb(&s, &b) != want {
                        let gap = abs(&(&d - &rr));
                        prop_assert!(gap <= q(gamma(6.0)) * max(&d, &rr), "outside the bound");
                    }
                }

                /// Box/box is exact everywhere.
                #[test]
                fn aabb_aabb_exact(a in any_box(), c in any_box()) {
                    let (a, b) = (box_of(&a), box_of(&c));
                    let want = exact::aabb_aabb(f64x3(a.min), f64x3(a.max), f64x3(b.min), f64x3(b.max));
                    prop_assert_eq!(scalar::aabb_aabb(&a, &b), want);
                    check_aabb_aabb::<1>(&a, &[b]);
                }
            }

            // ---------- hostile lanes ----------

            fn hostile_boxes() -> Vec<Aabb> {
                let b = |min: [Real; 3], max: [Real; 3]| Aabb {
                    min: Vec3::new(min[0], min[1], min[2]),
                    max: Vec3::new(max[0], max[1], max[2]),
                };
                let mut v = vec![
                    b([-1.0, -1.0, -1.0], [1.0, 1.0, 1.0]),
                    b([0.0, 0.0, 0.0], [0.0, 0.0, 0.0]),
                    b([-1.0, -1.0, 0.0], [1.0, 1.0, 0.0]),
                    b([-1.0, 0.0, 0.0], [1.0, 0.0, 0.0]),
                    b([-INF, -INF, -INF], [INF, INF, INF]),
                    b([-INF, -1.0, -1.0], [INF, 1.0, 1.0]),
                    b([INF, INF, INF], [INF, INF, INF]),
                    b([-INF, -INF, -INF], [-INF, -INF, -INF]),
                    b([1e20, 1e20, 1e20], [2e20, 2e20, 2e20]),
                    b([-1e20, -1e20, -1e20], [1e20, 1e20, 1e20]),
                    b([1e-20, 1e-20, 1e-20], [2e-20, 2e-20, 2e-20]),
                    b([-1e-20, -1e-20, -1e-20], [1e-20, 1e-20, 1e-20]),
                    b([1.0, 1.0, 1.0], [-1.0, -1.0, -1.0]),
                    b([1.0, 2.0, 3.0], [1.0, 2.0, 3.0]),
                    b([0.0, -1.0, -1.0], [2.0, 1.0, 1.0]),
                    b([-0.0, -0.0, -0.0], [0.0, 0.0, 0.0]),
                    b([Real::MAX, -Real::MAX, 0.0], [Real::MAX, Real::MAX, 1.0]),
                ];
                for i in 0..6 {
                    let mut x = b([-1.0, -1.0, -1.0], [1.0, 1.0, 1.0]);
                    if i < 3 {
                        x.min[i] = NAN;
                    } else {
                        x.max[i - 3] = NAN;
                    }
                    v.push(x);
                }
                v
            }

            fn hostile_rays() -> Vec<Ray> {
                let v = |x: Real, y: Real, z: Real| Vec3::new(x, y, z);
                let r = |o: Vec3, d: Vec3, t0: Real, t1: Real| Ray::new_unchecked(o, d, t0, t1);
                vec![
                    r(v(-5.0, 0.0, 0.0), v(1.0, 0.0, 0.0), 0.0, INF),
                    r(v(-5.0, 1.0, 0.0), v(1.0, 0.0, 0.0), 0.0, INF),
                    r(v(-5.0, 0.0, 0.0), v(1.0, 0.0, 0.0), 0.0, 4.0),
                    r(v(-5.0, 0.0, 0.0), v(1.0, 0.0, 0.0), 6.0, 6.0),
                    r(v(0.0, 0.0, 0.0), v(1.0, 1.0, 1.0), 0.0, INF),
                    r(v(0.0, 0.0, 0.0), v(0.0, 0.0, 0.0), 0.0, INF),
                    r(v(0.0, 0.0, 5.0), v(0.0, 0.0, -1.0), -INF, INF),
                    r(v(0.5, 0.5, 0.0), v(1.0, 0.0, 0.0), 0.0, INF),
                    r(v(-2.0, 1.0, 1.0), v(1.0, 0.0, 0.0), 0.0, INF),
                    r(v(NAN, 0.0, 0.0), v(1.0, 0.0, 0.0), 0.0, INF),
                    r(v(0.0, 0.0, 0.0), v(NAN, 1.0, 0.0), 0.0, INF),
                    r(v(0.0, 0.0, 0.0), v(INF, 1.0, 0.0), 0.0, INF),
                    r(v(-5.0, 0.0, 0.0), v(1.0, 0.0, 0.0), NAN, INF),
                    r(v(-5.0, 0.0, 0.0), v(1.0, 0.0, 0.0), 0.0, NAN),
                    r(v(-5.0, 0.0, 0.0), v(1.0, 1e-40, 0.0), 0.0, INF),
                    r(v(-5.0, 0.0, 0.0), v(1.0, Real::MIN_POSITIVE, 0.0), 0.0, INF),
                    r(v(-3e20, 1.5e20, 1.5e20), v(1.0, 0.0, 0.0), 0.0, INF),
                    r(v(1.5e-20, 1.5e-20, -1.0), v(0.0, 0.0, 1.0), 0.0, INF),
                    r(v(1.0, 1.0, 1.0), v(-1.0, -1.0, -1.0), 0.0, 0.0),
                    r(v(Real::MAX, 0.0, 0.5), v(-1.0, 0.0, 0.0), 0.0, INF),
                    r(v(-Real::MAX, 0.0, 0.5), v(1.0, 0.0, 0.0), 0.0, INF),
                ]
            }

            fn hostile_tris() -> Vec<Triangle> {
                let v = |x: Real, y: Real, z: Real| Vec3::new(x, y, z);
                let t = |a: Vec3, b: Vec3, c: Vec3| Triangle { v0: a, v1: b, v2: c };
                vec![
                    t(v(0.0, -1.0, -1.0), v(0.0, 1.0, -1.0), v(0.0, 0.0, 1.0)),
                    t(v(0.0, 0.0, 0.0), v(0.0, 1.0, 0.0), v(0.0, 0.0, 1.0)),
                    t(v(0.0, 0.0, 0.0), v(0.0, 0.0, 1.0), v(0.0, 1.0, 0.0)),
                    t(v(0.0, 0.0, 0.0), v(0.0, 0.0, 0.0), v(0.0, 0.0, 0.0)),
                    t(v(0.0, 0.0, 0.0), v(0.0, 1.0, 1.0), v(0.0, 2.0, 2.0)),
                    t(v(-1.0, 0.0, 0.0), v(1.0, 0.0, 0.0), v(0.0, 1.0, 0.0)),
                    t(v(NAN, 0.0, 0.0), v(0.0, 1.0, 0.0), v(0.0, 0.0, 1.0)),
                    t(v(0.0, 0.0, 0.0), v(0.0, INF, 0.0), v(0.0, 0.0, 1.0)),
                    t(v(1e20, -1e20, -1e20), v(1e20, 1e20, -1e20), v(1e20, 0.0, 1e20)),
                    t(v(0.0, -1e-20, -1e-20), v(0.0, 1e-20, -1e-20), v(0.0, 0.0, 1e-20)),
                    t(v(2.0, 0.0, 0.0), v(2.0, 1.0, 0.0), v(2.0, 0.0, 1.0)),
                    t(v(-5.0, 0.0, 0.0), v(5.0, 0.0, 0.0), v(0.0, 0.0, 5.0)),
                ]
            }

            fn hostile_spheres() -> Vec<Sphere> {
                let s = |x: Real, y: Real, z: Real, r: Real| Sphere {
                    center: Vec3::new(x, y, z),
                    radius: r,
                };
                vec![
                    s(0.0, 0.0, 0.0, 1.0),
                    s(2.0, 0.0, 0.0, 1.0),
                    s(2.0, 2.0, 2.0, 3.0f64.sqrt() as Real),
                    s(0.0, 0.0, 0.0, 0.0),
                    s(3.0, 0.0, 0.0, 0.0),
                    s(0.0, 0.0, 0.0, INF),
                    s(0.0, 0.0, 0.0, NAN),
                    s(NAN, 0.0, 0.0, 1.0),
                    s(INF, 0.0, 0.0, 1.0),
                    s(0.0, 0.0, 0.0, -1.0),
                    s(1e20, 1e20, 1e20, 1e20),
                    s(1e-20, 1e-20, 1e-20, 1e-20),
                ]
            }

            fn hostile_for<const W: usize>() {
                let (boxes, rays, tris, spheres) =
                    (hostile_boxes(), hostile_rays(), hostile_tris(), hostile_spheres());
                for (k, ray) in rays.iter().enumerate() {
                    for start in 0..boxes.len() {
                        check_ray_aabb::<W>(ray, &window(&boxes, start + k));
                    }
                    for start in 0..tris.len() {
                        check_ray_triangle::<W>(ray, &window(&tris, start + k));
                    }
                }
                for (k, s) in spheres.iter().enumerate() {
                    for start in 0..boxes.len() {
                        check_sphere_aabb::<W>(s, &window(&boxes, start));
                        check_sphere_aabb_pairs::<W>(
                            &window(&spheres, start + k),
                            &window(&boxes, start),
                        );
                    }
                }
                for (k, a) in boxes.iter().enumerate() {
                    for start in 0..boxes.len() {
                        check_aabb_aabb::<W>(a, &window(&boxes, start));
                        check_aabb_aabb_pairs::<W>(&window(&boxes, start + k), &window(&boxes, start));
                    }
                }
            }

            #[test]
            fn hostile_lanes_match_formula() {
                hostile_for::<1>();
                hostile_for::<W1>();
                hostile_for::<W2>();
                hostile_for::<{ W2 - 1 }>();
                hostile_for::<32>();
            }

            #[test]
            fn hostile_answers() {
                let v = |x: Real, y: Real, z: Real| Vec3::new(x, y, z);
                let unit = Aabb { min: v(-1.0, -1.0, -1.0), max: v(1.0, 1.0, 1.0) };
                let flat = Aabb { min: v(-1.0, -1.0, 0.0), max: v(1.0, 1.0, 0.0) };
                // Ray lying in a slab plane (the box's top face) grazes: hit.
                let graze = Ray::new(v(-5.0, 1.0, 0.0), v(1.0, 0.0, 0.0)).unwrap();
                assert!(scalar::ray_aabb(&graze, &unit).is_some());
                // Ray in the plane of a flat box hits it; origin inside → t = t_min.
                let inplane = Ray::new(v(0.5, 0.5, 0.0), v(1.0, 0.0, 0.0)).unwrap();
                assert_eq!(scalar::ray_aabb(&inplane, &flat).unwrap().t, 0.0);
                // Parallel and outside a slab: miss.
                let outside = Ray::new(v(-5.0, 1.5, 0.0), v(1.0, 0.0, 0.0)).unwrap();
                assert!(scalar::ray_aabb(&outside, &unit).is_none());
                // Entry point of an axis ray: t ≤ 4 within the widening.
                let axis = Ray::new(v(-5.0, 0.0, 0.0), v(1.0, 0.0, 0.0)).unwrap();
                let t = scalar::ray_aabb(&axis, &unit).unwrap().t;
                assert!((4.0 - 32.0 * Real::EPSILON..=4.0).contains(&t));
                // NaN in any box field: miss, for every ray, every backend.
                for b in hostile_boxes().iter().filter(|b| b.min.is_nan() || b.max.is_nan()) {
                    for ray in hostile_rays() {
                        assert_eq!(check_ray_aabb::<1>(&ray, &[*b]), 0, "{ray:?} {b:?}");
                    }
                }
                // A NaN ray misses everything.
                let nan_ray = Ray::new_unchecked(v(NAN, 0.0, 0.0), v(1.0, 0.0, 0.0), 0.0, INF);
                let infinite = Aabb { min: Vec3::splat(-INF), max: Vec3::splat(INF) };
                assert_eq!(check_ray_aabb::<1>(&nan_ray, &[infinite]), 0);
                // A NaN interval misses everything.
                let nan_t = Ray::new_unchecked(v(0.0, 0.0, 0.0), v(1.0, 1.0, 1.0), NAN, INF);
                assert_eq!(check_ray_aabb::<1>(&nan_t, &[infinite]), 0);
                // Origin inside the infinite box: t = t_min.
                let inside = Ray::new(v(0.0, 0.0, 0.0), v(1.0, 2.0, 3.0)).unwrap();
                assert_eq!(scalar::ray_aabb(&inside, &infinite).unwrap().t, 0.0);

                // Triangles: in-plane ray and zero-area triangles miss; edge and vertex hit.
                let tri = Triangle { v0: v(-1.0, 0.0, 0.0), v1: v(1.0, 0.0, 0.0), v2: v(0.0, 1.0, 0.0) };
                let in_plane = Ray::new(v(-5.0, 0.5, 0.0), v(1.0, 0.0, 0.0)).unwrap();
                assert!(scalar::ray_triangle(&in_plane, &tri).is_none());
                let edge = Ray::new(v(0.0, 0.0, 5.0), v(0.0, 0.0, -1.0)).unwrap();
                let h = scalar::ray_triangle(&edge, &tri).unwrap();
                assert_eq!((h.t, h.u, h.v), (5.0, 0.5, 0.0));
                let vertex = Ray::new(v(0.0, 1.0, -5.0), v(0.0, 0.0, 1.0)).unwrap();
                let h = scalar::ray_triangle(&vertex, &tri).unwrap();
                assert_eq!((h.t, h.u, h.v), (5.0, 0.0, 1.0));
                let collinear = Triangle { v0: v(0.0, 0.0, 0.0), v1: v(1.0, 1.0, 0.0), v2: v(2.0, 2.0, 0.0) };
                assert_eq!(check_ray_triangle::<1>(&edge, &[collinear]), 0);
                let nan_tri = Triangle { v0: v(NAN, 0.0, 0.0), ..tri };
                for ray in hostile_rays() {
                    assert_eq!(check_ray_triangle::<1>(&ray, &[nan_tri]), 0);
                }
                // Back face hits too (two-sided), with the same barycentrics.
                let back = Ray::new(v(0.0, 0.0, -5.0), v(0.0, 0.0, 1.0)).unwrap();
                let h = scalar::ray_triangle(&back, &tri).unwrap();
                assert_eq!((h.t, h.u, h.v), (5.0, 0.5, 0.0));

                // Spheres: touching overlaps; NaN misses; infinite radius overlaps finite boxes.
                let touch = Sphere { center: v(2.0, 0.0, 0.0), radius: 1.0 };
                assert!(scalar::sphere_aabb(&touch, &unit));
                let corner = Sphere { center: v(4.0, 5.0, 1.0), radius: 5.0 };
                assert!(scalar::sphere_aabb(&corner, &unit));
                let near = Sphere { center: v(4.0, 5.0, 1.0), radius: 5.0 - 4.0 * Real::EPSILON };
                assert!(!scalar::sphere_aabb(&near, &unit));
                let point = Sphere { center: v(1.0, 1.0, 1.0), radius: 0.0 };
                assert!(scalar::sphere_aabb(&point, &unit));
                let nan_r = Sphere { center: v(0.0, 0.0, 0.0), radius: NAN };
                assert_eq!(check_sphere_aabb::<1>(&nan_r, &[infinite]), 0);
                let huge = Sphere { center: v(0.0, 0.0, 0.0), radius: INF };
                assert_eq!(check_sphere_aabb::<1>(&huge, &[unit]), 1);
                for b in hostile_boxes().iter().filter(|b| b.min.is_nan() || b.max.is_nan()) {
                    assert_eq!(check_sphere_aabb::<1>(&huge, &[*b]), 0);
                    assert_eq!(check_aabb_aabb::<1>(&infinite, &[*b]), 0);
                }
                // Boxes: touching overlaps, a hair apart does not.
                let right = Aabb { min: v(1.0, -1.0, -1.0), max: v(3.0, 1.0, 1.0) };
                assert!(scalar::aabb_aabb(&unit, &right));
                let apart = Aabb { min: v(1.0 + Real::EPSILON, -1.0, -1.0), max: v(3.0, 1.0, 1.0) };
                assert!(!scalar::aabb_aabb(&unit, &apart));
            }

            // ---------- padding ----------

            fn padding_for<const W: usize>() {
                let v = |x: Real, y: Real, z: Real| Vec3::new(x, y, z);
                let unit = Aabb { min: v(-1.0, -1.0, -1.0), max: v(1.0, 1.0, 1.0) };
                let infinite = Aabb { min: Vec3::splat(-INF), max: Vec3::splat(INF) };
                let tri = Triangle { v0: v(-1.0, -1.0, 0.0), v1: v(1.0, -1.0, 0.0), v2: v(0.0, 1.0, 0.0) };
                let huge = Sphere { center: Vec3::ZERO, radius: INF };
                let rays = hostile_rays();
                for n in 1..=W + 1 {
                    let boxes = vec![infinite; n];
                    let groups = AabbLanes::<W>::from_slice(&boxes);
                    assert_eq!(groups.len(), n.div_ceil(W));
                    let last = groups.last().unwrap();
                    let used = n - (groups.len() - 1) * W;
                    let pad = !0u32 >> (32 - W) & !(!0u32 >> (32 - used) );
                    for g in &groups {
                        for l in 0..W { assert!(g.get(l).is_some()); }
                        assert!(g.get(W).is_none());
                    }
                    for l in used..W {
                        let b = last.get(l).unwrap();
                        assert!(b.min.is_nan() && b.max.is_nan());
                    }
                    let spheres = SphereLanes::<W>::from_slice(&vec![huge; n]);
                    let tris = TriangleLanes::<W>::from_slice(&vec![tri; n]);
                    for back in batch::available_backends() {
                        for ray in &rays {
                            let mut t = [0.0; W];
                            assert_eq!(ray_aabb_with(back, ray, last, &mut t) & pad, 0);
                            let mut h = TriangleHitLanes::MISS;
                            assert_eq!(ray_triangle_with(back, ray, tris.last().unwrap(), &mut h) & pad, 0);
                        }
                        assert_eq!(sphere_aabb_with(back, &huge, last) & pad, 0);
                        assert_eq!(sphere_aabb_with(back, &huge, &AabbLanes::<W>::PADDING), 0);
                        assert_eq!(aabb_aabb_with(back, &infinite, last) & pad, 0);
                        assert_eq!(aabb_aabb_with(back, &infinite, &AabbLanes::<W>::PADDING), 0);
                        let sl = spheres.last().unwrap();
                        assert_eq!(sphere_aabb_pairs_with(back, sl, last) & pad, 0);
                        assert_eq!(aabb_aabb_pairs_with(back, last, last) & pad, 0);
                        // The used lanes do hit these "hit everything" queries.
                        let used_mask = !pad & (!0u32 >> (32 - W));
                        assert_eq!(aabb_aabb_with(back, &infinite, last), used_mask);
                        assert_eq!(sphere_aabb_pairs_with(back, sl, &AabbLanes::gather_padded(&vec![unit; n])) , used_mask);
                    }
                }
                assert!(AabbLanes::<W>::from_slice(&[]).is_empty());
            }

            #[test]
            fn padding_never_hits() {
                padding_for::<1>();
                padding_for::<W1>();
                padding_for::<W2>();
                padding_for::<32>();
            }

            #[test]
            fn backend_resolution() {
                let avail = batch::available_backends();
                assert!(avail.contains(&Backend::Scalar));
                assert!(avail.contains(&batch::best_backend()));
                for b in Backend::ALL {
                    assert_eq!(b.resolve(), if b.is_available() { b } else { Backend::Scalar });
                    assert!(!b.name().is_empty());
                }
                eprintln!("backends on this CPU: {avail:?}");
            }

            // ---------- slice drivers ----------

            const LENGTHS: [usize; 13] = [0, 1, 3, 4, 5, 7, 8, 9, 15, 16, 17, 33, 1000];

            proptest! {
                #![proptest_config(ProptestConfig::with_cases(16))]

                #[test]
                fn drivers_match_lanes_and_formula(
                    r in any_ray(),
                    s in any_sphere(),
                    a in any_box(),
                    bs in prop::collection::vec(any_box(), 1000),
                    as_ in prop::collection::vec(any_box(), 1000),
                    ss in prop::collection::vec(any_sphere(), 1000),
                    ts in prop::collection::vec(any_tri(), 1000),
                ) {
                    let ray = ray_of(&r);
                    let sphere = sphere_of(&s);
                    let a = box_of(&a);
                    let all_b: Vec<Aabb> = bs.iter().map(box_of).collect();
                    let all_a: Vec<Aabb> = as_.iter().map(box_of).collect();
                    let all_s: Vec<Sphere> = ss.iter().map(sphere_of).collect();
                    let all_t: Vec<Triangle> = ts.iter().map(tri_of).collect();
                    for &n in &LENGTHS {
                        let (b, aa, sp, tr) = (&all_b[..n], &all_a[..n], &all_s[..n], &all_t[..n]);
                        // Lane-kernel answers at the widest width.
                        let mut lane_hit = vec![false; n];
                        let mut lane_t = vec![0.0; n];
                        for (g, group) in AabbLanes::<W2>::from_slice(b).iter().enumerate() {
                            let mut t = [0.0; W2];
                            let m = ray_aabb_with(Backend::Scalar, &ray, group, &mut t);
                            for l in 0..W2.min(n - g * W2) {
                                lane_hit[g * W2 + l] = m >> l & 1 != 0;
                                lane_t[g * W2 + l] = t[l];
                            }
                        }
                        for back in batch::available_backends() {
                            let mut hit = vec![true; n];
                            let mut t = vec![-1.0; n];
                            ray_aabb_many_with(back, &ray, b, &mut hit, &mut t).unwrap();
                            prop_assert_eq!(&hit, &lane_hit);
                            for k in 0..n {
                                let want = scalar::ray_aabb(&ray, &b[k]);
                                prop_assert_eq!(hit[k], want.is_some());
                                prop_assert!(same(t[k], want.map_or(INF, |h| h.t)));
                                prop_assert!(same(t[k], lane_t[k]));
                            }

                            let (mut th, mut tt, mut tu, mut tv) = (vec![true; n], vec![-1.0; n], vec![-1.0; n], vec![-1.0; n]);
                            ray_triangle_many_with(back, &ray, tr, &mut th, &mut tt, &mut tu, &mut tv).unwrap();
                            for k in 0..n {
                                let want = scalar::ray_triangle(&ray, &tr[k]);
                                prop_assert_eq!(th[k], want.is_some());
                                let w = want.map_or((INF, 0.0, 0.0), |h| (h.t, h.u, h.v));
                                prop_assert!(same(tt[k], w.0) && same(tu[k], w.1) && same(tv[k], w.2));
                            }
                            let groups = TriangleLanes::<W1>::from_slice(tr);
                            for (g, group) in groups.iter().enumerate() {
                                let mut h = TriangleHitLanes::MISS;
                                let m = ray_triangle_with(back, &ray, group, &mut h);
                                for l in 0..W1.min(n - g * W1) {
                                    prop_assert_eq!(th[g * W1 + l], m >> l & 1 != 0);
                                    prop_assert!(same(tt[g * W1 + l], h.t[l]));
                                }
                            }

                            let mut out = vec![true; n];
                            sphere_aabb_many_with(back, &sphere, b, &mut out).unwrap();
                            for k in 0..n {
                                prop_assert_eq!(out[k], scalar::sphere_aabb(&sphere, &b[k]));
                            }
                            sphere_aabb_pairs_many_with(back, sp, b, &mut out).unwrap();
                            for k in 0..n {
                                prop_assert_eq!(out[k], scalar::sphere_aabb(&sp[k], &b[k]));
                            }
                            let sg = SphereLanes::<W1>::from_slice(sp);
                            for (g, (sgp, bg)) in sg.iter().zip(AabbLanes::<W1>::from_slice(b).iter()).enumerate() {
                                let m = sphere_aabb_pairs_with(back, sgp, bg);
                                for l in 0..W1.min(n - g * W1) {
                                    prop_assert_eq!(out[g * W1 + l], m >> l & 1 != 0);
                                }
                            }
                            aabb_aabb_many_with(back, &a, b, &mut out).unwrap();
                            for k in 0..n {
                                prop_assert_eq!(out[k], scalar::aabb_aabb(&a, &b[k]));
                            }
                            aabb_aabb_pairs_many_with(back, aa, b, &mut out).unwrap();
                            for k in 0..n {
                                prop_assert_eq!(out[k], scalar::aabb_aabb(&aa[k], &b[k]));
                            }
                            let ag = AabbLanes::<W2>::from_slice(aa);
                            for (g, (x, y)) in ag.iter().zip(AabbLanes::<W2>::from_slice(b).iter()).enumerate() {
                                let m = aabb_aabb_pairs_with(back, x, y);
                                for l in 0..W2.min(n - g * W2) {
                                    prop_assert_eq!(out[g * W2 + l], m >> l & 1 != 0);
                                }
                            }
                        }
                        // Default forms agree with the forced ones.
                        let (mut h1, mut t1) = (vec![false; n], vec![0.0; n]);
                        ray_aabb_many(&ray, b, &mut h1, &mut t1).unwrap();
                        prop_assert_eq!(&h1, &lane_hit);
                        let mut o1 = vec![false; n];
                        sphere_aabb_pairs_many(sp, b, &mut o1).unwrap();
                        aabb_aabb_pairs_many(aa, b, &mut o1).unwrap();
                        sphere_aabb_many(&sphere, b, &mut o1).unwrap();
                        aabb_aabb_many(&a, b, &mut o1).unwrap();
                        let (mut a1, mut a2, mut a3) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
                        ray_triangle_many(&ray, tr, &mut o1, &mut a1, &mut a2, &mut a3).unwrap();
                    }
                }
            }

            // ---------- row drivers ----------

            /// Boxes as the flat `(N, 3)` rows of their min and max corners.
            fn rows_of(boxes: &[Aabb]) -> (Vec<Real>, Vec<Real>) {
                let mn = boxes.iter().flat_map(|b| b.min.to_array()).collect();
                let mx = boxes.iter().flat_map(|b| b.max.to_array()).collect();
                (mn, mx)
            }

            /// Valid in the sense of `Aabb::new` (the row drivers' flag).
            fn valid(b: &Aabb) -> bool {
                Aabb::new(b.min, b.max).is_ok()
            }

            /// Every row driver on every backend (and the default forms) against the scalar
            /// formula and the query functions, bit for bit, with the validity flag.
            fn check_rows(ray: &Ray, a: &Aabb, aa: &[Aabb], b: &[Aabb]) {
                use isect::$twin::query::{aabb_aabb as qa, ray_box as qr};
                let n = b.len();
                let (amn, amx) = rows_of(aa);
                let (bmn, bmx) = rows_of(b);
                let all_valid = aa.iter().chain(b).all(valid);
                let b_valid = b.iter().all(valid);
                let mut backs = batch::available_backends();
                backs.push(Backend::Avx512); // resolves to Scalar where unavailable
                for back in backs {
                    let mut out = vec![true; n];
                    let ok = aabb_aabb_pairs_rows_with(back, &amn, &amx, &bmn, &bmx, &mut out).unwrap();
                    assert_eq!(ok, all_valid, "{back:?} pairs validity");
                    for k in 0..n {
                        assert_eq!(out[k], scalar::aabb_aabb(&aa[k], &b[k]), "{back:?} pair {k}");
                        assert_eq!(out[k], qa::overlap(&aa[k], &b[k]), "{back:?} pair {k}");
                    }
                    let mut out = vec![true; n];
                    let ok = aabb_aabb_rows_with(back, a, &bmn, &bmx, &mut out).unwrap();
                    assert_eq!(ok, b_valid, "{back:?} one-vs-many validity");
                    for k in 0..n {
                        assert_eq!(out[k], scalar::aabb_aabb(a, &b[k]), "{back:?} box {k}");
                        assert_eq!(out[k], qa::overlap(a, &b[k]), "{back:?} box {k}");
                    }
                    let (mut hit, mut t) = (vec![true; n], vec![-1.0; n]);
                    let ok = ray_aabb_rows_with(back, ray, &bmn, &bmx, &mut hit, &mut t).unwrap();
                    assert_eq!(ok, b_valid, "{back:?} ray validity");
                    for k in 0..n {
                        let want = scalar::ray_aabb(ray, &b[k]);
                        assert_eq!(hit[k], want.is_some(), "{back:?} ray box {k} {:?}", b[k]);
                        assert!(same(t[k], want.map_or(INF, |h| h.t)), "{back:?} ray box {k}: t {}", t[k]);
                        // The scalar query's slab rule gives the same answer on finite input.
                        if valid(&b[k]) && ray.origin.is_finite() && ray.dir().is_finite() {
                            let q = qr::slabs(ray, &b[k]);
                            assert_eq!(q.map(|h| h.t.to_bits()), want.map(|h| h.t.to_bits()), "ray box {k}");
                        }
                    }
                }
                let mut out = vec![false; n];
                assert_eq!(aabb_aabb_pairs_rows(&amn, &amx, &bmn, &bmx, &mut out).unwrap(), all_valid);
                assert_eq!(aabb_aabb_rows(a, &bmn, &bmx, &mut out).unwrap(), b_valid);
                let (mut hit, mut t) = (vec![false; n], vec![0.0; n]);
                assert_eq!(ray_aabb_rows(ray, &bmn, &bmx, &mut hit, &mut t).unwrap(), b_valid);
            }

            proptest! {
                #![proptest_config(ProptestConfig::with_cases(16))]

                #[test]
                fn row_drivers_match_formula_and_query(
                    r in prop_oneof![grid_ray(), any_ray()],
                    a in any_box(),
                    bs in prop::collection::vec(any_box(), 100),
                    as_ in prop::collection::vec(any_box(), 100),
                ) {
                    let ray = ray_of(&r);
                    let a = box_of(&a);
                    let b: Vec<Aabb> = bs.iter().map(box_of).collect();
                    let aa: Vec<Aabb> = as_.iter().map(box_of).collect();
                    for &n in &LENGTHS[..LENGTHS.len() - 1] {
                        check_rows(&ray, &a, &aa[..n.min(100)], &b[..n.min(100)]);
                    }
                    // Rays aimed at a box of the list hit often.
                    let hit_ray = aimed(&r, f64x3((b[7].min + b[7].max) * 0.5));
                    check_rows(&hit_ray, &a, &aa, &b);
                }
            }

            #[test]
            fn row_drivers_hostile_boxes_and_rays() {
                let boxes = hostile_boxes();
                for (k, ray) in hostile_rays().iter().enumerate() {
                    for n in [1, 7, 16, 17, 33] {
                        let b: Vec<Aabb> = (0..n).map(|i| boxes[(i + k) % boxes.len()]).collect();
                        let aa: Vec<Aabb> = (0..n).map(|i| boxes[(3 * i + k + 1) % boxes.len()]).collect();
                        check_rows(ray, &boxes[k % boxes.len()], &aa, &b);
                    }
                }
                // One invalid box anywhere (also in the tail) clears the flag.
                let good = Aabb { min: Vec3::splat(-1.0), max: Vec3::ONE };
                for n in [1, 5, 8, 16, 19, 40] {
                    for bad_at in [0, n / 2, n - 1] {
                        for bad in [
                            Aabb { min: Vec3::new(NAN, 0.0, 0.0), max: Vec3::ONE },
                            Aabb { min: Vec3::ZERO, max: Vec3::new(1.0, INF, 1.0) },
                            Aabb { min: Vec3::new(0.0, 0.0, -INF), max: Vec3::ONE },
                            Aabb { min: Vec3::new(0.0, 2.0, 0.0), max: Vec3::ONE },
                        ] {
                            let mut b = vec![good; n];
                            b[bad_at] = bad;
                            let (mn, mx) = rows_of(&b);
                            for back in Backend::ALL {
                                let mut out = vec![false; n];
                                assert!(!aabb_aabb_rows_with(back, &good, &mn, &mx, &mut out).unwrap());
                                let (gmn, gmx) = rows_of(&vec![good; n]);
                                assert!(!aabb_aabb_pairs_rows_with(back, &gmn, &gmx, &mn, &mx, &mut out).unwrap());
                                assert!(!aabb_aabb_pairs_rows_with(back, &mn, &mx, &gmn, &gmx, &mut out).unwrap());
                                assert!(aabb_aabb_pairs_rows_with(back, &gmn, &gmx, &gmn, &gmx, &mut out).unwrap());
                                let ray = Ray::new(Vec3::splat(-5.0), Vec3::ONE).unwrap();
                                let (mut h, mut t) = (vec![false; n], vec![0.0; n]);
                                assert!(!ray_aabb_rows_with(back, &ray, &mn, &mx, &mut h, &mut t).unwrap());
                                assert!(h.iter().enumerate().all(|(i, &x)| x || i == bad_at));
                            }
                        }
                    }
                }
            }

            #[test]
            fn row_drivers_reject_length_mismatch() {
                let ray = Ray::new(Vec3::ZERO, Vec3::X).unwrap();
                let a = Aabb { min: Vec3::splat(-1.0), max: Vec3::ONE };
                let r15 = vec![0.0; 15];
                let r14 = vec![0.0; 14];
                for back in Backend::ALL {
                    let mut o = vec![true; 5];
                    let e = aabb_aabb_pairs_rows_with(back, &r15, &r15, &r14, &r15, &mut o).unwrap_err();
                    assert_eq!(e, BatchError::LengthMismatch { what: "b_min", expected: 15, got: 14 });
                    assert!(o.iter().all(|&x| x), "wrote on error");
                    let e = aabb_aabb_rows_with(back, &a, &r15, &r14, &mut o).unwrap_err();
                    assert_eq!(e, BatchError::LengthMismatch { what: "b_max", expected: 15, got: 14 });
                    let (mut h, mut t) = (vec![true; 5], vec![7.0; 4]);
                    let e = ray_aabb_rows_with(back, &ray, &r15, &r15, &mut h, &mut t).unwrap_err();
                    assert_eq!(e, BatchError::LengthMismatch { what: "out_t", expected: 5, got: 4 });
                    let mut t5 = vec![7.0; 5];
                    let e = ray_aabb_rows_with(back, &ray, &r14, &r15, &mut h, &mut t5).unwrap_err();
                    assert_eq!(e, BatchError::LengthMismatch { what: "box_min", expected: 15, got: 14 });
                    assert!(h.iter().all(|&x| x) && t5.iter().all(|&x| x == 7.0), "wrote on error");
                    let mut none: Vec<bool> = vec![];
                    assert!(aabb_aabb_pairs_rows_with(back, &[], &[], &[], &[], &mut none).unwrap());
                }
            }

            #[test]
            fn drivers_reject_length_mismatch() {
                let ray = Ray::new(Vec3::ZERO, Vec3::X).unwrap();
                let boxes = vec![Aabb { min: Vec3::splat(-1.0), max: Vec3::ONE }; 5];
                let tris = vec![Triangle { v0: Vec3::ZERO, v1: Vec3::X, v2: Vec3::Y }; 5];
                let spheres = vec![Sphere { center: Vec3::ZERO, radius: 1.0 }; 5];
                for back in Backend::ALL {
                    let (mut h, mut t) = (vec![false; 4], vec![7.0; 5]);
                    let e = ray_aabb_many_with(back, &ray, &boxes, &mut h, &mut t).unwrap_err();
                    assert_eq!(e, BatchError::LengthMismatch { what: "out_hit", expected: 5, got: 4 });
                    assert!(t.iter().all(|&x| x == 7.0), "wrote on error");
                    let (mut h, mut t) = (vec![false; 5], vec![7.0; 6]);
                    assert!(ray_aabb_many_with(back, &ray, &boxes, &mut h, &mut t).is_err());
                    assert!(h.iter().all(|&x| !x), "wrote on error");
                    let (mut h, mut t, mut u, mut v) = (vec![false; 5], vec![0.0; 5], vec![0.0; 5], vec![0.0; 3]);
                    let e = ray_triangle_many_with(back, &ray, &tris, &mut h, &mut t, &mut u, &mut v).unwrap_err();
                    assert_eq!(e, BatchError::LengthMismatch { what: "out_v", expected: 5, got: 3 });
                    assert!(e.to_string().contains("out_v"));
                    let mut u4 = vec![0.0; 4];
                    assert!(ray_triangle_many_with(back, &ray, &tris, &mut h, &mut t, &mut u4, &mut u).is_err());
                    let mut o = vec![false; 4];
                    assert!(sphere_aabb_many_with(back, &spheres[0], &boxes, &mut o).is_err());
                    assert!(aabb_aabb_many_with(back, &boxes[0], &boxes, &mut o).is_err());
                    let mut o5 = vec![false; 5];
                    let e = sphere_aabb_pairs_many_with(back, &spheres, &boxes[..4], &mut o5).unwrap_err();
                    assert_eq!(e, BatchError::LengthMismatch { what: "boxes", expected: 5, got: 4 });
                    assert!(sphere_aabb_pairs_many_with(back, &spheres, &boxes, &mut o).is_err());
                    assert!(aabb_aabb_pairs_many_with(back, &boxes, &boxes[..4], &mut o5).is_err());
                    assert!(aabb_aabb_pairs_many_with(back, &boxes, &boxes, &mut o).is_err());
                    assert!(o5.iter().all(|&x| !x), "wrote on error");
                }
                let (mut h, mut t) = (vec![false; 0], vec![0.0; 0]);
                assert!(ray_aabb_many(&ray, &boxes, &mut h, &mut t).is_err());
                assert!(ray_aabb_many(&ray, &[], &mut h, &mut t).is_ok());
            }
        }
    };
}

batch_tests!(f32, 8, 16);
batch_tests!(f64, 4, 8);
