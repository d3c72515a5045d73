//! Round trips: meshes written by the test-only writers in `common` (and by `stl_io`) load back
//! identical, in every format and encoding; also for random meshes.
mod common;

use common::{GltfBuf, PlyEnc};
use isect_io::{load, load_bytes, Format, TriMesh};
use proptest::prelude::*;

fn without_degenerate(m: &TriMesh) -> TriMesh {
    let t = m
        .triangles
        .iter()
        .copied()
        .filter(|t| t[0] != t[1] && t[1] != t[2] && t[0] != t[2])
        .collect();
    TriMesh::new(m.vertices.clone(), t).unwrap()
}

/// Every in-memory encoding of `m`, with the mesh it must load as.
fn encodings(m: &TriMesh) -> Vec<(String, Format, Vec<u8>, TriMesh)> {
    let mut out = vec![("obj".to_string(), Format::Obj, common::obj(m), m.clone())];
    for enc in [PlyEnc::Ascii, PlyEnc::Le, PlyEnc::Be] {
        for double in [false, true] {
            for strips in [false, true] {
                let want = if strips {
                    without_degenerate(m)
                } else {
                    m.clone()
                };
                out.push((
                    format!("ply {enc:?} double={double} strips={strips}"),
                    Format::Ply,
                    common::ply(m, enc, double, strips),
                    want,
                ));
            }
        }
    }
    let w = common::welded(m);
    out.push((
        "stl ascii".into(),
        Format::Stl,
        common::stl_ascii(m),
        w.clone(),
    ));
    out.push((
        "stl binary (stl_io)".into(),
        Format::Stl,
        common::stl_binary_stl_io(m),
        w.clone(),
    ));
    out.push((
        "stl binary (solid header)".into(),
        Format::Stl,
        common::stl_binary_solid_header(m),
        w,
    ));
    for u16_indices in [false, true] {
        if u16_indices && m.vertices.len() > 65_535 {
            continue;
        }
        let (j, _) = common::gltf_json(m, GltfBuf::Embedded, "", u16_indices);
        out.push((
            format!("gltf embedded u16={u16_indices}"),
            Format::Gltf,
            j.into_bytes(),
            m.clone(),
        ));
        let (j, bin) = common::gltf_json(m, GltfBuf::Glb, "", u16_indices);
        out.push((
            format!("glb u16={u16_indices}"),
            Format::Gltf,
            common::glb(&j, &bin),
            m.clone(),
        ));
    }
    out
}

#[test]
fn sample_round_trips_in_every_format() {
    let m = common::sample();
    let enc = encodings(&m);
    for (what, format, bytes, want) in &enc {
        let got = load_bytes(bytes, *format, what).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(&got, want, "{what}");
    }
    println!("{} encodings round-tripped", enc.len());
}

