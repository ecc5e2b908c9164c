"""OpenGL.ERROR_CHECKING = False before OpenGL.GL: bad calls raise nothing and the program
polls glGetError itself, drawing one bar per code it got."""
import sys

import OpenGL
OpenGL.ERROR_CHECKING = False
from OpenGL.GL import *  # noqa: E402
from OpenGL.GLUT import *  # noqa: E402

codes = []


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glEnable(0x1234)
    codes.append(glGetError())
    glLineWidth(-1.0)
    codes.append(glGetError())
    glPopMatrix()
    codes.append(glGetError())
    glBegin(GL_LINES)
    for i, code in enumerate(codes[-3:]):
        glColor3ub((code - 1279) * 50, 255 - (code - 1279) * 50, 128)
        glVertex2f(-0.9 + 0.6 * i, -0.8)
        glVertex2f(-0.9 + 0.6 * i, 0.8)
    glEnd()
    glRectf(0.6, -0.2, 0.9, 0.2)
    glFlush()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(100, 60)
glutCreateWindow(b"unchecked")
glutDisplayFunc(display)
glutMainLoop()
