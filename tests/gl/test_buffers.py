"""Buffer objects (softgl.gl.buffers) and the draws that read them, against Mesa llvmpipe."""
import ctypes

import numpy as np
import pytest

from tests.conftest import render_softgl

from .programs import setup_2d

# a fan of 6 triangles around (48, 36), interleaved x, y (float32) + r, g, b, a (ubyte)
_ANGLES = np.linspace(0, 2 * np.pi, 8)[:7]
POSITIONS = np.concatenate([[[48.0, 36.0]], np.stack([48 + 40 * np.cos(_ANGLES), 36 + 30 * np.sin(_ANGLES)], 1)])
COLOURS = np.array([[255, 255, 255, 255]] + [[(50 * k) % 256, (90 * k) % 256, 255 - 30 * k, 255] for k in range(7)],
                   np.uint8)
INDICES = np.array([[0, k, k + 1] for k in range(1, 7)], np.uint16).reshape(-1)


def interleaved():
    rec = np.zeros(len(POSITIONS), [("p", np.float32, 2), ("c", np.uint8, 4)])
    rec["p"], rec["c"] = POSITIONS, COLOURS
    return rec.view(np.uint8).reshape(-1)          # 12 bytes per vertex


def _offset(gl, n):
    return ctypes.c_void_p(n) if n else None


def draw_from_buffers(gl):
    setup_2d(gl)
    vbo, ibo = gl.glGenBuffers(2)
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, int(vbo))
    gl.glBufferData(gl.GL_ARRAY_BUFFER, interleaved().nbytes, interleaved(), gl.GL_STATIC_DRAW)
    gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, int(ibo))
    gl.glBufferData(gl.GL_ELEMENT_ARRAY_BUFFER, INDICES.nbytes, INDICES, gl.GL_STATIC_DRAW)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glVertexPointer(2, gl.GL_FLOAT, 12, None)
    gl.glColorPointer(4, gl.GL_UNSIGNED_BYTE, 12, ctypes.c_void_p(8))
    gl.glDrawElements(gl.GL_TRIANGLES, 9, gl.GL_UNSIGNED_SHORT, None)            # the first 3 triangles
    gl.glDrawElements(gl.GL_TRIANGLES, 9, gl.GL_UNSIGNED_SHORT, ctypes.c_void_p(18))   # the last 3
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 0)
    gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, 0)
    gl.glDisableClientState(gl.GL_COLOR_ARRAY)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)


def draw_from_client_arrays(gl):
    setup_2d(gl)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, POSITIONS.astype(np.float32))
    gl.glColorPointer(4, gl.GL_UNSIGNED_BYTE, 0, COLOURS)
    gl.glDrawElements(gl.GL_TRIANGLES, 18, gl.GL_UNSIGNED_SHORT, INDICES)
    gl.glDisableClientState(gl.GL_COLOR_ARRAY)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)


def test_buffer_sourced_arrays_match_mesa(compare):
    compare(draw_from_buffers)


def test_buffer_sourced_arrays_draw_exactly_as_client_arrays():
    a = render_softgl(draw_from_buffers, 96, 72)
    b = render_softgl(draw_from_client_arrays, 96, 72)
    assert (a != 0).any() and np.array_equal(a, b)


def draw_through_mapping(gl):
    """Fill a buffer through glMapBuffer's pointer and draw it with glDrawArrays; then
    glBufferSubData the colours of the second half."""
    setup_2d(gl)
    vbo = int(gl.glGenBuffers(1))
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, vbo)
    fan = interleaved().reshape(-1, 12)[np.r_[0, 1, 2, 0, 3, 4, 0, 5, 6]].reshape(-1)
    gl.glBufferData(gl.GL_ARRAY_BUFFER, fan.nbytes, None, gl.GL_DYNAMIC_DRAW)
    address = gl.glMapBuffer(gl.GL_ARRAY_BUFFER, gl.GL_WRITE_ONLY)
    ctypes.memmove(address, fan.ctypes.data, fan.nbytes)
    assert gl.glUnmapBuffer(gl.GL_ARRAY_BUFFER)
    red = np.array([255, 0, 0, 255], np.uint8)
    for v in range(6, 9):
        gl.glBufferSubData(gl.GL_ARRAY_BUFFER, 12 * v + 8, 4, red)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glVertexPointer(2, gl.GL_FLOAT, 12, ctypes.c_void_p(0))
    gl.glColorPointer(4, gl.GL_UNSIGNED_BYTE, 12, ctypes.c_void_p(8))
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, 9)
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 0)
    gl.glDisableClientState(gl.GL_COLOR_ARRAY)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)


