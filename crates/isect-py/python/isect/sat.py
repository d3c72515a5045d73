"""``isect::{f32,f64}::query::sat`` as a Python module: the flat functions
``isect.sat_<method>`` under their Rust names."""

from __future__ import annotations

from ._sat import (
    sat_overlap as overlap,
    sat_overlap_exact as overlap_exact,
    Aabbs,
    Obbs,
    Triangles,
    ConvexPolyhedron,
    Frusta,
)

__all__ = ["overlap", "overlap_exact", "Aabbs", "Obbs", "Triangles", "ConvexPolyhedron", "Frusta"]
