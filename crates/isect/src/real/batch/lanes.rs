//! Structure-of-arrays lanes: `W` shapes stored coordinate by coordinate, so that one SIMD
//! register holds the same coordinate of `W` shapes (RTR4 §22.5, "SIMD": test one query
//! against many shapes at once).
//!
//! # Padding
//! A lane that holds no shape is a *padding lane*: every field is NaN. Every batch kernel
//! answers "miss" (bit 0) on a lane that has a NaN in any field it reads, so a padding lane
//! never hits, whatever the query (an infinite box, an infinite sphere, a ray from inside).
//! [`AabbLanes::from_slice`] and its siblings pad the last group this way.

use super::super::geom::{Aabb, Sphere, Triangle};
use super::super::{Real, Vec3};
use core::array::from_fn;

/// Fails to compile for a lane count that does not fit the `u32` hit mask.
pub(super) struct WidthCheck<const W: usize>;
impl<const W: usize> WidthCheck<W> {
    pub(super) const OK: () = assert!(W >= 1 && W <= 32, "lane count W must be in 1..=32");
}

#[inline(always)]
fn put3<const W: usize>(dst: &mut [[Real; W]; 3], lane: usize, v: Vec3) {
    dst[0][lane] = v.x;
    dst[1][lane] = v.y;
    dst[2][lane] = v.z;
}

/// Lane `l` of an axis-major triple.
#[inline(always)]
pub(super) fn lane3<const W: usize>(v: &[[Real; W]; 3], l: usize) -> [Real; 3] {
    [v[0][l], v[1][l], v[2][l]]
}

#[inline(always)]
fn get3<const W: usize>(src: &[[Real; W]; 3], lane: usize) -> Vec3 {
    Vec3::new(src[0][lane], src[1][lane], src[2][lane])
}

/// Groups `items` by `W` into lanes, padding the last group with padding lanes.
fn group<T, L: Copy, const W: usize>(
    items: &[T],
    padding: L,
    mut put: impl FnMut(&mut L, usize, &T),
) -> Vec<L> {
    let mut out = Vec::with_capacity(items.len().div_ceil(W));
    for chunk in items.chunks(W) {
        let mut lanes = padding;
        for (lane, item) in chunk.iter().enumerate() {
            put(&mut lanes, lane, item);
        }
        out.push(lanes);
    }
    out
}

/// `W` axis-aligned boxes in structure-of-arrays form: `min[axis][lane]`, `max[axis][lane]`
/// (RTR4 §22.2 box, laid out for §22.5's SIMD advice).
///
/// Degenerate lanes: a flat box (`min = max` on an axis) is an ordinary closed box; a lane
/// with a NaN field never hits (that is how padding lanes are made, see
/// [`AabbLanes::PADDING`]). Exactness and bounds are the kernels' (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AabbLanes<const W: usize> {
    /// Smallest coordinates, axis-major: `min[axis][lane]`.
    pub min: [[Real; W]; 3],
    /// Largest coordinates, axis-major: `max[axis][lane]`.
    pub max: [[Real; W]; 3],
}

impl<const W: usize> AabbLanes<W> {
    /// All lanes padding: every field NaN, so no kernel reports a hit on any lane.
    pub const PADDING: Self = Self {
        min: [[Real::NAN; W]; 3],
        max: [[Real::NAN; W]; 3],
    };

    /// The lanes of exactly `W` boxes, lane `l` = `boxes[l]`.
    #[inline]
    pub fn gather(boxes: &[Aabb; W]) -> Self {
        Self {
            min: [
                from_fn(|l| boxes[l].min.x),
                from_fn(|l| boxes[l].min.y),
                from_fn(|l| boxes[l].min.z),
            ],
            max: [
                from_fn(|l| boxes[l].max.x),
                from_fn(|l| boxes[l].max.y),
                from_fn(|l| boxes[l].max.z),
            ],
        }
    }

