"""Rectangles of pixels at the raster position: glDrawPixels, glCopyPixels and glPixelZoom
(GL 2.1 sections 3.6.4, 3.6.5 and 4.3.3).

A colour image becomes fragments carrying its colours and the raster position's depth,
texture coordinates and fog distance; a depth image, fragments with its depths and the
raster colour; both go through the same fragment stage as points (texturing, fog, the
alpha, stencil and depth tests, blending, masks). A stencil image is written straight
to the stencil buffer through the stencil write mask. Source pixel ``(i, j)`` covers the
window pixels whose centres lie in the rectangle from ``(x + zoom_x * i, y + zoom_y * j)``
to ``(x + zoom_x * (i + 1), y + zoom_y * (j + 1))``, where ``(x, y)`` is the raster
position rounded to the nearest integers as Mesa rounds it (main/drawpix.c), so a
negative zoom mirrors the image about the raster position. Only the window and the
scissor box clip the rectangle. An invalid raster position draws nothing.

Pixel transfer (softgl.gl.pixel_transfer) applies as Mesa 22 applies it, which departs
from GL 2.1 in three places: glDrawPixels neither shifts nor offsets colour and stencil
indices, glCopyPixels of depth skips GL_DEPTH_SCALE and _BIAS, and the colour maps are
looked up at a 256-texel texture's index. A centre exactly on the edge between two
zoomed source pixels goes where llvmpipe sends it: Mesa draws the image (and glCopyPixels'
block) as a textured quad (st_cb_drawpixels.c) and :func:`llvmpipe_sources` picks each
pixel's source pixel with that quad's float32 arithmetic; :func:`zoom_span` decides which
pixels are covered.
"""
import numpy as np

from ..core import clipping
from ..core.pipeline import clipped_window
from . import _enums as E
from . import pixels
from .bitmap import raster, raster_fragments, unpack_bitmap
from .dispatch import glfunc, invalid_enum, invalid_value, invalid_operation
from .feedback import feed_raster_position
from .pixel_transfer import transfer

# formats glDrawPixels takes beyond the colour formats of softgl.gl.pixels
INDEX_FORMATS = (E.GL_COLOR_INDEX, E.GL_STENCIL_INDEX)
DRAW_FORMATS = set(pixels.FORMAT_COMPONENTS) | {E.GL_DEPTH_COMPONENT, *INDEX_FORMATS}
# the types of one value per component (the packed types hold colours only)
PLAIN_TYPES = (E.GL_UNSIGNED_BYTE, E.GL_BYTE, E.GL_UNSIGNED_SHORT, E.GL_SHORT, E.GL_UNSIGNED_INT,
               E.GL_INT, E.GL_FLOAT)
COPY_TYPES = (E.GL_COLOR, E.GL_DEPTH, E.GL_STENCIL)
NO_PLANES = np.zeros((0, 4))


class PixelZoom:
    """glPixelZoom's factors, initially (1, 1)."""

    def __init__(self):
        self.x, self.y = 1.0, 1.0


def zoom(c):
    z = getattr(c, "pixel_zoom", None)
    if z is None:
        z = c.pixel_zoom = PixelZoom()
    return z


@glfunc()
def glPixelZoom(c, xfactor, yfactor):
    """Set the zoom factors of glDrawPixels and glCopyPixels (any float, negative mirrors)."""
    z = zoom(c)
    z.x, z.y = float(np.float32(xfactor)), float(np.float32(yfactor))


def round_half_away(v):
    """C's lroundf of ``v`` as a float32 (Mesa keeps the raster position in float32 and
    rounds it to a pixel this way)."""
    v = float(np.float32(v))
    return int(np.sign(v) * np.floor(abs(v) + 0.5))


