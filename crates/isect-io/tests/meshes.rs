//! Every shared mesh loads with the vertex and triangle counts of its README, fast enough; the
//! OBJ meshes agree triangle by triangle with an independent reader (tobj).
mod common;

use std::time::Instant;

/// (file, vertices, triangles).
const MESHES: &[(&str, usize, usize)] = &[
    ("stanford-bunny.obj", 35_947, 69_451),
    ("ogre.obj", 62_194, 124_008),
    ("nefertiti.obj", 49_971, 99_938),
    ("horse.ply", 48_485, 96_966),
    ("igea.ply", 134_345, 268_686),
    ("beast.obj", 32_311, 64_618),
    ("suzanne.obj", 507, 968),
    ("alligator.obj", 3_208, 5_981),
    ("woody.obj", 694, 1_267),
    ("teapot.obj", 3_644, 6_320),
    ("cow.obj", 2_903, 5_804),
    ("spot.obj", 2_930, 5_856),
    ("fandisk.obj", 6_475, 12_946),
    ("homer.obj", 6_002, 12_000),
    ("rocker-arm.obj", 10_044, 20_088),
    ("cheburashka.obj", 6_669, 13_334),
    ("beetle.obj", 1_148, 2_053),
];

#[test]
fn shared_meshes_have_readme_counts() {
    let Some(dir) = common::meshes_dir() else {
        return;
    };
    let mut listed = 0;
    for &(name, nv, nt) in MESHES {
        let t = Instant::now();
        let m = isect_io::load(dir.join(name)).unwrap_or_else(|e| panic!("{e}"));
        let ms = t.elapsed().as_secs_f64() * 1e3;
        println!(
            "{name}: {} vertices, {} triangles, {} unreferenced, {ms:.1} ms",
            m.vertices.len(),
            m.triangles.len(),
            m.unreferenced_count()
        );
        assert_eq!((m.vertices.len(), m.triangles.len()), (nv, nt), "{name}");
        if name == "stanford-bunny.obj" {
            assert_eq!(m.unreferenced_count(), 1_113);
        }
        if name == "alligator.obj" || name == "woody.obj" {
            assert!(m.vertices.iter().all(|v| v[2] == 0.0), "{name} is flat");
        }
        listed += 1;
    }
    // No mesh in the folder is left untested.
    let on_disk = std::fs::read_dir(&dir)
        .unwrap()
        .filter(|e| {
            let p = e.as_ref().unwrap().path();
            isect_io::Format::from_path(&p).is_ok()
        })
        .count();
    assert_eq!(on_disk, listed);
}

/// Our OBJ reader and tobj (triangulating, one index per corner) see the same triangles.
#[test]
fn obj_meshes_match_tobj() {
    let Some(dir) = common::meshes_dir() else {
        return;
    };
    for &(name, _, _) in MESHES.iter().filter(|m| m.0.ends_with(".obj")) {
        let ours = isect_io::load(dir.join(name)).unwrap();
        let opts = tobj::LoadOptions {
            triangulate: true,
            single_index: false,
            ..Default::default()
        };
        let (models, _) = tobj::load_obj(dir.join(name), &opts).unwrap();
        let mut theirs: Vec<[[f32; 3]; 3]> = Vec::new();
        for model in &models {
            let p = &model.mesh.positions;
            let corner = |i: u32| {
                let i = i as usize * 3;
                [p[i], p[i + 1], p[i + 2]]
            };
            for t in model.mesh.indices.chunks_exact(3) {
                theirs.push([corner(t[0]), corner(t[1]), corner(t[2])]);
            }
        }
        let ours: Vec<[[f32; 3]; 3]> = (0..ours.triangles.len())
            .map(|t| ours.triangle(t).unwrap())
            .collect();
        assert_eq!(ours.len(), theirs.len(), "{name}");
        assert!(ours == theirs, "{name}: triangles differ from tobj's");
    }
}

/// Loading the bunny OBJ in an optimized build should take tens of milliseconds; this only
/// guards against gross regressions (the debug test profile is much slower).
#[test]
fn bunny_load_time() {
    let Some(dir) = common::meshes_dir() else {
        return;
    };
    let path = dir.join("stanford-bunny.obj");
    let bytes = std::fs::read(&path).unwrap();
    let mut best = f64::INFINITY;
    for _ in 0..5 {
        let t = Instant::now();
        let m = isect_io::load_bytes(&bytes, isect_io::Format::Obj, "bunny").unwrap();
        best = best.min(t.elapsed().as_secs_f64() * 1e3);
        assert_eq!(m.triangles.len(), 69_451);
    }
    println!("TIMING bunny.obj parse (from memory, best of 5): {best:.1} ms");
    assert!(best < 2_000.0);
}
