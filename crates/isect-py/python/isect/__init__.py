"""isect: the intersection tests of RTR4 chapter 22, vectorized over NumPy arrays.

Conventions (the same as the Rust library):

- Every function takes arrays of rows -- ``(N, 3)`` points, ``(N, 3, 3)`` triangles,
  ``(N,)`` radii -- and an argument with a single row (shape ``(3,)``, a number, ...)
  broadcasts against the others, so one call tests N pairs or one ray against N objects.
- float32 and float64 are both served natively; if every array is float32 the float32
  kernels run, else float64. Other dtypes raise ``ValueError``.
- A wrong shape, a NaN or an infinity raises ``ValueError`` naming the argument.
- Closed sets: touching counts as overlap and a grazing ray hits.
- Ray hits come back as ``(hit, t)`` arrays (``t`` is NaN where ``hit`` is False);
  classifications as int8 arrays of ``OUTSIDE``, ``INSIDE``, ``INTERSECTING``.
- The GIL is released while the kernels run, over all cores.
"""

from __future__ import annotations

import numpy as np

from . import _isect
from ._isect import INSIDE, INTERSECTING, OUTSIDE
from ._prep import prep

__all__ = ["OUTSIDE", "INSIDE", "INTERSECTING", "triangle_is_degenerate"]


def triangle_is_degenerate(tris) -> np.ndarray:
    """Whether each triangle of ``tris`` (shape ``(N, 3, 3)``) has exactly collinear vertices.

    Exact: decided with robust orientation predicates on the given coordinates.
    """
    (tris,) = prep(("tris", tris))
    return _isect.triangle_is_degenerate(tris)
