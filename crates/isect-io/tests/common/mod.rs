//! Test-only writers for every format (independent of the library's readers), sample meshes
//! and a scratch directory.
#![allow(dead_code)]

use std::fmt::Write as _;
use std::path::PathBuf;

use base64::Engine as _;
use isect_io::TriMesh;

/// The shared meshes, or `None` (with the skip line printed) when they are absent.
pub fn meshes_dir() -> Option<PathBuf> {
    let dir = std::env::var_os("ISECT_MESHES")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/../../../shared/data/meshes"
            ))
        });
    if dir.join("stanford-bunny.obj").is_file() {
        Some(dir)
    } else {
        println!("skip: meshes not found at {}", dir.display());
        None
    }
}

/// A fresh scratch directory for one test.
pub fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("isect-io-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A small mesh with awkward coordinates (tiny, huge, negative, many digits), an unreferenced
/// vertex (index 5) and a degenerate triangle.
pub fn sample() -> TriMesh {
    let v = vec![
        [0.0, 0.0, 0.0],
        [1.0, 0.1, -0.3],
        [0.333_333_34, 1.0e-30, 7.0],
        [-1.0e30, 2.5, 1.0 / 3.0],
        [123_456.79, -0.000_123_4, 8.0],
        [9.0, 9.0, 9.0], // unreferenced
        [f32::MIN_POSITIVE, -f32::MAX, f32::MAX],
    ];
    let t = vec![
        [0, 1, 2],
        [0, 2, 3],
        [3, 2, 4],
        [4, 2, 6],
        [1, 1, 4],
        [6, 0, 3],
    ];
    TriMesh::new(v, t).unwrap()
}

/// What STL and welding make of `m`: corners welded by value (`-0.0` = `0.0`) and numbered in
/// order of first appearance; unreferenced vertices gone.
pub fn welded(m: &TriMesh) -> TriMesh {
    let mut vs: Vec<[f32; 3]> = Vec::new();
    let mut ts = Vec::new();
    for t in &m.triangles {
        let mut out = [0u32; 3];
        for (o, &i) in out.iter_mut().zip(t) {
            let p = m.vertices[i as usize];
            let k = match vs.iter().position(|q| *q == p) {
                Some(k) => k,
                None => {
                    vs.push(p);
                    vs.len() - 1
                }
            };
            *o = k as u32;
        }
        ts.push(out);
    }
    TriMesh::new(vs, ts).unwrap()
}

/// OBJ: alternating absolute and relative indices, with texture/normal decorations, comments,
/// groups and a continued line.
pub fn obj(m: &TriMesh) -> Vec<u8> {
    let mut s = String::from("# written by the isect-io tests\nmtllib none.mtl\no sample\n");
    for v in &m.vertices {
        writeln!(s, "v {} {} {}", v[0], v[1], v[2]).unwrap();
    }
    s.push_str("vt 0 0\nvn 0 0 1\ng part\nusemtl x\ns off\n");
    let n = m.vertices.len() as i64;
    for (k, t) in m.triangles.iter().enumerate() {
        let [a, b, c] = t.map(|i| i as i64);
        match k % 4 {
            0 => writeln!(s, "f {} {} {}", a + 1, b + 1, c + 1),
            1 => writeln!(s, "f {} {} {}", a - n, b - n, c - n),
            2 => writeln!(s, "f {}/1 {}/1/1 {}//1", a + 1, b + 1, c + 1),
            _ => writeln!(s, "f {} \\\n  {} {}", a + 1, b - n, c + 1),
        }
        .unwrap();
    }
    s.into_bytes()
}

/// PLY encodings.
#[derive(Clone, Copy, Debug)]
pub enum PlyEnc {
    Ascii,
    Le,
    Be,
}

/// PLY with float or double coordinates, an extra property per vertex, an unrelated element,
/// and triangles as a `face` list or as `tristrips` (one strip `a b c -1` per triangle).
pub fn ply(m: &TriMesh, enc: PlyEnc, double: bool, strips: bool) -> Vec<u8> {
    let fmt = match enc {
        PlyEnc::Ascii => "ascii",
        PlyEnc::Le => "binary_little_endian",
        PlyEnc::Be => "binary_big_endian",
    };
    let ct = if double { "double" } else { "float" };
    let mut h = format!(
        "ply\nformat {fmt} 1.0\ncomment isect-io test\nelement vertex {}\nproperty {ct} x\n\
         property {ct} y\nproperty {ct} z\nproperty uchar red\n",
        m.vertices.len()
    );
    h.push_str("element edge 1\nproperty int vertex1\nproperty list ushort short path\n");
    if strips {
        h.push_str("element tristrips 1\nproperty list int int vertex_indices\n");
    } else {
        writeln!(h, "element face {}", m.triangles.len()).unwrap();
        h.push_str("property list uchar int vertex_indices\nproperty float quality\n");
    }
    h.push_str("end_header\n");
    let mut out = h.into_bytes();
    let big = matches!(enc, PlyEnc::Be);
    let put = |out: &mut Vec<u8>, b: &[u8]| {
        if big {
            out.extend(b.iter().rev());
        } else {
            out.extend_from_slice(b);
        }
    };
    let strip: Vec<i32> = m
        .triangles
        .iter()
        .flat_map(|t| [t[0] as i32, t[1] as i32, t[2] as i32, -1])
        .collect();
    match enc {
        PlyEnc::Ascii => {
            let mut s = String::new();
            for v in &m.vertices {
                writeln!(s, "{} {} {} 7", v[0], v[1], v[2]).unwrap();
            }
            s.push_str("3 2 0 1\n");
            if strips {
                write!(s, "{}", strip.len()).unwrap();
                for i in &strip {
                    write!(s, " {i}").unwrap();
                }
                s.push('\n');
            } else {
                for t in &m.triangles {
                    writeln!(s, "3 {} {} {} 0.5", t[0], t[1], t[2]).unwrap();
                }
            }
            out.extend_from_slice(s.as_bytes());
        }
        PlyEnc::Le | PlyEnc::Be => {
            for v in &m.vertices {
                for c in v {
                    if double {
                        put(&mut out, &(*c as f64).to_le_bytes());
                    } else {
                        put(&mut out, &c.to_le_bytes());
                    }
                }
                out.push(7);
            }
            put(&mut out, &3i32.to_le_bytes());
            put(&mut out, &2u16.to_le_bytes());
            put(&mut out, &0i16.to_le_bytes());
            put(&mut out, &1i16.to_le_bytes());
            if strips {
                put(&mut out, &(strip.len() as i32).to_le_bytes());
                for i in &strip {
                    put(&mut out, &i.to_le_bytes());
                }
            } else {
                for t in &m.triangles {
                    out.push(3);
                    for i in t {
                        put(&mut out, &(*i as i32).to_le_bytes());
                    }
                    put(&mut out, &0.5f32.to_le_bytes());
                }
            }
        }
    }
    out
}

/// ASCII STL (several solids, unnamed and named).
pub fn stl_ascii(m: &TriMesh) -> Vec<u8> {
    let mut s = String::from("solid\n");
    for (k, t) in m.triangles.iter().enumerate() {
        if k == 2 {
            s.push_str("endsolid\nsolid second part\n");
        }
        s.push_str("  facet normal 0 0 1\n    outer loop\n");
        for &i in t {
            let v = m.vertices[i as usize];
            writeln!(s, "      vertex {:e} {} {}", v[0], v[1], v[2]).unwrap();
        }
        s.push_str("    endloop\n  endfacet\n");
    }
    s.push_str("endsolid second part\n");
    s.into_bytes()
}

/// Binary STL by the `stl_io` crate (an independent writer).
pub fn stl_binary_stl_io(m: &TriMesh) -> Vec<u8> {
    let tris: Vec<stl_io::Triangle> = m
        .triangles
        .iter()
        .map(|t| stl_io::Triangle {
            normal: stl_io::Normal::new([0.0, 0.0, 1.0]),
            vertices: t.map(|i| stl_io::Vertex::new(m.vertices[i as usize])),
        })
        .collect();
    let mut out = Vec::new();
    stl_io::write_stl(&mut out, tris.iter()).unwrap();
    out
}

/// Binary STL whose header starts with "solid" (as many exporters write).
pub fn stl_binary_solid_header(m: &TriMesh) -> Vec<u8> {
    let mut out = b"solid exported by a CAD tool".to_vec();
    out.resize(80, b' ');
    out.extend_from_slice(&(m.triangles.len() as u32).to_le_bytes());
    for t in &m.triangles {
        for f in [0.0f32, 0.0, 1.0] {
            out.extend_from_slice(&f.to_le_bytes());
        }
        for &i in t {
            for c in m.vertices[i as usize] {
                out.extend_from_slice(&c.to_le_bytes());
            }
        }
        out.extend_from_slice(&[0, 0]);
    }
    out
}

/// glTF buffer: positions (f32 VEC3), then u16 or u32 indices.
fn gltf_buffer(m: &TriMesh, u16_indices: bool) -> (Vec<u8>, usize) {
    let mut b = Vec::new();
    for v in &m.vertices {
        for c in v {
            b.extend_from_slice(&c.to_le_bytes());
        }
    }
    let pos_len = b.len();
    for t in &m.triangles {
        for &i in t {
            if u16_indices {
                b.extend_from_slice(&(i as u16).to_le_bytes());
            } else {
                b.extend_from_slice(&i.to_le_bytes());
            }
        }
    }
    while !b.len().is_multiple_of(4) {
        b.push(0);
    }
    (b, pos_len)
}

/// How the glTF buffer is stored.
#[derive(Clone, Copy, Debug)]
pub enum GltfBuf {
    /// A base64 `data:` URI.
    Embedded,
    /// A URI naming a file beside the .gltf.
    External(&'static str),
    /// GLB (the `uri` is absent and the BIN chunk holds the data).
    Glb,
}

/// The JSON of a one-mesh glTF; `node` is the node object's extra members (e.g. a transform).
pub fn gltf_json(m: &TriMesh, buf: GltfBuf, node: &str, u16_indices: bool) -> (String, Vec<u8>) {
    let (data, pos_len) = gltf_buffer(m, u16_indices);
    let idx_len = m.triangles.len() * 3 * if u16_indices { 2 } else { 4 };
    let uri = match buf {
        GltfBuf::Embedded => format!(
            r#""uri":"data:application/octet-stream;base64,{}","#,
            base64::engine::general_purpose::STANDARD.encode(&data)
        ),
        GltfBuf::External(name) => format!(r#""uri":"{name}","#),
        GltfBuf::Glb => String::new(),
    };
    let json = format!(
        r#"{{"asset":{{"version":"2.0"}},"scene":0,"scenes":[{{"nodes":[0]}}],
"nodes":[{{"mesh":0{node}}}],
"meshes":[{{"primitives":[{{"attributes":{{"POSITION":0}},"indices":1,"mode":4}}]}}],
"buffers":[{{{uri}"byteLength":{bl}}}],
"bufferViews":[{{"buffer":0,"byteOffset":0,"byteLength":{pos_len}}},
  {{"buffer":0,"byteOffset":{pos_len},"byteLength":{idx_len}}}],
"accessors":[{{"bufferView":0,"componentType":5126,"count":{nv},"type":"VEC3"}},
  {{"bufferView":1,"componentType":{ct},"count":{ni},"type":"SCALAR"}}]}}"#,
        bl = data.len(),
        nv = m.vertices.len(),
        ct = if u16_indices { 5123 } else { 5125 },
        ni = m.triangles.len() * 3,
    );
    (json, data)
}

/// A GLB container around `json` and `bin`.
pub fn glb(json: &str, bin: &[u8]) -> Vec<u8> {
    let mut j = json.as_bytes().to_vec();
    while !j.len().is_multiple_of(4) {
        j.push(b' ');
    }
    let total = 12 + 8 + j.len() + 8 + bin.len();
    let mut out = b"glTF".to_vec();
    out.extend_from_slice(&2u32.to_le_bytes());
    out.extend_from_slice(&(total as u32).to_le_bytes());
    out.extend_from_slice(&(j.len() as u32).to_le_bytes());
    out.extend_from_slice(b"JSON");
    out.extend_from_slice(&j);
    out.extend_from_slice(&(bin.len() as u32).to_le_bytes());
    out.extend_from_slice(b"BIN\0");
    out.extend_from_slice(bin);
    out
}

/// A glTF with 4 shared positions, a strip 0 1 2 3, a fan 0 1 2 3 and a line primitive
/// (skipped); node 0 has the mesh and a child node 1 that instances it again translated by
/// (0, 0, 1).
pub fn gltf_strips_fans_hierarchy() -> String {
    use base64::Engine as _;
    let mut b = Vec::new();
    for c in [0.0f32, 0., 0., 1., 0., 0., 0., 1., 0., 1., 1., 0.] {
        b.extend_from_slice(&c.to_le_bytes());
    }
    let uri = base64::engine::general_purpose::STANDARD.encode(&b);
    format!(
        r#"{{"asset":{{"version":"2.0"}},"scenes":[{{"nodes":[0]}}],
"nodes":[{{"mesh":0,"children":[1]}},{{"mesh":0,"translation":[0,0,1]}}],
"meshes":[{{"primitives":[{{"attributes":{{"POSITION":0}},"mode":5}},
  {{"attributes":{{"POSITION":0}},"mode":6}},{{"attributes":{{"POSITION":0}},"mode":1}}]}}],
"buffers":[{{"uri":"data:application/gltf-buffer;base64,{uri}","byteLength":48}}],
"bufferViews":[{{"buffer":0,"byteLength":48}}],
"accessors":[{{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3"}}]}}"#
    )
}

/// Seed files of every format for the robustness tests and the fuzz corpora.
pub fn seeds() -> Vec<(&'static str, isect_io::Format, Vec<u8>)> {
    use isect_io::Format::*;
    let m = TriMesh::new(
        vec![
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.5],
            [1.0, 1.0, -2.0],
        ],
        vec![[0, 1, 2], [2, 1, 3]],
    )
    .unwrap();
    let (gj, _) = gltf_json(&m, GltfBuf::Embedded, "", true);
    let (gb, bin) = gltf_json(&m, GltfBuf::Glb, r#","translation":[1,2,3]"#, false);
    vec![
        ("obj", Obj, obj(&m)),
        ("ply_ascii", Ply, ply(&m, PlyEnc::Ascii, false, false)),
        ("ply_le_strips", Ply, ply(&m, PlyEnc::Le, false, true)),
        ("ply_be_double", Ply, ply(&m, PlyEnc::Be, true, false)),
        ("stl_ascii", Stl, stl_ascii(&m)),
        ("stl_binary", Stl, stl_binary_solid_header(&m)),
        ("gltf_embedded", Gltf, gj.into_bytes()),
        ("glb", Gltf, glb(&gb, &bin)),
        (
            "gltf_hierarchy",
            Gltf,
            gltf_strips_fans_hierarchy().into_bytes(),
        ),
    ]
}
