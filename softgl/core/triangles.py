"""Triangle shading: the fragments of filled triangles (GL 2.1 section 3.5), band by band.

Work is split by horizontal bands of the framebuffer: triangles are binned into the bands
they touch (:mod:`softgl.core.coverage`), and each parallel chunk owns an interleaved set
of bands and walks their triangles in submission order, so GL's primitive order holds
within every pixel and no two threads write one pixel.

Within a band, triangles first mark the pixels they win in a band-sized buffer of
triangle indices (:func:`softgl.core.coverage.cover`), then the marked pixels are shaded
(:func:`_shade`). When the depth test decides alone which fragment a pixel keeps (depth
test and writes on, no stencil, alpha test, blending or colour mask), the depth test runs
while marking and the band is shaded once at its end: one shaded fragment per pixel,
however deep the overdraw. Otherwise each triangle's marks are shaded, through the whole
fragment stage, before the next triangle is marked.

Inputs are the post-clip vertices: ``win (N, 4) float64`` = window x, y, z and 1/w_clip,
and ``var (N, K) float64`` = the varyings (column layout in :mod:`softgl.core.varyings`).
"""
import math
import sys

import numpy as np
from numba import njit, prange, get_num_threads

from . import scratch
from .coverage import (
    SUBPIXEL_BITS, HALF, bin_triangles, cover, cover_band, drawable, edge_functions, edge_steps, llvmpipe_order,
    llvmpipe_planes, llvmpipe_rgba,
    llvmpipe_texcoords, llvmpipe_z, llvmpipe_z_plane, setup_bands, setup_triangle, snap_vertices,
)
from .fragment import final_colour, process_fragment, to_unorm8
from .framebuffer import Buffers
from .gbuffer import NO_TARGET, ID_OBJECT, ID_PRIMITIVE
from .lighting import light_vertex, CM_OFF, NO_PHONG_LIGHTS, PhongLights
from .profile import stage
from .spans import shade_spans, span_shadable
from .state import (
    I_TEX_UNITS, I_VAR_TEX, I_PHONG_SHADING, I_PHONG_COLUMN, I_LOCAL_VIEWER, I_CM_MODE, I_CM_FACES, I_CLIP_X0,
    I_CLIP_Y0, I_CLIP_X1,
    I_CLIP_Y1, I_FLAT, I_TWO_SIDED, I_SEPARATE_SPECULAR, I_DEPTH_TEST, I_DEPTH_WRITE, I_FOG, I_ALPHA_TEST, I_BLEND,
    I_COLOR_MASK, I_LOGIC_OP, I_STENCIL_TEST, I_FRONT_CCW, I_GBUFFER, I_OBJECT, F_COUNT, GB_OFF, GB_ONLY,
)
from .texenv import apply_textures, quad_lods_llvmpipe, NO_LODS
from .texture import U_NEEDS_LOD, Textures
from .varyings import V_FRONT, V_BACK, V_FRONT_SPEC, V_BACK_SPEC, V_FOG, PHONG_POSITION, PHONG_NORMAL, \
    PHONG_MATERIAL, interpolate, vertex_rgba

BAND_HEIGHT = 16
CHUNKS_PER_THREAD = 2   # interleaved band sets per thread; more balances uneven scenes


@njit(cache=True, forceinline=True)
def _persp_weights(ea, eb, ec, inv_area, wa, wb, wc):
    """Perspective-correct barycentrics from the three edge functions at a pixel."""
    pa, pb, pc = ea * inv_area * wa, eb * inv_area * wb, ec * inv_area * wc
    total = pa + pb + pc
    s = 1.0 / total if total != 0.0 else 0.0
    return pa * s, pb * s, pc * s


