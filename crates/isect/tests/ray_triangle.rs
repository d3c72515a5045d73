//! Ray/triangle (RTR4 §22.8): every method against the exact rational reference, both twins.
//!
//! - `watertight` (and the `RayCast` default): decision equal to the reference on every case,
//!   random, grid and coarse; `(t, u, v)` within the documented bound.
//! - Möller–Trumbore (two-sided, culling) and the stored-normal variant: equal to the
//!   reference on every grid/coarse case; on random cases a disagreement only where the exact
//!   barycentrics (or `t`) lie within the documented band around the boundary; `(t, u, v)`
//!   within the documented bound.
mod support;

use proptest::prelude::*;
use support::gen;
use support::q::*;
use support::ref_ray_triangle as rt;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Regime {
    Grid,
    Coarse,
    Random,
}

#[derive(Clone, Debug)]
struct Case {
    o: [f64; 3],
    d: [f64; 3],
    tri: [[f64; 3]; 3],
    lo: Option<f64>,
    hi: Option<f64>,
    regime: Regime,
}

fn nonzero(d: [f64; 3]) -> [f64; 3] {
    if d == [0.0; 3] {
        [0.0, 0.0, 1.0]
    } else {
        d
    }
}

/// Barycentric weights for aimed rays on the grids: vertices, edge midpoints and quarter
/// points, interior and just-outside points (exact in f64, and in f32 after subtraction).
const AIM: [(f64, f64); 12] = [
    (0.0, 0.0),
    (1.0, 0.0),
    (0.0, 1.0),
    (0.5, 0.0),
    (0.0, 0.5),
    (0.5, 0.5),
    (0.25, 0.25),
    (0.25, 0.75),
    (0.75, 0.0),
    (-0.25, 0.5),
    (0.5, 0.75),
    (1.25, -0.25),
];

fn aimed(tri: &[[f64; 3]; 3], w: (f64, f64)) -> [f64; 3] {
    let mut p = [0.0; 3];
    for (k, pk) in p.iter_mut().enumerate() {
        *pk = tri[0][k] + w.0 * (tri[1][k] - tri[0][k]) + w.1 * (tri[2][k] - tri[0][k]);
    }
    p
}

fn interval(k: u8, a: f64, b: f64) -> (Option<f64>, Option<f64>) {
    let (a, b) = if a <= b { (a, b) } else { (b, a) };
    match k % 6 {
        0 => (Some(0.0), None),
        1 => (None, None),
        2 => (Some(0.0), Some(1.0)),
        3 => (Some(a), Some(b)),
        4 => (Some(1.0), Some(1.0)),
        _ => (Some(a), None),
    }
}

fn grid_case(coarse: bool) -> impl Strategy<Value = Case> {
    let v = move || {
        if coarse {
            gen::vec3_coarse().boxed()
        } else {
            gen::vec3_grid().boxed()
        }
    };
    let tval = move || {
        if coarse {
            gen::coarse().boxed()
        } else {
            gen::grid().boxed()
        }
    };
    (
        v(),
        v(),
        [v(), v(), v()],
        0usize..AIM.len() + 3,
        any::<u8>(),
        tval(),
        tval(),
    )
        .prop_map(move |(o, dfree, tri, aim, k, a, b)| {
            let d = if aim < AIM.len() {
                let p = aimed(&tri, AIM[aim]);
                [p[0] - o[0], p[1] - o[1], p[2] - o[2]]
            } else {
                dfree
            };
            let (lo, hi) = interval(k, a, b);
            Case {
                o,
                d: nonzero(d),
                tri,
                lo,
                hi,
                regime: if coarse { Regime::Coarse } else { Regime::Grid },
            }
        })
}

