"""Commands GL executes at once instead of compiling into a display list (GL 2.1 section
5.4), and proxy textures: the values seen while a list is compiled, and after it is called,
must be Mesa llvmpipe's."""
import numpy as np
import pytest


def _plain(v):
    """A query's answer as plain ints and floats, whichever library gave it."""
    if isinstance(v, (bytes, bytearray)):
        return list(v)
    a = np.asarray(v)
    if a.dtype == bool:
        a = a.astype(int)
    return a.round(6).tolist()


def observe(gl, calls):
    """Run ``calls(gl)`` (a generator of (label, thunk)); a thunk returning a value records
    it with its label, and every thunk records the glGetError after it."""
    seen = []
    for label, call in calls(gl):
        try:
            value = call()
        except Exception as e:          # PyOpenGL raises the code it read, then clears it
            if not hasattr(e, "err"):
                raise
            seen.append((label, None, int(e.err)))
            continue
        seen.append((label, None if value is None else _plain(value), int(gl.glGetError())))
    return seen


def none(_):
    """For calls whose PyOpenGL wrapper returns what they were given."""
    return None


def _proxy_width(gl, target=None, level=0):
    target = gl.GL_PROXY_TEXTURE_2D if target is None else target
    return [gl.glGetTexLevelParameteriv(target, level, p)
            for p in (gl.GL_TEXTURE_WIDTH, gl.GL_TEXTURE_HEIGHT, gl.GL_TEXTURE_RED_SIZE, gl.GL_TEXTURE_BORDER)]


def not_compiled(gl):
    vertices = np.zeros((4, 3), np.float32)
    texcoords = np.zeros((4, 2), np.float32)
    proxy = lambda w, h, level=0: gl.glTexImage2D(gl.GL_PROXY_TEXTURE_2D, level, gl.GL_RGBA, w, h, 0, gl.GL_RGBA,
                                                  gl.GL_UNSIGNED_BYTE, None)
    yield "proxy before", lambda: proxy(8, 8)
    yield "texture 7", lambda: gl.glBindTexture(gl.GL_TEXTURE_2D, 7)
    yield "list", lambda: gl.glNewList(5, gl.GL_COMPILE)
    # executed at once
    yield "proxy 2D", lambda: proxy(64, 32)
    yield "proxy 2D state", lambda: _proxy_width(gl)
    yield "proxy 1D", lambda: gl.glTexImage1D(gl.GL_PROXY_TEXTURE_1D, 0, gl.GL_LUMINANCE, 128, 0, gl.GL_RGBA,
                                              gl.GL_UNSIGNED_BYTE, None)
    yield "proxy 1D state", lambda: _proxy_width(gl, gl.GL_PROXY_TEXTURE_1D)
    yield "pixel store", lambda: gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 2)
    yield "alignment", lambda: gl.glGetIntegerv(gl.GL_UNPACK_ALIGNMENT)
    yield "client state", lambda: gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    yield "vertex pointer", lambda: none(gl.glVertexPointer(3, gl.GL_FLOAT, 0, vertices))
    yield "array on", lambda: gl.glIsEnabled(gl.GL_VERTEX_ARRAY)
    yield "client texture", lambda: gl.glClientActiveTexture(gl.GL_TEXTURE3)
    yield "texcoord pointer", lambda: none(gl.glTexCoordPointer(2, gl.GL_FLOAT, 0, texcoords))
    yield "client unit", lambda: gl.glGetIntegerv(gl.GL_CLIENT_ACTIVE_TEXTURE)
    yield "texcoord array", lambda: gl.glEnableClientState(gl.GL_TEXTURE_COORD_ARRAY)
    yield "texcoord array on", lambda: gl.glIsEnabled(gl.GL_TEXTURE_COORD_ARRAY)
    yield "client texture back", lambda: gl.glClientActiveTexture(gl.GL_TEXTURE0)
    yield "is list 5", lambda: gl.glIsList(5)
    yield "gen lists", lambda: gl.glIsList(gl.glGenLists(1))
    yield "delete lists", lambda: gl.glDeleteLists(40, 3)
    yield "gen textures", lambda: gl.glIsTexture(gl.glGenTextures(1))
    yield "resident", lambda: none(gl.glAreTexturesResident([7]))
    yield "delete textures", lambda: gl.glDeleteTextures([1])
    yield "flush", lambda: gl.glFlush()
    yield "finish", lambda: gl.glFinish()
    yield "read", lambda: gl.glReadPixels(0, 0, 2, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    # compiled, so not seen until the list runs
    yield "active texture", lambda: gl.glActiveTexture(gl.GL_TEXTURE2)
    yield "enable", lambda: gl.glEnable(gl.GL_LIGHTING)
    yield "clear colour", lambda: gl.glClearColor(0.25, 0.5, 0.75, 1.0)
    yield "unit while compiling", lambda: gl.glGetIntegerv(gl.GL_ACTIVE_TEXTURE)
    yield "lighting while compiling", lambda: gl.glIsEnabled(gl.GL_LIGHTING)
    yield "clear colour while compiling", lambda: gl.glGetFloatv(gl.GL_COLOR_CLEAR_VALUE)
    yield "end", lambda: gl.glEndList()
    yield "proxy between", lambda: proxy(16, 4)
    yield "call", lambda: gl.glCallList(5)
    # the list replays neither the proxy call nor the immediate ones
    yield "proxy after call", lambda: _proxy_width(gl)
    yield "unit after call", lambda: gl.glGetIntegerv(gl.GL_ACTIVE_TEXTURE)
    yield "lighting after call", lambda: gl.glIsEnabled(gl.GL_LIGHTING)
    yield "clear colour after call", lambda: gl.glGetFloatv(gl.GL_COLOR_CLEAR_VALUE)
    yield "client texture 3 again", lambda: gl.glClientActiveTexture(gl.GL_TEXTURE3)
    yield "texcoord array of unit 3", lambda: gl.glIsEnabled(gl.GL_TEXTURE_COORD_ARRAY)
    yield "client texture 0 again", lambda: gl.glClientActiveTexture(gl.GL_TEXTURE0)
    yield "texcoord array of unit 0", lambda: gl.glIsEnabled(gl.GL_TEXTURE_COORD_ARRAY)


def proxy_sizes(gl):
    """Too large an image empties the proxy's state with no error; other bad values are errors
    that leave it as it was."""
    def proxy(w, h, level=0, border=0, internal=None):
        return lambda: gl.glTexImage2D(gl.GL_PROXY_TEXTURE_2D, level, gl.GL_RGBA if internal is None else internal,
                                       w, h, border, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, None)
    yield "unset", lambda: _proxy_width(gl)
    for label, w, h, level, border, internal in (
            ("fits", 64, 32, 0, 0, None), ("RGB", 64, 32, 0, 0, gl.GL_RGB), ("too wide", 20000, 32, 0, 0, None),
            ("largest", 16384, 16384, 0, 0, None), ("negative", -1, 32, 0, 0, None),
            ("bad border", 64, 32, 0, 3, None), ("bad format", 64, 32, 0, 0, 0x1234), ("bad level", 64, 32, 20, 0, None),
            ("npot", 63, 32, 0, 0, None), ("level 1 too wide", 16384, 2, 1, 0, None),
            ("level 1 largest", 8192, 2, 1, 0, None), ("bordered", 66, 34, 0, 1, None),
            ("bordered too wide", 16387, 34, 0, 1, None), ("bordered largest", 16386, 4, 0, 1, None)):
        yield label, proxy(w, h, level, border, internal)
        yield label + " state", lambda: _proxy_width(gl)
        yield label + " level 1", lambda: _proxy_width(gl, level=1)
    yield "real target untouched", lambda: _proxy_width(gl, gl.GL_TEXTURE_2D)


@pytest.mark.parametrize("calls", [not_compiled, proxy_sizes], ids=["not compiled", "proxy sizes"])
def test_values_and_errors_match_mesa(calls, mesa):
    from softgl import gl
    expected = []
    mesa.render(lambda GL: expected.extend(observe(GL, calls)), 8, 8)
    gl.create_context(8, 8)
    got = observe(gl, calls)
    assert [g for g, e in zip(got, expected) if g != e] == [], [(g, e) for g, e in zip(got, expected) if g != e]
    assert len(got) == len(expected)


def test_a_proxy_call_in_a_list_is_not_recorded():
    from softgl import gl
    gl.create_context(4, 4)
    gl.glNewList(1, gl.GL_COMPILE)
    gl.glTexImage2D(gl.GL_PROXY_TEXTURE_2D, 0, gl.GL_RGBA, 4, 4, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, None)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(16))
    gl.glEndList()
    from softgl.gl.context import CURRENT
    assert len(CURRENT.ctx.lists[1]) == 1     # the real upload only


