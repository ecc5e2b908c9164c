"""Span shading: a band's marked pixels shaded many at a time, in lanes LLVM vectorises.

The scalar fragment loop (:func:`softgl.core.triangles._shade`) handles every draw. The
draws most programs make take this path instead: the depth test decides alone which
fragment a pixel keeps (``SHADE_ONCE``), colours are smooth-shaded (not flat, not Phong),
there is no secondary colour and no G-buffer, and at most unit 0 textures, a 2D texture
under MODULATE or REPLACE (of any base format), REPEAT or CLAMP_TO_EDGE on both axes, without anisotropy, whose
minification and magnification filters are both LINEAR-kind or both NEAREST-kind
(:func:`span_shadable`).

A row's marked pixels are gathered, up to ``LANES`` at a time, whatever triangle each
belongs to; each triangle's set-up (its llvmpipe planes, edge functions and fog) is made
once per band into a small direct-mapped table. Each stage is then a loop over the lanes,
reading and writing lane arrays at unit stride, that LLVM turns into vector instructions:
the interpolation of 1/w, the colour and the texture coordinates; the quad's level of
detail; the texel addresses and the bilinear blend; the texture environment, fog and the
8-bit conversion. Loads through an index (a triangle's record, a texel) and the stores to
the framebuffer are loops of their own, scalar: LLVM cannot vectorise a loop that mixes
them with stores, not knowing that the arrays do not overlap.

The arithmetic is :func:`softgl.core.triangles._shade`'s, operation for operation, so the
two paths give the same pixels (``tests/core/test_spans.py`` compares them); the kernels
are compiled with NumPy's error model so that a division is a division, not a branch that
raises on zero.
"""
import math

import numpy as np
from numba import njit

from .coverage import (
    HALF, edge_functions, edge_steps, llvmpipe_order, llvmpipe_planes, setup_triangle, _fma32,
)
from .fragment import fog_factor, to_unorm8, _clamp01
from .state import (
    I_CLIP_X0, I_FLAT, I_FOG, I_FRONT_CCW, I_GBUFFER, I_PHONG_SHADING, I_SEPARATE_SPECULAR, I_TEX_UNITS, I_TWO_SIDED,
    I_VAR_TEX, F_FOG_R, F_FOG_START, F_FOG_END, F_FOG_DENSITY, FOG_OFF, GB_OFF,
)
from .texture import (
    LINEAR, LINEAR_MIPMAP_LINEAR, LINEAR_MIPMAP_NEAREST, NEAREST, NEAREST_MIPMAP_LINEAR, NEAREST_MIPMAP_NEAREST,
    SHORTCUT_MODULATE, SHORTCUT_MODULATE_RGB, SHORTCUT_REPLACE, SHORTCUT_REPLACE_RGB, TEX_2D, U_DEPTH, U_ENABLED,
    U_LAST_LEVEL, U_LEVEL_ROW, U_MAG_FILTER, U_MIN_FILTER, U_NEEDS_LOD, U_SHORTCUT, U_TARGET, U_WRAP_S, U_WRAP_T,
    UF_LOD_BIAS, UF_MAX_ANISOTROPY, UF_MAX_LOD, UF_MIN_LOD, WRAP_CLAMP_TO_EDGE, WRAP_REPEAT,
)
from .varyings import V_BACK, V_FOG, V_FRONT

LANES = 64          # pixels shaded together
TABLE = 512         # triangle records per band (direct-mapped by triangle index)
INV255 = 1.0 / 255.0

# A triangle's record. Planes (float32, as llvmpipe_planes makes them): 1/w, the colour's
# r, g, b, a, and unit 0's s, t, q, each (a0, dadx, dady)
P_OOW, P_R, P_G, P_B, P_A, P_S, P_T, P_Q, P_COUNT = range(9)
# integer edge functions a, b, c at pixel (0, 0)'s centre and their steps along x and y
E_A, E_B, E_C, E_STEP_X, E_STEP_Y = 0, 1, 2, 3, 6
E_COUNT = 9
# float64: 1 / doubled area, 1 / w and the fog distance at the three (counter-clockwise) vertices
D_INV_AREA, D_WA, D_WB, D_WC, D_FA, D_FB, D_FC, D_COUNT = range(8)