fn random_case() -> impl Strategy<Value = Case> {
    (
        gen::vec3_random(),
        gen::direction(),
        [gen::vec3_random(), gen::vec3_random(), gen::vec3_random()],
        0usize..6,
        (-0.2f64..1.2, -0.2f64..1.2),
        any::<u8>(),
        gen::random(),
        gen::random(),
    )
        .prop_map(|(o, dfree, tri, aim, w, k, a, b)| {
            let d = match aim {
                // Aimed at a vertex or at an edge point: the rounded direction passes within
                // an ulp of the boundary.
                0 => aimed(&tri, (0.0, 0.0)),
                1 => aimed(&tri, (w.0, 0.0)),
                2 => aimed(&tri, (w.0, 1.0 - w.0)),
                3 | 4 => aimed(&tri, w),
                _ => [o[0] + dfree[0], o[1] + dfree[1], o[2] + dfree[2]],
            };
            let d = [
                (d[0] - o[0]) as f32 as f64,
                (d[1] - o[1]) as f32 as f64,
                (d[2] - o[2]) as f32 as f64,
            ];
            let (lo, hi) = interval(k, a, b);
            Case {
                o,
                d: nonzero(d),
                tri,
                lo,
                hi,
                regime: Regime::Random,
            }
        })
}

fn any_case() -> impl Strategy<Value = Case> {
    prop_oneof![grid_case(false), grid_case(true), random_case()]
}

// ---- exact quantities for the bounds (shared by both twins) ----------------------------------

fn to_q3(v: [f64; 3]) -> Q3 {
    q3(v)
}

/// Value and permanent of the triple product `x · (y × z)`.
fn triple(x: &Q3, y: &Q3, z: &Q3) -> (Q, f64) {
    let value = dot(x, &cross(y, z));
    let a = |v: &Q3| {
        [
            to_f64(&abs(&v[0])),
            to_f64(&abs(&v[1])),
            to_f64(&abs(&v[2])),
        ]
    };
    let (x, y, z) = (a(x), a(y), a(z));
    let perm = x[0] * (y[1] * z[2] + y[2] * z[1])
        + x[1] * (y[2] * z[0] + y[0] * z[2])
        + x[2] * (y[0] * z[1] + y[1] * z[0]);
    (value, perm)
}

/// The Möller–Trumbore quantities A, U, V, T with their permanents.
struct MtExact {
    a: (Q, f64),
    u: (Q, f64),
    v: (Q, f64),
    t: (Q, f64),
}

fn mt_exact(c: &Case) -> MtExact {
    let (o, d) = (to_q3(c.o), to_q3(c.d));
    let p0 = to_q3(c.tri[0]);
    let e1 = sub(&to_q3(c.tri[1]), &p0);
    let e2 = sub(&to_q3(c.tri[2]), &p0);
    let s = sub(&o, &p0);
    MtExact {
        a: triple(&e1, &d, &e2),
        u: triple(&s, &d, &e2),
        v: triple(&d, &s, &e1),
        t: triple(&e2, &s, &e1),
    }
}

fn gamma(k: f64, eps: f64) -> f64 {
    let u = eps / 2.0;
    k * u / (1.0 - k * u)
}

/// True when the documented band of Möller–Trumbore contains the case: the exact barycentrics
/// (or t, or the determinant) are within their bound of the boundary.
fn mt_near_boundary(c: &Case, eps: f64) -> bool {
    let m = mt_exact(c);
    let g = |k| gamma(k, eps) * (1.0 + 1e-6);
    let abs_a = to_f64(&abs(&m.a.0));
    if abs_a <= g(7.0) * m.a.1 {
        return true;
    }
    // Barycentric distances to the boundary, exactly, against the band widths.
    let u = to_f64(&(&m.u.0 / &m.a.0)).abs();
    let v = to_f64(&(&m.v.0 / &m.a.0)).abs();
    let w = to_f64(&((&m.a.0 - &m.u.0 - &m.v.0) / &m.a.0)).abs();
    let t = &m.t.0 / &m.a.0;
    let near_u = u <= g(7.0) * m.u.1 / abs_a;
    let near_v = v <= g(7.0) * m.v.1 / abs_a;
    let near_w = w <= g(8.0) * (m.a.1 + m.u.1 + m.v.1) / abs_a;
    let near_t = |b: Option<f64>| match b {
        Some(b) => to_f64(&abs(&(&t - q(b)))) <= g(9.0) * (m.t.1 + b.abs() * m.a.1) / abs_a,
        None => false,
    };
    near_u || near_v || near_w || near_t(c.lo) || near_t(c.hi)
}

