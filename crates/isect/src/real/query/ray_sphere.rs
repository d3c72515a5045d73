//! Ray/sphere intersection (RTR4 §22.6): the algebraic solution of the quadratic (§22.6.1) and
//! the book's optimized geometric solution with early rejections (§22.6.2).
//!
//! ## Convention
//! The sphere is the closed ball `|p − c| ≤ r`; the ray is the closed segment
//! `{o + t·d : t ∈ [t_min, t_max]}` (either end may be infinite; `d` need not be unit length,
//! `t` is measured in multiples of `d`). A hit is the first point of the ball on the segment:
//! `t = max(t_enter, t_min)`, so a ray starting inside or on the sphere hits at `t_min`. A
//! tangent ray hits. A zero direction makes the segment the single point `o` (hit at `t_min`
//! when `o` is in the ball).
//!
//! ## Exactness
//! Every decision here is **exact**: it agrees with rational arithmetic on every finite input,
//! tangency and "the segment ends exactly on the surface" included. Along `o + t·d` the squared
//! distance to the centre minus `r²` is the convex quadratic
//! `g(t) = a t² + 2β t + γ` with `f = o − c`, `a = d·d`, `β = f·d`, `γ = f·f − r²`, whose
//! discriminant (over 4) is `Δ = β² − aγ`. The segment meets the ball exactly when
//!
//! * `g(t_min) ≤ 0` (it starts inside), or
//! * the closest approach `t* = −β/a` lies after `t_min` (`a·t_min + β < 0`), `Δ ≥ 0`, and the
//!   entry `t₀ = t* − √Δ/a` is not after `t_max` (`a·t_max + β > 0`, or `g(t_max) ≤ 0`).
//!
//! These are signs of polynomials in the inputs. Each is evaluated in floating point together
//! with a forward error bound (a semi-static filter: `|computed − exact| ≤ C·u·P` where `u` is
//! the unit roundoff and `P` the value of the same expression on absolute values); a sign is
//! trusted only when the value is farther from zero than the bound. Inputs whose magnitudes
//! could underflow or overflow the bound's model (`|d|² < 10⁻¹²`, `|o−c|² + r² < 10⁻¹²` or
//! `|d|²(|o−c|² + r²) > 10³⁰` in `f32`; `10⁻¹²⁰` and `10³⁰⁰` in `f64`), and the rare inputs
//! whose signs the filter cannot certify (tangency, an end exactly on the surface), go to a
//! slow path: the same filter in `f64` (which certifies almost every `f32` input), then exact
//! rational arithmetic.
//!
//! ## Accuracy of `t`
//! The reported `t` is `t_min` exactly when the segment starts in the ball. Otherwise it is the
//! rounded root, clamped to `[t_min, t_max]`, with (for the `*_interval` forms, both ends)
//!
//! `|t − t_exact| ≤ (8u·(B + S) + 2·min(√E, E/S)) / a + 8u·|t_exact|`,
//!
//! where `B = Σ|fᵢ dᵢ|`, `S = √Δ`, `E = 24u·a·(f·f + r²)` and `u = Real::EPSILON / 2`. The
//! `min(√E, E/S)` term is the usual loss near tangency (a root of a nearly double quadratic is
//! only known to about the square root of the precision); away from tangency the error is a few
//! ulps relative to the scale `(B + S)/a` of the problem.
//!
//! Non-finite data: a NaN anywhere (origin, direction, centre, radius, `t_min`, `t_max`), a
//! non-finite origin, direction, centre or radius, a negative radius (an empty ball), or an
//! empty interval (`t_min > t_max`, `t_min = +∞` or `t_max = −∞`) gives no hit.

use super::super::geom::{Ray, RayHit, Sphere};
use super::super::{Real, Vec3};
use super::RayCast;
use crate::exact::{rational, sign_rational, Rational};
use core::ops::{Add, Div, Mul, Neg, Sub};

