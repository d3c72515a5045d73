//! `isect demo`: every query family of the library on a procedurally generated scene.
//!
//! The scene is generated here (no files needed): random rays aimed into a cube of shapes,
//! spheres, boxes, OBBs, k-DOPs, triangles, a star polygon, planes and a camera frustum that
//! sees part of the scene; one case in eight is snapped to a coarse grid, so touching and
//! grazing configurations are common. For each method it prints how many
//! pairs met, how many answers differ from the exact method of the family (conservative
//! methods may only say "hit" where exact says "miss", and only within their bound), and the
//! time per test (single thread).

use isect::f32::geom::*;
use isect::f32::query::*;
use isect::f32::{Mat4, Real, Vec3};
use isect::Classification;
use std::hint::black_box;
use std::time::Instant;

/// Demo options.
pub struct Options {
    n: usize,
    seed: u64,
}

impl Options {
    /// Parses `--n N` and `--seed S`.
    pub fn parse(args: &[String]) -> Result<Self, String> {
        let mut o = Options { n: 20_000, seed: 1 };
        let mut it = args.iter();
        while let Some(a) = it.next() {
            let mut value = |name: &str| -> Result<u64, String> {
                it.next()
                    .ok_or(format!("{name} needs a value"))?
                    .parse::<u64>()
                    .map_err(|e| format!("{name}: {e}"))
            };
            match a.as_str() {
                "--n" => o.n = value("--n")?.clamp(1, 10_000_000) as usize,
                "--seed" => o.seed = value("--seed")?,
                other => return Err(format!("demo: unknown option `{other}`")),
            }
        }
        Ok(o)
    }
}

/// A small deterministic generator (PCG-XSH-RR), so the scene is the same everywhere.
struct Pcg(u64);

impl Pcg {
    fn next(&mut self) -> u32 {
        let x = self.0;
        self.0 = x
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        let xorshifted = (((x >> 18) ^ x) >> 27) as u32;
        xorshifted.rotate_right((x >> 59) as u32)
    }
    fn unit(&mut self) -> Real {
        (self.next() >> 8) as Real / (1u32 << 24) as Real
    }
    fn range(&mut self, lo: Real, hi: Real) -> Real {
        lo + (hi - lo) * self.unit()
    }
    fn vec(&mut self, lo: Real, hi: Real) -> Vec3 {
        Vec3::new(self.range(lo, hi), self.range(lo, hi), self.range(lo, hi))
    }
    /// A coordinate on a coarse grid (touching cases become common).
    fn grid(&mut self) -> Real {
        (self.next() % 9) as Real * 0.5 - 2.0
    }
    fn grid_vec(&mut self) -> Vec3 {
        Vec3::new(self.grid(), self.grid(), self.grid())
    }
    fn rotation(&mut self) -> [Vec3; 3] {
        let q = glam::Quat::from_xyzw(
            self.range(-1.0, 1.0),
            self.range(-1.0, 1.0),
            self.range(-1.0, 1.0),
            self.range(-1.0, 1.0),
        )
        .normalize();
        let m = glam::Mat3::from_quat(q);
        [
            Vec3::from(m.x_axis),
            Vec3::from(m.y_axis),
            Vec3::from(m.z_axis),
        ]
    }
}

struct Scene {
    rays: Vec<Ray>,
    spheres: Vec<Sphere>,
    boxes: Vec<Aabb>,
    obbs: Vec<Obb>,
    kdops: Vec<Kdop14>,
    tris: Vec<Triangle>,
    tris_b: Vec<Triangle>,
    planes: Vec<Plane>,
    star: Polygon,
    frustum: Frustum,
}

