"""``softgl run PROGRAM.py [ARGS]`` (and ``python -m softgl run``): the program runs as Python
would run it, on softgl's OpenGL modules, offscreen with frames, events and --force, and
bad arguments are one line and exit 2."""
import json
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from ..signals import default_signals

REPO = Path(__file__).resolve().parent.parent.parent


def softgl_run(*args, cwd=None, module="softgl"):
    env = dict(os.environ)
    env["PYTHONPATH"] = str(REPO)
    env.pop("PYOPENGL_PLATFORM", None)
    p = subprocess.run([sys.executable, "-m", module, "run", *map(str, args)], capture_output=True, text=True,
                       timeout=600, cwd=cwd, env=env)
    return p.returncode, p.stdout, p.stderr


def write(tmp_path, source, name="prog.py"):
    path = tmp_path / name
    path.write_text(textwrap.dedent(source))
    return path


GLUT_PROGRAM = """
import sys
from OpenGL.GL import *
from OpenGL.GLUT import *

shade = [0.0]

def display():
    glClearColor(shade[0], 0.5, 1.0 - shade[0], 1.0)
    glClear(GL_COLOR_BUFFER_BIT)
    glutSwapBuffers()

def keyboard(key, x, y):
    if key == b"q":
        sys.exit(int(sys.argv[1]))
    shade[0] = 1.0
    glutPostRedisplay()

glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(8, 6)
glutCreateWindow(b"t")
glutDisplayFunc(display)
glutKeyboardFunc(keyboard)
glutMainLoop()
"""


def test_argv_main_path_and_helper_module(tmp_path):
    """sys.argv is [PROGRAM, ARGS...], __name__ is __main__, the program's folder is on
    sys.path (its own modules import), and its OpenGL is softgl's (no libGL loaded)."""
    (tmp_path / "helper.py").write_text("VALUE = 42\n")
    prog = write(tmp_path, """
        import sys, json
        import helper
        import OpenGL, OpenGL.GL
        print(json.dumps({"argv": sys.argv, "name": __name__, "helper": helper.VALUE,
                          "gl": OpenGL.GL.__spec__.loader.__class__.__module__,
                          "libGL": any("libGL" in l for l in open("/proc/self/maps"))}))
        """)
    code, out, err = softgl_run(prog, "--frames", "3", "x y", cwd="/")
    assert code == 0, err
    got = json.loads(out)
    assert got == {"argv": [str(prog), "--frames", "3", "x y"], "name": "__main__", "helper": 42,
                   "gl": "softgl.pyopengl", "libGL": False}


@pytest.mark.parametrize("body, code, says", [
    ("import sys; sys.exit(7)", 7, None),
    ("import sys; sys.exit('bye')", 1, "bye"),
    ("raise KeyError('missing thing')", 1, "KeyError: 'missing thing'"),
    ("x = 1", 0, None),
])
def test_exit_codes_pass_through(tmp_path, body, code, says):
    got, out, err = softgl_run(write(tmp_path, body))
    assert got == code, err
    if says:
        assert says in err
    if "raise" in body:                  # Python's report: the program's frame, not softgl's
        assert "prog.py" in err and "runpy" not in err


def test_offscreen_frames_events_and_exit_code_from_a_callback(tmp_path):
    prog = write(tmp_path, GLUT_PROGRAM)
    events = [{"frame": 1, "key": "a"}, {"frame": 3, "key": "q"}]
    code, out, err = softgl_run("--offscreen", "--frames", 5, "--events", json.dumps(events), "--out",
                                tmp_path / "f", prog, 5)
    assert code == 5, err
    frames = sorted((tmp_path / "f").glob("frame*.png"))
    assert [f.name for f in frames] == ["frame0000.png", "frame0001.png"]
    first, second = (np.asarray(Image.open(f)) for f in frames)
    assert first.shape == (6, 8, 4)
    assert tuple(first[0, 0, :3]) == (0, 128, 255) and tuple(second[0, 0, :3]) == (255, 128, 0)


def test_events_from_a_file_and_python_dash_m(tmp_path):
    prog = write(tmp_path, GLUT_PROGRAM)
    (tmp_path / "ev.json").write_text(json.dumps([{"frame": 0, "key": "a"}]))
    code, out, err = softgl_run("--offscreen", "--events", f"@{tmp_path / 'ev.json'}", "--out", tmp_path / "f",
                                prog, 0, module="softgl.cli")
    assert code == 0, err
    img = np.asarray(Image.open(tmp_path / "f" / "frame0000.png"))
    assert tuple(img[0, 0, :3]) == (255, 128, 0)


