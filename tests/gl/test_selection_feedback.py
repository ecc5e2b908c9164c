"""Selection and feedback against Mesa, buffer value by value: picking named objects through a
pick matrix, and feedback of points, lines and polygons (clipped, lit, textured, in each polygon
mode) in every buffer type; glRenderMode's results, overflow and errors."""
import numpy as np
import pytest

from .programs import setup_3d, sphere


def pick_matrix(gl, x, y, dx, dy, viewport):
    """gluPickMatrix's transform, spelled out (the same on both sides)."""
    vx, vy, vw, vh = viewport
    gl.glTranslatef((vw - 2 * (x - vx)) / dx, (vh - 2 * (y - vy)) / dy, 0)
    gl.glScalef(vw / dx, vh / dy, 1.0)


# Depths in hit records are z * (2**32 - 1) with z in float32: a last-bit difference in z from
# the arithmetic before it (Mesa's float32 pipeline, softgl's float64) moves them by up to 2**9
DEPTH_SLACK = 4 * 512


def assert_same_hits(mesa_buf, softgl_buf, hits):
    """Hit records equal: counts and names exactly, depths within :data:`DEPTH_SLACK`."""
    i = 0
    for _ in range(hits):
        n = int(mesa_buf[i])
        assert softgl_buf[i] == n, (i, softgl_buf[:i + 3], mesa_buf[:i + 3])
        for k in (1, 2):
            assert abs(int(softgl_buf[i + k]) - int(mesa_buf[i + k])) <= DEPTH_SLACK, (i + k, softgl_buf, mesa_buf)
        assert (softgl_buf[i + 3:i + 3 + n] == mesa_buf[i + 3:i + 3 + n]).all()
        i += 3 + n
    assert (softgl_buf[i:] == mesa_buf[i:]).all()


def error_of(gl, fn, *args):
    """The GL error a call sets: PyOpenGL raises it on Mesa, softgl records it."""
    try:
        fn(*args)
    except Exception as e:  # PyOpenGL's GLError
        return int(e.err)
    return int(gl.glGetError())


def run_both(mesa, program, w=96, h=72):
    """``program(gl, render_mode)`` on Mesa and softgl, where ``render_mode(mode)`` is glRenderMode
    (on Mesa the C function: PyOpenGL's wrapper cannot find its buffers under OSMesa)."""
    from softgl import gl
    got = {}

    def on_mesa(GL):
        from OpenGL.raw.GL.VERSION.GL_1_0 import glRenderMode
        got["mesa"] = program(GL, glRenderMode)
    mesa.render(on_mesa, w, h)
    gl.create_context(w, h)
    gl.glViewport(0, 0, w, h)
    got["softgl"] = program(gl, gl.glRenderMode)
    assert gl.glGetError() == gl.GL_NO_ERROR
    return got["mesa"], got["softgl"]


def scene(gl, names=True):
    """Three named objects at different depths, and one nested name."""
    gl.glInitNames()
    gl.glPushName(0)
    for name, (x, z, r) in enumerate(((-0.8, -0.5, 0.6), (0.3, 0.8, 0.5), (0.9, -2.0, 0.9)), start=1):
        gl.glLoadName(name)
        gl.glPushMatrix()
        gl.glTranslatef(x, 0.1 * name, z)
        if name == 2:
            gl.glPushName(20)
        sphere(gl, r, 8, 10)
        if name == 2:
            gl.glPopName()
        gl.glPopMatrix()
    gl.glPopName()


