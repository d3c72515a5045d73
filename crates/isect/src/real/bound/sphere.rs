//! Bounding spheres (RTR4 §22.3.2).
//!
//! Every method returns a sphere that contains every input point **exactly**: after the fit,
//! the distance from the stored (rounded) centre to every point is bounded in `f64` with a
//! proven rounding-error bound, and the radius is rounded up past it. So `|p − c|² ≤ r²`
//! holds in rational arithmetic on the stored values, with no tolerance.
//!
//! | method | what it is | fit on the shared meshes (radius / minimum, mean and max) |
//! |---|---|---|
//! | [`aabb_centred`] | AABB centre, half the AABB diagonal | 1.28, 1.50 |
//! | [`two_pass`] | AABB centre, farthest point | 1.059, 1.21 |
//! | [`ritter`] | Ritter's extremal pair, then growth | 1.037, 1.17 |
//! | [`epos6`], [`epos14`], [`epos26`] | Larsson's EPOS-k | 1.0065 / 1.0016 / 1.0008; max 1.044 / 1.014 / 1.010 |
//! | [`welzl`] | the minimum enclosing sphere | exact (up to rounding) |
//! | [`fast`] | Welzl's fit with bounded work (the default) | 1.00000, 1.00002 |
//!
//! (Measured by the `bound_sphere` bench over the referenced vertices of the shared meshes,
//! as supplied and under 16 random rotations, `f32`.)
//!
//! The fits are computed in `f64` for both twins (an `f32` converts exactly).

use super::super::geom::{Kdop, Sphere};
use super::super::{to_f64x3, Real, Vec3};
use super::aabb::{pow2, round_up_real, IS_F32, PRECISION};
use super::v3::{dot, sub, P};
use super::BoundError;

/// A bounding-sphere construction, by name.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SphereMethod {
    /// Centre and half-diagonal of the AABB.
    AabbCentred,
    /// AABB centre, then the farthest point sets the radius.
    TwoPass,
    /// Ritter's extremal pair then growth pass.
    Ritter,
    /// EPOS with the 6 axis directions (Larsson 2008).
    Epos6,
    /// EPOS with 14 directions.
    Epos14,
    /// EPOS with 26 directions.
    Epos26,
    /// Welzl's exact minimal sphere.
    Welzl,
    /// The documented default fast sphere.
    Fast,
}

impl SphereMethod {
    /// Every method, in table order.
    pub const ALL: [SphereMethod; 8] = [
        SphereMethod::AabbCentred,
        SphereMethod::TwoPass,
        SphereMethod::Ritter,
        SphereMethod::Epos6,
        SphereMethod::Epos14,
        SphereMethod::Epos26,
        SphereMethod::Welzl,
        SphereMethod::Fast,
    ];

    /// The method's name as the front ends spell it (`"welzl"`, `"epos14"`, …).
    pub fn name(self) -> &'static str {
        match self {
            SphereMethod::AabbCentred => "aabb",
            SphereMethod::TwoPass => "two_pass",
            SphereMethod::Ritter => "ritter",
            SphereMethod::Epos6 => "epos6",
            SphereMethod::Epos14 => "epos14",
            SphereMethod::Epos26 => "epos26",
            SphereMethod::Welzl => "welzl",
            SphereMethod::Fast => "fast",
        }
    }

    /// The method with this name, if any.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|m| m.name() == name)
    }
}

/// The default method: [`SphereMethod::Fast`].
impl Default for SphereMethod {
    fn default() -> Self {
        SphereMethod::Fast
    }
}

/// The bounding sphere of `points` by `method` (RTR4 §22.3.2); see each method's function.
///
/// Every method contains every point exactly (rational arithmetic on the stored centre and
/// radius). Errors: [`BoundError::Empty`] for no point, [`BoundError::NonFinite`] with the
/// first index holding a NaN or infinite coordinate, [`BoundError::Overflow`] when the radius
/// (or an EPOS projection) of finite points is not representable.
pub fn bounding_sphere(points: &[Vec3], method: SphereMethod) -> Result<Sphere, BoundError> {
    match method {
        SphereMethod::AabbCentred => aabb_centred(points),
        SphereMethod::TwoPass => two_pass(points),
        SphereMethod::Ritter => ritter(points),
        SphereMethod::Epos6 => epos6(points),
        SphereMethod::Epos14 => epos14(points),
        SphereMethod::Epos26 => epos26(points),
        SphereMethod::Welzl => welzl(points),
        SphereMethod::Fast => fast(points),
    }
}

// ---------------------------------------------------------------------------------------------
// Exact containment: rigorous upper bounds on distances.

/// Unit roundoff of `f64`.
const U: f64 = f64::EPSILON * 0.5;

#[inline(always)]
fn d2(a: P, b: P) -> f64 {
    let d = sub(a, b);
    d[0] * d[0] + d[1] * d[1] + d[2] * d[2]
}

/// Whether a computed `s̃ = fl(fl(dx²) + fl(dy²)) + fl(dz²)` (with `d = fl(p − c)`) bounds the
/// exact squared distance as `s ≤ s̃·(1 + 5.01u)`: no overflow, and no underflow that could
/// lose more than `2^-113·s̃`. In the `f32` twin this always holds for a finite `s̃` (a non-zero
/// difference of `f32` values is at least 2^-149, its square a normal `f64`).
#[inline]
fn safe_d2(s: f64) -> bool {
    if IS_F32 {
        s.is_finite()
    } else {
        (pow2(-960)..=pow2(960)).contains(&s)
    }
}

/// An upper bound on `√s` for `s ≤ s̃·(1 + 5.01u)`: `√s̃·(1 + 3u)/(1 − u)` covered by the
/// factor `(1 + 8u)` and a final step up.
#[inline]
fn sqrt_up(s: f64) -> f64 {
    (s.sqrt() * (1.0 + 8.0 * U)).next_up()
}

/// An upper bound on the exact Euclidean distance `|p − c|` of two finite `f64` points, valid
/// over the whole `f64` range (scaling by a power of two when the squares would overflow or
/// underflow). `+∞` only when the distance itself exceeds `f64::MAX`.
fn dist_up(p: P, c: P) -> f64 {
    if p == c {
        return 0.0;
    }
    let s = d2(p, c);
    if safe_d2(s) {
        return sqrt_up(s);
    }
    // Differences, halved first when they overflow (halving is exact but for values below
    // 2^-1021, whose error is negligible against a difference that overflows).
    let mut d = sub(p, c);
    let mut unit = 1.0;
    if !d.iter().all(|x| x.is_finite()) {
        d = [
            p[0] * 0.5 - c[0] * 0.5,
            p[1] * 0.5 - c[1] * 0.5,
            p[2] * 0.5 - c[2] * 0.5,
        ];
        unit = 2.0;
    }
    let m = d[0].abs().max(d[1].abs()).max(d[2].abs());
    if m == 0.0 {
        return 0.0;
    }
    // m = 2^e · [1, 2): scale to [1, 2). Scaling down may round components below 2^-1022
    // (absolute error 2^-1075, relative to a length ≥ 1: negligible, covered by one more u).
    let e = ((m.to_bits() >> 52) & 0x7ff) as i32 - 1023;
    let e = if e == -1023 { -1074 } else { e }; // subnormal m: scale up generously
    let (k1, k2) = (-e / 2, -e - (-e / 2));
    let scale = |x: f64| x * pow2(k1) * pow2(k2);
    let ds = [scale(d[0]), scale(d[1]), scale(d[2])];
    let s = ds[0] * ds[0] + ds[1] * ds[1] + ds[2] * ds[2];
    // s ≥ 1, so underflowed squares (each off by < 2^-1074) are negligible too.
    let r = (s.sqrt() * (1.0 + 10.0 * U)).next_up();
    // Back: multiply by 2^e (split in two steps) and by `unit`.
    let (j1, j2) = (e / 2, e - e / 2);
    (r * pow2(j1) * pow2(j2) * unit).next_up()
}