def test_writes_through_the_mapping_reach_the_buffer(compare):
    ref, got = compare(draw_through_mapping)
    assert (got[..., 0] == 255).sum() > 100


def _code(GL, call, *args):
    """(result, GL error code) of one call on either implementation: PyOpenGL raises GLError
    for an error (taking the code off GL's flag), softgl sets the flag."""
    try:
        result = call(*args)
    except Exception as e:          # PyOpenGL's GLError
        if not hasattr(e, "err"):
            raise
        return None, int(e.err)
    return result, int(GL.glGetError())


def buffer_error_script(GL):
    """Mesa's errors and answers for misuse of buffer objects, as (label, code, value) rows."""
    rows = []

    def run(label, call, *args, keep=False):
        result, code = _code(GL, call, *args)
        value = None
        if keep and code == 0:
            value = np.asarray(result).reshape(-1).astype(np.int64).tolist()[:1]
        rows.append((label, code, value))

    b = int(GL.glGenBuffers(1))
    run("isbuffer before bind", GL.glIsBuffer, b, keep=True)
    run("bind bad target", GL.glBindBuffer, GL.GL_TEXTURE_2D, b)
    run("bind", GL.glBindBuffer, GL.GL_ARRAY_BUFFER, b)
    run("isbuffer after bind", GL.glIsBuffer, b, keep=True)
    run("data", GL.glBufferData, GL.GL_ARRAY_BUFFER, 16, np.arange(16, dtype=np.uint8), GL.GL_STATIC_DRAW)
    run("data negative size", GL.glBufferData, GL.GL_ARRAY_BUFFER, -1, None, GL.GL_STATIC_DRAW)
    run("data bad usage", GL.glBufferData, GL.GL_ARRAY_BUFFER, 16, None, GL.GL_TEXTURE_2D)
    run("data bad target", GL.glBufferData, GL.GL_TEXTURE_2D, 16, None, GL.GL_STATIC_DRAW)
    run("subdata out of range", GL.glBufferSubData, GL.GL_ARRAY_BUFFER, 10, 8, b"abcdefgh")
    run("subdata negative offset", GL.glBufferSubData, GL.GL_ARRAY_BUFFER, -1, 4, b"abcd")
    run("subdata", GL.glBufferSubData, GL.GL_ARRAY_BUFFER, 4, 4, b"abcd")
    run("get subdata out of range", GL.glGetBufferSubData, GL.GL_ARRAY_BUFFER, 10, 8)
    run("get subdata", GL.glGetBufferSubData, GL.GL_ARRAY_BUFFER, 4, 1, keep=True)
    for pname in ("GL_BUFFER_SIZE", "GL_BUFFER_USAGE", "GL_BUFFER_ACCESS", "GL_BUFFER_MAPPED"):
        run(pname, GL.glGetBufferParameteriv, GL.GL_ARRAY_BUFFER, getattr(GL, pname), keep=True)
    run("parameter bad pname", GL.glGetBufferParameteriv, GL.GL_ARRAY_BUFFER, GL.GL_TEXTURE_2D)
    run("map bad access", GL.glMapBuffer, GL.GL_ARRAY_BUFFER, GL.GL_STATIC_DRAW)
    run("map", GL.glMapBuffer, GL.GL_ARRAY_BUFFER, GL.GL_READ_ONLY)
    run("mapped", GL.glGetBufferParameteriv, GL.GL_ARRAY_BUFFER, GL.GL_BUFFER_MAPPED, keep=True)
    run("access", GL.glGetBufferParameteriv, GL.GL_ARRAY_BUFFER, GL.GL_BUFFER_ACCESS, keep=True)
    run("map twice", GL.glMapBuffer, GL.GL_ARRAY_BUFFER, GL.GL_READ_ONLY)
    run("subdata while mapped", GL.glBufferSubData, GL.GL_ARRAY_BUFFER, 0, 4, b"abcd")
    run("get subdata while mapped", GL.glGetBufferSubData, GL.GL_ARRAY_BUFFER, 0, 4)
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glVertexPointer(2, GL.GL_FLOAT, 0, None)
    run("draw from a mapped buffer", GL.glDrawArrays, GL.GL_TRIANGLES, 0, 2)   # Mesa 22: no error
    GL.glDisableClientState(GL.GL_VERTEX_ARRAY)
    run("unmap", GL.glUnmapBuffer, GL.GL_ARRAY_BUFFER)
    run("unmap twice", GL.glUnmapBuffer, GL.GL_ARRAY_BUFFER)
    run("map again", GL.glMapBuffer, GL.GL_ARRAY_BUFFER, GL.GL_READ_WRITE)
    run("data unmaps", GL.glBufferData, GL.GL_ARRAY_BUFFER, 8, None, GL.GL_STREAM_DRAW)
    run("mapped after data", GL.glGetBufferParameteriv, GL.GL_ARRAY_BUFFER, GL.GL_BUFFER_MAPPED, keep=True)
    run("usage after data", GL.glGetBufferParameteriv, GL.GL_ARRAY_BUFFER, GL.GL_BUFFER_USAGE, keep=True)
    run("array binding", GL.glGetIntegerv, GL.GL_ARRAY_BUFFER_BINDING, keep=True)
    run("pointer", GL.glVertexPointer, 2, GL.GL_FLOAT, 0, None)
    run("vertex array binding", GL.glGetIntegerv, GL.GL_VERTEX_ARRAY_BUFFER_BINDING, keep=True)
    run("delete", GL.glDeleteBuffers, 1, np.array([b], np.uint32))
    run("isbuffer deleted", GL.glIsBuffer, b, keep=True)
    run("array binding after delete", GL.glGetIntegerv, GL.GL_ARRAY_BUFFER_BINDING, keep=True)
    run("vertex array binding after delete", GL.glGetIntegerv, GL.GL_VERTEX_ARRAY_BUFFER_BINDING, keep=True)
    run("delete negative", GL.glDeleteBuffers, -1, np.array([1], np.uint32))
    run("subdata none bound", GL.glBufferSubData, GL.GL_ARRAY_BUFFER, 0, 4, b"abcd")
    run("data none bound", GL.glBufferData, GL.GL_ARRAY_BUFFER, 16, None, GL.GL_STATIC_DRAW)
    run("map none bound", GL.glMapBuffer, GL.GL_ARRAY_BUFFER, GL.GL_READ_ONLY)
    run("unmap none bound", GL.glUnmapBuffer, GL.GL_ARRAY_BUFFER)
    run("parameter none bound", GL.glGetBufferParameteriv, GL.GL_ARRAY_BUFFER, GL.GL_BUFFER_SIZE)
    run("bind a name never generated", GL.glBindBuffer, GL.GL_ELEMENT_ARRAY_BUFFER, 77)
    run("isbuffer 77", GL.glIsBuffer, 77, keep=True)
    run("element binding", GL.glGetIntegerv, GL.GL_ELEMENT_ARRAY_BUFFER_BINDING, keep=True)
    for target in ("GL_PIXEL_PACK_BUFFER", "GL_PIXEL_UNPACK_BUFFER"):
        run("bind " + target, GL.glBindBuffer, getattr(GL, target), 77)
        run(target + " binding", GL.glGetIntegerv, getattr(GL, target + "_BINDING"), keep=True)
        GL.glBindBuffer(getattr(GL, target), 0)     # glReadPixels reads into client memory again
    return rows


