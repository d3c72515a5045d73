//! glTF 2.0 and GLB (see [`crate::Format::Gltf`]).
//!
//! The `gltf` crate parses and validates the JSON document (every index it holds names an
//! existing object). Everything that touches bytes is ours and bounds-checked: the GLB
//! container (the crate's GLB reader subtracts before it checks a length), buffers, buffer
//! views and accessors (the crate's accessor reader computes `count - 1` and slice ends
//! unchecked and asserts on element sizes).

use std::borrow::Cow;
use std::path::Path;

use base64::Engine as _;
use gltf::accessor::{DataType, Dimensions};
use gltf::mesh::Mode;
use gltf::Semantic;

type Mat = [[f64; 4]; 4]; // column-major, m[col][row], as glTF stores matrices

const IDENTITY: Mat = [
    [1.0, 0.0, 0.0, 0.0],
    [0.0, 1.0, 0.0, 0.0],
    [0.0, 0.0, 1.0, 0.0],
    [0.0, 0.0, 0.0, 1.0],
];

/// Extensions that change nothing about positions and triangles.
fn harmless_extension(name: &str) -> bool {
    name.starts_with("KHR_materials_")
        || matches!(
            name,
            "KHR_texture_transform"
                | "KHR_texture_basisu"
                | "KHR_lights_punctual"
                | "EXT_texture_webp"
                | "EXT_texture_avif"
        )
}

/// Vertices and triangles of a glTF or GLB file. `dir` is where external buffers live.
pub(crate) fn parse(bytes: &[u8], dir: Option<&Path>) -> Result<crate::Parsed, String> {
    let (json, bin) = if bytes.starts_with(b"glTF") {
        split_glb(bytes)?
    } else {
        (bytes, None)
    };
    let root: gltf::json::Root =
        gltf::json::deserialize::from_slice(json).map_err(|e| format!("invalid glTF JSON: {e}"))?;
    if let Some(ext) = root
        .extensions_required
        .iter()
        .find(|e| !harmless_extension(e))
    {
        return Err(format!(
            "the file requires glTF extension {ext}, which this loader does not support"
        ));
    }
    let doc = validated(root, json)?;
    let buffers = doc
        .buffers()
        .map(|b| buffer_data(&b, bin, dir))
        .collect::<Result<Vec<_>, _>>()?;

    let mut out = Out::default();
    let scene = doc.default_scene().or_else(|| doc.scenes().next());
    match scene {
        Some(scene) => {
            let mut visited = vec![false; doc.nodes().len()];
            let mut stack: Vec<(gltf::Node, Mat)> = scene.nodes().map(|n| (n, IDENTITY)).collect();
            stack.reverse();
            while let Some((node, parent)) = stack.pop() {
                let seen = visited
                    .get_mut(node.index())
                    .ok_or("a node index out of range")?;
                if *seen {
                    return Err(format!(
                        "node {} is reached twice from scene {} (a cycle or a shared child)",
                        node.index(),
                        scene.index()
                    ));
                }
                *seen = true;
                let world = mul(&parent, &local_matrix(&node)?);
                if let Some(mesh) = node.mesh() {
                    out.add_mesh(&mesh, &world, &buffers)
                        .map_err(|e| format!("node {}: {e}", node.index()))?;
                }
                let first = stack.len();
                stack.extend(node.children().map(|c| (c, world)));
                stack[first..].reverse();
            }
        }
        None => {
            for mesh in doc.meshes() {
                out.add_mesh(&mesh, &IDENTITY, &buffers)?;
            }
        }
    }
    Ok((out.vertices, out.triangles))
}

