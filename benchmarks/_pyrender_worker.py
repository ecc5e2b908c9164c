"""The pyrender side of benchmarks/vs_pyrender.py; run by it with pyrender's own interpreter.

    PYOPENGL_PLATFORM=osmesa /work/venv-pyrender/bin/python benchmarks/_pyrender_worker.py \
        SPEC_DIR --frames N --sizes 1920x1080,640x480 [--images DIR]

SPEC_DIR holds one ``NAME.npz`` per scene, written by ``vs_pyrender.write_spec``: ``meta`` (a
JSON string: camera, lights, ambient, background, one material per mesh) and per mesh ``i``
the arrays ``positions_i`` (V, 3), ``normals_i`` (V, 3), ``indices_i`` (F, 3) and
``world_i`` (4, 4). Each scene is drawn at each size by one ``OffscreenRenderer``: a warm-up
frame (it uploads the meshes and compiles the shaders), then ``--frames`` timed calls of
``OffscreenRenderer.render``, which always returns the colour and the depth. The last line of
stdout is JSON: ``{"renderer": GL_RENDERER, "versions": {...}, "scenes": {NAME: {"WxH":
{"ms": fastest, "times_ms": [...]}}}}``. With ``--images`` the last colour of each scene and
size is written to ``DIR/NAME_WxH_pyrender.png`` and its depth to ``NAME_WxH_pyrender_depth.npy``.

This file imports nothing of softgl: pyrender's interpreter need not have it.
"""
import argparse
import glob
import json
import os
import sys
import time

os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")

import numpy as np  # noqa: E402
import pyrender  # noqa: E402


def build_scene(spec):
    """A pyrender.Scene from one spec file's arrays and meta."""
    meta = json.loads(str(spec["meta"]))
    scene = pyrender.Scene(bg_color=meta["background"], ambient_light=meta["ambient_light"])
    for i, m in enumerate(meta["materials"]):
        material = pyrender.MetallicRoughnessMaterial(
            baseColorFactor=m["base_color"], metallicFactor=m["metallic"], roughnessFactor=m["roughness"],
            doubleSided=m["double_sided"])
        primitive = pyrender.Primitive(positions=spec[f"positions_{i}"].astype(np.float32),
                                       normals=spec[f"normals_{i}"].astype(np.float32),
                                       indices=spec[f"indices_{i}"].astype(np.uint32), material=material)
        scene.add(pyrender.Mesh([primitive]), pose=spec[f"world_{i}"])
    for light in meta["lights"]:
        if light["type"] == "directional":
            scene.add(pyrender.DirectionalLight(color=light["color"], intensity=light["intensity"]),
                      pose=np.array(light["pose"]))
        else:
            scene.add(pyrender.PointLight(color=light["color"], intensity=light["intensity"]),
                      pose=np.array(light["pose"]))
    cam = meta["camera"]
    scene.add(pyrender.PerspectiveCamera(yfov=np.radians(cam["fov"]), znear=cam["near"], zfar=cam["far"]),
              pose=np.array(cam["pose"]))
    flags = pyrender.RenderFlags.NONE
    if any(light["shadows"] for light in meta["lights"]):
        flags |= pyrender.RenderFlags.SHADOWS_DIRECTIONAL
    return scene, flags


def gl_renderer(r):
    """GL_RENDERER of the renderer's context (llvmpipe under OSMesa)."""
    from OpenGL.GL import GL_RENDERER, glGetString
    r._platform.make_current()
    try:
        return glGetString(GL_RENDERER).decode()
    finally:
        r._platform.make_uncurrent()


def time_scene(scene, flags, width, height, frames, image_path=None):
    r = pyrender.OffscreenRenderer(width, height)
    try:
        renderer = gl_renderer(r)
        r.render(scene, flags)
        times = []
        for _ in range(frames):
            t = time.perf_counter()
            color, depth = r.render(scene, flags)
            times.append(1e3 * (time.perf_counter() - t))
        if image_path is not None:
            from PIL import Image
            Image.fromarray(color).save(image_path)
            np.save(image_path[:-len(".png")] + "_depth.npy", depth)
        return {"ms": min(times), "times_ms": times}, renderer
    finally:
        r.delete()


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("spec_dir")
    ap.add_argument("--frames", type=int, default=5)
    ap.add_argument("--sizes", default="1920x1080,640x480")
    ap.add_argument("--images", default=None)
    args = ap.parse_args()
    sizes = [tuple(int(v) for v in s.split("x")) for s in args.sizes.split(",")]
    out = {"renderer": None, "scenes": {},
           "versions": {"pyrender": pyrender.__version__, "PyOpenGL": __import__("OpenGL").__version__,
                        "numpy": np.__version__, "python": sys.version.split()[0]}}
    for path in sorted(glob.glob(os.path.join(args.spec_dir, "*.npz"))):
        name = os.path.splitext(os.path.basename(path))[0]
        with np.load(path) as spec:
            scene, flags = build_scene(spec)
        rows = out["scenes"][name] = {}
        for w, h in sizes:
            image = None if args.images is None else os.path.join(args.images, f"{name}_{w}x{h}_pyrender.png")
            rows[f"{w}x{h}"], out["renderer"] = time_scene(scene, flags, w, h, args.frames, image)
            print(f"pyrender {name} {w}x{h}: {rows[f'{w}x{h}']['ms']:.1f} ms", file=sys.stderr)
    print(json.dumps(out))


if __name__ == "__main__":
    main()
