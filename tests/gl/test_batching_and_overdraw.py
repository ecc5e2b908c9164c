"""Immediate-mode draw queueing and the once-per-pixel (deferred) shading path, against Mesa.

glEnd queues its draw and consecutive draws are merged until the next state change
(softgl/gl/context.py); with the depth test on and nothing that reads the losing
fragments, each pixel is shaded once per band (softgl/core/triangles.py). These
programs are built to break either if it were wrong: state changes between queued
draws, reads with no glFinish, overdraw in arbitrary depth order.
"""
import math

import numpy as np
import pytest

from .programs import setup_2d, setup_3d, sphere


def _linear_fog(gl, start, end):
    gl.glEnable(gl.GL_FOG)
    gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINEAR)
    gl.glFogf(gl.GL_FOG_START, start)
    gl.glFogf(gl.GL_FOG_END, end)


def _strips_with_state_changes(gl):
    """Strips whose current colour, normal, shade model and lighting change between glEnd and the next glBegin."""
    setup_3d(gl)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1, 1, 2, 0))
    for i in range(8):
        if i == 2:
            gl.glEnable(gl.GL_LIGHTING)
            gl.glEnable(gl.GL_LIGHT0)
        if i == 5:
            gl.glDisable(gl.GL_LIGHTING)
            gl.glShadeModel(gl.GL_FLAT)
        gl.glColor3f(0.2 + 0.1 * i, 0.9 - 0.1 * i, 0.5)     # outside glBegin: the next strip's colour
        gl.glNormal3f(0, math.sin(i), math.cos(i))
        y = -1.2 + 0.3 * i
        gl.glBegin(gl.GL_TRIANGLE_STRIP)
        for k in range(9):
            if i % 3 == 1:
                gl.glColor3f(k / 8.0, 0.3, 1 - k / 8.0)      # per vertex inside glBegin on some strips
            gl.glVertex3f(-1.5 + 0.375 * k, y + 0.25 * (k % 2), 0.1 * i)
        gl.glEnd()


def test_queued_draws_keep_their_state(compare):
    compare(_strips_with_state_changes, 96, 72)


def test_queued_draws_with_polygon_mode_and_flat_provoking_vertices(compare):
    def draw(gl):
        setup_2d(gl)
        gl.glShadeModel(gl.GL_FLAT)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        for row in range(4):
            gl.glBegin(gl.GL_QUAD_STRIP if row % 2 else gl.GL_TRIANGLE_FAN)
            for k in range(6):
                gl.glColor3f(k / 5.0, row / 3.0, 1 - k / 5.0)
                gl.glVertex2f(8 + 14 * k, 6 + 16 * row + (k % 2) * 10)
            gl.glEnd()
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)
        gl.glBegin(gl.GL_TRIANGLES)
        for k, (x, y) in enumerate(((60, 40), (90, 45), (70, 70))):
            gl.glColor3f(1.0 * (k == 2), 0.5, 0.2)
            gl.glVertex2f(x, y)
        gl.glEnd()
    compare(draw)


def test_mixed_primitive_kinds_stay_in_order(compare):
    def draw(gl):
        setup_2d(gl)
        gl.glPointSize(3)
        for k in range(6):
            mode = (gl.GL_TRIANGLES, gl.GL_LINES, gl.GL_POINTS)[k % 3]
            gl.glColor3f(k / 5.0, 1 - k / 5.0, 0.5)
            gl.glBegin(mode)
            for v in ((10 + 12 * k, 10), (30 + 12 * k, 15), (20 + 12 * k, 60)):
                gl.glVertex2f(*v)
            gl.glEnd()
    compare(draw)


def test_reads_see_queued_draws_without_glfinish():
    from softgl import gl
    ctx = gl.create_context(16, 16)
    setup_2d(gl, 16, 16)
    gl.glColor3f(1, 0, 0)
    gl.glRectf(0, 0, 16, 16)          # glRect is a glBegin/glEnd: queued
    assert ctx.pending
    px = np.frombuffer(gl.glReadPixels(0, 0, 1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE), np.uint8)
    assert tuple(px) == (255, 0, 0, 255)
    gl.glColor3f(0, 1, 0)
    gl.glRectf(0, 0, 8, 8)
    assert tuple(gl.read_image()[-1, 0]) == (0, 255, 0, 255)   # read_image flushes too
    gl.glColor3f(0, 0, 1)
    gl.glRectf(0, 0, 4, 4)
    other = gl.create_context(4, 4)   # switching contexts draws the old one's queue into it
    assert not ctx.pending
    assert tuple(ctx.fb.color[0, 0]) == (0, 0, 255, 255)
    assert other.fb.color.sum() == 0


