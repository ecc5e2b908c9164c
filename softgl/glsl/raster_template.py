"""The source of a program's kernels around its generated shader code; not imported itself.

:mod:`softgl.glsl.program` appends this file's text to every generated module, after the
module's ``vertex_shader_range`` and ``fragment_shader`` functions, so that each program
compiles (and caches) its own copies of these drivers with its shaders inlined into them.
Numba caches no kernel that takes a compiled function as an argument, so the drivers
can't be shared.

- :func:`vertex_kernel` runs the vertex shader over the vertices in parallel ranges.
- :func:`raster_kernel` draws triangles band by band in primitive order, as
  :mod:`softgl.core.triangles` does: each triangle marks the pixels it covers
  (:func:`softgl.core.coverage.cover`), then every 2x2 quad with a covered pixel runs the
  fragment shader on its four pixels (the uncovered ones as helpers, for derivatives) and
  the covered, not discarded ones go through GL's per-fragment operations
  (:func:`softgl.core.fragment.process_fragment`).
"""
# ---- template: everything below is appended to a generated module ----
import numpy as np
from numba import njit, prange

from softgl.core.coverage import (cover, setup_triangle, edge_functions, llvmpipe_order, llvmpipe_z_plane,
                                  llvmpipe_z, SUBPIXEL_BITS, HALF)
from softgl.core.fragment import process_fragment
from softgl.core.state import I_CLIP_X0, I_CLIP_X1, I_CLIP_Y0, I_CLIP_Y1, I_FRONT_CCW

VERTEX_RANGE = 2048


@njit(cache=True, parallel=True)
def vertex_kernel(ATTR, U, TX, TL, TUI, TUF, CLIP, VAR):
    n = ATTR.shape[0]
    for k in prange((n + VERTEX_RANGE - 1) // VERTEX_RANGE):
        vertex_shader_range(k * VERTEX_RANGE, min(n, (k + 1) * VERTEX_RANGE), ATTR, U, TX, TL, TUI, TUF, CLIP, VAR)


@njit(cache=True, error_model="numpy")
def _clamp01(v):
    return min(max(v, 0.0), 1.0)


@njit(cache=True, error_model="numpy")
def _shade_band(ylo, yhi, first, end, items, ids, win, fix, var, tris, ist, fst, cover_ist, color, depth, stencil,
                U, TX, TL, TUI, TUF, IN, FC, OUT, covered):
    height = color.shape[0]
    cx0 = ist[I_CLIP_X0]
    front_ccw = ist[I_FRONT_CCW] != 0
    k_var = var.shape[1]
    for j in range(first, end):
        t = items[j]
        x0, x1, y0, y1 = cover(t, win, fix, tris, cover_ist, fst, ylo, yhi, depth, ids, False)
        if x0 > x1:
            continue
        a, b, c, xa, ya, xb, yb, xc, yc, area, ccw = setup_triangle(t, fix, tris)
        inv_area = 1.0 / area
        wa, wb, wc = win[a, 3], win[b, 3], win[c, 3]
        t0, t1, t2 = llvmpipe_order(t, tris, ccw)
        za0, dzdx, dzdy, z_offset = llvmpipe_z_plane(win, t0, t1, t2, height, ist, fst)
        front = ccw == front_ccw
        for qy in range(y0 & ~1, y1 + 1, 2):
            for qx in range(x0 & ~1, x1 + 1, 2):
                # lanes: 0 top left, 1 top right, 2 bottom left, 3 bottom right (GL's y up)
                any_covered = False
                for lane in range(4):
                    px, py = qx + (lane & 1), qy + 1 - (lane >> 1)
                    inside = ylo <= py < yhi and x0 <= px <= x1 and ids[py - ylo, px - cx0] == t
                    covered[lane] = inside
                    any_covered = any_covered or inside
                if not any_covered:
                    continue
                for lane in range(4):
                    px, py = qx + (lane & 1), qy + 1 - (lane >> 1)
                    ea, eb, ec = edge_functions((np.int64(px) << SUBPIXEL_BITS) + HALF,
                                                (np.int64(py) << SUBPIXEL_BITS) + HALF, xa, ya, xb, yb, xc, yc)
                    la, lb, lc = ea * inv_area, eb * inv_area, ec * inv_area
                    pa, pb, pc = la * wa, lb * wb, lc * wc
                    total = pa + pb + pc
                    s = 1.0 / total if total != 0.0 else 0.0
                    pa, pb, pc = pa * s, pb * s, pc * s
                    for k in range(k_var):
                        IN[lane, k] = pa * var[a, k] + pb * var[b, k] + pc * var[c, k]
                    FC[lane, 0] = px + 0.5
                    FC[lane, 1] = py + 0.5
                    FC[lane, 2] = np.float64(llvmpipe_z(za0, dzdx, dzdy, z_offset, px, height - 1 - py))
                    FC[lane, 3] = total
                fragment_shader(IN[0], IN[1], IN[2], IN[3], FC[0], FC[1], FC[2], FC[3], front, U, TX, TL, TUI, TUF,
                                OUT)
                for lane in range(4):
                    if not covered[lane]:
                        continue
                    px, py = qx + (lane & 1), qy + 1 - (lane >> 1)
                    ids[py - ylo, px - cx0] = -1
                    if OUT[lane, 5] == 0.0:
                        continue
                    process_fragment(px, py, _clamp01(OUT[lane, 4]), _clamp01(OUT[lane, 0]), _clamp01(OUT[lane, 1]),
                                     _clamp01(OUT[lane, 2]), _clamp01(OUT[lane, 3]), 0.0, 0.0, 0.0, 0.0, ist, fst,
                                     color, depth, stencil)


@njit(cache=True, parallel=True)
def raster_kernel(win, fix, var, tris, start, items, ist, fst, cover_ist, color, depth, stencil, nchunks, band_h,
                  U, TX, TL, TUI, TUF):
    nbands = start.shape[0] - 1
    for chunk in prange(nchunks):
        ids = np.full((band_h, ist[I_CLIP_X1] - ist[I_CLIP_X0]), -1, np.int32)
        IN = np.zeros((4, max(var.shape[1], 1)), np.float64)
        FC = np.zeros((4, 4), np.float64)
        OUT = np.zeros((4, 6), np.float64)
        covered = np.zeros(4, np.bool_)
        for band in range(chunk, nbands, nchunks):
            if start[band] < start[band + 1]:
                ylo = ist[I_CLIP_Y0] + band * band_h
                yhi = min(ylo + band_h, ist[I_CLIP_Y1])
                _shade_band(ylo, yhi, start[band], start[band + 1], items, ids, win, fix, var, tris, ist, fst,
                            cover_ist, color, depth, stencil, U, TX, TL, TUI, TUF, IN, FC, OUT, covered)
