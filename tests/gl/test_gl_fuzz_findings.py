"""Minimal sequences the long hypothesis runs (tools/fuzz_gl.py --hypothesis) found, each
compared with Mesa as the fuzzer compares them: glGetError after every call and the glGet
state after the sequence (tests/gl/fuzzing.py)."""
import math
import subprocess
import sys

import pytest

from . import fuzzing
from .fuzzing import E

CUBE, TEX2D = E.GL_TEXTURE_CUBE_MAP, E.GL_TEXTURE_2D
LEVEL_VALUES = (math.nan, math.inf, -math.inf, 1e30, -1e30, 3e9, 2147483647.0, -0.5, -0.4, 0.5, 2.5,
                2147483520.0, 1000.0)


@pytest.fixture(scope="module")
def state_names():
    fuzzing.quiet()
    return fuzzing._state_names()


@pytest.mark.parametrize("pname", ("GL_TEXTURE_BASE_LEVEL", "GL_TEXTURE_MAX_LEVEL"))
@pytest.mark.parametrize("target", (CUBE, TEX2D))
def test_a_float_texture_level_converts_as_mesa(target, pname, mesa, state_names):
    # Mesa clamps a level above INT_MAX to INT_MAX (inf reads back 2147483647) and rounds half
    # away from zero; NaN, -inf and 2**31 itself are GL_INVALID_VALUE
    calls = [("glBindTexture", (target, 1))]
    calls += [("glTexParameterf", (target, getattr(E, pname), v)) for v in LEVEL_VALUES]
    calls += [("glTexParameteri", (target, getattr(E, pname), 2147483647))]
    assert fuzzing.compare(calls, mesa, state_names) == []


@pytest.mark.parametrize("last", (("glTexParameterf", (CUBE, E.GL_TEXTURE_BASE_LEVEL, math.inf)),
                                  ("glTexParameteri", (CUBE, E.GL_TEXTURE_MAX_LEVEL, 2147483647))))
def test_a_huge_level_reads_back_as_mesa(last, mesa, state_names):
    assert fuzzing.compare([("glBindTexture", (CUBE, 2)), last], mesa, state_names) == []


@pytest.mark.parametrize("level", (15, 40, -1))
def test_a_level_out_of_range_is_checked_before_the_type(level, mesa, state_names):
    # the cube face with level 40 and a bad type: Mesa's GL_INVALID_VALUE, not GL_INVALID_ENUM
    calls = [("texImage", (2, E.GL_TEXTURE_CUBE_MAP_POSITIVE_X, level, E.GL_RGBA, 16, 16, 0, E.GL_RED, 0xFFFF)),
             ("texImage", (2, TEX2D, level, E.GL_RGBA, 4, 4, 0, 0x1234, E.GL_UNSIGNED_BYTE)),
             ("texImage", (1, E.GL_TEXTURE_1D, level, E.GL_RGBA, 4, 4, 0, E.GL_RGBA, E.GL_FLOAT))]
    assert fuzzing.compare(calls, mesa, state_names) == []


def test_new_list_while_compiling_is_invalid_operation_whatever_its_arguments(mesa, state_names):
    calls = [("glNewList", (1, E.GL_COMPILE)), ("glNewList", (0, E.GL_COMPILE)), ("glNewList", (2, 0)),
             ("glNewList", (0, 0)), ("glEndList", ()), ("glNewList", (2, 0))]
    assert fuzzing.compare(calls, mesa, state_names) == []


def test_the_call_mesa_crashes_on_is_never_played():
    # Mesa segfaults at glEnd after glCallList of an undefined list inside glBegin while
    # compiling (fuzzing.MESA_CRASH): a subprocess, so that a crash fails this test alone
    code = ("import sys; sys.path.insert(0, '.'); from tests.conftest import Mesa; from tests.gl import fuzzing; "
            "fuzzing.quiet(); "
            "print(fuzzing.compare([('glNewList', (3, 0x1300)), ('begin', (5, [('glCallList', (3,))])), "
            "('glNewList', (4, 0x1301)), ('begin', (0, [('glCallList', (9,))]))], Mesa(), fuzzing._state_names()))")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300,
                       cwd=fuzzing.os.path.dirname(fuzzing.os.path.dirname(fuzzing.os.path.dirname(
                           fuzzing.os.path.abspath(fuzzing.__file__)))))
    assert r.returncode == 0, r.stderr[-2000:]
    assert r.stdout.strip().splitlines()[-1] == "[]"


@pytest.mark.parametrize("mode, buffer", ((E.GL_SELECT, ("glSelectBuffer", (0,))),
                                          (E.GL_FEEDBACK, ("glFeedbackBuffer", (0, E.GL_2D)))))
def test_render_mode_without_a_buffer_errs_every_time(mode, buffer, mesa, state_names):
    # no buffer, or one of size 0: GL_INVALID_OPERATION at every switch to the mode, as Mesa
    calls = [("glRenderMode", (mode,)), ("glRenderMode", (mode,)), ("glRenderMode", (E.GL_RENDER,)), buffer,
             ("glRenderMode", (mode,)), ("glRenderMode", (E.GL_RENDER,))]
    assert fuzzing.compare(calls, mesa, state_names) == []


def test_get_tex_image_checks_target_then_level_then_format(mesa, state_names):
    calls = [("glGetTexImage", (0xFFFF, 1, E.GL_LUMINANCE_ALPHA, E.GL_UNSIGNED_SHORT_5_6_5)),
             ("glGetTexImage", (TEX2D, 40, 0, 0)), ("glGetTexImage", (TEX2D, -1, E.GL_RGBA, 0)),
             ("glGetTexImage", (TEX2D, 0, 0, 0))]
    assert fuzzing.compare(calls, mesa, state_names) == []


