"""The deferred stage: each pixel a G-buffer recorded (:mod:`softgl.core.gbuffer`) shaded
once, after every opaque draw, by its object's shading model.

    colour = emission + ambient ao (a_scene + sum_i att_i spot_i a_i)
           + sum_i att_i spot_i vis_i (d (x) diffuse_i + s (x) specular_i)
           [+ image-based light] -> fog -> exposure, tone curve, sRGB -> blend or store

the sum being :func:`softgl.core.lighting.light_sum`, the vertex stage's (``att`` and
``spot`` GL's), ``(d, s)`` the model's two lobes (:func:`softgl.core.brdf.shade`),
``vis`` the light's shadow-map visibility (:mod:`softgl.core.shadow_map`) and ``ao`` the
screen-space ambient occlusion. A material marked ``MF_GL_EQUATION`` is lit by GL's own
equation (:func:`softgl.core.lighting.light_vertex`, what GL_PHONG_WIN runs per fragment),
its lights' diffuse and specular dimmed by their visibility. Textures are read through the
core's sampler (:mod:`softgl.core.sampling`), their level of detail from the texture
coordinates of the neighbouring pixels of the same object.

Objects are rows of a material table (``MT_*`` slots), indexed by the G-buffer's object id.
"""
from collections import namedtuple
import math

import numpy as np
from numba import njit, prange

from . import brdf
from .fragment import blend, fog_factor, to_unorm8
from .image_light import EnvironmentLight, irradiance, prefiltered, radiance, split_sum
from .lighting import CM_AMBIENT_AND_DIFFUSE, CM_OFF, light_sum, light_vertex
from .sampling import level_of_detail, sample
from .shadow_map import ShadowMaps, visibility
from .texture import Textures
from .tone import display, srgb_byte, tone_curve

# --- the material table ------------------------------------------------------------------
MT_PARAMS = 0                               # the brdf parameter row, brdf.P_COUNT slots
MT_FLAGS = brdf.P_COUNT                     # MF_* bits
MT_AMBIENT = MT_FLAGS + 1                   # RGB
MT_EMISSION = MT_AMBIENT + 3                # RGB
MT_ROUGHNESS, MT_METALLIC, MT_IOR, MT_REFLECTION, MT_NORMAL_SCALE, MT_BUMP_HEIGHT, MT_IBL = range(MT_EMISSION + 3,
                                                                                              MT_EMISSION + 10)
MT_TEXTURES = MT_IBL + 1                    # TEX_COUNT slots of TS_COUNT
# texture slots: which texture plays which part
(TEX_BASE, TEX_EMISSION, TEX_ALPHA, TEX_METALLIC_ROUGHNESS, TEX_OCCLUSION, TEX_NORMAL, TEX_BUMP,
 TEX_COUNT) = range(8)
TS_UNIT, TS_SCALE_S, TS_SCALE_T, TS_OFFSET_S, TS_OFFSET_T, TS_ALPHA_CHANNEL, TS_COUNT = range(7)
MT_TANGENT_FROM = MT_TEXTURES + TEX_COUNT * TS_COUNT     # 3x3: eye from object, for tangents
MT_BUMP_STEP_S, MT_BUMP_STEP_T = MT_TANGENT_FROM + 9, MT_TANGENT_FROM + 10   # one texel of the bump map
MT_COUNT = MT_TANGENT_FROM + 11

# MT_FLAGS bits
MF_SHADED = 1             # the deferred stage shades this object's pixels
MF_DOUBLE_SIDED = 2       # the normal is turned towards the viewer
MF_GL_EQUATION = 4        # GL's lighting equation, not the brdf sum
MF_VERTEX_COLORS = 8      # the recorded colour is the ambient and diffuse reflectance
MF_AMBIENT_FROM_BASE = 16  # the model reflects ambient light with its base colour
MF_SEPARATE_SPECULAR = 32  # GL's equation: specular added after the base texture
MF_TEXTURED = 64          # some texture slot is in use

