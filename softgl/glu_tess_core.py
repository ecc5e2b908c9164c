"""Planar polygon tessellation: contours in, the triangles of the region a winding rule
keeps out (the geometry behind :mod:`softgl.glu_tess`; GLU 1.3 section 5).

The contours' edges are cut where they cross or touch, making a planar arrangement; each
face of it gets the winding number of its points (a counter-clockwise loop adds +1 inside
it); the faces the rule keeps are ear-clipped, holes bridged in first. Everything is in
float64 2-D coordinates ``(s, t)``; the caller projects and unprojects.
"""
import math

import numpy as np

ODD, NONZERO, POSITIVE, NEGATIVE, ABS_GEQ_TWO = range(5)

_KEEP = {
    ODD: lambda w: w % 2 == 1,
    NONZERO: lambda w: w != 0,
    POSITIVE: lambda w: w > 0,
    NEGATIVE: lambda w: w < 0,
    ABS_GEQ_TWO: lambda w: abs(w) >= 2,
}


class Arrangement:
    """The contours cut into non-crossing edges.

    Attributes
    ----------
    points : list of (s, t)
        The contours' distinct points, then the crossings found, in that order.
    crossings : list of (index, (a, b), (c, d), (wa, wb, wc, wd))
        For each crossing point made, the two edges it cuts (point indices) and libGLU's
        combine weights of their ends: half the L1 distance share to the other end.
    merges : list of (index, other)
        Contour points equal to an earlier point, merged into it.
    edges : dict (a, b) -> int
        Undirected edges, a < b, with the net number of contour edges running a -> b.
    """

    def __init__(self, contours, eps_scale=1e-12):
        self.points, self.crossings, self.merges = [], [], []
        self.vertex_of = []         # contour vertex -> point index, per contour
        where = {}
        for contour in contours:
            ids = []
            for p in contour:
                key = (float(p[0]), float(p[1]))
                if key in where:
                    self.merges.append((len(self.merges), where[key]))
                    ids.append(where[key])
                else:
                    where[key] = len(self.points)
                    self.points.append(key)
                    ids.append(where[key])
            self.vertex_of.append(ids)
        pts = np.array(self.points, np.float64).reshape(-1, 2)
        scale = float(np.abs(pts).max()) if len(pts) else 1.0
        self.eps = max(scale, 1e-300) * eps_scale
        segments = []
        for ids in self.vertex_of:
            n = len(ids)
            for i in range(n):
                a, b = ids[i], ids[(i + 1) % n]
                if a != b and n > 1:
                    segments.append((a, b))
        self.edges = self._cut(segments)

    def _cut(self, segments):
        """Split every segment at the points lying on it and where others cross it."""
        P = self.points
        cuts = [[] for _ in segments]         # (parameter, point) along each segment
        eps = self.eps
        # points on segments (touches and collinear overlaps)
        pts = np.array(P, np.float64)
        for k, (a, b) in enumerate(segments):
            pa, pb = pts[a], pts[b]
            d = pb - pa
            L2 = float(d @ d)
            rel = pts - pa
            t = rel @ d / L2
            dist = np.abs(rel[:, 0] * d[1] - rel[:, 1] * d[0]) / math.sqrt(L2)
            for v in np.nonzero((dist <= eps) & (t > 0) & (t < 1))[0]:
                if v != a and v != b:
                    cuts[k].append((float(t[v]), int(v)))
        # proper crossings, found first, then made in sweep order (s, then t) so that each
        # combines the ends of the piece of its edges that libGLU's sweep holds by then
        n = len(segments)
        found = []
        if n:
            seg = np.array([(P[a][0], P[a][1], P[b][0], P[b][1]) for a, b in segments])
            lo = np.minimum(seg[:, :2], seg[:, 2:])
            hi = np.maximum(seg[:, :2], seg[:, 2:])
        for i in range(n):
            a, b = segments[i]
            cand = np.nonzero((lo[i + 1:, 0] <= hi[i, 0] + eps) & (hi[i + 1:, 0] >= lo[i, 0] - eps)
                              & (lo[i + 1:, 1] <= hi[i, 1] + eps) & (hi[i + 1:, 1] >= lo[i, 1] - eps))[0] + i + 1
            for j in cand:
                c, d = segments[j]
                if len({a, b, c, d}) < 4:
                    continue
                hit = _cross(P[a], P[b], P[c], P[d], eps)
                if hit is not None:
                    found.append((hit[2], i, hit[0], int(j), hit[1]))
        found.sort(key=lambda f: f[0])
        for x, i, ti, j, tj in found:
            ends = [self._piece(segments[k], cuts[k], t) for k, t in ((i, ti), (j, tj))]
            v = self._crossing_point(x, *ends)
            cuts[i].append((ti, v))
            cuts[j].append((tj, v))
        edges = {}
        for k, (a, b) in enumerate(segments):
            chain = [a] + [v for _, v in sorted(cuts[k])] + [b]
            for u, w in zip(chain, chain[1:]):
                if u == w:
                    continue
                key, sign = ((u, w), 1) if u < w else ((w, u), -1)
                edges[key] = edges.get(key, 0) + sign
        return edges

    def _piece(self, segment, cuts, t):
        """The ends of the piece of ``segment`` round parameter ``t``, cut so far."""
        before = [(u, v) for u, v in cuts if u < t]
        after = [(u, v) for u, v in cuts if u > t]
        a = max(before)[1] if before else segment[0]
        b = min(after)[1] if after else segment[1]
        return (a, b)

    def _crossing_point(self, x, e1, e2):
        """The point index for a crossing at ``x``: an existing crossing within eps, else new."""
        for idx, _, _, _ in self.crossings:
            q = self.points[idx]
            if abs(q[0] - x[0]) <= self.eps * 8 and abs(q[1] - x[1]) <= self.eps * 8:
                return idx
        weights = []
        for a, b in (e1, e2):
            pa, pb = self.points[a], self.points[b]
            t1 = abs(pa[0] - x[0]) + abs(pa[1] - x[1])
            t2 = abs(pb[0] - x[0]) + abs(pb[1] - x[1])
            weights += [0.5 * t2 / (t1 + t2), 0.5 * t1 / (t1 + t2)]
        self.points.append((float(x[0]), float(x[1])))
        idx = len(self.points) - 1
        self.crossings.append((idx, e1, e2, tuple(weights)))
        return idx


