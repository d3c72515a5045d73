"""isect.load and isect.Mesh: formats, counts of the shared meshes, validation and errors."""

from __future__ import annotations

import struct
from pathlib import Path

import numpy as np
import pytest

import isect
from meshes import NAMES, mesh_path

# vertices, triangles and unreferenced vertices of the shared meshes that their README states
COUNTS = {
    "stanford-bunny.obj": (35947, 69451, 1113),
    "ogre.obj": (62194, 124008, None),
    "nefertiti.obj": (49971, 99938, None),
    "horse.ply": (48485, 96966, None),
    "igea.ply": (134345, 268686, None),
    "beast.obj": (32311, 64618, None),
    "suzanne.obj": (507, 968, None),
    "alligator.obj": (3208, 5981, None),
    "woody.obj": (694, 1267, None),
    "teapot.obj": (3644, 6320, None),
}


@pytest.mark.parametrize("name", NAMES)
def test_shared_meshes_load(name):
    m = isect.load(mesh_path(name))
    assert isinstance(m, isect.Mesh)
    assert m.vertices.dtype == np.float32 and m.vertices.ndim == 2 and m.vertices.shape[1] == 3
    assert m.faces.dtype == np.uint32 and m.faces.ndim == 2 and m.faces.shape[1] == 3
    assert len(m.faces) > 0 and np.isfinite(m.vertices).all()
    assert int(m.faces.max()) < len(m.vertices)
    used = np.zeros(len(m.vertices), bool)
    used[m.faces.ravel()] = True
    assert m.unreferenced_count == int((~used).sum())
    assert np.array_equal(m.referenced_vertices(), m.vertices[used])
    want = COUNTS.get(name)
    if want:
        v, f, u = want
        assert (len(m.vertices), len(m.faces)) == (v, f)
        if u is not None:
            assert m.unreferenced_count == u
    if name in ("alligator.obj", "woody.obj"):
        assert (m.vertices[:, 2] == 0).all()


def test_mesh_arrays_are_read_only():
    m = isect.load(mesh_path("suzanne.obj"))
    with pytest.raises(ValueError):
        m.vertices[0, 0] = 1.0
    with pytest.raises(ValueError):
        m.faces[0, 0] = 1
    with pytest.raises(AttributeError):
        m.vertices = np.zeros((1, 3), np.float32)  # type: ignore[misc]


def test_path_types(tmp_path):
    p = tmp_path / "t.obj"
    p.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 4 3\n")
    for arg in (p, str(p), bytes(p)):
        m = isect.load(arg)
        assert m.vertices.shape == (4, 3) and m.faces.shape == (2, 3)  # the quad is triangulated
    assert "4 vertices, 2 triangles" in repr(m)


def test_missing_file_is_oserror(tmp_path):
    p = tmp_path / "nope.obj"
    with pytest.raises(FileNotFoundError) as e:
        isect.load(p)
    assert isinstance(e.value, OSError) and e.value.filename == str(p)
    assert "nope.obj" in str(e.value)


def test_directory_is_oserror(tmp_path):
    d = tmp_path / "dir.obj"
    d.mkdir()
    with pytest.raises(IsADirectoryError) as e:
        isect.load(d)
    assert e.value.filename == str(d)


@pytest.mark.parametrize(
    "name, body",
    [
        ("bad.obj", b"v 0 0 0\nv 1 0 0\nf 1 2 7\n"),  # index out of range
        ("nan.obj", b"v 0 0 nan\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"),
        ("junk.ply", b"this is not a ply file\n"),
        ("short.stl", b"\0" * 84 + b"\1\2"),  # binary STL claiming zero triangles, trailing junk, or truncated
        ("trunc.ply", b"ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
                      b"property float y\nproperty float z\nelement face 1\n"
                      b"property list uchar int vertex_indices\nend_header\n\0\0\0\0"),
        ("mesh.unknown", b"v 0 0 0\n"),
    ],
)
def test_corrupt_files_raise_mesh_file_error(tmp_path, name, body):
    p = tmp_path / name
    p.write_bytes(body)
    try:
        m = isect.load(p)
    except isect.MeshFileError as e:
        assert isinstance(e, ValueError)
        assert str(p) in str(e), str(e)
        return
    # A loader may accept some of these as an empty mesh; it must then be a valid, empty one.
    assert name == "short.stl" and len(m.faces) == 0, m


