"""Ray/box (RTR4 §22.7): slabs for AABBs, OBBs, k-DOPs and convex polyhedra, and the ray slope
method."""

from __future__ import annotations

import numpy as np

from . import _isect
from ._doc import BOOL, BOXES, HIT, KDOPS, OBBS, RAY, SOLID, doc
from ._prep import call
from ._types import ArrayLike, Bools, Hits, Intervals

_INTERVAL = (
    "hit : bool (N,)\n"
    "t_enter, t_exit : float (N,)\n"
    "    The clipped parameter interval of the ray inside the closed solid (``t_exit`` is the\n"
    "    book's exit point for an origin inside); NaN where ``hit`` is False."
)
_SLABS = (
    "Conservative, not exact (the prescribed rule shared with the SIMD batch kernels): every\n"
    "slab parameter is widened by ``2 gamma_3``, so a true hit (touching, grazing) is never\n"
    "missed; a hit may be reported for a segment passing within ``11u |bound - o|`` of a face.\n"
    "On a hit ``t_exact - 11u |t_exact| <= t <= t_exact``. ``ray_box_slabs_exact`` decides\n"
    "exactly."
)
_CERT = (
    "Exact decision (each plane crossing with a forward error bound, the interval clipped\n"
    "widened and narrowed, rationals for the rare cases in between). ``t`` is never later\n"
    "than the exact entry, ``0 <= t_exact - t <= 20u K`` (Rust module docs: a few ulps of the\n"
    "problem's scale over the sine of the crossing angle)."
)
_POLY = (
    "normals : (P, 3), d : (P,)\n"
    "    One convex polyhedron for every ray, the intersection of the half-spaces\n"
    "    ``n . x + d <= 0`` (outward normals, any non-zero length, finite)\n"
    "    (``geom::ConvexPolyhedron::from_planes``)."
)
_KD = KDOPS.format(p="kdop_")
_BOX = BOXES.format(p="box_")
_OBB = OBBS.format(p="")


def _c(native, **kw):
    return call(native, **kw)


@doc("Rays against AABBs by the slabs method (Kay-Kajiya; RTR4 §22.7.1).", [RAY, _BOX], HIT, _SLABS,
     "``isect::{f32,f64}::query::ray_box::slabs``; for one ray against N boxes the SIMD slice\n"
     "driver ``isect::{f32,f64}::batch::ray_aabb_many`` (the same rule, bit for bit).", SOLID)
def ray_box_slabs(origins: ArrayLike, dirs: ArrayLike, box_min: ArrayLike, box_max: ArrayLike,
                  t_min: ArrayLike = 0.0, t_max: ArrayLike = np.inf) -> Hits:
    return _c(_isect.ray_box_slabs, origins=origins, dirs=dirs, box_min=box_min, box_max=box_max, t_min=t_min,
              t_max=t_max)


@doc("Rays against AABBs: the clipped interval by the slab rule (RTR4 §22.7.1).", [RAY, _BOX], _INTERVAL,
     _SLABS.replace("On a hit", "The interval contains the exact one;"),
     "``isect::{f32,f64}::query::ray_box::slabs_interval``", SOLID)
def ray_box_slabs_interval(origins: ArrayLike, dirs: ArrayLike, box_min: ArrayLike, box_max: ArrayLike,
                           t_min: ArrayLike = 0.0, t_max: ArrayLike = np.inf) -> Intervals:
    return _c(_isect.ray_box_slabs_interval, origins=origins, dirs=dirs, box_min=box_min, box_max=box_max,
              t_min=t_min, t_max=t_max)


@doc("Whether each ray segment meets each closed AABB, exact (RTR4 §22.7.1 without divisions).", [RAY, _BOX],
     BOOL, "Exact decision on every finite input (filtered f64 comparisons, rational fallback).",
     "``isect::{f32,f64}::query::ray_box::slabs_exact``", SOLID)
def ray_box_slabs_exact(origins: ArrayLike, dirs: ArrayLike, box_min: ArrayLike, box_max: ArrayLike,
                        t_min: ArrayLike = 0.0, t_max: ArrayLike = np.inf) -> Bools:
    return _c(_isect.ray_box_slabs_exact, origins=origins, dirs=dirs, box_min=box_min, box_max=box_max,
              t_min=t_min, t_max=t_max)


_SLOPE = (
    "Conservative: a true hit is never missed; a reported hit implies the exact segment meets\n"
    "the box grown on every side by ``16u (B + max|o| + T max|d|) + 4 MIN_POSITIVE`` (B the\n"
    "largest box coordinate, T the largest finite interval end; ``SlopeRay`` docs)."
)


@doc("Rays against AABBs by the ray slope method (Eisemann et al.; RTR4 §22.7.2).", [RAY, _BOX], BOOL, _SLOPE,
     "``isect::{f32,f64}::query::ray_box::slope`` with ``SlopeRay::new`` once per ray (once\n"
     "per call when one ray broadcasts).", SOLID)
def ray_box_slope(origins: ArrayLike, dirs: ArrayLike, box_min: ArrayLike, box_max: ArrayLike,
                  t_min: ArrayLike = 0.0, t_max: ArrayLike = np.inf) -> Bools:
    return _c(_isect.ray_box_slope, origins=origins, dirs=dirs, box_min=box_min, box_max=box_max, t_min=t_min,
              t_max=t_max)


