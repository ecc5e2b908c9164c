"""One draw through the whole pipeline: vertex stage -> assembly -> clipping -> viewport ->
culling and polygon mode -> rasterization and fragment stage.

Both front ends call :func:`draw` with flat arrays; see :class:`DrawCall`.
"""
from dataclasses import dataclass, field

import numpy as np
from numba import njit, prange

from . import assembly, clipping, scratch, texgen
from .stipple import edges_in_draw_order, float32_window, polygon_stipple, stipple_segments
from .profile import stage, count_triangles
from .gbuffer import NO_TARGET, Target, varying_columns
from .lines import rasterize_lines
from .points import rasterize_points
from .state import I_CULL, GB_OFF
from .texture import pack_units
from .triangles import rasterize_triangles
from .varyings import PHONG_COUNT
from .vertex import run_vertex_stage, normal_matrix

CULL_FRONT, CULL_BACK, CULL_FRONT_AND_BACK = 1, 2, 3
FILL, LINE, POINT = 0, 1, 2


@dataclass
class Geometry:
    """Transform, culling and polygon-mode state of one draw (GL's defaults)."""
    eye_from_object: np.ndarray = field(default_factory=lambda: np.eye(4))
    clip_from_eye: np.ndarray = field(default_factory=lambda: np.eye(4))
    viewport: tuple = (0, 0, 1, 1)            # x, y, width, height
    depth_range: tuple = (0.0, 1.0)
    user_planes: np.ndarray = field(default_factory=lambda: np.zeros((0, 4)))   # eye space, enabled only
    normalize: bool = False
    rescale_normal: bool = False
    cull: int = 0                             # 0 off, else CULL_*
    front_ccw: bool = True
    polygon_mode: tuple = (FILL, FILL)        # front, back
    line_stipple: tuple = None                # (repeat factor, 16-bit pattern) with GL_LINE_STIPPLE, else None
    polygon_stipple: np.ndarray = None        # (32, 32) bool, [y % 32, x % 32], with GL_POLYGON_STIPPLE, else None

    @property
    def quads_v1_v3(self):
        """Whether quads split along v1-v3, as Mesa's draw module splits them when its unfilled
        stage (a face drawn as lines or points) or polygon-stipple stage runs."""
        return tuple(self.polygon_mode) != (FILL, FILL) or self.polygon_stipple is not None


@dataclass
class DrawCall:
    """Vertices and their primitives.

    Attributes
    ----------
    mode : int
        GL primitive mode (0 = GL_POINTS ... 9 = GL_POLYGON).
    positions : (N, 4) float64, object space.
    normals : (N, 3) or (1, 3) float64, one row meaning the same for every vertex.
    colors : (N, 4) or (1, 4) float64, likewise.
    material_index : (N,) int32, rows of ``Lighting.materials``.
    elements : (n,) int32 or None
        Vertex indices in primitive order; None means 0..N-1.
    texcoords : list, per texture unit, of (N, 4) or (1, 4) float64 arrays or None
        (None: (0, 0, 0, 1)).
    assembled : (prims, prov, eflags) or None
        Primitives already assembled (:func:`softgl.core.assembly.assemble`'s result), for
        merged draws; ``mode`` then only gives their kind and ``elements`` is unused.
    assembled_v1_v3 : (prims, prov, eflags) or None
        The same primitives as ``assemble(..., quads_v1_v3=True)`` gives them, for merged
        draws whose quads or polygons that decomposition changes (see :func:`_primitives`).
    edge_flags : (N,) uint8 or None
        glEdgeFlag of each vertex (None: all 1). An edge of a GL_TRIANGLES, GL_QUADS or
        GL_POLYGON polygon is a boundary edge only when its first vertex's flag is 1.
    secondary_colors : (N, 4) or (1, 4) float64 or None
        glSecondaryColor per vertex, which the colour sum adds when unlit (None: black).
    fog_coords : (N, 1) or (1, 1) float64 or None
        glFogCoord per vertex, the fog distance under GL_FOG_COORDINATE (None: 0).
    attributes : (N, A) float64 or None
        The caller's own vertex attributes, interpolated as varyings after the texture
        coordinates (a G-buffer's ``SRC_ATTRIBUTE`` channels read them).
    generic : dict or None
        GL 2.0's generic vertex attributes given per vertex: location -> (N, 4) float64
        (a GLSL program's ``attribute`` inputs; the others take the current values).
    """
    mode: int
    positions: np.ndarray
    normals: np.ndarray
    colors: np.ndarray
    material_index: np.ndarray
    elements: np.ndarray = None
    texcoords: list = field(default_factory=list)
    assembled: tuple = None
    edge_flags: np.ndarray = None
    assembled_v1_v3: tuple = None
    secondary_colors: np.ndarray = None
    fog_coords: np.ndarray = None
    attributes: np.ndarray = None
    generic: dict = None


