"""Line and polygon stipple, and edge flags (GL 2.1 sections 3.4.2, 3.5.2, 3.6.2, 2.6.2).

The facade keeps the patterns; :class:`softgl.core.pipeline.Geometry` carries them to the
pipeline, which cuts stippled lines into pieces and masks stippled polygons. Edge flags go
with each vertex to the pipeline, where glPolygonMode(GL_LINE / GL_POINT) draws only the
edges (and their first vertices) whose flag is true.
"""
import numpy as np

from . import _enums as E
from .dispatch import glfunc, invalid_value
from .queries import EXTRA_STATE
from .client_arrays import _set_pointer
from .immediate import _attr


@glfunc()
def glLineStipple(c, factor, pattern):
    """``factor`` (clamped to 1..256) repeats each bit of the 16-bit ``pattern``, lowest bit first."""
    c.line_stipple = (min(max(int(factor), 1), 256), int(pattern) & 0xFFFF)


def _stipple_bytes(mask):
    if isinstance(mask, (bytes, bytearray, memoryview)):
        data = bytes(mask)
    elif isinstance(mask, str):
        data = mask.encode("latin-1")
    else:
        a = np.asarray(mask)
        if a.dtype.kind not in "uib":
            raise ValueError(f"glPolygonStipple needs 128 bytes, got an array of {a.dtype}")
        data = a.reshape(-1).astype(np.uint8).tobytes()
    if len(data) < 128:
        raise ValueError(f"glPolygonStipple needs 128 bytes (32 rows of 32 bits), got {len(data)}")
    return data[:128]


@glfunc()
def glPolygonStipple(c, mask):
    """The 32 x 32 polygon stipple: 128 bytes, row y (from the bottom) in bytes 4y..4y+3, most
    significant bit leftmost (GL_UNPACK_LSB_FIRST reverses the bits of each byte)."""
    data = _stipple_bytes(mask)
    if c.pixel_store.get(E.GL_UNPACK_LSB_FIRST, 0):
        data = np.unpackbits(np.frombuffer(data, np.uint8)).reshape(-1, 8)[:, ::-1]
        data = np.packbits(data.reshape(-1)).tobytes()
    c.polygon_stipple = data


@glfunc(listable=False)
def glGetPolygonStipple(c, mask=None):
    """The polygon stipple as a ``(128,) uint8`` array (PyOpenGL's return), or written into
    ``mask`` when one is given."""
    out = np.frombuffer(c.polygon_stipple, np.uint8).copy()
    if mask is not None:
        np.asarray(mask).reshape(-1)[:128] = out
        return mask
    return out


def _set_edge_flag(flag):
    flag = bool(flag)

    def s(c):
        if c.prim_mode is not None and c.v_edge is None and flag != c.edge_flag:
            c.v_edge = [c.edge_flag] * (len(c.v_pos) // 4)
            c.v_rare = True
        c.edge_flag = flag
    _attr(s)


def glEdgeFlag(flag):
    """The current edge flag: whether the edges starting at the vertices that follow are
    boundary edges of their polygon (allowed inside glBegin/glEnd, as a vertex attribute)."""
    _set_edge_flag(flag)


def glEdgeFlagv(flag):
    _set_edge_flag(np.asarray(flag).reshape(-1)[0])


@glfunc(listable=False)
def glEdgeFlagPointer(c, stride, pointer):
    """Edge flags from a client array of GLboolean (one byte each); GL_INVALID_VALUE for a
    negative stride."""
    if stride < 0:
        return invalid_value(c)
    _set_pointer(c, "edgeflag", 1, E.GL_UNSIGNED_BYTE, stride, pointer, (1,), (E.GL_UNSIGNED_BYTE,))


def stipple_state_values(c, pname):
    table = {E.GL_LINE_STIPPLE_REPEAT: (c.line_stipple[0],), E.GL_LINE_STIPPLE_PATTERN: (c.line_stipple[1],),
             E.GL_EDGE_FLAG: (c.edge_flag,)}
    if pname == E.GL_EDGE_FLAG_ARRAY_STRIDE:
        return (c.pointers.get("edgeflag", (1, 0, 0, None))[2],)
    return table.get(pname)


EXTRA_STATE.append(stipple_state_values)

glEdgeFlagPointerb = glEdgeFlagPointer
__all__ = ["glLineStipple", "glPolygonStipple", "glGetPolygonStipple", "glEdgeFlag", "glEdgeFlagv",
           "glEdgeFlagPointer", "glEdgeFlagPointerb"]