    /// The lanes of the first `min(boxes.len(), W)` boxes; the other lanes are padding.
    #[inline]
    pub fn gather_padded(boxes: &[Aabb]) -> Self {
        let mut out = Self::PADDING;
        for (lane, b) in boxes.iter().take(W).enumerate() {
            out.set(lane, b);
        }
        out
    }

    /// Groups a slice by `W`: box `k` lands in group `k / W`, lane `k % W`. The last group's
    /// unused lanes are padding (NaN in every field, never hit). An empty slice gives an
    /// empty vector.
    pub fn from_slice(boxes: &[Aabb]) -> Vec<Self> {
        group::<_, _, W>(boxes, Self::PADDING, |l, lane, b| l.set(lane, b))
    }

    /// Writes box `b` into `lane`; does nothing when `lane >= W`.
    #[inline]
    pub fn set(&mut self, lane: usize, b: &Aabb) {
        if lane < W {
            put3(&mut self.min, lane, b.min);
            put3(&mut self.max, lane, b.max);
        }
    }

    /// The box in `lane` (`None` when `lane >= W`; a padding lane reads back as NaN corners).
    #[inline]
    pub fn get(&self, lane: usize) -> Option<Aabb> {
        (lane < W).then(|| Aabb {
            min: get3(&self.min, lane),
            max: get3(&self.max, lane),
        })
    }
}

/// `W` spheres in structure-of-arrays form: `center[axis][lane]`, `radius[lane]` (RTR4
/// §22.2 sphere).
///
/// Degenerate lanes: radius zero is a point (closed, so it still overlaps what it touches);
/// a NaN field never hits (padding, see [`SphereLanes::PADDING`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SphereLanes<const W: usize> {
    /// Centres, axis-major: `center[axis][lane]`.
    pub center: [[Real; W]; 3],
    /// Radii.
    pub radius: [Real; W],
}

impl<const W: usize> SphereLanes<W> {
    /// All lanes padding: every field NaN, so no kernel reports a hit on any lane.
    pub const PADDING: Self = Self {
        center: [[Real::NAN; W]; 3],
        radius: [Real::NAN; W],
    };

    /// The lanes of exactly `W` spheres, lane `l` = `spheres[l]`.
    #[inline]
    pub fn gather(spheres: &[Sphere; W]) -> Self {
        Self {
            center: [
                from_fn(|l| spheres[l].center.x),
                from_fn(|l| spheres[l].center.y),
                from_fn(|l| spheres[l].center.z),
            ],
            radius: from_fn(|l| spheres[l].radius),
        }
    }

    /// The lanes of the first `min(spheres.len(), W)` spheres; the other lanes are padding.
    #[inline]
    pub fn gather_padded(spheres: &[Sphere]) -> Self {
        let mut out = Self::PADDING;
        for (lane, s) in spheres.iter().take(W).enumerate() {
            out.set(lane, s);
        }
        out
    }

    /// Groups a slice by `W` (sphere `k` in group `k / W`, lane `k % W`); the last group's
    /// unused lanes are padding (NaN, never hit).
    pub fn from_slice(spheres: &[Sphere]) -> Vec<Self> {
        group::<_, _, W>(spheres, Self::PADDING, |l, lane, s| l.set(lane, s))
    }

    /// Writes sphere `s` into `lane`; does nothing when `lane >= W`.
    #[inline]
    pub fn set(&mut self, lane: usize, s: &Sphere) {
        if lane < W {
            put3(&mut self.center, lane, s.center);
            self.radius[lane] = s.radius;
        }
    }

    /// The sphere in `lane` (`None` when `lane >= W`).
    #[inline]
    pub fn get(&self, lane: usize) -> Option<Sphere> {
        (lane < W).then(|| Sphere {
            center: get3(&self.center, lane),
            radius: self.radius[lane],
        })
    }
}

