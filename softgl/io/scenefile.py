"""Scene files: a whole picture as plain data (TOML or JSON), checked against a JSON Schema.

::

    [render]
    width = 800
    height = 600
    outputs = ["color", "depth"]
    background = [0.1, 0.1, 0.12]

    [camera]                       # or omit: the scene is framed automatically
    type = "perspective"           # "orthographic" (height), "intrinsics" (fx, fy, cx, cy, image_size)
    position = [0, 1.5, 5]
    target = [0, 0.5, 0]
    fov = 40

    [[lights]]
    type = "point"                 # "directional", "spot", "ambient"
    position = [3, 4, 5]
    color = [1, 0.95, 0.9]

    [fog]
    mode = "linear"
    start = 4
    end = 12
    color = [0.1, 0.1, 0.12]

    [[objects]]
    file = "teapot.obj"            # relative to this file; or primitive = "sphere" with params
    translate = [0, 0.5, 0]
    rotate = [30, 0, 1, 0]         # degrees about an axis
    scale = 1.5
    material = { specular = [1, 1, 1], shininess = 60 }   # overrides every mesh of the object

Every table rejects keys it does not know; an error names the file and the place
(``objects[1].material.shinines``).
"""
import json
import os

import numpy as np

from .common import LoadError, reading
from .files import MAX_NODE_DEPTH, FileRefused, read_image, read_regular_file, resolve_reference
from ..scene.material import SHADINGS

NUMBER = {"type": "number"}
VEC3 = {"type": "array", "items": NUMBER, "minItems": 3, "maxItems": 3}
COLOR = {"type": "array", "items": NUMBER, "minItems": 3, "maxItems": 4}
TEXTURE = {"oneOf": [{"type": "string"}, {
    "type": "object", "additionalProperties": False, "required": ["file"],
    "properties": {"file": {"type": "string"}, "wrap": {"type": ["string", "array"]}, "min_filter": {"type": "string"},
                   "mag_filter": {"type": "string"}, "env": {"type": "string"}, "env_color": COLOR,
                   "border_color": COLOR, "anisotropy": NUMBER,
                   "offset": {"type": "array", "items": NUMBER, "minItems": 2, "maxItems": 2},
                   "scale": {"type": "array", "items": NUMBER, "minItems": 2, "maxItems": 2}}}]}
MATERIAL = {"type": "object", "additionalProperties": False, "properties": {
    "name": {"type": "string"}, "color": COLOR, "ambient": COLOR, "diffuse": COLOR, "specular": COLOR,
    "emission": COLOR, "shininess": NUMBER, "alpha": NUMBER, "alpha_mode": {"enum": ["opaque", "mask", "blend"]},
    "alpha_cutoff": NUMBER, "double_sided": {"type": "boolean"}, "shading": {"enum": list(SHADINGS)},
    "lit": {"type": "boolean"}, "bump_scale": NUMBER, "metallic": NUMBER, "roughness": NUMBER,
    "model": {"enum": ["lambert", "phong", "blinn_phong", "oren_nayar", "minnaert", "cook_torrance", "gltf_pbr",
                       "wrap", "toon", "gooch"]},
    "sigma": NUMBER, "minnaert_k": NUMBER, "distribution": {"enum": ["ggx", "beckmann"]}, "wrap": NUMBER,
    "scatter_color": COLOR, "toon_bands": {"type": "integer"}, "outline": NUMBER, "outline_color": COLOR,
    "gooch_warm": COLOR, "gooch_cool": COLOR, "gooch_alpha": NUMBER, "gooch_beta": NUMBER, "normal_scale": NUMBER,
    "reflection": NUMBER, "ior": NUMBER,
    **{slot: TEXTURE for slot in ("diffuse_texture", "alpha_texture", "specular_texture", "emission_texture",
                                  "normal_texture", "bump_texture", "metallic_roughness_texture",
                                  "occlusion_texture")}}}
