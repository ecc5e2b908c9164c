"""What the core's deferred stage (:mod:`softgl.core.deferred`) needs to shade a frame of the
scene API: a material table row per object, the lights with their shadow maps, the
environment, the packed textures, the camera and the display settings.

The per-pixel path lights materials with a shading model (or Phong shading, or a mirror or
refractive finish) and every lit material when the scene asks for what only it has: shadows,
an environment, ambient occlusion, tone mapping or sRGB output (:func:`relit`).
"""
import numpy as np

from ..core import brdf, deferred as cd, state as cs
from ..core import texture as ct
from ..core.fragment import to_unorm8
from ..core.gbuffer import SRC_ATTRIBUTE, SRC_COLOR, SRC_NORMAL, SRC_POSITION, Channel
from ..core.image_light import NO_ENVIRONMENT, EnvironmentLight
from ..core.lighting import M_COUNT
from ..core.shadow_map import ShadowMaps, no_shadow_maps
from ..core.tone import TONE_NAMES, display, srgb_thresholds
from .environment import dfg_table
from .shadows import NORMAL_OFFSET_TEXELS

MODEL_IDS = {name: k for k, name in enumerate(brdf.MODEL_NAMES)}
PBR_MODELS = ("gltf_pbr", "cook_torrance")
# the models that reflect ambient light with their base colour
BASE_AMBIENT_MODELS = ("gltf_pbr", "cook_torrance", "lambert", "oren_nayar", "minnaert", "wrap", "toon", "gooch")
DIFFUSE_IBL_MODELS = ("lambert", "oren_nayar", "minnaert", "wrap", "blinn_phong", "phong")
FOG = {"linear": cs.FOG_LINEAR, "exp": cs.FOG_EXP, "exp2": cs.FOG_EXP2}

# the G-buffer of a frame with meshes the deferred stage shades, and of one without
SHADED_LAYOUT = (Channel(SRC_POSITION, 3), Channel(SRC_NORMAL, 3), Channel(SRC_COLOR, 4), Channel(SRC_ATTRIBUTE, 6))
SHADED_CHANNELS = cd.Channels(position=0, normal=3, color=6, texcoord=10, tangent=12)
OUTPUT_LAYOUT = (Channel(SRC_POSITION, 3), Channel(SRC_NORMAL, 3))
BUMP_HEIGHT = 0.02     # a bump map's full range (0 to 1) is this high, in texture-space units, at bump_scale 1


def material_params(m):
    """The ``(brdf.P_COUNT,)`` parameter row of a material."""
    p = np.zeros(brdf.P_COUNT)
    p[brdf.P_MODEL] = MODEL_IDS[m.pixel_model]
    p[brdf.P_SPEC_R:brdf.P_SPEC_B + 1] = m.specular[:3]
    p[brdf.P_SHININESS] = m.shininess
    p[brdf.P_ROUGHNESS] = 0.5 if m.roughness is None else m.roughness
    p[brdf.P_METALLIC] = 0.0 if m.metallic is None else m.metallic
    p[brdf.P_SIGMA], p[brdf.P_MINNAERT_K], p[brdf.P_WRAP] = m.sigma, m.minnaert_k, m.wrap
    p[brdf.P_SCATTER_R:brdf.P_SCATTER_B + 1] = m.scatter_color[:3]
    p[brdf.P_BANDS] = m.toon_bands
    p[brdf.P_DISTRIBUTION] = brdf.DIST_GGX if m.distribution == "ggx" else brdf.DIST_BECKMANN
    p[brdf.P_WARM_R:brdf.P_WARM_B + 1] = m.gooch_warm[:3]
    p[brdf.P_COOL_R:brdf.P_COOL_B + 1] = m.gooch_cool[:3]
    p[brdf.P_GOOCH_ALPHA], p[brdf.P_GOOCH_BETA] = m.gooch_alpha, m.gooch_beta
    return p


def needs_per_pixel(scene):
    """Whether the scene asks for what only the per-pixel path has, for every lit material:
    shadows, an environment, ambient occlusion, tone mapping or sRGB output."""
    return (any(getattr(l, "shadows", False) for l in scene.lights) or scene.environment is not None
            or scene.ambient_occlusion is not None or scene.tone_mapping != "clamp" or scene.encodes_srgb())


