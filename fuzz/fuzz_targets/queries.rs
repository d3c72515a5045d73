//! Feeds arbitrary floats (NaN, infinities, subnormals, huge values included) to every query
//! of both twins through the public fields, which skip validation. Nothing may panic, and a
//! reported ray hit must lie in the ray's interval; on finite data each fast conservative
//! method must say "hit" wherever its exact sibling does.
#![no_main]

use libfuzzer_sys::fuzz_target;

#[macro_use]
#[path = "common/decode.rs"]
mod decode;

macro_rules! fuzz_twin {
    ($m:ident, $data:expr) => {{
        use isect::$m::geom::*;
        use isect::$m::query::*;
        use isect::$m::{Real, Vec3};

        let (raw, vals) = decode!($data, Real);
        let next = std::cell::Cell::new(0usize);
        let f = || {
            let i = next.get();
            next.set(i + 1);
            vals.get(i % vals.len().max(1)).copied().unwrap_or(0.0)
        };
        let v = || Vec3::new(f(), f(), f());
        let ray = Ray::new_unchecked(v(), v(), f(), f());
        let sphere = Sphere {
            center: v(),
            radius: f(),
        };
        let aabb = Aabb { min: v(), max: v() };
        let aabb2 = Aabb { min: v(), max: v() };
        let obb = Obb {
            center: v(),
            axes: [v(), v(), v()],
            half: v(),
        };
        let obb2 = Obb {
            center: v(),
            axes: [v(), v(), v()],
            half: v(),
        };
        let tri = Triangle {
            v0: v(),
            v1: v(),
            v2: v(),
        };
        let tri2 = Triangle {
            v0: v(),
            v1: v(),
            v2: v(),
        };
        let plane = Plane {
            normal: v(),
            d: f(),
        };
        let k14 = Kdop14 {
            min: [f(), f(), f(), f(), f(), f(), f()],
            max: [f(), f(), f(), f(), f(), f(), f()],
        };
        let k14b = Kdop14 {
            min: [f(), f(), f(), f(), f(), f(), f()],
            max: [f(), f(), f(), f(), f(), f(), f()],
        };
        let poly = Polygon {
            vertices: vec![v(), v(), v(), v(), v()],
            plane: Plane {
                normal: v(),
                d: f(),
            },
        };
        let frustum = Frustum {
            planes: [0; 6].map(|_| Plane {
                normal: Vec3::new(f(), f(), f()),
                d: f(),
            }),
            corners: [0; 8].map(|_| Vec3::new(f(), f(), f())),
        };
        let offset = v();

        let check = |hit: Option<RayHit>| {
            if let Some(h) = hit {
                assert!(
                    h.t >= ray.t_min && h.t <= ray.t_max,
                    "hit t = {} outside [{}, {}]",
                    h.t,
                    ray.t_min,
                    ray.t_max
                );
            }
        };
        check(ray_sphere::algebraic(&ray, &sphere));
        check(ray_sphere::geometric(&ray, &sphere));
        let _ = ray_sphere::intersects_exact(&ray, &sphere);
        check(ray_box::slabs(&ray, &aabb));
        let _ = ray_box::slabs_exact(&ray, &aabb);
        check(ray_box::slabs_obb(&ray, &obb));
        let sr = ray_box::SlopeRay::new(&ray);
        let _ = ray_box::slope(&sr, &aabb);
        check(ray_box::slope_hit(&sr, &aabb));
        check(ray_box::kdop(&ray, &k14));
        let _ = ray_box::convex_polyhedron(&ray, &ConvexPolyhedron::from_aabb(&aabb));
        let _ = ray_triangle::moller_trumbore(&ray, &tri);
        let _ = ray_triangle::moller_trumbore_culling(&ray, &tri);
        let _ = ray_triangle::with_normal(&ray, &ray_triangle::PrecomputedTriangle::new(&tri));
        if let Some(h) = ray_triangle::watertight(&ray, &tri) {
            assert!(
                h.t >= ray.t_min && h.t <= ray.t_max,
                "watertight t = {} outside the interval",
                h.t
            );
        }
        check(ray_polygon::crossings(&ray, &poly));
        check(ray_polygon::winding_number(&ray, &poly));
        let _ = plane_box::plane_aabb(&plane, &aabb);
        let _ = plane_box::plane_aabb_exact(&plane, &aabb);
        let _ = plane_box::plane_obb(&plane, &obb);
        let _ = plane_box::plane_obb_exact(&plane, &obb);
        let _ = plane_box::plane_sphere(&plane, &sphere);
        let _ = plane_box::plane_sphere_exact(&plane, &sphere);
        let _ = triangle_triangle::guigue_devillers(&tri, &tri2);
        let _ = triangle_triangle::intersection(&tri, &tri2);
        let _ = triangle_box::sat(&tri, &aabb);
        let _ = triangle_box::sat_exact(&tri, &aabb);
        let _ = sphere_sphere::overlap(
            &sphere,
            &Sphere {
                center: offset,
                radius: f(),
            },
        );
        let _ = sphere_sphere::overlap_exact(
            &sphere,
            &Sphere {
                center: offset,
                radius: f(),
            },
        );
        let _ = sphere_box::arvo(&sphere, &aabb);
        let _ = sphere_box::quick_reject(&sphere, &aabb);
        let _ = sphere_box::branchless(&sphere, &aabb);
        let _ = sphere_box::sphere_obb(&sphere, &obb);
        let _ = sphere_box::sphere_aabb_exact(&sphere, &aabb);
        let _ = aabb_aabb::overlap(&aabb, &aabb2);
        let _ = kdop_kdop::overlap(&k14, &k14b);
        let _ = kdop_kdop::overlap_translated(&k14, &k14b, offset);
        let _ = kdop_kdop::overlap_translated_exact(&k14, &k14b, offset);
        let _ = obb_obb::sat(&obb, &obb2);
        let _ = obb_obb::sat_exact(&obb, &obb2);
        let _ = frustum::frustum_sphere(&frustum, &sphere);
        let _ = frustum::frustum_aabb(&frustum, &aabb);
        let _ = frustum::frustum_obb(&frustum, &obb);
        let _ = frustum::frustum_sphere_exact(&frustum, &sphere);
        let _ = frustum::frustum_aabb_exact(&frustum, &aabb);
        let _ = frustum::frustum_obb_exact(&frustum, &obb);
        let _ = sat::overlap(&obb, &tri);
        let _ = sat::overlap(&aabb, &frustum);
        let _ = sat::overlap_exact(&tri2, &aabb2);
        if !raw {
            // Grid data is finite: conservative tests may never miss what the exact ones find.
            if ray_box::slabs_exact(&ray, &aabb)
                && aabb.min.cmple(aabb.max).all()
                && ray.t_min <= ray.t_max
                && ray.dir() != Vec3::ZERO
            {
                assert!(
                    ray_box::slabs(&ray, &aabb).is_some(),
                    "slabs missed an exact hit"
                );
            }
            if triangle_box::sat_exact(&tri, &aabb) {
                assert!(
                    triangle_box::sat(&tri, &aabb),
                    "triangle/box sat missed an exact overlap"
                );
            }
            let valid_box = aabb.min.cmple(aabb.max).all();
            if valid_box
                && plane_box::plane_aabb_exact(&plane, &aabb) == isect::Classification::Intersecting
            {
                assert_eq!(
                    plane_box::plane_aabb(&plane, &aabb),
                    isect::Classification::Intersecting
                );
            }
            if valid_box
                && sphere.radius >= 0.0
                && sphere_sphere::overlap_exact(
                    &sphere,
                    &Sphere {
                        center: offset,
                        radius: 0.5,
                    },
                )
            {
                assert!(sphere_sphere::overlap(
                    &sphere,
                    &Sphere {
                        center: offset,
                        radius: 0.5
                    }
                ));
            }
        }
    }};
}

fuzz_target!(|data: &[u8]| {
    if data.len() < 8 {
        return;
    }
    fuzz_twin!(f32, data);
    fuzz_twin!(f64, data);
});
