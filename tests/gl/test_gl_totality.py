"""No exception leaves a GL call (issue 14, item 5): NaN, inf, singular matrices and odd
strides set GL's error or do what Mesa does. Each case runs on softgl and on Mesa llvmpipe,
and the glGetError codes after every call must agree."""
import math

import numpy as np
import pytest

INF, NAN = math.inf, math.nan


def errors_after_each_call(gl, calls):
    """Run ``calls(gl)`` (a generator of thunks) and return glGetError after each one."""
    codes = []
    for call in calls(gl):
        try:
            call()
        except Exception as e:            # PyOpenGL raises the code it read, then clears it
            if not hasattr(e, "err"):
                raise
            codes.append(int(e.err))
            continue
        codes.append(int(gl.glGetError()))
    return codes


def point(gl, p):
    """One point in one glBegin/glEnd (glGetError is not allowed inside; Mesa crashes on it)."""
    gl.glBegin(gl.GL_POINTS)
    gl.glVertex3f(*p)
    gl.glEnd()


def border_colour(value):
    def calls(gl):
        yield lambda: gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
        yield lambda: gl.glTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BORDER_COLOR,
                                          np.array([value, 0, 0, 1], np.float32))
    return calls


def env_colour(value):
    def calls(gl):
        yield lambda: gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR,
                                    np.array([value, 0, 0, 1], np.float32))
    return calls


def rotate_inf(gl):
    yield lambda: gl.glRotatef(INF, 0, 0, 1)
    yield lambda: gl.glRotatef(NAN, 0, 0, 1)
    yield lambda: gl.glRotatef(30, INF, 0, 1)
    yield lambda: point(gl, (0, 0, 0))


def singular_clip_plane(gl):
    yield lambda: gl.glScalef(1, 1, 0)
    yield lambda: gl.glClipPlane(gl.GL_CLIP_PLANE0, np.array([1, 0, 0, 0], np.float64))
    yield lambda: gl.glEnable(gl.GL_CLIP_PLANE0)
    yield lambda: (gl.glBegin(gl.GL_TRIANGLES), [gl.glVertex2f(*v) for v in ((0, 0), (1, 0), (0, 1))],
                   gl.glEnd())


def infinite_frustum_lit_point(gl):
    yield lambda: gl.glMatrixMode(gl.GL_PROJECTION)
    yield lambda: gl.glFrustum(-INF, 1, -1, 1, 0.5, 10)
    yield lambda: gl.glMatrixMode(gl.GL_MODELVIEW)
    yield lambda: gl.glEnable(gl.GL_LIGHTING)
    yield lambda: gl.glEnable(gl.GL_LIGHT0)
    yield lambda: (gl.glBegin(gl.GL_POINTS),
                   gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, np.array([1, 0, 0, 1], np.float32)),
                   gl.glVertex3f(0, 0, -1), gl.glEnd())


def singular_modelview_lit_point(gl):
    yield lambda: gl.glScalef(0, 0, 0)
    yield lambda: gl.glEnable(gl.GL_LIGHTING)
    yield lambda: gl.glEnable(gl.GL_LIGHT0)
    yield lambda: (gl.glBegin(gl.GL_POINTS), gl.glNormal3f(0, 0, 1), gl.glVertex3f(0, 0, 0), gl.glEnd())


_points = np.arange(16, dtype=np.float64) / 16


def short_stride(gl):
    yield lambda: gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    yield lambda: gl.glVertexPointer(4, gl.GL_DOUBLE, 16, _points)
    yield lambda: gl.glDrawArrays(gl.GL_POINTS, 0, 2)
    yield lambda: gl.glDisableClientState(gl.GL_VERTEX_ARRAY)


CASES = {
    "border colour inf": border_colour(INF), "border colour nan": border_colour(NAN),
    "border colour -inf": border_colour(-INF),
    "env colour inf": env_colour(INF), "env colour nan": env_colour(NAN),
    "rotate inf": rotate_inf, "scale 0 then clip plane": singular_clip_plane,
    "frustum -inf then lit point": infinite_frustum_lit_point,
    "singular modelview lit point": singular_modelview_lit_point,
    "vertex stride smaller than the element": short_stride,
}


@pytest.mark.parametrize("name", list(CASES))
def test_gl_call_sets_the_error_mesa_sets_and_raises_nothing(name, mesa):
    from softgl import gl
    expected = []
    mesa.render(lambda GL: expected.extend(errors_after_each_call(GL, CASES[name])), 8, 8)
    gl.create_context(8, 8)
    got = errors_after_each_call(gl, CASES[name])
    gl.glFinish()
    assert gl.glGetError() == gl.GL_NO_ERROR
    assert got == expected


def test_an_unforeseen_numeric_failure_is_gl_invalid_value():
    """The dispatch backstop: an entry point whose arithmetic fails sets GL_INVALID_VALUE."""
    from softgl import gl
    from softgl.gl.dispatch import glfunc

    @glfunc()
    def broken(c, x):
        return 1 / x

    gl.create_context(4, 4)
    assert broken(0) is None
    assert gl.glGetError() == gl.GL_INVALID_VALUE
    assert broken(2) == 0.5 and gl.glGetError() == gl.GL_NO_ERROR


