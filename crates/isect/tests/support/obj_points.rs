//! The shared meshes for the OBB tests and bench, read through `isect_io`; it returns the
//! vertices the faces reference (a mesh's bounding volume bounds its referenced vertices only).
#![allow(dead_code)]

use std::path::PathBuf;

/// Where the shared meshes are: `$ISECT_MESHES`, else `../shared/data/meshes` beside the
/// workspace. `None` (after printing a skip line) when absent.
pub fn mesh_dir() -> Option<PathBuf> {
    let dir = std::env::var_os("ISECT_MESHES")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/../../../shared/data/meshes"
            ))
        });
    if dir.is_dir() {
        Some(dir)
    } else {
        println!("skip: meshes not found at {}", dir.display());
        None
    }
}

/// The OBJ and PLY meshes of the shared set, by file name, sorted.
pub fn mesh_files() -> Vec<PathBuf> {
    let Some(dir) = mesh_dir() else {
        return vec![];
    };
    let mut v: Vec<PathBuf> = std::fs::read_dir(&dir)
        .map(|rd| {
            rd.filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| p.extension().is_some_and(|e| e == "obj" || e == "ply"))
                .collect()
        })
        .unwrap_or_default();
    v.sort();
    v
}

/// The referenced vertices of an OBJ or PLY file, in index order (as `f32` values widened to
/// `f64`), read through `isect_io`. Panics (a test failure) when the file does not load.
pub fn referenced_points(path: &std::path::Path) -> Vec<[f64; 3]> {
    let mesh = isect_io::load(path).unwrap_or_else(|e| panic!("{e}"));
    mesh.referenced_points()
        .into_iter()
        .map(|v| [v[0] as f64, v[1] as f64, v[2] as f64])
        .collect()
}
