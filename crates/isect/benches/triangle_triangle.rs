//! Triangle/triangle (RTR4 §22.11): ns/test at 10/50/90% hit rates, in process CPU time.
//!
//! Workload: pairs of random triangles (edge length about 1) with centres up to 1.2 apart
//! per axis; `guigue_devillers` (exact) classifies, so every method sees the same mix.
#[path = "common/mod.rs"]
mod common;

use rand::Rng;
use std::hint::black_box;

macro_rules! family {
    ($T:ident, $suffix:literal, $all:expr) => {{
        use isect::$T::geom::Triangle;
        use isect::$T::query::triangle_triangle::{guigue_devillers, intersection, moller};
        use isect::$T::{Real, Vec3};

        let mut rng = common::rng(0x7717);
        for &rate in common::HIT_RATES.iter() {
            let gen = |rng: &mut rand_pcg::Pcg64| {
                let mut v = |c: [f64; 3]| {
                    Vec3::new(
                        (c[0] + rng.gen_range(-0.5..0.5)) as Real,
                        (c[1] + rng.gen_range(-0.5..0.5)) as Real,
                        (c[2] + rng.gen_range(-0.5..0.5)) as Real,
                    )
                };
                let a = Triangle {
                    v0: v([0.0; 3]),
                    v1: v([0.0; 3]),
                    v2: v([0.0; 3]),
                };
                let c: [f64; 3] = [
                    rng.gen_range(-1.2..1.2),
                    rng.gen_range(-1.2..1.2),
                    rng.gen_range(-1.2..1.2),
                ];
                let mut w = |c: [f64; 3]| {
                    Vec3::new(
                        (c[0] + rng.gen_range(-0.5..0.5)) as Real,
                        (c[1] + rng.gen_range(-0.5..0.5)) as Real,
                        (c[2] + rng.gen_range(-0.5..0.5)) as Real,
                    )
                };
                let b = Triangle {
                    v0: w(c),
                    v1: w(c),
                    v2: w(c),
                };
                (a, b)
            };
            let cases = common::mix_by_rate(&mut rng, common::N_CASES, rate, gen, |(a, b)| {
                guigue_devillers(a, b)
            });
            let n = cases.len();
            common::report(
                "triangle_triangle",
                concat!("guigue_devillers", $suffix),
                rate,
                n,
                || {
                    let mut hits = 0u32;
                    for (a, b) in &cases {
                        hits += guigue_devillers(black_box(a), black_box(b)) as u32;
                    }
                    hits
                },
            );
            if $all {
                common::report(
                    "triangle_triangle",
                    concat!("moller", $suffix),
                    rate,
                    n,
                    || {
                        let mut hits = 0u32;
                        for (a, b) in &cases {
                            hits += moller(black_box(a), black_box(b)) as u32;
                        }
                        hits
                    },
                );
                common::report(
                    "triangle_triangle",
                    concat!("intersection", $suffix),
                    rate,
                    n,
                    || {
                        let mut hits = 0u32;
                        for (a, b) in &cases {
                            hits += intersection(black_box(a), black_box(b)).is_some() as u32;
                        }
                        hits
                    },
                );
            }
        }
    }};
}

fn main() {
    family!(f32, " f32", true);
    family!(f64, " f64", true);
}