@njit(cache=True, forceinline=True)
def _write_gbuffer(gb, x, y, var, a, b, c, pa, pb, pc, t, ist):
    """Record the fragment at (x, y) in the G-buffer: its varyings at the perspective-correct
    weights, the draw's object id and the triangle's index among the draw's primitives."""
    cols = gb.columns
    for k in range(cols.shape[0]):
        col = cols[k]
        gb.attrs[y, x, k] = pa * var[a, col] + pb * var[b, col] + pc * var[c, col] if col >= 0 else 0.0
    gb.ids[y, x, ID_OBJECT] = ist[I_OBJECT]
    gb.ids[y, x, ID_PRIMITIVE] = gb.origin[t] if gb.origin.shape[0] else t


# compiled apart, not inlined into _raster_band: the two as one function took LLVM 71 s of a
# first GL program's 128 s on a cold cache (38 s apart); it runs once per band, so the call is free
@njit(cache=True)
def _shade(ylo, x0, x1, y0, y1, ids, win, fix, var, tris, prov, ist, fst, buffers, textures, lighting, deferred, gb):
    """Shade every pixel marked in ``ids`` inside the rectangle, and unmark it.

    A pixel's triangle gives its perspective-correct attributes; with Phong shading
    (``I_PHONG_SHADING``) those include the eye-space position and normal, and the fragment is lit
    by GL's equation (:func:`softgl.core.lighting.light_vertex`) itself. Textures take
    their LOD from the pixel's 2x2 quad (in 3D, from the derivatives of s, t and r). The
    secondary colour is read when ``I_SEPARATE_SPECULAR`` says the varyings carry one
    (separate specular, or glSecondaryColor under GL_COLOR_SUM). Deferred, the depth test
    is already done and the colour sum, fog and store remain; otherwise the fragment runs
    through the whole fragment stage. With ``I_GBUFFER`` the fragments that are kept are
    recorded in the G-buffer ``gb``; with ``GB_ONLY`` and deferred, only recorded.
    """
    color, ui = buffers.color, textures.ui
    cx0 = ist[I_CLIP_X0]
    gmode = ist[I_GBUFFER]
    gb_only = deferred and gmode == GB_ONLY
    front_ccw = ist[I_FRONT_CCW] != 0
    sep = ist[I_SEPARATE_SPECULAR] != 0
    flat = ist[I_FLAT] != 0
    fog = ist[I_FOG] != 0
    n_units, tex_col = ist[I_TEX_UNITS], ist[I_VAR_TEX]
    phong = ist[I_PHONG_SHADING] != 0
    phong_col = ist[I_PHONG_COLUMN]
    local_viewer = ist[I_LOCAL_VIEWER] != 0
    need_lod = False
    for u in range(n_units):
        need_lod = need_lod or ui[u, U_NEEDS_LOD] != 0
    lods = NO_LODS
    sr = sg = sb = 0.0
    last = -1
    a = b = c = pv = col = spec_col = 0
    facing_back = False
    xa = ya = xb = yb = xc = yc = np.int64(0)
    inv_area = wa = wb = wc = 0.0
    za0 = dzdx = dzdy = z_offset = np.float32(0.0)
    t0 = t1 = t2 = 0
    step_xa = step_xb = step_xc = step_ya = step_yb = step_yc = np.int64(0)
    quad = np.int64(-1)
    height = color.shape[0]
    planes = np.empty((1 + 4 * n_units, 3), np.float32)     # llvmpipe's texture coordinate planes
    colour_planes = np.empty((5, 3), np.float32)             # and those of the primary colour
    spec_planes = np.empty((5, 3), np.float32)               # and of the secondary colour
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
                a, b, c, xa, ya, xb, yb, xc, yc, area, ccw = setup_triangle(t, fix, tris)
                inv_area = 1.0 / area
                wa, wb, wc = win[a, 3], win[b, 3], win[c, 3]
                t0, t1, t2 = llvmpipe_order(t, tris, ccw)
                za0, dzdx, dzdy, z_offset = llvmpipe_z_plane(win, t0, t1, t2, height, ist, fst)
                facing_back = ccw != front_ccw
                back = ist[I_TWO_SIDED] != 0 and facing_back
                col = V_BACK if back else V_FRONT
                spec_col = V_BACK_SPEC if back else V_FRONT_SPEC
                pv = prov[t]
                (step_xa, step_xb, step_xc), (step_ya, step_yb, step_yc) = edge_steps(xa, ya, xb, yb, xc, yc)
                quad = -1
                if n_units and not gb_only:
                    llvmpipe_planes(win, var, t0, t1, t2, height, tex_col, planes)
                if not (phong or flat or gb_only):
                    llvmpipe_planes(win, var, t0, t1, t2, height, col, colour_planes)
                    if sep:
                        llvmpipe_planes(win, var, t0, t1, t2, height, spec_col, spec_planes)
            ea, eb, ec = edge_functions((np.int64(x) << SUBPIXEL_BITS) + HALF, (np.int64(y) << SUBPIXEL_BITS) + HALF,
                                xa, ya, xb, yb, xc, yc)
            # float64, as lines and points pass it, so that process_fragment compiles once (exact:
            # it goes back to float32 for the 24-bit depth)
            z = np.float64(llvmpipe_z(za0, dzdx, dzdy, z_offset, x, height - 1 - y))
            pa, pb, pc = _persp_weights(ea, eb, ec, inv_area, wa, wb, wc)
            if gb_only:
                _write_gbuffer(gb, x, y, var, a, b, c, pa, pb, pc, t, ist)
                continue
            if phong:
                r, g, bl, al, sr, sg, sb = _light_fragment(var, a, b, c, (pa, pb, pc), pv, col == V_BACK, phong_col,
                                                           lighting, local_viewer, sep, ist)
            elif flat:
                r, g, bl, al = vertex_rgba(var, pv, col)
                if sep:
                    sr, sg, sb, _ = vertex_rgba(var, pv, spec_col)
            else:
                r, g, bl, al = llvmpipe_rgba(colour_planes, x, height - 1 - y)
                if sep:
                    sr, sg, sb, _ = llvmpipe_rgba(spec_planes, x, height - 1 - y)
            if n_units:
                key = ((np.int64(y) >> 1) << 32) | (np.int64(x) >> 1)
                if need_lod and key != quad:
                    # The quad's reference (upper-left in llvmpipe's y-down rows), right and
                    # lower neighbours, whose differences are the LOD derivatives
                    quad = key
                    qx, qy = x & ~1, (y & ~1) + 1
                    e_a, e_b, e_c = edge_functions((np.int64(qx) << SUBPIXEL_BITS) + HALF,
                                           (np.int64(qy) << SUBPIXEL_BITS) + HALF, xa, ya, xb, yb, xc, yc)
                    w_ref = _persp_weights(e_a, e_b, e_c, inv_area, wa, wb, wc)
                    w_right = _persp_weights(e_a + step_xa, e_b + step_xb, e_c + step_xc, inv_area, wa, wb, wc)
                    w_below = _persp_weights(e_a - step_ya, e_b - step_yb, e_c - step_yc, inv_area, wa, wb, wc)
                    # llvmpipe differences its float32 coordinates there (rows counted down)
                    qrow = height - 1 - qy
                    llvmpipe_texcoords(planes, qx, qrow, n_units, tex_col, ui, tcq[0:1])
                    llvmpipe_texcoords(planes, qx + 1, qrow, n_units, tex_col, ui, tcq[1:2])
                    llvmpipe_texcoords(planes, qx, qrow + 1, n_units, tex_col, ui, tcq[2:3])
                    lods = quad_lods_llvmpipe(tcq, var, a, b, c, w_ref, w_right, w_below, tex_col, n_units,
                                              textures)
                llvmpipe_texcoords(planes, x, height - 1 - y, n_units, tex_col, ui, tc)
                r, g, bl, al = apply_textures(r, g, bl, al, tc, 0, 0, 0, (1.0, 0.0, 0.0), lods, tex_col,
                                              n_units, textures)
            fog_c = pa * var[a, V_FOG] + pb * var[b, V_FOG] + pc * var[c, V_FOG] if fog else 0.0
            if deferred:
                r, g, bl, al = final_colour(r, g, bl, al, sr, sg, sb, fog_c, ist, fst)
                color[y, x, 0] = to_unorm8(r)
                color[y, x, 1] = to_unorm8(g)
                color[y, x, 2] = to_unorm8(bl)
                color[y, x, 3] = to_unorm8(al)
                if gmode:
                    _write_gbuffer(gb, x, y, var, a, b, c, pa, pb, pc, t, ist)
            elif process_fragment(x, y, z, r, g, bl, al, sr, sg, sb, fog_c, ist, fst, color, buffers.depth,
                                  buffers.stencil, facing_back) and gmode:
                _write_gbuffer(gb, x, y, var, a, b, c, pa, pb, pc, t, ist)


