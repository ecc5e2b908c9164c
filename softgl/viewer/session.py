"""The state a viewer page edits: a scene, an orbiting camera and the course's parameters.

Every parameter has a name, a kind and its range; :meth:`Session.apply` checks a change
against them (an unknown name, a wrong type or a value out of range is a ``ValueError``
naming it) before it touches the scene, so a bad message changes nothing.
"""
import math
import os
import threading
import time

import numpy as np

from ..scene import DirectionalLight, Fog, PerspectiveCamera, PointLight, SpotLight
from ..scene.material import MODELS
from ..scene.texture import ENV_MODES, FILTERS, MAG_FILTERS, WRAP_MODES

LIGHT_TYPES = ("directional", "point", "spot")
SHADINGS = ("flat", "gouraud", "phong")
FOG_MODES = ("none", "linear", "exp", "exp2")

# name: (kind, options or (low, high)); kinds: color (RGB in [0, 1]), vec3, number, choice
PARAMETERS = {
    "light.type": ("choice", LIGHT_TYPES),
    "light.position": ("vec3", (-20.0, 20.0)),
    "light.direction": ("vec3", (-1.0, 1.0)),
    "light.ambient": ("color", (0.0, 1.0)),
    "light.diffuse": ("color", (0.0, 1.0)),
    "light.specular": ("color", (0.0, 1.0)),
    "light.attenuation": ("vec3", (0.0, 2.0)),
    "light.spot_cutoff": ("number", (0.0, 90.0)),
    "light.spot_exponent": ("number", (0.0, 128.0)),
    "material.ambient": ("color", (0.0, 1.0)),
    "material.diffuse": ("color", (0.0, 1.0)),
    "material.specular": ("color", (0.0, 1.0)),
    "material.emission": ("color", (0.0, 1.0)),
    "material.shininess": ("number", (0.0, 128.0)),
    "material.model": ("choice", ("gl",) + MODELS),
    "material.roughness": ("number", (0.0, 1.0)),
    "material.metallic": ("number", (0.0, 1.0)),
    "shading": ("choice", SHADINGS),
    "fog.mode": ("choice", FOG_MODES),
    "fog.start": ("number", (0.0, 100.0)),
    "fog.end": ("number", (0.0, 100.0)),
    "fog.density": ("number", (0.0, 2.0)),
    "fog.color": ("color", (0.0, 1.0)),
    "texture.wrap": ("choice", tuple(WRAP_MODES)),
    "texture.min_filter": ("choice", tuple(FILTERS)),
    "texture.mag_filter": ("choice", MAG_FILTERS),
    "texture.env": ("choice", tuple(ENV_MODES)),
}
MAX_SIZE = 1920


def check(name, value):
    """``value`` checked against parameter ``name``; a ValueError names what is wrong."""
    if name not in PARAMETERS:
        raise ValueError(f"unknown parameter {name!r}")
    kind, spec = PARAMETERS[name]
    if kind == "choice":
        if value not in spec:
            raise ValueError(f"{name} must be one of {', '.join(spec)}, got {value!r}")
        return value
    n = 1 if kind == "number" else 3
    values = value if isinstance(value, (list, tuple)) else [value]
    if len(values) != n or not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values):
        raise ValueError(f"{name} must be {'a number' if n == 1 else f'{n} numbers'}, got {value!r}")
    lo, hi = spec
    if not all(math.isfinite(v) and lo <= v <= hi for v in values):
        raise ValueError(f"{name} must be in [{lo:g}, {hi:g}], got {value!r}")
    return float(values[0]) if n == 1 else [float(v) for v in values]


