"""glTF 2.0 (``.gltf`` with its ``.bin`` and images, or ``.glb``) through pygltflib.

pygltflib (a maintained, dataclass model of the glTF JSON and the GLB container) reads the
file; this module turns accessors into arrays and the document into a
:class:`softgl.scene.Scene`: the default scene's node hierarchy (``matrix`` or TRS),
meshes (TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN primitives, and POINTS as point meshes of
1 pixel, unlit without normals; POSITION, NORMAL, TEXCOORD_0,
COLOR_0, TANGENT; indices), the first camera met in the hierarchy, KHR_lights_punctual
lights, materials with their textures and samplers.

The metallic-roughness material maps onto Phong for the per-vertex pipeline as
:meth:`softgl.scene.Material.from_metallic_roughness` documents (the glTF factors are kept
on the material for the physically based shading, ``pbr=True``): a metal's reflection is
split by ``a = roughness^2`` between the diffuse colour (the broad lobe of a rough metal)
and the highlight, so a textured material without a metallicFactor (glTF's default 1, as
trimesh writes them) shows its texture::

    diffuse = base (1 - metallic) + base metallic a;  specular = 0.04 (1 - metallic) + base metallic (1 - a)
    shininess = 2 / a^2 - 2, clamped to [0, 128]      (Blinn-Phong's match to GGX)

``baseColorTexture`` is the diffuse texture; ``alphaMode`` MASK is an alpha test at
``alphaCutoff``, BLEND blends; ``doubleSided`` turns culling off and lights both faces.
Lights follow three.js's reading of the extension without exposure: a directional light's
colour is ``color * intensity``; point and spot lights fall off as ``intensity / d^2``
(GL's quadratic attenuation ``1 / intensity``); a spot's cutoff is its outer cone angle and
its exponent puts half intensity midway to the inner one.
"""
import base64
import io
import math
import os

import numpy as np

from .common import LoadError, warn

COMPONENTS = {5120: np.int8, 5121: np.uint8, 5122: np.int16, 5123: np.uint16, 5125: np.uint32, 5126: np.float32}
WIDTHS = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT2": 4, "MAT3": 9, "MAT4": 16}
MODES_DRAWN = {0: "points", 4: "triangles", 5: "triangle strip", 6: "triangle fan"}
WRAP = {33071: "clamp_to_edge", 33648: "mirrored_repeat", 10497: "repeat"}
FILTER = {9728: "nearest", 9729: "linear", 9984: "nearest_mipmap_nearest", 9985: "linear_mipmap_nearest",
          9986: "nearest_mipmap_linear", 9987: "linear_mipmap_linear"}