/// The stored radius: the smallest twin value at least `max(r_floor, bound)`.
fn radius_real(bound: f64, floor: f64) -> Result<Real, BoundError> {
    let r = round_up_real(bound.max(floor));
    if r.is_finite() {
        Ok(r)
    } else {
        Err(BoundError::Overflow {
            precision: PRECISION,
        })
    }
}

/// The sphere of centre `c` (rounded to the twin) containing every point exactly, with a
/// radius at least `floor`.
fn contain(points: &[Vec3], c: P, floor: f64) -> Result<Sphere, BoundError> {
    let center = to_real(c)?;
    let mut none = Vec::new();
    let s = collect_direct(points, center, Real::INFINITY, &mut none);
    let bound = bound_from_max_d2_real(points, center, s);
    Ok(Sphere {
        center,
        radius: radius_real(bound, floor)?,
    })
}

fn to_real(c: P) -> Result<Vec3, BoundError> {
    let v = Vec3::new(c[0] as Real, c[1] as Real, c[2] as Real);
    if v.is_finite() {
        Ok(v)
    } else {
        Err(BoundError::Overflow {
            precision: PRECISION,
        })
    }
}

// ---------------------------------------------------------------------------------------------
// The book's simple spheres and Ritter.

/// Validation and the axis extremes: AABB corners (in `f64`) and the index of a point at each
/// end of each axis (first index on ties).
struct Scan {
    lo: P,
    hi: P,
    lo_i: [usize; 3],
    hi_i: [usize; 3],
}

fn scan(points: &[Vec3]) -> Result<Scan, BoundError> {
    let first = *points.first().ok_or(BoundError::Empty)?;
    #[cfg(target_arch = "x86_64")]
    if let Some(flat) = packed_f64(points) {
        if simd_ok() {
            // SAFETY: `simd_ok` checked that this CPU runs AVX2.
            let ex = unsafe { x86::scan(flat) };
            if !ex.finite {
                let index = points.iter().position(|p| !p.is_finite()).unwrap_or(0);
                return Err(BoundError::NonFinite { index });
            }
            return Ok(Scan {
                lo: ex.lo,
                hi: ex.hi,
                lo_i: ex.lo_i,
                hi_i: ex.hi_i,
            });
        }
    }
    let (mut lo, mut hi) = (first, first);
    let (mut lo_i, mut hi_i) = ([0usize; 3], [0usize; 3]);
    // `p · 0` is 0 for a finite point and NaN otherwise: one sum flags any bad point.
    let mut flag = Vec3::ZERO;
    for (ci, ch) in points.chunks(CHUNK).enumerate() {
        // Two interleaved sets of accumulators (even and odd points), so that the latency
        // of min, max and add is paid once per two points.
        let (mut l0, mut h0, mut f0) = (lo, hi, Vec3::ZERO);
        let (mut l1, mut h1, mut f1) = (lo, hi, Vec3::ZERO);
        let mut pairs = ch.chunks_exact(2);
        for pair in &mut pairs {
            if let [a, b] = *pair {
                l0 = l0.min(a);
                h0 = h0.max(a);
                f0 += a * 0.0;
                l1 = l1.min(b);
                h1 = h1.max(b);
                f1 += b * 0.0;
            }
        }
        for &a in pairs.remainder() {
            l0 = l0.min(a);
            h0 = h0.max(a);
            f0 += a * 0.0;
        }
        flag += f0 + f1;
        let (cl, chi) = (l0.min(l1), h0.max(h1));
        if cl.cmplt(lo).any() || chi.cmpgt(hi).any() {
            for (j, &p) in ch.iter().enumerate() {
                for k in 0..3 {
                    if p[k] < lo[k] {
                        lo[k] = p[k];
                        lo_i[k] = ci * CHUNK + j;
                    }
                    if p[k] > hi[k] {
                        hi[k] = p[k];
                        hi_i[k] = ci * CHUNK + j;
                    }
                }
            }
        }
    }
    if !flag.is_finite() {
        let index = points.iter().position(|p| !p.is_finite()).unwrap_or(0);
        return Err(BoundError::NonFinite { index });
    }
    Ok(Scan {
        lo: to_f64x3(lo),
        hi: to_f64x3(hi),
        lo_i,
        hi_i,
    })
}

/// Points per block of the passes: the work inside a block has no branch, so it vectorizes.
const CHUNK: usize = 8;

impl Scan {
    /// The AABB centre `(lo + hi)/2` (halves first, so it cannot overflow).
    fn center(&self) -> P {
        core::array::from_fn(|k| self.lo[k] * 0.5 + self.hi[k] * 0.5)
    }
}

fn point(points: &[Vec3], i: usize) -> P {
    points.get(i).map_or([0.0; 3], |p| to_f64x3(*p))
}

/// The AABB-centred sphere (RTR4 §22.3.2, Figure 22.7 left): the centre of the AABB and half
/// its diagonal, the constant-time sphere after one pass.
///
/// The radius is the distance from the stored (rounded) centre to the farthest AABB corner,
/// bounded from above and rounded up, so containment is exact. One point gives radius 0.
/// Errors as [`bounding_sphere`].
pub fn aabb_centred(points: &[Vec3]) -> Result<Sphere, BoundError> {
    let sc = scan(points)?;
    let center = to_real(sc.center())?;
    let c = to_f64x3(center);
    // The corner farthest from the centre takes, on each axis, the end farther from it; its
    // distance bounds every corner's (and `dist_up` is monotone in the differences).
    let corner = core::array::from_fn(|j| {
        if sc.hi[j] - c[j] >= c[j] - sc.lo[j] {
            sc.hi[j]
        } else {
            sc.lo[j]
        }
    });
    let bound = dist_up(corner, c);
    Ok(Sphere {
        center,
        radius: radius_real(bound, 0.0)?,
    })
}

/// The book's two-pass sphere (RTR4 §22.3.2, Figure 22.7 middle): the AABB centre, then a
/// second pass sets the radius to the farthest point's distance.
///
/// Exact containment (the radius is a proven upper bound on the farthest distance from the
/// stored centre, rounded up). Errors as [`bounding_sphere`].
pub fn two_pass(points: &[Vec3]) -> Result<Sphere, BoundError> {
    let sc = scan(points)?;
    contain(points, sc.center(), 0.0)
}

/// Ritter's sphere (RTR4 §22.3.2; Ritter 1990, "An efficient bounding sphere"): of the three
/// axis-extreme point pairs, the farthest apart gives an initial sphere (midpoint, half the
/// distance); one pass then grows it to take in each point outside, moving the centre toward
/// the point by `(d − r)/2` and setting the radius to `(d + r)/2`.
///
/// Approximate: typically a few percent above the minimum sphere (on the shared meshes 1.037
/// on average, up to 1.17). The growth runs in `f64`; the stored radius is Ritter's radius,
/// raised if needed so that the rounded centre contains every point exactly. Errors as
/// [`bounding_sphere`].
pub fn ritter(points: &[Vec3]) -> Result<Sphere, BoundError> {
    let sc = scan(points)?;
    let mut best = (f64::NEG_INFINITY, 0usize, 0usize);
    for k in 0..3 {
        let (a, b) = (sc.lo_i[k], sc.hi_i[k]);
        let s = d2(point(points, a), point(points, b));
        if s > best.0 {
            best = (s, a, b);
        }
    }
    let (pa, pb) = (point(points, best.1), point(points, best.2));
    let c = core::array::from_fn(|k| pa[k] * 0.5 + pb[k] * 0.5);
    let r = dist_up(pa, c).min(f64::MAX);
    let (c, r) = grow(points, c, r);
    contain(points, c, r)
}

