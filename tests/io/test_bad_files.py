"""Malformed, truncated and incomplete files: one-line errors naming the file and place,
warnings with a fallback for missing textures."""
import json

import numpy as np
import pytest

import softgl
from softgl.io import LoadError, LoadWarning
from softgl.scene import Mesh

from .test_loaders import gltf_scene_doc
from .writers import write_obj, write_ply_ascii, write_stl_binary


def error_of(path, named=None):
    """The one-line error loading ``path`` gives; it names ``named`` (default: ``path``)."""
    with pytest.raises(LoadError) as e:
        softgl.load(path)
    text = str(e.value)
    assert "\n" not in text and str(named or path) in text
    return text


@pytest.mark.parametrize("body, place, problem", [
    ("v 0 0 0\nv 1 0 0\nv 0 1\n", ":3:", "'v' needs 3 to 7 numbers, got 2"),
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", ":4:", "vertex index 9 is out of range"),
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n", ":4:", "at least 3 corners"),
    ("v 0 0 x\n", ":1:", "not a number"),
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1 2/1 3/1\n", ":4:", "texture coordinate index 1 is out of range"),
    ("vertex 0 0 0\n", ":1:", "unknown statement 'vertex'"),
])
def test_malformed_obj(tmp_path, body, place, problem):
    (tmp_path / "bad.obj").write_text(body)
    text = error_of(tmp_path / "bad.obj")
    assert place in text and problem in text


def test_truncated_obj_ends_in_an_error_at_its_last_line(tmp_path):
    cube = Mesh.cube()
    write_obj(tmp_path / "full.obj", cube.positions, cube.indices)
    data = (tmp_path / "full.obj").read_text()
    (tmp_path / "cut.obj").write_text(data[:data.rindex("f ") + 5])       # "f 21 2" cut mid-face
    text = error_of(tmp_path / "cut.obj")
    assert f":{data[:data.rindex('f ')].count(chr(10)) + 1}:" in text


def test_unknown_mtl_key_names_the_mtl_file_and_line(tmp_path):
    cube = Mesh.cube()
    write_obj(tmp_path / "c.obj", cube.positions, cube.indices, mtl={"Kd": "1 0 0", "Shininess": "3"})
    text = error_of(tmp_path / "c.obj", named=tmp_path / "c.mtl")
    assert "c.mtl:4:" in text and "unknown material key 'Shininess'" in text


def test_missing_texture_warns_and_draws_the_material_colour(tmp_path):
    cube = Mesh.cube()
    write_obj(tmp_path / "c.obj", cube.positions, cube.indices, cube.texcoords, cube.normals,
              mtl={"Kd": "0.2 0.6 0.9", "map_Kd": "nowhere.png"})
    with pytest.warns(LoadWarning, match=r"c\.mtl:4: texture 'nowhere.png' not loaded \(no such file\)"):
        scene = softgl.load(tmp_path / "c.obj")
    (node, _, _), = scene.instances()
    assert node.mesh.material.diffuse_texture is None and np.allclose(node.mesh.material.diffuse[:3], [0.2, 0.6, 0.9])
    assert softgl.render(scene, 32, 24).mask.any()


