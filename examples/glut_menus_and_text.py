"""A course-style GLUT program with a menu, bitmap and stroke text and a status subwindow:
the right mouse button's menu picks the shape and its colour, 'q' leaves the loop.

Written as a PyOpenGL program is, but for the import line:

    SOFTGL_GLUT=offscreen SOFTGL_GLUT_FRAMES=3 \
    SOFTGL_GLUT_EVENTS='[{"frame": 1, "menu": ["Colour", "Green"]}, {"frame": 2, "menu": "Torus"}]' \
    python examples/glut_menus_and_text.py                      # PNG frames
    python examples/glut_menus_and_text.py                      # in the viewer page (right-click)
"""
import sys

from softgl.gl import *      # noqa: F401,F403 - PyOpenGL's names
from softgl.glu import *     # noqa: F401,F403
from softgl.glut import *    # noqa: F401,F403

WIDTH, HEIGHT, STATUS = 320, 240, 24
shape, colour = "Teapot", (0.9, 0.5, 0.2)
COLOURS = {1: ("Orange", (0.9, 0.5, 0.2)), 2: ("Green", (0.3, 0.8, 0.3)), 3: ("Blue", (0.3, 0.5, 0.9))}
SHAPES = {10: "Teapot", 11: "Torus", 12: "Icosahedron"}
main_window = status_window = 0


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, WIDTH / (HEIGHT - STATUS), 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0, 1.5, 5, 0, 0, 0, 0, 1, 0)
    glEnable(GL_LIGHTING)
    glEnable(GL_DEPTH_TEST)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (*colour, 1.0))
    {"Teapot": lambda: glutSolidTeapot(1.0), "Torus": lambda: glutSolidTorus(0.4, 1.0, 16, 32),
     "Icosahedron": glutSolidIcosahedron}[shape]()
    # a title in stroke letters, centred: window coordinates, no lighting
    glDisable(GL_LIGHTING)
    glDisable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, WIDTH, 0, HEIGHT)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    scale = 0.15
    width = sum(glutStrokeWidth(GLUT_STROKE_ROMAN, ord(c)) for c in shape)
    glTranslatef((WIDTH - width * scale) / 2, HEIGHT - 40, 0)
    glScalef(scale, scale, scale)
    glColor3f(1.0, 1.0, 1.0)
    glutStrokeString(GLUT_STROKE_ROMAN, shape.encode())
    glutSwapBuffers()


def status():
    glClearColor(0.2, 0.2, 0.25, 1.0)
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, WIDTH, 0, STATUS)
    glColor3f(0.9, 0.9, 0.6)
    glRasterPos2i(6, 7)
    name = [n for n, c in COLOURS.values() if c == colour][0]
    glutBitmapString(GLUT_BITMAP_HELVETICA_12, f"{shape}, {name} - right-click for the menu".encode())
    glutSwapBuffers()


def pick(value):
    global shape, colour
    if value in COLOURS:
        colour = COLOURS[value][1]
    else:
        shape = SHAPES[value]
    glutPostWindowRedisplay(main_window)
    glutPostWindowRedisplay(status_window)


def keyboard(key, x, y):
    if key == b"q":
        glutLeaveMainLoop()


def main():
    global main_window, status_window
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(WIDTH, HEIGHT)
    main_window = glutCreateWindow(b"menus and text")
    glClearColor(0.1, 0.1, 0.15, 1.0)
    glEnable(GL_LIGHT0)
    glutDisplayFunc(display)
    glutKeyboardFunc(keyboard)
    colours = glutCreateMenu(pick)
    for value, (name, _) in COLOURS.items():
        glutAddMenuEntry(name.encode(), value)
    glutCreateMenu(pick)
    for value, name in SHAPES.items():
        glutAddMenuEntry(name.encode(), value)
    glutAddSubMenu(b"Colour", colours)
    glutAttachMenu(GLUT_RIGHT_BUTTON)
    status_window = glutCreateSubWindow(main_window, 0, HEIGHT - STATUS, WIDTH, STATUS)
    glutDisplayFunc(status)
    glutMainLoop()


if __name__ == "__main__":
    main()
