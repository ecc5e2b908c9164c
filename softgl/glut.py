"""GLUT for softgl, as freeglut 3 offers it, with PyOpenGL's OpenGL.GLUT names.

A program written for PyOpenGL's GLUT runs with ``from softgl import gl, glu, glut`` in
place of its imports (or ``from softgl.glut import *``):

- windows and subwindows, each with its own softgl context, their callbacks and the
  event loop, run offscreen or in the ``softgl view`` page (:mod:`softgl.glut_window`);
  GLUT's state is per thread, as GL's current context is;
- menus, attached to mouse buttons (offscreen, picked by ``menu`` events);
- glutGet, glutDeviceGet, glutLayerGet, glutGetModifiers and glutSetOption, answered as
  freeglut answers them;
- the bitmap and stroke fonts (:mod:`softgl.glut_fonts`, freeglut's own tables);
- GLUT's shapes (``glutSolidTeapot`` and friends, :mod:`softgl.shapes.glut_solids`),
  drawn with the current colour, material and state.

What softgl has no device for (game mode, overlays, colour maps, video resizing, joystick,
spaceball, dials, tablet) is accepted and answered as freeglut answers when the device is
absent. Bad arguments (a wrong font handle, an unknown window, menu or query, a
callback that is not callable) raise ValueError, TypeError or RuntimeError naming the call.
"""
import sys

import numpy as np

from . import _glut_enums as G, gl, glut_fonts, glut_window as _w
from .gl.bitmap import bitmap_run
from .shapes import glut_solids
from ._glut_enums import *  # noqa: F401,F403


# --- initialisation ---------------------------------------------------------------------

def _state():
    return _w.state()


def _window(call):
    """The current window, or a RuntimeError naming the call."""
    w = _w.state().current
    if w is None or w.destroyed:
        raise RuntimeError(f"{call}: no current window; call glutCreateWindow (or glutSetWindow) first")
    return w


def _int(v, call, what="argument"):
    if isinstance(v, bool) or not isinstance(v, (int, np.integer)):
        try:
            if float(v) != int(v):
                raise ValueError
        except (TypeError, ValueError):
            raise ValueError(f"{call}: {what} must be a whole number, got {v!r}") from None
    return int(v)


def _text(v, call):
    if isinstance(v, (bytes, bytearray)):
        return bytes(v).decode("latin-1")
    if isinstance(v, str):
        return v
    raise ValueError(f"{call}: needs a str or bytes string, got {type(v).__name__}")


def glutInit(*args):
    """Start GLUT in this thread (its windows, menus and settings are this thread's, as GL's
    current context is); returns the arguments (GLUT would remove the ones it reads)."""
    _w.reset()
    _w.state().initialised = True
    return list(args[0]) if len(args) == 1 and isinstance(args[0], (list, tuple)) else list(args)


def glutInitDisplayMode(mode):
    _state().display_mode = _int(mode, "glutInitDisplayMode", "mode")


def glutInitDisplayString(string):
    """Accepted as freeglut does; the words that name a mode (rgba, double, depth,
    stencil, ...) set the display mode glutGet(G.GLUT_INIT_DISPLAY_MODE) answers."""
    text = _text(string, "glutInitDisplayString")
    st = _state()
    st.display_string = text
    words = {"rgba": G.GLUT_RGBA, "rgb": G.GLUT_RGB, "index": G.GLUT_INDEX, "luminance": G.GLUT_LUMINANCE,
             "single": G.GLUT_SINGLE, "double": G.GLUT_DOUBLE, "depth": G.GLUT_DEPTH,
             "stencil": G.GLUT_STENCIL, "alpha": G.GLUT_ALPHA, "acc": G.GLUT_ACCUM, "samples": G.GLUT_MULTISAMPLE,
             "stereo": G.GLUT_STEREO}
    mode = 0
    for word in text.split():
        name = word.split("=")[0].split("<")[0].split(">")[0].split("~")[0].lower()
        mode |= words.get(name, 0)
    st.display_mode = mode


def glutInitWindowSize(width, height):
    if int(width) < 1 or int(height) < 1 or int(width) > 16384 or int(height) > 16384:
        raise ValueError(f"glutInitWindowSize: size must be 1 to 16384 each, got {width}x{height}")
    _state().init_size = (int(width), int(height))


def glutInitWindowPosition(x, y):
    """The next window's place on the (virtual) screen, from its top left."""
    st = _state()
    st.init_position = (_int(x, "glutInitWindowPosition", "x"), _int(y, "glutInitWindowPosition", "y"))


def glutInitContextVersion(major, minor):
    """Accepted (softgl is a GL 2.1 compatibility context whatever is asked); glutGet
    answers it back as freeglut does."""
    _state().context_version = (_int(major, "glutInitContextVersion"), _int(minor, "glutInitContextVersion"))


def glutInitContextFlags(flags):
    _state().context_flags = _int(flags, "glutInitContextFlags")


def glutInitContextProfile(profile):
    _state().context_profile = _int(profile, "glutInitContextProfile")


# --- windows ----------------------------------------------------------------------------

def glutCreateWindow(title=b"softgl"):
    """Create a top-level window with its own softgl context of the window's size, made
    current (window and context). Returns its id (1 for the first)."""
    st = _state()
    st.initialised = True
    return _w.create(_text(title, "glutCreateWindow")).id