# float32 lane rows: the gathered planes, then texture coordinates at the pixel and its quad
(F_S, F_T, F_DSDX, F_DTDX, F_DSDY, F_DTDY) = range(P_COUNT * 3, P_COUNT * 3 + 6)
F_ROWS = P_COUNT * 3 + 6
# float64 lane rows
(L_R, L_G, L_B, L_A, L_FOG, L_EA, L_EB, L_EC, L_INV_AREA, L_WA, L_WB, L_WC, L_FA, L_FB, L_FC, L_RHO, L_MANT, L_LAMBDA,
 L_FRAC, L_TR, L_TG, L_TB, L_TA, L_UR, L_UG, L_UB, L_UA, L_WS, L_WT, L_KEEP) = range(30)
L_ROWS = 30
# int64 lane rows: pixel x, record slot, exponent, levels, the texels' addresses and words
(I_X, I_SLOT, I_EXP, I_D1, I_D2, I_K00, I_K10, I_K01, I_K11, I_V00, I_V10, I_V01, I_V11, I_RGBA) = range(14)
I_ROWS = 14

_LINEAR_KIND = (LINEAR, LINEAR_MIPMAP_NEAREST, LINEAR_MIPMAP_LINEAR)
_NEAREST_KIND = (NEAREST, NEAREST_MIPMAP_NEAREST, NEAREST_MIPMAP_LINEAR)


def span_shadable(ist, ui, uf):
    """Whether a ``SHADE_ONCE`` draw's fragments can take the span path (see the module's docstring)."""
    if ist[I_FLAT] or ist[I_PHONG_SHADING] or ist[I_SEPARATE_SPECULAR] or ist[I_GBUFFER] != GB_OFF:
        return False
    n_units = ist[I_TEX_UNITS]
    if n_units == 0:
        return True
    if n_units != 1 or not ui[0, U_ENABLED] or ui[0, U_TARGET] != TEX_2D or uf[0, UF_MAX_ANISOTROPY] > 1.0:
        return False
    if ui[0, U_DEPTH]:
        return False
    if ui[0, U_SHORTCUT] not in (SHORTCUT_MODULATE, SHORTCUT_REPLACE, SHORTCUT_MODULATE_RGB, SHORTCUT_REPLACE_RGB):
        return False
    if ui[0, U_WRAP_S] not in (WRAP_REPEAT, WRAP_CLAMP_TO_EDGE) or ui[0, U_WRAP_T] not in (WRAP_REPEAT,
                                                                                           WRAP_CLAMP_TO_EDGE):
        return False
    mag, mn = ui[0, U_MAG_FILTER], ui[0, U_MIN_FILTER]
    return (mag == LINEAR and mn in _LINEAR_KIND) or (mag == NEAREST and mn in _NEAREST_KIND)


