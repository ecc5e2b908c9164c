"""Benchmark scenes, timed on softgl and on Mesa llvmpipe (PyOpenGL + OSMesa) in the same run.

Each scene is a GL program (``WIDTH``, ``HEIGHT``, ``draw(gl)``). Every backend runs
in its own process, because PyOpenGL's platform is fixed when it is imported. The
steady time is the fastest frame after the first; the first frame of a fresh
process includes loading (or compiling) the kernels.
"""
import json
import os
import subprocess
import sys
import time

import numpy as np

NU, NV = 1000, 500   # 2 * NU * NV = 1,000,000 triangles


def _torus_mesh(nu=NU, nv=NV, R=1.0, r=0.35):
    u, v = np.meshgrid(np.linspace(0, 2 * np.pi, nu + 1, dtype=np.float32),
                       np.linspace(0, 2 * np.pi, nv + 1, dtype=np.float32), indexing="ij")
    rr = r * (1 + 0.15 * np.sin(7 * u))
    pos = np.stack([(R + rr * np.cos(v)) * np.cos(u), rr * np.sin(v), (R + rr * np.cos(v)) * np.sin(u)], -1)
    nrm = np.stack([np.cos(v) * np.cos(u), np.sin(v), np.cos(v) * np.sin(u)], -1)
    i, j = np.meshgrid(np.arange(nu), np.arange(nv), indexing="ij")
    a = i * (nv + 1) + j
    b, d = a + (nv + 1), a + 1
    idx = np.stack([a, b + 1, b, a, d, b + 1], -1).reshape(-1).astype(np.uint32)
    return np.ascontiguousarray(pos.reshape(-1, 3)), np.ascontiguousarray(nrm.reshape(-1, 3)), idx


def _lit_scene_setup(gl, top, eye_distance):
    """The setup both scenes share: clear, depth test, a frustum, one light."""
    gl.glClearColor(0, 0, 0, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-0.8, 0.8, -top, top, 1.5, 20)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0, 0, -eye_distance)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)


class MeshScene:
    """1M lit, smooth triangles from vertex arrays at 1920x1080 (one light, specular)."""
    name = "mesh_1m"
    WIDTH, HEIGHT = 1920, 1080

    def __init__(self):
        self.pos, self.nrm, self.idx = _torus_mesh()
        self.triangles = len(self.idx) // 3

    def draw(self, gl):
        _lit_scene_setup(gl, 0.45, 3.2)
        gl.glRotatef(50, 1, 0, 0)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (1, 1, 1, 1))
        gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 32)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, self.pos)
        gl.glNormalPointer(gl.GL_FLOAT, 0, self.nrm)
        gl.glDrawElements(gl.GL_TRIANGLES, len(self.idx), gl.GL_UNSIGNED_INT, self.idx)


class ImmediateScene:
    """A lit sphere from ~200k glNormal3f/glVertex3f calls (course-style immediate mode) at 640x480."""
    name = "immediate_200k"
    WIDTH, HEIGHT = 640, 480
    STACKS, SLICES = 200, 250

    def __init__(self):
        import math
        self.ring = [(math.cos(2 * math.pi * j / self.SLICES), math.sin(2 * math.pi * j / self.SLICES))
                     for j in range(self.SLICES + 1)]
        self.triangles = 2 * self.STACKS * self.SLICES

    def draw(self, gl):
        import math
        _lit_scene_setup(gl, 0.6, 4.0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 1.0, 2.0, 0.0))
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (1, 1, 1, 1))
        gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 20)
        n = self.STACKS
        for i in range(n):
            s0, c0 = math.sin(math.pi * i / n), math.cos(math.pi * i / n)
            s1, c1 = math.sin(math.pi * (i + 1) / n), math.cos(math.pi * (i + 1) / n)
            gl.glBegin(gl.GL_TRIANGLE_STRIP)
            for cx, sx in self.ring:
                gl.glNormal3f(s0 * cx, c0, s0 * sx)
                gl.glVertex3f(1.4 * s0 * cx, 1.4 * c0, 1.4 * s0 * sx)
                gl.glNormal3f(s1 * cx, c1, s1 * sx)
                gl.glVertex3f(1.4 * s1 * cx, 1.4 * c1, 1.4 * s1 * sx)
            gl.glEnd()


