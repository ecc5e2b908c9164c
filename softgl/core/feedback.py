"""The primitives a draw would rasterize, after clipping, culling and polygon mode, for
selection and feedback (GL 2.1 sections 5.2-5.3): no fragments, only window-space vertices.

Mesa runs selection and feedback through its draw module, whose order this follows so that
feedback buffers agree value by value: its decomposition of each primitive mode into
triangles, its clipper (exactly to the view volume, planes x <= w, x >= -w, y <= w, y >= -w,
z >= -w, z <= w, then the user planes, each clipped polygon fanned out from its first vertex
as (v[i-1], v[i], v[0])), culling by the clipped triangle's window-space area, then the
unfilled stage (lines v2-v0, v0-v1, v1-v2 and points v0, v1, v2, each where its edge flag
is set).
"""
from dataclasses import dataclass

import numpy as np

from . import assembly
from .pipeline import _vertex_stage, _texcoords, NO_TEXTURES, FILL, LINE, CULL_FRONT, CULL_BACK
from .varyings import V_BACK, V_FRONT
from .texture import pack_units

POINT_EVENT, LINE_EVENT, POLYGON_EVENT, RESET_EVENT = "point", "line", "polygon", "reset"


@dataclass
class Event:
    """One primitive as feedback reports it: ``kind`` (point, line or polygon), its vertices'
    window coordinates ``win (n, 4)`` (x, y, z, w_clip), colours ``color (n, 4)`` and texture
    coordinates ``texcoord (n, 4)``. A ``reset`` event, no vertices, is the unfilled stage
    restarting the line stipple: the next line's token is GL_LINE_RESET_TOKEN."""
    kind: str
    win: np.ndarray = None
    color: np.ndarray = None
    texcoord: np.ndarray = None


RESET = 8      # draw's DRAW_PIPE_RESET_STIPPLE: the unfilled stage restarts the stipple (a reset token)