/// The document, if the `gltf` crate's validation finds nothing wrong but what we tolerate:
/// missing `min`/`max` on accessors (required by the spec for POSITION, unused here, and
/// often omitted by exporters) and required extensions that [`harmless_extension`] accepts
/// (which the crate reports as unsupported unless built with their features).
fn validated(root: gltf::json::Root, json: &[u8]) -> Result<gltf::Document, String> {
    use gltf::json::validation::{Checked, Error as V};
    // The crate's own primitive check indexes `accessors[POSITION]` before the index has been
    // checked (a panic on a bad index): check it first.
    for (m, mesh) in root.meshes.iter().enumerate() {
        for (p, prim) in mesh.primitives.iter().enumerate() {
            if let Some(i) = prim.attributes.get(&Checked::Valid(Semantic::Positions)) {
                if i.value() >= root.accessors.len() {
                    return Err(format!(
                        "invalid glTF: meshes[{m}].primitives[{p}] POSITION names accessor {},                          but there are {}",
                        i.value(),
                        root.accessors.len()
                    ));
                }
            }
        }
    }
    match gltf::Document::from_json(root) {
        Ok(doc) => Ok(doc),
        Err(gltf::Error::Validation(errors)) => {
            let serious: Vec<String> = errors
                .iter()
                .filter(|(path, e)| {
                    let p = path.as_str();
                    let tolerated = (matches!(e, V::Missing)
                        && (p.ends_with(".min") || p.ends_with(".max")))
                        || (matches!(e, V::Unsupported) && p.starts_with("extensionsRequired"));
                    !tolerated
                })
                .map(|(path, e)| format!("{path}: {e}"))
                .collect();
            if serious.is_empty() {
                // `from_json` consumed the root: parse the same JSON again.
                let root = gltf::json::deserialize::from_slice(json)
                    .map_err(|e| format!("invalid glTF JSON: {e}"))?;
                Ok(gltf::Document::from_json_without_validation(root))
            } else {
                let n = serious.len();
                let mut msg = serious.into_iter().take(5).collect::<Vec<_>>().join("; ");
                if n > 5 {
                    msg.push_str(&format!("; and {} more", n - 5));
                }
                Err(format!("invalid glTF: {msg}"))
            }
        }
        Err(e) => Err(format!("invalid glTF: {e}")),
    }
}

#[derive(Default)]
struct Out {
    vertices: Vec<[f32; 3]>,
    triangles: Vec<[u32; 3]>,
}

impl Out {
    fn add_mesh(
        &mut self,
        mesh: &gltf::Mesh,
        m: &Mat,
        buffers: &[Cow<[u8]>],
    ) -> Result<(), String> {
        let mirror = det3(m) < 0.0;
        // Primitives of one instance that share a POSITION accessor share its vertices.
        let mut placed: Vec<(usize, u32, u32)> = Vec::new(); // (accessor, base, count)
        for prim in mesh.primitives() {
            let at = |e: String| format!("mesh {} primitive {}: {e}", mesh.index(), prim.index());
            let mode = prim.mode();
            if matches!(
                mode,
                Mode::Points | Mode::Lines | Mode::LineLoop | Mode::LineStrip
            ) {
                continue;
            }
            let Some(pos) = prim.get(&Semantic::Positions) else {
                // glTF: a primitive without positions is not drawn.
                continue;
            };
            let (base, nverts) = match placed.iter().find(|p| p.0 == pos.index()) {
                Some(&(_, base, n)) => (base, n),
                None => {
                    let base = self.add_positions(&pos, m, buffers).map_err(at)?;
                    let n =
                        u32::try_from(pos.count()).map_err(|_| at("too many vertices".into()))?;
                    placed.push((pos.index(), base, n));
                    (base, n)
                }
            };
            let idx: Vec<u32> = match prim.indices() {
                Some(acc) => read_indices(&acc, buffers, nverts).map_err(at)?,
                None => (0..nverts).collect(),
            };
            let mut tris: Vec<[u32; 3]> = Vec::new();
            match mode {
                Mode::Triangles => {
                    if !idx.len().is_multiple_of(3) {
                        return Err(at(format!(
                            "{} indices for TRIANGLES, not a multiple of 3",
                            idx.len()
                        )));
                    }
                    tris.extend(idx.chunks_exact(3).map(|c| [c[0], c[1], c[2]]));
                }
                Mode::TriangleStrip => crate::push_strip(&idx, &mut tris),
                Mode::TriangleFan => {
                    if let Some((&first, rest)) = idx.split_first() {
                        for w in rest.windows(2) {
                            if w[0] != first && w[1] != first && w[0] != w[1] {
                                tris.push([first, w[0], w[1]]);
                            }
                        }
                    }
                }
                _ => {}
            }
            self.triangles
                .try_reserve(tris.len())
                .map_err(|_| at("out of memory".into()))?;
            for t in tris {
                let t = t.map(|i| i + base); // base + i < base + nverts, checked in add_positions
                self.triangles
                    .push(if mirror { [t[0], t[2], t[1]] } else { t });
            }
        }
        Ok(())
    }

