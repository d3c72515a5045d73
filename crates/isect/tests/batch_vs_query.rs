//! The batch kernels implement the same formulas as the scalar query functions: this checks
//! they give the same answers (hit decisions, t, u, v bit for bit) on finite inputs, including
//! touching cases from the grids, for both twins and every backend the machine has.
mod support;

use proptest::prelude::*;
use support::gen;

macro_rules! twin {
    ($name:ident, $m:ident) => {
        mod $name {
            use super::*;
            use isect::$m::batch::{self, Backend};
            use isect::$m::geom::*;
            use isect::$m::query::*;
            use isect::$m::{Real, Vec3};

            fn v(a: [f64; 3]) -> Vec3 {
                Vec3::new(a[0] as Real, a[1] as Real, a[2] as Real)
            }

            fn ray(o: [f64; 3], d: [f64; 3]) -> Ray {
                Ray::new(v(o), v(d)).unwrap()
            }

            fn aabb(a: [f64; 3], b: [f64; 3]) -> Aabb {
                let (a, b) = (v(a), v(b));
                Aabb { min: a.min(b), max: a.max(b) }
            }

            /// Runs the slice drivers on every backend over `n` copies and compares with `f`.
            fn backends() -> Vec<Backend> {
                batch::available_backends().to_vec()
            }

            proptest! {
                #![proptest_config(ProptestConfig::with_cases(600))]

                #[test]
                fn ray_aabb_matches_slabs(o in gen::vec3(), d in gen::direction(), a in gen::vec3(), b in gen::vec3()) {
                    let (r, bx) = (ray(o, d), aabb(a, b));
                    let q = ray_box::slabs(&r, &bx);
                    prop_assert_eq!(batch::scalar::ray_aabb(&r, &bx).map(|h| h.t.to_bits()), q.map(|h| h.t.to_bits()));
                    for be in backends() {
                        let boxes = vec![bx; 9];
                        let mut hit = vec![false; 9];
                        let mut t = vec![0.0; 9];
                        batch::ray_aabb_many_with(be, &r, &boxes, &mut hit, &mut t).unwrap();
                        for k in 0..9 {
                            prop_assert_eq!(hit[k], q.is_some());
                            if let Some(h) = q {
                                prop_assert_eq!(t[k].to_bits(), h.t.to_bits());
                            }
                        }
                    }
                }

                #[test]
                fn ray_triangle_matches_moller_trumbore(o in gen::vec3(), d in gen::direction(), p in gen::vec3(), q1 in gen::vec3(), q2 in gen::vec3()) {
                    let r = ray(o, d);
                    let tri = Triangle { v0: v(p), v1: v(q1), v2: v(q2) };
                    let q = ray_triangle::moller_trumbore(&r, &tri);
                    let s = batch::scalar::ray_triangle(&r, &tri);
                    prop_assert_eq!(s.is_some(), q.is_some());
                    if let (Some(a), Some(b)) = (s, q) {
                        prop_assert_eq!((a.t.to_bits(), a.u.to_bits(), a.v.to_bits()), (b.t.to_bits(), b.u.to_bits(), b.v.to_bits()));
                    }
                    for be in backends() {
                        let tris = vec![tri; 5];
                        let (mut hit, mut t, mut u, mut w) = (vec![false; 5], vec![0.0; 5], vec![0.0; 5], vec![0.0; 5]);
                        batch::ray_triangle_many_with(be, &r, &tris, &mut hit, &mut t, &mut u, &mut w).unwrap();
                        prop_assert_eq!(hit[4], q.is_some());
                        if let Some(h) = q {
                            prop_assert_eq!((t[4].to_bits(), u[4].to_bits(), w[4].to_bits()), (h.t.to_bits(), h.u.to_bits(), h.v.to_bits()));
                        }
                    }
                }

                #[test]
                fn sphere_aabb_matches_arvo(c in gen::vec3(), r in gen::extent(), a in gen::vec3(), b in gen::vec3()) {
                    let s = Sphere { center: v(c), radius: r as Real };
                    let bx = aabb(a, b);
                    let q = sphere_box::arvo(&s, &bx);
                    prop_assert_eq!(batch::scalar::sphere_aabb(&s, &bx), q);
                    for be in backends() {
                        let mut out = vec![false; 17];
                        batch::sphere_aabb_pairs_many_with(be, &vec![s; 17], &vec![bx; 17], &mut out).unwrap();
                        prop_assert!(out.iter().all(|&x| x == q));
                    }
                }

                #[test]
                fn aabb_aabb_matches_overlap(a in gen::vec3(), b in gen::vec3(), c in gen::vec3(), d in gen::vec3()) {
                    let (x, y) = (aabb(a, b), aabb(c, d));
                    let q = aabb_aabb::overlap(&x, &y);
                    prop_assert_eq!(batch::scalar::aabb_aabb(&x, &y), q);
                    for be in backends() {
                        let mut out = vec![false; 17];
                        batch::aabb_aabb_pairs_many_with(be, &vec![x; 17], &vec![y; 17], &mut out).unwrap();
                        prop_assert!(out.iter().all(|&z| z == q));
                    }
                }
            }
        }
    };
}