@pytest.mark.parametrize("pick", [None, (30, 36), (56, 38), (72, 40), (5, 5)])
def test_selection_hit_records(mesa, pick):
    def program(gl, render_mode):
        buf = gl.glSelectBuffer(256)
        setup_3d(gl)
        viewport = (0, 0, 96, 72)
        render_mode(gl.GL_SELECT)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        if pick is not None:
            pick_matrix(gl, pick[0], pick[1], 6.0, 6.0, viewport)
        gl.glFrustum(-0.8, 0.8, -0.6, 0.6, 1.5, 20)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        scene(gl)
        depth = int(gl.glGetIntegerv(gl.GL_NAME_STACK_DEPTH))
        result = render_mode(gl.GL_RENDER)
        return result, np.array(buf, np.uint32), depth
    (m_hits, m_buf, m_depth), (s_records, s_buf, s_depth) = run_both(mesa, program)
    from softgl.gl.feedback import select_records
    assert m_hits == len(s_records)
    assert s_depth == m_depth == 0
    assert_same_hits(m_buf, s_buf, m_hits)
    expected = select_records(m_buf, m_hits)
    assert [r.names for r in s_records] == [r.names for r in expected]
    assert np.allclose([r[:2] for r in s_records], [r[:2] for r in expected], atol=1e-6)
    if pick is None:
        assert m_hits == 3      # every object drawn is a hit


def test_selection_depth_extremes_and_name_stack(mesa):
    """Hits at the near and far planes (depths 0 and 1 scale as Mesa's float32 arithmetic does),
    name stack overflow and underflow, glLoadName on an empty stack, a buffer too small."""

    def program(gl, render_mode):
        out = []
        buf = gl.glSelectBuffer(64)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glOrtho(-1, 1, -1, 1, -1, 1)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        render_mode(gl.GL_SELECT)
        out.append(error_of(gl, gl.glLoadName, 5))                       # empty stack
        gl.glPushName(7)
        for z in (-1.0, 1.0, 0.25, -0.999):
            gl.glLoadName(int(100 * z) & 0xFFFF)
            gl.glBegin(gl.GL_TRIANGLES)
            gl.glVertex3f(-0.5, -0.5, z); gl.glVertex3f(0.5, -0.5, z); gl.glVertex3f(0.0, 0.5, -z * 0.5)
            gl.glEnd()
        gl.glBegin(gl.GL_POINTS)                                       # points and lines are hits too
        gl.glVertex3f(0.0, 0.0, 0.3)
        gl.glEnd()
        gl.glPopName()
        out.append(error_of(gl, gl.glPopName))                          # underflow
        for k in range(64):
            gl.glPushName(k)
        out.append(error_of(gl, gl.glPushName, 99))                     # overflow
        gl.glInitNames()
        out.append(int(gl.glGetIntegerv(gl.GL_NAME_STACK_DEPTH)))
        out.append(int(gl.glGetIntegerv(gl.GL_RENDER_MODE)))
        r = render_mode(gl.GL_RENDER)
        out.append(r if isinstance(r, int) else len(r))
        out += [int(v) >> 12 for v in buf[:40]]      # depths to 2**-20: see DEPTH_SLACK
        # too small a buffer: glRenderMode gives -1
        gl.glSelectBuffer(4)
        render_mode(gl.GL_SELECT)
        gl.glPushName(1)
        gl.glPushName(2)
        gl.glBegin(gl.GL_POINTS)
        gl.glVertex3f(0.0, 0.0, 0.0)
        gl.glEnd()
        out.append(int(render_mode(gl.GL_RENDER)))
        out.append(error_of(gl, gl.glPushName, 3))                      # ignored when rendering
        out.append(int(gl.glGetIntegerv(gl.GL_MAX_NAME_STACK_DEPTH)))
        return out
    ref, mine = run_both(mesa, program)
    assert mine == ref


