"""The viewer against a hostile client on 127.0.0.1: foreign Host and Origin, a missing token,
a cross-site text/plain POST, deep or unsized bodies, idle connections, half-applied
messages, a small frame behind a large one, and --host beyond loopback."""
import json
import socket
import threading
import time

import pytest

import softgl
from softgl.cli import main
from softgl.gallery.models import data_path
from softgl.viewer.server import MAX_DEPTH, SceneApp, json_depth, start
from softgl.viewer.session import Session

ROUTES = [("GET", "/"), ("GET", "/frame.png?w=8&h=8"), ("GET", "/params.json"), ("GET", "/scene.json"),
          ("POST", "/input")]


@pytest.fixture(scope="module")
def app():
    session = Session(softgl.load(data_path("brick_cube.obj")), source=data_path("brick_cube.obj"),
                      width=64, height=48)
    return SceneApp(session)


@pytest.fixture
def srv(app):
    server = start(app)
    yield server
    server.shutdown()
    server.server_close()


def request(srv, method, path, headers=None, body=b"", host=None, raw=None):
    """(status, reply body) of one raw HTTP/1.1 request; None for the status if the server
    closed the connection without an answer."""
    port = srv.server_address[1]
    h = {"Host": host if host is not None else f"127.0.0.1:{port}", "Connection": "close"}
    if method == "POST":
        h.update({"Content-Type": "application/json", "X-Softgl-Token": srv.token, "Content-Length": str(len(body))})
    h.update(headers or {})
    head = f"{method} {path} HTTP/1.1\r\n" + "".join(f"{k}: {v}\r\n" for k, v in h.items() if v is not None)
    address = srv.server_address[0] if srv.server_address[0] not in ("0.0.0.0", "::", "") else "127.0.0.1"
    with socket.create_connection((address, port), timeout=30) as sock:
        sock.sendall(raw if raw is not None else head.encode() + b"\r\n" + body)
        reply = b""
        while chunk := sock.recv(65536):
            reply += chunk
    if not reply:
        return None, b""
    status = int(reply.split(b" ", 2)[1])
    return status, reply.partition(b"\r\n\r\n")[2]


def error(body):
    return json.loads(body)["error"]


@pytest.mark.parametrize("method, path", ROUTES)
@pytest.mark.parametrize("host", ["attacker.example", "attacker.example:{port}", "127.0.0.1:1", "10.0.0.1:{port}"])
def test_a_foreign_host_is_refused_on_every_route(srv, app, method, path, host):
    values = app.session.values()
    status, body = request(srv, method, path, host=host.format(port=srv.server_address[1]),
                           body=b'{"orbit": [30, 0]}')
    assert status == 403 and "does not serve" in error(body)
    assert app.session.values() == values


@pytest.mark.parametrize("name", ["127.0.0.1", "localhost", "[::1]"])
def test_the_served_names_are_accepted(srv, name):
    assert request(srv, "GET", "/params.json", host=f"{name}:{srv.server_address[1]}")[0] == 200


def test_a_request_without_host_is_refused(srv):
    assert request(srv, "GET", "/params.json", headers={"Host": None})[0] == 400


@pytest.mark.parametrize("method, path", ROUTES)
@pytest.mark.parametrize("origin", ["http://attacker.example", "null", "http://localhost:{port}"])
def test_a_foreign_origin_is_refused(srv, method, path, origin):
    # the page at http://127.0.0.1:PORT sends Origin http://127.0.0.1:PORT; any other is foreign
    status, body = request(srv, method, path, headers={"Origin": origin.format(port=srv.server_address[1])},
                           body=b'{"orbit": [30, 0]}')
    assert status == 403 and "not accepted" in error(body)


def test_the_page_carries_the_token_and_its_own_origin_is_accepted(srv):
    port = srv.server_address[1]
    status, page = request(srv, "GET", "/")
    assert status == 200 and f'content="{srv.token}"'.encode() in page and b"X-Softgl-Token" in page
    status, _ = request(srv, "POST", "/input", headers={"Origin": f"http://127.0.0.1:{port}"}, body=b'{"orbit": [1, 0]}')
    assert status == 200


@pytest.mark.parametrize("token", [None, "", "guess", "x" * 32])
def test_input_needs_the_token(srv, app, token):
    values = app.session.values()
    status, body = request(srv, "POST", "/input", headers={"X-Softgl-Token": token}, body=b'{"zoom": 2}')
    assert status == 403 and "X-Softgl-Token" in error(body)
    assert app.session.values() == values


