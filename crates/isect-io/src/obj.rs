//! Wavefront OBJ: `v` and `f` statements (see [`crate::Format::Obj`]).

use crate::text::{f32_token, i64_token, show, tokens};

struct State {
    vertices: Vec<[f32; 3]>,
    triangles: Vec<[u32; 3]>,
    poly: Vec<u32>,
}

/// Vertices and triangles of an OBJ file, indices checked.
pub(crate) fn parse(bytes: &[u8]) -> Result<crate::Parsed, String> {
    let mut st = State {
        vertices: Vec::new(),
        triangles: Vec::new(),
        poly: Vec::new(),
    };
    let mut joined: Vec<u8> = Vec::new();
    let mut lines = bytes.split(|&b| b == b'\n');
    let mut n = 0usize;
    while let Some(raw) = lines.next() {
        n += 1;
        let first = n;
        let line = trim_cr(raw);
        match line.strip_suffix(b"\\") {
            None => statement(line, first, &mut st)?,
            Some(head) => {
                // A continued statement: join the physical lines with spaces.
                joined.clear();
                joined.extend_from_slice(head);
                for next in lines.by_ref() {
                    n += 1;
                    let next = trim_cr(next);
                    joined.push(b' ');
                    match next.strip_suffix(b"\\") {
                        Some(h) => joined.extend_from_slice(h),
                        None => {
                            joined.extend_from_slice(next);
                            break;
                        }
                    }
                }
                statement(&joined, first, &mut st)?;
            }
        }
    }
    Ok((st.vertices, st.triangles))
}

fn trim_cr(line: &[u8]) -> &[u8] {
    line.strip_suffix(b"\r").unwrap_or(line)
}

fn statement(line: &[u8], n: usize, st: &mut State) -> Result<(), String> {
    let mut toks = tokens(line);
    let Some(key) = toks.next() else {
        return Ok(());
    };
    // Data ends at an inline comment.
    let mut data = toks.take_while(|t| t.first() != Some(&b'#'));
    match key {
        b"v" => {
            let mut xyz = [0.0f32; 3];
            for (k, c) in xyz.iter_mut().enumerate() {
                let tok = data
                    .next()
                    .ok_or_else(|| format!("line {n}: a vertex needs 3 coordinates, found {k}"))?;
                *c = f32_token(tok).map_err(|e| format!("line {n}: {e}"))?;
            }
            st.vertices.push(xyz);
        }
        b"f" => {
            st.poly.clear();
            let defined = st.vertices.len();
            for (k, tok) in data.enumerate() {
                let i = corner(tok, defined)
                    .map_err(|e| format!("line {n}: face corner {} '{}': {e}", k + 1, show(tok)))?;
                st.poly.push(i);
            }
            if st.poly.len() < 3 {
                return Err(format!(
                    "line {n}: a face needs at least 3 corners, found {}",
                    st.poly.len()
                ));
            }
            crate::push_fan(&st.poly, &mut st.triangles);
        }
        _ => {}
    }
    Ok(())
}

/// The 0-based position index of a face corner `v`, `v/vt`, `v//vn` or `v/vt/vn`, given how
/// many vertices are defined so far.
fn corner(tok: &[u8], defined: usize) -> Result<u32, String> {
    let mut parts = tok.split(|&b| b == b'/');
    let v = parts.next().unwrap_or(&[]);
    let mut extra = 0;
    for p in parts {
        extra += 1;
        if extra > 2 || !(p.is_empty() || i64_token(p).is_some()) {
            return Err("expected v, v/vt, v//vn or v/vt/vn".to_string());
        }
    }
    let i = i64_token(v).ok_or("the vertex index is not an integer")?;
    let abs = if i > 0 {
        (i - 1) as u64
    } else if i < 0 {
        (defined as u64)
            .checked_sub(i.unsigned_abs())
            .ok_or_else(|| format!("relative index {i} reaches before the first vertex"))?
    } else {
        return Err("vertex index 0 (OBJ indices start at 1)".to_string());
    };
    if abs >= defined as u64 {
        return Err(format!(
            "refers to vertex {i}, but only {defined} vertices are defined so far"
        ));
    }
    u32::try_from(abs).map_err(|_| format!("vertex index {i} exceeds the u32 range"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn small() {
        let src = b"# c\nv 0 0 0\nv 1 0 0 1.0\nv 1 1 0\r\nv 0 1 0 # tail\nf 1/1 2/2/2 3//3 -1\n\
                    o x\nf -4 \\\n -3 -2\n";
        let (v, t) = parse(src).unwrap();
        assert_eq!(v.len(), 4);
        assert_eq!(t, vec![[0, 1, 2], [0, 2, 3], [0, 1, 2]]);
        for bad in [
            &b"v 0 0\n"[..],
            b"v 0 0 nan\n",
            b"v 0 0 0\nv 0 0 0\nv 0 0 0\nf 1 2 4\n",
            b"v 0 0 0\nv 0 0 0\nv 0 0 0\nf 1 2 0\n",
            b"v 0 0 0\nv 0 0 0\nv 0 0 0\nf 1 2 -4\n",
            b"v 0 0 0\nv 0 0 0\nv 0 0 0\nf 1 2\n",
            b"v 0 0 0\nv 0 0 0\nv 0 0 0\nf 1 2 3/x\n",
        ] {
            assert!(parse(bad).is_err(), "{}", String::from_utf8_lossy(bad));
        }
    }
}
