"""A program that reads GL back the PyOpenGL way: glGetFloat for the matrices (with
gluProject), glReadPixelsf/glReadPixelsub for pixels, glGetTexImage for a texture, and
draws what it read as the next frame's marker and clear colour."""
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

frame = 0
seen = [0.0, 0.0, 0.0]
tex = None


def init():
    global tex
    tex = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, tex)
    glTexImage2Dub(GL_TEXTURE_2D, 0, GL_RGB, 0, GL_RGB, np.full((4, 4, 3), (200, 100, 50), np.uint8))
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)


def display():
    global frame, seen
    glClearColor(seen[0], seen[1], seen[2], 1.0)
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glRotatef(20.0 * frame, 0, 0, 1)
    modelview = glGetFloatv(GL_MODELVIEW_MATRIX)
    projection = glGetDouble(GL_PROJECTION_MATRIX)
    viewport = glGetInteger(GL_VIEWPORT)
    x, y, _ = gluProject(0.5, 0.0, 0.0, modelview.astype(np.float64), projection, viewport)
    texels = glGetTexImagef(GL_TEXTURE_2D, 0, GL_RGB)
    glColor3f(*texels.reshape(-1, 3)[0])
    glBegin(GL_TRIANGLES)
    glVertex2f(0.0, 0.0)
    glVertex2f(0.5, 0.0)
    glVertex2f(0.0, 0.5)
    glEnd()
    centre = glReadPixelsf(int(x) - 2, int(y), 1, 1, GL_RGB)
    as_bytes = glReadPixelsub(int(x) - 2, int(y), 1, 1, GL_RGB)
    assert isinstance(as_bytes, bytes) and len(as_bytes) == 3
    seen = [float(v) * 0.5 for v in np.asarray(centre).reshape(-1)[:3]]
    frame += 1
    glutSwapBuffers()


def idle():
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(100, 100)
glutCreateWindow("readback")
init()
glutDisplayFunc(display)
glutIdleFunc(idle)
glutMainLoop()