@doc("Rays against AABBs by the ray slope method, with the hit distance (RTR4 §22.7.2).", [RAY, _BOX], HIT,
     _SLOPE + "\nOn a hit of the exact box, ``t`` equals the ``ray_box_slabs`` hit.",
     "``isect::{f32,f64}::query::ray_box::slope_hit`` with ``SlopeRay::new``", SOLID)
def ray_box_slope_hit(origins: ArrayLike, dirs: ArrayLike, box_min: ArrayLike, box_max: ArrayLike,
                      t_min: ArrayLike = 0.0, t_max: ArrayLike = np.inf) -> Hits:
    return _c(_isect.ray_box_slope_hit, origins=origins, dirs=dirs, box_min=box_min, box_max=box_max,
              t_min=t_min, t_max=t_max)


@doc("Rays against OBBs by the slabs method (RTR4 §22.7.1, the book's OBB form).", [RAY, _OBB], HIT,
     _CERT, "``isect::{f32,f64}::query::ray_box::slabs_obb``",
     SOLID + "\nThe set is the parallelepiped ``|a_k . (x - c)| <= h_k`` of the axes as given.")
def ray_box_slabs_obb(origins: ArrayLike, dirs: ArrayLike, centers: ArrayLike, axes: ArrayLike, halves: ArrayLike,
                      t_min: ArrayLike = 0.0, t_max: ArrayLike = np.inf) -> Hits:
    return _c(_isect.ray_box_slabs_obb, origins=origins, dirs=dirs, centers=centers, axes=axes, halves=halves,
              t_min=t_min, t_max=t_max)


@doc("Rays against OBBs: the clipped interval (RTR4 §22.7.1).", [RAY, _OBB], _INTERVAL,
     _CERT + " The upper end obeys the mirror bound.", "``isect::{f32,f64}::query::ray_box::slabs_obb_interval``",
     SOLID)
def ray_box_slabs_obb_interval(origins: ArrayLike, dirs: ArrayLike, centers: ArrayLike, axes: ArrayLike,
                               halves: ArrayLike, t_min: ArrayLike = 0.0, t_max: ArrayLike = np.inf) -> Intervals:
    return _c(_isect.ray_box_slabs_obb_interval, origins=origins, dirs=dirs, centers=centers, axes=axes,
              halves=halves, t_min=t_min, t_max=t_max)


@doc("Rays against k-DOPs by generalized slabs (RTR4 §22.7.1).", [RAY, _KD], HIT, _CERT,
     "``isect::{f32,f64}::query::ray_box::kdop::<N>`` (N = K/2 from the arrays' width)", SOLID)
def ray_box_kdop(origins: ArrayLike, dirs: ArrayLike, kdop_min: ArrayLike, kdop_max: ArrayLike,
                 t_min: ArrayLike = 0.0, t_max: ArrayLike = np.inf) -> Hits:
    return _c(_isect.ray_box_kdop, origins=origins, dirs=dirs, kdop_min=kdop_min, kdop_max=kdop_max, t_min=t_min,
              t_max=t_max)


@doc("Rays against k-DOPs: the clipped interval (RTR4 §22.7.1).", [RAY, _KD], _INTERVAL, _CERT,
     "``isect::{f32,f64}::query::ray_box::kdop_interval::<N>``", SOLID)
def ray_box_kdop_interval(origins: ArrayLike, dirs: ArrayLike, kdop_min: ArrayLike, kdop_max: ArrayLike,
                          t_min: ArrayLike = 0.0, t_max: ArrayLike = np.inf) -> Intervals:
    return _c(_isect.ray_box_kdop_interval, origins=origins, dirs=dirs, kdop_min=kdop_min, kdop_max=kdop_max,
              t_min=t_min, t_max=t_max)


@doc("Rays against one convex polyhedron by Cyrus-Beck clipping (RTR4 §22.7.1).", [RAY, _POLY], HIT, _CERT,
     "``isect::{f32,f64}::query::ray_box::convex_polyhedron``", SOLID)
def ray_box_convex_polyhedron(origins: ArrayLike, dirs: ArrayLike, normals: ArrayLike, d: ArrayLike,
                              t_min: ArrayLike = 0.0, t_max: ArrayLike = np.inf) -> Hits:
    return _c(_isect.ray_box_convex_polyhedron, origins=origins, dirs=dirs, normals=normals, d=d, t_min=t_min,
              t_max=t_max)


@doc("Rays against one convex polyhedron: the clipped interval (RTR4 §22.7.1).", [RAY, _POLY], _INTERVAL, _CERT,
     "``isect::{f32,f64}::query::ray_box::convex_polyhedron_interval``", SOLID)
def ray_box_convex_polyhedron_interval(origins: ArrayLike, dirs: ArrayLike, normals: ArrayLike, d: ArrayLike,
                                       t_min: ArrayLike = 0.0, t_max: ArrayLike = np.inf) -> Intervals:
    return _c(_isect.ray_box_convex_polyhedron_interval, origins=origins, dirs=dirs, normals=normals, d=d,
              t_min=t_min, t_max=t_max)
