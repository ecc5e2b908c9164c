"""Evaluators against Mesa: Bezier curves and patches through glMap*, glEvalCoord*, glMapGrid*,
glEvalMesh*, glEvalPoint*, in and out of display lists, and the maps' state and errors."""
import numpy as np
import pytest

from .programs import setup_2d, setup_3d

# The Red Book's bezsurf.c control points, a 4 x 4 bicubic patch
PATCH = np.array([[[-1.5, -1.5, 4.0], [-0.5, -1.5, 2.0], [0.5, -1.5, -1.0], [1.5, -1.5, 2.0]],
                  [[-1.5, -0.5, 1.0], [-0.5, -0.5, 3.0], [0.5, -0.5, 0.0], [1.5, -0.5, -1.0]],
                  [[-1.5, 0.5, 4.0], [-0.5, 0.5, 0.0], [0.5, 0.5, 3.0], [1.5, 0.5, 4.0]],
                  [[-1.5, 1.5, -2.0], [-0.5, 1.5, -2.0], [0.5, 1.5, 0.0], [1.5, 1.5, -1.0]]]) * 0.5
CURVE = np.array([[8.0, 10.0, 0.0], [20.0, 70.0, 0.0], [60.0, -30.0, 0.0], [88.0, 60.0, 0.0]])


def lit_patch(gl, mode="GL_FILL", auto_normal=True, grid=(12, 10)):
    setup_3d(gl, distance=4.5)
    gl.glRotatef(-60.0, 1.0, 0.3, 0.0)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 1.0, 2.0, 0.0))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, (0.7, 0.6, 0.2, 1.0))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.5, 0.5, 0.5, 1.0))
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 30.0)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, PATCH)
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    if auto_normal:
        gl.glEnable(gl.GL_AUTO_NORMAL)
    else:
        normals = np.zeros((2, 2, 3))
        normals[..., 2] = 1.0
        normals[1, 1] = (0.6, 0.0, 0.8)
        gl.glMap2f(gl.GL_MAP2_NORMAL, 0.0, 1.0, 0.0, 1.0, normals)
        gl.glEnable(gl.GL_MAP2_NORMAL)
    gl.glMapGrid2f(grid[0], 0.0, 1.0, grid[1], 0.0, 1.0)
    gl.glEvalMesh2(getattr(gl, mode), 0, grid[0], 0, grid[1])


@pytest.mark.parametrize("auto_normal", [True, False])
def test_lit_bezier_patch(compare, auto_normal):
    compare(lambda gl: lit_patch(gl, auto_normal=auto_normal))


@pytest.mark.parametrize("mode", ["GL_LINE", "GL_POINT"])
def test_patch_mesh_lines_and_points(compare, mode):
    compare(lambda gl: lit_patch(gl, mode, grid=(8, 6)))


def test_rational_patch_with_vertex_4_and_colour(compare):
    def draw(gl):
        setup_3d(gl, distance=4.5)
        gl.glRotatef(-50.0, 1.0, 0.0, 0.0)
        w = np.ones((4, 4, 1))
        w[1:3, 1:3] = 2.5
        gl.glMap2f(gl.GL_MAP2_VERTEX_4, 0.0, 1.0, 0.0, 1.0, np.concatenate([PATCH * w, w], 2))
        colours = np.array([[[1.0, 0.0, 0.0, 1.0], [0.0, 1.0, 0.0, 1.0]], [[0.0, 0.0, 1.0, 1.0], [1.0, 1.0, 0.0, 1.0]]])
        gl.glMap2f(gl.GL_MAP2_COLOR_4, 0.0, 1.0, 0.0, 1.0, colours)
        gl.glEnable(gl.GL_MAP2_VERTEX_4)
        gl.glEnable(gl.GL_MAP2_COLOR_4)
        gl.glMapGrid2d(10, 0.0, 1.0, 10, 0.0, 1.0)
        gl.glEvalMesh2(gl.GL_FILL, 0, 10, 0, 10)
    compare(draw)


