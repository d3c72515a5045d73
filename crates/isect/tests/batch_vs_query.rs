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

twin!(f32_twin, f32);
twin!(f64_twin, f64);
