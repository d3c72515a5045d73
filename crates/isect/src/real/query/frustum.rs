//! Frustum against bounding volumes: the plane-by-plane classification used for view-frustum
//! culling (RTR4 §22.14, built from the plane/box test of §22.10 and the plane/sphere test at
//! its start), and exact siblings.
//!
//! ## Plane by plane (the defaults)
//! For each of the six planes, `s` is the signed distance of the volume's centre and `e` its
//! extent along the normal (the radius for a sphere, `Σ hᵢ|nᵢ|` for an AABB, `Σ hᵢ|n·aᵢ|` for an
//! OBB). The volume is Outside when some plane has `s − e > 0`, Inside when every plane has
//! `s + e < 0`, else Intersecting. This is conservative by nature: a volume outside the frustum
//! near an edge or a corner, straddling two planes without being outside either, is reported
//! Intersecting. It is also made conservative against rounding: each comparison is widened by
//! a derived bound ([`PBP_TOL`]), so Outside is never reported for a volume that touches the
//! inner side of every plane, and Inside never for one that touches a plane.
//!
//! ## Exact
//! The `*_exact` functions take the frustum to be the intersection of the six closed half-
//! spaces `n·x + d ≤ 0`, with each float as the rational it is (the planes and the `corners`
//! of a [`Frustum`] are rounded separately and need not agree; the planes define the set, the
//! corners are only a hint). Outside means the closed volume and that set are disjoint; Inside
//! means the volume lies strictly inside every plane (touching a plane from inside is
//! Intersecting, as in the book's plane rule); else Intersecting. Each is an exact decision,
//! filtered: `f64` with a running error bound first, rationals only where that cannot decide.

use super::super::geom::{Aabb, Frustum, Obb, Sphere};
use super::super::{Real, Vec3};
use super::sat::{finite3, n3, nadd, ncross, ndot, nscale, nsub, Fe, Num, N3};
use super::Classify;
use crate::exact::Rational;
use crate::Classification;

/// The widening of the plane-by-plane comparisons, relative to the magnitudes involved:
/// `tol = PBP_TOL · (|n|·(|c| + W) + |d| + e_sphere) + Real::MIN_POSITIVE`, where `W` is the
/// box's componentwise half-extent in world space (`h` for an AABB, `Σ hᵢ|aᵢ|` for an OBB).
///
/// Derivation: `s = n·c + d` has at most 4 roundings per term (γ₄; γ₅ for an AABB whose centre
/// `min/2 + max/2` is itself rounded); the extent has at most 6 (OBB: `|n·aᵢ|`, `× hᵢ`, two
/// sums; γ₆ of `|n|·W`); `s ∓ e` adds one rounding `u`. All of that is below `7u` of the
/// magnitudes, and `5ε = 10u` leaves room for the rounding of `tol` itself. The absolute
/// `MIN_POSITIVE` term covers underflow.
pub const PBP_TOL: Real = 5.0 * Real::EPSILON;

#[inline(always)]
fn finish(inside: bool) -> Classification {
    if inside {
        Classification::Inside
    } else {
        Classification::Intersecting
    }
}

/// Frustum/sphere, plane by plane (RTR4 §22.14 with the plane/sphere test of §22.10).
///
/// Per plane: `s = n·c + d`, extent `e = r·(1 + |n|²)/2`, which is `r` for a unit normal and
/// never less than `r·|n|` (so a frustum with non-unit normals, built through public fields, is
/// still classified conservatively). Outside if `s − e > tol` for some plane, Inside if
/// `s + e < −tol` for all, else Intersecting, with `tol` of [`PBP_TOL`]: conservative against
/// rounding (never Outside when the ball meets the inner side of every plane, never Inside when
/// it touches a plane), and by nature (may say Intersecting near a frustum edge or corner; see
/// [`frustum_sphere_exact`]). A negative radius counts as its absolute value; any NaN or
/// infinity gives Intersecting.
pub fn frustum_sphere(f: &Frustum, s: &Sphere) -> Classification {
    let c = s.center;
    let r = s.radius.abs();
    let ac = c.abs();
    let mut inside = true;
    for p in &f.planes {
        let n = p.normal;
        let dist = n.x * c.x + n.y * c.y + n.z * c.z + p.d;
        let e = r * (0.5 + 0.5 * (n.x * n.x + n.y * n.y + n.z * n.z));
        let tol = PBP_TOL
            * (n.x.abs() * ac.x + n.y.abs() * ac.y + n.z.abs() * ac.z + p.d.abs() + e)
            + Real::MIN_POSITIVE;
        if dist - e > tol {
            return Classification::Outside;
        }
        inside &= dist + e < -tol;
    }
    finish(inside)
}

