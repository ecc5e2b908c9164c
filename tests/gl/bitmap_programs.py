"""GL programs drawing bitmaps at raster positions, for tests/gl/test_bitmap.py.

Each is ``draw(gl)`` with only glXxx calls and GL_XXX names, so it runs unchanged on
softgl and on Mesa (PyOpenGL + OSMesa). ``PROGRAMS`` maps a name to the program.
"""
import numpy as np

WIDTH, HEIGHT = 96, 72

# a 13 x 10 arrow-and-ring pattern whose rows differ, so a flip or shift shows
_PATTERN = np.array([[(x * 7 + y * 3) % 5 < 2 or x == y or x == 12 - y for x in range(13)] for y in range(10)])


def pattern_bytes(alignment=1, lsb_first=False, row_length=0, skip_pixels=0, skip_rows=0):
    """The pattern packed as glBitmap reads it under the given unpack state."""
    h, w = _PATTERN.shape
    length = row_length or w
    stride = -(-(-(-length // 8)) // alignment) * alignment
    out = np.zeros((h + skip_rows, stride), np.uint8)
    for y in range(h):
        row = np.zeros(stride * 8, np.uint8)
        row[skip_pixels:skip_pixels + w] = _PATTERN[y]
        out[y + skip_rows] = np.packbits(row, bitorder="little" if lsb_first else "big")
    return out.tobytes()


def _ortho(gl, clear=(0.1, 0.1, 0.15, 1.0)):
    gl.glClearColor(*clear)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, WIDTH, 0, HEIGHT, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def _row(gl, data, n=5, move=(15, 3)):
    for _ in range(n):
        gl.glBitmap(13, 10, 2.0, 3.0, move[0], move[1], data)


def plain(gl):
    _ortho(gl)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glColor3f(1.0, 0.8, 0.2)
    gl.glRasterPos2i(5, 8)
    _row(gl, pattern_bytes())
    gl.glColor3f(0.2, 0.9, 1.0)
    gl.glRasterPos2f(7.6, 40.3)
    _row(gl, pattern_bytes(), move=(14.5, -1.25))


def unpack_state(gl):
    _ortho(gl)
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glRasterPos2i(4, 4)
    _row(gl, pattern_bytes(alignment=4), n=2)            # default alignment 4
    gl.glPixelStorei(gl.GL_UNPACK_LSB_FIRST, 1)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 2)
    gl.glColor3f(1.0, 0.3, 0.3)
    gl.glRasterPos2i(4, 30)
    _row(gl, pattern_bytes(alignment=2, lsb_first=True), n=2)
    gl.glPixelStorei(gl.GL_UNPACK_LSB_FIRST, 0)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glPixelStorei(gl.GL_UNPACK_ROW_LENGTH, 21)
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_PIXELS, 5)
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_ROWS, 2)
    gl.glColor3f(0.3, 1.0, 0.3)
    gl.glRasterPos2i(50, 50)
    _row(gl, pattern_bytes(row_length=21, skip_pixels=5, skip_rows=2), n=2, move=(16, -20))


def perspective_lit(gl):
    """A raster position through a perspective projection with lighting: its colour is lit."""
    gl.glClearColor(0.0, 0.0, 0.0, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-1, 1, -0.75, 0.75, 1, 10)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.2, 0.9, 0.4, 1.0))
    gl.glNormal3f(0.3, 0.4, 0.866)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glRasterPos3f(-0.5, -0.3, -2.0)
    _row(gl, pattern_bytes())
    gl.glDisable(gl.GL_LIGHTING)
    gl.glColor3f(1.0, 0.5, 0.0)
    gl.glRasterPos4f(0.2, 0.4, -3.0, 1.5)
    _row(gl, pattern_bytes(), n=3)


def clipped_and_outside_viewport(gl):
    """A clipped raster position draws nothing; a valid one draws outside the viewport."""
    _ortho(gl)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glRasterPos2i(-5, 20)                 # outside the view volume: invalid
    _row(gl, pattern_bytes())
    gl.glRasterPos2i(10, 20)
    gl.glViewport(0, 0, 40, 40)              # the position stays; bitmaps ignore the viewport
    _row(gl, pattern_bytes())
    gl.glRasterPos2i(10, 10)                 # now through the small viewport
    _row(gl, pattern_bytes(), n=3, move=(30, 30))


def window_pos_depth_blend_scissor(gl):
    _ortho(gl)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glColor3f(0.2, 0.3, 0.9)
    gl.glRectf(20, 0, 60, 72)                # at depth 0.5
    gl.glColor4f(1.0, 0.9, 0.1, 0.6)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glWindowPos2i(3, 5)                   # depth 0: in front of the rectangle
    _row(gl, pattern_bytes())
    gl.glWindowPos3f(3.0, 30.0, 0.9)         # behind it: hidden where it lies
    _row(gl, pattern_bytes())
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glScissor(10, 50, 50, 12)
    gl.glWindowPos2f(2.5, 48.0)
    _row(gl, pattern_bytes())


def display_list(gl):
    """glBitmap in a display list keeps the bits it was compiled with."""
    _ortho(gl)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    data = pattern_bytes()
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    gl.glBitmap(13, 10, 0.0, 0.0, 16.0, 2.0, data)
    gl.glEndList()
    gl.glPixelStorei(gl.GL_UNPACK_LSB_FIRST, 1)    # does not change the compiled bits
    gl.glColor3f(0.9, 0.4, 0.9)
    gl.glRasterPos2i(3, 10)
    for _ in range(5):
        gl.glCallList(lst)


PROGRAMS = {f.__name__: f for f in (plain, unpack_state, perspective_lit, clipped_and_outside_viewport,
                                    window_pos_depth_blend_scissor, display_list)}
