"""The viewer's server over real HTTP on 127.0.0.1: frames, orbiting, parameters, the saved
scene file, GLUT programs, and the bad input it must survive."""
import io
import json
import socket
import struct
import threading
import time
import urllib.error
import urllib.request

import numpy as np
import pytest
from PIL import Image

import softgl
from softgl.gallery.models import data_path
from softgl.viewer.server import GlutApp, SceneApp, start
from softgl.viewer.session import Session


TOKENS = {}          # url: the server's token, which the page carries and POSTs must send


def serve(app):
    srv = start(app)
    url = f"http://127.0.0.1:{srv.server_address[1]}"
    TOKENS[url] = srv.token
    return url, srv


@pytest.fixture
def server():
    scene = softgl.load(data_path("brick_cube.obj"))
    session = Session(scene, source=data_path("brick_cube.obj"), width=160, height=120)
    url, srv = serve(SceneApp(session))
    yield url, session
    srv.shutdown()
    srv.server_close()


def get(url):
    with urllib.request.urlopen(url, timeout=60) as r:
        return r.status, r.headers, r.read()


def post(url, body, raw=False):
    data = body if raw else json.dumps(body).encode()
    req = urllib.request.Request(url + "/input", data=data, headers={"Content-Type": "application/json",
                                                                     "X-Softgl-Token": TOKENS[url]})
    try:
        with urllib.request.urlopen(req, timeout=60) as r:
            return r.status, json.loads(r.read())
    except urllib.error.HTTPError as e:
        return e.code, json.loads(e.read())


def frame(url):
    status, headers, body = get(url + "/frame.png")
    assert status == 200 and headers["Content-Type"] == "image/png" and float(headers["X-Frame-Ms"]) >= 0
    return np.asarray(Image.open(io.BytesIO(body))).astype(int)


def test_page_and_frame(server):
    url, _ = server
    status, _, page = get(url + "/")
    assert status == 200 and b"<img id=\"frame\"" in page and b"/params.json" in page
    img = frame(url)
    assert img.shape == (120, 160, 4) and len(np.unique(img.reshape(-1, 4), axis=0)) > 20


def test_orbit_pan_zoom_change_the_frame(server):
    url, session = server
    before = frame(url)
    for message in ({"orbit": [40, 10]}, {"pan": [0.1, 0.0]}, {"zoom": 1.5}):
        assert post(url, message) == (200, {"ok": True})
        after = frame(url)
        assert np.abs(after - before).max() > 50, message
        before = after


def test_parameters_change_the_scene(server):
    url, session = server
    params = json.loads(get(url + "/params.json")[2])["parameters"]
    assert {"light.diffuse", "material.shininess", "shading", "fog.mode", "texture.wrap"} <= set(params)
    before = frame(url)
    assert post(url, {"set": {"light.diffuse": [1.0, 0.2, 0.2]}})[0] == 200
    red = frame(url)
    assert (red[..., 0] - red[..., 1]).mean() > (before[..., 0] - before[..., 1]).mean() + 10
    for change in ({"shading": "phong"}, {"light.type": "spot"}, {"fog.mode": "linear"},
                   {"texture.min_filter": "nearest"}, {"material.model": "toon"}):
        assert post(url, {"set": change})[0] == 200, change
    assert json.loads(get(url + "/params.json")[2])["parameters"]["light.type"]["value"] == "spot"
    frame(url)


@pytest.mark.parametrize("body, code, message", [
    (b"{not json", 400, "not JSON"),
    (b"[1, 2]", 400, "JSON object"),
    (json.dumps({"teleport": 1}).encode(), 400, "unknown input"),
    (json.dumps({"set": {"light.colour": [1, 1, 1]}}).encode(), 400, "unknown parameter"),
    (json.dumps({"set": {"material.shininess": 500}}).encode(), 400, "material.shininess must be in"),
    (json.dumps({"set": {"shading": "wobbly"}}).encode(), 400, "shading must be one of"),
    (json.dumps({"orbit": ["a", 1]}).encode(), 400, "orbit must be"),
    (json.dumps({"zoom": 1e9}).encode(), 400, "zoom"),
    (b"x" * (70 * 1024), 413, "at most"),
])
def test_bad_messages_are_refused_and_the_server_lives(server, body, code, message):
    url, session = server
    values = session.values()
    status, reply = post(url, body, raw=True)
    assert status == code and message in reply["error"]
    assert session.values() == values                    # nothing changed
    assert frame(url).shape == (120, 160, 4)             # and it still serves


