"""A GLUT course program, unchanged but for its imports, run offscreen by softgl.glut with
keyboard, special-key and timer callbacks; every frame matches Mesa llvmpipe drawing the
same calls in the same order."""
import numpy as np
import pytest

import softgl.glut_window as glut_window
from softgl import _glut_enums

from ..conftest import assert_images_match

PROGRAM = """
import sys
{imports}

angle = 20.0
lit = True


def cube():
    faces = [((0, 0, 1), [(-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)]),
             ((0, 0, -1), [(1, -1, -1), (-1, -1, -1), (-1, 1, -1), (1, 1, -1)]),
             ((1, 0, 0), [(1, -1, 1), (1, -1, -1), (1, 1, -1), (1, 1, 1)]),
             ((-1, 0, 0), [(-1, -1, -1), (-1, -1, 1), (-1, 1, 1), (-1, 1, -1)]),
             ((0, 1, 0), [(-1, 1, 1), (1, 1, 1), (1, 1, -1), (-1, 1, -1)]),
             ((0, -1, 0), [(-1, -1, -1), (1, -1, -1), (1, -1, 1), (-1, -1, 1)])]
    colours = [(1, 0.2, 0.2), (0.2, 1, 0.2), (0.2, 0.2, 1), (1, 1, 0.2), (0.2, 1, 1), (1, 0.2, 1)]
    glBegin(GL_QUADS)
    for (n, corners), c in zip(faces, colours):
        glColor3f(*c)
        glNormal3f(*n)
        for v in corners:
            glVertex3f(*v)
    glEnd()


def display():
    glClearColor(0.1, 0.1, 0.15, 1.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0, 0, -6)
    glRotatef(25, 1, 0, 0)
    glRotatef(angle, 0, 1, 0)
    if lit:
        glEnable(GL_LIGHTING)
    else:
        glDisable(GL_LIGHTING)
    cube()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-0.5 * w / h, 0.5 * w / h, -0.5, 0.5, 1.0, 20.0)


def keyboard(key, x, y):
    global angle, lit
    if key == b"a":
        angle += 15
    elif key == b"l":
        lit = not lit
    glutPostRedisplay()


def special(key, x, y):
    global angle
    if key == GLUT_KEY_LEFT:
        angle -= 30
        glutPostRedisplay()


def timer(value):
    global angle
    angle += 5
    glutPostRedisplay()
    glutTimerFunc(100, timer, value + 1)


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(96, 72)
    glutCreateWindow(b"spinning cube")
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHT0)
    glEnable(GL_COLOR_MATERIAL)
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE)
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutKeyboardFunc(keyboard)
    glutSpecialFunc(special)
    glutTimerFunc(100, timer, 0)
    glutMainLoop()
"""

EVENTS = [{"frame": 2, "key": "a"}, {"frame": 4, "key": "l"}, {"frame": 5, "special": _glut_enums.GLUT_KEY_LEFT},
          {"frame": 9, "key": "l"}]
FRAMES = 14


def softgl_frames(monkeypatch, out="none"):
    """The program's frames, run offscreen; ``out`` is SOFTGL_GLUT_OUT (None: unset)."""
    monkeypatch.setenv("SOFTGL_GLUT", "offscreen")
    if out is None:
        monkeypatch.delenv("SOFTGL_GLUT_OUT", raising=False)
    else:
        monkeypatch.setenv("SOFTGL_GLUT_OUT", str(out))
    monkeypatch.setenv("SOFTGL_GLUT_FRAMES", str(FRAMES))
    import json
    monkeypatch.setenv("SOFTGL_GLUT_EVENTS", json.dumps(EVENTS))
    ns = {}
    exec(PROGRAM.format(imports="from softgl.gl import *\nfrom softgl.glut import *"), ns)
    ns["main"]()
    return glut_window.window.frames