# MT_IBL: how image-based light reaches the model
IBL_NONE, IBL_GLTF, IBL_COOK_TORRANCE, IBL_DIFFUSE = range(4)

# --- the frame's grouped inputs ------------------------------------------------------------
# where the G-buffer's channels start (-1: absent)
Channels = namedtuple("Channels", "position normal color texcoord tangent")
# the camera: matrices, whether it is a parallel projection, GL's local viewer
View = namedtuple("View", "clip_from_eye eye_from_clip world_from_eye parallel local_viewer")
# the lights (eye space), the scene's ambient light and the shadow maps
Lights = namedtuple("Lights", "rows scene_ambient maps")
# screen-space ambient occlusion: unit sample directions (none: off) and their lengths, radius,
# strength; made by resolve: each direction times its length projected, ((P d)_x, (P d)_y,
# (P d)_w, d_z), and the frame's linear depth (-z_eye, rows bottom first, inf where nothing is)
Occlusion = namedtuple("Occlusion", "dirs lengths radius strength steps depth")
# fog (softgl.core.state FOG_*), display encoding, and what to do with the result
# (srgb_bytes: softgl.core.tone.srgb_thresholds, for an sRGB store without blending)
Finish = namedtuple("Finish", "fog_mode fog_start fog_end fog_density fog_color exposure curve srgb background "
                              "blend_ist blend_fst blending srgb_bytes")

NO_OCCLUSION = Occlusion(np.zeros((0, 3)), np.zeros(0), 1.0, 0.0, np.zeros((0, 4)), np.zeros((1, 1), np.float32))


@njit(cache=True, forceinline=True)
def _normalized(x, y, z):
    n = math.sqrt(x * x + y * y + z * z)
    return (x / n, y / n, z / n) if n > 0.0 else (x, y, z)


@njit(cache=True, forceinline=True)
def _same(ids, x, y, o):
    return 0 <= y < ids.shape[0] and 0 <= x < ids.shape[1] and ids[y, x, 0] == o


@njit(cache=True, forceinline=True)
def _difference(attrs, ids, x, y, dx, dy, o, col, value):
    """The change of channel ``col`` one pixel along (dx, dy): forward where that pixel is the
    object's, else backward, else 0."""
    if _same(ids, x + dx, y + dy, o):
        return attrs[y + dy, x + dx, col] - value
    if _same(ids, x - dx, y - dy, o):
        return value - attrs[y - dy, x - dx, col]
    return 0.0


@njit(cache=True)
def _texel(tex, row, slot, s, t, dsdx, dtdx, dsdy, dtdy):
    """RGBA of the material's texture in ``slot`` at (s, t), through its texture matrix (callers
    pass the slot as np.int64: a bare constant would compile a version per slot)."""
    base = MT_TEXTURES + slot * TS_COUNT
    u = int(row[base + TS_UNIT])
    ks, kt = row[base + TS_SCALE_S], row[base + TS_SCALE_T]
    lod = level_of_detail(tex.levels, dsdx * ks, dtdx * kt, 0.0, dsdy * ks, dtdy * kt, 0.0, u, tex.ui, tex.uf)
    return sample(tex.texels, tex.levels, s * ks + row[base + TS_OFFSET_S], t * kt + row[base + TS_OFFSET_T], 0.0,
                  lod, u, tex.ui, tex.uf)


@njit(cache=True, forceinline=True)
def _has(row, slot):
    return row[MT_TEXTURES + slot * TS_COUNT + TS_UNIT] >= 0.0


# The helpers below run per pixel. They take the arrays they read rather than the frame's
# groups: a compiled call passes every array of a group by value, with its reference count,
# which cost more than the shading itself. _resolve_row takes the groups apart once per row.

