"""GLUT's windows, menus and event loop for softgl: a course program's callbacks, run offscreen.

GLUT's state (windows, menus, the current window and menu, timers, the idle function,
glutInit* settings and options) is per thread, like GL's current context
(:mod:`softgl.gl`): each thread that calls glutInit has its own, and a thread's
glutSetWindow or glutSetMenu never changes another's. Each window has its own softgl
context, made current with the window; a subwindow's frames are pasted into its
top-level window's at the subwindow's place.

``glutMainLoop`` reshapes each window once, then runs frames: due timers, queued events
(to the main window unless an event names a ``window``), the idle function, and the
display function of every window with a redisplay posted (always on the first frame).
Each ``glutSwapBuffers`` keeps the frame. Time is virtual (1/60 s a frame), so a run is
the same every time. The loop ends after its frames, at glutLeaveMainLoop, or when a
``close`` event closes the window (GLUT_ACTION_ON_WINDOW_CLOSE).

Events (:meth:`Window.dispatch`): ``key``, ``keyup``, ``special``, ``specialup``, ``mouse``,
``wheel``, ``motion``, ``passive``, ``entry``, ``visibility``, ``status``, ``reshape``,
``close``, and ``menu`` (an entry's label, or a list of submenu labels then the entry's,
picked in the menu attached to the event's ``button``, the right one by default), each
with optional ``frame``, ``x``, ``y``, ``window`` and ``modifiers`` (GLUT_ACTIVE_* bits
for glutGetModifiers).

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
  signal's number, the folder as it was (:mod:`softgl.files`). A program that runs its
  own loop with glutMainLoopEvent gets the same frames, events and files, and ends
  (exit 0) after the last frame (:func:`loop_event`).
- ``view`` (the default): the frames are shown in the ``softgl view`` page in a browser
  and its keyboard and mouse events reach the callbacks (:mod:`softgl.viewer`).
"""
import json
import os
import sys
import threading
from pathlib import Path

from . import _glut_enums as G

FRAME_MS = 1000.0 / 60.0
DEFAULT_FOLDER = "glut-frames"
EXIT_BAD_INPUT = 2
SCREEN_SIZE = (1920, 1080)      # the virtual screen glutGet and glutFullScreen answer, in pixels
SCREEN_MM = (508, 286)          # and in millimetres (96 dots per inch)
NO_MODIFIERS = None      # glutGetModifiers outside an input callback (freeglut: a warning and 0)
# freeglut_ext.h options that PyOpenGL's OpenGL.GLUT does not name
GLUT_SKIP_STALE_MOTION_EVENTS = 0x0204
GLUT_GEOMETRY_VISUALIZE_NORMALS = 0x0205
GLUT_STROKE_FONT_DRAW_JOIN_DOTS = 0x0206
GLUT_ALLOW_NEGATIVE_WINDOW_POSITION = 0x0207