def test_pixel_calls_set_mesa_errors_and_values(mesa, state_names):
    calls = [("glReadPixels", (0, 0, -1, 0, E.GL_LUMINANCE_ALPHA, E.GL_UNSIGNED_INT_2_10_10_10_REV)),
             ("glReadPixels", (0, 0, 4, 4, 0, E.GL_UNSIGNED_BYTE_3_3_2)),
             ("glReadPixels", (0, 0, 4, 4, 0x1234, E.GL_UNSIGNED_BYTE)),
             ("texImage", (2, TEX2D, 0, E.GL_RGBA, 4, 4, 0, 0x1234, E.GL_UNSIGNED_SHORT_4_4_4_4)),
             ("glPixelStorei", (E.GL_UNPACK_SWAP_BYTES, 4)), ("glPixelStorei", (E.GL_PACK_LSB_FIRST, -1)),
             ("glAlphaFunc", (E.GL_LESS, math.nan))]
    assert fuzzing.compare(calls, mesa, state_names) == []


def test_select_and_feedback_buffers_check_the_size_first(mesa, state_names):
    calls = [("glSelectBuffer", (4,)), ("glRenderMode", (E.GL_SELECT,)), ("glSelectBuffer", (-1,)),
             ("glRenderMode", (E.GL_RENDER,)), ("glFeedbackBuffer", (-1, 0x1234))]
    assert fuzzing.compare(calls, mesa, state_names) == []


def test_get_tex_image_of_an_empty_level_sets_no_error(mesa, state_names):
    calls = [("glBindTexture", (E.GL_TEXTURE_1D, 1)), ("glGetTexImage", (E.GL_TEXTURE_1D, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE))]
    assert fuzzing.compare(calls, mesa, state_names) == []


def test_raster_position_and_bitmaps_as_mesa(mesa, state_names):
    # the window position clamps colour and NaN depth; a bitmap in feedback mode draws nothing
    calls = [("glColor4f", (90.0, -1.0, 0.5, 2.0)), ("glWindowPos3f", (1.0, 2.0, math.nan)),
             ("glGetFloatv", (E.GL_CURRENT_RASTER_COLOR,)), ("glRenderMode", (E.GL_FEEDBACK,)),
             ("glWindowPos2i", (0, 0)), ("glBitmap", (8, 8, 0.0, 0.0, 1.0, 1.0))]
    assert fuzzing.compare(calls, mesa, state_names) == []


def test_an_unlit_raster_colour_is_not_clamped_and_its_bitmap_draws(mesa, state_names):
    calls = [("glColor3d", (-1.6, 1.3, 0.25)), ("glRasterPos3f", (0.0, 0.5, 0.5)),
             ("glGetFloatv", (E.GL_CURRENT_RASTER_COLOR,)), ("glBitmap", (8, 8, 0.0, 0.0, 1.0, 1.0)),
             ("glEnable", (E.GL_LIGHTING,)), ("glRasterPos3f", (0.0, -0.5, 0.5))]
    assert fuzzing.compare(calls, mesa, state_names) == []


def test_raster_distance_is_computed_in_float(mesa, state_names):
    # a 1e-38 eye coordinate squares to 0 in float: distance 0, glGetBooleanv FALSE, as Mesa
    calls = [("glRasterPos3f", (-1.1754943508222875e-38, 0.0, 1e-30)),
             ("glGetBooleanv", (E.GL_CURRENT_RASTER_DISTANCE,))]
    assert fuzzing.compare(calls, mesa, state_names) == []


def test_texture_internal_format_reads_back_as_requested(mesa, state_names):
    # GL 2.1 table 6.17 and Mesa: the internal format as given (1, GL_RGBA8), not its base format
    calls = [("texImage", (1, E.GL_TEXTURE_1D, 0, 1, 8, 8, 0, E.GL_LUMINANCE_ALPHA, E.GL_BYTE)),
             ("texImage", (2, TEX2D, 0, E.GL_RGBA8, 4, 4, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE)),
             ("glCopyTexImage2D", (TEX2D, 1, E.GL_RGB8, 0, 0, 2, 2, 0))]
    assert fuzzing.compare(calls, mesa, state_names) == []


def test_a_raster_position_under_an_infinite_modelview_sets_no_error(mesa, state_names):
    # the normal matrix of a non-finite modelview: numpy's pseudo-inverse does not converge,
    # which the dispatch backstop turned into GL_INVALID_VALUE; Mesa sets no error
    m = (math.inf, -1.8, 1e-30, 0.89, 0.5, 0.0, 90.0, 0.0, 1.46, -0.0, -1.14, 0.0, 1e30, 180.0, -1.05, -0.54)
    calls = [("glMultMatrixf", (m,)), ("glVertex3d", (1.32, -1.5, 1.46)), ("glRasterPos3f", (0.8, 0.0, -1.0))]
    assert fuzzing.compare(calls, mesa, state_names) == []


@pytest.mark.parametrize("width", (1.0, 5.0, math.inf))
@pytest.mark.parametrize("ends", (((1.0, 0.0, 0.0), (1.5, 1.0, 0.0)), ((0.03, 0.03, 0.0), (0.03, 0.03, 0.0))))
def test_a_line_clipped_to_a_point_or_of_zero_length_draws_nothing(width, ends, mesa, state_names):
    # Mesa clips lines to the view volume itself (no guard band) and drops a line of zero
    # length in window x, y: a 255-pixel-wide line whose visible part is one point drew half
    # the frame on softgl
    calls = [("glLineWidth", (width,)), ("begin", (1, [("glVertex3f", ends[0]), ("glVertex3f", ends[1])]))]
    assert fuzzing.compare(calls, mesa, state_names) == []
