"""GLU's NURBS curves and surfaces (GLU 1.3 chapter 7) with PyOpenGL's call conventions.

softgl has no GL evaluators yet, so the B-splines are evaluated here in NumPy
(:mod:`softgl.glu_bspline`) and drawn through the GL facade the way Mesa's libGLU
(SGI's libnurbs) lays them out, per Bezier patch (knot span). The step rules were
measured against libGLU 9's GLU_NURBS_TESSELLATOR output and reproduce its vertices:

- GLU_DOMAIN_DISTANCE, untrimmed: ``floor(GLU_U_STEP * span)`` by
  ``floor(GLU_V_STEP * span)`` steps (at least 1), drawn as glEvalMesh2 draws libGLU's
  grid: one triangle strip per row, from the high-t edge down;
- GLU_PATH_LENGTH (the default, tolerance 50 pixels) and GLU_PARAMETRIC_ERROR (0.5
  pixels), untrimmed: libGLU's Subdivider::samplingSplit (:func:`_sampling_split`). The
  patch's Bezier net in window pixels (the sampling matrices: the GL ones while
  GLU_AUTO_LOAD_MATRIX is on, else gluLoadSamplingMatrices') bounds its derivatives
  and gives its step sizes and its sides' steps (:func:`_patch_stepsizes`, libGLU's
  Patch::getstepsize); the sides are sampled, and the patch is halved while its s step
  is below ``range / GLU_U_STEP``; each piece is sliced as libGLU's Slicer::slice_new
  slices a rectangle (:func:`_slice_rectangle`): a grid of ``floor(range / step) + 2``
  by ``+ 1`` cells and the bands between it and the sampled sides fanned as libGLU
  fans them (:func:`_monotone`), or fans from the corners where the grid has no inner
  lines;
- trimmed patches: the same steps and splits (:func:`_trimmed_split`); NURBS trimming
  curves sampled at libGLU's rate (Quilt::findRates, Subdivider::decompose); in each
  piece the trimmed region is split along s at its reflex t-extrema into t-monotone
  regions (monosplitInS), the cut lines sampled at the t step and the patch's sides
  (where no trim edge runs along them) at its side steps, and each region gets
  the slicer's grid over its box (:func:`_slice_loop`). The vertices are libGLU's; the
  band between the grid and the trim loops is cut as sampleMonoPoly cuts it, into a top
  and a bottom cap fanned along s toward their apex (the corner nearer the cap's far
  side), each vertex that changes side fanned to those since the last change, and a
  left and a right strip triangulated along t (:func:`_band_pieces`; other bands
  by a plane sweep, :func:`_monotone_triangles`), without sampleMonoPoly's finer
  corner and grid-step rules, so part of its triangles differ;
- GLU_OBJECT_PATH_LENGTH / GLU_OBJECT_PARAMETRIC_ERROR: the same for surfaces with
  libGLU's identity sampling matrix (object units, no viewport scale); curves get
  GLU_U_STEP steps a Bezier span, as libGLU's Curve::getstepsize has no object-space
  branch;
- curves: libGLU's curve samplingSplit (:func:`_curve_pieces`): a span halved while its
  step is below ``range / GLU_U_STEP``, each piece ``1 + floor(range / step)`` steps.

Trimming loops (gluBeginTrim ... gluPwlCurve / gluNurbsCurve(GLU_MAP1_TRIM_2/3) ...
gluEndTrim) keep the parameter region on their left. GLU_DISPLAY_MODE GLU_OUTLINE_POLYGON draws
the grid (or the triangles) as lines, GLU_OUTLINE_PATCH the domain's edge or the trim
loops. GLU_CULLING skips patches whose control points all lie outside one clip plane.
With GLU_NURBS_MODE = GLU_NURBS_TESSELLATOR the primitives go to the GLU_NURBS_BEGIN /
VERTEX / NORMAL / COLOR / TEXTURE_COORD / END callbacks (normals always) instead of GL:
an untrimmed patch libGLU does not split as libGLU groups it (domain-distance quad
strips; the slicer's band fans and grid quad strips), split pieces and trimmed patches
with their rectangle fans and bands as GL_TRIANGLES.

Normals in GLU_NURBS_RENDERER mode come from a GL_MAP2_NORMAL map, else, as with GL
evaluators, only when GL_AUTO_NORMAL is enabled: ``normalize(dP/ds x dP/dt)``.

Misuse calls the GLU_NURBS_ERROR callback with libGLU's codes (GLU_NURBS_ERRORn,
GLU_INVALID_ENUM / GLU_INVALID_VALUE for properties) and draws nothing for the bad call
(see :func:`softgl.glu_strings.gluErrorString`).
"""
import math

import numpy as np

from . import gl
from . import _glu_enums as GE
from . import glu_bspline as bs
from . import glu_tess_core as tess_core
from .glu_strings import NURBS_ERROR_BASE
from .glu_struct import GLUStruct

MAX_ORDER = 8
MAX_SUBDIVISIONS = 6        # libGLU's Renderhints: how often a sampling split may halve

_CURVE_MAPS = {gl.GL_MAP1_VERTEX_3: 3, gl.GL_MAP1_VERTEX_4: 4, gl.GL_MAP1_NORMAL: 3, gl.GL_MAP1_COLOR_4: 4,
               gl.GL_MAP1_INDEX: 1, gl.GL_MAP1_TEXTURE_COORD_1: 1, gl.GL_MAP1_TEXTURE_COORD_2: 2,
               gl.GL_MAP1_TEXTURE_COORD_3: 3, gl.GL_MAP1_TEXTURE_COORD_4: 4}
_SURFACE_MAPS = {gl.GL_MAP2_VERTEX_3: 3, gl.GL_MAP2_VERTEX_4: 4, gl.GL_MAP2_NORMAL: 3, gl.GL_MAP2_COLOR_4: 4,
                 gl.GL_MAP2_INDEX: 1, gl.GL_MAP2_TEXTURE_COORD_1: 1, gl.GL_MAP2_TEXTURE_COORD_2: 2,
                 gl.GL_MAP2_TEXTURE_COORD_3: 3, gl.GL_MAP2_TEXTURE_COORD_4: 4}
_TRIM_MAPS = {GE.GLU_MAP1_TRIM_2: 2, GE.GLU_MAP1_TRIM_3: 3}
_GEOMETRY = {gl.GL_MAP1_VERTEX_3, gl.GL_MAP1_VERTEX_4, gl.GL_MAP2_VERTEX_3, gl.GL_MAP2_VERTEX_4}
_TEXCOORD = {gl.GL_MAP1_TEXTURE_COORD_1, gl.GL_MAP1_TEXTURE_COORD_2, gl.GL_MAP1_TEXTURE_COORD_3,
             gl.GL_MAP1_TEXTURE_COORD_4, gl.GL_MAP2_TEXTURE_COORD_1, gl.GL_MAP2_TEXTURE_COORD_2,
             gl.GL_MAP2_TEXTURE_COORD_3, gl.GL_MAP2_TEXTURE_COORD_4}

# property -> (default, check of a new value)
_METHODS = (GE.GLU_PATH_LENGTH, GE.GLU_PARAMETRIC_ERROR, GE.GLU_DOMAIN_DISTANCE,
            GE.GLU_OBJECT_PATH_LENGTH, GE.GLU_OBJECT_PARAMETRIC_ERROR)
_PROPERTIES = {
    GE.GLU_SAMPLING_TOLERANCE: (50.0, lambda v: v > 0),
    GE.GLU_PARAMETRIC_TOLERANCE: (0.5, lambda v: v > 0),
    GE.GLU_DISPLAY_MODE: (GE.GLU_FILL, lambda v: v in (GE.GLU_FILL, GE.GLU_OUTLINE_POLYGON, GE.GLU_OUTLINE_PATCH)),
    GE.GLU_CULLING: (0.0, lambda v: True),
    GE.GLU_AUTO_LOAD_MATRIX: (1.0, lambda v: True),
    GE.GLU_SAMPLING_METHOD: (GE.GLU_PATH_LENGTH, lambda v: v in _METHODS),
    GE.GLU_U_STEP: (100.0, lambda v: v > 0),
    GE.GLU_V_STEP: (100.0, lambda v: v > 0),
    GE.GLU_NURBS_MODE: (GE.GLU_NURBS_RENDERER, lambda v: v in (GE.GLU_NURBS_RENDERER, GE.GLU_NURBS_TESSELLATOR)),
}
_CALLBACKS = {GE.GLU_NURBS_BEGIN, GE.GLU_NURBS_BEGIN_DATA, GE.GLU_NURBS_VERTEX, GE.GLU_NURBS_VERTEX_DATA,
              GE.GLU_NURBS_NORMAL, GE.GLU_NURBS_NORMAL_DATA, GE.GLU_NURBS_COLOR, GE.GLU_NURBS_COLOR_DATA,
              GE.GLU_NURBS_TEXTURE_COORD, GE.GLU_NURBS_TEXTURE_COORD_DATA, GE.GLU_NURBS_END,
              GE.GLU_NURBS_END_DATA, GE.GLU_NURBS_ERROR}

# libGLU's error numbers (GLU_NURBS_ERRORn)
E_ORDER, E_FEW_KNOTS, E_EMPTY_RANGE, E_DECREASING, E_MULTIPLICITY = 1, 2, 3, 4, 5
E_BGNCURVE_TWICE, E_ENDCURVE, E_GEOMETRY, E_DOMAIN = 6, 7, 8, 10
E_ENDSURFACE_IN_TRIM, E_ENDSURFACE, E_TRIM_TYPE, E_BGNTRIM_OUTSIDE = 12, 13, 14, 15
E_BGNTRIM_TWICE, E_ENDTRIM, E_PWL_OUTSIDE, E_BGNSURFACE_TWICE = 16, 17, 19, 27
E_PROPERTY = 26
E_NOTHING_DRAWN, E_TRIM_MISSING, E_TYPE = 9, 18, 35


class GLUnurbs(GLUStruct):
    """One NURBS renderer: its properties, callbacks and the object being described."""

    def __init__(self):
        self.props = {p: d for p, (d, _) in _PROPERTIES.items()}
        self.callbacks = {}
        self.user_data = None
        self.sampling = None            # (model, proj, viewport) from gluLoadSamplingMatrices
        self.identity_sampling = False  # libGLU's setSamplingMatrixIdentity: object units
        self.state = None               # None, "curve", "surface", "trim"
        self.maps = []                  # (type, knots, order, points) of the curve or surface
        self.trims = []                 # loops, each a list of (m, 2) polylines
        self.trim = None
        self.rejected = False           # a map of the current object was refused
        self.trim_parent = None         # the state gluEndTrim returns to

    def error(self, n):
        f = self.callbacks.get(GE.GLU_NURBS_ERROR)
        if f is not None:
            f(NURBS_ERROR_BASE + n)

    def _call(self, plain, with_data, *args):
        f = self.callbacks.get(with_data)
        if f is not None:
            return f(*args, self.user_data)
        f = self.callbacks.get(plain)
        if f is not None:
            return f(*args)
        return None

    # --- the current matrices for sampling and culling ---------------------------------
    def clip_from_object(self):
        if self.props[GE.GLU_AUTO_LOAD_MATRIX] or self.sampling is None:
            c = gl.context.current()
            return c.projection @ c.modelview, tuple(c.viewport)
        model, proj, view = self.sampling
        return proj @ model, view


def _nurbs(nurb):
    if not isinstance(nurb, GLUnurbs):
        raise TypeError(f"expected a NURBS renderer from gluNewNurbsRenderer, got {type(nurb).__name__}")
    return nurb


def _check_knots(nurb, knots, order, count):
    """libGLU's knot-vector checks; the error number or 0."""
    if not 1 <= order <= MAX_ORDER:
        return E_ORDER
    if len(knots) < 2 * order:
        return E_FEW_KNOTS
    if np.any(np.diff(knots) < 0):
        return E_DECREASING
    if knots[count] <= knots[order - 1]:
        return E_EMPTY_RANGE
    _, runs = np.unique(knots, return_counts=True)
    if runs.max() > order:
        return E_MULTIPLICITY
    return 0


def _floats(values, name):
    try:
        a = np.asarray(values, np.float64)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be numbers, got {values!r}") from None
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must be finite")
    return a


# --- sampling ---------------------------------------------------------------------------

def _window_net(net, clip_from_object, viewport):
    """A Bezier net's control points in window pixels (x, y) and NDC depth, as libGLU's
    sampling matrix (``vmat`` scaled by half the viewport) maps them."""
    h = net if net.shape[-1] == 4 else np.concatenate([net, np.ones(net.shape[:-1] + (1,))], -1)
    clip = h @ clip_from_object.T
    w = np.where(np.abs(clip[..., 3:]) < 1e-300, 1e-300, clip[..., 3:])
    p = clip[..., :3] / w
    return p * (0.5 * viewport[2], 0.5 * viewport[3], 1.0)


def _object_net(net):
    return net[..., :3] / net[..., 3:] if net.shape[-1] == 4 else net


def _velocity(net, axis, partial, span):
    """libGLU's Mapdesc::calcPartialVelocity: the bound on the ``partial``-th derivative
    along ``axis`` from the net's forward differences."""
    d = net
    for _ in range(partial):
        d = np.diff(d, axis=axis)
    if d.shape[axis] == 0:
        return 0.0
    order = net.shape[axis]
    fac = 1.0
    for t in range(order - 1, order - 1 - partial, -1):
        fac *= t / span
    return fac * float(np.sqrt((d * d).sum(-1)).max())


