"""The viewer's HTTP server: the page, its frames and its input, on 127.0.0.1.

Routes (nothing else is served, so no path reaches the file system):

=========================  ==========================================================
``GET /``                  the page
``GET /frame.png``         the current frame (``?w=&h=`` up to 1920 a side); its render
                           time in the ``X-Frame-Ms`` header
``GET /params.json``       every parameter's kind, range and current value
``GET /scene.json``        a scene file reproducing the current picture; it names the
                           model relative to the folder the viewer was started in (never
                           by absolute path), so saved there it loads again without --allow
``POST /input``            a JSON object: ``{"orbit": [dx, dy]}``, ``{"pan": [dx, dy]}``,
                           ``{"zoom": f}``, ``{"set": {name: value, ...}}``, or for GLUT
                           programs ``{"key": "a"}``, ``{"special": 100}``,
                           ``{"mouse": [button, state, x, y]}``, ``{"motion": [x, y]}``
=========================  ==========================================================

A body larger than 64 KiB is refused (413), one that is not a JSON object or names
something unknown gets 400 with the reason; the server keeps running either way. A client
that goes away mid-request (a closed tab, a reload during a frame) is one line on stderr.

Who may ask (DNS rebinding and cross-site requests):

- every request must name this server in ``Host``: ``127.0.0.1:PORT``, ``localhost:PORT`` or
  ``[::1]:PORT`` (403 otherwise, for every route), and an ``Origin``, when sent, must be
  ``http://`` and that Host (403);
- ``POST /input`` must carry the server's random token (made when it starts and written into
  the page) in ``X-Softgl-Token`` and be ``Content-Type: application/json``, so a form or a
  ``text/plain`` POST from another site changes nothing (403, 415); its ``Content-Length`` must
  be given and be a number (400), and its JSON at most :data:`MAX_DEPTH` deep (400);
- a connection idle for :attr:`Server.request_timeout` seconds (10) is closed, and at most
  :attr:`Server.max_threads` (64) connections are served at once: one more is answered ``503``
  with ``Retry-After: 1``, so a flood of connections costs a bounded number of threads.

Served beyond loopback (``allow_remote=True``, ``softgl view --host ADDRESS --allow-remote``),
``Host`` must still name this server on its port: the address it listens on (on a wildcard
address, ``0.0.0.0`` or ``::``, any IP address of this machine) or a name given in
``allow_hosts`` (``--allow-host NAME``, repeatable). Any other name is refused, as on loopback,
since a page of another site reaches this server through DNS rebinding only under a name of
that site. The token still guards changes, but anyone who can reach the port can read the
page, its frames and its scene file.

A message is all or nothing: every key is checked, then applied; if applying one fails, the
scene is put back as it was. Frames render outside the input lock, small ones (at most
:data:`SMALL_FRAME` pixels) as many at once as there are cores and large ones one at a time,
so a thumbnail does not wait behind a 1920x1920 frame. Log lines go through a queue to a writer thread, so a handler
never blocks on a stderr that nobody reads (lines beyond :data:`LOG_QUEUE` waiting are dropped
and counted).
"""
import functools
import hmac
import html
import io
import ipaddress
import json
import os
import queue
import re
import secrets
import socket
import sys
import threading
import time
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from importlib import resources
from urllib.parse import parse_qs, urlparse

MAX_BODY = 64 * 1024
MAX_DEPTH = 16                 # a message is 3 deep ({"set": {"light.diffuse": [1, 1, 1]}})
SMALL_FRAME = 512 * 512        # frames up to this many pixels have their own render slot
LOG_QUEUE = 1000
TOKEN_HEADER = "X-Softgl-Token"
PAGE = "page.html"
CLOSED = (BrokenPipeError, ConnectionResetError, ConnectionAbortedError, TimeoutError)   # the client went away


