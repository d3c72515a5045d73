//! A small software renderer for `isect bounds --png`: the mesh as flat-shaded triangles
//! through a z-buffer, in an orthographic three-quarter view, with bounding volumes drawn over
//! it as coloured wireframes (full colour where visible, faint where the mesh hides them), a
//! legend and a caption, written as an 8-bit RGB PNG.

use isect::f32::bound::hull::Hull;
use isect::f32::Vec3;
use isect::mesh::TriMesh;
use std::io::BufWriter;
use std::path::Path;

/// One volume drawn over the mesh.
pub struct Overlay {
    /// Legend text.
    pub label: String,
    /// RGB colour.
    pub color: [u8; 3],
    /// World-space segments.
    pub segments: Vec<(Vec3, Vec3)>,
    /// Spheres whose outline (the view-facing great circle) is drawn too.
    pub circles: Vec<(Vec3, f32)>,
    /// Thin, translucent lines (for dense wireframes such as a hull's).
    pub thin: bool,
}

/// Picture size (pixels) and the legend strip's height.
const W: usize = 960;
const H: usize = 720;
const LEGEND_H: usize = 64;
const BACKGROUND: [u8; 3] = [250, 250, 247];
const MESH: [f32; 3] = [0.74, 0.76, 0.80];

/// The 12 edges of a box with centre `c`, unit axes and half-extents.
pub fn box_edges(c: Vec3, axes: [Vec3; 3], half: Vec3) -> Vec<(Vec3, Vec3)> {
    let corner = |i: usize| {
        let s = |k: usize| if i >> k & 1 == 1 { 1.0 } else { -1.0 };
        c + axes[0] * (half.x * s(0)) + axes[1] * (half.y * s(1)) + axes[2] * (half.z * s(2))
    };
    let mut e = Vec::with_capacity(12);
    for i in 0..8usize {
        for k in 0..3 {
            let j = i | (1 << k);
            if j != i {
                e.push((corner(i), corner(j)));
            }
        }
    }
    e
}

fn circle(c: Vec3, u: Vec3, v: Vec3, r: f32, n: usize) -> Vec<(Vec3, Vec3)> {
    let at = |k: usize| {
        let t = k as f32 / n as f32 * std::f32::consts::TAU;
        c + (u * t.cos() + v * t.sin()) * r
    };
    (0..n).map(|k| (at(k), at(k + 1))).collect()
}

/// Three great circles of a sphere (in the coordinate planes).
pub fn great_circles(c: Vec3, r: f32) -> Vec<(Vec3, Vec3)> {
    let mut s = circle(c, Vec3::X, Vec3::Y, r, 96);
    s.extend(circle(c, Vec3::Y, Vec3::Z, r, 96));
    s.extend(circle(c, Vec3::Z, Vec3::X, r, 96));
    s
}

/// The edges of a hull: for a solid, those between faces of different planes (the diagonals
/// of flat faces are left out); for a polygon, its boundary; for a segment, itself.
pub fn hull_edges(h: &Hull) -> Vec<(Vec3, Vec3)> {
    let v = |i: u32| h.vertices.get(i as usize).copied().unwrap_or(Vec3::ZERO);
    match h.dim {
        3 => {
            let mut edges: std::collections::HashMap<(u32, u32), Vec<usize>> = Default::default();
            for (fi, f) in h.faces.iter().enumerate() {
                for (a, b) in [(f[0], f[1]), (f[1], f[2]), (f[2], f[0])] {
                    edges.entry((a.min(b), a.max(b))).or_default().push(fi);
                }
            }
            let normal = |fi: usize| h.planes.get(fi).map(|p| p.normal).unwrap_or(Vec3::ZERO);
            let mut out: Vec<_> = edges
                .into_iter()
                .filter(|(_, fs)| match fs.as_slice() {
                    [a, b] => normal(*a).dot(normal(*b)) < 1.0 - 1e-5,
                    _ => true,
                })
                .map(|((a, b), _)| (v(a), v(b)))
                .collect();
            out.sort_by(|x, y| {
                x.0.to_array()
                    .partial_cmp(&y.0.to_array())
                    .unwrap_or(std::cmp::Ordering::Equal)
            });
            out
        }
        2 => {
            let n = h.vertices.len();
            (0..n)
                .map(|i| (h.vertices[i], h.vertices[(i + 1) % n]))
                .collect()
        }
        1 if h.vertices.len() >= 2 => vec![(h.vertices[0], h.vertices[1])],
        _ => Vec::new(),
    }
}

/// The orthographic three-quarter camera: right, up and forward (into the screen) axes.
struct View {
    right: Vec3,
    up: Vec3,
    fwd: Vec3,
    scale: f32,
    ox: f32,
    oy: f32,
}

