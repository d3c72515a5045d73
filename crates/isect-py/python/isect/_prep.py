"""Argument conversion shared by every wrapper: dtype, contiguity, and a clear ValueError."""

from __future__ import annotations

from typing import Any

import numpy as np

_FLOATS = (np.dtype(np.float32), np.dtype(np.float64))


def _one(x: Any, name: str) -> np.ndarray:
    if isinstance(x, np.ndarray):
        if x.dtype not in _FLOATS:
            raise ValueError(
                f"{name}: dtype {x.dtype} is not supported; pass float32 or float64"
            )
        return x
    try:
        a = np.asarray(x, dtype=np.float64)
    except (TypeError, ValueError) as e:
        raise ValueError(f"{name}: cannot be read as a float array ({e})") from None
    return a


def prep(*named: tuple[str, Any]) -> list[np.ndarray]:
    """Converts each ``(name, value)`` to a C-contiguous array of one shared dtype.

    NumPy arrays must already be float32 or float64; Python numbers and lists are read as
    float64. The shared dtype is float32 when every NumPy array given is float32 (lists and
    numbers then follow it), else float64.
    """
    arrays = [(_one(x, name), isinstance(x, np.ndarray)) for name, x in named]
    given = [a.dtype for a, is_np in arrays if is_np]
    dtype = np.float32 if given and all(d == np.float32 for d in given) else np.float64
    # "A": aligned too. A C-contiguous view at an odd byte offset (np.frombuffer(..., offset=1))
    # is copied here; the native layer reads these buffers as typed Rust slices.
    return [np.require(a, dtype=dtype, requirements="CA") for a, _ in arrays]


def call(native: Any, **named: Any) -> Any:
    """Converts the keyword arguments with :func:`prep` (in order) and calls ``native`` with
    them positionally. ``None`` and strings pass through unconverted (optional arguments,
    option names)."""
    names = [k for k, v in named.items() if v is not None and not isinstance(v, str)]
    arrays = dict(zip(names, prep(*[(k, named[k]) for k in names])))
    return native(*[arrays.get(k, named[k]) for k in named])
