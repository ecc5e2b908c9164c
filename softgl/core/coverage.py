"""Triangle set-up, binning and coverage (GL 2.1 section 3.5.1): which pixels a triangle covers.

Triangles are scan-converted with exact integer edge functions on vertices snapped
to 1/256 pixel (as llvmpipe does), pixel centres at half-integers, and a tie rule
under which two triangles sharing an edge cover each pixel on it exactly once:
a pixel centre exactly on an edge belongs to the triangle when that edge is a left
edge or a bottom edge (window y up) — the rule Mesa's llvmpipe follows.

Triangles are binned into the horizontal bands of the framebuffer they touch
(:func:`setup_bands`, :func:`bin_triangles`); :func:`cover` marks a triangle's pixels in
one band. The llvmpipe plane helpers evaluate window z and texture coordinates with
llvmpipe's own float32 arithmetic, where its rounding decides a pixel.
"""
import math

import numpy as np
from numba import njit, prange

from . import scratch
from .fragment import compare, z24_depth
from .texture import U_TARGET, TEX_CUBE
from .state import (
    I_CLIP_X0, I_CLIP_Y0, I_CLIP_X1, I_CLIP_Y1, I_DEPTH_TEST, I_DEPTH_FUNC, I_STENCIL_TEST, I_OFFSET_FILL, I_CULL,
    I_FRONT_CCW, F_OFFSET_FACTOR, F_OFFSET_UNITS, DEPTH_MRD,
)

SUBPIXEL_BITS = 8
SUBPIXEL = 1 << SUBPIXEL_BITS
HALF = SUBPIXEL // 2


@njit(cache=True, inline="always")
def _snap(v):
    return np.int64(math.floor(v * SUBPIXEL + 0.5))


@njit(cache=True, inline="always")
def _first_pixel(v):
    """The first pixel whose centre is at or after the 1/256-grid coordinate v."""
    return (v - HALF + SUBPIXEL - 1) >> SUBPIXEL_BITS


@njit(cache=True, inline="always")
def _last_pixel(v):
    """The last pixel whose centre is at or before the 1/256-grid coordinate v."""
    return (v - HALF) >> SUBPIXEL_BITS


@njit(cache=True, parallel=True)
def snap_vertices(win, fix):
    """Window x, y on the 1/256-pixel grid, as int64 (guard-band clipping keeps them small)."""
    for i in prange(win.shape[0]):
        fix[i, 0] = _snap(win[i, 0])
        fix[i, 1] = _snap(win[i, 1])


@njit(cache=True, parallel=True)
def setup_bands(fix, tris, ist, band_h, out):
    """Per triangle, the first and last band its pixel rows touch, or -1 when it draws
    nothing (zero area on the 1/256 grid, culled, or outside the clip rectangle)."""
    cy0, cy1 = ist[I_CLIP_Y0], ist[I_CLIP_Y1]
    cull, front_ccw = ist[I_CULL], ist[I_FRONT_CCW] != 0
    for t in prange(tris.shape[0]):
        a, b, c = tris[t, 0], tris[t, 1], tris[t, 2]
        xa, ya, xb, yb, xc, yc = fix[a, 0], fix[a, 1], fix[b, 0], fix[b, 1], fix[c, 0], fix[c, 1]
        area = (xb - xa) * (yc - ya) - (xc - xa) * (yb - ya)
        front = (area > 0) == front_ccw
        lo = max(_first_pixel(min(ya, min(yb, yc))), cy0)
        hi = min(_last_pixel(max(ya, max(yb, yc))), cy1 - 1)
        if area == 0 or lo > hi or (cull & 1 and front) or (cull & 2 and not front):
            out[t, 0] = -1
            out[t, 1] = -2
        else:
            out[t, 0] = (lo - cy0) // band_h
            out[t, 1] = (hi - cy0) // band_h