def feedback_program(buffer_type, polygon_mode=None, lit=False, textured=False, perspective=True, size=4000,
                     two_sided=False):
    def program(gl, render_mode):
        buf = gl.glFeedbackBuffer(size, getattr(gl, buffer_type))
        if perspective:
            setup_3d(gl)
        else:
            gl.glMatrixMode(gl.GL_PROJECTION)
            gl.glLoadIdentity()
            gl.glOrtho(-2, 2, -1.5, 1.5, -3, 3)
            gl.glMatrixMode(gl.GL_MODELVIEW)
            gl.glLoadIdentity()
        if lit:
            gl.glEnable(gl.GL_LIGHTING)
            gl.glEnable(gl.GL_LIGHT0)
            gl.glEnable(gl.GL_COLOR_MATERIAL)
            if two_sided:
                gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
                gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, (0.2, 0.3, 0.9, 1.0))
                gl.glColorMaterial(gl.GL_FRONT, gl.GL_DIFFUSE)
        if textured:
            tex = gl.glGenTextures(1)
            gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
            gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
            gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 2, 2, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, bytes(range(12)))
            gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
            gl.glEnable(gl.GL_TEXTURE_2D)
            gl.glMatrixMode(gl.GL_TEXTURE)
            gl.glScalef(2.0, 0.5, 1.0)
            gl.glMatrixMode(gl.GL_MODELVIEW)
        if polygon_mode:
            gl.glPolygonMode(gl.GL_FRONT, getattr(gl, polygon_mode[0]))
            gl.glPolygonMode(gl.GL_BACK, getattr(gl, polygon_mode[1]))
        render_mode(gl.GL_FEEDBACK)
        gl.glRotatef(20.0, 0.3, 1.0, 0.0)
        gl.glTexCoord2f(0.7, 0.2)
        # a triangle inside, one cut by the left side, one by the near plane, one outside
        for tri in (((-1, -1, 0), (1, -1, 0), (0, 1, 0.5)), ((-4, 0, 0), (0, 0.5, 0), (-1, 1, 0)),
                    ((0.2, -0.3, 3.5), (0.8, 0.2, -1.0), (-0.4, 0.4, -0.5)), ((5, 5, 0), (6, 5, 0), (5, 6, 0))):
            gl.glBegin(gl.GL_TRIANGLES)
            for k, v in enumerate(tri):
                gl.glColor4f(0.2 + 0.3 * k, 0.9 - 0.4 * k, 0.5, 1.0 - 0.25 * k)
                gl.glNormal3f(0.0, 0.3 * k, 1.0)
                gl.glTexCoord2f(0.1 * k, 1.0 - 0.3 * k)
                gl.glVertex3f(*v)
            gl.glEnd()
        gl.glPassThrough(42.0)
        gl.glBegin(gl.GL_QUADS)                       # clockwise: back-facing
        for v in ((-1.2, 0.8, 0.2), (-0.2, 0.8, 0.2), (-0.2, -0.2, 0.2), (-1.2, -0.2, 0.2)):
            gl.glVertex3f(*v)
        gl.glEnd()
        # (no per-vertex edge flags: Mesa 22's feedback path drops every edge of a polygon whose
        # vertices carry their own, where its rendering honours them)
        gl.glBegin(gl.GL_POLYGON)
        for a in np.linspace(0, 2 * np.pi, 6)[:-1]:
            gl.glVertex3f(0.6 + 0.5 * np.cos(a), 0.5 * np.sin(a), -0.3)
        gl.glEnd()
        gl.glBegin(gl.GL_LINE_STRIP)                  # its last segment leaves through the right side
        for v in ((-1, -1, 0), (0.5, -0.8, 0.3), (3.0, 0.4, 0.1)):
            gl.glVertex3f(*v)
        gl.glEnd()
        gl.glBegin(gl.GL_LINES)
        gl.glVertex3f(-0.5, 0.5, 0.0); gl.glVertex3f(0.5, 0.6, -0.4)
        gl.glEnd()
        gl.glBegin(gl.GL_POINTS)                      # the second is outside
        gl.glVertex3f(0.1, 0.2, 0.3); gl.glVertex3f(0.0, 9.0, 0.0); gl.glVertex3f(-0.3, -0.6, 0.9)
        gl.glEnd()
        result = render_mode(gl.GL_RENDER)
        return result, np.array(buf, np.float32)
    return program


def compare_feedback(mesa, program, buffer_type):
    from softgl import gl
    from softgl.gl.feedback import feedback_records
    (m_count, m_buf), (s_records, s_buf) = run_both(mesa, program)
    assert m_count > 0
    assert np.allclose(s_buf, m_buf, rtol=1e-5, atol=2e-4), _first_difference(m_buf, s_buf)
    expected = feedback_records(m_buf, m_count, getattr(gl, buffer_type))
    assert [r[0] for r in s_records] == [r[0] for r in expected]
    return expected