/// Frustum/AABB, plane by plane in centre/extent form (RTR4 §22.14 with §22.10.1):
/// `s = n·c + d`, `e = Σ hᵢ|nᵢ|`.
///
/// Outside if `s − e > tol` for some plane, Inside if `s + e < −tol` for all, else
/// Intersecting; `tol` from [`PBP_TOL`] makes it conservative against rounding (never Outside
/// when the box meets the inner side of every plane; never Inside when it touches a plane).
/// Conservative by nature near frustum edges and corners (see [`frustum_aabb_exact`]). A flat
/// box is fine; an inverted one (`min > max`, public fields) is the box spanned by its corners.
/// Any NaN or infinity gives Intersecting.
pub fn frustum_aabb(f: &Frustum, b: &Aabb) -> Classification {
    let c = b.min * 0.5 + b.max * 0.5;
    let h = (b.max * 0.5 - b.min * 0.5).abs();
    let m = c.abs() + h;
    let mut inside = true;
    for p in &f.planes {
        let n = p.normal;
        let (ax, ay, az) = (n.x.abs(), n.y.abs(), n.z.abs());
        let s = n.x * c.x + n.y * c.y + n.z * c.z + p.d;
        let e = ax * h.x + ay * h.y + az * h.z;
        let tol = PBP_TOL * (ax * m.x + ay * m.y + az * m.z + p.d.abs()) + Real::MIN_POSITIVE;
        if s - e > tol {
            return Classification::Outside;
        }
        inside &= s + e < -tol;
    }
    finish(inside)
}

/// Frustum/OBB, plane by plane (RTR4 §22.14 with §22.10.2): `s = n·c + d`,
/// `e = Σ hᵢ|n·aᵢ|`.
///
/// Same rules and rounding guarantee as [`frustum_aabb`] (`tol` from [`PBP_TOL`] with
/// `W = Σ hᵢ|aᵢ|`), for the parallelepiped `c + Σ tᵢaᵢ`, `|tᵢ| ≤ |hᵢ|`, of the float axes as
/// given (they need not be exactly orthonormal). Conservative by nature near edges and corners
/// (see [`frustum_obb_exact`]). Negative half-lengths count as their absolute values; any NaN
/// or infinity gives Intersecting.
pub fn frustum_obb(f: &Frustum, b: &Obb) -> Classification {
    let c = b.center;
    let h = b.half.abs();
    let [a0, a1, a2] = b.axes;
    let w = a0.abs() * h.x + a1.abs() * h.y + a2.abs() * h.z;
    let m = c.abs() + w;
    let mut inside = true;
    for p in &f.planes {
        let n = p.normal;
        let s = n.x * c.x + n.y * c.y + n.z * c.z + p.d;
        let d0 = n.x * a0.x + n.y * a0.y + n.z * a0.z;
        let d1 = n.x * a1.x + n.y * a1.y + n.z * a1.z;
        let d2 = n.x * a2.x + n.y * a2.y + n.z * a2.z;
        let e = h.x * d0.abs() + h.y * d1.abs() + h.z * d2.abs();
        let tol = PBP_TOL * (n.x.abs() * m.x + n.y.abs() * m.y + n.z.abs() * m.z + p.d.abs())
            + Real::MIN_POSITIVE;
        if s - e > tol {
            return Classification::Outside;
        }
        inside &= s + e < -tol;
    }
    finish(inside)
}

impl Classify<Sphere> for Frustum {
    /// [`frustum_sphere`] (plane by plane, conservative).
    fn classify(&self, volume: &Sphere) -> Classification {
        frustum_sphere(self, volume)
    }
}

impl Classify<Aabb> for Frustum {
    /// [`frustum_aabb`] (plane by plane, conservative).
    fn classify(&self, volume: &Aabb) -> Classification {
        frustum_aabb(self, volume)
    }
}

