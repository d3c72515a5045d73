//! A thin vector layer over `std::arch` for the wide kernels: one zero-sized *token* type per
//! instruction set and precision. A token can only be made by `new_unchecked`, whose caller
//! promises that the CPU has the features, so the safe methods below may call the
//! intrinsics. Each method is one instruction with the semantics the scalar formula uses:
//!
//! - `min(a, b)` is `MINPS/MINPD(a, b)` = `if a < b { a } else { b }` (NaN → `b`), and
//!   `max(a, b)` is `if a > b { a } else { b }`: exactly [`super::scalar`]'s selects;
//! - comparisons are IEEE ordered and quiet (`<`, `<=`, `>=` are false on NaN), `ne` is
//!   unordered (`a != b` is true on NaN), `ord` is "neither is NaN": Rust's own operators;
//! - `neg` flips the sign bit (Rust's unary minus) and `abs` clears it.
//!
//! The methods are `#[inline(always)]` and only reached from the `#[target_feature]`
//! functions of `x86.rs`, where they compile to single instructions.

use core::arch::x86_64::*;

/// The vector operations the wide kernels need, on `LANES` values of type `E`.
pub(super) trait Simd: Copy {
    /// The scalar type (`f32` or `f64`).
    type E: Copy;
    /// A vector of `LANES` scalars.
    type V: Copy;
    /// A lane mask (a vector of all-ones/all-zeros lanes, or an AVX-512 mask register).
    type M: Copy;
    /// Lanes per vector.
    const LANES: usize;

    /// The token.
    ///
    /// # Safety
    /// The CPU must support the features this type's intrinsics need (see each type).
    unsafe fn new_unchecked() -> Self;

    fn splat(self, x: Self::E) -> Self::V;
    /// Loads `src[at..at + LANES]`; lanes past the end of `src` read as NaN (never hit).
    fn load(self, src: &[Self::E], at: usize) -> Self::V;
    /// Stores into `dst[at..at + LANES]`; does nothing if that range is out of bounds.
    fn store(self, dst: &mut [Self::E], at: usize, v: Self::V);
    fn add(self, a: Self::V, b: Self::V) -> Self::V;
    fn sub(self, a: Self::V, b: Self::V) -> Self::V;
    fn mul(self, a: Self::V, b: Self::V) -> Self::V;
    fn div(self, a: Self::V, b: Self::V) -> Self::V;
    /// `if a < b { a } else { b }` per lane.
    fn min(self, a: Self::V, b: Self::V) -> Self::V;
    /// `if a > b { a } else { b }` per lane.
    fn max(self, a: Self::V, b: Self::V) -> Self::V;
    fn abs(self, a: Self::V) -> Self::V;
    fn neg(self, a: Self::V) -> Self::V;
    fn lt(self, a: Self::V, b: Self::V) -> Self::M;
    fn le(self, a: Self::V, b: Self::V) -> Self::M;
    fn ge(self, a: Self::V, b: Self::V) -> Self::M;
    fn ne(self, a: Self::V, b: Self::V) -> Self::M;
    fn ord(self, a: Self::V, b: Self::V) -> Self::M;
    fn and(self, a: Self::M, b: Self::M) -> Self::M;
    fn all(self) -> Self::M;
    /// `if m { a } else { b }` per lane.
    fn select(self, m: Self::M, a: Self::V, b: Self::V) -> Self::V;
    /// Bit `l` set when lane `l` of `m` is set.
    fn bits(self, m: Self::M) -> u32;

    /// A vector of `LANES` byte offsets for [`Simd::gather`].
    type I: Copy;
    /// Lane `k` holds `k · stride + offset` (bytes). Both must fit an `i32` with
    /// `LANES · stride`.
    fn offsets(self, stride: usize, offset: usize) -> Self::I;
    /// Lane `k` = the `E` at byte `idx[k]` from `base` (the hardware gather).
    ///
    /// # Safety
    /// For every lane `k`, `base + idx[k]` must point to an initialized, aligned `E` inside
    /// the allocation `base` points into.
    unsafe fn gather(self, base: *const u8, idx: Self::I) -> Self::V;