@njit(cache=True, forceinline=True)
def _record(slot, t, win, fix, var, tris, ist, height, rp, re, rd, tplanes):
    """Set triangle t up in row ``slot`` of the record table."""
    a, b, c, xa, ya, xb, yb, xc, yc, area, ccw = setup_triangle(t, fix, tris)
    t0, t1, t2 = llvmpipe_order(t, tris, ccw)
    back = ist[I_TWO_SIDED] != 0 and ccw != (ist[I_FRONT_CCW] != 0)
    # through ``tplanes``: a view of the record would cost two atomic reference counts
    llvmpipe_planes(win, var, t0, t1, t2, height, V_BACK if back else V_FRONT, tplanes)
    for p in range(5):
        for k in range(3):
            rp[slot, p, k] = tplanes[p, k]
    if ist[I_TEX_UNITS]:
        llvmpipe_planes(win, var, t0, t1, t2, height, ist[I_VAR_TEX], tplanes)
        for k in range(3):
            rp[slot, P_S, k] = tplanes[1, k]
            rp[slot, P_T, k] = tplanes[2, k]
            rp[slot, P_Q, k] = tplanes[4, k]
    if ist[I_FOG] == FOG_OFF:
        return      # the edge functions and 1/w below are for the fog distance alone
    ea, eb, ec = edge_functions(np.int64(HALF), np.int64(HALF), xa, ya, xb, yb, xc, yc)
    (sxa, sxb, sxc), (sya, syb, syc) = edge_steps(xa, ya, xb, yb, xc, yc)
    re[slot, E_A], re[slot, E_B], re[slot, E_C] = ea, eb, ec
    re[slot, E_STEP_X], re[slot, E_STEP_X + 1], re[slot, E_STEP_X + 2] = sxa, sxb, sxc
    re[slot, E_STEP_Y], re[slot, E_STEP_Y + 1], re[slot, E_STEP_Y + 2] = sya, syb, syc
    rd[slot, D_INV_AREA] = 1.0 / area
    rd[slot, D_WA], rd[slot, D_WB], rd[slot, D_WC] = win[a, 3], win[b, 3], win[c, 3]
    rd[slot, D_FA], rd[slot, D_FB], rd[slot, D_FC] = var[a, V_FOG], var[b, V_FOG], var[c, V_FOG]


@njit(cache=True, forceinline=True, error_model="numpy")
def _plane(lf32, p, fx, fy, i):
    """Plane ``p`` of lane i's triangle at pixel index (fx, fy), as llvmpipe evaluates it."""
    return _fma32(lf32[3 * p + 2, i], fy, _fma32(lf32[3 * p + 1, i], fx, lf32[3 * p, i]))


@njit(cache=True, forceinline=True, error_model="numpy")
def _texcoords(lf32, fx, fy, i):
    """Unit 0's projected (s, t) at pixel index (fx, fy):
    :func:`softgl.core.coverage.llvmpipe_texcoords` without its branch (multiplying by 1/q = 1
    changes nothing)."""
    f32 = np.float32
    oow = f32(1.0) / _plane(lf32, P_OOW, fx, fy, i)
    q = _plane(lf32, P_Q, fx, fy, i) * oow
    inv_q = f32(0.0) if q == f32(0.0) else f32(1.0) / q
    return _plane(lf32, P_S, fx, fy, i) * oow * inv_q, _plane(lf32, P_T, fx, fy, i) * oow * inv_q


@njit(cache=True, forceinline=True, error_model="numpy")
def _interpolate(n, y, height, textured, lod, fogged, lf32, lf, li):
    """Vector stages 1 and 2: the colour, the fog distance, unit 0's (s, t) and its quad's
    derivatives, from the gathered planes and edge functions."""
    f32 = np.float32
    fy = f32(height - 1 - y)
    qrow = f32(height - 2 - (y & ~1))
    for i in range(n):
        fx = f32(li[I_X, i])
        oow = f32(1.0) / _plane(lf32, P_OOW, fx, fy, i)
        lf[L_R, i] = np.float64(_plane(lf32, P_R, fx, fy, i) * oow)
        lf[L_G, i] = np.float64(_plane(lf32, P_G, fx, fy, i) * oow)
        lf[L_B, i] = np.float64(_plane(lf32, P_B, fx, fy, i) * oow)
        lf[L_A, i] = np.float64(_plane(lf32, P_A, fx, fy, i) * oow)
    for i in range(n if fogged else 0):
        # the perspective-correct weights of the scalar path (_persp_weights) for the fog distance
        pa = lf[L_EA, i] * lf[L_INV_AREA, i] * lf[L_WA, i]
        pb = lf[L_EB, i] * lf[L_INV_AREA, i] * lf[L_WB, i]
        pc = lf[L_EC, i] * lf[L_INV_AREA, i] * lf[L_WC, i]
        total = pa + pb + pc
        s = 0.0 if total == 0.0 else 1.0 / total
        lf[L_FOG, i] = pa * s * lf[L_FA, i] + pb * s * lf[L_FB, i] + pc * s * lf[L_FC, i]
    if not textured:
        return
    for i in range(n):
        fx = f32(li[I_X, i])
        lf32[F_S, i], lf32[F_T, i] = _texcoords(lf32, fx, fy, i)
    if not lod:
        return
    for i in range(n):
        qx = f32(li[I_X, i] & ~1)
        s0, t0 = _texcoords(lf32, qx, qrow, i)
        s1, t1 = _texcoords(lf32, qx + f32(1.0), qrow, i)
        s2, t2 = _texcoords(lf32, qx, qrow + f32(1.0), i)
        lf32[F_DSDX, i], lf32[F_DTDX, i] = s1 - s0, t1 - t0
        lf32[F_DSDY, i], lf32[F_DTDY, i] = s2 - s0, t2 - t0


