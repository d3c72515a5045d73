"""``isect::{f32,f64}::query::frustum`` as a Python module: the flat functions
``isect.frustum_<method>`` under their Rust names."""

from __future__ import annotations

from ._frustum import (
    frustum_frustum_sphere as frustum_sphere,
    frustum_frustum_sphere_exact as frustum_sphere_exact,
    frustum_frustum_aabb as frustum_aabb,
    frustum_frustum_aabb_exact as frustum_aabb_exact,
    frustum_frustum_obb as frustum_obb,
    frustum_frustum_obb_exact as frustum_obb_exact,
    frustum_frustum_point as frustum_point,
    frustum_from_view_projection as from_view_projection,
)

__all__ = ["frustum_sphere", "frustum_sphere_exact", "frustum_aabb", "frustum_aabb_exact", "frustum_obb", "frustum_obb_exact", "frustum_point", "from_view_projection"]
