//! AABB and k-DOP construction (RTR4 §22.3.1).
//!
//! Both are the tightest volumes of their kind: the AABB takes the extreme coordinates, and
//! each k-DOP slab takes the extreme projections `n_i · p` on the book's integer normals
//! ([`Kdop::normal`]). A coordinate is stored as it is, so an AABB is exact with no rounding at
//! all. A projection `±x ± y ± z` may not be representable; it is then rounded *outward* (the
//! upper end up, the lower end down) to the nearest representable value, so that every input
//! point satisfies `min[i] ≤ n_i · p ≤ max[i]` in exact rational arithmetic and no tighter
//! representable slab would.

use super::super::geom::{Aabb, Kdop};
use super::super::{to_f64x3, Real, Vec3};
use super::BoundError;

/// True in the `f32` twin.
pub(crate) const IS_F32: bool = Real::EPSILON > 1e-10;
/// The twin's precision by name, for [`BoundError::Overflow`].
pub(crate) const PRECISION: &str = if IS_F32 { "f32" } else { "f64" };

/// A k-DOP with, for every slab, the index of an input point on each of its two planes (the
/// extremal points DiTO and EPOS start from).
///
/// RTR4 §22.3.1 and §22.3.4. The slab ends are the exact extreme projections rounded outward
/// (see the module documentation). The recorded point's exact projection rounds outward to
/// the stored end: it equals the end whenever the extreme projection is representable, and
/// lies within one unit in the last place inside it otherwise. When the sums are provably
/// exact (the `f32` twin, coordinates within a factor of about 2^28 of each other) it is the
/// lowest-index point with the extreme projection; otherwise the lowest-index point among
/// those whose projections round to the end.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KdopExtremes<const N: usize> {
    /// The k-DOP.
    pub kdop: Kdop<N>,
    /// For slab `i`, the index of a point with `n_i · p = kdop.min[i]`.
    pub min_index: [u32; N],
    /// For slab `i`, the index of a point with `n_i · p = kdop.max[i]`.
    pub max_index: [u32; N],
}

/// The AABB of a point set (RTR4 §22.3.1): the smallest and largest coordinate on each axis.
///
/// Exact: the corners are input coordinates, so the box is the tightest closed box holding
/// every point, with no rounding. One point gives a zero-size box; flat input a flat box.
/// Errors: [`BoundError::Empty`] for no point, [`BoundError::NonFinite`] with the index of the
/// first point with a NaN or infinite coordinate.
pub fn aabb(points: &[Vec3]) -> Result<Aabb, BoundError> {
    let first = *points.first().ok_or(BoundError::Empty)?;
    let (mut min, mut max) = (first, first);
    for (i, &p) in points.iter().enumerate() {
        if !p.is_finite() {
            return Err(BoundError::NonFinite { index: i });
        }
        min = min.min(p);
        max = max.max(p);
    }
    Ok(Aabb { min, max })
}

