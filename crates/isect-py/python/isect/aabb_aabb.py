"""``isect::{f32,f64}::query::aabb_aabb`` as a Python module: the flat functions
``isect.aabb_aabb_<method>`` under their Rust names."""

from __future__ import annotations

from ._aabb_aabb import (
    aabb_aabb_overlap as overlap,
    aabb_aabb_overlap_center_half as overlap_center_half,
)

__all__ = ["overlap", "overlap_center_half"]
