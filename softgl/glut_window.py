"""GLUT's window and event loop for softgl: a course program's callbacks, run offscreen.

``glutMainLoop`` reshapes the window once, then runs frames: due timers, queued input
events (keyboard, special keys, mouse buttons, motion), the idle function, and the
display function whenever a redisplay is posted (always on the first frame). Each
``glutSwapBuffers`` keeps the frame. Time is virtual (1/60 s a frame), so a run is the
same every time.

Where the loop runs is chosen by ``SOFTGL_GLUT``:

- ``offscreen``: ``SOFTGL_GLUT_FRAMES`` frames (default 1), with the events of
  ``SOFTGL_GLUT_EVENTS`` (a JSON list, see :func:`run`); each frame shown is written as
  ``frame0000.png``, ``frame0001.png``, ... into a folder, one line on stderr says where
  and how many, then ``glutMainLoop`` returns. The folder (:func:`frames_folder`) is
  ``SOFTGL_GLUT_OUT`` when set (``none``: write nothing); a folder that already holds
  frames is refused unless ``SOFTGL_GLUT_FORCE=1``, which replaces them. Unset, it is
  ``./glut-frames``, or when that holds frames the first of ``./glut-frames-2``,
  ``-3``, ... that does not, so no run overwrites another's. The frames are written to
  temporary files and renamed into place together once all are written; SIGTERM, SIGINT
  or SIGHUP while they are written removes the temporaries and exits with 128 + the
  signal's number, the folder as it was (:mod:`softgl.files`).
- ``view`` (the default): the frames are shown in the ``softgl view`` page in a browser
  and its keyboard and mouse events reach the callbacks (:mod:`softgl.viewer`).
"""
import json
import os
import sys
from pathlib import Path

FRAME_MS = 1000.0 / 60.0
DEFAULT_FOLDER = "glut-frames"
EXIT_BAD_INPUT = 2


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
            gl.create_context(w, h, double_buffered=bool(self.display_mode & 0x2))    # GLUT_DOUBLE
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
        gl.swap_buffers()           # a GLUT_DOUBLE window shows its back buffer from now on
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
        write_frames(shown, out)
    return shown


def _existing_frames(folder):
    return sorted(folder.glob("frame*.png")) if folder.is_dir() else []


def frames_folder(out=None, force=False):
    """The folder offscreen frames go to, checked before the program runs.

    ``out`` (``SOFTGL_GLUT_OUT``) is used as given; if it already holds ``frame*.png``
    files it is refused (a ``FileExistsError`` that says what to do) unless ``force``
    (the new frames then replace them, see :func:`_offscreen`). Without ``out``: ``./glut-frames``, or the first of
    ``./glut-frames-2``, ``-3``, ... that holds no frames.
    """
    if out:
        folder = Path(out)
        if folder.exists() and not folder.is_dir():
            raise FileExistsError(f"SOFTGL_GLUT_OUT={out} is a file, not a folder")
        old = _existing_frames(folder)
        if old and not force:
            raise FileExistsError(f"{folder} already holds {_count(len(old), 'frame')} ({old[0].name}...); remove them, "
                                  f"set SOFTGL_GLUT_OUT to another folder, or SOFTGL_GLUT_FORCE=1 to replace them")
        return folder
    folder, k = Path(DEFAULT_FOLDER), 1
    while (folder.exists() and not folder.is_dir()) or _existing_frames(folder):
        k += 1
        folder = Path(f"{DEFAULT_FOLDER}-{k}")
    return folder


def write_frames(images, folder):
    """``images`` as ``folder/frame0000.png``, ...; each to a temporary file, all renamed into
    place once every one is written (:class:`softgl.files.Batch`), so an error or interrupt
    leaves the folder as it was. Returns the paths."""
    from PIL import Image
    from .files import Batch
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    with Batch() as batch:
        for i, img in enumerate(images):
            batch.write(folder / f"frame{i:04d}.png", lambda tmp: Image.fromarray(img).save(tmp))
        return batch.commit()


EVENT_KINDS = ("key", "special", "mouse", "motion", "passive", "reshape")


def _bad_setting(message):
    print(f"softgl glut: error: {message}", file=sys.stderr, flush=True)
    raise SystemExit(EXIT_BAD_INPUT)


def _offscreen_settings():
    """``(frames, events)`` from SOFTGL_GLUT_FRAMES and SOFTGL_GLUT_EVENTS; a bad value is one
    line on stderr and exit 2, as for any bad input."""
    text = os.environ.get("SOFTGL_GLUT_FRAMES", "1")
    try:
        frames = int(text)
    except ValueError:
        frames = -1
    if not 1 <= frames <= 100000:
        _bad_setting(f"SOFTGL_GLUT_FRAMES must be a whole number from 1 to 100000, got {text!r}")
    text = os.environ.get("SOFTGL_GLUT_EVENTS", "[]")
    try:
        events = json.loads(text)
    except ValueError as e:
        _bad_setting(f"SOFTGL_GLUT_EVENTS is not JSON ({e}); it is a list such as "
                     '[{"frame": 2, "key": "w"}, {"frame": 5, "special": 100}]')
    if not isinstance(events, list) or not all(isinstance(e, dict) for e in events):
        _bad_setting('SOFTGL_GLUT_EVENTS must be a JSON list of objects, such as [{"frame": 2, "key": "w"}]')
    for e in events:
        kinds = [k for k in e if k in EVENT_KINDS]
        unknown = sorted(set(e) - set(EVENT_KINDS) - {"frame", "x", "y"})
        if len(kinds) != 1 or unknown:
            _bad_setting(f"SOFTGL_GLUT_EVENTS: each event needs exactly one of {', '.join(EVENT_KINDS)} "
                         f"(and optionally frame, x, y); got {json.dumps(e)}")
        if not isinstance(e.get("frame", 0), int) or e.get("frame", 0) < 0:
            _bad_setting(f"SOFTGL_GLUT_EVENTS: frame must be a whole number >= 0, got {json.dumps(e)}")
    return frames, events


def _offscreen():
    frames, events = _offscreen_settings()
    out = os.environ.get("SOFTGL_GLUT_OUT") or None
    folder = None
    if out is None or out.lower() != "none":
        try:
            folder = frames_folder(out, force=os.environ.get("SOFTGL_GLUT_FORCE", "0") == "1")
        except FileExistsError as e:
            print(f"softgl glut: error: {e}", file=sys.stderr, flush=True)
            raise SystemExit(EXIT_BAD_INPUT) from None
    shown = run(frames, events)
    if folder is None:
        return
    from .files import removing_temporaries_on_signals
    old = set(_existing_frames(folder))          # only with SOFTGL_GLUT_FORCE=1
    with removing_temporaries_on_signals("softgl glut"):
        paths = write_frames(shown, folder)
    for stale in old - set(paths):               # a longer earlier run's last frames
        stale.unlink()
    span = ("no display ran" if not paths else paths[0].name if len(paths) == 1
            else f"{paths[0].name} to {paths[-1].name}")
    print(f"softgl glut: wrote {_count(len(paths), 'frame')} to {folder}{os.sep} ({span}; "
          f"{_count(frames, 'loop frame')})", file=sys.stderr, flush=True)


def _count(n, noun):
    return f"{n} {noun}{'' if n == 1 else 's'}"


def main_loop():
    mode = os.environ.get("SOFTGL_GLUT", "view")
    if mode == "offscreen":
        _offscreen()
        return
    if mode != "view":
        _bad_setting(f"SOFTGL_GLUT must be 'offscreen' or 'view', got {mode!r}")
    from .viewer.server import serve_glut
    serve_glut(window)
