//! Batch kernels against the one-at-a-time formula, and the slice drivers against memcpy.
//!
//! Part 1: for each kernel and hit rate, the per-element scalar formula (one element per
//! call, as a user of the scalar API would loop) against the 8- and 16-lane kernels on the
//! best backend; at 50% also on each forced backend. Rows are ns per TEST (a lane kernel
//! call does W tests), followed by `SPEEDUP` lines (scalar ns / lane ns).
//!
//! Part 2: the slice drivers on 10M elements (best backend), in ns/test and GB/s of input
//! read, against `copy_from_slice` (memcpy) of the same input bytes in the same run; the
//! row drivers (`*_rows`, flat `(N, 3)` corner arrays) beside the slice drivers they
//! replace in the Python bindings.
//!
//! Part 3 (`-- rows`): the box/box row drivers on four `(N, 3)` arrays of 10M rows against a
//! memcpy and a read-only sweep of the same bytes (see `part_rows`).
#[path = "common/mod.rs"]
mod common;

use common::{mix_by_rate, report, rng, HIT_RATES, N_CASES};
use rand::Rng;
use std::hint::black_box;

macro_rules! twin_workloads {
    ($twin:ident, $m:ident) => {
        pub mod $m {
            use isect::$twin::batch::scalar;
            use isect::$twin::batch::{
                self, AabbLanes, Backend, SphereLanes, TriangleHitLanes, TriangleLanes,
            };
            use isect::$twin::geom::{Aabb, Ray, Sphere, Triangle};
            use isect::$twin::{Real, Vec3};
            use rand::Rng;

            pub type R = rand_pcg::Pcg64;

            pub fn v3(r: &mut R, lo: f64, hi: f64) -> Vec3 {
                Vec3::new(
                    r.gen_range(lo..hi) as Real,
                    r.gen_range(lo..hi) as Real,
                    r.gen_range(lo..hi) as Real,
                )
            }

            /// The query ray of the ray workloads: from near the origin along a fixed
            /// non-axis direction.
            pub fn query_ray() -> Ray {
                Ray::new(Vec3::new(-20.0, 0.3, -0.2), Vec3::new(1.0, 0.05, -0.03)).unwrap()
            }

            /// A box near the query ray's line (about one in three hit).
            pub fn gen_box(r: &mut R) -> Aabb {
                let ray = query_ray();
                let c = ray.at(r.gen_range(0.0..40.0)) + v3(r, -3.0, 3.0);
                let h = v3(r, 0.1, 1.5);
                Aabb {
                    min: c - h,
                    max: c + h,
                }
            }

            /// A triangle near the query ray's line.
            pub fn gen_tri(r: &mut R) -> Triangle {
                let ray = query_ray();
                let c = ray.at(r.gen_range(0.0..40.0)) + v3(r, -1.0, 1.0);
                Triangle {
                    v0: c + v3(r, -2.0, 2.0),
                    v1: c + v3(r, -2.0, 2.0),
                    v2: c + v3(r, -2.0, 2.0),
                }
            }

            /// A random box in a 10-unit cube.
            pub fn gen_box_cube(r: &mut R) -> Aabb {
                let c = v3(r, -5.0, 5.0);
                let h = v3(r, 0.1, 1.5);
                Aabb {
                    min: c - h,
                    max: c + h,
                }
            }

            pub fn gen_sphere(r: &mut R) -> Sphere {
                Sphere {
                    center: v3(r, -5.0, 5.0),
                    radius: r.gen_range(0.1..2.0) as Real,
                }
            }

            pub fn query_sphere() -> Sphere {
                Sphere {
                    center: Vec3::new(0.5, -0.25, 0.1),
                    radius: 2.0,
                }
            }

            pub fn query_box() -> Aabb {
                Aabb {
                    min: Vec3::new(-1.5, -1.0, -2.0),
                    max: Vec3::new(1.0, 2.0, 1.5),
                }
            }

            pub fn ray_hit(b: &Aabb) -> bool {
                scalar::ray_aabb(&query_ray(), b).is_some()
            }
            pub fn tri_hit(t: &Triangle) -> bool {
                scalar::ray_triangle(&query_ray(), t).is_some()
            }
            pub fn sphere_hit(b: &Aabb) -> bool {
                scalar::sphere_aabb(&query_sphere(), b)
            }
            pub fn box_hit(b: &Aabb) -> bool {
                scalar::aabb_aabb(&query_box(), b)
            }

            /// Scalar per-element passes.
            pub fn scalar_ray_aabb(ray: &Ray, boxes: &[Aabb]) -> (u32, Real) {
                let (mut n, mut s) = (0u32, 0.0);
                for b in boxes {
                    if let Some(h) = scalar::ray_aabb(ray, std::hint::black_box(b)) {
                        n += 1;
                        s += h.t;
                    }
                }
                (n, s)
            }
            pub fn scalar_ray_triangle(ray: &Ray, tris: &[Triangle]) -> (u32, Real) {
                let (mut n, mut s) = (0u32, 0.0);
                for t in tris {
                    if let Some(h) = scalar::ray_triangle(ray, std::hint::black_box(t)) {
                        n += 1;
                        s += h.t + h.u;
                    }
                }
                (n, s)
            }
            pub fn scalar_sphere_aabb(s: &Sphere, boxes: &[Aabb]) -> u32 {
                boxes
                    .iter()
                    .map(|b| scalar::sphere_aabb(s, std::hint::black_box(b)) as u32)
                    .sum()
            }
            pub fn scalar_sphere_aabb_pairs(ss: &[Sphere], boxes: &[Aabb]) -> u32 {
                ss.iter()
                    .zip(boxes)
                    .map(|(s, b)| scalar::sphere_aabb(std::hint::black_box(s), b) as u32)
                    .sum()
            }
            pub fn scalar_aabb_aabb(a: &Aabb, boxes: &[Aabb]) -> u32 {
                boxes
                    .iter()
                    .map(|b| scalar::aabb_aabb(a, std::hint::black_box(b)) as u32)
                    .sum()
            }
            pub fn scalar_aabb_aabb_pairs(a: &[Aabb], boxes: &[Aabb]) -> u32 {
                a.iter()
                    .zip(boxes)
                    .map(|(a, b)| scalar::aabb_aabb(std::hint::black_box(a), b) as u32)
                    .sum()
            }

            /// Lane passes (`None` = best backend through the plain form).
            pub fn lanes_ray_aabb<const W: usize>(
                be: Option<Backend>,
                ray: &Ray,
                g: &[AabbLanes<W>],
            ) -> (u32, Real) {
                let (mut n, mut s) = (0u32, 0.0);
                let mut t = [0.0; W];
                for l in g {
                    let m = match be {
                        Some(be) => batch::ray_aabb_with(be, ray, l, &mut t),
                        None => batch::ray_aabb(ray, l, &mut t),
                    };
                    n += m.count_ones();
                    s += t[0];
                }
                (n, s)
            }
            pub fn lanes_ray_triangle<const W: usize>(
                be: Option<Backend>,
                ray: &Ray,
                g: &[TriangleLanes<W>],
            ) -> (u32, Real) {
                let (mut n, mut s) = (0u32, 0.0);
                let mut h = TriangleHitLanes::<W>::MISS;
                for l in g {
                    let m = match be {
                        Some(be) => batch::ray_triangle_with(be, ray, l, &mut h),
                        None => batch::ray_triangle(ray, l, &mut h),
                    };
                    n += m.count_ones();
                    s += h.t[0] + h.u[0];
                }
                (n, s)
            }
            pub fn lanes_sphere_aabb<const W: usize>(
                be: Option<Backend>,
                sp: &Sphere,
                g: &[AabbLanes<W>],
            ) -> u32 {
                g.iter()
                    .map(|l| {
                        match be {
                            Some(be) => batch::sphere_aabb_with(be, sp, l),
                            None => batch::sphere_aabb(sp, l),
                        }
                        .count_ones()
                    })
                    .sum()
            }
            pub fn lanes_sphere_aabb_pairs<const W: usize>(
                be: Option<Backend>,
                s: &[SphereLanes<W>],
                g: &[AabbLanes<W>],
            ) -> u32 {
                s.iter()
                    .zip(g)
                    .map(|(s, l)| {
                        match be {
                            Some(be) => batch::sphere_aabb_pairs_with(be, s, l),
                            None => batch::sphere_aabb_pairs(s, l),
                        }
                        .count_ones()
                    })
                    .sum()
            }
            pub fn lanes_aabb_aabb<const W: usize>(
                be: Option<Backend>,
                a: &Aabb,
                g: &[AabbLanes<W>],
            ) -> u32 {
                g.iter()
                    .map(|l| {
                        match be {
                            Some(be) => batch::aabb_aabb_with(be, a, l),
                            None => batch::aabb_aabb(a, l),
                        }
                        .count_ones()
                    })
                    .sum()
            }
            pub fn lanes_aabb_aabb_pairs<const W: usize>(
                be: Option<Backend>,
                a: &[AabbLanes<W>],
                g: &[AabbLanes<W>],
            ) -> u32 {
                a.iter()
                    .zip(g)
                    .map(|(a, l)| {
                        match be {
                            Some(be) => batch::aabb_aabb_pairs_with(be, a, l),
                            None => batch::aabb_aabb_pairs(a, l),
                        }
                        .count_ones()
                    })
                    .sum()
            }
        }
    };
}

