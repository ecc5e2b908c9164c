"""GL state queries and GL's error behaviour: bad input sets the right code and changes nothing."""
import math

import numpy as np
import pytest

from softgl import gl, glu


@pytest.fixture(autouse=True)
def ctx():
    gl.create_context(32, 24)
    yield
    assert gl.glGetError() == gl.GL_NO_ERROR


def test_enum_values_match_pyopengl():
    """Every GL 1.0-2.1 enum PyOpenGL names exists in softgl with the same value, and every
    enum softgl defines that PyOpenGL also has carries PyOpenGL's value.

    The names come from PyOpenGL's per-version modules (GL_1_0 ... GL_2_1), not the whole
    ``OpenGL.GL`` namespace, which grows with each PyOpenGL release (4.0 added GL_INT64)."""
    import importlib
    from OpenGL import GL
    names = set()
    for version in ("1_0", "1_1", "1_2", "1_3", "1_4", "1_5", "2_0", "2_1"):
        module = importlib.import_module(f"OpenGL.GL.VERSION.GL_{version}")
        names |= {n for n in dir(module) if n.startswith("GL_") and type(getattr(module, n)).__name__ == "IntConstant"}
    assert len(names) > 900
    missing = sorted(n for n in names if not hasattr(gl, n))
    assert not missing, missing[:20]
    for n in names:
        assert getattr(gl, n) == int(getattr(GL, n)), n
    ours = [n for n in dir(gl) if n.startswith("GL_") and isinstance(getattr(gl, n), int)]
    for n in ours:
        if type(getattr(GL, n, None)).__name__ == "IntConstant":
            assert getattr(gl, n) == int(getattr(GL, n)), n


def test_defaults_and_queries():
    assert gl.glGetIntegerv(gl.GL_VIEWPORT).tolist() == [0, 0, 32, 24]
    assert gl.glGetIntegerv(gl.GL_MAX_LIGHTS) >= 8
    assert gl.glGetIntegerv(gl.GL_MATRIX_MODE) == gl.GL_MODELVIEW
    assert gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE).tolist() == [1, 1, 1, 1]
    assert gl.glGetLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE).tolist() == [0, 0, 0, 1]
    assert gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_POSITION).tolist() == [0, 0, 1, 0]
    assert gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF) == 180
    assert np.allclose(gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT), [0.2, 0.2, 0.2, 1])
    assert np.allclose(gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE), [0.8, 0.8, 0.8, 1])
    assert np.allclose(gl.glGetFloatv(gl.GL_LIGHT_MODEL_AMBIENT), [0.2, 0.2, 0.2, 1])
    assert gl.glGetIntegerv(gl.GL_FOG_MODE) == gl.GL_EXP
    assert gl.glGetFloatv(gl.GL_FOG_END) == 1.0
    assert not gl.glIsEnabled(gl.GL_LIGHTING) and gl.glIsEnabled(gl.GL_DITHER)
    assert gl.glGetString(gl.GL_VENDOR) == b"softgl"


def test_light_position_is_transformed_at_call_time():
    gl.glTranslatef(1, 2, 3)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0, 0, 0, 1))
    gl.glRotatef(90, 0, 0, 1)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION, (1, 0, 0))
    gl.glLoadIdentity()
    assert gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_POSITION).tolist() == [1, 2, 3, 1]
    assert np.allclose(gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION), [0, 1, 0], atol=1e-6)


def test_matrices_are_column_major_like_pyopengl():
    gl.glTranslatef(1, 2, 3)
    m = gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)
    assert m.shape == (4, 4) and m[3].tolist() == [1, 2, 3, 1]
    gl.glLoadMatrixf(m)
    assert gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX)[3].tolist() == [1, 2, 3, 1]


def test_glu_project_round_trip():
    gl.glMatrixMode(gl.GL_PROJECTION)
    glu.gluPerspective(45, 32 / 24, 0.5, 50)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    glu.gluLookAt(1, 2, 5, 0, 0, 0, 0, 1, 0)
    w = glu.gluProject(0.3, -0.2, 0.1)
    assert np.allclose(glu.gluUnProject(*w), (0.3, -0.2, 0.1), atol=1e-9)


