"""The shading models of :mod:`softgl.core.brdf` as path-tracing BSDFs: evaluated by
``brdf.shade`` itself (so a traced surface reflects exactly what the rasterizer's per-pixel
frame shows it reflecting), importance sampled, with the pdf of the sampling.

Each model is sampled as a mixture of a cosine lobe and, where it has one, a glossy lobe
picked with probability ``p_glossy`` (the glossy share of the two lobes' luminance):

=================  ==========================================================================
model              glossy lobe (pdf over solid angle)
=================  ==========================================================================
Lambert,           none: the cosine lobe ``(n . wi) / pi``
Oren-Nayar,
Minnaert
Phong              ``(e + 1) / (2 pi) (r . wi)^e`` about the mirror direction ``r`` of ``wo``
Blinn-Phong        half vectors ``(e + 1) / (2 pi) (n . h)^e``, so ``wi`` has that
                   ``/ (4 wo . h)``
Cook-Torrance      GGX: the visible normals (Heitz 2018), ``G1(wo) D(h) / (4 n . wo)``;
                   Beckmann: ``D(h) (n . h) / (4 wo . h)``
glTF PBR           GGX's visible normals, alpha = roughness^2 (glTF's remapping)
=================  ==========================================================================

``e`` is the shininess. The expressive models (toon, Gooch) and wrap lighting describe no
reflectance light could be transported by; :class:`softgl.path.Triangles` traces them as
Lambertian surfaces of their base colour and says so.

Both kernels work on batches of hits: ``n`` shading normals, ``wo`` unit directions towards
the viewer, ``mat`` each hit's row of ``params`` (``brdf.P_COUNT`` wide), ``base`` its base
colour. They write ``f cos`` (the BSDF times ``n . wi``: ``shade / pi``) rather than ``f``,
since every estimator multiplies by the cosine anyway and ``shade`` returns the product.
"""
import math

import numpy as np
from numba import njit

from ..core import brdf

LOBE_NONE, LOBE_PHONG, LOBE_BLINN, LOBE_GGX, LOBE_BECKMANN = range(5)
TWO_PI = 2.0 * math.pi


@njit(cache=True, inline="always")
def _lum(r, g, b):
    return 0.2126 * r + 0.7152 * g + 0.0722 * b


@njit(cache=True)
def lobe(p, br, bg, bb, rough, metal):
    """``(kind, exponent or alpha, p_glossy)`` of a material row, base colour, roughness and
    metallic (the row's, or scaled by a metallic-roughness texture at the hit)."""
    model = int(p[brdf.P_MODEL])
    spec = _lum(p[brdf.P_SPEC_R], p[brdf.P_SPEC_G], p[brdf.P_SPEC_B])
    base = _lum(br, bg, bb)
    if model == brdf.MODEL_PHONG or model == brdf.MODEL_BLINN_PHONG:
        kind = LOBE_PHONG if model == brdf.MODEL_PHONG else LOBE_BLINN
        return kind, p[brdf.P_SHININESS], spec / (base + spec) if spec > 0.0 else 0.0
    if model == brdf.MODEL_COOK_TORRANCE:
        kind = LOBE_GGX if int(p[brdf.P_DISTRIBUTION]) == brdf.DIST_GGX else LOBE_BECKMANN
        diffuse = _lum((1.0 - p[brdf.P_SPEC_R]) * br, (1.0 - p[brdf.P_SPEC_G]) * bg, (1.0 - p[brdf.P_SPEC_B]) * bb)
        return kind, max(rough, 1e-3), spec / (diffuse + spec) if spec > 0.0 else 0.0
    if model == brdf.MODEL_GLTF:
        m = metal
        f0 = 0.04 * (1.0 - m) + base * m
        # Fresnel brightens the glossy lobe towards grazing: give it at least a quarter
        return LOBE_GGX, max(rough, 1e-3) ** 2, max(f0 / (base * (1.0 - m) + f0), 0.25)
    return LOBE_NONE, 0.0, 0.0


