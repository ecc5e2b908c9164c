"""The per-pixel path of :func:`softgl.render`: materials with a shading model (or Phong
shading) and every material under a shadow-casting light are lit at each pixel.

1. The core draws the opaque meshes as usual (coverage and depth).
2. The triangle-id pass (:func:`softgl.scene.render.triangle_buffer`) gives each pixel's
   triangle; its perspective-correct barycentrics give the eye-space point, the
   interpolated normal, texture coordinates and tangent (a G-buffer of covered pixels).
3. Textures are sampled there (trilinear, LOD from screen-space differences); normal maps
   (tangent space) and bump maps (height differences) bend the normal.
4. :func:`softgl.core.deferred.shade_pixels` lights each point with the material's model;
   shadow maps (:mod:`.shadows`) scale each light; GL's fog follows; the colour replaces
   the core's.
5. Blended meshes are then drawn over, through the core.
"""
import numpy as np

from ..core import brdf
from ..core.deferred import shade_pixels
from . import _kernels, shadows, texture_lookup

MODEL_IDS = {name: k for k, name in enumerate(brdf.MODEL_NAMES)}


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
            or scene.ambient_occlusion is not None or scene.tone_mapping != "clamp" or scene.srgb)


TONE_MAPPINGS = ("clamp", "reinhard", "aces")


def tone_map(scene, colour):
    """Linear radiance to display values: exposure, the tone curve, then sRGB encoding if asked."""
    from .environment import linear_to_srgb
    c = colour * scene.exposure
    if scene.tone_mapping == "reinhard":
        c = c / (1.0 + c)
    elif scene.tone_mapping == "aces":          # Narkowicz's fit of the ACES filmic curve
        c = np.clip((c * (2.51 * c + 0.03)) / (c * (2.43 * c + 0.59) + 0.14), 0.0, 1.0)
    return linear_to_srgb(c) if scene.srgb else np.clip(c, 0.0, 1.0)


def _background(fb, frame, key):
    """Where nothing opaque is drawn, the environment seen along each pixel's view ray."""
    env = frame.scene.environment
    if env is None or not env.background:
        return
    H, W = key.shape
    ys, xs = np.nonzero(key == 0)
    if len(ys) == 0:
        return
    ndc = np.stack([(xs + 0.5) / W * 2 - 1, 1 - (ys + 0.5) / H * 2, np.ones(len(xs)), np.ones(len(xs))], 1)
    eye = ndc @ np.linalg.inv(frame.clip_from_eye).T
    d = eye[:, :3] / eye[:, 3:4]                # on the far plane: the ray from the eye
    if frame.parallel:
        d = np.tile([0.0, 0.0, -1.0], (len(xs), 1))
    world_from_eye = np.linalg.inv(frame.eye_from_world)
    colour = tone_map(frame.scene, env.sample(d @ world_from_eye[:3, :3].T))
    fb.color[H - 1 - ys, xs, :3] = np.rint(colour * 255).astype(np.uint8)
    fb.color[H - 1 - ys, xs, 3] = 255


def _fog(scene, colour, z_eye):
    fog = scene.fog
    if fog is None:
        return colour
    from .render import FOG
    return _kernels.apply_fog(colour, z_eye, FOG[fog.mode], fog.start, fog.end, fog.density, fog.color)


def _tangent_frames(mesh, corners, b, n):
    """Per pixel, a tangent and bitangent for ``n`` (given tangents, or from texture coordinates)."""
    if mesh.tangents is not None:
        t = (b[..., None] * mesh.tangents[corners][..., :3]).sum(1)
        sign = np.sign(mesh.tangents[corners][:, 0, 3])
    else:
        p, uv = mesh.positions[corners], mesh.texcoords[corners]
        e1, e2 = p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]
        d1, d2 = uv[:, 1] - uv[:, 0], uv[:, 2] - uv[:, 0]
        det = d1[:, 0] * d2[:, 1] - d2[:, 0] * d1[:, 1]
        det = np.where(np.abs(det) < 1e-20, 1e-20, det)
        t = (e1 * d2[:, 1:2] - e2 * d1[:, 1:2]) / det[:, None]
        bt = (e2 * d1[:, 0:1] - e1 * d2[:, 0:1]) / det[:, None]
        sign = np.sign(np.einsum("ij,ij->i", np.cross(n, t), bt))
    t = t - n * np.einsum("ij,ij->i", n, t)[:, None]
    t /= np.maximum(np.linalg.norm(t, axis=1, keepdims=True), 1e-20)
    bitangent = np.cross(n, t) * np.where(sign == 0, 1.0, sign)[:, None]
    return t, bitangent


def relit(material, scene):
    """Whether the per-pixel path lights this material."""
    return material.lit and (material.per_pixel or needs_per_pixel(scene))