def glutCreateSubWindow(window, x, y, width, height):
    """A subwindow of ``window`` at (x, y) from its top left, with its own context; its
    frames are pasted into the parent's. Returns its id."""
    parent = _window_by_id(window, "glutCreateSubWindow")
    width, height = _int(width, "glutCreateSubWindow", "width"), _int(height, "glutCreateSubWindow", "height")
    if not (1 <= width <= 16384 and 1 <= height <= 16384):
        raise ValueError(f"glutCreateSubWindow: size must be 1 to 16384 each, got {width}x{height}")
    st = _state()
    saved = st.init_size
    st.init_size = (width, height)
    try:
        w = _w.create(parent.title, parent)
    finally:
        st.init_size = saved
    w.x, w.y = _int(x, "glutCreateSubWindow", "x"), _int(y, "glutCreateSubWindow", "y")
    w.display_mode = parent.display_mode
    return w.id


def _window_by_id(window, call):
    w = _state().windows.get(_int(window, call, "window"))
    if w is None or w.destroyed:
        raise ValueError(f"{call}: no window {window} (windows: {sorted(_state().windows)})")
    return w


def glutDestroyWindow(window):
    """Destroy a window and its subwindows; the loop ends when no top-level window is left."""
    w = _window_by_id(window, "glutDestroyWindow")
    _w.destroy(w)
    st = _state()
    if st.in_main_loop and not st.top_windows():
        st.leave = True


def glutSetWindow(window):
    """Make a window (and its GL context) current in this thread."""
    _window_by_id(window, "glutSetWindow").make_current()


def glutGetWindow():
    """The current window's id, 0 if none."""
    w = _state().current
    return w.id if w is not None and not w.destroyed else 0


def glutSetWindowTitle(title):
    _window("glutSetWindowTitle").title = _text(title, "glutSetWindowTitle")


def glutSetIconTitle(title):
    _window("glutSetIconTitle").icon_title = _text(title, "glutSetIconTitle")


def glutPositionWindow(x, y):
    w = _window("glutPositionWindow")
    w.x, w.y = _int(x, "glutPositionWindow", "x"), _int(y, "glutPositionWindow", "y")
    w.full_screen = False
    w.top._composed = w.parent is not None or w.top._composed


def glutReshapeWindow(width, height):
    """Resize the current window: a new framebuffer of that size, then the reshape
    callback and a redisplay (freeglut's order; its context state is kept)."""
    w = _window("glutReshapeWindow")
    width, height = _int(width, "glutReshapeWindow", "width"), _int(height, "glutReshapeWindow", "height")
    if not (1 <= width <= 16384 and 1 <= height <= 16384):
        raise ValueError(f"glutReshapeWindow: size must be 1 to 16384 each, got {width}x{height}")
    w.full_screen = False
    _resize(w, width, height)


def _resize(w, width, height):
    """A window's framebuffer to a new size, keeping its GL state (GLUT resizes the window,
    not the context)."""
    from .core.framebuffer import Framebuffer
    w.width, w.height = width, height
    if w.context is not None:
        c = w.context
        c._fb = Framebuffer(width, height)
    w.reshape()


def glutFullScreen():
    """The current top-level window as large as the (virtual) screen."""
    w = _window("glutFullScreen")
    if w.parent is None and not w.full_screen:
        w.saved_geometry = (w.x, w.y, w.width, w.height)
        w.x, w.y = 0, 0
        _resize(w, *_w.SCREEN_SIZE)
        w.full_screen = True


def glutFullScreenToggle():
    w = _window("glutFullScreenToggle")
    if not w.full_screen:
        glutFullScreen()
    elif getattr(w, "saved_geometry", None):
        x, y, width, height = w.saved_geometry
        w.x, w.y, w.full_screen = x, y, False
        _resize(w, width, height)


def glutPushWindow():
    """Accepted: offscreen windows have no stacking order."""
    _window("glutPushWindow")


def glutPopWindow():
    """Accepted: offscreen windows have no stacking order."""
    _window("glutPopWindow")


def glutShowWindow():
    w = _window("glutShowWindow")
    w.iconic = False
    if not w.visible:
        w.set_visibility(G.GLUT_VISIBLE)


def glutHideWindow():
    w = _window("glutHideWindow")
    if w.visible:
        w.set_visibility(G.GLUT_NOT_VISIBLE)


def glutIconifyWindow():
    w = _window("glutIconifyWindow")
    w.iconic = True
    if w.visible:
        w.set_visibility(G.GLUT_NOT_VISIBLE)


def glutSetCursor(cursor):
    _window("glutSetCursor").cursor = _int(cursor, "glutSetCursor", "cursor")


def glutWarpPointer(x, y):
    """Accepted: there is no pointer to move offscreen."""
    _window("glutWarpPointer")
    _int(x, "glutWarpPointer", "x"), _int(y, "glutWarpPointer", "y")


def glutSetWindowData(data):
    _window("glutSetWindowData").data = data


def glutGetWindowData():
    return _window("glutGetWindowData").data


def glutPostRedisplay():
    _window("glutPostRedisplay").redisplay = True


def glutPostWindowRedisplay(window):
    _window_by_id(window, "glutPostWindowRedisplay").redisplay = True


def glutSwapBuffers():
    _window("glutSwapBuffers").swap()


# --- callbacks ----------------------------------------------------------------------------

def _callback(name, glut_name):
    def register(func):
        if func is not None and not callable(func):
            raise TypeError(f"{glut_name} needs a function or None, got {type(func).__name__}")
        w = _window(glut_name)
        if func is None:
            w.callbacks.pop(name, None)
        else:
            w.callbacks[name] = func
    register.__name__ = register.__qualname__ = glut_name
    register.__doc__ = f"Set the current window's {name.replace('_', ' ')} callback (None removes it)."
    return register


