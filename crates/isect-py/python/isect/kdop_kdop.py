"""``isect::{f32,f64}::query::kdop_kdop`` as a Python module: the flat functions
``isect.kdop_kdop_<method>`` under their Rust names."""

from __future__ import annotations

from ._kdop_kdop import (
    kdop_kdop_overlap as overlap,
    kdop_kdop_overlap_translated as overlap_translated,
    kdop_kdop_overlap_translated_exact as overlap_translated_exact,
)

__all__ = ["overlap", "overlap_translated", "overlap_translated_exact"]
