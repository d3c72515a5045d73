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
/// Absolute slack for gradual underflow.
const UNDERFLOW: Real = Real::MIN_POSITIVE * Real::EPSILON * 64.0;

#[inline(always)]
fn transpose(m: [Vec3; 3]) -> [Vec3; 3] {
    [
        Vec3::new(m[0].x, m[1].x, m[2].x),
        Vec3::new(m[0].y, m[1].y, m[2].y),
        Vec3::new(m[0].z, m[1].z, m[2].z),
    ]
}

/// OBB/OBB overlap by the 15-axis separating axis test (Gottschalk et al., as RTR4 §22.13
/// refers to it). Closed: boxes that touch on a face, an edge or a corner overlap.
///
/// The book's form: `R = AᵀB` (`Rᵢⱼ = aᵢ·bⱼ`), `t = AᵀT`, and the 15 tests written with `R`,
/// `|R|` and `t` (the cross-axis projections through the identities of an orthonormal frame);
/// the centre on the B axes is projected directly (`bⱼ·T`, Eberly). All 15 tests are evaluated
/// without branches and combined.
///
/// **Conservative, not exact.** Gottschalk adds a small ε to every `|Rᵢⱼ|` so that nearly
/// parallel edges (`aᵢ × bⱼ ≈ 0`, both sides of a cross test within rounding of zero) do not
/// separate on noise. Here that ε is a derived absolute slack `Δ = 256ε·S + η₀` added to every
/// right-hand side, `S = ‖T‖₁ + Σ|αᵢ| + Σ|βⱼ|` (computed). For axes orthonormal within `η`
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
/// Every comparison is written as `!(|c| ≤ r + Δ)`, so NaN gives `false`.
#[inline]
pub fn sat(a: &Obb, b: &Obb) -> bool {
    let ea = a.half.abs();
    let eb = b.half.abs();
    let tv = b.center - a.center;
    let at = transpose(a.axes);
    let bt = transpose(b.axes);
    // r[i] = row i of R = (aᵢ·b₀, aᵢ·b₁, aᵢ·b₂).
    let row = |v: Vec3| bt[0] * v.x + bt[1] * v.y + bt[2] * v.z;
    let r = [row(a.axes[0]), row(a.axes[1]), row(a.axes[2])];
    let q = [r[0].abs(), r[1].abs(), r[2].abs()];
    // t = (aᵢ·T), u = (bⱼ·T).
    let t = at[0] * tv.x + at[1] * tv.y + at[2] * tv.z;
    let u = bt[0] * tv.x + bt[1] * tv.y + bt[2] * tv.z;
    let slack = KAPPA * (tv.abs() + ea + eb).element_sum() + UNDERFLOW;

    // Face axes of A: |tᵢ| ≤ αᵢ + Σⱼ βⱼ|Rᵢⱼ|.
    let rb_a = Vec3::new(q[0].dot(eb), q[1].dot(eb), q[2].dot(eb));
    let mut ok = t.abs().cmple(ea + rb_a + slack);
    // Face axes of B: |uⱼ| ≤ βⱼ + Σᵢ αᵢ|Rᵢⱼ|.
    let ra_b = q[0] * ea.x + q[1] * ea.y + q[2] * ea.z;
    ok &= u.abs().cmple(eb + ra_b + slack);
    // Edge axes aᵢ × bⱼ, lanes over j: with (i₁, i₂) = (i+1, i+2) mod 3,
    // centre tᵢ₂·Rᵢ₁ⱼ − tᵢ₁·Rᵢ₂ⱼ, rA = αᵢ₁|Rᵢ₂ⱼ| + αᵢ₂|Rᵢ₁ⱼ|, rB = βⱼ₁|Rᵢⱼ₂| + βⱼ₂|Rᵢⱼ₁|.
    let (eb1, eb2) = (eb.yzx(), eb.zxy());
    let (ta, ra) = (t.to_array(), ea.to_array());
    for i in 0..3 {
        let (i1, i2) = ((i + 1) % 3, (i + 2) % 3);
        let centre = r[i1] * ta[i2] - r[i2] * ta[i1];
        let rad_a = q[i2] * ra[i1] + q[i1] * ra[i2];
        let rad_b = eb1 * q[i].zxy() + eb2 * q[i].yzx();
        ok &= centre.abs().cmple(rad_a + rad_b + slack);
    }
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
            let zero = products_equal(x[1], y[2], x[2], y[1])
                && products_equal(x[2], y[0], x[0], y[2])
                && products_equal(x[0], y[1], x[1], y[0]);
            if zero {
                continue;
            }
            let l = cross(x, y);
            let labs = cross_abs(x, y);
            if consider(Some(i), Some(j), bx.filter(t, l, labs)) {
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
