"""Correctness against the exact rational references of refs.py on grid inputs (coordinates
k/4, where touching, grazing and coplanar cases are frequent), in both precisions.

Exact functions must agree with the reference on every row. Fast functions must agree on grid
inputs where their documentation says their arithmetic is exact there, and otherwise may only
err in their documented direction."""

from __future__ import annotations

from fractions import Fraction as Q

import numpy as np
import pytest

import isect
import refs
from cases import STEP, gen_group, grid, kdop_normals, nonzero_rows, ortho, ortho_boxes, signed_perms

DTYPES = [np.float64, np.float32]
N = 400


def rng_for(name: str) -> np.random.Generator:
    import zlib

    import os

    # ISECT_TEST_SALT varies the inputs (for stress runs); the default run is reproducible.
    return np.random.default_rng(zlib.crc32((name + os.environ.get("ISECT_TEST_SALT", "")).encode()))


def cast(dtype, *xs):
    return [np.asarray(x, dtype) for x in xs]


def touching_fraction(ref_bool, *conds):
    return float(np.mean(ref_bool))


# --- plane / box -------------------------------------------------------------------------------


@pytest.mark.parametrize("dtype", DTYPES)
def test_plane_box_against_reference(dtype):
    rng = rng_for("plane_box")
    n, d = nonzero_rows(rng, N), grid(rng, N)
    b = gen_group("box", rng, N, 7)
    o = gen_group("obb", rng, N, 7)
    s = gen_group("sphere", rng, N, 7)
    ref_aabb = [refs.classify_points(n[i], d[i], refs.box_corners(b["lo"][i], b["hi"][i])) for i in range(N)]
    ref_obb = [refs.classify_points(n[i], d[i], refs.obb_corners(o["c"][i], o["ax"][i], o["h"][i])) for i in range(N)]
    ref_sph = [refs.plane_sphere(n[i], d[i], s["c"][i], s["r"][i]) for i in range(N)]
    nn, dd = cast(dtype, n, d)
    for f in (isect.plane_box_plane_aabb, isect.plane_box_plane_aabb_exact):
        assert f(nn, dd, *cast(dtype, b["lo"], b["hi"])).tolist() == ref_aabb, f.__name__
    for f in (isect.plane_box_plane_obb, isect.plane_box_plane_obb_exact):
        assert f(nn, dd, *cast(dtype, o["c"], o["ax"], o["h"])).tolist() == ref_obb, f.__name__
    for f in (isect.plane_box_plane_sphere, isect.plane_box_plane_sphere_exact):
        assert f(nn, dd, *cast(dtype, s["c"], s["r"])).tolist() == ref_sph, f.__name__
    assert refs.INTERSECTING in ref_aabb and refs.OUTSIDE in ref_aabb and refs.INSIDE in ref_aabb


# --- sphere / sphere, sphere / box, box / box --------------------------------------------------


@pytest.mark.parametrize("dtype", DTYPES)
def test_sphere_sphere_against_reference(dtype):
    rng = rng_for("sphere_sphere")
    a, b = gen_group("sphere", rng, N, 7), gen_group("sphere", rng, N, 7)
    # exactly touching pairs, along an axis and along a (3, 4, 0) diagonal
    for i in range(0, N, 4):
        b["c"][i] = a["c"][i] + [a["r"][i] + b["r"][i], 0, 0]
    for i in range(2, N, 8):
        a["r"][i], b["r"][i] = 0.5, 0.75
        b["c"][i] = a["c"][i] + [0.75, 1.0, 0]
    ref = [refs.sphere_sphere(a["c"][i], a["r"][i], b["c"][i], b["r"][i]) for i in range(N)]
    args = cast(dtype, a["c"], a["r"], b["c"], b["r"])
    assert isect.sphere_sphere_overlap(*args).tolist() == ref
    assert isect.sphere_sphere_overlap_exact(*args).tolist() == ref
    # touching pairs are present
    dist2 = ((a["c"] - b["c"]) ** 2).sum(1)
    assert np.any(dist2 == (a["r"] + b["r"]) ** 2)


