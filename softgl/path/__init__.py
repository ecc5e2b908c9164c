"""Pre-computed rendering: a unidirectional path tracer over the rasterizer's scenes.

``render_path(scene, width, height, spp=64, max_depth=8, seed=0)`` traces ``spp`` paths per
pixel through the scene's triangles, intersected by Intel Embree (``embreex``, the binding
trimesh uses) in large batches, wavefront-style: the ``spp x pixels`` camera rays are cut
into chunks of ``CHUNK_RAYS``, and in each chunk every live path advances one bounce per
step, its rays shaded by Numba kernels and NumPy over the whole chunk. A thread per core
(``softgl.set_num_threads``) traces chunks side by side (NumPy and the kernels release the
GIL).

- **Estimator.** Each bounce samples one light (next-event estimation: an emissive triangle
  chosen by its area times its emitted luminance, or a point, spot or directional light) and
  the surface's BSDF, combined by multiple importance sampling with the power heuristic;
  a path that hits an emitter after a BSDF sample takes the MIS weight of that sample
  against the light sampling that could have made it. Russian roulette from the fifth
  bounce. The random numbers come from one Philox stream per (seed, chunk), and chunks are
  summed in order: the same image every run, on any number of threads.
- **Units: the rasterizer's.** A material's ``emission`` is the radiance an emissive mesh
  gives off (the rasterizer draws it as that colour), its ``diffuse`` the Lambertian albedo.
  A GL light of colour ``C`` gives a surface facing it the irradiance ``pi C`` times GL's
  attenuation (``softgl.core.brdf``'s convention, which makes Lambert's ``b / pi`` reflect
  GL's diffuse term ``b C (n . l)``), so a direct-only path render of a Lambertian scene is
  the rasterizer's per-pixel frame without its ambient term. Ambient light is not traced:
  light bouncing off other surfaces takes its place. A scene with no lights and no emitters is
  lit by the rasterizer's three default lights, as it is when rasterized.

The scene's environment is a light, importance sampled by its image's luminance
(:mod:`softgl.path.environment`) and reached by BSDF samples, the two combined by MIS;
camera rays that miss see it (or the background colour, which lights nothing, where the
environment is not shown as background or there is none). Surfaces take
the material's diffuse colour, or their vertex colours, times the diffuse texture.

Textures are read as the rasterizer reads them (:class:`_Maps`: level 0, its magnification
filter, GL's wrap modes and border colour): the diffuse texture, glTF's metallic-roughness texture (its G and
B scale the roughness and metallic the BSDF takes at each hit) and the emission texture (it
scales ``emission`` wherever the surface is seen or sampled as a light). The occlusion
texture is not: traced light finds its own occlusion. Alpha lets rays through as the
rasterizer lets fragments through (:meth:`Triangles.hits`): a ``mask`` material where its
alpha is under ``alpha_cutoff``, a ``blend`` one with probability 1 - alpha; camera and
shadow rays alike. An unlit material (``lit=False``) gives off its colour, from both faces,
and reflects nothing. A material with a fragment shader or function is traced by its
parameters, with a warning.

Specular surfaces: a material with ``ior`` is smooth glass (the dielectric Fresnel term,
refraction, total internal reflection, its transmission tinted by the diffuse colour); one
with ``reflection`` a mirror coat over its diffuse lobe (Schlick's F with F0 = reflection).
Every other surface reflects by its material's model of :mod:`softgl.core.brdf` (GL's
Blinn-Phong when it names none), evaluated by ``brdf.shade`` itself and importance sampled
(:mod:`softgl.path.bsdf`); the expressive models (toon, Gooch) and wrap lighting are traced
as Lambert, with a warning.

GL's fog (linear, exp, exp2) blends what each camera ray first meets with the fog colour by
its eye-space depth, as the rasterizer blends each fragment; light is not scattered by it.

Normal maps and bump maps bend the shading normal as the rasterizer's per-pixel stage does;
a flat-shaded material (``shading="flat"``) shades each face by the normal of its provoking
vertex (GL's last), as GL's flat shading lights it.

``render_path(..., denoise=True)`` filters the image with Intel Open Image Denoise
(:mod:`softgl.path.denoise`); :class:`Tracer` renders one scene many times (the viewer's
progressive passes).
"""
import concurrent.futures
import contextlib
import math
import threading
import warnings

import numpy as np

from .bsdf import Lobes
from .kernels import emitter_samples, fog_factors, hit_frames, oriented, texels_at

DIFFUSE, MIRROR, GLASS, UNLIT = 0, 1, 2, 3
COVER_MODES = ("opaque", "mask", "blend")     # Material.alpha_mode
COVER_OPAQUE, COVER_MASK, COVER_BLEND = range(3)
MAX_LAYERS = 64          # surfaces a ray passes through by their alpha before the next counts as hit
# a texture role of the tracer: the Material attribute that holds it
MAPS = {"base": "diffuse_texture", "emission": "emission_texture", "metallic_roughness": "metallic_roughness_texture",
        "alpha": "alpha_texture"}
EXPRESSIVE = ("toon", "gooch", "wrap")     # no reflectance to transport light by: traced as Lambert
MAX_DEPTH = 64
MAX_SPP = 1 << 16
CHUNK_RAYS = 1 << 16     # camera rays a thread traces together (a wavefront), and the unit of random streams
EPSILON = 1e-4           # of the scene's size: how far a ray starts from the surface it leaves


def _need_embree():
    try:
        from embreex import rtcore_scene
        from embreex.mesh_construction import TriangleMesh
    except ImportError:
        raise RuntimeError("the path tracer needs Intel Embree's Python binding, a dependency of softgl's: "
                           "pip install 'embreex>=4.3,<5'") from None
    return rtcore_scene, TriangleMesh


