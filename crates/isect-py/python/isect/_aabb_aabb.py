"""AABB/AABB overlap (RTR4 §22.13.3)."""

from __future__ import annotations

from . import _isect
from ._doc import BOOL, BOXES, doc
from ._prep import call
from ._types import ArrayLike, Bools


@doc("AABB/AABB overlap in min/max form (RTR4 §22.13.3).", [BOXES.format(p="a_"), BOXES.format(p="b_")], BOOL,
     "Exact decision (comparisons only).",
     "``isect::{f32,f64}::query::aabb_aabb::overlap``, run through the SIMD slice drivers\n"
     "``isect::{f32,f64}::batch::aabb_aabb_pairs_many`` (or ``aabb_aabb_many`` when one box\n"
     "broadcasts), the same comparisons.",
     "Overlap when ``a_min <= b_max`` and ``b_min <= a_max`` on every axis.")
def aabb_aabb_overlap(a_min: ArrayLike, a_max: ArrayLike, b_min: ArrayLike, b_max: ArrayLike) -> Bools:
    return call(_isect.aabb_aabb_overlap, a_min=a_min, a_max=a_max, b_min=b_min, b_max=b_max)


_CH = (
    "{p}centers, {p}halves : (N, 3)\n"
    "    Boxes by centre and half-extents: finite, halves ``>= 0``."
)


@doc("AABB/AABB overlap in centre/half-extent form (RTR4 §22.13.3).", [_CH.format(p="a_"), _CH.format(p="b_")], BOOL,
     "Conservative, not exact: each side is one correctly rounded operation, so touching or\n"
     "overlapping boxes always give True; it may say True when the exact gap is at most\n"
     "``eps (ha + hb)``. Exact on grid inputs.",
     "``isect::{f32,f64}::query::aabb_aabb::overlap_center_half``",
     "Overlap when ``|ca - cb| <= ha + hb`` on every axis.")
def aabb_aabb_overlap_center_half(
    a_centers: ArrayLike, a_halves: ArrayLike, b_centers: ArrayLike, b_halves: ArrayLike
) -> Bools:
    return call(_isect.aabb_aabb_overlap_center_half, a_centers=a_centers, a_halves=a_halves,
                b_centers=b_centers, b_halves=b_halves)
