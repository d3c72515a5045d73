//! Frustum/volume classification (plane by plane and exact) and the general SAT with and
//! without temporal coherence, at predetermined hit rates (RTR4 §22.5).
//!
//! A "hit" is a volume the exact classification does not call Outside (every method of a
//! family is timed on the same mix). The SAT rows time OBB pairs that move a little every pass,
//! so the cached axis of `overlap_cached` is exercised the way a game loop would.
#[path = "common/mod.rs"]
mod common;

use rand::Rng;
use std::hint::black_box;

macro_rules! frustum_rows {
    ($t:ident, $mv:ty, $exact:expr) => {{
        use isect::$t::geom::*;
        use isect::$t::query::frustum::*;
        use isect::$t::{Mat4, Real, Vec3};
        use isect::Classification::Outside;
        let tag = stringify!($t);
        let view = Mat4::look_at_rh(
            <$mv>::new(1.0, 2.0, 3.0),
            <$mv>::new(0.0, 0.0, -10.0),
            <$mv>::new(0.0, 1.0, 0.0),
        );
        let proj = Mat4::perspective_rh(1.0, 1.5, 0.5, 30.0);
        let f = Frustum::from_view_projection(proj * view, DepthRange::ZeroToOne).unwrap();
        let lo = f
            .corners
            .iter()
            .fold(Vec3::splat(Real::INFINITY), |m, &c| m.min(c));
        let hi = f
            .corners
            .iter()
            .fold(Vec3::splat(Real::NEG_INFINITY), |m, &c| m.max(c));
        let point = move |rng: &mut rand_pcg::Pcg64| {
            let t = Vec3::new(rng.gen(), rng.gen(), rng.gen());
            lo + (hi - lo) * t * (1.4 as Real) - (hi - lo) * (0.2 as Real)
        };
        let mut rng = common::rng(7);
        for &rate in &common::HIT_RATES {
            let spheres = common::mix_by_rate(
                &mut rng,
                common::N_CASES,
                rate,
                |r| Sphere {
                    center: point(r),
                    radius: r.gen_range(0.1..3.0),
                },
                |s| frustum_sphere_exact(&f, s) != Outside,
            );
            if !$exact {
                common::report(
                    "frustum_sphere",
                    &format!("plane_by_plane {tag}"),
                    rate,
                    spheres.len(),
                    || {
                        spheres
                            .iter()
                            .filter(|s| frustum_sphere(black_box(&f), s) != Outside)
                            .count()
                    },
                );
            }
            if $exact {
                common::report(
                    "frustum_sphere",
                    &format!("exact {tag}"),
                    rate,
                    spheres.len(),
                    || {
                        spheres
                            .iter()
                            .filter(|s| frustum_sphere_exact(black_box(&f), s) != Outside)
                            .count()
                    },
                );
            }
            let boxes = common::mix_by_rate(
                &mut rng,
                common::N_CASES,
                rate,
                |r| {
                    let c = point(r);
                    let h = Vec3::new(
                        r.gen_range(0.1..2.0),
                        r.gen_range(0.1..2.0),
                        r.gen_range(0.1..2.0),
                    );
                    Aabb {
                        min: c - h,
                        max: c + h,
                    }
                },
                |b| frustum_aabb_exact(&f, b) != Outside,
            );
            if !$exact {
                common::report(
                    "frustum_aabb",
                    &format!("plane_by_plane {tag}"),
                    rate,
                    boxes.len(),
                    || {
                        boxes
                            .iter()
                            .filter(|b| frustum_aabb(black_box(&f), b) != Outside)
                            .count()
                    },
                );
            }
            if $exact {
                common::report(
                    "frustum_aabb",
                    &format!("exact {tag}"),
                    rate,
                    boxes.len(),
                    || {
                        boxes
                            .iter()
                            .filter(|b| frustum_aabb_exact(black_box(&f), b) != Outside)
                            .count()
                    },
                );
            }
            let obbs = common::mix_by_rate(
                &mut rng,
                common::N_CASES,
                rate,
                |r| {
                    let axis =
                        <$mv>::new(r.gen_range(-1.0..1.0), r.gen_range(-1.0..1.0), 1.0).normalize();
                    let m = Mat4::from_axis_angle(axis, r.gen_range(0.0..3.0));
                    let a = |v: $mv| {
                        let w = m.transform_vector3(v);
                        Vec3::new(w.x, w.y, w.z)
                    };
                    Obb {
                        center: point(r),
                        axes: [a(<$mv>::X), a(<$mv>::Y), a(<$mv>::Z)],
                        half: Vec3::new(
                            r.gen_range(0.1..2.0),
                            r.gen_range(0.1..2.0),
                            r.gen_range(0.1..2.0),
                        ),
                    }
                },
                |b| frustum_obb_exact(&f, b) != Outside,
            );
            if !$exact {
                common::report(
                    "frustum_obb",
                    &format!("plane_by_plane {tag}"),
                    rate,
                    obbs.len(),
                    || {
                        obbs.iter()
                            .filter(|b| frustum_obb(black_box(&f), b) != Outside)
                            .count()
                    },
                );
            }
            if $exact {
                common::report(
                    "frustum_obb",
                    &format!("exact {tag}"),
                    rate,
                    obbs.len(),
                    || {
                        obbs.iter()
                            .filter(|b| frustum_obb_exact(black_box(&f), b) != Outside)
                            .count()
                    },
                );
                let points = common::mix_by_rate(
                    &mut rng,
                    common::N_CASES,
                    rate,
                    |r| point(r),
                    |p| frustum_point(&f, *p),
                );
                common::report(
                    "frustum_point",
                    &format!("exact {tag}"),
                    rate,
                    points.len(),
                    || {
                        points
                            .iter()
                            .filter(|&&p| frustum_point(black_box(&f), p))
                            .count()
                    },
                );
            }
        }
    }};
}

