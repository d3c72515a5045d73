"""The general separating axis test over boxes, oriented boxes, triangles, convex polyhedra and
frusta (RTR4 §22.2, §22.13)."""

from __future__ import annotations

from typing import Any, List, Optional, Tuple

import numpy as np

from . import _isect
from ._doc import BOOL, doc
from ._prep import prep
from ._types import ArrayLike, Bools

__all__ = ["Aabbs", "Obbs", "Triangles", "ConvexPolyhedron", "Frusta", "sat_overlap", "sat_overlap_exact"]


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
            edges = np.ascontiguousarray(e, dtype=np.int64)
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


def _native_args(a: _Shape, b: _Shape) -> Tuple[Any, Any, Any, Any]:
    for name, s in (("a", a), ("b", b)):
        if not isinstance(s, _Shape):
            raise ValueError(f"{name}: expected isect.Aabbs, Obbs, Triangles, ConvexPolyhedron or Frusta, got {type(s)}")
    named = [(f"a.{k}", v) for k, v in a._arrays()] + [(f"b.{k}", v) for k, v in b._arrays()]
    conv = dict(zip([k for k, _ in named], prep(*named)))

    def side(p: str, s: _Shape) -> Tuple[Any, ...]:
        return tuple(conv.get(f"{p}.{k}", v) for k, v in s._named.items())

    return a.kind, side("a", a), b.kind, side("b", b)


@doc("Overlap of two closed convex shapes by the separating axis test (RTR4 §22.2).", [_SHAPES], BOOL,
     "Conservative: every 'separated' answer is certified against rounding, so it never says\n"
     "False when the exact sets touch or overlap. It may say True for sets apart by less than\n"
     "the rounding of a float axis (nearly parallel edges); the exact sibling has no such gap.",
     "``isect::{f32,f64}::query::sat::overlap`` (through ``&dyn SatShape``)",
     "Axes: the face normals of both, every edge x edge product, and completion axes for\n"
     "points and segments (zero-area triangles, boxes flat on two axes).")
def sat_overlap(a: Any, b: Any) -> Bools:
    return _isect.sat_overlap(*_native_args(a, b), False)


@doc("Overlap of two closed convex shapes by the separating axis test, exact (RTR4 §22.2).", [_SHAPES], BOOL,
     "Exact decision for the shapes' exact data (boxes, parallelepipeds of the float axes,\n"
     "triangles, hulls of the polyhedron's vertices and of the frustum's corners): every axis\n"
     "built in rationals, filtered. A polyhedron without vertices answers True.",
     "``isect::{f32,f64}::query::sat::overlap_exact`` (through ``&dyn SatShape``)")
def sat_overlap_exact(a: Any, b: Any) -> Bools:
    return _isect.sat_overlap(*_native_args(a, b), True)
