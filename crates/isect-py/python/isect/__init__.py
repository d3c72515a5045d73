"""isect: the intersection tests of RTR4 chapter 22, vectorized over NumPy arrays."""

from ._isect import *  # noqa: F401,F403
