"""glDrawBuffer(GL_FRONT_AND_BACK) on a double-buffered context draws each fragment into
both buffers, blended, logic-opped and masked against each buffer's own colour, with the
depth and stencil tests and writes done once (GL 2.1 section 4.2.1).

Mesa's reference: OSMesa has no back buffer, so Mesa draws into a framebuffer object with
two colour attachments, glDrawBuffers(ATTACHMENT0, ATTACHMENT1), which is the same
fragment-by-fragment rule for two colour buffers sharing a depth and stencil buffer;
attachment 0 stands for the back buffer and 1 for the front. The two start with
different pictures, so every operation that reads the destination shows whether each
buffer got its own result."""
import numpy as np
import pytest

from ..conftest import assert_images_match

W, H = 64, 48
BITS = bytes([0b10110110] * 16)
IMAGE = np.dstack([np.tile(np.linspace(0, 255, 16, dtype=np.uint8), (8, 1))] * 3 + [np.full((8, 16), 128, np.uint8)])


def _scene(gl):
    """What is drawn into both buffers at once."""
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glColor4f(0.9, 0.2, 0.1, 0.5)
    gl.glRectf(4, 4, 40, 30)                              # replaces, writes depth 0.5
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glColor4f(0.1, 0.8, 0.3, 0.6)
    gl.glBegin(gl.GL_TRIANGLES)                           # blended over each buffer's own colour
    gl.glVertex3f(20, 10, -0.2); gl.glVertex3f(60, 14, -0.2); gl.glVertex3f(36, 44, -0.2)
    gl.glEnd()
    gl.glColor4f(1, 1, 1, 1)
    gl.glRectf(10, 20, 50, 40)                            # depth 0.5: fails where the triangle won
    gl.glDisable(gl.GL_BLEND)
    gl.glEnable(gl.GL_COLOR_LOGIC_OP)
    gl.glLogicOp(gl.GL_XOR)
    gl.glColor3f(0.5, 0.25, 1.0)
    gl.glBegin(gl.GL_LINES)
    gl.glVertex3f(0, 2, -0.9); gl.glVertex3f(64, 46, -0.9)
    gl.glEnd()
    gl.glDisable(gl.GL_COLOR_LOGIC_OP)
    gl.glColorMask(True, False, True, True)
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glScissor(44, 0, 20, 12)
    gl.glClearColor(0.7, 0.7, 0.7, 0.7)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)                    # green kept from each buffer
    gl.glDisable(gl.GL_SCISSOR_TEST)
    gl.glColorMask(True, True, True, True)
    gl.glDisable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_BLEND)
    gl.glColor4f(1.0, 1.0, 0.0, 0.5)
    gl.glRasterPos2i(2, 40)
    gl.glBitmap(16, 8, 0, 0, 0, 0, BITS)                  # blended bitmap
    gl.glRasterPos2i(44, 30)
    gl.glDrawPixels(16, 8, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, IMAGE)
    gl.glDisable(gl.GL_BLEND)


def _start(gl, select):
    """Different pictures in the two buffers: ``select(k)`` makes buffer k (0 back, 1 front) the only one drawn."""
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, W, 0, H, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    for k, colour in enumerate(((0.2, 0.3, 0.8, 1.0), (0.9, 0.9, 0.2, 0.25))):
        select(k)
        gl.glClearColor(*colour)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glColor4f(1 - colour[0], colour[2], 0.5, 1.0)
        gl.glRectf(8 + 30 * k, 0, 24 + 30 * k, H)         # a stripe where the other has none
    gl.glClear(gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)


def _read(gl):
    px = gl.glReadPixels(0, 0, W, H, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    return np.frombuffer(bytes(px), np.uint8).reshape(H, W, 4)[::-1].copy()


def _mesa_buffers(GL):
    fbo = GL.glGenFramebuffers(1)
    GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, fbo)
    colours = GL.glGenRenderbuffers(2)
    for k, rb in enumerate(colours):
        GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, rb)
        GL.glRenderbufferStorage(GL.GL_RENDERBUFFER, GL.GL_RGBA8, W, H)
        GL.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, GL.GL_COLOR_ATTACHMENT0 + k, GL.GL_RENDERBUFFER, rb)
    depth = GL.glGenRenderbuffers(1)
    GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, depth)
    GL.glRenderbufferStorage(GL.GL_RENDERBUFFER, GL.GL_DEPTH24_STENCIL8, W, H)
    GL.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, GL.GL_DEPTH_STENCIL_ATTACHMENT, GL.GL_RENDERBUFFER, depth)
    assert GL.glCheckFramebufferStatus(GL.GL_FRAMEBUFFER) == GL.GL_FRAMEBUFFER_COMPLETE
    _start(GL, lambda k: GL.glDrawBuffer(GL.GL_COLOR_ATTACHMENT0 + k))
    GL.glDrawBuffers(2, [GL.GL_COLOR_ATTACHMENT0, GL.GL_COLOR_ATTACHMENT1])
    _scene(GL)
    out = []
    for k in range(2):
        GL.glReadBuffer(GL.GL_COLOR_ATTACHMENT0 + k)
        out.append(_read(GL))
    return out


def _softgl_buffers():
    from softgl import gl
    gl.create_context(W, H, double_buffered=True)
    gl.glViewport(0, 0, W, H)
    _start(gl, lambda k: gl.glDrawBuffer((gl.GL_BACK, gl.GL_FRONT)[k]))
    gl.glDrawBuffer(gl.GL_FRONT_AND_BACK)
    _scene(gl)
    out = []
    for name in (gl.GL_BACK, gl.GL_FRONT):
        gl.glReadBuffer(name)
        out.append(_read(gl))
    assert gl.glGetError() == gl.GL_NO_ERROR
    return out


def test_front_and_back_draws_each_buffer_as_mesa_draws_two(mesa):
    got = {}
    mesa.render(lambda GL: got.setdefault("mesa", _mesa_buffers(GL)), W, H)
    ours = _softgl_buffers()
    for name, want, have in zip(("back", "front"), got["mesa"], ours):
        assert_images_match(f"front_and_back_{name}", want, have)
    # the two buffers differ where they started different: each got its own blend
    assert (ours[0] != ours[1]).any(axis=2).mean() > 0.3


def test_depth_and_occlusion_count_once():
    """Analytic: the second buffer's pass sees the depth as it was, and a query counts each
    fragment once: a 10 x 10 rectangle passes 100 samples and writes its depth."""
    from softgl import gl
    gl.create_context(16, 16, double_buffered=True)
    gl.glViewport(0, 0, 16, 16)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glOrtho(0, 16, 0, 16, -1, 1)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDrawBuffer(gl.GL_FRONT_AND_BACK)
    query = gl.glGenQueries(1)
    gl.glBeginQuery(gl.GL_SAMPLES_PASSED, query)
    gl.glColor3f(1, 0, 0)
    gl.glRectf(0, 0, 10, 10)
    gl.glEndQuery(gl.GL_SAMPLES_PASSED)
    assert gl.glGetQueryObjectuiv(query, gl.GL_QUERY_RESULT) == 100
    for name in (gl.GL_BACK, gl.GL_FRONT):
        gl.glReadBuffer(name)
        assert _read_pixel(gl, 5, 5) == [255, 0, 0, 255]
    depth = gl.glReadPixels(5, 5, 1, 1, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT)
    assert float(np.asarray(depth).reshape(-1)[0]) == pytest.approx(0.5, abs=1e-6)


def _read_pixel(gl, x, y):
    return np.frombuffer(gl.glReadPixels(x, y, 1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE), np.uint8).tolist()
