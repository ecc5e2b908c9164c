"""Display lists: between glNewList and glEndList calls are recorded, glCallList(s) replay
them (GL 2.1 section 5.4). A list is a Python list of ``(call, args)``, appended by
:func:`softgl.gl.dispatch.record`: for a GL entry point by :func:`~softgl.gl.dispatch.glfunc`,
and by the calls that record something else (glVertex, the current attributes, a draw
from client arrays or a client image, copied when the list is compiled)."""
import numpy as np

from . import _enums as E
from .dispatch import glfunc, invalid_enum, invalid_value, invalid_operation


@glfunc(listable=False)
def glGenLists(c, n):
    if n < 0:
        return invalid_value(c)
    if n == 0:
        return 0
    base = max(c.lists, default=0) + 1
    for i in range(base, base + n):
        c.lists[i] = []
    return base


@glfunc(listable=False)
def glNewList(c, index, mode):
    if c.compiling is not None:     # Mesa: whatever the arguments, while a list is compiled
        return invalid_operation(c)
    if index == 0:          # Mesa checks the name before the mode
        return invalid_value(c)
    if mode not in (E.GL_COMPILE, E.GL_COMPILE_AND_EXECUTE):
        return invalid_enum(c)
    c.compiling, c.compile_index, c.compile_mode = [], int(index), mode


@glfunc(listable=False)
def glEndList(c):
    if c.compiling is None:
        return invalid_operation(c)
    c.lists[c.compile_index] = c.compiling
    c.compiling = None


@glfunc(inside_begin=True)
def glCallList(c, index):
    if int(index) == 0:                   # Mesa: list 0 is never a list
        return invalid_value(c)
    _call_list(c, int(index))


def _call_list(c, index):
    calls = c.lists.get(index)
    if not calls or c.call_depth >= 64:   # GL_MAX_LIST_NESTING
        return
    compiling, c.compiling = c.compiling, None
    c.call_depth += 1
    try:
        for fn, args in calls:
            fn(*args)
    finally:
        c.call_depth -= 1
        c.compiling = compiling


CALL_LISTS_DTYPES = {E.GL_BYTE: np.int8, E.GL_UNSIGNED_BYTE: np.uint8, E.GL_SHORT: np.int16,
                     E.GL_UNSIGNED_SHORT: np.uint16, E.GL_INT: np.int32, E.GL_UNSIGNED_INT: np.uint32,
                     E.GL_FLOAT: np.float32}
CALL_LISTS_TYPES = {E.GL_BYTE, E.GL_UNSIGNED_BYTE, E.GL_SHORT, E.GL_UNSIGNED_SHORT, E.GL_INT,
                    E.GL_UNSIGNED_INT, E.GL_FLOAT, E.GL_2_BYTES, E.GL_3_BYTES, E.GL_4_BYTES}


@glfunc(inside_begin=True)
def glCallLists(c, n, type, lists):
    if type not in CALL_LISTS_TYPES:
        return invalid_enum(c)
    if n < 0:
        return invalid_value(c)
    if isinstance(lists, (bytes, bytearray, memoryview)):     # client memory, read as ``type`` says
        dtype = CALL_LISTS_DTYPES.get(type)
        if dtype is None:       # GL_2_BYTES, GL_3_BYTES, GL_4_BYTES: big-endian byte groups
            k = type - E.GL_2_BYTES + 2
            raw = np.frombuffer(bytes(lists)[:len(lists) // k * k], np.uint8).reshape(-1, k).astype(np.int64)
            arr = (raw * (256 ** np.arange(k - 1, -1, -1))).sum(axis=1)
        else:
            arr = np.frombuffer(bytes(lists)[:len(lists) // np.dtype(dtype).itemsize * np.dtype(dtype).itemsize], dtype)
        arr = arr[:n]
    else:
        arr = np.asarray(lists).reshape(-1)[:n]
    for i in arr:
        _call_list(c, c.list_base + int(i))


@glfunc()
def glListBase(c, base):
    c.list_base = int(base)


@glfunc(listable=False)
def glDeleteLists(c, index, n):
    if n < 0:
        return invalid_value(c)
    for i in range(int(index), int(index) + int(n)):
        c.lists.pop(i, None)


@glfunc(listable=False)
def glIsList(c, index):
    return int(index) in c.lists
