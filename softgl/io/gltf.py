"""glTF 2.0 (``.gltf`` with its ``.bin`` and images, or ``.glb``) through pygltflib.

pygltflib (a maintained, dataclass model of the glTF JSON and the GLB container) reads the
file; this module turns accessors into arrays and the document into a
:class:`softgl.scene.Scene`: the default scene's node hierarchy (``matrix`` or TRS),
meshes (TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN primitives, and POINTS as point meshes of
1 pixel, unlit without normals; POSITION, NORMAL, TEXCOORD_0,
COLOR_0, TANGENT; indices), the first camera met in the hierarchy, KHR_materials_unlit, KHR_lights_punctual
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
import math
import os

import numpy as np

from .common import LoadError, reading, warn
from .files import (FileRefused, MAX_FILE_BYTES, MAX_NODE_DEPTH, decoded_base64_size, open_regular_file,
                    read_image, read_regular_file, resolve_reference)

COMPONENTS = {5120: np.int8, 5121: np.uint8, 5122: np.int16, 5123: np.uint16, 5125: np.uint32, 5126: np.float32}
WIDTHS = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT2": 4, "MAT3": 9, "MAT4": 16}
MODES_DRAWN = {0: "points", 4: "triangles", 5: "triangle strip", 6: "triangle fan"}
WRAP = {33071: "clamp_to_edge", 33648: "mirrored_repeat", 10497: "repeat"}
FILTER = {9728: "nearest", 9729: "linear", 9984: "nearest_mipmap_nearest", 9985: "linear_mipmap_nearest",
          9986: "nearest_mipmap_linear", 9987: "linear_mipmap_linear"}


class _Reader:
    """Buffers, accessors and images of one glTF document."""

    def __init__(self, path, doc, allowed=()):
        self.path, self.doc, self.allowed = path, doc, tuple(allowed)
        self.base = os.path.dirname(path)
        self._buffers = {}
        self._textures = {}

    def fail(self, problem, place):
        raise LoadError(self.path, problem, place)

    def integer(self, value, what, place, minimum=0, maximum=None):
        """``value`` as an int in [minimum, maximum], or a LoadError naming ``what``."""
        if isinstance(value, bool) or not isinstance(value, int):
            self.fail(f"{what} must be an integer, got {_shown(value)}", place)
        if value < minimum or (maximum is not None and value > maximum):
            bound = f">= {minimum}" if maximum is None else f"in [{minimum}, {maximum}]"
            self.fail(f"{what} must be {bound}, got {value}", place)
        return value

    def numbers(self, value, what, place, sizes):
        """``value`` as a finite float64 array of one of the lengths ``sizes``."""
        try:
            a = np.asarray(value, np.float64)
        except (TypeError, ValueError):
            a = None
        if a is None or a.ndim != 1 or len(a) not in sizes or not np.all(np.isfinite(a)):
            self.fail(f"{what} must be {' or '.join(map(str, sizes))} finite numbers, got {_shown(value)}", place)
        return a

    def item(self, collection, index, place):
        items = getattr(self.doc, collection) or []
        if not isinstance(index, int) or not 0 <= index < len(items):
            self.fail(f"refers to {collection}[{index}], but the file has {len(items)}", place)
        return items[index]

    def buffer(self, index, place):
        if index not in self._buffers:
            buf = self.item("buffers", index, place)
            where = f"buffers[{index}]"
            length = self.integer(buf.byteLength, "byteLength", where, 1, MAX_FILE_BYTES)
            uri = buf.uri
            if uri is None:
                blob = self.doc.binary_blob()
                if blob is None:
                    self.fail("buffer has no uri and the file has no GLB binary chunk", f"buffers[{index}]")
                data = bytes(blob)
            elif uri.startswith("data:"):
                data = self.data_uri(uri, f"buffers[{index}]")
            else:
                data = self.external_file(uri, where, length)
            if len(data) < length:
                self.fail(f"buffer holds {len(data)} bytes but byteLength says {buf.byteLength} (truncated?)",
                          f"buffers[{index}]")
            self._buffers[index] = data
        return self._buffers[index]

    def external_file(self, uri, place, length):
        """The bytes of a buffer file the document names, checked to hold ``length`` bytes
        before it is read."""
        try:
            file = resolve_reference(self.base, uri, self.allowed, uri=True)
            f, size = open_regular_file(file, MAX_FILE_BYTES)
            with f:
                if size < length:
                    self.fail(f"buffer file holds {size} bytes but byteLength says {length} (truncated?)", place)
                return f.read(size)
        except FileRefused as e:
            self.fail(f"buffer file not read: {e}", place)
        except FileNotFoundError:
            self.fail(f"buffer file {_shown(uri)} not found", place)
        except OSError as e:
            self.fail(f"buffer file {_shown(uri)} cannot be read ({e.strerror})", place)

    def data_uri(self, uri, place):
        """The bytes of a buffer's base64 ``data:`` URI (:func:`_data_uri_bytes`)."""
        try:
            return _data_uri_bytes(uri)
        except ValueError as e:
            self.fail(str(e), place)

    def view_bytes(self, index, place):
        view = self.item("bufferViews", index, place)
        where = f"bufferViews[{index}]"
        start = self.integer(view.byteOffset or 0, "byteOffset", where)
        length = self.integer(view.byteLength, "byteLength", where, 1)
        stride = view.byteStride
        if stride is not None:
            # glTF 2.0 section 5.11: byteStride is 4 to 252, a multiple of 4
            self.integer(stride, "byteStride", where, 4, 252)
            if stride % 4:
                self.fail(f"byteStride must be a multiple of 4, got {stride}", where)
        data = self.buffer(view.buffer, where)
        end = start + length
        if end > len(data):
            self.fail(f"bufferView runs past the end of its buffer ({end} > {len(data)} bytes)", where)
        return memoryview(data)[start:end], stride, start

    def accessor(self, index, place):
        """The accessor's elements as ``(count, width)`` float64 (normalised integers scaled
        to [0, 1] or [-1, 1]) or, for indices, int64."""
        acc = self.item("accessors", index, place)
        where = f"accessors[{index}]"
        dtype = COMPONENTS.get(acc.componentType) if isinstance(acc.componentType, int) else None
        width = WIDTHS.get(acc.type) if isinstance(acc.type, str) else None
        if dtype is None or width is None:
            self.fail(f"unknown componentType {_shown(acc.componentType)} or type {_shown(acc.type)}", where)
        dtype = np.dtype(dtype).newbyteorder("<")
        count = self.integer(acc.count, "count", where, 1)
        elem = dtype.itemsize * width
        offset = self.integer(acc.byteOffset or 0, "byteOffset", where)
        if offset % dtype.itemsize:
            self.fail(f"byteOffset {offset} is not a multiple of the component size {dtype.itemsize}", where)
        if acc.bufferView is None:
            if count * width * 8 > MAX_FILE_BYTES:
                self.fail(f"count {count} is too large for an accessor without a bufferView", where)
            out = np.zeros((count, width), dtype)
        else:
            data, stride, view_offset = self.view_bytes(acc.bufferView, where)
            if (offset + view_offset) % dtype.itemsize:
                self.fail("the accessor's data is not aligned to its component size", where)
            stride = stride or elem
            if stride < elem:
                self.fail(f"byteStride {stride} is smaller than an element ({elem} bytes)", where)
            # bounds before any allocation: count is checked against the bytes that exist
            need = offset + stride * (count - 1) + elem
            if need > len(data):
                self.fail(f"needs {need} bytes of its bufferView but it has {len(data)} (truncated?)", where)
            raw = np.frombuffer(data, np.uint8, count=need - offset, offset=offset)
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
        place = where + ".sparse"
        count = self.integer(sp.count, "count", place, 1, len(out))
        if sp.indices is None or sp.values is None:
            self.fail("sparse needs indices and values", place)
        if sp.indices.componentType not in (5121, 5123, 5125):
            self.fail(f"sparse indices componentType must be 5121, 5123 or 5125, got "
                      f"{_shown(sp.indices.componentType)}", place + ".indices")
        idx_dtype = np.dtype(COMPONENTS[sp.indices.componentType]).newbyteorder("<")

        def block(part, name, dt, n):
            data, _, _ = self.view_bytes(part.bufferView, f"{place}.{name}")
            off = self.integer(part.byteOffset or 0, "byteOffset", f"{place}.{name}")
            if off + n * dt.itemsize > len(data):
                self.fail(f"needs {off + n * dt.itemsize} bytes of its bufferView but it has {len(data)}",
                          f"{place}.{name}")
            return np.frombuffer(data, dt, count=n, offset=off)
        idx = block(sp.indices, "indices", idx_dtype, count)
        vals = block(sp.values, "values", dtype, count * width)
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
            result = _image_texture(self.path, bytes(self.view_bytes(img.bufferView, place)[0]), place, sampler)
        elif img.uri and img.uri.startswith("data:"):
            try:
                data = _data_uri_bytes(img.uri)
            except ValueError as e:     # as for an image file: a warning, and the colours stay
                warn(self.path, f"embedded image not read ({e}); drawing without it", place)
                data = None
            result = None if data is None else _image_texture(self.path, data, place, sampler)
        elif img.uri:
            result = load_texture(self.path, img.uri, place, allowed=self.allowed, uri=True, **sampler)
        else:
            self.fail("image has neither a uri nor a bufferView", place)
        self._textures[index] = result
        return result


