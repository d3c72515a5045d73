"""Triangle/triangle (RTR4 §22.11): Guigue–Devillers, Möller, and the intersection set."""

from __future__ import annotations

from typing import Tuple

from . import _isect
from ._doc import BOOL, TRIS, doc
from ._prep import call
from ._types import ArrayLike, Bools, Floats

from numpy.typing import NDArray
import numpy as np

NONE: int = _isect.TT_NONE
POINT: int = _isect.TT_POINT
SEGMENT: int = _isect.TT_SEGMENT
POLYGON: int = _isect.TT_POLYGON

_DEGEN = (
    "A zero-area triangle is treated as the segment or point it is."
)


@doc("Triangle/triangle overlap by Guigue–Devillers (RTR4 §22.11), exact.",
     [TRIS.format(p="a"), TRIS.format(p="b")], BOOL,
     "Exact decision: every branch is the exact sign of an orientation determinant (filtered\n"
     "f64, then adaptive or rational arithmetic), touching and coplanar contact included.",
     "``isect::{f32,f64}::query::triangle_triangle::guigue_devillers``", _DEGEN)
def triangle_triangle_guigue_devillers(a: ArrayLike, b: ArrayLike) -> Bools:
    return call(_isect.triangle_triangle_guigue_devillers, a=a, b=b)


@doc("Triangle/triangle overlap by Möller's interval test (1997; RTR4 §22.11).",
     [TRIS.format(p="a"), TRIS.format(p="b")], BOOL,
     "Not exact and not conservative: evaluated in f64 with no epsilon; a decision within\n"
     "rounding of zero (vertices on or near the other plane, touching interval ends) may go\n"
     "either way. Exact when every intermediate is representable (small coarse-grid input).",
     "``isect::{f32,f64}::query::triangle_triangle::moller``",
     "An exactly zero normal is passed on to Guigue–Devillers.")
def triangle_triangle_moller(a: ArrayLike, b: ArrayLike) -> Bools:
    return call(_isect.triangle_triangle_moller, a=a, b=b)


@doc("The set two closed triangles share (RTR4 §22.11, the segment of intersection).",
     [TRIS.format(p="a"), TRIS.format(p="b")],
     "kind : int8 (N,)\n"
     "    ``triangle_triangle.NONE`` (0, disjoint), ``POINT`` (1), ``SEGMENT`` (2) or\n"
     "    ``POLYGON`` (3: coplanar non-degenerate triangles, their convex overlap).\n"
     "points : float (N, 6, 3)\n"
     "    The point, the two segment ends (order unspecified) or the polygon's vertices in\n"
     "    boundary order; unused rows NaN.\n"
     "count : int8 (N,)\n"
     "    How many rows of ``points`` are used (0 to 6).",
     "The decisions (disjoint or not, which kind, which vertex or edge makes each end) are\n"
     "exact, so ``kind == NONE`` exactly where ``triangle_triangle_guigue_devillers`` is False\n"
     "and a touching contact is a POINT. A vertex end is that vertex exactly; an edge crossing\n"
     "is rounded (bound in the Rust doc comment); coplanar polygons are built in rationals and\n"
     "rounded once.",
     "``isect::{f32,f64}::query::triangle_triangle::intersection``", _DEGEN)
def triangle_triangle_intersection(a: ArrayLike, b: ArrayLike) -> Tuple[NDArray[np.int8], Floats, NDArray[np.int8]]:
    return call(_isect.triangle_triangle_intersection, a=a, b=b)
