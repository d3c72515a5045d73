//! Decoders: rows of NumPy arrays → the library's geometric values, with the validation of
//! the library's constructors (`Ray::with_interval`, `Sphere::new`, `Aabb::new`, `Obb::new`,
//! `Kdop::new`, `Plane::new` less the normalization, `Frustum::from_view_projection_rect`)
//! fused into the read: `get` computes a branch-free validity flag, and `diagnose` explains an
//! invalid row by the Python argument's name and the row's index.
//!
//! Values are passed to the library exactly as given (no normalization, no reordering), so a
//! query's exactness statement applies to the numbers the caller wrote.

use super::m::geom::{
    Aabb, DepthRange, Frustum, Kdop, Obb, Plane, Ray, Sphere, Triangle, UNIT_TOLERANCE,
};
use super::m::{Mat4, Vec3};
use super::T;
use crate::arrays::{rowwise, Decode, Input, Rows};
use pyo3::PyResult;

/// A row of three values as a vector.
#[inline(always)]
pub fn v3(a: [T; 3]) -> Vec3 {
    Vec3::new(a[0], a[1], a[2])
}

/// All three values finite (branch-free).
#[inline(always)]
fn fin3(a: &[T; 3]) -> bool {
    a[0].is_finite() & a[1].is_finite() & a[2].is_finite()
}

/// All values finite (branch-free).
#[inline(always)]
fn fin<const W: usize>(a: &[T; W]) -> bool {
    a.iter().fold(true, |ok, x| ok & x.is_finite())
}

/// `what: row i …` (the stored row: 0 for a broadcast argument).
fn at(name: &str, r: &Rows<'_, T>, i: usize) -> String {
    format!("{name}: row {}", r.source(i))
}

fn not_finite<const W: usize>(name: &str, r: &Rows<'_, T>, i: usize, a: &[T; W]) -> String {
    format!(
        "{} is not finite ({a:?}); NaN and infinity are not accepted",
        at(name, r, i)
    )
}

// ---------------------------------------------------------------------------------------------

/// Finite points (or vectors) of shape `(N, 3)`; with [`Points::non_negative`], every
/// component also `≥ 0` (half-extents).
pub struct Points<'a> {
    pub(crate) r: Rows<'a, T>,
    name: &'static str,
    non_negative: bool,
}

impl<'a> Points<'a> {
    /// The rows of `x` as points.
    pub fn new(x: &'a Input<'_, T>) -> PyResult<Self> {
        Ok(Self {
            r: x.rows(&[3])?,
            name: x.name(),
            non_negative: false,
        })
    }

    /// The rows of `x` as half-extents (finite, `≥ 0`).
    pub fn non_negative(x: &'a Input<'_, T>) -> PyResult<Self> {
        Ok(Self {
            r: x.rows(&[3])?,
            name: x.name(),
            non_negative: true,
        })
    }

    #[inline(always)]
    fn valid(&self, a: &[T; 3]) -> bool {
        fin3(a) & (!self.non_negative | ((a[0] >= 0.0) & (a[1] >= 0.0) & (a[2] >= 0.0)))
    }
}

impl Decode for Points<'_> {
    type Out = Vec3;
    fn lens(&self, out: &mut Vec<(&'static str, usize)>) {
        out.push((self.name, self.r.n));
    }
    #[inline(always)]
    fn get(&self, i: usize) -> (Vec3, bool) {
        let a = self.r.arr::<3>(i);
        (v3(a), self.valid(&a))
    }
    fn diagnose(&self, i: usize) -> Option<String> {
        let a = self.r.arr::<3>(i);
        if self.valid(&a) {
            None
        } else if !fin3(&a) {
            Some(not_finite(self.name, &self.r, i, &a))
        } else {
            Some(format!(
                "{} is negative ({a:?}); half-extents must be >= 0",
                at(self.name, &self.r, i)
            ))
        }
    }
}

/// Finite 2D points of shape `(N, 2)`.
pub struct Points2<'a> {
    r: Rows<'a, T>,
    name: &'static str,
}

impl<'a> Points2<'a> {
    /// The rows of `x` as 2D points.
    pub fn new(x: &'a Input<'_, T>) -> PyResult<Self> {
        Ok(Self {
            r: x.rows(&[2])?,
            name: x.name(),
        })
    }
}

