"""One- and two-dimensional evaluators: glMap*, glGetMap*, glEvalCoord*, glMapGrid*, glEvalMesh*,
glEvalPoint* (GL 2.1 section 5.1).

An evaluated point is the Bernstein (Bezier) polynomial of the control points at the
normalised parameter ``(u - u1) / (u2 - u1)``; glEvalCoord sends it on as the glColor,
glTexCoord, glNormal and glVertex calls the enabled maps give, in that order, as Mesa's vbo
module does (so the current values follow the evaluated ones). GL_AUTO_NORMAL gives a
two-dimensional vertex map's normal as the normalised cross product of its partial
derivatives. Colour-index maps are accepted and kept; RGBA contexts never evaluate them.
"""
from dataclasses import dataclass
from math import comb

import numpy as np

from . import _enums as E
from .dispatch import glfunc, invalid_enum, invalid_value
from .queries import EXTRA_STATE

MAX_EVAL_ORDER = 30        # as Mesa

# Components of each map target (GL 2.1 table 5.1); MAP2_* targets are MAP1_* + 0x20
COMPONENTS = {E.GL_MAP1_VERTEX_3: 3, E.GL_MAP1_VERTEX_4: 4, E.GL_MAP1_INDEX: 1, E.GL_MAP1_COLOR_4: 4,
              E.GL_MAP1_NORMAL: 3, E.GL_MAP1_TEXTURE_COORD_1: 1, E.GL_MAP1_TEXTURE_COORD_2: 2,
              E.GL_MAP1_TEXTURE_COORD_3: 3, E.GL_MAP1_TEXTURE_COORD_4: 4}
TWO_D = E.GL_MAP2_VERTEX_3 - E.GL_MAP1_VERTEX_3
COMPONENTS.update({t + TWO_D: k for t, k in list(COMPONENTS.items())})
# The highest-dimension enabled map of each attribute is the one evaluated
TEXCOORD_MAPS = (E.GL_MAP1_TEXTURE_COORD_4, E.GL_MAP1_TEXTURE_COORD_3, E.GL_MAP1_TEXTURE_COORD_2,
                 E.GL_MAP1_TEXTURE_COORD_1)
VERTEX_MAPS = (E.GL_MAP1_VERTEX_4, E.GL_MAP1_VERTEX_3)


@dataclass
class Map:
    """One evaluator map: ``points (uorder, vorder, k)`` float64 (vorder 1 for 1D maps) over
    the domain ``[u1, u2] x [v1, v2]``."""
    points: np.ndarray
    u1: float
    u2: float
    v1: float = 0.0
    v2: float = 1.0


def default_map(target):
    """GL's initial map: order 1, the attribute's initial value (GL 2.1 table 6.27)."""
    k = COMPONENTS[target]
    base = target - TWO_D if target >= E.GL_MAP2_COLOR_4 else target
    value = {E.GL_MAP1_VERTEX_3: (0, 0, 0), E.GL_MAP1_VERTEX_4: (0, 0, 0, 1), E.GL_MAP1_INDEX: (1,),
             E.GL_MAP1_COLOR_4: (1, 1, 1, 1), E.GL_MAP1_NORMAL: (0, 0, 1), E.GL_MAP1_TEXTURE_COORD_1: (0,),
             E.GL_MAP1_TEXTURE_COORD_2: (0, 0), E.GL_MAP1_TEXTURE_COORD_3: (0, 0, 0),
             E.GL_MAP1_TEXTURE_COORD_4: (0, 0, 0, 1)}[base]
    return Map(np.array(value, np.float64).reshape(1, 1, k), 0.0, 1.0)


def _map(c, target):
    m = c.maps.get(target)
    return m if m is not None else default_map(target)


# --- defining maps ----------------------------------------------------------------------

def _control_points(points, order, stride, k, what):
    """``(order, k)`` rows from a flat array read with ``stride`` values between rows."""
    flat = np.asarray(points, np.float64).reshape(-1)
    need = (order - 1) * stride + k
    if flat.size < need:
        raise ValueError(f"{what}: {flat.size} control values given, the order and stride need {need}")
    idx = np.arange(order)[:, None] * stride + np.arange(k)[None, :]
    return flat[idx]


