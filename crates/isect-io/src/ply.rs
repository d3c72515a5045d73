//! Stanford PLY, ASCII and binary (see [`crate::Format::Ply`]).
//!
//! Our own parser rather than a crate: it reads `tristrips` with `-1` restarts (the common
//! crates and trimesh read igea.ply as empty or need per-element glue), it skips unknown
//! elements and list properties of any type, and it checks every declared count against the
//! bytes actually present before reserving memory, so a hostile header fails with a message.

use crate::text::{i64_token, show, tokens};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Scalar {
    I8,
    U8,
    I16,
    U16,
    I32,
    U32,
    F32,
    F64,
}

impl Scalar {
    fn from_name(name: &[u8]) -> Option<Scalar> {
        Some(match name {
            b"char" | b"int8" => Scalar::I8,
            b"uchar" | b"uint8" => Scalar::U8,
            b"short" | b"int16" => Scalar::I16,
            b"ushort" | b"uint16" => Scalar::U16,
            b"int" | b"int32" => Scalar::I32,
            b"uint" | b"uint32" => Scalar::U32,
            b"float" | b"float32" => Scalar::F32,
            b"double" | b"float64" => Scalar::F64,
            _ => return None,
        })
    }

    fn size(self) -> usize {
        match self {
            Scalar::I8 | Scalar::U8 => 1,
            Scalar::I16 | Scalar::U16 => 2,
            Scalar::I32 | Scalar::U32 | Scalar::F32 => 4,
            Scalar::F64 => 8,
        }
    }

    fn is_int(self) -> bool {
        !matches!(self, Scalar::F32 | Scalar::F64)
    }

    fn int_range(self) -> (i64, i64) {
        match self {
            Scalar::I8 => (i8::MIN.into(), i8::MAX.into()),
            Scalar::U8 => (0, u8::MAX.into()),
            Scalar::I16 => (i16::MIN.into(), i16::MAX.into()),
            Scalar::U16 => (0, u16::MAX.into()),
            Scalar::I32 => (i32::MIN.into(), i32::MAX.into()),
            Scalar::U32 => (0, u32::MAX.into()),
            Scalar::F32 | Scalar::F64 => (i64::MIN, i64::MAX),
        }
    }
}

#[derive(Clone, Debug)]
enum Prop {
    Scalar {
        name: Vec<u8>,
        ty: Scalar,
    },
    List {
        name: Vec<u8>,
        count: Scalar,
        item: Scalar,
    },
}

impl Prop {
    fn name(&self) -> &[u8] {
        match self {
            Prop::Scalar { name, .. } | Prop::List { name, .. } => name,
        }
    }
    /// The fewest bytes one value of this property takes in a binary file.
    fn min_binary_size(&self) -> usize {
        match self {
            Prop::Scalar { ty, .. } => ty.size(),
            Prop::List { count, .. } => count.size(),
        }
    }
}

#[derive(Clone, Debug)]
struct Element {
    name: Vec<u8>,
    count: u64,
    props: Vec<Prop>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Encoding {
    Ascii,
    Le,
    Be,
}

/// What an element contributes to the mesh.
#[derive(Clone, Copy, Debug)]
enum Role {
    /// Positions from the scalar properties at these indices.
    Vertex([usize; 3]),
    /// Polygons from the list property at this index.
    Face(usize),
    /// Triangle strips with `-1` restarts from the list property at this index.
    Strips(usize),
    /// Read and ignored.
    Other,
}

/// A value read from the body: integers exactly, floats widened to `f64` (exact for `f32`).
#[derive(Clone, Copy, Debug)]
enum Value {
    Int(i64),
    Float(f64),
}

impl Value {
    fn as_f64(self) -> f64 {
        match self {
            Value::Int(i) => i as f64,
            Value::Float(f) => f,
        }
    }
}

/// The body reader: binary (by endianness) or ASCII tokens.
enum Body<'a> {
    Binary {
        data: &'a [u8],
        pos: usize,
        big: bool,
    },
    /// One element instance per line (blank lines skipped): a line with too few or too many
    /// values is an error where it happens, instead of shifting every later value.
    Ascii {
        rest: &'a [u8],
        line: &'a [u8],
        line_no: usize,
    },
}