def relit(material, scene):
    """Whether the deferred stage lights this material."""
    return material.lit and (material.per_pixel or needs_per_pixel(scene))


def gl_equation(material):
    """Whether the material is lit by GL's own equation per pixel (Phong shading of GL's
    material, no shading model)."""
    return material.model is None


def through_core_phong(material, scene):
    """Whether GL's Phong shading (GL_PHONG_WIN in the rasterizer) draws the material with
    nothing left for the deferred stage: the scene API's and the GL facade's pixels are then
    the same function's."""
    return (material.lit and material.shading == "phong" and material.model is None and material.reflection == 0
            and material.ior is None and not needs_per_pixel(scene) and material.normal_texture is None
            and material.bump_texture is None and material.emission_texture is None
            and material.metallic_roughness_texture is None and material.occlusion_texture is None)


class TextureTable:
    """The scene's textures packed once for the deferred stage, a unit each."""

    def __init__(self):
        self.units, self._index = [], {}

    def slot(self, texture, as_alpha=False):
        key = (id(texture), as_alpha)
        if key not in self._index:
            self._index[key] = len(self.units)
            self.units.append(ct.TextureUnit(texture=texture.core_texture(as_alpha)))
        return self._index[key]

    def packed(self):
        texels, levels, ui, uf, _ = ct.pack_units(self.units, max(1, len(self.units)))
        return cd.Textures(texels, levels, ui, uf)


def _texture_slot(row, slot, unit, texture, alpha_channel=False):
    base = cd.MT_TEXTURES + slot * cd.TS_COUNT
    row[base + cd.TS_UNIT] = unit
    row[base + cd.TS_SCALE_S], row[base + cd.TS_SCALE_T] = texture.scale
    row[base + cd.TS_OFFSET_S], row[base + cd.TS_OFFSET_T] = texture.offset
    row[base + cd.TS_ALPHA_CHANNEL] = alpha_channel


def material_row(material, mesh, eye_from_object, textures, shaded):
    """The material table row (``MT_*``) of one mesh's material."""
    m = material
    row = np.zeros(cd.MT_COUNT)
    row[cd.MT_PARAMS:cd.MT_PARAMS + brdf.P_COUNT] = material_params(m)
    for k in range(cd.TEX_COUNT):
        row[cd.MT_TEXTURES + k * cd.TS_COUNT + cd.TS_UNIT] = -1
    flags = cd.MF_SHADED if shaded else 0
    if m.double_sided:
        flags |= cd.MF_DOUBLE_SIDED
    if gl_equation(m):
        flags |= cd.MF_GL_EQUATION
        if m.diffuse_texture is not None:
            flags |= cd.MF_SEPARATE_SPECULAR
    if mesh.colors is not None:
        flags |= cd.MF_VERTEX_COLORS
    if m.pixel_model in BASE_AMBIENT_MODELS:
        flags |= cd.MF_AMBIENT_FROM_BASE
    row[cd.MT_AMBIENT:cd.MT_AMBIENT + 3] = m.ambient[:3]
    row[cd.MT_EMISSION:cd.MT_EMISSION + 3] = m.emission[:3]
    row[cd.MT_ROUGHNESS] = 0.5 if m.roughness is None else m.roughness
    row[cd.MT_METALLIC] = 0.0 if m.metallic is None else m.metallic
    row[cd.MT_IOR] = 0.0 if m.ior is None else m.ior
    row[cd.MT_REFLECTION] = m.reflection
    row[cd.MT_NORMAL_SCALE] = m.normal_scale
    row[cd.MT_BUMP_HEIGHT] = m.bump_scale * BUMP_HEIGHT
    model = m.pixel_model
    row[cd.MT_IBL] = (cd.IBL_GLTF if model == "gltf_pbr" else cd.IBL_COOK_TORRANCE if model == "cook_torrance"
                      else cd.IBL_DIFFUSE if model in DIFFUSE_IBL_MODELS else cd.IBL_NONE)
    row[cd.MT_TANGENT_FROM:cd.MT_TANGENT_FROM + 9] = np.asarray(eye_from_object)[:3, :3].ravel()
    if mesh.texcoords is not None and shaded:
        for slot, tex in ((cd.TEX_BASE, m.diffuse_texture), (cd.TEX_EMISSION, m.emission_texture),
                          (cd.TEX_METALLIC_ROUGHNESS, m.metallic_roughness_texture),
                          (cd.TEX_OCCLUSION, m.occlusion_texture), (cd.TEX_NORMAL, m.normal_texture),
                          (cd.TEX_BUMP, m.bump_texture)):
            if tex is not None:
                _texture_slot(row, slot, textures.slot(tex), tex)
        if m.alpha_texture is not None:
            _texture_slot(row, cd.TEX_ALPHA, textures.slot(m.alpha_texture), m.alpha_texture,
                          m.alpha_texture.image.shape[2] in (2, 4))
        if m.bump_texture is not None:
            w, h = m.bump_texture.size
            row[cd.MT_BUMP_STEP_S], row[cd.MT_BUMP_STEP_T] = 1.0 / w, 1.0 / h
    if any(row[cd.MT_TEXTURES + k * cd.TS_COUNT + cd.TS_UNIT] >= 0 for k in range(cd.TEX_COUNT)):
        flags |= cd.MF_TEXTURED
    row[cd.MT_FLAGS] = flags
    return row


