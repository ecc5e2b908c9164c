"""The helpers generated shader code calls: GLSL's arithmetic where Python's differs
(integer division, conversions, the domain of sqrt and log) and texture lookups through
:mod:`softgl.core.sampling`. Every one is a Numba device function, inlined by LLVM."""
import math

import numpy as np
from numba import njit

from ..core.sampling import cube_face, level_of_detail, sample
from ..core.texture import U_ENABLED, U_TARGET, TEX_CUBE, UF_LOD_BIAS, UF_MIN_LOD, UF_MAX_LOD


@njit(cache=True, forceinline=True, error_model="numpy")
def _idiv(a, b):
    """int / int, truncated toward zero; 0 for a zero divisor (GLSL leaves it undefined)."""
    if b == 0:
        return 0
    q = abs(a) // abs(b)
    return q if (a >= 0) == (b >= 0) else -q


@njit(cache=True, forceinline=True)
def _to_int(x):
    """float -> int, truncated; NaN and out-of-range values give 0 rather than LLVM's poison."""
    if not (x > -2147483648.0 and x < 2147483648.0):
        return 0
    return int(x)


@njit(cache=True, forceinline=True)
def _sqrt(x):
    return math.sqrt(x) if x >= 0.0 else math.nan


@njit(cache=True, forceinline=True)
def _inversesqrt(x):
    if x > 0.0:
        return 1.0 / math.sqrt(x)
    return math.inf if x == 0.0 else math.nan


@njit(cache=True, forceinline=True)
def _inv(x):
    return 1.0 / x if x != 0.0 else math.inf


@njit(cache=True, forceinline=True)
def _div(x, y):
    return x / y if y != 0.0 else (math.inf if x > 0.0 else (-math.inf if x < 0.0 else math.nan))


@njit(cache=True, forceinline=True)
def _log(x):
    if x > 0.0:
        return math.log(x)
    return -math.inf if x == 0.0 else math.nan


@njit(cache=True, forceinline=True)
def _log2(x):
    if x > 0.0:
        return math.log2(x)
    return -math.inf if x == 0.0 else math.nan


@njit(cache=True, forceinline=True)
def _asin(x):
    return math.asin(x) if -1.0 <= x <= 1.0 else math.nan


@njit(cache=True, forceinline=True)
def _acos(x):
    return math.acos(x) if -1.0 <= x <= 1.0 else math.nan


@njit(cache=True, forceinline=True)
def _pow(x, y):
    if x < 0.0:
        return math.nan
    if x == 0.0:
        return 0.0 if y > 0.0 else (1.0 if y == 0.0 else math.inf)
    return math.exp(y * math.log(x)) if math.isfinite(y) else x ** y


@njit(cache=True, forceinline=True)
def _sign(x):
    return 1.0 if x > 0.0 else (-1.0 if x < 0.0 else 0.0)


@njit(cache=True, forceinline=True)
def _smoothstep(e0, e1, x):
    d = e1 - e0
    t = (x - e0) / d if d != 0.0 else (0.0 if x < e0 else 1.0)
    t = min(max(t, 0.0), 1.0)
    return t * t * (3.0 - 2.0 * t)


NO_LOD = (0.0, 1.0, 0.0, 0.0)


@njit(cache=True, forceinline=True)
def _face_st(s, t, r):
    face, fs, ft = cube_face(s, t, r)
    return fs, ft


@njit(cache=True)
def _quad_lod(levels, ui, uf, u, s0, t0, r0, s1, t1, r1, s2, t2, r2, bias):
    """The LOD of a lookup in a fragment quad: lane 0 (top left), 1 (right of it) and 2 (below
    it), differenced in float32 as llvmpipe does; ``bias`` is the lookup's own."""
    if ui[u, U_ENABLED] == 0:
        return NO_LOD
    f32 = np.float32
    if ui[u, U_TARGET] == TEX_CUBE:
        s0, t0 = _face_st(s0, t0, r0)
        s1, t1 = _face_st(s1, t1, r1)
        s2, t2 = _face_st(s2, t2, r2)
        r0 = r1 = r2 = 0.0
    lam, n, ds, dt = level_of_detail(levels, f32(s1) - f32(s0), f32(t1) - f32(t0), f32(r1) - f32(r0),
                                     f32(s2) - f32(s0), f32(t2) - f32(t0), f32(r2) - f32(r0), u, ui, uf)
    if bias != 0.0:
        lam = min(max(lam + bias, uf[u, UF_MIN_LOD]), uf[u, UF_MAX_LOD])
    return lam, n, ds, dt


@njit(cache=True)
def _fixed_lod(uf, u, lod):
    """The LOD of a vertex shader's lookup: ``lod`` (0 for the plain forms), the unit's bias and clamps."""
    lam = min(max(lod + uf[u, UF_LOD_BIAS], uf[u, UF_MIN_LOD]), uf[u, UF_MAX_LOD])
    return lam, 1.0, 0.0, 0.0


@njit(cache=True)
def _texel(texels, levels, ui, uf, u, s, t, r, lod):
    """RGBA of unit ``u`` at (s, t, r); (0, 0, 0, 1) where the unit has no complete texture of
    the sampler's target (GL 2.0 section 3.8.10)."""
    if u < 0 or u >= ui.shape[0] or ui[u, U_ENABLED] == 0:
        return 0.0, 0.0, 0.0, 1.0
    c = sample(texels, levels, s, t, r, lod, u, ui, uf)
    return c[0], c[1], c[2], c[3]
