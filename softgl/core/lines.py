"""Lines: aliased line segments to fragments (GL 2.1 section 3.5), as llvmpipe draws them.

Inputs are the post-clip vertices, as :mod:`softgl.core.triangles` takes them.
"""
import math

import numpy as np
from numba import njit

from .coverage import SUBPIXEL, SUBPIXEL_BITS, HALF, drawable, llvmpipe_z
from .fragment import process_fragment
from .framebuffer import Buffers
from .line_ends import llvmpipe_line_ends, llvmpipe_line_z_planes
from .profile import stage
from .state import (
    I_CLIP_X0, I_CLIP_Y0, I_CLIP_X1, I_CLIP_Y1, I_TEX_UNITS, I_VAR_TEX, I_SEPARATE_SPECULAR, I_FLAT, I_TWO_SIDED,
    F_LINE_WIDTH, sizes_as_drawn,
)
from .texenv import apply_textures_call, quad_lods
from .texture import Textures
from .varyings import V_FRONT, V_BACK, V_FRONT_SPEC, V_BACK_SPEC, V_FOG, interpolate, vertex_rgba


@njit(cache=True)
def _raster_lines(win, var, segs, prov, facing, x_majors, z_planes, ist, fst, buffers, textures):
    """Width-w aliased lines: one run of w pixels per column (x-major) or row (y-major, where
    ``x_majors[s]`` is 0), as llvmpipe draws a line: a parallelogram w pixels across.

    Along the major axis a pixel is drawn when its centre lies in [start, end): the
    half-open rule that makes connected strips draw each shared endpoint once. Across it,
    a centre exactly on one of the parallelogram's long edges is drawn for the edge that
    llvmpipe's fill rule takes (see the run's set-up below), decided on the 1/256 grid.
    """
    cx0, cy0, cx1, cy1 = ist[I_CLIP_X0], ist[I_CLIP_Y0], ist[I_CLIP_X1], ist[I_CLIP_Y1]
    n_units, tex_col = ist[I_TEX_UNITS], ist[I_VAR_TEX]
    width = max(1.0, math.floor(fst[F_LINE_WIDTH] + 0.5))
    sep = ist[I_SEPARATE_SPECULAR] != 0
    flat = ist[I_FLAT] != 0
    sr = sg = sb = 0.0
    for s in range(segs.shape[0]):
        a, b = np.int64(segs[s, 0]), np.int64(segs[s, 1])   # int64 indices, as triangles and points pass
        ax, ay, bx, by = win[a, 0], win[a, 1], win[b, 0], win[b, 1]
        dx, dy = bx - ax, by - ay
        if dx == 0.0 and dy == 0.0:
            continue
        back = ist[I_TWO_SIDED] != 0 and facing[s] == 0
        col = V_BACK if back else V_FRONT
        spec_col = V_BACK_SPEC if back else V_FRONT_SPEC
        x_major = x_majors[s] != 0
        if x_major:
            u0, u1, du = ax, bx, dx
        else:
            u0, u1, du = ay, by, dy
        lo, hi = (u0, u1) if du > 0 else (u1, u0)
        # only the part of the major axis inside the clip rectangle
        i0 = max(math.ceil(lo - 0.5), cx0 if x_major else cy0)
        i1 = min(math.ceil(hi - 0.5), cx1 if x_major else cy1)
        # the run across the line, exactly on the 1/256 grid: centres c with
        # -w/2 <= c - v < w/2, or -w/2 < c - v <= w/2 for an x-major line rising to the right,
        # whose upper edge llvmpipe's fill rule takes (its edges' dcdx < 0)
        pu, pv = np.int64(u0 * SUBPIXEL), np.int64((ay if x_major else ax) * SUBPIXEL)
        span = np.int64(du * SUBPIXEL)
        rise = np.int64(((by - ay) if x_major else (bx - ax)) * SUBPIXEL)
        if span < 0:
            span, rise = -span, -rise
        upper = x_major and rise > 0
        half_w = np.int64(width) * HALF * span
        step = SUBPIXEL * span
        for i in range(i0, i1):
            t = (i + 0.5 - u0) / du
            n = ((np.int64(i) << SUBPIXEL_BITS) + HALF - pu) * rise + (pv - HALF) * span - half_w
            j0 = n // step + 1 if upper else -((-n) // step)
            # Perspective-correct parameter
            pa, pb = (1.0 - t) * win[a, 3], t * win[b, 3]
            q = pb / (pa + pb)
            # llvmpipe's float32 z plane of the original segment, along the major axis only
            z = np.float64(llvmpipe_z(z_planes[s, 0], z_planes[s, 1], z_planes[s, 2], np.float32(0.0),
                                      i if x_major else 0, 0 if x_major else buffers.color.shape[0] - 1 - i))
            if flat:
                r, g, bl, al = vertex_rgba(var, prov[s], col)
                if sep:
                    sr, sg, sb, _ = vertex_rgba(var, prov[s], spec_col)
            else:
                r, g, bl, al = interpolate(var, a, b, b, (1.0 - q, q, 0.0), col)
                if sep:
                    sr, sg, sb, _ = interpolate(var, a, b, b, (1.0 - q, q, 0.0), spec_col)
            fog_c = (1.0 - q) * var[a, V_FOG] + q * var[b, V_FOG]
            if n_units:
                # derivatives along the major axis only, as across a one-pixel-wide quad
                t1 = (i + 1.5 - u0) / du
                pa1, pb1 = (1.0 - t1) * win[a, 3], t1 * win[b, 3]
                q1 = pb1 / (pa1 + pb1)
                w = (1.0 - q, q, 0.0)
                w1 = (1.0 - q1, q1, 0.0)
                lods = quad_lods(var, a, b, b, w, w1 if x_major else w, w if x_major else w1, tex_col, n_units,
                                 textures)
                r, g, bl, al = apply_textures_call(r, g, bl, al, var, a, b, b, w, lods, tex_col, n_units, textures)
            for j in range(j0, j0 + int(width)):
                x, y = (i, j) if x_major else (j, i)
                if cx0 <= x < cx1 and cy0 <= y < cy1:
                    process_fragment(x, y, z, r, g, bl, al, sr, sg, sb, fog_c, ist, fst, buffers.color,
                                     buffers.depth, buffers.stencil)


