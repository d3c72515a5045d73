"""``isect::{f32,f64}::query::triangle_triangle`` as a Python module: the flat functions
``isect.triangle_triangle_<method>`` under their Rust names."""

from __future__ import annotations

from ._triangle_triangle import (
    triangle_triangle_guigue_devillers as guigue_devillers,
    triangle_triangle_moller as moller,
    triangle_triangle_intersection as intersection,
    NONE,
    POINT,
    SEGMENT,
    POLYGON,
)

__all__ = ["guigue_devillers", "moller", "intersection", "NONE", "POINT", "SEGMENT", "POLYGON"]
