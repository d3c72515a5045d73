"""Plane against AABB, OBB and sphere: which side (RTR4 §22.10)."""

from __future__ import annotations

from . import _isect
from ._doc import BOXES, CLASS, OBBS, PLANES, SPHERES, doc
from ._prep import call
from ._types import ArrayLike, Classes

_RULE = (
    "With ``s = n . c + d`` at the volume's centre and ``e`` its extent along ``n``: Outside\n"
    "when ``s - e > 0``, Inside when ``s + e < 0``, else Intersecting; i.e. the sign of\n"
    "``n . x + d`` over the whole closed volume, for the plane as given."
)
_FAST = (
    "Conservative, not exact: the extent is widened by a derived rounding bound, so Inside or\n"
    "Outside is never returned when the exact answer is Intersecting; it may answer\n"
    "Intersecting for a volume clearing the plane by less than about ``24 eps M`` (M the\n"
    "magnitudes involved). On grid inputs it equals the exact sibling."
)
_EXACT = "Exact decision (f64 filter with a forward error bound, rationals when it cannot decide)."


@doc("Planes against AABBs (RTR4 §22.10.1, Eq. 22.18), conservative.", [PLANES, BOXES.format(p="box_")],
     CLASS, _FAST, "``isect::{f32,f64}::query::plane_box::plane_aabb``", _RULE)
def plane_box_plane_aabb(normals: ArrayLike, d: ArrayLike, box_min: ArrayLike, box_max: ArrayLike) -> Classes:
    return call(_isect.plane_box_plane_aabb, normals=normals, d=d, box_min=box_min, box_max=box_max)


@doc("Planes against AABBs, exact (RTR4 §22.10.1).", [PLANES, BOXES.format(p="box_")],
     CLASS, _EXACT, "``isect::{f32,f64}::query::plane_box::plane_aabb_exact``", _RULE)
def plane_box_plane_aabb_exact(normals: ArrayLike, d: ArrayLike, box_min: ArrayLike, box_max: ArrayLike) -> Classes:
    return call(_isect.plane_box_plane_aabb_exact, normals=normals, d=d, box_min=box_min, box_max=box_max)


@doc("Planes against OBBs (RTR4 §22.10.2), conservative.", [PLANES, OBBS.format(p="")],
     CLASS, _FAST + "\nThe reference is the corner set ``c + sum(+-h_k a_k)`` of the axes as given.",
     "``isect::{f32,f64}::query::plane_box::plane_obb``", _RULE)
def plane_box_plane_obb(normals: ArrayLike, d: ArrayLike, centers: ArrayLike, axes: ArrayLike, halves: ArrayLike) -> Classes:
    return call(_isect.plane_box_plane_obb, normals=normals, d=d, centers=centers, axes=axes, halves=halves)


@doc("Planes against OBBs, exact (RTR4 §22.10.2).", [PLANES, OBBS.format(p="")],
     CLASS, _EXACT + "\nFor the corner set ``c + sum(+-h_k a_k)`` of the axes as given.",
     "``isect::{f32,f64}::query::plane_box::plane_obb_exact``", _RULE)
def plane_box_plane_obb_exact(
    normals: ArrayLike, d: ArrayLike, centers: ArrayLike, axes: ArrayLike, halves: ArrayLike
) -> Classes:
    return call(_isect.plane_box_plane_obb_exact, normals=normals, d=d, centers=centers, axes=axes, halves=halves)


@doc("Planes against spheres (RTR4 §22.10), conservative.", [PLANES, SPHERES.format(p="")],
     CLASS, _FAST, "``isect::{f32,f64}::query::plane_box::plane_sphere``",
     _RULE + "\nThe extent is ``r |n|``, so non-unit normals classify correctly.")
def plane_box_plane_sphere(normals: ArrayLike, d: ArrayLike, centers: ArrayLike, radii: ArrayLike) -> Classes:
    return call(_isect.plane_box_plane_sphere, normals=normals, d=d, centers=centers, radii=radii)


@doc("Planes against spheres, exact (RTR4 §22.10).", [PLANES, SPHERES.format(p="")],
     CLASS, _EXACT + "\nOutside when ``s > 0`` and ``s^2 > r^2 |n|^2``, Inside when ``s < 0`` and the same.",
     "``isect::{f32,f64}::query::plane_box::plane_sphere_exact``", _RULE)
def plane_box_plane_sphere_exact(normals: ArrayLike, d: ArrayLike, centers: ArrayLike, radii: ArrayLike) -> Classes:
    return call(_isect.plane_box_plane_sphere_exact, normals=normals, d=d, centers=centers, radii=radii)
