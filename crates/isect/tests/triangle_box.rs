//! Triangle/AABB (RTR4 §22.12): `sat_exact` must agree with the exact rational reference on
//! every case; `sat` must agree on every grid and coarse case and elsewhere may only err
//! towards "overlap", within its documented band (the box widened by `2w` overlaps).
mod support;

use proptest::prelude::*;
use support::gen;
use support::q::*;
use support::ref_triangle_box as r;

type V3 = [f64; 3];
type Tri = [V3; 3];

fn tri_of<S: Strategy<Value = V3>>(g: impl Fn() -> S) -> impl Strategy<Value = Tri> {
    [g(), g(), g()]
}

/// A box: a corner from the regime and an extent per axis (zero extents are frequent).
fn box_of(v: impl Strategy<Value = V3>) -> impl Strategy<Value = (V3, V3)> {
    (v, [gen::extent(), gen::extent(), gen::extent()]).prop_map(|(lo, e)| {
        let hi = [lo[0] + e[0], lo[1] + e[1], lo[2] + e[2]];
        (lo, hi.map(|x| x as f32 as f64))
    })
}

fn grid_box() -> impl Strategy<Value = (V3, V3)> {
    (gen::vec3_grid(), [0i32..=8, 0i32..=8, 0i32..=8]).prop_map(|(lo, e)| {
        (
            lo,
            [
                lo[0] + e[0] as f64 / 4.0,
                lo[1] + e[1] as f64 / 4.0,
                lo[2] + e[2] as f64 / 4.0,
            ],
        )
    })
}

fn coarse_box() -> impl Strategy<Value = (V3, V3)> {
    (gen::vec3_coarse(), [0i32..=4, 0i32..=4, 0i32..=4]).prop_map(|(lo, e)| {
        (
            lo,
            [
                lo[0] + e[0] as f64 / 2.0,
                lo[1] + e[1] as f64 / 2.0,
                lo[2] + e[2] as f64 / 2.0,
            ],
        )
    })
}

fn weight() -> impl Strategy<Value = f64> {
    (-4i32..=8).prop_map(|k| k as f64 / 4.0)
}

/// Contacts built on purpose from a grid box: a triangle in a face plane, a vertex on a box
/// edge or corner, a triangle through a box edge, degenerate triangles, the box flat.
fn constructed() -> impl Strategy<Value = (Tri, V3, V3, bool)> {
    (
        grid_box(),
        tri_of(gen::vec3_grid),
        0usize..3,
        0usize..9,
        [weight(), weight(), weight()],
        any::<bool>(),
    )
        .prop_map(|((lo, hi), mut t, k, kind, w, side)| {
            let face = if side { hi[k] } else { lo[k] };
            let lerp = |a: f64, b: f64, s: f64| a + (b - a) * s;
            let mut exact = true;
            match kind {
                0 => {
                    // In the plane of a face.
                    for v in t.iter_mut() {
                        v[k] = face;
                    }
                }
                1 => {
                    // A vertex on a box edge (along axis k).
                    let (i, j) = ((k + 1) % 3, (k + 2) % 3);
                    t[0][i] = if side { hi[i] } else { lo[i] };
                    t[0][j] = if w[1] > 0.5 { hi[j] } else { lo[j] };
                    t[0][k] = lerp(lo[k], hi[k], w[0].clamp(0.0, 1.0));
                }
                2 => {
                    // A vertex on a box corner, the rest outside-ish.
                    t[0] = [
                        if side { hi[0] } else { lo[0] },
                        if w[0] > 0.0 { hi[1] } else { lo[1] },
                        if w[1] > 0.0 { hi[2] } else { lo[2] },
                    ];
                }
                3 => {
                    // An edge through a box edge: two vertices mirrored about an edge point.
                    let (i, j) = ((k + 1) % 3, (k + 2) % 3);
                    let mut p = [0.0; 3];
                    p[i] = if side { hi[i] } else { lo[i] };
                    p[j] = hi[j];
                    p[k] = lerp(lo[k], hi[k], 0.5);
                    let d = [w[0], w[1], w[2]];
                    t[0] = [p[0] + d[0], p[1] + d[1], p[2] + d[2]];
                    t[1] = [p[0] - d[0], p[1] - d[1], p[2] - d[2]];
                }
                4 => {
                    // Degenerate: a segment.
                    t[2] = [
                        lerp(t[0][0], t[1][0], w[0]),
                        lerp(t[0][1], t[1][1], w[0]),
                        lerp(t[0][2], t[1][2], w[0]),
                    ];
                }
                5 => {
                    // Degenerate: a point, often on the boundary.
                    t[0][k] = face;
                    t[1] = t[0];
                    t[2] = t[0];
                }
                7 | 8 => {
                    // A sliver: the third vertex just off the line of the first two (its
                    // float normal is inaccurate), often near the box.
                    let d = if kind == 7 {
                        2f64.powi(-18)
                    } else {
                        2f64.powi(-40)
                    };
                    t[2] = [
                        lerp(t[0][0], t[1][0], w[0]),
                        lerp(t[0][1], t[1][1], w[0]) + d,
                        lerp(t[0][2], t[1][2], w[0]),
                    ];
                    t[2] = t[2].map(|x| x as f32 as f64);
                    exact = false;
                }
                _ => {
                    // A face plane touching the triangle at a vertex from outside.
                    t[0][k] = face;
                    let s = if side { 1.0 } else { -1.0 };
                    t[1][k] = face + s * w[0].abs();
                    t[2][k] = face + s * w[1].abs();
                }
            }
            (t, lo, hi, exact)
        })
}