/// The floating-point operations the filtered kernel needs, for `Real` (the fast path) and for
/// `f64` (the first stage of the exact path), with the filter constants of each precision.
trait Fp:
    Copy
    + PartialOrd
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    const ZERO: Self;
    const INF: Self;
    const NEG_INF: Self;
    /// Bound factor of `γ = g(0)` against `f·f + r²` (≥ γ₆/(1−γ₆), rounded up).
    const C_GAMMA: Self;
    /// Certifies the sign of `β` when `β² > C_BETA·Q` (≥ γ₄²/(1−γ₁₀), rounded up).
    const C_BETA: Self;
    /// Bound factor of `σ(t) = a·t + β` against `|a·t| + B + ETA` (≥ γ₅/(1−γ₄), rounded up).
    const C_SIGMA: Self;
    /// Bound factor of `g(t)` against `W = a t² + f·f + r²` (≥ 2γ₇/(1−γ₇), rounded up).
    const C_G: Self;
    /// Bound factor of `Δ` against `Q = a·(f·f + r²)` (≥ 2γ₁₁/(1−γ₁₀), rounded up).
    const C_DELTA: Self;
    /// Smallest `a = d·d` and `f·f + r²` for which underflow is negligible in the bounds.
    const A_MIN: Self;
    /// Largest `Q` and `W` for which no intermediate can overflow.
    const BIG: Self;
    /// Absolute slack of the `σ` bound, covering underflow of the products `fᵢdᵢ` and `a·t`.
    const ETA: Self;
    fn abs(self) -> Self;
    fn sqrt(self) -> Self;
    fn copysign(self, sign: Self) -> Self;
}

macro_rules! impl_fp {
    ($t:ty, $amin:expr, $big:expr, $eta:expr) => {
        impl Fp for $t {
            const ZERO: Self = 0.0;
            const INF: Self = <$t>::INFINITY;
            const NEG_INF: Self = <$t>::NEG_INFINITY;
            const C_GAMMA: Self = 8.0 * (<$t>::EPSILON * 0.5);
            const C_BETA: Self = 20.0 * (<$t>::EPSILON * 0.5) * (<$t>::EPSILON * 0.5);
            const C_SIGMA: Self = 6.0 * (<$t>::EPSILON * 0.5);
            const C_G: Self = 16.0 * (<$t>::EPSILON * 0.5);
            const C_DELTA: Self = 24.0 * (<$t>::EPSILON * 0.5);
            const A_MIN: Self = $amin;
            const BIG: Self = $big;
            const ETA: Self = $eta;
            #[inline(always)]
            fn abs(self) -> Self {
                <$t>::abs(self)
            }
            #[inline(always)]
            fn sqrt(self) -> Self {
                <$t>::sqrt(self)
            }
            #[inline(always)]
            fn copysign(self, sign: Self) -> Self {
                <$t>::copysign(self, sign)
            }
        }
    };
}
// f32: products of the gated quantities stay above 1e-37 (normal), underflow errors (~1e-45)
// are far below every bound, and nothing exceeds a few times 1e30 < 3.4e38.
impl_fp!(f32, 1e-12, 1e30, 1e-28);
// f64: the same margins at 1e-120 / 1e300 (underflow unit ~1e-324).
impl_fp!(f64, 1e-120, 1e300, 1e-250);

#[inline(always)]
fn dot<T: Fp>(x: [T; 3], y: [T; 3]) -> T {
    x[0] * y[0] + x[1] * y[1] + x[2] * y[2]
}

/// `max`/`min` that return the second argument when the comparison fails (NaN), so they
/// compile to a single instruction.
#[inline(always)]
fn fmax<T: Fp>(x: T, y: T) -> T {
    if x > y {
        x
    } else {
        y
    }
}
#[inline(always)]
fn fmin<T: Fp>(x: T, y: T) -> T {
    if x < y {
        x
    } else {
        y
    }
}

/// The coefficients of `g(t) = a t² + 2βt + γ` and the magnitudes their bounds need.
#[derive(Clone, Copy)]
struct Quad<T> {
    /// `o − c`.
    f: [T; 3],
    /// The direction.
    d: [T; 3],
    /// `d·d`.
    a: T,
    /// `f·d`.
    beta: T,
    /// `β²` (as rounded).
    bb: T,
    /// `f·f + r²`.
    sum: T,
    /// `f·f − r²` (`g(0)`).
    gamma: T,
    /// `a·sum`: bounds the error of `Δ`.
    q: T,
}

/// The coefficients, or `None` when the magnitudes leave the filter's safe range (the caller
/// then takes the slow path). NaN inputs fail the gates.
#[inline(always)]
fn quad<T: Fp>(o: [T; 3], d: [T; 3], c: [T; 3], r: T) -> Option<Quad<T>> {
    let f = [o[0] - c[0], o[1] - c[1], o[2] - c[2]];
    gate(f, d, dot(d, d), dot(f, f), dot(f, d), r)
}

/// [`quad`] for a ray and a sphere of the twin, with the vector unit's dot products (`d·d`
/// precomputed by the ray).
#[inline(always)]
fn quad_vec(ray: &Ray, c: Vec3, r: Real) -> Option<Quad<Real>> {
    let (f, d) = (ray.origin - c, ray.dir());
    gate(
        f.to_array(),
        d.to_array(),
        ray.dir_len2(),
        f.dot(f),
        f.dot(d),
        r,
    )
}

