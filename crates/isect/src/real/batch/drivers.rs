//! Wide bodies of the slice drivers: groups of `W` array-of-structures inputs are gathered
//! into lanes with the hardware gather (one instruction per coordinate and group, reading
//! only the fields, never struct padding), run through the wide kernel, and the mask is
//! spread back into the output slices (an 8-lane table copy per byte of mask). A short tail
//! is run as one padded group. `#[inline(always)]`, so the whole loop is compiled inside the
//! caller's `#[target_feature]` function.
//!
//! Measured alternatives (AVX-512, `f32`, in-cache): LLVM's scalar-insert transpose of
//! `AabbLanes::gather` was about 2× slower; a generic full-width load + two-source permute
//! transpose was no faster than the gather (register pressure from its index tables).

use super::super::geom::{Aabb, Ray, Sphere, Triangle};
use super::super::{Real, Vec3};
use super::lanes::{AabbLanes, SphereLanes, TriangleHitLanes, TriangleLanes};
use super::scalar::{aabb_aabb_raw, box_valid, ray_aabb_raw, row3};
use super::simd::Simd;
use super::wide;

/// `SPREAD[b][i]` is bit `i` of `b`: eight lanes of a mask as `bool`s in one 8-byte copy.
const SPREAD: [[bool; 8]; 256] = {
    let mut t = [[false; 8]; 256];
    let mut b = 0;
    while b < 256 {
        let mut i = 0;
        while i < 8 {
            t[b][i] = (b >> i) & 1 != 0;
            i += 1;
        }
        b += 1;
    }
    t
};

/// Writes bit `l` of `bits` into `out[l]` for every `l < out.len()` (`out.len() ≤ 32`).
#[inline(always)]
fn unpack(bits: u32, out: &mut [bool]) {
    let mut chunks = out.chunks_exact_mut(8);
    let mut k = 0;
    for ch in &mut chunks {
        if let Ok(ch) = <&mut [bool; 8]>::try_from(ch) {
            *ch = SPREAD[((bits >> k) & 0xFF) as usize];
        }
        k += 8;
    }
    for (l, o) in chunks.into_remainder().iter_mut().enumerate() {
        *o = (bits >> (k + l)) & 1 != 0;
    }
}

/// Byte offset of `field` inside `base` (a reference into `base`).
#[inline(always)]
fn byte_offset<T, F>(base: &T, field: &F) -> usize {
    (field as *const F as usize).wrapping_sub(base as *const T as usize)
}

/// Gather offsets of the three coordinates of a `Vec3` field of a `T` slice element.
#[inline(always)]
fn vec_offsets<S: Simd<E = Real>, T>(s: S, probe: &T, v: &Vec3) -> [S::I; 3] {
    let stride = core::mem::size_of::<T>();
    [
        s.offsets(stride, byte_offset(probe, &v.x)),
        s.offsets(stride, byte_offset(probe, &v.y)),
        s.offsets(stride, byte_offset(probe, &v.z)),
    ]
}

/// Gathers the three coordinates at `idx` of a group of `S::LANES` elements into `dst`.
///
/// # Safety
/// `base` must point to `S::LANES` consecutive initialized elements whose layout `idx` was
/// made from (by [`vec_offsets`] with the same element type).
#[inline(always)]
unsafe fn gather3<S: Simd<E = Real>, const W: usize>(
    s: S,
    base: *const u8,
    idx: &[S::I; 3],
    dst: &mut [[Real; W]; 3],
) {
    for (d, &i) in dst.iter_mut().zip(idx) {
        // SAFETY: forwarded from the caller: every lane offset addresses one coordinate of
        // one of the `S::LANES` elements at `base`.
        s.store(d, 0, unsafe { s.gather(base, i) });
    }
}

/// Gather offsets of an `Aabb`.
struct AabbIdx<S: Simd> {
    min: [S::I; 3],
    max: [S::I; 3],
    /// The box is 8 `Real`s with the corners at elements 0-2 and 4-6 (`f32`): transposable.
    rows8: bool,
}

