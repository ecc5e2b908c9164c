"""Display encoding of linear radiance: exposure, a tone curve and the sRGB transfer function
(IEC 61966-2-1), per colour channel."""
import math

from numba import njit

TONE_CLAMP, TONE_REINHARD, TONE_ACES = 0, 1, 2
TONE_NAMES = ("clamp", "reinhard", "aces")


@njit(cache=True, inline="always")
def srgb_encode(c):
    """Linear [0, 1] to sRGB-encoded [0, 1] (values outside are clamped first)."""
    c = min(max(c, 0.0), 1.0)
    return c * 12.92 if c <= 0.0031308 else 1.055 * c ** (1.0 / 2.4) - 0.055


@njit(cache=True, inline="always")
def tone_curve(curve, c):
    """One channel through ``curve``: clamp; Reinhard's c / (1 + c); Narkowicz's fit of the
    ACES filmic curve."""
    if curve == TONE_REINHARD:
        c = c / (1.0 + c) if c > 0.0 else 0.0
    elif curve == TONE_ACES:
        c = (c * (2.51 * c + 0.03)) / (c * (2.43 * c + 0.59) + 0.14) if c > 0.0 else 0.0
    return min(max(c, 0.0), 1.0) if not math.isnan(c) else 0.0


@njit(cache=True, inline="always")
def display(c, exposure, curve, srgb):
    """A linear channel value as displayed: exposure, tone curve, then sRGB when asked."""
    c = tone_curve(curve, c * exposure)
    return srgb_encode(c) if srgb else c
