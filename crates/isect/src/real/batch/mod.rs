//! Batch kernels: one query against `W` shapes at once (or `W` pairs at once) over
//! structure-of-arrays lanes, with the CPU's vector unit chosen at run time (RTR4 §22.5:
//! precompute per ray, and use SIMD to test several objects together).
//!
//! # Kernels
//! Each kernel returns a `u32` mask, bit `l` set when lane `l` hits or overlaps, and evaluates
//! exactly the formula of its sibling in [`scalar`] on every lane, with the same operations
//! in the same order (no fused multiply-add anywhere), so every backend returns the same
//! bits as the one-at-a-time formula:
//!
//! | kernel | formula | RTR4 |
//! |---|---|---|
//! | [`ray_aabb`] | slabs widened by `2γ₃`, [`scalar::ray_aabb`] | §22.7.1 |
//! | [`ray_triangle`] | two-sided Möller–Trumbore, [`scalar::ray_triangle`] | §22.8 |
//! | [`sphere_aabb`], [`sphere_aabb_pairs`] | Arvo, [`scalar::sphere_aabb`] | §22.13.2 |
//! | [`aabb_aabb`], [`aabb_aabb_pairs`] | closed interval overlap, [`scalar::aabb_aabb`] | §22.13.3 |
//!
//! Exactness and bounds are those of the [`scalar`] formulas (the doc comment of each says).
//!
//! # NaN, padding, misses
//! NaN in any field a lane reads makes that lane miss (see [`scalar`] for how min/max are
//! defined so that this holds on every backend). Padding lanes are all-NaN
//! ([`AabbLanes::PADDING`] and siblings), so they never hit. Per-lane outputs of missed
//! lanes are fixed values: `t = +∞` (and `u = v = 0` for triangles).
//!
//! # Backends
//! [`Backend::Scalar`] runs the plain formula lane by lane and always works;
//! [`Backend::Avx2`] and [`Backend::Avx512`] run the same operations with `std::arch`
//! intrinsics (one vector instruction per scalar operation, in the same order) inside
//! `#[target_feature]` functions. [`best_backend`] detects the CPU once; every kernel has a
//! `*_with` form that takes a backend (an unavailable one falls back to `Scalar`, never
//! undefined behaviour) and a plain form that uses [`best_backend`]. On targets other than
//! x86-64 only `Scalar` is available. The AVX-512 code needs Rust 1.89 or later.
//!
//! # Widths
//! Any `W` from 1 to 32 works on every backend. One register is `W = 8` (`f32`, AVX2),
//! `16` (`f32`, AVX-512), `4` (`f64`, AVX2) or `8` (`f64`, AVX-512); the slice drivers
//! (`*_many`) use one register's worth per group.
//!
//! # Slice drivers
//! [`ray_aabb_many`], [`ray_triangle_many`], [`sphere_aabb_many`], [`sphere_aabb_pairs_many`],
//! [`aabb_aabb_many`], [`aabb_aabb_pairs_many`] take ordinary (array-of-structures) slices,
//! gather groups into lanes internally (hardware gathers; an in-register transpose for the
//! `f32` box and sphere layouts on AVX-512) and write one answer per element, bit-identical
//! to the [`scalar`] formula; they return [`BatchError::LengthMismatch`] (and write
//! nothing) when the slices' lengths differ. Outputs of missed elements are `t = +∞`,
//! `u = v = 0`.
//!
//! # Row drivers
//! [`aabb_aabb_pairs_rows`], [`aabb_aabb_rows`] and [`ray_aabb_rows`] take the boxes as flat
//! coordinate rows (`min[3k .. 3k + 3]`, `max[3k .. 3k + 3]`: C-contiguous `(N, 3)` arrays,
//! as NumPy holds them) and read them in place, one register of rows transposed into lanes
//! at a time (`Simd::load_rows3`: two-source permutes on AVX-512, shuffles on AVX2 for
//! `f32`, the hardware gather for `f64`). The answers are those of the [`scalar`] formula,
//! bit for bit, written straight into the outputs, and each returns whether every box was
//! valid in the sense of [`Aabb::new`] (finite, `min ≤ max`), so a caller that must reject
//! bad input needs no second pass over it.

