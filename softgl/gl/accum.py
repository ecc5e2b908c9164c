"""The accumulation buffer: glAccum, glClearAccum and its clearing (GL 2.1 section 4.2.4).

The buffer holds 16-bit signed normalized RGBA, as Mesa's (MESA_FORMAT_RGBA_SNORM16,
main/accum.c), and the operations are Mesa's, in float32 with C's conversions, so the
result bytes are Mesa's:

- ``GL_LOAD``:   ``acc = short(color * (value * 32767))``
- ``GL_ACCUM``:  ``acc += short(color * (value * 32767))`` (16-bit wrap-around)
- ``GL_ADD``:    ``acc += short(value * 32767)``
- ``GL_MULT``:   ``acc = short(acc * value)``
- ``GL_RETURN``: ``color = round(clamp(acc * (value / 32767), 0, 1) * 255)`` through the
  colour mask, into the draw buffer

``short()`` truncates toward zero; ``color`` is the read buffer's ``byte * (1 / 255)``.
The operations cover the window, or the scissor box under GL_SCISSOR_TEST.
"""
import numpy as np

from . import _enums as E
from .dispatch import glfunc, invalid_enum, invalid_operation

ACCUM_BITS = 16
OPS = (E.GL_ACCUM, E.GL_LOAD, E.GL_RETURN, E.GL_MULT, E.GL_ADD)
SNORM_MAX = np.float32(32767.0)


def accum_plane(c):
    """The context's ``(H, W, 4) int16`` accumulation buffer, made (zero) on first use; its
    clear value is ``c.clear_accum`` (GL_ACCUM_BUFFER_BIT state)."""
    fb = c._fb
    plane = getattr(c, "accum_buffer", None)
    if plane is None or plane.shape[:2] != (fb.height, fb.width):
        plane = c.accum_buffer = np.zeros((fb.height, fb.width, 4), np.int16)
    if not hasattr(c, "clear_accum"):
        c.clear_accum = (0.0, 0.0, 0.0, 0.0)
    return plane


def _to_short(values):
    """C's float -> GLshort conversion: truncate toward zero (through int32), keep 16 bits."""
    v = np.nan_to_num(np.asarray(values, np.float32))
    v = np.clip(np.trunc(v), -2147483648.0, 2147483520.0)
    return v.astype(np.int32).astype(np.int16)


def _float_to_short(x):
    """Mesa's FLOAT_TO_SHORT of the clear value: ``(int(65535 x) - 1) / 2`` truncated."""
    i = int(np.float32(65535.0) * np.float32(x))
    return int((i - 1) / 2)


def _region(c):
    fb = c._fb
    x0, y0, x1, y1 = 0, 0, fb.width, fb.height
    if E.GL_SCISSOR_TEST in c.enabled:
        sx, sy, sw, sh = c.scissor_box
        x0, y0, x1, y1 = max(x0, sx), max(y0, sy), min(x1, sx + sw), min(y1, sy + sh)
    return np.s_[y0:max(y0, y1), x0:max(x0, x1)]


@glfunc()
def glClearAccum(c, red, green, blue, alpha):
    """Set the accumulation buffer's clear value, each component clamped to [-1, 1]."""
    accum_plane(c)
    c.clear_accum = tuple(float(min(max(np.float32(v), -1.0), 1.0)) for v in (red, green, blue, alpha))


def clear_accum(c):
    """glClear's GL_ACCUM_BUFFER_BIT: the clear value into the window or scissor box."""
    accum_plane(c)[_region(c)] = np.array([_float_to_short(v) for v in c.clear_accum], np.int16)


@glfunc()
def glAccum(c, op, value):
    """Operate on the accumulation buffer (see the module's table).

    Parameters
    ----------
    op : GLenum
        GL_ACCUM, GL_LOAD, GL_RETURN, GL_MULT or GL_ADD; another gives GL_INVALID_ENUM.
    value : float
    """
    if op not in OPS:
        return invalid_enum(c)
    if c.fbo is not None and c.fbo.installed is not None:
        return invalid_operation(c)     # a framebuffer object has no accumulation buffer (Mesa)
    from .draw_buffers import read_color_plane
    value = np.float32(value)
    plane = accum_plane(c)
    region = _region(c)
    acc = plane[region]
    if op in (E.GL_ACCUM, E.GL_LOAD):
        if op == E.GL_ACCUM and value == 0.0:
            return None
        color = read_color_plane(c)[region].astype(np.float32) * np.float32(1.0 / 255.0)
        loaded = _to_short(color * (value * SNORM_MAX))
        plane[region] = loaded if op == E.GL_LOAD else (acc.astype(np.int32) + loaded).astype(np.int16)
    elif op == E.GL_ADD:
        if value != 0.0:
            plane[region] = (acc.astype(np.int32) + int(_to_short(value * SNORM_MAX))).astype(np.int16)
    elif op == E.GL_MULT:
        if value != 1.0:
            plane[region] = _to_short(acc.astype(np.float32) * value)
    else:
        rgba = np.clip(acc.astype(np.float32) * (value / SNORM_MAX), 0.0, 1.0)
        out = np.rint(rgba * np.float32(255.0)).astype(np.uint8)
        def write():
            dest = c.fb.color[region]
            for k in range(4):
                if c.color_mask[k]:
                    dest[..., k] = out[..., k]
        from .draw_buffers import each_draw_plane
        each_draw_plane(c, write)


def accum_state_values(c, pname):
    bits = {E.GL_ACCUM_RED_BITS, E.GL_ACCUM_GREEN_BITS, E.GL_ACCUM_BLUE_BITS, E.GL_ACCUM_ALPHA_BITS}
    if pname in bits:
        return (ACCUM_BITS,)
    if pname == E.GL_ACCUM_CLEAR_VALUE:
        accum_plane(c)
        return c.clear_accum
    return None


__all__ = ["glAccum", "glClearAccum"]
