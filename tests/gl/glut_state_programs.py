"""A GLUT program that asks GLUT for its state at each step, for tests/gl/test_glut_state.py.

:func:`probe` runs unchanged on softgl.glut and on freeglut (tests/gl/freeglut_reference.py
--state glut_state_programs) and returns ``{step: answer}``.
"""

WINDOW_QUERIES = ["GLUT_WINDOW_WIDTH", "GLUT_WINDOW_HEIGHT", "GLUT_WINDOW_DOUBLEBUFFER", "GLUT_WINDOW_RGBA",
                  "GLUT_WINDOW_RED_SIZE", "GLUT_WINDOW_GREEN_SIZE", "GLUT_WINDOW_BLUE_SIZE",
                  "GLUT_WINDOW_DEPTH_SIZE", "GLUT_WINDOW_ACCUM_RED_SIZE", "GLUT_WINDOW_ACCUM_GREEN_SIZE",
                  "GLUT_WINDOW_ACCUM_BLUE_SIZE", "GLUT_WINDOW_ACCUM_ALPHA_SIZE", "GLUT_WINDOW_STEREO",
                  "GLUT_WINDOW_PARENT", "GLUT_WINDOW_NUM_CHILDREN", "GLUT_WINDOW_CURSOR",
                  "GLUT_WINDOW_COLORMAP_SIZE", "GLUT_FULL_SCREEN", "GLUT_WINDOW_STENCIL_SIZE",
                  "GLUT_WINDOW_ALPHA_SIZE", "GLUT_WINDOW_BUFFER_SIZE", "GLUT_WINDOW_NUM_SAMPLES"]
INIT_QUERIES = ["GLUT_INIT_STATE", "GLUT_INIT_WINDOW_X", "GLUT_INIT_WINDOW_Y", "GLUT_INIT_WINDOW_WIDTH",
                "GLUT_INIT_WINDOW_HEIGHT", "GLUT_INIT_DISPLAY_MODE", "GLUT_ACTION_ON_WINDOW_CLOSE",
                "GLUT_RENDERING_CONTEXT", "GLUT_DIRECT_RENDERING", "GLUT_DISPLAY_MODE_POSSIBLE",
                "GLUT_INIT_MAJOR_VERSION", "GLUT_INIT_MINOR_VERSION", "GLUT_INIT_FLAGS", "GLUT_INIT_PROFILE"]
DEVICE_QUERIES = ["GLUT_HAS_KEYBOARD", "GLUT_HAS_MOUSE", "GLUT_HAS_SPACEBALL", "GLUT_HAS_DIAL_AND_BUTTON_BOX",
                  "GLUT_HAS_TABLET", "GLUT_NUM_SPACEBALL_BUTTONS", "GLUT_NUM_BUTTON_BOX_BUTTONS",
                  "GLUT_NUM_DIALS", "GLUT_NUM_TABLET_BUTTONS", "GLUT_DEVICE_IGNORE_KEY_REPEAT",
                  "GLUT_DEVICE_KEY_REPEAT", "GLUT_HAS_JOYSTICK", "GLUT_OWNS_JOYSTICK", "GLUT_JOYSTICK_BUTTONS",
                  "GLUT_JOYSTICK_AXES", "GLUT_JOYSTICK_POLL_RATE", "GLUT_NUM_MOUSE_BUTTONS"]
LAYER_QUERIES = ["GLUT_OVERLAY_POSSIBLE", "GLUT_LAYER_IN_USE", "GLUT_HAS_OVERLAY", "GLUT_TRANSPARENT_INDEX",
                 "GLUT_NORMAL_DAMAGED", "GLUT_OVERLAY_DAMAGED"]


def probe(glut):
    out = {}

    def get(step, names, call=None):
        for n in names:
            out[f"{step}:{n}"] = (call or glut.glutGet)(getattr(glut, n))

    glut.glutInit([b"probe"])
    get("init", INIT_QUERIES)
    get("init", ["GLUT_MENU_NUM_ITEMS"])
    glut.glutInitWindowSize(50, 40)
    glut.glutInitWindowPosition(10, 20)
    glut.glutInitDisplayMode(glut.GLUT_DOUBLE | glut.GLUT_RGB | glut.GLUT_DEPTH | glut.GLUT_STENCIL)
    get("set", INIT_QUERIES)
    win = out["window"] = glut.glutCreateWindow(b"probe")
    out["current"] = glut.glutGetWindow()
    get("window", WINDOW_QUERIES)
    sub = out["subwindow"] = glut.glutCreateSubWindow(win, 5, 6, 20, 10)
    out["current_sub"] = glut.glutGetWindow()
    get("sub", ["GLUT_WINDOW_WIDTH", "GLUT_WINDOW_HEIGHT", "GLUT_WINDOW_PARENT", "GLUT_WINDOW_NUM_CHILDREN",
                "GLUT_WINDOW_DOUBLEBUFFER"])
    glut.glutSetWindow(win)
    get("back", ["GLUT_WINDOW_NUM_CHILDREN", "GLUT_WINDOW_PARENT"])
    m1 = out["menu1"] = glut.glutCreateMenu(lambda v: None)
    out["current_menu"] = glut.glutGetMenu()
    glut.glutAddMenuEntry(b"one", 1)
    glut.glutAddMenuEntry(b"two", 2)
    get("menu1", ["GLUT_MENU_NUM_ITEMS"])
    m2 = out["menu2"] = glut.glutCreateMenu(lambda v: None)
    glut.glutAddSubMenu(b"sub", m1)
    get("menu2", ["GLUT_MENU_NUM_ITEMS"])
    glut.glutSetMenu(m1)
    glut.glutRemoveMenuItem(1)
    get("removed", ["GLUT_MENU_NUM_ITEMS"])
    glut.glutDestroyMenu(m2)
    out["menu_after_destroy"] = glut.glutGetMenu()
    get("device", DEVICE_QUERIES, glut.glutDeviceGet)
    get("layer", LAYER_QUERIES, glut.glutLayerGet)
    get("game", ["GLUT_GAME_MODE_ACTIVE", "GLUT_GAME_MODE_POSSIBLE"], glut.glutGameModeGet)
    out["modifiers"] = glut.glutGetModifiers()
    out["extension"] = glut.glutExtensionSupported(b"GL_ARB_multitexture")
    out["no_extension"] = glut.glutExtensionSupported(b"GL_SOFTGL_nothing")
    glut.glutSetOption(glut.GLUT_ACTION_ON_WINDOW_CLOSE, glut.GLUT_ACTION_CONTINUE_EXECUTION)
    get("option", ["GLUT_ACTION_ON_WINDOW_CLOSE"])
    glut.glutSetWindow(sub)
    glut.glutDestroyWindow(sub)
    out["after_destroy"] = glut.glutGetWindow()
    glut.glutSetWindow(win)
    get("after", ["GLUT_WINDOW_NUM_CHILDREN"])
    return {k: int(v) for k, v in out.items()}
