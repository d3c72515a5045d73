"""Generic tests over every function of the table (cases.py): shapes (N = 0, N = 1,
broadcasting), dtypes (float32, float64, mixed), one batch call equal to looping single-row
calls, every argument's errors, and hostile-but-valid inputs that must never panic."""

from __future__ import annotations

import inspect

import numpy as np
import pytest

import isect
from cases import BOUND_FUNCTIONS, FIXED, NOT_IN_TABLE, SPECS, Spec, mutations, row_shape

IDS = [s.name for s in SPECS]
N = 9


def eq(a, b):
    a, b = np.asarray(a), np.asarray(b)
    assert a.shape == b.shape, (a.shape, b.shape)
    if a.dtype.kind == "f":
        assert np.array_equal(a, b, equal_nan=True), (a, b)
    else:
        assert np.array_equal(a, b), (a, b)


def eq_all(xs, ys):
    assert len(xs) == len(ys)
    for x, y in zip(xs, ys):
        eq(x, y)


def check_out(spec: Spec, out, n: int, dtype):
    kinds = {
        "hit": [np.bool_, dtype],
        "interval": [np.bool_, dtype, dtype],
        "tri": [np.bool_, dtype, dtype, dtype],
        "bool": [np.bool_],
        "class": [np.int8],
        "int": [np.int32],
        "tt": [np.int8, dtype, np.int8],
        "frustum": [dtype, dtype, dtype],
    }[spec.out]
    assert len(out) == len(kinds)
    for a, k in zip(out, kinds):
        assert isinstance(a, np.ndarray)
        assert a.dtype == np.dtype(k), (a.dtype, k)
        assert a.shape[0] == n
    if spec.out == "class":
        assert set(np.unique(out[0])) <= {isect.OUTSIDE, isect.INSIDE, isect.INTERSECTING}
    if spec.out in ("hit", "tri", "interval"):
        hit = out[0]
        for f in out[1:]:
            assert np.isnan(f[~hit]).all() and not np.isnan(f[hit]).any()


def test_table_is_complete():
    public = {n for n in isect.__all__ if inspect.isfunction(getattr(isect, n))}
    assert public - NOT_IN_TABLE == set(IDS)


@pytest.mark.parametrize("spec", SPECS, ids=IDS)
def test_dtypes_and_sizes(spec: Spec):
    rng = np.random.default_rng(len(spec.name))
    vals = spec.make(rng, N)
    r64 = spec.call(vals, np.float64)
    check_out(spec, r64, N, np.float64)
    r32 = spec.call(vals, np.float32)
    check_out(spec, r32, N, np.float32)
    # Grid inputs are exact in both precisions: the decisions agree, the values nearly.
    for a, b in zip(r64, r32):
        if a.dtype.kind == "f":
            assert np.allclose(a, b, rtol=1e-5, atol=1e-5, equal_nan=True)
        else:
            eq(a, b)
    # Mixed: one float32 array among float64 ones runs float64.
    mixed = [np.asarray(vals[a.name], np.float32 if i == 0 else np.float64) for i, a in enumerate(spec.args)]
    rm = tuple(spec.fn(*mixed)) if spec.out in ("hit", "interval", "tri", "tt", "frustum") else (spec.fn(*mixed),)
    eq_all(rm, r64)
    # Plain lists are read as float64.
    eq_all(spec.call({k: np.asarray(v).tolist() for k, v in vals.items()}), r64)
    # N = 0 and N = 1.
    empty = {a.name: (vals[a.name] if a.kind in FIXED else vals[a.name][:0]) for a in spec.args}
    check_out(spec, spec.call(empty), 0, np.float64)
    one = {a.name: (vals[a.name] if a.kind in FIXED else vals[a.name][0]) for a in spec.args}
    r1 = spec.call(one)
    check_out(spec, r1, 1, np.float64)
    eq_all(r1, [x[:1] for x in r64])
    one_row = {a.name: (vals[a.name] if a.kind in FIXED else vals[a.name][:1]) for a in spec.args}
    eq_all(spec.call(one_row), r1)


