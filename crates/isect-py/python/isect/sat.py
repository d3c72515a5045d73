"""``isect::{f32,f64}::query::sat`` as a Python module: the flat functions
``isect.sat_<method>`` under their Rust names."""

from __future__ import annotations

from ._sat import (
    sat_overlap as overlap,
    sat_overlap_exact as overlap_exact,
    sat_separating_axis as separating_axis,
    sat_separated_on_axis as separated_on_axis,
    sat_overlap_cached as overlap_cached,
    sat_cache,
    AXIS_NONE,
    AXIS_FACE_A,
    AXIS_FACE_B,
    AXIS_EDGES,
    AXIS_EXTRA,
    Aabbs,
    Obbs,
    Triangles,
    ConvexPolyhedron,
    Frusta,
)

__all__ = ["overlap", "overlap_exact", "separating_axis", "separated_on_axis", "overlap_cached", "sat_cache",
           "AXIS_NONE", "AXIS_FACE_A", "AXIS_FACE_B", "AXIS_EDGES", "AXIS_EXTRA", "Aabbs", "Obbs", "Triangles", "ConvexPolyhedron", "Frusta"]
