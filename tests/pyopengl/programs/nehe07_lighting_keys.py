"""NeHe lesson 7 style: a lit cube with ctypes light arrays; 'l' toggles the light and the
arrow keys spin it."""
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

xrot = 20.0
yrot = 30.0
light = True

LightAmbient = GLfloat_4(0.5, 0.5, 0.5, 1.0)
LightDiffuse = (GLfloat * 4)(1.0, 1.0, 1.0, 1.0)
LightPosition = GLfloat_4(0.0, 0.0, 2.0, 1.0)


def init():
    glShadeModel(GL_SMOOTH)
    glClearColor(0.0, 0.0, 0.0, 0.5)
    glClearDepth(1.0)
    glEnable(GL_DEPTH_TEST)
    glDepthFunc(GL_LEQUAL)
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST)
    glLightfv(GL_LIGHT1, GL_AMBIENT, LightAmbient)
    glLightfv(GL_LIGHT1, GL_DIFFUSE, LightDiffuse)
    glLightfv(GL_LIGHT1, GL_POSITION, LightPosition)
    glLight(GL_LIGHT1, GL_SPECULAR, [0.3, 0.3, 0.3])        # three components, as PyOpenGL allows
    glEnable(GL_LIGHT1)
    glEnable(GL_LIGHTING)
    glEnable(GL_COLOR_MATERIAL)
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE)


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, float(w) / float(h), 0.1, 100.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -5.0)
    glRotatef(xrot, 1.0, 0.0, 0.0)
    glRotatef(yrot, 0.0, 1.0, 0.0)
    glColor3f(0.8, 0.6, 0.3)
    glBegin(GL_QUADS)
    for n, corners in (((0, 0, 1), [(-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)]),
                       ((0, 0, -1), [(-1, -1, -1), (-1, 1, -1), (1, 1, -1), (1, -1, -1)]),
                       ((0, 1, 0), [(-1, 1, -1), (-1, 1, 1), (1, 1, 1), (1, 1, -1)]),
                       ((0, -1, 0), [(-1, -1, -1), (1, -1, -1), (1, -1, 1), (-1, -1, 1)]),
                       ((1, 0, 0), [(1, -1, -1), (1, 1, -1), (1, 1, 1), (1, -1, 1)]),
                       ((-1, 0, 0), [(-1, -1, -1), (-1, -1, 1), (-1, 1, 1), (-1, 1, -1)])):
        glNormal(*n)
        for v in corners:
            glVertex(v)
    glEnd()
    glutSwapBuffers()


def keyboard(key, x, y):
    global light
    if key == b"\x1b":
        sys.exit(0)
    if key in (b"l", b"L"):
        light = not light
        (glEnable if light else glDisable)(GL_LIGHTING)
    glutPostRedisplay()


def special(key, x, y):
    global xrot, yrot
    if key == GLUT_KEY_UP:
        xrot -= 15.0
    elif key == GLUT_KEY_DOWN:
        xrot += 15.0
    elif key == GLUT_KEY_LEFT:
        yrot -= 15.0
    elif key == GLUT_KEY_RIGHT:
        yrot += 15.0
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(160, 120)
glutCreateWindow(b"NeHe lesson 7")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutSpecialFunc(special)
glutMainLoop()