class Triangles:
    """A scene's meshes as world-space triangles for ray queries: vertices ``(T, 3, 3)``,
    vertex normals ``(T, 3, 3)``, and per triangle its albedo and emitted radiance."""

    def __init__(self, scene):
        from ..core import brdf
        from ..scene.shading import material_params
        verts, normals, albedo, emission, colors, uvs, kind, param = [], [], [], [], [], [], [], []
        mat, relief, tangents, relief_k, opacity, cover, cutoff, one_sided, flat = [], [], [], [], [], [], [], [], []
        maps = {role: [] for role in MAPS}
        self.textures = _Maps()     # every texture a material holds
        self.params = []            # core.brdf parameter rows, one per material
        self.untraceable = set()    # what is traced otherwise than it is rasterized (see Tracer)
        materials = {}

        self.left_out = 0           # meshes of points: no surface for a ray to meet
        for node, world, _ in scene.instances():
            mesh = node.mesh
            if getattr(mesh, "mode", "triangles") != "triangles":
                self.left_out += 1
                continue
            if len(mesh.indices) == 0:
                continue
            p = mesh.positions @ world[:3, :3].T + world[:3, 3]
            normal_matrix = np.linalg.inv(world[:3, :3]).T
            n = mesh.normals @ normal_matrix.T
            n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-30)
            idx = mesh.indices
            verts.append(p[idx])
            normals.append(n[idx])
            m = mesh.material
            count = len(idx)
            albedo.append(np.tile(np.clip(m.diffuse[:3], 0.0, 1.0), (count, 1)))
            # an unlit material shows its colour: traced, it gives that off and reflects nothing
            glow = m.emission[:3] if m.lit else m.diffuse[:3]
            emission.append(np.tile(np.maximum(glow, 0.0), (count, 1)))
            # vertex colours stand for the diffuse colour, as glColorMaterial has them
            colors.append(mesh.colors[idx] if mesh.colors is not None else np.full((count, 3, 4), np.nan))
            uvs.append(mesh.texcoords[idx] if mesh.texcoords is not None else np.zeros((count, 3, 2)))
            textured = mesh.texcoords is not None
            for role, attr in MAPS.items():
                tex = getattr(m, attr) if textured else None
                unit = -1 if tex is None else self.textures.slot(tex, as_alpha=role == "alpha")
                maps[role].append(np.full(count, unit))
            # the alpha the rasterizer tests (mask) or blends by (blend); opaque ignores it
            opacity.append(np.full(count, float(m.diffuse[3] * m.alpha)))
            cover.append(np.full(count, COVER_MODES.index(m.alpha_mode)))
            one_sided.append(np.full(count, not m.double_sided))
            flat.append(np.full(count, m.shading == "flat"))
            cutoff.append(np.full(count, float(m.alpha_cutoff)))
            # a normal map (tangent space) or else a bump map bends the shading normal, in the
            # frame of the vertex tangents (the mesh's, or made from its texture coordinates)
            bent = None if mesh.texcoords is None else m.normal_texture or m.bump_texture
            if bent is not None:
                from ..scene.frame import vertex_tangents
                from ..scene.shading import BUMP_HEIGHT
                tan = mesh.tangents if mesh.tangents is not None else vertex_tangents(mesh)
                t = tan[:, :3] @ world[:3, :3].T
                tangents.append(np.concatenate([t, np.sign(tan[:, 3:4]) + (tan[:, 3:4] == 0)], 1)[idx])
                normal_map = m.normal_texture is not None
                relief.append(np.full(count, 2 * self.textures.slot(bent) + (0 if normal_map else 1)))
                relief_k.append(np.full(count, m.normal_scale if normal_map else m.bump_scale * BUMP_HEIGHT))
            else:
                tangents.append(np.zeros((count, 3, 4)))
                relief.append(np.full(count, -1))
                relief_k.append(np.zeros(count))
            if id(m) not in materials:
                materials[id(m)] = len(self.params)
                row = material_params(m)
                if m.pixel_model in EXPRESSIVE:
                    self.untraceable.add(f"{m.pixel_model} as Lambert")
                    row[brdf.P_MODEL] = brdf.MODEL_LAMBERT
                if m.fragment_shader is not None or m.fragment_function is not None:
                    self.untraceable.add("a material's fragment shader by the material's own parameters")
                self.params.append(row)
            mat.append(np.full(count, materials[id(m)]))
            # glass (ior), a mirror coat over the diffuse colour (reflection: Schlick's F0), diffuse,
            # or an unlit surface that only gives off its colour
            if not m.lit:
                kind.append(np.full(count, UNLIT)), param.append(np.zeros(count))
            elif m.ior is not None:
                kind.append(np.full(count, GLASS)), param.append(np.full(count, float(m.ior)))
            elif m.reflection > 0:
                kind.append(np.full(count, MIRROR)), param.append(np.full(count, float(m.reflection)))
            else:
                kind.append(np.full(count, DIFFUSE)), param.append(np.zeros(count))
        if not verts:
            count = self.left_out
            points = f" (only {count} mesh{'es' if count > 1 else ''} of points)" if count else ""
            raise ValueError(f"the scene has no triangles to trace{points}")
        self.verts = np.concatenate(verts).astype(np.float64)
        self.normals = np.concatenate(normals)
        self.albedo = np.concatenate(albedo)
        self.emission = np.concatenate(emission)
        self.colors = np.concatenate(colors)
        self.uvs = np.concatenate(uvs)
        self.textures.pack()
        self.maps = {role: np.concatenate(slots) for role, slots in maps.items()}
        self.opacity, self.cover, self.cutoff = np.concatenate(opacity), np.concatenate(cover), np.concatenate(cutoff)
        self.one_sided = np.concatenate(one_sided)
        self.flat = np.concatenate(flat)           # flat shading: the provoking (last) vertex's normal
        self.has_flat = bool(np.any(self.flat))
        self.cover[(self.cover == COVER_BLEND) & (self.opacity >= 1.0) & (self.maps["alpha"] < 0)
                   & (self.maps["base"] < 0) & np.isnan(self.colors[:, 0, 0])] = COVER_OPAQUE
        self.has_cover = bool(np.any(self.cover != COVER_OPAQUE))
        self.relief = np.concatenate(relief)       # 2 x texture + (0 normal map, 1 bump map), or -1
        self.tangents = np.concatenate(tangents)
        self.relief_k = np.concatenate(relief_k)
        self.has_relief = bool(np.any(self.relief >= 0))
        self.kind = np.concatenate(kind)
        self.param = np.concatenate(param)
        self.mat = np.concatenate(mat).astype(np.int64)
        self.params = np.array(self.params, np.float64)
        self.rm = self.params[self.mat][:, [brdf.P_ROUGHNESS, brdf.P_METALLIC]]     # per triangle
        self.has_colors = bool(not np.all(np.isnan(self.colors[:, 0, 0])))
        e1, e2 = self.verts[:, 1] - self.verts[:, 0], self.verts[:, 2] - self.verts[:, 0]
        cross = np.cross(e1, e2)
        self.area = 0.5 * np.linalg.norm(cross, axis=1)
        self.face_normal = cross / np.maximum(2.0 * self.area[:, None], 1e-300)
        lo, hi = self.verts.reshape(-1, 3).min(0), self.verts.reshape(-1, 3).max(0)
        self.size = float(np.linalg.norm(hi - lo)) or 1.0
        # emitters, chosen by area x luminance
        power = self.area * (self.emission @ np.array([0.2126, 0.7152, 0.0722]))
        self.emitters = np.flatnonzero(power > 0)
        self.emitter_cdf = np.cumsum(power[self.emitters])
        self.emitter_total = float(self.emitter_cdf[-1]) if len(self.emitters) else 0.0
        self.emitter_prob = np.zeros(len(self.verts))
        if self.emitter_total > 0:
            self.emitter_prob[self.emitters] = power[self.emitters] / self.emitter_total
        rtcs, TriangleMesh = _need_embree()
        self.rays = 0               # rays traced (first hits and shadow rays), by every thread
        self._count_lock = threading.Lock()
        self._scene = rtcs.EmbreeScene()
        self._mesh = TriangleMesh(self._scene, self.verts.astype(np.float32))

    def texels(self, role, prim, w0, w1, w2):
        """``(k, 4)`` RGBA of the ``role`` map (a key of ``MAPS``) at hits (triangle,
        barycentric weights), bilinear with its wrap, offset and scale; 1 where there is none."""
        out = np.ones((len(prim), 4))
        units = self.maps[role][prim]
        sel = np.flatnonzero(units >= 0)
        if len(sel):
            uv = self.uvs[prim[sel]]
            out[sel] = self.textures.at(units[sel], uv[:, 0] * w0[sel, None] + uv[:, 1] * w1[sel, None]
                                        + uv[:, 2] * w2[sel, None])
        return out

    def _vertex_colors(self, prim, w0, w1, w2):
        """``(rows with vertex colours, their (k, 4) colours)`` at hits."""
        if not self.has_colors:
            return np.empty(0, np.int64), np.empty((0, 4))
        has = np.flatnonzero(~np.isnan(self.colors[prim, 0, 0]))
        vc = self.colors[prim[has]]
        return has, vc[:, 0] * w0[has, None] + vc[:, 1] * w1[has, None] + vc[:, 2] * w2[has, None]

    def surface_albedo(self, prim, w0, w1, w2):
        """The diffuse albedo at hits (triangle, barycentric weights): the material's, or the
        vertex colours', times the diffuse texture (bilinear, its wrap, offset and scale)."""
        albedo = self.albedo[prim].copy()
        has, vc = self._vertex_colors(prim, w0, w1, w2)
        albedo[has] = vc[:, :3]
        if self.textures:
            albedo *= self.texels("base", prim, w0, w1, w2)[:, :3]
        return albedo

    def emitted(self, prim, w0, w1, w2):
        """The radiance given off at hits: ``emission`` times the emission texture, or an unlit
        surface's colour (its albedo)."""
        le = self.emission[prim].copy()
        if self.textures:
            le *= self.texels("emission", prim, w0, w1, w2)[:, :3]
        unlit = np.flatnonzero(self.kind[prim] == UNLIT)
        if len(unlit):
            le[unlit] = self.surface_albedo(prim[unlit], w0[unlit], w1[unlit], w2[unlit])
        return le

    def roughness_metallic(self, prim, w0, w1, w2):
        """``(k, 2)`` roughness and metallic at hits: the material's, times the G and B of its
        metallic-roughness texture (glTF's channels), as the rasterizer's per-pixel stage has them."""
        rm = self.rm[prim]
        if self.textures:
            rm *= self.texels("metallic_roughness", prim, w0, w1, w2)[:, 1:3]
        return rm

    def coverage(self, prim, w0, w1, w2):
        """The alpha at hits, as the rasterizer has it: the material's ``diffuse`` alpha times
        ``alpha``, the vertex colours' alpha, the diffuse texture's and the alpha texture's (a
        GL_ALPHA texture of its alpha, or its luminance where it has no alpha channel)."""
        a = self.opacity[prim].copy()
        has, vc = self._vertex_colors(prim, w0, w1, w2)
        a[has] *= vc[:, 3]
        if self.textures:
            a *= self.texels("base", prim, w0, w1, w2)[:, 3] * self.texels("alpha", prim, w0, w1, w2)[:, 3]
        return a

    def bent_normals(self, prim, w0, w1, w2, n):
        """The shading normals ``n`` bent by the normal or bump maps at hits (the rasterizer's
        ``_bent_normal``: the map's xy scaled by ``normal_scale``; a bump map's height change
        over one texel, ``bump_scale`` x 0.02 high)."""
        relief = self.relief[prim]
        sel = np.flatnonzero(relief >= 0)
        if len(sel) == 0:
            return n
        units, bump = relief[sel] // 2, relief[sel] % 2 == 1
        q = prim[sel]
        a, b, c = w0[sel, None], w1[sel, None], w2[sel, None]
        st = self.uvs[q, 0] * a + self.uvs[q, 1] * b + self.uvs[q, 2] * c
        tan = self.tangents[q]
        t = tan[:, 0, :3] * a + tan[:, 1, :3] * b + tan[:, 2, :3] * c
        nn = n[sel]
        t -= nn * np.einsum("ij,ij->i", t, nn)[:, None]
        t /= np.maximum(np.linalg.norm(t, axis=1, keepdims=True), 1e-30)
        bt = np.cross(nn, t) * np.where(tan[:, 0, 3] < 0, -1.0, 1.0)[:, None]
        kk = self.relief_k[q][:, None]
        bent = np.empty_like(nn)
        m = ~bump
        texel = 2.0 * self.textures.at(units[m], st[m]) - 1.0
        bent[m] = t[m] * (texel[:, 0:1] * kk[m]) + bt[m] * (texel[:, 1:2] * kk[m]) + nn[m] * texel[:, 2:3]
        if np.any(bump):
            u, at = units[bump], st[bump]
            size = self.textures.size[u]                   # (w, h): a step of one texel
            h0 = self.textures.at(u, at)[:, :3].mean(1)
            ds = (self.textures.at(u, at + [1.0, 0.0] / size)[:, :3].mean(1) - h0) * size[:, 0]
            dt = (self.textures.at(u, at + [0.0, 1.0] / size)[:, :3].mean(1) - h0) * size[:, 1]
            bent[bump] = nn[bump] - kk[bump] * (ds[:, None] * t[bump] + dt[:, None] * bt[bump])
        n[sel] = bent / np.maximum(np.linalg.norm(bent, axis=1, keepdims=True), 1e-30)
        return n

    def intersect(self, origins, dirs):
        """``(triangle index or -1, distance, barycentric u, v)`` of each ray's first hit."""
        with self._count_lock:
            self.rays += len(origins)
        out = self._scene.run(np.ascontiguousarray(origins, np.float32), np.ascontiguousarray(dirs, np.float32),
                              output=1)
        return out["primID"].astype(np.int64), out["tfar"].astype(np.float64), out["u"], out["v"]

    def hits(self, origins, dirs, rng, limit=None):
        """:meth:`intersect`, through the surfaces alpha lets light pass: a ``mask``
        material's where its alpha is under the cutoff, a ``blend`` one's with probability
        1 - alpha (the stochastic form of the rasterizer's blend: the surface in front with
        weight alpha, what lies behind with the rest), and either one's back faces where it is
        one-sided (the rasterizer culls them). Rays stop at ``limit`` if given."""
        prim, t, bu, bv = self.intersect(origins, dirs)
        if not self.has_cover:
            return prim, t, bu, bv
        t = t.copy()
        eps = EPSILON * self.size
        todo = np.flatnonzero(prim >= 0)
        for _ in range(MAX_LAYERS):
            todo = todo[self.cover[prim[todo]] != COVER_OPAQUE]
            if limit is not None:
                todo = todo[t[todo] < limit[todo]]
            if len(todo) == 0:
                break
            q, b1, b2 = prim[todo], bu[todo].astype(np.float64), bv[todo].astype(np.float64)
            a = self.coverage(q, 1.0 - b1 - b2, b1, b2)
            passes = np.where(self.cover[q] == COVER_MASK, a < self.cutoff[q], rng.random(len(todo)) >= a)
            # the rasterizer culls a one-sided material's back faces: there it lets everything through
            passes |= self.one_sided[q] & (np.einsum("ij,ij->i", self.face_normal[q], dirs[todo]) > 0.0)
            todo = todo[passes]
            if len(todo) == 0:
                break
            start = t[todo] + eps
            p2, t2, u2, v2 = self.intersect(origins[todo] + dirs[todo] * start[:, None], dirs[todo])
            prim[todo], bu[todo], bv[todo] = p2, u2, v2
            t[todo] = np.where(p2 >= 0, start + t2, np.inf)
            todo = todo[p2 >= 0]
        return prim, t, bu, bv

    def occluded(self, origins, dirs, dist, rng):
        """Whether something lies between each origin and ``dist`` along its direction."""
        prim, t, _, _ = self.hits(origins, dirs, rng, dist)
        return (prim >= 0) & (t < dist)


