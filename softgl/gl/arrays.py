"""Vertex-array calls beyond glDrawArrays / glDrawElements: ranged and multiple draws
(GL 1.2, 1.4), interleaved arrays (GL 1.1 section 2.8, table 2.5) and glGetPointerv.

Each is defined by the spec in terms of the basic calls, and is implemented so: a
glMultiDrawArrays is its glDrawArrays calls in order, glInterleavedArrays is its
gl*Pointer and gl(En|Dis)ableClientState calls.
"""
import ctypes

import numpy as np

from . import _enums as E
from .buffers import BufferOffset, offset_of, source
from .dispatch import glfunc, invalid_enum, invalid_value
from .queries import STRINGS
from .client_arrays import INDEX_TYPES, glDrawArrays, glDrawElements
from .immediate import PRIMITIVES

F = 4   # sizeof(GLfloat); C (four unsigned bytes) rounds up to it too

# format -> (texcoord size, colour size, colour type, normal?, vertex size, colour offset,
#            normal offset, vertex offset, stride), in bytes: GL 2.1 table 2.5
INTERLEAVED = {
    E.GL_V2F: (0, 0, None, False, 2, 0, 0, 0, 2 * F),
    E.GL_V3F: (0, 0, None, False, 3, 0, 0, 0, 3 * F),
    E.GL_C4UB_V2F: (0, 4, E.GL_UNSIGNED_BYTE, False, 2, 0, 0, F, F + 2 * F),
    E.GL_C4UB_V3F: (0, 4, E.GL_UNSIGNED_BYTE, False, 3, 0, 0, F, F + 3 * F),
    E.GL_C3F_V3F: (0, 3, E.GL_FLOAT, False, 3, 0, 0, 3 * F, 6 * F),
    E.GL_N3F_V3F: (0, 0, None, True, 3, 0, 0, 3 * F, 6 * F),
    E.GL_C4F_N3F_V3F: (0, 4, E.GL_FLOAT, True, 3, 0, 4 * F, 7 * F, 10 * F),
    E.GL_T2F_V3F: (2, 0, None, False, 3, 0, 0, 2 * F, 5 * F),
    E.GL_T4F_V4F: (4, 0, None, False, 4, 0, 0, 4 * F, 8 * F),
    E.GL_T2F_C4UB_V3F: (2, 4, E.GL_UNSIGNED_BYTE, False, 3, 2 * F, 0, F + 2 * F, F + 5 * F),
    E.GL_T2F_C3F_V3F: (2, 3, E.GL_FLOAT, False, 3, 2 * F, 0, 5 * F, 8 * F),
    E.GL_T2F_N3F_V3F: (2, 0, None, True, 3, 0, 2 * F, 5 * F, 8 * F),
    E.GL_T2F_C4F_N3F_V3F: (2, 4, E.GL_FLOAT, True, 3, 2 * F, 6 * F, 9 * F, 12 * F),
    E.GL_T4F_C4F_N3F_V4F: (4, 4, E.GL_FLOAT, True, 4, 4 * F, 8 * F, 11 * F, 15 * F),
}


def _client_bytes(pointer):
    """The bytes of client data passed to glInterleavedArrays (an array of any dtype, bytes, a
    ctypes array, or a list of floats, as PyOpenGL converts it to GLfloat)."""
    if isinstance(pointer, (bytes, bytearray, memoryview)):
        return np.frombuffer(pointer, np.uint8)
    if isinstance(pointer, ctypes.Array):
        return np.ctypeslib.as_array(pointer).view(np.uint8).reshape(-1)
    a = pointer if isinstance(pointer, np.ndarray) else np.asarray(pointer, np.float32)
    if a.dtype.kind not in "biuf":
        raise ValueError(f"glInterleavedArrays: pointer must be numbers, bytes or an array, got {a.dtype}")
    return np.ascontiguousarray(a).view(np.uint8).reshape(-1)


def _at(base, offset):
    """The pointer ``offset`` bytes after ``base`` (a BufferOffset or client bytes)."""
    if isinstance(base, BufferOffset):
        return BufferOffset(base.buffer, base.offset + offset)
    return memoryview(base[offset:])


@glfunc(listable=False)
def glInterleavedArrays(c, format, stride, pointer):
    """Set the vertex, normal, colour and texture-coordinate arrays (of the client active
    unit) from one interleaved block, enabling those the format has and disabling the others
    (and the edge flag and index arrays), GL 2.1 section 2.8."""
    if format not in INTERLEAVED:
        return invalid_enum(c)
    if stride < 0:
        return invalid_value(c)
    st, sc, tc, en, sv, pc, pn, pv, s = INTERLEAVED[format]
    stride = int(stride) or s
    base = source(c, E.GL_ARRAY_BUFFER, pointer)
    if not isinstance(base, BufferOffset):
        base = _client_bytes(pointer)
    texcoord = ("texcoord", c.client_active_texture)
    c.client_state.difference_update({"edgeflag", "index"})
    for key, on in ((texcoord, st), ("color", sc), ("normal", en)):
        if on:
            c.client_state.add(key)
        else:
            c.client_state.discard(key)
    c.client_state.add("vertex")
    # the pointers are set directly: base is already resolved against the bound buffer
    if st:
        c.pointers[texcoord] = (st, E.GL_FLOAT, stride, _at(base, 0))
    if sc:
        c.pointers["color"] = (sc, tc, stride, _at(base, pc))
    if en:
        c.pointers["normal"] = (3, E.GL_FLOAT, stride, _at(base, pn))
    c.pointers["vertex"] = (sv, E.GL_FLOAT, stride, _at(base, pv))