class TexturedScene:
    """A rolling 200k-triangle terrain at 1920x1080: one light, a trilinear-mipmapped texture
    (MODULATE, levels uploaded every frame as a program would) and EXP fog."""
    name = "textured_fog_200k"
    WIDTH, HEIGHT = 1920, 1080
    N = 316

    def __init__(self):
        n = self.N
        x, z = np.meshgrid(np.linspace(-20, 20, n + 1), np.linspace(-1, -60, n + 1), indexing="ij")
        y = 0.6 * np.sin(0.5 * x) * np.cos(0.4 * z) - 1.5
        slope_x, slope_z = 0.3 * np.cos(0.5 * x) * np.cos(0.4 * z), -0.24 * np.sin(0.5 * x) * np.sin(0.4 * z)
        nrm = np.stack([-slope_x, np.ones_like(x), -slope_z], -1)
        nrm /= np.linalg.norm(nrm, axis=-1, keepdims=True)
        self.pos = np.ascontiguousarray(np.stack([x, y, z], -1).reshape(-1, 3), np.float32)
        self.nrm = np.ascontiguousarray(nrm.reshape(-1, 3), np.float32)
        self.uv = np.ascontiguousarray(np.stack([x / 2, z / 2], -1).reshape(-1, 2), np.float32)
        i, j = np.meshgrid(np.arange(n), np.arange(n), indexing="ij")
        a = i * (n + 1) + j
        self.idx = np.stack([a, a + n + 1, a + n + 2, a, a + n + 2, a + 1], -1).reshape(-1).astype(np.uint32)
        self.triangles = len(self.idx) // 3
        yy, xx = np.mgrid[0:256, 0:256]
        grey = np.where((xx // 32 + yy // 32) % 2 == 0, 220.0, 60.0)
        img = np.stack([grey, grey * 0.8 + 40, grey * 0.5, np.full_like(grey, 255)], -1)
        self.levels = []
        while True:
            self.levels.append(np.ascontiguousarray(img.round().astype(np.uint8)))
            if img.shape[0] == 1:
                break
            img = img.reshape(img.shape[0] // 2, 2, img.shape[1] // 2, 2, 4).mean(axis=(1, 3))

    def draw(self, gl):
        gl.glClearColor(0.5, 0.6, 0.7, 1)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glFrustum(-0.8, 0.8, -0.45, 0.45, 1, 100)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.3, 1.0, 0.5, 0.0))
        gl.glEnable(gl.GL_FOG)
        gl.glFogi(gl.GL_FOG_MODE, gl.GL_EXP)
        gl.glFogf(gl.GL_FOG_DENSITY, 0.04)
        gl.glFogfv(gl.GL_FOG_COLOR, (0.5, 0.6, 0.7, 1))
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
        for level, img in enumerate(self.levels):
            gl.glTexImage2D(gl.GL_TEXTURE_2D, level, gl.GL_RGBA, img.shape[1], img.shape[0], 0, gl.GL_RGBA,
                            gl.GL_UNSIGNED_BYTE, img)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR_MIPMAP_LINEAR)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_LINEAR)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
        for array in (gl.GL_VERTEX_ARRAY, gl.GL_NORMAL_ARRAY, gl.GL_TEXTURE_COORD_ARRAY):
            gl.glEnableClientState(array)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, self.pos)
        gl.glNormalPointer(gl.GL_FLOAT, 0, self.nrm)
        gl.glTexCoordPointer(2, gl.GL_FLOAT, 0, self.uv)
        gl.glDrawElements(gl.GL_TRIANGLES, len(self.idx), gl.GL_UNSIGNED_INT, self.idx)


SCENES = {s.name: s for s in (MeshScene, ImmediateScene, TexturedScene)}


def _peak_rss_mb():
    import resource
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def run_one(backend, scene_name, frames):
    """Time one scene in this process; returns a dict (seconds per frame, peak memory)."""
    t_import = time.perf_counter()
    scene = SCENES[scene_name]()
    w, h = scene.WIDTH, scene.HEIGHT
    if backend == "mesa":
        os.environ["PYOPENGL_PLATFORM"] = "osmesa"
        import ctypes
        from OpenGL import GL as gl, osmesa
        ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 8, 0, None)
        buf = (ctypes.c_ubyte * (w * h * 4))()
        if not osmesa.OSMesaMakeCurrent(ctx, buf, gl.GL_UNSIGNED_BYTE, w, h):
            raise RuntimeError("OSMesaMakeCurrent failed")
    else:
        t_import = time.perf_counter()
        from . import gl
        gl.create_context(w, h)
    gl.glViewport(0, 0, w, h)
    times = []
    for _ in range(frames):
        t = time.perf_counter()
        scene.draw(gl)
        gl.glFinish()
        times.append(time.perf_counter() - t)
    gl.glReadPixels(0, 0, 1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    return {"frames": times, "first_s": times[0], "steady_s": min(times[1:]) if len(times) > 1 else times[0],
            "import_to_first_frame_s": time.perf_counter() - t_import - sum(times[1:]),
            "peak_rss_mb": _peak_rss_mb(), "triangles": scene.triangles}


def _subprocess(backend, scene, frames):
    cmd = [sys.executable, "-m", "softgl.bench", backend, scene, str(frames)]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=900)
    if r.returncode != 0:
        return {"error": (r.stderr.strip().splitlines() or ["failed"])[-1]}
    return json.loads(r.stdout.strip().splitlines()[-1])


def main(args):
    scenes = args.scene or list(SCENES)
    for s in scenes:
        if s not in SCENES:
            raise ValueError(f"unknown scene {s!r}; scenes are {', '.join(SCENES)}")
    rows = []
    for s in scenes:
        row = {"scene": s, "softgl": _subprocess("softgl", s, args.frames)}
        if not args.no_mesa:
            row["mesa"] = _subprocess("mesa", s, args.frames)
        rows.append(row)
    hdr = f"{'scene':16s} {'softgl ms':>10s} {'Mesa ms':>9s} {'ratio':>6s} {'first s':>8s} {'Mtri/s':>7s} {'peak MB':>8s} {'Mesa MB':>8s}"
    print(hdr)
    for r in rows:
        sg, me = r["softgl"], r.get("mesa", {})
        if "error" in sg:
            print(f"{r['scene']:16s} softgl failed: {sg['error']}")
            continue
        mesa_ms = f"{1000 * me['steady_s']:9.1f}" if "steady_s" in me else f"{'-':>9s}"
        ratio = f"{sg['steady_s'] / me['steady_s']:6.2f}" if "steady_s" in me else f"{'-':>6s}"
        mesa_mb = f"{me['peak_rss_mb']:8.0f}" if "peak_rss_mb" in me else f"{'-':>8s}"
        print(f"{r['scene']:16s} {1000 * sg['steady_s']:10.1f} {mesa_ms} {ratio} {sg['first_s']:8.2f} "
              f"{sg['triangles'] / sg['steady_s'] / 1e6:7.2f} {sg['peak_rss_mb']:8.0f} {mesa_mb}")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(rows, f, indent=2)
    return 0


if __name__ == "__main__":
    print(json.dumps(run_one(sys.argv[1], sys.argv[2], int(sys.argv[3]))))