twin_workloads!(f32, w32);
twin_workloads!(f64, w64);

/// The lane-kernel rows of one kernel at one rate: W = 8 and 16 on the best backend, and at
/// 50% on every forced backend. Prints SPEEDUP lines against `scalar_ns`.
macro_rules! lane_rows {
    ($family:expr, $rate:expr, $n:expr, $scalar_ns:expr, |$be:ident| $pass8:expr, $pass16:expr) => {{
        let best = isect::f32::batch::best_backend();
        let mut backends: Vec<Option<isect::f32::batch::Backend>> = vec![None];
        if $rate == 0.5 {
            backends.extend(
                isect::f32::batch::available_backends()
                    .into_iter()
                    .map(Some),
            );
        }
        let mut best_speedup: f64 = 0.0;
        for &$be in &backends {
            let name = |w: usize| match $be {
                None => format!("lanes{w}_best({})", best.name()),
                Some(b) => format!("lanes{w}_{}", b.name()),
            };
            let ns8 = report($family, &name(8), $rate, $n, || $pass8);
            let ns16 = report($family, &name(16), $rate, $n, || $pass16);
            println!(
                "SPEEDUP {:<22} {:<28} hit {:>3.0}%  {:>6.1}x   {:<28} {:>6.1}x",
                $family,
                name(8),
                $rate * 100.0,
                $scalar_ns / ns8,
                name(16),
                $scalar_ns / ns16
            );
            if $be.is_none() {
                best_speedup = best_speedup.max($scalar_ns / ns8).max($scalar_ns / ns16);
            }
        }
        best_speedup
    }};
}