def _partial(net, ps, pt):
    """libGLU's two-variable calcPartialVelocity: the bound on the (ps, pt) partial
    derivative of a Bezier patch (ranges 1) from its net's forward differences."""
    d = net
    for _ in range(ps):
        d = np.diff(d, axis=0)
    for _ in range(pt):
        d = np.diff(d, axis=1)
    if d.shape[0] == 0 or d.shape[1] == 0:
        return 0.0
    fac = 1.0
    for order, p in ((net.shape[0], ps), (net.shape[1], pt)):
        for t in range(order - 1, order - 1 - p, -1):
            fac *= t
    return fac * float(np.sqrt((d * d).sum(-1)).max())


def _sampling_net(nurb, net):
    """The net as libGLU's sampling matrix maps it: the identity (object units) after an
    object-space GLU_SAMPLING_METHOD turned GLU_AUTO_LOAD_MATRIX off, else window pixels
    (whatever the method: libGLU's method picks only the formula)."""
    if nurb.identity_sampling and not nurb.props[GE.GLU_AUTO_LOAD_MATRIX]:
        return _object_net(net)
    m, view = nurb.clip_from_object()
    return _window_net(net, m, view)


def _patch_steps(nurb, net, s_span, t_span):
    """Step sizes ``(ds, dt)`` in parameter units for one Bezier patch (libGLU's
    Patch::getstepsize, as measured against libGLU 9): ``1 / GLU_U_STEP`` for
    GLU_DOMAIN_DISTANCE; ``tol / (2 |P_s|)`` for the path-length methods; the
    cross-term form ``sqrt(4 tol sqrt(P_ss) / (P_ss sqrt(P_ss) + P_st sqrt(P_tt)))`` for
    the parametric-error ones. A step is never below ``span / GLU_U_STEP``."""
    method = nurb.props[GE.GLU_SAMPLING_METHOD]
    u_rate, v_rate = nurb.props[GE.GLU_U_STEP], nurb.props[GE.GLU_V_STEP]
    if method == GE.GLU_DOMAIN_DISTANCE:
        return 1.0 / u_rate, 1.0 / v_rate
    pts = _sampling_net(nurb, net)
    if method in (GE.GLU_PATH_LENGTH, GE.GLU_OBJECT_PATH_LENGTH):
        tol = nurb.props[GE.GLU_SAMPLING_TOLERANCE]
        vs, vt = _partial(pts, 1, 0) / s_span, _partial(pts, 0, 1) / t_span
        ds = tol / (2 * vs) if vs > 0 else s_span
        dt = tol / (2 * vt) if vt > 0 else t_span
    else:
        tol = nurb.props[GE.GLU_PARAMETRIC_TOLERANCE]
        ss = _partial(pts, 2, 0) / s_span ** 2
        tt = _partial(pts, 0, 2) / t_span ** 2
        st = _partial(pts, 1, 1) / (s_span * t_span)
        if ss > 0 and tt > 0:
            sq_s, sq_t = math.sqrt(ss), math.sqrt(tt)
            ds = math.sqrt(4 * tol * sq_s / (ss * sq_s + st * sq_t))
            dt = math.sqrt(4 * tol * sq_t / (tt * sq_t + st * sq_s))
        else:
            ds = math.sqrt(8 * tol / ss) if ss > 0 else s_span
            dt = math.sqrt(8 * tol / tt) if tt > 0 else t_span
    return min(ds, s_span), min(dt, t_span)


def _culled(nurb, net):
    """GLU_CULLING: every control point outside one and the same clip plane."""
    if not nurb.props[GE.GLU_CULLING]:
        return False
    m, _ = nurb.clip_from_object()
    h = net if net.shape[-1] == 4 else np.concatenate([net, np.ones(net.shape[:-1] + (1,))], -1)
    clip = (h @ m.T).reshape(-1, 4)
    w = clip[:, 3]
    return any(np.all(clip[:, k] > w) or np.all(clip[:, k] < -w) for k in range(3))


# --- output -----------------------------------------------------------------------------

class _Output:
    """Primitives to GL (GLU_NURBS_RENDERER) or to the callbacks (GLU_NURBS_TESSELLATOR)."""

    def __init__(self, nurb, attrs):
        self.nurb = nurb
        self.callbacks = nurb.props[GE.GLU_NURBS_MODE] == GE.GLU_NURBS_TESSELLATOR
        self.attrs = attrs              # list of (type, values) per vertex rows

    def primitive(self, mode, rows, positions, normals, attrs):
        """One glBegin(mode) .. glEnd of the vertices ``rows`` index."""
        n = self.nurb
        if self.callbacks:
            n._call(GE.GLU_NURBS_BEGIN, GE.GLU_NURBS_BEGIN_DATA, mode)
            for r in rows:
                for kind, values in attrs:
                    v = [float(x) for x in values[r]]
                    if kind == gl.GL_MAP2_COLOR_4 or kind == gl.GL_MAP1_COLOR_4:
                        n._call(GE.GLU_NURBS_COLOR, GE.GLU_NURBS_COLOR_DATA, v)
                    elif kind in _TEXCOORD:
                        n._call(GE.GLU_NURBS_TEXTURE_COORD, GE.GLU_NURBS_TEXTURE_COORD_DATA, v)
                    elif kind in (gl.GL_MAP2_NORMAL, gl.GL_MAP1_NORMAL):
                        n._call(GE.GLU_NURBS_NORMAL, GE.GLU_NURBS_NORMAL_DATA, v)
                if normals is not None:
                    n._call(GE.GLU_NURBS_NORMAL, GE.GLU_NURBS_NORMAL_DATA, [float(x) for x in normals[r]])
                n._call(GE.GLU_NURBS_VERTEX, GE.GLU_NURBS_VERTEX_DATA, [float(x) for x in positions[r]])
            n._call(GE.GLU_NURBS_END, GE.GLU_NURBS_END_DATA)
            return
        gl.glBegin(mode)
        for r in rows:
            for kind, values in attrs:
                v = values[r]
                if kind in (gl.GL_MAP2_COLOR_4, gl.GL_MAP1_COLOR_4):
                    gl.glColor4f(*v)
                elif kind in _TEXCOORD:
                    gl.glTexCoord4f(*(list(v) + [0.0, 0.0, 1.0][len(v) - 1:]))
                elif kind in (gl.GL_MAP2_NORMAL, gl.GL_MAP1_NORMAL):
                    gl.glNormal3f(*v)
            if normals is not None:
                gl.glNormal3f(*normals[r])
            gl.glVertex3f(*positions[r])
        gl.glEnd()


def _dehomogenize(v):
    return v[..., :3] / v[..., 3:4] if v.shape[-1] == 4 else v


# --- curves -----------------------------------------------------------------------------

def _render_curve(nurb, maps):
    geo = [m for m in maps if m[0] in _GEOMETRY]
    if len(geo) != 1:
        return nurb.error(E_GEOMETRY)
    kind, knots, order, points = geo[0]
    attrs = [m for m in maps if m[0] not in _GEOMETRY and m[0] != gl.GL_MAP1_INDEX]
    rate = nurb.props[GE.GLU_U_STEP]
    out = _Output(nurb, attrs)
    for span, t0, t1 in bs.spans(knots, order, len(points)):
        net = bs.bezier_net(knots, order, points, span)
        for a, b, n in _curve_pieces(nurb, net, t0, t1, rate, MAX_SUBDIVISIONS):
            t = a + (b - a) * np.arange(n + 1) / n
            pos = _dehomogenize(bs.curve(knots, order, points, span, t))
            values = [(m[0], _eval_curve_attr(m[1:], t)) for m in attrs]
            out.primitive(gl.GL_LINE_STRIP, range(n + 1), pos, None, values)


def _halve_curve(net):
    """de Casteljau at the middle: the Bezier nets of the lower and upper halves."""
    rows = [net]
    while len(rows[-1]) > 1:
        rows.append(0.5 * (rows[-1][:-1] + rows[-1][1:]))
    return np.array([r[0] for r in rows]), np.array([r[-1] for r in rows[::-1]])


def _curve_pieces(nurb, net, t0, t1, rate, subdivisions):
    """libGLU's Subdivider::samplingSplit for curves: ``(t0, t1, steps)`` per piece.

    The piece's step is ``tol / |P'|`` (path length) or ``sqrt(8 tol / |P''|)``
    (parametric error, GLU_SAMPLING_TOLERANCE again: libGLU's curves read its pixel
    tolerance there too), the derivative bounds from the window-space Bezier net
    (Mapdesc::calcPartialVelocity); while the step is below ``range / GLU_U_STEP``
    the piece is halved (at most six times), lower half first; a piece is drawn with
    ``1 + floor(range / step)`` steps. GLU_DOMAIN_DISTANCE takes ``1 / GLU_U_STEP``,
    the object-space methods ``range / GLU_U_STEP`` (libGLU samples no curve by its
    object-space tolerance). Pieces wholly outside one clip plane are dropped under GLU_CULLING."""
    if _culled(nurb, net):
        return
    f32 = np.float32
    span = f32(t1) - f32(t0)
    method = nurb.props[GE.GLU_SAMPLING_METHOD]
    if method in (GE.GLU_DOMAIN_DISTANCE, GE.GLU_OBJECT_PATH_LENGTH, GE.GLU_OBJECT_PARAMETRIC_ERROR):
        # Curve::getstepsize: the object-space methods have no curve branch and fall
        # to setstepsize(maxrate), GLU_U_STEP steps a span whatever its length
        n_rate = f32(rate) * span if method == GE.GLU_DOMAIN_DISTANCE else f32(rate)
        step = span / n_rate if n_rate >= 1 else span
        yield t0, t1, 1 + int(span / step)
        return
    pts = _sampling_net(nurb, net).astype(np.float32)
    tol = f32(nurb.props[GE.GLU_SAMPLING_TOLERANCE])
    if method == GE.GLU_PATH_LENGTH:
        d = f32(_velocity(pts, 0, 1, float(span)))
        step = tol / d if d > 0 else span
    else:
        d = f32(_velocity(pts, 0, 2, float(span)))
        step = f32(math.sqrt(8.0 * tol / d)) if d > 0 else span
    least = span / f32(rate) if rate > 0 else f32(0)
    if step < least and subdivisions > 0:
        low, high = _halve_curve(net)
        mid = (t0 + t1) * 0.5
        yield from _curve_pieces(nurb, low, t0, mid, rate, subdivisions - 1)
        yield from _curve_pieces(nurb, high, mid, t1, rate, subdivisions - 1)
        return
    yield t0, t1, 1 + int(span / min(step, span))          # Curvelist: never above the range


def _eval_curve_attr(m, t):
    knots, order, points = m
    out = np.empty((len(t), points.shape[1]))
    sp = bs.spans(knots, order, len(points))
    for k, x in enumerate(t):
        span = _find_span(sp, x)
        out[k] = bs.curve(knots, order, points, span, [x])[0]
    return out


def _find_span(sp, x):
    for span, t0, t1 in sp:
        if x < t1:
            return span
    return sp[-1][0]


# --- surfaces ---------------------------------------------------------------------------

class _TrimCurve:
    """A NURBS trimming curve (GLU_MAP1_TRIM_2 / _3), kept until the surface's rate is known."""

    def __init__(self, knots, order, points):
        self.knots, self.order, self.points = knots, order, points

    def polyline(self, geo_step):
        """libGLU's Subdivider::decompose: each Bezier span in ``floor(size / (geo_step /
        |P'|))`` equal parameter steps (at least 1), ``size`` the larger side of its control
        points' box and ``|P'|`` its velocity bound (taken as 1 below 1)."""
        f32 = np.float32
        out = []
        for span, t0, t1 in bs.spans(self.knots, self.order, len(self.points)):
            net = bs.bezier_net(self.knots, self.order, self.points, span).astype(np.float32)
            flat = net[:, :2] / net[:, 2:3] if net.shape[1] == 3 else net
            fastest = f32(_velocity(flat, 0, 1, 1.0))
            arc_step = f32(1.0) / fastest if fastest > 1 else f32(1.0)
            size = max(f32(net[:, 0].max() - net[:, 0].min()), f32(net[:, 1].max() - net[:, 1].min()))
            n = max(1, int(size / (f32(geo_step) * arc_step)))
            p = bs.curve(self.knots, self.order, self.points, span, t0 + (t1 - t0) * np.arange(n + 1) / n)
            out.append(p[:, :2] / p[:, 2:3] if p.shape[1] == 3 else p)
        return np.concatenate(out)


def _trim_loops(nurb, geo_step=0.01):
    """The trim loops as closed (m, 2) float64 polylines in (s, t), NURBS trimming
    curves sampled at ``geo_step`` (see :func:`_trim_rate`)."""
    loops = []
    for pieces in nurb.trims:
        pieces = [q.polyline(geo_step) if isinstance(q, _TrimCurve) else q for q in pieces]
        pts = np.concatenate(pieces, 0) if pieces else np.zeros((0, 2))
        if len(pts) > 1 and np.allclose(pts[0], pts[-1]):
            pts = pts[:-1]
        keep = np.ones(len(pts), bool)
        # the spans of a trim curve meet at points evaluated twice, a rounding apart
        keep[1:] = np.abs(pts[1:] - pts[:-1]).max(1) > 1e-12
        pts = pts[keep]
        if len(pts) >= 3:
            loops.append(pts)
    return loops


