"""Per-pixel frames of the scene API, for A/B runs across commits: fastest of N frames (ms) after a
warm-up, as JSON.

    PYTHONPATH=<checkout> python benchmarks/per_pixel.py [N]

Run it with PYTHONPATH set to each checkout (a ``git worktree`` of the older commit) in the same
session. The scenes are scene_api.py's: the nine glTF PBR spheres with a shadow map (linear output,
as before sRGB became the PBR default), the same with image-based light, SSAO, ACES and sRGB, and the
1M-triangle sphere lit per vertex and with ``gltf_pbr``; at 1920x1080 and 640x480, colour alone and
colour with ``.depth``.
"""
import json
import sys

from scene_api import fastest, million_triangle_sphere, pbr_spheres


def scenes():
    from softgl.gallery.shading import sky
    from softgl.scene import AmbientOcclusion, Material
    plain = pbr_spheres()
    plain.srgb = False
    ibl = pbr_spheres()
    ibl.environment, ibl.tone_mapping, ibl.srgb = sky(), "aces", True
    ibl.ambient_occlusion = AmbientOcclusion()
    return (("pbr_shadow", plain), ("pbr_ibl_ao", ibl), ("sphere_vertex", million_triangle_sphere()),
            ("sphere_pbr", million_triangle_sphere(Material(model="gltf_pbr", diffuse=(0.8, 0.8, 0.8),
                                                              roughness=0.5))))


def main():
    import softgl
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 3
    rows = {}
    for name, scene in scenes():
        for w, h in ((1920, 1080), (640, 480)):
            rows[f"{name}_{w}x{h}"] = round(fastest(lambda: softgl.render(scene, w, h), n), 1)
            rows[f"{name}_{w}x{h}_with_depth"] = round(fastest(lambda: softgl.render(scene, w, h).depth, n), 1)
    print(json.dumps(rows))


if __name__ == "__main__":
    main()
