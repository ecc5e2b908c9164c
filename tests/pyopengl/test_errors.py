"""PyOpenGL's error checking on softgl's OpenGL.GL: each bad call raises GLError with the
code Mesa gives the same call through real PyOpenGL, naming the call and its arguments;
glGetError is clear afterwards; glBegin/glEnd defer the check to glEnd; with checking off
nothing is raised and glGetError reports the code."""
import pytest

from softgl import gl
from softgl.pyopengl import errors, gl_namespace


class Namespace:
    def __init__(self, names):
        self.__dict__.update(names)


CHECKED = Namespace(gl_namespace(True))
UNCHECKED = Namespace(gl_namespace(False))

# (description, calls): each call is (name, args); the last is the one that fails
BAD_CALLS = [
    ("bad enable", [("glEnable", (0x1234,))]),
    ("bad matrix mode", [("glMatrixMode", (0x0DE1,))]),
    ("negative line width", [("glLineWidth", (-1.0,))]),
    ("pop an empty stack", [("glPopMatrix", ())]),
    ("bad blend factor", [("glBlendFunc", (0x1234, 1))]),
    ("bad texture target", [("glBindTexture", (0x1234, 1))]),
    ("bad light", [("glLightf", (0x1234, 0x1205, 1.0))]),
    ("spot cutoff out of range", [("glLightf", (0x4000, 0x1206, 100.0))]),
    ("bad depth func", [("glDepthFunc", (0x1234,))]),
    ("bad clear bits", [("glClear", (0x1,))]),
    ("glEndList without glNewList", [("glEndList", ())]),
    ("negative viewport", [("glViewport", (0, 0, -1, 4))]),
    ("bad tex env", [("glTexEnvi", (0x2300, 0x2200, 0x1234))]),
    ("read pixels in GL_DOUBLE", [("glReadPixels", (0, 0, 1, 1, 0x1908, 0x140A))]),
]


def codes_and_state(GL, calls, error_class):
    """Run ``calls``; the code each raised GLError carries (0: none), then glGetError."""
    codes = []
    for name, args in calls:
        try:
            getattr(GL, name)(*args)
            codes.append(0)
        except error_class as e:
            codes.append(int(e.err))
    return codes, int(GL.glGetError())


@pytest.mark.parametrize("what, calls", BAD_CALLS, ids=[b[0] for b in BAD_CALLS])
def test_bad_calls_raise_the_code_mesa_raises(mesa, what, calls):
    from OpenGL.error import GLError as PyOpenGLError
    got = {}
    mesa.render(lambda GL: got.setdefault("mesa", codes_and_state(GL, calls, PyOpenGLError)), 4, 4)
    gl.create_context(4, 4)
    ours = codes_and_state(CHECKED, calls, errors.GLError)
    assert ours == got["mesa"]
    assert ours[0][-1] != 0 and ours[1] == 0             # raised, and glGetError is clear afterwards


def test_the_error_names_the_call_and_its_arguments():
    gl.create_context(4, 4)
    with pytest.raises(errors.GLError) as e:
        CHECKED.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, 0x1234)
    err = e.value
    assert err.err == gl.GL_INVALID_ENUM and err.description == b"invalid enumerant"
    assert err.baseOperation.__name__ == "glTexParameteri"
    assert err.pyArgs == (gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, 0x1234)
    text = str(err)
    assert "glTexParameteri" in text and "invalid enumerant" in text and "4660" in text
    assert isinstance(err, errors.Error) and CHECKED.GLError is errors.GLError is CHECKED.GLerror


def test_begin_end_defers_the_check_to_glend(mesa):
    """Errors inside glBegin/glEnd raise at glEnd, as PyOpenGL's onBegin/onEnd do."""
    from OpenGL.error import GLError as PyOpenGLError

    def block(GL, error_class):
        raised = []
        try:
            GL.glBegin(GL.GL_TRIANGLES)
            GL.glVertex2f(0, 0)
            GL.glMatrixMode(GL.GL_MODELVIEW)              # not allowed between glBegin and glEnd
            raised.append("no")
            GL.glEnd()
        except error_class as e:
            raised.append((e.baseOperation.__name__, int(e.err)))
        return raised, int(GL.glGetError())
    got = {}
    mesa.render(lambda GL: got.setdefault("mesa", block(GL, PyOpenGLError)), 4, 4)
    gl.create_context(4, 4)
    assert block(CHECKED, errors.GLError) == got["mesa"] == (["no", ("glEnd", gl.GL_INVALID_OPERATION)], 0)


def test_unchecked_calls_record_the_code_for_glgeterror():
    gl.create_context(4, 4)
    UNCHECKED.glEnable(0x1234)
    assert UNCHECKED.glGetError() == gl.GL_INVALID_ENUM
    assert UNCHECKED.glGetError() == gl.GL_NO_ERROR


def test_softgl_gl_itself_still_records_and_never_raises():
    gl.create_context(4, 4)
    gl.glEnable(0x1234)
    assert gl.glGetError() == gl.GL_INVALID_ENUM


def test_good_calls_pass_through_with_their_results():
    gl.create_context(4, 4)
    CHECKED.glClearColor(1.0, 0.0, 0.0, 1.0)
    CHECKED.glClear(gl.GL_COLOR_BUFFER_BIT)
    assert list(CHECKED.glGetFloatv(gl.GL_COLOR_CLEAR_VALUE)) == [1.0, 0.0, 0.0, 1.0]
    assert CHECKED.glReadPixels(0, 0, 1, 1, gl.GL_RGB, gl.GL_UNSIGNED_BYTE) == b"\xff\x00\x00"


def test_glget_fills_an_output_array_as_pyopengl(mesa):
    import ctypes

    import numpy as np

    def state(GL):
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glLoadIdentity()
        GL.glTranslatef(1.0, 2.0, 3.0)
        m = (ctypes.c_float * 16)()
        got = GL.glGetFloatv(GL.GL_MODELVIEW_MATRIX, m)
        a = np.zeros(4, np.int32)
        GL.glGetIntegerv(GL.GL_VIEWPORT, a)
        return got is m, list(m), a.tolist()
    ref = {}
    mesa.render(lambda GL: ref.setdefault("mesa", state(GL)), 4, 4)
    gl.create_context(4, 4)
    gl.glViewport(0, 0, 4, 4)
    assert state(CHECKED) == ref["mesa"]


@pytest.mark.parametrize("names", [CHECKED, UNCHECKED], ids=["checked", "unchecked"])
def test_ctypes_scalars_are_numbers(compare, names):
    """PyOpenGL passes ctypes scalars (GLfloat(0.5), GLint(2)) to C as their values."""
    import ctypes

    def draw(GL):
        G = names if GL is gl else GL
        G.glClearColor(ctypes.c_float(0.25), 0.5, ctypes.c_float(0.75), 1.0)
        G.glClear(GL.GL_COLOR_BUFFER_BIT)
        G.glMatrixMode(GL.GL_MODELVIEW)
        G.glTranslatef(ctypes.c_float(0.25), 0.0, 0.0)
        G.glRotated(ctypes.c_double(30.0), 0.0, 0.0, 1.0)
        G.glBegin(GL.GL_TRIANGLES)
        G.glColor3f(1.0, ctypes.c_float(0.5), 0.0)
        for x, y in ((-0.5, -0.5), (0.5, -0.5), (0.0, 0.5)):
            G.glVertex2f(ctypes.c_float(x), y)
        G.glEnd()
    compare(draw, 32, 32)
