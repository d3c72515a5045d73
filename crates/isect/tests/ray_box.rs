//! Ray/box (RTR4 §22.7) against the exact rational reference, for both twins.
//!
//! * Exact methods (`slabs_exact`, `slabs_obb*`, `kdop*`, `convex_polyhedron*`) agree with the
//!   reference on every case; their `t` is never after the exact entry and within the
//!   documented `20u·K`.
//! * Conservative methods (`slabs*`, `slope*`) never miss a reference hit, agree on every grid
//!   and coarse case, and any extra hit on random cases meets the documented grown box; their
//!   `t` is never after the exact entry and within `11u·|t|`.
mod support;

use proptest::prelude::*;
use support::gen;
use support::q::*;
use support::ref_ray_box as rb;

#[derive(Clone, Debug)]
struct RayCase {
    o: [f64; 3],
    d: [f64; 3],
    t_min: f64,
    t_max: f64,
    /// 0 grid, 1 coarse, 2 random.
    regime: u8,
}

fn coord(regime: u8) -> BoxedStrategy<f64> {
    match regime {
        0 => gen::grid().boxed(),
        1 => gen::coarse().boxed(),
        _ => gen::random().boxed(),
    }
}

fn vec3(regime: u8) -> BoxedStrategy<[f64; 3]> {
    let c = coord(regime);
    [c.clone(), c.clone(), c].boxed()
}

fn extent(regime: u8) -> BoxedStrategy<f64> {
    match regime {
        0 => (0i32..=8).prop_map(|k| k as f64 / 4.0).boxed(),
        1 => (0i32..=4).prop_map(|k| k as f64 / 2.0).boxed(),
        _ => (0.0f64..3.0).prop_map(|x| x as f32 as f64).boxed(),
    }
}

/// A direction with frequent zero (and negative-zero) components, never all zero.
fn direction(regime: u8) -> BoxedStrategy<[f64; 3]> {
    (vec3(regime), [0u8..6, 0u8..6, 0u8..6])
        .prop_map(|(mut d, m)| {
            for i in 0..3 {
                match m[i] {
                    0 => d[i] = 0.0,
                    1 => d[i] = -0.0,
                    _ => {}
                }
            }
            d
        })
        .prop_filter("non-zero direction", |d| d.iter().any(|&x| x != 0.0))
        .boxed()
}

fn interval(regime: u8) -> BoxedStrategy<(f64, f64)> {
    let t = coord(regime);
    prop_oneof![
        4 => Just((0.0, f64::INFINITY)),
        1 => Just((f64::NEG_INFINITY, f64::INFINITY)),
        2 => t.clone().prop_map(|a| (a, f64::INFINITY)),
        1 => t.clone().prop_map(|b| (f64::NEG_INFINITY, b)),
        2 => t.clone().prop_map(|b| (0.0f64.min(b), 0.0f64.max(b))),
        3 => (t.clone(), t).prop_map(|(a, b)| (a.min(b), a.max(b))),
    ]
    .boxed()
}

fn ray_case(regime: u8) -> BoxedStrategy<RayCase> {
    (vec3(regime), direction(regime), interval(regime))
        .prop_map(move |(o, d, (t_min, t_max))| RayCase {
            o,
            d,
            t_min,
            t_max,
            regime,
        })
        .boxed()
}

/// A ray and an AABB (from two corners, so flat boxes are frequent on the grids).
fn aabb_case() -> impl Strategy<Value = (RayCase, [f64; 3], [f64; 3])> {
    (0u8..3).prop_flat_map(|k| {
        (ray_case(k), vec3(k), vec3(k)).prop_map(|(r, a, b)| {
            let mn = [a[0].min(b[0]), a[1].min(b[1]), a[2].min(b[2])];
            let mx = [a[0].max(b[0]), a[1].max(b[1]), a[2].max(b[2])];
            (r, mn, mx)
        })
    })
}

/// OBB axes: a signed permutation (exact) on the grids; a rotation rounded to f32 at random.
fn obb_axes(regime: u8) -> BoxedStrategy<[[f64; 3]; 3]> {
    let perm = (0usize..6, [any::<bool>(), any::<bool>(), any::<bool>()]).prop_map(|(p, s)| {
        let orders = [
            [0, 1, 2],
            [0, 2, 1],
            [1, 0, 2],
            [1, 2, 0],
            [2, 0, 1],
            [2, 1, 0],
        ];
        let mut axes = [[0.0; 3]; 3];
        for i in 0..3 {
            axes[i][orders[p][i]] = if s[i] { -1.0 } else { 1.0 };
        }
        axes
    });
    if regime < 2 {
        return perm.boxed();
    }
    let rot = [-3.2f64..3.2, -3.2f64..3.2, -3.2f64..3.2].prop_map(|[a, b, c]| {
        let m = glam::DMat3::from_euler(glam::EulerRot::XYZ, a, b, c);
        let r = |v: glam::DVec3| [v.x as f32 as f64, v.y as f32 as f64, v.z as f32 as f64];
        [r(m.x_axis), r(m.y_axis), r(m.z_axis)]
    });
    prop_oneof![1 => perm, 3 => rot].boxed()
}

fn obb_case() -> impl Strategy<Value = (RayCase, [f64; 3], [[f64; 3]; 3], [f64; 3])> {
    (0u8..3).prop_flat_map(|k| {
        (
            ray_case(k),
            vec3(k),
            obb_axes(k),
            [extent(k), extent(k), extent(k)],
        )
    })
}

/// Points for a k-DOP hull.
fn kdop_case() -> impl Strategy<Value = (RayCase, Vec<[f64; 3]>)> {
    (0u8..3).prop_flat_map(|k| (ray_case(k), prop::collection::vec(vec3(k), 1..6)))
}

