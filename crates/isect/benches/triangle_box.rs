//! Triangle/AABB (RTR4 §22.12): ns/test at 10/50/90% hit rates, in process CPU time.
//!
//! Workload: a box with half extents in [0.1, 0.6] at the origin and a random triangle
//! (edge length about 1) centred up to 1.4 away per axis; `sat_exact` classifies, so every
//! method sees the same mix.
#[path = "common/mod.rs"]
mod common;

use rand::Rng;
use std::hint::black_box;

macro_rules! family {
    ($T:ident, $suffix:literal) => {{
        use isect::$T::geom::{Aabb, Triangle};
        use isect::$T::query::triangle_box::{sat, sat_exact};
        use isect::$T::{Real, Vec3};

        let mut rng = common::rng(0xb0c5);
        for &rate in common::HIT_RATES.iter() {
            let gen = |rng: &mut rand_pcg::Pcg64| {
                let h = Vec3::new(
                    rng.gen_range(0.1..0.6),
                    rng.gen_range(0.1..0.6),
                    rng.gen_range(0.1..0.6),
                );
                let b = Aabb { min: -h, max: h };
                let c: [f64; 3] = [
                    rng.gen_range(-1.4..1.4),
                    rng.gen_range(-1.4..1.4),
                    rng.gen_range(-1.4..1.4),
                ];
                let mut v = || {
                    Vec3::new(
                        (c[0] + rng.gen_range(-0.5..0.5)) as Real,
                        (c[1] + rng.gen_range(-0.5..0.5)) as Real,
                        (c[2] + rng.gen_range(-0.5..0.5)) as Real,
                    )
                };
                let t = Triangle {
                    v0: v(),
                    v1: v(),
                    v2: v(),
                };
                (t, b)
            };
            let cases = common::mix_by_rate(&mut rng, common::N_CASES, rate, gen, |(t, b)| {
                sat_exact(t, b)
            });
            let n = cases.len();
            common::report("triangle_box", concat!("sat", $suffix), rate, n, || {
                let mut hits = 0u32;
                for (t, b) in &cases {
                    hits += sat(black_box(t), black_box(b)) as u32;
                }
                hits
            });
            common::report(
                "triangle_box",
                concat!("sat_exact", $suffix),
                rate,
                n,
                || {
                    let mut hits = 0u32;
                    for (t, b) in &cases {
                        hits += sat_exact(black_box(t), black_box(b)) as u32;
                    }
                    hits
                },
            );
        }
    }};
}

fn main() {
    family!(f32, " f32");
    family!(f64, " f64");
}