def _cross(p, q, r, s, eps):
    """Where segment pq properly crosses rs: (t along pq, u along rs, point), else None."""
    d1 = (q[0] - p[0], q[1] - p[1])
    d2 = (s[0] - r[0], s[1] - r[1])
    den = d1[0] * d2[1] - d1[1] * d2[0]
    if den == 0:
        return None
    w = (r[0] - p[0], r[1] - p[1])
    t = (w[0] * d2[1] - w[1] * d2[0]) / den
    u = (w[0] * d1[1] - w[1] * d1[0]) / den
    lt = eps / math.hypot(*d1)
    lu = eps / math.hypot(*d2)
    if lt < t < 1 - lt and lu < u < 1 - lu:
        return t, u, (p[0] + t * d1[0], p[1] + t * d1[1])
    return None


def _area(pts, ring):
    a = 0.0
    for i in range(len(ring)):
        x0, y0 = pts[ring[i - 1]]
        x1, y1 = pts[ring[i]]
        a += x0 * y1 - x1 * y0
    return a / 2


def _winding_at(pts, ring, q):
    """Winding number of closed ``ring`` round point ``q`` (q not on it)."""
    w = 0
    n = len(ring)
    for i in range(n):
        x0, y0 = pts[ring[i]]
        x1, y1 = pts[ring[(i + 1) % n]]
        if y0 <= q[1] < y1 and (x1 - x0) * (q[1] - y0) - (q[0] - x0) * (y1 - y0) > 0:
            w += 1
        elif y1 <= q[1] < y0 and (x1 - x0) * (q[1] - y0) - (q[0] - x0) * (y1 - y0) < 0:
            w -= 1
    return w


