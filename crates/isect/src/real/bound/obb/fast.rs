//! The default fast OBB (RTR4 §22.3.4).

use super::*;

/// Directions of the fast OBB's extremal pass: the 13 of the 26-DOP, then 11 more between
/// them (so the sampled directions cover the sphere more evenly).
const FAST_DIRS: [[f32; 3]; 24] = [
    [1.0, 0.0, 0.0],
    [0.0, 1.0, 0.0],
    [0.0, 0.0, 1.0],
    [1.0, 1.0, 1.0],
    [1.0, 1.0, -1.0],
    [1.0, -1.0, 1.0],
    [1.0, -1.0, -1.0],
    [1.0, 1.0, 0.0],
    [1.0, -1.0, 0.0],
    [1.0, 0.0, 1.0],
    [1.0, 0.0, -1.0],
    [0.0, 1.0, 1.0],
    [0.0, 1.0, -1.0],
    [2.0, 1.0, 0.0],
    [0.0, 2.0, 1.0],
    [1.0, 0.0, 2.0],
    [2.0, -1.0, 0.0],
    [0.0, 2.0, -1.0],
    [-1.0, 0.0, 2.0],
    [1.0, 2.0, 2.0],
    [2.0, -2.0, 1.0],
    [2.0, 1.0, -2.0],
    [-1.0, 2.0, -2.0],
    [2.0, 2.0, 1.0],
];

/// Points per block of the structure-of-arrays passes (a multiple of [`LANES`]).
const BLK: usize = 32;
/// Points per inner step of the box pass (so it vectorizes).
const LANES: usize = 8;

/// The points centred on the AABB's centre `o` and scaled by a power of two `s` to at most
/// about 2 in magnitude, rounded to `f32`, as three coordinate arrays padded to a multiple of
/// [`BLK`] with copies of the first point. The copy steers the fit (extremal points, face
/// points) in both twins; exactness never rests on it alone (see [`final_box`]).
struct Centred {
    x: Vec<f32>,
    y: Vec<f32>,
    z: Vec<f32>,
    /// Real points (the rest is padding).
    n: usize,
    /// Per coordinate, a bound on `|p_j − o_j|·s` (exact values) over all points.
    qb: [f64; 3],
    /// The copy is finite and the bounds small enough for the `f32` filter of [`final_box`].
    ok: bool,
}

fn centred(points: &[Vec3], sc: &Scan) -> Centred {
    let (lo64, hi64) = (d3(sc.lo), d3(sc.hi));
    let o = r3((lo64 + hi64) * 0.5);
    let s = pow2_scale(((hi64 - lo64) * 0.5).max_element()) as Real;
    let s = if s.is_finite() && s > 0.0 { s } else { 1.0 };
    let n = points.len();
    let np = n.div_ceil(BLK) * BLK;
    let (mut x, mut y, mut z) = (vec![0.0f32; np], vec![0.0f32; np], vec![0.0f32; np]);
    for (((&p, xi), yi), zi) in points.iter().zip(&mut x).zip(&mut y).zip(&mut z) {
        let q = (p - o) * s;
        *xi = q.x as f32;
        *yi = q.y as f32;
        *zi = q.z as f32;
    }
    let (x0, y0, z0) = (x[0], y[0], z[0]);
    x[n..].fill(x0);
    y[n..].fill(y0);
    z[n..].fill(z0);
    let od = d3(o);
    // |p_j − o_j| ≤ max(|lo_j − o_j|, |hi_j − o_j|); the f64 arithmetic here rounds by far
    // less than the factor added.
    let b = (lo64 - od).abs().max((hi64 - od).abs()) * (s as f64) * (1.0 + 1e-6);
    let qb = [b.x, b.y, b.z];
    let ok = o.is_finite() && b.is_finite() && b.max_element() < 1e30;
    Centred { x, y, z, n, qb, ok }
}

/// For each direction, the indices of a point with the least and the greatest projection,
/// on the centred `f32` copy (the first such point on ties).
///
/// Blocks of `B` points: the main loop keeps, per direction, the running extremes and the
/// block that first reached each (branch-free selects, so it vectorizes whatever the order of
/// the points: a mesh's vertices often come sorted along some axis, which moves an extreme in
/// nearly every block); each recorded block is searched once at the end, recomputing the same
/// `f32` expression, so the value found is the one recorded.
fn extreme_indices<const K: usize>(
    c: &Centred,
    dirs: &[[f32; 3]; K],
) -> ([(usize, usize); K], [f32; K]) {
    const B: usize = 32;
    let dx: [f32; K] = core::array::from_fn(|j| dirs[j][0]);
    let dy: [f32; K] = core::array::from_fn(|j| dirs[j][1]);
    let dz: [f32; K] = core::array::from_fn(|j| dirs[j][2]);
    let n = c.n;
    #[cfg(target_arch = "x86_64")]
    let (lo, hi, lob, hib) = if super::super::simd_ok() {
        // SAFETY: `simd_ok` checked that this CPU runs AVX2.
        unsafe { extreme_scan_avx2::<K, B>(c, &dx, &dy, &dz) }
    } else {
        extreme_scan::<K, B>(c, &dx, &dy, &dz)
    };
    #[cfg(not(target_arch = "x86_64"))]
    let (lo, hi, lob, hib) = extreme_scan::<K, B>(c, &dx, &dy, &dz);
    let find = |j: usize, b: u32, v: f32| {
        first_in_block(b as usize, B, n, |i| {
            dx[j] * c.x[i] + dy[j] * c.y[i] + dz[j] * c.z[i] == v
        })
    };
    let out = core::array::from_fn(|j| (find(j, lob[j], lo[j]), find(j, hib[j], hi[j])));
    (out, core::array::from_fn(|j| hi[j] - lo[j]))
}

