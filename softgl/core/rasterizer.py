"""Rasterization: triangles, lines and points to fragments (GL 2.1 sections 3.4-3.6).

Triangles are scan-converted with exact integer edge functions on vertices snapped
to 1/256 pixel (as llvmpipe does), pixel centres at half-integers, and a tie rule
under which two triangles sharing an edge cover each pixel on it exactly once:
a pixel centre exactly on an edge belongs to the triangle when that edge is a left
edge or a bottom edge (window y up) — the rule Mesa's llvmpipe follows.

Work is split by horizontal bands of the framebuffer: triangles are binned into
the bands they touch, and each parallel chunk owns an interleaved set of bands and
walks their triangles in submission order, so GL's primitive order holds within
every pixel and no two threads write one pixel.

Within a band, triangles first mark the pixels they win in a band-sized buffer of
triangle indices (:func:`_cover`), then the marked pixels are shaded (:func:`_shade`).
When the depth test decides alone which fragment a pixel keeps (depth test and writes
on, no stencil, alpha test, blending or colour mask), the depth test runs while marking
and the band is shaded once at its end: one shaded fragment per pixel, however deep the
overdraw. Otherwise each triangle's marks are shaded, through the whole fragment
stage, before the next triangle is marked.

Inputs are the post-clip vertices: ``win (N, 4) float64`` = window x, y, z and 1/w_clip,
and ``var (N, K) float64`` = the varyings (column layout in :mod:`softgl.core.varyings`).
"""
import math

import numpy as np
from numba import njit, prange, get_num_threads

from . import scratch
from .profile import stage
from .fragment import compare, final_colour, process_fragment, to_unorm8, z24_depth
from .texenv import apply_textures, apply_textures_call, quad_lods, quad_lods_llvmpipe, NO_LODS
from .texture import U_NEEDS_LOD, U_TARGET, TEX_CUBE
from .lighting import light_vertex, CM_OFF, LIGHT_SIZE, MATERIAL_SIZE
from .line_ends import llvmpipe_line_ends
from .point_pixels import llvmpipe_point_centres, llvmpipe_point_width
from .state import (
    I_TEX_UNITS, I_VAR_TEX, I_PHONG, I_LOCAL_VIEWER, I_CM_MODE, I_CM_FACES, I_CLIP_X0, I_CLIP_Y0, I_CLIP_X1,
    I_CLIP_Y1, I_FLAT, I_TWO_SIDED, I_SEPARATE_SPECULAR,
    I_DEPTH_TEST, I_DEPTH_FUNC, I_DEPTH_WRITE, I_FOG, I_ALPHA_TEST, I_BLEND, I_COLOR_MASK, I_LOGIC_OP, I_POINT_SPRITE,
    I_OFFSET_POINT, I_STENCIL_TEST, I_OFFSET_FILL, I_CULL, I_FRONT_CCW, F_OFFSET_FACTOR, F_OFFSET_UNITS,
    F_POINT_SIZE, F_LINE_WIDTH, F_POINT_SIZE_MIN, F_POINT_SIZE_MAX, F_POINT_ATTENUATION, F_COUNT, DEPTH_MRD,
    I_GBUFFER, I_OBJECT, GB_ONLY, raster_size,
)
from .gbuffer import NO_TARGET, ID_OBJECT, ID_PRIMITIVE
from .varyings import V_FRONT, V_BACK, V_FRONT_SPEC, V_BACK_SPEC, V_FOG, PHONG_POSITION, PHONG_NORMAL, \
    PHONG_MATERIAL, interpolate, vertex_rgba

SUBPIXEL_BITS = 8
SUBPIXEL = 1 << SUBPIXEL_BITS
HALF = SUBPIXEL // 2
BAND_HEIGHT = 16
CHUNKS_PER_THREAD = 2   # interleaved band sets per thread; more balances uneven scenes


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
def _snap_vertices(win, fix):
    """Window x, y on the 1/256-pixel grid, as int64 (guard-band clipping keeps them small)."""
    for i in prange(win.shape[0]):
        fix[i, 0] = _snap(win[i, 0])
        fix[i, 1] = _snap(win[i, 1])


@njit(cache=True, parallel=True)
def _setup_bands(fix, tris, ist, band_h, out):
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
def _bin(bands, nbands, nparts):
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


@njit(cache=True, inline="always")
def _persp_weights(ea, eb, ec, inv_area, wa, wb, wc):
    """Perspective-correct barycentrics from the three edge functions at a pixel."""
    pa, pb, pc = ea * inv_area * wa, eb * inv_area * wb, ec * inv_area * wc
    total = pa + pb + pc
    s = 1.0 / total if total != 0.0 else 0.0
    return pa * s, pb * s, pc * s


@njit(cache=True, inline="always")
def _setup(t, fix, tris):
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


