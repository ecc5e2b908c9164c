"""The viewer's HTTP server: the page, its frames and its input, on 127.0.0.1.

Routes (nothing else is served, so no path reaches the file system):

=========================  ==========================================================
``GET /``                  the page
``GET /frame.png``         the current frame (``?w=&h=`` up to 1920 a side); its render
                           time in the ``X-Frame-Ms`` header
``GET /params.json``       every parameter's kind, range and current value
``GET /scene.json``        a scene file reproducing the current picture
``POST /input``            a JSON object: ``{"orbit": [dx, dy]}``, ``{"pan": [dx, dy]}``,
                           ``{"zoom": f}``, ``{"set": {name: value, ...}}``, or for GLUT
                           programs ``{"key": "a"}``, ``{"special": 100}``,
                           ``{"mouse": [button, state, x, y]}``, ``{"motion": [x, y]}``
=========================  ==========================================================

A body larger than 64 KiB is refused (413), one that is not a JSON object or names
something unknown gets 400 with the reason; the server keeps running either way. A client
that goes away mid-request (a closed tab, a reload during a frame) is one line on stderr.
"""
import io
import json
import sys
import threading
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from importlib import resources
from urllib.parse import parse_qs, urlparse

MAX_BODY = 64 * 1024
PAGE = "page.html"
CLOSED = (BrokenPipeError, ConnectionResetError, ConnectionAbortedError)    # the client went away


def log_closed(client_address, request, error):
    """One line on stderr for a connection the client closed (no traceback: it is not a bug)."""
    host, port = client_address[:2]
    print(f"softgl view: {host}:{port} closed the connection during {request} ({type(error).__name__})",
          file=sys.stderr, flush=True)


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
        self.lock = threading.Lock()
        self.title = "softgl view"

    def frame(self, query):
        w = int(query.get("w", [self.session.width])[0])
        h = int(query.get("h", [self.session.height])[0])
        with self.lock:
            img = self.session.frame(w, h)
            ms = self.session.last_frame_ms
        return _png(img), ms

    def params(self):
        from .session import PARAMETERS
        with self.lock:
            values = self.session.values()
        return {"parameters": {name: {"kind": kind, "spec": list(spec), "value": values.get(name)}
                               for name, (kind, spec) in PARAMETERS.items() if name in values},
                "glut": False}

    def scene_json(self):
        with self.lock:
            return self.session.scene_file()

    def input(self, message):
        s = self.session
        with self.lock:
            for key, value in message.items():
                if key == "orbit":
                    dx, dy = _numbers(value, 2, key)
                    s.orbit(dx, dy)
                elif key == "pan":
                    dx, dy = _numbers(value, 2, key)
                    s.pan(dx, dy)
                elif key == "zoom":
                    (f,) = _numbers([value], 1, key)
                    if not 0.1 <= f <= 10:
                        raise BadRequest("zoom must be a factor in [0.1, 10]")
                    s.zoom(f)
                elif key == "set":
                    if not isinstance(value, dict):
                        raise BadRequest("set must be an object of parameter: value")
                    from .session import check
                    for name, v in value.items():     # check everything before changing anything
                        check(name, v)
                    for name, v in value.items():
                        s.apply(name, v)
                else:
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
        self.window = window
        self.lock = threading.Lock()
        self.pending = []
        self.title = window.title or "softgl glut"
        with self.lock:
            window.reshape()
            window.step()

    def frame(self, query):
        import time
        with self.lock:
            t = time.perf_counter()
            events, self.pending = self.pending, []
            self.window.step(events)
            ms = 1e3 * (time.perf_counter() - t)
            img = self.window.frames[-1] if self.window.frames else None
            if len(self.window.frames) > 2:
                del self.window.frames[:-2]
        if img is None:
            raise BadRequest("the program has not drawn a frame")
        return _png(img), ms

    def params(self):
        return {"parameters": {}, "glut": True}

    def scene_json(self):
        raise BadRequest("a GLUT program has no scene file")

    def input(self, message):
        allowed = {"key", "special", "mouse", "motion", "passive"}
        if len(message) != 1 or next(iter(message)) not in allowed:
            raise BadRequest(f"a GLUT event is one of {sorted(allowed)}")
        kind, value = next(iter(message.items()))
        if kind == "key" and not (isinstance(value, str) and len(value) == 1 and ord(value) < 256):
            raise BadRequest("key must be one character")
        if kind == "special" and not (isinstance(value, int) and 0 <= value < 1024):
            raise BadRequest("special must be a GLUT key code")
        if kind in ("mouse", "motion", "passive"):
            _numbers(value, 4 if kind == "mouse" else 2, kind)
        with self.lock:
            self.pending.append(message)


def make_handler(app):
    class Handler(BaseHTTPRequestHandler):
        server_version = "softgl-view"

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

        def do_GET(self):
            try:
                self._get()
            except CLOSED as e:
                log_closed(self.client_address, f"GET {self.path}", e)
                self.close_connection = True

        def do_POST(self):
            try:
                self._post()
            except CLOSED as e:
                log_closed(self.client_address, f"POST {self.path}", e)
                self.close_connection = True

        def _get(self):
            url = urlparse(self.path)
            try:
                if url.path == "/":
                    page = resources.files("softgl.viewer").joinpath(PAGE).read_text()
                    self._send(200, page.replace("{{title}}", app.title), "text/html; charset=utf-8")
                elif url.path == "/frame.png":
                    png, ms = app.frame(parse_qs(url.query))
                    self._send(200, png, "image/png", {"X-Frame-Ms": f"{ms:.1f}"})
                elif url.path == "/params.json":
                    self._send(200, app.params())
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

        def _post(self):
            if urlparse(self.path).path != "/input":
                return self._fail(404, f"no such endpoint: {self.path}")
            try:
                length = int(self.headers.get("Content-Length", "0"))
            except ValueError:
                return self._fail(400, "bad Content-Length")
            if length > MAX_BODY:
                return self._fail(413, f"a message may be at most {MAX_BODY} bytes")
            try:
                message = json.loads(self.rfile.read(length) or b"null")
            except (json.JSONDecodeError, UnicodeDecodeError) as e:
                return self._fail(400, f"not JSON: {e}")
            if not isinstance(message, dict):
                return self._fail(400, "a message must be a JSON object")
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
    """The HTTP server, one thread a request; a client closing its connection while its
    request is read or answered is logged in one line (:func:`log_closed`)."""

    daemon_threads = True

    def handle_error(self, request, client_address):
        error = sys.exc_info()[1]
        if isinstance(error, CLOSED):
            log_closed(client_address, "a request", error)
        else:
            super().handle_error(request, client_address)


def start(app, host="127.0.0.1", port=0):
    """Serve ``app`` in a background thread; returns the server (``server.server_address``)."""
    server = Server((host, port), make_handler(app))
    threading.Thread(target=server.serve_forever, daemon=True).start()
    return server


def serve(app, host="127.0.0.1", port=8765, open_browser=True):
    """Serve ``app`` until interrupted, printing the page's address."""
    server = Server((host, port), make_handler(app))
    url = f"http://{server.server_address[0]}:{server.server_address[1]}/"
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
    import os
    serve(GlutApp(window), port=int(os.environ.get("SOFTGL_VIEW_PORT", "8765")),
          open_browser=os.environ.get("SOFTGL_VIEW_BROWSER", "1") != "0")
