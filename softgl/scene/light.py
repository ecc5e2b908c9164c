"""Lights with GL's parameters (glLight, GL 2.1 section 2.14.1); any number of them.

Directions need not be unit length: they are normalised (GL normalises the spot direction
too); a zero direction is an error. Positions and directions are in world space, or in the camera's space with
``frame="camera"`` (a light that moves with the camera, like a GL light set before the
view transform). :class:`AmbientLight` adds to GL_LIGHT_MODEL_AMBIENT.

A light may instead be placed by a pose (``Scene.add(light, pose=P)``, pyrender's
convention): ``P`` is ``world_from_light`` (or ``camera_from_light`` with
``frame="camera"``) and the light sits at its origin shining down its -z axis, unless a
position or direction was given, which is then read in the light's own frame.

=================  =====================  ===========================================
parameter          default                meaning
=================  =====================  ===========================================
``diffuse``        (1, 1, 1, 1)           GL_DIFFUSE (``color`` sets diffuse and specular)
``specular``       (1, 1, 1, 1)           GL_SPECULAR
``ambient``        (0, 0, 0, 1)           GL_AMBIENT
``attenuation``    (1, 0, 0)              GL_CONSTANT/LINEAR/QUADRATIC_ATTENUATION
``spot_cutoff``    45 (spot lights)       GL_SPOT_CUTOFF in degrees, in [0, 90]
``spot_exponent``  0                      GL_SPOT_EXPONENT, in [0, 128]
``shadows``        False                  cast shadows (shadow maps; see :mod:`.shadows`)
=================  =====================  ===========================================
"""
import math

import numpy as np

from ..core.lighting import pack_light
from ._checks import rgba as _rgba, vec as _vec3

FRAMES = ("world", "camera")






class Light:
    """Colours and the frame shared by every light."""

    def __init__(self, color=None, diffuse=(1.0, 1.0, 1.0, 1.0), specular=None, ambient=(0.0, 0.0, 0.0, 1.0),
                 frame="world", name=None, shadows=False):
        if color is not None:
            diffuse = color
            specular = color if specular is None else specular
        self.diffuse = _rgba(diffuse, "diffuse")
        self.specular = _rgba(self.diffuse if specular is None else specular, "specular")
        self.ambient = _rgba(ambient, "ambient")
        if frame not in FRAMES:
            raise ValueError(f"frame must be one of {FRAMES}, got {frame!r}")
        self.frame = frame
        self.name = name
        if not isinstance(shadows, (bool, np.bool_)):
            raise ValueError(f"shadows must be true or false, got {shadows!r}")
        self.shadows = bool(shadows)      # cast shadow maps (lights the scene per pixel)

    def packed(self, eye_from_world):
        """The light as a core row (:func:`softgl.core.lighting.pack_light`), in eye space."""
        raise NotImplementedError

    def posed(self, pose):
        """A copy of the light placed by ``pose`` (``world_from_light``, a 4x4 matrix): its
        position ``pose @ p`` and direction ``pose[:3, :3] @ d``, where ``p`` and ``d`` are the
        position and direction it was made with, or the origin and -z (pyrender's convention)
        where none was given. Posing the copy again starts from the same ``p`` and ``d``."""
        import copy
        from .transform import as_matrix
        pose = as_matrix(pose, "light pose")
        out = copy.copy(self)
        local_p, local_d = self._local
        if hasattr(self, "position"):
            out.position = (pose @ np.append(local_p if local_p is not None else np.zeros(3), 1.0))[:3]
        if hasattr(self, "direction"):
            d = pose[:3, :3] @ (local_d if local_d is not None else np.array([0.0, 0.0, -1.0]))
            if not np.any(d):
                raise ValueError("light pose maps the light's direction to zero")
            out.direction = d
        out.pose = pose
        return out

    def _eye_from(self, eye_from_world):
        return np.eye(4) if self.frame == "camera" else np.asarray(eye_from_world, np.float64)

    def _world_from(self, eye_from_world):
        """``world_from_light_frame``: the camera's pose for camera-frame lights, else identity."""
        return np.linalg.inv(eye_from_world) if self.frame == "camera" else np.eye(4)