@njit(cache=True, inline="always")
def _edges(px, py, xa, ya, xb, yb, xc, yc):
    """The edge functions opposite a, b and c at the point (px, py) of the 1/256 grid."""
    return ((xc - xb) * (py - yb) - (yc - yb) * (px - xb),
            (xa - xc) * (py - yc) - (ya - yc) * (px - xc),
            (xb - xa) * (py - ya) - (yb - ya) * (px - xa))


@njit(cache=True, inline="always")
def _steps(xa, ya, xb, yb, xc, yc):
    """How the three edge functions change one pixel right, and one pixel up."""
    return ((-(yc - yb) * SUBPIXEL, -(ya - yc) * SUBPIXEL, -(yb - ya) * SUBPIXEL),
            ((xc - xb) * SUBPIXEL, (xa - xc) * SUBPIXEL, (xb - xa) * SUBPIXEL))


@njit(cache=True, inline="always")
def _bias(dx, dy):
    """Tie rule: a centre exactly on an edge counts only for left edges (going down) and bottom edges."""
    return 0 if (dy < 0 or (dy == 0 and dx > 0)) else -1


@njit(cache=True, inline="always")
def _cover(t, win, fix, tris, ist, fst, ylo, yhi, depth, ids, deferred):
    """Find triangle t's pixels in rows [ylo, yhi) and mark each with t in ``ids``.

    In the deferred mode the depth test runs here and the depth is written; otherwise
    pixels that must fail an early depth test are left out and :func:`_shade` runs the
    whole fragment stage. Returns the rectangle of marked pixels (x0, x1, y0, y1),
    empty when x0 > x1.
    """
    cx0 = ist[I_CLIP_X0]
    a, b, c, xa, ya, xb, yb, xc, yc, area, ccw = _setup(t, fix, tris)
    if area == 0:
        return 1, 0, 0, 0
    x0 = max(_first_pixel(min(xa, min(xb, xc))), cx0)
    x1 = min(_last_pixel(max(xa, max(xb, xc))), ist[I_CLIP_X1] - 1)
    y0 = max(_first_pixel(min(ya, min(yb, yc))), ylo)
    y1 = min(_last_pixel(max(ya, max(yb, yc))), yhi - 1)
    if x0 > x1 or y0 > y1:
        return 1, 0, 0, 0
    bias_a, bias_b, bias_c = _bias(xc - xb, yc - yb), _bias(xa - xc, ya - yc), _bias(xb - xa, yb - ya)
    ea_row, eb_row, ec_row = _edges((np.int64(x0) << SUBPIXEL_BITS) + HALF, (np.int64(y0) << SUBPIXEL_BITS) + HALF,
                                    xa, ya, xb, yb, xc, yc)
    (step_xa, step_xb, step_xc), (step_ya, step_yb, step_yc) = _steps(xa, ya, xb, yb, xc, yc)
    early_z = ist[I_DEPTH_TEST] != 0 and ist[I_STENCIL_TEST] == 0
    depth_func = ist[I_DEPTH_FUNC]
    height = depth.shape[0]
    za0 = dzdx = dzdy = z_offset = np.float32(0.0)
    if early_z:
        t0, t1, t2 = _llvmpipe_order(t, tris, ccw)
        za0, dzdx, dzdy, z_offset = _llvmpipe_z_plane(win, t0, t1, t2, height, ist, fst)
    rx0, rx1 = x1 + 1, x0 - 1
    for y in range(y0, y1 + 1):
        ea, eb, ec = ea_row + bias_a, eb_row + bias_b, ec_row + bias_c
        inside = False
        for x in range(x0, x1 + 1):
            if (ea | eb | ec) >= 0:
                inside = True
                mark = True
                if early_z:
                    z = _llvmpipe_z(za0, dzdx, dzdy, z_offset, x, height - 1 - y)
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
@njit(cache=True, inline="always")
def _fma32(a, b, c):
    """float32 fused multiply-add (the float64 product of two float32 values is exact)."""
    return np.float32(np.float64(a) * np.float64(b) + np.float64(c))


@njit(cache=True, inline="always")
def _llvmpipe_planes(win, var, v0, v1, v2, height, col0, planes):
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


@njit(cache=True, inline="always")
def _llvmpipe_order(t, tris, ccw):
    """Triangle t's vertices in llvmpipe's order: counter-clockwise as given, clockwise
    with v0 and v1 swapped."""
    t0, t1, t2 = tris[t, 0], tris[t, 1], tris[t, 2]
    return (t0, t1, t2) if ccw else (t1, t0, t2)


