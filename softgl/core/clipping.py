"""Clipping in homogeneous coordinates (GL 2.1 section 2.12).

Every vertex carries one signed distance per clip plane, ``dist (N, P)``, non-negative
inside. The planes are the view volume's near and far planes (``w + z``, ``w - z``),
its four side planes widened to a guard band (a triangle poking out of the viewport
sideways is not cut, only scissored by the rasterizer, as llvmpipe does) and the
user's glClipPlane planes (``plane . p_eye``). Clipping interpolates the clip-space
position, the varyings and the distances linearly, which keeps the perspective-
correct interpolation of what survives exact.

A new vertex on an edge is computed from the edge's two end points in index order,
so the two triangles sharing a clipped edge get the same point and leave no crack.
"""
import numpy as np
from numba import njit, prange

from . import scratch

# Half-width of the guard band in pixels beyond which the side planes clip.
GUARD_BAND_PIXELS = 1 << 16
# A viewport size for which the guard band is the view volume itself (lines clip to it, as
# Mesa's draw module clips them)
NO_GUARD_BAND = (2 * GUARD_BAND_PIXELS, 2 * GUARD_BAND_PIXELS)
# Outcode of a vertex with a NaN or infinite coordinate: every primitive using it is dropped.
REJECT = 1 << 30


def _guard_band(viewport_size):
    gx = max(1.0, GUARD_BAND_PIXELS / max(viewport_size[0] * 0.5, 1.0))
    gy = max(1.0, GUARD_BAND_PIXELS / max(viewport_size[1] * 0.5, 1.0))
    return gx, gy


@njit(cache=True, inline="always")
def _distance(p_clip, p_eye, planes, gx, gy, i, p):
    """Signed distance of vertex i to plane p: near, far, the four guard-band sides, then the user planes."""
    w = p_clip[i, 3]
    if p == 0:
        return w + p_clip[i, 2]
    if p == 1:
        return w - p_clip[i, 2]
    if p == 2:
        return gx * w + p_clip[i, 0]
    if p == 3:
        return gx * w - p_clip[i, 0]
    if p == 4:
        return gy * w + p_clip[i, 1]
    if p == 5:
        return gy * w - p_clip[i, 1]
    u = p - 6
    return (planes[u, 0] * p_eye[i, 0] + planes[u, 1] * p_eye[i, 1]
            + planes[u, 2] * p_eye[i, 2] + planes[u, 3] * p_eye[i, 3])


@njit(cache=True, parallel=True)
def _distances(p_clip, p_eye, planes, gx, gy, out):
    for i in prange(p_clip.shape[0]):
        for p in range(out.shape[1]):
            out[i, p] = _distance(p_clip, p_eye, planes, gx, gy, i, p)


def _user_planes(user_planes):
    return np.ascontiguousarray(user_planes, np.float64).reshape(-1, 4)


@njit(cache=True, parallel=True)
def _outcodes(p_clip, p_eye, planes, gx, gy):
    """Bit p set where a vertex is outside plane p (NaN counts as outside)."""
    n = p_clip.shape[0]
    out = np.empty(n, np.int32)
    for i in prange(n):
        x, y, z, w = p_clip[i, 0], p_clip[i, 1], p_clip[i, 2], p_clip[i, 3]
        if not (np.isfinite(x) and np.isfinite(y) and np.isfinite(z) and np.isfinite(w)):
            out[i] = REJECT   # GL leaves such vertices undefined; their primitives are dropped
            continue
        code = 0
        for p in range(6 + planes.shape[0]):
            if not (_distance(p_clip, p_eye, planes, gx, gy, i, p) >= 0.0):
                code |= 1 << p
        out[i] = code
    return out


@njit(cache=True, parallel=True)
def _classify(codes, prims):
    """0: inside, 1: outside, 2: needs clipping."""
    out = np.empty(prims.shape[0], np.uint8)
    for i in prange(prims.shape[0]):
        c_or, c_and = 0, -1
        for k in range(prims.shape[1]):
            c = codes[prims[i, k]]
            c_or |= c
            c_and &= c
        out[i] = 0 if c_or == 0 else (1 if (c_and != 0 or c_or & REJECT) else 2)
    return out


def _grown(name, a, room):
    """``a`` with ``room`` uninitialised rows after it, in scratch buffer ``name``."""
    out = scratch.array(name, (len(a) + room,) + a.shape[1:])
    out[:len(a)] = a
    return out


