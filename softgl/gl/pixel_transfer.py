"""Pixel transfer: glPixelTransfer's scales, biases, index shift and offset, and the
glPixelMap tables (GL 2.1 section 3.6.3 and 3.6.5), applied to the pixels of
glDrawPixels, glCopyPixels and glReadPixels.

Colour components are scaled and biased (``c * c_SCALE + c_BIAS``) and, under
GL_MAP_COLOR, clamped to [0, 1] and looked up in the R_TO_R ... A_TO_A tables at
``round(c * (size - 1))`` (glReadPixels; Mesa's glDrawPixels and glCopyPixels look them up
through a 256-texel texture instead, at ``floor(min(floor(256 c), 255) * size / 256)``). Depth is scaled, biased and clamped. Colour and stencil
indices are shifted (left for a positive GL_INDEX_SHIFT, right for a negative one),
offset, and looked up in I_TO_R ... I_TO_A (a colour index always becomes RGBA through
them) or, under GL_MAP_STENCIL, in S_TO_S, at ``index & (size - 1)``.
"""
import numpy as np

from . import _enums as E
from .dispatch import glfunc, invalid_enum, invalid_value

MAX_PIXEL_MAP_TABLE = 256      # as Mesa
COLOR_MAPS = (E.GL_PIXEL_MAP_R_TO_R, E.GL_PIXEL_MAP_G_TO_G, E.GL_PIXEL_MAP_B_TO_B, E.GL_PIXEL_MAP_A_TO_A)
INDEX_TO_COLOR_MAPS = (E.GL_PIXEL_MAP_I_TO_R, E.GL_PIXEL_MAP_I_TO_G, E.GL_PIXEL_MAP_I_TO_B, E.GL_PIXEL_MAP_I_TO_A)
INDEX_MAPS = (E.GL_PIXEL_MAP_I_TO_I, E.GL_PIXEL_MAP_S_TO_S)      # hold indices, not [0, 1] values
MAPS = INDEX_MAPS + INDEX_TO_COLOR_MAPS + COLOR_MAPS
MAP_SIZES = {m + (E.GL_PIXEL_MAP_I_TO_I_SIZE - E.GL_PIXEL_MAP_I_TO_I): m for m in MAPS}

SCALES = (E.GL_RED_SCALE, E.GL_GREEN_SCALE, E.GL_BLUE_SCALE, E.GL_ALPHA_SCALE)
BIASES = (E.GL_RED_BIAS, E.GL_GREEN_BIAS, E.GL_BLUE_BIAS, E.GL_ALPHA_BIAS)
FLOAT_PARAMS = SCALES + BIASES + (E.GL_DEPTH_SCALE, E.GL_DEPTH_BIAS)
INT_PARAMS = (E.GL_INDEX_SHIFT, E.GL_INDEX_OFFSET)
BOOL_PARAMS = (E.GL_MAP_COLOR, E.GL_MAP_STENCIL)


def default_maps():
    """Every table one entry of 0 (GL's initial pixel maps)."""
    return {m: np.zeros(1, np.float32) for m in MAPS}