def zoom_span(origin, factor, n, limit, flipped=False):
    """The window pixels ``[0, limit)`` along one axis covered by ``n`` source pixels from
    ``origin`` at zoom ``factor``: ``(window coordinates, source indices)``, both ``int64``.

    A pixel is covered when its centre lies in ``[min(a, b), max(a, b))``, with ``a = origin``
    and ``b = origin + n * factor``; it shows the source pixel whose interval, closed below
    and open above in window coordinates, holds its centre: ``floor(t)`` for a positive
    zoom and ``ceil(t) - 1`` for a negative one, with ``t = (p + 0.5 - origin) / factor``.
    Mesa's rows (``flipped=True``) break the tie the other way, ``ceil(t) - 1`` for a
    positive zoom and ``floor(t)`` for a negative one: llvmpipe draws them top down.
    """
    if n == 0 or factor == 0.0:
        return np.zeros(0, np.int64), np.zeros(0, np.int64)
    a, b = float(origin), float(origin) + n * factor
    first = max(int(np.ceil(min(a, b) - 0.5)), 0)
    end = min(int(np.ceil(max(a, b) - 0.5)), limit)
    p = np.arange(first, max(first, end), dtype=np.int64)
    t = (p + 0.5 - origin) / factor
    src = (np.floor(t) if (factor > 0) != flipped else np.ceil(t) - 1).astype(np.int64)
    return p, np.clip(src, 0, n - 1)


def _fma32(a, b, c):
    """float32 fused multiply-add of float32 arrays (their float64 product is exact)."""
    return (np.float64(a) * np.float64(b) + np.float64(c)).astype(np.float32)


def llvmpipe_sources(x, y, zoom_x, zoom_y, width, height, fb_width, fb_height, px, py):
    """Source pixel ``(i, j)`` of each window pixel ``(px[k], py[l])`` as llvmpipe's textured
    quad picks it: two ``(len(py), len(px)) int64`` arrays.

    Mesa's glDrawPixels (st_cb_drawpixels.c, draw_textured_quad) draws the image as a
    NEAREST texture on a quad from ``(x, y)`` to ``(x + width * zoom_x, y + height *
    zoom_y)``: corners in float32, to clip coordinates ``x / fb_width * 2 - 1``, through the
    draw module's viewport (a fused multiply-add, y down), as st_draw_quad's triangle fan
    (lower-left, lower-right, upper-right, upper-left of the clip rectangle, ``s`` 0 to 1
    along x and ``t`` 0 to 1 from ``y`` on) with llvmpipe's float32 attribute planes
    (:func:`softgl.core.coverage.llvmpipe_planes`); the texel is ``(floor(s * width),
    floor(t * height))``, rows bottom first.
    Where a pixel centre falls exactly on the edge between two zoomed source pixels, that
    rounding decides which one it shows. A quad reaching past the window goes through
    Mesa's clipper (:func:`softgl.core.clipping.clip_triangles`) first. Pixels no triangle
    holds get -1; None when the corners are not finite.
    """
    from ..core.coverage import llvmpipe_planes
    f32 = np.float32
    zx, zy = f32(zoom_x), f32(zoom_y)
    x0, y0 = f32(x), f32(y)
    with np.errstate(over="ignore", invalid="ignore"):
        x1, y1 = x0 + f32(width) * zx, y0 + f32(height) * zy
        clip = [(v / f32(n)) * f32(2.0) - f32(1.0) for v, n in ((x0, fb_width), (y0, fb_height),
                                                                    (x1, fb_width), (y1, fb_height))]
        half_w, half_h = f32(0.5) * f32(fb_width), f32(0.5) * f32(fb_height)
        wx0, wx1 = (_fma32(c, half_w, half_w) for c in (clip[0], clip[2]))
        wy0, wy1 = (_fma32(c, -half_h, half_h) for c in (clip[1], clip[3]))
    # st_draw_quad's vertices (clip x, clip y, window x, window y down, s, t)
    corners = ((clip[0], clip[3], wx0, wy1, 0.0, 1.0), (clip[2], clip[3], wx1, wy1, 1.0, 1.0),
               (clip[2], clip[1], wx1, wy0, 1.0, 0.0), (clip[0], clip[1], wx0, wy0, 0.0, 0.0))
    win = np.array([[float(v[2]), fb_height - float(v[3]), 0.0, 1.0] for v in corners])
    var = np.array([[v[4], v[5]] for v in corners])
    if not np.all(np.isfinite(win)):
        return None
    tris = np.array([[0, 1, 2], [0, 2, 3]], np.int32)
    p_clip = np.array([[float(v[0]), float(v[1]), 0.0, 1.0] for v in corners])
    if clipping.any_outside(p_clip, np.zeros_like(p_clip), NO_PLANES):
        # past the window the quad goes through Mesa's clipper, which makes new corners
        p_clip, var, tris, _, _ = clipping.clip_triangles(
            p_clip, np.zeros_like(p_clip), var, tris, np.zeros(2, np.int32), np.zeros(2, np.uint8), NO_PLANES,
            clipping.NO_GUARD_BAND)
        made = clipped_window(p_clip[4:], (0, 0, fb_width, fb_height), fb_height).astype(np.float64)
        win = np.vstack([win, np.stack([made[:, 0], fb_height - made[:, 1], np.zeros(len(made)), made[:, 2]], 1)])
    cols = np.asarray(px, np.float64)[None, :]
    centres_y = np.asarray(py, np.float64)[:, None] + 0.5
    rows = (fb_height - 1 - np.asarray(py, np.float64))[:, None]          # llvmpipe's rows, y down
    si = np.zeros((len(py), len(px)), np.int64)
    sj = np.zeros_like(si)
    todo = np.ones(si.shape, bool)
    planes = np.empty((3, 3), np.float32)
    for a, b, c in tris.tolist():
        (xa, ya), (xb, yb), (xc, yc) = win[a, :2], win[b, :2], win[c, :2]
        area = (xb - xa) * (yc - ya) - (xc - xa) * (yb - ya)
        if area == 0:
            continue
        # the pixels whose centres the triangle holds (edges shared with a neighbour go to
        # the first triangle; zoom_span has already decided the rectangle's own edges)
        edges = [(ex1 - ex0) * (centres_y - ey0) - (ey1 - ey0) * (cols + 0.5 - ex0)
                 for (ex0, ey0), (ex1, ey1) in (((xa, ya), (xb, yb)), ((xb, yb), (xc, yc)), ((xc, yc), (xa, ya)))]
        mine = todo & np.all([e * np.sign(area) >= 0 for e in edges], axis=0)
        if not mine.any():
            continue
        llvmpipe_planes(win, var, *((b, a, c) if area < 0 else (a, b, c)), fb_height, 0, planes)
        s = _fma32(planes[1, 2], rows, _fma32(planes[1, 1], cols, planes[1, 0]))
        t = _fma32(planes[2, 2], rows, _fma32(planes[2, 1], cols, planes[2, 0]))
        si[mine] = np.clip(np.floor(s * f32(width)), 0, width - 1).astype(np.int64)[mine]
        sj[mine] = np.clip(np.floor(t * f32(height)), 0, height - 1).astype(np.int64)[mine]
        todo &= ~mine
    si[todo] = sj[todo] = -1
    return si, sj


