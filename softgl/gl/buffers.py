"""Buffer objects (GL 1.5 section 2.9, ARB_vertex_buffer_object, ARB_pixel_buffer_object).

A buffer is a block of bytes the program fills with glBufferData / glBufferSubData or
writes through glMapBuffer's pointer. With a buffer bound to GL_ARRAY_BUFFER, a
gl*Pointer call's pointer is a byte offset into it (None, an int or ``ctypes.c_void_p(n)``,
as PyOpenGL programs pass it); with one bound to GL_ELEMENT_ARRAY_BUFFER, glDrawElements'
indices are an offset into that. The arrays are read when a draw needs them, so a draw
sees the buffer's bytes as they are then. Errors are Mesa's (compatibility profile):
a name never generated is made by glBindBuffer, a mapped buffer refuses glBufferSubData /
glGetBufferSubData, glBufferData on a mapped buffer unmaps it.
"""
import ctypes

import numpy as np

from . import _enums as E
from .dispatch import glfunc, invalid_enum, invalid_operation, invalid_value
from .queries import EXTRA_STATE, STRINGS

TARGETS = (E.GL_ARRAY_BUFFER, E.GL_ELEMENT_ARRAY_BUFFER, E.GL_PIXEL_PACK_BUFFER, E.GL_PIXEL_UNPACK_BUFFER)
USAGES = {E.GL_STREAM_DRAW, E.GL_STREAM_READ, E.GL_STREAM_COPY, E.GL_STATIC_DRAW, E.GL_STATIC_READ,
          E.GL_STATIC_COPY, E.GL_DYNAMIC_DRAW, E.GL_DYNAMIC_READ, E.GL_DYNAMIC_COPY}
ACCESSES = {E.GL_READ_ONLY, E.GL_WRITE_ONLY, E.GL_READ_WRITE}
BINDINGS = {E.GL_ARRAY_BUFFER_BINDING: E.GL_ARRAY_BUFFER,
            E.GL_ELEMENT_ARRAY_BUFFER_BINDING: E.GL_ELEMENT_ARRAY_BUFFER,
            E.GL_PIXEL_PACK_BUFFER_BINDING: E.GL_PIXEL_PACK_BUFFER,
            E.GL_PIXEL_UNPACK_BUFFER_BINDING: E.GL_PIXEL_UNPACK_BUFFER}
# the buffer each client array was specified from (GL 1.5 table 6.8)
ARRAY_BINDINGS = {E.GL_VERTEX_ARRAY_BUFFER_BINDING: "vertex", E.GL_NORMAL_ARRAY_BUFFER_BINDING: "normal",
                  E.GL_COLOR_ARRAY_BUFFER_BINDING: "color", E.GL_INDEX_ARRAY_BUFFER_BINDING: "index",
                  E.GL_EDGE_FLAG_ARRAY_BUFFER_BINDING: "edgeflag",
                  E.GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING: "secondary",
                  E.GL_FOG_COORD_ARRAY_BUFFER_BINDING: "fog"}


class BufferObject:
    """One buffer: its bytes (``data``, uint8, whose address glMapBuffer returns), usage and
    mapping state, GL's initial values."""

    def __init__(self, name):
        self.name = name
        self.data = np.zeros(0, np.uint8)
        self.usage = E.GL_STATIC_DRAW
        self.access = E.GL_READ_WRITE
        self.mapped = False

    def address(self):
        return self.data.ctypes.data if len(self.data) else None


class BufferOffset:
    """A client array or index pointer that is a byte offset into a buffer object."""

    def __init__(self, buffer, offset):
        self.buffer, self.offset = buffer, offset

    def bytes(self):
        """The buffer's bytes from the offset on, as they are now (uint8)."""
        return self.buffer.data[self.offset:]

    def __int__(self):
        return self.offset


def offset_of(pointer):
    """The byte offset a pointer argument stands for with a buffer bound: None or 0 -> 0, an int,
    a ``ctypes.c_void_p``, or any object with ctypes' ``_as_parameter_`` (so a class like
    PyOpenGL's ``arrays.vbo.VBOOffset`` can say which offset it means); None when it is
    client data (an array, bytes, a list)."""
    if pointer is None:
        return 0
    if not isinstance(pointer, ctypes.c_void_p) and hasattr(pointer, "_as_parameter_"):
        pointer = pointer._as_parameter_
    if isinstance(pointer, ctypes.c_void_p):
        return pointer.value or 0
    if isinstance(pointer, (int, np.integer)) and not isinstance(pointer, bool):
        return int(pointer)
    return None


def bound(c, target):
    """The BufferObject bound to ``target``, or None."""
    name = c.bound_buffers.get(target, 0)
    return c.buffers.get(name) if name else None


def source(c, target, pointer):
    """What a pointer argument refers to: a :class:`BufferOffset` into the buffer bound to
    ``target`` when there is one and the pointer is an offset, else the client data itself."""
    buf = bound(c, target)
    if buf is None:
        return pointer
    offset = offset_of(pointer)
    return pointer if offset is None else BufferOffset(buf, offset)