@njit(cache=True)
def _occlusion(dirs, steps, depth, radius, strength, P, px, py, pz, nx, ny, nz):
    """The share of SSAO's hemisphere samples around the eye-space point that land in front
    of the depth buffer's surface (or behind it by more than the radius). A sample is the
    point plus a direction (flipped into the normal's side) times its length; its clip
    position is the point's plus the direction's projection (``steps``, made once)."""
    k = dirs.shape[0]
    H, W = depth.shape
    cx0 = P[0, 0] * px + P[0, 1] * py + P[0, 2] * pz + P[0, 3]
    cy0 = P[1, 0] * px + P[1, 1] * py + P[1, 2] * pz + P[1, 3]
    cw0 = P[3, 0] * px + P[3, 1] * py + P[3, 2] * pz + P[3, 3]
    near = 0.02 * radius
    hw, hh = 0.5 * W, 0.5 * H
    hits = 0
    for s in range(k):
        sign = -1.0 if dirs[s, 0] * nx + dirs[s, 1] * ny + dirs[s, 2] * nz < 0.0 else 1.0
        cw = cw0 + sign * steps[s, 2]
        if cw <= 0.0:
            continue
        inv = 1.0 / cw
        x = int((cx0 + sign * steps[s, 0]) * inv * hw + hw)
        y = int((cy0 + sign * steps[s, 1]) * inv * hh + hh)              # rows bottom first, as the depth buffer's
        if x < 0 or x >= W or y < 0 or y >= H:
            continue
        behind = -(pz + sign * steps[s, 3])                                # the sample's -z_eye
        scene = depth[y, x]
        if scene < behind - near and behind - scene < radius:
            hits += 1
    return 1.0 - strength * hits / k


@njit(cache=True)
def _image_light(texels, levels, sh, dfg, row, r, g, b, br, bg, bb, nx, ny, nz, vx, vy, vz, ao, rough, metal):
    """Image-based light added (or, for a reflective or refractive material, mixed in), all in
    world space."""
    kind = int(row[MT_IBL])
    nv = min(max(nx * vx + ny * vy + nz * vz, 1e-4), 1.0)
    rx, ry, rz = 2.0 * nv * nx - vx, 2.0 * nv * ny - vy, 2.0 * nv * nz - vz
    if kind == IBL_GLTF or kind == IBL_COOK_TORRANCE:
        if kind == IBL_GLTF:
            f0r, f0g, f0b = (0.04 * (1 - metal) + br * metal, 0.04 * (1 - metal) + bg * metal,
                             0.04 * (1 - metal) + bb * metal)
            cr, cg, cb = br * (1 - metal), bg * (1 - metal), bb * (1 - metal)
        else:
            f0r, f0g, f0b = row[brdf.P_SPEC_R], row[brdf.P_SPEC_G], row[brdf.P_SPEC_B]
            cr, cg, cb = (1 - f0r) * br, (1 - f0g) * bg, (1 - f0b) * bb
            rough = math.sqrt(rough)                # Cook-Torrance's roughness is alpha
        er, eg, eb = irradiance(sh, nx, ny, nz)
        sr, sg, sb = prefiltered(texels, levels, rx, ry, rz, rough)
        A, B = split_sum(dfg, nv, rough)
        r += cr * er / math.pi * ao + sr * (f0r * A + B)
        g += cg * eg / math.pi * ao + sg * (f0g * A + B)
        b += cb * eb / math.pi * ao + sb * (f0b * A + B)
    elif kind == IBL_DIFFUSE:
        er, eg, eb = irradiance(sh, nx, ny, nz)
        r += br * er / math.pi * ao
        g += bg * eg / math.pi * ao
        b += bb * eb / math.pi * ao
    ior = row[MT_IOR]
    if ior > 0.0:
        F = brdf.schlick(((ior - 1) / (ior + 1)) ** 2, nv)
        eta = 1.0 / ior                              # from air into the surface
        cos_t2 = 1 - eta * eta * (1 - nv * nv)
        mr, mg, mb = radiance(texels, levels, rx, ry, rz)
        if cos_t2 > 0.0:
            k = eta * nv - math.sqrt(cos_t2)
            tr, tg, tb = radiance(texels, levels, -eta * vx + k * nx, -eta * vy + k * ny, -eta * vz + k * nz)
        else:
            tr, tg, tb = mr, mg, mb
        return F * mr + (1 - F) * br * tr, F * mg + (1 - F) * bg * tg, F * mb + (1 - F) * bb * tb
    if row[MT_REFLECTION] > 0.0:
        w = brdf.schlick(row[MT_REFLECTION], nv)
        mr, mg, mb = radiance(texels, levels, rx, ry, rz)
        return r * (1 - w) + w * mr, g * (1 - w) + w * mg, b * (1 - w) + w * mb
    return r, g, b