glutDisplayFunc = _callback("display", "glutDisplayFunc")
glutReshapeFunc = _callback("reshape", "glutReshapeFunc")
glutKeyboardFunc = _callback("keyboard", "glutKeyboardFunc")
glutKeyboardUpFunc = _callback("keyboard_up", "glutKeyboardUpFunc")
glutSpecialFunc = _callback("special", "glutSpecialFunc")
glutSpecialUpFunc = _callback("special_up", "glutSpecialUpFunc")
glutMouseFunc = _callback("mouse", "glutMouseFunc")
glutMouseWheelFunc = _callback("wheel", "glutMouseWheelFunc")
glutMotionFunc = _callback("motion", "glutMotionFunc")
glutPassiveMotionFunc = _callback("passive", "glutPassiveMotionFunc")
glutEntryFunc = _callback("entry", "glutEntryFunc")
glutWindowStatusFunc = _callback("window_status", "glutWindowStatusFunc")


def glutVisibilityFunc(func):
    """``func(G.GLUT_VISIBLE or G.GLUT_NOT_VISIBLE)``: as in freeglut 3, the window-status
    callback (the last of the two set wins) told visible for G.GLUT_FULLY_RETAINED and
    G.GLUT_PARTIALLY_RETAINED, not visible for G.GLUT_HIDDEN and G.GLUT_FULLY_COVERED. The loop
    calls it with G.GLUT_VISIBLE when it first shows the window (the classic GLUT demos start
    their idle function there)."""
    if func is not None and not callable(func):
        raise TypeError(f"glutVisibilityFunc needs a function or None, got {type(func).__name__}")

    def status(state):
        func(G.GLUT_VISIBLE if state in (G.GLUT_FULLY_RETAINED, G.GLUT_PARTIALLY_RETAINED)
             else G.GLUT_NOT_VISIBLE)
    glutWindowStatusFunc(None if func is None else status)
glutCloseFunc = _callback("close", "glutCloseFunc")
glutWMCloseFunc = _callback("wm_close", "glutWMCloseFunc")
glutOverlayDisplayFunc = _callback("overlay_display", "glutOverlayDisplayFunc")
# devices softgl has none of (freeglut's answers: glutDeviceGet says they are absent); the
# callbacks are kept and never called
_joystick_callback = _callback("joystick", "glutJoystickFunc")
glutSpaceballMotionFunc = _callback("spaceball_motion", "glutSpaceballMotionFunc")
glutSpaceballRotateFunc = _callback("spaceball_rotate", "glutSpaceballRotateFunc")
glutSpaceballButtonFunc = _callback("spaceball_button", "glutSpaceballButtonFunc")
glutButtonBoxFunc = _callback("button_box", "glutButtonBoxFunc")
glutDialsFunc = _callback("dials", "glutDialsFunc")
glutTabletMotionFunc = _callback("tablet_motion", "glutTabletMotionFunc")
glutTabletButtonFunc = _callback("tablet_button", "glutTabletButtonFunc")


def glutJoystickFunc(func, poll_interval):
    """Kept and never called: there is no joystick (glutDeviceGet(G.GLUT_HAS_JOYSTICK) is 0)."""
    _int(poll_interval, "glutJoystickFunc", "poll_interval")
    _joystick_callback(func)


def glutForceJoystickFunc():
    """Accepted: there is no joystick to poll."""


def glutIdleFunc(func):
    """The function the loop calls every frame (GLUT's idle callback is global), or None."""
    if func is not None and not callable(func):
        raise TypeError(f"glutIdleFunc needs a function or None, got {type(func).__name__}")
    _state().idle = func


def glutTimerFunc(ms, func, value):
    """Call ``func(value)`` once, ``ms`` milliseconds (of the loop's virtual time) from now."""
    if not callable(func):
        raise TypeError(f"glutTimerFunc needs a function, got {type(func).__name__}")
    _state().add_timer(ms, func, value)


def glutMenuStatusFunc(func):
    """``func(status, x, y)`` when a menu opens (G.GLUT_MENU_IN_USE) and closes (G.GLUT_MENU_NOT_IN_USE)."""
    if func is not None and not callable(func):
        raise TypeError(f"glutMenuStatusFunc needs a function or None, got {type(func).__name__}")
    _state().menu_status = func


def glutMenuStateFunc(func):
    """GLUT 2's ``func(status)`` form of glutMenuStatusFunc."""
    if func is not None and not callable(func):
        raise TypeError(f"glutMenuStateFunc needs a function or None, got {type(func).__name__}")
    _state().menu_status = None if func is None else (lambda status, x, y: func(status))


def glutSetKeyRepeat(mode):
    mode = _int(mode, "glutSetKeyRepeat", "mode")
    if mode not in (G.GLUT_KEY_REPEAT_OFF, G.GLUT_KEY_REPEAT_ON, G.GLUT_KEY_REPEAT_DEFAULT):
        raise ValueError(f"glutSetKeyRepeat: mode must be G.GLUT_KEY_REPEAT_OFF, _ON or _DEFAULT, got {mode}")
    _state().key_repeat = mode


def glutIgnoreKeyRepeat(ignore):
    _state().ignore_key_repeat = bool(ignore)


# --- menus --------------------------------------------------------------------------------

def _menu(call):
    m = _state().current_menu
    if m is None or m.destroyed:
        raise RuntimeError(f"{call}: no current menu; call glutCreateMenu (or glutSetMenu) first")
    return m


