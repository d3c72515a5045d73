//! The general separating axis test, both twins, against the rational reference
//! `support::ref_sat`; temporal coherence (`overlap_cached` ≡ `overlap`).
mod support;

use proptest::prelude::*;
use support::gen;
use support::ref_sat as rs;

/// A shape description in plain floats (exactly representable in f32), built into either twin.
#[derive(Clone, Debug)]
enum Desc {
    Aabb([f64; 3], [f64; 3]),
    /// centre, rotation selector, half extents
    Obb([f64; 3], (u8, [f64; 3], f64), [f64; 3]),
    Tri([[f64; 3]; 3]),
    /// an OBB as a polyhedron; `true` drops its edge list (all vertex pairs are used)
    PolyObb([f64; 3], (u8, [f64; 3], f64), [f64; 3], bool),
    /// a small pyramid frustum: apex, slopes, near, far
    Frustum([f64; 3], f64, f64),
}

fn rot() -> impl Strategy<Value = (u8, [f64; 3], f64)> {
    (0u8..64, gen::direction(), -3.0f64..3.0)
}

fn half() -> impl Strategy<Value = [f64; 3]> {
    [gen::extent(), gen::extent(), gen::extent()]
}

fn desc() -> impl Strategy<Value = Desc> {
    prop_oneof![
        3 => (gen::vec3(), half()).prop_map(|(c, h)| Desc::Aabb(c, h)),
        3 => (gen::vec3(), rot(), half()).prop_map(|(c, r, h)| Desc::Obb(c, r, h)),
        3 => prop_oneof![
            [gen::vec3_grid(), gen::vec3_grid(), gen::vec3_grid()],
            [gen::vec3_coarse(), gen::vec3_coarse(), gen::vec3_coarse()],
            [gen::vec3_random(), gen::vec3_random(), gen::vec3_random()],
        ]
        .prop_map(Desc::Tri),
        1 => (gen::vec3(), rot(), half(), any::<bool>()).prop_map(|(c, r, h, e)| Desc::PolyObb(c, r, h, e)),
        1 => (gen::vec3_coarse(), 0.25f64..1.0, 0.25f64..1.0)
            .prop_map(|(o, s, t)| Desc::Frustum(o, s as f32 as f64, t as f32 as f64)),
    ]
}

/// Shapes whose every float operation in the test is exact (grid coordinates, signed
/// permutation axes), so the float test must meet the exact answer.
fn grid_desc() -> impl Strategy<Value = Desc> {
    let gh = [0i32..=6, 0i32..=6, 0i32..=6].prop_map(|k| k.map(|x| x as f64 / 4.0));
    let grot = (0u8..48, Just([0.0, 0.0, 1.0]), Just(0.0));
    prop_oneof![
        (gen::vec3_grid(), gh.clone()).prop_map(|(c, h)| Desc::Aabb(c, h)),
        (gen::vec3_coarse(), grot.clone(), gh.clone()).prop_map(|(c, r, h)| Desc::Obb(c, r, h)),
        [gen::vec3_coarse(), gen::vec3_coarse(), gen::vec3_coarse()].prop_map(Desc::Tri),
        [gen::vec3_grid(), gen::vec3_grid(), gen::vec3_grid()].prop_map(Desc::Tri),
        (gen::vec3_coarse(), grot, gh, any::<bool>())
            .prop_map(|(c, r, h, e)| Desc::PolyObb(c, r, h, e)),
    ]
}

/// Two grid triangles (or a triangle and a box) for the brute-force check of the reference.
fn small_desc() -> impl Strategy<Value = Desc> {
    prop_oneof![
        [gen::vec3_coarse(), gen::vec3_coarse(), gen::vec3_coarse()].prop_map(Desc::Tri),
        (
            gen::vec3_coarse(),
            [0i32..=2, 0i32..=2, 0i32..=2].prop_map(|k| k.map(|x| x as f64 / 2.0))
        )
            .prop_map(|(c, h)| Desc::Aabb(c, h)),
    ]
}