@njit(cache=True, parallel=True)
def bin_triangles(bands, nbands, nparts):
    """Counting sort of triangle indices into bands, keeping submission order in each.

    The triangles are cut into ``nparts`` runs counted and scattered in parallel; within
    a band, run p's triangles come before run p + 1's, so the order is kept.
    """
    n = bands.shape[0]
    per = (n + nparts - 1) // nparts
    counts = np.zeros((nparts, nbands), np.int64)
    for p in prange(nparts):
        for t in range(p * per, min(n, (p + 1) * per)):
            for b in range(bands[t, 0], bands[t, 1] + 1):
                counts[p, b] += 1
    start = np.empty(nbands + 1, np.int64)
    fill = np.empty((nparts, nbands), np.int64)
    total = 0
    for b in range(nbands):
        start[b] = total
        for p in range(nparts):
            fill[p, b] = total
            total += counts[p, b]
    start[nbands] = total
    items = np.empty(total, np.int32)
    for p in prange(nparts):
        for t in range(p * per, min(n, (p + 1) * per)):
            for b in range(bands[t, 0], bands[t, 1] + 1):
                items[fill[p, b]] = t
                fill[p, b] += 1
    return start, items


@njit(cache=True, forceinline=True)
def setup_triangle(t, fix, tris):
    """Triangle t's vertices, counter-clockwise on the 1/256 grid (so every edge function is
    >= 0 inside), its doubled area and whether it was counter-clockwise as given."""
    a, b, c = tris[t, 0], tris[t, 1], tris[t, 2]
    xa, ya, xb, yb, xc, yc = fix[a, 0], fix[a, 1], fix[b, 0], fix[b, 1], fix[c, 0], fix[c, 1]
    area = (xb - xa) * (yc - ya) - (xc - xa) * (yb - ya)
    ccw = area > 0
    if area < 0:
        b, c = c, b
        xb, yb, xc, yc = xc, yc, xb, yb
        area = -area
    return a, b, c, xa, ya, xb, yb, xc, yc, area, ccw


@njit(cache=True, forceinline=True)
def edge_functions(px, py, xa, ya, xb, yb, xc, yc):
    """The edge functions opposite a, b and c at the point (px, py) of the 1/256 grid."""
    return ((xc - xb) * (py - yb) - (yc - yb) * (px - xb),
            (xa - xc) * (py - yc) - (ya - yc) * (px - xc),
            (xb - xa) * (py - ya) - (yb - ya) * (px - xa))


@njit(cache=True, forceinline=True)
def edge_steps(xa, ya, xb, yb, xc, yc):
    """How the three edge functions change one pixel right, and one pixel up."""
    return ((-(yc - yb) * SUBPIXEL, -(ya - yc) * SUBPIXEL, -(yb - ya) * SUBPIXEL),
            ((xc - xb) * SUBPIXEL, (xa - xc) * SUBPIXEL, (xb - xa) * SUBPIXEL))


@njit(cache=True, forceinline=True)
def _bias(dx, dy):
    """Tie rule: a centre exactly on an edge counts only for left edges (going down) and bottom edges."""
    return 0 if (dy < 0 or (dy == 0 and dx > 0)) else -1


