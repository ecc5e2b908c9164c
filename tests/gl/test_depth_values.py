"""Depth values as Mesa llvmpipe keeps them: its 24-bit depth buffer, the float32 plane its
triangle set-up makes for z, its polygon offset, and what glReadPixels returns for each type.

Compared with Mesa value by value (read-backs, exact) and pixel by pixel (equal-depth
multipass: which pixels a second pass at the same depth wins).
"""
import numpy as np
import pytest

from tests.gl.programs import answers_on_both

W, H = 64, 48
DEPTH_TYPES = ["GL_UNSIGNED_BYTE", "GL_BYTE", "GL_UNSIGNED_SHORT", "GL_SHORT", "GL_UNSIGNED_INT", "GL_INT",
               "GL_FLOAT"]


def _depth_read(GL, gltype, width=W, height=H):
    data = GL.glReadPixels(0, 0, width, height, GL.GL_DEPTH_COMPONENT, getattr(GL, gltype))
    if isinstance(data, bytes):
        return np.frombuffer(data, np.uint8 if gltype == "GL_UNSIGNED_BYTE" else np.int8).copy()
    return np.asarray(data).ravel().copy()


def _z24(GL):
    """The 24-bit depths, from GL_UNSIGNED_INT (Mesa repeats the top 8 bits below them)."""
    return (_depth_read(GL, "GL_UNSIGNED_INT").astype(np.int64) >> 8).reshape(H, W)


def _triangles(GL, seed, count=4, limit=0.95):
    """``count`` random triangles inside the view volume (no clipping)."""
    rng = np.random.default_rng(seed)
    GL.glBegin(GL.GL_TRIANGLES)
    for p in rng.uniform(-limit, limit, (count * 3, 3)):
        GL.glVertex3f(*map(float, p))
    GL.glEnd()


