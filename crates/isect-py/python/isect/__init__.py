"""isect: the intersection tests of RTR4 chapter 22, vectorized over NumPy arrays.

Every function runs one query of the Rust library ``isect`` over N rows at once and is named
after it: ``isect.<file>_<method>`` calls ``isect::{f32,f64}::query::<file>::<method>``, and
the submodule ``isect.<file>`` holds the same functions under their Rust names
(``isect.ray_sphere.algebraic is isect.ray_sphere_algebraic``).

Arguments
---------
- Shapes are arrays of rows: points and directions ``(N, 3)``; radii ``(N,)``; boxes as
  ``box_min (N, 3)``, ``box_max (N, 3)``; oriented boxes as ``centers (N, 3)``,
  ``axes (N, 3, 3)`` (``axes[i, k]`` is axis k of box i) and ``halves (N, 3)``; triangles
  ``(N, 3, 3)`` (``tris[i, k]`` is vertex k); planes as ``normals (N, 3)`` and ``d (N,)``
  (``n . x + d = 0``, the normal's side outside); k-DOPs as ``mins (N, K/2)``,
  ``maxs (N, K/2)`` with K inferred from the width (3, 7, 9, 13 slabs = K 6, 14, 18, 26); one
  polygon as its vertices ``(M, 3)`` (N rays against it); a frustum as a ``(4, 4)``
  view-projection matrix in math convention (``M[row, col]``, acting on column vectors) with
  ``depth="zero_to_one"`` or ``"neg_one_to_one"`` and optionally a screen rectangle
  ``ndc_min``, ``ndc_max``.
- Rays are ``origins``, ``dirs`` and the closed interval ``t_min=0.0``, ``t_max=inf``
  (keywords or trailing positional arguments; scalars or ``(N,)``).
- Broadcasting: an argument with a single row (shape ``(3,)``, ``(4, 4)``, a number, ...)
  is used for every row, so one call tests N pairs, or one ray against N objects. N = 0
  returns empty arrays.
- dtype: if every NumPy array argument is float32 the float32 kernels (``isect::f32``) run,
  else float64 (``isect::f64``); lists and numbers follow. Other dtypes (integers, complex,
  float16, bool) raise ``ValueError``; output floats have the kernel's dtype.

Results
-------
- Overlap tests: ``bool (N,)``.
- Classifications: ``int8 (N,)`` of ``OUTSIDE`` (0), ``INSIDE`` (1), ``INTERSECTING`` (2).
- Ray queries: ``(hit, t)`` with ``t`` NaN where ``hit`` is False; ray/triangle
  ``(hit, t, u, v)``; ``*_interval`` forms ``(hit, t_enter, t_exit)``.
- Triangle/triangle intersection sets: ``(kind, points (N, 6, 3), count)``.

Conventions (the library's)
---------------------------
- Closed sets: touching is overlap, a grazing ray hits, the ray interval is closed.
- Ray against a solid volume: the hit is the first point of the solid within
  ``[t_min, t_max]``; an origin inside hits at ``t = t_min``.
- A ray lying in a triangle's or polygon's plane does not hit it.
- Plane classification: with ``s = n . c + d`` and ``e`` the volume's extent along ``n``,
  Outside if ``s - e > 0``, Inside if ``s + e < 0``, else Intersecting.
- Exactness: each docstring says whether the decision is exact (agrees with rational
  arithmetic on every finite input, touching included) or in which direction and by how much
  a fast method may err; ``*_exact`` siblings are exact.

Validation
----------
A wrong shape or dtype, NaN or infinity (infinite ``t_min``/``t_max`` are allowed), a zero
direction or plane normal, a negative radius or half-extent, ``t_min > t_max``, a box with
``min > max``, OBB axes that are not orthonormal (the rule of ``geom::Obb::new``), or a
singular frustum matrix raise ``ValueError`` naming the argument and the row. The checks are
fused into the kernel loop (one pass over the data).

Bounding volumes and meshes
---------------------------
``isect.load(path)`` reads a mesh file into an ``isect.Mesh`` (``vertices (V, 3) float32``,
``faces (F, 3) uint32``). ``aabb``, ``kdop``, ``bounding_sphere``, ``convex_hull`` and ``obb``
bound an ``(N, 3)`` float32/float64 point array, or a mesh (``isect.Mesh`` or any object with
``vertices`` and ``faces``, e.g. a ``trimesh.Trimesh``: its referenced vertices only), and return
frozen objects with read-only NumPy fields and ``.volume``, ``.area``, ``.mean_width``;
``hit_probability(inner, outer)`` gives the relative hit probabilities of RTR4 §22.4. Every
returned volume contains every point in exact arithmetic.

Threads
-------
The GIL is released while the kernels run, in parallel over all cores (rayon); results do not
depend on the thread count (``RAYON_NUM_THREADS``). The hot one-against-many and pairwise
calls (``sphere_box_arvo``, ``aabb_aabb_overlap``, ``ray_box_slabs``,
``ray_triangle_moller_trumbore``) run the library's SIMD batch drivers, which give the same
answers as the scalar functions. The bounding-volume constructions run on one thread and
release the GIL from 4096 points on (a smaller set takes a few microseconds, about what
releasing and retaking the GIL would cost); they read a C-contiguous float64 array in place
(float32 points are copied once into the library's 16-byte vectors).
"""