def _menu_by_id(menu, call):
    m = _state().menus.get(_int(menu, call, "menu"))
    if m is None or m.destroyed:
        raise ValueError(f"{call}: no menu {menu} (menus: {sorted(_state().menus)})")
    return m


def _item(m, item, call):
    item = _int(item, call, "item")
    if not 1 <= item <= len(m.entries):
        raise ValueError(f"{call}: menu {m.id} has items 1 to {len(m.entries)}, got {item}")
    return item - 1


def glutCreateMenu(func):
    """A new pop-up menu whose entries call ``func(value)``, made the current menu; returns its id."""
    if not callable(func):
        raise TypeError(f"glutCreateMenu needs a function, got {type(func).__name__}")
    st = _state()
    m = _w.Menu(st, func)
    st.current_menu = m
    return m.id


def glutDestroyMenu(menu):
    m = _menu_by_id(menu, "glutDestroyMenu")
    st = _state()
    destroyed = getattr(m, "on_destroy", None) or getattr(st, "menu_destroy", None)
    if destroyed is not None:
        old, st.current_menu = st.current_menu, m
        try:
            destroyed()
        finally:
            st.current_menu = old
    m.destroyed = True
    st.menus.pop(m.id, None)
    for w in st.windows.values():
        for button in [b for b, x in w.buttons.items() if x is m]:
            del w.buttons[button]
    if st.current_menu is m:
        st.current_menu = None


def glutMenuDestroyFunc(func):
    """``func()`` when the current menu is destroyed (freeglut 3)."""
    if func is not None and not callable(func):
        raise TypeError(f"glutMenuDestroyFunc needs a function or None, got {type(func).__name__}")
    _menu("glutMenuDestroyFunc").on_destroy = func


def glutGetMenu():
    m = _state().current_menu
    return m.id if m is not None and not m.destroyed else 0


def glutSetMenu(menu):
    _state().current_menu = _menu_by_id(menu, "glutSetMenu")


def glutAddMenuEntry(label, value):
    _menu("glutAddMenuEntry").entries.append([_text(label, "glutAddMenuEntry"),
                                              _int(value, "glutAddMenuEntry", "value")])


def glutAddSubMenu(label, submenu):
    m = _menu("glutAddSubMenu")
    m.entries.append([_text(label, "glutAddSubMenu"), _menu_by_id(submenu, "glutAddSubMenu")])


def glutChangeToMenuEntry(item, label, value):
    m = _menu("glutChangeToMenuEntry")
    m.entries[_item(m, item, "glutChangeToMenuEntry")] = [_text(label, "glutChangeToMenuEntry"),
                                                          _int(value, "glutChangeToMenuEntry", "value")]


def glutChangeToSubMenu(item, label, submenu):
    m = _menu("glutChangeToSubMenu")
    m.entries[_item(m, item, "glutChangeToSubMenu")] = [_text(label, "glutChangeToSubMenu"),
                                                        _menu_by_id(submenu, "glutChangeToSubMenu")]


def glutRemoveMenuItem(item):
    m = _menu("glutRemoveMenuItem")
    del m.entries[_item(m, item, "glutRemoveMenuItem")]


def _button(button, call):
    button = _int(button, call, "button")
    if button not in (G.GLUT_LEFT_BUTTON, G.GLUT_MIDDLE_BUTTON, G.GLUT_RIGHT_BUTTON):
        raise ValueError(f"{call}: button must be G.GLUT_LEFT_BUTTON, G.GLUT_MIDDLE_BUTTON or G.GLUT_RIGHT_BUTTON, "
                         f"got {button}")
    return button


def glutAttachMenu(button):
    """Attach the current menu to a mouse button of the current window (offscreen, a
    ``{"menu": ...}`` event picks an entry; see softgl.glut_window)."""
    w = _window("glutAttachMenu")
    w.buttons[_button(button, "glutAttachMenu")] = _menu("glutAttachMenu")


def glutDetachMenu(button):
    w = _window("glutDetachMenu")
    w.buttons.pop(_button(button, "glutDetachMenu"), None)


def glutSetMenuData(data):
    _menu("glutSetMenuData").data = data


def glutGetMenuData():
    return _menu("glutGetMenuData").data


# --- state --------------------------------------------------------------------------------

# PyOpenGL numbers G.GLUT_FULL_SCREEN and G.GLUT_DIRECT_RENDERING 1, which freeglut does not know
# (it answers glutGet(1) with -1); freeglut's own numbers for them
PYOPENGL_MISNUMBERED = 1
FREEGLUT_FULL_SCREEN = 0x01FF
FREEGLUT_DIRECT_RENDERING = 0x01FE


