//! Ray/polygon (RTR4 §22.9): `crossings` (even-odd), `winding_number` (nonzero) and the 2D
//! helpers against the exact rational reference, both twins: exact decisions on every case
//! (random convex, concave stars, self-intersecting outlines incl. pentagrams, random vertex
//! soups; grid vertices in axis-aligned planes so that edges and vertices are hit often), and
//! `t` within the documented bound.
mod support;

use proptest::prelude::*;
use support::gen;
use support::q::*;
use support::ref_ray_polygon as rp;

#[derive(Clone, Debug)]
struct Case {
    o: [f64; 3],
    d: [f64; 3],
    verts: Vec<[f64; 3]>,
    /// `Some((normal, d))`: build with this plane; `None`: Newell's plane (`Polygon::new`).
    plane: Option<([f64; 3], f64)>,
    lo: Option<f64>,
    hi: Option<f64>,
}

fn interval(k: u8, a: f64, b: f64) -> (Option<f64>, Option<f64>) {
    let (a, b) = if a <= b { (a, b) } else { (b, a) };
    match k % 5 {
        0 => (Some(0.0), None),
        1 => (None, None),
        2 => (Some(0.0), Some(1.0)),
        3 => (Some(a), Some(b)),
        _ => (Some(1.0), Some(1.0)),
    }
}

/// A 2D outline of one of several kinds, around the origin with radius about `r`.
fn outline(kind: u8, n: usize, r: f64, phase: f64, jitter: &[f64]) -> Vec<[f64; 2]> {
    use std::f64::consts::TAU;
    let on_circle = |k: usize, m: usize, rad: f64| {
        let a = phase + TAU * k as f64 / m as f64;
        [rad * a.cos(), rad * a.sin()]
    };
    match kind % 4 {
        // Convex: a regular polygon with jittered radii stays convex only roughly; use exact
        // circle points.
        0 => (0..n).map(|k| on_circle(k, n, r)).collect(),
        // Concave star: alternating radii.
        1 => (0..2 * n)
            .map(|k| {
                on_circle(
                    k,
                    2 * n,
                    if k % 2 == 0 {
                        r
                    } else {
                        r * (0.3 + 0.4 * jitter[k % jitter.len()])
                    },
                )
            })
            .collect(),
        // Self-intersecting star polygon {n/2} (pentagram for n = 5), n odd.
        2 => {
            let m = n | 1;
            (0..m).map(|k| on_circle((2 * k) % m, m, r)).collect()
        }
        // Random soup of points: concave and self-intersecting at will.
        _ => (0..n)
            .map(|k| {
                let a = jitter[(2 * k) % jitter.len()] * TAU;
                let rad = r * jitter[(2 * k + 1) % jitter.len()];
                [rad * a.cos(), rad * a.sin()]
            })
            .collect(),
    }
}

fn embed_axis(p: [f64; 2], k: usize, c: f64) -> [f64; 3] {
    match k {
        0 => [c, p[0], p[1]],
        1 => [p[1], c, p[0]],
        _ => [p[0], p[1], c],
    }
}