def test_textured_evaluated_surface(compare):
    def draw(gl):
        setup_3d(gl, distance=4.5)
        gl.glRotatef(-55.0, 1.0, 0.0, 0.2)
        tex = gl.glGenTextures(1)
        gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
        checker = (((np.indices((16, 16)).sum(0) // 2) % 2) * 200 + 40).astype(np.uint8)
        image = np.stack([checker, 255 - checker, np.full_like(checker, 128)], -1)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 16, 16, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, image.tobytes())
        for p in (gl.GL_TEXTURE_MIN_FILTER, gl.GL_TEXTURE_MAG_FILTER):
            gl.glTexParameteri(gl.GL_TEXTURE_2D, p, gl.GL_LINEAR)
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
        st = np.array([[[0.0, 0.0], [0.0, 1.0]], [[1.0, 0.0], [1.0, 1.0]]])
        gl.glMap2f(gl.GL_MAP2_TEXTURE_COORD_2, 0.0, 1.0, 0.0, 1.0, st)
        gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, PATCH)
        gl.glEnable(gl.GL_MAP2_TEXTURE_COORD_2)
        gl.glEnable(gl.GL_MAP2_VERTEX_3)
        gl.glMapGrid2f(14, 0.0, 1.0, 14, 0.0, 1.0)
        gl.glEvalMesh2(gl.GL_FILL, 0, 14, 0, 14)
    compare(draw)


def test_bezier_curve_eval_coord_and_mesh(mesa):
    from .test_stipple_and_edge_flags import compare_sparse

    def draw(gl):
        setup_2d(gl)
        gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, CURVE)
        colours = np.array([[1.0, 0.2, 0.2, 1.0], [0.2, 1.0, 0.2, 1.0], [0.2, 0.2, 1.0, 1.0]])
        gl.glMap1f(gl.GL_MAP1_COLOR_4, 0.0, 1.0, colours)
        gl.glEnable(gl.GL_MAP1_VERTEX_3)
        gl.glEnable(gl.GL_MAP1_COLOR_4)
        gl.glBegin(gl.GL_LINE_STRIP)
        for i in range(31):
            gl.glEvalCoord1f(i / 30.0)
        gl.glEnd()
        # the same curve, 10 higher, from the grid; and its control points as grid points
        gl.glTranslatef(0.0, 6.0, 0.0)
        gl.glMapGrid1f(20, 0.0, 1.0)
        gl.glEvalMesh1(gl.GL_LINE, 0, 20)
        gl.glPointSize(3.0)
        gl.glTranslatef(0.3, 4.3, 0.0)     # the end points off pixel corners: a wide point there is a tie
        gl.glEvalMesh1(gl.GL_POINT, 2, 18)
        gl.glBegin(gl.GL_POINTS)
        gl.glEvalPoint1(0)
        gl.glEvalPoint1(20)
        gl.glEnd()
    compare_sparse(mesa, draw)


def test_evaluators_in_display_lists(compare):
    def draw(gl):
        lst = gl.glGenLists(1)
        gl.glNewList(lst, gl.GL_COMPILE)
        gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, PATCH)
        gl.glEnable(gl.GL_MAP2_VERTEX_3)
        gl.glEnable(gl.GL_AUTO_NORMAL)
        gl.glMapGrid2f(10, 0.0, 1.0, 10, 0.0, 1.0)
        gl.glEvalMesh2(gl.GL_FILL, 0, 10, 0, 10)
        gl.glBegin(gl.GL_TRIANGLE_STRIP)            # glEvalPoint2 and glEvalCoord2 recorded too
        for i in range(11):
            gl.glEvalPoint2(i, 10)
            gl.glEvalCoord2f(i / 10.0, 1.0)
        gl.glEnd()
        gl.glEndList()
        setup_3d(gl, distance=4.5)
        gl.glRotatef(-60.0, 1.0, 0.3, 0.0)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
        gl.glCallList(lst)
        gl.glTranslatef(0.4, 0.0, 0.0)
        gl.glCallList(lst)
    compare(draw)


def _raw_get_map(gl, name, target, query, n):
    """glGetMap*v as C has it (PyOpenGL's wrapper has no output size for these)."""
    import ctypes
    from OpenGL.raw.GL.VERSION import GL_1_0 as raw
    kind = {"glGetMapfv": ctypes.c_float, "glGetMapdv": ctypes.c_double, "glGetMapiv": ctypes.c_int}[name]
    buf = (kind * n)()
    getattr(raw, name)(target, query, buf)
    return list(buf)