    /// Appends the transformed positions of `acc`; returns the index of the first.
    fn add_positions(
        &mut self,
        acc: &gltf::Accessor,
        m: &Mat,
        buffers: &[Cow<[u8]>],
    ) -> Result<u32, String> {
        if acc.dimensions() != Dimensions::Vec3 || acc.data_type() != DataType::F32 {
            return Err(format!(
                "POSITION accessor {} is {:?} of {:?}; only VEC3 of FLOAT is supported",
                acc.index(),
                acc.dimensions(),
                acc.data_type()
            ));
        }
        let base = u32::try_from(self.vertices.len())
            .ok()
            .filter(|b| {
                b.checked_add(u32::try_from(acc.count()).unwrap_or(u32::MAX))
                    .is_some()
            })
            .ok_or("more vertices than u32 indices can address")?;
        let (data, stride) = accessor_bytes(acc, buffers, 12)?;
        self.vertices
            .try_reserve(acc.count())
            .map_err(|_| "out of memory".to_string())?;
        for k in 0..acc.count() {
            let e = data
                .get(k * stride..k * stride + 12)
                .ok_or("accessor data out of range")?;
            let f = |o: usize| f32::from_le_bytes([e[o], e[o + 1], e[o + 2], e[o + 3]]) as f64;
            let p = [f(0), f(4), f(8)];
            if !p.iter().all(|c| c.is_finite()) {
                return Err(format!(
                    "POSITION accessor {} element {k} is NaN or infinite",
                    acc.index()
                ));
            }
            let mut q = [0.0f32; 3];
            for (r, out) in q.iter_mut().enumerate() {
                let v = m[0][r] * p[0] + m[1][r] * p[1] + m[2][r] * p[2] + m[3][r];
                *out = v as f32;
                if !out.is_finite() {
                    return Err(format!(
                        "POSITION accessor {} element {k} is not finite after the node transform",
                        acc.index()
                    ));
                }
            }
            self.vertices.push(q);
        }
        Ok(base)
    }
}

fn read_indices(
    acc: &gltf::Accessor,
    buffers: &[Cow<[u8]>],
    nverts: u32,
) -> Result<Vec<u32>, String> {
    let size = match (acc.dimensions(), acc.data_type()) {
        (Dimensions::Scalar, DataType::U8) => 1,
        (Dimensions::Scalar, DataType::U16) => 2,
        (Dimensions::Scalar, DataType::U32) => 4,
        (d, t) => {
            return Err(format!(
                "index accessor {} is {d:?} of {t:?}; expected SCALAR unsigned byte/short/int",
                acc.index()
            ))
        }
    };
    let (data, stride) = accessor_bytes(acc, buffers, size)?;
    let mut out = Vec::new();
    out.try_reserve(acc.count())
        .map_err(|_| "out of memory".to_string())?;
    for k in 0..acc.count() {
        let e = data
            .get(k * stride..k * stride + size)
            .ok_or("accessor data out of range")?;
        let i = match *e {
            [a] => a as u32,
            [a, b] => u16::from_le_bytes([a, b]) as u32,
            [a, b, c, d] => u32::from_le_bytes([a, b, c, d]),
            _ => return Err("accessor data out of range".to_string()),
        };
        if i >= nverts {
            return Err(format!(
                "index accessor {} element {k} is {i}, but the primitive has {nverts} vertices",
                acc.index()
            ));
        }
        out.push(i);
    }
    Ok(out)
}

