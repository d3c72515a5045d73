//! Bounding spheres on the shared meshes (RTR4 §22.3.2): for each mesh (its referenced
//! vertices, as supplied and under 16 fixed random rotations) and each method, the CPU time
//! per vertex (process CPU time, single thread, `f32`) and the radius ratio to the exact
//! (Welzl) sphere of the same point set, mean and max over the 17 point sets.
//!
//! Rows: `TABLE bound_sphere <method> <mesh> <ns/vertex> ns/vertex ratio mean <m> max <x>`,
//! and per method an `ALL` row (vertex-weighted time; mean and max ratio over every set).
//! `ISECT_MESHES` overrides the folder; `ISECT_BENCH_MS` the CPU budget per (method, mesh);
//! `ISECT_BENCH_MESH` keeps the meshes whose name contains it; `ISECT_BENCH_METHODS` (comma
//! separated, e.g. `welzl_f64,fast_f64`) keeps those rows.

#[path = "common_mesh.rs"]
mod common_mesh;
#[path = "../tests/support/mesh_files.rs"]
mod mesh_files;

use isect::f32::bound::sphere::{bounding_sphere, SphereMethod};
use isect::f32::Vec3;
use rand::{Rng, SeedableRng};
use std::hint::black_box;

fn rotations(n: usize) -> Vec<[[f64; 3]; 3]> {
    let mut rng = rand_pcg::Pcg64::seed_from_u64(0x0b0d_5fe7e);
    (0..n)
        .map(|_| {
            // Uniform random unit quaternion (Shoemake).
            let (u1, u2, u3): (f64, f64, f64) = (rng.gen(), rng.gen(), rng.gen());
            let tau = std::f64::consts::TAU;
            let (a, b) = ((1.0 - u1).sqrt(), u1.sqrt());
            common_mesh::quat_matrix([
                a * (tau * u2).sin(),
                a * (tau * u2).cos(),
                b * (tau * u3).sin(),
                b * (tau * u3).cos(),
            ])
        })
        .collect()
}

fn rotate(points: &[[f32; 3]], m: &[[f64; 3]; 3]) -> Vec<Vec3> {
    points
        .iter()
        .map(|p| {
            let q = [p[0] as f64, p[1] as f64, p[2] as f64];
            let r = |i: usize| (m[i][0] * q[0] + m[i][1] * q[1] + m[i][2] * q[2]) as f32;
            Vec3::new(r(0), r(1), r(2))
        })
        .collect()
}

