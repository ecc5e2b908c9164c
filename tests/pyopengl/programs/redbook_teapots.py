"""The red book's teapots.c, smaller: teapots of different materials set with glMaterial
and glMaterialfv from tuples and GLfloat arrays; a timer turns the light."""
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

angle = 0.0

MATERIALS = [
    ((0.0215, 0.1745, 0.0215), (0.07568, 0.61424, 0.07568), (0.633, 0.727811, 0.633), 0.6),       # emerald
    ((0.1745, 0.01175, 0.01175), (0.61424, 0.04136, 0.04136), (0.727811, 0.626959, 0.626959), 0.6),  # ruby
    ((0.24725, 0.1995, 0.0745), (0.75164, 0.60648, 0.22648), (0.628281, 0.555802, 0.366065), 0.4),  # gold
    ((0.0, 0.0, 0.0), (0.5, 0.0, 0.0), (0.7, 0.6, 0.6), 0.25),                                       # red plastic
]


def init():
    glLightfv(GL_LIGHT0, GL_AMBIENT, GLfloat_4(0.0, 0.0, 0.0, 1.0))
    glLightfv(GL_LIGHT0, GL_DIFFUSE, GLfloat_4(1.0, 1.0, 1.0, 1.0))
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, [0.2, 0.2, 0.2, 1.0])
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 0)
    glFrontFace(GL_CW)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_AUTO_NORMAL)
    glEnable(GL_NORMALIZE)
    glEnable(GL_DEPTH_TEST)


def teapot(x, y, material):
    ambient, diffuse, specular, shininess = material
    glPushMatrix()
    glTranslate(x, y, 0.0)
    glMaterialfv(GL_FRONT, GL_AMBIENT, GLfloat_3(*ambient))
    glMaterial(GL_FRONT, GL_DIFFUSE, diffuse)
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular)
    glMaterial(GL_FRONT, GL_SHININESS, shininess * 128.0)
    glutSolidTeapot(1.0)
    glPopMatrix()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glPushMatrix()
    glRotate(angle, 0, 1, 0)
    glLightfv(GL_LIGHT0, GL_POSITION, (1.0, 3.0, 3.0, 0.0))
    glPopMatrix()
    for i, m in enumerate(MATERIALS):
        teapot(3.5 + 7.0 * (i % 2), 4.0 + 8.0 * (i // 2), m)
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0.0, 14.0, 0.0, 14.0 * h / w, -10.0, 10.0)
    glMatrixMode(GL_MODELVIEW)


def timer(value):
    global angle
    angle += 30.0
    glutPostRedisplay()
    glutTimerFunc(50, timer, value + 1)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(140, 120)
glutCreateWindow("teapots")
init()
glutReshapeFunc(reshape)
glutDisplayFunc(display)
glutTimerFunc(50, timer, 0)
glutMainLoop()