def _bent_normals(m, mesh, corners, b, n, n_obj, eye_from_object, uv, lookup):
    """The eye-space normals ``n`` bent by the material's normal map (tangent space) or bump
    map (the height image's differences along s and t, ``bump_scale`` high)."""
    t, bt = _tangent_frames(mesh, corners, b, n_obj / np.maximum(np.linalg.norm(n_obj, axis=1, keepdims=True), 1e-20))
    t, bt = t @ eye_from_object[:3, :3].T, bt @ eye_from_object[:3, :3].T
    t /= np.maximum(np.linalg.norm(t, axis=1, keepdims=True), 1e-20)
    bt /= np.maximum(np.linalg.norm(bt, axis=1, keepdims=True), 1e-20)
    if m.normal_texture is not None:
        tn = lookup(m.normal_texture)[:, :3] * 2 - 1
        tn[:, :2] *= m.normal_scale
        bent = t * tn[:, 0:1] + bt * tn[:, 1:2] + n * tn[:, 2:3]
    else:
        tex = m.bump_texture
        w_t, h_t = tex.size
        du, dv = np.array([1.0 / w_t, 0.0]), np.array([0.0, 1.0 / h_t])

        def height(st):
            return texture_lookup.sample(tex, st)[:, :3].mean(1)
        h0 = height(uv)
        dhdu, dhdv = (height(uv + du) - h0) * w_t, (height(uv + dv) - h0) * h_t
        bent = n - (m.bump_scale * BUMP_HEIGHT) * (dhdu[:, None] * t + dhdv[:, None] * bt)
    return bent / np.maximum(np.linalg.norm(bent, axis=1, keepdims=True), 1e-20)


BUMP_HEIGHT = 0.02     # a bump map's full range (0 to 1) is this high, in texture-space units, at bump_scale 1


