"""One frame of the scene API: the camera's matrices, the lights in eye space, the meshes,
and each mesh as a draw call of the core pipeline into the frame's framebuffer and
G-buffer (:mod:`softgl.core.gbuffer`).

Every mesh's filled triangles and points record their eye-space position and normal, the
mesh's object slot (1 + its index in :attr:`Frame.instances`) and the primitive's index,
in the same pass that draws the colour: depth, normals and ids come from there. A mesh
that the deferred stage shades (:func:`softgl.scene.shading.relit`) records, in place of a
colour, what that stage reads: its base colour and its texture coordinates and tangents.
"""
import dataclasses

import numpy as np

from ..core import state as cs
from ..core import texture as ct
from ..core.assembly import POINTS, TRIANGLES
from ..core.lighting import CM_AMBIENT_AND_DIFFUSE, CM_OFF, L_COUNT
from ..core.pipeline import CULL_BACK, DrawCall, Geometry, draw
from ..core.vertex import Lighting
from .graph import Scene
from .light import AmbientLight
from . import shadows
from .shading import FOG, OVER, relit, through_core_phong

MAX_TRIANGLES = (1 << 31) - 1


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
        self.lights = np.array(rows) if rows else np.zeros((0, L_COUNT))
        self.ambient = scene.ambient + sum((l.color for l in scene.lights if isinstance(l, AmbientLight)),
                                           np.zeros(4))
        self.ambient[3] = scene.ambient[3]
        self.instances = [(node.mesh, world, oid) for node, world, oid in scene.instances()]
        # each instance's object slot in the G-buffer and the material table
        self.slots = {id(item): k + 1 for k, item in enumerate(self.instances)}
        self.object_ids = np.array([0] + [oid for _, _, oid in self.instances], np.int32)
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
        :func:`softgl.scene.render.sorted_triangles` orders far to near)."""
        solid = [i for i in self.instances if not i[0].material.blended]
        return solid + [i for i in self.instances if i[0].material.blended]

    def shaded(self, item):
        """Whether the deferred stage shades this instance's pixels (not a GLSL material's:
        its fragment shader does)."""
        material = item[0].material
        return item[0].mode == "triangles" and not material.programmed and relit(material, self.scene) and \
            not through_core_phong(material, self.scene)

    def geometry(self, world, material):
        return Geometry(eye_from_object=self.eye_from_world @ world, clip_from_eye=self.clip_from_eye,
                        viewport=(0, 0, self.width, self.height), normalize=True,
                        cull=0 if material.double_sided else CULL_BACK)

    def raster(self, material, unlit=False):
        """The GL state of a mesh's draw; ``unlit``: what the deferred stage shades (its fog,
        blending and separate specular are that stage's)."""
        fog = None if unlit else self.scene.fog
        blended = material.blended and not unlit
        return cs.RasterState(
            clip_rect=(0, 0, self.width, self.height), depth_test=True, depth_write=not blended,
            flat=material.shading == "flat",
            two_sided=material.double_sided and material.lit and not unlit,
            separate_specular=_separate_specular(material) and not unlit,
            fog=FOG[fog.mode] if fog is not None else cs.FOG_OFF,
            fog_color=tuple(fog.color) if fog else (0.0, 0.0, 0.0, 0.0),
            fog_start=fog.start if fog else 0.0, fog_end=fog.end if fog else 1.0,
            fog_density=fog.density if fog else 1.0,
            blend=blended, **OVER,
            alpha_test=material.alpha_mode == "mask", alpha_func=cs.GEQUAL, alpha_ref=material.alpha_cutoff)

    def draw(self, fb, gbuffer, item, triangles=None, shaded=None, blending=True):
        """Draw an instance (or only ``triangles``, indices into its triangles, in that order)
        into ``fb`` and ``gbuffer``: lit by GL (per vertex, or GL_PHONG_WIN for Phong shading)
        or, when the deferred stage shades it (``shaded``, default :meth:`shaded`), its
        G-buffer record alone (with its colour, for a masked material's alpha test).
        ``blending`` False draws a blended material as an opaque one."""
        mesh, world, _ = item
        if mesh.primitive_count == 0:
            return
        material = mesh.material
        shaded = self.shaded(item) if shaded is None else shaded
        raster = self.raster(material, unlit=shaded)
        if not blending:
            raster.blend, raster.depth_write = False, True
        raster.gbuffer = cs.GB_WITH_COLOR if raster.alpha_test or raster.blend or not shaded else cs.GB_ONLY
        raster.object_id = self.slots[id(item)]
        units, coords = _texture_units(mesh, material, alpha_only=shaded)
        lighting = Lighting(enabled=material.lit and not shaded, lights=self.lights,
                            materials=material.gl_rows()[None], scene_ambient=tuple(self.ambient),
                            local_viewer=self.scene.local_viewer, two_sided=material.double_sided,
                            separate_specular=_separate_specular(material),
                            color_material=CM_AMBIENT_AND_DIFFUSE if mesh.colors is not None else CM_OFF)
        raster.phong = material.shading == "phong" and not shaded
        colors = _base_colors(mesh, material)
        geometry = self.geometry(world, material)
        if mesh.mode == "points":
            for size, points in point_groups(mesh, self.pixel_scale):
                call = DrawCall(mode=POINTS, positions=mesh.positions, normals=mesh.normals, colors=colors,
                                material_index=np.zeros(len(mesh.positions), np.int32), elements=points,
                                texcoords=list(coords))
                raster.point_size = size
                draw(fb, call, geometry, lighting, raster, units, gbuffer)
            return
        indices = mesh.indices if triangles is None else mesh.indices[triangles]
        call = DrawCall(mode=TRIANGLES, positions=mesh.positions, normals=mesh.normals, colors=colors,
                        material_index=np.zeros(len(mesh.positions), np.int32), elements=indices.ravel(),
                        texcoords=coords, attributes=_attributes(mesh) if shaded else None)
        if shaded and material.shading == "flat":
            call = _faceted(call, indices)
        if material.programmed and raster.gbuffer != cs.GB_ONLY:
            self._draw_with_shader(fb, gbuffer, call, geometry, raster, lighting, units, world, mesh)
            return
        draw(fb, call, geometry, lighting, raster, units, gbuffer)

    def _draw_with_shader(self, fb, gbuffer, call, geometry, raster, lighting, units, world, mesh):
        """A GLSL material's draw: its visible points into the G-buffer first (the outputs read
        them), against a copy of the depth buffer, then its program's colours into ``fb``."""
        from ..core.framebuffer import Framebuffer
        from ..core.texture import pack_units
        from . import programs
        record = Framebuffer(fb.width, fb.height)
        record.depth[...] = fb.depth
        gb_raster = dataclasses.replace(raster, gbuffer=cs.GB_ONLY, blend=False, depth_write=True)
        draw(record, call, geometry, dataclasses.replace(lighting, enabled=False), gb_raster, units, gbuffer)
        # the shader reads the mesh's own texture coordinates (gl_MultiTexCoord0), textured or not
        if mesh.texcoords is not None:
            call = dataclasses.replace(call, texcoords=[_texcoords4(mesh)])
        programs.draw(fb, call, geometry, raster, self, world, mesh.material, pack_units(list(units))[:4])