/// The k-DOP of a point set with its extremal pairs (RTR4 §22.3.1): for each of the `N` fixed
/// integer normals, the interval of the projections `n_i · p` and a point attaining each end.
/// `N` is 3, 7, 9 or 13 (the 6-, 14-, 18- and 26-DOP).
///
/// Exact containment: each end is the exact extreme projection rounded outward to the
/// nearest representable value (not a few ulps tighter, as [`Kdop::from_points`] may be), so
/// `min[i] ≤ n_i · p ≤ max[i]` holds in rational arithmetic for every input point, and each
/// end is the tightest representable one. Projections are summed in `f64`; when the sums
/// cannot all be proven exact (always in the `f64` twin, and in the `f32` twin when the
/// coordinates span more than about 2^28 in magnitude) a second pass re-examines, with
/// error-free transformations, the points within the rounding error bound of each extreme.
///
/// Degenerate input is fine: one point gives `min = max` on every slab; flat input gives a
/// flat k-DOP. Errors: [`BoundError::Empty`], [`BoundError::NonFinite`] (first offending
/// index), [`BoundError::TooMany`] beyond `u32::MAX` points, and [`BoundError::Overflow`]
/// when a projection of finite coordinates overflows the precision (coordinates near the
/// largest finite value).
pub fn kdop<const N: usize>(points: &[Vec3]) -> Result<KdopExtremes<N>, BoundError> {
    if points.is_empty() {
        return Err(BoundError::Empty);
    }
    if u32::try_from(points.len()).is_err() {
        return Err(BoundError::TooMany { got: points.len() });
    }
    let nrm: [[f64; 3]; N] = core::array::from_fn(|i| to_f64x3(Kdop::<N>::normal(i)));
    let mut lo = [f64::INFINITY; N];
    let mut hi = [f64::NEG_INFINITY; N];
    let mut lo_i = [0u32; N];
    let mut hi_i = [0u32; N];
    // Smallest non-zero |coordinate| (only the f32 twin's exactness window needs it).
    let mut small = f64::INFINITY;
    for (i, p) in points.iter().enumerate() {
        if !p.is_finite() {
            return Err(BoundError::NonFinite { index: i });
        }
        let q = to_f64x3(*p);
        for k in 0..N {
            let s = project(&nrm, k, &q);
            if s < lo[k] {
                lo[k] = s;
                lo_i[k] = i as u32;
            }
            if s > hi[k] {
                hi[k] = s;
                hi_i[k] = i as u32;
            }
        }
        if IS_F32 && N > 3 {
            for c in q {
                let a = c.abs();
                if a != 0.0 && a < small {
                    small = a;
                }
            }
        }
    }
    // Largest |coordinate|, from the three axis slabs.
    let mut big = 0.0f64;
    for k in 0..3.min(N) {
        big = big.max(lo[k].abs()).max(hi[k].abs());
    }
    let overflow = BoundError::Overflow {
        precision: PRECISION,
    };
    if lo.iter().chain(hi.iter()).any(|s| !s.is_finite()) {
        return Err(overflow);
    }
    let exact_sums = N == 3 || (IS_F32 && f32_sums_exact(small, big));
    let mut min = [0.0 as Real; N];
    let mut max = [0.0 as Real; N];
    if exact_sums {
        for k in 0..N {
            min[k] = round_down_real(lo[k]);
            max[k] = round_up_real(hi[k]);
        }
    } else {
        // Each computed sum of three exact products is within `err` of the exact value
        // (γ₂ · (|a| + |b| + |c|) ≤ 2.0001u · 3·big, with slack). The exact extreme point's
        // computed projection is within 2·err of the computed extreme: re-examine those.
        let err = big * (6.5 * f64::EPSILON * 0.5);
        let lo_thr: [f64; N] = core::array::from_fn(|k| lo[k] + 2.5 * err);
        let hi_thr: [f64; N] = core::array::from_fn(|k| hi[k] - 2.5 * err);
        let mut best_lo = [Real::INFINITY; N];
        let mut best_hi = [Real::NEG_INFINITY; N];
        for (i, p) in points.iter().enumerate() {
            let q = to_f64x3(*p);
            for k in 0..N {
                let s = project(&nrm, k, &q);
                let t = [nrm[k][0] * q[0], nrm[k][1] * q[1], nrm[k][2] * q[2]];
                if s <= lo_thr[k] {
                    let r = sum3_round_down(t).ok_or(overflow.clone())?;
                    if r < best_lo[k] {
                        best_lo[k] = r;
                        lo_i[k] = i as u32;
                    }
                }
                if s >= hi_thr[k] {
                    let r = sum3_round_up(t).ok_or(overflow.clone())?;
                    if r > best_hi[k] {
                        best_hi[k] = r;
                        hi_i[k] = i as u32;
                    }
                }
            }
        }
        min = best_lo;
        max = best_hi;
    }
    if min.iter().chain(max.iter()).any(|s| !s.is_finite()) {
        return Err(overflow);
    }
    Ok(KdopExtremes {
        kdop: Kdop { min, max },
        min_index: lo_i,
        max_index: hi_i,
    })
}

