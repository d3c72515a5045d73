"""k-DOP/k-DOP slab test (RTR4 §22.13.4)."""

from __future__ import annotations

from . import _isect
from ._doc import BOOL, KDOPS, doc
from ._prep import call
from ._types import ArrayLike, Bools

_RULE = (
    "Overlap when every slab pair overlaps. As a test of the two polytopes this is\n"
    "conservative (edge/edge axes are not tried), as in the book; both sides must have the\n"
    "same K."
)
_OFF = "offsets : (N, 3)\n    Translation applied to ``b`` (slab i shifts by ``n_i . offset``); finite."


@doc("k-DOP/k-DOP overlap by the slab test (RTR4 §22.13.4).", [KDOPS.format(p="a_"), KDOPS.format(p="b_")], BOOL,
     "Exact decision of the slab test (comparisons only).",
     "``isect::{f32,f64}::query::kdop_kdop::overlap::<N>`` (N = K/2 from the arrays' width)", _RULE)
def kdop_kdop_overlap(a_min: ArrayLike, a_max: ArrayLike, b_min: ArrayLike, b_max: ArrayLike) -> Bools:
    return call(_isect.kdop_kdop_overlap, a_min=a_min, a_max=a_max, b_min=b_min, b_max=b_max)


@doc("k-DOP/k-DOP slab test with ``b`` translated (RTR4 §22.13.4).",
     [KDOPS.format(p="a_"), KDOPS.format(p="b_"), _OFF], BOOL,
     "Conservative, not exact: each comparison is widened by ``2 eps`` of the magnitudes, so\n"
     "it never says False when the exact translated slabs overlap; exact on grid inputs.",
     "``isect::{f32,f64}::query::kdop_kdop::overlap_translated::<N>``", _RULE)
def kdop_kdop_overlap_translated(
    a_min: ArrayLike, a_max: ArrayLike, b_min: ArrayLike, b_max: ArrayLike, offsets: ArrayLike
) -> Bools:
    return call(_isect.kdop_kdop_overlap_translated, a_min=a_min, a_max=a_max, b_min=b_min, b_max=b_max,
                offsets=offsets)


@doc("k-DOP/k-DOP slab test with ``b`` translated, exact (RTR4 §22.13.4).",
     [KDOPS.format(p="a_"), KDOPS.format(p="b_"), _OFF], BOOL,
     "Exact decision of the translated slab test (f64 filter, rational fallback).",
     "``isect::{f32,f64}::query::kdop_kdop::overlap_translated_exact::<N>``", _RULE)
def kdop_kdop_overlap_translated_exact(
    a_min: ArrayLike, a_max: ArrayLike, b_min: ArrayLike, b_max: ArrayLike, offsets: ArrayLike
) -> Bools:
    return call(_isect.kdop_kdop_overlap_translated_exact, a_min=a_min, a_max=a_max, b_min=b_min, b_max=b_max,
                offsets=offsets)