#[inline(always)]
fn gate<T: Fp>(f: [T; 3], d: [T; 3], a: T, phi: T, beta: T, r: T) -> Option<Quad<T>> {
    let rho = r * r;
    let sum = phi + rho;
    let gamma = phi - rho;
    let q = a * sum;
    let small = if a < sum { a } else { sum };
    if small >= T::A_MIN && q <= T::BIG {
        Some(Quad {
            f,
            d,
            a,
            beta,
            bb: beta * beta,
            sum,
            gamma,
            q,
        })
    } else {
        None
    }
}

impl<T: Fp> Quad<T> {
    /// `Δ = β² − aγ` and whether it is certainly positive / negative.
    #[inline(always)]
    fn delta(&self) -> (T, bool, bool) {
        let delta = self.bb - self.a * self.gamma;
        let e = T::C_DELTA * self.q;
        (delta, delta > e, delta < -e)
    }
}

/// Certified facts at one end `t` of the interval: the point `o + t·d` is inside / outside the
/// ball, `t` is before / after the closest approach `t* = −β/a`. All false where unsure.
#[derive(Clone, Copy)]
struct End {
    inside: bool,
    outside: bool,
    before: bool,
    after: bool,
}

/// The facts at `t` (not NaN). `t = 0` and `t = ±∞` are cheap; other `t` evaluate
/// `σ(t) = a·t + β` (sign: which side of `t*`) and `g(t)` with their bounds.
#[inline(always)]
fn end_at<T: Fp>(qd: &Quad<T>, t: T) -> End {
    if t == T::ZERO {
        // g(0) = γ, σ(0) = β.
        let e_g = T::C_GAMMA * qd.sum;
        let sure = qd.bb > T::C_BETA * qd.q;
        End {
            inside: qd.gamma <= -e_g,
            outside: qd.gamma > e_g,
            before: sure & (qd.beta < T::ZERO),
            after: sure & (qd.beta > T::ZERO),
        }
    } else if t == T::INF {
        End {
            inside: false,
            outside: true,
            before: false,
            after: true,
        }
    } else if t == T::NEG_INF {
        End {
            inside: false,
            outside: true,
            before: true,
            after: false,
        }
    } else {
        end_at_finite(qd, t)
    }
}

#[inline(always)]
fn end_at_finite<T: Fp>(qd: &Quad<T>, t: T) -> End {
    let (f, d) = (qd.f, qd.d);
    let babs = dot(
        [f[0].abs(), f[1].abs(), f[2].abs()],
        [d[0].abs(), d[1].abs(), d[2].abs()],
    );
    let at = qd.a * t;
    let sigma = at + qd.beta;
    let e_sigma = T::C_SIGMA * (at.abs() + babs + T::ETA);
    let g = (at + (qd.beta + qd.beta)) * t + qd.gamma;
    let w = at * t + qd.sum;
    let e_g = T::C_G * w;
    let ok = w <= T::BIG;
    End {
        inside: ok & (g <= -e_g),
        outside: ok & (g > e_g),
        // `a·t = ±∞` only for |t| beyond any root: certainly on that side of t*.
        before: (sigma < -e_sigma) | (at == T::NEG_INF),
        after: (sigma > e_sigma) | (at == T::INF),
    }
}

/// What the filtered kernel concluded.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Verdict {
    /// The segment misses the ball (certain).
    Miss,
    /// The segment starts in the ball: hit at `t_min` (certain).
    Start,
    /// The segment starts outside and enters the ball at `t₀ ∈ (t_min, t_max]` (certain).
    Enter,
    /// The filter could not certify a sign: decide exactly.
    Unsure,
}

/// The geometric order for the common ray `[0, ∞)`, written as the plain book code with each
/// branch certifying only the signs it relies on (so the common path pays for few bounds).
#[inline(always)]
fn geometric_unbounded<T: Fp>(qd: &Quad<T>) -> (Verdict, T) {
    let e_g = T::C_GAMMA * qd.sum;
    if qd.gamma <= T::ZERO {
        // Origin inside or on the sphere (the book's l² ≤ r²).
        return if qd.gamma <= -e_g {
            (Verdict::Start, T::ZERO)
        } else {
            (Verdict::Unsure, T::ZERO)
        };
    }
    if qd.beta >= T::ZERO {
        // Behind: the book's s < 0 with the origin outside.
        let sure = (qd.gamma > e_g) & (qd.beta > T::ZERO) & (qd.bb > T::C_BETA * qd.q);
        return (if sure { Verdict::Miss } else { Verdict::Unsure }, T::ZERO);
    }
    let delta = qd.bb - qd.a * qd.gamma;
    let e_d = T::C_DELTA * qd.q;
    if delta < T::ZERO {
        // m² > r²: the line misses.
        return (
            if delta < -e_d {
                Verdict::Miss
            } else {
                Verdict::Unsure
            },
            T::ZERO,
        );
    }
    // Δ > E with γ > 0 also certifies β < 0 (β² ≥ Δ > C_BETA·Q).
    if (delta > e_d) & (qd.gamma > e_g) {
        (Verdict::Enter, delta)
    } else {
        (Verdict::Unsure, T::ZERO)
    }
}

