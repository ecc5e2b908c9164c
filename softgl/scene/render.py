"""``softgl.render``: a :class:`Scene` compiled to draw calls of the core pipeline.

Each mesh becomes one :class:`softgl.core.pipeline.DrawCall` with the GL state its
material asks for, so the scene API draws exactly what the equivalent ``softgl.gl``
program draws (a test checks this pixel for pixel). Opaque and alpha-masked meshes are
drawn in scene order, then blended ones back to front with depth writes off.

Point meshes (:meth:`Mesh.from_points`) are GL_POINTS draw calls, one per point size.

Depth, normals and object ids come from a second pass that stores each pixel's triangle or
point (its index in the frame's 24-bit colour) and evaluates the visible point exactly from
it; see :class:`RenderResult`.
"""
import copy

import numpy as np

from ..core import state as cs
from ..core import texture as ct
from ..core.assembly import POINTS, TRIANGLES
from ..core.framebuffer import Framebuffer
from ..core.kernel_lock import serialised
from ..core.lighting import CM_AMBIENT_AND_DIFFUSE, CM_OFF, LIGHT_SIZE
from ..core.pipeline import CULL_BACK, DrawCall, Geometry, draw
from ..core.vertex import Lighting
from . import deferred, shadows
from .graph import Scene
from .light import AmbientLight
from .result import RenderResult

FOG = {"linear": cs.FOG_LINEAR, "exp": cs.FOG_EXP, "exp2": cs.FOG_EXP2}
MAX_SIZE = 16384
MAX_TRIANGLES = (1 << 24) - 1          # the id pass stores a triangle's (or point's) index + 1 in 24 bits


def _check_size(width, height):
    for name, v in (("width", width), ("height", height)):
        if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or not 1 <= v <= MAX_SIZE:
            raise ValueError(f"render {name} must be an integer from 1 to {MAX_SIZE}, got {v!r}")


@serialised
def render(scene, width=640, height=480, camera=None, supersample=1, multisample=1, depth_empty=np.inf):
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
    camera = camera or scene.camera or scene.frame(width / height)
    frame = Frame(scene, camera, width, height)
    if multisample > 1:
        fine = Frame(scene, camera, width * multisample, height * multisample, pixel_scale=multisample)
        return RenderResult(_multisample(frame, fine, multisample), frame, depth_empty)
    if supersample == 1:
        return RenderResult(_color(frame), frame, depth_empty)
    k = supersample
    big = _color(Frame(scene, camera, width * k, height * k, pixel_scale=k)).astype(np.float32)
    small = big.reshape(height, k, width, k, 4).mean(axis=(1, 3))
    return RenderResult(np.rint(small).astype(np.uint8), frame, depth_empty)


def _color(frame):
    """The frame's colour image, top row first: opaque meshes, the per-pixel pass, then blended meshes."""
    scene = frame.scene
    fb = Framebuffer(frame.width, frame.height)
    fb.clear((0, 0, frame.width, frame.height), color=scene.background, depth=1.0)
    order = frame.draw_order()
    solid = [item for item in order if not item[0].material.blended]
    for item in solid:
        _draw_item(fb, frame, item)
    if any(deferred.relit(mesh.material, scene) and mesh.mode == "triangles" for mesh, _, _ in solid):
        deferred.shade(fb, frame, solid, scene.shadow_settings)
    blended = order[len(solid):]
    for item in blended:            # blended points: in scene order, before blended triangles far to near
        if item[0].mode == "points":
            _draw_item(fb, frame, item)
    for (mesh, world, oid), triangles in _sorted_triangles(frame, [i for i in blended if i[0].mode == "triangles"]):
        if deferred.relit(mesh.material, scene):
            run = copy.copy(mesh)
            run.indices = mesh.indices[triangles]
            deferred.shade(fb, frame, [(run, world, oid)], scene.shadow_settings, casters=solid, blend=True)
        else:
            _draw_item(fb, frame, (mesh, world, oid), triangles)
    return fb.image()