NO_TEXCOORD = np.array([[0.0, 0.0, 0.0, 1.0]])   # what a unit without coordinates gets
NO_SECONDARY = np.array([[0.0, 0.0, 0.0, 1.0]])
NO_FOG_COORD = np.zeros((1, 1))


def _texcoords(call, u):
    """Unit u's given texture coordinates: ``(N, 4)``, or one row for every vertex."""
    t = call.texcoords[u] if u < len(call.texcoords) else None
    return NO_TEXCOORD if t is None else t


EDGE_FLAG_MODES = (assembly.TRIANGLES, assembly.QUADS, assembly.POLYGON)


# the modes whose decomposition into triangles Mesa's draw pipeline changes
PIPELINE_SPLIT_MODES = (assembly.QUADS, assembly.QUAD_STRIP, assembly.POLYGON)


def _primitives(call, quads_v1_v3=False):
    """``(prims, prov, eflags)`` of a draw call (:func:`softgl.core.assembly.assemble`), its
    edge flags applied; ``quads_v1_v3`` as :attr:`Geometry.quads_v1_v3`."""
    if call.assembled is not None:
        return call.assembled_v1_v3 if quads_v1_v3 and call.assembled_v1_v3 is not None else call.assembled
    elements = np.arange(len(call.positions), dtype=np.int32) if call.elements is None else call.elements
    prims, prov, eflags = assembly.assemble(call.mode, elements, quads_v1_v3)
    if call.edge_flags is not None and call.mode in EDGE_FLAG_MODES and len(prims):
        # edge k of a triangle runs from its vertex k, whose flag says whether it is a boundary
        on = (np.asarray(call.edge_flags, np.uint8)[prims] != 0).astype(np.uint8)
        eflags = eflags & (on[:, 0] | (on[:, 1] << 1) | (on[:, 2] << 2) | assembly.RESTART)
    return prims, prov, eflags


def _alike(calls, sizes):
    """Whether every call assembles the same primitives from its own vertices: one mode, one
    vertex count, no element indices, edge flags or primitives assembled already."""
    first = calls[0]
    return all(c.mode == first.mode and n == sizes[0] and c.elements is None and c.edge_flags is None
               and c.assembled is None for c, n in zip(calls, sizes))


def _offset_copies(assembled, offsets):
    """``(prims, prov, eflags)`` of one call repeated for calls starting at vertex ``offsets``."""
    prims, prov, eflags = assembled
    shift = offsets.astype(np.int32)
    return ((prims[None] + shift.reshape((-1,) + (1,) * prims.ndim)).reshape((-1,) + prims.shape[1:]),
            (prov[None] + shift[:, None]).reshape(-1), np.tile(eflags, len(offsets)))


