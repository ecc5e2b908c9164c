"""glPushAttrib/glPopAttrib of the pixel path's groups (GL_PIXEL_MODE_BIT,
GL_COLOR_BUFFER_BIT's draw buffer, GL_ACCUM_BUFFER_BIT) against Mesa's glGet answers:
what is restored, what (the pixel maps) is not, and that drawing goes to the restored
draw buffer."""
import numpy as np

from ..conftest import render_softgl


def _state(gl):
    return [float(gl.glGetFloatv(gl.GL_RED_SCALE)), float(gl.glGetFloatv(gl.GL_DEPTH_BIAS)),
            float(gl.glGetFloatv(gl.GL_ZOOM_X)), float(gl.glGetFloatv(gl.GL_ZOOM_Y)),
            int(gl.glGetIntegerv(gl.GL_INDEX_SHIFT)), int(gl.glGetIntegerv(gl.GL_MAP_COLOR)),
            int(gl.glGetIntegerv(gl.GL_READ_BUFFER)), int(gl.glGetIntegerv(gl.GL_DRAW_BUFFER)),
            np.asarray(gl.glGetFloatv(gl.GL_ACCUM_CLEAR_VALUE), np.float64).round(6).tolist(),
            int(gl.glGetIntegerv(gl.GL_PIXEL_MAP_R_TO_R_SIZE))]


def _program(out):
    def draw(gl):
        gl.glPushAttrib(gl.GL_PIXEL_MODE_BIT | gl.GL_COLOR_BUFFER_BIT | gl.GL_ACCUM_BUFFER_BIT)
        gl.glPixelTransferf(gl.GL_RED_SCALE, 0.5)
        gl.glPixelTransferf(gl.GL_DEPTH_BIAS, 0.25)
        gl.glPixelTransferi(gl.GL_INDEX_SHIFT, 3)
        gl.glPixelTransferi(gl.GL_MAP_COLOR, 1)
        gl.glPixelZoom(2.0, -3.0)
        gl.glReadBuffer(gl.GL_BACK)
        gl.glDrawBuffer(gl.GL_NONE)
        gl.glClearAccum(0.5, 0.25, 0.0, 1.0)
        gl.glPixelMapfv(gl.GL_PIXEL_MAP_R_TO_R, 4, np.zeros(4, np.float32))
        out.append(_state(gl))
        gl.glPopAttrib()
        out.append(_state(gl))
        gl.glPixelMapfv(gl.GL_PIXEL_MAP_R_TO_R, 1, np.zeros(1, np.float32))
        gl.glClearColor(0.0, 1.0, 0.0, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)         # into the restored GL_FRONT
    return draw


def test_pixel_attrib_groups_match_mesa(mesa):
    ref, mine = [], []
    ref_image = mesa.render(_program(ref), 8, 8)
    image = render_softgl(_program(mine), 8, 8)
    assert mine == ref
    np.testing.assert_array_equal(image, ref_image)


def packed_types(gl):
    """glDrawPixels of the GL 1.2 packed types softgl.gl.pixels decodes."""
    from . import pixel_programs as pp
    pp._setup(gl)
    img = pp.image(20, 14)
    r, g, b, a = (img[..., k].astype(np.uint32) for k in range(4))
    rgb565 = ((r >> 3) << 11 | (g >> 2) << 5 | (b >> 3)).astype(np.uint16)
    rgba4 = ((r >> 4) << 12 | (g >> 4) << 8 | (b >> 4) << 4 | (a >> 4)).astype(np.uint16)
    abgr = (a << 24 | b << 16 | g << 8 | r).astype(np.uint32)
    for k, (fmt, gltype, data) in enumerate(((gl.GL_RGB, gl.GL_UNSIGNED_SHORT_5_6_5, rgb565),
                                             (gl.GL_RGBA, gl.GL_UNSIGNED_SHORT_4_4_4_4, rgba4),
                                             (gl.GL_RGBA, gl.GL_UNSIGNED_INT_8_8_8_8_REV, abgr),
                                             (gl.GL_BGRA, gl.GL_UNSIGNED_INT_8_8_8_8_REV, abgr))):
        gl.glRasterPos2i(2 + 23 * k, 10)
        gl.glDrawPixels(20, 14, fmt, gltype, data.tobytes())


def test_packed_types_draw_like_mesa(mesa):
    from ..conftest import assert_images_match
    ref = mesa.render(packed_types, 96, 72)
    assert_images_match("pixels_packed_types", ref, render_softgl(packed_types, 96, 72))


def test_accum_clear_value_as_integers_matches_mesa(mesa):
    """glGetIntegerv maps the clear value linearly onto the int range, as colours."""
    got = {}

    def prog(gl):
        gl.glClearAccum(0.5, -0.25, 1.0, -1.0)
        got.setdefault("v", [], ).append(np.asarray(gl.glGetIntegerv(gl.GL_ACCUM_CLEAR_VALUE), np.int64).tolist())
    mesa.render(prog, 4, 4)
    render_softgl(prog, 4, 4)
    assert got["v"][1] == got["v"][0]
