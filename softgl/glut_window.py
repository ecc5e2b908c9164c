"""GLUT's window and event loop for softgl: a course program's callbacks, run offscreen.

``glutMainLoop`` reshapes the window once, then runs frames: due timers, queued input
events (keyboard, special keys, mouse buttons, motion), the idle function, and the
display function whenever a redisplay is posted (always on the first frame). Each
``glutSwapBuffers`` keeps the frame. Time is virtual (1/60 s a frame), so a run is the
same every time.

Where the loop runs is chosen by ``SOFTGL_GLUT``:

- ``offscreen``: ``SOFTGL_GLUT_FRAMES`` frames (default 1), with the events of
  ``SOFTGL_GLUT_EVENTS`` (a JSON list, see :func:`run`), each frame written as a PNG into
  ``SOFTGL_GLUT_OUT`` when set; then ``glutMainLoop`` returns.
- ``view`` (the default): the frames are shown in the ``softgl view`` page in a browser
  and its keyboard and mouse events reach the callbacks (:mod:`softgl.viewer`).
"""
import json
import os
from pathlib import Path

FRAME_MS = 1000.0 / 60.0


class Window:
    """The one GLUT window: its size, callbacks, pending events and the frames it showed."""

    def __init__(self):
        self.width, self.height = 300, 300          # GLUT's default window size
        self.display_mode = 0
        self.title = None
        self.callbacks = {}
        self.timers = []                            # (due ms, sequence, func, value)
        self.events = []
        self.redisplay = True
        self.time_ms = 0.0
        self.frames = []
        self.created = False
        self._sequence = 0

    def add_timer(self, ms, func, value):
        self._sequence += 1
        self.timers.append((self.time_ms + max(float(ms), 0.0), self._sequence, func, value))

    def dispatch(self, event):
        """Run one input event's callback: ``{"key": "a"}``, ``{"special": 100}``,
        ``{"mouse": [button, state, x, y]}``, ``{"motion": [x, y]}``, ``{"passive": [x, y]}``,
        ``{"reshape": [w, h]}``."""
        from . import gl
        x, y = event.get("x", 0), event.get("y", 0)
        if "key" in event and "keyboard" in self.callbacks:
            key = event["key"]
            self.callbacks["keyboard"](key.encode("latin-1") if isinstance(key, str) else bytes(key), x, y)
        elif "special" in event and "special" in self.callbacks:
            self.callbacks["special"](int(event["special"]), x, y)
        elif "mouse" in event and "mouse" in self.callbacks:
            self.callbacks["mouse"](*[int(v) for v in event["mouse"]])
        elif "motion" in event and "motion" in self.callbacks:
            self.callbacks["motion"](*[int(v) for v in event["motion"]])
        elif "passive" in event and "passive" in self.callbacks:
            self.callbacks["passive"](*[int(v) for v in event["passive"]])
        elif "reshape" in event:
            w, h = (int(v) for v in event["reshape"])
            self.width, self.height = w, h
            gl.create_context(w, h)
            self.reshape()

    def reshape(self):
        from . import gl
        if "reshape" in self.callbacks:
            self.callbacks["reshape"](self.width, self.height)
        else:
            gl.glViewport(0, 0, self.width, self.height)
        self.redisplay = True

    def step(self, events=()):
        """One frame: timers due by now, the given events, idle, and the display if posted."""
        due = sorted(t for t in self.timers if t[0] <= self.time_ms)
        self.timers = [t for t in self.timers if t[0] > self.time_ms]
        for _, _, func, value in due:
            func(value)
        for event in events:
            self.dispatch(event)
        if "idle" in self.callbacks and self.callbacks["idle"] is not None:
            self.callbacks["idle"]()
        shown = False
        if self.redisplay and "display" in self.callbacks:
            self.redisplay = False
            n = len(self.frames)
            self.callbacks["display"]()
            if len(self.frames) == n:             # single-buffered programs never swap
                self.swap()
            shown = True
        self.time_ms += FRAME_MS
        return shown

    def swap(self):
        from . import gl
        gl.glFlush()
        self.frames.append(gl.read_image())


window = Window()


def reset():
    """Forget the window (a fresh glutInit), for running several programs in one process."""
    global window
    window = Window()


def run(frames=1, events=(), out=None, win=None):
    """Run the created window offscreen for ``frames`` frames; ``events`` is a list of dicts
    with an optional ``"frame"`` (the frame whose start runs it, default 0) and one of the
    event forms of :meth:`Window.dispatch`. Returns the frames shown, (H, W, 4) uint8 each.
    ``win`` runs another :class:`Window` (a test's, on another GL)."""
    w = win or window
    if not w.created:
        raise RuntimeError("glutMainLoop: no window; call glutCreateWindow first")
    if "display" not in w.callbacks:
        raise RuntimeError("glutMainLoop: no display callback; call glutDisplayFunc first")
    pending = sorted(events, key=lambda e: e.get("frame", 0))
    w.reshape()
    start = len(w.frames)
    for k in range(frames):
        now = [e for e in pending if e.get("frame", 0) <= k]
        pending = [e for e in pending if e.get("frame", 0) > k]
        w.step(now)
    shown = w.frames[start:]
    if out:
        from PIL import Image
        folder = Path(out)
        folder.mkdir(parents=True, exist_ok=True)
        for i, img in enumerate(shown):
            Image.fromarray(img).save(folder / f"frame{i:04d}.png")
    return shown


def main_loop():
    mode = os.environ.get("SOFTGL_GLUT", "view")
    if mode == "offscreen":
        frames = int(os.environ.get("SOFTGL_GLUT_FRAMES", "1"))
        events = json.loads(os.environ.get("SOFTGL_GLUT_EVENTS", "[]"))
        if not isinstance(events, list):
            raise ValueError("SOFTGL_GLUT_EVENTS must be a JSON list of events")
        run(frames, events, os.environ.get("SOFTGL_GLUT_OUT"))
        return
    if mode != "view":
        raise ValueError(f"SOFTGL_GLUT must be 'offscreen' or 'view', got {mode!r}")
    from .viewer.server import serve_glut
    serve_glut(window)