impl Classify<Obb> for Frustum {
    /// [`frustum_obb`] (plane by plane, conservative).
    fn classify(&self, volume: &Obb) -> Classification {
        frustum_obb(self, volume)
    }
}

// ---------------------------------------------------------------------------------------------
// Exact.
// ---------------------------------------------------------------------------------------------

/// The planes as `f64` (exact), or `None` when some value is not finite.
struct Planes64 {
    n: [[f64; 3]; 6],
    d: [f64; 6],
}

fn planes64(f: &Frustum) -> Option<Planes64> {
    let n = f.planes.map(|p| super::super::to_f64x3(p.normal));
    let d = f.planes.map(|p| p.d as f64);
    if n.iter().all(|&v| finite3(v)) && d.iter().all(|x| x.is_finite()) {
        Some(Planes64 { n, d })
    } else {
        None
    }
}

/// Sign condition `x ≤ 0`: `Some(true/false)` when certain.
#[inline]
fn le0<T: Num>(x: &T) -> Option<bool> {
    x.sign().map(|s| s <= 0)
}

/// A conjunction of conditions: `Some(false)` as soon as one is certainly false, `Some(true)`
/// when all are certainly true, else `None`.
#[inline]
fn all_of(conds: impl IntoIterator<Item = Option<bool>>) -> Option<bool> {
    let mut unsure = false;
    for c in conds {
        match c {
            Some(false) => return Some(false),
            Some(true) => {}
            None => unsure = true,
        }
    }
    if unsure {
        None
    } else {
        Some(true)
    }
}

/// Exact: is `p` in the closed frustum (on the inner side of, or on, every plane)?
///
/// Exact decision (filtered: `f64` with an error bound, rationals when it cannot decide) for
/// the six planes as given (RTR4 §22.14 context: the point test a frustum/volume test reduces
/// to for a zero-size volume). NaN or infinity anywhere gives `false`.
pub fn frustum_point(f: &Frustum, p: Vec3) -> bool {
    let Some(pl) = planes64(f) else {
        return false;
    };
    let p = super::super::to_f64x3(p);
    if !finite3(p) {
        return false;
    }
    fn side<T: Num>(n: [f64; 3], d: f64, p: [f64; 3]) -> Option<bool> {
        le0(&ndot(&n3::<T>(n), &n3(p)).add(&T::of(d)))
    }
    (0..6).all(|k| {
        side::<Fe>(pl.n[k], pl.d[k], p)
            .or_else(|| side::<Rational>(pl.n[k], pl.d[k], p))
            .unwrap_or(false)
    })
}

// ---- boxes: a small exact LP in the box's own coordinates -----------------------------------

/// A box as exact floats: an AABB `[lo, hi]`, or an OBB `c + Σ tᵢaᵢ` with `|tᵢ| ≤ hᵢ`.
enum BoxIn {
    Aabb {
        lo: [f64; 3],
        hi: [f64; 3],
    },
    Obb {
        c: [f64; 3],
        a: [[f64; 3]; 3],
        h: [f64; 3],
    },
}

impl BoxIn {
    fn finite(&self) -> bool {
        match self {
            BoxIn::Aabb { lo, hi } => finite3(*lo) && finite3(*hi),
            BoxIn::Obb { c, a, h } => finite3(*c) && finite3(*h) && a.iter().all(|&v| finite3(v)),
        }
    }
    /// The local box `[lo, hi]` per axis (exact floats).
    fn local(&self) -> ([f64; 3], [f64; 3]) {
        match self {
            BoxIn::Aabb { lo, hi } => (*lo, *hi),
            BoxIn::Obb { h, .. } => ([-h[0], -h[1], -h[2]], *h),
        }
    }
    /// Local coordinates of a world point, clamped into the local box (any float there is a
    /// point of the box, exactly).
    fn clamp_local(&self, g: [f64; 3]) -> [f64; 3] {
        let (lo, hi) = self.local();
        let t = match self {
            BoxIn::Aabb { .. } => g,
            BoxIn::Obb { c, a, .. } => {
                let q = [g[0] - c[0], g[1] - c[1], g[2] - c[2]];
                let dot = |v: [f64; 3]| v[0] * q[0] + v[1] * q[1] + v[2] * q[2];
                [dot(a[0]), dot(a[1]), dot(a[2])]
            }
        };
        core::array::from_fn(|i| {
            let x = if t[i].is_nan() { 0.0 } else { t[i] };
            x.max(lo[i]).min(hi[i])
        })
    }
}

