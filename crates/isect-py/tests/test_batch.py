"""The SIMD batch paths of the hot functions give the same answers as the scalar query
functions; results do not depend on block or chunk boundaries or on the thread count; the GIL
is released while a kernel runs."""

from __future__ import annotations

import os
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import isect
from isect import _isect
from cases import gen_group, grid

# Longer than one parallel chunk (16384 rows) and not a multiple of a block (256) or a lane
# group (16), so every boundary is crossed.
N = 2 * 16384 + 1000 + 7


def with_batch(enabled, f):
    old = _isect._set_batch(enabled)
    try:
        return f()
    finally:
        _isect._set_batch(old)


def both(f):
    a = with_batch(True, f)
    b = with_batch(False, f)
    return a, b


def same(a, b):
    a = a if isinstance(a, tuple) else (a,)
    b = b if isinstance(b, tuple) else (b,)
    for x, y in zip(a, b):
        assert x.dtype == y.dtype and np.array_equal(x, y, equal_nan=True)


def inputs(kind, rng, n, dtype):
    if kind == "random":
        c = rng.uniform(-1, 1, (n, 3))
        r = rng.uniform(0, 0.4, n)
        lo = rng.uniform(-1, 1, (n, 3))
        hi = lo + rng.uniform(0, 0.6, (n, 3))
        lo2 = rng.uniform(-1, 1, (n, 3))
        hi2 = lo2 + rng.uniform(0, 0.6, (n, 3))
    else:
        s, b, b2 = gen_group("sphere", rng, n, 7), gen_group("box", rng, n, 7), gen_group("box", rng, n, 7)
        c, r, lo, hi, lo2, hi2 = s["c"], s["r"], b["lo"], b["hi"], b2["lo"], b2["hi"]
    return [np.asarray(x, dtype) for x in (c, r, lo, hi, lo2, hi2)]


@pytest.mark.parametrize("dtype", [np.float32, np.float64])
@pytest.mark.parametrize("kind", ["random", "grid"])
def test_batch_paths_equal_scalar_functions(kind, dtype):
    rng = np.random.default_rng(17)
    c, r, lo, hi, lo2, hi2 = inputs(kind, rng, N, dtype)
    # pairs, one sphere / box against many, and many against one
    for args in ((c, r, lo, hi), (c[5], r[5], lo, hi), (c, r, lo[5], hi[5])):
        same(*both(lambda: isect.sphere_box_arvo(*args)))
    for args in ((lo, hi, lo2, hi2), (lo[3], hi[3], lo2, hi2), (lo, hi, lo2[3], hi2[3])):
        same(*both(lambda: isect.aabb_aabb_overlap(*args)))
    # the batch answers also equal the other scalar forms on these inputs
    if kind == "grid":
        same(isect.sphere_box_arvo(c, r, lo, hi), isect.sphere_box_sphere_aabb_exact(c, r, lo, hi))
    if hasattr(isect, "ray_triangle_moller_trumbore"):
        tris = np.asarray(rng.uniform(-1, 1, (N, 3, 3)) if kind == "random" else grid(rng, (N, 3, 3)), dtype)
        o = np.asarray([0.1, -0.2, -3.0], dtype)
        d = np.asarray([0.01, 0.02, 1.0], dtype)
        one = isect.ray_triangle_moller_trumbore(o, d, tris)
        tiled = isect.ray_triangle_moller_trumbore(np.tile(o, (N, 1)), np.tile(d, (N, 1)), tris)
        same(one, tiled)
        same(*both(lambda: isect.ray_triangle_moller_trumbore(o, d, tris, 0.5, 4.0)))
    if hasattr(isect, "ray_box_slabs"):
        o = np.asarray([0.1, -0.2, -3.0], dtype)
        d = np.asarray([0.01, 0.02, 1.0], dtype)
        same(*both(lambda: isect.ray_box_slabs(o, d, lo, hi)))
        same(isect.ray_box_slabs(o, d, lo, hi), isect.ray_box_slabs(np.tile(o, (N, 1)), np.tile(d, (N, 1)), lo, hi))


def test_batch_path_reports_the_first_bad_row():
    rng = np.random.default_rng(1)
    c, r, lo, hi, lo2, hi2 = inputs("random", rng, N, np.float32)
    r = r.copy()
    r[[20000, 30000]] = -1
    with pytest.raises(ValueError, match="radii: row 20000 is negative"):
        isect.sphere_box_arvo(c, r, lo, hi)
    hi = hi.copy()
    hi[17000] = lo[17000] - 1
    with pytest.raises(ValueError, match="b_min > b_max at row 17000"):
        isect.aabb_aabb_overlap(lo2, hi2, lo, hi)
    lo = lo.copy()
    lo[33000, 1] = np.inf
    with pytest.raises(ValueError, match="a_min: row 33000 is not finite"):
        isect.aabb_aabb_overlap(lo, hi2 + 10, lo2, hi2)


SCRIPT = """
import hashlib, numpy as np, isect
rng = np.random.default_rng(3)
n = 70000
c = rng.uniform(-1, 1, (n, 3)); r = rng.uniform(0, .4, n)
lo = rng.uniform(-1, 1, (n, 3)); hi = lo + rng.uniform(0, .6, (n, 3))
t = rng.uniform(-1, 1, (n, 3, 3))
outs = [isect.sphere_box_arvo(c, r, lo, hi), isect.aabb_aabb_overlap(lo, hi, c, c + .1),
        isect.sphere_box_sphere_aabb_exact(c, r, lo, hi), isect.triangle_box_sat(t, lo, hi),
        isect.plane_box_plane_aabb(c, r, lo, hi)]
if hasattr(isect, "ray_triangle_watertight"):
    outs += list(isect.ray_triangle_watertight([0, 0, -2], [0.1, 0.2, 1], t))
if hasattr(isect, "ray_box_slabs"):
    outs += list(isect.ray_box_slabs([0, 0, -2], [0.1, 0.2, 1], lo, hi))
print(hashlib.sha256(b"".join(np.ascontiguousarray(o).tobytes() for o in outs)).hexdigest())
"""


def test_results_do_not_depend_on_thread_count():
    digests = set()
    for threads in ("1", "2", "5"):
        env = dict(os.environ, RAYON_NUM_THREADS=threads)
        out = subprocess.run([sys.executable, "-c", SCRIPT], env=env, capture_output=True, text=True, check=True)
        digests.add(out.stdout.strip())
    assert len(digests) == 1


def test_gil_is_released_while_a_kernel_runs():
    rng = np.random.default_rng(0)
    n = 300_000
    t = rng.uniform(-1, 1, (n, 3, 3))
    lo = rng.uniform(-1, 1, (n, 3))
    hi = lo + 0.5
    start = time.perf_counter()
    isect.triangle_box_sat_exact(t, lo, hi)
    alone = time.perf_counter() - start
    ticks = []
    done = threading.Event()

    def work():
        isect.triangle_box_sat_exact(t, lo, hi)
        done.set()

    th = threading.Thread(target=work)
    th.start()
    while not done.is_set():
        ticks.append(time.perf_counter())
        time.sleep(0.001)
    th.join()
    gaps = np.diff(ticks) if len(ticks) > 1 else np.array([alone])
    # With the GIL held for the whole kernel this thread would stall for about `alone`.
    assert len(ticks) > 3 and gaps.max() < max(0.5 * alone, 0.05), (alone, gaps.max(), len(ticks))
