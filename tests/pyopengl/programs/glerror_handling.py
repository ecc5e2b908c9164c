"""A program that leans on PyOpenGL's error checking: a bad call raises GLError, which it
catches and reports by colour; its keyboard handler exits with a code of its own."""
import sys

from OpenGL.GL import *
from OpenGL.GLUT import *
from OpenGL.error import GLError as ErrorClass

caught = []


def display():
    glClearColor(0.0, 0.0, 0.2, 1.0)
    glClear(GL_COLOR_BUFFER_BIT)
    try:
        glMatrixMode(GL_TEXTURE_2D)                 # not a matrix mode
    except GLError as err:
        caught.append(err.err)
    try:
        glBegin(GL_QUADS)
        glVertex2f(0, 0)
        glBegin(GL_QUADS)                           # nested: reported at glEnd
        glEnd()
    except ErrorClass as err:
        caught.append(err.err)
    assert glGetError() == GL_NO_ERROR
    glBegin(GL_TRIANGLES)
    for i, code in enumerate(caught[:6]):
        glColor3f(1.0 if code == GL_INVALID_ENUM else 0.0, 1.0 if code == GL_INVALID_OPERATION else 0.0, 0.3)
        x = -1.0 + 0.3 * i
        glVertex2f(x, -0.5)
        glVertex2f(x + 0.25, -0.5)
        glVertex2f(x + 0.125, 0.5)
    glEnd()
    glFlush()


def keyboard(key, x, y):
    if key == b"q":
        sys.exit(3)
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(120, 80)
glutCreateWindow(b"errors")
glutDisplayFunc(display)
glutKeyboardFunc(keyboard)
glutMainLoop()
