"""A scene file is the same picture as the scene it describes, built by hand."""
import json

import numpy as np

import softgl
from softgl.scene import (Fog, Material, Mesh, PerspectiveCamera, PointLight, Scene, SpotLight, Texture,
                          transform as T)

from .test_loaders import checker


def test_scene_file_equals_the_scene_built_by_hand(tmp_path):
    from PIL import Image
    Image.fromarray(checker()).save(tmp_path / "check.png")
    data = {
        "render": {"width": 96, "height": 72, "background": [0.1, 0.2, 0.3], "outputs": ["color", "depth"]},
        "camera": {"position": [1, 2, 5], "target": [0, 0, 0], "fov": 35, "near": 0.5, "far": 30},
        "lights": [{"type": "point", "position": [2, 3, 2], "color": [1, 0.9, 0.8], "attenuation": [1, 0.05, 0]},
                   {"type": "spot", "position": [0, 4, 0], "direction": [0, -1, 0], "spot_cutoff": 25,
                    "spot_exponent": 5, "diffuse": [0.3, 0.3, 0.8]},
                   {"type": "ambient", "color": [0.05, 0.05, 0.05]}],
        "fog": {"mode": "exp2", "density": 0.08, "color": [0.1, 0.2, 0.3]},
        "objects": [
            {"primitive": "sphere", "params": {"radius": 0.7}, "translate": [-0.8, 0, 0], "id": 5,
             "material": {"specular": [1, 1, 1], "shininess": 40, "diffuse_texture": "check.png"}},
            {"primitive": "cube", "translate": [0.9, 0, 0], "rotate": [30, 0, 1, 0], "scale": [0.8, 1.2, 0.8],
             "material": {"diffuse": [0.2, 0.8, 0.3], "shading": "flat"}}]}
    (tmp_path / "s.json").write_text(json.dumps(data))
    (tmp_path / "s.toml").write_text(_toml(data))
    hand = Scene(background=(0.1, 0.2, 0.3), fog=Fog("exp2", density=0.08, color=(0.1, 0.2, 0.3)))
    hand.camera = PerspectiveCamera(fov=35, near=0.5, far=30).look_at((1, 2, 5), (0, 0, 0))
    hand.add(PointLight((2, 3, 2), color=(1, 0.9, 0.8), attenuation=(1, 0.05, 0)))
    hand.add(SpotLight((0, 4, 0), (0, -1, 0), spot_cutoff=25, spot_exponent=5, diffuse=(0.3, 0.3, 0.8)))
    hand.add(softgl.AmbientLight((0.05, 0.05, 0.05)))
    hand.add(Mesh.sphere(0.7, material=Material(specular=(1, 1, 1), shininess=40,
                                                diffuse_texture=Texture(checker()))), T.translate(-0.8, 0, 0), id=5)
    hand.add(Mesh.cube(material=Material(diffuse=(0.2, 0.8, 0.3), shading="flat")),
             T.translate(0.9, 0, 0) @ T.rotate(30, (0, 1, 0)) @ T.scale(0.8, 1.2, 0.8))
    want = softgl.render(hand, 96, 72)
    assert len(np.unique(want.color.reshape(-1, 4), axis=0)) > 50
    for name in ("s.json", "s.toml"):
        loaded = softgl.load(tmp_path / name)
        assert loaded.render_settings == {"width": 96, "height": 72, "outputs": ["color", "depth"]}
        got = softgl.render(loaded, 96, 72)
        assert np.array_equal(got.color, want.color), name
        assert np.array_equal(got.ids, want.ids) and 5 in got.ids


def test_file_objects_take_material_overrides(tmp_path):
    from .writers import write_obj
    cube = Mesh.cube()
    write_obj(tmp_path / "c.obj", cube.positions, cube.indices, normals=cube.normals, mtl={"Kd": "1 0 0"})
    (tmp_path / "s.toml").write_text('[[objects]]\nfile = "c.obj"\nmaterial = { diffuse = [0, 0, 1], shininess = 7 }\n')
    (node, _, _), = softgl.load(tmp_path / "s.toml").instances()
    m = node.mesh.material
    assert np.allclose(m.diffuse[:3], [0, 0, 1]) and m.shininess == 7 and m.name == "m"


def _toml(data):
    """A minimal TOML writer for the test's data (tables, arrays of tables, inline tables)."""
    def value(v):
        if isinstance(v, dict):
            return "{ " + ", ".join(f"{k} = {value(x)}" for k, x in v.items()) + " }"
        if isinstance(v, list):
            return "[" + ", ".join(value(x) for x in v) + "]"
        if isinstance(v, str):
            return json.dumps(v)
        return repr(v)
    lines = []
    for key, v in data.items():
        if isinstance(v, dict):
            lines.append(f"[{key}]")
            lines += [f"{k} = {value(x)}" for k, x in v.items()]
        else:
            for item in v:
                lines.append(f"[[{key}]]")
                lines += [f"{k} = {value(x)}" for k, x in item.items()]
    return "\n".join(lines) + "\n"


def test_scene_file_sets_the_per_pixel_features(tmp_path):
    from PIL import Image
    Image.fromarray(np.full((16, 32, 3), 128, np.uint8)).save(tmp_path / "sky.png")
    (tmp_path / "s.toml").write_text('''
[render]
supersample = 2
tone_mapping = "aces"
srgb = true
[environment]
file = "sky.png"
intensity = 2.0
[ambient_occlusion]
radius = 0.3
[shadows]
size = 256
pcf = 2
[[lights]]
type = "directional"
direction = [0, -1, 0]
shadows = true
[[objects]]
primitive = "sphere"
material = { model = "gltf_pbr", diffuse = [0.9, 0.6, 0.3], metallic = 1.0, roughness = 0.4 }
[[objects]]
primitive = "cube"
material = { ior = 1.5, reflection = 0.2 }
''')
    s = softgl.load(tmp_path / "s.toml")
    assert s.render_settings["supersample"] == 2 and s.tone_mapping == "aces" and s.srgb
    assert s.environment is not None and s.ambient_occlusion.radius == 0.3 and s.shadow_settings.pcf == 2
    assert s.lights[0].shadows and s.instances()[0][0].mesh.material.model == "gltf_pbr"
    assert softgl.render(s, 32, 24).mask.any()
