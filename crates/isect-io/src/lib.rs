//! Mesh files into [`isect::mesh::TriMesh`]: OBJ, PLY (ASCII and binary, faces and triangle
//! strips), STL (ASCII and binary) and glTF/GLB.
#![deny(missing_docs)]

use std::path::{Path, PathBuf};

pub use isect::mesh::TriMesh;

/// A mesh file format.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Format {
    /// Wavefront OBJ.
    Obj,
    /// Stanford PLY, ASCII or binary.
    Ply,
    /// STL, ASCII or binary.
    Stl,
    /// glTF 2.0, `.gltf` (JSON with embedded or adjacent buffers) or `.glb`.
    Gltf,
}

/// Why a mesh file could not be loaded. The message names the file and what is wrong.
#[derive(Debug, thiserror::Error)]
#[error("{}: {what}", path.display())]
pub struct IoError {
    /// The file.
    pub path: PathBuf,
    /// What is wrong with it.
    pub what: String,
}

/// Loads a mesh, picking the format from the file's extension.
pub fn load(path: impl AsRef<Path>) -> Result<TriMesh, IoError> {
    let _ = path;
    unimplemented!("SKELETON")
}

/// Parses a mesh from bytes in `format`; `name` is used in error messages.
pub fn load_bytes(bytes: &[u8], format: Format, name: &str) -> Result<TriMesh, IoError> {
    let _ = (bytes, format, name);
    unimplemented!("SKELETON")
}
