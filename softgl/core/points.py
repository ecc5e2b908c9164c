"""Points and point sprites: aliased square points to fragments (GL 2.1 section 3.4), and
GL_POINT_SPRITE squares drawn as two triangles (GL 2.0 section 3.4.1).
"""
import math

import numpy as np
from numba import njit

from .coverage import drawable
from .fragment import process_fragment
from .framebuffer import Buffers
from .gbuffer import NO_TARGET, ID_OBJECT, ID_PRIMITIVE
from .point_pixels import llvmpipe_point_centres, llvmpipe_point_width
from .profile import stage
from .state import (
    I_CLIP_X0, I_CLIP_Y0, I_CLIP_X1, I_CLIP_Y1, I_TEX_UNITS, I_VAR_TEX, I_SEPARATE_SPECULAR, I_GBUFFER, I_OBJECT,
    I_POINT_SPRITE, I_CULL, I_FRONT_CCW, I_TWO_SIDED, I_OFFSET_FILL, I_OFFSET_POINT, F_POINT_SIZE, F_POINT_SIZE_MIN,
    F_POINT_SIZE_MAX, F_POINT_ATTENUATION, sizes_as_drawn,
)
from .texenv import apply_textures_call, quad_lods
from .texture import Textures
from .triangles import rasterize_triangles
from .varyings import V_FRONT, V_FRONT_SPEC, V_FOG, vertex_rgba


@njit(cache=True, forceinline=True)
def _write_gbuffer_point(gb, x, y, var, v, ist):
    """Record a point's fragment: its vertex's varyings, the object id and the vertex's index."""
    cols = gb.columns
    for k in range(cols.shape[0]):
        gb.attrs[y, x, k] = var[v, cols[k]] if cols[k] >= 0 else 0.0
    gb.ids[y, x, ID_OBJECT] = ist[I_OBJECT]
    gb.ids[y, x, ID_PRIMITIVE] = v


@njit(cache=True)
def _raster_points(win, var, points, ist, fst, buffers, textures, gb):
    """Aliased square points (GL 2.1 section 3.4): a size x size block of pixels centred on
    the pixel holding the vertex for odd sizes, on the nearest pixel corner for even sizes;
    with ``I_GBUFFER``, the kept fragments recorded in ``gb`` (primitive: the vertex index)."""
    gmode = ist[I_GBUFFER]
    cx0, cy0, cx1, cy1 = ist[I_CLIP_X0], ist[I_CLIP_Y0], ist[I_CLIP_X1], ist[I_CLIP_Y1]
    size = int(max(1.0, math.floor(fst[F_POINT_SIZE] + 0.5)))
    sep = ist[I_SEPARATE_SPECULAR] != 0
    n_units, tex_col = ist[I_TEX_UNITS], ist[I_VAR_TEX]
    sr = sg = sb = 0.0
    for p in range(points.shape[0]):
        v = np.int64(points[p])     # an int64 index, as the lines and triangles pass (int() keeps int32)
        px, py = win[v, 0], win[v, 1]
        r, g, b, a = vertex_rgba(var, v, V_FRONT)
        if sep:
            sr, sg, sb, _ = vertex_rgba(var, v, V_FRONT_SPEC)
        if n_units:
            w = (1.0, 0.0, 0.0)
            lods = quad_lods(var, v, v, v, w, w, w, tex_col, n_units, textures)
            r, g, b, a = apply_textures_call(r, g, b, a, var, v, v, v, w, lods, tex_col, n_units, textures)
        if size % 2:
            i0 = int(math.floor(px)) - (size - 1) // 2
            j0 = int(math.floor(py)) - (size - 1) // 2
        else:
            i0 = int(math.floor(px + 0.5)) - size // 2
            j0 = int(math.floor(py + 0.5)) - size // 2
        for j in range(max(j0, cy0), min(j0 + size, cy1)):
            for i in range(max(i0, cx0), min(i0 + size, cx1)):
                if process_fragment(i, j, win[v, 2], r, g, b, a, sr, sg, sb, var[v, V_FOG], ist, fst,
                                    buffers.color, buffers.depth, buffers.stencil) and gmode:
                    _write_gbuffer_point(gb, i, j, var, v, ist)


def point_sizes(var, points, fstate):
    """Each point's derived size with GL_POINT_DISTANCE_ATTENUATION (a, b, c) (GL 1.4 section
    3.4): ``clamp(size / sqrt(a + b d + c d^2), min, max)``, d = |z_eye| as Mesa takes it; None
    when the attenuation is GL's (1, 0, 0) and every point has the one size."""
    a, b, c = fstate[F_POINT_ATTENUATION:F_POINT_ATTENUATION + 3]
    if a == 1.0 and b == 0.0 and c == 0.0:
        return None
    d = var[points, V_FOG]
    with np.errstate(divide="ignore", invalid="ignore"):
        sizes = fstate[F_POINT_SIZE] / np.sqrt(a + b * d + c * d * d)
    sizes = np.nan_to_num(sizes, nan=fstate[F_POINT_SIZE_MAX], posinf=fstate[F_POINT_SIZE_MAX])
    return np.clip(sizes, fstate[F_POINT_SIZE_MIN], fstate[F_POINT_SIZE_MAX])