/// The geometric order (RTR4 §22.6.2), each test an early exit: start inside? behind? line
/// misses (`m² > r²`)? then the `t_max` end. Returns the verdict and `Δ` (for `Enter`).
#[inline(always)]
fn geometric_core<T: Fp>(qd: &Quad<T>, t_min: T, t_max: T) -> (Verdict, T) {
    if t_min == T::ZERO && t_max == T::INF {
        return geometric_unbounded(qd);
    }
    let lo = end_at(qd, t_min);
    // The book's `l² ≤ r²`, at the start of the segment.
    if lo.inside {
        return (Verdict::Start, T::ZERO);
    }
    // The book's first rejection (`s < 0` with the origin outside): the closest approach is
    // at or before the start, so the distance only grows along the segment.
    if lo.outside & lo.after {
        return (Verdict::Miss, T::ZERO);
    }
    // The book's second rejection `m² > r²`, i.e. `Δ < 0` (`Δ = a(r² − m²)` here).
    let (delta, pos, neg) = qd.delta();
    if neg {
        return (Verdict::Miss, T::ZERO);
    }
    if !(lo.outside & lo.before & pos) {
        return (Verdict::Unsure, T::ZERO);
    }
    let hi = end_at(qd, t_max);
    if hi.after | hi.inside {
        return (Verdict::Enter, delta);
    }
    if hi.outside & hi.before {
        return (Verdict::Miss, T::ZERO);
    }
    (Verdict::Unsure, T::ZERO)
}

/// The algebraic order: `Δ` first, then (only for a line that meets the ball) the roots and
/// their clip to the interval. Returns the verdict and `Δ` (for `Start` and `Enter`).
#[inline(always)]
fn algebraic_core<T: Fp>(qd: &Quad<T>, t_min: T, t_max: T) -> (Verdict, T) {
    let delta = qd.bb - qd.a * qd.gamma;
    let e_d = T::C_DELTA * qd.q;
    if delta < T::ZERO {
        return (
            if delta < -e_d {
                Verdict::Miss
            } else {
                Verdict::Unsure
            },
            T::ZERO,
        );
    }
    if !(delta > e_d) {
        return (Verdict::Unsure, T::ZERO);
    }
    if t_min == T::ZERO && t_max == T::INF {
        // Clip [t₀, t₁] to [0, ∞): γ = t₀·t₁·a tells whether 0 lies between the roots;
        // otherwise both roots have the sign of −β (certain: β² ≥ Δ > C_BETA·Q).
        let e_g = T::C_GAMMA * qd.sum;
        let v = if qd.gamma <= -e_g {
            Verdict::Start
        } else if !(qd.gamma > e_g) {
            Verdict::Unsure
        } else if qd.beta < T::ZERO {
            Verdict::Enter
        } else {
            Verdict::Miss
        };
        return (v, delta);
    }
    let lo = end_at(qd, t_min);
    let hi = end_at(qd, t_max);
    let v = if lo.inside {
        Verdict::Start
    } else if lo.outside & (hi.inside | (lo.before & hi.after)) {
        Verdict::Enter
    } else if (lo.outside & lo.after) | (lo.outside & hi.outside & hi.before) {
        Verdict::Miss
    } else {
        Verdict::Unsure
    };
    (v, delta)
}

/// The stable roots from `Δ` (clamped at 0): `q = −(β + sign(β)√Δ)`, roots `q/a` and `γ/q`.
/// Returns `(q, t₀)` computing only the smaller root, with one division: `γ/q` when `q > 0`
/// (`β` negative or `−0`), else `q/a`.
#[inline(always)]
fn stable_entry<T: Fp>(qd: &Quad<T>, delta: T) -> (T, T) {
    let sq = fmax(delta, T::ZERO).sqrt();
    let q = -(qd.beta + sq.copysign(qd.beta));
    let pos = q > T::ZERO;
    let num = if pos { qd.gamma } else { q };
    let den = if pos { q } else { qd.a };
    (q, num / den)
}