/// The main loop of [`extreme_indices`]: per direction, the least and greatest projection and
/// the first block of `B` points reaching each. Inlined into its callers, so the AVX2 copy
/// ([`extreme_scan_avx2`]) runs the same operations (separate products and sums, no fused
/// multiply-add) on wider vectors: the same values, bit for bit.
#[inline(always)]
#[allow(clippy::type_complexity)]
fn extreme_scan<const K: usize, const B: usize>(
    c: &Centred,
    dx: &[f32; K],
    dy: &[f32; K],
    dz: &[f32; K],
) -> ([f32; K], [f32; K], [u32; K], [u32; K]) {
    let n = c.n;
    let mut lo = [f32::INFINITY; K];
    let mut hi = [f32::NEG_INFINITY; K];
    let mut lob = [0u32; K];
    let mut hib = [0u32; K];
    for (bi, ((bx, by), bz)) in c.x[..n]
        .chunks(B)
        .zip(c.y[..n].chunks(B))
        .zip(c.z[..n].chunks(B))
        .enumerate()
    {
        let mut blo = [f32::INFINITY; K];
        let mut bhi = [f32::NEG_INFINITY; K];
        for ((&x, &y), &z) in bx.iter().zip(by).zip(bz) {
            for j in 0..K {
                let s = dx[j] * x + dy[j] * y + dz[j] * z;
                blo[j] = if s < blo[j] { s } else { blo[j] };
                bhi[j] = if s > bhi[j] { s } else { bhi[j] };
            }
        }
        let b = bi as u32;
        for j in 0..K {
            let (nl, nh) = (blo[j] < lo[j], bhi[j] > hi[j]);
            lob[j] = if nl { b } else { lob[j] };
            hib[j] = if nh { b } else { hib[j] };
            lo[j] = if nl { blo[j] } else { lo[j] };
            hi[j] = if nh { bhi[j] } else { hi[j] };
        }
    }
    (lo, hi, lob, hib)
}

/// [`extreme_scan`] compiled for AVX2.
///
/// # Safety
/// The CPU must support AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[allow(clippy::type_complexity)]
unsafe fn extreme_scan_avx2<const K: usize, const B: usize>(
    c: &Centred,
    dx: &[f32; K],
    dy: &[f32; K],
    dz: &[f32; K],
) -> ([f32; K], [f32; K], [u32; K], [u32; K]) {
    extreme_scan::<K, B>(c, dx, dy, dz)
}

/// Points of the copy used for [`pca_frame`]: every point up to this many, else an evenly
/// strided sample by index (so the sample turns with the input, like the whole set).
const PCA_SAMPLE: usize = 1024;

/// The principal axes of the centred copy (the covariance of an index-strided sample of at
/// most [`PCA_SAMPLE`] points, in `f64`, by [`sym_eigen`]), each axis's sign fixed by the
/// sample's third moment along it. The sampled directions of the extremal pass are turned
/// into this frame, so which points are extremal, and hence the seeds, turn with the input
/// instead of depending on how it sits in the world: the quality no longer varies with the
/// orientation (up to the rounding of the copy, and any frame when principal values repeat).
/// The world axes stay among the seeds as well.
fn pca_frame(c: &Centred) -> ([DVec3; 3], [f64; 3]) {
    let n = c.n;
    if n == 0 {
        return ([DVec3::X, DVec3::Y, DVec3::Z], [0.0; 3]);
    }
    let stride = n.div_ceil(PCA_SAMPLE);
    let m = raw_moments(c, stride);
    let k = n.div_ceil(stride) as f64;
    // Raw moments about the copy's origin (the AABB's centre, coordinates at most about 2),
    // so the central ones lose only a few digits to cancellation.
    let mean = DVec3::new(m[0], m[1], m[2]) / k;
    let mu = [mean.x, mean.y, mean.z];
    // Second raw moments, indexed by the pair of coordinates.
    let m2 = |i: usize, j: usize| m[M2[i.min(j)][i.max(j)]];
    let mut cov = [[0.0f64; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            cov[i][j] = m2(i, j) - k * mu[i] * mu[j];
        }
    }
    let mut e = sym_eigen(cov);
    // The sample's variance (times its size) along each axis.
    let var = e.map(|a| {
        let v = [a.x, a.y, a.z];
        let mut q = 0.0;
        for i in 0..3 {
            for j in 0..3 {
                q += v[i] * v[j] * cov[i][j];
            }
        }
        q
    });
    for (a, &q) in e.iter_mut().zip(&var) {
        // The axis's sign by the third central moment along it (a property of the shape, not
        // of its placement), so the frame does not flip with the rounding: for s = p·a and
        // u = mean·a, Σ(s − u)³ = Σs³ − 3u·Σ(s − u)² − k·u³.
        let v = [a.x, a.y, a.z];
        let u = a.dot(mean);
        let mut s3 = 0.0;
        for (t, &(i, j, l)) in M3.iter().enumerate() {
            s3 += MULT3[t] * v[i] * v[j] * v[l] * m[10 + t];
        }
        if s3 - 3.0 * u * q - k * u * u * u < 0.0 {
            *a = -*a;
        }
    }
    (e, var)
}

