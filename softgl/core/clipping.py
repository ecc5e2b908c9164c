"""Clipping in homogeneous coordinates (GL 2.1 section 2.12), as Mesa's draw module clips.

Every vertex has one signed distance per clip plane, float32, non-negative inside
(computed where the clipper needs it; the vertices it makes keep theirs). The planes come in Mesa's order (draw_pipe_clip.c takes them lowest
bit first): the view volume's right, left, top and bottom sides (``w - x``, ``w + x``,
``w - y``, ``w + y``), optionally widened to a guard band of ``GUARD_BAND_PIXELS`` (a
triangle poking out of the viewport sideways is then not cut, only scissored), its near and
far planes (``w + z``, ``w - z``) and the user's glClipPlane planes (``plane . p_eye``).
llvmpipe asks for the guard band only when the framebuffer has no depth buffer
(lp_state_derived.c, check_linear_rasterizer), so GL draws clip to the volume itself
(:data:`NO_GUARD_BAND`).

Mesa clips in float32, and where a pixel centre falls exactly on a texel edge next to a
vertex that clipping made, float32 rounding decides the texel. So the clipper works on
Mesa's float32 clip coordinates and varyings and copies draw_pipe_clip.c's arithmetic: a
distance is the float32 sum ``w + z`` (and so on); a new vertex is interpolated from the
end of the edge nearer the plane, ``t = -d_near / (d_far - d_near)``, ``v = v_near + t *
(v_far - v_near)`` in float32 (interp(), LINTERP), which gives both triangles sharing an
edge the same point (no crack); the view volume's distances of the new vertex are
computed again from its position; only the planes some vertex of the primitive is outside
of cut it; a clipped polygon goes out as the fan ``(v[i-1], v[i], v[0])`` (emit_poly(),
provoking vertex last), which decides the vertex llvmpipe's attribute planes start from.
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
def _volume_distance(p_clip, gx, gy, i, p):
    """float32 distance of vertex i to view-volume plane p (0-5): right, left, top, bottom
    (widened by ``gx``, ``gy``), near, far; Mesa's dot4 with a plane of 0s and 1s is the
    float32 sum or difference of two coordinates."""
    w = p_clip[i, 3]
    if p == 0:
        return np.float32(gx * w - p_clip[i, 0])
    if p == 1:
        return np.float32(gx * w + p_clip[i, 0])
    if p == 2:
        return np.float32(gy * w - p_clip[i, 1])
    if p == 3:
        return np.float32(gy * w + p_clip[i, 1])
    if p == 4:
        return w + p_clip[i, 2]
    return w - p_clip[i, 2]


@njit(cache=True, inline="always")
def _distance(p_clip, p_eye, planes, gx, gy, i, p):
    """float32 signed distance of vertex i to plane p: the view volume's six, then the user planes."""
    if p < 6:
        return _volume_distance(p_clip, gx, gy, i, p)
    u = p - 6
    return np.float32(planes[u, 0] * p_eye[i, 0] + planes[u, 1] * p_eye[i, 1]
                      + planes[u, 2] * p_eye[i, 2] + planes[u, 3] * p_eye[i, 3])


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


def _new_rows(room, n_var, n_planes):
    """float32 rows for up to ``room`` vertices that clipping makes: clip coordinates,
    varyings and plane distances (``6 + n_planes`` of them, non-negative inside)."""
    return (scratch.array("clip_p", (room, 4), np.float32), scratch.array("clip_var", (room, n_var), np.float32),
            scratch.array("clip_dist", (room, 6 + n_planes), np.float32))


def _with_new_rows(a, new32):
    """``a`` (float64) with the float32 rows clipping made appended (in place in the draw's
    scratch buffer when it has room: copying a million vertices' varyings cost 30 ms)."""
    if not len(new32):
        return a
    out = scratch.with_rows(a, len(new32))
    out[len(a):] = new32
    return out