fn part1() {
    use w32::*;
    let mut floors: Vec<(String, f64)> = Vec::new();
    for (k, &rate) in HIT_RATES.iter().enumerate() {
        let seed = 0xB47C + k as u64;
        let ray = query_ray();

        // ray/AABB
        let boxes = mix_by_rate(&mut rng(seed), N_CASES, rate, gen_box, ray_hit);
        let g8 = isect::f32::batch::AabbLanes::<8>::from_slice(&boxes);
        let g16 = isect::f32::batch::AabbLanes::<16>::from_slice(&boxes);
        let fam = "batch_ray_aabb";
        let s = report(fam, "scalar_per_element", rate, N_CASES, || {
            scalar_ray_aabb(&ray, &boxes)
        });
        let sp = lane_rows!(
            fam,
            rate,
            N_CASES,
            s,
            |be| lanes_ray_aabb(be, &ray, &g8),
            lanes_ray_aabb(be, &ray, &g16)
        );
        floors.push((format!("{fam} {:.0}%", rate * 100.0), sp));

        // ray/triangle
        let tris = mix_by_rate(&mut rng(seed + 10), N_CASES, rate, gen_tri, tri_hit);
        let t8 = isect::f32::batch::TriangleLanes::<8>::from_slice(&tris);
        let t16 = isect::f32::batch::TriangleLanes::<16>::from_slice(&tris);
        let fam = "batch_ray_triangle";
        let s = report(fam, "scalar_per_element", rate, N_CASES, || {
            scalar_ray_triangle(&ray, &tris)
        });
        let sp = lane_rows!(
            fam,
            rate,
            N_CASES,
            s,
            |be| lanes_ray_triangle(be, &ray, &t8),
            lanes_ray_triangle(be, &ray, &t16)
        );
        floors.push((format!("{fam} {:.0}%", rate * 100.0), sp));

        // sphere/AABB, one sphere against many boxes
        let sphere = query_sphere();
        let boxes = mix_by_rate(&mut rng(seed + 20), N_CASES, rate, gen_box_cube, sphere_hit);
        let g8 = isect::f32::batch::AabbLanes::<8>::from_slice(&boxes);
        let g16 = isect::f32::batch::AabbLanes::<16>::from_slice(&boxes);
        let fam = "batch_sphere_aabb";
        let s = report(fam, "scalar_per_element", rate, N_CASES, || {
            scalar_sphere_aabb(&sphere, &boxes)
        });
        let sp = lane_rows!(
            fam,
            rate,
            N_CASES,
            s,
            |be| lanes_sphere_aabb(be, &sphere, &g8),
            lanes_sphere_aabb(be, &sphere, &g16)
        );
        floors.push((format!("{fam} {:.0}%", rate * 100.0), sp));

        // sphere/AABB pairs
        let pairs = mix_by_rate(
            &mut rng(seed + 30),
            N_CASES,
            rate,
            |r| (gen_sphere(r), gen_box_cube(r)),
            |(s, b)| isect::f32::batch::scalar::sphere_aabb(s, b),
        );
        let (ss, bs): (Vec<_>, Vec<_>) = pairs.into_iter().unzip();
        let (s8, b8) = (
            isect::f32::batch::SphereLanes::<8>::from_slice(&ss),
            isect::f32::batch::AabbLanes::<8>::from_slice(&bs),
        );
        let (s16, b16) = (
            isect::f32::batch::SphereLanes::<16>::from_slice(&ss),
            isect::f32::batch::AabbLanes::<16>::from_slice(&bs),
        );
        let fam = "batch_sphere_aabb_pair";
        let s = report(fam, "scalar_per_element", rate, N_CASES, || {
            scalar_sphere_aabb_pairs(&ss, &bs)
        });
        let sp = lane_rows!(
            fam,
            rate,
            N_CASES,
            s,
            |be| lanes_sphere_aabb_pairs(be, &s8, &b8),
            lanes_sphere_aabb_pairs(be, &s16, &b16)
        );
        floors.push((format!("{fam} {:.0}%", rate * 100.0), sp));

        // AABB/AABB, one box against many
        let qb = query_box();
        let boxes = mix_by_rate(&mut rng(seed + 40), N_CASES, rate, gen_box_cube, box_hit);
        let g8 = isect::f32::batch::AabbLanes::<8>::from_slice(&boxes);
        let g16 = isect::f32::batch::AabbLanes::<16>::from_slice(&boxes);
        let fam = "batch_aabb_aabb";
        let s = report(fam, "scalar_per_element", rate, N_CASES, || {
            scalar_aabb_aabb(&qb, &boxes)
        });
        let sp = lane_rows!(
            fam,
            rate,
            N_CASES,
            s,
            |be| lanes_aabb_aabb(be, &qb, &g8),
            lanes_aabb_aabb(be, &qb, &g16)
        );
        floors.push((format!("{fam} {:.0}%", rate * 100.0), sp));

        // AABB/AABB pairs
        let pairs = mix_by_rate(
            &mut rng(seed + 50),
            N_CASES,
            rate,
            |r| (gen_box_cube(r), gen_box_cube(r)),
            |(a, b)| isect::f32::batch::scalar::aabb_aabb(a, b),
        );
        let (aa, bs): (Vec<_>, Vec<_>) = pairs.into_iter().unzip();
        let (a8, b8) = (
            isect::f32::batch::AabbLanes::<8>::from_slice(&aa),
            isect::f32::batch::AabbLanes::<8>::from_slice(&bs),
        );
        let (a16, b16) = (
            isect::f32::batch::AabbLanes::<16>::from_slice(&aa),
            isect::f32::batch::AabbLanes::<16>::from_slice(&bs),
        );
        let fam = "batch_aabb_aabb_pair";
        let s = report(fam, "scalar_per_element", rate, N_CASES, || {
            scalar_aabb_aabb_pairs(&aa, &bs)
        });
        let sp = lane_rows!(
            fam,
            rate,
            N_CASES,
            s,
            |be| lanes_aabb_aabb_pairs(be, &a8, &b8),
            lanes_aabb_aabb_pairs(be, &a16, &b16)
        );
        floors.push((format!("{fam} {:.0}%", rate * 100.0), sp));
    }
    for (what, sp) in floors {
        let verdict = if sp >= 4.0 { "ok" } else { "BELOW FLOOR" };
        println!("FLOOR {what:<32} best lane speedup {sp:>6.1}x (floor 4x): {verdict}");
    }
}