    /// Rows `row .. row + LANES` of a flat array of 3-element rows (row `r` is
    /// `src[3r .. 3r + 3]`, the layout of a C-contiguous `(N, 3)` array) as the three column
    /// vectors `[x, y, z]`: lane `k` of column `c` is `src[3(row + k) + c]`. All lanes NaN
    /// (never a hit) when those rows are not all inside `src`.
    ///
    /// The default gathers each column with the hardware gather; tokens with a cheaper
    /// in-register transpose override it. Every version returns the same values.
    #[inline(always)]
    fn load_rows3(self, src: &[Self::E], row: usize) -> [Self::V; 3] {
        let rows = row
            .checked_mul(3)
            .and_then(|a| Some((a, a.checked_add(3 * Self::LANES)?)))
            .and_then(|(a, b)| src.get(a..b));
        match rows {
            Some(r) => {
                let size = core::mem::size_of::<Self::E>();
                let base = r.as_ptr().cast::<u8>();
                core::array::from_fn(|c| {
                    // SAFETY: lane `k` reads element `3k + c < 3 · LANES` of `r`, an
                    // initialized, aligned `E` of the slice.
                    unsafe { self.gather(base, self.offsets(3 * size, c * size)) }
                })
            }
            // `load` past the end of an empty slice is the all-NaN vector.
            None => [self.load(&[], 0); 3],
        }
    }

    /// Transposes `LANES` consecutive rows of 8 `E`s at `base` (the `f32` layout of `Aabb`
    /// and `Sphere`: two `Vec3A`, or a `Vec3A` and a scalar) into the 8 column vectors,
    /// reading only the row elements set in `fields` (bit `j` = element `j`; the other
    /// columns come back zero or unspecified). `None` when the token has no fast transpose
    /// (the caller then gathers).
    ///
    /// # Safety
    /// `base` must point to `LANES · 8` elements of one allocation, of which every element
    /// at a `fields` position of its row is an initialized `E`.
    unsafe fn transpose8(self, base: *const Self::E, fields: u8) -> Option<[Self::V; 8]> {
        let _ = (base, fields);
        None
    }
}

/// `[k · stride + offset; N]` as `i32` (saturating, so no overflow panic is reachable; the
/// callers pass struct sizes and field offsets, far below `i32::MAX / 16`).
#[inline(always)]
fn offset_table<const N: usize>(stride: usize, offset: usize) -> [i32; N] {
    core::array::from_fn(|k| {
        let v = k.saturating_mul(stride).saturating_add(offset);
        i32::try_from(v).unwrap_or(i32::MAX)
    })
}