impl Scene {
    fn generate(n: usize, seed: u64) -> Result<Scene, String> {
        let mut g = Pcg(seed.wrapping_mul(0x9E3779B97F4A7C15) | 1);
        let mut rays = Vec::with_capacity(n);
        let mut spheres = Vec::with_capacity(n);
        let mut boxes = Vec::with_capacity(n);
        let mut obbs = Vec::with_capacity(n);
        let mut kdops = Vec::with_capacity(n);
        let mut tris = Vec::with_capacity(n);
        let mut tris_b = Vec::with_capacity(n);
        let mut planes = Vec::with_capacity(n);
        for i in 0..n {
            // Every 8th case lives on a coarse grid, where touching is frequent.
            let on_grid = i % 8 == 0;
            let origin = if on_grid {
                g.grid_vec() * 2.0
            } else {
                g.vec(-3.0, 3.0)
            };
            let target = if on_grid {
                g.grid_vec() * 0.5
            } else {
                g.vec(-1.0, 1.0)
            };
            let dir = target - origin;
            rays.push(
                Ray::new(origin, if dir == Vec3::ZERO { Vec3::X } else { dir })
                    .unwrap_or_else(|_| Ray::new_unchecked(origin, Vec3::X, 0.0, Real::INFINITY)),
            );
            let c = if on_grid {
                g.grid_vec() * 0.5
            } else {
                g.vec(-1.0, 1.0)
            };
            let r = if on_grid { 0.5 } else { g.range(0.1, 0.8) };
            spheres.push(Sphere {
                center: c,
                radius: r,
            });
            let lo = if on_grid {
                g.grid_vec() * 0.5
            } else {
                g.vec(-1.0, 1.0)
            };
            let size = if on_grid {
                Vec3::splat(0.5)
            } else {
                g.vec(0.1, 1.0)
            };
            boxes.push(Aabb {
                min: lo,
                max: lo + size,
            });
            obbs.push(Obb {
                center: g.vec(-1.5, 1.5),
                axes: g.rotation(),
                half: g.vec(0.1, 0.7),
            });
            let pts: Vec<Vec3> = (0..4).map(|_| c + g.vec(-0.5, 0.5)).collect();
            kdops.push(Kdop14::from_points(&pts).unwrap_or(Kdop14 {
                min: [0.0; 7],
                max: [0.0; 7],
            }));
            let base = if on_grid {
                g.grid_vec() * 0.5
            } else {
                g.vec(-1.0, 1.0)
            };
            tris.push(Triangle {
                v0: base,
                v1: base + g.vec(-1.0, 1.0),
                v2: base + g.vec(-1.0, 1.0),
            });
            let base = g.vec(-1.0, 1.0);
            tris_b.push(Triangle {
                v0: base,
                v1: base + g.vec(-1.0, 1.0),
                v2: base + g.vec(-1.0, 1.0),
            });
            let normal = g.vec(-1.0, 1.0);
            planes.push(
                Plane::new(
                    if normal == Vec3::ZERO {
                        Vec3::Z
                    } else {
                        normal
                    },
                    g.range(-1.5, 1.5),
                )
                .unwrap_or(Plane {
                    normal: Vec3::Z,
                    d: 0.0,
                }),
            );
        }
        let star: Vec<Vec3> = (0..10)
            .map(|k| {
                let a = k as Real * std::f32::consts::PI / 5.0;
                let r = if k % 2 == 0 { 1.5 } else { 0.6 };
                Vec3::new(r * a.cos(), r * a.sin(), 0.25)
            })
            .collect();
        let star = Polygon::new(star).map_err(|e| format!("demo star polygon: {e}"))?;
        let view = Mat4::look_at_rh(
            glam::Vec3::new(0.0, 0.5, 4.0),
            glam::Vec3::ZERO,
            glam::Vec3::Y,
        );
        let proj = Mat4::perspective_rh(0.3, 1.5, 0.5, 20.0);
        let frustum = Frustum::from_view_projection(proj * view, DepthRange::ZeroToOne)
            .map_err(|e| format!("demo camera: {e}"))?;
        Ok(Scene {
            rays,
            spheres,
            boxes,
            obbs,
            kdops,
            tris,
            tris_b,
            planes,
            star,
            frustum,
        })
    }
}

struct Row {
    family: &'static str,
    method: &'static str,
    tests: usize,
    hits: usize,
    differ: Option<usize>,
    ns: f64,
}

fn time<T>(tests: usize, mut f: impl FnMut() -> T) -> (T, f64) {
    let mut out = f();
    let mut best = f64::INFINITY;
    for _ in 0..3 {
        let t0 = Instant::now();
        out = black_box(f());
        best = best.min(t0.elapsed().as_nanos() as f64);
    }
    (out, best / tests.max(1) as f64)
}

/// Runs a boolean method over `n` cases, compares with the exact answers.
fn decide(
    rows: &mut Vec<Row>,
    family: &'static str,
    method: &'static str,
    n: usize,
    exact: Option<&[bool]>,
    f: impl Fn(usize) -> bool,
) -> Vec<bool> {
    let (answers, ns) = time(n, || (0..n).map(&f).collect::<Vec<bool>>());
    let hits = answers.iter().filter(|&&h| h).count();
    let differ = exact.map(|e| e.iter().zip(&answers).filter(|(a, b)| a != b).count());
    rows.push(Row {
        family,
        method,
        tests: n,
        hits,
        differ,
        ns,
    });
    answers
}