def _decompose(mode, n):
    """Mesa's draw_pt_decompose.h, last-vertex provoking: ``(prims, flags)`` where prims are
    vertex indices and flags hold the edge bits (1, 2, 4) of triangles and :data:`RESET`."""
    A = assembly
    if mode == A.POINTS:
        return [(i,) for i in range(n)], [0] * n
    if mode == A.LINES:
        return [(i, i + 1) for i in range(0, n - 1, 2)], [RESET] * (n // 2)
    if mode in (A.LINE_STRIP, A.LINE_LOOP):
        if n < 2:
            return [], []
        segs = [(i, i + 1) for i in range(n - 1)] + ([(n - 1, 0)] if mode == A.LINE_LOOP else [])
        return segs, [RESET] + [0] * (len(segs) - 1)
    tris, flags = [], []
    if mode == A.TRIANGLES:
        for i in range(0, n - 2, 3):
            tris.append((i, i + 1, i + 2)); flags.append(7 | RESET)
    elif mode == A.TRIANGLE_STRIP:
        for i in range(n - 2):
            tris.append((i + 1, i, i + 2) if i & 1 else (i, i + 1, i + 2)); flags.append(7 | RESET)
    elif mode == A.TRIANGLE_FAN:
        for i in range(n - 2):
            tris.append((0, i + 1, i + 2)); flags.append(7 | RESET)
    elif mode in (A.QUADS, A.QUAD_STRIP):
        quads = ([(i, i + 1, i + 2, i + 3) for i in range(0, n - 3, 4)] if mode == A.QUADS
                 else [(i + 2, i, i + 1, i + 3) for i in range(0, n - 3, 2)])
        for q in quads:
            tris += [(q[0], q[1], q[3]), (q[1], q[2], q[3])]
            flags += [1 | 4 | RESET, 1 | 2]
    elif mode == A.POLYGON:
        for i in range(n - 2):
            tris.append((i + 1, i + 2, 0))
            flags.append(1 | (2 if i == n - 3 else 0) | (4 | RESET if i == 0 else 0))
    return tris, flags


def _plane_distances(clip, user_dist):
    """``(n, 6 + U)`` signed distances, draw's plane order, non-negative inside."""
    x, y, z, w = clip[:, 0], clip[:, 1], clip[:, 2], clip[:, 3]
    d = np.stack([w - x, w + x, w - y, w + y, w + z, w - z], 1)
    return np.concatenate([d, user_dist], 1) if user_dist.shape[1] else d


def _clip_polygon(verts, edges, dist_of, lerp):
    """Sutherland-Hodgman as draw_pipe_clip.c's do_clip_tri: ``verts`` vertex handles and
    ``edges`` whether the edge from each is a boundary edge; returns the clipped polygon's
    handles (new ones from ``lerp(a, b, t)``) and their edge flags. An edge along a view-volume
    plane is no boundary edge, one along a user plane is (as draw does, after NVIDIA)."""
    n_planes = dist_of(verts[0]).shape[0]
    poly, flags = list(verts), list(edges)
    for p in range(n_planes):
        if len(poly) < 3:
            return [], []
        if all(dist_of(v)[p] >= 0.0 for v in poly):
            continue
        out, out_flags = [], []
        prev, prev_flag = poly[0], flags[0]
        dp_prev = dist_of(prev)[p]
        for i in range(1, len(poly) + 1):
            v, v_flag = poly[i % len(poly)], flags[i % len(poly)]
            dp = dist_of(v)[p]
            if dp_prev >= 0.0:
                out.append(prev)
                out_flags.append(prev_flag)
            if dp * dp_prev <= 0.0 and dp != dp_prev:
                if dp < 0.0:
                    out.append(lerp(v, prev, dp / (dp - dp_prev)))
                    out_flags.append(p >= 6)
                else:
                    out.append(lerp(prev, v, dp_prev / (dp_prev - dp)))
                    out_flags.append(prev_flag)
            prev, prev_flag, dp_prev = v, v_flag, dp
        poly, flags = out, out_flags
    return (poly, flags) if len(poly) >= 3 else ([], [])


def feedback_primitives(call, geometry, lighting, textures=()):
    """The primitives of a :class:`softgl.core.pipeline.DrawCall` as selection and feedback see
    them: a list of :class:`Event` in the order Mesa's draw module produces them."""
    packed = pack_units(list(textures)) if textures else NO_TEXTURES
    n_units = packed[4]
    p_eye, p_clip, var, tex_column = _vertex_stage(call, geometry, lighting, textures, n_units)
    n = len(p_clip)
    elements = np.arange(n) if call.elements is None else np.asarray(call.elements)
    prims, flags = _decompose(call.mode, len(elements))
    planes = np.asarray(geometry.user_planes, np.float64).reshape(-1, 4)
    user_dist = p_eye @ planes.T if len(planes) else np.zeros((n, 0))
    dist = _plane_distances(p_clip, user_dist)
    # front and back colours side by side; a back-facing polygon with two-sided lighting takes
    # the back ones, as draw's twoside stage gives them
    back = V_BACK if lighting.enabled and lighting.two_sided and lighting.long_varyings else V_FRONT
    colors = np.concatenate([var[:, V_FRONT:V_FRONT + 4], var[:, back:back + 4]], 1)
    if n_units and textures[0].texture is not None:
        texc = var[:, tex_column:tex_column + 4]
    else:
        # a unit without a texture: the coordinates as given (Mesa reports them all the same)
        texc = np.broadcast_to(_texcoords(call, 0), (n, 4))
    edge = (np.ones(n, bool) if call.edge_flags is None else np.asarray(call.edge_flags) != 0)
    # vertex handles: ("v", index) for the draw's vertices, ("c", k) for clipped ones
    made = []

    def attrs(h):
        if h[0] == "v":
            i = h[1]
            return p_clip[i], dist[i], colors[i], texc[i], edge[i]
        return made[h[1]]

    def dist_of(h):
        return attrs(h)[1]

    def lerp(a, b, t):
        ca, da, cola, ta, _ = attrs(a)
        cb, db, colb, tb, eb = attrs(b)
        made.append((ca + t * (cb - ca), da + t * (db - da), cola + t * (colb - cola), ta + t * (tb - ta), eb))
        return ("c", len(made) - 1)

    vx, vy, vw, vh = (float(v) for v in geometry.viewport)
    near, far = (float(v) for v in geometry.depth_range)

    def window(hs):
        rows = [attrs(h) for h in hs]
        clip = np.array([r[0] for r in rows], np.float64)
        w = clip[:, 3]
        with np.errstate(divide="ignore", invalid="ignore"):
            ndc = clip[:, :3] / w[:, None]
        win = np.stack([(ndc[:, 0] + 1.0) * 0.5 * vw + vx, (ndc[:, 1] + 1.0) * 0.5 * vh + vy,
                        ndc[:, 2] * 0.5 * (far - near) + 0.5 * (near + far), w], 1)
        return (win, np.array([r[2] for r in rows], np.float64), np.array([r[3] for r in rows], np.float64),
                [bool(r[4]) for r in rows])

    events = []
    kind = assembly.kind_of(call.mode)
    mode_front, mode_back = geometry.polygon_mode
    for prim, fl in zip(prims, flags):
        hs = [("v", int(elements[k])) for k in prim]
        if any(not np.isfinite(p_clip[h[1]]).all() for h in hs):
            continue
        if kind == assembly.KIND_POINTS:
            if (dist[hs[0][1]] >= 0.0).all():
                win, col, tex, _ = window(hs)
                events.append(Event(POINT_EVENT, win, col[:, :4], tex))
            continue
        if kind == assembly.KIND_LINES:
            d0, d1 = dist[hs[0][1]], dist[hs[1][1]]
            if ((d0 < 0.0) & (d1 < 0.0)).any():
                continue
            t0 = t1 = 0.0
            for p in range(len(d0)):
                if d0[p] < 0.0:
                    t0 = max(t0, d0[p] / (d0[p] - d1[p]))
                elif d1[p] < 0.0:
                    t1 = max(t1, d1[p] / (d1[p] - d0[p]))
            if t0 + t1 >= 1.0 and (t0 > 0.0 or t1 > 0.0):
                continue
            a, b = hs
            ends = [lerp(a, b, t0) if t0 > 0.0 else a, lerp(b, a, t1) if t1 > 0.0 else b]
            win, col, tex, _ = window(ends)
            # draw's feedback stage writes a reset token only after the unfilled stage asks
            events.append(Event(LINE_EVENT, win, col[:, :4], tex))
            continue
        # the edge from each vertex is drawn (polygon mode GL_LINE) where the primitive's edge
        # bit and the vertex's edge flag both say so
        vertex_edges = [bool(fl & bit) and edge[h[1]] for h, bit in zip(hs, (1, 2, 4))]
        if any((dist[h[1]] < 0.0).any() for h in hs):
            poly, poly_edges = _clip_polygon(hs, vertex_edges, dist_of, lerp)
            if len(poly) < 3:
                continue
            # fanned out as (v[i-1], v[i], v[0]): edge 0 always on the boundary, edge 2 on the
            # first triangle, edge 1 on the last
            m = len(poly)
            tris = [[poly[i - 1], poly[i], poly[0]] for i in range(2, m)]
            tri_edges = [[poly_edges[i - 1], poly_edges[i] and i == m - 1, poly_edges[0] and i == 2]
                         for i in range(2, m)]
            tri_flags = [fl & RESET] + [0] * (len(tris) - 1)
        else:
            tris, tri_edges, tri_flags = [hs], [vertex_edges], [fl & RESET]
        for tri, tri_edge, f in zip(tris, tri_edges, tri_flags):
            win, col, tex, _ = window(tri)
            area = ((win[1, 0] - win[0, 0]) * (win[2, 1] - win[0, 1])
                    - (win[2, 0] - win[0, 0]) * (win[1, 1] - win[0, 1]))
            front = (area > 0) == geometry.front_ccw
            if (geometry.cull & CULL_FRONT and front) or (geometry.cull & CULL_BACK and not front):
                continue
            face_mode = mode_front if front else mode_back
            col = col[:, :4] if front else col[:, 4:]
            if face_mode == FILL:
                events.append(Event(POLYGON_EVENT, win, col, tex))
            elif face_mode == LINE:
                if f & RESET:
                    events.append(Event(RESET_EVENT))
                for k0, k1 in ((2, 0), (0, 1), (1, 2)):
                    if tri_edge[k0]:
                        events.append(Event(LINE_EVENT, win[[k0, k1]], col[[k0, k1]], tex[[k0, k1]]))
            else:
                for k in range(3):
                    if tri_edge[k]:
                        events.append(Event(POINT_EVENT, win[[k]], col[[k]], tex[[k]]))
    return events


def selection_depths(call, geometry, lighting, textures=()):
    """Window depths of every vertex of the primitives a draw would rasterize (its selection
    hits), ``(k,) float64``. Order does not matter to a hit record, so where no primitive
    needs cutting this is computed for all primitives at once; otherwise from
    :func:`feedback_primitives`."""
    from .pipeline import _primitives
    from .vertex import Lighting
    # selection reads positions only: no lighting, no texture coordinates
    p_eye, p_clip, _, _ = _vertex_stage(call, geometry, Lighting(), (), 0)
    prims, _, eflags = _primitives(call, True)
    planes = np.asarray(geometry.user_planes, np.float64).reshape(-1, 4)
    user_dist = p_eye @ planes.T if len(planes) else np.zeros((len(p_clip), 0))
    with np.errstate(invalid="ignore"):
        outside = ~(_plane_distances(p_clip, user_dist) >= 0.0)        # NaN counts as outside
    prims = prims.reshape(len(prims), -1)
    out = outside[prims]                                                # (P, k, planes)
    partial = out.any((1, 2)) & ~out.all(1).any(1)
    if partial.any():
        events = feedback_primitives(call, geometry, lighting, textures)
        return np.concatenate([e.win[:, 2] for e in events if e.win is not None] or [np.zeros(0)])
    keep = ~out.any((1, 2))
    prims, eflags = prims[keep], eflags[keep]
    w = p_clip[:, 3]
    with np.errstate(divide="ignore", invalid="ignore"):
        z = p_clip[:, 2] / w * 0.5 * (geometry.depth_range[1] - geometry.depth_range[0]) \
            + 0.5 * (geometry.depth_range[0] + geometry.depth_range[1])
    if prims.shape[1] < 3:
        return z[prims].reshape(-1)
    vx, vy, vw, vh = geometry.viewport
    x = p_clip[:, 0] / w * 0.5 * vw
    y = p_clip[:, 1] / w * 0.5 * vh
    a, b, c = prims[:, 0], prims[:, 1], prims[:, 2]
    area = (x[b] - x[a]) * (y[c] - y[a]) - (x[c] - x[a]) * (y[b] - y[a])
    front = (area > 0) == geometry.front_ccw
    visible = np.ones(len(prims), bool)
    if geometry.cull & CULL_FRONT:
        visible &= ~front
    if geometry.cull & CULL_BACK:
        visible &= front
    mode = np.where(front, geometry.polygon_mode[0], geometry.polygon_mode[1])
    depths = [z[prims[visible & (mode == FILL)]].reshape(-1)]
    for k in range(3):
        # an edge drawn as a line (or its first vertex as a point) brings its vertices' depths
        drawn = visible & (mode != FILL) & ((eflags & (1 << k)) != 0)
        depths.append(z[prims[drawn, k]])
        depths.append(z[prims[drawn & (mode == LINE), (k + 1) % 3]])
    return np.concatenate(depths)
