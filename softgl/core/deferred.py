"""Per-pixel lighting: GL's lighting sum with any :mod:`softgl.core.brdf` model, evaluated at
each visible point (deferred shading over a G-buffer of covered pixels).

    colour = emission + ambient (a_scene + sum_i att_i spot_i a_i)
           + sum_i att_i spot_i vis_i (d (x) diffuse_i + s (x) specular_i)

``att`` and ``spot`` are GL's (GL 2.1 section 2.14.1, the same terms as
:func:`softgl.core.lighting.light_vertex`), ``(d, s)`` the model's two lobes and ``vis``
the light's shadow visibility at the pixel (1 unshadowed). With the Blinn-Phong model and
the material's GL colours this is GL's equation evaluated per pixel (Phong shading).
"""
import math

import numpy as np
from numba import njit, prange

from .brdf import shade
from .lighting import L_AMBIENT, L_DIFFUSE, L_SPECULAR, light_direction


@njit(cache=True, parallel=True)
def _shade_pixels(p_eye, n_eye, base, ambient, emission, rough_metal, mat_idx, params, lights, visibility,
                  scene_ambient, local_viewer, out):
    for i in prange(p_eye.shape[0]):
        px, py, pz = p_eye[i, 0], p_eye[i, 1], p_eye[i, 2]
        nx, ny, nz = n_eye[i, 0], n_eye[i, 1], n_eye[i, 2]
        if local_viewer:
            d = math.sqrt(px * px + py * py + pz * pz)
            vx, vy, vz = (-px / d, -py / d, -pz / d) if d > 0.0 else (0.0, 0.0, 1.0)
        else:
            vx, vy, vz = 0.0, 0.0, 1.0
        p = params[mat_idx[i]]
        ar, ag, ab = ambient[i, 0], ambient[i, 1], ambient[i, 2]
        r = emission[i, 0] + ar * scene_ambient[0]
        g = emission[i, 1] + ag * scene_ambient[1]
        b = emission[i, 2] + ab * scene_ambient[2]
        for k in range(lights.shape[0]):
            L = lights[k]
            lx, ly, lz, att = light_direction(L, px, py, pz)
            if att < 0.0:
                continue
            r += att * ar * L[L_AMBIENT]
            g += att * ag * L[L_AMBIENT + 1]
            b += att * ab * L[L_AMBIENT + 2]
            v = visibility[k, i] * att
            if v <= 0.0:
                continue
            dr, dg, db, sr, sg, sb = shade(nx, ny, nz, lx, ly, lz, vx, vy, vz, p, base[i, 0], base[i, 1], base[i, 2],
                                           rough_metal[i, 0], rough_metal[i, 1])
            r += v * (dr * L[L_DIFFUSE] + sr * L[L_SPECULAR])
            g += v * (dg * L[L_DIFFUSE + 1] + sg * L[L_SPECULAR + 1])
            b += v * (db * L[L_DIFFUSE + 2] + sb * L[L_SPECULAR + 2])
        out[i, 0], out[i, 1], out[i, 2] = r, g, b


def shade_pixels(p_eye, n_eye, base, ambient, emission, rough_metal, mat_idx, params, lights, visibility,
                 scene_ambient, local_viewer=True):
    """Light ``P`` visible points.

    Parameters
    ----------
    p_eye, n_eye : (P, 3) float64
        Eye-space positions and unit normals (facing the viewer).
    base, ambient, emission : (P, 3) float64
        Per point: the model's base (diffuse) colour, the ambient reflectance, the emitted colour.
    rough_metal : (P, 2) float64
        Per point: roughness and metallic (for the models that read them).
    mat_idx : (P,) int32
        Rows of ``params``.
    params : (M, brdf.P_COUNT) float64
    lights : (L, LIGHT_SIZE) float64, eye space (:func:`softgl.core.lighting.pack_light`).
    visibility : (L, P) float32, each light's shadow visibility in [0, 1].
    scene_ambient : (3,) float64

    Returns
    -------
    (P, 3) float64, linear and unclamped.
    """
    out = np.empty((len(p_eye), 3))
    if len(p_eye):
        _shade_pixels(np.ascontiguousarray(p_eye, np.float64), np.ascontiguousarray(n_eye, np.float64),
                      np.ascontiguousarray(base, np.float64), np.ascontiguousarray(ambient, np.float64),
                      np.ascontiguousarray(emission, np.float64), np.ascontiguousarray(rough_metal, np.float64),
                      np.ascontiguousarray(mat_idx, np.int32),
                      np.ascontiguousarray(params, np.float64), np.ascontiguousarray(lights, np.float64),
                      np.ascontiguousarray(visibility, np.float32), np.asarray(scene_ambient, np.float64)[:3],
                      bool(local_viewer), out)
    return out
