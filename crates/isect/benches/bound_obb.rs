//! OBB constructions on the shared meshes (RTR4 §22.3.4): for each mesh, as supplied and under
//! 16 fixed random rotations, each method's time per vertex (process CPU time, one thread,
//! f32) and its box's surface area and volume relative to the tightest box any method found
//! for that orientation (mean and max over the 17 orientations).
//!
//! Rows: `TABLE bound_obb <method> <mesh> <n> ns/vertex area mean max vol mean max`, then one
//! `all` row per method over every mesh and orientation (ns/vertex: total time over total
//! vertices); the hull methods' times include `bound::hull::quickhull`. Flat meshes' volume
//! ratios are `n/a`. `DETAIL` rows give the tight boxes' volume, area and time for each mesh
//! as supplied, for side-by-side checks against other libraries.

mod common_mesh;
#[path = "../tests/support/obj_points.rs"]
mod obj_points;

use isect::f32::bound::obb;
use isect::f32::geom::Obb;
use isect::f32::Vec3;
use rand::{Rng, SeedableRng};
use std::hint::black_box;

const METHODS: [&str; 8] = [
    "pca",
    "pca_hull",
    "dito14",
    "dito26",
    "fast",
    "fast_f64",
    "tight",
    "tight_area",
];

fn rotations() -> Vec<[[f64; 3]; 3]> {
    let mut rng = rand_pcg::Pcg64::seed_from_u64(0x0bb);
    let mut out = vec![[[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]];
    while out.len() < 17 {
        let q: [f64; 4] = [
            rng.gen_range(-1.0..1.0),
            rng.gen_range(-1.0..1.0),
            rng.gen_range(-1.0..1.0),
            rng.gen_range(-1.0..1.0),
        ];
        let n = (q.iter().map(|x| x * x).sum::<f64>()).sqrt();
        if !(0.1..=1.0).contains(&n) {
            continue;
        }
        out.push(common_mesh::quat_matrix(q.map(|v| v / n)));
    }
    out
}

fn apply(r: &[[f64; 3]; 3], p: [f64; 3]) -> Vec3 {
    let f = |i: usize| r[i][0] * p[0] + r[i][1] * p[1] + r[i][2] * p[2];
    Vec3::new(f(0) as f32, f(1) as f32, f(2) as f32)
}

/// A box's half-extents in `f64`, whichever twin built it.
#[derive(Clone, Copy)]
struct Half([f64; 3]);

impl From<&Obb> for Half {
    fn from(b: &Obb) -> Half {
        Half([b.half.x as f64, b.half.y as f64, b.half.z as f64])
    }
}

impl From<&isect::f64::geom::Obb> for Half {
    fn from(b: &isect::f64::geom::Obb) -> Half {
        Half([b.half.x, b.half.y, b.half.z])
    }
}

fn area(b: &Half) -> f64 {
    let h = b.0;
    8.0 * (h[0] * h[1] + h[1] * h[2] + h[2] * h[0])
}

fn volume(b: &Half) -> f64 {
    let h = b.0;
    8.0 * h[0] * h[1] * h[2]
}

/// The `f64` twin's fast box of the same (f32-valued) points.
fn run_f64(pts: &[isect::f64::Vec3]) -> isect::f64::geom::Obb {
    isect::f64::bound::obb::fast(pts).expect("obb")
}

fn run(method: &str, pts: &[Vec3]) -> Obb {
    let r = match method {
        "pca" => obb::pca(pts),
        "dito14" => obb::dito14(pts),
        "dito26" => obb::dito26(pts),
        "fast" => obb::fast(pts),
        "pca_hull" => obb::pca_hull(pts),
        "tight" => obb::tight(pts),
        "tight_area" => obb::tight_area(pts),
        _ => unreachable!(),
    };
    r.expect("obb")
}

/// CPU seconds per call, repeating until at least `budget` CPU seconds.
fn time<T>(budget: f64, mut f: impl FnMut() -> T) -> (f64, T) {
    let start = cpu_time::ProcessTime::now();
    let mut n = 0u32;
    let mut last;
    loop {
        last = black_box(f());
        n += 1;
        if start.elapsed().as_secs_f64() >= budget || n >= 10_000 {
            break;
        }
    }
    (start.elapsed().as_secs_f64() / n as f64, last)
}

#[derive(Default, Clone)]
struct Acc {
    ns: Vec<f64>,
    area: Vec<f64>,
    vol: Vec<f64>,
    secs: f64,
    verts: f64,
}

fn mean_max(v: &[f64]) -> (f64, f64) {
    let m = v.iter().sum::<f64>() / v.len().max(1) as f64;
    (m, v.iter().cloned().fold(0.0, f64::max))
}

fn main() {
    let filter: Option<String> = std::env::args()
        .skip(1)
        .find(|a| !a.starts_with('-'))
        .filter(|a| a != "bench");
    let files = obj_points::mesh_files();
    if files.is_empty() {
        return;
    }
    // `ISECT_OBB_METHODS=fast,fast_f64,tight_area` runs only those methods (the ratios are
    // then to the tightest of those).
    let only: Option<Vec<String>> = std::env::var("ISECT_OBB_METHODS")
        .ok()
        .map(|v| v.split(',').map(str::to_string).collect());
    let on = |m: &str| only.as_ref().is_none_or(|o| o.iter().any(|x| x == m));
    let rots = rotations();
    let mut total: Vec<Acc> = vec![Acc::default(); METHODS.len()];
    for path in files {
        let name = path.file_stem().unwrap().to_string_lossy().to_string();
        if let Some(f) = &filter {
            if !name.contains(f.as_str()) {
                continue;
            }
        }
        let base = obj_points::referenced_points(&path);
        let n = base.len();
        // A flat mesh's boxes have volume zero as supplied and rounding-noise thickness when
        // rotated: volume ratios mean nothing there.
        let flat = base.iter().all(|p| p[2] == 0.0);
        let mut acc: Vec<Acc> = vec![Acc::default(); METHODS.len()];
        for r in &rots {
            let pts: Vec<Vec3> = base.iter().map(|&p| apply(r, p)).collect();
            let pts64: Vec<isect::f64::Vec3> = pts
                .iter()
                .map(|p| isect::f64::Vec3::new(p.x as f64, p.y as f64, p.z as f64))
                .collect();
            let mut boxes: Vec<Half> = Vec::new();
            for (mi, m) in METHODS.iter().enumerate() {
                if !on(m) {
                    boxes.push(Half([f64::INFINITY; 3]));
                    continue;
                }
                let heavy = matches!(*m, "tight" | "tight_area" | "pca_hull");
                let budget = if heavy { 0.0 } else { 0.003 };
                let (secs, b) = if *m == "fast_f64" {
                    let (s, b) = time(budget, || run_f64(&pts64));
                    (s, Half::from(&b))
                } else {
                    let (s, b) = time(budget, || run(m, &pts));
                    (s, Half::from(&b))
                };
                acc[mi].ns.push(secs * 1e9 / n as f64);
                acc[mi].secs += secs;
                acc[mi].verts += n as f64;
                boxes.push(b);
            }
            if std::ptr::eq(r, &rots[0]) {
                for (mi, m) in METHODS.iter().enumerate() {
                    if m.starts_with("tight") && on(m) {
                        println!(
                            "DETAIL bound_obb {m:<10} {name:<14} as supplied: volume {:.9e} area {:.9e} time {:.3} ms",
                            volume(&boxes[mi]),
                            area(&boxes[mi]),
                            acc[mi].secs * 1e3
                        );
                    }
                }
            }
            let amin = boxes.iter().map(area).fold(f64::INFINITY, f64::min);
            let vmin = boxes.iter().map(volume).fold(f64::INFINITY, f64::min);
            for (mi, b) in boxes.iter().enumerate() {
                acc[mi]
                    .area
                    .push(if amin > 0.0 { area(b) / amin } else { 1.0 });
                acc[mi]
                    .vol
                    .push(if vmin > 0.0 { volume(b) / vmin } else { 1.0 });
            }
        }
        for (mi, m) in METHODS.iter().enumerate() {
            if !on(m) {
                continue;
            }
            let a = &acc[mi];
            let (am, ax) = mean_max(&a.area);
            let (vm, vx) = mean_max(&a.vol);
            let vol = if flat {
                "vol n/a (flat)".to_string()
            } else {
                format!("vol {vm:.4} {vx:.4}")
            };
            println!(
                "TABLE bound_obb {m:<10} {name:<14} n={n:<7} {:>9.2} ns/vertex  area {am:.4} {ax:.4}  {vol}",
                a.secs * 1e9 / a.verts
            );
            let t = &mut total[mi];
            t.ns.extend(&a.ns);
            t.area.extend(&a.area);
            if !flat {
                t.vol.extend(&a.vol);
            }
            t.secs += a.secs;
            t.verts += a.verts;
        }
    }
    for (mi, m) in METHODS.iter().enumerate() {
        if !on(m) {
            continue;
        }
        let a = &total[mi];
        let (am, ax) = mean_max(&a.area);
        let (vm, vx) = mean_max(&a.vol);
        let (nm, nx) = mean_max(&a.ns);
        println!(
            "TABLE bound_obb {m:<10} {:<14} {:>9.2} ns/vertex (per-mesh mean {nm:.2}, max {nx:.2})  area {am:.4} {ax:.4}  vol {vm:.4} {vx:.4} (non-flat)",
            "all",
            a.secs * 1e9 / a.verts
        );
    }
}