@glfunc(listable=False)
def glDrawRangeElements(c, mode, start, end, count, type, indices):
    """glDrawElements whose indices all lie in [start, end] (GL 1.2); GL_INVALID_VALUE when
    end < start."""
    if mode not in PRIMITIVES or type not in INDEX_TYPES:
        return invalid_enum(c)
    if int(end) < int(start) or int(count) < 0:
        return invalid_value(c)
    return glDrawElements.impl(c, mode, count, type, indices)


@glfunc(listable=False)
def glMultiDrawArrays(c, mode, first, count, drawcount=None):
    """``glDrawArrays(mode, first[i], count[i])`` for each i < drawcount (GL 1.4)."""
    first, count = np.asarray(first).reshape(-1), np.asarray(count).reshape(-1)
    drawcount = len(count) if drawcount is None else int(drawcount)
    if mode not in PRIMITIVES:
        return invalid_enum(c)
    if drawcount < 0:
        return invalid_value(c)
    if len(first) < drawcount or len(count) < drawcount:
        raise ValueError(f"glMultiDrawArrays: {len(first)} firsts and {len(count)} counts, drawcount is "
                         f"{drawcount}")
    if (count[:drawcount] < 0).any() or (first[:drawcount] < 0).any():
        return invalid_value(c)
    for i in range(drawcount):
        glDrawArrays.impl(c, mode, int(first[i]), int(count[i]))


@glfunc(listable=False)
def glMultiDrawElements(c, mode, count, type, indices, drawcount=None):
    """``glDrawElements(mode, count[i], type, indices[i])`` for each i < drawcount (GL 1.4);
    ``indices`` is a sequence of index arrays, or of offsets into the element buffer."""
    count = np.asarray(count).reshape(-1)
    if offset_of(indices) is not None or isinstance(indices, (bytes, bytearray)):
        indices = [indices]
    indices = list(indices)
    drawcount = len(count) if drawcount is None else int(drawcount)
    if mode not in PRIMITIVES or type not in INDEX_TYPES:
        return invalid_enum(c)
    if drawcount < 0:
        return invalid_value(c)
    if len(count) < drawcount or len(indices) < drawcount:
        raise ValueError(f"glMultiDrawElements: {len(count)} counts and {len(indices)} index arrays, "
                         f"drawcount is {drawcount}")
    if (count[:drawcount] < 0).any():
        return invalid_value(c)
    for i in range(drawcount):
        glDrawElements.impl(c, mode, int(count[i]), type, indices[i])


POINTERS = {E.GL_VERTEX_ARRAY_POINTER: "vertex", E.GL_NORMAL_ARRAY_POINTER: "normal",
            E.GL_COLOR_ARRAY_POINTER: "color", E.GL_INDEX_ARRAY_POINTER: "index",
            E.GL_EDGE_FLAG_ARRAY_POINTER: "edgeflag", E.GL_SECONDARY_COLOR_ARRAY_POINTER: "secondary",
            E.GL_FOG_COORD_ARRAY_POINTER: "fog"}


@glfunc(listable=False)
def glGetPointerv(c, pname):
    """An array's pointer: the byte offset (an int) when it was specified from a buffer
    object, else the client data as it was passed; 0 when never set (GL's NULL)."""
    key = POINTERS.get(pname)
    if pname == E.GL_TEXTURE_COORD_ARRAY_POINTER:
        key = ("texcoord", c.client_active_texture)
    if key is None:
        return invalid_enum(c)
    data = c.pointers.get(key, (None, None, None, 0))[3]
    if isinstance(data, BufferOffset):
        return data.offset
    if isinstance(data, memoryview):
        return data.obj if data.obj is not None else data
    return 0 if data is None else data


glDrawRangeElementsEXT = glDrawRangeElements
# advertised, so that extension checks (glInitXxxEXT, GL_EXTENSIONS) find them
STRINGS[E.GL_EXTENSIONS] += b" GL_EXT_draw_range_elements GL_EXT_multi_draw_arrays"
glMultiDrawArraysEXT, glMultiDrawElementsEXT = glMultiDrawArrays, glMultiDrawElements
glGetPointervEXT = glGetPointerv

__all__ = [n for n in dir() if n.startswith("gl") and n != "glDrawArrays" and n != "glDrawElements"]
