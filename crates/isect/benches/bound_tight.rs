//! The tight OBB (`bound::obb::tight`, least volume; RTR4 §22.3.4) on the shared meshes, both
//! twins, as supplied and under 16 fixed random rotations.
//!
//! For each mesh and twin, three times per orientation, each the median over repetitions of
//! process CPU time (one thread), in ms per call:
//! - `total`: the whole `tight` call (input scan, `quickhull`, search, final pass);
//! - `hull`: `quickhull` alone;
//! - `search`: `tight_of` on the ready hull (everything after the hull).
//!
//! Quality: the volume of `tight`'s box under each rotation over its volume as supplied (the
//! search's answer should not depend on the orientation; the rotated points are rounded to the
//! twin, so ratios within about 1e-6 of 1 are noise), and the same for `tight_area`'s area.
//! Flat meshes (z = 0 as supplied) have volume zero as supplied and a rounding-noise thickness
//! when rotated: for them `vol` compares `tight`'s *area* instead (its least-volume box of a
//! thin slab should be the least-area rectangle times the thickness).
//!
//! `budget` is 1/100 of Open3D's `get_minimal_oriented_bounding_box` time on the same mesh
//! (Open3D 0.18, f64, one thread, measured on this project's machine by the bench/ peer
//! script; constants below), the floor the f64 `total` is held to.
//!
//! Rows: `TABLE bound_tight <twin> <mesh> n=<points> h=<hull vertices> total <as supplied>
//! <median over rotations> <max over rotations> hull <…> search <…> budget <ms> x<ratio of the
//! worst total to budget> vol <mean> <max> area <mean> <max>`, then one summary row per twin.
//! Argument: a mesh-name filter (substring).

mod common_mesh;

use std::hint::black_box;

/// Open3D's minimal-OBB time per mesh in ms (see the module docs).
const OPEN3D_MS: [(&str, f64); 15] = [
    ("suzanne", 5.8),
    ("cow", 25.0),
    ("spot", 43.0),
    ("fandisk", 55.0),
    ("beetle", 60.0),
    ("teapot", 144.0),
    ("homer", 146.0),
    ("beast", 148.0),
    ("ogre", 201.0),
    ("cheburashka", 371.0),
    ("nefertiti", 510.0),
    ("rocker-arm", 851.0),
    ("stanford-bunny", 1250.0),
    ("horse", 1440.0),
    ("igea", 17800.0),
];

