"""A course-style GLUT program: a lit teapot that spins, 'l' toggles the light, arrows tilt it.

Written as a PyOpenGL program is, but for the import line:

    from OpenGL.GL import *; from OpenGL.GLU import *; from OpenGL.GLUT import *

    SOFTGL_GLUT=offscreen SOFTGL_GLUT_FRAMES=60 python examples/spinning_teapot.py   # PNG frames
    python examples/spinning_teapot.py                                                # in the viewer page
"""
import sys

from softgl.gl import *      # noqa: F401,F403 - PyOpenGL's names
from softgl.glu import *     # noqa: F401,F403
from softgl.glut import *    # noqa: F401,F403

angle, tilt, lit = 0.0, 20.0, True


def init():
    glClearColor(0.1, 0.1, 0.15, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (2.0, 3.0, 4.0, 1.0))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.8, 0.3, 0.2, 1.0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 50.0)


def reshape(width, height):
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, width / max(height, 1), 1.0, 50.0)
    glMatrixMode(GL_MODELVIEW)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0.0, 0.0, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    glRotatef(tilt, 1.0, 0.0, 0.0)
    glRotatef(angle, 0.0, 1.0, 0.0)
    glutSolidTeapot(1.0)
    glutSwapBuffers()


def idle():
    global angle
    angle = (angle + 2.0) % 360.0
    glutPostRedisplay()


def keyboard(key, x, y):
    global lit
    if key == b"l":
        lit = not lit
        (glEnable if lit else glDisable)(GL_LIGHTING)
        glutPostRedisplay()
    elif key in (b"q", b"\x1b"):
        glutLeaveMainLoop()


def special(key, x, y):
    global tilt
    tilt += {GLUT_KEY_UP: -5.0, GLUT_KEY_DOWN: 5.0}.get(key, 0.0)
    glutPostRedisplay()


if __name__ == "__main__":
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(480, 360)
    glutCreateWindow(b"spinning teapot")
    init()
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutIdleFunc(idle)
    glutKeyboardFunc(keyboard)
    glutSpecialFunc(special)
    glutMainLoop()