impl View {
    /// The forward axis: yaw 35° and pitch 25° (looking down at a y-up model).
    fn forward() -> Vec3 {
        let (yaw, pitch) = (35f32.to_radians(), 25f32.to_radians());
        Vec3::new(
            -yaw.sin() * pitch.cos(),
            -pitch.sin(),
            -yaw.cos() * pitch.cos(),
        )
    }

    /// The right and up axes of the view.
    fn axes() -> (Vec3, Vec3) {
        let yaw = 35f32.to_radians();
        let right = Vec3::new(yaw.cos(), 0.0, -yaw.sin());
        (right, right.cross(Self::forward()).normalize())
    }

    /// The three-quarter view, fitted to the picture so every point shows.
    fn fit(points: impl Iterator<Item = Vec3>) -> View {
        let fwd = Self::forward();
        let (right, up) = Self::axes();
        let mut v = View {
            right,
            up,
            fwd,
            scale: 1.0,
            ox: 0.0,
            oy: 0.0,
        };
        let (mut lo, mut hi) = ([f32::INFINITY; 2], [f32::NEG_INFINITY; 2]);
        for p in points {
            let (x, y) = (p.dot(right), p.dot(v.up));
            if x.is_finite() && y.is_finite() {
                lo = [lo[0].min(x), lo[1].min(y)];
                hi = [hi[0].max(x), hi[1].max(y)];
            }
        }
        if lo[0].is_nan() || lo[0] > hi[0] {
            lo = [-1.0; 2];
            hi = [1.0; 2];
        }
        let (w, h) = ((W - 40) as f32, (H - LEGEND_H - 40) as f32);
        let span = ((hi[0] - lo[0]) / w)
            .max((hi[1] - lo[1]) / h)
            .max(f32::MIN_POSITIVE);
        v.scale = 1.0 / span;
        v.ox = W as f32 / 2.0 - (lo[0] + hi[0]) / 2.0 * v.scale;
        v.oy = (H - LEGEND_H) as f32 / 2.0 + (lo[1] + hi[1]) / 2.0 * v.scale;
        v
    }

    /// Screen x, y (pixels, y down) and depth (larger is farther).
    fn project(&self, p: Vec3) -> (f32, f32, f32) {
        (
            p.dot(self.right) * self.scale + self.ox,
            self.oy - p.dot(self.up) * self.scale,
            p.dot(self.fwd) * self.scale,
        )
    }
}

struct Canvas {
    rgb: Vec<[u8; 3]>,
    z: Vec<f32>,
}

impl Canvas {
    fn new() -> Self {
        Canvas {
            rgb: vec![BACKGROUND; W * H],
            z: vec![f32::INFINITY; W * H],
        }
    }

    fn triangle(
        &mut self,
        a: (f32, f32, f32),
        b: (f32, f32, f32),
        c: (f32, f32, f32),
        color: [u8; 3],
    ) {
        let area = (b.0 - a.0) * (c.1 - a.1) - (b.1 - a.1) * (c.0 - a.0);
        if area.is_nan() || area.abs() <= 1e-12 {
            return;
        }
        let x0 = a.0.min(b.0).min(c.0).floor().max(0.0) as usize;
        let x1 = (a.0.max(b.0).max(c.0).ceil() as isize).clamp(0, W as isize - 1) as usize;
        let y0 = a.1.min(b.1).min(c.1).floor().max(0.0) as usize;
        let y1 =
            (a.1.max(b.1).max(c.1).ceil() as isize).clamp(0, (H - LEGEND_H) as isize - 1) as usize;
        for y in y0..=y1 {
            for x in x0..=x1 {
                let (px, py) = (x as f32 + 0.5, y as f32 + 0.5);
                let w0 = ((b.0 - px) * (c.1 - py) - (b.1 - py) * (c.0 - px)) / area;
                let w1 = ((c.0 - px) * (a.1 - py) - (c.1 - py) * (a.0 - px)) / area;
                let w2 = 1.0 - w0 - w1;
                if w0 < 0.0 || w1 < 0.0 || w2 < 0.0 {
                    continue;
                }
                let z = w0 * a.2 + w1 * b.2 + w2 * c.2;
                let i = y * W + x;
                if z < self.z[i] {
                    self.z[i] = z;
                    self.rgb[i] = color;
                }
            }
        }
    }

    fn blend(&mut self, x: isize, y: isize, color: [u8; 3], alpha: f32) {
        if x < 0 || y < 0 || x >= W as isize || y >= H as isize {
            return;
        }
        let i = y as usize * W + x as usize;
        let p = &mut self.rgb[i];
        for k in 0..3 {
            p[k] = (p[k] as f32 * (1.0 - alpha) + color[k] as f32 * alpha).round() as u8;
        }
    }