def glutGet(what):
    """GLUT's state, as freeglut 3 answers it (GL sizes are softgl's: RGBA8, 24-bit depth,
    8-bit stencil, no accumulation buffer, one sample)."""
    what = _int(what, "glutGet", "what")
    if what == PYOPENGL_MISNUMBERED:
        return -1
    st = _state()
    w = st.current if st.current is not None and not st.current.destroyed else None
    general = {
        G.GLUT_INIT_STATE: int(st.initialised), G.GLUT_ELAPSED_TIME: int(st.time_ms),
        G.GLUT_SCREEN_WIDTH: _w.SCREEN_SIZE[0], G.GLUT_SCREEN_HEIGHT: _w.SCREEN_SIZE[1],
        G.GLUT_SCREEN_WIDTH_MM: _w.SCREEN_MM[0], G.GLUT_SCREEN_HEIGHT_MM: _w.SCREEN_MM[1],
        G.GLUT_INIT_WINDOW_X: st.init_position[0], G.GLUT_INIT_WINDOW_Y: st.init_position[1],
        G.GLUT_INIT_WINDOW_WIDTH: st.init_size[0], G.GLUT_INIT_WINDOW_HEIGHT: st.init_size[1],
        G.GLUT_INIT_DISPLAY_MODE: st.display_mode,
        G.GLUT_INIT_MAJOR_VERSION: st.context_version[0], G.GLUT_INIT_MINOR_VERSION: st.context_version[1],
        G.GLUT_INIT_FLAGS: st.context_flags, G.GLUT_INIT_PROFILE: st.context_profile,
        G.GLUT_DISPLAY_MODE_POSSIBLE: 1,
        G.GLUT_MENU_NUM_ITEMS: 0 if st.current_menu is None else len(st.current_menu.entries),
        G.GLUT_WINDOW_FORMAT_ID: 0 if w is None else 1, FREEGLUT_FULL_SCREEN: int(bool(w and w.full_screen)),
    }
    if what in general:
        return general[what]
    if what in st.options:
        return st.options[what]
    if what in (G.GLUT_WINDOW_X, G.GLUT_WINDOW_Y, G.GLUT_WINDOW_WIDTH, G.GLUT_WINDOW_HEIGHT):
        if w is None:
            return 0
        # a window placed by the window manager (glutInitWindowPosition(-1, -1)) is at 0, 0
        return {G.GLUT_WINDOW_X: max(w.x, 0), G.GLUT_WINDOW_Y: max(w.y, 0),
                G.GLUT_WINDOW_WIDTH: w.width, G.GLUT_WINDOW_HEIGHT: w.height}[what]
    mode = 0 if w is None else w.display_mode
    gl_sizes = {
        G.GLUT_WINDOW_RED_SIZE: 8, G.GLUT_WINDOW_GREEN_SIZE: 8, G.GLUT_WINDOW_BLUE_SIZE: 8,
        G.GLUT_WINDOW_ALPHA_SIZE: 8, G.GLUT_WINDOW_BUFFER_SIZE: 32, G.GLUT_WINDOW_DEPTH_SIZE: 24,
        G.GLUT_WINDOW_STENCIL_SIZE: 8, G.GLUT_WINDOW_ACCUM_RED_SIZE: 0, G.GLUT_WINDOW_ACCUM_GREEN_SIZE: 0,
        G.GLUT_WINDOW_ACCUM_BLUE_SIZE: 0, G.GLUT_WINDOW_ACCUM_ALPHA_SIZE: 0, G.GLUT_WINDOW_NUM_SAMPLES: 0,
        G.GLUT_WINDOW_DOUBLEBUFFER: int(bool(mode & G.GLUT_DOUBLE)), G.GLUT_WINDOW_RGBA: 1,
        G.GLUT_WINDOW_STEREO: 0, G.GLUT_WINDOW_COLORMAP_SIZE: 0, G.GLUT_WINDOW_BORDER_WIDTH: 0,
        G.GLUT_WINDOW_HEADER_HEIGHT: 0,
        G.GLUT_WINDOW_PARENT: 0 if w is None or w.parent is None else w.parent.id,
        G.GLUT_WINDOW_NUM_CHILDREN: 0 if w is None else len(w.children),
        G.GLUT_WINDOW_CURSOR: G.GLUT_CURSOR_INHERIT if w is None else w.cursor,
    }
    if what in gl_sizes:
        return 0 if w is None else gl_sizes[what]
    raise ValueError(f"glutGet: unknown state {what:#x} (freeglut warns and answers -1)")


def glutDeviceGet(what):
    """The input devices: a keyboard and a three-button mouse, no joystick, spaceball,
    dials, button box or tablet, answered as freeglut 3.4 answers when they are absent
    (its odd joystick and spaceball counts included)."""
    what = _int(what, "glutDeviceGet", "what")
    st = _state()
    answers = {
        G.GLUT_HAS_KEYBOARD: 1, G.GLUT_HAS_MOUSE: 1, G.GLUT_NUM_MOUSE_BUTTONS: 3,
        G.GLUT_HAS_SPACEBALL: 0, G.GLUT_HAS_DIAL_AND_BUTTON_BOX: 0, G.GLUT_HAS_TABLET: 0,
        # freeglut 3.4 (X11) answers these with no spaceball or joystick present
        G.GLUT_NUM_SPACEBALL_BUTTONS: 2, G.GLUT_NUM_BUTTON_BOX_BUTTONS: 0, G.GLUT_NUM_DIALS: 0,
        G.GLUT_NUM_TABLET_BUTTONS: 0, G.GLUT_HAS_JOYSTICK: 0, G.GLUT_OWNS_JOYSTICK: 1,
        G.GLUT_JOYSTICK_BUTTONS: 32, G.GLUT_JOYSTICK_AXES: 2, G.GLUT_JOYSTICK_POLL_RATE: 0,
        G.GLUT_DEVICE_IGNORE_KEY_REPEAT: int(st.ignore_key_repeat), G.GLUT_DEVICE_KEY_REPEAT: st.key_repeat,
    }
    if what not in answers:
        raise ValueError(f"glutDeviceGet: unknown device query {what:#x}")
    return answers[what]


def glutGetModifiers():
    """G.GLUT_ACTIVE_SHIFT, _CTRL and _ALT bits of the input event being handled (an event's
    ``modifiers``); 0 outside an input callback (freeglut warns there)."""
    m = _state().modifiers
    return 0 if m is None else m