/// Implements [`Simd`] for an AVX-512 token (`__m512`/`__m512d` with a `k` mask).
macro_rules! avx512_impl {
    ($tok:ident, $e:ty, $v:ty, $m:ty, $lanes:expr, $sfx:ident, $i:ty $(, $extra:item)*) => {
        /// AVX-512 token. Needs avx512f, avx512vl, avx512bw, avx512dq (and avx2).
        #[derive(Clone, Copy)]
        pub(super) struct $tok(());

        impl Simd for $tok {
            type E = $e;
            type V = $v;
            type M = $m;
            const LANES: usize = $lanes;

            unsafe fn new_unchecked() -> Self {
                Self(())
            }

            #[inline(always)]
            fn splat(self, x: $e) -> $v {
                paste_op!($sfx, set1, x)
            }
            #[inline(always)]
            fn load(self, src: &[$e], at: usize) -> $v {
                match src.get(at..at + $lanes) {
                    // SAFETY: the token proves avx512f; `s` holds LANES readable values.
                    Some(s) => unsafe { paste_op!($sfx, loadu, s.as_ptr()) },
                    None => self.splat(<$e>::NAN),
                }
            }
            #[inline(always)]
            fn store(self, dst: &mut [$e], at: usize, v: $v) {
                if let Some(d) = dst.get_mut(at..at + $lanes) {
                    // SAFETY: the token proves avx512f; `d` holds LANES writable values.
                    unsafe { paste_op!($sfx, storeu, d.as_mut_ptr(), v) }
                }
            }
            #[inline(always)]
            fn add(self, a: $v, b: $v) -> $v {
                paste_op!($sfx, add, a, b)
            }
            #[inline(always)]
            fn sub(self, a: $v, b: $v) -> $v {
                paste_op!($sfx, sub, a, b)
            }
            #[inline(always)]
            fn mul(self, a: $v, b: $v) -> $v {
                paste_op!($sfx, mul, a, b)
            }
            #[inline(always)]
            fn div(self, a: $v, b: $v) -> $v {
                paste_op!($sfx, div, a, b)
            }
            #[inline(always)]
            fn min(self, a: $v, b: $v) -> $v {
                paste_op!($sfx, min, a, b)
            }
            #[inline(always)]
            fn max(self, a: $v, b: $v) -> $v {
                paste_op!($sfx, max, a, b)
            }
            #[inline(always)]
            fn abs(self, a: $v) -> $v {
                paste_op!($sfx, abs, a)
            }
            #[inline(always)]
            fn neg(self, a: $v) -> $v {
                let sign = self.splat(-0.0);
                paste_op!($sfx, xor, a, sign)
            }
            #[inline(always)]
            fn lt(self, a: $v, b: $v) -> $m {
                paste_op!($sfx, cmp_mask, _CMP_LT_OQ, a, b)
            }
            #[inline(always)]
            fn le(self, a: $v, b: $v) -> $m {
                paste_op!($sfx, cmp_mask, _CMP_LE_OQ, a, b)
            }
            #[inline(always)]
            fn ge(self, a: $v, b: $v) -> $m {
                paste_op!($sfx, cmp_mask, _CMP_GE_OQ, a, b)
            }
            #[inline(always)]
            fn ne(self, a: $v, b: $v) -> $m {
                paste_op!($sfx, cmp_mask, _CMP_NEQ_UQ, a, b)
            }
            #[inline(always)]
            fn ord(self, a: $v, b: $v) -> $m {
                paste_op!($sfx, cmp_mask, _CMP_ORD_Q, a, b)
            }
            #[inline(always)]
            fn and(self, a: $m, b: $m) -> $m {
                a & b
            }
            #[inline(always)]
            fn all(self) -> $m {
                <$m>::MAX
            }
            #[inline(always)]
            fn select(self, m: $m, a: $v, b: $v) -> $v {
                paste_op!($sfx, blend, m, b, a)
            }
            #[inline(always)]
            fn bits(self, m: $m) -> u32 {
                m as u32
            }

            type I = $i;
            #[inline(always)]
            fn offsets(self, stride: usize, offset: usize) -> $i {
                let t = offset_table::<$lanes>(stride, offset);
                // SAFETY: the token proves avx512f; `t` holds `LANES` i32 (the size of `$i`).
                unsafe { core::ptr::read_unaligned(t.as_ptr().cast::<$i>()) }
            }
            #[inline(always)]
            unsafe fn gather(self, base: *const u8, idx: $i) -> $v {
                // SAFETY: the caller guarantees every `base + idx[k]` is a readable `E`; the
                // token proves avx512f.
                unsafe { paste_op!($sfx, gather, base, idx) }
            }
            $($extra)*
        }
    };
}