    /// A segment with depth: opaque where in front of the mesh, faint behind it; 2 px wide, or
    /// 1 px and translucent when `thin`.
    fn line(&mut self, a: (f32, f32, f32), b: (f32, f32, f32), color: [u8; 3], thin: bool) {
        let steps = ((b.0 - a.0).abs().max((b.1 - a.1).abs()).ceil() as usize).clamp(1, 20_000);
        for s in 0..=steps {
            let t = s as f32 / steps as f32;
            let (x, y, z) = (
                a.0 + (b.0 - a.0) * t,
                a.1 + (b.1 - a.1) * t,
                a.2 + (b.2 - a.2) * t,
            );
            let (xi, yi) = (x.floor() as isize, y.floor() as isize);
            let hidden = if xi >= 0 && yi >= 0 && (xi as usize) < W && (yi as usize) < H {
                let zb = self.z[yi as usize * W + xi as usize];
                z > zb + 1.5
            } else {
                false
            };
            let alpha = match (hidden, thin) {
                (false, false) => 1.0,
                (true, false) => 0.28,
                (false, true) => 0.5,
                (true, true) => 0.12,
            };
            let px: &[(isize, isize)] = if thin {
                &[(0, 0)]
            } else {
                &[(0, 0), (1, 0), (0, 1), (1, 1)]
            };
            for (dx, dy) in px {
                self.blend(xi + dx, yi + dy, color, alpha);
            }
        }
    }

    fn rect(&mut self, x: usize, y: usize, w: usize, h: usize, color: [u8; 3]) {
        for yy in y..(y + h).min(H) {
            for xx in x..(x + w).min(W) {
                self.rgb[yy * W + xx] = color;
            }
        }
    }

    /// Text in the 5×7 font at `scale`; returns the x after the last glyph.
    fn text(&mut self, x: usize, y: usize, s: &str, scale: usize, color: [u8; 3]) -> usize {
        let mut cx = x;
        for ch in s.chars() {
            let g = glyph(ch);
            for (row, bits) in g.iter().enumerate() {
                for col in 0..5 {
                    if bits >> (4 - col) & 1 == 1 {
                        self.rect(cx + col * scale, y + row * scale, scale, scale, color);
                    }
                }
            }
            cx += 6 * scale;
        }
        cx
    }
}

/// Renders the mesh with the overlays and writes the PNG.
pub fn render_png(
    mesh: &TriMesh,
    overlays: &[Overlay],
    caption: &str,
    out: &Path,
) -> Result<(), String> {
    let verts: Vec<Vec3> = mesh.vertices.iter().map(|v| Vec3::from(*v)).collect();
    let used = mesh.referenced_mask();
    let fit_pts = verts
        .iter()
        .zip(&used)
        .filter(|(_, u)| **u)
        .map(|(v, _)| *v)
        .chain(
            overlays
                .iter()
                .flat_map(|o| o.segments.iter().flat_map(|s| [s.0, s.1])),
        );
    // The outline of a sphere is a circle of its radius in the view plane: fit its extremes.
    let (right, up) = View::axes();
    let outline = overlays.iter().flat_map(|o| {
        o.circles
            .iter()
            .flat_map(move |&(c, r)| [c + right * r, c - right * r, c + up * r, c - up * r])
    });
    let view = View::fit(fit_pts.chain(outline));
    let mut c = Canvas::new();
    let light = (view.up * 0.6 - view.right * 0.4 - view.fwd).normalize();
    let proj: Vec<(f32, f32, f32)> = verts.iter().map(|v| view.project(*v)).collect();
    for t in &mesh.triangles {
        let (Some(&a), Some(&b), Some(&cc)) = (
            verts.get(t[0] as usize),
            verts.get(t[1] as usize),
            verts.get(t[2] as usize),
        ) else {
            continue;
        };
        let n = (b - a).cross(cc - a).normalize_or_zero();
        let shade = 0.25 + 0.75 * n.dot(light).abs();
        let col = MESH.map(|m| (m * shade * 255.0).clamp(0.0, 255.0) as u8);
        c.triangle(
            proj[t[0] as usize],
            proj[t[1] as usize],
            proj[t[2] as usize],
            col,
        );
    }
    for o in overlays {
        for (a, b) in &o.segments {
            c.line(view.project(*a), view.project(*b), o.color, o.thin);
        }
        for (center, r) in &o.circles {
            for (a, b) in circle(*center, view.right, view.up, *r, 128) {
                c.line(view.project(a), view.project(b), o.color, o.thin);
            }
        }
    }
    // Legend strip: a swatch and the label of each volume, then the caption.
    let top = H - LEGEND_H;
    c.rect(0, top, W, LEGEND_H, [236, 236, 232]);
    let mut x = 16;
    for o in overlays {
        c.rect(x, top + 12, 28, 6, o.color);
        x = c.text(x + 36, top + 8, &o.label, 2, [30, 30, 30]) + 28;
    }
    c.text(16, top + 38, caption, 2, [80, 80, 80]);
    write_png(out, &c.rgb)
}

