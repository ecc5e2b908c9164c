"""Image-based light from an equirectangular environment (lookups for the deferred stage).

Directions are world space: the image's top row is +y, its centre column looks down -z, u
grows towards +x. :class:`EnvironmentLight` packs what a frame reads:

- ``texels (T, 3) float64`` and ``levels (K, 3) int64`` (first texel, width, height): levels
  ``0 .. K - 2`` are the radiance prefiltered for GGX roughness ``k / (K - 2)``, level
  ``K - 1`` the radiance itself (mirror reflection, refraction, the background);
- ``sh (9, 3)``: the irradiance's spherical-harmonic coefficients, each band's convolution
  factor already applied (Ramamoorthi & Hanrahan 2001);
- ``dfg (2, N, N)``: the split-sum table (A, B) over (n . v, roughness) (Karis 2013).
"""
from collections import namedtuple
import math

import numpy as np
from numba import njit, prange

EnvironmentLight = namedtuple("EnvironmentLight", "texels levels sh dfg")
NO_ENVIRONMENT = EnvironmentLight(np.zeros((1, 3)), np.zeros((0, 3), np.int64), np.zeros((9, 3)),
                                  np.zeros((2, 2, 2)))


@njit(cache=True, forceinline=True)
def direction_uv(x, y, z):
    """The equirectangular (u, v) in [0, 1] of the direction (x, y, z)."""
    n = math.sqrt(x * x + y * y + z * z)
    cos_v = y / n if n > 0.0 else y            # atan2 needs no unit vector, acos does
    return 0.5 + math.atan2(x, -z) / (2.0 * math.pi), math.acos(min(max(cos_v, -1.0), 1.0)) / math.pi


@njit(cache=True)
def equirect_at(texels, levels, k, u, v):
    """Bilinear radiance of level ``k`` at (u, v): u wraps, v clamps."""
    off, w, h = levels[k, 0], levels[k, 1], levels[k, 2]
    fx, fy = u * w - 0.5, v * h - 0.5
    x0, y0 = int(math.floor(fx)), int(math.floor(fy))
    ax, ay = fx - x0, fy - y0
    x0w, x1w = x0 % w, (x0 + 1) % w
    y0c, y1c = min(max(y0, 0), h - 1), min(max(y0 + 1, 0), h - 1)
    i00, i10, i01, i11 = off + y0c * w + x0w, off + y0c * w + x1w, off + y1c * w + x0w, off + y1c * w + x1w
    r = (texels[i00, 0] * (1 - ax) + texels[i10, 0] * ax) * (1 - ay) + (texels[i01, 0] * (1 - ax) + texels[i11, 0] * ax) * ay
    g = (texels[i00, 1] * (1 - ax) + texels[i10, 1] * ax) * (1 - ay) + (texels[i01, 1] * (1 - ax) + texels[i11, 1] * ax) * ay
    b = (texels[i00, 2] * (1 - ax) + texels[i10, 2] * ax) * (1 - ay) + (texels[i01, 2] * (1 - ax) + texels[i11, 2] * ax) * ay
    return r, g, b


@njit(cache=True, inline="always")
def equirect(texels, levels, k, x, y, z):
    """Bilinear radiance of level ``k`` along the direction (x, y, z)."""
    u, v = direction_uv(x, y, z)
    return equirect_at(texels, levels, k, u, v)


# (the lookups per pixel take the arrays they read, not the EnvironmentLight: a compiled call
# passes each array of a group by value, and the deferred stage makes several per pixel)
@njit(cache=True, forceinline=True)
def radiance(texels, levels, x, y, z):
    """The environment's radiance along (x, y, z)."""
    return equirect(texels, levels, levels.shape[0] - 1, x, y, z)


@njit(cache=True)
def prefiltered(texels, levels, x, y, z, roughness):
    """Radiance along (x, y, z) prefiltered for a GGX lobe of ``roughness``: the two nearest
    prefiltered levels, blended."""
    top = levels.shape[0] - 2               # the last prefiltered level
    f = min(max(roughness, 0.0), 1.0) * top
    k = min(int(math.floor(f)), top - 1)
    f -= k
    u, v = direction_uv(x, y, z)           # once for both levels
    r0, g0, b0 = equirect_at(texels, levels, k, u, v)
    r1, g1, b1 = equirect_at(texels, levels, k + 1, u, v)
    return r0 * (1 - f) + r1 * f, g0 * (1 - f) + g1 * f, b0 * (1 - f) + b1 * f


@njit(cache=True)
def irradiance(sh, x, y, z):
    """``E(n) = integral of L(w) max(0, n . w) dw`` for the unit normal (x, y, z)."""
    basis = (0.282095, 0.488603 * y, 0.488603 * z, 0.488603 * x, 1.092548 * x * y, 1.092548 * y * z,
             0.315392 * (3.0 * z * z - 1.0), 1.092548 * x * z, 0.546274 * (x * x - y * y))
    r = g = b = 0.0
    for k in range(9):
        r += basis[k] * sh[k, 0]
        g += basis[k] * sh[k, 1]
        b += basis[k] * sh[k, 2]
    return max(r, 0.0), max(g, 0.0), max(b, 0.0)


@njit(cache=True)
def split_sum(dfg, n_dot_v, roughness):
    """``(A, B)`` of the split-sum table at (n . v, roughness), bilinear: ``F0 A + B`` is the
    directional albedo of the specular lobe for Schlick's Fresnel."""
    size = dfg.shape[1]
    x = min(max(n_dot_v * size - 0.5, 0.0), size - 1.0)
    y = min(max(roughness * size - 0.5, 0.0), size - 1.0)
    x0, y0 = min(int(x), size - 2), min(int(y), size - 2)
    fx, fy = x - x0, y - y0
    a = (dfg[0, x0, y0] * (1 - fx) * (1 - fy) + dfg[0, x0 + 1, y0] * fx * (1 - fy) + dfg[0, x0, y0 + 1] * (1 - fx) * fy
         + dfg[0, x0 + 1, y0 + 1] * fx * fy)
    b = (dfg[1, x0, y0] * (1 - fx) * (1 - fy) + dfg[1, x0 + 1, y0] * fx * (1 - fy) + dfg[1, x0, y0 + 1] * (1 - fx) * fy
         + dfg[1, x0 + 1, y0 + 1] * fx * fy)
    return a, b


@njit(cache=True, parallel=True)
def _lookups(texels, levels, k, d, out):
    for i in prange(d.shape[0]):
        out[i, 0], out[i, 1], out[i, 2] = equirect(texels, levels, k, d[i, 0], d[i, 1], d[i, 2])


def lookup(image, d):
    """Bilinear radiance ``(P, 3)`` of an ``(h, w, 3)`` equirectangular image along the world
    directions ``d (P, 3)`` (for building the prefiltered levels)."""
    h, w = image.shape[:2]
    d = np.ascontiguousarray(np.asarray(d, np.float64).reshape(-1, 3))
    out = np.empty((len(d), 3))
    if len(d):
        _lookups(np.ascontiguousarray(image, np.float64).reshape(-1, 3), np.array([[0, w, h]], np.int64), 0, d, out)
    return out