def gl_rows(material):
    return material.gl_rows() if material.lit else np.zeros((2, M_COUNT))


def shadow_maps(frame, casters, settings):
    """The frame's lights' shadow maps as one :class:`softgl.core.shadow_map.ShadowMaps`."""
    lights = frame.light_objects
    views = frame.shadow_maps(casters, settings)
    if not any(v for v in views):
        return no_shadow_maps(len(lights))
    depth, mats, texel, persp = [], [], [], []
    first, count, origin = np.zeros(len(lights), np.int64), np.zeros(len(lights), np.int64), np.zeros((len(lights), 3))
    for k, (light, vs) in enumerate(zip(lights, views)):
        if not vs:
            continue
        first[k], count[k] = len(depth), len(vs)
        for v in vs:
            depth.append(v.depth)
            mats.append(v.clip_from_world)
            texel.append(v.texel)
            persp.append(v.perspective)
        if len(vs) == 6:
            world_from = light._world_from(frame.eye_from_world)
            origin[k] = (world_from @ np.append(light.position, 1.0))[:3]
    return ShadowMaps(np.ascontiguousarray(np.stack(depth), np.float32), np.stack(mats).astype(np.float64),
                      np.array(texel, np.float64), np.array(persp, np.int64), first, count, origin,
                      float(settings.bias), int(settings.pcf), float(NORMAL_OFFSET_TEXELS))


def environment_light(env):
    """The scene's :class:`Environment` packed (cached on it)."""
    if env is None:
        return NO_ENVIRONMENT
    packed = getattr(env, "_packed", None)
    if packed is None:
        levels = list(env.prefiltered()) + [env.radiance]
        rows, texels, first = [], [], 0
        for img in levels:
            h, w = img.shape[:2]
            rows.append((first, w, h))
            texels.append(img.reshape(-1, 3))
            first += w * h
        A, B = dfg_table()
        packed = EnvironmentLight(np.ascontiguousarray(np.concatenate(texels), np.float64),
                                  np.array(rows, np.int64), np.ascontiguousarray(env.irradiance_sh(), np.float64),
                                  np.ascontiguousarray(np.stack([A, B]), np.float64))
        env._packed = packed
    return packed


def occlusion(settings):
    if settings is None:
        return cd.NO_OCCLUSION
    rng = np.random.default_rng(1)
    k = settings.samples
    dirs = rng.normal(size=(k, 3))
    dirs /= np.linalg.norm(dirs, axis=1, keepdims=True)
    scales = (0.1 + 0.9 * ((np.arange(k) + 1) / k) ** 2) * settings.radius
    return cd.NO_OCCLUSION._replace(dirs=dirs, lengths=scales, radius=float(settings.radius),
                                    strength=float(settings.strength))


# blended materials are drawn "over": GL's SRC_ALPHA, ONE_MINUS_SRC_ALPHA, alpha accumulating
OVER = dict(blend_src_rgb=cs.BF_SRC_ALPHA, blend_dst_rgb=cs.BF_ONE_MINUS_SRC_ALPHA, blend_src_alpha=cs.BF_ONE,
            blend_dst_alpha=cs.BF_ONE_MINUS_SRC_ALPHA)
