"""``isect::{f32,f64}::query::ray_sphere`` as a Python module: the flat functions
``isect.ray_sphere_<method>`` under their Rust names."""

from __future__ import annotations

from ._ray_sphere import (
    ray_sphere_algebraic as algebraic,
    ray_sphere_algebraic_interval as algebraic_interval,
    ray_sphere_geometric as geometric,
    ray_sphere_intersects_exact as intersects_exact,
)

__all__ = ["algebraic", "algebraic_interval", "geometric", "intersects_exact"]
