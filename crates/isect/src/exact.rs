//! Robust geometric predicates: signs computed exactly.
//!
//! Inputs are `f64` (an `f32` converts to `f64` without rounding, so both twins use these).
//! The orientations go through Shewchuk's adaptive arithmetic (the `robust` crate): a fast
//! floating-point filter, then exact expansion arithmetic only when the filter cannot decide.
//! Each returns the sign of the exact real value as `-1`, `0` or `1`.

/// Sign of a value as `-1`, `0` or `1` (`0` for NaN).
#[inline(always)]
fn sign(x: f64) -> i8 {
    if x > 0.0 {
        1
    } else if x < 0.0 {
        -1
    } else {
        0
    }
}

/// Sign of the 2D orientation of `(a, b, c)`: `1` counter-clockwise, `-1` clockwise, `0`
/// collinear. Exact while the adaptive expansions neither overflow nor underflow: always for
/// `f32` coordinates, and for `f64` coordinates of magnitude within about `[1e-140, 1e140]`
/// (callers with wider `f64` ranges fall back to [`Rational`]).
#[inline]
pub fn orient2d(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> i8 {
    let p = |v: [f64; 2]| robust::Coord { x: v[0], y: v[1] };
    sign(robust::orient2d(p(a), p(b), p(c)))
}

/// Sign of the 3D orientation of `d` against the plane through `(a, b, c)`: the sign of
/// `(a − d) · ((b − d) × (c − d))`. `1` when `d` lies below the plane (where `a, b, c` appear
/// counter-clockwise seen from above), `-1` above, `0` coplanar. Exact under the same range
/// condition as [`orient2d`] (about `[1e-70, 1e70]` for `f64`, always for `f32` coordinates).
#[inline]
pub fn orient3d(a: [f64; 3], b: [f64; 3], c: [f64; 3], d: [f64; 3]) -> i8 {
    let p = |v: [f64; 3]| robust::Coord3D {
        x: v[0],
        y: v[1],
        z: v[2],
    };
    sign(robust::orient3d(p(a), p(b), p(c), p(d)))
}

/// An exact rational, for the slow paths of filtered predicates.
pub type Rational = num_rational::BigRational;

/// The exact value of a finite float; `None` for NaN or infinity.
#[inline]
pub fn rational(x: f64) -> Option<Rational> {
    Rational::from_float(x)
}

/// Sign of an exact rational as `-1`, `0` or `1`.
#[inline]
pub fn sign_rational(x: &Rational) -> i8 {
    use num_traits::Signed;
    if x.is_positive() {
        1
    } else if x.is_negative() {
        -1
    } else {
        0
    }
}

/// The relative error bound used by the filters: 16 ulps of `f64` on the permanent (the sum of
/// the absolute values of the terms), generous against the at most ~8 roundings of a
/// degree-3 polynomial of differences.
const FILTER: f64 = 16.0 * f64::EPSILON;

/// Inputs larger than this skip the filter (its products could overflow).
const HUGE: f64 = 1e100;

/// Absolute slack for underflow: each of the filter's products can lose at most 2^-1074 to
/// underflow, magnified by later factors of at most 2·HUGE, far below this.
const UNDERFLOW: f64 = 1e-200;

/// Sign of the triple product `d · ((a − o) × (b − o))`, exactly, for finite inputs
/// (`0` when any input is not finite).
///
/// This is the edge function of ray/triangle tests (the Plücker or scaled-barycentric form):
/// it is antisymmetric in `a` and `b`, so two triangles sharing the edge `a b` see exactly
/// opposite signs and a ray can never pass between them. Filtered: computed in `f64` with a
/// forward error bound (relative, plus an absolute slack for underflow; inputs above 1e100
/// skip the filter), and only when the bound cannot decide, in rational arithmetic. Exact for
/// every finite input.
pub fn triple_sign(d: [f64; 3], a: [f64; 3], b: [f64; 3], o: [f64; 3]) -> i8 {
    let ax = a[0] - o[0];
    let ay = a[1] - o[1];
    let az = a[2] - o[2];
    let bx = b[0] - o[0];
    let by = b[1] - o[1];
    let bz = b[2] - o[2];
    let cx = ay * bz - az * by;
    let cy = az * bx - ax * bz;
    let cz = ax * by - ay * bx;
    let v = d[0] * cx + d[1] * cy + d[2] * cz;
    let perm = d[0].abs() * (ay.abs() * bz.abs() + az.abs() * by.abs())
        + d[1].abs() * (az.abs() * bx.abs() + ax.abs() * bz.abs())
        + d[2].abs() * (ax.abs() * by.abs() + ay.abs() * bx.abs());
    let max_abs = d
        .iter()
        .chain(&a)
        .chain(&b)
        .chain(&o)
        .fold(0.0f64, |m, x| m.max(x.abs()));
    // `max_abs <= HUGE` is false for NaN and infinity, which go to the exact path (answer 0).
    if max_abs <= HUGE && v.abs() > FILTER * perm + UNDERFLOW {
        return sign(v);
    }
    triple_sign_exact(d, a, b, o).unwrap_or(0)
}

fn triple_sign_exact(d: [f64; 3], a: [f64; 3], b: [f64; 3], o: [f64; 3]) -> Option<i8> {
    let q3 = |v: [f64; 3]| -> Option<[Rational; 3]> {
        Some([rational(v[0])?, rational(v[1])?, rational(v[2])?])
    };
    let (d, a, b, o) = (q3(d)?, q3(a)?, q3(b)?, q3(o)?);
    let ea = [&a[0] - &o[0], &a[1] - &o[1], &a[2] - &o[2]];
    let eb = [&b[0] - &o[0], &b[1] - &o[1], &b[2] - &o[2]];
    let c = [
        &ea[1] * &eb[2] - &ea[2] * &eb[1],
        &ea[2] * &eb[0] - &ea[0] * &eb[2],
        &ea[0] * &eb[1] - &ea[1] * &eb[0],
    ];
    Some(sign_rational(
        &(&d[0] * &c[0] + &d[1] * &c[1] + &d[2] * &c[2]),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn orient2d_signs() {
        assert_eq!(orient2d([0.0, 0.0], [1.0, 0.0], [0.0, 1.0]), 1);
        assert_eq!(orient2d([0.0, 0.0], [0.0, 1.0], [1.0, 0.0]), -1);
        assert_eq!(orient2d([0.0, 0.0], [1.0, 1.0], [2.0, 2.0]), 0);
        // Nearly collinear beyond double precision's naive reach.
        let e = f64::EPSILON;
        assert_eq!(
            orient2d([0.5, 0.5], [12.0, 12.0], [24.0, 24.0 + 24.0 * e]),
            1
        );
    }

    #[test]
    fn triple_sign_antisymmetric_and_exact() {
        let d = [0.1, 0.2, 1.0];
        let o = [0.3, -0.7, -5.0];
        let a = [1.0e-9, 3.0, 0.0];
        let b = [2.0, 1.0, 0.0];
        assert_eq!(triple_sign(d, a, b, o), -triple_sign(d, b, a, o));
        // A ray exactly through a vertex: zero.
        assert_eq!(
            triple_sign(
                [0.0, 0.0, 1.0],
                [0.0, 0.0, 3.0],
                [1.0, 0.0, 3.0],
                [0.0, 0.0, 0.0]
            ),
            0
        );
        // Differences that round in f64 but whose exact sign is known.
        let tiny = 1e-30;
        assert_eq!(
            triple_sign(
                [0.0, 0.0, 1.0],
                [1e10 + 1.0, 0.0, 0.0],
                [1e10 + 1.0, tiny, 0.0],
                [1e10, 0.0, 0.0]
            ),
            1
        );
        assert_eq!(triple_sign([f64::NAN, 0.0, 1.0], a, b, o), 0);
        // Underflowing products magnified by a huge factor (the filter must not trust them).
        assert_eq!(
            triple_sign(
                [1e300, 0.0, 0.0],
                [0.0, 1e-200, 0.0],
                [0.0, 0.0, 1e-200],
                [0.0; 3]
            ),
            1
        );
        assert_eq!(
            triple_sign(
                [-1e300, 0.0, 0.0],
                [0.0, 1e-200, 0.0],
                [0.0, 0.0, 1e-200],
                [0.0; 3]
            ),
            -1
        );
        assert_eq!(
            triple_sign(
                [1.0, 0.0, 0.0],
                [0.0, 1e-170, 0.0],
                [0.0, 0.0, 1e-170],
                [0.0; 3]
            ),
            1
        );
    }

    #[test]
    fn orient3d_signs() {
        let (a, b, c) = ([0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]);
        assert_eq!(orient3d(a, b, c, [0.0, 0.0, -1.0]), 1);
        assert_eq!(orient3d(a, b, c, [0.0, 0.0, 1.0]), -1);
        assert_eq!(orient3d(a, b, c, [5.0, 7.0, 0.0]), 0);
    }
}