class _Reader:
    """Buffers, accessors and images of one glTF document."""

    def __init__(self, path, doc):
        self.path, self.doc = path, doc
        self.base = os.path.dirname(path)
        self._buffers = {}
        self._textures = {}

    def fail(self, problem, place):
        raise LoadError(self.path, problem, place)

    def item(self, collection, index, place):
        items = getattr(self.doc, collection) or []
        if not isinstance(index, int) or not 0 <= index < len(items):
            self.fail(f"refers to {collection}[{index}], but the file has {len(items)}", place)
        return items[index]

    def buffer(self, index, place):
        if index not in self._buffers:
            buf = self.item("buffers", index, place)
            uri = buf.uri
            if uri is None:
                blob = self.doc.binary_blob()
                if blob is None:
                    self.fail("buffer has no uri and the file has no GLB binary chunk", f"buffers[{index}]")
                data = bytes(blob)
            elif uri.startswith("data:"):
                data = self.data_uri(uri, f"buffers[{index}]")
            else:
                file = os.path.join(self.base, _unquote(uri))
                try:
                    with open(file, "rb") as f:
                        data = f.read()
                except OSError:
                    self.fail(f"buffer file {uri!r} not found", f"buffers[{index}]")
            if buf.byteLength is not None and len(data) < buf.byteLength:
                self.fail(f"buffer holds {len(data)} bytes but byteLength says {buf.byteLength} (truncated?)",
                          f"buffers[{index}]")
            self._buffers[index] = data
        return self._buffers[index]

    def data_uri(self, uri, place):
        """The bytes of a base64 ``data:`` URI."""
        try:
            return base64.b64decode(uri.split(",", 1)[1])
        except (ValueError, IndexError):
            self.fail("data URI is not base64", place)

    def view_bytes(self, index, place):
        view = self.item("bufferViews", index, place)
        data = self.buffer(view.buffer, f"bufferViews[{index}]")
        start = view.byteOffset or 0
        end = start + view.byteLength
        if end > len(data):
            self.fail(f"bufferView runs past the end of its buffer ({end} > {len(data)} bytes)", f"bufferViews[{index}]")
        return data[start:end], view.byteStride

    def accessor(self, index, place):
        """The accessor's elements as ``(count, width)`` float64 (normalised integers scaled
        to [0, 1] or [-1, 1]) or, for indices, int64."""
        acc = self.item("accessors", index, place)
        where = f"accessors[{index}]"
        dtype = COMPONENTS.get(acc.componentType)
        width = WIDTHS.get(acc.type)
        if dtype is None or width is None:
            self.fail(f"unknown componentType {acc.componentType} or type {acc.type!r}", where)
        dtype = np.dtype(dtype).newbyteorder("<")
        count = acc.count
        out = np.zeros((count, width), dtype)
        if acc.bufferView is not None:
            data, stride = self.view_bytes(acc.bufferView, where)
            offset = acc.byteOffset or 0
            elem = dtype.itemsize * width
            stride = stride or elem
            need = offset + stride * (count - 1) + elem if count else 0
            if need > len(data):
                self.fail(f"needs {need} bytes of its bufferView but it has {len(data)} (truncated?)", where)
            raw = np.frombuffer(data, np.uint8, count=need - offset, offset=offset) if count else np.zeros(0, np.uint8)
            if stride == elem:
                out = raw.view(dtype).reshape(count, width).copy()
            else:
                rows = np.lib.stride_tricks.as_strided(raw, (count, elem), (stride, 1))
                out = np.ascontiguousarray(rows).view(dtype).reshape(count, width)
        if acc.sparse is not None:
            out = self._sparse(acc, out, dtype, width, where)
        if np.issubdtype(dtype, np.integer) and acc.normalized:
            return np.maximum(out.astype(np.float64) / np.iinfo(dtype).max, -1.0)
        return out.astype(np.int64) if np.issubdtype(dtype, np.integer) else out.astype(np.float64)

    def _sparse(self, acc, out, dtype, width, where):
        sp = acc.sparse
        idx_dtype = np.dtype(COMPONENTS[sp.indices.componentType]).newbyteorder("<")
        data, _ = self.view_bytes(sp.indices.bufferView, where + ".sparse.indices")
        idx = np.frombuffer(data, idx_dtype, count=sp.count, offset=sp.indices.byteOffset or 0)
        data, _ = self.view_bytes(sp.values.bufferView, where + ".sparse.values")
        vals = np.frombuffer(data, dtype, count=sp.count * width, offset=sp.values.byteOffset or 0)
        if idx.size and idx.max() >= len(out):
            self.fail("sparse index past the accessor's count", where)
        out = out.copy()
        out[idx] = vals.reshape(-1, width)
        return out

    def texture(self, info, place):
        """A :class:`softgl.scene.Texture` for a textureInfo, or None (warned) if its image is missing."""
        from .common import load_texture
        if info is None:
            return None
        index = info.index
        if index in self._textures:
            return self._textures[index]
        if getattr(info, "texCoord", 0):
            warn(self.path, "only TEXCOORD_0 is read; this texture uses another set", place)
        tex = self.item("textures", index, place)
        sampler = {}
        if tex.sampler is not None:
            s = self.item("samplers", tex.sampler, f"textures[{index}]")
            sampler["wrap"] = (WRAP.get(s.wrapS or 10497, "repeat"), WRAP.get(s.wrapT or 10497, "repeat"))
            if s.magFilter in (9728, 9729):
                sampler["mag_filter"] = FILTER[s.magFilter]
            if s.minFilter in FILTER:
                sampler["min_filter"] = FILTER[s.minFilter]
        if tex.source is None:
            warn(self.path, "texture has no image source; drawing without it", f"textures[{index}]")
            return None
        img = self.item("images", tex.source, f"textures[{index}]")
        place = f"images[{tex.source}]"
        if img.bufferView is not None:
            result = _image_texture(self.path, self.view_bytes(img.bufferView, place)[0], place, sampler)
        elif img.uri and img.uri.startswith("data:"):
            result = _image_texture(self.path, self.data_uri(img.uri, place), place, sampler)
        elif img.uri:
            result = load_texture(self.path, os.path.join(self.base, _unquote(img.uri)), place, **sampler)
        else:
            self.fail("image has neither a uri nor a bufferView", place)
        self._textures[index] = result
        return result