@njit(cache=True, forceinline=True)
def _light_fragment(var, a, b, c, w, pv, back, phong_col, lighting, local_viewer, separate, ist):
    """GL's lighting equation at one fragment from its interpolated eye-space position and
    (renormalised) normal; the back face's material and the flipped normal for two-sided
    lighting. Returns ``(r, g, b, a, sr, sg, sb)`` as :func:`light_vertex` does."""
    px, py, pz, _ = interpolate(var, a, b, c, w, phong_col + PHONG_POSITION)
    nx, ny, nz, _ = interpolate(var, a, b, c, w, phong_col + PHONG_NORMAL)
    length = math.sqrt(nx * nx + ny * ny + nz * nz)
    if length > 0.0:
        nx, ny, nz = nx / length, ny / length, nz / length
    if back:
        nx, ny, nz = -nx, -ny, -nz
    vcolor = interpolate(var, a, b, c, w, V_FRONT)
    face = 1 if back else 0
    m = int(var[pv, phong_col + PHONG_MATERIAL])
    cm = ist[I_CM_MODE] if ist[I_CM_FACES] & (2 if back else 1) else CM_OFF
    return light_vertex(px, py, pz, nx, ny, nz, lighting.materials, m, face, vcolor, cm, lighting.lights,
                        lighting.visibility, lighting.scene_ambient, local_viewer, separate)


