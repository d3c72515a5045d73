//! `isect bounds MESH`: every bounding-volume construction of the library (RTR4 §22.3) on one
//! mesh file, with its measures (§22.4) and time, and optionally a picture.
//!
//! The mesh is read by `isect_io::load`; the constructions bound its referenced vertices
//! (`TriMesh::referenced_points_f32`) in the `f32` twin. For each construction the table gives
//! its volume and surface area, their ratios to the tightest volume *of its kind* found in the
//! run (boxes: the AABB and every OBB; k-DOPs; spheres; the hull), and the wall time per call
//! (single thread, repeated until 50 ms have passed) in ms and ns per vertex. With
//! `--rotations N` the constructions also run on N fixed random rotations of the mesh and the
//! table adds the mean and worst volume ratio over the 1 + N orientations: AABBs and k-DOPs
//! depend on the orientation, the OBBs and spheres should not.

use crate::render::{self, Overlay};
use isect::f32::bound::aabb::{aabb, kdop};
use isect::f32::bound::hull::{quickhull, Hull};
use isect::f32::bound::measure::Measure;
use isect::f32::bound::obb::{obb, ObbMethod};
use isect::f32::bound::sphere::{bounding_sphere, SphereMethod};
use isect::f32::geom::{Aabb, Obb, Sphere};
use isect::f32::Vec3;
use isect::BoundError;
use std::hint::black_box;
use std::path::PathBuf;
use std::time::{Duration, Instant};

/// What `--show` draws over the picture.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Show {
    /// The AABB.
    Aabb,
    /// A sphere by this method.
    Sphere(SphereMethod),
    /// An OBB by this method.
    Obb(ObbMethod),
    /// The convex hull's edges.
    Hull,
}

impl Show {
    fn label(self) -> String {
        match self {
            Show::Aabb => "aabb".into(),
            Show::Sphere(m) => format!("sphere {}", m.name()),
            Show::Obb(m) => format!("obb {}", m.name()),
            Show::Hull => "hull".into(),
        }
    }
}

/// Options of `isect bounds`.
#[derive(Debug)]
pub struct Options {
    mesh: PathBuf,
    png: Option<PathBuf>,
    show: Vec<Show>,
    rotations: usize,
}

/// The usage line of the subcommand.
pub const USAGE: &str =
    "isect bounds MESH [--png OUT.png] [--show aabb,sphere,obb,hull] [--rotations N]";

fn parse_show(list: &str) -> Result<Vec<Show>, String> {
    let mut out = Vec::new();
    for item in list.split(',').map(str::trim).filter(|s| !s.is_empty()) {
        let (what, method) = match item.split_once(':') {
            Some((w, m)) => (w, Some(m)),
            None => (item, None),
        };
        let s = match (what, method) {
            ("aabb", None) => Show::Aabb,
            ("hull", None) => Show::Hull,
            ("sphere", m) => {
                let m = m.unwrap_or("welzl");
                Show::Sphere(SphereMethod::from_name(m).ok_or_else(|| {
                    let all: Vec<_> = SphereMethod::ALL.iter().map(|m| m.name()).collect();
                    format!(
                        "--show: unknown sphere method `{m}` (one of {})",
                        all.join(", ")
                    )
                })?)
            }
            ("obb", m) => {
                let m = m.unwrap_or("tight");
                Show::Obb(ObbMethod::from_name(m).ok_or_else(|| {
                    let all: Vec<_> = ObbMethod::ALL.iter().map(|m| m.name()).collect();
                    format!(
                        "--show: unknown OBB method `{m}` (one of {})",
                        all.join(", ")
                    )
                })?)
            }
            _ => {
                return Err(format!(
                    "--show: unknown volume `{item}`; use aabb, sphere[:METHOD], obb[:METHOD], hull"
                ))
            }
        };
        if !out.contains(&s) {
            out.push(s);
        }
    }
    if out.is_empty() {
        return Err("--show needs at least one of aabb, sphere, obb, hull".into());
    }
    Ok(out)
}