/// The frustum in the box's local coordinates `t ∈ [lo, hi]`: constraint `k` is
/// `P_k · t + D_k ≤ 0` (for an AABB `P_k = n_k`, `D_k = d_k`; for an OBB
/// `P_k,i = n_k·a_i`, `D_k = d_k + n_k·c`).
struct Lp<T> {
    p: [N3<T>; 6],
    d: [T; 6],
    lo: N3<T>,
    hi: N3<T>,
}

impl<T: Num> Lp<T> {
    fn new(pl: &Planes64, b: &BoxIn) -> Self {
        let (lo, hi) = b.local();
        let (p, d) = match b {
            BoxIn::Aabb { .. } => (
                core::array::from_fn(|k| n3(pl.n[k])),
                core::array::from_fn(|k| T::of(pl.d[k])),
            ),
            BoxIn::Obb { c, a, .. } => {
                let a: [N3<T>; 3] = [n3(a[0]), n3(a[1]), n3(a[2])];
                let c: N3<T> = n3(*c);
                (
                    core::array::from_fn(|k| {
                        let n = n3::<T>(pl.n[k]);
                        [ndot(&n, &a[0]), ndot(&n, &a[1]), ndot(&n, &a[2])]
                    }),
                    core::array::from_fn(|k| T::of(pl.d[k]).add(&ndot(&n3(pl.n[k]), &c))),
                )
            }
        };
        Lp {
            p,
            d,
            lo: n3(lo),
            hi: n3(hi),
        }
    }

    /// Min and max of constraint `k`'s left side over the box (its n- and p-vertex values).
    fn range(&self, k: usize) -> (T, T) {
        let mut mn = self.d[k].clone();
        let mut mx = self.d[k].clone();
        for i in 0..3 {
            let a = self.p[k][i].mul(&self.lo[i]);
            let b = self.p[k][i].mul(&self.hi[i]);
            mn = mn.add(&a.min(&b));
            mx = mx.add(&a.max(&b));
        }
        (mn, mx)
    }

    /// Is the box point `x` (exact floats) inside every constraint of `planes`?
    fn witness(&self, x: [f64; 3], planes: &[usize]) -> Option<bool> {
        let x: N3<T> = n3(x);
        all_of(
            planes
                .iter()
                .map(|&k| le0(&self.d[k].add(&ndot(&self.p[k], &x)))),
        )
    }

    /// Candidate `c` of the dual certificate: `Some(true)` when its non-negative combination of
    /// constraints is certainly positive over the whole box (so the box misses the frustum),
    /// `Some(false)` when it certainly is not a certificate, `None` when unsure.
    fn candidate(&self, c: Cand) -> Option<bool> {
        let z = || T::of(0.0);
        let mut s = [0usize; 4];
        let mut v: [T; 4] = [z(), z(), z(), z()];
        let len;
        match c {
            Cand::One(k) => {
                return self.range(k).0.sign().map(|x| x > 0);
            }
            Cand::Two(j, k, i) => {
                s[0] = j;
                s[1] = k;
                v[0] = self.p[k][i].clone();
                v[1] = self.p[j][i].neg();
                len = 2;
            }
            Cand::Three(t, i1, i2) => {
                let u: N3<T> = core::array::from_fn(|m| self.p[t[m]][i1].clone());
                let w: N3<T> = core::array::from_fn(|m| self.p[t[m]][i2].clone());
                let x = ncross(&u, &w);
                s[..3].copy_from_slice(&t);
                let [x0, x1, x2] = x;
                v[0] = x0;
                v[1] = x1;
                v[2] = x2;
                len = 3;
            }
            Cand::Four(q) => {
                let det = |a: usize, b: usize, c: usize| {
                    ndot(&self.p[q[a]], &ncross(&self.p[q[b]], &self.p[q[c]]))
                };
                s = q;
                v[0] = det(1, 2, 3);
                v[1] = det(0, 2, 3).neg();
                v[2] = det(0, 1, 3);
                v[3] = det(0, 1, 2).neg();
                len = 4;
            }
        }
        let (mut pos, mut neg, mut unsure) = (false, false, false);
        for x in &v[..len] {
            match x.sign() {
                Some(1) => pos = true,
                Some(-1) => neg = true,
                Some(_) => {}
                None => unsure = true,
            }
        }
        if pos && neg {
            return Some(false);
        }
        if unsure {
            return None;
        }
        if !pos && !neg {
            return Some(false);
        }
        let mu: Vec<T> = v[..len]
            .iter()
            .map(|x| if neg { x.neg() } else { x.clone() })
            .collect();
        // g(μ) = Σ μ_m D_m + Σ_i min over [lo_i, hi_i] of λ_i t_i, with λ = Σ μ_m P_m.
        let mut g = z();
        for (m, mu_m) in mu.iter().enumerate() {
            g = g.add(&mu_m.mul(&self.d[s[m]]));
        }
        for i in 0..3 {
            let mut lam = z();
            for (m, mu_m) in mu.iter().enumerate() {
                lam = lam.add(&mu_m.mul(&self.p[s[m]][i]));
            }
            g = g.add(&lam.mul(&self.lo[i]).min(&lam.mul(&self.hi[i])));
        }
        g.sign().map(|x| x > 0)
    }
}