/// The documented Möller–Trumbore bound on (t, u, v) for a hit (None: no bound applies).
fn mt_value_bounds(c: &Case, eps: f64) -> Option<[f64; 3]> {
    let m = mt_exact(c);
    let g = |k| gamma(k, eps);
    let abs_a = to_f64(&abs(&m.a.0));
    let den = abs_a - g(7.0) * m.a.1;
    if den <= 0.0 {
        return None;
    }
    let b = |x: &Q, gx: f64, px: f64| {
        let xv = to_f64(&(x / &m.a.0)).abs();
        ((gx * px + xv * g(7.0) * m.a.1) / den * (1.0 + g(2.0)) + g(2.0) * xv) * (1.0 + 1e-6)
    };
    Some([
        b(&m.t.0, g(8.0), m.t.1),
        b(&m.u.0, g(7.0), m.u.1),
        b(&m.v.0, g(7.0), m.v.1),
    ])
}

/// The documented watertight bound on (t, u, v): the larger of the float-path and f64-path
/// bounds (the test cannot see which path ran); `f64::INFINITY` where none applies.
fn wt_value_bounds(c: &Case, exact: &(Q, Q, Q), eps: f64, eta: f64) -> [f64; 3] {
    let o = to_q3(c.o);
    let d = to_q3(c.d);
    let p: Vec<Q3> = c.tri.iter().map(|&v| sub(&to_q3(v), &o)).collect();
    let m = p
        .iter()
        .flat_map(|v| v.iter().map(|x| to_f64(&abs(x))))
        .fold(0.0, f64::max);
    let dz = c.d.iter().fold(0.0f64, |a, x| a.max(x.abs()));
    let n = cross(&sub(&p[1], &p[0]), &sub(&p[2], &p[0]));
    let nd = to_f64(&abs(&dot(&n, &d)));
    let (t, u, v) = (
        to_f64(&exact.0).abs(),
        to_f64(&exact.1).abs(),
        to_f64(&exact.2).abs(),
    );
    let one = |delta: f64, delta_t: f64, big: f64, e: f64, extra: f64| -> [f64; 3] {
        let den = big - 3.0 * delta;
        if den <= 0.0 {
            return [f64::INFINITY; 3];
        }
        [
            (delta_t + 3.0 * delta * t) / den + 2.0 * e * t + extra * t,
            delta * (1.0 + 3.0 * u) / den + 2.0 * e * u + extra * u,
            delta * (1.0 + 3.0 * v) / den + 2.0 * e * v + extra * v,
        ]
    };
    let fast = one(
        64.0 * eps * m * m,
        512.0 * eps * m * m * m / dz + 32.0 * eta * (m * m + 1.0),
        nd / dz,
        eps,
        0.0,
    );
    let e64 = f64::EPSILON;
    let slow = one(
        32.0 * e64 * dz * m * m,
        32.0 * e64 * m * m * m,
        nd,
        e64,
        eps,
    );
    let mut out = [0.0; 3];
    for k in 0..3 {
        out[k] = fast[k].max(slow[k]) * (1.0 + 1e-6) + 1e-300;
    }
    out
}

