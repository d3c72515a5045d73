"""``isect::{f32,f64}::query::sphere_sphere`` as a Python module: the flat functions
``isect.sphere_sphere_<method>`` under their Rust names."""

from __future__ import annotations

from ._sphere_sphere import (
    sphere_sphere_overlap as overlap,
    sphere_sphere_overlap_exact as overlap_exact,
)

__all__ = ["overlap", "overlap_exact"]
