"""GL's fixed-function lighting, GL 2.1 section 2.14.1, evaluated per vertex in eye space.

    colour = e_m + a_m * a_scene
           + sum_i att_i * spot_i * (a_m * a_li + (n (.) l) d_m * d_li + f_i (n (.) h)^shininess s_m * s_li)

with ``att = 1 / (k_c + k_l d + k_q d^2)`` for positional lights (1 for directional),
``spot = max(-l . s, 0)^exponent`` inside the cone (0 outside, 1 for cutoff 180),
``f_i = 1`` where ``n . l > 0``, and ``h = normalize(l + (0, 0, 1))`` for an infinite
viewer or ``normalize(l - normalize(V))`` for a local one. With separate specular the
specular sum is returned apart, as the secondary colour.

Lights are rows of a ``(L, LIGHT_SIZE) float64`` array and materials rows of a
``(M, 2, MATERIAL_SIZE)`` array (front, back); the slot names are below.
"""
import math
from collections import namedtuple

import numpy as np
from numba import njit

# Light slots.
L_AMBIENT, L_DIFFUSE, L_SPECULAR, L_POSITION = 0, 4, 8, 12   # RGBA, RGBA, RGBA, eye-space xyzw
L_SPOT_DIRECTION = 16      # eye-space xyz, normalised
L_SPOT_EXPONENT = 19
L_SPOT_COS_CUTOFF = 20     # cos(cutoff); -2 marks cutoff 180 (no spot)
L_CONSTANT_ATTENUATION, L_LINEAR_ATTENUATION, L_QUADRATIC_ATTENUATION = 21, 22, 23
LIGHT_SIZE = 24

# Material slots.
M_AMBIENT, M_DIFFUSE, M_SPECULAR, M_EMISSION, M_SHININESS = 0, 4, 8, 12, 16
MATERIAL_SIZE = 17

# What lighting per fragment (GL_PHONG_WIN) reads: the enabled lights (L, LIGHT_SIZE), the
# material table (M, 2, MATERIAL_SIZE) and GL_LIGHT_MODEL_AMBIENT (4,), all float64
PhongLights = namedtuple("PhongLights", "lights materials scene_ambient")
NO_PHONG_LIGHTS = PhongLights(np.zeros((0, LIGHT_SIZE)), np.zeros((1, 2, MATERIAL_SIZE)), np.zeros(4))

# glColorMaterial modes.
CM_OFF, CM_AMBIENT, CM_DIFFUSE, CM_SPECULAR, CM_EMISSION, CM_AMBIENT_AND_DIFFUSE = range(6)

DEFAULT_MATERIAL = np.array([0.2, 0.2, 0.2, 1.0, 0.8, 0.8, 0.8, 1.0, 0, 0, 0, 1, 0, 0, 0, 1, 0.0])


def pack_light(ambient=(0, 0, 0, 1), diffuse=(0, 0, 0, 1), specular=(0, 0, 0, 1),
               position=(0, 0, 1, 0), spot_direction=(0, 0, -1), spot_exponent=0.0, spot_cutoff=180.0,
               constant_attenuation=1.0, linear_attenuation=0.0, quadratic_attenuation=0.0):
    """One light as a ``(LIGHT_SIZE,)`` row; position and direction already in eye space."""
    row = np.zeros(LIGHT_SIZE)
    row[L_AMBIENT:L_AMBIENT + 4] = ambient
    row[L_DIFFUSE:L_DIFFUSE + 4] = diffuse
    row[L_SPECULAR:L_SPECULAR + 4] = specular
    row[L_POSITION:L_POSITION + 4] = position
    d = np.asarray(spot_direction, np.float64)[:3]
    norm = np.linalg.norm(d)
    row[L_SPOT_DIRECTION:L_SPOT_DIRECTION + 3] = d / norm if norm > 0 else d
    row[L_SPOT_EXPONENT] = spot_exponent
    row[L_SPOT_COS_CUTOFF] = -2.0 if spot_cutoff == 180.0 else math.cos(math.radians(spot_cutoff))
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
def _param(mat, vcolor, from_color, slot, k):
    return vcolor[k] if from_color else mat[slot + k]


@njit(cache=True, inline="always")
def light_direction(L, vx, vy, vz):
    """Towards light ``L`` from the eye-space point ``v``: the unit vector ``l`` and GL's
    ``att * spot`` factor; -1 outside a spot light's cone (the light adds nothing there,
    not even its ambient term)."""
    pw = L[L_POSITION + 3]
    att = 1.0
    if pw != 0.0:
        lx, ly, lz = L[L_POSITION] / pw - vx, L[L_POSITION + 1] / pw - vy, L[L_POSITION + 2] / pw - vz
        d = math.sqrt(lx * lx + ly * ly + lz * lz)
        if d > 0.0:
            lx, ly, lz = lx / d, ly / d, lz / d
        att = 1.0 / (L[L_CONSTANT_ATTENUATION] + L[L_LINEAR_ATTENUATION] * d + L[L_QUADRATIC_ATTENUATION] * d * d)
    else:
        lx, ly, lz = L[L_POSITION], L[L_POSITION + 1], L[L_POSITION + 2]
        d = math.sqrt(lx * lx + ly * ly + lz * lz)
        if d > 0.0:
            lx, ly, lz = lx / d, ly / d, lz / d
    cos_cutoff = L[L_SPOT_COS_CUTOFF]
    if cos_cutoff > -1.5:
        s_dot = -(lx * L[L_SPOT_DIRECTION] + ly * L[L_SPOT_DIRECTION + 1] + lz * L[L_SPOT_DIRECTION + 2])
        if s_dot < cos_cutoff:
            return lx, ly, lz, -1.0
        att *= max(s_dot, 0.0) ** L[L_SPOT_EXPONENT]
    return lx, ly, lz, att