/// Ritter's growth pass: each point outside the current sphere moves the centre toward it by
/// `(d − r)/2` and sets the radius to `(d + r)/2` (in `f64`, point by point, in input order).
/// Blocks whose points are all well inside (checked in the twin's precision with a margin far
/// above its rounding) are skipped without changing the result.
fn grow(points: &[Vec3], mut c: P, mut r: f64) -> (P, f64) {
    let mut r2 = r * r;
    for ch in points.chunks(CHUNK) {
        let cr = Vec3::new(c[0] as Real, c[1] as Real, c[2] as Real);
        let mut m: Real = 0.0;
        for &p in ch {
            let d = p - cr;
            let q = d * d;
            let s = (q.x + q.y) + q.z;
            m = if s > m { s } else { m };
        }
        // Skip only when clearly inside: the centre's rounding (relative 2u of |c|) and the
        // distance's rounding are far below the 1e-3 margin unless |c| ≫ r; then check all.
        let slack = (c[0].abs() + c[1].abs() + c[2].abs()) * (4.0 * U_REAL);
        let inner = r - slack;
        let floor = pow2(if IS_F32 { -90 } else { -950 });
        if inner > 0.0 && inner * inner >= floor && (m as f64) < inner * inner * (1.0 - 1e-3) {
            continue;
        }
        for p in ch {
            let q = to_f64x3(*p);
            let s = d2(q, c);
            if s > r2 {
                let d = s.sqrt();
                let nr = 0.5 * (r + d);
                let t = (nr - r) / d;
                for k in 0..3 {
                    c[k] += t * (q[k] - c[k]);
                }
                r = nr;
                r2 = r * r;
            }
        }
    }
    (c, r)
}

/// Indices of (approximately) extreme points along the `N` k-DOP normals, computed in the
/// twin's precision (a near-tie may pick a point whose exact projection is a few ulps short
/// of the extreme; the EPOS fits do not depend on it), and validation of the input. The
/// normals are taken three at a time as the lanes of a vector, blocks of points first
/// reduce to a per-lane minimum and maximum, and only a block that improves on the running
/// extremes is searched for the point.
fn approx_extremes<const N: usize>(
    points: &[Vec3],
) -> Result<([usize; N], [usize; N]), BoundError> {
    const G: usize = 5; // at most 13 normals, in groups of 3
    if points.is_empty() {
        return Err(BoundError::Empty);
    }
    let nrm = Kdop::<N>::normals();
    let ng = N.div_ceil(3).min(G);
    let pick = |g: usize, l: usize| {
        nrm.get((3 * g + l).min(N - 1))
            .copied()
            .unwrap_or(Vec3::ZERO)
    };
    let coef = |f: fn(Vec3) -> Real| -> [Vec3; G] {
        core::array::from_fn(|g| Vec3::new(f(pick(g, 0)), f(pick(g, 1)), f(pick(g, 2))))
    };
    let (cx, cy, cz) = (coef(|v| v.x), coef(|v| v.y), coef(|v| v.z));
    let proj = |g: usize, p: Vec3| {
        if g == 0 {
            p
        } else {
            cx[g] * Vec3::splat(p.x) + cy[g] * Vec3::splat(p.y) + cz[g] * Vec3::splat(p.z)
        }
    };
    let mut lo = [Vec3::splat(Real::INFINITY); G];
    let mut hi = [Vec3::splat(Real::NEG_INFINITY); G];
    let mut lo_i = [[0usize; 3]; G];
    let mut hi_i = [[0usize; 3]; G];
    let mut flag = Vec3::ZERO;
    for (ci, ch) in points.chunks(CHUNK).enumerate() {
        for &p in ch {
            flag += p * 0.0;
        }
        for g in 0..ng {
            let (mut cl, mut chi) = (lo[g], hi[g]);
            for &p in ch {
                let s = proj(g, p);
                cl = cl.min(s);
                chi = chi.max(s);
            }
            if cl.cmplt(lo[g]).any() || chi.cmpgt(hi[g]).any() {
                for (j, &p) in ch.iter().enumerate() {
                    let s = proj(g, p);
                    for l in 0..3 {
                        if s[l] < lo[g][l] {
                            lo[g][l] = s[l];
                            lo_i[g][l] = ci * CHUNK + j;
                        }
                        if s[l] > hi[g][l] {
                            hi[g][l] = s[l];
                            hi_i[g][l] = ci * CHUNK + j;
                        }
                    }
                }
            }
        }
    }
    if !flag.is_finite() {
        let index = points.iter().position(|p| !p.is_finite()).unwrap_or(0);
        return Err(BoundError::NonFinite { index });
    }
    if (0..ng).any(|g| !(lo[g].is_finite() && hi[g].is_finite())) {
        return Err(BoundError::Overflow {
            precision: PRECISION,
        });
    }
    Ok((
        core::array::from_fn(|k| lo_i[k / 3][k % 3]),
        core::array::from_fn(|k| hi_i[k / 3][k % 3]),
    ))
}

// ---------------------------------------------------------------------------------------------
// The minimum enclosing sphere of a small point set: Welzl's move-to-front recursion with
// Gärtner's numerically careful incremental construction of the ball through boundary points.

/// Boundary push rejected when the new point's component off the affine hull of the current
/// boundary, squared, is below this fraction of the current squared radius: the point is then
/// numerically in that hull, and in exact arithmetic it would lie on the current sphere.
const PUSH_EPS: f64 = 1e-24;

/// A point counts as outside the current ball when its squared distance exceeds the squared
/// radius by more than this fraction (rounding noise is about 1e-15 in the scaled
/// coordinates); points within are covered by the final exact-containment radius.
const MTF_TOL: f64 = 1.0 / (1u64 << 40) as f64;

/// Gärtner's miniball state: the ball through the pushed boundary points with its centre in
/// their affine hull, built by Gram–Schmidt on `q_i − q_0`.
struct Mb {
    m: usize,
    q0: P,
    v: [P; 4],
    z: [f64; 4],
    c: [P; 4],
    r2: [f64; 4],
    cur_c: P,
    cur_r2: f64,
}

impl Mb {
    fn new() -> Self {
        Self {
            m: 0,
            q0: [0.0; 3],
            v: [[0.0; 3]; 4],
            z: [0.0; 4],
            c: [[0.0; 3]; 4],
            r2: [0.0; 4],
            cur_c: [0.0; 3],
            cur_r2: -1.0,
        }
    }

    #[inline(always)]
    fn outside(&self, p: P) -> bool {
        d2(p, self.cur_c) - self.cur_r2 > MTF_TOL * self.cur_r2
    }

    fn push(&mut self, p: P) -> bool {
        let m = self.m;
        if m == 0 {
            self.q0 = p;
            self.c[0] = p;
            self.r2[0] = 0.0;
        } else {
            if m >= 4 {
                return false;
            }
            let mut vm = sub(p, self.q0);
            // Classical Gram–Schmidt against v[1..m] (coefficients from the original vm),
            // as plain indexed loops over at most three vectors.
            let mut a = [0.0f64; 4];
            #[allow(clippy::needless_range_loop)] // fixed-size arrays, indices 1..m
            for i in 1..m {
                a[i] = 2.0 * dot(self.v[i], vm) / self.z[i];
            }
            #[allow(clippy::needless_range_loop)]
            for i in 1..m {
                let (ai, vi) = (a[i], self.v[i]);
                for (x, v) in vm.iter_mut().zip(vi) {
                    *x -= ai * v;
                }
            }
            let z = 2.0 * dot(vm, vm);
            if !(z > 0.0) || z < PUSH_EPS * self.cur_r2 {
                return false;
            }
            let e = d2(p, self.c[m - 1]) - self.r2[m - 1];
            let f = e / z;
            let c: P = core::array::from_fn(|k| self.c[m - 1][k] + f * vm[k]);
            let r2 = self.r2[m - 1] + e * f * 0.5;
            if !(r2.is_finite() && c.iter().all(|x| x.is_finite())) {
                return false;
            }
            self.v[m] = vm;
            self.z[m] = z;
            self.c[m] = c;
            self.r2[m] = r2;
        }
        self.cur_c = self.c[m];
        self.cur_r2 = self.r2[m];
        self.m = m + 1;
        true
    }