def test_buffer_errors_and_state_match_mesa(mesa):
    from softgl import gl
    expected = []
    mesa.render(lambda GL: expected.extend(buffer_error_script(GL)), 8, 8)
    gl.create_context(8, 8)
    got = buffer_error_script(gl)
    assert [r[0] for r in got] == [r[0] for r in expected]
    for e, g in zip(expected, got):
        assert g == e, f"{e[0]}: Mesa gives {e[1:]}, softgl {g[1:]}"


def test_map_pointer_and_get_buffer_pointer():
    from softgl import gl
    gl.create_context(8, 8)
    b = gl.glGenBuffers(1)
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, b)
    gl.glBufferData(gl.GL_ARRAY_BUFFER, np.arange(8, dtype=np.uint8), gl.GL_STATIC_DRAW)   # PyOpenGL's short form
    assert gl.glGetBufferPointerv(gl.GL_ARRAY_BUFFER, gl.GL_BUFFER_MAP_POINTER) is None
    address = gl.glMapBuffer(gl.GL_ARRAY_BUFFER, gl.GL_READ_WRITE)
    assert isinstance(address, int)
    p = ctypes.c_void_p()
    assert gl.glGetBufferPointerv(gl.GL_ARRAY_BUFFER, gl.GL_BUFFER_MAP_POINTER, p) == address == p.value
    view = (ctypes.c_ubyte * 8).from_address(address)
    assert list(view) == list(range(8))
    view[3] = 200
    gl.glUnmapBuffer(gl.GL_ARRAY_BUFFER)
    assert gl.glGetBufferSubData(gl.GL_ARRAY_BUFFER, 0, 8).tolist() == [0, 1, 2, 200, 4, 5, 6, 7]
    assert gl.glGetError() == gl.GL_NO_ERROR