/// A polyhedron containing a point `p`: planes `n·x + d ≤ 0` with `d = −n·p − e` (rounded to
/// f32), unnormalized normals from the regime.
fn poly_case() -> impl Strategy<Value = (RayCase, Vec<([f64; 3], f64)>)> {
    (0u8..3).prop_flat_map(|k| {
        let plane = (
            vec3(k).prop_filter("non-zero normal", |n| n.iter().any(|&x| x != 0.0)),
            extent(k),
        );
        (ray_case(k), vec3(k), prop::collection::vec(plane, 1..9)).prop_map(|(r, p, pl)| {
            let planes = pl
                .into_iter()
                .map(|(n, e)| {
                    let np = n[0] * p[0] + n[1] * p[1] + n[2] * p[2];
                    (n, (-np - e) as f32 as f64)
                })
                .collect();
            (r, planes)
        })
    })
}

/// `lo ≤ t ≤ hi` style checks of a reported entry against the exact one: `t ≤ t_e` and
/// `t_e − t ≤ bound` (`t_e = None` is −∞: then `t` must be −∞).
fn check_entry(what: &str, t: f64, te: &Option<Q>, bound: f64) -> Result<(), TestCaseError> {
    match te {
        None => prop_assert_eq!(t, f64::NEG_INFINITY, "{}: entry is -inf", what),
        Some(te) => {
            prop_assert!(t.is_finite(), "{what}: t={t} for finite entry");
            let tq = q(t);
            prop_assert!(
                &tq <= te,
                "{what}: t={t} after the exact entry {}",
                to_f64(te)
            );
            prop_assert!(
                to_f64(&(te - &tq)) <= bound,
                "{what}: t={t} entry {} bound {bound}",
                to_f64(te)
            );
        }
    }
    Ok(())
}

fn check_exit(what: &str, t: f64, te: &Option<Q>, bound: f64) -> Result<(), TestCaseError> {
    match te {
        None => prop_assert_eq!(t, f64::INFINITY, "{}: exit is +inf", what),
        Some(te) => {
            prop_assert!(t.is_finite(), "{what}: t={t} for finite exit");
            let tq = q(t);
            prop_assert!(
                &tq >= te,
                "{what}: t={t} before the exact exit {}",
                to_f64(te)
            );
            prop_assert!(
                to_f64(&(&tq - te)) <= bound,
                "{what}: t={t} exit {} bound {bound}",
                to_f64(te)
            );
        }
    }
    Ok(())
}

/// The documented `K` of the exact clip methods: over the constraints with `n·d ≠ 0`,
/// `(P_num + |t|·Σ|n_j d_j|)/|n·d|`. `cons` holds `(n, P_num)`.
fn k_of(cons: &[([f64; 3], f64)], d: [f64; 3], t: f64) -> f64 {
    let dq = q3(d);
    let mut k: f64 = 0.0;
    for (n, pnum) in cons {
        let den = to_f64(&dot(&q3(*n), &dq)).abs();
        if den == 0.0 {
            continue;
        }
        let pden: f64 = (0..3).map(|j| n[j].abs() * d[j].abs()).sum();
        k = k.max((pnum + t.abs() * pden) / den);
    }
    k
}

fn te_f64(t: &Option<Q>) -> f64 {
    t.as_ref().map_or(0.0, to_f64)
}