class _Log:
    """Lines for stderr, written by one daemon thread, so a full pipe blocks only that thread."""

    def __init__(self):
        self.lines = queue.Queue(LOG_QUEUE)
        self.dropped = 0
        self.writer = None
        self.start_lock = threading.Lock()

    def __call__(self, line):
        with self.start_lock:
            if self.writer is None:
                self.writer = threading.Thread(target=self._write, name="softgl-view-log", daemon=True)
                self.writer.start()
        try:
            self.lines.put_nowait(line)
        except queue.Full:
            self.dropped += 1

    def _write(self):
        while True:
            line = self.lines.get()
            if self.dropped:
                line, self.dropped = f"{line}\nsoftgl view: {self.dropped} log lines dropped (stderr is not read)", 0
            try:
                print(line, file=sys.stderr, flush=True)
            except (OSError, ValueError):          # stderr closed: nothing to tell
                pass


log = _Log()


def log_closed(client_address, request, error):
    """One line on stderr for a connection the client closed (no traceback: it is not a bug)."""
    host, port = client_address[:2]
    log(f"softgl view: {host}:{port} closed the connection during {request} ({type(error).__name__})")


def is_loopback(host):
    """Whether ``host`` (a name or an address) is this machine only."""
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host.strip("[]")).is_loopback
    except ValueError:
        return False


WILDCARDS = ("", "0.0.0.0", "::")


def split_host(host):
    """``(name, port)`` of a ``Host`` header, the name lower case (``[::1]`` keeps its
    brackets) and the port an int (80 when absent); None when it is not of that form."""
    host = host.strip().lower()
    name, port = host, "80"
    if host.startswith("["):
        name, _, rest = host.partition("]")
        name += "]"
        if rest:
            if not rest.startswith(":"):
                return None
            port = rest[1:]
    elif ":" in host:
        name, _, port = host.rpartition(":")
        if ":" in name:                 # an IPv6 address without brackets is not a Host
            return None
    if not name or not port.isdigit() or len(port) > 5:
        return None
    return name, int(port)


@functools.lru_cache(maxsize=256)
def is_local_address(name):
    """Whether ``name`` is an IP address literal of this machine (one a socket can bind)."""
    try:
        ip = ipaddress.ip_address(name.strip("[]"))
    except ValueError:
        return False
    if ip.is_unspecified or ip.is_multicast:
        return False
    with socket.socket(socket.AF_INET6 if ip.version == 6 else socket.AF_INET, socket.SOCK_DGRAM) as probe:
        try:
            probe.bind((str(ip), 0))
        except OSError:
            return False
    return True


def json_depth(body):
    """How deeply the arrays and objects of JSON text ``body`` (bytes) nest, strings skipped."""
    depth = deepest = 0
    for c in re.sub(rb'"(?:[^"\\]|\\.)*"', b"", body):
        if c in b"[{":
            depth += 1
            deepest = max(deepest, depth)
        elif c in b"]}":
            depth -= 1
    return deepest


class ReadWriteLock:
    """Many readers (frames) or one writer (input); a waiting writer goes before new readers,
    so input is not starved by a stream of frames."""

    def __init__(self):
        self.cond = threading.Condition()
        self.readers = 0
        self.writing = False
        self.writers_waiting = 0

    def read(self):
        return _Held(self, False)

    def write(self):
        return _Held(self, True)


class _Held:
    def __init__(self, rw, write):
        self.rw, self.write = rw, write

    def __enter__(self):
        with self.rw.cond:
            if self.write:
                self.rw.writers_waiting += 1
                self.rw.cond.wait_for(lambda: not self.rw.writing and self.rw.readers == 0)
                self.rw.writers_waiting -= 1
                self.rw.writing = True
            else:
                self.rw.cond.wait_for(lambda: not self.rw.writing and not self.rw.writers_waiting)
                self.rw.readers += 1

    def __exit__(self, *exc):
        with self.rw.cond:
            if self.write:
                self.rw.writing = False
            else:
                self.rw.readers -= 1
            self.rw.cond.notify_all()


