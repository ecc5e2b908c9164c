"""Shadow-map lookups: percentage-closer filtering (PCF) of depth maps rendered from a light.

A light's maps are rows of one stack: a directional or spot light has one, a point light
six (a cube: +x, -x, +y, -y, +z, -z), the face chosen by the major axis from the light to
the point. :class:`ShadowMaps` holds the stack and, per light, which rows are its maps.
"""
from collections import namedtuple

import numpy as np
from numba import njit

# depth (S, n, n) float32 window depths, rows bottom first; clip_from_world (S, 4, 4);
# texel (S,) the world size of a texel (at distance 1 for a perspective map);
# perspective (S,) 1 for a perspective map; first/count (L,) the light's maps (count 0: none);
# origin (L, 3) the light's world position (cube maps); bias, pcf radius, normal offset in texels
ShadowMaps = namedtuple("ShadowMaps", "depth clip_from_world texel perspective first count origin bias radius "
                                      "offset_texels")


def no_shadow_maps(n_lights):
    return ShadowMaps(np.ones((1, 1, 1), np.float32), np.zeros((1, 4, 4)), np.zeros(1), np.zeros(1, np.int64),
                      np.zeros(n_lights, np.int64), np.zeros(n_lights, np.int64), np.zeros((n_lights, 3)), 0.0, 0, 0.0)


@njit(cache=True)
def _pcf(depth, clip_from_world, k, texel, perspective, bias, radius, offset_texels, px, py, pz, nx, ny, nz):
    """The lit share of the ``(2 r + 1)^2`` texels of map ``k`` around the world point ``p``
    moved ``offset_texels`` texels along its normal ``n``; 1 outside the map. (It takes the
    arrays it reads, not the ShadowMaps: a compiled call passes each array of a group by
    value, and this one is made per pixel and light.)"""
    size = depth.shape[1]
    m = clip_from_world
    w0 = m[k, 3, 0] * px + m[k, 3, 1] * py + m[k, 3, 2] * pz + m[k, 3, 3]
    step = offset_texels * texel * (abs(w0) if perspective else 1.0)
    px, py, pz = px + nx * step, py + ny * step, pz + nz * step
    w = m[k, 3, 0] * px + m[k, 3, 1] * py + m[k, 3, 2] * pz + m[k, 3, 3]
    if w <= 0.0:
        return 1.0
    x = (m[k, 0, 0] * px + m[k, 0, 1] * py + m[k, 0, 2] * pz + m[k, 0, 3]) / w
    y = (m[k, 1, 0] * px + m[k, 1, 1] * py + m[k, 1, 2] * pz + m[k, 1, 3]) / w
    if abs(x) > 1.0 or abs(y) > 1.0:
        return 1.0
    z = 0.5 * (m[k, 2, 0] * px + m[k, 2, 1] * py + m[k, 2, 2] * pz + m[k, 2, 3]) / w + 0.5 - bias
    ix = int(np.floor((x * 0.5 + 0.5) * size))
    iy = int(np.floor((y * 0.5 + 0.5) * size))
    lit = 0
    for dy in range(-radius, radius + 1):
        yy = min(max(iy + dy, 0), size - 1)
        for dx in range(-radius, radius + 1):
            xx = min(max(ix + dx, 0), size - 1)
            if z <= depth[k, yy, xx]:
                lit += 1
    return lit / ((2 * radius + 1) * (2 * radius + 1))


@njit(cache=True, forceinline=True)
def visibility(maps, light, px, py, pz, nx, ny, nz):
    """The share of ``light`` reaching the world point ``p`` with unit normal ``n`` (1 for a
    light without maps)."""
    count = maps.count[light]
    if count == 0:
        return 1.0
    k = maps.first[light]
    if count == 6:
        dx, dy, dz = px - maps.origin[light, 0], py - maps.origin[light, 1], pz - maps.origin[light, 2]
        ax, ay, az = abs(dx), abs(dy), abs(dz)
        if ax >= ay and ax >= az:
            k += 0 if dx >= 0.0 else 1
        elif ay >= az:
            k += 2 if dy >= 0.0 else 3
        else:
            k += 4 if dz >= 0.0 else 5
    return _pcf(maps.depth, maps.clip_from_world, k, maps.texel[k], maps.perspective[k], maps.bias, maps.radius,
                maps.offset_texels, px, py, pz, nx, ny, nz)
