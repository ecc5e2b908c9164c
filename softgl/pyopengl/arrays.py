"""``OpenGL.arrays`` as fixed-function programs use it: the typed array helpers over NumPy.

``GLfloatArray.asArray(value)`` is ``value`` as a float32 NumPy array, ``zeros(dims)`` a
new one, ``arraySize`` its element count, ``dimensions`` its shape and ``dataPointer``
its address; ``ArrayDatatype`` takes the type from a GL type constant.
"""
import numpy as np

from ..gl import _enums as E

GL_TYPE_DTYPES = {E.GL_FLOAT: np.float32, E.GL_DOUBLE: np.float64, E.GL_BYTE: np.int8, E.GL_UNSIGNED_BYTE: np.uint8,
                  E.GL_SHORT: np.int16, E.GL_UNSIGNED_SHORT: np.uint16, E.GL_INT: np.int32,
                  E.GL_UNSIGNED_INT: np.uint32}


class ArrayDatatype:
    """Array helpers of one element type (``dtype``; None: the GL type passed as typeCode)."""
    dtype = None
    typeConstant = None

    @classmethod
    def _dtype(cls, typeCode=None):
        if typeCode is not None:
            if typeCode not in GL_TYPE_DTYPES:
                raise ValueError(f"no array type for GL type {typeCode!r}")
            return GL_TYPE_DTYPES[typeCode]
        return cls.dtype

    @classmethod
    def asArray(cls, value, typeCode=None):
        if isinstance(value, (bytes, bytearray)):
            return np.frombuffer(bytes(value), cls._dtype(typeCode) or np.uint8)
        return np.ascontiguousarray(np.asarray(value, dtype=cls._dtype(typeCode)))

    @classmethod
    def zeros(cls, dims, typeCode=None):
        return np.zeros(dims, cls._dtype(typeCode) or np.float64)

    @classmethod
    def arraySize(cls, value, typeCode=None):
        return int(np.asarray(value).size)

    @classmethod
    def arrayByteCount(cls, value, typeCode=None):
        return int(cls.asArray(value, typeCode).nbytes)

    @classmethod
    def dimensions(cls, value, typeCode=None):
        return tuple(np.shape(value))

    @classmethod
    def unitSize(cls, value, typeCode=None):
        shape = np.shape(value)
        return int(shape[-1]) if shape else 1

    @classmethod
    def dataPointer(cls, value):
        return int(np.asarray(value).ctypes.data)

    voidDataPointer = typedPointer = dataPointer


def _typed(name, dtype, constant):
    return type(name, (ArrayDatatype,), {"dtype": dtype, "typeConstant": constant,
                                          "__doc__": f"Array helpers for {name[:-5]} ({np.dtype(dtype).name})."})


GLfloatArray = GLclampfArray = _typed("GLfloatArray", np.float32, E.GL_FLOAT)
GLdoubleArray = GLclampdArray = _typed("GLdoubleArray", np.float64, E.GL_DOUBLE)
GLbyteArray = _typed("GLbyteArray", np.int8, E.GL_BYTE)
GLubyteArray = GLbooleanArray = GLcharArray = _typed("GLubyteArray", np.uint8, E.GL_UNSIGNED_BYTE)
GLshortArray = _typed("GLshortArray", np.int16, E.GL_SHORT)
GLushortArray = _typed("GLushortArray", np.uint16, E.GL_UNSIGNED_SHORT)
GLintArray = GLsizeiArray = _typed("GLintArray", np.int32, E.GL_INT)
GLuintArray = GLenumArray = _typed("GLuintArray", np.uint32, E.GL_UNSIGNED_INT)

GL_CONSTANT_TO_ARRAY_TYPE = {E.GL_FLOAT: GLfloatArray, E.GL_DOUBLE: GLdoubleArray, E.GL_BYTE: GLbyteArray,
                             E.GL_UNSIGNED_BYTE: GLubyteArray, E.GL_SHORT: GLshortArray,
                             E.GL_UNSIGNED_SHORT: GLushortArray, E.GL_INT: GLintArray,
                             E.GL_UNSIGNED_INT: GLuintArray}


def asArray(value, typeCode=None):
    return ArrayDatatype.asArray(value, typeCode)


def arraySize(value, typeCode=None):
    return ArrayDatatype.arraySize(value)
