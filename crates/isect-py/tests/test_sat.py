"""The general separating axis test over shape objects: every kind against every kind,
broadcasting, dtypes, errors, and the exact rational SAT reference."""

from __future__ import annotations

import itertools
import zlib

import numpy as np
import pytest

import isect
import refs
from cases import STEP, gen_group, grid, ortho, ortho_boxes
from test_exact import nondegenerate_tris

N = 120
KINDS = ["aabb", "obb", "triangle", "polyhedron", "frustum"]


def cube_polyhedron(lo, hi):
    """The box [lo, hi] as a ConvexPolyhedron with planes, corners and edges."""
    normals = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], float)
    d = np.array([-hi[0], lo[0], -hi[1], lo[1], -hi[2], lo[2]], float)
    verts = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])], float)
    edges = [(i, j) for i in range(8) for j in range(i + 1, 8) if bin(i ^ j).count("1") == 1]
    return normals, d, verts, np.array(edges)


def make(kind, rng, n, dtype=np.float64):
    """A shape object of ``kind`` with n rows and its exact reference shapes."""
    if kind == "aabb":
        b = gen_group("box", rng, n, 7)
        b["hi"] = b["lo"] + grid(rng, (n, 3), 1, 6)
        return isect.Aabbs(b["lo"].astype(dtype), b["hi"].astype(dtype)), [
            refs.convex_box(b["lo"][i], b["hi"][i]) for i in range(n)]
    if kind == "obb":
        o = gen_group("obb", rng, n, 7)
        o["h"] += STEP
        return isect.Obbs(*(o[k].astype(dtype) for k in ("c", "ax", "h"))), [
            refs.convex_obb(o["c"][i], o["ax"][i], o["h"][i]) for i in range(n)]
    if kind == "triangle":
        t = nondegenerate_tris(rng, n, -6, 6)
        return isect.Triangles(t.astype(dtype)), [refs.convex_tri(t[i]) for i in range(n)]
    if kind == "polyhedron":
        lo, hi = np.array([-1.0, -0.5, -1.25]), np.array([0.5, 1.0, 0.75])
        nn, d, v, e = cube_polyhedron(lo, hi)
        return isect.ConvexPolyhedron(nn.astype(dtype), d.astype(dtype), v.astype(dtype), e), [
            refs.convex_box(lo, hi)] * n
    if kind == "frustum":
        flo, fhi = ortho_boxes(rng, n)
        m = np.stack([ortho(a, b) for a, b in zip(flo, fhi)])
        return isect.Frusta(m.astype(dtype)), [refs.convex_box(flo[i], fhi[i]) for i in range(n)]
    raise KeyError(kind)


@pytest.mark.parametrize("ka,kb", list(itertools.product(KINDS, KINDS)))
def test_sat_every_pair_against_reference(ka, kb):
    rng = np.random.default_rng(zlib.crc32(f"{ka}-{kb}".encode()))
    a, ra = make(ka, rng, N)
    b, rb = make(kb, rng, N)
    n = 1 if ka == kb == "polyhedron" else N  # two single shapes give one row
    ref = [refs.sat(ra[i], rb[i]) for i in range(n)]
    exact = isect.sat_overlap_exact(a, b)
    assert exact.tolist() == ref
    fast = isect.sat_overlap(a, b)
    # conservative: never "separated" when the exact sets meet; on this grid input, equal
    assert fast[np.array(ref)].all()
    assert fast.tolist() == ref
    # symmetric
    assert isect.sat_overlap_exact(b, a).tolist() == ref
    # float32
    a32, _ = make(ka, np.random.default_rng(1), N, np.float32)
    b32, _ = make(kb, np.random.default_rng(2), N, np.float32)
    assert isect.sat_overlap_exact(a32, b32).dtype == np.bool_


