"""Primitive assembly: a GL primitive mode and a vertex sequence -> points, segments or triangles.

Follows GL 2.1 section 2.6.1 and Mesa's choices where GL leaves one: a quad
(v0, v1, v2, v3) is split along v0-v2, a polygon is a fan around v0, odd triangles
of a strip are wound (v1, v0, v2). The provoking vertex (flat shading) is the last
vertex of each point, line, triangle or quad, and the first of a polygon.
Edge flags (bit k: edge v_k -> v_k+1 is a polygon boundary) tell glPolygonMode(GL_LINE)
which edges to draw; a line segment's flag is 1 where it starts a primitive, where the
line stipple pattern restarts.
"""
import numpy as np

POINTS, LINES, LINE_LOOP, LINE_STRIP, TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN, QUADS, QUAD_STRIP, POLYGON = range(10)
KIND_POINTS, KIND_LINES, KIND_TRIANGLES = "points", "lines", "triangles"
RESTART = 0b1000     # triangle flag: Mesa's draw module restarts the line stipple here


def kind_of(mode):
    """'points', 'lines' or 'triangles' for a GL primitive mode number (GL_POINTS = 0 ...)."""
    return KIND_POINTS if mode == POINTS else KIND_LINES if mode <= LINE_STRIP else KIND_TRIANGLES


def assemble(mode, vertices, quads_v1_v3=False):
    """Assemble primitives from a sequence of vertex indices.

    Parameters
    ----------
    mode : int
        GL primitive mode (GL_POINTS = 0 ... GL_POLYGON = 9).
    vertices : (n,) int array
        Vertex index of each element in order (``arange(n)`` for immediate mode).
    quads_v1_v3 : bool
        Decompose as Mesa's draw module does when its unfilled or polygon-stipple stage runs:
        GL_QUADS split along v1-v3, into (v0, v1, v3) and (v1, v2, v3) (otherwise along v0-v2,
        as Mesa draws filled quads), quad strips as (v2, v0, v3) and (v0, v1, v3), polygons
        as (v_i+1, v_i+2, v0); and bit 3 of a triangle's flags set where draw restarts the
        line stipple (each triangle of the triangle modes, the first of each quad and of a
        polygon), for polygons drawn as stippled lines.

    Returns
    -------
    prims : (P,) or (P, 2) or (P, 3) int32
    prov : (P,) int32
        Provoking vertex index of each primitive.
    eflags : (P,) uint8
        Boundary-edge bits for triangles; for segments 1 where a primitive starts (each
        segment of GL_LINES, the first of a strip or loop); zeros for points.
    """
    v = np.asarray(vertices, np.int32)
    n = len(v)
    empty2, empty3 = np.zeros((0, 2), np.int32), np.zeros((0, 3), np.int32)
    none = np.zeros(0, np.int32), np.zeros(0, np.uint8)
    if mode == POINTS:
        return v, v.copy(), np.zeros(n, np.uint8)
    if mode == LINES:
        m = n // 2
        s = v[:2 * m].reshape(m, 2)
        return s, s[:, 1].copy(), np.ones(m, np.uint8)
    if mode in (LINE_STRIP, LINE_LOOP):
        if n < 2:
            return (empty2, *none)
        w = np.append(v, v[0]) if mode == LINE_LOOP else v
        s = np.stack([w[:-1], w[1:]], 1)
        restart = np.zeros(len(s), np.uint8)
        restart[0] = 1
        return s, s[:, 1].copy(), restart
    restart = RESTART if quads_v1_v3 else 0
    if mode == TRIANGLES:
        m = n // 3
        t = v[:3 * m].reshape(m, 3)
        return t, t[:, 2].copy(), np.full(m, 7 | restart, np.uint8)
    if n < 3:
        return (empty3, *none)
    if mode == TRIANGLE_STRIP:
        i = np.arange(n - 2)
        odd = i % 2 == 1
        t = np.stack([np.where(odd, v[i + 1], v[i]), np.where(odd, v[i], v[i + 1]), v[i + 2]], 1)
        return t, v[i + 2].copy(), np.full(n - 2, 7 | restart, np.uint8)
    if mode == TRIANGLE_FAN:
        i = np.arange(n - 2)
        t = np.stack([np.full(n - 2, v[0]), v[i + 1], v[i + 2]], 1)
        return t, v[i + 2].copy(), np.full(n - 2, 7 | restart, np.uint8)
    if mode == QUADS or mode == QUAD_STRIP:
        if mode == QUADS:
            m = n // 4
            q = v[:4 * m].reshape(m, 4)
        else:
            m = (n - 2) // 2
            if m < 1:
                return (empty3, *none)
            k = 2 * np.arange(m)
            q = np.stack([v[k], v[k + 1], v[k + 3], v[k + 2]], 1)
        t = np.empty((2 * m, 3), np.int32)
        if quads_v1_v3:
            # a quad strip's quads are (v0, v1, v3, v2) here, Mesa's QUAD(v2, v0, v1, v3)
            a, b, c, d = (0, 1, 2, 3) if mode == QUADS else (3, 0, 1, 2)
            t[0::2] = q[:, [a, b, d]]
            t[1::2] = q[:, [b, c, d]]
            flags = np.tile(np.array([0b101 | RESTART, 0b011], np.uint8), m)
        else:
            t[0::2] = q[:, [0, 1, 2]]
            t[1::2] = q[:, [0, 2, 3]]
            flags = np.tile(np.array([0b011, 0b110], np.uint8), m)
        prov = np.repeat(q[:, 3] if mode == QUADS else q[:, 2], 2)
        return t, prov.astype(np.int32), flags
    if mode == POLYGON:
        i = np.arange(n - 2)
        if quads_v1_v3:
            t = np.stack([v[i + 1], v[i + 2], np.full(n - 2, v[0])], 1)
            flags = np.full(n - 2, 0b001, np.uint8)
            flags[0] |= 0b100 | RESTART
            flags[-1] |= 0b010
        else:
            t = np.stack([np.full(n - 2, v[0]), v[i + 1], v[i + 2]], 1)
            flags = np.full(n - 2, 0b010, np.uint8)
            flags[0] |= 0b001
            flags[-1] |= 0b100
        return t, np.full(n - 2, v[0], np.int32), flags
    raise ValueError(f"unknown primitive mode {mode}")
