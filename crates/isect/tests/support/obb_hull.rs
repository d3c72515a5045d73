//! A plain Quickhull for the OBB tests and bench only, in `f64` with an absolute tolerance:
//! it stands in for `bound::hull::quickhull` until that lands, to steer the tight-box search.
//! The OBB functions fit their box to every input point whatever hull they are given, so an
//! inexact hull here can only loosen a box, never break containment.
#![allow(dead_code)]

use std::collections::HashMap;

/// A hull by input indices: `dim` 0–3, `vertices` (input indices; for `dim == 2` in order
/// around the polygon), `faces` indexing `vertices` (CCW from outside; a fan for `dim == 2`).
pub struct TestHull {
    pub dim: u8,
    pub vertices: Vec<usize>,
    pub faces: Vec<[u32; 3]>,
}

type P = [f64; 3];

fn sub(a: P, b: P) -> P {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn dot(a: P, b: P) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn cross(a: P, b: P) -> P {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
fn norm(a: P) -> f64 {
    dot(a, a).sqrt()
}

struct Face {
    v: [usize; 3],
    n: P,
    off: f64,
    outside: Vec<usize>,
    alive: bool,
}

fn make_face(pts: &[P], v: [usize; 3]) -> Face {
    let n = cross(sub(pts[v[1]], pts[v[0]]), sub(pts[v[2]], pts[v[0]]));
    let l = norm(n);
    let n = if l > 0.0 {
        [n[0] / l, n[1] / l, n[2] / l]
    } else {
        [0.0; 3]
    };
    Face {
        v,
        n,
        off: dot(n, pts[v[0]]),
        outside: Vec::new(),
        alive: true,
    }
}

fn dist(f: &Face, p: P) -> f64 {
    dot(f.n, p) - f.off
}

/// The convex hull of `pts`.
pub fn hull(pts: &[P]) -> TestHull {
    let n = pts.len();
    if n == 0 {
        return TestHull {
            dim: 0,
            vertices: vec![],
            faces: vec![],
        };
    }
    let scale = pts
        .iter()
        .flat_map(|p| p.iter())
        .fold(0.0f64, |m, &x| m.max(x.abs()));
    let eps = scale * 1e-11;
    // p0, p1: farthest pair among the axis extremes.
    let mut ext = Vec::new();
    for k in 0..3 {
        let mut lo = 0;
        let mut hi = 0;
        for i in 0..n {
            if pts[i][k] < pts[lo][k] {
                lo = i;
            }
            if pts[i][k] > pts[hi][k] {
                hi = i;
            }
        }
        ext.push(lo);
        ext.push(hi);
    }
    let (mut i0, mut i1, mut best) = (0, 0, -1.0);
    for &a in &ext {
        for &b in &ext {
            let d = norm(sub(pts[a], pts[b]));
            if d > best {
                best = d;
                i0 = a;
                i1 = b;
            }
        }
    }
    if best <= eps {
        return TestHull {
            dim: 0,
            vertices: vec![0],
            faces: vec![],
        };
    }
    let dir = sub(pts[i1], pts[i0]);
    let (mut i2, mut best2) = (0, -1.0);
    for i in 0..n {
        let d = norm(cross(dir, sub(pts[i], pts[i0]))) / norm(dir);
        if d > best2 {
            best2 = d;
            i2 = i;
        }
    }
    if best2 <= eps {
        return TestHull {
            dim: 1,
            vertices: vec![i0, i1],
            faces: vec![],
        };
    }
    let nrm = cross(dir, sub(pts[i2], pts[i0]));
    let nl = norm(nrm);
    let (mut i3, mut best3) = (0, 0.0f64);
    for i in 0..n {
        let d = dot(nrm, sub(pts[i], pts[i0])) / nl;
        if d.abs() > best3.abs() {
            best3 = d;
            i3 = i;
        }
    }
    if best3.abs() <= eps {
        return planar(pts, i0, nrm);
    }
    // Initial tetrahedron, faces oriented outward.
    let mut faces: Vec<Face> = Vec::new();
    let tet = [i0, i1, i2, i3];
    let cen = {
        let mut c = [0.0; 3];
        for &i in &tet {
            for k in 0..3 {
                c[k] += pts[i][k] / 4.0;
            }
        }
        c
    };
    for &(a, b, c) in &[(0, 1, 2), (0, 3, 1), (1, 3, 2), (0, 2, 3)] {
        let mut f = make_face(pts, [tet[a], tet[b], tet[c]]);
        if dist(&f, cen) > 0.0 {
            f = make_face(pts, [tet[a], tet[c], tet[b]]);
        }
        faces.push(f);
    }
    let mut edges: HashMap<(usize, usize), usize> = HashMap::new();
    for (fi, f) in faces.iter().enumerate() {
        for k in 0..3 {
            edges.insert((f.v[k], f.v[(k + 1) % 3]), fi);
        }
    }
    for i in 0..n {
        if tet.contains(&i) {
            continue;
        }
        for f in faces.iter_mut() {
            if dist(f, pts[i]) > eps {
                f.outside.push(i);
                break;
            }
        }
    }
    let mut stack: Vec<usize> = (0..faces.len()).collect();
    while let Some(fi) = stack.pop() {
        if !faces[fi].alive || faces[fi].outside.is_empty() {
            continue;
        }
        // Farthest outside point.
        let f = &faces[fi];
        let mut apex = f.outside[0];
        let mut dm = -1.0;
        for &i in &f.outside {
            let d = dist(f, pts[i]);
            if d > dm {
                dm = d;
                apex = i;
            }
        }
        let ap = pts[apex];
        // Visible faces by flood fill.
        let mut visible = vec![fi];
        let mut seen: HashMap<usize, bool> = HashMap::new();
        seen.insert(fi, true);
        let mut q = 0;
        let mut horizon: Vec<(usize, usize)> = Vec::new();
        while q < visible.len() {
            let g = visible[q];
            q += 1;
            for k in 0..3 {
                let (a, b) = (faces[g].v[k], faces[g].v[(k + 1) % 3]);
                let Some(&h) = edges.get(&(b, a)) else {
                    continue;
                };
                match seen.get(&h) {
                    Some(true) => {}
                    Some(false) => horizon.push((a, b)),
                    None => {
                        if dist(&faces[h], ap) > eps {
                            seen.insert(h, true);
                            visible.push(h);
                        } else {
                            seen.insert(h, false);
                            horizon.push((a, b));
                        }
                    }
                }
            }
        }
        // A horizon edge (a, b) was pushed once per visible face side facing a non-visible face.
        let mut orphans = Vec::new();
        for &g in &visible {
            faces[g].alive = false;
            orphans.append(&mut faces[g].outside);
            for k in 0..3 {
                let e = (faces[g].v[k], faces[g].v[(k + 1) % 3]);
                if edges.get(&e) == Some(&g) {
                    edges.remove(&e);
                }
            }
        }
        let first = faces.len();
        for &(a, b) in &horizon {
            let f = make_face(pts, [a, b, apex]);
            let id = faces.len();
            for k in 0..3 {
                edges.insert((f.v[k], f.v[(k + 1) % 3]), id);
            }
            faces.push(f);
        }
        for i in orphans {
            if i == apex {
                continue;
            }
            for g in first..faces.len() {
                if dist(&faces[g], pts[i]) > eps {
                    faces[g].outside.push(i);
                    break;
                }
            }
        }
        for g in first..faces.len() {
            stack.push(g);
        }
    }
    let mut map: HashMap<usize, u32> = HashMap::new();
    let mut vertices = Vec::new();
    let mut out = Vec::new();
    for f in faces.iter().filter(|f| f.alive) {
        let mut t = [0u32; 3];
        for k in 0..3 {
            let id = *map.entry(f.v[k]).or_insert_with(|| {
                vertices.push(f.v[k]);
                (vertices.len() - 1) as u32
            });
            t[k] = id;
        }
        out.push(t);
    }
    TestHull {
        dim: 3,
        vertices,
        faces: out,
    }
}

/// A flat set: the 2-D hull in the plane through `pts[o]` with normal `nrm`.
fn planar(pts: &[P], o: usize, nrm: P) -> TestHull {
    let l = norm(nrm);
    let nz = [nrm[0] / l, nrm[1] / l, nrm[2] / l];
    let a = if nz[0].abs() < 0.6 {
        [1.0, 0.0, 0.0]
    } else {
        [0.0, 1.0, 0.0]
    };
    let u = cross(nz, a);
    let ul = norm(u);
    let u = [u[0] / ul, u[1] / ul, u[2] / ul];
    let v = cross(nz, u);
    let mut q: Vec<(f64, f64, usize)> = pts
        .iter()
        .enumerate()
        .map(|(i, &p)| {
            let d = sub(p, pts[o]);
            (dot(d, u), dot(d, v), i)
        })
        .collect();
    q.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    let cr = |o: (f64, f64, usize), a: (f64, f64, usize), b: (f64, f64, usize)| {
        (a.0 - o.0) * (b.1 - o.1) - (a.1 - o.1) * (b.0 - o.0)
    };
    let mut h: Vec<(f64, f64, usize)> = Vec::new();
    for &p in &q {
        while h.len() >= 2 && cr(h[h.len() - 2], h[h.len() - 1], p) <= 0.0 {
            h.pop();
        }
        h.push(p);
    }
    let t = h.len() + 1;
    for &p in q.iter().rev().skip(1) {
        while h.len() >= t && cr(h[h.len() - 2], h[h.len() - 1], p) <= 0.0 {
            h.pop();
        }
        h.push(p);
    }
    h.pop();
    let vertices: Vec<usize> = h.iter().map(|x| x.2).collect();
    let faces = (1..vertices.len().saturating_sub(1))
        .map(|i| [0, i as u32, i as u32 + 1])
        .collect();
    TestHull {
        dim: 2,
        vertices,
        faces,
    }
}