#[test]
fn files_on_disk_round_trip_and_external_gltf_buffers_resolve() {
    let m = common::sample();
    let d = common::scratch("roundtrip");
    let write = |name: &str, bytes: &[u8]| {
        let p = d.join(name);
        std::fs::write(&p, bytes).unwrap();
        p
    };
    assert_eq!(load(write("a.obj", &common::obj(&m))).unwrap(), m);
    assert_eq!(
        load(write("a.PLY", &common::ply(&m, PlyEnc::Le, false, false))).unwrap(),
        m
    );
    assert_eq!(
        load(write("a.stl", &common::stl_binary_stl_io(&m))).unwrap(),
        common::welded(&m)
    );
    let (j, bin) = common::gltf_json(&m, GltfBuf::External("my%20data.bin"), "", false);
    write("my data.bin", &bin);
    let p = write("a.gltf", j.as_bytes());
    assert_eq!(load(&p).unwrap(), m);
    // From bytes alone the external buffer cannot be found: an error, not a guess.
    let e = load_bytes(j.as_bytes(), Format::Gltf, "mem.gltf").unwrap_err();
    assert!(
        e.to_string().contains("mem.gltf") && e.what.contains("external"),
        "{e}"
    );
    let (j, bin) = common::gltf_json(&m, GltfBuf::Glb, "", false);
    assert_eq!(load(write("a.glb", &common::glb(&j, &bin))).unwrap(), m);
    // Format by explicit choice, whatever the extension.
    assert_eq!(
        isect_io::load_with_format(write("a.mesh", &common::obj(&m)), Format::Obj).unwrap(),
        m
    );
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn gltf_node_transforms_are_applied() {
    let m = TriMesh::new(
        vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
        vec![[0, 1, 2]],
    )
    .unwrap();
    // Translation, then a child node that mirrors x: the positions move and the winding is
    // reversed so the triangle stays counter-clockwise from the same side.
    let (j, bin) = common::gltf_json(&m, GltfBuf::Glb, r#","translation":[10,20,30]"#, false);
    let got = load_bytes(&common::glb(&j, &bin), Format::Gltf, "t.glb").unwrap();
    assert_eq!(
        got.vertices,
        vec![[10.0, 20.0, 30.0], [11.0, 20.0, 30.0], [10.0, 21.0, 30.0]]
    );
    assert_eq!(got.triangles, vec![[0, 1, 2]]);
    let mirror = r#","matrix":[-1,0,0,0, 0,1,0,0, 0,0,1,0, 5,0,0,1]"#;
    let (j, bin) = common::gltf_json(&m, GltfBuf::Glb, mirror, false);
    let got = load_bytes(&common::glb(&j, &bin), Format::Gltf, "m.glb").unwrap();
    assert_eq!(
        got.vertices,
        vec![[5.0, 0.0, 0.0], [4.0, 0.0, 0.0], [5.0, 1.0, 0.0]]
    );
    assert_eq!(got.triangles, vec![[0, 2, 1]]);
    // TRS with a rotation of 90 degrees about z and scale 2: (1,0,0) -> (0,2,0).
    let h = std::f32::consts::FRAC_1_SQRT_2;
    let trs = format!(r#","rotation":[0,0,{h},{h}],"scale":[2,2,2]"#);
    let (j, bin) = common::gltf_json(&m, GltfBuf::Glb, &trs, false);
    let got = load_bytes(&common::glb(&j, &bin), Format::Gltf, "r.glb").unwrap();
    let p = got.vertices[1];
    assert!(
        p[0].abs() < 1e-6 && (p[1] - 2.0).abs() < 1e-6 && p[2] == 0.0,
        "{p:?}"
    );
}

#[test]
fn gltf_strips_fans_and_hierarchy() {
    let json = common::gltf_strips_fans_hierarchy();
    let got = load_bytes(json.as_bytes(), Format::Gltf, "s.gltf").unwrap();
    assert_eq!(
        got.vertices.len(),
        8,
        "one copy of the shared positions per instance"
    );
    assert_eq!(
        got.triangles,
        vec![
            [0, 1, 2],
            [2, 1, 3],
            [0, 1, 2],
            [0, 2, 3],
            [4, 5, 6],
            [6, 5, 7],
            [4, 5, 6],
            [4, 6, 7]
        ]
    );
    assert_eq!(got.vertices[7], [1.0, 1.0, 1.0]);
}

fn finite() -> impl Strategy<Value = f32> {
    prop_oneof![
        (-1000i32..1000).prop_map(|i| i as f32 / 8.0),
        any::<f32>().prop_filter("finite", |f| f.is_finite()),
    ]
}

fn mesh() -> impl Strategy<Value = TriMesh> {
    (3usize..24)
        .prop_flat_map(|n| {
            (
                prop::collection::vec([finite(), finite(), finite()], n),
                prop::collection::vec([0..n as u32, 0..n as u32, 0..n as u32], 1..40),
            )
        })
        .prop_map(|(v, t)| TriMesh::new(v, t).unwrap())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn random_meshes_round_trip(m in mesh()) {
        for (what, format, bytes, want) in encodings(&m) {
            let got = load_bytes(&bytes, format, &what).map_err(|e| e.to_string());
            if want.triangles.is_empty() {
                // Only degenerate triangles, dropped from strips: nothing is left.
                prop_assert!(got.is_err(), "{}", what);
                continue;
            }
            prop_assert_eq!(got, Ok(want), "{}", what);
        }
    }
}