/// f64 at 50%: scalar per element against 4 and 8 lanes on the best backend.
fn part1_f64() {
    use w64::*;
    let rate = 0.5;
    let ray = query_ray();
    let boxes = mix_by_rate(&mut rng(0xF64), N_CASES, rate, gen_box, ray_hit);
    let g4 = isect::f64::batch::AabbLanes::<4>::from_slice(&boxes);
    let g8 = isect::f64::batch::AabbLanes::<8>::from_slice(&boxes);
    let fam = "batch_ray_aabb";
    let best = isect::f64::batch::best_backend().name();
    let s = report(fam, "f64_scalar_per_element", rate, N_CASES, || {
        scalar_ray_aabb(&ray, &boxes)
    });
    let a = report(
        fam,
        &format!("f64_lanes4_best({best})"),
        rate,
        N_CASES,
        || lanes_ray_aabb(None, &ray, &g4),
    );
    let b = report(
        fam,
        &format!("f64_lanes8_best({best})"),
        rate,
        N_CASES,
        || lanes_ray_aabb(None, &ray, &g8),
    );
    println!(
        "SPEEDUP {fam:<22} f64 lanes4 {:>6.1}x  lanes8 {:>6.1}x",
        s / a,
        s / b
    );

    let tris = mix_by_rate(&mut rng(0xF65), N_CASES, rate, gen_tri, tri_hit);
    let t4 = isect::f64::batch::TriangleLanes::<4>::from_slice(&tris);
    let t8 = isect::f64::batch::TriangleLanes::<8>::from_slice(&tris);
    let fam = "batch_ray_triangle";
    let s = report(fam, "f64_scalar_per_element", rate, N_CASES, || {
        scalar_ray_triangle(&ray, &tris)
    });
    let a = report(
        fam,
        &format!("f64_lanes4_best({best})"),
        rate,
        N_CASES,
        || lanes_ray_triangle(None, &ray, &t4),
    );
    let b = report(
        fam,
        &format!("f64_lanes8_best({best})"),
        rate,
        N_CASES,
        || lanes_ray_triangle(None, &ray, &t8),
    );
    println!(
        "SPEEDUP {fam:<22} f64 lanes4 {:>6.1}x  lanes8 {:>6.1}x",
        s / a,
        s / b
    );

    let sphere = query_sphere();
    let boxes = mix_by_rate(&mut rng(0xF66), N_CASES, rate, gen_box_cube, sphere_hit);
    let g4 = isect::f64::batch::AabbLanes::<4>::from_slice(&boxes);
    let g8 = isect::f64::batch::AabbLanes::<8>::from_slice(&boxes);
    let fam = "batch_sphere_aabb";
    let s = report(fam, "f64_scalar_per_element", rate, N_CASES, || {
        scalar_sphere_aabb(&sphere, &boxes)
    });
    let a = report(
        fam,
        &format!("f64_lanes4_best({best})"),
        rate,
        N_CASES,
        || lanes_sphere_aabb(None, &sphere, &g4),
    );
    let b = report(
        fam,
        &format!("f64_lanes8_best({best})"),
        rate,
        N_CASES,
        || lanes_sphere_aabb(None, &sphere, &g8),
    );
    println!(
        "SPEEDUP {fam:<22} f64 lanes4 {:>6.1}x  lanes8 {:>6.1}x",
        s / a,
        s / b
    );

    let qb = query_box();
    let boxes = mix_by_rate(&mut rng(0xF67), N_CASES, rate, gen_box_cube, box_hit);
    let g4 = isect::f64::batch::AabbLanes::<4>::from_slice(&boxes);
    let g8 = isect::f64::batch::AabbLanes::<8>::from_slice(&boxes);
    let fam = "batch_aabb_aabb";
    let s = report(fam, "f64_scalar_per_element", rate, N_CASES, || {
        scalar_aabb_aabb(&qb, &boxes)
    });
    let a = report(
        fam,
        &format!("f64_lanes4_best({best})"),
        rate,
        N_CASES,
        || lanes_aabb_aabb(None, &qb, &g4),
    );
    let b = report(
        fam,
        &format!("f64_lanes8_best({best})"),
        rate,
        N_CASES,
        || lanes_aabb_aabb(None, &qb, &g8),
    );
    println!(
        "SPEEDUP {fam:<22} f64 lanes4 {:>6.1}x  lanes8 {:>6.1}x",
        s / a,
        s / b
    );
}