def merge_draws(calls, quads_v1_v3=False):
    """One :class:`DrawCall` that draws ``calls``, all of one primitive kind and the same
    position width, in order: their vertices end to end, their primitives pre-assembled
    (``quads_v1_v3`` as :attr:`Geometry.quads_v1_v3`)."""
    if len(calls) == 1:
        return calls[0]
    sizes = [len(c.positions) for c in calls]
    offsets = np.cumsum([0] + sizes[:-1])
    if _alike(calls, sizes):
        # the same primitives in every call (a sphere's strips): assembled once, then offset
        assembled = _offset_copies(_primitives(calls[0], quads_v1_v3), offsets)
        v1_v3 = None
        if not quads_v1_v3 and calls[0].mode in PIPELINE_SPLIT_MODES:
            v1_v3 = _offset_copies(_primitives(calls[0], True), offsets)
    else:
        prims, prov, eflags = [], [], []
        for c, off in zip(calls, offsets):
            p, v, e = _primitives(c, quads_v1_v3)
            prims.append(p + np.int32(off))
            prov.append(v + np.int32(off))
            eflags.append(e)
        assembled = np.concatenate(prims), np.concatenate(prov), np.concatenate(eflags)
        v1_v3 = None
        if not quads_v1_v3 and any(c.mode in PIPELINE_SPLIT_MODES for c in calls):
            parts = [_primitives(c, True) for c in calls]
            v1_v3 = tuple(np.concatenate([part[k] + (np.int32(off) if k < 2 else 0)
                                          for part, off in zip(parts, offsets)]) for k in range(3))

    def column(values):
        """Per-vertex rows, or the single row every vertex shares when all calls share it."""
        if all(len(v) == 1 for v in values):
            rows = np.concatenate(values)       # one comparison for all, not one per call
            return values[0] if (rows == rows[0]).all() else np.repeat(rows, sizes, axis=0)
        return np.concatenate([np.broadcast_to(v, (n, v.shape[1])) for v, n in zip(values, sizes)])

    def optional(values, default):
        """A column only some calls give: None when none does, else each call's rows or ``default``."""
        if all(v is None for v in values):
            return None
        return column([default if v is None else v for v in values])

    n_units = max(len(c.texcoords) for c in calls)
    texcoords = [column([_texcoords(c, u) for c in calls]) for u in range(n_units)]
    return DrawCall(mode=calls[0].mode, positions=np.concatenate([c.positions for c in calls]),
                    normals=column([c.normals for c in calls]), colors=column([c.colors for c in calls]),
                    material_index=np.concatenate([c.material_index for c in calls]), texcoords=texcoords,
                    assembled=assembled, assembled_v1_v3=v1_v3,
                    secondary_colors=optional([c.secondary_colors for c in calls], NO_SECONDARY),
                    fog_coords=optional([c.fog_coords for c in calls], NO_FOG_COORD))


@njit(cache=True, inline="always")
def _gl_window(p_clip, i, vx, vy, vw, vh, n, f):
    """GL's perspective division and viewport transform of vertex i, float64: (x, y, z, 1 / w)."""
    w = p_clip[i, 3]
    inv_w = 1.0 / w if w != 0.0 else 0.0
    return ((p_clip[i, 0] * inv_w + 1.0) * (0.5 * vw) + vx, (p_clip[i, 1] * inv_w + 1.0) * (0.5 * vh) + vy,
            p_clip[i, 2] * inv_w * (0.5 * (f - n)) + 0.5 * (n + f), inv_w)


@njit(cache=True, parallel=True)
def _window_kernel(p_clip, vx, vy, vw, vh, n, f, win):
    for i in prange(p_clip.shape[0]):
        win[i, 0], win[i, 1], win[i, 2], win[i, 3] = _gl_window(p_clip, i, vx, vy, vw, vh, n, f)


def window_coordinates(p_clip, viewport, depth_range):
    """Perspective division and the viewport transform: ``(N, 4)`` = x_w, y_w, z_w, 1 / w_clip."""
    win = scratch.array("win", (len(p_clip), 4))
    x, y, w, h = viewport
    _window_kernel(p_clip, float(x), float(y), float(w), float(h), float(depth_range[0]), float(depth_range[1]), win)
    return win


def _facing(win, tris, front_ccw):
    """1 for front-facing triangles (by the sign of their window-space area), else 0."""
    a, b, c = win[tris[:, 0]], win[tris[:, 1]], win[tris[:, 2]]
    area = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (c[:, 0] - a[:, 0]) * (b[:, 1] - a[:, 1])
    ccw = area > 0
    return (ccw if front_ccw else ~ccw).astype(np.uint8)


def _edges_of(tris, eflags):
    """Boundary edges of triangles as segments, and the triangle each came from, in the order
    Mesa's unfilled stage draws them: triangle by triangle, edges v2-v0, v0-v1, v1-v2."""
    segs, src = [], []
    for k in (2, 0, 1):
        sel = np.flatnonzero(eflags & (1 << k))
        segs.append(np.stack([tris[sel, k], tris[sel, (k + 1) % 3]], 1))
        src.append(sel)
    src = np.concatenate(src)
    order = np.argsort(src, kind="stable")
    return np.concatenate(segs)[order].astype(np.int32), src[order]


NO_TEXTURES = pack_units([])