    fn pop(&mut self) {
        self.m = self.m.saturating_sub(1);
    }
}

/// Welzl's algorithm in move-to-front form over `list[..end]` with the boundary in `mb`; on
/// return `mb.cur_*` is the smallest ball of `list[..end]` with those boundary points, and
/// `list[..*support_end]` its support. Recursion depth is at most 4.
fn mtf(list: &mut [P], end: usize, mb: &mut Mb, support_end: &mut usize) {
    *support_end = 0;
    if mb.m == 4 {
        return;
    }
    let end = end.min(list.len());
    for k in 0..end {
        let p = list[k];
        if mb.outside(p) && mb.push(p) {
            mtf(list, k, mb, support_end);
            mb.pop();
            list[..=k].rotate_right(1);
            if *support_end <= k {
                *support_end += 1;
            }
        }
    }
}

/// The minimum ball of `list` (search coordinates): centre, squared radius and the number of
/// support points, moved to the front of `list`.
fn small_ball(list: &mut [P]) -> (P, f64, usize) {
    let mut mb = Mb::new();
    let mut se = 0;
    let n = list.len();
    mtf(list, n, &mut mb, &mut se);
    (mb.cur_c, mb.cur_r2.max(0.0), se.min(n))
}

/// The minimum ball of `work` (search coordinates) by Gärtner's pivoting, continued from the
/// ball `(c, r2)` whose support is `work[..se]` (`se = 0`: no ball yet). Each step takes the
/// point farthest outside the current ball (the pivot), refits support ∪ pivot with the pivot
/// on the boundary ([`mtf`] over the at most four support points) and moves the pivot to the
/// front, until no point is outside (up to [`MTF_TOL`]) or a refit no longer grows the ball
/// (rounding). Returns the ball and the size of its support, moved to the front of `work`.
///
/// The result is the minimum ball of `work` as [`small_ball`]'s: a ball that is the
/// minimum ball of its support and has no point of `work` outside it is the minimum ball of
/// `work`. Each step costs one scan of `work` and a fit of at most five points.
fn pivot_ball(work: &mut [P], mut c: P, mut r2: f64, mut se: usize) -> (P, f64, usize) {
    let n = work.len();
    if n == 0 {
        return (c, r2.max(0.0), 0);
    }
    if se == 0 || r2 < 0.0 {
        c = work[0];
        r2 = 0.0;
        se = 1;
    }
    let mut se = se.min(n);
    // Each step grows the ball strictly; the cap only guards against rounding-level creep.
    for _ in 0..(4 * n + 64) {
        let tol = MTF_TOL * r2;
        let mut best = tol;
        let mut piv = usize::MAX;
        for (i, &q) in work.iter().enumerate().skip(se) {
            let e = d2(q, c) - r2;
            if e > best {
                best = e;
                piv = i;
            }
        }
        if piv == usize::MAX {
            break;
        }
        let mut mb = Mb::new();
        if !mb.push(work[piv]) {
            break;
        }
        let mut se2 = 0;
        mtf(work, se, &mut mb, &mut se2);
        if !(mb.cur_r2 > r2 && mb.cur_r2.is_finite()) {
            break;
        }
        c = mb.cur_c;
        r2 = mb.cur_r2;
        work[..=piv].rotate_right(1);
        se = (se2 + 1).min(n);
    }
    (c, r2.max(0.0), se)
}

/// SplitMix64: the fixed-seed generator of Welzl's random order.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in `0..n` (n > 0), by the multiply-shift reduction.
    fn below(&mut self, n: usize) -> usize {
        (((self.next() >> 32) * (n as u64)) >> 32) as usize
    }

    fn shuffle<T>(&mut self, v: &mut [T]) {
        for i in (1..v.len()).rev() {
            let j = self.below(i + 1);
            v.swap(i, j);
        }
    }
}

/// The fixed seed of every randomized step (results are reproducible run to run).
const SEED: u64 = 0x5EED_0F15_35C7;

// ---------------------------------------------------------------------------------------------
// The pivoting driver: a fit of a few points, then passes over all points collecting those
// outside, refitting support ∪ outliers exactly, until none is outside.

/// Search coordinates `q = p·scale − off`: the data's AABB centre at the origin and its
/// extent about 1, so the fit neither overflows nor underflows in either twin.
struct Frame {
    scale: f64,
    inv: f64,
    off: P,
    origin: P,
    /// Whether the outlier passes may work in the input's own coordinates, where the computed
    /// squared distances are proven bounds (always in the `f32` twin).
    direct: bool,
}

impl Frame {
    fn new(sc: &Scan) -> Self {
        let origin = sc.center();
        let ext = (0..3)
            .map(|k| sc.hi[k] * 0.5 - sc.lo[k] * 0.5)
            .fold(0.0f64, f64::max);
        let e = if ext > 0.0 {
            let e = ((ext.to_bits() >> 52) & 0x7ff) as i32 - 1023;
            if e == -1023 {
                -1030
            } else {
                e + 1
            }
        } else {
            0
        };
        let e = e.clamp(-1000, 1000);
        let scale = pow2(-e);
        let big = (0..3)
            .map(|k| sc.lo[k].abs().max(sc.hi[k].abs()))
            .fold(0.0f64, f64::max);
        // Squared distances in the twin's precision neither overflow nor lose the radius to
        // underflow.
        let (lim_big, lim_ext) = if IS_F32 { (60, -45) } else { (480, -480) };
        let direct = big <= pow2(lim_big) && (ext >= pow2(lim_ext) || ext == 0.0);
        Self {
            scale,
            inv: pow2(e),
            off: core::array::from_fn(|k| origin[k] * scale),
            origin,
            direct,
        }
    }

    #[inline(always)]
    fn to_search(&self, p: P) -> P {
        core::array::from_fn(|k| p[k] * self.scale - self.off[k])
    }

    fn to_world(&self, q: P) -> P {
        core::array::from_fn(|k| self.origin[k] + q[k] * self.inv)
    }
}

/// A fit in progress: the exact ball of the working set (search coordinates) and its support.
struct Fit {
    c: P,
    r2: f64,
    work: Vec<P>,
}

impl Fit {
    /// The exact ball of `work` ([`pivot_ball`]; deterministic).
    fn new(mut work: Vec<P>) -> Self {
        let (c, r2, se) = pivot_ball(&mut work, [0.0; 3], -1.0, 0);
        work.truncate(se);
        Self { c, r2, work }
    }