/// Elements in the slice-driver workloads.
const BIG: usize = 10_000_000;

/// A 64K-case mix at `rate`, repeated to `BIG` elements.
fn tiled<T: Copy, R: Rng>(
    r: &mut R,
    rate: f64,
    gen: impl FnMut(&mut R) -> T,
    is_hit: impl Fn(&T) -> bool,
) -> Vec<T> {
    let base = mix_by_rate(r, 1 << 16, rate, gen, is_hit);
    base.iter().cycle().take(BIG).copied().collect()
}

/// Times `copy_from_slice` of `src` (memcpy of its bytes); returns GB/s.
fn memcpy_row<T: Copy>(what: &str, src: &[T]) -> f64 {
    let mut dst = src.to_vec();
    let bytes = std::mem::size_of_val(src) as f64 / src.len() as f64;
    let ns = report("batch_memcpy", what, 0.5, src.len(), || {
        dst.copy_from_slice(black_box(src));
        black_box(&dst[dst.len() / 2]);
    });
    bytes / ns
}

/// Elements of the in-cache driver runs (about 2-3 MB of input: the kernels' own speed).
const SMALL: usize = 1 << 16;

fn driver_line(what: &str, ns: f64, bytes_per_test: f64, copy_gbps: f64) {
    let gbps = bytes_per_test / ns;
    println!(
        "BANDWIDTH {what:<26} {ns:>7.3} ns/test  {gbps:>6.2} GB/s input read  memcpy {copy_gbps:>6.2} GB/s  ratio {:>5.2}",
        gbps / copy_gbps
    );
}