/// The next whitespace-separated token of `s`, advancing `s` past it.
fn next_token<'a>(s: &mut &'a [u8]) -> Option<&'a [u8]> {
    let start = s.iter().position(|b| !b.is_ascii_whitespace())?;
    let t = &s[start..];
    let len = t
        .iter()
        .position(|b| b.is_ascii_whitespace())
        .unwrap_or(t.len());
    let (tok, after) = t.split_at(len);
    *s = after;
    Some(tok)
}

impl Body<'_> {
    /// Starts an element instance (ASCII: moves to the next non-blank line).
    fn begin(&mut self) -> Result<(), String> {
        if let Body::Ascii {
            rest,
            line,
            line_no,
        } = self
        {
            loop {
                if rest.is_empty() {
                    return Err(
                        "the data ends early (truncated file, or counts larger than the data)"
                            .to_string(),
                    );
                }
                let eol = rest.iter().position(|&b| b == b'\n').unwrap_or(rest.len());
                let (l, after) = rest.split_at(eol);
                *rest = after.get(1..).unwrap_or(&[]);
                *line_no += 1;
                if l.iter().any(|b| !b.is_ascii_whitespace()) {
                    *line = l;
                    return Ok(());
                }
            }
        }
        Ok(())
    }

    /// Ends an element instance (ASCII: nothing may be left on its line).
    fn end(&mut self) -> Result<(), String> {
        if let Body::Ascii { line, line_no, .. } = self {
            if let Some(t) = next_token(line) {
                return Err(format!(
                    "line {line_no} of the data has more values than the header declares                      (from '{}')",
                    show(t)
                ));
            }
        }
        Ok(())
    }

    fn read(&mut self, ty: Scalar) -> Result<Value, String> {
        match self {
            Body::Binary { data, pos, big } => {
                let n = ty.size();
                let bytes = pos
                    .checked_add(n)
                    .and_then(|end| data.get(*pos..end))
                    .ok_or(
                        "the data ends early (truncated file, or counts larger than the data)",
                    )?;
                *pos += n;
                let mut b = [0u8; 8];
                b[..n].copy_from_slice(bytes);
                if *big {
                    b[..n].reverse();
                }
                Ok(match ty {
                    Scalar::I8 => Value::Int((b[0] as i8).into()),
                    Scalar::U8 => Value::Int(b[0].into()),
                    Scalar::I16 => Value::Int(i16::from_le_bytes([b[0], b[1]]).into()),
                    Scalar::U16 => Value::Int(u16::from_le_bytes([b[0], b[1]]).into()),
                    Scalar::I32 => Value::Int(i32::from_le_bytes([b[0], b[1], b[2], b[3]]).into()),
                    Scalar::U32 => Value::Int(u32::from_le_bytes([b[0], b[1], b[2], b[3]]).into()),
                    Scalar::F32 => {
                        Value::Float(f32::from_le_bytes([b[0], b[1], b[2], b[3]]).into())
                    }
                    Scalar::F64 => Value::Float(f64::from_le_bytes(b)),
                })
            }
            Body::Ascii { line, line_no, .. } => {
                let tok = next_token(line).ok_or_else(|| {
                    format!("line {line_no} of the data has fewer values than the header declares")
                })?;
                if ty.is_int() {
                    let v = i64_token(tok)
                        .ok_or_else(|| format!("'{}' is not an integer", show(tok)))?;
                    let (lo, hi) = ty.int_range();
                    if v < lo || v > hi {
                        return Err(format!("{v} is out of range for its type {ty:?}"));
                    }
                    Ok(Value::Int(v))
                } else {
                    // A `float` is parsed as f32 directly: rounding the decimal to f64 and then
                    // to f32 could round twice and miss the nearest f32.
                    let s = std::str::from_utf8(tok).ok();
                    let v = match ty {
                        Scalar::F32 => s.and_then(|s| s.parse::<f32>().ok()).map(f64::from),
                        _ => s.and_then(|s| s.parse::<f64>().ok()),
                    };
                    v.map(Value::Float)
                        .ok_or_else(|| format!("'{}' is not a number", show(tok)))
                }
            }
        }
    }
}

struct Header {
    encoding: Encoding,
    elements: Vec<Element>,
    body_start: usize,
}

