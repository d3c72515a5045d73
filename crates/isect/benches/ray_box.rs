//! Ray/box (RTR4 §22.7): every method at 10/50/90% hit rates, in process CPU time.
//!
//! Workload: boxes near the origin (half-extents 0.2–1.2), rays from about 6 units away aimed at
//! a jittered point near the box (unnormalized directions, interval `[0, ∞)`), mixed to the hit
//! rate by the exact decision of each shape. The slope method's per-ray precomputation
//! ([`SlopeRay::new`]) is done outside the timed loop (it is amortized over many boxes in a
//! traversal); the `slope (incl. new)` row includes it. The consumer of each answer is
//! branch-free, so the methods' own branches are what is timed. `f32` for every method, `f64`
//! for the defaults.
//!
//! Each row repeats the same `common::N_CASES` (1,024) cases, which lets the branch predictor
//! learn every outcome; the `16K` row runs the default slabs over `common::N_CASES_LARGE`
//! cases (in L2 cache), too many to learn. The `baseline: naive book code` rows time the
//! book's slabs written plainly (no parallel-axis, NaN or rounding rule) in the same process,
//! as a calibration of the machine.
#[path = "common/mod.rs"]
mod common;

use rand::Rng;
use std::hint::black_box;

macro_rules! bench_twin {
    ($twin:ident, $suffix:expr, $all:expr) => {{
        use isect::$twin::geom::{Aabb, ConvexPolyhedron, Kdop, Obb, Ray};
        use isect::$twin::query::ray_box::*;
        use isect::$twin::query::RayCast;
        use isect::$twin::{Real, Vec3};

        fn v<R: Rng>(rng: &mut R, s: f64) -> Vec3 {
            Vec3::new(
                rng.gen_range(-s..s) as Real,
                rng.gen_range(-s..s) as Real,
                rng.gen_range(-s..s) as Real,
            )
        }
        fn gen_ray<R: Rng>(rng: &mut R, center: Vec3) -> Ray {
            let target = center + v(rng, 2.0);
            let o = v(rng, 1.0);
            let o = o / o.length().max(1e-3) * 6.0;
            let dir = (target - o) * (0.5 + rng.gen_range(0.0..1.5) as Real);
            Ray::new(o, dir).unwrap()
        }
        fn gen_aabb<R: Rng>(rng: &mut R) -> (Ray, Aabb) {
            let c = v(rng, 1.0);
            let h = Vec3::new(
                rng.gen_range(0.2..1.2) as Real,
                rng.gen_range(0.2..1.2) as Real,
                rng.gen_range(0.2..1.2) as Real,
            );
            (gen_ray(rng, c), Aabb::from_center_half(c, h).unwrap())
        }
        fn gen_obb<R: Rng>(rng: &mut R) -> (Ray, Obb) {
            let (r, b) = gen_aabb(rng);
            let q = glam::DQuat::from_euler(
                glam::EulerRot::XYZ,
                rng.gen_range(-3.0..3.0),
                rng.gen_range(-3.0..3.0),
                rng.gen_range(-3.0..3.0),
            );
            let ax = |a: glam::DVec3| {
                let a = q * a;
                Vec3::new(a.x as Real, a.y as Real, a.z as Real)
            };
            let o = Obb {
                center: b.center(),
                axes: [ax(glam::DVec3::X), ax(glam::DVec3::Y), ax(glam::DVec3::Z)],
                half: b.half_extents(),
            };
            (r, o)
        }
        fn gen_kdop<const N: usize, R: Rng>(rng: &mut R) -> (Ray, Kdop<N>) {
            let c = v(rng, 1.0);
            let pts: Vec<Vec3> = (0..8).map(|_| c + v(rng, 1.0)).collect();
            (gen_ray(rng, c), Kdop::<N>::from_points(&pts).unwrap())
        }
        fn gen_poly<R: Rng>(rng: &mut R) -> (Ray, ConvexPolyhedron) {
            let (r, b) = gen_obb(rng);
            (r, ConvexPolyhedron::from_obb(&b))
        }

        // One monomorphized loop per method (closures inline; no function pointers).
        macro_rules! run {
            ($cases:expr, $name:expr, $rate:expr, $f:expr) => {{
                let f = $f;
                let cases = &$cases;
                common::report(
                    "ray_box",
                    &format!("{} {}", $name, $suffix),
                    $rate,
                    cases.len(),
                    || {
                        let mut n = 0u32;
                        let zero: Real = 0.0;
                        let mut acc = zero.to_bits();
                        for (r, b) in cases.iter() {
                            let t: Option<Real> = f(black_box(r), black_box(b));
                            // Branch-free consumer, by integer selects: a float
                            // select compiles to a branch, mispredicted on unlearned
                            // data whatever the method.
                            let (h, t) = match t {
                                Some(t) => (1, t.to_bits()),
                                None => (0, zero.to_bits()),
                            };
                            n += h;
                            acc ^= t;
                        }
                        (n, acc)
                    },
                );
            }};
        }

        for &rate in common::HIT_RATES.iter() {
            let mut rng = common::rng(0xb0c5 + (rate * 100.0) as u64);
            let boxes = common::mix_by_rate(&mut rng, common::N_CASES, rate, gen_aabb, |c| {
                slabs_exact(&c.0, &c.1)
            });
            run!(boxes, "slabs (default)", rate, |r: &Ray, b: &Aabb| b
                .ray_cast(r)
                .map(|h| h.t));
            let large = common::mix_by_rate(
                &mut common::rng(0xb1c5 + (rate * 100.0) as u64),
                common::N_CASES_LARGE,
                rate,
                gen_aabb,
                |c| slabs_exact(&c.0, &c.1),
            );
            run!(large, "16K slabs (default)", rate, |r: &Ray, b: &Aabb| b
                .ray_cast(r)
                .map(|h| h.t));
            if $all {
                // The book's slabs (§22.7.1) as most code writes them, on the ray's stored
                // reciprocal: no parallel-axis or NaN rule, no widening. A calibration of
                // this machine, not a method: the default row should be near it.
                let naive = |r: &Ray, b: &Aabb| -> Option<Real> {
                    let (o, inv) = (r.origin, r.inv_dir());
                    let (mut tn, mut tf) = (r.t_min, r.t_max);
                    for k in 0..3 {
                        let t1 = (b.min[k] - o[k]) * inv[k];
                        let t2 = (b.max[k] - o[k]) * inv[k];
                        tn = tn.max(t1.min(t2));
                        tf = tf.min(t1.max(t2));
                    }
                    if tn <= tf {
                        Some(tn)
                    } else {
                        None
                    }
                };
                run!(boxes, "baseline: naive book code", rate, naive);
                run!(large, "16K baseline: naive book code", rate, naive);
            }
            run!(boxes, "slabs_exact", rate, |r: &Ray, b: &Aabb| {
                if slabs_exact(r, b) {
                    Some(1.0)
                } else {
                    None
                }
            });
            if $all {
                run!(boxes, "slabs_interval", rate, |r: &Ray, b: &Aabb| {
                    slabs_interval(r, b).map(|(a, c)| a + c)
                });
                let sloped: Vec<(SlopeRay, Aabb)> =
                    boxes.iter().map(|(r, b)| (SlopeRay::new(r), *b)).collect();
                run!(sloped, "slope", rate, |r: &SlopeRay, b: &Aabb| {
                    if slope(r, b) {
                        Some(1.0)
                    } else {
                        None
                    }
                });
                run!(sloped, "slope_hit", rate, |r: &SlopeRay, b: &Aabb| {
                    slope_hit(r, b).map(|h| h.t)
                });
                run!(boxes, "slope (incl. new)", rate, |r: &Ray, b: &Aabb| {
                    if slope(&SlopeRay::new(r), b) {
                        Some(1.0)
                    } else {
                        None
                    }
                });
                let obbs = common::mix_by_rate(&mut rng, common::N_CASES, rate, gen_obb, |c| {
                    slabs_obb(&c.0, &c.1).is_some()
                });
                run!(obbs, "slabs_obb", rate, |r: &Ray, b: &Obb| slabs_obb(r, b)
                    .map(|h| h.t));
                let k14 =
                    common::mix_by_rate(&mut rng, common::N_CASES, rate, gen_kdop::<7, _>, |c| {
                        kdop(&c.0, &c.1).is_some()
                    });
                run!(k14, "kdop 14-DOP", rate, |r: &Ray, k: &Kdop<7>| kdop(r, k)
                    .map(|h| h.t));
                let k26 =
                    common::mix_by_rate(&mut rng, common::N_CASES, rate, gen_kdop::<13, _>, |c| {
                        kdop(&c.0, &c.1).is_some()
                    });
                run!(k26, "kdop 26-DOP", rate, |r: &Ray, k: &Kdop<13>| kdop(r, k)
                    .map(|h| h.t));
                let polys = common::mix_by_rate(&mut rng, common::N_CASES, rate, gen_poly, |c| {
                    convex_polyhedron(&c.0, &c.1).is_some()
                });
                run!(
                    polys,
                    "convex_polyhedron (6 planes)",
                    rate,
                    |r: &Ray, p: &ConvexPolyhedron| { convex_polyhedron(r, p).map(|h| h.t) }
                );
            }
        }
    }};
}

fn main() {
    bench_twin!(f32, "f32", true);
    bench_twin!(f64, "f64", false);
}