/// The bytes of an accessor's buffer view from the accessor's offset on, and its stride; every
/// element `k < count` lies in `data[k * stride..k * stride + elem]`.
fn accessor_bytes<'b>(
    acc: &gltf::Accessor,
    buffers: &'b [Cow<[u8]>],
    elem: usize,
) -> Result<(&'b [u8], usize), String> {
    let a = acc.index();
    if acc.sparse().is_some() {
        return Err(format!("accessor {a} is sparse, which is not supported"));
    }
    let view = acc.view().ok_or_else(|| {
        format!("accessor {a} has no buffer view (all zeros), which is not supported")
    })?;
    let buf = buffers
        .get(view.buffer().index())
        .ok_or_else(|| format!("buffer view {} names a missing buffer", view.index()))?;
    let vdata = view
        .offset()
        .checked_add(view.length())
        .and_then(|end| buf.get(view.offset()..end))
        .ok_or_else(|| {
            format!(
                "buffer view {} (bytes {}..+{}) runs past the end of buffer {} ({} bytes)",
                view.index(),
                view.offset(),
                view.length(),
                view.buffer().index(),
                buf.len()
            )
        })?;
    let stride = view.stride().unwrap_or(elem);
    if stride < elem {
        return Err(format!(
            "buffer view {} has byteStride {stride}, less than the element size {elem}",
            view.index()
        ));
    }
    let count = acc.count();
    let data = vdata.get(acc.offset()..).unwrap_or(&[]);
    let need = match count {
        0 => Some(0),
        c => (c - 1)
            .checked_mul(stride)
            .and_then(|x| x.checked_add(elem)),
    };
    if acc.offset() > vdata.len() || need.is_none_or(|n| n > data.len()) {
        return Err(format!(
            "accessor {a} ({count} elements from byte {}) runs past the end of buffer view {} \
             ({} bytes)",
            acc.offset(),
            view.index(),
            vdata.len()
        ));
    }
    Ok((data, stride))
}

fn buffer_data<'b>(
    b: &gltf::Buffer,
    bin: Option<&'b [u8]>,
    dir: Option<&Path>,
) -> Result<Cow<'b, [u8]>, String> {
    let i = b.index();
    let data: Cow<[u8]> = match b.source() {
        gltf::buffer::Source::Bin => {
            if i != 0 {
                return Err(format!(
                    "buffer {i} has no uri (only buffer 0 may use the GLB BIN chunk)"
                ));
            }
            Cow::Borrowed(bin.ok_or("buffer 0 has no uri and the file has no GLB BIN chunk")?)
        }
        gltf::buffer::Source::Uri(uri) => {
            if let Some(rest) = uri.strip_prefix("data:") {
                let (_, payload) = rest
                    .split_once(";base64,")
                    .ok_or_else(|| format!("buffer {i}: a data: URI that is not base64"))?;
                let bytes = base64::engine::general_purpose::STANDARD
                    .decode(payload)
                    .map_err(|e| format!("buffer {i}: bad base64 data: {e}"))?;
                Cow::Owned(bytes)
            } else if uri.contains("://") {
                return Err(format!("buffer {i}: remote URI '{uri}' is not supported"));
            } else {
                let dir = dir.ok_or_else(|| {
                    format!(
                        "buffer {i} is in the external file '{uri}'; load the .gltf by path so it \
                         can be found"
                    )
                })?;
                let rel = percent_decode(uri)
                    .ok_or_else(|| format!("buffer {i}: bad percent-encoding in '{uri}'"))?;
                let p = dir.join(rel);
                Cow::Owned(
                    std::fs::read(&p)
                        .map_err(|e| format!("buffer {i}: cannot read '{}': {e}", p.display()))?,
                )
            }
        }
    };
    let len = b.length();
    match data {
        Cow::Borrowed(d) => d.get(..len).map(Cow::Borrowed),
        Cow::Owned(mut d) if d.len() >= len => {
            d.truncate(len);
            Some(Cow::Owned(d))
        }
        Cow::Owned(_) => None,
    }
    .ok_or_else(|| format!("buffer {i} is shorter than its byteLength {len}"))
}

fn percent_decode(s: &str) -> Option<String> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut k = 0;
    while let Some(&c) = b.get(k) {
        if c == b'%' {
            let hex = std::str::from_utf8(b.get(k + 1..k + 3)?).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            k += 3;
        } else {
            out.push(c);
            k += 1;
        }
    }
    String::from_utf8(out).ok()
}

