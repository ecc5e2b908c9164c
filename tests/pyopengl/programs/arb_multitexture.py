"""Two textures through the ARB multitexture extension module, as programs written for
OpenGL 1.2 drivers do: glInitMultitextureARB, GL_TEXTURE0_ARB, glActiveTextureARB,
glMultiTexCoord2fARB. The second texture comes from nested lists and a NumPy array."""
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GL.ARB.multitexture import *
from OpenGL.GLUT import *

textures = []


def init():
    if not glInitMultitextureARB():
        print("Help!  No GL_ARB_multitexture")
        sys.exit(1)
    glClearColor(0.1, 0.1, 0.1, 1.0)
    textures.extend(glGenTextures(2))
    # a stripes texture from nested lists of RGB bytes
    stripes = [[[255, 64, 0] if (x // 4) % 2 else [0, 128, 255] for x in range(16)] for y in range(16)]
    glActiveTextureARB(GL_TEXTURE0_ARB)
    glBindTexture(GL_TEXTURE_2D, textures[0])
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, stripes)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    glEnable(GL_TEXTURE_2D)
    # a luminance ramp from a float64 NumPy array, modulating the first
    ramp = np.linspace(0.25, 1.0, 8 * 8).reshape(8, 8)
    glActiveTextureARB(GL_TEXTURE1_ARB)
    glBindTexture(GL_TEXTURE_2D, textures[1])
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 8, 8, 0, GL_LUMINANCE, GL_FLOAT, ramp)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    glEnable(GL_TEXTURE_2D)


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glRotate(15, 0, 0, 1)
    glBegin(GL_QUADS)
    for s, t, x, y in ((0, 0, -0.8, -0.8), (1, 0, 0.8, -0.8), (1, 1, 0.8, 0.8), (0, 1, -0.8, 0.8)):
        glMultiTexCoord2fARB(GL_TEXTURE0_ARB, s * 2, t)
        glMultiTexCoord2fARB(GL_TEXTURE1_ARB, s, t)
        glVertex2f(x, y)
    glEnd()
    glutSwapBuffers()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(128, 128)
glutCreateWindow(b"multitexture")
init()
glutDisplayFunc(display)
glutMainLoop()