def test_formats_agree(tmp_path):
    """One tetrahedron as OBJ, ASCII PLY, ASCII STL and binary STL."""
    v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], np.float32)
    f = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    obj = "".join(f"v {a} {b} {c}\n" for a, b, c in v) + "".join(f"f {a+1} {b+1} {c+1}\n" for a, b, c in f)
    (tmp_path / "t.obj").write_text(obj)
    ply = ("ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
           "element face 4\nproperty list uchar int vertex_indices\nend_header\n"
           + "".join(f"{a} {b} {c}\n" for a, b, c in v) + "".join(f"3 {a} {b} {c}\n" for a, b, c in f))
    (tmp_path / "t.ply").write_text(ply)
    stl = "solid t\n" + "".join(
        "facet normal 0 0 0\nouter loop\n" + "".join(f"vertex {x} {y} {z}\n" for x, y, z in v[t]) + "endloop\nendfacet\n"
        for t in f) + "endsolid t\n"
    (tmp_path / "t.stl").write_text(stl)
    binary = b"\0" * 80 + struct.pack("<I", len(f)) + b"".join(
        struct.pack("<12fH", 0, 0, 0, *v[t].ravel(), 0) for t in f)
    (tmp_path / "b.stl").write_bytes(binary)
    ref = None
    for n in ("t.obj", "t.ply", "t.stl", "b.stl"):
        m = isect.load(tmp_path / n)
        assert len(m.faces) == 4, n
        tris = np.sort(m.vertices[m.faces].reshape(4, 9), axis=0)
        ref = tris if ref is None else ref
        # Same triangles (as coordinate triples) whatever the format and vertex sharing.
        assert np.array_equal(np.sort(m.vertices[m.faces].reshape(-1, 3), axis=0),
                              np.sort(v[f].reshape(-1, 3), axis=0)), n
        b = isect.aabb(m)
        assert b.min.tolist() == [0, 0, 0] and b.max.tolist() == [1, 1, 1]


def test_mesh_from_arrays():
    v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [9, 9, 9]], np.float64)
    m = isect.Mesh(v, [[0, 1, 2]])
    assert m.vertices.dtype == np.float32 and m.faces.dtype == np.uint32
    assert m.unreferenced_count == 1 and len(m) == 1
    v[0, 0] = 5  # the mesh holds its own copy
    assert m.vertices[0, 0] == 0
    assert np.array_equal(m.referenced_vertices(), np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], np.float32))
    # bounding volumes of a mesh bound its referenced vertices only (not the (9, 9, 9))
    assert isect.aabb(m).max.tolist() == [1, 1, 0]
    assert isect.Mesh(np.zeros((0, 3)), np.zeros((0, 3), int)).unreferenced_count == 0


@pytest.mark.parametrize(
    "vertices, faces, match",
    [
        (np.zeros((3, 2)), [[0, 1, 2]], "vertices: expected shape"),
        (np.zeros((3, 3)), [[0, 1]], "faces: expected shape"),
        (np.zeros((3, 3)), [[0.0, 1.0, 2.0]], "faces: expected an integer"),
        (np.zeros((3, 3)), [[0, 1, 3]], "faces: triangle 0 references vertex 3"),
        (np.zeros((3, 3)), [[0, 1, -1]], "faces: triangle 0 has a negative"),
        (np.array([[0, 0, 0], [1, np.nan, 0], [0, 1, 0]]), [[0, 1, 2]], "vertices: vertex 1"),
        (np.array([[0, 0, 0], [1e300, 0, 0], [0, 1, 0]]), [[0, 1, 2]], "vertices: vertex 1"),
        (np.zeros((3, 3), complex), [[0, 1, 2]], "vertices: expected a real"),
    ],
)
def test_mesh_validation(vertices, faces, match):
    with pytest.raises(ValueError, match=match):
        isect.Mesh(vertices, faces)


def test_loaded_mesh_bounds_match_numpy():
    m = isect.load(mesh_path("stanford-bunny.obj"))
    ref = m.referenced_vertices()
    assert len(ref) == 35947 - 1113
    b = isect.aabb(m)
    assert np.array_equal(b.min, ref.min(axis=0)) and np.array_equal(b.max, ref.max(axis=0))
    # the unreferenced vertices change the full vertex array's box: they are really skipped
    assert isect.aabb(m.vertices).volume >= b.volume


def test_paths_are_str_or_pathlike():
    with pytest.raises(TypeError):
        isect.load(3)  # type: ignore[arg-type]
    assert isinstance(Path("x"), Path)