@njit(cache=True, inline="always")
def _frame(nx, ny, nz):
    """Unit tangents completing ``n`` to a right-handed basis (Duff et al. 2017)."""
    sign = 1.0 if nz >= 0.0 else -1.0
    a = -1.0 / (sign + nz)
    b = nx * ny * a
    return (1.0 + sign * nx * nx * a, sign * b, -sign * nx), (b, sign + ny * ny * a, -ny)


@njit(cache=True, inline="always")
def _about(nx, ny, nz, cos_t, phi):
    """The direction at angle ``acos(cos_t)`` from ``n``, turned ``phi`` about it."""
    t, s = _frame(nx, ny, nz)
    sin_t = math.sqrt(max(0.0, 1.0 - cos_t * cos_t))
    x, y = sin_t * math.cos(phi), sin_t * math.sin(phi)
    return (x * t[0] + y * s[0] + cos_t * nx, x * t[1] + y * s[1] + cos_t * ny, x * t[2] + y * s[2] + cos_t * nz)


@njit(cache=True, inline="always")
def _ggx_g1(cos_v, alpha):
    if cos_v <= 0.0:
        return 0.0
    a2 = alpha * alpha
    return 2.0 * cos_v / (cos_v + math.sqrt(a2 + (1.0 - a2) * cos_v * cos_v))


@njit(cache=True)
def lobe_pdf(kind, e, nx, ny, nz, ox, oy, oz, ix, iy, iz):
    """The glossy lobe's pdf of ``wi`` over solid angle (the whole sphere: samples may fall
    below the surface, where the BSDF is 0)."""
    cos_o = nx * ox + ny * oy + nz * oz
    if kind == LOBE_PHONG:
        c = 2.0 * cos_o * (nx * ix + ny * iy + nz * iz) - (ox * ix + oy * iy + oz * iz)      # r . wi
        if c <= 0.0:
            return 0.0
        return (e + 1.0) / TWO_PI * c ** e
    hx, hy, hz = ox + ix, oy + iy, oz + iz
    hn = math.sqrt(hx * hx + hy * hy + hz * hz)
    if hn == 0.0:
        return 0.0
    hx, hy, hz = hx / hn, hy / hn, hz / hn
    cos_h = nx * hx + ny * hy + nz * hz
    oh = ox * hx + oy * hy + oz * hz
    if cos_h <= 0.0 or oh <= 0.0:
        return 0.0
    if kind == LOBE_BLINN:
        return (e + 1.0) / TWO_PI * cos_h ** e / (4.0 * oh)
    if kind == LOBE_GGX:
        if cos_o <= 0.0:
            return 0.0
        return _ggx_g1(cos_o, e) * brdf.ggx_d(cos_h, e) / (4.0 * cos_o)
    return brdf.beckmann_d(cos_h, e) * cos_h / (4.0 * oh)