class PixelTransfer:
    """The pixel transfer state (GL 2.1 tables 6.17 and 6.18), GL's initial values:
    scales 1, biases 0, no shift or offset, no mapping, every table one entry of 0.
    ``params`` is GL_PIXEL_MODE_BIT state; ``maps`` is the context's tables."""

    def __init__(self):
        self.params = {p: 1.0 for p in SCALES + (E.GL_DEPTH_SCALE,)}
        self.params.update({p: 0.0 for p in BIASES + (E.GL_DEPTH_BIAS,)})
        self.params.update({p: 0 for p in INT_PARAMS + BOOL_PARAMS})
        self.maps = default_maps()

    @property
    def scale(self):
        return np.array([self.params[p] for p in SCALES], np.float32)

    @property
    def bias(self):
        return np.array([self.params[p] for p in BIASES], np.float32)

    def color_ops(self):
        """Whether colours change at all (the scales or biases differ from GL's initial
        values, or GL_MAP_COLOR is on)."""
        return (bool(self.params[E.GL_MAP_COLOR]) or any(self.params[p] != 1.0 for p in SCALES)
                or any(self.params[p] != 0.0 for p in BIASES))

    def apply_color(self, rgba, texel_lookup=False):
        """``(..., 4) float32`` colours through scale, bias and, under GL_MAP_COLOR, the maps
        (at Mesa's texel index for glDrawPixels and glCopyPixels when ``texel_lookup``)."""
        out = rgba.astype(np.float32) * self.scale + self.bias
        if self.params[E.GL_MAP_COLOR]:
            out = np.clip(out, 0.0, 1.0)
            for k, m in enumerate(COLOR_MAPS):
                table = self.maps[m]
                if texel_lookup:
                    texel = np.minimum(np.floor(out[..., k] * np.float32(256.0)), 255).astype(np.int64)
                    at = texel * table.size // 256
                else:
                    at = np.rint(out[..., k] * np.float32(table.size - 1)).astype(np.int64)
                out[..., k] = table[at]
        return out

    def apply_depth(self, depth):
        """Depths scaled, biased and clamped to [0, 1]."""
        d = depth.astype(np.float32) * np.float32(self.params[E.GL_DEPTH_SCALE]) + np.float32(self.params[E.GL_DEPTH_BIAS])
        return np.clip(d, 0.0, 1.0)

    def shift_offset(self, indices):
        """Indices shifted by GL_INDEX_SHIFT and offset by GL_INDEX_OFFSET (as integers)."""
        i = indices.astype(np.int64)
        shift = self.params[E.GL_INDEX_SHIFT]
        i = i << shift if shift >= 0 else i >> -shift
        return i + self.params[E.GL_INDEX_OFFSET]

    def index_to_rgba(self, indices, shift=True):
        """Colour indices (shifted and offset unless not ``shift``) -> ``(..., 4) float32``
        through I_TO_R ... I_TO_A."""
        i = self.shift_offset(indices) if shift else indices.astype(np.int64)
        return np.stack([self.maps[m][i & (self.maps[m].size - 1)] for m in INDEX_TO_COLOR_MAPS], -1)

    def apply_stencil(self, indices, shift=True):
        """Stencil indices shifted and offset (unless not ``shift``) and, under
        GL_MAP_STENCIL, looked up in S_TO_S."""
        i = self.shift_offset(indices) if shift else indices.astype(np.int64)
        if self.params[E.GL_MAP_STENCIL]:
            table = self.maps[E.GL_PIXEL_MAP_S_TO_S]
            i = table[i & (table.size - 1)].astype(np.int64)
        return i


def copied_block(c, x, y, width, height):
    """The read buffer's ``(height, width, 4) uint8`` block at (x, y) through pixel transfer
    (glCopyTexImage and glCopyTexSubImage)."""
    from .draw_buffers import read_color_plane
    from .pixels import read_block
    rgba = read_block(read_color_plane(c), x, y, width, height)
    t = transfer(c)
    if not t.color_ops():
        return rgba
    f = t.apply_color(rgba.astype(np.float32) * np.float32(1.0 / 255.0))
    return np.rint(np.clip(f, 0.0, 1.0) * np.float32(255.0)).astype(np.uint8)


def transfer(c):
    """The context's pixel transfer state, made on first use."""
    t = getattr(c, "pixel_transfer", None)
    if t is None:
        t = c.pixel_transfer = PixelTransfer()
        c.pixel_maps = t.maps
    # the maps are not attribute state (glPopAttrib leaves them, as in Mesa): they live in
    # c.pixel_maps, which a restored c.pixel_transfer is pointed back at
    t.maps = c.pixel_maps
    return t


# --- glPixelTransfer -------------------------------------------------------------------

@glfunc()
def glPixelTransferf(c, pname, param):
    """Set one pixel transfer parameter (GL 2.1 table 3.2).

    Parameters
    ----------
    pname : GLenum
        GL_MAP_COLOR, GL_MAP_STENCIL (booleans), GL_INDEX_SHIFT, GL_INDEX_OFFSET (integers),
        GL_RED/GREEN/BLUE/ALPHA/DEPTH_SCALE and _BIAS (floats); another gives GL_INVALID_ENUM.
    param : float
    """
    t = transfer(c)
    if pname in FLOAT_PARAMS:
        t.params[pname] = float(np.float32(param))
    elif pname in INT_PARAMS:
        t.params[pname] = int(float(param))          # truncated, as Mesa
    elif pname in BOOL_PARAMS:
        t.params[pname] = int(float(param) != 0.0)
    else:
        invalid_enum(c)


glPixelTransferi = glPixelTransferf


# --- glPixelMap ------------------------------------------------------------------------

