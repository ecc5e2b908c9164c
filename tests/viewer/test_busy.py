"""The server's threads are bounded: at most ``max_threads`` connections are served at once,
one more is answered 503 with Retry-After (not a new thread), and the server serves again
once a connection ends."""
import json
import socket
import threading
import time

import pytest

import softgl
from softgl.gallery.models import data_path
from softgl.viewer.server import SceneApp, Server, start
from softgl.viewer.session import Session

from .test_hardening import request


@pytest.fixture(scope="module")
def app():
    return SceneApp(Session(softgl.load(data_path("brick_cube.obj")), width=32, height=24))


@pytest.fixture
def small(app):
    srv = start(app, max_threads=3)
    srv.request_timeout = 20                  # the idle connections below hold their threads
    yield srv
    srv.shutdown()
    srv.server_close()


def idle_connection(srv):
    """A connection that has sent half a request: it holds one of the server's threads."""
    sock = socket.create_connection(("127.0.0.1", srv.server_address[1]), timeout=30)
    sock.sendall(b"GET /params.json HTTP/1.1\r\nHo")
    return sock


def wait_for(condition, seconds=10):
    deadline = time.monotonic() + seconds
    while not condition() and time.monotonic() < deadline:
        time.sleep(0.02)
    return condition()


def test_beyond_max_threads_a_connection_is_answered_503_and_later_served(small):
    held = [idle_connection(small) for _ in range(3)]
    try:
        assert wait_for(lambda: small.slots._value == 0)
        for _ in range(5):
            status, body = request(small, "GET", "/params.json")
            assert status == 503 and "busy" in json.loads(body)["error"]
    finally:
        for sock in held:
            sock.close()
    assert wait_for(lambda: small.slots._value == 3)
    assert request(small, "GET", "/params.json")[0] == 200


def test_a_503_carries_retry_after(small):
    held = [idle_connection(small) for _ in range(3)]
    try:
        assert wait_for(lambda: small.slots._value == 0)
        with socket.create_connection(("127.0.0.1", small.server_address[1]), timeout=30) as sock:
            sock.sendall(f"GET / HTTP/1.1\r\nHost: 127.0.0.1:{small.server_address[1]}\r\n\r\n".encode())
            reply = b""
            while chunk := sock.recv(65536):
                reply += chunk
        head = reply.partition(b"\r\n\r\n")[0].decode().lower()
        assert head.startswith("http/1.0 503") and "retry-after: 1" in head
    finally:
        for sock in held:
            sock.close()


def test_a_flood_of_connections_costs_a_bounded_number_of_threads(small):
    baseline = threading.active_count()
    held = [idle_connection(small) for _ in range(40)]
    try:
        time.sleep(0.5)
        # 3 serving threads, the one refusing thread and the log writer at most
        assert threading.active_count() <= baseline + 3 + 2
    finally:
        for sock in held:
            sock.close()
    assert wait_for(lambda: small.slots._value == 3)
    assert request(small, "GET", "/params.json")[0] == 200


def test_fifty_clients_at_once_are_all_answered(app):
    srv = start(app)                       # the default bound, 64, above 50 clients
    results = []

    def client():
        for _ in range(4):
            results.append(request(srv, "GET", "/frame.png?w=16&h=16")[0])
    try:
        threads = [threading.Thread(target=client) for _ in range(50)]
        for th in threads:
            th.start()
        for th in threads:
            th.join(120)
        assert results == [200] * 200
    finally:
        srv.shutdown()
        srv.server_close()


@pytest.mark.parametrize("bad", [0, -1, 2.5, True, "8"])
def test_max_threads_must_be_a_positive_integer(bad):
    with pytest.raises(ValueError, match="max_threads"):
        Server(("127.0.0.1", 0), None, max_threads=bad)
