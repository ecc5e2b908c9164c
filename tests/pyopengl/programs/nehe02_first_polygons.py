"""NeHe lesson 2 style: a triangle and a square, with PyOpenGL's short aliases."""
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

ESCAPE = b"\x1b"
window = 0


def InitGL(Width, Height):
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glClearDepth(1.0)
    glDepthFunc(GL_LESS)
    glEnable(GL_DEPTH_TEST)
    glShadeModel(GL_SMOOTH)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, float(Width) / float(Height), 0.1, 100.0)
    glMatrixMode(GL_MODELVIEW)


def ReSizeGLScene(Width, Height):
    if Height == 0:
        Height = 1
    glViewport(0, 0, Width, Height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, float(Width) / float(Height), 0.1, 100.0)
    glMatrixMode(GL_MODELVIEW)


def DrawGLScene():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glTranslate(-1.5, 0.0, -6.0)
    glBegin(GL_POLYGON)
    glColor(1.0, 0.0, 0.0)
    glVertex(0.0, 1.0, 0.0)
    glColor((0.0, 1.0, 0.0))
    glVertex((1.0, -1.0, 0.0))
    glColor3f(0.0, 0.0, 1.0)
    glVertex3f(-1.0, -1.0, 0.0)
    glEnd()
    glTranslate(3.0, 0.0, 0.0)
    glColor(0.5, 0.5, 1.0, 1.0)
    glBegin(GL_QUADS)
    glVertex(-1.0, 1.0, 0.0)
    glVertex(1.0, 1.0, 0.0)
    glVertex(1.0, -1.0, 0.0)
    glVertex(-1.0, -1.0, 0.0)
    glEnd()
    glutSwapBuffers()


def keyPressed(*args):
    if args[0] == ESCAPE:
        glutDestroyWindow(window)
        sys.exit()


def main():
    global window
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
    glutInitWindowSize(160, 120)
    glutInitWindowPosition(0, 0)
    window = glutCreateWindow(b"Jeff Molofee's GL Code Tutorial ... NeHe '99")
    glutDisplayFunc(DrawGLScene)
    glutIdleFunc(DrawGLScene)
    glutReshapeFunc(ReSizeGLScene)
    glutKeyboardFunc(keyPressed)
    InitGL(160, 120)
    glutMainLoop()


print("Hit ESC key to quit.")
main()
