"""``softgl.render``: a :class:`Scene` compiled to draw calls of the core pipeline.

Each mesh becomes one :class:`softgl.core.pipeline.DrawCall` with the GL state its
material asks for (:meth:`softgl.scene.frame.Frame.draw`), so the scene API draws exactly
what the equivalent ``softgl.gl`` program draws (a test checks this pixel for pixel).
Opaque and alpha-masked meshes are drawn in scene order, then the deferred stage shades
the pixels of the meshes lit per pixel (:mod:`softgl.scene.shading`), then blended meshes
are drawn back to front with depth writes off.

Point meshes (:meth:`Mesh.from_points`) are GL_POINTS draw calls, one per point size.

Depth, normals and object ids are the G-buffer the same pass records (see
:class:`RenderResult`).
"""
import numpy as np

from ..core.framebuffer import Framebuffer, unorm8
from ..core.gbuffer import GBuffer
from ..core.kernel_lock import serialised
from . import shading
from .frame import Frame
from .shading import OUTPUT_LAYOUT, SHADED_LAYOUT
from .graph import Scene
from .result import RenderResult

MAX_SIZE = 16384


def _check_size(width, height):
    for name, v in (("width", width), ("height", height)):
        if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or not 1 <= v <= MAX_SIZE:
            raise ValueError(f"render {name} must be an integer from 1 to {MAX_SIZE}, got {v!r}")


INTEGRATORS = ("raster", "path")


@serialised
def render(scene, width=640, height=480, camera=None, supersample=1, multisample=1, depth_empty=np.inf,
           integrator="raster", spp=None, max_depth=None, seed=None, denoise=False):
    """Render ``scene`` into a ``width`` x ``height`` image.

    Parameters
    ----------
    scene : Scene
    width, height : int
        Image size in pixels, 1 to 16384.
    camera : Camera or None
        Overrides ``scene.camera``; with neither, the scene is framed (:meth:`Scene.frame`).
    supersample : int
        Anti-aliasing by supersampling: the colour is rendered at ``supersample`` times the
        size on each axis and box-filtered down (1, the default, is off; at most 4).
    multisample : int
        Anti-aliasing by multisampling: shading stays once per pixel, coverage is sampled
        ``multisample`` x ``multisample`` times per pixel (an id pass at that resolution),
        and each sample takes the colour its triangle's mesh has at that pixel or, where
        the pixel shows another mesh, at the nearest neighbouring pixel that shows it
        (1, the default, is off; at most 4; not with ``supersample``).
    depth_empty : float
        The ``depth`` of pixels where nothing is: ``inf`` (default), or ``0.0`` as pyrender's
        ``OffscreenRenderer.render`` returns it (``result.mask`` tells empty pixels either way).
    integrator : "raster" or "path"
        ``"raster"`` (default): the real-time pipeline. ``"path"``: pre-computed, a path tracer
        over the same scene (:mod:`softgl.path`): ``spp`` paths per pixel (default 64) of at most
        ``max_depth`` bounces (default 8) from random numbers of ``seed`` (default 0); its linear radiance is
        ``result.radiance`` and its colour goes through the scene's exposure, tone curve and
        sRGB choice as the rasterizer's does (depth, normals and ids come from the rasterizer).
    denoise : bool
        With ``integrator="path"``: filter the radiance with Intel Open Image Denoise, guided
        by the albedo and normals the camera rays first meet (``pip install 'softgl[denoise]'``).

    Returns
    -------
    RenderResult
        ``.color`` now; ``.depth``, ``.normals``, ``.ids`` (at the output size, not
        supersampled) computed on first access.
    """
    if not isinstance(scene, Scene):
        raise ValueError(f"render needs a softgl Scene, got {type(scene).__name__}")
    _check_size(width, height)
    for name, k in (("supersample", supersample), ("multisample", multisample)):
        if isinstance(k, bool) or not isinstance(k, (int, np.integer)) or not 1 <= k <= 4:
            raise ValueError(f"{name} must be an integer from 1 to 4, got {k!r}")
    if supersample > 1 and multisample > 1:
        raise ValueError("choose supersample or multisample, not both")
    try:
        depth_empty = float(depth_empty)
    except (TypeError, ValueError):
        raise ValueError(f"depth_empty must be a number (inf or 0.0, say), got {depth_empty!r}") from None
    if np.isnan(depth_empty):
        raise ValueError("depth_empty must not be NaN")
    if integrator not in INTEGRATORS:
        raise ValueError(f"integrator must be one of {', '.join(INTEGRATORS)}, got {integrator!r}")
    if not isinstance(denoise, (bool, np.bool_)):
        raise ValueError(f"denoise must be True or False, got {denoise!r}")
    camera = camera or scene.camera or scene.frame(width / height)
    if integrator == "path":
        return _render_path(scene, width, height, camera, depth_empty, 64 if spp is None else spp,
                            8 if max_depth is None else max_depth, 0 if seed is None else seed, supersample,
                            multisample, denoise)
    if denoise:
        raise ValueError("denoise filters the path tracer's image: it needs integrator='path'")
    given = [name for name, value in (("spp", spp), ("max_depth", max_depth), ("seed", seed)) if value is not None]
    if given:
        raise ValueError(f"{given[0]} is the path tracer's: it needs integrator='path'")
    frame = Frame(scene, camera, width, height)
    if multisample > 1:
        fine = Frame(scene, camera, width * multisample, height * multisample, pixel_scale=multisample)
        return RenderResult(_multisample(frame, fine, multisample), frame, depth_empty, frame.gbuffer)
    if supersample == 1:
        return RenderResult(_color(frame), frame, depth_empty, frame.gbuffer)
    k = supersample
    big = _color(Frame(scene, camera, width * k, height * k, pixel_scale=k)).astype(np.float32)
    small = big.reshape(height, k, width, k, 4).mean(axis=(1, 3))
    return RenderResult(np.rint(small).astype(np.uint8), frame, depth_empty, lambda: outputs_pass(frame))


