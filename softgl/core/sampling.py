"""Texture sampling kernels: wrap modes, NEAREST / LINEAR filtering, level of detail and
mipmap selection, cube-map faces, 3D textures and anisotropic filtering (GL 2.1 sections
3.8.7-3.8.9, EXT_texture_filter_anisotropic).

Numba device functions over the packed arrays of :func:`softgl.core.texture.pack_units`:
``texels (T, 4) uint8`` and a level table ``(L, 4) int64`` of (first texel, width, height,
depth) shared by all units.
"""
import math

import numpy as np
from numba import njit

from .texture import (
    TEX_1D, TEX_CUBE, TEX_3D, WRAP_REPEAT, WRAP_MIRRORED_REPEAT, WRAP_CLAMP_TO_EDGE, WRAP_CLAMP_TO_BORDER, WRAP_CLAMP,
    NEAREST, LINEAR, NEAREST_MIPMAP_NEAREST, LINEAR_MIPMAP_NEAREST, LINEAR_MIPMAP_LINEAR,
    U_TARGET, U_WRAP_S, U_WRAP_T, U_WRAP_R, U_MIN_FILTER, U_MAG_FILTER, U_LAST_LEVEL, U_LEVEL_ROW,
    U_DEPTH, U_COMPARE, U_DEPTH_MODE, BASE_ALPHA, BASE_INTENSITY,
    COMPARE_NEVER, COMPARE_LESS, COMPARE_EQUAL, COMPARE_LEQUAL, COMPARE_GREATER, COMPARE_NOTEQUAL, COMPARE_GEQUAL,
    UF_BORDER, UF_LOD_BIAS, UF_MIN_LOD, UF_MAX_LOD, UF_MAX_ANISOTROPY,
)

INV255 = 1.0 / 255.0


@njit(cache=True, forceinline=True)
def _mirror(s):
    """GL's mirror(): the coordinate folded into [0, 1], every other period reversed."""
    f = s - 2.0 * math.floor(s * 0.5)
    return 2.0 - f if f > 1.0 else f


@njit(cache=True, forceinline=True)
def _clamped_texel(s, n):
    return int(min(max(math.floor(s * n), 0.0), n - 1.0))


@njit(cache=True, forceinline=True)
def wrap_nearest(mode, s, n):
    """Texel index of coordinate ``s`` on an axis of ``n`` texels; -1 means the border."""
    if mode == WRAP_REPEAT:
        # the fraction first: no integer division in the per-texel path
        return min(int((s - math.floor(s)) * n), n - 1)
    if mode == WRAP_CLAMP_TO_EDGE:
        return _clamped_texel(s, n)
    return _wrap_nearest_other(mode, s, n)


@njit(cache=True)
def _wrap_nearest_other(mode, s, n):
    """:func:`wrap_nearest` for the rarer modes, called rather than inlined to keep the
    fragment kernels small (they compile in half the time)."""
    if mode == WRAP_CLAMP_TO_BORDER:
        i = math.floor(s * n)
        return int(i) if 0 <= i < n else -1
    if mode == WRAP_MIRRORED_REPEAT:
        s = _mirror(s)
    else:      # CLAMP
        s = min(max(s, 0.0), 1.0)
    return _clamped_texel(s, n)


@njit(cache=True, forceinline=True)
def wrap_linear(mode, s, n):
    """The two texel indices LINEAR blends and the weight of the second; -1 means the border."""
    if mode == WRAP_REPEAT:
        # wrapped to one period first: no integer division in the per-texel path
        u = (s - math.floor(s)) * n - 0.5
        fi = math.floor(u)
        i0 = int(fi)
        i0 = i0 + n if i0 < 0 else i0
        i1 = i0 + 1
        return i0, (i1 - n if i1 >= n else i1), u - fi
    if mode == WRAP_CLAMP_TO_EDGE:
        return _clamped_pair(s, n)
    return _wrap_linear_other(mode, s, n)


