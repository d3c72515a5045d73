"""``isect::{f32,f64}::query::obb_obb`` as a Python module: the flat functions
``isect.obb_obb_<method>`` under their Rust names."""

from __future__ import annotations

from ._obb_obb import (
    obb_obb_sat as sat,
    obb_obb_sat_exact as sat_exact,
)

__all__ = ["sat", "sat_exact"]
