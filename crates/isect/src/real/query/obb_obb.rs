//! OBB against OBB by the separating axis test (RTR4 §22.13, which refers to Gottschalk et
//! al.; the 15-axis form of Gottschalk 1996 and Eberly).
//!
//! Two boxes `A = (cA, aᵢ, αᵢ)` and `B = (cB, bⱼ, βⱼ)` are disjoint exactly when one of 15 axes
//! separates their projections: the 3 face normals of each (`aᵢ`, `bⱼ`) and the 9 edge/edge
//! cross products `aᵢ × bⱼ`. On an axis `L` the boxes project to intervals with centres `cA·L`,
//! `cB·L` and radii `Σ αᵢ|aᵢ·L|`, `Σ βⱼ|bⱼ·L|`; `L` separates when
//! `|T·L| > rA + rB`, `T = cB − cA`. A cross product that is zero (parallel edges) is no
//! axis and is skipped.
//!
//! Degenerate input through the public fields: half-lengths are used by magnitude; zero
//! half-lengths make flat boxes, segments and points, which the 15 axes still decide exactly
//! (they are the face normals and edge products of the boxes' full frames); NaN gives
//! `false`.

use super::super::geom::Obb;
use super::super::{to_f64x3, Real, Vec3};
use super::Overlaps;
use crate::exact::{rational, Rational};
use glam::Vec3Swizzles;

/// Relative slack of [`sat`]: `256ε`, applied to `S = ‖T‖₁ + Σαᵢ + Σβⱼ`. The derivation in
/// [`sat`]'s doc needs `(7.5η + 18.4u)·S` for axes orthonormal within `η`; with the assumed
/// `η ≤ 16ε = 32u` that is `≈ 129ε`, so `256ε` leaves a factor two.
const KAPPA: Real = 256.0 * Real::EPSILON;
/// Absolute slack for gradual underflow: a few dozen operations, each off by at most half a
/// subnormal spacing, are covered by the smallest normal float (a subnormal constant would
/// cost a microcode assist on x86).
const UNDERFLOW: Real = Real::MIN_POSITIVE;

/// A 3×3 transpose through glam's matrix type of each twin (five shuffles for `Vec3A`).
trait Transpose3: Sized {
    fn transpose3(m: &[Self; 3]) -> [Self; 3];
}

impl Transpose3 for glam::Vec3A {
    #[inline(always)]
    fn transpose3(m: &[Self; 3]) -> [Self; 3] {
        let t = glam::Mat3A::from_cols(m[0], m[1], m[2]).transpose();
        [t.x_axis, t.y_axis, t.z_axis]
    }
}

impl Transpose3 for glam::DVec3 {
    #[inline(always)]
    fn transpose3(m: &[Self; 3]) -> [Self; 3] {
        let t = glam::DMat3::from_cols(m[0], m[1], m[2]).transpose();
        [t.x_axis, t.y_axis, t.z_axis]
    }
}

