//! Watertightness on closed meshes (RTR4 §22.8, Woop et al. 2013): every ray shot from a point
//! strictly inside a closed triangle mesh must hit at least one triangle through
//! `ray_triangle::watertight`, including rays aimed exactly at mesh vertices and at points on
//! edges (the cases where float tests leak). Möller–Trumbore is run on the same rays and its
//! misses are counted and printed (not asserted).
//!
//! Meshes: a subdivided icosphere built here (f32 coordinates snapped to a 2^-20 grid so that
//! edge midpoints and the directions to them are exact), and closed meshes from
//! `../shared/data/meshes` (beside the repository; `ISECT_MESHES` overrides it) read through `isect_io` (skipped with a message
//! when the folder is absent or a mesh is not closed).
//!
//! Candidate filter: per origin, directions are bucketed on the six faces of a cube around the
//! origin; each triangle goes into every bucket its (clipped, projected, slightly enlarged)
//! direction footprint can touch, so a ray's bucket holds every triangle it can hit: no false
//! misses from the filter.
#[path = "support/mesh_files.rs"]
mod mesh_files;
mod support;

use isect::f32::geom::{Ray, Triangle};
use isect::f32::query::ray_triangle::{moller_trumbore, watertight_pre, WatertightRay};
use isect::f32::Vec3;
use rand::{Rng, SeedableRng};
use std::collections::HashMap;

struct Mesh {
    name: String,
    v: Vec<[f32; 3]>,
    f: Vec<[u32; 3]>,
}

impl Mesh {
    fn tri(&self, i: usize) -> Triangle {
        let [a, b, c] = self.f[i];
        let p = |k: u32| {
            let v = self.v[k as usize];
            Vec3::new(v[0], v[1], v[2])
        };
        Triangle {
            v0: p(a),
            v1: p(b),
            v2: p(c),
        }
    }

    /// Closed and consistently oriented: every directed edge once, and its reverse once.
    fn is_closed(&self) -> bool {
        let mut directed: HashMap<(u32, u32), u32> = HashMap::new();
        for t in &self.f {
            for k in 0..3 {
                *directed.entry((t[k], t[(k + 1) % 3])).or_default() += 1;
            }
        }
        directed
            .iter()
            .all(|(&(a, b), &n)| n == 1 && directed.get(&(b, a)) == Some(&1))
    }

    fn edges(&self) -> Vec<[u32; 2]> {
        let mut e: Vec<[u32; 2]> = self
            .f
            .iter()
            .flat_map(|t| (0..3).map(move |k| [t[k].min(t[(k + 1) % 3]), t[k].max(t[(k + 1) % 3])]))
            .collect();
        e.sort_unstable();
        e.dedup();
        e
    }
}