/// Signed zeros, faces through the origin, flat and inverted boxes, parallel axes and NaN
/// fields: the query's slab rule and the batch formula agree bit for bit on every combination
/// (the query reduces the three slabs in a different association, which must not change which
/// of several equal values — `+0` or `−0` — comes out).
macro_rules! slab_ties {
    ($name:ident, $m:ident) => {
        #[test]
        fn $name() {
            use isect::$m::batch;
            use isect::$m::geom::{Aabb, Ray};
            use isect::$m::query::ray_box;
            use isect::$m::{Real, Vec3};
            // One axis runs over every combination of signed zeros and ±1 (origin,
            // direction, box corners); the other two take a few configurations, the axes
            // rotated so that the tie can sit on any of x, y, z.
            let o_v: [Real; 4] = [-1.0, -0.0, 0.0, 1.0];
            let d_v: [Real; 4] = [-1.0, -0.0, 0.0, 1.0];
            // 2 and −2 make inverted slabs (min > max), which the rule takes as the slab
            // between the two values on parallel and moving axes alike.
            let lo_v: [Real; 4] = [-1.0, -0.0, 0.0, 2.0];
            let hi_v: [Real; 4] = [-2.0, -0.0, 0.0, 1.0];
            let others: [(Real, Real, Real, Real); 6] = [
                (0.0, 1.0, -1.0, 1.0),
                (0.0, -1.0, -1.0, 1.0),
                (-0.0, 0.5, -0.0, 2.0),
                (0.5, 0.0, -1.0, 1.0),
                (-2.0, 1.0, -1.0, 1.0),
                (0.0, -0.0, 0.0, 0.0),
            ];
            let intervals: [(Real, Real); 3] = [
                (0.0, Real::INFINITY),
                (-0.0, 1.0),
                (Real::NEG_INFINITY, Real::INFINITY),
            ];
            let mut n = 0;
            for axis in 0..3 {
                for &o in &o_v {
                    for &d in &d_v {
                        for &lo in &lo_v {
                            for &hi in &hi_v {
                                for (p, q) in (0..6).flat_map(|p| (0..6).map(move |q| (p, q))) {
                                    let (mut org, mut dir, mut mn, mut mx) =
                                        ([0.0; 3], [0.0; 3], [0.0; 3], [0.0; 3]);
                                    let (oy, dy, ly, hy) = others[p];
                                    let (oz, dz, lz, hz) = others[q];
                                    let ax = [axis, (axis + 1) % 3, (axis + 2) % 3];
                                    (org[ax[0]], dir[ax[0]], mn[ax[0]], mx[ax[0]]) = (o, d, lo, hi);
                                    (org[ax[1]], dir[ax[1]], mn[ax[1]], mx[ax[1]]) =
                                        (oy, dy, ly, hy);
                                    (org[ax[2]], dir[ax[2]], mn[ax[2]], mx[ax[2]]) =
                                        (oz, dz, lz, hz);
                                    let v = |a: [Real; 3]| Vec3::new(a[0], a[1], a[2]);
                                    for &(t0, t1) in &intervals {
                                        for nan in 0..4 {
                                            let mut r = Ray::new_unchecked(v(org), v(dir), t0, t1);
                                            let mut b = Aabb {
                                                min: v(mn),
                                                max: v(mx),
                                            };
                                            match nan {
                                                1 => b.min[ax[1]] = Real::NAN,
                                                2 => b.max[ax[0]] = Real::NAN,
                                                3 => r.origin[ax[2]] = Real::NAN,
                                                _ => {}
                                            }
                                            let q = ray_box::slabs(&r, &b).map(|h| h.t.to_bits());
                                            let s = batch::scalar::ray_aabb(&r, &b)
                                                .map(|h| h.t.to_bits());
                                            assert_eq!(q, s, "ray {r:?} box {b:?}");
                                            let qi = ray_box::slabs_interval(&r, &b)
                                                .map(|h| h.0.to_bits());
                                            assert_eq!(
                                                qi, q,
                                                "interval start, ray {r:?} box {b:?}"
                                            );
                                            n += 1;
                                        }
                                    }
                                }
                            }
                        }
                    }
                }
            }
            assert!(n > 100_000);
        }
    };
}

slab_ties!(f32_slab_ties_and_zeros, f32);
slab_ties!(f64_slab_ties_and_zeros, f64);

twin!(f32_twin, f32);
twin!(f64_twin, f64);