/// OBB/OBB overlap by the 15-axis separating axis test (Gottschalk et al., as RTR4 §22.13
/// refers to it). Closed: boxes that touch on a face, an edge or a corner overlap.
///
/// The book's form: `R = AᵀB` (`Rᵢⱼ = aᵢ·bⱼ`), `t = AᵀT`, and the 15 tests written with `R`,
/// `|R|` and `t` (the cross-axis projections through the identities of an orthonormal frame);
/// the centre on the B axes is projected directly (`bⱼ·T`, Eberly). The tests run three at a
/// time in SIMD lanes (R is held by its diagonals so that each group of three is a few
/// lane-wise products of rotated vectors): A's face axes, then B's (each group may end the test
/// early, as most separated pairs are found there), then the nine edge axes without branches.
///
/// **Conservative, not exact.** Gottschalk adds a small ε to every `|Rᵢⱼ|` so that nearly
/// parallel edges (`aᵢ × bⱼ ≈ 0`, both sides of a cross test within rounding of zero) do not
/// separate on noise. Here that ε is a derived absolute slack `Δ = 256ε·S + MIN_POSITIVE`
/// added to every right-hand side, `S = ‖T‖₁ + Σ|αᵢ| + Σ|βⱼ|` (computed; `MIN_POSITIVE`
/// covers underflow). For axes orthonormal within `η`
/// (`|aᵢ·aₖ − δᵢₖ| ≤ η`, the same for B), each of the 15 tests differs from the exact
/// projection test on the fields as given by at most `(7.5η + 18.4u)·S` (`u = ε/2`; rounding
/// of `R`, `t` and the products, `≤ 3η` from using `aₘ × aᵢ = ±aₙ`, `≤ 7.4η‖T‖` from using `t`
/// as coordinates of `T`), which `Δ` covers for `η ≤ 16ε`: then `sat` never says "separated"
/// for boxes that overlap or touch. Axes built in `Real` from a rotation (signed permutations,
/// a unit quaternion) are orthonormal to within a few ε. For axes only within the constructor's
/// [`UNIT_TOLERANCE`](super::super::geom::UNIT_TOLERANCE), the guarantee weakens to a
/// possible false "separated" for boxes overlapping by less than `≈ 7.5η·S`; use
/// [`sat_exact`].
///
/// It may say "overlap" for boxes separated by at most `2Δ` on every one of the 15 axes (in
/// units of the axis, which has length ≤ 1). On grid inputs with signed-permutation axes it
/// equals [`sat_exact`] (there the exact gaps are multiples of the grid step, far above `Δ`).
/// Every test asks `|c| ≤ r + Δ` (false for NaN), and all must hold, so NaN gives `false`.
#[inline]
pub fn sat(a: &Obb, b: &Obb) -> bool {
    // Lanes hold the three values of an index; `r1(v)` moves lane i+1 to lane i, `r2(v)` lane
    // i+2. R is kept by diagonals: `d0`, `d1`, `d2` have lane i = R[i][i+d] (indices mod 3),
    // so that every one of the 15 tests is a few lane-wise products of rotated vectors.
    #[inline(always)]
    fn r1(v: Vec3) -> Vec3 {
        v.yzx()
    }
    #[inline(always)]
    fn r2(v: Vec3) -> Vec3 {
        v.zxy()
    }
    let ea = a.half.abs();
    let eb = b.half.abs();
    let tv = b.center - a.center;
    let at = Vec3::transpose3(&a.axes);
    let bt = Vec3::transpose3(&b.axes);
    let d0 = at[0] * bt[0] + at[1] * bt[1] + at[2] * bt[2];
    let d1 = at[0] * r1(bt[0]) + at[1] * r1(bt[1]) + at[2] * r1(bt[2]);
    let d2 = at[0] * r2(bt[0]) + at[1] * r2(bt[1]) + at[2] * r2(bt[2]);
    let (q0, q1, q2) = (d0.abs(), d1.abs(), d2.abs());
    // t = (aᵢ·T), u = (bⱼ·T).
    let (tx, ty, tz) = (Vec3::splat(tv.x), Vec3::splat(tv.y), Vec3::splat(tv.z));
    let t = at[0] * tx + at[1] * ty + at[2] * tz;
    let u = bt[0] * tx + bt[1] * ty + bt[2] * tz;
    // Δ in every lane: S = Σ lanes of (|T| + α + β).
    let sv = tv.abs() + ea + eb;
    let slack = (sv + r1(sv) + r2(sv)) * KAPPA + Vec3::splat(UNDERFLOW);

    let (ea1, ea2, eb1, eb2) = (r1(ea), r2(ea), r1(eb), r2(eb));
    // Face axes of A, lane i: |tᵢ| ≤ αᵢ + Σⱼ βⱼ|Rᵢⱼ|.
    if !t
        .abs()
        .cmple(ea + q0 * eb + q1 * eb1 + q2 * eb2 + slack)
        .all()
    {
        return false;
    }
    // Face axes of B, lane j: |uⱼ| ≤ βⱼ + Σᵢ αᵢ|Rᵢⱼ|.
    let mut ok = u
        .abs()
        .cmple(eb + ea * q0 + r2(ea * q1) + r1(ea * q2) + slack);
    if !ok.all() {
        return false;
    }
    // Edge axes aᵢ × bⱼ with j = i + d, lane i: with (i₁, i₂) = (i+1, i+2),
    // centre tᵢ₂·Rᵢ₁ⱼ − tᵢ₁·Rᵢ₂ⱼ, rA = αᵢ₁|Rᵢ₂ⱼ| + αᵢ₂|Rᵢ₁ⱼ|, rB = βⱼ₊₁|Rᵢⱼ₊₂| + βⱼ₊₂|Rᵢⱼ₊₁|.
    let (t1, t2) = (r1(t), r2(t));
    // pₘ has lane i = R[i+1][i+1+m], sₘ has lane i = R[i+2][i+2+m].
    let (p0, p1, p2) = (r1(d0), r1(d1), r1(d2));
    let (s0, s1, s2) = (r2(d0), r2(d1), r2(d2));
    // d = 0: R[i1][i] = p2, R[i2][i] = s1; rB: β_{i+1}|R[i][i+2]| + β_{i+2}|R[i][i+1]|.
    let c = t2 * p2 - t1 * s1;
    let r = ea1 * s1.abs() + ea2 * p2.abs() + eb1 * q2 + eb2 * q1;
    ok &= c.abs().cmple(r + slack);
    // d = 1: R[i1][i+1] = p0, R[i2][i+1] = s2; rB: β_{i+2}|R[i][i]| + β_i|R[i][i+2]|.
    let c = t2 * p0 - t1 * s2;
    let r = ea1 * s2.abs() + ea2 * p0.abs() + eb2 * q0 + eb * q2;
    ok &= c.abs().cmple(r + slack);
    // d = 2: R[i1][i+2] = p1, R[i2][i+2] = s0; rB: β_i|R[i][i+1]| + β_{i+1}|R[i][i]|.
    let c = t2 * p1 - t1 * s0;
    let r = ea1 * s0.abs() + ea2 * p1.abs() + eb * q1 + eb1 * q0;
    ok &= c.abs().cmple(r + slack);
    ok.all()
}

