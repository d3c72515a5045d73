"""isect's bounding volumes against the peers, side by side in one run, on the shared meshes.

Run: bench/bounds_vs_peers.sh [--quick] [--rotations N] [--meshes DIR] [--only a.obj,b.ply]
(the script makes bench/.venv-peers with scipy, trimesh, Open3D and cyminiball, builds isect
into it and runs this file single-threaded). By hand, in a venv that has isect and the peers:
``OMP_NUM_THREADS=1 python bench/bounds_vs_peers.py``.

Every mesh is bounded by its referenced vertices (``isect.load(...).referenced_vertices()``),
as float64 for everyone (isect runs its float64 twin on the same values the peers get), as
supplied and under N fixed random rotations (seed 20240611, N = 16 by default). Times are
process CPU time (``time.process_time``) per call, repeated until 50 ms have passed (slow calls
run once), with OMP / OpenBLAS / MKL threads set to 1; "ns/v" is nanoseconds per vertex.

- Spheres: isect welzl against trimesh.nsphere.minimum_nsphere and cyminiball (exact minimal
  spheres): their radius ratio and time. isect's approximations (fast, ritter, epos6/14/26,
  two_pass, aabb): radius ratio to the exact radius (mean and max over orientations), ns/v.
- Hull: isect convex_hull against scipy.spatial.ConvexHull (Qhull): time, their time ratio,
  vertex counts (the same set when both succeed), volume agreement. Qhull refuses flat input
  (alligator, woody: z = 0): noted, isect returns the polygon (dim 2).
- OBB: isect pca, pca_hull, dito14, dito26, fast, tight against trimesh.bounds.oriented_bounds,
  Open3D get_oriented_bounding_box (PCA) and get_minimal_oriented_bounding_box: volume and
  area ratio to the tightest box found by anyone in that orientation (mean and max), ns/v,
  and tight's time against Open3D minimal and trimesh. Open3D minimal is slow (about 22 s on
  igea) so it runs ONCE per mesh, on the supplied orientation; the least box volume does not
  depend on the orientation, so its box also counts as a candidate "tightest" in the rotated
  copies (its volume and area, not re-timed).

At the end, FLOORS are checked and printed as PASS/FAIL.
"""

from __future__ import annotations

import os

for _v in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "RAYON_NUM_THREADS", "NUMEXPR_NUM_THREADS"):
    os.environ.setdefault(_v, "1")

import argparse  # noqa: E402
import math  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
import warnings  # noqa: E402
from pathlib import Path  # noqa: E402
from typing import Any, Callable, Dict, List, Optional, Tuple  # noqa: E402

import numpy as np  # noqa: E402

import isect  # noqa: E402

SEED = 20240611
MIN_TIME = 0.05

# The floors checked at the end. EDIT HERE when the numbers change: (name, check
# function over the collected results, description). The helper that wrote this bench did
# not have the issue text; these are the ones its brief implies, marked (assumed) where the
# number is a guess.
FLOOR_TEXT = {
    "welzl_exact": "welzl radius equals the exact minimal radius (trimesh / cyminiball) to 1e-6, every mesh and orientation",
    "fast_sphere": "fast sphere radius <= 1.10 x exact, max over meshes and orientations (assumed)",
    "hull_vertices": "convex_hull has the same vertex set as Qhull wherever Qhull succeeds (up to Qhull's merging of nearly coplanar facets)",
    "hull_volume": "convex_hull volume equals Qhull's to 1e-9 relative wherever Qhull succeeds",
    "hull_speed": "convex_hull no slower than scipy ConvexHull, mean time ratio over meshes (assumed)",
    "hull_flat": "convex_hull answers where Qhull fails: the polygon (dim 2) on the flat meshes as supplied",
    "tight_volume": "tight OBB volume <= 1.01 x the tightest box by anyone, mean over solid meshes and orientations (assumed)",
    "tight_area": "tight OBB area <= 1.02 x the least box area by anyone, mean over all meshes and orientations (assumed)",
    "tight_vs_o3d": "tight OBB at least as tight as Open3D minimal (volume ratio <= 1.0 + 1e-6) on every mesh (assumed)",
    "tight_speed": "tight OBB faster than Open3D minimal on every mesh (assumed)",
    "fast_obb": "fast OBB volume <= 1.25 x the tightest box, mean (assumed)",
}


def cpu_timed(f: Callable[[], Any], min_time: float = MIN_TIME, max_reps: int = 200) -> Tuple[Any, float]:
    """(result, CPU seconds per call): repeated until min_time has passed."""
    t0 = time.process_time()
    out = f()
    n = 1
    while time.process_time() - t0 < min_time and n < max_reps:
        out = f()
        n += 1
    return out, (time.process_time() - t0) / n