    /// Passes over `points`: each collects the points outside the current ball and (at most
    /// `refits` times) refits support ∪ outliers exactly ([`pivot_ball`]). Stops when no
    /// point is outside, when a refit no longer grows the ball (rounding), or when the refits
    /// are spent. Returns the last pass's rounded centre and largest computed squared
    /// distance (in the twin's precision; meaningful when `frame.direct`).
    fn run(
        &mut self,
        points: &[Vec3],
        frame: &Frame,
        refits: usize,
    ) -> Result<(Vec3, Real), BoundError> {
        let mut out: Vec<usize> = Vec::new();
        let mut done = 0usize;
        loop {
            let cw = to_real(frame.to_world(self.c))?;
            // The rounded centre in search coordinates and its offset from the fitted one: a
            // support point may be farther from the rounded centre by that much.
            let cs = frame.to_search(to_f64x3(cw));
            let rs = self.r2.sqrt() + d2(cs, self.c).sqrt();
            let thr_s = rs * rs * (1.0 + 2.0 * MTF_TOL);
            out.clear();
            let smax = if frame.direct {
                // Distances in the twin's precision: a margin over their rounding.
                let thr = thr_s * (frame.inv * frame.inv) * (1.0 + 16.0 * U_REAL);
                collect_direct(points, cw, thr as Real, &mut out)
            } else {
                collect_search(points, frame, cs, thr_s, &mut out) as Real
            };
            if out.is_empty() || done >= refits {
                return Ok((cw, smax));
            }
            done += 1;
            // New working set: the support, then the outliers; the pivoting takes the
            // farthest first.
            let before = self.work.len();
            for &i in &out {
                self.work.push(frame.to_search(point(points, i)));
            }
            let (nc, nr2, se) = pivot_ball(&mut self.work, self.c, self.r2, before);
            if !(nr2 > self.r2 && nr2.is_finite()) {
                self.work.truncate(before);
                return Ok((cw, smax));
            }
            self.c = nc;
            self.r2 = nr2;
            self.work.truncate(se);
        }
    }

    /// Fits a stride sample of about `size` points first (when there are many more), so that
    /// the passes over all points find few outliers.
    fn presample(&mut self, points: &[Vec3], frame: &Frame, size: usize) -> Result<(), BoundError> {
        if points.len() > 2 * size {
            let sample: Vec<Vec3> = points
                .iter()
                .step_by(points.len() / size)
                .copied()
                .collect();
            self.run(&sample, frame, usize::MAX)?;
        }
        Ok(())
    }
}

/// The sphere about a pass's rounded centre `cw` containing every point exactly.
fn finish(points: &[Vec3], frame: &Frame, cw: Vec3, smax: Real) -> Result<Sphere, BoundError> {
    let bound = if frame.direct {
        bound_from_max_d2_real(points, cw, smax)
    } else {
        let c = to_f64x3(cw);
        points
            .iter()
            .map(|p| dist_up(to_f64x3(*p), c))
            .fold(0.0, f64::max)
    };
    Ok(Sphere {
        center: cw,
        radius: radius_real(bound, 0.0)?,
    })
}

/// The largest of a block's squared distances (non-negative and never NaN here), reduced as
/// a tree so the comparisons of a block do not wait on each other.
#[inline(always)]
fn chunk_max(s: &[Real; CHUNK]) -> Real {
    const { assert!(CHUNK == 8) };
    let mx = |a: Real, b: Real| if b > a { b } else { a };
    mx(
        mx(mx(s[0], s[1]), mx(s[2], s[3])),
        mx(mx(s[4], s[5]), mx(s[6], s[7])),
    )
}

/// One pass in the input's coordinates around `c`, in the twin's precision: pushes the index
/// of every point with computed squared distance above `thr` (in index order); returns the
/// largest computed squared distance (see [`bound_from_max_d2_real`]). Each distance is
/// `s = (dx² + dy²) + dz²` with `d = p − c`, rounded step by step, on every path (the vector
/// path of the `f64` twin computes the same values, four points at a time).
fn collect_direct(points: &[Vec3], c: Vec3, thr: Real, out: &mut Vec<usize>) -> Real {
    #[cfg(target_arch = "x86_64")]
    if let Some(flat) = packed_f64(points) {
        if simd_ok() {
            let c = to_f64x3(c);
            // SAFETY: `simd_ok` checked that this CPU runs AVX2 (which includes AVX).
            return unsafe { x86::collect(flat, c, thr as f64, out) } as Real;
        }
    }
    let mut best: Real = 0.0;
    for (ci, ch) in points.chunks(CHUNK).enumerate() {
        let mut s: [Real; CHUNK] = [0.0; CHUNK];
        let dist2 = |p: Vec3| {
            let d = p - c;
            let q = d * d;
            (q.x + q.y) + q.z
        };
        if let Ok(full) = <&[Vec3; CHUNK]>::try_from(ch) {
            // A full block: a fixed trip count, unrolled.
            for (sj, &p) in s.iter_mut().zip(full) {
                *sj = dist2(p);
            }
        } else {
            for (sj, &p) in s.iter_mut().zip(ch) {
                *sj = dist2(p);
            }
        }
        let m = chunk_max(&s);
        best = if m > best { m } else { best };
        if m > thr {
            for (j, &sj) in s.iter().enumerate().take(ch.len()) {
                if sj > thr {
                    out.push(ci * CHUNK + j);
                }
            }
        }
    }
    best
}

/// The points as `3n` packed `f64` values `x0 y0 z0 x1 …` when this twin's vector is three
/// packed `f64` (glam's `DVec3`, the `f64` twin); `None` in the `f32` twin (`Vec3A`, padded).
#[inline(always)]
pub(super) fn packed_f64(points: &[Vec3]) -> Option<&[f64]> {
    if !IS_F32
        && core::mem::size_of::<Vec3>() == 3 * core::mem::size_of::<f64>()
        && core::mem::align_of::<Vec3>() == core::mem::align_of::<f64>()
    {
        // SAFETY: with these sizes and alignment `Vec3` is glam's `DVec3`, a `#[repr(C)]`
        // struct of exactly the three `f64` fields x, y, z (no padding), so `n` vectors are
        // `3n` consecutive, aligned `f64` values, borrowed for as long as `points`.
        Some(unsafe {
            core::slice::from_raw_parts(points.as_ptr().cast::<f64>(), 3 * points.len())
        })
    } else {
        None
    }
}

#[cfg(target_arch = "x86_64")]
use super::simd_ok;
/// Runs `f` with the bounding-volume vector passes turned off on the calling thread (see
/// [`super::with_scalar_passes`]; the sphere tests call it from here).
#[doc(hidden)]
pub use super::with_scalar_passes;

/// The `f64` twin's passes over packed points with AVX: four points per step, transposed to
/// one point per lane, the arithmetic identical to the scalar passes.
#[cfg(target_arch = "x86_64")]
mod x86 {
    use core::arch::x86_64::*;

    /// Four packed points `a = [x0 y0 z0 x1]`, `b = [y1 z1 x2 y2]`, `c = [z2 x3 y3 z3]` as
    /// `(x, y, z)`, lane `j` holding point `j`.
    #[inline(always)]
    unsafe fn soa(a: __m256d, b: __m256d, c: __m256d) -> (__m256d, __m256d, __m256d) {
        // SAFETY (whole body): register operations of AVX, which the caller runs.
        unsafe {
            let lo = _mm256_blend_pd::<0b1100>(a, b); // x0 y0 x2 y2
            let mid = _mm256_permute2f128_pd::<0x21>(a, c); // z0 x1 z2 x3
            let hi = _mm256_blend_pd::<0b1100>(b, c); // y1 z1 y3 z3
            (
                _mm256_blend_pd::<0b1010>(lo, mid),
                _mm256_shuffle_pd::<0b0101>(lo, hi),
                _mm256_blend_pd::<0b1010>(mid, hi),
            )
        }
    }

