"""Occlusion queries (softgl.gl.occlusion): GL_SAMPLES_PASSED counts against the pixel
count of known shapes and against Mesa llvmpipe, and the errors call by call."""
import numpy as np

from softgl import gl

from .programs import setup_2d, setup_3d, sphere


def _count(GL, draw):
    q = int(np.asarray(GL.glGenQueries(1)).reshape(-1)[0])
    GL.glBeginQuery(GL.GL_SAMPLES_PASSED, q)
    draw()
    GL.glEndQuery(GL.GL_SAMPLES_PASSED)
    return int(GL.glGetQueryObjectuiv(q, GL.GL_QUERY_RESULT))


def rectangles(GL):
    """Samples of pixel-aligned rectangles: drawn, behind the depth buffer, cut by stencil."""
    setup_2d(GL)
    GL.glDisable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_DEPTH_TEST)
    counts = [_count(GL, lambda: GL.glRecti(10, 10, 50, 30))]                 # 40 x 20
    GL.glDepthFunc(GL.GL_LESS)
    counts.append(_count(GL, lambda: GL.glRecti(30, 0, 70, 20)))             # 40 x 20, 20 x 10 of it behind
    GL.glColorMask(False, False, False, False)
    GL.glDepthMask(False)
    counts.append(_count(GL, lambda: GL.glRecti(0, 0, 96, 72)))              # all but the 1400 drawn; masks
                                                                             # do not matter
    GL.glColorMask(True, True, True, True)
    GL.glDepthMask(True)
    GL.glDisable(GL.GL_DEPTH_TEST)
    GL.glEnable(GL.GL_STENCIL_TEST)
    GL.glClearStencil(0)
    GL.glClear(GL.GL_STENCIL_BUFFER_BIT)
    GL.glStencilFunc(GL.GL_ALWAYS, 1, 0xFF)
    GL.glStencilOp(GL.GL_KEEP, GL.GL_KEEP, GL.GL_REPLACE)
    counts.append(_count(GL, lambda: GL.glRecti(0, 0, 16, 16)))
    GL.glStencilFunc(GL.GL_EQUAL, 1, 0xFF)
    counts.append(_count(GL, lambda: GL.glRecti(8, 8, 40, 40)))              # only the 8 x 8 stencilled
    GL.glDisable(GL.GL_STENCIL_TEST)
    GL.glEnable(GL.GL_ALPHA_TEST)
    GL.glAlphaFunc(GL.GL_GREATER, 0.5)
    GL.glColor4f(1, 1, 1, 0.25)
    counts.append(_count(GL, lambda: GL.glRecti(0, 0, 10, 10)))              # the alpha test fails all
    GL.glDisable(GL.GL_ALPHA_TEST)
    counts.append(_count(GL, lambda: None))                                  # nothing drawn
    return counts


def test_samples_passed_counts_pixels():
    gl.create_context(96, 72)
    assert rectangles(gl) == [800, 600, 96 * 72 - 800 - 600, 256, 64, 0, 0]


def test_samples_passed_matches_mesa(mesa):
    def scene(GL):
        setup_3d(GL)
        GL.glEnable(GL.GL_LIGHTING)
        GL.glEnable(GL.GL_LIGHT0)
        counts = [_count(GL, lambda: sphere(GL, radius=1.0))]
        GL.glTranslatef(0.6, 0.2, -0.8)
        counts.append(_count(GL, lambda: sphere(GL, radius=0.9)))             # partly behind the first
        counts.append(_count(GL, lambda: _points_and_lines(GL)))              # points and lines count too
        return counts

    expected = []
    mesa.render(lambda GL: expected.extend(scene(GL) + rectangles(GL)), 96, 72)
    gl.create_context(96, 72)
    got = scene(gl) + rectangles(gl)
    assert got[0] > 1000 and got[1] > 100
    # the counts follow from the rasterization rules, which softgl shares with llvmpipe
    assert got == expected