impl Decode for Points2<'_> {
    type Out = [T; 2];
    fn lens(&self, out: &mut Vec<(&'static str, usize)>) {
        out.push((self.name, self.r.n));
    }
    #[inline(always)]
    fn get(&self, i: usize) -> ([T; 2], bool) {
        let a = self.r.arr::<2>(i);
        (a, fin(&a))
    }
    fn diagnose(&self, i: usize) -> Option<String> {
        let a = self.r.arr::<2>(i);
        (!fin(&a)).then(|| not_finite(self.name, &self.r, i, &a))
    }
}

/// What a scalar argument must satisfy.
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum Rule {
    /// Finite.
    Finite,
    /// Finite and `≥ 0` (radii, half-extents).
    NonNegative,
    /// Not NaN (ray interval ends may be infinite).
    NotNan,
}

/// One value per row, shape `(N,)` or a scalar.
pub struct Scalars<'a> {
    pub(crate) r: Rows<'a, T>,
    name: &'static str,
    rule: Rule,
}

impl<'a> Scalars<'a> {
    /// The values of `x` under `rule`.
    pub fn new(x: &'a Input<'_, T>, rule: Rule) -> PyResult<Self> {
        Ok(Self {
            r: x.rows(&[])?,
            name: x.name(),
            rule,
        })
    }

    #[inline(always)]
    fn valid(&self, x: T) -> bool {
        match self.rule {
            Rule::Finite => x.is_finite(),
            Rule::NonNegative => x.is_finite() & (x >= 0.0),
            Rule::NotNan => !x.is_nan(),
        }
    }
}

impl Decode for Scalars<'_> {
    type Out = T;
    fn lens(&self, out: &mut Vec<(&'static str, usize)>) {
        out.push((self.name, self.r.n));
    }
    #[inline(always)]
    fn get(&self, i: usize) -> (T, bool) {
        let x = self.r.at(i);
        (x, self.valid(x))
    }
    fn diagnose(&self, i: usize) -> Option<String> {
        let x = self.r.at(i);
        if self.valid(x) {
            return None;
        }
        let at = at(self.name, &self.r, i);
        Some(match self.rule {
            Rule::NotNan => format!("{at} is NaN"),
            Rule::Finite => format!("{at} is not finite ({x}); NaN and infinity are not accepted"),
            Rule::NonNegative if x.is_finite() => {
                format!("{at} is negative ({x}); it must be >= 0")
            }
            Rule::NonNegative => {
                format!("{at} is not finite ({x}); NaN and infinity are not accepted")
            }
        })
    }
}

// ---------------------------------------------------------------------------------------------

/// Rays: `origins (N, 3)`, `dirs (N, 3)` (finite, non-zero), `t_min`, `t_max` (`(N,)` or
/// scalars, not NaN, `t_min ≤ t_max`): the rules of `Ray::with_interval`.
pub struct Rays<'a> {
    o: Points<'a>,
    d: Rows<'a, T>,
    d_name: &'static str,
    t0: Scalars<'a>,
    t1: Scalars<'a>,
}

impl<'a> Rays<'a> {
    /// The rays of the four arrays.
    pub fn new(
        origins: &'a Input<'_, T>,
        dirs: &'a Input<'_, T>,
        t_min: &'a Input<'_, T>,
        t_max: &'a Input<'_, T>,
    ) -> PyResult<Self> {
        Ok(Self {
            o: Points::new(origins)?,
            d: dirs.rows(&[3])?,
            d_name: dirs.name(),
            t0: Scalars::new(t_min, Rule::NotNan)?,
            t1: Scalars::new(t_max, Rule::NotNan)?,
        })
    }
}

