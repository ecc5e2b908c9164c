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

Inputs are the post-clip vertices: ``win (N, 4) float64`` = window x, y, z and 1/w_clip,
and ``var (N, K) float64`` = the varyings (column layout in :mod:`softgl.core.state`).
"""
import math

import numpy as np
from numba import njit, prange, get_num_threads

from .fragment import compare, process_fragment, to_unorm8
from .texenv import apply_textures, apply_textures_call, quad_lods, NO_LOD
from .texture import U_NEEDS_LOD
from .state import (
    I_TEX_UNITS, I_VAR_TEX, I_CLIP_X0, I_CLIP_Y0, I_CLIP_X1, I_CLIP_Y1, I_FLAT, I_TWO_SIDED, I_SEPARATE_SPECULAR,
    I_DEPTH_TEST, I_DEPTH_FUNC, I_DEPTH_WRITE, I_FOG, I_ALPHA_TEST, I_BLEND, I_COLOR_MASK, I_STENCIL_TEST, I_OFFSET_FILL, I_CULL, I_FRONT_CCW, F_OFFSET_FACTOR, F_OFFSET_UNITS,
    F_POINT_SIZE, F_LINE_WIDTH, V_FRONT, V_BACK, V_FRONT_SPEC, V_BACK_SPEC, V_FOG, DEPTH_MRD,
)

SUBPIXEL_BITS = 8
SUBPIXEL = 1 << SUBPIXEL_BITS
HALF = SUBPIXEL // 2
BAND_HEIGHT = 16
CHUNKS_PER_THREAD = 2   # interleaved band sets per thread; more balances uneven scenes


@njit(cache=True, inline="always")
def _snap(v):
    return np.int64(math.floor(v * SUBPIXEL + 0.5))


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
        lo = max((min(ya, min(yb, yc)) - HALF + SUBPIXEL - 1) >> SUBPIXEL_BITS, cy0)
        hi = min((max(ya, max(yb, yc)) - HALF) >> SUBPIXEL_BITS, cy1 - 1)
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
def _rgba(var, v, col):
    return var[v, col], var[v, col + 1], var[v, col + 2], var[v, col + 3]


@njit(cache=True, inline="always")
def _rgba3(var, a, b, c, pa, pb, pc, col):
    """Perspective-weighted RGBA from three vertices."""
    return (pa * var[a, col] + pb * var[b, col] + pc * var[c, col],
            pa * var[a, col + 1] + pb * var[b, col + 1] + pc * var[c, col + 1],
            pa * var[a, col + 2] + pb * var[b, col + 2] + pc * var[c, col + 2],
            pa * var[a, col + 3] + pb * var[b, col + 3] + pc * var[c, col + 3])


@njit(cache=True, inline="always")
def _persp_weights(ea, eb, ec, inv_area, wa, wb, wc):
    """Perspective-correct barycentrics from the three edge functions at a pixel."""
    pa, pb, pc = ea * inv_area * wa, eb * inv_area * wb, ec * inv_area * wc
    total = pa + pb + pc
    s = 1.0 / total if total != 0.0 else 0.0
    return pa * s, pb * s, pc * s


@njit(cache=True)
def _raster_triangle(t, win, fix, var, tris, prov, ist, fst, ylo, yhi, color, depth, stencil,
                     texels, levels, ui, uf):
    a, b, c = tris[t, 0], tris[t, 1], tris[t, 2]
    xa, ya, xb, yb, xc, yc = fix[a, 0], fix[a, 1], fix[b, 0], fix[b, 1], fix[c, 0], fix[c, 1]
    area = (xb - xa) * (yc - ya) - (xc - xa) * (yb - ya)
    if area == 0:
        return
    front = (area > 0) == (ist[I_FRONT_CCW] != 0)
    if area < 0:  # make it counter-clockwise so every edge function is >= 0 inside
        b, c = c, b
        xb, yb, xc, yc = xc, yc, xb, yb
        area = -area
    x0 = max((min(xa, min(xb, xc)) - HALF + SUBPIXEL - 1) >> SUBPIXEL_BITS, ist[I_CLIP_X0])
    x1 = min((max(xa, max(xb, xc)) - HALF) >> SUBPIXEL_BITS, ist[I_CLIP_X1] - 1)
    y0 = max((min(ya, min(yb, yc)) - HALF + SUBPIXEL - 1) >> SUBPIXEL_BITS, ylo)
    y1 = min((max(ya, max(yb, yc)) - HALF) >> SUBPIXEL_BITS, yhi - 1)
    if x0 > x1 or y0 > y1:
        return

    # Edge functions E(p) = (q - p0) x (p - p0) for the edges opposite a, b and c, with the
    # tie bias: a centre on an edge counts only for left edges (going down) and bottom edges.
    dxa, dya = xc - xb, yc - yb   # edge b -> c, weight of a
    dxb, dyb = xa - xc, ya - yc   # edge c -> a, weight of b
    dxc, dyc = xb - xa, yb - ya   # edge a -> b, weight of c
    bias_a = 0 if (dya < 0 or (dya == 0 and dxa > 0)) else -1
    bias_b = 0 if (dyb < 0 or (dyb == 0 and dxb > 0)) else -1
    bias_c = 0 if (dyc < 0 or (dyc == 0 and dxc > 0)) else -1
    px0 = (np.int64(x0) << SUBPIXEL_BITS) + HALF
    py0 = (np.int64(y0) << SUBPIXEL_BITS) + HALF
    ea_row = dxa * (py0 - yb) - dya * (px0 - xb)
    eb_row = dxb * (py0 - yc) - dyb * (px0 - xc)
    ec_row = dxc * (py0 - ya) - dyc * (px0 - xa)
    step_xa, step_xb, step_xc = -dya * SUBPIXEL, -dyb * SUBPIXEL, -dyc * SUBPIXEL
    step_ya, step_yb, step_yc = dxa * SUBPIXEL, dxb * SUBPIXEL, dxc * SUBPIXEL
    ea0, eb0, ec0 = ea_row, eb_row, ec_row

    inv_area = 1.0 / area
    za, zb, zc = win[a, 2], win[b, 2], win[c, 2]
    wa, wb, wc = win[a, 3], win[b, 3], win[c, 3]
    z_offset = 0.0
    if ist[I_OFFSET_FILL]:
        # Polygon offset: factor * max(|dz/dx|, |dz/dy|) + units * r
        fx_ab, fy_ab = win[b, 0] - win[a, 0], win[b, 1] - win[a, 1]
        fx_ac, fy_ac = win[c, 0] - win[a, 0], win[c, 1] - win[a, 1]
        fa = fx_ab * fy_ac - fx_ac * fy_ab
        if fa != 0.0:
            dzdx = ((zb - za) * fy_ac - (zc - za) * fy_ab) / fa
            dzdy = ((zc - za) * fx_ab - (zb - za) * fx_ac) / fa
            z_offset = fst[F_OFFSET_FACTOR] * max(abs(dzdx), abs(dzdy))
        z_offset += fst[F_OFFSET_UNITS] * DEPTH_MRD

    back = ist[I_TWO_SIDED] != 0 and not front
    col = V_BACK if back else V_FRONT
    spec_col = V_BACK_SPEC if back else V_FRONT_SPEC
    sep = ist[I_SEPARATE_SPECULAR] != 0
    flat = ist[I_FLAT] != 0
    early_z = ist[I_DEPTH_TEST] != 0 and ist[I_STENCIL_TEST] == 0
    depth_func = ist[I_DEPTH_FUNC]
    pv = prov[t]
    sr = sg = sb = 0.0
    # With no fog, alpha, stencil, blending or masks the fragment stage is a depth and colour store
    simple = (early_z and ist[I_DEPTH_WRITE] != 0 and ist[I_FOG] == 0 and ist[I_ALPHA_TEST] == 0
              and ist[I_BLEND] == 0 and ist[I_COLOR_MASK] == 15 and not sep)
    n_units, tex_col = ist[I_TEX_UNITS], ist[I_VAR_TEX]
    lods = (NO_LOD, NO_LOD, NO_LOD, NO_LOD)
    need_lod = False
    for u in range(n_units):
        need_lod = need_lod or ui[u, U_NEEDS_LOD] != 0

    for y in range(y0, y1 + 1):
        ea = ea_row + bias_a
        eb = eb_row + bias_b
        ec = ec_row + bias_c
        quad = -1
        for x in range(x0, x1 + 1):
            if (ea | eb | ec) >= 0:
                la = (ea - bias_a) * inv_area
                lb = (eb - bias_b) * inv_area
                lc = (ec - bias_c) * inv_area
                z = la * za + lb * zb + lc * zc + z_offset
                if not (early_z and not compare(depth_func, np.float32(min(max(z, 0.0), 1.0)), depth[y, x])):
                    # Perspective-correct barycentrics
                    pa, pb, pc = la * wa, lb * wb, lc * wc
                    s = 1.0 / (pa + pb + pc)
                    pa, pb, pc = pa * s, pb * s, pc * s
                    if flat:
                        r, g, bl, al = _rgba(var, pv, col)
                        if sep:
                            sr, sg, sb, _ = _rgba(var, pv, spec_col)
                    else:
                        r, g, bl, al = _rgba3(var, a, b, c, pa, pb, pc, col)
                        if sep:
                            sr, sg, sb, _ = _rgba3(var, a, b, c, pa, pb, pc, spec_col)
                    if n_units:
                        if need_lod and x >> 1 != quad:
                            # The quad's reference (upper-left in llvmpipe's y-down rows), right and
                            # lower neighbours, whose differences are the LOD derivatives
                            quad = x >> 1
                            qx, qy = x & ~1, (y & ~1) + 1
                            e_a = ea0 + (qx - x0) * step_xa + (qy - y0) * step_ya
                            e_b = eb0 + (qx - x0) * step_xb + (qy - y0) * step_yb
                            e_c = ec0 + (qx - x0) * step_xc + (qy - y0) * step_yc
                            w_ref = _persp_weights(e_a, e_b, e_c, inv_area, wa, wb, wc)
                            w_right = _persp_weights(e_a + step_xa, e_b + step_xb, e_c + step_xc, inv_area, wa, wb, wc)
                            w_below = _persp_weights(e_a - step_ya, e_b - step_yb, e_c - step_yc, inv_area, wa, wb, wc)
                            lods = quad_lods(var, a, b, c, w_ref, w_right, w_below, tex_col, n_units, levels, ui, uf)
                        r, g, bl, al = apply_textures(r, g, bl, al, var, a, b, c, (pa, pb, pc), lods, tex_col,
                                                      n_units, texels, levels, ui, uf)
                    if simple:
                        depth[y, x] = np.float32(min(max(z, 0.0), 1.0))
                        color[y, x, 0] = to_unorm8(r)
                        color[y, x, 1] = to_unorm8(g)
                        color[y, x, 2] = to_unorm8(bl)
                        color[y, x, 3] = to_unorm8(al)
                    else:
                        fog_c = pa * var[a, V_FOG] + pb * var[b, V_FOG] + pc * var[c, V_FOG]
                        process_fragment(x, y, z, r, g, bl, al, sr, sg, sb, fog_c, ist, fst, color, depth, stencil)
            ea += step_xa
            eb += step_xb
            ec += step_xc
        ea_row += step_ya
        eb_row += step_yb
        ec_row += step_yc


@njit(cache=True, parallel=True)
def _raster_triangles(win, fix, var, tris, prov, start, items, ist, fst, color, depth, stencil, nchunks, band_h,
                      texels, levels, ui, uf):
    cy0, cy1 = ist[I_CLIP_Y0], ist[I_CLIP_Y1]
    nbands = start.shape[0] - 1
    for chunk in prange(nchunks):
        for band in range(chunk, nbands, nchunks):
            ylo = cy0 + band * band_h
            yhi = min(ylo + band_h, cy1)
            for j in range(start[band], start[band + 1]):
                _raster_triangle(items[j], win, fix, var, tris, prov, ist, fst, ylo, yhi, color, depth, stencil,
                                 texels, levels, ui, uf)


@njit(cache=True)
def _raster_lines(win, var, segs, prov, facing, ist, fst, color, depth, stencil, texels, levels, ui, uf):
    """Width-w aliased lines: one run of w pixels per column (x-major) or row (y-major).

    Along the major axis a pixel is drawn when its centre lies in [start, end): the
    half-open rule that makes connected strips draw each shared endpoint once.
    """
    cx0, cy0, cx1, cy1 = ist[I_CLIP_X0], ist[I_CLIP_Y0], ist[I_CLIP_X1], ist[I_CLIP_Y1]
    n_units, tex_col = ist[I_TEX_UNITS], ist[I_VAR_TEX]
    width = max(1.0, math.floor(fst[F_LINE_WIDTH] + 0.5))
    sep = ist[I_SEPARATE_SPECULAR] != 0
    flat = ist[I_FLAT] != 0
    sr = sg = sb = 0.0
    for s in range(segs.shape[0]):
        a, b = segs[s, 0], segs[s, 1]
        ax, ay, bx, by = win[a, 0], win[a, 1], win[b, 0], win[b, 1]
        dx, dy = bx - ax, by - ay
        if dx == 0.0 and dy == 0.0:
            continue
        back = ist[I_TWO_SIDED] != 0 and facing[s] == 0
        col = V_BACK if back else V_FRONT
        spec_col = V_BACK_SPEC if back else V_FRONT_SPEC
        x_major = abs(dx) >= abs(dy)
        if x_major:
            u0, u1, du = ax, bx, dx
        else:
            u0, u1, du = ay, by, dy
        lo, hi = (u0, u1) if du > 0 else (u1, u0)
        # only the part of the major axis inside the clip rectangle
        i0 = max(math.ceil(lo - 0.5), cx0 if x_major else cy0)
        i1 = min(math.ceil(hi - 0.5), cx1 if x_major else cy1)
        for i in range(i0, i1):
            t = (i + 0.5 - u0) / du
            v = (ay + t * dy) if x_major else (ax + t * dx)
            j0 = math.ceil(v - width * 0.5 - 0.5)
            # Perspective-correct parameter
            pa, pb = (1.0 - t) * win[a, 3], t * win[b, 3]
            q = pb / (pa + pb)
            z = (1.0 - t) * win[a, 2] + t * win[b, 2]
            if flat:
                r, g, bl, al = _rgba(var, prov[s], col)
                if sep:
                    sr, sg, sb, _ = _rgba(var, prov[s], spec_col)
            else:
                r, g, bl, al = _rgba3(var, a, b, b, 1.0 - q, q, 0.0, col)
                if sep:
                    sr, sg, sb, _ = _rgba3(var, a, b, b, 1.0 - q, q, 0.0, spec_col)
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
def _raster_points(win, var, points, ist, fst, color, depth, stencil, texels, levels, ui, uf):
    """Aliased square points (GL 2.1 section 3.4): a size x size block of pixels centred on
    the pixel holding the vertex for odd sizes, on the nearest pixel corner for even sizes."""
    cx0, cy0, cx1, cy1 = ist[I_CLIP_X0], ist[I_CLIP_Y0], ist[I_CLIP_X1], ist[I_CLIP_Y1]
    size = int(max(1.0, math.floor(fst[F_POINT_SIZE] + 0.5)))
    sep = ist[I_SEPARATE_SPECULAR] != 0
    n_units, tex_col = ist[I_TEX_UNITS], ist[I_VAR_TEX]
    sr = sg = sb = 0.0
    for p in range(points.shape[0]):
        v = points[p]
        px, py = win[v, 0], win[v, 1]
        r, g, b, a = _rgba(var, v, V_FRONT)
        if sep:
            sr, sg, sb, _ = _rgba(var, v, V_FRONT_SPEC)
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
                process_fragment(i, j, win[v, 2], r, g, b, a, sr, sg, sb, var[v, V_FOG], ist, fst,
                                 color, depth, stencil)


def rasterize_triangles(fb, win, var, tris, prov, istate, fstate, textures):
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
    """
    if len(tris) == 0:
        return
    cy0, cy1 = istate[I_CLIP_Y0], istate[I_CLIP_Y1]
    if cy1 <= cy0 or istate[I_CLIP_X1] <= istate[I_CLIP_X0]:
        return
    fix = np.empty((len(win), 2), np.int64)
    _snap_vertices(win, fix)
    bands = np.empty((len(tris), 2), np.int32)
    _setup_bands(fix, tris, istate, BAND_HEIGHT, bands)
    start, items = _bin(bands, (cy1 - cy0 + BAND_HEIGHT - 1) // BAND_HEIGHT, 4 * get_num_threads())
    _raster_triangles(win, fix, var, tris, prov, start, items, istate, fstate,
                      fb.color, fb.depth, fb.stencil, CHUNKS_PER_THREAD * get_num_threads(), BAND_HEIGHT,
                      *textures)


def rasterize_lines(fb, win, var, segs, prov, facing, istate, fstate, textures):
    """Draw aliased line segments ``segs (S, 2) int32`` into ``fb``; see :func:`rasterize_triangles`."""
    if len(segs):
        _raster_lines(win, var, segs, prov, facing, istate, fstate, fb.color, fb.depth, fb.stencil, *textures)


def rasterize_points(fb, win, var, points, istate, fstate, textures):
    """Draw aliased square points ``points (P,) int32`` into ``fb``; see :func:`rasterize_triangles`."""
    if len(points):
        _raster_points(win, var, points, istate, fstate, fb.color, fb.depth, fb.stencil, *textures)
