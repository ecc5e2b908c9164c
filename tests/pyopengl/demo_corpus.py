"""The PyOpenGL-Demo 3.1.1 corpus (PyPI ``PyOpenGL-Demo``, BSD; installed as the
``OpenGL_Demo`` package): its GLUT programs, by other authors, run unchanged by
``softgl run --offscreen`` and by real PyOpenGL + freeglut on Mesa llvmpipe
(pyopengl_reference.py), frame by frame, each from its own folder (they load their
textures by relative path).

    python tests/pyopengl/demo_corpus.py [PROGRAM ...]   # print each program's agreement
"""
import importlib.util
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
if __package__:
    from .. import pixel_agreement
else:                           # run as a script
    sys.path.insert(0, str(HERE.parent))
    import pixel_agreement
REPO = HERE.parent.parent

# program (path inside OpenGL_Demo): (loop frames, events[, command-line arguments])
DEMOS = {
    "GLUT/gears.py": (3, []),
    "GLUT/shader_test.py": (3, []),
    "GLUT/glutplane.py": (3, []),
    "GLUT/gluttimerfunc_testCase.py": (3, []),
    "GLUT/molehill.py": (2, []),
    "GLUT/tom/arraytest.py": (2, []),
    "GLUT/tom/checker.py": (2, []),
    "GLUT/tom/cone.py": (2, []),
    "GLUT/tom/conechecker.py": (2, []),
    "GLUT/tom/conesave.py": (2, []),
    "GLUT/tom/lorentz.py": (2, []),
    "GLUT/tom/text.py": (2, []),
    "NeHe/lesson1.py": (2, []),
    "NeHe/lesson2.py": (2, []),
    "NeHe/lesson3.py": (2, []),
    "NeHe/lesson4.py": (3, []),
    "NeHe/lesson5.py": (3, []),
    "NeHe/lesson6.py": (3, []),
    "NeHe/lesson6-multi.py": (3, []),
    "NeHe/lesson11.py": (3, []),
    "NeHe/lesson12.py": (3, []),
    "NeHe/lesson16.py": (3, []),
    "NeHe/lesson18.py": (3, []),
    "NeHe/lesson19.py": (3, []),
    "NeHe/lesson23.py": (3, []),
    "NeHe/lesson26.py": (3, []),
    "NeHe/lesson41.py": (3, []),
    "NeHe/lesson42.py": (3, []),
    "NeHe/lesson43/lesson43.py": (2, []),
    "NeHe/lesson44/lesson44.py": (2, []),
    "NeHe/lesson45.py": (2, []),
    "NeHe/lesson48/NeHeGL.py": (3, [{"frame": 1, "mouse": [0, 0, 100, 100]},
                                    {"frame": 2, "motion": [140, 120]}]),
    "da/dots.py": (2, []),
    "proesch/bezier/bezier.py": (2, []),
    "proesch/colorCube/colorCube.py": (2, []),
    "proesch/interactionMatrix/interactionPot.py": (3, [{"frame": 1, "mouse": [0, 0, 100, 100]},
                                                       {"frame": 2, "motion": [140, 120]}]),
    "proesch/nurbs/nurbs.py": (2, []),
    "proesch/nurbsCurve/nurbsCircle.py": (2, []),
    "proesch/nurbsCurve/nurbsCurve.py": (2, []),
    "proesch/simple/simpleAnimation.py": (3, []),
    "proesch/simple/simpleInteraction.py": (3, [{"frame": 1, "mouse": [0, 0, 100, 100]},
                                                {"frame": 2, "motion": [140, 120]}]),
    "proesch/simple/simpleQuad.py": (1, []),
    "proesch/simpleTexture/texturedQuad.py": (2, []),
    "proesch/shaderProg/textureShader.py": (3, []),
    "proesch/shaderProg/torusShader.py": (3, []),
    "proesch/stereo/stereoDemo.py": (2, [], ["ANAGLYPH"]),
    "redbook/cube.py": (1, []),
    "redbook/double.py": (3, [{"frame": 1, "mouse": [0, 0, 10, 10]}]),
    "redbook/drawf.py": (1, []),
    "redbook/fog.py": (2, [{"frame": 1, "key": "f"}]),
    "redbook/hello.py": (1, []),
    "redbook/lines.py": (1, []),
    "redbook/movelight.py": (2, [{"frame": 1, "mouse": [0, 0, 10, 10]}]),
    "redbook/scene.py": (1, []),
    "redbook/smooth.py": (1, []),
    "redbook/teapots.py": (1, []),
}

# program: why it is left out
LEFT_OUT = {
    "proesch/shaderProg/shaderProg.py": "a module (the shader programs' helper class), not a program",
    "GLE/maintest.py": "GLE (libgle's tubing and extrusion), which softgl does not offer",
    "GLE/cone.py": "GLE, drawn in a Togl/Tk window",
    "GLE/helix.py": "GLE, drawn in a Togl/Tk window",
    "GLE/texas.py": "GLE, drawn in a Togl/Tk window",
    "dek/texturesurf.py": "a Togl/Tk window (OpenGL.Tk)",
    "dek/tile.py": "a Togl/Tk window (OpenGL.Tk)",
    "dek/MandelImage.py": "a Tk window, no GL",
    "dek/PILNumeric.py": "Python 2 syntax; a module, no window",
    "dek/OglSurface/OglFrame.py": "Python 2 syntax; a Togl/Tk window",
    "tom/*.py": "Togl/Tk windows (OpenGL.Tk)",
    "dek/OglSurface/triangle.py": "Python 2 syntax; a Togl/Tk window",
    "NeHe/lesson13.py": "Windows only (WGL bitmap fonts): exits 0 at once elsewhere, before opening a window",
}

