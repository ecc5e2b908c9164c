"""Line and polygon stipple, edge flags and the quad split of unfilled polygons, against Mesa."""
import numpy as np
import pytest

from .programs import setup_2d, coloured_shape
from ..conftest import render_softgl

STAR = [(48 + 30 * np.cos(a), 36 + 30 * np.sin(a)) for a in np.linspace(0, 2 * np.pi, 9)[:-1]]
ZIGZAG = [(8 + 10 * k, 16 + 36 * (k % 2)) for k in range(9)]
OCTAGON = [(48 + round(30 * np.cos(a)), 36 + round(30 * np.sin(a))) for a in np.linspace(0, 2 * np.pi, 9)[:-1]]
# 32 rows of 32 bits: a checkerboard of 4 x 4 cells with a diagonal stripe
STIPPLE = bytes(((0xF0 if (y // 4) % 2 else 0x0F) ^ (0x81 if y % 8 == k else 0)) & 0xFF
                for y in range(32) for k in range(4))


def compare_sparse(mesa, draw, w=96, h=72, tol=2, min_share=0.995, min_drawn=20):
    """Compare over the pixels either side draws, at least ``min_drawn`` of them."""
    from ..conftest import assert_images_match, render_softgl
    from ..pixel_agreement import agreement
    ref, got = mesa.render(draw, w, h), render_softgl(draw, w, h)
    drawn = agreement(ref, got, tol).drawn
    assert drawn >= min_drawn, f"only {drawn} pixels drawn"
    return assert_images_match("sparse", ref, got, tol, min_share)


@pytest.mark.parametrize("mode", ["GL_LINES", "GL_LINE_STRIP", "GL_LINE_LOOP"])
@pytest.mark.parametrize("factor, pattern", [(1, 0x0F0F), (3, 0xAAAA), (2, 0x3F07)])
def test_line_stipple(mesa, mode, factor, pattern):
    """Whole-pixel vertices, as programs place them: the drawn pixels agree. (The viewport's
    scale is no power of two, so Mesa's float32 window coordinates land a hair off some
    vertices, and the pattern along a strip follows the lengths it measures.)"""
    def draw(gl):
        setup_2d(gl)
        gl.glEnable(gl.GL_LINE_STIPPLE)
        gl.glLineStipple(factor, pattern)
        coloured_shape(gl, getattr(gl, mode), OCTAGON + ZIGZAG)
    compare_sparse(mesa, draw)


@pytest.mark.parametrize("mode", ["GL_LINE_STRIP", "GL_LINE_LOOP"])
@pytest.mark.parametrize("factor, pattern", [(1, 0x0F0F), (2, 0x3F07)])
def test_line_stipple_strips(mesa, mode, factor, pattern):
    """The pattern runs on along a strip or loop and restarts at each glBegin."""
    octagon = [(32 + round(24 * np.cos(a)), 32 + round(24 * np.sin(a))) for a in np.linspace(0, 2 * np.pi, 9)[:-1]]
    zigzag = [(6 + 7 * k, 10 + 40 * (k % 2)) for k in range(8)]

    def draw(gl):
        setup_2d(gl, 64, 64)
        gl.glEnable(gl.GL_LINE_STIPPLE)
        gl.glLineStipple(factor, pattern)
        coloured_shape(gl, getattr(gl, mode), octagon)
        coloured_shape(gl, getattr(gl, mode), zigzag)
    compare_sparse(mesa, draw, 64, 64)


@pytest.mark.parametrize("mode", ["GL_LINES", "GL_LINE_STRIP"])
def test_line_stipple_fractional_ends(compare, mode):
    """Vertices anywhere: llvmpipe's diamond-exit tests at each piece's ends differ from the
    rasterizer's here at some pieces, so the whole image is held to 99.5%."""
    def draw(gl):
        setup_2d(gl)
        gl.glEnable(gl.GL_LINE_STIPPLE)
        gl.glLineStipple(2, 0x3F07)
        coloured_shape(gl, getattr(gl, mode), STAR + ZIGZAG)
    compare(draw)


def test_line_stipple_restarts_per_primitive_and_wide(compare):
    def draw(gl):
        setup_2d(gl)
        gl.glEnable(gl.GL_LINE_STIPPLE)
        gl.glLineStipple(2, 0x1F3F)
        gl.glLineWidth(3.0)
        for k in range(4):
            coloured_shape(gl, gl.GL_LINE_STRIP, [(5 + 20 * k, 5), (15 + 20 * k, 60), (25 + 20 * k, 20)])
    compare(draw)


@pytest.mark.parametrize("mode", ["GL_QUADS", "GL_POLYGON", "GL_TRIANGLE_FAN", "GL_TRIANGLES", "GL_QUAD_STRIP"])
def test_line_stipple_on_polygon_edges(mesa, mode):
    """Polygons drawn as lines are stippled as one path around each polygon (each triangle of
    the triangle modes), from where Mesa's draw module starts it. The zigzag's first vertices
    sit a hair off whole pixels in float32 (x = 8.00000095, 28.0000019), where the length
    Mesa counts is its float32 difference (20.00000095 rounds to 20: 20 pixels, not 21)."""
    def draw(gl):
        setup_2d(gl)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        gl.glEnable(gl.GL_LINE_STIPPLE)
        gl.glLineStipple(1, 0x33FF)
        verts = {"GL_POLYGON": OCTAGON, "GL_TRIANGLE_FAN": [(48, 36)] + OCTAGON + [OCTAGON[0]],
                 "GL_QUADS": [(10, 10), (40, 8), (44, 40), (12, 36), (50, 30), (90, 34), (86, 66), (52, 60)]}
        coloured_shape(gl, getattr(gl, mode), verts.get(mode, ZIGZAG))
    compare_sparse(mesa, draw)


@pytest.mark.parametrize("mode", ["GL_TRIANGLES", "GL_QUADS", "GL_POLYGON"])
def test_polygon_stipple(compare, mode):
    def draw(gl):
        setup_2d(gl, clear=(0.1, 0.2, 0.3))
        gl.glEnable(gl.GL_POLYGON_STIPPLE)
        gl.glPolygonStipple(STIPPLE)
        verts = {"GL_POLYGON": STAR, "GL_QUADS": [(10, 10), (40, 8), (44, 40), (12, 36), (50, 30), (90, 34),
                                                   (86, 66), (52, 60)], "GL_TRIANGLES": ZIGZAG}
        coloured_shape(gl, getattr(gl, mode), verts[mode])
    compare(draw)


def test_polygon_stipple_with_depth_and_lines_unstippled(compare):
    def draw(gl):
        setup_2d(gl, clear=(0.1, 0.2, 0.3))
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glPolygonStipple(STIPPLE)
        gl.glEnable(gl.GL_POLYGON_STIPPLE)
        gl.glColor3f(1, 0, 0)
        gl.glRectf(10, 10, 70, 60)           # stippled at z = 0: the holes keep depth 1
        gl.glDisable(gl.GL_POLYGON_STIPPLE)
        gl.glColor3f(0, 1, 0)
        gl.glBegin(gl.GL_QUADS)
        for x, y in ((30, 20), (90, 20), (90, 70), (30, 70)):
            gl.glVertex3f(x, y, 0.5)         # behind: shows through the holes only
        gl.glEnd()
        gl.glEnable(gl.GL_POLYGON_STIPPLE)
        gl.glColor3f(1, 1, 0)
        gl.glBegin(gl.GL_LINES)              # lines are never polygon-stippled
        gl.glVertex2f(2, 5); gl.glVertex2f(94, 68)
        gl.glEnd()
    compare(draw)


def test_get_polygon_stipple(mesa):
    import ctypes
    from softgl import gl
    got = {}

    def on_mesa(g):
        from OpenGL.raw.GL.VERSION.GL_1_0 import glGetPolygonStipple   # PyOpenGL's wrapper fails here
        g.glPixelStorei(g.GL_UNPACK_LSB_FIRST, 1)
        g.glPolygonStipple(STIPPLE)
        g.glPixelStorei(g.GL_UNPACK_LSB_FIRST, 0)
        buf = (ctypes.c_ubyte * 128)()
        glGetPolygonStipple(buf)
        got["mesa"] = bytes(buf)
    mesa.render(on_mesa, 4, 4)
    gl.create_context(4, 4)
    gl.glPixelStorei(gl.GL_UNPACK_LSB_FIRST, 1)
    gl.glPolygonStipple(STIPPLE)
    gl.glPixelStorei(gl.GL_UNPACK_LSB_FIRST, 0)
    mine = gl.glGetPolygonStipple()
    assert gl.glGetError() == gl.GL_NO_ERROR
    assert mine.dtype == np.uint8 and mine.shape == (128,)
    assert mine.tobytes() == got["mesa"] != STIPPLE


def _quads_both_faces(gl):
    # a front-facing (counter-clockwise) quad on the left, a back-facing one on the right
    gl.glBegin(gl.GL_QUADS)
    for c, v in (((1, 0, 0), (4, 6)), ((0, 1, 0), (40, 10)), ((0, 0, 1), (44, 66)), ((1, 1, 1), (8, 50))):
        gl.glColor3f(*c); gl.glVertex2f(*v)
    for c, v in (((1, 0, 0), (50, 6)), ((0, 1, 0), (54, 62)), ((0, 0, 1), (92, 68)), ((1, 1, 1), (86, 8))):
        gl.glColor3f(*c); gl.glVertex2f(*v)
    gl.glEnd()


@pytest.mark.parametrize("front, back", [("GL_LINE", "GL_FILL"), ("GL_FILL", "GL_LINE"), ("GL_POINT", "GL_FILL"),
                                         ("GL_FILL", "GL_POINT"), ("GL_FILL", "GL_FILL")])
def test_quads_split_as_mesa_in_each_polygon_mode(compare, front, back):
    """Issue 15 item 8: Mesa splits a quad along v1-v3 when either face is unfilled, along
    v0-v2 when both are filled; the smooth colours show which diagonal was taken."""
    def draw(gl):
        setup_2d(gl)
        gl.glPolygonMode(gl.GL_FRONT, getattr(gl, front))
        gl.glPolygonMode(gl.GL_BACK, getattr(gl, back))
        _quads_both_faces(gl)
    compare(draw)


def _overlapping_quads(gl):
    # front (lines), back (filled) over its lines, front again (lines) over the fill
    gl.glBegin(gl.GL_QUADS)
    for colour, corners in (((1, 0, 0), ((4, 4), (40, 4), (40, 40), (4, 40))),
                            ((0, 0, 1), ((20, 20), (20, 60), (60, 60), (60, 20))),
                            ((0, 1, 0), ((30, 2), (90, 2), (90, 36), (30, 36)))):
        gl.glColor3f(*colour)
        for x, y in corners:
            gl.glVertex2f(x + 0.3, y + 0.3)
    gl.glEnd()


@pytest.mark.parametrize("front, back", [("GL_LINE", "GL_FILL"), ("GL_POINT", "GL_FILL"), ("GL_LINE", "GL_POINT")])
def test_faces_of_different_modes_draw_in_primitive_order(mesa, front, back):
    """Mesa's unfilled stage sends each triangle on as its face's mode says, in order: a
    filled back face drawn after a front face's lines covers them (no depth test); softgl
    drew all filled faces first. Compared pixel for pixel."""
    def draw(gl):
        setup_2d(gl)
        gl.glPointSize(3.0)
        gl.glPolygonMode(gl.GL_FRONT, getattr(gl, front))
        gl.glPolygonMode(gl.GL_BACK, getattr(gl, back))
        _overlapping_quads(gl)
    ref, got = mesa.render(draw, 96, 72), render_softgl(draw, 96, 72)
    assert (ref[..., 2] > 0).sum() >= 36      # the blue quad: four 3 x 3 points, or its fill
    np.testing.assert_array_equal(got[..., :3], ref[..., :3])


def _flagged_polygons(gl, use_array=False, offset=0.0):
    quad = [(6 + offset, 6 + offset), (40 + offset, 4 + offset), (44 + offset, 40 + offset), (8 + offset, 36 + offset)]
    tri = [(50 + offset, 10 + offset), (90 + offset, 14 + offset), (70 + offset, 60 + offset)]
    poly = [(20 + offset, 44 + offset), (40 + offset, 46 + offset), (46 + offset, 66 + offset),
            (30 + offset, 70 + offset), (14 + offset, 62 + offset)]
    flags_quad, flags_tri, flags_poly = (1, 0, 1, 0), (0, 1, 1), (1, 1, 0, 1, 0)
    if use_array:
        pos = np.array(tri, np.float32)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_EDGE_FLAG_ARRAY)
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, pos)
        # bytes: PyOpenGL hands Mesa a NumPy uint8 array's flags wrongly (one to every other byte)
        gl.glEdgeFlagPointer(0, bytes(flags_tri))
        gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)
        gl.glDisableClientState(gl.GL_EDGE_FLAG_ARRAY)
        gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    for mode, verts, flags in ((gl.GL_QUADS, quad, flags_quad), (gl.GL_TRIANGLES, tri, flags_tri),
                               (gl.GL_POLYGON, poly, flags_poly)):
        if use_array and mode == gl.GL_TRIANGLES:
            continue
        gl.glBegin(mode)
        for v, f in zip(verts, flags):
            gl.glEdgeFlag(f)
            gl.glVertex2f(*v)
        gl.glEnd()
    gl.glEdgeFlag(gl.GL_TRUE)