def texture_matrix_product(matrix, tc):
    """``tc (N, 4)`` through the texture matrix as Mesa's vertex program computes it: float32,
    a multiply then fused multiply-adds over the columns (s first). Where a pixel centre falls
    on a texel edge, that rounding decides the texel."""
    m = np.asarray(matrix, np.float32)
    v = np.asarray(tc, np.float32)
    out = (v[:, 0:1] * m[:, 0]).astype(np.float64)
    for k in range(1, 4):
        out = (v[:, k:k + 1].astype(np.float64) * m[:, k].astype(np.float64) + out).astype(np.float32)
        out = out.astype(np.float64)
    return out


def texture_coordinates(call, units, p_eye, geometry):
    """Per unit, the (N, 4) coordinates the rasterizer interpolates: given or generated,
    then through the texture matrix."""
    n = len(p_eye)
    n_eye = None
    out = []
    for u, unit in enumerate(units):
        if unit.texture is None:
            out.append(None)
            continue
        given = _texcoords(call, u)
        if n_eye is None and any(m in texgen.NEEDS_NORMAL for m in unit.gen_modes):
            nm = normal_matrix(geometry.eye_from_object, geometry.rescale_normal and not geometry.normalize)
            n_eye = texgen.eye_normals(call.normals, nm, n, geometry.normalize)
        tc = texgen.generate(given, unit.gen_modes, unit.object_planes, unit.eye_planes,
                             call.positions, p_eye, n_eye)
        if unit.matrix is not None:
            tc = texture_matrix_product(unit.matrix, tc)
        out.append(tc)
    return out


@njit(cache=True, parallel=True, error_model="numpy")
def _mesa_transform(p, mvp, k, clip, xy, z):
    """:func:`mesa_transform`'s arithmetic; ``k`` = (x scale, x offset, y scale, y offset,
    z scale, z offset) of the viewport, float32."""
    f = np.float32
    has_w = p.shape[1] == 4
    for i in prange(p.shape[0]):
        c0, c1, c2 = p[i, 0], p[i, 1], p[i, 2]
        c3 = p[i, 3] if has_w else f(1.0)
        for r in range(4):
            acc = c0 * mvp[r, 0]
            acc = f(np.float64(c1) * np.float64(mvp[r, 1]) + np.float64(acc))
            acc = f(np.float64(c2) * np.float64(mvp[r, 2]) + np.float64(acc))
            acc = f(np.float64(c3) * np.float64(mvp[r, 3]) + np.float64(acc))
            clip[i, r] = acc
        inv_w = f(1.0) / clip[i, 3]
        xy[i, 0] = f(np.float64(clip[i, 0] * inv_w) * np.float64(k[0]) + np.float64(k[1]))
        xy[i, 1] = f(np.float64(clip[i, 1] * inv_w) * np.float64(k[2]) + np.float64(k[3]))
        z[i] = f(np.float64(clip[i, 2] * inv_w) * np.float64(k[4]) + np.float64(k[5]))


def mesa_transform(p_object, geometry, fb_height=0):
    """``(clip (N, 4), xy (N, 2), z (N,))`` float32: the draw's vertices as Mesa's vertex program
    and draw module compute them, from the float32 vertex that glVertex*f / *d leave in Mesa's
    vertex buffer.

    - clip: the modelview-projection product is float32 summed left to right (Mesa's
      matmul4); the vertex transform multiplies and then fuses multiply-adds over the matrix
      columns: points, lines and triangles all measure so against llvmpipe (line ends and
      point squares at whole, half and quarter pixels; the 24-bit depths of random
      triangles, which unfused x, y move by up to 5 steps).
    - xy: :func:`float32_window_fused`, y counted down from the top of the ``fb_height`` buffer.
    - z: z / w times the reciprocal of w, and the viewport's fused multiply-add with scale
      (f - n) / 2 and translate n + (f - n) / 2 (_mesa_get_viewport_xform, from the float32
      depth range). llvmpipe's depth plane starts from these values; a float64 z is up to
      half a float32 step away, which moves the 24-bit depth of pixels far from the plane's
      origin by several steps.
    """
    f = np.float32
    mv, proj = np.asarray(geometry.eye_from_object, f), np.asarray(geometry.clip_from_eye, f)
    mvp = proj[:, 0:1] * mv[0:1, :]
    for k in range(1, 4):
        mvp = mvp + proj[:, k:k + 1] * mv[k:k + 1, :]
    near, far = (float(f(v)) for v in geometry.depth_range)
    half_depth = (far - near) / 2.0
    k = np.concatenate([_mesa_viewport(geometry.viewport, fb_height), np.array([half_depth, near + half_depth], f)])
    with np.errstate(over="ignore"):                   # far-off vertices: inf in float32, as in Mesa's buffer
        p = np.ascontiguousarray(p_object, np.float32)  # the kernel's first step: Mesa's vertex buffer is float32
    n = len(p)
    clip, xy, z = np.empty((n, 4), f), np.empty((n, 2), f), np.empty(n, f)
    if n:
        _mesa_transform(p, np.ascontiguousarray(mvp), k, clip, xy, z)
    return clip, xy, z


