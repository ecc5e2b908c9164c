"""PyOpenGL's ctypes scalar and array types and the helpers its ``import *`` brings along.

PyOpenGL programs build parameters with these (``GLfloat_4(1, 1, 1, 1)`` for a light
colour, ``(GLfloat * 16)()`` for a matrix, ``GLuint(0)``) and softgl.gl's calls take
them as they take lists and NumPy arrays. The definitions are those of PyOpenGL's
``OpenGL.raw.GL._types``: each name is the same ctypes type, so ``sizeof(GLfloat)`` and
``GLfloat_3`` mean what they mean there.
"""
import ctypes
from ctypes import c_char_p, c_int, c_void_p, sizeof  # noqa: F401  (OpenGL.GL exports them)

from . import _enums as E

GLvoid = void = None
GLboolean = ctypes.c_ubyte
GLenum = ctypes.c_uint
GLbitfield = ctypes.c_uint
GLbyte = ctypes.c_byte
GLubyte = ctypes.c_ubyte
GLshort = ctypes.c_short
GLushort = ctypes.c_ushort
GLint = ctypes.c_int
GLuint = ctypes.c_uint
GLsizei = ctypes.c_uint                    # PyOpenGL's choice: "explicitly ... a uint"
GLfloat = ctypes.c_float
GLclampf = ctypes.c_float
GLdouble = ctypes.c_double
GLclampd = ctypes.c_double
GLfixed = GLclampx = ctypes.c_int32
GLulong = ctypes.c_ulong
GLhandle = GLhandleARB = ctypes.c_uint
GLchar = GLcharARB = ctypes.c_char
GLint64 = GLint64EXT = ctypes.c_int64
GLuint64 = GLuint64EXT = ctypes.c_uint64
GLintptr = GLintptrARB = GLvdpauSurfaceNV = ctypes.c_ssize_t
GLsizeiptr = GLsizeiptrARB = ctypes.c_size_t
GLhalfARB = GLhalfNV = ctypes.c_ushort
GLvoidp = GLeglImageOES = ctypes.c_void_p
size_t = ctypes.c_size_t
int32_t = ctypes.c_int32
int64_t = ctypes.c_int64

GLfloat_2, GLfloat_3, GLfloat_4 = GLfloat * 2, GLfloat * 3, GLfloat * 4
GLdouble_2, GLdouble_3, GLdouble_4 = GLdouble * 2, GLdouble * 3, GLdouble * 4
GLubyte_3 = GLubyte * 3

# PyOpenGL's argument-type markers: GL_CHAR is the Python type of a GLchar string, GL_VOID_P
# a sentinel for "a pointer"
GL_CHAR = bytes
GL_VOID_P = object()

ARRAY_TYPE_TO_CONSTANT = [
    ("GLclampd", E.GL_DOUBLE), ("GLclampf", E.GL_FLOAT), ("GLfloat", E.GL_FLOAT), ("GLdouble", E.GL_DOUBLE),
    ("GLbyte", E.GL_BYTE), ("GLshort", E.GL_SHORT), ("GLint", E.GL_INT), ("GLubyte", E.GL_UNSIGNED_BYTE),
    ("GLushort", E.GL_UNSIGNED_SHORT), ("GLuint", E.GL_UNSIGNED_INT), ("GLenum", E.GL_UNSIGNED_INT),
]

# OpenGL._bytes, which PyOpenGL's ``from OpenGL.GL import *`` also exports
unicode = str
long = int
integer_types = (int,)
ctypes_version = [int(v) for v in ctypes.__version__.split(".")[:3]]
STR_IS_BYTES, STR_IS_UNICODE = False, True


def as_8_bit(x, encoding="utf-8"):
    """``x`` as ``bytes``: a ``str`` encoded (UTF-8 by default), bytes as they are, anything
    else through ``str`` (PyOpenGL's ``OpenGL._bytes.as_8_bit``)."""
    if isinstance(x, str):
        return x.encode(encoding)
    if isinstance(x, bytes):
        return x
    return str(x).encode(encoding)


def as_str(x, encoding="utf-8"):
    """``x`` as a ``str``: bytes decoded, anything else through ``str``."""
    return x.decode(encoding) if isinstance(x, bytes) else str(x)


__all__ = [n for n in dir() if not n.startswith("_") and n not in ("E", "sys")]