fn parse_header(bytes: &[u8]) -> Result<Header, String> {
    let mut pos = 0usize;
    let mut encoding = None;
    let mut elements: Vec<Element> = Vec::new();
    let mut first = true;
    let mut n = 0usize;
    loop {
        n += 1;
        let rest = bytes.get(pos..).unwrap_or(&[]);
        let Some(eol) = rest.iter().position(|&b| b == b'\n') else {
            return Err(if first {
                "not a PLY file (no 'ply' line)".to_string()
            } else {
                "the header has no 'end_header' line".to_string()
            });
        };
        let raw = &rest[..eol];
        let line = raw.strip_suffix(b"\r").unwrap_or(raw);
        pos += eol + 1;
        if first {
            if line != b"ply" {
                return Err("not a PLY file (the first line is not 'ply')".to_string());
            }
            first = false;
            continue;
        }
        let mut t = tokens(line);
        let Some(key) = t.next() else { continue };
        let words: Vec<&[u8]> = t.collect();
        let bad = || format!("header line {n}: malformed '{}'", show(line));
        match key {
            b"comment" | b"obj_info" => {}
            b"format" => {
                if encoding.is_some() {
                    return Err(format!("header line {n}: a second 'format' line"));
                }
                let [enc, version] = words[..] else {
                    return Err(bad());
                };
                if version != b"1.0" {
                    return Err(format!(
                        "header line {n}: unsupported PLY version '{}'",
                        show(version)
                    ));
                }
                encoding = Some(match enc {
                    b"ascii" => Encoding::Ascii,
                    b"binary_little_endian" => Encoding::Le,
                    b"binary_big_endian" => Encoding::Be,
                    _ => return Err(format!("header line {n}: unknown format '{}'", show(enc))),
                });
            }
            b"element" => {
                let [name, count] = words[..] else {
                    return Err(bad());
                };
                let count = std::str::from_utf8(count)
                    .ok()
                    .filter(|c| c.bytes().all(|b| b.is_ascii_digit()))
                    .and_then(|c| c.parse::<u64>().ok())
                    .ok_or_else(|| {
                        format!(
                            "header line {n}: element count '{}' is not a count",
                            show(count)
                        )
                    })?;
                if elements.iter().any(|e| e.name == name) {
                    return Err(format!(
                        "header line {n}: a second element named '{}'",
                        show(name)
                    ));
                }
                elements.push(Element {
                    name: name.to_vec(),
                    count,
                    props: Vec::new(),
                });
            }
            b"property" => {
                let el = elements
                    .last_mut()
                    .ok_or_else(|| format!("header line {n}: a property before any element"))?;
                let ty_of = |w: &[u8]| {
                    Scalar::from_name(w).ok_or_else(|| {
                        format!("header line {n}: unknown property type '{}'", show(w))
                    })
                };
                let prop = match words[..] {
                    [b"list", count, item, name] => {
                        let count = ty_of(count)?;
                        if !count.is_int() {
                            return Err(format!(
                                "header line {n}: a list count must have an integer type"
                            ));
                        }
                        Prop::List {
                            name: name.to_vec(),
                            count,
                            item: ty_of(item)?,
                        }
                    }
                    [ty, name] if ty != b"list" => Prop::Scalar {
                        name: name.to_vec(),
                        ty: ty_of(ty)?,
                    },
                    _ => return Err(bad()),
                };
                if el.props.iter().any(|p| p.name() == prop.name()) {
                    return Err(format!(
                        "header line {n}: a second property '{}' in element '{}'",
                        show(prop.name()),
                        show(&el.name)
                    ));
                }
                el.props.push(prop);
            }
            b"end_header" => {
                let encoding = encoding.ok_or("the header has no 'format' line".to_string())?;
                return Ok(Header {
                    encoding,
                    elements,
                    body_start: pos,
                });
            }
            _ => return Err(format!("header line {n}: unknown keyword '{}'", show(key))),
        }
    }
}