def test_map_state_and_errors(mesa):
    from softgl import gl as sgl
    from .test_attrib_stack import error_of
    got = {}

    def program(gl, get_map):
        out = []
        gl.glMap2f(gl.GL_MAP2_VERTEX_3, -1.0, 2.0, 0.5, 1.5, PATCH[:3, :2])
        gl.glMap1d(gl.GL_MAP1_TEXTURE_COORD_2, 1.0, 3.0, np.array([[0.0, 1.0], [2.0, 3.0], [4.0, 5.0]]))
        out += get_map(gl, "glGetMapfv", gl.GL_MAP2_VERTEX_3, gl.GL_COEFF, 18)
        out += get_map(gl, "glGetMapiv", gl.GL_MAP2_VERTEX_3, gl.GL_ORDER, 2)
        out += get_map(gl, "glGetMapdv", gl.GL_MAP2_VERTEX_3, gl.GL_DOMAIN, 4)
        out += get_map(gl, "glGetMapdv", gl.GL_MAP1_TEXTURE_COORD_2, gl.GL_COEFF, 6)
        out += get_map(gl, "glGetMapiv", gl.GL_MAP1_TEXTURE_COORD_2, gl.GL_ORDER, 1)
        out += get_map(gl, "glGetMapfv", gl.GL_MAP1_NORMAL, gl.GL_COEFF, 3)          # the initial map
        out += get_map(gl, "glGetMapfv", gl.GL_MAP1_NORMAL, gl.GL_DOMAIN, 2)
        gl.glMapGrid2f(7, 0.25, 0.75, 3, -1.0, 1.0)
        out += [float(v) for v in gl.glGetFloatv(gl.GL_MAP2_GRID_DOMAIN)]
        out += [int(v) for v in gl.glGetIntegerv(gl.GL_MAP2_GRID_SEGMENTS)]
        out.append(int(gl.glGetIntegerv(gl.GL_MAX_EVAL_ORDER)))
        out.append(int(gl.glGetError()))
        out.append(error_of(gl, "glMapGrid1f", 0, 0.0, 1.0))                           # INVALID_VALUE
        out.append(error_of(gl, "glMap1f", gl.GL_MAP1_VERTEX_3, 0.5, 0.5, CURVE))     # u1 == u2
        out.append(error_of(gl, "glMap1f", gl.GL_MAP2_VERTEX_3, 0.0, 1.0, CURVE))     # a 2D target
        out.append(error_of(gl, "glMap1f", gl.GL_MAP1_VERTEX_3, 0.0, 1.0, np.zeros((31, 3))))   # order
        out.append(error_of(gl, "glEvalMesh1", gl.GL_FILL, 0, 3))                      # not for 1D
        out.append(error_of(gl, "glEvalMesh2", gl.GL_QUADS, 0, 3, 0, 3))
        return out
    mesa.render(lambda GL: got.__setitem__("mesa", program(GL, _raw_get_map)), 8, 8)
    sgl.create_context(8, 8)
    mine = program(sgl, lambda gl, name, t, q, n: [float(v) for v in np.asarray(getattr(gl, name)(t, q)).reshape(-1)])
    assert np.allclose(mine, got["mesa"], atol=1e-6), (mine, got["mesa"])


def test_odd_arguments_set_the_errors_mesa_sets(mesa):
    """NaN, infinities and out-of-range values in the new entry points: the glGetError codes
    after each call agree with Mesa's and nothing raises."""
    import math
    from softgl import gl as sgl
    from .test_gl_totality import errors_after_each_call
    nan, inf = math.nan, math.inf

    def calls(gl):
        yield lambda: gl.glMapGrid1f(4, nan, 1.0)
        yield lambda: gl.glMapGrid2f(-1, 0.0, 1.0, 2, 0.0, 1.0)
        yield lambda: gl.glMap1f(gl.GL_MAP1_VERTEX_3, nan, 1.0, CURVE)
        yield lambda: gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, inf, CURVE)
        yield lambda: gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 1.0, 1.0, PATCH)
        yield lambda: gl.glMap1f(gl.GL_MAP1_COLOR_4, 0.0, 1.0, np.full((3, 4), nan))
        yield lambda: gl.glEnable(gl.GL_MAP1_VERTEX_3)
        yield lambda: gl.glEnable(gl.GL_MAP1_COLOR_4)
        yield lambda: (gl.glBegin(gl.GL_POINTS), gl.glEvalCoord1f(nan), gl.glEvalCoord1f(inf), gl.glEnd())
        yield lambda: gl.glEvalMesh1(gl.GL_LINE, 3, 1)            # an empty range
        yield lambda: gl.glEvalMesh2(gl.GL_FILL, 0, 2, 5, 1)
        yield lambda: gl.glLineStipple(-5, 0xFFFFFF)
        yield lambda: gl.glPushAttrib(0)
        yield lambda: gl.glPopAttrib()
        yield lambda: gl.glPushClientAttrib(0)
        yield lambda: gl.glPopClientAttrib()
        yield lambda: gl.glPassThrough(nan)
        yield lambda: gl.glLoadName(3)                            # ignored outside GL_SELECT
        yield lambda: gl.glEdgeFlagPointer(-1, bytes(4))
    got = {}
    mesa.render(lambda GL: got.__setitem__("mesa", errors_after_each_call(GL, calls)), 8, 8)
    sgl.create_context(8, 8)
    assert errors_after_each_call(sgl, calls) == got["mesa"]
