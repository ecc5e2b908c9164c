# A banner of stroke text around a wire sphere, centred with glutStrokeWidth, as a GLUT
# tutorial draws it (PyOpenGL). Runs on freeglut, and on softgl with its imports swapped.
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *


def stroke_width(font, s):
    return sum(glutStrokeWidth(font, ord(ch)) for ch in s)


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-w / 2, w / 2, -h / 2, h / 2, -200, 200)
    glMatrixMode(GL_MODELVIEW)


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glLoadIdentity()
    glColor3f(0.3, 0.8, 0.4)
    glPushMatrix()
    glRotatef(20, 1, 0, 0)
    glutWireSphere(45.0, 12, 8)
    glPopMatrix()
    for k, (line, font) in enumerate((("Hello, GLUT", GLUT_STROKE_ROMAN), ("mono 0123", GLUT_STROKE_MONO_ROMAN))):
        glPushMatrix()
        scale = 0.16 - 0.04 * k
        glTranslatef(-stroke_width(font, line) * scale / 2, 52 - 120 * k, 0)
        glScalef(scale, scale, scale)
        glColor3f(1.0, 0.9 - 0.4 * k, 0.3 + 0.5 * k)
        glLineWidth(1.0 + k)
        for ch in line:
            glutStrokeCharacter(font, ord(ch))
        glPopMatrix()
    glLineWidth(1.0)
    glutSwapBuffers()


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
    glutInitWindowSize(220, 160)
    glutCreateWindow(b"stroke banner")
    glClearColor(0.0, 0.0, 0.0, 1.0)
    glutReshapeFunc(reshape)
    glutDisplayFunc(display)
    glutMainLoop()


if __name__ == "__main__":
    main()
