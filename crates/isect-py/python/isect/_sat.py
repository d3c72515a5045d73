"""The general separating axis test over boxes, oriented boxes, triangles, convex polyhedra and
frusta (RTR4 §22.2, §22.13)."""

from __future__ import annotations

from typing import Any, List, Optional, Tuple

import numpy as np

from . import _isect
from ._doc import BOOL, doc
from ._prep import prep
from ._types import ArrayLike, Bools

__all__ = [
    "Aabbs",
    "Obbs",
    "Triangles",
    "ConvexPolyhedron",
    "Frusta",
    "sat_overlap",
    "sat_overlap_exact",
    "sat_separating_axis",
    "sat_separated_on_axis",
    "sat_overlap_cached",
    "sat_cache",
    "AXIS_NONE",
    "AXIS_FACE_A",
    "AXIS_FACE_B",
    "AXIS_EDGES",
    "AXIS_EXTRA",
]

AXIS_NONE: int = _isect.SAT_AXIS_NONE
AXIS_FACE_A: int = _isect.SAT_AXIS_FACE_A
AXIS_FACE_B: int = _isect.SAT_AXIS_FACE_B
AXIS_EDGES: int = _isect.SAT_AXIS_EDGES
AXIS_EXTRA: int = _isect.SAT_AXIS_EXTRA


class _Shape:
    """A SAT side: a kind and its named arrays (N rows each, or one row that broadcasts)."""

    kind = ""

    def __init__(self, **named: Any) -> None:
        self._named = named

    def _arrays(self) -> List[Tuple[str, Any]]:
        return [(k, v) for k, v in self._named.items() if v is not None and not isinstance(v, str) and k != "edges"]

    def __repr__(self) -> str:
        return f"isect.{type(self).__name__}({', '.join(self._named)})"


class Aabbs(_Shape):
    """Closed boxes ``box_min (N, 3)``, ``box_max (N, 3)`` for :func:`sat_overlap`."""

    kind = "aabb"

    def __init__(self, box_min: ArrayLike, box_max: ArrayLike) -> None:
        super().__init__(box_min=box_min, box_max=box_max)


class Obbs(_Shape):
    """Closed oriented boxes ``centers (N, 3)``, ``axes (N, 3, 3)`` (``axes[i, k]`` = axis k,
    orthonormal), ``halves (N, 3)`` for :func:`sat_overlap`."""

    kind = "obb"

    def __init__(self, centers: ArrayLike, axes: ArrayLike, halves: ArrayLike) -> None:
        super().__init__(centers=centers, axes=axes, halves=halves)


class Triangles(_Shape):
    """Closed triangles ``tris (N, 3, 3)`` for :func:`sat_overlap`."""

    kind = "triangle"

    def __init__(self, tris: ArrayLike) -> None:
        super().__init__(tris=tris)


class ConvexPolyhedron(_Shape):
    """One convex polyhedron, the same for every row: the half-spaces ``n . x + d <= 0`` with
    ``normals (P, 3)`` (outward, non-zero, as given) and ``d (P,)``; its corner points
    ``vertices (M, 3)`` (needed by SAT: without them nothing separates it and the answer is
    True) and optionally ``edges (E, 2)`` (index pairs into ``vertices``; when absent every
    vertex pair is tried). ``geom::ConvexPolyhedron::from_planes`` plus the listed corners."""

    kind = "polyhedron"

    def __init__(
        self, normals: ArrayLike, d: ArrayLike, vertices: Optional[ArrayLike] = None, edges: Optional[ArrayLike] = None
    ) -> None:
        if edges is not None:
            e = np.asarray(edges)
            if e.dtype.kind not in "iu":
                raise ValueError(f"edges: dtype {e.dtype} is not supported; pass integers")
            edges = np.require(e, dtype=np.int64, requirements="CA")
        super().__init__(normals=normals, d=d, vertices=vertices, edges=edges)


class Frusta(_Shape):
    """Frusta of view-projection matrices ``view_proj (4, 4)`` or ``(N, 4, 4)`` (math
    convention ``M[row, col]``), with ``depth`` and the optional screen rectangle as in
    :func:`isect.frustum_frustum_aabb`; SAT uses the frustum's planes and corners."""

    kind = "frustum"

    def __init__(
        self,
        view_proj: ArrayLike,
        *,
        depth: str = "zero_to_one",
        ndc_min: Optional[ArrayLike] = None,
        ndc_max: Optional[ArrayLike] = None,
    ) -> None:
        super().__init__(view_proj=view_proj, ndc_min=ndc_min, ndc_max=ndc_max, depth=depth)


_SHAPES = (
    "a, b : Aabbs, Obbs, Triangles, ConvexPolyhedron or Frusta\n"
    "    The two sides (``isect.Aabbs(box_min, box_max)``, ...); rows pair up and broadcast\n"
    "    as everywhere (a ConvexPolyhedron is one shape for every row). Errors name the\n"
    "    argument as ``a.box_min``, ``b.tris``, ...."
)


def _native_args(a: _Shape, b: _Shape, **extra: Any) -> Tuple[str, Tuple[Any, ...], str, Tuple[Any, ...], List[Any]]:
    """(a_kind, a_args, b_kind, b_args, [extra arrays]) with every array converted to one dtype."""
    for name, s in (("a", a), ("b", b)):
        if not isinstance(s, _Shape):
            raise ValueError(f"{name}: expected isect.Aabbs, Obbs, Triangles, ConvexPolyhedron or Frusta, got {type(s)}")
    named = [(f"a.{k}", v) for k, v in a._arrays()] + [(f"b.{k}", v) for k, v in b._arrays()]
    named += list(extra.items())
    conv = dict(zip([k for k, _ in named], prep(*named)))

    def side(p: str, s: _Shape) -> Tuple[Any, ...]:
        return tuple(conv.get(f"{p}.{k}", v) for k, v in s._named.items())

    return a.kind, side("a", a), b.kind, side("b", b), [conv[k] for k in extra]