macro_rules! twin_tests {
    ($name:ident, $twin:ident) => {
        mod $name {
            use super::*;
            use isect::$twin::geom::{Ray, Triangle, TriangleHit};
            use isect::$twin::query::ray_triangle::*;
            use isect::$twin::query::RayCast;
            use isect::$twin::{Real, Vec3};

            const EPS: f64 = Real::EPSILON as f64;
            const ETA: f64 = Real::MIN_POSITIVE as f64;

            fn v3(a: [f64; 3]) -> Vec3 {
                Vec3::new(a[0] as Real, a[1] as Real, a[2] as Real)
            }

            fn ray_of(c: &Case) -> Ray {
                Ray::with_interval(
                    v3(c.o),
                    v3(c.d),
                    c.lo.map_or(Real::NEG_INFINITY, |x| x as Real),
                    c.hi.map_or(Real::INFINITY, |x| x as Real),
                )
                .unwrap()
            }

            fn tri_of(c: &Case) -> Triangle {
                Triangle::new(v3(c.tri[0]), v3(c.tri[1]), v3(c.tri[2])).unwrap()
            }

            fn within(h: &TriangleHit, exact: &(Q, Q, Q), b: [f64; 3]) -> Result<(), String> {
                let got = [h.t as f64, h.u as f64, h.v as f64];
                let want = [to_f64(&exact.0), to_f64(&exact.1), to_f64(&exact.2)];
                for k in 0..3 {
                    let err = (got[k] - want[k]).abs();
                    if err > b[k] || err.is_nan() {
                        return Err(format!(
                            "component {k}: got {} want {} err {err:e} bound {:e}",
                            got[k], want[k], b[k]
                        ));
                    }
                }
                Ok(())
            }

            fn check(c: &Case) -> Result<(), TestCaseError> {
                let ray = ray_of(c);
                let tri = tri_of(c);
                let exact = rt::ray_triangle(c.o, c.d, c.tri, c.lo, c.hi);
                let exact_c = rt::ray_triangle_culling(c.o, c.d, c.tri, c.lo, c.hi);

                // Watertight: exact decision on every case.
                let wt = watertight(&ray, &tri);
                prop_assert_eq!(wt.is_some(), exact.is_some(), "watertight {:?}", c);
                let pre = watertight_pre(&WatertightRay::new(&ray), &tri);
                prop_assert_eq!(pre, wt);
                prop_assert_eq!(tri.ray_cast(&ray), wt);
                if let (Some(h), Some(e)) = (&wt, &exact) {
                    prop_assert!(h.t >= ray.t_min && h.t <= ray.t_max);
                    prop_assert!(h.u >= 0.0 && h.v >= 0.0 && h.u + h.v <= 1.0);
                    let b = wt_value_bounds(c, e, EPS, ETA);
                    if let Err(msg) = within(h, e, b) {
                        prop_assert!(false, "watertight values: {} {:?}", msg, c);
                    }
                }

                // The float methods.
                let mt = moller_trumbore(&ray, &tri);
                let mtc = moller_trumbore_culling(&ray, &tri);
                let wn = with_normal(&ray, &PrecomputedTriangle::new(&tri));
                if c.regime == Regime::Random {
                    for (name, got, want) in [
                        ("moller_trumbore", &mt, &exact),
                        ("moller_trumbore_culling", &mtc, &exact_c),
                        ("with_normal", &wn, &exact),
                    ] {
                        if got.is_some() != want.is_some() {
                            prop_assert!(
                                mt_near_boundary(c, EPS),
                                "{} disagrees away from the boundary {:?}",
                                name,
                                c
                            );
                        }
                    }
                } else {
                    prop_assert_eq!(mt.is_some(), exact.is_some(), "mt {:?}", c);
                    prop_assert_eq!(mtc.is_some(), exact_c.is_some(), "mtc {:?}", c);
                    prop_assert_eq!(wn.is_some(), exact.is_some(), "with_normal {:?}", c);
                }
                if let Some(e) = &exact {
                    if let Some(b) = mt_value_bounds(c, EPS) {
                        for (name, got) in [("mt", &mt), ("mtc", &mtc), ("with_normal", &wn)] {
                            if let Some(h) = got {
                                if let Err(msg) = within(h, e, b) {
                                    prop_assert!(false, "{} values: {} {:?}", name, msg, c);
                                }
                            }
                        }
                    }
                }
                Ok(())
            }

            proptest! {
                #![proptest_config(ProptestConfig::with_cases(3000))]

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
                fn mixed(c in any_case()) {
                    check(&c)?;
                }

                /// Rays aimed within an ulp of a random edge: exact decisions must still hold.
                #[test]
                fn nudged_edges(
                    o in gen::vec3_random(),
                    tri in [gen::vec3_random(), gen::vec3_random(), gen::vec3_random()],
                    lam in 0.0f64..1.0,
                    edge in 0usize..3,
                    nudge in -3i32..=3,
                ) {
                    let (a, b) = (tri[edge], tri[(edge + 1) % 3]);
                    let mut d = [0.0; 3];
                    for k in 0..3 {
                        let p = a[k] + lam * (b[k] - a[k]);
                        let x = (p - o[k]) as f32;
                        // Step the rounded direction a few ulps either way.
                        let bits = x.to_bits() as i64 + nudge as i64 * (k as i64 - 1);
                        d[k] = f32::from_bits(bits.clamp(0, u32::MAX as i64) as u32) as f64;
                        if !d[k].is_finite() {
                            d[k] = x as f64;
                        }
                    }
                    let c = Case { o, d: nonzero(d), tri, lo: Some(0.0), hi: None, regime: Regime::Random };
                    check(&c)?;
                }
            }

            fn v(x: Real, y: Real, z: Real) -> Vec3 {
                Vec3::new(x, y, z)
            }

            fn all_methods(ray: &Ray, tri: &Triangle) -> [Option<TriangleHit>; 5] {
                [
                    watertight(ray, tri),
                    moller_trumbore(ray, tri),
                    moller_trumbore_culling(ray, tri),
                    with_normal(ray, &PrecomputedTriangle::new(tri)),
                    tri.ray_cast(ray),
                ]
            }

            fn unit_tri() -> Triangle {
                Triangle::new(v(0.0, 0.0, 0.0), v(1.0, 0.0, 0.0), v(0.0, 1.0, 0.0)).unwrap()
            }

            /// The exact reference on a hand-made ray (bounds as given).
            fn exact_of(ray: &Ray, tri: &Triangle) -> Option<(Q, Q, Q)> {
                let f = |p: Vec3| [p.x as f64, p.y as f64, p.z as f64];
                let lo = (ray.t_min > Real::NEG_INFINITY).then_some(ray.t_min as f64);
                let hi = (ray.t_max < Real::INFINITY).then_some(ray.t_max as f64);
                rt::ray_triangle(f(ray.origin), f(ray.dir()), [f(tri.v0), f(tri.v1), f(tri.v2)], lo, hi)
            }

            #[test]
            fn vertex_and_edge_hits() {
                let tri = unit_tri();
                for (p, u, w) in [
                    (v(0.0, 0.0, 0.0), 0.0, 0.0),
                    (v(1.0, 0.0, 0.0), 1.0, 0.0),
                    (v(0.0, 1.0, 0.0), 0.0, 1.0),
                    (v(0.5, 0.5, 0.0), 0.5, 0.5),
                    (v(0.5, 0.0, 0.0), 0.5, 0.0),
                ] {
                    // From above, the vertices appear counter-clockwise: a front face.
                    let ray = Ray::new(p + v(0.0, 0.0, 2.0), v(0.0, 0.0, -1.0)).unwrap();
                    for h in all_methods(&ray, &tri) {
                        let h = h.expect("vertex/edge hit");
                        assert_eq!((h.t, h.u, h.v), (2.0, u, w));
                    }
                    let back = Ray::new(p - v(0.0, 0.0, 2.0), v(0.0, 0.0, 1.0)).unwrap();
                    assert!(moller_trumbore_culling(&back, &tri).is_none());
                    assert!(moller_trumbore(&back, &tri).is_some());
                    assert!(watertight(&back, &tri).is_some());
                }
                // Just outside an edge, by one ulp in the origin.
                let x = (1.0 as Real).next_up_compat();
                let ray = Ray::new(v(x, 0.0, 1.0), v(0.0, 0.0, -1.0)).unwrap();
                assert!(watertight(&ray, &tri).is_none());
            }

            trait NextUp {
                fn next_up_compat(self) -> Self;
            }
            impl NextUp for Real {
                fn next_up_compat(self) -> Self {
                    Real::from_bits(self.to_bits() + 1)
                }
            }

            #[test]
            fn fan_around_a_vertex_is_watertight() {
                // Eight triangles around the origin in the plane z = 0.1·(x + y); rays aimed at
                // the shared vertex and the shared edges from many origins hit at least one,
                // and hits on a shared edge come in pairs.
                let ring: Vec<Vec3> = (0..8)
                    .map(|k| {
                        let a = k as f64 * std::f64::consts::TAU / 8.0;
                        let (x, y) = ((a.cos() * 3.0) as Real, (a.sin() * 3.0) as Real);
                        v(x, y, 0.1 * (x + y))
                    })
                    .collect();
                let c = v(0.0, 0.0, 0.0);
                let tris: Vec<Triangle> = (0..8)
                    .map(|k| Triangle::new(c, ring[k], ring[(k + 1) % 8]).unwrap())
                    .collect();
                for i in 0..200 {
                    let o = v(
                        (i as Real * 0.37).sin() * 2.0,
                        (i as Real * 0.91).cos() * 2.0,
                        5.0 + (i % 7) as Real,
                    );
                    for target in [c, ring[i % 8] * 0.5, (ring[i % 8] + ring[(i + 1) % 8]) * 0.25] {
                        let ray = Ray::new(o, target - o).unwrap();
                        let hits: Vec<usize> =
                            (0..8).filter(|&k| watertight(&ray, &tris[k]).is_some()).collect();
                        assert!(!hits.is_empty(), "ray {:?} slipped through", ray);
                        for (k, t) in tris.iter().enumerate() {
                            assert_eq!(watertight(&ray, t).is_some(), exact_of(&ray, t).is_some(), "tri {k}");
                        }
                    }
                }
            }

            #[test]
            fn in_plane_and_degenerate_miss() {
                let tri = unit_tri();
                // In the plane, crossing the triangle.
                let ray = Ray::new(v(-1.0, 0.25, 0.0), v(1.0, 0.0, 0.0)).unwrap();
                assert_eq!(all_methods(&ray, &tri), [None; 5]);
                // Along an edge.
                let ray = Ray::new(v(-1.0, 0.0, 0.0), v(1.0, 0.0, 0.0)).unwrap();
                assert_eq!(all_methods(&ray, &tri), [None; 5]);
                // Zero-area triangles, hit edge-on or through their segment.
                for deg in [
                    Triangle::new(v(0.0, 0.0, 0.0), v(1.0, 1.0, 0.0), v(2.0, 2.0, 0.0)).unwrap(),
                    Triangle::new(v(1.0, 1.0, 0.0), v(1.0, 1.0, 0.0), v(1.0, 1.0, 0.0)).unwrap(),
                    Triangle::new(v(0.0, 0.0, 0.0), v(1.0, 1.0, 0.0), v(1.0, 1.0, 0.0)).unwrap(),
                ] {
                    for ray in [
                        Ray::new(v(1.0, 1.0, 3.0), v(0.0, 0.0, -1.0)).unwrap(),
                        Ray::new(v(-1.0, -1.0, 0.0), v(1.0, 1.0, 0.0)).unwrap(),
                        Ray::new(v(0.0, 2.0, 0.0), v(1.0, -1.0, 0.0)).unwrap(),
                    ] {
                        assert_eq!(all_methods(&ray, &deg), [None; 5]);
                    }
                }
            }

            #[test]
            fn interval_ends_are_closed() {
                let tri = unit_tri();
                let o = v(0.25, 0.25, 1.0);
                let d = v(0.0, 0.0, -0.5); // hit at t = 2
                for (lo, hi, hit) in [
                    (0.0, 2.0, true),
                    (2.0, 2.0, true),
                    (2.0, 5.0, true),
                    (0.0, (2.0 as Real).next_down_compat(), false),
                    ((2.0 as Real).next_up_compat(), 9.0, false),
                    (Real::NEG_INFINITY, Real::INFINITY, true),
                ] {
                    let ray = Ray::with_interval(o, d, lo, hi).unwrap();
                    for (i, h) in all_methods(&ray, &tri).iter().enumerate() {
                        assert_eq!(h.is_some(), hit, "method {i} [{lo}, {hi}]");
                    }
                }
                // Origin on the triangle: t = 0 hits with t_min = 0.
                let ray = Ray::new(v(0.25, 0.25, 0.0), v(0.3, 0.1, 1.0)).unwrap();
                assert_eq!(watertight(&ray, &tri).unwrap().t, 0.0);
                // Behind the origin: only a line hits.
                let ray = Ray::new(v(0.25, 0.25, -1.0), v(0.0, 0.0, -1.0)).unwrap();
                assert!(watertight(&ray, &tri).is_none());
                let line = Ray::with_interval(ray.origin, ray.dir(), Real::NEG_INFINITY, Real::INFINITY).unwrap();
                assert_eq!(watertight(&line, &tri).unwrap().t, -1.0);
            }

            trait NextDown {
                fn next_down_compat(self) -> Self;
            }
            impl NextDown for Real {
                fn next_down_compat(self) -> Self {
                    Real::from_bits(self.to_bits() - 1)
                }
            }

            #[test]
            fn bad_input_never_hits() {
                let tri = unit_tri();
                let good = Ray::new(v(0.25, 0.25, 1.0), v(0.0, 0.0, -1.0)).unwrap();
                let nan = Real::NAN;
                let inf = Real::INFINITY;
                let rays = [
                    Ray::new_unchecked(good.origin, Vec3::ZERO, 0.0, inf),
                    Ray::new_unchecked(v(nan, 0.25, 1.0), good.dir(), 0.0, inf),
                    Ray::new_unchecked(good.origin, v(0.0, nan, -1.0), 0.0, inf),
                    Ray::new_unchecked(v(inf, 0.25, 1.0), good.dir(), 0.0, inf),
                    Ray::new_unchecked(good.origin, v(0.0, 0.0, -inf), 0.0, inf),
                    Ray::new_unchecked(good.origin, good.dir(), nan, inf),
                    Ray::new_unchecked(good.origin, good.dir(), 0.0, nan),
                    Ray::new_unchecked(good.origin, good.dir(), inf, inf),
                    Ray::new_unchecked(good.origin, good.dir(), -inf, -inf),
                    Ray::new_unchecked(good.origin, good.dir(), 3.0, 1.0),
                ];
                for (i, ray) in rays.iter().enumerate() {
                    assert!(watertight(ray, &tri).is_none(), "ray {i}");
                    // The float methods must not panic; on non-finite data they may answer anything.
                    let _ = all_methods(ray, &tri);
                }
                for bad in [
                    Triangle { v0: v(nan, 0.0, 0.0), ..tri },
                    Triangle { v1: v(1.0, nan, 0.0), ..tri },
                    Triangle { v2: v(0.0, 1.0, inf), ..tri },
                    Triangle { v0: v(-inf, -inf, 0.0), ..tri },
                ] {
                    assert!(watertight(&good, &bad).is_none());
                    let _ = all_methods(&good, &bad);
                }
            }

            #[test]
            fn huge_and_tiny_coordinates() {
                for scale in [1e20 as Real, 1e-20 as Real, 1e30 as Real, 1e-30 as Real] {
                    let tri = Triangle::new(
                        v(0.0, 0.0, 0.0) * scale,
                        v(1.0, 0.0, 0.0) * scale,
                        v(0.0, 1.0, 0.0) * scale,
                    )
                    .unwrap();
                    for (p, inside) in [
                        (v(0.25, 0.25, 0.0), Some(true)),
                        (v(0.5, 0.5, 0.0), None),
                        (v(0.0, 0.0, 0.0), Some(true)),
                        (v(0.6, 0.6, 0.0), Some(false)),
                    ] {
                        let o = v(0.1, 0.2, 1.0) * scale;
                        let ray = Ray::new(o, p * scale - o).unwrap();
                        let exact = exact_of(&ray, &tri);
                        let h = watertight(&ray, &tri);
                        assert_eq!(h.is_some(), exact.is_some(), "scale {scale} p {p:?}");
                        if let Some(inside) = inside {
                            assert_eq!(h.is_some(), inside, "scale {scale} p {p:?}");
                        }
                        if let Some(h) = h {
                            assert!((h.t - 1.0).abs() < 1e-4, "t {}", h.t);
                            assert!(h.u.is_finite() && h.v.is_finite());
                        }
                        let _ = all_methods(&ray, &tri);
                    }
                }
                // Far from the origin: a triangle at 1e6 with a small ray offset.
                let big = 1.0e6 as Real;
                let tri = Triangle::new(v(big, big, 5.0), v(big + 1.0, big, 5.0), v(big, big + 1.0, 5.0)).unwrap();
                let ray = Ray::new(v(big + 0.5, big + 0.5, 0.0), v(0.0, 0.0, 1.0)).unwrap();
                let h = watertight(&ray, &tri).unwrap();
                assert_eq!((h.t, h.u, h.v), (5.0, 0.5, 0.5));
            }

            #[test]
            fn precomputed_matches_plain_on_exact_data() {
                let tri = unit_tri();
                let pre = PrecomputedTriangle::new(&tri);
                assert_eq!(pre.n, v(0.0, 0.0, 1.0));
                let ray = Ray::new(v(0.25, 0.5, -3.0), v(0.0, 0.0, 1.0)).unwrap();
                assert_eq!(with_normal(&ray, &pre), moller_trumbore(&ray, &tri));
                assert_eq!(with_normal(&ray, &pre), watertight(&ray, &tri));
            }
        }
    };
}

