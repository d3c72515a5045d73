"""Bounding volumes (isect.aabb, kdop, bounding_sphere, convex_hull, obb) and measures
(volume, area, mean_width, hit_probability), checked against independent NumPy / rational
computations: every point is contained in exact arithmetic, the AABB is min/max, and the
hull agrees with scipy's Qhull wherever Qhull succeeds."""

from __future__ import annotations

import dataclasses
import math
import threading
from fractions import Fraction as Q

import numpy as np
import pytest

import isect
from meshes import FLAT, NAMES, mesh_path

DTYPES = [np.float32, np.float64]
RNG_SEED = 20240611


# ---------------------------------------------------------------------------------------------
# Point sets
# ---------------------------------------------------------------------------------------------

def _rot(seed: int) -> np.ndarray:
    q, r = np.linalg.qr(np.random.default_rng(seed).normal(size=(3, 3)))
    return q * np.sign(np.diag(r))


def tilted_plane(g) -> np.ndarray:
    """Integer points on the plane x + 2y - 3z = 5: exactly coplanar, in no coordinate plane."""
    y, z = g.integers(-30, 30, 80), g.integers(-30, 30, 80)
    return np.stack([5 - 2 * y + 3 * z, y, z], axis=1).astype(np.float64)


def point_sets():
    """(name, float64 array): random, structured and degenerate sets."""
    g = np.random.default_rng(RNG_SEED)
    sphere = g.normal(size=(300, 3))
    sphere /= np.linalg.norm(sphere, axis=1, keepdims=True)
    grid = np.stack(np.meshgrid(*[np.arange(5.0)] * 3), -1).reshape(-1, 3)
    box = g.uniform(-1, 1, size=(400, 3)) * [3.0, 1.0, 0.2] @ _rot(1)
    return [
        ("normal", g.normal(size=(500, 3))),
        ("uniform", g.uniform(-5, 5, size=(500, 3))),
        ("rotated_box", box),
        ("cospherical", sphere),
        ("grid", grid),
        ("grid_dupes", np.concatenate([grid, grid[::3]])),
        ("cube_and_inside", np.concatenate([grid[[0, 4, 20, 24, 100, 104, 120, 124]], g.uniform(0.5, 3.5, (50, 3))])),
        ("one_point", np.array([[1.5, -2.0, 3.25]])),
        ("duplicates", np.repeat([[1.0, 2.0, 3.0]], 7, axis=0)),
        ("two_points", np.array([[0.0, 0, 0], [1, 2, 3]])),
        # exactly collinear / coplanar in both dtypes (small integers and halves)
        ("collinear", np.outer(g.integers(-40, 40, 40) / 2, [1.0, 2.0, -0.5]) + [1, 1, 1]),
        ("coplanar_z0", np.concatenate([g.normal(size=(60, 2)), np.zeros((60, 1))], axis=1)),
        ("coplanar_tilted", tilted_plane(g)),
        ("huge", g.normal(size=(200, 3)) * 1e20),
        ("tiny", g.normal(size=(200, 3)) * 1e-20),
        ("offset", g.normal(size=(200, 3)) + 1e4),
    ]


SETS = point_sets()
SET_IDS = [n for n, _ in SETS]
FLAT_SETS = {"one_point", "duplicates", "two_points", "collinear", "coplanar_z0", "coplanar_tilted"}


def q3(p):
    return [Q(float(x)) for x in p]


def qdot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def candidates(slack: np.ndarray, scale: float, k: int = 48) -> np.ndarray:
    """Rows whose float64 slack is small enough that rounding could hide a violation, plus
    the k smallest: the only rows that can be outside, checked exactly."""
    small = np.flatnonzero(slack <= 1e-6 * scale)
    order = np.argsort(slack)[:k]
    return np.union1d(small, order)


def assert_sphere_contains(points, s):
    c = np.asarray(s.center, np.float64)
    r = float(s.radius)
    d2 = ((np.asarray(points, np.float64) - c) ** 2).sum(axis=1)
    cq, rq = q3(s.center), Q(float(s.radius))
    for i in candidates(r * r - d2, max(r * r, 1e-300)):
        p = q3(points[i])
        diff = [p[k] - cq[k] for k in range(3)]
        assert qdot(diff, diff) <= rq * rq, (i, points[i], s)