class _Maps:
    """The textures a scene's materials hold, packed as the rasterizer's per-pixel stage packs
    them (a unit each, :class:`softgl.scene.shading.TextureTable`; an alpha map as the GL_ALPHA
    texture of its alpha or luminance) and sampled by its kernels (``core.sampling``: GL's wrap
    modes, border colour and magnification filter) at level 0, after each one's offset and
    scale."""

    def __init__(self):
        from ..scene.shading import TextureTable
        self.table, self._placing = TextureTable(), []
        self.packed = None

    def __bool__(self):
        return bool(self._placing)

    def slot(self, texture, as_alpha=False):
        """The unit of ``texture`` (added once)."""
        unit = self.table.slot(texture, as_alpha)
        if unit == len(self._placing):
            self._placing.append((*texture.scale, *texture.offset, *texture.size))
        return unit

    def pack(self):
        placing = np.array(self._placing, np.float64).reshape(-1, 6)
        self.scale, self.offset, self.size = placing[:, 0:2], placing[:, 2:4], placing[:, 4:6]
        self.packed = self.table.packed() if self._placing else None

    def at(self, units, st):
        """``(k, 4)`` RGBA of ``units`` at texture coordinates ``st (k, 2)`` ((0, 0) the image's
        lower left), before their offset and scale."""
        p = self.packed
        st = np.ascontiguousarray(st * self.scale[units] + self.offset[units], np.float64)
        return texels_at(p.texels, p.levels, p.ui, p.uf, np.ascontiguousarray(units, np.int64), st)