/// Index into [`raw_moments`] of the second moment of coordinates `i ≤ j`.
const M2: [[usize; 3]; 3] = [[3, 4, 5], [0, 6, 7], [0, 0, 8]];
/// The third moments' coordinate triples (`i ≤ j ≤ l`), in [`raw_moments`]' order from 10 ...
const M3: [(usize, usize, usize); 10] = [
    (0, 0, 0),
    (0, 0, 1),
    (0, 0, 2),
    (0, 1, 1),
    (0, 1, 2),
    (0, 2, 2),
    (1, 1, 1),
    (1, 1, 2),
    (1, 2, 2),
    (2, 2, 2),
];
/// ... and how many orderings of each triple the full third-moment tensor holds.
const MULT3: [f64; 10] = [1.0, 3.0, 3.0, 3.0, 6.0, 3.0, 1.0, 3.0, 3.0, 1.0];

/// Raw moments of every `stride`-th point of the copy, in `f64`, in one pass: the sums of `x`,
/// `y`, `z` (0–2), of the products of two coordinates (3–8: xx, xy, xz, yy, yz, zz; 9 unused)
/// and of three ([`M3`]'s order, 10–19). Four points at a time in separate lanes, so the
/// sums vectorize; each lane sums its points in the same order on every CPU (the AVX2 copy
/// only runs the lanes side by side, with no fused multiply-add), so the frame is the same
/// bit for bit.
fn raw_moments(c: &Centred, stride: usize) -> [f64; 20] {
    #[cfg(target_arch = "x86_64")]
    if super::super::simd_ok() {
        // SAFETY: `simd_ok` checked that this CPU runs AVX2.
        return unsafe { raw_moments_avx2(c, stride) };
    }
    raw_moments_lanes(c, stride)
}

/// [`raw_moments_lanes`] compiled for AVX2.
///
/// # Safety
/// The CPU must support AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn raw_moments_avx2(c: &Centred, stride: usize) -> [f64; 20] {
    raw_moments_lanes(c, stride)
}

/// The body of [`raw_moments`], inlined into both copies.
#[inline(always)]
fn raw_moments_lanes(c: &Centred, stride: usize) -> [f64; 20] {
    const L: usize = 4;
    let mut acc = [[0.0f64; L]; 20];
    let mut i = 0;
    while i < c.n {
        // A missing lane is the point 0, which adds nothing to any moment.
        let mut x = [0.0f64; L];
        let mut y = [0.0f64; L];
        let mut z = [0.0f64; L];
        for l in 0..L {
            let j = i + l * stride;
            if j < c.n {
                x[l] = c.x[j] as f64;
                y[l] = c.y[j] as f64;
                z[l] = c.z[j] as f64;
            }
        }
        for l in 0..L {
            let (x, y, z) = (x[l], y[l], z[l]);
            let (xx, xy, xz, yy, yz, zz) = (x * x, x * y, x * z, y * y, y * z, z * z);
            acc[0][l] += x;
            acc[1][l] += y;
            acc[2][l] += z;
            acc[3][l] += xx;
            acc[4][l] += xy;
            acc[5][l] += xz;
            acc[6][l] += yy;
            acc[7][l] += yz;
            acc[8][l] += zz;
            acc[10][l] += xx * x;
            acc[11][l] += xx * y;
            acc[12][l] += xx * z;
            acc[13][l] += yy * x;
            acc[14][l] += xy * z;
            acc[15][l] += zz * x;
            acc[16][l] += yy * y;
            acc[17][l] += yy * z;
            acc[18][l] += zz * y;
            acc[19][l] += zz * z;
        }
        i += L * stride;
    }
    let mut out = [0.0f64; 20];
    for k in 0..20 {
        out[k] = (acc[k][0] + acc[k][1]) + (acc[k][2] + acc[k][3]);
    }
    out
}