def assert_obb_contains(points, b):
    p64 = np.asarray(points, np.float64)
    c, ax, h = (np.asarray(x, np.float64) for x in (b.center, b.axes, b.half))
    proj = np.abs((p64 - c) @ ax.T)
    cq = q3(b.center)
    axq = [q3(a) for a in b.axes]
    for k in range(3):
        hq = Q(float(b.half[k]))
        scale = max(float(np.abs(p64).max()), 1e-300)
        for i in candidates(h[k] - proj[:, k], scale):
            pq = q3(points[i])
            d = [pq[j] - cq[j] for j in range(3)]
            assert abs(qdot(d, axq[k])) <= hq, (i, k, points[i], b)


def assert_kdop_contains(points, kd):
    p64 = np.asarray(points, np.float64)
    n = kd.normals.astype(np.float64)
    proj = p64 @ n.T
    scale = max(float(np.abs(p64).max()), 1e-300)
    for i_slab in range(len(n)):
        nq = [Q(int(x)) for x in kd.normals[i_slab]]
        lo, hi = Q(float(kd.min[i_slab])), Q(float(kd.max[i_slab]))
        for i in candidates(np.minimum(proj[:, i_slab] - kd.min[i_slab], kd.max[i_slab] - proj[:, i_slab]), scale):
            v = qdot(q3(points[i]), nq)
            assert lo <= v <= hi, (i_slab, i, points[i])


def fields(bv):
    return [getattr(bv, f.name) for f in dataclasses.fields(bv)]


def orthonormal(axes, dtype):
    tol = 3.5e-4 if dtype == np.float32 else 1.5e-8
    a = np.asarray(axes, np.float64)
    return np.abs(a @ a.T - np.eye(3)).max() <= 2 * tol


# ---------------------------------------------------------------------------------------------
# Constructions on point sets, both dtypes
# ---------------------------------------------------------------------------------------------

@pytest.mark.parametrize("dtype", DTYPES)
@pytest.mark.parametrize("name, pts", SETS, ids=SET_IDS)
def test_aabb_is_min_max(name, pts, dtype):
    p = pts.astype(dtype)
    b = isect.aabb(p)
    assert b.min.dtype == dtype and b.max.dtype == dtype
    assert np.array_equal(b.min, p.min(axis=0)) and np.array_equal(b.max, p.max(axis=0))
    ext = p.max(axis=0).astype(np.float64) - p.min(axis=0)
    assert b.volume == pytest.approx(float(np.prod(ext)), rel=1e-5, abs=1e-300)
    assert b.area == pytest.approx(2 * float(ext[0] * ext[1] + ext[1] * ext[2] + ext[2] * ext[0]), rel=1e-5, abs=1e-300)
    assert b.mean_width == pytest.approx(float(ext.sum()) / 2, rel=1e-5, abs=1e-300)
    assert np.array_equal(b.center, (b.min + b.max) / 2)


