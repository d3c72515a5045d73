"""Plain exact references in rational arithmetic (``fractions.Fraction``), written from the
definitions and sharing nothing with the library. Every float input is taken as the exact
rational it is. Each function decides one row; the tests map them over arrays."""

from __future__ import annotations

import itertools
import math
from fractions import Fraction as Q
from typing import List, Optional, Sequence, Tuple

V = Tuple[Q, Q, Q]
OUTSIDE, INSIDE, INTERSECTING = 0, 1, 2


def q(x) -> Q:
    """The exact rational of a float (a Fraction passes through unchanged)."""
    return x if isinstance(x, Q) else Q(float(x))


def qv(a) -> V:
    return (q(a[0]), q(a[1]), q(a[2]))


def sub(a: V, b: V) -> V:
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def add(a: V, b: V) -> V:
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


def scale(a: V, s: Q) -> V:
    return (a[0] * s, a[1] * s, a[2] * s)


def dot(a: V, b: V) -> Q:
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def cross(a: V, b: V) -> V:
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def is_zero(a: V) -> bool:
    return a == (0, 0, 0)


# --- intervals -------------------------------------------------------------------------------


def clip(lo, hi, a: Q, b: Q):
    """Intersects the running interval [lo, hi] (None = unbounded) with {t : a + b t <= 0}."""
    if b == 0:
        return (lo, hi, a <= 0)
    t = -a / b
    if b > 0:  # t <= -a/b
        hi = t if hi is None or t < hi else hi
    else:
        lo = t if lo is None or t > lo else lo
    return (lo, hi, True)


def ray_halfspaces(o: V, d: V, t0, t1, planes: Sequence[Tuple[V, Q]]) -> Optional[Tuple[Q, Q]]:
    """The interval of t in [t0, t1] (floats, may be infinite) with n.(o + t d) + c <= 0 for
    every (n, c): None when empty. Infinite ends come back as None inside the tuple."""
    if t0 == math.inf or t1 == -math.inf:
        return None  # no finite t in the interval
    lo = None if t0 == -math.inf else q(t0)
    hi = None if t1 == math.inf else q(t1)
    for n, c in planes:
        lo, hi, ok = clip(lo, hi, dot(n, o) + c, dot(n, d))
        if not ok:
            return None
    if lo is not None and hi is not None and lo > hi:
        return None
    return (lo, hi)


AXES = [(Q(1), Q(0), Q(0)), (Q(0), Q(1), Q(0)), (Q(0), Q(0), Q(1))]


def box_planes(lo: V, hi: V) -> List[Tuple[V, Q]]:
    out = []
    for k in range(3):
        n = AXES[k]
        out.append((n, -hi[k]))  # x_k - hi <= 0
        out.append((scale(n, Q(-1)), lo[k]))  # lo - x_k <= 0
    return out


def ray_aabb(o, d, t0, t1, lo, hi) -> Optional[Q]:
    """Ray/AABB (closed box, closed interval): the entry t = max(t_enter, t_min), or None."""
    r = ray_halfspaces(qv(o), qv(d), t0, t1, box_planes(qv(lo), qv(hi)))
    if r is None:
        return None
    return r[0] if r[0] is not None else Q(-(10**400))


def ray_kdop(o, d, t0, t1, normals, lo, hi) -> Optional[Q]:
    planes = []
    for n, a, b in zip(normals, lo, hi):
        n = qv(n)
        planes.append((n, -q(b)))
        planes.append((scale(n, Q(-1)), q(a)))
    r = ray_halfspaces(qv(o), qv(d), t0, t1, planes)
    return None if r is None else (r[0] if r[0] is not None else Q(-(10**400)))


def ray_polyhedron(o, d, t0, t1, normals, ds) -> Optional[Q]:
    planes = [(qv(n), q(c)) for n, c in zip(normals, ds)]
    r = ray_halfspaces(qv(o), qv(d), t0, t1, planes)
    return None if r is None else (r[0] if r[0] is not None else Q(-(10**400)))


def obb_corners(c, axes, h) -> List[V]:
    c, ax, h = qv(c), [qv(a) for a in axes], qv(h)
    out = []
    for s in itertools.product((-1, 1), repeat=3):
        p = c
        for k in range(3):
            p = add(p, scale(ax[k], h[k] * s[k]))
        out.append(p)
    return out


def box_corners(lo, hi) -> List[V]:
    lo, hi = qv(lo), qv(hi)
    return [(x, y, z) for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])]


def ray_obb_signed_perm(o, d, t0, t1, c, axes, h) -> Optional[Q]:
    """Ray/OBB whose axes are exactly orthonormal (signed permutations): in the box frame."""
    ax = [qv(a) for a in axes]
    oc = sub(qv(o), qv(c))
    lo_ = tuple(dot(a, oc) for a in ax)
    dl = tuple(dot(a, qv(d)) for a in ax)
    hh = qv(h)
    r = ray_halfspaces(lo_, dl, t0, t1, box_planes(tuple(-x for x in hh), hh))
    return None if r is None else (r[0] if r[0] is not None else Q(-(10**400)))


