"""Viewer responsiveness: frames per second of `softgl view` at 640x480 for the gallery's
model and scene files, as the page gets them (render + PNG over HTTP) and the render alone.

    python benchmarks/viewer_fps.py [--frames N]
"""
import argparse
import json
import time
import urllib.request

import softgl
from softgl.gallery.models import data_path
from softgl.viewer.server import SceneApp, start
from softgl.viewer.session import Session

FILES = ("brick_cube.obj", "torus_knot.ply", "gear.stl", "pedestal.gltf", "still_life.toml", "shininess.json")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=10)
    args = ap.parse_args()
    rows = []
    for name in FILES:
        session = Session(softgl.load(data_path(name)), source=data_path(name), width=640, height=480)
        srv = start(SceneApp(session))
        url = f"http://127.0.0.1:{srv.server_address[1]}"
        urllib.request.urlopen(url + "/frame.png").read()            # warm
        render_ms, total = [], []
        for k in range(args.frames):
            body = json.dumps({"orbit": [10, 0]}).encode()
            t = time.perf_counter()
            urllib.request.urlopen(urllib.request.Request(url + "/input", data=body, headers={
                "Content-Type": "application/json", "X-Softgl-Token": srv.token})).read()
            with urllib.request.urlopen(url + "/frame.png") as r:
                r.read()
                render_ms.append(float(r.headers["X-Frame-Ms"]))
            total.append(1e3 * (time.perf_counter() - t))
        srv.shutdown()
        srv.server_close()
        median = sorted(total)[len(total) // 2]
        rows.append({"file": name, "render_ms": sorted(render_ms)[len(render_ms) // 2], "edit_to_frame_ms": median,
                     "fps": 1e3 / median})
        print(f"{name:18s} render {rows[-1]['render_ms']:6.1f} ms  edit-to-frame {median:6.1f} ms  {1e3 / median:5.1f} fps")
    print(json.dumps(rows))


if __name__ == "__main__":
    main()
