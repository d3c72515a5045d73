"""Triangle/AABB overlap (RTR4 §22.12)."""

from __future__ import annotations

from . import _isect
from ._doc import BOOL, BOXES, TRIS, doc
from ._prep import call
from ._types import ArrayLike, Bools

_ARGS = [TRIS.format(p="tris"), BOXES.format(p="box_")]
_RULE = (
    "The 13 axes of Akenine-Möller (2001): the 3 box normals, the triangle normal and the 9\n"
    "products of box axes and triangle edges. Zero-area triangles are the segments or points\n"
    "they are."
)


@doc("Triangle/AABB overlap by the separating axis test (RTR4 §22.12).", _ARGS, BOOL,
     "Conservative in float, exact in its error band: 'separated' is reported only when\n"
     "rounding cannot have produced the gap, and gaps inside the derived band are decided\n"
     "exactly; so False is always right, and True for separated sets only within about\n"
     "``24 u`` of the magnitudes on every axis. Exact where the arithmetic is (grid inputs).",
     "``isect::{f32,f64}::query::triangle_box::sat``", _RULE)
def triangle_box_sat(tris: ArrayLike, box_min: ArrayLike, box_max: ArrayLike) -> Bools:
    return call(_isect.triangle_box_sat, tris=tris, box_min=box_min, box_max=box_max)


@doc("Triangle/AABB overlap, exact (RTR4 §22.12).", _ARGS, BOOL,
     "Exact decision (orientation predicates for every axis), touching included.",
     "``isect::{f32,f64}::query::triangle_box::sat_exact``", _RULE)
def triangle_box_sat_exact(tris: ArrayLike, box_min: ArrayLike, box_max: ArrayLike) -> Bools:
    return call(_isect.triangle_box_sat_exact, tris=tris, box_min=box_min, box_max=box_max)
