"""Environment lighting: an equirectangular (latitude-longitude) image around the scene, for
mirror reflection and refraction, and image-based lighting (IBL) of the physically based
models: diffuse irradiance from its spherical-harmonic projection (Ramamoorthi & Hanrahan
2001) and specular radiance prefiltered for roughness with GGX importance samples, combined
with the split-sum approximation (Karis 2013), its DFG term tabulated by importance sampling.

Directions are world space: the image's top row is +y, its centre column looks down -z,
u grows towards +x (a right-handed turn about +y seen from above, as three.js and Blender
lay equirectangular maps).
"""
import math

import numpy as np

from ..core.tone import srgb_to_linear
from .texture import image_array

PREFILTER_ROUGHNESS = (0.0, 0.2, 0.4, 0.6, 0.8, 1.0)


def linear_to_srgb(c):
    c = np.clip(np.asarray(c, np.float64), 0.0, 1.0)
    return np.where(c <= 0.0031308, c * 12.92, 1.055 * c ** (1 / 2.4) - 0.055)


def linear_radiance(image, name):
    """``(h, w, 3) float64`` linear radiance: a float array as it is (HDR, >= 0), an 8-bit
    image or file decoded from sRGB."""
    if hasattr(image, "dtype") and np.issubdtype(np.asarray(image).dtype, np.floating):
        a = np.asarray(image)
        if a.ndim != 3 or a.shape[2] < 3 or not np.all(np.isfinite(a)) or (a < 0).any():
            raise ValueError(f"{name}: a float image must be (h, w, 3+) finite, non-negative radiance")
        return np.array(a[..., :3], np.float64)
    return srgb_to_linear(image_array(image, name)[..., :3] / 255.0)


def directions_to_uv(d):
    d = d / np.maximum(np.linalg.norm(d, axis=-1, keepdims=True), 1e-20)
    u = 0.5 + np.arctan2(d[..., 0], -d[..., 2]) / (2 * math.pi)
    v = np.arccos(np.clip(d[..., 1], -1.0, 1.0)) / math.pi
    return u, v


def uv_to_directions(u, v):
    phi, theta = (u - 0.5) * 2 * math.pi, v * math.pi
    return np.stack([np.sin(theta) * np.sin(phi), np.cos(theta), -np.sin(theta) * np.cos(phi)], -1)


def _lookup(img, d):
    """Bilinear radiance ``(..., 3)`` of ``img`` along directions ``d (..., 3)``."""
    from ..core.image_light import lookup
    return lookup(img, d).reshape(np.shape(d)[:-1] + (3,))


def _grid(h, w):
    """Texel-centre coordinates ``(v, u)`` in [0, 1] of an h x w image."""
    return (np.arange(h)[:, None] + 0.5) / h * np.ones((1, w)), np.ones((h, 1)) * (np.arange(w)[None, :] + 0.5) / w