fn role(el: &Element) -> Result<Role, String> {
    let find = |name: &[u8]| el.props.iter().position(|p| p.name() == name);
    let list_named = |names: &[&[u8]]| -> Result<usize, String> {
        let i = names.iter().find_map(|n| find(n)).ok_or_else(|| {
            format!(
                "element '{}' has no list property 'vertex_indices'",
                show(&el.name)
            )
        })?;
        match el.props.get(i) {
            Some(Prop::List { item, .. }) if item.is_int() => Ok(i),
            Some(Prop::List { .. }) => Err(format!(
                "element '{}': the vertex index list has a floating-point type",
                show(&el.name)
            )),
            _ => Err(format!(
                "element '{}': vertex_indices must be a list property",
                show(&el.name)
            )),
        }
    };
    Ok(match &el.name[..] {
        b"vertex" => {
            let mut xyz = [0usize; 3];
            for (slot, axis) in xyz.iter_mut().zip([&b"x"[..], b"y", b"z"]) {
                let i = find(axis)
                    .ok_or_else(|| format!("element 'vertex' has no property '{}'", show(axis)))?;
                if !matches!(el.props.get(i), Some(Prop::Scalar { .. })) {
                    return Err(format!(
                        "vertex property '{}' must be a scalar, not a list",
                        show(axis)
                    ));
                }
                *slot = i;
            }
            Role::Vertex(xyz)
        }
        b"face" => Role::Face(list_named(&[b"vertex_indices", b"vertex_index"])?),
        b"tristrips" => Role::Strips(list_named(&[b"vertex_indices"])?),
        _ => Role::Other,
    })
}

/// Vertices and triangles of a PLY file, indices checked against the vertex count.
pub(crate) fn parse(bytes: &[u8]) -> Result<crate::Parsed, String> {
    let header = parse_header(bytes)?;
    let roles = header
        .elements
        .iter()
        .map(role)
        .collect::<Result<Vec<_>, _>>()?;
    let nverts = header
        .elements
        .iter()
        .find(|e| e.name == b"vertex")
        .map(|e| e.count)
        .ok_or("the header declares no 'vertex' element")?;
    if !roles
        .iter()
        .any(|r| matches!(r, Role::Face(_) | Role::Strips(_)))
    {
        return Err("the header declares no 'face' or 'tristrips' element".to_string());
    }
    let body = bytes.get(header.body_start..).unwrap_or(&[]);
    let mut reader = match header.encoding {
        Encoding::Ascii => Body::Ascii {
            rest: body,
            line: &[],
            line_no: 0,
        },
        Encoding::Le | Encoding::Be => Body::Binary {
            data: body,
            pos: 0,
            big: header.encoding == Encoding::Be,
        },
    };

    let mut vertices: Vec<[f32; 3]> = Vec::new();
    let mut triangles: Vec<[u32; 3]> = Vec::new();
    let mut poly: Vec<u32> = Vec::new();
    let mut consumed_before = 0usize;
    for (el, role) in header.elements.iter().zip(&roles) {
        if el.props.is_empty() || el.count == 0 {
            // Nothing to read, however large the count.
            continue;
        }
        // The fewest bytes the declared count needs, against what is left.
        let left = match &reader {
            Body::Binary { data, pos, .. } => data.len().saturating_sub(*pos),
            Body::Ascii { .. } => body.len().saturating_sub(consumed_before),
        };
        let per = match header.encoding {
            Encoding::Ascii => el.props.len(), // at least one character per value
            _ => el.props.iter().map(Prop::min_binary_size).sum(),
        };
        let need = (per as u64).checked_mul(el.count);
        if need.is_none_or(|need| need > left as u64) {
            return Err(format!(
                "the header declares {} '{}' elements, needing at least {} bytes, but only {} \
                 bytes of data remain",
                el.count,
                show(&el.name),
                need.map_or("more than 2^64".to_string(), |n| n.to_string()),
                left
            ));
        }
        if header.encoding == Encoding::Ascii {
            // Each value also needs a separator; a loose but safe running bound.
            consumed_before = consumed_before.saturating_add(per.saturating_mul(el.count as usize));
        }
        // Bounded by the data present (checked just above).
        let cap = el.count as usize;
        match role {
            Role::Vertex(_) => vertices.reserve(cap),
            Role::Face(_) => triangles.reserve(cap),
            _ => {}
        }
        for k in 0..el.count {
            let at = |e: String| format!("element '{}' #{k}: {e}", show(&el.name));
            let mut xyz = [0.0f32; 3];
            reader.begin().map_err(at)?;
            for (pi, prop) in el.props.iter().enumerate() {
                match prop {
                    Prop::Scalar { ty, .. } => {
                        let v = reader.read(*ty).map_err(at)?;
                        if let Role::Vertex(axes) = role {
                            if let Some(a) = axes.iter().position(|&i| i == pi) {
                                let c = v.as_f64() as f32;
                                if !c.is_finite() {
                                    return Err(at(format!(
                                        "coordinate {} is NaN, infinite or beyond the f32 range",
                                        v.as_f64()
                                    )));
                                }
                                xyz[a] = c;
                            }
                        }
                    }
                    Prop::List { count, item, .. } => {
                        let len = match reader.read(*count).map_err(at)? {
                            Value::Int(c) if c >= 0 => c as u64,
                            Value::Int(c) => return Err(at(format!("negative list length {c}"))),
                            Value::Float(_) => {
                                return Err(at("a list length is not an integer".into()))
                            }
                        };
                        let which = match role {
                            Role::Face(i) if *i == pi => 1,
                            Role::Strips(i) if *i == pi => 2,
                            _ => 0,
                        };
                        poly.clear();
                        for j in 0..len {
                            let v = reader.read(*item).map_err(at)?;
                            if which == 0 {
                                continue;
                            }
                            let Value::Int(i) = v else {
                                return Err(at("a vertex index is not an integer".into()));
                            };
                            if which == 2 && i == -1 {
                                crate::push_strip(&poly, &mut triangles);
                                poly.clear();
                                continue;
                            }
                            if i < 0 || i as u64 >= nverts {
                                return Err(at(format!(
                                    "index {j} of the list is {i}, but the file has {nverts} \
                                     vertices"
                                )));
                            }
                            // nverts <= u32::MAX is checked when the mesh is built; an index
                            // beyond it is out of range anyway.
                            let i = u32::try_from(i).map_err(|_| {
                                at(format!("vertex index {i} exceeds the u32 range"))
                            })?;
                            poly.push(i);
                        }
                        match which {
                            1 => {
                                if poly.len() < 3 {
                                    return Err(at(format!(
                                        "a face needs at least 3 corners, found {}",
                                        poly.len()
                                    )));
                                }
                                crate::push_fan(&poly, &mut triangles);
                            }
                            2 => crate::push_strip(&poly, &mut triangles),
                            _ => {}
                        }
                    }
                }
            }
            reader.end().map_err(at)?;
            if let Role::Vertex(_) = role {
                vertices.push(xyz);
            }
        }
    }
    let trailing = match &mut reader {
        Body::Binary { data, pos, .. } => data
            .get(*pos..)
            .unwrap_or(&[])
            .iter()
            .filter(|b| !b.is_ascii_whitespace())
            .count(),
        Body::Ascii { rest, .. } => rest.iter().filter(|b| !b.is_ascii_whitespace()).count(),
    };
    if trailing > 0 {
        return Err(format!(
            "{trailing} bytes of unexpected data after the last element (wrong counts in the \
             header?)"
        ));
    }
    Ok((vertices, triangles))
}