use super::geom::{Aabb, Ray, Sphere, Triangle};
use super::Real;

#[cfg(target_arch = "x86_64")]
mod drivers;
mod fallback;
mod lanes;
pub mod scalar;
// The AVX-512 target features and intrinsics are stable since Rust 1.89; the workspace
// `rust-version` (1.80) predates them, so these modules state their own minimum.
#[cfg(target_arch = "x86_64")]
#[clippy::msrv = "1.89"]
mod simd;
#[cfg(target_arch = "x86_64")]
mod wide;
#[cfg(target_arch = "x86_64")]
#[clippy::msrv = "1.89"]
mod x86;

pub use lanes::{AabbLanes, SphereLanes, TriangleHitLanes, TriangleLanes};

use std::sync::atomic::{AtomicU8, Ordering};

/// Which instruction set runs a batch kernel.
///
/// Asking for one the CPU lacks is safe: the call runs [`Backend::Scalar`] instead (see
/// [`Backend::resolve`]). Every backend returns the same bits.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Backend {
    /// The plain formula, one lane after another; needs nothing from the CPU.
    Scalar,
    /// 256-bit vectors (x86-64 with AVX2).
    Avx2,
    /// 512-bit vectors (x86-64 with AVX-512 F, VL, BW and DQ).
    Avx512,
}

/// Detection result: bit 0 = detected, bit 1 = AVX2, bit 2 = AVX-512.
static FEATURES: AtomicU8 = AtomicU8::new(0);

#[cfg(target_arch = "x86_64")]
fn detect() -> u8 {
    let avx2 = std::arch::is_x86_feature_detected!("avx2");
    let avx512 = avx2
        && std::arch::is_x86_feature_detected!("avx512f")
        && std::arch::is_x86_feature_detected!("avx512vl")
        && std::arch::is_x86_feature_detected!("avx512bw")
        && std::arch::is_x86_feature_detected!("avx512dq");
    1 | ((avx2 as u8) << 1) | ((avx512 as u8) << 2)
}

#[cfg(not(target_arch = "x86_64"))]
fn detect() -> u8 {
    1
}

#[inline]
fn features() -> u8 {
    let f = FEATURES.load(Ordering::Relaxed);
    if f != 0 {
        return f;
    }
    let f = detect();
    FEATURES.store(f, Ordering::Relaxed);
    f
}

impl Backend {
    /// Every backend, narrowest first.
    pub const ALL: [Backend; 3] = [Backend::Scalar, Backend::Avx2, Backend::Avx512];

    /// True when this CPU can run the backend (detected once, then cached).
    #[inline]
    pub fn is_available(self) -> bool {
        match self {
            Backend::Scalar => true,
            Backend::Avx2 => features() & 2 != 0,
            Backend::Avx512 => features() & 4 != 0,
        }
    }

    /// The backend a call with `self` actually runs: `self` when available, else `Scalar`.
    #[inline]
    pub fn resolve(self) -> Backend {
        if self.is_available() {
            self
        } else {
            Backend::Scalar
        }
    }

    /// A short lowercase name (`"scalar"`, `"avx2"`, `"avx512"`).
    pub fn name(self) -> &'static str {
        match self {
            Backend::Scalar => "scalar",
            Backend::Avx2 => "avx2",
            Backend::Avx512 => "avx512",
        }
    }
}

/// The widest backend this CPU runs: `Avx512`, else `Avx2`, else `Scalar` (detected once).
#[inline]
pub fn best_backend() -> Backend {
    let f = features();
    if f & 4 != 0 {
        Backend::Avx512
    } else if f & 2 != 0 {
        Backend::Avx2
    } else {
        Backend::Scalar
    }
}