SCHEMA = {
    "type": "object", "additionalProperties": False,
    "properties": {
        "render": {"type": "object", "additionalProperties": False, "properties": {
            "width": {"type": "integer", "minimum": 1, "maximum": 16384},
            "height": {"type": "integer", "minimum": 1, "maximum": 16384},
            "outputs": {"type": "array", "items": {"enum": ["color", "depth", "normals", "ids"]}},
            "background": COLOR, "ambient": COLOR, "local_viewer": {"type": "boolean"},
            "supersample": {"type": "integer", "minimum": 1, "maximum": 4},
            "multisample": {"type": "integer", "minimum": 1, "maximum": 4},
            "tone_mapping": {"enum": ["clamp", "reinhard", "aces"]}, "exposure": NUMBER, "srgb": {"type": "boolean"}}},
        "environment": {"type": "object", "additionalProperties": False, "required": ["file"], "properties": {
            "file": {"type": "string"}, "intensity": NUMBER, "background": {"type": "boolean"}}},
        "ambient_occlusion": {"type": "object", "additionalProperties": False, "properties": {
            "radius": NUMBER, "samples": {"type": "integer"}, "strength": NUMBER}},
        "shadows": {"type": "object", "additionalProperties": False, "properties": {
            "size": {"type": "integer"}, "pcf": {"type": "integer"}, "bias": NUMBER}},
        "camera": {"type": "object", "additionalProperties": False, "properties": {
            "type": {"enum": ["perspective", "orthographic", "intrinsics"]},
            "position": VEC3, "target": VEC3, "up": VEC3, "fov": NUMBER, "near": NUMBER, "far": NUMBER,
            "height": NUMBER, "fx": NUMBER, "fy": NUMBER, "cx": NUMBER, "cy": NUMBER,
            "image_size": {"type": "array", "items": {"type": "integer"}, "minItems": 2, "maxItems": 2}}},
        "lights": {"type": "array", "items": {"type": "object", "additionalProperties": False, "required": ["type"],
                                              "properties": {
            "type": {"enum": ["directional", "point", "spot", "ambient"]}, "name": {"type": "string"},
            "color": COLOR, "diffuse": COLOR, "specular": COLOR, "ambient": COLOR, "direction": VEC3,
            "position": VEC3, "attenuation": VEC3, "spot_cutoff": NUMBER, "spot_exponent": NUMBER,
            "frame": {"enum": ["world", "camera"]}, "shadows": {"type": "boolean"}}}},
        "fog": {"type": "object", "additionalProperties": False, "properties": {
            "mode": {"enum": ["linear", "exp", "exp2"]}, "color": COLOR, "start": NUMBER, "end": NUMBER,
            "density": NUMBER}},
        "objects": {"type": "array", "items": {
            "type": "object", "additionalProperties": False,
            "oneOf": [{"required": ["file"]}, {"required": ["primitive"]}],
            "properties": {
                "file": {"type": "string"},
                "primitive": {"enum": ["sphere", "cube", "plane", "torus", "cylinder", "teapot"]},
                "params": {"type": "object", "additionalProperties": NUMBER},
                "name": {"type": "string"}, "id": {"type": "integer", "minimum": 1},
                "translate": VEC3, "rotate": {"type": "array", "items": NUMBER, "minItems": 4, "maxItems": 4},
                "scale": {"oneOf": [NUMBER, VEC3]},
                "matrix": {"type": "array", "items": {"type": "array", "items": NUMBER, "minItems": 4, "maxItems": 4},
                           "minItems": 4, "maxItems": 4},
                "material": MATERIAL}}},
    },
}


def _place(path_items):
    out = ""
    for p in path_items:
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else str(p))
    return out or "top level"


def _schema_error(path, error):
    import jsonschema
    # the deepest, most specific error: an unknown key, a wrong type, a value out of range
    best = jsonschema.exceptions.best_match([error])
    place = _place(best.absolute_path)
    if best.validator == "additionalProperties":
        known = sorted(best.schema.get("properties", {}))
        extra = sorted(set(best.instance) - set(known))
        return LoadError(path, f"unknown key {extra[0]!r}" + (f"; known keys: {', '.join(known)}" if known else ""),
                         f"{place}.{extra[0]}" if place != "top level" else extra[0])
    if best.validator == "oneOf" and isinstance(best.instance, dict) and "objects" in place:
        return LoadError(path, "an object needs exactly one of 'file' or 'primitive'", place)
    return LoadError(path, best.message, place)


