//! Frustum/volume classification: plane by plane (conservative) and exact, both twins, against
//! the rational reference `support::ref_frustum`.
mod support;

use isect::Classification::{self, Inside, Intersecting, Outside};
use proptest::prelude::*;
use support::gen;
use support::q::to_f64;
use support::ref_frustum as rf;

/// Parameters of a test frustum: kind (0, 1 perspective with either depth range, 2
/// orthographic on power-of-two extents, 3 a pyramid with small integer normals), six numbers
/// in [0, 1), an eye point and a view direction.
type FrustumParams = (u8, [f64; 6], [f64; 3], [f64; 3]);

fn frustum_params() -> impl Strategy<Value = FrustumParams> {
    (
        0u8..4,
        [
            0.0f64..1.0,
            0.0f64..1.0,
            0.0f64..1.0,
            0.0f64..1.0,
            0.0f64..1.0,
            0.0f64..1.0,
        ],
        gen::vec3_coarse(),
        gen::direction(),
    )
}

/// Where to put a volume: anchor selector, index, offset direction and length, size.
type Placement = (u8, u8, [f64; 3], f64, f64);

fn placement() -> impl Strategy<Value = Placement> {
    (
        0u8..8,
        0u8..8,
        gen::vec3(),
        prop_oneof![gen::coarse(), gen::random(), Just(0.0)],
        gen::extent(),
    )
}

fn rot_index() -> impl Strategy<Value = (u8, [f64; 3], f64)> {
    (0u8..60, gen::direction(), -3.0f64..3.0)
}

fn grid_frustum_params() -> impl Strategy<Value = FrustumParams> {
    frustum_params().prop_map(|mut p| {
        p.0 = 2 + p.0 % 2;
        p
    })
}

fn grid_placement() -> impl Strategy<Value = Placement> {
    (
        0u8..8,
        0u8..8,
        gen::vec3_coarse(),
        gen::coarse(),
        (0i32..=6).prop_map(|k| k as f64 / 2.0),
    )
}

