"""``OpenGL.arrays.vbo`` over softgl's buffer objects (:mod:`softgl.gl.buffers`), as PyOpenGL
3.1.10's pure-Python ``OpenGL/arrays/vbo.py`` has it.

    vbo = VBO(np.array(vertices, "f"))          # usage GL_DYNAMIC_DRAW, target GL_ARRAY_BUFFER
    with vbo:                                   # bind(): a buffer made on first use, data copied
        glVertexPointer(3, GL_FLOAT, 24, vbo)       # offset 0
        glNormalPointer(GL_FLOAT, 24, vbo + 12)     # a VBOOffset: offset 12
        glDrawArrays(GL_TRIANGLES, 0, len(vbo))
    vbo[2:4] = new_rows                         # copied with glBufferSubData at the next bind
    vbo.set_array(other)                        # copied whole with glBufferData at the next bind
    vbo.delete()

=========================  ==========================================================
``VBO(data, usage, target,  ``usage`` and ``target`` as enums or PyOpenGL's strings
size=None)``                (``"GL_STATIC_DRAW"``, ``"GL_ELEMENT_ARRAY_BUFFER_ARB"``),
                            resolved when the buffer is made; ``size`` in bytes
``bind()``, ``unbind()``    glBindBuffer(target, name / 0); bind copies pending data
``copy_data()``             glBufferData of the whole array once, then the pending
                            slices with glBufferSubData (the buffer must be bound)
``vbo[a:b] = rows``         the array's rows a..b replaced, copied at the next bind
``vbo + n``                 :class:`VBOOffset`: a pointer ``n`` bytes in
``int(vbo)``                the buffer's name (made if needed); ``len(vbo)`` the rows
``delete()``                glDeleteBuffers; also when the VBO is garbage collected
``mapVBO(vbo, access)``     glMapBuffer's bytes as a uint8 array
=========================  ==========================================================

A VBO or VBOOffset passed to a gl*Pointer call or as glDrawElements' indices stands for its
offset (ctypes' ``_as_parameter_``, which softgl.gl.buffers reads); other attributes are
the array's (``vbo.shape``, ``vbo.dtype``), as PyOpenGL delegates them.
"""
import ctypes
import weakref

import numpy as np

from .arrays import ArrayDatatype

__all__ = ("VBO", "VBOHandler", "VBOOffset", "VBOOffsetHandler", "mapVBO", "get_implementation",
           "Implementation")

EXPORTED_NAMES = (
    "glGenBuffers glBindBuffer glBufferData glBufferSubData glDeleteBuffers glMapBuffer glUnmapBuffer "
    "GL_STATIC_DRAW GL_STATIC_READ GL_STATIC_COPY GL_DYNAMIC_DRAW GL_DYNAMIC_READ GL_DYNAMIC_COPY "
    "GL_STREAM_DRAW GL_STREAM_READ GL_STREAM_COPY GL_ARRAY_BUFFER GL_ELEMENT_ARRAY_BUFFER").split()


class Implementation:
    """The buffer calls and enums a VBO uses: softgl.gl's (always available, so true)."""
    available = True

    def __init__(self):
        from .. import gl
        for name in EXPORTED_NAMES:
            setattr(self, name, getattr(gl, name))

    @staticmethod
    def basename(name):
        """``"GL_STATIC_DRAW_ARB"`` -> ``"GL_STATIC_DRAW"``, ``"glBindBufferARB"`` -> ``"glBindBuffer"``."""
        if name.endswith("_ARB"):
            return name[:-4]
        return name[:-3] if name.endswith("ARB") else name

    def __bool__(self):
        return self.available


_IMPLEMENTATION = []


def get_implementation(*args):
    """The :class:`Implementation` (made on first use)."""
    if not _IMPLEMENTATION:
        _IMPLEMENTATION.append(Implementation())
    return _IMPLEMENTATION[0]


def _delete_names(names):
    """glDeleteBuffers of ``names`` if a context is current (a VBO collected after its context
    is gone has nothing left to delete)."""
    from .. import gl
    from ..gl.context import CURRENT
    while names:
        name = names.pop()
        if CURRENT.ctx is not None:
            gl.glDeleteBuffers(1, [name])


