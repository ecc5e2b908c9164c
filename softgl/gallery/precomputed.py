"""Gallery figures contrasting real-time and pre-computed rendering: the same scene drawn by
the rasterizer (a point light with a shadow map where the box's ceiling light is, an
ambient term for the light bouncing off the walls) and by the path tracer (the ceiling
light an emissive quad; every bounce traced), each with the time it took."""
import time

from . import Figure, side_by_side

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
    for node, _ in s.root.walk():
        if node.mesh is not None:
            node.mesh.material = node.mesh.material.copy(model="lambert")
    return s


def _both(spheres):
    def render(width, height):
        from ..path.scenes import cornell_box
        from ..scene import render as render_scene
        w = width // 2
        scene = cornell_box(spheres=spheres, flat=not spheres, smooth_spheres=spheres)
        t = time.perf_counter()
        raster = render_scene(_raster_version(scene), w, height).color
        t_raster = time.perf_counter() - t
        scene.srgb = True           # linear radiance shown as a display shows it
        t = time.perf_counter()
        traced = render_scene(scene, w, height, integrator="path", spp=SPP, max_depth=6, seed=1).color
        t_path = time.perf_counter() - t
        img = side_by_side([raster, traced], width)
        return img, (f"rasterized: {t_raster:.2f} s", f"path traced, {SPP} spp: {t_path:.1f} s")
    return render


FIGURES = [
    Figure("precomputed_cornell", SECTION, "The Cornell box two ways. Real-time: one point light with a shadow "
           "map where the ceiling light is, and an ambient term standing in for the light the walls pass on. "
           "Pre-computed: the ceiling light is an emissive square and the path tracer follows the light "
           "bouncing around the room (soft shadows, red and green bleeding onto the blocks). The time of each "
           "is printed on it.", render=_both(False), width=400, height=200,
           labels=("rasterized", "path traced")),
    Figure("precomputed_spheres", SECTION, "Glass and a mirror. The rasterizer reflects and refracts only an "
           "environment map (here none: the spheres show their diffuse colour's share); the path tracer "
           "refracts the room through the glass (Fresnel reflection, total internal reflection, the caustic "
           "on the floor) and mirrors it in the metal.", render=_both(True), width=400, height=200,
           labels=("rasterized", "path traced")),
]
