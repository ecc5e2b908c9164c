"""Beyond loopback (--allow-remote) the viewer still answers only Hosts that name it: the
address it listens on, an IP address of this machine when it listens on all of them, or a
name given with --allow-host; a foreign Host (DNS rebinding) or Origin is refused."""
import socket

import pytest

import softgl
import softgl.viewer.server as server_module
from softgl.cli import main
from softgl.gallery.models import data_path
from softgl.viewer.server import SceneApp, is_local_address, split_host, start
from softgl.viewer.session import Session

from .test_hardening import error, request


@pytest.fixture(scope="module")
def app():
    return SceneApp(Session(softgl.load(data_path("brick_cube.obj")), width=32, height=24))


@pytest.fixture
def serving(app):
    servers = []

    def run(**kwargs):
        servers.append(start(app, **kwargs))
        return servers[-1]
    yield run
    for srv in servers:
        srv.shutdown()
        srv.server_close()


@pytest.mark.parametrize("host, parts", [
    ("127.0.0.1:8765", ("127.0.0.1", 8765)), ("Viewer.LAN:80", ("viewer.lan", 80)), ("viewer.lan", ("viewer.lan", 80)),
    ("[::1]:8765", ("[::1]", 8765)), ("[::1]", ("[::1]", 80)), ("::1:8765", None), ("a:b", None), (":80", None),
    ("[::1]x", None), ("host:123456", None)])
def test_split_host(host, parts):
    assert split_host(host) == parts


def test_local_addresses_are_those_a_socket_can_bind():
    assert is_local_address("127.0.0.1") and is_local_address("127.0.0.2")       # all of 127/8 is this machine
    assert not is_local_address("203.0.113.7")                                   # TEST-NET-3: no machine's
    assert not is_local_address("0.0.0.0") and not is_local_address("attacker.example")


def test_allow_host_names_are_accepted_and_others_refused(serving):
    srv = serving(allow_remote=True, allow_hosts=["viewer.example", "10.1.2.3"])
    port = srv.server_address[1]
    for host in (f"viewer.example:{port}", f"VIEWER.example:{port}", f"10.1.2.3:{port}", f"127.0.0.1:{port}"):
        assert request(srv, "GET", "/params.json", host=host)[0] == 200, host
    for host in (f"attacker.example:{port}", f"viewer.example.attacker.example:{port}", "viewer.example:1",
                 f"10.1.2.4:{port}", f"203.0.113.7:{port}", "viewer.example"):
        status, body = request(srv, "GET", "/scene.json", host=host)
        assert status == 403 and "does not serve" in error(body), host


def test_an_allowed_host_still_needs_its_own_origin_and_the_token(serving, app):
    srv = serving(allow_remote=True, allow_hosts=["viewer.example"])
    host = f"viewer.example:{srv.server_address[1]}"
    yaw = app.session.yaw
    assert request(srv, "POST", "/input", host=host, body=b'{"orbit": [5, 0]}',
                   headers={"Origin": "http://attacker.example"})[0] == 403
    assert request(srv, "POST", "/input", host=host, body=b'{"orbit": [5, 0]}',
                   headers={"X-Softgl-Token": "guess"})[0] == 403
    assert app.session.yaw == yaw
    assert request(srv, "POST", "/input", host=host, body=b'{"orbit": [5, 0]}',
                   headers={"Origin": f"http://{host}"})[0] == 200
    assert app.session.yaw == yaw - 5


def test_the_address_served_is_accepted_and_no_other(serving):
    srv = serving(host="127.0.0.2", allow_remote=True)     # a specific address: it, and the loopback names
    port = srv.server_address[1]
    assert request(srv, "GET", "/params.json", host=f"127.0.0.2:{port}")[0] == 200
    assert request(srv, "GET", "/params.json", host=f"127.0.0.3:{port}")[0] == 403


def test_on_every_address_this_machines_addresses_are_accepted_and_names_are_not(serving):
    srv = serving(host="0.0.0.0", allow_remote=True)
    port = srv.server_address[1]
    assert request(srv, "GET", "/params.json", host=f"127.0.0.3:{port}")[0] == 200
    for host in (f"203.0.113.7:{port}", f"0.0.0.0:{port}", f"rebind.attacker.example:{port}"):
        assert request(srv, "GET", "/params.json", host=host)[0] == 403, host


def test_the_cli_passes_allow_host_and_refuses_a_bad_name(monkeypatch, capsys):
    seen = []
    monkeypatch.setattr(server_module, "serve", lambda app, **kwargs: seen.append(kwargs))
    assert main(["view", data_path("brick_cube.obj"), "--host", "0.0.0.0", "--allow-remote", "--no-browser",
                 "--allow-host", "viewer.lan", "--allow-host", "10.0.0.5"]) == 0
    assert seen[0]["allow_hosts"] == ["viewer.lan", "10.0.0.5"] and seen[0]["allow_remote"]
    assert main(["view", data_path("brick_cube.obj"), "--no-browser", "--allow-host", "a b/c"]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "--allow-host" in err


def test_help_documents_allow_host(capsys):
    with pytest.raises(SystemExit):
        main(["view", "--help"])
    out = " ".join(capsys.readouterr().out.split())
    assert "--allow-host NAME" in out and "DNS rebinding" in out
