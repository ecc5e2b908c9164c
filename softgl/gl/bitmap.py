"""The current raster position and bitmaps: glRasterPos*, glWindowPos*, glBitmap
(GL 2.1 sections 2.13 and 3.7), and the GL_CURRENT_RASTER_* queries.

glRasterPos sends a point through the vertex stage (modelview, projection, lighting,
the texture matrix) and keeps its window position, colour and texture coordinates,
or marks the position invalid when the point is clipped. glBitmap turns each set bit
of a bitmap into a fragment at ``floor(x_r - x_orig) + i, floor(y_r - y_orig) + j``
carrying the raster colour, depth and texture coordinates, sends the fragments through
the same fragment stage as points (texturing, fog, alpha, stencil and depth tests,
blending, masks) and advances the raster position by ``(xmove, ymove)``. Fragments are
clipped by the window and the scissor box only: the viewport does not clip bitmaps.
"""
import numpy as np

from ..core import texture as core_texture
from ..core.kernel_lock import KERNELS
from ..core.pipeline import window_coordinates, NO_TEXTURES
from ..core.points import rasterize_points
from ..core.varyings import V_SHORT, V_FRONT, V_FOG
from ..core.vertex import run_vertex_stage
from . import _enums as E
from .context import MAX_TEXTURE_UNITS
from .dispatch import glfunc, invalid_value

# Mesa (main/drawpix.c) adds this before flooring the bitmap's origin, so that a raster
# position a rounding error below a pixel edge lands on the pixel above it
ORIGIN_EPSILON = 0.0001
FAR = 2.0 ** 30


def bitmap_corner(raster, origin):
    """The pixel column (or row) of a bitmap's lower-left corner, as Mesa's _mesa_Bitmap
    computes it: ``IFLOOR(raster + epsilon - origin)`` in float32. IFLOOR's float trick
    (the difference of two biased floats' bits) gives 0 for NaN, so a NaN raster position
    or origin puts the corner at 0 (checked: a NaN yorig draws the bitmap from row 0); None
    where the corner is so far off that no framebuffer holds a pixel of it."""
    f = np.float32
    with np.errstate(all="ignore"):
        corner = (f(raster) + f(ORIGIN_EPSILON)) - f(origin)
    if np.isnan(corner):
        return 0
    return int(np.floor(corner)) if abs(corner) < FAR else None


class RasterPosition:
    """GL's current raster position (GL 2.1 table 6.5), initially (0, 0, 0, 1), valid, white."""

    def __init__(self):
        self.window = (0.0, 0.0, 0.0, 1.0)
        self.valid = True
        self.color = (1.0, 1.0, 1.0, 1.0)
        self.texcoords = [(0.0, 0.0, 0.0, 1.0)] * MAX_TEXTURE_UNITS
        self.distance = 0.0


def raster(c):
    """The context's raster position, made on first use."""
    r = getattr(c, "raster_position", None)
    if r is None:
        r = c.raster_position = RasterPosition()
    return r


def _set_raster_pos(c, x, y, z, w):
    p_object = np.array([[float(x), float(y), float(z), float(w)]])
    lighting = c.lighting_state()
    p_eye, p_clip, var, _ = run_vertex_stage(
        p_object, np.array([c.normal], np.float64), np.array([c.color], np.float64), np.zeros(1, np.int32),
        c.modelview, c.projection, lighting, normalize=E.GL_NORMALIZE in c.enabled,
        rescale=E.GL_RESCALE_NORMAL in c.enabled)
    r = raster(c)
    clip = p_clip[0].copy()
    eye = p_eye[0].copy()
    # GL 2.1 section 2.13: the point is clipped against the view volume and the enabled user
    # planes; a clipped point leaves the position invalid (and everything else as it was)
    planes = c.geometry_state().user_planes
    inside = (np.isfinite(clip).all() and all(-clip[3] <= clip[k] <= clip[3] for k in range(3))
              and all(float(np.dot(plane, eye)) >= 0.0 for plane in planes))
    if not inside:
        r.valid = False
        return
    win = window_coordinates(clip[None], c.viewport, c.depth_range)[0]
    r.valid = True
    r.window = (float(win[0]), float(win[1]), float(win[2]), float(clip[3]))
    # Mesa clamps a lit colour; without lighting it copies the current colour as it is
    lit = E.GL_LIGHTING in c.enabled
    r.color = tuple(float(v) for v in (np.clip(var[0, V_FRONT:V_FRONT + 4], 0.0, 1.0) if lit else c.color))
    with np.errstate(over="ignore", invalid="ignore"):
        e = eye[:3].astype(np.float32)      # in float, as Mesa: a 1e-38 coordinate squares to 0
        r.distance = float(np.sqrt(np.dot(e, e)))
    r.texcoords = [tuple(float(v) for v in np.asarray(c.texcoord[u], np.float64) @ c.texture_stacks[u][-1].T)
                   for u in range(MAX_TEXTURE_UNITS)]


@glfunc()
def glRasterPos4f(c, x, y, z, w):
    """Set the raster position to the object-space point (x, y, z, w)."""
    _set_raster_pos(c, x, y, z, w)