def rasterize_points(fb, win, var, points, istate, fstate, textures, gbuffer=NO_TARGET):
    """Draw aliased square points ``points (P,) int32`` into ``fb``; the other parameters are
    :func:`softgl.core.triangles.rasterize_triangles`'s.

    Each point's pixels are those llvmpipe's point set-up picks (:func:`llvmpipe_point_centres`,
    :func:`llvmpipe_point_width`). Attenuated points (:func:`point_sizes`) are drawn in order,
    each run of points of one drawn size as one kernel call."""
    keep = drawable(win, points)
    if keep is not None:
        points = points[keep]
    fstate = sizes_as_drawn(fstate)
    if not len(points):
        return
    sizes = point_sizes(var, points, fstate)
    if istate[I_POINT_SPRITE] & 1:
        return _rasterize_sprites(fb, win, var, points, istate, fstate, textures, sizes)
    win = llvmpipe_point_centres(win, points, fb.color.shape[0])
    buffers, textures = Buffers(fb.color, fb.depth, fb.stencil), Textures(*textures)
    with stage("raster"):
        size = fstate[F_POINT_SIZE]
        # whole pixels as llvmpipe rounds them (1..255); attenuated points in runs of one size
        drawn = llvmpipe_point_width(np.full(len(points), size) if sizes is None else sizes)
        cuts = np.flatnonzero(np.diff(drawn)) + 1
        try:
            for lo, hi in zip(np.r_[0, cuts], np.r_[cuts, len(points)]):
                fstate[F_POINT_SIZE] = drawn[lo]      # in place: an occlusion query's counts follow F_COUNT
                _raster_points(win, var, np.ascontiguousarray(points[lo:hi]), istate, fstate, buffers, textures,
                               gbuffer)
        finally:
            fstate[F_POINT_SIZE] = size


# a sprite's corners in window space, counter-clockwise from the lower left, in units of its size
_SPRITE_CORNERS = np.array([[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]])


def _rasterize_sprites(fb, win, var, points, istate, fstate, textures, sizes):
    """GL_POINT_SPRITE (GL 2.0 section 3.4.1): each point is a window-aligned square of its
    (unrounded) size, drawn as two triangles with the point's attributes; texture units with
    GL_COORD_REPLACE get (s, t) running from 0 to 1 across it, t from the top down with
    GL_POINT_SPRITE_COORD_ORIGIN GL_UPPER_LEFT (GL's default) and from the bottom up with
    GL_LOWER_LEFT. The texture LOD follows from the coordinates, as for any triangle."""
    n = len(points)
    size = np.full(n, fstate[F_POINT_SIZE]) if sizes is None else sizes
    size = np.repeat(np.clip(np.nan_to_num(size, nan=1.0), 1.0, 255.0), 4)
    corners = np.tile(_SPRITE_CORNERS, (n, 1))
    quad_win = np.repeat(win[points], 4, axis=0)
    quad_win[:, :2] += corners * size[:, None]
    quad_var = np.repeat(var[points], 4, axis=0)
    sprite = int(istate[I_POINT_SPRITE])
    s = corners[:, 0] + 0.5
    t = 0.5 - corners[:, 1] if sprite & 32 else corners[:, 1] + 0.5
    for u in range(int(istate[I_TEX_UNITS])):
        if sprite & (2 << u):
            col = int(istate[I_VAR_TEX]) + 4 * u
            quad_var[:, col], quad_var[:, col + 1], quad_var[:, col + 2], quad_var[:, col + 3] = s, t, 0.0, 1.0
    first = 4 * np.arange(n, dtype=np.int32)[:, None]
    tris = (first + np.array([[0, 1, 2], [0, 2, 3]], np.int32).reshape(1, 6)).reshape(-1, 3).astype(np.int32)
    prov = np.repeat(first[:, 0], 2).astype(np.int32)
    # front-facing, never culled, offset as points are, lit by the front colour
    ist = istate.copy()
    ist[I_CULL], ist[I_FRONT_CCW], ist[I_TWO_SIDED] = 0, 1, 0
    ist[I_OFFSET_FILL] = istate[I_OFFSET_POINT]
    ist[I_GBUFFER] = 0          # sprites are not recorded
    rasterize_triangles(fb, quad_win, np.ascontiguousarray(quad_var), tris, prov, ist, fstate, textures)
