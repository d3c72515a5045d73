//! The wide bodies instantiated with x86 target features: the same source as the portable
//! code, compiled for AVX2 (256-bit) and for AVX-512 (512-bit). Each function is `unsafe`
//! only because its caller must have checked the CPU features (see `Backend::resolve`); the
//! bodies themselves contain no unsafe operation.

macro_rules! backend {
    ($name:ident, $features:literal, $width:expr) => {
        pub(super) mod $name {
            use super::super::super::geom::{Aabb, Ray, Sphere, Triangle};
            use super::super::super::Real;
            use super::super::lanes::{AabbLanes, SphereLanes, TriangleHitLanes, TriangleLanes};
            use super::super::{drivers, wide};

            /// Lanes per group in this backend's slice drivers: one register of `Real`.
            const WIDTH: usize = $width;

            #[target_feature(enable = $features)]
            pub(in super::super) unsafe fn ray_aabb<const W: usize>(
                ray: &Ray,
                b: &AabbLanes<W>,
                t: &mut [Real; W],
            ) -> u32 {
                wide::ray_aabb(ray, b, t)
            }

            #[target_feature(enable = $features)]
            pub(in super::super) unsafe fn ray_triangle<const W: usize>(
                ray: &Ray,
                tr: &TriangleLanes<W>,
                out: &mut TriangleHitLanes<W>,
            ) -> u32 {
                wide::ray_triangle(ray, tr, out)
            }

            #[target_feature(enable = $features)]
            pub(in super::super) unsafe fn sphere_aabb<const W: usize>(
                s: &Sphere,
                b: &AabbLanes<W>,
            ) -> u32 {
                wide::sphere_aabb(s, b)
            }

            #[target_feature(enable = $features)]
            pub(in super::super) unsafe fn sphere_aabb_pairs<const W: usize>(
                s: &SphereLanes<W>,
                b: &AabbLanes<W>,
            ) -> u32 {
                wide::sphere_aabb_pairs(s, b)
            }

            #[target_feature(enable = $features)]
            pub(in super::super) unsafe fn aabb_aabb<const W: usize>(
                a: &Aabb,
                b: &AabbLanes<W>,
            ) -> u32 {
                wide::aabb_aabb(a, b)
            }

            #[target_feature(enable = $features)]
            pub(in super::super) unsafe fn aabb_aabb_pairs<const W: usize>(
                a: &AabbLanes<W>,
                b: &AabbLanes<W>,
            ) -> u32 {
                wide::aabb_aabb_pairs(a, b)
            }

            #[target_feature(enable = $features)]
            pub(in super::super) unsafe fn ray_aabb_many(
                ray: &Ray,
                boxes: &[Aabb],
                hit: &mut [bool],
                t: &mut [Real],
            ) {
                drivers::ray_aabb_many::<WIDTH>(ray, boxes, hit, t)
            }

            #[target_feature(enable = $features)]
            pub(in super::super) unsafe fn ray_triangle_many(
                ray: &Ray,
                tris: &[Triangle],
                hit: &mut [bool],
                t: &mut [Real],
                u: &mut [Real],
                v: &mut [Real],
            ) {
                drivers::ray_triangle_many::<WIDTH>(ray, tris, hit, t, u, v)
            }

            #[target_feature(enable = $features)]
            pub(in super::super) unsafe fn sphere_aabb_many(
                s: &Sphere,
                boxes: &[Aabb],
                out: &mut [bool],
            ) {
                drivers::sphere_aabb_many::<WIDTH>(s, boxes, out)
            }

            #[target_feature(enable = $features)]
            pub(in super::super) unsafe fn sphere_aabb_pairs_many(
                spheres: &[Sphere],
                boxes: &[Aabb],
                out: &mut [bool],
            ) {
                drivers::sphere_aabb_pairs_many::<WIDTH>(spheres, boxes, out)
            }

            #[target_feature(enable = $features)]
            pub(in super::super) unsafe fn aabb_aabb_many(
                a: &Aabb,
                boxes: &[Aabb],
                out: &mut [bool],
            ) {
                drivers::aabb_aabb_many::<WIDTH>(a, boxes, out)
            }

            #[target_feature(enable = $features)]
            pub(in super::super) unsafe fn aabb_aabb_pairs_many(
                a: &[Aabb],
                b: &[Aabb],
                out: &mut [bool],
            ) {
                drivers::aabb_aabb_pairs_many::<WIDTH>(a, b, out)
            }
        }
    };
}

backend!(avx2, "avx2", 32 / core::mem::size_of::<Real>());
backend!(
    avx512,
    "avx512f,avx512vl,avx512bw,avx512dq",
    64 / core::mem::size_of::<Real>()
);
