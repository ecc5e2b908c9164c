"""glInterleavedArrays (all 14 formats), glDrawRangeElements, glMultiDraw* and glGetPointerv
(softgl.gl.arrays), against Mesa llvmpipe."""
import ctypes

import numpy as np
import pytest

from softgl.gl.arrays import INTERLEAVED

from .programs import error_code, setup_3d

FORMATS = ["GL_V2F", "GL_V3F", "GL_C4UB_V2F", "GL_C4UB_V3F", "GL_C3F_V3F", "GL_N3F_V3F", "GL_C4F_N3F_V3F",
           "GL_T2F_V3F", "GL_T4F_V4F", "GL_T2F_C4UB_V3F", "GL_T2F_C3F_V3F", "GL_T2F_N3F_V3F", "GL_T2F_C4F_N3F_V3F",
           "GL_T4F_C4F_N3F_V4F"]


def _vertices():
    """Two overlapping triangle fans' worth of triangles: positions, colours, normals and
    texture coordinates per vertex, all different."""
    rng = np.random.default_rng(7)
    n = 12
    p = np.c_[rng.uniform(-1.4, 1.4, (n, 2)), rng.uniform(-0.8, 0.8, n), np.ones(n)]
    colour = rng.uniform(0.1, 1.0, (n, 4))
    normal = rng.normal(size=(n, 3))
    normal[:, 2] = np.abs(normal[:, 2]) + 0.5
    normal /= np.linalg.norm(normal, axis=1, keepdims=True)
    tex = np.c_[rng.uniform(0, 2, (n, 2)), np.zeros(n), np.ones(n)]
    return p, colour, normal, tex


def interleaved_block(fmt_value):
    """The bytes of the vertices in ``fmt_value``'s layout (GL 2.1 table 2.5)."""
    st, sc, tc, en, sv, pc, pn, pv, s = INTERLEAVED[fmt_value]
    p, colour, normal, tex = _vertices()
    block = np.zeros((len(p), s), np.uint8)

    def put(offset, values, dtype):
        raw = np.ascontiguousarray(values, dtype).view(np.uint8).reshape(len(p), -1)
        block[:, offset:offset + raw.shape[1]] = raw

    if st:
        put(0, tex[:, :st], np.float32)
    if sc:
        if tc == 0x1401:   # GL_UNSIGNED_BYTE
            put(pc, np.rint(colour * 255), np.uint8)
        else:
            put(pc, colour[:, :sc], np.float32)
    if en:
        put(pn, normal, np.float32)
    put(pv, p[:, :sv], np.float32)
    return block.reshape(-1)


def _checker(gl):
    img = np.zeros((4, 4, 3), np.uint8)
    img[::2, ::2] = img[1::2, 1::2] = (255, 240, 100)
    img[1::2, ::2] = img[::2, 1::2] = (60, 120, 255)
    tex = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 4, 4, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, img)
    gl.glEnable(gl.GL_TEXTURE_2D)


@pytest.mark.parametrize("name", FORMATS)
def test_interleaved_formats(compare, name):
    def draw(gl):
        setup_3d(gl, depth=False)
        fmt = getattr(gl, name)
        st, sc, tc, en, *_ = INTERLEAVED[fmt]
        gl.glColor4f(0.9, 0.8, 0.7, 1.0)
        if st:
            _checker(gl)
        if en:
            gl.glEnable(gl.GL_LIGHTING)
            gl.glEnable(gl.GL_LIGHT0)
            gl.glEnable(gl.GL_COLOR_MATERIAL)
        gl.glInterleavedArrays(fmt, 0, interleaved_block(fmt))
        gl.glDrawArrays(gl.GL_TRIANGLES, 0, 12)
        for cap in (gl.GL_VERTEX_ARRAY, gl.GL_COLOR_ARRAY, gl.GL_NORMAL_ARRAY, gl.GL_TEXTURE_COORD_ARRAY):
            gl.glDisableClientState(cap)
    compare(draw)


def test_interleaved_arrays_with_a_stride_from_a_buffer(compare):
    """T2F_C4UB_V3F records padded to 32 bytes, in a buffer object at offset 64."""
    fmt_name = "GL_T2F_C4UB_V3F"

    def draw(gl):
        setup_3d(gl, depth=False)
        _checker(gl)
        fmt = getattr(gl, fmt_name)
        s = INTERLEAVED[fmt][-1]
        padded = np.zeros((12, 32), np.uint8)
        padded[:, :s] = interleaved_block(fmt).reshape(12, s)
        data = np.r_[np.full(64, 0xAB, np.uint8), padded.reshape(-1)]
        vbo = int(gl.glGenBuffers(1))
        gl.glBindBuffer(gl.GL_ARRAY_BUFFER, vbo)
        gl.glBufferData(gl.GL_ARRAY_BUFFER, data.nbytes, data, gl.GL_STATIC_DRAW)
        gl.glInterleavedArrays(fmt, 32, ctypes.c_void_p(64))
        gl.glDrawArrays(gl.GL_TRIANGLES, 0, 12)
        gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 0)
        for cap in (gl.GL_VERTEX_ARRAY, gl.GL_COLOR_ARRAY, gl.GL_TEXTURE_COORD_ARRAY):
            gl.glDisableClientState(cap)
    compare(draw)


GRID = np.array([[x, y, 0.0] for y in np.linspace(-1, 1, 5) for x in np.linspace(-1.3, 1.3, 6)], np.float32)
QUADS = np.array([[r * 6 + c, r * 6 + c + 1, (r + 1) * 6 + c + 1, (r + 1) * 6 + c]
                  for r in range(4) for c in range(5)], np.uint16)
