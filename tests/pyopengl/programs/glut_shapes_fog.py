"""A GLUT shapes demo as course notes write it: a torus, a cone and wire cubes in display
lists called with glCallLists on a bytes string, linear fog, gluLookAt, and keys that
move the eye ('w', 's') or toggle the fog ('f')."""
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

eye_z = 6.0
fog = True
base = 0


def build_lists():
    global base
    base = glGenLists(3)
    glNewList(base, GL_COMPILE)
    glColor3f(0.9, 0.4, 0.2)
    glutSolidTorus(0.3, 0.9, 16, 24)
    glEndList()
    glNewList(base + 1, GL_COMPILE)
    glPushMatrix()
    glTranslatef(1.8, -0.5, -1.5)
    glRotate(-90, 1, 0, 0)
    glColor3f(0.2, 0.7, 0.9)
    glutSolidCone(0.6, 1.5, 20, 4)
    glPopMatrix()
    glEndList()
    glNewList(base + 2, GL_COMPILE)
    glDisable(GL_LIGHTING)
    glColor3f(1.0, 1.0, 1.0)
    for x in (-2.0, 0.0, 2.0):
        glPushMatrix()
        glTranslatef(x, 1.6, -3.0)
        glutWireCube(0.8)
        glPopMatrix()
    glEnable(GL_LIGHTING)
    glEndList()


def init():
    glClearColor(0.5, 0.5, 0.55, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, [2.0, 4.0, 3.0, 1.0])
    glEnable(GL_COLOR_MATERIAL)
    glFogi(GL_FOG_MODE, GL_LINEAR)
    glFogfv(GL_FOG_COLOR, (0.5, 0.5, 0.55))
    glFogf(GL_FOG_START, 4.0)
    glFogf(GL_FOG_END, 11.0)
    build_lists()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    (glEnable if fog else glDisable)(GL_FOG)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0.0, 1.5, eye_z, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    glListBase(base)
    glCallLists(b"\x00\x01\x02")
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(50.0, w / h, 1.0, 30.0)
    glMatrixMode(GL_MODELVIEW)


def keyboard(key, x, y):
    global eye_z, fog
    if key == b"w":
        eye_z -= 1.0
    elif key == b"s":
        eye_z += 1.5
    elif key == b"f":
        fog = not fog
    elif key == b"\x1b":
        sys.exit(0)
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(160, 120)
glutCreateWindow(b"shapes and fog")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutMainLoop()