impl<S: Simd<E = Real>> AabbIdx<S> {
    #[inline(always)]
    fn new(s: S) -> Self {
        let p = Aabb {
            min: Vec3::ZERO,
            max: Vec3::ZERO,
        };
        let at = |f: &Real| byte_offset(&p, f) / core::mem::size_of::<Real>();
        let rows8 = core::mem::size_of::<Aabb>() == 8 * core::mem::size_of::<Real>()
            && [at(&p.min.x), at(&p.min.y), at(&p.min.z)] == [0, 1, 2]
            && [at(&p.max.x), at(&p.max.y), at(&p.max.z)] == [4, 5, 6];
        Self {
            min: vec_offsets(s, &p, &p.min),
            max: vec_offsets(s, &p, &p.max),
            rows8,
        }
    }

    /// The lanes of a group (hardware gather when `W` is one register).
    #[inline(always)]
    fn lanes<const W: usize>(&self, s: S, g: &[Aabb; W]) -> AabbLanes<W> {
        if W != S::LANES {
            return AabbLanes::gather(g);
        }
        let mut out = AabbLanes::<W>::PADDING;
        if self.rows8 {
            // SAFETY: `g` holds `W = S::LANES` boxes of 8 `Real`s each, whose elements 0-2
            // and 4-6 are the corners (checked in `new`).
            if let Some(c) = unsafe { s.transpose8(g.as_ptr().cast::<Real>(), 0x77) } {
                for i in 0..3 {
                    s.store(&mut out.min[i], 0, c[i]);
                    s.store(&mut out.max[i], 0, c[4 + i]);
                }
                return out;
            }
        }
        let base = g.as_ptr().cast::<u8>();
        // SAFETY: `g` holds `W = S::LANES` initialized boxes and the offsets come from an
        // `Aabb`'s own field addresses.
        unsafe {
            gather3(s, base, &self.min, &mut out.min);
            gather3(s, base, &self.max, &mut out.max);
        }
        out
    }
}

/// Gather offsets of a `Sphere`.
struct SphereIdx<S: Simd> {
    center: [S::I; 3],
    radius: S::I,
    /// The sphere is 8 `Real`s with the centre at elements 0-2 and the radius at 4 (`f32`).
    rows8: bool,
}

impl<S: Simd<E = Real>> SphereIdx<S> {
    #[inline(always)]
    fn new(s: S) -> Self {
        let p = Sphere {
            center: Vec3::ZERO,
            radius: 0.0,
        };
        let stride = core::mem::size_of::<Sphere>();
        let at = |f: &Real| byte_offset(&p, f) / core::mem::size_of::<Real>();
        let rows8 = stride == 8 * core::mem::size_of::<Real>()
            && [
                at(&p.center.x),
                at(&p.center.y),
                at(&p.center.z),
                at(&p.radius),
            ] == [0, 1, 2, 4];
        Self {
            center: vec_offsets(s, &p, &p.center),
            radius: s.offsets(stride, byte_offset(&p, &p.radius)),
            rows8,
        }
    }

    #[inline(always)]
    fn lanes<const W: usize>(&self, s: S, g: &[Sphere; W]) -> SphereLanes<W> {
        if W != S::LANES {
            return SphereLanes::gather(g);
        }
        let mut out = SphereLanes::<W>::PADDING;
        if self.rows8 {
            // SAFETY: `g` holds `W = S::LANES` spheres of 8 `Real`s each, whose elements 0-2
            // are the centre and 4 the radius (checked in `new`); padding is not read.
            if let Some(c) = unsafe { s.transpose8(g.as_ptr().cast::<Real>(), 0x17) } {
                for (dst, &col) in out.center.iter_mut().zip(&c) {
                    s.store(dst, 0, col);
                }
                s.store(&mut out.radius, 0, c[4]);
                return out;
            }
        }
        let base = g.as_ptr().cast::<u8>();
        // SAFETY: `g` holds `W = S::LANES` initialized spheres and the offsets come from a
        // `Sphere`'s own field addresses.
        unsafe {
            gather3(s, base, &self.center, &mut out.center);
            s.store(&mut out.radius, 0, s.gather(base, self.radius));
        }
        out
    }
}