@doc("Overlap of two closed convex shapes by the separating axis test (RTR4 §22.2).", [_SHAPES], BOOL,
     "Conservative: every 'separated' answer is certified against rounding, so it never says\n"
     "False when the exact sets touch or overlap. It may say True for sets apart by less than\n"
     "the rounding of a float axis (nearly parallel edges); the exact sibling has no such gap.",
     "``isect::{f32,f64}::query::sat::overlap`` (through ``&dyn SatShape``)",
     "Axes: the face normals of both, every edge x edge product, and completion axes for\n"
     "points and segments (zero-area triangles, boxes flat on two axes).")
def sat_overlap(a: Any, b: Any) -> Bools:
    ak, aa, bk, ba, _ = _native_args(a, b)
    return _isect.sat_overlap(ak, aa, bk, ba, False)


@doc("Overlap of two closed convex shapes by the separating axis test, exact (RTR4 §22.2).", [_SHAPES], BOOL,
     "Exact decision for the shapes' exact data (boxes, parallelepipeds of the float axes,\n"
     "triangles, hulls of the polyhedron's vertices and of the frustum's corners): every axis\n"
     "built in rationals, filtered. A polyhedron without vertices answers True.",
     "``isect::{f32,f64}::query::sat::overlap_exact`` (through ``&dyn SatShape``)")
def sat_overlap_exact(a: Any, b: Any) -> Bools:
    ak, aa, bk, ba, _ = _native_args(a, b)
    return _isect.sat_overlap(ak, aa, bk, ba, True)


@doc("The first separating axis of the candidate set per pair (RTR4 §22.2).", [_SHAPES],
     "separated : bool (N,)\n"
     "kind : int8 (N,)\n"
     "    ``isect.sat.AXIS_NONE`` (0: no axis separates, the shapes overlap or touch),\n"
     "    ``AXIS_FACE_A`` (1: face normal ``i`` of ``a``), ``AXIS_FACE_B`` (2: face normal ``i``\n"
     "    of ``b``), ``AXIS_EDGES`` (3: edge ``i`` of ``a`` x edge ``j`` of ``b``) or ``AXIS_EXTRA``\n"
     "    (4: completion axis ``i``).\n"
     "i, j : uint32 (N,)\n"
     "    The axis' indices (``j`` only for AXIS_EDGES; 0 otherwise).",
     "A returned axis certainly separates the exact sets (same rounding guarantee as\n"
     "``sat_overlap``: ``separated == ~sat_overlap(a, b)``).",
     "``isect::{f32,f64}::query::sat::separating_axis`` (through ``&dyn SatShape``)",
     "Candidate order: face normals of ``a``, of ``b``, then edge x edge products, then the\n"
     "completion axes.")
def sat_separating_axis(a: Any, b: Any) -> Tuple[Bools, Any, Any, Any]:
    ak, aa, bk, ba, _ = _native_args(a, b)
    return _isect.sat_separating_axis(ak, aa, bk, ba)


@doc("Whether the given axis separates the projections of each pair (RTR4 §22.2).",
     [_SHAPES, "axes : (N, 3)\n    Finite axes (any length; the zero axis separates nothing)."], BOOL,
     "Exact decision for the given float axis: a float gap wider than the rounding bound is\n"
     "certain, a narrower one is re-checked in rationals; touching is not separated.",
     "``isect::{f32,f64}::query::sat::separated_on_axis`` (through ``&dyn SatShape``)")
def sat_separated_on_axis(a: Any, b: Any, axes: ArrayLike) -> Bools:
    ak, aa, bk, ba, (ax,) = _native_args(a, b, axes=axes)
    return _isect.sat_separated_on_axis(ak, aa, bk, ba, ax)


def sat_cache(n: int) -> np.ndarray:
    """An empty axis cache for :func:`sat_overlap_cached`: ``int64 (n, 5)`` rows
    ``[kind, i, j, hits, misses]`` (kind codes as in :func:`sat_separating_axis`), the Python form of
    ``isect::{f32,f64}::query::sat::SatCache`` (``last_axis``, ``hits``, ``misses``)."""
    return np.zeros((int(n), 5), dtype=np.int64)


@doc("SAT overlap with temporal coherence: each pair first tries the axis that separated it last time\n"
     "(RTR4 §22.5).", [_SHAPES,
                        "cache : int64 (N, 5), writable\n"
                        "    One row per pair (``sat_cache(N)``): the last separating axis and the hit and\n"
                        "    miss counters, updated in place (only when every row is valid). Pass the\n"
                        "    pairs in the same order every frame."], BOOL,
     "Always the same answer as ``sat_overlap`` (conservative; see there).",
     "``isect::{f32,f64}::query::sat::overlap_cached`` (through ``&dyn SatShape``)")
def sat_overlap_cached(a: Any, b: Any, cache: np.ndarray) -> Bools:
    if not (isinstance(cache, np.ndarray) and cache.dtype == np.int64):
        raise ValueError("cache: expected an int64 array of shape (N, 5) (isect.sat_cache(N))")
    ak, aa, bk, ba, _ = _native_args(a, b)
    return _isect.sat_overlap_cached(ak, aa, bk, ba, cache)