class VBO:
    """A buffer object holding ``data`` (see the module docstring)."""
    copied = False
    _no_cache_ = True
    _OWN = ("data", "usage", "target", "buffers", "copied", "size", "_copy_segments", "_finalizer")

    def __init__(self, data, usage="GL_DYNAMIC_DRAW", target="GL_ARRAY_BUFFER", size=None):
        self.usage = usage
        self.set_array(data, size)
        self.target = target
        self.buffers = []
        self._copy_segments = []
        self._finalizer = None

    implementation = property(get_implementation)

    def resolve(self, value):
        """A GL enum from PyOpenGL's string form (``"GL_STATIC_DRAW"``, with or without ``_ARB``)."""
        if isinstance(value, (bytes, str)):
            name = value.decode() if isinstance(value, bytes) else value
            from .. import gl
            resolved = getattr(gl, Implementation.basename(name), None)
            if not isinstance(resolved, int):
                raise ValueError(f"VBO: {name!r} is not a GL buffer usage or target")
            return resolved
        return value

    def set_array(self, data, size=None):
        """Replace the whole array (copied with glBufferData at the next bind); ``size`` in
        bytes, else the array's byte count."""
        self.data = data
        self.copied = False
        if size is not None:
            self.size = size
        elif data is not None:
            self.size = ArrayDatatype.arrayByteCount(data)

    def __setitem__(self, index, array):
        """Replace rows ``index`` (a slice with step 1) of the array; once copied, the
        rows' bytes go to the buffer with glBufferSubData at the next bind."""
        if not isinstance(index, slice):
            raise TypeError(f"VBO: assign to a slice of rows (vbo[a:b] = ...), got {index!r}")
        if index.step and index.step != 1:
            raise NotImplementedError("Don't know how to map stepped arrays yet")
        data = np.asarray(array)
        n = len(self.data)
        start, stop = index.start or 0, index.stop or n
        start = max(start + n, 0) if start < 0 else start
        stop = max(stop + n, 0) if stop < 0 else stop
        self.data[index] = data
        if self.copied and self.buffers and len(data):
            row = ArrayDatatype.arrayByteCount(self.data[0])
            self._copy_segments.append((start * row, (stop - start) * row,
                                        np.ascontiguousarray(self.data[start:stop])))

    def __len__(self):
        return len(self.data)

    def __getattr__(self, key):
        if key in VBO._OWN:
            raise AttributeError(key)
        return getattr(self.data, key)

    @property
    def _as_parameter_(self):
        """As a pointer: offset 0 into the bound buffer."""
        return ctypes.c_void_p(0)

    def create_buffers(self):
        """Make the buffer (glGenBuffers); the usage and target strings become enums."""
        if self.buffers:
            raise RuntimeError("VBO: the buffer is made already")
        from .. import gl
        self.target = self.resolve(self.target)
        self.usage = self.resolve(self.usage)
        self.buffers = [int(gl.glGenBuffers(1))]
        self._finalizer = weakref.finalize(self, _delete_names, self.buffers)
        return self.buffers

    def copy_data(self):
        """Bring the bound buffer up to date: glBufferData of the whole array the first
        time (or after set_array), else glBufferSubData of each slice assigned since."""
        if not self.buffers:
            raise RuntimeError("VBO: create_buffers (or bind) before copy_data")
        from .. import gl
        if self.copied:
            while self._copy_segments:
                start, size, data = self._copy_segments.pop(0)
                gl.glBufferSubData(self.target, start, size, data)
            return
        if self.data is not None and self.size is None:
            self.size = ArrayDatatype.arrayByteCount(self.data)
        gl.glBufferData(self.target, self.size, self.data, self.usage)
        self.copied = True
        self._copy_segments = []

    def delete(self):
        """glDeleteBuffers of this VBO's buffer (a later bind makes a new one)."""
        _delete_names(self.buffers)
        self.copied = False

    def __int__(self):
        if not self.buffers:
            self.create_buffers()
        return self.buffers[0]

    def bind(self):
        """glBindBuffer(target, this buffer), making it first if needed, then :meth:`copy_data`."""
        from .. import gl
        if not self.buffers:
            self.create_buffers()
        gl.glBindBuffer(self.target, self.buffers[0])
        self.copy_data()

    def unbind(self):
        """glBindBuffer(target, 0): client arrays again."""
        from .. import gl
        gl.glBindBuffer(self.resolve(self.target), 0)

    def __add__(self, other):
        other = getattr(other, "offset", other)
        if not isinstance(other, (int, np.integer)) or isinstance(other, bool):
            raise TypeError(f"Only know how to add integer/long offsets, got {other!r}")
        return VBOOffset(self, int(other))

    __enter__ = bind

    def __exit__(self, exc_type=None, exc_val=None, exc_tb=None):
        self.unbind()
        return False


class VBOOffset:
    """A pointer ``offset`` bytes into ``vbo``'s buffer (``vbo + offset``)."""

    def __init__(self, vbo, offset):
        self.vbo = vbo
        self.offset = offset

    def __getattr__(self, key):
        if key in ("vbo", "offset"):
            raise AttributeError(f"No {key!r} key in VBOOffset")
        return getattr(self.vbo, key)

    @property
    def _as_parameter_(self):
        return ctypes.c_void_p(self.offset)

    def __add__(self, other):
        return VBOOffset(self.vbo, self.offset + getattr(other, "offset", other))


class VBOHandler:
    """PyOpenGL's format handler for VBOs: a VBO's pointer is 0, its sizes its array's."""

    def dataPointer(self, instance):
        return 0

    def from_param(self, instance, typeCode=None):
        return ctypes.c_void_p(0)

    def asArray(self, value, typeCode=None):
        return value

    def arrayByteCount(self, value):
        return ArrayDatatype.arrayByteCount(value.data)

    def arraySize(self, value, typeCode=None):
        return ArrayDatatype.arraySize(value.data)

    def unitSize(self, value, typeCode=None):
        return ArrayDatatype.unitSize(value.data)

    def dimensions(self, value, typeCode=None):
        return ArrayDatatype.dimensions(value.data)


class VBOOffsetHandler(VBOHandler):
    """PyOpenGL's format handler for VBOOffsets: the pointer is the offset."""

    def dataPointer(self, instance):
        return instance.offset

    def from_param(self, instance, typeCode=None):
        return ctypes.c_void_p(instance.offset)


def mapVBO(vbo, access=0x88BA):
    """glMapBuffer(vbo.target, access) as a ``(vbo.size,)`` uint8 array over the mapped
    bytes (GL_READ_WRITE by default); the buffer is unmapped when the array is collected."""
    from .. import gl
    address = gl.glMapBuffer(vbo.target, access)
    if address is None:
        return np.zeros(0, np.uint8)
    array = np.frombuffer((ctypes.c_ubyte * int(vbo.size)).from_address(address), np.uint8)
    target = vbo.target
    weakref.finalize(array, _unmap, target)
    return array


def _unmap(target):
    from .. import gl
    from ..gl.context import CURRENT
    if CURRENT.ctx is not None:
        gl.glUnmapBuffer(target)
