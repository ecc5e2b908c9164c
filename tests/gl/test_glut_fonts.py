"""GLUT's fonts against freeglut itself: the same text programs drawn by softgl and by
freeglut 3 on Mesa llvmpipe (under Xvfb), compared over the pixels either side draws,
and every font metric (glutBitmapWidth/Length/Height, glutStrokeWidth/Length/Height)
compared value by value."""
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from softgl import glu as sglu, glut as sglut

from ..conftest import render_softgl
from . import text_programs
from .test_bitmap import assert_sparse_match

HERE = Path(__file__).resolve().parent
BITMAP_PROGRAMS = [n for n in text_programs.GLUT if n.startswith("bitmap")]
STROKE_PROGRAMS = [n for n in text_programs.GLUT if n.startswith("stroke")]


@pytest.fixture(scope="module")
def freeglut_text(tmp_path_factory):
    """Every program of text_programs.GLUT drawn by freeglut, and its metrics."""
    if shutil.which("xvfb-run") is None:
        pytest.fail("the freeglut reference needs an X server: install Debian's xvfb and xauth "
                    "(apt-get install -y xvfb xauth)")
    out = tmp_path_factory.mktemp("freeglut_text") / "reference.npz"
    env = dict(os.environ, LIBGL_ALWAYS_SOFTWARE="1", PYOPENGL_PLATFORM="glx")
    cmd = ["xvfb-run", "-a", "-s", "-screen 0 640x480x24", sys.executable, str(HERE / "freeglut_reference.py"),
           "--programs", "text_programs", str(out), *text_programs.GLUT]
    run = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=600)
    if run.returncode != 0 or not out.exists():
        pytest.fail(f"the freeglut reference failed (needs freeglut3 / libglut3.12, PyOpenGL, xvfb):\n"
                    f"{run.stdout[-2000:]}\n{run.stderr[-2000:]}")
    data = np.load(out)
    assert "llvmpipe" in str(data["renderer"]), f"freeglut drew on {data['renderer']}, not llvmpipe"
    return {k: data[k] for k in data.files}


def _softgl(name):
    draw, width, height = text_programs.GLUT[name]
    return render_softgl(lambda gl: draw(gl, sglu, sglut), width, height)


@pytest.mark.parametrize("name", BITMAP_PROGRAMS)
def test_bitmap_text_matches_freeglut(freeglut_text, name):
    assert_sparse_match(f"glut_text_{name}", freeglut_text[name], _softgl(name))


@pytest.mark.parametrize("name", STROKE_PROGRAMS)
def test_stroke_text_matches_freeglut(freeglut_text, name):
    """Stroke glyphs are GL lines, drawn with llvmpipe's end-point rule, major axis and
    fill rule (softgl.core.line_ends, softgl.core.lines) from the float32 modelview
    that glutStrokeCharacter's translations sum up (softgl.gl.transforms): pixel for pixel
    as freeglut draws them, the rotated 2-pixel-wide text included."""
    ref, got = freeglut_text[name], _softgl(name)
    assert_sparse_match(f"glut_text_{name}", ref, got, tol=0, min_share=1.0)


def test_font_metrics_match_freeglut(freeglut_text):
    ours = text_programs.metrics(sglut)
    assert len(ours) == 27
    for key, value in ours.items():
        ref = freeglut_text[f"metric:{key}"]
        np.testing.assert_array_equal(np.asarray(value, ref.dtype), ref, err_msg=key)


def test_bitmap_text_in_a_display_list_and_advancing_the_raster_position():
    from softgl import gl
    gl.create_context(64, 32)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glOrtho(0, 64, 0, 32, -1, 1)
    gl.glRasterPos2i(2, 4)
    sglut.glutBitmapString(sglut.GLUT_BITMAP_8_BY_13, "ab\ncd")
    # a newline goes back to the line's start, one font height (14) down: 2 + 16, 4 - 14
    np.testing.assert_allclose(gl.glGetFloatv(gl.GL_CURRENT_RASTER_POSITION)[:2], (18.0, -10.0))
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    sglut.glutBitmapCharacter(sglut.GLUT_BITMAP_HELVETICA_12, ord("W"))
    gl.glEndList()
    gl.glRasterPos2i(2, 4)
    gl.glCallList(lst)
    gl.glCallList(lst)
    w = sglut.glutBitmapWidth(sglut.GLUT_BITMAP_HELVETICA_12, "W")
    np.testing.assert_allclose(gl.glGetFloatv(gl.GL_CURRENT_RASTER_POSITION)[:2], (2.0 + 2 * w, 4.0))
    assert gl.glGetError() == gl.GL_NO_ERROR


def test_stroke_character_translates_by_its_width():
    from softgl import gl
    gl.create_context(8, 8)
    sglut.glutStrokeCharacter(sglut.GLUT_STROKE_ROMAN, ord("A"))
    m = gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)
    assert m[3][0] == pytest.approx(sglut.glutStrokeWidthf(sglut.GLUT_STROKE_ROMAN, "A")) \
        == pytest.approx(80.4905, abs=1e-4)
    sglut.glutStrokeString(sglut.GLUT_STROKE_MONO_ROMAN, b"xy\nz")
    m = gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)
    assert m[3][1] == pytest.approx(-sglut.glutStrokeHeight(sglut.GLUT_STROKE_MONO_ROMAN))


@pytest.mark.parametrize("call", [
    lambda: sglut.glutBitmapCharacter(sglut.GLUT_STROKE_ROMAN, 65),
    lambda: sglut.glutStrokeCharacter(sglut.GLUT_BITMAP_8_BY_13, 65),
    lambda: sglut.glutBitmapWidth("helvetica", 65),
    lambda: sglut.glutBitmapString(sglut.GLUT_BITMAP_8_BY_13, 42),
    lambda: sglut.glutBitmapCharacter(sglut.GLUT_BITMAP_8_BY_13, 6.5),
    lambda: sglut.glutStrokeString(sglut.GLUT_STROKE_ROMAN, "\u20ac"),
])
def test_bad_font_arguments_are_value_errors(call):
    from softgl import gl
    gl.create_context(8, 8)
    with pytest.raises(ValueError, match="glut"):
        call()