def _mesa_viewport(viewport, fb_height):
    """Mesa's float32 viewport for y counted down from the top of the ``fb_height`` buffer:
    (x scale, x offset, y scale, y offset)."""
    f = np.float32
    vx, vy, vw, vh = (f(v) for v in viewport)
    half_w, half_h = vw * f(0.5), vh * f(0.5)
    return np.array([half_w, vx + half_w, -half_h, f(fb_height) - (vy + half_h)], f)


def float32_window_fused(p_object, geometry, fb_height):
    """Window x, y of the draw's vertices as Mesa's draw module computes them: ``(N, 2)
    float32``, y counted down from the top of the ``fb_height`` buffer (Mesa's window-system
    buffers are y-down). The clip coordinates are :func:`mesa_transform`'s; the viewport is
    a fused multiply-add (x_ndc * scale + translate). The fused viewport puts y = 215 of a
    217-pixel glOrtho at 2.0000036 from the top, not 2, which decides where llvmpipe's line
    ends and point squares fall."""
    return mesa_transform(p_object, geometry, fb_height)[1]


@njit(cache=True, inline="always")
def _clipper_window(p_clip, i, k):
    """Window x, y and 1/w of vertex i as Mesa's clipper computes them (draw_pipe_clip.c,
    interp()): in float32, ``oow = 1 / w``, ``x = x_clip * oow * scale + translate``, not
    fused; ``k`` from :func:`_mesa_viewport`."""
    f = np.float32
    oow = f(1.0) / f(p_clip[i, 3])
    return f(f(p_clip[i, 0]) * oow) * k[0] + k[1], f(f(p_clip[i, 1]) * oow) * k[2] + k[3], oow


@njit(cache=True, error_model="numpy")
def _clipped_window_kernel(p_clip, k, out):
    for i in range(p_clip.shape[0]):
        out[i, 0], out[i, 1], out[i, 2] = _clipper_window(p_clip, i, k)


def clipped_window(p_clip, viewport, fb_height):
    """Window x, y (y counted down from the top of the ``fb_height`` buffer) and 1/w of the
    vertices clipping made, as Mesa's clipper computes them (:func:`_clipper_window`):
    ``(M, 3) float32``."""
    out = np.empty((len(p_clip), 3), np.float32)
    _clipped_window_kernel(np.ascontiguousarray(p_clip, np.float64), _mesa_viewport(viewport, fb_height), out)
    return out




@njit(cache=True, parallel=True, error_model="numpy")
def _mesa_window_kernel(p_clip, xy32, z32, k, view, fb_height, win):
    """:func:`mesa_window`'s rows. ``k``: Mesa's float32 viewport (x scale, x offset, y scale,
    y offset) as :func:`mesa_transform` has it; ``view``: GL's (x, y, width, height, near, far)."""
    n0 = xy32.shape[0]
    vx, vy, vw, vh, near, far = view[0], view[1], view[2], view[3], view[4], view[5]
    for i in prange(p_clip.shape[0]):
        gx, gy, gz, inv_w = _gl_window(p_clip, i, vx, vy, vw, vh, near, far)
        win[i, 3] = inv_w
        if i < n0:
            x, y, z = np.float64(xy32[i, 0]), np.float64(xy32[i, 1]), np.float64(z32[i])
        else:
            # a vertex clipping made: the clipper's x, y and 1/w, GL's z rounded to float32
            cx, cy, oow = _clipper_window(p_clip, i, k)
            x, y, z = np.float64(cx), np.float64(cy), np.float64(np.float32(gz))
            if np.isfinite(oow):
                win[i, 3] = np.float64(oow)
        y_up = fb_height - y                  # Mesa counts from the top; exact in float64
        if np.isfinite(x) and np.isfinite(y_up) and np.isfinite(z):
            win[i, 0], win[i, 1], win[i, 2] = x, y_up, z
        else:                                 # far off or w = 0: GL's float64 arithmetic, inf or NaN
            win[i, 0], win[i, 1], win[i, 2] = gx, gy, gz