from __future__ import annotations

from . import _isect
from ._bound import (
    KDOP_KS,
    OBB_METHODS,
    SPHERE_METHODS,
    Aabb,
    BoundingVolume,
    HitProbability,
    Hull,
    Kdop,
    Obb,
    Sphere,
    aabb,
    area,
    bounding_sphere,
    convex_hull,
    hit_probability,
    kdop,
    mean_width,
    obb,
    volume,
)
from ._mesh import Mesh, MeshFileError, load
from ._aabb_aabb import aabb_aabb_overlap, aabb_aabb_overlap_center_half
from ._frustum import (
    frustum_frustum_aabb,
    frustum_frustum_aabb_exact,
    frustum_frustum_obb,
    frustum_frustum_obb_exact,
    frustum_frustum_point,
    frustum_frustum_sphere,
    frustum_frustum_sphere_exact,
    frustum_from_view_projection,
)
from ._isect import INSIDE, INTERSECTING, OUTSIDE
from ._kdop_kdop import kdop_kdop_overlap, kdop_kdop_overlap_translated, kdop_kdop_overlap_translated_exact
from ._obb_obb import obb_obb_sat, obb_obb_sat_exact
from ._plane_box import (
    plane_box_plane_aabb,
    plane_box_plane_aabb_exact,
    plane_box_plane_obb,
    plane_box_plane_obb_exact,
    plane_box_plane_sphere,
    plane_box_plane_sphere_exact,
)
from ._prep import prep
from ._ray_box import (
    ray_box_convex_polyhedron,
    ray_box_convex_polyhedron_interval,
    ray_box_kdop,
    ray_box_kdop_interval,
    ray_box_slabs,
    ray_box_slabs_exact,
    ray_box_slabs_interval,
    ray_box_slabs_obb,
    ray_box_slabs_obb_interval,
    ray_box_slope,
    ray_box_slope_hit,
)
from ._ray_polygon import (
    ray_polygon_crossings,
    ray_polygon_point_in_polygon_crossings,
    ray_polygon_winding_number,
    ray_polygon_winding_number_2d,
)
from ._ray_sphere import (
    ray_sphere_algebraic,
    ray_sphere_algebraic_interval,
    ray_sphere_geometric,
    ray_sphere_intersects_exact,
)
from ._ray_triangle import (
    ray_triangle_moller_trumbore,
    ray_triangle_moller_trumbore_culling,
    ray_triangle_watertight,
    ray_triangle_with_normal,
)
from ._sat import (
    Aabbs,
    ConvexPolyhedron,
    Frusta,
    Obbs,
    Triangles,
    sat_cache,
    sat_overlap,
    sat_overlap_cached,
    sat_overlap_exact,
    sat_separated_on_axis,
    sat_separating_axis,
)
from ._sphere_box import (
    sphere_box_arvo,
    sphere_box_branchless,
    sphere_box_quick_reject,
    sphere_box_sphere_aabb_exact,
    sphere_box_sphere_obb,
    sphere_box_sphere_obb_exact,
)
from ._sphere_sphere import sphere_sphere_overlap, sphere_sphere_overlap_exact
from ._triangle_box import triangle_box_sat, triangle_box_sat_exact
from ._triangle_triangle import (
    triangle_triangle_guigue_devillers,
    triangle_triangle_intersection,
    triangle_triangle_moller,
)
from . import (  # noqa: E402  (the submodules mirroring the Rust paths)
    aabb_aabb,
    frustum,
    kdop_kdop,
    obb_obb,
    plane_box,
    ray_box,
    ray_polygon,
    ray_sphere,
    ray_triangle,
    sat,
    sphere_box,
    sphere_sphere,
    triangle_box,
    triangle_triangle,
)