def _first_difference(a, b):
    i = int(np.flatnonzero(~np.isclose(a, b, rtol=1e-5, atol=2e-4))[0])
    return f"first difference at {i}: Mesa {a[max(i - 4, 0):i + 8]}, softgl {b[max(i - 4, 0):i + 8]}"


@pytest.mark.parametrize("buffer_type", ["GL_2D", "GL_3D", "GL_3D_COLOR", "GL_3D_COLOR_TEXTURE",
                                         "GL_4D_COLOR_TEXTURE"])
def test_feedback_buffer_types(mesa, buffer_type):
    records = compare_feedback(mesa, feedback_program(buffer_type), buffer_type)
    from softgl import gl
    tokens = [r[0] for r in records]
    assert tokens.count(gl.GL_POLYGON_TOKEN) >= 6 and gl.GL_PASS_THROUGH_TOKEN in tokens


@pytest.mark.parametrize("modes", [("GL_LINE", "GL_FILL"), ("GL_POINT", "GL_LINE"), ("GL_FILL", "GL_POINT")])
def test_feedback_polygon_modes_and_reset_tokens(mesa, modes):
    records = compare_feedback(mesa, feedback_program("GL_3D_COLOR", modes), "GL_3D_COLOR")
    from softgl import gl
    if "GL_LINE" in modes:
        assert gl.GL_LINE_RESET_TOKEN in [r[0] for r in records]


@pytest.mark.parametrize("two_sided", [False, True])
def test_feedback_lit_and_textured(mesa, two_sided):
    compare_feedback(mesa, feedback_program("GL_4D_COLOR_TEXTURE", lit=True, textured=True, two_sided=two_sided),
                     "GL_4D_COLOR_TEXTURE")


def test_feedback_ortho_overflow_and_errors(mesa):
    def program(gl, render_mode):
        out = [error_of(gl, render_mode, gl.GL_FEEDBACK)]              # no buffer yet: an error,
        out.append(int(gl.glGetIntegerv(gl.GL_RENDER_MODE)))            # and the mode changes
        r = render_mode(gl.GL_RENDER)
        out.append(r if isinstance(r, int) else len(r))
        out.append(error_of(gl, gl.glFeedbackBuffer, 10, gl.GL_RGB))    # not a feedback type
        gl.glFeedbackBuffer(10, gl.GL_3D)
        render_mode(gl.GL_FEEDBACK)
        out.append(error_of(gl, gl.glFeedbackBuffer, 10, gl.GL_3D))     # while in feedback mode
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glVertex3f(0, 0, 0); gl.glVertex3f(0.5, 0, 0); gl.glVertex3f(0, 0.5, 0)
        gl.glVertex3f(0, 0, 0); gl.glVertex3f(-0.5, 0, 0); gl.glVertex3f(0, -0.5, 0)
        gl.glEnd()
        out.append(int(render_mode(gl.GL_RENDER)))                      # overflowed: -1
        out.append(int(render_mode(gl.GL_RENDER)))                      # from GL_RENDER: 0
        out.append(error_of(gl, render_mode, 0x1234))
        return out
    ref, mine = run_both(mesa, program)
    assert mine == ref
    # and the drawing is untouched by selection and feedback
    m, s = run_both(mesa, feedback_program("GL_3D", perspective=False))
    assert np.allclose(s[1], m[1], rtol=1e-5, atol=2e-4)


def test_nothing_is_drawn_while_selecting(compare):
    def draw(gl):
        setup_3d(gl)
        gl.glColor3f(1, 0.5, 0)
        sphere(gl, 0.8, 8, 10)
        if hasattr(gl, "Context"):
            render_mode = gl.glRenderMode
        else:
            from OpenGL.raw.GL.VERSION.GL_1_0 import glRenderMode as render_mode
        gl.glSelectBuffer(64)
        render_mode(gl.GL_SELECT)
        gl.glClearColor(0, 0, 1, 1)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glTranslatef(0.8, 0, 0)
        sphere(gl, 0.8, 8, 10)
        render_mode(gl.GL_RENDER)
    compare(draw)