# --- ray / sphere ----------------------------------------------------------------------------


def ray_sphere(o, d, t0, t1, c, r) -> bool:
    """Exists t in [t0, t1] with |o + t d - c|^2 <= r^2 (closed ball, closed interval)."""
    o, d, c, r = qv(o), qv(d), qv(c), q(r)
    m = sub(o, c)
    a, b, cc = dot(d, d), dot(d, m), dot(m, m) - r * r
    disc = b * b - a * cc
    if disc < 0:
        return False

    # roots (-b -+ sqrt(disc)) / a; need t_lo <= t1 and t_hi >= t0
    def le_sqrt(x: Q) -> bool:  # x <= sqrt(disc)
        return x <= 0 or x * x <= disc

    if not math.isinf(t1):
        if not le_sqrt(-b - a * q(t1)):  # -b - sqrt(D) <= a t1
            return False
    elif t1 < 0:
        return False
    if not math.isinf(t0):
        if not le_sqrt(a * q(t0) + b):  # -b + sqrt(D) >= a t0
            return False
    elif t0 > 0:
        return False
    return True


# --- ray / triangle, polygon -----------------------------------------------------------------


def ray_triangle(o, d, t0, t1, tri, culling=False) -> Optional[Tuple[Q, Q, Q]]:
    """Cramer's rule on o + t d = v0 + u (v1 - v0) + v (v2 - v0): (t, u, v) or None. A ray
    parallel to or in the plane (determinant 0) misses; culling keeps a = e1.(d x e2) > 0."""
    o, d = qv(o), qv(d)
    v0, v1, v2 = (qv(p) for p in tri)
    e1, e2 = sub(v1, v0), sub(v2, v0)
    a = dot(e1, cross(d, e2))
    if a == 0 or (culling and a < 0):
        return None
    s = sub(o, v0)
    u = dot(s, cross(d, e2)) / a
    v = dot(d, cross(s, e1)) / a
    t = dot(e2, cross(s, e1)) / a
    if u < 0 or v < 0 or u + v > 1:
        return None
    if not math.isinf(t0) and t < q(t0):
        return None
    if math.isinf(t0) and t0 > 0:
        return None
    if not math.isinf(t1) and t > q(t1):
        return None
    if math.isinf(t1) and t1 < 0:
        return None
    return (t, u, v)


def on_segment_2d(p, a, b) -> bool:
    cr = (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0])
    if cr != 0:
        return False
    return min(a[0], b[0]) <= p[0] <= max(a[0], b[0]) and min(a[1], b[1]) <= p[1] <= max(a[1], b[1])


def on_boundary_2d(p, verts) -> bool:
    n = len(verts)
    return any(on_segment_2d(p, verts[i], verts[(i + 1) % n]) for i in range(n))


def winding_2d(p, verts) -> int:
    """Winding number of the closed outline around p (p not on it): signed crossings of the
    +x half-line."""
    w = 0
    n = len(verts)
    for i in range(n):
        a, b = verts[i], verts[(i + 1) % n]
        if (a[1] <= p[1]) != (b[1] <= p[1]):
            # x of the edge at height p.y, compared with p.x
            cr = (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0])
            if b[1] > a[1] and cr > 0:
                w += 1
            elif b[1] < a[1] and cr < 0:
                w -= 1
    return w


def point_in_polygon_2d(p, verts, rule: str) -> bool:
    """Closed: on an edge is inside; else even-odd (crossings) or nonzero (winding)."""
    p = (q(p[0]), q(p[1]))
    verts = [(q(a), q(b)) for a, b in verts]
    if len(verts) < 3:
        return False
    if on_boundary_2d(p, verts):
        return True
    w = winding_2d(p, verts)
    return (w % 2 != 0) if rule == "evenodd" else (w != 0)


def ray_axis_polygon(o, d, t0, t1, verts3, axis: int, rule: str) -> Optional[Q]:
    """Ray against a polygon lying in the plane x_axis = const (all vertices share it)."""
    o, d = qv(o), qv(d)
    vs = [qv(v) for v in verts3]
    c = vs[0][axis]
    if d[axis] == 0:
        return None
    t = (c - o[axis]) / d[axis]
    if not math.isinf(t0) and t < q(t0):
        return None
    if not math.isinf(t1) and t > q(t1):
        return None
    p = add(o, scale(d, t))
    keep = [k for k in range(3) if k != axis]
    p2 = (p[keep[0]], p[keep[1]])
    v2 = [(v[keep[0]], v[keep[1]]) for v in vs]
    return t if point_in_polygon_2d(p2, v2, rule) else None


# --- plane / volume --------------------------------------------------------------------------