import numpy as np
from numpy.typing import ArrayLike


def batch_backend() -> str:
    """The SIMD instruction set of the library's batch kernels on this CPU: ``"scalar"``,
    ``"avx2"`` or ``"avx512"`` (``isect::f32::batch::best_backend``, detected once)."""
    return _isect.batch_backend()


def triangle_is_degenerate(tris: ArrayLike) -> np.ndarray:
    """Whether each triangle of ``tris`` (shape ``(N, 3, 3)``) has exactly collinear vertices.

    Exact: decided with robust orientation predicates on the given coordinates
    (``isect::{f32,f64}::geom::Triangle::is_degenerate``).
    """
    (tris,) = prep(("tris", tris))
    return _isect.triangle_is_degenerate(tris)


__all__ = [
    "OUTSIDE",
    "INSIDE",
    "INTERSECTING",
    "triangle_is_degenerate",
    # ray_sphere
    "ray_sphere_algebraic",
    "ray_sphere_algebraic_interval",
    "ray_sphere_geometric",
    "ray_sphere_intersects_exact",
    # ray_box
    "ray_box_slabs",
    "ray_box_slabs_interval",
    "ray_box_slabs_exact",
    "ray_box_slope",
    "ray_box_slope_hit",
    "ray_box_slabs_obb",
    "ray_box_slabs_obb_interval",
    "ray_box_kdop",
    "ray_box_kdop_interval",
    "ray_box_convex_polyhedron",
    "ray_box_convex_polyhedron_interval",
    # ray_triangle
    "ray_triangle_moller_trumbore",
    "ray_triangle_moller_trumbore_culling",
    "ray_triangle_with_normal",
    "ray_triangle_watertight",
    # ray_polygon
    "ray_polygon_crossings",
    "ray_polygon_winding_number",
    "ray_polygon_point_in_polygon_crossings",
    "ray_polygon_winding_number_2d",
    # plane_box
    "plane_box_plane_aabb",
    "plane_box_plane_aabb_exact",
    "plane_box_plane_obb",
    "plane_box_plane_obb_exact",
    "plane_box_plane_sphere",
    "plane_box_plane_sphere_exact",
    # triangle_box
    "triangle_box_sat",
    "triangle_box_sat_exact",
    # triangle_triangle
    "triangle_triangle_guigue_devillers",
    "triangle_triangle_moller",
    "triangle_triangle_intersection",
    # sphere_sphere
    "sphere_sphere_overlap",
    "sphere_sphere_overlap_exact",
    # sphere_box
    "sphere_box_arvo",
    "sphere_box_quick_reject",
    "sphere_box_branchless",
    "sphere_box_sphere_aabb_exact",
    "sphere_box_sphere_obb",
    "sphere_box_sphere_obb_exact",
    # aabb_aabb
    "aabb_aabb_overlap",
    "aabb_aabb_overlap_center_half",
    # kdop_kdop
    "kdop_kdop_overlap",
    "kdop_kdop_overlap_translated",
    "kdop_kdop_overlap_translated_exact",
    # obb_obb
    "obb_obb_sat",
    "obb_obb_sat_exact",
    # frustum
    "frustum_frustum_sphere",
    "frustum_frustum_sphere_exact",
    "frustum_frustum_aabb",
    "frustum_frustum_aabb_exact",
    "frustum_frustum_obb",
    "frustum_frustum_obb_exact",
    "frustum_frustum_point",
    "frustum_from_view_projection",
    # sat
    "Aabbs",
    "Obbs",
    "Triangles",
    "ConvexPolyhedron",
    "Frusta",
    "sat_overlap",
    "sat_overlap_exact",
    "sat_separating_axis",
    "sat_separated_on_axis",
    "sat_overlap_cached",
    "sat_cache",
    "batch_backend",
    # bounding volumes and meshes
    "Mesh",
    "MeshFileError",
    "load",
    "aabb",
    "kdop",
    "bounding_sphere",
    "convex_hull",
    "obb",
    "volume",
    "area",
    "mean_width",
    "hit_probability",
    "Aabb",
    "Kdop",
    "Sphere",
    "Hull",
    "Obb",
    "HitProbability",
    "BoundingVolume",
    "SPHERE_METHODS",
    "OBB_METHODS",
    "KDOP_KS",
]