def rotations(n: int) -> List[np.ndarray]:
    g = np.random.default_rng(SEED)
    out = [np.eye(3)]
    for _ in range(n):
        q, r = np.linalg.qr(g.normal(size=(3, 3)))
        q = q * np.sign(np.diag(r))
        if np.linalg.det(q) < 0:
            q[:, 0] = -q[:, 0]
        out.append(q)
    return out


def box_area(e) -> float:
    a, b, c = (float(x) for x in e)
    return 2 * (a * b + b * c + c * a)


# ---------------------------------------------------------------------------------------------
# Peers (each optional)
# ---------------------------------------------------------------------------------------------

VERSIONS: Dict[str, str] = {}


def import_peers() -> Dict[str, Any]:
    peers: Dict[str, Any] = {}
    try:
        import scipy
        import scipy.spatial

        peers["scipy"] = scipy.spatial
        VERSIONS["scipy"] = scipy.__version__
    except ImportError:
        print("scipy: not installed; hull comparison skipped")
    try:
        import trimesh

        peers["trimesh"] = trimesh
    except ImportError:
        print("trimesh: not installed; its sphere and OBB skipped")
    try:
        import open3d

        peers["open3d"] = open3d
    except ImportError as e:
        print(f"open3d: not installed or not importable ({e}); its OBBs skipped")
    try:
        import cyminiball

        peers["cyminiball"] = cyminiball
    except ImportError:
        print("cyminiball: not installed; its sphere skipped")
    return peers


def trimesh_sphere(tm, p):
    c, r = tm.nsphere.minimum_nsphere(p)
    return float(r)


def cyminiball_sphere(mb, p):
    c, r2 = mb.compute(p)
    return math.sqrt(float(r2))


def o3d_cloud(o3d, p):
    return o3d.geometry.PointCloud(o3d.utility.Vector3dVector(p))


def o3d_box(b) -> Tuple[float, float]:
    e = np.asarray(b.extent)
    return float(np.prod(e)), box_area(e)


# ---------------------------------------------------------------------------------------------
# The run
# ---------------------------------------------------------------------------------------------

SPHERES = ["welzl", "fast", "ritter", "epos6", "epos14", "epos26", "two_pass", "aabb"]
OBBS = ["pca", "pca_hull", "dito14", "dito26", "fast", "tight"]


def stats(xs: List[float]) -> Tuple[float, float]:
    ys = [x for x in xs if x == x and math.isfinite(x)]
    return (float(np.mean(ys)), float(np.max(ys))) if ys else (float("nan"), float("nan"))


def fmt_ratio(m: Tuple[float, float]) -> str:
    return f"{m[0]:8.4f} {m[1]:8.4f}"


