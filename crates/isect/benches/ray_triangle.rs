//! Ray/triangle timings (RTR4 §22.8) at predetermined hit rates (§22.5): every method on the
//! same workloads, classified by the exact `watertight` test; f32 and f64.
//!
//! Workload: a random triangle in the cube `[−1, 1]³` and a ray from `[−3, 3]³` aimed at a
//! point `v0 + λ·e1 + μ·e2` with `λ, μ ∈ [−0.6, 1.3]` (so hits and near misses both occur).
//! `watertight_pre` and `with_normal` have their per-ray / per-triangle precomputation done
//! outside the timed loop (as a BVH would); `watertight` includes the per-ray setup.
//! `moller_trumbore_culling` sees the same rays, about half of whose hits are back faces.
#[path = "common/mod.rs"]
mod common;

use rand::Rng;
use std::hint::black_box;

/// `cargo bench --bench ray_triangle -- NAME` times only the methods whose name contains NAME.
fn wanted(method: &str) -> bool {
    match std::env::args().skip(1).find(|a| !a.starts_with("--")) {
        Some(f) => method.contains(f.as_str()),
        None => true,
    }
}

fn report<T>(family: &str, method: &str, rate: f64, n: usize, pass: impl FnMut() -> T) {
    if wanted(method) {
        common::report(family, method, rate, n, pass);
    }
}

macro_rules! family {
    ($twin:ident, $label:expr) => {{
        use isect::$twin::geom::{Ray, Triangle};
        use isect::$twin::query::ray_triangle::*;
        use isect::$twin::{Real, Vec3};
        let family = concat!("ray_triangle ", $label);
        for (ri, &rate) in common::HIT_RATES.iter().enumerate() {
            let mut rng = common::rng(0x7A1 + ri as u64);
            let p = |rng: &mut rand_pcg::Pcg64, s: f64| {
                Vec3::new(
                    rng.gen_range(-s..s) as Real,
                    rng.gen_range(-s..s) as Real,
                    rng.gen_range(-s..s) as Real,
                )
            };
            let cases: Vec<(Ray, Triangle)> = common::mix_by_rate(
                &mut rng,
                common::N_CASES,
                rate,
                |rng| {
                    let tri = Triangle::new(p(rng, 1.0), p(rng, 1.0), p(rng, 1.0)).unwrap();
                    let (l, m) = (
                        rng.gen_range(-0.6..1.3) as Real,
                        rng.gen_range(-0.6..1.3) as Real,
                    );
                    let target = tri.v0 + (tri.v1 - tri.v0) * l + (tri.v2 - tri.v0) * m;
                    let o = p(rng, 3.0);
                    let ray = Ray::new(o, target - o).unwrap_or(Ray::new(o, Vec3::X).unwrap());
                    (ray, tri)
                },
                |(ray, tri)| watertight(ray, tri).is_some(),
            );
            let pre_tris: Vec<PrecomputedTriangle> = cases
                .iter()
                .map(|(_, t)| PrecomputedTriangle::new(t))
                .collect();
            let pre_rays: Vec<WatertightRay> =
                cases.iter().map(|(r, _)| WatertightRay::new(r)).collect();
            let n = cases.len();
            let count = |hits: usize| black_box(hits);
            {
                report(family, "moller_trumbore", rate, n, || {
                    count(
                        cases
                            .iter()
                            .filter(|(r, t)| moller_trumbore(black_box(r), t).is_some())
                            .count(),
                    )
                });
                report(family, "moller_trumbore_culling", rate, n, || {
                    count(
                        cases
                            .iter()
                            .filter(|(r, t)| moller_trumbore_culling(black_box(r), t).is_some())
                            .count(),
                    )
                });
                report(family, "with_normal", rate, n, || {
                    count(
                        cases
                            .iter()
                            .zip(&pre_tris)
                            .filter(|((r, _), t)| with_normal(black_box(r), t).is_some())
                            .count(),
                    )
                });
            }
            report(family, "watertight", rate, n, || {
                count(
                    cases
                        .iter()
                        .filter(|(r, t)| watertight(black_box(r), t).is_some())
                        .count(),
                )
            });
            report(family, "watertight_pre", rate, n, || {
                count(
                    pre_rays
                        .iter()
                        .zip(&cases)
                        .filter(|(r, (_, t))| watertight_pre(black_box(r), t).is_some())
                        .count(),
                )
            });
        }
    }};
}

fn main() {
    family!(f32, "f32");
    family!(f64, "f64");
}
