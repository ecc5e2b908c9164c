"""A GLUT program's menus in the viewer: the page gets the menus attached to the window's
buttons, and picking an entry runs the menu's callback with the entry's value."""
import json

import numpy as np

from .test_server import frame, get, post, serve


def menu_window():
    from softgl import gl, glut
    import softgl.glut_window as gw
    glut.glutInit()
    glut.glutInitWindowSize(48, 32)
    glut.glutCreateWindow(b"menus")
    colour = [(0.0, 0.0, 0.0)]

    def display():
        gl.glClearColor(*colour[0], 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        glut.glutSwapBuffers()

    def pick(value):
        colour[0] = {1: (1.0, 0.0, 0.0), 2: (0.0, 1.0, 0.0)}[value]
        glut.glutPostRedisplay()
    glut.glutDisplayFunc(display)
    sub = glut.glutCreateMenu(pick)
    glut.glutAddMenuEntry(b"Red", 1)
    glut.glutAddMenuEntry(b"Green", 2)
    glut.glutCreateMenu(pick)
    glut.glutAddSubMenu(b"Colour", sub)
    glut.glutAttachMenu(glut.GLUT_RIGHT_BUTTON)
    return gw.window


def test_menu_in_the_viewer():
    from softgl.viewer.server import GlutApp
    url, srv = serve(GlutApp(menu_window()))
    try:
        params = json.loads(get(url + "/params.json")[2])
        assert params["menus"] == {"2": [["Colour", [["Red", 1], ["Green", 2]]]]}
        assert frame(url)[0, 0, :3].tolist() == [0, 0, 0]
        assert post(url, {"menu": [2, 5, 6, "Colour", "Green"]})[0] == 200
        assert np.array_equal(frame(url)[0, 0, :3], [0, 255, 0])
        for bad in ([2, 5, 6, "Colour"], [0, 5, 6, "Red"], [2, 5, "x", "Red"], [2, 5, 6, "Colour", "Blue"], "Red"):
            assert post(url, {"menu": bad})[0] == 400
    finally:
        srv.shutdown()
        srv.server_close()
