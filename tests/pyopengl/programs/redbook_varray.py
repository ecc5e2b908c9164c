"""The red book's varray.c: vertex and colour arrays set with PyOpenGL's typed pointer
calls, drawn with glDrawElementsub and glDrawArrays; a mouse click switches the mode."""
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLUT import *

POINTER, INTERLEAVED = 1, 2
setup_method = POINTER

vertices = [[25, 25], [100, 325], [175, 25], [175, 325], [250, 25], [325, 325]]
colors = np.array([[1.0, 0.2, 0.2], [0.2, 0.2, 1.0], [0.8, 1.0, 0.2],
                   [0.75, 0.75, 0.75], [0.35, 0.35, 0.35], [0.5, 0.5, 0.5]])


def setup_pointers():
    glEnableClientState(GL_VERTEX_ARRAY)
    glEnableClientState(GL_COLOR_ARRAY)
    glVertexPointeri(vertices)
    glColorPointerf(colors)


def setup_bytes():
    glEnableClientState(GL_VERTEX_ARRAY)
    glEnableClientState(GL_COLOR_ARRAY)
    glVertexPointerd(np.array(vertices, np.int64) + 10)
    glColorPointerub((colors * 255).astype(np.uint8))


def init():
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glShadeModel(GL_SMOOTH)
    setup_pointers()


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glDrawElementsub(GL_TRIANGLES, [0, 1, 2, 3, 4, 5])
    glDrawArrays(GL_POINTS, 0, 6)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0.0, 350.0, 0.0, 350.0, -1.0, 1.0)
    glMatrixMode(GL_MODELVIEW)


def mouse(button, state, x, y):
    global setup_method
    if button == GLUT_LEFT_BUTTON and state == GLUT_DOWN:
        if setup_method == POINTER:
            setup_method = INTERLEAVED
            setup_bytes()
        else:
            setup_method = POINTER
            setup_pointers()
        glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(140, 140)
glutCreateWindow(sys.argv[0])
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMouseFunc(mouse)
glutMainLoop()
