"""glRasterPos, glWindowPos and glBitmap against Mesa llvmpipe: the same programs drawn on
both, compared over the pixels either side draws (bitmaps are sparse), the raster state
compared value by value, and the error codes."""
import numpy as np
import pytest

from ..conftest import assert_images_match, render_softgl
from ..pixel_agreement import agreement
from . import bitmap_programs as bp


def assert_sparse_match(name, expected, actual, tol=2, min_share=0.995):
    """:func:`assert_images_match` (over the pixels either image draws, on the reference's
    corner colour) of a drawing that covers more than 50 pixels."""
    drawn = agreement(expected, actual, tol).drawn
    assert drawn > 50, f"{name}: almost nothing drawn ({drawn} pixels)"
    return assert_images_match(name, expected, actual, tol, min_share)


@pytest.mark.parametrize("name", list(bp.PROGRAMS))
def test_bitmap_matches_mesa(mesa, name):
    draw = bp.PROGRAMS[name]
    ref = mesa.render(draw, bp.WIDTH, bp.HEIGHT)
    assert_sparse_match(f"bitmap_{name}", ref, render_softgl(draw, bp.WIDTH, bp.HEIGHT))


def _raster_state(gl):
    return {
        "position": np.asarray(gl.glGetFloatv(gl.GL_CURRENT_RASTER_POSITION), np.float64),
        "valid": bool(gl.glGetBooleanv(gl.GL_CURRENT_RASTER_POSITION_VALID)),
        "color": np.asarray(gl.glGetFloatv(gl.GL_CURRENT_RASTER_COLOR), np.float64),
        "texcoords": np.asarray(gl.glGetFloatv(gl.GL_CURRENT_RASTER_TEXTURE_COORDS), np.float64),
    }


STATE_STEPS = {
    "initial": lambda gl: None,
    "ortho": lambda gl: (gl.glMatrixMode(gl.GL_PROJECTION), gl.glOrtho(0, 96, 0, 72, -1, 1),
                         gl.glMatrixMode(gl.GL_MODELVIEW), gl.glColor3f(0.25, 0.5, 0.75),
                         gl.glTexCoord4f(0.5, 0.25, 1.0, 2.0), gl.glRasterPos3f(10.5, 20.25, 0.5)),
    "bitmap_moves": lambda gl: (gl.glMatrixMode(gl.GL_PROJECTION), gl.glOrtho(0, 96, 0, 72, -1, 1),
                                gl.glRasterPos2i(10, 20), gl.glBitmap(0, 0, 0, 0, 7.5, -3.25, None)),
    "clipped": lambda gl: (gl.glRasterPos3f(0.0, 0.0, 2.0), gl.glBitmap(0, 0, 0, 0, 7.5, -3.25, None)),
    "texture_matrix": lambda gl: (gl.glMatrixMode(gl.GL_TEXTURE), gl.glScalef(2.0, 3.0, 1.0),
                                  gl.glMatrixMode(gl.GL_MODELVIEW), gl.glTexCoord2f(0.25, 0.5),
                                  gl.glRasterPos2f(0.5, -0.5)),
    "window_pos": lambda gl: (gl.glDepthRange(0.2, 0.6), gl.glColor4f(1.0, 0.0, 0.5, 0.5),
                              gl.glWindowPos3f(12.0, 13.5, 0.5)),
    "lit": lambda gl: (gl.glEnable(gl.GL_LIGHTING), gl.glEnable(gl.GL_LIGHT0),
                       gl.glNormal3f(0.0, 0.6, 0.8), gl.glRasterPos3f(0.1, 0.2, 0.3)),
}


@pytest.mark.parametrize("name", list(STATE_STEPS))
def test_raster_state_matches_mesa(mesa, name):
    from softgl import gl as sgl
    got = {}
    mesa.render(lambda gl: (STATE_STEPS[name](gl), got.setdefault("mesa", _raster_state(gl))), 8, 8)
    render_softgl(lambda gl: (STATE_STEPS[name](gl), got.setdefault("softgl", _raster_state(gl))), 8, 8)
    ref, mine = got["mesa"], got["softgl"]
    assert mine["valid"] == ref["valid"]
    if ref["valid"]:
        for key in ("position", "color", "texcoords"):
            np.testing.assert_allclose(mine[key], ref[key], atol=1e-5, err_msg=f"{name}: {key}")
    assert sgl.glGetError() == sgl.GL_NO_ERROR


