"""softgl.gl's ctypes types are PyOpenGL's: every type ``OpenGL.GL`` exports has the same
size, element type and length (its array helpers GLintArray and GLenumArray are
OpenGL.arrays', tested with softgl.pyopengl), and the bytes helpers answer as PyOpenGL's."""
import ctypes

import numpy as np

from softgl import gl


def _pyopengl():
    from OpenGL import GL
    return GL


def test_every_pyopengl_ctypes_type_has_its_size_and_shape(mesa):
    GL = _pyopengl()
    names = [n for n in dir(GL) if n.startswith("GL") and not n.startswith("GL_")
             and isinstance(getattr(GL, n), type) and issubclass(getattr(GL, n), ctypes._SimpleCData.__mro__[1])
             and not n.startswith("GLDEBUGPROC") and n != "GLsync" and not n.endswith("Array")]
    assert {"GLfloat", "GLfloat_3", "GLfloat_4", "GLdouble_4", "GLint", "GLuint", "GLubyte_3"} <= set(names)
    for name in names:
        theirs, ours = getattr(GL, name), getattr(gl, name)
        assert ctypes.sizeof(ours) == ctypes.sizeof(theirs), name
        assert getattr(ours, "_length_", None) == getattr(theirs, "_length_", None), name
        element = getattr(theirs, "_type_", None)
        assert getattr(getattr(ours, "_type_", None), "_type_", getattr(ours, "_type_", None)) == \
            getattr(element, "_type_", element), name


def test_ctypes_values_are_arguments():
    gl.create_context(4, 4)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, gl.GLfloat_4(0.25, 0.5, 0.75, 1.0))
    assert np.allclose(gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE), [0.25, 0.5, 0.75, 1.0])
    gl.glLoadMatrixf((gl.GLfloat * 16)(*np.eye(4).reshape(-1)))
    assert np.allclose(gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX), np.eye(4))


def test_bytes_helpers(mesa):
    from OpenGL import _bytes
    for value in ("abc", b"abc", "\u00e9t\u00e9", 12):
        assert gl.as_8_bit(value) == _bytes.as_8_bit(value)
    assert gl.GL_CHAR is bytes and gl.GL_VOID_P is not None
