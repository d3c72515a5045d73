import isect


def test_imports():
    assert isect is not None