@pytest.mark.parametrize("mode", ["GL_LINE", "GL_POINT"])
@pytest.mark.parametrize("use_array", [False, True])
def test_edge_flags_in_polygon_mode(mesa, mode, use_array):
    def draw(gl):
        setup_2d(gl)
        gl.glColor3f(1.0, 0.8, 0.3)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, getattr(gl, mode))
        # points off the pixel corners, where a one-pixel point's pixel would be a tie
        _flagged_polygons(gl, use_array, 0.3 if mode == "GL_POINT" else 0.0)
    # points: one pixel per flagged vertex (7 in all); lines: the flagged edges
    compare_sparse(mesa, draw, min_drawn=7 if mode == "GL_POINT" else 100)


def test_edge_flag_state(mesa):
    from softgl import gl
    got = {}

    def prog(g):
        out = [bool(g.glGetBooleanv(g.GL_EDGE_FLAG))]
        g.glEdgeFlag(g.GL_FALSE)
        out.append(bool(g.glGetBooleanv(g.GL_EDGE_FLAG)))
        g.glEdgeFlagv([1])
        out.append(bool(g.glGetBooleanv(g.GL_EDGE_FLAG)))
        g.glLineStipple(0, 0x12345)          # factor clamps to 1, the pattern keeps 16 bits
        out += [int(g.glGetIntegerv(g.GL_LINE_STIPPLE_REPEAT)), int(g.glGetIntegerv(g.GL_LINE_STIPPLE_PATTERN))]
        g.glLineStipple(300, 0xFFFF)
        out.append(int(g.glGetIntegerv(g.GL_LINE_STIPPLE_REPEAT)))
        out.append(int(g.glGetError()))
        got[g] = out
    mesa.render(prog, 4, 4)
    gl.create_context(4, 4)
    prog(gl)
    ref, mine = got.values()
    assert mine == ref


