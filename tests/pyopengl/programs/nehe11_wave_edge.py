"""NeHe lesson 11 reduced (the PyOpenGL-Demo version): its waving, non-planar quad mesh with
front faces drawn as lines over filled back faces, cut to the mesh's last columns, where
the lesson's 46 x 46 point array leaves a zero column that folds each quad into a fan."""
import sys
from math import sin

import numpy
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

COLUMNS = range(41, 45)
points = numpy.zeros((46, 46, 3), "f")
for x in range(45):
    for y in range(45):
        points[x][y] = (x / 5.0 - 4.5, y / 5.0 - 4.5, sin(x / 5.0 * 40.0 / 360.0 * 3.141592654 * 2.0))


def reshape(width, height):
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, float(width) / float(height), 0.1, 100.0)
    glMatrixMode(GL_MODELVIEW)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glTranslatef(-2.5, 0.0, -6.0)
    glBegin(GL_QUADS)
    for x in COLUMNS:
        for y in range(45):
            glColor3f(0.0, 0.0, 0.0)
            glVertex3f(*points[x][y])
            glColor3f(0.0, 0.5, 0.0)
            glVertex3f(*points[x][y + 1])
            glVertex3f(*points[x + 1][y + 1])
            glVertex3f(*points[x + 1][y])
    glEnd()
    glutSwapBuffers()


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
    glutInitWindowSize(200, 150)
    glutCreateWindow(b"Wave by RISC, reduced")
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glDepthFunc(GL_LESS)
    glEnable(GL_DEPTH_TEST)
    glPolygonMode(GL_BACK, GL_FILL)
    glPolygonMode(GL_FRONT, GL_LINE)
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutMainLoop()


main()
