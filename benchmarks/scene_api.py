"""Scene API timings: a 1M-triangle mesh at 1920x1080 through softgl.render and through the
equivalent softgl.gl program, the outputs pass, the shipped still life at 640x480, and the
time from a fresh process to the first frame of `softgl render` (kernels cached).

    python benchmarks/scene_api.py [--frames N]

Steady times are the fastest of N frames after the first.
"""
import argparse
import json
import subprocess
import sys
import time

import numpy as np


def fastest(fn, frames):
    fn()
    times = []
    for _ in range(frames):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return 1e3 * min(times)


def million_triangle_sphere(material=None):
    """A UV sphere of 1000 x 500 quads (999,000 triangles) under one point light, seen from +z.

    ``material`` defaults to GL's per-vertex Phong with a white highlight (shininess 30)."""
    from softgl.scene import Material, Mesh, PerspectiveCamera, PointLight, Scene
    if material is None:
        material = Material(specular=(1, 1, 1), shininess=30)
    scene = Scene()
    scene.add(Mesh.sphere(1.0, 1000, 500, material=material))
    scene.add(PointLight((2.0, 3.0, 4.0)))
    scene.add(PerspectiveCamera(fov=40).look_at((0, 0, 3.5)))
    return scene


def pbr_spheres():
    """Nine glTF PBR spheres (3 x 3; metallic 0..1, roughness 0.2..0.84) on a Lambertian plane,
    one directional light casting shadows: the per-pixel frame of issue 16."""
    from softgl.scene import DirectionalLight, Material, Mesh, PerspectiveCamera, Scene, transform as T
    pbr = Scene(ambient=(0.05, 0.05, 0.05, 1))
    for k in range(9):
        pbr.add(Mesh.sphere(0.45, 64, 32, material=Material(model="gltf_pbr", diffuse=(0.8, 0.5, 0.3), metallic=k / 8,
                                                            roughness=0.2 + 0.08 * k)),
                T.translate(-2.0 + (k % 3) * 2.0, 1.0 - (k // 3) * 1.0, 0))
    pbr.add(Mesh.plane(8, material=Material(model="lambert", diffuse=(0.6, 0.6, 0.6))), T.translate(0, -1.6, 0))
    pbr.add(DirectionalLight((-0.4, -1, -0.5), shadows=True))
    pbr.add(PerspectiveCamera(fov=40).look_at((0, 1.0, 6.0), (0, 0, 0)))
    return pbr


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=5)
    args = ap.parse_args()
    import softgl
    from softgl import gl
    from softgl.gallery.models import data_path

    scene = million_triangle_sphere()
    sphere = scene.nodes[0].mesh
    rows = {"triangles": len(sphere.indices)}
    rows["scene_color_ms"] = fastest(lambda: softgl.render(scene, 1920, 1080), args.frames)
    rows["scene_color_and_outputs_ms"] = fastest(lambda: softgl.render(scene, 1920, 1080).depth, args.frames)

    cam = scene.camera
    proj, view = cam.clip_from_eye(1920 / 1080), cam.eye_from_world
    idx = sphere.indices.astype(np.uint32)

    def gl_frame():
        gl.create_context(1920, 1080)
        gl.glViewport(0, 0, 1920, 1080)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glEnable(gl.GL_NORMALIZE)
        gl.glEnable(gl.GL_CULL_FACE)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadMatrixf(proj.T.astype(np.float32))
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadMatrixf(view.T.astype(np.float32))
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (2.0, 3.0, 4.0, 1.0))
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (1, 1, 1, 1))
        gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 30)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glVertexPointer(3, gl.GL_DOUBLE, 0, sphere.positions)
        gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
        gl.glNormalPointer(gl.GL_DOUBLE, 0, sphere.normals)
        gl.glDrawElements(gl.GL_TRIANGLES, idx.size, gl.GL_UNSIGNED_INT, idx)
        return gl.read_image()
    rows["gl_facade_ms"] = fastest(gl_frame, args.frames)

    from softgl.gallery.shading import sky
    from softgl.scene.ambient_occlusion import AmbientOcclusion
    pbr = pbr_spheres()
    rows["per_pixel_pbr_shadow_1080p_ms"] = fastest(lambda: softgl.render(pbr, 1920, 1080), args.frames)
    pbr.environment, pbr.tone_mapping, pbr.srgb = sky(), "aces", True
    pbr.ambient_occlusion = AmbientOcclusion()
    rows["per_pixel_pbr_ibl_ao_1080p_ms"] = fastest(lambda: softgl.render(pbr, 1920, 1080), args.frames)
    rows["per_pixel_pbr_ibl_ao_640x480_ms"] = fastest(lambda: softgl.render(pbr, 640, 480), args.frames)

    still = softgl.load(data_path("still_life.toml"))
    rows["still_life_640x480_ms"] = fastest(lambda: softgl.render(still, 640, 480), args.frames)
    rows["still_life_640x480_fps"] = 1e3 / rows["still_life_640x480_ms"]

    code = ("import time; t = time.perf_counter(); import softgl; from softgl.gallery.models import data_path; "
            "s = softgl.load(data_path('still_life.toml')); softgl.render(s, 640, 480); "
            "print(time.perf_counter() - t)")
    rows["cold_process_first_frame_s"] = min(float(subprocess.run([sys.executable, "-c", code], capture_output=True,
                                                                   text=True, check=True).stdout) for _ in range(3))
    for k, v in rows.items():
        print(f"{k:32s} {v:.3f}" if isinstance(v, float) else f"{k:32s} {v}")
    print(json.dumps(rows))


if __name__ == "__main__":
    main()