macro_rules! twin {
    ($m:ident, $T:ident) => {
        mod $m {
            use super::*;
            use isect::$T::geom::{Aabb, Triangle};
            use isect::$T::query::triangle_box::{sat, sat_exact};
            use isect::$T::query::Overlaps;
            use isect::$T::{Real, Vec3};

            fn v(a: V3) -> Vec3 {
                Vec3::new(a[0] as Real, a[1] as Real, a[2] as Real)
            }
            fn f(x: Vec3) -> V3 {
                [x.x as f64, x.y as f64, x.z as f64]
            }
            fn make(t: &Tri, lo: V3, hi: V3) -> (Triangle, Aabb) {
                (
                    Triangle {
                        v0: v(t[0]),
                        v1: v(t[1]),
                        v2: v(t[2]),
                    },
                    Aabb {
                        min: v(lo),
                        max: v(hi),
                    },
                )
            }

            /// The widening of the documented band, evaluated like the library (in f64, a
            /// little larger).
            fn widening(tri: &Triangle, b: &Aabb) -> V3 {
                let (lo, hi) = (f(b.min), f(b.max));
                let u = Real::EPSILON as f64 / 2.0;
                core::array::from_fn(|k| {
                    let c = (lo[k] + hi[k]) / 2.0;
                    let h = (hi[k] - lo[k]) / 2.0;
                    let m = [tri.v0, tri.v1, tri.v2]
                        .iter()
                        .map(|p| (f(*p)[k] - c).abs())
                        .fold(0.0, f64::max);
                    (12.0 * u * (h + c.abs() + m)) * 1.01 + 2.0 * Real::MIN_POSITIVE as f64
                })
            }

            /// The thirteen axes exactly as `sat` computes them (same operations, so the same
            /// rounding).
            fn computed_axes(tri: &Triangle) -> Vec<V3> {
                let e = [tri.v1 - tri.v0, tri.v2 - tri.v1, tri.v0 - tri.v2];
                let mut axes = vec![[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
                axes.push(f(e[0].cross(e[1])));
                for g in e.map(f) {
                    axes.push([0.0, -g[2], g[1]]);
                    axes.push([g[2], 0.0, -g[0]]);
                    axes.push([-g[1], g[0], 0.0]);
                }
                axes
            }

            /// `exact`: whether sat must equal the reference (exact arithmetic regime).
            fn check(t: &Tri, lo: V3, hi: V3, exact: bool) -> Result<(), TestCaseError> {
                let (tri, b) = make(t, lo, hi);
                let tt = [f(tri.v0), f(tri.v1), f(tri.v2)];
                let (lo, hi) = (f(b.min), f(b.max));
                let want = r::overlap(tt, lo, hi);
                prop_assert_eq!(
                    sat_exact(&tri, &b),
                    want,
                    "sat_exact {:?} {:?} {:?}",
                    tt,
                    lo,
                    hi
                );
                let got = sat(&tri, &b);
                prop_assert_eq!(tri.overlaps(&b), got);
                prop_assert_eq!(b.overlaps(&tri), got);
                // Vertex order does not matter.
                let rot = Triangle {
                    v0: tri.v1,
                    v1: tri.v2,
                    v2: tri.v0,
                };
                let rev = Triangle {
                    v0: tri.v0,
                    v1: tri.v2,
                    v2: tri.v1,
                };
                prop_assert_eq!(sat_exact(&rot, &b), want);
                prop_assert_eq!(sat_exact(&rev, &b), want);
                if want {
                    prop_assert!(
                        got,
                        "sat said separated for touching/overlapping {:?} {:?} {:?}",
                        tt,
                        lo,
                        hi
                    );
                    prop_assert!(sat(&rot, &b) && sat(&rev, &b));
                } else if got {
                    prop_assert!(
                        !exact,
                        "sat false positive on exact input {:?} {:?} {:?}",
                        tt,
                        lo,
                        hi
                    );
                    // The documented band: on every axis as sat computes it, the exact
                    // projections of the triangle and of the box widened by 2w meet, up to
                    // an absolute MIN_POSITIVE (products that underflow).
                    let w = widening(&tri, &b);
                    let qlo: Q3 = core::array::from_fn(|k| q(lo[k]) - q(2.0 * w[k]));
                    let qhi: Q3 = core::array::from_fn(|k| q(hi[k]) + q(2.0 * w[k]));
                    let qt = tt.map(q3);
                    for a in computed_axes(&tri) {
                        let a = q3(a);
                        let p: Vec<Q> = qt.iter().map(|x| dot(&a, x)).collect();
                        let (tmin, tmax) = (
                            min(&min(&p[0], &p[1]), &p[2]),
                            max(&max(&p[0], &p[1]), &p[2]),
                        );
                        let mut bmin = zero();
                        let mut bmax = zero();
                        for k in 0..3 {
                            let (x, y) = (&a[k] * &qlo[k], &a[k] * &qhi[k]);
                            bmin = &bmin + &min(&x, &y);
                            bmax = &bmax + &max(&x, &y);
                        }
                        let tau = q(2.0 * Real::MIN_POSITIVE as f64);
                        prop_assert!(
                            !(tmin > &bmax + &tau || &tmax + &tau < bmin),
                            "sat false positive beyond its band on axis {:?}: {:?} {:?} {:?}",
                            a,
                            tt,
                            lo,
                            hi
                        );
                    }
                }
                Ok(())
            }

            proptest! {
                #![proptest_config(ProptestConfig::with_cases(1500))]

                #[test]
                fn grid(t in tri_of(gen::vec3_grid), b in grid_box()) {
                    check(&t, b.0, b.1, true)?;
                }

                #[test]
                fn coarse(t in tri_of(gen::vec3_coarse), b in coarse_box()) {
                    check(&t, b.0, b.1, true)?;
                }

                #[test]
                fn random(t in tri_of(gen::vec3_random), b in box_of(gen::vec3_random())) {
                    check(&t, b.0, b.1, false)?;
                }

                #[test]
                fn mixed(t in tri_of(gen::vec3), b in box_of(gen::vec3())) {
                    check(&t, b.0, b.1, false)?;
                }

                #[test]
                fn contacts(c in constructed()) {
                    check(&c.0, c.1, c.2, c.3)?;
                }

                #[test]
                fn huge_and_tiny(c in constructed(), big in any::<bool>()) {
                    // Power-of-two scales keep the grid exact; 1e±20 scales round (f32).
                    let s = if big { 1e20 } else { 1e-20 };
                    let sc = |x: V3| x.map(|y| ((y * s) as Real) as f64);
                    let t = c.0.map(sc);
                    check(&t, sc(c.1), sc(c.2), false)?;
                    let p = if big { 2f64.powi(20) } else { 2f64.powi(-20) };
                    let sp = |x: V3| x.map(|y| y * p);
                    check(&c.0.map(sp), sp(c.1), sp(c.2), c.3)?;
                }
            }

            #[test]
            fn hand_cases() {
                let t = |a: V3, b: V3, c: V3| Triangle {
                    v0: v(a),
                    v1: v(b),
                    v2: v(c),
                };
                let unit = Aabb {
                    min: Vec3::ZERO,
                    max: Vec3::ONE,
                };
                // Lying in the top face.
                let face = t([0.2, 0.2, 1.0], [0.8, 0.2, 1.0], [0.5, 0.9, 1.0]);
                assert!(sat(&face, &unit) && sat_exact(&face, &unit));
                // Just above it.
                let above = t([0.2, 0.2, 1.5], [0.8, 0.2, 1.5], [0.5, 0.9, 1.5]);
                assert!(!sat(&above, &unit) && !sat_exact(&above, &unit));
                // Touching a box edge with a vertex from outside the corner region.
                let edge = t([1.0, 1.0, 0.5], [2.0, 1.5, 0.5], [1.5, 2.0, 0.7]);
                assert!(sat(&edge, &unit) && sat_exact(&edge, &unit));
                // The triangle plane touches the corner (1,1,1) only: x + y + z = 3.
                let corner = t([3.0, 0.0, 0.0], [0.0, 3.0, 0.0], [0.0, 0.0, 3.0]);
                assert!(sat(&corner, &unit) && sat_exact(&corner, &unit));
                let e = Real::EPSILON as f64;
                let off = t(
                    [3.0 + 4.0 * e, 0.0, 0.0],
                    [0.0, 3.0 + 4.0 * e, 0.0],
                    [0.0, 0.0, 3.0 + 4.0 * e],
                );
                assert!(!sat_exact(&off, &unit));
                // In the plane z = 0.5 beyond the box edge x = y = 1: only an edge axis
                // separates; then touching that edge.
                let miss = t([1.6, 0.5, 0.5], [0.5, 1.6, 0.5], [1.6, 1.6, 0.5]);
                assert!(!sat_exact(&miss, &unit));
                assert!(!sat(&miss, &unit));
                let hit = t([1.5, 0.5, 0.5], [0.5, 1.5, 0.5], [1.5, 1.5, 0.5]);
                assert!(sat_exact(&hit, &unit) && sat(&hit, &unit));
                // Degenerate triangles: a segment through the box, a point on a face, off.
                let seg = t([-1.0, 0.5, 0.5], [2.0, 0.5, 0.5], [0.5, 0.5, 0.5]);
                assert!(sat(&seg, &unit) && sat_exact(&seg, &unit));
                let skew = t([1.6, 0.5, 0.5], [0.5, 1.6, 0.5], [1.6, 0.5, 0.5]);
                assert!(!sat(&skew, &unit) && !sat_exact(&skew, &unit));
                let pt = t([1.0, 0.3, 0.3], [1.0, 0.3, 0.3], [1.0, 0.3, 0.3]);
                assert!(sat(&pt, &unit) && sat_exact(&pt, &unit));
                // Flat boxes.
                let flat = Aabb {
                    min: Vec3::new(0.0, 0.0, 0.5),
                    max: Vec3::new(1.0, 1.0, 0.5),
                };
                let through = t([0.5, 0.5, 0.0], [0.6, 0.5, 1.0], [0.5, 0.6, 1.0]);
                assert!(sat(&through, &flat) && sat_exact(&through, &flat));
                let dot = Aabb {
                    min: Vec3::splat(0.25),
                    max: Vec3::splat(0.25),
                };
                let tri = t([0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.5]);
                // The point (0.25, 0.25, 0.125) is on it; (0.25, 0.25, 0.25) is not.
                assert!(!sat_exact(&tri, &dot));
                let dot2 = Aabb {
                    min: Vec3::new(0.25, 0.25, 0.125),
                    max: Vec3::new(0.25, 0.25, 0.125),
                };
                assert!(sat_exact(&tri, &dot2) && sat(&tri, &dot2));
                // Inverted (empty) box, non-finite input.
                let empty = Aabb {
                    min: Vec3::ONE,
                    max: Vec3::ZERO,
                };
                assert!(!sat(&face, &empty) && !sat_exact(&face, &empty));
                let nan = t(
                    [Real::NAN as f64, 0.0, 0.0],
                    [1.0, 0.0, 0.0],
                    [0.0, 1.0, 0.0],
                );
                assert!(!sat(&nan, &unit) && !sat_exact(&nan, &unit));
                let inf_box = Aabb {
                    min: Vec3::splat(-Real::INFINITY),
                    max: Vec3::ONE,
                };
                assert!(!sat(&face, &inf_box) && !sat_exact(&face, &inf_box));
                // Huge coordinates beyond the overflow limit go exact.
                let big = Real::MAX / 4.0;
                let hb = Aabb {
                    min: Vec3::splat(-big),
                    max: Vec3::splat(big),
                };
                let ht = t(
                    [0.0, 0.0, 0.0],
                    [big as f64, 0.0, 0.0],
                    [0.0, big as f64, 0.0],
                );
                assert!(sat(&ht, &hb) && sat_exact(&ht, &hb));
                let far = t(
                    [big as f64, big as f64, big as f64 * 1.5],
                    [big as f64, big as f64 * 1.5, big as f64 * 1.5],
                    [big as f64 * 1.5, big as f64, big as f64 * 1.5],
                );
                assert!(!sat(&far, &hb) && !sat_exact(&far, &hb));
            }
        }
    };
}

twin!(f32_twin, f32);
twin!(f64_twin, f64);

mod f64_extreme {
    use super::*;
    use isect::f64::geom::{Aabb, Triangle};
    use isect::f64::query::triangle_box::{sat, sat_exact};
    use isect::f64::Vec3;

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(300))]

        /// Magnitudes outside the fast predicates' range: exact through rationals.
        #[test]
        fn exact_out_of_range(c in constructed(), k in 0usize..3) {
            let s = [1e-300, 1e300, 1e-160][k];
            let sc = |x: V3| x.map(|y| y * s);
            let t = c.0.map(sc);
            let (lo, hi) = (sc(c.1), sc(c.2));
            let v = |a: V3| Vec3::new(a[0], a[1], a[2]);
            let tri = Triangle { v0: v(t[0]), v1: v(t[1]), v2: v(t[2]) };
            let b = Aabb { min: v(lo), max: v(hi) };
            let want = r::overlap(t, lo, hi);
            prop_assert_eq!(sat_exact(&tri, &b), want);
            if want {
                prop_assert!(sat(&tri, &b));
            }
        }
    }
}
