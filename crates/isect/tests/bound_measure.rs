//! Measures and geometric probability (RTR4 §22.4), both twins:
//! - exact values: unit cube, 1×2×3 box, spheres, the book's examples (a sphere around a cube
//!   is 1.155 times as likely to meet a plane; π/2 and 6/π for rays), an octahedron, flat and
//!   segment k-DOPs, a cube's 14- and 26-DOP (slabs touching only at edges and corners);
//! - Monte Carlo (fixed seed): over uniformly random directions the mean projected area of a
//!   convex body is a quarter of its surface area (Cauchy) and the mean extent is its mean
//!   width, for boxes, k-DOPs, spheres and random convex polyhedra, within 5 standard errors
//!   of the sample mean (a false failure has probability below 1e-6 per check);
//! - `relative_hit_probability`, including a degenerate outer body.
mod support;

#[path = "support/ref_bound.rs"]
mod ref_bound;

use rand::{Rng, SeedableRng};
use std::f64::consts::PI;

/// Uniform unit vector (normalized Gaussian, Box–Muller).
fn direction(rng: &mut impl Rng) -> [f64; 3] {
    loop {
        let v = [
            rng.gen_range(-1.0..1.0),
            rng.gen_range(-1.0..1.0),
            rng.gen_range(-1.0f64..1.0),
        ];
        let l = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        if l > 1e-3 && l <= 1.0 {
            return [v[0] / l, v[1] / l, v[2] / l];
        }
    }
}

/// Mean and standard error of the projected area and extent of `verts` over `n` random
/// directions.
fn monte_carlo(verts: &[[f64; 3]], n: usize, seed: u64) -> ((f64, f64), (f64, f64)) {
    let mut rng = rand_pcg::Pcg64::seed_from_u64(seed);
    let (mut sa, mut sa2, mut sw, mut sw2) = (0.0, 0.0, 0.0, 0.0);
    for _ in 0..n {
        let u = direction(&mut rng);
        let (area, width) = ref_bound::projection(verts, u);
        sa += area;
        sa2 += area * area;
        sw += width;
        sw2 += width * width;
    }
    let nf = n as f64;
    let stat = |s: f64, s2: f64| {
        let m = s / nf;
        let var = (s2 / nf - m * m).max(0.0) * nf / (nf - 1.0);
        (m, (var / nf).sqrt())
    };
    (stat(sa, sa2), stat(sw, sw2))
}

/// Asserts `|mean − expected| ≤ 5·stderr + tiny` (5σ: false-failure odds below 1e-6).
fn assert_mc(what: &str, (mean, se): (f64, f64), expected: f64) {
    let tol = 5.0 * se + 1e-9 * expected.abs();
    assert!(
        (mean - expected).abs() <= tol,
        "{what}: Monte Carlo mean {mean} vs {expected} (5σ = {tol})"
    );
}

fn close(what: &str, got: f64, want: f64, rel: f64) {
    assert!(
        (got - want).abs() <= rel * want.abs().max(1e-300),
        "{what}: {got} vs {want}"
    );
}