/// Implements [`Simd`] for an AVX2 token (`__m256`/`__m256d`, masks as vectors).
macro_rules! avx2_impl {
    ($tok:ident, $e:ty, $v:ty, $lanes:expr, $sfx:ident, $i:ty $(, $extra:item)*) => {
        /// AVX2 token. Needs avx2.
        #[derive(Clone, Copy)]
        pub(super) struct $tok(());

        impl Simd for $tok {
            type E = $e;
            type V = $v;
            type M = $v;
            const LANES: usize = $lanes;

            unsafe fn new_unchecked() -> Self {
                Self(())
            }

            #[inline(always)]
            fn splat(self, x: $e) -> $v {
                paste_op!($sfx, set1, x)
            }
            #[inline(always)]
            fn load(self, src: &[$e], at: usize) -> $v {
                match src.get(at..at + $lanes) {
                    // SAFETY: the token proves avx2; `s` holds LANES readable values.
                    Some(s) => unsafe { paste_op!($sfx, loadu, s.as_ptr()) },
                    None => self.splat(<$e>::NAN),
                }
            }
            #[inline(always)]
            fn store(self, dst: &mut [$e], at: usize, v: $v) {
                if let Some(d) = dst.get_mut(at..at + $lanes) {
                    // SAFETY: the token proves avx2; `d` holds LANES writable values.
                    unsafe { paste_op!($sfx, storeu, d.as_mut_ptr(), v) }
                }
            }
            #[inline(always)]
            fn add(self, a: $v, b: $v) -> $v {
                paste_op!($sfx, add, a, b)
            }
            #[inline(always)]
            fn sub(self, a: $v, b: $v) -> $v {
                paste_op!($sfx, sub, a, b)
            }
            #[inline(always)]
            fn mul(self, a: $v, b: $v) -> $v {
                paste_op!($sfx, mul, a, b)
            }
            #[inline(always)]
            fn div(self, a: $v, b: $v) -> $v {
                paste_op!($sfx, div, a, b)
            }
            #[inline(always)]
            fn min(self, a: $v, b: $v) -> $v {
                paste_op!($sfx, min, a, b)
            }
            #[inline(always)]
            fn max(self, a: $v, b: $v) -> $v {
                paste_op!($sfx, max, a, b)
            }
            #[inline(always)]
            fn abs(self, a: $v) -> $v {
                let sign = self.splat(-0.0);
                paste_op!($sfx, andnot, sign, a)
            }
            #[inline(always)]
            fn neg(self, a: $v) -> $v {
                let sign = self.splat(-0.0);
                paste_op!($sfx, xor, a, sign)
            }
            #[inline(always)]
            fn lt(self, a: $v, b: $v) -> $v {
                paste_op!($sfx, cmp, _CMP_LT_OQ, a, b)
            }
            #[inline(always)]
            fn le(self, a: $v, b: $v) -> $v {
                paste_op!($sfx, cmp, _CMP_LE_OQ, a, b)
            }
            #[inline(always)]
            fn ge(self, a: $v, b: $v) -> $v {
                paste_op!($sfx, cmp, _CMP_GE_OQ, a, b)
            }
            #[inline(always)]
            fn ne(self, a: $v, b: $v) -> $v {
                paste_op!($sfx, cmp, _CMP_NEQ_UQ, a, b)
            }
            #[inline(always)]
            fn ord(self, a: $v, b: $v) -> $v {
                paste_op!($sfx, cmp, _CMP_ORD_Q, a, b)
            }
            #[inline(always)]
            fn and(self, a: $v, b: $v) -> $v {
                paste_op!($sfx, and, a, b)
            }
            #[inline(always)]
            fn all(self) -> $v {
                let z = self.splat(0.0);
                paste_op!($sfx, cmp, _CMP_EQ_OQ, z, z)
            }
            #[inline(always)]
            fn select(self, m: $v, a: $v, b: $v) -> $v {
                paste_op!($sfx, blendv, b, a, m)
            }
            #[inline(always)]
            fn bits(self, m: $v) -> u32 {
                paste_op!($sfx, movemask, m) as u32
            }

            type I = $i;
            #[inline(always)]
            fn offsets(self, stride: usize, offset: usize) -> $i {
                let t = offset_table::<$lanes>(stride, offset);
                // SAFETY: `t` holds `LANES` i32, the size of `$i` (an integer vector).
                unsafe { core::ptr::read_unaligned(t.as_ptr().cast::<$i>()) }
            }
            #[inline(always)]
            unsafe fn gather(self, base: *const u8, idx: $i) -> $v {
                // SAFETY: the caller guarantees every `base + idx[k]` is a readable `E`; the
                // token proves avx2.
                unsafe { paste_op!($sfx, gather, base, idx) }
            }
            $($extra)*
        }
    };
}

