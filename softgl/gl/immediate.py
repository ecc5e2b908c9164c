"""Immediate mode: glBegin/glEnd, glVertex, the current attributes (colour, normal, texture
coordinates, secondary colour, fog coordinate) in every type form, and glRect (GL 2.1
sections 2.6-2.7, 2.10).

A glBegin/glEnd pair becomes one :class:`softgl.core.pipeline.DrawCall`: glEnd queues it
to be merged with the draws that follow (:meth:`Context.queue`), or draws it now through
:func:`_draw`, which the client arrays (:mod:`.client_arrays`) draw through too.
"""
import numpy as np

from ..core.pipeline import DrawCall
from . import _enums as E
from . import dispatch
from .context import CURRENT, MAX_TEXTURE_UNITS, current
from .dispatch import glfunc, invalid_enum, invalid_operation

_CUR = CURRENT
PRIMITIVES = {E.GL_POINTS, E.GL_LINES, E.GL_LINE_LOOP, E.GL_LINE_STRIP, E.GL_TRIANGLES,
              E.GL_TRIANGLE_STRIP, E.GL_TRIANGLE_FAN, E.GL_QUADS, E.GL_QUAD_STRIP, E.GL_POLYGON}


def _rows(values, width):
    """An immediate-mode attribute buffer (a flat list, ``width`` floats per vertex) as an
    ``(n, width) float64`` array."""
    return np.array(values, np.float64).reshape(-1, width)


def _per_vertex(buffer, value):
    """The rows the draw call gets for one attribute: the buffer, or the one value every vertex had."""
    return np.array([value], np.float64) if buffer is None else _rows(buffer, len(value))


DEFAULT_SECONDARY = (0.0, 0.0, 0.0, 1.0)
DEFAULT_TEXCOORD = (0.0, 0.0, 0.0, 1.0)


def _optional_rows(buffer, value, default):
    """:func:`_per_vertex` for an attribute most draws leave at its default: None then
    (the core's default), so those draws carry and merge nothing more."""
    if buffer is None and tuple(value) == default:
        return None
    return _per_vertex(buffer, value)


# Inside glBegin/glEnd, a vertex attribute gets a per-vertex buffer only once it changes:
# until then every vertex has the value it had at glBegin. The _start_* functions start
# a buffer, filled with the value before the change for the vertices so far.