def _draw_one_line(gl, x1, y1, x2, y2):
    gl.glBegin(gl.GL_LINES)
    gl.glVertex2f(x1, y1)
    gl.glVertex2f(x2, y2)
    gl.glEnd()


def test_red_book_lines_program(mesa):
    """The Programming Guide's lines.c: stippled lines of widths 1 and 5, a stippled strip, and
    lines whose stipple restarts each segment. In a 400 x 128 window: the book's is 150 high,
    where llvmpipe's float32 window y puts its lines (on whole y) a hair past the pixel edge
    and even unstippled they land a row lower than softgl draws them, a line tie outside this
    test's subject."""
    def draw(gl):
        gl.glClearColor(0.0, 0.0, 0.0, 0.0)
        gl.glShadeModel(gl.GL_FLAT)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glOrtho(0.0, 400.0, 0.0, 128.0, -1.0, 1.0)     # gluOrtho2D
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glColor3f(1.0, 1.0, 1.0)
        gl.glEnable(gl.GL_LINE_STIPPLE)
        gl.glLineStipple(1, 0x0101)                       # dotted
        _draw_one_line(gl, 50.0, 125.0, 150.0, 125.0)
        gl.glLineStipple(1, 0x00FF)                       # dashed
        _draw_one_line(gl, 150.0, 125.0, 250.0, 125.0)
        gl.glLineStipple(1, 0x1C47)                       # dash / dot / dash
        _draw_one_line(gl, 250.0, 125.0, 350.0, 125.0)
        gl.glLineWidth(5.0)
        gl.glLineStipple(1, 0x0101)
        _draw_one_line(gl, 50.0, 100.0, 150.0, 100.0)
        gl.glLineStipple(1, 0x00FF)
        _draw_one_line(gl, 150.0, 100.0, 250.0, 100.0)
        gl.glLineStipple(1, 0x1C47)
        _draw_one_line(gl, 250.0, 100.0, 350.0, 100.0)
        gl.glLineWidth(1.0)
        gl.glLineStipple(1, 0x1C47)                       # one strip
        gl.glBegin(gl.GL_LINE_STRIP)
        for i in range(7):
            gl.glVertex2f(50.0 + i * 50.0, 75.0)
        gl.glEnd()
        for i in range(6):                                # six lines, the stipple restarting
            _draw_one_line(gl, 50.0 + i * 50.0, 50.0, 50.0 + (i + 1) * 50.0, 50.0)
        gl.glLineStipple(5, 0x1C47)                       # factor 5
        _draw_one_line(gl, 50.0, 25.0, 350.0, 25.0)
    compare_sparse(mesa, draw, 400, 128)


