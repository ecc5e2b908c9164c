"""GLU's polygon tessellator (GLU 1.3 section 5) with PyOpenGL's call conventions.

A program describes a polygon as contours of vertices; the tessellator calls back with
the triangles (or, with GLU_TESS_BOUNDARY_ONLY, the outline loops) of the region its
winding rule keeps, and asks the combine callback for a vertex wherever edges cross.
The calls follow Mesa's libGLU:

- a single contour of fewer than 100 vertices whose fan from the first vertex turns one
  way (a convex polygon, say) comes back as one GL_TRIANGLE_FAN (GL_TRIANGLES for three
  vertices) in the order given, reversed when it winds against the normal, as libGLU's
  fast path does, provided no edge-flag callback is set;
- anything else is cut at crossings, its faces kept by the winding rule and sent as one
  GL_TRIANGLES primitive (with edge flags when the edge-flag callback is set: True
  before a vertex whose edge to the next vertex is on the boundary);
- the plane is the one of the given normal (gluTessNormal), else one computed as libGLU
  does, turned so that the contours enclose a positive area;
- misuse (a vertex outside a contour, a missing end) reaches the error callback with
  libGLU's GLU_TESS_MISSING_* codes and is repaired as libGLU repairs it.

Callbacks take PyOpenGL's Python signatures: ``begin(type)``, ``vertex(data)``,
``end()``, ``edgeFlag(flag)``, ``error(errno)``, ``combine(coords, vertex_data,
weights) -> data``; the ``_DATA`` forms get the polygon data last.
"""
import numpy as np

from . import gl
from . import _glu_enums as GE
from . import glu_tess_core as core
from .glu_struct import GLUStruct

MAX_COORD = 1.0e150
MAX_CACHE = 100                    # libGLU's TESS_MAX_CACHE

_RULES = {GE.GLU_TESS_WINDING_ODD: core.ODD, GE.GLU_TESS_WINDING_NONZERO: core.NONZERO,
          GE.GLU_TESS_WINDING_POSITIVE: core.POSITIVE, GE.GLU_TESS_WINDING_NEGATIVE: core.NEGATIVE,
          GE.GLU_TESS_WINDING_ABS_GEQ_TWO: core.ABS_GEQ_TWO}
_CALLBACKS = {GE.GLU_TESS_BEGIN, GE.GLU_TESS_BEGIN_DATA, GE.GLU_TESS_EDGE_FLAG, GE.GLU_TESS_EDGE_FLAG_DATA,
              GE.GLU_TESS_VERTEX, GE.GLU_TESS_VERTEX_DATA, GE.GLU_TESS_END, GE.GLU_TESS_END_DATA,
              GE.GLU_TESS_COMBINE, GE.GLU_TESS_COMBINE_DATA, GE.GLU_TESS_ERROR, GE.GLU_TESS_ERROR_DATA}
DORMANT, IN_POLYGON, IN_CONTOUR = range(3)


