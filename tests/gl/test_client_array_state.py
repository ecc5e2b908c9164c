"""The client arrays' state as glGet answers it, against Mesa after the same calls: each
array's enable, size, type, stride and buffer binding (GL 2.1 tables 6.6-6.8), the
GL_ARRAY_BUFFER and GL_ELEMENT_ARRAY_BUFFER bindings, and what
glPushClientAttrib/glPopClientAttrib keep of them (Mesa's vertex-array group keeps both
buffer bindings, its pixel-store group the pixel pack and unpack ones)."""
import ctypes

import numpy as np
import pytest

from softgl import gl
from softgl.gl import _enums as E

from .programs import answers_on_both

KINDS = ["VERTEX", "NORMAL", "COLOR", "TEXTURE_COORD", "EDGE_FLAG", "INDEX", "SECONDARY_COLOR", "FOG_COORD"]
QUERIES = [f"GL_{k}_ARRAY{p}" for k in KINDS for p in ("", "_SIZE", "_TYPE", "_STRIDE", "_BUFFER_BINDING")
           if hasattr(E, f"GL_{k}_ARRAY{p}")]
QUERIES += ["GL_ARRAY_BUFFER_BINDING", "GL_ELEMENT_ARRAY_BUFFER_BINDING", "GL_PIXEL_PACK_BUFFER_BINDING",
            "GL_PIXEL_UNPACK_BUFFER_BINDING", "GL_CLIENT_ACTIVE_TEXTURE", "GL_CLIENT_ATTRIB_STACK_DEPTH"]
DATA = np.zeros(4096, np.float32)


def snapshot(GL):
    out = {}
    for q in QUERIES:
        out[q] = np.asarray(GL.glGetIntegerv(getattr(E, q))).reshape(-1).tolist()
        out[q + " float"] = np.asarray(GL.glGetFloatv(getattr(E, q))).reshape(-1).tolist()
    assert GL.glGetError() == 0
    return out


def set_up(GL, a, b):
    """Every array specified, some from buffer ``a``, some from ``b``, one from client memory."""
    GL.glBindBuffer(GL.GL_ARRAY_BUFFER, a)
    GL.glBufferData(GL.GL_ARRAY_BUFFER, 4096, None, GL.GL_STATIC_DRAW)
    GL.glVertexPointer(3, GL.GL_SHORT, 12, ctypes.c_void_p(8))
    GL.glBindBuffer(GL.GL_ARRAY_BUFFER, b)
    GL.glBufferData(GL.GL_ARRAY_BUFFER, 4096, None, GL.GL_STATIC_DRAW)
    GL.glColorPointer(3, GL.GL_UNSIGNED_BYTE, 16, ctypes.c_void_p(4))
    GL.glSecondaryColorPointer(3, GL.GL_FLOAT, 20, ctypes.c_void_p(0))
    GL.glFogCoordPointer(GL.GL_DOUBLE, 24, ctypes.c_void_p(0))
    GL.glEdgeFlagPointer(7, ctypes.c_void_p(0))
    GL.glBindBuffer(GL.GL_ARRAY_BUFFER, a)
    GL.glNormalPointer(GL.GL_BYTE, 6, ctypes.c_void_p(0))
    GL.glIndexPointer(GL.GL_SHORT, 10, ctypes.c_void_p(0))
    GL.glClientActiveTexture(GL.GL_TEXTURE1)
    GL.glTexCoordPointer(2, GL.GL_INT, 28, ctypes.c_void_p(0))
    GL.glClientActiveTexture(GL.GL_TEXTURE0)
    GL.glBindBuffer(GL.GL_ARRAY_BUFFER, 0)
    GL.glTexCoordPointer(4, GL.GL_DOUBLE, 0, DATA)
    GL.glBindBuffer(GL.GL_ARRAY_BUFFER, b)
    GL.glBindBuffer(GL.GL_ELEMENT_ARRAY_BUFFER, a)
    GL.glBindBuffer(GL.GL_PIXEL_PACK_BUFFER, b)
    for cap in (GL.GL_VERTEX_ARRAY, GL.GL_COLOR_ARRAY, GL.GL_FOG_COORD_ARRAY):
        GL.glEnableClientState(cap)


def unbind_and_respecify(GL):
    for target in (GL.GL_ARRAY_BUFFER, GL.GL_ELEMENT_ARRAY_BUFFER, GL.GL_PIXEL_PACK_BUFFER):
        GL.glBindBuffer(target, 0)
    GL.glVertexPointer(2, GL.GL_FLOAT, 0, DATA)
    GL.glColorPointer(4, GL.GL_FLOAT, 0, DATA)
    GL.glDisableClientState(GL.GL_VERTEX_ARRAY)


def stages(GL):
    out = [("initial", snapshot(GL))]
    a, b = (int(n) for n in GL.glGenBuffers(2))
    set_up(GL, a, b)
    out.append(("specified", snapshot(GL)))
    GL.glClientActiveTexture(GL.GL_TEXTURE1)
    out.append(("client unit 1", snapshot(GL)))
    GL.glClientActiveTexture(GL.GL_TEXTURE0)
    for bit in ("GL_CLIENT_VERTEX_ARRAY_BIT", "GL_CLIENT_PIXEL_STORE_BIT", "GL_CLIENT_ALL_ATTRIB_BITS"):
        GL.glPushClientAttrib(getattr(GL, bit))
        unbind_and_respecify(GL)
        out.append((f"pushed {bit}, changed", snapshot(GL)))
        GL.glPopClientAttrib()
        out.append((f"popped {bit}", snapshot(GL)))
        set_up(GL, a, b)
    GL.glDeleteBuffers(1, [b])
    out.append(("b deleted", snapshot(GL)))
    # a buffer deleted while its binding is on the stack: the pop binds its name again
    GL.glBindBuffer(GL.GL_ARRAY_BUFFER, a)
    GL.glPushClientAttrib(GL.GL_CLIENT_VERTEX_ARRAY_BIT)
    GL.glBindBuffer(GL.GL_ARRAY_BUFFER, 0)
    GL.glDeleteBuffers(1, [a])
    GL.glPopClientAttrib()
    out.append(("a deleted while pushed", snapshot(GL) | {"is buffer": bool(GL.glIsBuffer(a))}))
    return out


def test_array_queries_and_client_attrib_stack_match_mesa(mesa):
    theirs, ours = answers_on_both(mesa, stages)
    for (stage, want), (_, have) in zip(theirs, ours):
        diff = {q: (have[q], want[q]) for q in want if have[q] != want[q]}
        assert not diff, f"{stage}: softgl, Mesa: {diff}"


@pytest.mark.parametrize("name, value", [("GL_VERTEX_ARRAY_SIZE", 4), ("GL_COLOR_ARRAY_SIZE", 4),
                                         ("GL_SECONDARY_COLOR_ARRAY_SIZE", 3), ("GL_TEXTURE_COORD_ARRAY_SIZE", 4),
                                         ("GL_FOG_COORD_ARRAY_TYPE", E.GL_FLOAT), ("GL_EDGE_FLAG_ARRAY_STRIDE", 0)])
def test_initial_array_state_is_gls(name, value):
    """GL 2.1 tables 6.6-6.8's initial values."""
    gl.create_context(4, 4)
    assert gl.glGetIntegerv(getattr(E, name)) == value
