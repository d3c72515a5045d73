//! Bounding-volume overlap tests (RTR4 §22.13) at 10/50/90% hit rates: every method in `f32`,
//! the default methods in `f64` too. Workloads are mixed by the exact method, so every sibling
//! sees the same cases. Prints `TABLE family method hit% ns/test` rows (process CPU time).
#[path = "common/mod.rs"]
mod common;

use rand::Rng;
use std::hint::black_box;

/// The optional filter: `cargo bench --bench bv_bv -- obb` times only the families whose
/// name contains `obb` (flags such as `--bench` are ignored).
fn selected(family: &str) -> bool {
    static FILTER: std::sync::OnceLock<Option<String>> = std::sync::OnceLock::new();
    match FILTER.get_or_init(|| std::env::args().skip(1).find(|a| !a.starts_with('-'))) {
        Some(f) => family.contains(f.as_str()),
        None => true,
    }
}

/// Times one method over a workload: `N_CASES` tests per pass, hits accumulated.
macro_rules! time {
    ($family:expr, $method:expr, $rate:expr, $cases:expr, |$c:ident| $call:expr) => {{
        let cases = &$cases;
        if selected($family) {
            common::report($family, $method, $rate, cases.len(), || {
                let mut hits = 0usize;
                for $c in cases.iter() {
                    let $c = black_box($c);
                    hits += $call as usize;
                }
                hits
            });
        }
    }};
}