@pytest.mark.parametrize("spec", SPECS, ids=IDS)
def test_batch_equals_loop(spec: Spec):
    rng = np.random.default_rng(7)
    for dtype in (np.float64, np.float32):
        vals = spec.make(rng, N)
        whole = spec.call(vals, dtype)
        rows = [
            spec.call({a.name: (vals[a.name] if a.kind in FIXED else vals[a.name][i]) for a in spec.args}, dtype)
            for i in range(N)
        ]
        for k, col in enumerate(whole):
            eq(col, np.concatenate([r[k] for r in rows]))


def misaligned(a: np.ndarray) -> np.ndarray:
    """A C-contiguous copy of ``a`` at an odd byte offset (not aligned for its dtype)."""
    buf = bytearray(a.nbytes + 1)
    m = np.frombuffer(buf, dtype=a.dtype, count=a.size, offset=1).reshape(a.shape)
    m[...] = a
    assert not m.flags.aligned and m.flags.c_contiguous
    return m


@pytest.mark.parametrize("spec", SPECS, ids=IDS)
def test_misaligned_arrays_give_the_same_answers(spec: Spec):
    """Arrays at odd byte offsets (views into byte buffers) are read correctly, not as
    misaligned typed slices."""
    rng = np.random.default_rng(11)
    for dtype in (np.float64, np.float32):
        vals = {k: np.asarray(v, dtype) if np.asarray(v).dtype.kind == "f" else np.asarray(v) for k, v in spec.make(rng, N).items()}
        want = spec.call(vals)
        got = spec.call({k: misaligned(v) if v.ndim and v.size else v for k, v in vals.items()})
        eq_all(got, want)


def test_native_layer_refuses_misaligned_and_fortran_arrays():
    """The native functions never read a misaligned or F-ordered buffer as a typed slice: they
    refuse it (the Python wrappers copy such arrays first, as the test above checks)."""
    rng = np.random.default_rng(3)
    lo = rng.random((5, 3))
    hi = lo + 1.0
    from isect import _isect

    ok = _isect.aabb_aabb_overlap(lo, hi, lo, hi)
    assert np.asarray(ok[0] if isinstance(ok, tuple) else ok).all()
    for bad in (misaligned(lo), np.asfortranarray(rng.random((5, 3)))):
        with pytest.raises(ValueError, match="C-contiguous and aligned"):
            _isect.aabb_aabb_overlap(bad, hi, lo, hi)


@pytest.mark.parametrize("spec", SPECS, ids=IDS)
def test_broadcasting(spec: Spec):
    """One row of a shape group against N of the others equals that row repeated."""
    rng = np.random.default_rng(3)
    vals = spec.make(rng, N)
    movable = [g for g in spec.groups if g.rstrip("0123456789") not in FIXED]
    if len(movable) < 2:
        pytest.skip("a single broadcastable shape group")
    for g in movable:
        names = [a.name for a in spec.args if a.group == g]
        for j in (0, 4):
            for dtype in (np.float64, np.float32):
                single = dict(vals)
                tiled = dict(vals)
                for nm in names:
                    single[nm] = vals[nm][j]
                    tiled[nm] = np.repeat(vals[nm][j : j + 1], N, axis=0)
                eq_all(spec.call(single, dtype), spec.call(tiled, dtype))
    # Mismatched lengths are refused, naming an argument.
    if len([g for g in spec.groups if g.rstrip("0123456789") not in FIXED]) > 1:
        a = next(a for a in spec.args if a.kind not in FIXED)
        bad = dict(vals)
        bad[a.name] = vals[a.name][:3]
        with pytest.raises(ValueError, match="rows"):
            spec.call(bad)


@pytest.mark.parametrize("spec", SPECS, ids=IDS)
def test_errors_name_the_argument(spec: Spec):
    rng = np.random.default_rng(11)
    vals = spec.make(rng, 5)
    spec.call(vals)  # valid
    with np.errstate(invalid="ignore"):
        for a in spec.args:
            for label, bad, pattern in mutations(spec, a, vals):
                with pytest.raises(ValueError, match=pattern):
                    spec.call(bad)
                # The same through float32 kernels (complex/int stay as they are).
                if label not in ("int32", "complex"):
                    with pytest.raises(ValueError, match=pattern):
                        spec.call(bad, np.float32)
    # A non-numeric argument.
    a = spec.args[0]
    bad = dict(vals)
    bad[a.name] = "not an array"
    with pytest.raises(ValueError, match=a.name):
        spec.call(bad)