impl Decode for Rays<'_> {
    type Out = Ray;
    fn lens(&self, out: &mut Vec<(&'static str, usize)>) {
        self.o.lens(out);
        out.push((self.d_name, self.d.n));
        self.t0.lens(out);
        self.t1.lens(out);
    }
    #[inline(always)]
    fn get(&self, i: usize) -> (Ray, bool) {
        let (o, ok_o) = self.o.get(i);
        let da = self.d.arr::<3>(i);
        let ok_d = fin3(&da) & ((da[0] != 0.0) | (da[1] != 0.0) | (da[2] != 0.0));
        let (t0, ok0) = self.t0.get(i);
        let (t1, ok1) = self.t1.get(i);
        let ray = Ray::new_unchecked(o, v3(da), t0, t1);
        (ray, ok_o & ok_d & ok0 & ok1 & (t0 <= t1))
    }
    fn diagnose(&self, i: usize) -> Option<String> {
        if let Some(e) = self.o.diagnose(i) {
            return Some(e);
        }
        let da = self.d.arr::<3>(i);
        if !fin3(&da) {
            return Some(not_finite(self.d_name, &self.d, i, &da));
        }
        if da == [0.0; 3] {
            return Some(format!(
                "{} is the zero vector; a ray direction must be non-zero",
                at(self.d_name, &self.d, i)
            ));
        }
        if let Some(e) = self.t0.diagnose(i).or_else(|| self.t1.diagnose(i)) {
            return Some(e);
        }
        let (t0, t1) = (self.t0.get(i).0, self.t1.get(i).0);
        (!(t0 <= t1))
            .then(|| format!("t_min > t_max at row {i} ({t0} > {t1}); the ray interval is empty"))
    }
}

/// Spheres: `centers (N, 3)` finite, `radii (N,)` finite and `≥ 0` (`Sphere::new`).
pub struct Spheres<'a> {
    c: Points<'a>,
    r: Scalars<'a>,
}

impl<'a> Spheres<'a> {
    /// The spheres of the two arrays.
    pub fn new(centers: &'a Input<'_, T>, radii: &'a Input<'_, T>) -> PyResult<Self> {
        Ok(Self {
            c: Points::new(centers)?,
            r: Scalars::new(radii, Rule::NonNegative)?,
        })
    }
}

impl Decode for Spheres<'_> {
    type Out = Sphere;
    fn lens(&self, out: &mut Vec<(&'static str, usize)>) {
        self.c.lens(out);
        self.r.lens(out);
    }
    #[inline(always)]
    fn get(&self, i: usize) -> (Sphere, bool) {
        let (center, a) = self.c.get(i);
        let (radius, b) = self.r.get(i);
        (Sphere { center, radius }, a & b)
    }
    fn diagnose(&self, i: usize) -> Option<String> {
        self.c.diagnose(i).or_else(|| self.r.diagnose(i))
    }
    #[inline(always)]
    fn get_block(&self, base: usize, out: &mut [Sphere]) -> bool {
        let len = out.len();
        match (self.c.r.block(base, len), self.r.r.block(base, len)) {
            (Some(c), Some(r)) if c.len() == 3 * len && r.len() == len => {
                let ok_c = c.iter().fold(true, |ok, x| ok & x.is_finite());
                let ok_r = r
                    .iter()
                    .fold(true, |ok, x| ok & x.is_finite() & (*x >= 0.0));
                for ((o, c), r) in out.iter_mut().zip(c.chunks_exact(3)).zip(r) {
                    *o = Sphere {
                        center: Vec3::new(c[0], c[1], c[2]),
                        radius: *r,
                    };
                }
                ok_c & ok_r
            }
            _ => rowwise(self, base, out),
        }
    }
}

/// Boxes: `mins (N, 3)`, `maxs (N, 3)`, finite, `min ≤ max` on every axis (`Aabb::new`; flat
/// boxes allowed).
pub struct Aabbs<'a> {
    lo: Rows<'a, T>,
    hi: Rows<'a, T>,
    lo_name: &'static str,
    hi_name: &'static str,
}

impl<'a> Aabbs<'a> {
    /// The boxes of the two arrays.
    pub fn new(mins: &'a Input<'_, T>, maxs: &'a Input<'_, T>) -> PyResult<Self> {
        Ok(Self {
            lo: mins.rows(&[3])?,
            hi: maxs.rows(&[3])?,
            lo_name: mins.name(),
            hi_name: maxs.name(),
        })
    }

    /// The raw corner rows (for the batch paths, which build `Aabb`s themselves).
    #[inline(always)]
    pub fn corners(&self, i: usize) -> ([T; 3], [T; 3]) {
        (self.lo.arr::<3>(i), self.hi.arr::<3>(i))
    }
}

/// Validity of a box from its corner rows (branch-free).
#[inline(always)]
pub fn box_ok(lo: &[T; 3], hi: &[T; 3]) -> bool {
    fin3(lo) & fin3(hi) & (lo[0] <= hi[0]) & (lo[1] <= hi[1]) & (lo[2] <= hi[2])
}