class GLUtesselator(GLUStruct):
    """One tessellator's properties, callbacks and the polygon being described."""

    def __init__(self):
        self.winding_rule = GE.GLU_TESS_WINDING_ODD
        self.boundary_only = False
        self.tolerance = 0.0
        self.normal = (0.0, 0.0, 0.0)
        self.callbacks = {}
        self.state = DORMANT
        self.polygon_data = None
        self.contours = []

    # --- callbacks, the _DATA form first as in libGLU ------------------------------------
    def _call(self, plain, with_data, *args):
        f = self.callbacks.get(with_data)
        if f is not None:
            return f(*args, self.polygon_data)
        f = self.callbacks.get(plain)
        if f is not None:
            return f(*args)
        return None

    def error(self, code):
        self._call(GE.GLU_TESS_ERROR, GE.GLU_TESS_ERROR_DATA, code)

    def begin(self, mode):
        self._call(GE.GLU_TESS_BEGIN, GE.GLU_TESS_BEGIN_DATA, mode)

    def vertex(self, data):
        self._call(GE.GLU_TESS_VERTEX, GE.GLU_TESS_VERTEX_DATA, data)

    def end(self):
        self._call(GE.GLU_TESS_END, GE.GLU_TESS_END_DATA)

    def edge_flag(self, flag):
        self._call(GE.GLU_TESS_EDGE_FLAG, GE.GLU_TESS_EDGE_FLAG_DATA, bool(flag))

    def has_combine(self):
        return GE.GLU_TESS_COMBINE in self.callbacks or GE.GLU_TESS_COMBINE_DATA in self.callbacks

    def combine(self, coords, data, weights):
        return self._call(GE.GLU_TESS_COMBINE, GE.GLU_TESS_COMBINE_DATA, np.array(coords, np.float64),
                          list(data), np.array(weights, np.float32))

    # --- libGLU's state machine (tess.c GotoState) --------------------------------------
    def goto(self, new):
        while self.state != new:
            if self.state < new:
                if self.state == DORMANT:
                    self.error(GE.GLU_TESS_MISSING_BEGIN_POLYGON)
                    self.begin_polygon(None)
                else:
                    self.error(GE.GLU_TESS_MISSING_BEGIN_CONTOUR)
                    self.begin_contour()
            else:
                if self.state == IN_CONTOUR:
                    self.error(GE.GLU_TESS_MISSING_END_CONTOUR)
                    self.end_contour()
                else:
                    self.error(GE.GLU_TESS_MISSING_END_POLYGON)
                    self.make_dormant()

    def make_dormant(self):
        self.contours = []
        self.state = DORMANT

    def begin_polygon(self, data):
        self.goto(DORMANT)
        self.state = IN_POLYGON
        self.polygon_data = data
        self.contours = []

    def begin_contour(self):
        self.goto(IN_POLYGON)
        self.state = IN_CONTOUR
        self.contours.append([])

    def add_vertex(self, coords, data):
        self.goto(IN_CONTOUR)
        clamped = np.clip(coords, -MAX_COORD, MAX_COORD)
        if not np.array_equal(clamped, coords):
            self.error(GE.GLU_TESS_COORD_TOO_LARGE)
        self.contours[-1].append((tuple(float(v) for v in clamped), data))

    def end_contour(self):
        self.goto(IN_CONTOUR)
        self.state = IN_POLYGON

    def end_polygon(self):
        self.goto(IN_POLYGON)
        self.state = DORMANT
        contours = [c for c in self.contours if c]
        self.contours = []
        if len(contours) == 1 and len(contours[0]) < MAX_CACHE and not self._flagging():
            if self._render_fan(contours[0]):
                return
        self._render_mesh(contours)

    def _flagging(self):
        return GE.GLU_TESS_EDGE_FLAG in self.callbacks or GE.GLU_TESS_EDGE_FLAG_DATA in self.callbacks

    # --- the single-contour fast path (render.c __gl_renderCache) ------------------------
    def _render_fan(self, contour):
        if len(contour) < 3:
            return True
        xyz = np.array([c for c, _ in contour], np.float64)
        norm = np.array(self.normal, np.float64)
        if not norm.any():
            norm = _fan_normal(xyz, None)
        sign = _fan_normal(xyz, norm)
        if sign is None:
            return False
        if sign == 0:
            return True
        rule = self.winding_rule
        if (rule == GE.GLU_TESS_WINDING_POSITIVE and sign < 0) or (rule == GE.GLU_TESS_WINDING_NEGATIVE and sign > 0) \
                or rule == GE.GLU_TESS_WINDING_ABS_GEQ_TWO:
            return True
        self.begin(gl.GL_LINE_LOOP if self.boundary_only else gl.GL_TRIANGLE_FAN if len(contour) > 3 else gl.GL_TRIANGLES)
        self.vertex(contour[0][1])
        rest = contour[1:] if sign > 0 else contour[:0:-1]
        for _, data in rest:
            self.vertex(data)
        self.end()
        return True

    # --- the general path -------------------------------------------------------------
    def _render_mesh(self, contours):
        if not contours:
            return
        xyz = [np.array([c for c, _ in contour], np.float64) for contour in contours]
        s_axis, t_axis, t_sign = _projection(np.concatenate(xyz), self.normal)
        flat = [np.stack([v[:, s_axis], t_sign * v[:, t_axis]], 1) for v in xyz]
        if not np.any(self.normal) and sum(_signed_area(f) for f in flat) < 0:
            flat = [f * (1.0, -1.0) for f in flat]          # libGLU's CheckOrientation
        arr, triangles, boundary, inside = core.tessellate(flat, _RULES[self.winding_rule])
        # the data and 3-D position of every arrangement point
        data, coords = {}, {}
        for contour, ids in zip(contours, arr.vertex_of):
            for (c, d), i in zip(contour, ids):
                if i not in data:
                    data[i], coords[i] = d, c
                elif self.has_combine():
                    # coincident vertices merge through the combine callback, which may
                    # decline (None keeps the first vertex's data), as in libGLU
                    out = self.combine(c, [data[i], d, None, None], [0.5, 0.5, 0.0, 0.0])
                    if out is not None:
                        data[i] = out
        for idx, (a, b), (c_, d), weights in arr.crossings:
            ends = (a, b, c_, d)
            coords[idx] = tuple(sum(w * np.array(coords[e]) for w, e in zip(weights, ends)))
            out = self.combine(coords[idx], [data[e] for e in ends], weights) if self.has_combine() else None
            if out is None:
                self.error(GE.GLU_TESS_NEED_COMBINE_CALLBACK)
                return
            data[idx] = out
        if self.boundary_only:
            for loop in boundary:
                self.begin(gl.GL_LINE_LOOP)
                for v in loop:
                    self.vertex(data[v])
                self.end()
            return
        if not triangles:
            return
        flagging = self._flagging()
        self.begin(gl.GL_TRIANGLES)
        state = None
        for tri in triangles:
            for k in range(3):
                a, b = tri[k], tri[(k + 1) % 3]
                if flagging:
                    on_boundary = inside(a, b) and not inside(b, a)
                    if on_boundary != state:
                        state = on_boundary
                        self.edge_flag(state)
                self.vertex(data[a])
        self.end()