@njit(cache=True, forceinline=True)
def _clamped_pair(s, n):
    """LINEAR's two texels at ``s``, clamped to the image, and the weight of the second."""
    u = s * n - 0.5
    fi = math.floor(u)
    i0 = int(fi)
    return min(max(i0, 0), n - 1), min(max(i0 + 1, 0), n - 1), u - fi


@njit(cache=True)
def _wrap_linear_other(mode, s, n):
    """:func:`wrap_linear` for the rarer modes (called, as :func:`_wrap_nearest_other`)."""
    if mode == WRAP_MIRRORED_REPEAT:
        return _clamped_pair(_mirror(s), n)
    if mode == WRAP_CLAMP:
        s = min(max(s, 0.0), 1.0)
    else:      # CLAMP_TO_BORDER
        s = min(max(s, -0.5 / n), 1.0 + 0.5 / n)
    u = s * n - 0.5
    fi = math.floor(u)
    frac = u - fi
    i0 = int(fi)
    i1 = i0 + 1
    # CLAMP and CLAMP_TO_BORDER: texels outside the image are the border
    return (i0 if 0 <= i0 < n else -1), (i1 if 0 <= i1 < n else -1), frac


@njit(cache=True, forceinline=True)
def _texel(texels, off, w, i, j, uf, u):
    if i < 0 or j < 0:
        return uf[u, UF_BORDER], uf[u, UF_BORDER + 1], uf[u, UF_BORDER + 2], uf[u, UF_BORDER + 3]
    k = off + j * w + i
    return (texels[k, 0] * INV255, texels[k, 1] * INV255, texels[k, 2] * INV255, texels[k, 3] * INV255)


@njit(cache=True, forceinline=True)
def sample_level(texels, levels, row, linear, s, t, u, ui, uf):
    """NEAREST or LINEAR sample of one level (row ``row`` of the level table) at (s, t)."""
    off, w, h = levels[row, 0], levels[row, 1], levels[row, 2]
    one_d = ui[u, U_TARGET] == TEX_1D
    ws, wt = ui[u, U_WRAP_S], ui[u, U_WRAP_T]
    if not linear:
        i = wrap_nearest(ws, s, w)
        j = 0 if one_d else wrap_nearest(wt, t, h)
        return _texel(texels, off, w, i, j, uf, u)
    i0, i1, a = wrap_linear(ws, s, w)
    if one_d:
        j0, j1, b = 0, 0, 0.0
    else:
        j0, j1, b = wrap_linear(wt, t, h)
    wa, wb = 1.0 - a, 1.0 - b
    w00, w10, w01, w11 = wa * wb, a * wb, wa * b, a * b
    if i0 >= 0 and i1 >= 0 and j0 >= 0 and j1 >= 0:
        # all four texels inside: weight the 8-bit values, scale once
        k00, k10 = off + j0 * w + i0, off + j0 * w + i1
        k01, k11 = off + j1 * w + i0, off + j1 * w + i1
        return ((w00 * texels[k00, 0] + w10 * texels[k10, 0] + w01 * texels[k01, 0] + w11 * texels[k11, 0]) * INV255,
                (w00 * texels[k00, 1] + w10 * texels[k10, 1] + w01 * texels[k01, 1] + w11 * texels[k11, 1]) * INV255,
                (w00 * texels[k00, 2] + w10 * texels[k10, 2] + w01 * texels[k01, 2] + w11 * texels[k11, 2]) * INV255,
                (w00 * texels[k00, 3] + w10 * texels[k10, 3] + w01 * texels[k01, 3] + w11 * texels[k11, 3]) * INV255)
    return _linear_with_border(texels, off, w, i0, i1, j0, j1, w00, w10, w01, w11, uf, u)