def draw_past_the_vertex_buffer(gl):
    """Six vertices drawn from a buffer holding four: the two past its end read as zeros."""
    setup_2d(gl)
    v = np.array([[10, 10], [80, 10], [40, 60], [10, 60]], np.float32)
    b = int(np.asarray(gl.glGenBuffers(1)).reshape(-1)[0])
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, b)
    gl.glBufferData(gl.GL_ARRAY_BUFFER, v.nbytes, v, gl.GL_STATIC_DRAW)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, None)
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, 6)
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 0)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)


def draw_past_the_element_buffer(gl):
    """Six indices drawn from an element buffer holding five: the sixth reads as index 0."""
    setup_2d(gl)
    v = np.array([[10, 10], [80, 10], [40, 60], [10, 60], [90, 70], [50, 70]], np.float32)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, v)
    b = int(np.asarray(gl.glGenBuffers(1)).reshape(-1)[0])
    gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, b)
    idx = np.array([3, 4, 5, 1, 2], np.uint16)
    gl.glBufferData(gl.GL_ELEMENT_ARRAY_BUFFER, idx.nbytes, idx, gl.GL_STATIC_DRAW)
    gl.glDrawElements(gl.GL_TRIANGLES, 6, gl.GL_UNSIGNED_SHORT, None)
    gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, 0)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)


@pytest.mark.parametrize("draw", [draw_past_the_vertex_buffer, draw_past_the_element_buffer])
def test_reading_past_a_buffer_end_reads_zeros(compare, draw):
    ref, got = compare(draw)
    assert (got[..., 0] > 0).sum() > 1500     # the in-range triangles are drawn


def test_the_new_extensions_are_advertised():
    from softgl import gl
    gl.create_context(4, 4)
    names = gl.glGetString(gl.GL_EXTENSIONS).split()
    for name in (b"GL_ARB_vertex_buffer_object", b"GL_ARB_occlusion_query", b"GL_ARB_point_parameters",
                 b"GL_EXT_texture_compression_s3tc", b"GL_ARB_texture_compression_rgtc", b"GL_EXT_multi_draw_arrays"):
        assert names.count(name) == 1, name


def test_pointer_objects_with_as_parameter_are_offsets():
    """An object with ctypes' ``_as_parameter_`` (the protocol ctypes itself honours) stands
    for its pointer: a VBO-offset class can pass its offset that way."""
    from softgl import gl

    class Offset:
        def __init__(self, n):
            self._as_parameter_ = ctypes.c_void_p(n)

    a = render_softgl(draw_from_buffers, 96, 72)

    def with_objects(gl):
        draw_from_buffers(gl)    # then the same, with the offsets as objects
        vbo, ibo = gl.glGenBuffers(2)
        gl.glBindBuffer(gl.GL_ARRAY_BUFFER, int(vbo))
        gl.glBufferData(gl.GL_ARRAY_BUFFER, interleaved().nbytes, interleaved(), gl.GL_STATIC_DRAW)
        gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, int(ibo))
        gl.glBufferData(gl.GL_ELEMENT_ARRAY_BUFFER, INDICES.nbytes, INDICES, gl.GL_STATIC_DRAW)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glVertexPointer(2, gl.GL_FLOAT, 12, Offset(0))
        gl.glColorPointer(4, gl.GL_UNSIGNED_BYTE, 12, Offset(8))
        gl.glDrawElements(gl.GL_TRIANGLES, 18, gl.GL_UNSIGNED_SHORT, Offset(0))
        assert gl.glGetPointerv(gl.GL_COLOR_ARRAY_POINTER) == 8
        gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 0)
        gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, 0)

    assert np.array_equal(render_softgl(with_objects, 96, 72), a)