@njit(cache=True, inline="always")
def cover(t, win, fix, tris, ist, fst, ylo, yhi, depth, ids, deferred):
    """Find triangle t's pixels in rows [ylo, yhi) and mark each with t in ``ids``.

    In the deferred mode the depth test runs here and the depth is written; otherwise
    pixels that must fail an early depth test are left out and the shading
    (:func:`softgl.core.triangles._shade`) runs the whole fragment stage. Returns the
    rectangle of marked pixels (x0, x1, y0, y1), empty when x0 > x1.
    """
    cx0 = ist[I_CLIP_X0]
    a, b, c, xa, ya, xb, yb, xc, yc, area, ccw = setup_triangle(t, fix, tris)
    if area == 0:
        return 1, 0, 0, 0
    x0 = max(_first_pixel(min(xa, min(xb, xc))), cx0)
    x1 = min(_last_pixel(max(xa, max(xb, xc))), ist[I_CLIP_X1] - 1)
    y0 = max(_first_pixel(min(ya, min(yb, yc))), ylo)
    y1 = min(_last_pixel(max(ya, max(yb, yc))), yhi - 1)
    if x0 > x1 or y0 > y1:
        return 1, 0, 0, 0
    bias_a, bias_b, bias_c = _bias(xc - xb, yc - yb), _bias(xa - xc, ya - yc), _bias(xb - xa, yb - ya)
    ea_row, eb_row, ec_row = edge_functions((np.int64(x0) << SUBPIXEL_BITS) + HALF,
                                            (np.int64(y0) << SUBPIXEL_BITS) + HALF, xa, ya, xb, yb, xc, yc)
    (step_xa, step_xb, step_xc), (step_ya, step_yb, step_yc) = edge_steps(xa, ya, xb, yb, xc, yc)
    early_z = ist[I_DEPTH_TEST] != 0 and ist[I_STENCIL_TEST] == 0
    depth_func = ist[I_DEPTH_FUNC]
    height = depth.shape[0]
    za0 = dzdx = dzdy = z_offset = np.float32(0.0)
    if early_z:
        t0, t1, t2 = llvmpipe_order(t, tris, ccw)
        za0, dzdx, dzdy, z_offset = llvmpipe_z_plane(win, t0, t1, t2, height, ist, fst)
    rx0, rx1 = x1 + 1, x0 - 1
    for y in range(y0, y1 + 1):
        ea, eb, ec = ea_row + bias_a, eb_row + bias_b, ec_row + bias_c
        inside = False
        for x in range(x0, x1 + 1):
            if (ea | eb | ec) >= 0:
                inside = True
                mark = True
                if early_z:
                    z = llvmpipe_z(za0, dzdx, dzdy, z_offset, x, height - 1 - y)
                    zf = z24_depth(min(max(z, 0.0), 1.0))
                    mark = compare(depth_func, zf, depth[y, x])
                    if mark and deferred:
                        depth[y, x] = zf
                if mark:
                    ids[y - ylo, x - cx0] = t
                    rx0, rx1 = min(rx0, x), max(rx1, x)
            elif inside:
                break   # a triangle's row is one run of pixels
            ea += step_xa
            eb += step_xb
            ec += step_xc
        ea_row += step_ya
        eb_row += step_yb
        ec_row += step_yc
    return rx0, rx1, y0, y1


# llvmpipe's texture coordinates (lp_state_setup.c, lp_bld_interp.c). Where a pixel centre
# falls exactly on a texel edge, the side NEAREST picks is decided by float32 rounding, so
# softgl evaluates texture coordinates with llvmpipe's own arithmetic: per triangle, planes
# a0 + dadx * x + dady * y in float32 from the unsnapped float32 vertex positions (y counted
# down from the top of the buffer, origin at pixel (0, 0)'s centre), each attribute first
# multiplied by its vertex's 1/w; per pixel, the plane (fused multiply-adds at the integer
# pixel index) times 1/(the 1/w plane), then s, t, r times 1/q.
@njit(cache=True, forceinline=True)
def _fma32(a, b, c):
    """float32 fused multiply-add (the float64 product of two float32 values is exact)."""
    return np.float32(np.float64(a) * np.float64(b) + np.float64(c))


@njit(cache=True, forceinline=True)
def llvmpipe_planes(win, var, v0, v1, v2, height, col0, planes):
    """Fill ``planes (1 + K, 3) float32`` with (a0, dadx, dady) of 1/w (row 0) and of the K
    varying columns from ``col0`` on, for the triangle (v0, v1, v2) in llvmpipe's order."""
    f32 = np.float32
    half = f32(0.5)
    x0, y0 = f32(win[v0, 0]), f32(height - win[v0, 1])
    x1, y1 = f32(win[v1, 0]), f32(height - win[v1, 1])
    x2, y2 = f32(win[v2, 0]), f32(height - win[v2, 1])
    x0c, y0c = x0 - half, y0 - half
    dx01, dy01, dx20, dy20 = x0 - x1, y0 - y1, x2 - x0, y2 - y0
    ooa = f32(1.0) / (dx01 * dy20 - dy01 * dx20)
    dx01, dy01, dx20, dy20 = dx01 * ooa, dy01 * ooa, dx20 * ooa, dy20 * ooa
    oow0, oow1, oow2 = f32(win[v0, 3]), f32(win[v1, 3]), f32(win[v2, 3])
    for k in range(planes.shape[0]):
        if k == 0:
            a0, a1, a2 = oow0, oow1, oow2
        else:
            col = col0 + k - 1
            a0, a1, a2 = f32(var[v0, col]) * oow0, f32(var[v1, col]) * oow1, f32(var[v2, col]) * oow2
        da01, da20 = a0 - a1, a2 - a0
        dadx = da01 * dy20 - da20 * dy01
        dady = da20 * dx01 - da01 * dx20
        planes[k, 0] = a0 - (dadx * x0c + dady * y0c)
        planes[k, 1] = dadx
        planes[k, 2] = dady