@njit(cache=True, forceinline=True, error_model="numpy")
def _level_of_detail(n, ui, uf, levels, lf32, lf, li):
    """Vector stage 3: lambda (:func:`softgl.core.sampling.level_of_detail` without
    anisotropy) and the levels it selects (:func:`softgl.core.sampling._levels_for`)."""
    f32 = np.float32
    row = ui[0, U_LEVEL_ROW]
    w, h = f32(levels[row, 1]), f32(levels[row, 2])
    mf, last = ui[0, U_MIN_FILTER], ui[0, U_LAST_LEVEL]
    bias, min_lod, max_lod = uf[0, UF_LOD_BIAS], uf[0, UF_MIN_LOD], uf[0, UF_MAX_LOD]
    exact = ((mf == NEAREST or mf == LINEAR or mf == NEAREST_MIPMAP_NEAREST or mf == LINEAR_MIPMAP_NEAREST)
             and bias == 0.0 and min_lod <= 0.0 and max_lod >= last)
    for i in range(n):
        ux, vx = lf32[F_DSDX, i] * w, lf32[F_DTDX, i] * h
        uy, vy = lf32[F_DSDY, i] * w, lf32[F_DTDY, i] * h
        px2 = ux * ux + vx * vx
        py2 = uy * uy + vy * vy
        lf[L_RHO, i] = np.float64(max(px2, py2))
    if exact:
        for i in range(n):
            rho2 = lf[L_RHO, i]
            lf[L_LAMBDA, i] = 0.5 * math.log2(rho2) if rho2 > 0.0 else -1000.0
    else:
        # llvmpipe's log2 (sampling.fast_log2) from the bits: for rho2 = M * 2**E, M in [1, 2),
        # frexp's e - 2 + 2 m is (E - 1) + M
        bits = lf[L_RHO, :].view(np.int64)
        mant = lf[L_MANT, :].view(np.int64)
        for i in range(n):
            li[I_EXP, i] = (bits[i] >> 52) - 1023
            mant[i] = (bits[i] & 0xFFFFFFFFFFFFF) | (1023 << 52)
        for i in range(n):
            lam = 0.5 * ((li[I_EXP, i] - 1.0) + lf[L_MANT, i])
            lf[L_LAMBDA, i] = lam if lf[L_RHO, i] > 0.0 else -1000.0
    for i in range(n):
        lam = min(max(lf[L_LAMBDA, i] + bias, min_lod), max_lod)
        d1 = d2 = 0
        frac = 0.0
        if lam > 0.0 and mf >= NEAREST_MIPMAP_NEAREST:
            if mf == NEAREST_MIPMAP_NEAREST or mf == LINEAR_MIPMAP_NEAREST:
                d1 = d2 = min(int(math.floor(lam + 0.5)), last)
            else:
                d1 = int(math.floor(lam))
                if d1 >= last:
                    d1 = d2 = last
                else:
                    d2 = d1 + 1
                    frac = lam - d1
        li[I_D1, i], li[I_D2, i], lf[L_FRAC, i] = d1, d2, frac