def _lights(scene, camera):
    """The scene's point and directional lights as arrays in world space: ``(points, dirs)``,
    points ``[(position, pi C, attenuation, spot cone or None)]``, dirs ``[(towards light, pi C)]``."""
    from ..scene import AmbientLight, DirectionalLight, PointLight, SpotLight
    lights = list(scene.lights) or scene.default_lights()
    eye_from_world = camera.eye_from_world
    points, dirs = [], []
    for light in lights:
        if isinstance(light, AmbientLight):
            continue
        world_from = light._world_from(eye_from_world)
        c = math.pi * np.asarray(light.diffuse[:3], np.float64)
        if isinstance(light, PointLight):
            p = (world_from @ np.append(light.position, 1.0))[:3]
            spot = None
            if isinstance(light, SpotLight):        # GL's cone: (-l . d)^exponent inside the cutoff
                axis = world_from[:3, :3] @ np.asarray(light.direction, np.float64)
                spot = (axis / np.linalg.norm(axis), math.cos(math.radians(light.spot_cutoff)),
                        float(light.spot_exponent))
            points.append((p, c, np.asarray(light.attenuation, np.float64), spot))
        elif isinstance(light, DirectionalLight):
            d = world_from[:3, :3] @ np.asarray(light.direction, np.float64)
            dirs.append((-d / np.linalg.norm(d), c))
    return points, dirs


