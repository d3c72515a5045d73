//! Mutated and truncated valid files never make a loader panic; whatever loads is a valid,
//! non-empty mesh.
mod common;

use isect_io::{load_bytes, Format};
use proptest::prelude::*;

#[derive(Clone, Debug)]
enum Edit {
    /// Overwrite the byte at (position mod length).
    Set(usize, u8),
    /// Truncate to (position mod length).
    Truncate(usize),
    /// Delete a run of bytes.
    Delete(usize, usize),
    /// Duplicate a run of bytes in place.
    Repeat(usize, usize),
    /// Insert an interesting token (digits, signs, keywords) in text.
    Insert(usize, &'static str),
}

const TOKENS: &[&str] = &[
    " ",
    "\n",
    "-1",
    "0",
    "4294967295",
    "-2147483648",
    "1e39",
    "nan",
    "inf",
    "/",
    "//",
    "\\\n",
    "f ",
    "v ",
    "3 ",
    "255 ",
    "element face 99999999999\n",
    "property list uint int x\n",
    "end_header\n",
    "facet normal 0 0 0\n",
    "endsolid\n",
    "\"count\":4294967295",
    "\"byteStride\":1",
    "\"children\":[0]",
    ",\"sparse\":{}",
    "\"mode\":5",
    "\"matrix\":[0]",
    "}",
    "]",
    "{",
    "[",
];

fn edit() -> impl Strategy<Value = Edit> {
    prop_oneof![
        (any::<usize>(), any::<u8>()).prop_map(|(p, b)| Edit::Set(p, b)),
        any::<usize>().prop_map(Edit::Truncate),
        (any::<usize>(), 1usize..64).prop_map(|(p, n)| Edit::Delete(p, n)),
        (any::<usize>(), 1usize..64).prop_map(|(p, n)| Edit::Repeat(p, n)),
        (any::<usize>(), prop::sample::select(TOKENS)).prop_map(|(p, t)| Edit::Insert(p, t)),
    ]
}

fn apply(mut b: Vec<u8>, edits: &[Edit]) -> Vec<u8> {
    for e in edits {
        let len = b.len().max(1);
        match *e {
            Edit::Set(p, v) => {
                if !b.is_empty() {
                    b[p % len] = v;
                }
            }
            Edit::Truncate(p) => b.truncate(p % len),
            Edit::Delete(p, n) => {
                let s = p % len;
                let e = (s + n).min(b.len());
                if s < e {
                    b.drain(s..e);
                }
            }
            Edit::Repeat(p, n) => {
                let s = p % len;
                let e = (s + n).min(b.len());
                if s < e {
                    let run = b[s..e].to_vec();
                    b.splice(s..s, run);
                }
            }
            Edit::Insert(p, t) => {
                let s = (p % len).min(b.len());
                b.splice(s..s, t.bytes());
            }
        }
    }
    b
}

const FORMATS: [Format; 4] = [Format::Obj, Format::Ply, Format::Stl, Format::Gltf];

proptest! {
    #![proptest_config(ProptestConfig::with_cases(3000))]

    #[test]
    fn mutated_files_never_panic(
        seed in 0usize..64,
        edits in prop::collection::vec(edit(), 1..6),
        other in 0usize..4,
    ) {
        let seeds = common::seeds();
        let (name, format, bytes) = &seeds[seed % seeds.len()];
        let bytes = apply(bytes.clone(), &edits);
        // The seed's own format, and another one (wrong-format input).
        for f in [*format, FORMATS[other]] {
            if let Ok(m) = load_bytes(&bytes, f, name) {
                prop_assert!(!m.triangles.is_empty());
                prop_assert!(isect_io::TriMesh::new(m.vertices.clone(), m.triangles.clone()).is_ok());
            }
        }
    }

    #[test]
    fn random_bytes_never_panic(bytes in prop::collection::vec(any::<u8>(), 0..300), f in 0usize..4) {
        let _ = load_bytes(&bytes, FORMATS[f], "random");
    }
}

#[test]
fn every_truncation_of_every_seed_fails_cleanly() {
    for (name, format, bytes) in common::seeds() {
        let full = load_bytes(&bytes, format, name).unwrap();
        assert!(!full.triangles.is_empty(), "{name}");
        for cut in 0..bytes.len() {
            // A prefix never loads as a partial mesh; only cutting trailing whitespace may
            // leave the same mesh. Except OBJ: it declares no counts, so a file cut at a line
            // boundary is a valid, shorter OBJ file (no reader can tell).
            if let Ok(m) = load_bytes(&bytes[..cut], format, name) {
                if format == Format::Obj {
                    assert!(
                        m.triangles.len() <= full.triangles.len(),
                        "{name} cut at {cut}"
                    );
                    assert_eq!(m.triangles[..], full.triangles[..m.triangles.len()]);
                    assert_eq!(m.vertices, full.vertices, "{name} cut at {cut}");
                } else {
                    assert_eq!(m, full, "{name} cut at {cut} loaded a different mesh");
                }
            }
        }
    }
}

/// Writes the seed files into the fuzz corpora (`fuzz/corpus/load_<format>/`, which git
/// ignores): `cargo test -p isect-io --test robust -- --ignored write_fuzz_seeds`.
// Ignored because it is a generator, not a check: it writes files outside the test's own
// scratch space (into the fuzz corpora) and asserts nothing the other tests do not.
#[test]
#[ignore]
fn write_fuzz_seeds() {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../../fuzz/corpus");
    for (name, format, bytes) in common::seeds() {
        let target = match format {
            Format::Obj => "load_obj",
            Format::Ply => "load_ply",
            Format::Stl => "load_stl",
            Format::Gltf => "load_gltf",
        };
        let dir = std::path::Path::new(root).join(target);
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join(format!("seed_{name}")), bytes).unwrap();
    }
}