/// The identity, then 16 rotations from uniformly random unit quaternions (fixed seed).
fn rotations() -> Vec<[[f64; 3]; 3]> {
    let mut s = 0x7167_4f42_u64;
    let mut next = || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (s >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    };
    let mut out = vec![[[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]];
    while out.len() < 17 {
        let q = [next(), next(), next(), next()];
        let n = q.iter().map(|x| x * x).sum::<f64>().sqrt();
        if !(0.1..=1.0).contains(&n) {
            continue;
        }
        out.push(common_mesh::quat_matrix(q.map(|v| v / n)));
    }
    out
}

/// CPU ms per call of `f`: calls are grouped so that a group takes at least 0.5 ms, groups are
/// repeated until 25 ms have passed (at least 3, at most 25), and the median group is taken.
fn time_ms<T>(mut f: impl FnMut() -> T) -> f64 {
    let now = cpu_time::ProcessTime::now;
    let t0 = now();
    black_box(f());
    let one = t0.elapsed().as_secs_f64();
    let per = ((0.5e-3 / one.max(1e-9)).ceil() as usize).clamp(1, 10_000);
    let mut reps = Vec::new();
    let start = now();
    while reps.len() < 3 || (start.elapsed().as_secs_f64() < 0.025 && reps.len() < 25) {
        let t = now();
        for _ in 0..per {
            black_box(f());
        }
        reps.push(t.elapsed().as_secs_f64() / per as f64);
    }
    reps.sort_by(f64::total_cmp);
    reps[reps.len() / 2] * 1e3
}

fn median(v: &[f64]) -> f64 {
    let mut v = v.to_vec();
    v.sort_by(f64::total_cmp);
    if v.is_empty() {
        f64::NAN
    } else {
        v[v.len() / 2]
    }
}

fn mean_max(v: &[f64]) -> (f64, f64) {
    let m = v.iter().sum::<f64>() / v.len().max(1) as f64;
    (m, v.iter().copied().fold(f64::NEG_INFINITY, f64::max))
}

/// One mesh's results for one twin.
struct Row {
    n: usize,
    h: usize,
    /// Per orientation (index 0 as supplied): total, hull, search (ms).
    total: Vec<f64>,
    hull: Vec<f64>,
    search: Vec<f64>,
    /// Per rotation (not the supplied orientation): the quality ratios.
    vol: Vec<f64>,
    area: Vec<f64>,
}

macro_rules! twin {
    ($name:ident, $T:ident) => {
        fn $name(base: &[[f32; 3]], rots: &[[[f64; 3]; 3]], flat: bool) -> Row {
            use isect::$T::bound::hull::quickhull;
            use isect::$T::bound::obb::{tight, tight_area, tight_of, ObbCriterion};
            use isect::$T::geom::Obb;
            use isect::$T::{Real, Vec3};
            let vol = |b: &Obb| 8.0 * b.half.x as f64 * b.half.y as f64 * b.half.z as f64;
            let area = |b: &Obb| {
                let h = [b.half.x as f64, b.half.y as f64, b.half.z as f64];
                8.0 * (h[0] * h[1] + h[1] * h[2] + h[2] * h[0])
            };
            let mut row = Row {
                n: base.len(),
                h: 0,
                total: vec![],
                hull: vec![],
                search: vec![],
                vol: vec![],
                area: vec![],
            };
            let (mut v0, mut a0) = (0.0, 0.0);
            for (ri, r) in rots.iter().enumerate() {
                let pts: Vec<Vec3> = base
                    .iter()
                    .map(|p| {
                        let p = [p[0] as f64, p[1] as f64, p[2] as f64];
                        let g = |i: usize| (r[i][0] * p[0] + r[i][1] * p[1] + r[i][2] * p[2]);
                        Vec3::new(g(0) as Real, g(1) as Real, g(2) as Real)
                    })
                    .collect();
                let hull = quickhull(&pts).expect("hull");
                let bt = tight(&pts).expect("tight");
                let ba = tight_area(&pts).expect("tight_area");
                let (qv, qa) = (if flat { area(&bt) } else { vol(&bt) }, area(&ba));
                if ri == 0 {
                    row.h = hull.vertices.len();
                    (v0, a0) = (qv, qa);
                } else {
                    row.vol.push(if v0 > 0.0 { qv / v0 } else { f64::NAN });
                    row.area.push(if a0 > 0.0 { qa / a0 } else { f64::NAN });
                }
                row.total.push(time_ms(|| tight(&pts)));
                row.hull.push(time_ms(|| quickhull(&pts)));
                row.search
                    .push(time_ms(|| tight_of(&pts, &hull, ObbCriterion::Volume)));
            }
            row
        }
    };
}

twin!(run_f32, f32);
twin!(run_f64, f64);

fn main() {
    let filter: Option<String> = std::env::args()
        .skip(1)
        .find(|a| !a.starts_with('-'))
        .filter(|a| a != "bench");
    let Some(dir) = common_mesh::mesh_dir() else {
        return;
    };
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .map(|rd| {
            rd.filter_map(|e| e.ok())
                .map(|e| e.file_name().to_string_lossy().to_string())
                .filter(|n| n.ends_with(".obj") || n.ends_with(".ply"))
                .collect()
        })
        .unwrap_or_default();
    names.sort();
    let rots = rotations();
    // Per twin: (meshes within budget, meshes with a budget, log-sum of worst/budget, worst
    // ratios, total search and hull ms over all).
    let mut sum: [(usize, usize, f64, f64, f64, f64, f64); 2] =
        [(0, 0, 0.0, 0.0, 0.0, 0.0, 0.0); 2];
    let mut worst_mesh: [String; 2] = [String::new(), String::new()];
    for file in &names {
        let stem = file.rsplit_once('.').map_or(file.as_str(), |s| s.0);
        if filter.as_ref().is_some_and(|f| !stem.contains(f.as_str())) {
            continue;
        }
        let Some(mesh) = common_mesh::load(file) else {
            continue;
        };
        let base = mesh.referenced_points();
        let flat = base.iter().all(|p| p[2] == 0.0);
        let budget = OPEN3D_MS
            .iter()
            .find(|(m, _)| *m == stem)
            .map(|x| x.1 / 100.0);
        for (ti, tw) in ["f64", "f32"].iter().enumerate() {
            let row = if ti == 0 {
                run_f64(&base, &rots, flat)
            } else {
                run_f32(&base, &rots, flat)
            };
            let rest = |v: &[f64]| (v[0], median(&v[1..]), mean_max(&v[1..]).1);
            let (t0, tm, tx) = rest(&row.total);
            let (h0, hm, hx) = rest(&row.hull);
            let (s0, sm, sx) = rest(&row.search);
            let (vm, vx) = mean_max(&row.vol);
            let (am, ax) = mean_max(&row.area);
            let worst = tx.max(t0);
            let bud = match budget {
                Some(b) => {
                    let s = &mut sum[ti];
                    s.1 += 1;
                    if worst <= b {
                        s.0 += 1;
                    }
                    s.2 += (worst / b).ln();
                    format!("budget {b:.3} x{:.2}", worst / b)
                }
                None => "budget n/a".to_string(),
            };
            let s = &mut sum[ti];
            if vx > s.3 {
                s.3 = vx;
                worst_mesh[ti] = stem.to_string();
            }
            s.4 = s.4.max(ax);
            s.5 += row.search.iter().sum::<f64>();
            s.6 += row.hull.iter().sum::<f64>();
            let what = if flat { "vol(area, flat)" } else { "vol" };
            println!(
                "TABLE bound_tight {tw} {stem:<14} n={:<6} h={:<5} total {t0:8.3} {tm:8.3} {tx:8.3}  hull {h0:7.3} {hm:7.3} {hx:7.3}  search {s0:8.3} {sm:8.3} {sx:8.3}  {bud}  {what} {vm:.6} {vx:.6}  area {am:.6} {ax:.6}",
                row.n, row.h
            );
        }
    }
    for (ti, tw) in ["f64", "f32"].iter().enumerate() {
        let s = &sum[ti];
        println!(
            "TABLE bound_tight {tw} summary: within budget {}/{} meshes, geomean worst-total/budget {:.3}, worst vol ratio {:.6} ({}), worst tight_area area ratio {:.6}, search {:.1} ms + hull {:.1} ms over all orientations",
            s.0,
            s.1,
            if s.1 > 0 { (s.2 / s.1 as f64).exp() } else { f64::NAN },
            s.3,
            worst_mesh[ti],
            s.4,
            s.5,
            s.6
        );
    }
}
