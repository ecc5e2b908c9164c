"""Argument checks shared by the scene API's classes: each names the parameter it rejects."""
import numpy as np


def rgba(value, name):
    """3 (RGB, alpha 1) or 4 finite numbers as a ``(4,) float64`` RGBA."""
    try:
        a = np.asarray(value, np.float64).ravel()
    except (TypeError, ValueError):
        a = np.zeros(0)
    if a.shape == (3,):
        a = np.append(a, 1.0)
    if a.shape != (4,) or not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must be 3 or 4 finite numbers (RGB or RGBA), got {value!r}")
    return a


def vec(value, name, n=3, nonzero=False):
    """``n`` finite numbers as ``(n,) float64``; ``nonzero`` rejects the zero vector."""
    try:
        a = np.asarray(value, np.float64).ravel()
    except (TypeError, ValueError):
        a = np.zeros(0)
    if a.shape != (n,) or not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must be {n} finite numbers, got {value!r}")
    if nonzero and not np.any(a):
        raise ValueError(f"{name} must not be the zero vector")
    return a
