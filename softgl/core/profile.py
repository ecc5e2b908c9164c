"""Wall time per pipeline stage, summed over draws, for ``softgl bench`` and the curious.

The stages are the pipeline's kernels as they run: ``vertex`` (transform, lighting,
texture coordinates), ``clipping`` (assembly, clipping, the viewport transform),
``binning`` (snapping, triangle setup and sorting into screen tiles) and
``raster`` (scan conversion with the fragment stage fused in: a fragment is
textured, fogged, tested and written where it is found, so the two have one clock).
Everything else in a frame — the GL calls themselves, clears, readback — is the
caller's ``frame - sum(stages)``.

Timing costs two ``perf_counter`` calls per stage per draw and is always on.
"""
import time
from contextlib import contextmanager

STAGES = ("vertex", "clipping", "binning", "raster")

_totals = dict.fromkeys(STAGES, 0.0)
_triangles = [0]


@contextmanager
def stage(name):
    """Add the wall time of the ``with`` block to stage ``name``."""
    t = time.perf_counter()
    try:
        yield
    finally:
        _totals[name] += time.perf_counter() - t


def reset():
    """Zero every stage's total and the triangle count."""
    for k in _totals:
        _totals[k] = 0.0
    _triangles[0] = 0


def count_triangles(n):
    """Add ``n`` assembled triangles to the count."""
    _triangles[0] += n


def triangles():
    """Triangles assembled since the last :func:`reset` (before clipping and culling)."""
    return _triangles[0]


def totals():
    """Seconds per stage since the last :func:`reset`, as a new dict."""
    return dict(_totals)