@njit(cache=True, inline="always")
def _llvmpipe_z_plane(win, v0, v1, v2, height, ist, fst):
    """(a0, dzdx, dzdy, z_offset) in float32: the plane of window z for the triangle
    (v0, v1, v2) in llvmpipe's order, as its set-up computes the position's plane
    (lp_state_setup.c calc_coef4: the arithmetic of :func:`_llvmpipe_planes` without 1/w),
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


@njit(cache=True, inline="always")
def _llvmpipe_z(a0, dzdx, dzdy, z_offset, px, py):
    """Window z at pixel index (px, py) (y down) from its float32 plane and polygon offset,
    as llvmpipe's interpolation (lp_bld_interp.c) evaluates it."""
    return _fma32(dzdy, np.float32(py), _fma32(dzdx, np.float32(px), a0)) + z_offset


@njit(cache=True, inline="always")
def _llvmpipe_texcoords(planes, px, py, n_units, col0, ui, tc):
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


@njit(cache=True, inline="always")
def _write_gbuffer(gb, x, y, var, a, b, c, pa, pb, pc, t, ist):
    """Record the fragment at (x, y) in the G-buffer: its varyings at the perspective-correct
    weights, the draw's object id and the triangle's index among the draw's primitives."""
    cols = gb.columns
    for k in range(cols.shape[0]):
        col = cols[k]
        gb.attrs[y, x, k] = pa * var[a, col] + pb * var[b, col] + pc * var[c, col] if col >= 0 else 0.0
    gb.ids[y, x, ID_OBJECT] = ist[I_OBJECT]
    gb.ids[y, x, ID_PRIMITIVE] = gb.origin[t] if gb.origin.shape[0] else t


@njit(cache=True, inline="always")
def _write_gbuffer_point(gb, x, y, var, v, ist):
    """Record a point's fragment: its vertex's varyings, the object id and the vertex's index."""
    cols = gb.columns
    for k in range(cols.shape[0]):
        gb.attrs[y, x, k] = var[v, cols[k]] if cols[k] >= 0 else 0.0
    gb.ids[y, x, ID_OBJECT] = ist[I_OBJECT]
    gb.ids[y, x, ID_PRIMITIVE] = v