/// Gather offsets of a `Triangle`.
struct TriangleIdx<S: Simd> {
    v: [[S::I; 3]; 3],
}

impl<S: Simd<E = Real>> TriangleIdx<S> {
    #[inline(always)]
    fn new(s: S) -> Self {
        let p = Triangle {
            v0: Vec3::ZERO,
            v1: Vec3::ZERO,
            v2: Vec3::ZERO,
        };
        Self {
            v: [
                vec_offsets(s, &p, &p.v0),
                vec_offsets(s, &p, &p.v1),
                vec_offsets(s, &p, &p.v2),
            ],
        }
    }

    #[inline(always)]
    fn lanes<const W: usize>(&self, s: S, g: &[Triangle; W]) -> TriangleLanes<W> {
        if W != S::LANES {
            return TriangleLanes::gather(g);
        }
        let mut out = TriangleLanes::<W>::PADDING;
        let base = g.as_ptr().cast::<u8>();
        // SAFETY: `g` holds `W = S::LANES` initialized triangles and the offsets come from a
        // `Triangle`'s own field addresses.
        unsafe {
            gather3(s, base, &self.v[0], &mut out.v0);
            gather3(s, base, &self.v[1], &mut out.v1);
            gather3(s, base, &self.v[2], &mut out.v2);
        }
        out
    }
}

/// Copies the first `dst.len()` lanes of `src` (no panic on any length).
#[inline(always)]
fn copy_head(src: &[Real], dst: &mut [Real]) {
    for (d, s) in dst.iter_mut().zip(src) {
        *d = *s;
    }
}

#[inline(always)]
pub(super) fn ray_aabb_many<S: Simd<E = Real>, const W: usize>(
    s: S,
    ray: &Ray,
    boxes: &[Aabb],
    hit: &mut [bool],
    t: &mut [Real],
) {
    let idx = AabbIdx::new(s);
    let mut bc = boxes.chunks_exact(W);
    let mut hc = hit.chunks_exact_mut(W);
    let mut tc = t.chunks_exact_mut(W);
    for ((b, h), t) in (&mut bc).zip(&mut hc).zip(&mut tc) {
        let (Ok(b), Ok(t)) = (<&[Aabb; W]>::try_from(b), <&mut [Real; W]>::try_from(t)) else {
            continue;
        };
        unpack(wide::ray_aabb(s, ray, &idx.lanes(s, b), t), h);
    }
    let rest = bc.remainder();
    if !rest.is_empty() {
        let mut tt = [Real::INFINITY; W];
        let m = wide::ray_aabb(s, ray, &AabbLanes::gather_padded(rest), &mut tt);
        unpack(m, hc.into_remainder());
        copy_head(&tt, tc.into_remainder());
    }
}