/// The exact box with (re-orthonormalized) `axes` around all `points`, as [`finalize`]
/// gives it, from one `f32` pass over the centred copy and an exact pass over only the
/// points that can be extreme.
///
/// The `f32` pass computes `f = Σ_j q_j·a_j` (`q` the centred copy, `a` the stored axis
/// rounded to `f32`); against the exact `t = Σ_j (p_j − o_j)·s·a_j` its error is at most
/// `e = 8u·Σ_j qb_j|a_j| + 2⁻¹⁴⁰` (`u = 2⁻²⁴`: the rounding of `q`, of `a` and of the three
/// products and two sums, and a few subnormal steps). With `F` the largest `f`, every point
/// whose `f` is below `F − 2e` has `t < F − e ≤ t_y` for the point `y` that gave `F`, so it
/// lies strictly inside along that axis of any box that contains `y`. The points within `2e`
/// of either end along some axis (found per block of [`BLK`], so a block is searched only when
/// its own extremes are that close) go to [`finalize`] (exact for the points it is given, on the
/// same stored axes and the whole input's scan); the box then contains every point. When the
/// copy is unusable, an axis is flat to within `4e`, or more than half the points are that
/// close, the points go to [`finalize`] whole.
fn final_box(
    points: &[Vec3],
    sc: &Scan,
    c: &Centred,
    axes: [DVec3; 3],
    blk: &mut Vec<[f32; 6]>,
    cand: &mut Vec<usize>,
) -> Result<Final, BoundError> {
    if !c.ok {
        return finalize(points, sc, axes);
    }
    let ax = orthonormalize(axes);
    let stored = [r3(ax[0]), r3(ax[1]), r3(ax[2])];
    let a: [[f32; 3]; 3] = core::array::from_fn(|k| {
        let v = d3(stored[k]);
        [v.x as f32, v.y as f32, v.z as f32]
    });
    #[cfg(target_arch = "x86_64")]
    let (glo, ghi) = if super::super::simd_ok() {
        // SAFETY: `simd_ok` checked that this CPU runs AVX2.
        unsafe { box_scan_avx2(c, &a, blk) }
    } else {
        box_scan(c, &a, blk)
    };
    #[cfg(not(target_arch = "x86_64"))]
    let (glo, ghi) = box_scan(c, &a, blk);
    // Thresholds: a point is a candidate when some f is at most tlo or at least thi.
    let mut tlo = [0.0f64; 3];
    let mut thi = [0.0f64; 3];
    for k in 0..3 {
        let e = 8.0
            * (f32::EPSILON as f64 * 0.5)
            * (c.qb[0] * (a[k][0] as f64).abs()
                + c.qb[1] * (a[k][1] as f64).abs()
                + c.qb[2] * (a[k][2] as f64).abs())
            + 2f64.powi(-140);
        tlo[k] = glo[k] as f64 + 2.0 * e;
        thi[k] = ghi[k] as f64 - 2.0 * e;
        // Flat along this axis: every point would be a candidate.
        if tlo[k] >= thi[k] {
            return finalize(points, sc, axes);
        }
    }
    cand.clear();
    let n = c.n;
    let limit = n / 2;
    for (b, e) in blk.iter().enumerate() {
        let near = (0..3).any(|k| (e[k] as f64) <= tlo[k] || (e[3 + k] as f64) >= thi[k]);
        if !near {
            continue;
        }
        for i in b * BLK..((b + 1) * BLK).min(n) {
            let (x, y, z) = (c.x[i], c.y[i], c.z[i]);
            let hit = (0..3).any(|k| {
                let s = (a[k][0] * x + a[k][1] * y + a[k][2] * z) as f64;
                s <= tlo[k] || s >= thi[k]
            });
            if hit {
                cand.push(i);
            }
        }
        if cand.len() > limit {
            return finalize(points, sc, axes);
        }
    }
    if cand.is_empty() {
        return finalize(points, sc, axes);
    }
    let sub: Vec<Vec3> = cand.iter().map(|&i| points[i]).collect();
    let mut f = finalize(&sub, sc, axes)?;
    for k in 0..3 {
        f.lo_idx[k] = cand[f.lo_idx[k]];
        f.hi_idx[k] = cand[f.hi_idx[k]];
    }
    Ok(f)
}

/// The `f32` pass of [`final_box`] over the centred copy: per block of [`BLK`] points, the
/// least and greatest `f` along each axis (pushed to `blk`), and the overall extremes. Inlined
/// into its callers, so the AVX2 copy ([`box_scan_avx2`]) computes the same values.
#[inline(always)]
fn box_scan(c: &Centred, a: &[[f32; 3]; 3], blk: &mut Vec<[f32; 6]>) -> ([f32; 3], [f32; 3]) {
    let np = c.x.len();
    blk.clear();
    let (mut glo, mut ghi) = ([f32::INFINITY; 3], [f32::NEG_INFINITY; 3]);
    for b in 0..np / BLK {
        let mut lo = [[f32::INFINITY; LANES]; 3];
        let mut hi = [[f32::NEG_INFINITY; LANES]; 3];
        for t in (b * BLK..(b + 1) * BLK).step_by(LANES) {
            let xs: &[f32; LANES] = c.x[t..t + LANES].try_into().unwrap_or(&[0.0; LANES]);
            let ys: &[f32; LANES] = c.y[t..t + LANES].try_into().unwrap_or(&[0.0; LANES]);
            let zs: &[f32; LANES] = c.z[t..t + LANES].try_into().unwrap_or(&[0.0; LANES]);
            for k in 0..3 {
                for l in 0..LANES {
                    let s = a[k][0] * xs[l] + a[k][1] * ys[l] + a[k][2] * zs[l];
                    lo[k][l] = if s < lo[k][l] { s } else { lo[k][l] };
                    hi[k][l] = if s > hi[k][l] { s } else { hi[k][l] };
                }
            }
        }
        let mut e = [0.0f32; 6];
        for k in 0..3 {
            e[k] = lo[k].iter().copied().fold(f32::INFINITY, f32::min);
            e[3 + k] = hi[k].iter().copied().fold(f32::NEG_INFINITY, f32::max);
            glo[k] = glo[k].min(e[k]);
            ghi[k] = ghi[k].max(e[3 + k]);
        }
        blk.push(e);
    }
    (glo, ghi)
}

/// [`box_scan`] compiled for AVX2.
///
/// # Safety
/// The CPU must support AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn box_scan_avx2(
    c: &Centred,
    a: &[[f32; 3]; 3],
    blk: &mut Vec<[f32; 6]>,
) -> ([f32; 3], [f32; 3]) {
    box_scan(c, a, blk)
}

/// Sorts a short list of candidates by `key` (total order), keeping the order of equal keys:
/// an unstable sort of `(key, index)` pairs, then one permutation of the large elements (the
/// standard stable sort moves them around in its merges).
fn sort_by_key_stable<T: Copy>(v: &mut Vec<T>, key: impl Fn(&T) -> f64) {
    let mut k: Vec<(f64, u32)> = v
        .iter()
        .enumerate()
        .map(|(i, x)| (key(x), i as u32))
        .collect();
    k.sort_unstable_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    let sorted: Vec<T> = k.iter().map(|&(_, i)| v[i as usize]).collect();
    *v = sorted;
}