@njit(cache=True, inline="always")
def _shade(ylo, x0, x1, y0, y1, ids, win, fix, var, tris, prov, ist, fst, color, depth, stencil,
           texels, levels, ui, uf, lights, materials, scene_ambient, deferred, gb):
    """Shade every pixel marked in ``ids`` inside the rectangle, and unmark it.

    A pixel's triangle gives its perspective-correct attributes; with Phong shading
    (``I_PHONG``) those include the eye-space position and normal, and the fragment is lit
    by GL's equation (:func:`softgl.core.lighting.light_vertex`) itself. Textures take
    their LOD from the pixel's 2x2 quad (in 3D, from the derivatives of s, t and r). The
    secondary colour is read when ``I_SEPARATE_SPECULAR`` says the varyings carry one
    (separate specular, or glSecondaryColor under GL_COLOR_SUM). Deferred, the depth test
    is already done and the colour sum, fog and store remain; otherwise the fragment runs
    through the whole fragment stage. With ``I_GBUFFER`` the fragments that are kept are
    recorded in the G-buffer ``gb``; with ``GB_ONLY`` and deferred, only recorded.
    """
    cx0 = ist[I_CLIP_X0]
    gmode = ist[I_GBUFFER]
    gb_only = deferred and gmode == GB_ONLY
    front_ccw = ist[I_FRONT_CCW] != 0
    sep = ist[I_SEPARATE_SPECULAR] != 0
    flat = ist[I_FLAT] != 0
    fog = ist[I_FOG] != 0
    n_units, tex_col = ist[I_TEX_UNITS], ist[I_VAR_TEX]
    phong = ist[I_PHONG]
    local_viewer = ist[I_LOCAL_VIEWER] != 0
    need_lod = False
    for u in range(n_units):
        need_lod = need_lod or ui[u, U_NEEDS_LOD] != 0
    lods = NO_LODS
    sr = sg = sb = 0.0
    last = -1
    a = b = c = pv = col = spec_col = 0
    xa = ya = xb = yb = xc = yc = np.int64(0)
    inv_area = wa = wb = wc = 0.0
    za0 = dzdx = dzdy = z_offset = np.float32(0.0)
    t0 = t1 = t2 = 0
    step_xa = step_xb = step_xc = step_ya = step_yb = step_yc = np.int64(0)
    quad = np.int64(-1)
    height = color.shape[0]
    planes = np.empty((1 + 4 * n_units, 3), np.float32)     # llvmpipe's texture coordinate planes
    tc = np.zeros((1, tex_col + 4 * n_units), np.float64)    # one fragment's texture coordinates
    tcq = np.zeros((3, tex_col + 4 * n_units), np.float64)   # a quad's, at its LOD's three pixels
    for y in range(y0, y1 + 1):
        for x in range(x0, x1 + 1):
            t = ids[y - ylo, x - cx0]
            if t < 0:
                continue
            ids[y - ylo, x - cx0] = -1
            if t != last:
                last = t
                a, b, c, xa, ya, xb, yb, xc, yc, area, ccw = _setup(t, fix, tris)
                inv_area = 1.0 / area
                wa, wb, wc = win[a, 3], win[b, 3], win[c, 3]
                t0, t1, t2 = _llvmpipe_order(t, tris, ccw)
                za0, dzdx, dzdy, z_offset = _llvmpipe_z_plane(win, t0, t1, t2, height, ist, fst)
                back = ist[I_TWO_SIDED] != 0 and ccw != front_ccw
                col = V_BACK if back else V_FRONT
                spec_col = V_BACK_SPEC if back else V_FRONT_SPEC
                pv = prov[t]
                (step_xa, step_xb, step_xc), (step_ya, step_yb, step_yc) = _steps(xa, ya, xb, yb, xc, yc)
                quad = -1
                if n_units:
                    _llvmpipe_planes(win, var, t0, t1, t2, height, tex_col, planes)
            ea, eb, ec = _edges((np.int64(x) << SUBPIXEL_BITS) + HALF, (np.int64(y) << SUBPIXEL_BITS) + HALF,
                                xa, ya, xb, yb, xc, yc)
            # float64, as lines and points pass it, so that process_fragment compiles once (exact:
            # it goes back to float32 for the 24-bit depth)
            z = np.float64(_llvmpipe_z(za0, dzdx, dzdy, z_offset, x, height - 1 - y))
            pa, pb, pc = _persp_weights(ea, eb, ec, inv_area, wa, wb, wc)
            if gb_only:
                _write_gbuffer(gb, x, y, var, a, b, c, pa, pb, pc, t, ist)
                continue
            if phong:
                r, g, bl, al, sr, sg, sb = _light_fragment(var, a, b, c, (pa, pb, pc), pv, col == V_BACK, phong,
                                                           lights, materials, scene_ambient, local_viewer, sep, ist)
            elif flat:
                r, g, bl, al = vertex_rgba(var, pv, col)
                if sep:
                    sr, sg, sb, _ = vertex_rgba(var, pv, spec_col)
            else:
                r, g, bl, al = interpolate(var, a, b, c, (pa, pb, pc), col)
                if sep:
                    sr, sg, sb, _ = interpolate(var, a, b, c, (pa, pb, pc), spec_col)
            if n_units:
                key = ((np.int64(y) >> 1) << 32) | (np.int64(x) >> 1)
                if need_lod and key != quad:
                    # The quad's reference (upper-left in llvmpipe's y-down rows), right and
                    # lower neighbours, whose differences are the LOD derivatives
                    quad = key
                    qx, qy = x & ~1, (y & ~1) + 1
                    e_a, e_b, e_c = _edges((np.int64(qx) << SUBPIXEL_BITS) + HALF,
                                           (np.int64(qy) << SUBPIXEL_BITS) + HALF, xa, ya, xb, yb, xc, yc)
                    w_ref = _persp_weights(e_a, e_b, e_c, inv_area, wa, wb, wc)
                    w_right = _persp_weights(e_a + step_xa, e_b + step_xb, e_c + step_xc, inv_area, wa, wb, wc)
                    w_below = _persp_weights(e_a - step_ya, e_b - step_yb, e_c - step_yc, inv_area, wa, wb, wc)
                    # llvmpipe differences its float32 coordinates there (rows counted down)
                    qrow = height - 1 - qy
                    _llvmpipe_texcoords(planes, qx, qrow, n_units, tex_col, ui, tcq[0:1])
                    _llvmpipe_texcoords(planes, qx + 1, qrow, n_units, tex_col, ui, tcq[1:2])
                    _llvmpipe_texcoords(planes, qx, qrow + 1, n_units, tex_col, ui, tcq[2:3])
                    lods = quad_lods_llvmpipe(tcq, var, a, b, c, w_ref, w_right, w_below, tex_col, n_units,
                                              levels, ui, uf)
                _llvmpipe_texcoords(planes, x, height - 1 - y, n_units, tex_col, ui, tc)
                r, g, bl, al = apply_textures(r, g, bl, al, tc, 0, 0, 0, (1.0, 0.0, 0.0), lods, tex_col,
                                              n_units, texels, levels, ui, uf)
            fog_c = pa * var[a, V_FOG] + pb * var[b, V_FOG] + pc * var[c, V_FOG] if fog else 0.0
            if deferred:
                r, g, bl, al = final_colour(r, g, bl, al, sr, sg, sb, fog_c, ist, fst)
                color[y, x, 0] = to_unorm8(r)
                color[y, x, 1] = to_unorm8(g)
                color[y, x, 2] = to_unorm8(bl)
                color[y, x, 3] = to_unorm8(al)
                if gmode:
                    _write_gbuffer(gb, x, y, var, a, b, c, pa, pb, pc, t, ist)
            elif process_fragment(x, y, z, r, g, bl, al, sr, sg, sb, fog_c, ist, fst, color, depth, stencil) and gmode:
                _write_gbuffer(gb, x, y, var, a, b, c, pa, pb, pc, t, ist)