def test_a_cross_site_text_plain_post_is_refused(srv, app):
    # what a form or fetch(..., {mode: "no-cors"}) on another site sends: no preflight, no token
    yaw = app.session.yaw
    status, _ = request(srv, "POST", "/input", body=b'{"orbit": [90, 0]}',
                        headers={"Content-Type": "text/plain", "X-Softgl-Token": None, "Origin": "http://attacker.example"})
    assert status == 403
    status, _ = request(srv, "POST", "/input", body=b'{"orbit": [90, 0]}', headers={"Content-Type": "text/plain"})
    assert status == 415                                   # even with the token, only JSON
    assert app.session.yaw == yaw


@pytest.mark.parametrize("depth", [MAX_DEPTH + 1, 1000, 100_000])
def test_deep_json_is_a_400(srv, depth):
    body = b"[" * depth + b"]" * depth
    if len(body) > 64 * 1024:
        body = b'{"a": ' + b"[" * 30_000 + b"]" * 30_000 + b"}"
    status, reply = request(srv, "POST", "/input", body=body)
    assert status == 400 and "nest" in error(reply)


def test_json_depth_skips_strings():
    assert json_depth(b'{"set": {"a[[[{{": [1, 2, "]]]\\"[["]}}') == 3


@pytest.mark.parametrize("length", ["-1", "abc", "1e3", " ", None, "99999999999"])
def test_a_bad_or_missing_content_length_is_a_400(srv, app, length):
    values = app.session.values()
    status, reply = request(srv, "POST", "/input", headers={"Content-Length": length}, body=b'{"zoom": 2}')
    assert status == 400 and "Content-Length" in error(reply)
    assert app.session.values() == values


def test_a_chunked_body_is_a_400(srv):
    status, reply = request(srv, "POST", "/input", headers={"Content-Length": None, "Transfer-Encoding": "chunked"},
                            body=b"b\r\n{\"zoom\": 2}\r\n0\r\n\r\n")
    assert status == 400


def test_a_body_shorter_than_its_length_changes_nothing(srv, app):
    srv.request_timeout = 0.5
    values, distance = app.session.values(), app.session.distance
    status, _ = request(srv, "POST", "/input", headers={"Content-Length": "100"}, body=b'{"zoom": 2}')
    assert status is None                                  # closed, nothing applied
    assert app.session.values() == values and app.session.distance == distance


def test_an_idle_connection_is_closed(srv):
    srv.request_timeout = 0.5
    with socket.create_connection(("127.0.0.1", srv.server_address[1]), timeout=10) as sock:
        sock.sendall(b"GET /params.json HTTP/1.1\r\nHo")
        t = time.monotonic()
        assert sock.recv(100) == b""                       # the server hung up
        assert time.monotonic() - t < 5
    assert request(srv, "GET", "/params.json")[0] == 200


@pytest.mark.parametrize("message", [
    {"set": {"material.shininess": 7, "light.spot_cutoff": 30}},       # the light is directional: fails applying
    {"orbit": [40, 10], "set": {"material.shininess": 7, "light.spot_cutoff": 30}},
    {"set": {"light.type": "point", "light.attenuation": [0, 0, 0]}},
    {"set": {"fog.mode": "linear", "material.diffuse": [0.1, 0.2, 0.3], "light.spot_cutoff": 30}},
    {"zoom": 2, "teleport": 1},
])
def test_a_message_is_all_or_nothing(srv, app, message):
    s = app.session
    before = (s.values(), s.yaw, s.pitch, s.distance, s.camera.position.copy(), s.scene_file())
    status, _ = request(srv, "POST", "/input", body=json.dumps(message).encode())
    assert status == 400
    after = (s.values(), s.yaw, s.pitch, s.distance, s.camera.position.copy(), s.scene_file())
    assert after[:4] == before[:4] and (after[4] == before[4]).all() and after[5] == before[5]


def test_aborted_connections_are_one_line_each(srv, capsys):
    for _ in range(20):
        sock = socket.create_connection(("127.0.0.1", srv.server_address[1]), timeout=10)
        sock.sendall(f"POST /input HTTP/1.1\r\nHost: 127.0.0.1:{srv.server_address[1]}\r\nX-Softgl-Token: "
                     f"{srv.token}\r\nContent-Type: application/json\r\nContent-Length: 50\r\n\r\n{{".encode())
        sock.close()
    deadline = time.time() + 10
    err = ""
    while err.count("\n") < 20 and time.time() < deadline:
        time.sleep(0.05)
        err += capsys.readouterr().err
    assert "Traceback" not in err and err.count("closed the connection during POST /input") == 20, err


def test_a_small_frame_does_not_wait_for_a_large_one(srv):
    big = threading.Thread(target=request, args=(srv, "GET", "/frame.png?w=1920&h=1920"))
    big.start()
    small = 0
    while big.is_alive():
        assert request(srv, "GET", "/frame.png?w=32&h=32")[0] == 200
        small += 1
    big.join()
    assert small >= 2           # counted, not timed: several thumbnails while the large frame rendered