class Faces:
    """The faces of an arrangement with their winding numbers.

    ``cycles`` are the half-edge loops (point indices, face on the left); a loop of
    positive area bounds a face, the others are the outsides of connected pieces and
    are the holes of the face they lie in (``holes[f]``). ``winding[f]`` per bounded face.
    """

    def __init__(self, arr):
        self.arr = arr
        pts = arr.points
        out = {}
        for (a, b) in arr.edges:
            out.setdefault(a, []).append(b)
            out.setdefault(b, []).append(a)
        self.around = {}
        for v, nbrs in out.items():
            nbrs.sort(key=lambda w: math.atan2(pts[w][1] - pts[v][1], pts[w][0] - pts[v][0]))
            self.around[v] = nbrs
        seen = set()
        self.cycles, self.cycle_of = [], {}
        for (a, b) in arr.edges:
            for h in ((a, b), (b, a)):
                if h in seen:
                    continue
                ring, cur = [], h
                while cur not in seen:
                    seen.add(cur)
                    self.cycle_of[cur] = len(self.cycles)
                    ring.append(cur[0])
                    cur = self.next(cur)
                self.cycles.append(ring)
        self.area = [_area(pts, r) for r in self.cycles]
        bounded = [k for k, a in enumerate(self.area) if a > 0]
        # each outer loop of a piece is a hole of the smallest bounded face round it
        self.holes = {k: [] for k in bounded}
        self.face_of = {k: k for k in bounded}     # cycle -> the face on its left (None: outside)
        comp = self._components()
        for k, a in enumerate(self.area):
            if a > 0:
                continue
            q = pts[self.cycles[k][0]]
            best = None
            for f in bounded:
                if comp[f] != comp[k] and _winding_at(pts, self.cycles[f], q) != 0:
                    if best is None or self.area[f] < self.area[best]:
                        best = f
            self.face_of[k] = best
            if best is not None:
                self.holes[best].append(k)
        self.winding = self._windings()

    def next(self, h):
        """The half-edge after ``h`` round the face on its left."""
        u, v = h
        nbrs = self.around[v]
        return (v, nbrs[nbrs.index(u) - 1])

    def _components(self):
        parent = {}

        def find(x):
            while parent.setdefault(x, x) != x:
                parent[x] = parent[parent[x]]
                x = parent[x]
            return x
        for a, b in self.arr.edges:
            parent[find(a)] = find(b)
        return [find(r[0]) for r in self.cycles]

    def _windings(self):
        """Walk faces from the outside (0): crossing edge a->b from its right to its left
        adds the number of contour edges running a -> b."""
        winding = {None: 0}
        todo = [None]
        by_face = {}
        for (h, k) in self.cycle_of.items():
            by_face.setdefault(self.face_of[k], []).append(h)
        while todo:
            f = todo.pop()
            for (a, b) in by_face.get(f, ()):
                other = self.face_of[self.cycle_of[(b, a)]]
                if other in winding:
                    continue
                # (a, b) has face f on its left; (b, a) has `other` on its left
                n = self.arr.edges[(a, b)] if a < b else -self.arr.edges[(b, a)]
                winding[other] = winding[f] - n
                todo.append(other)
        return winding


def _ear_clip(pts, ring):
    """Triangles (counter-clockwise) of the simple ring ``ring`` (indices into ``pts``)."""
    ring = list(ring)
    tris = []
    guard = 0
    while len(ring) > 3 and guard < 4 * len(ring) ** 2 + 100:
        guard += 1
        n = len(ring)
        clipped = False
        for i in range(n):
            p, c, q = ring[i - 1], ring[i], ring[(i + 1) % n]
            if _is_ear(pts, ring, i - 1 if i else n - 1, i, (i + 1) % n):
                tris.append((p, c, q))
                del ring[i]
                clipped = True
                break
        if clipped:
            continue
        # no ear: drop a vertex on a straight line or a zero-width spike, else clip anyway
        for i in range(n):
            p, c, q = ring[i - 1], ring[i], ring[(i + 1) % n]
            if abs(_orient(pts[p], pts[c], pts[q])) <= 1e-300 or pts[p] == pts[q]:
                del ring[i]
                break
        else:
            best = max(range(n), key=lambda i: _orient(pts[ring[i - 1]], pts[ring[i]], pts[ring[(i + 1) % n]]))
            tris.append((ring[best - 1], ring[best], ring[(best + 1) % n]))
            del ring[best]
    if len(ring) == 3 and _orient(*(pts[v] for v in ring)) > 0:
        tris.append(tuple(ring))
    return tris


def _orient(a, b, c):
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])


def _is_ear(pts, ring, ip, ic, iq):
    a, b, c = pts[ring[ip]], pts[ring[ic]], pts[ring[iq]]
    if _orient(a, b, c) <= 0:
        return False
    for k, v in enumerate(ring):
        if k in (ip, ic, iq):
            continue
        p = pts[v]
        if p == a or p == b or p == c:
            continue
        if _orient(a, b, p) >= 0 and _orient(b, c, p) >= 0 and _orient(c, a, p) >= 0:
            return False
    return True