def test_missing_mtl_file_warns(tmp_path):
    (tmp_path / "m.obj").write_text("mtllib gone.mtl\nusemtl x\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    with pytest.warns(LoadWarning, match="gone.mtl"):
        softgl.load(tmp_path / "m.obj")


def write_doc(tmp_path, doc, name="bad.gltf"):
    (tmp_path / name).write_text(json.dumps(doc))
    return tmp_path / name


def test_gltf_errors_name_the_json_place(tmp_path):
    g, _ = gltf_scene_doc()
    g.write_gltf(tmp_path / "ok.gltf", bin_name="ok.bin")
    doc = json.loads((tmp_path / "ok.gltf").read_text())
    bad = json.loads(json.dumps(doc))
    bad["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = 99
    text = error_of(write_doc(tmp_path, bad))
    assert "meshes[0].primitives[0].attributes.NORMAL" in text and "accessors[99]" in text
    bad = json.loads(json.dumps(doc))
    bad["accessors"][0]["count"] *= 10
    assert "accessors[0]" in error_of(write_doc(tmp_path, bad)) and "truncated" in error_of(write_doc(tmp_path, bad))
    bad = json.loads(json.dumps(doc))
    bad["asset"]["version"] = "1.0"
    assert "asset.version" in error_of(write_doc(tmp_path, bad))
    bad = json.loads(json.dumps(doc))
    bad["buffers"][0]["uri"] = "missing.bin"
    assert "buffers[0]" in error_of(write_doc(tmp_path, bad)) and "not found" in error_of(write_doc(tmp_path, bad))


def test_gltf_not_json_and_truncated_glb(tmp_path):
    (tmp_path / "x.gltf").write_text('{"asset": {"version": "2.0"}, "nodes": [')
    assert "not valid glTF JSON" in error_of(tmp_path / "x.gltf")
    g, _ = gltf_scene_doc()
    g.write_glb(tmp_path / "ok.glb")
    data = (tmp_path / "ok.glb").read_bytes()
    for cut in (10, 40, len(data) // 2, len(data) - 100):
        (tmp_path / "cut.glb").write_bytes(data[:cut])
        error_of(tmp_path / "cut.glb")


def test_gltf_missing_image_warns_and_falls_back(tmp_path):
    g, _ = gltf_scene_doc(embed_image=False)       # refers to check.png, which is not written
    g.write_gltf(tmp_path / "s.gltf", bin_name="s.bin")
    with pytest.warns(LoadWarning, match=r"images\[0\]: texture 'check.png' not loaded"):
        scene = softgl.load(tmp_path / "s.gltf")
    assert scene.instances()[0][0].mesh.material.diffuse_texture is None


def test_truncated_ply_and_stl(tmp_path):
    cube = Mesh.cube()
    write_ply_ascii(tmp_path / "c.ply", cube.positions, cube.indices)
    text = (tmp_path / "c.ply").read_text()
    (tmp_path / "cut.ply").write_text(text[:int(len(text) * 0.8)])
    assert "element 'face' row" in error_of(tmp_path / "cut.ply")
    (tmp_path / "idx.ply").write_text(text.replace("3 0 1 2", "3 0 1 200"))
    assert "outside 0..23" in error_of(tmp_path / "idx.ply")
    write_stl_binary(tmp_path / "c.stl", cube.positions[cube.indices])
    data = (tmp_path / "c.stl").read_bytes()
    (tmp_path / "cut.stl").write_bytes(data[:300])
    assert "header says 12 triangles" in error_of(tmp_path / "cut.stl")
    (tmp_path / "tiny.stl").write_bytes(b"abc")
    assert "too short" in error_of(tmp_path / "tiny.stl")


def test_unknown_and_missing_files(tmp_path):
    (tmp_path / "m.fbx").write_text("x")
    assert "unknown file type '.fbx'" in error_of(tmp_path / "m.fbx")
    assert "no such file" in error_of(tmp_path / "none.obj")
    (tmp_path / "bin.obj").write_bytes(b"\0\1\2\3" * 10)
    assert "binary file" in error_of(tmp_path / "bin.obj")


@pytest.mark.parametrize("text, place, problem", [
    ('[camera]\nfov = "wide"\n', "camera.fov", "is not of type 'number'"),
    ('[[objects]]\nprimitive = "sphere"\nmaterial = { shinines = 3 }\n', "objects[0].material.shinines",
     "unknown key 'shinines'"),
    ('[[objects]]\nprimitive = "blob"\n', "objects[0]", ""),
    ('[[objects]]\nprimitive = "sphere"\nfile = "a.obj"\n', "objects[0]", "exactly one of 'file' or 'primitive'"),
    ('[render]\nwidth = 0\n', "render.width", "less than the minimum"),
    ('[[lights]]\ntype = "spot"\nspot_cutoff = 100\n', "lights[0]", "spot_cutoff must be in [0, 90]"),
    ('[[objects]]\nprimitive = "sphere"\nparams = { radiuss = 2 }\n', "objects[0].params", "radiuss"),
    ('[[objects]]\nprimitive = "sphere"\nmaterial = { shininess = 300 }\n', "objects[0].material", "shininess"),
    ('[camera\n', "", "not valid TOML"),
    ('colour = 1\n', "colour", "unknown key 'colour'"),
])
def test_scene_file_schema_errors(tmp_path, text, place, problem):
    (tmp_path / "s.toml").write_text(text)
    msg = error_of(tmp_path / "s.toml")
    assert f"s.toml:{place}" in msg if place else "s.toml" in msg
    assert problem in msg


def test_json_scene_file_syntax_error_has_line_and_column(tmp_path):
    (tmp_path / "s.json").write_text('{\n  "camera": {"fov": 40,}\n}\n')
    assert "s.json:2:" in error_of(tmp_path / "s.json")


def test_scene_file_with_a_missing_object_file(tmp_path):
    (tmp_path / "s.toml").write_text('[[objects]]\nfile = "gone.obj"\n')
    assert "s.toml:objects[0]:" in error_of(tmp_path / "s.toml") and "gone.obj: no such file" in error_of(tmp_path / "s.toml")


def test_an_image_that_is_not_one_is_named_without_pillows_stream_repr():
    from softgl.io.files import read_image
    with pytest.raises(ValueError) as e:
        read_image(b"not an image at all")
    assert str(e.value) == "is not a readable image (cannot identify image file)"
