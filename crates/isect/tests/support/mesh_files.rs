//! The shared meshes for tests, read through `isect_io` (a dev-dependency: the library itself
//! does no file I/O).
//!
//! The folder is `../shared/data/meshes` beside the workspace (that is,
//! `CARGO_MANIFEST_DIR/../../../shared/data/meshes`), or the `ISECT_MESHES` environment
//! variable when set. [`mesh_dir`] prints a "skip: meshes not found at …" line and returns
//! `None` when it is absent, so callers can return early.
#![allow(dead_code)]

use std::path::{Path, PathBuf};

/// A loaded mesh: positions and triangles (indices checked against the vertex count).
pub struct MeshData {
    /// File name, without the folder.
    pub name: String,
    /// Positions.
    pub vertices: Vec<[f32; 3]>,
    /// Triangles.
    pub triangles: Vec<[u32; 3]>,
    mesh: isect::mesh::TriMesh,
}

impl MeshData {
    /// The positions some triangle uses, each once, in index order (what a bounding volume
    /// of the mesh bounds).
    pub fn referenced(&self) -> Vec<[f32; 3]> {
        self.mesh.referenced_points()
    }
}

/// The mesh folder, or `None` (after printing a skip line naming `who`) when it is absent.
pub fn mesh_dir(who: &str) -> Option<PathBuf> {
    let dir = match std::env::var_os("ISECT_MESHES") {
        Some(d) => PathBuf::from(d),
        None => Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data/meshes"),
    };
    if dir.is_dir() {
        Some(dir)
    } else {
        println!("skip {who}: meshes not found at {}", dir.display());
        None
    }
}

/// Every `.obj` and `.ply` in the folder, sorted by name. A file that fails to load is a test
/// failure, not a silent omission.
pub fn load_all(dir: &Path) -> Vec<MeshData> {
    let mut paths: Vec<PathBuf> = std::fs::read_dir(dir)
        .map(|rd| rd.filter_map(|e| e.ok().map(|e| e.path())).collect())
        .unwrap_or_default();
    paths.retain(|p| p.extension().is_some_and(|e| e == "obj" || e == "ply"));
    paths.sort();
    paths
        .iter()
        .map(|p| load(p).unwrap_or_else(|| panic!("cannot load {}", p.display())))
        .collect()
}

/// One mesh; `None` when its extension is not `.obj`/`.ply` or it fails to load.
pub fn load(path: &Path) -> Option<MeshData> {
    if !path.extension().is_some_and(|e| e == "obj" || e == "ply") {
        return None;
    }
    let mesh = isect_io::load(path).ok()?;
    Some(MeshData {
        name: path
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default(),
        vertices: mesh.vertices.clone(),
        triangles: mesh.triangles.clone(),
        mesh,
    })
}
