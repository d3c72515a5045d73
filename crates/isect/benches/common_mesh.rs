//! Test- and bench-only mesh reading (there is no file I/O in the library): OBJ `v`/`f` lines
//! (polygons fanned, `v/vt/vn` and negative indices) and binary little-endian PLY with a
//! `face` list or `tristrips` (restart index −1). Meshes live in `../shared/data/meshes`
//! beside the workspace, or in `$ISECT_MESHES`.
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

/// Reads `name` (`.obj` or `.ply`) from the mesh folder; `None` when absent or unreadable.
pub fn load(name: &str) -> Option<TriMesh> {
    let path = mesh_dir()?.join(name);
    let bytes = match std::fs::read(&path) {
        Ok(b) => b,
        Err(e) => {
            println!("skip: cannot read {}: {e}", path.display());
            return None;
        }
    };
    let parsed = if name.ends_with(".ply") {
        parse_ply(&bytes)
    } else {
        parse_obj(&String::from_utf8_lossy(&bytes))
    };
    match parsed {
        Ok((v, t)) => TriMesh::new(v, t).ok(),
        Err(e) => {
            println!("skip: cannot parse {}: {e}", path.display());
            None
        }
    }
}

type Parsed = (Vec<[f32; 3]>, Vec<[u32; 3]>);

/// OBJ `v` and `f` lines; faces with more than three corners are fanned.
pub fn parse_obj(text: &str) -> Result<Parsed, String> {
    let mut v = Vec::new();
    let mut t = Vec::new();
    let mut poly: Vec<u32> = Vec::new();
    for line in text.lines() {
        let mut it = line.split_whitespace();
        match it.next() {
            Some("v") => {
                let mut c = [0f32; 3];
                for x in &mut c {
                    *x = it
                        .next()
                        .and_then(|s| s.parse::<f32>().ok())
                        .ok_or("bad v line")?;
                }
                v.push(c);
            }
            Some("f") => {
                poly.clear();
                for tok in it {
                    let i: i64 = tok
                        .split('/')
                        .next()
                        .and_then(|s| s.parse().ok())
                        .ok_or("bad f index")?;
                    let i = if i < 0 { v.len() as i64 + i } else { i - 1 };
                    if i < 0 {
                        return Err("f index out of range".into());
                    }
                    poly.push(i as u32);
                }
                for k in 1..poly.len().saturating_sub(1) {
                    t.push([poly[0], poly[k], poly[k + 1]]);
                }
            }
            _ => {}
        }
    }
    Ok((v, t))
}

#[derive(Clone, Copy, Debug)]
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

impl Ty {
    fn parse(s: &str) -> Result<Ty, String> {
        Ok(match s {
            "char" | "int8" => Ty::I8,
            "uchar" | "uint8" => Ty::U8,
            "short" | "int16" => Ty::I16,
            "ushort" | "uint16" => Ty::U16,
            "int" | "int32" => Ty::I32,
            "uint" | "uint32" => Ty::U32,
            "float" | "float32" => Ty::F32,
            "double" | "float64" => Ty::F64,
            _ => return Err(format!("unknown PLY type {s}")),
        })
    }
    fn size(self) -> usize {
        match self {
            Ty::I8 | Ty::U8 => 1,
            Ty::I16 | Ty::U16 => 2,
            Ty::I32 | Ty::U32 | Ty::F32 => 4,
            Ty::F64 => 8,
        }
    }
    fn read(self, b: &[u8]) -> f64 {
        match self {
            Ty::I8 => b[0] as i8 as f64,
            Ty::U8 => b[0] as f64,
            Ty::I16 => i16::from_le_bytes([b[0], b[1]]) as f64,
            Ty::U16 => u16::from_le_bytes([b[0], b[1]]) as f64,
            Ty::I32 => i32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64,
            Ty::U32 => u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64,
            Ty::F32 => f32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64,
            Ty::F64 => f64::from_le_bytes([b[0], b[1], b[2], b[3], b[4], b[5], b[6], b[7]]),
        }
    }
}

