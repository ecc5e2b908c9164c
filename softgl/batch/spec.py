"""Sweep specifications: a batch of views described as data (TOML or JSON), checked against a
JSON Schema with the scene files' machinery (:mod:`softgl.io.scenefile`), and expanded into
jobs before anything renders.

::

    [sweep]
    models = ["models/*.obj", "scenes/room.toml"]   # files or globs, relative to this file
    size = [256, 192]
    outputs = ["color", "depth", "normals", "ids"]
    background = [0.0, 0.0, 0.0, 1.0]
    lights = ["default", "camera"]                 # one sweep per lighting (as --lights)
    seed = 0                                       # the jitter's random numbers
    views_per_task = 8                             # views a worker renders per task
    retries = 2                                    # tries after the first, per view

    [orbit]                                        # or [poses]: file = "poses.json"
    azimuth = { start = 0, stop = 360, count = 8 } # degrees; or a list [0, 90, 180]
    elevation = [15, 40]
    distance = [2.5]                               # scene units; omitted: each model framed
    jitter = { azimuth = 4.0, elevation = 2.0 }    # uniform +- degrees per view, from the seed

    [[materials]]                                  # optional: one sweep per material, applied
    diffuse = [0.8, 0.3, 0.2]                      # to every mesh (scene files' material keys)

A view of the sweep is one model, lighting, material and camera; views are numbered per
model in that order (lighting, then material, then camera). Errors name the file and the
place (``orbit.azimuth.count``), before any rendering.
"""
import glob
import json
import os
from dataclasses import dataclass, field

import numpy as np

from ..io import READERS
from ..io.common import LoadError
from ..io.files import FileRefused, read_regular_file, resolve_reference
from ..io.scenefile import COLOR, MATERIAL, NUMBER, _material_params, _parse, _schema_error

OUTPUTS = ("color", "depth", "normals", "ids")
LIGHTINGS = ("default", "camera", "file")
ANGLES = {"oneOf": [{"type": "array", "items": NUMBER, "minItems": 1},
                    {"type": "object", "additionalProperties": False, "required": ["start", "stop", "count"],
                     "properties": {"start": NUMBER, "stop": NUMBER, "count": {"type": "integer", "minimum": 1}}}]}
SCHEMA = {
    "type": "object", "additionalProperties": False, "required": ["sweep"],
    "oneOf": [{"required": ["orbit"]}, {"required": ["poses"]}],
    "properties": {
        "sweep": {"type": "object", "additionalProperties": False, "required": ["models"], "properties": {
            "models": {"type": "array", "items": {"type": "string", "minLength": 1}, "minItems": 1},
            "size": {"type": "array", "items": {"type": "integer", "minimum": 1, "maximum": 16384},
                     "minItems": 2, "maxItems": 2},
            "outputs": {"type": "array", "items": {"enum": list(OUTPUTS)}, "minItems": 1, "uniqueItems": True},
            "background": COLOR,
            "lights": {"type": "array", "items": {"enum": list(LIGHTINGS)}, "minItems": 1, "uniqueItems": True},
            "supersample": {"type": "integer", "minimum": 1, "maximum": 4},
            "seed": {"type": "integer", "minimum": 0},
            "views_per_task": {"type": "integer", "minimum": 1, "maximum": 10000},
            "retries": {"type": "integer", "minimum": 0, "maximum": 10}}},
        "orbit": {"type": "object", "additionalProperties": False, "required": ["azimuth"], "properties": {
            "azimuth": ANGLES, "elevation": ANGLES,
            "distance": {"type": "array", "items": {"type": "number", "exclusiveMinimum": 0}, "minItems": 1},
            "jitter": {"type": "object", "additionalProperties": False, "properties": {
                "azimuth": {"type": "number", "minimum": 0}, "elevation": {"type": "number", "minimum": 0}}}}},
        "poses": {"type": "object", "additionalProperties": False, "required": ["file"], "properties": {
            "file": {"type": "string"}}},
        "materials": {"type": "array", "items": MATERIAL, "minItems": 1},
    },
}
MAX_VIEWS = 10_000_000


@dataclass
class View:
    """One picture of a sweep: its number within its model, the camera (``orbit``: azimuth,
    elevation and distance, None for framed; or ``pose``: a 4x4 world_from_camera), the
    lighting (as ``softgl render --lights``) and the material override (an index into the
    sweep's materials, or None)."""
    index: int
    orbit: tuple = None
    pose: tuple = None
    lighting: str = "default"
    material: int = None

    def describe(self):
        """The view's parameters as plain data (a manifest row's ``view``)."""
        out = {"lighting": self.lighting}
        if self.orbit is not None:
            a, e, d = self.orbit
            out.update(azimuth=a, elevation=e, distance=d)
        else:
            out["pose"] = [list(row) for row in self.pose]
        if self.material is not None:
            out["material"] = self.material
        return out


