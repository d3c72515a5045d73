"""OBB/OBB by the 15-axis separating axis test (RTR4 §22.13.5)."""

from __future__ import annotations

from . import _isect
from ._doc import BOOL, OBBS, doc
from ._prep import call
from ._types import ArrayLike, Bools

_ARGS = [OBBS.format(p="a_"), OBBS.format(p="b_")]
_RULE = "Separated when some axis among the 3 + 3 face normals and the 9 edge cross products separates."


@doc("OBB/OBB overlap by the 15-axis SAT (Gottschalk et al.; RTR4 §22.13.5).", _ARGS, BOOL,
     "Conservative, not exact: every test is widened by a derived slack ``256 eps S`` (S the\n"
     "sum of the distances and half-extents), so for axes orthonormal within ``16 eps`` (any\n"
     "rotation built in floating point) it never says False for boxes that touch. For axes\n"
     "only within the accepted tolerance (3.5e-4 / 1.5e-8) that guarantee weakens; use the\n"
     "exact sibling. Equals the exact one on grid inputs with signed-permutation axes.",
     "``isect::{f32,f64}::query::obb_obb::sat``", _RULE)
def obb_obb_sat(a_centers: ArrayLike, a_axes: ArrayLike, a_halves: ArrayLike,
                b_centers: ArrayLike, b_axes: ArrayLike, b_halves: ArrayLike) -> Bools:
    return call(_isect.obb_obb_sat, a_centers=a_centers, a_axes=a_axes, a_halves=a_halves,
                b_centers=b_centers, b_axes=b_axes, b_halves=b_halves)


@doc("OBB/OBB overlap by the 15-axis SAT, exact (RTR4 §22.13.5).", _ARGS, BOOL,
     "Exact decision for the boxes as given (the parallelepipeds of the float axes), touching\n"
     "included: f64 filter per axis, rationals when it cannot tell.",
     "``isect::{f32,f64}::query::obb_obb::sat_exact``", _RULE)
def obb_obb_sat_exact(a_centers: ArrayLike, a_axes: ArrayLike, a_halves: ArrayLike,
                      b_centers: ArrayLike, b_axes: ArrayLike, b_halves: ArrayLike) -> Bools:
    return call(_isect.obb_obb_sat_exact, a_centers=a_centers, a_axes=a_axes, a_halves=a_halves,
                b_centers=b_centers, b_axes=b_axes, b_halves=b_halves)