/// The larger stable root, given `q` and the smaller root `t₀`.
#[inline(always)]
fn stable_exit<T: Fp>(qd: &Quad<T>, q: T, t0: T) -> T {
    if q > T::ZERO {
        q / qd.a
    } else if q == T::ZERO {
        t0
    } else {
        qd.gamma / q
    }
}

/// The first hit of the ray on the closed ball by the algebraic solution (RTR4 §22.6.1): solve
/// `a t² + 2βt + γ = 0` with the numerically stable form `q = −(β + sign(β)√Δ)`, roots `q/a`
/// and `γ/q`, and clip `[t₀, t₁]` to `[t_min, t_max]`. (`β` is half the usual linear
/// coefficient `b`, so this is the textbook `q = −(b + sign(b)√(b² − 4ac))/2`; only the smaller
/// root is divided out.) The discriminant is tested first, as the algebraic solution does; the
/// clip comparisons `t₁ ≥ t_min` and `t₀ ≤ t_max` are decided through their polynomial
/// equivalents (module docs) so that they are exact too.
///
/// `t = max(t₀, t_min)`: a ray starting inside or on the sphere hits at `t_min`; a tangent ray
/// hits; the direction need not be normalized. Zero direction: hit at `t_min` iff the origin
/// is in the ball. Zero radius: hit iff the segment passes exactly through the centre. NaN or
/// non-finite data, a negative radius or an empty interval: `None` (see the module docs).
///
/// **Exact decision** (filtered, with an `f64` and then rational slow path for the inputs the
/// filter cannot certify). `t` is within the module's bound
/// `(8u(B + S) + 2·min(√E, E/S))/a + 8u|t|` of the exact entry.
#[inline]
pub fn algebraic(ray: &Ray, s: &Sphere) -> Option<RayHit> {
    let (t_min, t_max) = (ray.t_min, ray.t_max);
    if !(s.radius >= 0.0) || !(t_min <= t_max) {
        return None;
    }
    let Some(qd) = quad_vec(ray, s.center, s.radius) else {
        return slow(ray, s).map(|(t, _)| RayHit { t });
    };
    match algebraic_core(&qd, t_min, t_max) {
        (Verdict::Miss, _) => None,
        (Verdict::Unsure, _) => slow(ray, s).map(|(t, _)| RayHit { t }),
        (Verdict::Start, _) => Some(RayHit { t: t_min }),
        (Verdict::Enter, delta) => {
            let (_, t0) = stable_entry(&qd, delta);
            Some(RayHit {
                t: fmin(fmax(t0, t_min), t_max),
            })
        }
    }
}

/// The clipped parameter interval `[t_lo, t_hi]` of the ray inside the closed ball, by the
/// algebraic solution (RTR4 §22.6.1); `t_lo` is the hit of [`algebraic`], `t_hi` the exit (or
/// `t_max` when the segment ends inside), the book's "exit point when the origin is inside".
///
/// A tangent ray gives `t_lo ≈ t_hi`. Degenerate and non-finite input as [`algebraic`]; a zero
/// direction inside the ball gives `[t_min, t_max]`.
///
/// **Exact decision**; both ends within the module's bound (`t_lo = t_min` exactly when the
/// segment starts in the ball).
#[inline]
pub fn algebraic_interval(ray: &Ray, s: &Sphere) -> Option<(Real, Real)> {
    let (t_min, t_max) = (ray.t_min, ray.t_max);
    if !(s.radius >= 0.0) || !(t_min <= t_max) {
        return None;
    }
    let Some(qd) = quad_vec(ray, s.center, s.radius) else {
        return slow(ray, s);
    };
    match algebraic_core(&qd, t_min, t_max) {
        (Verdict::Miss, _) => None,
        (Verdict::Unsure, _) => slow(ray, s),
        (v, delta) => {
            let (q, t0) = stable_entry(&qd, delta);
            let t1 = stable_exit(&qd, q, t0);
            let lo = if v == Verdict::Start {
                t_min
            } else {
                fmin(fmax(t0, t_min), t_max)
            };
            Some((lo, fmax(fmin(t1, t_max), lo)))
        }
    }
}