@pytest.mark.parametrize("k", [6, 14, 18, 26])
@pytest.mark.parametrize("dtype", DTYPES)
@pytest.mark.parametrize("name, pts", SETS, ids=SET_IDS)
def test_kdop_contains_and_is_tight(name, pts, dtype, k):
    p = pts.astype(dtype)
    kd = isect.kdop(p, k)
    assert kd.k == k and kd.min.shape == (k // 2,) and kd.min.dtype == dtype
    assert kd.min_index.dtype == np.uint32 and kd.max_index.shape == (k // 2,)
    assert_kdop_contains(p, kd)
    proj = p.astype(np.float64) @ kd.normals.T.astype(np.float64)
    scale = float(np.abs(p.astype(np.float64)).max()) * 3
    ulp = 8 * np.finfo(dtype).eps * scale
    # tight: each slab end is within a few ulps of the extreme projection...
    assert np.all(kd.max - proj.max(axis=0) <= ulp) and np.all(proj.min(axis=0) - kd.min <= ulp)
    # ...and the recorded extremal points are on (within rounding of) their planes
    rows = np.arange(k // 2)
    assert np.all(np.abs(proj[kd.max_index, rows] - proj.max(axis=0)) <= ulp)
    assert np.all(np.abs(proj[kd.min_index, rows] - proj.min(axis=0)) <= ulp)
    if k == 6:
        b = isect.aabb(p)
        assert np.all(kd.min <= b.min) and np.all(kd.max >= b.max)


@pytest.mark.parametrize("dtype", DTYPES)
@pytest.mark.parametrize("name, pts", SETS, ids=SET_IDS)
def test_spheres_contain_and_welzl_is_smallest(name, pts, dtype):
    p = pts.astype(dtype)
    radii = {}
    for m in isect.SPHERE_METHODS:
        s = isect.bounding_sphere(p, method=m)
        assert s.center.dtype == dtype and s.radius.dtype == dtype and s.method == m
        assert s.radius >= 0
        assert_sphere_contains(p, s)
        radii[m] = float(s.radius)
        assert s.volume == pytest.approx(4 / 3 * math.pi * float(s.radius) ** 3, rel=1e-5, abs=1e-300)
        assert s.mean_width == pytest.approx(2 * float(s.radius), rel=1e-6, abs=1e-300)
    w = radii["welzl"]
    eps = 16 * np.finfo(dtype).eps
    assert all(w <= r * (1 + eps) + 1e-300 for r in radii.values()), radii
    # a minimal sphere is at least half the set's diameter wide (farthest pair from an extreme)
    p64 = p.astype(np.float64)
    far = p64[np.argmax(((p64 - p64[0]) ** 2).sum(1))]
    assert w >= 0.5 * float(np.sqrt(((p64 - far) ** 2).sum(1)).max()) * (1 - eps)


@pytest.mark.parametrize("dtype", DTYPES)
@pytest.mark.parametrize("name, pts", SETS, ids=SET_IDS)
def test_obbs_contain(name, pts, dtype):
    p = pts.astype(dtype)
    vols = {}
    for m in isect.OBB_METHODS:
        b = isect.obb(p, method=m)
        assert b.center.dtype == dtype and b.axes.shape == (3, 3) and b.half.shape == (3,)
        assert b.method == m and np.all(b.half >= 0)
        assert orthonormal(b.axes, dtype), b.axes
        assert_obb_contains(p, b)
        assert b.volume == pytest.approx(8 * float(np.prod(b.half.astype(np.float64))), rel=1e-5, abs=1e-300)
        corners = b.corners()
        assert corners.shape == (8, 3)
        vols[m] = b.volume
    scale = max(float(np.abs(p.astype(np.float64)).max()), 1e-300)
    if name in FLAT_SETS:
        # flat input: a zero half-extent, up to the outward rounding that keeps containment
        # exact with rounded axes
        assert float(isect.obb(p, "tight").half.min()) <= 64 * np.finfo(dtype).eps * scale
    else:
        a = isect.aabb(p).volume
        assert vols["tight"] <= min(min(vols.values()), a) * (1 + 1e-4), vols


# ---------------------------------------------------------------------------------------------
# Convex hull
# ---------------------------------------------------------------------------------------------

def hull_checks(p, h):
    """Independent checks of a hull of points p (float64 computations)."""
    p64 = p.astype(np.float64)
    v = h.vertices.astype(np.float64)
    assert h.vertices.dtype == p.dtype and h.input_index.dtype == np.uint32 and h.faces.dtype == np.uint32
    assert np.array_equal(h.vertices, p[h.input_index])  # vertices are input points
    # the smallest index among duplicates
    first = {}
    for i, row in enumerate(p.tolist()):
        first.setdefault(tuple(row), i)
    assert [first[tuple(v)] for v in h.vertices.tolist()] == h.input_index.tolist()
    assert len({tuple(x) for x in h.vertices.tolist()}) == len(v)  # no repeated vertex
    scale = max(float(np.abs(p64).max()), 1e-300)
    if h.dim == 3:
        assert len(h.faces) >= 4 and len(h.planes) == len(h.faces)
        a, b, c = (v[h.faces[:, k]] for k in range(3))
        n = np.cross(b - a, c - a)
        assert np.all((n * h.planes[:, :3]).sum(1) > 0)  # counter-clockwise from outside
        assert np.allclose(np.linalg.norm(h.planes[:, :3], axis=1), 1, atol=1e-5)
        # every point inside every face plane (planes are rounded: within a relative bound);
        # in blocks, so a large hull of a large mesh needs little memory
        # (a fixed sample of at most 5e7 / P points on big meshes: Qhull's vertex set checks the rest)
        nrm, off = h.planes[:, :3].T.astype(np.float64), h.planes[:, 3].astype(np.float64)
        q = p64
        if len(q) * len(off) > 5e7:
            q = q[np.random.default_rng(0).choice(len(q), int(5e7 / len(off)), replace=False)]
        worst = max(float((q[i:i + 512] @ nrm + off).max()) for i in range(0, len(q), 512))
        assert worst <= (1e-5 if p.dtype == np.float32 else 1e-12) * scale, worst
        edges = h.edges()
        assert len(v) - len(edges) + len(h.faces) == 2  # Euler: a closed triangulated sphere
        o = v.mean(axis=0)  # relative to an inside point: no cancellation far from the origin
        vol = float(np.einsum("ij,ij->i", a - o, np.cross(b - o, c - o)).sum()) / 6
        assert h.volume == pytest.approx(vol, rel=1e-4 if p.dtype == np.float32 else 1e-9)
        area = float(np.linalg.norm(n, axis=1).sum()) / 2
        assert h.area == pytest.approx(area, rel=1e-4 if p.dtype == np.float32 else 1e-9)
        assert h.mean_width == pytest.approx(hull_mean_width(v, h.faces), rel=1e-4 if p.dtype == np.float32 else 1e-8)
    elif h.dim == 2:
        assert len(h.planes) == 1 and len(h.faces) == max(len(v) - 2, 0)
        assert h.volume == 0
        nrm = h.planes[0, :3].astype(np.float64)
        assert np.abs(p64 @ nrm + float(h.planes[0, 3])).max() <= 1e-5 * scale
        # polygon area (both sides count)
        e1 = v - v[0]
        poly = float(np.linalg.norm(np.cross(e1[1:-1], e1[2:]).sum(0))) / 2
        assert h.area == pytest.approx(2 * poly, rel=1e-4)
    elif h.dim == 1:
        assert len(v) == 2 and len(h.faces) == 0 and h.volume == 0
    else:
        assert h.dim == 0 and len(v) == 1 and h.volume == 0 and h.area == 0


def hull_mean_width(v, faces):
    """Mean width of a convex polytope: (1 / 4 pi) * sum over edges of length x the angle
    between the outward normals of its two faces."""
    a, b, c = (v[faces[:, k]] for k in range(3))
    n = np.cross(b - a, c - a)
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    adj = {}
    for fi, f in enumerate(faces.tolist()):
        for x, y in ((f[0], f[1]), (f[1], f[2]), (f[2], f[0])):
            adj.setdefault((min(x, y), max(x, y)), []).append(fi)
    total = 0.0
    for (x, y), fs in adj.items():
        assert len(fs) == 2
        cosang = float(np.clip(n[fs[0]] @ n[fs[1]], -1, 1))
        total += float(np.linalg.norm(v[x] - v[y])) * math.acos(cosang)
    return total / (4 * math.pi)


def qhull(p64):
    spatial = pytest.importorskip("scipy.spatial")
    return spatial.ConvexHull(p64)


def assert_same_as_qhull(p64, h):
    from scipy.spatial import QhullError

    try:
        ref = qhull(p64)
    except QhullError:
        assert h.dim < 3, "Qhull refused a set that isect finds solid"
        return False
    ours = {tuple(x) for x in h.vertices.tolist()}
    theirs = {tuple(x) for x in p64[ref.vertices].tolist()}
    assert ours == theirs, (len(ours), len(theirs), len(ours - theirs), len(theirs - ours))
    assert h.volume == pytest.approx(ref.volume, rel=1e-9)
    assert h.area == pytest.approx(ref.area, rel=1e-9)
    return True


@pytest.mark.parametrize("dtype", DTYPES)
@pytest.mark.parametrize("name, pts", SETS, ids=SET_IDS)
def test_convex_hull(name, pts, dtype):
    p = pts.astype(dtype)
    h = isect.convex_hull(p)
    want_dim = {"one_point": 0, "duplicates": 0, "two_points": 1, "collinear": 1,
                "coplanar_z0": 2, "coplanar_tilted": 2}.get(name, 3)
    assert h.dim == want_dim
    hull_checks(p, h)
    if name == "cube_and_inside":
        assert len(h.vertices) == 8
    if name in ("grid", "grid_dupes"):
        assert sorted(h.vertices.tolist()) == sorted(
            [[x, y, z] for x in (0, 4) for y in (0, 4) for z in (0, 4)])
    if dtype == np.float64:
        assert_same_as_qhull(p, h)


# ---------------------------------------------------------------------------------------------
# Shared meshes
# ---------------------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def loaded():
    cache = {}

    def get(name):
        if name not in cache:
            cache[name] = isect.load(mesh_path(name))
        return cache[name]

    return get


SMALL = ["suzanne.obj", "woody.obj", "alligator.obj", "teapot.obj", "cow.obj", "spot.obj",
         "fandisk.obj", "beetle.obj"]


@pytest.mark.parametrize("name", NAMES)
def test_mesh_hull_agrees_with_qhull(loaded, name):
    m = loaded(name)
    p64 = m.referenced_vertices().astype(np.float64)
    h = isect.convex_hull(p64)
    hull_checks(p64, h)
    solid = assert_same_as_qhull(p64, h)
    if name in FLAT:
        assert h.dim == 2 and not solid  # Qhull fails on flat input; isect gives the polygon
    else:
        assert solid


@pytest.mark.parametrize("name", SMALL + ["stanford-bunny.obj"])
def test_mesh_volumes_contain_referenced_vertices(loaded, name):
    m = loaded(name)
    p = m.referenced_vertices()
    b = isect.aabb(m)
    assert np.array_equal(b.min, p.min(0)) and np.array_equal(b.max, p.max(0))
    for k in (6, 14, 18, 26):
        assert_kdop_contains(p, isect.kdop(m, k))
    for meth in ("welzl", "fast", "ritter", "epos14"):
        assert_sphere_contains(p, isect.bounding_sphere(m, meth))
    for meth in ("pca", "dito14", "fast", "tight"):
        o = isect.obb(m, meth)
        assert orthonormal(o.axes, np.float32)
        assert_obb_contains(p, o)
    h = isect.convex_hull(m)
    assert h.vertices.dtype == np.float32
    s = isect.bounding_sphere(m, "welzl")
    hp = isect.hit_probability(h, s)
    assert hp == pytest.approx((h.volume / s.volume, h.area / s.area, h.mean_width / s.mean_width), rel=1e-9)
    if name not in FLAT:
        assert 0 < hp.point <= 1 and 0 < hp.ray <= 1 and 0 < hp.plane <= 1


def test_kdop_volume_matches_halfspace_intersection(loaded):
    spatial = pytest.importorskip("scipy.spatial")
    m = loaded("spot.obj")
    p = m.referenced_vertices().astype(np.float64)
    inside = p.mean(axis=0)
    hull = isect.convex_hull(p).volume
    prev = isect.aabb(p).volume
    for k in (6, 14, 18, 26):
        kd = isect.kdop(p, k)
        n = kd.normals.astype(np.float64)
        hs = np.concatenate([np.concatenate([n, -kd.max[:, None]], 1), np.concatenate([-n, kd.min[:, None]], 1)])
        ref = spatial.ConvexHull(spatial.HalfspaceIntersection(hs, inside).intersections)
        assert kd.volume == pytest.approx(ref.volume, rel=1e-9)
        assert kd.area == pytest.approx(ref.area, rel=1e-9)
        assert hull * (1 - 1e-12) <= kd.volume <= prev * (1 + 1e-12)
        if k in (6, 14, 26):
            prev = kd.volume


def test_trimesh_object_is_accepted(loaded):
    trimesh = pytest.importorskip("trimesh")
    m = loaded("stanford-bunny.obj")
    t = trimesh.Trimesh(vertices=m.vertices.astype(np.float64), faces=m.faces.astype(np.int64), process=False)
    ref = m.referenced_vertices().astype(np.float64)
    assert np.array_equal(isect.aabb(t).min, ref.min(0))
    s = isect.bounding_sphere(t, "welzl")
    assert s.center.dtype == np.float64
    assert float(s.radius) == float(isect.bounding_sphere(ref, "welzl").radius)
    c, r2 = trimesh.nsphere.minimum_nsphere(ref)
    assert float(s.radius) == pytest.approx(float(r2), rel=1e-6)
    h = isect.convex_hull(t)
    # (t.convex_hull would hull every vertex, the bunny's 1,113 unreferenced ones too)
    assert h.volume == pytest.approx(trimesh.convex.convex_hull(ref).volume, rel=1e-9)
    assert isect.obb(t, "tight").volume <= trimesh.bounds.oriented_bounds(ref)[1].prod() * (1 + 1e-6)


def test_mesh_like_object_checks():
    class Fake:
        def __init__(self, v, f):
            self.vertices, self.faces = v, f

    v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [5, 5, 5]], np.float32)
    assert isect.aabb(Fake(v, [[0, 1, 2]])).max.tolist() == [1, 1, 0]
    assert isect.aabb(Fake(v, [[0, 1, 2]])).max.dtype == np.float32
    with pytest.raises(ValueError, match="points: the mesh's faces use vertex 9"):
        isect.aabb(Fake(v, [[0, 1, 9]]))
    with pytest.raises(ValueError, match="points: the mesh has no faces"):
        isect.aabb(Fake(v, np.zeros((0, 3), int)))
    with pytest.raises(ValueError, match="points: the mesh's faces"):
        isect.aabb(Fake(v, [[0.5, 1, 2]]))
    with pytest.raises(ValueError, match="points: the mesh's vertices have dtype"):
        isect.aabb(Fake(v.astype(np.complex64), [[0, 1, 2]]))


# ---------------------------------------------------------------------------------------------
# API: dtypes, errors, frozen results, measures, threads
# ---------------------------------------------------------------------------------------------

CONSTRUCTIONS = [
    ("aabb", lambda p: isect.aabb(p)),
    ("kdop", lambda p: isect.kdop(p)),
    ("bounding_sphere", lambda p: isect.bounding_sphere(p)),
    ("convex_hull", lambda p: isect.convex_hull(p)),
    ("obb", lambda p: isect.obb(p)),
]


@pytest.mark.parametrize("name, f", CONSTRUCTIONS, ids=[c[0] for c in CONSTRUCTIONS])
def test_errors_name_points(name, f):
    with pytest.raises(ValueError, match="points: .*shape"):
        f(np.zeros((4, 2)))
    with pytest.raises(ValueError, match="points: .*shape"):
        f(np.zeros((2, 3, 3)))
    with pytest.raises(ValueError, match="points: dtype int32"):
        f(np.zeros((4, 3), np.int32))
    with pytest.raises(ValueError, match="points: no points"):
        f(np.zeros((0, 3)))
    for bad in (np.nan, np.inf, -np.inf):
        p = np.ones((5, 3), np.float32)
        p[3, 1] = bad
        with pytest.raises(ValueError, match="points: row 3 is not finite"):
            f(p)
    with pytest.raises(ValueError, match="points: cannot be read"):
        f("not points")
    # lists are float64
    out = f([[0.0, 0, 0], [1, 2, 3], [0, 1, 0], [1, 0, 5]])
    arrays = [x for x in fields(out) if isinstance(x, np.ndarray) and x.dtype.kind == "f"]
    assert arrays and all(a.dtype == np.float64 for a in arrays)


def _misaligned(p):
    """A C-contiguous copy of ``p`` whose data starts one byte past an aligned address."""
    buf = np.zeros(p.nbytes + 1, np.uint8)
    q = buf[1:].view(p.dtype).reshape(p.shape)
    q[...] = p
    assert q.flags.c_contiguous and not q.flags.aligned
    return q


@pytest.mark.parametrize("dtype", [np.float32, np.float64])
def test_every_layout_gives_the_contiguous_answer(dtype):
    # C-contiguous aligned arrays are read in place; any other layout is converted first:
    # the answer is the same, and the input is left as it was.
    p = np.random.default_rng(7).normal(size=(300, 3)).astype(dtype)
    before = p.copy()
    ro = p.copy()
    ro.flags.writeable = False
    layouts = [np.asfortranarray(p), np.repeat(p, 2, axis=0)[::2], _misaligned(p), ro]
    for name, f in CONSTRUCTIONS:
        want = f(p)
        for q in layouts:
            got = f(q)
            assert type(got) is type(want), name
            for a, b in zip(fields(got), fields(want)):
                if isinstance(b, np.ndarray):
                    assert a.dtype == b.dtype and np.array_equal(a, b), name
                    assert not np.shares_memory(a, p) and not np.shares_memory(a, q), name
                else:
                    assert a == b, name
    assert np.array_equal(p, before)
    with pytest.raises(ValueError, match="points: dtype"):
        isect.bounding_sphere(p.astype(p.dtype.newbyteorder(">" if np.little_endian else "<")))


def test_results_are_the_dataclasses():
    p = np.random.default_rng(8).normal(size=(40, 3))
    s = isect.bounding_sphere(p, "welzl")
    assert type(s) is isect.Sphere and s.method == "welzl"
    assert type(s.radius) is np.float64 and s.center.shape == (3,)
    assert type(isect.bounding_sphere(p.astype(np.float32)).radius) is np.float32
    # same fields as the dataclass's own constructor makes
    assert s == s and repr(isect.Sphere(s.center, s.radius, s.method)) == repr(s)
    o = isect.obb(p, "pca")
    assert type(o) is isect.Obb and o.axes.shape == (3, 3) and o.method == "pca"
    h = isect.convex_hull(p)
    assert type(h.dim) is int and h.faces.dtype == np.uint32 and h.planes.shape == (len(h.faces), 4)
    k = isect.kdop(p, 26)
    assert k.k == 26 and k.min.shape == (13,) and k.min_index.dtype == np.uint32
    # a mesh is bounded by its referenced vertices, every call alike
    m = isect.Mesh(np.vstack([p, [[100.0, 0, 0]]]), [[0, 1, 2], [3, 4, 5], [6, 7, 39]])
    used = p[[0, 1, 2, 3, 4, 5, 6, 7, 39]].astype(np.float32)
    for _ in range(2):
        assert np.array_equal(isect.aabb(m).max, used.max(axis=0))
    assert m.referenced_vertices().flags.writeable


def test_method_and_k_errors_list_the_valid_ones():
    p = np.eye(3)
    with pytest.raises(ValueError, match='method: unknown bounding-sphere method "exact".*"welzl"'):
        isect.bounding_sphere(p, "exact")
    with pytest.raises(ValueError, match='method: unknown OBB method "min".*"pca".*"tight"'):
        isect.obb(p, method="min")
    with pytest.raises(ValueError, match="method"):
        isect.obb(p, method=3)  # type: ignore[arg-type]
    for k in (8, 0, -6, 14.0, True, "14"):
        with pytest.raises(ValueError, match="k: a k-DOP has K = 6, 14, 18 or 26"):
            isect.kdop(p, k)  # type: ignore[arg-type]
    assert isect.kdop(p, np.int64(18)).k == 18


def test_results_are_frozen_and_read_only():
    p = np.random.default_rng(3).normal(size=(50, 3))
    for bv in (isect.aabb(p), isect.kdop(p), isect.bounding_sphere(p), isect.convex_hull(p), isect.obb(p)):
        field = dataclasses.fields(bv)[1].name
        with pytest.raises(dataclasses.FrozenInstanceError):
            setattr(bv, field, None)
        for x in fields(bv):
            if isinstance(x, np.ndarray):
                assert not x.flags.writeable
                with pytest.raises(ValueError):
                    x[...] = 0
        assert isinstance(bv, isect.BoundingVolume)
        # (approx: the library's polytope mean width sums edges in HashMap order, which varies
        # between calls in the last ulps)
        assert (isect.volume(bv), isect.area(bv), isect.mean_width(bv)) == pytest.approx(
            (bv.volume, bv.area, bv.mean_width), rel=1e-12)


def test_measure_errors():
    for f in (isect.volume, isect.area, isect.mean_width):
        with pytest.raises(ValueError, match="bv: expected a bounding volume"):
            f(np.zeros(3))  # type: ignore[arg-type]
    s = isect.bounding_sphere(np.eye(3))
    with pytest.raises(ValueError, match="inner"):
        isect.hit_probability(None, s)  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="outer"):
        isect.hit_probability(s, 3)  # type: ignore[arg-type]
    # a hand-made invalid volume is refused by the library's constructors
    with pytest.raises(ValueError, match="bv"):
        isect.volume(isect.Aabb(np.array([1.0, 0, 0]), np.array([0.0, 0, 0])))
    with pytest.raises(ValueError, match="bv"):
        isect.volume(isect.Sphere(np.zeros(3), np.float64(-1)))
    with pytest.raises(ValueError, match="bv"):
        isect.volume(isect.Obb(np.zeros(3), np.eye(3) * 2, np.ones(3)))