def glRasterPos2f(x, y):
    glRasterPos4f(x, y, 0.0, 1.0)


def glRasterPos3f(x, y, z):
    glRasterPos4f(x, y, z, 1.0)


@glfunc()
def glWindowPos3f(c, x, y, z):
    """Set the raster position in window coordinates, bypassing the transforms
    (GL 2.1 section 2.13): z in [0, 1] goes through the depth range; the position is
    valid, with the current colour, texture coordinates as they are, distance 0."""
    n, f = c.depth_range
    zc = 0.0 if z != z else min(max(float(z), 0.0), 1.0)       # NaN: 0, as Mesa's clamp
    r = raster(c)
    r.valid = True
    r.window = (float(x), float(y), n + zc * (f - n), 1.0)
    r.color = tuple(0.0 if v != v else min(max(float(v), 0.0), 1.0) for v in c.color)    # Mesa: clamped, NaN 0
    r.texcoords = [tuple(float(v) for v in c.texcoord[u]) for u in range(MAX_TEXTURE_UNITS)]
    r.distance = 0.0


def glWindowPos2f(x, y):
    glWindowPos3f(x, y, 0.0)


def _define_variants(ns):
    """The d, i, s (and f) type forms and their v forms of glRasterPos and glWindowPos."""
    base = {"glRasterPos2": glRasterPos2f, "glRasterPos3": glRasterPos3f, "glRasterPos4": glRasterPos4f,
            "glWindowPos2": glWindowPos2f, "glWindowPos3": glWindowPos3f}
    for name, f in base.items():
        n = int(name[-1])
        for suf in ("d", "f", "i", "s"):
            ns[name + suf] = f
            ns[name + suf + "v"] = (lambda f, n: lambda v: f(*_vector(v, n)))(f, n)


def _vector(v, n):
    values = tuple(np.asarray(v, np.float64).reshape(-1))
    if len(values) < n:
        raise ValueError(f"a vector of {n} coordinates is needed, got {len(values)}")
    return values[:n]


_define_variants(globals())


# --- glBitmap ------------------------------------------------------------------------