# How a draw's fragments are shaded (the rasterizer's ``mode``)
SHADE_EACH = 0     # every fragment as its triangle is drawn, through the whole fragment stage
SHADE_ONCE = 1     # the depth test in coverage; each pixel's last winner shaded once per band
DEPTH_ONLY = 2     # the depth test in coverage, and nothing else to do (no colour is written)
LITTLE_ENDIAN = sys.byteorder == "little"  # an RGBA word's first byte is its red
SPAN_SHADING = True     # SHADE_ONCE draws span_shadable allows shaded by shade_spans (off: by _shade, to compare)


def fragment_mode(ist, fst):
    """``SHADE_ONCE`` where a pixel's final colour depends only on the last fragment to pass
    the depth test, so that only that one need be shaded: depth test and writes on, or the
    depth test off (the last fragment drawn wins: most 2D and course programs), nothing
    that reads or keeps the losers (stencil, alpha test, blending, logic op, colour masks, an
    occlusion query's count). ``DEPTH_ONLY`` where, on the same terms, no colour channel is
    written and no G-buffer recorded (a shadow map's pass, a depth pre-pass): the depth test
    and write are the whole fragment stage. Otherwise ``SHADE_EACH``."""
    if not ((ist[I_DEPTH_WRITE] or not ist[I_DEPTH_TEST]) and not ist[I_STENCIL_TEST] and not ist[I_ALPHA_TEST]
            and len(fst) == F_COUNT):
        return SHADE_EACH
    if ist[I_COLOR_MASK] == 0 and ist[I_GBUFFER] == GB_OFF:
        return DEPTH_ONLY
    if not ist[I_BLEND] and ist[I_COLOR_MASK] == 15 and not ist[I_LOGIC_OP]:
        return SHADE_ONCE
    return SHADE_EACH