@njit(cache=True)
def _linear_with_border(texels, off, w, i0, i1, j0, j1, w00, w10, w01, w11, uf, u):
    """LINEAR where some of the four texels are the border colour (called, not inlined)."""
    r00, g00, b00, a00 = _texel(texels, off, w, i0, j0, uf, u)
    r10, g10, b10, a10 = _texel(texels, off, w, i1, j0, uf, u)
    r01, g01, b01, a01 = _texel(texels, off, w, i0, j1, uf, u)
    r11, g11, b11, a11 = _texel(texels, off, w, i1, j1, uf, u)
    return (w00 * r00 + w10 * r10 + w01 * r01 + w11 * r11,
            w00 * g00 + w10 * g10 + w01 * g01 + w11 * g11,
            w00 * b00 + w10 * b10 + w01 * b01 + w11 * b11,
            w00 * a00 + w10 * a10 + w01 * a01 + w11 * a11)


@njit(cache=True)
def _sample_level_3d(texels, levels, row, linear, s, t, r, u, ui, uf):
    """NEAREST or LINEAR sample of one level of a 3D texture at (s, t, r): LINEAR blends the
    bilinear samples of the two slices around r (GL 2.1 eq. 3.26; a called function, so the
    2D path stays small). A slice outside the volume under CLAMP / CLAMP_TO_BORDER is the border."""
    off, w, h, d = levels[row, 0], levels[row, 1], levels[row, 2], levels[row, 3]
    ws, wt, wr = ui[u, U_WRAP_S], ui[u, U_WRAP_T], ui[u, U_WRAP_R]
    border = uf[u, UF_BORDER], uf[u, UF_BORDER + 1], uf[u, UF_BORDER + 2], uf[u, UF_BORDER + 3]
    if not linear:
        k = wrap_nearest(wr, r, d)
        if k < 0:
            return border
        return _texel(texels, off + k * w * h, w, wrap_nearest(ws, s, w), wrap_nearest(wt, t, h), uf, u)
    i0, i1, a = wrap_linear(ws, s, w)
    j0, j1, b = wrap_linear(wt, t, h)
    k0, k1, c = wrap_linear(wr, r, d)
    wa, wb = 1.0 - a, 1.0 - b
    w00, w10, w01, w11 = wa * wb, a * wb, wa * b, a * b
    c0 = border if k0 < 0 else _linear_with_border(texels, off + k0 * w * h, w, i0, i1, j0, j1, w00, w10, w01, w11,
                                                   uf, u)
    c1 = border if k1 < 0 else _linear_with_border(texels, off + k1 * w * h, w, i0, i1, j0, j1, w00, w10, w01, w11,
                                                   uf, u)
    return _lerp4(c, c0, c1)


@njit(cache=True, forceinline=True)
def cube_face(rx, ry, rz):
    """GL 2.1 table 3.19: the face a direction hits and its (s, t) on that face."""
    ax, ay, az = abs(rx), abs(ry), abs(rz)
    if ax >= ay and ax >= az:
        if rx >= 0.0:
            face, sc, tc, ma = 0, -rz, -ry, ax
        else:
            face, sc, tc, ma = 1, rz, -ry, ax
    elif ay >= az:
        if ry >= 0.0:
            face, sc, tc, ma = 2, rx, rz, ay
        else:
            face, sc, tc, ma = 3, rx, -rz, ay
    else:
        if rz >= 0.0:
            face, sc, tc, ma = 4, rx, -ry, az
        else:
            face, sc, tc, ma = 5, -rx, -ry, az
    if ma == 0.0:
        return face, 0.5, 0.5
    return face, 0.5 * (sc / ma + 1.0), 0.5 * (tc / ma + 1.0)


@njit(cache=True, forceinline=True)
def _lerp4(f, a, b):
    return (a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]),
            a[2] + f * (b[2] - a[2]), a[3] + f * (b[3] - a[3]))