class MesaWindow(glut_window.Window):
    """The same event loop, drawing through PyOpenGL on an OSMesa context."""

    def __init__(self, mesa):
        super().__init__()
        self.mesa = mesa

    def swap(self):
        GL = self.mesa.GL
        GL.glFinish()
        px = GL.glReadPixels(0, 0, self.width, self.height, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
        self.frames.append(np.frombuffer(bytes(px), np.uint8).reshape(self.height, self.width, 4)[::-1].copy())

    def reshape(self):
        if "reshape" in self.callbacks:
            self.callbacks["reshape"](self.width, self.height)
        self.redisplay = True


def mesa_frames(mesa):
    """Run the program's source with PyOpenGL's GL and a GLUT whose loop is softgl's Window."""
    GL, osmesa, ctypes = mesa.GL, mesa.osmesa, mesa.ctypes
    win = MesaWindow(mesa)
    state = {}

    def glutInitWindowSize(w, h):
        win.width, win.height = w, h

    def glutCreateWindow(title):
        ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 8, 0, None)
        buf = (ctypes.c_ubyte * (win.width * win.height * 4))()
        assert osmesa.OSMesaMakeCurrent(ctx, buf, GL.GL_UNSIGNED_BYTE, win.width, win.height)
        state["ctx"], state["buf"] = ctx, buf
        win.created = True
        return 1

    glut = {name: getattr(_glut_enums, name) for name in dir(_glut_enums) if name.startswith("GLUT")}
    glut.update(
        glutInit=lambda *a: list(a), glutInitDisplayMode=lambda m: None, glutInitWindowSize=glutInitWindowSize,
        glutCreateWindow=glutCreateWindow, glutPostRedisplay=lambda: setattr(win, "redisplay", True),
        glutSwapBuffers=win.swap, glutTimerFunc=win.add_timer,
        glutMainLoop=lambda: glut_window.run(FRAMES, EVENTS, win=win),
        **{f"glut{n}Func": (lambda n: lambda f: win.callbacks.__setitem__(n.lower(), f))(n)
           for n in ("Display", "Reshape", "Keyboard", "Special")})
    ns = dict(glut)
    exec(PROGRAM.format(imports="from OpenGL.GL import *"), ns)
    ns.update(glut)
    try:
        ns["main"]()
    finally:
        if "ctx" in state:
            osmesa.OSMesaDestroyContext(state["ctx"])
    return win.frames


def test_glut_program_frames_match_mesa(mesa, monkeypatch):
    ours = softgl_frames(monkeypatch)
    ref = mesa_frames(mesa)
    # frame 0, each timer tick (100 ms = 6 frames at 60 Hz) and each key event redraw
    assert len(ours) == len(ref) >= 5
    for k, (a, b) in enumerate(zip(ref, ours)):
        assert_images_match(f"glut_frame_{k}", a, b)
    assert np.abs(ours[0].astype(int) - ours[-1].astype(int)).max() > 50          # the cube moved


def test_glut_offscreen_writes_frames(tmp_path, monkeypatch, capsys):
    shown = softgl_frames(monkeypatch, out=tmp_path)
    assert sorted(p.name for p in tmp_path.iterdir()) == [f"frame{i:04d}.png" for i in range(len(shown))]
    err = capsys.readouterr().err
    assert err == f"softgl glut: wrote {len(shown)} frames to {tmp_path}/ (frame0000.png to " \
                  f"frame{len(shown) - 1:04d}.png; {FRAMES} loop frames)\n"


