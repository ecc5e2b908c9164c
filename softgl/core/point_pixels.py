"""Which pixels an aliased point covers, as Mesa's llvmpipe decides them.

GL 2.1 section 3.4 draws a point of size 1 in the pixel holding its window position.
llvmpipe's legacy (non-sprite) point set-up (``lp_setup_point.c``) first snaps the float32
position to its 1/256-pixel grid with ``util_iround`` (round half away from zero, in
float32), x from the left and y down from the top of the window-system buffer, then moves
y one subpixel up (its bottom-edge fill rule), and takes the pixel holding the snapped
position (odd sizes) or the pixel corner nearest it (even sizes). A point at window
x = 7.999999 is therefore drawn in column 8, and a point a hair below a pixel row's edge
(counted down) in the row below it. Its size in whole pixels rounds half down (2.5 draws
2 x 2 pixels), as :func:`llvmpipe_point_width` computes.
"""
import numpy as np

SUBPIXEL = 256         # llvmpipe's FIXED_ONE


def _iround32(a):
    """Mesa's util_iround in float32: ``(int)(a + 0.5f)``, ``(int)(a - 0.5f)`` below 0."""
    a = np.asarray(a, np.float32)
    half = np.float32(0.5)
    return np.where(a >= 0, np.trunc(a + half), np.trunc(a - half)).astype(np.int64)


def llvmpipe_point_centres(win, points, fb_height):
    """``win (N, 4)`` with the window x, y of the vertices in ``points`` moved so that the
    rasterizer's point kernel, which takes the pixel holding a point's position (odd sizes)
    or the pixel corner nearest it (even sizes), draws the pixels llvmpipe draws: a copy.

    x becomes the snapped x; y the snapped y (counted down from ``fb_height``, one subpixel
    up) plus half a subpixel, counted up again, which lies in the same pixel and nearest the
    same corner as llvmpipe's integer position."""
    win = win.copy()
    v = np.unique(points)
    x, y_down = win[v, 0].astype(np.float32), (fb_height - win[v, 1]).astype(np.float32)
    sub = np.float32(SUBPIXEL)
    with np.errstate(invalid="ignore", over="ignore"):
        win[v, 0] = _iround32(x * sub) / SUBPIXEL
        win[v, 1] = fb_height - (_iround32(y_down * sub) - 1 + 0.5) / SUBPIXEL
    return win


def llvmpipe_point_width(size):
    """The whole-pixel side of a legacy point of ``size`` (a float or an array), as llvmpipe's
    point set-up rounds it: ``(util_iround(256 size) + 127) & ~255``, at least one pixel, so
    a half-integer size rounds down (1.5 draws one pixel, 2.5 two) and 2.502 rounds up. NaN
    draws one pixel; sizes are at most 255 (the caller's clamp)."""
    size = np.nan_to_num(np.asarray(size, np.float32), nan=1.0, posinf=255.0, neginf=1.0)
    snapped = _iround32(np.clip(size, np.float32(0.0), np.float32(255.0)) * np.float32(SUBPIXEL))
    return np.maximum((snapped + SUBPIXEL // 2 - 1) >> 8, 1).astype(np.float64)