def mesa_window(p_clip, mesa, geometry, fb_height):
    """Window coordinates ``(N, 4)`` float64 (x, y, z, 1 / w_clip) of the draw's vertices, as
    llvmpipe has them, from their clip coordinates ``p_clip`` (the vertices clipping made
    after the draw's own) and ``mesa``, the draw's :func:`mesa_transform`.

    llvmpipe works from float32 vertex positions: a vertex that float64 puts exactly on a
    pixel centre or edge can sit a hair beside it in float32. A texture coordinate that is 0
    at the vertex is then a hair below 0 at that pixel, which GL_REPEAT wraps to the texture's
    other edge; a point or a line end moves to the next pixel. The draw's own vertices take
    Mesa's float32 transform (:func:`mesa_transform`);
    vertices that clipping made take x, y and 1/w as Mesa's clipper computes them
    (:func:`clipped_window`) and GL's z rounded to float32. 1 / w is GL's, float64.
    """
    k = _mesa_viewport(geometry.viewport, fb_height)
    view = np.array([*geometry.viewport, *geometry.depth_range], np.float64)
    win = scratch.array("win", (len(p_clip), 4))
    _mesa_window_kernel(p_clip, mesa[1], mesa[2], k, view, float(fb_height), win)
    return win


def draw(fb, call, geometry, lighting, raster, textures=(), gbuffer=None, vertex_stage=None):
    """Render one draw call into ``fb``.

    Parameters
    ----------
    fb : Framebuffer
    call : DrawCall
    geometry : Geometry
    lighting : Lighting
    raster : RasterState
        Its ``clip_rect`` is the pixel rectangle the draw may touch (viewport ∩ scissor ∩ buffer).
    textures : sequence of :class:`softgl.core.texture.TextureUnit`, unit 0 first
        Units whose ``texture`` is None do nothing.
    gbuffer : :class:`softgl.core.gbuffer.GBuffer` or None
        Where filled triangles record their fragments, as ``raster.gbuffer`` says.
    vertex_stage : callable or None
        In place of GL's vertex processing (a GLSL program's vertex shader): ``n_units`` ->
        ``(p_eye, p_clip, var, tex_column)`` as the fixed-function stage returns them, the
        varyings in the long layout.
    """
    packed = pack_units(list(textures)) if textures else NO_TEXTURES
    n_units = packed[4]
    # Phong shading (GL_WIN_phong_shading) lights filled triangles per fragment; lines and
    # points, and polygons drawn as lines or points, stay lit per vertex
    phong = (raster.phong and lighting.enabled and assembly.kind_of(call.mode) == assembly.KIND_TRIANGLES
             and tuple(geometry.polygon_mode) == (FILL, FILL) and vertex_stage is None)
    recording = gbuffer is not None and raster.gbuffer != GB_OFF and assembly.kind_of(call.mode) != \
        assembly.KIND_LINES and tuple(geometry.polygon_mode) == (FILL, FILL) and vertex_stage is None
    eye_block = recording and gbuffer.needs_eye_space()
    with stage("vertex"):
        if vertex_stage is not None:
            p_eye, p_clip, var, tex_column = vertex_stage(n_units)
        else:
            p_eye, p_clip, var, tex_column = _vertex_stage(call, geometry, lighting, textures, n_units, phong,
                                                           raster, eye_block)
    target = NO_TARGET
    if recording:
        n_attr = 0 if call.attributes is None else call.attributes.shape[1]
        columns = varying_columns(gbuffer.layout, tex_column - PHONG_COUNT if (phong or eye_block) else 0,
                                  tex_column if n_units else -1, tex_column + 4 * n_units, n_attr)
        target = Target(gbuffer.attrs, gbuffer.ids, columns, NO_TARGET.origin)
    else:
        raster.gbuffer = GB_OFF
    raster.tex_units = n_units
    raster.var_tex = tex_column
    raster.phong_col = tex_column - PHONG_COUNT if phong else 0
    phong_lighting = None
    if phong:
        raster.flat = False
        raster.local_viewer = lighting.local_viewer
        raster.cm_mode, raster.cm_faces = lighting.color_material, lighting.color_material_faces
        phong_lighting = (np.ascontiguousarray(lighting.lights, np.float64),
                          np.ascontiguousarray(lighting.materials, np.float64),
                          np.asarray(lighting.scene_ambient, np.float64), np.ones(max(len(lighting.lights), 1)))
    raster.cull, raster.front_ccw = geometry.cull, geometry.front_ccw
    istate, fstate = raster.pack()
    with stage("clipping"):
        clipped = _assemble_and_clip(call, geometry, p_eye, p_clip, var, fb.height, recording)
    if clipped is not None:
        lengths_from = None
        if geometry.line_stipple is not None and (clipped[0] == assembly.KIND_LINES or LINE in geometry.polygon_mode):
            lengths_from = float32_window(call.positions, geometry, fb.height)
        if recording and clipped[7] is not None:
            target = target._replace(origin=clipped[7])
        _rasterize(fb, geometry, clipped[:6], istate, fstate, packed[:4], phong_lighting, lengths_from, target)