def _scissor(c, xs, ys):
    if E.GL_SCISSOR_TEST not in c.enabled:
        return np.ones(len(xs), bool)
    sx, sy, sw, sh = c.scissor_box
    return (xs >= sx) & (xs < sx + sw) & (ys >= sy) & (ys < sy + sh)


@glfunc()
def draw_image(c, kind, image):
    """Draw ``image`` (rows bottom first) at the raster position under the zoom: ``kind``
    is GL_COLOR (``(h, w, 4)`` RGBA in [0, 1]), GL_DEPTH (``(h, w)`` in [0, 1]) or
    GL_STENCIL (``(h, w)`` integer indices). Pixel transfer has been applied already.
    :func:`zoom_span` says which pixels are drawn, :func:`llvmpipe_sources` which source
    pixel each shows (Mesa draws glDrawPixels and glCopyPixels as textured quads)."""
    r = raster(c)
    if not r.valid or (c.fbo is not None and c.drawing_nowhere(E.GL_INVALID_OPERATION)):
        return
    fb = c.fb
    h, w = image.shape[:2]
    z = zoom(c)
    x, y = round_half_away(r.window[0]), round_half_away(r.window[1])
    px, si = zoom_span(x, z.x, w, fb.width)
    py, sj = zoom_span(y, z.y, h, fb.height, flipped=True)
    if not len(px) or not len(py):
        return
    xs = np.tile(px, len(py))
    ys = np.repeat(py, len(px))
    cols, rows = np.meshgrid(si, sj)
    # at zoom +-1 no pixel centre is on an edge between source pixels: zoom_span's rule is exact
    picked = None if abs(z.x) == 1.0 and abs(z.y) == 1.0 else llvmpipe_sources(
        x, y, z.x, z.y, w, h, fb.width, fb.height, px, py)
    if picked is not None:
        held = picked[0] >= 0          # elsewhere (a centre on the rectangle's edge) zoom_span's rule
        cols, rows = np.where(held, picked[0], cols), np.where(held, picked[1], rows)
    values = image[rows, cols].reshape((len(xs),) + image.shape[2:])
    if kind == E.GL_COLOR:
        raster_fragments(c, xs, ys, colors=np.clip(values, 0.0, 1.0), fog_distance=0.0)
    elif kind == E.GL_DEPTH:
        raster_fragments(c, xs, ys, depths=values, fog_distance=0.0)
    else:
        keep = _scissor(c, xs, ys)
        xs, ys, values = xs[keep], ys[keep], values[keep]
        m = np.uint8(c.stencil_writemask & 0xFF)
        old = fb.stencil[ys, xs]
        fb.stencil[ys, xs] = (old & ~m) | ((values & 0xFF).astype(np.uint8) & m)


