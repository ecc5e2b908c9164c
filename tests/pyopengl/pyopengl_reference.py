"""Run an unmodified PyOpenGL GLUT program on real PyOpenGL + freeglut + Mesa llvmpipe and
save the frames it shows, as ``softgl run --offscreen`` runs it.

    LIBGL_ALWAYS_SOFTWARE=1 xvfb-run -a python tests/pyopengl/pyopengl_reference.py \\
        OUT.npz FRAMES EVENTS_JSON PROGRAM.py [ARGS ...]

The program's GLUT calls are freeglut's (its window, shapes and fonts), except the event
loop: ``glutMainLoop`` runs softgl.glut_window's offscreen loop over the same virtual
clock (reshape once and the visibility callbacks; then each frame: due timers, that frame's events, idle, and the
display function when a redisplay is posted), so both sides draw the same frames.
The window draws into a framebuffer object of its size (no pixel-ownership test under
Xvfb), turned y-down as the window's own buffer is (flip_window_y); each ``glutSwapBuffers`` (or the end of a display function that never swaps)
keeps a frame. The npz holds ``frames`` (N, H, W, 4) uint8, top row first, the
renderer string and the program's exit code.
"""
import json
import os
import runpy
import sys
from pathlib import Path

import numpy as np

os.environ["PYOPENGL_PLATFORM"] = "glx"

import OpenGL  # noqa: E402

# PyOpenGL reads ERROR_CHECKING when OpenGL.GL is first imported, which this harness does
# before the program runs: a program that turns checking off gets it off here too
if len(sys.argv) > 4 and "OpenGL.ERROR_CHECKING = False" in Path(sys.argv[4]).read_text():
    OpenGL.ERROR_CHECKING = False

from OpenGL import GL, GLUT  # noqa: E402

FRAME_MS = 1000.0 / 60.0
sys.path.insert(0, str(Path(__file__).resolve().parent.parent))   # tests/, for mesa_window
from mesa_window import flip_window_y  # noqa: E402
del sys.path[0]                          # the program run later sees its own path only


class Loop:
    """softgl.glut_window's offscreen loop, on freeglut's window and Mesa's GL."""

    def __init__(self):
        self.width, self.height = 300, 300
        self.callbacks, self.timers, self.frames = {}, [], []
        self.redisplay, self.time_ms, self.sequence = True, 0.0, 0

    def create_window(self, title):
        REAL["glutInitWindowSize"](self.width, self.height)
        window = REAL["glutCreateWindow"](title)
        fbo = GL.glGenFramebuffers(1)
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, fbo)
        colour, depth = GL.glGenRenderbuffers(2)
        GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, colour)
        GL.glRenderbufferStorage(GL.GL_RENDERBUFFER, GL.GL_RGBA8, self.width, self.height)
        GL.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, GL.GL_COLOR_ATTACHMENT0, GL.GL_RENDERBUFFER, colour)
        GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, depth)
        GL.glRenderbufferStorage(GL.GL_RENDERBUFFER, GL.GL_DEPTH24_STENCIL8, self.width, self.height)
        GL.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, GL.GL_DEPTH_STENCIL_ATTACHMENT, GL.GL_RENDERBUFFER, depth)
        assert GL.glCheckFramebufferStatus(GL.GL_FRAMEBUFFER) == GL.GL_FRAMEBUFFER_COMPLETE
        flip_window_y(GL)
        GL.glViewport(0, 0, self.width, self.height)
        return window

    def swap(self):
        GL.glFinish()
        alignment = GL.glGetIntegerv(GL.GL_PACK_ALIGNMENT)
        GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
        px = GL.glReadPixels(0, 0, self.width, self.height, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
        GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, alignment)
        self.frames.append(np.frombuffer(bytes(px), np.uint8).reshape(self.height, self.width, 4)[::-1].copy())

    def add_timer(self, ms, func, value):
        self.sequence += 1
        self.timers.append((self.time_ms + max(float(ms), 0.0), self.sequence, func, value))

    def dispatch(self, event):
        x, y = event.get("x", 0), event.get("y", 0)
        cb = self.callbacks
        if "key" in event and cb.get("keyboard"):
            cb["keyboard"](event["key"].encode("latin-1"), x, y)
        elif "special" in event and cb.get("special"):
            cb["special"](int(event["special"]), x, y)
        elif "mouse" in event and cb.get("mouse"):
            cb["mouse"](*[int(v) for v in event["mouse"]])
        elif "motion" in event and cb.get("motion"):
            cb["motion"](*[int(v) for v in event["motion"]])
        elif "passive" in event and cb.get("passive"):
            cb["passive"](*[int(v) for v in event["passive"]])

    def main_loop(self, frames, events):
        if self.callbacks.get("reshape"):
            self.callbacks["reshape"](self.width, self.height)
        else:
            GL.glViewport(0, 0, self.width, self.height)
        # freeglut on X11 then tells a mapped window it is visible
        if self.callbacks.get("window_status"):
            self.callbacks["window_status"](GLUT.GLUT_FULLY_RETAINED)
        if self.callbacks.get("visibility"):
            self.callbacks["visibility"](GLUT.GLUT_VISIBLE)
        self.redisplay = True
        pending = sorted(events, key=lambda e: e.get("frame", 0))
        for k in range(frames):
            due = sorted(t for t in self.timers if t[0] <= self.time_ms)
            self.timers = [t for t in self.timers if t[0] > self.time_ms]
            for _, _, func, value in due:
                func(value)
            for e in [e for e in pending if e.get("frame", 0) <= k]:
                self.dispatch(e)
            pending = [e for e in pending if e.get("frame", 0) > k]
            if self.callbacks.get("idle"):
                self.callbacks["idle"]()
            if self.redisplay and self.callbacks.get("display"):
                self.redisplay = False
                n = len(self.frames)
                self.callbacks["display"]()
                if len(self.frames) == n:
                    self.swap()
            self.time_ms += FRAME_MS