@njit(cache=True, forceinline=True)
def _store(color, x, y, r, g, b, a, exposure, curve, srgb, srgb_bytes, blending, blend_ist, blend_fst):
    """Fog is done: display-encode and write (or blend over) the pixel. Stored without
    blending, an sRGB channel's byte comes from the table (what ``to_unorm8`` of
    ``srgb_encode`` gives, without its ``pow``)."""
    a = min(max(a, 0.0), 1.0)
    if blending:
        r = display(r, exposure, curve, srgb)
        g = display(g, exposure, curve, srgb)
        b = display(b, exposure, curve, srgb)
        r, g, b, a = blend(r, g, b, a, color[y, x, 0] / 255.0, color[y, x, 1] / 255.0, color[y, x, 2] / 255.0,
                           color[y, x, 3] / 255.0, blend_ist, blend_fst)
    elif srgb:
        color[y, x, 0] = srgb_byte(srgb_bytes, tone_curve(curve, r * exposure))
        color[y, x, 1] = srgb_byte(srgb_bytes, tone_curve(curve, g * exposure))
        color[y, x, 2] = srgb_byte(srgb_bytes, tone_curve(curve, b * exposure))
        color[y, x, 3] = to_unorm8(a)
        return
    else:
        r, g, b = tone_curve(curve, r * exposure), tone_curve(curve, g * exposure), tone_curve(curve, b * exposure)
    color[y, x, 0], color[y, x, 1], color[y, x, 2], color[y, x, 3] = to_unorm8(r), to_unorm8(g), to_unorm8(b), \
        to_unorm8(a)


@njit(cache=True)
def _resolve_background(y, color, ids, texels, levels, view, finish):
    """Row ``y``'s pixels where nothing was drawn: the environment along their view rays."""
    H, W = color.shape[0], color.shape[1]
    m, R = view.eye_from_clip, view.world_from_eye
    ny = (y + 0.5) / H * 2.0 - 1.0
    for x in range(W):
        if ids[y, x, 0] != 0:
            continue
        if view.parallel:
            dx, dy, dz = 0.0, 0.0, -1.0
        else:
            nx = (x + 0.5) / W * 2.0 - 1.0
            # the far plane's point, up to its w: only its direction is read, so only w's sign
            side = 1.0 if m[3, 0] * nx + m[3, 1] * ny + m[3, 2] + m[3, 3] >= 0.0 else -1.0
            dx = side * (m[0, 0] * nx + m[0, 1] * ny + m[0, 2] + m[0, 3])
            dy = side * (m[1, 0] * nx + m[1, 1] * ny + m[1, 2] + m[1, 3])
            dz = side * (m[2, 0] * nx + m[2, 1] * ny + m[2, 2] + m[2, 3])
        r, g, b = radiance(texels, levels, R[0, 0] * dx + R[0, 1] * dy + R[0, 2] * dz,
                           R[1, 0] * dx + R[1, 1] * dy + R[1, 2] * dz, R[2, 0] * dx + R[2, 1] * dy + R[2, 2] * dz)
        _store(color, x, y, r, g, b, 1.0, finish.exposure, finish.curve, finish.srgb, finish.srgb_bytes,
               finish.blending, finish.blend_ist, finish.blend_fst)