struct Prop {
    name: String,
    /// `Some(count type)` for a list property.
    list: Option<Ty>,
    ty: Ty,
}

struct Element {
    name: String,
    count: usize,
    props: Vec<Prop>,
}

/// Binary little-endian PLY: `vertex` x, y, z; `face` lists (fanned) or `tristrips`.
pub fn parse_ply(bytes: &[u8]) -> Result<Parsed, String> {
    let marker = b"end_header\n";
    let end = bytes
        .windows(marker.len())
        .position(|w| w == marker)
        .ok_or("no end_header")?
        + marker.len();
    let header = String::from_utf8_lossy(&bytes[..end]);
    let mut elements: Vec<Element> = Vec::new();
    for line in header.lines() {
        let w: Vec<&str> = line.split_whitespace().collect();
        match w.as_slice() {
            ["format", f, ..] if *f != "binary_little_endian" => {
                return Err(format!("unsupported PLY format {f}"))
            }
            ["element", name, count] => elements.push(Element {
                name: name.to_string(),
                count: count.parse().map_err(|_| "bad element count")?,
                props: Vec::new(),
            }),
            ["property", "list", ct, it, name] => elements
                .last_mut()
                .ok_or("property before element")?
                .props
                .push(Prop {
                    name: name.to_string(),
                    list: Some(Ty::parse(ct)?),
                    ty: Ty::parse(it)?,
                }),
            ["property", ty, name] => elements
                .last_mut()
                .ok_or("property before element")?
                .props
                .push(Prop {
                    name: name.to_string(),
                    list: None,
                    ty: Ty::parse(ty)?,
                }),
            _ => {}
        }
    }
    let mut pos = end;
    let mut take = |n: usize| -> Result<&[u8], String> {
        let s = bytes.get(pos..pos + n).ok_or("PLY body truncated")?;
        pos += n;
        Ok(s)
    };
    let mut v: Vec<[f32; 3]> = Vec::new();
    let mut t: Vec<[u32; 3]> = Vec::new();
    let mut list: Vec<i64> = Vec::new();
    for el in &elements {
        for _ in 0..el.count {
            let mut xyz = [0f32; 3];
            for p in &el.props {
                match p.list {
                    None => {
                        let x = p.ty.read(take(p.ty.size())?);
                        match p.name.as_str() {
                            "x" => xyz[0] = x as f32,
                            "y" => xyz[1] = x as f32,
                            "z" => xyz[2] = x as f32,
                            _ => {}
                        }
                    }
                    Some(ct) => {
                        let k = ct.read(take(ct.size())?) as usize;
                        list.clear();
                        for _ in 0..k {
                            list.push(p.ty.read(take(p.ty.size())?) as i64);
                        }
                        if p.name != "vertex_indices" && p.name != "vertex_index" {
                            continue;
                        }
                        if el.name == "face" {
                            for j in 1..list.len().saturating_sub(1) {
                                t.push([list[0] as u32, list[j] as u32, list[j + 1] as u32]);
                            }
                        } else if el.name == "tristrips" {
                            strips(&list, &mut t);
                        }
                    }
                }
            }
            if el.name == "vertex" {
                v.push(xyz);
            }
        }
    }
    Ok((v, t))
}

/// Triangles of strips separated by −1, alternating orientation, degenerate ones skipped.
fn strips(list: &[i64], t: &mut Vec<[u32; 3]>) {
    for strip in list.split(|&i| i < 0) {
        for j in 2..strip.len() {
            let (a, b, c) = (strip[j - 2], strip[j - 1], strip[j]);
            if a == b || b == c || a == c {
                continue;
            }
            let tri = if j % 2 == 0 { [a, b, c] } else { [b, a, c] };
            t.push(tri.map(|x| x as u32));
        }
    }
}