/// A vertex of the dual problem's arrangement: a support of 1–4 planes and the local axes on
/// which the combined normal vanishes (see [`frustum_aabb_exact`]).
#[derive(Clone, Copy, Debug)]
enum Cand {
    One(usize),
    Two(usize, usize, usize),
    Three([usize; 3], usize, usize),
    Four([usize; 4]),
}

/// Every candidate whose support lies in the planes `t` (the others contain the whole box and
/// are redundant).
fn candidates(t: &[usize]) -> Vec<Cand> {
    let n = t.len();
    let mut out = Vec::new();
    for a in 0..n {
        out.push(Cand::One(t[a]));
        for b in a + 1..n {
            for i in 0..3 {
                out.push(Cand::Two(t[a], t[b], i));
            }
            for c in b + 1..n {
                for (i1, i2) in [(0, 1), (0, 2), (1, 2)] {
                    out.push(Cand::Three([t[a], t[b], t[c]], i1, i2));
                }
                for d in c + 1..n {
                    out.push(Cand::Four([t[a], t[b], t[c], t[d]]));
                }
            }
        }
    }
    out
}

fn classify_box_exact(f: &Frustum, b: BoxIn) -> Classification {
    let Some(pl) = planes64(f) else {
        return Classification::Intersecting;
    };
    if !b.finite() {
        return Classification::Intersecting;
    }
    let lp = Lp::<Fe>::new(&pl, &b);
    let mut lpq: Option<Lp<Rational>> = None;
    let ranges: [(Fe, Fe); 6] = core::array::from_fn(|k| lp.range(k));
    // Outside by one plane (the book's test, certified).
    if ranges.iter().any(|r| r.0.sign() == Some(1)) {
        return Classification::Outside;
    }
    // Inside: strictly inside every plane, exactly.
    let mut inside = true;
    let mut unsure = Vec::new();
    for (k, r) in ranges.iter().enumerate() {
        match r.1.sign() {
            Some(-1) => {}
            Some(_) => {
                inside = false;
                break;
            }
            None => unsure.push(k),
        }
    }
    if inside && !unsure.is_empty() {
        let q = lpq.get_or_insert_with(|| Lp::new(&pl, &b));
        inside = unsure.iter().all(|&k| q.range(k).1.sign() == Some(-1));
    }
    if inside {
        return Classification::Inside;
    }
    // Planes that certainly contain the whole box are redundant: box ∩ frustum is the same
    // without them. Only the others take part below.
    let t: Vec<usize> = (0..6).filter(|&k| ranges[k].1.sign() != Some(-1)).collect();
    // A witness point of the box inside the frustum: the centre, each plane's n-vertex, and
    // the frustum's corners and corner centroid clamped into the box.
    let (lo, hi) = b.local();
    let mut points: Vec<[f64; 3]> = Vec::with_capacity(16);
    points.push(core::array::from_fn(|i| {
        (lo[i] * 0.5 + hi[i] * 0.5).max(lo[i]).min(hi[i])
    }));
    for &k in &t {
        points.push(core::array::from_fn(|i| {
            if lp.p[k][i].approx() >= 0.0 {
                lo[i]
            } else {
                hi[i]
            }
        }));
    }
    let mut g = [0.0f64; 3];
    for c in &f.corners {
        let c = super::super::to_f64x3(*c);
        for i in 0..3 {
            g[i] += c[i] / 8.0;
        }
        points.push(b.clamp_local(c));
    }
    points.push(b.clamp_local(g));
    if points.iter().any(|&x| lp.witness(x, &t) == Some(true)) {
        return Classification::Intersecting;
    }
    // The exact decision: the box misses the frustum iff some candidate certifies it.
    let mut unsure: Vec<Cand> = Vec::new();
    for c in candidates(&t) {
        match lp.candidate(c) {
            Some(true) => return Classification::Outside,
            Some(false) => {}
            None => unsure.push(c),
        }
    }
    if !unsure.is_empty() {
        let q = lpq.get_or_insert_with(|| Lp::new(&pl, &b));
        if unsure.into_iter().any(|c| q.candidate(c) == Some(true)) {
            return Classification::Outside;
        }
    }
    Classification::Intersecting
}

