"""Ray/triangle (RTR4 §22.8): Möller–Trumbore, back-face culling, stored normal, watertight."""

from __future__ import annotations

import numpy as np

from . import _isect
from ._doc import RAY, TRI_HIT, TRIS, doc
from ._prep import call
from ._types import ArrayLike, TriHits

_RULE = (
    "Closed triangles (edges and vertices belong to them). A ray lying in the triangle's\n"
    "plane never hits it, and a zero-area triangle is never hit."
)
_MT = (
    "Not exact: plain float arithmetic with no epsilon. The hit decision equals the exact one\n"
    "except within a thin band (a few ulps of the triple products' magnitudes) around the\n"
    "triangle's edges and the interval ends, where it may err either way; it is exact when\n"
    "the products are exact (coordinates on a coarse grid such as k/4, |k| <= 16). The Rust\n"
    "doc comment gives the bounds on the decision and on t, u, v."
)


@doc(
    "Ray/triangle by two-sided Möller–Trumbore (RTR4 §22.8.1-22.8.2, Eq. 22.15).",
    [RAY, TRIS.format(p="tris")],
    TRI_HIT,
    _MT,
    "``isect::{f32,f64}::query::ray_triangle::moller_trumbore``; for one ray against N\n"
    "triangles the SIMD slice driver ``isect::{f32,f64}::batch::ray_triangle_many`` (the same\n"
    "operations in the same order, bit for bit).",
    _RULE,
)
def ray_triangle_moller_trumbore(
    origins: ArrayLike, dirs: ArrayLike, tris: ArrayLike, t_min: ArrayLike = 0.0, t_max: ArrayLike = np.inf
) -> TriHits:
    return call(_isect.ray_triangle_moller_trumbore, origins=origins, dirs=dirs, tris=tris, t_min=t_min, t_max=t_max)


@doc(
    "Ray/triangle by Möller–Trumbore with back-face culling (RTR4 §22.8.2).",
    [RAY, TRIS.format(p="tris")],
    TRI_HIT,
    _MT + "\nIt may also err when the face orientation itself is within rounding of zero.",
    "``isect::{f32,f64}::query::ray_triangle::moller_trumbore_culling``",
    _RULE + "\nOnly front faces hit: those the ray sees counter-clockwise,\n"
    "``dirs . ((v1 - v0) x (v2 - v0)) < 0``.",
)
def ray_triangle_moller_trumbore_culling(
    origins: ArrayLike, dirs: ArrayLike, tris: ArrayLike, t_min: ArrayLike = 0.0, t_max: ArrayLike = np.inf
) -> TriHits:
    return call(
        _isect.ray_triangle_moller_trumbore_culling, origins=origins, dirs=dirs, tris=tris, t_min=t_min, t_max=t_max
    )


@doc(
    "Ray/triangle by the stored-normal Möller–Trumbore variant, two-sided (RTR4 §22.8.1, Eq. 22.16).",
    [RAY, TRIS.format(p="tris")],
    TRI_HIT,
    _MT,
    "``isect::{f32,f64}::query::ray_triangle::with_normal`` on\n"
    "``PrecomputedTriangle::new`` of each triangle (built per call).",
    _RULE,
)
def ray_triangle_with_normal(
    origins: ArrayLike, dirs: ArrayLike, tris: ArrayLike, t_min: ArrayLike = 0.0, t_max: ArrayLike = np.inf
) -> TriHits:
    return call(_isect.ray_triangle_with_normal, origins=origins, dirs=dirs, tris=tris, t_min=t_min, t_max=t_max)


@doc(
    "Watertight ray/triangle (Woop, Benthin, Wald 2013; RTR4 §22.8) with an exact hit decision.",
    [RAY, TRIS.format(p="tris")],
    TRI_HIT,
    "Exact decision: agrees with rational arithmetic on every finite input, so a ray through\n"
    "an edge shared by two triangles hits both and none slips between them. ``t, u, v`` are\n"
    "rounded (bounds in the Rust doc comment) and clamped to ``t in [t_min, t_max]``,\n"
    "``u, v >= 0``, ``u + v <= 1``.",
    "``isect::{f32,f64}::query::ray_triangle::watertight_pre`` with\n"
    "``WatertightRay::new`` built once per ray (once per call when one ray broadcasts).",
    _RULE,
)
def ray_triangle_watertight(
    origins: ArrayLike, dirs: ArrayLike, tris: ArrayLike, t_min: ArrayLike = 0.0, t_max: ArrayLike = np.inf
) -> TriHits:
    return call(_isect.ray_triangle_watertight, origins=origins, dirs=dirs, tris=tris, t_min=t_min, t_max=t_max)