def test_measures_of_known_shapes():
    cube = np.array([[x, y, z] for x in (0.0, 2) for y in (0.0, 2) for z in (0.0, 2)])
    b = isect.aabb(cube)
    assert (b.volume, b.area, b.mean_width) == (8.0, 24.0, 3.0)
    h = isect.convex_hull(cube)
    assert h.volume == pytest.approx(8) and h.area == pytest.approx(24) and h.mean_width == pytest.approx(3)
    o = isect.obb(cube, "tight")
    assert o.volume == pytest.approx(8, rel=1e-6)
    kd = isect.kdop(cube, 26)
    assert kd.volume == pytest.approx(8, rel=1e-6)
    s = isect.bounding_sphere(cube, "welzl")
    assert float(s.radius) == pytest.approx(math.sqrt(3), rel=1e-12)
    hp = isect.hit_probability(b, s)
    r = float(s.radius)
    assert hp.point == pytest.approx(8 / (4 / 3 * math.pi * r**3))
    assert hp.ray == pytest.approx(24 / (4 * math.pi * r * r))
    assert hp.plane == pytest.approx(3 / (2 * r))
    assert isinstance(hp, isect.HitProbability) and hp._fields == ("point", "ray", "plane")
    # mixed dtypes are measured in float64
    hp32 = isect.hit_probability(isect.aabb(cube.astype(np.float32)), s)
    assert hp32 == pytest.approx(tuple(hp), rel=1e-6)