REAL = {}


def patch(loop, frames, events):
    """freeglut's GLUT with the loop, timers, redisplay and window size of ``loop``."""
    REAL["glutCreateWindow"] = GLUT.glutCreateWindow
    REAL["glutInitWindowSize"] = GLUT.glutInitWindowSize
    REAL["glutGet"] = GLUT.glutGet

    def size(w, h):
        loop.width, loop.height = int(w), int(h)

    def glut_get(what):
        if what == GLUT.GLUT_ELAPSED_TIME:
            return int(loop.time_ms)
        if what == GLUT.GLUT_WINDOW_WIDTH:
            return loop.width
        if what == GLUT.GLUT_WINDOW_HEIGHT:
            return loop.height
        return REAL["glutGet"](what)

    def callback(name):
        return lambda func: loop.callbacks.__setitem__(name, func)

    GLUT.glutInitWindowSize = size
    GLUT.glutCreateWindow = loop.create_window
    GLUT.glutGet = glut_get
    GLUT.glutPostRedisplay = lambda: setattr(loop, "redisplay", True)
    GLUT.glutSwapBuffers = loop.swap
    GLUT.glutTimerFunc = loop.add_timer
    GLUT.glutMainLoop = lambda: loop.main_loop(frames, events)
    # the window's back buffer is the framebuffer object's colour attachment
    back = (GL.GL_BACK, GL.GL_BACK_LEFT)
    for name in ("glDrawBuffer", "glReadBuffer"):
        real = getattr(GL, name)
        setattr(GL, name, lambda mode, real=real: real(GL.GL_COLOR_ATTACHMENT0 if mode in back else mode))
    keys = {"PassiveMotion": "passive", "WindowStatus": "window_status"}
    for name in ("Display", "Reshape", "Keyboard", "Special", "Mouse", "Motion", "PassiveMotion", "Idle",
                 "Visibility", "WindowStatus"):
        key = keys.get(name, name.lower())
        setattr(GLUT, f"glut{name}Func", callback(key))


def main(out, frames, events, program, args):
    loop = Loop()
    patch(loop, int(frames), json.loads(events))
    sys.argv = [program, *args]
    sys.path.insert(0, str(Path(program).resolve().parent))
    code = 0
    try:
        runpy.run_path(program, run_name="__main__")
    except SystemExit as e:
        code = e.code if isinstance(e.code, int) else (0 if e.code is None else 1)
    frames = np.array(loop.frames) if loop.frames else np.zeros((0, loop.height, loop.width, 4), np.uint8)
    np.savez(out, frames=frames, renderer=np.array(GL.glGetString(GL.GL_RENDERER).decode()), code=np.array(code))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4], sys.argv[5:])
