"""A draw through a linked GLSL program: the program's vertex shader in place of the vertex
stage, the same clipping and triangle set-up, its fragment shader in place of texturing,
the colour sum and fog, then GL's per-fragment operations.

A program is a pair of C-callable functions of :data:`VERTEX_SIGNATURE` and
:data:`FRAGMENT_SIGNATURE` (:mod:`softgl.glsl.program` generates them from GLSL); the
drivers here, compiled once for all programs, call them: the vertex stage over ranges of
vertices in parallel, the fragment stage per 2x2 quad of each triangle, band by band in
primitive order as :mod:`softgl.core.triangles` draws.
"""
import dataclasses

import numpy as np
from numba import get_num_threads, njit, prange, types

from . import assembly
from .coverage import (cover, cover_band, drawable, edge_functions, llvmpipe_order, llvmpipe_z, llvmpipe_z_plane,
                       setup_triangle, HALF, SUBPIXEL_BITS)
from .fragment import process_fragment, to_unorm8
from .pipeline import NO_TEXTURES, _assemble_and_clip, draw as draw_fixed
from .point_pixels import llvmpipe_point_centres, llvmpipe_point_width
from .profile import stage
from .state import FOG_OFF, GB_OFF, I_DEPTH_TEST, I_CLIP_X0, I_CLIP_X1, I_CLIP_Y0, I_CLIP_Y1, I_FRONT_CCW
from .triangles import BAND_HEIGHT, CHUNKS_PER_THREAD, SHADE_ONCE, bin_into_bands, fragment_mode
from .varyings import V_BACK, V_BACK_SPEC, V_FOG, V_FRONT, V_FRONT_SPEC, V_LONG
from .vertex import Lighting

# The shader seam: a program's two stages are C-callable functions of these signatures
# (Numba cfuncs), so that the drivers below compile once for every program.
#
# vertex(lo, hi, n, attr, attr_width, uniforms, n_uniforms, texels, n_texels, levels, n_levels,
#        unit_i, unit_f, clip, var, var_width): vertices lo..hi-1 of attr (n, attr_width) into
#        clip (n, 4) and var (n, var_width)
# fragment(inputs, width, frag_coord, front_facing, uniforms, n_uniforms, texels, n_texels, levels,
#          n_levels, unit_i, unit_f, out): one 2x2 quad, inputs (4, width) and frag_coord (4, 4)
#          per lane, out (4, OUT_WIDTH) = RGBA (gl_FragColor or gl_FragData[0]), window depth,
#          1 if kept (0 if discarded), then RGBA of gl_FragData[1] .. gl_FragData[7]
F64, I64 = types.CPointer(types.float64), types.CPointer(types.int64)
VERTEX_SIGNATURE = types.void(types.int64, types.int64, types.int64, F64, types.int64, F64, types.int64,
                              types.CPointer(types.uint8), types.int64, I64, types.int64, I64, F64, F64, F64,
                              types.int64)
FRAGMENT_SIGNATURE = types.void(F64, types.int64, F64, types.int64, F64, types.int64, types.CPointer(types.uint8),
                                types.int64, I64, types.int64, I64, F64, F64)
VERTEX_RANGE = 2048
MAX_DRAW_BUFFERS = 8
OUT_WIDTH = 6 + 4 * (MAX_DRAW_BUFFERS - 1)


def output_column(k):
    """The first column of ``out`` that holds gl_FragData[k]."""
    return 0 if k == 0 else 6 + 4 * (k - 1)


@njit(cache=True)
def _vertex_range(vertex, lo, hi, attr, uniforms, tx, tl, tui, tuf, clip, var):
    vertex(lo, hi, attr.shape[0], attr.ctypes, attr.shape[1], uniforms.ctypes, uniforms.shape[0], tx.ctypes,
           tx.shape[0], tl.ctypes, tl.shape[0], tui.ctypes, tuf.ctypes, clip.ctypes, var.ctypes, var.shape[1])


