//! Ray/polygon timings (RTR4 §22.9) at predetermined hit rates (§22.5): `crossings` (the
//! default, even-odd) and `winding_number` (nonzero) on the same workloads, classified by
//! `crossings`; and the 2D point-in-polygon helpers on the projected cases. f32 and f64.
//!
//! Workload: polygons of 3–12 vertices (convex, concave stars, pentagrams) of radius 1 in a
//! random plane through a point of `[−1, 1]³`, and a ray from `[−3, 3]³` aimed at a point of
//! that plane within radius 1.5 of the centre.
#[path = "common/mod.rs"]
mod common;

use rand::Rng;
use std::hint::black_box;

/// `cargo bench --bench ray_polygon -- NAME` times only the methods whose name contains NAME.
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

/// A 2D outline: kind 0 convex n-gon, 1 star with 2n vertices, 2 pentagram-like {n/2}.
fn outline(kind: u32, n: usize, phase: f64) -> Vec<[f64; 2]> {
    use std::f64::consts::TAU;
    let at = |k: usize, m: usize, r: f64| {
        let a = phase + TAU * k as f64 / m as f64;
        [r * a.cos(), r * a.sin()]
    };
    match kind {
        0 => (0..n).map(|k| at(k, n, 1.0)).collect(),
        1 => (0..2 * n)
            .map(|k| at(k, 2 * n, if k % 2 == 0 { 1.0 } else { 0.45 }))
            .collect(),
        _ => {
            let m = n | 1;
            (0..m).map(|k| at((2 * k) % m, m, 1.0)).collect()
        }
    }
}

macro_rules! family {
    ($twin:ident, $label:expr) => {{
        use isect::$twin::geom::{Polygon, Ray};
        use isect::$twin::query::ray_polygon::*;
        use isect::$twin::{Real, Vec3};
        let family = concat!("ray_polygon ", $label);
        for (ri, &rate) in common::HIT_RATES.iter().enumerate() {
            let mut rng = common::rng(0x901 + ri as u64);
            let cases: Vec<(Ray, Polygon, [Real; 2], Vec<[Real; 2]>)> = common::mix_by_rate(
                &mut rng,
                common::N_CASES,
                rate,
                |rng| loop {
                    let kind = rng.gen_range(0..3u32);
                    let n = rng.gen_range(3..7usize);
                    let pts = outline(kind, n, rng.gen_range(0.0..6.3));
                    let v3 = |rng: &mut rand_pcg::Pcg64, s: f64| {
                        [
                            rng.gen_range(-s..s),
                            rng.gen_range(-s..s),
                            rng.gen_range(-s..s),
                        ]
                    };
                    let nrm = v3(rng, 1.0);
                    let len = (nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]).sqrt();
                    if len < 0.1 {
                        continue;
                    }
                    let nn = nrm.map(|x| x / len);
                    let h = if nn[0].abs() < 0.9 {
                        [1.0, 0.0, 0.0]
                    } else {
                        [0.0, 1.0, 0.0]
                    };
                    let cr = |a: [f64; 3], b: [f64; 3]| {
                        [
                            a[1] * b[2] - a[2] * b[1],
                            a[2] * b[0] - a[0] * b[2],
                            a[0] * b[1] - a[1] * b[0],
                        ]
                    };
                    let u = cr(nn, h);
                    let lu = (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]).sqrt();
                    let u = u.map(|x| x / lu);
                    let w = cr(nn, u);
                    let c = v3(rng, 1.0);
                    let emb = |p: [f64; 2]| {
                        Vec3::new(
                            (c[0] + p[0] * u[0] + p[1] * w[0]) as Real,
                            (c[1] + p[0] * u[1] + p[1] * w[1]) as Real,
                            (c[2] + p[0] * u[2] + p[1] * w[2]) as Real,
                        )
                    };
                    let Ok(poly) = Polygon::new(pts.iter().map(|&p| emb(p)).collect()) else {
                        continue;
                    };
                    let target = emb([rng.gen_range(-1.5..1.5), rng.gen_range(-1.5..1.5)]);
                    let o = v3(rng, 3.0);
                    let o = Vec3::new(o[0] as Real, o[1] as Real, o[2] as Real);
                    let Ok(ray) = Ray::new(o, target - o) else {
                        continue;
                    };
                    // The 2D view: the polygon's own 2D outline and the target.
                    let p2 = [
                        (target - emb([0.0, 0.0])).dot(Vec3::new(
                            u[0] as Real,
                            u[1] as Real,
                            u[2] as Real,
                        )),
                        (target - emb([0.0, 0.0])).dot(Vec3::new(
                            w[0] as Real,
                            w[1] as Real,
                            w[2] as Real,
                        )),
                    ];
                    let v2: Vec<[Real; 2]> =
                        pts.iter().map(|p| [p[0] as Real, p[1] as Real]).collect();
                    break (ray, poly, p2, v2);
                },
                |(ray, poly, _, _)| crossings(ray, poly).is_some(),
            );
            let n = cases.len();
            report(family, "crossings", rate, n, || {
                black_box(
                    cases
                        .iter()
                        .filter(|(r, p, _, _)| crossings(black_box(r), p).is_some())
                        .count(),
                )
            });
            report(family, "winding_number", rate, n, || {
                black_box(
                    cases
                        .iter()
                        .filter(|(r, p, _, _)| winding_number(black_box(r), p).is_some())
                        .count(),
                )
            });
            report(family, "point_in_polygon_crossings", rate, n, || {
                black_box(
                    cases
                        .iter()
                        .filter(|(_, _, p, v)| point_in_polygon_crossings(black_box(*p), v))
                        .count(),
                )
            });
            report(family, "winding_number_2d", rate, n, || {
                black_box(
                    cases
                        .iter()
                        .map(|(_, _, p, v)| winding_number_2d(black_box(*p), v) as i64)
                        .sum::<i64>(),
                )
            });
        }
    }};
}

fn main() {
    family!(f32, "f32");
    family!(f64, "f64");
}