@njit(cache=True, forceinline=True, error_model="numpy")
def _wrap(repeat, s, n):
    """LINEAR's first texel and its weight, :func:`softgl.core.sampling.wrap_linear` for
    REPEAT and CLAMP_TO_EDGE (the second texel is the next, wrapped or clamped, by the caller)."""
    if repeat:
        u = (s - math.floor(s)) * n - 0.5
    else:
        u = s * n - 0.5
    fi = math.floor(u)
    return int(fi), u - fi


@njit(cache=True, forceinline=True, error_model="numpy")
def _pair(repeat, i0, n):
    if repeat:
        i0 = i0 + n if i0 < 0 else i0
        i1 = i0 + 1
        return i0, (i1 - n if i1 >= n else i1)
    return min(max(i0, 0), n - 1), min(max(i0 + 1, 0), n - 1)


@njit(cache=True, forceinline=True, error_model="numpy")
def _nearest(repeat, s, n):
    """:func:`softgl.core.sampling.wrap_nearest` for REPEAT and CLAMP_TO_EDGE."""
    if repeat:
        return min(int((s - math.floor(s)) * n), n - 1)
    return int(min(max(math.floor(s * n), 0.0), n - 1.0))


@njit(cache=True, forceinline=True, error_model="numpy")
def _sample_level(n, level_row, linear, repeat_s, repeat_t, levels, texels, lf32, lf, li, out):
    """Vector stage 4 for one of the two levels (lane row ``level_row`` of ``li``): the texel
    addresses, their words (a scalar loop of loads through an index) and the filtered
    colour, written to lane rows ``out .. out + 3``. Indices are clamped into the level
    (they are already, but for NaN texture coordinates), so no read leaves the texture."""
    for i in range(n):
        row = li[level_row, i]
        off, w, h = levels[row, 0], levels[row, 1], levels[row, 2]
        s, t = np.float64(lf32[F_S, i]), np.float64(lf32[F_T, i])
        if linear:
            i0, a = _wrap(repeat_s, s, w)
            j0, b = _wrap(repeat_t, t, h)
            i0, i1 = _pair(repeat_s, i0, w)
            j0, j1 = _pair(repeat_t, j0, h)
            i0, i1 = min(max(i0, 0), w - 1), min(max(i1, 0), w - 1)
            j0, j1 = min(max(j0, 0), h - 1), min(max(j1, 0), h - 1)
            li[I_K00, i], li[I_K10, i] = off + j0 * w + i0, off + j0 * w + i1
            li[I_K01, i], li[I_K11, i] = off + j1 * w + i0, off + j1 * w + i1
            lf[L_WS, i], lf[L_WT, i] = a, b
        else:
            ii = min(max(_nearest(repeat_s, s, w), 0), w - 1)
            jj = min(max(_nearest(repeat_t, t, h), 0), h - 1)
            li[I_K00, i] = off + jj * w + ii
    for i in range(n):
        li[I_V00, i] = texels[li[I_K00, i], 0]
    if not linear:
        for i in range(n):
            v = li[I_V00, i]
            lf[out, i] = (v & 255) * INV255
            lf[out + 1, i] = ((v >> 8) & 255) * INV255
            lf[out + 2, i] = ((v >> 16) & 255) * INV255
            lf[out + 3, i] = ((v >> 24) & 255) * INV255
        return
    for i in range(n):
        li[I_V10, i] = texels[li[I_K10, i], 0]
        li[I_V01, i] = texels[li[I_K01, i], 0]
        li[I_V11, i] = texels[li[I_K11, i], 0]
    for i in range(n):
        a, b = lf[L_WS, i], lf[L_WT, i]
        wa, wb = 1.0 - a, 1.0 - b
        w00, w10, w01, w11 = wa * wb, a * wb, wa * b, a * b
        v00, v10, v01, v11 = li[I_V00, i], li[I_V10, i], li[I_V01, i], li[I_V11, i]
        for k in range(4):
            sh = 8 * k
            lf[out + k, i] = (w00 * ((v00 >> sh) & 255) + w10 * ((v10 >> sh) & 255) + w01 * ((v01 >> sh) & 255)
                              + w11 * ((v11 >> sh) & 255)) * INV255