#[cfg(test)]
mod tests {
    use super::*;

    const ASCII: &[u8] = b"ply\nformat ascii 1.0\ncomment hi\nelement vertex 4\n\
        property float x\nproperty float y\nproperty double z\nproperty uchar red\n\
        element face 1\nproperty list uchar int vertex_indices\n\
        element tristrips 1\nproperty list int int vertex_indices\nend_header\n\
        0 0 0 1\n1 0 0 2\n1 1 0 3\n0 1 0 4\n4 0 1 2 3\n7 0 1 2 -1 2 3 0\n";

    #[test]
    fn ascii_faces_and_strips() {
        let (v, t) = parse(ASCII).unwrap();
        assert_eq!(v.len(), 4);
        assert_eq!(t, vec![[0, 1, 2], [0, 2, 3], [0, 1, 2], [2, 3, 0]]);
    }

    #[test]
    fn hostile_counts() {
        let s = b"ply\nformat binary_little_endian 1.0\nelement vertex 1099511627776\n\
                  property float x\nproperty float y\nproperty float z\nelement face 1\n\
                  property list uchar int vertex_indices\nend_header\n";
        let e = parse(s).unwrap_err();
        assert!(e.contains("1099511627776"), "{e}");
        let mut a = ASCII.to_vec();
        a.extend_from_slice(b"5\n");
        assert!(parse(&a).unwrap_err().contains("after the last element"));
        assert!(parse(&ASCII[..ASCII.len() - 3]).is_err());
    }
}