def _faceted(call, indices):
    """A draw whose triangles each carry their provoking (last) vertex's normal at every
    corner: flat shading for the deferred stage, which lights the normals it interpolates
    (GL's flat shading of a per-vertex colour does the same with the colour)."""
    tri = np.asarray(indices).reshape(-1, 3)
    corners = tri.ravel()

    def split(a):
        return a if a is None or len(a) != len(call.positions) else a[corners]
    return dataclasses.replace(
        call, positions=call.positions[corners], normals=np.repeat(call.normals[tri[:, 2]], 3, axis=0),
        colors=split(call.colors), material_index=np.zeros(len(corners), np.int32),
        elements=np.arange(len(corners), dtype=call.elements.dtype),
        texcoords=[split(c) for c in call.texcoords], attributes=split(call.attributes))


def _separate_specular(material):
    """Highlights are added after the texture, so a textured surface's keep the light's colour."""
    return material.lit and material.diffuse_texture is not None


def _texcoords4(mesh):
    tc = np.zeros((len(mesh.positions), 4))
    tc[:, :2] = mesh.texcoords
    tc[:, 3] = 1.0
    return tc


def _texture_units(mesh, material, alpha_only=False):
    """Unit 0 the diffuse texture, unit 1 the alpha map (a GL_ALPHA texture, MODULATE); with
    ``alpha_only``, only for a masked material, whose alpha test needs them."""
    if mesh.texcoords is None or (alpha_only and material.alpha_mode != "mask"):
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


def _attributes(mesh):
    """``(N, 6)``: texture coordinates and tangent (xyz, handedness) per vertex, the deferred
    stage's (zero where the mesh has none)."""
    out = np.zeros((len(mesh.positions), 6))
    if mesh.texcoords is not None:
        out[:, :2] = mesh.texcoords
        m = mesh.material
        if m.normal_texture is not None or m.bump_texture is not None:
            out[:, 2:6] = mesh.tangents if mesh.tangents is not None else vertex_tangents(mesh)
    return out


def vertex_tangents(mesh):
    """``(N, 4)`` tangents from the texture coordinates (the direction of increasing s on each
    triangle, summed at its corners) and the handedness of (n, t, direction of t)."""
    p, uv = mesh.positions[mesh.indices], mesh.texcoords[mesh.indices]
    e1, e2 = p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]
    d1, d2 = uv[:, 1] - uv[:, 0], uv[:, 2] - uv[:, 0]
    det = d1[:, 0] * d2[:, 1] - d2[:, 0] * d1[:, 1]
    det = np.where(np.abs(det) < 1e-20, 1e-20, det)
    t = (e1 * d2[:, 1:2] - e2 * d1[:, 1:2]) / det[:, None]
    b = (e2 * d1[:, 0:1] - e1 * d2[:, 0:1]) / det[:, None]
    n = len(mesh.positions)
    tangent, bitangent = np.zeros((n, 3)), np.zeros((n, 3))
    for k in range(3):
        np.add.at(tangent, mesh.indices[:, k], t)
        np.add.at(bitangent, mesh.indices[:, k], b)
    normals = mesh.normals / np.maximum(np.linalg.norm(mesh.normals, axis=1, keepdims=True), 1e-20)
    tangent -= normals * np.einsum("ij,ij->i", normals, tangent)[:, None]
    tangent /= np.maximum(np.linalg.norm(tangent, axis=1, keepdims=True), 1e-20)
    sign = np.sign(np.einsum("ij,ij->i", np.cross(normals, tangent), bitangent))
    return np.concatenate([tangent, np.where(sign == 0, 1.0, sign)[:, None]], 1)


def point_groups(mesh, pixel_scale=1):
    """A point mesh's points by size: ``[(size in frame pixels, point indices (P,) int32)]``,
    one draw call each (GL's point size is one per draw)."""
    n = len(mesh.positions)
    if np.ndim(mesh.point_size) == 0:
        return [(mesh.point_size * pixel_scale, np.arange(n, dtype=np.int32))]
    sizes = np.maximum(1.0, np.floor(mesh.point_size * pixel_scale + 0.5))
    return [(float(s), np.flatnonzero(sizes == s).astype(np.int32)) for s in np.unique(sizes)]