def _mesa_clip(p_clip32):
    """Mesa's float32 clip coordinates, C-contiguous."""
    p = np.ascontiguousarray(p_clip32, np.float32)
    if p.ndim != 2 or p.shape[1] != 4:
        raise ValueError(f"p_clip32 must be (N, 4), got {p.shape}")
    return p


def _codes(p_clip32, p_eye, user_planes, gx, gy):
    return _outcodes(p_clip32, p_eye, _user_planes(user_planes), gx, gy)


@njit(cache=True, inline="always")
def _dist_at(p32, p_eye, planes, gx, gy, new_dist, n0, i, p):
    """Vertex i's distance to plane p: computed for the draw's own vertices, kept for those
    clipping made (rows of ``new_dist`` from n0 on)."""
    if i < n0:
        return _distance(p32, p_eye, planes, gx, gy, i, p)
    return new_dist[i - n0, p]


@njit(cache=True, inline="always")
def _row_at(a, new, n0, i, k):
    """Column k of vertex i as float32: from ``a`` for the draw's own vertices, from ``new``
    for those clipping made."""
    return np.float32(a[i, k]) if i < n0 else new[i - n0, k]


@njit(cache=True)
def _new_vertex(a, b, p, p32, var, p_eye, planes, gx, gy, new_clip, new_var, new_dist, n0, n):
    """Append vertex n, where edge a-b meets plane p, as Mesa's interp() makes it (float32):
    from the outside end when it is strictly nearer the plane, else from the inside end."""
    if _dist_at(p32, p_eye, planes, gx, gy, new_dist, n0, a, p) < 0.0:
        a, b = b, a                 # a inside, b outside
    da = _dist_at(p32, p_eye, planes, gx, gy, new_dist, n0, a, p)
    db = _dist_at(p32, p_eye, planes, gx, gy, new_dist, n0, b, p)
    if -db < da:
        a, b, da, db = b, a, db, da     # interpolate from the nearer end
    t = -da / (db - da)
    m = n - n0
    for k in range(4):
        ca, cb = _row_at(p32, new_clip, n0, a, k), _row_at(p32, new_clip, n0, b, k)
        new_clip[m, k] = ca + t * (cb - ca)
    for k in range(new_var.shape[1]):
        va, vb = _row_at(var, new_var, n0, a, k), _row_at(var, new_var, n0, b, k)
        new_var[m, k] = va + t * (vb - va)
    for k in range(new_dist.shape[1]):
        if k < 6:
            new_dist[m, k] = _volume_distance(new_clip, gx, gy, m, k)
        else:
            dka = _dist_at(p32, p_eye, planes, gx, gy, new_dist, n0, a, k)
            dkb = _dist_at(p32, p_eye, planes, gx, gy, new_dist, n0, b, k)
            new_dist[m, k] = dka + t * (dkb - dka)
    new_dist[m, p] = 0.0


@njit(cache=True)
def _clip_polygons(tris, prov, eflags, cls, codes, p32, var, p_eye, planes, gx, gy, new_clip, new_var, new_dist,
                   n_keep, n_clip):
    """Keep the triangles marked 0 in ``cls``, clip those marked 2, in submission order. The
    vertices clipping makes go to the float32 rows of ``new_clip``, ``new_var`` and
    ``new_dist`` and are numbered from ``len(p32)`` on."""
    n0 = p32.shape[0]
    P = 6 + planes.shape[0]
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
        outside = 0
        for k in range(3):
            poly[k] = tris[i, k]
            pe[k] = (eflags[i] >> k) & 1
            outside |= codes[tris[i, k]]
        for p in range(P):
            if not (outside >> p) & 1:
                continue            # Mesa cuts only by the planes a vertex of the triangle is outside of
            mm = 0
            for k in range(m):
                a, b = poly[k], poly[(k + 1) % m]
                da = _dist_at(p32, p_eye, planes, gx, gy, new_dist, n0, a, p)
                db = _dist_at(p32, p_eye, planes, gx, gy, new_dist, n0, b, p)
                if da >= 0.0:
                    nxt[mm] = a
                    ne[mm] = pe[k]
                    mm += 1
                    if db < 0.0:
                        _new_vertex(a, b, p, p32, var, p_eye, planes, gx, gy, new_clip, new_var, new_dist, n0, n)
                        nxt[mm] = n
                        ne[mm] = 0      # the edge along the clip plane is not a boundary edge
                        mm += 1
                        n += 1
                elif db >= 0.0:
                    _new_vertex(a, b, p, p32, var, p_eye, planes, gx, gy, new_clip, new_var, new_dist, n0, n)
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
        # Mesa's fan (v[k], v[k+1], v[0]); edge j runs from vertex j to vertex j + 1
        for k in range(1, m - 1):
            out_t[nt, 0], out_t[nt, 1], out_t[nt, 2] = poly[k], poly[k + 1], poly[0]
            out_p[nt] = prov[i]
            e = pe[k]
            if k == m - 2:
                e |= pe[m - 1] << 1
            if k == 1:
                e |= pe[0] << 2
            out_e[nt] = e
            nt += 1
    return out_t[:nt], out_p[:nt], out_e[:nt], n - n0