@dataclass
class Job:
    """One model and the views of it to render.

    ``scene`` is a model or scene file's path, a :class:`softgl.scene.Scene`, or a
    function of no arguments that makes one (a module-level function, so that it pickles
    to a worker). ``name`` names its outputs' folder; ``size`` is (width, height);
    ``outputs`` of :data:`OUTPUTS`; ``materials`` the material overrides views name (dicts
    of :class:`softgl.scene.Material` parameters); ``allow`` the folders a model file may
    read besides its own."""
    scene: object
    views: list
    name: str
    size: tuple = (256, 256)
    outputs: tuple = ("color",)
    background: tuple = None
    supersample: int = 1
    materials: list = field(default_factory=list)
    allow: tuple = ()
    source: str = None          # what the manifest calls the model (the spec's path for it)


@dataclass
class Sweep:
    """A spec file expanded: its jobs and the run's settings."""
    jobs: list
    views_per_task: int = 8
    retries: int = 2
    path: str = None

    @property
    def view_count(self):
        return sum(len(j.views) for j in self.jobs)


def _angles(value):
    if isinstance(value, dict):
        count = value["count"]
        start, stop = float(value["start"]), float(value["stop"])
        # a full turn's end is its start: 0..360 in 4 is 0, 90, 180, 270
        closed = abs((stop - start) % 360.0) > 1e-9
        return [start + (stop - start) * k / (count - 1 if closed and count > 1 else count) for k in range(count)]
    return [float(v) for v in value]


def _models(path, base, patterns):
    """The model files the patterns name, each inside the spec's folder, sorted per pattern."""
    found = []
    for i, pattern in enumerate(patterns):
        place = f"sweep.models[{i}]"
        if os.path.isabs(pattern) or ".." in pattern.replace("\\", "/").split("/"):
            raise LoadError(path, f"{pattern!r} must be a path inside the spec's folder", place)
        matches = sorted(glob.glob(os.path.join(base, pattern), recursive=True)) if glob.has_magic(pattern) \
            else [os.path.join(base, pattern)]
        matches = [m for m in matches if not os.path.isdir(m)]
        if glob.has_magic(pattern):         # a glob takes the model and scene files it matches
            matches = [m for m in matches if os.path.splitext(m)[1].lower() in READERS]
        if not matches:
            raise LoadError(path, f"{pattern!r} matches no model or scene file" if glob.has_magic(pattern) else
                            f"no such file {pattern!r}", place)
        for m in matches:
            rel = os.path.relpath(m, base or ".")
            if not os.path.isfile(m):
                raise LoadError(path, f"no such file {pattern!r}", place)
            if os.path.splitext(m)[1].lower() not in READERS:
                raise LoadError(path, f"{pattern!r} is not a model or scene file (softgl reads "
                                      f"{', '.join(sorted(READERS))})", place)
            try:
                resolved = resolve_reference(base, rel, ())
            except FileRefused as e:
                raise LoadError(path, str(e), place) from None
            if resolved.lower().endswith((".toml", ".json")):      # a scene file: its schema now
                from ..io.scenefile import read
                try:
                    read(resolved)
                except LoadError as e:
                    raise LoadError(path, f"{rel!r} is not a scene file: {e}", place) from None
            if resolved not in found:
                found.append(resolved)
    return found