def _segments_cross(p, q, r, s):
    """True when segments pq and rs cross at a point inside both."""
    d1, d2 = _orient(r, s, p), _orient(r, s, q)
    d3, d4 = _orient(p, q, r), _orient(p, q, s)
    return ((d1 > 0 > d2) or (d1 < 0 < d2)) and ((d3 > 0 > d4) or (d3 < 0 < d4))


def _bridge(pts, ring, holes):
    """One ring from an outer ring and its holes, each joined by a doubled bridge edge."""
    holes = sorted(holes, key=lambda h: -max(pts[v][0] for v in h))
    for hole in holes:
        j = max(range(len(hole)), key=lambda k: (pts[hole[k]][0], pts[hole[k]][1]))
        m = pts[hole[j]]
        others = [h for h in holes if h is not hole]
        rings = [ring] + others + [hole]
        order = sorted(range(len(ring)), key=lambda i: (pts[ring[i]][0] - m[0]) ** 2 + (pts[ring[i]][1] - m[1]) ** 2)
        pick = None
        for i in order:
            p = pts[ring[i]]
            if p == m:
                pick = i
                break
            if not _inside_corner(pts, ring, i, m):
                continue
            if any(_segments_cross(m, p, pts[r[k]], pts[r[(k + 1) % len(r)]]) for r in rings for k in range(len(r))):
                continue
            pick = i
            break
        if pick is None:
            pick = order[0]
        ring = ring[:pick + 1] + hole[j:] + hole[:j + 1] + ring[pick:]
    return ring


def _inside_corner(pts, ring, i, m):
    """Whether direction p -> m leaves vertex ``i`` of ``ring`` into the ring's inside."""
    n = len(ring)
    a, p, b = pts[ring[i - 1]], pts[ring[i]], pts[ring[(i + 1) % n]]
    if _orient(a, p, b) >= 0:      # convex corner: m left of a->p and of p->b
        return _orient(a, p, m) > 0 and _orient(p, b, m) > 0
    return _orient(a, p, m) > 0 or _orient(p, b, m) > 0


def tessellate(contours, rule=ODD):
    """Triangulate the region of ``contours`` that winding ``rule`` keeps.

    Parameters
    ----------
    contours : list of (n_i, 2) float64 sequences
    rule : int
        ODD, NONZERO, POSITIVE, NEGATIVE or ABS_GEQ_TWO.

    Returns
    -------
    arrangement : Arrangement
        Its ``points`` are what the triangles index.
    triangles : list of (a, b, c)
        Counter-clockwise in (s, t).
    boundary : list of lists of point indices
        The loops between kept and dropped faces, kept region on their left.
    inside : callable (a, b) -> bool
        Whether the directed arrangement edge a -> b has a kept face on its left.
    """
    arr = Arrangement(contours)
    if not arr.edges:
        return arr, [], [], lambda a, b: False
    faces = Faces(arr)
    keep = _KEEP[rule]
    kept = {f for f, w in faces.winding.items() if f is not None and keep(w)}
    pts = arr.points
    triangles = []
    for f in sorted(kept):
        ring = faces.cycles[f]
        holes = [faces.cycles[h] for h in faces.holes[f]]
        triangles += _ear_clip(pts, _bridge(pts, ring, holes) if holes else ring)

    def inside(a, b):
        k = faces.cycle_of.get((a, b))
        return k is not None and faces.face_of[k] in kept

    boundary = _boundary_loops(faces, inside)
    return arr, triangles, boundary, inside


def _boundary_loops(faces, inside):
    """Chain the half-edges with a kept face on the left and a dropped one on the right."""
    is_edge = {h for h in faces.cycle_of if inside(*h) and not inside(h[1], h[0])}
    loops, seen = [], set()
    for h in sorted(is_edge):
        if h in seen:
            continue
        loop, cur = [], h
        while cur not in seen:
            seen.add(cur)
            loop.append(cur[0])
            u, v = cur
            nbrs = faces.around[v]
            k = nbrs.index(u)
            for step in range(1, len(nbrs) + 1):
                cand = (v, nbrs[(k - step) % len(nbrs)])
                if cand in is_edge:
                    cur = cand
                    break
            else:
                break
        loops.append(loop)
    return loops
