"""Write the model and scene files softgl ships in softgl/data (the gallery's last section
and the defaults of `softgl render` examples). Run from the repository root:

    python tools/make_sample_models.py

The files are made here, from softgl's own shapes and procedural textures, with the test
suite's format writers (tests/io/writers.py), so no third-party asset is redistributed.
"""
import json
import math
import sys
from pathlib import Path

import numpy as np
from PIL import Image

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
from softgl.scene import Mesh, transform as T            # noqa: E402
from tests.io.writers import Gltf, write_obj, write_ply_ascii, write_stl_binary   # noqa: E402

OUT = Path(__file__).resolve().parent.parent / "softgl" / "data"


def bricks(w=128, h=128):
    v, u = np.mgrid[0:h, 0:w]
    row = v // 16
    shifted = (u + (row % 2) * 16) % 32
    mortar = (v % 16 < 2) | (shifted < 2)
    rng = np.random.default_rng(7)
    tint = rng.uniform(0.8, 1.1, size=(h // 16 + 1, w // 32 + 2))[row, (u + (row % 2) * 16) // 32]
    img = np.where(mortar[..., None], [200, 196, 186], np.array([170, 74, 50]) * tint[..., None])
    noise = rng.normal(0, 6, size=(h, w, 1))
    return np.clip(img + noise, 0, 255).astype(np.uint8)


def upright_texcoords(positions, normals, size=1.0):
    """Per-vertex (u, v) of a cube's faces with the texture upright on every side face: v
    runs up world +y, u to the right as seen from outside (right = up x n); the top face has
    its up along -z and the bottom along +z, so a brick row runs along x there too."""
    n = np.rint(normals).astype(int)
    up = np.where(np.abs(n[:, 1:2]) == 1, [0, 0, -1] * n[:, 1:2], [0, 1, 0]).astype(float)
    right = np.cross(up, n)
    p = positions / size
    return np.stack([np.sum(p * right, 1) + 0.5, np.sum(p * up, 1) + 0.5], 1)


def marble(n=128):
    v, u = np.mgrid[0:n, 0:n] / n
    t = np.sin(8 * u + 3 * np.sin(5 * v) + 2 * np.sin(11 * u * v)) * 0.5 + 0.5
    return (np.stack([230 - 60 * t, 228 - 50 * t, 222 - 30 * t], -1)).astype(np.uint8)


def torus_knot(p=2, q=3, n=240, sides=12, r_tube=0.18):
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    r = np.cos(q * t) + 2
    c = np.stack([r * np.cos(p * t), np.sin(q * t), r * np.sin(p * t)], 1) * 0.45
    tangent = np.roll(c, -1, 0) - np.roll(c, 1, 0)
    tangent /= np.linalg.norm(tangent, axis=1, keepdims=True)
    normal = np.cross(tangent, [0, 1, 0])
    normal /= np.linalg.norm(normal, axis=1, keepdims=True)
    binormal = np.cross(tangent, normal)
    a = np.linspace(0, 2 * np.pi, sides, endpoint=False)
    ring = np.cos(a)[None, :, None] * normal[:, None] + np.sin(a)[None, :, None] * binormal[:, None]
    pos = (c[:, None] + r_tube * ring).reshape(-1, 3)
    i, j = np.meshgrid(np.arange(n), np.arange(sides), indexing="ij")
    a0 = i * sides + j
    a1 = ((i + 1) % n) * sides + j
    a2 = ((i + 1) % n) * sides + (j + 1) % sides
    a3 = i * sides + (j + 1) % sides
    faces = np.concatenate([np.stack([a0, a1, a2], -1).reshape(-1, 3), np.stack([a0, a2, a3], -1).reshape(-1, 3)])
    hue = (i / n).reshape(-1)
    colors = np.stack([0.5 + 0.5 * np.cos(2 * np.pi * (hue + k / 3)) for k in range(3)], 1)
    return pos, faces, (colors * 255).round().astype(np.uint8), ring.reshape(-1, 3)


def gear(teeth=14, r_in=0.8, r_out=1.0, depth=0.3):
    angles = np.linspace(0, 2 * np.pi, teeth * 4, endpoint=False)
    radius = np.where((np.arange(teeth * 4) // 2) % 2 == 0, r_out, r_in)
    outline = np.stack([radius * np.cos(angles), radius * np.sin(angles)], 1)
    hole = 0.25 * np.stack([np.cos(angles), np.sin(angles)], 1)
    tris = []
    m = len(outline)
    for k in range(m):
        a, b = outline[k], outline[(k + 1) % m]
        ha, hb = hole[k], hole[(k + 1) % m]
        for z, flip in ((depth / 2, False), (-depth / 2, True)):
            quad = [[*ha, z], [*a, z], [*b, z], [*hb, z]]
            t1, t2 = [quad[0], quad[1], quad[2]], [quad[0], quad[2], quad[3]]
            tris += [t[::-1] for t in (t1, t2)] if flip else [t1, t2]
        for p, q, outward in ((a, b, True), (ha, hb, False)):
            top, bot = [[*p, depth / 2], [*q, depth / 2]], [[*p, -depth / 2], [*q, -depth / 2]]
            t1, t2 = [bot[0], bot[1], top[1]], [bot[0], top[1], top[0]]
            tris += [t1, t2] if outward else [t1[::-1], t2[::-1]]
    return np.array(tris)


def main():
    OUT.mkdir(exist_ok=True)
    # OBJ + MTL + texture: a brick cube
    Image.fromarray(bricks()).save(OUT / "bricks.png")
    cube = Mesh.cube(1.0)
    # Mesh.cube's own texcoords turn the bricks on end on two faces; lay every face's rows level
    write_obj(OUT / "brick_cube.obj", cube.positions, cube.indices, upright_texcoords(cube.positions, cube.normals),
              cube.normals,
              mtl={"Ka": "0.3 0.3 0.3", "Kd": "1 1 1", "Ks": "0.15 0.15 0.15", "Ns": "12", "illum": "2",
                   "map_Kd": "bricks.png"}, mtl_name="brick")
    # PLY with vertex colours: a torus knot
    pos, faces, colors, normals = torus_knot()
    write_ply_ascii(OUT / "torus_knot.ply", pos, faces, colors=colors, normals=normals)
    # STL: a gear
    write_stl_binary(OUT / "gear.stl", gear())
    # glTF + GLB: a marble pedestal with a gold teapot and a glass ball, a camera and two lights
    g = Gltf()
    Image.fromarray(marble()).save(OUT / "marble.png")

    def add_mesh(mesh, material, name):
        uv = mesh.texcoords.copy()
        uv[:, 1] = 1 - uv[:, 1]
        attrs = {"POSITION": g.accessor(mesh.positions, "VEC3"), "NORMAL": g.accessor(mesh.normals, "VEC3"),
                 "TEXCOORD_0": g.accessor(uv, "VEC2")}
        idx = g.accessor(mesh.indices.ravel(), "SCALAR", 5125, indices=True)
        return g.add("meshes", {"name": name, "primitives": [{"attributes": attrs, "indices": idx, "material": material}]})
    g.add("samplers", {"magFilter": 9729, "minFilter": 9987, "wrapS": 10497, "wrapT": 10497})
    g.image(marble(), embed=False, uri="marble.png")
    g.add("textures", {"sampler": 0, "source": 0})
    g.add("materials", {"name": "marble", "pbrMetallicRoughness": {"baseColorTexture": {"index": 0},
                                                                    "metallicFactor": 0.0, "roughnessFactor": 0.35}})
    g.add("materials", {"name": "gold", "pbrMetallicRoughness": {"baseColorFactor": [1.0, 0.78, 0.34, 1.0],
                                                                  "metallicFactor": 0.8, "roughnessFactor": 0.45}})
    g.add("materials", {"name": "glass", "alphaMode": "BLEND", "doubleSided": True, "pbrMetallicRoughness": {
        "baseColorFactor": [0.6, 0.85, 1.0, 0.35], "metallicFactor": 0.0, "roughnessFactor": 0.1}})
    add_mesh(Mesh.cylinder(1.1, 0.4, 48), 0, "pedestal")
    add_mesh(Mesh.teapot(0.5, 8), 1, "teapot")
    add_mesh(Mesh.sphere(0.3, 32, 16), 2, "ball")
    g.add("cameras", {"type": "perspective", "perspective": {"yfov": math.radians(38), "znear": 0.3, "zfar": 30}})
    g.doc["extensionsUsed"] = ["KHR_lights_punctual"]
    g.doc["extensions"] = {"KHR_lights_punctual": {"lights": [
        {"type": "directional", "color": [1.0, 0.96, 0.9], "intensity": 0.9},
        {"type": "spot", "color": [0.6, 0.7, 1.0], "intensity": 12.0, "spot": {"innerConeAngle": 0.25,
                                                                               "outerConeAngle": 0.55}}]}}
    sun = [-0.3535534, 0.3535534, 0.1464466, 0.8535534]
    g.doc["nodes"] = [
        {"name": "pedestal", "mesh": 0, "children": [1]},
        {"name": "teapot", "mesh": 1, "translation": [0.0, 0.45, 0.0], "rotation": [0, 0.2588190, 0, 0.9659258],
         "children": [2]},
        {"name": "ball", "mesh": 2, "translation": [0.75, 0.15, 0.55]},
        {"name": "camera", "camera": 0, "matrix": T.look_at((2.2, 1.9, 3.2), (0, 0.45, 0)).T.ravel().tolist()},
        {"name": "sun", "rotation": sun, "extensions": {"KHR_lights_punctual": {"light": 0}}},
        {"name": "spot", "matrix": T.look_at((-1.5, 2.5, 1.0), (0, 0.4, 0)).T.ravel().tolist(),
         "extensions": {"KHR_lights_punctual": {"light": 1}}}]
    g.doc["scenes"] = [{"nodes": [0, 3, 4, 5]}]
    g.doc["scene"] = 0
    g.write_gltf(OUT / "pedestal.gltf", bin_name="pedestal.bin")
    g.doc["images"] = []
    g.image(marble(), embed=True)
    g.write_glb(OUT / "pedestal.glb")
    # Scene files
    (OUT / "still_life.toml").write_text('''# A still life from model files and primitives: `softgl render still_life.toml -o still.png`
[render]
width = 640
height = 400
background = [0.12, 0.13, 0.16]

[camera]
type = "perspective"
position = [0.0, 2.2, 6.0]
target = [0.0, 0.4, 0.0]
fov = 38

[[lights]]
type = "point"
position = [3.0, 5.0, 4.0]
color = [1.0, 0.95, 0.85]
attenuation = [1.0, 0.0, 0.005]

[[lights]]
type = "directional"
direction = [1.0, -0.4, -0.5]
diffuse = [0.25, 0.3, 0.45]
specular = [0, 0, 0]

[fog]
mode = "linear"
start = 6.0
end = 16.0
color = [0.12, 0.13, 0.16]

[[objects]]
primitive = "plane"
params = { size = 30.0, divisions = 30 }
translate = [0.0, -0.5, 0.0]
material = { diffuse = [0.5, 0.55, 0.5], diffuse_texture = { file = "bricks.png", scale = [8.0, 8.0] } }

[[objects]]
file = "brick_cube.obj"
translate = [-1.6, 0.0, 0.3]
rotate = [25, 0, 1, 0]

[[objects]]
file = "torus_knot.ply"
translate = [0.1, 0.55, -0.2]
scale = 0.8
material = { specular = [0.8, 0.8, 0.8], shininess = 50 }

[[objects]]
file = "gear.stl"
translate = [1.7, 0.2, 0.6]
rotate = [-70, 1, 0, 0]
scale = 0.7
material = { diffuse = [0.6, 0.62, 0.66], specular = [1, 1, 1], shininess = 90 }
''')
    (OUT / "shininess.json").write_text(json.dumps({
        "render": {"width": 720, "height": 180, "background": [0.05, 0.05, 0.07]},
        "camera": {"type": "orthographic", "height": 2.4, "position": [0, 0, 5], "target": [0, 0, 0]},
        "lights": [{"type": "point", "position": [-2, 3, 4], "color": [1, 1, 1]}],
        # each sphere centred in a quarter of the 9.6-unit-wide view, where the gallery labels it
        "objects": [{"primitive": "sphere", "translate": [-3.6 + 2.4 * k, 0, 0], "params": {"radius": 0.95},
                     "material": {"diffuse": [0.75, 0.2, 0.15], "specular": [1, 1, 1], "shininess": s}}
                    for k, s in enumerate([5, 20, 60, 128])]}, indent=1) + "\n")
    print("wrote", ", ".join(sorted(p.name for p in OUT.iterdir())))


if __name__ == "__main__":
    main()
