"""The viewer under load on 127.0.0.1: N clients for S seconds, and a thumbnail behind a large frame.

Each client keeps one HTTP/1.1 connection and loops over a frame (160x120), an orbit, and the
parameters; every request must be answered. The figures are latency percentiles and the
requests left unanswered. Then the latency of a 32x32 frame while a 1920x1920 frame renders,
against a reference in the same run: the same server with every frame behind one lock (how the
viewer rendered before issue 14).

    python benchmarks/viewer_load.py [--clients 50] [--seconds 20]

Only 127.0.0.1 is contacted; the run is bounded by --clients and --seconds.
"""
import argparse
import http.client
import json
import statistics
import threading
import time

import softgl
from softgl.gallery.models import data_path
from softgl.viewer.server import SceneApp, start
from softgl.viewer.session import Session


class OneLockApp(SceneApp):
    """The reference: every frame and input behind one lock, as before."""

    def __init__(self, session):
        super().__init__(session)
        self.one = threading.Lock()

    def frame(self, query):
        with self.one:
            return super().frame(query)

    def input(self, message):
        with self.one:
            return super().input(message)


def serve(cls):
    session = Session(softgl.load(data_path("brick_cube.obj")), source=data_path("brick_cube.obj"),
                      width=160, height=120)
    return start(cls(session))


def client(srv, deadline, out):
    port = srv.server_address[1]
    headers = {"Host": f"127.0.0.1:{port}"}
    post = dict(headers, **{"Content-Type": "application/json", "X-Softgl-Token": srv.token})
    requests = [("GET", "/frame.png?w=160&h=120", None, headers),
                ("POST", "/input", json.dumps({"orbit": [3, 0]}).encode(), post),
                ("GET", "/params.json", None, headers)]
    conn = http.client.HTTPConnection("127.0.0.1", port, timeout=60)
    k = 0
    while time.monotonic() < deadline:
        method, path, body, h = requests[k % len(requests)]
        k += 1
        t = time.perf_counter()
        try:
            conn.request(method, path, body=body, headers=h)
            r = conn.getresponse()
            r.read()
            out.append((1e3 * (time.perf_counter() - t), r.status, method))
        except (OSError, http.client.HTTPException) as e:
            out.append((1e3 * (time.perf_counter() - t), type(e).__name__, method))
            conn.close()
            conn = http.client.HTTPConnection("127.0.0.1", port, timeout=60)
    conn.close()


def load(clients, seconds):
    srv = serve(SceneApp)
    out = []
    deadline = time.monotonic() + seconds
    threads = [threading.Thread(target=client, args=(srv, deadline, out)) for _ in range(clients)]
    t = time.perf_counter()
    for th in threads:
        th.start()
    for th in threads:
        th.join(seconds + 120)
    wall = time.perf_counter() - t
    hung = sum(th.is_alive() for th in threads)
    srv.shutdown()
    srv.server_close()
    ms = sorted(m for m, _, _ in out)
    bad = [s for _, s, _ in out if s != 200]
    q = statistics.quantiles(ms, n=100)
    print(f"load: {clients} clients, {seconds:g} s ({wall:.1f} s wall): {len(out)} requests, "
          f"{len(bad)} not 200 {sorted(set(map(str, bad)))}, {hung} clients still waiting; "
          f"latency p50 {q[49]:.0f} ms, p99 {q[98]:.0f} ms, max {ms[-1]:.0f} ms")
    for kind in ("GET", "POST"):
        q = statistics.quantiles([m for m, _, k in out if k == kind], n=100)
        print(f"  {kind}: p50 {q[49]:.0f} ms, p99 {q[98]:.0f} ms")


def small_behind_large(cls, repeats=3):
    srv = serve(cls)
    port = srv.server_address[1]

    def get(path):
        conn = http.client.HTTPConnection("127.0.0.1", port, timeout=60)
        conn.request("GET", path, headers={"Host": f"127.0.0.1:{port}"})
        conn.getresponse().read()
        conn.close()

    get("/frame.png?w=1920&h=1920")                                     # warm
    lat = []
    for _ in range(repeats):
        big = threading.Thread(target=get, args=("/frame.png?w=1920&h=1920",))
        big.start()
        time.sleep(0.02)
        t = time.perf_counter()
        get("/frame.png?w=32&h=32")
        lat.append(1e3 * (time.perf_counter() - t))
        big.join()
    srv.shutdown()
    srv.server_close()
    return statistics.median(lat)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--clients", type=int, default=50)
    ap.add_argument("--seconds", type=float, default=20)
    args = ap.parse_args()
    if not (1 <= args.clients <= 200 and 0 < args.seconds <= 120):
        ap.error("--clients 1 to 200, --seconds up to 120")
    load(args.clients, args.seconds)
    new, old = small_behind_large(SceneApp), small_behind_large(OneLockApp)
    print(f"32x32 frame while a 1920x1920 renders: {new:.0f} ms (one lock for all frames: {old:.0f} ms, "
          f"{old / max(new, 1e-3):.1f}x)")


if __name__ == "__main__":
    main()
