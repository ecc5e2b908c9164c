"""The scene's :class:`~softgl.scene.Environment` as a light the path tracer samples.

Radiance along a direction is the rasterizer's: the equirectangular image looked up
bilinearly (:meth:`Environment.sample`). Directions are drawn texel by texel, each texel with
probability proportional to its luminance times ``sin(theta)`` (the solid angle it covers),
then uniformly inside it; the pdf over solid angle of a direction in texel ``k`` is

    ``P(k) h w / (2 pi^2 sin(theta))``.

The luminance a texel is drawn by is the largest of its 3 x 3 neighbourhood's (bilinear
lookups spread each texel's light half a texel around it) plus a floor of 1/1000 of the mean,
so every direction with light has a pdf above 0 and a bright sun keeps its neighbours in
reach of the sampling.
"""
import math

import numpy as np

from ..scene.environment import directions_to_uv, uv_to_directions

LUMINANCE = np.array([0.2126, 0.7152, 0.0722])


class EnvironmentLight:
    def __init__(self, env):
        self.env = env
        img = env.radiance
        h, w = img.shape[:2]
        self.h, self.w = h, w
        lum = np.maximum(img @ LUMINANCE, 0.0)
        padded = np.pad(np.pad(lum, ((0, 0), (1, 1)), mode="wrap"), ((1, 1), (0, 0)), mode="edge")  # u wraps
        spread = np.max([padded[1 + dy:1 + dy + h, 1 + dx:1 + dx + w] for dy in (-1, 0, 1) for dx in (-1, 0, 1)], 0)
        spread = spread + 1e-3 * max(float(lum.mean()), 1e-30)
        sin_t = np.sin((np.arange(h) + 0.5) / h * math.pi)
        weight = (spread * sin_t[:, None]).reshape(-1)
        self.total = float(weight.sum())
        self.prob = weight / self.total
        self.cdf = np.cumsum(self.prob)
        self.power = float((lum * sin_t[:, None]).sum())     # > 0: the environment gives light

    def radiance(self, d):
        """Radiance ``(P, 3)`` arriving from world directions ``d``."""
        return self.env.sample(d)

    def pdf(self, d):
        """The sampling pdf over solid angle of world directions ``d (P, 3)``."""
        u, v = directions_to_uv(d)
        i = np.clip((v * self.h).astype(np.int64), 0, self.h - 1)
        j = np.clip((u * self.w).astype(np.int64), 0, self.w - 1)
        sin_t = np.sqrt(np.maximum(0.0, 1.0 - np.clip(d[:, 1] / np.linalg.norm(d, axis=1), -1, 1) ** 2))
        with np.errstate(divide="ignore"):
            return np.where(sin_t > 0, self.prob[i * self.w + j] * self.h * self.w / (2 * math.pi ** 2 * sin_t), 0.0)

    def sample(self, u):
        """``(directions, pdf)`` for uniform ``u (N, 3)``."""
        k = np.minimum(np.searchsorted(self.cdf, u[:, 0] * self.cdf[-1], side="right"), len(self.cdf) - 1)
        i, j = np.divmod(k, self.w)
        uu, vv = (j + u[:, 1]) / self.w, (i + u[:, 2]) / self.h
        d = uv_to_directions(uu, vv)
        sin_t = np.sin(vv * math.pi)
        with np.errstate(divide="ignore"):
            pdf = np.where(sin_t > 0, self.prob[k] * self.h * self.w / (2 * math.pi ** 2 * sin_t), 0.0)
        return d, pdf
