"""glutGet, glutDeviceGet, glutLayerGet and the window and menu ids against freeglut itself:
one program asking GLUT for its state at each step (tests/gl/glut_state_programs.py), run
by softgl and by freeglut 3 under Xvfb, answer by answer."""
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from softgl import glut

from . import glut_state_programs

HERE = Path(__file__).resolve().parent

# Where softgl answers differently on purpose:
DIFFERENT = {
    # softgl's framebuffer is always RGBA8 (glGetIntegerv(GL_ALPHA_BITS) is 8); freeglut's
    # visual for GLUT_RGB has no alpha
    "window:GLUT_WINDOW_ALPHA_SIZE": (0, 8), "window:GLUT_WINDOW_BUFFER_SIZE": (24, 32),
    # Xvfb's pointer has 10 buttons; softgl's page has a three-button mouse
    "device:GLUT_NUM_MOUSE_BUTTONS": (10, 3),
    # freeglut destroys a window at its next loop iteration; softgl at once
    "after:GLUT_WINDOW_NUM_CHILDREN": (1, 0),
}


@pytest.fixture(scope="module")
def freeglut_state():
    if shutil.which("xvfb-run") is None:
        pytest.fail("the freeglut reference needs an X server: install Debian's xvfb and xauth")
    env = dict(os.environ, LIBGL_ALWAYS_SOFTWARE="1", PYOPENGL_PLATFORM="glx")
    cmd = ["xvfb-run", "-a", "-s", "-screen 0 640x480x24", sys.executable, str(HERE / "freeglut_reference.py"),
           "--state", "glut_state_programs"]
    run = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=300)
    if run.returncode != 0:
        pytest.fail(f"the freeglut state probe failed:\n{run.stdout[-2000:]}\n{run.stderr[-2000:]}")
    return json.loads(run.stdout.strip().splitlines()[-1])


def test_glut_state_matches_freeglut(freeglut_state):
    ours = glut_state_programs.probe(glut)
    assert set(ours) == set(freeglut_state) and len(ours) == 100
    for key, ref in freeglut_state.items():
        if key in DIFFERENT:
            assert (ref, ours[key]) == DIFFERENT[key], key
        else:
            assert ours[key] == ref, f"{key}: freeglut {ref}, softgl {ours[key]}"