/// Work counter for the refinement: each rotation step costs the number of points it
/// projects; the refinement stops taking optional steps once the budget is spent.
struct Budget {
    left: isize,
}

impl Budget {
    fn take(&mut self, m: usize) -> bool {
        if self.left <= 0 {
            return false;
        }
        self.left -= m as isize;
        true
    }
}

/// [`descend_while`] on `pts`, one budget unit per turn.
fn descend_budget(
    pts: &[DVec3],
    axes: [DVec3; 3],
    crit: ObbCriterion,
    sc: &mut Scratch,
    budget: &mut Budget,
    first: usize,
) -> (Score, [DVec3; 3]) {
    descend_while(Shape::Points(pts), axes, crit, sc, first, || budget.take(1))
}

/// Turns in the refinement's budget, whatever the number of points (a turn costs the same
/// on the extremal subset whatever `n`). Measured on the 17 shared meshes under 17
/// orientations (`f64` twin, area over `tight_area`'s): with `clamp(n / 96, 16, 40)` turns
/// as before, mean 1.0070 and worst 1.0358 (suzanne), teapot (3644 points) at 30 ns per
/// point; with 12, mean 1.0081 and worst 1.0606 (suzanne), teapot at 17 ns per point; 8 and
/// 10 gave the same boxes as 12.
const TURNS: usize = 12;
/// Seeds descended from (the best after their first turn).
const DESCENTS: usize = 2;
/// Rounds of "add the points on the box's faces to the subset, refine again".
const ROUNDS: usize = 2;
/// Sampled directions of least width used as seed normals.
const THIN_SEEDS: usize = 6;

/// Inputs with fewer points than this, and at least [`SMALL_MIN`], get [`Effort::SMALL`]: the
/// refinement's cost is fixed per call, so on small inputs it dominates the cost per point.
const SMALL: usize = 4096;
/// Below this many points the full search runs again: with [`Effort::SMALL`] suzanne (507
/// points) came out at 1.063 of the least area instead of 1.02, and every reduced search
/// tried (fewer seeds or turns, no DiTO frames, no rounds) either lost as much there or missed
/// a rotated box's own frame among 48 points by 2.7%.
const SMALL_MIN: usize = 1024;
/// How much refinement [`fast`] affords for an input's size.
#[derive(Clone, Copy)]
struct Effort {
    /// The world axes among the seeds.
    world: bool,
    /// Seeds turned (before the world axes).
    seeds: usize,
    /// Turns in the budget.
    turns: usize,
    /// Turned seeds descended from.
    descents: usize,
    /// Rounds of "add the box's face points, refine again".
    rounds: usize,
}

impl Effort {
    /// The full search: DiTO's frames and the thin directions interleaved, the world axes,
    /// [`TURNS`] turns, [`DESCENTS`] descents, [`ROUNDS`] rounds.
    const FULL: Effort = Effort {
        world: true,
        seeds: TURNS / 2,
        turns: TURNS,
        descents: DESCENTS,
        rounds: ROUNDS,
    };

    /// From [`SMALL_MIN`] to [`SMALL`] points: DiTO's frames and the thin directions
    /// interleaved as in the full search, but only the first three turned and no world
    /// axes, 6 turns, one descent, one round. Measured (`f64` twin, area over
    /// `tight_area`'s): on the shared meshes other than beetle subsampled to about 1500
    /// points, 3 rotations each, mean 1.0102 and worst 1.0461 with the full search, 1.0143
    /// and 1.0512 with this; under 40 rotations beetle 1.0042 -> 1.0072, cow 1.0010 ->
    /// 1.0007, spot 1.0019 -> 1.0037, teapot 1.0128 -> 1.0167; beetle (1148 points) 41 ->
    /// 25 us, spot (2930) 62 -> 42 us.
    const SMALL: Effort = Effort {
        world: false,
        seeds: 3,
        turns: 6,
        descents: 1,
        rounds: 1,
    };
}

/// The effort for `n` points.
fn effort(n: usize) -> Effort {
    if (SMALL_MIN..SMALL).contains(&n) {
        Effort::SMALL
    } else {
        Effort::FULL
    }
}

/// A set thinner along its least principal axis than [`FLAT`] times its extent in the plane
/// is treated as flat.
const FLAT: f64 = 1.0 / 131_072.0;

/// The box of a flat (or nearly flat) set: the least rectangle of all points projected on
/// the plane normal to the least principal axis (rotating calipers on their 2-D hull, exact
/// for that normal), fitted exactly; `None` when the set is not that thin.
///
/// Refining on an extremal subset finds only a local optimum of the in-plane rotation (on a
/// rotated alligator, 1.22× the least area), while for a flat set the exact answer about its
/// normal costs one projection of the points. The sample's variances pick the candidates
/// (least variance at most `FLAT²` times the largest); the projection then measures the
/// thickness of the whole set, and a set thicker than `FLAT` times its projection's
/// diameter goes back to the general search.
fn flat_box(
    points: &[Vec3],
    sc: &Scan,
    c: &Centred,
    frame: [DVec3; 3],
    var: [f64; 3],
    crit: ObbCriterion,
) -> Result<Option<Obb>, BoundError> {
    // The copy must be usable (finite, bounded), as for the f32 box pass.
    if !(c.ok && var[0] > 0.0 && var[2] <= FLAT * FLAT * var[0]) {
        return Ok(None);
    }
    let ax = [frame[2], frame[0], frame[1]];
    let f32v = |v: DVec3| [v.x as f32, v.y as f32, v.z as f32];
    let mut hull = Vec::new();
    // The thickness along the normal, in the copy's scaled units (as the hull's coordinates).
    let h = flat_hull(c, [f32v(ax[1]), f32v(ax[2]), f32v(ax[0])], &mut hull) as f64;
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for q in &hull {
        for k in 0..2 {
            lo[k] = lo[k].min(q[k]);
            hi[k] = hi[k].max(q[k]);
        }
    }
    let wide = (hi[0] - lo[0]).max(hi[1] - lo[1]);
    if !(wide > 0.0 && h <= FLAT * wide) {
        return Ok(None);
    }
    let (_, e) = calipers(&hull, h, crit);
    let axes = [
        ax[0],
        ax[1] * e[0] + ax[2] * e[1],
        ax[2] * e[0] - ax[1] * e[1],
    ];
    // The exact pass over every point (final_box would come to it: the normal is flat).
    or_aabb(points, sc, finalize(points, sc, axes)?, crit).map(Some)
}