def shade(fb, frame, instances, settings, casters=None, blend=False):
    """Relight, per pixel, the pixels of the ``instances`` (the opaque ones, as drawn into
    ``fb``) whose material :func:`relit` selects.

    With ``blend``, the instances are a run of blended triangles: their nearest fragments in
    front of the depth buffer are shaded and blended over ``fb`` (GL's SRC_ALPHA,
    ONE_MINUS_SRC_ALPHA); ``casters`` (default the instances) cast the shadows.
    """
    from .render import triangle_buffer
    from .result import _frame_arrays
    H, W = frame.height, frame.width
    key = triangle_buffer(frame, instances, depth=fb.depth if blend else None)
    firsts = np.cumsum([0] + [m.primitive_count for m, _, _ in instances])
    if not blend:
        _background(fb, frame, key)
    ys, xs = np.nonzero(key)
    tri = key[ys, xs] - 1
    chosen = np.array([relit(m.material, frame.scene) and m.mode == "triangles" for m, _, _ in instances])
    owner = np.searchsorted(firsts, tri, side="right") - 1          # each pixel's instance
    keep = chosen[owner]
    ys, xs, tri, owner = ys[keep], xs[keep], tri[keep], owner[keep]
    if len(ys) == 0:
        return
    p_clip, _, _, tris, _, _ = _frame_arrays(frame, instances)
    b = _kernels.pixel_barycentrics(xs, ys, tri, W, H, p_clip, tris)
    lights = [l for l in frame.light_objects]
    views = frame.shadow_maps(casters if casters is not None else instances, settings)
    materials, rows = {}, []
    P = len(ys)
    p_eye = np.empty((P, 3))
    n_eye = np.empty((P, 3))
    base = np.empty((P, 3))
    alpha = np.ones(P)
    ambient = np.empty((P, 3))
    emission = np.empty((P, 3))
    mat_idx = np.empty(P, np.int32)
    rough_metal = np.empty((P, 2))
    occlusion_map = np.ones(P)
    # the pixels of each instance, as runs of one sort rather than a mask per instance
    by_owner = np.argsort(owner, kind="stable")
    bounds = np.searchsorted(owner[by_owner], np.arange(len(instances) + 1))
    for k, (mesh, world, _) in enumerate(instances):
        sel = by_owner[bounds[k]:bounds[k + 1]]
        if len(sel) == 0 or not chosen[k]:
            continue
        m = mesh.material
        if id(m) not in materials:
            materials[id(m)] = len(rows)
            rows.append(material_params(m))
        mat_idx[sel] = materials[id(m)]
        corners = mesh.indices[tri[sel] - firsts[k]]
        bw = b[sel]
        eye_from_object = frame.eye_from_world @ world
        pe = _kernels.interpolate(bw, corners, mesh.positions) @ eye_from_object[:3, :3].T + eye_from_object[:3, 3]
        normal_matrix = np.linalg.inv(eye_from_object[:3, :3]).T
        n_obj = _kernels.interpolate(bw, corners, mesh.normals)
        n = n_obj @ normal_matrix.T
        n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-20)
        if m.double_sided:      # the face towards the eye (along the view axis for a parallel projection)
            facing = n[:, 2] if frame.parallel else -np.einsum("ij,ij->i", n, pe)
            n[facing < 0] *= -1
        colour = _kernels.interpolate(bw, corners, mesh.colors) if mesh.colors is not None else \
            np.broadcast_to(m.diffuse, (len(sel), 4))
        colour = np.array(colour)
        amb = np.broadcast_to(m.ambient[:3] if mesh.colors is None else colour[:, :3], (len(sel), 3)).copy()
        emit = np.broadcast_to(m.emission[:3], (len(sel), 3)).copy()
        rm = np.tile([0.5 if m.roughness is None else m.roughness, 0.0 if m.metallic is None else m.metallic],
                     (len(sel), 1))
        if mesh.texcoords is not None:
            uv = _kernels.interpolate(bw, corners, mesh.texcoords)
            derivatives = texture_lookup.screen_derivatives(uv, ys[sel], xs[sel])

            def lookup(tex):
                return texture_lookup.sample(tex, uv, derivatives)
            if m.diffuse_texture is not None:
                texel = lookup(m.diffuse_texture)
                colour = colour * texel
                amb = amb * texel[:, :3]
            if m.emission_texture is not None:
                emit = emit * lookup(m.emission_texture)[:, :3]
            if m.alpha_texture is not None:                    # as the core's GL_ALPHA unit: luminance or alpha
                a_map = lookup(m.alpha_texture)
                colour[:, 3] *= a_map[:, 3] if m.alpha_texture.image.shape[2] in (2, 4) else a_map[:, :3].mean(1)
            if m.metallic_roughness_texture is not None:      # glTF: roughness in G, metallic in B
                mr = lookup(m.metallic_roughness_texture)
                rm[:, 0] *= mr[:, 1]
                rm[:, 1] *= mr[:, 2]
            if m.occlusion_texture is not None:               # glTF: occlusion in R
                occlusion_map[sel] = lookup(m.occlusion_texture)[:, 0]
            if m.normal_texture is not None or m.bump_texture is not None:
                n = _bent_normals(m, mesh, corners, bw, n, n_obj, eye_from_object, uv, lookup)
        if m.model in ("gltf_pbr", "cook_torrance", "lambert", "oren_nayar", "minnaert", "wrap", "toon", "gooch"):
            amb = colour[:, :3].copy()          # these reflect ambient light with their base colour
        p_eye[sel], n_eye[sel], base[sel], alpha[sel] = pe, n, colour[:, :3], colour[:, 3] * m.alpha
        ambient[sel], emission[sel], rough_metal[sel] = amb, emit, rm
    world_from_eye = np.linalg.inv(frame.eye_from_world)
    p_world = p_eye @ world_from_eye[:3, :3].T + world_from_eye[:3, 3]
    n_world = n_eye @ world_from_eye[:3, :3].T
    vis = np.ones((len(lights), P), np.float32)
    for k, (light, v) in enumerate(zip(lights, views)):
        if v is not None:
            vis[k] = shadows.visibility(v, light, frame.eye_from_world, p_world, n_world, settings)
    scene = frame.scene
    if scene.ambient_occlusion is not None:
        from .ambient_occlusion import linear_depth, occlusion
        depth_image = linear_depth(fb.depth[::-1], frame.clip_from_eye)
        ao = occlusion(scene.ambient_occlusion, p_eye, n_eye, depth_image, frame.clip_from_eye)
    else:
        ao = np.ones(P)
    ao = ao * occlusion_map
    # the view direction: to the eye for a perspective camera (GL's local viewer), the view
    # axis for a parallel projection or an infinite viewer
    local = scene.local_viewer and not frame.parallel
    colour = shade_pixels(p_eye, n_eye, base, ambient * ao[:, None], emission, rough_metal, mat_idx, np.array(rows),
                          frame.lights, vis, frame.ambient[:3], local)
    if scene.environment is not None:
        v_eye = -p_eye / np.maximum(np.linalg.norm(p_eye, axis=1, keepdims=True), 1e-20) if local else \
            np.tile([0.0, 0.0, 1.0], (P, 1))
        colour = _environment_light(scene.environment, colour, base, n_eye, v_eye, world_from_eye, ao, rough_metal,
                                    [mesh.material for mesh, _, _ in instances], owner)
    colour = _fog(scene, colour, p_eye[:, 2])
    _outline(colour, key, ys, xs, tri, firsts, instances, p_eye)
    rgba = np.concatenate([tone_map(scene, colour), np.clip(alpha, 0, 1)[:, None]], 1)
    if blend:
        dst = fb.color[H - 1 - ys, xs].astype(np.float64) / 255
        a = rgba[:, 3:4]
        rgba = np.concatenate([rgba[:, :3] * a + dst[:, :3] * (1 - a), a + dst[:, 3:4] * (1 - a)], 1)
    fb.color[H - 1 - ys, xs] = np.rint(rgba.astype(np.float32) * np.float32(255)).astype(np.uint8)


