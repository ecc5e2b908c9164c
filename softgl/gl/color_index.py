"""The colour-index calls (GL 1.0-1.1) in softgl's RGBA context, as Mesa's RGBA context takes
them: the current index, index mask, clear index and index array (glIndexPointer, in
softgl.gl.client_arrays) are kept and queried, and change nothing drawn (an RGBA framebuffer has
no index bits; GL_INDEX_BITS is 0)."""
import math

import numpy as np

from . import _enums as E
from .dispatch import glfunc
from .queries import EXTRA_STATE


@glfunc(inside_begin=True)
def glIndexf(c, index):
    c.current_index = float(index)


glIndexd = glIndexi = glIndexs = glIndexub = glIndexf


def glIndexfv(v):
    glIndexf(np.asarray(v).reshape(-1)[0])


glIndexdv = glIndexiv = glIndexsv = glIndexubv = glIndexfv


@glfunc()
def glIndexMask(c, mask):
    c.index_writemask = int(mask) & 0xFFFFFFFF


@glfunc()
def glClearIndex(c, index):
    index = float(index)
    # Mesa keeps it as an integer; NaN and infinities become 0 there
    c.clear_index = float(int(index)) if math.isfinite(index) else 0.0


def index_state_values(c, pname):
    index_array = c.pointers.get("index", (1, E.GL_FLOAT, 0, None))
    mask = c.index_writemask
    values = {E.GL_CURRENT_INDEX: (c.current_index,),
              E.GL_INDEX_CLEAR_VALUE: (c.clear_index,),
              E.GL_INDEX_WRITEMASK: (mask - (1 << 32) if mask >= 1 << 31 else mask,),
              E.GL_INDEX_BITS: (0,), E.GL_INDEX_ARRAY_TYPE: (index_array[1],),
              E.GL_INDEX_ARRAY_STRIDE: (index_array[2],)}
    return values.get(pname)


EXTRA_STATE.append(index_state_values)

__all__ = [n for n in dir() if n.startswith("gl")]