def _patchspec_steps(nurb, net, s_range, t_range):
    """Patch::getstepsize's ``(ds, dt)``, side steps ``(bottom, top, left, right)`` and
    whether s needs a sampling split, for every sampling method."""
    if nurb.props[GE.GLU_SAMPLING_METHOD] != GE.GLU_DOMAIN_DISTANCE:
        steps, sides, needs = _patch_stepsizes(nurb, net, s_range, t_range)
        return steps, sides, needs[0]
    f32 = np.float32
    ds = f32(s_range) / (f32(nurb.props[GE.GLU_U_STEP]) * f32(s_range))
    dt = f32(t_range) / (f32(nurb.props[GE.GLU_V_STEP]) * f32(t_range))
    ds = ds if nurb.props[GE.GLU_U_STEP] * s_range >= 1 else f32(s_range)
    dt = dt if nurb.props[GE.GLU_V_STEP] * t_range >= 1 else f32(t_range)
    return (ds, dt), (ds, ds, dt, dt), False


def _trim_rate(nurb, geo, s_spans, t_spans):
    """libGLU's Quilt::findRates: the parameter step NURBS trimming curves are sampled
    at, the least of ``0.4`` times the domain and each patch's step over its size."""
    kind, (s_knots, t_knots), (s_order, t_order), points = geo
    f32 = np.float32
    rate_s = f32(0.4) * f32(s_spans[-1][2] - s_spans[0][1])
    rate_t = f32(0.4) * f32(t_spans[-1][2] - t_spans[0][1])
    for ss, s0, s1 in s_spans:
        for ts, t0, t1 in t_spans:
            net = bs.bezier_patch_net(s_knots, s_order, t_knots, t_order, points, ss, ts)
            (ds, dt), _, _ = _patchspec_steps(nurb, net, s1 - s0, t1 - t0)
            rate_s = min(rate_s, f32(ds) / f32(min(s1 - s0, 1.0)))
            rate_t = min(rate_t, f32(dt) / f32(min(t1 - t0, 1.0)))
    return float(min(rate_s, rate_t))


def _winding(loops, p):
    w = 0
    for loop in loops:
        x0, y0 = loop[:, 0], loop[:, 1]
        x1, y1 = np.roll(x0, -1), np.roll(y0, -1)
        cross = (x1 - x0) * (p[1] - y0) - (p[0] - x0) * (y1 - y0)
        w += int(np.sum((y0 <= p[1]) & (y1 > p[1]) & (cross > 0)) - np.sum((y1 <= p[1]) & (y0 > p[1]) & (cross < 0)))
    return w


def _clip_to_cell(loop, s0, s1, t0, t1):
    """Sutherland-Hodgman: the part of ``loop`` in the cell (winding numbers inside it kept)."""
    pts = [tuple(p) for p in loop]
    for axis, bound, keep_above in ((0, s0, True), (0, s1, False), (1, t0, True), (1, t1, False)):
        if not pts:
            break
        out = []
        for k in range(len(pts)):
            a, b = pts[k - 1], pts[k]
            ina = (a[axis] >= bound) if keep_above else (a[axis] <= bound)
            inb = (b[axis] >= bound) if keep_above else (b[axis] <= bound)
            if ina != inb:
                f = (bound - a[axis]) / (b[axis] - a[axis])
                x = (a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]))
                x = tuple(bound if i == axis else x[i] for i in range(2))
                out.append(x)
            if inb:
                out.append(b)
        pts = out
    return pts


def _touches(edges, s0, s1, t0, t1):
    """Whether any segment of ``edges`` ``(E, 2, 2)`` meets the closed cell."""
    lo, hi = edges.min(1), edges.max(1)
    near = (lo[:, 0] <= s1) & (hi[:, 0] >= s0) & (lo[:, 1] <= t1) & (hi[:, 1] >= t0)
    if not near.any():
        return False
    e = edges[near]
    a, d = e[:, 0], e[:, 1] - e[:, 0]
    corners = np.array([(s0, t0), (s1, t0), (s1, t1), (s0, t1)])
    side = d[:, None, 0] * (corners[None, :, 1] - a[:, None, 1]) - d[:, None, 1] * (corners[None, :, 0] - a[:, None, 0])
    # a corner a rounding off the edge is on it: libGLU's grid takes only points strictly
    # inside the loop
    eps = 1e-12
    return bool(np.any((side.min(1) <= eps) & (side.max(1) >= -eps)))


def _sliced_triangles(loops, box, du, dv, cells=None):
    """The loops' region inside one patch ``box = (s0, s1, t0, t1)`` as (s, t) triangles,
    counter-clockwise, the way libGLU's slicer lays it out: a grid over the region's
    bounding box with ``floor(range / step) + 2`` steps in s and ``+ 1`` in t, its cells
    clear of the loops drawn whole, the band between them and the loops tessellated from
    the loops' own vertices and the grid's."""
    s_lo, s_hi, t_lo, t_hi = box
    parts = [np.array(c) for c in (_clip_to_cell(lp, s_lo, s_hi, t_lo, t_hi) for lp in loops) if len(c) >= 3]
    if not parts:
        return []
    pts = np.concatenate(parts)
    (u0, v0), (u1, v1) = pts.min(0), pts.max(0)
    if cells is not None:
        nu, nv = cells
    else:
        nu = int(math.floor((u1 - u0) / du + 1e-9)) + 2
        nv = int(math.floor((v1 - v0) / dv + 1e-9)) + 1
    us = u0 + (u1 - u0) * np.arange(nu + 1) / nu
    vs = v0 + (v1 - v0) * np.arange(nv + 1) / nv
    edges = np.concatenate([np.stack([p, np.roll(p, -1, 0)], 1) for p in parts])
    tris, holes = [], []
    for j in range(nv):
        for i in range(nu):
            if _touches(edges, us[i], us[i + 1], vs[j], vs[j + 1]):
                continue
            if _winding(parts, ((us[i] + us[i + 1]) / 2, (vs[j] + vs[j + 1]) / 2)) <= 0:
                continue
            # the diagonal libGLU's grid strips use: (s_i, t_j+1) to (s_i+1, t_j)
            a0, a1, a2, a3 = (us[i], vs[j + 1]), (us[i], vs[j]), (us[i + 1], vs[j + 1]), (us[i + 1], vs[j])
            tris += [[a0, a1, a2], [a2, a1, a3]]
            holes.append([a0, a2, a3, a1])              # clockwise: a hole in the band
    if holes:
        # the drawn cells as one outline (every grid point on it kept), clockwise: the
        # band's hole; many touching cell holes defeat the ear clipper
        cells_arr, _, outline, _ = tess_core.tessellate([h[::-1] for h in holes], tess_core.POSITIVE)
        holes = [[tuple(cells_arr.points[k]) for k in loop[::-1]] for loop in outline]
    arr, band, boundary, _ = tess_core.tessellate([[tuple(p) for p in c] for c in parts] + holes, tess_core.POSITIVE)
    # the band cut into t-monotone pieces and fanned from the top down, as libGLU's
    # sampleMonoPoly does in spirit (its own corners and steps are not reproduced);
    # tess_core's ear clipping where the sweep meets a degenerate band
    loops_st = [[arr.points[k] for k in loop] for loop in boundary]
    swept = None
    if len(parts) == 1 and len(holes) == 2:
        # two blocks one above the other that a grid column clear of the loop joins are one
        # connected component to libGLU's sampleMonoPoly (its inner grid intervals overlap
        # from row to row, if only in that column): one hole with the column in it
        joined = _join_blocks(holes, edges, vs)
        holes = [joined] if joined is not None else holes
    if len(parts) == 1 and len(holes) == 1:
        swept = _band_pieces([tuple(map(float, p)) for p in parts[0]], [tuple(map(float, p)) for p in holes[0]])
    if swept is not None:
        return tris + _ccw(swept)              # its pieces' areas checked by _band_pieces
    # with no grid cells libGLU's monoTriangulation sweeps in compV2InY's order, the
    # east vertex first on a tie in t
    swept = _ccw(_monotone_triangles(loops_st, east_first=not holes))
    want = sum(_signed_area_2d(np.array(lp)) for lp in loops_st)
    got = sum(_signed_area_2d(np.array(t)) for t in swept)
    if not np.isclose(got, want, rtol=1e-9, atol=1e-12):
        swept = [[arr.points[k] for k in tri] for tri in band]
    return tris + swept


def _join_blocks(holes, edges, vs):
    """Two clockwise grid-block outlines, one above the other, as one clockwise outline
    through the grid column between them that meets no trim edge (the westmost such
    column; the grid points on it between the blocks kept), or None where there is none."""
    upper, lower = sorted(holes, key=lambda h: -min(p[1] for p in h))
    bottom, top = min(p[1] for p in upper), max(p[1] for p in lower)
    if bottom <= top:
        return None
    rows = [v for v in vs if top < v < bottom]
    columns = sorted({p[0] for p in upper if p[1] == bottom} & {p[0] for p in lower if p[1] == top})
    for u in columns:
        if _touches(edges, u, u, top, bottom):
            continue
        i1 = next(k for k, p in enumerate(upper) if p == (u, bottom))
        i2 = next(k for k, p in enumerate(lower) if p == (u, top))
        down = [(u, v) for v in sorted(rows, reverse=True)]
        return upper[:i1 + 1] + down + lower[i2:] + lower[:i2 + 1] + down[::-1] + upper[i1:]
    return None


# --- the band between a trimmed region's grid and its loops ---------------------------

def _above(p, q):
    """The sweep's order: higher t first, then lower s."""
    return p[1] > q[1] or (p[1] == q[1] and p[0] < q[0])


def _cross(o, a, b):
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def _monotone_triangles(loops, east_first=False):
    """Triangles of the region bounded by ``loops`` (outer counter-clockwise, holes
    clockwise; interior on the left of every edge): the region cut into t-monotone
    pieces by the plane sweep, each piece triangulated from the top down."""
    pts, nxt, prv = [], [], []
    for loop in loops:
        base = len(pts)
        n = len(loop)
        for k, p in enumerate(loop):
            pts.append((float(p[0]), float(p[1])))
            nxt.append(base + (k + 1) % n)
            prv.append(base + (k - 1) % n)
    order = sorted(range(len(pts)), key=lambda i: (-pts[i][1], pts[i][0]))
    diagonals = []
    status = {}                                  # edge (i -> nxt[i]) -> helper vertex
    kind = {}

    def classify(i):
        p, v, n = pts[prv[i]], pts[i], pts[nxt[i]]
        convex = _cross(p, v, n) > 0
        if _above(v, p) and _above(v, n):
            return "start" if convex else "split"
        if _above(p, v) and _above(n, v):
            return "end" if convex else "merge"
        return "regular"

    def left_edge(v):
        best, best_u = None, -math.inf
        for e in status:
            a, b = pts[e], pts[nxt[e]]
            if a[1] == b[1]:
                continue
            u = a[0] + (v[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1])
            if u <= v[0] and u > best_u:
                best, best_u = e, u
        return best

    for i in order:
        kind[i] = classify(i)
    for i in order:
        v, k = pts[i], kind[i]
        if k == "start":
            status[i] = i
        elif k == "end":
            h = status.pop(prv[i], None)
            if h is not None and kind[h] == "merge":
                diagonals.append((i, h))
        elif k == "split":
            e = left_edge(v)
            if e is not None:
                diagonals.append((i, status[e]))
                status[e] = i
            status[i] = i
        elif k == "merge":
            h = status.pop(prv[i], None)
            if h is not None and kind[h] == "merge":
                diagonals.append((i, h))
            e = left_edge(v)
            if e is not None:
                if kind[status[e]] == "merge":
                    diagonals.append((i, status[e]))
                status[e] = i
        else:
            if _above(pts[prv[i]], v):           # the interior is to the right of v
                h = status.pop(prv[i], None)
                if h is not None and kind[h] == "merge":
                    diagonals.append((i, h))
                status[i] = i
            else:
                e = left_edge(v)
                if e is not None:
                    if kind[status[e]] == "merge":
                        diagonals.append((i, status[e]))
                    status[e] = i
    # faces of the loops with the diagonals
    out = {i: [nxt[i]] for i in range(len(pts))}
    for a, b in diagonals:
        out[a].append(b)
        out[b].append(a)
    # half-edges: boundary edges one way, diagonals both ways
    half = [(i, nxt[i]) for i in range(len(pts))] + diagonals + [(b, a) for a, b in diagonals]
    outgoing = {}
    for a, b in half:
        outgoing.setdefault(a, []).append(b)

    def next_half(a, b):
        # at b, the outgoing edge turning most to the left... interior on the left: take the
        # outgoing edge that is the first clockwise from the reverse direction (b -> a)
        cand = outgoing[b]
        ang_in = math.atan2(pts[a][1] - pts[b][1], pts[a][0] - pts[b][0])
        best, best_d = None, None
        for c in cand:
            if c == a and len(cand) > 1:
                continue
            ang = math.atan2(pts[c][1] - pts[b][1], pts[c][0] - pts[b][0])
            d = (ang_in - ang) % (2 * math.pi)
            if d == 0:
                d = 2 * math.pi
            if best_d is None or d < best_d:
                best, best_d = c, d
        return best

    seen = set()
    tris = []
    for h in half:
        if h in seen:
            continue
        face, cur = [], h
        while cur not in seen:
            seen.add(cur)
            face.append(cur[0])
            cur = (cur[1], next_half(*cur))
        if len(face) >= 3:
            tris += _triangulate_monotone([pts[k] for k in face], east_first)
    return tris


