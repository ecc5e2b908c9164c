"""GL's fixed-function lighting, GL 2.1 section 2.14.1, evaluated per vertex in eye space.

    colour = e_m + a_m * a_scene
           + sum_i att_i * spot_i * (a_m * a_li + (n (.) l) d_m * d_li + f_i (n (.) h)^shininess s_m * s_li)

with ``att = 1 / (k_c + k_l d + k_q d^2)`` for positional lights (1 for directional),
``spot = max(-l . s, 0)^exponent`` inside the cone (0 outside, 1 for cutoff 180),
``f_i = 1`` where ``n . l > 0``, and ``h = normalize(l + (0, 0, 1))`` for an infinite
viewer or ``normalize(l - normalize(V))`` for a local one. With separate specular the
specular sum is returned apart, as the secondary colour.

Lights are rows of a ``(L, L_COUNT) float64`` array and materials rows of a
``(M, 2, M_COUNT)`` array (front, back); the slot names are below.

The sum over the lights is :func:`light_sum`, written once: GL's equation
(:func:`light_vertex`, per vertex and for GL_PHONG_WIN per fragment) and every per-pixel
shading model of :mod:`softgl.core.brdf` (the deferred stage) go through it, with
:func:`light_direction` the one attenuation and spot term.
"""
import math
from collections import namedtuple

import numpy as np
from numba import njit

# Light slots.
L_AMBIENT, L_DIFFUSE, L_SPECULAR, L_POSITION = 0, 4, 8, 12   # RGBA, RGBA, RGBA, eye-space xyzw
L_SPOT_DIRECTION = 16      # eye-space xyz, normalised
L_SPOT_EXPONENT = 19
L_SPOT_COS_CUTOFF = 20     # cos(cutoff), read where L_SPOT is set
L_CONSTANT_ATTENUATION, L_LINEAR_ATTENUATION, L_QUADRATIC_ATTENUATION = 21, 22, 23
L_SPOT = 24                # 1: a spot light (cutoff below 180); 0: light in every direction
L_COUNT = 25

# Material slots.
M_AMBIENT, M_DIFFUSE, M_SPECULAR, M_EMISSION, M_SHININESS = 0, 4, 8, 12, 16
M_COUNT = 17

# What lighting per fragment (GL_PHONG_WIN) reads: the enabled lights (L, L_COUNT), the
# material table (M, 2, M_COUNT), GL_LIGHT_MODEL_AMBIENT (4,) and each light's
# visibility (L,) (ones: GL has no shadows), all float64
PhongLights = namedtuple("PhongLights", "lights materials scene_ambient visibility")
NO_PHONG_LIGHTS = PhongLights(np.zeros((0, L_COUNT)), np.zeros((1, 2, M_COUNT)), np.zeros(4), np.ones(1))

# glColorMaterial modes.
CM_OFF, CM_AMBIENT, CM_DIFFUSE, CM_SPECULAR, CM_EMISSION, CM_AMBIENT_AND_DIFFUSE = range(6)

DEFAULT_MATERIAL = np.array([0.2, 0.2, 0.2, 1.0, 0.8, 0.8, 0.8, 1.0, 0, 0, 0, 1, 0, 0, 0, 1, 0.0])


def pack_light(ambient=(0, 0, 0, 1), diffuse=(0, 0, 0, 1), specular=(0, 0, 0, 1),
               position=(0, 0, 1, 0), spot_direction=(0, 0, -1), spot_exponent=0.0, spot_cutoff=180.0,
               constant_attenuation=1.0, linear_attenuation=0.0, quadratic_attenuation=0.0):
    """One light as a ``(L_COUNT,)`` row; position and direction already in eye space."""
    row = np.zeros(L_COUNT)
    row[L_AMBIENT:L_AMBIENT + 4] = ambient
    row[L_DIFFUSE:L_DIFFUSE + 4] = diffuse
    row[L_SPECULAR:L_SPECULAR + 4] = specular
    row[L_POSITION:L_POSITION + 4] = position
    d = np.asarray(spot_direction, np.float64)[:3]
    norm = np.linalg.norm(d)
    row[L_SPOT_DIRECTION:L_SPOT_DIRECTION + 3] = d / norm if norm > 0 else d
    row[L_SPOT_EXPONENT] = spot_exponent
    row[L_SPOT] = 0.0 if spot_cutoff == 180.0 else 1.0
    row[L_SPOT_COS_CUTOFF] = math.cos(math.radians(spot_cutoff))
    row[L_CONSTANT_ATTENUATION] = constant_attenuation
    row[L_LINEAR_ATTENUATION] = linear_attenuation
    row[L_QUADRATIC_ATTENUATION] = quadratic_attenuation
    return row