@njit(cache=True, forceinline=True)
def llvmpipe_rgba(planes, px, py):
    """The four varyings of ``planes (5, 3)`` (1/w, then a colour's r, g, b, a times 1/w) at
    pixel index (px, py) (y down), as llvmpipe interpolates colours: like texture coordinates,
    float32 planes times 1/(the 1/w plane). A float64 barycentric blend rounds a few pixels
    of a smooth-shaded triangle to the other side of an 8-bit step."""
    fx, fy = np.float32(px), np.float32(py)
    oow = np.float32(1.0) / _fma32(planes[0, 2], fy, _fma32(planes[0, 1], fx, planes[0, 0]))
    # float64 out, as the other shading paths give the fragment stage its colour
    return (np.float64(_fma32(planes[1, 2], fy, _fma32(planes[1, 1], fx, planes[1, 0])) * oow),
            np.float64(_fma32(planes[2, 2], fy, _fma32(planes[2, 1], fx, planes[2, 0])) * oow),
            np.float64(_fma32(planes[3, 2], fy, _fma32(planes[3, 1], fx, planes[3, 0])) * oow),
            np.float64(_fma32(planes[4, 2], fy, _fma32(planes[4, 1], fx, planes[4, 0])) * oow))


@njit(cache=True, forceinline=True)
def llvmpipe_order(t, tris, ccw):
    """Triangle t's vertices in llvmpipe's order: counter-clockwise as given, clockwise
    with v0 and v1 swapped."""
    t0, t1, t2 = tris[t, 0], tris[t, 1], tris[t, 2]
    return (t0, t1, t2) if ccw else (t1, t0, t2)


@njit(cache=True, forceinline=True)
def llvmpipe_z_plane(win, v0, v1, v2, height, ist, fst):
    """(a0, dzdx, dzdy, z_offset) in float32: the plane of window z for the triangle
    (v0, v1, v2) in llvmpipe's order, as its set-up computes the position's plane
    (lp_state_setup.c calc_coef4: the arithmetic of :func:`llvmpipe_planes` without 1/w),
    and the polygon offset (GL 2.1 section 3.5.5), as lp_do_offset_tri computes it:
    factor * max(|dz/dx|, |dz/dy|) + units * 2 / (2**24 - 1) (llvmpipe's units are twice
    the 24-bit step: measured, and lp_state_setup.c's ``offset_units * mrd * 2``), zero
    unless GL_POLYGON_OFFSET_FILL is on. The offset is added to the interpolated z."""
    f32 = np.float32
    half = f32(0.5)
    x0, y0 = f32(win[v0, 0]), f32(height - win[v0, 1])
    x1, y1 = f32(win[v1, 0]), f32(height - win[v1, 1])
    x2, y2 = f32(win[v2, 0]), f32(height - win[v2, 1])
    z0, z1, z2 = f32(win[v0, 2]), f32(win[v1, 2]), f32(win[v2, 2])
    dx01, dy01, dz01, dx20, dy20, dz20 = x0 - x1, y0 - y1, z0 - z1, x2 - x0, y2 - y0, z2 - z0
    ooa = f32(1.0) / (dx01 * dy20 - dy01 * dx20)
    z_offset = f32(0.0)
    if ist[I_OFFSET_FILL]:
        dzdx_abs = abs((dz20 * dy01 - dy20 * dz01) * ooa)
        dzdy_abs = abs((dx20 * dz01 - dz20 * dx01) * ooa)
        steepest = dzdx_abs if dzdx_abs > dzdy_abs else dzdy_abs
        z_offset = f32(fst[F_OFFSET_UNITS] * DEPTH_MRD * 2.0) + steepest * f32(fst[F_OFFSET_FACTOR])
    dx01, dy01, dx20, dy20 = dx01 * ooa, dy01 * ooa, dx20 * ooa, dy20 * ooa
    dzdx = dz01 * dy20 - dz20 * dy01
    dzdy = dz20 * dx01 - dz01 * dx20
    return z0 - (dzdx * (x0 - half) + dzdy * (y0 - half)), dzdx, dzdy, z_offset


