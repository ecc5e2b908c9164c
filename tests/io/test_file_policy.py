"""The file policy (softgl.io.files): hostile references, devices, huge counts and images,
bad strides, deep nesting. Each is a one-line error (or a warning and a fallback for a
texture or material library) and nothing outside the model's folder is opened, as an
audit hook on ``open`` sees it."""
import json
import os
import struct
import subprocess
import sys
import zlib

import numpy as np
import pytest

import softgl
from softgl.io import LoadError, LoadWarning
from softgl.io.files import FileRefused, check_image_size, read_regular_file, resolve_reference

from .writers import png_bytes

OPENED = []
_RECORDING = [False]


def _audit(event, args):
    if _RECORDING[0] and event == "open" and isinstance(args[0], (str, bytes, os.PathLike)):
        OPENED.append(os.fsdecode(args[0]))


sys.addaudithook(_audit)      # an audit hook stays for the process: installed once, gated by a flag


@pytest.fixture
def tree(tmp_path):
    """``model/`` (where the files under test go) beside ``secret/`` (which must never be opened)."""
    model, secret = tmp_path / "model", tmp_path / "secret"
    model.mkdir()
    secret.mkdir()
    (secret / "x.png").write_bytes(png_bytes(np.full((2, 2, 3), 255, np.uint8)))
    (secret / "s.mtl").write_text("newmtl m\nKd 1 0 0\n")
    (secret / "buf.bin").write_bytes(_triangle_bytes())
    (secret / "tri.obj").write_text(TRI_OBJ)
    (model / "ok.png").write_bytes(png_bytes(np.zeros((2, 2, 3), np.uint8)))
    return model, secret


def load_outside_nothing(path, secret, **kwargs):
    """softgl.load(path) with every ``open`` recorded; nothing under ``secret``, /dev or /etc opened."""
    OPENED.clear()
    _RECORDING[0] = True
    try:
        return softgl.load(path, **kwargs)
    finally:
        _RECORDING[0] = False
        bad = [p for p in OPENED if os.path.realpath(p).startswith((os.path.realpath(secret), "/dev/", "/etc/"))]
        assert not bad, f"opened outside the model's folder: {bad}"


def one_line_error(path, secret, **kwargs):
    with pytest.raises(LoadError) as e:
        load_outside_nothing(path, secret, **kwargs)
    text = str(e.value)
    assert "\n" not in text and str(path) in text
    return text


TRI_OBJ = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nf 1/1 2/2 3/3\n"


def _triangle_bytes():
    return np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], "<f4").tobytes()


def gltf(path, buffer_uri="buf.bin", image_uri=None, **edits):
    """A one-triangle glTF at ``path`` whose buffer is ``buffer_uri``; ``edits`` replace
    top-level collections or, as ``"accessors.0.count"``, single fields."""
    doc = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
           "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
           "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}],
           "bufferViews": [{"buffer": 0, "byteLength": 36}],
           "buffers": [{"uri": buffer_uri, "byteLength": 36}]}
    if image_uri is not None:
        doc["meshes"][0]["primitives"][0]["material"] = 0
        doc["materials"] = [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]
        doc["textures"] = [{"source": 0}]
        doc["images"] = [{"uri": image_uri}]
    for key, value in edits.items():
        keys = key.split(".")
        target = doc
        for k in keys[:-1]:
            target = target[int(k)] if isinstance(target, list) else target[k]
        last = int(keys[-1]) if isinstance(target, list) else keys[-1]
        if value is DELETE:
            del target[last]
        else:
            target[last] = value
    path.write_text(json.dumps(doc))
    if buffer_uri == "buf.bin":
        (path.parent / "buf.bin").write_bytes(_triangle_bytes())
    return path


DELETE = object()


def png_header(width, height):
    """A PNG with a real IHDR claiming ``width`` x ``height`` and one tiny IDAT: its size is
    read from the header, its pixels would take gigabytes."""
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(b"\0" * 64)) + chunk(b"IEND", b""))