class GlutState:
    """One thread's GLUT: its windows and menus, the current window and menu, the timers,
    the idle function, the settings of glutInit* and glutSetOption, and the loop's virtual
    time. GLUT's state is per thread here, as GL's current context is (:mod:`softgl.gl`):
    a thread's glutSetWindow or glutSetMenu never changes another thread's."""

    def __init__(self):
        self.initialised = False
        self.init_size = (300, 300)               # GLUT's default window size
        self.init_position = (-1, -1)
        self.display_mode = G.GLUT_RGBA | G.GLUT_SINGLE | G.GLUT_DEPTH
        self.display_string = None
        self.context_version, self.context_profile, self.context_flags = (1, 0), 0, 0
        self.options = {G.GLUT_ACTION_ON_WINDOW_CLOSE: G.GLUT_ACTION_EXIT,
                        G.GLUT_RENDERING_CONTEXT: G.GLUT_CREATE_NEW_CONTEXT,
                        0x01FE: G.GLUT_TRY_DIRECT_CONTEXT,           # freeglut's GLUT_DIRECT_RENDERING
                        G.GLUT_MULTISAMPLE: 4, G.GLUT_AUX: 0, GLUT_GEOMETRY_VISUALIZE_NORMALS: 0,
                        GLUT_STROKE_FONT_DRAW_JOIN_DOTS: 0, GLUT_ALLOW_NEGATIVE_WINDOW_POSITION: 0,
                        GLUT_SKIP_STALE_MOTION_EVENTS: 0}
        self.key_repeat = G.GLUT_KEY_REPEAT_ON            # freeglut's default
        self.ignore_key_repeat = False
        self.windows = {}                         # id -> Window, in creation order
        self.current = None                       # the current Window
        self.menus = {}                           # id -> Menu
        self.current_menu = None
        self.menu_status = None                   # glutMenuStatusFunc / glutMenuStateFunc
        self.timers = []                          # (due ms, sequence, func, value)
        self.idle = None
        self.time_ms = 0.0
        self.modifiers = NO_MODIFIERS
        self.leave = False                        # glutLeaveMainLoop was called
        self.in_main_loop = False
        self.last_main = None                     # the window the last loop ran
        self._sequence = 0
        self._next_window = 1
        self._next_menu = 1

    # --- windows -------------------------------------------------------------
    def add_window(self, window):
        window.id, self._next_window = self._next_window, self._next_window + 1
        self.windows[window.id] = window
        return window

    def top_windows(self):
        return [w for w in self.windows.values() if w.parent is None]

    def main_window(self):
        """The first top-level window still open (whose frames the offscreen mode writes)."""
        tops = self.top_windows()
        return tops[0] if tops else None

    def add_timer(self, ms, func, value):
        self._sequence += 1
        self.timers.append((self.time_ms + max(float(ms), 0.0), self._sequence, func, value))

    def new_menu_id(self):
        self._next_menu += 1
        return self._next_menu - 1

    # --- the loop -------------------------------------------------------------
    def step(self, events=()):
        """One frame of the loop: timers due by now, the given events (each to its window,
        the main window by default), the idle function, then the display of every window
        with a redisplay posted, and the frames of the top-level windows that showed.
        Returns whether any window showed a frame."""
        with self.active():
            due = sorted(t for t in self.timers if t[0] <= self.time_ms)
            self.timers = [t for t in self.timers if t[0] > self.time_ms]
            for _, _, func, value in due:
                func(value)
            for event in events:
                target = self.windows.get(event.get("window")) if "window" in event else self.main_window()
                if target is not None and not target.destroyed:
                    target.dispatch(event)
            if self.idle is not None:
                self.idle()
            shown = False
            for w in list(self.windows.values()):
                if w.destroyed or not w.redisplay or not w.visible:
                    continue
                if "display" not in w.callbacks:
                    continue
                w.redisplay = False
                shown |= w.display()
            for top in self.top_windows():
                top.compose_frame()
            self.time_ms += FRAME_MS
            return shown

    def active(self):
        """A context manager making this the calling thread's GLUT state for a while (the
        viewer runs the loop's steps in its request threads)."""
        return _Active(self)


class _Active:
    def __init__(self, state):
        self.state = state

    def __enter__(self):
        self.old = getattr(_LOCAL, "state", None)
        _LOCAL.state = self.state

    def __exit__(self, *exc):
        _LOCAL.state = self.old