#[inline(always)]
pub(super) fn ray_triangle_many<S: Simd<E = Real>, const W: usize>(
    s: S,
    ray: &Ray,
    tris: &[Triangle],
    hit: &mut [bool],
    t: &mut [Real],
    u: &mut [Real],
    v: &mut [Real],
) {
    let idx = TriangleIdx::new(s);
    let mut xc = tris.chunks_exact(W);
    let mut hc = hit.chunks_exact_mut(W);
    let mut tc = t.chunks_exact_mut(W);
    let mut uc = u.chunks_exact_mut(W);
    let mut vc = v.chunks_exact_mut(W);
    let outs = (&mut hc).zip(&mut tc).zip(&mut uc).zip(&mut vc);
    for (x, (((h, t), u), v)) in (&mut xc).zip(outs) {
        let Ok(x) = <&[Triangle; W]>::try_from(x) else {
            continue;
        };
        let mut out = TriangleHitLanes::<W>::MISS;
        unpack(wide::ray_triangle(s, ray, &idx.lanes(s, x), &mut out), h);
        copy_head(&out.t, t);
        copy_head(&out.u, u);
        copy_head(&out.v, v);
    }
    let rest = xc.remainder();
    if !rest.is_empty() {
        let mut out = TriangleHitLanes::<W>::MISS;
        let m = wide::ray_triangle(s, ray, &TriangleLanes::gather_padded(rest), &mut out);
        unpack(m, hc.into_remainder());
        copy_head(&out.t, tc.into_remainder());
        copy_head(&out.u, uc.into_remainder());
        copy_head(&out.v, vc.into_remainder());
    }
}

#[inline(always)]
pub(super) fn sphere_aabb_many<S: Simd<E = Real>, const W: usize>(
    s: S,
    sp: &Sphere,
    boxes: &[Aabb],
    out: &mut [bool],
) {
    let idx = AabbIdx::new(s);
    let mut bc = boxes.chunks_exact(W);
    let mut oc = out.chunks_exact_mut(W);
    for (b, o) in (&mut bc).zip(&mut oc) {
        let Ok(b) = <&[Aabb; W]>::try_from(b) else {
            continue;
        };
        unpack(wide::sphere_aabb(s, sp, &idx.lanes(s, b)), o);
    }
    let rest = bc.remainder();
    if !rest.is_empty() {
        let m = wide::sphere_aabb(s, sp, &AabbLanes::<W>::gather_padded(rest));
        unpack(m, oc.into_remainder());
    }
}

#[inline(always)]
pub(super) fn sphere_aabb_pairs_many<S: Simd<E = Real>, const W: usize>(
    s: S,
    spheres: &[Sphere],
    boxes: &[Aabb],
    out: &mut [bool],
) {
    let (si, bi) = (SphereIdx::new(s), AabbIdx::new(s));
    let mut sc = spheres.chunks_exact(W);
    let mut bc = boxes.chunks_exact(W);
    let mut oc = out.chunks_exact_mut(W);
    for ((sp, b), o) in (&mut sc).zip(&mut bc).zip(&mut oc) {
        let (Ok(sp), Ok(b)) = (<&[Sphere; W]>::try_from(sp), <&[Aabb; W]>::try_from(b)) else {
            continue;
        };
        let m = wide::sphere_aabb_pairs(s, &si.lanes(s, sp), &bi.lanes(s, b));
        unpack(m, o);
    }
    let (rs, rb) = (sc.remainder(), bc.remainder());
    if !rs.is_empty() {
        let m = wide::sphere_aabb_pairs(
            s,
            &SphereLanes::<W>::gather_padded(rs),
            &AabbLanes::<W>::gather_padded(rb),
        );
        unpack(m, oc.into_remainder());
    }
}

#[inline(always)]
pub(super) fn aabb_aabb_many<S: Simd<E = Real>, const W: usize>(
    s: S,
    a: &Aabb,
    boxes: &[Aabb],
    out: &mut [bool],
) {
    let idx = AabbIdx::new(s);
    let mut bc = boxes.chunks_exact(W);
    let mut oc = out.chunks_exact_mut(W);
    for (b, o) in (&mut bc).zip(&mut oc) {
        let Ok(b) = <&[Aabb; W]>::try_from(b) else {
            continue;
        };
        unpack(wide::aabb_aabb(s, a, &idx.lanes(s, b)), o);
    }
    let rest = bc.remainder();
    if !rest.is_empty() {
        let m = wide::aabb_aabb(s, a, &AabbLanes::<W>::gather_padded(rest));
        unpack(m, oc.into_remainder());
    }
}