def read(path):
    """The scene file's data (a dict), parsed and checked against :data:`SCHEMA`."""
    import jsonschema
    path = os.fspath(path)
    with reading(path):
        raw = read_regular_file(path)
    try:
        data = _parse(path, raw)
    except RecursionError:
        raise LoadError(path, "is nested too deeply to read") from None
    validator = jsonschema.Draft202012Validator(SCHEMA)
    try:
        errors = sorted(validator.iter_errors(data), key=lambda e: list(map(str, e.absolute_path)))
    except RecursionError:
        raise LoadError(path, "is nested too deeply to check") from None
    if errors:
        raise _schema_error(path, errors[0])
    return data


def _parse(path, raw):
    if path.lower().endswith(".toml"):
        import tomllib
        try:
            return tomllib.loads(raw.decode("utf-8"))
        except (tomllib.TOMLDecodeError, UnicodeDecodeError) as e:
            raise LoadError(path, f"is not valid TOML ({' '.join(str(e).split())})") from None
    try:
        return json.loads(raw.decode("utf-8"))
    except json.JSONDecodeError as e:
        raise LoadError(path, f"is not valid JSON ({e.msg})", f"{e.lineno}:{e.colno}") from None
    except UnicodeDecodeError:
        raise LoadError(path, "is not UTF-8 text") from None