macro_rules! sat_suite {
    ($t:ident, $mv:ty, $quat:ty, $mat3:ty) => {
        mod $t {
            use super::*;
            use isect::$t::geom::*;
            use isect::$t::query::sat::*;
            use isect::$t::{Real, Vec3};

            const EPS: f64 = Real::EPSILON as f64;

            fn v(a: [f64; 3]) -> Vec3 {
                Vec3::new(a[0] as Real, a[1] as Real, a[2] as Real)
            }
            fn f3(v: Vec3) -> [f64; 3] {
                [v.x as f64, v.y as f64, v.z as f64]
            }

            fn rotation(r: (u8, [f64; 3], f64)) -> [Vec3; 3] {
                let (i, axis, angle) = r;
                if i < 48 {
                    let perm = [[0, 1, 2], [0, 2, 1], [1, 0, 2], [1, 2, 0], [2, 0, 1], [2, 1, 0]]
                        [(i % 6) as usize];
                    let signs = i / 6;
                    core::array::from_fn(|k| {
                        let mut a = [0.0; 3];
                        a[perm[k]] = if signs & (1 << k) != 0 { -1.0 } else { 1.0 };
                        v(a)
                    })
                } else {
                    let ax = <$mv>::new(axis[0] as Real, axis[1] as Real, axis[2] as Real)
                        .normalize();
                    let m = <$mat3>::from_quat(<$quat>::from_axis_angle(ax, angle as Real));
                    [
                        Vec3::from(m.x_axis),
                        Vec3::from(m.y_axis),
                        Vec3::from(m.z_axis),
                    ]
                }
            }

            fn obb(c: [f64; 3], r: (u8, [f64; 3], f64), h: [f64; 3]) -> Obb {
                Obb {
                    center: v(c),
                    axes: rotation(r),
                    half: v(h),
                }
            }

            fn pyramid(o: Vec3, s: Real, t: Real) -> Frustum {
                let (z0, z1) = (0.5 as Real, 2.0 as Real);
                let n = [
                    Vec3::new(-1.0, 0.0, -s),
                    Vec3::new(1.0, 0.0, -s),
                    Vec3::new(0.0, -1.0, -t),
                    Vec3::new(0.0, 1.0, -t),
                    Vec3::new(0.0, 0.0, -1.0),
                    Vec3::new(0.0, 0.0, 1.0),
                ];
                let d = [0.0, 0.0, 0.0, 0.0, z0, -z1];
                let planes = core::array::from_fn(|k| Plane {
                    normal: n[k],
                    d: d[k] - n[k].dot(o),
                });
                let corners = core::array::from_fn(|k| {
                    let z = if k & 4 != 0 { z1 } else { z0 };
                    let x = if k & 1 != 0 { s * z } else { -s * z };
                    let y = if k & 2 != 0 { t * z } else { -t * z };
                    Vec3::new(x, y, z) + o
                });
                Frustum { planes, corners }
            }

            enum Shape {
                Aabb(Aabb),
                Obb(Obb),
                Tri(Triangle),
                Poly(ConvexPolyhedron),
                Fr(Box<Frustum>),
            }

            impl Shape {
                fn dyn_ref(&self) -> &dyn SatShape {
                    match self {
                        Shape::Aabb(x) => x,
                        Shape::Obb(x) => x,
                        Shape::Tri(x) => x,
                        Shape::Poly(x) => x,
                        Shape::Fr(x) => &**x,
                    }
                }
                fn reference(&self) -> rs::RShape {
                    match self {
                        Shape::Aabb(b) => {
                            let (a, c) = (f3(b.min), f3(b.max));
                            rs::aabb(
                                [0, 1, 2].map(|i| a[i].min(c[i])),
                                [0, 1, 2].map(|i| a[i].max(c[i])),
                            )
                        }
                        Shape::Obb(b) => rs::obb(f3(b.center), b.axes.map(f3), f3(b.half)),
                        Shape::Tri(t) => rs::from_points(&[f3(t.v0), f3(t.v1), f3(t.v2)]),
                        Shape::Poly(p) => {
                            rs::from_points(&p.vertices.iter().map(|&x| f3(x)).collect::<Vec<_>>())
                        }
                        Shape::Fr(f) => rs::from_points(&f.corners.map(f3)),
                    }
                }
                fn scale(&self) -> f64 {
                    let r = self.dyn_ref().rounding_radius();
                    f3(r).iter().fold(0.0f64, |m, x| m.max(*x))
                }
            }

            fn build(d: &Desc) -> Shape {
                match d {
                    Desc::Aabb(c, h) => {
                        let (c, h) = (v(*c), v(*h));
                        Shape::Aabb(Aabb {
                            min: c - h,
                            max: c + h,
                        })
                    }
                    Desc::Obb(c, r, h) => Shape::Obb(obb(*c, *r, *h)),
                    Desc::Tri(p) => Shape::Tri(Triangle {
                        v0: v(p[0]),
                        v1: v(p[1]),
                        v2: v(p[2]),
                    }),
                    Desc::PolyObb(c, r, h, drop_edges) => {
                        let mut p = ConvexPolyhedron::from_obb(&obb(*c, *r, *h));
                        if *drop_edges {
                            p.edges.clear();
                        }
                        Shape::Poly(p)
                    }
                    Desc::Frustum(o, s, t) => Shape::Fr(Box::new(pyramid(v(*o), *s as Real, *t as Real))),
                }
            }

            fn shift(d: &Desc, by: [f64; 3]) -> Desc {
                let add = |c: &[f64; 3]| [0, 1, 2].map(|i| ((c[i] + by[i]) as f32) as f64);
                match d {
                    Desc::Aabb(c, h) => Desc::Aabb(add(c), *h),
                    Desc::Obb(c, r, h) => Desc::Obb(add(c), *r, *h),
                    Desc::Tri(p) => Desc::Tri(p.map(|x| add(&x))),
                    Desc::PolyObb(c, r, h, e) => Desc::PolyObb(add(c), *r, *h, *e),
                    Desc::Frustum(o, s, t) => Desc::Frustum(add(o), *s, *t),
                }
            }

            fn is_heavy(d: &Desc) -> bool {
                matches!(d, Desc::PolyObb(..) | Desc::Frustum(..))
            }

            proptest! {
                #![proptest_config(ProptestConfig::with_cases(500))]

                #[test]
                fn exact_matches_reference(a in desc(), b in desc(), off in gen::vec3()) {
                    prop_assume!(!(is_heavy(&a) && is_heavy(&b)));
                    let b = shift(&b, off.map(|x| x / 4.0));
                    let (sa, sb) = (build(&a), build(&b));
                    let want = rs::overlap(&sa.reference(), &sb.reference());
                    prop_assert_eq!(overlap_exact(sa.dyn_ref(), sb.dyn_ref()), want);
                    prop_assert_eq!(overlap_exact(sb.dyn_ref(), sa.dyn_ref()), want);
                }

                #[test]
                fn float_test_is_conservative_and_close(a in desc(), b in desc(), off in gen::vec3()) {
                    prop_assume!(!(is_heavy(&a) && is_heavy(&b)));
                    let b = shift(&b, off.map(|x| x / 4.0));
                    let (sa, sb) = (build(&a), build(&b));
                    let (ra, rb) = (sa.reference(), sb.reference());
                    let want = rs::overlap(&ra, &rb);
                    let got = overlap(sa.dyn_ref(), sb.dyn_ref());
                    if want {
                        prop_assert!(got, "separated while the exact sets overlap");
                    } else if got {
                        // Only a rounding-sized miss: the exact separation is tiny.
                        let d = rs::separation(&ra, &rb);
                        let scale = sa.scale().max(sb.scale()).max(1e-300);
                        prop_assert!(d <= 1e3 * EPS * scale, "missed a separation of {} (scale {})", d, scale);
                    }
                    let mut cache = SatCache::new();
                    prop_assert_eq!(overlap_cached(sa.dyn_ref(), sb.dyn_ref(), &mut cache), got);
                    prop_assert_eq!(overlap_cached(sa.dyn_ref(), sb.dyn_ref(), &mut cache), got);
                    prop_assert_eq!(separating_axis(sa.dyn_ref(), sb.dyn_ref()).is_none(), got);
                }

                #[test]
                fn float_test_is_exact_on_the_grid(a in grid_desc(), b in grid_desc(), off in gen::vec3_coarse()) {
                    let b = shift(&b, off);
                    let (sa, sb) = (build(&a), build(&b));
                    let want = rs::overlap(&sa.reference(), &sb.reference());
                    prop_assert_eq!(overlap(sa.dyn_ref(), sb.dyn_ref()), want);
                    prop_assert_eq!(overlap_exact(sa.dyn_ref(), sb.dyn_ref()), want);
                }

                #[test]
                fn separated_on_axis_is_certain(a in desc(), b in desc(), axis in gen::direction(), off in gen::vec3()) {
                    prop_assume!(!(is_heavy(&a) && is_heavy(&b)));
                    let b = shift(&b, off.map(|x| x / 4.0));
                    let (sa, sb) = (build(&a), build(&b));
                    let l = v(axis);
                    let got = separated_on_axis(sa.dyn_ref(), sb.dyn_ref(), l);
                    let want = rs::separated_on(&sa.reference(), &sb.reference(), &support::q::q3(f3(l)));
                    if got {
                        prop_assert!(want, "separated on an axis where the exact projections meet");
                    }
                    if !want {
                        prop_assert!(!got);
                    }
                }

                #[test]
                fn separated_on_axis_exact_on_grid(a in grid_desc(), b in grid_desc(), axis in gen::vec3_coarse(), off in gen::vec3_coarse()) {
                    let b = shift(&b, off);
                    let (sa, sb) = (build(&a), build(&b));
                    let l = v(axis);
                    let want = rs::separated_on(&sa.reference(), &sb.reference(), &support::q::q3(f3(l)));
                    prop_assert_eq!(separated_on_axis(sa.dyn_ref(), sb.dyn_ref(), l), want);
                }
            }

            proptest! {
                #![proptest_config(ProptestConfig::with_cases(200))]

                /// The reference's axis set agrees with the definition (0 in the hull of the
                /// differences) on small grid inputs, degenerate ones included.
                #[test]
                fn reference_agrees_with_bruteforce(a in small_desc(), b in small_desc(), off in gen::vec3_coarse()) {
                    prop_assume!(matches!(a, Desc::Tri(_)) || matches!(b, Desc::Tri(_)));
                    let b = shift(&b, off.map(|x| x / 2.0));
                    let (ra, rb) = (build(&a).reference(), build(&b).reference());
                    prop_assert_eq!(rs::overlap(&ra, &rb), rs::overlap_bruteforce(&ra, &rb));
                }
            }

            fn small_rotation(axes: [Vec3; 3], w: [f64; 3], angle: f64) -> [Vec3; 3] {
                let ax = <$mv>::new(w[0] as Real, w[1] as Real, w[2] as Real).normalize();
                let q = <$quat>::from_axis_angle(ax, angle as Real);
                axes.map(|a| {
                    let r = q * <$mv>::new(a.x, a.y, a.z);
                    Vec3::new(r.x, r.y, r.z)
                })
            }

            /// Pairs of OBBs moving a little each frame: the cached test answers exactly like
            /// the full one, and the cached axis usually still separates.
            #[test]
            fn cached_matches_full_on_moving_pairs() {
                use proptest::strategy::ValueTree;
                use proptest::test_runner::TestRunner;
                let mut runner = TestRunner::deterministic();
                let strat = (gen::vec3(), rot(), half(), gen::vec3(), rot(), half(), gen::direction(), gen::direction());
                let (mut hits, mut misses, mut frames, mut overlaps) = (0u64, 0u64, 0u64, 0u64);
                let mut map = SatCacheMap::new();
                for pair in 0..150u32 {
                    let (ca, ra, ha, cb, rb, hb, vel, spin) = strat.new_tree(&mut runner).unwrap().current();
                    let a = obb(ca, ra, ha.map(|x| x + 0.25));
                    let mut b = obb(cb, rb, hb.map(|x| x + 0.25));
                    let mut cache = SatCache::new();
                    for frame in 0..60 {
                        let full = overlap(&a, &b);
                        let cached = overlap_cached(&a, &b, &mut cache);
                        assert_eq!(full, cached, "pair {pair} frame {frame}");
                        assert_eq!(map.overlap((pair, 0), &a, &b), full);
                        overlaps += full as u64;
                        frames += 1;
                        // Move: a small translation and rotation.
                        b.center += v(vel) * (0.02 as Real);
                        b.axes = small_rotation(b.axes, spin, 0.01);
                    }
                    hits += cache.hits;
                    misses += cache.misses;
                }
                let (mh, mm) = map.stats();
                assert_eq!((mh, mm), (hits, misses));
                assert_eq!(map.len(), 150);
                println!(
                    "{}: {frames} frames, {overlaps} overlapping; cache hits {hits}, full tests {misses} ({:.1}% answered by the cached axis)",
                    stringify!($t),
                    100.0 * hits as f64 / frames as f64
                );
                assert!(hits > frames / 3, "temporal coherence should pay off");
                assert!(map.remove((0, 0)).is_some());
                map.clear();
                assert!(map.is_empty());
            }

            fn unit_box(c: Vec3) -> Aabb {
                Aabb {
                    min: c - Vec3::splat(0.5),
                    max: c + Vec3::splat(0.5),
                }
            }

            #[test]
            fn touching_boxes_overlap() {
                let a = unit_box(Vec3::ZERO);
                // Face, edge and vertex contact.
                for c in [
                    Vec3::new(1.0, 0.0, 0.0),
                    Vec3::new(1.0, 1.0, 0.0),
                    Vec3::new(1.0, 1.0, 1.0),
                    Vec3::new(-1.0, 0.25, -0.5),
                ] {
                    let b = unit_box(c);
                    assert!(overlap(&a, &b), "{c:?}");
                    assert!(overlap_exact(&a, &b), "{c:?}");
                    let ob = Obb::from_aabb(&b);
                    assert!(overlap(&a, &ob));
                    assert!(overlap_exact(&ob, &a));
                }
                let b = unit_box(Vec3::new(1.0 + 1e-3, 0.0, 0.0));
                assert!(!overlap(&a, &b));
                assert!(!overlap_exact(&a, &b));
                assert_eq!(separating_axis(&a, &b), Some(SatAxis::FaceA(0)));
            }

            #[test]
            fn edge_edge_axis_separates() {
                // Two boxes rotated 45° about perpendicular axes, edges crossing at a small
                // gap: no face normal separates, an edge × edge axis does.
                let s = (0.5 as Real).sqrt();
                let a = Obb {
                    center: Vec3::ZERO,
                    axes: [Vec3::new(s, s, 0.0), Vec3::new(-s, s, 0.0), Vec3::Z],
                    half: Vec3::splat(1.0),
                };
                let b = Obb {
                    center: Vec3::new(2.0 * s + 2.0 * s + 0.01, 0.0, 0.0),
                    axes: [Vec3::X, Vec3::new(0.0, s, s), Vec3::new(0.0, -s, s)],
                    half: Vec3::splat(1.0),
                };
                let ax = separating_axis(&a, &b);
                let want = rs::overlap(
                    &rs::obb(f3(a.center), a.axes.map(f3), f3(a.half)),
                    &rs::obb(f3(b.center), b.axes.map(f3), f3(b.half)),
                );
                assert_eq!(ax.is_none(), want);
                assert_eq!(overlap_exact(&a, &b), want);
                assert!(matches!(ax, Some(SatAxis::Edges(..)) | Some(SatAxis::FaceA(_)) | Some(SatAxis::FaceB(_)) | None));
                // An arrangement where only the edge axis works: a wedge-like pair of
                // triangles.
                let t1 = Triangle {
                    v0: Vec3::new(-1.0, 0.0, 0.0),
                    v1: Vec3::new(1.0, 0.0, 0.0),
                    v2: Vec3::new(0.0, 0.0, -1.0),
                };
                let t2 = Triangle {
                    v0: Vec3::new(0.0, -1.0, 0.25),
                    v1: Vec3::new(0.0, 1.0, 0.25),
                    v2: Vec3::new(0.0, 0.0, 1.0),
                };
                assert!(!overlap(&t1, &t2));
                assert!(!overlap_exact(&t1, &t2));
                let t3 = Triangle {
                    v0: Vec3::new(0.0, -1.0, 0.0),
                    v1: Vec3::new(0.0, 1.0, 0.0),
                    v2: Vec3::new(0.0, 0.0, 1.0),
                };
                assert!(overlap(&t1, &t3), "edges crossing at a point");
                assert!(overlap_exact(&t1, &t3));
            }

            #[test]
            fn coplanar_and_degenerate_triangles() {
                let t = |a: [Real; 3], b: [Real; 3], c: [Real; 3]| Triangle {
                    v0: Vec3::from_array(a),
                    v1: Vec3::from_array(b),
                    v2: Vec3::from_array(c),
                };
                let a = t([0.0, 0.0, 0.0], [2.0, 0.0, 0.0], [0.0, 2.0, 0.0]);
                // Coplanar, separated only by the in-plane edge normal of the hypotenuse.
                let b = t([1.5, 1.5, 0.0], [3.0, 1.0, 0.0], [1.0, 3.0, 0.0]);
                assert!(!overlap(&a, &b));
                assert!(!overlap_exact(&a, &b));
                // Coplanar, touching along the hypotenuse at a point.
                let c = t([1.0, 1.0, 0.0], [3.0, 1.0, 0.0], [1.0, 3.0, 0.0]);
                assert!(overlap(&a, &c));
                assert!(overlap_exact(&a, &c));
                // Segments (zero-area triangles) in the plane of `a`.
                // On the line x + y = 3, beyond the hypotenuse x + y = 2.
                let seg = t([1.5, 1.5, 0.0], [3.0, 0.0, 0.0], [1.5, 1.5, 0.0]);
                assert!(!overlap(&a, &seg));
                assert!(!overlap_exact(&a, &seg));
                // From the hypotenuse outwards: touching at (1, 1).
                let out = t([1.0, 1.0, 0.0], [3.0, 2.0, 0.0], [1.0, 1.0, 0.0]);
                assert!(overlap(&a, &out));
                assert!(overlap_exact(&out, &a));
                let seg2 = t([1.25, 1.25, 0.0], [2.5, 0.25, 0.0], [1.25, 1.25, 0.0]);
                let want = rs::overlap(
                    &rs::from_points(&[f3(a.v0), f3(a.v1), f3(a.v2)]),
                    &rs::from_points(&[f3(seg2.v0), f3(seg2.v1), f3(seg2.v2)]),
                );
                assert_eq!(overlap(&a, &seg2), want);
                assert_eq!(overlap_exact(&a, &seg2), want);
                // Two coplanar crossing-free segments, and two points.
                let s1 = t([0.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 0.0, 0.0]);
                let s2 = t([1.0, 0.0, 0.0], [2.0, -1.0, 0.0], [1.0, 0.0, 0.0]);
                assert!(!overlap(&s1, &s2));
                assert!(!overlap_exact(&s1, &s2));
                let s3 = t([0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]);
                assert!(overlap(&s1, &s3), "crossing segments");
                let p = t([0.5, 0.5, 0.0], [0.5, 0.5, 0.0], [0.5, 0.5, 0.0]);
                assert!(overlap(&s1, &p), "point on segment");
                let q = t([0.5, 0.5, 1e-3], [0.5, 0.5, 1e-3], [0.5, 0.5, 1e-3]);
                assert!(!overlap(&p, &q));
                assert!(overlap(&p, &p));
                // Collinear disjoint segments.
                let s4 = t([2.0, 2.0, 0.0], [3.0, 3.0, 0.0], [2.0, 2.0, 0.0]);
                assert!(!overlap(&s1, &s4));
                assert!(!overlap_exact(&s1, &s4));
            }

            #[test]
            fn polyhedra_frusta_and_bad_input() {
                let b = unit_box(Vec3::ZERO);
                let p = ConvexPolyhedron::from_aabb(&unit_box(Vec3::new(0.75, 0.0, 0.0)));
                assert!(overlap(&b, &p));
                assert!(overlap_exact(&p, &b));
                let far = ConvexPolyhedron::from_aabb(&unit_box(Vec3::new(3.0, 0.0, 0.0)));
                assert!(!overlap(&b, &far));
                assert!(!overlap_exact(&b, &far));
                // Without vertices the extent is unknown: overlap, conservatively, no panic.
                let planes_only = ConvexPolyhedron::from_planes(far.planes.clone()).unwrap();
                assert!(overlap(&b, &planes_only));
                assert!(overlap_exact(&b, &planes_only));
                assert!(!separated_on_axis(&b, &planes_only, Vec3::X));
                // Out-of-range edge indices (public fields) are skipped.
                let mut broken = far.clone();
                broken.edges.push([0, 99]);
                assert!(!overlap(&b, &broken));
                // A frustum as a SAT shape.
                let f = pyramid(Vec3::ZERO, 1.0, 1.0);
                assert!(overlap(&f, &unit_box(Vec3::new(0.0, 0.0, 1.0))));
                assert!(!overlap(&f, &unit_box(Vec3::new(0.0, 0.0, -1.0))));
                // The box spans z ∈ [−0.5, 0.5]; the near face is z = 0.5: touching.
                assert!(overlap_exact(&f, &unit_box(Vec3::ZERO)));
                assert!(overlap(&f, &unit_box(Vec3::ZERO)));
                // NaN: overlap (never a spurious separation), no panic.
                let nan = Real::NAN;
                let bad = Aabb {
                    min: Vec3::new(nan, 10.0, 10.0),
                    max: Vec3::new(nan, 11.0, 11.0),
                };
                assert!(overlap(&b, &bad));
                assert!(overlap_exact(&b, &bad));
                assert!(!separated_on_axis(&b, &bad, Vec3::Y));
                let tri = Triangle {
                    v0: Vec3::new(10.0, 10.0, 10.0),
                    v1: Vec3::new(nan, 10.0, 10.0),
                    v2: Vec3::new(11.0, 11.0, 10.0),
                };
                assert!(overlap(&b, &tri));
                let ob = Obb {
                    center: Vec3::splat(10.0),
                    axes: [Vec3::X, Vec3::Y, Vec3::new(0.0, 0.0, nan)],
                    half: Vec3::ONE,
                };
                assert!(overlap(&b, &ob));
                assert!(!separated_on_axis(&b, &ob, Vec3::ZERO));
                let inf = Aabb {
                    min: Vec3::splat(10.0),
                    max: Vec3::splat(Real::INFINITY),
                };
                assert!(overlap(&b, &inf));
            }

            #[test]
            fn huge_and_tiny_coordinates() {
                for s in [1e20 as Real, 1e-20 as Real] {
                    let a = Aabb {
                        min: Vec3::splat(-0.5) * s,
                        max: Vec3::splat(0.5) * s,
                    };
                    let touch = Aabb {
                        min: Vec3::new(0.5, -0.5, -0.5) * s,
                        max: Vec3::new(1.5, 0.5, 0.5) * s,
                    };
                    assert!(overlap(&a, &touch));
                    assert!(overlap_exact(&a, &touch));
                    let apart = Aabb {
                        min: Vec3::new(0.625, -0.5, -0.5) * s,
                        max: Vec3::new(1.5, 0.5, 0.5) * s,
                    };
                    assert!(!overlap(&a, &apart));
                    assert!(!overlap_exact(&a, &apart));
                    let t = Triangle {
                        v0: Vec3::new(0.5, 0.0, 0.0) * s,
                        v1: Vec3::new(1.0, 1.0, 0.0) * s,
                        v2: Vec3::new(1.0, -1.0, 0.25) * s,
                    };
                    assert!(overlap(&a, &t));
                    assert!(overlap_exact(&t, &a));
                }
            }
        }
    };
}

sat_suite!(f32, glam::Vec3, glam::Quat, glam::Mat3);
sat_suite!(f64, glam::DVec3, glam::DQuat, glam::DMat3);