def run_mesh(name: str, p0: np.ndarray, rots: List[np.ndarray], peers: Dict[str, Any], res: Dict[str, Any]) -> None:
    n = len(p0)
    print(f"\n=== {name}: {n} referenced vertices, {len(rots)} orientations (supplied + {len(rots) - 1} rotations)")
    flat = bool(np.ptp(p0[:, 2]) == 0 or np.ptp(p0[:, 0]) == 0 or np.ptp(p0[:, 1]) == 0)
    pts = [np.ascontiguousarray(p0 @ r.T) for r in rots]
    pts[0] = np.ascontiguousarray(p0)

    # --- spheres ----------------------------------------------------------------------------
    sph_ratio: Dict[str, List[float]] = {m: [] for m in SPHERES}
    sph_time: Dict[str, List[float]] = {m: [] for m in SPHERES}
    peer_ratio: Dict[str, List[float]] = {"trimesh": [], "cyminiball": []}
    peer_time: Dict[str, List[float]] = {"trimesh": [], "cyminiball": []}
    peer_fail: Dict[str, str] = {}
    for p in pts:
        out = {}
        for m in SPHERES:
            s, t = cpu_timed(lambda: isect.bounding_sphere(p, m))
            out[m] = float(s.radius)
            sph_time[m].append(t)
        exact = out["welzl"]
        for m in SPHERES:
            sph_ratio[m].append(out[m] / exact if exact > 0 else 1.0)
        for peer, f in (("trimesh", trimesh_sphere), ("cyminiball", cyminiball_sphere)):
            if peer not in peers or peer in peer_fail:
                continue
            try:
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore")
                    r, t = cpu_timed(lambda: f(peers[peer], p))
            except Exception as e:  # noqa: BLE001 - a peer's failure is a result
                peer_fail[peer] = f"{type(e).__name__}: {str(e).splitlines()[0][:60] if str(e) else ''}"
                continue
            peer_ratio[peer].append(exact / r if r > 0 else 1.0)
            peer_time[peer].append(t)
    print(f"{'spheres':<28} {'r/exact mean':>12} {'max':>8} {'ns/v':>10}")
    for m in SPHERES:
        mean, mx = stats(sph_ratio[m])
        print(f"  isect {m:<20} {mean:12.5f} {mx:8.5f} {np.mean(sph_time[m]) / n * 1e9:10.1f}")
    for peer in ("trimesh", "cyminiball"):
        if peer in peer_fail:
            print(f"  {peer:<26} failed: {peer_fail[peer]}")
        elif peer_time[peer]:
            mean, mx = stats(peer_ratio[peer])
            w = np.mean(sph_time["welzl"])
            print(f"  {peer + ' (exact)':<26} {'welzl/peer':>6} {mean:.7f} max {mx:.7f}  {np.mean(peer_time[peer]) / n * 1e9:10.1f} ns/v"
                  f"  (welzl {np.mean(peer_time[peer]) / w:6.2f}x faster)")
            res.setdefault("welzl_vs_peer", []).extend(abs(x - 1) for x in peer_ratio[peer])
    res.setdefault("fast_sphere", []).extend(sph_ratio["fast"])

    # --- hull -------------------------------------------------------------------------------
    sp = peers.get("scipy")
    hv, qv, ht, qt, vol_err, notes = [], [], [], [], [], []
    merged = []  # isect vertices Qhull dropped: their distance outside Qhull's hull / scale
    for k, p in enumerate(pts):
        h, t = cpu_timed(lambda: isect.convex_hull(p))
        hv.append(len(h.vertices))
        ht.append(t)
        if sp is None:
            continue
        try:
            q, tq = cpu_timed(lambda: sp.ConvexHull(p))
        except Exception as e:  # noqa: BLE001
            what = str(e).split(chr(10))[0].strip()[:40]
            notes.append(f"orientation {k}: Qhull failed ({type(e).__name__}: {what}...); isect: dim {h.dim}, "
                         f"{len(h.vertices)} vertices")
            qv.append(-1)
            # flat as supplied: isect must give the polygon; a rotated flat mesh is only nearly
            # flat after rounding, and isect's exact hull is then a (thin) solid
            res.setdefault("hull_flat", []).append(h.dim == 2 if (flat and k == 0) else h.dim >= 2)
            continue
        qv.append(len(q.vertices))
        qt.append(tq)
        vol_err.append(abs(h.volume - q.volume) / q.volume)
        ours = {tuple(x) for x in h.vertices.tolist()}
        theirs = {tuple(x) for x in p[q.vertices].tolist()}
        if ours != theirs:
            scale = float(np.abs(p).max())
            extra = np.array(sorted(ours - theirs), dtype=np.float64).reshape(-1, 3)
            d = float((extra @ q.equations[:, :3].T + q.equations[:, 3]).max(axis=1).max()) / scale if len(extra) else 0.0
            merged.append(d)
            notes.append(f"orientation {k}: isect keeps {len(ours - theirs)} vertices Qhull drops (at most "
                         f"{d:.1e} x scale outside Qhull's facets: Qhull merges nearly coplanar facets), "
                         f"Qhull has {len(theirs - ours)} isect does not")
            res.setdefault("hull_missing", []).append(len(theirs - ours))
    print(f"{'hull':<28} {'vertices':>10} {'Qhull':>8} {'ms':>9} {'Qhull ms':>9} {'Qhull/isect':>11}")
    tq_mean = np.mean(qt) if qt else float("nan")
    same = all(a == b for a, b in zip(hv, qv) if b >= 0)
    print(f"  isect convex_hull          {hv[0]:10d} {qv[0] if qv else -1:8d} {np.mean(ht) * 1e3:9.3f} {tq_mean * 1e3:9.3f} {tq_mean / np.mean(ht):11.2f}"
          f"  same count in {sum(a == b for a, b in zip(hv, qv))}/{len(qv)}; max vol rel err {max(vol_err) if vol_err else float('nan'):.1e}")
    for note in notes:
        print(f"  note: {note}")
    if qt:
        res.setdefault("hull_same", []).append(same)
        res.setdefault("hull_merged", []).extend(merged)
        res.setdefault("hull_vol", []).extend(vol_err)
        res.setdefault("hull_speed", []).append(tq_mean / np.mean(ht))

    # --- OBBs -------------------------------------------------------------------------------
    o3d = peers.get("open3d")
    tm = peers.get("trimesh")
    methods = [f"isect {m}" for m in OBBS]
    if tm:
        methods.append("trimesh oriented_bounds")
    if o3d:
        methods += ["open3d oriented (PCA)", "open3d minimal"]
    vr: Dict[str, List[float]] = {m: [] for m in methods}
    ar: Dict[str, List[float]] = {m: [] for m in methods}
    tt: Dict[str, List[float]] = {m: [] for m in methods}
    fails: Dict[str, str] = {}
    o3d_min: Optional[Tuple[float, float]] = None
    for k, p in enumerate(pts):
        got: Dict[str, Tuple[float, float]] = {}
        for m in OBBS:
            b, t = cpu_timed(lambda: isect.obb(p, m))
            got[f"isect {m}"] = (b.volume, b.area)
            tt[f"isect {m}"].append(t)
        if tm and "trimesh oriented_bounds" not in fails:
            try:
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore")
                    (_, ext), t = cpu_timed(lambda: tm.bounds.oriented_bounds(p))
                got["trimesh oriented_bounds"] = (float(np.prod(ext)), box_area(ext))
                tt["trimesh oriented_bounds"].append(t)
            except Exception as e:  # noqa: BLE001
                fails["trimesh oriented_bounds"] = f"{type(e).__name__}: {str(e).splitlines()[0][:60] if str(e) else ''}"
        if o3d:
            cloud = o3d_cloud(o3d, p)
            for label, call, once in (
                ("open3d oriented (PCA)", lambda: cloud.get_oriented_bounding_box(), False),
                ("open3d minimal", lambda: cloud.get_minimal_oriented_bounding_box(), True),
            ):
                if label in fails or (once and k > 0):
                    continue
                try:
                    b, t = cpu_timed(call, min_time=0.0 if once else MIN_TIME)
                    got[label] = o3d_box(b)
                    tt[label].append(t)
                    if once:
                        o3d_min = got[label]
                except Exception as e:  # noqa: BLE001
                    fails[label] = f"{type(e).__name__}: {str(e).splitlines()[0][:60] if str(e) else ''}"
            if k > 0 and o3d_min is not None:
                got["open3d minimal"] = o3d_min  # orientation-independent: not re-run
        best_v = min(v for v, _ in got.values())
        best_a = min(a for _, a in got.values())
        for m, (v, a) in got.items():
            vr[m].append(v / best_v if best_v > 0 else (1.0 if v == 0 else float("inf")))
            ar[m].append(a / best_a if best_a > 0 else 1.0)
    print(f"{'OBB':<28} {'vol/best mean':>13} {'max':>8} {'area/best mean':>14} {'max':>8} {'ns/v':>11}")
    for m in methods:
        if m in fails:
            print(f"  {m:<26} failed: {fails[m]}")
            continue
        v, a = stats(vr[m]), stats(ar[m])
        ts = f"{np.mean(tt[m]) / n * 1e9:11.1f}" if tt[m] else f"{'(once)':>11}"
        once = "  (supplied orientation only; its box reused as a candidate)" if m == "open3d minimal" else ""
        print(f"  {m:<26} {v[0]:13.4f} {v[1]:8.4f} {a[0]:14.4f} {a[1]:8.4f} {ts}{once}")
    tight_t = np.mean(tt["isect tight"])
    cmp = []
    if tt.get("open3d minimal"):
        r = tt["open3d minimal"][0] / tight_t
        cmp.append(f"Open3D minimal {r:.1f}x")
        res.setdefault("tight_speed", []).append(r)

    if tt.get("trimesh oriented_bounds"):
        cmp.append(f"trimesh {np.mean(tt['trimesh oriented_bounds']) / tight_t:.1f}x")
    if cmp:
        print(f"  isect tight is faster than: {', '.join(cmp)} (time ratio peer / tight)")
    if flat:
        print("  (flat mesh: every box has a zero or rounding-sized volume, so the volume ratios mean nothing; "
              "compare areas; left out of the volume floors)")
    else:
        res.setdefault("tight_volume", []).extend(vr["isect tight"])
        res.setdefault("fast_obb", []).extend(vr["isect fast"])
        if "isect tight" in vr and vr.get("open3d minimal"):
            res.setdefault("tight_vs_o3d_vol", []).append(vr["isect tight"][0] / vr["open3d minimal"][0])
    res.setdefault("tight_area", []).extend(ar["isect tight"])
    res.setdefault("meshes", []).append(name)


