"""Display encoding of linear radiance: exposure, a tone curve and the sRGB transfer function
(IEC 61966-2-1), per colour channel."""
import functools
import math

import numpy as np
from numba import njit

from .fragment import to_unorm8

TONE_CLAMP, TONE_REINHARD, TONE_ACES = 0, 1, 2
TONE_NAMES = ("clamp", "reinhard", "aces")


@njit(cache=True, forceinline=True)
def srgb_encode(c):
    """Linear [0, 1] to sRGB-encoded [0, 1] (values outside are clamped first)."""
    c = min(max(c, 0.0), 1.0)
    return c * 12.92 if c <= 0.0031308 else 1.055 * c ** (1.0 / 2.4) - 0.055


def srgb_to_linear(c):
    """sRGB-encoded values in [0, 1] (arrays) as linear ones: the inverse of :func:`srgb_encode`."""
    c = np.asarray(c, np.float64)
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


@njit(cache=True, forceinline=True)
def tone_curve(curve, c):
    """One channel through ``curve``: clamp; Reinhard's c / (1 + c); Narkowicz's fit of the
    ACES filmic curve."""
    if curve == TONE_REINHARD:
        c = c / (1.0 + c) if c > 0.0 else 0.0
    elif curve == TONE_ACES:
        c = (c * (2.51 * c + 0.03)) / (c * (2.43 * c + 0.59) + 0.14) if c > 0.0 else 0.0
    return min(max(c, 0.0), 1.0) if not math.isnan(c) else 0.0


@njit(cache=True, forceinline=True)
def display(c, exposure, curve, srgb):
    """A linear channel value as displayed: exposure, tone curve, then sRGB when asked."""
    c = tone_curve(curve, c * exposure)
    return srgb_encode(c) if srgb else c


@njit(cache=True)
def _srgb_thresholds():
    # bisection on the compiled curve itself, so the table and the formula agree to the bit
    out = np.empty(256)
    out[0] = -np.inf
    for k in range(1, 256):
        lo, hi = 0.0, 1.0
        for _ in range(1100):           # enough halvings to reach adjacent doubles anywhere in [0, 1]
            mid = 0.5 * (lo + hi)
            if mid == lo or mid == hi:
                break
            if to_unorm8(srgb_encode(mid)) >= k:
                hi = mid
            else:
                lo = mid
        out[k] = hi
    return out


@functools.cache
def srgb_thresholds():
    """``(256,) float64``: entry ``k`` the least linear value that encodes to byte ``k`` or more
    (entry 0 is -inf), for :func:`srgb_byte`; made once per process."""
    return _srgb_thresholds()


@njit(cache=True, forceinline=True)
def srgb_byte(thresholds, c):
    """``to_unorm8(srgb_encode(c))`` by a binary search of :func:`srgb_thresholds`: eight
    comparisons in place of a ``pow`` (NaN gives 0, as ``to_unorm8`` has it)."""
    k = 0
    step = 128
    while step:
        if c >= thresholds[k + step]:
            k += step
        step >>= 1
    return np.uint8(k)


@njit(cache=True)
def display_bytes(radiance, exposure, curve, srgb):
    """``(H, W, 3)`` linear radiance as displayed, in bytes: :func:`display` per channel, then
    GL's unorm8 rounding, as the rasterizer's per-pixel stage writes it."""
    h, w, _ = radiance.shape
    out = np.empty((h, w, 3), np.uint8)
    for y in range(h):
        for x in range(w):
            for k in range(3):
                out[y, x, k] = to_unorm8(display(radiance[y, x, k], exposure, curve, srgb))
    return out


def undisplayed(color, exposure, curve, srgb):
    """The linear radiance :func:`display` shows as ``color`` (RGB in [0, 1]): a colour given
    for the display, such as a background the rasterizer clears to, as a path tracer's
    radiance. Where the tone curve never reaches a channel's value (Reinhard's 1), the
    radiance that shows 254.75/255."""
    c = np.clip(np.asarray(color, np.float64), 0.0, 1.0)
    if srgb:
        c = srgb_to_linear(c)
    if curve == TONE_REINHARD:
        c = np.minimum(c, 254.75 / 255.0)
        c = c / (1.0 - c)
    elif curve == TONE_ACES:          # the positive root of Narkowicz's fit solved for its input
        a, b = 2.51 - 2.43 * c, 0.03 - 0.59 * c
        c = (-b + np.sqrt(b * b + 4.0 * a * 0.14 * c)) / (2.0 * a)
    return c / exposure
