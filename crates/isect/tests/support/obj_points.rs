//! A test-only mesh reader for the OBB tests and bench: OBJ `v` and `f` lines, and binary
//! little-endian PLY with `vertex` (x, y, z among scalar properties) and `face` or
//! `tristrips` lists; it returns the vertices the faces reference (a mesh's bounding volume
//! bounds its referenced vertices only).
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

/// The referenced vertices of an OBJ or PLY file, in file order (as `f32` values widened to
/// `f64`).
pub fn referenced_points(path: &std::path::Path) -> Vec<[f64; 3]> {
    if path.extension().is_some_and(|e| e == "ply") {
        return ply_points(path);
    }
    let text = std::fs::read_to_string(path).expect("read obj");
    let mut verts: Vec<[f32; 3]> = Vec::new();
    let mut used: Vec<bool> = Vec::new();
    for line in text.lines() {
        let mut it = line.split_whitespace();
        match it.next() {
            Some("v") => {
                let c: Vec<f32> = it.take(3).map(|t| t.parse().unwrap_or(0.0)).collect();
                if c.len() == 3 {
                    verts.push([c[0], c[1], c[2]]);
                    used.push(false);
                }
            }
            Some("f") => {
                for t in it {
                    let first = t.split('/').next().unwrap_or("");
                    if let Ok(k) = first.parse::<i64>() {
                        let idx = if k > 0 { k - 1 } else { verts.len() as i64 + k };
                        if idx >= 0 && (idx as usize) < used.len() {
                            used[idx as usize] = true;
                        }
                    }
                }
            }
            _ => {}
        }
    }
    verts
        .iter()
        .zip(used)
        .filter(|(_, u)| *u)
        .map(|(v, _)| [v[0] as f64, v[1] as f64, v[2] as f64])
        .collect()
}

fn scalar_size(t: &str) -> usize {
    match t {
        "char" | "uchar" | "int8" | "uint8" => 1,
        "short" | "ushort" | "int16" | "uint16" => 2,
        "int" | "uint" | "float" | "int32" | "uint32" | "float32" => 4,
        "double" | "float64" => 8,
        _ => panic!("ply: unknown type {t}"),
    }
}

fn read_scalar(b: &[u8], t: &str) -> f64 {
    match t {
        "char" | "int8" => b[0] as i8 as f64,
        "uchar" | "uint8" => b[0] as f64,
        "short" | "int16" => i16::from_le_bytes([b[0], b[1]]) as f64,
        "ushort" | "uint16" => u16::from_le_bytes([b[0], b[1]]) as f64,
        "int" | "int32" => i32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64,
        "uint" | "uint32" => u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64,
        "float" | "float32" => f32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64,
        "double" | "float64" => f64::from_le_bytes(b[..8].try_into().unwrap()),
        _ => panic!("ply: unknown type {t}"),
    }
}

/// Binary little-endian PLY: vertices, then face lists or triangle strips (−1 restarts a
/// strip); the referenced vertices.
fn ply_points(path: &std::path::Path) -> Vec<[f64; 3]> {
    let data = std::fs::read(path).expect("read ply");
    let end = data
        .windows(11)
        .position(|w| w == b"end_header\n")
        .expect("ply header")
        + 11;
    let header = std::str::from_utf8(&data[..end]).expect("ply header text");
    assert!(
        header.contains("binary_little_endian"),
        "ply: binary little-endian only"
    );
    // (element name, count, properties: (name, type) or list (count type, item type))
    struct El {
        name: String,
        count: usize,
        props: Vec<(String, String, Option<String>)>,
    }
    let mut els: Vec<El> = Vec::new();
    for line in header.lines() {
        let t: Vec<&str> = line.split_whitespace().collect();
        match t.first().copied() {
            Some("element") => els.push(El {
                name: t[1].to_string(),
                count: t[2].parse().unwrap(),
                props: vec![],
            }),
            Some("property") => {
                let el = els.last_mut().unwrap();
                if t[1] == "list" {
                    el.props
                        .push((t[4].to_string(), t[2].to_string(), Some(t[3].to_string())));
                } else {
                    el.props.push((t[2].to_string(), t[1].to_string(), None));
                }
            }
            _ => {}
        }
    }
    let mut pos = end;
    let mut verts: Vec<[f32; 3]> = Vec::new();
    let mut used: Vec<bool> = Vec::new();
    for el in &els {
        for _ in 0..el.count {
            let mut xyz = [0f32; 3];
            for (name, ty, item) in &el.props {
                match item {
                    None => {
                        let v = read_scalar(&data[pos..], ty);
                        pos += scalar_size(ty);
                        match name.as_str() {
                            "x" => xyz[0] = v as f32,
                            "y" => xyz[1] = v as f32,
                            "z" => xyz[2] = v as f32,
                            _ => {}
                        }
                    }
                    Some(it) => {
                        let n = read_scalar(&data[pos..], ty) as usize;
                        pos += scalar_size(ty);
                        for _ in 0..n {
                            let k = read_scalar(&data[pos..], it);
                            pos += scalar_size(it);
                            if k >= 0.0 && (k as usize) < used.len() {
                                used[k as usize] = true;
                            }
                        }
                    }
                }
            }
            if el.name == "vertex" {
                verts.push(xyz);
                used.push(false);
            }
        }
    }
    verts
        .iter()
        .zip(used)
        .filter(|(_, u)| *u)
        .map(|(v, _)| [v[0] as f64, v[1] as f64, v[2] as f64])
        .collect()
}