def _data_uri_bytes(uri):
    """The bytes of a base64 ``data:`` URI, its decoded size bounded from its length
    (:data:`MAX_FILE_BYTES`, the limit of a buffer or image file) before it is decoded;
    a ValueError (FileRefused when too large) says what is wrong."""
    header, comma, payload = uri.partition(",")
    if not comma or not header.endswith(";base64"):
        raise ValueError("data URI is not base64 (data:[type];base64,...)")
    if decoded_base64_size(len(payload)) > MAX_FILE_BYTES:
        raise FileRefused(f"data URI of {len(payload)} characters decodes to more than {MAX_FILE_BYTES} bytes; "
                          f"at most {MAX_FILE_BYTES} are read")
    try:
        return base64.b64decode(payload)
    except ValueError:
        raise ValueError("data URI is not base64") from None


def _image_texture(path, data, place, sampler):
    from ..scene import Texture
    try:
        data = read_image(data, formats=None)
    except ValueError as e:          # FileRefused too: an image too large to decode
        warn(path, f"embedded image not read ({e}); drawing without it", place)
        return None
    return Texture(data, **sampler)


def _shown(value):
    """A value from the document for an error message: short and on one line."""
    text = repr(value)
    return text if len(text) <= 40 else text[:37] + "..."


def load_gltf(path, pbr=False, allow=()):
    """Read a ``.gltf`` or ``.glb`` file into a :class:`softgl.scene.Scene`.

    ``pbr=True`` keeps the materials physically based: the ``gltf_pbr`` model (Appendix B)
    lit per pixel, the base colour as the diffuse colour, with the metallic-roughness,
    occlusion, normal and emissive textures. The default maps them onto GL's Phong model.

    Buffers and images are read from the file's folder and the folders in ``allow``, as
    :mod:`softgl.io.files` says; byteStride, byteOffset, count and componentType are checked
    as glTF 2.0 section 5 requires before anything is allocated.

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
    with reading(path):
        raw = read_regular_file(path)       # the checked file's bytes, not its path, to pygltflib
    try:
        with _w.catch_warnings():
            _w.simplefilter("ignore")
            if raw[:4] == b"glTF" or path.lower().endswith(".glb"):
                doc = pygltflib.GLTF2.load_from_bytes(raw)
            else:
                doc = pygltflib.GLTF2.gltf_from_json(raw.decode("utf-8"))
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        raise LoadError(path, f"is not valid glTF JSON ({e})") from None
    except RecursionError:
        raise LoadError(path, "is not a readable glTF file (its JSON is nested too deeply)") from None
    except Exception as e:      # pygltflib raises struct.error, KeyError, TypeError ... on bad input
        raise LoadError(path, f"is not a readable glTF/GLB file ({type(e).__name__}: {e})") from None
    if doc is None:
        raise LoadError(path, "is not a readable glTF/GLB file (no JSON chunk)")
    version = getattr(doc.asset, "version", None) if doc.asset else None
    if version is None or not str(version).startswith("2"):
        raise LoadError(path, f"is glTF version {version!r}; only 2.x is read", "asset.version")
    return _Builder(_Reader(path, doc, allow), pbr).scene()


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
        if len(seen) >= MAX_NODE_DEPTH:
            r.fail(f"the node hierarchy is deeper than {MAX_NODE_DEPTH} levels", f"nodes[{index}]")
        seen = seen | {index}
        node = r.item("nodes", index, place)
        where = f"nodes[{index}]"
        if node.matrix is not None:
            m = r.numbers(node.matrix, "matrix", where, (16,))
            local = m.reshape(4, 4).T                      # column-major
        else:
            local = np.eye(4)
            if node.translation is not None:
                local = local @ T.translate(r.numbers(node.translation, "translation", where, (3,)))
            if node.rotation is not None:
                q = r.numbers(node.rotation, "rotation", where, (4,))
                if not np.linalg.norm(q) > 1e-12:
                    r.fail("rotation is a zero quaternion", where)
                local = local @ T.quaternion(q / np.linalg.norm(q))
            if node.scale is not None:
                local = local @ T.scale(r.numbers(node.scale, "scale", where, (3,)))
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
            if isinstance(attrs, dict) or attrs is None:       # pygltflib keeps an empty or odd table as a dict
                from types import SimpleNamespace
                attrs = SimpleNamespace(**{k: v for k, v in (attrs or {}).items() if isinstance(k, str)})
            if getattr(attrs, "POSITION", None) is None:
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
        base = r.numbers(pbr.baseColorFactor if pbr and pbr.baseColorFactor is not None else [1.0, 1.0, 1.0, 1.0],
                         "baseColorFactor", where + ".pbrMetallicRoughness", (4,))
        metallic = float(r.numbers([pbr.metallicFactor if pbr and pbr.metallicFactor is not None else 1.0],
                                   "metallicFactor", where + ".pbrMetallicRoughness", (1,))[0])
        roughness = float(r.numbers([pbr.roughnessFactor if pbr and pbr.roughnessFactor is not None else 1.0],
                                    "roughnessFactor", where + ".pbrMetallicRoughness", (1,))[0])
        emissive = r.numbers(gm.emissiveFactor if gm.emissiveFactor is not None else (0.0, 0.0, 0.0),
                             "emissiveFactor", where, (3,))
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
                base, metallic, roughness, emissive=emissive, pbr=self.pbr,
                name=gm.name, alpha_mode=mode, alpha_cutoff=gm.alphaCutoff if gm.alphaCutoff is not None else 0.5,
                double_sided=bool(gm.doubleSided), **textures)
        except ValueError as e:
            r.fail(str(e), where)
        m.normal_texture = r.texture(gm.normalTexture, where + ".normalTexture")
        if gm.normalTexture is not None and gm.normalTexture.scale is not None:
            m.normal_scale = float(gm.normalTexture.scale)      # the tangent-space xy scale
        m.occlusion_texture = r.texture(gm.occlusionTexture, where + ".occlusionTexture")
        m.emission_texture = r.texture(gm.emissiveTexture, where + ".emissiveTexture")
        if "KHR_materials_unlit" in (getattr(gm, "extensions", None) or {}):
            m.update(lit=False, diffuse=base)       # the base colour (times its texture), no lighting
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
        if not isinstance(L, dict):
            r.fail(f"a light must be an object, got {_shown(L)}", where)
        color = r.numbers(L.get("color", [1.0, 1.0, 1.0]), "light color", where, (3,))
        intensity = float(r.numbers([L.get("intensity", 1.0)], "intensity", where, (1,))[0])
        if intensity < 0:
            r.fail("light intensity must be >= 0", where)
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
            if not isinstance(spot, dict):
                r.fail(f"spot must be an object, got {_shown(spot)}", where)
            inner, outer = np.degrees(r.numbers([spot.get("innerConeAngle", 0.0), spot.get("outerConeAngle", math.pi / 4)],
                                                "innerConeAngle and outerConeAngle", where + ".spot", (2,)))
            if not 0 <= inner <= outer <= 90:
                r.fail("spot cone angles must satisfy 0 <= innerConeAngle <= outerConeAngle <= pi/2", where + ".spot")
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
