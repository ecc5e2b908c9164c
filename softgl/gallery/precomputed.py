"""Gallery figures contrasting real-time and pre-computed rendering: the same scene drawn by
the rasterizer (shadow maps, image-based light, an ambient term for the light bouncing off
the walls) and by the path tracer (every bounce traced), each with the time it took."""
import time

from . import Figure, side_by_side
from .models import data_path

SECTION = "Real-time and pre-computed"
SPP = 48


def _raster_version(scene):
    """The rasterizer's stand-in for the box's light transport: a shadow-casting point light
    under the ceiling light and a warm ambient term."""
    import copy
    import numpy as np
    from ..path.scenes import LIGHT_CENTRE
    from ..scene import PointLight, ShadowSettings
    s = copy.copy(scene)
    s.ambient = np.array([0.18, 0.16, 0.14, 1.0])
    s.lights = [PointLight((LIGHT_CENTRE[0], LIGHT_CENTRE[1] - 0.1, LIGHT_CENTRE[2]), color=(0.85, 0.8, 0.7),
                           attenuation=(0.3, 0.0, 0.25), shadows=True)]
    s.shadow_settings = ShadowSettings(size=1024, pcf=2)
    s.srgb = None               # GL's output, not encoded
    for node, _ in s.root.walk():
        if node.mesh is not None:
            node.mesh.material = node.mesh.material.copy(model="lambert")
    return s


def _sky_raster_version(scene):
    """The sky scene for the rasterizer: image-based light from the sky without its sun, and
    the sun as a directional light of the same irradiance casting a shadow map."""
    import copy
    from ..path.scenes import sky, sun_light
    from ..scene import Environment, ShadowSettings
    s = copy.copy(scene)
    s.environment = Environment(sky(sun=False))
    s.lights = [sun_light(shadows=True)]
    s.shadow_settings = ShadowSettings(size=1024, pcf=2)
    return s


def _still_life_raster_version(scene):
    """still_life.toml with a shadow map on its point light."""
    import copy
    s = copy.copy(scene)
    s.lights = [copy.copy(light) for light in scene.lights]
    s.lights[0].shadows = True
    return s


def _cornell(spheres):
    from ..path.scenes import cornell_box
    scene = cornell_box(spheres=spheres, flat=not spheres, smooth_spheres=spheres)
    scene.srgb = True           # linear radiance shown as a display shows it (the rasterizer's version keeps GL's)
    return scene


def _still_life():
    from .. import load
    return load(data_path("still_life.toml"))


def _sky():
    from ..path.scenes import sky_scene
    return sky_scene(flat=False)


def _fitted(camera, framed_for, aspect):
    """``camera`` (perspective, framed for the aspect ``framed_for``) with its vertical field of
    view widened to show the same width at the narrower ``aspect``: a panel shows it whole."""
    import copy
    import math
    cam = copy.copy(camera)
    if framed_for > aspect:
        cam.fov = math.degrees(2 * math.atan(math.tan(math.radians(camera.fov) / 2) * framed_for / aspect))
    return cam


def _both(make_scene, raster_version, spp=SPP, max_depth=6, framed_for=None):
    def render(width, height):
        from ..scene import render as render_scene
        w = width // 2
        scene = make_scene()
        if framed_for is not None:          # the scene's camera frames a wider picture than a panel
            scene.camera = _fitted(scene.camera, framed_for, w / height)
        raster_scene = raster_version(scene)
        prefilter = ""
        if raster_scene.environment is not None:        # an asset's one-time cost, not the frame's
            from ..scene.shading import environment_light
            t = time.perf_counter()
            environment_light(raster_scene.environment)
            prefilter = f" (+{time.perf_counter() - t:.1f} s IBL)"
        render_scene(raster_scene, 4, 4)                  # kernels loaded, as the tracer's below
        t = time.perf_counter()
        raster = render_scene(raster_scene, w, height).color
        t_raster = time.perf_counter() - t
        # a first frame compiles the tracer's kernels (once per machine, then loads them): not timed
        render_scene(scene, 4, 4, integrator="path", spp=1, max_depth=max_depth, seed=1)
        t = time.perf_counter()
        traced = render_scene(scene, w, height, integrator="path", spp=spp, max_depth=max_depth, seed=1).color
        t_path = time.perf_counter() - t
        img = side_by_side([raster, traced], width)
        return img, (f"rasterized: {t_raster:.2f} s{prefilter}", f"path traced, {spp} spp: {t_path:.1f} s")
    return render


FIGURES = [
    Figure("precomputed_cornell", SECTION, "The Cornell box two ways. Real-time: one point light with a shadow "
           "map where the ceiling light is, and an ambient term standing in for the light the walls pass on. "
           "Pre-computed: the ceiling light is an emissive square and the path tracer follows the light "
           "bouncing around the room (soft shadows, red and green bleeding onto the blocks). The time of each "
           "is printed on it.", render=_both(lambda: _cornell(False), _raster_version), width=400, height=200,
           labels=("rasterized", "path traced")),
    Figure("precomputed_spheres", SECTION, "Glass and a mirror. The rasterizer reflects and refracts only an "
           "environment map (here none: the spheres show their diffuse colour's share); the path tracer "
           "refracts the room through the glass (Fresnel reflection, total internal reflection, the caustic "
           "on the floor) and mirrors it in the metal.", render=_both(lambda: _cornell(True), _raster_version), width=400, height=200,
           labels=("rasterized", "path traced")),
    Figure("precomputed_sky", SECTION, "Three spheres under an HDR sky: diffuse, rough metal (GGX) and glass. "
           "Real-time: image-based light from the sky (spherical harmonics for the diffuse light, prefiltered "
           "reflections for the metal and the glass) and its sun as a directional light with a shadow map. "
           "Pre-computed: the sky is the only light, sampled by its brightness; the glass focuses the sun into a "
           "caustic on the ground and the spheres see each other.",
           render=_both(_sky, _sky_raster_version, framed_for=1.5),
           width=400, height=200, labels=("rasterized", "path traced")),
    Figure("precomputed_still_life", SECTION, "still_life.toml, a textured still life (bricks.png on the ground, "
           "brick_cube.obj, a glossy torus knot and a gear), two ways. Real-time: GL's lights, the point light "
           "with a shadow map, an ambient term. Pre-computed: the same lights and fog, with the light the "
           "bricks pass on to the models traced (the glossy knot reflects the ground).",
           render=_both(_still_life, _still_life_raster_version, framed_for=1.3), width=400, height=200,
           labels=("rasterized", "path traced")),
]
