"""Calls of C numbers given something else (a str, None, bytes, a list) raise ctypes'
ArgumentError at the call, as PyOpenGL's do, through OpenGL.GL with and without error
checking; NumPy and ctypes scalars pass. Compared with PyOpenGL on Mesa call by call."""
import ctypes

import numpy as np
import pytest

from softgl.pyopengl import gl_namespace

CALLS = [
    ("glTranslatef", ("1", 0, 0)), ("glColor3f", ("red", 0, 0)), ("glVertex3f", ("a", 1, 2)),
    ("glClearColor", ("a", 0, 0, 0)), ("glFogf", ("GL_FOG_DENSITY", "x")), ("glRotated", (None, 0, 0, 1)),
    ("glTranslatef", (b"1", 0, 0)), ("glNormal3f", (0, [1], 0)), ("glTexCoord2f", (0.5, "0")),
    ("glLineWidth", ("2",)), ("glOrtho", (0, 1, 0, 1, -1, "1")), ("glRasterPos2f", (None, 0)),
    ("glTranslatef", (1.5, True, 2)), ("glTranslatef", (np.float32(1), np.int64(2), ctypes.c_float(3))),
    ("glColor4d", (np.float64(0.5), 0, 0, np.bool_(True))), ("glLightf", ("GL_LIGHT0", "GL_SPOT_EXPONENT", 2)),
]


def outcomes(GL):
    out = []
    for name, args in CALLS:
        args = tuple(getattr(GL, a) if isinstance(a, str) and a.startswith("GL_") else a for a in args)
        try:
            getattr(GL, name)(*args)
            out.append((name, "ok"))
        except Exception as e:
            out.append((name, type(e).__name__, str(e)))
        GL.glGetError()
    return out


@pytest.mark.parametrize("checked", [True, False])
def test_non_numbers_raise_ctypes_argument_error_as_pyopengl(mesa, checked):
    from types import SimpleNamespace
    from softgl import gl
    want = {}
    mesa.render(lambda GL: want.setdefault("mesa", outcomes(GL)), 4, 4)
    gl.create_context(4, 4)
    have = outcomes(SimpleNamespace(**gl_namespace(checked)))
    assert have == want["mesa"]
    assert sum(o[1] == "ArgumentError" for o in have) == 12
