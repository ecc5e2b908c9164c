"""How a softgl image is compared with Mesa's: the share of the pixels either image draws
that agree within a tolerance.

The share is over the UNION of the drawn pixels (those whose RGB differs from the
background in either image), not over the whole image: over the whole image, 17 one-pixel
points all missing from softgl's 96x72 image would still leave 99.75% of it matching.
Every pixel on which the two images disagree is drawn by at least one of them, so the union
holds every mismatch whatever the background; a background that is wrong (a program that
changes its clear colour after clearing) only makes the union larger and the test weaker,
never a false failure.

Imported by tests/conftest.py and by the corpus runners (which also run as scripts); it
imports nothing of softgl or OpenGL.
"""
from typing import NamedTuple, Optional

import numpy as np


class Agreement(NamedTuple):
    """The outcome of :func:`agreement`.

    share : float
        Share of the drawn pixels within the tolerance in every RGB channel; 0.0 when
        neither image draws anything (``drawn == 0``), so that a threshold fails.
    drawn : int
        Pixels in the union of what either image draws.
    mismatched : int
        Pixels that differ by more than the tolerance (all of them inside the union).
    max_difference : int
        Largest difference of any RGB channel over the whole image.
    background : tuple of int or None
        The background the union was taken against (one value a compared channel); None
        counts every pixel as drawn.
    """
    share: float
    drawn: int
    mismatched: int
    max_difference: int
    background: Optional[tuple]


def clear_colour_bytes(rgba):
    """The 8-bit RGB a clear to ``rgba`` (floats, as glGetFloatv(GL_COLOR_CLEAR_VALUE) gives
    it) writes on llvmpipe: clamped to [0, 1], multiplied by 255 in float32 and rounded half
    to even (lrintf), so 2.5/255 clears to 2 and 0.1 to 26."""
    rgb = np.clip(np.asarray(rgba, np.float32).reshape(-1)[:3], 0.0, 1.0)
    return tuple(int(v) for v in np.rint(rgb * np.float32(255.0)))


def corner_background(image, channels=3):
    """The colour (its first ``channels`` channels) most of the four corner pixels of
    ``image`` (H, W, C) share, taken as its background: the colour a drawing that leaves its
    corners alone was cleared to. None when the four corners all differ (then every pixel
    counts as drawn)."""
    h, w = image.shape[:2]
    corners = [tuple(int(v) for v in image[y, x, :channels])
               for y, x in ((0, 0), (0, w - 1), (h - 1, 0), (h - 1, w - 1))]
    best = max(corners, key=corners.count)       # the first of the most common, in reading order
    return best if corners.count(best) > 1 else None


def drawn_pixels(image, background):
    """(H, W) bool: the pixels of ``image`` whose first ``len(background)`` channels differ
    from ``background`` (None: every pixel)."""
    if background is None:
        return np.ones(image.shape[:2], bool)
    background = np.asarray(background, int)
    return (image[..., :len(background)].astype(int) != background).any(axis=2)


def agreement(expected, actual, tol=2, background=None, channels=3):
    """Compare ``actual`` with the reference ``expected`` over what either draws.

    Parameters
    ----------
    expected, actual : (H, W, 3 or 4) uint8
        The reference (Mesa's) image and softgl's, same shape.
    tol : int, default 2
        Largest difference, in 1/255, a pixel may have in each compared channel.
    background : tuple of int, optional
        The colour nothing was drawn on (the program's clear colour), at least ``channels``
        values. Default: the :func:`corner_background` of ``expected``.
    channels : int, default 3
        How many leading channels are compared: 3 for RGB, 2 for red and green only, 4 for
        RGBA (the background then needs its alpha).

    Returns
    -------
    Agreement
    """
    if expected.shape != actual.shape:
        raise ValueError(f"image shapes differ: {actual.shape} against the reference's {expected.shape}")
    a, b = expected[..., :channels].astype(int), actual[..., :channels].astype(int)
    if background is None:
        background = corner_background(a, channels)
    elif len(background) < channels:
        raise ValueError(f"a background of {len(background)} channels for a comparison of {channels}")
    else:
        background = tuple(int(v) for v in background[:channels])
    d = np.abs(a - b).max(axis=2)
    union = drawn_pixels(a, background) | drawn_pixels(b, background)
    drawn = int(union.sum())
    share = float((d[union] <= tol).mean()) if drawn else 0.0
    return Agreement(share, drawn, int((d > tol).sum()), int(d.max()), background)