def _signed_area(p):
    return 0.5 * float(np.sum(p[:, 0] * np.roll(p[:, 1], -1) - np.roll(p[:, 0], -1) * p[:, 1]))


def _fan_normal(xyz, norm):
    """libGLU's render.c ComputeNormal: with ``norm`` None, the sum of the fan's triangle
    normals turned to agree; else the fan's orientation against ``norm``: 1, -1, 0 (all
    degenerate) or None (the fan turns both ways)."""
    d = xyz[1:] - xyz[0]
    with np.errstate(over="ignore", invalid="ignore"):     # coordinates up to 1e150
        n = np.cross(d[:-1], d[1:])
    if norm is None:
        total = np.zeros(3)
        with np.errstate(over="ignore", invalid="ignore"):
            for row in n:
                total = total + row if row @ total >= 0 else total - row
        return total
    sign = 0
    for row in n:
        with np.errstate(over="ignore", invalid="ignore"):
            dot = row @ norm
        if dot > 0:
            if sign < 0:
                return None
            sign = 1
        elif dot < 0:
            if sign > 0:
                return None
            sign = -1
    return sign


def _projection(xyz, normal):
    """The (s, t) plane libGLU sweeps in: s = coordinate (i+1)%3, t = +-coordinate (i+2)%3,
    i the normal's longest axis (normal.c __gl_projectPolygon)."""
    norm = np.array(normal, np.float64)
    if not norm.any():
        norm = _polygon_normal(xyz)
    # LongAxis keeps the first of equal components
    i = 0
    if abs(norm[1]) > abs(norm[0]):
        i = 1
    if abs(norm[2]) > abs(norm[i]):
        i = 2
    return (i + 1) % 3, (i + 2) % 3, (1.0 if norm[i] > 0 else -1.0)


def _polygon_normal(xyz):
    """libGLU's normal.c ComputeNormal."""
    lo, hi = xyz.min(0), xyz.max(0)
    i = 0
    if hi[1] - lo[1] > hi[0] - lo[0]:
        i = 1
    if hi[2] - lo[2] > hi[i] - lo[i]:
        i = 2
    if lo[i] >= hi[i]:
        return np.array([0.0, 0.0, 1.0])
    v1, v2 = xyz[np.argmin(xyz[:, i])], xyz[np.argmax(xyz[:, i])]
    n = np.cross(v1 - v2, xyz - v2)
    len2 = np.einsum("ij,ij->i", n, n)
    k = int(np.argmax(len2))
    if len2[k] <= 0:
        d = np.abs(v1 - v2)
        out = np.zeros(3)
        j = 0
        if d[1] < d[0]:
            j = 1
        if d[2] < d[j]:
            j = 2
        out[j] = 1.0
        return out
    return n[k]


# --- the GLU calls ------------------------------------------------------------------

def _tess(tess):
    if not isinstance(tess, GLUtesselator):
        raise TypeError(f"expected a tessellator from gluNewTess, got {type(tess).__name__}")
    return tess


def gluNewTess():
    """A new tessellator: winding rule GLU_TESS_WINDING_ODD, no callbacks, normal (0, 0, 0)."""
    return GLUtesselator()