@pytest.mark.parametrize("mode", ["GL_COMPILE", "GL_COMPILE_AND_EXECUTE"])
def test_array_element_reads_the_arrays_when_the_list_is_compiled(compare, mode):
    """GL 2.1 section 5.4: glArrayElement in a list is compiled with the array values of that
    moment; changing the arrays before glCallList changes nothing."""
    xy = np.array([[0.1, 0.1], [0.9, 0.2], [0.5, 0.9], [0.1, 0.8]], np.float32)
    xyz = np.array([[0.2, 0.1, 0.0], [0.95, 0.5, 0.0], [0.3, 0.95, 0.0]], np.float32)
    colours = np.array([[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1], [1, 1, 0, 1]], np.float32)

    def draw(gl):
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glOrtho(0, 1, 0, 1, -1, 1)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        a, c = xy.copy(), colours.copy()
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, a)
        gl.glColorPointer(4, gl.GL_FLOAT, 0, c)
        gl.glNewList(1, getattr(gl, mode))
        gl.glBegin(gl.GL_TRIANGLES)
        for i in range(3):
            gl.glArrayElement(i)
        gl.glEnd()
        gl.glEndList()
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, xyz)        # other arrays: the list must not see them
        gl.glColorPointer(4, gl.GL_FLOAT, 0, colours[::-1].copy())
        gl.glTranslatef(0.05, 0.0, 0.0)
        gl.glCallList(1)
        gl.glBegin(gl.GL_LINES)                          # and outside a list they are read at once
        gl.glArrayElement(0)
        gl.glArrayElement(2)
        gl.glEnd()
    compare(draw, 64, 48)