def load_scene_file(path, allow=(), _parents=()):
    """A :class:`softgl.scene.Scene` from a scene file; its ``render`` table is kept as
    ``scene.render_settings`` (width, height, outputs).

    Objects, textures and the environment are read from the scene file's folder and the
    folders in ``allow`` (:mod:`softgl.io.files`); a scene file may name another scene
    file, but not one that leads back to itself, and not deeper than
    :data:`softgl.io.files.MAX_NODE_DEPTH` files.
    """
    from ..scene import (AmbientLight, DirectionalLight, Fog, IntrinsicsCamera, Mesh, Node, OrthographicCamera,
                         PerspectiveCamera, PointLight, Scene, SpotLight, transform as T)
    from . import _load
    path = os.fspath(path)
    real = os.path.realpath(path)
    if real in _parents:
        raise LoadError(path, "includes itself (through the objects' files)")
    if len(_parents) >= MAX_NODE_DEPTH:
        raise LoadError(path, f"scene files name scene files more than {MAX_NODE_DEPTH} deep")
    data = read(path)
    base = os.path.dirname(path)
    allow = tuple(allow)

    def reference(ref, place):
        try:
            return resolve_reference(base, ref, allow)
        except FileRefused as e:
            raise LoadError(path, str(e), place) from None
    settings = data.get("render", {})

    def build(place, fn, *args, **kwargs):
        try:
            return fn(*args, **kwargs)
        except (ValueError, TypeError) as e:
            raise LoadError(path, str(e), place) from None

    scene = build("render", Scene, background=settings.get("background", (0.0, 0.0, 0.0, 1.0)),
                  ambient=settings.get("ambient", (0.2, 0.2, 0.2, 1.0)),
                  local_viewer=settings.get("local_viewer", True), name=os.path.basename(path))
    scene.render_settings = {k: settings[k] for k in ("width", "height", "outputs", "supersample", "multisample")
                             if k in settings}
    for key in ("tone_mapping", "exposure", "srgb"):
        if key in settings:
            setattr(scene, key, settings[key])
    if "environment" in data:
        from ..scene.environment import Environment
        env = data["environment"]
        try:
            image = read_image(reference(env["file"], "environment.file"))
        except FileNotFoundError:
            raise LoadError(path, "no such file", "environment.file") from None
        except (OSError, ValueError) as e:
            raise LoadError(path, f"{env['file'][:80]!r} not read ({' '.join(str(e).split())[:200]})",
                            "environment.file") from None
        scene.environment = build("environment", Environment, image,
                                  intensity=env.get("intensity", 1.0), background=env.get("background", True))
    if "ambient_occlusion" in data:
        from ..scene.settings import AmbientOcclusion
        scene.ambient_occlusion = build("ambient_occlusion", AmbientOcclusion, **data["ambient_occlusion"])
    if "shadows" in data:
        from ..scene.settings import ShadowSettings
        scene.shadow_settings = build("shadows", ShadowSettings, **data["shadows"])
    cam = data.get("camera")
    if cam is not None:
        kind = cam.get("type", "perspective")
        clip = {k: cam[k] for k in ("near", "far") if k in cam}
        if kind == "perspective":
            camera = build("camera", PerspectiveCamera, fov=cam.get("fov", 45.0), **clip)
        elif kind == "orthographic":
            camera = build("camera", OrthographicCamera, height=cam.get("height", 2.0), **clip)
        else:
            missing = [k for k in ("fx", "fy", "cx", "cy", "image_size") if k not in cam]
            if missing:
                raise LoadError(path, f"an intrinsics camera needs {', '.join(missing)}", "camera")
            camera = build("camera", IntrinsicsCamera, cam["fx"], cam["fy"], cam["cx"], cam["cy"],
                           *cam["image_size"], **clip)
        build("camera", camera.look_at, cam.get("position", (0.0, 0.0, 5.0)), cam.get("target", (0.0, 0.0, 0.0)),
              cam.get("up", (0.0, 1.0, 0.0)))
        scene.camera = camera
    kinds = {"directional": DirectionalLight, "point": PointLight, "spot": SpotLight}
    for i, spec in enumerate(data.get("lights", [])):
        params = {k: v for k, v in spec.items() if k != "type"}
        if spec["type"] == "ambient":
            scene.add(build(f"lights[{i}]", AmbientLight, **{k: v for k, v in params.items() if k in ("color", "name")}))
        else:
            scene.add(build(f"lights[{i}]", kinds[spec["type"]], **params))
    if "fog" in data:
        scene.fog = build("fog", Fog, **data["fog"])
    for i, obj in enumerate(data.get("objects", [])):
        place = f"objects[{i}]"
        world = np.eye(4)
        if "matrix" in obj:
            world = np.asarray(obj["matrix"], np.float64)
        if "translate" in obj:
            world = world @ T.translate(obj["translate"])
        if "rotate" in obj:
            world = world @ build(place + ".rotate", T.rotate, obj["rotate"][0], obj["rotate"][1:])
        if "scale" in obj:
            world = world @ build(place + ".scale", T.scale, obj["scale"])
        node = Node(transform=world, name=obj.get("name"))
        overrides = obj.get("material")
        if "file" in obj:
            file = reference(obj["file"], place + ".file")
            try:
                sub = _load(file, False, (*allow, base or "."), (*_parents, real))
            except LoadError as e:
                raise LoadError(path, str(e), place) from None
            for child in sub.root.children:
                node.add(child)
            if sub.camera is not None and scene.camera is None and cam is None:
                scene.camera = sub.camera
            if "lights" not in data:          # the file's own lights, unless this file names lights
                scene.lights.extend(sub.lights)
            meshes = [n.mesh for n, _ in node.walk() if n.mesh is not None]
        else:
            mesh = build(place + ".params", getattr(Mesh, obj["primitive"]), **obj.get("params", {}))
            mesh.name = obj.get("name", obj["primitive"])
            node.mesh = mesh
            meshes = [mesh]
        if overrides:
            material_params = _material_params(path, allow, overrides, place + ".material")
            for mesh in meshes:
                mesh.material = build(place + ".material", mesh.material.copy, **material_params)
        if "id" in obj:          # one object id for every mesh of the object
            for n, _ in node.walk():
                n.id = obj["id"] if n.mesh is not None else None
        scene.add(node)
    return scene


def _material_params(path, allow, spec, place):
    from .common import load_texture
    params = {}
    for key, value in spec.items():
        if key.endswith("_texture"):
            if isinstance(value, str):
                value = {"file": value}
            options = {k: v for k, v in value.items() if k != "file"}
            params[key] = load_texture(path, value["file"], f"{place}.{key}", allowed=allow, **options)
        else:
            params[key] = value
    return params