@njit(cache=True)
def _raster_band(ylo, yhi, first, end, items, ids, win, fix, var, tris, prov, ist, fst, buffers, textures, lighting,
                 mode, gb):
    """Draw triangles ``items[first:end]`` in rows [ylo, yhi), in order.

    The triangles mark the pixels they win in ``ids``, a band-sized buffer of triangle
    indices. With ``SHADE_ONCE`` the band is shaded once at the end, so each pixel is shaded
    once; with ``SHADE_EACH`` each triangle's pixels are shaded as it is drawn; with
    ``DEPTH_ONLY`` coverage's depth test is all.
    """
    j = first
    deferred = mode == SHADE_ONCE
    bx0, bx1, by0, by1 = 1 << 30, -1, 1 << 30, -1
    while j < end:
        x0, x1, y0, y1 = cover(items[j], win, fix, tris, ist, fst, ylo, yhi, buffers.depth, ids, mode != SHADE_EACH)
        j += 1
        if x0 <= x1:
            bx0, bx1, by0, by1 = min(bx0, x0), max(bx1, x1), min(by0, y0), max(by1, y1)
        if bx0 <= bx1 and mode != DEPTH_ONLY and (not deferred or j == end):
            _shade(ylo, bx0, bx1, by0, by1, ids, win, fix, var, tris, prov, ist, fst, buffers, textures, lighting,
                   deferred, gb)
            bx0, bx1, by0, by1 = 1 << 30, -1, 1 << 30, -1


# the band geometry both rasterizer kernels share (inlined into their parallel loops)
@njit(cache=True, inline="always")
def _band_buffer(ist, band_h):
    """A chunk's band-sized buffer of triangle indices, unmarked (-1)."""
    return np.full((band_h, ist[I_CLIP_X1] - ist[I_CLIP_X0]), -1, np.int32)


@njit(cache=True, inline="always")
def _band_rows(ist, band, band_h):
    """The rows [ylo, yhi) of band ``band`` of the clip rectangle."""
    ylo = ist[I_CLIP_Y0] + band * band_h
    return ylo, min(ylo + band_h, ist[I_CLIP_Y1])


@njit(cache=True, parallel=True)
def _raster_triangles(win, fix, var, tris, prov, start, items, ist, fst, buffers, nchunks, band_h, textures, lighting,
                      mode, gb):
    """Each chunk owns an interleaved set of bands and one buffer of triangle indices."""
    nbands = start.shape[0] - 1
    for chunk in prange(nchunks):
        ids = _band_buffer(ist, band_h)
        for band in range(chunk, nbands, nchunks):
            if start[band] < start[band + 1]:
                ylo, yhi = _band_rows(ist, band, band_h)
                _raster_band(ylo, yhi, start[band], start[band + 1], items, ids, win, fix, var, tris, prov, ist, fst,
                             buffers, textures, lighting, mode, gb)


# The span path's own two kernels, not a mode of the two above: a kernel compiles with all it
# calls linked in and optimised again, so one chain for both shaders made a first frame on a cold
# cache compile both (53 s against 34 before the span path); apart, each draw compiles its own


@njit(cache=True)
def _raster_band_spans(ylo, yhi, first, end, items, ids, win, fix, var, tris, ist, fst, depth, textures, color_words):
    """:func:`_raster_band` for the span path (``SHADE_ONCE`` only): the band's triangles mark
    their pixels with the depth test, then :func:`softgl.core.spans.shade_spans` shades them."""
    bx0, bx1, by0, by1 = cover_band(first, end, items, win, fix, tris, ist, fst, ylo, yhi, depth, ids)
    if bx0 <= bx1:
        shade_spans(ylo, bx0, bx1, by0, by1, ids, win, fix, var, tris, ist, fst, color_words, textures)