/// One intrinsic per (suffix, operation), each call in its own `unsafe` block.
macro_rules! paste_op {
    // ---- AVX-512, f32 ----
    (ps512, set1, $x:expr) => {
        sf!(_mm512_set1_ps($x))
    };
    (ps512, loadu, $p:expr) => {
        _mm512_loadu_ps($p)
    };
    (ps512, storeu, $p:expr, $v:expr) => {
        _mm512_storeu_ps($p, $v)
    };
    (ps512, add, $a:expr, $b:expr) => {
        sf!(_mm512_add_ps($a, $b))
    };
    (ps512, sub, $a:expr, $b:expr) => {
        sf!(_mm512_sub_ps($a, $b))
    };
    (ps512, mul, $a:expr, $b:expr) => {
        sf!(_mm512_mul_ps($a, $b))
    };
    (ps512, div, $a:expr, $b:expr) => {
        sf!(_mm512_div_ps($a, $b))
    };
    (ps512, min, $a:expr, $b:expr) => {
        sf!(_mm512_min_ps($a, $b))
    };
    (ps512, max, $a:expr, $b:expr) => {
        sf!(_mm512_max_ps($a, $b))
    };
    (ps512, abs, $a:expr) => {
        sf!(_mm512_abs_ps($a))
    };
    (ps512, xor, $a:expr, $b:expr) => {
        sf!(_mm512_xor_ps($a, $b))
    };
    (ps512, cmp_mask, $p:ident, $a:expr, $b:expr) => {
        sf!(_mm512_cmp_ps_mask::<$p>($a, $b))
    };
    (ps512, blend, $m:expr, $a:expr, $b:expr) => {
        sf!(_mm512_mask_blend_ps($m, $a, $b))
    };
    (ps512, gather, $p:expr, $i:expr) => {
        _mm512_i32gather_ps::<1>($i, $p.cast::<f32>())
    };
    // ---- AVX-512, f64 ----
    (pd512, set1, $x:expr) => {
        sf!(_mm512_set1_pd($x))
    };
    (pd512, loadu, $p:expr) => {
        _mm512_loadu_pd($p)
    };
    (pd512, storeu, $p:expr, $v:expr) => {
        _mm512_storeu_pd($p, $v)
    };
    (pd512, add, $a:expr, $b:expr) => {
        sf!(_mm512_add_pd($a, $b))
    };
    (pd512, sub, $a:expr, $b:expr) => {
        sf!(_mm512_sub_pd($a, $b))
    };
    (pd512, mul, $a:expr, $b:expr) => {
        sf!(_mm512_mul_pd($a, $b))
    };
    (pd512, div, $a:expr, $b:expr) => {
        sf!(_mm512_div_pd($a, $b))
    };
    (pd512, min, $a:expr, $b:expr) => {
        sf!(_mm512_min_pd($a, $b))
    };
    (pd512, max, $a:expr, $b:expr) => {
        sf!(_mm512_max_pd($a, $b))
    };
    (pd512, abs, $a:expr) => {
        sf!(_mm512_abs_pd($a))
    };
    (pd512, xor, $a:expr, $b:expr) => {
        sf!(_mm512_xor_pd($a, $b))
    };
    (pd512, cmp_mask, $p:ident, $a:expr, $b:expr) => {
        sf!(_mm512_cmp_pd_mask::<$p>($a, $b))
    };
    (pd512, blend, $m:expr, $a:expr, $b:expr) => {
        sf!(_mm512_mask_blend_pd($m, $a, $b))
    };
    (pd512, gather, $p:expr, $i:expr) => {
        _mm512_i32gather_pd::<1>($i, $p.cast::<f64>())
    };
    // ---- AVX2, f32 ----
    (ps256, set1, $x:expr) => {
        sf!(_mm256_set1_ps($x))
    };
    (ps256, loadu, $p:expr) => {
        _mm256_loadu_ps($p)
    };
    (ps256, storeu, $p:expr, $v:expr) => {
        _mm256_storeu_ps($p, $v)
    };
    (ps256, add, $a:expr, $b:expr) => {
        sf!(_mm256_add_ps($a, $b))
    };
    (ps256, sub, $a:expr, $b:expr) => {
        sf!(_mm256_sub_ps($a, $b))
    };
    (ps256, mul, $a:expr, $b:expr) => {
        sf!(_mm256_mul_ps($a, $b))
    };
    (ps256, div, $a:expr, $b:expr) => {
        sf!(_mm256_div_ps($a, $b))
    };
    (ps256, min, $a:expr, $b:expr) => {
        sf!(_mm256_min_ps($a, $b))
    };
    (ps256, max, $a:expr, $b:expr) => {
        sf!(_mm256_max_ps($a, $b))
    };
    (ps256, andnot, $a:expr, $b:expr) => {
        sf!(_mm256_andnot_ps($a, $b))
    };
    (ps256, xor, $a:expr, $b:expr) => {
        sf!(_mm256_xor_ps($a, $b))
    };
    (ps256, and, $a:expr, $b:expr) => {
        sf!(_mm256_and_ps($a, $b))
    };
    (ps256, cmp, $p:ident, $a:expr, $b:expr) => {
        sf!(_mm256_cmp_ps::<$p>($a, $b))
    };
    (ps256, blendv, $a:expr, $b:expr, $m:expr) => {
        sf!(_mm256_blendv_ps($a, $b, $m))
    };
    (ps256, movemask, $m:expr) => {
        sf!(_mm256_movemask_ps($m))
    };
    (ps256, gather, $p:expr, $i:expr) => {
        _mm256_i32gather_ps::<1>($p.cast::<f32>(), $i)
    };
    // ---- AVX2, f64 ----
    (pd256, set1, $x:expr) => {
        sf!(_mm256_set1_pd($x))
    };
    (pd256, loadu, $p:expr) => {
        _mm256_loadu_pd($p)
    };
    (pd256, storeu, $p:expr, $v:expr) => {
        _mm256_storeu_pd($p, $v)
    };
    (pd256, add, $a:expr, $b:expr) => {
        sf!(_mm256_add_pd($a, $b))
    };
    (pd256, sub, $a:expr, $b:expr) => {
        sf!(_mm256_sub_pd($a, $b))
    };
    (pd256, mul, $a:expr, $b:expr) => {
        sf!(_mm256_mul_pd($a, $b))
    };
    (pd256, div, $a:expr, $b:expr) => {
        sf!(_mm256_div_pd($a, $b))
    };
    (pd256, min, $a:expr, $b:expr) => {
        sf!(_mm256_min_pd($a, $b))
    };
    (pd256, max, $a:expr, $b:expr) => {
        sf!(_mm256_max_pd($a, $b))
    };
    (pd256, andnot, $a:expr, $b:expr) => {
        sf!(_mm256_andnot_pd($a, $b))
    };
    (pd256, xor, $a:expr, $b:expr) => {
        sf!(_mm256_xor_pd($a, $b))
    };
    (pd256, and, $a:expr, $b:expr) => {
        sf!(_mm256_and_pd($a, $b))
    };
    (pd256, cmp, $p:ident, $a:expr, $b:expr) => {
        sf!(_mm256_cmp_pd::<$p>($a, $b))
    };
    (pd256, blendv, $a:expr, $b:expr, $m:expr) => {
        sf!(_mm256_blendv_pd($a, $b, $m))
    };
    (pd256, movemask, $m:expr) => {
        sf!(_mm256_movemask_pd($m))
    };
    (pd256, gather, $p:expr, $i:expr) => {
        _mm256_i32gather_pd::<1>($p.cast::<f64>(), $i)
    };
}