class Session:
    """A scene under an orbiting camera, and the changes made to it."""

    def __init__(self, scene, source=None, width=640, height=480, folder=None, integrator="raster", spp=1024,
                 max_depth=8, denoise=False):
        if integrator not in ("raster", "path"):
            raise ValueError(f"integrator must be raster or path, got {integrator!r}")
        from ..path import MAX_DEPTH, MAX_SPP
        for name, value, lo, hi in (("spp", spp, 1, MAX_SPP), ("max_depth", max_depth, 0, MAX_DEPTH)):
            if isinstance(value, bool) or not isinstance(value, int) or not lo <= value <= hi:
                raise ValueError(f"{name} must be an integer from {lo} to {hi}, got {value!r}")
        self.scene, self.source = scene, source
        # the path tracer refines while nothing changes: every change of the view restarts its
        # sum of passes, every change of the scene also its Tracer
        self.integrator, self.max_spp, self.max_depth, self.denoise = integrator, spp, max_depth, bool(denoise)
        self.samples, self.refining = 0, False
        self._views, self._scenes = 0, 0
        self._tracer = self._tracer_key = self._sum = self._sum_key = self._guides = self._shown = None
        self._pass_spp = 1
        self._path_lock = threading.Lock()
        self.folder = os.getcwd() if folder is None else os.fspath(folder)    # where the viewer started
        self.width, self.height = width, height
        if not scene.lights:
            scene.lights = scene.default_lights()
        camera = scene.camera or scene.frame(width / height)
        self.camera = camera
        box = scene.bounds()
        self.target = np.zeros(3) if box is None else box.mean(0)
        offset = camera.position - self.target
        self.distance = max(float(np.linalg.norm(offset)), 1e-3)
        self.yaw = math.degrees(math.atan2(offset[0], offset[2]))
        self.pitch = math.degrees(math.asin(max(-1.0, min(1.0, offset[1] / self.distance))))
        self.overrides = {}            # material keys changed, for the saved scene file
        self.shader = None             # a ShaderWatch: softgl view --shader FILE
        self.last_frame_ms = 0.0
        self._place_camera()

    # --- the camera -------------------------------------------------------------------
    def _place_camera(self):
        self._views += 1
        y, p = math.radians(self.yaw), math.radians(self.pitch)
        eye = self.target + self.distance * np.array([math.cos(p) * math.sin(y), math.sin(p), math.cos(p) * math.cos(y)])
        self.camera.look_at(eye, self.target, (0.0, 1.0, 0.0))
        if isinstance(self.camera, PerspectiveCamera):
            box = self.scene.bounds()
            radius = 1.0 if box is None else max(float(np.linalg.norm(box[1] - box[0])) / 2, 1e-3)
            self.camera.near = max(self.distance - 2 * radius, self.distance * 1e-3, 1e-4)
            self.camera.far = self.distance + 2 * radius
        self.scene.camera = self.camera

    def orbit(self, dx, dy):
        """Turn the camera by ``dx`` degrees about the vertical and ``dy`` up or down."""
        self.yaw -= dx
        self.pitch = max(-89.0, min(89.0, self.pitch + dy))
        self._place_camera()

    def pan(self, dx, dy):
        """Move the target by ``dx``, ``dy`` (fractions of the distance) across the view."""
        right, up = self.camera.pose[:3, 0], self.camera.pose[:3, 1]
        self.target = self.target + (-dx * right + dy * up) * self.distance
        self._place_camera()

    def zoom(self, factor):
        """Scale the distance to the target (factor > 1 moves away)."""
        self.distance = max(1e-3, self.distance * factor)
        self._place_camera()

    # --- parameters -------------------------------------------------------------------
    def apply(self, name, value):
        """Change one parameter (checked first; see :data:`PARAMETERS`)."""
        value = check(name, value)
        self._views, self._scenes = self._views + 1, self._scenes + 1
        group, _, key = name.partition(".")
        if group == "light":
            self._set_light(key, value)
        elif group == "material":
            self._set_materials(key, value)
        elif name == "shading":
            self._set_materials("shading", {"flat": "flat", "gouraud": "smooth", "phong": "phong"}[value])
        elif group == "fog":
            self._set_fog(key, value)
        elif group == "texture":
            for tex in self._textures():
                setattr(tex, key, (value, value) if key == "wrap" else value)
                tex._core = {}

    def _set_light(self, key, value):
        old = self.scene.lights[0]
        if key == "type":
            colours = dict(diffuse=old.diffuse, specular=old.specular, ambient=old.ambient, frame=old.frame)
            # keep where the light is and where it shines: a directional light becomes a
            # light a camera distance up its beam from the target, a point light aims at it
            target = np.array([0.0, 0.0, -self.distance]) if old.frame == "camera" else self.target
            if hasattr(old, "position"):
                position = old.position
                direction = getattr(old, "direction", target - position)
            else:
                direction = old.direction
                position = target - direction / np.linalg.norm(direction) * self.distance
            if not np.any(direction):
                direction = np.array([0.0, -1.0, 0.0])
            new = {"directional": lambda: DirectionalLight(direction, **colours),
                   "point": lambda: PointLight(position, **colours),
                   "spot": lambda: SpotLight(position, direction, spot_cutoff=30, spot_exponent=4, **colours)}[value]()
            self.scene.lights[0] = new
            return
        if key in ("diffuse", "specular", "ambient"):
            setattr(old, key, np.append(value, 1.0))
        elif key == "position" and hasattr(old, "position"):
            old.position = np.array(value)
        elif key == "direction" and hasattr(old, "direction"):
            if not any(value):
                raise ValueError("light.direction must not be the zero vector")
            old.direction = np.array(value)
        elif key == "attenuation" and hasattr(old, "attenuation"):
            if not any(value):
                raise ValueError("light.attenuation must not be all zero")
            old.attenuation = np.array(value)
        elif key in ("spot_cutoff", "spot_exponent") and isinstance(old, SpotLight):
            setattr(old, key, value)
        else:
            raise ValueError(f"light.{key} does not apply to a {type(old).__name__}")

    def _materials(self):
        seen = {}
        for node, _, _ in self.scene.instances():
            seen.setdefault(id(node.mesh.material), node.mesh.material)
        return list(seen.values())

    def _set_materials(self, key, value):
        if key == "model":
            value = None if value == "gl" else value
        elif key in ("ambient", "diffuse", "specular", "emission"):
            value = list(value) + [1.0]
        for m in self._materials():
            m.update(**{key: value})
        self.overrides[key] = value

    def _set_fog(self, key, value):
        if key == "mode":
            if value == "none":
                self.scene.fog = None
            elif self.scene.fog is None:
                self.scene.fog = Fog(value, color=self.scene.background, start=0.5 * self.distance,
                                     end=2.0 * self.distance, density=1.0 / max(self.distance, 1e-3))
            else:
                self.scene.fog.mode = value
            return
        if self.scene.fog is None:
            raise ValueError("fog is off: set fog.mode first")
        setattr(self.scene.fog, key, np.append(value, 1.0) if key == "color" else value)

    def _textures(self):
        return [m.diffuse_texture for m in self._materials() if m.diffuse_texture is not None]

    def snapshot(self):
        """What the changes of an input message can touch, for :meth:`restore`."""
        objects = [*self.scene.lights, *self._materials(), *self._textures()]
        if self.scene.fog is not None:
            objects.append(self.scene.fog)
        return (list(self.scene.lights), self.scene.fog, [(o, dict(o.__dict__)) for o in objects],
                (self.yaw, self.pitch, self.distance, self.target.copy()), dict(self.overrides))

    def restore(self, saved):
        """Put the session back as :meth:`snapshot` found it (a message that failed half-way)."""
        lights, fog, objects, camera, overrides = saved
        self.scene.lights[:] = lights
        self.scene.fog = fog
        for o, attributes in objects:
            o.__dict__.clear()
            o.__dict__.update(attributes)
        self.yaw, self.pitch, self.distance, self.target = camera
        self.overrides = overrides
        self._scenes += 1
        self._place_camera()

    def values(self):
        """The current value of every parameter that applies (for the page's panels)."""
        light = self.scene.lights[0]
        out = {"light.type": {DirectionalLight: "directional", PointLight: "point", SpotLight: "spot"}.get(
            type(light), "directional")}
        for key in ("ambient", "diffuse", "specular"):
            out[f"light.{key}"] = [round(float(v), 4) for v in getattr(light, key)[:3]]
        for key in ("position", "direction", "attenuation"):
            if hasattr(light, key):
                out[f"light.{key}"] = [round(float(v), 4) for v in getattr(light, key)]
        if isinstance(light, SpotLight):
            out["light.spot_cutoff"], out["light.spot_exponent"] = light.spot_cutoff, light.spot_exponent
        mats = self._materials()
        if mats:
            m = mats[0]
            for key in ("ambient", "diffuse", "specular", "emission"):
                out[f"material.{key}"] = [round(float(v), 4) for v in getattr(m, key)[:3]]
            out["material.shininess"] = m.shininess
            out["material.model"] = m.model or "gl"
            out["material.roughness"] = 0.5 if m.roughness is None else m.roughness
            out["material.metallic"] = 0.0 if m.metallic is None else m.metallic
            out["shading"] = {"smooth": "gouraud"}.get(m.shading, m.shading)
        fog = self.scene.fog
        out["fog.mode"] = fog.mode if fog else "none"
        if fog:
            out.update({"fog.start": fog.start, "fog.end": fog.end, "fog.density": fog.density,
                        "fog.color": [round(float(v), 4) for v in fog.color[:3]]})
        textures = self._textures()
        if textures:
            t = textures[0]
            out.update({"texture.wrap": t.wrap[0], "texture.min_filter": t.min_filter,
                        "texture.mag_filter": t.mag_filter, "texture.env": t.env})
        return out

    # --- frames and files -------------------------------------------------------------
    def frame(self, width=None, height=None):
        """The current image, ``(H, W, 4) uint8``; its render time is ``last_frame_ms``."""
        from .. import render
        w, h = int(self.width if width is None else width), int(self.height if height is None else height)
        if not (1 <= w <= MAX_SIZE and 1 <= h <= MAX_SIZE):
            raise ValueError(f"frame size must be 1 to {MAX_SIZE} a side, got {w}x{h}")
        t = time.perf_counter()
        if self.integrator == "path":
            img = self._refined(w, h)
        else:
            img = render(self.scene, w, h, camera=self.camera).color
        self.last_frame_ms = 1e3 * (time.perf_counter() - t)
        return img

    def _refined(self, w, h):
        """One more pass of the path tracer over the sum of those since the last change, shown:
        1 sample per pixel after a change, then twice as many each pass while a pass takes
        under a quarter of a second, until ``max_spp``; ``refining`` says whether more will come.
        With ``denoise`` the sum so far is shown through OIDN, guided by its albedo and normals."""
        from ..path import Tracer
        from ..scene.render import displayed
        with self._path_lock:
            if self._tracer is None or self._tracer_key != self._scenes:
                self._tracer, self._tracer_key = Tracer(self.scene), self._scenes
            if self._sum_key != (self._views, w, h):
                self._sum, self._sum_key, self.samples, self._pass_spp = np.zeros((h, w, 3)), (self._views, w, h), 0, 1
                self._guides = {"albedo": np.zeros((h, w, 3)), "normal": np.zeros((h, w, 3))}
                self._shown = None
            if self.samples >= self.max_spp and self._shown is not None:
                return self._shown                      # done: the last picture, not filtered again
            if self.samples < self.max_spp:
                n = min(self._pass_spp, self.max_spp - self.samples)
                t = time.perf_counter()
                guides = {} if self.denoise else None
                self._sum += n * self._tracer.render(w, h, camera=self.camera, spp=n, max_depth=self.max_depth,
                                                     seed=self.samples, guides=guides)
                for name, image in (guides or {}).items():
                    self._guides[name] += n * image
                self.samples += n
                if time.perf_counter() - t < 0.25:
                    self._pass_spp = min(2 * self._pass_spp, 64)
            self.refining = self.samples < self.max_spp
            radiance = self._sum / self.samples
            if self.denoise:
                from ..path.denoise import denoise
                radiance = denoise(radiance, self._guides["albedo"] / self.samples,
                                   self._guides["normal"] / self.samples)
            self._shown = displayed(self.scene, radiance)
            return self._shown

    def scene_file(self):
        """A scene file (as a dict) that reproduces the current picture from the source file,
        named by :meth:`source_reference`."""
        cam = self.camera
        data = {"render": {"width": self.width, "height": self.height,
                           "background": [float(v) for v in self.scene.background],
                           "ambient": [float(v) for v in self.scene.ambient]},
                "camera": {"type": "perspective", "position": [float(v) for v in cam.position],
                           "target": [float(v) for v in self.target], "fov": float(getattr(cam, "fov", 45.0)),
                           "near": float(cam.near), "far": float(cam.far)},
                "lights": [_light_entry(l) for l in self.scene.lights]}
        if self.scene.fog is not None:
            f = self.scene.fog
            data["fog"] = {"mode": f.mode, "color": [float(v) for v in f.color], "start": f.start, "end": f.end,
                           "density": f.density}
        if self.source:
            obj = {"file": self.source_reference()}
            overrides = {k: (list(map(float, v)) if isinstance(v, (list, np.ndarray)) else v)
                         for k, v in self.overrides.items() if v is not None}
            if overrides:
                obj["material"] = overrides
            data["objects"] = [obj]
        return data


    def source_reference(self):
        """The source file as the saved scene file names it: relative to :attr:`folder` (the
        folder the viewer was started in), with ``/``, when the source lies inside it, else
        its bare name. Never an absolute path, which would tell a page's reader where the
        model lives; and a scene file saved in that folder (or, for the bare name, beside
        the model) loads again under the file policy without ``--allow``."""
        source, folder = os.path.realpath(self.source), os.path.realpath(self.folder)
        if source.startswith(folder.rstrip(os.sep) + os.sep):
            return os.path.relpath(source, folder).replace(os.sep, "/")
        return os.path.basename(source)


def _light_entry(light):
    from ..scene import AmbientLight
    if isinstance(light, AmbientLight):
        return {"type": "ambient", "color": [float(v) for v in light.color]}
    kind = {SpotLight: "spot", PointLight: "point"}.get(type(light), "directional")
    entry = {"type": kind, "diffuse": [float(v) for v in light.diffuse], "specular": [float(v) for v in light.specular],
             "ambient": [float(v) for v in light.ambient], "frame": light.frame}
    if kind == "directional":
        entry["direction"] = [float(v) for v in light.direction]
    else:
        entry["position"] = [float(v) for v in light.position]
        entry["attenuation"] = [float(v) for v in light.attenuation]
    if kind == "spot":
        entry.update(direction=[float(v) for v in light.direction], spot_cutoff=light.spot_cutoff,
                     spot_exponent=light.spot_exponent)
    if light.shadows:
        entry["shadows"] = True
    return entry