/// Exact frustum/AABB classification against the six half-spaces as given.
///
/// Outside when the closed box and the closed frustum (intersection of the half-spaces
/// `n·x + d ≤ 0`) are disjoint, Inside when the box is strictly inside every plane, else
/// Intersecting. Exact decision, touching included (RTR4 §22.14's plane-by-plane test is
/// the first filter; this adds what it misses near edges and corners).
///
/// Method: in the box's coordinates the question is the feasibility of a small LP. By LP
/// duality the box misses the frustum exactly when some non-negative combination
/// `Σ μₖ(nₖ·x + dₖ)` of the planes is positive over the whole box; the best combination is a
/// vertex of the arrangement cut by `λᵢ(μ) = 0` (the combined normal orthogonal to a box axis),
/// which has a support of 1 to 4 planes: single planes (the book's test), pairs whose combined
/// normal is orthogonal to a box axis (the edge × edge axes of SAT), triples orthogonal to two
/// box axes (the box's face normals), and quadruples (empty frusta). Planes that certainly
/// contain the whole box are dropped first (they do not change box ∩ frustum), which leaves
/// few candidates (at most 126); each is evaluated in `f64` with a running error bound and in
/// rationals only if that cannot decide. Before that, a witness point of the box inside the
/// frustum (the centre, n-vertices, clamped frustum corners) settles the common Intersecting
/// case cheaply. A flat box is fine; an inverted one (`min > max`) is the box
/// spanned by its corners. Any NaN or infinity gives Intersecting (undecidable, conservative).
pub fn frustum_aabb_exact(f: &Frustum, b: &Aabb) -> Classification {
    let (a, c) = (super::super::to_f64x3(b.min), super::super::to_f64x3(b.max));
    if !(finite3(a) && finite3(c)) {
        return Classification::Intersecting;
    }
    classify_box_exact(
        f,
        BoxIn::Aabb {
            lo: core::array::from_fn(|i| a[i].min(c[i])),
            hi: core::array::from_fn(|i| a[i].max(c[i])),
        },
    )
}

/// Exact frustum/OBB classification against the six half-spaces as given, for the
/// parallelepiped `c + Σ tᵢaᵢ`, `|tᵢ| ≤ |hᵢ|`, of the float axes as given.
///
/// Same definition and method as [`frustum_aabb_exact`], in the OBB's coordinates (the plane
/// coefficients `n·aᵢ` and `d + n·c` are formed exactly; the axes need not be orthonormal, and
/// linearly dependent axes are fine). Exact decision, touching included. Negative half-lengths
/// count as their absolute values; any NaN or infinity gives Intersecting.
pub fn frustum_obb_exact(f: &Frustum, b: &Obb) -> Classification {
    classify_box_exact(
        f,
        BoxIn::Obb {
            c: super::super::to_f64x3(b.center),
            a: b.axes.map(super::super::to_f64x3),
            h: super::super::to_f64x3(b.half.abs()),
        },
    )
}