ERROR_CASES = {
    "negative_width": lambda gl: gl.glBitmap(-1, 4, 0, 0, 0, 0, b"\0" * 4),
    "negative_height": lambda gl: gl.glBitmap(4, -1, 0, 0, 0, 0, b"\0" * 4),
    "bitmap_in_begin": lambda gl: (gl.glBegin(gl.GL_POINTS), gl.glBitmap(0, 0, 0, 0, 1, 1, None), gl.glEnd()),
    "raster_pos_in_begin": lambda gl: (gl.glBegin(gl.GL_POINTS), gl.glRasterPos2f(0, 0), gl.glEnd()),
    "window_pos_in_begin": lambda gl: (gl.glBegin(gl.GL_POINTS), gl.glWindowPos2f(0, 0), gl.glEnd()),
}


@pytest.mark.parametrize("name", list(ERROR_CASES))
def test_bitmap_errors_match_mesa(mesa, name):
    from softgl import gl as sgl
    from OpenGL.error import GLError
    errors = {}

    def on_mesa(gl):
        try:                            # PyOpenGL raises the error glGetError would give
            ERROR_CASES[name](gl)
            errors["mesa"] = gl.glGetError()
        except GLError as e:
            errors["mesa"] = e.err
            while gl.glGetError():      # glEnd's own error after the failed call
                pass
    mesa.render(on_mesa, 8, 8)
    sgl.create_context(8, 8)
    ERROR_CASES[name](sgl)
    assert sgl.glGetError() == errors["mesa"] != 0


def test_short_bitmap_data_is_a_value_error():
    from softgl import gl
    gl.create_context(8, 8)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    with pytest.raises(ValueError, match="needs 20"):
        gl.glBitmap(13, 10, 0, 0, 0, 0, b"\0" * 19)     # 10 rows of 2 bytes
    assert gl.glGetError() == gl.GL_NO_ERROR


def test_non_finite_bitmap_arguments_are_no_error_as_on_mesa(mesa):
    import math
    from softgl import gl as sgl

    def calls(gl):
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glOrtho(0, 8, 0, 8, -1, 1)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.glRasterPos2f(1, 1)
        gl.glBitmap(8, 1, math.inf, 0, 0, 0, b"\xff")
        gl.glBitmap(8, 1, 0, math.nan, 1e30, 0, b"\xff")
        gl.glBitmap(8, 1, 0, 0, math.nan, 0, b"\xff")
        gl.glRasterPos4f(math.nan, 0, 0, 1)
        gl.glWindowPos2f(math.inf, 0)
        gl.glBitmap(8, 1, 0, 0, 0, 0, b"\xff")
        return gl.glGetError()

    got = {}
    mesa.render(lambda gl: got.setdefault("mesa", calls(gl)), 8, 8)
    sgl.create_context(8, 8)
    assert calls(sgl) == got["mesa"] == 0


NAN, INF = float("nan"), float("inf")
# name: (xorig, yorig, moves before the bitmap, its pixels on the 16x16 buffer). A NaN corner
# coordinate is 0 on Mesa (IFLOOR of NaN), an infinite or far-off one draws nothing
# (tools/fuzz_gl.py found the NaN yorig)
NON_FINITE_ORIGINS = {
    "nan_yorig": (0, NAN, [], 28),
    "nan_xorig": (NAN, 0, [], 28),
    "nan_x_move": (0, 0, [(NAN, 0)], 28),
    "nan_y_move_then_more": (0, 0, [(2, NAN), (3, 1)], 20),     # columns 10..17 of 16
    "inf_minus_inf_move": (1, 0, [(INF, 0), (-INF, 0)], 28),
    "inf_yorig": (0, INF, [], 0),
    "far_xorig": (-3e9, 0, [], 0),
}


@pytest.mark.parametrize("name", list(NON_FINITE_ORIGINS))
def test_non_finite_bitmap_origins_draw_where_mesa_draws(mesa, name):
    xorig, yorig, moves, pixels = NON_FINITE_ORIGINS[name]

    def draw(gl):
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glOrtho(0, 16, 0, 16, -1, 1)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.glColor3f(1.0, 0.8, 0.3)
        gl.glRasterPos2f(5.0, 6.0)
        for xmove, ymove in moves:
            gl.glBitmap(0, 0, 0, 0, xmove, ymove, None)
        gl.glBitmap(8, 7, xorig, yorig, 0, 0, bytes([0xff, 0x81, 0xc3, 0xe7, 0x18, 0x3c, 0x11]))

    ref, got = mesa.render(draw, 16, 16), render_softgl(draw, 16, 16)
    np.testing.assert_array_equal(got[..., :3], ref[..., :3])
    assert (ref[..., :3] > 0).any(axis=2).sum() == pixels
