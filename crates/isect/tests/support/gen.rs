//! Input generators for the property tests: random coordinates, and coordinates snapped to a
//! coarse grid so that touching, coplanar, collinear and edge-on cases are frequent.
//!
//! Values are generated as `f64` that are exactly representable in `f32` (so one generated
//! case serves both twins, and the f32 and f64 answers can be compared).

use proptest::prelude::*;

/// A coordinate on the grid `k / 4`, `k ∈ [−16, 16]`: exactly representable, and its sums and
/// products stay exact in `f32`, so float code meets the exact answer on touching cases.
pub fn grid() -> impl Strategy<Value = f64> {
    (-16i32..=16).prop_map(|k| k as f64 / 4.0)
}

/// A coarser grid `k / 2`, `k ∈ [−4, 4]`: touching and coincidence are very common.
pub fn coarse() -> impl Strategy<Value = f64> {
    (-4i32..=4).prop_map(|k| k as f64 / 2.0)
}

/// A random coordinate in `[−4, 4]`, rounded to `f32`.
pub fn random() -> impl Strategy<Value = f64> {
    (-4.0f64..4.0).prop_map(|x| x as f32 as f64)
}

/// A coordinate from any of the three, so one test sees every regime.
pub fn coord() -> impl Strategy<Value = f64> {
    prop_oneof![grid(), coarse(), random()]
}

/// A triple from one regime (mixing regimes within a vector would make touching rare).
pub fn vec3() -> impl Strategy<Value = [f64; 3]> {
    prop_oneof![
        [grid(), grid(), grid()],
        [coarse(), coarse(), coarse()],
        [random(), random(), random()],
    ]
}

/// A triple on the grid.
pub fn vec3_grid() -> impl Strategy<Value = [f64; 3]> {
    [grid(), grid(), grid()]
}

/// A triple on the coarse grid.
pub fn vec3_coarse() -> impl Strategy<Value = [f64; 3]> {
    [coarse(), coarse(), coarse()]
}

/// A random triple.
pub fn vec3_random() -> impl Strategy<Value = [f64; 3]> {
    [random(), random(), random()]
}

/// A non-negative extent or radius from any regime.
pub fn extent() -> impl Strategy<Value = f64> {
    prop_oneof![
        (0i32..=8).prop_map(|k| k as f64 / 4.0),
        (0.0f64..3.0).prop_map(|x| x as f32 as f64),
    ]
}

/// A direction (never exactly zero), on the coarse grid or random.
pub fn direction() -> impl Strategy<Value = [f64; 3]> {
    prop_oneof![vec3_coarse(), vec3_random(), vec3_grid()]
        .prop_filter("non-zero", |d| d.iter().any(|&x| x != 0.0))
}

// Shared by the bounding-volume and plane/box tests.

/// A box `(lo, hi)` from two points of one regime.
pub fn aabb_from<S: Strategy<Value = [f64; 3]>>(
    points: impl Fn() -> S,
) -> impl Strategy<Value = ([f64; 3], [f64; 3])> {
    (points(), points()).prop_map(|(a, b)| {
        let lo = [a[0].min(b[0]), a[1].min(b[1]), a[2].min(b[2])];
        let hi = [a[0].max(b[0]), a[1].max(b[1]), a[2].max(b[2])];
        (lo, hi)
    })
}

/// A box `(lo, hi)` from any regime.
pub fn aabb_any() -> impl Strategy<Value = ([f64; 3], [f64; 3])> {
    prop_oneof![
        aabb_from(vec3_grid),
        aabb_from(vec3_coarse),
        aabb_from(vec3_random),
    ]
}

/// A box `(lo, hi)` on the grids.
pub fn aabb_grid() -> impl Strategy<Value = ([f64; 3], [f64; 3])> {
    prop_oneof![aabb_from(vec3_grid), aabb_from(vec3_coarse)]
}

/// A coordinate of widely varying magnitude `m·2^e` (exact in `f32`), for the exact methods'
/// fallbacks.
pub fn hard() -> impl Strategy<Value = f64> {
    ((-1.0f64..1.0), -40i32..40).prop_map(|(m, e)| (m as f32 as f64) * 2f64.powi(e))
}

/// A triple of [`hard`] coordinates.
pub fn vec3_hard() -> impl Strategy<Value = [f64; 3]> {
    [hard(), hard(), hard()]
}

/// A signed permutation matrix (columns = axes), `k ∈ 0..48`; exactly orthonormal.
pub fn signed_permutation(k: usize) -> [[f64; 3]; 3] {
    const PERMS: [[usize; 3]; 6] = [
        [0, 1, 2],
        [0, 2, 1],
        [1, 0, 2],
        [1, 2, 0],
        [2, 0, 1],
        [2, 1, 0],
    ];
    let p = PERMS[k % 6];
    let s = k / 6;
    let mut axes = [[0.0; 3]; 3];
    for i in 0..3 {
        axes[i][p[i]] = if s & (1 << i) != 0 { -1.0 } else { 1.0 };
    }
    axes
}

/// A quaternion `(w, x, y, z)` (normalized when used).
pub fn quaternion() -> impl Strategy<Value = [f64; 4]> {
    [-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0]
        .prop_filter("non-zero", |q| q.iter().map(|x| x * x).sum::<f64>() > 1e-3)
}

/// A deterministic index stream (xorshift64) for the sweeps over fixed sets of special values:
/// the same seed gives the same cases on every run and machine.
pub struct Pick(pub u64);

impl Pick {
    /// An index in `0..n` (`n > 0`).
    pub fn index(&mut self, n: usize) -> usize {
        let s = &mut self.0;
        *s ^= *s << 13;
        *s ^= *s >> 7;
        *s ^= *s << 17;
        (*s % n as u64) as usize
    }
}