twin_tests!(f32_twin, f32);
twin_tests!(f64_twin, f64);

/// Counts how often the generators reach the hard cases, and how often the float methods
/// disagree with the exact answer (printed with `--nocapture`); asserts the grids really hit
/// edges and vertices.
#[test]
fn coverage_report() {
    use isect::f32::geom::{Ray, Triangle};
    use isect::f32::query::ray_triangle::*;
    use isect::f32::Vec3;
    use proptest::strategy::ValueTree;
    use proptest::test_runner::TestRunner;
    let v3 = |a: [f64; 3]| Vec3::new(a[0] as f32, a[1] as f32, a[2] as f32);
    let mut runner = TestRunner::deterministic();
    for (name, strat) in [
        ("grid", grid_case(false).boxed()),
        ("coarse", grid_case(true).boxed()),
        ("random", random_case().boxed()),
    ] {
        let (mut hits, mut boundary, mut mt_wrong, mut wn_wrong) = (0, 0, 0, 0);
        let n = 4000;
        for _ in 0..n {
            let c = strat.new_tree(&mut runner).unwrap().current();
            let ray = Ray::with_interval(
                v3(c.o),
                v3(c.d),
                c.lo.map_or(f32::NEG_INFINITY, |x| x as f32),
                c.hi.map_or(f32::INFINITY, |x| x as f32),
            )
            .unwrap();
            let tri = Triangle::new(v3(c.tri[0]), v3(c.tri[1]), v3(c.tri[2])).unwrap();
            let exact = rt::ray_triangle(c.o, c.d, c.tri, c.lo, c.hi);
            if let Some((t, u, v)) = &exact {
                hits += 1;
                let w = qi(1) - u - v;
                let at_end = c.lo.is_some_and(|l| *t == q(l)) || c.hi.is_some_and(|h| *t == q(h));
                if sgn(u) == 0 || sgn(v) == 0 || sgn(&w) == 0 || at_end {
                    boundary += 1;
                }
            }
            if moller_trumbore(&ray, &tri).is_some() != exact.is_some() {
                mt_wrong += 1;
            }
            if with_normal(&ray, &PrecomputedTriangle::new(&tri)).is_some() != exact.is_some() {
                wn_wrong += 1;
            }
        }
        println!(
            "{name}: {n} cases, {hits} hits, {boundary} on an edge/vertex/interval end, \
             MT wrong {mt_wrong}, with_normal wrong {wn_wrong}"
        );
        if name != "random" {
            assert!(boundary * 20 >= n, "{name}: too few boundary cases");
            assert_eq!(mt_wrong + wn_wrong, 0);
        }
    }
}
