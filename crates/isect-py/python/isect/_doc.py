"""Docstring assembly: every public function states the same things in the same order
(what it does, argument shapes, returns, exactness, the Rust function it calls, the shared
rules), built here from short pieces so the wording stays consistent."""

from __future__ import annotations

from typing import Callable, Sequence, TypeVar

F = TypeVar("F", bound=Callable[..., object])

RAY = (
    "origins, dirs : (N, 3)\n"
    "    Ray origins and directions: finite, ``dirs`` non-zero (any length; ``t`` is measured\n"
    "    in multiples of ``dirs``).\n"
    "t_min, t_max : (N,) or scalar, default 0 and inf\n"
    "    The closed interval of ``t`` that counts as the ray. Infinities are allowed, NaN is\n"
    "    not, and ``t_min <= t_max``."
)
SPHERES = (
    "{p}centers : (N, 3), {p}radii : (N,) or scalar\n"
    "    Closed balls: finite centres, finite radii ``>= 0`` (zero is a point)."
)
BOXES = (
    "{p}min, {p}max : (N, 3)\n"
    "    Closed axis-aligned boxes by their corners: finite, ``min <= max`` on every axis\n"
    "    (flat boxes are allowed)."
)
OBBS = (
    "{p}centers : (N, 3), {p}axes : (N, 3, 3), {p}halves : (N, 3)\n"
    "    Closed oriented boxes: ``axes[i, k]`` is the k-th axis of box i; the three axes must\n"
    "    be orthonormal within ``3.5e-4`` (float32) / ``1.5e-8`` (float64), either handedness\n"
    "    (the rule of ``geom::Obb::new``); half-extents finite and ``>= 0``."
)
TRIS = (
    "{p} : (N, 3, 3)\n"
    "    Triangles, ``{p}[i, k]`` is vertex k of triangle i; finite (zero-area allowed)."
)
PLANES = (
    "normals : (N, 3), d : (N,) or scalar\n"
    "    Planes ``normal . x + d = 0`` as given (not normalized; any non-zero length), the\n"
    "    side the normal points to being *outside*. Finite; normals non-zero."
)
FRUSTUM = (
    "view_proj : (4, 4) or (N, 4, 4)\n"
    "    World-to-clip matrices in math convention, ``M[row, col]`` acting on column vectors\n"
    "    ``M @ (x, y, z, 1)`` (a row-major NumPy array of the matrix as written on paper;\n"
    "    converted to glam's column-major form). The frustum is built by\n"
    "    ``Frustum::from_view_projection_rect``: six planes with outward normals (left, right,\n"
    "    bottom, top, near, far) and eight corners. A singular matrix, or one whose corners\n"
    "    lie at infinity, raises ValueError.\n"
    "depth : {'zero_to_one', 'neg_one_to_one'}, keyword, default 'zero_to_one'\n"
    "    Clip-space depth range: Direct3D / Vulkan / Metal / wgpu, or OpenGL.\n"
    "ndc_min, ndc_max : (2,) or (N, 2), keyword, optional\n"
    "    A screen rectangle in normalized device coordinates (x right, y up, inside\n"
    "    ``[-1, 1]``, ``min < max``): the sub-frustum it selects (picking). Default: the\n"
    "    whole screen."
)
KDOPS = (
    "{p}min, {p}max : (N, K/2)\n"
    "    k-DOPs as slab intervals ``[min_i, max_i]`` of ``n_i . x`` over the volume, with the\n"
    "    library's fixed integer normals (``geom::Kdop::normal``): 3 slabs (6-DOP, the axes),\n"
    "    7 (14-DOP: axes, cube diagonals), 9 (18-DOP: axes, edge directions) or 13 (26-DOP);\n"
    "    K is inferred from the width (other widths raise ValueError). Finite, min <= max."
)

HIT = (
    "hit : bool (N,)\n"
    "t : float (N,)\n"
    "    The ray parameter of the hit, NaN where ``hit`` is False."
)
TRI_HIT = (
    "hit : bool (N,)\n"
    "t, u, v : float (N,)\n"
    "    The ray parameter and the barycentrics of ``v1`` and ``v2``: the point is\n"
    "    ``(1 - u - v) v0 + u v1 + v v2``. NaN where ``hit`` is False."
)
BOOL = "bool (N,)"
CLASS = (
    "int8 (N,)\n"
    "    ``isect.OUTSIDE`` (0), ``isect.INSIDE`` (1) or ``isect.INTERSECTING`` (2; touching\n"
    "    counts here)."
)

SOLID = (
    "A solid volume: the hit is the first point of the closed solid in ``[t_min, t_max]``,\n"
    "``t = max(t_enter, t_min)``; an origin inside (or on the boundary) hits at ``t_min``."
)

COMMON = (
    "Shared rules (see ``help(isect)``): every argument has N rows or a single row, which\n"
    "broadcasts (N = 0 gives empty results). float32 kernels run when every array argument is\n"
    "float32, else float64 (lists and numbers follow; other dtypes raise ValueError); output\n"
    "floats have that dtype. Closed sets: touching is overlap, a grazing ray hits. A wrong\n"
    "shape, a wrong dtype, NaN, infinity (where not allowed) or a value the library's\n"
    "constructors reject raises ValueError naming the argument and the row. The GIL is\n"
    "released while the kernel runs on all cores."
)


def doc(
    summary: str,
    args: Sequence[str],
    returns: str,
    exact: str,
    rust: str,
    notes: str = "",
) -> Callable[[F], F]:
    """Decorator: sets the function's docstring from the pieces."""

    def wrap(f: F) -> F:
        parts = [summary.strip(), ""]
        if notes:
            parts += [notes.strip(), ""]
        parts += ["Parameters", "----------", *[a.strip() for a in args], ""]
        parts += ["Returns", "-------", returns.strip(), ""]
        parts += ["Exactness", "---------", exact.strip(), ""]
        parts += ["Rust", "----", rust.strip(), "", COMMON]
        f.__doc__ = "\n".join(parts)
        return f

    return wrap