def unpack_bitmap(c, width, height, data):
    """A client bitmap as ``(height, width) bool``, rows bottom first, read under
    GL_UNPACK_ROW_LENGTH, SKIP_ROWS, SKIP_PIXELS, ALIGNMENT and LSB_FIRST (GL 2.1
    section 3.6.4: rows of ``row_length`` bits packed into bytes, padded to the alignment)."""
    store = c.pixel_store
    row_length = store.get(E.GL_UNPACK_ROW_LENGTH, 0) or width
    skip_rows = store.get(E.GL_UNPACK_SKIP_ROWS, 0)
    skip_pixels = store.get(E.GL_UNPACK_SKIP_PIXELS, 0)
    align = c.unpack_alignment
    stride = -(-(-(-row_length // 8)) // align) * align        # bytes per row
    if isinstance(data, (bytes, bytearray, memoryview)):
        raw = np.frombuffer(data, np.uint8)
    elif isinstance(data, str):
        raw = np.frombuffer(data.encode("latin-1"), np.uint8)
    else:
        raw = np.asarray(data).reshape(-1).astype(np.uint8)
    need = (skip_rows + height - 1) * stride + -(-(skip_pixels + width) // 8)
    if raw.size < need:
        raise ValueError(f"glBitmap: the bitmap holds {raw.size} bytes; a {width}x{height} bitmap under "
                         f"the unpack state needs {need}")
    rows = raw[skip_rows * stride:(skip_rows + height) * stride].reshape(height, stride)
    bits = np.unpackbits(rows, axis=1, bitorder="little" if store.get(E.GL_UNPACK_LSB_FIRST, 0) else "big")
    return bits[:, skip_pixels:skip_pixels + width].astype(bool)


@glfunc(listable=False)
def glBitmap(c, width, height, xorig, yorig, xmove, ymove, bitmap):
    """Draw a bitmap at the raster position and move the position by (xmove, ymove).

    Parameters
    ----------
    width, height : int
        The bitmap's size in pixels (>= 0; negative gives GL_INVALID_VALUE).
    xorig, yorig : float
        The bitmap's origin, relative to its lower left corner.
    xmove, ymove : float
        The raster position's move in window coordinates.
    bitmap : bytes, sequence of ints or array, or None
        Rows bottom first, one bit per pixel, under the GL_UNPACK_* state; None draws nothing
        (the position still moves).
    """
    width, height = int(width), int(height)
    if width < 0 or height < 0:
        return invalid_value(c)
    bits = None
    if bitmap is not None and width and height:
        bits = unpack_bitmap(c, width, height, bitmap)      # unpacked now, also into a display list
    _bitmap_bits(width, height, float(xorig), float(yorig), float(xmove), float(ymove), bits)


@glfunc()
def _bitmap_bits(c, width, height, xorig, yorig, xmove, ymove, bits):
    if c.render_mode != E.GL_RENDER:
        bits = None         # selection and feedback touch no pixels; the position still moves (Mesa)
    draw_bitmaps(c, [(xorig, yorig, xmove, ymove, bits)])


@glfunc()
def bitmap_run(c, bitmaps):
    """Unpacked bitmaps drawn as consecutive glBitmap calls would (GLUT's bitmap text):
    ``bitmaps`` as :func:`draw_bitmaps` takes them; recorded into a display list whole."""
    draw_bitmaps(c, bitmaps)


def draw_bitmaps(c, bitmaps):
    """Draw ``bitmaps`` one after another from the raster position, each a tuple
    ``(xorig, yorig, xmove, ymove, bits)`` with ``bits`` a ``(h, w) bool`` array (rows
    bottom first) or None, as that many glBitmap calls would: one fragment pass for all."""
    r = raster(c)
    if not r.valid:
        return
    if c.fbo is not None and c.render_mode == E.GL_RENDER and c.drawing_nowhere(E.GL_INVALID_OPERATION):
        return                      # Mesa leaves the raster position where it was
    xs, ys = [], []
    x, y = r.window[0], r.window[1]
    for xorig, yorig, xmove, ymove, bits in bitmaps:
        if c.render_mode == E.GL_FEEDBACK:     # one GL_BITMAP_TOKEN a bitmap, at the position before its move
            from .feedback import feed_raster_position
            feed_raster_position(c, E.GL_BITMAP_TOKEN, (x, y) + tuple(r.window[2:]))
        x0, y0 = bitmap_corner(x, xorig), bitmap_corner(y, yorig)
        if bits is not None and bits.size and x0 is not None and y0 is not None:
            j, i = np.nonzero(bits)
            xs.append(x0 + i)
            ys.append(y0 + j)
        x, y = x + xmove, y + ymove
    r.window = (x, y) + tuple(r.window[2:])
    if xs:
        raster_fragments(c, np.concatenate(xs), np.concatenate(ys))


def raster_fragments(c, xs, ys, colors=None, depths=None, fog_distance=None):
    """One fragment per (x, y) pixel with the raster position's depth, colour and texture
    coordinates, through the fragment stage that points use.

    ``colors (n, 4)`` and ``depths (n,)``, when given, replace the raster colour and depth
    per fragment (glDrawPixels and glCopyPixels); ``fog_distance`` the raster distance.
    """
    r = raster(c)
    units = c.texture_units()
    packed = core_texture.pack_units(units) if units else NO_TEXTURES
    n_units = packed[4]
    rs = c.raster_state()
    fb = c.fb
    x0, y0, x1, y1 = 0, 0, fb.width, fb.height
    if E.GL_SCISSOR_TEST in c.enabled:
        sx, sy, sw, sh = c.scissor_box
        x0, y0, x1, y1 = max(x0, sx), max(y0, sy), min(x1, sx + sw), min(y1, sy + sh)
    rs.clip_rect = (x0, y0, max(x0, x1), max(y0, y1))
    rs.tex_units, rs.var_tex, rs.phong_col = n_units, V_SHORT, 0
    rs.point_size, rs.cull, rs.separate_specular, rs.two_sided = 1.0, 0, False, False
    rs.offset_enables = (False, False, False)
    istate, fstate = rs.pack()
    n = len(xs)
    win = np.empty((n, 4))
    win[:, 0], win[:, 1] = xs + 0.5, ys + 0.5
    win[:, 2], win[:, 3] = r.window[2] if depths is None else depths, 1.0
    var = np.zeros((n, V_SHORT + 4 * n_units))
    # the raster colour is stored unclamped when unlit (as Mesa keeps it); its pixels are clamped
    var[:, V_FRONT:V_FRONT + 4] = np.clip(np.nan_to_num(r.color if colors is None else colors, nan=0.0), 0.0, 1.0)
    var[:, V_FOG] = r.distance if fog_distance is None else fog_distance
    for u in range(n_units):
        var[:, V_SHORT + 4 * u:V_SHORT + 4 * u + 4] = r.texcoords[u]
    from .draw_buffers import each_draw_plane
    with KERNELS:
        each_draw_plane(c, lambda: rasterize_points(fb, win, var, np.arange(n, dtype=np.int32), istate, fstate,
                                                    packed[:4]))


# --- queries ---------------------------------------------------------------------------

def raster_state_values(c, pname):
    """glGet values of the GL_CURRENT_RASTER_* state, or None for another pname."""
    r = raster(c)
    values = {
        E.GL_CURRENT_RASTER_POSITION: r.window, E.GL_CURRENT_RASTER_POSITION_VALID: (r.valid,),
        E.GL_CURRENT_RASTER_COLOR: r.color, E.GL_CURRENT_RASTER_DISTANCE: (r.distance,),
        E.GL_CURRENT_RASTER_TEXTURE_COORDS: r.texcoords[c.active_texture], E.GL_CURRENT_RASTER_INDEX: (1.0,),
    }
    return values.get(pname)


__all__ = [n for n in dir() if n.startswith(("glRasterPos", "glWindowPos"))] + ["glBitmap"]