@njit(cache=True, forceinline=True, error_model="numpy")
def _texture(n, ui, levels, texels, lf32, lf, li):
    """Vector stages 4 and 5: unit 0's texel (blending two levels where lambda falls
    between them) and the texture environment."""
    linear = ui[0, U_MAG_FILTER] == LINEAR
    repeat_s, repeat_t = ui[0, U_WRAP_S] == WRAP_REPEAT, ui[0, U_WRAP_T] == WRAP_REPEAT
    base = ui[0, U_LEVEL_ROW]
    for i in range(n):
        li[I_D1, i] += base
        li[I_D2, i] += base
    _sample_level(n, I_D1, linear, repeat_s, repeat_t, levels, texels, lf32, lf, li, L_TR)
    mf = ui[0, U_MIN_FILTER]
    if mf == NEAREST_MIPMAP_LINEAR or mf == LINEAR_MIPMAP_LINEAR:
        _sample_level(n, I_D2, linear, repeat_s, repeat_t, levels, texels, lf32, lf, li, L_UR)
        for i in range(n):
            f = lf[L_FRAC, i]
            for k in range(4):
                c = lf[L_TR + k, i]
                lf[L_TR + k, i] = c if f == 0.0 else c + f * (lf[L_UR + k, i] - c)
    shortcut = ui[0, U_SHORTCUT]
    if shortcut == SHORTCUT_MODULATE:
        for i in range(n):
            for k in range(4):
                lf[L_R + k, i] = lf[L_R + k, i] * lf[L_TR + k, i]
    elif shortcut == SHORTCUT_REPLACE:
        for i in range(n):
            for k in range(4):
                lf[L_R + k, i] = lf[L_TR + k, i]
    else:
        # the *_RGB shortcuts as the scalar loop's combiner computes them: each result clamped,
        # the alpha the previous one's
        modulate = shortcut == SHORTCUT_MODULATE_RGB
        for i in range(n):
            for k in range(3):
                t = lf[L_TR + k, i]
                lf[L_R + k, i] = _clamp01(lf[L_R + k, i] * t if modulate else t)
            lf[L_A, i] = _clamp01(lf[L_A, i])


@njit(cache=True, forceinline=True, error_model="numpy")
def _finish(n, ist, fst, lf, li):
    """Vector stage 6: :func:`softgl.core.fragment.final_colour` (fog, its factor a scalar
    loop as exp is a call, then the clamp) and the 8-bit conversion, packed as RGBA words."""
    mode = ist[I_FOG]
    fogged = mode != FOG_OFF
    if fogged:
        start, end, density = fst[F_FOG_START], fst[F_FOG_END], fst[F_FOG_DENSITY]
        for i in range(n):
            lf[L_KEEP, i] = fog_factor(mode, lf[L_FOG, i], start, end, density)
    fr, fg, fb = fst[F_FOG_R], fst[F_FOG_R + 1], fst[F_FOG_R + 2]
    for i in range(n):
        # + 0.0: the colour sum with no secondary colour, as final_colour adds it
        r, g, b = lf[L_R, i] + 0.0, lf[L_G, i] + 0.0, lf[L_B, i] + 0.0
        if fogged:
            f = lf[L_KEEP, i]
            r = f * r + (1.0 - f) * fr
            g = f * g + (1.0 - f) * fg
            b = f * b + (1.0 - f) * fb
        li[I_RGBA, i] = (np.int64(to_unorm8(_clamp01(r))) | (np.int64(to_unorm8(_clamp01(g))) << 8)
                         | (np.int64(to_unorm8(_clamp01(b))) << 16) | (np.int64(to_unorm8(_clamp01(lf[L_A, i]))) << 24))