def _depth_scene(GL):
    GL.glClearDepth(0.25)
    GL.glClear(GL.GL_DEPTH_BUFFER_BIT | GL.GL_COLOR_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glDepthFunc(GL.GL_ALWAYS)
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glVertex3f(-1, -1, -0.9)
    GL.glVertex3f(1, -1, 0.3)
    GL.glVertex3f(-1, 1, 0.77)
    GL.glEnd()


@pytest.mark.parametrize("gltype", DEPTH_TYPES)
def test_depth_read_back_of_each_type_is_mesas(mesa, gltype):
    """A sloped triangle over a glClearDepth(0.25) background read back as each type."""
    def answers(GL):
        _depth_scene(GL)
        return _depth_read(GL, gltype)
    ref, got = answers_on_both(mesa, answers, W, H)
    assert got.dtype == ref.dtype
    assert np.array_equal(ref, got), f"{int((ref != got).sum())} of {ref.size} depths differ"


@pytest.mark.parametrize("gltype", ["GL_UNSIGNED_INT", "GL_UNSIGNED_BYTE", "GL_SHORT", "GL_FLOAT"])
def test_depth_read_back_through_depth_scale_and_bias_is_mesas(mesa, gltype):
    def answers(GL):
        _depth_scene(GL)
        GL.glPixelTransferf(GL.GL_DEPTH_SCALE, 0.75)
        GL.glPixelTransferf(GL.GL_DEPTH_BIAS, 0.125)
        return _depth_read(GL, gltype)
    ref, got = answers_on_both(mesa, answers, W, H)
    assert np.array_equal(ref, got), f"{int((ref != got).sum())} of {ref.size} depths differ"


@pytest.mark.parametrize("value", [0.0, 1.0, 0.25, 0.5, 1 / 3, 0.6180339887, 0.999999, 1e-9])
def test_clear_depth_is_stored_as_mesa_rounds_it(mesa, value):
    def answers(GL):
        GL.glClearDepth(value)
        GL.glClear(GL.GL_DEPTH_BUFFER_BIT)
        return _depth_read(GL, "GL_UNSIGNED_INT", 4, 4), _depth_read(GL, "GL_FLOAT", 4, 4)
    (ref_u, ref_f), (got_u, got_f) = answers_on_both(mesa, answers, 4, 4)
    assert np.array_equal(ref_u, got_u) and np.array_equal(ref_f, got_f)


@pytest.mark.parametrize("seed", range(6))
def test_triangle_depths_are_llvmpipes_24_bit_values(mesa, seed):
    """Each pixel's 24-bit depth, from llvmpipe's float32 z plane (origin at pixel (0, 0),
    vertices in its order, the fused viewport z) rounded to 24 bits."""
    def answers(GL):
        GL.glClear(GL.GL_DEPTH_BUFFER_BIT)
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glDepthFunc(GL.GL_ALWAYS)
        _triangles(GL, seed)
        return _z24(GL)
    ref, got = answers_on_both(mesa, answers, W, H)
    assert (ref != 0xFFFFFF).sum() > 100, "the triangles cover too little to test"
    assert np.array_equal(ref, got), f"{int((ref != got).sum())} of {ref.size} depths differ"


@pytest.mark.parametrize("factor, units", [(1.0, 1.0), (-1.0, -2.0), (2.0, 0.0), (0.0, 4.0), (0.0, -3.0),
                                           (3.0, 2.0), (0.0, 1e6)])
def test_polygon_offset_depths_are_llvmpipes(mesa, factor, units):
    """llvmpipe adds factor * max(|dz/dx|, |dz/dy|) + units * 2 / (2**24 - 1), in float32,
    to the interpolated z: the offset is twice the 24-bit step per unit."""
    def answers(GL):
        GL.glClear(GL.GL_DEPTH_BUFFER_BIT)
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glDepthFunc(GL.GL_ALWAYS)
        GL.glEnable(GL.GL_POLYGON_OFFSET_FILL)
        GL.glPolygonOffset(factor, units)
        _triangles(GL, 7)
        return _z24(GL)
    ref, got = answers_on_both(mesa, answers, W, H)
    assert np.array_equal(ref, got), f"{int((ref != got).sum())} of {ref.size} depths differ"


def _second_pass(GL, func, offset=None):
    """Draw triangles in red with GL_LESS, then the same triangles again in green under
    ``func`` (after a different path to the same vertices: a rotated vertex order), so that
    green shows where the second pass ties the first."""
    GL.glClearColor(0, 0, 0, 1)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glDepthFunc(GL.GL_LESS)
    rng = np.random.default_rng(5)
    tris = rng.uniform(-0.95, 0.95, (6, 3, 3))
    GL.glColor3f(1, 0, 0)
    GL.glBegin(GL.GL_TRIANGLES)
    for t in tris:
        for p in t:
            GL.glVertex3f(*map(float, p))
    GL.glEnd()
    GL.glDepthFunc(func)
    if offset is not None:
        GL.glEnable(GL.GL_POLYGON_OFFSET_FILL)
        GL.glPolygonOffset(*offset)
    GL.glColor3f(0, 1, 0)
    GL.glBegin(GL.GL_TRIANGLES)
    for t in tris:
        for p in (t[1], t[2], t[0]):
            GL.glVertex3f(*map(float, p))
    GL.glEnd()


@pytest.mark.parametrize("func, offset", [("GL_EQUAL", None), ("GL_LEQUAL", None), ("GL_LEQUAL", (-1.0, -1.0)),
                                          ("GL_EQUAL", (0.0, 1.0))])
def test_equal_depth_second_pass_wins_where_mesas_does(compare, func, offset):
    """A multipass or decal pass over the same geometry: where it ties the first pass
    depends on each pixel's exact 24-bit depth (the plane of a rotated vertex order can
    differ in the last bit)."""
    def draw(GL):
        _second_pass(GL, getattr(GL, func), offset)
    ref, got = compare(draw, W, H, tol=0, min_share=1.0)


def _lines_over_fills(GL, offset):
    """Filled triangles, then their outlines (glPolygonMode GL_LINE) in white under
    GL_LEQUAL: with a polygon offset pushing the fill back, or none (then the outline wins
    only where the line's depth ties or beats the fill's)."""
    GL.glClearColor(0, 0, 0, 1)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glDepthFunc(GL.GL_LEQUAL)
    if offset is not None:
        GL.glEnable(GL.GL_POLYGON_OFFSET_FILL)
        GL.glPolygonOffset(*offset)
    GL.glColor3f(0.2, 0.3, 0.8)
    _triangles(GL, 3, count=5)
    GL.glDisable(GL.GL_POLYGON_OFFSET_FILL)
    GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_LINE)
    GL.glColor3f(1, 1, 1)
    _triangles(GL, 3, count=5)


@pytest.mark.parametrize("offset", [None, (1.0, 1.0), (0.0, 1.0)])
def test_outlines_over_fills_fall_where_mesas_do(compare, offset):
    def draw(GL):
        _lines_over_fills(GL, offset)
    compare(draw, W, H, tol=0, min_share=1.0)
