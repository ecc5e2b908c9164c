"""A one-key GLUT program for the viewer tests: the clear colour's red turns from 0 to 1 on "r"."""


def key_window():
    """Create the program's window (64 x 48) and return it, callbacks set."""
    from softgl import gl, glut
    import softgl.glut_window as gw
    glut.glutInit()
    glut.glutInitWindowSize(64, 48)
    glut.glutCreateWindow(b"keys")
    red = [0.0]

    def display():
        gl.glClearColor(red[0], 0.2, 0.3, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        glut.glutSwapBuffers()

    def keyboard(key, x, y):
        if key == b"r":
            red[0] = 1.0
            glut.glutPostRedisplay()
    glut.glutDisplayFunc(display)
    glut.glutKeyboardFunc(keyboard)
    return gw.window