@glfunc()
def glMap1f(c, target, u1, u2, *args):
    """A one-dimensional map: ``glMap1f(target, u1, u2, points)`` as PyOpenGL takes it (``points``
    ``(order, k)``), or ``glMap1f(target, u1, u2, stride, order, points)`` as C does."""
    if target not in COMPONENTS or target >= E.GL_MAP2_COLOR_4:
        return invalid_enum(c)
    k = COMPONENTS[target]
    if len(args) == 1:
        pts = np.asarray(args[0], np.float64)
        pts = pts.reshape(len(pts), -1) if pts.ndim else pts.reshape(1, 1)
        order, stride, flat = len(pts), pts.shape[1], pts
    elif len(args) == 3:
        stride, order, flat = int(args[0]), int(args[1]), args[2]
    else:
        raise ValueError("glMap1f takes (target, u1, u2, points) or (target, u1, u2, stride, order, points)")
    if u1 == u2 or not 1 <= order <= MAX_EVAL_ORDER or stride < k:
        return invalid_value(c)
    rows = _control_points(flat, order, stride, k, "glMap1")
    c.maps[target] = Map(rows.reshape(order, 1, k), float(u1), float(u2))


@glfunc()
def glMap2f(c, target, u1, u2, *args):
    """A two-dimensional map: ``glMap2f(target, u1, u2, v1, v2, points)`` as PyOpenGL takes it
    (``points (uorder, vorder, k)``), or C's ``(target, u1, u2, ustride, uorder, v1, v2, vstride,
    vorder, points)``."""
    if target not in COMPONENTS or target < E.GL_MAP2_COLOR_4:
        return invalid_enum(c)
    k = COMPONENTS[target]
    if len(args) == 3:
        v1, v2 = args[0], args[1]
        pts = np.asarray(args[2], np.float64)
        if pts.ndim != 3:
            raise ValueError(f"glMap2: points must be (uorder, vorder, components), got shape {pts.shape}")
        uorder, vorder = pts.shape[0], pts.shape[1]
        vstride, ustride, flat = pts.shape[2], pts.shape[1] * pts.shape[2], pts
    elif len(args) == 7:
        ustride, uorder, v1, v2, vstride, vorder, flat = args
        ustride, uorder, vstride, vorder = int(ustride), int(uorder), int(vstride), int(vorder)
    else:
        raise ValueError("glMap2f takes (target, u1, u2, v1, v2, points) or C's ten arguments")
    if (u1 == u2 or v1 == v2 or not 1 <= uorder <= MAX_EVAL_ORDER or not 1 <= vorder <= MAX_EVAL_ORDER
            or ustride < k or vstride < k):
        return invalid_value(c)
    data = np.asarray(flat, np.float64).reshape(-1)
    need = (uorder - 1) * ustride + (vorder - 1) * vstride + k
    if data.size < need:
        raise ValueError(f"glMap2: {data.size} control values given, the orders and strides need {need}")
    idx = (np.arange(uorder)[:, None, None] * ustride + np.arange(vorder)[None, :, None] * vstride
           + np.arange(k)[None, None, :])
    c.maps[target] = Map(data[idx], float(u1), float(u2), float(v1), float(v2))


glMap1d, glMap2d = glMap1f, glMap2f


def _get_map(c, target, query):
    if target not in COMPONENTS:
        invalid_enum(c)
        return None
    m = _map(c, target)
    two_d = target >= E.GL_MAP2_COLOR_4
    if query == E.GL_COEFF:
        return m.points.reshape(-1)
    if query == E.GL_ORDER:
        return np.array(m.points.shape[:2] if two_d else m.points.shape[:1], np.float64)
    if query == E.GL_DOMAIN:
        return np.array((m.u1, m.u2, m.v1, m.v2) if two_d else (m.u1, m.u2), np.float64)
    invalid_enum(c)
    return None


def _answer(values, out):
    """The values as an array, or written into ``out`` (C's output argument) and ``out`` returned."""
    if out is None or values is None:
        return values
    np.asarray(out).reshape(-1)[:values.size] = values
    return out


@glfunc(listable=False)
def glGetMapdv(c, target, query, v=None):
    """GL_COEFF (the control points, u-major), GL_ORDER or GL_DOMAIN of a map, float64."""
    return _answer(_get_map(c, target, query), v)


