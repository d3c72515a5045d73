"""``isect::{f32,f64}::query::ray_triangle`` as a Python module: the flat functions
``isect.ray_triangle_<method>`` under their Rust names."""

from __future__ import annotations

from ._ray_triangle import (
    ray_triangle_moller_trumbore as moller_trumbore,
    ray_triangle_moller_trumbore_culling as moller_trumbore_culling,
    ray_triangle_with_normal as with_normal,
    ray_triangle_watertight as watertight,
)

__all__ = ["moller_trumbore", "moller_trumbore_culling", "with_normal", "watertight"]
