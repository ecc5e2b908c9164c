"""GLU's failures as PyOpenGL 3.1.10 reports them, compared call by call with real PyOpenGL
on Mesa (libGLU): the exception raised (GLUError only from PyOpenGL's NURBS checks, with
its message), the value returned (gluBuild*Mipmaps' codes) and glGetError afterwards
(no GLU call checks GL errors: a GL error a GLU call records stays for glGetError)."""
import numpy as np
import pytest

from softgl import gl
from softgl.pyopengl import errors, gl_namespace, glu_namespace


class Namespace:
    def __init__(self, names):
        self.__dict__.update(names)


GL_CHECKED = Namespace(gl_namespace(True))
GLU = Namespace(glu_namespace())
IMG = np.zeros((4, 4, 4), np.uint8)
KNOTS = [0, 0, 0, 0, 1, 1, 1, 1]
NET = np.zeros((4, 4, 3), np.float32)


def _curve(knots, control):
    def call(GL, glu, n):
        glu.gluBeginCurve(n)
        try:
            return glu.gluNurbsCurve(n, knots, control, GL.GL_MAP1_VERTEX_3)
        finally:
            glu.gluEndCurve(n)
    return call


def _surface(s_knots, t_knots, control):
    def call(GL, glu, n):
        glu.gluBeginSurface(n)
        try:
            return glu.gluNurbsSurface(n, s_knots, t_knots, control, GL.GL_MAP2_VERTEX_3)
        finally:
            glu.gluEndSurface(n)
    return call


CASES = {
    "build2d bad target": lambda GL, glu, n: glu.gluBuild2DMipmaps(
        0x1234, GL.GL_RGBA, 4, 4, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, IMG),
    "build2d bad internal format": lambda GL, glu, n: glu.gluBuild2DMipmaps(
        GL.GL_TEXTURE_2D, 0x1234, 4, 4, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, IMG),
    "build2d bad format": lambda GL, glu, n: glu.gluBuild2DMipmaps(
        GL.GL_TEXTURE_2D, GL.GL_RGBA, 4, 4, 0x1234, GL.GL_UNSIGNED_BYTE, IMG),
    "build2d zero width": lambda GL, glu, n: glu.gluBuild2DMipmaps(
        GL.GL_TEXTURE_2D, GL.GL_RGBA, 0, 4, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, IMG),
    "build1d bad type": lambda GL, glu, n: glu.gluBuild1DMipmaps(GL.GL_TEXTURE_1D, GL.GL_RGBA, 4, GL.GL_RGBA,
                                                                 0x1234, IMG),
    "scale image bad type": lambda GL, glu, n: glu.gluScaleImage(
        GL.GL_RGBA, 4, 4, GL.GL_UNSIGNED_BYTE, IMG, 2, 2, 0x1234, np.zeros(16, np.uint8)),
    "project to infinity": lambda GL, glu, n: glu.gluProject(0, 0, 0, np.zeros((4, 4)), np.zeros((4, 4)),
                                                             [0, 0, 4, 4]),
    "unproject singular": lambda GL, glu, n: glu.gluUnProject(0, 0, 0, np.zeros((4, 4)), np.zeros((4, 4)),
                                                              [0, 0, 4, 4]),
    "sphere of negative radius": lambda GL, glu, n: glu.gluSphere(glu.gluNewQuadric(), -1, 8, 8),
    "bad quadric draw style": lambda GL, glu, n: glu.gluQuadricDrawStyle(glu.gluNewQuadric(), 0x1234),
    "bad tess property": lambda GL, glu, n: glu.gluTessProperty(glu.gluNewTess(), 0x1234, 1),
    "bad tess callback": lambda GL, glu, n: glu.gluTessCallback(glu.gluNewTess(), 0x1234, lambda *a: None),
    "pick matrix of negative width": lambda GL, glu, n: glu.gluPickMatrix(1, 1, -1, 1, [0, 0, 4, 4]),
    "curve, 1D control": _curve(KNOTS, np.zeros(4, np.float32)),
    "curve, 3D control": _curve(KNOTS, np.zeros((4, 3, 1), np.float32)),
    "curve of order 0": _curve([0, 0, 1, 1], np.zeros((4, 3), np.float32)),
    "curve of order 9": _curve([0] * 9 + [1] * 4, np.zeros((4, 3), np.float32)),
    "curve with too few knots": _curve([0, 0, 0, 1, 1], np.zeros((1, 3), np.float32)),
    "curve, knot below the first": _curve([0.5, 0, 0, 0, 1, 1, 1, 1], np.zeros((4, 3), np.float32)),
    "curve, decreasing later (passes)": _curve([0, 0, 0, 0, 1, 1, 0.5, 1], np.zeros((4, 3), np.float32)),
    "curve": _curve(KNOTS, np.zeros((4, 3), np.float32)),
    "surface, 2D control": _surface(KNOTS, KNOTS, np.zeros((4, 3), np.float32)),
    "surface of s order 0": _surface([0, 0, 1, 1], KNOTS, NET),
    "surface of t order 9": _surface(KNOTS, [0] * 9 + [1] * 4, NET),
    "surface, t knot below the first": _surface(KNOTS, [1, 0, 0, 0, 1, 1, 1, 1], NET),
    "surface": _surface(KNOTS, KNOTS, NET),
}


def outcome(GL, glu, call, glu_error):
    """(exception class and, for GLUError, its message; the result if a number; glGetError)."""
    try:
        result, raised = call(GL, glu, glu.gluNewNurbsRenderer()), None
    except glu_error as e:
        result, raised = None, ("GLUError", str(e))
    except Exception as e:   # noqa: BLE001 - the class is what is compared
        result, raised = None, (type(e).__name__,)
    return raised, result if isinstance(result, (int, type(None))) else "value", int(GL.glGetError())


@pytest.mark.parametrize("checking", [True, False], ids=["ERROR_CHECKING", "no ERROR_CHECKING"])
@pytest.mark.parametrize("name", list(CASES))
def test_glu_failures_match_pyopengl(mesa, name, checking):
    import OpenGL
    from OpenGL import _configflags
    from OpenGL import GLU as real_glu
    from OpenGL.error import GLUError
    got = {}
    saved = OpenGL.ERROR_CHECKING, _configflags.ERROR_CHECKING
    # PyOpenGL's NURBS checks read _configflags at the call; softgl's read OpenGL's flag
    OpenGL.ERROR_CHECKING = _configflags.ERROR_CHECKING = checking
    try:
        mesa.render(lambda GL: got.setdefault("mesa", outcome(GL, real_glu, CASES[name], GLUError)), 4, 4)
        gl.create_context(4, 4)
        ours = outcome(GL_CHECKED, GLU, CASES[name], errors.GLUError)
    finally:
        OpenGL.ERROR_CHECKING, _configflags.ERROR_CHECKING = saved
    assert ours == got["mesa"]


def test_a_gl_error_of_a_glu_call_is_raised_by_the_next_gl_call():
    """gluBuild2DMipmaps' bad target is glTexImage2D's GL_INVALID_ENUM: GLU raises nothing,
    the next checked GL call raises it, as in PyOpenGL."""
    gl.create_context(4, 4)
    assert GLU.gluBuild2DMipmaps(0x1234, gl.GL_RGBA, 4, 4, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, IMG) == 0
    with pytest.raises(errors.GLError) as e:
        GL_CHECKED.glClear(gl.GL_COLOR_BUFFER_BIT)
    assert e.value.err == gl.GL_INVALID_ENUM