# programs whose frames are (nearly) one flat colour on Mesa (NeHe lesson 1 only clears its
# window; GLUT/tom/text.py's text hardly shows on llvmpipe): every pixel of softgl's must be
# within 2/255 of Mesa's
BLANK = {"NeHe/lesson1.py", "GLUT/tom/text.py"}

# programs of DEMOS that do not yet agree (run by the driver, not by test_demo_corpus): why
NOT_PASSING = {
    "NeHe/lesson42.py": "fails on the reference too: numpy 2 has no ndarray.tostring",
    "NeHe/lesson43/lesson43.py": "fails on the reference too: PIL's raqm_layout() fails on Test.ttf",
}


# each side run with deterministic.install() first (the same random numbers and clock)
_DETERMINISTIC = f"import sys; sys.path.insert(0, {str(HERE)!r}); import deterministic; deterministic.install(); "
SOFTGL_CLI = _DETERMINISTIC + "from softgl.cli import main; sys.exit(main())"
REFERENCE = _DETERMINISTIC + "import runpy; sys.argv = sys.argv[1:]; runpy.run_path(sys.argv[0], run_name='__main__')"


def demo_root():
    """The folder of the installed ``OpenGL_Demo`` package (pip's PyOpenGL-Demo)."""
    spec = importlib.util.find_spec("OpenGL_Demo")
    if spec is None or not spec.submodule_search_locations:
        raise RuntimeError("PyOpenGL-Demo is not installed: pip install PyOpenGL-Demo==3.1.1")
    return Path(list(spec.submodule_search_locations)[0])


def _env():
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(REPO)] + [p for p in env.get("PYTHONPATH", "").split(os.pathsep) if p])
    return env


def _run(command, timeout, **kwargs):
    """subprocess.run's result, or None when the command ran past ``timeout`` seconds."""
    try:
        return subprocess.run(command, capture_output=True, text=True, timeout=timeout, stdin=subprocess.DEVNULL,
                              **kwargs)
    except subprocess.TimeoutExpired:
        return None


def run_softgl(program, out, frames, events, timeout=600, args=()):
    """``softgl run --offscreen`` of ``program`` (a path), from its folder: (frames, exit code, stderr)."""
    from PIL import Image
    program = Path(program)
    p = _run([sys.executable, "-c", SOFTGL_CLI, "run", "--offscreen", "--frames", str(frames),
              "--events", json.dumps(events), "--out", str(Path(out).resolve()), str(program), *args],
             timeout, env=_env(), cwd=program.parent)
    if p is None:
        return [], "timeout", f"ran past {timeout} s"
    images = [np.array(Image.open(f)) for f in sorted(Path(out).glob("frame*.png"))]
    return images, p.returncode, p.stderr


def run_mesa(program, out, frames, events, timeout=600, args=()):
    """``program`` on PyOpenGL + freeglut + Mesa llvmpipe under Xvfb, from its folder:
    (frames, exit code, stderr, renderer)."""
    program = Path(program)
    env = _env()
    env["LIBGL_ALWAYS_SOFTWARE"] = "1"
    env.pop("PYOPENGL_PLATFORM", None)
    npz = Path(out).resolve().with_suffix(".npz")
    p = _run(["xvfb-run", "-a", sys.executable, "-c", REFERENCE, str(HERE / "pyopengl_reference.py"), str(npz),
              str(frames), json.dumps(events), str(program), *args], timeout, env=env, cwd=program.parent)
    if p is None:
        return [], "timeout", f"ran past {timeout} s", None
    if not npz.exists():
        return [], p.returncode, p.stderr, None
    data = np.load(npz)
    return list(data["frames"]), int(data["code"]), p.stderr, str(data["renderer"])


def frame_agreement(expected, actual):
    """The share of the pixels either frame draws (on the reference's corner colour) within
    2/255 in every RGB channel, and the largest difference (tests/pixel_agreement.py); a
    frame of another shape agrees nowhere. The share is 0.0 for two frames that draw
    nothing (BLANK programs are judged by the largest difference alone)."""
    if expected.shape != actual.shape:
        return 0.0, 255
    a = pixel_agreement.agreement(expected, actual)
    return a.share, a.max_difference


def compare(program, timeout=600):
    """Run ``program`` (a key of DEMOS) on both sides: a dict of the outcome."""
    frames, events, *args = DEMOS[program]
    args = args[0] if args else []
    path = demo_root() / program
    with tempfile.TemporaryDirectory() as tmp:
        ours, code, err = run_softgl(path, Path(tmp) / "softgl", frames, events, timeout, args)
        ref, ref_code, ref_err, renderer = run_mesa(path, Path(tmp) / "mesa", frames, events, timeout, args)
    shares = [frame_agreement(a, b) for a, b in zip(ref, ours)] if len(ref) == len(ours) else []
    return dict(program=program, frames=(len(ours), len(ref)), codes=(code, ref_code),
                worst=min(shares, default=None), shares=shares, err=err, ref_err=ref_err, ours=ours, ref=ref,
                renderer=renderer)


def main(names):
    for name in names or DEMOS:
        r = compare(name, timeout=float(os.environ.get("DEMO_TIMEOUT", 600)))
        worst = r["worst"]
        text = f"{worst[0]:.4%} (max {worst[1]})" if worst else "-"
        print(f"{name:46s} frames {r['frames'][0]}/{r['frames'][1]}  exit {r['codes'][0]}/{r['codes'][1]}  "
              f"worst {text}", flush=True)
        if r["codes"] != (0, 0) or not worst or worst[0] < 0.995:
            print("  softgl:", r["err"].strip()[-600:].replace("\n", "\n    "))
            print("  mesa:", r["ref_err"].strip()[-400:].replace("\n", "\n    "), flush=True)


if __name__ == "__main__":
    main(sys.argv[1:])