BLEND_OVER = cs.RasterState(blend=True, **OVER).pack()


def finish(scene, blending=False):
    fog = scene.fog
    return cd.Finish(FOG[fog.mode] if fog is not None else cs.FOG_OFF, fog.start if fog else 0.0,
                     fog.end if fog else 1.0, fog.density if fog else 1.0,
                     np.asarray(fog.color if fog else (0.0, 0.0, 0.0, 0.0), np.float64)[:3],
                     float(scene.exposure), TONE_NAMES.index(scene.tone_mapping), bool(scene.encodes_srgb()),
                     scene.environment is not None and scene.environment.background and not blending,
                     BLEND_OVER[0], BLEND_OVER[1], blending, srgb_thresholds())


def view(frame):
    return cd.View(np.ascontiguousarray(frame.clip_from_eye, np.float64),
                   np.ascontiguousarray(np.linalg.inv(frame.clip_from_eye), np.float64),
                   np.ascontiguousarray(np.linalg.inv(frame.eye_from_world), np.float64),
                   bool(frame.parallel), bool(frame.scene.local_viewer))


class Stage:
    """The deferred stage of one frame: its tables packed once, for the opaque pixels and each
    run of blended ones. ``casters`` cast the shadows (the frame's opaque meshes)."""

    def __init__(self, frame, casters):
        scene = frame.scene
        self.frame, self.channels = frame, SHADED_CHANNELS
        textures = TextureTable()
        n = len(frame.instances) + 1
        self.materials = np.zeros((n, cd.MT_COUNT))
        self.gl_materials = np.zeros((n, 2, M_COUNT))
        for item in frame.instances:
            mesh, world, _ = item
            k = frame.slots[id(item)]
            shaded = frame.shaded(item)
            self.materials[k] = material_row(mesh.material, mesh, frame.eye_from_world @ world, textures, shaded)
            self.gl_materials[k] = gl_rows(mesh.material)
        self.textures = textures.packed()
        maps = shadow_maps(frame, casters, scene.shadow_settings)
        self.lights = cd.Lights(np.ascontiguousarray(frame.lights, np.float64),
                                np.asarray(frame.ambient[:3], np.float64), maps)
        self.environment = environment_light(scene.environment)
        self.view = view(frame)
        self.occlusion = occlusion(scene.ambient_occlusion)

    def resolve(self, fb, gbuffer, blending=False):
        """Shade ``gbuffer``'s pixels into ``fb`` (blended over it with ``blending``)."""
        cd.resolve(fb, gbuffer, self.channels, self.materials, self.gl_materials, self.lights, self.environment,
                   self.textures, self.view, self.occlusion, finish(self.frame.scene, blending))
        if any(item[0].material.model == "toon" and item[0].material.outline > 0 for item in self.frame.instances):
            outline(fb, gbuffer, self.frame)


def outline(fb, gbuffer, frame):
    """Silhouette outlines of toon materials: pixels at a change of object or a depth jump."""
    ids = gbuffer.ids[..., 0]
    H, W = ids.shape
    depth = np.where(ids > 0, -gbuffer.attrs[..., 2], np.inf)
    for item in frame.instances:
        m = item[0].material
        if m.model != "toon" or m.outline <= 0:
            continue
        k = frame.slots[id(item)]
        y, x = np.nonzero(ids == k)
        if len(y) == 0:
            continue
        r = int(np.ceil(m.outline))
        d = depth[y, x]
        edge = np.zeros(len(y), bool)
        for dy in range(-r, r + 1):
            for dx in range(-r, r + 1):
                if dx * dx + dy * dy > m.outline * m.outline or (dx == 0 and dy == 0):
                    continue
                yy, xx = np.clip(y + dy, 0, H - 1), np.clip(x + dx, 0, W - 1)
                edge |= (ids[yy, xx] != k) | (depth[yy, xx] > d * 1.05 + 0.05)
        rgb = np.array([display_value(c, frame.scene) for c in m.outline_color[:3]])
        fb.color[y[edge], x[edge], :3] = rgb


def display_value(c, scene):
    """One linear channel value as the deferred stage stores it (8-bit)."""
    return int(to_unorm8(display(float(c), float(scene.exposure), TONE_NAMES.index(scene.tone_mapping),
                                 bool(scene.encodes_srgb()))))