def _multisample(frame, fine, k):
    """The colour image resolved from ``k x k`` coverage samples per pixel (see :func:`render`)."""
    color = _color(frame).astype(np.float32)
    H, W = frame.height, frame.width
    firsts = np.cumsum([0] + [m.primitive_count for m, _, _ in frame.instances])

    def objects(key):
        """Per pixel, 1 + the index of the mesh its triangle belongs to (0: none)."""
        return np.where(key > 0, np.searchsorted(firsts, key - 1, side="right"), 0)
    coarse = objects(triangle_buffer(frame))                       # (H, W)
    samples = objects(triangle_buffer(fine)).reshape(H, k, W, k)   # (H, k, W, k)
    background = (frame.scene.background * 255).astype(np.float32)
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


def _sorted_triangles(frame, blended):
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


class Frame:
    """What one render sees: the camera's matrices, the lights in eye space and the meshes."""

    def __init__(self, scene, camera, width, height, pixel_scale=1):
        self.scene, self.camera, self.width, self.height = scene, camera, width, height
        self.pixel_scale = pixel_scale          # output pixels per frame pixel, on each axis (point sizes)
        self.eye_from_world = camera.eye_from_world
        self.clip_from_eye = camera.clip_from_eye(width / height)
        self.parallel = self.clip_from_eye[3, 2] == 0.0      # a parallel projection: w does not follow z
        lights = [l for l in scene.lights if not isinstance(l, AmbientLight)]
        if not scene.lights:
            lights = Scene.default_lights()
        self.light_objects = lights
        rows = [l.packed(self.eye_from_world) for l in lights]
        self.lights = np.array(rows) if rows else np.zeros((0, LIGHT_SIZE))
        self.ambient = scene.ambient + sum((l.color for l in scene.lights if isinstance(l, AmbientLight)),
                                           np.zeros(4))
        self.ambient[3] = scene.ambient[3]
        self.instances = [(node.mesh, world, oid) for node, world, oid in scene.instances()]
        self._shadow_maps = None
        if sum(m.primitive_count for m, _, _ in self.instances) > MAX_TRIANGLES:
            raise ValueError(f"a frame may hold at most {MAX_TRIANGLES} triangles and points")

    def shadow_maps(self, casters, settings):
        """Per light, its shadow depth maps over ``casters`` (None for lights without shadows);
        made once per frame."""
        if self._shadow_maps is None:
            box = self.scene.bounds()
            self._shadow_maps = [shadows.shadow_views(l, self.eye_from_world, box, casters, settings)
                                 if getattr(l, "shadows", False) else None for l in self.light_objects]
        return self._shadow_maps

    def draw_order(self):
        """Opaque and masked meshes in scene order, then blended ones (whose triangles
        :func:`_sorted_triangles` orders far to near)."""
        solid = [i for i in self.instances if not i[0].material.blended]
        return solid + [i for i in self.instances if i[0].material.blended]

    def geometry(self, world, material):
        return Geometry(eye_from_object=self.eye_from_world @ world, clip_from_eye=self.clip_from_eye,
                        viewport=(0, 0, self.width, self.height), normalize=True,
                        cull=0 if material.double_sided else CULL_BACK)

    def raster(self, material, id_pass=False):
        fog = self.scene.fog
        blended = material.blended and not id_pass
        return cs.RasterState(
            clip_rect=(0, 0, self.width, self.height), depth_test=True, depth_write=not blended,
            flat=material.shading == "flat" or id_pass,
            two_sided=material.double_sided and material.lit and not id_pass,
            separate_specular=_separate_specular(material) and not id_pass,
            fog=FOG[fog.mode] if fog is not None and not id_pass else cs.FOG_OFF,
            fog_color=tuple(fog.color) if fog else (0.0, 0.0, 0.0, 0.0),
            fog_start=fog.start if fog else 0.0, fog_end=fog.end if fog else 1.0,
            fog_density=fog.density if fog else 1.0,
            blend=blended, blend_src_rgb=cs.BF_SRC_ALPHA, blend_dst_rgb=cs.BF_ONE_MINUS_SRC_ALPHA,
            blend_src_alpha=cs.BF_ONE, blend_dst_alpha=cs.BF_ONE_MINUS_SRC_ALPHA,
            alpha_test=material.alpha_mode == "mask", alpha_func=cs.GEQUAL, alpha_ref=material.alpha_cutoff)


