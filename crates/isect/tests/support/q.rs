//! Exact rational arithmetic on `f64` inputs (every `f32` and `f64` is a rational number).

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{Signed, Zero};
use std::cmp::Ordering;

/// An exact rational.
pub type Q = BigRational;
/// An exact 3-vector.
pub type Q3 = [Q; 3];

/// The exact value of a finite float. Panics on NaN or infinity (tests only feed finite).
pub fn q(x: f64) -> Q {
    BigRational::from_float(x).expect("finite float")
}

/// An integer as a rational.
pub fn qi(x: i64) -> Q {
    Q::from_integer(BigInt::from(x))
}

/// The exact value of a float triple.
pub fn q3(v: [f64; 3]) -> Q3 {
    [q(v[0]), q(v[1]), q(v[2])]
}

pub fn add(a: &Q3, b: &Q3) -> Q3 {
    [&a[0] + &b[0], &a[1] + &b[1], &a[2] + &b[2]]
}

pub fn sub(a: &Q3, b: &Q3) -> Q3 {
    [&a[0] - &b[0], &a[1] - &b[1], &a[2] - &b[2]]
}

pub fn scale(a: &Q3, s: &Q) -> Q3 {
    [&a[0] * s, &a[1] * s, &a[2] * s]
}

pub fn dot(a: &Q3, b: &Q3) -> Q {
    &a[0] * &b[0] + &a[1] * &b[1] + &a[2] * &b[2]
}

pub fn cross(a: &Q3, b: &Q3) -> Q3 {
    [
        &a[1] * &b[2] - &a[2] * &b[1],
        &a[2] * &b[0] - &a[0] * &b[2],
        &a[0] * &b[1] - &a[1] * &b[0],
    ]
}

pub fn neg(a: &Q3) -> Q3 {
    [-&a[0], -&a[1], -&a[2]]
}

pub fn zero() -> Q {
    Q::zero()
}

pub fn zero3() -> Q3 {
    [Q::zero(), Q::zero(), Q::zero()]
}

pub fn is_zero3(a: &Q3) -> bool {
    a.iter().all(|x| x.is_zero())
}

/// Sign as -1, 0, 1.
pub fn sgn(x: &Q) -> i8 {
    match x.cmp(&Q::zero()) {
        Ordering::Less => -1,
        Ordering::Equal => 0,
        Ordering::Greater => 1,
    }
}

pub fn abs(x: &Q) -> Q {
    x.abs()
}

pub fn min(a: &Q, b: &Q) -> Q {
    if a <= b {
        a.clone()
    } else {
        b.clone()
    }
}

pub fn max(a: &Q, b: &Q) -> Q {
    if a >= b {
        a.clone()
    } else {
        b.clone()
    }
}

/// Nearest f64 to a rational (for comparing computed t, u, v with the exact value).
pub fn to_f64(x: &Q) -> f64 {
    use num_traits::ToPrimitive;
    // BigRational → f64 via numerator/denominator; precise enough to measure float error.
    let n = x.numer().to_f64().unwrap_or(f64::NAN);
    let d = x.denom().to_f64().unwrap_or(f64::NAN);
    if n.is_finite() && d.is_finite() && d != 0.0 {
        return n / d;
    }
    // Huge numerator/denominator: scale down by shifting.
    let nb = x.numer().bits() as i64;
    let db = x.denom().bits() as i64;
    let shift = nb.max(db) - 1000;
    let n2: BigInt = x.numer() >> (shift.max(0) as usize);
    let d2: BigInt = x.denom() >> (shift.max(0) as usize);
    n2.to_f64().unwrap_or(f64::NAN) / d2.to_f64().unwrap_or(f64::NAN)
}

/// Sign of `(a − d) · ((b − d) × (c − d))`: the orient3d predicate, exactly.
pub fn orient3d(a: &Q3, b: &Q3, c: &Q3, d: &Q3) -> i8 {
    sgn(&dot(&sub(a, d), &cross(&sub(b, d), &sub(c, d))))
}

/// Sign of the 2D cross `(b − a) × (c − a)`.
pub fn orient2d(a: &[Q; 2], b: &[Q; 2], c: &[Q; 2]) -> i8 {
    sgn(&((&b[0] - &a[0]) * (&c[1] - &a[1]) - (&b[1] - &a[1]) * (&c[0] - &a[0])))
}

/// True when `x` lies in `[lo, hi]` (inclusive, closed).
pub fn in_closed(x: &Q, lo: &Q, hi: &Q) -> bool {
    lo <= x && x <= hi
}