/// Grid vertices in an axis-aligned plane: the stored plane is exact, so rays through
/// vertices and edges hit the boundary exactly.
fn grid_case(coarse: bool) -> impl Strategy<Value = Case> {
    let c1 = move || {
        if coarse {
            gen::coarse().boxed()
        } else {
            gen::grid().boxed()
        }
    };
    (
        prop::collection::vec([c1(), c1()], 3..8),
        0usize..3,
        c1(),
        any::<bool>(),
        [c1(), c1(), c1()],
        [c1(), c1(), c1()],
        0usize..6,
        any::<u8>(),
        c1(),
        c1(),
    )
        .prop_map(move |(v2, k, c, flip, o, dfree, aim, ik, a, b)| {
            let verts: Vec<[f64; 3]> = v2.iter().map(|&p| embed_axis(p, k, c)).collect();
            let n = verts.len();
            let mut normal = [0.0; 3];
            normal[k] = if flip { -1.0 } else { 1.0 };
            let dp = -normal[k] * c;
            let target = match aim {
                0 => verts[0],
                1 | 2 => {
                    let (p, q) = (verts[aim % n], verts[(aim + 1) % n]);
                    let w = if aim == 1 { 0.5 } else { 0.25 };
                    [
                        p[0] + w * (q[0] - p[0]),
                        p[1] + w * (q[1] - p[1]),
                        p[2] + w * (q[2] - p[2]),
                    ]
                }
                3 => {
                    let mut s = [0.0; 3];
                    for v in &verts {
                        for i in 0..3 {
                            s[i] += v[i];
                        }
                    }
                    // A dyadic approximation of the centroid keeps the direction exact.
                    [
                        (s[0] / n as f64 * 8.0).round() / 8.0,
                        (s[1] / n as f64 * 8.0).round() / 8.0,
                        (s[2] / n as f64 * 8.0).round() / 8.0,
                    ]
                }
                _ => [o[0] + dfree[0], o[1] + dfree[1], o[2] + dfree[2]],
            };
            let mut d = [target[0] - o[0], target[1] - o[1], target[2] - o[2]];
            if d == [0.0; 3] {
                d = [0.25, 0.5, 1.0];
            }
            let (lo, hi) = interval(ik, a, b);
            Case {
                o,
                d,
                verts,
                plane: Some((normal, dp)),
                lo,
                hi,
            }
        })
}

/// Structured outlines (convex, stars, pentagrams, soups) in random or axis-aligned planes,
/// rounded to f32, with rays aimed at vertices, edges, the centre or anywhere.
fn random_case() -> impl Strategy<Value = Case> {
    (
        any::<u8>(),
        3usize..8,
        0.5f64..3.0,
        0.0f64..1.0,
        prop::collection::vec(0.0f64..1.0, 16),
        gen::direction(),
        gen::vec3_random(),
        0u8..4,
        (
            gen::vec3_random(),
            gen::direction(),
            0usize..7,
            0.0f64..1.0,
            any::<u8>(),
            gen::random(),
            gen::random(),
        ),
    )
        .prop_map(
            |(
                kind,
                n,
                r,
                phase,
                jitter,
                nrm,
                center,
                axis_mode,
                (o, dfree, aim, lam, ik, a, b),
            )| {
                let pts = outline(kind, n, r, phase * 6.0, &jitter);
                // The frame: an axis-aligned plane (exact) or a random one.
                let (u, w, nn) = if axis_mode == 0 {
                    let k = (kind as usize / 4) % 3;
                    let mut u = [0.0; 3];
                    let mut w = [0.0; 3];
                    let mut nn = [0.0; 3];
                    u[(k + 1) % 3] = 1.0;
                    w[(k + 2) % 3] = 1.0;
                    nn[k] = 1.0;
                    (u, w, nn)
                } else {
                    let len = (nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]).sqrt();
                    let nn = [nrm[0] / len, nrm[1] / len, nrm[2] / len];
                    let helper = if nn[0].abs() < 0.9 {
                        [1.0, 0.0, 0.0]
                    } else {
                        [0.0, 1.0, 0.0]
                    };
                    let cr = |a: [f64; 3], b: [f64; 3]| {
                        [
                            a[1] * b[2] - a[2] * b[1],
                            a[2] * b[0] - a[0] * b[2],
                            a[0] * b[1] - a[1] * b[0],
                        ]
                    };
                    let mut u = cr(nn, helper);
                    let lu = (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]).sqrt();
                    u = [u[0] / lu, u[1] / lu, u[2] / lu];
                    (u, cr(nn, u), nn)
                };
                let emb = |p: [f64; 2]| -> [f64; 3] {
                    let mut x = [0.0; 3];
                    for i in 0..3 {
                        x[i] = (center[i] + p[0] * u[i] + p[1] * w[i]) as f32 as f64;
                    }
                    x
                };
                let verts: Vec<[f64; 3]> = pts.iter().map(|&p| emb(p)).collect();
                let m = verts.len();
                let target = match aim {
                    0 => verts[0],
                    1 | 2 => {
                        let (p, q) = (verts[aim % m], verts[(aim + 1) % m]);
                        let l = if aim == 1 { 0.5 } else { lam };
                        [
                            p[0] + l * (q[0] - p[0]),
                            p[1] + l * (q[1] - p[1]),
                            p[2] + l * (q[2] - p[2]),
                        ]
                    }
                    3 | 4 => emb([0.0, 0.0]),
                    5 => emb([(lam - 0.5) * 2.0 * r, (jitter[3] - 0.5) * 2.0 * r]),
                    _ => [o[0] + dfree[0], o[1] + dfree[1], o[2] + dfree[2]],
                };
                let mut d = [
                    (target[0] - o[0]) as f32 as f64,
                    (target[1] - o[1]) as f32 as f64,
                    (target[2] - o[2]) as f32 as f64,
                ];
                if d == [0.0; 3] {
                    d = [0.25, 0.5, 1.0];
                }
                let (lo, hi) = interval(ik, a, b);
                let plane = if axis_mode == 0 {
                    let k = nn.iter().position(|&x| x == 1.0).unwrap();
                    Some((nn, -verts[0][k]))
                } else {
                    None
                };
                Case {
                    o,
                    d,
                    verts,
                    plane,
                    lo,
                    hi,
                }
            },
        )
}