# ---- the policy's functions ---------------------------------------------------------------

def test_resolve_reference_keeps_references_inside_the_folder(tree):
    model, secret = tree
    assert resolve_reference(str(model), "ok.png") == str(model / "ok.png")
    for ref in ["../secret/x.png", "..\\secret\\x.png", str(secret / "x.png"), "/etc/passwd", "a/../../secret/x.png"]:
        with pytest.raises(FileRefused, match="outside the model's folder"):
            resolve_reference(str(model), ref)
    for ref in ["%2e%2e/secret/x.png", "%2E%2E%2Fsecret%2Fx.png", "file:///etc/passwd"]:
        with pytest.raises(FileRefused):
            resolve_reference(str(model), ref, uri=True)
    assert resolve_reference(str(model), "../secret/x.png", [str(secret)]) == str(secret / "x.png")


def test_a_symbolic_link_out_of_the_folder_is_refused(tree):
    model, secret = tree
    (model / "link.png").symlink_to(secret / "x.png")
    with pytest.raises(FileRefused):
        resolve_reference(str(model), "link.png")


def test_devices_are_refused_before_they_are_opened():
    OPENED.clear()
    _RECORDING[0] = True
    try:
        with pytest.raises(FileRefused, match="not a regular file"):
            read_regular_file("/dev/zero")
    finally:
        _RECORDING[0] = False
    assert "/dev/zero" not in OPENED


def test_image_size_is_checked_from_the_header(tmp_path):
    (tmp_path / "big.png").write_bytes(png_header(9000, 9000))
    (tmp_path / "bomb.png").write_bytes(png_header(30000, 30000))       # > Pillow's 179 Mpx bomb limit
    for name in ("big.png", "bomb.png"):
        with pytest.raises(FileRefused) as e:
            check_image_size(str(tmp_path / name))
        assert "\n" not in str(e.value)


# ---- OBJ and MTL --------------------------------------------------------------------------

@pytest.mark.parametrize("ref", ["../secret/x.png", "..\\secret\\x.png", "ABS"])
def test_obj_texture_outside_the_folder_is_a_warning_and_not_read(tree, ref):
    model, secret = tree
    ref = str(secret / "x.png") if ref == "ABS" else ref
    (model / "m.mtl").write_text(f"newmtl m\nKd 0.2 0.4 0.6\nmap_Kd {ref}\n")
    (model / "t.obj").write_text("mtllib m.mtl\nusemtl m\n" + TRI_OBJ)
    with pytest.warns(LoadWarning, match="outside the model's folder"):
        scene = load_outside_nothing(model / "t.obj", secret)
    mesh = next(n.mesh for n, _ in scene.root.walk() if n.mesh is not None)
    assert mesh.material.diffuse_texture is None and tuple(mesh.material.diffuse[:3]) == (0.2, 0.4, 0.6)


@pytest.mark.parametrize("ref", ["/etc/passwd", "../secret/s.mtl"])
def test_mtllib_outside_the_folder_is_not_read_nor_echoed(tree, ref):
    model, secret = tree
    (model / "t.obj").write_text(f"mtllib {ref}\n" + TRI_OBJ)
    with pytest.warns(LoadWarning) as record:
        load_outside_nothing(model / "t.obj", secret)
    text = " ".join(str(w.message) for w in record)
    assert "outside the model's folder" in text and "root:" not in text


def test_allow_lets_a_model_reach_another_folder(tree):
    model, secret = tree
    (model / "t.obj").write_text("mtllib ../secret/s.mtl\nusemtl m\n" + TRI_OBJ)
    scene = softgl.load(model / "t.obj", allow=[secret])
    mesh = next(n.mesh for n, _ in scene.root.walk() if n.mesh is not None)
    assert tuple(mesh.material.diffuse[:3]) == (1.0, 0.0, 0.0)