@njit(cache=True, parallel=True)
def _raster_triangles_spans(win, fix, var, tris, start, items, ist, fst, depth, nchunks, band_h, textures,
                            color_words):
    """:func:`_raster_triangles` for the span path; ``depth`` is the depth plane, ``color_words``
    the colour plane as ``(H, W)`` RGBA words."""
    nbands = start.shape[0] - 1
    for chunk in prange(nchunks):
        ids = _band_buffer(ist, band_h)
        for band in range(chunk, nbands, nchunks):
            if start[band] < start[band + 1]:
                ylo, yhi = _band_rows(ist, band, band_h)
                _raster_band_spans(ylo, yhi, start[band], start[band + 1], items, ids, win, fix, var, tris, ist, fst,
                                   depth, textures, color_words)


def bin_into_bands(win, tris, istate):
    """``(fix, start, items)``: the vertices on the 1/256-pixel grid and the triangles binned, in
    submission order, into the BAND_HEIGHT-row bands of the clip rectangle they touch."""
    cy0, cy1 = istate[I_CLIP_Y0], istate[I_CLIP_Y1]
    with stage("binning"):
        fix = scratch.array("fix", (len(win), 2), np.int64)
        snap_vertices(win, fix)
        bands = scratch.array("bands", (len(tris), 2), np.int32)
        setup_bands(fix, tris, istate, BAND_HEIGHT, bands)
        start, items = bin_triangles(bands, (cy1 - cy0 + BAND_HEIGHT - 1) // BAND_HEIGHT, 4 * get_num_threads())
    return fix, start, items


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
    textures : :class:`softgl.core.texture.Textures`
        (texels, levels, unit_i, unit_f) from :func:`softgl.core.texture.pack_units`.
    lighting : :class:`softgl.core.lighting.PhongLights` (lights, materials, scene_ambient) or None
        For Phong shading (``istate[I_PHONG_SHADING]``): the enabled lights, the material table and
        GL_LIGHT_MODEL_AMBIENT, as :class:`softgl.core.vertex.Lighting` holds them.
    gbuffer : :class:`softgl.core.gbuffer.Target`
        Where ``istate[I_GBUFFER]`` records the kept fragments: the G-buffer's planes, the
        varying column of each channel and each triangle's index among the draw's primitives.
    """
    keep = drawable(win, tris)
    if keep is not None:
        tris, prov = tris[keep], prov[keep]
        if len(gbuffer.origin):
            gbuffer = gbuffer._replace(origin=np.ascontiguousarray(gbuffer.origin[keep]))
    if len(tris) == 0:
        return
    cy0, cy1 = istate[I_CLIP_Y0], istate[I_CLIP_Y1]
    if cy1 <= cy0 or istate[I_CLIP_X1] <= istate[I_CLIP_X0]:
        return
    fix, start, items = bin_into_bands(win, tris, istate)
    mode = fragment_mode(istate, fstate)
    nchunks = CHUNKS_PER_THREAD * get_num_threads()
    with stage("raster"):
        if (mode == SHADE_ONCE and SPAN_SHADING and LITTLE_ENDIAN and fb.color.flags.c_contiguous
                and span_shadable(istate, *textures[2:4])):
            _raster_triangles_spans(win, fix, var, tris, start, items, istate, fstate, fb.depth, nchunks, BAND_HEIGHT,
                                    Textures(*textures), fb.color.view(np.uint32)[..., 0])
        else:
            _raster_triangles(win, fix, var, tris, prov, start, items, istate, fstate,
                              Buffers(fb.color, fb.depth, fb.stencil), nchunks, BAND_HEIGHT, Textures(*textures),
                              NO_PHONG_LIGHTS if lighting is None else PhongLights(*lighting), np.int64(mode), gbuffer)