@njit(cache=True, forceinline=True)
def _levels_for(lam, u, ui):
    """Minification / magnification switch and mip level selection (GL 2.1 sections
    3.8.8-3.8.9) for a lambda with bias and clamps applied: ``(linear, first level,
    second level, weight of the second)``."""
    last = ui[u, U_LAST_LEVEL]
    # magnify at lambda <= 0: GL 2.1 eq. 3.24 moves the switch to 0.5 for a LINEAR mag filter
    # with a *_MIPMAP_NEAREST min filter; llvmpipe, the reference, switches at 0 in every case
    if lam <= 0.0:
        return ui[u, U_MAG_FILTER] == LINEAR, 0, 0, 0.0
    mf = ui[u, U_MIN_FILTER]
    if mf == NEAREST or mf == LINEAR:
        return mf == LINEAR, 0, 0, 0.0
    linear = mf == LINEAR_MIPMAP_NEAREST or mf == LINEAR_MIPMAP_LINEAR
    if mf == NEAREST_MIPMAP_NEAREST or mf == LINEAR_MIPMAP_NEAREST:
        # nearest level: round(lambda) as llvmpipe (GL's ceil(lambda + 0.5) - 1 differs at .5)
        d = min(int(math.floor(lam + 0.5)), last)
        return linear, d, d, 0.0
    # *_MIPMAP_LINEAR: the two levels around lambda, blended by its fraction
    d1 = int(math.floor(lam))
    if d1 >= last:
        return linear, last, last, 0.0
    return linear, d1, d1 + 1, lam - d1


@njit(cache=True, forceinline=True)
def fast_log2(x):
    """llvmpipe's log2 for the level of detail: floor(log2 x) plus the mantissa's fraction,
    piecewise linear and exact at powers of two."""
    m, e = math.frexp(x)      # x = m * 2^e, m in [0.5, 1)
    return e - 2.0 + 2.0 * m


@njit(cache=True, forceinline=True)
def level_of_detail(levels, dsdx, dtdx, drdx, dsdy, dtdy, drdy, u, ui, uf):
    """lambda and the anisotropic footprint from the screen-space derivatives of (s, t, r).

    lambda = log2(rho), rho = max(|d(u, v, w)/dx|, |d(u, v, w)/dy|) in texels of the base
    level (w only for 3D textures; v not for 1D), then the bias and the [MIN_LOD, MAX_LOD]
    clamp (GL 2.1 eq. 3.18-3.21). With
    TEXTURE_MAX_ANISOTROPY_EXT > 1 and a mipmap filter, up to that many samples are taken
    along the longer axis of the footprint and lambda comes from the longer axis divided
    by their count (EXT_texture_filter_anisotropic).

    Returns ``(lambda, samples, ds, dt)``: the sample count and the (s, t) span they cover.
    """
    # rho^2 in float32 as lp_build_rho computes it: each derivative times the level's size,
    # squared, s + t (+ r); at lambda n + 0.5 its last bit picks the mip level
    f32 = np.float32
    row = ui[u, U_LEVEL_ROW]
    w, h = f32(levels[row, 1]), f32(levels[row, 2])
    ux, vx, uy, vy = f32(dsdx) * w, f32(dtdx) * h, f32(dsdy) * w, f32(dtdy) * h
    target = ui[u, U_TARGET]
    if target == TEX_1D:
        vx = vy = f32(0.0)
    px2 = ux * ux + vx * vx
    py2 = uy * uy + vy * vy
    if target == TEX_3D:
        d = f32(levels[row, 3])
        rx, ry = f32(drdx) * d, f32(drdy) * d
        px2 = px2 + rx * rx
        py2 = py2 + ry * ry
    rho2 = np.float64(max(px2, py2))
    # As llvmpipe: an exact log2 where only its rounding matters (no mipmap blending, no bias
    # or LOD clamps), its piecewise-linear log2 otherwise
    mf = ui[u, U_MIN_FILTER]
    exact = ((mf == NEAREST or mf == LINEAR or mf == NEAREST_MIPMAP_NEAREST or mf == LINEAR_MIPMAP_NEAREST)
             and uf[u, UF_LOD_BIAS] == 0.0 and uf[u, UF_MIN_LOD] <= 0.0 and uf[u, UF_MAX_LOD] >= ui[u, U_LAST_LEVEL])
    if rho2 > 0.0:
        lam = 0.5 * (math.log2(rho2) if exact else fast_log2(rho2))
    else:
        lam = -1000.0
    n_aniso = 1.0
    max_aniso = uf[u, UF_MAX_ANISOTROPY]
    if max_aniso > 1.0 and ui[u, U_MIN_FILTER] >= NEAREST_MIPMAP_NEAREST and rho2 > 0.0 and target != TEX_3D:
        p_min2 = min(px2, py2)
        ratio = math.sqrt(rho2 / p_min2) if p_min2 > 0.0 else max_aniso
        n_aniso = min(math.ceil(ratio), math.floor(max_aniso))
        if n_aniso > 1.0:
            lam -= math.log2(n_aniso)
    lam = min(max(lam + uf[u, UF_LOD_BIAS], uf[u, UF_MIN_LOD]), uf[u, UF_MAX_LOD])
    if px2 >= py2:
        return lam, n_aniso, dsdx, dtdx
    return lam, n_aniso, dsdy, dtdy