@pytest.mark.parametrize("body, problem", [
    ("v 0 0 nan\n", "NaN or infinite"),
    ("v 0 0 0 inf 0 0\n", "NaN or infinite"),
])
def test_obj_nan_values_are_one_line_errors(tree, body, problem):
    model, secret = tree
    (model / "n.obj").write_text(body)
    assert problem in one_line_error(model / "n.obj", secret)


def test_mtl_nan_colour_is_a_one_line_error(tree):
    model, secret = tree
    (model / "m.mtl").write_text("newmtl m\nKd nan 0 0\n")
    (model / "t.obj").write_text("mtllib m.mtl\n" + TRI_OBJ)
    with pytest.raises(LoadError, match=r"m\.mtl:2: 'Kd' has a NaN"):
        load_outside_nothing(model / "t.obj", secret)


def test_an_obj_that_is_a_fifo_is_refused(tree):
    model, secret = tree
    os.mkfifo(model / "f.obj")
    assert "not a regular file" in one_line_error(model / "f.obj", secret)


# ---- glTF ---------------------------------------------------------------------------------

@pytest.mark.parametrize("uri", ["../secret/buf.bin", "%2e%2e/secret/buf.bin", "ABS", "/dev/zero",
                                 "file:///dev/zero"])
def test_gltf_buffer_outside_the_folder_is_an_error(tree, uri):
    model, secret = tree
    uri = str(secret / "buf.bin") if uri == "ABS" else uri
    text = one_line_error(gltf(model / "t.gltf", uri), secret)
    assert "buffers[0]" in text


def test_gltf_device_buffer_is_refused_even_when_allowed(tree):
    model, secret = tree
    text = one_line_error(gltf(model / "t.gltf", "/dev/zero"), secret, allow=["/dev"])
    assert "not a regular file" in text


@pytest.mark.parametrize("uri", ["../secret/x.png", "%2e%2e/secret/x.png", "ABS"])
def test_gltf_image_outside_the_folder_is_a_warning(tree, uri):
    model, secret = tree
    uri = str(secret / "x.png") if uri == "ABS" else uri
    with pytest.warns(LoadWarning, match="outside the model's folder"):
        load_outside_nothing(gltf(model / "t.gltf", image_uri=uri), secret)


@pytest.mark.parametrize("w, h", [(9000, 9000), (30000, 30000)])
def test_huge_textures_are_refused_before_decoding(tree, w, h):
    model, secret = tree
    (model / "big.png").write_bytes(png_header(w, h))
    with pytest.warns(LoadWarning, match=f"{w}x{h}|decompression bomb"):
        load_outside_nothing(gltf(model / "t.gltf", image_uri="big.png"), secret)


@pytest.mark.parametrize("edit, problem", [
    ({"accessors.0.count": 10 ** 12}, "needs"),
    ({"accessors.0.count": None}, "count must be an integer"),
    ({"accessors.0.count": -1}, "count must be >= 1"),
    ({"accessors.0.count": 0}, "count must be >= 1"),
    ({"accessors.0.componentType": 9999}, "unknown componentType"),
    ({"accessors.0.byteOffset": -4}, "byteOffset must be >= 0"),
    ({"accessors.0.byteOffset": 2}, "not a multiple of the component size"),
    ({"bufferViews.0.byteStride": -4096}, "byteStride must be in [4, 252]"),
    ({"bufferViews.0.byteStride": 256}, "byteStride must be in [4, 252]"),
    ({"bufferViews.0.byteStride": 6}, "multiple of 4"),
    ({"bufferViews.0.byteStride": 8}, "smaller than an element"),
    ({"bufferViews.0.byteOffset": -4}, "byteOffset must be >= 0"),
    ({"bufferViews.0.byteLength": DELETE}, "byteLength must be an integer"),
    ({"buffers.0.byteLength": DELETE}, "byteLength must be an integer"),
    ({"buffers.0.byteLength": 10 ** 9}, "holds 36 bytes but byteLength says"),
    ({"meshes.0.primitives.0.attributes": {}}, "no POSITION"),
    ({"nodes.0.matrix": [float("nan")] * 16}, "matrix must be 16 finite numbers"),
    ({"nodes.0.rotation": [0, 0, 0, 0]}, "zero quaternion"),
    ({"nodes.0.translation": [1, 2]}, "translation must be 3 finite numbers"),
])
def test_gltf_counts_strides_and_offsets_are_checked(tree, edit, problem):
    model, secret = tree
    assert problem in one_line_error(gltf(model / "t.gltf", **edit), secret)


