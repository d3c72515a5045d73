//! Test- and bench-only access to the shared meshes through `isect_io` (a dev-dependency: the
//! library itself does no file I/O). Meshes live in `../shared/data/meshes` beside the
//! workspace, or in `$ISECT_MESHES`.
#![allow(dead_code)]

use isect::mesh::TriMesh;
use std::path::PathBuf;

/// The mesh folder, or `None` (after printing a "skip" line) when it is absent.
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

/// Reads `name` (`.obj` or `.ply`) from the mesh folder; `None` when absent or unreadable
/// (with a line saying why).
pub fn load(name: &str) -> Option<TriMesh> {
    let path = mesh_dir()?.join(name);
    match isect_io::load(&path) {
        Ok(m) => Some(m),
        Err(e) => {
            println!("skip: {e}");
            None
        }
    }
}

/// The rotation matrix of the unit quaternion `[w, x, y, z]` (for the benches' fixed random
/// orientations).
pub fn quat_matrix([w, x, y, z]: [f64; 4]) -> [[f64; 3]; 3] {
    [
        [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y - w * z),
            2.0 * (x * z + w * y),
        ],
        [
            2.0 * (x * y + w * z),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z - w * x),
        ],
        [
            2.0 * (x * z - w * y),
            2.0 * (y * z + w * x),
            1.0 - 2.0 * (x * x + y * y),
        ],
    ]
}