/// The backends this CPU runs, narrowest first (`Scalar` always).
pub fn available_backends() -> Vec<Backend> {
    Backend::ALL
        .into_iter()
        .filter(|b| b.is_available())
        .collect()
}

/// Why a slice driver refused its arguments (it writes nothing then).
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum BatchError {
    /// An input or output slice does not have the length of the first input.
    #[error("{what} has length {got}, but the input has {expected} elements: pass slices of equal length")]
    LengthMismatch {
        /// The slice at fault.
        what: &'static str,
        /// The length of the first input slice.
        expected: usize,
        /// Its actual length.
        got: usize,
    },
}

#[inline]
fn check_len(what: &'static str, expected: usize, got: usize) -> Result<(), BatchError> {
    if expected == got {
        Ok(())
    } else {
        Err(BatchError::LengthMismatch {
            what,
            expected,
            got,
        })
    }
}

/// Runs `$f` from the module of the backend that `$backend` resolves to; the `@ready` form
/// takes a backend already known to be available (from [`best_backend`]).
macro_rules! dispatch {
    ($backend:expr, $f:ident ( $($arg:expr),* $(,)? )) => {
        dispatch!(@ready $backend.resolve(), $f($($arg),*))
    };
    (@ready $ready:expr, $f:ident ( $($arg:expr),* $(,)? )) => {
        match $ready {
            #[cfg(target_arch = "x86_64")]
            Backend::Avx512 => {
                // SAFETY: `resolve` and `best_backend` return `Avx512` only when
                // `is_x86_feature_detected!` reported avx2, avx512f, avx512vl, avx512bw and
                // avx512dq on this CPU: the features the `x86::avx512` functions enable.
                unsafe { x86::avx512::$f($($arg),*) }
            }
            #[cfg(target_arch = "x86_64")]
            Backend::Avx2 => {
                // SAFETY: `resolve` and `best_backend` return `Avx2` only when
                // `is_x86_feature_detected!` reported avx2 on this CPU: the feature the
                // `x86::avx2` functions enable.
                unsafe { x86::avx2::$f($($arg),*) }
            }
            _ => fallback::$f($($arg),*),
        }
    };
}

/// Ray against `W` boxes by the widened slabs rule ([`scalar::ray_aabb`]), on the best
/// backend. Returns the hit mask; `t_out[l]` is lane `l`'s entry `t` (`t_min` when the origin
/// is inside), `+∞` on a miss.
///
/// Degenerate lanes (flat boxes, rays parallel to or lying in a slab plane) follow
/// [`scalar::ray_aabb`]; NaN fields and padding lanes miss (RTR4 §22.7.1).
///
/// Bound: conservative, as [`scalar::ray_aabb`]: never misses an exact hit on finite input
/// without overflow; `t ≤ t_exact` within `5γ₃·|t_exact|`. Bit-identical on every backend.
#[inline]
pub fn ray_aabb<const W: usize>(ray: &Ray, boxes: &AabbLanes<W>, t_out: &mut [Real; W]) -> u32 {
    dispatch!(@ready best_backend(), ray_aabb(ray, boxes, t_out))
}

/// [`ray_aabb`] on a chosen backend (an unavailable one runs `Scalar`).
///
/// Same answers, bit for bit, on every backend (RTR4 §22.7.1); bound as [`ray_aabb`].
#[inline]
pub fn ray_aabb_with<const W: usize>(
    backend: Backend,
    ray: &Ray,
    boxes: &AabbLanes<W>,
    t_out: &mut [Real; W],
) -> u32 {
    dispatch!(backend, ray_aabb(ray, boxes, t_out))
}