fn part2() {
    use isect::f32::batch;
    use isect::f32::geom::{Aabb, Sphere, Triangle};
    use w32::*;
    let sz_box = std::mem::size_of::<Aabb>() as f64;
    let sz_tri = std::mem::size_of::<Triangle>() as f64;
    let sz_sph = std::mem::size_of::<Sphere>() as f64;
    let best = batch::best_backend().name();
    let ray = query_ray();

    // ray/AABB
    {
        let boxes = tiled(&mut rng(1), 0.5, gen_box, ray_hit);
        let copy = memcpy_row("copy 10M Aabb", &boxes);
        let (mut hit, mut t) = (vec![false; BIG], vec![0.0; BIG]);
        let ns = report(
            "batch_ray_aabb_many",
            &format!("10M best({best})"),
            0.5,
            BIG,
            || {
                batch::ray_aabb_many(&ray, black_box(&boxes), &mut hit, &mut t).unwrap();
                black_box(hit[BIG / 3]);
            },
        );
        for be in batch::available_backends() {
            report(
                "batch_ray_aabb_many",
                &format!("64K in-cache {}", be.name()),
                0.5,
                SMALL,
                || {
                    batch::ray_aabb_many_with(
                        be,
                        &ray,
                        black_box(&boxes[..SMALL]),
                        &mut hit[..SMALL],
                        &mut t[..SMALL],
                    )
                    .unwrap();
                },
            );
        }
        driver_line("ray_aabb_many", ns, sz_box, copy);
        // The same boxes as flat (N, 3) corner rows, read in place by the row driver.
        let mn: Vec<f32> = boxes.iter().flat_map(|b| b.min.to_array()).collect();
        let mx: Vec<f32> = boxes.iter().flat_map(|b| b.max.to_array()).collect();
        drop(boxes);
        let copy = memcpy_row("copy 10M (3,) rows", &mn);
        let ns = report(
            "batch_ray_aabb_rows",
            &format!("10M best({best})"),
            0.5,
            BIG,
            || {
                batch::ray_aabb_rows(&ray, black_box(&mn), black_box(&mx), &mut hit, &mut t)
                    .unwrap();
                black_box(hit[BIG / 3]);
            },
        );
        for be in batch::available_backends() {
            report(
                "batch_ray_aabb_rows",
                &format!("64K in-cache {}", be.name()),
                0.5,
                SMALL,
                || {
                    batch::ray_aabb_rows_with(
                        be,
                        &ray,
                        black_box(&mn[..3 * SMALL]),
                        black_box(&mx[..3 * SMALL]),
                        &mut hit[..SMALL],
                        &mut t[..SMALL],
                    )
                    .unwrap();
                },
            );
        }
        driver_line("ray_aabb_rows", ns, 24.0, copy);
    }
    // ray/triangle
    {
        let tris = tiled(&mut rng(2), 0.5, gen_tri, tri_hit);
        let copy = memcpy_row("copy 10M Triangle", &tris);
        let (mut hit, mut t, mut u, mut v) = (
            vec![false; BIG],
            vec![0.0; BIG],
            vec![0.0; BIG],
            vec![0.0; BIG],
        );
        let ns = report(
            "batch_ray_triangle_many",
            &format!("10M best({best})"),
            0.5,
            BIG,
            || {
                batch::ray_triangle_many(&ray, black_box(&tris), &mut hit, &mut t, &mut u, &mut v)
                    .unwrap();
                black_box(hit[BIG / 3]);
            },
        );
        for be in batch::available_backends() {
            report(
                "batch_ray_triangle_many",
                &format!("64K in-cache {}", be.name()),
                0.5,
                SMALL,
                || {
                    batch::ray_triangle_many_with(
                        be,
                        &ray,
                        black_box(&tris[..SMALL]),
                        &mut hit[..SMALL],
                        &mut t[..SMALL],
                        &mut u[..SMALL],
                        &mut v[..SMALL],
                    )
                    .unwrap();
                },
            );
        }
        driver_line("ray_triangle_many", ns, sz_tri, copy);
    }
    // sphere/AABB: one against many, then pairs
    {
        let sphere = query_sphere();
        let boxes = tiled(&mut rng(3), 0.5, gen_box_cube, sphere_hit);
        let copy = memcpy_row("copy 10M Aabb", &boxes);
        let mut out = vec![false; BIG];
        let ns = report(
            "batch_sphere_aabb_many",
            &format!("10M best({best})"),
            0.5,
            BIG,
            || {
                batch::sphere_aabb_many(&sphere, black_box(&boxes), &mut out).unwrap();
                black_box(out[BIG / 3]);
            },
        );
        for be in batch::available_backends() {
            report(
                "batch_sphere_aabb_many",
                &format!("64K in-cache {}", be.name()),
                0.5,
                SMALL,
                || {
                    batch::sphere_aabb_many_with(
                        be,
                        &sphere,
                        black_box(&boxes[..SMALL]),
                        &mut out[..SMALL],
                    )
                    .unwrap();
                },
            );
        }
        driver_line("sphere_aabb_many", ns, sz_box, copy);
        drop(boxes);
        let pairs = tiled(
            &mut rng(4),
            0.5,
            |r| (gen_sphere(r), gen_box_cube(r)),
            |(s, b)| batch::scalar::sphere_aabb(s, b),
        );
        let (ss, bs): (Vec<_>, Vec<_>) = pairs.into_iter().unzip();
        let c1 = memcpy_row("copy 10M Sphere", &ss);
        let c2 = memcpy_row("copy 10M Aabb", &bs);
        // Both inputs are read: the copy rate of both, one after the other.
        let copy = (sz_sph + sz_box) / (sz_sph / c1 + sz_box / c2);
        let ns = report(
            "batch_sphere_aabb_pairs",
            &format!("10M best({best})"),
            0.5,
            BIG,
            || {
                batch::sphere_aabb_pairs_many(black_box(&ss), black_box(&bs), &mut out).unwrap();
                black_box(out[BIG / 3]);
            },
        );
        for be in batch::available_backends() {
            report(
                "batch_sphere_aabb_pairs",
                &format!("64K in-cache {}", be.name()),
                0.5,
                SMALL,
                || {
                    batch::sphere_aabb_pairs_many_with(
                        be,
                        black_box(&ss[..SMALL]),
                        black_box(&bs[..SMALL]),
                        &mut out[..SMALL],
                    )
                    .unwrap();
                },
            );
        }
        driver_line("sphere_aabb_pairs_many", ns, sz_sph + sz_box, copy);
    }
    // AABB/AABB: one against many, then pairs
    {
        let qb = query_box();
        let boxes = tiled(&mut rng(5), 0.5, gen_box_cube, box_hit);
        let copy = memcpy_row("copy 10M Aabb", &boxes);
        let mut out = vec![false; BIG];
        let ns = report(
            "batch_aabb_aabb_many",
            &format!("10M best({best})"),
            0.5,
            BIG,
            || {
                batch::aabb_aabb_many(&qb, black_box(&boxes), &mut out).unwrap();
                black_box(out[BIG / 3]);
            },
        );
        for be in batch::available_backends() {
            report(
                "batch_aabb_aabb_many",
                &format!("64K in-cache {}", be.name()),
                0.5,
                SMALL,
                || {
                    batch::aabb_aabb_many_with(
                        be,
                        &qb,
                        black_box(&boxes[..SMALL]),
                        &mut out[..SMALL],
                    )
                    .unwrap();
                },
            );
        }
        driver_line("aabb_aabb_many", ns, sz_box, copy);
        drop(boxes);
        let pairs = tiled(
            &mut rng(6),
            0.5,
            |r| (gen_box_cube(r), gen_box_cube(r)),
            |(a, b)| batch::scalar::aabb_aabb(a, b),
        );
        let (aa, bs): (Vec<_>, Vec<_>) = pairs.into_iter().unzip();
        let copy = memcpy_row("copy 10M Aabb", &aa);
        let ns = report(
            "batch_aabb_aabb_pairs",
            &format!("10M best({best})"),
            0.5,
            BIG,
            || {
                batch::aabb_aabb_pairs_many(black_box(&aa), black_box(&bs), &mut out).unwrap();
                black_box(out[BIG / 3]);
            },
        );
        for be in batch::available_backends() {
            report(
                "batch_aabb_aabb_pairs",
                &format!("64K in-cache {}", be.name()),
                0.5,
                SMALL,
                || {
                    batch::aabb_aabb_pairs_many_with(
                        be,
                        black_box(&aa[..SMALL]),
                        black_box(&bs[..SMALL]),
                        &mut out[..SMALL],
                    )
                    .unwrap();
                },
            );
        }
        driver_line("aabb_aabb_pairs_many", ns, 2.0 * sz_box, copy);
        // The same pairs as four flat (N, 3) corner arrays (NumPy's layout), read in place.
        let rows = |v: &[Aabb], max: bool| -> Vec<f32> {
            v.iter()
                .flat_map(|b| if max { b.max } else { b.min }.to_array())
                .collect()
        };
        let (a0, a1, b0, b1) = (
            rows(&aa, false),
            rows(&aa, true),
            rows(&bs, false),
            rows(&bs, true),
        );
        drop((aa, bs));
        let copy = memcpy_row("copy 10M (3,) rows", &a0);
        let ns = report(
            "batch_aabb_aabb_pairs_rows",
            &format!("10M best({best})"),
            0.5,
            BIG,
            || {
                batch::aabb_aabb_pairs_rows(
                    black_box(&a0),
                    black_box(&a1),
                    black_box(&b0),
                    black_box(&b1),
                    &mut out,
                )
                .unwrap();
                black_box(out[BIG / 3]);
            },
        );
        for be in batch::available_backends() {
            let k = 3 * SMALL;
            report(
                "batch_aabb_aabb_pairs_rows",
                &format!("64K in-cache {}", be.name()),
                0.5,
                SMALL,
                || {
                    batch::aabb_aabb_pairs_rows_with(
                        be,
                        black_box(&a0[..k]),
                        black_box(&a1[..k]),
                        black_box(&b0[..k]),
                        black_box(&b1[..k]),
                        &mut out[..SMALL],
                    )
                    .unwrap();
                },
            );
        }
        driver_line("aabb_aabb_pairs_rows", ns, 48.0, copy);
    }
}