/// A value-only intrinsic call (no pointers) made from a token method.
macro_rules! sf {
    ($call:expr) => {
        // SAFETY: this expression is a register-only intrinsic called from a method of a
        // token type; a token exists only when its `new_unchecked` caller has established
        // that the CPU has the required features.
        unsafe { $call }
    };
}

avx512_impl!(
    Avx512Ps,
    f32,
    __m512,
    __mmask16,
    16,
    ps512,
    __m512i,
    #[inline(always)]
    unsafe fn transpose8(self, base: *const f32, fields: u8) -> Option<[__m512; 8]> {
        // Stage 1: each pair of loaded vectors (4 rows) splits into the rows' low halves
        // (elements 0-3) and high halves (4-7), row-major. Stage 2: two such 4×4 blocks
        // (8 rows) give two fields × 8 rows. Stage 3: two of those (16 rows) give one field
        // × 16 rows per output. 24 two-source permutes for all 8 columns.
        let k = (fields as u16) | ((fields as u16) << 8);
        let mut x = [self.splat(0.0); 8];
        for (v, xv) in x.iter_mut().enumerate() {
            // SAFETY: vector `v` is elements `16v .. 16v + 16` of the `16 · 8` at `base`;
            // the mask keeps only `fields` positions, which the caller guarantees are
            // initialized; the token proves avx512f.
            *xv = unsafe { _mm512_maskz_loadu_ps(k, base.wrapping_add(16 * v)) };
        }
        let lo4: [i32; 16] = [0, 1, 2, 3, 8, 9, 10, 11, 16, 17, 18, 19, 24, 25, 26, 27];
        let hi4: [i32; 16] = core::array::from_fn(|j| lo4[j] + 4);
        let (lo4, hi4) = (idx16(lo4), idx16(hi4));
        let mut halves = [[self.splat(0.0); 4]; 2];
        for q in 0..4 {
            halves[0][q] = sf!(_mm512_permutex2var_ps(x[2 * q], lo4, x[2 * q + 1]));
            if fields & 0xF0 != 0 {
                halves[1][q] = sf!(_mm512_permutex2var_ps(x[2 * q], hi4, x[2 * q + 1]));
            }
        }
        let first8 = idx16(core::array::from_fn(|j| {
            if j < 8 {
                j as i32
            } else {
                j as i32 + 8
            }
        }));
        let last8 = idx16(core::array::from_fn(|j| {
            if j < 8 {
                j as i32 + 8
            } else {
                j as i32 + 16
            }
        }));
        let mut cols = [self.splat(0.0); 8];
        for (h, src) in halves.iter().enumerate() {
            for fa in [0usize, 2] {
                if (fields >> (4 * h + fa)) & 0b11 == 0 {
                    continue;
                }
                // Lane j < 8: row j, field fa; lane j ≥ 8: row j − 8, field fa + 1.
                let pair = idx16(core::array::from_fn(|j| {
                    let r = j % 8;
                    let f = fa + j / 8;
                    ((r / 4) * 16 + (r % 4) * 4 + f) as i32
                }));
                let c0 = sf!(_mm512_permutex2var_ps(src[0], pair, src[1]));
                let c1 = sf!(_mm512_permutex2var_ps(src[2], pair, src[3]));
                cols[4 * h + fa] = sf!(_mm512_permutex2var_ps(c0, first8, c1));
                cols[4 * h + fa + 1] = sf!(_mm512_permutex2var_ps(c0, last8, c1));
            }
        }
        Some(cols)
    },
    #[inline(always)]
    fn load_rows3(self, src: &[f32], row: usize) -> [__m512; 3] {
        let rows = row
            .checked_mul(3)
            .and_then(|a| Some((a, a.checked_add(48)?)))
            .and_then(|(a, b)| src.get(a..b));
        let Some(r) = rows else {
            return [self.splat(f32::NAN); 3];
        };
        // SAFETY: `r` holds 48 readable f32, three vectors of 16; the token proves avx512f.
        let v = unsafe {
            [
                _mm512_loadu_ps(r.as_ptr()),
                _mm512_loadu_ps(r.as_ptr().wrapping_add(16)),
                _mm512_loadu_ps(r.as_ptr().wrapping_add(32)),
            ]
        };
        core::array::from_fn(|c| {
            // Element `3k + c` of the 48: first from `v[0] | v[1]` (indices < 32), then the
            // rest from `v[2]` (index 16 + i of the second permute's second source).
            let first = idx16(core::array::from_fn(|k| ((3 * k + c) % 32) as i32));
            let second = idx16(core::array::from_fn(|k| {
                let e = 3 * k + c;
                if e < 32 {
                    k as i32
                } else {
                    (16 + e - 32) as i32
                }
            }));
            let t = sf!(_mm512_permutex2var_ps(v[0], first, v[1]));
            sf!(_mm512_permutex2var_ps(t, second, v[2]))
        })
    }
);