/// Ray against `W` triangles by two-sided Möller–Trumbore ([`scalar::ray_triangle`]), on
/// the best backend. Returns the hit mask; `hits` gets `t, u, v` per lane (`+∞, 0, 0` on a
/// miss).
///
/// Degenerate lanes: zero-area triangles, rays in a triangle's plane, NaN fields and padding
/// miss (RTR4 §22.8).
///
/// Bound: as [`scalar::ray_triangle`] (exact decision where its arithmetic is exact, e.g.
/// grid input; `t, u, v` within `γ₂` relative there). Bit-identical on every backend.
#[inline]
pub fn ray_triangle<const W: usize>(
    ray: &Ray,
    tris: &TriangleLanes<W>,
    hits: &mut TriangleHitLanes<W>,
) -> u32 {
    dispatch!(@ready best_backend(), ray_triangle(ray, tris, hits))
}

/// [`ray_triangle`] on a chosen backend (an unavailable one runs `Scalar`).
///
/// Same answers, bit for bit, on every backend (RTR4 §22.8); bound as [`ray_triangle`].
#[inline]
pub fn ray_triangle_with<const W: usize>(
    backend: Backend,
    ray: &Ray,
    tris: &TriangleLanes<W>,
    hits: &mut TriangleHitLanes<W>,
) -> u32 {
    dispatch!(backend, ray_triangle(ray, tris, hits))
}

/// One sphere against `W` boxes by Arvo's method ([`scalar::sphere_aabb`]), on the best
/// backend; returns the overlap mask (closed sets: touching overlaps).
///
/// Degenerate lanes: flat boxes and zero radius are closed sets; NaN fields and padding
/// lanes miss (RTR4 §22.13.2).
///
/// Bound: as [`scalar::sphere_aabb`] (exact on grid input; otherwise wrong only when
/// `|d − r²| ≤ γ₆·max(d, r²)`). Bit-identical on every backend.
#[inline]
pub fn sphere_aabb<const W: usize>(s: &Sphere, boxes: &AabbLanes<W>) -> u32 {
    dispatch!(@ready best_backend(), sphere_aabb(s, boxes))
}

/// [`sphere_aabb`] on a chosen backend (an unavailable one runs `Scalar`).
///
/// Same answers on every backend (RTR4 §22.13.2); bound as [`sphere_aabb`].
#[inline]
pub fn sphere_aabb_with<const W: usize>(backend: Backend, s: &Sphere, boxes: &AabbLanes<W>) -> u32 {
    dispatch!(backend, sphere_aabb(s, boxes))
}

/// Lane `l` sphere against lane `l` box by Arvo's method, on the best backend; returns the
/// overlap mask.
///
/// Degenerate lanes as [`sphere_aabb`]; a lane that is padding in either argument misses
/// (RTR4 §22.13.2). Bound as [`scalar::sphere_aabb`]; bit-identical on every backend.
#[inline]
pub fn sphere_aabb_pairs<const W: usize>(spheres: &SphereLanes<W>, boxes: &AabbLanes<W>) -> u32 {
    dispatch!(@ready best_backend(), sphere_aabb_pairs(spheres, boxes))
}

/// [`sphere_aabb_pairs`] on a chosen backend (an unavailable one runs `Scalar`).
///
/// Same answers on every backend (RTR4 §22.13.2); bound as [`sphere_aabb`].
#[inline]
pub fn sphere_aabb_pairs_with<const W: usize>(
    backend: Backend,
    spheres: &SphereLanes<W>,
    boxes: &AabbLanes<W>,
) -> u32 {
    dispatch!(backend, sphere_aabb_pairs(spheres, boxes))
}

/// One box against `W` boxes (closed overlap on every axis), on the best backend; returns
/// the overlap mask.
///
/// Degenerate lanes: flat boxes overlap what they touch; NaN fields and padding lanes miss
/// (RTR4 §22.13.3).
///
/// Exact decision (comparisons only). Bit-identical on every backend.
#[inline]
pub fn aabb_aabb<const W: usize>(a: &Aabb, boxes: &AabbLanes<W>) -> u32 {
    dispatch!(@ready best_backend(), aabb_aabb(a, boxes))
}