@njit(cache=True)
def _spec_power(n_dot_h, shininess):
    if n_dot_h <= 0.0:
        return 1.0 if shininess == 0.0 else 0.0
    return n_dot_h ** shininess


@njit(cache=True, inline="always")
def _param(mats, m, face, vcolor, from_color, slot, k):
    return vcolor[k] if from_color else mats[m, face, slot + k]


@njit(cache=True, inline="always")
def light_direction(lights, i, vx, vy, vz):
    """Towards light ``i`` of ``lights`` from the eye-space point ``v``: the unit vector ``l``
    and GL's ``att * spot`` factor; -1 outside a spot light's cone (the light adds nothing
    there, not even its ambient term). (The row is indexed in place: a row view per light
    and point costs a reference count in a compiled loop.)"""
    pw = lights[i, L_POSITION + 3]
    att = 1.0
    if pw != 0.0:
        lx = lights[i, L_POSITION] / pw - vx
        ly = lights[i, L_POSITION + 1] / pw - vy
        lz = lights[i, L_POSITION + 2] / pw - vz
        d = math.sqrt(lx * lx + ly * ly + lz * lz)
        if d > 0.0:
            lx, ly, lz = lx / d, ly / d, lz / d
        att = 1.0 / (lights[i, L_CONSTANT_ATTENUATION] + lights[i, L_LINEAR_ATTENUATION] * d
                     + lights[i, L_QUADRATIC_ATTENUATION] * d * d)
    else:
        lx, ly, lz = lights[i, L_POSITION], lights[i, L_POSITION + 1], lights[i, L_POSITION + 2]
        d = math.sqrt(lx * lx + ly * ly + lz * lz)
        if d > 0.0:
            lx, ly, lz = lx / d, ly / d, lz / d
    if lights[i, L_SPOT] != 0.0:
        s_dot = -(lx * lights[i, L_SPOT_DIRECTION] + ly * lights[i, L_SPOT_DIRECTION + 1]
                  + lz * lights[i, L_SPOT_DIRECTION + 2])
        if s_dot < lights[i, L_SPOT_COS_CUTOFF]:
            return lx, ly, lz, -1.0
        att *= max(s_dot, 0.0) ** lights[i, L_SPOT_EXPONENT]
    return lx, ly, lz, att


@njit(cache=True, inline="always")
def gl_lobes(nx, ny, nz, lx, ly, lz, ex, ey, ez, p, dr, dg, db, sr, sg, sb, shininess, roughness, metallic):
    """GL's two lobes for :func:`light_sum` (GL 2.1 section 2.14.1): ``(n . l) d`` and
    ``f (n . h)^shininess s``, ``h`` the half vector of ``l`` and the viewer ``e``; ``f`` is 1
    where ``n . l > 0``, and both are 0 elsewhere. ``p``, the roughness and metallic go unread."""
    n_dot_l = nx * lx + ny * ly + nz * lz
    if n_dot_l <= 0.0:
        return 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
    hx, hy, hz = lx + ex, ly + ey, lz + ez
    hl = math.sqrt(hx * hx + hy * hy + hz * hz)
    spec = _spec_power((nx * hx + ny * hy + nz * hz) / hl if hl > 0.0 else 0.0, shininess)
    return n_dot_l * dr, n_dot_l * dg, n_dot_l * db, spec * sr, spec * sg, spec * sb


@njit(cache=True, inline="always")
def light_sum(lobes, lights, vis, p, vx, vy, vz, nx, ny, nz, ex, ey, ez, ar, ag, ab, dr, dg, db, sr, sg, sb,
              shininess, roughness, metallic):
    """The lighting sum, the one every lit point of softgl goes through:

        sum_i att_i spot_i (a (x) a_i + vis_i (d_i (x) diffuse_i + s_i (x) specular_i))

    at the eye-space point ``v`` with unit normal ``n``, towards the viewer ``e``, each
    light's diffuse and specular dimmed by its visibility ``vis[i]`` (1 unshadowed). The
    lobes ``(d_i, s_i)`` (``kd``, ``ks`` below) are the compiled function ``lobes`` of (n, l, e, the parameter row
    ``p``, the diffuse colour ``d``, the specular colour ``s``, shininess, roughness,
    metallic): :func:`gl_lobes` for GL's equation, :func:`softgl.core.brdf.model_lobes` for
    the per-pixel models (a caller compiles only the lobes it passes). Returns the ambient
    and diffuse sum and the specular sum apart, RGB each.
    """
    r = g = b = spec_r = spec_g = spec_b = 0.0       # the ambient and diffuse sum; the specular sum
    for i in range(lights.shape[0]):
        lx, ly, lz, att = light_direction(lights, i, vx, vy, vz)
        if att < 0.0:
            continue
        r += att * ar * lights[i, L_AMBIENT]
        g += att * ag * lights[i, L_AMBIENT + 1]
        b += att * ab * lights[i, L_AMBIENT + 2]
        w = att * vis[i]
        if w <= 0.0:
            continue
        # kd: the diffuse lobe, ks: the specular lobe (RGB each)
        kdr, kdg, kdb, ksr, ksg, ksb = lobes(nx, ny, nz, lx, ly, lz, ex, ey, ez, p, dr, dg, db, sr, sg, sb,
                                             shininess, roughness, metallic)
        r += w * kdr * lights[i, L_DIFFUSE]
        g += w * kdg * lights[i, L_DIFFUSE + 1]
        b += w * kdb * lights[i, L_DIFFUSE + 2]
        spec_r += w * ksr * lights[i, L_SPECULAR]
        spec_g += w * ksg * lights[i, L_SPECULAR + 1]
        spec_b += w * ksb * lights[i, L_SPECULAR + 2]
    return r, g, b, spec_r, spec_g, spec_b