@njit(cache=True, parallel=True)
def _resolve(color, attrs, ids, ch, mats, gl_mats, lights, env, tex, view, ao, finish):
    # a parallel loop takes arrays and numbers: the groups are taken apart here and put
    # together again in each row's call
    c0, c1, c2, c3, c4 = ch
    rows, ambient, maps = lights
    s0, s1, s2, s3, s4, s5, s6, s7, s8, s9 = maps
    e0, e1, e2, e3 = env
    t0, t1, t2, t3 = tex
    v0, v1, v2, v3, v4 = view
    o0, o1, o2, o3, o4, o5 = ao
    f0, f1, f2, f3, f4, f5, f6, f7, f8, f9, f10, f11, f12 = finish
    for y in prange(ids.shape[0]):
        _resolve_row(np.int64(y), color, attrs, ids, Channels(c0, c1, c2, c3, c4), mats, gl_mats,
                     Lights(rows, ambient, ShadowMaps(s0, s1, s2, s3, s4, s5, s6, s7, s8, s9)),
                     EnvironmentLight(e0, e1, e2, e3), Textures(t0, t1, t2, t3), View(v0, v1, v2, v3, v4),
                     Occlusion(o0, o1, o2, o3, o4, o5),
                     Finish(f0, f1, f2, f3, f4, f5, f6, f7, f8, f9, f10, f11, f12))


