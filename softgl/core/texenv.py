"""Texturing of one fragment: each enabled unit samples its texture and combines the
texel with the colour from the unit before (GL 2.1 section 3.8.13, ARB_texture_env_combine,
ARB_texture_env_crossbar, ARB_texture_env_dot3).

Every legacy mode (REPLACE, MODULATE, DECAL, BLEND, ADD) reaches the kernel as the
equivalent COMBINE setup (:meth:`softgl.core.texture.TexEnv.combiner`), so this module
is the one implementation of the texture environment.

Texture coordinates are interpolated from three vertices with perspective-correct
weights. The level of detail is computed once per 2x2 quad, as llvmpipe does, from the
coordinates at the quad's reference pixel and its right and lower neighbours
(:func:`quad_lods`); every fragment of the quad then samples with it.
"""
import numpy as np
from numba import njit

from .sampling import sample, cube_face, level_of_detail
from .texture import (
    TEX_CUBE, U_ENABLED, U_SHORTCUT, SHORTCUT_MODULATE, SHORTCUT_REPLACE, U_TARGET, U_NEEDS_LOD, U_COMBINE_RGB, U_COMBINE_ALPHA,
    U_SRC_RGB, U_OP_RGB, U_SRC_ALPHA, U_OP_ALPHA, UF_ENV, UF_RGB_SCALE, UF_ALPHA_SCALE,
    C_REPLACE, C_MODULATE, C_ADD, C_ADD_SIGNED, C_INTERPOLATE, C_DOT3_RGB, C_DOT3_RGBA,
    SRC_PREVIOUS, SRC_PRIMARY_COLOR, SRC_CONSTANT, SRC_TEXTURE, SRC_TEXTURE0, MAX_TEXTURE_UNITS,
    OP_SRC_COLOR, OP_ONE_MINUS_SRC_COLOR, OP_SRC_ALPHA,
)
from .varyings import interpolate


@njit(cache=True, forceinline=True)
def _face_coords(var, ia, ib, ic, w, col, cube):
    """(s, t, r) that the sampler looks up: projected by q, or (s, t) on the cube face and 0."""
    s, t, r, q = interpolate(var, ia, ib, ic, w, col)
    if cube:
        _, fs, ft = cube_face(s, t, r)
        return fs, ft, 0.0
    inv_q = 1.0 / q if q != 0.0 else 0.0
    return s * inv_q, t * inv_q, r * inv_q


NO_LOD = (-1000.0, 1.0, 0.0, 0.0)
# one NO_LOD per unit (tuples, not arrays, keep the per-fragment state in registers)
NO_LODS = (NO_LOD,) * MAX_TEXTURE_UNITS


@njit(cache=True, forceinline=True)
def _with(units, u, value):
    """The MAX_TEXTURE_UNITS-tuple ``units`` (one entry per unit) with entry u set to ``value``."""
    a, b, c, d, e, f, g, h = units
    if u == 0:
        return value, b, c, d, e, f, g, h
    if u == 1:
        return a, value, c, d, e, f, g, h
    if u == 2:
        return a, b, value, d, e, f, g, h
    if u == 3:
        return a, b, c, value, e, f, g, h
    if u == 4:
        return a, b, c, d, value, f, g, h
    if u == 5:
        return a, b, c, d, e, value, g, h
    if u == 6:
        return a, b, c, d, e, f, value, h
    return a, b, c, d, e, f, g, value


@njit(cache=True, forceinline=True)
def _unit_lod(u, var, ia, ib, ic, wr, wx, wy, col0, textures):
    levels, ui, uf = textures.levels, textures.ui, textures.uf
    if ui[u, U_ENABLED] == 0 or ui[u, U_NEEDS_LOD] == 0:
        return NO_LOD
    col = col0 + 4 * u
    cube = ui[u, U_TARGET] == TEX_CUBE
    s0, t0, r0 = _face_coords(var, ia, ib, ic, wr, col, cube)
    s1, t1, r1 = _face_coords(var, ia, ib, ic, wx, col, cube)
    s2, t2, r2 = _face_coords(var, ia, ib, ic, wy, col, cube)
    return level_of_detail(levels, s1 - s0, t1 - t0, r1 - r0, s2 - s0, t2 - t0, r2 - r0, u, ui, uf)