fn write_png(out: &Path, rgb: &[[u8; 3]]) -> Result<(), String> {
    let file = std::fs::File::create(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let mut enc = png::Encoder::new(BufWriter::new(file), W as u32, H as u32);
    enc.set_color(png::ColorType::Rgb);
    enc.set_depth(png::BitDepth::Eight);
    let mut w = enc
        .write_header()
        .map_err(|e| format!("{}: {e}", out.display()))?;
    let data: Vec<u8> = rgb.iter().flatten().copied().collect();
    w.write_image_data(&data)
        .map_err(|e| format!("{}: {e}", out.display()))?;
    w.finish().map_err(|e| format!("{}: {e}", out.display()))
}

/// A 5×7 bitmap glyph (rows top to bottom, 5 low bits left to right); lower case is drawn as
/// upper case, unknown characters as a box.
fn glyph(c: char) -> [u8; 7] {
    match c.to_ascii_uppercase() {
        ' ' => [0; 7],
        'A' => [0x0E, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11],
        'B' => [0x1E, 0x11, 0x11, 0x1E, 0x11, 0x11, 0x1E],
        'C' => [0x0E, 0x11, 0x10, 0x10, 0x10, 0x11, 0x0E],
        'D' => [0x1E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x1E],
        'E' => [0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x1F],
        'F' => [0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x10],
        'G' => [0x0E, 0x11, 0x10, 0x17, 0x11, 0x11, 0x0F],
        'H' => [0x11, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11],
        'I' => [0x0E, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0E],
        'J' => [0x07, 0x02, 0x02, 0x02, 0x02, 0x12, 0x0C],
        'K' => [0x11, 0x12, 0x14, 0x18, 0x14, 0x12, 0x11],
        'L' => [0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x1F],
        'M' => [0x11, 0x1B, 0x15, 0x15, 0x11, 0x11, 0x11],
        'N' => [0x11, 0x11, 0x19, 0x15, 0x13, 0x11, 0x11],
        'O' => [0x0E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E],
        'P' => [0x1E, 0x11, 0x11, 0x1E, 0x10, 0x10, 0x10],
        'Q' => [0x0E, 0x11, 0x11, 0x11, 0x15, 0x12, 0x0D],
        'R' => [0x1E, 0x11, 0x11, 0x1E, 0x14, 0x12, 0x11],
        'S' => [0x0F, 0x10, 0x10, 0x0E, 0x01, 0x01, 0x1E],
        'T' => [0x1F, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04],
        'U' => [0x11, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E],
        'V' => [0x11, 0x11, 0x11, 0x11, 0x11, 0x0A, 0x04],
        'W' => [0x11, 0x11, 0x11, 0x15, 0x15, 0x15, 0x0A],
        'X' => [0x11, 0x11, 0x0A, 0x04, 0x0A, 0x11, 0x11],
        'Y' => [0x11, 0x11, 0x0A, 0x04, 0x04, 0x04, 0x04],
        'Z' => [0x1F, 0x01, 0x02, 0x04, 0x08, 0x10, 0x1F],
        '0' => [0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E],
        '1' => [0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E],
        '2' => [0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F],
        '3' => [0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E],
        '4' => [0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02],
        '5' => [0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E],
        '6' => [0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E],
        '7' => [0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08],
        '8' => [0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E],
        '9' => [0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C],
        '.' => [0x00, 0x00, 0x00, 0x00, 0x00, 0x0C, 0x0C],
        ',' => [0x00, 0x00, 0x00, 0x00, 0x0C, 0x04, 0x08],
        ':' => [0x00, 0x0C, 0x0C, 0x00, 0x0C, 0x0C, 0x00],
        '-' => [0x00, 0x00, 0x00, 0x1F, 0x00, 0x00, 0x00],
        '_' => [0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x1F],
        '(' => [0x02, 0x04, 0x08, 0x08, 0x08, 0x04, 0x02],
        ')' => [0x08, 0x04, 0x02, 0x02, 0x02, 0x04, 0x08],
        '/' => [0x01, 0x02, 0x02, 0x04, 0x08, 0x08, 0x10],
        '%' => [0x18, 0x19, 0x02, 0x04, 0x08, 0x13, 0x03],
        '=' => [0x00, 0x00, 0x1F, 0x00, 0x1F, 0x00, 0x00],
        '+' => [0x00, 0x04, 0x04, 0x1F, 0x04, 0x04, 0x00],
        _ => [0x1F, 0x11, 0x11, 0x11, 0x11, 0x11, 0x1F],
    }
}