def _vertex_stage(call, geometry, lighting, textures, n_units, phong=False, raster=None, eye_block=False):
    """The vertex stage and texture coordinates of a draw; with ``raster``, also the colour
    sum's secondary colour (unlit; lit, it is the specular term) and the fog coordinates its
    state asks for (``raster.separate_specular`` then says the varyings carry the colour)."""
    secondary = None
    if raster is not None and raster.color_sum and not lighting.enabled:
        secondary = NO_SECONDARY if call.secondary_colors is None else call.secondary_colors
        raster.separate_specular = True
    fog_coords = None
    if raster is not None and raster.fog_coordinate:
        fog_coords = (NO_FOG_COORD if call.fog_coords is None else call.fog_coords)[:, 0]
    p_eye, p_clip, var, tex_column = run_vertex_stage(
        call.positions, call.normals, call.colors, call.material_index,
        geometry.eye_from_object, geometry.clip_from_eye, lighting,
        normalize=geometry.normalize, rescale=geometry.rescale_normal, n_tex=n_units, phong=phong,
        secondary_colors=secondary, fog_coords=fog_coords, eye_block=eye_block,
        n_extra=0 if call.attributes is None else call.attributes.shape[1])
    if call.attributes is not None:
        var[:, tex_column + 4 * n_units:] = call.attributes
    if n_units:
        for u, tc in enumerate(texture_coordinates(call, textures[:n_units], p_eye, geometry)):
            cols = slice(tex_column + 4 * u, tex_column + 4 * u + 4)
            var[:, cols] = 0.0 if tc is None else tc
    return p_eye, p_clip, var, tex_column


def _assemble_and_clip(call, geometry, p_eye, p_clip, var, fb_height, origins=False):
    """Primitives that survive clipping, in window coordinates: ``(kind, win, var, prims, prov, extra,
    p_clip, origin)`` (``p_clip`` with the vertices clipping made appended; with ``origins``, for
    triangles, ``origin (T,) int32`` the index among the draw's assembled primitives that each
    comes from, else None)
    where extra is the edge flags of triangles and the restart flags of segments (1 where the
    line stipple starts over); None when nothing is left."""
    prims, prov, eflags = _primitives(call, geometry.quads_v1_v3)
    if len(prims) == 0:
        return None
    kind = assembly.kind_of(call.mode)
    planes = geometry.user_planes
    # Mesa's float32 clip coordinates decide what is cut and where; its window positions
    # (fused transform, as measured; see mesa_transform) are where the vertices fall
    mesa = mesa_transform(call.positions, geometry, fb_height)
    p32 = mesa[0]
    if (kind == assembly.KIND_TRIANGLES and not geometry.quads_v1_v3
            and (call.mode in PIPELINE_SPLIT_MODES or call.assembled_v1_v3 is not None)
            and clipping.any_outside(p_clip, p_eye, planes, p32)):
        # Mesa's draw module sends a draw with a vertex outside the view volume through its
        # pipeline (draw_pt_fetch_shade_pipeline.c), which splits quads along v1-v3
        prims, prov, eflags = _primitives(call, True)
    origin = None
    if kind == assembly.KIND_POINTS:
        prims = clipping.clip_points(p_clip, p_eye, prims, planes, p32)
        extra = None
    elif kind == assembly.KIND_LINES:
        # the segments' restart flags (line stipple) go through clipping in the facing slot; lines
        # clip to the view volume itself, no guard band, as Mesa's draw module clips them (a wide
        # line past the window's edge draws only its part inside the volume)
        p_clip, var, prims, prov, extra = clipping.clip_lines(p_clip, p_eye, var, prims, prov, eflags, planes,
                                                              clipping.NO_GUARD_BAND, p32)
    else:
        count_triangles(len(prims))
        # no guard band: llvmpipe has one only without a depth buffer, and softgl's has one
        # (the triangles' own indices ride through clipping in the provoking-vertex slot)
        provoking = prov
        if origins:
            prov = np.arange(len(prims), dtype=np.int32)
        p_clip, var, prims, prov, extra = clipping.clip_triangles(p_clip, p_eye, var, prims, prov, eflags, planes,
                                                                  clipping.NO_GUARD_BAND, p32)
        if origins:
            origin, prov = prov, np.ascontiguousarray(provoking[prov])
    if len(prims) == 0:
        return None
    return kind, mesa_window(p_clip, mesa, geometry, fb_height), var, prims, prov, extra, p_clip, origin