@glfunc(listable=False)
def glGetMapfv(c, target, query, v=None):
    values = _get_map(c, target, query)
    return _answer(None if values is None else values.astype(np.float32), v)


@glfunc(listable=False)
def glGetMapiv(c, target, query, v=None):
    values = _get_map(c, target, query)
    return _answer(None if values is None else np.round(values).astype(np.int32), v)


# --- evaluating ----------------------------------------------------------------------------

def _bernstein(order, t):
    """``(len(t), order)`` Bernstein basis of degree order - 1 at ``t``, and its derivative."""
    n = order - 1
    t = np.asarray(t, np.float64)[:, None]
    i = np.arange(order)[None, :]
    binom = np.array([comb(n, j) for j in range(order)], np.float64)[None, :]
    b = binom * t ** i * (1 - t) ** (n - i)
    if n == 0:
        return b, np.zeros_like(b)
    lower = np.array([comb(n - 1, j) for j in range(n)], np.float64)[None, :]
    j = np.arange(n)[None, :]
    b1 = lower * t ** j * (1 - t) ** (n - 1 - j)            # degree n - 1
    d = np.zeros_like(b)
    d[:, :n] -= n * b1
    d[:, 1:] += n * b1
    return b, d


def evaluate1(m, u):
    """Values ``(len(u), k)`` of a 1D map at parameters ``u``."""
    b, _ = _bernstein(m.points.shape[0], (np.asarray(u, np.float64) - m.u1) / (m.u2 - m.u1))
    return b @ m.points[:, 0, :]


def evaluate2(m, u, v, derivatives=False):
    """Values ``(n, k)`` of a 2D map at ``(u, v)`` pairs, and with ``derivatives`` their partial
    derivatives along the normalised u and v."""
    bu, du = _bernstein(m.points.shape[0], (np.asarray(u, np.float64) - m.u1) / (m.u2 - m.u1))
    bv, dv = _bernstein(m.points.shape[1], (np.asarray(v, np.float64) - m.v1) / (m.v2 - m.v1))
    value = np.einsum("ni,nj,ijk->nk", bu, bv, m.points)
    if not derivatives:
        return value
    return value, np.einsum("ni,nj,ijk->nk", du, bv, m.points), np.einsum("ni,nj,ijk->nk", bu, dv, m.points)


def _evaluated_vertices(c, two_d, u, v=None):
    """Per point, the (color, texcoord, normal, vertex) rows the enabled maps give (None for
    an attribute no map gives); no vertex map enabled: None. Non-finite parameters or control
    points give non-finite vertices, which clipping drops, as in Mesa."""
    with np.errstate(all="ignore"):
        return _evaluate_enabled(c, two_d, u, v)


def _evaluate_enabled(c, two_d, u, v):
    base = TWO_D if two_d else 0
    en = c.enabled

    def first_enabled(targets):
        return next((t + base for t in targets if t + base in en), None)

    def ev(target):
        m = _map(c, target)
        return evaluate2(m, u, v) if two_d else evaluate1(m, u)

    vertex_map = first_enabled(VERTEX_MAPS)
    if vertex_map is None:
        return None
    n = len(u)
    color = ev(E.GL_MAP1_COLOR_4 + base) if E.GL_MAP1_COLOR_4 + base in en else None
    tex_map = first_enabled(TEXCOORD_MAPS)
    tex = None
    if tex_map is not None:
        t = ev(tex_map)
        tex = np.tile(np.array([0.0, 0.0, 0.0, 1.0]), (n, 1))
        tex[:, :t.shape[1]] = t
    normal = ev(E.GL_MAP1_NORMAL + base) if E.GL_MAP1_NORMAL + base in en else None
    if two_d and E.GL_AUTO_NORMAL in en:
        p, pu, pv = evaluate2(_map(c, vertex_map), u, v, derivatives=True)
        if p.shape[1] == 4:
            # derivatives of the projected point (x/w, y/w, z/w), up to the factor 1/w^2
            pu = pu[:, :3] * p[:, 3:4] - p[:, :3] * pu[:, 3:4]
            pv = pv[:, :3] * p[:, 3:4] - p[:, :3] * pv[:, 3:4]
        nrm = np.cross(pu[:, :3], pv[:, :3])
        length = np.linalg.norm(nrm, axis=1, keepdims=True)
        normal = np.divide(nrm, length, out=np.zeros_like(nrm), where=length > 0)
        vertex = p
    else:
        vertex = ev(vertex_map)
    if vertex.shape[1] == 3:
        vertex = np.concatenate([vertex, np.ones((n, 1))], 1)
    return color, tex, normal, vertex