impl Options {
    /// Parses `MESH [--png OUT.png] [--show LIST] [--rotations N]`.
    pub fn parse(args: &[String]) -> Result<Self, String> {
        let mut mesh = None;
        let mut png = None;
        let mut show = None;
        let mut rotations = 0;
        let mut it = args.iter();
        while let Some(a) = it.next() {
            let mut value = |name: &str| -> Result<&String, String> {
                it.next()
                    .ok_or(format!("{name} needs a value\n\nusage: {USAGE}"))
            };
            match a.as_str() {
                "--png" => png = Some(PathBuf::from(value("--png")?)),
                "--show" => show = Some(parse_show(value("--show")?)?),
                "--rotations" => {
                    let v = value("--rotations")?;
                    rotations = v
                        .parse::<usize>()
                        .map_err(|e| format!("--rotations: `{v}`: {e}"))?;
                    if rotations > 1000 {
                        return Err("--rotations: at most 1000".into());
                    }
                }
                s if s.starts_with("--") => {
                    return Err(format!("bounds: unknown option `{s}`\n\nusage: {USAGE}"))
                }
                s => {
                    if mesh.replace(PathBuf::from(s)).is_some() {
                        return Err(format!("bounds: one mesh file only\n\nusage: {USAGE}"));
                    }
                }
            }
        }
        let mesh = mesh.ok_or(format!("bounds: no mesh file given\n\nusage: {USAGE}"))?;
        let show = show.unwrap_or(vec![
            Show::Aabb,
            Show::Sphere(SphereMethod::Welzl),
            Show::Obb(ObbMethod::Tight),
            Show::Hull,
        ]);
        Ok(Options {
            mesh,
            png,
            show,
            rotations,
        })
    }
}

/// One bounding volume computed in the run.
#[derive(Clone, Debug)]
enum Volume {
    Aabb(Aabb),
    Kdop(f64, f64),
    Sphere(Sphere),
    Hull(Box<Hull>),
    Obb(Obb),
}

/// How a construction runs on a point set.
type Build = Box<dyn Fn(&[Vec3]) -> Result<Volume, BoundError>>;

/// A construction: its kind (for ratios), name and how to run it.
struct Construction {
    kind: &'static str,
    name: String,
    run: Build,
}

fn kdop_measures<const N: usize>(p: &[Vec3]) -> Result<Volume, BoundError> {
    let k = kdop::<N>(p)?;
    Ok(Volume::Kdop(k.kdop.volume() as f64, k.kdop.area() as f64))
}

fn constructions() -> Vec<Construction> {
    let mut c: Vec<Construction> = vec![Construction {
        kind: "box",
        name: "aabb".into(),
        run: Box::new(|p| aabb(p).map(Volume::Aabb)),
    }];
    for m in ObbMethod::ALL {
        c.push(Construction {
            kind: "box",
            name: format!("obb {}", m.name()),
            run: Box::new(move |p| obb(p, m).map(Volume::Obb)),
        });
    }
    c.push(Construction {
        kind: "k-DOP",
        name: "kdop 6".into(),
        run: Box::new(kdop_measures::<3>),
    });
    c.push(Construction {
        kind: "k-DOP",
        name: "kdop 14".into(),
        run: Box::new(kdop_measures::<7>),
    });
    c.push(Construction {
        kind: "k-DOP",
        name: "kdop 18".into(),
        run: Box::new(kdop_measures::<9>),
    });
    c.push(Construction {
        kind: "k-DOP",
        name: "kdop 26".into(),
        run: Box::new(kdop_measures::<13>),
    });
    for m in SphereMethod::ALL {
        c.push(Construction {
            kind: "sphere",
            name: format!("sphere {}", m.name()),
            run: Box::new(move |p| bounding_sphere(p, m).map(Volume::Sphere)),
        });
    }
    c.push(Construction {
        kind: "hull",
        name: "hull".into(),
        run: Box::new(|p| quickhull(p).map(|h| Volume::Hull(Box::new(h)))),
    });
    c
}

impl Volume {
    fn measures(&self) -> (f64, f64) {
        let m = |x: &dyn Measure| (x.volume() as f64, x.area() as f64);
        match self {
            Volume::Aabb(b) => m(b),
            Volume::Kdop(v, a) => (*v, *a),
            Volume::Sphere(s) => m(s),
            Volume::Hull(h) => m(h.as_ref()),
            Volume::Obb(b) => m(b),
        }
    }
}