    /// [`super::collect_direct`] on packed points: the index of every point whose computed
    /// `(dx² + dy²) + dz²` exceeds `thr` is pushed (in order), and the largest is returned.
    ///
    /// # Safety
    /// The CPU must support AVX2.
    #[target_feature(enable = "avx2")]
    pub(super) unsafe fn collect(flat: &[f64], c: [f64; 3], thr: f64, out: &mut Vec<usize>) -> f64 {
        let n = flat.len() / 3;
        let blocks = n / 4;
        let mut best = 0.0f64;
        // SAFETY: every load reads 4 values inside `flat[12·b .. 12·b + 12]` for a block
        // `b < n / 4`, so within the slice; the rest are register operations of AVX2.
        unsafe {
            let ca = _mm256_setr_pd(c[0], c[1], c[2], c[0]);
            let cb = _mm256_setr_pd(c[1], c[2], c[0], c[1]);
            let cc = _mm256_setr_pd(c[2], c[0], c[1], c[2]);
            let vt = _mm256_set1_pd(thr);
            let mut vb = _mm256_setzero_pd();
            let p = flat.as_ptr();
            for b in 0..blocks {
                let q = p.add(12 * b);
                let da = _mm256_sub_pd(_mm256_loadu_pd(q), ca);
                let db = _mm256_sub_pd(_mm256_loadu_pd(q.add(4)), cb);
                let dc = _mm256_sub_pd(_mm256_loadu_pd(q.add(8)), cc);
                let (x, y, z) = soa(
                    _mm256_mul_pd(da, da),
                    _mm256_mul_pd(db, db),
                    _mm256_mul_pd(dc, dc),
                );
                let s = _mm256_add_pd(_mm256_add_pd(x, y), z);
                vb = _mm256_max_pd(vb, s);
                let m = _mm256_movemask_pd(_mm256_cmp_pd::<_CMP_GT_OQ>(s, vt));
                if m != 0 {
                    for j in 0..4 {
                        if m & (1 << j) != 0 {
                            out.push(4 * b + j);
                        }
                    }
                }
            }
            let mut lanes = [0.0f64; 4];
            _mm256_storeu_pd(lanes.as_mut_ptr(), vb);
            for l in lanes {
                best = if l > best { l } else { best };
            }
        }
        for i in 4 * blocks..n {
            let d = [
                flat[3 * i] - c[0],
                flat[3 * i + 1] - c[1],
                flat[3 * i + 2] - c[2],
            ];
            let s = (d[0] * d[0] + d[1] * d[1]) + d[2] * d[2];
            if s > thr {
                out.push(i);
            }
            best = if s > best { s } else { best };
        }
        best
    }

    /// The axis extremes of packed points: per axis the smallest and largest coordinate and
    /// the first index holding each, and whether every coordinate is finite (a sum of all
    /// values that is not finite is re-checked point by point, so an overflowing sum of
    /// finite values is not an error).
    ///
    /// Blocks of eight points reduce to a per-lane minimum and maximum; each lane of the
    /// running extremes remembers the first block that set it (strict comparisons), and at
    /// the end the winning lanes' blocks are searched for the first point with the value.
    ///
    /// # Safety
    /// The CPU must support AVX2.
    #[target_feature(enable = "avx2")]
    pub(super) unsafe fn scan(flat: &[f64]) -> Extremes {
        let n = flat.len() / 3;
        // Below two blocks the plain loop of the tail is cheaper than the lane bookkeeping.
        let blocks = if n >= 16 { n / 8 } else { 0 };
        let mut ex = Extremes {
            lo: [f64::INFINITY; 3],
            hi: [f64::NEG_INFINITY; 3],
            lo_i: [0; 3],
            hi_i: [0; 3],
            finite: true,
        };
        let mut sum = 0.0f64;
        if blocks > 0 {
            // Lane k of vector v (a: x y z x, b: y z x y, c: z x y z) holds axis AXIS[v][k].
            const AXIS: [[usize; 4]; 3] = [[0, 1, 2, 0], [1, 2, 0, 1], [2, 0, 1, 2]];
            let mut lo = [[0.0f64; 4]; 3];
            let mut hi = [[0.0f64; 4]; 3];
            let mut lob = [[0.0f64; 4]; 3];
            let mut hib = [[0.0f64; 4]; 3];
            // SAFETY: every load reads 4 values inside `flat[24·b .. 24·b + 24]` for a block
            // `b < n / 8`, so within the slice; stores go to local arrays of 4; the rest are
            // register operations of AVX2.
            unsafe {
                let p = flat.as_ptr();
                let mut vl = [_mm256_set1_pd(f64::INFINITY); 3];
                let mut vh = [_mm256_set1_pd(f64::NEG_INFINITY); 3];
                let mut bl = [_mm256_setzero_pd(); 3];
                let mut bh = [_mm256_setzero_pd(); 3];
                let mut fs = _mm256_setzero_pd();
                let mut blk = _mm256_setzero_pd();
                let one = _mm256_set1_pd(1.0);
                for b in 0..blocks {
                    let q = p.add(24 * b);
                    for v in 0..3 {
                        let u = _mm256_loadu_pd(q.add(4 * v));
                        let w = _mm256_loadu_pd(q.add(12 + 4 * v));
                        fs = _mm256_add_pd(fs, _mm256_add_pd(u, w));
                        let mn = _mm256_min_pd(u, w);
                        let mx = _mm256_max_pd(u, w);
                        let lt = _mm256_cmp_pd::<_CMP_LT_OQ>(mn, vl[v]);
                        let gt = _mm256_cmp_pd::<_CMP_GT_OQ>(mx, vh[v]);
                        vl[v] = _mm256_blendv_pd(vl[v], mn, lt);
                        vh[v] = _mm256_blendv_pd(vh[v], mx, gt);
                        bl[v] = _mm256_blendv_pd(bl[v], blk, lt);
                        bh[v] = _mm256_blendv_pd(bh[v], blk, gt);
                    }
                    blk = _mm256_add_pd(blk, one);
                }
                for v in 0..3 {
                    _mm256_storeu_pd(lo[v].as_mut_ptr(), vl[v]);
                    _mm256_storeu_pd(hi[v].as_mut_ptr(), vh[v]);
                    _mm256_storeu_pd(lob[v].as_mut_ptr(), bl[v]);
                    _mm256_storeu_pd(hib[v].as_mut_ptr(), bh[v]);
                }
                let mut f = [0.0f64; 4];
                _mm256_storeu_pd(f.as_mut_ptr(), fs);
                sum = (f[0] + f[1]) + (f[2] + f[3]);
            }
            // The first point of block `b` whose axis `k` coordinate is `x`.
            let first = |b: f64, k: usize, x: f64| -> usize {
                let b0 = 8usize.saturating_mul(b as usize).min(n);
                (b0..(b0 + 8).min(n))
                    .find(|&i| flat[3 * i + k] == x)
                    .unwrap_or(b0)
            };
            // Per axis: the extreme over its four lanes, the earliest block among the lanes
            // holding it (that block holds the first such point), searched once.
            for k in 0..3 {
                let (mut lx, mut lb) = (f64::INFINITY, f64::INFINITY);
                let (mut hx, mut hb) = (f64::NEG_INFINITY, f64::INFINITY);
                for v in 0..3 {
                    for l in 0..4 {
                        if AXIS[v][l] != k {
                            continue;
                        }
                        let (x, b) = (lo[v][l], lob[v][l]);
                        if x < lx || (x == lx && b < lb) {
                            (lx, lb) = (x, b);
                        }
                        let (x, b) = (hi[v][l], hib[v][l]);
                        if x > hx || (x == hx && b < hb) {
                            (hx, hb) = (x, b);
                        }
                    }
                }
                ex.lo[k] = lx;
                ex.hi[k] = hx;
                ex.lo_i[k] = first(lb, k, lx);
                ex.hi_i[k] = first(hb, k, hx);
            }
        }
        for i in 8 * blocks..n {
            for k in 0..3 {
                let x = flat[3 * i + k];
                sum += x;
                if x < ex.lo[k] {
                    ex.lo[k] = x;
                    ex.lo_i[k] = i;
                }
                if x > ex.hi[k] {
                    ex.hi[k] = x;
                    ex.hi_i[k] = i;
                }
            }
        }
        ex.finite = sum.is_finite() || flat.iter().all(|x| x.is_finite());
        ex
    }

