"""A course lab's toon shader on GLUT's teapot: per-fragment lighting from gl_LightSource,
three bands chosen in a loop, silhouettes discarded, a uniform colour; the teapot turns with
the arrow keys."""
import sys

from OpenGL.GL import *
from OpenGL.GL import shaders
from OpenGL.GLUT import *

angle = [20.0]

VERTEX = """
varying vec3 normal;
varying vec3 position;
void main() {
    normal = gl_NormalMatrix * gl_Normal;
    position = vec3(gl_ModelViewMatrix * gl_Vertex);
    gl_Position = ftransform();
}
"""
FRAGMENT = """
uniform vec3 base;
varying vec3 normal;
varying vec3 position;
void main() {
    vec3 n = normalize(normal);
    if (abs(dot(n, normalize(-position))) < 0.2)
        discard;
    float d = max(dot(n, normalize(gl_LightSource[0].position.xyz - position)), 0.0);
    float shade = 0.3;
    for (int i = 2; i >= 0; i--) {
        if (d > float(i) * 0.3) {
            shade = 0.4 + float(i) * 0.3;
            break;
        }
    }
    gl_FragColor = vec4(base * shade, 1.0);
}
"""


def display():
    glClearColor(0.9, 0.9, 0.85, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-0.6, 0.6, -0.45, 0.45, 1.0, 10.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glLightfv(GL_LIGHT0, GL_POSITION, (2.0, 3.0, 4.0, 1.0))
    glTranslatef(0, -0.1, -3)
    glRotatef(angle[0], 0, 1, 0)
    glUseProgram(program)
    glUniform3f(glGetUniformLocation(program, "base"), 0.9, 0.45, 0.2)
    glutSolidTeapot(0.8)
    glUseProgram(0)
    glutSwapBuffers()


def special(key, x, y):
    if key == GLUT_KEY_LEFT:
        angle[0] -= 30
    elif key == GLUT_KEY_RIGHT:
        angle[0] += 30
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(160, 120)
glutCreateWindow(b"toon teapot")
program = shaders.compileProgram(shaders.compileShader(VERTEX, GL_VERTEX_SHADER),
                                 shaders.compileShader(FRAGMENT, GL_FRAGMENT_SHADER))
glutDisplayFunc(display)
glutSpecialFunc(special)
glutMainLoop()