/// `W` triangles in structure-of-arrays form: `v0[axis][lane]` and so on (RTR4 §22.8).
///
/// Degenerate lanes: a zero-area triangle never hits (Möller–Trumbore's determinant is
/// zero); a NaN field never hits (padding, see [`TriangleLanes::PADDING`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TriangleLanes<const W: usize> {
    /// First vertices, axis-major.
    pub v0: [[Real; W]; 3],
    /// Second vertices, axis-major.
    pub v1: [[Real; W]; 3],
    /// Third vertices, axis-major.
    pub v2: [[Real; W]; 3],
}

impl<const W: usize> TriangleLanes<W> {
    /// All lanes padding: every field NaN, so no kernel reports a hit on any lane.
    pub const PADDING: Self = Self {
        v0: [[Real::NAN; W]; 3],
        v1: [[Real::NAN; W]; 3],
        v2: [[Real::NAN; W]; 3],
    };

    /// The lanes of exactly `W` triangles, lane `l` = `tris[l]`.
    #[inline]
    pub fn gather(tris: &[Triangle; W]) -> Self {
        let g = |f: fn(&Triangle) -> Real| -> [Real; W] { from_fn(|l| f(&tris[l])) };
        Self {
            v0: [g(|t| t.v0.x), g(|t| t.v0.y), g(|t| t.v0.z)],
            v1: [g(|t| t.v1.x), g(|t| t.v1.y), g(|t| t.v1.z)],
            v2: [g(|t| t.v2.x), g(|t| t.v2.y), g(|t| t.v2.z)],
        }
    }

    /// The lanes of the first `min(tris.len(), W)` triangles; the other lanes are padding.
    #[inline]
    pub fn gather_padded(tris: &[Triangle]) -> Self {
        let mut out = Self::PADDING;
        for (lane, t) in tris.iter().take(W).enumerate() {
            out.set(lane, t);
        }
        out
    }

    /// Groups a slice by `W` (triangle `k` in group `k / W`, lane `k % W`); the last group's
    /// unused lanes are padding (NaN, never hit).
    pub fn from_slice(tris: &[Triangle]) -> Vec<Self> {
        group::<_, _, W>(tris, Self::PADDING, |l, lane, t| l.set(lane, t))
    }

    /// Writes triangle `t` into `lane`; does nothing when `lane >= W`.
    #[inline]
    pub fn set(&mut self, lane: usize, t: &Triangle) {
        if lane < W {
            put3(&mut self.v0, lane, t.v0);
            put3(&mut self.v1, lane, t.v1);
            put3(&mut self.v2, lane, t.v2);
        }
    }

    /// The triangle in `lane` (`None` when `lane >= W`).
    #[inline]
    pub fn get(&self, lane: usize) -> Option<Triangle> {
        (lane < W).then(|| Triangle {
            v0: get3(&self.v0, lane),
            v1: get3(&self.v1, lane),
            v2: get3(&self.v2, lane),
        })
    }
}

/// Per-lane results of a ray/triangle batch: `t` and the barycentrics `(u, v)` of `v1` and
/// `v2` (RTR4 Eq. 22.15), one entry per lane.
///
/// Lanes the returned mask marks as missed hold `t = +∞`, `u = v = 0`, so the nearest hit of
/// a group is the minimum of `t` without looking at the mask.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TriangleHitLanes<const W: usize> {
    /// Ray parameter per lane (`+∞` on a miss).
    pub t: [Real; W],
    /// Barycentric weight of `v1` per lane (0 on a miss).
    pub u: [Real; W],
    /// Barycentric weight of `v2` per lane (0 on a miss).
    pub v: [Real; W],
}

impl<const W: usize> TriangleHitLanes<W> {
    /// Every lane a miss: `t = +∞`, `u = v = 0`.
    pub const MISS: Self = Self {
        t: [Real::INFINITY; W],
        u: [0.0; W],
        v: [0.0; W],
    };
}

impl<const W: usize> Default for TriangleHitLanes<W> {
    fn default() -> Self {
        Self::MISS
    }
}
