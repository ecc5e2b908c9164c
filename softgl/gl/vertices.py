"""Vertex specification: glBegin/glEnd, current attributes, client arrays, draw calls, display lists.

Immediate mode, vertex arrays and display lists all end in a
:class:`softgl.core.pipeline.DrawCall` handed to the context: :func:`_draw` draws it now,
glEnd queues it to be merged with the draws that follow (:meth:`Context.queue`).
"""
import numpy as np

from ..core.pipeline import DrawCall
from . import _enums as E
from .context import CURRENT, MAX_TEXTURE_UNITS, current
from .dispatch import glfunc, invalid_enum, invalid_value, invalid_operation
from .buffers import BufferOffset, bound, offset_of, source
from .queries import EXTRA_STATE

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


def _draw(c, mode, positions, normals, colors, texcoords, material_index=None, materials=None, elements=None,
          edge_flags=None, extra=(None, None)):
    """``extra``: the secondary colours and fog coordinates (:func:`_extra_attributes`)."""
    n = len(positions)
    if material_index is None:
        material_index = np.zeros(n, np.int32)
    c.submit(DrawCall(mode=mode, positions=positions, normals=normals, colors=colors,
                      material_index=material_index, elements=elements, texcoords=texcoords,
                      edge_flags=edge_flags, secondary_colors=extra[0], fog_coords=extra[1]), materials)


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
    c.materials_in_begin = None


@glfunc(inside_begin=True, queues=True)
def glEnd(c):
    if c.prim_mode is None:
        return invalid_operation(c)
    mode, c.prim_mode = c.prim_mode, None
    n = len(c.v_pos) // 4
    if n == 0:
        return
    pos = _rows(c.v_pos, 4)
    materials = mat_idx = None
    if c.materials_in_begin is not None:
        materials = np.array(c.materials_in_begin)
        mat_idx = np.array(c.v_mat, np.int32)
        c.materials_in_begin = None
    tex = [_per_vertex(t, c.texcoord[u]) for u, t in enumerate(c.v_tex)]
    normals, colors = _per_vertex(c.v_normal, c.normal), _per_vertex(c.v_color, c.color)
    if c.v_edge is not None:
        edges = np.array(c.v_edge, np.uint8)
    else:
        edges = None if c.edge_flag else np.zeros(n, np.uint8)
    c.v_edge = None
    extra = (_optional_rows(c.v_secondary, c.secondary_color, DEFAULT_SECONDARY),
             _optional_rows(c.v_fog, (c.fog_coord,), (0.0,)))
    if materials is None and E.GL_COLOR_MATERIAL not in c.enabled:
        # nothing here changes state: the draw can wait to be merged with the next ones
        c.queue(DrawCall(mode=mode, positions=pos, normals=normals, colors=colors,
                         material_index=np.zeros(n, np.int32), texcoords=tex, edge_flags=edges,
                         secondary_colors=extra[0], fog_coords=extra[1]))
        return
    if c.pending:
        c.flush()    # the queued draws came first
    _draw(c, mode, pos, normals, colors, tex, mat_idx, materials, edge_flags=edges, extra=extra)


def _emit(c, p):
    """Append one vertex with the current attributes (the glVertex hot path)."""
    if c.compiling is not None:
        c.compiling.append((_replay_vertex, (p,)))
        if c.compile_mode == E.GL_COMPILE:
            return
    if c.prim_mode is None:
        return  # glVertex outside glBegin/glEnd: undefined in GL, ignored here as in Mesa
    c.v_pos += p
    if c.v_normal is not None:
        c.v_normal += c.normal
    if c.v_color is not None:
        c.v_color += c.color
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


def _replay_vertex(p):
    c = _CUR.ctx
    compiling, c.compiling = c.compiling, None
    try:
        _emit(c, p)
    finally:
        c.compiling = compiling


def glVertex2f(x, y):
    _emit(_CUR.ctx or current(), (x, y, 0.0, 1.0))


def glVertex3f(x, y, z):
    _emit(_CUR.ctx or current(), (x, y, z, 1.0))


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
    if c.compiling is not None:
        c.compiling.append((_replay_attr, (setter,)))
        if c.compile_mode == E.GL_COMPILE:
            return
    setter(c)


