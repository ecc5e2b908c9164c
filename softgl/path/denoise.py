"""Denoising a path-traced image with Intel Open Image Denoise (OIDN), through its Python
binding ``pyoidn`` (an optional dependency: ``pip install 'softgl[denoise]'``).

OIDN's ``RT`` filter takes the noisy HDR radiance and two guides the tracer averages over
each pixel's samples: the albedo and the shading normal of what its camera rays first hit.
They tell edges and texture, which the filter keeps, from noise, which it removes.
"""
import numpy as np


def need_oidn():
    try:
        import pyoidn
    except ImportError:
        raise RuntimeError("denoising needs Intel Open Image Denoise's Python binding: "
                           "pip install 'softgl[denoise]' (pyoidn)") from None
    return pyoidn


def denoise(radiance, albedo=None, normal=None):
    """``(H, W, 3)`` float64 radiance filtered by OIDN (HDR), guided by ``albedo`` in [0, 1]
    and world-space unit ``normal`` (both ``(H, W, 3)`` or None; a normal needs the albedo)."""
    pyoidn = need_oidn()
    color = np.asarray(radiance)
    if color.ndim != 3 or color.shape[2] != 3 or min(color.shape[:2]) == 0:
        raise ValueError(f"denoise takes (H, W, 3) radiance, got shape {color.shape}")
    if not np.all(np.isfinite(color)) or (color < 0).any():
        raise ValueError("denoise takes finite, non-negative radiance")
    guides = {}
    for name, image, lo in (("albedo", albedo, 0.0), ("normal", normal, -1.0)):
        if image is None:
            continue
        image = np.asarray(image)
        if image.shape != color.shape:
            raise ValueError(f"the {name} guide must have the radiance's shape {color.shape}, got {image.shape}")
        if not np.all(np.isfinite(image)):
            raise ValueError(f"the {name} guide must be finite")
        guides[name] = np.ascontiguousarray(np.clip(image, lo, 1.0), np.float32)
    if "normal" in guides and "albedo" not in guides:
        raise ValueError("OIDN takes a normal guide only with an albedo guide")
    out = pyoidn.denoise(np.ascontiguousarray(color, np.float32), guides.get("albedo"), guides.get("normal"),
                         hdr=True, quality="high")
    return np.maximum(np.asarray(out, np.float64), 0.0)