    /// What [`scan`] finds.
    pub(super) struct Extremes {
        pub lo: [f64; 3],
        pub hi: [f64; 3],
        pub lo_i: [usize; 3],
        pub hi_i: [usize; 3],
        pub finite: bool,
    }
}

/// Unit roundoff of the twin's precision.
const U_REAL: f64 = Real::EPSILON as f64 * 0.5;

/// A proven upper bound on `max |p − c|` from the largest squared distance `s` computed in
/// the twin's precision by [`collect_direct`] (`d = p − c`, `s = (dx² + dy²) + dz²`, each
/// step rounded): when `s` is finite and above the underflow range, the exact value is at
/// most `s/(1 − u)^5`, so `√s·(1 + 3u)` (in `f64`, stepped up) bounds the distance. Out of
/// range, the distances are recomputed robustly.
fn bound_from_max_d2_real(points: &[Vec3], c: Vec3, s: Real) -> f64 {
    let lo = if IS_F32 { pow2(-100) } else { pow2(-960) };
    let s64 = s as f64;
    if s.is_finite() && s64 >= lo {
        ((s64.sqrt()) * (1.0 + 3.0 * U_REAL + 4.0 * U)).next_up()
    } else if s == 0.0 && points.iter().all(|p| *p == c) {
        0.0
    } else {
        let cf = to_f64x3(c);
        points
            .iter()
            .map(|p| dist_up(to_f64x3(*p), cf))
            .fold(0.0, f64::max)
    }
}

/// As [`collect_direct`], in search coordinates (the `f64` twin's extreme ranges).
fn collect_search(points: &[Vec3], frame: &Frame, c: P, thr: f64, out: &mut Vec<usize>) -> f64 {
    let mut best = 0.0f64;
    for (i, p) in points.iter().enumerate() {
        let s = d2(frame.to_search(to_f64x3(*p)), c);
        if s > thr {
            out.push(i);
        }
        best = if s > best { s } else { best };
    }
    best
}

/// The exact minimum enclosing sphere (RTR4 §22.3.2; Welzl 1991, "Smallest enclosing disks
/// (balls and ellipsoids)", with Gärtner's 1999 move-to-front and pivoting, "Fast and robust
/// smallest enclosing balls").
///
/// The six axis-extreme points are fitted first, then a stride sample of about 1024 points,
/// then the whole set: each pass over the points collects those outside the current ball,
/// and Gärtner's pivoting refits the support together with them (the farthest outside point
/// joins the support, refitted by Welzl's move-to-front recursion over at most five points,
/// until none is outside; deterministic, so results are reproducible), until no point lies
/// outside. Each refit grows the ball strictly, so this ends; in practice after two passes
/// over all points (expected linear time; a cap of 64 refits guards against rounding-level
/// creep). In the `f64` twin on x86-64 with AVX2 the scan and the passes take four points
/// per vector step, computing the same values as the scalar passes. The ball through 2–4
/// support points is built incrementally
/// (Gram–Schmidt on the boundary points, in `f64`, relative to the data's centre and scaled to
/// unit extent), which stays accurate on cospherical, coplanar, collinear and duplicate
/// points: a point numerically in the affine hull of the boundary never becomes a boundary
/// point.
///
/// Exact containment; optimal up to rounding: points outside the fitted ball by less than the
/// rounding of the distance passes (about 5e-7 of the radius in the `f32` twin, 1e-12 in
/// `f64`) are not refitted but covered by the final radius, so the radius exceeds the exact
/// minimum by at most that fraction plus the rounding of the centre to the twin
/// (`√3·ulp(|c|)`) and of the proven radius bound (a few ulps). Errors as
/// [`bounding_sphere`].
pub fn welzl(points: &[Vec3]) -> Result<Sphere, BoundError> {
    let sc = scan(points)?;
    let frame = Frame::new(&sc);
    let mut fit = Fit::new(axis_seed(points, &sc, &frame));
    fit.presample(points, &frame, 1024)?;
    let (cw, smax) = fit.run(points, &frame, 64)?;
    finish(points, &frame, cw, smax)
}

fn axis_seed(points: &[Vec3], sc: &Scan, frame: &Frame) -> Vec<P> {
    sc.lo_i
        .iter()
        .chain(sc.hi_i.iter())
        .map(|&i| frame.to_search(point(points, i)))
        .collect()
}

/// The default sphere: [`welzl`]'s fit with a bounded amount of work, the minimum sphere in
/// nearly every case (RTR4 §22.3.2).
///
/// The exact minimum sphere of the six axis-extreme points and of a stride sample of about
/// 1024 points, then at most three passes over all points: each of the first two collects
/// the points outside and refits the support with them exactly (as [`welzl`]); the pass
/// after the last refit sets the radius to take in every point about the refitted centre.
/// Unlike [`welzl`], which repeats passes until nothing is outside, the work is bounded (the
/// scan, three passes, and the fits of the outliers); on most inputs the second pass already
/// finds nothing outside and the result is [`welzl`]'s. Approximate only when the third pass
/// still finds points outside: on the shared meshes (as supplied and under 16 rotations) the
/// radius is within 1.00002 of the minimum, 1.00000 on average (see the `bound_sphere`
/// bench). Exact containment. Errors as [`bounding_sphere`].
pub fn fast(points: &[Vec3]) -> Result<Sphere, BoundError> {
    let sc = scan(points)?;
    let frame = Frame::new(&sc);
    let mut fit = Fit::new(axis_seed(points, &sc, &frame));
    fit.presample(points, &frame, 1024)?;
    let (cw, smax) = fit.run(points, &frame, 2)?;
    finish(points, &frame, cw, smax)
}

/// The axis part of an extremes scan as a [`Scan`] (the first three slabs are the axes).
fn scan_from_extremes(points: &[Vec3], lo_i: &[usize], hi_i: &[usize]) -> Result<Scan, BoundError> {
    if points.is_empty() {
        return Err(BoundError::Empty);
    }
    let mut sc = Scan {
        lo: [0.0; 3],
        hi: [0.0; 3],
        lo_i: [0; 3],
        hi_i: [0; 3],
    };
    for k in 0..3 {
        let (a, b) = (
            lo_i.get(k).copied().unwrap_or(0),
            hi_i.get(k).copied().unwrap_or(0),
        );
        sc.lo_i[k] = a;
        sc.hi_i[k] = b;
        sc.lo[k] = point(points, a)[k];
        sc.hi[k] = point(points, b)[k];
    }
    Ok(sc)
}

/// The distinct extremal points of an extremes scan, in search coordinates.
fn extremal(points: &[Vec3], lo_i: &[usize], hi_i: &[usize], frame: &Frame) -> Vec<P> {
    let mut idx: Vec<usize> = lo_i.iter().chain(hi_i.iter()).copied().collect();
    idx.sort_unstable();
    idx.dedup();
    idx.into_iter()
        .map(|i| frame.to_search(point(points, i)))
        .collect()
}

/// EPOS-k (Larsson 2008, "Fast and tight fitting bounding spheres"): the extreme points along
/// the `N` k-DOP directions, their exact minimum sphere, then Ritter's growth pass over all
/// points. Small inputs (at most `2N` points) get the exact sphere of all points.
fn epos<const N: usize>(points: &[Vec3]) -> Result<Sphere, BoundError> {
    let (lo_i, hi_i) = approx_extremes::<N>(points)?;
    let sc = scan_from_extremes(points, &lo_i, &hi_i)?;
    let frame = Frame::new(&sc);
    if points.len() <= 2 * N {
        let all = points
            .iter()
            .map(|p| frame.to_search(to_f64x3(*p)))
            .collect();
        let mut fit = Fit::new(all);
        let (cw, smax) = fit.run(points, &frame, usize::MAX)?;
        return finish(points, &frame, cw, smax);
    }
    let mut ext = extremal(points, &lo_i, &hi_i, &frame);
    let (c, r2, _) = small_ball(&mut ext);
    let c = frame.to_world(c);
    let r = r2.sqrt() * frame.inv;
    let (c, r) = grow(points, c, r);
    contain(points, c, r)
}