def _triangulate_monotone(poly, east_first=False):
    """The classic stack triangulation of a t-monotone polygon (counter-clockwise), swept
    down t, west first on a tie (east first with ``east_first``)."""
    n = len(poly)
    sign = -1 if east_first else 1
    top = min(range(n), key=lambda i: (-poly[i][1], sign * poly[i][0]))
    bot = max(range(n), key=lambda i: (-poly[i][1], sign * poly[i][0]))
    side = {}
    i = top
    while i != bot:                              # counter-clockwise from the top: the left chain
        side[i] = 0
        i = (i + 1) % n
    i = (top - 1) % n
    while i != bot:
        side[i] = 1
        i = (i - 1) % n
    side[top] = side[bot] = 2
    order = sorted(range(n), key=lambda i: (-poly[i][1], sign * poly[i][0]))
    stack = [order[0], order[1]]
    tris = []
    for k in order[2:-1]:
        if side[k] != side[stack[-1]]:
            for a, b in zip(stack[:-1], stack[1:]):
                tris.append([poly[k], poly[a], poly[b]])
            stack = [stack[-1], k]
        else:
            last = stack.pop()
            while stack:
                c = _cross(poly[stack[-1]], poly[last], poly[k])
                if (side[k] == 0 and c > 0) or (side[k] == 1 and c < 0):
                    tris.append([poly[k], poly[last], poly[stack[-1]]])
                    last = stack.pop()
                else:
                    break
            stack += [last, k]
    b = order[-1]
    for a, c in zip(stack[:-1], stack[1:]):
        tris.append([poly[b], poly[a], poly[c]])
    return tris


def _fan_monotone(poly):
    """A monotone polygon (counter-clockwise) fanned as libGLU fans its strips
    (:func:`_monotone`): the vertices in sweep order, each that changes chain fanned to
    all the vertices since the last change."""
    n = len(poly)
    key = lambda p: (-p[1], p[0])             # noqa: E731
    top = min(range(n), key=lambda i: key(poly[i]))
    bot = max(range(n), key=lambda i: key(poly[i]))
    down = [poly[(top + k) % n] for k in range((bot - top) % n + 1)]
    up = [poly[(top - k) % n] for k in range((top - bot) % n + 1)]
    return _monotone(down, up, key)


def _covers(poly, tris):
    """Whether ``tris`` tile the polygon: their areas add up to its area and each lies
    inside it (a fan across a concave chain fails)."""
    area = _signed_area_2d(np.array(poly))
    if not np.isclose(sum(abs(_signed_area_2d(np.array(t))) for t in tris), area, rtol=1e-9, atol=1e-12):
        return False
    ring = [np.array(poly)]
    return all(_winding(ring, tuple(np.mean(np.array(t), 0))) > 0 for t in tris)


def _band_pieces(outer, hole):
    """The band between a t-monotone region (``outer``, counter-clockwise) and its grid
    blocks (``hole``, clockwise) cut as libGLU's sampleMonoPoly cuts it: a top and a
    bottom cap between the trim loop and the blocks' top and bottom grid lines, fanned
    along s (:func:`_fan_monotone`), and a left and a right strip between the loop and
    the blocks' sides, triangulated along t (:func:`_triangulate_monotone`). The lowest
    loop vertex at or above the top line (the highest at or below the bottom one) is a
    cap's corner on each side. None where the region does not split so."""
    def index(points, key):
        return max(range(len(points)), key=lambda i: key(points[i]))
    n = len(outer)
    top = index(outer, lambda p: (p[1], p[0]))
    bot = index(outer, lambda p: (-p[1], -p[0]))
    h_tl = index(hole, lambda p: (p[1], -p[0]))
    h_tr = index(hole, lambda p: (p[1], p[0]))
    h_bl = index(hole, lambda p: (-p[1], -p[0]))
    h_br = index(hole, lambda p: (-p[1], p[0]))
    left = [(top + k) % n for k in range((bot - top) % n + 1)]
    right = [(top - k) % n for k in range((top - bot) % n + 1)]
    for chain in (left, right):
        if any(outer[a][1] < outer[b][1] for a, b in zip(chain, chain[1:])):
            return None                              # not t-monotone
    high_v, low_v = hole[h_tl][1], hole[h_bl][1]
    up_l = max((k for k, i in enumerate(left) if outer[i][1] >= high_v), default=None)
    up_r = max((k for k, i in enumerate(right) if outer[i][1] >= high_v), default=None)
    down_l = min((k for k, i in enumerate(left) if outer[i][1] <= low_v), default=None)
    down_r = min((k for k, i in enumerate(right) if outer[i][1] <= low_v), default=None)
    if None in (up_l, up_r, down_l, down_r) or up_l >= down_l or up_r >= down_r:
        return None

    def walk(points, a, b):
        size = len(points)
        return [points[(a + k) % size] for k in range((b - a) % size + 1)]
    ul, dl, ur, dr = left[up_l], left[down_l], right[up_r], right[down_r]
    top_cap = walk(outer, top, ul) + walk(hole, h_tl, h_tr) + walk(outer, ur, top)[:-1]
    left_strip = walk(outer, ul, dl) + walk(hole, h_bl, h_tl)
    bottom_cap = walk(outer, dl, dr) + walk(hole, h_br, h_bl)
    right_strip = walk(outer, dr, ur) + walk(hole, h_tr, h_br)
    # the caps are swept along s toward their apex, the corner nearer the cap's far side
    # (the higher one for the top cap, east on a tie; the lower one for the bottom cap,
    # west on a tie), where libGLU closes their fans
    east = (lambda p: (p[1], -p[0]), lambda q: (-q[1], q[0]))
    west = (lambda p: (-p[1], p[0]), lambda q: (q[1], -q[0]))
    frames = {
        "top": east if outer[ur][1] >= outer[ul][1] else west,
        "bottom": west if outer[dl][1] <= outer[dr][1] else east,
        "strip": (lambda p: p, lambda q: q),
    }
    # the top cap's trim arc and grid line, west to east, for the zipper (the bottom cap
    # keeps the fan: a zipper mirrored east to west loses to it on every test trim)
    top_arc, top_line = walk(outer, ur, ul)[::-1], walk(hole, h_tl, h_tr)
    # the strips' trim arcs and grid boundaries, top down, for sampleLeft/RightStrip's cuts
    strip_chains = {id(left_strip): (walk(outer, ul, dl), walk(hole, h_bl, h_tl)[::-1], False),
                    id(right_strip): (walk(outer, dr, ur)[::-1], walk(hole, h_tr, h_br), True)}
    tris, area, checked = [], 0.0, set()        # checked: the strips' triangles, area verified
    for piece, frame in ((top_cap, "top"), (left_strip, "strip"), (bottom_cap, "bottom"), (right_strip, "strip")):
        chains = strip_chains.get(id(piece))
        piece = [p for k, p in enumerate(piece) if p != piece[k - 1]]
        if len(piece) < 3:
            continue
        if frame == "top":
            zipped = _zip_cap(top_arc, top_line)
            if zipped and _covers(piece, zipped):
                tris += zipped
                continue
        if chains is not None:
            cut = _zip_strip(*chains)
            if cut:
                checked.update(range(len(tris), len(tris) + len(cut)))
                tris += cut
                area += abs(_signed_area_2d(np.array(piece)))
                continue
        to_local, from_local = frames[frame]
        local = [to_local(p) for p in piece]
        got_piece = _fan_monotone(local) if frame != "strip" else None
        if got_piece is None or not _covers(local, got_piece):
            got_piece = _triangulate_monotone(local)
        tris += [[from_local(q) for q in t] for t in got_piece]
    want = _signed_area_2d(np.array(outer)) + _signed_area_2d(np.array(hole))
    got = area + sum(abs(_signed_area_2d(np.array(t))) for k, t in enumerate(tris) if k not in checked)
    return tris if np.isclose(got, want, rtol=1e-9, atol=1e-12) else None


def _zip_strip(trim, grid, east):
    """A side strip between a trim arc and the grid's boundary (both top down; the arc to
    the west of the grid, or with ``east`` to the east) cut as libGLU's sampleLeftStrip and
    sampleRightStrip cut it: the arc edge that spans one or more grid rows (from the vertex
    above them to the one at or below the last) with the rows' points nearest the arc is
    one piece (the boundary's steps between rows fanned on their own), the trim vertices
    between two rows with the boundary there another (:func:`_grid_step`). Counter-
    clockwise triangles (where libGLU's fans fold over, the folded ones too), or None
    where a piece's triangles do not add up to it."""
    dedupe = lambda c: [p for k, p in enumerate(c) if k == 0 or p != c[k - 1]]   # noqa: E731
    trim, grid = dedupe(trim), dedupe(grid)
    if len(trim) < 2 or len(grid) < 1:
        return None
    near = {}                                        # row t -> its grid point nearest the arc
    toward_arc = (lambda p: p[0]) if east else (lambda p: -p[0])     # noqa: E731
    for g, p in enumerate(grid):
        if p[1] not in near or toward_arc(p) > toward_arc(grid[near[p[1]]]):
            near[p[1]] = g
    # cuts: (trim index, grid index) pairs, non-decreasing in both, from the top corner down;
    # the rows an edge spans: (edge, first row's point), (edge + 1, last row's point)
    spans = []                                       # [edge, [the rows' grid points]]
    for row in sorted(near, reverse=True):
        edge = next((i for i in range(len(trim) - 1) if trim[i + 1][1] <= row < trim[i][1]), None)
        if edge is None:
            continue
        if spans and spans[-1][0] == edge:
            spans[-1][1].append(near[row])
        else:
            spans.append([edge, [near[row]]])
    cuts, regions = [(0, 0)], {}
    for edge, rows in spans:
        for cut in ((edge, rows[0]), (edge + 1, rows[-1])):
            if cut != cuts[-1]:
                if cut[0] < cuts[-1][0] or cut[1] < cuts[-1][1]:
                    return None
                if cut[0] == edge + 1:
                    regions[len(cuts) - 1] = rows
                cuts.append(cut)
    cuts.append((len(trim) - 1, len(grid) - 1))
    tris = []
    for k, ((ta, ga), (tb, gb)) in enumerate(zip(cuts, cuts[1:])):
        piece = trim[ta:tb + 1] + grid[ga:gb + 1][::-1]
        piece = [p for j, p in enumerate(piece) if p != piece[j - 1]]
        if len(piece) < 3:
            continue
        if k in regions:
            # sampleLeft/RightSingleTrimEdgeRegion: each step of the grid boundary between
            # two rows fanned on its own (leftEndFan / rightEndFan), then the edge and the
            # rows' points triangulated as one monotone polygon (monoTriangulation2)
            rows = regions[k]
            for a, b in zip(rows, rows[1:]):
                if b - a < 2:
                    continue
                apex = a if grid[a + 1][0] == grid[a][0] else b
                fan = [[grid[apex], grid[g], grid[g + 1]] for g in range(a, b) if apex not in (g, g + 1)]
                if not _same_area(fan, grid[a:b + 1]):
                    return None
                tris += fan
            region = [trim[ta], trim[tb]] + [grid[g] for g in rows[::-1]]
            poly = region if _signed_area_2d(np.array(region)) > 0 else region[::-1]
            swept = _triangulate_monotone(poly)
            if not _same_area(swept, poly):
                return None
            tris += swept
            continue
        if gb == ga:
            swept = [[grid[ga], trim[t], trim[t + 1]] for t in range(ta, tb)]
        else:
            swept = _grid_step(piece, trim[ta], east)
        if not _same_area(swept, piece):
            return None
        tris += swept
    return _ccw(tris)


def _same_area(tris, poly):
    """Whether the triangles' areas add up to the polygon's."""
    got = sum(abs(_signed_area_2d(np.array(t, float))) for t in tris)
    return np.isclose(got, abs(_signed_area_2d(np.array(poly, float))), rtol=1e-9, atol=1e-12)


def _grid_step(piece, first_trim, east):
    """The piece of a side strip between two grid rows with trim vertices between them,
    as libGLU's sampleLeft/RightOneGridStep triangulates it (monoTriangulationOpt): swept
    along s from its east end where it is monotone in s; else fanned from its top (west
    on a tie) in a right strip, from its top trim vertex in a left strip."""
    poly = piece if _signed_area_2d(np.array(piece)) > 0 else piece[::-1]
    steps = [b[0] - a[0] for a, b in zip(poly, poly[1:] + poly[:1]) if b[0] != a[0]]
    turns = sum((x > 0) != (y > 0) for x, y in zip(steps, steps[1:] + steps[:1]))
    if turns == 2:
        # s for t: the sweep down s, the higher t first on a tie (compV2InX)
        local = [(p[1], p[0]) for p in poly][::-1]
        swept = [[(q[1], q[0]) for q in t] for t in _triangulate_monotone(local, east_first=True)]
        if _covers(poly, _ccw(swept)):
            return swept
    top = min(range(len(poly)), key=lambda i: (-poly[i][1], poly[i][0])) if east else poly.index(first_trim)
    ring = poly[top:] + poly[:top]
    fanned = [[ring[0], ring[i], ring[i + 1]] for i in range(1, len(ring) - 1)]
    return fanned if _covers(poly, fanned) else _triangulate_monotone(poly)


