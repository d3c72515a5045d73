//! Arbitrary bytes as an STL file: `isect_io::load_bytes` must return an error or a valid,
//! non-empty mesh, and never panic.
#![no_main]

use isect_io::{load_bytes, Format, TriMesh};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(m) = load_bytes(data, Format::Stl, "fuzz.stl") {
        assert!(!m.triangles.is_empty());
        assert!(TriMesh::new(m.vertices, m.triangles).is_ok());
    }
});