@njit(cache=True)
def _sample_lobe(kind, e, nx, ny, nz, ox, oy, oz, u0, u1):
    """A direction from the glossy lobe for uniform ``(u0, u1)``, and whether there is one: a half
    vector facing away from ``wo`` reflects it nowhere (the sample is lost, its weight 0)."""
    phi = TWO_PI * u1
    if kind == LOBE_PHONG:
        cos_o = nx * ox + ny * oy + nz * oz
        rx, ry, rz = 2.0 * cos_o * nx - ox, 2.0 * cos_o * ny - oy, 2.0 * cos_o * nz - oz
        ix, iy, iz = _about(rx, ry, rz, u0 ** (1.0 / (e + 1.0)), phi)
        return ix, iy, iz, True
    if kind == LOBE_BLINN:
        hx, hy, hz = _about(nx, ny, nz, u0 ** (1.0 / (e + 1.0)), phi)
    elif kind == LOBE_BECKMANN:
        tan2 = -e * e * math.log(max(1.0 - u0, 1e-300))
        hx, hy, hz = _about(nx, ny, nz, 1.0 / math.sqrt(1.0 + tan2), phi)
    else:
        # GGX's visible normals (Heitz 2018) in the frame (t, s, n)
        t, s = _frame(nx, ny, nz)
        lx, ly, lz = ox * t[0] + oy * t[1] + oz * t[2], ox * s[0] + oy * s[1] + oz * s[2], \
            max(ox * nx + oy * ny + oz * nz, 1e-6)
        vx, vy, vz = e * lx, e * ly, lz
        vn = math.sqrt(vx * vx + vy * vy + vz * vz)
        vx, vy, vz = vx / vn, vy / vn, vz / vn
        lensq = vx * vx + vy * vy
        if lensq > 0.0:
            il = 1.0 / math.sqrt(lensq)
            t1x, t1y, t1z = -vy * il, vx * il, 0.0
        else:
            t1x, t1y, t1z = 1.0, 0.0, 0.0
        t2x, t2y, t2z = vy * t1z - vz * t1y, vz * t1x - vx * t1z, vx * t1y - vy * t1x
        r = math.sqrt(u0)
        p1, p2 = r * math.cos(phi), r * math.sin(phi)
        blend = 0.5 * (1.0 + vz)
        p2 = (1.0 - blend) * math.sqrt(max(0.0, 1.0 - p1 * p1)) + blend * p2
        p3 = math.sqrt(max(0.0, 1.0 - p1 * p1 - p2 * p2))
        mx, my, mz = e * (p1 * t1x + p2 * t2x + p3 * vx), e * (p1 * t1y + p2 * t2y + p3 * vy), \
            max(p1 * t1z + p2 * t2z + p3 * vz, 1e-6)
        mn = math.sqrt(mx * mx + my * my + mz * mz)
        mx, my, mz = mx / mn, my / mn, mz / mn
        hx, hy, hz = mx * t[0] + my * s[0] + mz * nx, mx * t[1] + my * s[1] + mz * ny, mx * t[2] + my * s[2] + mz * nz
    oh = ox * hx + oy * hy + oz * hz
    return 2.0 * oh * hx - ox, 2.0 * oh * hy - oy, 2.0 * oh * hz - oz, oh > 0.0


@njit(cache=True)
def _eval_one(p, nx, ny, nz, ox, oy, oz, ix, iy, iz, br, bg, bb, rough, metal):
    """``(f cos r, g, b, pdf)`` of one hit towards ``wi``."""
    kind, e, pg = lobe(p, br, bg, bb, rough, metal)
    cos_i = nx * ix + ny * iy + nz * iz
    pdf = (1.0 - pg) * max(cos_i, 0.0) / math.pi
    if pg > 0.0:
        pdf += pg * lobe_pdf(kind, e, nx, ny, nz, ox, oy, oz, ix, iy, iz)
    if cos_i <= 0.0:
        return 0.0, 0.0, 0.0, pdf
    dr, dg, db, sr, sg, sb = brdf.shade(nx, ny, nz, ix, iy, iz, ox, oy, oz, p, br, bg, bb, rough, metal)
    return (dr + sr) / math.pi, (dg + sg) / math.pi, (db + sb) / math.pi, pdf


@njit(cache=True, nogil=True)
def evaluate(n, wo, wi, mat, params, base, rm, fcos, pdf):
    """``fcos (k, 3)`` and ``pdf (k,)`` of hits towards unit directions ``wi (k, 3)``."""
    for i in range(len(n)):
        r, g, b, q = _eval_one(params[mat[i]], n[i, 0], n[i, 1], n[i, 2], wo[i, 0], wo[i, 1], wo[i, 2],
                               wi[i, 0], wi[i, 1], wi[i, 2], base[i, 0], base[i, 1], base[i, 2], rm[i, 0], rm[i, 1])
        fcos[i, 0], fcos[i, 1], fcos[i, 2], pdf[i] = r, g, b, q