def _zip_cap(trim, grid):
    """The top cap between a trim arc and a grid line (both west to east) zipped along
    s as libGLU's output shows it: the grid line advances while its vertex is not east
    of the arc's, else the arc advances (so a long arc edge takes the grid vertices
    after its west end, not the fan from the cap's apex); counter-clockwise triangles,
    None where the arc turns back in s."""
    trim = [p for k, p in enumerate(trim) if k == 0 or p != trim[k - 1]]
    grid = [p for k, p in enumerate(grid) if k == 0 or p != grid[k - 1]]
    if any(b[0] < a[0] for a, b in zip(trim, trim[1:])):
        return None
    i = j = 0
    out = []
    while i < len(trim) - 1 or j < len(grid) - 1:
        if j < len(grid) - 1 and (i == len(trim) - 1 or grid[j][0] <= trim[i][0]):
            a, b, c = trim[i], grid[j], grid[j + 1]
            j += 1
        else:
            a, b, c = trim[i], trim[i + 1], grid[j]
            i += 1
        out.append((a, b, c))
    return _ccw(out)


def _surface_normals(d_s, d_t):
    n = np.cross(d_s, d_t)
    length = np.linalg.norm(n, axis=-1, keepdims=True)
    return np.divide(n, length, out=np.zeros_like(n), where=length > 0)


def _render_surface(nurb, maps):
    geo = [m for m in maps if m[0] in _GEOMETRY]
    if len(geo) != 1:
        return nurb.error(E_GEOMETRY)
    kind, (s_knots, t_knots), (s_order, t_order), points = geo[0]
    attrs = [m for m in maps if m[0] not in _GEOMETRY and m[0] != gl.GL_MAP2_INDEX]
    out = _Output(nurb, attrs)
    has_normal_map = any(m[0] == gl.GL_MAP2_NORMAL for m in attrs)
    want_normals = not has_normal_map and (out.callbacks or gl.glIsEnabled(gl.GL_AUTO_NORMAL))
    mode = nurb.props[GE.GLU_DISPLAY_MODE]
    s_spans = bs.spans(s_knots, s_order, points.shape[0])
    t_spans = bs.spans(t_knots, t_order, points.shape[1])
    loops = _trim_loops(nurb, _trim_rate(nurb, geo[0], s_spans, t_spans)) if nurb.trims else []
    domain = (s_spans[0][1], s_spans[-1][2], t_spans[0][1], t_spans[-1][2])
    if mode == GE.GLU_OUTLINE_PATCH:
        return _outline_patch(nurb, out, geo[0], attrs, loops, s_spans, t_spans, want_normals)
    if out.callbacks:
        # libGLU's subdivider hands its Bezier patches on from the high s and t end
        s_spans, t_spans = s_spans[::-1], t_spans[::-1]
    for ss, s0, s1 in s_spans:
        for ts, t0, t1 in t_spans:
            net = bs.bezier_patch_net(s_knots, s_order, t_knots, t_order, points, ss, ts)
            if _culled(nurb, net):
                continue
            ds, dt = _patch_steps(nurb, net, s1 - s0, t1 - t0)
            if loops:
                tri_st = []
                for box, sides, steps in _trimmed_split(nurb, net, (s0, s1, t0, t1), domain, MAX_SUBDIVISIONS, 0):
                    tri_st += _trimmed_piece(loops, box, domain, sides, steps, s_order == 2, t_order == 2)
                _triangles(out, geo[0], attrs, (ss, ts), tri_st, mode, want_normals)
                continue
            if nurb.props[GE.GLU_SAMPLING_METHOD] != GE.GLU_DOMAIN_DISTANCE and out.callbacks \
                    and mode == GE.GLU_FILL:
                # the callbacks get libGLU's fans and quad strips, and the zero-area fans
                # it sends where a cut meets a sampled high side
                seams = []
                for box, sides, (du, dv) in _sampling_split(nurb, net, (s0, s1, t0, t1), [None] * 4,
                                                            MAX_SUBDIVISIONS, 0, seams):
                    while seams:
                        _primitive_st(out, geo[0], attrs, (ss, ts), gl.GL_TRIANGLE_FAN, seams.pop(0),
                                      want_normals)
                    for prim, st in _slice_rectangle(box, sides, du, dv, s_order == 2, t_order == 2, True):
                        _primitive_st(out, geo[0], attrs, (ss, ts), prim, st, want_normals)
                continue
            if nurb.props[GE.GLU_SAMPLING_METHOD] != GE.GLU_DOMAIN_DISTANCE:
                tri_st = []
                for box, sides, (du, dv) in _sampling_split(nurb, net, (s0, s1, t0, t1), [None] * 4,
                                                            MAX_SUBDIVISIONS, 0):
                    tri_st += _slice_rectangle(box, sides, du, dv, s_order == 2, t_order == 2)
                _triangles(out, geo[0], attrs, (ss, ts), tri_st, mode, want_normals)
                continue
            ns = max(1, int(math.floor((s1 - s0) / ds + 1e-9)))
            nt = max(1, int(math.floor((t1 - t0) / dt + 1e-9)))
            s = s0 + (s1 - s0) * np.arange(ns + 1) / ns
            t = t1 - (t1 - t0) * np.arange(nt + 1) / nt          # libGLU's grid runs t downwards
            _grid(out, geo[0], attrs, (ss, ts), s, t, mode, want_normals)


def _trimmed_split(nurb, net, box, domain, subdivisions, param, sides=None):
    """:func:`_sampling_split` for a trimmed patch: ``(box, sides, (du, dv))`` per piece,
    ``sides`` the side steps each box side was sampled at when the cut that made it was
    first sampled (the patch's own sides by the patch)."""
    if _culled(nurb, net):
        return
    s0, s1, t0, t1 = box
    steps, side_steps, need = _patchspec_steps(nurb, net, s1 - s0, t1 - t0)
    if sides is None:
        sides = list(side_steps)
    # a cut side keeps the step and the extent along it it had when the cut was made:
    # libGLU samples the cut's arcs then, and later cuts across them keep those samples
    extents = ((s0, s1), (s0, s1), (t0, t1), (t0, t1))
    sides = [(r, *e) if x == "cut" else x for x, r, e in zip(sides, side_steps, extents)]
    if not need or subdivisions <= 0:
        yield box, sides, steps
        return
    param = 1 - param
    bottom, top, left, right = sides
    if param == 0:
        mid = (s0 + s1) * 0.5
        low_net, high_net = _halve_patch(net, 0)
        halves = (((s0, mid, t0, t1), [bottom, top, left, "cut"], low_net),
                  ((mid, s1, t0, t1), [bottom, top, "cut", right], high_net))
    else:
        mid = (t0 + t1) * 0.5
        low_net, high_net = _halve_patch(net, 1)
        halves = (((s0, s1, t0, mid), [bottom, "cut", left, right], low_net),
                  ((s0, s1, mid, t1), ["cut", top, left, right], high_net))
    for half_box, half_sides, half_net in halves:
        yield from _trimmed_split(nurb, half_net, half_box, domain, subdivisions - 1, param, half_sides)


def _region_loops(loops, box):
    """The trimmed region inside ``box`` as counter-clockwise boundary loops (each a list
    of (s, t)), holes cut open where they meet the box."""
    s0, s1, t0, t1 = box
    frame = [(s0, t0), (s1, t0), (s1, t1), (s0, t1)]
    arr, _, boundary, _ = tess_core.tessellate([[tuple(p) for p in lp] for lp in loops] + [frame],
                                               tess_core.ABS_GEQ_TWO)
    return [[tuple(arr.points[k]) for k in loop] for loop in boundary if len(loop) >= 3]


def _monotone_cuts(region):
    """libGLU's Subdivider::findIrregularS: the s of each vertex where the boundary turns
    back in t with the region on the outside of the turn (a reflex extremum in t)."""
    cuts = set()
    n = len(region)
    for k in range(n):
        a, b, c = region[k - 1], region[k], region[(k + 1) % n]
        if a[1] == b[1] == c[1]:
            continue
        if (b[1] <= a[1] and b[1] <= c[1]) or (b[1] >= a[1] and b[1] >= c[1]):
            if (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]) < 0:
                cuts.add(b[0])
    return cuts


def _user_edges(loops):
    """The trim loops' edges along s and along t: ``({s: [(t_lo, t_hi)]}, {t: [(s_lo, s_hi)]})``."""
    along_t, along_s = {}, {}
    for lp in loops:
        for a, b in zip(lp, np.roll(lp, -1, 0)):
            if a[0] == b[0] and a[1] != b[1]:
                along_t.setdefault(float(a[0]), []).append((min(a[1], b[1]), max(a[1], b[1])))
            elif a[1] == b[1] and a[0] != b[0]:
                along_s.setdefault(float(a[1]), []).append((min(a[0], b[0]), max(a[0], b[0])))
    return along_t, along_s


def _on_user_edge(edges, at, lo, hi):
    """Whether the segment from ``lo`` to ``hi`` at ``at`` lies on one of the trim's ``edges``."""
    return any(a <= lo + 1e-12 and hi <= b + 1e-12 for a, b in edges.get(float(at), ()))


def _arc_samples(loops, axis, at, lo, hi, step):
    """The samples libGLU put on the line ``(s, t)[axis] == at`` between ``lo`` and ``hi``
    when a cut made it: each stretch of it inside the trim ``loops`` in ``max(1, 1 +
    floor(len / step))`` equal steps; the inner samples' other coordinates."""
    f32 = np.float32
    other = 1 - axis
    stops = {lo, hi}
    for lp in loops:
        for p, q in zip(lp, np.roll(lp, -1, 0)):
            if abs(p[axis] - at) <= 1e-12 and lo < p[other] < hi:
                stops.add(float(p[other]))          # a loop vertex on the line
            elif (p[axis] - at) * (q[axis] - at) < 0 and abs(q[axis] - at) > 1e-12:
                x = p[other] + (at - p[axis]) * (q[other] - p[other]) / (q[axis] - p[axis])
                if lo < x < hi:
                    stops.add(float(x))
    stops = sorted(stops)
    inside = []
    for a, b in zip(stops, stops[1:]):
        mid = [0.0, 0.0]
        mid[axis], mid[other] = at, (a + b) / 2
        if _winding(loops, mid) > 0:
            if inside and inside[-1][1] == a:
                inside[-1][1] = b
            else:
                inside.append([a, b])
    out = []
    for a, b in inside:
        m = max(1, 1 + int(f32(b - a) / f32(step)))
        out += [a + (b - a) * j / m for j in range(1, m)]
    return out


def _resample_sides(loop, box, sides, cut_lines, dt, user=({}, {}), trims=None):
    """The loop with its edges on the box's sides and on the monotone cut lines sampled
    as libGLU samples those arcs: ``max(1, 1 + floor(len / step))`` equal steps; a side a
    cut made, ``(step, lo, hi)``, at the samples that cut put on it (:func:`_arc_samples`
    over the trim loops ``trims``)."""
    s0, s1, t0, t1 = box
    f32 = np.float32
    out = []
    n = len(loop)
    for k in range(n):
        a, b = loop[k], loop[(k + 1) % n]
        out.append(a)
        step = None
        if a[0] == b[0] and _on_user_edge(user[0], a[0], min(a[1], b[1]), max(a[1], b[1])):
            continue                                 # the trim's own edge: as given
        if a[1] == b[1] and _on_user_edge(user[1], a[1], min(a[0], b[0]), max(a[0], b[0])):
            continue
        if a[0] == b[0]:
            if a[0] == s0 and sides[2] is not None:
                step = sides[2]
            elif a[0] == s1 and sides[3] is not None:
                step = sides[3]
            elif a[0] in cut_lines:
                step = dt
            length = abs(b[1] - a[1])
        elif a[1] == b[1]:
            if a[1] == t0 and sides[0] is not None:
                step = sides[0]
            elif a[1] == t1 and sides[1] is not None:
                step = sides[1]
            length = abs(b[0] - a[0])
        if step is None:
            continue
        if isinstance(step, tuple):
            step, lo, hi = step
            if trims is not None:
                axis = 0 if a[0] == b[0] else 1
                e0, e1 = sorted((a[1 - axis], b[1 - axis]))
                xs = [x for x in _arc_samples(trims, axis, a[axis], lo, hi, step) if e0 < x < e1]
                xs = xs if a[1 - axis] < b[1 - axis] else xs[::-1]
                out += [(a[0], x) if axis == 0 else (x, a[1]) for x in xs]
                continue
        m = max(1, 1 + int(f32(length) / f32(step)))
        out += [(a[0] + (b[0] - a[0]) * j / m, a[1] + (b[1] - a[1]) * j / m) for j in range(1, m)]
    return out


def _trimmed_piece(loops, box, domain, sides, steps, u_linear, v_linear):
    """One piece of a trimmed patch as libGLU renders it: the trimmed region split along
    s into t-monotone regions (monosplitInS), each sliced by :func:`_slice_loop`."""
    s0, s1, t0, t1 = box
    # a loop vertex a rounding off a side of the box (a circle's lowest point on a cut at
    # s = 0.5) lies on it, so the edge from it along the side is sampled as the side
    loops = [_snap_s(lp, [s0, s1]) for lp in loops]
    for lp in loops:
        for t in (t0, t1):
            lp[np.abs(lp[:, 1] - t) <= 1e-12, 1] = t
    regions = _region_loops(loops, box)
    cuts = []
    for c in sorted({c for r in regions for c in _monotone_cuts(r)} - {s0, s1}):
        if not cuts or c - cuts[-1] > 1e-12:
            cuts.append(c)
    if cuts:
        # extrema a rounding apart (a circle's lowest and highest points) make one cut
        # line, not two with a sliver between that leaves one side's line unsampled
        loops = [_snap_s(lp, cuts) for lp in loops]
    user = _user_edges(loops)
    tris = []
    for a, b in zip([s0] + cuts, cuts + [s1]):
        for region in (_region_loops(loops, (a, b, t0, t1)) if cuts else regions):
            loop = _resample_sides(region, box, sides, set(cuts), steps[1], user, loops)
            tris += _slice_loop(loop, steps, u_linear, v_linear, loops)
    return tris