@njit(cache=True)
def shade_spans(ylo, x0, x1, y0, y1, ids, win, fix, var, tris, ist, fst, color, textures):
    """Shade every pixel marked in ``ids`` inside the rectangle, and unmark it: the span
    path's :func:`softgl.core.triangles._shade` for a draw :func:`span_shadable` accepts.
    ``color`` is the framebuffer's colour plane as ``(H, W)`` RGBA words."""
    cx0 = ist[I_CLIP_X0]
    height = color.shape[0]
    textured = ist[I_TEX_UNITS] > 0
    ui, levels = textures.ui, textures.levels
    lod = textured and ui[0, U_NEEDS_LOD] != 0
    fogged = ist[I_FOG] != FOG_OFF
    n_planes = P_COUNT if textured else P_S
    texels = textures.texels.view(np.uint32)
    rp = np.empty((TABLE, P_COUNT, 3), np.float32)
    re = np.empty((TABLE, E_COUNT), np.int64)
    rd = np.empty((TABLE, D_COUNT), np.float64)
    tag = np.full(TABLE, -1, np.int64)
    used = np.full(TABLE, -1, np.int64)
    tplanes = np.empty((5, 3), np.float32)
    lf32 = np.zeros((F_ROWS, LANES), np.float32)
    lf = np.zeros((L_ROWS, LANES), np.float64)
    li = np.zeros((I_ROWS, LANES), np.int64)
    batch = 0
    for y in range(y0, y1 + 1):
        x = x0
        while x <= x1:
            # gather: up to LANES marked pixels, each with its triangle's record
            n = 0
            while x <= x1 and n < LANES:
                t = ids[y - ylo, x - cx0]
                if t >= 0:
                    slot = t & (TABLE - 1)
                    if tag[slot] != t:
                        if used[slot] == batch:
                            break      # the slot holds a triangle of this batch: the pixel waits
                        _record(slot, t, win, fix, var, tris, ist, height, rp, re, rd, tplanes)
                        tag[slot] = t
                    used[slot] = batch
                    ids[y - ylo, x - cx0] = -1
                    li[I_X, n], li[I_SLOT, n] = x, slot
                    n += 1
                x += 1
            batch += 1
            if n == 0:
                continue
            for i in range(n):
                slot = li[I_SLOT, i]
                for p in range(n_planes):
                    for k in range(3):
                        lf32[3 * p + k, i] = rp[slot, p, k]
            if fogged:
                for i in range(n):
                    slot, px = li[I_SLOT, i], li[I_X, i]
                    for e in range(3):
                        lf[L_EA + e, i] = np.float64(re[slot, e] + px * re[slot, E_STEP_X + e]
                                                     + y * re[slot, E_STEP_Y + e])
                    for d in range(D_COUNT):
                        lf[L_INV_AREA + d, i] = rd[slot, d]
            _interpolate(n, y, height, textured, lod, fogged, lf32, lf, li)
            if textured:
                if lod:
                    _level_of_detail(n, ui, textures.uf, levels, lf32, lf, li)
                else:
                    for i in range(n):
                        li[I_D1, i] = li[I_D2, i] = 0
                        lf[L_FRAC, i] = 0.0
                _texture(n, ui, levels, texels, lf32, lf, li)
            _finish(n, ist, fst, lf, li)
            for i in range(n):
                color[y, li[I_X, i]] = np.uint32(li[I_RGBA, i])