/// Icosahedron subdivided `level` times, projected to the unit sphere, snapped to 2^-20.
fn icosphere(level: u32) -> Mesh {
    let g = (1.0 + 5f64.sqrt()) / 2.0;
    let mut v: Vec<[f64; 3]> = vec![
        [-1.0, g, 0.0],
        [1.0, g, 0.0],
        [-1.0, -g, 0.0],
        [1.0, -g, 0.0],
        [0.0, -1.0, g],
        [0.0, 1.0, g],
        [0.0, -1.0, -g],
        [0.0, 1.0, -g],
        [g, 0.0, -1.0],
        [g, 0.0, 1.0],
        [-g, 0.0, -1.0],
        [-g, 0.0, 1.0],
    ];
    let mut f: Vec<[u32; 3]> = vec![
        [0, 11, 5],
        [0, 5, 1],
        [0, 1, 7],
        [0, 7, 10],
        [0, 10, 11],
        [1, 5, 9],
        [5, 11, 4],
        [11, 10, 2],
        [10, 7, 6],
        [7, 1, 8],
        [3, 9, 4],
        [3, 4, 2],
        [3, 2, 6],
        [3, 6, 8],
        [3, 8, 9],
        [4, 9, 5],
        [2, 4, 11],
        [6, 2, 10],
        [8, 6, 7],
        [9, 8, 1],
    ];
    for _ in 0..level {
        let mut mid: HashMap<(u32, u32), u32> = HashMap::new();
        let mut nf = Vec::with_capacity(f.len() * 4);
        for t in &f {
            let mut m = [0u32; 3];
            for k in 0..3 {
                let (a, b) = (t[k].min(t[(k + 1) % 3]), t[k].max(t[(k + 1) % 3]));
                m[k] = *mid.entry((a, b)).or_insert_with(|| {
                    let (p, q) = (v[a as usize], v[b as usize]);
                    v.push([
                        (p[0] + q[0]) / 2.0,
                        (p[1] + q[1]) / 2.0,
                        (p[2] + q[2]) / 2.0,
                    ]);
                    (v.len() - 1) as u32
                });
            }
            nf.push([t[0], m[0], m[2]]);
            nf.push([t[1], m[1], m[0]]);
            nf.push([t[2], m[2], m[1]]);
            nf.push([m[0], m[1], m[2]]);
        }
        f = nf;
    }
    let s = (1u64 << 20) as f64;
    let v = v
        .iter()
        .map(|p| {
            let l = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
            [0, 1, 2].map(|k| ((p[k] / l * s).round() / s) as f32)
        })
        .collect();
    Mesh {
        name: format!("icosphere({level})"),
        v,
        f,
    }
}

/// A shared mesh through `isect_io` (the project's loader, tested on its own in
/// `crates/isect-io`); `None` when it is missing or fails to load.
fn load_shared(path: &std::path::Path) -> Option<Mesh> {
    let m = mesh_files::load(path)?;
    Some(Mesh {
        name: m.name,
        v: m.vertices,
        f: m.triangles,
    })
}

/// Direction buckets around one origin: six cube faces, `g × g` cells each, in CSR form.
struct Buckets {
    g: usize,
    start: Vec<u32>,
    tris: Vec<u32>,
}

/// Enlargement of the cube faces and of the footprints, in projected units: far above the
/// rounding (about 1e-16 relative in f64) of the clipping and projections below.
const MARGIN: f64 = 1e-6;

fn face_axes(k: usize) -> (usize, usize) {
    match k {
        0 => (1, 2),
        1 => (0, 2),
        _ => (0, 1),
    }
}

fn cell_of(x: f64, g: usize) -> usize {
    (((x + 1.0) * 0.5 * g as f64).floor().max(0.0) as usize).min(g - 1)
}