/// Runs `f` until at least `budget` has passed (at least once); returns the last result and
/// the mean time per call.
fn timed<R>(budget: Duration, mut f: impl FnMut() -> R) -> (R, Duration) {
    let t0 = Instant::now();
    let mut out = black_box(f());
    let mut n = 1u32;
    while t0.elapsed() < budget && n < 1_000_000 {
        out = black_box(f());
        n += 1;
    }
    (out, t0.elapsed() / n)
}

/// A fixed rotation from a small deterministic generator (the same everywhere).
fn rotation(seed: u64) -> glam::Mat3 {
    let mut s = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
    let mut next = || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    };
    let q = loop {
        let q = glam::DQuat::from_xyzw(next(), next(), next(), next());
        if q.length() > 0.1 {
            break q.normalize();
        }
    };
    glam::Mat3::from_quat(q.as_quat())
}

/// One row of the table.
struct Row {
    kind: &'static str,
    name: String,
    volume: f64,
    area: f64,
    ns: f64,
    rot_ratios: Vec<f64>,
}

fn ratio(x: f64, best: f64) -> String {
    if best > 0.0 && best.is_finite() && x.is_finite() {
        format!("{:.4}", x / best)
    } else if x == best {
        "1.0000".into()
    } else {
        "-".into()
    }
}

/// Runs `isect bounds`.
pub fn run(o: &Options) -> Result<(), String> {
    let mesh = isect_io::load(&o.mesh).map_err(|e| e.to_string())?;
    let pts = mesh.referenced_points_f32();
    if pts.is_empty() {
        return Err(format!(
            "{}: the mesh has no triangle, so no vertex to bound",
            o.mesh.display()
        ));
    }
    let n = pts.len();
    let mut text = String::new();
    outln!(
        text,
        "{}: {} vertices ({} referenced, {} unreferenced), {} triangles; f32, single thread",
        o.mesh.display(),
        mesh.vertices.len(),
        n,
        mesh.unreferenced_count(),
        mesh.triangles.len()
    );
    crate::emit(&mut text)?;
    let cons = constructions();
    let budget = Duration::from_millis(50);
    let mut rows = Vec::new();
    let mut volumes = Vec::new();
    for c in &cons {
        let (v, t) = timed(budget, || (c.run)(&pts));
        let v = v.map_err(|e| format!("{}: {}: {e}", o.mesh.display(), c.name))?;
        let (volume, area) = v.measures();
        rows.push(Row {
            kind: c.kind,
            name: c.name.clone(),
            volume,
            area,
            ns: t.as_secs_f64() * 1e9,
            rot_ratios: Vec::new(),
        });
        volumes.push((c.name.clone(), v));
    }
    let best = |rows: &[Row], kind: &str, f: fn(&Row) -> f64| {
        rows.iter()
            .filter(|r| r.kind == kind)
            .map(f)
            .fold(f64::INFINITY, f64::min)
    };
    // Orientation sensitivity: each volume over the tightest of its kind, in the mesh as
    // given and in each rotated copy (one untimed call per construction and rotation).
    if o.rotations > 0 {
        let first: Vec<f64> = rows
            .iter()
            .map(|r| r.volume / best(&rows, r.kind, |r| r.volume))
            .collect();
        for (r, x) in rows.iter_mut().zip(first) {
            r.rot_ratios.push(x);
        }
        for k in 0..o.rotations {
            let m = rotation(k as u64 + 1);
            let rp: Vec<Vec3> = pts
                .iter()
                .map(|p| Vec3::from(m * glam::Vec3::from(*p)))
                .collect();
            let mut vols = Vec::with_capacity(cons.len());
            for c in &cons {
                let v = (c.run)(&rp)
                    .map_err(|e| format!("{}: {} (rotation {k}): {e}", o.mesh.display(), c.name))?;
                vols.push((c.kind, v.measures().0));
            }
            for (r, &(_, v)) in rows.iter_mut().zip(&vols) {
                let b = vols
                    .iter()
                    .filter(|x| x.0 == r.kind)
                    .map(|x| x.1)
                    .fold(f64::INFINITY, f64::min);
                r.rot_ratios.push(v / b);
            }
        }
    }
    let head_rot = if o.rotations > 0 {
        format!("  {:>9} {:>9}", "rot mean", "rot max")
    } else {
        String::new()
    };
    outln!(
        text,
        "{:<7} {:<17} {:>13} {:>13} {:>9} {:>9} {:>10} {:>9}{head_rot}",
        "kind",
        "method",
        "volume",
        "area",
        "vol/best",
        "area/best",
        "ms",
        "ns/vert"
    );
    outln!(text, "{}", "-".repeat(95 + head_rot.len()));
    for r in &rows {
        let bv = best(&rows, r.kind, |r| r.volume);
        let ba = best(&rows, r.kind, |r| r.area);
        let rot = if o.rotations > 0 {
            let fin: Vec<f64> = r
                .rot_ratios
                .iter()
                .copied()
                .filter(|x| x.is_finite())
                .collect();
            if fin.is_empty() {
                format!("  {:>9} {:>9}", "-", "-")
            } else {
                let mean = fin.iter().sum::<f64>() / fin.len() as f64;
                let max = fin.iter().copied().fold(0.0, f64::max);
                format!("  {mean:>9.4} {max:>9.4}")
            }
        } else {
            String::new()
        };
        outln!(
            text,
            "{:<7} {:<17} {:>13.6e} {:>13.6e} {:>9} {:>9} {:>10.3} {:>9.1}{rot}",
            r.kind,
            r.name,
            r.volume,
            r.area,
            ratio(r.volume, bv),
            ratio(r.area, ba),
            r.ns / 1e6,
            r.ns / n as f64
        );
    }
    if o.rotations > 0 {
        outln!(
            text,
            "rot mean / rot max: volume / best volume of the kind over the mesh as given and {} fixed random rotations",
            o.rotations
        );
    }
    crate::emit(&mut text)?;
    if let Some(out) = &o.png {
        let overlays = o
            .show
            .iter()
            .map(|s| overlay(*s, &pts, &volumes))
            .collect::<Result<Vec<_>, String>>()?;
        let caption = format!(
            "{}  {} vertices, {} triangles",
            o.mesh
                .file_name()
                .map(|f| f.to_string_lossy().into_owned())
                .unwrap_or_default(),
            n,
            mesh.triangles.len()
        );
        render::render_png(&mesh, &overlays, &caption, out)?;
        outln!(text, "wrote {}", out.display());
        crate::emit(&mut text)?;
    }
    Ok(())
}

