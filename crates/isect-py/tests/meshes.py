"""Where the shared test meshes are: ``../shared/data/meshes`` beside the repository, or the
directory named by ``ISECT_MESHES``."""

from __future__ import annotations

import os
from pathlib import Path
from typing import List

import pytest

ROOT = Path(__file__).resolve().parents[3]


def mesh_dir() -> Path:
    env = os.environ.get("ISECT_MESHES")
    return Path(env) if env else ROOT.parent / "shared/data/meshes"


def mesh_path(name: str) -> Path:
    """The path of a shared mesh, or a pytest skip saying where it was looked for."""
    p = mesh_dir() / name
    if not p.is_file():
        pytest.skip(f"skip: meshes not found at {mesh_dir()} (set ISECT_MESHES to the folder holding {name})")
    return p


def all_meshes() -> List[str]:
    d = mesh_dir()
    if not d.is_dir():
        return []
    return sorted(p.name for p in d.iterdir() if p.suffix in (".obj", ".ply", ".stl", ".gltf", ".glb"))


# The meshes every test and bench uses; ``params`` never depends on the folder being there, so
# the test ids are stable and an absent folder gives clear skips.
NAMES = [
    "alligator.obj",
    "beast.obj",
    "beetle.obj",
    "cheburashka.obj",
    "cow.obj",
    "fandisk.obj",
    "homer.obj",
    "horse.ply",
    "igea.ply",
    "nefertiti.obj",
    "ogre.obj",
    "rocker-arm.obj",
    "spot.obj",
    "stanford-bunny.obj",
    "suzanne.obj",
    "teapot.obj",
    "woody.obj",
]
FLAT = {"alligator.obj", "woody.obj"}  # z = 0 everywhere: Qhull refuses them