def _separate_specular(material):
    """Highlights are added after the texture, so a textured surface's keep the light's colour."""
    return material.lit and material.diffuse_texture is not None


def _texcoords4(mesh):
    tc = np.zeros((len(mesh.positions), 4))
    tc[:, :2] = mesh.texcoords
    tc[:, 3] = 1.0
    return tc


def _texture_units(mesh, material):
    """Unit 0 the diffuse texture, unit 1 the alpha map (a GL_ALPHA texture, MODULATE)."""
    if mesh.texcoords is None:
        return [], []
    units, coords = [], []
    tc = _texcoords4(mesh)
    if material.diffuse_texture is not None:
        units.append(material.diffuse_texture.unit())
        coords.append(tc)
    if material.alpha_texture is not None:
        if not units:
            units.append(ct.TextureUnit())
            coords.append(None)
        units.append(material.alpha_texture.unit(as_alpha=True, env="modulate"))
        coords.append(tc)
    return units, coords


def _base_colors(mesh, material):
    """Vertex colours (standing for ambient and diffuse under lighting) or the one colour of an
    unlit material."""
    if mesh.colors is not None:
        c = mesh.colors.copy()
        c[:, 3] *= material.alpha
        return c
    c = material.diffuse.copy()
    c[3] *= material.alpha
    return c[None]


def point_groups(mesh, pixel_scale=1):
    """A point mesh's points by size: ``[(size in frame pixels, point indices (P,) int32)]``,
    one draw call each (GL's point size is one per draw)."""
    n = len(mesh.positions)
    if np.ndim(mesh.point_size) == 0:
        return [(mesh.point_size * pixel_scale, np.arange(n, dtype=np.int32))]
    sizes = np.maximum(1.0, np.floor(mesh.point_size * pixel_scale + 0.5))
    return [(float(s), np.flatnonzero(sizes == s).astype(np.int32)) for s in np.unique(sizes)]


def _draw_points(fb, frame, mesh, world, colors, lighting, raster, units=(), coords=()):
    for size, points in point_groups(mesh, frame.pixel_scale):
        call = DrawCall(mode=POINTS, positions=mesh.positions, normals=mesh.normals, colors=colors,
                        material_index=np.zeros(len(mesh.positions), np.int32), elements=points,
                        texcoords=list(coords))
        raster.point_size = size
        draw(fb, call, frame.geometry(world, mesh.material), lighting, raster, units)


def _draw_item(fb, frame, item, triangles=None):
    """Draw a mesh (or only ``triangles``, indices into its triangles, in that order)."""
    mesh, world, _ = item
    if mesh.primitive_count == 0:
        return
    indices = mesh.indices if triangles is None else mesh.indices[triangles]
    material = mesh.material
    units, coords = _texture_units(mesh, material)
    call = DrawCall(mode=TRIANGLES, positions=mesh.positions, normals=mesh.normals,
                    colors=_base_colors(mesh, material),
                    material_index=np.zeros(len(mesh.positions), np.int32),
                    elements=indices.ravel(), texcoords=coords)
    lighting = Lighting(enabled=material.lit, lights=frame.lights, materials=material.gl_rows()[None],
                        scene_ambient=tuple(frame.ambient), local_viewer=frame.scene.local_viewer,
                        two_sided=material.double_sided, separate_specular=_separate_specular(material),
                        color_material=CM_AMBIENT_AND_DIFFUSE if mesh.colors is not None else CM_OFF)
    if mesh.mode == "points":
        _draw_points(fb, frame, mesh, world, call.colors, lighting, frame.raster(material), units, coords)
        return
    draw(fb, call, frame.geometry(world, material), lighting, frame.raster(material), units)