class Window:
    """A GLUT window (top-level or subwindow): its size, place, title, context, callbacks,
    menus attached to mouse buttons, and the frames it showed.

    ``Window()`` alone makes a window of a private :class:`GlutState` (a test's loop on
    another GL); :func:`create` makes one in the calling thread's GLUT."""

    def __init__(self, state=None, parent=None):
        self.state = state if state is not None else GlutState()
        self.parent = parent
        self.children = []
        self.width, self.height = self.state.init_size
        self.x, self.y = self.state.init_position if parent is None else (0, 0)
        self.display_mode = self.state.display_mode
        self.title = None
        self.icon_title = None
        self.callbacks = {}
        self.events = []
        self.redisplay = True
        self.visible = True
        self.iconic = False
        self.full_screen = False
        self.cursor = G.GLUT_CURSOR_INHERIT
        self.buttons = {}                         # mouse button -> Menu
        self.data = None                          # glutSetWindowData
        self.frames = []
        self.image = None                         # the last frame swapped
        self.context = None
        self.created = False
        self.destroyed = False
        self.reshaped = False
        self._composed = False
        self.id = 0
        self.state.add_window(self)
        if parent is not None:
            parent.children.append(self)

    # compatibility: the loop's time and timers belong to the GLUT state
    @property
    def time_ms(self):
        return self.state.time_ms

    @property
    def timers(self):
        return self.state.timers

    def add_timer(self, ms, func, value):
        self.state.add_timer(ms, func, value)

    @property
    def top(self):
        w = self
        while w.parent is not None:
            w = w.parent
        return w

    def make_current(self):
        """This window current in this thread's GLUT, and its context current in GL."""
        from . import gl
        self.state.current = self
        if self.context is not None:
            from .gl.context import CURRENT
            if CURRENT.ctx is not self.context:
                gl.make_current(self.context)

    def callback(self, name, *args):
        func = self.callbacks.get(name)
        if func is None:
            return False
        self.make_current()
        func(*args)
        return True

    def dispatch(self, event):
        """Run one input or window event's callback: ``{"key": "a"}``, ``{"keyup": "a"}``,
        ``{"special": 100}``, ``{"specialup": 100}``, ``{"mouse": [button, state, x, y]}``,
        ``{"wheel": [wheel, direction, x, y]}``, ``{"motion": [x, y]}``, ``{"passive": [x, y]}``,
        ``{"entry": state}``, ``{"visibility": GLUT_VISIBLE or GLUT_NOT_VISIBLE}`` (the window
        shown or hidden), ``{"status": state}`` (a window-status state, the window left as is),
        ``{"reshape": [w, h]}``, ``{"close": true}``, ``{"menu": label or [submenu, ..., label]}``
        (the entry picked in the menu attached to ``button``, default the right one).
        ``modifiers`` (GLUT_ACTIVE_* bits) is what glutGetModifiers answers in the callback."""
        st = self.state
        x, y = int(event.get("x", 0)), int(event.get("y", 0))
        st.modifiers = int(event.get("modifiers", 0))
        try:
            if "key" in event or "keyup" in event:
                key = event.get("key", event.get("keyup"))
                key = key.encode("latin-1") if isinstance(key, str) else bytes(key)
                self.callback("keyboard" if "key" in event else "keyboard_up", key, x, y)
            elif "special" in event or "specialup" in event:
                code = int(event.get("special", event.get("specialup")))
                self.callback("special" if "special" in event else "special_up", code, x, y)
            elif "mouse" in event:
                button, state, mx, my = (int(v) for v in event["mouse"])
                if not (button in self.buttons and state == G.GLUT_DOWN):   # a menu button opens its menu
                    self.callback("mouse", button, state, mx, my)
            elif "wheel" in event:
                self.callback("wheel", *[int(v) for v in event["wheel"]])
            elif "motion" in event:
                self.callback("motion", *[int(v) for v in event["motion"]])
            elif "passive" in event:
                self.callback("passive", *[int(v) for v in event["passive"]])
            elif "entry" in event:
                self.callback("entry", int(event["entry"]))
            elif "visibility" in event:
                self.set_visibility(int(event["visibility"]))
            elif "status" in event:
                self.callback("window_status", int(event["status"]))
            elif "menu" in event:
                self.pick_menu(event["menu"], int(event.get("button", G.GLUT_RIGHT_BUTTON)), x, y)
            elif "close" in event:
                self.close()
            elif "reshape" in event:
                w, h = (int(v) for v in event["reshape"])
                self.resize(w, h)
        finally:
            st.modifiers = NO_MODIFIERS

    def set_visibility(self, state):
        """The window shown (GLUT_VISIBLE) or hidden (GLUT_NOT_VISIBLE): the window-status
        callback gets GLUT_FULLY_RETAINED or GLUT_HIDDEN (glutVisibilityFunc's, the
        visibility)."""
        self.visible = state == G.GLUT_VISIBLE
        self.callback("window_status", G.GLUT_FULLY_RETAINED if self.visible else G.GLUT_HIDDEN)
        if self.visible:
            self.redisplay = True

    def pick_menu(self, path, button, x, y):
        """The user picks an entry of the menu on ``button``: the menu status callback with
        GLUT_MENU_IN_USE, the entry's menu callback with its value (that menu and this
        window current), then GLUT_MENU_NOT_IN_USE."""
        menu = self.buttons.get(button)
        if menu is None or menu.destroyed:
            raise ValueError(f"menu event: no menu is attached to mouse button {button} of window {self.id}")
        labels = [path] if isinstance(path, str) else list(path)
        entry_menu, value = menu.find(labels)
        st = self.state
        if st.menu_status is not None:
            self.make_current()
            st.menu_status(G.GLUT_MENU_IN_USE, x, y)
        self.make_current()
        old_menu, st.current_menu = st.current_menu, entry_menu
        try:
            if entry_menu.callback is not None:
                entry_menu.callback(value)
        finally:
            st.current_menu = old_menu if old_menu is None or not old_menu.destroyed else None
        if st.menu_status is not None:
            self.make_current()
            st.menu_status(G.GLUT_MENU_NOT_IN_USE, x, y)

    def close(self):
        """The window manager closes the window: the close callback, then what
        GLUT_ACTION_ON_WINDOW_CLOSE says (the loop ends, by default and with
        GLUT_ACTION_GLUTMAINLOOP_RETURNS; the window goes with GLUT_ACTION_CONTINUE_EXECUTION)."""
        if not self.callback("close"):
            self.callback("wm_close")
        action = self.state.options[G.GLUT_ACTION_ON_WINDOW_CLOSE]
        destroy(self)
        if action != G.GLUT_ACTION_CONTINUE_EXECUTION or not self.state.top_windows():
            self.state.leave = True

    def resize(self, width, height):
        from . import gl
        self.width, self.height = int(width), int(height)
        if self.context is not None:
            self.context = gl.create_context(self.width, self.height,
                                             double_buffered=bool(self.display_mode & G.GLUT_DOUBLE))
        self.reshape()

    def reshape(self):
        from . import gl
        self.reshaped = True
        if not self.callback("reshape", self.width, self.height):
            if self.context is not None:
                self.make_current()
            gl.glViewport(0, 0, self.width, self.height)
        self.redisplay = True

    def display(self):
        """Run the display callback; a program that never swaps (single-buffered) shows its
        frame when the callback returns. Returns True."""
        self._swapped, n = False, len(self.frames)
        self.callback("display")
        if not self._swapped and len(self.frames) == n:
            self.swap()
        return True

    def step(self, events=()):
        """One frame of this window's GLUT loop (every window of its state runs)."""
        return self.state.step(events)

    def swap(self):
        from . import gl
        self._swapped = True
        gl.glFlush()
        gl.swap_buffers()           # a GLUT_DOUBLE window shows its back buffer from now on
        self.image = gl.read_image()
        if self.parent is None and not self.children:
            self.frames.append(self.image)
        else:
            self.top._composed = True

    def compose_frame(self):
        """A top-level window with subwindows: its last image with each visible subwindow's
        pasted at its place (GLUT's x, y from the parent's top left), once a frame shows."""
        if not self._composed:
            return
        self._composed = False
        import numpy as np
        base = (self.image if self.image is not None else np.zeros((self.height, self.width, 4), np.uint8)).copy()
        _paste_children(self, base, 0, 0)
        self.frames.append(base)