def _image_texture(path, data, place, sampler):
    from PIL import Image, UnidentifiedImageError
    from ..scene import Texture
    try:
        with Image.open(io.BytesIO(data)) as im:
            data = np.asarray(im.convert("RGBA" if im.mode in ("RGBA", "LA", "PA") or "transparency" in im.info
                                         else "RGB"))
    except (UnidentifiedImageError, OSError) as e:
        warn(path, f"embedded image not readable ({e}); drawing without it", place)
        return None
    return Texture(data, **sampler)


def _unquote(uri):
    from urllib.parse import unquote
    return unquote(uri)


def load_gltf(path, pbr=False):
    """Read a ``.gltf`` or ``.glb`` file into a :class:`softgl.scene.Scene`.

    ``pbr=True`` keeps the materials physically based: the ``gltf_pbr`` model (Appendix B)
    lit per pixel, the base colour as the diffuse colour, with the metallic-roughness,
    occlusion, normal and emissive textures. The default maps them onto GL's Phong model.

    Raises
    ------
    LoadError
        The file is not glTF 2.0, is truncated, or refers to data it does not have; the
        message names the file and the JSON place (``meshes[0].primitives[1] ...``).
    """
    import json
    import warnings as _w
    import pygltflib
    path = os.fspath(path)
    if not os.path.isfile(path):
        raise LoadError(path, "no such file")
    try:
        with _w.catch_warnings():
            _w.simplefilter("ignore")
            doc = pygltflib.GLTF2().load(path)
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        raise LoadError(path, f"is not valid glTF JSON ({e})") from None
    except Exception as e:      # pygltflib raises struct.error, KeyError, TypeError ... on bad input
        raise LoadError(path, f"is not a readable glTF/GLB file ({type(e).__name__}: {e})") from None
    if doc is None:
        raise LoadError(path, "is not a readable glTF/GLB file (no JSON chunk)")
    version = getattr(doc.asset, "version", None) if doc.asset else None
    if version is None or not str(version).startswith("2"):
        raise LoadError(path, f"is glTF version {version!r}; only 2.x is read", "asset.version")
    return _Builder(_Reader(path, doc), pbr).scene()