def _render_path(scene, width, height, camera, depth_empty, spp, max_depth, seed, supersample, multisample, denoise):
    from ..path import render_path
    if supersample > 1 or multisample > 1:
        raise ValueError("the path tracer anti-aliases by its samples: no supersample or multisample")
    radiance = render_path(scene, width, height, camera=camera, spp=spp, max_depth=max_depth, seed=seed,
                           denoise=denoise)
    rgba = displayed(scene, radiance)
    frame = Frame(scene, camera, width, height)
    result = RenderResult(rgba, frame, depth_empty, lambda: outputs_pass(frame))
    result.radiance = radiance.astype(np.float32)
    return result


def displayed(scene, radiance):
    """Linear radiance ``(H, W, 3)`` as the scene's frame shows it: its exposure and tone
    curve, sRGB-encoded where the scene is; ``(H, W, 4) uint8``, opaque."""
    from ..core.tone import TONE_NAMES, display_bytes
    curve, srgb = TONE_NAMES.index(scene.tone_mapping), scene.encodes_srgb()
    shown = display_bytes(np.ascontiguousarray(radiance, np.float64), float(scene.exposure), curve, bool(srgb))
    return np.concatenate([shown, np.full(shown.shape[:2] + (1,), 255, np.uint8)], -1)


def _color(frame):
    """The frame's colour image, top row first: opaque meshes (those the deferred stage shades
    recorded in the G-buffer), the deferred stage, then blended meshes; the G-buffer holds the
    visible point of every pixel after."""
    scene = frame.scene
    fb = Framebuffer(frame.width, frame.height)
    fb.clear((0, 0, frame.width, frame.height), color=scene.background, depth=1.0)
    order = frame.draw_order()
    solid = [item for item in order if not item[0].material.blended]
    blended = order[len(solid):]
    env_background = scene.environment is not None and scene.environment.background
    deferred = env_background or any(frame.shaded(item) for item in order)
    gb = GBuffer(frame.width, frame.height, SHADED_LAYOUT if deferred else OUTPUT_LAYOUT)
    for item in solid:
        frame.draw(fb, gb, item)
    stage = shading.Stage(frame, solid) if deferred else None
    if stage is not None:
        stage.resolve(fb, gb)
    for item in blended:            # blended points: in scene order, before blended triangles far to near
        if item[0].mode == "points":
            frame.draw(fb, gb, item)
    for item, triangles in sorted_triangles(frame, [i for i in blended if i[0].mode == "triangles"]):
        if frame.shaded(item):
            _shade_blended(fb, gb, frame, stage, item, triangles)
        else:
            frame.draw(fb, gb, item, triangles)
    frame.gbuffer = gb
    return fb.image()