/// The JSON chunk and the optional BIN chunk of a GLB file, bounds-checked.
fn split_glb(bytes: &[u8]) -> Result<(&[u8], Option<&[u8]>), String> {
    let u32_at = |o: usize| {
        bytes
            .get(o..o + 4)
            .map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as usize)
    };
    let version = u32_at(4).ok_or("GLB header truncated")?;
    if version != 2 {
        return Err(format!("GLB version {version}; only glTF 2.0 is supported"));
    }
    let total = u32_at(8).ok_or("GLB header truncated")?;
    if total != bytes.len() {
        return Err(format!(
            "the GLB header says {total} bytes, but the file has {}",
            bytes.len()
        ));
    }
    let mut pos = 12;
    let mut json = None;
    let mut bin = None;
    while pos < bytes.len() {
        let len = u32_at(pos).ok_or("GLB chunk header truncated")?;
        let ty = bytes
            .get(pos + 4..pos + 8)
            .ok_or("GLB chunk header truncated")?;
        let data = (pos + 8)
            .checked_add(len)
            .and_then(|end| bytes.get(pos + 8..end))
            .ok_or_else(|| format!("GLB chunk at byte {pos} ({len} bytes) runs past the end"))?;
        match ty {
            b"JSON" if json.is_none() && pos == 12 => json = Some(data),
            b"BIN\0" if json.is_some() && bin.is_none() => bin = Some(data),
            b"JSON" | b"BIN\0" => {
                return Err(format!("misplaced or repeated GLB chunk at byte {pos}"))
            }
            _ => {} // unknown chunks are ignored, as the spec says
        }
        pos += 8 + len;
    }
    Ok((json.ok_or("GLB without a JSON chunk")?, bin))
}

fn local_matrix(node: &gltf::Node) -> Result<Mat, String> {
    let m = match node.transform() {
        gltf::scene::Transform::Matrix { matrix } => matrix.map(|c| c.map(f64::from)),
        gltf::scene::Transform::Decomposed {
            translation: t,
            rotation: r,
            scale: s,
        } => {
            let [x, y, z, w] = r.map(f64::from);
            let n = (x * x + y * y + z * z + w * w).sqrt();
            if !(n > 0.0 && n.is_finite()) {
                return Err(format!(
                    "node {}: rotation quaternion has zero length",
                    node.index()
                ));
            }
            let (x, y, z, w) = (x / n, y / n, z / n, w / n);
            let rot = [
                [
                    1.0 - 2.0 * (y * y + z * z),
                    2.0 * (x * y + z * w),
                    2.0 * (x * z - y * w),
                ],
                [
                    2.0 * (x * y - z * w),
                    1.0 - 2.0 * (x * x + z * z),
                    2.0 * (y * z + x * w),
                ],
                [
                    2.0 * (x * z + y * w),
                    2.0 * (y * z - x * w),
                    1.0 - 2.0 * (x * x + y * y),
                ],
            ];
            let mut m = IDENTITY;
            for c in 0..3 {
                for r in 0..3 {
                    m[c][r] = rot[c][r] * f64::from(s[c]);
                }
                m[3][c] = f64::from(t[c]);
            }
            m
        }
    };
    if !m.iter().flatten().all(|v| v.is_finite()) {
        return Err(format!("node {}: non-finite transform", node.index()));
    }
    Ok(m)
}

fn mul(a: &Mat, b: &Mat) -> Mat {
    let mut m = [[0.0; 4]; 4];
    for (c, col) in m.iter_mut().enumerate() {
        for (r, v) in col.iter_mut().enumerate() {
            *v = (0..4).map(|k| a[k][r] * b[c][k]).sum();
        }
    }
    m
}

fn det3(m: &Mat) -> f64 {
    m[0][0] * (m[1][1] * m[2][2] - m[2][1] * m[1][2])
        - m[1][0] * (m[0][1] * m[2][2] - m[2][1] * m[0][2])
        + m[2][0] * (m[0][1] * m[1][2] - m[1][1] * m[0][2])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quaternion_matches_gltf_crate() {
        // 90° about z: x -> y.
        let h = std::f64::consts::FRAC_1_SQRT_2 as f32;
        let json = format!(
            r#"{{"asset":{{"version":"2.0"}},"nodes":[{{"rotation":[0,0,{h},{h}],"translation":[1,2,3]}}]}}"#
        );
        let root: gltf::json::Root = gltf::json::deserialize::from_slice(json.as_bytes()).unwrap();
        let doc = gltf::Document::from_json(root).unwrap();
        let node = doc.nodes().next().unwrap();
        let ours = local_matrix(&node).unwrap();
        let theirs = node.transform().matrix();
        for c in 0..4 {
            for r in 0..4 {
                assert!((ours[c][r] - theirs[c][r] as f64).abs() < 1e-6, "{c} {r}");
            }
        }
        assert!((ours[0][1] - 1.0).abs() < 1e-6);
    }
}
