"""Ray/polygon and 2D point-in-polygon (RTR4 §22.9)."""

from __future__ import annotations

from typing import Optional, Tuple

import numpy as np

from . import _isect
from ._doc import BOOL, HIT, RAY, doc
from ._prep import call
from ._types import ArrayLike, Bools, Hits, Ints

_POLY = (
    "vertices : (M, 3)\n"
    "    One planar polygon (convex, concave or self-intersecting), M >= 3 vertices in order;\n"
    "    every ray is tested against it. Its plane comes from Newell's method\n"
    "    (``geom::Polygon::new``); vertices farther than ``3.5e-4`` (float32) / ``1.5e-8``\n"
    "    (float64) times the polygon's size from it raise ValueError.\n"
    "plane : (normal (3,), d scalar), keyword, optional\n"
    "    The supporting plane to use instead (``geom::Polygon::with_plane``; normalized\n"
    "    there), for outlines whose signed areas cancel."
)
_DEF = (
    "The hit point ``p = o + t d`` with ``t = -(n . o + d_p) / (n . d)`` (the polygon's plane\n"
    "as stored) is projected, with the vertices, onto the coordinate plane dropping the axis\n"
    "of the largest ``|n_k|``; the closed projected region decides. A ray parallel to or lying\n"
    "in the plane misses."
)
_EXACT = (
    "Exact decision of that definition (agrees with rational arithmetic on every finite\n"
    "input, boundary included); ``t`` is rounded (bound in the Rust doc comment) and clamped\n"
    "to ``[t_min, t_max]``."
)
_POLY2 = (
    "points : (N, 2)\n"
    "    Finite 2D points.\n"
    "vertices : (M, 2)\n"
    "    One outline, M vertices in order (fewer than 3 give False / 0); finite."
)


def _plane(plane: Optional[Tuple[ArrayLike, ArrayLike]]) -> Tuple[object, object]:
    if plane is None:
        return None, None
    try:
        normal, d = plane
    except (TypeError, ValueError):
        raise ValueError("plane: expected a pair (normal, d)") from None
    return normal, d


@doc(
    "Rays against one polygon by the crossings (even-odd) test (RTR4 §22.9, §22.9.1).",
    [RAY, _POLY],
    HIT,
    _EXACT,
    "``isect::{f32,f64}::query::ray_polygon::crossings``",
    _DEF + "\nEven-odd rule: regions covered twice by a self-intersecting outline are outside.",
)
def ray_polygon_crossings(
    origins: ArrayLike,
    dirs: ArrayLike,
    vertices: ArrayLike,
    t_min: ArrayLike = 0.0,
    t_max: ArrayLike = np.inf,
    *,
    plane: Optional[Tuple[ArrayLike, ArrayLike]] = None,
) -> Hits:
    pn, pd = _plane(plane)
    return call(
        _isect.ray_polygon_crossings,
        origins=origins, dirs=dirs, vertices=vertices, plane_normal=pn, plane_d=pd, t_min=t_min, t_max=t_max,
    )


@doc(
    "Rays against one polygon by the winding number (nonzero rule; RTR4 §22.9.1).",
    [RAY, _POLY],
    HIT,
    _EXACT,
    "``isect::{f32,f64}::query::ray_polygon::winding_number``",
    _DEF + "\nNonzero rule: every region the outline winds around is inside (a pentagram's centre\n"
    "hits here and misses with ``ray_polygon_crossings``).",
)
def ray_polygon_winding_number(
    origins: ArrayLike,
    dirs: ArrayLike,
    vertices: ArrayLike,
    t_min: ArrayLike = 0.0,
    t_max: ArrayLike = np.inf,
    *,
    plane: Optional[Tuple[ArrayLike, ArrayLike]] = None,
) -> Hits:
    pn, pd = _plane(plane)
    return call(
        _isect.ray_polygon_winding_number,
        origins=origins, dirs=dirs, vertices=vertices, plane_normal=pn, plane_d=pd, t_min=t_min, t_max=t_max,
    )


@doc(
    "2D points in one polygon by the crossings test, closed (RTR4 §22.9.1).",
    [_POLY2],
    BOOL + "\n    True inside by the even-odd rule or on any edge.",
    "Exact decision (exact ``orient2d`` for every crossing and on-edge test).",
    "``isect::{f32,f64}::query::ray_polygon::point_in_polygon_crossings``",
)
def ray_polygon_point_in_polygon_crossings(points: ArrayLike, vertices: ArrayLike) -> Bools:
    return call(_isect.ray_polygon_point_in_polygon_crossings, points=points, vertices=vertices)


@doc(
    "2D winding number of one outline around points (RTR4 §22.9.1, nonzero variant).",
    [_POLY2],
    "int32 (N,)\n    Counter-clockwise outlines give positive numbers.",
    "Exact for every finite input. On the boundary the value is the winding number of a\n"
    "point pushed infinitesimally right (+x) and then down (-y): that of an adjacent region,\n"
    "possibly 0; use ``ray_polygon_point_in_polygon_crossings`` for a closed inside test.",
    "``isect::{f32,f64}::query::ray_polygon::winding_number_2d``",
)
def ray_polygon_winding_number_2d(points: ArrayLike, vertices: ArrayLike) -> Ints:
    return call(_isect.ray_polygon_winding_number_2d, points=points, vertices=vertices)
