"""The framebuffer: RGBA8 colour, float depth and 8-bit stencil, rows bottom first (GL window order)."""
from collections import namedtuple

import numpy as np

# The planes a kernel writes fragments to (a Framebuffer's, as arrays):
# colour (H, W, 4) uint8, depth (H, W) float32, stencil (H, W) uint8
Buffers = namedtuple("Buffers", "color depth stencil")


def unorm8(values):
    """Colours in [0, 1] to 8 bits the way the fragment stage stores them (float32, half to even)."""
    v = np.clip(np.nan_to_num(np.asarray(values, np.float32)), 0, 1) * np.float32(255)
    return np.rint(v).astype(np.uint8)


Z24_MAX = 0xFFFFFF      # the largest 24-bit depth: Mesa's OSMesa depth buffer is Z24_S8


def z24_to_depth(k):
    """24-bit depths ``k`` (integers) as the float32 values the depth plane holds,
    ``float32(k * (1 / (2**24 - 1)))`` as Mesa unpacks Z24 (u_format_zs.c
    z24_unorm_to_z32_float): these are what glReadPixels(GL_FLOAT) returns."""
    return (np.asarray(k, np.float64) * (1.0 / Z24_MAX)).astype(np.float32)


def depth_to_z24(depth):
    """The 24-bit integers (uint32) behind depth-plane values made by :func:`z24_to_depth`
    (or by the fragment stage's ``z24_depth``): the inverse of that one-to-one map."""
    d = np.asarray(depth, np.float32)
    k = np.clip(np.floor(d.astype(np.float64) * Z24_MAX), 0, Z24_MAX).astype(np.int64)
    # float32 rounding may put the value just under k / (2**24 - 1): of k and k + 1 the one
    # that maps back to the stored value is the integer
    k = np.where((z24_to_depth(k) != d) & (k < Z24_MAX), k + 1, k)
    return k.astype(np.uint32)


def clear_depth_value(depth):
    """glClearDepth's value as Mesa stores it: the nearest 24-bit depth (util_pack_z's
    lrint(z * (2**24 - 1)) in double), as a depth-plane float32."""
    z = min(max(float(depth), 0.0), 1.0)
    return z24_to_depth(np.rint(z * Z24_MAX))[()]


class Framebuffer:
    """An offscreen framebuffer of ``width`` x ``height`` pixels.

    Attributes
    ----------
    color : (H, W, 4) uint8
    depth : (H, W) float32, window depth in [0, 1]; from GL, one of the 2**24 values
        k / (2**24 - 1) of Mesa's 24-bit depth buffer (:func:`z24_to_depth`)
    stencil : (H, W) uint8
    Row 0 is the bottom row, as GL's window coordinates count.
    """

    has_alpha = True    # False for a framebuffer object drawing into an RGB image: alpha is not written

    def __init__(self, width, height):
        width, height = int(width), int(height)
        if width <= 0 or height <= 0:
            raise ValueError(f"framebuffer size must be positive, got {width}x{height}")
        self.width, self.height = width, height
        self.color = np.zeros((height, width, 4), np.uint8)
        self.depth = np.ones((height, width), np.float32)
        self.stencil = np.zeros((height, width), np.uint8)

    def clear(self, rect, color=None, color_mask=(True, True, True, True), depth=None, stencil=None,
              stencil_mask=0xFF):
        """Clear the pixels of ``rect = (x0, y0, x1, y1)`` (end exclusive) in the buffers given.

        ``color`` is RGBA in [0, 1] written through ``color_mask``; ``depth`` in [0, 1];
        ``stencil`` an integer written through ``stencil_mask``.
        """
        x0, y0, x1, y1 = rect
        if x0 >= x1 or y0 >= y1:
            return
        if color is not None:
            c = unorm8(color)
            region = self.color[y0:y1, x0:x1]
            if all(color_mask):
                region.view(np.uint32)[...] = c.view(np.uint32)[0]   # one packed RGBA8 store per pixel
            else:
                for k in range(4):
                    if color_mask[k]:
                        region[..., k] = c[k]
        if depth is not None:
            self.depth[y0:y1, x0:x1] = clear_depth_value(depth)
        if stencil is not None:
            m = stencil_mask & 0xFF
            region = self.stencil[y0:y1, x0:x1]
            region[...] = (region & np.uint8(~m & 0xFF)) | np.uint8(int(stencil) & m)

    def image(self):
        """The colour buffer as an (H, W, 4) uint8 array, top row first."""
        return self.color[::-1].copy()
