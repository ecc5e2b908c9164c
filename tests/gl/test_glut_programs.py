"""PyOpenGL GLUT programs written the way tutorials write them (tests/gl/glut_corpus), run
unchanged on freeglut (Mesa llvmpipe, Xvfb; tests/gl/freeglut_program.py) and on softgl
with only their imports swapped, offscreen; every frame compared."""
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import softgl.glut_window as glut_window

from ..conftest import assert_images_match

HERE = Path(__file__).resolve().parent
CORPUS = sorted((HERE / "glut_corpus").glob("*.py"))
FRAMES = 3
SWAP = {"from OpenGL.GL import *": "from softgl.gl import *", "from OpenGL.GLU import *": "from softgl.glu import *",
        "from OpenGL.GLUT import *": "from softgl.glut import *"}


def freeglut_frames(program, tmp_path):
    if shutil.which("xvfb-run") is None:
        pytest.fail("the freeglut reference needs an X server: install Debian's xvfb and xauth")
    out = tmp_path / "frames.npz"
    env = dict(os.environ, LIBGL_ALWAYS_SOFTWARE="1", PYOPENGL_PLATFORM="glx")
    cmd = ["xvfb-run", "-a", "-s", "-screen 0 640x480x24", sys.executable, str(HERE / "freeglut_program.py"),
           str(program), str(out), str(FRAMES)]
    run = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=300)
    if run.returncode != 0 or not out.exists() or "Traceback" in run.stderr:
        pytest.fail(f"{program.name} failed on freeglut:\n{run.stdout[-2000:]}\n{run.stderr[-2000:]}")
    data = np.load(out)
    assert "llvmpipe" in str(data["renderer"])
    return [data[f"frame{k}"] for k in range(len(data.files) - 1)]


def softgl_frames(program, monkeypatch):
    source = program.read_text()
    for theirs, ours in SWAP.items():
        assert theirs in source
        source = source.replace(theirs, ours)
    monkeypatch.setenv("SOFTGL_GLUT", "offscreen")
    monkeypatch.setenv("SOFTGL_GLUT_OUT", "none")
    monkeypatch.setenv("SOFTGL_GLUT_FRAMES", str(FRAMES))
    monkeypatch.setenv("SOFTGL_GLUT_EVENTS", "[]")
    exec(compile(source, str(program), "exec"), {"__name__": "__main__"})
    return glut_window.window.frames


@pytest.mark.parametrize("program", CORPUS, ids=[p.stem for p in CORPUS])
def test_glut_program_matches_freeglut(program, tmp_path, monkeypatch):
    ref = freeglut_frames(program, tmp_path)
    ours = softgl_frames(program, monkeypatch)
    assert len(ours) == len(ref) >= 1
    for k, (a, b) in enumerate(zip(ref, ours)):
        assert len(np.unique(a[..., :3].reshape(-1, 3), axis=0)) > 1, "the reference frame is blank"
        assert_images_match(f"glut_{program.stem}_{k}", a, b)