/// The first hit of the ray on the closed ball by the book's optimized geometric solution
/// (RTR4 §22.6.2), adapted to the closed interval `[t_min, t_max]` and an unnormalized
/// direction.
///
/// The book's tests: is the start of the segment inside (`l² ≤ r²`: hit at `t_min`)? Is the
/// sphere behind it (`s < 0` with the start outside: reject)? Does the line miss (`m² > r²`,
/// here `Δ = a(r² − m²) < 0`: reject)? Otherwise `t = (s − √Δ)/a` (the book's `s − q` for a
/// unit direction), then the `t_max` end. The line-miss rejection comes first here: it holds
/// for every interval, needs only `Δ` and its bound, and is the common way to miss, so at a
/// 50% hit rate half the calls end after one filtered sign. For the common ray `[0, ∞)` the
/// remaining tests are the book's in the order "outside and ahead → entry", "inside →
/// `t_min`"; other intervals take a certified version of the book's
/// order. Degenerate and non-finite input as [`algebraic`].
///
/// **Exact decision** (each rejection is a filtered sign; see the module docs). `t` within the
/// module's bound.
#[inline]
pub fn geometric(ray: &Ray, s: &Sphere) -> Option<RayHit> {
    let f = ray.origin - s.center;
    let d = ray.dir();
    let r = s.radius;
    // `d·d`, precomputed by the ray (the same bits as `d.dot(d)`).
    let a = ray.dir_len2();
    let phi = f.dot(f);
    let beta = f.dot(d);
    let rho = r * r;
    let sum = phi + rho;
    let gamma = phi - rho;
    let q = a * sum;
    let delta = beta * beta - a * gamma;
    // −E for Δ: the bound of `Quad::delta`, negated once (a negative factor, so the miss
    // test is a single comparison).
    let e_dn = -<Real as Fp>::C_DELTA * q;
    // The lower magnitude gate of `gate` (false on NaN): below it the bounds do not hold, and
    // every such input takes the slow path.
    if !(fmin(a, sum) >= <Real as Fp>::A_MIN) {
        return geometric_other(ray, s);
    }
    // Δ < −E: the line misses the ball (of radius |r|), so every segment of it misses, for
    // any interval and any sign of the radius. Without the upper gate this is still certain:
    // with `q` finite every intermediate is finite except possibly `β²` (then `Δ` is `+∞`
    // or NaN and the test fails), since `|aγ| ≤ a·(f·f + r²)` rounds to at most `q`; with
    // `q = ∞` the bound is `−∞` and the test fails.
    if delta < e_dn {
        return None;
    }
    // One test for what the fast path needs, so that every other input leaves through a
    // single out-of-line call: the common ray `[0, ∞)` (by the bits: `t_min = +0`,
    // `t_max = +∞`), a radius that is not negative (`r = −0` is the radius 0 on every path;
    // NaN fails the gate above), the rest of `gate` (`q ≤ BIG`) and `Δ > E` (certainly
    // positive).
    let common = (ray.t_min.to_bits() | (ray.t_max.to_bits() ^ Real::INFINITY.to_bits())) == 0;
    let fast = common & (r >= 0.0) & (-delta < e_dn) & (q <= <Real as Fp>::BIG);
    if !fast {
        return geometric_other(ray, s);
    }
    let e_g = <Real as Fp>::C_GAMMA * sum;
    if gamma > e_g {
        // Certainly outside, and Δ > E with γ > 0 certifies the sign of β (β² ≥ Δ >
        // C_BETA·Q): behind (the book's `s < 0` rejection) or the entry ahead, the `Enter`
        // arm of `geometric_bounded` (its `min` with `t_max = +∞` is the identity: `t0` is
        // finite inside the gate).
        if !(beta < 0.0) {
            return None;
        }
        let t0 = (-beta - delta.sqrt()) / a;
        return Some(RayHit {
            t: fmax(t0, ray.t_min),
        });
    }
    if gamma < -e_g {
        // Certainly inside (the book's `l² ≤ r²`): hit at `t_min`.
        return Some(RayHit { t: ray.t_min });
    }
    // The origin is within the filter's bound of the surface.
    geometric_other(ray, s)
}

/// [`geometric_bounded`] for the inputs [`geometric`]'s fast path does not take.
#[inline(always)]
fn geometric_other(ray: &Ray, s: &Sphere) -> Option<RayHit> {
    let t = geometric_rest(ray, s);
    if t.is_nan() {
        None
    } else {
        Some(RayHit { t })
    }
}