def test_gltf_negative_stride_does_not_echo_memory(tree):
    model, secret = tree
    text = one_line_error(gltf(model / "t.gltf", **{"bufferViews.0.byteStride": -4096}), secret)
    assert "bufferViews[0]" in text and len(text) < 300


def test_gltf_sparse_component_type_and_materials_and_lights(tree):
    model, secret = tree
    sparse = {"count": 1, "indices": {"bufferView": 0, "componentType": 9999}, "values": {"bufferView": 0}}
    assert "sparse indices componentType" in one_line_error(
        gltf(model / "t.gltf", **{"accessors.0.sparse": sparse}), secret)
    mats = [{"pbrMetallicRoughness": {"baseColorFactor": [1, 0]}}]
    assert "baseColorFactor must be 4" in one_line_error(
        gltf(model / "t.gltf", materials=mats, **{"meshes.0.primitives.0.material": 0}), secret)
    for lights, problem in [(["sun"], "a light must be an object"),
                            ([{"type": "spot", "spot": {"outerConeAngle": "wide"}}], "ConeAngle")]:
        path = gltf(model / "t.gltf", extensions={"KHR_lights_punctual": {"lights": lights}},
                    **{"nodes.0.extensions": {"KHR_lights_punctual": {"light": 0}}})
        assert problem in one_line_error(path, secret)


def test_gltf_deep_node_chain_is_an_error_not_a_recursion_error(tree):
    model, secret = tree
    nodes = [{"children": [i + 1]} for i in range(4999)] + [{"mesh": 0}]
    assert "deeper than" in one_line_error(gltf(model / "t.gltf", nodes=nodes), secret)


def test_gltf_deeply_nested_json_is_an_error(tree):
    model, secret = tree
    (model / "d.gltf").write_text("[" * 100_000 + "]" * 100_000)
    one_line_error(model / "d.gltf", secret)


# ---- scene files --------------------------------------------------------------------------

def test_scene_file_object_outside_its_folder_is_an_error(tree):
    model, secret = tree
    (model / "s.toml").write_text(f'[[objects]]\nfile = "{secret / "tri.obj"}"\n')
    assert "objects[0].file" in one_line_error(model / "s.toml", secret)
    (model / "s.toml").write_text('[[objects]]\nfile = "../secret/tri.obj"\n')
    assert "outside the model's folder" in one_line_error(model / "s.toml", secret)


def test_scene_file_texture_outside_its_folder_is_a_warning(tree):
    model, secret = tree
    (model / "tri.obj").write_text(TRI_OBJ)
    (model / "s.toml").write_text('[[objects]]\nfile = "tri.obj"\n'
                                  '[objects.material]\ndiffuse_texture = "../secret/x.png"\n')
    with pytest.warns(LoadWarning, match="outside the model's folder"):
        load_outside_nothing(model / "s.toml", secret)


def test_scene_file_environment_outside_its_folder_is_an_error(tree):
    model, secret = tree
    (model / "s.toml").write_text('[environment]\nfile = "../secret/x.png"\n')
    assert "environment.file" in one_line_error(model / "s.toml", secret)


