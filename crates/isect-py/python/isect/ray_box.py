"""``isect::{f32,f64}::query::ray_box`` as a Python module: the flat functions
``isect.ray_box_<method>`` under their Rust names."""

from __future__ import annotations

from ._ray_box import (
    ray_box_slabs as slabs,
    ray_box_slabs_interval as slabs_interval,
    ray_box_slabs_exact as slabs_exact,
    ray_box_slope as slope,
    ray_box_slope_hit as slope_hit,
    ray_box_slabs_obb as slabs_obb,
    ray_box_slabs_obb_interval as slabs_obb_interval,
    ray_box_kdop as kdop,
    ray_box_kdop_interval as kdop_interval,
    ray_box_convex_polyhedron as convex_polyhedron,
    ray_box_convex_polyhedron_interval as convex_polyhedron_interval,
)

__all__ = ["slabs", "slabs_interval", "slabs_exact", "slope", "slope_hit", "slabs_obb", "slabs_obb_interval", "kdop", "kdop_interval", "convex_polyhedron", "convex_polyhedron_interval"]