/// [`geometric_bounded`]'s `t`, or NaN for no hit (no hit is ever reported at a NaN `t`).
///
/// Out of line and cold, and on x86-64 through the Windows x64 calling convention, which
/// preserves `xmm6`–`xmm15` across the call: with the usual convention every vector register
/// is clobbered by a call, so a caller's loop that keeps a float (a running `t_max`, an
/// accumulator) live across the inlined [`geometric`] had to keep it in memory on every
/// iteration because of this rarely taken call.
#[cfg(target_arch = "x86_64")]
#[cold]
#[inline(never)]
extern "win64" fn geometric_rest(ray: &Ray, s: &Sphere) -> Real {
    match geometric_bounded(ray, s) {
        Some(h) => h.t,
        None => Real::NAN,
    }
}

/// [`geometric_bounded`]'s `t`, or NaN for no hit (out of line and cold).
#[cfg(not(target_arch = "x86_64"))]
#[cold]
#[inline(never)]
fn geometric_rest(ray: &Ray, s: &Sphere) -> Real {
    match geometric_bounded(ray, s) {
        Some(h) => h.t,
        None => Real::NAN,
    }
}

/// [`slow`] as a hit, out of line (the filter's rare undecided cases).
#[cold]
#[inline(never)]
fn slow_hit(ray: &Ray, s: &Sphere) -> Option<RayHit> {
    slow(ray, s).map(|(t, _)| RayHit { t })
}

/// [`geometric`] for any interval: the book's order with early exits ([`geometric_core`]).
#[inline]
fn geometric_bounded(ray: &Ray, s: &Sphere) -> Option<RayHit> {
    let (t_min, t_max) = (ray.t_min, ray.t_max);
    if !(s.radius >= 0.0) || !(t_min <= t_max) {
        return None;
    }
    let Some(qd) = quad_vec(ray, s.center, s.radius) else {
        return slow_hit(ray, s);
    };
    match geometric_core(&qd, t_min, t_max) {
        (Verdict::Miss, _) => None,
        (Verdict::Start, _) => Some(RayHit { t: t_min }),
        (Verdict::Unsure, _) => slow_hit(ray, s),
        (Verdict::Enter, delta) => {
            let t0 = (-qd.beta - delta.sqrt()) / qd.a;
            Some(RayHit {
                t: fmin(fmax(t0, t_min), t_max),
            })
        }
    }
}

/// Whether the closed segment `{o + t·d : t ∈ [t_min, t_max]}` meets the closed ball
/// (RTR4 §22.6, the decision alone).
///
/// Touching (tangent rays, an end exactly on the surface) counts. Zero direction: whether the
/// origin is in the ball. Zero radius: whether the segment passes through the centre. NaN or
/// non-finite data, a negative radius or an empty interval: `false`.
///
/// **Exact decision**: a filtered evaluation in `f64` of the polynomial signs in the module
/// docs, with a rational fallback when the filter cannot decide.
#[inline]
pub fn intersects_exact(ray: &Ray, s: &Sphere) -> bool {
    decide_exact(ray, s) != Verdict::Miss
}

/// `true` for a NaN or infinite component.
#[inline(always)]
fn non_finite(v: Vec3) -> bool {
    !v.is_finite()
}

/// The exact decision: the filter in `f64`, then rationals. Returns `Miss`, `Start` or `Enter`.
fn decide_exact(ray: &Ray, s: &Sphere) -> Verdict {
    let (t_min, t_max) = (ray.t_min as f64, ray.t_max as f64);
    let r = s.radius as f64;
    if !(r >= 0.0)
        || !(t_min <= t_max)
        || !r.is_finite()
        || non_finite(ray.origin)
        || non_finite(ray.dir())
        || non_finite(s.center)
    {
        return Verdict::Miss;
    }
    let (o, d, c) = (
        super::super::to_f64x3(ray.origin),
        super::super::to_f64x3(ray.dir()),
        super::super::to_f64x3(s.center),
    );
    if let Some(qd) = quad(o, d, c, r) {
        match geometric_core(&qd, t_min, t_max).0 {
            Verdict::Unsure => {}
            v => return v,
        }
    }
    decide_rational(o, d, c, r, t_min, t_max).unwrap_or(Verdict::Miss)
}