macro_rules! twin {
    ($m:ident, $tag:expr, $all:expr) => {{
        use isect::$m::geom::{Aabb, Kdop, Obb, Sphere};
        use isect::$m::query::{aabb_aabb, kdop_kdop, obb_obb, sphere_box, sphere_sphere};
        use isect::$m::{Real, Vec3};

        let all: bool = $all;
        let name = |m: &str| format!("{m}[{}]", $tag);
        let mut rng = common::rng(22_13);
        let vec = |rng: &mut rand_pcg::Pcg64, s: f64| {
            Vec3::new(
                rng.gen_range(-s..s) as Real,
                rng.gen_range(-s..s) as Real,
                rng.gen_range(-s..s) as Real,
            )
        };
        let ext = |rng: &mut rand_pcg::Pcg64, s: f64| {
            Vec3::new(
                rng.gen_range(0.0..s) as Real,
                rng.gen_range(0.0..s) as Real,
                rng.gen_range(0.0..s) as Real,
            )
        };
        let aabb = |rng: &mut rand_pcg::Pcg64| {
            let c = vec(rng, 4.0);
            let h = ext(rng, 1.5);
            Aabb {
                min: c - h,
                max: c + h,
            }
        };
        let sphere = |rng: &mut rand_pcg::Pcg64| Sphere {
            center: vec(rng, 4.0),
            radius: rng.gen_range(0.0..1.5) as Real,
        };
        let rotation = |rng: &mut rand_pcg::Pcg64| {
            let mut q = [0.0f64; 4];
            loop {
                for x in q.iter_mut() {
                    *x = rng.gen_range(-1.0..1.0);
                }
                let l: f64 = q.iter().map(|x| x * x).sum();
                if l > 1e-3 {
                    let l = l.sqrt();
                    for x in q.iter_mut() {
                        *x /= l;
                    }
                    break;
                }
            }
            let [w, x, y, z] = q;
            let col = |a: f64, b: f64, c: f64| Vec3::new(a as Real, b as Real, c as Real);
            [
                col(
                    1.0 - 2.0 * (y * y + z * z),
                    2.0 * (x * y + w * z),
                    2.0 * (x * z - w * y),
                ),
                col(
                    2.0 * (x * y - w * z),
                    1.0 - 2.0 * (x * x + z * z),
                    2.0 * (y * z + w * x),
                ),
                col(
                    2.0 * (x * z + w * y),
                    2.0 * (y * z - w * x),
                    1.0 - 2.0 * (x * x + y * y),
                ),
            ]
        };
        let obb = |rng: &mut rand_pcg::Pcg64| Obb {
            center: vec(rng, 4.0),
            axes: rotation(rng),
            half: ext(rng, 1.5),
        };
        let kdop13 = |rng: &mut rand_pcg::Pcg64| {
            let c = vec(rng, 4.0);
            let pts: Vec<Vec3> = (0..6).map(|_| c + vec(rng, 1.5)).collect();
            Kdop::<13>::from_points(&pts).unwrap()
        };
        let kdop7 = |rng: &mut rand_pcg::Pcg64| {
            let c = vec(rng, 4.0);
            let pts: Vec<Vec3> = (0..6).map(|_| c + vec(rng, 1.5)).collect();
            Kdop::<7>::from_points(&pts).unwrap()
        };

        for &rate in &common::HIT_RATES {
            let n = common::N_CASES;

            let ss = common::mix_by_rate(
                &mut rng,
                n,
                rate,
                |r| (sphere(r), sphere(r)),
                |c| sphere_sphere::overlap_exact(&c.0, &c.1),
            );
            time!("sphere_sphere", &name("overlap"), rate, ss, |c| {
                sphere_sphere::overlap(&c.0, &c.1)
            });
            if all {
                time!("sphere_sphere", &name("overlap_exact"), rate, ss, |c| {
                    sphere_sphere::overlap_exact(&c.0, &c.1)
                });
            }

            let sa = common::mix_by_rate(
                &mut rng,
                n,
                rate,
                |r| (sphere(r), aabb(r)),
                |c| sphere_box::sphere_aabb_exact(&c.0, &c.1),
            );
            time!(
                "sphere_aabb",
                &name("arvo"),
                rate,
                sa,
                |c| sphere_box::arvo(&c.0, &c.1)
            );
            if all {
                time!("sphere_aabb", &name("quick_reject"), rate, sa, |c| {
                    sphere_box::quick_reject(&c.0, &c.1)
                });
                time!("sphere_aabb", &name("branchless"), rate, sa, |c| {
                    sphere_box::branchless(&c.0, &c.1)
                });
                time!("sphere_aabb", &name("sphere_aabb_exact"), rate, sa, |c| {
                    sphere_box::sphere_aabb_exact(&c.0, &c.1)
                });
            }

            let so = common::mix_by_rate(
                &mut rng,
                n,
                rate,
                |r| (sphere(r), obb(r)),
                |c| sphere_box::sphere_obb_exact(&c.0, &c.1),
            );
            time!("sphere_obb", &name("sphere_obb"), rate, so, |c| {
                sphere_box::sphere_obb(&c.0, &c.1)
            });
            if all {
                time!("sphere_obb", &name("sphere_obb_exact"), rate, so, |c| {
                    sphere_box::sphere_obb_exact(&c.0, &c.1)
                });
            }

            let aa = common::mix_by_rate(
                &mut rng,
                n,
                rate,
                |r| (aabb(r), aabb(r)),
                |c| aabb_aabb::overlap(&c.0, &c.1),
            );
            time!("aabb_aabb", &name("overlap"), rate, aa, |c| {
                aabb_aabb::overlap(&c.0, &c.1)
            });
            if all {
                let ch: Vec<_> = aa
                    .iter()
                    .map(|c| {
                        (
                            c.0.center(),
                            c.0.half_extents(),
                            c.1.center(),
                            c.1.half_extents(),
                        )
                    })
                    .collect();
                time!("aabb_aabb", &name("overlap_center_half"), rate, ch, |c| {
                    aabb_aabb::overlap_center_half(c.0, c.1, c.2, c.3)
                });
            }

            let k26 = common::mix_by_rate(
                &mut rng,
                n,
                rate,
                |r| (kdop13(r), kdop13(r), vec(r, 1.0)),
                |c| kdop_kdop::overlap_translated_exact(&c.0, &c.1, c.2),
            );
            let k26o = common::mix_by_rate(
                &mut rng,
                n,
                rate,
                |r| (kdop13(r), kdop13(r)),
                |c| kdop_kdop::overlap(&c.0, &c.1),
            );
            time!("kdop26_kdop26", &name("overlap"), rate, k26o, |c| {
                kdop_kdop::overlap(&c.0, &c.1)
            });
            if all {
                time!(
                    "kdop26_kdop26",
                    &name("overlap_translated"),
                    rate,
                    k26,
                    |c| { kdop_kdop::overlap_translated(&c.0, &c.1, c.2) }
                );
                time!(
                    "kdop26_kdop26",
                    &name("overlap_translated_exact"),
                    rate,
                    k26,
                    |c| { kdop_kdop::overlap_translated_exact(&c.0, &c.1, c.2) }
                );
                let k14 = common::mix_by_rate(
                    &mut rng,
                    n,
                    rate,
                    |r| (kdop7(r), kdop7(r)),
                    |c| kdop_kdop::overlap(&c.0, &c.1),
                );
                time!("kdop14_kdop14", &name("overlap"), rate, k14, |c| {
                    kdop_kdop::overlap(&c.0, &c.1)
                });
            }

            let oo = common::mix_by_rate(
                &mut rng,
                n,
                rate,
                |r| (obb(r), obb(r)),
                |c| obb_obb::sat_exact(&c.0, &c.1),
            );
            time!("obb_obb", &name("sat"), rate, oo, |c| obb_obb::sat(
                &c.0, &c.1
            ));
            if all {
                time!("obb_obb", &name("sat_exact"), rate, oo, |c| {
                    obb_obb::sat_exact(&c.0, &c.1)
                });
            }
        }
    }};
}

fn main() {
    twin!(f32, "f32", true);
    twin!(f64, "f64", false);
}