def test_flat_volumes():
    sq = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0], [0.5, 0.5, 0]])
    h = isect.convex_hull(sq)
    assert h.dim == 2 and len(h.vertices) == 4 and h.volume == 0 and h.area == pytest.approx(2.0)
    o = isect.obb(sq, "tight")
    assert sorted(o.half.tolist())[0] == 0 and o.volume == 0
    assert isect.aabb(sq).volume == 0 and isect.aabb(sq).area == pytest.approx(2.0)


def test_gil_is_released_and_threads_agree():
    p = np.random.default_rng(5).normal(size=(20000, 3))
    want = isect.convex_hull(p).volume
    got = []

    def work():
        got.append(isect.convex_hull(p).volume)

    ts = [threading.Thread(target=work) for _ in range(3)]
    for t in ts:
        t.start()
    for t in ts:
        t.join()
    assert got == [want] * 3


def test_docstrings():
    for f in (isect.aabb, isect.kdop, isect.bounding_sphere, isect.convex_hull, isect.obb):
        d = f.__doc__ or ""
        for word in ("Parameters", "Returns", "Exactness", "Rust", "RTR4 §22.3", "float32", "ValueError"):
            assert word in d, (f.__name__, word)
    for name in isect.SPHERE_METHODS:
        assert f"'{name}'" in (isect.bounding_sphere.__doc__ or "")
    for name in isect.OBB_METHODS:
        assert f"'{name}'" in (isect.obb.__doc__ or "")