@njit(cache=True, forceinline=True)
def llvmpipe_z(a0, dzdx, dzdy, z_offset, px, py):
    """Window z at pixel index (px, py) (y down) from its float32 plane and polygon offset,
    as llvmpipe's interpolation (lp_bld_interp.c) evaluates it."""
    return _fma32(dzdy, np.float32(py), _fma32(dzdx, np.float32(px), a0)) + z_offset


@njit(cache=True, forceinline=True)
def llvmpipe_texcoords(planes, px, py, n_units, col0, ui, tc):
    """Write each unit's (s, t, r, q) at pixel index (px, py) (y down) into row 0 of ``tc``
    from column ``col0`` on, projected by q (except cube maps) so that q is 1."""
    fx, fy = np.float32(px), np.float32(py)
    w = _fma32(planes[0, 2], fy, _fma32(planes[0, 1], fx, planes[0, 0]))
    oow = np.float32(1.0) / w
    for u in range(n_units):
        k, col = 1 + 4 * u, col0 + 4 * u
        s = _fma32(planes[k, 2], fy, _fma32(planes[k, 1], fx, planes[k, 0])) * oow
        t = _fma32(planes[k + 1, 2], fy, _fma32(planes[k + 1, 1], fx, planes[k + 1, 0])) * oow
        r = _fma32(planes[k + 2, 2], fy, _fma32(planes[k + 2, 1], fx, planes[k + 2, 0])) * oow
        q = _fma32(planes[k + 3, 2], fy, _fma32(planes[k + 3, 1], fx, planes[k + 3, 0])) * oow
        if ui[u, U_TARGET] != TEX_CUBE and q != np.float32(1.0):
            inv_q = np.float32(1.0) / q if q != np.float32(0.0) else np.float32(0.0)
            s, t, r, q = s * inv_q, t * inv_q, r * inv_q, np.float32(1.0)
        tc[0, col], tc[0, col + 1], tc[0, col + 2], tc[0, col + 3] = s, t, r, q


# The kernels scan pixel ranges from window x and y snapped to int64 on the 1/256 grid;
# clipping keeps every vertex of a draw within its guard band (2**16 pixels), but a NaN,
# an infinity or a huge value passed straight here (or left by clipping arithmetic that
# overflowed) would make those ranges undefined. Primitives with such a vertex are dropped.
MAX_WINDOW_COORD = float(1 << 40)


@njit(cache=True, parallel=True)
def _drawable_vertices(win, ok):
    """``ok[i]``: vertex i's window coordinates and 1 / w are finite and x, y within
    MAX_WINDOW_COORD. Returns how many are not."""
    bad = 0
    for i in prange(win.shape[0]):
        x, y = win[i, 0], win[i, 1]
        good = (abs(x) <= MAX_WINDOW_COORD and abs(y) <= MAX_WINDOW_COORD and np.isfinite(win[i, 2])
                and np.isfinite(win[i, 3]))       # NaN fails the comparisons
        ok[i] = good
        if not good:
            bad += 1
    return bad


def drawable(win, prims):
    """``prims`` (P, k) or (P,) vertex indices, True where every vertex has finite window
    coordinates and 1 / w, and x, y within MAX_WINDOW_COORD; None when all are."""
    ok = scratch.array("drawable", (len(win),), np.bool_)
    if _drawable_vertices(np.ascontiguousarray(win, np.float64), ok) == 0:
        return None
    return ok[prims].all(axis=1) if prims.ndim == 2 else ok[prims]


@njit(cache=True)
def cover_band(first, end, items, win, fix, tris, ist, fst, ylo, yhi, depth, ids):
    """:func:`cover` with the depth test for triangles ``items[first:end]`` in rows [ylo, yhi),
    each marking the pixels it wins in ``ids``: the rectangle ``(x0, x1, y0, y1)`` they cover
    (x0 > x1 where none covers any pixel), int64 throughout (literals would make its callers
    compile again for other integer types)."""
    none, big = np.int64(-1), np.int64(1 << 30)
    bx0, bx1, by0, by1 = big, none, big, none
    for j in range(first, end):
        x0, x1, y0, y1 = cover(items[j], win, fix, tris, ist, fst, ylo, yhi, depth, ids, True)
        if x0 <= x1:
            bx0, bx1, by0, by1 = min(bx0, x0), max(bx1, x1), min(by0, y0), max(by1, y1)
    return bx0, bx1, by0, by1
