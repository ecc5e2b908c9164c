"""A draw through a linked GLSL program: the program's vertex shader in place of the vertex
stage, the same clipping and triangle set-up, its fragment shader in place of texturing,
the colour sum and fog, then GL's per-fragment operations.

The program's kernels come from :mod:`softgl.glsl.program` (one generated module per
program); this module feeds them: the vertex attributes packed as the program's inputs
are laid out, the clipped triangles binned into bands as :mod:`softgl.core.triangles`
bins them.
"""
import dataclasses

import numpy as np
from numba import get_num_threads

from . import assembly, scratch
from .coverage import bin_triangles, drawable, setup_bands, snap_vertices
from .pipeline import NO_TEXTURES, _assemble_and_clip
from .profile import stage
from .state import FOG_OFF, GB_OFF, I_DEPTH_TEST, I_CLIP_X0, I_CLIP_X1, I_CLIP_Y0, I_CLIP_Y1
from .triangles import BAND_HEIGHT, CHUNKS_PER_THREAD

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


def draw_program(fb, call, geometry, raster, linked, uniforms, textures, generic_current, upside_down=False):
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
    """
    module = linked.module
    n = len(call.positions)
    if n == 0:
        return
    with stage("vertex"):
        attr = pack_attributes(call, linked, generic_current)
        clip = np.zeros((n, 4), np.float64)
        var = np.zeros((n, linked.var_width), np.float64)
        tx, tl, tui, tuf = textures
        module.vertex_kernel(attr, uniforms, tx, tl, tui, tuf, clip, var)
        if upside_down:
            clip[:, 1] = -clip[:, 1]
    # clipping and the viewport as for any draw, from the shader's clip coordinates
    identity = dataclasses.replace(geometry, eye_from_object=np.eye(4), clip_from_eye=np.eye(4),
                                   user_planes=np.zeros((0, 4)))
    as_clip = dataclasses.replace(call, positions=clip)
    with stage("clipping"):
        clipped = _assemble_and_clip(as_clip, identity, clip, clip, var, fb.height)
    if clipped is None:
        return
    kind, win, var, prims, prov, extra, _, _ = clipped
    if kind != assembly.KIND_TRIANGLES:
        return                      # points and lines with a program: not drawn yet
    raster = dataclasses.replace(raster, fog=FOG_OFF, separate_specular=False, color_sum=False, phong=False,
                                 flat=False, gbuffer=GB_OFF, tex_units=0)
    raster.cull, raster.front_ccw = geometry.cull, geometry.front_ccw
    ist, fst = raster.pack()
    cover_ist = ist.copy()
    if linked.writes_depth:
        cover_ist[I_DEPTH_TEST] = 0          # no early depth test when the shader moves the depth
    _rasterize(fb, win, var, prims, ist, fst, cover_ist, uniforms, textures, module, upside_down)


def _rasterize(fb, win, var, tris, ist, fst, cover_ist, uniforms, textures, module, upside_down):
    keep = drawable(win, tris)
    if keep is not None:
        tris = tris[keep]
    if len(tris) == 0:
        return
    cy0, cy1 = ist[I_CLIP_Y0], ist[I_CLIP_Y1]
    if cy1 <= cy0 or ist[I_CLIP_X1] <= ist[I_CLIP_X0]:
        return
    with stage("binning"):
        fix = scratch.array("fix", (len(win), 2), np.int64)
        snap_vertices(win, fix)
        bands = scratch.array("bands", (len(tris), 2), np.int32)
        setup_bands(fix, tris, ist, BAND_HEIGHT, bands)
        start, items = bin_triangles(bands, (cy1 - cy0 + BAND_HEIGHT - 1) // BAND_HEIGHT, 4 * get_num_threads())
    nchunks = CHUNKS_PER_THREAD * get_num_threads()
    tx, tl, tui, tuf = textures
    with stage("raster"):
        module.raster_kernel(win, fix, np.ascontiguousarray(var), tris, start, items, ist, fst, cover_ist, fb.color,
                             fb.depth, fb.stencil, nchunks, BAND_HEIGHT, uniforms, tx, tl, tui, tuf,
                             bool(upside_down))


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