#[inline(always)]
pub(super) fn aabb_aabb_pairs_many<S: Simd<E = Real>, const W: usize>(
    s: S,
    a: &[Aabb],
    b: &[Aabb],
    out: &mut [bool],
) {
    let idx = AabbIdx::new(s);
    let mut ac = a.chunks_exact(W);
    let mut bc = b.chunks_exact(W);
    let mut oc = out.chunks_exact_mut(W);
    for ((a, b), o) in (&mut ac).zip(&mut bc).zip(&mut oc) {
        let (Ok(a), Ok(b)) = (<&[Aabb; W]>::try_from(a), <&[Aabb; W]>::try_from(b)) else {
            continue;
        };
        let m = wide::aabb_aabb_pairs(s, &idx.lanes(s, a), &idx.lanes(s, b));
        unpack(m, o);
    }
    let (ra, rb) = (ac.remainder(), bc.remainder());
    if !ra.is_empty() {
        let m = wide::aabb_aabb_pairs(
            s,
            &AabbLanes::<W>::gather_padded(ra),
            &AabbLanes::<W>::gather_padded(rb),
        );
        unpack(m, oc.into_remainder());
    }
}

// ---------------------------------------------------------------------------------------------
// Row drivers: flat `(N, 3)` coordinate rows read in place (no gather into structs), one
// register of rows transposed to lanes by `Simd::load_rows3`, the answers written straight
// into the output slices, and the validity of every box folded into one flag.

/// Every lane set in a mask of `S::LANES` lanes.
#[inline(always)]
fn full<S: Simd>() -> u32 {
    if S::LANES >= 32 {
        u32::MAX
    } else {
        (1u32 << S::LANES) - 1
    }
}

/// How far ahead of the rows being tested the row drivers prefetch, in bytes of each array.
const PREFETCH_AHEAD: usize = PREFETCH_AHEAD_BYTES / core::mem::size_of::<Real>();
/// [`PREFETCH_AHEAD`] in bytes: a few microseconds of reading at memory bandwidth, enough
/// to cover the memory latency with several arrays streaming at once.
const PREFETCH_AHEAD_BYTES: usize = 2048;

/// Asks for the cache lines of `src[elem .. elem + count]` (clipped to nothing past the end)
/// to be brought into the caches. Only a hint: it never faults and changes no state the
/// program can observe, so any `elem` is fine.
#[inline(always)]
fn prefetch(src: &[Real], elem: usize, count: usize) {
    use core::arch::x86_64::{_mm_prefetch, _MM_HINT_T0};
    let line = 64 / core::mem::size_of::<Real>();
    let mut k = 0;
    while k < count {
        if elem + k < src.len() {
            let p = src.as_ptr().wrapping_add(elem + k).cast::<i8>();
            // SAFETY: `p` points into `src` (checked just above); a prefetch reads nothing
            // architecturally and cannot fault. SSE (which `_mm_prefetch` needs) is part of
            // every x86-64 target, the only one this module is compiled for.
            unsafe { _mm_prefetch::<_MM_HINT_T0>(p) };
        }
        k += line;
    }
}