def rasterize_lines(fb, win, var, segs, prov, facing, istate, fstate, textures):
    """Draw aliased line segments ``segs (S, 2) int32`` into ``fb``; the other parameters are
    :func:`softgl.core.triangles.rasterize_triangles`'s.

    Each segment's ends are first moved to where llvmpipe puts them (its approximation of
    the diamond-exit rule, :mod:`softgl.core.line_ends`), then put on the 1/256-pixel grid
    that triangles use, as llvmpipe's line set-up does, so that an end point a rounding
    error past a pixel edge falls on the edge and the tie rule picks the same pixel."""
    keep = drawable(win, segs)
    if keep is not None:
        segs, prov, facing = segs[keep], prov[keep], facing[keep]
    # a line of zero length in window x, y (float32, as llvmpipe sees it) draws nothing, whatever
    # its width: llvmpipe's line set-up drops it, as after clipping leaves one point of a line
    xy = win[:, :2].astype(np.float32)
    moving = (xy[segs[:, 0]] != xy[segs[:, 1]]).any(axis=1)
    if not moving.all():
        segs, prov, facing = segs[moving], prov[moving], facing[moving]
    fstate = sizes_as_drawn(fstate)
    if len(segs):
        z_planes = llvmpipe_line_z_planes(win, segs, fb.color.shape[0])
        win, var, segs, x_major = llvmpipe_line_ends(win, var, segs, fb.color.shape[0])
        win[:, :2] = np.floor(win[:, :2] * SUBPIXEL + 0.5) / SUBPIXEL
        with stage("raster"):
            _raster_lines(win, var, segs, prov, facing, x_major, z_planes, istate, fstate,
                          Buffers(fb.color, fb.depth, fb.stencil), Textures(*textures))