def _camera_rays(camera, width, height, px, py, jx, jy):
    """World-space rays through pixel (px, py) at offsets (jx, jy) in [0, 1) (y down)."""
    from ..scene import IntrinsicsCamera, OrthographicCamera, PerspectiveCamera
    aspect = width / height
    pose = np.asarray(camera.pose, np.float64)
    if isinstance(camera, OrthographicCamera):     # parallel rays from the image plane, down -z
        w = camera.width or camera.height * aspect
        x = (2.0 * (px + jx) / width - 1.0) * w / 2
        y = (1.0 - 2.0 * (py + jy) / height) * camera.height / 2
        o = np.stack([x, y, np.zeros_like(x)], -1) @ pose[:3, :3].T + pose[:3, 3]
        d = np.broadcast_to(-pose[:3, 2], o.shape).copy()
        return o, d
    if isinstance(camera, IntrinsicsCamera):
        x = ((px + jx) - camera.cx * width / camera.width) / (camera.fx * width / camera.width)
        y = -((py + jy) - camera.cy * height / camera.height) / (camera.fy * height / camera.height)
    elif isinstance(camera, PerspectiveCamera):
        t = math.tan(math.radians(camera.fov) / 2)
        a = camera.aspect if camera.aspect is not None else aspect
        x = (2.0 * (px + jx) / width - 1.0) * t * a
        y = (1.0 - 2.0 * (py + jy) / height) * t
    else:
        raise ValueError("the path tracer takes perspective, orthographic and intrinsics cameras, not "
                         f"{type(camera).__name__}")
    d = np.stack([x, y, -np.ones_like(x)], -1)
    d = d @ pose[:3, :3].T
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    o = np.broadcast_to(pose[:3, 3], d.shape).copy()
    return o, d


def _specular(d, n, gn, p, glass, ior, tint, choice, eps, front):
    """Specular bounces at hits ``p``: ``(direction, throughput factor, start)``. Mirror coats
    reflect (white); glass reflects with probability F (the dielectric's Fresnel term, 1 in
    total internal reflection) or refracts, its transmission tinted by ``tint`` (the diffuse
    colour) and scaled by (eta_i / eta_t)^2, as radiance is when it crosses into another index."""
    cos_i = -np.einsum("ij,ij->i", n, d)                 # > 0: n is on the incoming side
    reflect = d + 2.0 * cos_i[:, None] * n
    out_d = reflect.copy()
    factor = np.ones((len(d), 3))
    start = p + gn * eps
    g = np.flatnonzero(glass)
    if len(g):
        # entering where the ray meets a triangle's front (the face normal points out)
        entering = front[g]
        eta = np.where(entering, 1.0 / ior[g], ior[g])   # eta_i / eta_t
        ci = np.clip(cos_i[g], 0.0, 1.0)
        sin2_t = eta * eta * (1.0 - ci * ci)
        tir = sin2_t >= 1.0
        ct = np.sqrt(np.maximum(0.0, 1.0 - sin2_t))
        rs = (eta * ci - ct) / (eta * ci + ct)
        rp = (ci - eta * ct) / (ci + eta * ct)
        fresnel = np.where(tir, 1.0, 0.5 * (rs * rs + rp * rp))
        refract = ~tir & (choice[g] >= fresnel)
        k = g[refract]
        if len(k):
            e, c, t = eta[refract], ci[refract], ct[refract]
            out_d[k] = e[:, None] * d[k] + (e * c - t)[:, None] * n[k]
            out_d[k] /= np.linalg.norm(out_d[k], axis=1, keepdims=True)
            factor[k] = tint[k] * (e * e)[:, None]
            start[k] = p[k] - gn[k] * eps                  # through the surface
    return out_d, factor, start


def _stream(seed, chunk):
    """The random numbers of one chunk of rays: Philox keyed by the seed, the chunk in the
    counter's third word. Draws count up from the first word, so no chunk's stream runs into
    another's (counting chunks in the first word would make chunk 1's numbers chunk 0's,
    four along)."""
    return np.random.Generator(np.random.Philox(key=seed, counter=[0, 0, chunk, 0]))


def _num_threads():
    """The threads a render traces on: softgl's (``softgl.set_num_threads``, one per core by
    default; a batch worker's share of them)."""
    import numba
    return numba.get_num_threads()


def _power(a, b):
    a2, b2 = a * a, b * b
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(a2 + b2 > 0, a2 / (a2 + b2), 0.0)


