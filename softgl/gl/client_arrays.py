"""Client vertex arrays: gl*Pointer, gl(En|Dis)ableClientState, glClientActiveTexture, their
glGet state, and the draws that read them: glDrawArrays, glDrawElements and glArrayElement
(GL 2.1 section 2.8). A pointer is client memory, or an offset into the buffer bound to
GL_ARRAY_BUFFER (:mod:`.buffers`); the calls defined by these, glMultiDrawArrays,
glInterleavedArrays and the rest, are in :mod:`.arrays`.
"""
import numpy as np

from . import _enums as E
from . import dispatch
from .context import CURRENT, MAX_TEXTURE_UNITS
from .dispatch import glfunc, invalid_enum, invalid_value, invalid_operation
from .buffers import BufferOffset, bound, offset_of, source
from .queries import EXTRA_STATE
from .immediate import (PRIMITIVES, _draw, _emit, _start_color, _start_normal, _start_texcoord, glColor4f,
                        glFogCoordf, glMultiTexCoord4f, glNormal3f, glSecondaryColor3f)

_CUR = CURRENT

ARRAY_KINDS = {E.GL_VERTEX_ARRAY: "vertex", E.GL_NORMAL_ARRAY: "normal", E.GL_COLOR_ARRAY: "color",
               E.GL_TEXTURE_COORD_ARRAY: "texcoord", E.GL_EDGE_FLAG_ARRAY: "edgeflag",
               E.GL_INDEX_ARRAY: "index", E.GL_SECONDARY_COLOR_ARRAY: "secondary", E.GL_FOG_COORD_ARRAY: "fog"}
GL_TYPES = {E.GL_BYTE: np.int8, E.GL_UNSIGNED_BYTE: np.uint8, E.GL_SHORT: np.int16,
            E.GL_UNSIGNED_SHORT: np.uint16, E.GL_INT: np.int32, E.GL_UNSIGNED_INT: np.uint32,
            E.GL_FLOAT: np.float32, E.GL_DOUBLE: np.float64}


def _unit_of(target):
    u = int(target) - E.GL_TEXTURE0
    return u if 0 <= u < MAX_TEXTURE_UNITS else None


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


def _gather_arrays(c, n, pos=None):
    """Positions, normals, colours and texcoords for vertices 0..n-1 from the client arrays
    (the positions ``pos`` when given: generic attribute 0's)."""
    pos = _read_array(c, "vertex", n) if pos is None else pos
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
    generic = None
    if c.generic_arrays:
        from .shaders import generic_arrays
        try:
            generic = generic_arrays(c, first + n if elements is None else n)
        except ValueError as e:
            raise ValueError(f"glDraw*: {e}") from None
        if arrays is None and 0 in generic:
            # generic attribute 0 is the vertex position (GL 2.0 section 2.7)
            arrays = _gather_arrays(c, first + n if elements is None else n, generic[0])
            extra = _extra_attributes(c, first + n if elements is None else n)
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
        if generic:
            generic = {loc: rows[first:] for loc, rows in generic.items()}
    if edges is None and not c.edge_flag:
        edges = np.zeros(len(pos), np.uint8)
    if c.compiling is not None:
        # display lists keep the vertex data as it is now, not a reference to the client array
        copies = (mode, pos.copy(), nrm.copy(), col.copy(), [t.copy() for t in tex],
                  None if elements is None else elements.copy(), edges, tuple(a.copy() for a in extra))
        if dispatch.record(c, _replay_draw, copies):
            return
    _draw(c, mode, pos, nrm, col, tex, elements=elements, edge_flags=edges, extra=extra, generic=generic or None)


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
