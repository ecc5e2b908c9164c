"""NeHe lesson 5 as a PyOpenGL program: a spinning pyramid and cube. Unmodified PyOpenGL code;
``softgl run examples/pyopengl_nehe05.py`` runs it on softgl (see the README)."""
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

rtri = 0.0
rquad = 0.0


def init(width, height):
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glClearDepth(1.0)
    glDepthFunc(GL_LESS)
    glEnable(GL_DEPTH_TEST)
    glShadeModel(GL_SMOOTH)
    resize(width, height)


def resize(width, height):
    height = max(height, 1)
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, width / height, 0.1, 100.0)
    glMatrixMode(GL_MODELVIEW)


def pyramid():
    glBegin(GL_TRIANGLES)
    for colours, corners in (
            (((1, 0, 0), (0, 1, 0), (0, 0, 1)), ((0, 1, 0), (-1, -1, 1), (1, -1, 1))),
            (((1, 0, 0), (0, 0, 1), (0, 1, 0)), ((0, 1, 0), (1, -1, 1), (1, -1, -1))),
            (((1, 0, 0), (0, 1, 0), (0, 0, 1)), ((0, 1, 0), (1, -1, -1), (-1, -1, -1))),
            (((1, 0, 0), (0, 0, 1), (0, 1, 0)), ((0, 1, 0), (-1, -1, -1), (-1, -1, 1)))):
        for c, v in zip(colours, corners):
            glColor3f(*c)
            glVertex3f(*v)
    glEnd()


def cube():
    glBegin(GL_QUADS)
    faces = [((0.0, 1.0, 0.0), [(1, 1, -1), (-1, 1, -1), (-1, 1, 1), (1, 1, 1)]),
             ((1.0, 0.5, 0.0), [(1, -1, 1), (-1, -1, 1), (-1, -1, -1), (1, -1, -1)]),
             ((1.0, 0.0, 0.0), [(1, 1, 1), (-1, 1, 1), (-1, -1, 1), (1, -1, 1)]),
             ((1.0, 1.0, 0.0), [(1, -1, -1), (-1, -1, -1), (-1, 1, -1), (1, 1, -1)]),
             ((0.0, 0.0, 1.0), [(-1, 1, 1), (-1, 1, -1), (-1, -1, -1), (-1, -1, 1)]),
             ((1.0, 0.0, 1.0), [(1, 1, -1), (1, 1, 1), (1, -1, 1), (1, -1, -1)])]
    for colour, corners in faces:
        glColor3fv(colour)
        for v in corners:
            glVertex3fv(v)
    glEnd()


def draw():
    global rtri, rquad
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glTranslatef(-1.5, 0.0, -6.0)
    glRotatef(rtri, 0.0, 1.0, 0.0)
    pyramid()
    glLoadIdentity()
    glTranslatef(1.5, 0.0, -7.0)
    glRotate(rquad, 1.0, 1.0, 1.0)
    cube()
    rtri += 7.0
    rquad -= 5.5
    glutSwapBuffers()


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
    glutInitWindowSize(160, 120)
    glutCreateWindow("NeHe lesson 5")
    glutDisplayFunc(draw)
    glutIdleFunc(glutPostRedisplay)
    glutReshapeFunc(resize)
    init(160, 120)
    glutMainLoop()


if __name__ == "__main__":
    main()