/// [`aabb_aabb`] on a chosen backend (an unavailable one runs `Scalar`).
///
/// Exact decision on every backend (RTR4 §22.13.3).
#[inline]
pub fn aabb_aabb_with<const W: usize>(backend: Backend, a: &Aabb, boxes: &AabbLanes<W>) -> u32 {
    dispatch!(backend, aabb_aabb(a, boxes))
}

/// Lane `l` of `a` against lane `l` of `b` (closed overlap), on the best backend; returns
/// the overlap mask.
///
/// Degenerate lanes as [`aabb_aabb`]; a lane that is padding in either argument misses
/// (RTR4 §22.13.3). Exact decision; bit-identical on every backend.
#[inline]
pub fn aabb_aabb_pairs<const W: usize>(a: &AabbLanes<W>, b: &AabbLanes<W>) -> u32 {
    dispatch!(@ready best_backend(), aabb_aabb_pairs(a, b))
}

/// [`aabb_aabb_pairs`] on a chosen backend (an unavailable one runs `Scalar`).
///
/// Exact decision on every backend (RTR4 §22.13.3).
#[inline]
pub fn aabb_aabb_pairs_with<const W: usize>(
    backend: Backend,
    a: &AabbLanes<W>,
    b: &AabbLanes<W>,
) -> u32 {
    dispatch!(backend, aabb_aabb_pairs(a, b))
}

/// One ray against every box of a slice: `out_hit[k]` and `out_t[k]` are box `k`'s answer
/// by [`scalar::ray_aabb`] (`out_t[k] = +∞` on a miss), on the best backend.
///
/// Errors with [`BatchError::LengthMismatch`], writing nothing, unless both outputs have the
/// input's length. Degenerate boxes and NaN fields as [`ray_aabb`] (RTR4 §22.7.1). Bound as
/// [`scalar::ray_aabb`]; bit-identical to it on every backend.
pub fn ray_aabb_many(
    ray: &Ray,
    boxes: &[Aabb],
    out_hit: &mut [bool],
    out_t: &mut [Real],
) -> Result<(), BatchError> {
    ray_aabb_many_with(best_backend(), ray, boxes, out_hit, out_t)
}

/// [`ray_aabb_many`] on a chosen backend (an unavailable one runs `Scalar`).
///
/// Same errors and answers as [`ray_aabb_many`] (RTR4 §22.7.1).
pub fn ray_aabb_many_with(
    backend: Backend,
    ray: &Ray,
    boxes: &[Aabb],
    out_hit: &mut [bool],
    out_t: &mut [Real],
) -> Result<(), BatchError> {
    check_len("out_hit", boxes.len(), out_hit.len())?;
    check_len("out_t", boxes.len(), out_t.len())?;
    dispatch!(backend, ray_aabb_many(ray, boxes, out_hit, out_t));
    Ok(())
}

/// One ray against every triangle of a slice: `out_hit[k]`, `out_t[k]`, `out_u[k]`,
/// `out_v[k]` are triangle `k`'s answer by [`scalar::ray_triangle`] (`+∞, 0, 0` on a miss),
/// on the best backend.
///
/// Errors with [`BatchError::LengthMismatch`], writing nothing, unless every output has the
/// input's length. Degenerate triangles as [`ray_triangle`] (RTR4 §22.8). Bound as
/// [`scalar::ray_triangle`]; bit-identical to it on every backend.
pub fn ray_triangle_many(
    ray: &Ray,
    tris: &[Triangle],
    out_hit: &mut [bool],
    out_t: &mut [Real],
    out_u: &mut [Real],
    out_v: &mut [Real],
) -> Result<(), BatchError> {
    ray_triangle_many_with(best_backend(), ray, tris, out_hit, out_t, out_u, out_v)
}