def _outline(colour, key, ys, xs, tri, firsts, instances, p_eye):
    """Silhouette outlines of toon materials: pixels at a change of object or a depth jump."""
    H, W = key.shape
    obj = np.zeros((H, W), np.int64)
    inst = np.searchsorted(firsts, tri, side="right")       # 1-based instance index
    obj[ys, xs] = inst
    depth = np.full((H, W), np.inf)
    depth[ys, xs] = -p_eye[:, 2]
    for k, (mesh, _, _) in enumerate(instances):
        m = mesh.material
        if m.model != "toon" or m.outline <= 0:
            continue
        r = int(np.ceil(m.outline))
        sel = inst == k + 1
        edge = np.zeros(int(sel.sum()), bool)
        y, x = ys[sel], xs[sel]
        d = depth[y, x]
        for dy in range(-r, r + 1):
            for dx in range(-r, r + 1):
                if dx * dx + dy * dy > m.outline * m.outline or (dx == 0 and dy == 0):
                    continue
                yy, xx = np.clip(y + dy, 0, H - 1), np.clip(x + dx, 0, W - 1)
                edge |= (obj[yy, xx] != k + 1) | (depth[yy, xx] > d * 1.05 + 0.05)
        idx = np.flatnonzero(sel)[edge]
        colour[idx] = m.outline_color[:3]


PBR_MODELS = ("gltf_pbr", "cook_torrance")
DIFFUSE_IBL_MODELS = ("lambert", "oren_nayar", "minnaert", "wrap", "blinn_phong", "phong")


def _schlick(f0, cos):
    return f0 + (1.0 - f0) * (1.0 - np.clip(cos, 0.0, 1.0))[:, None] ** 5


def _environment_light(env, colour, base, n_eye, v_eye, world_from_eye, ao, rough_metal, materials, inst):
    """Add image-based light, mirror reflection and refraction from the environment."""
    from .environment import env_brdf
    R3 = world_from_eye[:3, :3]
    n = n_eye @ R3.T
    v = v_eye @ R3.T
    n_dot_v = np.clip(np.einsum("ij,ij->i", n, v), 1e-4, 1.0)
    r = 2 * n_dot_v[:, None] * n - v
    out = colour.copy()
    for k, m in enumerate(materials):
        sel = np.flatnonzero(inst == k)
        if len(sel) == 0 or not m.lit:
            continue
        model = m.pixel_model
        b, nn, nv, rr = base[sel], n[sel], n_dot_v[sel], r[sel]
        if model in PBR_MODELS:
            rough = rough_metal[sel, 0].copy()
            if model == "gltf_pbr":
                metallic = rough_metal[sel, 1:2]
                f0 = 0.04 * (1 - metallic) + b * metallic
                c_diff = b * (1 - metallic)
            else:
                f0 = np.broadcast_to(m.specular[:3], b.shape)
                c_diff = (1 - f0) * b
                rough = np.sqrt(rough)                 # Cook-Torrance's roughness is alpha
            diffuse = c_diff * env.irradiance(nn) / np.pi * ao[sel, None]
            specular = env.sample(rr, rough) * env_brdf(f0, rough, nv)
            out[sel] += diffuse + specular
        elif model in DIFFUSE_IBL_MODELS:
            out[sel] += b * env.irradiance(nn) / np.pi * ao[sel, None]
        if m.ior is not None:
            f0 = ((m.ior - 1) / (m.ior + 1)) ** 2
            F = _schlick(np.full((len(sel), 1), f0), nv)
            eta = 1.0 / m.ior                           # from air into the surface
            cos_t2 = 1 - eta * eta * (1 - nv * nv)
            t = -eta * v[sel] + (eta * nv - np.sqrt(np.maximum(cos_t2, 0)))[:, None] * nn
            refracted = np.where((cos_t2 > 0)[:, None], env.sample(t), env.sample(rr))
            out[sel] = F * env.sample(rr) + (1 - F) * b * refracted
        elif m.reflection > 0:
            w = _schlick(np.full((len(sel), 1), m.reflection), nv)
            out[sel] = out[sel] * (1 - w) + w * env.sample(rr)
    return out