def _points_and_lines(GL):
    GL.glPointSize(3)
    GL.glBegin(GL.GL_POINTS)
    for x in (-1.2, 0.0, 1.2):
        GL.glVertex3f(x, 1.1, 1.0)
    GL.glEnd()
    GL.glBegin(GL.GL_LINES)
    GL.glVertex3f(-1.5, -1.0, 1.0)
    GL.glVertex3f(1.5, -0.9, 1.0)
    GL.glEnd()
    GL.glPointSize(1)


def _code(GL, call, *args):
    try:
        result = call(*args)
    except Exception as e:          # PyOpenGL's GLError
        if not hasattr(e, "err"):
            raise
        return int(e.err), None
    code = int(GL.glGetError())
    return code, (None if code or result is None else int(np.asarray(result).reshape(-1)[0]))


def query_error_script(GL):
    a, b = (int(x) for x in GL.glGenQueries(2))
    steps = [
        ("is query before begin", GL.glIsQuery, a),
        ("begin", GL.glBeginQuery, GL.GL_SAMPLES_PASSED, a),
        ("is query after begin", GL.glIsQuery, a),
        ("begin a second", GL.glBeginQuery, GL.GL_SAMPLES_PASSED, b),
        ("current query", GL.glGetQueryiv, GL.GL_SAMPLES_PASSED, GL.GL_CURRENT_QUERY),
        ("counter bits", GL.glGetQueryiv, GL.GL_SAMPLES_PASSED, GL.GL_QUERY_COUNTER_BITS),
        ("result while active", GL.glGetQueryObjectiv, a, GL.GL_QUERY_RESULT),
        ("delete the active one", GL.glDeleteQueries, 1, np.array([a], np.uint32)),
        ("current query after delete", GL.glGetQueryiv, GL.GL_SAMPLES_PASSED, GL.GL_CURRENT_QUERY),
        ("end with none active", GL.glEndQuery, GL.GL_SAMPLES_PASSED),
        ("begin name 0", GL.glBeginQuery, GL.GL_SAMPLES_PASSED, 0),
        ("begin a bad target", GL.glBeginQuery, GL.GL_TEXTURE_2D, b),
        ("begin a name never generated", GL.glBeginQuery, GL.GL_SAMPLES_PASSED, 555),
        ("end", GL.glEndQuery, GL.GL_SAMPLES_PASSED),
        ("end a bad target", GL.glEndQuery, GL.GL_TEXTURE_2D),
        ("is query 555", GL.glIsQuery, 555),
        ("result of one never begun", GL.glGetQueryObjectiv, b, GL.GL_QUERY_RESULT),
        ("result", GL.glGetQueryObjectuiv, 555, GL.GL_QUERY_RESULT),
        ("available", GL.glGetQueryObjectuiv, 555, GL.GL_QUERY_RESULT_AVAILABLE),
        ("result, a bad pname", GL.glGetQueryObjectuiv, 555, GL.GL_TEXTURE_2D),
        ("query, a bad pname", GL.glGetQueryiv, GL.GL_SAMPLES_PASSED, GL.GL_TEXTURE_2D),
        ("query, a bad target", GL.glGetQueryiv, GL.GL_TEXTURE_2D, GL.GL_CURRENT_QUERY),
        ("begin with another target", GL.glBeginQuery, GL.GL_ANY_SAMPLES_PASSED, 555),
        ("any samples", GL.glBeginQuery, GL.GL_ANY_SAMPLES_PASSED, b),
        ("end any samples", GL.glEndQuery, GL.GL_ANY_SAMPLES_PASSED),
        ("any samples result", GL.glGetQueryObjectiv, b, GL.GL_QUERY_RESULT),
        ("delete a negative count", GL.glDeleteQueries, -1, np.array([1], np.uint32)),
        ("delete name 0", GL.glDeleteQueries, 1, np.array([0], np.uint32)),
    ]
    return [(label,) + _code(GL, call, *args) for label, call, *args in steps]


def test_query_errors_match_mesa(mesa):
    expected = []
    mesa.render(lambda GL: expected.extend(query_error_script(GL)), 8, 8)
    gl.create_context(8, 8)
    got = query_error_script(gl)
    for e, g in zip(expected, got):
        assert g == e, f"{e[0]}: Mesa gives {e[1:]}, softgl {g[1:]}"
    assert len(got) == len(expected)
