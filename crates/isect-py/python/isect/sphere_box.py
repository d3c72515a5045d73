"""``isect::{f32,f64}::query::sphere_box`` as a Python module: the flat functions
``isect.sphere_box_<method>`` under their Rust names."""

from __future__ import annotations

from ._sphere_box import (
    sphere_box_arvo as arvo,
    sphere_box_quick_reject as quick_reject,
    sphere_box_branchless as branchless,
    sphere_box_sphere_aabb_exact as sphere_aabb_exact,
    sphere_box_sphere_obb as sphere_obb,
    sphere_box_sphere_obb_exact as sphere_obb_exact,
)

__all__ = ["arvo", "quick_reject", "branchless", "sphere_aabb_exact", "sphere_obb", "sphere_obb_exact"]