@njit(cache=True, inline="always")
def light_vertex(vx, vy, vz, nx, ny, nz, mats, m, face, vcolor, cm_mode, lights, vis, scene_ambient, local_viewer,
                 separate):
    """GL's lighting equation (the module's docstring) at one vertex or fragment and face.

    ``(vx, vy, vz)`` is the eye-space position, ``n`` the (already face-oriented)
    eye-space normal, ``mats[m, face]`` the face's ``(M_COUNT,)`` material row (indexed in
    place: a row view per vertex costs two atomic reference counts) and ``vcolor`` the vertex
    colour, which stands in for the ``cm_mode`` material parameter (glColorMaterial);
    ``vis`` each light's visibility (ones but where shadow maps dim a light).
    Returns ``(r, g, b, a, sr, sg, sb)``: the primary colour and, when ``separate``, the
    specular sum apart (else it is in the primary colour and the last three are 0).
    """
    c_amb = cm_mode == CM_AMBIENT or cm_mode == CM_AMBIENT_AND_DIFFUSE
    c_dif = cm_mode == CM_DIFFUSE or cm_mode == CM_AMBIENT_AND_DIFFUSE
    c_spe = cm_mode == CM_SPECULAR
    c_emi = cm_mode == CM_EMISSION
    ar, ag, ab = _param(mats, m, face, vcolor, c_amb, M_AMBIENT, 0), _param(mats, m, face, vcolor, c_amb, M_AMBIENT, 1), _param(mats, m, face, vcolor, c_amb, M_AMBIENT, 2)
    dr, dg, db = _param(mats, m, face, vcolor, c_dif, M_DIFFUSE, 0), _param(mats, m, face, vcolor, c_dif, M_DIFFUSE, 1), _param(mats, m, face, vcolor, c_dif, M_DIFFUSE, 2)
    da = _param(mats, m, face, vcolor, c_dif, M_DIFFUSE, 3)
    pr, pg, pb = _param(mats, m, face, vcolor, c_spe, M_SPECULAR, 0), _param(mats, m, face, vcolor, c_spe, M_SPECULAR, 1), _param(mats, m, face, vcolor, c_spe, M_SPECULAR, 2)
    # Direction to the viewer for a local viewer
    if local_viewer:
        vlen = math.sqrt(vx * vx + vy * vy + vz * vz)
        ex, ey, ez = (-vx / vlen, -vy / vlen, -vz / vlen) if vlen > 0.0 else (0.0, 0.0, 1.0)
    else:
        ex, ey, ez = 0.0, 0.0, 1.0
    lr, lg, lb, sr, sg, sb = light_sum(gl_lobes, lights, vis, mats, vx, vy, vz, nx, ny, nz, ex, ey, ez, ar, ag, ab,
                                       dr, dg, db, pr, pg, pb, mats[m, face, M_SHININESS], 0.0, 0.0)
    r = _param(mats, m, face, vcolor, c_emi, M_EMISSION, 0) + ar * scene_ambient[0] + lr
    g = _param(mats, m, face, vcolor, c_emi, M_EMISSION, 1) + ag * scene_ambient[1] + lg
    b = _param(mats, m, face, vcolor, c_emi, M_EMISSION, 2) + ab * scene_ambient[2] + lb
    if not separate:
        r, g, b = r + sr, g + sg, b + sb
        sr = sg = sb = 0.0
    return (min(max(r, 0.0), 1.0), min(max(g, 0.0), 1.0), min(max(b, 0.0), 1.0), min(max(da, 0.0), 1.0),
            min(max(sr, 0.0), 1.0), min(max(sg, 0.0), 1.0), min(max(sb, 0.0), 1.0))