def _side_has_trim_corner(pts, trims):
    """Whether a rectangular region's sides run through a trim loop's vertex that is not
    one of the rectangle's corners (a hole's corner on a cut line): libGLU's is_rect
    counts the loop's arcs, and a side made of a cut arc and a trim arc is two."""
    (a0, b0), (a1, b1) = pts.min(0), pts.max(0)
    corners = {(a0, b0), (a0, b1), (a1, b0), (a1, b1)}
    for lp in trims:
        for p in np.asarray(lp, float):
            on_side = ((abs(p[0] - a0) <= 1e-12 or abs(p[0] - a1) <= 1e-12) and b0 <= p[1] <= b1) or \
                      ((abs(p[1] - b0) <= 1e-12 or abs(p[1] - b1) <= 1e-12) and a0 <= p[0] <= a1)
            if on_side and (float(p[0]), float(p[1])) not in corners:
                return True
    return False


def _snap_s(loop, cuts):
    """The loop with each vertex within 1e-12 of a cut line in s moved onto it."""
    pts = np.array(loop, float)
    for c in cuts:
        pts[np.abs(pts[:, 0] - c) <= 1e-12, 0] = c
    return pts


def _slice_loop(loop, steps, u_linear, v_linear, trims=()):
    """libGLU's Slicer::slice_new for one trimmed region: a grid of ``3 + floor(range /
    du)`` by ``2 + floor(range / dv)`` lines over the loop's box, its cells clear of the
    loop drawn whole, the band between them and the loop triangulated."""
    f32 = np.float32
    pts = np.array(loop)
    (u0, v0), (u1, v1) = pts.min(0), pts.max(0)
    if u1 == u0:
        return []
    du, dv = steps
    n_u = 2 if du > f32(u1) - f32(u0) else 3 + int((f32(u1) - f32(u0)) / f32(du))
    n_v = 2 if dv >= f32(v1) - f32(v0) else 2 + int((f32(v1) - f32(v0)) / f32(dv))
    box = (float(u0), float(u1), float(v0), float(v1))
    rect = _rectangle([pts], box)
    if rect is not None and _side_has_trim_corner(pts, trims):
        rect = None
    if rect is not None:
        return _slice_rectangle(rect[0], (rect[1][0], rect[1][2], rect[1][3], rect[1][1]), du, dv,
                                u_linear, v_linear)
    return _sliced_triangles([pts], box, None, None, cells=(n_u - 1, n_v - 1))


def _side_velocities(net, ps, pt, s_range, t_range, side):
    """libGLU's two-variable Mapdesc::calcPartialVelocity with its side bounds: the
    bound on the (ps, pt) partial over the whole net and, for ``side`` 0, over its first
    and last columns (the t = t0 and t = t1 sides), for ``side`` 1 over its first and
    last rows (the s = s0 and s = s1 sides). float32, as libGLU computes."""
    d = net.astype(np.float32)
    for _ in range(ps):
        d = np.diff(d, axis=0)
    for _ in range(pt):
        d = np.diff(d, axis=1)
    mag = (d * d).sum(-1)
    fac = np.float32(1.0)
    for order, p, r in ((net.shape[0], ps, s_range), (net.shape[1], pt, t_range)):
        for k in range(order - 1, order - 1 - p, -1):
            fac *= np.float32(k) * (np.float32(1.0) / np.float32(r))
    whole = fac * np.sqrt(np.float32(mag.max()))
    if side == 0:
        ends = (mag[:, 0].max(), mag[:, -1].max())
    else:
        ends = (mag[0, :].max(), mag[-1, :].max())
    return whole, tuple(fac * np.sqrt(np.float32(e)) for e in ends)


def _patch_stepsizes(nurb, net, s_range, t_range):
    """libGLU's Patch::getstepsize for the path-length and parametric-error methods:
    ``(ds, dt)``, the side steps ``(bottom, top, left, right)`` the unsampled sides are
    cut at, and whether s and t need a sampling split (a step below ``range / GLU_U_STEP``
    or ``range / GLU_V_STEP``)."""
    f32 = np.float32
    pts = _sampling_net(nurb, net)
    sr, tr = f32(s_range), f32(t_range)
    u_rate, v_rate = f32(nurb.props[GE.GLU_U_STEP]), f32(nurb.props[GE.GLU_V_STEP])
    min_s = sr / u_rate if u_rate > 0 else f32(0)
    min_t = tr / v_rate if v_rate > 0 else f32(0)
    ds = dt = None
    side_s, side_t = [sr, sr], [tr, tr]
    if nurb.props[GE.GLU_SAMPLING_METHOD] in (GE.GLU_PARAMETRIC_ERROR, GE.GLU_OBJECT_PARAMETRIC_ERROR):
        tol = f32(nurb.props[GE.GLU_PARAMETRIC_TOLERANCE])
        ss, ssv = _side_velocities(pts, 2, 0, sr, tr, 0)
        st, _ = _side_velocities(pts, 1, 1, sr, tr, 0)
        tt, ttv = _side_velocities(pts, 0, 2, sr, tr, 1)
        s_cut, t_cut = f32(2.0) * tol / (sr * sr), f32(2.0) * tol / (tr * tr)
        side = lambda v, cut, r: np.sqrt(f32(2.0) * tol / v) if v > cut else r  # noqa: E731
        if ss != 0 and tt != 0:
            ttq, ssq = np.sqrt(ss), np.sqrt(tt)
            ds = np.sqrt(f32(4) * tol * ttq / (ss * ttq + st * ssq))
            dt = np.sqrt(f32(4) * tol * ssq / (tt * ssq + st * ttq))
            side_s = [side(v, s_cut, sr) for v in ssv]
            side_t = [side(v, t_cut, tr) for v in ttv]
        elif ss != 0:
            x = tr * st
            ds = (np.sqrt(x * x + f32(8) * tol * ss) - x) / ss
            side_s = [side(v, s_cut, sr) for v in ssv]
            dt = tr
        elif tt != 0:
            x = sr * st
            dt = (np.sqrt(x * x + f32(8) * tol * tt) - x) / tt
            side_t = [side(v, t_cut, tr) for v in ttv]
            ds = sr
        elif f32(4) * tol > st * sr * tr:
            ds, dt = sr, tr
        else:
            area = f32(4) * tol / st
            ds, dt = np.sqrt(area * sr / tr), np.sqrt(area * tr / sr)
    else:
        tol = f32(nurb.props[GE.GLU_SAMPLING_TOLERANCE])
        ms, msv = _side_velocities(pts, 1, 0, sr, tr, 0)
        mt, mtv = _side_velocities(pts, 0, 1, sr, tr, 1)
        side = lambda v, r: tol / v if v * r > tol else r  # noqa: E731
        if ms != 0 and mt != 0:
            ds, dt = tol / (f32(2) * ms), tol / (f32(2) * mt)
            side_s = [side(v, sr) for v in msv]
            side_t = [side(v, tr) for v in mtv]
        elif ms != 0:
            ds = tol / ms if tol < ms * sr else sr
            side_s = [side(v, sr) for v in msv]
            dt = tr
        elif mt != 0:
            dt = tol / mt if tol < mt * tr else tr
            side_t = [side(v, tr) for v in mtv]
            ds = sr
        else:
            ds, dt = sr, tr
    ds, dt = min(ds, sr), min(dt, tr)
    return (ds, dt), (side_s[0], side_s[1], side_t[0], side_t[1]), (ds < min_s, dt < min_t)


def _side_ticks(a, b, rate):
    """ArcTessellator::pwl_bottom and the others: ``max(1, 1 + floor(len / rate))``
    equal steps from ``a`` to ``b``."""
    f32 = np.float32
    n = max(1, 1 + int((f32(b) - f32(a)) / f32(rate)))
    return [a + (b - a) * k / n for k in range(n)] + [b]


def _cut_side(ticks, mid):
    """A sampled side cut at ``mid``: its part below and its part above (both ending
    at ``mid``)."""
    low = [x for x in ticks if x < mid] + [mid]
    high = [mid] + [x for x in ticks if x > mid]
    return low, high


def _halve_patch(net, axis):
    """de Casteljau at the middle along ``axis``: the lower and upper Bezier nets."""
    net = np.moveaxis(net, axis, 0)
    low, high = _halve_curve(net)
    return np.moveaxis(low, 0, axis), np.moveaxis(high, 0, axis)


def _sampling_split(nurb, net, box, sides, subdivisions, param, seams=None):
    """libGLU's Subdivider::samplingSplit for an untrimmed Bezier patch: yields
    ``(box, sides, (du, dv))`` for each piece it draws.

    ``sides`` holds the sampled parameter values of the piece's bottom, top, left and
    right sides (s, s, t, t, increasing), None where a side is not sampled yet. Each
    piece first samples its unsampled sides at its own side steps; then, while a step
    is below ``range / GLU_U_STEP`` (``GLU_V_STEP``) and subdivisions are left, it is
    halved, in t and s by turns (t first), while its s step is below ``range /
    GLU_U_STEP`` and subdivisions are left (libGLU's Patchlist::needsSamplingSubdivision
    reads the s flag for both directions); the sampled sides are cut at the middle
    and the cut line left for each half to sample. ``seams``, a list, gets (in stream
    order, as ``(len(pieces so far), st)``) the zero-area fan libGLU's callbacks get
    where a cut meets the patch's high side (right for a cut in t, top for one in s)
    between two of its samples."""
    if _culled(nurb, net):
        return
    s0, s1, t0, t1 = box
    steps, side_steps, needs = _patch_stepsizes(nurb, net, s1 - s0, t1 - t0)
    ends = ((s0, s1), (s0, s1), (t0, t1), (t0, t1))
    sides = [x if x is not None else _side_ticks(a, b, r) for x, (a, b), r in zip(sides, ends, side_steps)]
    # libGLU's Patchlist::needsSamplingSubdivision reads the s flag for both directions,
    # so only a step too small in s splits, and the cuts alternate, t first
    if not needs[0] or subdivisions <= 0:
        yield box, sides, steps
        return
    param = 1 - param
    bottom, top, left, right = sides
    if seams is not None:
        high, at = (top, lambda x: (x, t1)) if param == 0 else (right, lambda y: (s1, y))
        mid = (s0 + s1) * 0.5 if param == 0 else (t0 + t1) * 0.5
        below = [x for x in high if x < mid]
        above = [x for x in high if x > mid]
        if below and above and mid not in high:
            fan = [at(below[-1]), at(mid), at(above[0])]
            seams.append(fan if param == 0 else fan[::-1])
    if param == 0:
        mid = (s0 + s1) * 0.5
        low_net, high_net = _halve_patch(net, 0)
        (b_low, b_high), (t_low, t_high) = _cut_side(bottom, mid), _cut_side(top, mid)
        halves = (((s0, mid, t0, t1), [b_low, t_low, left, None], low_net),
                  ((mid, s1, t0, t1), [b_high, t_high, None, right], high_net))
    else:
        mid = (t0 + t1) * 0.5
        low_net, high_net = _halve_patch(net, 1)
        (l_low, l_high), (r_low, r_high) = _cut_side(left, mid), _cut_side(right, mid)
        halves = (((s0, s1, t0, mid), [bottom, None, l_low, r_low], low_net),
                  ((s0, s1, mid, t1), [None, top, l_high, r_high], high_net))
    for half_box, half_sides, half_net in halves:
        yield from _sampling_split(nurb, half_net, half_box, half_sides, subdivisions - 1, param, seams)


def _slice_rectangle(box, sides, du, dv, u_linear, v_linear, prims=False):
    """libGLU's Slicer::slice_new for a rectangular piece: ``3 + floor(range / du)``
    u lines and ``2 + floor(range / dv)`` v lines (2 where the step spans the piece);
    with only the boundary lines in either direction the rectangle is fanned from its
    sides (triangulateRect), else the grid and its bands (triangulateRectGen)."""
    s0, s1, t0, t1 = box
    f32 = np.float32
    su, sv = f32(s1) - f32(s0), f32(t1) - f32(t0)
    n_u = 2 if du > su else 3 + int(su / f32(du))
    n_v = 2 if dv >= sv else 2 + int(sv / f32(dv))
    bottom, top, left, right = sides
    if n_u > 2 and n_v > 2:
        return _sliced_patch((bottom, right, top, left), box, cells=(n_u - 1, n_v - 1), prims=prims)
    # the loop's arcs counter-clockwise from the top: top (s falling), left (t
    # falling), bottom (s rising), right (t rising)
    a = [(x, t1) for x in top[::-1]]
    b = [(s0, y) for y in left[::-1]]
    c = [(x, t0) for x in bottom]
    d = [(s1, y) for y in right]
    if v_linear:
        order = (a, b, c, d)
    elif u_linear:
        order = (b, c, d, a)
    elif len(a) + len(c) < len(b) + len(d):
        order = (b, c, d, a)
    else:
        order = (a, b, c, d)
    tris = _rect_fans(*order)
    return [(gl.GL_TRIANGLES, [p for t in tris for p in t])] if prims else tris