def test_frames_are_not_overwritten_without_force(tmp_path):
    prog = write(tmp_path, GLUT_PROGRAM)
    out = tmp_path / "f"
    assert softgl_run("--offscreen", "--out", out, prog, 0)[0] == 0
    before = (out / "frame0000.png").read_bytes()
    code, _, err = softgl_run("--offscreen", "--out", out, "--events", '[{"key": "a"}]', prog, 0)
    assert code == 2 and err.count("\n") == 1 and "--force" in err and "already holds" in err
    assert (out / "frame0000.png").read_bytes() == before
    code, _, err = softgl_run("--offscreen", "--force", "--out", out, "--events", '[{"key": "a"}]', prog, 0)
    assert code == 0, err
    assert (out / "frame0000.png").read_bytes() != before


def test_default_folder_is_a_fresh_one(tmp_path):
    prog = write(tmp_path, GLUT_PROGRAM)
    for _ in range(2):
        assert softgl_run("--offscreen", prog, 0, cwd=tmp_path)[0] == 0
    assert (tmp_path / "glut-frames" / "frame0000.png").exists()
    assert (tmp_path / "glut-frames-2" / "frame0000.png").exists()


@pytest.mark.parametrize("args, says", [
    (["missing.py"], "no program"),
    (["."], "is a folder"),
    (["--frames", "3", "PROG"], "--frames is for --offscreen"),
    (["--offscreen", "--frames", "0", "PROG"], "--frames must be 1 to 100000"),
    (["--offscreen", "--events", "{nope", "PROG"], "--events is not JSON"),
    (["--offscreen", "--events", "[1]", "PROG"], "list of objects"),
    (["--offscreen", "--events", "@nothere.json", "PROG"], "cannot read"),
    (["--offscreen", "--frames", "x", "PROG"], "invalid int value"),
    (["--offscreen", "--events", '[{"frame": 0, "mouse": [0, 0]}]', "PROG"],
     "--events: mouse is [button, state, x, y]"),
    (["--offscreen", "--frames", "2", "--events", '[{"frame": 2, "key": "a"}]', "PROG"],
     "--events: an event at frame 2 never happens: --frames 2 shows frames 0 to 1"),
    (["--offscreen", "--out", "PROG", "PROG"], "is a file, not a folder"),
])
def test_bad_arguments_are_one_line_and_exit_2(tmp_path, args, says):
    prog = write(tmp_path, GLUT_PROGRAM)
    code, out, err = softgl_run(*[str(prog) if a == "PROG" else a for a in args], cwd=tmp_path)
    assert code == 2 and says in err and err.count("\n") == 1, err
    assert "SOFTGL_" not in err and err.startswith("softgl run: error: "), err   # softgl run's own words


def test_unknown_opengl_modules_are_import_errors(tmp_path):
    prog = write(tmp_path, """
        from OpenGL.GL import shaders       # answered: GL 2.0's shaders
        print(shaders.compileProgram.__name__)
        try:
            from OpenGL.GL import tessellation
        except ImportError as e:
            print("no tessellation:", e.name)
        try:
            import OpenGL.GL.NV.fence
        except ModuleNotFoundError as e:
            print("no fence:", e.name)
        from OpenGL.arrays.vbo import VBO   # answered: softgl.pyopengl.vbo
        print(VBO.__module__)
        from OpenGL.GL.ARB.multitexture import glInitMultitextureARB
        from OpenGL.GL.ARB.vertex_program import glInitVertexProgramARB
        print(glInitMultitextureARB(), glInitVertexProgramARB())
        """)
    code, out, err = softgl_run(prog)
    assert code == 0, err
    assert out.splitlines() == ["compileProgram", "no tessellation: OpenGL.GL", "no fence: OpenGL.GL.NV",
                                "softgl.pyopengl.vbo", "True False"]