def _trace(tri, points, dirs, o, d, rng, max_depth, background=None, env=None, env_background=False, aux=None):
    """Radiance ``(N, 3)`` along rays ``(o, d)`` (the wavefront: all rays advance together).
    Camera rays that miss see ``background``, or the environment ``env`` where
    ``env_background``; later rays that miss see ``env``. Also returns how far each ray went
    to its first hit (inf where it missed). ``aux``, two ``(N, 3)`` arrays, gets the albedo and
    shading normal of each camera ray's first hit (the denoiser's guides; 0 where it missed)."""
    n_rays = len(o)
    radiance = np.zeros((n_rays, 3))
    throughput = np.ones((n_rays, 3))
    alive = np.arange(n_rays)
    bsdf_pdf = np.full(n_rays, np.inf)          # the camera ray: no light sampling could have made it
    eps = EPSILON * tri.size
    first = np.full(n_rays, np.inf)
    for depth in range(max_depth + 1):
        if len(alive) == 0:
            break
        prim, t, bu, bv = tri.hits(o, d, rng)
        hit = prim >= 0
        if depth == 0 and background is not None and not (env is not None and env_background):
            radiance[alive[~hit]] += background
        elif env is not None and not np.all(hit):
            # the environment, reached by a BSDF sample, MIS against its own sampling
            m = np.flatnonzero(~hit)
            w = np.where(np.isinf(bsdf_pdf[m]), 1.0, _power(bsdf_pdf[m], env.pdf(d[m])))
            radiance[alive[m]] += throughput[m] * env.radiance(d[m]) * w[:, None]
        alive, o, d, prim, t, bu, bv = alive[hit], o[hit], d[hit], prim[hit], t[hit], bu[hit], bv[hit]
        if depth == 0:
            first[alive] = t
        throughput, bsdf_pdf = throughput[hit], bsdf_pdf[hit]
        if len(alive) == 0:
            break
        # the geometric normal on the ray's side, and the shading normal: the vertex normals
        # interpolated (the rasterizer's), bent by a normal or bump map, on that side too
        p, front, gn, sn, w0 = hit_frames(tri.verts, tri.normals, tri.face_normal, prim, t, bu, bv, o, d)
        w1, w2 = bu.astype(np.float64), bv.astype(np.float64)
        if tri.has_flat:
            faceted = np.flatnonzero(tri.flat[prim])
            sn[faceted] = tri.normals[prim[faceted], 2]
        if tri.has_relief:
            sn = tri.bent_normals(prim, w0, w1, w2, sn)
        n = oriented(sn, gn, front)
        # emitted light reached by a BSDF sample (or seen directly), MIS against light sampling
        # (an unlit surface, seen from both sides and not picked by light sampling, has light pdf 0:
        # weight 1)
        le = tri.emitted(prim, w0, w1, w2) * (front | (tri.kind[prim] == UNLIT))[:, None]
        if np.any(le):
            cos_l = np.abs(np.einsum("ij,ij->i", gn, d))
            with np.errstate(divide="ignore", invalid="ignore"):
                light_pdf = tri.emitter_prob[prim] / tri.area[prim] * t * t / np.maximum(cos_l, 1e-12)
            w = np.where(np.isinf(bsdf_pdf), 1.0, _power(bsdf_pdf, light_pdf))
            radiance[alive] += throughput * le * w[:, None]
        guide = depth == 0 and aux is not None
        if depth == max_depth and not guide:
            break
        albedo = tri.surface_albedo(prim, w0, w1, w2)
        if guide:
            aux[0][alive], aux[1][alive] = albedo, n
        if depth == max_depth:
            break
        kind = tri.kind[prim]
        if np.any(kind == UNLIT):           # it reflects nothing: the path ends there
            keep = kind != UNLIT
            alive, d, prim, t, kind, throughput, bsdf_pdf = (alive[keep], d[keep], prim[keep], t[keep], kind[keep],
                                                             throughput[keep], bsdf_pdf[keep])
            p, front, gn, n, w0, w1, w2, albedo = (p[keep], front[keep], gn[keep], n[keep], w0[keep], w1[keep],
                                                   w2[keep], albedo[keep])
            if len(alive) == 0:
                break
        # specular surfaces: a mirror coat reflects with Schlick's F (else the diffuse lobe
        # below it goes on as below); glass reflects with the dielectric's Fresnel F or refracts
        choice = rng.random(len(alive))
        cos_o = np.clip(-np.einsum("ij,ij->i", n, d), 0.0, 1.0)
        mirror = np.zeros(len(alive), bool)
        coat = kind == MIRROR
        if np.any(coat):
            f0 = tri.param[prim[coat]]
            fresnel = f0 + (1.0 - f0) * (1.0 - cos_o[coat]) ** 5
            mirror[coat] = choice[coat] < fresnel
        glass = kind == GLASS
        specular = mirror | glass
        spec_idx = np.flatnonzero(specular)
        if len(spec_idx):
            spec_d, spec_tp, spec_start = _specular(d[spec_idx], n[spec_idx], gn[spec_idx], p[spec_idx],
                                                    glass[spec_idx], tri.param[prim[spec_idx]],
                                                    albedo[spec_idx], choice[spec_idx], eps, front[spec_idx])
        # the rest: the Lambertian (and GGX) lobes, with next-event estimation
        lobes = Lobes(n, -d, albedo, tri.mat[prim], tri.params, tri.roughness_metallic(prim, w0, w1, w2))
        start = p + gn * eps
        # next-event estimation: one emissive triangle, and every point and directional light
        if tri.emitter_total > 0:
            e, bary, l, dist, cos_s, cos_q, ok = emitter_samples(rng.random((len(alive), 3)), tri.emitter_cdf,
                                                                 tri.emitters, tri.verts, tri.face_normal, start, n,
                                                                 gn, eps)
            ok &= ~specular
            if np.any(ok):
                idx = np.flatnonzero(ok)
                blocked = tri.occluded(start[idx], l[idx], dist[idx] * (1 - 1e-6) - eps, rng)
                idx = idx[~blocked]
                lp = tri.emitter_prob[e[idx]] / tri.area[e[idx]] * dist[idx] ** 2 / cos_q[idx]
                fcos, bp = lobes.eval(idx, l[idx])
                w = _power(lp, bp)
                b1, b2 = bary[idx, 0], bary[idx, 1]
                le = tri.emitted(e[idx], 1.0 - b1 - b2, b1, b2)
                radiance[alive[idx]] += throughput[idx] * fcos * le * (w / lp)[:, None]
        for pos, power, att, spot in points:
            to = pos - start
            dist = np.linalg.norm(to, axis=1)
            l = to / np.maximum(dist, 1e-300)[:, None]
            cos_s = np.einsum("ij,ij->i", n, l)
            cone = np.ones(len(l))
            if spot is not None:
                axis, cos_cutoff, exponent = spot
                c = -(l @ axis)
                cone = np.where(c >= cos_cutoff, np.maximum(c, 0.0) ** exponent, 0.0)
            idx = np.flatnonzero((cos_s > 0) & (np.einsum("ij,ij->i", gn, l) > 0) & ~specular & (cone > 0))
            if len(idx):
                idx = idx[~tri.occluded(start[idx], l[idx], dist[idx], rng)]
                falloff = cone[idx] / (att[0] + att[1] * dist[idx] + att[2] * dist[idx] ** 2)
                fcos, _ = lobes.eval(idx, l[idx])
                radiance[alive[idx]] += throughput[idx] * fcos * power * falloff[:, None]
        for towards, power in dirs:
            cos_s = n @ towards
            idx = np.flatnonzero((cos_s > 0) & (gn @ towards > 0) & ~specular)
            if len(idx):
                l = np.broadcast_to(towards, (len(idx), 3))
                idx = idx[~tri.occluded(start[idx], l, np.full(len(idx), np.inf), rng)]
                fcos, _ = lobes.eval(idx, l[:len(idx)])
                radiance[alive[idx]] += throughput[idx] * fcos * power
        if env is not None:
            l, lp = env.sample(rng.random((len(alive), 3)))
            cos_s = np.einsum("ij,ij->i", n, l)
            idx = np.flatnonzero((cos_s > 0) & (np.einsum("ij,ij->i", gn, l) > 0) & ~specular & (lp > 0))
            if len(idx):
                idx = idx[~tri.occluded(start[idx], l[idx], np.full(len(idx), np.inf), rng)]
                fcos, bp = lobes.eval(idx, l[idx])
                w = _power(lp[idx], bp)
                radiance[alive[idx]] += throughput[idx] * fcos * env.radiance(l[idx]) * (w / lp[idx])[:, None]
        # the next bounce: a sample of the lobes (its weight f cos / pdf)
        throughput_before = throughput
        u = rng.random((len(alive), 3))
        d, weight, bsdf_pdf = lobes.sample(u)
        # a direction below the geometric surface (the shading normal tilts past it) ends the path
        throughput = throughput * weight * (np.einsum("ij,ij->i", gn, d) > 0)[:, None]
        o = start
        if len(spec_idx):           # a specular bounce: no light sampling could have made it
            d[spec_idx], o[spec_idx] = spec_d, spec_start
            throughput[spec_idx] = throughput_before[spec_idx] * spec_tp
            bsdf_pdf[spec_idx] = np.inf
        if depth >= 4:          # Russian roulette, from the fifth bounce (as Mitsuba's rr_depth)
            keep = np.minimum(throughput.max(1), 0.95)
            live = rng.random(len(keep)) < keep
            throughput = throughput[live] / keep[live][:, None]
            alive, o, d, bsdf_pdf = alive[live], o[live], d[live], bsdf_pdf[live]
        live = throughput.max(1) > 0
        alive, o, d, bsdf_pdf, throughput = alive[live], o[live], d[live], bsdf_pdf[live], throughput[live]
    return radiance, first