@njit(cache=True, forceinline=True)
def quad_lods_llvmpipe(tcq, var, ia, ib, ic, wr, wx, wy, col0, n_units, textures):
    """:func:`quad_lods` from llvmpipe's float32 texture coordinates: ``tcq (3, K)`` holds the
    projected (s, t, r, q) of every unit (columns from ``col0`` on) at the quad's reference
    pixel, the pixel right of it and the one below, and the derivatives are their float32
    differences (lp_build_packed_ddx_ddy). Where rho^2 lands exactly on an odd power of two
    (lambda n + 0.5, a texture at 45 degrees), their rounding picks the mip level. Cube maps
    take the derivatives of their face coordinates as :func:`quad_lods` does."""
    f32 = np.float32
    levels, ui, uf = textures.levels, textures.ui, textures.uf
    lods = NO_LODS
    for u in range(n_units):
        if ui[u, U_ENABLED] == 0 or ui[u, U_NEEDS_LOD] == 0:
            continue
        if ui[u, U_TARGET] == TEX_CUBE:
            lod = _unit_lod(u, var, ia, ib, ic, wr, wx, wy, col0, textures)
        else:
            c = col0 + 4 * u
            s0, t0, r0 = f32(tcq[0, c]), f32(tcq[0, c + 1]), f32(tcq[0, c + 2])
            lod = level_of_detail(levels, f32(tcq[1, c]) - s0, f32(tcq[1, c + 1]) - t0, f32(tcq[1, c + 2]) - r0,
                                  f32(tcq[2, c]) - s0, f32(tcq[2, c + 1]) - t0, f32(tcq[2, c + 2]) - r0, u, ui, uf)
        lods = _with(lods, u, lod)
    return lods


@njit(cache=True)
def quad_lods(var, ia, ib, ic, wr, wx, wy, col0, n_units, textures):
    """Level of detail of every unit for one quad, from the coordinates at its reference
    pixel (weights ``wr``), the pixel right of it (``wx``) and the one below (``wy``).
    Returns MAX_TEXTURE_UNITS ``(lambda, samples, ds, dt)`` tuples."""
    lods = NO_LODS
    for u in range(n_units):
        lods = _with(lods, u, _unit_lod(u, var, ia, ib, ic, wr, wx, wy, col0, textures))
    return lods


@njit(cache=True, forceinline=True)
def _unit_texel(u, var, ia, ib, ic, w, lod, col0, textures):
    """The filtered texel of unit ``u`` at the fragment with weights ``w``."""
    col = col0 + 4 * u
    s, t, r, q = interpolate(var, ia, ib, ic, w, col)
    if textures.ui[u, U_TARGET] != TEX_CUBE and q != 1.0:
        inv_q = 1.0 / q if q != 0.0 else 0.0
        s, t, r = s * inv_q, t * inv_q, r * inv_q
    return sample(textures.texels, textures.levels, s, t, r, lod, u, textures.ui, textures.uf)


@njit(cache=True, forceinline=True)
def _source(src, u, texs, prev, prim, uf):
    if src == SRC_TEXTURE:
        return texs[u]
    if src == SRC_PREVIOUS:
        return prev
    if src == SRC_PRIMARY_COLOR:
        return prim
    if src == SRC_CONSTANT:
        return uf[u, UF_ENV], uf[u, UF_ENV + 1], uf[u, UF_ENV + 2], uf[u, UF_ENV + 3]
    n = src - SRC_TEXTURE0
    if 0 <= n < MAX_TEXTURE_UNITS:
        return texs[n]   # crossbar; a unit without a texture gives (0, 0, 0, 0), undefined in GL
    return prev


@njit(cache=True, forceinline=True)
def _operand_rgb(op, c):
    if op == OP_SRC_COLOR:
        return c[0], c[1], c[2]
    if op == OP_ONE_MINUS_SRC_COLOR:
        return 1.0 - c[0], 1.0 - c[1], 1.0 - c[2]
    if op == OP_SRC_ALPHA:
        return c[3], c[3], c[3]
    return 1.0 - c[3], 1.0 - c[3], 1.0 - c[3]


@njit(cache=True, forceinline=True)
def _operand_alpha(op, c):
    return c[3] if op == OP_SRC_ALPHA else 1.0 - c[3]


@njit(cache=True, forceinline=True)
def _combine(mode, x0, x1, x2):
    """GL 2.1 table 3.21 for one channel."""
    if mode == C_REPLACE:
        return x0
    if mode == C_MODULATE:
        return x0 * x1
    if mode == C_ADD:
        return x0 + x1
    if mode == C_ADD_SIGNED:
        return x0 + x1 - 0.5
    if mode == C_INTERPOLATE:
        return x0 * x2 + x1 * (1.0 - x2)
    return x0 - x1   # SUBTRACT