/// Box/box pairs from rows; returns whether every box is valid. Lengths are checked by the
/// caller (`3 · out.len()` for each row slice).
#[inline(always)]
pub(super) fn aabb_aabb_pairs_rows<S: Simd<E = Real>>(
    s: S,
    a_min: &[Real],
    a_max: &[Real],
    b_min: &[Real],
    b_max: &[Real],
    out: &mut [bool],
) -> bool {
    let w = S::LANES;
    let mut valid = s.all();
    let mut oc = out.chunks_exact_mut(w);
    let mut row = 0;
    for o in &mut oc {
        let ahead = 3 * row + PREFETCH_AHEAD;
        for src in [a_min, a_max, b_min, b_max] {
            prefetch(src, ahead, 3 * w);
        }
        let (amn, amx) = (s.load_rows3(a_min, row), s.load_rows3(a_max, row));
        let (bmn, bmx) = (s.load_rows3(b_min, row), s.load_rows3(b_max, row));
        let v = s.and(
            wide::box_valid_v(s, amn, amx),
            wide::box_valid_v(s, bmn, bmx),
        );
        valid = s.and(valid, v);
        unpack(s.bits(wide::aabb_aabb_v(s, amn, amx, bmn, bmx)), o);
        row += w;
    }
    let mut ok = s.bits(valid) == full::<S>();
    for (k, o) in oc.into_remainder().iter_mut().enumerate() {
        let r = row + k;
        let (amn, amx) = (row3(a_min, r), row3(a_max, r));
        let (bmn, bmx) = (row3(b_min, r), row3(b_max, r));
        *o = aabb_aabb_raw(amn, amx, bmn, bmx);
        ok &= box_valid(amn, amx) & box_valid(bmn, bmx);
    }
    ok
}

/// One box against boxes from rows; returns whether every row box is valid.
#[inline(always)]
pub(super) fn aabb_aabb_rows<S: Simd<E = Real>>(
    s: S,
    a: &Aabb,
    b_min: &[Real],
    b_max: &[Real],
    out: &mut [bool],
) -> bool {
    let w = S::LANES;
    let (amin, amax) = (a.min.to_array(), a.max.to_array());
    let amn = amin.map(|x| s.splat(x));
    let amx = amax.map(|x| s.splat(x));
    let mut valid = s.all();
    let mut oc = out.chunks_exact_mut(w);
    let mut row = 0;
    for o in &mut oc {
        let ahead = 3 * row + PREFETCH_AHEAD;
        prefetch(b_min, ahead, 3 * w);
        prefetch(b_max, ahead, 3 * w);
        let (bmn, bmx) = (s.load_rows3(b_min, row), s.load_rows3(b_max, row));
        valid = s.and(valid, wide::box_valid_v(s, bmn, bmx));
        unpack(s.bits(wide::aabb_aabb_v(s, amn, amx, bmn, bmx)), o);
        row += w;
    }
    let mut ok = s.bits(valid) == full::<S>();
    for (k, o) in oc.into_remainder().iter_mut().enumerate() {
        let (bmn, bmx) = (row3(b_min, row + k), row3(b_max, row + k));
        *o = aabb_aabb_raw(amin, amax, bmn, bmx);
        ok &= box_valid(bmn, bmx);
    }
    ok
}

/// One ray against boxes from rows; returns whether every box is valid.
#[inline(always)]
pub(super) fn ray_aabb_rows<S: Simd<E = Real>>(
    s: S,
    ray: &Ray,
    box_min: &[Real],
    box_max: &[Real],
    hit: &mut [bool],
    t: &mut [Real],
) -> bool {
    let w = S::LANES;
    let sr = wide::SlabRay::new(s, ray);
    let mut valid = s.all();
    let mut hc = hit.chunks_exact_mut(w);
    let mut tc = t.chunks_exact_mut(w);
    let mut row = 0;
    for (h, tt) in (&mut hc).zip(&mut tc) {
        let (mn, mx) = (s.load_rows3(box_min, row), s.load_rows3(box_max, row));
        valid = s.and(valid, wide::box_valid_v(s, mn, mx));
        let (m, tv) = sr.test(s, mn, mx);
        s.store(tt, 0, tv);
        unpack(s.bits(m), h);
        row += w;
    }
    let mut ok = s.bits(valid) == full::<S>();
    let rest = hc.into_remainder().iter_mut().zip(tc.into_remainder());
    for (k, (h, tt)) in rest.enumerate() {
        let (mn, mx) = (row3(box_min, row + k), row3(box_max, row + k));
        (*h, *tt) = ray_aabb_raw(ray, mn, mx);
        ok &= box_valid(mn, mx);
    }
    ok
}