fn pip_case() -> impl Strategy<Value = ([f64; 2], Vec<[f64; 2]>)> {
    prop_oneof![
        (
            [gen::grid(), gen::grid()],
            prop::collection::vec([gen::grid(), gen::grid()], 0..9)
        ),
        (
            [gen::coarse(), gen::coarse()],
            prop::collection::vec([gen::coarse(), gen::coarse()], 0..9)
        ),
        (
            [gen::random(), gen::random()],
            prop::collection::vec([gen::random(), gen::random()], 0..9)
        ),
        (
            any::<u8>(),
            3usize..8,
            0.5f64..3.0,
            0.0f64..6.0,
            prop::collection::vec(0.0f64..1.0, 16),
            0usize..4
        )
            .prop_map(|(kind, n, r, ph, j, aim)| {
                let pts: Vec<[f64; 2]> = outline(kind, n, r, ph, &j)
                    .iter()
                    .map(|p| [p[0] as f32 as f64, p[1] as f32 as f64])
                    .collect();
                let p = match aim {
                    0 => [0.0, 0.0],
                    1 => pts[0],
                    2 => [
                        (j[0] - 0.5) as f32 as f64 * 4.0,
                        (j[1] - 0.5) as f32 as f64 * 4.0,
                    ],
                    _ => [
                        (pts[0][0] * 0.5 + pts[1][0] * 0.5) as f32 as f64,
                        (pts[0][1] * 0.5 + pts[1][1] * 0.5) as f32 as f64,
                    ],
                };
                (p, pts)
            }),
    ]
}