def _send(c, rows):
    """Issue the evaluated points as the attribute and vertex calls they stand for."""
    from .immediate import glColor4f, glNormal3f, glTexCoord4f, glVertex4f
    color, tex, normal, vertex = rows
    compiling, c.compiling = c.compiling, None      # expanded at execution, never recorded
    try:
        for i in range(len(vertex)):
            if color is not None:
                glColor4f(*(float(x) for x in color[i]))
            if tex is not None:
                glTexCoord4f(*(float(x) for x in tex[i]))
            if normal is not None:
                glNormal3f(*(float(x) for x in normal[i]))
            glVertex4f(*(float(x) for x in vertex[i]))
    finally:
        c.compiling = compiling


def _eval_coords(c, two_d, u, v=None):
    rows = _evaluated_vertices(c, two_d, np.atleast_1d(np.asarray(u, np.float64)),
                               None if v is None else np.atleast_1d(np.asarray(v, np.float64)))
    if rows is not None:
        _send(c, rows)


@glfunc(inside_begin=True, queues=True)
def glEvalCoord1f(c, u):
    """Evaluate the enabled 1D maps at ``u`` and send the point on (a vertex when a vertex map
    is enabled, else nothing)."""
    _eval_coords(c, False, [float(u)])


@glfunc(inside_begin=True, queues=True)
def glEvalCoord2f(c, u, v):
    """Evaluate the enabled 2D maps at ``(u, v)``; GL_AUTO_NORMAL gives the normal."""
    _eval_coords(c, True, [float(u)], [float(v)])


def glEvalCoord1fv(u):
    glEvalCoord1f(np.asarray(u).reshape(-1)[0])


def glEvalCoord2fv(uv):
    uv = np.asarray(uv).reshape(-1)
    glEvalCoord2f(uv[0], uv[1])


glEvalCoord1d, glEvalCoord2d, glEvalCoord1dv, glEvalCoord2dv = glEvalCoord1f, glEvalCoord2f, glEvalCoord1fv, glEvalCoord2fv


@glfunc()
def glMapGrid1f(c, un, u1, u2):
    """An ``un``-interval grid from ``u1`` to ``u2`` for glEvalMesh1 / glEvalPoint1."""
    if un <= 0:
        return invalid_value(c)
    c.map_grid1 = (int(un), float(u1), float(u2))


@glfunc()
def glMapGrid2f(c, un, u1, u2, vn, v1, v2):
    if un <= 0 or vn <= 0:
        return invalid_value(c)
    c.map_grid2 = (int(un), float(u1), float(u2), int(vn), float(v1), float(v2))


glMapGrid1d, glMapGrid2d = glMapGrid1f, glMapGrid2f


def _grid_steps(n, start, end, i1, count):
    """Grid parameters as Mesa steps them, in float32: ``start + i1 * d``, then ``+= d``."""
    f = np.float32
    d = f(f(f(end) - f(start)) / f(n))
    out = np.empty(count, np.float64)
    x = f(f(start) + f(i1) * d)
    for k in range(count):
        out[k] = x
        x = f(x + d)
    return out


def _begin_end(c, mode, rows):
    from .immediate import glBegin, glEnd
    compiling, c.compiling = c.compiling, None
    try:
        glBegin(mode)
        _send(c, rows)
        glEnd()
    finally:
        c.compiling = compiling


@glfunc()
def glEvalMesh1(c, mode, i1, i2):
    """Points (GL_POINT) or a line strip (GL_LINE) at grid points i1..i2 of glMapGrid1."""
    prim = {E.GL_POINT: E.GL_POINTS, E.GL_LINE: E.GL_LINE_STRIP}.get(mode)
    if prim is None:
        return invalid_enum(c)
    i1, i2 = int(i1), int(i2)
    n, u1, u2 = c.map_grid1
    u = _grid_steps(n, u1, u2, i1, max(i2 - i1 + 1, 0))
    rows = _evaluated_vertices(c, False, u) if len(u) else None
    if rows is not None:
        _begin_end(c, prim, rows)