def _shade_blended(fb, gb, frame, stage, item, triangles):
    """A run of a shaded blended mesh's triangles: its nearest fragments in front of the depth
    buffer, recorded in a G-buffer of their own, shaded and blended over ``fb``; they are then
    the frame's visible points there."""
    run = Framebuffer(frame.width, frame.height)
    run.depth[...] = fb.depth
    own = GBuffer(frame.width, frame.height, gb.layout)
    frame.draw(run, own, item, triangles, blending=False)
    stage.resolve(fb, own, blending=True)
    covered = own.ids[..., 0] > 0
    gb.attrs[covered], gb.ids[covered] = own.attrs[covered], own.ids[covered]


def _visible_pass(frame, layout):
    """A G-buffer of every mesh's visible points alone (no colour computed where it need not be)."""
    fb = Framebuffer(frame.width, frame.height)
    fb.clear((0, 0, frame.width, frame.height), color=(0.0, 0.0, 0.0, 0.0), depth=1.0)
    gb = GBuffer(frame.width, frame.height, layout)
    for item in frame.draw_order():
        frame.draw(fb, gb, item, shaded=True, blending=False)
    return gb


def object_slots(frame):
    """``(H, W) int32``: per pixel, the object slot (1 + its index in ``frame.instances``) of the
    mesh it shows, 0 for none (top row first)."""
    return _visible_pass(frame, ()).ids[::-1, :, 0]


def outputs_pass(frame):
    """The frame's G-buffer of visible points, for outputs at a size the colour was not drawn at."""
    return _visible_pass(frame, OUTPUT_LAYOUT)


def _multisample(frame, fine, k):
    """The colour image resolved from ``k x k`` coverage samples per pixel (see :func:`render`)."""
    color = _color(frame).astype(np.float32)
    H, W = frame.height, frame.width
    coarse = frame.gbuffer.ids[::-1, :, 0]                      # (H, W)
    samples = object_slots(fine).reshape(H, k, W, k)            # (H, k, W, k)
    background = unorm8(frame.scene.background).astype(np.float32)    # as the clear wrote it
    out = np.zeros((H, W, 4), np.float32)
    for sy in range(k):
        for sx in range(k):
            obj = samples[:, sy, :, sx]
            pick = np.where(obj[..., None] == 0, background, color)
            found = (obj == coarse) | (obj == 0)
            # a sample of another mesh than the pixel's: the nearest neighbour showing that mesh
            for dy, dx in ((0, -1), (0, 1), (-1, 0), (1, 0), (-1, -1), (-1, 1), (1, -1), (1, 1)):
                if found.all():
                    break
                ys = np.clip(np.arange(H) + dy, 0, H - 1)[:, None]
                xs = np.clip(np.arange(W) + dx, 0, W - 1)[None, :]
                hit = ~found & (coarse[ys, xs] == obj)
                pick[hit] = color[ys, xs][hit]
                found |= hit
            out += pick
    return np.rint(out / (k * k)).astype(np.uint8)


def sorted_triangles(frame, blended):
    """Blended meshes' triangles from far to near, all meshes together: ``(item, triangle
    indices)`` runs of one mesh each, so the result does not depend on the scene's order
    (intersecting triangles are not split)."""
    if not blended:
        return []
    keys, owner, local = [], [], []
    for k, (mesh, world, _) in enumerate(blended):
        eye_from_object = frame.eye_from_world @ world
        centroids = mesh.positions[mesh.indices].mean(axis=1)
        keys.append(centroids @ eye_from_object[2, :3] + eye_from_object[2, 3])      # z_eye
        owner.append(np.full(len(mesh.indices), k))
        local.append(np.arange(len(mesh.indices)))
    keys, owner, local = np.concatenate(keys), np.concatenate(owner), np.concatenate(local)
    order = np.lexsort((local, owner, keys))                  # farthest (most negative z) first; ties stable
    owner, local = owner[order], local[order]
    cuts = np.flatnonzero(np.diff(owner)) + 1
    return [(blended[owner[run[0]]], local[run]) for run in np.split(np.arange(len(owner)), cuts) if len(run)]