/// EPOS-6 (Larsson 2008): extreme points along the 3 axes, their exact sphere, then Ritter's
/// growth pass (RTR4 §22.3.2 cites the family through Ritter and Welzl).
///
/// Approximate: on the shared meshes 1.0065 times the minimum radius on average, up to
/// 1.044. The stored radius is the grown radius, raised if needed so that the rounded centre
/// contains every point exactly. Errors as [`bounding_sphere`].
pub fn epos6(points: &[Vec3]) -> Result<Sphere, BoundError> {
    epos::<3>(points)
}

/// EPOS-14 (Larsson 2008): extreme points along the 7 directions of the 14-DOP (axes and cube
/// diagonals), their exact sphere, then Ritter's growth pass. Approximate (on the shared
/// meshes 1.0016 times the minimum radius on average, up to 1.014); exact containment as
/// [`epos6`]. Errors as [`bounding_sphere`].
pub fn epos14(points: &[Vec3]) -> Result<Sphere, BoundError> {
    epos::<7>(points)
}

/// EPOS-26 (Larsson 2008): extreme points along the 13 directions of the 26-DOP (axes,
/// diagonals, edge directions), their exact sphere, then Ritter's growth pass. Approximate
/// (on the shared meshes 1.0008 times the minimum radius on average, up to 1.010); exact
/// containment as [`epos6`]. Errors as [`bounding_sphere`].
pub fn epos26(points: &[Vec3]) -> Result<Sphere, BoundError> {
    epos::<13>(points)
}

// ---------------------------------------------------------------------------------------------
// Spheres around spheres.

fn check_children(children: &[Sphere]) -> Result<(), BoundError> {
    if children.is_empty() {
        return Err(BoundError::Empty);
    }
    if let Some(index) = children
        .iter()
        .position(|s| !(s.center.is_finite() && s.radius.is_finite()))
    {
        return Err(BoundError::NonFinite { index });
    }
    Ok(())
}

/// The AABB of the children, each widened by its radius (in `f64`; a negative radius counts
/// as 0).
fn children_box(children: &[Sphere]) -> (P, P) {
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for s in children {
        let c = to_f64x3(s.center);
        let r = (s.radius as f64).max(0.0);
        for ((l, h), x) in lo.iter_mut().zip(hi.iter_mut()).zip(c) {
            *l = l.min(x - r);
            *h = h.max(x + r);
        }
    }
    (lo, hi)
}

/// The smallest radius about `center` holding every child exactly: a proven bound on
/// `max |c_i − center| + r_i`, rounded up (a negative child radius counts as 0).
fn radius_around(children: &[Sphere], center: Vec3) -> Result<Real, BoundError> {
    let c = to_f64x3(center);
    let mut bound = 0.0f64;
    for s in children {
        let d = dist_up(to_f64x3(s.center), c);
        let r = (s.radius as f64).max(0.0);
        bound = bound.max((d + r).next_up());
    }
    radius_real(bound, 0.0)
}

/// A sphere enclosing every child sphere (children of different radii), the book's way (RTR4
/// §22.3.2): the centre of the AABB of the children (each widened by its radius), then a
/// second pass sets the radius to the largest `|c_i − c| + r_i`.
///
/// Exact containment of every child ball (rational arithmetic on the stored values); a
/// negative child radius counts as 0. Approximate fit; [`around_spheres_tight`] is tighter.
/// Errors: [`BoundError::Empty`]; [`BoundError::NonFinite`] with the first child whose centre
/// or radius is not finite; [`BoundError::Overflow`].
pub fn around_spheres(children: &[Sphere]) -> Result<Sphere, BoundError> {
    check_children(children)?;
    let (lo, hi) = children_box(children);
    let center = to_real(core::array::from_fn(|k| lo[k] * 0.5 + hi[k] * 0.5))?;
    Ok(Sphere {
        center,
        radius: radius_around(children, center)?,
    })
}

/// A near-minimal sphere enclosing every child sphere: the minimum sphere of points sampled
/// on the children (their six axis extremes), refined by adding, for each child still poking
/// out, its point farthest from the current centre, and refitting exactly (at most 16
/// rounds). Never looser than [`around_spheres`] (the smaller of the two is returned).
///
/// RTR4 §22.3.2 (spheres around child spheres). Exact containment as [`around_spheres`];
/// the fit converges toward the minimum sphere of the balls from below, typically within
/// 1e-6 of it. Errors as [`around_spheres`].
pub fn around_spheres_tight(children: &[Sphere]) -> Result<Sphere, BoundError> {
    let book = around_spheres(children)?;
    // Search frame from the AABB of the children.
    let (lo, hi) = children_box(children);
    let sc = Scan {
        lo,
        hi,
        lo_i: [0; 3],
        hi_i: [0; 3],
    };
    let frame = Frame::new(&sc);
    let balls: Vec<(P, f64)> = children
        .iter()
        .map(|s| {
            (
                frame.to_search(to_f64x3(s.center)),
                (s.radius as f64).max(0.0) * frame.scale,
            )
        })
        .collect();
    let mut work: Vec<P> = Vec::with_capacity(6 * balls.len());
    for &(c, r) in &balls {
        for k in 0..3 {
            for sgn in [-1.0, 1.0] {
                let mut p = c;
                p[k] += sgn * r;
                work.push(p);
            }
        }
    }
    let mut rng = Rng(SEED);
    rng.shuffle(&mut work);
    let (mut c, mut r2, se) = small_ball(&mut work);
    work.truncate(se);
    for _ in 0..16 {
        let r = r2.sqrt();
        let before = work.len();
        for &(bc, br) in &balls {
            let d = d2(bc, c).sqrt();
            if d + br > r * (1.0 + 1e-9) + 1e-300 {
                let far = if d > 0.0 {
                    core::array::from_fn(|k| bc[k] + (bc[k] - c[k]) * (br / d))
                } else {
                    [bc[0] + br, bc[1], bc[2]]
                };
                work.push(far);
            }
        }
        if work.len() == before {
            break;
        }
        let (nc, nr2, se) = small_ball(&mut work);
        if !(nr2 > r2 && nr2.is_finite()) {
            work.truncate(before);
            break;
        }
        c = nc;
        r2 = nr2;
        work.truncate(se);
    }
    let center = to_real(frame.to_world(c))?;
    let tight = Sphere {
        center,
        radius: radius_around(children, center)?,
    };
    Ok(if tight.radius <= book.radius {
        tight
    } else {
        book
    })
}

/// A sphere enclosing equal spheres of `radius` about `centres` (RTR4 §22.3.2): the centres
/// are bounded as points by `method` and the child radius added at the end. With
/// [`SphereMethod::Welzl`] this is the minimum sphere of the balls (the minimum sphere of
/// equal balls is that of their centres, grown by the radius).
///
/// Exact containment of every ball. A negative radius counts as 0. Errors as
/// [`bounding_sphere`]; a NaN or infinite `radius` is reported as
/// [`BoundError::NonFinite`] with index 0.
pub fn around_equal_spheres(
    centres: &[Vec3],
    radius: Real,
    method: SphereMethod,
) -> Result<Sphere, BoundError> {
    let s = bounding_sphere(centres, method)?;
    if !radius.is_finite() {
        return Err(BoundError::NonFinite { index: 0 });
    }
    let r = (s.radius as f64 + (radius as f64).max(0.0)).next_up();
    Ok(Sphere {
        center: s.center,
        radius: radius_real(r, 0.0)?,
    })
}