@njit(cache=True, inline="always")
def light_vertex(vx, vy, vz, nx, ny, nz, mat, vcolor, cm_mode, lights, scene_ambient, local_viewer, separate):
    """Evaluate the lighting equation for one vertex and one face.

    ``(vx, vy, vz)`` is the eye-space position, ``n`` the (already face-oriented)
    eye-space normal, ``mat`` the face's ``(MATERIAL_SIZE,)`` row and ``vcolor`` the vertex
    colour, which stands in for the ``cm_mode`` material parameter (glColorMaterial).
    Returns ``(r, g, b, a, sr, sg, sb)``: the primary colour and, when ``separate``, the
    specular sum apart (else it is in the primary colour and the last three are 0).
    """
    c_amb = cm_mode == CM_AMBIENT or cm_mode == CM_AMBIENT_AND_DIFFUSE
    c_dif = cm_mode == CM_DIFFUSE or cm_mode == CM_AMBIENT_AND_DIFFUSE
    c_spe = cm_mode == CM_SPECULAR
    c_emi = cm_mode == CM_EMISSION
    ar, ag, ab = _param(mat, vcolor, c_amb, M_AMBIENT, 0), _param(mat, vcolor, c_amb, M_AMBIENT, 1), _param(mat, vcolor, c_amb, M_AMBIENT, 2)
    dr, dg, db = _param(mat, vcolor, c_dif, M_DIFFUSE, 0), _param(mat, vcolor, c_dif, M_DIFFUSE, 1), _param(mat, vcolor, c_dif, M_DIFFUSE, 2)
    da = _param(mat, vcolor, c_dif, M_DIFFUSE, 3)
    pr, pg, pb = _param(mat, vcolor, c_spe, M_SPECULAR, 0), _param(mat, vcolor, c_spe, M_SPECULAR, 1), _param(mat, vcolor, c_spe, M_SPECULAR, 2)
    shininess = mat[M_SHININESS]
    r = _param(mat, vcolor, c_emi, M_EMISSION, 0) + ar * scene_ambient[0]
    g = _param(mat, vcolor, c_emi, M_EMISSION, 1) + ag * scene_ambient[1]
    b = _param(mat, vcolor, c_emi, M_EMISSION, 2) + ab * scene_ambient[2]
    sr = sg = sb = 0.0
    # Direction to the viewer for a local viewer
    if local_viewer:
        vlen = math.sqrt(vx * vx + vy * vy + vz * vz)
        ex, ey, ez = (-vx / vlen, -vy / vlen, -vz / vlen) if vlen > 0.0 else (0.0, 0.0, 1.0)
    else:
        ex, ey, ez = 0.0, 0.0, 1.0
    for i in range(lights.shape[0]):
        L = lights[i]
        lx, ly, lz, att = light_direction(L, vx, vy, vz)
        if att < 0.0:
            continue
        n_dot_l = nx * lx + ny * ly + nz * lz
        dif = max(n_dot_l, 0.0)
        r += att * (ar * L[L_AMBIENT] + dif * dr * L[L_DIFFUSE])
        g += att * (ag * L[L_AMBIENT + 1] + dif * dg * L[L_DIFFUSE + 1])
        b += att * (ab * L[L_AMBIENT + 2] + dif * db * L[L_DIFFUSE + 2])
        if n_dot_l > 0.0:
            hx, hy, hz = lx + ex, ly + ey, lz + ez
            hl = math.sqrt(hx * hx + hy * hy + hz * hz)
            n_dot_h = (nx * hx + ny * hy + nz * hz) / hl if hl > 0.0 else 0.0
            p = att * _spec_power(n_dot_h, shininess)
            sr += p * pr * L[L_SPECULAR]
            sg += p * pg * L[L_SPECULAR + 1]
            sb += p * pb * L[L_SPECULAR + 2]
    if not separate:
        r, g, b = r + sr, g + sg, b + sb
        sr = sg = sb = 0.0
    return (min(max(r, 0.0), 1.0), min(max(g, 0.0), 1.0), min(max(b, 0.0), 1.0), min(max(da, 0.0), 1.0),
            min(max(sr, 0.0), 1.0), min(max(sg, 0.0), 1.0), min(max(sb, 0.0), 1.0))
