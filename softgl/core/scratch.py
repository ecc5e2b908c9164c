"""Reusable per-draw work arrays.

Every draw needs large temporary arrays (clip-space positions, varyings, window
coordinates, bins). Fresh ones each frame cost page faults that show up as several
milliseconds per stage at 1080p, so the pipeline takes them from here: one buffer per
name and thread, grown when a draw needs more and kept for the next draw. A buffer
is valid until the same name is asked for again on the same thread, which the
pipeline does only in its next draw.
"""
import threading

import numpy as np

_local = threading.local()


def array(name, shape, dtype=np.float64, room=0):
    """An uninitialised C-contiguous array of ``shape`` and ``dtype`` from buffer ``name``.

    ``room``: rows after the array's own that a new buffer allocates too, for
    :func:`with_rows` to fill without a copy while the array is still in use. Rows never
    written are never resident: the room costs address space, not memory.
    """
    pool = getattr(_local, "pool", None)
    if pool is None:
        pool = _local.pool = {}
    dtype = np.dtype(dtype)
    count = int(np.prod(shape))
    buf = pool.get(name)
    if buf is None or buf.dtype != dtype or buf.size < count:
        extra = room * (count // shape[0]) if room and shape[0] else 0
        buf = pool[name] = np.empty(max(count + extra, 1), dtype)
    return buf[:count].reshape(shape)


def with_rows(a, rows):
    """``a`` (C-contiguous) with ``rows`` uninitialised rows after its own, which are kept.

    When ``a`` is the start of one of this thread's buffers the result is that buffer's
    memory: no copy where the buffer has room, else a larger buffer that keeps the room
    for the next draw. Any other array is copied into a new one.
    """
    shape = (len(a) + rows,) + a.shape[1:]
    count = int(np.prod(shape))
    address = a.__array_interface__["data"][0]
    pool = getattr(_local, "pool", {})
    for name, buf in pool.items():
        if buf.__array_interface__["data"][0] == address and buf.dtype == a.dtype and a.flags.c_contiguous:
            if buf.size < count:
                grown = pool[name] = np.empty(count, buf.dtype)
                grown[:a.size] = a.reshape(-1)
                buf = grown
            return buf[:count].reshape(shape)
    out = np.empty(shape, a.dtype)
    out[:len(a)] = a
    return out


def release():
    """Free this thread's buffers (they are reallocated by the next draw that needs them)."""
    _local.pool = {}


def nbytes():
    """Bytes held by this thread's buffers."""
    return sum(b.nbytes for b in getattr(_local, "pool", {}).values())