def clip_triangles(p_clip, p_eye, var, tris, prov, eflags, user_planes, viewport_size, p_clip32=None):
    """Clip triangles to the view volume (sides widened to the guard band) and the user planes.

    ``p_clip (N, 4)`` are the vertices' clip coordinates and ``p_clip32 (N, 4) float32`` the
    same as Mesa computes them in float32 (``p_clip`` rounded when not given), which decide
    what is cut and where. ``user_planes (U, 4)`` are eye-space planes, ``viewport_size``
    (width, height) sizes the guard band. Returns ``(p_clip, var, tris, prov, eflags)``
    where new vertices (float32 values, see the module's notes) are appended to the vertex
    arrays and triangles entirely outside are gone. ``eflags`` bit k marks edge k
    (v_k -> v_k+1) as a polygon boundary edge, for glPolygonMode(GL_LINE).
    """
    p32 = _mesa_clip(p_clip if p_clip32 is None else p_clip32)
    gx, gy = _guard_band(viewport_size)
    codes = _codes(p32, p_eye, user_planes, gx, gy)
    cls = _classify(codes, tris)
    n_keep, n_clip = _census(cls)
    if n_keep == len(tris):
        return p_clip, var, tris, prov, eflags
    planes = _user_planes(user_planes)
    room = n_clip * 2 * (6 + len(planes)) + 8 if n_clip else 0      # only dropping: nothing is cut
    new_clip, new_var, new_dist = _new_rows(room, var.shape[1], len(planes))
    t, p, e, made = _clip_polygons(tris, prov, eflags, cls, codes, p32, np.ascontiguousarray(var, np.float64),
                                   np.ascontiguousarray(p_eye, np.float64), planes, gx, gy, new_clip, new_var,
                                   new_dist, n_keep, n_clip)
    return _with_new_rows(p_clip, new_clip[:made]), _with_new_rows(var, new_var[:made]), t, p, e


@njit(cache=True)
def _census(cls):
    """How many primitives are inside (class 0) and how many need clipping (class 2)."""
    inside = partial = 0
    for c in cls:
        inside += c == 0
        partial += c == 2
    return inside, partial


@njit(cache=True)
def _line_end(o, i, t, p32, var, new_clip, new_var, m):
    """Mesa's interp() for a line end: ``v_o + t * (v_i - v_o)`` in float32, into new row m
    (a line's ends are always the draw's own vertices)."""
    for k in range(4):
        new_clip[m, k] = p32[o, k] + t * (p32[i, k] - p32[o, k])
    for k in range(var.shape[1]):
        vo, vi = np.float32(var[o, k]), np.float32(var[i, k])
        new_var[m, k] = vo + t * (vi - vo)


