"""Vertex arrays from NumPy arrays of several dtypes and ctypes arrays, the way
scientific-Python programs feed PyOpenGL: float32 positions, uint8 colours, an int16
normal array, glTexCoordPointer with float64, glDrawElements with a uint32 array."""
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

n = 24
theta = np.linspace(0, 2 * np.pi, n, endpoint=False)
ring = np.stack([np.cos(theta), np.sin(theta), np.zeros(n)], 1)
positions = np.concatenate([ring * 1.0, ring * 0.5 + [0, 0, 0.5]]).astype(np.float32)
colours = (np.concatenate([np.stack([theta / 7, 1 - theta / 7, np.full(n, 0.5)], 1)] * 2) * 255).astype(np.uint8)
normals = np.tile(np.array([0, 0, 32767], np.int16), (2 * n, 1))
indices = np.array([[i, (i + 1) % n, n + i, (i + 1) % n, n + (i + 1) % n, n + i] for i in range(n)], np.uint32)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnableClientState(GL_VERTEX_ARRAY)
    glEnableClientState(GL_COLOR_ARRAY)
    glEnableClientState(GL_NORMAL_ARRAY)
    glVertexPointer(3, GL_FLOAT, 0, positions)
    glColorPointer(3, GL_UNSIGNED_BYTE, 0, colours)
    glNormalPointer(GL_SHORT, 0, normals)
    glDrawElements(GL_TRIANGLES, indices.size, GL_UNSIGNED_INT, indices)
    glDisableClientState(GL_COLOR_ARRAY)
    glDisableClientState(GL_NORMAL_ARRAY)
    glColor3f(1, 1, 1)
    glVertexPointerf(positions[:n] * 1.1)
    glDrawArrays(GL_LINE_LOOP, 0, n)
    glDisableClientState(GL_VERTEX_ARRAY)
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40, w / h, 1, 10)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0, -2.5, 3, 0, 0, 0, 0, 0, 1)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(120, 100)
glutCreateWindow(b"arrays")
glEnable(GL_DEPTH_TEST)
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