@njit(cache=True, parallel=True)
def _vertex_kernel(vertex, attr, uniforms, tx, tl, tui, tuf, clip, var):
    n = attr.shape[0]
    for k in prange((n + VERTEX_RANGE - 1) // VERTEX_RANGE):
        lo = np.int64(k) * VERTEX_RANGE
        _vertex_range(vertex, lo, min(n, lo + VERTEX_RANGE), attr, uniforms, tx, tl, tui, tuf, clip, var)


@njit(cache=True, forceinline=True)
def _clamp01(v):
    return min(max(v, 0.0), 1.0)


@njit(cache=True, forceinline=True)
def _lane_pixel(qx, qy, lane, flip):
    """Pixel of lane 0 (top left), 1 (top right), 2 (bottom left) or 3 (bottom right) of the
    quad at (qx, qy) (GL's y up; in a framebuffer object, drawn upside down, the lower row is the top)."""
    return qx + (lane & 1), (qy + (lane >> 1)) if flip else (qy + 1 - (lane >> 1))


@njit(cache=True, forceinline=True)
def _triangle(t, win, fix, tris, height, ist, fst):
    """Triangle t's set-up: its vertices on the grid, 1/area, the 1/w at each vertex, the
    float32 depth plane and whether it faces front (1) or back (0)."""
    a, b, c, xa, ya, xb, yb, xc, yc, area, ccw = setup_triangle(t, fix, tris)
    t0, t1, t2 = llvmpipe_order(t, tris, ccw)
    za0, dzdx, dzdy, z_offset = llvmpipe_z_plane(win, t0, t1, t2, height, ist, fst)
    front = np.int64(1) if ccw == (ist[I_FRONT_CCW] != 0) else np.int64(0)
    return (a, b, c, xa, ya, xb, yb, xc, yc, 1.0 / area, win[a, 3], win[b, 3], win[c, 3], za0, dzdx, dzdy, z_offset,
            front)


@njit(cache=True, forceinline=True)
def _shade_quad(fragment, tri, qx, qy, flip, var, height, uniforms, tx, tl, tui, tuf, inputs, frag_coord, out,
                two_side):
    """Run the fragment shader on the quad at (qx, qy) for triangle ``tri`` (:func:`_triangle`):
    each lane's varyings at perspective-correct weights, inside the triangle or not (helpers)."""
    a, b, c, xa, ya, xb, yb, xc, yc, inv_area, wa, wb, wc, za0, dzdx, dzdy, z_offset, front = tri
    for lane in range(4):
        px, py = _lane_pixel(qx, qy, lane, flip)
        ea, eb, ec = edge_functions((np.int64(px) << SUBPIXEL_BITS) + HALF, (np.int64(py) << SUBPIXEL_BITS) + HALF,
                                    xa, ya, xb, yb, xc, yc)
        pa, pb, pc = ea * inv_area * wa, eb * inv_area * wb, ec * inv_area * wc
        total = pa + pb + pc
        s = 1.0 / total if total != 0.0 else 0.0
        pa, pb, pc = pa * s, pb * s, pc * s
        for k in range(var.shape[1]):
            inputs[lane, k] = pa * var[a, k] + pb * var[b, k] + pc * var[c, k]
        if front == 0:
            for r in range(two_side.shape[0]):          # the back colours, for back faces
                for k in range(two_side[r, 2]):
                    inputs[lane, two_side[r, 0] + k] = inputs[lane, two_side[r, 1] + k]
        frag_coord[lane, 0] = px + 0.5
        frag_coord[lane, 1] = (height - py - 0.5) if flip else (py + 0.5)
        frag_coord[lane, 2] = np.float64(llvmpipe_z(za0, dzdx, dzdy, z_offset, px, height - 1 - py))
        frag_coord[lane, 3] = total
    fragment(inputs.ctypes, inputs.shape[1], frag_coord.ctypes, front, uniforms.ctypes, uniforms.shape[0],
             tx.ctypes, tx.shape[0], tl.ctypes, tl.shape[0], tui.ctypes, tuf.ctypes, out.ctypes)


@njit(cache=True)
def _shade_band(fragment, ylo, yhi, first, end, items, ids, win, fix, var, tris, ist, fst, cover_ist, color, depth,
                stencil, uniforms, tx, tl, tui, tuf, inputs, frag_coord, out, covered, flip, two_side, oc):
    """Draw triangles ``items[first:end]`` in rows [ylo, yhi): each marks the pixels it covers,
    then every quad with a covered pixel runs the fragment shader on its four pixels (the
    uncovered ones as helpers, for derivatives) and the covered, kept ones go through GL's
    per-fragment operations, with the colour of ``out``'s columns ``oc`` .. ``oc + 3``."""
    height = color.shape[0]
    cx0 = ist[I_CLIP_X0]
    for j in range(first, end):
        t = items[j]
        x0, x1, y0, y1 = cover(t, win, fix, tris, cover_ist, fst, ylo, yhi, depth, ids, False)
        if x0 > x1:
            continue
        tri = _triangle(t, win, fix, tris, height, ist, fst)
        for qy in range(y0 & ~1, y1 + 1, 2):
            for qx in range(x0 & ~1, x1 + 1, 2):
                any_covered = False
                for lane in range(4):
                    px, py = _lane_pixel(qx, qy, lane, flip)
                    inside = ylo <= py < yhi and x0 <= px <= x1 and ids[py - ylo, px - cx0] == t
                    covered[lane] = inside
                    any_covered = any_covered or inside
                if not any_covered:
                    continue
                _shade_quad(fragment, tri, qx, qy, flip, var, height, uniforms, tx, tl, tui, tuf, inputs, frag_coord,
                            out, two_side)
                for lane in range(4):
                    if not covered[lane]:
                        continue
                    px, py = _lane_pixel(qx, qy, lane, flip)
                    ids[py - ylo, px - cx0] = -1
                    if out[lane, 5] == 0.0:
                        continue
                    process_fragment(px, py, _clamp01(out[lane, 4]), _clamp01(out[lane, oc]),
                                     _clamp01(out[lane, oc + 1]), _clamp01(out[lane, oc + 2]),
                                     _clamp01(out[lane, oc + 3]), 0.0, 0.0, 0.0, 0.0, ist, fst, color, depth, stencil,
                                     tri[17] == 0)


@njit(cache=True)
def _shade_band_once(fragment, ylo, yhi, first, end, items, ids, win, fix, var, tris, ist, fst, cover_ist, color,
                     depth, uniforms, tx, tl, tui, tuf, inputs, frag_coord, out, owner, flip, two_side, oc):
    """:func:`_shade_band` where a pixel's colour is its last depth-test winner's alone (no
    blending, stencil, alpha test, discard or gl_FragDepth): the band's triangles first mark
    the pixels they win, with the depth test, then each quad runs the fragment shader once
    for each triangle that kept one of its pixels, its lanes all that triangle's (so
    derivatives stay within a triangle, as GL's), and only the winners are shaded."""
    height = color.shape[0]
    cx0 = ist[I_CLIP_X0]
    bx0, bx1, by0, by1 = cover_band(first, end, items, win, fix, tris, cover_ist, fst, ylo, yhi, depth, ids)
    if bx0 > bx1:
        return
    last = np.int64(-1)
    # set up on each owner's first quad; until then a placeholder of the same types
    i0, z0 = np.int64(0), np.float32(0.0)
    tri = (tris[0, 0], tris[0, 1], tris[0, 2], i0, i0, i0, i0, i0, i0, 0.0, 0.0, 0.0, 0.0, z0, z0, z0, z0, i0)
    for qy in range(by0 & ~1, by1 + 1, 2):
        for qx in range(bx0 & ~1, bx1 + 1, 2):
            for lane in range(4):
                px, py = _lane_pixel(qx, qy, lane, flip)
                owner[lane] = ids[py - ylo, px - cx0] if ylo <= py < yhi and bx0 <= px <= bx1 else -1
            for first_lane in range(4):
                t = owner[first_lane]
                if t < 0:
                    continue
                if t != last:
                    tri = _triangle(t, win, fix, tris, height, ist, fst)
                    last = t
                _shade_quad(fragment, tri, qx, qy, flip, var, height, uniforms, tx, tl, tui, tuf, inputs, frag_coord,
                            out, two_side)
                for lane in range(first_lane, 4):
                    if owner[lane] != t:
                        continue
                    owner[lane] = -1
                    px, py = _lane_pixel(qx, qy, lane, flip)
                    ids[py - ylo, px - cx0] = -1
                    for k in range(4):
                        color[py, px, k] = to_unorm8(_clamp01(out[lane, oc + k]))


@njit(cache=True, parallel=True)
def _raster_kernel(fragment, win, fix, var, tris, start, items, ist, fst, cover_ist, color, depth, stencil, nchunks,
                   band_h, uniforms, tx, tl, tui, tuf, flip, two_side, once, oc):
    """Each chunk owns an interleaved set of bands, as :func:`softgl.core.triangles._raster_triangles`."""
    nbands = start.shape[0] - 1
    for chunk in prange(nchunks):
        ids = np.full((band_h, ist[I_CLIP_X1] - ist[I_CLIP_X0]), -1, np.int32)
        inputs = np.zeros((4, max(var.shape[1], 1)), np.float64)
        frag_coord = np.zeros((4, 4), np.float64)
        out = np.zeros((4, OUT_WIDTH), np.float64)
        covered = np.zeros(4, np.bool_)
        owner = np.zeros(4, np.int64)
        for band in range(chunk, nbands, nchunks):
            if start[band] < start[band + 1]:
                ylo = ist[I_CLIP_Y0] + band * band_h
                yhi = min(ylo + band_h, ist[I_CLIP_Y1])
                if once:
                    _shade_band_once(fragment, ylo, yhi, start[band], start[band + 1], items, ids, win, fix, var,
                                     tris, ist, fst, cover_ist, color, depth, uniforms, tx, tl, tui, tuf, inputs,
                                     frag_coord, out, owner, flip, two_side, oc)
                else:
                    _shade_band(fragment, ylo, yhi, start[band], start[band + 1], items, ids, win, fix, var, tris,
                                ist, fst, cover_ist, color, depth, stencil, uniforms, tx, tl, tui, tuf, inputs,
                                frag_coord, out, covered, flip, two_side, oc)

NO_ROW = np.array([[0.0, 0.0, 0.0, 1.0]])


def _attribute(call, name, generic, locations):
    """The rows of one vertex input: ``(N, k)`` or one row for every vertex."""
    if name == "gl_Vertex":
        return call.positions
    if name == "gl_Normal":
        return call.normals
    if name == "gl_Color":
        return call.colors
    if name == "gl_SecondaryColor":
        return call.secondary_colors if call.secondary_colors is not None else NO_ROW
    if name == "gl_FogCoord":
        return call.fog_coords if call.fog_coords is not None else np.zeros((1, 1))
    if name.startswith("gl_MultiTexCoord"):
        u = int(name[len("gl_MultiTexCoord"):])
        t = call.texcoords[u] if u < len(call.texcoords) else None
        return NO_ROW if t is None else t
    loc = locations.get(name)
    rows = (call.generic or {}).get(loc) if loc is not None else None
    if rows is None:
        rows = generic.get(loc, NO_ROW) if loc is not None else NO_ROW
    return rows


def pack_attributes(call, linked, generic):
    """``ATTR (N, W) float64``: every vertex input of the program at its column. A value with
    fewer components than its type gets GL's (0, 0, 0, 1) for the rest."""
    n = len(call.positions)
    attr = np.zeros((n, max(linked.attribute_width, 1)), np.float64)
    for name, (t, col) in linked.attributes.items():
        rows = np.asarray(_attribute(call, name, generic, linked.locations), np.float64)
        size = t.size
        have = min(rows.shape[1], size)
        attr[:, col:col + have] = rows[:, :have]
        if have < size:
            fill = np.array([0.0, 0.0, 0.0, 1.0])[have:size]
            attr[:, col + have:col + size] = fill
    return attr


@dataclasses.dataclass
class FixedFunction:
    """GL's fixed-function stages, for a program without a vertex or a fragment shader (GL 2.0
    section 2.15): ``vertex(call)`` lights and transforms a draw's vertices as
    :func:`softgl.core.pipeline._vertex_stage` does and returns ``(p_eye, p_clip, var,
    tex_column, coordinate units)``; ``units`` are the texture units the fixed-function
    fragment stage applies."""
    vertex: object = None
    units: list = dataclasses.field(default_factory=list)


# a program's vertex outputs in the fixed-function stage's varying columns, and back
_FIXED_COLUMNS = (("gl_FrontColor", V_FRONT), ("gl_BackColor", V_BACK), ("gl_FrontSecondaryColor", V_FRONT_SPEC),
                  ("gl_BackSecondaryColor", V_BACK_SPEC))


def fixed_varyings(linked, fixed_var, tex_column, coords):
    """The fixed-function vertex stage's varyings (:mod:`softgl.core.varyings`' layout, the
    texture coordinates of ``coords`` units from ``tex_column``) in ``linked``'s columns."""
    var = np.zeros((len(fixed_var), linked.var_width), np.float64)
    long_layout = tex_column >= V_LONG
    for name, src in _FIXED_COLUMNS:
        col = linked.columns.get(name)
        if col is None:
            continue
        if not long_layout:         # one colour, no secondary: both faces' colour is the front's
            src = V_FRONT if src in (V_FRONT, V_BACK) else None
        if src is not None:
            var[:, col:col + 4] = fixed_var[:, src:src + 4]
    if "gl_FogFragCoord" in linked.columns:
        var[:, linked.columns["gl_FogFragCoord"]] = fixed_var[:, V_FOG]
    tc = linked.columns.get("gl_TexCoord")
    if tc is not None:
        for u in range(min(coords, 8)):
            var[:, tc + 4 * u:tc + 4 * u + 4] = fixed_var[:, tex_column + 4 * u:tex_column + 4 * u + 4]
    return var


def _run_vertex_shader(call, linked, uniforms, textures, generic_current, upside_down):
    """The program's vertex shader over ``call``'s vertices: ``(clip, var)``, clip y negated
    for a framebuffer object drawn upside down."""
    n = len(call.positions)
    attr = pack_attributes(call, linked, generic_current)
    clip = np.zeros((n, 4), np.float64)
    var = np.zeros((n, linked.var_width), np.float64)
    tx, tl, tui, tuf = (np.ascontiguousarray(a) for a in textures)
    _vertex_kernel(linked.vertex, attr, uniforms, tx, tl, tui, tuf, clip, var)
    if upside_down:
        clip[:, 1] = -clip[:, 1]
    return clip, var


def _clip_space(call, geometry, linked, clip, var):
    """``(call, geometry, p_eye)`` that clip a draw whose vertices are in clip space already:
    the user's clip planes (eye space) against gl_ClipVertex where the shader writes it."""
    planes, p_eye = np.zeros((0, 4)), clip
    if linked.clip_vertex_column is not None and len(geometry.user_planes):
        planes = geometry.user_planes
        p_eye = np.ascontiguousarray(var[:, linked.clip_vertex_column:linked.clip_vertex_column + 4])
    identity = dataclasses.replace(geometry, eye_from_object=np.eye(4), clip_from_eye=np.eye(4), user_planes=planes)
    return dataclasses.replace(call, positions=clip), identity, p_eye


def _draw_fixed_fragment(fb, call, geometry, raster, linked, uniforms, textures, generic_current, upside_down,
                         units, two_side):
    """A program without a fragment shader: its vertex shader's outputs through GL's
    texturing, colour sum and fog (the pipeline's fixed-function fragment stage)."""
    clip, var = _run_vertex_shader(call, linked, uniforms, textures, generic_current, upside_down)
    as_clip, identity, p_eye = _clip_space(call, geometry, linked, clip, var)

    def vertex_stage(n_units):
        out = np.zeros((len(clip), V_LONG + 4 * n_units), np.float64)
        front = linked.columns.get("gl_FrontColor")
        for name, dst in _FIXED_COLUMNS:
            col = linked.columns.get(name)
            if col is None and name == "gl_BackColor":
                col = front
            if col is not None:
                out[:, dst:dst + 4] = var[:, col:col + 4]
        if "gl_FogFragCoord" in linked.columns:
            out[:, V_FOG] = var[:, linked.columns["gl_FogFragCoord"]]
        tc = linked.columns.get("gl_TexCoord")
        if tc is not None:
            for u in range(min(n_units, 8)):
                out[:, V_LONG + 4 * u:V_LONG + 4 * u + 4] = var[:, tc + 4 * u:tc + 4 * u + 4]
        return p_eye, clip, out, V_LONG

    raster = dataclasses.replace(raster, two_sided=two_side, separate_specular=raster.color_sum, phong=False,
                                 gbuffer=GB_OFF)
    draw_fixed(fb, as_clip, identity, Lighting(), raster, units, vertex_stage=vertex_stage)


def draw_program(fb, call, geometry, raster, linked, uniforms, textures, generic_current, upside_down=False,
                 point_size_from_shader=False, two_side=False, output=0, fixed=None):
    """Draw ``call`` with the linked program ``linked`` into ``fb``.

    Parameters
    ----------
    fb : Framebuffer
    call : DrawCall
        Its ``generic`` holds the generic attributes given per vertex, by location.
    geometry : Geometry
        Viewport and depth range; culling; the transforms are the program's business.
    raster : RasterState
    linked : :class:`softgl.glsl.program.Linked`
    uniforms : (W,) float64, the program's uniform array with GL's state filled in.
    textures : the first four of :func:`softgl.core.texture.pack_units`' results.
    generic_current : dict, location -> 4-tuple
        The current values of the generic attributes the call does not give per vertex.
    upside_down : bool
        ``fb`` is a framebuffer object's planes, drawn upside down (``geometry`` and
        ``raster`` mirrored to match: :func:`softgl.gl.framebuffer_objects.as_drawn`): the
        shader's clip y is negated, and gl_FragCoord and dFdy see the object's own rows.
    point_size_from_shader : bool
        GL_VERTEX_PROGRAM_POINT_SIZE: points take the vertex shader's gl_PointSize, not
        ``raster.point_size``.
    two_side : bool
        GL_VERTEX_PROGRAM_TWO_SIDE: back-facing triangles read gl_BackColor (and the back
        secondary colour) as gl_Color.
    output : int
        The draw buffer ``fb.color`` is: its colour is the shader's gl_FragData[output] (or
        its gl_FragColor, whatever the buffer).
    fixed : :class:`FixedFunction` or None
        GL's fixed-function stages, which run in place of a stage the program has no shader of.
    """
    n = len(call.positions)
    if n == 0:
        return
    tx, tl, tui, tuf = (np.ascontiguousarray(a) for a in textures)
    if linked.fixed_fragment and fixed is not None:
        with stage("vertex"):
            return _draw_fixed_fragment(fb, call, geometry, raster, linked, uniforms, textures, generic_current,
                                        upside_down, fixed.units, two_side)
    with stage("vertex"):
        if linked.fixed_vertex and fixed is not None:
            # GL's vertex processing, in the geometry's transforms (already mirrored for an object)
            p_eye, clip, fixed_var, tex_column, coords = fixed.vertex(call)
            clip = np.ascontiguousarray(clip, np.float64)
            var = fixed_varyings(linked, fixed_var, tex_column, coords)
        else:
            clip, var = _run_vertex_shader(call, linked, uniforms, textures, generic_current, upside_down)
    # clipping and the viewport as for any draw, from the clip coordinates
    if linked.fixed_vertex and fixed is not None:
        as_clip, identity = dataclasses.replace(call, positions=clip), dataclasses.replace(
            geometry, eye_from_object=np.eye(4), clip_from_eye=np.eye(4))
    else:
        as_clip, identity, p_eye = _clip_space(call, geometry, linked, clip, var)
    with stage("clipping"):
        clipped = _assemble_and_clip(as_clip, identity, p_eye, clip, var, fb.height)
    if clipped is None:
        return
    kind, win, var, prims, prov, extra, _, _ = clipped
    front_ccw, cull = geometry.front_ccw, geometry.cull
    if kind == assembly.KIND_POINTS:
        sizes = None
        if point_size_from_shader and linked.point_size_column is not None:
            sizes = var[prims, linked.point_size_column]
        sizes = np.full(len(prims), raster.point_size) if sizes is None else sizes
        if not raster.point_sprite[0]:
            # without GL_POINT_SPRITE llvmpipe draws legacy points: its snapped centre, whole pixels
            win = llvmpipe_point_centres(win, prims, fb.height)
            sizes = llvmpipe_point_width(np.clip(sizes, 1.0, 255.0))
            win = win.copy()
            odd = sizes % 2 == 1
            win[prims, 0] = np.where(odd, np.floor(win[prims, 0]) + 0.5, np.floor(win[prims, 0] + 0.5))
            win[prims, 1] = np.where(odd, np.floor(win[prims, 1]) + 0.5, np.floor(win[prims, 1] + 0.5))
        win, var, prims = points_as_triangles(win, var, prims, sizes, linked.point_coord_column,
                                              raster.point_sprite[2] != upside_down)
        front_ccw, cull = True, 0
    elif kind == assembly.KIND_LINES:
        win, var, prims = lines_as_triangles(win, var, prims, raster.line_width)
        front_ccw, cull = True, 0
    raster = dataclasses.replace(raster, fog=FOG_OFF, separate_specular=False, color_sum=False, phong=False,
                                 flat=False, gbuffer=GB_OFF, tex_units=0)
    raster.cull, raster.front_ccw = cull, front_ccw
    ist, fst = raster.pack()
    cover_ist = ist.copy()
    if linked.writes_depth:
        cover_ist[I_DEPTH_TEST] = 0          # no early depth test when the shader moves the depth
    swaps = linked.two_side if two_side and kind == assembly.KIND_TRIANGLES else NO_SWAPS
    once = fragment_mode(ist, fst) == SHADE_ONCE and not linked.discards and not linked.writes_depth
    _rasterize(fb, win, var, prims, ist, fst, cover_ist, uniforms, (tx, tl, tui, tuf), linked.fragment, upside_down,
               swaps, once, linked.output_column(output))


NO_SWAPS = np.zeros((0, 3), np.int64)


CORNERS = np.array([[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]])
QUAD_TRIANGLES = np.array([[0, 1, 2], [0, 2, 3]], np.int32)


def _quads(corners_win, corners_var):
    """Quads of window vertices ``corners_win (Q, 4, 4)`` and varyings ``corners_var (Q, 4, K)``
    as two triangles each: ``(win (4Q, 4), var (4Q, K), tris (2Q, 3))``."""
    q = len(corners_win)
    first = 4 * np.arange(q, dtype=np.int32)[:, None, None]
    tris = (first + QUAD_TRIANGLES[None]).reshape(-1, 3).astype(np.int32)
    return (np.ascontiguousarray(corners_win.reshape(-1, 4)),
            np.ascontiguousarray(corners_var.reshape(q * 4, -1)), tris)


def points_as_triangles(win, var, points, size, coord_column, upper_left):
    """Points as window-aligned squares of ``size`` (one value, or one per point), two
    triangles each, as llvmpipe rasterizes a program's points; gl_PointCoord (at varying
    column ``coord_column``, or None) runs 0..1 across, t from the top with ``upper_left``."""
    n = len(points)
    size = np.clip(np.nan_to_num(np.broadcast_to(np.asarray(size, np.float64), (n,)), nan=1.0), 1.0, 255.0)
    corners = np.repeat(win[points][:, None, :], 4, axis=1).copy()
    corners[:, :, :2] += CORNERS[None] * size[:, None, None]
    qwin, qvar, tris = _quads(corners, np.repeat(var[points][:, None, :], 4, axis=1))
    if coord_column is not None:
        c = np.tile(CORNERS, (n, 1))
        qvar[:, coord_column] = c[:, 0] + 0.5
        qvar[:, coord_column + 1] = (0.5 - c[:, 1]) if upper_left else (c[:, 1] + 0.5)
    return qwin, qvar, tris


def lines_as_triangles(win, var, segments, width):
    """Segments as quads of ``width`` pixels, spread vertically for x-major lines and
    sideways for y-major ones (GL 2.1 section 3.4.2's aliased wide lines), two triangles
    each; the varyings run along the segment."""
    a, b = win[segments[:, 0]], win[segments[:, 1]]
    d = b[:, :2] - a[:, :2]
    x_major = np.abs(d[:, 0]) >= np.abs(d[:, 1])
    spread = np.where(x_major[:, None], np.array([[0.0, 1.0]]), np.array([[1.0, 0.0]])) * (0.5 * max(width, 1.0))
    corners = np.stack([a, b, b, a], axis=1).copy()
    corners[:, 0, :2] -= spread
    corners[:, 1, :2] -= spread
    corners[:, 2, :2] += spread
    corners[:, 3, :2] += spread
    ends = np.stack([segments[:, 0], segments[:, 1], segments[:, 1], segments[:, 0]], axis=1)
    return _quads(corners, var[ends])


def _rasterize(fb, win, var, tris, ist, fst, cover_ist, uniforms, textures, fragment, upside_down, swaps, once,
               column):
    keep = drawable(win, tris)
    if keep is not None:
        tris = tris[keep]
    if len(tris) == 0:
        return
    if ist[I_CLIP_Y1] <= ist[I_CLIP_Y0] or ist[I_CLIP_X1] <= ist[I_CLIP_X0]:
        return
    fix, start, items = bin_into_bands(win, tris, ist)
    nchunks = CHUNKS_PER_THREAD * get_num_threads()
    tx, tl, tui, tuf = textures
    with stage("raster"):
        # contiguous, whatever clipping left: one version of the kernel for every draw
        win, var, tris = (np.ascontiguousarray(a) for a in (win, var, tris))
        _raster_kernel(fragment, win, fix, var, tris, start, items, ist, fst, cover_ist, fb.color,
                       fb.depth, fb.stencil, nchunks, BAND_HEIGHT, uniforms, tx, tl, tui, tuf, bool(upside_down),
                       swaps, bool(once), np.int64(column))


EMPTY_TEXTURES = NO_TEXTURES[:4]


def compile_kernels(linked):
    """Compile (or load from the cache) a linked program's kernels, by drawing one triangle
    into a 4x4 framebuffer with the argument types every draw passes: glLinkProgram then
    reports a failure, and the first draw does not wait."""
    from .framebuffer import Framebuffer
    from .pipeline import DrawCall, Geometry
    from .state import RasterState
    fb = Framebuffer(4, 4)
    call = DrawCall(mode=assembly.TRIANGLES, positions=np.array([[-1.0, -1, 0, 1], [1, -1, 0, 1], [0, 1, 0, 1]]),
                    normals=np.array([[0.0, 0.0, 1.0]]), colors=np.array([[1.0, 1.0, 1.0, 1.0]]),
                    material_index=np.zeros(3, np.int32))
    draw_program(fb, call, Geometry(viewport=(0, 0, 4, 4)), RasterState(clip_rect=(0, 0, 4, 4)), linked,
                 np.zeros(max(linked.uniform_width, 1)), EMPTY_TEXTURES, {})
