"""Front and back colour buffers: glDrawBuffer / glReadBuffer names, errors and state
against Mesa's single-buffered OSMesa context, drawing into and reading from each name
there, and a double-buffered context's swap checked analytically."""
import numpy as np
import pytest

from ..conftest import render_softgl, assert_images_match

NAMES = ["GL_NONE", "GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK", "GL_LEFT", "GL_RIGHT", "GL_FRONT_LEFT",
         "GL_FRONT_RIGHT", "GL_BACK_LEFT", "GL_BACK_RIGHT", "GL_AUX0", "GL_AUX3", "GL_TEXTURE_2D"]


def _buffer_answers(gl):
    """Per call and name: the error it sets and the buffer glGet then names."""
    from OpenGL import error
    out = []
    for call, query in (("glDrawBuffer", gl.GL_DRAW_BUFFER), ("glReadBuffer", gl.GL_READ_BUFFER)):
        for name in NAMES:
            try:
                getattr(gl, call)(getattr(gl, name))
                err = int(gl.glGetError())
            except error.GLError as e:
                err = int(e.err)
            out.append((call, name, err, int(gl.glGetIntegerv(query))))
        getattr(gl, call)(gl.GL_FRONT)
    out.append(("doublebuffer", int(gl.glGetIntegerv(gl.GL_DOUBLEBUFFER)), int(gl.glGetIntegerv(gl.GL_AUX_BUFFERS))))
    return out


def test_buffer_names_match_mesa(mesa):
    got = {}
    mesa.render(lambda gl: got.setdefault("mesa", _buffer_answers(gl)), 8, 8)
    from softgl import gl
    gl.create_context(8, 8)
    assert _buffer_answers(gl) == got["mesa"]