/// [`ray_triangle_many`] on a chosen backend (an unavailable one runs `Scalar`).
///
/// Same errors and answers as [`ray_triangle_many`] (RTR4 §22.8).
pub fn ray_triangle_many_with(
    backend: Backend,
    ray: &Ray,
    tris: &[Triangle],
    out_hit: &mut [bool],
    out_t: &mut [Real],
    out_u: &mut [Real],
    out_v: &mut [Real],
) -> Result<(), BatchError> {
    check_len("out_hit", tris.len(), out_hit.len())?;
    check_len("out_t", tris.len(), out_t.len())?;
    check_len("out_u", tris.len(), out_u.len())?;
    check_len("out_v", tris.len(), out_v.len())?;
    dispatch!(
        backend,
        ray_triangle_many(ray, tris, out_hit, out_t, out_u, out_v)
    );
    Ok(())
}

/// One sphere against every box of a slice: `out[k]` is [`scalar::sphere_aabb`] of box `k`,
/// on the best backend.
///
/// Errors with [`BatchError::LengthMismatch`], writing nothing, unless `out` has the input's
/// length. Degenerate input as [`sphere_aabb`] (RTR4 §22.13.2). Bound as
/// [`scalar::sphere_aabb`]; bit-identical to it on every backend.
pub fn sphere_aabb_many(s: &Sphere, boxes: &[Aabb], out: &mut [bool]) -> Result<(), BatchError> {
    sphere_aabb_many_with(best_backend(), s, boxes, out)
}

/// [`sphere_aabb_many`] on a chosen backend (an unavailable one runs `Scalar`).
///
/// Same errors and answers as [`sphere_aabb_many`] (RTR4 §22.13.2).
pub fn sphere_aabb_many_with(
    backend: Backend,
    s: &Sphere,
    boxes: &[Aabb],
    out: &mut [bool],
) -> Result<(), BatchError> {
    check_len("out", boxes.len(), out.len())?;
    dispatch!(backend, sphere_aabb_many(s, boxes, out));
    Ok(())
}

/// Pairwise sphere/box: `out[k]` is [`scalar::sphere_aabb`] of `spheres[k]` and `boxes[k]`,
/// on the best backend.
///
/// Errors with [`BatchError::LengthMismatch`], writing nothing, unless `boxes` and `out`
/// have the length of `spheres`. Degenerate input as [`sphere_aabb`] (RTR4 §22.13.2). Bound
/// as [`scalar::sphere_aabb`]; bit-identical to it on every backend.
pub fn sphere_aabb_pairs_many(
    spheres: &[Sphere],
    boxes: &[Aabb],
    out: &mut [bool],
) -> Result<(), BatchError> {
    sphere_aabb_pairs_many_with(best_backend(), spheres, boxes, out)
}

/// [`sphere_aabb_pairs_many`] on a chosen backend (an unavailable one runs `Scalar`).
///
/// Same errors and answers as [`sphere_aabb_pairs_many`] (RTR4 §22.13.2).
pub fn sphere_aabb_pairs_many_with(
    backend: Backend,
    spheres: &[Sphere],
    boxes: &[Aabb],
    out: &mut [bool],
) -> Result<(), BatchError> {
    check_len("boxes", spheres.len(), boxes.len())?;
    check_len("out", spheres.len(), out.len())?;
    dispatch!(backend, sphere_aabb_pairs_many(spheres, boxes, out));
    Ok(())
}

/// One box against every box of a slice: `out[k]` is [`scalar::aabb_aabb`] of `a` and box
/// `k`, on the best backend.
///
/// Errors with [`BatchError::LengthMismatch`], writing nothing, unless `out` has the input's
/// length. Degenerate input as [`aabb_aabb`] (RTR4 §22.13.3). Exact decision.
pub fn aabb_aabb_many(a: &Aabb, boxes: &[Aabb], out: &mut [bool]) -> Result<(), BatchError> {
    aabb_aabb_many_with(best_backend(), a, boxes, out)
}