def _png(img):
    from PIL import Image
    buf = io.BytesIO()
    Image.fromarray(img).save(buf, format="PNG", compress_level=1)
    return buf.getvalue()


class BadRequest(ValueError):
    pass


class SceneApp:
    """A :class:`softgl.viewer.session.Session` behind the routes."""

    def __init__(self, session):
        self.session = session
        self.state = ReadWriteLock()          # frames read the scene together; input changes it alone
        # as many small frames at once as there are cores; large ones (memory) one at a time
        self.slots = {"small": threading.BoundedSemaphore(max(2, os.cpu_count() or 2)), "large": threading.Lock()}
        self.title = "softgl view"

    @property
    def page_size(self):
        """The page's frame size: the session's (``softgl view --size``)."""
        return self.session.width, self.session.height

    def frame(self, query):
        w, h = (_size_value(query, key, default) for key, default in (("w", self.session.width),
                                                                       ("h", self.session.height)))
        self.poll_shader()
        with self.slots["small" if w * h <= SMALL_FRAME else "large"], self.state.read():
            t = time.perf_counter()
            img = self.session.frame(w, h)
            ms = 1e3 * (time.perf_counter() - t)
        if self.session.integrator != "path":
            return _png(img), ms
        # the page asks again while the path tracer refines
        return _png(img), ms, {"X-Frame-Samples": str(self.session.samples),
                               "X-Frame-Refining": "1" if self.session.refining else "0",
                               "X-Frame-Denoised": "1" if self.session.denoise else "0"}

    def params(self):
        from .session import PARAMETERS
        with self.state.read():
            values = self.session.values()
        return {"parameters": {name: {"kind": kind, "spec": list(spec), "value": values.get(name)}
                               for name, (kind, spec) in PARAMETERS.items() if name in values},
                "glut": False}

    def scene_json(self):
        with self.state.read():
            return self.session.scene_file()

    def poll_shader(self):
        """Recompile the watched shader file if it changed (``softgl view --shader``)."""
        watch = getattr(self.session, "shader", None)
        if watch is not None:
            with self.state.write():
                watch.poll(self.session.scene)

    def shader_json(self):
        """The watched shader's path, log and version, or ``{"watching": false}``."""
        self.poll_shader()
        watch = getattr(self.session, "shader", None)
        with self.state.read():
            return watch.status() if watch is not None else {"watching": False}

    def input(self, message):
        """Apply ``message`` whole or not at all (a ``BadRequest``/``ValueError`` says why)."""
        steps = [_input_step(key, value) for key, value in message.items()]   # every key checked first
        s = self.session
        with self.state.write():
            saved = s.snapshot()
            try:
                for step in steps:
                    step(s)
            except BaseException:
                s.restore(saved)
                raise


def _size_value(query, key, default):
    value = query.get(key, [default])[0]
    try:
        return int(value)
    except (TypeError, ValueError):
        raise BadRequest(f"{key} must be a whole number of pixels, got {value!r}") from None


def _input_step(key, value):
    """The change ``key: value`` of an input message makes, checked, as a function of a session."""
    if key == "orbit":
        dx, dy = _numbers(value, 2, key)
        return lambda s: s.orbit(dx, dy)
    if key == "pan":
        dx, dy = _numbers(value, 2, key)
        return lambda s: s.pan(dx, dy)
    if key == "zoom":
        (f,) = _numbers([value], 1, key)
        if not 0.1 <= f <= 10:
            raise BadRequest("zoom must be a factor in [0.1, 10]")
        return lambda s: s.zoom(f)
    if key == "set":
        if not isinstance(value, dict):
            raise BadRequest("set must be an object of parameter: value")
        from .session import check
        changes = [(name, check(name, v)) for name, v in value.items()]
        return lambda s: [s.apply(name, v) for name, v in changes]
    raise BadRequest(f"unknown input {key!r}")