def classify_points(n, d, pts) -> int:
    """Sign of n.x + d over the convex hull of pts."""
    n, d = qv(n), q(d)
    vals = [dot(n, p) + d for p in pts]
    if min(vals) > 0:
        return OUTSIDE
    if max(vals) < 0:
        return INSIDE
    return INTERSECTING


def plane_sphere(n, d, c, r) -> int:
    n, d, c, r = qv(n), q(d), qv(c), q(r)
    s = dot(n, c) + d
    far = s * s > r * r * dot(n, n)
    if s > 0 and far:
        return OUTSIDE
    if s < 0 and far:
        return INSIDE
    return INTERSECTING


# --- volume / volume -------------------------------------------------------------------------


def sphere_sphere(c1, r1, c2, r2) -> bool:
    m = sub(qv(c1), qv(c2))
    return dot(m, m) <= (q(r1) + q(r2)) ** 2


def sq_dist_point_box(c: V, lo: V, hi: V) -> Q:
    s = Q(0)
    for k in range(3):
        if c[k] < lo[k]:
            s += (lo[k] - c[k]) ** 2
        elif c[k] > hi[k]:
            s += (c[k] - hi[k]) ** 2
    return s


def sphere_aabb(c, r, lo, hi) -> bool:
    return sq_dist_point_box(qv(c), qv(lo), qv(hi)) <= q(r) ** 2


def sphere_obb_frame(c, r, bc, axes, h) -> bool:
    """In the box frame l_k = a_k . (c - bc): sum max(0, |l_k| - h_k)^2 <= r^2."""
    m = sub(qv(c), qv(bc))
    s = Q(0)
    for a, hk in zip(axes, h):
        g = abs(dot(qv(a), m)) - q(hk)
        if g > 0:
            s += g * g
    return s <= q(r) ** 2


def aabb_aabb(alo, ahi, blo, bhi) -> bool:
    return all(q(alo[k]) <= q(bhi[k]) and q(blo[k]) <= q(ahi[k]) for k in range(3))


def kdop_slabs(alo, ahi, blo, bhi, shifts=None) -> bool:
    for i in range(len(alo)):
        t = shifts[i] if shifts is not None else Q(0)
        if q(blo[i]) + t > q(ahi[i]) or q(alo[i]) > q(bhi[i]) + t:
            return False
    return True


class Convex:
    """A convex shape for the SAT reference: its points, face normals and edge directions."""

    def __init__(self, pts: List[V], faces: List[V], edges: List[V]):
        self.pts, self.faces, self.edges = pts, faces, edges


def convex_box(lo, hi) -> Convex:
    return Convex(box_corners(lo, hi), list(AXES), list(AXES))


def convex_obb(c, axes, h) -> Convex:
    ax = [qv(a) for a in axes]
    return Convex(obb_corners(c, axes, h), ax, ax)


def convex_tri(tri) -> Convex:
    v = [qv(p) for p in tri]
    e = [sub(v[1], v[0]), sub(v[2], v[1]), sub(v[0], v[2])]
    n = cross(e[0], sub(v[2], v[0]))
    return Convex(v, [n] + [cross(n, x) for x in e], e)


def sat(a: Convex, b: Convex) -> bool:
    """Overlap of the closed hulls by the separating axis theorem: face normals of both and
    edge x edge products (complete for polytopes of positive volume and non-degenerate
    triangles, whose in-plane edge normals count as faces)."""
    axes = a.faces + b.faces + [cross(x, y) for x in a.edges for y in b.edges]
    for L in axes:
        if is_zero(L):
            continue
        pa = [dot(L, p) for p in a.pts]
        pb = [dot(L, p) for p in b.pts]
        if max(pa) < min(pb) or max(pb) < min(pa):
            return False
    return True


def tri_degenerate(tri) -> bool:
    v = [qv(p) for p in tri]
    return is_zero(cross(sub(v[1], v[0]), sub(v[2], v[0])))


def frustum_box_aabb(flo: V, fhi: V, lo, hi) -> int:
    """An axis-aligned box frustum [flo, fhi] against an AABB: Outside when disjoint, Inside
    when strictly inside every face plane, else Intersecting."""
    lo, hi = qv(lo), qv(hi)
    if any(lo[k] > fhi[k] or hi[k] < flo[k] for k in range(3)):
        return OUTSIDE
    if all(lo[k] > flo[k] and hi[k] < fhi[k] for k in range(3)):
        return INSIDE
    return INTERSECTING


def frustum_box_sphere(flo: V, fhi: V, c, r) -> int:
    c, r = qv(c), q(r)
    if sq_dist_point_box(c, flo, fhi) > r * r:
        return OUTSIDE
    if all(c[k] - flo[k] > r and fhi[k] - c[k] > r for k in range(3)):
        return INSIDE
    return INTERSECTING


def frustum_box_point(flo: V, fhi: V, p) -> bool:
    p = qv(p)
    return all(flo[k] <= p[k] <= fhi[k] for k in range(3))