impl Buckets {
    fn build(mesh: &Mesh, o: [f64; 3], g: usize) -> Self {
        let mut pairs: Vec<(u32, u32)> = Vec::new();
        for (ti, t) in mesh.f.iter().enumerate() {
            let p: Vec<[f64; 3]> = t
                .iter()
                .map(|&i| {
                    let v = mesh.v[i as usize];
                    [v[0] as f64 - o[0], v[1] as f64 - o[1], v[2] as f64 - o[2]]
                })
                .collect();
            for face in 0..6 {
                let (k, s) = (face / 2, if face % 2 == 0 { 1.0 } else { -1.0 });
                let (i, j) = face_axes(k);
                // Clip to the closed, enlarged cone of this face: (1+m)·s·x_k ± x_i ≥ 0, same for j.
                let mut poly = p.clone();
                for (axis, sign) in [(i, 1.0), (i, -1.0), (j, 1.0), (j, -1.0)] {
                    let h = |x: &[f64; 3]| (1.0 + MARGIN) * s * x[k] + sign * x[axis];
                    let mut out = Vec::with_capacity(poly.len() + 2);
                    for n in 0..poly.len() {
                        let (a, b) = (poly[n], poly[(n + 1) % poly.len()]);
                        let (ha, hb) = (h(&a), h(&b));
                        if ha >= 0.0 {
                            out.push(a);
                        }
                        if (ha >= 0.0) != (hb >= 0.0) {
                            let l = ha / (ha - hb);
                            out.push([0, 1, 2].map(|c| a[c] + l * (b[c] - a[c])));
                        }
                    }
                    poly = out;
                    if poly.is_empty() {
                        break;
                    }
                }
                if poly.is_empty() {
                    continue;
                }
                let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
                for x in &poly {
                    let z = s * x[k];
                    if z <= 0.0 || z.is_nan() {
                        // Touches the origin's plane: the footprint can reach the whole face.
                        lo = [-1.0, -1.0];
                        hi = [1.0, 1.0];
                        break;
                    }
                    for (c, a) in [(0, i), (1, j)] {
                        let u = x[a] / z;
                        lo[c] = lo[c].min(u);
                        hi[c] = hi[c].max(u);
                    }
                }
                let (u0, u1) = (cell_of(lo[0] - MARGIN, g), cell_of(hi[0] + MARGIN, g));
                let (w0, w1) = (cell_of(lo[1] - MARGIN, g), cell_of(hi[1] + MARGIN, g));
                for cu in u0..=u1 {
                    for cw in w0..=w1 {
                        pairs.push((((face * g + cu) * g + cw) as u32, ti as u32));
                    }
                }
            }
        }
        pairs.sort_unstable();
        let ncell = 6 * g * g;
        let mut start = vec![0u32; ncell + 1];
        for &(c, _) in &pairs {
            start[c as usize + 1] += 1;
        }
        for c in 0..ncell {
            start[c + 1] += start[c];
        }
        Buckets {
            g,
            start,
            tris: pairs.into_iter().map(|(_, t)| t).collect(),
        }
    }

    /// The triangles a ray from the origin with direction `d` can hit.
    fn candidates(&self, d: [f32; 3]) -> &[u32] {
        let a = d.map(|x| (x as f64).abs());
        let k = if a[0] >= a[1] && a[0] >= a[2] {
            0
        } else if a[1] >= a[2] {
            1
        } else {
            2
        };
        let face = 2 * k + usize::from(d[k] < 0.0);
        let (i, j) = face_axes(k);
        let (u, w) = (d[i] as f64 / a[k], d[j] as f64 / a[k]);
        let c = (face * self.g + cell_of(u, self.g)) * self.g + cell_of(w, self.g);
        &self.tris[self.start[c] as usize..self.start[c + 1] as usize]
    }
}

/// Number of hits with `t > 0` along a ray (brute force), or `None` when a hit is at `t = 0`.
fn hits_brute(mesh: &Mesh, o: Vec3, d: Vec3) -> Option<usize> {
    let r = WatertightRay::new(&Ray::new(o, d).unwrap());
    let mut n = 0;
    for i in 0..mesh.f.len() {
        if let Some(h) = watertight_pre(&r, &mesh.tri(i)) {
            if h.t == 0.0 {
                return None;
            }
            n += 1;
        }
    }
    Some(n)
}

fn random_dir(rng: &mut impl Rng) -> [f32; 3] {
    loop {
        let d: [f32; 3] = [
            rng.gen_range(-1.0..1.0),
            rng.gen_range(-1.0..1.0),
            rng.gen_range(-1.0..1.0),
        ];
        let l = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
        if l > 0.01 && l <= 1.0 {
            return d;
        }
    }
}

/// `x − y` when it is exact in f64 (Knuth's two-sum error is zero).
fn exact_sub64(x: f64, y: f64) -> Option<f64> {
    let s = x - y;
    let bb = s - x;
    let err = (x - (s - bb)) + (-y - bb);
    (err == 0.0 && s.is_finite()).then_some(s)
}