@njit(cache=True, forceinline=True)
def _clamp01(v):
    return min(max(v, 0.0), 1.0)


@njit(cache=True, forceinline=True)
def apply_textures(r, g, b, a, var, ia, ib, ic, w, lods, col0, n_units, textures):
    """Run the fragment's primary colour ``(r, g, b, a)`` through texture units 0..n_units-1.

    Parameters
    ----------
    var : (N, K) float64 varyings; unit u's (s, t, r, q) are columns ``col0 + 4u ..``.
    ia, ib, ic : vertex rows to interpolate from (a line passes ic = ib with weight 0).
    w : 3-tuple of perspective-correct weights at the fragment.
    lods : from :func:`quad_lods` for the fragment's quad.
    textures : :class:`softgl.core.texture.Textures`, from :func:`softgl.core.texture.pack_units`.
    """
    ui, uf = textures.ui, textures.uf
    zero = (0.0, 0.0, 0.0, 0.0)
    texs = (zero, zero, zero, zero, zero, zero, zero, zero)
    for u in range(n_units):
        if ui[u, U_ENABLED]:
            texs = _with(texs, u, _unit_texel(u, var, ia, ib, ic, w, lods[u], col0, textures))
    prim = (r, g, b, a)
    prev = prim
    for u in range(n_units):
        if ui[u, U_ENABLED] == 0:
            continue
        shortcut = ui[u, U_SHORTCUT]
        if shortcut == SHORTCUT_MODULATE:
            t = texs[u]
            prev = (prev[0] * t[0], prev[1] * t[1], prev[2] * t[2], prev[3] * t[3])
            continue
        if shortcut == SHORTCUT_REPLACE:
            prev = texs[u]
            continue
        mode_rgb, mode_a = ui[u, U_COMBINE_RGB], ui[u, U_COMBINE_ALPHA]
        r0, g0, b0 = _operand_rgb(ui[u, U_OP_RGB], _source(ui[u, U_SRC_RGB], u, texs, prev, prim, uf))
        r1, g1, b1 = _operand_rgb(ui[u, U_OP_RGB + 1], _source(ui[u, U_SRC_RGB + 1], u, texs, prev, prim, uf))
        scale = uf[u, UF_RGB_SCALE]
        if mode_rgb == C_DOT3_RGB or mode_rgb == C_DOT3_RGBA:
            d = 4.0 * ((r0 - 0.5) * (r1 - 0.5) + (g0 - 0.5) * (g1 - 0.5) + (b0 - 0.5) * (b1 - 0.5))
            nr = ng = nb = _clamp01(d * scale)
        else:
            r2 = g2 = b2 = 0.0
            if mode_rgb == C_INTERPOLATE:
                r2, g2, b2 = _operand_rgb(ui[u, U_OP_RGB + 2], _source(ui[u, U_SRC_RGB + 2], u, texs, prev, prim, uf))
            nr = _clamp01(_combine(mode_rgb, r0, r1, r2) * scale)
            ng = _clamp01(_combine(mode_rgb, g0, g1, g2) * scale)
            nb = _clamp01(_combine(mode_rgb, b0, b1, b2) * scale)
        if mode_rgb == C_DOT3_RGBA:
            na = nr
        else:
            a0 = _operand_alpha(ui[u, U_OP_ALPHA], _source(ui[u, U_SRC_ALPHA], u, texs, prev, prim, uf))
            a1 = _operand_alpha(ui[u, U_OP_ALPHA + 1], _source(ui[u, U_SRC_ALPHA + 1], u, texs, prev, prim, uf))
            a2 = 0.0
            if mode_a == C_INTERPOLATE:
                a2 = _operand_alpha(ui[u, U_OP_ALPHA + 2], _source(ui[u, U_SRC_ALPHA + 2], u, texs, prev, prim, uf))
            na = _clamp01(_combine(mode_a, a0, a1, a2) * uf[u, UF_ALPHA_SCALE])
        prev = (nr, ng, nb, na)
    return prev


@njit(cache=True)
def apply_textures_call(r, g, b, a, var, ia, ib, ic, w, lods, col0, n_units, textures):
    """:func:`apply_textures` as a called function, for the rasterizers whose fragment loops
    are not hot enough to inline it (lines and points)."""
    return apply_textures(r, g, b, a, var, ia, ib, ic, w, lods, col0, n_units, textures)
