"""Time-of-check gaps: the top-level glTF/GLB, PLY and STL files are opened once, by softgl,
through the file policy (the open descriptor checked with fstat), and the parsing library
gets the bytes or the open file, never the path; a glTF data URI's decoded size is bounded
from its length before it is decoded."""
import base64
import os
import sys

import numpy as np
import pytest

import softgl
import softgl.io.files as files
import softgl.io.gltf as gltf_module
from softgl.io import LoadError, LoadWarning

from .writers import Gltf, png_bytes, write_ply_ascii, write_stl_ascii, write_stl_binary

OPENS = []
_RECORDING = [False]


def _audit(event, args):
    if _RECORDING[0] and event == "open" and isinstance(args[0], (str, bytes, os.PathLike)):
        OPENS.append((os.fsdecode(args[0]), args[1]))       # mode None: os.open (the policy); else open()


sys.addaudithook(_audit)      # an audit hook stays for the process: installed once, gated by a flag

TRIANGLE = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], np.float64)


def triangle_gltf(path, kind):
    g = Gltf()
    pos = g.accessor(TRIANGLE, "VEC3")
    idx = g.accessor(np.array([0, 1, 2]), "SCALAR", 5125, indices=True)
    g.add("meshes", {"primitives": [{"attributes": {"POSITION": pos}, "indices": idx}]})
    g.add("nodes", {"mesh": 0})
    g.doc["scenes"], g.doc["scene"] = [{"nodes": [0]}], 0
    if kind == "glb":
        g.write_glb(path)
    elif kind == "gltf-bin":
        g.write_gltf(path, bin_name="t.bin")
    else:
        g.write_gltf(path)
    return path


def model(tmp_path, kind):
    """A one-triangle model of ``kind`` in ``tmp_path``."""
    if kind in ("glb", "gltf", "gltf-bin"):
        return triangle_gltf(tmp_path / ("t.glb" if kind == "glb" else "t.gltf"), kind)
    path = tmp_path / {"ply": "t.ply", "stl": "t.stl", "stl-ascii": "t.stl"}[kind]
    if kind == "ply":
        write_ply_ascii(path, TRIANGLE, [[0, 1, 2]])
    elif kind == "stl":
        write_stl_binary(path, TRIANGLE[None])
    else:
        write_stl_ascii(path, TRIANGLE[None])
    return path


KINDS = ["glb", "gltf", "gltf-bin", "ply", "stl", "stl-ascii"]


@pytest.mark.parametrize("kind", KINDS)
def test_the_model_file_is_opened_once_by_the_policy(tmp_path, kind):
    path = model(tmp_path, kind)
    OPENS.clear()
    _RECORDING[0] = True
    try:
        scene = softgl.load(path)
    finally:
        _RECORDING[0] = False
    mine = [mode for name, mode in OPENS if os.path.realpath(name) == os.path.realpath(path)]
    assert mine == [None], OPENS                        # one os.open (the policy's), no open(path) by a library
    if kind == "gltf-bin":
        bins = [mode for name, mode in OPENS if name.endswith("t.bin")]
        assert bins == [None], OPENS
    (node, _, _), = scene.instances()
    assert np.allclose(np.sort(node.mesh.positions, 0), np.sort(TRIANGLE, 0))


@pytest.fixture
def swap_on_open(monkeypatch):
    """After the policy's check of the path and before its ``os.open``, the path becomes a
    link to ``target`` (what a race with another process could do)."""
    def arm(path, target):
        real_open = os.open

        def racing_open(name, flags, *args, **kwargs):
            if os.path.realpath(name) == os.path.realpath(path) and not os.path.islink(path):
                os.replace(path, str(path) + ".orig")
                os.symlink(target, path)
            return real_open(name, flags, *args, **kwargs)
        monkeypatch.setattr(files.os, "open", racing_open)
    return arm


@pytest.mark.parametrize("kind", ["glb", "gltf", "ply", "stl"])
def test_a_device_swapped_in_after_the_check_is_refused_on_the_descriptor(tmp_path, kind, swap_on_open):
    path = model(tmp_path, kind)
    swap_on_open(path, "/dev/zero")
    with pytest.raises(LoadError) as e:
        softgl.load(path)
    assert "not a regular file" in str(e.value) and len(str(e.value).splitlines()) == 1


@pytest.mark.parametrize("kind", ["glb", "gltf", "ply", "stl"])
def test_a_huge_file_swapped_in_after_the_check_is_refused_on_the_descriptor(tmp_path, kind, swap_on_open):
    path = model(tmp_path, kind)
    huge = tmp_path / "huge.bin"
    with open(huge, "wb") as f:
        f.truncate(files.MAX_FILE_BYTES + 1)             # sparse: no disk is used
    swap_on_open(path, huge)
    with pytest.raises(LoadError) as e:
        softgl.load(path)
    assert f"at most {files.MAX_FILE_BYTES} bytes" in str(e.value)