def test_unknown_enum_sets_invalid_enum_and_changes_nothing():
    gl.glEnable(0x1234)
    assert gl.glGetError() == gl.GL_INVALID_ENUM
    gl.glDepthFunc(gl.GL_TRIANGLES)
    assert gl.glGetError() == gl.GL_INVALID_ENUM
    assert gl.glGetIntegerv(gl.GL_DEPTH_FUNC) == gl.GL_LESS
    gl.glBegin(0x7777)
    assert gl.glGetError() == gl.GL_INVALID_ENUM
    gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINE)
    assert gl.glGetError() == gl.GL_INVALID_ENUM and gl.glGetIntegerv(gl.GL_FOG_MODE) == gl.GL_EXP
    gl.glLightfv(gl.GL_LIGHT0 + 8, gl.GL_DIFFUSE, (1, 1, 1, 1))
    assert gl.glGetError() == gl.GL_INVALID_ENUM


def test_invalid_values():
    for call in (lambda: gl.glViewport(0, 0, -1, 10), lambda: gl.glPointSize(0), lambda: gl.glLineWidth(-2),
                 lambda: gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 120), lambda: gl.glScissor(0, 0, -5, 5),
                 lambda: gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 200), lambda: gl.glFrustum(-1, 1, -1, 1, 0, 10),
                 lambda: gl.glClear(0x1), lambda: gl.glGenLists(-1)):
        call()
        assert gl.glGetError() == gl.GL_INVALID_VALUE
    assert gl.glGetIntegerv(gl.GL_VIEWPORT).tolist() == [0, 0, 32, 24]
    assert gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF) == 180


def test_first_error_is_kept_until_read():
    gl.glEnable(0x1234)
    gl.glPointSize(-1)
    assert gl.glGetError() == gl.GL_INVALID_ENUM
    assert gl.glGetError() == gl.GL_NO_ERROR


def test_calls_between_begin_and_end():
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glMatrixMode(gl.GL_PROJECTION)        # not allowed: ignored
    gl.glBegin(gl.GL_POINTS)                 # nested: not allowed
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 5)   # allowed
    gl.glEnd()
    assert gl.glGetError() == gl.GL_INVALID_OPERATION
    assert gl.glGetIntegerv(gl.GL_MATRIX_MODE) == gl.GL_MODELVIEW
    gl.glEnd()                               # no glBegin open
    assert gl.glGetError() == gl.GL_INVALID_OPERATION
    gl.glEndList()
    assert gl.glGetError() == gl.GL_INVALID_OPERATION


def test_stack_overflow_and_underflow():
    gl.glPopMatrix()
    assert gl.glGetError() == gl.GL_STACK_UNDERFLOW
    depth = gl.glGetIntegerv(gl.GL_MAX_MODELVIEW_STACK_DEPTH)
    for _ in range(depth - 1):
        gl.glPushMatrix()
    assert gl.glGetError() == gl.GL_NO_ERROR
    gl.glTranslatef(1, 0, 0)
    gl.glPushMatrix()
    assert gl.glGetError() == gl.GL_STACK_OVERFLOW
    assert gl.glGetIntegerv(gl.GL_MODELVIEW_STACK_DEPTH) == depth
    assert gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)[3, 0] == 1.0


def test_nan_and_infinite_vertices_draw_nothing_and_do_not_crash():
    gl.glClearColor(0, 0, 0, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glNormal3f(math.nan, 0, 1)
    gl.glVertex3f(math.nan, 0, 0); gl.glVertex3f(1, 0, 0); gl.glVertex3f(0, 1, 0)
    gl.glVertex3f(math.inf, 0, 0); gl.glVertex3f(-math.inf, 1, 0); gl.glVertex3f(0, 1e300, 0)
    gl.glEnd()
    gl.glBegin(gl.GL_LINES); gl.glVertex3f(math.nan, 0, 0); gl.glVertex3f(1, 1, 0); gl.glEnd()
    gl.glBegin(gl.GL_POINTS); gl.glVertex3f(math.inf, 0, 0); gl.glEnd()
    assert not gl.read_image()[..., :3].any()
    # the state is intact: a normal triangle still draws
    gl.glDisable(gl.GL_LIGHTING)
    gl.glBegin(gl.GL_TRIANGLES); gl.glVertex2f(-1, -1); gl.glVertex2f(1, -1); gl.glVertex2f(0, 1); gl.glEnd()
    assert gl.read_image()[..., 0].any()


def test_wrong_array_shapes_raise_value_errors_naming_the_problem():
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, np.zeros((4, 3), np.float32))
    with pytest.raises(ValueError, match="has 4 elements, the draw needs 6"):
        gl.glDrawArrays(gl.GL_TRIANGLES, 0, 6)
    with pytest.raises(ValueError, match="indices"):
        gl.glDrawElements(gl.GL_TRIANGLES, 9, gl.GL_UNSIGNED_INT, np.zeros(3, np.uint32))
    gl.glVertexPointer(5, gl.GL_FLOAT, 0, np.zeros((4, 3), np.float32))
    assert gl.glGetError() == gl.GL_INVALID_VALUE
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, -1)
    assert gl.glGetError() == gl.GL_INVALID_VALUE
    with pytest.raises(ValueError, match="16 values"):
        gl.glLoadMatrixf([1, 2, 3])
    with pytest.raises(ValueError, match="expected 4 values"):
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, (1, 1))
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)