def _rasterize(fb, geometry, clipped, istate, fstate, tex_args, phong_lighting=None, lengths_from=None,
               gbuffer=NO_TARGET):
    kind, win, var, prims, prov, extra = clipped
    if kind == assembly.KIND_POINTS:
        rasterize_points(fb, win, var, prims, istate, fstate, tex_args, gbuffer)
        return
    if kind == assembly.KIND_LINES:
        facing = np.ones(len(prims), np.uint8)      # lines are front-facing
        if geometry.line_stipple is not None:
            win, var, prims, prov, facing = stipple_segments(win, var, prims, prov, facing, extra,
                                                             *geometry.line_stipple, lengths_from)
        rasterize_lines(fb, win, var, prims, prov, facing, istate, fstate, tex_args)
        return
    tris, eflags = prims, extra
    mode_front, mode_back = geometry.polygon_mode
    if mode_front == FILL and mode_back == FILL:
        with polygon_stipple(fb, geometry.polygon_stipple, istate):
            rasterize_triangles(fb, win, var, tris, prov, istate, fstate, tex_args, phong_lighting, gbuffer)
        return
    # Polygon modes: cull, then draw each triangle as its face's mode says
    facing = _facing(win, tris, geometry.front_ccw)
    keep = np.ones(len(tris), bool)
    if geometry.cull & CULL_FRONT:
        keep &= facing == 0
    if geometry.cull & CULL_BACK:
        keep &= facing == 1
    tris, prov, eflags, facing = tris[keep], prov[keep], eflags[keep], facing[keep]
    if len(tris) == 0:
        return
    face_mode = np.where(facing == 1, mode_front, mode_back)
    # in primitive order, as Mesa's unfilled stage sends each triangle on: a filled back face
    # drawn after a front face's lines covers them; each run of one mode is one draw
    cuts = np.flatnonzero(np.diff(face_mode)) + 1
    for lo, hi in zip(np.r_[0, cuts], np.r_[cuts, len(face_mode)]):
        mode, sel = face_mode[lo], slice(lo, hi)
        if mode == FILL:
            istate_fill = istate.copy()
            istate_fill[I_CULL] = 0
            with polygon_stipple(fb, geometry.polygon_stipple, istate):
                rasterize_triangles(fb, win, var, tris[sel], prov[sel], istate_fill, fstate, tex_args)
        elif mode == LINE:
            if geometry.line_stipple is not None:
                segs, src, restart = edges_in_draw_order(tris[sel], eflags[sel])
                w2, v2, s2, p2, f2 = stipple_segments(win, var, segs, prov[sel][src], facing[sel][src], restart,
                                                      *geometry.line_stipple, lengths_from)
                rasterize_lines(fb, w2, v2, s2, p2, f2, istate, fstate, tex_args)
                continue
            segs, src = _edges_of(tris[sel], eflags[sel])
            rasterize_lines(fb, win, var, segs, prov[sel][src], facing[sel][src], istate, fstate, tex_args)
        elif mode == POINT:
            t = tris[sel]
            flags = eflags[sel]
            pts = np.concatenate([t[flags & (1 << k) != 0, k] for k in range(3)])
            # a vertex shared by several polygons is drawn once; points take the front colour
            rasterize_points(fb, win, var, np.unique(pts).astype(np.int32), istate, fstate, tex_args)



