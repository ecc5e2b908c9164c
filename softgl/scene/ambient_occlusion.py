"""Screen-space ambient occlusion (SSAO, after Crytek 2007 and the normal-oriented hemisphere
variant): for each shaded point, samples in the hemisphere around its normal, within
``radius`` world units, are projected into the frame; a sample behind the depth buffer's
surface there (and not farther than ``radius`` from it) is occluded. The visible share
scales the ambient and the environment's diffuse light: the first step of global
illumination the course names."""
from dataclasses import dataclass

import numpy as np

from . import _kernels


@dataclass
class AmbientOcclusion:
    """SSAO settings: ``radius`` in world units, ``samples`` per pixel, ``strength`` in [0, 1]."""
    radius: float = 0.5
    samples: int = 16
    strength: float = 1.0

    def __post_init__(self):
        if not float(self.radius) > 0:
            raise ValueError(f"ambient occlusion radius must be > 0, got {self.radius!r}")
        if isinstance(self.samples, bool) or not isinstance(self.samples, (int, np.integer)) or not 1 <= self.samples <= 256:
            raise ValueError(f"ambient occlusion samples must be an integer from 1 to 256, got {self.samples!r}")
        if not 0.0 <= float(self.strength) <= 1.0:
            raise ValueError(f"ambient occlusion strength must be in [0, 1], got {self.strength!r}")


def linear_depth(window_depth, clip_from_eye):
    """``-z_eye`` (H, W) from a depth buffer of window depths in [0, 1]; inf where it is 1 (empty)."""
    P = clip_from_eye
    ndc = 2.0 * window_depth.astype(np.float64) - 1.0
    z_eye = (P[2, 3] - ndc * P[3, 3]) / (ndc * P[3, 2] - P[2, 2])
    return np.where(window_depth >= 1.0, np.inf, -z_eye)


def occlusion(settings, p_eye, n_eye, depth_image, clip_from_eye):
    """Visible share ``(P,)`` in [0, 1] for points ``p_eye``, normals ``n_eye`` (eye space),
    against ``depth_image (H, W)`` (linear depth, top row first)."""
    rng = np.random.default_rng(1)
    k = settings.samples
    dirs = rng.normal(size=(k, 3))
    dirs /= np.linalg.norm(dirs, axis=1, keepdims=True)
    scales = (0.1 + 0.9 * ((np.arange(k) + 1) / k) ** 2) * settings.radius
    occluded = np.zeros(len(p_eye))
    if len(p_eye):
        _kernels.ambient_occlusion(np.ascontiguousarray(p_eye, np.float64), np.ascontiguousarray(n_eye, np.float64),
                                   np.ascontiguousarray(depth_image, np.float64),
                                   np.ascontiguousarray(clip_from_eye, np.float64), dirs, scales,
                                   float(settings.radius), occluded)
    return 1.0 - settings.strength * occluded
