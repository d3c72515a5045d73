//! STL, ASCII and binary, with identical corners welded (see [`crate::Format::Stl`]).
//!
//! Our own reader rather than `stl_io` (which the tests use as an independent writer): that
//! crate decides ASCII vs binary by a leading `solid `, so it rejects the many binary files
//! whose 80-byte header starts with `solid`, it rejects an unnamed `solid` line, and it reads a
//! binary file's declared count without checking the file's length (trailing data is silently
//! ignored). Here the length decides, and any mismatch is an error.

use std::collections::HashMap;

use crate::text::{f32_token, show, tokens};

/// Welds corners into indexed vertices, numbered by first appearance.
struct Welder {
    vertices: Vec<[f32; 3]>,
    triangles: Vec<[u32; 3]>,
    index: HashMap<[u32; 3], u32>,
}

impl Welder {
    fn new() -> Self {
        Welder {
            vertices: Vec::new(),
            triangles: Vec::new(),
            index: HashMap::new(),
        }
    }

    fn vertex(&mut self, p: [f32; 3]) -> Result<u32, String> {
        // +0.0 for -0.0, so the two zeros weld; callers pass finite values only.
        let p = p.map(|c| c + 0.0);
        let key = p.map(f32::to_bits);
        if let Some(&i) = self.index.get(&key) {
            return Ok(i);
        }
        let i = u32::try_from(self.vertices.len())
            .map_err(|_| "more distinct vertices than u32 indices can address".to_string())?;
        self.vertices.push(p);
        self.index.insert(key, i);
        Ok(i)
    }

    fn triangle(&mut self, c: [[f32; 3]; 3]) -> Result<(), String> {
        let t = [self.vertex(c[0])?, self.vertex(c[1])?, self.vertex(c[2])?];
        self.triangles.push(t);
        Ok(())
    }
}

/// Vertices and triangles of an STL file.
pub(crate) fn parse(bytes: &[u8]) -> Result<crate::Parsed, String> {
    let binary_count = bytes
        .get(80..84)
        .map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as u64);
    let size_fits =
        |n: u64| n.checked_mul(50).and_then(|b| b.checked_add(84)) == Some(bytes.len() as u64);
    let starts_solid = tokens(bytes.get(..512).unwrap_or(bytes)).next() == Some(b"solid");
    let w = match binary_count {
        Some(n) if size_fits(n) => binary(bytes, n)?,
        _ if starts_solid => ascii(bytes)?,
        Some(n) => {
            return Err(format!(
                "not an ASCII STL (no 'solid'), and as binary STL the header's {n} triangles \
                 need {} bytes but the file has {}",
                84 + 50 * n,
                bytes.len()
            ))
        }
        None => {
            return Err(format!(
                "not an ASCII STL (no 'solid'), and too short ({} bytes) for a binary STL \
                 header (84 bytes)",
                bytes.len()
            ))
        }
    };
    Ok((w.vertices, w.triangles))
}

fn binary(bytes: &[u8], n: u64) -> Result<Welder, String> {
    let mut w = Welder::new();
    let body = bytes.get(84..).unwrap_or(&[]);
    for (t, rec) in body.chunks_exact(50).enumerate() {
        let mut c = [[0.0f32; 3]; 3];
        for (k, corner) in c.iter_mut().enumerate() {
            for (a, coord) in corner.iter_mut().enumerate() {
                let o = 12 + 12 * k + 4 * a;
                let v = f32::from_le_bytes([rec[o], rec[o + 1], rec[o + 2], rec[o + 3]]);
                if !v.is_finite() {
                    return Err(format!(
                        "triangle {t} of {n}: corner {k} has a NaN or infinite coordinate"
                    ));
                }
                *coord = v;
            }
        }
        w.triangle(c)?;
    }
    Ok(w)
}

fn ascii(bytes: &[u8]) -> Result<Welder, String> {
    let mut w = Welder::new();
    let mut lines = bytes.split(|&b| b == b'\n').enumerate();
    let mut next_line = |what: &str| -> Result<(usize, Vec<&[u8]>), String> {
        for (i, l) in lines.by_ref() {
            let t: Vec<&[u8]> = tokens(l).collect();
            if !t.is_empty() {
                return Ok((i + 1, t));
            }
        }
        Err(format!("the file ends where {what} was expected"))
    };
    let mut in_solid = false;
    loop {
        let (n, t) = match next_line(if in_solid {
            "'facet' or 'endsolid'"
        } else {
            "'solid'"
        }) {
            Ok(x) => x,
            // End of file outside a solid: done.
            Err(_) if !in_solid => break,
            Err(e) => return Err(e),
        };
        let key = t.first().copied().unwrap_or(&[]);
        match (in_solid, key) {
            (false, b"solid") => in_solid = true,
            (true, b"endsolid") => in_solid = false,
            (true, b"facet") => {
                if t.get(1).copied() != Some(b"normal") || t.len() != 5 {
                    return Err(format!("line {n}: expected 'facet normal nx ny nz'"));
                }
                let expect = |(m, got): (usize, Vec<&[u8]>), want: &[&[u8]]| {
                    if got == want {
                        Ok(())
                    } else {
                        Err(format!(
                            "line {m}: expected '{}'",
                            String::from_utf8_lossy(&want.join(&b' '))
                        ))
                    }
                };
                expect(next_line("'outer loop'")?, &[b"outer", b"loop"])?;
                let mut c = [[0.0f32; 3]; 3];
                for corner in &mut c {
                    let (m, v) = next_line("'vertex x y z'")?;
                    if v.len() != 4 || v.first().copied() != Some(b"vertex") {
                        return Err(format!(
                            "line {m}: expected 'vertex x y z' (a facet has exactly 3 vertices)"
                        ));
                    }
                    for (coord, tok) in corner.iter_mut().zip(&v[1..]) {
                        *coord = f32_token(tok).map_err(|e| format!("line {m}: {e}"))?;
                    }
                }
                expect(next_line("'endloop'")?, &[b"endloop"])?;
                expect(next_line("'endfacet'")?, &[b"endfacet"])?;
                w.triangle(c)?;
            }
            _ => {
                return Err(format!(
                    "line {n}: unexpected '{}' (expected {})",
                    show(key),
                    if in_solid {
                        "'facet' or 'endsolid'"
                    } else {
                        "'solid'"
                    }
                ))
            }
        }
    }
    Ok(w)
}

#[cfg(test)]
mod tests {
    use super::*;

    const TRI: &[u8] = b"solid\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n\
        vertex 0 1 0\n endloop\nendfacet\nfacet normal 0 0 1\nouter loop\nvertex -0 0 0\n\
        vertex 0 1 0\nvertex 0 0 1\nendloop\nendfacet\nendsolid x\n";

    #[test]
    fn ascii_welds() {
        let (v, t) = parse(TRI).unwrap();
        assert_eq!(v.len(), 4);
        assert_eq!(t, vec![[0, 1, 2], [0, 2, 3]]);
        assert!(parse(&TRI[..TRI.len() - 12]).is_err());
    }

    #[test]
    fn binary_with_solid_header() {
        let mut b = b"solid but binary".to_vec();
        b.resize(80, 0);
        b.extend_from_slice(&1u32.to_le_bytes());
        for f in [0.0f32, 0., 1., 0., 0., 0., 1., 0., 0., 0., 1., 0.] {
            b.extend_from_slice(&f.to_le_bytes());
        }
        b.extend_from_slice(&[0, 0]);
        let (v, t) = parse(&b).unwrap();
        assert_eq!((v.len(), t.len()), (3, 1));
        b.push(0);
        assert!(parse(&b).is_err());
    }
}
