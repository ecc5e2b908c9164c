"""Aliased points' pixels as llvmpipe draws them (softgl.core.point_pixels): points at random
and at subpixel ties (1/256-pixel grid steps, half steps, a float32 hair off a pixel edge),
of sizes 1 to 4, drawn on softgl and on Mesa llvmpipe, pixel for pixel."""
import numpy as np
import pytest

from ..conftest import render_softgl

SIZE = 48


def _points(xy, size, colours=None, perspective=False):
    def draw(gl):
        gl.glClearColor(0.0, 0.0, 0.0, 0.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        if perspective:
            gl.glFrustum(-1, 1, -1, 1, 1, 10)
        else:
            gl.glOrtho(0, SIZE, 0, SIZE, -1, 1)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        if perspective:
            gl.glTranslatef(-0.4, -0.3, -3.1)
            gl.glRotatef(33, 0.3, 1, 0.2)
            gl.glScalef(1 / 30, 1 / 30, 1 / 30)
        gl.glPointSize(size)
        gl.glBegin(gl.GL_POINTS)
        for k, (x, y) in enumerate(xy):
            gl.glColor3f(*(colours[k] if colours is not None else (1.0, 1.0, 0.0)))
            gl.glVertex2d(float(x), float(y))
        gl.glEnd()
    return draw


def _ties(rng, n):
    """Positions a whole pixel, a half pixel, a 1/256 or 1/512 step or a float32 hair off a
    pixel edge, each way."""
    base = rng.integers(2, SIZE - 2, (n, 2)).astype(np.float64)
    steps = np.array([0.0, 0.5, 1 / 256, -1 / 256, 1 / 512, -1 / 512, 3 / 512, 1e-6, -1e-6, 0.5 + 1 / 512,
                      0.5 - 1 / 512])
    return base + rng.choice(steps, (n, 2))


def _differ(mesa, draw):
    ref, got = mesa.render(draw, SIZE, SIZE), render_softgl(draw, SIZE, SIZE)
    either = (ref[..., :3].max(axis=2) > 0) | (got[..., :3].max(axis=2) > 0)
    d = np.abs(ref[..., :3].astype(int) - got[..., :3].astype(int)).max(axis=2)
    return int(either.sum()), int((either & (d > 2)).sum())


@pytest.mark.parametrize("size", [1, 2, 3, 4])
@pytest.mark.parametrize("kind", ["random", "ties", "perspective"])
def test_points_match_llvmpipe(mesa, kind, size):
    rng = np.random.default_rng(10 * size + ("random", "ties", "perspective").index(kind))
    drawn = differ = 0
    for _ in range(4):
        xy = _ties(rng, 40) if kind == "ties" else rng.uniform(1, SIZE - 1, (40, 2))
        colours = rng.uniform(0.3, 1.0, (len(xy), 3))
        d, n = _differ(mesa, _points(xy, size, colours, kind == "perspective"))
        drawn, differ = drawn + d, differ + n
    assert drawn > 100
    assert differ == 0, f"{differ} of {drawn} drawn pixels differ from llvmpipe"


def test_point_a_float32_hair_left_of_a_pixel_edge(mesa):
    """A vertex at x = -1.19e-7 in a 16x16 viewport lands at window x 7.999999 in float32:
    llvmpipe snaps it to 8.0 and draws column 8 (issue 15)."""
    def draw(gl):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glViewport(0, 0, 16, 16)
        gl.glBegin(gl.GL_POINTS)
        gl.glVertex2f(-1.19e-7, 0.3)
        gl.glEnd()
    ref, got = mesa.render(draw, 16, 16), render_softgl(draw, 16, 16)
    lit_ref, lit_got = np.argwhere(ref[..., 0] > 0), np.argwhere(got[..., 0] > 0)
    assert lit_ref.tolist() == lit_got.tolist()
    assert lit_ref[:, 1].tolist() == [8]


@pytest.mark.parametrize("size, side", [(1.5, 1), (2.5, 2), (3.5, 3), (2.498, 2), (2.502, 3), (0.3, 1)])
def test_point_sizes_round_half_down_as_llvmpipe(mesa, size, side):
    """llvmpipe rounds a legacy point's size as (iround(256 size) + 127) & ~255: a half-integer
    size draws the smaller square (GL 2.1 leaves the rounding to the implementation)."""
    rng = np.random.default_rng(int(size * 1000))
    xy = rng.uniform(4, SIZE - 4, (12, 2))
    drawn, differ = _differ(mesa, _points(xy, size, rng.uniform(0.3, 1.0, (12, 3))))
    assert differ == 0, f"{differ} of {drawn} drawn pixels differ from llvmpipe"
    one = render_softgl(_points(xy[:1], size), SIZE, SIZE)
    assert (one[..., :3].max(axis=2) > 0).sum() == side * side