def test_sat_matches_specialized_tests():
    rng = np.random.default_rng(9)
    b = gen_group("box", rng, 300, 7)
    b2 = gen_group("box", rng, 300, 7)
    t = grid(rng, (300, 3, 3), -6, 6)
    assert (isect.sat_overlap_exact(isect.Aabbs(b["lo"], b["hi"]), isect.Aabbs(b2["lo"], b2["hi"]))
            == isect.aabb_aabb_overlap(b["lo"], b["hi"], b2["lo"], b2["hi"])).all()
    # zero-area triangles and flat boxes included: the completion axes decide them
    assert (isect.sat_overlap_exact(isect.Triangles(t), isect.Aabbs(b["lo"], b["hi"]))
            == isect.triangle_box_sat_exact(t, b["lo"], b["hi"])).all()
    t2 = grid(rng, (300, 3, 3), -6, 6)
    assert (isect.sat_overlap_exact(isect.Triangles(t), isect.Triangles(t2))
            == isect.triangle_triangle_guigue_devillers(t, t2)).all()
    o = gen_group("obb", rng, 300, 7)
    o2 = gen_group("obb", rng, 300, 7)
    assert (isect.sat_overlap_exact(isect.Obbs(o["c"], o["ax"], o["h"]), isect.Obbs(o2["c"], o2["ax"], o2["h"]))
            == isect.obb_obb_sat_exact(o["c"], o["ax"], o["h"], o2["c"], o2["ax"], o2["h"])).all()


def test_sat_shapes_broadcast_and_sizes():
    rng = np.random.default_rng(4)
    b = gen_group("box", rng, 7, 7)
    t = grid(rng, (7, 3, 3))
    one = isect.sat_overlap(isect.Aabbs(b["lo"][2], b["hi"][2]), isect.Triangles(t))
    tiled = isect.sat_overlap(isect.Aabbs(np.repeat(b["lo"][2:3], 7, 0), np.repeat(b["hi"][2:3], 7, 0)), isect.Triangles(t))
    assert one.tolist() == tiled.tolist()
    assert isect.sat_overlap(isect.Aabbs(b["lo"][:0], b["hi"][:0]), isect.Triangles(t[:0])).shape == (0,)
    assert isect.sat_overlap(isect.Aabbs(b["lo"][0], b["hi"][0]), isect.Triangles(t[0])).shape == (1,)
    # a polyhedron is one shape for every row
    nn, d, v, e = cube_polyhedron(np.array([-1.0, -1, -1]), np.array([1.0, 1, 1]))
    p = isect.ConvexPolyhedron(nn, d, v, e)
    r = isect.sat_overlap(p, isect.Triangles(t))
    assert r.shape == (7,)
    assert (r == isect.sat_overlap(isect.ConvexPolyhedron(nn, d, v), isect.Triangles(t))).all()  # no edges: all pairs
    # without vertices nothing separates the polyhedron
    assert isect.sat_overlap(isect.ConvexPolyhedron(nn, d), isect.Triangles(t + 100)).all()


def test_sat_errors_name_the_argument():
    rng = np.random.default_rng(1)
    b = gen_group("box", rng, 4, 7)
    t = grid(rng, (4, 3, 3))
    good_b, good_t = isect.Aabbs(b["lo"], b["hi"]), isect.Triangles(t)
    bad_lo = b["lo"].copy()
    bad_lo[1] = np.nan
    with pytest.raises(ValueError, match=r"a\.box_min"):
        isect.sat_overlap(isect.Aabbs(bad_lo, b["hi"]), good_t)
    with pytest.raises(ValueError, match=r"b\.box_min"):
        isect.sat_overlap(good_t, isect.Aabbs(b["hi"] + 1, b["hi"]))
    with pytest.raises(ValueError, match=r"b\.tris"):
        isect.sat_overlap(good_b, isect.Triangles(t[:, :2]))
    with pytest.raises(ValueError, match=r"a\.tris.*dtype"):
        isect.sat_overlap(isect.Triangles(t.astype(np.int32)), good_b)
    with pytest.raises(ValueError, match="rows"):
        isect.sat_overlap(good_b, isect.Triangles(t[:3]))
    with pytest.raises(ValueError, match=r"a\.axes.*orthonormal"):
        isect.sat_overlap(isect.Obbs(b["lo"], np.ones((4, 3, 3)), np.ones((4, 3))), good_t)
    with pytest.raises(ValueError, match=r"a\.view_proj"):
        isect.sat_overlap(isect.Frusta(np.zeros((4, 4))), good_t)
    nn, d, v, e = cube_polyhedron(np.zeros(3), np.ones(3))
    with pytest.raises(ValueError, match="edges"):
        isect.sat_overlap(isect.ConvexPolyhedron(nn, d, v, np.array([[0, 9]])), good_t)
    with pytest.raises(ValueError, match="edges"):
        isect.ConvexPolyhedron(nn, d, v, np.array([[0.5, 1.0]]))
    zero_n = nn.copy()
    zero_n[3] = 0
    with pytest.raises(ValueError, match=r"a\.normals.*zero"):
        isect.sat_overlap(isect.ConvexPolyhedron(zero_n, d, v), good_t)
    with pytest.raises(ValueError, match=r"a\.d"):
        isect.sat_overlap(isect.ConvexPolyhedron(nn, d[:5], v), good_t)
    with pytest.raises(ValueError, match="expected isect"):
        isect.sat_overlap((b["lo"], b["hi"]), good_t)