@njit(cache=True)
def _resolve_row(y, color, attrs, ids, ch, mats, gl_mats, lights, env, tex, view, ao, finish):
    """Shade row ``y``."""
    W = ids.shape[1]
    light_rows, scene_ambient, maps = lights.rows, lights.scene_ambient, lights.maps
    n_lights = light_rows.shape[0]
    texels, levels, sh, dfg = env.texels, env.levels, env.sh, env.dfg
    has_env = levels.shape[0] > 0
    if has_env and finish.background:
        _resolve_background(y, color, ids, texels, levels, view, finish)
    R, P = view.world_from_eye, view.clip_from_eye
    parallel, local_viewer = view.parallel, view.local_viewer
    exposure, curve, srgb, srgb_bytes = finish.exposure, finish.curve, finish.srgb, finish.srgb_bytes
    blending, blend_ist, blend_fst = finish.blending, finish.blend_ist, finish.blend_fst
    fog_mode, fog_color = finish.fog_mode, finish.fog_color
    ao_dirs, ao_steps, ao_depth = ao.dirs, ao.steps, ao.depth
    cp, cn, cc, ct, ctan = ch.position, ch.normal, ch.color, ch.texcoord, ch.tangent
    vis = np.ones(max(n_lights, 1))
    colour = np.empty(4)
    last = -1
    row = mats[0]
    for x in range(W):
        o = ids[y, x, 0]
        if o == 0:
            continue
        if o != last:                    # a row view once per run of one object's pixels
            row, last = mats[o], o
        flags = int(row[MT_FLAGS])
        if not flags & MF_SHADED:
            continue
        px, py, pz = np.float64(attrs[y, x, cp]), np.float64(attrs[y, x, cp + 1]), np.float64(attrs[y, x, cp + 2])
        nx, ny, nz = _normalized(np.float64(attrs[y, x, cn]), np.float64(attrs[y, x, cn + 1]),
                                 np.float64(attrs[y, x, cn + 2]))
        back = False
        if flags & MF_DOUBLE_SIDED:     # the face towards the eye (along the view axis, parallel)
            facing = nz if parallel else -(nx * px + ny * py + nz * pz)
            if facing < 0.0:
                nx, ny, nz, back = -nx, -ny, -nz, True
        for k in range(4):
            colour[k] = attrs[y, x, cc + k]
        if flags & MF_VERTEX_COLORS:
            ar, ag, ab = colour[0], colour[1], colour[2]
        else:
            ar, ag, ab = row[MT_AMBIENT], row[MT_AMBIENT + 1], row[MT_AMBIENT + 2]
        er, eg, eb = row[MT_EMISSION], row[MT_EMISSION + 1], row[MT_EMISSION + 2]
        rough, metal = row[MT_ROUGHNESS], row[MT_METALLIC]
        occluded = 1.0
        tr = tg = tb = 1.0             # the base texture, for GL's equation
        if ct >= 0 and flags & MF_TEXTURED:
            s, t = np.float64(attrs[y, x, ct]), np.float64(attrs[y, x, ct + 1])
            dsdx = _difference(attrs, ids, x, y, 1, 0, o, ct, s)
            dtdx = _difference(attrs, ids, x, y, 1, 0, o, ct + 1, t)
            dsdy = _difference(attrs, ids, x, y, 0, 1, o, ct, s)
            dtdy = _difference(attrs, ids, x, y, 0, 1, o, ct + 1, t)
            if _has(row, TEX_BASE):
                tr, tg, tb, ta = _texel(tex, row, np.int64(TEX_BASE), s, t, dsdx, dtdx, dsdy, dtdy)
                if not flags & MF_GL_EQUATION:
                    colour[0], colour[1], colour[2] = colour[0] * tr, colour[1] * tg, colour[2] * tb
                    ar, ag, ab = ar * tr, ag * tg, ab * tb
                colour[3] *= ta
            if _has(row, TEX_EMISSION):
                r, g, b, _ = _texel(tex, row, np.int64(TEX_EMISSION), s, t, dsdx, dtdx, dsdy, dtdy)
                er, eg, eb = er * r, eg * g, eb * b
            if _has(row, TEX_ALPHA):      # as the core's GL_ALPHA unit: its alpha, or luminance
                r, g, b, a = _texel(tex, row, np.int64(TEX_ALPHA), s, t, dsdx, dtdx, dsdy, dtdy)
                alpha_channel = row[MT_TEXTURES + TEX_ALPHA * TS_COUNT + TS_ALPHA_CHANNEL] > 0.0
                colour[3] *= a if alpha_channel else (r + g + b) / 3.0
            if _has(row, TEX_METALLIC_ROUGHNESS):      # glTF: roughness in G, metallic in B
                _, g, b, _ = _texel(tex, row, np.int64(TEX_METALLIC_ROUGHNESS), s, t, dsdx, dtdx, dsdy, dtdy)
                rough, metal = rough * g, metal * b
            if _has(row, TEX_OCCLUSION):               # glTF: occlusion in R
                occluded = _texel(tex, row, np.int64(TEX_OCCLUSION), s, t, dsdx, dtdx, dsdy, dtdy)[0]
            if ctan >= 0 and (_has(row, TEX_NORMAL) or _has(row, TEX_BUMP)):
                nx, ny, nz = _bent_normal(row, tex, attrs[y, x], ch, nx, ny, nz, s, t, dsdx, dtdx, dsdy, dtdy)
        if flags & MF_AMBIENT_FROM_BASE:
            ar, ag, ab = colour[0], colour[1], colour[2]
        # world space, for the shadow maps and the environment
        wx = R[0, 0] * px + R[0, 1] * py + R[0, 2] * pz + R[0, 3]
        wy = R[1, 0] * px + R[1, 1] * py + R[1, 2] * pz + R[1, 3]
        wz = R[2, 0] * px + R[2, 1] * py + R[2, 2] * pz + R[2, 3]
        mx = R[0, 0] * nx + R[0, 1] * ny + R[0, 2] * nz
        my = R[1, 0] * nx + R[1, 1] * ny + R[1, 2] * nz
        mz = R[2, 0] * nx + R[2, 1] * ny + R[2, 2] * nz
        for k in range(n_lights):
            vis[k] = visibility(maps, k, wx, wy, wz, mx, my, mz)
        if ao_dirs.shape[0]:
            occluded *= _occlusion(ao_dirs, ao_steps, ao_depth, ao.radius, ao.strength, P, px, py, pz, nx, ny, nz)
        # towards the viewer: the eye for a perspective camera's local viewer, else the view axis
        if local_viewer and not parallel:
            vx, vy, vz = _normalized(-px, -py, -pz)
        else:
            vx, vy, vz = 0.0, 0.0, 1.0
        if flags & MF_GL_EQUATION:
            cm = CM_AMBIENT_AND_DIFFUSE if flags & MF_VERTEX_COLORS else CM_OFF
            r, g, b, _, sr, sg, sb = light_vertex(px, py, pz, nx, ny, nz, gl_mats, o, 1 if back else 0, colour, cm,
                                                  light_rows, vis, scene_ambient, local_viewer,
                                                  (flags & MF_SEPARATE_SPECULAR) != 0)
            r, g, b = r * tr + sr, g * tg + sg, b * tb + sb
        else:
            ar, ag, ab = ar * occluded, ag * occluded, ab * occluded
            r, g, b, sr, sg, sb = light_sum(brdf.model_lobes, light_rows, vis, row, px, py, pz, nx, ny, nz,
                                            vx, vy, vz, ar, ag, ab, colour[0], colour[1], colour[2], 0.0, 0.0, 0.0,
                                            0.0, rough, metal)       # MT_PARAMS is 0: the row is the brdf's
            r += er + ar * scene_ambient[0] + sr
            g += eg + ag * scene_ambient[1] + sg
            b += eb + ab * scene_ambient[2] + sb
        if has_env and (int(row[MT_IBL]) != IBL_NONE or row[MT_IOR] > 0.0 or row[MT_REFLECTION] > 0.0):
            ux = R[0, 0] * vx + R[0, 1] * vy + R[0, 2] * vz
            uy = R[1, 0] * vx + R[1, 1] * vy + R[1, 2] * vz
            uz = R[2, 0] * vx + R[2, 1] * vy + R[2, 2] * vz
            r, g, b = _image_light(texels, levels, sh, dfg, row, r, g, b, colour[0], colour[1], colour[2],
                                   mx, my, mz, ux, uy, uz, occluded, rough, metal)
        if fog_mode:
            f = fog_factor(fog_mode, abs(pz), finish.fog_start, finish.fog_end, finish.fog_density)
            r, g, b = f * r + (1.0 - f) * fog_color[0], f * g + (1.0 - f) * fog_color[1], f * b + (1.0 - f) * fog_color[2]
        _store(color, x, y, r, g, b, colour[3], exposure, curve, srgb, srgb_bytes, blending, blend_ist, blend_fst)


