//! Quickhull on the shared meshes' referenced vertices (RTR4 §22.3.3), in process CPU time,
//! single thread. Prints `TABLE bound_hull quickhull <mesh> <ms> ms <ns> ns/vertex` for the
//! `f32` twin and `quickhull_f64` rows for the `f64` twin. Compare with Qhull by
//! `bench/hull_vs_qhull.py` (scipy.spatial.ConvexHull) on the same machine.

#[path = "common_mesh.rs"]
mod common_mesh;

use std::hint::black_box;
use std::time::Duration;

const MESHES: [(&str, &str); 6] = [
    ("bunny", "stanford-bunny.obj"),
    ("horse", "horse.ply"),
    ("ogre", "ogre.obj"),
    ("igea", "igea.ply"),
    ("nefertiti", "nefertiti.obj"),
    ("teapot", "teapot.obj"),
];

/// Runs `f` for about `budget` of CPU time (at least 3 runs) and returns CPU ms per run.
fn time_ms<T>(budget: Duration, mut f: impl FnMut() -> T) -> f64 {
    black_box(f());
    let start = cpu_time::ProcessTime::now();
    let mut runs = 0u32;
    while runs < 3 || start.elapsed() < budget {
        black_box(f());
        runs += 1;
    }
    start.elapsed().as_secs_f64() * 1e3 / runs as f64
}

fn main() {
    if common_mesh::mesh_dir().is_none() {
        return;
    }
    let budget = Duration::from_millis(1500);
    for (label, file) in MESHES {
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
            "TABLE bound_hull quickhull {label:<10} {ms:>9.3} ms {:>8.1} ns/vertex",
            ms * 1e6 / n as f64
        );
        let ms = time_ms(budget, || {
            isect::f64::bound::hull::quickhull(black_box(&p64))
        });
        println!(
            "TABLE bound_hull quickhull_f64 {label:<10} {ms:>9.3} ms {:>8.1} ns/vertex",
            ms * 1e6 / n as f64
        );
    }
}