macro_rules! frustum_suite {
    ($t:ident, $mv:ty, $quat:ty, $mat3:ty) => {
        mod $t {
            use super::*;
            use isect::$t::geom::*;
            use isect::$t::query::frustum::*;
            use isect::$t::query::Classify;
            use isect::$t::{Mat4, Real, Vec3};

            const EPS: f64 = Real::EPSILON as f64;

            fn v(a: [f64; 3]) -> Vec3 {
                Vec3::new(a[0] as Real, a[1] as Real, a[2] as Real)
            }
            fn mv(a: [f64; 3]) -> $mv {
                <$mv>::new(a[0] as Real, a[1] as Real, a[2] as Real)
            }
            fn f3(v: Vec3) -> [f64; 3] {
                [v.x as f64, v.y as f64, v.z as f64]
            }
            fn rplanes_f(f: &Frustum) -> rf::RPlanesF {
                rf::planes_f(&f.planes.map(|p| (f3(p.normal), p.d as f64)))
            }
            fn rplanes(f: &Frustum) -> rf::RPlanes {
                rf::planes(&f.planes.map(|p| (f3(p.normal), p.d as f64)))
            }
            fn raabb(b: &Aabb) -> rf::RBox {
                let (a, c) = (f3(b.min), f3(b.max));
                rf::RBox::Aabb {
                    lo: [0, 1, 2].map(|i| a[i].min(c[i])),
                    hi: [0, 1, 2].map(|i| a[i].max(c[i])),
                }
            }
            fn robb(b: &Obb) -> rf::RBox {
                rf::RBox::Obb {
                    c: f3(b.center),
                    a: b.axes.map(f3),
                    h: f3(b.half.abs()),
                }
            }

            fn pow2(x: f64) -> f64 {
                [0.5, 1.0, 2.0, 4.0][((x * 4.0) as usize).min(3)]
            }

            /// A frustum with small integer normals: apex `o`, looking down +z.
            fn pyramid(sx: Real, sy: Real, z0: Real, z1: Real, o: Vec3) -> Frustum {
                let n = [
                    Vec3::new(-1.0, 0.0, -sx),
                    Vec3::new(1.0, 0.0, -sx),
                    Vec3::new(0.0, -1.0, -sy),
                    Vec3::new(0.0, 1.0, -sy),
                    Vec3::new(0.0, 0.0, -1.0),
                    Vec3::new(0.0, 0.0, 1.0),
                ];
                let d = [0.0, 0.0, 0.0, 0.0, z0, -z1];
                let mut planes = [Plane {
                    normal: Vec3::X,
                    d: 0.0,
                }; 6];
                for k in 0..6 {
                    planes[k] = Plane {
                        normal: n[k],
                        d: d[k] - n[k].dot(o),
                    };
                }
                let mut corners = [Vec3::ZERO; 8];
                for (k, c) in corners.iter_mut().enumerate() {
                    let z = if k & 4 != 0 { z1 } else { z0 };
                    let x = if k & 1 != 0 { sx * z } else { -sx * z };
                    let y = if k & 2 != 0 { sy * z } else { -sy * z };
                    *c = Vec3::new(x, y, z) + o;
                }
                Frustum { planes, corners }
            }

            fn make_frustum(p: &FrustumParams) -> Option<Frustum> {
                let (kind, u, eye, dir) = *p;
                match kind {
                    0 | 1 => {
                        let fov = 0.4 + 1.6 * u[0];
                        let aspect = 0.5 + 1.5 * u[1];
                        let near = 0.1 + u[2];
                        let far = near + 1.0 + 8.0 * u[3];
                        let up = if dir[0] == 0.0 && dir[2] == 0.0 {
                            [1.0, 0.0, 0.0]
                        } else {
                            [0.0, 1.0, 0.0]
                        };
                        let target = [eye[0] + dir[0], eye[1] + dir[1], eye[2] + dir[2]];
                        let view = Mat4::look_at_rh(mv(eye), mv(target), mv(up));
                        let proj = Mat4::perspective_rh(
                            fov as Real,
                            aspect as Real,
                            near as Real,
                            far as Real,
                        );
                        let depth = if kind == 0 {
                            DepthRange::ZeroToOne
                        } else {
                            DepthRange::NegOneToOne
                        };
                        Frustum::from_view_projection(proj * view, depth).ok()
                    }
                    2 => {
                        let l = ((u[0] * 8.0).floor() - 4.0) / 2.0;
                        let b = ((u[2] * 8.0).floor() - 4.0) / 2.0;
                        let (w, h) = (pow2(u[1]), pow2(u[3]));
                        let near = (u[4] * 4.0).floor() / 2.0;
                        let far = near + pow2(u[5]);
                        let proj = Mat4::orthographic_rh(
                            l as Real,
                            (l + w) as Real,
                            b as Real,
                            (b + h) as Real,
                            near as Real,
                            far as Real,
                        );
                        let view = Mat4::from_translation(mv([-eye[0], -eye[1], -eye[2]]));
                        Frustum::from_view_projection(proj * view, DepthRange::ZeroToOne).ok()
                    }
                    _ => {
                        let s = |x: f64| [0.5, 1.0, 2.0][((x * 3.0) as usize).min(2)] as Real;
                        let z0 = [0.5, 1.0][(u[2] * 2.0) as usize % 2] as Real;
                        let z1 = z0 + [1.0, 2.0, 3.0][((u[3] * 3.0) as usize).min(2)] as Real;
                        Some(pyramid(s(u[0]), s(u[1]), z0, z1, v(eye)))
                    }
                }
            }

            fn centroid(f: &Frustum) -> [f64; 3] {
                let mut g = [0.0; 3];
                for c in &f.corners {
                    for i in 0..3 {
                        g[i] += c[i] as f64 / 8.0;
                    }
                }
                g
            }

            /// A point near a feature of the frustum, and a scale (the volume's size).
            fn place(f: &Frustum, p: &Placement) -> ([f64; 3], f64) {
                let (sel, k, dir, t, size) = *p;
                let k = k as usize;
                let g = centroid(f);
                let c = |i: usize| f3(f.corners[i % 8]);
                let lerp = |a: [f64; 3], b: [f64; 3], s: f64| {
                    [0, 1, 2].map(|i| a[i] + (b[i] - a[i]) * s)
                };
                let anchor = match sel {
                    0 => c(k),
                    1 => g,
                    2 => lerp(c(k), c(k ^ (1 << (k % 3))), 0.5),
                    3 => {
                        // On plane k % 6 (the centroid projected), pushed by ±size along n̂.
                        let pl = f.planes[k % 6];
                        let n = f3(pl.normal);
                        let nn = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
                        let s = (n[0] * g[0] + n[1] * g[1] + n[2] * g[2] + pl.d as f64) / nn;
                        let on = [0, 1, 2].map(|i| g[i] - n[i] * s);
                        let len = nn.sqrt();
                        let side = [-1.0, 0.0, 1.0][(k / 2) % 3];
                        [0, 1, 2].map(|i| on[i] + n[i] / len * size * side)
                    }
                    4 => lerp(g, c(k), 1.0 + t.abs() / 4.0),
                    6 | 7 => {
                        // Beyond a corner (6) or an edge (7), along the sum of the unit normals
                        // of the planes meeting there: the region plane-by-plane cannot reject.
                        let (bits, base) = if sel == 6 {
                            (vec![0, 1, 2], c(k))
                        } else {
                            let b = k % 3;
                            let others = (0..3).filter(|&x| x != b).collect::<Vec<_>>();
                            (others, lerp(c(k), c(k ^ (1 << b)), 0.5))
                        };
                        let mut u = [0.0; 3];
                        for &bit in &bits {
                            let plane = 2 * bit + ((k >> bit) & 1);
                            let n = f3(f.planes[plane].normal);
                            let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
                            for i in 0..3 {
                                u[i] += n[i] / len;
                            }
                        }
                        let len = (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]).sqrt();
                        let push = size * (1.0 + t / 8.0) * 1.5;
                        [0, 1, 2].map(|i| base[i] + u[i] / len * push)
                    }
                    _ => [0, 1, 2].map(|i| g[i] + dir[i]),
                };
                let off = if sel == 3 || sel >= 6 { 0.0 } else { t / 4.0 };
                ([0, 1, 2].map(|i| anchor[i] + dir[i] * off), size)
            }

            fn sphere_at(f: &Frustum, p: &Placement) -> Sphere {
                let (c, r) = place(f, p);
                Sphere {
                    center: v(c),
                    radius: r as Real,
                }
            }

            fn aabb_at(f: &Frustum, p: &Placement, ratio: [f64; 3]) -> Aabb {
                let (c, r) = place(f, p);
                let h = v([r * ratio[0], r * ratio[1], r * ratio[2]]);
                let c = v(c);
                Aabb {
                    min: c - h,
                    max: c + h,
                }
            }

            fn rotation(r: &(u8, [f64; 3], f64)) -> [Vec3; 3] {
                let (i, axis, angle) = *r;
                if i < 48 {
                    // A signed permutation: exact.
                    let perm = [[0, 1, 2], [0, 2, 1], [1, 0, 2], [1, 2, 0], [2, 0, 1], [2, 1, 0]]
                        [(i % 6) as usize];
                    let signs = i / 6;
                    core::array::from_fn(|k| {
                        let mut a = [0.0; 3];
                        a[perm[k]] = if signs & (1 << k) != 0 { -1.0 } else { 1.0 };
                        v(a)
                    })
                } else {
                    let ax = mv(axis).normalize();
                    let m = <$mat3>::from_quat(<$quat>::from_axis_angle(ax, angle as Real));
                    [
                        Vec3::from(m.x_axis),
                        Vec3::from(m.y_axis),
                        Vec3::from(m.z_axis),
                    ]
                }
            }

            fn obb_at(f: &Frustum, p: &Placement, ratio: [f64; 3], rot: &(u8, [f64; 3], f64)) -> Obb {
                let (c, r) = place(f, p);
                Obb {
                    center: v(c),
                    axes: rotation(rot),
                    half: v([r * ratio[0], r * ratio[1], r * ratio[2]]),
                }
            }

            fn ratio() -> impl Strategy<Value = [f64; 3]> {
                [
                    prop_oneof![Just(1.0), Just(0.5), Just(0.0), 0.0f64..2.0],
                    prop_oneof![Just(1.0), Just(0.5), Just(0.0), 0.0f64..2.0],
                    prop_oneof![Just(1.0), Just(0.5), Just(2.0), 0.0f64..2.0],
                ]
                .prop_map(|r| r.map(|x| x as f32 as f64))
            }

            /// The exact method is never less precise than the plane-by-plane one.
            fn check_order(pbp: Classification, exact: Classification) {
                match pbp {
                    Outside => assert_eq!(exact, Outside),
                    Inside => assert_eq!(exact, Inside),
                    Intersecting => {}
                }
            }

            /// Check a plane-by-plane answer against the exact plane-by-plane rule: equal, or
            /// Intersecting with the exact margin inside the documented bound.
            fn check_pbp(
                fast: Classification,
                exact_pbp: Classification,
                ranges: &[(f64, f64)],
                bounds: &[f64],
                must_equal: bool,
            ) -> Result<(), TestCaseError> {
                if fast == exact_pbp {
                    return Ok(());
                }
                prop_assert!(!must_equal, "fast {:?} exact {:?}", fast, exact_pbp);
                prop_assert_eq!(fast, Intersecting);
                match exact_pbp {
                    Outside => {
                        for k in 0..6 {
                            if ranges[k].0 > 0.0 {
                                prop_assert!(
                                    ranges[k].0 <= bounds[k],
                                    "plane {} margin {} bound {}",
                                    k,
                                    ranges[k].0,
                                    bounds[k]
                                );
                            }
                        }
                    }
                    Inside => {
                        prop_assert!((0..6).any(|k| -ranges[k].1 <= bounds[k]));
                    }
                    Intersecting => unreachable!(),
                }
                Ok(())
            }

            fn box_bounds(f: &Frustum, c: [f64; 3], w: [f64; 3]) -> Vec<f64> {
                f.planes
                    .iter()
                    .map(|p| {
                        let n = f3(p.normal);
                        let s: f64 = (0..3).map(|i| n[i].abs() * (c[i].abs() + w[i])).sum();
                        16.0 * EPS * (s + (p.d as f64).abs()) + 1e-300
                    })
                    .collect()
            }

            fn q_ranges(r: Vec<(support::q::Q, support::q::Q)>) -> Vec<(f64, f64)> {
                r.iter().map(|(a, b)| (to_f64(a), to_f64(b))).collect()
            }

            fn unit_normals(f: &Frustum) -> bool {
                f.planes
                    .iter()
                    .all(|p| ((p.normal.length_squared() as f64) - 1.0).abs() < 8.0 * EPS)
            }

            fn is_grid(p: &FrustumParams) -> bool {
                p.0 >= 2
            }

            /// On a frustum with non-unit normals the projection onto a plane (placement 3)
            /// is rounded, so grid exactness needs another anchor.
            fn grid_fix(f: &Frustum, mut pl: Placement) -> Placement {
                if pl.0 == 3 && !unit_normals(f) {
                    pl.0 = 1;
                }
                pl
            }

            proptest! {
                #![proptest_config(ProptestConfig::with_cases(400))]

                #[test]
                fn sphere_exact_matches_reference(fp in frustum_params(), pl in placement()) {
                    let Some(f) = make_frustum(&fp) else { return Ok(()) };
                    let s = sphere_at(&f, &pl);
                    let want = rf::classify_sphere(&rplanes_f(&f), f3(s.center), s.radius as f64);
                    prop_assert_eq!(frustum_sphere_exact(&f, &s), want);
                }

                #[test]
                fn aabb_exact_matches_reference(fp in frustum_params(), pl in placement(), ra in ratio()) {
                    let Some(f) = make_frustum(&fp) else { return Ok(()) };
                    let b = aabb_at(&f, &pl, ra);
                    let want = rf::classify_box(&rplanes(&f), &raabb(&b));
                    prop_assert_eq!(frustum_aabb_exact(&f, &b), want);
                }

                #[test]
                fn obb_exact_matches_reference(fp in frustum_params(), pl in placement(), ra in ratio(), rot in rot_index()) {
                    let Some(f) = make_frustum(&fp) else { return Ok(()) };
                    let b = obb_at(&f, &pl, ra, &rot);
                    let want = rf::classify_box(&rplanes(&f), &robb(&b));
                    prop_assert_eq!(frustum_obb_exact(&f, &b), want);
                }

                #[test]
                fn exact_on_grid_frusta(fp in grid_frustum_params(), pl in grid_placement(), rot in rot_index()) {
                    let Some(f) = make_frustum(&fp) else { return Ok(()) };
                    let p = rplanes(&f);
                    let s = sphere_at(&f, &pl);
                    prop_assert_eq!(frustum_sphere_exact(&f, &s), rf::classify_sphere(&rplanes_f(&f), f3(s.center), s.radius as f64));
                    let b = aabb_at(&f, &pl, [1.0, 0.5, 1.0]);
                    prop_assert_eq!(frustum_aabb_exact(&f, &b), rf::classify_box(&p, &raabb(&b)));
                    let o = obb_at(&f, &pl, [1.0, 0.5, 1.5], &(rot.0 % 48, rot.1, rot.2));
                    prop_assert_eq!(frustum_obb_exact(&f, &o), rf::classify_box(&p, &robb(&o)));
                }

                #[test]
                fn plane_by_plane_sphere(fp in frustum_params(), pl in placement()) {
                    let Some(f) = make_frustum(&fp) else { return Ok(()) };
                    let s = sphere_at(&f, &pl);
                    let p = rplanes(&f);
                    let fast = frustum_sphere(&f, &s);
                    prop_assert_eq!(f.classify(&s), fast);
                    check_order(fast, frustum_sphere_exact(&f, &s));
                    let exact_pbp = rf::pbp_sphere(&p, f3(s.center), s.radius as f64);
                    if unit_normals(&f) {
                        let vals = rf::center_values(&p, f3(s.center));
                        let r = s.radius as f64;
                        let ranges: Vec<(f64, f64)> = vals.iter().zip(&f.planes).map(|(x, pl)| {
                            let len = (pl.normal.length_squared() as f64).sqrt();
                            (to_f64(x) - r * len, to_f64(x) + r * len)
                        }).collect();
                        let c = f3(s.center);
                        let bounds = box_bounds(&f, c, [0.0; 3]).iter().map(|b| b + 16.0 * EPS * r + 4.0 * f64::EPSILON * (r + c.iter().map(|x| x.abs()).sum::<f64>())).collect::<Vec<_>>();
                        check_pbp(fast, exact_pbp, &ranges, &bounds, false)?;
                    } else {
                        // Non-unit normals: the extent r(1 + |n|²)/2 exceeds r|n|; only the
                        // conservative direction is promised.
                        match fast {
                            Outside => prop_assert_eq!(exact_pbp, Outside),
                            Inside => prop_assert_eq!(exact_pbp, Inside),
                            Intersecting => {}
                        }
                    }
                }

                #[test]
                fn plane_by_plane_aabb(fp in frustum_params(), pl in placement(), ra in ratio()) {
                    let Some(f) = make_frustum(&fp) else { return Ok(()) };
                    let b = aabb_at(&f, &pl, ra);
                    let p = rplanes(&f);
                    let fast = frustum_aabb(&f, &b);
                    prop_assert_eq!(f.classify(&b), fast);
                    check_order(fast, frustum_aabb_exact(&f, &b));
                    let rb = raabb(&b);
                    let ranges = q_ranges(rf::box_ranges(&p, &rb));
                    let c = f3(b.center());
                    let w = f3(b.half_extents().abs());
                    check_pbp(fast, rf::pbp_box(&p, &rb), &ranges, &box_bounds(&f, c, w), false)?;
                }

                #[test]
                fn plane_by_plane_obb(fp in frustum_params(), pl in placement(), ra in ratio(), rot in rot_index()) {
                    let Some(f) = make_frustum(&fp) else { return Ok(()) };
                    let b = obb_at(&f, &pl, ra, &rot);
                    let p = rplanes(&f);
                    let fast = frustum_obb(&f, &b);
                    prop_assert_eq!(f.classify(&b), fast);
                    check_order(fast, frustum_obb_exact(&f, &b));
                    let rb = robb(&b);
                    let ranges = q_ranges(rf::box_ranges(&p, &rb));
                    let h = b.half.abs();
                    let w = f3(b.axes[0].abs() * h.x + b.axes[1].abs() * h.y + b.axes[2].abs() * h.z);
                    check_pbp(fast, rf::pbp_box(&p, &rb), &ranges, &box_bounds(&f, f3(b.center), w), false)?;
                }

                #[test]
                fn plane_by_plane_exact_on_grid(fp in grid_frustum_params(), pl in grid_placement(), rot in rot_index()) {
                    // Axis-aligned or small-integer planes and grid volumes: every quantity is
                    // exact in floats, so the widened tests must meet the exact rule.
                    let Some(f) = make_frustum(&fp) else { return Ok(()) };
                    prop_assume!(is_grid(&fp));
                    let pl = grid_fix(&f, pl);
                    let p = rplanes(&f);
                    let b = aabb_at(&f, &pl, [1.0, 0.5, 1.0]);
                    prop_assert_eq!(frustum_aabb(&f, &b), rf::pbp_box(&p, &raabb(&b)));
                    let o = obb_at(&f, &pl, [0.5, 1.0, 1.5], &(rot.0 % 48, rot.1, rot.2));
                    prop_assert_eq!(frustum_obb(&f, &o), rf::pbp_box(&p, &robb(&o)));
                    if unit_normals(&f) {
                        let s = sphere_at(&f, &pl);
                        prop_assert_eq!(frustum_sphere(&f, &s), rf::pbp_sphere(&p, f3(s.center), s.radius as f64));
                    }
                }

                #[test]
                fn point_matches_reference(fp in frustum_params(), pl in placement(), k in 0usize..8, on_corner in any::<bool>()) {
                    let Some(f) = make_frustum(&fp) else { return Ok(()) };
                    let x = if on_corner { f.corners[k] } else { v(place(&f, &pl).0) };
                    prop_assert_eq!(frustum_point(&f, x), rf::point_in(&rplanes(&f), f3(x)));
                    // A point is a sphere of radius zero.
                    let s = Sphere { center: x, radius: 0.0 };
                    prop_assert_eq!(frustum_sphere_exact(&f, &s) != Outside, frustum_point(&f, x));
                }
            }

            /// The generators reach the cases that matter: volumes the plane-by-plane test
            /// cannot reject (outside near an edge or corner) and exact touching on the grid.
            #[test]
            fn generators_cover_corner_cases() {
                use proptest::strategy::ValueTree;
                use proptest::test_runner::TestRunner;
                let mut runner = TestRunner::deterministic();
                let (mut corner, mut touch, mut inside, mut total) = (0, 0, 0, 0);
                let strat = (frustum_params(), placement(), ratio());
                let gstrat = (grid_frustum_params(), grid_placement());
                for i in 0..400 {
                    let (fp, pl, ra) = if i % 2 == 0 {
                        strat.new_tree(&mut runner).unwrap().current()
                    } else {
                        let (a, b) = gstrat.new_tree(&mut runner).unwrap().current();
                        (a, b, [1.0, 1.0, 1.0])
                    };
                    let Some(f) = make_frustum(&fp) else { continue };
                    total += 1;
                    let b = aabb_at(&f, &pl, ra);
                    let e = frustum_aabb_exact(&f, &b);
                    if e == Outside && frustum_aabb(&f, &b) == Intersecting {
                        corner += 1;
                    }
                    if e == Inside {
                        inside += 1;
                    }
                    let s = sphere_at(&f, &pl);
                    if let Some(d) = rf::distance(&rplanes_f(&f), f3(s.center)) {
                        if d == s.radius as f64 && d > 0.0 {
                            touch += 1;
                        }
                    }
                }
                println!(
                    "{}: {total} frusta, {corner} boxes outside beyond an edge or corner, {inside} inside, {touch} spheres touching exactly",
                    stringify!($t)
                );
                assert!(corner > 5 && inside > 5 && touch > 3);
            }

            fn unit_pyramid() -> Frustum {
                pyramid(1.0, 1.0, 1.0, 4.0, Vec3::ZERO)
            }

            #[test]
            fn box_outside_a_corner() {
                // Beyond the far-right edge of the pyramid (x = z = 4): the box straddles the
                // right plane x = z and the far plane z = 4 without being outside either, yet
                // every point of it has x > 4 ≥ z, so it misses the frustum.
                let f = unit_pyramid();
                let b = Aabb {
                    min: Vec3::new(4.125, -0.5, 3.75),
                    max: Vec3::new(4.5, 0.5, 4.25),
                };
                assert_eq!(frustum_aabb(&f, &b), Intersecting);
                assert_eq!(frustum_aabb_exact(&f, &b), Outside);
                assert_eq!(rf::classify_box(&rplanes(&f), &raabb(&b)), Outside);
                let o = Obb::from_aabb(&b);
                assert_eq!(frustum_obb(&f, &o), Intersecting);
                assert_eq!(frustum_obb_exact(&f, &o), Outside);
                // A sphere beyond the same edge: 0.5 from each plane, √0.5 from the edge.
                let s = Sphere {
                    center: Vec3::new(4.5, 0.0, 4.5),
                    radius: 0.6,
                };
                assert_eq!(frustum_sphere(&f, &s), Intersecting);
                assert_eq!(frustum_sphere_exact(&f, &s), Outside);
                // Beyond the corner (4, 4, 4) where right, top and far meet.
                let c = Aabb {
                    min: Vec3::new(4.125, 4.125, 3.75),
                    max: Vec3::new(4.5, 4.5, 4.25),
                };
                assert_eq!(frustum_aabb(&f, &c), Intersecting);
                assert_eq!(frustum_aabb_exact(&f, &c), Outside);
                // Touching the corner exactly.
                let t = Aabb {
                    min: Vec3::new(4.0, 4.0, 4.0),
                    max: Vec3::new(5.0, 5.0, 5.0),
                };
                assert_eq!(frustum_aabb_exact(&f, &t), Intersecting);
                assert_eq!(frustum_aabb(&f, &t), Intersecting);
                assert_eq!(frustum_obb_exact(&f, &Obb::from_aabb(&t)), Intersecting);
                // A sphere touching the edge: centre (4 + a, 0, 4 + a), radius a·√2 is not a
                // float; the exact method must agree with the reference either way.
                let a = 0.25 as Real;
                let s = Sphere {
                    center: Vec3::new(4.0 + a, 0.0, 4.0 + a),
                    radius: a * (2.0 as Real).sqrt(),
                };
                let want = rf::classify_sphere(&rplanes_f(&f), f3(s.center), s.radius as f64);
                assert_eq!(frustum_sphere_exact(&f, &s), want);
            }

            #[test]
            fn touching_the_near_plane() {
                let f = unit_pyramid();
                // Near plane z = 1; a box just in front of it touching it from outside.
                let b = Aabb {
                    min: Vec3::new(-0.5, -0.5, 0.0),
                    max: Vec3::new(0.5, 0.5, 1.0),
                };
                assert_eq!(frustum_aabb(&f, &b), Intersecting);
                assert_eq!(frustum_aabb_exact(&f, &b), Intersecting);
                // Touching from inside: not Inside (touching counts as Intersecting).
                let b = Aabb {
                    min: Vec3::new(-0.5, -0.5, 1.0),
                    max: Vec3::new(0.5, 0.5, 2.0),
                };
                assert_eq!(frustum_aabb(&f, &b), Intersecting);
                assert_eq!(frustum_aabb_exact(&f, &b), Intersecting);
                let b = Aabb {
                    min: Vec3::new(-0.5, -0.5, 1.25),
                    max: Vec3::new(0.5, 0.5, 2.0),
                };
                assert_eq!(frustum_aabb(&f, &b), Inside);
                assert_eq!(frustum_aabb_exact(&f, &b), Inside);
                // Just beyond: a gap of one ulp-ish step.
                let b = Aabb {
                    min: Vec3::new(-0.5, -0.5, 0.0),
                    max: Vec3::new(0.5, 0.5, 0.999),
                };
                assert_eq!(frustum_aabb(&f, &b), Outside);
                assert_eq!(frustum_aabb_exact(&f, &b), Outside);
                // Spheres against the near plane (unit normal there).
                let s = Sphere {
                    center: Vec3::new(0.0, 0.0, 0.5),
                    radius: 0.5,
                };
                assert_eq!(frustum_sphere(&f, &s), Intersecting);
                assert_eq!(frustum_sphere_exact(&f, &s), Intersecting);
                let s = Sphere {
                    center: Vec3::new(0.0, 0.0, 0.5),
                    radius: 0.25,
                };
                assert_eq!(frustum_sphere(&f, &s), Outside);
                assert_eq!(frustum_sphere_exact(&f, &s), Outside);
                // Corners are in the closed frustum.
                for c in f.corners {
                    assert!(frustum_point(&f, c));
                }
                assert!(!frustum_point(&f, Vec3::new(0.0, 0.0, 0.999)));
            }

            #[test]
            fn huge_and_tiny_coordinates() {
                for scale in [1e20 as Real, 1e-20 as Real, 1e30 as Real, 1e-30 as Real] {
                    let f = pyramid(1.0, 1.0, scale, 4.0 * scale, Vec3::ZERO);
                    let inside = Aabb {
                        min: Vec3::splat(-0.25 * scale) + Vec3::new(0.0, 0.0, 2.0 * scale),
                        max: Vec3::splat(0.25 * scale) + Vec3::new(0.0, 0.0, 2.0 * scale),
                    };
                    assert_eq!(frustum_aabb(&f, &inside), Inside);
                    assert_eq!(frustum_aabb_exact(&f, &inside), Inside);
                    let corner = Aabb {
                        min: Vec3::new(4.125, -0.5, 3.75) * scale,
                        max: Vec3::new(4.5, 0.5, 4.25) * scale,
                    };
                    assert_eq!(frustum_aabb(&f, &corner), Intersecting);
                    assert_eq!(frustum_aabb_exact(&f, &corner), Outside);
                    let touch = Aabb {
                        min: Vec3::new(4.0, 4.0, 4.0) * scale,
                        max: Vec3::new(5.0, 5.0, 5.0) * scale,
                    };
                    assert_eq!(frustum_aabb_exact(&f, &touch), Intersecting);
                    let o = Obb::from_aabb(&corner);
                    assert_eq!(frustum_obb_exact(&f, &o), Outside);
                    let s = Sphere {
                        center: Vec3::new(4.5, 0.0, 4.5) * scale,
                        radius: 0.6 * scale,
                    };
                    assert_eq!(frustum_sphere(&f, &s), Intersecting);
                    assert_eq!(frustum_sphere_exact(&f, &s), Outside);
                    let s = Sphere {
                        center: Vec3::new(0.0, 0.0, 2.0) * scale,
                        radius: 0.5 * scale,
                    };
                    assert_eq!(frustum_sphere(&f, &s), Inside);
                    assert_eq!(frustum_sphere_exact(&f, &s), Inside);
                    assert!(frustum_point(&f, f.corners[7]));
                }
            }

            #[test]
            fn nan_and_infinity_give_intersecting() {
                let f = unit_pyramid();
                let nan = Real::NAN;
                let s = Sphere {
                    center: Vec3::new(nan, 0.0, 2.0),
                    radius: 0.5,
                };
                assert_eq!(frustum_sphere(&f, &s), Intersecting);
                assert_eq!(frustum_sphere_exact(&f, &s), Intersecting);
                let s = Sphere {
                    center: Vec3::new(0.0, 0.0, 2.0),
                    radius: Real::INFINITY,
                };
                assert_eq!(frustum_sphere(&f, &s), Intersecting);
                assert_eq!(frustum_sphere_exact(&f, &s), Intersecting);
                let b = Aabb {
                    min: Vec3::new(0.0, nan, 2.0),
                    max: Vec3::new(1.0, 1.0, 3.0),
                };
                assert_eq!(frustum_aabb(&f, &b), Intersecting);
                assert_eq!(frustum_aabb_exact(&f, &b), Intersecting);
                let o = Obb {
                    center: Vec3::new(0.0, 0.0, 2.0),
                    axes: [Vec3::X, Vec3::new(0.0, nan, 0.0), Vec3::Z],
                    half: Vec3::ONE,
                };
                assert_eq!(frustum_obb(&f, &o), Intersecting);
                assert_eq!(frustum_obb_exact(&f, &o), Intersecting);
                let mut g = f;
                g.planes[2].d = nan;
                let far = Aabb {
                    min: Vec3::splat(100.0),
                    max: Vec3::splat(101.0),
                };
                assert_eq!(frustum_aabb(&g, &far), Outside, "other planes still reject");
                let inside = Aabb {
                    min: Vec3::new(-0.1, -0.1, 2.0),
                    max: Vec3::new(0.1, 0.1, 2.1),
                };
                assert_eq!(frustum_aabb(&g, &inside), Intersecting);
                assert_eq!(frustum_aabb_exact(&g, &inside), Intersecting);
                assert!(!frustum_point(&g, Vec3::new(0.0, 0.0, 2.0)));
                assert!(!frustum_point(&f, Vec3::new(nan, 0.0, 2.0)));
                let inf = Aabb {
                    min: Vec3::new(-Real::INFINITY, 0.0, 2.0),
                    max: Vec3::new(0.0, 0.0, 2.0),
                };
                assert_eq!(frustum_aabb(&f, &inf), Intersecting);
                assert_eq!(frustum_aabb_exact(&f, &inf), Intersecting);
            }

            #[test]
            fn degenerate_volumes_and_frusta() {
                let f = unit_pyramid();
                // Inverted box = the box spanned by its corners.
                let b = Aabb {
                    min: Vec3::new(0.5, 0.5, 3.0),
                    max: Vec3::new(-0.5, -0.5, 2.0),
                };
                let spanned = Aabb {
                    min: Vec3::new(-0.5, -0.5, 2.0),
                    max: Vec3::new(0.5, 0.5, 3.0),
                };
                assert_eq!(frustum_aabb(&f, &b), frustum_aabb(&f, &spanned));
                assert_eq!(frustum_aabb_exact(&f, &b), Inside);
                // A flat box and a zero-size sphere on the far plane.
                let flat = Aabb {
                    min: Vec3::new(-1.0, -1.0, 4.0),
                    max: Vec3::new(1.0, 1.0, 4.0),
                };
                assert_eq!(frustum_aabb_exact(&f, &flat), Intersecting);
                let pt = Sphere {
                    center: Vec3::new(4.0, 4.0, 4.0),
                    radius: 0.0,
                };
                assert_eq!(frustum_sphere_exact(&f, &pt), Intersecting);
                let pt = Sphere {
                    center: Vec3::new(4.0, 4.0, 4.25),
                    radius: 0.0,
                };
                assert_eq!(frustum_sphere_exact(&f, &pt), Outside);
                // Negative radius = its absolute value.
                let s = Sphere {
                    center: Vec3::new(0.0, 0.0, 0.5),
                    radius: -0.5,
                };
                assert_eq!(frustum_sphere(&f, &s), Intersecting);
                assert_eq!(frustum_sphere_exact(&f, &s), Intersecting);
                // An empty frustum (near beyond far): exact says Outside for everything.
                let mut e = f;
                e.planes[4].d = 5.0;
                let big = Aabb {
                    min: Vec3::splat(-10.0),
                    max: Vec3::splat(10.0),
                };
                assert_eq!(frustum_aabb_exact(&e, &big), Outside);
                assert_eq!(frustum_obb_exact(&e, &Obb::from_aabb(&big)), Outside);
                let s = Sphere {
                    center: Vec3::ZERO,
                    radius: 100.0,
                };
                assert_eq!(frustum_sphere_exact(&e, &s), Outside);
                assert_eq!(rf::classify_box(&rplanes(&e), &raabb(&big)), Outside);
                // An OBB with linearly dependent axes (public fields): a flat parallelogram.
                let o = Obb {
                    center: Vec3::new(0.0, 0.0, 2.0),
                    axes: [Vec3::X, Vec3::X, Vec3::Z],
                    half: Vec3::new(0.5, 0.5, 0.25),
                };
                assert_eq!(frustum_obb_exact(&f, &o), Inside);
                let o = Obb {
                    center: Vec3::new(4.5, 4.5, 3.75),
                    axes: [Vec3::X, Vec3::X, Vec3::Z],
                    half: Vec3::new(0.1, 0.1, 0.1),
                };
                assert_eq!(frustum_obb_exact(&f, &o), Outside);
            }

            #[test]
            fn perspective_frustum_smoke() {
                let proj = Mat4::perspective_rh(1.0, 1.5, 0.5, 20.0);
                let f = Frustum::from_view_projection(proj, DepthRange::ZeroToOne).unwrap();
                let s = Sphere {
                    center: Vec3::new(0.0, 0.0, -5.0),
                    radius: 1.0,
                };
                assert_eq!(frustum_sphere(&f, &s), Inside);
                assert_eq!(frustum_sphere_exact(&f, &s), Inside);
                let s = Sphere {
                    center: Vec3::new(0.0, 0.0, 5.0),
                    radius: 1.0,
                };
                assert_eq!(frustum_sphere(&f, &s), Outside);
                assert_eq!(frustum_sphere_exact(&f, &s), Outside);
                // Outside the far-top-right corner diagonally.
                let c = f.corners[7];
                let d = (c - f.corners[0]).normalize();
                let s = Sphere {
                    center: c + d * 1.0,
                    radius: 0.8,
                };
                let want = rf::classify_sphere(&rplanes_f(&f), f3(s.center), s.radius as f64);
                assert_eq!(frustum_sphere_exact(&f, &s), want);
            }
        }
    };
}

frustum_suite!(f32, glam::Vec3, glam::Quat, glam::Mat3);
frustum_suite!(f64, glam::DVec3, glam::DQuat, glam::DMat3);
