"""Times scipy.spatial.ConvexHull (Qhull) on the referenced vertices of the shared meshes, in
process CPU time, single thread, to compare with `cargo bench -p isect --bench bound_hull`.

Usage: .venv/bin/python bench/hull_vs_qhull.py [mesh ...]
Prints `QHULL <mesh> <points> <hull vertices> <ms> <ns/vertex>`; meshes from ../shared/data/meshes
beside the repository, or $ISECT_MESHES.
"""

import os
import sys
import time

import numpy as np
from scipy.spatial import ConvexHull

HERE = os.path.dirname(os.path.abspath(__file__))
MESHES = os.environ.get(
    "ISECT_MESHES", os.path.join(HERE, "..", "..", "..", "shared", "data", "meshes")
)
DEFAULT = [
    "cube-grid",
    "sphere20k",
    "stanford-bunny.obj",
    "horse.ply",
    "ogre.obj",
    "igea.ply",
    "nefertiti.obj",
    "teapot.obj",
]


def load_obj(path):
    verts, used = [], []
    with open(path, "r", errors="replace") as f:
        for line in f:
            if line.startswith("v "):
                verts.append([float(x) for x in line.split()[1:4]])
            elif line.startswith("f "):
                for tok in line.split()[1:]:
                    i = int(tok.split("/")[0])
                    used.append(i - 1 if i > 0 else len(verts) + i)
    v = np.asarray(verts, dtype=np.float32)
    mask = np.zeros(len(v), dtype=bool)
    mask[np.asarray(used, dtype=np.int64)] = True
    return v[mask]


def load_ply(path):
    from plyfile import PlyData

    ply = PlyData.read(path)
    vx = ply["vertex"]
    v = np.stack([vx["x"], vx["y"], vx["z"]], axis=1).astype(np.float32)
    names = [e.name for e in ply.elements]
    idx = []
    if "face" in names:
        for f in ply["face"]["vertex_indices"]:
            idx.append(np.asarray(f, dtype=np.int64))
    if "tristrips" in names:
        for s in ply["tristrips"]["vertex_indices"]:
            s = np.asarray(s, dtype=np.int64)
            idx.append(s[s >= 0])
    used = np.concatenate(idx) if idx else np.zeros(0, dtype=np.int64)
    mask = np.zeros(len(v), dtype=bool)
    mask[used] = True
    return v[mask]


def synthetic(name):
    """The bench's synthetic sets: `cube-grid` (a cube's surface, 101×101 per face) and
    `sphere20k` (20,000 f32 points on the unit sphere, same generator as the Rust bench)."""
    if name == "cube-grid":
        g = 100
        pts = []
        for i in range(g + 1):
            for j in range(g + 1):
                a, b = np.float32(i) / np.float32(g), np.float32(j) / np.float32(g)
                pts += [[0, a, b], [1, a, b], [a, 0, b], [a, 1, b], [a, b, 0], [a, b, 1]]
        return np.asarray(pts, dtype=np.float32)
    s, out = 1, []
    mask = (1 << 64) - 1

    def r():
        nonlocal s
        s = (s * 6364136223846793005 + 1442695040888963407) & mask
        return ((s >> 11) / float(1 << 53)) * 2.0 - 1.0

    while len(out) < 20000:
        v = [r(), r(), r()]
        l = (v[0] ** 2 + v[1] ** 2 + v[2] ** 2) ** 0.5
        if 0.1 < l <= 1.0:
            out.append([x / l for x in v])
    return np.asarray(out, dtype=np.float64).astype(np.float32)


def load(name):
    if name in ("cube-grid", "sphere20k"):
        return synthetic(name)
    path = os.path.join(MESHES, name)
    return load_ply(path) if name.endswith(".ply") else load_obj(path)


def main():
    names = sys.argv[1:] or DEFAULT
    if not os.path.isdir(MESHES):
        print(f"skip: meshes not found at {MESHES}")
        return
    for name in names:
        pts = load(name).astype(np.float64)  # f32 values, exactly widened (Qhull works in f64)
        ConvexHull(pts)  # warm up
        reps, start = 0, time.process_time()
        while True:
            hull = ConvexHull(pts)
            reps += 1
            el = time.process_time() - start
            if el > 1.0 and reps >= 3:
                break
        ms = el / reps * 1e3
        mesh = name.rsplit(".", 1)[0].replace("stanford-", "")
        print(
            f"QHULL {mesh:<10} {len(pts):>7} pts {len(hull.vertices):>6} hull-verts "
            f"{ms:>9.3f} ms {ms * 1e6 / len(pts):>8.1f} ns/vertex"
        )


if __name__ == "__main__":
    main()
