//! The wide bodies instantiated with x86 target features. Each function is `unsafe` only
//! because its caller must have checked the CPU features (`Backend::resolve` does); inside,
//! the vector tokens of `simd.rs` are made once and the kernels of `wide.rs` and `drivers.rs`
//! run on them. A kernel whose `W` is a multiple of the wide register's lane count runs on
//! the wide token, otherwise on the narrow one (AVX2 registers), with any leftover lanes
//! through the scalar formula.

macro_rules! backend {
    ($name:ident, $features:literal, $wide:ident, $narrow:ident) => {
        pub(super) mod $name {
            use super::super::super::geom::{Aabb, Ray, Sphere, Triangle};
            use super::super::super::Real;
            use super::super::lanes::{AabbLanes, SphereLanes, TriangleHitLanes, TriangleLanes};
            use super::super::simd::{Simd, Tokens};
            use super::super::{drivers, wide};

            type Wide = <Real as Tokens>::$wide;
            type Narrow = <Real as Tokens>::$narrow;

            /// Lanes per group in this backend's slice drivers: one wide register.
            const WIDTH: usize = <Wide as Simd>::LANES;

            /// Runs `$body` with the wide token (when `W` fits it) or the narrow one.
            macro_rules! pick {
                ($w:ident, |$s:ident| $body:expr) => {{
                    // SAFETY: every function of this module is `unsafe` with the contract
                    // that the CPU has the features it enables, which include those both
                    // tokens need.
                    let (wide_tok, narrow_tok) =
                        unsafe { (Wide::new_unchecked(), Narrow::new_unchecked()) };
                    if $w % <Wide as Simd>::LANES == 0 {
                        let $s = wide_tok;
                        $body
                    } else {
                        let $s = narrow_tok;
                        $body
                    }
                }};
            }

            /// The wide token alone (the drivers group by `WIDTH`).
            macro_rules! wide_tok {
                () => {
                    // SAFETY: as in `pick!`: the caller guarantees the enabled features.
                    unsafe { Wide::new_unchecked() }
                };
            }
            #[target_feature(enable = $features)]
            pub(in super::super) unsafe fn ray_aabb<const W: usize>(
                ray: &Ray,
                b: &AabbLanes<W>,
                t: &mut [Real; W],
            ) -> u32 {
                pick!(W, |s| wide::ray_aabb(s, ray, b, t))
            }

            #[target_feature(enable = $features)]
            pub(in super::super) unsafe fn ray_triangle<const W: usize>(
                ray: &Ray,
                tr: &TriangleLanes<W>,
                out: &mut TriangleHitLanes<W>,
            ) -> u32 {
                pick!(W, |s| wide::ray_triangle(s, ray, tr, out))
            }

            #[target_feature(enable = $features)]
            pub(in super::super) unsafe fn sphere_aabb<const W: usize>(
                s: &Sphere,
                b: &AabbLanes<W>,
            ) -> u32 {
                pick!(W, |tok| wide::sphere_aabb(tok, s, b))
            }

            #[target_feature(enable = $features)]
            pub(in super::super) unsafe fn sphere_aabb_pairs<const W: usize>(
                s: &SphereLanes<W>,
                b: &AabbLanes<W>,
            ) -> u32 {
                pick!(W, |tok| wide::sphere_aabb_pairs(tok, s, b))
            }

            #[target_feature(enable = $features)]
            pub(in super::super) unsafe fn aabb_aabb<const W: usize>(
                a: &Aabb,
                b: &AabbLanes<W>,
            ) -> u32 {
                pick!(W, |s| wide::aabb_aabb(s, a, b))
            }

            #[target_feature(enable = $features)]
            pub(in super::super) unsafe fn aabb_aabb_pairs<const W: usize>(
                a: &AabbLanes<W>,
                b: &AabbLanes<W>,
            ) -> u32 {
                pick!(W, |s| wide::aabb_aabb_pairs(s, a, b))
            }

            #[target_feature(enable = $features)]
            pub(in super::super) unsafe fn ray_aabb_many(
                ray: &Ray,
                boxes: &[Aabb],
                hit: &mut [bool],
                t: &mut [Real],
            ) {
                drivers::ray_aabb_many::<Wide, WIDTH>(wide_tok!(), ray, boxes, hit, t)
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
                drivers::ray_triangle_many::<Wide, WIDTH>(wide_tok!(), ray, tris, hit, t, u, v)
            }

            #[target_feature(enable = $features)]
            pub(in super::super) unsafe fn sphere_aabb_many(
                s: &Sphere,
                boxes: &[Aabb],
                out: &mut [bool],
            ) {
                drivers::sphere_aabb_many::<Wide, WIDTH>(wide_tok!(), s, boxes, out)
            }

            #[target_feature(enable = $features)]
            pub(in super::super) unsafe fn sphere_aabb_pairs_many(
                spheres: &[Sphere],
                boxes: &[Aabb],
                out: &mut [bool],
            ) {
                drivers::sphere_aabb_pairs_many::<Wide, WIDTH>(wide_tok!(), spheres, boxes, out)
            }

            #[target_feature(enable = $features)]
            pub(in super::super) unsafe fn aabb_aabb_many(
                a: &Aabb,
                boxes: &[Aabb],
                out: &mut [bool],
            ) {
                drivers::aabb_aabb_many::<Wide, WIDTH>(wide_tok!(), a, boxes, out)
            }

            #[target_feature(enable = $features)]
            pub(in super::super) unsafe fn aabb_aabb_pairs_rows(
                a_min: &[Real],
                a_max: &[Real],
                b_min: &[Real],
                b_max: &[Real],
                out: &mut [bool],
            ) -> bool {
                drivers::aabb_aabb_pairs_rows::<Wide>(wide_tok!(), a_min, a_max, b_min, b_max, out)
            }

            #[target_feature(enable = $features)]
            pub(in super::super) unsafe fn aabb_aabb_rows(
                a: &Aabb,
                b_min: &[Real],
                b_max: &[Real],
                out: &mut [bool],
            ) -> bool {
                drivers::aabb_aabb_rows::<Wide>(wide_tok!(), a, b_min, b_max, out)
            }

            #[target_feature(enable = $features)]
            pub(in super::super) unsafe fn ray_aabb_rows(
                ray: &Ray,
                box_min: &[Real],
                box_max: &[Real],
                hit: &mut [bool],
                t: &mut [Real],
            ) -> bool {
                drivers::ray_aabb_rows::<Wide>(wide_tok!(), ray, box_min, box_max, hit, t)
            }

            #[target_feature(enable = $features)]
            pub(in super::super) unsafe fn aabb_aabb_pairs_many(
                a: &[Aabb],
                b: &[Aabb],
                out: &mut [bool],
            ) {
                drivers::aabb_aabb_pairs_many::<Wide, WIDTH>(wide_tok!(), a, b, out)
            }
        }
    };
}

backend!(avx2, "avx2", Avx2, Avx2);
backend!(
    avx512,
    "avx512f,avx512vl,avx512bw,avx512dq,avx2",
    Avx512,
    Avx2
);