@njit(cache=True, forceinline=True)
def sample(texels, levels, s, t, r, lod, u, ui, uf):
    """Sample unit ``u`` at (s, t, r) with ``lod`` from :func:`level_of_detail`; for cube
    maps (s, t, r) is a direction."""
    face_row = ui[u, U_LEVEL_ROW]
    if ui[u, U_TARGET] == TEX_CUBE:
        face, s, t = cube_face(s, t, r)
        face_row += face * (ui[u, U_LAST_LEVEL] + 1)
    lam, n_aniso, _, _ = lod
    linear, d1, d2, frac = _levels_for(lam, u, ui)
    if ui[u, U_DEPTH]:
        return _sample_depth(texels, levels, face_row, linear, d1, d2, frac, s, t, r, u, ui, uf)
    if ui[u, U_TARGET] == TEX_3D:
        c = _sample_level_3d(texels, levels, face_row + d1, linear, s, t, r, u, ui, uf)
        if frac == 0.0:
            return c
        return _lerp4(frac, c, _sample_level_3d(texels, levels, face_row + d2, linear, s, t, r, u, ui, uf))
    if n_aniso == 1.0:
        # the common case written out: as a loop it runs at half the speed
        c = sample_level(texels, levels, face_row + d1, linear, s, t, u, ui, uf)
        if frac == 0.0:
            return c
        c2 = sample_level(texels, levels, face_row + d2, linear, s, t, u, ui, uf)
        return _lerp4(frac, c, c2)
    return _sample_anisotropic(texels, levels, face_row, linear, d1, d2, frac, s, t, lod, u, ui, uf)


@njit(cache=True)
def _sample_anisotropic(texels, levels, face_row, linear, d1, d2, frac, s, t, lod, u, ui, uf):
    """EXT_texture_filter_anisotropic: the mean of ``n`` samples spread along the footprint's
    longer axis (a called function: rare, and costly anyway)."""
    _, n_aniso, ds, dt = lod
    n = int(n_aniso)
    n_levels = 2 if frac > 0.0 else 1
    ar = ag = ab = aa = 0.0
    for i in range(n):
        off = (i + 0.5) / n - 0.5
        for second in range(n_levels):
            weight = (frac if second else 1.0 - frac) if n_levels == 2 else 1.0
            c = sample_level(texels, levels, face_row + (d2 if second else d1), linear, s + off * ds, t + off * dt,
                             u, ui, uf)
            ar += weight * c[0]
            ag += weight * c[1]
            ab += weight * c[2]
            aa += weight * c[3]
    inv = 1.0 / n
    return ar * inv, ag * inv, ab * inv, aa * inv