@pytest.mark.parametrize("func", ["GL_LESS", "GL_LEQUAL", "GL_GREATER", "GL_ALWAYS", "GL_NOTEQUAL"])
def test_overdraw_in_any_depth_order(compare, func):
    """Many overlapping triangles in a scrambled depth order: the deferred path must keep
    the last fragment to pass, whatever the function."""
    rng = np.random.default_rng(7)
    tris = rng.uniform(-1.2, 1.2, (60, 3, 2))
    depth = rng.uniform(-0.9, 0.9, 60)
    cols = rng.uniform(0, 1, (60, 3, 3))

    def draw(gl):
        gl.glClearColor(0, 0, 0, 1)
        gl.glClearDepth(0.0 if func == "GL_GREATER" else 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glDepthFunc(getattr(gl, func))
        gl.glBegin(gl.GL_TRIANGLES)
        for t in range(60):
            for k in range(3):
                gl.glColor3f(*cols[t, k])
                gl.glVertex3f(tris[t, k, 0], tris[t, k, 1], depth[t] + 0.2 * (k - 1) * tris[t, k, 0])
        gl.glEnd()
    compare(draw)


def test_deferred_path_with_texture_fog_two_sided_and_separate_specular(compare):
    def draw(gl):
        setup_3d(gl)
        img = np.zeros((16, 16, 4), np.uint8)
        img[..., 0] = np.arange(16)[None, :] * 16
        img[..., 1] = np.arange(16)[:, None] * 16
        img[..., 2], img[..., 3] = 128, 255
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 16, 16, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR)
        gl.glEnable(gl.GL_TEXTURE_GEN_S)
        gl.glEnable(gl.GL_TEXTURE_GEN_T)
        _linear_fog(gl, 3.0, 6.0)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (1, 1, 1, 1))
        gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 20)
        gl.glRotatef(30, 1, 1, 0)
        sphere(gl, stacks=10, slices=14)
        gl.glTranslatef(0.3, 0, 0.6)
        sphere(gl, radius=0.6, stacks=8, slices=10)
    compare(draw)


def test_deferred_and_forward_shading_give_the_same_pixels(monkeypatch):
    """The same program through the three paths of the band rasterizer (each fragment
    shaded, each pixel's last shaded once in scalars, and in spans) gives identical images."""
    from softgl import gl
    from softgl.core import triangles

    chosen = []
    real_mode, real_shadable = triangles.fragment_mode, triangles.span_shadable

    def run(path):
        monkeypatch.setattr(triangles, "fragment_mode", lambda i, f: triangles.SHADE_EACH if path == "each"
                            else chosen.append(real_mode(i, f)) or chosen[-1])
        monkeypatch.setattr(triangles, "SPAN_SHADING", path == "spans")
        monkeypatch.setattr(triangles, "span_shadable",
                            lambda *a: chosen.append(("spans", real_shadable(*a))) or chosen[-1][1])
        gl.create_context(80, 60)
        setup_3d(gl)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        _linear_fog(gl, 2.0, 8.0)
        for k in range(3):
            gl.glPushMatrix()
            gl.glTranslatef(0.4 * k - 0.4, 0.1 * k, -0.3 * k)
            sphere(gl, radius=0.9, stacks=10, slices=12)
            gl.glPopMatrix()
        gl.glFinish()
        return gl.read_image().copy(), gl.glReadPixels(0, 0, 80, 60, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT)

    each, once, in_spans = run("each"), run("once"), run("spans")
    assert chosen.count(triangles.SHADE_ONCE) == 6, chosen   # one draw per sphere, twice
    assert chosen.count(("spans", True)) == 3, chosen
    for a, b in ((each, once), (each, in_spans)):
        assert np.array_equal(a[0], b[0]) and np.array_equal(np.asarray(a[1]), np.asarray(b[1]))
    assert len(np.unique(each[0].reshape(-1, 4), axis=0)) > 50