class _Builder:
    def __init__(self, reader, pbr=False):
        self.r = reader
        self.pbr = pbr
        self.doc = reader.doc
        self._materials = {}
        self._meshes = {}

    def scene(self):
        from ..scene import Scene
        doc, r = self.doc, self.r
        scene = Scene(name=os.path.basename(r.path))
        if doc.scenes:
            index = doc.scene if doc.scene is not None else 0
            roots = r.item("scenes", index, "scene").nodes or []
        else:
            roots = list(range(len(doc.nodes or [])))      # no scene: every node is drawn
        for i in roots:
            self._node(scene, scene.root, i, np.eye(4), f"scenes[{doc.scene or 0}]", set())
        return scene

    def _node(self, scene, parent, index, parent_world, place, seen):
        from ..scene import Node, transform as T
        r = self.r
        if index in seen:
            r.fail("the node hierarchy has a cycle", f"nodes[{index}]")
        seen = seen | {index}
        node = r.item("nodes", index, place)
        where = f"nodes[{index}]"
        if node.matrix is not None:
            m = np.asarray(node.matrix, np.float64)
            if m.shape != (16,):
                r.fail("matrix must have 16 numbers", where)
            local = m.reshape(4, 4).T                      # column-major
        else:
            local = np.eye(4)
            if node.translation is not None:
                local = local @ T.translate(node.translation)
            if node.rotation is not None:
                local = local @ T.quaternion(node.rotation)
            if node.scale is not None:
                local = local @ T.scale(node.scale)
        out = parent.add(Node(transform=local, name=node.name))
        world = parent_world @ local
        if node.mesh is not None:
            for mesh in self._mesh(node.mesh):
                out.add(Node(mesh, name=mesh.name))
        if node.camera is not None and scene.camera is None:
            scene.camera = self._camera(node.camera, world)
        ext = (node.extensions or {}).get("KHR_lights_punctual")
        if ext is not None:
            light = self._light(ext.get("light"), world, where)
            if light is not None:
                scene.add(light)
        for c in node.children or []:
            self._node(scene, out, c, world, where, seen)

    def _mesh(self, index):
        from ..scene import Mesh
        if index in self._meshes:
            return self._meshes[index]
        r = self.r
        gm = r.item("meshes", index, "nodes")
        meshes = []
        for k, prim in enumerate(gm.primitives or []):
            place = f"meshes[{index}].primitives[{k}]"
            mode = 4 if prim.mode is None else prim.mode
            if mode not in MODES_DRAWN:
                warn(r.path, f"primitive mode {mode} (lines) is not drawn", place)
                continue
            attrs = prim.attributes
            if attrs.POSITION is None:
                r.fail("primitive has no POSITION", place)
            pos = r.accessor(attrs.POSITION, place + ".attributes.POSITION")
            n = len(pos)

            def attr(name, width):
                i = getattr(attrs, name, None)
                if i is None:
                    return None
                a = r.accessor(i, f"{place}.attributes.{name}")
                if len(a) != n:
                    r.fail(f"{name} has {len(a)} elements but POSITION has {n}", place)
                return a[:, :width] if a.shape[1] >= width else r.fail(f"{name} has {a.shape[1]} components", place)
            if prim.indices is not None:
                idx = r.accessor(prim.indices, place + ".indices").ravel()
                if len(idx) and (idx.min() < 0 or idx.max() >= n):
                    r.fail(f"an index is {int(idx.max())} but there are {n} vertices", place + ".indices")
            else:
                idx = np.arange(n)
            tris = _triangles(mode, idx) if mode != 0 else None
            uv = attr("TEXCOORD_0", 2)
            if uv is not None:
                uv = np.stack([uv[:, 0], 1.0 - uv[:, 1]], 1)   # glTF's v runs down the image
            color = attr("COLOR_0", 4) if getattr(attrs, "COLOR_0", None) is not None and \
                r.item("accessors", attrs.COLOR_0, place).type == "VEC4" else attr("COLOR_0", 3)
            material = self._material(prim.material, place)
            if color is not None:
                color = color * material.diffuse[:color.shape[1]]      # COLOR_0 multiplies baseColor
            name = gm.name if len(gm.primitives) == 1 else f"{gm.name or 'mesh'}.{k}"
            try:
                if mode == 0:
                    mesh = self._points(pos, idx, attr("NORMAL", 3), uv, color, material, name)
                else:
                    mesh = Mesh(pos, tris, normals=attr("NORMAL", 3), texcoords=uv, colors=color,
                                tangents=attr("TANGENT", 4), material=material, name=name)
            except ValueError as e:
                r.fail(str(e), place)
            meshes.append(mesh)
        self._meshes[index] = meshes
        return meshes

    @staticmethod
    def _points(pos, idx, normals, uv, color, material, name):
        """A POINTS primitive as a point mesh (1 pixel each; glTF has no point size): its
        indexed vertices, unlit where it has no normals (nothing to light them by)."""
        from ..scene import Mesh
        pick = (lambda a: None if a is None else a[idx])
        if normals is None:
            material = material.copy(lit=False)
        return Mesh(pos[idx], normals=pick(normals), texcoords=pick(uv), colors=pick(color), material=material,
                    name=name, mode="points")

    def _material(self, index, place):
        from ..scene import Material
        if index is None:
            # glTF 2.0 section 3.9.6: no material is metallic 1, roughness 1, white -- a shape
            # with no material is meant to show, so it keeps the dielectric mapping it always had
            return Material(diffuse=(1.0, 1.0, 1.0), ambient=(1.0, 1.0, 1.0), specular=(0.04, 0.04, 0.04),
                            shininess=0.0, metallic=1.0, roughness=1.0, name="glTF default")
        if index in self._materials:
            return self._materials[index]
        r = self.r
        gm = r.item("materials", index, place)
        where = f"materials[{index}]"
        pbr = gm.pbrMetallicRoughness
        base = np.array(pbr.baseColorFactor if pbr and pbr.baseColorFactor else [1.0, 1.0, 1.0, 1.0], np.float64)
        metallic = float(pbr.metallicFactor if pbr and pbr.metallicFactor is not None else 1.0)
        roughness = float(pbr.roughnessFactor if pbr and pbr.roughnessFactor is not None else 1.0)
        mode = (gm.alphaMode or "OPAQUE").lower()
        if mode not in ("opaque", "mask", "blend"):
            r.fail(f"unknown alphaMode {gm.alphaMode!r}", where)
        textures = {}
        if pbr is not None:
            textures = dict(
                base_color_texture=r.texture(pbr.baseColorTexture, where + ".pbrMetallicRoughness.baseColorTexture"),
                metallic_roughness_texture=r.texture(pbr.metallicRoughnessTexture,
                                                     where + ".pbrMetallicRoughness.metallicRoughnessTexture"))
        try:
            m = Material.from_metallic_roughness(
                base, metallic, roughness, emissive=gm.emissiveFactor or (0.0, 0.0, 0.0), pbr=self.pbr,
                name=gm.name, alpha_mode=mode, alpha_cutoff=gm.alphaCutoff if gm.alphaCutoff is not None else 0.5,
                double_sided=bool(gm.doubleSided), **textures)
        except ValueError as e:
            r.fail(str(e), where)
        m.normal_texture = r.texture(gm.normalTexture, where + ".normalTexture")
        if gm.normalTexture is not None and gm.normalTexture.scale is not None:
            m.normal_scale = float(gm.normalTexture.scale)      # the tangent-space xy scale
        m.occlusion_texture = r.texture(gm.occlusionTexture, where + ".occlusionTexture")
        m.emission_texture = r.texture(gm.emissiveTexture, where + ".emissiveTexture")
        self._materials[index] = m
        return m

    def _camera(self, index, world):
        from ..scene import OrthographicCamera, PerspectiveCamera
        r = self.r
        cam = r.item("cameras", index, "nodes")
        where = f"cameras[{index}]"
        try:
            if cam.type == "perspective" and cam.perspective is not None:
                p = cam.perspective
                far = p.zfar if p.zfar is not None else max(1e3 * p.znear, 1e3)
                return PerspectiveCamera(fov=math.degrees(p.yfov), near=p.znear, far=far, aspect=p.aspectRatio,
                                         pose=_rigid(world))
            if cam.type == "orthographic" and cam.orthographic is not None:
                o = cam.orthographic
                return OrthographicCamera(height=2 * o.ymag, width=2 * o.xmag, near=max(o.znear, 1e-6) if o.znear else 1e-6,
                                          far=o.zfar, pose=_rigid(world))
        except (TypeError, ValueError) as e:
            r.fail(f"camera parameters are invalid ({e})", where)
        r.fail(f"camera type {cam.type!r} has no matching parameters", where)

    def _light(self, index, world, place):
        from ..scene import DirectionalLight, PointLight, SpotLight
        from ..scene.light import spot_exponent_for_cone
        r = self.r
        lights = ((self.doc.extensions or {}).get("KHR_lights_punctual") or {}).get("lights") or []
        if not isinstance(index, int) or not 0 <= index < len(lights):
            r.fail(f"refers to light {index!r} but KHR_lights_punctual has {len(lights)}", place)
        L = lights[index]
        where = f"extensions.KHR_lights_punctual.lights[{index}]"
        color = np.asarray(L.get("color", [1.0, 1.0, 1.0]), np.float64)
        intensity = float(L.get("intensity", 1.0))
        if color.shape != (3,) or intensity < 0:
            r.fail("light color must be 3 numbers and intensity >= 0", where)
        position = world[:3, 3]
        direction = world[:3, :3] @ np.array([0.0, 0.0, -1.0])
        kind = L.get("type")
        if kind == "directional":
            return DirectionalLight(direction, color=color * intensity, name=L.get("name"))
        if intensity == 0:
            return None
        params = dict(color=color, attenuation=(0.0, 0.0, 1.0 / intensity), name=L.get("name"))
        if kind == "point":
            return PointLight(position, **params)
        if kind == "spot":
            spot = L.get("spot") or {}
            inner = math.degrees(spot.get("innerConeAngle", 0.0))
            outer = math.degrees(spot.get("outerConeAngle", math.pi / 4))
            return SpotLight(position, direction, spot_cutoff=min(outer, 90.0),
                             spot_exponent=spot_exponent_for_cone(inner, outer), **params)
        r.fail(f"unknown light type {kind!r}", where)


def _rigid(world):
    """A node's world matrix without its scale (glTF: cameras ignore scale)."""
    m = world.copy()
    for k in range(3):
        n = np.linalg.norm(m[:3, k])
        if n > 0:
            m[:3, k] /= n
    return m


def _triangles(mode, idx):
    if mode == 4:
        return idx[:len(idx) // 3 * 3].reshape(-1, 3)
    if len(idx) < 3:
        return np.zeros((0, 3), np.int64)
    k = np.arange(len(idx) - 2)
    if mode == 5:      # strip: odd triangles swap their first two corners
        a, b = np.where(k % 2 == 0, idx[k], idx[k + 1]), np.where(k % 2 == 0, idx[k + 1], idx[k])
        return np.stack([a, b, idx[k + 2]], 1)
    return np.stack([np.full(len(k), idx[0]), idx[k + 1], idx[k + 2]], 1)
