"""Sphere/sphere overlap (RTR4 §22.13.1)."""

from __future__ import annotations

from . import _isect
from ._doc import BOOL, SPHERES, doc
from ._prep import call
from ._types import ArrayLike, Bools

_RULE = "Overlap when ``|c1 - c2|^2 <= (r1 + r2)^2``."


@doc("Sphere/sphere overlap (RTR4 §22.13.1), conservative.", [SPHERES.format(p="a_"), SPHERES.format(p="b_")],
     BOOL,
     "Conservative, not exact: the right side is widened by ``1 + 8 eps`` (plus an underflow\n"
     "term), so it never says False when the exact answer is True; it may say True for spheres\n"
     "apart by less than about ``13 eps (r1 + r2)^2`` in squared distance. Equals the exact\n"
     "sibling on grid inputs.",
     "``isect::{f32,f64}::query::sphere_sphere::overlap``", _RULE)
def sphere_sphere_overlap(a_centers: ArrayLike, a_radii: ArrayLike, b_centers: ArrayLike, b_radii: ArrayLike) -> Bools:
    return call(_isect.sphere_sphere_overlap, a_centers=a_centers, a_radii=a_radii, b_centers=b_centers, b_radii=b_radii)


@doc("Sphere/sphere overlap (RTR4 §22.13.1), exact.", [SPHERES.format(p="a_"), SPHERES.format(p="b_")],
     BOOL, "Exact decision (f64 with a relative error bound, rationals when too close to call).",
     "``isect::{f32,f64}::query::sphere_sphere::overlap_exact``", _RULE)
def sphere_sphere_overlap_exact(
    a_centers: ArrayLike, a_radii: ArrayLike, b_centers: ArrayLike, b_radii: ArrayLike
) -> Bools:
    return call(
        _isect.sphere_sphere_overlap_exact, a_centers=a_centers, a_radii=a_radii, b_centers=b_centers, b_radii=b_radii
    )
