"""Type aliases of the public functions' arguments and results."""

from __future__ import annotations

from typing import Any, Tuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["ArrayLike", "Bools", "Floats", "Classes", "Hits", "Intervals", "TriHits", "Ints"]

Bools = NDArray[np.bool_]
Floats = NDArray[np.floating[Any]]
Classes = NDArray[np.int8]
Ints = NDArray[np.int32]
Hits = Tuple[Bools, Floats]
Intervals = Tuple[Bools, Floats, Floats]
TriHits = Tuple[Bools, Floats, Floats, Floats]
