"""The red book's checker.c: a checkerboard texture built as a bytes string, on a flat
and a tilted quad; glTexParameter picks the f/i call from the value's type."""
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

CHECK_W = CHECK_H = 64
tex_name = None


def make_check_image():
    rows = []
    for i in range(CHECK_H):
        for j in range(CHECK_W):
            c = 255 if ((i & 0x8) == 0) ^ ((j & 0x8) == 0) else 0
            rows.append(bytes((c, c, c, 255)))
    return b"".join(rows)


def init():
    global tex_name
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glShadeModel(GL_FLAT)
    glEnable(GL_DEPTH_TEST)
    image = make_check_image()
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    tex_name = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, tex_name)
    glTexParameter(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT)
    glTexParameter(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, CHECK_W, CHECK_H, 0, GL_RGBA, GL_UNSIGNED_BYTE, image)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_TEXTURE_2D)
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL)
    glBindTexture(GL_TEXTURE_2D, tex_name)
    glBegin(GL_QUADS)
    glTexCoord(0.0, 0.0); glVertex3f(-2.0, -1.0, 0.0)
    glTexCoord(0.0, 1.0); glVertex3f(-2.0, 1.0, 0.0)
    glTexCoord(1.0, 1.0); glVertex3f(0.0, 1.0, 0.0)
    glTexCoord(1.0, 0.0); glVertex3f(0.0, -1.0, 0.0)
    glTexCoord2f(0.0, 0.0); glVertex3f(1.0, -1.0, 0.0)
    glTexCoord2f(0.0, 1.0); glVertex3f(1.0, 1.0, 0.0)
    glTexCoord2f(1.0, 1.0); glVertex3f(2.41421, 1.0, -1.41421)
    glTexCoord2f(1.0, 0.0); glVertex3f(2.41421, -1.0, -1.41421)
    glEnd()
    glFlush()
    glDisable(GL_TEXTURE_2D)


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(60.0, w / h, 1.0, 30.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -3.6)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(160, 120)
glutCreateWindow(sys.argv[0])
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
