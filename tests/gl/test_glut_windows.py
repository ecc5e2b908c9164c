"""GLUT's windows, callbacks, menus and state, run offscreen: which callbacks run, in what
order, with what arguments, for the events of SOFTGL_GLUT_EVENTS; subwindows pasted into
their parent's frames; glutGet's answers; and GLUT's state being per thread."""
import json
import threading

import pytest

import softgl.glut_window as glut_window
from softgl import gl, glut


@pytest.fixture
def offscreen(monkeypatch):
    """``run(frames, events)``: set the offscreen settings, run glutMainLoop, return the frames."""
    def run(frames, events=()):
        monkeypatch.setenv("SOFTGL_GLUT", "offscreen")
        monkeypatch.setenv("SOFTGL_GLUT_OUT", "none")
        monkeypatch.setenv("SOFTGL_GLUT_FRAMES", str(frames))
        monkeypatch.setenv("SOFTGL_GLUT_EVENTS", json.dumps(list(events)))
        glut.glutMainLoop()
        return glut_window.window.frames
    return run


def _clear(rgb):
    def display():
        gl.glClearColor(*rgb, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        glut.glutSwapBuffers()
    return display


def _window(title=b"t", size=(32, 24)):
    glut.glutInit()
    glut.glutInitDisplayMode(glut.GLUT_DOUBLE | glut.GLUT_RGBA | glut.GLUT_DEPTH)
    glut.glutInitWindowSize(*size)
    return glut.glutCreateWindow(title)


def test_menus_call_back_with_the_entry_value_and_menu_status(offscreen):
    log = []
    _window()
    glut.glutDisplayFunc(_clear((0, 0, 0)))
    sub = glut.glutCreateMenu(lambda v: log.append(("sub", v, glut.glutGetMenu(), glut.glutGetWindow())))
    glut.glutAddMenuEntry(b"Red", 1)
    glut.glutAddMenuEntry("Green", 2)
    main = glut.glutCreateMenu(lambda v: log.append(("main", v, glut.glutGetMenu())))
    glut.glutAddMenuEntry("Quit", 99)
    glut.glutAddSubMenu("Colour", sub)
    glut.glutAddMenuEntry("Spin", 5)
    glut.glutChangeToMenuEntry(3, "Stop", 6)
    glut.glutAttachMenu(glut.GLUT_RIGHT_BUTTON)
    glut.glutMenuStatusFunc(lambda status, x, y: log.append(("status", status, x, y)))
    mouse = []
    glut.glutMouseFunc(lambda *a: mouse.append(a))
    assert glut.glutGet(glut.GLUT_MENU_NUM_ITEMS) == 3
    offscreen(3, [{"frame": 1, "menu": ["Colour", "Green"], "x": 5, "y": 7},
                  {"frame": 2, "menu": "Stop"},
                  {"frame": 2, "mouse": [glut.GLUT_LEFT_BUTTON, glut.GLUT_DOWN, 3, 4]},
                  {"frame": 2, "mouse": [glut.GLUT_RIGHT_BUTTON, glut.GLUT_DOWN, 3, 4]}])
    assert log == [("status", glut.GLUT_MENU_IN_USE, 5, 7), ("sub", 2, sub, 1),
                   ("status", glut.GLUT_MENU_NOT_IN_USE, 5, 7),
                   ("status", glut.GLUT_MENU_IN_USE, 0, 0), ("main", 6, main),
                   ("status", glut.GLUT_MENU_NOT_IN_USE, 0, 0)]
    assert mouse == [(glut.GLUT_LEFT_BUTTON, glut.GLUT_DOWN, 3, 4)]   # the right button opens the menu
    glut.glutSetMenu(main)
    glut.glutRemoveMenuItem(1)
    glut.glutChangeToSubMenu(2, "More", sub)
    assert [e[0] for e in glut_window.state().menus[main].entries] == ["Colour", "More"]
    glut.glutDestroyMenu(sub)
    assert glut.glutGetMenu() == main
    glut.glutDetachMenu(glut.GLUT_RIGHT_BUTTON)


def test_menu_errors_are_clear():
    _window()
    with pytest.raises(RuntimeError, match="glutAddMenuEntry: no current menu"):
        glut.glutAddMenuEntry("x", 1)
    m = glut.glutCreateMenu(lambda v: None)
    with pytest.raises(ValueError, match="glutRemoveMenuItem: menu 1 has items 1 to 0"):
        glut.glutRemoveMenuItem(1)
    with pytest.raises(ValueError, match="glutAttachMenu: button must be"):
        glut.glutAttachMenu(7)
    with pytest.raises(ValueError, match="glutSetMenu: no menu 5"):
        glut.glutSetMenu(5)
    glut.glutAddMenuEntry("x", 1)
    glut.glutAttachMenu(glut.GLUT_LEFT_BUTTON)
    w = glut_window.state().current
    with pytest.raises(ValueError, match="has no entry 'y'"):
        w.pick_menu("y", glut.GLUT_LEFT_BUTTON, 0, 0)
    with pytest.raises(ValueError, match="no menu is attached to mouse button 2"):
        w.pick_menu("x", glut.GLUT_RIGHT_BUTTON, 0, 0)
    assert glut.glutGetMenu() == m


def test_input_callbacks_get_their_arguments_and_modifiers(offscreen):
    log = []
    _window()
    glut.glutDisplayFunc(_clear((0, 0, 0)))
    glut.glutKeyboardFunc(lambda k, x, y: log.append(("key", k, x, y, glut.glutGetModifiers())))
    glut.glutKeyboardUpFunc(lambda k, x, y: log.append(("keyup", k, x, y)))
    glut.glutSpecialFunc(lambda k, x, y: log.append(("special", k, x, y)))
    glut.glutSpecialUpFunc(lambda k, x, y: log.append(("specialup", k, x, y)))
    glut.glutMouseWheelFunc(lambda *a: log.append(("wheel",) + a))
    glut.glutMotionFunc(lambda *a: log.append(("motion",) + a))
    glut.glutPassiveMotionFunc(lambda *a: log.append(("passive",) + a))
    glut.glutEntryFunc(lambda s: log.append(("entry", s)))
    offscreen(2, [{"key": "q", "x": 3, "y": 4, "modifiers": glut.GLUT_ACTIVE_SHIFT | glut.GLUT_ACTIVE_CTRL},
                  {"keyup": "q", "x": 3, "y": 4}, {"special": glut.GLUT_KEY_F1}, {"specialup": glut.GLUT_KEY_F1},
                  {"frame": 1, "wheel": [0, -1, 8, 9]}, {"frame": 1, "motion": [1, 2]},
                  {"frame": 1, "passive": [5, 6]}, {"frame": 1, "entry": glut.GLUT_LEFT}])
    assert log == [("key", b"q", 3, 4, 3), ("keyup", b"q", 3, 4), ("special", glut.GLUT_KEY_F1, 0, 0),
                   ("specialup", glut.GLUT_KEY_F1, 0, 0), ("wheel", 0, -1, 8, 9), ("motion", 1, 2),
                   ("passive", 5, 6), ("entry", glut.GLUT_LEFT)]
    assert glut.glutGetModifiers() == 0                         # outside a callback


def test_visibility_status_close_and_leave(offscreen):
    log = []
    win = _window()
    glut.glutDisplayFunc(_clear((0.5, 0.5, 0.5)))
    glut.glutVisibilityFunc(lambda s: log.append(("visibility", s)))
    glut.glutCloseFunc(lambda: log.append(("close", glut.glutGetWindow())))
    glut.glutIdleFunc(lambda: log.append("idle"))
    frames = offscreen(10, [{"frame": 1, "visibility": glut.GLUT_NOT_VISIBLE},
                            {"frame": 2, "visibility": glut.GLUT_VISIBLE}, {"frame": 3, "close": True}])
    # frame 0 shows; frame 1 hides the window (no display), frame 2 shows it again, frame 3 closes:
    # GLUT_ACTION_EXIT (the default) ends the loop after that frame
    assert log == [("visibility", glut.GLUT_VISIBLE), "idle", ("visibility", glut.GLUT_NOT_VISIBLE), "idle",
                   ("visibility", glut.GLUT_VISIBLE), "idle", ("close", win), "idle"]
    assert len(frames) == 2
    assert glut.glutGetWindow() == 0


def test_window_status_replaces_visibility_and_leave_main_loop(offscreen):
    log = []
    _window()
    glut.glutDisplayFunc(_clear((0, 0, 0)))
    glut.glutVisibilityFunc(lambda s: log.append(("visibility", s)))
    glut.glutWindowStatusFunc(lambda s: log.append(("status", s)))
    glut.glutTimerFunc(50, lambda v: (log.append(("timer", v)), glut.glutLeaveMainLoop()), 7)
    offscreen(100, [{"frame": 1, "visibility": glut.GLUT_NOT_VISIBLE}])
    # freeglut 3: glutVisibilityFunc sets the window-status callback, so the later one wins
    assert log == [("status", glut.GLUT_FULLY_RETAINED), ("status", glut.GLUT_HIDDEN), ("timer", 7)]
    assert glut.glutGet(glut.GLUT_ELAPSED_TIME) == 66            # 4 frames of 1000/60 ms: timer due at 50


def test_subwindows_are_pasted_into_the_parent_frame(offscreen):
    main = _window(size=(40, 30))
    glut.glutDisplayFunc(_clear((1, 0, 0)))
    sub = glut.glutCreateSubWindow(main, 5, 4, 10, 8)
    glut.glutDisplayFunc(_clear((0, 0, 1)))
    assert glut.glutGetWindow() == sub and glut.glutGet(glut.GLUT_WINDOW_PARENT) == main
    assert (glut.glutGet(glut.GLUT_WINDOW_X), glut.glutGet(glut.GLUT_WINDOW_WIDTH)) == (5, 10)
    glut.glutSetWindow(main)
    assert glut.glutGet(glut.GLUT_WINDOW_NUM_CHILDREN) == 1
    frames = offscreen(1)
    f = frames[-1]
    assert f.shape == (30, 40, 4)
    # GLUT places a subwindow from its parent's top left; the frame's rows are top first
    assert (f[4:12, 5:15, :3] == (0, 0, 255)).all()
    assert (f[:4, :, :3] == (255, 0, 0)).all() and (f[12:, :, :3] == (255, 0, 0)).all()
    assert (f[:, :5, :3] == (255, 0, 0)).all() and (f[:, 15:, :3] == (255, 0, 0)).all()
    assert glut.glutGetWindow() == sub                       # the last window displayed
    glut.glutDestroyWindow(sub)
    assert glut.glutGetWindow() == 0                         # freeglut: no current window then
    glut.glutSetWindow(main)
    assert glut.glutGet(glut.GLUT_WINDOW_NUM_CHILDREN) == 0


def test_reshape_position_full_screen_and_titles():
    sizes = []
    _window(size=(20, 10))
    glut.glutReshapeFunc(lambda w, h: sizes.append((w, h)))
    gl.glClearColor(0.25, 0.5, 0.75, 1)                     # context state survives a reshape
    glut.glutReshapeWindow(30, 12)
    assert sizes == [(30, 12)] and gl.read_image().shape == (12, 30, 4)
    assert tuple(gl.glGetFloatv(gl.GL_COLOR_CLEAR_VALUE)) == (0.25, 0.5, 0.75, 1.0)
    glut.glutPositionWindow(7, 9)
    assert (glut.glutGet(glut.GLUT_WINDOW_X), glut.glutGet(glut.GLUT_WINDOW_Y)) == (7, 9)
    glut.glutFullScreen()
    assert glut.glutGet(glut.GLUT_WINDOW_WIDTH) == glut.glutGet(glut.GLUT_SCREEN_WIDTH)
    assert glut.glutGet(0x01FF) == 1                          # freeglut's GLUT_FULL_SCREEN
    assert glut.glutGet(glut.GLUT_FULL_SCREEN) == -1          # PyOpenGL numbers it 1, as freeglut answers
    glut.glutFullScreenToggle()
    assert (glut.glutGet(glut.GLUT_WINDOW_WIDTH), glut.glutGet(glut.GLUT_WINDOW_HEIGHT)) == (30, 12)
    glut.glutSetWindowTitle("new")
    glut.glutSetIconTitle(b"icon")
    w = glut_window.state().current
    assert (w.title, w.icon_title) == ("new", "icon")
    glut.glutHideWindow()
    glut.glutShowWindow()
    glut.glutIconifyWindow()
    glut.glutPushWindow()
    glut.glutPopWindow()
    with pytest.raises(ValueError, match="glutReshapeWindow: size must be"):
        glut.glutReshapeWindow(0, 5)
    with pytest.raises(ValueError, match="glutSetWindow: no window 9"):
        glut.glutSetWindow(9)


def test_glut_get_answers():
    glut.glutInit()
    assert glut.glutGet(glut.GLUT_WINDOW_WIDTH) == 0                 # no window yet
    assert glut.glutGet(glut.GLUT_INIT_WINDOW_WIDTH) == 300
    assert glut.glutGet(glut.GLUT_INIT_STATE) == 1
    glut.glutInitWindowPosition(10, 20)
    glut.glutInitDisplayMode(glut.GLUT_DOUBLE | glut.GLUT_RGB | glut.GLUT_DEPTH)
    glut.glutInitContextVersion(2, 1)
    glut.glutCreateWindow("x")
    assert glut.glutGet(glut.GLUT_INIT_WINDOW_X) == 10 and glut.glutGet(glut.GLUT_INIT_MAJOR_VERSION) == 2
    assert glut.glutGet(glut.GLUT_INIT_DISPLAY_MODE) == glut.GLUT_DOUBLE | glut.GLUT_DEPTH
    assert glut.glutGet(glut.GLUT_WINDOW_DOUBLEBUFFER) == 1 and glut.glutGet(glut.GLUT_WINDOW_DEPTH_SIZE) == 24
    assert glut.glutGet(glut.GLUT_WINDOW_RED_SIZE) == gl.glGetIntegerv(gl.GL_RED_BITS) == 8
    assert glut.glutGet(glut.GLUT_WINDOW_STENCIL_SIZE) == gl.glGetIntegerv(gl.GL_STENCIL_BITS)
    assert glut.glutGet(glut.GLUT_ACTION_ON_WINDOW_CLOSE) == glut.GLUT_ACTION_EXIT
    glut.glutSetOption(glut.GLUT_ACTION_ON_WINDOW_CLOSE, glut.GLUT_ACTION_CONTINUE_EXECUTION)
    assert glut.glutGet(glut.GLUT_ACTION_ON_WINDOW_CLOSE) == glut.GLUT_ACTION_CONTINUE_EXECUTION
    assert glut.glutDeviceGet(glut.GLUT_HAS_KEYBOARD) == 1 and glut.glutDeviceGet(glut.GLUT_HAS_JOYSTICK) == 0
    assert glut.glutDeviceGet(glut.GLUT_NUM_MOUSE_BUTTONS) == 3
    assert glut.glutLayerGet(glut.GLUT_OVERLAY_POSSIBLE) == 0
    assert glut.glutLayerGet(glut.GLUT_LAYER_IN_USE) == glut.GLUT_NORMAL
    assert glut.glutGameModeGet(glut.GLUT_GAME_MODE_POSSIBLE) == 0 and glut.glutEnterGameMode() == 0
    assert glut.glutVideoResizeGet(glut.GLUT_VIDEO_RESIZE_POSSIBLE) == 0
    assert glut.glutGetColor(1, glut.GLUT_RED) == -1.0
    assert glut.glutExtensionSupported("GL_ARB_multitexture") == 1
    assert glut.glutExtensionSupported("GL_NV_nothing") == 0
    assert glut.glutGetProcAddress("glClear") is gl.glClear
    assert glut.glutGetProcAddress("glutSolidTeapot") is glut.glutSolidTeapot
    assert glut.glutGetProcAddress("nothing") is None
    for call, bad in ((glut.glutGet, 0x7777), (glut.glutDeviceGet, 0x7777), (glut.glutLayerGet, 0x7777),
                      (glut.glutGameModeGet, 0x7777)):
        with pytest.raises(ValueError, match="unknown"):
            call(bad)
    with pytest.raises(ValueError, match="glutSetOption: unknown option"):
        glut.glutSetOption(0x7777, 1)


def test_report_errors_prints_pending_gl_errors(capsys):
    _window()
    gl.glEnable(0x1234)
    gl.glMatrixMode(0x4321)
    glut.glutReportErrors()
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("softgl glut: GL error: ")     # GL keeps the first error
    assert gl.glGetError() == gl.GL_NO_ERROR


def test_main_loop_event_runs_one_frame_each_and_ends_offscreen(monkeypatch):
    monkeypatch.setenv("SOFTGL_GLUT", "offscreen")
    monkeypatch.setenv("SOFTGL_GLUT_OUT", "none")
    monkeypatch.setenv("SOFTGL_GLUT_FRAMES", "3")
    monkeypatch.setenv("SOFTGL_GLUT_EVENTS", json.dumps([{"frame": 1, "key": "k"}]))
    keys, displays = [], []
    _window()
    glut.glutDisplayFunc(lambda: (displays.append(1), glut.glutPostRedisplay()))
    glut.glutKeyboardFunc(lambda k, x, y: keys.append(k))
    glut.glutMainLoopEvent()
    glut.glutMainLoopEvent()
    assert keys == [b"k"] and len(displays) == 2
    with pytest.raises(SystemExit) as e:
        glut.glutMainLoopEvent()
    assert e.value.code == 0 and len(displays) == 3


def test_glut_state_is_per_thread():
    """Two threads, each with its own GLUT window: one thread's glutSetWindow, current menu and
    callbacks never reach the other, and each window draws into its own context."""
    results, barrier = {}, threading.Barrier(2)

    def worker(name, rgb, size):
        try:
            win = _window(title=name, size=size)
            menu = glut.glutCreateMenu(lambda v: None)
            glut.glutDisplayFunc(_clear(rgb))
            barrier.wait()                                   # both windows exist now
            frames = glut_window.run(2)
            results[name] = (win, menu, glut.glutGetWindow(), glut.glutGetMenu(),
                             glut.glutGet(glut.GLUT_WINDOW_WIDTH), frames[-1][0, 0, :3].tolist(),
                             sorted(glut_window.state().windows))
        except Exception as e:                               # reported by the assertion below
            results[name] = e
            barrier.abort()

    threads = [threading.Thread(target=worker, args=("a", (1, 0, 0), (16, 8))),
               threading.Thread(target=worker, args=("b", (0, 1, 0), (24, 12)))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert results["a"] == (1, 1, 1, 1, 16, [255, 0, 0], [1])
    assert results["b"] == (1, 1, 1, 1, 24, [0, 255, 0], [1])


def test_menu_events_are_checked_before_the_program_runs(monkeypatch, capsys):
    _window()
    glut.glutDisplayFunc(lambda: None)
    monkeypatch.setenv("SOFTGL_GLUT", "offscreen")
    monkeypatch.setenv("SOFTGL_GLUT_OUT", "none")
    monkeypatch.setenv("SOFTGL_GLUT_EVENTS", json.dumps([{"menu": 3}]))
    with pytest.raises(SystemExit) as e:
        glut.glutMainLoop()
    assert e.value.code == 2 and "menu is an entry's label or a list of labels" in capsys.readouterr().err


def test_visibility_starts_the_classic_demos_idle_function(offscreen):
    """The GLUT demos' idiom: the visibility callback turns the idle function on when the
    window is visible; the loop's first showing of the window says it is."""
    ticks = []
    _window()
    glut.glutDisplayFunc(_clear((0, 0, 0)))

    def visible(vis):
        glut.glutIdleFunc((lambda: ticks.append(1)) if vis == glut.GLUT_VISIBLE else None)
    glut.glutVisibilityFunc(visible)
    offscreen(5, [{"frame": 3, "visibility": glut.GLUT_NOT_VISIBLE}])
    assert len(ticks) == 3