/// The fitted box `f`, or the AABB when its score is lower.
fn or_aabb(points: &[Vec3], sc: &Scan, f: Final, crit: ObbCriterion) -> Result<Obb, BoundError> {
    let aabb_len = d3(sc.hi) - d3(sc.lo);
    if less(score_of(aabb_len, crit), score_of(f.len, crit)) {
        aabb_box(points, sc)
    } else {
        Ok(f.obb)
    }
}

/// The 2-D convex hull of the centred copy projected on `a[0]`, `a[1]` (in `out`, by
/// [`hull2`] on the points that survive an octagon filter), and the copy's extent along
/// `a[2]`. The projection and the filter run in `f32` on the copy, lane by lane (the AVX2
/// copy [`flat_hull_avx2`] computes the same values), so the hull is that of the rounded
/// projections: it steers the box's orientation only (the box is fitted exactly afterwards).
/// The same filter as [`project_hull`]'s, on the copy's arrays instead of `f64` points: on
/// woody (694 points) the flat path took 16.0 µs through `project_hull`, 12.9 µs this way.
fn flat_hull(c: &Centred, a: [[f32; 3]; 3], out: &mut Vec<[f64; 2]>) -> f32 {
    #[cfg(target_arch = "x86_64")]
    if super::super::simd_ok() {
        // SAFETY: `simd_ok` checked that this CPU runs AVX2.
        return unsafe { flat_hull_avx2(c, a, out) };
    }
    flat_hull_lanes(c, a, out)
}

/// [`flat_hull_lanes`] compiled for AVX2.
///
/// # Safety
/// The CPU must support AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn flat_hull_avx2(c: &Centred, a: [[f32; 3]; 3], out: &mut Vec<[f64; 2]>) -> f32 {
    flat_hull_lanes(c, a, out)
}

/// The body of [`flat_hull`], inlined into both copies.
#[inline(always)]
fn flat_hull_lanes(c: &Centred, a: [[f32; 3]; 3], out: &mut Vec<[f64; 2]>) -> f32 {
    let n = c.n;
    let proj = |i: usize, k: usize| a[k][0] * c.x[i] + a[k][1] * c.y[i] + a[k][2] * c.z[i];
    // The octagon's keys: u, −u, v, −v, u + v, −u − v, u − v, v − u.
    let keys = |u: f32, v: f32| [u, -u, v, -v, u + v, -u - v, u - v, v - u];
    let mut mx = [[f32::NEG_INFINITY; LANES]; 8];
    // Per key and lane, the first chunk reaching the lane's maximum.
    let mut at = [[0u32; LANES]; 8];
    let (mut wlo, mut whi) = ([f32::INFINITY; LANES], [f32::NEG_INFINITY; LANES]);
    // The copy is padded with copies of its first point to a multiple of BLK (so of LANES):
    // whole chunks, and the padding changes no extreme.
    for (t, ((xs, ys), zs)) in
        c.x.chunks_exact(LANES)
            .zip(c.y.chunks_exact(LANES))
            .zip(c.z.chunks_exact(LANES))
            .enumerate()
    {
        let t = t as u32;
        for l in 0..LANES {
            let (x, y, z) = (xs[l], ys[l], zs[l]);
            let u = a[0][0] * x + a[0][1] * y + a[0][2] * z;
            let v = a[1][0] * x + a[1][1] * y + a[1][2] * z;
            let w = a[2][0] * x + a[2][1] * y + a[2][2] * z;
            let k8 = keys(u, v);
            for k in 0..8 {
                let up = k8[k] > mx[k][l];
                mx[k][l] = if up { k8[k] } else { mx[k][l] };
                at[k][l] = if up { t } else { at[k][l] };
            }
            wlo[l] = if w < wlo[l] { w } else { wlo[l] };
            whi[l] = if w > whi[l] { w } else { whi[l] };
        }
    }
    let red = |v: &[f32; LANES], f: fn(f32, f32) -> f32, z: f32| v.iter().copied().fold(z, f);
    let m: [f32; 8] = core::array::from_fn(|k| red(&mx[k], f32::max, f32::NEG_INFINITY));
    let thick = red(&whi, f32::max, f32::NEG_INFINITY) - red(&wlo, f32::min, f32::INFINITY);
    out.clear();
    if n == 0 {
        return 0.0;
    }
    // The first point reaching each maximum: the least index among the lanes that reach it
    // (the padding's copies of point 0 come after every real point).
    let ext: [[f32; 2]; 8] = core::array::from_fn(|k| {
        let mut best = usize::MAX;
        for l in 0..LANES {
            if mx[k][l] == m[k] {
                best = best.min(at[k][l] as usize * LANES + l);
            }
        }
        let i = if best < c.x.len() { best } else { 0 };
        [proj(i, 0), proj(i, 1)]
    });
    // The octagon, counter-clockwise: +u, +u+v, +v, −u+v, −u, −u−v, −v, +u−v.
    let oct = [
        ext[0], ext[4], ext[2], ext[7], ext[1], ext[5], ext[3], ext[6],
    ];
    let edges: [([f32; 2], [f32; 2]); 8] = core::array::from_fn(|i| {
        let (p, q) = (oct[i], oct[(i + 1) % 8]);
        (p, [q[0] - p[0], q[1] - p[1]])
    });
    // Keep every point not strictly left of all eight edges (repeated octagon vertices give
    // zero edges, which keep everything: the filter then only does less).
    let mut keep: Vec<[f64; 2]> = oct.iter().map(|q| [q[0] as f64, q[1] as f64]).collect();
    for ((xs, ys), zs) in c.x[..n]
        .chunks(LANES)
        .zip(c.y[..n].chunks(LANES))
        .zip(c.z[..n].chunks(LANES))
    {
        let mut out = [false; LANES];
        let mut uv = [[0.0f32; 2]; LANES];
        for l in 0..xs.len().min(LANES) {
            let (x, y, z) = (xs[l], ys[l], zs[l]);
            let u = a[0][0] * x + a[0][1] * y + a[0][2] * z;
            let v = a[1][0] * x + a[1][1] * y + a[1][2] * z;
            for (p, d) in &edges {
                out[l] |= d[0] * (v - p[1]) - d[1] * (u - p[0]) <= 0.0;
            }
            uv[l] = [u, v];
        }
        for l in 0..LANES {
            if out[l] {
                keep.push([uv[l][0] as f64, uv[l][1] as f64]);
            }
        }
    }
    hull2(&mut keep, out);
    thick
}