/// `a − b` in f32 when exact, else `None`.
fn exact_diff(a: [f32; 3], b: [f32; 3]) -> Option<[f32; 3]> {
    let d = [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
    (0..3)
        .all(|k| exact_sub64(a[k] as f64, b[k] as f64) == Some(d[k] as f64))
        .then_some(d)
}

/// `a + l·(b − a)` for `l` a power of two, when the f32 result is exactly that point of the
/// segment (checked with exact f64 steps), else `None`.
fn exact_edge_point(a: [f32; 3], b: [f32; 3], l: f32) -> Option<[f32; 3]> {
    let p = [0, 1, 2].map(|k| a[k] + l * (b[k] - a[k]));
    for k in 0..3 {
        let e = exact_sub64(b[k] as f64, a[k] as f64)?;
        let le = e * l as f64;
        if le / l as f64 != e {
            return None; // underflow
        }
        if exact_sub64(a[k] as f64, -le)? != p[k] as f64 {
            return None;
        }
    }
    Some(p)
}

#[derive(Default)]
struct Tally {
    rays: usize,
    vertex_exact: usize,
    edge_exact: usize,
    wt_miss: usize,
    mt_miss: usize,
}

/// Shoots `n_rays` rays from `origins` (strictly inside), a third aimed at vertices, a third
/// at edge points (midpoints and quarter points), a third in random directions.
fn shoot(mesh: &Mesh, origins: &[[f32; 3]], n_rays: usize, rng: &mut impl Rng) -> Tally {
    let g = ((mesh.f.len() as f64 / 6.0).sqrt().round() as usize).clamp(16, 160);
    let edges = mesh.edges();
    let mut tally = Tally::default();
    let per = n_rays.div_ceil(origins.len());
    for o in origins {
        let ov = Vec3::new(o[0], o[1], o[2]);
        let buckets = Buckets::build(mesh, [o[0] as f64, o[1] as f64, o[2] as f64], g);
        for r in 0..per.min(n_rays - tally.rays) {
            // Aimed rays: up to 16 draws for a target whose direction from this origin is
            // exact in f32 (then the ray passes exactly through the vertex or edge point).
            let d = match r % 3 {
                0 => {
                    let mut d = None;
                    let mut v = mesh.v[0];
                    for _ in 0..16 {
                        v = mesh.v[rng.gen_range(0..mesh.v.len())];
                        d = exact_diff(v, *o);
                        if d.is_some() {
                            break;
                        }
                    }
                    tally.vertex_exact += d.is_some() as usize;
                    d.unwrap_or([v[0] - o[0], v[1] - o[1], v[2] - o[2]])
                }
                1 => {
                    let mut d = None;
                    let mut p = mesh.v[0];
                    for _ in 0..16 {
                        let [a, b] = edges[rng.gen_range(0..edges.len())];
                        let (a, b) = (mesh.v[a as usize], mesh.v[b as usize]);
                        let l = [0.5f32, 0.25, 0.125][rng.gen_range(0..3)];
                        p = [0, 1, 2].map(|k| a[k] + l * (b[k] - a[k]));
                        d = exact_edge_point(a, b, l).and_then(|p| exact_diff(p, *o));
                        if d.is_some() {
                            break;
                        }
                    }
                    tally.edge_exact += d.is_some() as usize;
                    d.unwrap_or([p[0] - o[0], p[1] - o[1], p[2] - o[2]])
                }
                _ => random_dir(rng),
            };
            if d == [0.0; 3] {
                continue;
            }
            tally.rays += 1;
            let dv = Vec3::new(d[0], d[1], d[2]);
            let ray = Ray::new(ov, dv).unwrap();
            let wr = WatertightRay::new(&ray);
            let cands = buckets.candidates(d);
            if !cands
                .iter()
                .any(|&t| watertight_pre(&wr, &mesh.tri(t as usize)).is_some())
            {
                tally.wt_miss += 1;
                eprintln!("{}: watertight leak: origin {o:?} dir {d:?}", mesh.name);
            }
            if !cands
                .iter()
                .any(|&t| moller_trumbore(&ray, &mesh.tri(t as usize)).is_some())
            {
                tally.mt_miss += 1;
            }
        }
    }
    tally
}

fn report(mesh: &Mesh, t: &Tally, secs: f64) {
    println!(
        "{}: {} triangles, {} rays ({} aimed exactly at vertices, {} exactly at edge points): \
         watertight misses {}, Möller–Trumbore misses {} ({:.1} s)",
        mesh.name,
        mesh.f.len(),
        t.rays,
        t.vertex_exact,
        t.edge_exact,
        t.wt_miss,
        t.mt_miss,
        secs
    );
}

#[test]
fn icosphere_is_watertight() {
    let start = std::time::Instant::now();
    let mesh = icosphere(4);
    assert!(mesh.is_closed());
    let mut rng = rand_pcg::Pcg64::seed_from_u64(7);
    // Origins on a 2^-8 grid in the ball of radius 0.5 (the sphere's inradius is above 0.98),
    // so directions to the 2^-20-grid vertices and edge points are exact in f32.
    let mut origins = vec![[0.0f32; 3]];
    while origins.len() < 48 {
        let p = [0, 1, 2].map(|_| (rng.gen_range(-0.5f64..0.5) * 256.0).round() / 256.0);
        if p[0] * p[0] + p[1] * p[1] + p[2] * p[2] < 0.25 {
            origins.push(p.map(|x| x as f32));
        }
    }
    let t = shoot(&mesh, &origins, 1_000_000, &mut rng);
    report(&mesh, &t, start.elapsed().as_secs_f64());
    assert_eq!(t.rays, 1_000_000);
    assert!(t.vertex_exact > 300_000 && t.edge_exact > 300_000);
    assert_eq!(t.wt_miss, 0, "watertight let rays through");
}

#[test]
fn real_meshes_are_watertight() {
    // The shared data lives beside the repository (`../shared/data/meshes`);
    // `ISECT_MESHES` overrides the folder.
    let Some(dir) = mesh_files::mesh_dir("real_meshes_are_watertight") else {
        return;
    };
    for (file, n_rays) in [("spot.obj", 1_000_000usize), ("horse.ply", 1_000_000)] {
        let path = dir.join(file);
        let Some(mesh) = load_shared(&path) else {
            println!("SKIP {file}: missing or unreadable");
            continue;
        };
        if !mesh.is_closed() {
            println!("SKIP {file}: not a closed, consistently oriented mesh");
            continue;
        }
        let start = std::time::Instant::now();
        let mut rng = rand_pcg::Pcg64::seed_from_u64(11);
        let (mut lo, mut hi) = ([f32::INFINITY; 3], [f32::NEG_INFINITY; 3]);
        for v in &mesh.v {
            for k in 0..3 {
                lo[k] = lo[k].min(v[k]);
                hi[k] = hi[k].max(v[k]);
            }
        }
        let ext = (0..3).map(|k| hi[k] - lo[k]).fold(0.0f32, f32::max) as f64;
        let h = 2f64.powi(ext.log2().floor() as i32 - 8);
        // Origins strictly inside: grid points with odd, agreeing parity along three random
        // directions and no hit at t = 0.
        let mut origins = Vec::new();
        let mut tries = 0;
        while origins.len() < 12 && tries < 2000 {
            tries += 1;
            let p = [0, 1, 2]
                .map(|k| ((rng.gen_range(lo[k] as f64..hi[k] as f64) / h).round() * h) as f32);
            let pv = Vec3::new(p[0], p[1], p[2]);
            let parities: Option<Vec<usize>> = (0..3)
                .map(|_| {
                    let d = random_dir(&mut rng);
                    hits_brute(&mesh, pv, Vec3::new(d[0], d[1], d[2])).map(|n| n % 2)
                })
                .collect();
            if parities == Some(vec![1, 1, 1]) {
                origins.push(p);
            }
        }
        assert!(
            origins.len() >= 4,
            "{file}: found only {} interior points",
            origins.len()
        );
        let t = shoot(&mesh, &origins, n_rays, &mut rng);
        report(&mesh, &t, start.elapsed().as_secs_f64());
        assert_eq!(t.wt_miss, 0, "{file}: watertight let rays through");
    }
}