/// The segments that draw one `--show` volume.
fn overlay(s: Show, pts: &[Vec3], volumes: &[(String, Volume)]) -> Result<Overlay, String> {
    let find = |name: &str| volumes.iter().find(|v| v.0 == name).map(|v| &v.1);
    let err = |e: BoundError| format!("{}: {e}", s.label());
    let vol = match s {
        Show::Aabb => find("aabb").cloned(),
        Show::Hull => find("hull").cloned(),
        Show::Sphere(m) => find(&format!("sphere {}", m.name())).cloned(),
        Show::Obb(m) => find(&format!("obb {}", m.name())).cloned(),
    };
    let vol = match vol {
        Some(v) => v,
        None => match s {
            Show::Aabb => Volume::Aabb(aabb(pts).map_err(err)?),
            Show::Hull => Volume::Hull(Box::new(quickhull(pts).map_err(err)?)),
            Show::Sphere(m) => Volume::Sphere(bounding_sphere(pts, m).map_err(err)?),
            Show::Obb(m) => Volume::Obb(obb(pts, m).map_err(err)?),
        },
    };
    let (color, segments, circles) = match &vol {
        Volume::Aabb(b) => (
            [230, 60, 50],
            render::box_edges(b.center(), [Vec3::X, Vec3::Y, Vec3::Z], b.half_extents()),
            Vec::new(),
        ),
        Volume::Obb(b) => (
            [40, 160, 60],
            render::box_edges(b.center, b.axes, b.half),
            Vec::new(),
        ),
        Volume::Sphere(sp) => (
            [40, 90, 230],
            render::great_circles(sp.center, sp.radius),
            vec![(sp.center, sp.radius)],
        ),
        Volume::Hull(h) => ([200, 120, 0], render::hull_edges(h), Vec::new()),
        Volume::Kdop(..) => ([0, 0, 0], Vec::new(), Vec::new()),
    };
    Ok(Overlay {
        label: s.label(),
        color,
        thin: matches!(s, Show::Hull),
        segments,
        circles,
    })
}