def _replay_attr(setter):
    setter(_CUR.ctx)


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


def glNormal3f(x, y, z):
    c = _CUR.ctx
    if c is not None and c.compiling is None:
        if c.v_normal is None:
            _start_normal(c)
        c.normal = (x, y, z)
    else:
        def s(c):
            _start_normal(c)
            c.normal = (x, y, z)
        _attr(s)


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


def _unit_of(target):
    u = int(target) - E.GL_TEXTURE0
    return u if 0 <= u < MAX_TEXTURE_UNITS else None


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


# Integer and normalised forms: GL 2.1 table 2.9 conversions
# --- secondary colour and fog coordinate (GL 1.4) ----------------------------------

def _set_secondary(r, g, b):
    def s(c):
        if c.prim_mode is not None and c.v_secondary is None:
            c.v_secondary = list(c.secondary_color) * (len(c.v_pos) // 4)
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
        c.fog_coord = float(coord)
    _attr(s)


glFogCoordd = glFogCoordf
glFogCoordfv = glFogCoorddv = lambda v: glFogCoordf(tuple(v)[0])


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


# --- client arrays -----------------------------------------------------------------

ARRAY_KINDS = {E.GL_VERTEX_ARRAY: "vertex", E.GL_NORMAL_ARRAY: "normal", E.GL_COLOR_ARRAY: "color",
               E.GL_TEXTURE_COORD_ARRAY: "texcoord", E.GL_EDGE_FLAG_ARRAY: "edgeflag",
               E.GL_INDEX_ARRAY: "index", E.GL_SECONDARY_COLOR_ARRAY: "secondary", E.GL_FOG_COORD_ARRAY: "fog"}
GL_TYPES = {E.GL_BYTE: np.int8, E.GL_UNSIGNED_BYTE: np.uint8, E.GL_SHORT: np.int16,
            E.GL_UNSIGNED_SHORT: np.uint16, E.GL_INT: np.int32, E.GL_UNSIGNED_INT: np.uint32,
            E.GL_FLOAT: np.float32, E.GL_DOUBLE: np.float64}


def _array_key(c, kind):
    return ("texcoord", c.client_active_texture) if kind == "texcoord" else kind


@glfunc(listable=False)
def glEnableClientState(c, cap):
    kind = ARRAY_KINDS.get(cap)
    if kind is None:
        return invalid_enum(c)
    c.client_state.add(_array_key(c, kind))


@glfunc(listable=False)
def glDisableClientState(c, cap):
    kind = ARRAY_KINDS.get(cap)
    if kind is None:
        return invalid_enum(c)
    c.client_state.discard(_array_key(c, kind))


@glfunc(listable=False)
def glClientActiveTexture(c, texture):
    u = _unit_of(texture)
    if u is None:
        return invalid_enum(c)
    c.client_active_texture = u


def _set_pointer(c, key, size, gltype, stride, data, sizes, types):
    if stride < 0:                  # Mesa's order: the stride, the type, then the size
        return invalid_value(c)
    if gltype not in types:
        return invalid_enum(c)
    if size not in sizes:
        return invalid_value(c)
    # with a buffer bound to GL_ARRAY_BUFFER the pointer is an offset into it
    c.pointers[key] = (size, gltype, int(stride), source(c, E.GL_ARRAY_BUFFER, data))


_FLOATS_INTS = (E.GL_SHORT, E.GL_INT, E.GL_FLOAT, E.GL_DOUBLE)


@glfunc(listable=False)
def glVertexPointer(c, size, type, stride, pointer):
    _set_pointer(c, "vertex", size, type, stride, pointer, (2, 3, 4), _FLOATS_INTS)


@glfunc(listable=False)
def glNormalPointer(c, type, stride, pointer):
    _set_pointer(c, "normal", 3, type, stride, pointer, (3,), (E.GL_BYTE,) + _FLOATS_INTS)


@glfunc(listable=False)
def glColorPointer(c, size, type, stride, pointer):
    _set_pointer(c, "color", size, type, stride, pointer, (3, 4), tuple(GL_TYPES))


@glfunc(listable=False)
def glTexCoordPointer(c, size, type, stride, pointer):
    _set_pointer(c, ("texcoord", c.client_active_texture), size, type, stride, pointer, (1, 2, 3, 4), _FLOATS_INTS)


@glfunc(listable=False)
def glIndexPointer(c, type, stride, pointer):
    """The colour-index array: kept as client state; an RGBA context draws without it, as Mesa's does."""
    _set_pointer(c, "index", 1, type, stride, pointer, (1,), (E.GL_UNSIGNED_BYTE,) + _FLOATS_INTS)


@glfunc(listable=False)
def glSecondaryColorPointer(c, size, type, stride, pointer):
    """Per-vertex secondary colours; 3 components (or 4, as Mesa also takes), any colour type."""
    _set_pointer(c, "secondary", size, type, stride, pointer, (3, 4), tuple(GL_TYPES))


@glfunc(listable=False)
def glFogCoordPointer(c, type, stride, pointer):
    _set_pointer(c, "fog", 1, type, stride, pointer, (1,), (E.GL_FLOAT, E.GL_DOUBLE))



# GL 2.1 tables 6.6-6.8: each array's query names, whether it has a size query, and its
# initial size and type (the edge-flag array has no type query)
ARRAY_QUERIES = {
    "vertex": ("VERTEX", True, 4, E.GL_FLOAT), "normal": ("NORMAL", False, 3, E.GL_FLOAT),
    "color": ("COLOR", True, 4, E.GL_FLOAT), "texcoord": ("TEXTURE_COORD", True, 4, E.GL_FLOAT),
    "index": ("INDEX", False, 1, E.GL_FLOAT), "secondary": ("SECONDARY_COLOR", True, 3, E.GL_FLOAT),
    "fog": ("FOG_COORD", False, 1, E.GL_FLOAT), "edgeflag": ("EDGE_FLAG", False, 1, None),
}
ARRAY_STATE = {}
for _kind, (_name, _sized, _size, _type) in ARRAY_QUERIES.items():
    ARRAY_STATE[getattr(E, f"GL_{_name}_ARRAY_STRIDE")] = (_kind, 2)
    if _sized:
        ARRAY_STATE[getattr(E, f"GL_{_name}_ARRAY_SIZE")] = (_kind, 0)
    if _type is not None:
        ARRAY_STATE[getattr(E, f"GL_{_name}_ARRAY_TYPE")] = (_kind, 1)


def array_state_values(c, pname):
    """glGet of a client array's enable, size, type or stride (the client active texture
    unit's for the texture-coordinate array), or None for other names."""
    if pname in ARRAY_KINDS:
        return (_array_key(c, ARRAY_KINDS[pname]) in c.client_state,)
    if pname not in ARRAY_STATE:
        return None
    kind, field = ARRAY_STATE[pname]
    _, _, size, gltype = ARRAY_QUERIES[kind]
    spec = c.pointers.get(_array_key(c, kind)) or (size, gltype, 0)
    return (spec[field],)


EXTRA_STATE.append(array_state_values)


def _read_array(c, key, count_needed):
    """The rows of an enabled client array as float64 ``(rows, size)``, or None if disabled."""
    if key not in c.client_state or key not in c.pointers:
        return None
    size, gltype, stride, data = c.pointers[key]
    dtype = np.dtype(GL_TYPES[gltype])
    if isinstance(data, (BufferOffset, bytes, bytearray, memoryview)):
        raw = data.bytes() if isinstance(data, BufferOffset) else np.frombuffer(data, np.uint8)
        flat = raw[:len(raw) - len(raw) % dtype.itemsize].view(dtype)
    else:
        flat = np.ascontiguousarray(np.asarray(data, dtype=dtype)).reshape(-1)
    stride = stride or size * dtype.itemsize
    element = size * dtype.itemsize
    rows = (flat.nbytes - element) // stride + 1 if flat.nbytes >= element else 0
    if rows < count_needed and isinstance(data, BufferOffset):
        # past a buffer's end llvmpipe reads zeros (robust buffer access), and so does softgl
        nbytes = (count_needed - 1) * stride + element
        padded = np.zeros(nbytes + (-nbytes) % dtype.itemsize, np.uint8)
        raw = data.bytes()[:len(padded)]
        padded[:len(raw)] = raw
        flat, rows = padded.view(dtype), count_needed
    if rows < count_needed:
        raise ValueError(f"client array '{key}' has {rows} elements, the draw needs {count_needed}")
    if stride % dtype.itemsize == 0:
        out = np.lib.stride_tricks.as_strided(flat, (count_needed, size), (stride, dtype.itemsize))
    else:
        # a stride that is no multiple of the value size: each element's bytes, copied out
        raw = np.lib.stride_tricks.as_strided(flat.view(np.uint8), (count_needed, element), (stride, 1))
        out = np.ascontiguousarray(raw).view(dtype)
    if key in ("color", "secondary") and gltype not in (E.GL_FLOAT, E.GL_DOUBLE):
        return out / float(np.iinfo(dtype).max)
    if key == "normal" and gltype in (E.GL_BYTE, E.GL_SHORT, E.GL_INT):
        return (2 * out.astype(np.float64) + 1) / float(2 ** (8 * dtype.itemsize) - 1)
    if dtype in (np.float32, np.float64) and out.flags.c_contiguous:
        return out   # the core reads float32 and float64 arrays as they are
    return np.ascontiguousarray(out, np.float64)


def _expand(rows, width, fill):
    """Pad ``(n, k)`` rows to ``width`` columns with GL's defaults (``fill``)."""
    if rows.shape[1] == width:
        return rows
    out = np.tile(np.asarray(fill, np.float64), (len(rows), 1))
    out[:, :rows.shape[1]] = rows
    return out


def _gather_arrays(c, n):
    """Positions, normals, colours and texcoords for vertices 0..n-1 from the client arrays."""
    pos = _read_array(c, "vertex", n)
    if pos is None:
        return None
    if pos.shape[1] == 2:
        pos = _expand(pos, 3, (0.0, 0.0, 0.0))
    # a disabled array gives every vertex the current value: one row, broadcast by the core
    nrm = _read_array(c, "normal", n)
    nrm = np.array([c.normal], np.float64) if nrm is None else nrm
    col = _read_array(c, "color", n)
    col = np.array([c.color], np.float64) if col is None else _expand(col, 4, (0, 0, 0, 1.0))
    tex = []
    for u in range(MAX_TEXTURE_UNITS):
        t = _read_array(c, ("texcoord", u), n)
        tex.append(np.array([c.texcoord[u]], np.float64) if t is None else _expand(t, 4, (0.0, 0.0, 0.0, 1.0)))
    return pos, nrm, col, tex


def _extra_attributes(c, n):
    """Secondary colours ``(n or 1, 4)`` and fog coordinates ``(n or 1, 1)`` for vertices
    0..n-1: the enabled client arrays, else the current values."""
    sec = _read_array(c, "secondary", n)
    sec = np.array([c.secondary_color], np.float64) if sec is None else _expand(sec[:, :3], 4, (0, 0, 0, 1.0))
    fog = _read_array(c, "fog", n)
    return sec, np.array([[c.fog_coord]], np.float64) if fog is None else fog


def _arrays_draw(c, mode, n, elements, first=0):
    try:
        arrays = _gather_arrays(c, first + n if elements is None else n)
        extra = _extra_attributes(c, first + n if elements is None else n) if arrays is not None else None
    except ValueError as e:
        raise ValueError(f"glDraw*: {e}") from None
    if arrays is None:
        return  # no vertex array enabled: nothing is drawn
    pos, nrm, col, tex = arrays
    edges = _read_array(c, "edgeflag", len(pos))
    edges = None if edges is None else (edges[:, 0] != 0).astype(np.uint8)
    if elements is None and first:
        pos = pos[first:]
        nrm, col = (a if len(a) == 1 else a[first:] for a in (nrm, col))
        tex = [t if len(t) == 1 else t[first:] for t in tex]
        edges = None if edges is None else edges[first:]
        extra = tuple(a if len(a) == 1 else a[first:] for a in extra)
    if edges is None and not c.edge_flag:
        edges = np.zeros(len(pos), np.uint8)
    if c.compiling is not None:
        # display lists keep the vertex data as it is now, not a reference to the client array
        c.compiling.append((_replay_draw, (mode, pos.copy(), nrm.copy(), col.copy(), [t.copy() for t in tex],
                                           None if elements is None else elements.copy(), edges,
                                           tuple(a.copy() for a in extra))))
        if c.compile_mode == E.GL_COMPILE:
            return
    _draw(c, mode, pos, nrm, col, tex, elements=elements, edge_flags=edges, extra=extra)


def _replay_draw(mode, pos, nrm, col, tex, elements, edges=None, extra=(None, None)):
    c = _CUR.ctx
    if c.prim_mode is not None:
        return invalid_operation(c)
    _draw(c, mode, pos, nrm, col, tex, elements=elements, edge_flags=edges, extra=extra)


@glfunc(listable=False)
def glDrawArrays(c, mode, first, count):
    if count < 0:           # Mesa checks the count before the mode
        return invalid_value(c)
    if mode not in PRIMITIVES:
        return invalid_enum(c)
    if count == 0:          # Mesa draws nothing and checks nothing more
        return
    if first < 0:
        return invalid_value(c)
    _arrays_draw(c, mode, int(count), None, int(first))


INDEX_TYPES = {E.GL_UNSIGNED_BYTE: np.uint8, E.GL_UNSIGNED_SHORT: np.uint16, E.GL_UNSIGNED_INT: np.uint32}


@glfunc(listable=False)
def glDrawElements(c, mode, count, type, indices):
    if count < 0:           # Mesa checks the count first
        return invalid_value(c)
    if mode not in PRIMITIVES or type not in INDEX_TYPES:
        return invalid_enum(c)
    if count == 0:
        return
    dtype = INDEX_TYPES[type]
    elements = bound(c, E.GL_ELEMENT_ARRAY_BUFFER)
    if elements is not None and offset_of(indices) is not None:
        # the indices are an offset into the element buffer
        raw = elements.data[offset_of(indices):]
        idx = raw[:len(raw) - len(raw) % np.dtype(dtype).itemsize].view(dtype)
        if len(idx) < count:
            idx = np.r_[idx, np.zeros(count - len(idx), dtype)]   # llvmpipe reads zeros past the end
    elif isinstance(indices, (bytes, bytearray, memoryview)):
        idx = np.frombuffer(indices, dtype)
    else:
        idx = np.asarray(indices).reshape(-1)
        if idx.dtype != dtype:
            idx = idx.astype(dtype)
    if len(idx) < count:
        raise ValueError(f"glDrawElements: {len(idx)} indices given, count is {count}")
    idx = idx[:count]
    # indices >= 2**31 cannot address a client array anyway; reinterpret without a copy
    idx = idx.view(np.int32) if idx.dtype == np.uint32 and idx.flags.c_contiguous else idx.astype(np.int32)
    if idx.min() < 0:
        raise ValueError("glDrawElements: an index is 2**31 or larger")
    _arrays_draw(c, mode, int(idx.max()) + 1, idx)


@glfunc(listable=False, inside_begin=True)
def glArrayElement(c, i):
    arrays = _gather_arrays(c, int(i) + 1)
    if arrays is None:
        return
    if c.compiling is not None:
        return _array_element_compiled(c, arrays, int(i))
    pos, nrm, col, tex = arrays
    if "normal" in c.client_state:
        _start_normal(c)
        c.normal = tuple(float(v) for v in nrm[i])
    if "color" in c.client_state:
        _start_color(c)
        c.color = tuple(float(v) for v in col[i])
    for u in range(MAX_TEXTURE_UNITS):
        if ("texcoord", u) in c.client_state:
            _start_texcoord(c, u)
            c.texcoord[u] = tuple(float(v) for v in tex[u][i])
            c.multitex = c.multitex or u > 0
    _array_element_extra(c, int(i))
    _emit(c, _position(pos[i]))


def _array_element_extra(c, i):
    """glArrayElement's secondary colour and fog coordinate, from their enabled arrays."""
    if "secondary" in c.client_state or "fog" in c.client_state:
        sec, fog = _extra_attributes(c, i + 1)
        if "secondary" in c.client_state:
            glSecondaryColor3f(*(float(v) for v in sec[i][:3]))
        if "fog" in c.client_state:
            glFogCoordf(float(fog[i][0]))


def _array_element_compiled(c, arrays, i):
    """glArrayElement in a display list: the arrays are read now, when the list is compiled
    (GL 2.1 section 5.4), and the list holds the attributes and the vertex they give."""
    pos, nrm, col, tex = arrays
    if "normal" in c.client_state:
        glNormal3f(*(float(v) for v in nrm[i][:3]))
    if "color" in c.client_state:
        glColor4f(*(float(v) for v in col[i][:4]))
    for u in range(MAX_TEXTURE_UNITS):
        if ("texcoord", u) in c.client_state:
            glMultiTexCoord4f(E.GL_TEXTURE0 + u, *(float(v) for v in tex[u][i][:4]))
    _array_element_extra(c, i)
    _emit(c, _position(pos[i]))


def _position(row):
    """An array's position (x, y, z) or (x, y, z, w) as the (x, y, z, w) glVertex gives."""
    p = tuple(float(v) for v in row)
    return p + (1.0,) * (4 - len(p))


# --- display lists -----------------------------------------------------------------

@glfunc(listable=False)
def glGenLists(c, n):
    if n < 0:
        return invalid_value(c)
    if n == 0:
        return 0
    base = max(c.lists, default=0) + 1
    for i in range(base, base + n):
        c.lists[i] = []
    return base


@glfunc(listable=False)
def glNewList(c, index, mode):
    if c.compiling is not None:     # Mesa: whatever the arguments, while a list is compiled
        return invalid_operation(c)
    if index == 0:          # Mesa checks the name before the mode
        return invalid_value(c)
    if mode not in (E.GL_COMPILE, E.GL_COMPILE_AND_EXECUTE):
        return invalid_enum(c)
    c.compiling, c.compile_index, c.compile_mode = [], int(index), mode


@glfunc(listable=False)
def glEndList(c):
    if c.compiling is None:
        return invalid_operation(c)
    c.lists[c.compile_index] = c.compiling
    c.compiling = None


@glfunc(inside_begin=True)
def glCallList(c, index):
    if int(index) == 0:                   # Mesa: list 0 is never a list
        return invalid_value(c)
    _call_list(c, int(index))


def _call_list(c, index):
    calls = c.lists.get(index)
    if not calls or c.call_depth >= 64:   # GL_MAX_LIST_NESTING
        return
    compiling, c.compiling = c.compiling, None
    c.call_depth += 1
    try:
        for fn, args in calls:
            fn(*args)
    finally:
        c.call_depth -= 1
        c.compiling = compiling


CALL_LISTS_DTYPES = {E.GL_BYTE: np.int8, E.GL_UNSIGNED_BYTE: np.uint8, E.GL_SHORT: np.int16,
                     E.GL_UNSIGNED_SHORT: np.uint16, E.GL_INT: np.int32, E.GL_UNSIGNED_INT: np.uint32,
                     E.GL_FLOAT: np.float32}
CALL_LISTS_TYPES = {E.GL_BYTE, E.GL_UNSIGNED_BYTE, E.GL_SHORT, E.GL_UNSIGNED_SHORT, E.GL_INT,
                    E.GL_UNSIGNED_INT, E.GL_FLOAT, E.GL_2_BYTES, E.GL_3_BYTES, E.GL_4_BYTES}


@glfunc(inside_begin=True)
def glCallLists(c, n, type, lists):
    if type not in CALL_LISTS_TYPES:
        return invalid_enum(c)
    if n < 0:
        return invalid_value(c)
    if isinstance(lists, (bytes, bytearray, memoryview)):     # client memory, read as ``type`` says
        dtype = CALL_LISTS_DTYPES.get(type)
        if dtype is None:       # GL_2_BYTES, GL_3_BYTES, GL_4_BYTES: big-endian byte groups
            k = type - E.GL_2_BYTES + 2
            raw = np.frombuffer(bytes(lists)[:len(lists) // k * k], np.uint8).reshape(-1, k).astype(np.int64)
            arr = (raw * (256 ** np.arange(k - 1, -1, -1))).sum(axis=1)
        else:
            arr = np.frombuffer(bytes(lists)[:len(lists) // np.dtype(dtype).itemsize * np.dtype(dtype).itemsize], dtype)
        arr = arr[:n]
    else:
        arr = np.asarray(lists).reshape(-1)[:n]
    for i in arr:
        _call_list(c, c.list_base + int(i))


@glfunc()
def glListBase(c, base):
    c.list_base = int(base)


@glfunc(listable=False)
def glDeleteLists(c, index, n):
    if n < 0:
        return invalid_value(c)
    for i in range(int(index), int(index) + int(n)):
        c.lists.pop(i, None)


@glfunc(listable=False)
def glIsList(c, index):
    return int(index) in c.lists


# --- shapes (GLU quadrics, GLUT solids) ------------------------------------------------

def draw_primitives(primitives, immediate=False):
    """Draw a list of :class:`softgl.shapes.primitive.Primitive` with the current state, as
    the library that made them would through GL: one draw per primitive, each vertex
    without a normal or texture coordinate of its own taking the current one.

    ``immediate`` True: they stand for glBegin/glEnd calls (GLU), so afterwards the current
    normal and texture coordinate are the last ones sent, as they would be. Recorded into
    a display list being compiled, like any other draw.
    """
    c = _CUR.ctx or current()
    if c.compiling is not None:
        c.compiling.append((_replay_primitives, (primitives, immediate)))
        if c.compile_mode == E.GL_COMPILE:
            return
    if c.prim_mode is not None:
        return invalid_operation(c)
    _replay_primitives(primitives, immediate)


def _replay_primitives(primitives, immediate):
    c = _CUR.ctx
    if c.prim_mode is not None:
        return invalid_operation(c)
    color = np.array([c.color], np.float64)
    others = [np.array([c.texcoord[u]], np.float64) for u in range(1, MAX_TEXTURE_UNITS)]
    extra = (_optional_rows(None, c.secondary_color, DEFAULT_SECONDARY), _optional_rows(None, (c.fog_coord,), (0.0,)))
    queue = E.GL_COLOR_MATERIAL not in c.enabled
    if not queue and c.pending:
        c.flush()
    for prim in primitives:
        nrm = _with_current(prim.normals, c.normal)
        tex = prim.texcoords
        if tex is None:
            tex = np.array([c.texcoord[0]], np.float64)
        else:
            tex = _with_current(np.concatenate([tex, np.zeros((len(tex), 1), tex.dtype),
                                                np.ones((len(tex), 1), tex.dtype)], 1), c.texcoord[0])
        pos = np.ones((len(prim.positions), 4), np.float64)     # (x, y, z, 1), as glVertex3f gives
        pos[:, :3] = prim.positions
        call = DrawCall(mode=prim.mode, positions=pos, normals=nrm, colors=color,
                        material_index=np.zeros(len(prim.positions), np.int32), elements=prim.elements,
                        texcoords=[tex] + others, secondary_colors=extra[0], fog_coords=extra[1])
        if queue and prim.elements is None:
            c.queue(call)
        else:
            if c.pending:
                c.flush()
            c.submit(call)
        if immediate:
            if prim.normals is not None and not np.isnan(prim.normals[-1, 0]):
                c.normal = tuple(float(v) for v in prim.normals[-1])
            if prim.texcoords is not None and not np.isnan(prim.texcoords[-1, 0]):
                c.texcoord[0] = tuple(float(v) for v in tex[-1])


def _with_current(rows, value):
    """Per-vertex rows, float64, NaN rows (no value sent yet) replaced by the current ``value``;
    None gives the current value alone."""
    if rows is None:
        return np.array([value], np.float64)
    out = np.asarray(rows, np.float64)
    missing = np.isnan(out[:, 0])
    if missing.any():
        out = out.copy()
        out[missing] = value
    return out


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