def floors(res: Dict[str, Any]) -> None:
    print("\n=== floors")

    def line(key: str, ok: Optional[bool], value: str) -> None:
        verdict = "n/a " if ok is None else ("PASS" if ok else "FAIL")
        print(f"{verdict}  {FLOOR_TEXT[key]}: {value}")

    w = res.get("welzl_vs_peer", [])
    line("welzl_exact", (max(w) <= 1e-6) if w else None, f"max |welzl/peer - 1| = {max(w):.1e}" if w else "no peer")
    f = res.get("fast_sphere", [])
    line("fast_sphere", (max(f) <= 1.10) if f else None, f"mean {np.mean(f):.4f}, max {max(f):.4f}" if f else "")
    s = res.get("hull_same", [])
    mg, miss = res.get("hull_merged", []), res.get("hull_missing", [])
    explained = not miss or max(miss) == 0
    line("hull_vertices", (explained and (not mg or max(mg) <= 1e-12)) if s else None,
         f"{sum(s)}/{len(s)} meshes agree in every orientation; where not, isect only keeps extra vertices "
         f"within {max(mg) if mg else 0:.1e} x scale of Qhull's facets (Qhull's facet merging) and misses "
         f"{max(miss) if miss else 0} of Qhull's")
    hv = res.get("hull_vol", [])
    line("hull_volume", (max(hv) <= 1e-9) if hv else None, f"max rel err {max(hv):.1e}" if hv else "")
    hs = res.get("hull_speed", [])
    line("hull_speed", (np.mean(hs) >= 1.0) if hs else None, f"Qhull/isect time mean {np.mean(hs):.2f}x, min {min(hs):.2f}x" if hs else "")
    hf = res.get("hull_flat", [])
    line("hull_flat", all(hf) if hf else None, f"{sum(hf)}/{len(hf)} Qhull failures answered by isect")
    tv = res.get("tight_volume", [])
    line("tight_volume", (np.mean(tv) <= 1.01) if tv else None, f"mean {np.mean(tv):.4f}, max {max(tv):.4f}" if tv else "")
    to = res.get("tight_vs_o3d_vol", [])
    line("tight_vs_o3d", (max(to) <= 1 + 1e-6) if to else None, f"max tight/open3d-minimal volume {max(to):.4f}" if to else "no Open3D")
    ts = res.get("tight_speed", [])
    line("tight_speed", (min(ts) >= 1.0) if ts else None, f"Open3D minimal / tight time: min {min(ts):.1f}x, mean {np.mean(ts):.1f}x" if ts else "no Open3D")
    ta = res.get("tight_area", [])
    line("tight_area", (np.mean(ta) <= 1.02) if ta else None, f"mean {np.mean(ta):.4f}, max {max(ta):.4f}" if ta else "")
    fo = res.get("fast_obb", [])
    line("fast_obb", (np.mean(fo) <= 1.25) if fo else None, f"mean {np.mean(fo):.4f}, max {max(fo):.4f}" if fo else "")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--meshes", default=os.environ.get("ISECT_MESHES") or str(Path(__file__).resolve().parents[1].parent / "shared/data/meshes"))
    ap.add_argument("--rotations", type=int, default=16)
    ap.add_argument("--quick", action="store_true", help="4 rotations instead of 16")
    ap.add_argument("--only", default="", help="comma-separated mesh file names")
    a = ap.parse_args()
    d = Path(a.meshes)
    if not d.is_dir():
        print(f"skip: meshes not found at {d} (set ISECT_MESHES or pass --meshes)")
        return 0
    names = sorted(x.name for x in d.iterdir() if x.suffix in (".obj", ".ply", ".stl", ".glb", ".gltf"))
    if a.only:
        names = [n for n in names if n in a.only.split(",")]
    nrot = 4 if a.quick else a.rotations
    peers = import_peers()
    print(f"isect {getattr(isect, '__version__', '')} from {Path(isect.__file__).parent}")
    print("peers: " + ", ".join(f"{k} {VERSIONS.get(k) or getattr(v, '__version__', '')}" for k, v in peers.items()))
    print(f"threads: OMP={os.environ.get('OMP_NUM_THREADS')} OPENBLAS={os.environ.get('OPENBLAS_NUM_THREADS')}; "
          f"times are process CPU time; {len(names)} meshes, supplied + {nrot} rotations (seed {SEED})")
    rots = rotations(nrot)
    res: Dict[str, Any] = {}
    t0 = time.perf_counter()
    for name in names:
        try:
            m = isect.load(d / name)
        except (OSError, ValueError) as e:
            print(f"\n=== {name}: cannot load ({e})")
            continue
        run_mesh(name, m.referenced_vertices().astype(np.float64), rots, peers, res)
        sys.stdout.flush()
    floors(res)
    print(f"\ntotal wall time {time.perf_counter() - t0:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