def draw_into_each_name(gl):
    """A single-buffered context: every left buffer name draws into the one buffer; GL_NONE
    draws nowhere; glCopyPixels and glReadPixels read it through any name."""
    gl.glClearColor(0.1, 0.2, 0.3, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, 64, 0, 48, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    for k, name in enumerate((gl.GL_FRONT, gl.GL_BACK, gl.GL_FRONT_AND_BACK, gl.GL_LEFT, gl.GL_NONE, gl.GL_BACK_LEFT)):
        gl.glDrawBuffer(name)
        gl.glColor3f(0.15 * k, 1.0 - 0.15 * k, 0.5)
        gl.glRectf(2 + 10 * k, 2, 10 + 10 * k, 20)
    gl.glDrawBuffer(gl.GL_FRONT)
    gl.glReadBuffer(gl.GL_BACK)
    gl.glRasterPos2i(2, 25)
    gl.glCopyPixels(2, 2, 60, 18, gl.GL_COLOR)
    gl.glReadBuffer(gl.GL_FRONT)


def test_single_buffered_drawing_matches_mesa(mesa):
    ref = mesa.render(draw_into_each_name, 64, 48)
    assert_images_match("buffers_single", ref, render_softgl(draw_into_each_name, 64, 48))


def _pixel(gl, x, y):
    return np.frombuffer(gl.glReadPixels(x, y, 1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE), np.uint8).tolist()


def test_double_buffered_swap():
    from softgl import gl
    gl.create_context(16, 12, double_buffered=True)
    assert gl.glGetIntegerv(gl.GL_DOUBLEBUFFER) == 1
    assert gl.glGetIntegerv(gl.GL_DRAW_BUFFER) == gl.GL_BACK
    assert gl.glGetIntegerv(gl.GL_READ_BUFFER) == gl.GL_BACK
    gl.glClearColor(1.0, 0.0, 0.0, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    assert _pixel(gl, 3, 3) == [255, 0, 0, 255]             # the back buffer is read
    assert gl.read_image()[5, 5].tolist() == [0, 0, 0, 0]   # the window (front) is not drawn yet
    gl.swap_buffers()
    assert gl.read_image()[5, 5].tolist() == [255, 0, 0, 255]
    gl.glDrawBuffer(gl.GL_FRONT)
    gl.glClearColor(0.0, 0.0, 1.0, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    assert gl.read_image()[5, 5].tolist() == [0, 0, 255, 255]
    assert _pixel(gl, 3, 3) == [255, 0, 0, 255]             # the back still red
    gl.glReadBuffer(gl.GL_FRONT)
    assert _pixel(gl, 3, 3) == [0, 0, 255, 255]
    gl.glDrawBuffer(gl.GL_FRONT_AND_BACK)
    gl.glClearColor(0.0, 1.0, 0.0, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    assert _pixel(gl, 3, 3) == [0, 255, 0, 255]
    gl.glReadBuffer(gl.GL_BACK)
    assert _pixel(gl, 3, 3) == [0, 255, 0, 255]
    gl.glDrawBuffer(gl.GL_NONE)
    gl.glClearColor(1.0, 1.0, 1.0, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    assert _pixel(gl, 3, 3) == [0, 255, 0, 255]
    assert gl.glGetError() == gl.GL_NO_ERROR


def test_glut_double_window_swaps():
    """A GLUT_DOUBLE window shows a frame only once it swaps; each swap shows the back buffer."""
    from softgl import gl, glut
    glut.glutInitDisplayMode(glut.GLUT_DOUBLE | glut.GLUT_RGBA)
    glut.glutInitWindowSize(8, 8)
    glut.glutCreateWindow(b"double")
    assert gl.glGetIntegerv(gl.GL_DOUBLEBUFFER) == 1
    gl.glClearColor(0.0, 0.0, 1.0, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    assert gl.read_image()[0, 0].tolist() == [0, 0, 0, 0]
    glut.glutSwapBuffers()
    assert gl.read_image()[0, 0].tolist() == [0, 0, 255, 255]
    glut.glutInitDisplayMode(glut.GLUT_SINGLE | glut.GLUT_RGBA)


NONE_CASES = {
    "read_color": lambda gl: gl.glReadPixels(0, 0, 1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE),
    "read_depth": lambda gl: gl.glReadPixels(0, 0, 1, 1, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT),
    "copy_color": lambda gl: gl.glCopyPixels(0, 0, 1, 1, gl.GL_COLOR),
    "copy_depth": lambda gl: gl.glCopyPixels(0, 0, 1, 1, gl.GL_DEPTH),
}


@pytest.mark.parametrize("case", list(NONE_CASES))
def test_read_buffer_none_errors_match_mesa(mesa, case):
    from OpenGL import error

    def mesa_error(gl):
        gl.glReadBuffer(gl.GL_NONE)
        try:
            NONE_CASES[case](gl)
            err = int(gl.glGetError())
        except error.GLError as e:
            err = int(e.err)
        gl.glReadBuffer(gl.GL_FRONT)
        return err
    got = {}
    mesa.render(lambda gl: got.setdefault("mesa", mesa_error(gl)), 4, 4)
    from softgl import gl
    gl.create_context(4, 4)
    gl.glReadBuffer(gl.GL_NONE)
    NONE_CASES[case](gl)
    assert gl.glGetError() == got["mesa"]


def _draw_buffers_answers(gl):
    """glDrawBuffers into the window and into a framebuffer object: per call, the error it
    sets and GL_DRAW_BUFFER0..3 after it; GL_MAX_DRAW_BUFFERS; glPushAttrib's round trip."""
    from OpenGL import error

    def state():
        return [int(gl.glGetIntegerv(gl.GL_DRAW_BUFFER0 + k)) for k in range(4)] + [
            int(gl.glGetIntegerv(gl.GL_DRAW_BUFFER))]

    out = [("max", int(gl.glGetIntegerv(gl.GL_MAX_DRAW_BUFFERS)))]

    def call(*names, n=None):
        try:
            gl.glDrawBuffers(len(names) if n is None else n, list(names) or [gl.GL_NONE])
            err = int(gl.glGetError())
        except error.GLError as e:
            err = int(e.err)
        out.append((names, n, err, state()))

    A = [gl.GL_COLOR_ATTACHMENT0 + k for k in range(10)]
    for target in ("window", "object"):
        if target == "object":
            fbo = gl.glGenFramebuffers(1)
            gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, fbo)
            for k in range(3):
                rb = gl.glGenRenderbuffers(1)
                gl.glBindRenderbuffer(gl.GL_RENDERBUFFER, rb)
                gl.glRenderbufferStorage(gl.GL_RENDERBUFFER, gl.GL_RGBA8, 8, 8)
                gl.glFramebufferRenderbuffer(gl.GL_FRAMEBUFFER, A[k], gl.GL_RENDERBUFFER, rb)
        out.append((target, state()))
        call(gl.GL_FRONT_LEFT)
        call(gl.GL_NONE, gl.GL_FRONT_LEFT)
        call(gl.GL_BACK_LEFT)
        call(gl.GL_FRONT_LEFT, gl.GL_BACK_LEFT)
        call(gl.GL_BACK)
        call(gl.GL_FRONT_AND_BACK)
        call(gl.GL_LEFT)
        call(gl.GL_FRONT_RIGHT)
        call(gl.GL_AUX0)
        call(A[0], A[2], A[1])
        call(A[1], gl.GL_NONE, A[0])
        call(A[1], A[1])
        call(gl.GL_NONE, gl.GL_NONE)
        call(A[8])
        call(gl.GL_TEXTURE_2D)
        call(A[0], n=-1)
        call(*A[:9])
        call(*A[:8])
        call(A[2], A[0])
        gl.glPushAttrib(gl.GL_COLOR_BUFFER_BIT)
        gl.glDrawBuffer(A[0] if target == "object" else gl.GL_FRONT)
        out.append(("changed", state()))
        gl.glPopAttrib()
        out.append(("popped", state()))
        gl.glDrawBuffer(A[1] if target == "object" else gl.GL_FRONT)
        out.append(("glDrawBuffer", int(gl.glGetError()), state()))
    gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, 0)
    out.append(("window again", state()))
    return out


def test_draw_buffers_names_errors_and_state_match_mesa(mesa):
    got = {}
    mesa.render(lambda gl: got.setdefault("mesa", _draw_buffers_answers(gl)), 8, 8)
    from softgl import gl
    gl.create_context(8, 8)
    mine = _draw_buffers_answers(gl)
    assert [m for m, r in zip(mine, got["mesa"]) if m != r] == []
    assert mine == got["mesa"]