def test_separating_axis_and_cache():
    rng = np.random.default_rng(12)
    for ka, kb in (("aabb", "triangle"), ("obb", "obb"), ("triangle", "triangle"), ("frustum", "aabb"),
                   ("polyhedron", "triangle")):
        a, _ = make(ka, rng, N)
        b, _ = make(kb, rng, N)
        over = isect.sat_overlap(a, b)
        sep, kind, i, j = isect.sat_separating_axis(a, b)
        assert (sep == ~over).all()
        assert ((kind == isect.sat.AXIS_NONE) == over).all()
        assert set(np.unique(kind)) <= {0, 1, 2, 3, 4}
        assert kind.dtype == np.int8 and i.dtype == np.uint32 and j.dtype == np.uint32
        assert (j[kind != isect.sat.AXIS_EDGES] == 0).all()
        # temporal coherence: same answers as sat_overlap, hits counted on the second pass
        cache = isect.sat_cache(len(over))
        assert (isect.sat_overlap_cached(a, b, cache) == over).all()
        assert (cache[:, 4] == 1).all() and (cache[:, 3] == 0).all()
        assert ((cache[:, 0] == 0) == over).all()
        assert (isect.sat_overlap_cached(a, b, cache) == over).all()
        assert (cache[~over, 3] == 1).all() and (cache[over, 4] == 2).all()
    # separated_on_axis: the coordinate axes between two boxes
    b1 = gen_group("box", rng, 200, 7)
    b2 = gen_group("box", rng, 200, 7)
    A, B = isect.Aabbs(b1["lo"], b1["hi"]), isect.Aabbs(b2["lo"], b2["hi"])
    for k in range(3):
        axis = np.zeros(3)
        axis[k] = 1.0
        want = (b1["hi"][:, k] < b2["lo"][:, k]) | (b2["hi"][:, k] < b1["lo"][:, k])
        assert (isect.sat_separated_on_axis(A, B, axis) == want).all()
        assert (isect.sat_separated_on_axis(A, B, np.tile(axis * 4, (200, 1))) == want).all()
    assert not isect.sat_separated_on_axis(A, B, [0.0, 0.0, 0.0]).any()
    with pytest.raises(ValueError, match="axes"):
        isect.sat_separated_on_axis(A, B, [0.0, np.nan, 0.0])
    with pytest.raises(ValueError, match="cache"):
        isect.sat_overlap_cached(A, B, isect.sat_cache(3))
    with pytest.raises(ValueError, match="cache"):
        isect.sat_overlap_cached(A, B, np.zeros((200, 5)))
    bad = isect.sat_cache(200)
    bad[7, 0] = 9
    with pytest.raises(ValueError, match="cache: row 7"):
        isect.sat_overlap_cached(A, B, bad)
    assert (bad[:, 3:] == 0).all()  # untouched after the error
    assert isect.batch_backend() in ("scalar", "avx2", "avx512")