/// Sixteen `i32` as a permute index vector.
#[inline(always)]
fn idx16(t: [i32; 16]) -> __m512i {
    // SAFETY: `t` is 16 i32, the size of `__m512i` (a plain integer vector).
    unsafe { core::ptr::read_unaligned(t.as_ptr().cast::<__m512i>()) }
}
avx512_impl!(Avx512Pd, f64, __m512d, __mmask8, 8, pd512, __m256i);
avx2_impl!(
    Avx2Ps,
    f32,
    __m256,
    8,
    ps256,
    __m256i,
    #[inline(always)]
    fn load_rows3(self, src: &[f32], row: usize) -> [__m256; 3] {
        let rows = row
            .checked_mul(3)
            .and_then(|a| Some((a, a.checked_add(24)?)))
            .and_then(|(a, b)| src.get(a..b));
        let Some(r) = rows else {
            return [self.splat(f32::NAN); 3];
        };
        let p = r.as_ptr();
        // The 24 floats as six 4-float quarters q0..q5; q0|q3, q1|q4, q2|q5 put rows 0-3 in
        // the low 128-bit half and rows 4-7 in the high half, where each half is the 4×3
        // transpose of four rows.
        // SAFETY: `r` holds 24 readable f32 (quarters at 0, 4, .., 20); the token proves avx2
        // (which includes avx).
        let (m03, m14, m25) = unsafe {
            (
                _mm256_insertf128_ps::<1>(
                    _mm256_castps128_ps256(_mm_loadu_ps(p)),
                    _mm_loadu_ps(p.wrapping_add(12)),
                ),
                _mm256_insertf128_ps::<1>(
                    _mm256_castps128_ps256(_mm_loadu_ps(p.wrapping_add(4))),
                    _mm_loadu_ps(p.wrapping_add(16)),
                ),
                _mm256_insertf128_ps::<1>(
                    _mm256_castps128_ps256(_mm_loadu_ps(p.wrapping_add(8))),
                    _mm_loadu_ps(p.wrapping_add(20)),
                ),
            )
        };
        // Per half, with rows a b c d: m03 = ax ay az bx, m14 = by bz cx cy, m25 = cz dx dy dz.
        let xy = sf!(_mm256_shuffle_ps::<0b10_01_11_10>(m14, m25)); // cx cy dx dy
        let yz = sf!(_mm256_shuffle_ps::<0b01_00_10_01>(m03, m14)); // ay az by bz
        let x = sf!(_mm256_shuffle_ps::<0b10_00_11_00>(m03, xy)); // ax bx cx dx
        let y = sf!(_mm256_shuffle_ps::<0b11_01_10_00>(yz, xy)); // ay by cy dy
        let z = sf!(_mm256_shuffle_ps::<0b11_00_11_01>(yz, m25)); // az bz cz dz
        [x, y, z]
    }
);
avx2_impl!(Avx2Pd, f64, __m256d, 4, pd256, __m128i);

/// The tokens of each precision.
pub(super) trait Tokens: Sized {
    /// One AVX-512 register of this type.
    type Avx512: Simd<E = Self>;
    /// One AVX2 register of this type.
    type Avx2: Simd<E = Self>;
}

impl Tokens for f32 {
    type Avx512 = Avx512Ps;
    type Avx2 = Avx2Ps;
}

impl Tokens for f64 {
    type Avx512 = Avx512Pd;
    type Avx2 = Avx2Pd;
}