# each quad as two triangles (softgl and llvmpipe split a GL_QUADS quad differently, which
# per-vertex colours show; that is another piece of work)
TRIANGLES = QUADS[:, [0, 1, 2, 0, 2, 3]]
GRID_COLOURS = np.random.default_rng(3).uniform(0, 1, (30, 3)).astype(np.float32)


def _grid_arrays(gl):
    setup_3d(gl, depth=False)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, GRID)
    gl.glColorPointer(3, gl.GL_FLOAT, 0, GRID_COLOURS)


def _grid_done(gl):
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    gl.glDisableClientState(gl.GL_COLOR_ARRAY)


def test_draw_range_elements(compare):
    def draw(gl):
        _grid_arrays(gl)
        first_rows = TRIANGLES[:10].reshape(-1)
        gl.glDrawRangeElements(gl.GL_TRIANGLES, int(first_rows.min()), int(first_rows.max()), len(first_rows),
                               gl.GL_UNSIGNED_SHORT, first_rows)
        _grid_done(gl)
    compare(draw)


def test_multi_draw_arrays(compare):
    def draw(gl):
        _grid_arrays(gl)
        gl.glMultiDrawArrays(gl.GL_TRIANGLE_STRIP, np.array([0, 12, 20], np.int32), np.array([6, 5, 8], np.int32), 3)
        _grid_done(gl)
    compare(draw)


def test_multi_draw_elements_from_an_element_buffer(compare):
    def draw(gl):
        _grid_arrays(gl)
        ibo = int(gl.glGenBuffers(1))
        gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, ibo)
        flat = TRIANGLES.reshape(-1)
        gl.glBufferData(gl.GL_ELEMENT_ARRAY_BUFFER, flat.nbytes, flat, gl.GL_STATIC_DRAW)
        # quads 0-2, 7-8 and 15-19, by byte offsets into the buffer
        gl.glMultiDrawElements(gl.GL_TRIANGLES, np.array([18, 12, 30], np.int32), gl.GL_UNSIGNED_SHORT,
                               np.array([0, 7 * 12, 15 * 12], np.uint64), 3)
        gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, 0)
        _grid_done(gl)
    compare(draw)


def array_error_script(GL):
    v = np.zeros((6, 2), np.float32)
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glVertexPointer(2, GL.GL_FLOAT, 0, v)
    rows = [
        ("multi draw arrays, a negative count", error_code(GL, GL.glMultiDrawArrays, GL.GL_TRIANGLES,
                                                      np.array([0, 3], np.int32), np.array([3, -3], np.int32), 2)),
        ("multi draw arrays, a negative drawcount", error_code(GL, GL.glMultiDrawArrays, GL.GL_TRIANGLES,
                                                          np.array([0], np.int32), np.array([3], np.int32), -1)),
        ("multi draw arrays, a bad mode", error_code(GL, GL.glMultiDrawArrays, GL.GL_TEXTURE_2D,
                                                np.array([0], np.int32), np.array([3], np.int32), 1)),
        ("draw range, end < start", error_code(GL, GL.glDrawRangeElements, GL.GL_TRIANGLES, 5, 2, 3,
                                          GL.GL_UNSIGNED_SHORT, np.arange(3, dtype=np.uint16))),
        ("draw range, a bad type", error_code(GL, GL.glDrawRangeElements, GL.GL_TRIANGLES, 0, 2, 3, GL.GL_FLOAT,
                                         np.arange(3, dtype=np.float32))),
        ("interleaved, a bad format", error_code(GL, GL.glInterleavedArrays, GL.GL_TEXTURE_2D, 0, v)),
        ("interleaved, a negative stride", error_code(GL, GL.glInterleavedArrays, GL.GL_V2F, -4, v)),
        ("interleaved", error_code(GL, GL.glInterleavedArrays, GL.GL_C4F_N3F_V3F, 0, np.zeros(40, np.float32))),
    ]
    for cap in ("GL_VERTEX_ARRAY", "GL_NORMAL_ARRAY", "GL_COLOR_ARRAY", "GL_TEXTURE_COORD_ARRAY", "GL_INDEX_ARRAY",
                "GL_EDGE_FLAG_ARRAY"):
        rows.append((cap + " after interleaved", bool(GL.glIsEnabled(getattr(GL, cap)))))
    rows.append(("get pointer, a bad name", error_code(GL, GL.glGetPointerv, GL.GL_TEXTURE_2D)))
    for cap in ("GL_VERTEX_ARRAY", "GL_NORMAL_ARRAY", "GL_COLOR_ARRAY"):
        GL.glDisableClientState(getattr(GL, cap))
    return rows


def test_array_errors_match_mesa(mesa):
    from softgl import gl
    expected = []
    mesa.render(lambda GL: expected.extend(array_error_script(GL)), 8, 8)
    gl.create_context(8, 8)
    assert array_error_script(gl) == expected


def test_get_pointerv():
    from softgl import gl
    gl.create_context(8, 8)
    v = np.zeros((3, 2), np.float32)
    assert gl.glGetPointerv(gl.GL_VERTEX_ARRAY_POINTER) == 0
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, v)
    assert gl.glGetPointerv(gl.GL_VERTEX_ARRAY_POINTER) is v
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 5)
    gl.glColorPointer(4, gl.GL_UNSIGNED_BYTE, 16, ctypes.c_void_p(12))
    assert gl.glGetPointerv(gl.GL_COLOR_ARRAY_POINTER) == 12
    assert gl.glGetError() == gl.GL_NO_ERROR