def test_in_place_fast_path_edges():
    """The native layer reads C-contiguous aligned float32/float64 (N, 3) arrays in place and
    sends everything else through the conversions: each edge gives the contiguous answer or
    the documented ValueError naming the argument."""
    rng = np.random.default_rng(7)
    p = rng.normal(size=(50, 3))
    want = isect.bounding_sphere(p, "welzl")
    # A method name equal to, but not the same object as, the interned literal.
    name = "".join(["wel", "zl"])
    s = isect.bounding_sphere(p, name)
    assert s.method == "welzl" and s.radius == want.radius
    assert np.array_equal(isect.obb(p, "".join(["di", "to14"])).half, isect.obb(p, "dito14").half)
    # Read-only, subclass and float32 arrays are read in place.
    r = p.copy()
    r.flags.writeable = False
    assert isect.bounding_sphere(r, "welzl").radius == want.radius
    class Sub(np.ndarray):
        pass

    assert isect.bounding_sphere(p.view(Sub), "welzl").radius == want.radius
    s32 = isect.bounding_sphere(p.astype(np.float32), "welzl")
    assert s32.center.dtype == np.float32 and isinstance(s32.radius, np.float32)
    # Non-native byte order is never read as native: the same answer or a ValueError.
    try:
        b = isect.bounding_sphere(p.astype(">f8"), "welzl")
    except ValueError as e:
        assert "points" in str(e)
    else:
        assert b.radius == want.radius
    # Misaligned and strided views are copied, then give the same sphere.
    buf = np.zeros(p.size * 8 + 1, dtype=np.uint8)
    mis = np.frombuffer(buf.data, dtype=np.float64, count=p.size, offset=1).reshape(-1, 3)
    mis[...] = p
    assert not mis.flags.aligned
    assert isect.bounding_sphere(mis, "welzl").radius == want.radius
    wide = np.zeros((50, 6))
    wide[:, ::2] = p
    assert isect.bounding_sphere(wide[:, ::2], "welzl").radius == want.radius
    assert isect.bounding_sphere(np.asfortranarray(p), "welzl").radius == want.radius
    # Wrong shapes and empty sets: ValueError naming points.
    for bad in (p.reshape(2, 25, 3), p.reshape(-1), p[:, :2].copy(), np.zeros((0, 3))):
        with pytest.raises(ValueError, match="points"):
            isect.bounding_sphere(bad)
        with pytest.raises(ValueError, match="points"):
            isect.aabb(bad)
    q = p.copy()
    q[17, 1] = np.nan
    with pytest.raises(ValueError, match="points: row 17 is not finite"):
        isect.bounding_sphere(q, "welzl")
    # Measures of float64 volumes (read natively) and float32 ones (widened in Python) agree.
    for bv64, bv32 in ((isect.aabb(p), isect.aabb(p.astype(np.float32))),
                       (isect.bounding_sphere(p), isect.bounding_sphere(p.astype(np.float32))),
                       (isect.obb(p), isect.obb(p.astype(np.float32))),
                       (isect.kdop(p, 26), isect.kdop(p.astype(np.float32), 26))):
        for m in ("volume", "area", "mean_width"):
            a, b = getattr(bv64, m), getattr(bv32, m)
            assert type(a) is float and type(b) is float
            assert abs(a - b) <= 1e-5 * abs(a), (type(bv64).__name__, m, a, b)
        h = isect.hit_probability(bv64, bv64)
        assert isinstance(h, isect.HitProbability) and abs(h.point - 1) < 1e-12
    # Large inputs (GIL released, borrowed through rust-numpy) give the same answer as a copy.
    big = rng.normal(size=(5000, 3))
    assert isect.bounding_sphere(big, "welzl").radius == isect.bounding_sphere(big.copy(), "welzl").radius