def glutLayerGet(what):
    """The layers: no overlay, the normal plane in use (freeglut has no overlays)."""
    what = _int(what, "glutLayerGet", "what")
    answers = {G.GLUT_OVERLAY_POSSIBLE: 0, G.GLUT_LAYER_IN_USE: G.GLUT_NORMAL, G.GLUT_HAS_OVERLAY: 0,
               G.GLUT_TRANSPARENT_INDEX: 0, G.GLUT_NORMAL_DAMAGED: 0, G.GLUT_OVERLAY_DAMAGED: -1}
    if what not in answers:
        raise ValueError(f"glutLayerGet: unknown layer query {what:#x}")
    return answers[what]


def glutSetOption(what, value):
    """freeglut's options: G.GLUT_ACTION_ON_WINDOW_CLOSE (what a window close does to the
    loop), the init window place, size and display mode, and the rest it keeps."""
    what, value = _int(what, "glutSetOption", "what"), _int(value, "glutSetOption", "value")
    st = _state()
    if what == G.GLUT_INIT_WINDOW_X:
        st.init_position = (value, st.init_position[1])
    elif what == G.GLUT_INIT_WINDOW_Y:
        st.init_position = (st.init_position[0], value)
    elif what == G.GLUT_INIT_WINDOW_WIDTH:
        glutInitWindowSize(value, st.init_size[1])
    elif what == G.GLUT_INIT_WINDOW_HEIGHT:
        glutInitWindowSize(st.init_size[0], value)
    elif what == G.GLUT_INIT_DISPLAY_MODE:
        st.display_mode = value
    elif what == G.GLUT_WINDOW_CURSOR:
        glutSetCursor(value)
    elif what in st.options:
        if what == G.GLUT_ACTION_ON_WINDOW_CLOSE and value not in (
                G.GLUT_ACTION_EXIT, G.GLUT_ACTION_GLUTMAINLOOP_RETURNS, G.GLUT_ACTION_CONTINUE_EXECUTION):
            raise ValueError(f"glutSetOption: G.GLUT_ACTION_ON_WINDOW_CLOSE is G.GLUT_ACTION_EXIT, "
                             f"_GLUTMAINLOOP_RETURNS or _CONTINUE_EXECUTION, got {value}")
        st.options[what] = value
    else:
        raise ValueError(f"glutSetOption: unknown option {what:#x}")


def glutGetModeValues(mode):
    """The sample counts G.GLUT_MULTISAMPLE may ask for: none (softgl does not multisample)."""
    _int(mode, "glutGetModeValues", "mode")
    return []


def glutExtensionSupported(name):
    """Whether the current context's GL_EXTENSIONS lists ``name``."""
    _window("glutExtensionSupported")
    want = _text(name, "glutExtensionSupported").encode()
    return int(want in (gl.glGetString(gl.GL_EXTENSIONS) or b"").split())


def glutGetProcAddress(name):
    """The softgl function called ``name`` (a gl*, glu* or glut* name), or None."""
    from . import glu
    name = _text(name, "glutGetProcAddress")
    for module in (gl, glu, sys.modules[__name__]):
        f = getattr(module, name, None)
        if callable(f) and name.startswith(("gl", "glu", "glut")):
            return f
    return None


def glutReportErrors():
    """Print each pending GL error of the current context to stderr, as freeglut does."""
    from . import glu
    while True:
        err = gl.glGetError()
        if err == gl.GL_NO_ERROR:
            return
        text = glu.gluErrorString(err) if hasattr(glu, "gluErrorString") else f"{err:#x}"
        if isinstance(text, bytes):
            text = text.decode()
        print(f"softgl glut: GL error: {text}", file=sys.stderr, flush=True)


# --- the loop -----------------------------------------------------------------------------

def glutMainLoop():
    """Run the program's frames; see :mod:`softgl.glut_window` (``SOFTGL_GLUT``)."""
    _w.main_loop()


def glutMainLoopEvent():
    """One frame of the loop, for programs that run their own (see
    :func:`softgl.glut_window.loop_event`)."""
    _w.loop_event()


def glutCheckLoop():
    """Mac OS X GLUT's one-iteration loop: the same as glutMainLoopEvent."""
    _w.loop_event()


def glutLeaveMainLoop():
    """End glutMainLoop after the frame being run."""
    _state().leave = True


# --- what softgl has no hardware for: freeglut's answers where it is absent -------------------

def glutEstablishOverlay():
    """Accepted: no overlays (glutLayerGet(G.GLUT_OVERLAY_POSSIBLE) is 0), as freeglut."""


def glutRemoveOverlay():
    """Accepted: no overlays."""


def glutUseLayer(layer):
    """Accepted: only the normal plane."""
    _int(layer, "glutUseLayer", "layer")


def glutPostOverlayRedisplay():
    """Accepted: no overlays."""


def glutPostWindowOverlayRedisplay(window):
    """Accepted: no overlays."""
    _window_by_id(window, "glutPostWindowOverlayRedisplay")


def glutShowOverlay():
    """Accepted: no overlays."""


def glutHideOverlay():
    """Accepted: no overlays."""


def glutSetColor(index, red, green, blue):
    """Accepted: RGBA windows have no colour map."""


def glutGetColor(index, component):
    """-1.0: RGBA windows have no colour map (freeglut's answer)."""
    return -1.0


def glutCopyColormap(window):
    """Accepted: RGBA windows have no colour map."""


def glutGameModeString(string):
    """Accepted: no game mode (glutGameModeGet(G.GLUT_GAME_MODE_POSSIBLE) is 0)."""
    _text(string, "glutGameModeString")


def glutEnterGameMode():
    """0: no game mode offscreen (no display to change)."""
    return 0


