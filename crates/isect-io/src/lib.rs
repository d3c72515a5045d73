//! Mesh files into [`isect::mesh::TriMesh`]: OBJ, PLY (ASCII and binary, faces and triangle
//! strips), STL (ASCII and binary) and glTF/GLB.
//!
//! Every loader returns an indexed triangle mesh, or an [`IoError`] that names the file and
//! says what is wrong with it. No input — corrupt, truncated or deliberately hostile — makes a
//! loader panic, and no loader returns part of a file: either every element the file declares
//! was read and checked, or the load fails. The fuzz targets in `fuzz/` (`load_obj`,
//! `load_ply`, `load_stl`, `load_gltf`) and the property tests in `tests/` exercise this.
//!
//! # What every format shares
//! - Polygons with more than three corners are split into a triangle fan around their first
//!   corner: `(c0, c1, c2), (c0, c2, c3), …`. Non-planar or non-convex polygons are therefore
//!   triangulated naively, as most loaders do.
//! - Degenerate triangles (a repeated index, or zero area) from explicit face lists are kept:
//!   [`TriMesh`] keeps them too and leaves the decision to the caller. Only triangles that come
//!   out of *strip or fan conversion* with a repeated index are dropped, because strips use them
//!   as restarts/stitches and they were never meant as triangles (see [`Format::Ply`] and
//!   [`Format::Gltf`]).
//! - Vertices that no triangle uses are kept (OBJ, PLY) where the file stores an explicit vertex
//!   list, so the mesh's vertex count matches the file; bounding volumes skip them
//!   ([`TriMesh::referenced_points`]).
//! - Coordinates are stored as `f32`. Values the file stores in double precision are rounded to
//!   nearest; a coordinate that is NaN, infinite, or overflows `f32` is an error.
//! - A file that is empty, or that holds no triangle at all, is an error (an empty mesh almost
//!   always means a loader silently failed to understand the file).
//! - Header counts are never trusted for allocation: memory grows with the data actually
//!   present, so a header claiming 2^40 faces fails fast with a message instead of aborting.
#![deny(missing_docs)]

use std::path::{Path, PathBuf};

pub use isect::mesh::TriMesh;

mod gltf_fmt;
mod obj;
mod ply;
mod stl;
mod text;

