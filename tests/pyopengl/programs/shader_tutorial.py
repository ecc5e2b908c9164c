"""Mike Fletcher's PyOpenGL shader tutorials (OpenGLContext's shader_1 .. shader_3), as a GLUT
program: OpenGL.GL.shaders' compileShader/compileProgram, a VBO of interleaved vertices,
generic attributes through glVertexAttribPointer offsets, a uniform animated per frame."""
import sys

from numpy import array
from OpenGL.GL import *
from OpenGL.GL import shaders
from OpenGL.arrays import vbo
from OpenGL.GLUT import *

frame = [0]


def init():
    global shader, vertices, locations, tween
    vertex = shaders.compileShader("""
    uniform float tween;
    attribute vec3 position;
    attribute vec3 tweened;
    attribute vec3 color;
    varying vec4 baseColor;
    void main() {
        gl_Position = gl_ModelViewProjectionMatrix * mix(vec4(position, 1.0), vec4(tweened, 1.0), tween);
        baseColor = vec4(color, 1.0);
    }""", GL_VERTEX_SHADER)
    fragment = shaders.compileShader("""
    varying vec4 baseColor;
    void main() { gl_FragColor = baseColor; }""", GL_FRAGMENT_SHADER)
    shader = shaders.compileProgram(vertex, fragment)
    vertices = vbo.VBO(array([
        [0, 1, 0, 1, 3, 0, 0, 1, 0], [-1, -1, 0, -3, -1, 0, 1, 1, 0], [1, -1, 0, 1, -1, 0, 0, 1, 1],
        [2, -1, 0, 2, -1, 0, 1, 0, 0], [4, -1, 0, 4, -1, 0, 0, 1, 0], [4, 1, 0, 4, 9, 0, 0, 0, 1],
        [2, -1, 0, 2, -1, 0, 1, 0, 0], [4, 1, 0, 1, 3, 0, 0, 0, 1], [2, 1, 0, 1, -1, 0, 0, 1, 1],
    ], 'f'))
    locations = {name: glGetAttribLocation(shader, name) for name in ("position", "tweened", "color")}
    tween = glGetUniformLocation(shader, "tween")


def display():
    glClearColor(0.1, 0.1, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-5, 5, -3, 4, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    shaders.glUseProgram(shader)
    try:
        vertices.bind()
        try:
            glUniform1f(tween, 0.3 * frame[0])
            for name, offset in (("position", 0), ("tweened", 12), ("color", 24)):
                glEnableVertexAttribArray(locations[name])
                glVertexAttribPointer(locations[name], 3, GL_FLOAT, False, 36, vertices + offset)
            glDrawArrays(GL_TRIANGLES, 0, 9)
        finally:
            vertices.unbind()
            for loc in locations.values():
                glDisableVertexAttribArray(loc)
    finally:
        shaders.glUseProgram(0)
    glutSwapBuffers()
    frame[0] += 1


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE)
glutInitWindowSize(200, 140)
glutCreateWindow(b"shader tutorial")
init()
glutDisplayFunc(display)
glutIdleFunc(glutPostRedisplay)
glutMainLoop()