def _target_buffer(c, target):
    """The buffer bound to ``target``, setting GL_INVALID_ENUM (bad target) or
    GL_INVALID_OPERATION (none bound) and returning None otherwise."""
    if target not in TARGETS:
        return invalid_enum(c)
    buf = bound(c, target)
    if buf is None:
        return invalid_operation(c)
    return buf


def _as_bytes(data, size):
    """``size`` bytes of client data (an array of any dtype, bytes, a list of floats as
    PyOpenGL's float default, a ctypes array), or None when it is shorter."""
    if isinstance(data, (bytes, bytearray, memoryview)):
        raw = np.frombuffer(data, np.uint8)
    elif isinstance(data, ctypes.Array):
        raw = np.frombuffer(bytes(data), np.uint8)
    else:
        a = np.asarray(data)
        if a.dtype == object or a.dtype.kind not in "biuf":
            raise ValueError(f"buffer data must be numbers, bytes or an array, got {type(data).__name__}")
        if a.dtype.kind == "f" and a.dtype != np.float32 and not isinstance(data, np.ndarray):
            a = a.astype(np.float32)   # a Python list of floats, as PyOpenGL converts it
        raw = np.ascontiguousarray(a).view(np.uint8).reshape(-1)
    if len(raw) < size:
        raise ValueError(f"buffer data has {len(raw)} bytes, the call says {size}")
    return raw[:size]


def _byte_count(data):
    if isinstance(data, (bytes, bytearray, memoryview)):
        return len(data)
    if isinstance(data, ctypes.Array):
        return ctypes.sizeof(data)
    a = np.asarray(data)
    if a.dtype.kind == "f" and a.dtype != np.float32 and not isinstance(data, np.ndarray):
        return a.size * 4
    return a.nbytes


# --- names -----------------------------------------------------------------------------

@glfunc(listable=False)
def glGenBuffers(c, n):
    """``n`` unused buffer names: one int for n = 1, else a uint32 array (as PyOpenGL)."""
    if int(n) < 0:
        return invalid_value(c)
    names, k = [], 1
    while len(names) < int(n):
        if k not in c.buffer_names and k not in c.buffers:
            names.append(k)
            c.buffer_names.add(k)
        k += 1
    return names[0] if len(names) == 1 else np.array(names, np.uint32)


def _names(n, names):
    if names is None:
        names, n = n, None
    flat = [int(v) for v in np.asarray(names).reshape(-1)]
    return flat if n is None else flat[:int(n)]


@glfunc(listable=False)
def glDeleteBuffers(c, n, buffers=None):
    """Delete buffers; a bound one is unbound from its targets and from the client arrays
    specified from it (Mesa). ``glDeleteBuffers(names)`` (PyOpenGL's form) works too."""
    if buffers is not None and int(n) < 0:
        return invalid_value(c)
    for name in _names(n, buffers):
        buf = c.buffers.pop(name, None)
        c.buffer_names.discard(name)
        if buf is None:
            continue
        for target, b in list(c.bound_buffers.items()):
            if b == name:
                c.bound_buffers[target] = 0
        for key, (size, gltype, stride, data) in list(c.pointers.items()):
            if isinstance(data, BufferOffset) and data.buffer is buf:
                c.pointers[key] = (size, gltype, stride, data.offset)   # a client pointer now


@glfunc(listable=False)
def glIsBuffer(c, buffer):
    """True when ``buffer`` names a buffer object: one bound at least once (GL 1.5 2.9)."""
    return int(buffer) in c.buffers


@glfunc(listable=False)
def glBindBuffer(c, target, buffer):
    if target not in TARGETS:
        return invalid_enum(c)
    name = int(buffer)
    if name and name not in c.buffers:
        c.buffers[name] = BufferObject(name)     # Mesa's compatibility profile: any name
        c.buffer_names.add(name)
    c.bound_buffers[target] = name


# --- data ------------------------------------------------------------------------------

@glfunc(listable=False)
def glBufferData(c, target, size, data=None, usage=None):
    """Give the bound buffer ``size`` new bytes, copied from ``data`` (or zeros for None).

    PyOpenGL's short form ``glBufferData(target, data, usage)`` takes the size from the data.
    """
    if usage is None:
        size, data, usage = None, size, data
    if target not in TARGETS:
        return invalid_enum(c)
    if usage not in USAGES:
        return invalid_enum(c)
    if size is None:
        size = 0 if data is None else _byte_count(data)
    if int(size) < 0:
        return invalid_value(c)
    buf = bound(c, target)
    if buf is None:
        return invalid_operation(c)
    size = int(size)
    new = np.zeros(size, np.uint8) if data is None else _as_bytes(data, size).copy()
    buf.data, buf.usage, buf.mapped, buf.access = new, usage, False, E.GL_READ_WRITE


