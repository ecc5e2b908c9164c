"""glLogicOp (GL 1.1, GL 2.1 section 4.1.10): with GL_COLOR_LOGIC_OP enabled, a fragment's
8-bit colour is combined with the pixel's by one of the 16 bitwise operations
(:func:`softgl.core.fragment.logic_op`), instead of blending."""
from . import _enums as E
from .dispatch import glfunc, invalid_enum
from .queries import EXTRA_STATE

OPS = range(E.GL_CLEAR, E.GL_SET + 1)     # GL_CLEAR, GL_AND, ..., GL_NAND, GL_SET


@glfunc()
def glLogicOp(c, opcode):
    if opcode not in OPS:
        return invalid_enum(c)
    c.logic_op = int(opcode)


def logic_op_state_values(c, pname):
    return (c.logic_op,) if pname == E.GL_LOGIC_OP_MODE else None


EXTRA_STATE.append(logic_op_state_values)

__all__ = ["glLogicOp"]
