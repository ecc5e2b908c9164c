"""Aliased lines' first and last pixels as llvmpipe draws them (softgl.core.line_ends):
random line strips and loops, in orthographic and perspective views, flat- and
smooth-shaded, with the depth test on (so which of two segments sharing an end point
draws it shows), drawn on softgl and on Mesa llvmpipe, pixel for pixel."""
import numpy as np
import pytest

from ..conftest import render_softgl

SIZE = 64


def _strip(points, colours, mode, perspective, flat):
    def draw(gl):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        if perspective:
            gl.glMatrixMode(gl.GL_PROJECTION)
            gl.glFrustum(-1, 1, -1, 1, 1, 10)
            gl.glMatrixMode(gl.GL_MODELVIEW)
            gl.glTranslatef(-0.4, -0.3, -3.1)
            gl.glRotatef(33, 0.3, 1, 0.2)
            gl.glScalef(1 / 40, 1 / 40, 1 / 40)
        else:
            gl.glMatrixMode(gl.GL_PROJECTION)
            gl.glOrtho(0, SIZE, 0, SIZE, -1, 1)
            gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glShadeModel(gl.GL_FLAT if flat else gl.GL_SMOOTH)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glBegin(mode(gl))
        for p, c in zip(points, colours):
            gl.glColor3f(*(float(v) for v in c))
            gl.glVertex2f(*(float(v) for v in p))
        gl.glEnd()
    return draw


CASES = {
    "ortho_strips_flat": (lambda gl: gl.GL_LINE_STRIP, False, True),
    "perspective_strips_flat": (lambda gl: gl.GL_LINE_STRIP, True, True),
    "perspective_loops_smooth": (lambda gl: gl.GL_LINE_LOOP, True, False),
    "ortho_lines_smooth": (lambda gl: gl.GL_LINES, False, False),
}


@pytest.mark.parametrize("name", list(CASES))
def test_line_ends_match_llvmpipe(mesa, name):
    mode, perspective, flat = CASES[name]
    rng = np.random.default_rng(sorted(CASES).index(name))
    drawn = differ = 0
    for _ in range(25):
        points = rng.uniform(1, SIZE - 1, (4, 2))
        colours = rng.uniform(0.2, 1.0, (4, 3))
        draw = _strip(points, colours, mode, perspective, flat)
        ref, got = mesa.render(draw, SIZE, SIZE), render_softgl(draw, SIZE, SIZE)
        either = (ref[..., :3].max(axis=2) > 0) | (got[..., :3].max(axis=2) > 0)
        d = np.abs(ref[..., :3].astype(int) - got[..., :3].astype(int)).max(axis=2)
        drawn += int(either.sum())
        differ += int((either & (d > 2)).sum())
    assert drawn > 300
    assert differ == 0, f"{name}: {differ} of {drawn} drawn pixels differ from llvmpipe"


def _lines(segments, colours, width, transform=None, size=(SIZE, SIZE)):
    def draw(gl):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glOrtho(0, size[0], 0, size[1], -1, 1)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        if transform:
            transform(gl)
        gl.glLineWidth(width)
        gl.glBegin(gl.GL_LINES)
        for (a, b), c in zip(segments, colours):
            gl.glColor3f(*(float(v) for v in c))
            gl.glVertex2f(*(float(v) for v in a))
            gl.glVertex2f(*(float(v) for v in b))
        gl.glEnd()
    return draw


def _differing(mesa, draw, size=(SIZE, SIZE)):
    ref, got = mesa.render(draw, *size), render_softgl(draw, *size)
    either = (ref[..., :3].max(axis=2) > 0) | (got[..., :3].max(axis=2) > 0)
    d = np.abs(ref[..., :3].astype(int) - got[..., :3].astype(int)).max(axis=2)
    return int(either.sum()), int((either & (d > 2)).sum())


@pytest.mark.parametrize("width", [1, 2, 3, 4])
def test_line_runs_on_pixel_centre_ties_match_llvmpipe(mesa, width):
    """Lines from whole, half, quarter and eighth-pixel end points, whose long edges pass
    exactly through pixel centres: llvmpipe's fill rule takes the upper centre of an
    x-major line rising to the right and the lower one otherwise (softgl.core.lines)."""
    rng = np.random.default_rng(width)
    drawn = differ = 0
    for _ in range(20):
        ends = rng.integers(4, SIZE - 4, (6, 2, 2)) + rng.choice([0.0, 0.5, 0.25, 0.125], (6, 2, 2))
        d, n = _differing(mesa, _lines(ends, rng.uniform(0.3, 1.0, (6, 3)), width))
        drawn, differ = drawn + d, differ + n
    assert drawn > 1000
    assert differ == 0, f"{differ} of {drawn} drawn pixels differ from llvmpipe"


def test_a_line_a_rounding_error_from_45_degrees_keeps_llvmpipes_major_axis(mesa):
    """The first stroke of GLUT_STROKE_MONO_ROMAN's 'n' in tests/gl/text_programs.py's
    stroke_characters (two glyph advances and a 0.12 scale on a 240 x 120 window): |dx| >=
    |dy| in float32, so llvmpipe draws it x-major, two rows per column, though its snapped,
    moved ends lean the other way."""
    def transform(gl):
        gl.glTranslatef(8.0, 8.0, 0.0)
        gl.glScalef(0.12, 0.12, 1.0)
        gl.glTranslatef(104.76200103759766, 0.0, 0.0)
        gl.glTranslatef(104.76200103759766, 0.0, 0.0)
    size = (240, 120)
    draw = _lines([((26.1905, 47.619), (40.4762, 61.9048))], [(1, 1, 1)], 2, transform, size)
    drawn, differ = _differing(mesa, draw, size)
    assert drawn >= 4
    assert differ == 0