def _paste_children(window, image, ox, oy):
    for child in window.children:
        if child.destroyed or not child.visible or child.image is None:
            continue
        x, y = ox + child.x, oy + child.y
        h, w = child.image.shape[:2]
        x0, y0, x1, y1 = max(x, 0), max(y, 0), min(x + w, image.shape[1]), min(y + h, image.shape[0])
        if x1 > x0 and y1 > y0:
            image[y0:y1, x0:x1] = child.image[y0 - y:y1 - y, x0 - x:x1 - x]
        _paste_children(child, image, x, y)


class Menu:
    """A GLUT pop-up menu: entries ``(label, value)`` and submenu entries ``(label, Menu)``,
    and the callback that gets the value of the entry picked."""

    def __init__(self, state, callback):
        self.state = state
        self.id = state.new_menu_id()
        self.callback = callback
        self.entries = []                         # [label, int value or Menu]
        self.destroyed = False
        self.data = None
        state.menus[self.id] = self

    def find(self, labels):
        """The menu holding the entry at the path ``labels`` and the entry's value."""
        menu = self
        for k, label in enumerate(labels):
            match = [v for l, v in menu.entries if l == label]
            if not match:
                raise ValueError(f"menu event: menu {menu.id} has no entry {label!r} "
                                 f"(it has {[l for l, _ in menu.entries]})")
            value = match[0]
            last = k == len(labels) - 1
            if isinstance(value, Menu) == last:
                raise ValueError(f"menu event: {label!r} is {'a submenu' if last else 'an entry, not a submenu'}")
            if last:
                return menu, value
            menu = value
        raise ValueError("menu event: an empty menu path")


