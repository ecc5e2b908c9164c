"""The corpus of PyOpenGL programs in tests/pyopengl/programs and how each is run: its loop
frames and input events, run by ``softgl run --offscreen`` and by real PyOpenGL on Mesa
llvmpipe (pyopengl_reference.py), frame by frame.

    python tests/pyopengl/corpus.py [NAME ...]     # print each program's agreement
"""
import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
if __package__:
    from .. import pixel_agreement
else:                           # run as a script
    sys.path.insert(0, str(HERE.parent))
    import pixel_agreement
PROGRAMS = HERE / "programs"
REPO = HERE.parent.parent

# name: (loop frames, events, expected exit code)
CORPUS = {
    "nehe02_first_polygons": (3, [], 0),
    "nehe05_solid_objects": (4, [], 0),
    "nehe07_lighting_keys": (6, [{"frame": 1, "special": 100}, {"frame": 2, "key": "l"},
                                 {"frame": 3, "special": 101}, {"frame": 4, "key": "L"}], 0),
    "redbook_light": (1, [], 0),
    "redbook_varray": (3, [{"frame": 1, "mouse": [0, 0, 10, 10]}, {"frame": 2, "mouse": [0, 1, 10, 10]}], 0),
    "redbook_checker": (1, [], 0),
    "arb_multitexture": (1, [], 0),
    "redbook_teapots": (7, [], 0),
    "readback_feedback": (4, [], 0),
    "glerror_handling": (3, [{"frame": 1, "key": "x"}, {"frame": 2, "key": "q"}], 3),
    "unchecked_errors": (1, [], 0),
    "numpy_arrays": (1, [], 0),
    "nehe11_wave_edge": (1, [], 0),
    "glut_shapes_fog": (5, [{"frame": 1, "key": "s"}, {"frame": 2, "key": "f"}, {"frame": 3, "key": "w"},
                            {"frame": 4, "key": "\x1b"}], 0),
    "shader_tutorial": (3, [], 0),
    "glsl_toon_teapot": (3, [{"frame": 1, "special": 102}, {"frame": 2, "special": 100}], 0),
}


def _env():
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(REPO)] + [p for p in env.get("PYTHONPATH", "").split(os.pathsep) if p])
    return env


def run_softgl(name, out):
    """``softgl run --offscreen`` of program ``name`` into folder ``out``: (frames (N, H, W, 4), exit code, stderr)."""
    from PIL import Image
    frames, events, _ = CORPUS[name]
    p = subprocess.run([sys.executable, "-m", "softgl", "run", "--offscreen", "--frames", str(frames),
                        "--events", json.dumps(events), "--out", str(out), str(PROGRAMS / f"{name}.py")],
                       capture_output=True, text=True, env=_env(), timeout=600)
    images = [np.array(Image.open(f)) for f in sorted(Path(out).glob("frame*.png"))]
    return images, p.returncode, p.stderr


def run_mesa(name, out):
    """The program on PyOpenGL + freeglut + Mesa llvmpipe under Xvfb: (frames, exit code, stderr, renderer)."""
    frames, events, _ = CORPUS[name]
    env = _env()
    env["LIBGL_ALWAYS_SOFTWARE"] = "1"
    env.pop("PYOPENGL_PLATFORM", None)
    npz = Path(out).with_suffix(".npz")
    p = subprocess.run(["xvfb-run", "-a", sys.executable, str(HERE / "pyopengl_reference.py"), str(npz), str(frames),
                        json.dumps(events), str(PROGRAMS / f"{name}.py")],
                       capture_output=True, text=True, env=env, timeout=600)
    if not npz.exists():
        return [], p.returncode, p.stderr, None
    data = np.load(npz)
    return list(data["frames"]), int(data["code"]), p.stderr, str(data["renderer"])


def agreement(expected, actual, tol=2):
    """The share of the pixels either frame draws (on the reference's corner colour) within
    ``tol`` in every RGB channel, and the largest difference (tests/pixel_agreement.py)."""
    a = pixel_agreement.agreement(expected, actual, tol)
    return a.share, a.max_difference


def main(names):
    import tempfile
    for name in names or CORPUS:
        with tempfile.TemporaryDirectory() as tmp:
            ours, code, err = run_softgl(name, Path(tmp) / "softgl")
            ref, ref_code, ref_err, renderer = run_mesa(name, Path(tmp) / "mesa")
        shares = [agreement(a, b) for a, b in zip(ref, ours)] if len(ref) == len(ours) else []
        worst = min(shares, default=(0.0, 0))
        print(f"{name:24s} frames softgl {len(ours)} mesa {len(ref)}  exit {code}/{ref_code}  "
              f"worst {worst[0]:.4%} (max {worst[1]})", flush=True)
        if code != CORPUS[name][2] or ref_code != CORPUS[name][2] or not shares:
            print("  softgl:", err[-800:], "\n  mesa:", ref_err[-800:])


if __name__ == "__main__":
    main(sys.argv[1:])