// ---- spheres: exact nearest point by active sets --------------------------------------------

struct Sph<T> {
    n: [N3<T>; 6],
    d: [T; 6],
    c: N3<T>,
    r2: T,
    /// `F_k = n_k·c + d_k`.
    f: [T; 6],
    /// `G_k = |n_k|²`.
    g: [T; 6],
}

impl<T: Num> Sph<T> {
    fn new(pl: &Planes64, c: [f64; 3], r: f64) -> Self {
        let n: [N3<T>; 6] = core::array::from_fn(|k| n3(pl.n[k]));
        let d: [T; 6] = core::array::from_fn(|k| T::of(pl.d[k]));
        let c: N3<T> = n3(c);
        let f = core::array::from_fn(|k| ndot(&n[k], &c).add(&d[k]));
        let g = core::array::from_fn(|k| ndot(&n[k], &n[k]));
        let r = T::of(r);
        Sph {
            r2: r.mul(&r),
            n,
            d,
            c,
            f,
            g,
        }
    }

    /// `F_k² − r²G_k`: positive when the centre is farther than `r` from plane `k`.
    fn far(&self, k: usize) -> T {
        self.f[k].mul(&self.f[k]).sub(&self.r2.mul(&self.g[k]))
    }

    /// Is the point of the flat of planes `s` nearest the centre inside the frustum and within
    /// `r` of the centre? (`Some(false)` also when the normals of `s` are dependent.)
    /// Only the planes `t` count (the others contain the whole ball and are redundant).
    fn active_set(&self, s: &[usize], t: &[usize]) -> Option<bool> {
        let others = |s: &[usize]| {
            t.iter()
                .copied()
                .filter(|j| !s.contains(j))
                .collect::<Vec<_>>()
        };
        match *s {
            [] => all_of(t.iter().map(|&k| le0(&self.f[k]))),
            [k] => {
                let g = &self.g[k];
                if g.sign()? == 0 {
                    return Some(false);
                }
                let fk = &self.f[k];
                let dist = le0(&fk.mul(fk).sub(&self.r2.mul(g)));
                all_of(
                    others(s)
                        .into_iter()
                        .map(|j| le0(&self.f[j].mul(g).sub(&ndot(&self.n[j], &self.n[k]).mul(fk))))
                        .chain([dist]),
                )
            }
            [k, l] => {
                let m = ncross(&self.n[k], &self.n[l]);
                let dd = ndot(&m, &m);
                if dd.sign()? == 0 {
                    return Some(false);
                }
                let (a, b, c) = (&self.g[k], ndot(&self.n[k], &self.n[l]), &self.g[l]);
                let (fk, fl) = (&self.f[k], &self.f[l]);
                let nk = c.mul(fk).sub(&b.mul(fl));
                let nl = a.mul(fl).sub(&b.mul(fk));
                let dist = le0(&fk.mul(&nk).add(&fl.mul(&nl)).sub(&self.r2.mul(&dd)));
                all_of(
                    others(s)
                        .into_iter()
                        .map(|j| {
                            le0(&dd
                                .mul(&self.f[j])
                                .sub(&nk.mul(&ndot(&self.n[j], &self.n[k])))
                                .sub(&nl.mul(&ndot(&self.n[j], &self.n[l]))))
                        })
                        .chain([dist]),
                )
            }
            [k, l, m] => {
                let (nk, nl, nm) = (&self.n[k], &self.n[l], &self.n[m]);
                let clm = ncross(nl, nm);
                let cmk = ncross(nm, nk);
                let ckl = ncross(nk, nl);
                let det = ndot(nk, &clm);
                let sd = det.sign()?;
                if sd == 0 {
                    return Some(false);
                }
                // W = det · vertex.
                let w = nscale(
                    &nadd(
                        &nadd(&nscale(&clm, &self.d[k]), &nscale(&cmk, &self.d[l])),
                        &nscale(&ckl, &self.d[m]),
                    ),
                    &T::of(-1.0),
                );
                let off = nsub(&nscale(&self.c, &det), &w);
                let dist = le0(&ndot(&off, &off).sub(&self.r2.mul(&det.mul(&det))));
                all_of(
                    others(s)
                        .into_iter()
                        .map(|j| {
                            let x = ndot(&self.n[j], &w).add(&self.d[j].mul(&det));
                            le0(&if sd > 0 { x } else { x.neg() })
                        })
                        .chain([dist]),
                )
            }
            _ => Some(false),
        }
    }
}