_LOCAL = threading.local()


def state():
    """The calling thread's GLUT state (made on first use)."""
    st = getattr(_LOCAL, "state", None)
    if st is None:
        st = _LOCAL.state = GlutState()
    return st


def create(title, parent=None):
    """A new window in this thread's GLUT with its own softgl context, made current."""
    from . import gl
    st = state()
    w = Window(st, parent)
    w.title = w.icon_title = title
    w.context = gl.create_context(w.width, w.height, double_buffered=bool(w.display_mode & G.GLUT_DOUBLE))
    w.created = True
    w.make_current()
    return w


def destroy(window):
    """Destroy ``window`` and its subwindows (GLUT: the current window is then none)."""
    for child in list(window.children):
        destroy(child)
    window.destroyed = True
    st = window.state
    st.windows.pop(window.id, None)
    if window.parent is not None and window in window.parent.children:
        window.parent.children.remove(window)
    if st.current is window:
        st.current = None


def reset():
    """Forget this thread's GLUT (a fresh glutInit), for running several programs in one process."""
    _LOCAL.state = GlutState()


def __getattr__(name):
    # ``glut_window.window``: the window this thread's last loop ran (whose frames it showed),
    # else its main window, else its current one
    if name == "window":
        st = state()
        for w in (st.last_main, st.main_window(), st.current):
            if w is not None:
                return w
        return Window()
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def run(frames=1, events=(), out=None, win=None):
    """Run this thread's GLUT windows offscreen for ``frames`` frames (fewer if the program
    calls glutLeaveMainLoop or its window is closed); ``events`` is a list of dicts with an
    optional ``"frame"`` (the frame whose start runs it, default 0) and one of the event
    forms of :meth:`Window.dispatch`. Returns the frames the main window showed, (H, W, 4)
    uint8 each. ``win`` runs another :class:`Window`'s state (a test's, on another GL)."""
    st = win.state if win is not None else state()
    w = win or st.main_window()
    if w is None or not w.created:
        raise RuntimeError("glutMainLoop: no window; call glutCreateWindow first")
    if "display" not in w.callbacks:
        raise RuntimeError("glutMainLoop: no display callback; call glutDisplayFunc first")
    pending = sorted(events, key=lambda e: e.get("frame", 0))
    st.last_main, st.leave, st.in_main_loop = w, False, True
    start = len(w.frames)
    try:
        with st.active():
            first_reshape(st, w)
        for k in range(frames):
            now = [e for e in pending if e.get("frame", 0) <= k]
            pending = [e for e in pending if e.get("frame", 0) > k]
            st.step(now)
            if st.leave:
                break
    finally:
        st.in_main_loop = False
    shown = w.frames[start:]
    if out:
        write_frames(shown, out)
    return shown


def first_reshape(st, main):
    """What every window gets when the loop first shows it, as freeglut on X11 does: a
    reshape, then the window-status (visibility) callback saying it is visible."""
    windows = [main] + [x for x in st.windows.values() if x is not main]
    for x in windows:
        if not x.reshaped and not x.destroyed:
            x.reshape()
            if x.visible:
                x.callback("window_status", G.GLUT_FULLY_RETAINED)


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
            raise FileExistsError(f"{_setting('SOFTGL_GLUT_OUT', out)} is a file, not a folder")
        old = _existing_frames(folder)
        if old and not force:
            raise FileExistsError(f"{folder} already holds {_count(len(old), 'frame')} ({old[0].name}...); remove them, "
                                  f"give {_setting('SOFTGL_GLUT_OUT')} another folder, or {_setting('SOFTGL_GLUT_FORCE')} "
                                  "to replace them")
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