def _clip_buffers(p_clip, p_eye, var, user_planes, viewport_size, room):
    """The clip-space positions, varyings and plane distances (``(N, 6 + U)``, non-negative
    inside) of the vertices, each with ``room`` rows after them for the vertices clipping makes."""
    n0 = len(p_clip)
    planes = _user_planes(user_planes)
    dist = scratch.array("clip_dist", (n0 + room, 6 + len(planes)))
    _distances(p_clip, p_eye, planes, *_guard_band(viewport_size), dist[:n0])
    return _grown("clip_p", p_clip, room), _grown("clip_var", var, room), dist


# Distances for a pass that only drops primitives and reads none.
NO_DISTANCES = np.empty((0, 6))


def _codes(p_clip, p_eye, user_planes, viewport_size):
    return _outcodes(p_clip, p_eye, _user_planes(user_planes), *_guard_band(viewport_size))


@njit(cache=True)
def _new_vertex(a, b, p, clip, var, dist, n):
    """Append the point where edge a-b meets plane p (interpolated in index order)."""
    if a > b:
        a, b = b, a
    t = dist[a, p] / (dist[a, p] - dist[b, p])
    for k in range(4):
        clip[n, k] = clip[a, k] + t * (clip[b, k] - clip[a, k])
    for k in range(var.shape[1]):
        var[n, k] = var[a, k] + t * (var[b, k] - var[a, k])
    for k in range(dist.shape[1]):
        dist[n, k] = dist[a, k] + t * (dist[b, k] - dist[a, k])
    dist[n, p] = 0.0


@njit(cache=True)
def _clip_polygons(tris, prov, eflags, cls, clip, var, dist, n0, n_keep, n_clip):
    """Keep the triangles marked 0 in ``cls``, clip those marked 2, in submission order;
    ``clip/var/dist`` have room past row n0."""
    P = dist.shape[1]
    maxv = 3 + P
    out_t = np.empty((n_keep + n_clip * (maxv - 2), 3), np.int32)
    out_p = np.empty(out_t.shape[0], np.int32)
    out_e = np.empty(out_t.shape[0], np.uint8)
    poly = np.empty(maxv + 1, np.int64)
    pe = np.empty(maxv + 1, np.uint8)
    nxt = np.empty(maxv + 1, np.int64)
    ne = np.empty(maxv + 1, np.uint8)
    n = n0
    nt = 0
    for i in range(tris.shape[0]):
        if cls[i] == 0:
            out_t[nt, 0], out_t[nt, 1], out_t[nt, 2] = tris[i, 0], tris[i, 1], tris[i, 2]
            out_p[nt] = prov[i]
            out_e[nt] = eflags[i]
            nt += 1
            continue
        if cls[i] != 2:
            continue
        m = 3
        for k in range(3):
            poly[k] = tris[i, k]
            pe[k] = (eflags[i] >> k) & 1
        for p in range(P):
            mm = 0
            for k in range(m):
                a, b = poly[k], poly[(k + 1) % m]
                da, db = dist[a, p], dist[b, p]
                if da >= 0.0:
                    nxt[mm] = a
                    ne[mm] = pe[k]
                    mm += 1
                    if db < 0.0:
                        _new_vertex(a, b, p, clip, var, dist, n)
                        nxt[mm] = n
                        ne[mm] = 0      # the edge along the clip plane is not a boundary edge
                        mm += 1
                        n += 1
                elif db >= 0.0:
                    _new_vertex(a, b, p, clip, var, dist, n)
                    nxt[mm] = n
                    ne[mm] = pe[k]
                    mm += 1
                    n += 1
            m = mm
            for k in range(m):
                poly[k] = nxt[k]
                pe[k] = ne[k]
            if m < 3:
                break
        if m < 3:
            continue
        for k in range(1, m - 1):
            out_t[nt, 0], out_t[nt, 1], out_t[nt, 2] = poly[0], poly[k], poly[k + 1]
            out_p[nt] = prov[i]
            e = pe[k] << 1
            if k == 1:
                e |= pe[0]
            if k == m - 2:
                e |= pe[m - 1] << 2
            out_e[nt] = e
            nt += 1
    return out_t[:nt], out_p[:nt], out_e[:nt], n