def glutLeaveGameMode():
    """Accepted: never in game mode."""


def glutGameModeGet(what):
    what = _int(what, "glutGameModeGet", "what")
    answers = {G.GLUT_GAME_MODE_ACTIVE: 0, G.GLUT_GAME_MODE_POSSIBLE: 0, G.GLUT_GAME_MODE_DISPLAY_CHANGED: 0,
               G.GLUT_GAME_MODE_WIDTH: -1, G.GLUT_GAME_MODE_HEIGHT: -1, G.GLUT_GAME_MODE_PIXEL_DEPTH: -1,
               G.GLUT_GAME_MODE_REFRESH_RATE: -1}
    if what not in answers:
        raise ValueError(f"glutGameModeGet: unknown query {what:#x}")
    return answers[what]


def glutVideoResizeGet(what):
    """0: no video resizing (freeglut's answer)."""
    _int(what, "glutVideoResizeGet", "what")
    return 0


def glutSetupVideoResizing():
    """Accepted: no video resizing."""


def glutStopVideoResizing():
    """Accepted: no video resizing."""


def glutVideoResize(x, y, width, height):
    """Accepted: no video resizing."""


def glutVideoPan(x, y, width, height):
    """Accepted: no video resizing."""


# --- fonts (softgl.glut_fonts) -------------------------------------------------------

GLUT_STROKE_ROMAN = glut_fonts.STROKE_FONTS["ROMAN"]
GLUT_STROKE_MONO_ROMAN = glut_fonts.STROKE_FONTS["MONO_ROMAN"]
GLUT_BITMAP_9_BY_15 = glut_fonts.BITMAP_FONTS["9_BY_15"]
GLUT_BITMAP_8_BY_13 = glut_fonts.BITMAP_FONTS["8_BY_13"]
GLUT_BITMAP_TIMES_ROMAN_10 = glut_fonts.BITMAP_FONTS["TIMES_ROMAN_10"]
GLUT_BITMAP_TIMES_ROMAN_24 = glut_fonts.BITMAP_FONTS["TIMES_ROMAN_24"]
GLUT_BITMAP_HELVETICA_10 = glut_fonts.BITMAP_FONTS["HELVETICA_10"]
GLUT_BITMAP_HELVETICA_12 = glut_fonts.BITMAP_FONTS["HELVETICA_12"]
GLUT_BITMAP_HELVETICA_18 = glut_fonts.BITMAP_FONTS["HELVETICA_18"]


def _bitmap_font(font, call):
    return glut_fonts.font(font, glut_fonts.BitmapFont, call)


def _stroke_font(font, call):
    return glut_fonts.font(font, glut_fonts.StrokeFont, call)


def glutBitmapCharacter(font, character):
    """Draw ``character`` (an int code, 1-255) of a bitmap font at the raster position and
    advance it by the character's width; other codes draw nothing (as freeglut)."""
    f = _bitmap_font(font, "glutBitmapCharacter")
    c = glut_fonts.character(character, "glutBitmapCharacter")
    if 1 <= c < 256:
        bitmap_run([(f.xorig, f.yorig, float(f.widths[c]), 0.0, f.bits(c))])


def glutBitmapString(font, string):
    """Draw a string of a bitmap font from the raster position; a newline returns to the
    line's start, one glutBitmapHeight lower."""
    f = _bitmap_font(font, "glutBitmapString")
    s = glut_fonts.text(string, "glutBitmapString")
    if s:
        bitmap_run(glut_fonts.bitmap_runs(f, s))


def glutBitmapWidth(font, character):
    """The width (and advance) of a bitmap font's character in pixels; 0 outside 1-255."""
    f = _bitmap_font(font, "glutBitmapWidth")
    c = glut_fonts.character(character, "glutBitmapWidth")
    return int(f.widths[c]) if 0 < c < 256 else 0


def glutBitmapLength(font, string):
    """The width in pixels of a string's widest line."""
    f = _bitmap_font(font, "glutBitmapLength")
    return glut_fonts.bitmap_length(f, glut_fonts.text(string, "glutBitmapLength"))


def glutBitmapHeight(font):
    """The font's line height in pixels (freeglut's: 14 for GLUT_BITMAP_8_BY_13, ...)."""
    return int(_bitmap_font(font, "glutBitmapHeight").height)


def _stroke_glyph(f, c):
    advance, strips = f.glyphs[c]
    for strip in strips:
        gl.glBegin(gl.GL_LINE_STRIP)
        for x, y in strip:
            gl.glVertex2f(float(x), float(y))
        gl.glEnd()
    return advance


def glutStrokeCharacter(font, character):
    """Draw a stroke font's character at the origin as line strips, then translate the
    modelview by its advance; codes the font lacks (it has 0-127) draw nothing."""
    f = _stroke_font(font, "glutStrokeCharacter")
    c = glut_fonts.character(character, "glutStrokeCharacter")
    if 0 <= c < len(f.glyphs) and f.glyphs[c] is not None:
        gl.glTranslatef(_stroke_glyph(f, c), 0.0, 0.0)


def glutStrokeString(font, string):
    """Draw a string of a stroke font; a newline translates back to the line's start and
    down by glutStrokeHeight."""
    f = _stroke_font(font, "glutStrokeString")
    length = 0.0
    for c in glut_fonts.text(string, "glutStrokeString"):
        if c >= len(f.glyphs):
            continue
        if c == 0x0A:
            gl.glTranslatef(-length, -f.height, 0.0)
            length = 0.0
        elif f.glyphs[c] is not None:
            advance = _stroke_glyph(f, c)
            length = float(np.float32(length + advance))
            gl.glTranslatef(advance, 0.0, 0.0)