macro_rules! twin_tests {
    ($m:ident, $tw:ident) => {
        mod $m {
            use super::*;
            use isect::$tw::bound::aabb::kdop;
            use isect::$tw::bound::measure::*;
            use isect::$tw::geom::{Aabb, ConvexPolyhedron, Kdop, Obb, Plane, Sphere};
            use isect::$tw::{Real, Vec3};

            const EPS: f64 = Real::EPSILON as f64;
            /// Relative tolerance of a computed measure (one rounding to the twin, plus the
            /// f64 clipping).
            const REL: f64 = if EPS > 1e-10 { 4e-7 } else { 1e-11 };

            fn v(p: [f64; 3]) -> Vec3 {
                Vec3::new(p[0] as Real, p[1] as Real, p[2] as Real)
            }
            fn a(p: Vec3) -> [f64; 3] {
                [p.x as f64, p.y as f64, p.z as f64]
            }
            fn bx(lo: [f64; 3], hi: [f64; 3]) -> Aabb {
                Aabb::new(v(lo), v(hi)).unwrap()
            }
            fn m3(m: &dyn Measure) -> [f64; 3] {
                [m.volume() as f64, m.area() as f64, m.mean_width() as f64]
            }
            fn check(what: &str, m: &dyn Measure, want: [f64; 3], rel: f64) {
                let got = m3(m);
                close(&format!("{what} volume"), got[0], want[0], rel);
                close(&format!("{what} area"), got[1], want[1], rel);
                close(&format!("{what} mean width"), got[2], want[2], rel);
            }
            fn cube_corners(lo: f64, hi: f64) -> Vec<[f64; 3]> {
                (0..8)
                    .map(|k| {
                        let c = |b: usize| if k & (1 << b) != 0 { hi } else { lo };
                        [c(0), c(1), c(2)]
                    })
                    .collect()
            }
            /// The half-spaces of a k-DOP as `(n, d)` with `n · x ≤ d`.
            fn kdop_halves<const N: usize>(k: &Kdop<N>) -> Vec<([f64; 3], f64)> {
                let mut h = Vec::new();
                for i in 0..N {
                    let n = a(Kdop::<N>::normal(i));
                    h.push((n, k.max[i] as f64));
                    h.push(([-n[0], -n[1], -n[2]], -(k.min[i] as f64)));
                }
                h
            }

            #[test]
            fn exact_values() {
                let unit = bx([0.0; 3], [1.0; 3]);
                check("unit cube", &unit, [1.0, 6.0, 1.5], REL);
                assert_eq!(aabb_extent_sum(&unit), 3.0);
                // The book's 1×2×3 box: extent sum 6, geometric mean width 3.
                let b123 = bx([0.0; 3], [1.0, 2.0, 3.0]);
                check("1x2x3 box", &b123, [6.0, 22.0, 3.0], REL);
                assert_eq!(aabb_extent_sum(&b123), 6.0);
                let o = Obb::from_aabb(&b123);
                check("1x2x3 obb", &o, [6.0, 22.0, 3.0], REL);
                assert_eq!(obb_extent_sum(&o), 6.0);
                let s = Sphere::new(v([1.0, 2.0, 3.0]), 2.0).unwrap();
                check("sphere", &s, [32.0 / 3.0 * PI, 16.0 * PI, 4.0], REL);
                // The sphere around a unit cube: 1.155 times as likely to meet a plane
                // (RTR4 §22.4), π/2 as likely to meet a ray.
                let around = Sphere::new(v([0.5; 3]), 0.75f64.sqrt() as Real).unwrap();
                let p = relative_hit_probability(&unit, &around);
                close("plane ratio", 1.0 / p.plane as f64, 3f64.sqrt() / 1.5, 1e-6);
                assert!((1.0 / p.plane as f64 - 1.155).abs() < 5e-4);
                close("ray ratio", 1.0 / p.ray as f64, PI / 2.0, 1e-6);
                close(
                    "point ratio",
                    1.0 / p.point as f64,
                    PI * 3f64.sqrt() / 2.0,
                    1e-6,
                );
                // A cube around a sphere: 6/π as likely to meet a ray.
                let inside = Sphere::new(v([0.5; 3]), 0.5).unwrap();
                let p = relative_hit_probability(&inside, &unit);
                close("cube/sphere ray", 1.0 / p.ray as f64, 6.0 / PI, 1e-6);
                close("cube/sphere plane", p.plane as f64, 1.0 / 1.5, 1e-6);
                // Degenerate outer: undefined ratios are NaN.
                let flat = bx([0.0; 3], [1.0, 1.0, 0.0]);
                let p = relative_hit_probability(&flat, &flat);
                assert!(p.point.is_nan() && p.ray == 1.0 && p.plane == 1.0);
                let point = bx([1.0; 3], [1.0; 3]);
                let p = relative_hit_probability(&point, &point);
                assert!(p.point.is_nan() && p.ray.is_nan() && p.plane.is_nan());
                // Flat and degenerate boxes; an inverted box (fields) is empty.
                check("flat box", &flat, [0.0, 2.0, 1.0], REL);
                let seg = bx([0.0; 3], [2.0, 0.0, 0.0]);
                check("segment box", &seg, [0.0, 0.0, 1.0], REL);
                let inv = Aabb {
                    min: v([1.0; 3]),
                    max: v([0.0; 3]),
                };
                assert_eq!(m3(&inv), [0.0; 3]);
                assert_eq!(aabb_extent_sum(&inv), 0.0);
            }

            #[test]
            fn kdops_of_a_cube_are_the_cube() {
                // The diagonal and edge slabs touch the cube only at corners and edges:
                // faces of zero area that must not add area or mean width.
                let pts: Vec<Vec3> = cube_corners(-1.0, 2.0).into_iter().map(v).collect();
                let want = [27.0, 54.0, 4.5];
                check("6-dop", &kdop::<3>(&pts).unwrap().kdop, want, REL);
                check("14-dop", &kdop::<7>(&pts).unwrap().kdop, want, REL);
                check("18-dop", &kdop::<9>(&pts).unwrap().kdop, want, REL);
                check("26-dop", &kdop::<13>(&pts).unwrap().kdop, want, REL);
                // The octahedron |x| + |y| + |z| ≤ 1 as the 14-DOP's diagonal slabs around
                // the six points ±e_k (the axis slabs are then redundant... but touch at the
                // tips). Volume 4/3, area 4√3, mean width 3√2·acos(1/3)/π.
                let mut oct = Vec::new();
                for k in 0..3 {
                    for s in [-1.0, 1.0] {
                        let mut p = [0.0; 3];
                        p[k] = s;
                        oct.push(v(p));
                    }
                }
                let ow = [
                    4.0 / 3.0,
                    4.0 * 3f64.sqrt(),
                    3.0 * 2f64.sqrt() * (1.0f64 / 3.0).acos() / PI,
                ];
                check("octahedron 14-dop", &kdop::<7>(&oct).unwrap().kdop, ow, REL);
                let planes: Vec<Plane> = (0..8)
                    .map(|k| {
                        let s = |b: usize| if k & (1 << b) != 0 { 1.0 } else { -1.0 };
                        Plane::new(v([s(0), s(1), s(2)]), -1.0).unwrap()
                    })
                    .collect();
                let poly = ConvexPolyhedron::from_planes(planes.clone()).unwrap();
                check("octahedron planes", &poly, ow, REL);
                let with_v = ConvexPolyhedron {
                    planes,
                    vertices: oct.clone(),
                    edges: vec![],
                };
                check("octahedron with corners", &with_v, ow, 8.0 * REL);
                // From an OBB (corners given, rotated axes).
                let (c, s) = (0.6f64, 0.8f64);
                let ob = Obb::new(
                    v([1.0, -2.0, 0.5]),
                    [v([c, s, 0.0]), v([-s, c, 0.0]), v([0.0, 0.0, 1.0])],
                    v([0.5, 1.0, 1.5]),
                )
                .unwrap();
                check(
                    "obb polyhedron",
                    &ConvexPolyhedron::from_obb(&ob),
                    [6.0, 22.0, 3.0],
                    1e-5,
                );
                check(
                    "obb polyhedron planes only",
                    &ConvexPolyhedron::from_planes(ConvexPolyhedron::from_obb(&ob).planes).unwrap(),
                    [6.0, 22.0, 3.0],
                    1e-5,
                );
            }

            #[test]
            fn flat_segment_point_and_empty_kdops() {
                // Flat (z = 0, like alligator.obj): a square with its corners cut.
                let sq: Vec<Vec3> = [
                    [0.0, 1.0, 0.0],
                    [1.0, 0.0, 0.0],
                    [2.0, 1.0, 0.0],
                    [1.0, 2.0, 0.0],
                ]
                .into_iter()
                .map(v)
                .collect();
                // The 18-DOP has the (1, ±1, 0) slabs: exactly the diamond, side √2.
                let k = kdop::<9>(&sq).unwrap().kdop;
                check("flat diamond", &k, [0.0, 4.0, 4.0 * 2f64.sqrt() / 4.0], REL);
                // The 6-DOP of it is the 2×2 square.
                check(
                    "flat square",
                    &kdop::<3>(&sq).unwrap().kdop,
                    [0.0, 8.0, 2.0],
                    REL,
                );
                // Collinear along a slab direction: a segment, mean width half its length.
                let seg: Vec<Vec3> = [[0.0, 0.0, 0.0], [2.0, 2.0, 0.0], [1.0, 1.0, 0.0]]
                    .into_iter()
                    .map(v)
                    .collect();
                check(
                    "segment 18-dop",
                    &kdop::<9>(&seg).unwrap().kdop,
                    [0.0, 0.0, 2f64.sqrt()],
                    REL,
                );
                check(
                    "segment 26-dop",
                    &kdop::<13>(&seg).unwrap().kdop,
                    [0.0, 0.0, 2f64.sqrt()],
                    REL,
                );
                // Collinear off the slab directions: the k-DOP is a flat polygon around it
                // (here x ∈ [0, 3], y ∈ [0, 4], 0 ≤ y − x ≤ 1: area 3 a side... less the
                // corners cut by x + y ≤ 7), so only check it is flat and contains the segment.
                let skew: Vec<Vec3> = [[0.0, 0.0, 0.0], [3.0, 4.0, 0.0]]
                    .into_iter()
                    .map(v)
                    .collect();
                let m = m3(&kdop::<13>(&skew).unwrap().kdop);
                assert!(
                    m[0] == 0.0 && m[1] > 0.0 && m[2] >= 2.5 * (1.0 - 1e-9),
                    "{m:?}"
                );
                let pt = [v([1.0, 2.0, 3.0])];
                check(
                    "point",
                    &kdop::<13>(&pt).unwrap().kdop,
                    [0.0, 0.0, 0.0],
                    REL,
                );
                let mut bad = kdop::<7>(&sq).unwrap().kdop;
                bad.min[4] = bad.max[4] + 1.0;
                assert_eq!(m3(&bad), [0.0; 3]);
                // An infeasible and an unbounded polyhedron.
                let p1 = Plane::new(v([1.0, 0.0, 0.0]), 1.0).unwrap();
                let p2 = Plane::new(v([-1.0, 0.0, 0.0]), 1.0).unwrap();
                assert_eq!(
                    m3(&ConvexPolyhedron::from_planes(vec![p1, p2]).unwrap()),
                    [0.0; 3]
                );
                let m = m3(&ConvexPolyhedron::from_planes(vec![p1]).unwrap());
                assert!(m.iter().all(|x| x.is_infinite()), "{m:?}");
            }

            #[test]
            fn cauchy_and_mean_width_by_monte_carlo() {
                let mut rng = rand_pcg::Pcg64::seed_from_u64(7);
                let n = 20000;
                // A box.
                let corners = vec![
                    [0.0, 0.0, 0.0],
                    [1.0, 0.0, 0.0],
                    [0.0, 2.0, 0.0],
                    [1.0, 2.0, 0.0],
                    [0.0, 0.0, 3.0],
                    [1.0, 0.0, 3.0],
                    [0.0, 2.0, 3.0],
                    [1.0, 2.0, 3.0],
                ];
                let b = bx([0.0; 3], [1.0, 2.0, 3.0]);
                let (pa, pw) = monte_carlo(&corners, n, 1);
                assert_mc("box area/4", pa, b.area() as f64 / 4.0);
                assert_mc("box mean width", pw, b.mean_width() as f64);
                // A sphere: every projection is a disc of area πr² = S/4, width 2r.
                let s = Sphere::new(v([0.0; 3]), 1.5).unwrap();
                close("sphere S/4", s.area() as f64 / 4.0, PI * 2.25, 1e-6);
                close("sphere width", s.mean_width() as f64, 3.0, 1e-6);
                // k-DOPs of random point sets; their corners by plane triples (reference).
                for trial in 0..4 {
                    let pts: Vec<Vec3> = (0..30)
                        .map(|_| {
                            v([
                                rng.gen_range(-1.0..1.0),
                                rng.gen_range(-2.0..2.0),
                                rng.gen_range(-0.5..0.5),
                            ])
                        })
                        .collect();
                    let k26 = kdop::<13>(&pts).unwrap().kdop;
                    let k14 = kdop::<7>(&pts).unwrap().kdop;
                    for (name, halves, m) in [
                        ("26-dop", kdop_halves(&k26), m3(&k26)),
                        ("14-dop", kdop_halves(&k14), m3(&k14)),
                    ] {
                        let halves: Vec<([f64; 3], f64)> = halves;
                        let verts = ref_bound::halfspace_corners(&halves, 1e-9);
                        let (pa, pw) = monte_carlo(&verts, n, 10 + trial);
                        assert_mc(&format!("{name} area/4"), pa, m[1] / 4.0);
                        assert_mc(&format!("{name} mean width"), pw, m[2]);
                    }
                }
                // Random convex polyhedra: planes tangent to the unit sphere at random points.
                for trial in 0..4 {
                    let dirs: Vec<[f64; 3]> =
                        (0..(8 + 6 * trial)).map(|_| direction(&mut rng)).collect();
                    let planes: Vec<Plane> = dirs
                        .iter()
                        .map(|&d| Plane::new(v(d), -1.0).unwrap())
                        .collect();
                    let halves: Vec<([f64; 3], f64)> = planes
                        .iter()
                        .map(|p| (a(p.normal), -(p.d as f64)))
                        .collect();
                    let verts = ref_bound::halfspace_corners(&halves, 1e-9);
                    let lim = verts
                        .iter()
                        .map(|p| p.iter().map(|x| x.abs()).fold(0.0, f64::max))
                        .fold(0.0, f64::max);
                    let poly = ConvexPolyhedron::from_planes(planes.clone()).unwrap();
                    let m = m3(&poly);
                    if lim > 1e6 || verts.len() < 4 {
                        continue; // unbounded draw
                    }
                    let (pa, pw) = monte_carlo(&verts, n, 100 + trial as u64);
                    assert_mc("polyhedron area/4", pa, m[1] / 4.0);
                    assert_mc("polyhedron mean width", pw, m[2]);
                    // The corners path agrees with the clipping path.
                    let with_v = ConvexPolyhedron {
                        planes,
                        vertices: verts.iter().map(|&p| v(p)).collect(),
                        edges: vec![],
                    };
                    let mv = m3(&with_v);
                    let rel = if EPS > 1e-10 { 1e-4 } else { 1e-8 };
                    for k in 0..3 {
                        close("corners vs clipping", mv[k], m[k], rel);
                    }
                }
            }
        }
    };
}

twin_tests!(t32, f32);
twin_tests!(t64, f64);