@pytest.mark.parametrize("dtype", DTYPES)
def test_sphere_box_against_reference(dtype):
    rng = rng_for("sphere_box")
    s, b, o = gen_group("sphere", rng, N, 7), gen_group("box", rng, N, 7), gen_group("obb", rng, N, 7)
    # exactly touching: on a face, and off an edge along a (3, 4) diagonal (r = 5/4)
    for i in range(0, N, 4):
        s["c"][i] = b["lo"][i] - [s["r"][i], 0, 0]
    for i in range(2, N, 8):
        s["r"][i] = 1.25
        s["c"][i] = b["lo"][i] - [0.75, 1.0, 0]
    touching = [refs.sq_dist_point_box(refs.qv(s["c"][i]), refs.qv(b["lo"][i]), refs.qv(b["hi"][i])) == refs.q(s["r"][i]) ** 2
                for i in range(N)]
    assert sum(touching) >= N // 4
    ref = [refs.sphere_aabb(s["c"][i], s["r"][i], b["lo"][i], b["hi"][i]) for i in range(N)]
    args = cast(dtype, s["c"], s["r"], b["lo"], b["hi"])
    for f in (isect.sphere_box_arvo, isect.sphere_box_quick_reject, isect.sphere_box_branchless,
              isect.sphere_box_sphere_aabb_exact):
        assert f(*args).tolist() == ref, f.__name__
    # one sphere against many boxes (the one-against-many batch driver)
    ref1 = [refs.sphere_aabb(s["c"][0], s["r"][0], b["lo"][i], b["hi"][i]) for i in range(N)]
    assert isect.sphere_box_arvo(args[0][0], args[1][0], args[2], args[3]).tolist() == ref1
    refo = [refs.sphere_obb_frame(s["c"][i], s["r"][i], o["c"][i], o["ax"][i], o["h"][i]) for i in range(N)]
    oargs = cast(dtype, s["c"], s["r"], o["c"], o["ax"], o["h"])
    assert isect.sphere_box_sphere_obb(*oargs).tolist() == refo
    assert isect.sphere_box_sphere_obb_exact(*oargs).tolist() == refo


@pytest.mark.parametrize("dtype", DTYPES)
def test_aabb_aabb_against_reference(dtype):
    rng = rng_for("aabb_aabb")
    a, b = gen_group("box", rng, N, 7), gen_group("box", rng, N, 7)
    ref = [refs.aabb_aabb(a["lo"][i], a["hi"][i], b["lo"][i], b["hi"][i]) for i in range(N)]
    args = cast(dtype, a["lo"], a["hi"], b["lo"], b["hi"])
    assert isect.aabb_aabb_overlap(*args).tolist() == ref
    ref1 = [refs.aabb_aabb(a["lo"][3], a["hi"][3], b["lo"][i], b["hi"][i]) for i in range(N)]
    assert isect.aabb_aabb_overlap(args[0][3], args[1][3], args[2], args[3]).tolist() == ref1
    ref2 = [refs.aabb_aabb(a["lo"][i], a["hi"][i], b["lo"][5], b["hi"][5]) for i in range(N)]
    assert isect.aabb_aabb_overlap(args[0], args[1], args[2][5], args[3][5]).tolist() == ref2
    ca, ha = (a["lo"] + a["hi"]) / 2, (a["hi"] - a["lo"]) / 2
    cb, hb = (b["lo"] + b["hi"]) / 2, (b["hi"] - b["lo"]) / 2
    assert isect.aabb_aabb_overlap_center_half(*cast(dtype, ca, ha, cb, hb)).tolist() == ref


@pytest.mark.parametrize("slabs", [3, 7, 9, 13])
@pytest.mark.parametrize("dtype", DTYPES)
def test_kdop_kdop_against_reference(dtype, slabs):
    rng = rng_for(f"kdop{slabs}")
    a, b = gen_group("kdop", rng, N, slabs), gen_group("kdop", rng, N, slabs)
    off = grid(rng, (N, 3), -4, 4)
    normals = kdop_normals(slabs)
    ref = [refs.kdop_slabs(a["lo"][i], a["hi"][i], b["lo"][i], b["hi"][i]) for i in range(N)]
    args = cast(dtype, a["lo"], a["hi"], b["lo"], b["hi"])
    assert isect.kdop_kdop_overlap(*args).tolist() == ref
    reft = [
        refs.kdop_slabs(a["lo"][i], a["hi"][i], b["lo"][i], b["hi"][i],
                        [refs.dot(refs.qv(nk), refs.qv(off[i])) for nk in normals])
        for i in range(N)
    ]
    (o,) = cast(dtype, off)
    assert isect.kdop_kdop_overlap_translated(*args, o).tolist() == reft
    assert isect.kdop_kdop_overlap_translated_exact(*args, o).tolist() == reft
    assert any(reft) and not all(reft)


# --- SAT references: OBB/OBB, triangle/box, triangle/triangle ------------------------------------


