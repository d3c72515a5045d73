import numpy as np
import pytest

import isect


def test_degenerate_triangles_both_dtypes():
    tris = np.array(
        [[[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 0, 0], [1, 1, 1], [2, 2, 2]]], dtype=np.float32
    )
    assert isect.triangle_is_degenerate(tris).tolist() == [False, True]
    assert isect.triangle_is_degenerate(tris.astype(np.float64)).tolist() == [False, True]
    # One row broadcasts.
    assert isect.triangle_is_degenerate(tris[1]).tolist() == [True]


def test_errors_name_the_argument():
    with pytest.raises(ValueError, match="tris"):
        isect.triangle_is_degenerate(np.zeros((2, 3), dtype=np.float32))
    with pytest.raises(ValueError, match="tris.*not finite"):
        isect.triangle_is_degenerate(np.full((1, 3, 3), np.nan))
    with pytest.raises(ValueError, match="dtype"):
        isect.triangle_is_degenerate(np.zeros((1, 3, 3), dtype=np.int32))