impl Decode for Aabbs<'_> {
    type Out = Aabb;
    fn lens(&self, out: &mut Vec<(&'static str, usize)>) {
        out.push((self.lo_name, self.lo.n));
        out.push((self.hi_name, self.hi.n));
    }
    #[inline(always)]
    fn get(&self, i: usize) -> (Aabb, bool) {
        let (lo, hi) = self.corners(i);
        (
            Aabb {
                min: v3(lo),
                max: v3(hi),
            },
            box_ok(&lo, &hi),
        )
    }
    fn diagnose(&self, i: usize) -> Option<String> {
        let (lo, hi) = self.corners(i);
        if !fin3(&lo) {
            return Some(not_finite(self.lo_name, &self.lo, i, &lo));
        }
        if !fin3(&hi) {
            return Some(not_finite(self.hi_name, &self.hi, i, &hi));
        }
        let k = (0..3).find(|&k| !(lo[k] <= hi[k]))?;
        Some(format!(
            "{} > {} at row {i} on axis {k} ({} > {}); a box needs min <= max",
            self.lo_name, self.hi_name, lo[k], hi[k]
        ))
    }
    #[inline(always)]
    fn get_block(&self, base: usize, out: &mut [Aabb]) -> bool {
        let len = out.len();
        match (self.lo.block(base, len), self.hi.block(base, len)) {
            (Some(lo), Some(hi)) if lo.len() == 3 * len && hi.len() == 3 * len => {
                let ok = lo.iter().zip(hi).fold(true, |ok, (a, b)| {
                    ok & a.is_finite() & b.is_finite() & (a <= b)
                });
                for ((o, a), b) in out
                    .iter_mut()
                    .zip(lo.chunks_exact(3))
                    .zip(hi.chunks_exact(3))
                {
                    *o = Aabb {
                        min: Vec3::new(a[0], a[1], a[2]),
                        max: Vec3::new(b[0], b[1], b[2]),
                    };
                }
                ok
            }
            _ => rowwise(self, base, out),
        }
    }
}

/// Oriented boxes: `centers (N, 3)`, `axes (N, 3, 3)` with `axes[i, k]` the `k`-th unit axis
/// (orthonormal within `UNIT_TOLERANCE`, either handedness), `halves (N, 3)` finite and
/// `≥ 0`: the rules of `Obb::new`.
pub struct Obbs<'a> {
    c: Points<'a>,
    ax: Rows<'a, T>,
    ax_name: &'static str,
    h: Rows<'a, T>,
    h_name: &'static str,
}

impl<'a> Obbs<'a> {
    /// The oriented boxes of the three arrays.
    pub fn new(
        centers: &'a Input<'_, T>,
        axes: &'a Input<'_, T>,
        halves: &'a Input<'_, T>,
    ) -> PyResult<Self> {
        Ok(Self {
            c: Points::new(centers)?,
            ax: axes.rows(&[3, 3])?,
            ax_name: axes.name(),
            h: halves.rows(&[3])?,
            h_name: halves.name(),
        })
    }

    fn parts(&self, i: usize) -> (Vec3, [T; 9], [T; 3]) {
        (self.c.get(i).0, self.ax.arr::<9>(i), self.h.arr::<3>(i))
    }
}

fn axes_of(a: &[T; 9]) -> [Vec3; 3] {
    [
        Vec3::new(a[0], a[1], a[2]),
        Vec3::new(a[3], a[4], a[5]),
        Vec3::new(a[6], a[7], a[8]),
    ]
}

impl Decode for Obbs<'_> {
    type Out = Obb;
    fn lens(&self, out: &mut Vec<(&'static str, usize)>) {
        self.c.lens(out);
        out.push((self.ax_name, self.ax.n));
        out.push((self.h_name, self.h.n));
    }
    #[inline(always)]
    fn get(&self, i: usize) -> (Obb, bool) {
        let (center, a, h) = self.parts(i);
        let axes = axes_of(&a);
        let half = v3(h);
        let ok = Obb::new(center, axes, half).is_ok();
        (Obb { center, axes, half }, ok)
    }
    fn diagnose(&self, i: usize) -> Option<String> {
        if let Some(e) = self.c.diagnose(i) {
            return Some(e);
        }
        let (center, a, h) = self.parts(i);
        if !fin(&a) {
            return Some(not_finite(self.ax_name, &self.ax, i, &a));
        }
        if !fin3(&h) {
            return Some(not_finite(self.h_name, &self.h, i, &h));
        }
        if h.iter().any(|&x| x < 0.0) {
            return Some(format!(
                "{} is negative ({h:?}); half-extents must be >= 0",
                at(self.h_name, &self.h, i)
            ));
        }
        Obb::new(center, axes_of(&a), v3(h)).err().map(|_| {
            format!(
                "{} is not orthonormal within {UNIT_TOLERANCE:e} ({a:?}); axes[i, k] is the k-th unit axis",
                at(self.ax_name, &self.ax, i)
            )
        })
    }
}

