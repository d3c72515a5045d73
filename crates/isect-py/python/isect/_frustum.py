"""View frustum against spheres, AABBs, OBBs and points (RTR4 §22.14)."""

from __future__ import annotations

from typing import Any, Optional, Tuple

from . import _isect
from ._doc import BOOL, BOXES, CLASS, FRUSTUM, OBBS, SPHERES, doc
from ._prep import call
from ._types import ArrayLike, Bools, Classes, Floats

_FAST = (
    "Plane by plane (the book's test): Outside when the volume is outside some plane, Inside\n"
    "when strictly inside all six, else Intersecting. Conservative by nature (a volume just\n"
    "outside near a frustum edge or corner is Intersecting) and against rounding: each\n"
    "comparison is widened by a derived bound (``5 eps`` of the magnitudes), so Outside is\n"
    "never returned for a volume touching the frustum and Inside never for one touching a\n"
    "plane."
)
_EXACT = (
    "Exact decision for the six closed half-spaces as built (each float plane taken as the\n"
    "rational it is): Outside exactly when the closed volume and the frustum are disjoint,\n"
    "Inside when the volume is strictly inside every plane, else Intersecting; filtered f64,\n"
    "rationals only where the filter cannot decide."
)


def _f(native: Any, view_proj: ArrayLike, depth: str, ndc_min: Optional[ArrayLike], ndc_max: Optional[ArrayLike],
       **rest: ArrayLike) -> Any:
    return call(native, view_proj=view_proj, ndc_min=ndc_min, ndc_max=ndc_max, depth=depth, **rest)


@doc("Frustum/sphere classification, plane by plane (RTR4 §22.14).", [FRUSTUM, SPHERES.format(p="")], CLASS,
     _FAST, "``isect::{f32,f64}::query::frustum::frustum_sphere``")
def frustum_frustum_sphere(view_proj: ArrayLike, centers: ArrayLike, radii: ArrayLike, *, depth: str = "zero_to_one",
                           ndc_min: Optional[ArrayLike] = None, ndc_max: Optional[ArrayLike] = None) -> Classes:
    return _f(_isect.frustum_frustum_sphere, view_proj, depth, ndc_min, ndc_max, centers=centers, radii=radii)


@doc("Frustum/sphere classification, exact (RTR4 §22.14).", [FRUSTUM, SPHERES.format(p="")], CLASS,
     _EXACT, "``isect::{f32,f64}::query::frustum::frustum_sphere_exact``")
def frustum_frustum_sphere_exact(view_proj: ArrayLike, centers: ArrayLike, radii: ArrayLike, *,
                                 depth: str = "zero_to_one", ndc_min: Optional[ArrayLike] = None,
                                 ndc_max: Optional[ArrayLike] = None) -> Classes:
    return _f(_isect.frustum_frustum_sphere_exact, view_proj, depth, ndc_min, ndc_max, centers=centers, radii=radii)


@doc("Frustum/AABB classification, plane by plane (RTR4 §22.14 with §22.10.1).", [FRUSTUM, BOXES.format(p="box_")],
     CLASS, _FAST, "``isect::{f32,f64}::query::frustum::frustum_aabb``")
def frustum_frustum_aabb(view_proj: ArrayLike, box_min: ArrayLike, box_max: ArrayLike, *, depth: str = "zero_to_one",
                         ndc_min: Optional[ArrayLike] = None, ndc_max: Optional[ArrayLike] = None) -> Classes:
    return _f(_isect.frustum_frustum_aabb, view_proj, depth, ndc_min, ndc_max, box_min=box_min, box_max=box_max)


@doc("Frustum/AABB classification, exact (RTR4 §22.14).", [FRUSTUM, BOXES.format(p="box_")], CLASS,
     _EXACT, "``isect::{f32,f64}::query::frustum::frustum_aabb_exact``")
def frustum_frustum_aabb_exact(view_proj: ArrayLike, box_min: ArrayLike, box_max: ArrayLike, *,
                               depth: str = "zero_to_one", ndc_min: Optional[ArrayLike] = None,
                               ndc_max: Optional[ArrayLike] = None) -> Classes:
    return _f(_isect.frustum_frustum_aabb_exact, view_proj, depth, ndc_min, ndc_max, box_min=box_min, box_max=box_max)


@doc("Frustum/OBB classification, plane by plane (RTR4 §22.14 with §22.10.2).", [FRUSTUM, OBBS.format(p="")],
     CLASS, _FAST, "``isect::{f32,f64}::query::frustum::frustum_obb``")
def frustum_frustum_obb(view_proj: ArrayLike, centers: ArrayLike, axes: ArrayLike, halves: ArrayLike, *,
                        depth: str = "zero_to_one", ndc_min: Optional[ArrayLike] = None,
                        ndc_max: Optional[ArrayLike] = None) -> Classes:
    return _f(_isect.frustum_frustum_obb, view_proj, depth, ndc_min, ndc_max, centers=centers, axes=axes, halves=halves)


@doc("Frustum/OBB classification, exact (RTR4 §22.14).", [FRUSTUM, OBBS.format(p="")], CLASS,
     _EXACT, "``isect::{f32,f64}::query::frustum::frustum_obb_exact``")
def frustum_frustum_obb_exact(view_proj: ArrayLike, centers: ArrayLike, axes: ArrayLike, halves: ArrayLike, *,
                              depth: str = "zero_to_one", ndc_min: Optional[ArrayLike] = None,
                              ndc_max: Optional[ArrayLike] = None) -> Classes:
    return _f(_isect.frustum_frustum_obb_exact, view_proj, depth, ndc_min, ndc_max,
              centers=centers, axes=axes, halves=halves)


@doc("Points in the closed frustum (on the inner side of, or on, every plane).",
     [FRUSTUM, "points : (N, 3)\n    Finite points."], BOOL,
     "Exact decision for the six planes as built (filtered f64, rationals when needed).",
     "``isect::{f32,f64}::query::frustum::frustum_point``")
def frustum_frustum_point(view_proj: ArrayLike, points: ArrayLike, *, depth: str = "zero_to_one",
                          ndc_min: Optional[ArrayLike] = None, ndc_max: Optional[ArrayLike] = None) -> Bools:
    return _f(_isect.frustum_frustum_point, view_proj, depth, ndc_min, ndc_max, points=points)


@doc("The frusta of view-projection matrices: their planes and corners.", [FRUSTUM],
     "normals : float (N, 6, 3), d : float (N, 6)\n"
     "    The planes ``normal . x + d = 0`` (unit normals pointing out) in the order left,\n"
     "    right, bottom, top, near, far.\n"
     "corners : float (N, 8, 3)\n"
     "    Corner k has bit 0 = x (left/right), bit 1 = y (bottom/top), bit 2 = z (near/far).",
     "The planes are the matrix rows' combinations, normalized (rounded); the corners come\n"
     "from the inverse matrix and are rounded separately. The classification functions use\n"
     "the planes; the corners are a hint (SAT uses them as the frustum's hull).",
     "``isect::{f32,f64}::geom::Frustum::from_view_projection_rect``")
def frustum_from_view_projection(view_proj: ArrayLike, *, depth: str = "zero_to_one",
                                 ndc_min: Optional[ArrayLike] = None,
                                 ndc_max: Optional[ArrayLike] = None) -> Tuple[Floats, Floats, Floats]:
    return _f(_isect.frustum_from_view_projection, view_proj, depth, ndc_min, ndc_max)