def call_lists(gl):
    yield lambda: gl.glNewList(1, gl.GL_COMPILE)
    yield lambda: gl.glEndList()
    yield lambda: gl.glCallLists(-1, gl.GL_UNSIGNED_INT, np.array([1], np.uint32))
    yield lambda: gl.glCallLists(1, 0x1234, np.array([1], np.uint32))
    yield lambda: gl.glCallLists(1, gl.GL_UNSIGNED_INT, np.array([1], np.uint32))
    yield lambda: gl.glCallList(0)
    yield lambda: gl.glCallList(1)


def rect_inside_begin(gl):
    yield lambda: (gl.glBegin(gl.GL_TRIANGLES), gl.glRectf(0, 0, 1, 1), gl.glEnd())


GET_NAMES = ["GL_UNPACK_ROW_LENGTH", "GL_UNPACK_SKIP_ROWS", "GL_UNPACK_SKIP_PIXELS", "GL_PACK_ROW_LENGTH",
             "GL_UNPACK_SWAP_BYTES", "GL_EDGE_FLAG", "GL_ATTRIB_STACK_DEPTH", "GL_CLIENT_ATTRIB_STACK_DEPTH",
             "GL_RENDER_MODE", "GL_INDEX_MODE", "GL_AUX_BUFFERS", "GL_SAMPLE_BUFFERS", "GL_READ_BUFFER",
             "GL_DRAW_BUFFER"]


@pytest.mark.parametrize("calls", [call_lists, rect_inside_begin], ids=["glCallLists", "glRectf in glBegin"])
def test_list_and_rect_errors_match_mesa(calls, mesa):
    from softgl import gl
    expected = []
    mesa.render(lambda GL: expected.extend(errors_after_each_call(GL, calls)), 8, 8)
    gl.create_context(8, 8)
    assert errors_after_each_call(gl, calls) == expected


def test_the_fourteen_integer_names_answer_as_mesa_does(mesa):
    from softgl import gl

    def values(GL):
        GL.glPixelStorei(GL.GL_UNPACK_ROW_LENGTH, 7)
        out = [(int(np.asarray(GL.glGetIntegerv(getattr(GL, n))).reshape(-1)[0]), int(GL.glGetError()))
               for n in GET_NAMES]
        # softgl's GL_NO_ERROR vs PyOpenGL raising: both give (value, 0) when all is well
        GL.glPixelStorei(GL.GL_UNPACK_ROW_LENGTH, 0)
        return out

    expected = []
    mesa.render(lambda GL: expected.extend(values(GL)), 8, 8)
    gl.create_context(8, 8)
    assert dict(zip(GET_NAMES, values(gl))) == dict(zip(GET_NAMES, expected))


def test_get_material_follows_the_colour_under_color_material(mesa):
    from softgl import gl

    def values(GL):
        GL.glColorMaterial(GL.GL_FRONT, GL.GL_DIFFUSE)
        GL.glEnable(GL.GL_COLOR_MATERIAL)
        GL.glColor4f(0.25, 0.5, 0.75, 1.0)
        diffuse = np.asarray(GL.glGetMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE), float).tolist()
        ambient = np.asarray(GL.glGetMaterialfv(GL.GL_FRONT, GL.GL_AMBIENT), float).tolist()
        return [diffuse, ambient]

    expected = []
    mesa.render(lambda GL: expected.extend(values(GL)), 8, 8)
    gl.create_context(8, 8)
    assert np.allclose(values(gl), expected) and np.allclose(expected[0], (0.25, 0.5, 0.75, 1.0))


def test_eight_clip_planes_as_mesa(mesa, compare):
    """Mesa has 8 user clip planes; the eighth clips like the first."""
    def draw(gl):
        assert int(np.asarray(gl.glGetIntegerv(gl.GL_MAX_CLIP_PLANES)).reshape(-1)[0]) == 8
        gl.glClearColor(0, 0, 0, 1)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glClipPlane(gl.GL_CLIP_PLANE0 + 7, np.array([1.0, 0.0, 0.0, 0.1]))
        gl.glClipPlane(gl.GL_CLIP_PLANE0 + 6, np.array([0.0, -1.0, 0.0, 0.3]))
        gl.glEnable(gl.GL_CLIP_PLANE0 + 7)
        gl.glEnable(gl.GL_CLIP_PLANE0 + 6)
        gl.glColor3f(1.0, 0.5, 0.25)
        gl.glRectf(-0.8, -0.8, 0.8, 0.8)

    compare(draw, 32, 32)


def test_a_queued_draw_under_a_nan_modelview_draws_nothing_and_raises_nothing():
    from softgl import gl
    gl.create_context(8, 8)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glRotatef(math.nan, 0, 0, 1)
    gl.glBegin(gl.GL_TRIANGLES)
    for p in ((-1, -1, 0), (1, -1, 0), (0, 1, 0)):
        gl.glVertex3f(*p)
    gl.glEnd()
    gl.glFinish()
    assert gl.glGetError() == gl.GL_NO_ERROR
    assert not gl.read_image()[..., :3].any()
