"""The table of every public function: its arguments (grouped into shapes), how to make valid
grid inputs for them, how to break each one, and what comes back. The generic tests in
test_api.py run over this table."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Dict, List, Optional, Tuple

import numpy as np

import isect

STEP = 0.25  # grid coordinates k/4: exact in float32 and float64, touching is frequent


def grid(rng, shape, lo=-8, hi=8):
    return rng.integers(lo, hi + 1, size=shape).astype(np.float64) * STEP


def nonzero_rows(rng, n, lo=-4, hi=4):
    v = grid(rng, (n, 3), lo, hi)
    zero = ~v.any(axis=1)
    v[zero] = [STEP, 0.0, 0.0]
    return v


def signed_perms(rng, n):
    out = np.zeros((n, 3, 3))
    for i in range(n):
        p = rng.permutation(3)
        out[i, np.arange(3), p] = rng.choice([-1.0, 1.0], 3)
    return out


def kdop_normals(slabs: int) -> np.ndarray:
    axes = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
    diag = [[1, 1, 1], [1, 1, -1], [1, -1, 1], [1, -1, -1]]
    edge = [[1, 1, 0], [1, -1, 0], [1, 0, 1], [1, 0, -1], [0, 1, 1], [0, 1, -1]]
    return np.array({3: axes, 7: axes + diag, 9: axes + edge, 13: axes + diag + edge}[slabs], float)


def ortho(lo, hi, depth="zero_to_one"):
    """The orthographic view-projection matrix (math convention) of the box [lo, hi]; with
    power-of-two extents every entry and every plane derived from it is exact."""
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    w = hi - lo
    m = np.zeros((4, 4))
    m[0, 0], m[0, 3] = 2 / w[0], -(hi[0] + lo[0]) / w[0]
    m[1, 1], m[1, 3] = 2 / w[1], -(hi[1] + lo[1]) / w[1]
    if depth == "zero_to_one":
        m[2, 2], m[2, 3] = 1 / w[2], -lo[2] / w[2]
    else:
        m[2, 2], m[2, 3] = 2 / w[2], -(hi[2] + lo[2]) / w[2]
    m[3, 3] = 1.0
    return m


def ortho_boxes(rng, n):
    lo = grid(rng, (n, 3), -8, 0)
    w = np.array([1.0, 2.0, 4.0])[rng.integers(0, 3, size=(n, 3))]
    return lo, lo + w


# The octahedron |x| + |y| + |z| <= 3/2 as half-spaces n.x + d <= 0.
OCTA_N = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)], float)
OCTA_D = np.full(8, -1.5)
POLY3 = np.array([[-1, -1, 0.25], [1, -1, 0.25], [1, 0, 0.25], [0, 0, 0.25], [0, 1, 0.25], [-1, 1, 0.25]])
POLY2 = np.array([[-1, -1], [1, -1], [1, 0], [0, 0], [0, 1], [-1, 1]], float)


def gen_group(kind: str, rng, n: int, slabs: int) -> Dict[str, np.ndarray]:
    """Valid inputs of one shape group, N rows of grid values."""
    if kind == "ray":
        t0 = np.where(rng.random(n) < 0.7, 0.0, grid(rng, n))
        t1 = np.where(rng.random(n) < 0.6, np.inf, t0 + grid(rng, n, 0, 16))
        return {"o": grid(rng, (n, 3)), "d": nonzero_rows(rng, n), "t0": t0, "t1": t1}
    if kind == "sphere":
        return {"c": grid(rng, (n, 3)), "r": grid(rng, n, 0, 6)}
    if kind == "box":
        lo = grid(rng, (n, 3))
        return {"lo": lo, "hi": lo + grid(rng, (n, 3), 0, 6)}
    if kind == "obb":
        return {"c": grid(rng, (n, 3)), "ax": signed_perms(rng, n), "h": grid(rng, (n, 3), 0, 6)}
    if kind == "tri":
        return {"t": grid(rng, (n, 3, 3))}
    if kind == "plane":
        return {"n": nonzero_rows(rng, n), "d": grid(rng, n)}
    if kind == "kdop":
        pts = grid(rng, (n, 4, 3), -4, 4)
        proj = pts @ kdop_normals(slabs).T
        return {"lo": proj.min(axis=1), "hi": proj.max(axis=1)}
    if kind == "vec":
        return {"v": grid(rng, (n, 3))}
    if kind == "planar":
        return {"p": grid(rng, (n, 2), -6, 6)}
    if kind == "ch":
        return {"c": grid(rng, (n, 3)), "h": grid(rng, (n, 3), 0, 6)}
    if kind == "mat":
        lo, hi = ortho_boxes(rng, n)
        return {"m": np.stack([ortho(a, b) for a, b in zip(lo, hi)]) if n else np.zeros((0, 4, 4))}
    if kind == "polygon":
        return {"v": POLY3.copy()}
    if kind == "outline":
        return {"v": POLY2.copy()}
    if kind == "polyhedron":
        return {"n": OCTA_N.copy(), "d": OCTA_D.copy()}
    raise KeyError(kind)


FIXED = {"polygon", "outline", "polyhedron"}  # one shape for every row: not broadcast, not sliced


@dataclass
class Arg:
    name: str
    group: str  # e.g. "sphere", "sphere2"
    role: str

    @property
    def kind(self) -> str:
        return self.group.rstrip("0123456789")


@dataclass
class Spec:
    name: str
    args: List[Arg]
    out: str  # hit, interval, tri, bool, class, int, tt, frustum
    fn: Callable = None  # type: ignore[assignment]

    def __post_init__(self):
        self.fn = getattr(isect, self.name)

    @property
    def groups(self) -> List[str]:
        seen: List[str] = []
        for a in self.args:
            if a.group not in seen:
                seen.append(a.group)
        return seen

    def make(self, rng, n: int, slabs: int = 7) -> Dict[str, np.ndarray]:
        vals: Dict[str, np.ndarray] = {}
        for g in self.groups:
            kind = g.rstrip("0123456789")
            got = gen_group(kind, rng, n, slabs)
            for a in self.args:
                if a.group == g:
                    vals[a.name] = got[a.role]
        return vals

    def call(self, vals: Dict[str, np.ndarray], dtype=None):
        xs = [vals[a.name] if dtype is None else np.asarray(vals[a.name], dtype) for a in self.args]
        return as_tuple(self.fn(*xs))

    def arg(self, name: str) -> Arg:
        return next(a for a in self.args if a.name == name)


def as_tuple(out) -> Tuple[np.ndarray, ...]:
    return tuple(out) if isinstance(out, tuple) else (out,)


def _s(sig: str) -> List[Arg]:
    out = []
    for item in sig.split():
        name, rest = item.split(":")
        group, role = rest.split(".")
        out.append(Arg(name, group, role))
    return out


RAY_PRE = "origins:ray.o dirs:ray.d"
RAY_POST = "t_min:ray.t0 t_max:ray.t1"
SPH = "centers:sphere.c radii:sphere.r"
BOX = "box_min:box.lo box_max:box.hi"
OBB = "centers:obb.c axes:obb.ax halves:obb.h"
PLANE = "normals:plane.n d:plane.d"

KDOP = "kdop_min:kdop.lo kdop_max:kdop.hi"
POLYH = "normals:polyhedron.n d:polyhedron.d"

TABLE: List[Tuple[str, str, str]] = [
    ("triangle_is_degenerate", "tris:tri.t", "bool"),
    ("ray_sphere_algebraic", f"{RAY_PRE} {SPH} {RAY_POST}", "hit"),
    ("ray_sphere_algebraic_interval", f"{RAY_PRE} {SPH} {RAY_POST}", "interval"),
    ("ray_sphere_geometric", f"{RAY_PRE} {SPH} {RAY_POST}", "hit"),
    ("ray_sphere_intersects_exact", f"{RAY_PRE} {SPH} {RAY_POST}", "bool"),
    ("ray_box_slabs", f"{RAY_PRE} {BOX} {RAY_POST}", "hit"),
    ("ray_box_slabs_interval", f"{RAY_PRE} {BOX} {RAY_POST}", "interval"),
    ("ray_box_slabs_exact", f"{RAY_PRE} {BOX} {RAY_POST}", "bool"),
    ("ray_box_slope", f"{RAY_PRE} {BOX} {RAY_POST}", "bool"),
    ("ray_box_slope_hit", f"{RAY_PRE} {BOX} {RAY_POST}", "hit"),
    ("ray_box_slabs_obb", f"{RAY_PRE} {OBB} {RAY_POST}", "hit"),
    ("ray_box_slabs_obb_interval", f"{RAY_PRE} {OBB} {RAY_POST}", "interval"),
    ("ray_box_kdop", f"{RAY_PRE} {KDOP} {RAY_POST}", "hit"),
    ("ray_box_kdop_interval", f"{RAY_PRE} {KDOP} {RAY_POST}", "interval"),
    ("ray_box_convex_polyhedron", f"{RAY_PRE} {POLYH} {RAY_POST}", "hit"),
    ("ray_box_convex_polyhedron_interval", f"{RAY_PRE} {POLYH} {RAY_POST}", "interval"),
    ("ray_triangle_moller_trumbore", f"{RAY_PRE} tris:tri.t {RAY_POST}", "tri"),
    ("ray_triangle_moller_trumbore_culling", f"{RAY_PRE} tris:tri.t {RAY_POST}", "tri"),
    ("ray_triangle_with_normal", f"{RAY_PRE} tris:tri.t {RAY_POST}", "tri"),
    ("ray_triangle_watertight", f"{RAY_PRE} tris:tri.t {RAY_POST}", "tri"),
    ("ray_polygon_crossings", f"{RAY_PRE} vertices:polygon.v {RAY_POST}", "hit"),
    ("ray_polygon_winding_number", f"{RAY_PRE} vertices:polygon.v {RAY_POST}", "hit"),
    ("ray_polygon_point_in_polygon_crossings", "points:planar.p vertices:outline.v", "bool"),
    ("ray_polygon_winding_number_2d", "points:planar.p vertices:outline.v", "int"),
    ("plane_box_plane_aabb", f"{PLANE} {BOX}", "class"),
    ("plane_box_plane_aabb_exact", f"{PLANE} {BOX}", "class"),
    ("plane_box_plane_obb", f"{PLANE} {OBB}", "class"),
    ("plane_box_plane_obb_exact", f"{PLANE} {OBB}", "class"),
    ("plane_box_plane_sphere", f"{PLANE} {SPH}", "class"),
    ("plane_box_plane_sphere_exact", f"{PLANE} {SPH}", "class"),
    ("triangle_box_sat", f"tris:tri.t {BOX}", "bool"),
    ("triangle_box_sat_exact", f"tris:tri.t {BOX}", "bool"),
    ("triangle_triangle_guigue_devillers", "a:tri.t b:tri2.t", "bool"),
    ("triangle_triangle_moller", "a:tri.t b:tri2.t", "bool"),
    ("triangle_triangle_intersection", "a:tri.t b:tri2.t", "tt"),
    ("sphere_sphere_overlap", "a_centers:sphere.c a_radii:sphere.r b_centers:sphere2.c b_radii:sphere2.r", "bool"),
    ("sphere_sphere_overlap_exact", "a_centers:sphere.c a_radii:sphere.r b_centers:sphere2.c b_radii:sphere2.r", "bool"),
    ("sphere_box_arvo", f"{SPH} {BOX}", "bool"),
    ("sphere_box_quick_reject", f"{SPH} {BOX}", "bool"),
    ("sphere_box_branchless", f"{SPH} {BOX}", "bool"),
    ("sphere_box_sphere_aabb_exact", f"{SPH} {BOX}", "bool"),
    ("sphere_box_sphere_obb", f"{SPH} box_centers:obb.c box_axes:obb.ax box_halves:obb.h", "bool"),
    ("sphere_box_sphere_obb_exact", f"{SPH} box_centers:obb.c box_axes:obb.ax box_halves:obb.h", "bool"),
    ("aabb_aabb_overlap", "a_min:box.lo a_max:box.hi b_min:box2.lo b_max:box2.hi", "bool"),
    ("aabb_aabb_overlap_center_half", "a_centers:ch.c a_halves:ch.h b_centers:ch2.c b_halves:ch2.h", "bool"),
    ("kdop_kdop_overlap", "a_min:kdop.lo a_max:kdop.hi b_min:kdop2.lo b_max:kdop2.hi", "bool"),
    ("kdop_kdop_overlap_translated", "a_min:kdop.lo a_max:kdop.hi b_min:kdop2.lo b_max:kdop2.hi offsets:vec.v", "bool"),
    (
        "kdop_kdop_overlap_translated_exact",
        "a_min:kdop.lo a_max:kdop.hi b_min:kdop2.lo b_max:kdop2.hi offsets:vec.v",
        "bool",
    ),
    ("obb_obb_sat", "a_centers:obb.c a_axes:obb.ax a_halves:obb.h b_centers:obb2.c b_axes:obb2.ax b_halves:obb2.h", "bool"),
    (
        "obb_obb_sat_exact",
        "a_centers:obb.c a_axes:obb.ax a_halves:obb.h b_centers:obb2.c b_axes:obb2.ax b_halves:obb2.h",
        "bool",
    ),
    ("frustum_frustum_sphere", f"view_proj:mat.m {SPH}", "class"),
    ("frustum_frustum_sphere_exact", f"view_proj:mat.m {SPH}", "class"),
    ("frustum_frustum_aabb", f"view_proj:mat.m {BOX}", "class"),
    ("frustum_frustum_aabb_exact", f"view_proj:mat.m {BOX}", "class"),
    ("frustum_frustum_obb", f"view_proj:mat.m {OBB}", "class"),
    ("frustum_frustum_obb_exact", f"view_proj:mat.m {OBB}", "class"),
    ("frustum_frustum_point", "view_proj:mat.m points:vec.v", "bool"),
    ("frustum_from_view_projection", "view_proj:mat.m", "frustum"),
]

SPECS: List[Spec] = [Spec(name, _s(sig), out) for name, sig, out in TABLE if hasattr(isect, name)]
BY_NAME = {s.name: s for s in SPECS}

# Functions present in isect but missing from the table fail test_table_is_complete.
# Bounding volumes and meshes (one point set in, one object out): tested in test_bounds.py and
# test_load.py.
BOUND_FUNCTIONS = {
    "load",
    "aabb",
    "kdop",
    "bounding_sphere",
    "convex_hull",
    "obb",
    "volume",
    "area",
    "mean_width",
    "hit_probability",
}

NOT_IN_TABLE = BOUND_FUNCTIONS | {  # shape objects: tested in test_sat.py
    "sat_overlap",
    "sat_overlap_exact",
    "sat_separating_axis",
    "sat_separated_on_axis",
    "sat_overlap_cached",
    "sat_cache",
    "batch_backend",
}

ROW_SHAPE = {
    ("ray", "o"): (3,), ("ray", "d"): (3,), ("ray", "t0"): (), ("ray", "t1"): (),
    ("sphere", "c"): (3,), ("sphere", "r"): (),
    ("box", "lo"): (3,), ("box", "hi"): (3,),
    ("obb", "c"): (3,), ("obb", "ax"): (3, 3), ("obb", "h"): (3,),
    ("tri", "t"): (3, 3), ("plane", "n"): (3,), ("plane", "d"): (),
    ("vec", "v"): (3,), ("planar", "p"): (2,), ("ch", "c"): (3,), ("ch", "h"): (3,),
    ("mat", "m"): (4, 4),
}


def row_shape(a: Arg, slabs: int = 7) -> Optional[Tuple[int, ...]]:
    if a.kind == "kdop":
        return (slabs,)
    return ROW_SHAPE.get((a.kind, a.role))


def mutations(spec: Spec, a: Arg, vals: Dict[str, np.ndarray]):
    """Invalid versions of argument ``a`` (row 2 broken): yields (label, new vals, regex the
    ValueError must match). Every message must name the argument."""
    import re

    name = re.escape(a.name)
    x = np.asarray(vals[a.name], float)

    def with_(y, **other):
        v = dict(vals)
        v[a.name] = y
        v.update(other)
        return v

    # wrong shape: one more value per row (or per vertex)
    if a.kind not in FIXED and row_shape(a) == ():
        yield "shape", with_(np.stack([x, x], axis=-1)), name
    elif x.ndim >= 1:
        yield "shape", with_(np.concatenate([x, x[..., :1]], axis=-1)), name
    else:
        yield "shape", with_(np.zeros((2, 2))), name
    yield "int32", with_(x.astype(np.int32)), name + ".*dtype"
    yield "complex", with_(x.astype(np.complex128)), name + ".*dtype"
    if x.ndim >= 1 and x.shape[0] > 2:
        for label, bad in (("nan", np.nan), ("inf", np.inf)):
            if label == "inf" and a.kind == "ray" and a.role in ("t0", "t1"):
                continue
            y = x.copy()
            y[2] = bad if y.ndim == 1 else np.full(y.shape[1:], bad)
            yield label, with_(y), name
    if x.ndim >= 1 and x.shape[0] > 2:
        y = x.copy()
        if (a.kind, a.role) in (("ray", "d"), ("plane", "n"), ("polyhedron", "n")):
            y[2] = 0.0
            yield "zero", with_(y), name + ".*zero"
        if (a.kind, a.role) in (("sphere", "r"),):
            y[2] = -STEP
            yield "negative", with_(y), name + ".*negative"
        if (a.kind, a.role) in (("obb", "h"), ("ch", "h")):
            y[2, 1] = -STEP
            yield "negative", with_(y), name + ".*negative"
        if (a.kind, a.role) in (("box", "lo"), ("kdop", "lo")):
            hi = next(b.name for b in spec.args if b.group == a.group and b.role == "hi")
            y[2] = np.asarray(vals[hi], float)[2] + 1.0
            yield "inverted", with_(y), name
        if (a.kind, a.role) == ("obb", "ax"):
            y[2] = y[2] * 2.0
            yield "not orthonormal", with_(y), name + ".*orthonormal"
        if (a.kind, a.role) == ("mat", "m"):
            y[2] = 0.0
            yield "singular", with_(y), name
        if (a.kind, a.role) == ("ray", "t0"):
            t1n = next(b.name for b in spec.args if b.group == a.group and b.role == "t1")
            t1 = np.asarray(vals[t1n], float).copy()
            t1[2] = 1.0
            y[2] = 2.0
            yield "t_min > t_max", with_(y, **{t1n: t1}), "t_min > t_max"
    first_kdop = next((b for b in spec.args if b.kind == "kdop"), None)
    if first_kdop is a:
        hi = next(b.name for b in spec.args if b.group == a.group and b.role == "hi")
        yield "width", with_(x[:, :4], **{hi: np.asarray(vals[hi])[:, :4]}), name + ".*slabs"
    if a.kind == "polygon":
        y = x.copy()
        y[:, 1] = 0.0
        y[:, 0] = np.arange(len(y))
        yield "collinear", with_(y), name
