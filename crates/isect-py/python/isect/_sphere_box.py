"""Sphere against AABB and OBB (RTR4 §22.13.2)."""

from __future__ import annotations

from . import _isect
from ._doc import BOOL, BOXES, OBBS, SPHERES, doc
from ._prep import call
from ._types import ArrayLike, Bools

_RULE = "Overlap when the squared distance from the centre to the closed box is ``<= r^2``."
_FAST = (
    "Not conservative: exact unless ``|dist^2 - r^2| <= 3 eps max(dist^2, r^2)`` (plus an\n"
    "underflow term), where rounding may go either way; exact on grid inputs."
)
_ARGS = [SPHERES.format(p=""), BOXES.format(p="box_")]


@doc("Sphere/AABB overlap by Arvo's method (RTR4 §22.13.2, Eq. 22.25).", _ARGS, BOOL, _FAST,
     "``isect::{f32,f64}::query::sphere_box::arvo``, run through the SIMD slice drivers\n"
     "``isect::{f32,f64}::batch::sphere_aabb_pairs_many`` (or ``sphere_aabb_many`` for one\n"
     "sphere against N boxes), which evaluate exactly arvo's prescribed arithmetic.", _RULE)
def sphere_box_arvo(centers: ArrayLike, radii: ArrayLike, box_min: ArrayLike, box_max: ArrayLike) -> Bools:
    return call(_isect.sphere_box_arvo, centers=centers, radii=radii, box_min=box_min, box_max=box_max)


@doc("Sphere/AABB overlap with quick rejections intertwined (Larsson et al.; RTR4 §22.13.2).", _ARGS, BOOL,
     _FAST + " The early rejections are exact.", "``isect::{f32,f64}::query::sphere_box::quick_reject``", _RULE)
def sphere_box_quick_reject(centers: ArrayLike, radii: ArrayLike, box_min: ArrayLike, box_max: ArrayLike) -> Bools:
    return call(_isect.sphere_box_quick_reject, centers=centers, radii=radii, box_min=box_min, box_max=box_max)


@doc("Sphere/AABB overlap in the branch-free clamp form (RTR4 §22.13.2).", _ARGS, BOOL, _FAST,
     "``isect::{f32,f64}::query::sphere_box::branchless``", _RULE)
def sphere_box_branchless(centers: ArrayLike, radii: ArrayLike, box_min: ArrayLike, box_max: ArrayLike) -> Bools:
    return call(_isect.sphere_box_branchless, centers=centers, radii=radii, box_min=box_min, box_max=box_max)


@doc("Sphere/AABB overlap, exact (RTR4 §22.13.2).", _ARGS, BOOL,
     "Exact decision (f64 with a relative bound, rationals when too close to call).",
     "``isect::{f32,f64}::query::sphere_box::sphere_aabb_exact``", _RULE)
def sphere_box_sphere_aabb_exact(centers: ArrayLike, radii: ArrayLike, box_min: ArrayLike, box_max: ArrayLike) -> Bools:
    return call(_isect.sphere_box_sphere_aabb_exact, centers=centers, radii=radii, box_min=box_min, box_max=box_max)


_OARGS = [SPHERES.format(p=""), OBBS.format(p="box_")]
_OFRAME = (
    "The centre is moved into the box's frame, ``l_k = a_k . (c - box_center)``, and tested\n"
    "against ``[-h_k, h_k]`` (for axes only nearly orthonormal: the box in their frame)."
)


@doc("Sphere/OBB overlap (RTR4 §22.13.2).", _OARGS, BOOL,
     "Not conservative: exact unless the frame distance is within\n"
     "``6 eps (|c - o|_1 + sum h + r)`` of ``r``; exact on grid inputs with signed-permutation axes.",
     "``isect::{f32,f64}::query::sphere_box::sphere_obb``", _OFRAME)
def sphere_box_sphere_obb(
    centers: ArrayLike, radii: ArrayLike, box_centers: ArrayLike, box_axes: ArrayLike, box_halves: ArrayLike
) -> Bools:
    return call(_isect.sphere_box_sphere_obb, centers=centers, radii=radii,
                box_centers=box_centers, box_axes=box_axes, box_halves=box_halves)


@doc("Sphere/OBB overlap, exact (RTR4 §22.13.2).", _OARGS, BOOL,
     "Exact decision of that construction (interval filter in f64, rationals when needed).",
     "``isect::{f32,f64}::query::sphere_box::sphere_obb_exact``", _OFRAME)
def sphere_box_sphere_obb_exact(
    centers: ArrayLike, radii: ArrayLike, box_centers: ArrayLike, box_axes: ArrayLike, box_halves: ArrayLike
) -> Bools:
    return call(_isect.sphere_box_sphere_obb_exact, centers=centers, radii=radii,
                box_centers=box_centers, box_axes=box_axes, box_halves=box_halves)