@pytest.mark.parametrize("dtype", DTYPES)
def test_obb_obb_against_reference(dtype):
    rng = rng_for("obb_obb")
    a, b = gen_group("obb", rng, N, 7), gen_group("obb", rng, N, 7)
    a["h"] += STEP  # positive volume: the 15 axes are the complete set
    b["h"] += STEP
    ref = [refs.sat(refs.convex_obb(a["c"][i], a["ax"][i], a["h"][i]), refs.convex_obb(b["c"][i], b["ax"][i], b["h"][i]))
           for i in range(N)]
    args = cast(dtype, a["c"], a["ax"], a["h"], b["c"], b["ax"], b["h"])
    assert isect.obb_obb_sat(*args).tolist() == ref
    assert isect.obb_obb_sat_exact(*args).tolist() == ref


def nondegenerate_tris(rng, n, lo=-8, hi=8):
    t = grid(rng, (n, 3, 3), lo, hi)
    for i in range(n):
        while refs.tri_degenerate(t[i]):
            t[i] = grid(rng, (3, 3), lo, hi)
    return t


@pytest.mark.parametrize("dtype", DTYPES)
def test_triangle_box_against_reference(dtype):
    rng = rng_for("triangle_box")
    t = nondegenerate_tris(rng, N, -6, 6)
    b = gen_group("box", rng, N, 7)
    b["hi"] = b["lo"] + grid(rng, (N, 3), 1, 6)
    ref = [refs.sat(refs.convex_tri(t[i]), refs.convex_box(b["lo"][i], b["hi"][i])) for i in range(N)]
    args = cast(dtype, t, b["lo"], b["hi"])
    assert isect.triangle_box_sat(*args).tolist() == ref
    assert isect.triangle_box_sat_exact(*args).tolist() == ref
    assert any(ref) and not all(ref)


