"""``isect::{f32,f64}::query::triangle_box`` as a Python module: the flat functions
``isect.triangle_box_<method>`` under their Rust names."""

from __future__ import annotations

from ._triangle_box import (
    triangle_box_sat as sat,
    triangle_box_sat_exact as sat_exact,
)

__all__ = ["sat", "sat_exact"]