@njit(cache=True, nogil=True)
def sample(n, wo, u, mat, params, base, rm, wi, weight, pdf):
    """Directions ``wi (k, 3)`` for uniform ``u (k, 3)``, their weight ``f cos / pdf`` and pdf.
    A sample below the surface has weight 0; a lost one (see :func:`_sample_lobe`) pdf 0 too."""
    for i in range(len(n)):
        p = params[mat[i]]
        nx, ny, nz, ox, oy, oz = n[i, 0], n[i, 1], n[i, 2], wo[i, 0], wo[i, 1], wo[i, 2]
        br, bg, bb = base[i, 0], base[i, 1], base[i, 2]
        kind, e, pg = lobe(p, br, bg, bb, rm[i, 0], rm[i, 1])
        if u[i, 2] < pg:
            ix, iy, iz, found = _sample_lobe(kind, e, nx, ny, nz, ox, oy, oz, u[i, 0], u[i, 1])
            if not found:
                wi[i, 0], wi[i, 1], wi[i, 2] = nx, ny, nz
                weight[i, 0], weight[i, 1], weight[i, 2], pdf[i] = 0.0, 0.0, 0.0, 0.0
                continue
        else:
            ix, iy, iz = _about(nx, ny, nz, math.sqrt(max(0.0, 1.0 - u[i, 0])), TWO_PI * u[i, 1])
        norm = math.sqrt(ix * ix + iy * iy + iz * iz)
        ix, iy, iz = ix / norm, iy / norm, iz / norm
        r, g, b, q = _eval_one(p, nx, ny, nz, ox, oy, oz, ix, iy, iz, br, bg, bb, rm[i, 0], rm[i, 1])
        wi[i, 0], wi[i, 1], wi[i, 2] = ix, iy, iz
        ok = q > 0.0 and nx * ix + ny * iy + nz * iz > 0.0
        weight[i, 0], weight[i, 1], weight[i, 2] = (r / q, g / q, b / q) if ok else (0.0, 0.0, 0.0)
        pdf[i] = q


def _kernel_input(a, dtype):
    """``a`` as a C-contiguous, writable array of ``dtype``: the one signature the kernels
    compile for (a read-only view, such as a broadcast or a frozen array, is copied)."""
    a = np.ascontiguousarray(a, dtype)
    return a if a.flags.writeable else a.copy()


class Lobes:
    """The non-delta BSDF at a batch of hits (see the module): ``n`` shading normals, ``wo``
    towards the viewer, ``base`` colours, ``mat`` rows of ``params``; ``rm`` each hit's
    roughness and metallic (by default its row's)."""

    def __init__(self, n, wo, base, mat, params, rm=None):
        self.n, self.wo = _kernel_input(n, np.float64), _kernel_input(wo, np.float64)
        self.base = _kernel_input(base, np.float64)
        self.mat = _kernel_input(mat, np.int64)
        self.params = _kernel_input(params, np.float64)
        if rm is None:
            rm = self.params[self.mat][:, [brdf.P_ROUGHNESS, brdf.P_METALLIC]]
        self.rm = _kernel_input(rm, np.float64)

    def eval(self, idx, wi):
        """``(f cos (k, 3), pdf (k,))`` at hits ``idx`` towards unit directions ``wi (k, 3)``."""
        k = len(idx)
        fcos, pdf = np.empty((k, 3)), np.empty(k)
        evaluate(self.n[idx], self.wo[idx], _kernel_input(wi, np.float64), self.mat[idx], self.params,
                 self.base[idx], self.rm[idx], fcos, pdf)
        return fcos, pdf

    def sample(self, u):
        """``(wi, weight, pdf)`` of one sample per hit, for uniform ``u (N, 3)``."""
        k = len(self.n)
        wi, weight, pdf = np.empty((k, 3)), np.empty((k, 3)), np.empty(k)
        sample(self.n, self.wo, _kernel_input(u, np.float64), self.mat, self.params, self.base, self.rm,
               wi, weight, pdf)
        return wi, weight, pdf
