"""Ray/sphere (RTR4 §22.6): the algebraic and geometric solutions, exact decisions."""

from __future__ import annotations

import numpy as np

from . import _isect
from ._doc import BOOL, HIT, RAY, SOLID, SPHERES, doc
from ._prep import call
from ._types import ArrayLike, Bools, Hits, Intervals

_ARGS = [RAY, SPHERES.format(p="")]
_EXACT = (
    "Exact decision (agrees with rational arithmetic on every finite input, tangency and an\n"
    "end exactly on the surface included): filtered polynomial signs, then f64, then\n"
    "rationals. ``t`` is the rounded root clamped to ``[t_min, t_max]``, within\n"
    "``(8u (B + S) + 2 min(sqrt(E), E / S)) / a + 8u |t|`` of the exact entry (Rust module\n"
    "docs; larger only near tangency); exactly ``t_min`` when the ray starts in the ball."
)
_RULE = SOLID + "\nA tangent ray hits. Zero radius: hit iff the ray passes through the centre."
_INTERVAL = (
    "hit : bool (N,)\n"
    "t_enter, t_exit : float (N,)\n"
    "    The clipped parameter interval inside the closed ball (``t_exit`` is the exit, or\n"
    "    ``t_max`` when the segment ends inside: the book's exit point for an origin inside);\n"
    "    NaN where ``hit`` is False."
)


@doc("Rays against spheres by the algebraic solution of the quadratic (RTR4 §22.6.1).", _ARGS, HIT, _EXACT,
     "``isect::{f32,f64}::query::ray_sphere::algebraic``", _RULE)
def ray_sphere_algebraic(origins: ArrayLike, dirs: ArrayLike, centers: ArrayLike, radii: ArrayLike,
                         t_min: ArrayLike = 0.0, t_max: ArrayLike = np.inf) -> Hits:
    return call(_isect.ray_sphere_algebraic, origins=origins, dirs=dirs, centers=centers, radii=radii,
                t_min=t_min, t_max=t_max)


@doc("Rays against spheres: the clipped interval inside the ball, algebraic solution (RTR4 §22.6.1).", _ARGS,
     _INTERVAL, _EXACT.replace("``t`` is", "Both ends are"),
     "``isect::{f32,f64}::query::ray_sphere::algebraic_interval``", _RULE)
def ray_sphere_algebraic_interval(origins: ArrayLike, dirs: ArrayLike, centers: ArrayLike, radii: ArrayLike,
                                  t_min: ArrayLike = 0.0, t_max: ArrayLike = np.inf) -> Intervals:
    return call(_isect.ray_sphere_algebraic_interval, origins=origins, dirs=dirs, centers=centers, radii=radii,
                t_min=t_min, t_max=t_max)


@doc("Rays against spheres by the book's optimized geometric solution with early rejections (RTR4 §22.6.2).",
     _ARGS, HIT, _EXACT, "``isect::{f32,f64}::query::ray_sphere::geometric``", _RULE)
def ray_sphere_geometric(origins: ArrayLike, dirs: ArrayLike, centers: ArrayLike, radii: ArrayLike,
                         t_min: ArrayLike = 0.0, t_max: ArrayLike = np.inf) -> Hits:
    return call(_isect.ray_sphere_geometric, origins=origins, dirs=dirs, centers=centers, radii=radii,
                t_min=t_min, t_max=t_max)


@doc("Whether each ray segment meets each closed ball (RTR4 §22.6, the decision alone).", _ARGS, BOOL,
     "Exact decision (filtered f64 polynomial signs, rational fallback).",
     "``isect::{f32,f64}::query::ray_sphere::intersects_exact``", _RULE)
def ray_sphere_intersects_exact(origins: ArrayLike, dirs: ArrayLike, centers: ArrayLike, radii: ArrayLike,
                                t_min: ArrayLike = 0.0, t_max: ArrayLike = np.inf) -> Bools:
    return call(_isect.ray_sphere_intersects_exact, origins=origins, dirs=dirs, centers=centers, radii=radii,
                t_min=t_min, t_max=t_max)