@njit(cache=True)
def _light_fragment(var, a, b, c, w, pv, back, phong, lights, materials, scene_ambient, local_viewer, separate,
                    ist):
    """GL's lighting equation at one fragment from its interpolated eye-space position and
    (renormalised) normal; the back face's material and the flipped normal for two-sided
    lighting. Returns ``(r, g, b, a, sr, sg, sb)`` as :func:`light_vertex` does."""
    px, py, pz, _ = interpolate(var, a, b, c, w, phong + PHONG_POSITION)
    nx, ny, nz, _ = interpolate(var, a, b, c, w, phong + PHONG_NORMAL)
    length = math.sqrt(nx * nx + ny * ny + nz * nz)
    if length > 0.0:
        nx, ny, nz = nx / length, ny / length, nz / length
    if back:
        nx, ny, nz = -nx, -ny, -nz
    vcolor = interpolate(var, a, b, c, w, V_FRONT)
    face = 1 if back else 0
    m = int(var[pv, phong + PHONG_MATERIAL])
    cm = ist[I_CM_MODE] if ist[I_CM_FACES] & (2 if back else 1) else CM_OFF
    return light_vertex(px, py, pz, nx, ny, nz, materials[m, face], vcolor, cm, lights, scene_ambient,
                        local_viewer, separate)


def _deferrable(ist):
    """Whether a pixel's final colour depends only on the last fragment to pass the depth test,
    so that only that one need be shaded: depth test and writes on, nothing that reads or
    keeps the losers (stencil, alpha test, blending, logic op, colour masks)."""
    return bool(ist[I_DEPTH_TEST] and ist[I_DEPTH_WRITE] and not ist[I_STENCIL_TEST] and not ist[I_ALPHA_TEST]
                and not ist[I_BLEND] and ist[I_COLOR_MASK] == 15 and not ist[I_LOGIC_OP])


@njit(cache=True)
def _raster_band(ylo, yhi, first, end, items, ids, win, fix, var, tris, prov, ist, fst, color, depth, stencil,
                 texels, levels, ui, uf, lights, materials, scene_ambient, deferred, gb):
    """Draw triangles ``items[first:end]`` in rows [ylo, yhi), in order.

    The triangles mark the pixels they win in ``ids``, a band-sized buffer of triangle
    indices. Deferred, the band is shaded once at the end, so each pixel is shaded once;
    otherwise each triangle's pixels are shaded as it is drawn.
    """
    j = first
    bx0, bx1, by0, by1 = 1 << 30, -1, 1 << 30, -1
    while j < end:
        x0, x1, y0, y1 = _cover(items[j], win, fix, tris, ist, fst, ylo, yhi, depth, ids, deferred)
        j += 1
        if x0 <= x1:
            bx0, bx1, by0, by1 = min(bx0, x0), max(bx1, x1), min(by0, y0), max(by1, y1)
        if bx0 <= bx1 and (not deferred or j == end):
            _shade(ylo, bx0, bx1, by0, by1, ids, win, fix, var, tris, prov, ist, fst, color, depth, stencil,
                   texels, levels, ui, uf, lights, materials, scene_ambient, deferred, gb)
            bx0, bx1, by0, by1 = 1 << 30, -1, 1 << 30, -1


@njit(cache=True, parallel=True)
def _raster_triangles(win, fix, var, tris, prov, start, items, ist, fst, color, depth, stencil, nchunks, band_h,
                      texels, levels, ui, uf, lights, materials, scene_ambient, deferred, gb):
    """Each chunk owns an interleaved set of bands and one buffer of triangle indices."""
    cy0, cy1 = ist[I_CLIP_Y0], ist[I_CLIP_Y1]
    width = ist[I_CLIP_X1] - ist[I_CLIP_X0]
    nbands = start.shape[0] - 1
    for chunk in prange(nchunks):
        ids = np.full((band_h, width), -1, np.int32)
        for band in range(chunk, nbands, nchunks):
            if start[band] < start[band + 1]:
                ylo = cy0 + band * band_h
                _raster_band(ylo, min(ylo + band_h, cy1), start[band], start[band + 1], items, ids, win, fix, var,
                             tris, prov, ist, fst, color, depth, stencil, texels, levels, ui, uf, lights, materials,
                             scene_ambient, deferred, gb)