/// [`aabb_aabb_many`] on a chosen backend (an unavailable one runs `Scalar`).
///
/// Same errors and answers as [`aabb_aabb_many`] (RTR4 §22.13.3).
pub fn aabb_aabb_many_with(
    backend: Backend,
    a: &Aabb,
    boxes: &[Aabb],
    out: &mut [bool],
) -> Result<(), BatchError> {
    check_len("out", boxes.len(), out.len())?;
    dispatch!(backend, aabb_aabb_many(a, boxes, out));
    Ok(())
}

/// Pairwise box/box: `out[k]` is [`scalar::aabb_aabb`] of `a[k]` and `b[k]`, on the best
/// backend.
///
/// Errors with [`BatchError::LengthMismatch`], writing nothing, unless `b` and `out` have
/// the length of `a`. Degenerate input as [`aabb_aabb`] (RTR4 §22.13.3). Exact decision.
pub fn aabb_aabb_pairs_many(a: &[Aabb], b: &[Aabb], out: &mut [bool]) -> Result<(), BatchError> {
    aabb_aabb_pairs_many_with(best_backend(), a, b, out)
}

/// [`aabb_aabb_pairs_many`] on a chosen backend (an unavailable one runs `Scalar`).
///
/// Same errors and answers as [`aabb_aabb_pairs_many`] (RTR4 §22.13.3).
pub fn aabb_aabb_pairs_many_with(
    backend: Backend,
    a: &[Aabb],
    b: &[Aabb],
    out: &mut [bool],
) -> Result<(), BatchError> {
    check_len("b", a.len(), b.len())?;
    check_len("out", a.len(), out.len())?;
    dispatch!(backend, aabb_aabb_pairs_many(a, b, out));
    Ok(())
}

// ---------------------------------------------------------------------------------------------
// Row drivers: boxes as flat coordinate rows.

/// Checks that a row slice holds `3 · n` values.
#[inline]
fn check_rows(what: &'static str, n: usize, got: usize) -> Result<(), BatchError> {
    check_len(what, n.saturating_mul(3), got)
}

/// Pairwise box/box on boxes given as flat coordinate rows (RTR4 §22.13.3): box `k` of `a`
/// is `a_min[3k .. 3k + 3]`, `a_max[3k .. 3k + 3]` (the layout of C-contiguous `(N, 3)`
/// arrays, as NumPy holds them), likewise `b`; `out[k]` is [`scalar::aabb_aabb`] of the two,
/// on the best backend. The rows are read in place and transposed in registers, with no
/// copy into [`Aabb`] values.
///
/// Returns `Ok(true)` when every box of both sides is a valid box in the sense of
/// [`Aabb::new`] (every coordinate finite, `min ≤ max` on every axis), `Ok(false)` when some
/// is not; the answers are written either way, by the scalar formula (a NaN coordinate
/// misses, an inverted box overlaps nothing it does not straddle). Errors with
/// [`BatchError::LengthMismatch`], writing nothing, unless each of the four row slices holds
/// `3 · out.len()` values (`expected` is then `3 · out.len()`).
///
/// Exact decision (comparisons only); bit-identical to [`scalar::aabb_aabb`] on every
/// backend.
pub fn aabb_aabb_pairs_rows(
    a_min: &[Real],
    a_max: &[Real],
    b_min: &[Real],
    b_max: &[Real],
    out: &mut [bool],
) -> Result<bool, BatchError> {
    aabb_aabb_pairs_rows_with(best_backend(), a_min, a_max, b_min, b_max, out)
}

/// [`aabb_aabb_pairs_rows`] on a chosen backend (an unavailable one runs `Scalar`).
///
/// Same errors, answers and validity flag as [`aabb_aabb_pairs_rows`] (RTR4 §22.13.3).
pub fn aabb_aabb_pairs_rows_with(
    backend: Backend,
    a_min: &[Real],
    a_max: &[Real],
    b_min: &[Real],
    b_max: &[Real],
    out: &mut [bool],
) -> Result<bool, BatchError> {
    let n = out.len();
    check_rows("a_min", n, a_min.len())?;
    check_rows("a_max", n, a_max.len())?;
    check_rows("b_min", n, b_min.len())?;
    check_rows("b_max", n, b_max.len())?;
    Ok(dispatch!(
        backend,
        aabb_aabb_pairs_rows(a_min, a_max, b_min, b_max, out)
    ))
}

