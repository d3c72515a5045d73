"""Bounding volumes of point sets and meshes (RTR4 §22.3) and their measures (§22.4).

Each construction takes ``points``: an ``(N, 3)`` float32 or float64 array (computed in that
precision's Rust twin; lists are read as float64), or a mesh, meaning an ``isect.Mesh`` or any
object with ``vertices`` and ``faces`` attributes (a ``trimesh.Trimesh``, ...), of which only
the vertices some face uses are bounded. It returns a small frozen object whose NumPy fields
are read-only and have the dtype of the computation, with ``.volume``, ``.area`` and
``.mean_width``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, NamedTuple, Tuple, Union

import numpy as np

from . import _isect
from ._mesh import Mesh, _faces, referenced_vertices
from ._prep import _one

__all__ = [
    "Aabb",
    "Kdop",
    "Sphere",
    "Hull",
    "Obb",
    "HitProbability",
    "BoundingVolume",
    "SPHERE_METHODS",
    "OBB_METHODS",
    "KDOP_KS",
    "aabb",
    "kdop",
    "bounding_sphere",
    "convex_hull",
    "obb",
    "volume",
    "area",
    "mean_width",
    "hit_probability",
]

SPHERE_METHODS: Tuple[str, ...] = ("aabb", "two_pass", "ritter", "epos6", "epos14", "epos26", "welzl", "fast")
OBB_METHODS: Tuple[str, ...] = ("pca", "pca_hull", "dito14", "dito26", "fast", "tight")
KDOP_KS: Tuple[int, ...] = (6, 14, 18, 26)

_POINTS = (
    "points : (N, 3) array, or a mesh\n"
    "    float32 or float64 points (computed in that precision; lists are read as float64),\n"
    "    finite, N >= 1. A mesh is an ``isect.Mesh`` or any object with ``vertices`` and\n"
    "    ``faces`` attributes (e.g. ``trimesh.Trimesh``): only the vertices some face uses are\n"
    "    bounded, in the dtype of its vertex array."
)
_ERRORS = (
    "Errors: a wrong shape or dtype, an empty point set, a NaN or infinite coordinate, or a\n"
    "mesh whose faces are not valid indices raise ``ValueError`` naming ``points`` (and the\n"
    "row). From 4096 points on, the GIL is released while the construction runs\n"
    "(single-threaded); smaller sets are bounded in a few microseconds holding it."
)


def _as_points(points: Any) -> np.ndarray:
    """The point array a construction bounds: a C-contiguous, aligned (N, 3) float32/float64
    array. The native constructions read such an array in place and call this only for any
    other argument (a mesh, a list, a strided or misaligned array, a wrong dtype, which raises
    ``ValueError`` naming ``points``)."""
    if isinstance(points, Mesh):
        return points._referenced()
    if not isinstance(points, np.ndarray) and hasattr(points, "vertices") and hasattr(points, "faces"):
        v = np.asarray(points.vertices)
        if v.dtype not in (np.float32, np.float64):
            if v.dtype.kind in "iu":
                v = v.astype(np.float64)
            else:
                raise ValueError(f"points: the mesh's vertices have dtype {v.dtype}; expected float32 or float64")
        if v.ndim != 2 or v.shape[1] != 3:
            raise ValueError(f"points: the mesh's vertices have shape {v.shape}; expected (V, 3)")
        f = _faces(points.faces, "points: the mesh's faces")
        if f.size and int(f.max()) >= len(v):
            raise ValueError(
                f"points: the mesh's faces use vertex {int(f.max())}, but it has {len(v)} vertices"
            )
        if f.size == 0:
            raise ValueError("points: the mesh has no faces, so no referenced vertex to bound")
        return referenced_vertices(v, f)
    a = _one(points, "points")
    if not (a.flags.c_contiguous and a.flags.aligned):
        a = np.array(a, order="C", copy=True)
    return a


class BoundingVolume:
    """Base of the result objects: the measures of RTR4 §22.4 as properties."""

    __slots__ = ()
    _kind = ""

    def _args(self) -> Tuple[Any, ...]:
        raise NotImplementedError

    def _measures(self) -> Tuple[float, float, float]:
        # float64 aabb/sphere/obb/kdop: read natively; the rest widened here first.
        r = _isect.bound_measures_of(self)
        if r is not None:
            return r
        v, a, w = _isect.bound_measures(*_widen(self))
        return float(v), float(a), float(w)

    @property
    def volume(self) -> float:
        """The volume (zero for a flat body); see :func:`isect.volume`."""
        return self._measures()[0]

    @property
    def area(self) -> float:
        """The surface area (both sides of a flat body); see :func:`isect.area`."""
        return self._measures()[1]

    @property
    def mean_width(self) -> float:
        """The mean width (mean extent over all directions); see :func:`isect.mean_width`."""
        return self._measures()[2]


@dataclass(frozen=True, eq=False)
class Aabb(BoundingVolume):
    """An axis-aligned box: ``min (3,)``, ``max (3,)`` corners (closed)."""

    min: np.ndarray
    max: np.ndarray
    _kind = "aabb"

    def _args(self) -> Tuple[Any, ...]:
        return (self.min, self.max)

    @property
    def center(self) -> np.ndarray:
        """``(min + max) / 2``."""
        return (self.min + self.max) / 2

    @property
    def half_extents(self) -> np.ndarray:
        """``(max - min) / 2``."""
        return (self.max - self.min) / 2


def _kdop_normals(k: int) -> np.ndarray:
    axes = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
    diag = [[1, 1, 1], [1, 1, -1], [1, -1, 1], [1, -1, -1]]
    edges = [[1, 1, 0], [1, -1, 0], [1, 0, 1], [1, 0, -1], [0, 1, 1], [0, 1, -1]]
    rows = {6: axes, 14: axes + diag, 18: axes + edges, 26: axes + diag + edges}[k]
    return np.array(rows, dtype=np.int8)


@dataclass(frozen=True, eq=False)
class Kdop(BoundingVolume):
    """A k-DOP: for each of its K/2 fixed integer normals (``normals``, the library's
    ``geom::Kdop::normal``), the slab ``min[i] <= normals[i] . x <= max[i]``; and for each
    slab the index (into the bounded points) of a point on each of its two planes."""

    k: int
    min: np.ndarray
    max: np.ndarray
    min_index: np.ndarray
    max_index: np.ndarray
    _kind = "kdop"

    def _args(self) -> Tuple[Any, ...]:
        return (self.min, self.max)

    @property
    def normals(self) -> np.ndarray:
        """The K/2 slab normals, ``(K/2, 3) int8``, not normalized."""
        return _kdop_normals(self.k)


@dataclass(frozen=True, eq=False)
class Sphere(BoundingVolume):
    """A closed ball: ``center (3,)`` and ``radius`` (a NumPy scalar of the dtype)."""

    center: np.ndarray
    radius: np.floating
    method: str = ""
    _kind = "sphere"

    def _args(self) -> Tuple[Any, ...]:
        return (self.center, np.asarray([self.radius], dtype=self.center.dtype))


@dataclass(frozen=True, eq=False)
class Hull(BoundingVolume):
    """A convex hull: ``dim`` (3 solid, 2 flat polygon, 1 segment, 0 one point),
    ``vertices (M, 3)`` (extreme input points only; in order around the polygon when
    ``dim == 2``), ``faces (F, 3) uint32`` indexing ``vertices`` (counter-clockwise seen from
    outside; a fan when ``dim == 2``; empty below), ``planes (P, 4)`` as ``(nx, ny, nz, d)``
    with ``n . x + d = 0``, unit ``n`` pointing outside (one per face; the supporting plane
    when ``dim == 2``), and ``input_index (M,) uint32``, the bounded point each vertex is
    (the smallest index among duplicates)."""

    dim: int
    vertices: np.ndarray
    faces: np.ndarray
    planes: np.ndarray
    input_index: np.ndarray
    _kind = "hull"

    def _args(self) -> Tuple[Any, ...]:
        return (self.dim, self.vertices, self.faces, self.planes, self.input_index)

    def edges(self) -> np.ndarray:
        """The unique edges of ``faces`` as sorted vertex-index pairs, ``(E, 2) uint32``."""
        f = self.faces.astype(np.int64)
        if len(f) == 0:
            if self.dim == 1 and len(self.vertices) == 2:
                return np.array([[0, 1]], dtype=np.uint32)
            return np.zeros((0, 2), dtype=np.uint32)
        e = np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]])
        e.sort(axis=1)
        return np.unique(e, axis=0).astype(np.uint32)


@dataclass(frozen=True, eq=False)
class Obb(BoundingVolume):
    """An oriented box: ``center (3,)``, ``axes (3, 3)`` with ``axes[k]`` the k-th unit axis
    (orthonormal), ``half (3,)`` the half-length along each axis (zero for a flat box)."""

    center: np.ndarray
    axes: np.ndarray
    half: np.ndarray
    method: str = ""
    _kind = "obb"

    def _args(self) -> Tuple[Any, ...]:
        return (self.center, self.axes, self.half)

    def corners(self) -> np.ndarray:
        """The eight corners, ``(8, 3)``: corner ``i`` takes ``+half[k]`` along axis k when
        bit k of i is set, else ``-half[k]``."""
        s = np.array([[1 if i >> k & 1 else -1 for k in range(3)] for i in range(8)], dtype=self.half.dtype)
        return self.center + (s * self.half) @ self.axes


class HitProbability(NamedTuple):
    """Relative hit probabilities of a convex body inside another (RTR4 §22.4): of a random
    point (volume ratio), line or ray (surface-area ratio, Cauchy–Crofton) and plane
    (mean-width ratio) that meets the outer body, the fraction that also meets the inner."""

    point: float
    ray: float
    plane: float


BV = Union[Aabb, Kdop, Sphere, Hull, Obb]


def _doc(summary: str, args: str, returns: str, exact: str, rust: str) -> str:
    return "\n".join(
        [summary, "", "Parameters", "----------", _POINTS, args, "", "Returns", "-------", returns, "",
         "Exactness", "---------", exact, "", "Rust", "----", rust, "", _ERRORS]
    ).replace("\n\n\n", "\n\n")


def aabb(points: Any) -> Aabb:
    return _isect.bound_aabb(points)


aabb.__doc__ = _doc(
    "The axis-aligned bounding box of a point set (RTR4 §22.3.1).", "",
    "Aabb\n    ``min``, ``max`` of the points' dtype.",
    "Exact: ``min``/``max`` are the smallest and largest stored coordinates, so every point is\n"
    "inside in exact arithmetic and the box is the tightest one.",
    "``isect::{f32,f64}::bound::aabb::aabb``",
)


def kdop(points: Any, k: int = 14) -> Kdop:
    if type(k) is int:  # the common case, without the isinstance chain
        kk = k if -1 < k < 64 else -1
    else:
        kk = int(k) if isinstance(k, (int, np.integer)) and not isinstance(k, bool) and -1 < k < 64 else -1
    return _isect.bound_kdop(points, kk, k)


kdop.__doc__ = _doc(
    "The k-DOP of a point set, with the extremal point of each slab plane (RTR4 §22.3.1).",
    "k : {6, 14, 18, 26}, default 14\n"
    "    The number of planes: axes (6), plus cube diagonals (14), plus edge directions (18:\n"
    "    axes and edges; 26: all). Another value raises ValueError naming ``k``.",
    "Kdop\n    ``min``, ``max`` ``(K/2,)`` of the points' dtype; ``min_index``, ``max_index``\n"
    "    ``(K/2,) uint32`` rows of the bounded points on each plane (for a mesh, rows of\n"
    "    ``mesh.referenced_vertices()``); ``normals``.",
    "Containment exact: the slab ends are the extreme projections rounded outward, so every\n"
    "point lies in every slab in exact arithmetic (ends may be looser than exact by an ulp).",
    "``isect::{f32,f64}::bound::aabb::kdop::<K/2>``",
)


def bounding_sphere(points: Any, method: str = "fast") -> Sphere:
    return _isect.bound_sphere(points, method)


bounding_sphere.__doc__ = _doc(
    "A bounding sphere of a point set (RTR4 §22.3.2).",
    "method : str, default 'fast'\n"
    "    ``'aabb'`` (centre and half-diagonal of the AABB), ``'two_pass'`` (AABB centre, then\n"
    "    the farthest point), ``'ritter'`` (Ritter's extremal pair and growth pass),\n"
    "    ``'epos6'``, ``'epos14'``, ``'epos26'`` (Larsson's extremal points on 3/7/13\n"
    "    directions), ``'welzl'`` (the minimal enclosing sphere) or ``'fast'`` (the library's\n"
    "    documented default linear-time method). Another name raises ValueError listing them.",
    "Sphere\n    ``center (3,)``, ``radius`` of the points' dtype, and ``method``.",
    "Containment exact for every method: the radius is rounded outward after the fit, so no\n"
    "point lies outside in exact arithmetic. ``'welzl'`` is the minimal sphere up to that\n"
    "rounding; the others are approximations (see the Rust docs for their bounds).",
    "``isect::{f32,f64}::bound::sphere::bounding_sphere`` with ``SphereMethod::from_name``",
)


def convex_hull(points: Any) -> Hull:
    return _isect.bound_hull(points)


convex_hull.__doc__ = _doc(
    "The convex hull of a point set by Quickhull (RTR4 §22.3.3).", "",
    "Hull\n    ``dim``, ``vertices``, ``faces``, ``planes``, ``input_index`` (see ``isect.Hull``).\n"
    "    Flat input (all points in one plane) gives ``dim == 2``, a convex polygon, rather than\n"
    "    an error; collinear input ``dim == 1``; equal points ``dim == 0``.",
    "Vertices are input points (stored values, not recomputed). Faces and the choice of extreme\n"
    "points are decided with the library's robust orientation predicates; planes are rounded\n"
    "(see the Rust docs).",
    "``isect::{f32,f64}::bound::hull::quickhull``",
)


def obb(points: Any, method: str = "fast") -> Obb:
    return _isect.bound_obb(points, method)


obb.__doc__ = _doc(
    "An oriented bounding box of a point set (RTR4 §22.3.4).",
    "method : str, default 'fast'\n"
    "    ``'pca'`` (principal axes of the points), ``'pca_hull'`` (principal axes of the hull\n"
    "    surface, Gottschalk), ``'dito14'``, ``'dito26'`` (Larsson–Källberg ditetrahedron\n"
    "    OBB on 7/13 directions), ``'fast'`` (the library's documented default linear-time\n"
    "    OBB) or ``'tight'`` (a search for a least-volume box on the hull, slower). Another\n"
    "    name raises ValueError listing them.",
    "Obb\n    ``center (3,)``, ``axes (3, 3)`` (rows orthonormal), ``half (3,)`` of the points'\n"
    "    dtype, and ``method``. Flat input gives a zero half-extent.",
    "Containment exact: with the stored axes a_k, ``|(p - center) . a_k| <= half[k]`` holds for\n"
    "every point in exact arithmetic (half-extents rounded outward). The box's volume is an\n"
    "approximation of the least one (see the Rust docs).",
    "``isect::{f32,f64}::bound::obb::obb`` with ``ObbMethod::from_name``",
)


def _bv(x: Any, name: str) -> BoundingVolume:
    if not isinstance(x, BoundingVolume):
        raise ValueError(
            f"{name}: expected a bounding volume of isect (Aabb, Kdop, Sphere, Hull or Obb), "
            f"got {type(x).__name__}"
        )
    return x


_MEASURE_DOC = (
    "Parameters\n----------\n{arg} : Aabb, Kdop, Sphere, Hull or Obb\n    A result of the isect "
    "constructions (any dtype).\n\nReturns\n-------\nfloat\n\nExactness\n---------\n{exact}\n\n"
    "Rust\n----\n``isect::f64::bound::measure::Measure::{rust}``: float32 volumes are widened to "
    "float64\n(exactly) first, so the measure of a float32 volume cannot overflow float32."
)


def volume(bv: BV) -> float:
    return _bv(bv, "bv").volume


volume.__doc__ = (
    "The volume of a bounding volume (RTR4 §22.4): zero for a flat body.\n\n"
    + _MEASURE_DOC.format(arg="bv", exact="Rounded (a few ulps of relative error; k-DOP and hull volumes sum many terms).",
                          rust="volume")
)


def area(bv: BV) -> float:
    return _bv(bv, "bv").area


area.__doc__ = (
    "The surface area of a bounding volume (RTR4 §22.4; the SAH's measure): both sides of a\n"
    "flat body.\n\n"
    + _MEASURE_DOC.format(arg="bv", exact="Rounded (a few ulps of relative error).", rust="area")
)


def mean_width(bv: BV) -> float:
    return _bv(bv, "bv").mean_width


mean_width.__doc__ = (
    "The mean width of a bounding volume (RTR4 §22.4): its extent averaged over all\n"
    "directions (a sphere's diameter; half the sum of a box's edge lengths).\n\n"
    + _MEASURE_DOC.format(arg="bv", exact="Rounded (a few ulps of relative error).", rust="mean_width")
)


def _widen(bv: BoundingVolume) -> Tuple[str, Tuple[Any, ...]]:
    """The volume's kind and fields in float64 (exact): measures run in the float64 twin, so a
    float32 volume's measure neither overflows nor underflows float32. A float32 OBB stays
    float32 (kind ``obb_f32``): its axes are orthonormal to float32 precision, checked by the
    float32 rule, and widened on the Rust side."""
    args = bv._args()
    if isinstance(bv, Obb) and bv.center.dtype == np.float32:
        return "obb_f32", args
    return bv._kind, tuple(
        np.ascontiguousarray(a, dtype=np.float64) if isinstance(a, np.ndarray) and a.dtype.kind == "f" else a
        for a in args
    )


def hit_probability(inner: BV, outer: BV) -> HitProbability:
    a, b = _bv(inner, "inner"), _bv(outer, "outer")
    r = _isect.bound_hit_probability_of(a, b)
    if r is not None:
        return HitProbability(*r)
    point, ray, plane = _isect.bound_hit_probability(*_widen(a), *_widen(b))
    return HitProbability(float(point), float(ray), float(plane))


hit_probability.__doc__ = (
    "Relative hit probabilities of a convex body ``inner`` inside ``outer`` (RTR4 §22.4): of\n"
    "random points, rays and planes that meet ``outer``, the fraction that meet ``inner``\n"
    "(volume, surface-area and mean-width ratios).\n\n"
    "Parameters\n----------\ninner, outer : Aabb, Kdop, Sphere, Hull or Obb\n"
    "    ``inner`` should lie inside ``outer`` (not checked); float32 volumes are widened to\n"
    "    float64 (exactly) and the ratios computed there.\n\nReturns\n-------\nHitProbability\n    ``(point, ray, plane)``.\n\n"
    "Exactness\n---------\nRatios of rounded measures.\n\n"
    "Rust\n----\n``isect::f64::bound::measure::relative_hit_probability``"
)


# The native constructions build the result objects themselves (frozen, read-only arrays) and
# call _as_points for any argument they cannot read in place.
_isect.bound_register(Aabb, Kdop, Sphere, Hull, Obb, _as_points)