/// The decision in exact rational arithmetic (finite `o, d, c, r`; the interval ends may be
/// infinite). `None` only if a value is not finite.
fn decide_rational(
    o: [f64; 3],
    d: [f64; 3],
    c: [f64; 3],
    r: f64,
    t_min: f64,
    t_max: f64,
) -> Option<Verdict> {
    let q3 = |v: [f64; 3]| -> Option<[Rational; 3]> {
        Some([rational(v[0])?, rational(v[1])?, rational(v[2])?])
    };
    let qdot = |x: &[Rational; 3], y: &[Rational; 3]| &x[0] * &y[0] + &x[1] * &y[1] + &x[2] * &y[2];
    let (o, d, c, r) = (q3(o)?, q3(d)?, q3(c)?, rational(r)?);
    let f = [&o[0] - &c[0], &o[1] - &c[1], &o[2] - &c[2]];
    let a = qdot(&d, &d);
    let beta = qdot(&f, &d);
    let gamma = qdot(&f, &f) - &r * &r;
    // An interval holding no finite t is empty.
    if t_min == f64::INFINITY || t_max == f64::NEG_INFINITY {
        return Some(Verdict::Miss);
    }
    if sign_rational(&a) == 0 {
        // The segment is the point o.
        return Some(if sign_rational(&gamma) <= 0 {
            Verdict::Start
        } else {
            Verdict::Miss
        });
    }
    let g = |t: &Rational| -> Rational { (&a * t + &beta + &beta) * t + &gamma };
    if t_min.is_finite() {
        let t = rational(t_min)?;
        if sign_rational(&g(&t)) <= 0 {
            return Some(Verdict::Start);
        }
        if sign_rational(&(&a * &t + &beta)) >= 0 {
            return Some(Verdict::Miss);
        }
    }
    if sign_rational(&(&beta * &beta - &a * &gamma)) < 0 {
        return Some(Verdict::Miss);
    }
    if t_max.is_finite() {
        let t = rational(t_max)?;
        if sign_rational(&(&a * &t + &beta)) <= 0 && sign_rational(&g(&t)) > 0 {
            return Some(Verdict::Miss);
        }
    }
    Some(Verdict::Enter)
}

/// `2^−e` for the binary exponent `e` of `m` (1 for zero or non-finite `m`): an exact scale
/// bringing `m` near 1.
fn pow2_recip(m: f64) -> f64 {
    if !(m > 0.0) || !m.is_finite() {
        return 1.0;
    }
    let e = (((m.to_bits() >> 52) & 0x7ff) as i64 - 1023).clamp(-1022, 1022);
    f64::from_bits(((1023 - e) as u64) << 52)
}

/// Both roots of `|f + t·d|² = r²` in `f64`, after exact power-of-two scaling of space and of
/// `d` (so huge and tiny inputs neither overflow nor underflow): the geometric formula
/// `(s ∓ √Δ)/a`, `Δ` clamped at 0. `(−∞, +∞)` for a zero direction.
fn roots_f64(o: [f64; 3], d: [f64; 3], c: [f64; 3], r: f64) -> (f64, f64) {
    let f = [o[0] - c[0], o[1] - c[1], o[2] - c[2]];
    let sf = pow2_recip(f[0].abs().max(f[1].abs()).max(f[2].abs()).max(r));
    let sd = pow2_recip(d[0].abs().max(d[1].abs()).max(d[2].abs()));
    let f = [f[0] * sf, f[1] * sf, f[2] * sf];
    let d = [d[0] * sd, d[1] * sd, d[2] * sd];
    let r = r * sf;
    let a = dot(d, d);
    if !(a > 0.0) {
        return (f64::NEG_INFINITY, f64::INFINITY);
    }
    let s = -dot(f, d);
    let delta = (s * s - a * (dot(f, f) - r * r)).max(0.0);
    let sq = delta.sqrt();
    // t = t' · sd / sf (both exact powers of two).
    let back = |t: f64| t * sd / sf;
    (back((s - sq) / a), back((s + sq) / a))
}

/// The slow path: exact decision, roots in scaled `f64`. The clipped interval or `None`.
#[cold]
#[inline(never)]
fn slow(ray: &Ray, s: &Sphere) -> Option<(Real, Real)> {
    let v = decide_exact(ray, s);
    if v == Verdict::Miss {
        return None;
    }
    let (t_min, t_max) = (ray.t_min as f64, ray.t_max as f64);
    let (t0, t1) = roots_f64(
        super::super::to_f64x3(ray.origin),
        super::super::to_f64x3(ray.dir()),
        super::super::to_f64x3(s.center),
        s.radius as f64,
    );
    let lo = if v == Verdict::Start {
        t_min
    } else {
        t0.max(t_min).min(t_max)
    };
    let hi = t1.max(t_min).min(t_max).max(lo);
    Some((lo as Real, hi as Real))
}

/// Ray/sphere by the default method, [`geometric`] (the faster of the two exact methods in
/// `benches/ray_sphere.rs`; same decision and bound as [`algebraic`]).
impl RayCast for Sphere {
    type Hit = RayHit;
    #[inline]
    fn ray_cast(&self, ray: &Ray) -> Option<RayHit> {
        geometric(ray, self)
    }
}
