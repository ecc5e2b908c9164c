"""softgl's scene API against pyrender on Mesa llvmpipe (OSMesa), the same scenes in the same run.

    python benchmarks/vs_pyrender.py [--frames N] [--sizes 1920x1080,640x480] [--scenes A,B]
                                     [--pyrender-python PATH] [--images DIR] [--json FILE] [--linear]

Scenes (the softgl side is built by benchmarks/scene_api.py, so both benchmarks time the same
meshes):

=================  ===========================================================================
``sphere_vertex``  the 1M-triangle UV sphere (1000 x 500 quads) under one point light, GL's
                   per-vertex Phong (softgl's default material, white highlight, shininess 30)
``sphere_pbr``     the same sphere with ``Material(model="gltf_pbr")`` lit per pixel: grey
                   0.8, metallic 0, roughness 0.5 (the per-vertex material's glTF counterpart)
``spheres_shadow`` nine gltf_pbr spheres (3 x 3, metallic 0..1, roughness 0.2..0.84) on a
                   Lambertian plane under a directional light that casts shadows
=================  ===========================================================================

Each is timed at each size as the colour alone (``softgl.render(...).color``) and the colour
with depth (``.color`` then ``.depth``); pyrender's ``OffscreenRenderer.render`` always returns
both, so its one time is the denominator of both ratios (softgl / pyrender: below 1, softgl is
faster). Steady times are the fastest of ``--frames`` frames after a warm-up frame (which
compiles kernels or shaders and uploads meshes), as in benchmarks/scene_api.py.

pyrender runs in a subprocess with its own interpreter (``benchmarks/_pyrender_worker.py``,
timings back as JSON), because it pins PyOpenGL 3.1.0 and the test suite pins 3.1.10. Setup, once::

    python -m venv /work/venv-pyrender
    /work/venv-pyrender/bin/pip install pyrender
    /work/venv-pyrender/bin/pip install PyOpenGL==3.1.10 "numpy<2"
    export SOFTGL_PYRENDER_PYTHON=/work/venv-pyrender/bin/python   # or pass --pyrender-python

PyOpenGL 3.1.0 has no ``OSMesaCreateContextAttribs``, which pyrender's OSMesa platform imports,
and pyrender 0.1.45 uses ``np.infty``, gone in NumPy 2 (pip then warns that pyrender wants
PyOpenGL 3.1.0; it works with 3.1.10 and NumPy 1.26). Mesa's libOSMesa must be installed
(Debian: libosmesa6, which run-tests installs); the worker sets ``PYOPENGL_PLATFORM=osmesa``.
llvmpipe and softgl's kernels both use every core. The two renderers run one after the other,
pyrender first, never at the same time.

How the pyrender scene is made the same (``pyrender_spec``):

- the same vertex positions, normals and triangles, world transforms, camera pose, vertical
  field of view, near and far planes, and background;
- each mesh a ``MetallicRoughnessMaterial``: a gltf_pbr material's base colour, metallic and
  roughness; lambert as metallic 0, roughness 1; GL's Phong as metallic 0 and
  ``roughness = (2 / (shininess + 2))^(1/4)``, the inverse of ``Material.from_metallic_roughness``;
- each light at pyrender's intensity ``pi`` times softgl's colour (pyrender's Lambert term has
  the 1 / pi that softgl's leaves out); a directional light posed to shine down its -z along
  softgl's direction; a point light's ``1 / d^2`` matched to GL's constant attenuation at the
  mesh vertex nearest the light;
- ``ambient_light`` the scene's ambient times the ambient reflectance in units of the base
  colour, by which pyrender multiplies it: 1 for softgl's shading models, which do the same;
  GL's ambient over diffuse for GL's Phong (0.2 / 0.8 by default); the mean over the meshes;
- softgl's per-pixel scenes drawn with ``scene.srgb = True``, since pyrender gamma-encodes
  (``--linear``: softgl's default linear output, as benchmarks/scene_api.py times it).

What still differs, so is not the same work: pyrender draws into a 4x multisampled framebuffer
(softgl: one sample per pixel); its directional shadow map is 2048^2 over the scene's box
(softgl's 1024^2 over the bounding sphere, 3 x 3 PCF); it encodes with ``pow(c, 1/2.2)``
(softgl: the sRGB curve); it has no per-vertex lighting (``sphere_vertex`` is per pixel in
pyrender) and it gamma-encodes even then, where softgl writes GL's colour as GL defines it; its
point light falls off as ``1 / d^2`` where GL's default does not.

``--images DIR`` writes ``NAME_WxH_softgl.png``, ``NAME_WxH_pyrender.png`` and
``NAME_WxH_side_by_side.png`` (softgl left) and adds to the table the share of pixels whose
channels all agree within 8/255 (``agree8``) and the 99th percentile of the depths' relative
difference where both drew (``depth p99``; both are the distance along the view axis).
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from scene_api import million_triangle_sphere, pbr_spheres  # noqa: E402

WORKER = os.path.join(os.path.dirname(os.path.abspath(__file__)), "_pyrender_worker.py")
PYRENDER_PYTHON_VARIABLE = "SOFTGL_PYRENDER_PYTHON"
SCENES = ("sphere_vertex", "sphere_pbr", "spheres_shadow")


def build_scene(name, linear=False):
    """The softgl scene named ``name`` (one of :data:`SCENES`)."""
    from softgl.scene import Material
    if name == "sphere_vertex":
        return million_triangle_sphere()
    if name == "sphere_pbr":
        scene = million_triangle_sphere(Material(model="gltf_pbr", diffuse=(0.8, 0.8, 0.8), metallic=0.0,
                                                 roughness=0.5))
    elif name == "spheres_shadow":
        scene = pbr_spheres()
    else:
        raise ValueError(f"unknown scene {name!r}; known: {', '.join(SCENES)}")
    scene.srgb = not linear
    return scene


def roughness_for_shininess(shininess):
    """glTF roughness whose GGX lobe Blinn-Phong's ``shininess`` matches: the inverse of
    ``shininess = 2 / a^2 - 2`` with ``a = roughness^2`` (Material.from_metallic_roughness)."""
    return (2.0 / (shininess + 2.0)) ** 0.25


def pyrender_material(m):
    """``{base_color, metallic, roughness, double_sided}`` for a softgl Material."""
    base = [float(c) for c in m.diffuse]
    if m.model == "gltf_pbr":
        metallic, roughness = m.metallic or 0.0, 0.5 if m.roughness is None else m.roughness
    elif m.model == "lambert":
        metallic, roughness = 0.0, 1.0
    elif m.model is None:
        metallic, roughness = 0.0, roughness_for_shininess(m.shininess)
    else:
        raise ValueError(f"no pyrender counterpart for material model {m.model!r}")
    return {"base_color": base, "metallic": float(metallic), "roughness": float(roughness),
            "double_sided": bool(m.double_sided)}


def ambient_reflectance_over_base(m):
    """``(3,)``: what softgl's ambient reflectance is in units of the base colour, by which
    pyrender multiplies its ambient light: 1 for a shading model (softgl's per-pixel models
    reflect ambient light with the base colour too), GL's ``ambient / diffuse`` for GL's Phong."""
    if m.model is not None:
        return np.ones(3)
    diffuse = np.asarray(m.diffuse[:3], np.float64)
    return np.divide(m.ambient[:3], diffuse, out=np.ones(3), where=diffuse > 0)


def pose_shining_along(direction):
    """``world_from_light`` whose -z axis is ``direction`` (pyrender's lights shine down -z)."""
    d = np.asarray(direction, np.float64)
    z = -d / np.linalg.norm(d)
    helper = np.array([0.0, 1.0, 0.0]) if abs(z[1]) < 0.9 else np.array([1.0, 0.0, 0.0])
    x = np.cross(helper, z)
    x /= np.linalg.norm(x)
    pose = np.eye(4)
    pose[:3, 0], pose[:3, 1], pose[:3, 2] = x, np.cross(z, x), z
    return pose


def pyrender_spec(scene):
    """What the pyrender worker needs to draw ``scene``: ``(meta, arrays)``, meta JSON-ready."""
    from softgl.scene import DirectionalLight, PerspectiveCamera, PointLight
    arrays, materials, world_positions, ambient_over_base = {}, [], [], []
    for i, (node, world, _) in enumerate(scene.instances()):
        mesh = node.mesh
        arrays[f"positions_{i}"], arrays[f"normals_{i}"] = mesh.positions, mesh.normals
        arrays[f"indices_{i}"], arrays[f"world_{i}"] = mesh.indices, world
        materials.append(pyrender_material(mesh.material))
        ambient_over_base.append(ambient_reflectance_over_base(mesh.material))
        world_positions.append(mesh.positions @ world[:3, :3].T + world[:3, 3])
    world_positions = np.concatenate(world_positions)
    lights = []
    for light in scene.lights:
        color = np.asarray(light.diffuse[:3], np.float64)
        peak = float(color.max())
        entry = {"color": (color / peak if peak > 0 else np.ones(3)).tolist(),
                 "shadows": bool(getattr(light, "shadows", False))}
        if isinstance(light, DirectionalLight):
            entry.update(type="directional", pose=pose_shining_along(light.direction).tolist(),
                         intensity=math.pi * peak)
        elif isinstance(light, PointLight):
            k_c, k_l, k_q = light.attenuation
            if k_c > 0 and k_l == 0 and k_q == 0:         # GL's constant: match 1 / d^2 where d is least
                d = float(np.min(np.linalg.norm(world_positions - light.position, axis=1)))
                scale = d * d / k_c
            elif k_c == 0 and k_l == 0:
                scale = 1.0 / k_q
            else:
                raise ValueError(f"no pyrender counterpart for attenuation {tuple(light.attenuation)}")
            pose = np.eye(4)
            pose[:3, 3] = light.position
            entry.update(type="point", pose=pose.tolist(), intensity=math.pi * scale * peak)
        else:
            raise ValueError(f"no pyrender counterpart for {type(light).__name__}")
        lights.append(entry)
    cam = scene.camera
    if not isinstance(cam, PerspectiveCamera):
        raise ValueError("the benchmark scenes use a PerspectiveCamera")
    meta = {"materials": materials, "lights": lights,
            "camera": {"pose": cam.pose.tolist(), "fov": float(cam.fov), "near": float(cam.near),
                       "far": float(cam.far)},
            "ambient_light": (np.asarray(scene.ambient[:3]) * np.mean(ambient_over_base, axis=0)).tolist(),
            "background": [float(c) for c in scene.background]}
    return meta, arrays


def write_spec(path, scene):
    meta, arrays = pyrender_spec(scene)
    np.savez(path, meta=json.dumps(meta), **arrays)


def fastest(fn, frames):
    """The fastest of ``frames`` calls after a warm-up call, in ms, and the last result."""
    out = fn()
    times = []
    for _ in range(frames):
        t = time.perf_counter()
        out = fn()
        times.append(1e3 * (time.perf_counter() - t))
    return min(times), times, out


def color_and_depth(scene, width, height):
    """softgl's colour and depth of one frame, as pyrender's render returns them."""
    import softgl
    result = softgl.render(scene, width, height)
    return result.color, result.depth


def run_pyrender(python, spec_dir, frames, sizes, images):
    cmd = [python, WORKER, spec_dir, "--frames", str(frames), "--sizes", ",".join(f"{w}x{h}" for w, h in sizes)]
    if images:
        cmd += ["--images", images]
    env = dict(os.environ, PYOPENGL_PLATFORM="osmesa")
    env.pop("PYTHONPATH", None)                       # pyrender's interpreter, pyrender's packages
    done = subprocess.run(cmd, capture_output=True, text=True, env=env)
    if done.returncode != 0:
        raise SystemExit(f"the pyrender worker failed ({done.returncode}):\n{done.stderr[-4000:]}")
    return json.loads(done.stdout.strip().splitlines()[-1])


def agreement(a, b, tolerance=8):
    """The share of pixels whose channels all differ by at most ``tolerance``."""
    return float(np.mean(np.all(np.abs(a.astype(int) - b.astype(int)) <= tolerance, axis=-1)))


def depth_difference(ours, theirs):
    """The 99th percentile of ``|ours - theirs| / theirs`` where both drew (pyrender: 0 empty)."""
    both = np.isfinite(ours) & (ours > 0) & (theirs > 0)
    if not both.any():
        return float("nan")
    return float(np.percentile(np.abs(ours[both] - theirs[both]) / theirs[both], 99))


def compare_images(folder, name, w, h, color, depth):
    """Write softgl's image and a side-by-side with pyrender's; ``(share of pixels within 8/255,
    depth_difference)``."""
    from PIL import Image
    stem = os.path.join(folder, f"{name}_{w}x{h}")
    ours = np.ascontiguousarray(color[..., :3])
    Image.fromarray(ours).save(f"{stem}_softgl.png")
    theirs = np.asarray(Image.open(f"{stem}_pyrender.png").convert("RGB"))
    Image.fromarray(np.concatenate([ours, theirs], axis=1)).save(f"{stem}_side_by_side.png")
    return agreement(ours, theirs), depth_difference(depth, np.load(f"{stem}_pyrender_depth.npy"))



def parse_sizes(text):
    sizes = []
    for item in text.split(","):
        try:
            w, h = (int(v) for v in item.lower().split("x"))
        except ValueError:
            raise SystemExit(f"--sizes takes WxH[,WxH...], got {text!r}") from None
        if w < 1 or h < 1:
            raise SystemExit(f"--sizes must be positive, got {item!r}")
        sizes.append((w, h))
    return sizes


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=5, help="timed frames after the warm-up; the fastest counts")
    ap.add_argument("--sizes", default="1920x1080,640x480")
    ap.add_argument("--scenes", default=",".join(SCENES))
    ap.add_argument("--pyrender-python", default=os.environ.get(PYRENDER_PYTHON_VARIABLE),
                    help=f"pyrender's interpreter (default ${PYRENDER_PYTHON_VARIABLE})")
    ap.add_argument("--images", default=None, help="write both images of every scene and size here")
    ap.add_argument("--json", default=None, help="write the results here too")
    ap.add_argument("--linear", action="store_true", help="softgl's per-pixel scenes without sRGB encoding")
    args = ap.parse_args(argv)
    if args.frames < 1:
        raise SystemExit("--frames must be at least 1")
    sizes = parse_sizes(args.sizes)
    names = args.scenes.split(",")
    for name in names:
        if name not in SCENES:
            raise SystemExit(f"unknown scene {name!r}; known: {', '.join(SCENES)}")
    if not args.pyrender_python or not os.path.exists(args.pyrender_python):
        raise SystemExit(f"pyrender's interpreter not found ({args.pyrender_python!r}): pass --pyrender-python "
                         f"or set {PYRENDER_PYTHON_VARIABLE}; see this script's docstring for the venv")
    if args.images:
        os.makedirs(args.images, exist_ok=True)

    import softgl
    scenes = {name: build_scene(name, args.linear) for name in names}
    with tempfile.TemporaryDirectory() as spec_dir:
        for name, scene in scenes.items():
            write_spec(os.path.join(spec_dir, f"{name}.npz"), scene)
        theirs = run_pyrender(args.pyrender_python, spec_dir, args.frames, sizes, args.images)

    rows = []
    for name, scene in scenes.items():
        for w, h in sizes:
            color_ms, color_times, result = fastest(lambda: softgl.render(scene, w, h).color, args.frames)
            both_ms, both_times, (_, depth) = fastest(lambda: color_and_depth(scene, w, h), args.frames)
            py = theirs["scenes"][name][f"{w}x{h}"]
            row = {"scene": name, "size": f"{w}x{h}", "softgl_color_ms": color_ms, "softgl_color_depth_ms": both_ms,
                   "pyrender_ms": py["ms"], "ratio_color": color_ms / py["ms"], "ratio_color_depth": both_ms / py["ms"],
                   "softgl_color_times_ms": color_times, "softgl_color_depth_times_ms": both_times,
                   "pyrender_times_ms": py["times_ms"]}
            if args.images:
                row["agree_8"], row["depth_p99"] = compare_images(args.images, name, w, h, result, depth)
            rows.append(row)
            print(f"softgl {name} {w}x{h}: {color_ms:.1f} ms, with depth {both_ms:.1f} ms", file=sys.stderr)

    print(f"pyrender {theirs['versions']['pyrender']} on {theirs['renderer']}; {args.frames} frame(s), fastest kept")
    head = f"{'scene':16s} {'size':>9s} {'softgl ms':>10s} {'+depth ms':>10s} {'pyrender ms':>12s} " \
           f"{'ratio':>6s} {'+depth':>7s}" + (f" {'agree8':>7s} {'depth p99':>9s}" if args.images else "")
    print(head)
    for r in rows:
        print(f"{r['scene']:16s} {r['size']:>9s} {r['softgl_color_ms']:10.1f} {r['softgl_color_depth_ms']:10.1f} "
              f"{r['pyrender_ms']:12.1f} {r['ratio_color']:6.2f} {r['ratio_color_depth']:7.2f}"
              + (f" {100 * r['agree_8']:6.1f}% {100 * r['depth_p99']:8.3f}%" if args.images else ""))
    out = {"frames": args.frames, "linear": args.linear, "pyrender": theirs, "rows": rows}
    if args.json:
        with open(args.json, "w") as f:
            json.dump(out, f, indent=1)
    print(json.dumps({f"{r['scene']}_{r['size']}": [round(r[k], 1) for k in
                                                    ("softgl_color_ms", "softgl_color_depth_ms", "pyrender_ms")]
                      for r in rows}))


if __name__ == "__main__":
    main()