@pytest.mark.parametrize("size", [(0, 10), (10, 0), (-3, 5), (10.5, 4), (20000, 4)])
def test_bad_context_sizes(size):
    with pytest.raises(ValueError, match="context (width|height)"):
        gl.create_context(*size)
    assert gl.read_image().shape == (24, 32, 4)   # the current context is untouched


def test_no_context_is_a_clear_error():
    from softgl.gl.context import CURRENT, GLError
    saved, CURRENT.ctx = CURRENT.ctx, None
    try:
        with pytest.raises(GLError, match="create_context"):
            gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        with pytest.raises(GLError, match="create_context"):
            gl.glVertex3f(0, 0, 0)
    finally:
        CURRENT.ctx = saved


def test_read_pixels_formats():
    gl.glClearColor(1.0, 0.5, 0.0, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    rgba = gl.glReadPixels(0, 0, 32, 24, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    assert isinstance(rgba, bytes) and len(rgba) == 32 * 24 * 4 and rgba[:4] == bytes([255, 128, 0, 255])
    rgb = gl.glReadPixels(0, 0, 3, 1, gl.GL_RGB, gl.GL_UNSIGNED_BYTE)
    assert len(rgb) == 9                        # as PyOpenGL's: GL_PACK_ALIGNMENT set to 1 first
    assert gl.glGetIntegerv(gl.GL_PACK_ALIGNMENT) == 1
    f = gl.glReadPixels(0, 0, 32, 24, gl.GL_RGBA, gl.GL_FLOAT)
    assert f.shape == (32, 24, 4) and f.dtype == np.float32
    d = gl.glReadPixels(0, 0, 4, 2, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT)
    assert d.shape == (4, 2) and (d == 1).all()
    gl.glReadPixels(0, 0, 1, 1, gl.GL_TRIANGLES, gl.GL_FLOAT)
    assert gl.glGetError() == gl.GL_INVALID_ENUM


def test_matrix_stacks_hold_mesas_float32_values(mesa):
    """Mesa's stacks are float32, each call multiplied in float32: glutStrokeCharacter's
    glyph-by-glyph translations and a rotated, scaled page read back bit for bit alike."""
    def calls(gl):
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glOrtho(0, 240, 0, 120, -1, 1)
        gl.glFrustum(-1.1, 0.9, -0.7, 1.3, 1.5, 37.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glTranslatef(10.0, 30.0, 0.0)
        gl.glRotatef(12.0, 0, 0, 1)
        gl.glScalef(0.18, 0.18, 1.0)
        for advance in (104.762, 104.762, 71.4286, 90.4762, 33.3333, 104.762, 52.381):
            gl.glTranslatef(advance, 0.0, 0.0)
        gl.glRotatef(33.0, 0.3, 1.0, 0.2)
        gl.glMultMatrixf([1, 0.1, 0, 0, 0.2, 1, 0, 0, 0, 0, 1, 0, 0.3, 0.7, 0.1, 1])
        return [np.asarray(gl.glGetFloatv(m), np.float32).reshape(-1)
                for m in (gl.GL_MODELVIEW_MATRIX, gl.GL_PROJECTION_MATRIX)]

    got = {}
    mesa.render(lambda gl: got.setdefault("mesa", calls(gl)), 8, 8)
    gl.create_context(8, 8)
    for ours, theirs in zip(calls(gl), got["mesa"]):
        np.testing.assert_array_equal(ours, theirs)