fn sat_rows() {
    use isect::f32::geom::*;
    use isect::f32::query::sat::*;
    use isect::f32::{Real, Vec3};
    let obb = |r: &mut rand_pcg::Pcg64, spread: Real| {
        let axis = glam::Vec3::new(r.gen_range(-1.0..1.0), r.gen_range(-1.0..1.0), 1.0).normalize();
        let m = glam::Mat3::from_axis_angle(axis, r.gen_range(0.0..3.0));
        Obb {
            center: Vec3::new(
                r.gen_range(-spread..spread),
                r.gen_range(-spread..spread),
                r.gen_range(-spread..spread),
            ),
            axes: [m.x_axis.into(), m.y_axis.into(), m.z_axis.into()],
            half: Vec3::new(
                r.gen_range(0.2..1.0),
                r.gen_range(0.2..1.0),
                r.gen_range(0.2..1.0),
            ),
        }
    };
    let mut rng = common::rng(11);
    for &rate in &common::HIT_RATES {
        let pairs = common::mix_by_rate(
            &mut rng,
            common::N_CASES,
            rate,
            |r| {
                let v = Vec3::new(
                    r.gen_range(-1.0..1.0),
                    r.gen_range(-1.0..1.0),
                    r.gen_range(-1.0..1.0),
                );
                (obb(r, 0.5), obb(r, 2.0), v)
            },
            |(a, b, _)| overlap_exact(a, b),
        );
        // Each pass is one frame: B oscillates along its velocity by up to ±0.03.
        let moved = |b: &Obb, v: Vec3, frame: u32| {
            let mut b = *b;
            b.center += v * (((frame % 32) as Real - 16.0) * 0.002);
            b
        };
        let mut frame = 0u32;
        common::report(
            "sat_obb_obb_moving",
            "overlap f32",
            rate,
            pairs.len(),
            || {
                frame = frame.wrapping_add(1);
                pairs
                    .iter()
                    .filter(|(a, b, v)| overlap(black_box(a), &moved(b, *v, frame)))
                    .count()
            },
        );
        let mut caches = vec![SatCache::new(); pairs.len()];
        let mut frame = 0u32;
        common::report(
            "sat_obb_obb_moving",
            "overlap_cached f32",
            rate,
            pairs.len(),
            || {
                frame = frame.wrapping_add(1);
                let mut n = 0usize;
                for ((a, b, v), c) in pairs.iter().zip(caches.iter_mut()) {
                    n += overlap_cached(black_box(a), &moved(b, *v, frame), c) as usize;
                }
                n
            },
        );
        let (h, m) = caches
            .iter()
            .fold((0u64, 0u64), |(h, m), c| (h + c.hits, m + c.misses));
        println!(
            "# sat_obb_obb_moving hit {:.0}%: cached axis answered {:.1}% of calls",
            rate * 100.0,
            100.0 * h as f64 / (h + m).max(1) as f64
        );
    }
}

fn main() {
    // The plane-by-plane defaults in both precisions first, then the exact siblings (f32), so
    // the cheap rows are not timed between allocation-heavy ones.
    frustum_rows!(f32, glam::Vec3, false);
    frustum_rows!(f64, glam::DVec3, false);
    frustum_rows!(f32, glam::Vec3, true);
    sat_rows();
}