/// A mesh file format.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Format {
    /// Wavefront OBJ.
    ///
    /// Reads `v` (the first three numbers; a `w` or per-vertex colour after them is ignored)
    /// and `f` (corners `v`, `v/vt`, `v//vn`, `v/vt/vn`; only the position index is used).
    /// Indices are 1-based; negative indices count back from the last vertex defined so far.
    /// An index of 0, or one naming a vertex not yet defined (OBJ has no forward references),
    /// is an error. Lines ending in `\` continue on the next line. Every other statement
    /// (`vt`, `vn`, `o`, `g`, `s`, `usemtl`, `mtllib`, `l`, `p`, …) is ignored; groups and
    /// objects all go into the one mesh, sharing the file's single vertex list. Vertex indices
    /// in the result are the file's, minus one.
    ///
    /// OBJ declares no counts, so a file cut short exactly at a line break reads as a valid,
    /// shorter file; every other format detects truncation.
    Obj,
    /// Stanford PLY, ASCII or binary (little or big endian).
    ///
    /// Needs an element `vertex` with scalar properties `x`, `y`, `z` (any numeric type), and
    /// triangles from an element `face` with a list property `vertex_indices` (or
    /// `vertex_index`), from an element `tristrips` with a list property `vertex_indices`, or
    /// both. Any other element or property is read past and ignored. In a strip list, `-1`
    /// restarts the strip, and strip triangles with a repeated index are dropped (they are
    /// restarts/stitches, not triangles); odd triangles of a strip are flipped so that every
    /// triangle keeps the strip's winding. A face with fewer than three corners, a negative
    /// index (other than a strip's `-1`), an index past the last vertex, missing or extra data,
    /// and a float-typed index list are errors. In an ASCII file every element instance is one
    /// line (blank lines are skipped), and a line with too few or too many values is an error.
    /// Only ASCII whitespace may follow the last element.
    Ply,
    /// STL, ASCII or binary.
    ///
    /// A file is binary when its length is exactly `84 + 50 × n` for the triangle count `n` in
    /// bytes 80..84 — even if its header starts with `solid`, as many binary exporters write —
    /// and ASCII otherwise when it starts with `solid`. STL stores each triangle's three corners
    /// separately; corners with identical coordinates (`-0.0` and `0.0` are identical) are
    /// welded into one vertex, numbered in order of first appearance, so the result is indexed.
    /// Facet normals and the binary attribute bytes are ignored. An ASCII file may hold several
    /// `solid … endsolid` blocks; their triangles are concatenated.
    Stl,
    /// glTF 2.0, `.gltf` (JSON with embedded or adjacent buffers) or `.glb`.
    ///
    /// Buffers come from the GLB `BIN` chunk, from base64 `data:` URIs, or (only through
    /// [`load`], which knows the file's directory) from files relative to the `.gltf` file;
    /// [`load_bytes`] never touches the file system and reports an external buffer as an
    /// error. The meshes instanced by the scene graph of the default scene (the first scene if
    /// none is marked default) are loaded with **node transforms applied** (matrix or TRS,
    /// composed down the hierarchy, evaluated in `f64`, then rounded to `f32`); a node whose
    /// transform mirrors (negative determinant) has its triangles' winding reversed so they
    /// stay counter-clockwise seen from outside. A file without scenes loads every mesh once
    /// with the identity transform. Each instance appends its own copy of the vertices.
    ///
    /// Primitives of mode `TRIANGLES` are read as they are; `TRIANGLE_STRIP` and
    /// `TRIANGLE_FAN` are converted, dropping converted triangles with a repeated index;
    /// `POINTS` and `LINE*` primitives hold no triangles and are skipped. `POSITION` must be a
    /// `VEC3` of `FLOAT`; indices `SCALAR` unsigned byte/short/int. Sparse accessors,
    /// accessors without a buffer view, morph targets and skinning are not applied (the first
    /// two are errors, the last two are ignored). A node visited twice (a cycle, or a child
    /// shared by two parents, both invalid glTF) is an error.
    Gltf,
}

impl Format {
    /// The format a file extension names (case-insensitive): `obj`, `ply`, `stl`, `gltf` or
    /// `glb`. `None` for anything else.
    pub fn from_extension(ext: &str) -> Option<Format> {
        match ext.to_ascii_lowercase().as_str() {
            "obj" => Some(Format::Obj),
            "ply" => Some(Format::Ply),
            "stl" => Some(Format::Stl),
            "gltf" | "glb" => Some(Format::Gltf),
            _ => None,
        }
    }

    /// The format of `path`, from its extension.
    pub fn from_path(path: impl AsRef<Path>) -> Result<Format, IoError> {
        let path = path.as_ref();
        let ext = path.extension().and_then(|e| e.to_str());
        match ext.and_then(Format::from_extension) {
            Some(f) => Ok(f),
            None => Err(IoError::new(
                path,
                match ext {
                    Some(e) => format!(
                        "unknown extension '.{e}' (expected .obj, .ply, .stl, .gltf or .glb)"
                    ),
                    None => "no file extension to tell the format by (expected .obj, .ply, \
                             .stl, .gltf or .glb)"
                        .to_string(),
                },
            )),
        }
    }
}

/// Why a mesh file could not be loaded. The message names the file and what is wrong.
#[derive(Debug, thiserror::Error)]
#[error("{}: {what}", path.display())]
pub struct IoError {
    /// The file.
    pub path: PathBuf,
    /// What is wrong with it.
    pub what: String,
    /// The operating-system error, when the file itself could not be read (missing,
    /// a directory, no permission); `None` when it was read but is not a valid mesh.
    #[source]
    io: Option<std::io::Error>,
}

impl IoError {
    fn new(path: &Path, what: impl Into<String>) -> Self {
        IoError {
            path: path.to_path_buf(),
            what: what.into(),
            io: None,
        }
    }

    /// The kind of operating-system error when the file could not be read at all
    /// (`NotFound`, `PermissionDenied`, `IsADirectory`, ...); `None` when the file was read
    /// but its contents are not a valid mesh (or an external glTF buffer is missing, which
    /// is a fault of the mesh, not of the path asked for).
    pub fn io_kind(&self) -> Option<std::io::ErrorKind> {
        self.io.as_ref().map(std::io::Error::kind)
    }
}