def _rect_fans(top, left, bot, right):
    """libGLU's triangulateRectAux: a rectangle whose four sides (counter-clockwise,
    ``top`` first) are sampled, as fans at the corners and a quad strip between ``top``
    and ``bot``. Returns counter-clockwise (s, t) triangles."""
    fans = []
    if len(top) == 2:
        fans.append([top[0]] + left + bot[1:-1])
        fans.append([bot[-2]] + right)
    elif len(bot) == 2:
        fans.append([bot[0]] + right + top[1:-1])
        fans.append([top[-2]] + left)
    else:
        d = len(left) // 2
        fans.append([top[-2]] + left[:d + 1])
        fans.append([bot[1], top[-2]] + left[d:])
        d = len(right) // 2
        if d < len(right) - 1:
            fans.append([top[1]] + right[d:])
        fans.append([bot[-2]] + right[:d + 1] + [top[1]])
        top_left, top_right = len(top) - 2, 1
        bot_left, bot_right = 1, len(bot) - 2
        if len(top) < len(bot):
            delta = len(bot) - len(top)
            u = delta // 2
            bot_left, bot_right = 1 + u, len(bot) - 2 - (delta - u)
            if bot_left > 1:
                fans.append([top[-2]] + bot[1:bot_left + 1])
            if bot_right < len(bot) - 2:
                fans.append([top[1]] + bot[bot_right:len(bot) - 1])
        elif len(top) > len(bot):
            delta = len(top) - len(bot)
            u = delta // 2
            top_left, top_right = len(top) - 2 - u, 1 + delta - u
            if top_left < len(top) - 2:
                fans.append([bot[1]] + top[top_left:len(top) - 1])
            if top_right > 1:
                fans.append([bot[-2]] + top[1:top_right + 1])
        if top_left > top_right:
            strip = []
            for k, i in enumerate(range(top_left, top_right - 1, -1)):
                strip += [top[i], bot[bot_left + k]]
            tris = [strip[k:k + 3] for k in range(len(strip) - 2)]
            return _ccw(sum(([[f[0], f[k], f[k + 1]] for k in range(1, len(f) - 1)] for f in fans), []) + tris)
    return _ccw(sum(([[f[0], f[k], f[k + 1]] for k in range(1, len(f) - 1)] for f in fans), []))


def _ccw(tris):
    """The triangles turned counter-clockwise in (s, t), degenerate ones dropped."""
    out = []
    for a, b, c in tris:
        area = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
        if area > 0:
            out.append([a, b, c])
        elif area < 0:
            out.append([a, c, b])
    return out


def _evaluate(geo, attrs, spans_st, s, t, want_normals):
    """Positions, normals and attributes on the grid ``s x t`` of one patch, flattened
    with row index ``i * len(t) + j``."""
    kind, (s_knots, t_knots), (s_order, t_order), points = geo
    ss, ts = spans_st
    value, d_s, d_t = bs.surface(s_knots, s_order, t_knots, t_order, points, ss, ts, s, t, True)
    if value.shape[-1] == 4:
        w = value[..., 3:4]
        pos = value[..., :3] / w
        d_s = (d_s[..., :3] - pos * d_s[..., 3:4]) / w
        d_t = (d_t[..., :3] - pos * d_t[..., 3:4]) / w
    else:
        pos = value
    normals = _surface_normals(d_s, d_t).reshape(-1, 3) if want_normals else None
    grid_s, grid_t = (a.reshape(-1) for a in np.meshgrid(s, t, indexing="ij"))
    values = [(a[0], _attribute_points(a, grid_s, grid_t)) for a in attrs]
    return pos.reshape(-1, 3), normals, values


def _attribute_points(attr, s, t):
    """An attribute map (colour, normal, texture coordinates) at the points ``(s[k], t[k])``,
    each evaluated on the map's own knot spans: ``(N, c)``."""
    a_kind, (a_sk, a_tk), (a_so, a_to), a_pts = attr
    sp_s, sp_t = bs.spans(a_sk, a_so, a_pts.shape[0]), bs.spans(a_tk, a_to, a_pts.shape[1])
    span_s = np.array([_find_span(sp_s, x) for x in s], np.int64)
    span_t = np.array([_find_span(sp_t, y) for y in t], np.int64)
    out = np.empty((len(s), a_pts.shape[-1]))
    for i, j in sorted(set(zip(span_s.tolist(), span_t.tolist()))):
        k = (span_s == i) & (span_t == j)
        out[k] = bs.surface_points(a_sk, a_so, a_tk, a_to, a_pts, i, j, s[k], t[k])
    return out


def _grid(out, geo, attrs, spans_st, s, t, mode, want_normals):
    """An untrimmed patch's grid as glEvalMesh2 draws it."""
    ns, nt = len(s) - 1, len(t) - 1
    pos, normals, values = _evaluate(geo, attrs, spans_st, s, t, want_normals)
    at = lambda i, j: i * (nt + 1) + j          # noqa: E731
    if mode == GE.GLU_OUTLINE_POLYGON:
        # glEvalMesh2(GL_LINE): a line strip along s per t, then along t per s
        for j in range(nt + 1):
            out.primitive(gl.GL_LINE_STRIP, [at(i, j) for i in range(ns + 1)], pos, normals, values)
        for i in range(ns + 1):
            out.primitive(gl.GL_LINE_STRIP, [at(i, j) for j in range(nt + 1)], pos, normals, values)
        return
    if out.callbacks:
        # libGLU's untrimmed domain-distance mesh (OpenGLSurfaceEvaluator::mapmesh2f with
        # output_triangles): quad strips across the direction with more steps, one per
        # step of it; along t upwards when s has as many steps or more, else rows from
        # the top down, each east to west
        if ns >= nt:
            for i in range(ns):
                rows = []
                for j in range(nt, -1, -1):
                    rows += [at(i, j), at(i + 1, j)]
                out.primitive(gl.GL_QUAD_STRIP, rows, pos, normals, values)
        else:
            for j in range(nt):
                rows = []
                for i in range(ns, -1, -1):
                    rows += [at(i, j + 1), at(i, j)]
                out.primitive(gl.GL_QUAD_STRIP, rows, pos, normals, values)
        return
    # glEvalMesh2(GL_FILL): one triangle strip per row of the grid
    for j in range(nt):
        rows = []
        for i in range(ns + 1):
            rows += [at(i, j), at(i, j + 1)]
        out.primitive(gl.GL_TRIANGLE_STRIP, rows, pos, normals, values)


def _triangles(out, geo, attrs, spans_st, tri_st, mode, want_normals):
    """(s, t) triangles evaluated on the patch and drawn (outlined in GLU_OUTLINE_POLYGON)."""
    if not tri_st:
        return
    st = np.array(tri_st, np.float64).reshape(-1, 2)
    pos, normals, values = _evaluate_points(geo, attrs, spans_st, st, want_normals)
    if mode == GE.GLU_OUTLINE_POLYGON:
        for k in range(0, len(st), 3):
            out.primitive(gl.GL_LINE_LOOP, range(k, k + 3), pos, normals, values)
        return
    out.primitive(gl.GL_TRIANGLES, range(len(st)), pos, normals, values)


def _primitive_st(out, geo, attrs, spans_st, mode, st, want_normals):
    """One primitive of (s, t) vertices evaluated on the patch and sent."""
    if len(st) < 3:
        return
    st = np.array(st, np.float64).reshape(-1, 2)
    pos, normals, values = _evaluate_points(geo, attrs, spans_st, st, want_normals)
    out.primitive(mode, range(len(st)), pos, normals, values)


def _monotone(chain_a, chain_b, key, fans=False, key_b=None):
    """Triangulate the band between two straight chains (a patch side and a grid line;
    both run in increasing ``key`` and share their first and last vertices) as libGLU's
    slicer does: the vertices in ``key`` order, and each that changes chain fans to all
    the vertices since the last change. Returns counter-clockwise (s, t) triangles, or
    with ``fans`` the fans as libGLU sends them (apex first, then the others in sweep
    order, reversed where that runs clockwise)."""
    key_b = key if key_b is None else key_b
    order = sorted([(key(p), 0, p) for p in chain_a[1:-1]] + [(key_b(p), 1, p) for p in chain_b[1:-1]],
                   key=lambda e: e[0])
    tris = []
    if not order:
        return tris
    stack = [(chain_a[0], None), (order[0][2], order[0][1])]
    fan_list = []
    for _, side, p in order[1:] + [(None, None, chain_a[-1])]:
        if side is None or side != stack[-1][1]:
            for k in range(len(stack) - 1):
                tris.append((p, stack[k][0], stack[k + 1][0]))
            fan_list.append([p] + [q for q, _ in stack])
            stack = [stack[-1], (p, side)]
        else:
            stack.append((p, side))
    if fans:
        out = []
        for f in fan_list:
            area = _signed_area_2d(np.array(f, float))
            if area != 0:
                out.append(f if area > 0 else [f[0]] + f[:0:-1])
        return out
    return _ccw(tris)


def _rectangle(loops, box):
    """A single counter-clockwise axis-aligned rectangular loop inside ``box`` (the usual
    outer trim): ``(its box, the loop's points on each side)`` for :func:`_sliced_patch`,
    else None."""
    if len(loops) != 1:
        return None
    p = loops[0]
    (a0, b0), (a1, b1) = p.min(0), p.max(0)
    on_s = np.isclose(p[:, 0], a0) | np.isclose(p[:, 0], a1)
    on_t = np.isclose(p[:, 1], b0) | np.isclose(p[:, 1], b1)
    if not np.all(on_s | on_t) or a1 <= a0 or b1 <= b0:
        return None
    # every vertex on the box's edge is not enough: a diagonal edge can cut a corner off
    if not np.isclose(_signed_area_2d(p), (a1 - a0) * (b1 - b0), rtol=1e-9, atol=0.0):
        return None
    if a0 < box[0] or a1 > box[1] or b0 < box[2] or b1 > box[3]:
        return None
    side = lambda mask, k: sorted(set(float(x) for x in p[mask, k]))  # noqa: E731
    bottom = side(np.isclose(p[:, 1], b0), 0)
    top = side(np.isclose(p[:, 1], b1), 0)
    left = side(np.isclose(p[:, 0], a0), 1)
    right = side(np.isclose(p[:, 0], a1), 1)
    if min(len(bottom), len(top), len(left), len(right)) < 2:
        return None
    return (float(a0), float(a1), float(b0), float(b1)), (bottom, right, top, left)


def _signed_area_2d(p):
    return 0.5 * float(np.sum(p[:, 0] * np.roll(p[:, 1], -1) - np.roll(p[:, 0], -1) * p[:, 1]))


def _f32_lines(a, b, n):
    """The inner grid lines from ``a`` to ``b`` in ``n`` steps as libGLU reaches them, a
    float32 step added up: ``{line: float32 value}``."""
    f32 = np.float32
    step, x, out = (f32(b) - f32(a)) / f32(n), f32(a), {}
    for k in range(1, n):
        x = f32(x + step)
        out[a + (b - a) * k / n] = x
    return out


def _sliced_patch(sides, box, du=None, dv=None, cells=None, prims=False):
    """An untrimmed patch through libGLU's slicer: a grid of ``floor(range / du) + 2`` by
    ``floor(range / dv) + 1`` cells whose inner lines are kept, its cells drawn whole, and
    four bands between the grid's outer ring and the sampled sides, each triangulated as a
    monotone polygon (along s for the bottom and top, along t for the sides). With
    ``prims``: ``[(mode, vertices)]`` as libGLU's callbacks get them, the bands' fans
    and then one quad strip per grid column, up t, west to east."""
    s0, s1, t0, t1 = box
    if cells is not None:
        nu, nv = cells
    else:
        nu = int(math.floor((s1 - s0) / du + 1e-9)) + 2
        nv = int(math.floor((t1 - t0) / dv + 1e-9)) + 1
    us = [s0 + (s1 - s0) * k / nu for k in range(1, nu)]
    vs = [t0 + (t1 - t0) * k / nv for k in range(1, nv)]
    b_s, r_t, t_s, l_t = sides          # parameter values along each side, increasing
    bottom = [(x, t0) for x in b_s]
    top = [(x, t1) for x in t_s]
    left = [(s0, y) for y in l_t]
    right = [(s1, y) for y in r_t]
    # libGLU's sweep order: along s for the top and bottom bands, along t for the side
    # bands, its grid lines float32 sums of their step (where one ties with a side's
    # vertex, the side's first in the top and left bands, the grid's in the others)
    f32 = np.float32
    u32, v32 = _f32_lines(s0, s1, nu), _f32_lines(t0, t1, nv)
    side_s = lambda p: (f32(p[0]), 0)       # noqa: E731
    side_t = lambda p: (f32(p[1]), 0)       # noqa: E731
    late_s = lambda p: (f32(p[0]), 2)       # noqa: E731
    late_t = lambda p: (f32(p[1]), 2)       # noqa: E731
    grid_s = lambda p: (u32.get(p[0], f32(p[0])), 1)     # noqa: E731
    grid_t = lambda p: (v32.get(p[1], f32(p[1])), 1)     # noqa: E731
    bands = ((top, [top[0]] + [(u, vs[-1]) for u in us] + [top[-1]], side_s, grid_s),
             (bottom, [bottom[0]] + [(u, vs[0]) for u in us] + [bottom[-1]], late_s, grid_s),
             (left, [left[0]] + [(us[0], v) for v in vs] + [left[-1]], side_t, grid_t),
             (right, [right[0]] + [(us[-1], v) for v in vs] + [right[-1]], late_t, grid_t))
    if prims:
        out = [(gl.GL_TRIANGLE_FAN, f) for chain, line, key, key_b in bands
               for f in _monotone(chain, line, key, True, key_b)]
        # the grid as mapmesh2f strips it: columns up t, west to east, where it has as
        # many s lines as t lines or more, else rows from the top down, east to west
        if len(us) >= len(vs):
            for i in range(len(us) - 1):
                out.append((gl.GL_QUAD_STRIP, [p for v in vs for p in ((us[i], v), (us[i + 1], v))]))
        else:
            for j in range(len(vs) - 1, 0, -1):
                out.append((gl.GL_QUAD_STRIP, [p for u in us[::-1] for p in ((u, vs[j - 1]), (u, vs[j]))]))
        return out
    tris = []
    for chain, line, key, key_b in bands:
        tris += _monotone(chain, line, key, key_b=key_b)
    for j in range(len(vs) - 1):
        for i in range(len(us) - 1):
            # the diagonal of glEvalMesh2's strips: (s_i, t_j) to (s_i+1, t_j+1)
            a0, a1 = (us[i], vs[j + 1]), (us[i], vs[j])
            a2, a3 = (us[i + 1], vs[j + 1]), (us[i + 1], vs[j])
            tris += [[a0, a1, a2], [a2, a1, a3]]
    return tris