fn class_rows(
    rows: &mut Vec<Row>,
    family: &'static str,
    method: &'static str,
    n: usize,
    exact: Option<&[Classification]>,
    f: impl Fn(usize) -> Classification,
) -> Vec<Classification> {
    let (answers, ns) = time(n, || (0..n).map(&f).collect::<Vec<Classification>>());
    let hits = answers
        .iter()
        .filter(|&&c| c != Classification::Outside)
        .count();
    let differ = exact.map(|e| e.iter().zip(&answers).filter(|(a, b)| a != b).count());
    rows.push(Row {
        family,
        method,
        tests: n,
        hits,
        differ,
        ns,
    });
    answers
}

/// Runs the demo and prints the table.
pub fn run(o: &Options) -> Result<(), String> {
    let s = Scene::generate(o.n, o.seed)?;
    let n = o.n;
    let mut rows = Vec::new();
    let r = &mut rows;

    // Ray / sphere (§22.6)
    let ex = decide(r, "ray/sphere", "intersects_exact", n, None, |i| {
        ray_sphere::intersects_exact(&s.rays[i], &s.spheres[i])
    });
    decide(r, "ray/sphere", "algebraic", n, Some(&ex), |i| {
        ray_sphere::algebraic(&s.rays[i], &s.spheres[i]).is_some()
    });
    decide(r, "ray/sphere", "geometric", n, Some(&ex), |i| {
        ray_sphere::geometric(&s.rays[i], &s.spheres[i]).is_some()
    });

    // Ray / box (§22.7)
    let ex = decide(r, "ray/AABB", "slabs_exact", n, None, |i| {
        ray_box::slabs_exact(&s.rays[i], &s.boxes[i])
    });
    decide(r, "ray/AABB", "slabs", n, Some(&ex), |i| {
        ray_box::slabs(&s.rays[i], &s.boxes[i]).is_some()
    });
    let slope_rays: Vec<ray_box::SlopeRay> = s.rays.iter().map(ray_box::SlopeRay::new).collect();
    decide(r, "ray/AABB", "slope", n, Some(&ex), |i| {
        ray_box::slope(&slope_rays[i], &s.boxes[i])
    });
    decide(r, "ray/OBB", "slabs_obb", n, None, |i| {
        ray_box::slabs_obb(&s.rays[i], &s.obbs[i]).is_some()
    });
    decide(r, "ray/14-DOP", "kdop", n, None, |i| {
        ray_box::kdop(&s.rays[i], &s.kdops[i]).is_some()
    });

    // Ray / triangle (§22.8)
    let ex = decide(r, "ray/triangle", "watertight (exact)", n, None, |i| {
        ray_triangle::watertight(&s.rays[i], &s.tris[i]).is_some()
    });
    decide(r, "ray/triangle", "moller_trumbore", n, Some(&ex), |i| {
        ray_triangle::moller_trumbore(&s.rays[i], &s.tris[i]).is_some()
    });
    decide(r, "ray/triangle", "moller_trumbore_culling", n, None, |i| {
        ray_triangle::moller_trumbore_culling(&s.rays[i], &s.tris[i]).is_some()
    });
    let pre: Vec<ray_triangle::PrecomputedTriangle> = s
        .tris
        .iter()
        .map(ray_triangle::PrecomputedTriangle::new)
        .collect();
    decide(r, "ray/triangle", "with_normal", n, Some(&ex), |i| {
        ray_triangle::with_normal(&s.rays[i], &pre[i]).is_some()
    });

    // Ray / polygon (§22.9): every ray against one star polygon.
    let ex = decide(r, "ray/polygon (star)", "winding_number", n, None, |i| {
        ray_polygon::winding_number(&s.rays[i], &s.star).is_some()
    });
    decide(r, "ray/polygon (star)", "crossings", n, Some(&ex), |i| {
        ray_polygon::crossings(&s.rays[i], &s.star).is_some()
    });

    // Plane / box (§22.10)
    let ex = class_rows(r, "plane/AABB", "plane_aabb_exact", n, None, |i| {
        plane_box::plane_aabb_exact(&s.planes[i], &s.boxes[i])
    });
    class_rows(r, "plane/AABB", "plane_aabb", n, Some(&ex), |i| {
        plane_box::plane_aabb(&s.planes[i], &s.boxes[i])
    });
    class_rows(r, "plane/OBB", "plane_obb", n, None, |i| {
        plane_box::plane_obb(&s.planes[i], &s.obbs[i])
    });
    class_rows(r, "plane/sphere", "plane_sphere", n, None, |i| {
        plane_box::plane_sphere(&s.planes[i], &s.spheres[i])
    });

    // Triangle / triangle (§22.11), triangle / box (§22.12)
    decide(
        r,
        "triangle/triangle",
        "guigue_devillers (exact)",
        n,
        None,
        |i| triangle_triangle::guigue_devillers(&s.tris[i], &s.tris_b[i]),
    );
    let ex = decide(r, "triangle/AABB", "sat_exact", n, None, |i| {
        triangle_box::sat_exact(&s.tris[i], &s.boxes[i])
    });
    decide(r, "triangle/AABB", "sat", n, Some(&ex), |i| {
        triangle_box::sat(&s.tris[i], &s.boxes[i])
    });

    // BV / BV (§22.13)
    let ex = decide(r, "sphere/sphere", "overlap_exact", n, None, |i| {
        sphere_sphere::overlap_exact(&s.spheres[i], &s.spheres[(i + 1) % n])
    });
    decide(r, "sphere/sphere", "overlap", n, Some(&ex), |i| {
        sphere_sphere::overlap(&s.spheres[i], &s.spheres[(i + 1) % n])
    });
    let ex = decide(r, "sphere/AABB", "sphere_aabb_exact", n, None, |i| {
        sphere_box::sphere_aabb_exact(&s.spheres[i], &s.boxes[i])
    });
    decide(r, "sphere/AABB", "arvo", n, Some(&ex), |i| {
        sphere_box::arvo(&s.spheres[i], &s.boxes[i])
    });
    decide(r, "sphere/AABB", "quick_reject", n, Some(&ex), |i| {
        sphere_box::quick_reject(&s.spheres[i], &s.boxes[i])
    });
    decide(r, "sphere/AABB", "branchless", n, Some(&ex), |i| {
        sphere_box::branchless(&s.spheres[i], &s.boxes[i])
    });
    decide(r, "sphere/OBB", "sphere_obb", n, None, |i| {
        sphere_box::sphere_obb(&s.spheres[i], &s.obbs[i])
    });
    decide(r, "AABB/AABB", "overlap (exact)", n, None, |i| {
        aabb_aabb::overlap(&s.boxes[i], &s.boxes[(i + 1) % n])
    });
    decide(r, "14-DOP/14-DOP", "overlap (exact)", n, None, |i| {
        kdop_kdop::overlap(&s.kdops[i], &s.kdops[(i + 1) % n])
    });
    let ex = decide(r, "OBB/OBB", "sat_exact", n, None, |i| {
        obb_obb::sat_exact(&s.obbs[i], &s.obbs[(i + 1) % n])
    });
    decide(r, "OBB/OBB", "sat (15 axes)", n, Some(&ex), |i| {
        obb_obb::sat(&s.obbs[i], &s.obbs[(i + 1) % n])
    });

    // Frustum / BV
    let ex = class_rows(r, "frustum/AABB", "frustum_aabb_exact", n, None, |i| {
        frustum::frustum_aabb_exact(&s.frustum, &s.boxes[i])
    });
    class_rows(
        r,
        "frustum/AABB",
        "frustum_aabb (planes)",
        n,
        Some(&ex),
        |i| frustum::frustum_aabb(&s.frustum, &s.boxes[i]),
    );
    let ex = class_rows(r, "frustum/sphere", "frustum_sphere_exact", n, None, |i| {
        frustum::frustum_sphere_exact(&s.frustum, &s.spheres[i])
    });
    class_rows(
        r,
        "frustum/sphere",
        "frustum_sphere (planes)",
        n,
        Some(&ex),
        |i| frustum::frustum_sphere(&s.frustum, &s.spheres[i]),
    );
    class_rows(r, "frustum/OBB", "frustum_obb (planes)", n, None, |i| {
        frustum::frustum_obb(&s.frustum, &s.obbs[i])
    });

    let mut out = String::new();
    outln!(
        out,
        "isect demo: {n} generated cases per family (seed {}), f32, one thread",
        o.seed
    );
    outln!(
        out,
        "{:<20} {:<26} {:>8} {:>8} {:>12} {:>9}",
        "family",
        "method",
        "tests",
        "met",
        "vs exact",
        "ns/test"
    );
    outln!(out, "{}", "-".repeat(88));
    let mut last = "";
    for row in &rows {
        let fam = if row.family == last { "" } else { row.family };
        last = row.family;
        let differ = match row.differ {
            None => "-".to_string(),
            Some(0) => "same".to_string(),
            Some(k) => format!("{k} differ"),
        };
        outln!(
            out,
            "{:<20} {:<26} {:>8} {:>8} {:>12} {:>9.2}",
            fam,
            row.method,
            row.tests,
            row.hits,
            differ,
            row.ns
        );
    }
    outln!(
        out,
        "\n'met' counts hits, overlaps, or classifications other than Outside; 'vs exact' compares"
    );
    outln!(
        out,
        "with the family's exact method (conservative methods may differ only by saying 'met')."
    );
    crate::emit(&mut out)?;
    Ok(())
}