def _start_normal(c):
    if c.prim_mode is not None and c.v_normal is None:
        c.v_normal = list(c.normal) * (len(c.v_pos) // 4)


def _start_color(c):
    if c.prim_mode is not None and c.v_color is None:
        c.v_color = list(c.color) * (len(c.v_pos) // 4)


def _start_texcoord(c, unit):
    if c.prim_mode is not None and c.v_tex[unit] is None:
        c.v_tex[unit] = list(c.texcoord[unit]) * (len(c.v_pos) // 4)
        c.v_rare = True


def _draw(c, mode, positions, normals, colors, texcoords, material_index=None, materials=None, elements=None,
          edge_flags=None, extra=(None, None), generic=None):
    """``extra``: the secondary colours and fog coordinates (:func:`_extra_attributes`);
    ``generic``: GL 2.0's generic attributes by location, (N, 4) rows each."""
    n = len(positions)
    if material_index is None:
        material_index = np.zeros(n, np.int32)
    c.submit(DrawCall(mode=mode, positions=positions, normals=normals, colors=colors,
                      material_index=material_index, elements=elements, texcoords=texcoords,
                      edge_flags=edge_flags, secondary_colors=extra[0], fog_coords=extra[1], generic=generic),
             materials)


# --- glBegin / glEnd ---------------------------------------------------------------

@glfunc(queues=True)
def glBegin(c, mode):
    if mode not in PRIMITIVES:
        return invalid_enum(c)
    c.prim_mode = mode
    c.v_pos, c.v_normal, c.v_color = [], None, None
    c.v_tex = [None] * MAX_TEXTURE_UNITS
    c.v_mat = None
    c.v_edge = None
    c.v_secondary = c.v_fog = None
    c.v_generic = None
    c.v_rare = False
    c.materials_in_begin = None


@glfunc(inside_begin=True, queues=True)
def glEnd(c):
    if c.prim_mode is None:
        return invalid_operation(c)
    mode, c.prim_mode = c.prim_mode, None
    n = len(c.v_pos) // 4
    if n == 0:
        return
    if c.fbo_incomplete and c.render_mode == E.GL_RENDER:
        # Mesa refuses the glBegin; as the draw is queued here, its error is set now
        return c.set_error(E.GL_INVALID_FRAMEBUFFER_OPERATION)
    pos = _rows(c.v_pos, 4)
    materials = mat_idx = None
    if c.materials_in_begin is not None:
        materials = np.array(c.materials_in_begin)
        mat_idx = np.array(c.v_mat, np.int32)
        c.materials_in_begin = None
    # units past the last with coordinates other than the default (0, 0, 0, 1) are left out:
    # the core gives a missing unit that default, and has fewer columns to merge
    units = len(c.v_tex)
    while units and c.v_tex[units - 1] is None and tuple(c.texcoord[units - 1]) == DEFAULT_TEXCOORD:
        units -= 1
    tex = [_per_vertex(c.v_tex[u], c.texcoord[u]) for u in range(units)]
    normals, colors = _per_vertex(c.v_normal, c.normal), _per_vertex(c.v_color, c.color)
    if c.v_edge is not None:
        edges = np.array(c.v_edge, np.uint8)
    else:
        edges = None if c.edge_flag else np.zeros(n, np.uint8)
    c.v_edge = None
    extra = (_optional_rows(c.v_secondary, c.secondary_color, DEFAULT_SECONDARY),
             _optional_rows(c.v_fog, (c.fog_coord,), (0.0,)))
    if c.v_generic:
        # GL 2.0's generic attributes given per vertex (a GLSL program's): drawn now, not merged
        generic = {loc: _generic_rows(rows, c.generic_current[loc]) for loc, rows in c.v_generic.items()}
        c.v_generic = None
        if c.pending:
            c.flush()
        c.submit(DrawCall(mode=mode, positions=pos, normals=normals, colors=colors,
                          material_index=np.zeros(n, np.int32) if mat_idx is None else mat_idx, texcoords=tex,
                          edge_flags=edges, secondary_colors=extra[0], fog_coords=extra[1], generic=generic),
                 materials)
        return
    if materials is None and E.GL_COLOR_MATERIAL not in c.enabled:
        # nothing here changes state: the draw can wait to be merged with the next ones
        c.queue(DrawCall(mode=mode, positions=pos, normals=normals, colors=colors,
                         material_index=np.zeros(n, np.int32), texcoords=tex, edge_flags=edges,
                         secondary_colors=extra[0], fog_coords=extra[1]))
        return
    if c.pending:
        c.flush()    # the queued draws came first
    _draw(c, mode, pos, normals, colors, tex, mat_idx, materials, edge_flags=edges, extra=extra)


def _generic_rows(rows, last):
    """A generic attribute's per-vertex rows as an ``(N, 4)`` array."""
    return np.array(rows, np.float64).reshape(-1, 4)


def _emit(c, p):
    """Append one vertex with the current attributes (the glVertex hot path)."""
    if c.compiling is not None and dispatch.record(c, glVertex4f, p):     # tested first: the hot path makes no call
        return
    if c.prim_mode is None:
        return  # glVertex outside glBegin/glEnd: undefined in GL, ignored here as in Mesa
    c.v_pos += p
    if c.v_normal is not None:
        c.v_normal += c.normal
    if c.v_color is not None:
        c.v_color += c.color
    if c.v_rare:
        _emit_rare(c)


def _emit_rare(c):
    """The per-vertex buffers that only some glBegin/glEnd pairs start (``c.v_rare``)."""
    if c.v_secondary is not None:
        c.v_secondary += c.secondary_color
    if c.v_fog is not None:
        c.v_fog.append(c.fog_coord)
    tex = c.v_tex
    if tex[0] is not None:
        tex[0] += c.texcoord[0]
    if c.multitex:
        for u in range(1, MAX_TEXTURE_UNITS):
            if tex[u] is not None:
                tex[u] += c.texcoord[u]
    if c.v_mat is not None:
        c.v_mat.append(len(c.materials_in_begin) - 1)
    if c.v_edge is not None:
        c.v_edge.append(c.edge_flag)
    if c.v_generic:
        for loc, rows in c.v_generic.items():
            rows.append(c.generic_current[loc])


def glVertex2f(x, y):
    _emit(_CUR.ctx or current(), (x, y, 0.0, 1.0))


def glVertex3f(x, y, z):
    c = _CUR.ctx
    if c is not None and c.prim_mode is not None and c.compiling is None and not c.v_rare:
        # _emit's common case written out: the course's sphere makes 100k of these a frame.
        # Extended through locals: ``c.v_pos += ...`` would store the attribute back each time
        buf = c.v_pos
        buf += (x, y, z, 1.0)
        buf = c.v_normal
        if buf is not None:
            buf += c.normal
        buf = c.v_color
        if buf is not None:
            buf += c.color
        return
    _emit(c or current(), (x, y, z, 1.0))


def glVertex4f(x, y, z, w):
    _emit(_CUR.ctx or current(), (x, y, z, w))


def glVertex2fv(v):
    glVertex2f(v[0], v[1])


def glVertex3fv(v):
    glVertex3f(v[0], v[1], v[2])


def glVertex4fv(v):
    glVertex4f(v[0], v[1], v[2], v[3])


# --- current attributes ------------------------------------------------------------

def _attr(setter):
    """Run ``setter(ctx)`` now, and record it in a display list being compiled."""
    c = _CUR.ctx or current()
    if not dispatch.record(c, _attr, (setter,)):
        setter(c)


def _set_color(r, g, b, a):
    def s(c):
        _start_color(c)
        c.color = (r, g, b, a)
    _attr(s)


def glColor3f(r, g, b):
    c = _CUR.ctx
    if c is not None and c.compiling is None:
        if c.v_color is None:
            _start_color(c)
        c.color = (r, g, b, 1.0)
    else:
        _set_color(r, g, b, 1.0)


def glColor4f(r, g, b, a):
    c = _CUR.ctx
    if c is not None and c.compiling is None:
        if c.v_color is None:
            _start_color(c)
        c.color = (r, g, b, a)
    else:
        _set_color(r, g, b, a)


def _set_normal(x, y, z):
    def s(c):
        _start_normal(c)
        c.normal = (x, y, z)
    _attr(s)


def glNormal3f(x, y, z):
    c = _CUR.ctx
    if c is not None and c.compiling is None:
        if c.v_normal is None:
            _start_normal(c)
        c.normal = (x, y, z)
    else:
        _set_normal(x, y, z)     # apart: a closure here would make x, y and z cells on every call


def _set_texcoord(unit, s_, t, r, q):
    def s(c):
        _start_texcoord(c, unit)
        c.texcoord = c.texcoord[:unit] + [(s_, t, r, q)] + c.texcoord[unit + 1:]
        if unit:
            c.multitex = True
    _attr(s)


def glTexCoord1f(s):
    _set_texcoord(0, s, 0.0, 0.0, 1.0)


def glTexCoord2f(s, t):
    c = _CUR.ctx
    if c is not None and c.compiling is None:
        if c.v_tex[0] is None:
            _start_texcoord(c, 0)
        c.texcoord[0] = (s, t, 0.0, 1.0)
    else:
        _set_texcoord(0, s, t, 0.0, 1.0)


def glTexCoord3f(s, t, r):
    _set_texcoord(0, s, t, r, 1.0)


def glTexCoord4f(s, t, r, q):
    _set_texcoord(0, s, t, r, q)


def _multi(target, coords):
    # Mesa takes the unit from the target's low three bits and sets no error (GL 2.1 gives none
    # for a bad target either); a unit beyond softgl's is dropped
    u = int(target) & 7
    if u >= MAX_TEXTURE_UNITS:
        return None
    full = (tuple(coords) + (0.0, 0.0, 0.0))[:3] + (1.0,) if len(coords) < 4 else tuple(coords[:4])
    _set_texcoord(u, *full)


def glMultiTexCoord1f(target, s):
    _multi(target, (s,))


def glMultiTexCoord2f(target, s, t):
    _multi(target, (s, t))


def glMultiTexCoord3f(target, s, t, r):
    _multi(target, (s, t, r))


def glMultiTexCoord4f(target, s, t, r, q):
    _multi(target, (s, t, r, q))


# --- secondary colour and fog coordinate (GL 1.4) ----------------------------------

def _set_secondary(r, g, b):
    def s(c):
        if c.prim_mode is not None and c.v_secondary is None:
            c.v_secondary = list(c.secondary_color) * (len(c.v_pos) // 4)
            c.v_rare = True
        c.secondary_color = (float(r), float(g), float(b), 1.0)
    _attr(s)


def glSecondaryColor3f(r, g, b):
    """The current secondary colour, which the colour sum adds after texturing when lighting
    is off and GL_COLOR_SUM is on (GL 2.1 section 3.9); kept unclamped, as Mesa does."""
    _set_secondary(r, g, b)


def glFogCoordf(coord):
    """The current fog coordinate, the fog distance under GL_FOG_COORD_SRC = GL_FOG_COORD."""
    def s(c):
        if c.prim_mode is not None and c.v_fog is None:
            c.v_fog = [c.fog_coord] * (len(c.v_pos) // 4)
            c.v_rare = True
        c.fog_coord = float(coord)
    _attr(s)


glFogCoordd = glFogCoordf
glFogCoordfv = glFogCoorddv = lambda v: glFogCoordf(tuple(v)[0])


# Integer and normalised forms: GL 2.1 table 2.9 conversions
_NORM = {
    "ub": lambda v: v / 255.0, "b": lambda v: (2 * v + 1) / 255.0, "us": lambda v: v / 65535.0,
    "s": lambda v: (2 * v + 1) / 65535.0, "ui": lambda v: v / 4294967295.0, "i": lambda v: (2 * v + 1) / 4294967295.0,
}


def _define_variants(ns):
    """Every type suffix (d, i, s, b, ub, ...) and vector (v) form of the attribute calls."""
    base = {
        "glVertex2": (glVertex2f, 2), "glVertex3": (glVertex3f, 3), "glVertex4": (glVertex4f, 4),
        "glTexCoord1": (glTexCoord1f, 1), "glTexCoord2": (glTexCoord2f, 2),
        "glTexCoord3": (glTexCoord3f, 3), "glTexCoord4": (glTexCoord4f, 4),
    }
    for name, (f, n) in base.items():
        for suf in ("d", "i", "s"):
            ns[name + suf] = f
            ns[name + suf + "v"] = (lambda f: lambda v: f(*tuple(v)))(f)
        ns[name + "fv"] = (lambda f: lambda v: f(*tuple(v)))(f)
    for n in (1, 2, 3, 4):
        f = ns[f"glMultiTexCoord{n}f"]
        for suf in ("f", "d", "i", "s"):
            ns[f"glMultiTexCoord{n}{suf}"] = f
            ns[f"glMultiTexCoord{n}{suf}v"] = (lambda f: lambda target, v: f(target, *tuple(v)))(f)
    for suf in ("d",):
        ns["glColor3" + suf], ns["glColor4" + suf], ns["glNormal3" + suf] = glColor3f, glColor4f, glNormal3f
    for suf in ("f", "d"):
        ns["glColor3" + suf + "v"] = lambda v: glColor3f(v[0], v[1], v[2])
        ns["glColor4" + suf + "v"] = lambda v: glColor4f(v[0], v[1], v[2], v[3])
        ns["glNormal3" + suf + "v"] = lambda v: glNormal3f(v[0], v[1], v[2])
    ns["glSecondaryColor3d"] = glSecondaryColor3f
    for suf in ("f", "d"):
        ns["glSecondaryColor3" + suf + "v"] = lambda v: glSecondaryColor3f(v[0], v[1], v[2])
    for suf, conv in _NORM.items():
        ns["glSecondaryColor3" + suf] = (lambda cv: lambda r, g, b: glSecondaryColor3f(cv(r), cv(g), cv(b)))(conv)
        ns["glSecondaryColor3" + suf + "v"] = (lambda cv: lambda v: glSecondaryColor3f(cv(v[0]), cv(v[1]),
                                                                                     cv(v[2])))(conv)
    for suf, conv in _NORM.items():
        ns["glColor3" + suf] = (lambda cv: lambda r, g, b: glColor3f(cv(r), cv(g), cv(b)))(conv)
        ns["glColor4" + suf] = (lambda cv: lambda r, g, b, a: glColor4f(cv(r), cv(g), cv(b), cv(a)))(conv)
        ns["glColor3" + suf + "v"] = (lambda cv: lambda v: glColor3f(cv(v[0]), cv(v[1]), cv(v[2])))(conv)
        ns["glColor4" + suf + "v"] = (lambda cv: lambda v: glColor4f(cv(v[0]), cv(v[1]), cv(v[2]), cv(v[3])))(conv)
        if suf in ("b", "s", "i"):
            ns["glNormal3" + suf] = (lambda cv: lambda x, y, z: glNormal3f(cv(x), cv(y), cv(z)))(conv)
            ns["glNormal3" + suf + "v"] = (lambda cv: lambda v: glNormal3f(cv(v[0]), cv(v[1]), cv(v[2])))(conv)


_define_variants(globals())


# --- glRect -------------------------------------------------------------------------

def glRectf(x1, y1, x2, y2):
    """A filled rectangle in the z = 0 plane: glBegin(GL_POLYGON) with its four corners,
    counter-clockwise when x1 < x2 and y1 < y2 (GL 2.1 section 2.10). Inside glBegin/glEnd
    it is GL_INVALID_OPERATION, as glBegin there is."""
    c = _CUR.ctx or current()
    if c.prim_mode is not None and c.compiling is None:
        return invalid_operation(c)
    glBegin(E.GL_POLYGON)
    glVertex2f(x1, y1)
    glVertex2f(x2, y1)
    glVertex2f(x2, y2)
    glVertex2f(x1, y2)
    glEnd()


def glRectfv(v1, v2):
    glRectf(v1[0], v1[1], v2[0], v2[1])


glRectd = glRecti = glRects = glRectf
glRectdv = glRectiv = glRectsv = glRectfv
