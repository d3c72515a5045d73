"""``isect::{f32,f64}::query::ray_polygon`` as a Python module: the flat functions
``isect.ray_polygon_<method>`` under their Rust names."""

from __future__ import annotations

from ._ray_polygon import (
    ray_polygon_crossings as crossings,
    ray_polygon_winding_number as winding_number,
    ray_polygon_point_in_polygon_crossings as point_in_polygon_crossings,
    ray_polygon_winding_number_2d as winding_number_2d,
)

__all__ = ["crossings", "winding_number", "point_in_polygon_crossings", "winding_number_2d"]
