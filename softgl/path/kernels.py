"""Numba kernels of the wavefront's per-hit work: the frame at each hit, and next-event
estimation's sample of an emissive triangle. Each loops over a batch of hits once, in
place of a dozen NumPy passes with their temporaries, without the GIL (a render traces its
chunks of rays on several threads)."""
import math

import numpy as np
from numba import njit

from ..core.fragment import fog_factor
from ..core.sampling import sample_level
from ..core.texture import LINEAR, U_LEVEL_ROW, U_MAG_FILTER


@njit(cache=True, nogil=True)
def hit_frames(verts, normals, face_normal, prim, t, bu, bv, o, d):
    """At each hit ``(triangle, distance, barycentrics)`` of rays ``(o, d)``: the point ``p``,
    whether the ray met the triangle's front, the geometric normal on the ray's side ``gn``,
    the interpolated vertex normal ``sn`` (unit, not yet turned to the ray's side) and the
    first barycentric weight ``w0``."""
    k = len(prim)
    p, gn, sn = np.empty((k, 3)), np.empty((k, 3)), np.empty((k, 3))
    front, w0 = np.empty(k, np.bool_), np.empty(k)
    for i in range(k):
        f = prim[i]
        b1, b2 = np.float64(bu[i]), np.float64(bv[i])
        b0 = 1.0 - b1 - b2
        w0[i] = b0
        nx, ny, nz = face_normal[f, 0], face_normal[f, 1], face_normal[f, 2]
        facing = nx * d[i, 0] + ny * d[i, 1] + nz * d[i, 2] < 0.0
        front[i] = facing
        s = 1.0 if facing else -1.0
        length = 0.0
        for c in range(3):
            p[i, c] = o[i, c] + t[i] * d[i, c]
            gn[i, c] = s * face_normal[f, c]
            sn[i, c] = normals[f, 0, c] * b0 + normals[f, 1, c] * b1 + normals[f, 2, c] * b2
            length += sn[i, c] * sn[i, c]
        length = max(math.sqrt(length), 1e-30)
        for c in range(3):
            sn[i, c] /= length
    return p, front, gn, sn, w0


@njit(cache=True, nogil=True)
def oriented(sn, gn, front):
    """The shading normal on the ray's side, or the geometric one where it tilts past it."""
    k = len(sn)
    n = np.empty((k, 3))
    for i in range(k):
        s = 1.0 if front[i] else -1.0
        dot = s * (sn[i, 0] * gn[i, 0] + sn[i, 1] * gn[i, 1] + sn[i, 2] * gn[i, 2])
        for c in range(3):
            n[i, c] = s * sn[i, c] if dot > 0.0 else gn[i, c]
    return n


@njit(cache=True, nogil=True)
def emitter_samples(u, cdf, emitters, verts, face_normal, start, n, gn, eps):
    """A point on one emissive triangle per hit, picked by ``cdf`` (area x luminance) with
    ``u[:, 0]`` and uniform on it with ``u[:, 1:]``: the triangle, the point's barycentric
    weights ``(b1, b2)``, the unit direction to the point, its distance, the cosines at the hit
    (shading normal) and at the emitter, and whether the sample can light the hit (both
    facing, above the geometric surface)."""
    k = len(u)
    e = np.empty(k, np.int64)
    bary = np.empty((k, 2))
    l, dist, cos_s, cos_q = np.empty((k, 3)), np.empty(k), np.empty(k), np.empty(k)
    ok = np.empty(k, np.bool_)
    total = cdf[-1]
    for i in range(k):
        j = min(np.searchsorted(cdf, u[i, 0] * total, side="right"), len(emitters) - 1)
        f = emitters[j]
        e[i] = f
        su = math.sqrt(u[i, 1])
        b0, b1 = 1.0 - su, u[i, 2] * su
        b2 = 1.0 - b0 - b1
        bary[i, 0], bary[i, 1] = b1, b2
        r = 0.0
        for c in range(3):
            l[i, c] = verts[f, 0, c] * b0 + verts[f, 1, c] * b1 + verts[f, 2, c] * b2 - start[i, c]
            r += l[i, c] * l[i, c]
        r = math.sqrt(r)
        dist[i] = r
        inv = 1.0 / max(r, 1e-300)
        for c in range(3):
            l[i, c] *= inv
        cos_s[i] = n[i, 0] * l[i, 0] + n[i, 1] * l[i, 1] + n[i, 2] * l[i, 2]
        cos_q[i] = -(face_normal[f, 0] * l[i, 0] + face_normal[f, 1] * l[i, 1] + face_normal[f, 2] * l[i, 2])
        above = gn[i, 0] * l[i, 0] + gn[i, 1] * l[i, 1] + gn[i, 2] * l[i, 2] > 0.0
        ok[i] = cos_s[i] > 0.0 and cos_q[i] > 0.0 and r > eps and above
    return e, bary, l, dist, cos_s, cos_q, ok


@njit(cache=True, nogil=True)
def fog_factors(mode, z, start, end, density):
    """GL's fog factor at each eye-space depth ``z`` (mode: ``core.state``'s FOG_*)."""
    out = np.empty(len(z))
    for i in range(len(z)):
        out[i] = fog_factor(mode, z[i], start, end, density)
    return out


@njit(cache=True, nogil=True)
def texels_at(texels, levels, ui, uf, units, st):
    """``(k, 4)`` RGBA of texture unit ``units[i]`` at ``st[i]``: level 0 filtered by the
    unit's magnification filter, with its wrap modes and border (the rasterizer's sampling;
    no mipmaps: a pixel's many samples average its footprint)."""
    k = len(units)
    out = np.empty((k, 4))
    for i in range(k):
        u = units[i]
        r, g, b, a = sample_level(texels, levels, ui[u, U_LEVEL_ROW], ui[u, U_MAG_FILTER] == LINEAR, st[i, 0],
                                  st[i, 1], u, ui, uf)
        out[i, 0], out[i, 1], out[i, 2], out[i, 3] = r, g, b, a
    return out
