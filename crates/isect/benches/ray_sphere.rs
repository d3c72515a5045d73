//! Ray/sphere (RTR4 §22.6): every method at 10/50/90% hit rates, in process CPU time.
//!
//! Workload: spheres of radius 0.5–1.5 near the origin, rays from about 6 units away aimed at
//! a jittered point near the sphere (unnormalized directions, interval `[0, ∞)`), mixed to the
//! hit rate by the exact decision. `f32` for every method, `f64` for the default.
//!
//! Each row repeats the same `common::N_CASES` (1,024) cases, so the branch predictor learns
//! every outcome; the `16K` rows run the default method and the naive baseline over
//! `common::N_CASES_LARGE` cases (still in L2 cache), too many to learn, which is what a
//! renderer's incoherent rays see.
#[path = "common/mod.rs"]
mod common;

use rand::Rng;
use std::hint::black_box;

macro_rules! bench_twin {
    ($twin:ident, $suffix:expr, $all:expr) => {{
        use isect::$twin::geom::{Ray, Sphere};
        use isect::$twin::query::ray_sphere::*;
        use isect::$twin::query::RayCast;
        use isect::$twin::{Real, Vec3};

        fn gen<R: Rng>(rng: &mut R) -> (Ray, Sphere) {
            let mut v = |s: f64| {
                Vec3::new(
                    rng.gen_range(-s..s) as Real,
                    rng.gen_range(-s..s) as Real,
                    rng.gen_range(-s..s) as Real,
                )
            };
            let center = v(1.0);
            let target = center + v(2.0);
            let mut o = v(1.0);
            o = o / o.length().max(1e-3) * 6.0;
            let dir = (target - o) * (0.5 + (v(1.0).x.abs() as Real) * 1.5);
            let radius = 0.5 + (center.x.abs() + center.y.abs()) * 0.5;
            (
                Ray::new(o, dir).unwrap(),
                Sphere::new(center, radius).unwrap(),
            )
        }

        /// Not a library method: the book's §22.6.2 pseudocode as usually written (unit
        /// direction assumed away by dividing by d·d, no filter, not exact), to show what the
        /// exact decisions cost.
        #[inline(always)]
        fn naive(r: &Ray, s: &Sphere) -> Option<Real> {
            let l = s.center - r.origin;
            let a = r.dir().dot(r.dir());
            let sd = l.dot(r.dir());
            let l2 = l.dot(l);
            let r2 = s.radius * s.radius;
            if sd < 0.0 && l2 > r2 {
                return None;
            }
            let m2a = l2 * a - sd * sd;
            if m2a > r2 * a {
                return None;
            }
            let q = (r2 * a - m2a).sqrt();
            Some(if l2 > r2 { (sd - q) / a } else { 0.0 })
        }
        for &rate in common::HIT_RATES.iter() {
            let mut rng = common::rng(0x5eed + (rate * 100.0) as u64);
            let cases = common::mix_by_rate(&mut rng, common::N_CASES, rate, gen, |c| {
                intersects_exact(&c.0, &c.1)
            });
            let large = common::mix_by_rate(
                &mut common::rng(0x5eee + (rate * 100.0) as u64),
                common::N_CASES_LARGE,
                rate,
                gen,
                |c| intersects_exact(&c.0, &c.1),
            );
            // One monomorphized loop per method (closures inline; no function pointers).
            macro_rules! run {
                ($name:expr, $f:expr) => {{
                    run!(cases, "", $name, $f)
                }};
                ($cases:expr, $tag:expr, $name:expr, $f:expr) => {{
                    let f = $f;
                    let cases = &$cases;
                    common::report(
                        "ray_sphere",
                        &format!("{}{} {}", $tag, $name, $suffix),
                        rate,
                        cases.len(),
                        || {
                            let mut n = 0u32;
                            let zero: Real = 0.0;
                            let mut acc = zero.to_bits();
                            for (r, s) in cases.iter() {
                                let t: Option<Real> = f(black_box(r), black_box(s));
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
            run!("ray_cast (default)", |r: &Ray, s: &Sphere| s
                .ray_cast(r)
                .map(|h| h.t));
            run!(
                large,
                "16K ",
                "ray_cast (default)",
                |r: &Ray, s: &Sphere| s.ray_cast(r).map(|h| h.t)
            );
            run!("algebraic", |r: &Ray, s: &Sphere| algebraic(r, s)
                .map(|h| h.t));
            if $all {
                run!("baseline: naive book code", naive);
                run!(large, "16K ", "baseline: naive book code", naive);
                run!("geometric", |r: &Ray, s: &Sphere| geometric(r, s)
                    .map(|h| h.t));
                run!("algebraic_interval", |r: &Ray, s: &Sphere| {
                    algebraic_interval(r, s).map(|(a, b)| a + b)
                });
                run!("intersects_exact", |r: &Ray, s: &Sphere| {
                    if intersects_exact(r, s) {
                        Some(1.0)
                    } else {
                        None
                    }
                });
            }
        }
    }};
}

fn main() {
    bench_twin!(f32, "f32", true);
    bench_twin!(f64, "f64", false);
}