/// Loads a mesh, picking the format from the file's extension (see [`Format::from_path`]).
///
/// External glTF buffers are resolved relative to the file's directory.
pub fn load(path: impl AsRef<Path>) -> Result<TriMesh, IoError> {
    let path = path.as_ref();
    let format = Format::from_path(path)?;
    load_with_format(path, format)
}

/// Loads a mesh from `path` in `format`, whatever the file's extension.
pub fn load_with_format(path: impl AsRef<Path>, format: Format) -> Result<TriMesh, IoError> {
    let path = path.as_ref();
    let bytes = std::fs::read(path).map_err(|e| IoError {
        what: format!("cannot read the file: {e}"),
        path: path.to_path_buf(),
        io: Some(e),
    })?;
    let dir = path.parent().map(Path::to_path_buf);
    parse(&bytes, format, dir.as_deref()).map_err(|what| IoError::new(path, what))
}

/// Parses a mesh from bytes in `format`; `name` is used in error messages.
///
/// Never reads files: a glTF that refers to an external buffer is an error here (use
/// [`load`]).
pub fn load_bytes(bytes: &[u8], format: Format, name: &str) -> Result<TriMesh, IoError> {
    parse(bytes, format, None).map_err(|what| IoError::new(Path::new(name), what))
}

/// What a format parser returns: positions and triangles, before the shared final checks.
type Parsed = (Vec<[f32; 3]>, Vec<[u32; 3]>);

/// Dispatch; errors are the "what" part of an [`IoError`].
fn parse(bytes: &[u8], format: Format, dir: Option<&Path>) -> Result<TriMesh, String> {
    if bytes.is_empty() {
        return Err("empty file".to_string());
    }
    let (vertices, triangles) = match format {
        Format::Obj => obj::parse(bytes)?,
        Format::Ply => ply::parse(bytes)?,
        Format::Stl => stl::parse(bytes)?,
        Format::Gltf => gltf_fmt::parse(bytes, dir)?,
    };
    finish(vertices, triangles)
}

/// The final checks every format shares: at least one triangle, finite coordinates, indices in
/// range (the parsers check indices themselves with better messages; this is the backstop).
fn finish(vertices: Vec<[f32; 3]>, triangles: Vec<[u32; 3]>) -> Result<TriMesh, String> {
    if triangles.is_empty() {
        return Err(format!(
            "no triangles in the file ({} vertices, no faces)",
            vertices.len()
        ));
    }
    TriMesh::new(vertices, triangles).map_err(|e| e.to_string())
}

/// Appends the fan triangulation of `poly` (already validated indices) to `out`.
fn push_fan(poly: &[u32], out: &mut Vec<[u32; 3]>) {
    if let Some((&first, rest)) = poly.split_first() {
        for pair in rest.windows(2) {
            out.push([first, pair[0], pair[1]]);
        }
    }
}

/// Appends the triangles of one strip (no restart markers inside), dropping triangles with a
/// repeated index and flipping every odd one so all keep the strip's orientation.
fn push_strip(strip: &[u32], out: &mut Vec<[u32; 3]>) {
    for (i, w) in strip.windows(3).enumerate() {
        let (a, b, c) = (w[0], w[1], w[2]);
        if a == b || b == c || a == c {
            continue;
        }
        out.push(if i % 2 == 0 { [a, b, c] } else { [b, a, c] });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fan_and_strip() {
        let mut t = Vec::new();
        push_fan(&[0, 1, 2, 3, 4], &mut t);
        assert_eq!(t, vec![[0, 1, 2], [0, 2, 3], [0, 3, 4]]);
        t.clear();
        push_strip(&[0, 1, 2, 3, 3, 4], &mut t);
        // (0,1,2), (2,1,3) flipped, (2,3,3) and (3,3,4) dropped.
        assert_eq!(t, vec![[0, 1, 2], [2, 1, 3]]);
    }

    #[test]
    fn extensions() {
        assert_eq!(Format::from_extension("GLB"), Some(Format::Gltf));
        assert!(Format::from_path("a/b.xyz")
            .unwrap_err()
            .to_string()
            .contains("b.xyz"));
        assert!(Format::from_path("noext").is_err());
    }
}