macro_rules! twin_tests {
    ($name:ident, $twin:ident) => {
        mod $name {
            use super::*;
            use isect::$twin::geom::{Plane, Polygon, Ray};
            use isect::$twin::query::ray_polygon::*;
            use isect::$twin::query::RayCast;
            use isect::$twin::{Real, Vec3};

            const EPS: f64 = Real::EPSILON as f64;
            const ETA: f64 = Real::MIN_POSITIVE as f64;

            fn v3(a: [f64; 3]) -> Vec3 {
                Vec3::new(a[0] as Real, a[1] as Real, a[2] as Real)
            }
            fn f3(v: Vec3) -> [f64; 3] {
                [v.x as f64, v.y as f64, v.z as f64]
            }

            /// The polygon of a case: the given exact plane, else Newell's plane from
            /// `Polygon::new`, else (vertices rounded to f32 may be too far from the plane for
            /// the f64 twin's tolerance) the fields set directly with an f64 Newell normal.
            fn poly_of(c: &Case) -> Option<Polygon> {
                let verts: Vec<Vec3> = c.verts.iter().map(|&v| v3(v)).collect();
                if let Some((n, d)) = c.plane {
                    return Some(Polygon { vertices: verts, plane: Plane { normal: v3(n), d: d as Real } });
                }
                if let Ok(p) = Polygon::new(verts.clone()) {
                    return Some(p);
                }
                let m = c.verts.len();
                let mut nn = [0.0f64; 3];
                for i in 0..m {
                    let (p, q) = (c.verts[i], c.verts[(i + 1) % m]);
                    nn[0] += (p[1] - q[1]) * (p[2] + q[2]);
                    nn[1] += (p[2] - q[2]) * (p[0] + q[0]);
                    nn[2] += (p[0] - q[0]) * (p[1] + q[1]);
                }
                let plane = Plane::from_point_normal(v3(c.verts[0]), v3(nn))
                    .or_else(|_| Plane::from_points(v3(c.verts[0]), v3(c.verts[1]), v3(c.verts[2])))
                    .ok()?;
                Some(Polygon { vertices: verts, plane })
            }

            fn check(c: &Case) -> Result<(), TestCaseError> {
                let Some(poly) = poly_of(c) else { return Ok(()) };
                let ray = Ray::with_interval(
                    v3(c.o),
                    v3(c.d),
                    c.lo.map_or(Real::NEG_INFINITY, |x| x as Real),
                    c.hi.map_or(Real::INFINITY, |x| x as Real),
                )
                .unwrap();
                let verts: Vec<[f64; 3]> = poly.vertices.iter().map(|&v| f3(v)).collect();
                let n = f3(poly.plane.normal);
                let dp = poly.plane.d as f64;
                for (rule, got) in [
                    (rp::Rule::EvenOdd, crossings(&ray, &poly)),
                    (rp::Rule::NonZero, winding_number(&ray, &poly)),
                ] {
                    let want = rp::ray_polygon(c.o, c.d, &verts, n, dp, c.lo, c.hi, rule);
                    prop_assert_eq!(got.is_some(), want.is_some(), "{:?} {:?}", rule, c);
                    if let (Some(h), Some(t)) = (got, want) {
                        prop_assert!(h.t >= ray.t_min && h.t <= ray.t_max);
                        // The documented bound on t.
                        let pd: f64 = (0..3).map(|i| (n[i] * c.d[i]).abs()).sum();
                        let pn: f64 = (0..3).map(|i| (n[i] * c.o[i]).abs()).sum::<f64>() + dp.abs();
                        let den = to_f64(&abs(&dot(&q3(n), &q3(c.d))));
                        let te = to_f64(&t);
                        if den > 2.0 * EPS * pd {
                            let b = ((3.0 * EPS * pn + 2.0 * EPS * te.abs() * pd) / (den - 2.0 * EPS * pd)
                                + EPS * te.abs())
                                * (1.0 + 1e-6)
                                + 64.0 * ETA * (1.0 + 1.0 / den);
                            let err = (h.t as f64 - te).abs();
                            prop_assert!(err <= b, "t {} exact {} err {:e} bound {:e} {:?}", h.t, te, err, b, c);
                        }
                    }
                }
                prop_assert_eq!(poly.ray_cast(&ray), crossings(&ray, &poly));
                Ok(())
            }

            proptest! {
                #![proptest_config(ProptestConfig::with_cases(2500))]

                #[test]
                fn grid(c in grid_case(false)) {
                    check(&c)?;
                }

                #[test]
                fn coarse(c in grid_case(true)) {
                    check(&c)?;
                }

                #[test]
                fn random(c in random_case()) {
                    check(&c)?;
                }

                #[test]
                fn point_in_polygon_2d((p, verts) in pip_case()) {
                    let pr = [p[0] as Real, p[1] as Real];
                    let vr: Vec<[Real; 2]> = verts.iter().map(|v| [v[0] as Real, v[1] as Real]).collect();
                    let qp = rp::q2(p);
                    let qv: Vec<[Q; 2]> = verts.iter().map(|&v| rp::q2(v)).collect();
                    prop_assert_eq!(
                        point_in_polygon_crossings(pr, &vr),
                        rp::inside_2d(&qp, &qv, rp::Rule::EvenOdd)
                    );
                    let w = winding_number_2d(pr, &vr) as i64;
                    if !rp::on_boundary(&qp, &qv) {
                        prop_assert_eq!(w, rp::winding(&qp, &qv));
                    }
                    prop_assert_eq!(w, rp::nudged_winding(&qp, &qv));
                }
            }

            fn v(x: Real, y: Real, z: Real) -> Vec3 {
                Vec3::new(x, y, z)
            }

            fn z_poly(pts: &[[Real; 2]], z: Real) -> Polygon {
                Polygon::new(pts.iter().map(|p| v(p[0], p[1], z)).collect()).unwrap()
            }

            /// A polygon in the plane `z = z` given exactly (Newell's normal would overflow or
            /// underflow at extreme scales).
            fn z_poly_exact(pts: &[[Real; 2]], z: Real) -> Polygon {
                Polygon::with_plane(
                    pts.iter().map(|p| v(p[0], p[1], z)).collect(),
                    Plane::new(Vec3::Z, -z).unwrap(),
                )
                .unwrap()
            }

            fn down(x: Real, y: Real) -> Ray {
                Ray::new(v(x, y, 5.0), v(0.0, 0.0, -1.0)).unwrap()
            }

            #[test]
            fn pentagram_rules_differ_in_the_centre() {
                let pts: Vec<[Real; 2]> = (0..5)
                    .map(|k| {
                        let a = std::f64::consts::TAU * ((2 * k) % 5) as f64 / 5.0 + 0.3;
                        [(2.0 * a.cos()) as Real, (2.0 * a.sin()) as Real]
                    })
                    .collect();
                let poly = z_poly(&pts, 1.0);
                let centre = down(0.0, 0.0);
                assert!(crossings(&centre, &poly).is_none());
                assert_eq!(winding_number(&centre, &poly).unwrap().t, 4.0);
                assert!(!point_in_polygon_crossings([0.0, 0.0], &pts));
                assert_eq!(winding_number_2d([0.0, 0.0], &pts).abs(), 2);
                // A point inside one tip: both rules agree.
                let tip = [pts[0][0] * 0.8, pts[0][1] * 0.8];
                assert!(crossings(&down(tip[0], tip[1]), &poly).is_some());
                assert!(winding_number(&down(tip[0], tip[1]), &poly).is_some());
                // Far outside.
                assert!(crossings(&down(5.0, 5.0), &poly).is_none());
                assert!(winding_number(&down(5.0, 5.0), &poly).is_none());
            }

            #[test]
            fn boundary_is_inside() {
                let sq = [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]];
                let poly = z_poly(&sq, 0.0);
                for (x, y) in [(0.0, 0.0), (2.0, 2.0), (1.0, 0.0), (2.0, 1.0), (0.0, 1.5), (1.0, 2.0), (1.0, 1.0)] {
                    assert!(crossings(&down(x, y), &poly).is_some(), "({x}, {y})");
                    assert!(winding_number(&down(x, y), &poly).is_some(), "({x}, {y})");
                    assert!(point_in_polygon_crossings([x, y], &sq), "({x}, {y})");
                }
                for (x, y) in [(-0.25, 0.0), (2.0, 2.25), (3.0, 1.0), (1.0, -1e-30)] {
                    assert!(crossings(&down(x, y), &poly).is_none(), "({x}, {y})");
                    assert!(!point_in_polygon_crossings([x, y], &sq), "({x}, {y})");
                }
                // One ulp outside an edge.
                let x = Real::from_bits((2.0 as Real).to_bits() + 1);
                assert!(crossings(&down(x, 1.0), &poly).is_none());
                // On the boundary, winding_number_2d reports the region pushed right then down:
                assert_eq!(winding_number_2d([0.0, 1.0], &sq), 1); // left edge: pushed inside
                assert_eq!(winding_number_2d([2.0, 1.0], &sq), 0); // right edge: pushed out
                assert_eq!(winding_number_2d([1.0, 0.0], &sq), 0); // bottom: pushed down, out
                assert_eq!(winding_number_2d([1.0, 2.0], &sq), 1); // top: pushed down, in
            }

            #[test]
            fn adjacent_polygons_share_their_edge() {
                let a = z_poly(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], 0.0);
                let b = z_poly(&[[1.0, 0.0], [2.0, 0.0], [2.0, 1.0], [1.0, 1.0]], 0.0);
                for y in [0.0, 0.25, 0.5, 1.0] {
                    let r = Ray::new(v(0.0, 0.25, 3.0), v(1.0, y - 0.25, -3.0)).unwrap();
                    assert!(crossings(&r, &a).is_some() && crossings(&r, &b).is_some(), "y {y}");
                }
            }

            #[test]
            fn concave_and_degenerate() {
                // A "C" shape: the notch is outside.
                let c = [[0.0, 0.0], [3.0, 0.0], [3.0, 1.0], [1.0, 1.0], [1.0, 2.0], [3.0, 2.0], [3.0, 3.0], [0.0, 3.0]];
                let poly = z_poly(&c, -1.0);
                assert!(crossings(&down(2.0, 1.5), &poly).is_none());
                assert!(winding_number(&down(2.0, 1.5), &poly).is_none());
                assert!(crossings(&down(0.5, 1.5), &poly).is_some());
                assert!(crossings(&down(2.0, 1.0), &poly).is_some()); // on the notch edge
                // Ray in the plane, parallel ray: miss.
                let in_plane = Ray::new(v(-1.0, 1.5, -1.0), v(1.0, 0.0, 0.0)).unwrap();
                assert!(crossings(&in_plane, &poly).is_none());
                assert!(winding_number(&in_plane, &poly).is_none());
                let parallel = Ray::new(v(-1.0, 1.5, 0.0), v(1.0, 0.0, 0.0)).unwrap();
                assert!(crossings(&parallel, &poly).is_none());
                // Fewer than 3 vertices through the public fields.
                let mut few = poly.clone();
                few.vertices.truncate(2);
                assert!(crossings(&down(0.5, 0.0), &few).is_none());
                few.vertices.clear();
                assert!(crossings(&down(0.5, 0.0), &few).is_none());
                assert!(!point_in_polygon_crossings([0.0, 0.0], &[]));
                assert_eq!(winding_number_2d([0.0, 0.0], &[]), 0);
                // Interval ends: the hit is at t = 6.
                let r = Ray::with_interval(v(0.5, 0.5, 5.0), v(0.0, 0.0, -1.0), 0.0, 6.0).unwrap();
                assert_eq!(crossings(&r, &poly).unwrap().t, 6.0);
                let r = r.with_t_max(Real::from_bits((6.0 as Real).to_bits() - 1));
                assert!(crossings(&r, &poly).is_none());
            }

            #[test]
            fn bad_input_never_hits() {
                let poly = z_poly(&[[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]], 0.0);
                let nan = Real::NAN;
                let inf = Real::INFINITY;
                let good = down(0.25, 0.25);
                for r in [
                    Ray::new_unchecked(good.origin, Vec3::ZERO, 0.0, inf),
                    Ray::new_unchecked(v(nan, 0.25, 5.0), good.dir(), 0.0, inf),
                    Ray::new_unchecked(good.origin, v(0.0, 0.0, -inf), 0.0, inf),
                    Ray::new_unchecked(v(0.25, 0.25, inf), good.dir(), 0.0, inf),
                    Ray::new_unchecked(good.origin, good.dir(), nan, inf),
                    Ray::new_unchecked(good.origin, good.dir(), 0.0, nan),
                    Ray::new_unchecked(good.origin, good.dir(), inf, inf),
                ] {
                    assert!(crossings(&r, &poly).is_none(), "{r:?}");
                    assert!(winding_number(&r, &poly).is_none(), "{r:?}");
                }
                let mut bad = poly.clone();
                bad.vertices[1] = v(nan, 0.0, 0.0);
                assert!(crossings(&good, &bad).is_none());
                let mut bad = poly.clone();
                bad.plane.normal = v(nan, 0.0, 1.0);
                assert!(crossings(&good, &bad).is_none());
                let mut bad = poly.clone();
                bad.plane.normal = Vec3::ZERO;
                assert!(crossings(&good, &bad).is_none());
                assert!(!point_in_polygon_crossings([nan, 0.0], &[[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]]));
                assert!(!point_in_polygon_crossings([0.1, 0.1], &[[0.0, 0.0], [inf, 0.0], [0.0, 1.0]]));
                assert_eq!(winding_number_2d([0.1, 0.1], &[[0.0, 0.0], [1.0, nan], [0.0, 1.0]]), 0);
            }

            #[test]
            fn huge_and_tiny_coordinates() {
                for s in [1e20 as Real, 1e-20 as Real, 1e30 as Real, 1e-30 as Real] {
                    let pts = [[0.0, 0.0], [s, 0.0], [s, s], [0.0, s]];
                    let poly = z_poly_exact(&pts, s);
                    for (p, inside) in [([0.5, 0.5], true), ([1.0, 0.5], true), ([0.0, 0.0], true), ([1.5, 0.5], false)] {
                        let r = Ray::new(v(p[0] * s, p[1] * s, 3.0 * s), v(0.0, 0.0, -1.0)).unwrap();
                        let h = crossings(&r, &poly);
                        assert_eq!(h.is_some(), inside, "scale {s} {p:?}");
                        if let Some(h) = h {
                            assert!((h.t / (2.0 * s) - 1.0).abs() < 1e-5);
                        }
                        assert_eq!(point_in_polygon_crossings([p[0] * s, p[1] * s], &pts), inside);
                    }
                }
            }
        }
    };
}