/// Triangles `(N, 3, 3)`: `tris[i, k]` is vertex `k`; finite (zero-area allowed).
pub struct Tris<'a> {
    r: Rows<'a, T>,
    name: &'static str,
}

impl<'a> Tris<'a> {
    /// The triangles of `x`.
    pub fn new(x: &'a Input<'_, T>) -> PyResult<Self> {
        Ok(Self {
            r: x.rows(&[3, 3])?,
            name: x.name(),
        })
    }
}

impl Decode for Tris<'_> {
    type Out = Triangle;
    fn lens(&self, out: &mut Vec<(&'static str, usize)>) {
        out.push((self.name, self.r.n));
    }
    #[inline(always)]
    fn get(&self, i: usize) -> (Triangle, bool) {
        let a = self.r.arr::<9>(i);
        let [v0, v1, v2] = axes_of(&a);
        (Triangle { v0, v1, v2 }, fin(&a))
    }
    fn diagnose(&self, i: usize) -> Option<String> {
        let a = self.r.arr::<9>(i);
        (!fin(&a)).then(|| not_finite(self.name, &self.r, i, &a))
    }
}

/// Planes `normals (N, 3)` (finite, non-zero, any length) and `d (N,)` finite: the plane
/// `normal · x + d = 0` as given (not normalized).
pub struct Planes<'a> {
    n: Rows<'a, T>,
    n_name: &'static str,
    d: Scalars<'a>,
}

impl<'a> Planes<'a> {
    /// The planes of the two arrays.
    pub fn new(normals: &'a Input<'_, T>, d: &'a Input<'_, T>) -> PyResult<Self> {
        Ok(Self {
            n: normals.rows(&[3])?,
            n_name: normals.name(),
            d: Scalars::new(d, Rule::Finite)?,
        })
    }
}

impl Decode for Planes<'_> {
    type Out = Plane;
    fn lens(&self, out: &mut Vec<(&'static str, usize)>) {
        out.push((self.n_name, self.n.n));
        self.d.lens(out);
    }
    #[inline(always)]
    fn get(&self, i: usize) -> (Plane, bool) {
        let a = self.n.arr::<3>(i);
        let (d, ok_d) = self.d.get(i);
        let ok = fin3(&a) & ((a[0] != 0.0) | (a[1] != 0.0) | (a[2] != 0.0)) & ok_d;
        (Plane { normal: v3(a), d }, ok)
    }
    fn diagnose(&self, i: usize) -> Option<String> {
        let a = self.n.arr::<3>(i);
        if !fin3(&a) {
            return Some(not_finite(self.n_name, &self.n, i, &a));
        }
        if a == [0.0; 3] {
            return Some(format!(
                "{} is the zero vector; a plane normal must be non-zero",
                at(self.n_name, &self.n, i)
            ));
        }
        self.d.diagnose(i)
    }
}

/// k-DOPs with `N` slabs: `mins (M, N)`, `maxs (M, N)`, finite, `min ≤ max` (`Kdop::new`).
pub struct Kdops<'a, const N: usize> {
    lo: Rows<'a, T>,
    hi: Rows<'a, T>,
    lo_name: &'static str,
    hi_name: &'static str,
}

impl<'a, const N: usize> Kdops<'a, N> {
    /// The k-DOPs of the two arrays (their width is `N`, checked here).
    pub fn new(mins: &'a Input<'_, T>, maxs: &'a Input<'_, T>) -> PyResult<Self> {
        Ok(Self {
            lo: mins.rows(&[N])?,
            hi: maxs.rows(&[N])?,
            lo_name: mins.name(),
            hi_name: maxs.name(),
        })
    }
}

