"""isect's bounding volumes against the peers, side by side in one run, on the shared meshes.

Run: bench/bounds_vs_peers.sh [--quick] [--rotations N] [--meshes DIR] [--only a.obj,b.ply]
(the script makes bench/.venv-peers with scipy, trimesh, Open3D and cyminiball, builds isect
into it and runs this file single-threaded). By hand, in a venv that has isect and the peers:
``OMP_NUM_THREADS=1 python bench/bounds_vs_peers.py``.

Every mesh is bounded by its referenced vertices (``isect.load(...).referenced_vertices()``),
as float64 for everyone (isect runs its float64 twin on the same values the peers get), as
supplied and under N fixed random rotations (seed 20240611, N = 16 by default). Times are
process CPU time (``time.process_time``) per call: after one warm-up call, the least of 3
batches of calls of about 17 ms each, with the clock read once per batch (calls of 50 ms or
more run once), with OMP / OpenBLAS / MKL threads set to 1; "ns/v" is nanoseconds per vertex.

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

At the end the issue's FLOORS are checked and printed as PASS/FAIL with the measured numbers,
followed by a per-mesh summary table. "Per mesh" times are the mean over that mesh's
orientations; the ratio floors ("mean", "max") are over every mesh and orientation. Times
include the Python call (argument checks, copies); the fixed per-call cost measured on 8 points
is printed once for reference, never subtracted.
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

# The floors checked at the end: the issue's numbers. EDIT HERE when they change.
WELZL_NSV = 10.0            # exact sphere (welzl): ns per vertex, every mesh
FAST_SPHERE_MEAN = 1.002    # fast sphere radius / exact: mean over meshes and orientations
FAST_SPHERE_MAX = 1.01      # ... and max
FAST_SPHERE_NSV = 15.0      # ... at ns per vertex, every mesh
HULL_VS_QHULL = 1.5         # convex_hull time / Qhull time, on each of HULL_MESHES
HULL_MESHES = ["stanford-bunny.obj", "horse.ply", "ogre.obj", "igea.ply"]
FAST_OBB_MEAN = 1.04        # fast OBB area / least area by anyone: mean over meshes and orientations
FAST_OBB_MAX = 1.12         # ... and max
FAST_OBB_NSV = 25.0         # ... at ns per vertex, every mesh
TIGHT_VS_O3D = 1.001        # tight OBB volume and area / Open3D minimal's, every non-flat mesh
TIGHT_O3D_SPEED = 100.0     # Open3D minimal time / tight time, every mesh
TIGHT_TM_SPEED = 1.0        # trimesh oriented_bounds time / tight time, every mesh (strictly faster)
BUNNY = "stanford-bunny.obj"

FLOOR_TEXT = {
    "welzl_exact": "welzl radius equals the exact minimal radius (trimesh / cyminiball) to 1e-6, every mesh and orientation",
    "welzl_speed": f"exact sphere (welzl) <= {WELZL_NSV:g} ns per vertex, every mesh",
    "fast_sphere": f"fast sphere radius / exact: mean <= {FAST_SPHERE_MEAN:g} and max <= {FAST_SPHERE_MAX:g} over all meshes and orientations",
    "fast_sphere_speed": f"fast sphere <= {FAST_SPHERE_NSV:g} ns per vertex, every mesh",
    "hull_vertices": "convex_hull has the same vertex set as Qhull wherever Qhull succeeds (up to Qhull's merging of nearly coplanar facets)",
    "hull_volume": "convex_hull volume equals Qhull's to 1e-9 relative wherever Qhull succeeds",
    "hull_speed": f"convex_hull time <= {HULL_VS_QHULL:g} x scipy ConvexHull (Qhull) on each of bunny, horse, ogre, igea",
    "hull_flat": "convex_hull answers where Qhull fails: the polygon (dim 2) on the flat meshes as supplied",
    "fast_obb": f"fast OBB area / least area by anyone: mean <= {FAST_OBB_MEAN:g} and max <= {FAST_OBB_MAX:g} over all meshes and orientations",
    "fast_obb_speed": f"fast OBB <= {FAST_OBB_NSV:g} ns per vertex, every mesh",
    "tight_vs_o3d": f"tight OBB volume and area <= {TIGHT_VS_O3D:g} x Open3D minimal's, every non-flat mesh, every orientation "
                    "(Open3D's box from the supplied orientation, rotated)",
    "tight_speed": f"tight OBB >= {TIGHT_O3D_SPEED:g}x faster than Open3D minimal, every mesh",
    "tight_vs_trimesh": "tight OBB faster than trimesh bounds.oriented_bounds, every mesh",
}


def cpu_timed(f: Callable[[], Any], min_time: float = MIN_TIME) -> Tuple[Any, float]:
    """(result, CPU seconds per call), the same way for isect and for every peer.

    The first call is timed on its own; if it takes ``min_time`` or more (the slow peers), that
    is the answer. Otherwise it was a warm-up, and the call is timed in 3 batches of calls
    between two clock reads, each batch about ``min_time / 3`` long, and the least per-call
    time of the three is the answer (as ``timeit`` does). Reading the process CPU clock is a
    system call of about half a microsecond: reading it once per call, as this script did
    before, added that to every call and counted a cold first call in."""
    t0 = time.process_time()
    out = f()
    first = time.process_time() - t0
    if first >= min_time:
        return out, first
    per = max(first, 1e-7)
    n = max(1, int(min_time / 3 / per))
    best = math.inf
    for _ in range(3):
        t0 = time.process_time()
        for _ in range(n):
            out = f()
        best = min(best, (time.process_time() - t0) / n)
    return out, best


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
    pm: Dict[str, Any] = {"name": name, "n": n, "flat": flat}  # this mesh's row of the summary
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
    res.setdefault("ritter_sphere", []).extend(sph_ratio["ritter"])
    pm["welzl_nsv"] = float(np.mean(sph_time["welzl"])) / n * 1e9
    pm["welzl_nsv_worst"] = float(np.max(sph_time["welzl"])) / n * 1e9
    pm["fast_nsv"] = float(np.mean(sph_time["fast"])) / n * 1e9
    pm["fast_r"] = stats(sph_ratio["fast"])
    pm["welzl_ms0"] = sph_time["welzl"][0] * 1e3
    if peer_time["trimesh"]:
        pm["trimesh_sphere_ms0"] = peer_time["trimesh"][0] * 1e3
        pm["trimesh_sphere_ms"] = float(np.mean(peer_time["trimesh"])) * 1e3

    # --- hull -------------------------------------------------------------------------------
    sp = peers.get("scipy")
    hv, qv, ht, qt, vol_err, notes = [], [], [], [], [], []
    ht_ok = []  # isect's times in the orientations where Qhull succeeded (for the time ratio)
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
        ht_ok.append(t)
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
        pm["hull_ratio"] = float(np.mean(ht_ok) / tq_mean)  # isect / Qhull, same orientations
        pm["hull_ms"] = float(np.mean(ht_ok)) * 1e3
        pm["qhull_ms"] = float(tq_mean) * 1e3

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
    tight_boxes: List[Tuple[float, float]] = []  # (volume, area) of isect tight per orientation
    for k, p in enumerate(pts):
        got: Dict[str, Tuple[float, float]] = {}
        for m in OBBS:
            b, t = cpu_timed(lambda: isect.obb(p, m))
            got[f"isect {m}"] = (b.volume, b.area)
            tt[f"isect {m}"].append(t)
        tight_boxes.append(got["isect tight"])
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
    tight_t = float(np.mean(tt["isect tight"]))
    cmp = []
    if tt.get("open3d minimal"):
        # Open3D minimal ran once, on the supplied orientation: against tight on that same input,
        # and against tight's mean over all orientations; the floor takes the smaller ratio
        t_o3d = tt["open3d minimal"][0]
        r_sup, r_mean = t_o3d / tt["isect tight"][0], t_o3d / tight_t
        pm["o3d_speed"] = min(r_sup, r_mean)
        pm["o3d_ms"] = t_o3d * 1e3
        cmp.append(f"Open3D minimal {r_sup:.1f}x (supplied orientation; {r_mean:.1f}x against tight's mean time)")
    if tt.get("trimesh oriented_bounds"):
        k_tm = len(tt["trimesh oriented_bounds"])  # same orientations for both
        r_tm = float(np.mean(tt["trimesh oriented_bounds"]) / np.mean(tt["isect tight"][:k_tm]))
        pm["tm_speed"] = r_tm
        cmp.append(f"trimesh {r_tm:.1f}x")
    if cmp:
        print(f"  isect tight is faster than: {', '.join(cmp)} (time ratio peer / tight)")
    if o3d_min is not None and not flat:
        v3, a3 = o3d_min
        vq = [v / v3 for v, _ in tight_boxes]
        aq = [a / a3 for _, a in tight_boxes]
        pm["tight_o3d"] = (vq[0], aq[0], max(vq), max(aq))
        print(f"  isect tight / Open3D minimal: volume {vq[0]:.6f}, area {aq[0]:.6f} (supplied); "
              f"max over orientations volume {max(vq):.6f}, area {max(aq):.6f}")
    if flat:
        print("  (flat mesh: every box has a zero or rounding-sized volume, so the volume ratios mean nothing; "
              "compare areas; left out of the tight-vs-Open3D floor)")
    res.setdefault("fast_obb_area", []).extend(ar["isect fast"])
    res.setdefault("dito14_area", []).extend(ar["isect dito14"])
    res.setdefault("pca_area", []).extend(ar["isect pca"])
    pm["fobb_nsv"] = float(np.mean(tt["isect fast"])) / n * 1e9
    pm["fobb_area"] = stats(ar["isect fast"])
    pm["tight_ms"] = tight_t * 1e3
    res.setdefault("per_mesh", []).append(pm)
    res.setdefault("meshes", []).append(name)


def floors(res: Dict[str, Any]) -> None:
    print("\n=== floors")
    rows: List[Dict[str, Any]] = res.get("per_mesh", [])
    by = {r["name"]: r for r in rows}

    def line(key: str, ok: Optional[bool], value: str) -> None:
        verdict = "n/a " if ok is None else ("PASS" if ok else "FAIL")
        print(f"{verdict}  {FLOOR_TEXT[key]}: {value}")

    def worst(field: str) -> Tuple[float, str]:
        r = max(rows, key=lambda r: r[field])
        return r[field], r["name"]

    # --- spheres
    w = res.get("welzl_vs_peer", [])
    line("welzl_exact", (max(w) <= 1e-6) if w else None, f"max |welzl/peer - 1| = {max(w):.1e}" if w else "no peer")
    if rows:
        mx, at = worst("welzl_nsv")
        over = [r["name"] for r in rows if r["welzl_nsv"] > WELZL_NSV]
        bn = by.get(BUNNY)
        bunny = (f"; bunny {bn['welzl_nsv']:.2f} ns/v ({bn['welzl_ms0']:.3f} ms as supplied; trimesh minimum_nsphere "
                 f"{bn['trimesh_sphere_ms0']:.1f} ms)" if bn and "trimesh_sphere_ms0" in bn else
                 (f"; bunny {bn['welzl_nsv']:.2f} ns/v (trimesh not run)" if bn else "; bunny not in this run"))
        line("welzl_speed", not over, f"max {mx:.2f} ns/v ({at}){bunny}" + (f"; over {WELZL_NSV:g} on: {', '.join(over)}" if over else ""))
    f = res.get("fast_sphere", [])
    rt = res.get("ritter_sphere", [])
    line("fast_sphere", (np.mean(f) <= FAST_SPHERE_MEAN and max(f) <= FAST_SPHERE_MAX) if f else None,
         (f"mean {np.mean(f):.5f}, max {max(f):.5f} over {len(f)} mesh-orientations (Ritter: mean {np.mean(rt):.5f}, "
          f"max {max(rt):.5f})") if f else "")
    if rows:
        mx, at = worst("fast_nsv")
        over = [r["name"] for r in rows if r["fast_nsv"] > FAST_SPHERE_NSV]
        line("fast_sphere_speed", not over, f"max {mx:.2f} ns/v ({at})" + (f"; over {FAST_SPHERE_NSV:g} on: {', '.join(over)}" if over else ""))

    # --- hulls
    s = res.get("hull_same", [])
    mg, miss = res.get("hull_merged", []), res.get("hull_missing", [])
    explained = not miss or max(miss) == 0
    line("hull_vertices", (explained and (not mg or max(mg) <= 1e-12)) if s else None,
         f"{sum(s)}/{len(s)} meshes agree in every orientation; where not, isect only keeps extra vertices "
         f"within {max(mg) if mg else 0:.1e} x scale of Qhull's facets (Qhull's facet merging) and misses "
         f"{max(miss) if miss else 0} of Qhull's")
    hv = res.get("hull_vol", [])
    line("hull_volume", (max(hv) <= 1e-9) if hv else None, f"max rel err {max(hv):.1e}" if hv else "")
    parts, ok_h, missing = [], True, []
    for m in HULL_MESHES:
        if m not in by or "hull_ratio" not in by[m]:
            missing.append(m)
            continue
        r = by[m]["hull_ratio"]
        ok_h = ok_h and r <= HULL_VS_QHULL
        parts.append(f"{m.split('.')[0]} {r:.3f}")
    line("hull_speed", (ok_h if not missing else (False if not ok_h else None)) if parts or missing else None,
         "isect/Qhull time " + ", ".join(parts) + (f"; not measured: {', '.join(missing)}" if missing else ""))
    hf = res.get("hull_flat", [])
    line("hull_flat", all(hf) if hf else None, f"{sum(hf)}/{len(hf)} Qhull failures answered by isect")

    # --- OBBs
    fo = res.get("fast_obb_area", [])
    dt, pc = res.get("dito14_area", []), res.get("pca_area", [])
    line("fast_obb", (np.mean(fo) <= FAST_OBB_MEAN and max(fo) <= FAST_OBB_MAX) if fo else None,
         (f"mean {np.mean(fo):.4f}, max {max(fo):.4f} over {len(fo)} mesh-orientations (DiTO-14: mean {np.mean(dt):.4f}, "
          f"max {max(dt):.4f}; PCA: mean {np.mean(pc):.4f}, max {max(pc):.4f})") if fo else "")
    if rows:
        mx, at = worst("fobb_nsv")
        over = [r["name"] for r in rows if r["fobb_nsv"] > FAST_OBB_NSV]
        line("fast_obb_speed", not over, f"max {mx:.2f} ns/v ({at})" + (f"; over {FAST_OBB_NSV:g} on: {', '.join(over)}" if over else ""))
    solid = [r for r in rows if not r["flat"]]
    have = [r for r in solid if "tight_o3d" in r]
    unchecked = [r["name"] for r in solid if "tight_o3d" not in r]
    if have:
        bad = [r["name"] for r in have if max(r["tight_o3d"][2], r["tight_o3d"][3]) > TIGHT_VS_O3D]
        vmax = max(have, key=lambda r: r["tight_o3d"][2])
        amax = max(have, key=lambda r: r["tight_o3d"][3])
        line("tight_vs_o3d", False if bad else (None if unchecked else True),
             f"max volume ratio {vmax['tight_o3d'][2]:.6f} ({vmax['name']}), max area ratio {amax['tight_o3d'][3]:.6f} "
             f"({amax['name']}) over {len(have)} meshes; supplied orientation only: max volume "
             f"{max(r['tight_o3d'][0] for r in have):.6f}, area {max(r['tight_o3d'][1] for r in have):.6f}"
             + (f"; over {TIGHT_VS_O3D:g} on: {', '.join(bad)}" if bad else "")
             + (f"; no Open3D result on: {', '.join(unchecked)}" if unchecked else ""))
    else:
        line("tight_vs_o3d", None, "no Open3D minimal result")
    sp = [r for r in rows if "o3d_speed" in r]
    if sp:
        slow = [r for r in sp if r["o3d_speed"] < TIGHT_O3D_SPEED]
        none = [r["name"] for r in rows if "o3d_speed" not in r]
        line("tight_speed", not slow,
             "Open3D minimal / tight time: " + ", ".join(f"{r['name'].split('.')[0]} {r['o3d_speed']:.0f}x" for r in sp)
             + (f"; Open3D failed (no time) on: {', '.join(none)}" if none else ""))
        if slow:
            print(f"FAIL  tight OBB below {TIGHT_O3D_SPEED:g}x Open3D minimal on: "
                  + ", ".join(f"{r['name']} ({r['o3d_speed']:.1f}x)" for r in slow))
    else:
        line("tight_speed", None, "no Open3D minimal result")
    tms = [r for r in rows if "tm_speed" in r]
    if tms:
        slow = [r["name"] for r in tms if r["tm_speed"] <= TIGHT_TM_SPEED]
        none = [r["name"] for r in rows if "tm_speed" not in r]
        mn = min(tms, key=lambda r: r["tm_speed"])
        line("tight_vs_trimesh", not slow,
             f"trimesh / tight time min {mn['tm_speed']:.2f}x ({mn['name']}), mean {np.mean([r['tm_speed'] for r in tms]):.2f}x"
             + (f"; not faster on: {', '.join(slow)}" if slow else "") + (f"; trimesh failed on: {', '.join(none)}" if none else ""))
    else:
        line("tight_vs_trimesh", None, "no trimesh result")


def summary(res: Dict[str, Any]) -> None:
    rows: List[Dict[str, Any]] = res.get("per_mesh", [])
    if not rows:
        return
    print("\n=== per-mesh summary (times: mean over orientations; ratios: mean / max over orientations; "
          "tight/O3D: max over orientations against Open3D's supplied-orientation box)")
    hdr = (f"{'mesh':<20} {'verts':>7} {'welzl':>6} {'fast':>6} {'fast sphere r':>15} {'hull/':>6} {'fastOBB':>7} "
           f"{'fast OBB area':>15} {'tight/O3D':>9} {'tight/O3D':>9} {'O3D/':>7} {'trimesh/':>8}")
    sub = (f"{'':<20} {'':>7} {'ns/v':>6} {'ns/v':>6} {'mean':>7} {'max':>7} {'Qhull':>6} {'ns/v':>7} "
           f"{'mean':>7} {'max':>7} {'volume':>9} {'area':>9} {'tight':>7} {'tight':>8}")
    print(hdr)
    print(sub)

    def g(r: Dict[str, Any], k: str, fmt: str, w: int, i: Optional[int] = None) -> str:
        if k not in r:
            return f"{'-':>{w}}"
        v = r[k] if i is None else r[k][i]
        return f"{v:{w}{fmt}}"

    for r in rows:
        print(f"{r['name']:<20} {r['n']:7d} {g(r, 'welzl_nsv', '.2f', 6)} {g(r, 'fast_nsv', '.2f', 6)} "
              f"{g(r, 'fast_r', '.5f', 7, 0)} {g(r, 'fast_r', '.5f', 7, 1)} {g(r, 'hull_ratio', '.3f', 6)} "
              f"{g(r, 'fobb_nsv', '.2f', 7)} {g(r, 'fobb_area', '.4f', 7, 0)} {g(r, 'fobb_area', '.4f', 7, 1)} "
              f"{g(r, 'tight_o3d', '.6f', 9, 2)} {g(r, 'tight_o3d', '.6f', 9, 3)} {g(r, 'o3d_speed', '.1f', 7)} "
              f"{g(r, 'tm_speed', '.2f', 8)}{'  (flat)' if r['flat'] else ''}")


def call_overhead() -> None:
    """The fixed cost of one call through Python, on 8 points: printed for reference only."""
    p = np.random.default_rng(SEED).normal(size=(8, 3))
    parts = []
    for label, f in (("welzl", lambda: isect.bounding_sphere(p, "welzl")),
                     ("fast sphere", lambda: isect.bounding_sphere(p, "fast")),
                     ("fast OBB", lambda: isect.obb(p, "fast")),
                     ("tight OBB", lambda: isect.obb(p, "tight"))):
        _, t = cpu_timed(f, min_time=0.2)
        parts.append(f"{label} {t * 1e6:.2f} us")
    print("per-call cost on 8 points (Python entry, checks, copies; included in every time below, not subtracted): "
          + ", ".join(parts))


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
    call_overhead()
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
    summary(res)
    print(f"\ntotal wall time {time.perf_counter() - t0:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