@njit(cache=True)
def _depth_texel(texels, off, w, i, j, ref, u, ui, uf):
    """One depth texel (ARB_depth_texture), or its comparison with ``ref`` (ARB_shadow):
    1.0 where ``ref <func> depth``. Outside the image (GL_CLAMP_TO_BORDER) the depth is the
    border colour's red."""
    if i < 0 or j < 0:
        d = np.float32(min(max(uf[u, UF_BORDER], 0.0), 1.0))
    else:
        k = off + j * w + i
        z = (np.int64(texels[k, 0]) << 16) | (np.int64(texels[k, 1]) << 8) | np.int64(texels[k, 2])
        d = np.float32(z * (1.0 / 0xFFFFFF))
    func = ui[u, U_COMPARE]
    if func < 0:
        return np.float64(d)
    if func == COMPARE_LEQUAL:
        passed = ref <= d
    elif func == COMPARE_GEQUAL:
        passed = ref >= d
    elif func == COMPARE_LESS:
        passed = ref < d
    elif func == COMPARE_GREATER:
        passed = ref > d
    elif func == COMPARE_EQUAL:
        passed = ref == d
    elif func == COMPARE_NOTEQUAL:
        passed = ref != d
    else:
        passed = func != COMPARE_NEVER          # GL_ALWAYS
    return 1.0 if passed else 0.0


@njit(cache=True)
def _depth_level(texels, levels, row, linear, s, t, ref, u, ui, uf):
    """NEAREST, or LINEAR over the four texels' values (comparisons, with ARB_shadow: the
    percentage closer filter llvmpipe's shadow samplers make), of one level."""
    off, w, h = levels[row, 0], levels[row, 1], levels[row, 2]
    one_d = ui[u, U_TARGET] == TEX_1D
    ws, wt = ui[u, U_WRAP_S], ui[u, U_WRAP_T]
    if not linear:
        i = wrap_nearest(ws, s, w)
        j = 0 if one_d else wrap_nearest(wt, t, h)
        return _depth_texel(texels, off, w, i, j, ref, u, ui, uf)
    i0, i1, a = wrap_linear(ws, s, w)
    if one_d:
        j0, j1, b = 0, 0, 0.0
    else:
        j0, j1, b = wrap_linear(wt, t, h)
    v00 = _depth_texel(texels, off, w, i0, j0, ref, u, ui, uf)
    v10 = _depth_texel(texels, off, w, i1, j0, ref, u, ui, uf)
    v01 = _depth_texel(texels, off, w, i0, j1, ref, u, ui, uf)
    v11 = _depth_texel(texels, off, w, i1, j1, ref, u, ui, uf)
    return (1.0 - b) * ((1.0 - a) * v00 + a * v10) + b * ((1.0 - a) * v01 + a * v11)


@njit(cache=True)
def _sample_depth(texels, levels, face_row, linear, d1, d2, frac, s, t, r, u, ui, uf):
    """A depth texture's sample: its depth, or (GL_COMPARE_R_TO_TEXTURE) the filtered
    comparison of r, clamped to [0, 1] as for a fixed-point depth format, with the depths;
    returned as GL_DEPTH_TEXTURE_MODE says (LUMINANCE: (c, c, c, 1), INTENSITY: c in all
    four, ALPHA: (0, 0, 0, c))."""
    ref = np.float32(min(max(r, 0.0), 1.0))
    c = _depth_level(texels, levels, face_row + d1, linear, s, t, ref, u, ui, uf)
    if frac != 0.0:
        c2 = _depth_level(texels, levels, face_row + d2, linear, s, t, ref, u, ui, uf)
        c = c + frac * (c2 - c)
    mode = ui[u, U_DEPTH_MODE]
    if mode == BASE_INTENSITY:
        return c, c, c, c
    if mode == BASE_ALPHA:
        return 0.0, 0.0, 0.0, c
    return c, c, c, 1.0