/// The default fast OBB: seeds turned and refined on an extremal subset, then corrected by
/// passes over all points (RTR4 §22.3.4).
///
/// 1. The scan (AABB, non-finite check); one pass writes a centred, power-of-two-scaled `f32`
///    copy of the points; the principal frame of the copy (raw second and third moments of an
///    index-strided sample of at most 1024 points in one pass, axis signs by third central
///    moments). A set whose sample is flat (least variance at most 2⁻³⁴ times the largest)
///    and whose projection on the plane normal to the least axis is thinner than 2⁻¹⁷ times
///    its diameter gets the least-area rectangle of that projection (rotating calipers on its
///    2-D hull, computed on the copy), fitted exactly, and the steps below are skipped.
///    Otherwise one pass over the copy finds the points extreme along 24 directions fixed in
///    the frame (the 26-DOP's 13 and 11 more) and the width along each.
/// 2. Seeds: one frame per triangle of DiTO's ditetrahedron (its normal, ranked by the best of
///    its edge frames), interleaved with the six sampled directions of least width
///    as normals (none when the extremal points are collinear). With 12 turns
///    allowed, the first six of those, and the world axes, are turned exactly about their
///    normal (rotating calipers on the subset projected along it); the best two turned seeds
///    are refined by coordinate descent, each step the exact best rotation about one box axis,
///    with what is left of the budget. From 1024 to 4095 points the search is smaller: three
///    seeds, no world axes, 6 turns, one descent, one round of step 3 (see `Effort::SMALL`).
/// 3. A box pass over all points (`f32` on the copy, then exact on the few
///    points that can be extreme) gives the points on the box's six faces; any that were not in
///    the subset join it and the refinement runs again, at most twice (and no
///    further box pass when the axes did not change).
/// 4. The AABB instead, if its area is smaller.
///
/// Linear time: the scan, the copy, the moments, the extremal pass and at most three box
/// passes, plus a refinement of about a dozen turns (two per round at least) on a subset of
/// at most 60 points; nothing depends on the input beyond its size and its points. The
/// refinement's cost is fixed per call (15–20 µs on one core here; about half that from 1024
/// to 4095 points), so small inputs pay more per point: suzanne (507 points) about 56 ns per
/// point, beetle (1148) 23, meshes of 2900 points or more 9–18.
/// Approximate fit. Because the sampled directions turn with the points, the quality hardly
/// depends on the orientation. Measured on the 17 shared meshes under 40 random rotations each
/// (`f64` twin, surface area over `tight_area`'s): mean 1.0084, every mesh's mean at most
/// 1.0236 (igea), worst 1.0609 (suzanne); flat meshes (alligator, woody) 1.0000, where the
/// refinement alone had stopped at 1.22 on a rotated alligator. No bound is claimed.
/// Containment is exact (module docs).
/// Degenerate input (one point, collinear) comes out as for [`dito26`], refined.
pub fn fast(points: &[Vec3]) -> Result<Obb, BoundError> {
    let sc = scan(points)?;
    let crit = ObbCriterion::Area;
    let cen = centred(points, &sc);
    let (frame, var) = pca_frame(&cen);
    if let Some(f) = flat_box(points, &sc, &cen, frame, var, crit)? {
        return Ok(f);
    }
    let dirs: [[f32; 3]; 24] = core::array::from_fn(|j| {
        let d = FAST_DIRS[j];
        let r = frame[0] * d[0] as f64 + frame[1] * d[1] as f64 + frame[2] * d[2] as f64;
        [r.x as f32, r.y as f32, r.z as f32]
    });
    let (ex, width) = extreme_indices(&cen, &dirs);
    let mut idx: Vec<usize> = ex.iter().flat_map(|&(a, b)| [a, b]).collect();
    let sel26: Vec<DVec3> = idx[..26].iter().map(|&i| d3(points[i])).collect();
    let aabb_len = d3(sc.hi) - d3(sc.lo);
    let mut cands: Vec<(Score, [DVec3; 3])> = Vec::new();
    idx.sort_unstable();
    idx.dedup();
    let mut subset: Vec<DVec3> = idx.iter().map(|&i| d3(points[i])).collect();
    // Collinear extremal points: the box along their line is the answer to refine, and the thin
    // directions (any normal to the line is one) would only tie with it.
    let mut line = false;
    match dito_axes_all(&sel26, aabb_len, crit, Some(&mut cands)) {
        // No frame at all (a single point, up to rounding): the AABB is the answer.
        DitoAxes::Aabb if cands.is_empty() => return aabb_box(points, &sc),
        // DiTO's frames lose to the AABB on the extremal points: they are still seeds, and
        // the refinement (which also turns the world axes) may beat the AABB. Returning the
        // AABB here left boxes up to 1.16× the least area under some rotations.
        DitoAxes::Aabb => {}
        DitoAxes::Line(u) => {
            let v = any_perp(u);
            cands.push((score_of(aabb_len, crit), [u, v, u.cross(v)]));
            line = true;
        }
        DitoAxes::Box(_) => {}
    }
    let mut dito: Vec<(Score, [DVec3; 3])> = Vec::new();
    for c in &cands {
        match dito.last_mut() {
            Some(l) if l.1[1] == c.1[1] => {
                if less(c.0, l.0) {
                    *l = *c;
                }
            }
            _ => dito.push(*c),
        }
    }
    sort_by_key_stable(&mut dito, |c| c.0 .0);
    // The thinnest of the sampled directions as normals.
    let mut order: Vec<(f32, usize)> = (0..dirs.len())
        .map(|j| {
            let d = dirs[j];
            (
                width[j] / (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt(),
                j,
            )
        })
        .collect();
    order.sort_unstable_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    let thin: Vec<(Score, [DVec3; 3])> = order
        .iter()
        .take(if line { 0 } else { THIN_SEEDS })
        .map(|&(_, j)| {
            let d = dirs[j];
            let w = DVec3::new(d[0] as f64, d[1] as f64, d[2] as f64).normalize();
            let u = any_perp(w);
            (score_of(aabb_len, crit), [u, w, w.cross(u)])
        })
        .collect();
    let mut seeds: Vec<(Score, [DVec3; 3])> = Vec::new();
    for i in 0..dito.len().max(thin.len()) {
        seeds.extend(dito.get(i));
        seeds.extend(thin.get(i));
    }

    let eff = effort(points.len());
    let reserve = 2 * eff.rounds;
    let mut scratch = Scratch::default();
    let mut budget = Budget {
        left: eff.turns as isize,
    };
    seeds.truncate(eff.seeds);
    // The world axes (input already aligned: a flat set's normal, an AABB-like box), except in
    // the smaller search.
    if eff.world {
        seeds.push((score_of(aabb_len, crit), [DVec3::X, DVec3::Y, DVec3::Z]));
        seeds.push((score_of(aabb_len, crit), [DVec3::Y, DVec3::Z, DVec3::X]));
        seeds.push((score_of(aabb_len, crit), [DVec3::Z, DVec3::X, DVec3::Y]));
    }
    let mut turned: Vec<(Score, [DVec3; 3])> = Vec::new();
    for s in &seeds {
        budget.take(1);
        let ax = orthonormalize([s.1[1], s.1[2], s.1[0]]);
        turned.push(rotate_about(
            Shape::Points(&subset),
            &ax,
            0,
            crit,
            &mut scratch,
        ));
    }
    sort_by_key_stable(&mut turned, |c| c.0 .0);
    let mut best: Option<(Score, [DVec3; 3])> = None;
    let ntop = eff.descents.min(turned.len());
    for (i, c) in turned.iter().take(ntop).enumerate() {
        let share = (budget.left - reserve as isize) / (ntop - i) as isize;
        let mut b = Budget { left: share.max(2) };
        let before = b.left;
        let r = descend_budget(&subset, c.1, crit, &mut scratch, &mut b, 1);
        budget.left -= before - b.left;
        if best.is_none_or(|b| less(r.0, b.0)) {
            best = Some(r);
        }
    }
    let (_, mut axes) = match best.or(turned.first().copied()) {
        Some(b) => b,
        None => return aabb_box(points, &sc),
    };
    let mut blk = Vec::new();
    let mut cand = Vec::new();
    let mut fin = |axes: [DVec3; 3]| final_box(points, &sc, &cen, axes, &mut blk, &mut cand);
    let mut f = fin(axes)?;
    for _ in 0..eff.rounds {
        let mut added = false;
        for &i in f.lo_idx.iter().chain(f.hi_idx.iter()) {
            if let Err(pos) = idx.binary_search(&i) {
                idx.insert(pos, i);
                subset.insert(pos, d3(points[i]));
                added = true;
            }
        }
        if !added {
            break;
        }
        let mut b = Budget {
            left: budget.left.max(2),
        };
        let (_, a) = descend_budget(&subset, axes, crit, &mut scratch, &mut b, 0);
        budget.left = b.left;
        if a == orthonormalize(axes) {
            break;
        }
        axes = a;
        let g = fin(axes)?;
        if less(score_of(g.len, crit), score_of(f.len, crit)) {
            f = g;
        }
    }
    or_aabb(points, &sc, f, crit)
}