def test_red_book_polys_program(compare):
    """polys.c: glRectf squares, one plain and two with the fly and halftone stipples."""
    fly = bytes([0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x03, 0x80, 0x01, 0xC0, 0x06, 0xC0, 0x03, 0x60,
                 0x04, 0x60, 0x06, 0x20, 0x04, 0x30, 0x0C, 0x20, 0x04, 0x18, 0x18, 0x20, 0x04, 0x0C, 0x30, 0x20,
                 0x04, 0x06, 0x60, 0x20, 0x44, 0x03, 0xC0, 0x22, 0x44, 0x01, 0x80, 0x22, 0x44, 0x01, 0x80, 0x22,
                 0x44, 0x01, 0x80, 0x22, 0x44, 0x01, 0x80, 0x22, 0x44, 0x01, 0x80, 0x22, 0x44, 0x01, 0x80, 0x22,
                 0x66, 0x01, 0x80, 0x66, 0x33, 0x01, 0x80, 0xCC, 0x19, 0x81, 0x81, 0x98, 0x0C, 0xC1, 0x83, 0x30,
                 0x07, 0xE1, 0x87, 0xE0, 0x03, 0x3F, 0xFC, 0xC0, 0x03, 0x31, 0x8C, 0xC0, 0x03, 0x33, 0xCC, 0xC0,
                 0x06, 0x64, 0x26, 0x60, 0x0C, 0xCC, 0x33, 0x30, 0x18, 0xCC, 0x33, 0x18, 0x10, 0xC4, 0x23, 0x08,
                 0x10, 0x63, 0xC6, 0x08, 0x10, 0x30, 0x0C, 0x08, 0x10, 0x18, 0x18, 0x08, 0x10, 0x00, 0x00, 0x08])
    halftone = bytes([0xAA, 0xAA, 0xAA, 0xAA, 0x55, 0x55, 0x55, 0x55] * 16)

    def draw(gl):
        gl.glClearColor(0.0, 0.0, 0.0, 0.0)
        gl.glShadeModel(gl.GL_FLAT)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glOrtho(0.0, 350.0, 0.0, 150.0, -1.0, 1.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glColor3f(1.0, 1.0, 1.0)
        gl.glRectf(25.0, 25.0, 125.0, 125.0)
        gl.glEnable(gl.GL_POLYGON_STIPPLE)
        gl.glPolygonStipple(fly)
        gl.glRectf(125.0, 25.0, 225.0, 125.0)
        gl.glPolygonStipple(halftone)
        gl.glRectf(225.0, 25.0, 325.0, 125.0)
        gl.glDisable(gl.GL_POLYGON_STIPPLE)
    compare(draw, 350, 150)
