"""GL's state as a program's built-in uniforms (GLSL 1.20 section 7.5): the matrices and
their inverses and transposes, lights, materials and their products, fog, depth range,
clip and texture-generation planes, written into the program's uniform array at a draw.

Values are rounded to float32, the precision Mesa keeps uniforms in.
"""
import math

import numpy as np

from ..core.lighting import M_AMBIENT, M_DIFFUSE, M_SPECULAR, M_EMISSION, M_SHININESS


def _mat(m):
    """A matrix's components in GLSL's column-major order."""
    return np.asarray(m, np.float64).T.ravel()


def _inverse(m):
    try:
        return np.linalg.inv(m)
    except np.linalg.LinAlgError:
        return np.zeros_like(m)


def _matrices(name, m):
    return {f"{name}": m, f"{name}Inverse": _inverse(m), f"{name}Transpose": m.T,
            f"{name}InverseTranspose": _inverse(m).T}


def _light(light):
    pos = np.asarray(light.position, np.float64)
    direction = pos[:3] / np.linalg.norm(pos[:3]) if np.linalg.norm(pos[:3]) > 0 else pos[:3]
    half = direction + np.array([0.0, 0.0, 1.0])
    norm = np.linalg.norm(half)
    half = half / norm if norm > 0 else half
    cutoff = light.spot_cutoff
    return np.concatenate([light.ambient, light.diffuse, light.specular, pos, half, [0.0], light.spot_direction,
                           [light.spot_exponent, cutoff, math.cos(math.radians(cutoff)) if cutoff != 180.0 else -1.0],
                           light.attenuation])


def state_values(ctx):
    """name -> flat float64 components, for every built-in state uniform."""
    f32 = np.float32
    mv = np.asarray(ctx.modelview, np.float64)
    proj = np.asarray(ctx.projection, np.float64)
    mvp = (proj.astype(f32) @ mv.astype(f32)).astype(np.float64)
    values = {}
    for name, m in (("gl_ModelViewMatrix", mv), ("gl_ProjectionMatrix", proj), ("gl_ModelViewProjectionMatrix", mvp)):
        for k, v in _matrices(name, m).items():
            values[k] = _mat(v)
    tex = [np.asarray(s[-1], np.float64) for s in ctx.texture_stacks]
    for suffix in ("", "Inverse", "Transpose", "InverseTranspose"):
        values[f"gl_TextureMatrix{suffix}"] = np.concatenate(
            [_mat(_matrices("gl_TextureMatrix", m)[f"gl_TextureMatrix{suffix}"]) for m in tex])
    normal = _inverse(mv[:3, :3]).T
    values["gl_NormalMatrix"] = _mat(normal)
    values["gl_NormalScale"] = np.array([1.0 / max(np.linalg.norm(normal[2]), 1e-30)])
    near, far = ctx.depth_range
    values["gl_DepthRange"] = np.array([near, far, far - near])
    values["gl_ClipPlane"] = np.concatenate([np.asarray(p, np.float64) for p in ctx.clip_planes[:6]])
    values["gl_Point"] = np.array([ctx.point_size, ctx.point_size_min, ctx.point_size_max, ctx.point_fade_threshold,
                                   *ctx.point_attenuation])
    materials = []
    for face in (0, 1):
        m = ctx.material[face]
        materials.append(np.concatenate([m[M_EMISSION:M_EMISSION + 4], m[M_AMBIENT:M_AMBIENT + 4],
                                         m[M_DIFFUSE:M_DIFFUSE + 4], m[M_SPECULAR:M_SPECULAR + 4],
                                         [m[M_SHININESS]]]))
    values["gl_FrontMaterial"], values["gl_BackMaterial"] = materials
    values["gl_LightSource"] = np.concatenate([_light(light) for light in ctx.lights])
    ambient = np.asarray(ctx.scene_ambient, np.float64)
    values["gl_LightModel"] = ambient.copy()
    for face, prefix in ((0, "Front"), (1, "Back")):
        m = ctx.material[face]
        scene = m[M_EMISSION:M_EMISSION + 4] + m[M_AMBIENT:M_AMBIENT + 4] * ambient
        scene[3] = m[M_DIFFUSE + 3]
        values[f"gl_{prefix}LightModelProduct"] = scene
        products = []
        for light in ctx.lights:
            products.append(np.concatenate([m[M_AMBIENT:M_AMBIENT + 4] * light.ambient,
                                            m[M_DIFFUSE:M_DIFFUSE + 4] * light.diffuse,
                                            m[M_SPECULAR:M_SPECULAR + 4] * light.specular]))
        values[f"gl_{prefix}LightProduct"] = np.concatenate(products)
    values["gl_TextureEnvColor"] = np.concatenate([np.asarray(u.env.color, np.float64) for u in ctx.units])
    for k, p in enumerate("STRQ"):
        values[f"gl_EyePlane{p}"] = np.concatenate([np.asarray(u.eye_planes[k], np.float64) for u in ctx.units])
        values[f"gl_ObjectPlane{p}"] = np.concatenate([np.asarray(u.object_planes[k], np.float64) for u in ctx.units])
    span = ctx.fog_end - ctx.fog_start
    values["gl_Fog"] = np.array([*ctx.fog_color, ctx.fog_density, ctx.fog_start, ctx.fog_end,
                                 1.0 / span if span != 0 else math.inf])
    return values


def fill(ctx, linked, uniforms):
    """Write the built-in uniforms ``linked`` reads into ``uniforms`` (float32 precision)."""
    if not linked.builtin_uniforms:
        return uniforms
    values = state_values(ctx)
    with np.errstate(over="ignore", invalid="ignore"):
        for name, (t, off) in linked.builtin_uniforms.items():
            v = values[name]
            uniforms[off:off + t.size] = np.asarray(v[:t.size], np.float32)
    return uniforms