def test_a_bad_set_changes_nothing_even_with_good_parts(server):
    url, session = server
    values = session.values()
    assert post(url, {"set": {"material.shininess": 10, "fog.mode": "purple"}})[0] == 400
    assert session.values() == values


@pytest.mark.parametrize("path", ["/../../etc/passwd", "/%2e%2e/%2e%2e/etc/passwd", "/softgl/data/bricks.png",
                                  "/page.html", "/frame.png/../../x"])
def test_no_path_reaches_the_file_system(server, path):
    url, _ = server
    with pytest.raises(urllib.error.HTTPError) as e:
        get(url + path)
    assert e.value.code == 404


def test_frame_size_is_bounded(server):
    url, _ = server
    with pytest.raises(urllib.error.HTTPError) as e:
        get(url + "/frame.png?w=100000&h=10")
    assert e.value.code == 400


def test_glut_program_in_the_viewer():
    from .glut_program import key_window
    url, srv = serve(GlutApp(key_window()))
    try:
        assert frame(url)[0, 0, 0] == 0
        assert post(url, {"key": "r"})[0] == 200
        assert frame(url)[0, 0, 0] == 255
        assert post(url, {"key": "too long"})[0] == 400
        assert json.loads(get(url + "/params.json")[2])["glut"] is True
    finally:
        srv.shutdown()
        srv.server_close()


class SlowApp:
    """A frame that takes a while to make, so the client can leave before the answer."""
    title = "slow"

    def __init__(self):
        self.asked = threading.Event()

    def frame(self, query):
        self.asked.set()
        time.sleep(0.4)
        return b"\x89PNG" + bytes(1 << 20), 1.0

    def params(self):
        return {"parameters": {}, "glut": False}


def reset_and_close(sock):
    """Close with a TCP reset (linger 0), as a browser tab killed mid-download does."""
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_LINGER, struct.pack("ii", 1, 0))
    sock.close()


def stderr_until(capsys, text, timeout=10):
    err = ""
    deadline = time.time() + timeout
    while text not in err and time.time() < deadline:
        time.sleep(0.05)
        err += capsys.readouterr().err
    time.sleep(0.3)                                     # anything the server thread writes after it
    return err + capsys.readouterr().err


@pytest.mark.parametrize("close", ["reset", "close"])
def test_a_client_closing_mid_response_is_one_log_line(capsys, close):
    app = SlowApp()
    srv = start(app)
    port = srv.server_address[1]
    try:
        sock = socket.create_connection(("127.0.0.1", port), timeout=10)
        sock.sendall(f"GET /frame.png HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\n\r\n".encode())
        assert app.asked.wait(10)
        reset_and_close(sock) if close == "reset" else sock.close()
        err = stderr_until(capsys, "closed the connection")
        assert "Traceback" not in err and len(err.strip().splitlines()) == 1, err
        assert "softgl view: 127.0.0.1:" in err and "closed the connection during GET /frame.png" in err
        assert json.loads(get(f"http://127.0.0.1:{port}/params.json")[2])["glut"] is False   # still serving
    finally:
        srv.shutdown()
        srv.server_close()


def test_a_client_closing_mid_request_is_at_most_one_log_line(capsys):
    srv = start(SlowApp())
    try:
        sock = socket.create_connection(("127.0.0.1", srv.server_address[1]), timeout=10)
        sock.sendall(b"GET /frame.png HTTP/1.1\r\nHost: 12")
        time.sleep(0.2)
        reset_and_close(sock)
        time.sleep(0.5)
        err = capsys.readouterr().err
        assert "Traceback" not in err and len(err.strip().splitlines()) <= 1, err
    finally:
        srv.shutdown()
        srv.server_close()