@glfunc(listable=False)
def glBufferSubData(c, target, offset, size=None, data=None):
    """Replace bytes [offset, offset + size) of the bound buffer. PyOpenGL's
    ``glBufferSubData(target, offset, data)`` takes the size from the data."""
    if data is None:
        size, data = None, size
    if size is None:
        size = _byte_count(data)
    buf, offset, size = _bound_range(c, target, offset, size)
    if buf is not None:
        buf.data[offset:offset + size] = _as_bytes(data, size)


def _bound_range(c, target, offset, size):
    """``(buffer, offset, size)`` of the buffer bound to ``target`` when bytes [offset,
    offset + size) lie in it and it is not mapped; else ``(None, 0, 0)`` with GL's error set."""
    buf = _target_buffer(c, target)
    if buf is None:
        return None, 0, 0
    offset, size = int(offset), int(size)
    if offset < 0 or size < 0 or offset + size > len(buf.data):
        invalid_value(c)
        return None, 0, 0
    if buf.mapped:
        invalid_operation(c)
        return None, 0, 0
    return buf, offset, size


@glfunc(listable=False)
def glGetBufferSubData(c, target, offset, size, data=None):
    """Bytes [offset, offset + size) of the bound buffer as a uint8 array (as PyOpenGL
    returns them); also copied into ``data`` when given."""
    buf, offset, size = _bound_range(c, target, offset, size)
    if buf is None:
        return None
    out = buf.data[offset:offset + size].copy()
    if data is not None:
        ctypes.memmove(np.asarray(data).ctypes.data if isinstance(data, np.ndarray) else data, out.ctypes.data, size)
    return out


BUFFER_PARAMETERS = {E.GL_BUFFER_SIZE: lambda b: len(b.data), E.GL_BUFFER_USAGE: lambda b: b.usage,
                     E.GL_BUFFER_ACCESS: lambda b: b.access, E.GL_BUFFER_MAPPED: lambda b: int(b.mapped)}


@glfunc(listable=False)
def glGetBufferParameteriv(c, target, pname):
    if target not in TARGETS or pname not in BUFFER_PARAMETERS:
        return invalid_enum(c)
    buf = bound(c, target)
    if buf is None:
        return invalid_operation(c)
    return int(BUFFER_PARAMETERS[pname](buf))


# --- mapping ---------------------------------------------------------------------------

@glfunc(listable=False)
def glMapBuffer(c, target, access):
    """The address of the bound buffer's bytes, as PyOpenGL returns it (an int; None for an
    empty buffer). Writes through it (``ctypes.memmove``, a ctypes array made
    ``from_address``) change the buffer, until glUnmapBuffer."""
    if target not in TARGETS or access not in ACCESSES:
        return invalid_enum(c)
    buf = bound(c, target)
    if buf is None or buf.mapped:
        return invalid_operation(c)
    buf.mapped, buf.access = True, access
    return buf.address()


@glfunc(listable=False)
def glUnmapBuffer(c, target):
    """End the mapping; True (the contents are intact), or GL_INVALID_OPERATION when the
    buffer is not mapped."""
    buf = _target_buffer(c, target)
    if buf is None:
        return None
    if not buf.mapped:
        return invalid_operation(c)
    buf.mapped = False
    return True


@glfunc(listable=False)
def glGetBufferPointerv(c, target, pname, params=None):
    """GL_BUFFER_MAP_POINTER: the mapped address as an int, None when not mapped. A
    ``ctypes.c_void_p`` passed as ``params`` is set too."""
    if target not in TARGETS or pname != E.GL_BUFFER_MAP_POINTER:
        return invalid_enum(c)
    buf = bound(c, target)
    if buf is None:
        return invalid_operation(c)
    address = buf.address() if buf.mapped else None
    if isinstance(params, ctypes.c_void_p):
        params.value = address
    return address


def buffer_state_values(c, pname):
    if pname in BINDINGS:
        return (c.bound_buffers.get(BINDINGS[pname], 0),)
    key = ARRAY_BINDINGS.get(pname)
    if pname == E.GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING:
        key = ("texcoord", c.client_active_texture)
    if key is not None:
        data = c.pointers.get(key, (None, None, None, None))[3]
        return (data.buffer.name if isinstance(data, BufferOffset) and data.buffer.name in c.buffers else 0,)
    return None


EXTRA_STATE.append(buffer_state_values)
# advertised, so that extension checks (glInitXxxARB, GL_EXTENSIONS) find it
STRINGS[E.GL_EXTENSIONS] += b" GL_ARB_vertex_buffer_object"

# the ARB_vertex_buffer_object names
glGenBuffersARB, glDeleteBuffersARB, glIsBufferARB, glBindBufferARB = glGenBuffers, glDeleteBuffers, glIsBuffer, glBindBuffer
glBufferDataARB, glBufferSubDataARB, glGetBufferSubDataARB = glBufferData, glBufferSubData, glGetBufferSubData
glGetBufferParameterivARB, glGetBufferPointervARB = glGetBufferParameteriv, glGetBufferPointerv
glMapBufferARB, glUnmapBufferARB = glMapBuffer, glUnmapBuffer

__all__ = [n for n in dir() if n.startswith("gl")]