def _poses(path, base, ref):
    place = "poses.file"
    try:
        file = resolve_reference(base, ref, ())
    except FileRefused as e:
        raise LoadError(path, str(e), place) from None
    try:
        raw = read_regular_file(file)
    except FileNotFoundError:
        raise LoadError(path, f"no such file {ref!r}", place) from None
    except (OSError, ValueError) as e:
        raise LoadError(path, f"{ref!r} not read ({e})", place) from None
    try:
        data = json.loads(raw.decode("utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError) as e:
        raise LoadError(path, f"{ref!r} is not JSON ({e})", place) from None
    if isinstance(data, dict):
        data = data.get("poses")
    if not isinstance(data, list) or not data:
        raise LoadError(path, f"{ref!r} must hold a non-empty list of 4x4 world_from_camera matrices", place)
    from ..cli import _pose
    out = []
    for i, m in enumerate(data):
        try:
            a = np.array(m, np.float64)
            if a.shape != (4, 4):
                raise ValueError(f"a pose is a 4x4 matrix, got shape {a.shape}")
            pose = _pose(",".join(repr(float(v)) for v in a.reshape(-1)))
        except Exception as e:          # argparse's type errors and numpy's
            raise LoadError(path, f"{ref!r} pose {i}: {e}", place) from None
        out.append(tuple(tuple(float(v) for v in row) for row in pose))
    return out


def read_spec(path):
    """The spec file's data (a dict), parsed and checked against :data:`SCHEMA`."""
    import jsonschema
    path = os.fspath(path)
    try:
        raw = read_regular_file(path)
    except FileNotFoundError:
        raise LoadError(path, "no such file") from None
    except (OSError, ValueError) as e:
        raise LoadError(path, f"not read ({e})") from None
    data = _parse(path, raw)
    errors = sorted(jsonschema.Draft202012Validator(SCHEMA).iter_errors(data),
                    key=lambda e: list(map(str, e.absolute_path)))
    if errors:
        e = errors[0]
        if e.validator == "oneOf" and not e.absolute_path:
            raise LoadError(path, "a spec needs exactly one of [orbit] or [poses]", "top level")
        raise _schema_error(path, e)
    return data


def load_spec(path):
    """Expand a spec file into a :class:`Sweep`; raises :class:`softgl.io.LoadError` naming
    the place of the first problem, before anything is rendered."""
    path = os.fspath(path)
    data = read_spec(path)
    base = os.path.dirname(os.path.abspath(path))
    sweep = data["sweep"]
    models = _models(path, base, sweep["models"])
    cameras = []
    if "orbit" in data:
        orbit = data["orbit"]
        azimuths = _angles(orbit["azimuth"])
        elevations = _angles(orbit.get("elevation", [20.0]))
        bad = [e for e in elevations if not -90.0 <= e <= 90.0]
        if bad:
            raise LoadError(path, f"an elevation is between -90 and 90 degrees, got {bad[0]:g}", "orbit.elevation")
        distances = orbit.get("distance", [None])
        cameras = [("orbit", (a, e, d)) for d in distances for e in elevations for a in azimuths]
        jitter = orbit.get("jitter", {})
    else:
        cameras = [("pose", p) for p in _poses(path, base, data["poses"]["file"])]
        jitter = {}
    lightings = sweep.get("lights", ["default"])
    materials = [_material_params(path, (), m, f"materials[{i}]") for i, m in enumerate(data.get("materials", []))]
    per_model = len(lightings) * max(len(materials), 1) * len(cameras)
    if per_model * len(models) > MAX_VIEWS:
        raise LoadError(path, f"expands to {per_model * len(models)} views, more than {MAX_VIEWS}", "top level")
    rng = np.random.default_rng(sweep.get("seed", 0))
    names, jobs = set(), []
    stems = [os.path.splitext(os.path.basename(m))[0] for m in models]
    for model, stem in zip(models, stems):
        if stems.count(stem) > 1:       # two models of one name in different folders: their paths
            stem = os.path.splitext(os.path.relpath(model, base))[0].replace(os.sep, "_")
        name, k = stem.lstrip(".") or "model", 2
        while name in names:
            name, k = f"{stem}_{k}", k + 1
        names.add(name)
        views = []
        for lighting in lightings:
            for material in (range(len(materials)) if materials else [None]):
                for kind, value in cameras:
                    if kind == "orbit":
                        a, e, d = value
                        da = rng.uniform(-1, 1) * jitter.get("azimuth", 0.0) if jitter else 0.0
                        de = rng.uniform(-1, 1) * jitter.get("elevation", 0.0) if jitter else 0.0
                        view = View(len(views), orbit=(a + da, min(max(e + de, -90.0), 90.0), d),
                                    lighting=lighting, material=material)
                    else:
                        view = View(len(views), pose=value, lighting=lighting, material=material)
                    views.append(view)
        jobs.append(Job(model, views, name, size=tuple(sweep.get("size", (256, 256))),
                        outputs=tuple(sweep.get("outputs", ["color"])), background=sweep.get("background"),
                        supersample=sweep.get("supersample", 1), materials=materials,
                        source=os.path.relpath(model, base).replace(os.sep, "/")))
    return Sweep(jobs, sweep.get("views_per_task", 8), sweep.get("retries", 2), path)