def test_glut_offscreen_default_folder_never_overwrites(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    first = softgl_frames(monkeypatch, out=None)
    n = len(first)
    assert len(list((tmp_path / "glut-frames").glob("frame*.png"))) == n >= 5
    assert capsys.readouterr().err.startswith(f"softgl glut: wrote {n} frames to glut-frames/ (")
    kept = {p.name: p.read_bytes() for p in (tmp_path / "glut-frames").iterdir()}
    (tmp_path / "glut-frames" / "frame0000.png").write_bytes(b"the first run's")
    softgl_frames(monkeypatch, out=None)                        # a second run: a new, numbered folder
    assert capsys.readouterr().err.startswith(f"softgl glut: wrote {n} frames to glut-frames-2/ (")
    assert (tmp_path / "glut-frames" / "frame0000.png").read_bytes() == b"the first run's"
    assert {p.name for p in (tmp_path / "glut-frames").iterdir()} == set(kept)
    assert len(list((tmp_path / "glut-frames-2").glob("frame*.png"))) == n
    assert not list(tmp_path.rglob(".*tmp*"))                  # no partial files


def test_glut_offscreen_out_with_frames_is_refused_without_force(tmp_path, monkeypatch, capsys):
    (tmp_path / "frame0000.png").write_bytes(b"keep")
    (tmp_path / "frame0099.png").write_bytes(b"keep")
    with pytest.raises(SystemExit) as e:
        softgl_frames(monkeypatch, out=tmp_path)
    err = capsys.readouterr().err
    assert e.value.code == 2 and len(err.strip().splitlines()) == 1
    assert f"softgl glut: error: {tmp_path} already holds 2 frames" in err and "SOFTGL_GLUT_FORCE=1" in err
    assert (tmp_path / "frame0000.png").read_bytes() == b"keep"
    monkeypatch.setenv("SOFTGL_GLUT_FORCE", "1")
    shown = softgl_frames(monkeypatch, out=tmp_path)
    assert sorted(p.name for p in tmp_path.iterdir()) == [f"frame{i:04d}.png" for i in range(len(shown))]
    assert (tmp_path / "frame0000.png").read_bytes()[:4] == b"\x89PNG"


def test_glut_offscreen_out_none_writes_nothing(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    assert len(softgl_frames(monkeypatch, out="none")) >= 5
    assert list(tmp_path.iterdir()) == [] and capsys.readouterr().err == ""


def test_glut_errors(monkeypatch):
    from softgl import glut
    glut.glutInit()
    with pytest.raises(RuntimeError, match="glutCreateWindow"):
        glut_window.run(1)
    with pytest.raises(ValueError, match="glutInitWindowSize"):
        glut.glutInitWindowSize(0, 10)
    with pytest.raises(TypeError, match="glutDisplayFunc"):
        glut.glutDisplayFunc(42)
    monkeypatch.setenv("SOFTGL_GLUT", "window")
    glut.glutCreateWindow(b"x")
    glut.glutDisplayFunc(lambda: None)
    with pytest.raises(SystemExit) as e:
        glut.glutMainLoop()
    assert e.value.code == 2


@pytest.mark.parametrize("name,value,says", [
    ("SOFTGL_GLUT_FRAMES", "abc", "SOFTGL_GLUT_FRAMES must be a whole number"),
    ("SOFTGL_GLUT_FRAMES", "0", "SOFTGL_GLUT_FRAMES must be a whole number"),
    ("SOFTGL_GLUT_EVENTS", "garbage", "SOFTGL_GLUT_EVENTS is not JSON"),
    ("SOFTGL_GLUT_EVENTS", '{"key": "a"}', "must be a JSON list of objects"),
    ("SOFTGL_GLUT_EVENTS", '[{"frame": 1, "kee": "w"}]', "each event needs exactly one of"),
    ("SOFTGL_GLUT_EVENTS", '[{"frame": -1, "key": "w"}]', "frame must be a whole number"),
    ("SOFTGL_GLUT_EVENTS", '[{"frame": 0, "mouse": [0, 0]}]', "mouse is [button, state, x, y]"),
    ("SOFTGL_GLUT_EVENTS", '[{"frame": 0, "motion": [1, "a"]}]', "motion is [x, y]"),
    ("SOFTGL_GLUT_EVENTS", '[{"frame": 0, "key": "ab"}]', "key is one character"),
    ("SOFTGL_GLUT_EVENTS", '[{"frame": 0, "special": "F1"}]', "special must be a whole number"),
    ("SOFTGL_GLUT_EVENTS", '[{"frame": 0, "reshape": [0, 10]}]', "width and height must be from 1"),
    ("SOFTGL_GLUT_EVENTS", '[{"frame": 0, "close": 1}]', "close is true"),
    ("SOFTGL_GLUT_EVENTS", '[{"frame": 1, "key": "w"}]', "an event at frame 1 never happens"),
])
def test_bad_offscreen_settings_are_one_line_and_exit_2(name, value, says, monkeypatch, capsys):
    from softgl import glut
    glut.glutInit()
    glut.glutCreateWindow(b"x")
    glut.glutDisplayFunc(lambda: None)
    monkeypatch.setenv("SOFTGL_GLUT", "offscreen")
    monkeypatch.setenv("SOFTGL_GLUT_OUT", "none")
    monkeypatch.setenv(name, value)
    with pytest.raises(SystemExit) as e:
        glut.glutMainLoop()
    err = capsys.readouterr().err.strip().splitlines()
    assert e.value.code == 2 and len(err) == 1 and err[0].startswith("softgl glut: error: ") and says in err[0]


@pytest.mark.parametrize("signum", ["SIGTERM", "SIGINT", "SIGHUP"])
def test_glut_offscreen_signalled_while_writing_leaves_the_folder_as_it_was(tmp_path, signum):
    # the frames are renamed into place together, only once every one is written
    import json
    import os
    import signal
    from ..signals import run_signalled_while_writing, snapshot, temporaries
    program = tmp_path / "cube.py"
    program.write_text(PROGRAM.format(imports="from softgl.gl import *\nfrom softgl.glut import *") + "\nmain()\n")
    frames = tmp_path / "frames"
    frames.mkdir()
    (frames / "frame0000.png").write_bytes(b"keep")
    (frames / "frame0099.png").write_bytes(b"keep")
    before = snapshot(frames)
    env = dict(os.environ, SOFTGL_GLUT="offscreen", SOFTGL_GLUT_OUT=str(frames), SOFTGL_GLUT_FORCE="1",
               SOFTGL_GLUT_FRAMES=str(FRAMES), SOFTGL_GLUT_EVENTS=json.dumps(EVENTS))
    code, err = run_signalled_while_writing([program], getattr(signal, signum), env=env)
    assert code == 128 + getattr(signal, signum), err
    assert err.strip().splitlines()[-1] == f"softgl glut: interrupted by {signum}; no partial file left"
    assert snapshot(frames) == before and temporaries(tmp_path) == []
