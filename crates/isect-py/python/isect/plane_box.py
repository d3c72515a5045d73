"""``isect::{f32,f64}::query::plane_box`` as a Python module: the flat functions
``isect.plane_box_<method>`` under their Rust names."""

from __future__ import annotations

from ._plane_box import (
    plane_box_plane_aabb as plane_aabb,
    plane_box_plane_aabb_exact as plane_aabb_exact,
    plane_box_plane_obb as plane_obb,
    plane_box_plane_obb_exact as plane_obb_exact,
    plane_box_plane_sphere as plane_sphere,
    plane_box_plane_sphere_exact as plane_sphere_exact,
)

__all__ = ["plane_aabb", "plane_aabb_exact", "plane_obb", "plane_obb_exact", "plane_sphere", "plane_sphere_exact"]
