//! Plane/AABB, plane/OBB and plane/sphere classification (RTR4 §22.10) at 10/50/90% hit
//! rates, where a hit is `Intersecting` (the volume straddles or touches the plane; the rest
//! are Inside or Outside). Every method in `f32`, the fast defaults in `f64` too. Workloads are
//! mixed by the exact method. Prints `TABLE family method hit% ns/test` rows (process CPU
//! time).
#[path = "common/mod.rs"]
mod common;

use rand::Rng;
use std::hint::black_box;

/// The optional filter: `cargo bench --bench plane_box -- obb` times only the families whose
/// name contains `obb` (flags such as `--bench` are ignored).
fn selected(family: &str) -> bool {
    static FILTER: std::sync::OnceLock<Option<String>> = std::sync::OnceLock::new();
    match FILTER.get_or_init(|| std::env::args().skip(1).find(|a| !a.starts_with('-'))) {
        Some(f) => family.contains(f.as_str()),
        None => true,
    }
}

/// Times one method over a workload: `N_CASES` tests per pass, Intersecting answers counted.
macro_rules! time {
    ($family:expr, $method:expr, $rate:expr, $cases:expr, |$c:ident| $call:expr) => {{
        let cases = &$cases;
        if selected($family) {
            common::report($family, $method, $rate, cases.len(), || {
                let mut hits = 0usize;
                for $c in cases.iter() {
                    let $c = black_box($c);
                    hits += ($call == isect::Classification::Intersecting) as usize;
                }
                hits
            });
        }
    }};
}

macro_rules! twin {
    ($m:ident, $tag:expr, $all:expr) => {{
        use isect::$m::geom::{Aabb, Obb, Plane, Sphere};
        use isect::$m::query::plane_box::*;
        use isect::$m::{Real, Vec3};
        use isect::Classification::Intersecting;

        let all: bool = $all;
        let name = |m: &str| format!("{m}[{}]", $tag);
        let mut rng = common::rng(22_10);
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
        let plane = |rng: &mut rand_pcg::Pcg64| loop {
            let n = vec(rng, 1.0);
            if let Ok(p) = Plane::new(n, rng.gen_range(-4.0..4.0) as Real) {
                break p;
            }
        };
        let aabb = |rng: &mut rand_pcg::Pcg64| {
            let c = vec(rng, 4.0);
            let h = ext(rng, 1.5);
            Aabb {
                min: c - h,
                max: c + h,
            }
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
        let sphere = |rng: &mut rand_pcg::Pcg64| Sphere {
            center: vec(rng, 4.0),
            radius: rng.gen_range(0.0..1.5) as Real,
        };

        for &rate in &common::HIT_RATES {
            let n = common::N_CASES;

            let pa = common::mix_by_rate(
                &mut rng,
                n,
                rate,
                |r| (plane(r), aabb(r)),
                |c| plane_aabb_exact(&c.0, &c.1) == Intersecting,
            );
            time!("plane_aabb", &name("plane_aabb"), rate, pa, |c| plane_aabb(
                &c.0, &c.1
            ));
            if all {
                time!("plane_aabb", &name("plane_aabb_exact"), rate, pa, |c| {
                    plane_aabb_exact(&c.0, &c.1)
                });
            }

            let po = common::mix_by_rate(
                &mut rng,
                n,
                rate,
                |r| (plane(r), obb(r)),
                |c| plane_obb_exact(&c.0, &c.1) == Intersecting,
            );
            time!("plane_obb", &name("plane_obb"), rate, po, |c| plane_obb(
                &c.0, &c.1
            ));
            if all {
                time!("plane_obb", &name("plane_obb_exact"), rate, po, |c| {
                    plane_obb_exact(&c.0, &c.1)
                });
            }

            let ps = common::mix_by_rate(
                &mut rng,
                n,
                rate,
                |r| (plane(r), sphere(r)),
                |c| plane_sphere_exact(&c.0, &c.1) == Intersecting,
            );
            time!("plane_sphere", &name("plane_sphere"), rate, ps, |c| {
                plane_sphere(&c.0, &c.1)
            });
            if all {
                time!("plane_sphere", &name("plane_sphere_exact"), rate, ps, |c| {
                    plane_sphere_exact(&c.0, &c.1)
                });
            }
        }
    }};
}

fn main() {
    twin!(f32, "f32", true);
    twin!(f64, "f64", false);
}