def _set_map(c, map_, mapsize, values, to_float):
    if map_ not in MAPS:
        return invalid_enum(c)
    mapsize = int(mapsize)
    if not 1 <= mapsize <= MAX_PIXEL_MAP_TABLE:
        return invalid_value(c)
    if map_ in INDEX_MAPS + INDEX_TO_COLOR_MAPS and mapsize & (mapsize - 1):
        return invalid_value(c)         # the index maps are looked up through a mask
    v = np.asarray(values).reshape(-1)
    if v.size < mapsize:
        raise ValueError(f"glPixelMap: {mapsize} values are needed, got {v.size}")
    v = v[:mapsize]
    if map_ in INDEX_MAPS:
        table = v.astype(np.float64).astype(np.float32)
    else:
        table = np.clip(to_float(v), 0.0, 1.0).astype(np.float32)
    transfer(c).maps[map_] = table


@glfunc()
def glPixelMapfv(c, map_, mapsize, values):
    """Load a pixel map table of ``mapsize`` floats (1 to 256; a power of two for the
    I_TO_* and S_TO_S maps, else GL_INVALID_VALUE). Colour values are clamped to [0, 1]."""
    _set_map(c, map_, mapsize, values, lambda v: v.astype(np.float32))


@glfunc()
def glPixelMapuiv(c, map_, mapsize, values):
    """glPixelMapfv with unsigned ints: a colour value ``v`` is ``v / (2**32 - 1)``."""
    _set_map(c, map_, mapsize, values, lambda v: (v.astype(np.float64) / 4294967295.0).astype(np.float32))


@glfunc()
def glPixelMapusv(c, map_, mapsize, values):
    """glPixelMapfv with unsigned shorts: a colour value ``v`` is ``v / 65535``."""
    _set_map(c, map_, mapsize, values, lambda v: (v.astype(np.float64) / 65535.0).astype(np.float32))


def _get_map(c, map_):
    if map_ not in MAPS:
        invalid_enum(c)
        return None
    return transfer(c).maps[map_]


@glfunc(listable=False)
def glGetPixelMapfv(c, map_, values=None):
    """The table of ``map_`` as float32 (``values``, if given, is filled as well)."""
    table = _get_map(c, map_)
    return None if table is None else _fill(values, table.astype(np.float32))


@glfunc(listable=False)
def glGetPixelMapuiv(c, map_, values=None):
    """The table of ``map_`` as uint32: indices as they are, colours times 2**32 - 1."""
    return _get_map_as(c, map_, values, np.uint32, lambda t: (t.astype(np.float64) * 4294967295.0))


@glfunc(listable=False)
def glGetPixelMapusv(c, map_, values=None):
    """The table of ``map_`` as uint16: indices as they are, colours times 65535, rounded (as Mesa)."""
    return _get_map_as(c, map_, values, np.uint16, lambda t: np.rint(t * np.float32(65535.0)))


def _get_map_as(c, map_, values, dtype, colour_scale):
    """The table of ``map_`` as the unsigned ``dtype``: an index map's entries as whole numbers,
    a colour map's through ``colour_scale`` (``values``, if given, is filled as well)."""
    table = _get_map(c, map_)
    if table is None:
        return None
    if map_ in INDEX_MAPS:
        out = table.astype(np.float64).astype(np.int64).astype(dtype)
    else:
        out = colour_scale(table).astype(dtype)
    return _fill(values, out)


def _fill(values, out):
    if values is not None:
        target = np.asarray(values).reshape(-1)
        if target.size < out.size:
            raise ValueError(f"glGetPixelMap: the array holds {target.size} values; the map has {out.size}")
        target[:out.size] = out
    return out


def transfer_state_values(c, pname):
    """glGet values of the pixel transfer state and map sizes, or None for another pname."""
    t = transfer(c)
    if pname in t.params:
        return (t.params[pname],)
    if pname in MAP_SIZES:
        return (t.maps[MAP_SIZES[pname]].size,)
    if pname == E.GL_MAX_PIXEL_MAP_TABLE:
        return (MAX_PIXEL_MAP_TABLE,)
    return None


__all__ = ["glPixelTransferf", "glPixelTransferi", "glPixelMapfv", "glPixelMapuiv", "glPixelMapusv",
           "glGetPixelMapfv", "glGetPixelMapuiv", "glGetPixelMapusv"]