impl<const N: usize> Decode for Kdops<'_, N> {
    type Out = Kdop<N>;
    fn lens(&self, out: &mut Vec<(&'static str, usize)>) {
        out.push((self.lo_name, self.lo.n));
        out.push((self.hi_name, self.hi.n));
    }
    #[inline(always)]
    fn get(&self, i: usize) -> (Kdop<N>, bool) {
        let (lo, hi) = (self.lo.arr::<N>(i), self.hi.arr::<N>(i));
        let ok = (0..N).fold(fin(&lo) & fin(&hi), |ok, k| ok & (lo[k] <= hi[k]));
        (Kdop { min: lo, max: hi }, ok)
    }
    fn diagnose(&self, i: usize) -> Option<String> {
        let (lo, hi) = (self.lo.arr::<N>(i), self.hi.arr::<N>(i));
        if !fin(&lo) {
            return Some(not_finite(self.lo_name, &self.lo, i, &lo));
        }
        if !fin(&hi) {
            return Some(not_finite(self.hi_name, &self.hi, i, &hi));
        }
        let k = (0..N).find(|&k| !(lo[k] <= hi[k]))?;
        Some(format!(
            "{} > {} at row {i} on slab {k} ({} > {}); a k-DOP needs min <= max",
            self.lo_name, self.hi_name, lo[k], hi[k]
        ))
    }
}

/// Frusta from view-projection matrices `(N, 4, 4)` (row-major, `M[row, col]`, acting on
/// column vectors `M · (x, y, z, 1)`), optionally through a screen rectangle in NDC:
/// `Frustum::from_view_projection_rect`.
pub struct Frusta<'a> {
    m: Rows<'a, T>,
    name: &'static str,
    depth: DepthRange,
    rect: Option<(Rows<'a, T>, Rows<'a, T>)>,
    rect_names: (&'static str, &'static str),
}

impl<'a> Frusta<'a> {
    /// The frusta of `view_proj` (and the rectangle `ndc_min`/`ndc_max` when given).
    pub fn new(
        view_proj: &'a Input<'_, T>,
        depth: DepthRange,
        rect: Option<(&'a Input<'_, T>, &'a Input<'_, T>)>,
    ) -> PyResult<Self> {
        let (rect, rect_names) = match rect {
            Some((a, b)) => (Some((a.rows(&[2])?, b.rows(&[2])?)), (a.name(), b.name())),
            None => (None, ("ndc_min", "ndc_max")),
        };
        Ok(Self {
            m: view_proj.rows(&[4, 4])?,
            name: view_proj.name(),
            depth,
            rect,
            rect_names,
        })
    }

    fn build(&self, i: usize) -> Result<Frustum, String> {
        let a = self.m.arr::<16>(i);
        if !fin(&a) {
            return Err(not_finite(self.name, &self.m, i, &a));
        }
        // `from_cols_array` reads the row-major data as columns, i.e. builds Mᵀ.
        let m = Mat4::from_cols_array(&a).transpose();
        let (lo, hi) = match &self.rect {
            Some((lo, hi)) => (lo.arr::<2>(i), hi.arr::<2>(i)),
            None => ([-1.0, -1.0], [1.0, 1.0]),
        };
        Frustum::from_view_projection_rect(m, self.depth, lo, hi).map_err(|e| {
            if self.rect.is_some() && !(fin(&lo) && fin(&hi) && lo[0] < hi[0] && lo[1] < hi[1]) {
                format!(
                    "{}/{} at row {i}: {e} ({lo:?}, {hi:?}); the rectangle needs min < max, finite",
                    self.rect_names.0, self.rect_names.1
                )
            } else {
                format!("{}: {e}", at(self.name, &self.m, i))
            }
        })
    }
}

/// A frustum standing in for an invalid row (never returned).
const NO_FRUSTUM: Frustum = Frustum {
    planes: [Plane {
        normal: Vec3::X,
        d: 0.0,
    }; 6],
    corners: [Vec3::ZERO; 8],
};

impl Decode for Frusta<'_> {
    type Out = Frustum;
    fn lens(&self, out: &mut Vec<(&'static str, usize)>) {
        out.push((self.name, self.m.n));
        if let Some((a, b)) = &self.rect {
            out.push((self.rect_names.0, a.n));
            out.push((self.rect_names.1, b.n));
        }
    }
    fn get(&self, i: usize) -> (Frustum, bool) {
        match self.build(i) {
            Ok(f) => (f, true),
            Err(_) => (NO_FRUSTUM, false),
        }
    }
    fn diagnose(&self, i: usize) -> Option<String> {
        self.build(i).err()
    }
}
