"""The accumulation buffer against Mesa llvmpipe with a 16-bit accumulation buffer:
result bytes compared exactly (softgl keeps Mesa's SNORM16 buffer and its float32
arithmetic), the accumulation state value by value."""
import numpy as np
import pytest

from ..conftest import render_softgl, save_failure
from ..pixel_agreement import agreement
from . import accum_programs as ap


def render_mesa_with_accum(mesa, draw, width, height):
    """``mesa.render`` on an OSMesa context with 16 accumulation bits a channel."""
    GL, osmesa, ctypes = mesa.GL, mesa.osmesa, mesa.ctypes
    ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 8, 16, None)
    assert ctx, "OSMesaCreateContextExt with an accumulation buffer failed"
    buf = (ctypes.c_ubyte * (width * height * 4))()
    try:
        assert osmesa.OSMesaMakeCurrent(ctx, buf, GL.GL_UNSIGNED_BYTE, width, height)
        GL.glViewport(0, 0, width, height)
        draw(GL)
        GL.glFinish()
        px = GL.glReadPixels(0, 0, width, height, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
        return np.frombuffer(bytes(px), np.uint8).reshape(height, width, 4)[::-1].copy()
    finally:
        osmesa.OSMesaDestroyContext(ctx)


@pytest.mark.parametrize("name", list(ap.PROGRAMS))
def test_accum_matches_mesa(mesa, name):
    draw = ap.PROGRAMS[name]
    ref = render_mesa_with_accum(mesa, draw, ap.WIDTH, ap.HEIGHT)
    got = render_softgl(draw, ap.WIDTH, ap.HEIGHT)
    # the triangles' own rasterization may differ in a few edge pixels; everything the
    # accumulation buffer adds must not: RGBA bytes over the pixels either side draws
    a = agreement(ref, got, tol=0, channels=4)
    if a.drawn == 0 or a.share < 0.995 or a.max_difference > 2:
        where = save_failure(f"accum_{name}", ref, got)
        pytest.fail(f"{name}: {a.share:.4%} of the {a.drawn} pixels either side draws (on {a.background}) "
                    f"byte-exact, max difference {a.max_difference}; images in {where.parent}")


def test_accum_flat_values_exact(mesa):
    """No triangle edges at all: every result byte is the accumulation buffer's."""
    def draw(gl):
        for i, v in enumerate((0.13, 0.5, 0.77, 1.0, 0.31)):
            gl.glClearColor(v, 1.0 - v, v * 0.5, 0.25 + 0.1 * i)
            gl.glClear(gl.GL_COLOR_BUFFER_BIT)
            gl.glAccum(gl.GL_ACCUM if i else gl.GL_LOAD, 0.2 + 0.05 * i)
        gl.glAccum(gl.GL_MULT, 1.1)
        gl.glAccum(gl.GL_ADD, 0.013)
        gl.glAccum(gl.GL_RETURN, 0.97)
    ref = render_mesa_with_accum(mesa, draw, 8, 8)
    np.testing.assert_array_equal(render_softgl(draw, 8, 8), ref)


def test_accum_state_matches_mesa(mesa):
    got = {}

    def prog(gl):
        gl.glClearAccum(2.0, -0.5, 0.25, -3.0)
        got["x"] = ([int(gl.glGetIntegerv(p)) for p in (gl.GL_ACCUM_RED_BITS, gl.GL_ACCUM_GREEN_BITS,
                                                        gl.GL_ACCUM_BLUE_BITS, gl.GL_ACCUM_ALPHA_BITS)],
                    np.asarray(gl.glGetFloatv(gl.GL_ACCUM_CLEAR_VALUE), np.float64).tolist())
    render_mesa_with_accum(mesa, prog, 8, 8)
    ref = got.pop("x")
    render_softgl(prog, 8, 8)
    assert got["x"] == ref
