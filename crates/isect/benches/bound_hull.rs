//! Quickhull on the shared meshes' referenced vertices (RTR4 §22.3.3), in process CPU time,
//! single thread. Prints `TABLE bound_hull quickhull <mesh> <ms> ms <ns> ns/vertex` for the
//! `f32` twin and `quickhull_f64` rows for the `f64` twin (`HULL_BENCH=name,name` runs only
//! the rows whose label is listed). Compare with Qhull by
//! `bench/hull_vs_qhull.py` (scipy.spatial.ConvexHull) on the same machine.

#[path = "common_mesh.rs"]
mod common_mesh;

use std::hint::black_box;
use std::time::Duration;

const MESHES: [(&str, &str); 16] = [
    ("suzanne", "suzanne.obj"),
    ("woody", "woody.obj"),
    ("beetle", "beetle.obj"),
    ("cow", "cow.obj"),
    ("spot", "spot.obj"),
    ("homer", "homer.obj"),
    ("rocker-arm", "rocker-arm.obj"),
    ("fandisk", "fandisk.obj"),
    ("cheburashka", "cheburashka.obj"),
    ("beast", "beast.obj"),
    ("bunny", "stanford-bunny.obj"),
    ("horse", "horse.ply"),
    ("nefertiti", "nefertiti.obj"),
    ("ogre", "ogre.obj"),
    ("igea", "igea.ply"),
    ("teapot", "teapot.obj"),
];

/// Runs `f` for about `budget` of CPU time and returns CPU ms per run: the least mean over
/// batches of about a tenth of the budget each (at least 3 runs per batch), so that time taken
/// by other processes on a shared machine inflates fewer rows.
///
/// With `HULL_RUNS=n`, exactly `n` runs instead (for `perf stat` counts per call).
fn time_ms<T>(budget: Duration, mut f: impl FnMut() -> T) -> f64 {
    black_box(f());
    if let Some(n) = std::env::var("HULL_RUNS")
        .ok()
        .and_then(|v| v.parse::<u32>().ok())
    {
        let t = cpu_time::ProcessTime::now();
        for _ in 0..n {
            black_box(f());
        }
        return t.elapsed().as_secs_f64() * 1e3 / n.max(1) as f64;
    }
    let start = cpu_time::ProcessTime::now();
    let mut best = f64::INFINITY;
    while start.elapsed() < budget || best == f64::INFINITY {
        let t = cpu_time::ProcessTime::now();
        let mut runs = 0u32;
        while runs < 3 || t.elapsed() < budget / 10 {
            black_box(f());
            runs += 1;
        }
        best = best.min(t.elapsed().as_secs_f64() * 1e3 / runs as f64);
    }
    best
}

/// Synthetic worst cases for the exact fallback: a cube's surface on a 100×100 grid per face
/// (every point exactly on a hull plane) and points on a sphere (every point a vertex).
fn synthetic(budget: Duration) {
    let g = 100;
    let mut cube = Vec::new();
    for i in 0..=g {
        for j in 0..=g {
            let (a, b) = (i as f32 / g as f32, j as f32 / g as f32);
            for p in [
                [0.0, a, b],
                [1.0, a, b],
                [a, 0.0, b],
                [a, 1.0, b],
                [a, b, 0.0],
                [a, b, 1.0],
            ] {
                cube.push(isect::f32::Vec3::new(p[0], p[1], p[2]));
            }
        }
    }
    let mut s = 1u64;
    let mut r = || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((s >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    };
    let mut sphere = Vec::new();
    while sphere.len() < 20_000 {
        let v = [r(), r(), r()];
        let l = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        if l > 0.1 && l <= 1.0 {
            sphere.push(isect::f32::Vec3::new(
                (v[0] / l) as f32,
                (v[1] / l) as f32,
                (v[2] / l) as f32,
            ));
        }
    }
    for (label, p) in [("cube-grid", cube), ("sphere20k", sphere)] {
        if !wanted(label) {
            continue;
        }
        let h = isect::f32::bound::hull::quickhull(&p).map(|h| h.vertices.len());
        println!("# {label}: {} points, hull vertices {h:?}", p.len());
        let ms = time_ms(budget, || isect::f32::bound::hull::quickhull(black_box(&p)));
        println!(
            "TABLE bound_hull quickhull {label:<11} {ms:>9.3} ms {:>8.1} ns/vertex",
            ms * 1e6 / p.len() as f64
        );
        let p64: Vec<isect::f64::Vec3> = p
            .iter()
            .map(|v| isect::f64::Vec3::new(v.x as f64, v.y as f64, v.z as f64))
            .collect();
        let ms = time_ms(budget, || {
            isect::f64::bound::hull::quickhull(black_box(&p64))
        });
        println!(
            "TABLE bound_hull quickhull_f64 {label:<11} {ms:>9.3} ms {:>8.1} ns/vertex",
            ms * 1e6 / p.len() as f64
        );
    }
}

/// Whether the row `label` runs (all unless `HULL_BENCH` lists others).
fn wanted(label: &str) -> bool {
    match std::env::var("HULL_BENCH") {
        Ok(v) => v.split(',').any(|x| x.trim() == label),
        Err(_) => true,
    }
}

fn main() {
    // `HULL_BUDGET_MS` sets the CPU time per row (default 1500 ms).
    let ms = std::env::var("HULL_BUDGET_MS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(1500);
    let budget = Duration::from_millis(ms);
    synthetic(budget);
    if common_mesh::mesh_dir().is_none() {
        return;
    }
    for (label, file) in MESHES {
        if !wanted(label) {
            continue;
        }
        let Some(mesh) = common_mesh::load(file) else {
            continue;
        };
        let p32 = mesh.referenced_points_f32();
        let p64 = mesh.referenced_points_f64();
        let n = p32.len();
        let h = match isect::f32::bound::hull::quickhull(&p32) {
            Ok(h) => h,
            Err(e) => {
                println!("# {label}: error {e}");
                continue;
            }
        };
        println!(
            "# {label}: {n} referenced vertices, hull dim {} with {} vertices and {} faces",
            h.dim,
            h.vertices.len(),
            h.faces.len()
        );
        let ms = time_ms(budget, || {
            isect::f32::bound::hull::quickhull(black_box(&p32))
        });
        println!(
            "TABLE bound_hull quickhull {label:<11} {ms:>9.3} ms {:>8.1} ns/vertex",
            ms * 1e6 / n as f64
        );
        let ms = time_ms(budget, || {
            isect::f64::bound::hull::quickhull(black_box(&p64))
        });
        println!(
            "TABLE bound_hull quickhull_f64 {label:<11} {ms:>9.3} ms {:>8.1} ns/vertex",
            ms * 1e6 / n as f64
        );
        // The same answer without the interior-point prefilter, for comparison.
        let ms = time_ms(budget, || {
            isect::f64::bound::hull::quickhull_unfiltered(black_box(&p64))
        });
        println!(
            "TABLE bound_hull quickhull_unfiltered_f64 {label:<11} {ms:>9.3} ms {:>8.1} ns/vertex",
            ms * 1e6 / n as f64
        );
    }
}
