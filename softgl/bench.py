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


def _lit_scene_setup(gl, top, eye_distance, near=1.5, far=20.0, clear=(0.0, 0.0, 0.0)):
    """The setup the scenes share: clear, depth test, a frustum, one light."""
    gl.glClearColor(*clear, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-0.8, 0.8, -top, top, near, far)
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


class Mesh4MScene(MeshScene):
    """The mesh scene with 4M triangles (for the triangle-count scaling ratio)."""
    name = "mesh_4m"

    def __init__(self):
        self.pos, self.nrm, self.idx = _torus_mesh(2 * NU, 2 * NV)
        self.triangles = len(self.idx) // 3


class Mesh4KScene(MeshScene):
    """The mesh scene at 3840x2160 (for the resolution scaling ratio)."""
    name = "mesh_1m_4k"
    WIDTH, HEIGHT = 3840, 2160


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
        _lit_scene_setup(gl, 0.45, 0.0, near=1.0, far=100.0, clear=(0.5, 0.6, 0.7))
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
SCALING = {s.name: s for s in (Mesh4MScene, Mesh4KScene)}
STAGE_COLUMNS = ("vertex", "clipping", "binning", "raster", "api")


class FileScene:
    """A GL program file (``WIDTH``, ``HEIGHT``, ``draw(gl)``), as in ``../shared/conformance/bench``."""

    def __init__(self, path):
        import importlib.util
        spec = importlib.util.spec_from_file_location("_softgl_bench_scene", path)
        if spec is None:
            raise ValueError(f"{path}: not a Python file")
        module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
        for attr in ("WIDTH", "HEIGHT", "draw"):
            if not hasattr(module, attr):
                raise ValueError(f"{path}: a scene file needs WIDTH, HEIGHT and draw(gl); {attr} is missing")
        self.WIDTH, self.HEIGHT, self.draw = int(module.WIDTH), int(module.HEIGHT), module.draw
        self.triangles = None


def _scene(name):
    """A built-in scene by name, else the GL program file ``name``."""
    built_in = SCENES.get(name) or SCALING.get(name)
    return built_in() if built_in else FileScene(name)


def _peak_rss_mb():
    import resource
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def run_one(backend, scene_name, frames):
    """Time one scene in this process; returns a dict (seconds per frame, per-stage seconds of
    the steady frame, peak memory)."""
    if frames < 1:
        raise ValueError(f"run_one needs at least one frame, got {frames}")
    t_import = time.perf_counter()
    if backend == "mesa":
        os.environ["PYOPENGL_PLATFORM"] = "osmesa"
        import ctypes
        from OpenGL import GL as gl, osmesa
        profile = None
    else:
        from . import gl, get_num_threads
        from .core import profile
    t_imported = time.perf_counter()
    scene = _scene(scene_name)
    t_scene = time.perf_counter()
    w, h = scene.WIDTH, scene.HEIGHT
    if backend == "mesa":
        ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 8, 0, None)
        buf = (ctypes.c_ubyte * (w * h * 4))()
        if not osmesa.OSMesaMakeCurrent(ctx, buf, gl.GL_UNSIGNED_BYTE, w, h):
            raise RuntimeError("OSMesaMakeCurrent failed")
    else:
        gl.create_context(w, h)
    gl.glViewport(0, 0, w, h)
    times, stages = [], []
    for _ in range(frames):
        if profile:
            profile.reset()
        t = time.perf_counter()
        scene.draw(gl)
        gl.glFinish()
        times.append(time.perf_counter() - t)
        if profile:
            st = profile.totals()
            counted = profile.triangles()
            st["api"] = times[-1] - sum(st.values())
            stages.append(st)
        if len(times) == 1:
            first_done = time.perf_counter()
    gl.glReadPixels(0, 0, 1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    steady = min(range(1, len(times)), key=times.__getitem__) if len(times) > 1 else 0
    # (softgl's thread count is read only in its own process: importing Numba would add to Mesa's memory)
    return {"frames": times, "first_s": times[0], "steady_s": times[steady],
            # building the scene's arrays is the benchmark's work, not the renderer's
            "import_to_first_frame_s": first_done - t_import - (t_scene - t_imported),
            "stages_s": stages[steady] if stages else None, "peak_rss_mb": _peak_rss_mb(),
            "triangles": scene.triangles or (counted if profile else None),
            "threads": get_num_threads() if profile else None, "width": w, "height": h}


def _die_with_parent():
    """In a timed scene's process: end it (SIGTERM) when ``softgl bench`` ends, so a bench
    interrupted by a signal leaves no scene running on (Linux's PR_SET_PDEATHSIG)."""
    import ctypes
    import signal
    try:
        ctypes.CDLL(None, use_errno=True).prctl(1, int(signal.SIGTERM))     # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass


def _subprocess(backend, scene, frames, threads):
    cmd = [sys.executable, "-m", "softgl.bench", backend, scene, str(frames)]
    env = dict(os.environ)
    if threads:
        env["NUMBA_NUM_THREADS"] = str(threads)
        env["LP_NUM_THREADS"] = str(threads)    # llvmpipe's rasterizer threads
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=1800, env=env, preexec_fn=_die_with_parent)
    if r.returncode != 0:
        return {"error": (r.stderr.strip().splitlines() or ["failed"])[-1]}
    return json.loads(r.stdout.strip().splitlines()[-1])