def _evaluate_points(geo, attrs, spans_st, st, want_normals):
    """Like :func:`_evaluate` at scattered (s, t) points of one patch: ``st`` is (N, 2)."""
    kind, (s_knots, t_knots), (s_order, t_order), points = geo
    st = np.asarray(st, np.float64).reshape(-1, 2)
    s, t = st[:, 0].copy(), st[:, 1].copy()
    value, d_s, d_t = bs.surface_points(s_knots, s_order, t_knots, t_order, points, *spans_st, s, t, True)
    if value.shape[-1] == 4:
        w = value[:, 3:4]
        pos = value[:, :3] / w
        d_s = (d_s[:, :3] - pos * d_s[:, 3:4]) / w
        d_t = (d_t[:, :3] - pos * d_t[:, 3:4]) / w
    else:
        pos = value
    nrm = _surface_normals(d_s, d_t) if want_normals else None
    return pos, nrm, [(a[0], _attribute_points(a, s, t)) for a in attrs]


def _outline_patch(nurb, out, geo, attrs, loops, s_spans, t_spans, want_normals):
    """GLU_OUTLINE_PATCH: the domain's edge (or the trim loops) as line strips on the surface."""
    kind, (s_knots, t_knots), (s_order, t_order), points = geo
    s0, s1 = s_spans[0][1], s_spans[-1][2]
    t0, t1 = t_spans[0][1], t_spans[-1][2]
    if not loops:
        n = 16 * max(len(s_spans), len(t_spans))
        a = np.linspace(0, 1, n + 1)
        edge = np.concatenate([np.stack([s0 + a * (s1 - s0), np.full_like(a, t0)], 1),
                               np.stack([np.full_like(a, s1), t0 + a * (t1 - t0)], 1)[1:],
                               np.stack([s1 - a * (s1 - s0), np.full_like(a, t1)], 1)[1:],
                               np.stack([np.full_like(a, s0), t1 - a * (t1 - t0)], 1)[1:]])
        loops = [edge]
    for loop in loops:
        closed = np.concatenate([loop, loop[:1]])
        pos = np.empty((len(closed), 3))
        for k, (x, y) in enumerate(closed):
            spans_st = (_find_span(s_spans, x), _find_span(t_spans, y))
            pos[k] = _evaluate(geo, [], spans_st, np.array([x]), np.array([y]), False)[0][0]
        out.primitive(gl.GL_LINE_STRIP, range(len(closed)), pos, None, [])


# --- the GLU calls ----------------------------------------------------------------------

def gluNewNurbsRenderer():
    """A new NURBS renderer with GLU's default properties."""
    return GLUnurbs()


def gluDeleteNurbsRenderer(nurb):
    _nurbs(nurb).state = None


def gluNurbsProperty(nurb, property, value):
    """Set a property (GLU_SAMPLING_TOLERANCE, GLU_PARAMETRIC_TOLERANCE, GLU_U_STEP,
    GLU_V_STEP, GLU_SAMPLING_METHOD, GLU_DISPLAY_MODE, GLU_CULLING, GLU_AUTO_LOAD_MATRIX,
    GLU_NURBS_MODE); an unknown property calls the error callback with GLU_INVALID_ENUM
    and a bad value with GLU_INVALID_VALUE, as libGLU does, changing nothing."""
    nurb = _nurbs(nurb)
    spec = _PROPERTIES.get(property)
    if spec is None:
        return nurb.error(GE.GLU_INVALID_ENUM - NURBS_ERROR_BASE)
    try:
        value = float(value)
    except (TypeError, ValueError):
        value = math.nan
    if not math.isfinite(value) or not spec[1](value):
        return nurb.error(GE.GLU_INVALID_VALUE - NURBS_ERROR_BASE)
    nurb.props[property] = value
    if property == GE.GLU_SAMPLING_METHOD and value in (GE.GLU_OBJECT_PATH_LENGTH,
                                                         GE.GLU_OBJECT_PARAMETRIC_ERROR):
        # libGLU's gluNurbsProperty: setautoloadmode(0) and setSamplingMatrixIdentity()
        nurb.props[GE.GLU_AUTO_LOAD_MATRIX] = 0.0
        nurb.identity_sampling = True
    elif property == GE.GLU_AUTO_LOAD_MATRIX and value:
        nurb.identity_sampling = False      # the GL matrices load at the next begin


def gluGetNurbsProperty(nurb, property, data=None):
    """A property's value as a float (``data``, an array of one float, is filled too when given)."""
    nurb = _nurbs(nurb)
    if property not in nurb.props:
        nurb.error(GE.GLU_INVALID_ENUM - NURBS_ERROR_BASE)
        return 0.0
    value = float(nurb.props[property])
    if data is not None:
        try:
            data[0] = value
        except (TypeError, IndexError):
            pass
    return value


def gluLoadSamplingMatrices(nurb, model, perspective, view):
    """The modelview and projection matrices (column-major 16 numbers, as glGet returns)
    and viewport used for sampling and culling while GLU_AUTO_LOAD_MATRIX is off."""
    from .gl.transforms import matrix_from_gl
    nurb = _nurbs(nurb)
    v = tuple(float(x) for x in np.asarray(view, np.float64).reshape(-1)[:4])
    if len(v) != 4:
        raise ValueError("gluLoadSamplingMatrices: the viewport needs 4 numbers")
    nurb.sampling = (matrix_from_gl(model), matrix_from_gl(perspective), v)
    nurb.identity_sampling = False


def gluNurbsCallback(nurb, which, CallBackFunc):
    """Set a callback: GLU_NURBS_ERROR always; the primitive callbacks (GLU_NURBS_BEGIN,
    VERTEX, NORMAL, COLOR, TEXTURE_COORD, END and their _DATA forms, which also get the
    gluNurbsCallbackData object) in GLU_NURBS_TESSELLATOR mode."""
    nurb = _nurbs(nurb)
    if which not in _CALLBACKS:
        raise ValueError(f"Don't have a registered callback type for {which!r}")
    if CallBackFunc is None:
        nurb.callbacks.pop(which, None)
    elif not callable(CallBackFunc):
        raise TypeError(f"Require a callable callback, got: {CallBackFunc!r}")
    else:
        nurb.callbacks[which] = CallBackFunc
    return CallBackFunc


def gluNurbsCallbackData(nurb, userData):
    """The object the _DATA callbacks get as their last argument."""
    _nurbs(nurb).user_data = userData


gluNurbsCallbackDataEXT = gluNurbsCallbackData


def gluBeginCurve(nurb):
    nurb = _nurbs(nurb)
    if nurb.state == "curve":
        return nurb.error(E_BGNCURVE_TWICE)
    nurb.state, nurb.maps, nurb.rejected = "curve", [], False


def gluEndCurve(nurb):
    nurb = _nurbs(nurb)
    if nurb.state != "curve":
        return nurb.error(E_ENDCURVE)
    nurb.state = None
    maps, nurb.maps = nurb.maps, []
    if maps:
        _render_curve(nurb, maps)
    elif nurb.rejected:
        nurb.error(E_NOTHING_DRAWN)


def gluNurbsCurve(nurb, knots, control, type):
    """A curve map (PyOpenGL's form: the order is ``len(knots) - len(control)``).

    ``control`` is ``(n, c)``: c = 3 for GL_MAP1_VERTEX_3, 4 for GL_MAP1_VERTEX_4
    (homogeneous), or an attribute map (GL_MAP1_NORMAL, GL_MAP1_COLOR_4,
    GL_MAP1_TEXTURE_COORD_1..4); inside gluBeginTrim, GLU_MAP1_TRIM_2 (s, t) or
    GLU_MAP1_TRIM_3 (s, t, w) make a trimming curve.
    """
    nurb = _nurbs(nurb)
    knots = _floats(knots, "knots").reshape(-1)
    control = _floats(control, "control points")
    if control.ndim != 2:
        raise ValueError(f"Need a 2-dimensional control array, got shape {control.shape}")
    order = len(knots) - len(control)
    if nurb.state == "trim":
        if type not in _TRIM_MAPS:
            return nurb.error(E_TRIM_TYPE)
    elif type in _TRIM_MAPS:
        return nurb.error(E_TRIM_TYPE)
    elif type not in _CURVE_MAPS:
        return nurb.error(E_TYPE)
    elif nurb.state != "curve":
        return nurb.error(E_GEOMETRY)
    size = {**_CURVE_MAPS, **_TRIM_MAPS}[type]
    if control.shape[1] < size:
        return nurb.error(E_GEOMETRY)
    err = _check_knots(nurb, knots, order, len(control))
    if err:
        nurb.rejected = True
        return nurb.error(err)
    points = control[:, :size]
    if nurb.state == "trim":
        # sampled at gluEndSurface, at the rate the surface gives (libGLU's decompose)
        nurb.trim.append(_TrimCurve(knots, order, points))
        return None
    nurb.maps.append((type, knots, order, points))


def gluBeginSurface(nurb):
    nurb = _nurbs(nurb)
    if nurb.state in ("surface", "trim"):
        return nurb.error(E_BGNSURFACE_TWICE)
    nurb.state, nurb.maps, nurb.trims, nurb.rejected = "surface", [], [], False


def gluEndSurface(nurb):
    nurb = _nurbs(nurb)
    if nurb.state == "trim":
        nurb.error(E_ENDSURFACE_IN_TRIM)
        if not nurb.trim:
            nurb.error(E_TRIM_MISSING)
        nurb.state = nurb.trim_parent
    if nurb.state != "surface":
        return nurb.error(E_ENDSURFACE)
    nurb.state = None
    maps, nurb.maps = nurb.maps, []
    if maps:
        _render_surface(nurb, maps)
    nurb.trims = []


def gluNurbsSurface(nurb, sKnots, tKnots, control, type):
    """A surface map (PyOpenGL's form: the orders are ``len(sKnots) - control.shape[0]``
    and ``len(tKnots) - control.shape[1]``); ``control`` is ``(n_s, n_t, c)``."""
    nurb = _nurbs(nurb)
    s_knots = _floats(sKnots, "sKnots").reshape(-1)
    t_knots = _floats(tKnots, "tKnots").reshape(-1)
    control = _floats(control, "control points")
    if control.ndim != 3:
        raise ValueError(f"Need a 3-dimensional control array, got shape {control.shape}")
    if type not in _SURFACE_MAPS:
        nurb.rejected = True
        return nurb.error(E_TYPE)
    if nurb.state != "surface" or control.shape[2] < _SURFACE_MAPS[type]:
        return nurb.error(E_GEOMETRY)
    s_order, t_order = len(s_knots) - control.shape[0], len(t_knots) - control.shape[1]
    for knots, order, count in ((s_knots, s_order, control.shape[0]), (t_knots, t_order, control.shape[1])):
        err = _check_knots(nurb, knots, order, count)
        if err:
            nurb.rejected = True
            return nurb.error(err)
    nurb.maps.append((type, (s_knots, t_knots), (s_order, t_order), control[..., :_SURFACE_MAPS[type]]))


def gluBeginTrim(nurb):
    nurb = _nurbs(nurb)
    if nurb.state == "trim":
        return nurb.error(E_BGNTRIM_TWICE)
    if nurb.state != "surface":
        # libGLU reports it and still takes the loop, to no surface
        nurb.error(E_BGNTRIM_OUTSIDE)
    nurb.trim_parent, nurb.state, nurb.trim = nurb.state, "trim", []


def gluEndTrim(nurb):
    nurb = _nurbs(nurb)
    if nurb.state != "trim":
        return nurb.error(E_ENDTRIM)
    nurb.state = nurb.trim_parent
    if not nurb.trim:
        nurb.error(E_TRIM_MISSING)
    elif nurb.state == "surface":
        nurb.trims.append(nurb.trim)
    nurb.trim = None


def gluPwlCurve(nurb, data, type):
    """A piecewise-linear trimming curve: ``data`` is ``(n, 2)`` (s, t) points for
    GLU_MAP1_TRIM_2 or ``(n, 3)`` (s, t, w) for GLU_MAP1_TRIM_3; only inside gluBeginTrim."""
    nurb = _nurbs(nurb)
    if type not in _TRIM_MAPS:
        raise ValueError(f"Unrecognised type constant: {type}")
    size = _TRIM_MAPS[type]
    pts = _floats(data, "data").reshape(-1)
    pts = pts[:len(pts) // size * size].reshape(-1, size)
    if nurb.state != "trim":
        return nurb.error(E_PWL_OUTSIDE)
    nurb.trim.append(pts[:, :2] / pts[:, 2:3] if size == 3 else pts)