# GL 1.2's packed types: one element a pixel, for the colour formats only
PACKED_TYPE_NAMES = tuple(getattr(E, "GL_UNSIGNED_" + n) for n in (
    "BYTE_3_3_2", "BYTE_2_3_3_REV", "SHORT_5_6_5", "SHORT_5_6_5_REV", "SHORT_4_4_4_4", "SHORT_4_4_4_4_REV",
    "SHORT_5_5_5_1", "SHORT_1_5_5_5_REV", "INT_8_8_8_8", "INT_8_8_8_8_REV", "INT_10_10_10_2", "INT_2_10_10_10_REV"))


def _format_type_error(fmt, gltype):
    if gltype == E.GL_BITMAP:               # one bit a pixel, for the index formats only
        return None if fmt in INDEX_FORMATS else E.GL_INVALID_ENUM
    if fmt not in DRAW_FORMATS or gltype not in PLAIN_TYPES + PACKED_TYPE_NAMES:
        return E.GL_INVALID_ENUM
    if gltype in PACKED_TYPE_NAMES:
        if fmt not in pixels.FORMAT_COMPONENTS:
            return E.GL_INVALID_OPERATION       # a packed type for an index or depth format
        # softgl.gl.pixels decodes the packed types and knows which formats each takes
        check = getattr(pixels, "format_type_error", None)
        return E.GL_INVALID_ENUM if check is None else check(fmt, gltype)
    return None


def image_from_client(c, width, height, fmt, gltype, data):
    """A client image under the unpack state and pixel transfer -> ``(kind, image)`` as
    :func:`draw_image` takes it."""
    t = transfer(c)
    if fmt in pixels.FORMAT_COMPONENTS:
        values = pixels.unpack(c, width, height, fmt, gltype, data)
        rgba = pixels.to_rgba(pixels.to_unit_float(values, gltype), fmt, 1.0)
        return E.GL_COLOR, t.apply_color(rgba, texel_lookup=True) if t.color_ops() else rgba
    if gltype == E.GL_BITMAP:
        values = unpack_bitmap(c, width, height, data).astype(np.uint8)
    else:
        values = pixels.unpack(c, width, height, E.GL_RED, gltype, data)[..., 0]     # one value a pixel
    if fmt == E.GL_DEPTH_COMPONENT:
        return E.GL_DEPTH, t.apply_depth(pixels.to_unit_float(values, gltype))
    indices = np.rint(values).astype(np.int64) if gltype == E.GL_FLOAT else values.astype(np.int64)
    # Mesa's glDrawPixels neither shifts nor offsets colour or stencil indices
    if fmt == E.GL_STENCIL_INDEX:
        return E.GL_STENCIL, t.apply_stencil(indices, shift=False)
    rgba = t.index_to_rgba(indices, shift=False)
    return E.GL_COLOR, t.apply_color(rgba, texel_lookup=True) if t.color_ops() else rgba


