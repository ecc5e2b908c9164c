"""Per-pixel frames of the scene API, for A/B runs across commits: fastest of N frames (ms) after a
warm-up, as JSON.

    PYTHONPATH=<checkout> python benchmarks/per_pixel.py [N]

Run it with PYTHONPATH set to each checkout (a ``git worktree`` of the older commit) in the same
session. The scenes: nine glTF PBR spheres on a plane with a directional shadow map (linear output,
as before sRGB became the PBR default), the same with image-based light, SSAO, ACES and sRGB, and a
1M-triangle sphere lit per vertex and with ``gltf_pbr``; at 1920x1080 and 640x480, colour alone and
colour with ``.depth``.
"""
import json
import sys
import time

import softgl
from softgl.gallery.shading import sky
from softgl.scene import Material, Mesh, PerspectiveCamera, DirectionalLight, PointLight, Scene, transform as T
try:
    from softgl.scene.settings import AmbientOcclusion
except ImportError:
    from softgl.scene.ambient_occlusion import AmbientOcclusion

def pbr(ibl=False):
    """Nine PBR spheres over a plane, a shadow-casting directional light."""
    s = Scene(ambient=(0.05, 0.05, 0.05, 1))
    for k in range(9):
        s.add(Mesh.sphere(0.45, 64, 32, material=Material(model="gltf_pbr", diffuse=(0.8, 0.5, 0.3), metallic=k / 8,
                                                          roughness=0.2 + 0.08 * k)),
              T.translate(-2.0 + (k % 3) * 2.0, 1.0 - (k // 3) * 1.0, 0))
    s.add(Mesh.plane(8, material=Material(model="lambert", diffuse=(0.6, 0.6, 0.6))), T.translate(0, -1.6, 0))
    s.add(DirectionalLight((-0.4, -1, -0.5), shadows=True))
    s.add(PerspectiveCamera(fov=40).look_at((0, 1.0, 6.0), (0, 0, 0)))
    s.srgb = False
    if ibl:
        s.environment, s.tone_mapping, s.srgb = sky(), "aces", True
        s.ambient_occlusion = AmbientOcclusion()
    return s

def sphere(material=None):
    """A 1M-triangle sphere under a point light."""
    s = Scene()
    s.add(Mesh.sphere(1.0, 1000, 500, material=material or Material(specular=(1, 1, 1), shininess=30)))
    s.add(PointLight((2.0, 3.0, 4.0)))
    s.add(PerspectiveCamera(fov=40).look_at((0, 0, 3.5)))
    return s

def fastest(fn, n):
    fn(); ts = []
    for _ in range(n):
        t = time.perf_counter(); fn(); ts.append(time.perf_counter() - t)
    return round(1e3 * min(ts), 1)



def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 3
    rows = {}
    for name, scene in (("pbr_shadow", pbr()), ("pbr_ibl_ao", pbr(True)), ("sphere_vertex", sphere()),
                        ("sphere_pbr", sphere(Material(model="gltf_pbr", diffuse=(0.8, 0.8, 0.8), roughness=0.5)))):
        for w, h in ((1920, 1080), (640, 480)):
            rows[f"{name}_{w}x{h}"] = fastest(lambda: softgl.render(scene, w, h), n)
            rows[f"{name}_{w}x{h}_with_depth"] = fastest(lambda: softgl.render(scene, w, h).depth, n)
    print(json.dumps(rows))


if __name__ == "__main__":
    main()