/// One box against boxes given as flat coordinate rows (RTR4 §22.13.3): `out[k]` is
/// [`scalar::aabb_aabb`] of `a` and the box `b_min[3k .. 3k + 3]`, `b_max[3k .. 3k + 3]`, on
/// the best backend.
///
/// Returns `Ok(true)` when every row box is valid in the sense of [`Aabb::new`] (`a` itself
/// is not checked), `Ok(false)` otherwise, the answers written either way. Errors with
/// [`BatchError::LengthMismatch`], writing nothing, unless both row slices hold
/// `3 · out.len()` values. Exact decision; bit-identical to [`scalar::aabb_aabb`] on every
/// backend.
pub fn aabb_aabb_rows(
    a: &Aabb,
    b_min: &[Real],
    b_max: &[Real],
    out: &mut [bool],
) -> Result<bool, BatchError> {
    aabb_aabb_rows_with(best_backend(), a, b_min, b_max, out)
}

/// [`aabb_aabb_rows`] on a chosen backend (an unavailable one runs `Scalar`).
///
/// Same errors, answers and validity flag as [`aabb_aabb_rows`] (RTR4 §22.13.3).
pub fn aabb_aabb_rows_with(
    backend: Backend,
    a: &Aabb,
    b_min: &[Real],
    b_max: &[Real],
    out: &mut [bool],
) -> Result<bool, BatchError> {
    let n = out.len();
    check_rows("b_min", n, b_min.len())?;
    check_rows("b_max", n, b_max.len())?;
    Ok(dispatch!(backend, aabb_aabb_rows(a, b_min, b_max, out)))
}

/// One ray against boxes given as flat coordinate rows (RTR4 §22.7.1): `out_hit[k]` and
/// `out_t[k]` are the answer of [`scalar::ray_aabb`] for the box `box_min[3k .. 3k + 3]`,
/// `box_max[3k .. 3k + 3]` (`out_t[k] = +∞` on a miss), on the best backend, written
/// straight into the outputs.
///
/// Returns `Ok(true)` when every box is valid in the sense of [`Aabb::new`], `Ok(false)`
/// otherwise, the answers written either way. Errors with [`BatchError::LengthMismatch`],
/// writing nothing, unless `out_t` has the length of `out_hit` and both row slices hold
/// `3 · out_hit.len()` values. Degenerate boxes and NaN fields as [`ray_aabb`]. Bound as
/// [`scalar::ray_aabb`] (conservative slabs widened by `2γ₃`); bit-identical to it on every
/// backend.
pub fn ray_aabb_rows(
    ray: &Ray,
    box_min: &[Real],
    box_max: &[Real],
    out_hit: &mut [bool],
    out_t: &mut [Real],
) -> Result<bool, BatchError> {
    ray_aabb_rows_with(best_backend(), ray, box_min, box_max, out_hit, out_t)
}

/// [`ray_aabb_rows`] on a chosen backend (an unavailable one runs `Scalar`).
///
/// Same errors, answers and validity flag as [`ray_aabb_rows`] (RTR4 §22.7.1).
pub fn ray_aabb_rows_with(
    backend: Backend,
    ray: &Ray,
    box_min: &[Real],
    box_max: &[Real],
    out_hit: &mut [bool],
    out_t: &mut [Real],
) -> Result<bool, BatchError> {
    let n = out_hit.len();
    check_len("out_t", n, out_t.len())?;
    check_rows("box_min", n, box_min.len())?;
    check_rows("box_max", n, box_max.len())?;
    Ok(dispatch!(
        backend,
        ray_aabb_rows(ray, box_min, box_max, out_hit, out_t)
    ))
}