twin_tests!(f32_twin, f32);
twin_tests!(f64_twin, f64);

/// How often the generators hit edges and vertices exactly (printed with `--nocapture`).
#[test]
fn coverage_report() {
    use proptest::strategy::ValueTree;
    use proptest::test_runner::TestRunner;
    let mut runner = TestRunner::deterministic();
    for (name, strat) in [
        ("grid", grid_case(false).boxed()),
        ("coarse", grid_case(true).boxed()),
        ("random", random_case().boxed()),
    ] {
        let (mut n, mut hits, mut boundary, mut differ) = (0, 0, 0, 0);
        for _ in 0..3000 {
            let c = strat.new_tree(&mut runner).unwrap().current();
            let (normal, dp) = match c.plane {
                Some(p) => p,
                None => continue,
            };
            n += 1;
            let eo = rp::ray_polygon(
                c.o,
                c.d,
                &c.verts,
                normal,
                dp,
                c.lo,
                c.hi,
                rp::Rule::EvenOdd,
            );
            let nz = rp::ray_polygon(
                c.o,
                c.d,
                &c.verts,
                normal,
                dp,
                c.lo,
                c.hi,
                rp::Rule::NonZero,
            );
            if eo.is_some() != nz.is_some() {
                differ += 1;
            }
            if let Some(t) = nz {
                hits += 1;
                let (qo, qd) = (q3(c.o), q3(c.d));
                let p = add(&qo, &scale(&qd, &t));
                let k = rp::dominant_axis(normal);
                let keep = |v: &Q3| -> [Q; 2] {
                    let w: Vec<Q> = (0..3).filter(|&i| i != k).map(|i| v[i].clone()).collect();
                    [w[0].clone(), w[1].clone()]
                };
                let vs: Vec<[Q; 2]> = c.verts.iter().map(|v| keep(&q3(*v))).collect();
                if rp::on_boundary(&keep(&p), &vs) {
                    boundary += 1;
                }
            }
        }
        println!("{name}: {n} exact-plane cases, {hits} hits, {boundary} on the boundary, {differ} where the rules differ");
        if name != "random" {
            assert!(boundary * 20 >= n, "{name}: too few boundary cases");
        }
    }
}