@glfunc(listable=False)
def glDrawPixels(c, width, height, format, type, data):
    """Draw a client image at the current raster position.

    Parameters
    ----------
    width, height : int
        The image's size (negative: GL_INVALID_VALUE).
    format : GLenum
        GL_RGBA, GL_RGB, GL_BGRA, GL_BGR, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_ALPHA, GL_RED,
        GL_GREEN, GL_BLUE (missing colour components are 0, a missing alpha 1),
        GL_DEPTH_COMPONENT, GL_STENCIL_INDEX or GL_COLOR_INDEX (through the I_TO_* maps).
    type : GLenum
        A type softgl.gl.pixels decodes (GL_UNSIGNED_BYTE, GL_FLOAT, ...), or GL_BITMAP (one
        bit a pixel, as glBitmap reads them) for the index formats.
    data : bytes, sequence or array
        Rows bottom first under the GL_UNPACK_* state; too short raises ValueError.
    """
    err = _format_type_error(format, type)
    if int(width) < 0 or int(height) < 0:
        return invalid_value(c)
    if err is not None:
        return c.set_error(err)
    if c.render_mode != E.GL_RENDER:   # feedback: a token (even for an empty image, as Mesa); select: nothing
        return feed_raster_position(c, E.GL_DRAW_PIXEL_TOKEN)
    width, height = int(width), int(height)
    if width == 0 or height == 0:
        return None
    try:
        kind, image = image_from_client(c, width, height, format, type, data)
    except pixels.ShortData as e:
        raise ValueError(f"glDrawPixels: {e}") from None
    draw_image(kind, image)     # the decoded image is what a display list keeps


@glfunc()
def glCopyPixels(c, x, y, width, height, type):
    """Copy a block of the read buffer (colour, depth or stencil) to the raster position,
    through pixel transfer, the zoom and (colour and depth) the fragment stage; the source
    is read whole first, so overlapping blocks copy as GL says."""
    if type not in COPY_TYPES:
        return invalid_enum(c)
    if int(width) < 0 or int(height) < 0:
        return invalid_value(c)
    from .draw_buffers import reads_nothing
    if type == E.GL_COLOR and reads_nothing(c):
        return invalid_operation(c)
    x, y, width, height = int(x), int(y), int(width), int(height)
    if width == 0 or height == 0 or not raster(c).valid:
        return None
    if c.render_mode != E.GL_RENDER:
        return feed_raster_position(c, E.GL_COPY_PIXEL_TOKEN)
    fb = c.fb
    if c.fbo is not None:               # the source is the read framebuffer's
        from .framebuffer_objects import read_framebuffer, read_incomplete
        if read_incomplete(c) or c.fbo_incomplete:
            return c.set_error(E.GL_INVALID_OPERATION)       # as Mesa
        fb = read_framebuffer(c)
    t = transfer(c)
    if type == E.GL_COLOR:
        rgba = pixels.read_block(read_color(c), x, y, width, height).astype(np.float32) / np.float32(255.0)
        image = t.apply_color(rgba, texel_lookup=True) if t.color_ops() else rgba
        kind = E.GL_COLOR
    elif type == E.GL_DEPTH:
        # as Mesa's, whose copy shader writes the depth it reads: no GL_DEPTH_SCALE or _BIAS
        image, kind = pixels.read_block(fb.depth, x, y, width, height), E.GL_DEPTH
    else:
        image, kind = t.apply_stencil(pixels.read_block(fb.stencil, x, y, width, height)), E.GL_STENCIL
    draw_image.impl(c, kind, image)


def read_color(c):
    """The colour plane glReadPixels, glCopyPixels and glAccum read."""
    from .draw_buffers import read_color_plane
    return read_color_plane(c)


def zoom_state_values(c, pname):
    z = zoom(c)
    return {E.GL_ZOOM_X: (z.x,), E.GL_ZOOM_Y: (z.y,)}.get(pname)


__all__ = ["glDrawPixels", "glCopyPixels", "glPixelZoom"]