@pytest.mark.parametrize("dtype", DTYPES)
def test_triangle_triangle_against_reference(dtype):
    rng = rng_for("triangle_triangle")
    a = nondegenerate_tris(rng, N, -4, 4)
    b = nondegenerate_tris(rng, N, -4, 4)
    # coplanar pairs: flatten a third of them onto z = 0
    a[: N // 3, :, 2] = 0
    b[: N // 3, :, 2] = 0
    for i in range(N // 3):
        while refs.tri_degenerate(a[i]):
            a[i, :, :2] = grid(rng, (3, 2), -4, 4)
        while refs.tri_degenerate(b[i]):
            b[i, :, :2] = grid(rng, (3, 2), -4, 4)
    ref = [refs.sat(refs.convex_tri(a[i]), refs.convex_tri(b[i])) for i in range(N)]
    A, B = cast(dtype, a, b)
    assert isect.triangle_triangle_guigue_devillers(A, B).tolist() == ref
    assert isect.triangle_triangle_moller(A, B).tolist() == ref
    kind, pts, count = isect.triangle_triangle_intersection(A, B)
    assert ((kind != isect.triangle_triangle.NONE) == np.array(ref)).all()
    want = {isect.triangle_triangle.NONE: (0, 0), isect.triangle_triangle.POINT: (1, 1),
            isect.triangle_triangle.SEGMENT: (2, 2), isect.triangle_triangle.POLYGON: (1, 6)}
    for i in range(N):
        lo, hi = want[int(kind[i])]
        assert lo <= count[i] <= hi
        assert np.isfinite(pts[i, : count[i]]).all() and np.isnan(pts[i, count[i]:]).all()
        for p in pts[i, : count[i]]:
            assert near_triangle(p, a[i]) and near_triangle(p, b[i]), (i, p)
    assert any(ref) and not all(ref)


def near_triangle(p, tri, tol=1e-4) -> bool:
    """p is within tol of the triangle (float64 barycentrics)."""
    v0, v1, v2 = np.asarray(tri, float)
    e1, e2 = v1 - v0, v2 - v0
    n = np.cross(e1, e2)
    w = p - v0
    if abs(np.dot(w, n)) > tol * np.linalg.norm(n) * (1 + np.abs(p).max()):
        return False
    m = np.array([[e1 @ e1, e1 @ e2], [e1 @ e2, e2 @ e2]])
    u, v = np.linalg.solve(m, [w @ e1, w @ e2])
    return u >= -tol and v >= -tol and u + v <= 1 + tol


# --- frustum -------------------------------------------------------------------------------------


@pytest.mark.parametrize("depth", ["zero_to_one", "neg_one_to_one"])
@pytest.mark.parametrize("dtype", DTYPES)
def test_frustum_box_against_reference(dtype, depth):
    """Orthographic frusta of grid boxes with power-of-two extents: their planes are exact, so
    the frustum is the box and every classification has a plain reference."""
    rng = rng_for("frustum" + depth)
    flo, fhi = ortho_boxes(rng, N)
    m = np.stack([ortho(a, b, depth) for a, b in zip(flo, fhi)])
    s, b, o = gen_group("sphere", rng, N, 7), gen_group("box", rng, N, 7), gen_group("obb", rng, N, 7)
    pts = grid(rng, (N, 3))
    F = [(refs.qv(flo[i]), refs.qv(fhi[i])) for i in range(N)]
    ref_b = [refs.frustum_box_aabb(*F[i], b["lo"][i], b["hi"][i]) for i in range(N)]
    olo = [np.min(np.array([[float(x) for x in c] for c in refs.obb_corners(o["c"][i], o["ax"][i], o["h"][i])]), 0)
           for i in range(N)]
    ohi = [np.max(np.array([[float(x) for x in c] for c in refs.obb_corners(o["c"][i], o["ax"][i], o["h"][i])]), 0)
           for i in range(N)]
    ref_o = [refs.frustum_box_aabb(*F[i], olo[i], ohi[i]) for i in range(N)]
    ref_s = [refs.frustum_box_sphere(*F[i], s["c"][i], s["r"][i]) for i in range(N)]
    ref_p = [refs.frustum_box_point(*F[i], pts[i]) for i in range(N)]
    (M,) = cast(dtype, m)
    kw = {"depth": depth}
    bb = cast(dtype, b["lo"], b["hi"])
    oo = cast(dtype, o["c"], o["ax"], o["h"])
    ss = cast(dtype, s["c"], s["r"])
    assert isect.frustum_frustum_aabb_exact(M, *bb, **kw).tolist() == ref_b
    assert isect.frustum_frustum_aabb(M, *bb, **kw).tolist() == ref_b  # box frustum: plane by plane is exact
    assert isect.frustum_frustum_obb_exact(M, *oo, **kw).tolist() == ref_o
    assert isect.frustum_frustum_obb(M, *oo, **kw).tolist() == ref_o
    assert isect.frustum_frustum_sphere_exact(M, *ss, **kw).tolist() == ref_s
    fast = isect.frustum_frustum_sphere(M, *ss, **kw)
    # plane by plane: may say Intersecting for a sphere outside near an edge or a corner, else exact
    ref_s = np.array(ref_s)
    ok = (fast == ref_s) | ((fast == isect.INTERSECTING) & (ref_s == isect.OUTSIDE))
    assert ok.all()
    assert isect.frustum_frustum_point(M, *cast(dtype, pts), **kw).tolist() == ref_p
    # planes and corners of the box frustum
    normals, dd, corners = isect.frustum_from_view_projection(M, **kw)
    for i in range(5):
        want_n = np.array([[-1, 0, 0], [1, 0, 0], [0, -1, 0], [0, 1, 0], [0, 0, -1], [0, 0, 1]], float)
        assert np.array_equal(normals[i], want_n)
        want_d = np.array([flo[i, 0], -fhi[i, 0], flo[i, 1], -fhi[i, 1], flo[i, 2], -fhi[i, 2]])
        assert np.array_equal(dd[i], want_d)
        for k in range(8):
            want_c = [fhi[i, 0] if k & 1 else flo[i, 0], fhi[i, 1] if k & 2 else flo[i, 1], fhi[i, 2] if k & 4 else flo[i, 2]]
            assert np.allclose(corners[i, k], want_c, atol=1e-5)


def perspective(fovy, aspect, near, far, depth="zero_to_one"):
    """A right-handed perspective matrix (camera looks down -z), math convention."""
    f = 1.0 / np.tan(fovy / 2)
    m = np.zeros((4, 4))
    m[0, 0], m[1, 1] = f / aspect, f
    if depth == "zero_to_one":
        m[2, 2], m[2, 3] = far / (near - far), near * far / (near - far)
    else:
        m[2, 2], m[2, 3] = (far + near) / (near - far), 2 * far * near / (near - far)
    m[3, 2] = -1.0
    return m


def look_at(eye, target, up):
    eye, target, up = map(np.asarray, (eye, target, up))
    f = target - eye
    f = f / np.linalg.norm(f)
    s = np.cross(f, up)
    s = s / np.linalg.norm(s)
    u = np.cross(s, f)
    m = np.eye(4)
    m[0, :3], m[1, :3], m[2, :3] = s, u, -f
    m[:3, 3] = -m[:3, :3] @ eye
    return m


@pytest.mark.parametrize("depth", ["zero_to_one", "neg_one_to_one"])
def test_frustum_matrix_convention(depth):
    """A row-major NumPy matrix means M @ (x, y, z, 1): points are inside exactly when their
    clip coordinates are, and a rectangle selects the matching sub-frustum."""
    rng = np.random.default_rng(2)
    vp = perspective(1.1, 1.5, 0.5, 20.0, depth) @ look_at([1, 2, 3], [0, 0, -5], [0, 1, 0])
    p = rng.uniform(-15, 15, (4000, 3))
    h = np.c_[p, np.ones(len(p))] @ vp.T
    x, y, z, w = h.T
    zlo = 0 * w if depth == "zero_to_one" else -w
    margin = 1e-6 * np.abs(w)
    inside = (np.abs(x) < w - margin) & (np.abs(y) < w - margin) & (z > zlo + margin) & (z < w - margin)
    outside = (np.abs(x) > w + margin) | (np.abs(y) > w + margin) | (z < zlo - margin) | (z > w + margin)
    got = isect.frustum_frustum_point(vp, p, depth=depth)
    assert got[inside].all() and not got[outside].any() and inside.sum() > 100
    # the transpose (column-major data read as rows) is a different frustum
    assert not np.array_equal(isect.frustum_frustum_point(vp.T.copy(), p, depth=depth), got)
    # sub-rectangle: x_ndc in [0, 0.5], y_ndc in [-0.5, 0.5]
    sub = isect.frustum_frustum_point(vp, p, depth=depth, ndc_min=[0.0, -0.5], ndc_max=[0.5, 0.5])
    xi, yi = x / np.where(w > 0, w, 1), y / np.where(w > 0, w, 1)
    clear = inside & (xi > 1e-6) & (xi < 0.5 - 1e-6) & (np.abs(yi) < 0.5 - 1e-6)
    far_off = inside & ((xi < -1e-6) | (xi > 0.5 + 1e-6) | (np.abs(yi) > 0.5 + 1e-6))
    assert sub[clear].all() and not sub[far_off].any() and clear.sum() > 10
    # fast classifications are conservative with respect to the exact ones
    s_c = rng.uniform(-15, 15, (2000, 3))
    s_r = rng.uniform(0, 2, 2000)
    fast = isect.frustum_frustum_sphere(vp, s_c, s_r, depth=depth)
    exact = isect.frustum_frustum_sphere_exact(vp, s_c, s_r, depth=depth)
    assert ((fast == exact) | (fast == isect.INTERSECTING)).all()
    lo = rng.uniform(-15, 15, (2000, 3))
    hi = lo + rng.uniform(0, 3, (2000, 3))
    fast = isect.frustum_frustum_aabb(vp, lo, hi, depth=depth)
    exact = isect.frustum_frustum_aabb_exact(vp, lo, hi, depth=depth)
    assert ((fast == exact) | (fast == isect.INTERSECTING)).all()
    assert (exact == isect.INSIDE).any() and (exact == isect.OUTSIDE).any()


def test_frustum_errors():
    with pytest.raises(ValueError, match="view_proj"):
        isect.frustum_frustum_point(np.zeros((4, 4)), [0, 0, 0])
    with pytest.raises(ValueError, match="depth"):
        isect.frustum_frustum_point(np.eye(4), [0, 0, 0], depth="reversed")
    with pytest.raises(ValueError, match="ndc_min"):
        isect.frustum_frustum_point(np.eye(4), [0, 0, 0], ndc_min=[0.5, 0], ndc_max=[0.0, 1])
    with pytest.raises(ValueError, match="ndc_min and ndc_max"):
        isect.frustum_frustum_point(np.eye(4), [0, 0, 0], ndc_min=[0.5, 0])
    with pytest.raises(ValueError, match="ndc_max"):
        isect.frustum_frustum_point(np.eye(4), [0, 0, 0], ndc_min=[0, 0], ndc_max=[np.nan, 1])


# --- rays ----------------------------------------------------------------------------------------


def rays(rng, n, aimed_at=None, spread=4):
    """Grid rays; with ``aimed_at`` (n, 3) points, half the rays pass exactly through them (so
    grazing, edge and vertex hits are frequent)."""
    r = gen_group("ray", rng, n, 7)
    if aimed_at is not None:
        k = np.arange(n) % 2 == 0
        r["d"][k] = aimed_at[k] - r["o"][k]
        zero = ~r["d"].any(axis=1)
        r["d"][zero] = [STEP, 0, 0]
    return r


def cmp_t(got_hit, got_t, ref, dtype, bound_rel, never_late=False):
    """Hits equal the reference; t within a relative bound of the exact value (and, for the
    certified methods, never after it)."""
    assert got_hit.tolist() == [x is not None for x in ref]
    for h, t, r in zip(got_hit, got_t, ref):
        if h:
            assert abs(Q(float(t)) - r) <= Q(bound_rel) * max(1, abs(r)), (t, float(r))
            if never_late:
                assert Q(float(t)) <= r, (t, float(r))


@pytest.mark.parametrize("dtype", DTYPES)
def test_ray_sphere_against_reference(dtype):
    rng = rng_for("ray_sphere")
    s = gen_group("sphere", rng, N, 7)
    # half the rays aim at a point on the sphere's surface: tangent and touching hits
    surf = s["c"] + np.c_[s["r"], np.zeros(N), np.zeros(N)]
    r = rays(rng, N, surf)
    ref = [refs.ray_sphere(r["o"][i], r["d"][i], r["t0"][i], r["t1"][i], s["c"][i], s["r"][i]) for i in range(N)]
    args = cast(dtype, r["o"], r["d"], s["c"], s["r"], r["t0"], r["t1"])
    assert isect.ray_sphere_intersects_exact(*args).tolist() == ref
    eps = np.finfo(dtype).eps
    for f in (isect.ray_sphere_algebraic, isect.ray_sphere_geometric):
        hit, t = f(*args)
        assert hit.tolist() == ref, f.__name__
        # t: at the clamped exact entry (tangency costs ~sqrt(eps))
        for i in np.flatnonzero(hit):
            assert r["t0"][i] <= t[i] <= r["t1"][i]
            p = r["o"][i] + t[i] * r["d"][i]
            dist = np.linalg.norm(p - s["c"][i])
            assert dist <= s["r"][i] + 1e3 * np.sqrt(eps) * (1 + np.abs(r["o"][i]).max() + np.abs(s["c"][i]).max())
    hit, t0, t1 = isect.ray_sphere_algebraic_interval(*args)
    assert hit.tolist() == ref
    assert (t0[hit] <= t1[hit]).all()
    assert np.array_equal(t0, isect.ray_sphere_algebraic(*args)[1], equal_nan=True)
    assert any(ref) and not all(ref)


@pytest.mark.parametrize("dtype", DTYPES)
def test_ray_box_against_reference(dtype):
    rng = rng_for("ray_box")
    b = gen_group("box", rng, N, 7)
    corner = np.where(rng.random((N, 3)) < 0.5, b["lo"], b["hi"])  # aim at corners: grazing
    r = rays(rng, N, corner)
    ref = [refs.ray_aabb(r["o"][i], r["d"][i], r["t0"][i], r["t1"][i], b["lo"][i], b["hi"][i]) for i in range(N)]
    args = cast(dtype, r["o"], r["d"], b["lo"], b["hi"], r["t0"], r["t1"])
    refb = [x is not None for x in ref]
    assert isect.ray_box_slabs_exact(*args).tolist() == refb
    eps = float(np.finfo(dtype).eps)
    for f in (isect.ray_box_slabs, isect.ray_box_slope_hit):
        hit, t = f(*args)
        # the decision is exact on grid input (the widening is far below the grid step);
        # t is within 11u |t| of the exact entry and never after it
        cmp_t(hit, t, ref, dtype, 11 * eps, never_late=True)
    assert isect.ray_box_slope(*args).tolist() == refb
    hit, t0, t1 = isect.ray_box_slabs_interval(*args)
    assert hit.tolist() == refb and (t0[hit] <= t1[hit]).all()
    # one ray against every box: the batch driver
    one = [refs.ray_aabb(r["o"][0], r["d"][0], 0.0, np.inf, b["lo"][i], b["hi"][i]) for i in range(N)]
    hit, t = isect.ray_box_slabs(args[0][0], args[1][0], args[2], args[3])
    cmp_t(hit, t, one, dtype, 11 * eps, never_late=True)
    assert any(refb) and not all(refb)


@pytest.mark.parametrize("dtype", DTYPES)
def test_ray_obb_kdop_polyhedron_against_reference(dtype):
    rng = rng_for("ray_obb")
    eps = float(np.finfo(dtype).eps)
    o = gen_group("obb", rng, N, 7)
    r = rays(rng, N, o["c"] + (o["ax"] * o["h"][:, :, None]).sum(1))  # aim at a corner
    ref = [refs.ray_obb_signed_perm(r["o"][i], r["d"][i], r["t0"][i], r["t1"][i], o["c"][i], o["ax"][i], o["h"][i])
           for i in range(N)]
    oargs = cast(dtype, r["o"], r["d"], o["c"], o["ax"], o["h"], r["t0"], r["t1"])
    hit, t = isect.ray_box_slabs_obb(*oargs)
    cmp_t(hit, t, ref, dtype, 500 * eps, never_late=True)
    hit2, lo_, hi_ = isect.ray_box_slabs_obb_interval(*oargs)
    assert (hit2 == hit).all() and np.array_equal(lo_, t, equal_nan=True) and (hi_[hit] >= lo_[hit]).all()
    for slabs in (3, 7, 9, 13):
        k = gen_group("kdop", rng, N, slabs)
        nrm = kdop_normals(slabs)
        r = rays(rng, N)
        ref = [refs.ray_kdop(r["o"][i], r["d"][i], r["t0"][i], r["t1"][i], nrm, k["lo"][i], k["hi"][i])
               for i in range(N)]
        args = cast(dtype, r["o"], r["d"], k["lo"], k["hi"], r["t0"], r["t1"])
        hit, t = isect.ray_box_kdop(*args)
        cmp_t(hit, t, ref, dtype, 500 * eps, never_late=True)
        hit2, a, b2 = isect.ray_box_kdop_interval(*args)
        assert (hit2 == hit).all() and np.array_equal(a, t, equal_nan=True)
        assert any(x is not None for x in ref)
    from cases import OCTA_D, OCTA_N

    r = rays(rng, N, np.tile([0.0, 0.0, 1.5], (N, 1)))  # aim at a vertex
    ref = [refs.ray_polyhedron(r["o"][i], r["d"][i], r["t0"][i], r["t1"][i], OCTA_N, OCTA_D) for i in range(N)]
    pargs = cast(dtype, r["o"], r["d"], OCTA_N, OCTA_D, r["t0"], r["t1"])
    hit, t = isect.ray_box_convex_polyhedron(*pargs)
    cmp_t(hit, t, ref, dtype, 500 * eps, never_late=True)
    hit2, lo_, hi_ = isect.ray_box_convex_polyhedron_interval(*pargs)
    assert (hit2 == hit).all() and np.array_equal(lo_, t, equal_nan=True) and (hi_[hit] >= lo_[hit]).all()
    assert any(x is not None for x in ref)


@pytest.mark.parametrize("dtype", DTYPES)
def test_ray_triangle_against_reference(dtype):
    rng = rng_for("ray_triangle")
    tri = grid(rng, (N, 3, 3), -4, 4)
    # aim at vertices and edge midpoints (exact on the grid), and lay some rays in the plane
    w = rng.integers(0, 3, N)
    target = np.where((np.arange(N) % 4 == 0)[:, None], tri[np.arange(N), w],
                      (tri[np.arange(N), w] + tri[np.arange(N), (w + 1) % 3]) / 2)
    r = rays(rng, N, target)
    inplane = np.arange(N) % 7 == 3
    r["o"][inplane] = tri[inplane, 0] * 2 - tri[inplane, 1]
    r["d"][inplane] = tri[inplane, 1] - tri[inplane, 0]
    r["d"][~r["d"].any(axis=1)] = [STEP, 0, 0]
    ref = [refs.ray_triangle(r["o"][i], r["d"][i], r["t0"][i], r["t1"][i], tri[i]) for i in range(N)]
    refc = [refs.ray_triangle(r["o"][i], r["d"][i], r["t0"][i], r["t1"][i], tri[i], culling=True) for i in range(N)]
    args = cast(dtype, r["o"], r["d"], tri, r["t0"], r["t1"])
    eps = float(np.finfo(dtype).eps)
    for f, want in ((isect.ray_triangle_watertight, ref), (isect.ray_triangle_moller_trumbore, ref),
                    (isect.ray_triangle_with_normal, ref), (isect.ray_triangle_moller_trumbore_culling, refc)):
        hit, t, u, v = f(*args)
        assert hit.tolist() == [x is not None for x in want], f.__name__
        for i in np.flatnonzero(hit):
            for got, exact in zip((t[i], u[i], v[i]), want[i]):
                assert abs(got - float(exact)) <= 64 * eps * max(1.0, abs(float(exact))), (f.__name__, i)
    # one ray against every triangle (the batch driver for Möller-Trumbore)
    one = [refs.ray_triangle(r["o"][1], r["d"][1], 0.0, np.inf, tri[i]) for i in range(N)]
    for f in (isect.ray_triangle_moller_trumbore, isect.ray_triangle_watertight):
        hit = f(args[0][1], args[1][1], args[2])[0]
        assert hit.tolist() == [x is not None for x in one]
    assert sum(x is not None for x in ref) > N // 10


def random_outline(rng, m):
    while True:
        v = grid(rng, (m, 2), -6, 6)
        area2 = np.sum(v[:, 0] * np.roll(v[:, 1], -1) - np.roll(v[:, 0], -1) * v[:, 1])
        if area2 != 0:
            return v


@pytest.mark.parametrize("dtype", DTYPES)
def test_ray_polygon_against_reference(dtype):
    rng = rng_for("ray_polygon")
    for m, axis in ((3, 2), (5, 0), (6, 1), (8, 2)):
        v2 = random_outline(rng, m)  # possibly self-intersecting
        c = 0.25 * rng.integers(-4, 5)
        keep = [k for k in range(3) if k != axis]
        v3 = np.zeros((m, 3))
        v3[:, keep[0]], v3[:, keep[1]], v3[:, axis] = v2[:, 0], v2[:, 1], c
        target = np.zeros((N, 3))
        target[:, axis] = c
        target[:, keep] = np.where((np.arange(N) % 3 == 0)[:, None], v2[rng.integers(0, m, N)],
                                   grid(rng, (N, 2), -6, 6))
        r = rays(rng, N, target)
        for f, rule in ((isect.ray_polygon_crossings, "evenodd"), (isect.ray_polygon_winding_number, "nonzero")):
            ref = [refs.ray_axis_polygon(r["o"][i], r["d"][i], r["t0"][i], r["t1"][i], v3, axis, rule)
                   for i in range(N)]
            hit, t = f(*cast(dtype, r["o"], r["d"], v3, r["t0"], r["t1"]))
            cmp_t(hit, t, ref, dtype, 16 * float(np.finfo(dtype).eps))
        pts = np.where((np.arange(N) % 4 == 0)[:, None], v2[rng.integers(0, m, N)], grid(rng, (N, 2), -6, 6))
        P, V = cast(dtype, pts, v2)
        ref = [refs.point_in_polygon_2d(p, v2, "evenodd") for p in pts]
        assert isect.ray_polygon_point_in_polygon_crossings(P, V).tolist() == ref
        wn = isect.ray_polygon_winding_number_2d(P, V)
        qv2 = [(refs.q(a), refs.q(b)) for a, b in v2]
        for i, p in enumerate(pts):
            qp = (refs.q(p[0]), refs.q(p[1]))
            if not refs.on_boundary_2d(qp, qv2):
                assert wn[i] == refs.winding_2d(qp, qv2)


def test_ray_polygon_with_given_plane():
    """A figure whose signed areas cancel (a bow tie) has no Newell normal: give its plane."""
    bow = np.array([[0, 0, 1], [2, 2, 1], [2, 0, 1], [0, 2, 1]], float)
    o = np.array([[0.5, 1.0, 3.0], [1.0, 1.0, 3.0], [1.0, 0.25, 3.0], [0.25, 1.5, 3.0]])
    d = np.array([0.0, 0.0, -1.0])
    with pytest.raises(ValueError, match="vertices"):
        isect.ray_polygon_crossings(o, d, bow)
    hit, t = isect.ray_polygon_crossings(o, d, bow, plane=([0.0, 0.0, 1.0], -1.0))
    # left lobe x < y-ish regions: (0.5, 1) inside the left triangle, (1, 1) the crossing point
    # (on both edges), (1, 0.25) in the bottom gap (outside), (0.25, 1.5) inside the left lobe
    assert hit.tolist() == [True, True, False, True]
    assert np.allclose(t[hit], 2.0)
    with pytest.raises(ValueError, match="vertices"):  # far from the given plane
        isect.ray_polygon_crossings(o, d, bow, plane=([0.0, 0.0, 1.0], 5.0))
    with pytest.raises(ValueError, match="plane"):
        isect.ray_polygon_crossings(o, d, bow, plane=[0.0, 0.0, 1.0])
    with pytest.raises(ValueError, match="plane_normal"):
        isect.ray_polygon_crossings(o, d, bow, plane=([0.0, np.nan, 1.0], -1.0))


@pytest.mark.parametrize("dtype", DTYPES)
def test_triangle_is_degenerate_against_reference(dtype):
    rng = rng_for("degenerate")
    t = grid(rng, (N, 3, 3), -2, 2)
    t[::3, 2] = 2 * t[::3, 1] - t[::3, 0]  # collinear by construction
    ref = [refs.tri_degenerate(x) for x in t]
    assert isect.triangle_is_degenerate(t.astype(dtype)).tolist() == ref
    assert sum(ref) >= N // 3