@pytest.mark.parametrize("files", [{"s.toml": 's.toml'}, {"a.toml": "b.toml", "b.toml": "a.toml"}])
def test_scene_files_that_include_themselves_are_an_error(tree, files):
    model, secret = tree
    for name, target in files.items():
        (model / name).write_text(f'[[objects]]\nfile = "{target}"\n')
    assert "includes itself" in one_line_error(model / next(iter(files)), secret)


@pytest.mark.parametrize("name, text", [("d.json", "[" * 100_000 + "]" * 100_000),
                                        ("d.toml", "x = " + "[" * 2000 + "]" * 2000 + "\n")])
def test_deeply_nested_scene_files_are_an_error(tree, name, text):
    model, secret = tree
    (model / name).write_text(text)
    one_line_error(model / name, secret)


# ---- the CLI on a malformed corpus, in a subprocess under a memory limit -------------------

def _limited():
    import resource
    resource.setrlimit(resource.RLIMIT_AS, (2 << 30, 2 << 30))


def corpus(folder):
    """Hostile files for the CLI: a device buffer, a huge count, a negative stride, a
    self-including scene file, deep JSON."""
    folder.mkdir()
    yield gltf(folder / "zero.gltf", "/dev/zero")
    yield gltf(folder / "count.gltf", **{"accessors.0.count": 10 ** 12})
    yield gltf(folder / "stride.gltf", **{"bufferViews.0.byteStride": -4096})
    (folder / "self.toml").write_text('[[objects]]\nfile = "self.toml"\n')
    yield folder / "self.toml"
    (folder / "deep.json").write_text("[" * 100_000 + "]" * 100_000)
    yield folder / "deep.json"


RUN_EACH = """
import sys
from softgl.cli import main
for f in sys.argv[1:]:
    print(main(["render", f, "-o", f + ".png"]), file=sys.stderr)
"""


def test_cli_on_the_corpus_exits_2_with_one_line(tmp_path):
    files = list(corpus(tmp_path / "bad"))
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(sys.path)}
    first = subprocess.run([sys.executable, "-m", "softgl.cli", "render", str(files[0]), "-o", str(tmp_path / "o.png")],
                           capture_output=True, text=True, timeout=120, preexec_fn=_limited, env=env)
    assert first.returncode == 2 and first.stderr.count("\n") == 1 and "Traceback" not in first.stderr, first.stderr
    # the rest through main() in one limited interpreter (its exit code printed after its one line): the
    # suite stays a few seconds instead of one interpreter start per file
    rest = subprocess.run([sys.executable, "-c", RUN_EACH, *map(str, files[1:])], capture_output=True, text=True,
                          timeout=120, preexec_fn=_limited, env=env)
    lines = rest.stderr.splitlines()
    assert rest.returncode == 0 and "Traceback" not in rest.stderr and len(lines) == 2 * len(files[1:]), rest.stderr
    for f, error, code in zip(files[1:], lines[::2], lines[1::2]):
        assert code == "2" and error.startswith("softgl render: error: ") and f.name in error
    assert not list(tmp_path.glob("**/*.png"))


@pytest.mark.parametrize("fmt, body", [("binary_little_endian", b"\0" * 12), ("ascii", b"0 0 0\n")])
def test_ply_counts_are_checked_against_the_file_before_reading(tree, fmt, body):
    model, secret = tree
    header = (f"ply\nformat {fmt} 1.0\nelement vertex 100000000\nproperty float x\nproperty float y\n"
              f"property float z\nend_header\n").encode()
    (model / "big.ply").write_bytes(header + body)
    assert "more than the file's" in one_line_error(model / "big.ply", secret)


def test_image_load_turns_a_decompression_bomb_into_one_line(tmp_path):
    from softgl.image import load
    (tmp_path / "bomb.png").write_bytes(png_header(30000, 30000))
    with pytest.raises(ValueError, match="decompression bomb") as e:
        load(tmp_path / "bomb.png")
    assert "\n" not in str(e.value)