# how the settings are named in messages: the environment variables, or the options of the
# command that set them (`softgl run` puts its own: --frames, --events, --out, --force)
SETTING_NAMES = {"program": "softgl glut", "SOFTGL_GLUT_FRAMES": "SOFTGL_GLUT_FRAMES",
                 "SOFTGL_GLUT_EVENTS": "SOFTGL_GLUT_EVENTS", "SOFTGL_GLUT_OUT": "SOFTGL_GLUT_OUT",
                 "SOFTGL_GLUT_FORCE": "SOFTGL_GLUT_FORCE=1"}


def _setting(var, value=None):
    """``var`` as the user set it: ``SOFTGL_GLUT_OUT=x``, or ``--out x`` under softgl run."""
    name = SETTING_NAMES[var]
    if value is None:
        return name
    return f"{name} {value}" if name.startswith("--") else f"{name}={value}"


EVENT_KINDS = ("key", "keyup", "special", "specialup", "mouse", "wheel", "motion", "passive", "entry",
               "visibility", "status", "reshape", "close", "menu")
EVENT_OPTIONS = {"frame", "x", "y", "window", "modifiers", "button"}


# an event's value: the number of whole numbers in its list, or the kind of its one value
EVENT_LISTS = {"mouse": "[button, state, x, y]", "wheel": "[wheel, direction, x, y]", "motion": "[x, y]",
               "passive": "[x, y]", "reshape": "[width, height]"}
EVENT_NUMBERS = {"special", "specialup", "entry", "visibility", "status", "frame", "x", "y", "window",
                 "modifiers", "button"}


def _whole(v):
    return isinstance(v, int) and not isinstance(v, bool)


def event_error(e):
    """What is wrong with one offscreen event (a dict), or None."""
    kinds = [k for k in e if k in EVENT_KINDS]
    unknown = sorted(set(e) - set(EVENT_KINDS) - EVENT_OPTIONS)
    if len(kinds) != 1 or unknown:
        return (f"each event needs exactly one of {', '.join(EVENT_KINDS)} (and optionally "
                f"{', '.join(sorted(EVENT_OPTIONS))})")
    kind = kinds[0]
    for name in EVENT_NUMBERS & set(e):
        if not _whole(e[name]):
            return f"{name} must be a whole number"
    if e.get("frame", 0) < 0:
        return "frame must be a whole number >= 0"
    if e.get("window", 1) < 1:
        return "window must be a whole number >= 1"
    if kind in EVENT_LISTS:
        v = e[kind]
        if not (isinstance(v, list) and len(v) == EVENT_LISTS[kind].count(",") + 1 and all(map(_whole, v))):
            return f"{kind} is {EVENT_LISTS[kind]}, whole numbers"
        if kind == "reshape" and not all(1 <= n <= 16384 for n in v):
            return "reshape's width and height must be from 1 to 16384"
    elif kind in ("key", "keyup"):
        v = e[kind]
        if not ((isinstance(v, str) and len(v) == 1 and ord(v) < 256) or (_whole(v) and 0 <= v < 256)):
            return f"{kind} is one character (or its code, 0 to 255), such as \"a\""
    elif kind == "close" and e[kind] is not True:
        return "close is true"
    elif kind == "menu":
        menu = e[kind]
        if not (isinstance(menu, str) or (isinstance(menu, list) and menu and all(isinstance(m, str) for m in menu))):
            return ("menu is an entry's label or a list of labels (submenus, then the entry), "
                    "such as {\"menu\": [\"Colour\", \"Red\"]}")
    return None