def machine():
    """A line naming this machine: CPU model, cores, and the Mesa version when present."""
    import platform
    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return f"{cpu}, {os.cpu_count()} cores, Python {platform.python_version()}"


def _fmt(v, spec, width):
    return f"{v:{width}{spec}}" if v is not None else f"{'-':>{width}s}"


def table(rows):
    """The results as a text table (times in ms)."""
    nw = max([5] + [len(r["scene"]) for r in rows])
    hdr = (f"{'scene':{nw}s} {'softgl':>8s} {'Mesa':>8s} {'ratio':>6s} {'first s':>8s} {'Mesa 1st':>8s} "
           f"{'Mtri/s':>7s} {'MB':>6s} {'Mesa MB':>7s} | " + " ".join(f"{c:>8s}" for c in STAGE_COLUMNS))
    lines = [hdr]
    for r in rows:
        sg, me = r["softgl"], r.get("mesa", {})
        if "error" in sg:
            lines.append(f"{r['scene']:{nw}s} softgl failed: {sg['error']}")
            continue
        ms = me.get("steady_s")
        tri = sg.get("triangles")
        stages = sg.get("stages_s") or {}
        lines.append(
            f"{r['scene']:{nw}s} {1000 * sg['steady_s']:8.1f} {_fmt(ms and 1000 * ms, '.1f', 8)} "
            f"{_fmt(ms and sg['steady_s'] / ms, '.2f', 6)} {sg['import_to_first_frame_s']:8.2f} "
            f"{_fmt(me.get('import_to_first_frame_s'), '.2f', 8)} {_fmt(tri and tri / sg['steady_s'] / 1e6, '.2f', 7)} "
            f"{sg['peak_rss_mb']:6.0f} {_fmt(me.get('peak_rss_mb'), '.0f', 7)} | "
            + " ".join(_fmt(stages.get(c, 0.0) * 1000, '.1f', 8) for c in STAGE_COLUMNS))
        if "error" in me:
            lines.append(f"{'':{nw}s} Mesa failed: {me['error']}")
    return "\n".join(lines)


def main(args):
    scenes = list(args.scene or SCENES) + list(args.scene_file or [])
    if args.scaling:
        scenes += list(SCALING)
    for s in args.scene or ():
        if s not in SCENES and s not in SCALING and not os.path.isfile(s):
            raise ValueError(f"unknown scene {s!r}: not a scene file, and the scenes are "
                             f"{', '.join([*SCENES, *SCALING])}")
    for f in args.scene_file or ():
        if not os.path.isfile(f):
            raise ValueError(f"{f}: no such scene file")
    if args.frames < 2:
        raise ValueError("--frames must be at least 2 (the steady frame is the fastest after the first)")
    if args.threads is not None and args.threads < 1:
        raise ValueError("--threads must be at least 1")
    if args.json:
        from .files import refuse_existing
        refuse_existing([args.json], getattr(args, "force", False), "add --force to overwrite it")
        folder = os.path.dirname(os.path.abspath(args.json))
        if not os.path.isdir(folder):
            raise ValueError(f"--json {args.json}: folder {folder} does not exist")
    rows = []
    for s in scenes:
        row = {"scene": os.path.basename(s), "softgl": _subprocess("softgl", s, args.frames, args.threads)}
        if not args.no_mesa:
            row["mesa"] = _subprocess("mesa", s, args.frames, args.threads)
            if row["mesa"].get("triangles") is None:
                row["mesa"]["triangles"] = row["softgl"].get("triangles")
        rows.append(row)
        if not args.quiet:
            print(f"{row['scene']}: done", file=sys.stderr)
    print(f"{machine()}; times in ms; steady = fastest of frames 2..{args.frames}; "
          "first s = import to first finished frame")
    print(table(rows))
    if args.json:
        from .files import write_file
        text = json.dumps({"machine": machine(), "frames": args.frames, "rows": rows}, indent=2)
        write_file(args.json, lambda tmp: tmp.write_text(text))
    return 0


if __name__ == "__main__":
    print(json.dumps(run_one(sys.argv[1], sys.argv[2], int(sys.argv[3]))))