def _numbers(value, n, name):
    if not isinstance(value, list) or len(value) != n or not all(
            isinstance(v, (int, float)) and not isinstance(v, bool) and abs(v) < 1e6 for v in value):
        raise BadRequest(f"{name} must be {n} number(s)")
    return [float(v) for v in value]


class GlutApp:
    """A GLUT program's window behind the routes: input events go to its callbacks, and each
    frame request runs one step of its loop."""

    def __init__(self, window):
        from .. import gl
        self.window = window
        self.lock = threading.Lock()
        self.pending = []
        self.title = window.title or "softgl glut"
        # the window's context, current in this (the program's) thread; each frame request makes
        # it current in its handler thread, one at a time, and releases it after
        self.context = gl.context.current()
        with self.lock:
            window.reshape()
            window.step()
            gl.make_current(None)

    def frame(self, query):
        import time
        from .. import gl
        with self.lock:
            gl.make_current(self.context)
            try:
                t = time.perf_counter()
                events, self.pending = self.pending, []
                self.window.step(events)
                ms = 1e3 * (time.perf_counter() - t)
            finally:
                gl.make_current(None)
            img = self.window.frames[-1] if self.window.frames else None
            if len(self.window.frames) > 2:
                del self.window.frames[:-2]
        if img is None:
            raise BadRequest("the program has not drawn a frame")
        return _png(img), ms

    def params(self):
        """Also the menus attached to the window's mouse buttons, for the page's context menu:
        ``{"menus": {button: [[label, value or a submenu's entries], ...]}}``."""
        with self.lock:
            menus = {str(b): _menu_tree(m) for b, m in self.window.buttons.items() if not m.destroyed}
        return {"parameters": {}, "glut": True, "menus": menus}

    def scene_json(self):
        raise BadRequest("a GLUT program has no scene file")

    def input(self, message):
        allowed = {"key", "special", "mouse", "motion", "passive", "menu"}
        if len(message) != 1 or next(iter(message)) not in allowed:
            raise BadRequest(f"a GLUT event is one of {sorted(allowed)}")
        kind, value = next(iter(message.items()))
        if kind == "menu":
            # [button, x, y, label, ...]: the entry picked from the context menu, by its path
            if not (isinstance(value, list) and 4 <= len(value) <= 12
                    and all(isinstance(v, int) and not isinstance(v, bool) and abs(v) < 1e6 for v in value[:3])
                    and all(isinstance(v, str) and len(v) < 256 for v in value[3:])):
                raise BadRequest("menu must be [button, x, y, label, ...]")
            with self.lock:
                menu = self.window.buttons.get(value[0])
                try:
                    if menu is None:
                        raise ValueError(f"no menu on button {value[0]}")
                    menu.find(value[3:])
                except ValueError as e:
                    raise BadRequest(str(e)) from None
                self.pending.append({"menu": value[3:], "button": value[0], "x": value[1], "y": value[2]})
            return
        if kind == "key" and not (isinstance(value, str) and len(value) == 1 and ord(value) < 256):
            raise BadRequest("key must be one character")
        if kind == "special" and not (isinstance(value, int) and 0 <= value < 1024):
            raise BadRequest("special must be a GLUT key code")
        if kind in ("mouse", "motion", "passive"):
            _numbers(value, 4 if kind == "mouse" else 2, kind)
        with self.lock:
            self.pending.append(message)


def _menu_tree(menu, depth=0):
    """A GLUT menu's entries as JSON: ``[label, value]`` or ``[label, [entries of the submenu]]``."""
    if depth > 8:                               # a menu that holds itself
        return []
    return [[label, _menu_tree(v, depth + 1) if hasattr(v, "entries") else v] for label, v in menu.entries]


