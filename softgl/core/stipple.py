"""Line and polygon stipple, the way Mesa's draw module and llvmpipe give them (GL 2.1
sections 3.4.2 and 3.6.2), around the rasterizer rather than in it.

Line stipple cuts each window-space segment into the pieces its pattern draws
(:func:`stipple_segments`, as draw_pipe_stipple.c does); polygon stipple puts back the pixels
whose pattern bit is 0 after a fill (:func:`polygon_stipple`), which is exact because the
stipple test discards a fragment before every other fragment operation.
"""
import numpy as np

from . import assembly
from .state import I_CLIP_X0, I_CLIP_Y0, I_CLIP_X1, I_CLIP_Y1


def edges_in_draw_order(tris, eflags):
    """Boundary edges as Mesa's unfilled stage sends them to a stippled line: per triangle the
    edges v2-v0, v0-v1, v1-v2 that are boundary edges, the stipple restarting at the first
    edge after a triangle flagged :data:`softgl.core.assembly.RESTART`. Returns ``(segs (S, 2)
    int32, src (S,) triangle of each, restart (S,) uint8)``."""
    segs, src, restart = [], [], []
    pending = False
    for i in range(len(tris)):
        f = int(eflags[i])
        pending = pending or bool(f & assembly.RESTART)
        for k0, k1 in ((2, 0), (0, 1), (1, 2)):
            if f & (1 << k0):
                segs.append((tris[i, k0], tris[i, k1]))
                src.append(i)
                restart.append(pending)
                pending = False
    return (np.array(segs, np.int32).reshape(-1, 2), np.array(src, np.int64),
            np.array(restart, np.uint8))


def float32_window(p_object, geometry, fb_height):
    """Window x, y of a draw's vertices as Mesa's draw module computes them, in float32, y
    counted from the top of the ``fb_height`` buffer: ``(N, 2) float32``, the positions the
    stipple stage measures (:func:`softgl.core.pipeline.float32_window_fused`: the fused
    vertex transform and viewport, which llvmpipe's line ends and depths measure). Line
    stipple counts whole pixels of a segment's length rounded up, and Mesa subtracts these
    float32 positions in float32: a vertex a hair off a whole pixel (x = 8.00000095 and
    28.0000019 in a 96-pixel glOrtho) makes a length of 20.00000095 that float32 rounds to
    20, not 21, and the pattern along the rest of a strip or polygon moves by one otherwise."""
    from .pipeline import float32_window_fused    # the pipeline imports this module
    return float32_window_fused(p_object, geometry, fb_height)


def stipple_segments(win, var, segs, prov, facing, restart, factor, pattern, lengths_from=None):
    """Cut window-space segments into the pieces GL_LINE_STIPPLE draws, as Mesa's draw module
    does (draw_pipe_stipple.c): a counter that restarts where ``restart`` is 1 steps once per
    pixel of the segment's major-axis length (rounded up), and bit ``(counter // factor) % 16``
    of ``pattern`` says whether that pixel is drawn; each run of drawn pixels becomes a piece.

    A piece runs from ``start / length`` to ``end / length`` of its segment, its end points'
    positions and varyings interpolated linearly in window space; the rasterizer then places
    its first and last pixels as llvmpipe's line set-up does for every line
    (:mod:`softgl.core.line_ends`), as Mesa's draw module hands each piece to it.

    ``lengths_from (N0, 2) float32``, where given, are the window positions of the draw's own
    vertices (rows below N0) to measure the lengths the counter steps by
    (:func:`float32_window`).

    Returns ``(win, var, segs, prov, facing)`` with the pieces' end points appended.
    """
    new_win, new_var, out, out_prov, out_facing = [], [], [], [], []
    n = len(win)
    counter = 0
    for k in range(len(segs)):
        a, b = int(segs[k, 0]), int(segs[k, 1])
        if restart[k]:
            counter = 0
        length = max(abs(win[b, 0] - win[a, 0]), abs(win[b, 1] - win[a, 1]))
        counted = float(np.float32(length))      # Mesa measures in float32
        if lengths_from is not None and a < len(lengths_from) and b < len(lengths_from):
            counted = float(np.max(np.abs(lengths_from[b] - lengths_from[a])))
        steps = int(np.ceil(counted)) if np.isfinite(counted) else 0
        if steps == 0 or length == 0.0:
            continue
        bits = (pattern >> (((counter + np.arange(steps)) // factor) & 15)) & 1
        counter += steps
        # runs of 1 bits: pixel ranges [start, end) along the segment
        edges = np.diff(np.concatenate([[0], bits, [0]]))
        major = 0 if abs(win[b, 0] - win[a, 0]) >= abs(win[b, 1] - win[a, 1]) else 1
        for start, end in zip(np.flatnonzero(edges == 1), np.flatnonzero(edges == -1)):
            t0 = start / length
            t1 = end / length if end < steps else 1.0
            for t in (t0, t1):
                new_win.append(win[a] + t * (win[b] - win[a]))
                new_var.append(var[a] + t * (var[b] - var[a]))
            out.append((n, n + 1))
            n += 2
            out_prov.append(prov[k])
            out_facing.append(facing[k])
    if new_win:
        win = np.concatenate([win, np.array(new_win)])
        var = np.ascontiguousarray(np.concatenate([var, np.array(new_var)]))
    segs = np.array(out, np.int32).reshape(-1, 2)
    return win, var, segs, np.array(out_prov, np.int32), np.array(out_facing, np.uint8)

class _keeping:
    """Around a rasterization: the pixels of ``rect = (x0, y0, x1, y1)`` where ``off (h, w)``
    is True are put back as they were (colour, depth and stencil), as if the fragments there
    had been discarded before any fragment operation."""

    def __init__(self, fb, rect, off):
        self.fb, self.rect, self.off = fb, rect, off

    def __enter__(self):
        x0, y0, x1, y1 = self.rect
        self.saved = None
        if x0 < x1 and y0 < y1 and self.off.any():
            self.saved = [b[y0:y1, x0:x1].copy() for b in (self.fb.color, self.fb.depth, self.fb.stencil)]

    def __exit__(self, *exc):
        if self.saved is None or exc[0] is not None:
            return
        x0, y0, x1, y1 = self.rect
        for buf, old in zip((self.fb.color, self.fb.depth, self.fb.stencil), self.saved):
            region = buf[y0:y1, x0:x1]
            region[self.off] = old[self.off]


def polygon_stipple(fb, mask, istate):
    """GL_POLYGON_STIPPLE around a fill: the fragments at window pixels whose pattern bit is 0
    are discarded, ``mask (32, 32)`` bool, [y % 32, x % 32]; None: no stipple."""
    x0, y0, x1, y1 = (int(istate[i]) for i in (I_CLIP_X0, I_CLIP_Y0, I_CLIP_X1, I_CLIP_Y1))
    if mask is None or mask.all() or x0 >= x1 or y0 >= y1:
        return _keeping(fb, (0, 0, 0, 0), np.zeros((0, 0), bool))
    ys, xs = np.arange(y0, y1) % 32, np.arange(x0, x1) % 32
    return _keeping(fb, (x0, y0, x1, y1), ~mask[ys[:, None], xs[None, :]])