macro_rules! twin {
    ($name:ident, $real:ty) => {
        mod $name {
            use super::*;
            use isect::$name::geom::{Aabb, ConvexPolyhedron, Kdop, Obb, Plane, Ray, RayHit};
            use isect::$name::query::ray_box::*;
            use isect::$name::query::RayCast;
            use isect::$name::{Real, Vec3};

            const U: f64 = <$real>::EPSILON as f64 / 2.0;

            fn v(a: [f64; 3]) -> Vec3 {
                Vec3::new(a[0] as Real, a[1] as Real, a[2] as Real)
            }
            fn arr(a: Vec3) -> [f64; 3] {
                [a.x as f64, a.y as f64, a.z as f64]
            }
            fn ray_of(r: &RayCase) -> Ray {
                Ray::new_unchecked(v(r.o), v(r.d), r.t_min as Real, r.t_max as Real)
            }
            fn reference(r: &RayCase, hs: &[rb::Hs]) -> rb::Interval {
                rb::clip(r.o, r.d, r.t_min, r.t_max, hs)
            }
            fn tf(h: Option<RayHit>) -> Option<f64> {
                h.map(|h| h.t as f64)
            }

            /// The conservative contract: never miss; exact on the grids; extra hits meet
            /// `grown`; `t` within `rel·|t|` and never late.
            fn check_conservative(
                what: &str,
                r: &RayCase,
                exact: &rb::Interval,
                got: Option<(f64, Option<f64>)>,
                grown: impl FnOnce() -> rb::Interval,
                rel: f64,
            ) -> Result<(), TestCaseError> {
                if exact.is_some() {
                    prop_assert!(got.is_some(), "{what} missed a true hit: {r:?}");
                }
                if r.regime < 2 {
                    prop_assert_eq!(got.is_some(), exact.is_some(), "{} differs on grid: {:?}", what, r);
                }
                match (got, exact) {
                    (Some(_), None) => {
                        prop_assert!(grown().is_some(), "{what} hit beyond the documented margin: {r:?}");
                    }
                    (Some((t, hi)), Some((lo_e, hi_e))) => {
                        prop_assert!(t >= r.t_min && t <= r.t_max, "{what}: t={t} outside {r:?}");
                        let b = rel * te_f64(lo_e).abs() + f64::MIN_POSITIVE;
                        check_entry(what, t, lo_e, b)?;
                        if let Some(hi) = hi {
                            let b = rel * te_f64(hi_e).abs() + f64::MIN_POSITIVE;
                            check_exit(what, hi, hi_e, b)?;
                        }
                    }
                    _ => {}
                }
                Ok(())
            }

            /// The exact-decision contract with the `20u·K` bound on both ends.
            fn check_exact(
                what: &str,
                r: &RayCase,
                exact: &rb::Interval,
                got: Option<(f64, f64)>,
                cons: &[([f64; 3], f64)],
            ) -> Result<(), TestCaseError> {
                prop_assert_eq!(got.is_some(), exact.is_some(), "{} decision differs: {:?}", what, r);
                if let (Some((lo, hi)), Some((lo_e, hi_e))) = (got, exact) {
                    prop_assert!(lo >= r.t_min && hi <= r.t_max && lo <= hi, "{what}: [{lo}, {hi}] {r:?}");
                    let b = 20.0 * U * k_of(cons, r.d, te_f64(lo_e)) * (1.0 + 1e-9) + 1e-300;
                    check_entry(what, lo, lo_e, b)?;
                    let b = 20.0 * U * k_of(cons, r.d, te_f64(hi_e)) * (1.0 + 1e-9) + 1e-300;
                    check_exit(what, hi, hi_e, b)?;
                }
                Ok(())
            }

            fn aabb_of(mn: [f64; 3], mx: [f64; 3]) -> Aabb {
                Aabb { min: v(mn), max: v(mx) }
            }

            proptest! {
                #![proptest_config(ProptestConfig::with_cases(2500))]

                #[test]
                fn slabs_conservative((r, mn, mx) in aabb_case()) {
                    let (ray, b) = (ray_of(&r), aabb_of(mn, mx));
                    let exact = reference(&r, &rb::aabb(mn, mx));
                    let hit = tf(slabs(&ray, &b));
                    let iv = slabs_interval(&ray, &b);
                    prop_assert_eq!(hit, iv.map(|x| x.0 as f64));
                    prop_assert_eq!(b.ray_cast(&ray), slabs(&ray, &b));
                    let grow = q(11.0 * U);
                    check_conservative(
                        "slabs", &r, &exact,
                        iv.map(|(a, c)| (a as f64, Some(c as f64))),
                        || reference(&r, &rb::aabb_grown(mn, mx, r.o, r.d, &grow)),
                        11.0 * U,
                    )?;
                }

                #[test]
                fn slabs_exact_agrees((r, mn, mx) in aabb_case()) {
                    let (ray, b) = (ray_of(&r), aabb_of(mn, mx));
                    let exact = reference(&r, &rb::aabb(mn, mx));
                    prop_assert_eq!(slabs_exact(&ray, &b), exact.is_some(), "{:?} {:?} {:?}", r, mn, mx);
                }

                #[test]
                fn slope_conservative((r, mn, mx) in aabb_case()) {
                    let (ray, b) = (ray_of(&r), aabb_of(mn, mx));
                    let sr = SlopeRay::new(&ray);
                    let exact = reference(&r, &rb::aabb(mn, mx));
                    let hit = slope_hit(&sr, &b);
                    prop_assert_eq!(hit.is_some(), slope(&sr, &b));
                    let bmax = mn.iter().chain(mx.iter()).fold(0.0f64, |m, x| m.max(x.abs()));
                    let omax = r.o.iter().fold(0.0f64, |m, x| m.max(x.abs()));
                    let dmax = r.d.iter().fold(0.0f64, |m, x| m.max(x.abs()));
                    let tmax = [r.t_min, r.t_max].iter().filter(|t| t.is_finite()).fold(0.0f64, |m, x| m.max(x.abs()));
                    let delta = q(16.0 * U * (bmax + omax + tmax * dmax) * (1.0 + 1e-9) + 4.0 * f64::MIN_POSITIVE);
                    check_conservative(
                        "slope", &r, &exact,
                        tf(hit).map(|t| (t, None)),
                        || reference(&r, &rb::aabb_expanded(mn, mx, &delta)),
                        11.0 * U,
                    )?;
                    // Where both hit, slope_hit's t is the slabs t.
                    if let (Some(a), Some(c)) = (hit, slabs(&ray, &b)) {
                        prop_assert_eq!(a.t, c.t);
                    }
                }

                #[test]
                fn obb_exact((r, c, axes, half) in obb_case()) {
                    let ray = ray_of(&r);
                    let b = Obb { center: v(c), axes: [v(axes[0]), v(axes[1]), v(axes[2])], half: v(half) };
                    let exact = reference(&r, &rb::obb(c, axes, half));
                    let iv = slabs_obb_interval(&ray, &b).map(|(a, c)| (a as f64, c as f64));
                    prop_assert_eq!(tf(slabs_obb(&ray, &b)), iv.map(|x| x.0));
                    prop_assert_eq!(b.ray_cast(&ray), slabs_obb(&ray, &b));
                    let cons: Vec<([f64; 3], f64)> = (0..3)
                        .flat_map(|i| {
                            let pn: f64 = (0..3).map(|j| axes[i][j].abs() * (c[j] - r.o[j]).abs()).sum::<f64>() + half[i];
                            [(axes[i], pn), (axes[i], pn)]
                        })
                        .collect();
                    check_exact("slabs_obb", &r, &exact, iv, &cons)?;
                    // An axis-aligned OBB is the AABB: agrees with slabs_exact.
                    if axes == [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]] {
                        let a = Aabb { min: b.center - b.half, max: b.center + b.half };
                        if a.center() == b.center && a.half_extents() == b.half {
                            prop_assert_eq!(slabs_exact(&ray, &a), iv.is_some());
                        }
                    }
                }

                #[test]
                fn kdop_exact((r, pts) in kdop_case()) {
                    let ray = ray_of(&r);
                    let pts: Vec<Vec3> = pts.iter().map(|p| v(*p)).collect();
                    fn one<const N: usize>(what: &str, r: &RayCase, ray: &Ray, pts: &[Vec3]) -> Result<(), TestCaseError> {
                        let k = Kdop::<N>::from_points(pts).unwrap();
                        let normals: Vec<[f64; 3]> = (0..N).map(|i| arr(Kdop::<N>::normal(i))).collect();
                        let mn: Vec<f64> = k.min.iter().map(|&x| x as f64).collect();
                        let mx: Vec<f64> = k.max.iter().map(|&x| x as f64).collect();
                        let exact = reference(r, &rb::kdop(&normals, &mn, &mx));
                        let iv = kdop_interval(ray, &k).map(|(a, c)| (a as f64, c as f64));
                        prop_assert_eq!(tf(kdop(ray, &k)), iv.map(|x| x.0));
                        prop_assert_eq!(k.ray_cast(ray), kdop(ray, &k));
                        let pn = |n: &[f64; 3]| (0..3).map(|j| n[j].abs() * r.o[j].abs()).sum::<f64>();
                        let cons: Vec<([f64; 3], f64)> = (0..N)
                            .flat_map(|i| {
                                let n = normals[i];
                                [(n, pn(&n) + mx[i].abs()), (n, pn(&n) + mn[i].abs())]
                            })
                            .collect();
                        check_exact(what, r, &exact, iv, &cons)
                    }
                    one::<3>("kdop6", &r, &ray, &pts)?;
                    one::<7>("kdop14", &r, &ray, &pts)?;
                    one::<9>("kdop18", &r, &ray, &pts)?;
                    one::<13>("kdop26", &r, &ray, &pts)?;
                    // The 6-DOP is the AABB.
                    let k = Kdop::<3>::from_points(&pts).unwrap();
                    let a = Aabb { min: Vec3::new(k.min[0], k.min[1], k.min[2]), max: Vec3::new(k.max[0], k.max[1], k.max[2]) };
                    prop_assert_eq!(kdop(&ray, &k).is_some(), slabs_exact(&ray, &a));
                }

                #[test]
                fn polyhedron_exact((r, planes) in poly_case()) {
                    let ray = ray_of(&r);
                    let p = ConvexPolyhedron {
                        planes: planes.iter().map(|(n, d)| Plane { normal: v(*n), d: *d as Real }).collect(),
                        vertices: vec![],
                        edges: vec![],
                    };
                    let exact = reference(&r, &rb::poly(&planes));
                    let iv = convex_polyhedron_interval(&ray, &p).map(|(a, c)| (a as f64, c as f64));
                    prop_assert_eq!(tf(convex_polyhedron(&ray, &p)), iv.map(|x| x.0));
                    prop_assert_eq!(p.ray_cast(&ray), convex_polyhedron(&ray, &p));
                    let cons: Vec<([f64; 3], f64)> = planes
                        .iter()
                        .map(|(n, d)| (*n, (0..3).map(|j| n[j].abs() * r.o[j].abs()).sum::<f64>() + d.abs()))
                        .collect();
                    check_exact("convex_polyhedron", &r, &exact, iv, &cons)?;
                }

                /// The polyhedron and OBB built from an AABB (through rounded centre and
                /// half-extents) against the reference of their own fields.
                #[test]
                fn polyhedron_and_obb_of_aabb((r, mn, mx) in aabb_case()) {
                    let (ray, b) = (ray_of(&r), aabb_of(mn, mx));
                    let p = ConvexPolyhedron::from_aabb(&b);
                    let planes: Vec<([f64; 3], f64)> = p.planes.iter().map(|pl| (arr(pl.normal), pl.d as f64)).collect();
                    let exact = reference(&r, &rb::poly(&planes));
                    prop_assert_eq!(convex_polyhedron(&ray, &p).is_some(), exact.is_some(), "{:?}", r);
                    let o = Obb::from_aabb(&b);
                    let ax = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
                    let exact = reference(&r, &rb::obb(arr(o.center), ax, arr(o.half)));
                    prop_assert_eq!(slabs_obb(&ray, &o).is_some(), exact.is_some());
                }

                /// `slabs` is bit-for-bit the prescribed rule (shared with the batch kernels),
                /// written here literally, one axis at a time.
                #[test]
                fn slabs_is_the_prescribed_rule((r, mn, mx) in aabb_case(), nan_at in 0usize..40) {
                    let (ray, mut b) = (ray_of(&r), aabb_of(mn, mx));
                    // Sometimes a NaN in a box field, sometimes an inverted axis (min > max,
                    // through the fields: the rule uses the slab between the two values).
                    match nan_at {
                        0 => b.min.x = Real::NAN,
                        1 => b.max.y = Real::NAN,
                        2 => b.min.z = Real::NAN,
                        3..=5 => {
                            let k = nan_at - 3;
                            let (lo, hi) = (b.min[k], b.max[k]);
                            b.min[k] = hi;
                            b.max[k] = lo;
                        }
                        _ => {}
                    }
                    let g = 2.0 * (3.0 * (Real::EPSILON / 2.0) / (1.0 - 3.0 * (Real::EPSILON / 2.0)));
                    prop_assert_eq!(g, SLAB_WIDENING);
                    let want = slab_rule(&ray, &b);
                    prop_assert_eq!(slabs(&ray, &b).map(|h| h.t.to_bits()), want.map(|w| w.0.to_bits()), "{:?} {:?}", r, b);
                    prop_assert_eq!(
                        slabs_interval(&ray, &b).map(|(a, c)| (a.to_bits(), c.to_bits())),
                        want.map(|(a, c)| (a.to_bits(), c.to_bits()))
                    );
                }
            }

            /// The slab rule of `slabs` written literally, one axis at a time: `(t_near, t_far)`
            /// on a hit. Each `max`/`min` keeps the earlier value on a tie (so the bits of a
            /// signed zero are the rule's).
            fn slab_rule(ray: &Ray, b: &Aabb) -> Option<(Real, Real)> {
                let (mut tnear, mut tfar) = (ray.t_min, ray.t_max);
                let mut miss = false;
                let o = [ray.origin.x, ray.origin.y, ray.origin.z];
                let inv = [ray.inv_dir().x, ray.inv_dir().y, ray.inv_dir().z];
                let bmin = [b.min.x, b.min.y, b.min.z];
                let bmax = [b.max.x, b.max.y, b.max.z];
                for i in 0..3 {
                    if ray.parallel()[i] {
                        let (lo, hi) = (bmin[i].min(bmax[i]), bmin[i].max(bmax[i]));
                        if o[i] < lo || o[i] > hi || o[i].is_nan() || bmin[i].is_nan() || bmax[i].is_nan() {
                            miss = true;
                        }
                    } else {
                        let a = (bmin[i] - o[i]) * inv[i];
                        let c = (bmax[i] - o[i]) * inv[i];
                        if a.is_nan() || c.is_nan() {
                            miss = true;
                            continue;
                        }
                        let (lo, hi) = if a < c { (a, c) } else { (c, a) };
                        let lo = lo - lo.abs() * SLAB_WIDENING;
                        let hi = hi + hi.abs() * SLAB_WIDENING;
                        if lo.is_nan() || hi.is_nan() {
                            miss = true;
                            continue;
                        }
                        if lo > tnear {
                            tnear = lo;
                        }
                        if hi < tfar {
                            tfar = hi;
                        }
                    }
                }
                let hit = !miss && !ray.t_min.is_nan() && !ray.t_max.is_nan() && tnear <= tfar;
                hit.then_some((tnear, tfar))
            }

            /// The rule on special values in every field, axis by axis: zero, signed zero,
            /// subnormal and huge direction components (a reciprocal that overflows makes the
            /// axis parallel), origins on, inside and outside each slab, infinite and NaN box
            /// bounds, inverted boxes, and intervals with infinite or signed-zero ends. Bit for
            /// bit, `t_near` and `t_far` included.
            #[test]
            fn slabs_rule_on_special_values() {
                let tiny = Real::MIN_POSITIVE / 4.0;
                let dirs = [0.0, -0.0, 1.0, -1.0, 0.5, -3.0, tiny, -tiny, 1e30, Real::NAN];
                let coords = [-1.0, 0.0, -0.0, 0.5, 1.0, 2.0, Real::INFINITY, Real::NEG_INFINITY, Real::NAN, 1e30];
                let origins = [-1.0, 0.0, -0.0, 0.5, 1.0, 2.0, 1e30, -1e30];
                let ts = [(0.0, Real::INFINITY), (-0.0, Real::INFINITY), (0.0, 0.0), (0.25, 0.75),
                          (Real::NEG_INFINITY, Real::INFINITY), (-2.0, -0.0), (0.0, Real::NAN)];
                let mut stream = gen::Pick(0x2545_f491_4f6c_dd1du64);
                let mut pick = |n: usize| stream.index(n);
                let mut hits = 0;
                let mut parallel = 0;
                for _ in 0..200_000 {
                    let mut d = [0.0; 3];
                    let mut o = [0.0; 3];
                    let mut mn = [0.0; 3];
                    let mut mx = [0.0; 3];
                    for k in 0..3 {
                        d[k] = dirs[pick(dirs.len())];
                        o[k] = origins[pick(origins.len())];
                        mn[k] = coords[pick(coords.len())];
                        mx[k] = coords[pick(coords.len())];
                    }
                    let (t0, t1) = ts[pick(ts.len())];
                    let ray = Ray::new_unchecked(
                        Vec3::new(o[0], o[1], o[2]),
                        Vec3::new(d[0], d[1], d[2]),
                        t0,
                        t1,
                    );
                    let b = Aabb { min: Vec3::new(mn[0], mn[1], mn[2]), max: Vec3::new(mx[0], mx[1], mx[2]) };
                    let want = slab_rule(&ray, &b);
                    hits += want.is_some() as usize;
                    parallel += ray.any_parallel() as usize;
                    assert_eq!(
                        slabs_interval(&ray, &b).map(|(a, c)| (a.to_bits(), c.to_bits())),
                        want.map(|(a, c)| (a.to_bits(), c.to_bits())),
                        "{ray:?} {b:?}"
                    );
                    assert_eq!(slabs(&ray, &b).map(|h| h.t.to_bits()), want.map(|w| w.0.to_bits()));
                }
                // The sweep reaches both answers and the parallel cases.
                assert!(hits > 2_000 && parallel > 50_000, "{hits} hits, {parallel} parallel");
            }

            proptest! {
                #![proptest_config(ProptestConfig::with_cases(2500))]

                /// Exact scaling by powers of two changes nothing but t.
                #[test]
                fn scale_invariance((r, mn, mx) in aabb_case(), k in -60i32..60, m in -30i32..30) {
                    let (sk, sm) = (2f64.powi(k), 2f64.powi(m));
                    let sc = |a: [f64; 3], s: f64| [a[0] * s, a[1] * s, a[2] * s];
                    let ts = sk / sm;
                    let r2 = RayCase { o: sc(r.o, sk), d: sc(r.d, sm), t_min: r.t_min * ts, t_max: r.t_max * ts, regime: r.regime };
                    let (mn2, mx2) = (sc(mn, sk), sc(mx, sk));
                    let (ray, b) = (ray_of(&r2), aabb_of(mn2, mx2));
                    let exact = reference(&r2, &rb::aabb(mn2, mx2));
                    prop_assert_eq!(slabs_exact(&ray, &b), exact.is_some());
                    prop_assert_eq!(slabs_obb(&ray, &Obb::from_aabb(&b)).is_some(), exact.is_some());
                    if exact.is_some() {
                        prop_assert!(slabs(&ray, &b).is_some());
                        prop_assert!(slope(&SlopeRay::new(&ray), &b));
                    }
                }
            }

            // ------------------------------------------------------------------------------
            // Hand cases.

            const INF: f64 = f64::INFINITY;

            fn ray(o: [f64; 3], d: [f64; 3], t_min: f64, t_max: f64) -> Ray {
                Ray::new_unchecked(v(o), v(d), t_min as Real, t_max as Real)
            }

            /// Every AABB method on one case; asserts the exact ones agree, the conservative
            /// ones do not miss, and returns (exact decision, slabs t).
            fn all(r: &Ray, b: &Aabb) -> (bool, Option<Real>) {
                let e = slabs_exact(r, b);
                let s = slabs(r, b).map(|h| h.t);
                let sr = SlopeRay::new(r);
                let ob = Obb::from_aabb(b);
                let o = slabs_obb(r, &ob).map(|h| h.t);
                // from_aabb rounds centre and half-extents: compare with the OBB's own reference.
                let ax = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
                let oe = rb::clip(arr(r.origin), arr(r.dir()), r.t_min as f64, r.t_max as f64, &rb::obb(arr(ob.center), ax, arr(ob.half)));
                // The box's six planes, exactly (from_aabb goes through a rounded OBB).
                let pl = |n: Vec3, d: Real| Plane { normal: n, d };
                let poly = ConvexPolyhedron {
                    planes: vec![
                        pl(Vec3::X, -b.max.x), pl(-Vec3::X, b.min.x),
                        pl(Vec3::Y, -b.max.y), pl(-Vec3::Y, b.min.y),
                        pl(Vec3::Z, -b.max.z), pl(-Vec3::Z, b.min.z),
                    ],
                    vertices: vec![],
                    edges: vec![],
                };
                let p = convex_polyhedron(r, &poly).map(|h| h.t);
                let k = Kdop::<3> { min: [b.min.x, b.min.y, b.min.z], max: [b.max.x, b.max.y, b.max.z] };
                let kd = kdop(r, &k).map(|h| h.t);
                assert_eq!(o.is_some(), oe.is_some(), "obb vs exact {r:?} {b:?}");
                assert_eq!(p.is_some(), e, "polyhedron vs exact {r:?} {b:?}");
                assert_eq!(kd.is_some(), e, "kdop vs exact {r:?} {b:?}");
                if e {
                    assert!(s.is_some(), "slabs missed {r:?} {b:?}");
                    assert!(slope(&sr, b), "slope missed {r:?} {b:?}");
                }
                (e, s)
            }
            fn unit() -> Aabb {
                Aabb { min: Vec3::ZERO, max: Vec3::ONE }
            }

            #[test]
            fn grazing_faces_edges_corners() {
                let b = unit();
                // Along a face, along an edge, through a corner, in a slab plane.
                for (o, d) in [
                    ([-1.0, 0.0, 0.5], [1.0, 0.0, 0.0]),
                    ([-1.0, 0.0, 0.0], [1.0, 0.0, 0.0]),
                    ([-1.0, -1.0, 0.0], [1.0, 1.0, 0.0]),
                    ([-1.0, -1.0, -1.0], [1.0, 1.0, 1.0]),
                    ([-1.0, 1.0, 0.5], [1.0, 0.0, 0.0]),
                    ([0.5, 2.0, 1.0], [0.0, -1.0, 0.0]),
                    ([2.0, -1.0, 0.5], [-1.0, 1.0, 0.0]),
                ] {
                    let (e, t) = all(&ray(o, d, 0.0, INF), &b);
                    assert!(e, "{o:?} {d:?}");
                    assert!(t.unwrap() > 0.0);
                }
                // Just outside a face, and passing a corner diagonally outside.
                let off = 1.0 + 4.0 * <$real>::EPSILON as f64;
                assert!(!all(&ray([-1.0, off, 0.5], [1.0, 0.0, 0.0], 0.0, INF), &b).0);
                assert!(!all(&ray([-1.0, 0.0, 0.0], [1.0, -1.0, 0.0], 0.0, INF), &b).0);
                assert!(!all(&ray([-1.0, 0.5, 0.0], [1.0, -1.0, 0.0], 0.0, INF), &b).0);
                // The corner (1,1,*) touched by the line x + y = 2.
                assert!(all(&ray([2.0, 0.0, 0.5], [-1.0, 1.0, 0.0], 0.0, INF), &b).0);
                let miss = ray([2.0 + 4.0 * <$real>::EPSILON as f64, 0.0, 0.5], [-1.0, 1.0, 0.0], 0.0, INF);
                assert!(!slabs_exact(&miss, &b));
            }

            #[test]
            fn origin_on_boundary_and_inside() {
                let b = unit();
                assert_eq!(all(&ray([0.0, 0.5, 0.5], [-1.0, 0.0, 0.0], 0.0, INF), &b), (true, Some(0.0)));
                assert_eq!(all(&ray([1.0, 1.0, 1.0], [1.0, 1.0, 1.0], 0.0, INF), &b), (true, Some(0.0)));
                assert_eq!(all(&ray([0.5, 0.5, 0.5], [1.0, 2.0, 3.0], 0.0, INF), &b), (true, Some(0.0)));
                let (lo, hi) = slabs_interval(&ray([0.5, 0.5, 0.5], [1.0, 0.0, 0.0], 0.0, INF), &b).unwrap();
                assert_eq!(lo, 0.0);
                assert!((0.5..0.5 + 1e-5).contains(&hi));
                let (lo, hi) = slabs_obb_interval(&ray([0.5, 0.5, 0.5], [1.0, 0.0, 0.0], 0.0, INF), &Obb::from_aabb(&b)).unwrap();
                assert_eq!(lo, 0.0);
                assert!((0.5..0.5 + 1e-5).contains(&hi));
                // t_min inside the box: hit at t_min.
                assert_eq!(all(&ray([-2.0, 0.5, 0.5], [1.0, 0.0, 0.0], 2.5, INF), &b), (true, Some(2.5)));
            }

            #[test]
            fn zero_and_negative_zero_components() {
                let b = unit();
                for d in [[1.0, 0.0, -0.0], [-0.0, -1.0, 0.0], [0.0, -0.0, 2.0]] {
                    assert!(all(&ray([0.5, 0.5, 0.5], d, 0.0, INF), &b).0, "{d:?}");
                }
                assert!(!all(&ray([-1.0, 1.5, 0.5], [1.0, -0.0, 0.0], 0.0, INF), &b).0);
                assert!(all(&ray([-1.0, 1.0, 0.5], [1.0, -0.0, 0.0], 0.0, INF), &b).0);
                assert!(all(&ray([-1.0, 0.0, 0.5], [1.0, -0.0, 0.0], 0.0, INF), &b).0);
                // Zero direction: the point o.
                assert_eq!(all(&ray([0.5, 0.5, 0.5], [0.0; 3], 0.25, 2.0), &b), (true, Some(0.25)));
                assert!(!all(&ray([1.5, 0.5, 0.5], [0.0; 3], 0.0, INF), &b).0);
                assert!(all(&ray([1.0, 0.5, 0.5], [-0.0, 0.0, 0.0], 0.0, INF), &b).0);
            }

            #[test]
            fn interval_ends_on_the_surface() {
                let b = unit();
                // t_max ends exactly on the entry face.
                let r = ray([-2.0, 0.5, 0.5], [1.0, 0.0, 0.0], 0.0, 2.0);
                assert_eq!(all(&r, &b).0, true);
                assert_eq!(slabs_obb(&r, &Obb::from_aabb(&b)).map(|h| h.t), Some(2.0));
                let below = 2.0 - 4.0 * <$real>::EPSILON as f64;
                let r = ray([-2.0, 0.5, 0.5], [1.0, 0.0, 0.0], 0.0, below);
                assert!(!all(&r, &b).0);
                // The conservative rule may report this near miss (documented).
                let _ = slabs(&r, &b);
                // t_min starts exactly on the exit face (x = 1 at t = 3).
                let r = ray([-2.0, 0.5, 0.5], [1.0, 0.0, 0.0], 3.0, INF);
                assert_eq!(all(&r, &b), (true, Some(3.0)));
                let after = 3.0 + 8.0 * <$real>::EPSILON as f64;
                assert!(!all(&ray([-2.0, 0.5, 0.5], [1.0, 0.0, 0.0], after, INF), &b).0);
                // A line from beyond the box.
                let (e, t) = all(&ray([3.0, 0.5, 0.5], [1.0, 0.0, 0.0], f64::NEG_INFINITY, INF), &b);
                assert!(e);
                let t = t.unwrap() as f64;
                assert!(t <= -3.0 && t > -3.0 - 1e-5, "{t}");
            }

            #[test]
            fn huge_and_tiny_coordinates() {
                for s in [1e20, 1e-20, 1e30, 1e-30] {
                    let b = Aabb { min: v([s, s, s]), max: v([2.0 * s, 2.0 * s, 2.0 * s]) };
                    let (e, t) = all(&ray([0.0; 3], [1.0, 1.0, 1.0], 0.0, INF), &b);
                    assert!(e);
                    assert!((t.unwrap() as f64 / s - 1.0).abs() < 1e-5);
                    let (e, t) = all(&ray([0.0; 3], [s, s, s], 0.0, INF), &b);
                    assert!(e);
                    assert!((t.unwrap() as f64 - 1.0).abs() < 1e-5);
                    // Grazing the edge at scale.
                    assert!(all(&ray([0.0, s, 0.0], [1.0, 0.0, 0.0], 0.0, INF), &b).0 == false);
                    assert!(all(&ray([0.0, s, s], [1.0, 0.0, 0.0], 0.0, INF), &b).0);
                    let off = s * (1.0 - 4.0 * <$real>::EPSILON as f64);
                    assert!(!slabs_exact(&ray([0.0, off, s], [1.0, 0.0, 0.0], 0.0, INF), &b));
                }
            }

            #[test]
            fn nan_fields_miss_without_panic() {
                let b = unit();
                let nan = f64::NAN;
                let r = ray([-1.0, 0.5, 0.5], [1.0, 0.0, 0.0], 0.0, INF);
                for (i, bad) in [
                    Aabb { min: v([nan, 0.0, 0.0]), max: Vec3::ONE },
                    Aabb { min: Vec3::ZERO, max: v([1.0, nan, 1.0]) },
                    Aabb { min: v([0.0, 0.0, nan]), max: Vec3::ONE },
                    Aabb { min: Vec3::ZERO, max: v([nan, 1.0, 1.0]) },
                ]
                .iter()
                .enumerate()
                {
                    assert_eq!(slabs(&r, bad), None, "{i}");
                    assert_eq!(slabs_interval(&r, bad), None);
                    assert!(!slabs_exact(&r, bad));
                    assert!(!slope(&SlopeRay::new(&r), bad));
                    assert_eq!(slabs_obb(&r, &Obb::from_aabb(bad)), None);
                    let k = Kdop::<3> { min: [bad.min.x, bad.min.y, bad.min.z], max: [bad.max.x, bad.max.y, bad.max.z] };
                    assert_eq!(kdop(&r, &k), None);
                }
                for r in [
                    ray([nan, 0.5, 0.5], [1.0, 0.0, 0.0], 0.0, INF),
                    ray([-1.0, 0.5, 0.5], [1.0, 0.0, 0.0], nan, INF),
                    ray([-1.0, 0.5, 0.5], [1.0, 0.0, 0.0], 0.0, nan),
                    ray([-1.0, 0.5, 0.5], [1.0, 0.0, 0.0], 2.0, 1.0),
                    ray([-1.0, 0.5, 0.5], [1.0, 0.0, 0.0], INF, INF),
                ] {
                    assert!(!slabs_exact(&r, &b), "{r:?}");
                    assert!(!slope(&SlopeRay::new(&r), &b), "{r:?}");
                    assert_eq!(slabs_obb(&r, &Obb::from_aabb(&b)), None);
                    assert_eq!(convex_polyhedron(&r, &ConvexPolyhedron::from_aabb(&b)), None);
                    assert_eq!(slabs(&r, &b), None, "{r:?}");
                }
                // A NaN direction: exact methods miss; the slab rule treats the axis as parallel.
                let r = ray([-1.0, 0.5, 0.5], [nan, 0.0, 0.0], 0.0, INF);
                assert!(!slabs_exact(&r, &b));
                assert_eq!(slabs_obb(&r, &Obb::from_aabb(&b)), None);
                assert!(!slope(&SlopeRay::new(&r), &b));
                let _ = slabs(&r, &b);
                // NaN in polyhedron planes and OBB axes.
                let mut p = ConvexPolyhedron::from_aabb(&b);
                p.planes[3].d = nan as Real;
                assert_eq!(convex_polyhedron(&ray([0.5; 3], [1.0, 0.0, 0.0], 0.0, INF), &p), None);
                let mut o = Obb::from_aabb(&b);
                o.axes[1] = v([nan, 1.0, 0.0]);
                assert_eq!(slabs_obb(&ray([0.5; 3], [1.0, 0.0, 0.0], 0.0, INF), &o), None);
            }

            #[test]
            fn obb_kdop_polyhedron_cases() {
                // A 45°-rotated OBB (axes rounded to the twin): exact vs the reference.
                let s = (0.5f64).sqrt() as Real as f64;
                let axes = [[s, s, 0.0], [-s, s, 0.0], [0.0, 0.0, 1.0]];
                let b = Obb { center: Vec3::ZERO, axes: [v(axes[0]), v(axes[1]), v(axes[2])], half: v([1.0, 1.0, 1.0]) };
                for (o, d) in [([-3.0, 0.0, 0.0], [1.0, 0.0, 0.0]), ([-3.0, 1.0, 0.0], [1.0, 0.0, 0.0]), ([0.0, -3.0, 1.0], [0.0, 1.0, 0.0]), ([-3.0, -3.0, 0.0], [1.0, 1.0, 0.0])] {
                    let r = ray(o, d, 0.0, INF);
                    let exact = rb::clip(o, d, 0.0, INF, &rb::obb([0.0; 3], axes, [1.0; 3]));
                    assert_eq!(slabs_obb(&r, &b).is_some(), exact.is_some(), "{o:?} {d:?}");
                }
                // Kdop14 of the unit cube: a ray along an edge, and one cutting a corner that the
                // AABB has but the 14-DOP does not.
                let cube: Vec<Vec3> = (0..8).map(|k| v([(k & 1) as f64, ((k >> 1) & 1) as f64, ((k >> 2) & 1) as f64])).collect();
                let k14 = Kdop::<7>::from_points(&cube).unwrap();
                assert!(kdop(&ray([-1.0, 0.0, 0.0], [1.0, 0.0, 0.0], 0.0, INF), &k14).is_some());
                let tri = [v([0.0; 3]), v([1.0, 0.0, 0.0]), v([0.0, 1.0, 0.0]), v([0.0, 0.0, 1.0])];
                let k14 = Kdop::<7>::from_points(&tri).unwrap();
                let r = ray([0.9, 0.9, -1.0], [0.0, 0.0, 1.0], 0.0, INF);
                assert!(kdop(&r, &k14).is_none());
                assert!(slabs_exact(&r, &Aabb::from_points(&tri).unwrap()));
                // The face x + y + z = 1 touched exactly.
                let r = ray([0.5, 0.5, -1.0], [0.0, 0.0, 1.0], 0.0, INF);
                assert_eq!(kdop(&r, &k14).map(|h| h.t), Some(1.0));
                // Empty polyhedron plane list: whole space.
                let all_space = ConvexPolyhedron { planes: vec![], vertices: vec![], edges: vec![] };
                assert_eq!(convex_polyhedron(&ray([5.0; 3], [1.0, 0.0, 0.0], -1.0, 1.0), &all_space).map(|h| h.t), Some(-1.0));
                // Nearly parallel plane (grazing angle): decided exactly, t from the exact path.
                let tilt = <$real>::EPSILON as f64;
                let p = ConvexPolyhedron { planes: vec![Plane { normal: v([tilt, 1.0, 0.0]), d: 0.0 }], vertices: vec![], edges: vec![] };
                let r = ray([-1.0, 1.0, 0.0], [1.0, 0.0, 0.0], 0.0, INF);
                let exact = rb::clip([-1.0, 1.0, 0.0], [1.0, 0.0, 0.0], 0.0, INF, &rb::poly(&[([tilt, 1.0, 0.0], 0.0)]));
                assert_eq!(convex_polyhedron(&r, &p).is_some(), exact.is_some());
            }
        }
    };
}

twin!(f32, f32);
twin!(f64, f64);