/// Times `pass` over `bytes` of input and returns GB/s (the bytes counted once).
fn gbps(family: &str, what: &str, n: usize, bytes: f64, pass: impl FnMut()) -> f64 {
    let ns = report(family, what, 0.5, n, pass);
    bytes / (ns * n as f64)
}

/// Box/box pairs from four `(N, 3)` `f32` row arrays (NumPy's layout for the Python
/// `aabb_aabb` on arrays), 10M pairs out of cache, single thread: the row drivers against a
/// memcpy of the same 480 MB and a plain read of them, in the same process.
///
/// `BANDWIDTH` lines give the driver's rate of input read (GB/s, each byte once) and two
/// ratios: against the memcpy's copy rate (bytes copied per second; the memcpy also writes
/// as many bytes and reads the destination for ownership) and against a read-only sweep of
/// the same arrays (the single-thread read ceiling). `rows_aabb` is `aabb_aabb_rows` (one box
/// against the `b` rows, 240 MB).
fn part_rows() {
    use isect::f32::batch;
    use w32::*;
    let best = batch::best_backend().name();
    let pairs = tiled(
        &mut rng(6),
        0.5,
        |r| (gen_box_cube(r), gen_box_cube(r)),
        |(a, b)| batch::scalar::aabb_aabb(a, b),
    );
    let rows = |max: bool, second: bool| -> Vec<f32> {
        pairs
            .iter()
            .flat_map(|(a, b)| {
                let bx = if second { b } else { a };
                if max { bx.max } else { bx.min }.to_array()
            })
            .collect()
    };
    let src = [
        rows(false, false),
        rows(true, false),
        rows(false, true),
        rows(true, true),
    ];
    let qb = pairs[0].0;
    drop(pairs);
    let bytes4 = 4.0 * std::mem::size_of_val(&src[0][..]) as f64;
    let fam = "batch_rows_bandwidth";
    let copy = {
        // Written once before timing: a fresh `vec![0.0; n]` is lazily mapped zero pages, and
        // page faults on the first pass would make memcpy look slower than it is.
        let mut dst: Vec<Vec<f32>> = src.iter().map(|v| vec![1.0; v.len()]).collect();
        gbps(fam, "memcpy 4 x (10M, 3) f32", BIG, bytes4, || {
            for (d, s) in dst.iter_mut().zip(&src) {
                d.copy_from_slice(black_box(s));
            }
            black_box(&dst[3][BIG]);
        })
    };
    let read = gbps(fam, "read-only sweep (xor)", BIG, bytes4, || {
        let mut x = [0u32; 16];
        for s in &src {
            for c in black_box(s).chunks_exact(16) {
                for (xi, v) in x.iter_mut().zip(c) {
                    *xi ^= v.to_bits();
                }
            }
        }
        black_box(x);
    });
    let line = |what: &str, g: f64| {
        println!(
            "BANDWIDTH {what:<34} {g:>6.2} GB/s input read  memcpy {copy:>6.2} GB/s ({:>5.2} read+write)  ratio {:>5.2}  read-only sweep {read:>6.2} GB/s  ratio {:>5.2}",
            2.0 * copy,
            g / copy,
            g / read
        );
    };
    line("memcpy (bytes copied)", copy);
    let mut out = vec![false; BIG];
    let mut backends = vec![None];
    backends.extend(batch::available_backends().into_iter().map(Some));
    for be in backends {
        let name = be.map_or(format!("best({best})"), |b| b.name().to_string());
        let g = gbps(fam, &format!("pairs_rows 10M {name}"), BIG, bytes4, || {
            let r = match be {
                None => batch::aabb_aabb_pairs_rows(
                    black_box(&src[0]),
                    black_box(&src[1]),
                    black_box(&src[2]),
                    black_box(&src[3]),
                    &mut out,
                ),
                Some(b) => batch::aabb_aabb_pairs_rows_with(
                    b,
                    black_box(&src[0]),
                    black_box(&src[1]),
                    black_box(&src[2]),
                    black_box(&src[3]),
                    &mut out,
                ),
            };
            black_box((r.unwrap(), out[BIG / 3]));
        });
        line(&format!("aabb_aabb_pairs_rows {name}"), g);
    }
    let g = gbps(
        fam,
        &format!("rows 10M best({best})"),
        BIG,
        bytes4 / 2.0,
        || {
            let r = batch::aabb_aabb_rows(&qb, black_box(&src[2]), black_box(&src[3]), &mut out);
            black_box((r.unwrap(), out[BIG / 3]));
        },
    );
    line(&format!("aabb_aabb_rows best({best})"), g);

    // Two threads, wall clock (the machine's two cores): the read ceiling of the memory system
    // as a two-thread caller (the Python binding, on rayon) sees it, against a single-thread
    // memcpy timed the same way, as NumPy's copyto runs.
    let wall = |mut pass: Box<dyn FnMut() + '_>| -> f64 {
        pass();
        (0..5)
            .map(|_| {
                let t = std::time::Instant::now();
                pass();
                t.elapsed().as_secs_f64()
            })
            .fold(f64::INFINITY, f64::min)
    };
    fn half(s: &[f32], h: usize) -> &[f32] {
        let (a, b) = s.split_at((BIG / 2) * 3);
        if h == 0 {
            a
        } else {
            b
        }
    }
    let mut dst: Vec<Vec<f32>> = src.iter().map(|v| vec![1.0; v.len()]).collect();
    let copy_w = bytes4
        / wall(Box::new(|| {
            for (d, s) in dst.iter_mut().zip(&src) {
                d.copy_from_slice(black_box(s));
            }
            black_box(&dst[3][BIG]);
        }))
        / 1e9;
    let read2 = bytes4
        / wall(Box::new(|| {
            std::thread::scope(|sc| {
                for h in 0..2 {
                    let src = &src;
                    sc.spawn(move || {
                        let mut x = [0u32; 16];
                        for s in src {
                            let part = half(s, h);
                            for c in black_box(part).chunks_exact(16) {
                                for (xi, v) in x.iter_mut().zip(c) {
                                    *xi ^= v.to_bits();
                                }
                            }
                        }
                        black_box(x);
                    });
                }
            })
        }))
        / 1e9;
    let (o1, o2) = out.split_at_mut(BIG / 2);
    let mut outs = [o1, o2];
    let pairs2 = bytes4
        / wall(Box::new(|| {
            std::thread::scope(|sc| {
                for (h, o) in outs.iter_mut().enumerate() {
                    let src = &src;
                    sc.spawn(move || {
                        let r = batch::aabb_aabb_pairs_rows(
                            black_box(half(&src[0], h)),
                            black_box(half(&src[1], h)),
                            black_box(half(&src[2], h)),
                            black_box(half(&src[3], h)),
                            o,
                        );
                        black_box(r.is_ok());
                    });
                }
            })
        }))
        / 1e9;
    println!(
        "BANDWIDTH2 wall clock: memcpy 1 thread {copy_w:>6.2} GB/s copied ({:>5.2} read+write); read-only sweep 2 threads {read2:>6.2} GB/s ({:>5.1}% of read+write copy); aabb_aabb_pairs_rows 2 threads {pairs2:>6.2} GB/s input read ({:>5.1}% of read+write copy)",
        2.0 * copy_w,
        100.0 * read2 / (2.0 * copy_w),
        100.0 * pairs2 / (2.0 * copy_w)
    );
}

fn main() {
    // `cargo bench` passes `--bench`; anything else (e.g. `cargo test --benches`) runs nothing.
    if !std::env::args().any(|a| a == "--bench") {
        return;
    }
    println!(
        "batch: backends {:?}, best {:?}",
        isect::f32::batch::available_backends(),
        isect::f32::batch::best_backend()
    );
    // `cargo bench --bench batch -- kernels`, `-- drivers` or `-- rows` runs one part only.
    let only = |what: &str| std::env::args().any(|a| a == what);
    let all = !only("kernels") && !only("drivers") && !only("rows");
    if all || only("kernels") {
        part1();
        part1_f64();
    }
    if all || only("drivers") {
        part2();
    }
    if all || only("rows") {
        part_rows();
    }
}