@njit(cache=True)
def _bent_normal(row, tex, A, ch, nx, ny, nz, s, t, dsdx, dtdx, dsdy, dtdy):
    """The normal bent by the material's normal map (tangent space) or bump map (the height
    image's differences along s and t, ``MT_BUMP_HEIGHT`` high)."""
    M = row[MT_TANGENT_FROM:MT_TANGENT_FROM + 9]
    ox, oy, oz, sign = (np.float64(A[ch.tangent]), np.float64(A[ch.tangent + 1]), np.float64(A[ch.tangent + 2]),
                        np.float64(A[ch.tangent + 3]))
    tx, ty, tz = M[0] * ox + M[1] * oy + M[2] * oz, M[3] * ox + M[4] * oy + M[5] * oz, M[6] * ox + M[7] * oy + M[8] * oz
    d = tx * nx + ty * ny + tz * nz
    tx, ty, tz = _normalized(tx - d * nx, ty - d * ny, tz - d * nz)
    sign = -1.0 if sign < 0.0 else 1.0
    bx, by, bz = (ny * tz - nz * ty) * sign, (nz * tx - nx * tz) * sign, (nx * ty - ny * tx) * sign
    if _has(row, TEX_NORMAL):
        r, g, b, _ = _texel(tex, row, np.int64(TEX_NORMAL), s, t, dsdx, dtdx, dsdy, dtdy)
        k = row[MT_NORMAL_SCALE]
        u, v, w = (2.0 * r - 1.0) * k, (2.0 * g - 1.0) * k, 2.0 * b - 1.0
        return _normalized(tx * u + bx * v + nx * w, ty * u + by * v + ny * w, tz * u + bz * v + nz * w)
    # the height's change along s and t, from the texels a step (one texel of level 0) away
    step_s, step_t = row[MT_BUMP_STEP_S], row[MT_BUMP_STEP_T]
    h0 = _height(tex, row, s, t)
    dh_ds = (_height(tex, row, s + step_s, t) - h0) / step_s
    dh_dt = (_height(tex, row, s, t + step_t) - h0) / step_t
    k = row[MT_BUMP_HEIGHT]
    return _normalized(nx - k * (dh_ds * tx + dh_dt * bx), ny - k * (dh_ds * ty + dh_dt * by),
                       nz - k * (dh_ds * tz + dh_dt * bz))


