"""Triangle meshes: ``isect.Mesh`` and ``isect.load`` (``isect_io::load``)."""

from __future__ import annotations

import os
from typing import Any, Union

import numpy as np

from . import _isect

__all__ = ["Mesh", "MeshFileError", "load", "referenced_vertices"]

MeshFileError = _isect.MeshFileError

PathLike = Union[str, "os.PathLike[str]"]


def _frozen(a: np.ndarray) -> np.ndarray:
    a.flags.writeable = False
    return a


def _faces(faces: Any, name: str = "faces") -> np.ndarray:
    """``faces`` as a C-contiguous ``(F, 3)`` uint32 array: an integer array with no negative
    index and none above ``2**32 - 1``."""
    f = np.asarray(faces)
    if f.dtype.kind not in "iu":
        raise ValueError(f"{name}: expected an integer (F, 3) array of vertex indices, got dtype {f.dtype}")
    if f.ndim != 2 or f.shape[1] != 3:
        raise ValueError(f"{name}: expected shape (F, 3) (triangles as vertex index triples), got shape {f.shape}")
    if f.size:
        lo, hi = int(f.min()), int(f.max())
        if lo < 0:
            row = int(np.argwhere(f < 0)[0][0])
            raise ValueError(f"{name}: triangle {row} has a negative vertex index ({lo})")
        if hi > 0xFFFFFFFF:
            raise ValueError(f"{name}: vertex index {hi} does not fit in uint32")
    return np.require(f, dtype=np.uint32, requirements="CA")


def referenced_vertices(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """The rows of ``vertices`` that some face uses, each once, in index order (the point set
    a mesh's bounding volume bounds; ``TriMesh::referenced_points``). ``faces`` must already
    be checked to index ``vertices``."""
    used = np.zeros(len(vertices), dtype=bool)
    used[faces.ravel()] = True
    return np.ascontiguousarray(vertices[used])


class Mesh:
    """An indexed triangle mesh: ``vertices (V, 3) float32`` and ``faces (F, 3) uint32``
    (counter-clockwise index triples), both read-only NumPy arrays.

    ``Mesh(vertices, faces)`` validates like ``isect::mesh::TriMesh::new``: vertices are
    converted to float32 (the library's meshes are float32) and must be finite; faces must be
    integers indexing existing vertices. A wrong shape, dtype or value raises ``ValueError``
    naming ``vertices`` or ``faces``. Zero-area triangles and vertices that no face uses are
    kept: ``unreferenced_count`` says how many there are, and the bounding-volume functions
    bound only the referenced ones.
    """

    __slots__ = ("_vertices", "_faces", "_unreferenced", "_ref")

    def __init__(self, vertices: Any, faces: Any) -> None:
        v = np.asarray(vertices)
        if v.dtype.kind not in "fiu":
            raise ValueError(f"vertices: expected a real (V, 3) array, got dtype {v.dtype}")
        if v.ndim != 2 or v.shape[1] != 3:
            raise ValueError(f"vertices: expected shape (V, 3), got shape {v.shape}")
        # Own copies: the caller's arrays stay writable and cannot change this mesh later.
        with np.errstate(over="ignore", invalid="ignore"):
            v = np.array(v, dtype=np.float32, order="C", copy=True)
        f = np.array(_faces(faces), order="C", copy=True)
        self._unreferenced = int(_isect.mesh_check(v, f))
        self._vertices = _frozen(v)
        self._faces = _frozen(f)
        self._ref = None

    @classmethod
    def _trusted(cls, vertices: np.ndarray, faces: np.ndarray, unreferenced: int) -> "Mesh":
        m = cls.__new__(cls)
        m._vertices = _frozen(vertices)
        m._faces = _frozen(faces)
        m._unreferenced = int(unreferenced)
        m._ref = None
        return m

    @property
    def vertices(self) -> np.ndarray:
        """Vertex positions, ``(V, 3) float32``, read-only."""
        return self._vertices

    @property
    def faces(self) -> np.ndarray:
        """Triangles as vertex indices, ``(F, 3) uint32``, read-only."""
        return self._faces

    @property
    def unreferenced_count(self) -> int:
        """How many vertices no face uses (the Stanford bunny has 1,113)."""
        return self._unreferenced

    def referenced_vertices(self) -> np.ndarray:
        """The vertices some face uses, each once, in index order: the point set every
        bounding-volume function bounds when given this mesh."""
        return referenced_vertices(self._vertices, self._faces)

    def _referenced(self) -> np.ndarray:
        """:meth:`referenced_vertices`, computed once and kept read-only (a mesh never
        changes): what the bounding-volume functions bound."""
        if self._ref is None:
            self._ref = _frozen(referenced_vertices(self._vertices, self._faces))
        return self._ref

    def __len__(self) -> int:
        return len(self._faces)

    def __repr__(self) -> str:
        return (
            f"isect.Mesh({len(self._vertices)} vertices, {len(self._faces)} triangles, "
            f"{self._unreferenced} unreferenced)"
        )


def load(path: PathLike) -> Mesh:
    """Loads a triangle mesh file: OBJ, PLY (ASCII or binary, faces or triangle strips), STL
    (ASCII or binary) or glTF/GLB, the format chosen by the extension (``isect_io::load``).
    Polygons are triangulated; vertices no face uses are kept (see
    ``Mesh.unreferenced_count``).

    Parameters
    ----------
    path : str or os.PathLike
        The file.

    Returns
    -------
    Mesh
        ``vertices (V, 3) float32``, ``faces (F, 3) uint32``.

    Raises
    ------
    OSError
        The file cannot be opened (``FileNotFoundError``, ``IsADirectoryError``,
        ``PermissionError``), with ``filename`` set.
    MeshFileError
        A ``ValueError``: the file is not a valid mesh (unknown extension, corrupt or
        truncated data, an index out of range, a NaN coordinate); the message starts with
        the path and says what is wrong.

    Exactness
    ---------
    Coordinates are read as the file stores them (text parsed to the nearest float32).

    Rust
    ----
    ``isect_io::load`` into ``isect::mesh::TriMesh``. The file is read with the GIL
    released.
    """
    p = os.fspath(path)
    if not isinstance(p, str):
        p = os.fsdecode(p)
    v, f, unreferenced = _isect.load_mesh(p)
    return Mesh._trusted(v, f, unreferenced)