class DirectionalLight(Light):
    """A light at infinity shining along ``direction`` (GL's position ``(-d, 0)``); default -z."""

    def __init__(self, direction=None, **colors):
        super().__init__(**colors)
        self._local = (None, None if direction is None else _vec3(direction, "direction", nonzero=True))
        self.direction = _vec3((0.0, 0.0, -1.0) if direction is None else direction, "direction", nonzero=True)
        self.pose = None

    def packed(self, eye_from_world):
        d = self._eye_from(eye_from_world)[:3, :3] @ self.direction
        return pack_light(self.ambient, self.diffuse, self.specular, (*(-d), 0.0))


class PointLight(Light):
    """A light at ``position`` (default (0, 0, 1)) shining every way, ``1 / (k_c + k_l d + k_q d^2)``
    attenuation."""

    def __init__(self, position=None, attenuation=(1.0, 0.0, 0.0), **colors):
        super().__init__(**colors)
        self._local = (None if position is None else _vec3(position, "position"), None)
        self.position = _vec3((0.0, 0.0, 1.0) if position is None else position, "position")
        self.pose = None
        att = np.asarray(attenuation, np.float64).ravel()
        if att.shape != (3,) or not np.all(np.isfinite(att)) or np.any(att < 0) or not np.any(att > 0):
            raise ValueError(f"attenuation must be 3 non-negative numbers (constant, linear, quadratic), "
                             f"not all zero, got {attenuation!r}")
        self.attenuation = att

    def _eye_position(self, eye_from_world):
        return (self._eye_from(eye_from_world) @ np.append(self.position, 1.0))[:3]

    def packed(self, eye_from_world):
        return pack_light(self.ambient, self.diffuse, self.specular, (*self._eye_position(eye_from_world), 1.0),
                          constant_attenuation=self.attenuation[0], linear_attenuation=self.attenuation[1],
                          quadratic_attenuation=self.attenuation[2])


class SpotLight(PointLight):
    """A point light limited to a cone about ``direction``: ``max(-l . s, 0)^spot_exponent``
    inside ``spot_cutoff`` degrees of it, nothing outside."""

    def __init__(self, position=None, direction=None, spot_cutoff=45.0, spot_exponent=0.0, **params):
        super().__init__(position, **params)
        self._local = (self._local[0], None if direction is None else _vec3(direction, "direction", nonzero=True))
        self.direction = _vec3((0.0, 0.0, -1.0) if direction is None else direction, "direction", nonzero=True)
        self.spot_cutoff = float(spot_cutoff)
        if not 0.0 <= self.spot_cutoff <= 90.0:
            raise ValueError(f"spot_cutoff must be in [0, 90] degrees, got {spot_cutoff!r}")
        self.spot_exponent = float(spot_exponent)
        if not 0.0 <= self.spot_exponent <= 128.0:
            raise ValueError(f"spot_exponent must be in [0, 128], got {spot_exponent!r}")

    def packed(self, eye_from_world):
        d = self._eye_from(eye_from_world)[:3, :3] @ self.direction
        return pack_light(self.ambient, self.diffuse, self.specular, (*self._eye_position(eye_from_world), 1.0),
                          d, self.spot_exponent, self.spot_cutoff, *self.attenuation)


class AmbientLight:
    """Light from everywhere: its colour adds to the scene's ambient (GL_LIGHT_MODEL_AMBIENT),
    which every material's ambient colour reflects."""

    def __init__(self, color=(0.2, 0.2, 0.2, 1.0), name=None):
        self.color = _rgba(color, "color")
        self.name = name


def spot_exponent_for_cone(inner_deg, outer_deg):
    """GL's spot exponent whose falloff is half way down between a glTF spot's inner and
    outer cone angles (GL has no inner cone): ``cos(mid)^e = 1/2``; 0 when they coincide."""
    mid = math.radians(0.5 * (inner_deg + outer_deg))
    if outer_deg - inner_deg < 1e-6 or math.cos(mid) >= 1.0:
        return 0.0
    return min(128.0, math.log(0.5) / math.log(math.cos(mid)))