@njit(cache=True)
def _raster_lines(win, var, segs, prov, facing, x_majors, ist, fst, color, depth, stencil, texels, levels, ui, uf):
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
            z = (1.0 - t) * win[a, 2] + t * win[b, 2]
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
                                 levels, ui, uf)
                r, g, bl, al = apply_textures_call(r, g, bl, al, var, a, b, b, w, lods, tex_col, n_units,
                                              texels, levels, ui, uf)
            for j in range(j0, j0 + int(width)):
                x, y = (i, j) if x_major else (j, i)
                if cx0 <= x < cx1 and cy0 <= y < cy1:
                    process_fragment(x, y, z, r, g, bl, al, sr, sg, sb, fog_c, ist, fst, color, depth, stencil)


@njit(cache=True)
def _raster_points(win, var, points, ist, fst, color, depth, stencil, texels, levels, ui, uf, gb):
    """Aliased square points (GL 2.1 section 3.4): a size x size block of pixels centred on
    the pixel holding the vertex for odd sizes, on the nearest pixel corner for even sizes;
    with ``I_GBUFFER``, the kept fragments recorded in ``gb`` (primitive: the vertex index)."""
    gmode = ist[I_GBUFFER]
    cx0, cy0, cx1, cy1 = ist[I_CLIP_X0], ist[I_CLIP_Y0], ist[I_CLIP_X1], ist[I_CLIP_Y1]
    size = int(max(1.0, math.floor(fst[F_POINT_SIZE] + 0.5)))
    sep = ist[I_SEPARATE_SPECULAR] != 0
    n_units, tex_col = ist[I_TEX_UNITS], ist[I_VAR_TEX]
    sr = sg = sb = 0.0
    for p in range(points.shape[0]):
        v = np.int64(points[p])     # an int64 index, as the lines and triangles pass (int() keeps int32)
        px, py = win[v, 0], win[v, 1]
        r, g, b, a = vertex_rgba(var, v, V_FRONT)
        if sep:
            sr, sg, sb, _ = vertex_rgba(var, v, V_FRONT_SPEC)
        if n_units:
            w = (1.0, 0.0, 0.0)
            lods = quad_lods(var, v, v, v, w, w, w, tex_col, n_units, levels, ui, uf)
            r, g, b, a = apply_textures_call(r, g, b, a, var, v, v, v, w, lods, tex_col, n_units, texels, levels, ui,
                                             uf)
        if size % 2:
            i0 = int(math.floor(px)) - (size - 1) // 2
            j0 = int(math.floor(py)) - (size - 1) // 2
        else:
            i0 = int(math.floor(px + 0.5)) - size // 2
            j0 = int(math.floor(py + 0.5)) - size // 2
        for j in range(max(j0, cy0), min(j0 + size, cy1)):
            for i in range(max(i0, cx0), min(i0 + size, cx1)):
                if process_fragment(i, j, win[v, 2], r, g, b, a, sr, sg, sb, var[v, V_FOG], ist, fst,
                                    color, depth, stencil) and gmode:
                    _write_gbuffer_point(gb, i, j, var, v, ist)


# The kernels scan pixel ranges from window x and y snapped to int64 on the 1/256 grid;
# clipping keeps every vertex of a draw within its guard band (2**16 pixels), but a NaN,
# an infinity or a huge value passed straight here (or left by clipping arithmetic that
# overflowed) would make those ranges undefined. Primitives with such a vertex are dropped.
MAX_WINDOW_COORD = float(1 << 40)


def _drawable(win, prims):
    """``prims`` (P, k) or (P,) vertex indices, True where every vertex has finite window
    coordinates and 1 / w, and x, y within MAX_WINDOW_COORD; None when all are."""
    ok = np.isfinite(win).all(axis=1) & (np.abs(win[:, :2]) <= MAX_WINDOW_COORD).all(axis=1)
    if ok.all():
        return None
    return ok[prims].all(axis=1) if prims.ndim == 2 else ok[prims]


def _sizes_clamped(fstate):
    """``fstate`` with the point size and line width as drawn (:func:`softgl.core.state.raster_size`),
    whoever packed it: the kernels loop over that many pixels."""
    size, width = raster_size(fstate[F_POINT_SIZE]), raster_size(fstate[F_LINE_WIDTH])
    # in place, not a copy: an occlusion query's counts (after F_COUNT) must reach the packer's array
    fstate[F_POINT_SIZE], fstate[F_LINE_WIDTH] = size, width
    return fstate


NO_LIGHTS = np.zeros((0, LIGHT_SIZE))
NO_MATERIALS = np.zeros((1, 2, MATERIAL_SIZE))
NO_AMBIENT = np.zeros(4)


