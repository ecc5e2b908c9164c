"""The GL 1.1-1.5 calls that GL compiles into display lists (glLogicOp, glPointParameter,
glSampleCoverage, glBeginQuery/glEndQuery, glCompressedTexImage2D) run from a list as Mesa
runs them; those it does not compile (buffer objects) run at once."""
import numpy as np

from softgl import gl
from softgl.gl import compressed as C

from .programs import setup_2d, setup_3d


def draw_list(GL):
    setup_3d(GL, distance=2.0)
    data = np.random.default_rng(4).integers(0, 256, 32, dtype=np.uint8).tobytes()
    tex = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST)
    lst = GL.glGenLists(1)
    GL.glNewList(lst, GL.GL_COMPILE)
    GL.glCompressedTexImage2D(GL.GL_TEXTURE_2D, 0, C.GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 8, 8, 0, data)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glBegin(GL.GL_QUADS)
    # past the left, top and bottom clip planes: texel-edge ties at the vertices clipping makes
    for s, t, x, y in ((0, 0, -1.2, -0.8), (1, 0, 0.2, -0.8), (1, 1, 0.2, 0.8), (0, 1, -1.2, 0.8)):
        GL.glTexCoord2f(s, t)
        GL.glVertex3f(x, y, 0)
    GL.glEnd()
    GL.glDisable(GL.GL_TEXTURE_2D)
    GL.glPointSize(10)
    GL.glPointParameterfv(GL.GL_POINT_DISTANCE_ATTENUATION, (0.0, 0.0, 0.1))
    GL.glEnable(GL.GL_COLOR_LOGIC_OP)
    GL.glLogicOp(GL.GL_XOR)
    GL.glBegin(GL.GL_POINTS)
    for k in range(6):
        GL.glColor3f(1.0, 0.6, 0.2)
        GL.glVertex3f(0.5 + 0.15 * k, -0.5 + 0.2 * k, -1.5 * k)
    GL.glEnd()
    GL.glDisable(GL.GL_COLOR_LOGIC_OP)
    GL.glEndList()
    # nothing of it ran while compiling
    assert not GL.glIsEnabled(GL.GL_COLOR_LOGIC_OP)
    GL.glCallList(lst)


def test_compiled_calls_draw_as_mesa_draws_them(compare):
    compare(draw_list)


def _count_script(GL):
    setup_2d(GL)
    q = int(np.asarray(GL.glGenQueries(1)).reshape(-1)[0])
    lst = GL.glGenLists(1)
    GL.glNewList(lst, GL.GL_COMPILE)
    GL.glBeginQuery(GL.GL_SAMPLES_PASSED, q)
    GL.glRecti(10, 10, 30, 20)
    GL.glEndQuery(GL.GL_SAMPLES_PASSED)
    GL.glEndList()
    compiled_only = bool(GL.glIsQuery(q))
    GL.glCallList(lst)
    return compiled_only, int(GL.glGetQueryObjectuiv(q, GL.GL_QUERY_RESULT))


def test_queries_in_a_display_list_match_mesa(mesa):
    expected = []
    mesa.render(lambda GL: expected.append(_count_script(GL)), 96, 72)
    gl.create_context(96, 72)
    assert _count_script(gl) == expected[0] == (False, 200)


def test_buffer_calls_run_at_once_while_compiling():
    gl.create_context(8, 8)
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    b = gl.glGenBuffers(1)
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, b)
    gl.glBufferData(gl.GL_ARRAY_BUFFER, 4, b"abcd", gl.GL_STATIC_DRAW)
    gl.glEndList()
    assert gl.glGetBufferSubData(gl.GL_ARRAY_BUFFER, 0, 4).tobytes() == b"abcd"
    assert gl.glGetError() == gl.GL_NO_ERROR