// ---------------------------------------------------------------------------------------------
// Exact test.

/// `f64` filter: every axis quantity is evaluated with at most ~13 roundings relative to the
/// permanent (the same expression on absolute values); `32ε₆₄ = 64u` leaves a wide margin.
const FILTER: f64 = 32.0 * f64::EPSILON;
/// Absolute filter term, above any underflow error.
const FILTER_TINY: f64 = 1e-280;

type V = [f64; 3];

#[inline]
fn dot(a: V, b: V) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

#[inline]
fn abs3(a: V) -> V {
    [a[0].abs(), a[1].abs(), a[2].abs()]
}

#[inline]
fn cross(a: V, b: V) -> V {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// True only when `x·y == z·w` exactly: each product is split into its rounded value and its
/// exact rounding error by a fused multiply-add. Where that split may be inexact (products
/// near or in the subnormal range, or overflowing) it answers `false` ("not known equal"),
/// which only sends the axis on to the filter and the rational path.
#[inline]
fn products_equal(x: f64, y: f64, z: f64, w: f64) -> bool {
    let (p, q) = (x * y, z * w);
    if p != q {
        return false;
    }
    if p == 0.0 {
        return (x == 0.0 || y == 0.0) && (z == 0.0 || w == 0.0);
    }
    p.abs() > 1e-290 && p.is_finite() && x.mul_add(y, -p) == z.mul_add(w, -q)
}

/// The two boxes in `f64` (exact conversions) with half-lengths by magnitude.
struct Boxes {
    ca: V,
    cb: V,
    a: [V; 3],
    b: [V; 3],
    ha: V,
    hb: V,
}

/// What the filter says about one axis.
#[derive(Clone, Copy, PartialEq)]
enum Axis {
    Separates,
    DoesNot,
    Unsure,
}

impl Boxes {
    /// The filtered decision on axis `l` (computed `l`, and `labs` bounding `|l|` componentwise
    /// with the permanent of its evaluation).
    fn filter(&self, t: V, l: V, labs: V) -> Axis {
        let c = dot(t, l).abs();
        let mut r = 0.0;
        let mut perm = dot(abs3(t), labs);
        for k in 0..3 {
            r += self.ha[k] * dot(self.a[k], l).abs() + self.hb[k] * dot(self.b[k], l).abs();
            perm +=
                self.ha[k] * dot(abs3(self.a[k]), labs) + self.hb[k] * dot(abs3(self.b[k]), labs);
        }
        let g = c - r;
        if !(perm.is_finite() && g.is_finite()) {
            return Axis::Unsure;
        }
        let err = FILTER * perm + FILTER_TINY;
        if g > err {
            Axis::Separates
        } else if g < -err {
            Axis::DoesNot
        } else {
            Axis::Unsure
        }
    }

    /// The exact decision on axis `aᵢ` (`j = None`), `bⱼ` (`i = None`) or `aᵢ × bⱼ`; a zero
    /// cross product does not separate. `None` only on non-finite input.
    fn exact(&self, i: Option<usize>, j: Option<usize>) -> Option<bool> {
        let q3 = |v: V| -> Option<[Rational; 3]> {
            Some([rational(v[0])?, rational(v[1])?, rational(v[2])?])
        };
        let dotq = |x: &[Rational; 3], y: &[Rational; 3]| -> Rational {
            &x[0] * &y[0] + &x[1] * &y[1] + &x[2] * &y[2]
        };
        let a = [q3(self.a[0])?, q3(self.a[1])?, q3(self.a[2])?];
        let b = [q3(self.b[0])?, q3(self.b[1])?, q3(self.b[2])?];
        let (ca, cb) = (q3(self.ca)?, q3(self.cb)?);
        let (ha, hb) = (q3(self.ha)?, q3(self.hb)?);
        let l = match (i, j) {
            (Some(i), None) => a[i].clone(),
            (None, Some(j)) => b[j].clone(),
            (Some(i), Some(j)) => {
                let (x, y) = (&a[i], &b[j]);
                [
                    &x[1] * &y[2] - &x[2] * &y[1],
                    &x[2] * &y[0] - &x[0] * &y[2],
                    &x[0] * &y[1] - &x[1] * &y[0],
                ]
            }
            (None, None) => return Some(false),
        };
        let zero = Rational::from_integer(0.into());
        if l.iter().all(|x| *x == zero) {
            return Some(false);
        }
        let t = [&cb[0] - &ca[0], &cb[1] - &ca[1], &cb[2] - &ca[2]];
        let abs = |x: Rational| num_traits::Signed::abs(&x);
        let c = abs(dotq(&t, &l));
        let mut r = zero;
        for k in 0..3 {
            r += &ha[k] * abs(dotq(&a[k], &l)) + &hb[k] * abs(dotq(&b[k], &l));
        }
        Some(c > r)
    }
}

/// OBB/OBB overlap by the 15-axis separating axis test, decided exactly for the boxes as
/// given by their float fields (RTR4 §22.13; Gottschalk et al.).
///
/// Each axis (`aᵢ`, `bⱼ`, `aᵢ × bⱼ`, formed from the float axes) is projected directly:
/// separated when `|T·L| > Σ|αₖ||aₖ·L| + Σ|βₖ||bₖ·L|` for some axis, in exact arithmetic. A
/// cross product that is exactly zero (parallel edges; detected exactly with fused products)
/// is skipped. With exactly orthonormal axes this is the exact box/box test; with axes that
/// are only nearly orthonormal it is the 15-axis test of the parallelepipeds they span (the
/// definition [`sat`] is measured against).
///
/// **Exact decision** on every finite input, touching included: each axis is first decided in
/// `f64` with a forward error bound (`64u` of the permanent), and in rational arithmetic only
/// when the filter cannot tell. NaN or infinite fields give `false`.
pub fn sat_exact(a: &Obb, b: &Obb) -> bool {
    let bx = Boxes {
        ca: to_f64x3(a.center),
        cb: to_f64x3(b.center),
        a: [
            to_f64x3(a.axes[0]),
            to_f64x3(a.axes[1]),
            to_f64x3(a.axes[2]),
        ],
        b: [
            to_f64x3(b.axes[0]),
            to_f64x3(b.axes[1]),
            to_f64x3(b.axes[2]),
        ],
        ha: to_f64x3(a.half.abs()),
        hb: to_f64x3(b.half.abs()),
    };
    let finite = bx
        .ca
        .iter()
        .chain(&bx.cb)
        .chain(&bx.ha)
        .chain(&bx.hb)
        .chain(bx.a.iter().flatten())
        .chain(bx.b.iter().flatten())
        .all(|x| x.is_finite());
    if !finite {
        return false;
    }
    let t = [
        bx.cb[0] - bx.ca[0],
        bx.cb[1] - bx.ca[1],
        bx.cb[2] - bx.ca[2],
    ];
    // T is rounded: its error is a part of the permanent's budget (one more rounding).
    let mut unsure: [(Option<usize>, Option<usize>); 15] = [(None, None); 15];
    let mut n_unsure = 0;
    let mut consider = |i: Option<usize>, j: Option<usize>, verdict: Axis| -> bool {
        match verdict {
            Axis::Separates => true,
            Axis::DoesNot => false,
            Axis::Unsure => {
                unsure[n_unsure] = (i, j);
                n_unsure += 1;
                false
            }
        }
    };
    for i in 0..3 {
        let l = bx.a[i];
        if consider(Some(i), None, bx.filter(t, l, abs3(l))) {
            return false;
        }
    }
    for j in 0..3 {
        let l = bx.b[j];
        if consider(None, Some(j), bx.filter(t, l, abs3(l))) {
            return false;
        }
    }
    for i in 0..3 {
        for j in 0..3 {
            let (x, y) = (bx.a[i], bx.b[j]);
            let verdict = bx.filter(t, cross(x, y), cross_abs(x, y));
            // A decided axis is non-zero (an exactly zero cross product has equal products,
            // so it computes as zero and the filter is unsure). An unsure one that is exactly
            // zero (parallel edges) is no axis: skip it without rational arithmetic.
            if verdict == Axis::Unsure
                && products_equal(x[1], y[2], x[2], y[1])
                && products_equal(x[2], y[0], x[0], y[2])
                && products_equal(x[0], y[1], x[1], y[0])
            {
                continue;
            }
            if consider(Some(i), Some(j), verdict) {
                return false;
            }
        }
    }
    for &(i, j) in &unsure[..n_unsure] {
        match bx.exact(i, j) {
            Some(true) | None => return false,
            Some(false) => {}
        }
    }
    true
}

/// The componentwise permanent of `a × b`: `(|a₁||b₂| + |a₂||b₁|, …)`.
#[inline]
fn cross_abs(a: V, b: V) -> V {
    let (a, b) = (abs3(a), abs3(b));
    [
        a[1] * b[2] + a[2] * b[1],
        a[2] * b[0] + a[0] * b[2],
        a[0] * b[1] + a[1] * b[0],
    ]
}

/// The default OBB/OBB test: [`sat`] (conservative, see its bound).
impl Overlaps<Obb> for Obb {
    #[inline]
    fn overlaps(&self, other: &Obb) -> bool {
        sat(self, other)
    }
}