@pytest.mark.parametrize("host", ["0.0.0.0", "192.168.1.5", "::"])
def test_view_beyond_loopback_needs_allow_remote(capsys, host):
    assert main(["view", data_path("brick_cube.obj"), "--host", host, "--no-browser"]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "--allow-remote" in err and "Traceback" not in err


def test_the_server_refuses_beyond_loopback_without_allow_remote(app):
    with pytest.raises(ValueError, match="allow_remote"):
        start(app, host="0.0.0.0")


def test_allow_remote_still_refuses_foreign_hosts_and_needs_the_token(app):
    server = start(app, allow_remote=True, allow_hosts=["192.168.1.5"])
    try:
        port = server.server_address[1]
        assert request(server, "GET", "/params.json", host=f"192.168.1.5:{port}")[0] == 200
        assert request(server, "GET", "/params.json", host=f"attacker.example:{port}")[0] == 403
        assert request(server, "GET", "/params.json", host="192.168.1.5:1")[0] == 403
        assert request(server, "POST", "/input", host=f"192.168.1.5:{port}", body=b'{"orbit": [1, 0]}',
                       headers={"X-Softgl-Token": "guess"})[0] == 403
    finally:
        server.shutdown()
        server.server_close()


class BlockedStderr:
    """A stderr nobody reads: every write waits until ``release`` is set."""

    def __init__(self):
        self.release = threading.Event()

    def write(self, text):
        self.release.wait(30)
        return len(text)

    def flush(self):
        pass


def test_a_stderr_nobody_reads_does_not_block_the_server(srv, monkeypatch):
    blocked = BlockedStderr()
    monkeypatch.setattr("sys.stderr", blocked)
    port = srv.server_address[1]
    baseline = threading.active_count()
    try:
        for _ in range(30):                                # each one a log line
            sock = socket.create_connection(("127.0.0.1", port), timeout=10)
            sock.sendall(f"POST /input HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nX-Softgl-Token: {srv.token}\r\n"
                         f"Content-Type: application/json\r\nContent-Length: 50\r\n\r\n{{".encode())
            sock.close()
            assert request(srv, "GET", "/params.json")[0] == 200
        assert request(srv, "POST", "/input", body=b'{"orbit": [1, 0]}')[0] == 200
        deadline = time.time() + 10                        # the handler threads that logged have ended
        while threading.active_count() > baseline + 1 and time.time() < deadline:
            time.sleep(0.05)
        assert threading.active_count() <= baseline + 1    # + the log writer, blocked on stderr
    finally:
        blocked.release.set()


@pytest.mark.parametrize("message", [{"orbit": [10, 5]}, {"zoom": 2, "teleport": 1}])
def test_a_post_asking_connection_close_is_closed_once_answered(srv, message):
    """The server closes the connection after its answer when the request says
    ``Connection: close``, accepted or refused, instead of holding it until the idle timeout."""
    srv.request_timeout = 600.0                  # a connection left open would outlast the client
    port = srv.server_address[1]
    body = json.dumps(message).encode()
    head = (f"POST /input HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nConnection: close\r\n"
            f"Content-Type: application/json\r\nX-Softgl-Token: {srv.token}\r\nContent-Length: {len(body)}\r\n\r\n")
    with socket.create_connection(("127.0.0.1", port), timeout=60) as sock:
        sock.sendall(head.encode() + body)
        reply = b""
        while chunk := sock.recv(65536):         # ends at the server's close; a timeout fails the test
            reply += chunk
    assert reply.split(b" ", 2)[1] in (b"200", b"400")


def test_view_shader_must_be_a_file(capsys, tmp_path):
    assert main(["view", data_path("brick_cube.obj"), "--shader", str(tmp_path / "none.frag"), "--no-browser"]) == 2
    err = capsys.readouterr().err.strip()
    assert "--shader" in err and "no such file" in err and "Traceback" not in err


def test_shader_json_says_when_nothing_is_watched(app):
    server = start(app)
    try:
        status, body = request(server, "GET", "/shader.json")[:2]
        assert status == 200 and b'"watching": false' in body
    finally:
        server.shutdown()
        server.server_close()


def test_a_port_in_use_is_one_line_naming_it(capsys):
    with socket.socket() as taken:
        taken.bind(("127.0.0.1", 0))
        taken.listen()
        port = taken.getsockname()[1]
        assert main(["view", data_path("brick_cube.obj"), "--port", str(port), "--no-browser"]) == 2
    err = capsys.readouterr().err
    assert err == (f"softgl view: error: port {port} on 127.0.0.1 is in use by another program "
                   "(--port to choose another, --port 0 for any free one)\n")
