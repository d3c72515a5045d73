//! A tiny test-only reader for the shared meshes: OBJ (`v` and `f` lines; faces fanned into
//! triangles; `a/b/c` and negative indices) and PLY (ASCII or binary little-endian; vertex
//! coordinates `x y z` of any scalar type first; `face` lists and `tristrips` lists).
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
}

impl MeshData {
    /// The positions some triangle uses, each once, in index order (what a bounding volume
    /// of the mesh bounds).
    pub fn referenced(&self) -> Vec<[f32; 3]> {
        let mut used = vec![false; self.vertices.len()];
        for t in &self.triangles {
            for &i in t {
                used[i as usize] = true;
            }
        }
        self.vertices
            .iter()
            .zip(used)
            .filter_map(|(v, u)| u.then_some(*v))
            .collect()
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

/// Every `.obj` and `.ply` in the folder that loads, sorted by name.
pub fn load_all(dir: &Path) -> Vec<MeshData> {
    let mut paths: Vec<PathBuf> = std::fs::read_dir(dir)
        .map(|rd| rd.filter_map(|e| e.ok().map(|e| e.path())).collect())
        .unwrap_or_default();
    paths.sort();
    paths.iter().filter_map(|p| load(p)).collect()
}

/// One mesh by extension (`.obj` or `.ply`); `None` when unreadable or malformed.
pub fn load(path: &Path) -> Option<MeshData> {
    match path.extension()?.to_str()? {
        "obj" => load_obj(path),
        "ply" => load_ply(path),
        _ => None,
    }
}

fn name_of(path: &Path) -> String {
    path.file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default()
}

/// OBJ: `v x y z [w]` and `f i j k …` (polygons fanned; `i/t/n` forms; negative indices count
/// from the end).
pub fn load_obj(path: &Path) -> Option<MeshData> {
    let text = std::fs::read_to_string(path).ok()?;
    let (mut v, mut f) = (Vec::new(), Vec::new());
    for line in text.lines() {
        let mut it = line.split_whitespace();
        match it.next() {
            Some("v") => {
                let c: Vec<f32> = it.take(3).map(|s| s.parse().ok()).collect::<Option<_>>()?;
                if c.len() != 3 {
                    return None;
                }
                v.push([c[0], c[1], c[2]]);
            }
            Some("f") => {
                let n = v.len() as i64;
                let idx: Vec<u32> = it
                    .map(|s| {
                        let i: i64 = s.split('/').next()?.parse().ok()?;
                        let i = if i < 0 { n + i } else { i - 1 };
                        (0..n).contains(&i).then_some(i as u32)
                    })
                    .collect::<Option<_>>()?;
                for k in 1..idx.len().saturating_sub(1) {
                    f.push([idx[0], idx[k], idx[k + 1]]);
                }
            }
            _ => {}
        }
    }
    Some(MeshData {
        name: name_of(path),
        vertices: v,
        triangles: f,
    })
}

#[derive(Clone, Copy)]
enum Ty {
    I8,
    U8,
    I16,
    U16,
    I32,
    U32,
    F32,
    F64,
}

fn ty(s: &str) -> Option<Ty> {
    Some(match s {
        "char" | "int8" => Ty::I8,
        "uchar" | "uint8" => Ty::U8,
        "short" | "int16" => Ty::I16,
        "ushort" | "uint16" => Ty::U16,
        "int" | "int32" => Ty::I32,
        "uint" | "uint32" => Ty::U32,
        "float" | "float32" => Ty::F32,
        "double" | "float64" => Ty::F64,
        _ => return None,
    })
}

fn size(t: Ty) -> usize {
    match t {
        Ty::I8 | Ty::U8 => 1,
        Ty::I16 | Ty::U16 => 2,
        Ty::I32 | Ty::U32 | Ty::F32 => 4,
        Ty::F64 => 8,
    }
}

/// Reads one binary little-endian scalar as f64.
fn read(data: &[u8], pos: &mut usize, t: Ty) -> Option<f64> {
    let b = data.get(*pos..*pos + size(t))?;
    *pos += size(t);
    Some(match t {
        Ty::I8 => b[0] as i8 as f64,
        Ty::U8 => b[0] as f64,
        Ty::I16 => i16::from_le_bytes(b.try_into().ok()?) as f64,
        Ty::U16 => u16::from_le_bytes(b.try_into().ok()?) as f64,
        Ty::I32 => i32::from_le_bytes(b.try_into().ok()?) as f64,
        Ty::U32 => u32::from_le_bytes(b.try_into().ok()?) as f64,
        Ty::F32 => f32::from_le_bytes(b.try_into().ok()?) as f64,
        Ty::F64 => f64::from_le_bytes(b.try_into().ok()?),
    })
}

enum Prop {
    Scalar(String, Ty),
    List(String, Ty, Ty),
}

struct Element {
    name: String,
    count: usize,
    props: Vec<Prop>,
}

/// PLY: ASCII or binary little-endian; `vertex` with `x y z`; `face` (polygons, fanned) and
/// `tristrips` (strips with `-1` restarts, alternating orientation).
pub fn load_ply(path: &Path) -> Option<MeshData> {
    let data = std::fs::read(path).ok()?;
    let end = data.windows(10).position(|w| w == b"end_header")?;
    let body_start = end + data[end..].iter().position(|&b| b == b'\n')? + 1;
    let header = std::str::from_utf8(&data[..end]).ok()?;
    let mut binary = false;
    let mut elems: Vec<Element> = Vec::new();
    for line in header.lines() {
        let w: Vec<&str> = line.split_whitespace().collect();
        match w.as_slice() {
            ["format", "binary_little_endian", ..] => binary = true,
            ["format", "ascii", ..] => binary = false,
            ["format", ..] => return None,
            ["element", name, n] => elems.push(Element {
                name: name.to_string(),
                count: n.parse().ok()?,
                props: Vec::new(),
            }),
            ["property", "list", ct, it, name] => {
                elems
                    .last_mut()?
                    .props
                    .push(Prop::List(name.to_string(), ty(ct)?, ty(it)?))
            }
            ["property", t, name] => elems
                .last_mut()?
                .props
                .push(Prop::Scalar(name.to_string(), ty(t)?)),
            _ => {}
        }
    }
    let mut v: Vec<[f32; 3]> = Vec::new();
    let mut f: Vec<[u32; 3]> = Vec::new();
    let mut pos = body_start;
    let text = if binary {
        None
    } else {
        Some(std::str::from_utf8(&data[body_start..]).ok()?)
    };
    let mut tokens = text.map(|t| t.split_whitespace());
    let mut next = |pos: &mut usize, t: Ty| -> Option<f64> {
        match tokens.as_mut() {
            Some(it) => it.next()?.parse().ok(),
            None => read(&data, pos, t),
        }
    };
    for el in &elems {
        for _ in 0..el.count {
            let mut xyz = [0.0f32; 3];
            for p in &el.props {
                match p {
                    Prop::Scalar(name, t) => {
                        let x = next(&mut pos, *t)?;
                        match name.as_str() {
                            "x" => xyz[0] = x as f32,
                            "y" => xyz[1] = x as f32,
                            "z" => xyz[2] = x as f32,
                            _ => {}
                        }
                    }
                    Prop::List(name, ct, it) => {
                        let n = next(&mut pos, *ct)? as usize;
                        let mut idx = Vec::with_capacity(n);
                        for _ in 0..n {
                            idx.push(next(&mut pos, *it)? as i64);
                        }
                        if name != "vertex_indices" && name != "vertex_index" {
                            continue;
                        }
                        if el.name == "face" {
                            for k in 1..n.saturating_sub(1) {
                                f.push([idx[0] as u32, idx[k] as u32, idx[k + 1] as u32]);
                            }
                        } else if el.name == "tristrips" {
                            for strip in idx.split(|&i| i < 0) {
                                for k in 0..strip.len().saturating_sub(2) {
                                    let (a, b, c) = (strip[k], strip[k + 1], strip[k + 2]);
                                    if a == b || b == c || a == c {
                                        continue;
                                    }
                                    let t = if k % 2 == 0 { [a, b, c] } else { [b, a, c] };
                                    f.push(t.map(|i| i as u32));
                                }
                            }
                        }
                    }
                }
            }
            if el.name == "vertex" {
                v.push(xyz);
            }
        }
    }
    if f.iter().any(|t| t.iter().any(|&i| i as usize >= v.len())) {
        return None;
    }
    Some(MeshData {
        name: name_of(path),
        vertices: v,
        triangles: f,
    })
}