def hostile(spec: Spec, rng, dtype):
    """Valid inputs at the edges of the float range: huge, tiny, subnormal, degenerate."""
    info = np.finfo(dtype)
    for scale in (1.0, float(info.max) / 64, float(info.tiny), float(info.tiny) * float(info.eps), 1e-30, 1e30):
        vals = spec.make(rng, 6)
        out = {}
        for a in spec.args:
            x = np.asarray(vals[a.name], np.float64)
            if (a.kind, a.role) in (("obb", "ax"),) or a.kind in ("mat",):
                out[a.name] = x
            elif (a.kind, a.role) in (("ray", "t0"), ("ray", "t1")):
                out[a.name] = x
            else:
                with np.errstate(over="ignore", under="ignore"):
                    y = (x * scale).astype(dtype)
                y = np.where(np.isfinite(y), y, np.copysign(info.max, x)).astype(dtype)
                out[a.name] = y
        # degenerate copies: every vertex / corner the same
        yield out
        degen = dict(out)
        for a in spec.args:
            if a.kind == "tri":
                degen[a.name] = np.repeat(np.asarray(out[a.name])[:, :1], 3, axis=1)
            if (a.kind, a.role) in (("box", "hi"),):
                lo = next(b.name for b in spec.args if b.group == a.group and b.role == "lo")
                degen[a.name] = out[lo]
            if (a.kind, a.role) in (("sphere", "r"),):
                degen[a.name] = np.zeros_like(out[a.name])
        yield degen


@pytest.mark.parametrize("spec", SPECS, ids=IDS)
def test_hostile_inputs_never_panic(spec: Spec):
    rng = np.random.default_rng(5)
    for dtype in (np.float32, np.float64):
        for vals in hostile(spec, rng, dtype):
            try:
                out = spec.call(vals, dtype)
            except ValueError:
                continue  # a value the constructors refuse (e.g. a box whose min > max after rounding)
            check_out(spec, out, 6, dtype)


def test_every_function_has_a_full_docstring():
    for name in isect.__all__:
        f = getattr(isect, name)
        if not inspect.isfunction(f):
            continue
        doc = f.__doc__ or ""
        for word in ("Parameters", "Returns", "Exactness", "Rust", "isect::", "float32"):
            if name in ("triangle_is_degenerate", "sat_cache", "batch_backend") and word != "isect::":
                continue
            assert word in doc, (name, word)


def test_submodules_mirror_rust_paths():
    import importlib

    for name in isect.__all__:
        f = getattr(isect, name)
        if not inspect.isfunction(f) or name in ("triangle_is_degenerate", "batch_backend"):
            continue
        if name in BOUND_FUNCTIONS:  # bounding volumes: isect::{f32,f64}::bound, no query file
            continue
        if name == "sat_cache":
            assert isect.sat.sat_cache is f
            continue
        fam = next(m for m in (
            "ray_triangle", "ray_polygon", "plane_box", "triangle_triangle", "sphere_sphere", "sphere_box",
            "aabb_aabb", "kdop_kdop", "obb_obb", "frustum", "sat", "ray_sphere", "ray_box", "triangle_box",
        ) if name.startswith(m + "_"))
        mod = importlib.import_module(f"isect.{fam}")
        assert getattr(mod, name[len(fam) + 1 :]) is f


def test_native_stub_lists_every_native_function():
    import ast
    import pathlib

    from isect import _isect

    stub = pathlib.Path(isect.__file__).with_name("_isect.pyi").read_text()
    tree = ast.parse(stub)
    names = {n.name for n in tree.body if isinstance(n, (ast.FunctionDef, ast.ClassDef))}
    native = {n for n in dir(_isect) if callable(getattr(_isect, n)) and not n.startswith("__")}
    assert native == names
    # each stub's parameter count matches the native function's
    for n in tree.body:
        if isinstance(n, ast.FunctionDef):
            sig = getattr(_isect, n.name).__text_signature__
            if sig:
                params = [p for p in sig.strip("()").split(",") if p.strip() and not p.strip().startswith("$")]
                assert len(params) == len(n.args.args), n.name
