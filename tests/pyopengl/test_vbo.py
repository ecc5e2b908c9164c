"""``OpenGL.arrays.vbo`` on softgl's buffer objects: one program drawn from VBOs through real
PyOpenGL's VBO class on Mesa and through softgl's (softgl.pyopengl.vbo) on softgl, frame
by frame, and the VBO's own state (names, sizes, the buffer's bytes, usage and target
strings, errors) compared call by call."""
import ctypes

import numpy as np
import pytest

from ..conftest import assert_images_match
from softgl import gl
from softgl.pyopengl import gl_namespace, vbo as softgl_vbo

W, H = 64, 48


class Namespace:
    def __init__(self, names):
        self.__dict__.update(names)


CHECKED = Namespace(gl_namespace(True))


def _interleaved():
    """Two triangles: x, y, z, r, g, b per vertex (float32, 24 bytes a vertex)."""
    return np.array([[-0.9, -0.9, 0, 1, 0, 0], [0.0, -0.9, 0, 0, 1, 0], [-0.45, 0.6, 0, 0, 0, 1],
                     [0.1, -0.5, 0, 1, 1, 0], [0.9, -0.5, 0, 0, 1, 1], [0.5, 0.9, 0, 1, 0, 1]], np.float32)


def program(GL, vbo, frames):
    """Frames drawn from VBOs; ``frames(GL)`` keeps one."""
    data = _interleaved()
    v = vbo.VBO(data)                                   # GL_DYNAMIC_DRAW, GL_ARRAY_BUFFER
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glEnableClientState(GL.GL_COLOR_ARRAY)
    with v:
        GL.glVertexPointer(3, GL.GL_FLOAT, 24, v)
        GL.glColorPointer(3, GL.GL_FLOAT, 24, v + 12)
        GL.glDrawArrays(GL.GL_TRIANGLES, 0, len(v))
    frames(GL)
    v[0:3] = data[0:3] * np.array([0.5, 0.5, 1, 0.2, 0.2, 1], np.float32)   # rows 0-2 via glBufferSubData
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    v.bind()
    GL.glVertexPointer(3, GL.GL_FLOAT, 24, v)
    GL.glColorPointer(3, GL.GL_FLOAT, 24, (v + 6) + 6)    # a VBOOffset plus an int
    GL.glDrawArrays(GL.GL_TRIANGLES, 0, 6)
    v.unbind()
    frames(GL)
    # an index buffer (target and usage as ARB strings) and glDrawElements from it
    indices = vbo.VBO(np.array([3, 4, 5, 0, 1, 2], np.uint16), usage="GL_STATIC_DRAW_ARB",
                      target="GL_ELEMENT_ARRAY_BUFFER_ARB")
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    v.set_array(_interleaved()[::-1].copy())            # whole array again via glBufferData
    v.bind()
    GL.glVertexPointer(3, GL.GL_FLOAT, 24, v)
    GL.glColorPointer(3, GL.GL_FLOAT, 24, v + 12)
    indices.bind()
    GL.glDrawElements(GL.GL_TRIANGLES, 3, GL.GL_UNSIGNED_SHORT, indices)
    GL.glDrawElements(GL.GL_TRIANGLES, 3, GL.GL_UNSIGNED_SHORT, indices + 6)
    indices.unbind()
    v.unbind()
    frames(GL)
    # a VBO of positions only, given to the typed pointer call
    positions = vbo.VBO(np.ascontiguousarray(_interleaved()[:, :3] * 0.5))
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glDisableClientState(GL.GL_COLOR_ARRAY)
    GL.glColor3f(0.8, 0.6, 0.2)
    with positions:
        GL.glVertexPointerf(positions)
        GL.glDrawArrays(GL.GL_TRIANGLES, 0, 6)
    frames(GL)
    state = [int(GL.glGetIntegerv(GL.GL_ARRAY_BUFFER_BINDING)),
             int(GL.glGetIntegerv(GL.GL_ELEMENT_ARRAY_BUFFER_BINDING)), v.target, v.usage, indices.target, indices.usage, v.size, len(v), v.shape, int(v) > 0,
             int(indices) != int(v), v.copied]
    with v:
        state.append(int(GL.glGetBufferParameteriv(GL.GL_ARRAY_BUFFER, GL.GL_BUFFER_SIZE)))
        state.append(np.frombuffer(bytes(GL.glGetBufferSubData(GL.GL_ARRAY_BUFFER, 0, 48)), np.float32).tolist())
    name = int(v)
    v.delete()
    state.append((bool(GL.glIsBuffer(name)), v.buffers))
    for b in (indices, positions):
        b.delete()
    assert GL.glGetError() == 0
    return state


def test_a_program_drawing_from_vbos_matches_pyopengl_on_mesa(mesa):
    from OpenGL.arrays import vbo as real_vbo
    got = {"mesa": [], "softgl": []}

    def keep(name):
        def frame(GL):
            GL.glFinish()
            px = GL.glReadPixels(0, 0, W, H, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
            got[name].append(np.frombuffer(bytes(px), np.uint8).reshape(H, W, 4)[::-1].copy())
        return frame
    state = {}
    mesa.render(lambda GL: state.setdefault("mesa", program(GL, real_vbo, keep("mesa"))), W, H)
    gl.create_context(W, H)
    gl.glViewport(0, 0, W, H)
    state["softgl"] = program(CHECKED, softgl_vbo, keep("softgl"))
    assert len(got["softgl"]) == len(got["mesa"]) == 4
    for k, (want, have) in enumerate(zip(got["mesa"], got["softgl"])):
        assert (want[..., :3] > 0).any(axis=2).mean() > 0.05, f"frame {k} drew nothing"
        assert_images_match(f"vbo_frame_{k}", want, have)
    assert state["softgl"] == state["mesa"]


def test_vbo_bad_input_is_refused():
    gl.create_context(4, 4)
    v = softgl_vbo.VBO(np.zeros((4, 3), np.float32), usage="GL_NOT_A_USAGE")
    with pytest.raises(ValueError, match="GL_NOT_A_USAGE"):
        v.bind()
    v = softgl_vbo.VBO(np.zeros((4, 3), np.float32))
    with pytest.raises(TypeError):
        v + 1.5                                                  # noqa: B018
    with pytest.raises(NotImplementedError):
        v[::2] = np.zeros((2, 3), np.float32)
    with pytest.raises(RuntimeError):
        v.copy_data()                                            # no buffer yet


def test_mapvbo_maps_the_buffer():
    gl.create_context(4, 4)
    v = softgl_vbo.VBO(np.arange(8, dtype=np.uint8))
    v.bind()
    mapped = softgl_vbo.mapVBO(v)
    assert mapped.tolist() == list(range(8))
    mapped[0] = 42
    del mapped
    assert gl.glUnmapBuffer(gl.GL_ARRAY_BUFFER) is None and gl.glGetError() == gl.GL_INVALID_OPERATION
    assert bytes(gl.glGetBufferSubData(gl.GL_ARRAY_BUFFER, 0, 1)) == b"\x2a"
    assert isinstance(v._as_parameter_, ctypes.c_void_p)
