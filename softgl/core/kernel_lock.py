"""One lock around the launch of parallel kernels, taken only where Numba's threading layer
cannot run two launches at once.

Numba's ``workqueue`` layer aborts the process when two Python threads launch
``parallel=True`` kernels at the same time; ``omp`` and ``tbb`` are thread-safe (Numba's
"threading layer" documentation). Numba picks tbb, then omp, then workqueue, so only a
machine with neither library (or ``NUMBA_THREADING_LAYER=workqueue``) needs the lock;
elsewhere :data:`KERNELS` is a no-op and threads draw concurrently.
"""
import contextlib
import functools
import threading

import numba


def threadsafe_layer():
    """Whether the threading layer Numba will use runs concurrent launches safely."""
    layer = numba.config.THREADING_LAYER
    if layer == "workqueue":
        return False
    if layer in ("tbb", "omp", "safe", "threadsafe"):
        return True
    for pool in ("tbbpool", "omppool"):
        try:
            __import__(f"numba.np.ufunc.{pool}")
            return True
        except ImportError:
            continue
    return False


KERNELS = contextlib.nullcontext() if threadsafe_layer() else threading.RLock()


def serialised(fn):
    """``fn`` run under :data:`KERNELS` (for entry points that launch several kernels)."""
    @functools.wraps(fn)
    def locked(*args, **kwargs):
        with KERNELS:
            return fn(*args, **kwargs)
    return locked
