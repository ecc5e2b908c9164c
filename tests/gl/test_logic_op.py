"""glLogicOp (softgl.gl.logic_op): all 16 operations against Mesa llvmpipe, and its state."""
import pytest

from softgl import gl

from .programs import setup_2d

OPS = ["GL_CLEAR", "GL_AND", "GL_AND_REVERSE", "GL_COPY", "GL_AND_INVERTED", "GL_NOOP", "GL_XOR", "GL_OR",
       "GL_NOR", "GL_EQUIV", "GL_INVERT", "GL_OR_REVERSE", "GL_COPY_INVERTED", "GL_OR_INVERTED", "GL_NAND",
       "GL_SET"]


def _stripes(gl):
    """A destination of colour bands, each channel a different bit pattern."""
    gl.glBegin(gl.GL_QUADS)
    for k in range(8):
        gl.glColor4ub((37 * k + 11) % 256, (91 * k + 200) % 256, (53 * k + 7) % 256, 255)
        gl.glVertex2f(12 * k, 0)
        gl.glVertex2f(12 * k + 12, 0)
        gl.glVertex2f(12 * k + 12, 72)
        gl.glVertex2f(12 * k, 72)
    gl.glEnd()


@pytest.mark.parametrize("op", OPS)
def test_logic_op(compare, op):
    def draw(gl):
        setup_2d(gl, clear=(0.2, 0.4, 0.6))
        _stripes(gl)
        gl.glEnable(gl.GL_COLOR_LOGIC_OP)
        gl.glLogicOp(getattr(gl, op))
        gl.glEnable(gl.GL_BLEND)                     # the logic op replaces blending
        gl.glBlendFunc(gl.GL_ONE, gl.GL_ONE)
        gl.glBegin(gl.GL_TRIANGLES)                  # a smooth-shaded source over the bands
        gl.glColor4f(1.0, 0.2, 0.0, 1.0)
        gl.glVertex2f(4, 4)
        gl.glColor4f(0.1, 0.9, 0.5, 1.0)
        gl.glVertex2f(92, 10)
        gl.glColor4f(0.6, 0.3, 1.0, 1.0)
        gl.glVertex2f(40, 68)
        gl.glEnd()
        gl.glColorMask(True, False, True, True)      # green kept: the mask applies after the op
        gl.glRecti(60, 40, 90, 70)
        gl.glColorMask(True, True, True, True)
        gl.glDisable(gl.GL_BLEND)
        gl.glDisable(gl.GL_COLOR_LOGIC_OP)
    compare(draw, allow_blank=op in ("GL_CLEAR", "GL_SET"))


def test_logic_op_state_and_errors():
    gl.create_context(8, 8)
    assert gl.glGetIntegerv(gl.GL_LOGIC_OP_MODE) == gl.GL_COPY          # Mesa's initial value
    gl.glLogicOp(gl.GL_TEXTURE_2D)
    assert gl.glGetError() == gl.GL_INVALID_ENUM
    gl.glLogicOp(gl.GL_XOR)
    assert gl.glGetIntegerv(gl.GL_LOGIC_OP_MODE) == gl.GL_XOR
    for cap in (gl.GL_COLOR_LOGIC_OP, gl.GL_INDEX_LOGIC_OP):
        gl.glEnable(cap)
        assert gl.glIsEnabled(cap)
    assert gl.glGetError() == gl.GL_NO_ERROR
