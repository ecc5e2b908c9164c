"""The viewer's /scene.json names the model relative to the folder the viewer was started in,
never by absolute path, and a file saved there loads again (``softgl.load``, ``softgl view``)
under the file policy without --allow."""
import io
import json
import shutil
import socket

import numpy as np
import pytest
from PIL import Image

import softgl
import softgl.viewer.server as server_module
from softgl.cli import main
from softgl.gallery.models import data_path
from softgl.viewer.server import SceneApp, start
from softgl.viewer.session import Session

MODEL_FILES = ("brick_cube.obj", "brick_cube.mtl", "bricks.png")


@pytest.fixture
def start_folder(tmp_path):
    """``tmp_path`` as the folder the viewer starts in, the model in its ``models/``."""
    (tmp_path / "models").mkdir()
    for name in MODEL_FILES:
        shutil.copy(data_path(name), tmp_path / "models" / name)
    return tmp_path


def http(srv, method, path, body=b""):
    """(status, body) of one request on 127.0.0.1."""
    port = srv.server_address[1]
    head = f"{method} {path} HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nConnection: close\r\n"
    if method == "POST":
        head += (f"Content-Type: application/json\r\nX-Softgl-Token: {srv.token}\r\n"
                 f"Content-Length: {len(body)}\r\n")
    with socket.create_connection(("127.0.0.1", port), timeout=60) as sock:
        sock.sendall(head.encode() + b"\r\n" + body)
        reply = b""
        while chunk := sock.recv(65536):
            reply += chunk
    return int(reply.split(b" ", 2)[1]), reply.partition(b"\r\n\r\n")[2]


@pytest.fixture
def served(start_folder):
    model = start_folder / "models" / "brick_cube.obj"
    session = Session(softgl.load(model), source=model, width=96, height=72, folder=start_folder)
    srv = start(SceneApp(session))
    yield srv, session
    srv.shutdown()
    srv.server_close()


def test_scene_json_names_the_model_relative_to_the_start_folder(served, start_folder):
    srv, _ = served
    status, body = http(srv, "GET", "/scene.json")
    assert status == 200
    assert json.loads(body)["objects"][0]["file"] == "models/brick_cube.obj"
    assert str(start_folder).encode() not in body and b"/tmp" not in body


def test_a_saved_scene_file_loads_without_allow_and_reproduces_the_frame(served, start_folder):
    srv, _ = served
    assert http(srv, "POST", "/input", json.dumps({"orbit": [30, -10]}).encode())[0] == 200
    assert http(srv, "POST", "/input", json.dumps(
        {"set": {"material.diffuse": [0.9, 0.5, 0.2], "light.specular": [0.5, 0.5, 1.0]}}).encode())[0] == 200
    status, png = http(srv, "GET", "/frame.png?w=96&h=72")
    shown = np.asarray(Image.open(io.BytesIO(png))).astype(int)
    (start_folder / "saved.json").write_bytes(http(srv, "GET", "/scene.json")[1])
    again = softgl.render(softgl.load(start_folder / "saved.json"), 96, 72).color.astype(int)
    assert status == 200 and np.abs(again - shown).max() <= 1


def test_softgl_view_opens_a_saved_scene_file_without_allow(served, start_folder, monkeypatch):
    srv, _ = served
    (start_folder / "saved.json").write_bytes(http(srv, "GET", "/scene.json")[1])
    opened = []
    monkeypatch.setattr(server_module, "serve", lambda app, **kwargs: opened.append(app))
    monkeypatch.chdir(start_folder)
    assert main(["view", "saved.json", "--no-browser", "--port", "0"]) == 0
    (app,) = opened
    assert len(app.session.scene.instances()) == 1
    assert app.session.scene_file()["objects"][0]["file"] == "saved.json"     # relative again


def test_a_model_outside_the_start_folder_is_named_by_its_bare_name(start_folder, tmp_path_factory):
    elsewhere = tmp_path_factory.mktemp("elsewhere")
    session = Session(softgl.load(start_folder / "models" / "brick_cube.obj"),
                      source=start_folder / "models" / "brick_cube.obj", folder=elsewhere)
    data = json.dumps(session.scene_file())
    assert session.scene_file()["objects"][0]["file"] == "brick_cube.obj"
    assert str(start_folder) not in data and ".." not in data
    # saved beside the model, it loads under the file policy
    (start_folder / "models" / "saved.json").write_text(data)
    assert len(softgl.load(start_folder / "models" / "saved.json").instances()) == 1


def test_the_cli_names_the_source_as_given_relative_to_its_cwd(start_folder, monkeypatch):
    opened = []
    monkeypatch.setattr(server_module, "serve", lambda app, **kwargs: opened.append(app))
    monkeypatch.chdir(start_folder)
    assert main(["view", str(start_folder / "models" / "brick_cube.obj"), "--no-browser", "--port", "0"]) == 0
    assert opened[0].session.scene_file()["objects"][0]["file"] == "models/brick_cube.obj"


def test_every_choice_the_panel_offers_saves_a_file_that_loads(served, start_folder):
    """Each value of each choice parameter, set in the viewer, writes a scene file the
    scene-file schema accepts (a saved 'phong' shading was once refused on loading)."""
    from softgl.viewer.session import PARAMETERS
    srv, _ = served
    for name, (kind, options) in PARAMETERS.items():
        if kind != "choice":
            continue
        for value in options:
            assert http(srv, "POST", "/input", json.dumps({"set": {name: value}}).encode())[0] == 200, (name, value)
            (start_folder / "saved.json").write_bytes(http(srv, "GET", "/scene.json")[1])
            try:
                softgl.load(start_folder / "saved.json")
            except Exception as e:
                raise AssertionError(f"{name}={value!r} saves a file that does not load: {e}") from None