def _downsample(img):
    h, w = img.shape[:2]
    return img[:h // 2 * 2, :w // 2 * 2].reshape(h // 2, 2, w // 2, 2, -1).mean(axis=(1, 3))


class Environment:
    """Light arriving from every direction, as an equirectangular image.

    Parameters
    ----------
    image : str, os.PathLike or array
        A 2:1 equirectangular image: a file, an (h, w, 3) uint8 array (sRGB-encoded, decoded
        to linear) or a float array of linear radiance (HDR values above 1 allowed).
    intensity : float
        Scale of the radiance, >= 0. Default 1.
    background : bool
        Draw the environment behind the scene instead of the background colour. Default True.
    """

    def __init__(self, image, intensity=1.0, background=True):
        radiance = linear_radiance(image, "environment image")
        h, w = radiance.shape[:2]
        if w < 8 or h < 4 or abs(w - 2 * h) > 1:
            raise ValueError(f"environment image must be equirectangular, 2:1 wide, at least 8x4; got {w}x{h}")
        if not float(intensity) >= 0.0:
            raise ValueError(f"environment intensity must be >= 0, got {intensity!r}")
        self.radiance = radiance * float(intensity)
        self.background = bool(background)
        self._sh = None
        self._prefiltered = None

    @classmethod
    def from_cube(cls, faces, size=None, **kwargs):
        """An environment from six cube faces (+x, -x, +y, -y, +z, -z, GL's order and
        orientation), resampled to an equirectangular image ``2 size`` x ``size``."""
        faces = [linear_radiance(f, "cube face") for f in faces]
        if len(faces) != 6 or any(f.shape != faces[0].shape or f.shape[0] != f.shape[1] for f in faces):
            raise ValueError("from_cube needs six square faces of one size")
        n = faces[0].shape[0]
        size = size or 2 * n
        v, u = _grid(size, 2 * size)
        d = uv_to_directions(u, v)
        a = np.abs(d)
        axis = np.argmax(a, -1)
        out = np.zeros((size, 2 * size, 3))
        # GL 2.1 table 3.21: the face and its (s, t) for each major axis
        for face in range(6):
            k, sign = face // 2, 1.0 if face % 2 == 0 else -1.0
            sel = (axis == k) & (np.sign(d[..., k]) == sign)
            x, y, z = d[sel, 0], d[sel, 1], d[sel, 2]
            m = a[sel, k]
            sc, tc = [(-z, -y), (z, -y), (x, z), (x, -z), (x, -y), (-x, -y)][face]
            s, t = (sc / m + 1) / 2, (tc / m + 1) / 2
            img = faces[face]
            i = np.clip((s * n).astype(int), 0, n - 1)
            j = np.clip((t * n).astype(int), 0, n - 1)
            out[sel] = img[j, i]
        env = cls(out, **kwargs)
        return env

    def sample(self, d):
        """Radiance ``(P, 3)`` arriving from world directions ``d (P, 3)``."""
        return _lookup(self.radiance, d)

    # --- diffuse: irradiance from 9 spherical harmonics ---------------------------------
    def _sh_coefficients(self):
        if self._sh is None:
            img = self.radiance
            while img.shape[0] > 64:
                img = _downsample(img)
            h, w = img.shape[:2]
            v, u = _grid(h, w)
            d = uv_to_directions(u, v).reshape(-1, 3)
            solid = (np.sin(v * math.pi) * (math.pi / h) * (2 * math.pi / w)).reshape(-1, 1)
            basis = _sh_basis(d)
            self._sh = basis.T @ (img.reshape(-1, 3) * solid)       # (9, 3)
        return self._sh

    def irradiance_sh(self):
        """``(9, 3)``: the irradiance's coefficients, ``E(n) = sum_k Y_k(n) c_k`` (each band's
        cosine-lobe factor applied): what :func:`softgl.core.image_light.irradiance` reads."""
        a = np.array([math.pi, 2 * math.pi / 3, 2 * math.pi / 3, 2 * math.pi / 3,
                      math.pi / 4, math.pi / 4, math.pi / 4, math.pi / 4, math.pi / 4])
        return self._sh_coefficients() * a[:, None]

    # --- specular: GGX-prefiltered levels ----------------------------------------------
    def prefiltered(self, samples=48):
        if self._prefiltered is None:
            base = self.radiance
            while base.shape[0] > 128:
                base = _downsample(base)
            levels = [base]
            rng = np.random.default_rng(0)
            xi = rng.random((samples, 2))
            for r in PREFILTER_ROUGHNESS[1:]:
                small = base
                while small.shape[0] > max(8, int(64 * (1.2 - r))):
                    small = _downsample(small)
                h, w = small.shape[:2]
                v, u = _grid(h, w)
                n = uv_to_directions(u, v).reshape(-1, 3)
                levels.append(_prefilter(base, n, r, xi).reshape(h, w, 3))
            self._prefiltered = levels
        return self._prefiltered


def _sh_basis(d):
    x, y, z = d[:, 0], d[:, 1], d[:, 2]
    return np.stack([0.282095 * np.ones_like(x), 0.488603 * y, 0.488603 * z, 0.488603 * x,
                     1.092548 * x * y, 1.092548 * y * z, 0.315392 * (3 * z * z - 1), 1.092548 * x * z,
                     0.546274 * (x * x - y * y)], 1)


def _prefilter(img, n, roughness, xi):
    """Mean radiance over GGX-sampled reflections about ``n`` (``v = n``, weighted by n . l)."""
    alpha = max(roughness * roughness, 1e-4)
    up = np.where(np.abs(n[:, 1:2]) < 0.999, [[0.0, 1.0, 0.0]], [[1.0, 0.0, 0.0]])
    t = np.cross(up, n)
    t /= np.linalg.norm(t, axis=1, keepdims=True)
    b = np.cross(n, t)
    acc = np.zeros((len(n), 3))
    weight = np.zeros((len(n), 1))
    for s1, s2 in xi:
        phi = 2 * math.pi * s1
        cos_t = math.sqrt((1 - s2) / (1 + (alpha * alpha - 1) * s2))
        sin_t = math.sqrt(1 - cos_t * cos_t)
        h = t * (sin_t * math.cos(phi)) + b * (sin_t * math.sin(phi)) + n * cos_t
        l = 2 * (np.einsum("ij,ij->i", n, h))[:, None] * h - n
        nl = np.einsum("ij,ij->i", n, l)[:, None]
        ok = nl > 0
        acc += np.where(ok, _lookup(img, l) * nl, 0.0)
        weight += np.where(ok, nl, 0.0)
    return acc / np.maximum(weight, 1e-12)


_DFG = None
DFG_SIZE = 32


def _dfg_table(samples=512):
    """The split-sum DFG table ``(A, B)`` over (n . v, roughness) in [0, 1]^2, by GGX importance
    sampling with the separable Smith-GGX masking of glTF's Appendix B:
    ``integral f_r (n . l) dl = F0 A + B`` for Schlick's Fresnel."""
    nv = (np.arange(DFG_SIZE) + 0.5) / DFG_SIZE
    rough = (np.arange(DFG_SIZE) + 0.5) / DFG_SIZE
    NV, R = np.meshgrid(nv, rough, indexing="ij")
    alpha = np.maximum(R * R, 1e-4)
    v = np.stack([np.sqrt(1 - NV * NV), np.zeros_like(NV), NV], -1)
    rng = np.random.default_rng(0)
    A = np.zeros_like(NV)
    B = np.zeros_like(NV)
    for s1, s2 in rng.random((samples, 2)):
        phi = 2 * math.pi * s1
        cos_h = np.sqrt((1 - s2) / (1 + (alpha * alpha - 1) * s2))
        sin_h = np.sqrt(1 - cos_h * cos_h)
        h = np.stack([sin_h * math.cos(phi), sin_h * math.sin(phi), cos_h], -1)
        v_dot_h = np.einsum("...i,...i->...", v, h)
        l = 2 * v_dot_h[..., None] * h - v
        nl = l[..., 2]
        ok = (nl > 0) & (v_dot_h > 0)
        a2 = alpha * alpha
        g = (2 * nl / (nl + np.sqrt(a2 + (1 - a2) * nl * nl))) * (2 * NV / (NV + np.sqrt(a2 + (1 - a2) * NV * NV)))
        g_vis = np.where(ok, g * v_dot_h / (np.maximum(cos_h, 1e-12) * NV), 0.0)
        fc = (1 - np.clip(v_dot_h, 0, 1)) ** 5
        A += (1 - fc) * g_vis
        B += fc * g_vis
    return A / samples, B / samples


def dfg_table():
    """The split-sum table ``(A, B)``, made once (:func:`_dfg_table`)."""
    global _DFG
    if _DFG is None:
        _DFG = _dfg_table()
    return _DFG