@njit(cache=True)
def _height(tex, row, s, t):
    """The bump map's height at (s, t): its level 0's mean of R, G and B."""
    base = MT_TEXTURES + TEX_BUMP * TS_COUNT
    u = int(row[base + TS_UNIT])
    lod = level_of_detail(tex.levels, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, u, tex.ui, tex.uf)     # magnified: level 0
    r, g, b, _ = sample(tex.texels, tex.levels, s * row[base + TS_SCALE_S] + row[base + TS_OFFSET_S],
                        t * row[base + TS_SCALE_T] + row[base + TS_OFFSET_T], 0.0, lod, u, tex.ui, tex.uf)
    return (r + g + b) / 3.0


def linear_depth(window_depth, clip_from_eye):
    """``-z_eye`` from window depths in [0, 1] (the default depth range); inf where it is 1."""
    P = clip_from_eye
    ndc = 2.0 * window_depth.astype(np.float64) - 1.0
    with np.errstate(divide="ignore", invalid="ignore"):
        z_eye = (P[2, 3] - ndc * P[3, 3]) / (ndc * P[3, 2] - P[2, 2])
    return np.ascontiguousarray(np.where(window_depth >= 1.0, np.inf, -z_eye), np.float32)


def resolve(fb, gbuffer, channels, materials, gl_materials, lights, environment, textures, view,
            occlusion=NO_OCCLUSION, finish=None):
    """Shade every pixel of ``gbuffer`` whose object's material row has ``MF_SHADED`` into
    ``fb`` (and, with an environment shown as background, the pixels where nothing is).

    Parameters
    ----------
    fb : Framebuffer
        Its colour is written; its depth (after every opaque draw) is what SSAO reads.
    gbuffer : :class:`softgl.core.gbuffer.GBuffer`
    channels : :class:`Channels`
    materials : (objects + 1, MT_COUNT) float64, row 0 unused
    gl_materials : (objects + 1, 2, M_COUNT) float64, GL's rows (front, back)
    lights : :class:`Lights`
    environment : :class:`softgl.core.image_light.EnvironmentLight`
    textures : :class:`Textures`
    view : :class:`View`
    occlusion : :class:`Occlusion`
    finish : :class:`Finish`
    """
    if occlusion.dirs.shape[0]:
        P = view.clip_from_eye
        d = occlusion.dirs * occlusion.lengths[:, None]
        steps = np.ascontiguousarray(np.concatenate([d @ P[[0, 1, 3], :3].T, d[:, 2:3]], 1))
        occlusion = occlusion._replace(steps=steps, depth=linear_depth(fb.depth, P))
    _resolve(fb.color, gbuffer.attrs, gbuffer.ids, channels, np.ascontiguousarray(materials, np.float64),
             np.ascontiguousarray(gl_materials, np.float64), lights, environment, textures, view, occlusion, finish)