def test_open_regular_file_checks_the_descriptor_and_its_size(tmp_path):
    p = tmp_path / "a.bin"
    p.write_bytes(b"12345")
    f, size = files.open_regular_file(p)
    with f:
        assert size == 5 and f.read() == b"12345"
    with pytest.raises(files.FileRefused, match="at most 4 bytes"):
        files.open_regular_file(p, max_bytes=4)
    with pytest.raises(files.FileRefused, match="not a regular file"):
        files.open_regular_file("/dev/null")


@pytest.mark.parametrize("n", [0, 1, 2, 3, 4, 5, 400, 401])
def test_decoded_base64_size_bounds_what_b64decode_gives(n):
    data = bytes(range(256)) * 2
    encoded = base64.b64encode(data[:n])
    assert len(base64.b64decode(encoded)) <= files.decoded_base64_size(len(encoded))
    assert files.decoded_base64_size(len(encoded)) - n <= 2


def data_uri_gltf(path, where):
    """A triangle whose buffer (``where="buffer"``) or texture image (``"image"``) is a data URI."""
    g = Gltf()
    pos = g.accessor(TRIANGLE, "VEC3")
    uv = g.accessor(TRIANGLE[:, :2], "VEC2")
    g.add("meshes", {"primitives": [{"attributes": {"POSITION": pos, "TEXCOORD_0": uv}, "material": 0}]})
    g.add("nodes", {"mesh": 0})
    g.doc["scenes"], g.doc["scene"] = [{"nodes": [0]}], 0
    g.add("images", {"uri": "data:image/png;base64,"
                     + base64.b64encode(png_bytes(np.full((4, 4, 3), 200, np.uint8))).decode()})
    g.add("textures", {"source": 0})
    g.add("materials", {"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}})
    g.write_gltf(path)                                  # the buffer is a data URI too
    return path


@pytest.fixture
def decodes(monkeypatch):
    """The lengths base64.b64decode was asked to decode in the glTF reader."""
    seen = []
    real = base64.b64decode

    def recording(s, *args, **kwargs):
        seen.append(len(s))
        return real(s, *args, **kwargs)
    monkeypatch.setattr(gltf_module.base64, "b64decode", recording)
    return seen


def test_a_data_uri_buffer_over_the_limit_is_refused_before_decoding(tmp_path, monkeypatch, decodes):
    path = data_uri_gltf(tmp_path / "t.gltf", "buffer")
    assert softgl.load(path).instances()                # within the limits it loads
    # a byteLength within the limit does not vouch for the URI's length
    path.write_text(path.read_text().replace('"byteLength": 60\n', '"byteLength": 12\n', 1))
    decodes.clear()
    monkeypatch.setattr(gltf_module, "MAX_FILE_BYTES", 16)
    with pytest.raises(LoadError) as e:
        softgl.load(path)
    text = str(e.value)
    assert "buffers[0]" in text and "decodes to more than 16 bytes" in text and len(text.splitlines()) == 1
    assert decodes == []                                # nothing was decoded


def test_a_data_uri_image_over_the_limit_is_a_warning_before_decoding(tmp_path, monkeypatch, decodes):
    path = data_uri_gltf(tmp_path / "t.gltf", "image")
    doc = path.read_text()
    buffer_chars = len(doc.split('"data:application/octet-stream;base64,')[1].split('"')[0])
    limit = files.decoded_base64_size(buffer_chars)     # the buffer fits, the PNG does not
    image_chars = len(doc.split('"data:image/png;base64,')[1].split('"')[0])
    assert files.decoded_base64_size(image_chars) > limit
    monkeypatch.setattr(gltf_module, "MAX_FILE_BYTES", limit)
    decodes.clear()
    with pytest.warns(LoadWarning, match=r"images\[0\].*decodes to more than"):
        scene = softgl.load(path)                       # as an image file too large: drawn without it
    assert image_chars not in decodes and buffer_chars in decodes
    (node, _, _), = scene.instances()
    assert node.mesh.material.diffuse_texture is None


@pytest.mark.parametrize("uri", ["data:application/octet-stream,AAAA", "data:application/octet-stream;base64"])
def test_a_data_uri_that_is_not_base64_is_one_line(tmp_path, uri):
    path = triangle_gltf(tmp_path / "t.gltf", "gltf")
    path.write_text(path.read_text().replace(path.read_text().split('"uri": "')[1].split('"')[0], uri))
    with pytest.raises(LoadError, match=r"buffers\[0\].*data URI is not base64"):
        softgl.load(path)
