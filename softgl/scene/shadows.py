"""Shadow maps: each shadow-casting light renders the scene's depth through the core
pipeline from its own point of view, and shaded points compare their depth in that view.

- Directional lights: an orthographic view along the light, fitted to the scene's
  bounding sphere.
- Spot lights: a perspective view down the spot direction, ``2 * spot_cutoff`` wide.
- Point lights: a cube of six 90-degree views (cube shadow map).

The lookup (:mod:`softgl.core.shadow_map`, in the deferred stage) is percentage-closer filtering (PCF): the share of the ``(2 r + 1)^2`` texels
around the point that are not nearer the light than the point, minus ``bias`` (in window
depth). The depth pass also uses glPolygonOffset(``offset_factor``, ``offset_units``), as
GL programs do, against self-shadowing acne, and a masked material's alpha test (its holes
cast no shadow); a blended material casts a whole shadow.
"""
import dataclasses

import numpy as np

from ..core import state as cs
from ..core.assembly import TRIANGLES
from ..core.framebuffer import Framebuffer
from ..core.pipeline import DrawCall, Geometry, draw
from ..core.vertex import Lighting
from .camera import OrthographicCamera, PerspectiveCamera
from .light import DirectionalLight, SpotLight
from .settings import ShadowSettings  # noqa: F401  (its home before settings.py)
from .transform import look_at


NORMAL_OFFSET_TEXELS = 1.5


class _View:
    """One depth map: ``clip_from_world``, the window depths it holds (rows bottom first) and
    the world size of one texel at distance 1 (perspective) or anywhere (orthographic)."""

    def __init__(self, clip_from_world, depth, texel, perspective):
        self.clip_from_world, self.depth = clip_from_world, depth
        self.texel, self.perspective = texel, perspective


def _perspective(fov, near, far):
    return PerspectiveCamera(fov, near, far).clip_from_eye(1.0)


def _ortho(half, near, far):
    return OrthographicCamera(2 * half, 2 * half, near, far).clip_from_eye(1.0)


def _up_for(direction):
    return (0.0, 1.0, 0.0) if abs(direction[1]) < 0.99 * np.linalg.norm(direction) else (1.0, 0.0, 0.0)


def _depth_pass(instances, clip_from_world, settings, texel, perspective):
    size = settings.size
    fb = Framebuffer(size, size)
    fb.clear((0, 0, size, size), depth=1.0)
    raster = cs.RasterState(clip_rect=(0, 0, size, size), depth_test=True, color_mask=(False,) * 4,
                            offset_enables=(True, True, True), offset_factor=settings.offset_factor,
                            offset_units=settings.offset_units)
    masked = dataclasses.replace(raster, alpha_test=True, alpha_func=cs.GEQUAL)
    for mesh, world, _ in instances:
        if len(mesh.indices) == 0:
            continue
        material = mesh.material
        call = DrawCall(mode=TRIANGLES, positions=mesh.positions, normals=np.zeros((1, 3)), colors=np.ones((1, 4)),
                        material_index=np.zeros(len(mesh.positions), np.int32), elements=mesh.indices.ravel())
        state, units = raster, []
        if material.alpha_mode == "mask":
            # the alpha test the mesh is drawn with: its holes let the light through
            from .frame import _base_colors, _texture_units
            units, coords = _texture_units(mesh, material, alpha_only=True)
            call = dataclasses.replace(call, colors=_base_colors(mesh, material), texcoords=coords)
            state = dataclasses.replace(masked, alpha_ref=material.alpha_cutoff)
        # the light's "eye" is folded into clip_from_eye so the core sees one projection
        draw(fb, call, Geometry(eye_from_object=world, clip_from_eye=clip_from_world, viewport=(0, 0, size, size)),
             Lighting(), state, units)
    return _View(clip_from_world, fb.depth.copy(), texel, perspective)


def shadow_views(light, eye_from_world, box, instances, settings):
    """The depth maps of ``light`` over the scene in ``box`` (world-space bounds)."""
    centre = box.mean(0)
    radius = max(float(np.linalg.norm(box[1] - box[0])) / 2, 1e-6)
    world_from = light._world_from(eye_from_world)
    if isinstance(light, DirectionalLight):
        d = world_from[:3, :3] @ light.direction
        d = d / np.linalg.norm(d)
        eye = centre - d * 2 * radius
        view = np.linalg.inv(look_at(eye, centre, _up_for(d)))
        half = radius * 1.01
        return [_depth_pass(instances, _ortho(half, radius * 0.5, radius * 3.5) @ view, settings,
                            2 * half / settings.size, False)]
    position = (world_from @ np.append(light.position, 1.0))[:3]
    far = float(np.linalg.norm(box - position, axis=1).max() + radius) * 1.05
    near = max(far * 1e-3, 1e-4)
    if isinstance(light, SpotLight):
        d = world_from[:3, :3] @ light.direction
        view = np.linalg.inv(look_at(position, position + d, _up_for(d)))
        fov = min(2 * light.spot_cutoff + 2.0, 170.0)
        return [_depth_pass(instances, _perspective(fov, near, far) @ view, settings,
                            2 * np.tan(np.radians(fov) / 2) / settings.size, True)]
    views = []
    for axis in range(3):               # +x, -x, +y, -y, +z, -z
        for sign in (1.0, -1.0):
            d = np.zeros(3)
            d[axis] = sign
            up = (0.0, -1.0, 0.0) if axis != 1 else (0.0, 0.0, sign)
            view = np.linalg.inv(look_at(position, position + d, up))
            views.append(_depth_pass(instances, _perspective(90.0, near, far) @ view, settings, 2.0 / settings.size,
                                     True))
    return views
