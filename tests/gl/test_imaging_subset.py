"""The ARB imaging subset (softgl.gl.imaging) answers as Mesa llvmpipe through PyOpenGL does:
no entry points, and its enables are GL_INVALID_ENUM."""
import pytest

from softgl import gl
from softgl.gl.imaging import NAMES

CAPS = ["GL_COLOR_TABLE", "GL_POST_CONVOLUTION_COLOR_TABLE", "GL_POST_COLOR_MATRIX_COLOR_TABLE",
        "GL_CONVOLUTION_1D", "GL_CONVOLUTION_2D", "GL_SEPARABLE_2D", "GL_HISTOGRAM", "GL_MINMAX"]


def _calls(GL):
    return [("glColorTable", GL.GL_COLOR_TABLE, GL.GL_RGBA, 2, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, bytes(8)),
            ("glHistogram", GL.GL_HISTOGRAM, 16, GL.GL_RGBA, GL.GL_FALSE),
            ("glResetHistogram", GL.GL_HISTOGRAM), ("glMinmax", GL.GL_MINMAX, GL.GL_RGBA, GL.GL_FALSE),
            ("glResetMinmax", GL.GL_MINMAX),
            ("glConvolutionParameteri", GL.GL_CONVOLUTION_1D, GL.GL_CONVOLUTION_BORDER_MODE, GL.GL_REDUCE)]


def _behaviour(GL):
    out = [(name, bool(getattr(GL, name))) for name in NAMES]
    for name, *args in _calls(GL):
        try:
            getattr(GL, name)(*args)
            raised = None
        except Exception as e:
            raised = type(e).__name__
        out.append((name, raised))
    for cap in CAPS:
        try:
            GL.glEnable(getattr(GL, cap))
            code = GL.glGetError()
        except Exception as e:          # PyOpenGL's GLError
            code = e.err
        out.append((cap, int(code)))
    return out


def test_imaging_subset_matches_mesa(mesa):
    expected = []
    mesa.render(lambda GL: expected.extend(_behaviour(GL)), 4, 4)
    gl.create_context(4, 4)
    assert _behaviour(gl) == expected
    assert ("glColorTable", False) in expected and ("glColorTable", "NullFunctionError") in expected


def test_blend_color_and_equation_are_real_calls():
    gl.create_context(4, 4)
    gl.glBlendColor(0.25, 0.5, 0.75, 1.0)
    gl.glBlendEquation(gl.GL_FUNC_SUBTRACT)
    assert gl.glGetFloatv(gl.GL_BLEND_COLOR).tolist() == pytest.approx([0.25, 0.5, 0.75, 1.0])
    assert gl.glGetError() == gl.GL_NO_ERROR