def rasterize_triangles(fb, win, var, tris, prov, istate, fstate, textures, lighting=None, gbuffer=NO_TARGET):
    """Scan-convert filled triangles into ``fb``, culling by ``istate[I_CULL]``.

    Parameters
    ----------
    fb : Framebuffer
    win : (N, 4) float64
        Window x, y, z and 1 / w_clip per vertex.
    var : (N, K) float64
        Varyings per vertex.
    tris : (T, 3) int32
        Vertex indices, any winding; the sign of the window-space area gives the facing.
    prov : (T,) int32
        Provoking vertex of each triangle (flat shading).
    istate, fstate : packed state from :meth:`RasterState.pack`.
    textures : (texels, levels, unit_i, unit_f) from :func:`softgl.core.texture.pack_units`.
    lighting : (lights, materials, scene_ambient) or None
        For Phong shading (``istate[I_PHONG]``): the enabled lights, the material table and
        GL_LIGHT_MODEL_AMBIENT, as :class:`softgl.core.vertex.Lighting` holds them.
    gbuffer : :class:`softgl.core.gbuffer.Target`
        Where ``istate[I_GBUFFER]`` records the kept fragments: the G-buffer's planes, the
        varying column of each channel and each triangle's index among the draw's primitives.
    """
    keep = _drawable(win, tris)
    if keep is not None:
        tris, prov = tris[keep], prov[keep]
        if len(gbuffer.origin):
            gbuffer = gbuffer._replace(origin=np.ascontiguousarray(gbuffer.origin[keep]))
    if len(tris) == 0:
        return
    cy0, cy1 = istate[I_CLIP_Y0], istate[I_CLIP_Y1]
    if cy1 <= cy0 or istate[I_CLIP_X1] <= istate[I_CLIP_X0]:
        return
    with stage("binning"):
        fix = scratch.array("fix", (len(win), 2), np.int64)
        _snap_vertices(win, fix)
        bands = scratch.array("bands", (len(tris), 2), np.int32)
        _setup_bands(fix, tris, istate, BAND_HEIGHT, bands)
        start, items = _bin(bands, (cy1 - cy0 + BAND_HEIGHT - 1) // BAND_HEIGHT, 4 * get_num_threads())
    with stage("raster"):
        _raster_triangles(win, fix, var, tris, prov, start, items, istate, fstate,
                          fb.color, fb.depth, fb.stencil, CHUNKS_PER_THREAD * get_num_threads(), BAND_HEIGHT,
                          *textures, *(lighting or (NO_LIGHTS, NO_MATERIALS, NO_AMBIENT)),
                          _deferrable(istate) and len(fstate) == F_COUNT,   # an occlusion query counts every pass
                          gbuffer)


def rasterize_lines(fb, win, var, segs, prov, facing, istate, fstate, textures):
    """Draw aliased line segments ``segs (S, 2) int32`` into ``fb``; see :func:`rasterize_triangles`.

    Each segment's ends are first moved to where llvmpipe puts them (its approximation of
    the diamond-exit rule, :mod:`softgl.core.line_ends`), then put on the 1/256-pixel grid
    that triangles use, as llvmpipe's line set-up does, so that an end point a rounding
    error past a pixel edge falls on the edge and the tie rule picks the same pixel."""
    keep = _drawable(win, segs)
    if keep is not None:
        segs, prov, facing = segs[keep], prov[keep], facing[keep]
    # a line of zero length in window x, y (float32, as llvmpipe sees it) draws nothing, whatever
    # its width: llvmpipe's line set-up drops it, as after clipping leaves one point of a line
    xy = win[:, :2].astype(np.float32)
    moving = (xy[segs[:, 0]] != xy[segs[:, 1]]).any(axis=1)
    if not moving.all():
        segs, prov, facing = segs[moving], prov[moving], facing[moving]
    fstate = _sizes_clamped(fstate)
    if len(segs):
        win, var, segs, x_major = llvmpipe_line_ends(win, var, segs, fb.color.shape[0])
        win[:, :2] = np.floor(win[:, :2] * SUBPIXEL + 0.5) / SUBPIXEL
        with stage("raster"):
            _raster_lines(win, var, segs, prov, facing, x_major, istate, fstate, fb.color, fb.depth, fb.stencil,
                          *textures)


def point_sizes(var, points, fstate):
    """Each point's derived size with GL_POINT_DISTANCE_ATTENUATION (a, b, c) (GL 1.4 section
    3.4): ``clamp(size / sqrt(a + b d + c d^2), min, max)``, d = |z_eye| as Mesa takes it; None
    when the attenuation is GL's (1, 0, 0) and every point has the one size."""
    a, b, c = fstate[F_POINT_ATTENUATION:F_POINT_ATTENUATION + 3]
    if a == 1.0 and b == 0.0 and c == 0.0:
        return None
    d = var[points, V_FOG]
    with np.errstate(divide="ignore", invalid="ignore"):
        sizes = fstate[F_POINT_SIZE] / np.sqrt(a + b * d + c * d * d)
    sizes = np.nan_to_num(sizes, nan=fstate[F_POINT_SIZE_MAX], posinf=fstate[F_POINT_SIZE_MAX])
    return np.clip(sizes, fstate[F_POINT_SIZE_MIN], fstate[F_POINT_SIZE_MAX])


def rasterize_points(fb, win, var, points, istate, fstate, textures, gbuffer=NO_TARGET):
    """Draw aliased square points ``points (P,) int32`` into ``fb``; see :func:`rasterize_triangles`.

    Each point's pixels are those llvmpipe's point set-up picks (:func:`llvmpipe_point_centres`,
    :func:`llvmpipe_point_width`). Attenuated points (:func:`point_sizes`) are drawn in order,
    each run of points of one drawn size as one kernel call."""
    keep = _drawable(win, points)
    if keep is not None:
        points = points[keep]
    fstate = _sizes_clamped(fstate)
    if not len(points):
        return
    sizes = point_sizes(var, points, fstate)
    if istate[I_POINT_SPRITE] & 1:
        return _rasterize_sprites(fb, win, var, points, istate, fstate, textures, sizes)
    win = llvmpipe_point_centres(win, points, fb.color.shape[0])
    with stage("raster"):
        size = fstate[F_POINT_SIZE]
        # whole pixels as llvmpipe rounds them (1..255); attenuated points in runs of one size
        drawn = llvmpipe_point_width(np.full(len(points), size) if sizes is None else sizes)
        cuts = np.flatnonzero(np.diff(drawn)) + 1
        try:
            for lo, hi in zip(np.r_[0, cuts], np.r_[cuts, len(points)]):
                fstate[F_POINT_SIZE] = drawn[lo]      # in place: an occlusion query's counts follow F_COUNT
                _raster_points(win, var, np.ascontiguousarray(points[lo:hi]), istate, fstate, fb.color, fb.depth,
                               fb.stencil, *textures, gbuffer)
        finally:
            fstate[F_POINT_SIZE] = size


# a sprite's corners in window space, counter-clockwise from the lower left, in units of its size
_SPRITE_CORNERS = np.array([[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]])


def _rasterize_sprites(fb, win, var, points, istate, fstate, textures, sizes):
    """GL_POINT_SPRITE (GL 2.0 section 3.4.1): each point is a window-aligned square of its
    (unrounded) size, drawn as two triangles with the point's attributes; texture units with
    GL_COORD_REPLACE get (s, t) running from 0 to 1 across it, t from the top down with
    GL_POINT_SPRITE_COORD_ORIGIN GL_UPPER_LEFT (GL's default) and from the bottom up with
    GL_LOWER_LEFT. The texture LOD follows from the coordinates, as for any triangle."""
    n = len(points)
    size = np.full(n, fstate[F_POINT_SIZE]) if sizes is None else sizes
    size = np.repeat(np.clip(np.nan_to_num(size, nan=1.0), 1.0, 255.0), 4)
    corners = np.tile(_SPRITE_CORNERS, (n, 1))
    quad_win = np.repeat(win[points], 4, axis=0)
    quad_win[:, :2] += corners * size[:, None]
    quad_var = np.repeat(var[points], 4, axis=0)
    sprite = int(istate[I_POINT_SPRITE])
    s = corners[:, 0] + 0.5
    t = 0.5 - corners[:, 1] if sprite & 32 else corners[:, 1] + 0.5
    for u in range(int(istate[I_TEX_UNITS])):
        if sprite & (2 << u):
            col = int(istate[I_VAR_TEX]) + 4 * u
            quad_var[:, col], quad_var[:, col + 1], quad_var[:, col + 2], quad_var[:, col + 3] = s, t, 0.0, 1.0
    first = 4 * np.arange(n, dtype=np.int32)[:, None]
    tris = (first + np.array([[0, 1, 2], [0, 2, 3]], np.int32).reshape(1, 6)).reshape(-1, 3).astype(np.int32)
    prov = np.repeat(first[:, 0], 2).astype(np.int32)
    # front-facing, never culled, offset as points are, lit by the front colour
    ist = istate.copy()
    ist[I_CULL], ist[I_FRONT_CCW], ist[I_TWO_SIDED] = 0, 1, 0
    ist[I_OFFSET_FILL] = istate[I_OFFSET_POINT]
    ist[I_GBUFFER] = 0          # sprites are not recorded
    rasterize_triangles(fb, quad_win, np.ascontiguousarray(quad_var), tris, prov, ist, fstate, textures)