def make_handler(app):
    class Handler(BaseHTTPRequestHandler):
        server_version = "softgl-view"

        def setup(self):
            self.timeout = self.server.request_timeout      # the socket timeout of this connection
            super().setup()

        def log_message(self, *args):      # quiet: the terminal shows only the URL
            pass

        def _send(self, code, body, content_type="application/json", headers=None):
            if isinstance(body, (dict, list)):
                body = json.dumps(body).encode()
            elif isinstance(body, str):
                body = body.encode()
            self.send_response(code)
            self.send_header("Content-Type", content_type)
            self.send_header("Content-Length", str(len(body)))
            self.send_header("Cache-Control", "no-store")
            for k, v in (headers or {}).items():
                self.send_header(k, v)
            self.end_headers()
            self.wfile.write(body)

        def _fail(self, code, message):
            self._send(code, {"error": message})

        def _refused(self):
            """403 unless Host names this server and Origin, if any, is this page's."""
            host = self.headers.get("Host")
            if host is None:
                self._fail(400, "a request must name the server in Host")
                return True
            if not self.server.serves(host):
                self._fail(403, f"this server does not serve {host!r}")
                return True
            origin = self.headers.get("Origin")
            if origin is not None and origin != f"http://{host}":
                self._fail(403, f"requests from {origin!r} are not accepted")
                return True
            return False

        def do_GET(self):
            try:
                if not self._refused():
                    self._get()
            except CLOSED as e:
                log_closed(self.client_address, f"GET {self.path}", e)
                self.close_connection = True

        def do_POST(self):
            try:
                if not self._refused():
                    self._post()
            except CLOSED as e:
                log_closed(self.client_address, f"POST {self.path}", e)
                self.close_connection = True

        def _get(self):
            url = urlparse(self.path)
            try:
                if url.path == "/":
                    page = resources.files("softgl.viewer").joinpath(PAGE).read_text()
                    width, height = getattr(app, "page_size", (640, 480))
                    page = page.replace("{{token}}", self.server.token).replace("{{title}}", html.escape(app.title))
                    page = page.replace("{{width}}", str(int(width))).replace("{{height}}", str(int(height)))
                    self._send(200, page, "text/html; charset=utf-8")
                elif url.path == "/frame.png":
                    png, ms, *more = app.frame(parse_qs(url.query))
                    self._send(200, png, "image/png", {"X-Frame-Ms": f"{ms:.1f}", **(more[0] if more else {})})
                elif url.path == "/params.json":
                    self._send(200, app.params())
                elif url.path == "/shader.json":
                    self._send(200, app.shader_json() if hasattr(app, "shader_json") else {"watching": False})
                elif url.path == "/scene.json":
                    self._send(200, app.scene_json(), headers={"Content-Disposition": "attachment; filename=scene.json"})
                else:
                    self._fail(404, f"no such page: {url.path}")
            except CLOSED:
                raise
            except (ValueError, TypeError) as e:
                self._fail(400, str(e))
            except Exception as e:                      # a bug must not end the server
                self._fail(500, f"{type(e).__name__}: {e}")

        def _body(self):
            """The request's JSON object, or None once a refusal has been sent."""
            asked = self.close_connection               # what the request's protocol and Connection ask
            self.close_connection = True                # until the body is known to be read whole
            if self.headers.get("Transfer-Encoding") is not None:
                return self._fail(400, "a message must have a Content-Length, not a Transfer-Encoding")
            length = self.headers.get("Content-Length")
            if length is None or not re.fullmatch(r"[0-9]{1,9}", length.strip()):
                return self._fail(400, f"a message needs a Content-Length of 0 or more bytes, got {length!r}")
            length = int(length)
            if length > MAX_BODY:
                return self._fail(413, f"a message may be at most {MAX_BODY} bytes")
            body = self.rfile.read(length)
            if len(body) < length:
                log_closed(self.client_address, f"POST {self.path}", ConnectionAbortedError())
                return None                             # the client left: nothing to apply, nobody to tell
            self.close_connection = asked
            if json_depth(body) > MAX_DEPTH:
                return self._fail(400, f"a message may nest at most {MAX_DEPTH} deep")
            try:
                message = json.loads(body or b"null")
            except (ValueError, RecursionError) as e:
                return self._fail(400, f"not JSON: {e}")
            if not isinstance(message, dict):
                return self._fail(400, "a message must be a JSON object")
            return message

        def _post(self):
            if urlparse(self.path).path != "/input":
                return self._fail(404, f"no such endpoint: {self.path}")
            token = self.headers.get(TOKEN_HEADER, "")
            if not hmac.compare_digest(token.encode(), self.server.token.encode()):
                self.close_connection = True
                return self._fail(403, f"a message needs the page's {TOKEN_HEADER} header")
            if self.headers.get_content_type() != "application/json":
                self.close_connection = True
                return self._fail(415, "a message must be Content-Type: application/json")
            message = self._body()
            if message is None:
                return
            try:
                app.input(message)
            except CLOSED:
                raise
            except (ValueError, TypeError) as e:
                return self._fail(400, str(e))
            except Exception as e:
                return self._fail(500, f"{type(e).__name__}: {e}")
            self._send(200, {"ok": True})

    return Handler