def gluDeleteTess(tess):
    _tess(tess).goto(DORMANT)


def gluTessBeginPolygon(tess, data=None):
    """Start a polygon; ``data`` is passed to the ``_DATA`` callbacks."""
    _tess(tess).begin_polygon(data)


def gluTessBeginContour(tess):
    _tess(tess).begin_contour()


def gluTessVertex(tess, location, data=None):
    """Add a vertex at ``location`` (3 numbers) to the current contour; ``data`` is what
    the vertex callback gets back for it."""
    loc = np.asarray(location, np.float64).reshape(-1)
    if loc.size != 3:
        raise ValueError(f"Require 3 doubles for array location, got: {location}")
    _tess(tess).add_vertex(loc, data)


def gluTessEndContour(tess):
    _tess(tess).end_contour()


def gluTessEndPolygon(tess):
    """Tessellate the polygon described since gluTessBeginPolygon: the callbacks run now."""
    _tess(tess).end_polygon()


def gluTessCallback(tess, which, function):
    """Set (``None``: clear) one callback; returns ``function``. An unknown ``which`` is
    refused with ValueError, as PyOpenGL refuses it before libGLU sees it."""
    tess = _tess(tess)
    if which not in _CALLBACKS:
        raise ValueError(f"Don't have a registered callback type for {which!r}")
    if function is not None and not callable(function):
        raise TypeError(f"Require a callable callback, got: {function}")
    if function is None:
        tess.callbacks.pop(which, None)
    else:
        tess.callbacks[which] = function
    return function


def gluTessProperty(tess, which, data):
    """Set GLU_TESS_WINDING_RULE, GLU_TESS_BOUNDARY_ONLY or GLU_TESS_TOLERANCE (0..1).

    Bad values reach the error callback as libGLU sends them: GLU_INVALID_VALUE for a
    tolerance outside [0, 1] or a winding rule that is not a whole number, and a
    whole-number winding rule libGLU does not know falls through, as in its tess.c, to
    set GLU_TESS_BOUNDARY_ONLY; an unknown property is GLU_INVALID_ENUM.
    """
    tess = _tess(tess)
    try:
        value = float(data)
    except (TypeError, ValueError):
        return tess.error(GE.GLU_INVALID_VALUE)
    if which == GE.GLU_TESS_TOLERANCE:
        if not 0.0 <= value <= 1.0:
            return tess.error(GE.GLU_INVALID_VALUE)
        tess.tolerance = value
        return None
    if which == GE.GLU_TESS_WINDING_RULE:
        if value != int(value) if np.isfinite(value) else True:
            return tess.error(GE.GLU_INVALID_VALUE)
        if int(value) in _RULES:
            tess.winding_rule = int(value)
            return None
        which = GE.GLU_TESS_BOUNDARY_ONLY
    if which == GE.GLU_TESS_BOUNDARY_ONLY:
        tess.boundary_only = value != 0
        return None
    return tess.error(GE.GLU_INVALID_ENUM)


def gluGetTessProperty(tess, which, data=None):
    """The value of a tessellator property, as a float (0.0 and GLU_INVALID_ENUM to the
    error callback for an unknown one)."""
    tess = _tess(tess)
    if which == GE.GLU_TESS_TOLERANCE:
        return float(tess.tolerance)
    if which == GE.GLU_TESS_WINDING_RULE:
        return float(tess.winding_rule)
    if which == GE.GLU_TESS_BOUNDARY_ONLY:
        return float(tess.boundary_only)
    tess.error(GE.GLU_INVALID_ENUM)
    return 0.0


def gluTessNormal(tess, valueX, valueY, valueZ):
    """The polygon's normal; (0, 0, 0), the default, has the tessellator compute one."""
    _tess(tess).normal = (float(valueX), float(valueY), float(valueZ))


def gluBeginPolygon(tess):
    """GLU 1.1's form: gluTessBeginPolygon(tess, None) then gluTessBeginContour."""
    tess = _tess(tess)
    tess.begin_polygon(None)
    tess.begin_contour()


def gluNextContour(tess, type):
    """GLU 1.1's form: end this contour and start another (``type`` is ignored, as in libGLU)."""
    tess = _tess(tess)
    tess.end_contour()
    tess.begin_contour()


def gluEndPolygon(tess):
    tess = _tess(tess)
    tess.end_contour()
    tess.end_polygon()
