# A lit teapot with a title in stroke letters and a bitmap-text HUD, written the way GLUT
# tutorials write it (PyOpenGL). Runs on freeglut, and on softgl with its imports swapped.
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

WIDTH, HEIGHT = 200, 150


def text(x, y, font, s):
    glRasterPos2i(x, y)
    for ch in s:
        glutBitmapCharacter(font, ord(ch))


def display():
    glClearColor(0.1, 0.12, 0.2, 1.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, WIDTH / HEIGHT, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0.0, 1.5, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_DEPTH_TEST)
    glLightfv(GL_LIGHT0, GL_POSITION, (2.0, 4.0, 3.0, 0.0))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.8, 0.5, 0.2, 1.0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.5, 0.5, 0.5, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0)
    glRotatef(30.0, 0.0, 1.0, 0.0)
    glutSolidTeapot(1.0)

    # the HUD: window coordinates, no lighting or depth
    glDisable(GL_LIGHTING)
    glDisable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, WIDTH, 0, HEIGHT)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glColor3f(1.0, 1.0, 0.3)
    label = "Utah teapot"
    x = (WIDTH - sum(glutBitmapWidth(GLUT_BITMAP_HELVETICA_18, ord(ch)) for ch in label)) // 2
    text(x, HEIGHT - 22, GLUT_BITMAP_HELVETICA_18, label)
    glColor3f(0.7, 0.9, 1.0)
    text(4, 4, GLUT_BITMAP_8_BY_13, "fps: 60  size: %dx%d" % (WIDTH, HEIGHT))
    glRasterPos2i(4, 40)
    glutBitmapString(GLUT_BITMAP_TIMES_ROMAN_10, b"line one\nline two")
    glPushMatrix()
    glTranslatef(120.0, 30.0, 0.0)
    glScalef(0.09, 0.09, 1.0)
    glColor3f(1.0, 0.5, 0.5)
    for ch in "GLUT":
        glutStrokeCharacter(GLUT_STROKE_ROMAN, ord(ch))
    glPopMatrix()
    glutSwapBuffers()


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(WIDTH, HEIGHT)
    glutCreateWindow(b"hud teapot")
    glutDisplayFunc(display)
    glutMainLoop()


if __name__ == "__main__":
    main()