class Server(ThreadingHTTPServer):
    """The HTTP server, one thread a connection and at most ``max_threads`` (64) of them; a
    connection beyond that is answered ``503`` with a ``Retry-After`` by one refusing thread
    (:meth:`refuse_busy`), so a flood of connections costs a bounded number of threads. A
    client closing its connection while its request is read or answered is logged in one line
    (:func:`log_closed`), and so is any other error of a connection (no traceback).

    ``token`` is the secret ``POST /input`` needs; ``request_timeout`` the seconds a
    connection may sit idle or half-sent (10)."""

    daemon_threads = True
    request_timeout = 10.0
    max_threads = 64
    refusals_waiting = 256        # busy connections queued for their 503; beyond, closed unanswered

    def __init__(self, address, handler, allow_remote=False, allow_hosts=(), max_threads=None):
        if not (is_loopback(address[0]) or allow_remote):
            raise ValueError(f"{address[0]} is not this machine only: serving beyond loopback needs allow_remote")
        names = {self._name(str(h)) for h in allow_hosts or ()}
        if max_threads is not None:
            if isinstance(max_threads, bool) or not isinstance(max_threads, int) or max_threads < 1:
                raise ValueError(f"max_threads must be a positive integer, got {max_threads!r}")
            self.max_threads = max_threads
        self.slots = threading.BoundedSemaphore(self.max_threads)
        self.busy = queue.Queue(self.refusals_waiting)
        self.refuser = None
        super().__init__(address, handler)
        self.allow_remote = allow_remote
        self.token = secrets.token_urlsafe(24)
        self.any_address = address[0] in WILDCARDS
        self.names = {"127.0.0.1", "localhost", "[::1]"} | names
        if not self.any_address:
            self.names.add(self._name(address[0]))

    @staticmethod
    def _name(host):
        """A served name as ``Host`` spells it: lower case, an IPv6 address in brackets; a
        ValueError for what cannot be a host."""
        host = host.strip().lower()
        if not host or any(c in host for c in "/ @?#"):
            raise ValueError(f"{host!r} is not a host name or address")
        try:
            ip = ipaddress.ip_address(host.strip("[]"))
        except ValueError:
            return host
        return f"[{ip}]" if ip.version == 6 else str(ip)

    def serves(self, host):
        """Whether a request's ``Host`` header names this server: one of :attr:`names` (or,
        listening on a wildcard address, an IP address of this machine) with its port."""
        parts = split_host(host)
        if parts is None or parts[1] != self.server_address[1]:
            return False
        name = parts[0]
        return name in self.names or (self.any_address and is_local_address(name))

    def process_request(self, request, client_address):
        """A thread for the connection if one of :attr:`max_threads` is free, else a 503."""
        if not self.slots.acquire(blocking=False):
            self.refuse_busy(request, client_address)
            return
        try:
            super().process_request(request, client_address)
        except BaseException:
            self.slots.release()
            raise

    def process_request_thread(self, request, client_address):
        try:
            super().process_request_thread(request, client_address)
        finally:
            self.slots.release()

    def refuse_busy(self, request, client_address):
        """Queue a connection for its 503 on the one refusing thread (closed at once when
        even that queue is full)."""
        if self.refuser is None:
            self.refuser = threading.Thread(target=self._refuse, name="softgl-view-busy", daemon=True)
            self.refuser.start()
        try:
            self.busy.put_nowait((request, client_address))
        except queue.Full:
            self.shutdown_request(request)

    def _refuse(self):
        body = json.dumps({"error": f"the server is busy ({self.max_threads} connections are being served); "
                                    f"try again"}).encode()
        reply = (b"HTTP/1.0 503 Service Unavailable\r\nContent-Type: application/json\r\nRetry-After: 1\r\n"
                 b"Cache-Control: no-store\r\nConnection: close\r\nContent-Length: %d\r\n\r\n" % len(body)) + body
        while True:
            request, client_address = self.busy.get()
            try:
                request.settimeout(1.0)
                head = b""                      # read the request's head, so closing does not reset the reply
                while b"\r\n\r\n" not in head and len(head) < MAX_BODY:
                    chunk = request.recv(65536)
                    if not chunk:
                        break
                    head += chunk
                request.sendall(reply)
                log(f"softgl view: busy: {client_address[0]}:{client_address[1]} answered 503")
            except OSError:
                pass
            finally:
                self.shutdown_request(request)

    def handle_error(self, request, client_address):
        error = sys.exc_info()[1]
        if isinstance(error, CLOSED):
            log_closed(client_address, "a request", error)
        else:
            host, port = client_address[:2]
            log(f"softgl view: error serving {host}:{port}: {type(error).__name__}: {error}")