@glfunc()
def glEvalMesh2(c, mode, i1, i2, j1, j2):
    """Grid points (i1..i2) x (j1..j2) of glMapGrid2 as points (GL_POINT), lines along u then
    along v (GL_LINE), or a triangle strip per row (GL_FILL), as Mesa's vbo module draws them."""
    if mode not in (E.GL_POINT, E.GL_LINE, E.GL_FILL):
        return invalid_enum(c)
    i1, i2, j1, j2 = int(i1), int(i2), int(j1), int(j2)
    nu, u1, u2, nv, v1, v2 = c.map_grid2
    u = _grid_steps(nu, u1, u2, i1, max(i2 - i1 + 1, 0))
    v = _grid_steps(nv, v1, v2, j1, max(j2 - j1 + 1, 0))
    if not len(u) or not len(v):
        return
    if mode == E.GL_POINT:
        uu, vv = np.meshgrid(u, v)
        rows = _evaluated_vertices(c, True, uu.reshape(-1), vv.reshape(-1))
        if rows is not None:
            _begin_end(c, E.GL_POINTS, rows)
    elif mode == E.GL_LINE:
        for vj in v:
            rows = _evaluated_vertices(c, True, u, np.full(len(u), vj))
            if rows is not None:
                _begin_end(c, E.GL_LINE_STRIP, rows)
        for ui in u:
            rows = _evaluated_vertices(c, True, np.full(len(v), ui), v)
            if rows is not None:
                _begin_end(c, E.GL_LINE_STRIP, rows)
    else:
        f = np.float32
        dv = f(f(f(v2) - f(v1)) / f(nv))
        for vj in v[:-1] if len(v) > 1 else []:
            vnext = float(f(f(vj) + dv))
            uu = np.repeat(u, 2)
            vv = np.tile([vj, vnext], len(u))
            rows = _evaluated_vertices(c, True, uu, vv)
            if rows is not None:
                _begin_end(c, E.GL_TRIANGLE_STRIP, rows)


@glfunc(inside_begin=True, queues=True)
def glEvalPoint1(c, i):
    """glEvalCoord1 at grid point ``i``: ``u1 + i * (u2 - u1) / n``."""
    n, u1, u2 = c.map_grid1
    f = np.float32
    _eval_coords(c, False, [float(f(f(u1) + f(i) * f(f(f(u2) - f(u1)) / f(n))))])


@glfunc(inside_begin=True, queues=True)
def glEvalPoint2(c, i, j):
    nu, u1, u2, nv, v1, v2 = c.map_grid2
    f = np.float32
    u = f(f(u1) + f(i) * f(f(f(u2) - f(u1)) / f(nu)))
    v = f(f(v1) + f(j) * f(f(f(v2) - f(v1)) / f(nv)))
    _eval_coords(c, True, [float(u)], [float(v)])


def evaluator_state_values(c, pname):
    n1, a1, b1 = c.map_grid1
    nu, u1, u2, nv, v1, v2 = c.map_grid2
    table = {E.GL_MAP1_GRID_DOMAIN: (a1, b1), E.GL_MAP1_GRID_SEGMENTS: (n1,),
             E.GL_MAP2_GRID_DOMAIN: (u1, u2, v1, v2), E.GL_MAP2_GRID_SEGMENTS: (nu, nv),
             E.GL_MAX_EVAL_ORDER: (MAX_EVAL_ORDER,)}
    return table.get(pname)


EXTRA_STATE.append(evaluator_state_values)

__all__ = ["glMap1f", "glMap1d", "glMap2f", "glMap2d", "glGetMapdv", "glGetMapfv", "glGetMapiv",
           "glEvalCoord1f", "glEvalCoord1d", "glEvalCoord1fv", "glEvalCoord1dv", "glEvalCoord2f", "glEvalCoord2d",
           "glEvalCoord2fv", "glEvalCoord2dv", "glMapGrid1f", "glMapGrid1d", "glMapGrid2f", "glMapGrid2d",
           "glEvalMesh1", "glEvalMesh2", "glEvalPoint1", "glEvalPoint2"]
