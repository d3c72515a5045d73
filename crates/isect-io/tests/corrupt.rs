//! Hand-made corrupt, truncated and hostile files: every one is an error whose message names
//! the file (and says what is wrong), never a panic and never a partial mesh.
mod common;

use common::{GltfBuf, PlyEnc};
use isect_io::{load, Format, TriMesh};

fn tri() -> TriMesh {
    TriMesh::new(
        vec![
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [1.0, 1.0, 0.0],
        ],
        vec![[0, 1, 2], [2, 1, 3]],
    )
    .unwrap()
}

fn ply_header(fmt: &str, nv: &str, nf: &str) -> String {
    format!(
        "ply\nformat {fmt} 1.0\nelement vertex {nv}\nproperty float x\nproperty float y\n\
         property float z\nelement face {nf}\nproperty list uchar int vertex_indices\nend_header\n"
    )
}

fn le_f32s(v: &[f32]) -> Vec<u8> {
    v.iter().flat_map(|f| f.to_le_bytes()).collect()
}

/// (file name, bytes, a phrase the message must contain).
fn cases() -> Vec<(String, Vec<u8>, &'static str)> {
    let m = tri();
    let mut c: Vec<(String, Vec<u8>, &'static str)> = Vec::new();
    let mut add = |name: &str, bytes: Vec<u8>, phrase: &'static str| {
        c.push((name.to_string(), bytes, phrase))
    };
    // Every format: empty file.
    for ext in ["obj", "ply", "stl", "gltf", "glb"] {
        add(&format!("empty.{ext}"), Vec::new(), "empty file");
    }
    // OBJ.
    let v3 = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    add(
        "obj_two_coords.obj",
        b"v 0 0\nf 1 1 1\n".to_vec(),
        "needs 3 coordinates",
    );
    add(
        "obj_nan.obj",
        format!("{v3}v 0 nan 0\nf 1 2 3\n").into_bytes(),
        "NaN",
    );
    add(
        "obj_inf.obj",
        format!("{v3}v 0 1e39 0\nf 1 2 3\n").into_bytes(),
        "beyond the f32",
    );
    add(
        "obj_word.obj",
        format!("{v3}v 0 zero 0\nf 1 2 3\n").into_bytes(),
        "not a number",
    );
    add(
        "obj_range.obj",
        format!("{v3}f 1 2 4\n").into_bytes(),
        "only 3 vertices",
    );
    add(
        "obj_zero.obj",
        format!("{v3}f 0 1 2\n").into_bytes(),
        "index 0",
    );
    add(
        "obj_relative.obj",
        format!("{v3}f -1 -2 -4\n").into_bytes(),
        "before the first",
    );
    add(
        "obj_forward.obj",
        format!("{v3}f 1 2 4\nv 1 1 1\n").into_bytes(),
        "so far",
    );
    add(
        "obj_two_corners.obj",
        format!("{v3}f 1 2\n").into_bytes(),
        "at least 3 corners",
    );
    add(
        "obj_bad_corner.obj",
        format!("{v3}f 1 2 3/x\n").into_bytes(),
        "v/vt/vn",
    );
    add(
        "obj_huge_index.obj",
        format!("{v3}f 1 2 99999999999999999999\n").into_bytes(),
        "not an integer",
    );
    add("obj_no_faces.obj", v3.as_bytes().to_vec(), "no triangles");
    add(
        "obj_binary.obj",
        vec![0u8, 159, 146, 150, 255, 10, 1, 2],
        "no triangles",
    );
    // PLY.
    let good_le = common::ply(&m, PlyEnc::Le, false, false);
    add(
        "ply_truncated.ply",
        good_le[..good_le.len() - 7].to_vec(),
        "ends early",
    );
    add(
        "ply_trailing.ply",
        [&good_le[..], b"garbage"].concat(),
        "after the last element",
    );
    let mut h = ply_header("binary_little_endian", "3", "1099511627776").into_bytes();
    h.extend(le_f32s(&[0., 0., 0., 1., 0., 0., 0., 1., 0.]));
    h.extend([3, 0, 0, 0, 0, 1, 0, 0, 0, 2, 0, 0, 0]);
    add("ply_2e40_faces.ply", h, "1099511627776");
    let mut h = ply_header("binary_little_endian", "18446744073709551615", "1").into_bytes();
    h.extend([0; 64]);
    add("ply_u64_vertices.ply", h, "more than 2^64");
    let mut h = ply_header("binary_little_endian", "3", "1").into_bytes();
    h.extend(le_f32s(&[0., 0., 0., 1., 0., 0., 0., 1., 0.]));
    h.extend([3, 0, 0, 0, 0, 1, 0, 0, 0, 3, 0, 0, 0]);
    add("ply_range.ply", h, "the file has 3 vertices");
    let mut h = ply_header("binary_little_endian", "3", "1").into_bytes();
    h.extend(le_f32s(&[0., 0., 0., 1., 0., 0., 0., 1., 0.]));
    h.extend([3, 0, 0, 0, 0, 1, 0, 0, 0, 0xfe, 0xff, 0xff, 0xff]);
    add("ply_negative.ply", h, "is -2");
    let mut h = ply_header("binary_big_endian", "3", "1").into_bytes();
    h.extend([0x7f, 0xc0, 0, 0]);
    h.extend([0; 32]);
    h.extend([3, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 2]);
    add("ply_nan.ply", h, "NaN");
    add(
        "ply_two_corners.ply",
        format!(
            "{}0 0 0\n1 0 0\n0 1 0\n2 0 1\n",
            ply_header("ascii", "3", "1")
        )
        .into_bytes(),
        "at least 3 corners",
    );
    add(
        "ply_short_line.ply",
        format!(
            "{}0 0 0\n1 0\n0 1 0\n3 0 1 2\n",
            ply_header("ascii", "3", "1")
        )
        .into_bytes(),
        "line 2 of the data has fewer values",
    );
    add(
        "ply_ascii_word.ply",
        format!(
            "{}0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n",
            ply_header("ascii", "3", "1")
        )
        .into_bytes(),
        "not a number",
    );
    add(
        "ply_ascii_inf.ply",
        format!(
            "{}0 0 0\n1 inf 0\n0 1 0\n3 0 1 2\n",
            ply_header("ascii", "3", "1")
        )
        .into_bytes(),
        "infinite",
    );
    add(
        "ply_uchar_300.ply",
        format!(
            "{}0 0 0\n1 0 0\n0 1 0\n300 0 1 2\n",
            ply_header("ascii", "3", "1")
        )
        .into_bytes(),
        "out of range",
    );
    add(
        "ply_no_end_header.ply",
        b"ply\nformat ascii 1.0\nelement vertex 3\n".to_vec(),
        "end_header",
    );
    add(
        "ply_not_ply.ply",
        b"solid x\nendsolid\n".to_vec(),
        "not a PLY",
    );
    add(
        "ply_no_x.ply",
        b"ply\nformat ascii 1.0\nelement vertex 1\nproperty float y\nproperty float z\n\
          element face 0\nproperty list uchar int vertex_indices\nend_header\n1 2\n"
            .to_vec(),
        "no property 'x'",
    );
    add(
        "ply_float_indices.ply",
        b"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n\
          property float z\nelement face 1\nproperty list uchar float vertex_indices\n\
          end_header\n0 0 0\n3 0 0 0\n"
            .to_vec(),
        "floating-point",
    );
    add(
        "ply_no_faces.ply",
        b"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n\
          property float z\nend_header\n0 0 0\n"
            .to_vec(),
        "no 'face' or 'tristrips'",
    );
    add(
        "ply_bad_type.ply",
        b"ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\nend_header\n".to_vec(),
        "unknown property type",
    );
    add(
        "ply_version.ply",
        b"ply\nformat ascii 2.0\nend_header\n".to_vec(),
        "version",
    );
    add(
        "ply_strip_negative.ply",
        b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n\
          property float z\nelement tristrips 1\nproperty list int int vertex_indices\n\
          end_header\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2 -3\n"
            .to_vec(),
        "is -3",
    );
    add(
        "ply_huge_list.ply",
        {
            let mut h =
                b"ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n\
                          property float y\nproperty float z\nelement tristrips 1\n\
                          property list uint int vertex_indices\nend_header\n"
                    .to_vec();
            h.extend(le_f32s(&[0., 0., 0., 1., 0., 0., 0., 1., 0.]));
            h.extend(u32::MAX.to_le_bytes());
            h.extend([0, 0, 0, 0, 1, 0, 0, 0]);
            h
        },
        "ends early",
    );
    // STL.
    let bin = common::stl_binary_stl_io(&m);
    add(
        "stl_truncated.stl",
        bin[..bin.len() - 1].to_vec(),
        "need 184 bytes",
    );
    let mut big = bin.clone();
    big[80..84].copy_from_slice(&(1u32 << 31).to_le_bytes());
    add("stl_huge_count.stl", big, "2147483648 triangles");
    let mut nan = bin.clone();
    nan[84 + 16..84 + 20].copy_from_slice(&f32::NAN.to_le_bytes());
    add("stl_nan.stl", nan, "NaN");
    add("stl_short.stl", b"\x00\x01garbage".to_vec(), "too short");
    let asc = String::from_utf8(common::stl_ascii(&m)).unwrap();
    add(
        "stl_no_endloop.stl",
        asc.replacen("endloop", "", 1).into_bytes(),
        "expected 'endloop'",
    );
    add(
        "stl_two_numbers.stl",
        asc.replacen("vertex 0e0 0 0", "vertex 0 0", 1).into_bytes(),
        "vertex x y z",
    );
    add(
        "stl_inf.stl",
        asc.replacen("vertex 0e0 0 0", "vertex inf 0 0", 1)
            .into_bytes(),
        "infinite",
    );
    add(
        "stl_unterminated.stl",
        asc.replace("endsolid second part\n", "").into_bytes(),
        "ends where",
    );
    add(
        "stl_empty_solid.stl",
        b"solid x\nendsolid x\n".to_vec(),
        "no triangles",
    );
    // glTF.
    let (j, _) = common::gltf_json(&m, GltfBuf::Embedded, "", false);
    add(
        "gltf_not_json.gltf",
        b"{\"asset\":".to_vec(),
        "invalid glTF JSON",
    );
    add(
        "gltf_count.gltf",
        j.replacen(r#""count":4"#, r#""count":400000000"#, 1)
            .into_bytes(),
        "runs past the end",
    );
    add(
        "gltf_view_past_buffer.gltf",
        j.replacen(
            r#""byteOffset":0,"byteLength":48"#,
            r#""byteOffset":40,"byteLength":48"#,
            1,
        )
        .into_bytes(),
        "runs past the end of buffer 0",
    );
    add(
        "gltf_external.gltf",
        j.replacen("data:application/octet-stream;base64,", "missing.bin?", 1)
            .into_bytes(),
        "external",
    );
    add(
        "gltf_bad_ref.gltf",
        j.replacen(r#""POSITION":0"#, r#""POSITION":7"#, 1)
            .into_bytes(),
        "invalid glTF",
    );
    add(
        "gltf_cycle.gltf",
        j.replacen(
            r#""nodes":[{"mesh":0}]"#,
            r#""nodes":[{"mesh":0,"children":[0]}]"#,
            1,
        )
        .into_bytes(),
        "reached twice",
    );
    add(
        "gltf_int_positions.gltf",
        j.replacen(r#""componentType":5126"#, r#""componentType":5125"#, 1)
            .into_bytes(),
        "only VEC3 of FLOAT",
    );
    add(
        "gltf_not_triangles.gltf",
        j.replacen(r#""count":6"#, r#""count":5"#, 1).into_bytes(),
        "not a multiple of 3",
    );
    add(
        "gltf_draco.gltf",
        j.replacen(
            r#"{"asset""#,
            r#"{"extensionsRequired":["KHR_draco_mesh_compression"],"extensionsUsed":["KHR_draco_mesh_compression"],"asset""#,
            1,
        )
        .into_bytes(),
        "KHR_draco_mesh_compression",
    );
    let mut bad_index = tri();
    bad_index.triangles[1][2] = 3;
    let (jb, bin) = common::gltf_json(&bad_index, GltfBuf::Glb, "", false);
    let mut g = common::glb(&jb, &bin);
    let n = g.len();
    g[n - 4..].copy_from_slice(&9u32.to_le_bytes());
    add(
        "glb_index_range.glb",
        g.clone(),
        "is 9, but the primitive has 4 vertices",
    );
    add(
        "glb_truncated.glb",
        g[..n - 10].to_vec(),
        "the GLB header says",
    );
    let mut tiny = g.clone();
    tiny[8..12].copy_from_slice(&3u32.to_le_bytes());
    add("glb_tiny_length.glb", tiny, "the GLB header says 3 bytes");
    let mut chunk = g.clone();
    chunk[12..16].copy_from_slice(&u32::MAX.to_le_bytes());
    add("glb_chunk_length.glb", chunk, "runs past the end");
    let mut nanp = g;
    nanp[20 + jb.len().next_multiple_of(4) + 8..][..4]
        .copy_from_slice(&f32::INFINITY.to_le_bytes());
    add("glb_inf.glb", nanp, "NaN or infinite");
    add(
        "glb_v1.glb",
        b"glTF\x01\x00\x00\x00\x0c\x00\x00\x00".to_vec(),
        "version 1",
    );
    // Unknown or missing extension.
    add("mesh.xyz", b"v 0 0 0".to_vec(), "unknown extension '.xyz'");
    add("no_extension", b"v 0 0 0".to_vec(), "no file extension");
    c
}

#[test]
fn corrupt_files_give_errors_naming_the_file() {
    let d = common::scratch("corrupt");
    let cases = cases();
    for (name, bytes, phrase) in &cases {
        let p = d.join(name);
        std::fs::write(&p, bytes).unwrap();
        let msg = match load(&p) {
            Ok(m) => panic!(
                "{name}: loaded {} triangles instead of failing",
                m.triangles.len()
            ),
            Err(e) => e.to_string(),
        };
        assert!(
            msg.contains(name.as_str()),
            "{name}: message does not name the file: {msg}"
        );
        assert!(
            msg.contains(phrase),
            "{name}: message lacks '{phrase}': {msg}"
        );
        // The same bytes through load_bytes name the given name.
        if let Ok(f) = Format::from_path(&p) {
            let e = isect_io::load_bytes(bytes, f, "given-name").unwrap_err();
            assert!(e.to_string().starts_with("given-name: "), "{e}");
        }
    }
    println!("{} corrupt files rejected", cases.len());
    assert!(load(d.join("does-not-exist.obj"))
        .unwrap_err()
        .to_string()
        .contains("does-not-exist.obj"));
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn unreadable_paths_carry_the_os_error_kind_and_bad_contents_do_not() {
    let d = common::scratch("io_kind");
    let missing = d.join("missing.obj");
    let e = load(&missing).expect_err("a missing file");
    assert_eq!(e.io_kind(), Some(std::io::ErrorKind::NotFound), "{e}");
    assert!(e.to_string().contains("missing.obj"), "{e}");
    let dir = d.join("a_dir.obj");
    std::fs::create_dir_all(&dir).unwrap();
    let e = load(&dir).expect_err("a directory");
    assert!(
        e.io_kind().is_some(),
        "a directory read gives an OS error: {e}"
    );
    let bad = d.join("bad.obj");
    std::fs::write(&bad, b"v 0 0 nan\nf 1 1 1\n").unwrap();
    let e = load(&bad).expect_err("a corrupt file");
    assert_eq!(e.io_kind(), None, "{e}");
}