def start(app, host="127.0.0.1", port=0, allow_remote=False, allow_hosts=(), max_threads=None):
    """Serve ``app`` in a background thread; returns the server (``server.server_address``,
    ``server.token``)."""
    server = Server((host, port), make_handler(app), allow_remote, allow_hosts, max_threads)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    return server


def serve(app, host="127.0.0.1", port=8765, open_browser=True, allow_remote=False, allow_hosts=()):
    """Serve ``app`` until interrupted, printing the page's address."""
    import errno
    try:
        server = Server((host, port), make_handler(app), allow_remote, allow_hosts)
    except OSError as e:
        if e.errno == errno.EADDRINUSE:
            raise OSError(f"port {port} on {host or 'every address'} is in use by another program "
                          "(--port to choose another, --port 0 for any free one)") from None
        if e.errno == errno.EACCES:
            raise OSError(f"port {port} on {host or 'every address'} is not open to this user "
                          "(ports below 1024 need privileges; --port to choose another)") from None
        raise
    shown = "127.0.0.1" if is_loopback(host) or host in WILDCARDS else server._name(host)
    url = f"http://{shown}:{server.server_address[1]}/"
    if not is_loopback(host):
        names = "this machine's IP addresses" if server.any_address else host
        extra = f" and {', '.join(sorted(set(allow_hosts)))}" if allow_hosts else ""
        print(f"softgl view: warning: listening on {host or 'every address'}, beyond this machine: anyone who can "
              f"reach port {server.server_address[1]} can see the page, its frames and its scene file "
              f"(Host must name {names}{extra}; --allow-host NAME adds a name)", file=sys.stderr, flush=True)
    print(f"softgl view: {url} (Ctrl-C to stop)", flush=True)
    if open_browser:
        import webbrowser
        threading.Timer(0.3, lambda: webbrowser.open(url)).start()
    try:
        server.serve_forever()
    except KeyboardInterrupt:
        pass
    finally:
        server.server_close()


def serve_glut(window):
    """GLUT's main loop in view mode: the program's window in the page."""
    serve(GlutApp(window), port=int(os.environ.get("SOFTGL_VIEW_PORT", "8765")),
          open_browser=os.environ.get("SOFTGL_VIEW_BROWSER", "1") != "0")