/// The subsets of at most three of the planes `t`, as (indices, length).
fn active_sets(t: &[usize]) -> Vec<([usize; 3], usize)> {
    let n = t.len();
    let mut out = vec![([0, 0, 0], 0)];
    for a in 0..n {
        out.push(([t[a], 0, 0], 1));
        for b in a + 1..n {
            out.push(([t[a], t[b], 0], 2));
            for c in b + 1..n {
                out.push(([t[a], t[b], t[c]], 3));
            }
        }
    }
    out
}

/// Exact frustum/sphere classification against the six half-spaces as given.
///
/// Outside when the closed ball and the closed frustum are disjoint (the squared distance from
/// the centre to the frustum exceeds `r²`), Inside when the ball is strictly inside every plane
/// (`n·c + d < 0` and `(n·c + d)² > r²|n|²`; touching is Intersecting), else Intersecting.
/// Exact decision, touching included (RTR4 §22.14's plane/sphere test plus the edge and
/// corner regions it misses).
///
/// Method: the point of the frustum nearest the centre is the projection of the centre onto
/// the flat of its active planes (none, one, two or three with independent normals), so the
/// ball meets the frustum exactly when one of those 42 projections lies in the frustum and
/// within `r` of the centre. Planes that certainly contain the whole ball are dropped first (the
/// answer does not depend on them). Each test is a polynomial sign (degree ≤ 8), evaluated in
/// `f64` with a running error bound, and in rationals only when that cannot decide; the
/// single-plane test and the centre-inside test run first. An empty frustum (contradictory planes, public
/// fields) makes everything Outside. A negative radius counts as its absolute value; any NaN
/// or infinity gives Intersecting.
pub fn frustum_sphere_exact(f: &Frustum, s: &Sphere) -> Classification {
    let Some(pl) = planes64(f) else {
        return Classification::Intersecting;
    };
    let c = super::super::to_f64x3(s.center);
    let r = (s.radius as f64).abs();
    if !(finite3(c) && r.is_finite()) {
        return Classification::Intersecting;
    }
    let sp = Sph::<Fe>::new(&pl, c, r);
    let mut spq: Option<Sph<Rational>> = None;
    // Outside by one plane.
    if (0..6).any(|k| sp.f[k].sign() == Some(1) && sp.far(k).sign() == Some(1)) {
        return Classification::Outside;
    }
    // Inside, exactly.
    let mut inside = true;
    let mut unsure = Vec::new();
    for k in 0..6 {
        let (a, b) = (sp.f[k].sign(), sp.far(k).sign());
        if matches!(a, Some(x) if x >= 0) || matches!(b, Some(x) if x <= 0) {
            inside = false;
            break;
        }
        if a.is_none() || b.is_none() {
            unsure.push(k);
        }
    }
    if inside && !unsure.is_empty() {
        let q = spq.get_or_insert_with(|| Sph::new(&pl, c, r));
        inside = unsure
            .iter()
            .all(|&k| q.f[k].sign() == Some(-1) && q.far(k).sign() == Some(1));
    }
    if inside {
        return Classification::Inside;
    }
    // Planes that certainly contain the whole ball are redundant for the overlap question.
    let t: Vec<usize> = (0..6)
        .filter(|&k| !(sp.f[k].sign() == Some(-1) && sp.far(k).sign() == Some(1)))
        .collect();
    // Overlap: some active set's projection is a witness.
    let mut unsure = Vec::new();
    for (s, len) in active_sets(&t) {
        match sp.active_set(&s[..len], &t) {
            Some(true) => return Classification::Intersecting,
            Some(false) => {}
            None => unsure.push((s, len)),
        }
    }
    if !unsure.is_empty() {
        let q = spq.get_or_insert_with(|| Sph::new(&pl, c, r));
        if unsure
            .into_iter()
            .any(|(s, len)| q.active_set(&s[..len], &t) == Some(true))
        {
            return Classification::Intersecting;
        }
    }
    Classification::Outside
}