# --- the id pass: which triangle each pixel shows ---------------------------------------
def _id_units(mesh, material):
    """For masked materials, the textures whose alpha decides coverage, changing only alpha."""
    if material.alpha_mode != "mask" or mesh.texcoords is None:
        return [], []
    units, coords = _texture_units(mesh, material)
    for u in units:
        if u.texture is not None and u.texture.base_format() != ct.BASE_ALPHA:
            u.env = ct.TexEnv(mode=ct.ENV_COMBINE, combine_rgb=ct.C_REPLACE, combine_alpha=ct.C_MODULATE,
                              source_rgb=(ct.SRC_PREVIOUS, ct.SRC_PREVIOUS, ct.SRC_CONSTANT),
                              source_alpha=(ct.SRC_PREVIOUS, ct.SRC_TEXTURE, ct.SRC_CONSTANT))
    return units, coords


def triangle_buffer(frame, instances=None, depth=None):
    """``(H, W) int64``: per pixel, 1 + the frame-wide index of the triangle it shows, 0 for
    none (top row first). Triangles are numbered through ``instances`` (default: the
    frame's meshes, ``frame.instances``), in order, a point mesh's points counting as its
    primitives (:attr:`Mesh.primitive_count`). ``depth`` (a depth buffer, rows bottom
    first) is what the triangles are tested against; None starts from a cleared one.

    Each mesh is drawn flat and unlit with its own vertices; every triangle's provoking
    vertex is an extra vertex (a copy of its last corner) whose colour is the triangle's
    number in 24 bits, so the id needs no per-corner copies of the mesh. A point's own
    vertex carries its number.
    """
    fb = Framebuffer(frame.width, frame.height)
    fb.clear((0, 0, frame.width, frame.height), color=(0.0, 0.0, 0.0, 0.0), depth=1.0)
    if depth is not None:
        fb.depth[...] = depth
    first = 1
    no_lights = Lighting()
    for mesh, world, _ in frame.instances if instances is None else instances:
        f, n = mesh.primitive_count, len(mesh.positions)
        if f == 0:
            continue
        material = mesh.material
        if mesh.mode == "points":
            key = np.arange(first, first + f, dtype=np.int64)
            colors = np.stack([key & 255, (key >> 8) & 255, (key >> 16) & 255, np.zeros(f, np.int64)], 1) / 255.0
            colors[:, 3] = _base_colors(mesh, material)[:, 3]
            units, coords = _id_units(mesh, material)
            _draw_points(fb, frame, mesh, world, colors, no_lights, frame.raster(material, id_pass=True), units, coords)
            first += f
            continue
        key = np.arange(first, first + f, dtype=np.int64)
        colors = np.zeros((n + f, 4))
        colors[n:, 0], colors[n:, 1], colors[n:, 2] = key & 255, (key >> 8) & 255, (key >> 16) & 255
        colors[n:, :3] /= 255.0
        carriers = mesh.indices[:, 2]
        alpha = _base_colors(mesh, material)[:, 3]
        colors[n:, 3] = alpha[carriers] if len(alpha) > 1 else alpha[0]
        units, coords = _id_units(mesh, material)
        coords = [None if c is None else np.concatenate([c, c[carriers]]) for c in coords]
        prims = (mesh.indices, np.arange(n, n + f, dtype=np.int32), np.full(f, 7, np.uint8))
        call = DrawCall(mode=TRIANGLES, positions=np.concatenate([mesh.positions, mesh.positions[carriers]]),
                        normals=np.zeros((1, 3)), colors=colors, material_index=np.zeros(n + f, np.int32),
                        texcoords=coords, assembled=prims)
        draw(fb, call, frame.geometry(world, material), no_lights, frame.raster(material, id_pass=True), units)
        first += f
    rgba = np.ascontiguousarray(fb.color[::-1]).view("<u4")[..., 0]      # R in the low byte
    return (rgba & 0xFFFFFF).astype(np.int64)