def _fog(fog, z):
    """GL's fog factor (the share of the colour kept) at eye-space depths ``z``: the
    fragment stage's own formula (``core.fragment.fog_factor``)."""
    from ..scene.shading import FOG
    return fog_factors(FOG[fog.mode], np.ascontiguousarray(z, np.float64), float(fog.start), float(fog.end),
                       float(fog.density))


def _check_arguments(width, height, spp, max_depth, seed, camera=None, stats=None, guides=None):
    from ..scene.camera import Camera
    if camera is not None and not isinstance(camera, Camera):
        raise ValueError(f"camera must be a softgl Camera or None, got {type(camera).__name__}")
    for name, value in (("stats", stats), ("guides", guides)):
        if value is not None and not isinstance(value, dict):
            raise ValueError(f"{name} must be a dict to fill, or None; got {type(value).__name__}")
    for name, value, lo, hi in (("width", width, 1, 16384), ("height", height, 1, 16384), ("spp", spp, 1, MAX_SPP),
                                ("max_depth", max_depth, 0, MAX_DEPTH)):
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or not lo <= value <= hi:
            raise ValueError(f"{name} must be an integer from {lo} to {hi}, got {value!r}")
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ValueError(f"seed must be a non-negative integer, got {seed!r}")


class Tracer:
    """A scene made ready for tracing (its triangles in Embree, its materials, textures and
    environment light), to render many frames of it: the viewer's progressive passes, a
    camera moving through it. The scene's geometry and materials are read once; lights and
    the camera at each :meth:`render`."""

    def __init__(self, scene):
        from ..scene import Scene
        if not isinstance(scene, Scene):
            raise ValueError(f"the path tracer needs a softgl Scene, got {type(scene).__name__}")
        self.scene = scene
        self.triangles = Triangles(scene)
        env = None
        if scene.environment is not None:
            from .environment import EnvironmentLight
            env = EnvironmentLight(scene.environment)
            env = env if env.power > 0 else None
        self.env = env
        if self.triangles.untraceable:
            warnings.warn(f"the path tracer traces {'; '.join(sorted(self.triangles.untraceable))}: an expressive "
                          "model is no reflectance for light to be transported by, and a shader runs only in the "
                          "rasterizer", UserWarning)
        if self.triangles.left_out:
            count = self.triangles.left_out
            warnings.warn(f"the path tracer leaves out {count} mesh{'es' if count > 1 else ''} of points: it traces "
                          "triangles only", UserWarning)

    def render(self, width=640, height=480, camera=None, spp=64, max_depth=8, seed=0, stats=None, guides=None):
        """``(H, W, 3)`` float64 linear radiance, top row first (see :func:`render_path`).
        ``guides``, a dict, gets ``albedo`` and ``normal`` ``(H, W, 3)``: the mean over each
        pixel's samples of what its camera rays first hit (world-space normals)."""
        import time
        started = time.perf_counter()
        _check_arguments(width, height, spp, max_depth, seed, camera, stats, guides)
        scene, tri, env = self.scene, self.triangles, self.env
        camera = camera or scene.camera or scene.frame(width / height)
        # GL's default lights light a scene with no light of its own, as the rasterizer has it
        unlit = tri.emitter_total == 0 and env is None
        points, dirs = _lights(scene, camera) if (scene.lights or unlit) else ([], [])
        if scene.lights and unlit and not points and not dirs:
            warnings.warn("the scene has no light the path tracer traces (ambient light is not): "
                          "nothing is lit, only the background shows", UserWarning)
        # the background colour where camera rays miss (it lights nothing: the environment does),
        # as the radiance the scene's display shows as that colour: the rasterizer clears to it
        # and leaves it unencoded
        from ..core.tone import TONE_NAMES, undisplayed
        background = undisplayed(scene.background[:3], float(scene.exposure), TONE_NAMES.index(scene.tone_mapping),
                                 scene.encodes_srgb())
        if scene.environment is not None and scene.environment.background and env is None:
            background = np.zeros(3)            # an environment of no light, shown: black
        pixels = width * height
        fog_colour = None if scene.fog is None else np.asarray(scene.fog.color[:3], np.float64)
        view_axis = -np.asarray(camera.pose, np.float64)[:3, 2]
        env_background = env is not None and scene.environment.background

        def chunk(c):
            """Rays ``c * CHUNK_RAYS`` on of all ``spp x pixels`` (sample-major): their pixels and
            radiance, and the guides. Its own random stream, so a chunk's numbers do not depend on
            which thread traces it, or how many there are."""
            rng = _stream(seed, c)
            ray = np.arange(c * CHUNK_RAYS, min((c + 1) * CHUNK_RAYS, spp * pixels))
            pix = ray % pixels
            j = rng.random((len(ray), 2))
            o, d = _camera_rays(camera, width, height, (pix % width).astype(np.float64),
                                (pix // width).astype(np.float64), j[:, 0], j[:, 1])
            aux = (np.zeros((len(o), 3)), np.zeros((len(o), 3))) if guides is not None else None
            radiance, first = _trace(tri, points, dirs, o, d, rng, max_depth, background, env, env_background, aux)
            if fog_colour is not None:           # GL's fog over what the camera sees first, by its eye depth
                hit = np.isfinite(first)
                f = _fog(scene.fog, first[hit] * (d[hit] @ view_axis))[:, None]
                radiance[hit] = f * radiance[hit] + (1.0 - f) * fog_colour
            return pix, radiance, aux

        def add(into, pix, values):
            for k in range(3):
                into[:, k] += np.bincount(pix, values[:, k], minlength=pixels)

        total = np.zeros((pixels, 3))
        albedo_sum, normal_sum = np.zeros((pixels, 3)), np.zeros((pixels, 3))
        rays_before = tri.rays
        chunks = -(-spp * pixels // CHUNK_RAYS)
        threads = max(1, min(_num_threads(), chunks))
        # NumPy and the kernels release the GIL: a thread per core traces chunks side by side;
        # they are summed in chunk order, so the image is the same whatever the thread count
        with concurrent.futures.ThreadPoolExecutor(threads) if threads > 1 else contextlib.nullcontext() as pool:
            for first_chunk in range(0, chunks, 2 * threads):
                wave = range(first_chunk, min(first_chunk + 2 * threads, chunks))
                for pix, radiance, aux in (pool.map(chunk, wave) if pool is not None else map(chunk, wave)):
                    add(total, pix, radiance)
                    if aux is not None:
                        add(albedo_sum, pix, aux[0])
                        add(normal_sum, pix, aux[1])
        if stats is not None:
            stats.update(rays=tri.rays - rays_before, seconds=time.perf_counter() - started)
        if guides is not None:
            guides.update(albedo=(albedo_sum / spp).reshape(height, width, 3),
                          normal=(normal_sum / spp).reshape(height, width, 3))
        return (total / spp).reshape(height, width, 3)


def render_path(scene, width=640, height=480, camera=None, spp=64, max_depth=8, seed=0, stats=None, denoise=False):
    """Path-trace ``scene``: ``(H, W, 3)`` float64 linear radiance, top row first.

    ``spp`` paths per pixel (1 to 65536), each at most ``max_depth`` bounces (0: emitters
    only; 1: direct light; up to 64), from ``seed`` (the same numbers, the same image).
    ``stats``, a dict, gets ``rays`` (every ray traced, shadow rays included) and ``seconds``.
    ``denoise``: filter the result with Intel Open Image Denoise, guided by the albedo and
    normal of what each pixel sees first (:func:`softgl.path.denoise.denoise`).
    To render a scene many times, make a :class:`Tracer` of it once."""
    import time
    started = time.perf_counter()
    from ..scene import Scene
    if not isinstance(scene, Scene):
        raise ValueError(f"render_path needs a softgl Scene, got {type(scene).__name__}")
    _check_arguments(width, height, spp, max_depth, seed, camera, stats)
    if not isinstance(denoise, (bool, np.bool_)):
        raise ValueError(f"denoise must be True or False, got {denoise!r}")
    if denoise:
        from .denoise import need_oidn
        need_oidn()                 # before the render: a missing binding is an error at once
    guides = {} if denoise else None
    radiance = Tracer(scene).render(width, height, camera, spp, max_depth, seed, stats, guides)
    if denoise:
        from .denoise import denoise as filtered
        radiance = filtered(radiance, guides["albedo"], guides["normal"])
    if stats is not None:
        stats["seconds"] = time.perf_counter() - started
    return radiance