def test_framebuffer_object_modules(tmp_path):
    """PyOpenGL's modules for framebuffer objects, as tutorials import them."""
    prog = write(tmp_path, """
        from OpenGL.GL import *
        from OpenGL.GL.EXT.framebuffer_object import *
        from OpenGL.GL.EXT.framebuffer_blit import GL_READ_FRAMEBUFFER_EXT, glBlitFramebufferEXT
        from OpenGL.GL.EXT.packed_depth_stencil import GL_DEPTH24_STENCIL8_EXT
        from OpenGL.GL.ARB.depth_texture import glInitDepthTextureARB
        from OpenGL.GL.ARB.shadow import glInitShadowARB, GL_COMPARE_R_TO_TEXTURE_ARB
        from OpenGL.GL import framebufferobjects as fbos
        from OpenGL.GLUT import *
        glutInit()
        glutCreateWindow(b"fbo")
        print(glInitFramebufferObjectEXT(), glInitDepthTextureARB(), glInitShadowARB())
        print(b"GL_EXT_framebuffer_object" in glGetString(GL_EXTENSIONS).split())
        fbo = fbos.glGenFramebuffers(1)
        fbos.glBindFramebuffer(GL_FRAMEBUFFER, fbo)
        try:
            fbos.checkFramebufferStatus()
        except Exception as e:
            print(type(e).__name__, e.err == GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT_EXT)
        rb = glGenRenderbuffersEXT(1)
        glBindRenderbufferEXT(GL_RENDERBUFFER_EXT, rb)
        glRenderbufferStorageEXT(GL_RENDERBUFFER_EXT, GL_DEPTH24_STENCIL8_EXT, 8, 8)
        glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_DEPTH_ATTACHMENT_EXT, GL_RENDERBUFFER_EXT, rb)
        print(fbos.checkFramebufferStatus(), GL_READ_FRAMEBUFFER_EXT == GL_READ_FRAMEBUFFER)
        glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, 0)
        """)
    code, out, err = softgl_run(prog)
    assert code == 0, err
    assert out.splitlines() == ["True True True", "True", "GLError True", "True True"]


def test_error_checking_switches(tmp_path):
    """GLError by default; none with OpenGL.ERROR_CHECKING = False before OpenGL.GL, or with
    PYOPENGL_ERROR_CHECKING=0 in the environment (PyOpenGL's two switches)."""
    body = """
        {switch}
        from OpenGL.GL import *
        from OpenGL.GLUT import *
        glutInit()
        glutCreateWindow(b"t")
        try:
            glEnable(0x1234)
            print("recorded", glGetError())
        except GLError as e:
            print("raised", e.err, e.baseOperation.__name__)
        """
    prog = write(tmp_path, body.format(switch=""))
    assert softgl_run(prog)[1].split() == ["raised", "1280", "glEnable"]
    prog = write(tmp_path, body.format(switch="import OpenGL; OpenGL.ERROR_CHECKING = False"))
    assert softgl_run(prog)[1].split() == ["recorded", "1280"]
    prog = write(tmp_path, body.format(switch=""))
    os.environ["PYOPENGL_ERROR_CHECKING"] = "0"
    try:
        assert softgl_run(prog)[1].split() == ["recorded", "1280"]
    finally:
        del os.environ["PYOPENGL_ERROR_CHECKING"]


def test_without_offscreen_the_window_is_in_the_viewer_page(tmp_path):
    """The default: the program's GLUT window served as the viewer page, its frames the
    program's drawing; Ctrl-C stops it."""
    import re
    import signal
    import urllib.request
    env = dict(os.environ, PYTHONPATH=str(REPO))
    p = subprocess.Popen([sys.executable, "-m", "softgl", "run", "--port", "0", "--no-browser",
                          str(REPO / "examples" / "pyopengl_nehe05.py")], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True, env=env, preexec_fn=default_signals)
    try:
        line = p.stdout.readline()
        url = re.search(r"http://\S+", line).group(0)
        page = urllib.request.urlopen(url, timeout=60).read().decode()
        assert "NeHe lesson 5" in page
        png = urllib.request.urlopen(url + "frame.png?w=160&h=120&t=1", timeout=60).read()
        from io import BytesIO
        img = np.asarray(Image.open(BytesIO(png)))
        assert img.shape[:2] == (120, 160) and len(np.unique(img.reshape(-1, img.shape[2]), axis=0)) > 10
    finally:
        p.send_signal(signal.SIGINT)
        try:
            p.communicate(timeout=60)
        except subprocess.TimeoutExpired:
            p.kill()                                 # never leave the server behind
            p.communicate()
            raise
    assert p.returncode == 0