def _bad_setting(message):
    print(f"{SETTING_NAMES['program']}: error: {message}", file=sys.stderr, flush=True)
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
        _bad_setting(f"{_setting('SOFTGL_GLUT_FRAMES')} must be a whole number from 1 to 100000, got {text!r}")
    text = os.environ.get("SOFTGL_GLUT_EVENTS", "[]")
    try:
        events = json.loads(text)
    except ValueError as e:
        _bad_setting(f"{_setting('SOFTGL_GLUT_EVENTS')} is not JSON ({e}); it is a list such as "
                     '[{"frame": 2, "key": "w"}, {"frame": 5, "special": 100}]')
    if not isinstance(events, list) or not all(isinstance(e, dict) for e in events):
        _bad_setting(f"{_setting('SOFTGL_GLUT_EVENTS')} must be a JSON list of objects, such as "
                     '[{"frame": 2, "key": "w"}]')
    for e in events:
        error = event_error(e)
        if error:
            _bad_setting(f"{_setting('SOFTGL_GLUT_EVENTS')}: {error}; got {json.dumps(e)}")
        if e.get("frame", 0) >= frames:
            _bad_setting(f"{_setting('SOFTGL_GLUT_EVENTS')}: an event at frame {e['frame']} never happens: "
                         f"{_setting('SOFTGL_GLUT_FRAMES', frames)} shows frames 0 to {frames - 1}")
    return frames, events


def _offscreen():
    frames, events = _offscreen_settings()
    folder = _offscreen_folder()
    main = state().main_window()
    start = len(main.frames) if main is not None else 0
    ended = None
    try:
        shown = run(frames, events)
    except SystemExit as e:          # sys.exit in a callback: the frames shown so far are still written
        ended, shown = e, (main.frames[start:] if main is not None else [])
    _write_offscreen(shown, folder, frames, ended)


def _offscreen_folder():
    """The folder the offscreen frames go to (None: SOFTGL_GLUT_OUT=none), checked before
    the program runs; a refused folder is one line on stderr and exit 2."""
    out = os.environ.get("SOFTGL_GLUT_OUT") or None
    if out is not None and out.lower() == "none":
        return None
    try:
        return frames_folder(out, force=os.environ.get("SOFTGL_GLUT_FORCE", "0") == "1")
    except FileExistsError as e:
        print(f"{SETTING_NAMES['program']}: error: {e}", file=sys.stderr, flush=True)
        raise SystemExit(EXIT_BAD_INPUT) from None


def _write_offscreen(shown, folder, frames, ended=None):
    """Write the frames shown; ``ended`` is the SystemExit the program raised, raised again
    once they are written."""
    if folder is None:
        if ended is not None:
            raise ended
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
          f"{_count(frames, 'loop frame')}{'; the program exited' if ended is not None else ''})",
          file=sys.stderr, flush=True)
    if ended is not None:
        raise ended


def loop_event():
    """glutMainLoopEvent: one frame of the loop for a program that runs its own. Offscreen,
    the first call reads SOFTGL_GLUT_FRAMES and SOFTGL_GLUT_EVENTS as glutMainLoop does,
    each call runs the next frame (with its events), and the call that runs the last frame
    (or the first after glutLeaveMainLoop or a close) writes the frames and ends the program
    (exit 0): its own loop has no other end. In view mode the first call runs the loop in
    the page as glutMainLoop does (the program's own loop body no longer runs)."""
    st = state()
    w = st.main_window()
    if w is None:
        raise RuntimeError("glutMainLoopEvent: no window; call glutCreateWindow first")
    if os.environ.get("SOFTGL_GLUT", "view") != "offscreen":
        # the page runs the loop itself, frame by frame as the browser asks: the program's own
        # loop is handed over to it until the viewer is stopped
        main_loop()
        raise SystemExit(0)
    loop = getattr(st, "event_loop", None)
    if loop is None:
        frames, events = _offscreen_settings()
        loop = st.event_loop = {"frame": 0, "frames": frames, "start": len(w.frames),
                                "pending": sorted(events, key=lambda e: e.get("frame", 0)),
                                "folder": _offscreen_folder()}
        st.last_main = w
        with st.active():
            first_reshape(st, w)
    k = loop["frame"]
    now = [e for e in loop["pending"] if e.get("frame", 0) <= k]
    loop["pending"] = [e for e in loop["pending"] if e.get("frame", 0) > k]
    st.step(now)
    loop["frame"] += 1
    if loop["frame"] >= loop["frames"] or st.leave:
        _write_offscreen(w.frames[loop["start"]:], loop["folder"], loop["frame"])
        raise SystemExit(0)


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
    st = state()
    if st.main_window() is None:
        raise RuntimeError("glutMainLoop: no window; call glutCreateWindow first")
    st.last_main, st.in_main_loop = st.main_window(), True
    serve_glut(st.main_window())