fn main() {
    let Some(dir) = mesh_files::mesh_dir("bench bound_sphere") else {
        return;
    };
    let budget_ms: u64 = std::env::var("ISECT_BENCH_MS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(60);
    let only: Option<String> = std::env::var("ISECT_BENCH_MESH").ok();
    let methods: Option<Vec<String>> = std::env::var("ISECT_BENCH_METHODS")
        .ok()
        .map(|s| s.split(',').map(str::to_string).collect());
    let wanted = |name: &str| methods.as_ref().is_none_or(|m| m.iter().any(|x| x == name));
    let rots = rotations(16);
    let meshes = mesh_files::load_all(&dir);
    // Per method: (total ns, total vertices, sum of ratios, count, max ratio).
    let mut all: Vec<(f64, f64, f64, usize, f64)> = vec![(0.0, 0.0, 0.0, 0, 0.0); 10];
    for mesh in &meshes {
        if only.as_deref().is_some_and(|o| !mesh.name.contains(o)) {
            continue;
        }
        let pts = mesh.referenced();
        if pts.is_empty() {
            continue;
        }
        let mut sets: Vec<Vec<Vec3>> = vec![pts.iter().map(|p| Vec3::from(*p)).collect()];
        sets.extend(rots.iter().map(|m| rotate(&pts, m)));
        let exact: Vec<f64> = sets
            .iter()
            .map(|s| bounding_sphere(s, SphereMethod::Welzl).unwrap().radius as f64)
            .collect();
        let name = mesh.name.rsplit_once('.').map_or(&*mesh.name, |x| x.0);
        for (mi, &method) in SphereMethod::ALL.iter().enumerate() {
            if !wanted(method.name()) {
                continue;
            }
            let ratios: Vec<f64> = sets
                .iter()
                .zip(&exact)
                .map(|(s, &e)| bounding_sphere(s, method).unwrap().radius as f64 / e)
                .collect();
            let mean = ratios.iter().sum::<f64>() / ratios.len() as f64;
            let max = ratios.iter().cloned().fold(0.0, f64::max);
            // Time: the 17 sets per repetition, for about `budget_ms` of CPU time.
            let verts = (pts.len() * sets.len()) as f64;
            let start = cpu_time::ProcessTime::now();
            let mut reps = 0u64;
            while start.elapsed().as_millis() < budget_ms as u128 || reps == 0 {
                for s in &sets {
                    black_box(bounding_sphere(black_box(s), method).ok());
                }
                reps += 1;
            }
            let ns = start.elapsed().as_nanos() as f64 / (reps as f64 * verts);
            println!(
                "TABLE bound_sphere {:<9} {:<14} {:>7.2} ns/vertex  ratio mean {:.5} max {:.5}  ({} vertices)",
                method.name(),
                name,
                ns,
                mean,
                max,
                pts.len()
            );
            let a = &mut all[mi];
            a.0 += ns * pts.len() as f64;
            a.1 += pts.len() as f64;
            a.2 += ratios.iter().sum::<f64>();
            a.3 += ratios.len();
            a.4 = a.4.max(max);
        }
        // The f64 twin for the main methods (ratio to the f64 Welzl sphere).
        use isect::f64::bound::sphere as s64;
        let sets64: Vec<Vec<glam::DVec3>> = sets
            .iter()
            .map(|s| {
                s.iter()
                    .map(|p| glam::DVec3::new(p.x as f64, p.y as f64, p.z as f64))
                    .collect()
            })
            .collect();
        let exact64: Vec<f64> = sets64
            .iter()
            .map(|s| s64::welzl(s).unwrap().radius)
            .collect();
        for (k, (label, f)) in [
            ("welzl_f64", s64::welzl as fn(&[glam::DVec3]) -> _),
            ("fast_f64", s64::fast),
        ]
        .into_iter()
        .enumerate()
        {
            if !wanted(label) {
                continue;
            }
            let ratios: Vec<f64> = sets64
                .iter()
                .zip(&exact64)
                .map(|(s, &e)| f(s).unwrap().radius / e)
                .collect();
            let mean = ratios.iter().sum::<f64>() / ratios.len() as f64;
            let max = ratios.iter().cloned().fold(0.0, f64::max);
            let verts = (pts.len() * sets64.len()) as f64;
            let start = cpu_time::ProcessTime::now();
            let mut reps = 0u64;
            while start.elapsed().as_millis() < budget_ms as u128 || reps == 0 {
                for s in &sets64 {
                    black_box(f(black_box(s)).ok());
                }
                reps += 1;
            }
            let ns = start.elapsed().as_nanos() as f64 / (reps as f64 * verts);
            println!(
                "TABLE bound_sphere {:<9} {:<14} {:>7.2} ns/vertex  ratio mean {:.5} max {:.5}  ({} vertices)",
                label,
                name,
                ns,
                mean,
                max,
                pts.len()
            );
            let a = &mut all[8 + k];
            a.0 += ns * pts.len() as f64;
            a.1 += pts.len() as f64;
            a.2 += ratios.iter().sum::<f64>();
            a.3 += ratios.len();
            a.4 = a.4.max(max);
        }
    }
    for (mi, name) in SphereMethod::ALL
        .iter()
        .map(|m| m.name().to_string())
        .chain(["welzl_f64".to_string(), "fast_f64".to_string()])
        .enumerate()
    {
        let Some(&a) = all.get(mi) else { continue };
        if a.3 == 0 {
            continue;
        }
        println!(
            "TABLE bound_sphere {:<9} {:<14} {:>7.2} ns/vertex  ratio mean {:.5} max {:.5}  (all meshes, vertex-weighted time)",
            name,
            "ALL",
            a.0 / a.1,
            a.2 / a.3 as f64,
            a.4
        );
    }
    // Fixed costs: small random sets (f64, the Python layer's twin), ns per call.
    let mut rng = rand_pcg::Pcg64::seed_from_u64(8);
    for n in [8usize, 64] {
        let set: Vec<glam::DVec3> = (0..n)
            .map(|_| glam::DVec3::new(rng.gen(), rng.gen(), rng.gen()))
            .collect();
        for method in isect::f64::bound::sphere::SphereMethod::ALL {
            if !wanted(&format!("{}_f64", method.name())) && !wanted("small") {
                continue;
            }
            let start = cpu_time::ProcessTime::now();
            let mut reps = 0u64;
            while start.elapsed().as_millis() < budget_ms as u128 || reps == 0 {
                for _ in 0..100 {
                    black_box(
                        isect::f64::bound::sphere::bounding_sphere(black_box(&set), method).ok(),
                    );
                }
                reps += 100;
            }
            println!(
                "TABLE bound_sphere_small {:<9} n={:<3} {:>8.1} ns/call (f64)",
                method.name(),
                n,
                start.elapsed().as_nanos() as f64 / reps as f64
            );
        }
    }
}