def test_red_book_feedback_program(mesa):
    """The OpenGL Programming Guide's feedback.c, as a PyOpenGL program writes it: a lit line
    strip and points with pass-through markers, one point clipped away, in GL_3D_COLOR."""
    def draw_geometry(gl, mode):
        gl.glBegin(gl.GL_LINE_STRIP)
        gl.glNormal3f(0.0, 0.0, 1.0)
        gl.glVertex3f(30.0, 30.0, 0.0)
        gl.glVertex3f(50.0, 60.0, 0.0)
        gl.glVertex3f(70.0, 40.0, 0.0)
        gl.glEnd()
        if mode == gl.GL_FEEDBACK:
            gl.glPassThrough(1.0)
        gl.glBegin(gl.GL_POINTS)
        gl.glVertex3f(-100.0, -100.0, -100.0)
        gl.glEnd()
        if mode == gl.GL_FEEDBACK:
            gl.glPassThrough(2.0)
        gl.glBegin(gl.GL_POINTS)
        gl.glNormal3f(0.0, 0.0, 1.0)
        gl.glVertex3f(50.0, 50.0, 0.0)
        gl.glEnd()

    def program(gl, render_mode):
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glOrtho(0.0, 100.0, 0.0, 100.0, 0.0, 1.0)
        gl.glClearColor(0.0, 0.0, 0.0, 0.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        draw_geometry(gl, gl.GL_RENDER)
        buf = gl.glFeedbackBuffer(1024, gl.GL_3D_COLOR)
        render_mode(gl.GL_FEEDBACK)
        draw_geometry(gl, gl.GL_FEEDBACK)
        result = render_mode(gl.GL_RENDER)
        return result, np.array(buf, np.float32)
    records = compare_feedback(mesa, program, "GL_3D_COLOR")
    from softgl import gl
    assert [r[0] for r in records] == [gl.GL_LINE_TOKEN, gl.GL_LINE_TOKEN, gl.GL_PASS_THROUGH_TOKEN,
                                       gl.GL_PASS_THROUGH_TOKEN, gl.GL_POINT_TOKEN]


def test_red_book_picksquare_program(mesa):
    """picksquare.c: a 3 x 3 board of squares named (row, column), picked through a 5 x 5 pick
    matrix at several clicks, the hit records compared with Mesa's."""
    def draw_squares(gl):
        for i in range(3):
            gl.glLoadName(i)
            for j in range(3):
                gl.glPushName(j)
                gl.glColor3f(i / 3.0, j / 3.0, 0.5)
                gl.glRectf(i, j, i + 1, j + 1)
                gl.glPopName()

    def program(gl, render_mode):
        out = []
        viewport = (0, 0, 96, 72)
        for x, y in ((10, 10), (48, 36), (32, 24), (95, 0), (64, 48)):
            buf = gl.glSelectBuffer(512)
            render_mode(gl.GL_SELECT)
            gl.glInitNames()
            gl.glPushName(0)
            gl.glMatrixMode(gl.GL_PROJECTION)
            gl.glPushMatrix()
            gl.glLoadIdentity()
            # a click in window coordinates counts y from the top, as GLUT's mouse callback does
            pick_matrix(gl, x, viewport[3] - y, 5.0, 5.0, viewport)
            gl.glOrtho(0.0, 3.0, 0.0, 3.0, -1.0, 1.0)
            gl.glMatrixMode(gl.GL_MODELVIEW)
            gl.glLoadIdentity()
            draw_squares(gl)
            gl.glMatrixMode(gl.GL_PROJECTION)
            gl.glPopMatrix()
            hits = render_mode(gl.GL_RENDER)
            out.append((hits if isinstance(hits, int) else len(hits), np.array(buf[:40], np.uint32)))
        return out
    ref, mine = run_both(mesa, program)
    for (m_hits, m_buf), (s_hits, s_buf) in zip(ref, mine):
        assert s_hits == m_hits
        assert_same_hits(m_buf, s_buf, m_hits)
    assert sum(h for h, _ in ref) >= 5


def raster_feedback_program(buffer_type):
    """glBitmap, glDrawPixels and glCopyPixels in feedback mode: a token each with the raster
    position as its vertex (before a bitmap's move; unclamped colour after glRasterPos,
    clamped after glWindowPos); none while the position is invalid; glDrawPixels gives one
    for an empty image, glCopyPixels none."""
    bits = bytes([0xFF] * 8)
    image = np.full((2, 2, 4), 200, np.uint8)

    def program(gl, render_mode):
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glOrtho(0, 8, 0, 8, -1, 1)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        buf = gl.glFeedbackBuffer(400, getattr(gl, buffer_type))
        render_mode(gl.GL_FEEDBACK)
        gl.glColor4f(0.25, 0.5, 0.75, 1.0)
        gl.glTexCoord4f(0.1, 0.2, 0.3, 0.9)
        gl.glRasterPos3f(1.5, 2.25, 0.5)
        gl.glBitmap(8, 1, 0, 0, 2.5, 1.0, bits)
        gl.glBitmap(8, 1, 0, 0, 1.0, 0.0, bits)
        gl.glPassThrough(7)
        gl.glDrawPixels(2, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, image)
        gl.glDrawPixels(0, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, image)
        gl.glCopyPixels(0, 0, 2, 2, gl.GL_COLOR)
        gl.glCopyPixels(0, 0, 0, 2, gl.GL_COLOR)
        gl.glPassThrough(8)
        gl.glColor4f(2.0, -1.0, 0.5, 0.5)
        gl.glRasterPos4f(3, 4, 0.25, 2.0)
        gl.glBitmap(0, 0, 0, 0, 1, 1, None)
        gl.glDrawPixels(1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, image)
        gl.glWindowPos2f(5, 6)
        gl.glCopyPixels(0, 0, 1, 1, gl.GL_DEPTH)
        gl.glPassThrough(9)
        gl.glRasterPos3f(100, 100, 0)                 # outside: the position is invalid
        gl.glBitmap(8, 1, 0, 0, 1, 1, bits)
        gl.glDrawPixels(1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, image)
        gl.glCopyPixels(0, 0, 1, 1, gl.GL_COLOR)
        gl.glPassThrough(10)
        gl.glBegin(gl.GL_POINTS)
        gl.glVertex2f(1, 1)
        gl.glEnd()
        return render_mode(gl.GL_RENDER), np.array(buf, np.float32)
    return program


@pytest.mark.parametrize("buffer_type", ["GL_2D", "GL_3D", "GL_3D_COLOR", "GL_3D_COLOR_TEXTURE",
                                         "GL_4D_COLOR_TEXTURE"])
def test_feedback_of_bitmaps_and_pixel_rectangles(mesa, buffer_type):
    from softgl import gl
    records = compare_feedback(mesa, raster_feedback_program(buffer_type), buffer_type)
    tokens = [r[0] for r in records]
    assert tokens.count(gl.GL_BITMAP_TOKEN) == 3 and tokens.count(gl.GL_DRAW_PIXEL_TOKEN) == 3
    assert tokens.count(gl.GL_COPY_PIXEL_TOKEN) == 2


def test_pixel_rectangles_draw_nothing_while_selecting_or_feeding_back():
    """GL 2.1 section 5.2-5.3: in GL_SELECT and GL_FEEDBACK mode no fragment is produced."""
    from softgl import gl
    gl.create_context(8, 8)
    gl.glWindowPos2i(0, 0)
    for mode in (gl.GL_SELECT, gl.GL_FEEDBACK):
        gl.glSelectBuffer(16) if mode == gl.GL_SELECT else gl.glFeedbackBuffer(64, gl.GL_2D)
        gl.glRenderMode(mode)
        gl.glDrawPixels(4, 4, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes([255] * 64))
        gl.glCopyPixels(0, 0, 4, 4, gl.GL_COLOR)
        gl.glRenderMode(gl.GL_RENDER)
        assert not gl.read_image().any()
    assert gl.glGetError() == gl.GL_NO_ERROR