def glutStrokeWidth(font, character):
    """A stroke character's advance in font units, rounded to an int (0 if it has none)."""
    return int(glutStrokeWidthf(font, character) + 0.5)


def glutStrokeWidthf(font, character):
    f = _stroke_font(font, "glutStrokeWidth")
    c = glut_fonts.character(character, "glutStrokeWidth")
    return f.glyphs[c][0] if 0 <= c < len(f.glyphs) and f.glyphs[c] is not None else 0.0


def glutStrokeLength(font, string):
    """The width of a string's widest line in font units, rounded to an int."""
    return int(glutStrokeLengthf(font, string) + 0.5)


def glutStrokeLengthf(font, string):
    f = _stroke_font(font, "glutStrokeLength")
    return glut_fonts.stroke_length(f, glut_fonts.text(string, "glutStrokeLength"))


def glutStrokeHeight(font):
    """The stroke font's height in its units (152.381 for both)."""
    return _stroke_font(font, "glutStrokeHeight").height


# --- shapes (softgl.shapes.glut_solids) ----------------------------------------------

_SHAPES = {}             # (maker, arguments) -> the primitives it made (nothing writes them)
_MAX_SHAPES = 256


def _shape(make, *args, **kwargs):
    """``make(*args, **kwargs)``, a shape's primitives, made once for each set of arguments:
    a program that draws the same shapes every frame reuses them. (Their arrays are not
    flagged read-only: a read-only array is another type to the kernels, another compile.)
    Unhashable arguments (a sponge's offset list) make the shape anew."""
    try:
        key = (make, args, tuple(sorted(kwargs.items())))
        hash(key)
    except TypeError:
        return make(*args, **kwargs)
    found = _SHAPES.get(key)
    if found is None:
        found = make(*args, **kwargs)
        if len(_SHAPES) >= _MAX_SHAPES:
            _SHAPES.clear()
        _SHAPES[key] = found
    return found


def _draw(primitives, texcoords=False):
    """Draw a shape as freeglut does: from its client arrays, which it then disables."""
    gl.draw_primitives(primitives)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    gl.glDisableClientState(gl.GL_NORMAL_ARRAY)
    if texcoords:
        gl.glDisableClientState(gl.GL_TEXTURE_COORD_ARRAY)


def glutSolidSphere(radius, slices, stacks):
    _draw(_shape(glut_solids.sphere, radius, slices, stacks))


def glutWireSphere(radius, slices, stacks):
    _draw(_shape(glut_solids.sphere, radius, slices, stacks, wire=True))


def glutSolidCube(size):
    _draw(_shape(glut_solids.cube, size))


def glutWireCube(size):
    _draw(_shape(glut_solids.cube, size, wire=True))


def glutSolidCone(base, height, slices, stacks):
    _draw(_shape(glut_solids.cone, base, height, slices, stacks))


def glutWireCone(base, height, slices, stacks):
    _draw(_shape(glut_solids.cone, base, height, slices, stacks, wire=True))


def glutSolidCylinder(radius, height, slices, stacks):
    _draw(_shape(glut_solids.cylinder, radius, height, slices, stacks))


def glutWireCylinder(radius, height, slices, stacks):
    _draw(_shape(glut_solids.cylinder, radius, height, slices, stacks, wire=True))


def glutSolidTorus(inner_radius, outer_radius, sides, rings):
    _draw(_shape(glut_solids.torus, inner_radius, outer_radius, sides, rings))


def glutWireTorus(inner_radius, outer_radius, sides, rings):
    _draw(_shape(glut_solids.torus, inner_radius, outer_radius, sides, rings, wire=True))


def glutSolidTeapot(size):
    """The Utah teapot as freeglut 3 tessellates it, with its texture coordinates."""
    _draw(_shape(glut_solids.teapot, size), texcoords=True)


def glutWireTeapot(size):
    _draw(_shape(glut_solids.teapot, size, wire=True))


def glutSolidTeacup(size):
    _draw(_shape(glut_solids.teacup, size), texcoords=True)


def glutWireTeacup(size):
    _draw(_shape(glut_solids.teacup, size, wire=True))


def glutSolidTeaspoon(size):
    _draw(_shape(glut_solids.teaspoon, size), texcoords=True)


def glutWireTeaspoon(size):
    _draw(_shape(glut_solids.teaspoon, size, wire=True))


def _polyhedron(make):
    def solid():
        _draw(make())

    def wire():
        _draw(make(wire=True))
    return solid, wire


glutSolidTetrahedron, glutWireTetrahedron = _polyhedron(glut_solids.tetrahedron)
glutSolidOctahedron, glutWireOctahedron = _polyhedron(glut_solids.octahedron)
glutSolidDodecahedron, glutWireDodecahedron = _polyhedron(glut_solids.dodecahedron)
glutSolidIcosahedron, glutWireIcosahedron = _polyhedron(glut_solids.icosahedron)
glutSolidRhombicDodecahedron, glutWireRhombicDodecahedron = _polyhedron(glut_solids.rhombic_dodecahedron)


def glutSolidSierpinskiSponge(num_levels, offset, scale):
    _draw(_shape(glut_solids.sierpinski_sponge, num_levels, offset, scale))


def glutWireSierpinskiSponge(num_levels, offset, scale):
    _draw(_shape(glut_solids.sierpinski_sponge, num_levels, offset, scale, wire=True))


__all__ = [n for n in dir() if n.startswith(("glut", "GLUT"))]