@njit(cache=True)
def _clip_segments(segs, cls, codes, p32, var, p_eye, planes, gx, gy, new_clip, new_var):
    """Keep the segments marked 0 in ``cls``, clip those marked 2 as Mesa's do_clip_line()
    does (float32; each end that is outside a plane moves by the largest cut from its own
    side), in order; returns them, the index of the segment each came from, and how many
    vertices clipping made (rows of ``new_clip`` and ``new_var``, numbered from
    ``len(p32)`` on)."""
    n0 = p32.shape[0]
    out = np.empty((segs.shape[0], 2), np.int32)
    src = np.empty(segs.shape[0], np.int64)
    n, ns = n0, 0
    zero = np.float32(0.0)
    for i in range(segs.shape[0]):
        if cls[i] == 0:
            out[ns, 0], out[ns, 1] = segs[i, 0], segs[i, 1]
            src[ns] = i
            ns += 1
            continue
        if cls[i] != 2:
            continue
        a, b = segs[i, 0], segs[i, 1]
        t0, t1 = zero, zero
        gone = False
        for p in range(6 + planes.shape[0]):
            da = _distance(p32, p_eye, planes, gx, gy, a, p)
            db = _distance(p32, p_eye, planes, gx, gy, b, p)
            if db < 0.0:
                t1 = max(t1, db / (db - da))
            if da < 0.0:
                t0 = max(t0, da / (da - db))
            if t0 + t1 >= 1.0:
                gone = True
                break
        if gone:
            continue
        ends = np.empty(2, np.int64)
        ends[0], ends[1] = a, b
        if codes[a] != 0:
            _line_end(a, b, t0, p32, var, new_clip, new_var, n - n0)
            ends[0] = n
            n += 1
        if codes[b] != 0:
            _line_end(b, a, t1, p32, var, new_clip, new_var, n - n0)
            ends[1] = n
            n += 1
        out[ns, 0], out[ns, 1] = ends[0], ends[1]
        src[ns] = i
        ns += 1
    return out[:ns], src[:ns], n - n0


def clip_lines(p_clip, p_eye, var, segs, prov, facing, user_planes, viewport_size, p_clip32=None):
    """Clip line segments ``segs (S, 2)``; returns ``(p_clip, var, segs, prov, facing)``.
    ``p_clip32`` as for :func:`clip_triangles`."""
    p32 = _mesa_clip(p_clip if p_clip32 is None else p_clip32)
    gx, gy = _guard_band(viewport_size)
    codes = _codes(p32, p_eye, user_planes, gx, gy)
    cls = _classify(codes, segs)
    n_keep, n_clip = _census(cls)
    if n_keep == len(segs):
        return p_clip, var, segs, prov, facing
    planes = _user_planes(user_planes)
    new_clip, new_var, _ = _new_rows(2 * n_clip, var.shape[1], len(planes))
    s, src, made = _clip_segments(segs, cls, codes, p32, np.ascontiguousarray(var, np.float64),
                                  np.ascontiguousarray(p_eye, np.float64), planes, gx, gy, new_clip, new_var)
    p_clip, var = _with_new_rows(p_clip, new_clip[:made]), _with_new_rows(var, new_var[:made])
    # a clipped segment keeps its provoking vertex and facing
    return p_clip, var, s, prov[src], facing[src]


def any_outside(p_clip, p_eye, user_planes, p_clip32=None):
    """Whether any vertex is outside the view volume or a user plane (``p_clip32`` as for
    :func:`clip_triangles`): Mesa's draw module then runs its pipeline for the whole draw."""
    codes = _codes(_mesa_clip(p_clip if p_clip32 is None else p_clip32), p_eye, user_planes, 1.0, 1.0)
    return bool(np.any(codes != 0))


def clip_points(p_clip, p_eye, points, user_planes, p_clip32=None):
    """Keep the points whose vertex is inside the view volume and every user plane
    (``p_clip32`` as for :func:`clip_triangles`)."""
    codes = _codes(_mesa_clip(p_clip if p_clip32 is None else p_clip32), p_eye, user_planes, 1.0, 1.0)
    return points[codes[points] == 0]
