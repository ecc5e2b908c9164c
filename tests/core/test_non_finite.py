"""The rasterizer never hangs or crashes on NaN, infinite or huge coordinates, whichever
path brings them (issue 14): the GL facade, softgl.core.pipeline.draw and the rasterizer's
functions called directly, and the scene API. Each path runs in a subprocess under a
timeout, so a hang fails the test instead of blocking the suite."""
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

CASES = Path(__file__).with_name("non_finite_cases.py")
TIMEOUT_S = 600      # generous: the first run on a machine may still compile kernels


@pytest.fixture(scope="module")
def kernels_compiled():
    """Draw once here, so the subprocesses load the kernels from the cache."""
    from softgl import gl
    gl.create_context(8, 8)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 1, 1, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(4))
    for mode in (gl.GL_TRIANGLES, gl.GL_LINES, gl.GL_POINTS):
        gl.glBegin(mode)
        for p in ((0, 0), (0.5, 0), (0, 0.5)):
            gl.glVertex2f(*p)
        gl.glEnd()
    gl.read_image()


@pytest.mark.parametrize("path", ["gl", "core", "scene"])
def test_non_finite_coordinates_draw_and_return(path, kernels_compiled):
    try:
        p = subprocess.run([sys.executable, str(CASES), path], capture_output=True, text=True, timeout=TIMEOUT_S)
    except subprocess.TimeoutExpired as e:
        done = (e.stdout or b"").decode() if isinstance(e.stdout, bytes) else (e.stdout or "")
        pytest.fail(f"{path}: no answer after {TIMEOUT_S} s; the cases done before it hung:\n{done}")
    assert p.returncode == 0, f"{path}: exit {p.returncode}\n{p.stdout[-2000:]}\n{p.stderr[-3000:]}"
    assert "Traceback" not in p.stderr, p.stderr[-3000:]
    assert p.stdout.strip().endswith("all done"), p.stdout[-2000:]
    assert sum(line.startswith("ok ") for line in p.stdout.splitlines()) >= 5     # each case, for 5 values


def test_sizes_are_clamped_as_drawn():
    """GL 2.1 sections 3.4 and 3.5: a point size or line width is clamped to the implementation's
    range when drawn; the range is Mesa's [1, 255] (a NaN draws as 1)."""
    from softgl.core.state import raster_size
    assert [raster_size(s) for s in (0.25, 1.0, 7.5, 255.0, 1e300, float("inf"), float("nan"))] == \
        [1.0, 1.0, 7.5, 255.0, 255.0, 255.0, 1.0]


def test_a_primitive_with_an_unusable_window_coordinate_is_dropped_and_the_rest_drawn():
    from softgl.core import framebuffer, pipeline, state, triangles, varyings
    fb = framebuffer.Framebuffer(8, 8)
    ist, fst = state.RasterState(clip_rect=(0, 0, 8, 8)).pack()
    win = np.array([[0, 0, 0.5, 1], [8, 0, 0.5, 1], [0, 8, 0.5, 1], [np.nan, 4, 0.5, 1], [1e18, 4, 0.5, 1]])
    var = np.zeros((5, varyings.varying_width(False, 0)[0]))
    var[:, varyings.V_FRONT:varyings.V_FRONT + 4] = (1.0, 1.0, 1.0, 1.0)
    tris = np.array([[0, 3, 2], [0, 1, 2], [4, 1, 2]], np.int32)
    triangles.rasterize_triangles(fb, win, var, tris, np.zeros(3, np.int32), ist, fst, pipeline.pack_units([])[:4])
    lit = fb.color[..., 0] == 255
    # the lower-left half-square of triangle 1, 36 of 64 pixel centres (x + y < 8), and nothing else
    y, x = np.mgrid[0:8, 0:8]
    assert (lit == (x + y + 1 < 8)).all()


@pytest.mark.parametrize("args", [(float("nan"), 0, 4, 4), (0, 0, float("inf"), 4), (0, float("-inf"), 4, 4)])
def test_non_finite_viewport_and_scissor_are_bad_values(args):
    """PyOpenGL refuses a NaN for these GLint arguments; softgl never raises, so it is GL_INVALID_VALUE."""
    from softgl import gl
    gl.create_context(4, 4)
    gl.glViewport(*args)
    assert gl.glGetError() == gl.GL_INVALID_VALUE
    gl.glScissor(*args)
    assert gl.glGetError() == gl.GL_INVALID_VALUE
    assert list(gl.glGetIntegerv(gl.GL_VIEWPORT)) == [0, 0, 4, 4]


def test_the_viewport_origin_is_clamped_as_mesa_does(mesa):
    from softgl import gl
    theirs = []
    mesa.render(lambda GL: (GL.glViewport(10 ** 9, -10 ** 9, 10 ** 9, 10),
                            theirs.extend(int(v) for v in GL.glGetIntegerv(GL.GL_VIEWPORT))), 4, 4)
    gl.create_context(4, 4)
    gl.glViewport(10 ** 9, -10 ** 9, 10 ** 9, 10)
    assert [int(v) for v in gl.glGetIntegerv(gl.GL_VIEWPORT)] == theirs
