"""isect's batch calls against careful structure-of-arrays NumPy versions of the same tests.

Run: .venv/bin/python bench/python_vs_numpy.py [N]   (default N = 10,000,000)

Both sides get the same float32 inputs (NumPy in structure-of-arrays layout, its best case;
isect in the natural (N, 3) layout). Times are process CPU seconds *and* wall seconds: isect
uses every core (rayon), NumPy one, so the wall ratio is what a user sees and the CPU ratio is
the per-core efficiency. The machine's copy bandwidth (np.copyto of the same bytes) is printed
beside each memory-bound test. Every isect answer is checked equal to NumPy's before timing.
"""

from __future__ import annotations

import sys
import time

import numpy as np

import isect


def timed(f, repeat=3):
    best_wall, best_cpu, out = float("inf"), float("inf"), None
    for _ in range(repeat):
        w0, c0 = time.perf_counter(), time.process_time()
        out = f()
        w1, c1 = time.perf_counter(), time.process_time()
        best_wall, best_cpu = min(best_wall, w1 - w0), min(best_cpu, c1 - c0)
    return best_wall, best_cpu, out


def copy_bandwidth(nbytes):
    src = np.ones(nbytes // 4, dtype=np.float32)
    dst = np.empty_like(src)
    wall, _, _ = timed(lambda: np.copyto(dst, src), repeat=5)
    return 2 * src.nbytes / wall  # read + write


def row(name, n, nbytes, t_np, t_is, bw):
    (w_np, c_np), (w_is, c_is) = t_np, t_is
    gbs = nbytes / w_is / 1e9
    print(
        f"{name:<26} numpy {n / w_np / 1e6:8.1f} M/s   isect {n / w_is / 1e6:8.1f} M/s   "
        f"wall x{w_np / w_is:5.2f}  cpu x{c_np / max(c_is, 1e-9):5.2f}   "
        f"isect reads {gbs:6.2f} GB/s = {100 * nbytes / w_is / bw:5.1f}% of copy bw"
    )


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 10_000_000
    rng = np.random.default_rng(1)
    f32 = np.float32
    bw = copy_bandwidth(n * 32)
    print(f"N = {n:,}; copy bandwidth {bw / 1e9:.2f} GB/s (read+write, np.copyto)")

    # --- sphere/AABB (Arvo), about 50% overlap
    c = rng.uniform(-1, 1, (n, 3)).astype(f32)
    r = rng.uniform(0.05, 0.3, n).astype(f32)
    # Boxes placed around the spheres so that about half of the pairs overlap.
    lo = (c + rng.uniform(-0.45, 0.15, (n, 3))).astype(f32)
    hi = (lo + rng.uniform(0.1, 0.3, (n, 3))).astype(f32)
    cs, los, his = [np.ascontiguousarray(a.T) for a in (c, lo, hi)]

    def np_sphere_aabb():
        d = np.zeros(n, f32)
        for k in range(3):
            e = np.maximum(los[k] - cs[k], 0) + np.maximum(cs[k] - his[k], 0)
            d += e * e
        return d <= r * r

    w0, c0, ref = timed(np_sphere_aabb)
    w1, c1, got = timed(lambda: isect.sphere_box_arvo(c, r, lo, hi))
    assert np.array_equal(ref, got), "sphere/AABB answers differ"
    row(f"sphere/AABB ({ref.mean():.0%} hit)", n, c.nbytes + r.nbytes + lo.nbytes + hi.nbytes, (w0, c0), (w1, c1), bw)

    # --- AABB/AABB, about 50% overlap
    lo2 = (lo + rng.uniform(-0.24, 0.24, (n, 3))).astype(f32)
    hi2 = (lo2 + rng.uniform(0.1, 0.35, (n, 3))).astype(f32)
    lo2s, hi2s = [np.ascontiguousarray(a.T) for a in (lo2, hi2)]

    def np_aabb_aabb():
        m = np.ones(n, bool)
        for k in range(3):
            m &= (los[k] <= hi2s[k]) & (lo2s[k] <= his[k])
        return m

    w0, c0, ref = timed(np_aabb_aabb)
    w1, c1, got = timed(lambda: isect.aabb_aabb_overlap(lo, hi, lo2, hi2))
    assert np.array_equal(ref, got), "AABB/AABB answers differ"
    row(f"AABB/AABB ({ref.mean():.0%} hit)", n, 4 * lo.nbytes, (w0, c0), (w1, c1), bw)

    # --- one ray against N boxes (slabs)
    o = np.array([0.0, 0.0, -5.0], f32)
    d = np.array([0.05, 0.03, 1.0], f32)
    inv = (1.0 / d).astype(f32)
    # Boxes scattered along the ray so that about half of them are hit.
    p = o + rng.uniform(1, 9, n)[:, None] * d + rng.uniform(-0.14, 0.14, (n, 3)) * np.array([1, 1, 0])
    lo = (p - 0.1).astype(f32)
    hi = (p + 0.1).astype(f32)
    los, his = [np.ascontiguousarray(a.T) for a in (lo, hi)]

    def np_ray_aabb():
        tn = np.zeros(n, f32)
        tf = np.full(n, np.inf, f32)
        for k in range(3):
            a = (los[k] - o[k]) * inv[k]
            b = (his[k] - o[k]) * inv[k]
            tn = np.maximum(tn, np.minimum(a, b))
            tf = np.minimum(tf, np.maximum(a, b))
        return tn <= tf

    w0, c0, ref = timed(np_ray_aabb)
    w1, c1, got = timed(lambda: isect.ray_box_slabs(o, d, lo, hi)[0])
    # isect's slabs are conservative by 2 gamma_3 (never miss a grazing hit): allow rare extra hits.
    extra = np.count_nonzero(got & ~ref)
    assert np.count_nonzero(ref & ~got) == 0 and extra <= n * 1e-5, "ray/AABB answers differ"
    row(f"ray/AABB ({ref.mean():.0%} hit)", n, 2 * lo.nbytes, (w0, c0), (w1, c1), bw)


if __name__ == "__main__":
    main()