def clip_triangles(p_clip, p_eye, var, tris, prov, eflags, user_planes, viewport_size):
    """Clip triangles to the view volume (sides widened to the guard band) and the user planes.

    ``user_planes (U, 4)`` are eye-space planes, ``viewport_size`` (width, height) sizes
    the guard band. Returns ``(p_clip, var, tris, prov, eflags)`` where new vertices are appended to the
    vertex arrays and triangles entirely outside are gone. ``eflags`` bit k marks edge
    k (v_k -> v_k+1) as a polygon boundary edge, for glPolygonMode(GL_LINE).
    """
    cls = _classify(_codes(p_clip, p_eye, user_planes, viewport_size), tris)
    n_keep, n_clip = _census(cls)
    if n_keep == len(tris):
        return p_clip, var, tris, prov, eflags
    if n_clip == 0:   # only dropping: nothing is cut
        t, p, e, _ = _clip_polygons(tris, prov, eflags, cls, p_clip, var, NO_DISTANCES, len(p_clip), n_keep, 0)
        return p_clip, var, t, p, e
    room = n_clip * 2 * (6 + len(_user_planes(user_planes))) + 8
    clip2, var2, dist = _clip_buffers(p_clip, p_eye, var, user_planes, viewport_size, room)
    t, p, e, n = _clip_polygons(tris, prov, eflags, cls, clip2, var2, dist, len(p_clip), n_keep, n_clip)
    return clip2[:n], var2[:n], t, p, e


@njit(cache=True)
def _census(cls):
    """How many primitives are inside (class 0) and how many need clipping (class 2)."""
    inside = partial = 0
    for c in cls:
        inside += c == 0
        partial += c == 2
    return inside, partial


@njit(cache=True)
def _clip_segments(segs, cls, clip, var, dist, n0):
    """Keep the segments marked 0 in ``cls``, clip those marked 2, in order; returns them,
    the index of the segment each came from, and the vertex count."""
    out = np.empty((segs.shape[0], 2), np.int32)
    src = np.empty(segs.shape[0], np.int64)
    n, ns = n0, 0
    for i in range(segs.shape[0]):
        if cls[i] == 0:
            out[ns, 0], out[ns, 1] = segs[i, 0], segs[i, 1]
            src[ns] = i
            ns += 1
            continue
        if cls[i] != 2:
            continue
        a, b = segs[i, 0], segs[i, 1]
        t0, t1 = 0.0, 1.0
        for p in range(dist.shape[1]):
            da, db = dist[a, p], dist[b, p]
            if da < 0.0 and db < 0.0:
                t0, t1 = 1.0, 0.0
                break
            if da < 0.0:
                t0 = max(t0, da / (da - db))
            elif db < 0.0:
                t1 = min(t1, da / (da - db))
        if t0 >= t1:
            continue
        ends = np.empty(2, np.int64)
        for e in range(2):
            t = t0 if e == 0 else t1
            if (e == 0 and t == 0.0) or (e == 1 and t == 1.0):
                ends[e] = a if e == 0 else b
                continue
            for k in range(4):
                clip[n, k] = clip[a, k] + t * (clip[b, k] - clip[a, k])
            for k in range(var.shape[1]):
                var[n, k] = var[a, k] + t * (var[b, k] - var[a, k])
            ends[e] = n
            n += 1
        out[ns, 0], out[ns, 1] = ends[0], ends[1]
        src[ns] = i
        ns += 1
    return out[:ns], src[:ns], n


def clip_lines(p_clip, p_eye, var, segs, prov, facing, user_planes, viewport_size):
    """Clip line segments ``segs (S, 2)``; returns ``(p_clip, var, segs, prov, facing)``."""
    cls = _classify(_codes(p_clip, p_eye, user_planes, viewport_size), segs)
    n_keep, n_clip = _census(cls)
    if n_keep == len(segs):
        return p_clip, var, segs, prov, facing
    n0 = len(p_clip)
    if n_clip == 0:   # only dropping: nothing is cut
        s, src, _ = _clip_segments(segs, cls, p_clip, var, NO_DISTANCES, n0)
    else:
        clip2, var2, dist = _clip_buffers(p_clip, p_eye, var, user_planes, viewport_size, 2 * n_clip)
        s, src, n = _clip_segments(segs, cls, clip2, var2, dist, n0)
        p_clip, var = clip2[:n], var2[:n]
    # a clipped segment keeps its provoking vertex and facing
    return p_clip, var, s, prov[src], facing[src]


def clip_points(p_clip, p_eye, points, user_planes):
    """Keep the points whose vertex is inside the view volume and every user plane."""
    codes = _outcodes(p_clip, p_eye, _user_planes(user_planes), 1.0, 1.0)
    return points[codes[points] == 0]