/// `n_k · q` in `f64`. The products are exact (components 0 and ±1); for the axes the value
/// is the coordinate itself.
#[inline(always)]
fn project<const N: usize>(nrm: &[[f64; 3]; N], k: usize, q: &[f64; 3]) -> f64 {
    match k {
        0..=2 => q[k],
        _ => nrm[k][0] * q[0] + nrm[k][1] * q[1] + nrm[k][2] * q[2],
    }
}

/// Whether every `±x ± y ± z` of `f32` coordinates is exact in `f64`: all coordinates are
/// multiples of the unit in the last place of the smallest non-zero one, `q`, and every
/// partial sum is below `4·big`, so `big ≤ 2^51 · q` suffices.
fn f32_sums_exact(small: f64, big: f64) -> bool {
    if small == f64::INFINITY {
        return true; // every coordinate is zero
    }
    // Binary exponent of `small` (a normal f64, since it came from an f32).
    let e = ((small.to_bits() >> 52) & 0x7ff) as i32 - 1023;
    // ulp of an f32 with that exponent (subnormal f32s have ulp 2^-149).
    let ulp_exp = e.max(-126) - 23;
    big <= pow2(ulp_exp + 51)
}

/// `2^e` for `e` in the normal `f64` exponent range.
#[inline]
pub(crate) fn pow2(e: i32) -> f64 {
    let e = e.clamp(-1022, 1023);
    f64::from_bits(((e + 1023) as u64) << 52)
}

/// The smallest twin value `≥ x` (`x` finite or infinite; NaN stays NaN).
#[inline]
pub(crate) fn round_up_real(x: f64) -> Real {
    let r = x as Real;
    if (r as f64) < x {
        r.next_up()
    } else {
        r
    }
}

/// The largest twin value `≤ x`.
#[inline]
pub(crate) fn round_down_real(x: f64) -> Real {
    let r = x as Real;
    if (r as f64) > x {
        r.next_down()
    } else {
        r
    }
}

/// Knuth's error-free sum: `a + b = s + e` exactly (no overflow assumed).
#[inline(always)]
pub(crate) fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    let e = (a - (s - bb)) + (b - bb);
    (s, e)
}

/// Sign (−1, 0, 1) of the exact sum of up to 8 finite terms whose partial sums do not
/// overflow: Shewchuk's grow-expansion builds a non-overlapping expansion, whose largest
/// non-zero component carries the sign.
pub(crate) fn exact_sum_sign(terms: &[f64]) -> i8 {
    let mut e = [0.0f64; 8];
    let mut len = 0usize;
    for &x in terms.iter().take(8) {
        let mut q = x;
        for c in e.iter_mut().take(len) {
            let (s, h) = two_sum(q, *c);
            *c = h;
            q = s;
        }
        if let Some(slot) = e.get_mut(len) {
            *slot = q;
            len += 1;
        }
    }
    for &c in e.iter().take(len).rev() {
        if c > 0.0 {
            return 1;
        }
        if c < 0.0 {
            return -1;
        }
    }
    0
}

/// The smallest twin value `≥ t[0] + t[1] + t[2]` (exact sum), or `None` when it overflows.
pub(crate) fn sum3_round_up(t: [f64; 3]) -> Option<Real> {
    let (s1, e1) = two_sum(t[0], t[1]);
    let (s2, e2) = two_sum(s1, t[2]);
    let s = s2 + (e1 + e2);
    if !s.is_finite() {
        return None;
    }
    let mut r = s as Real;
    for _ in 0..16 {
        if !r.is_finite() {
            return None;
        }
        if exact_sum_sign(&[t[0], t[1], t[2], -(r as f64)]) <= 0 {
            return Some(r);
        }
        r = r.next_up();
    }
    // Unreachable in practice (the cascaded sum is within a few ulps); a safe bound anyway.
    let a = (t[0].abs() + t[1].abs() + t[2].abs()) * (1.0 + 4.0 * f64::EPSILON);
    let r = round_up_real(a.next_up());
    r.is_finite().then_some(r)
}

/// The largest twin value `≤ t[0] + t[1] + t[2]`, or `None` when it overflows.
pub(crate) fn sum3_round_down(t: [f64; 3]) -> Option<Real> {
    sum3_round_up([-t[0], -t[1], -t[2]]).map(|r| -r)
}
