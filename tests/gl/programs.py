"""Small GL programs used by the differential tests; each uses only gl.glXxx calls and gl.GL_XXX."""
import math

import numpy as np


def setup_3d(gl, clear=(0.1, 0.1, 0.15), depth=True, distance=4.0):
    gl.glClearColor(*clear, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    if depth:
        gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-0.8, 0.8, -0.6, 0.6, 1.5, 20)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0, 0, -distance)


def setup_2d(gl, w=96, h=72, clear=(0.0, 0.0, 0.0)):
    gl.glClearColor(*clear, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, w, 0, h, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def sphere(gl, radius=1.2, stacks=16, slices=24):
    for i in range(stacks):
        gl.glBegin(gl.GL_QUAD_STRIP)
        for j in range(slices + 1):
            for k in (i + 1, i):
                th, ph = math.pi * k / stacks, 2 * math.pi * j / slices
                x, y, z = math.sin(th) * math.cos(ph), math.cos(th), math.sin(th) * math.sin(ph)
                gl.glNormal3f(x, y, z)
                gl.glVertex3f(radius * x, radius * y, radius * z)
        gl.glEnd()


def grid(gl, size=4.0, n=24, y=-1.0):
    gl.glBegin(gl.GL_TRIANGLES)
    h = size / 2
    for i in range(n):
        for j in range(n):
            for a, b in ((i, j), (i + 1, j), (i + 1, j + 1), (i, j), (i + 1, j + 1), (i, j + 1)):
                gl.glNormal3f(0, 1, 0)
                gl.glVertex3f(-h + size * a / n, y, h - size * b / n)
    gl.glEnd()


def coloured_shape(gl, mode, verts, colours=None):
    gl.glBegin(mode)
    for k, v in enumerate(verts):
        c = colours[k % len(colours)] if colours else ((k * 53) % 256 / 255.0, (k * 97) % 256 / 255.0, (k * 31 + 80) % 256 / 255.0)
        gl.glColor3f(*c)
        gl.glVertex2f(*v)
    gl.glEnd()


def torus_arrays(R=1.0, r=0.4, nu=32, nv=16):
    u, v = np.meshgrid(np.linspace(0, 2 * np.pi, nu + 1), np.linspace(0, 2 * np.pi, nv + 1), indexing="ij")
    pos = np.stack([(R + r * np.cos(v)) * np.cos(u), r * np.sin(v), (R + r * np.cos(v)) * np.sin(u)], -1)
    nrm = np.stack([np.cos(v) * np.cos(u), np.sin(v), np.cos(v) * np.sin(u)], -1)
    col = np.stack([0.5 + 0.5 * np.cos(u), 0.5 + 0.5 * np.sin(v), 0.5 + 0.0 * u], -1)
    i, j = np.meshgrid(np.arange(nu), np.arange(nv), indexing="ij")
    a = i * (nv + 1) + j
    b, d = a + (nv + 1), a + 1
    idx = np.stack([a, b + 1, b, a, d, b + 1], -1).reshape(-1)
    return pos.reshape(-1, 3).astype(np.float32), nrm.reshape(-1, 3).astype(np.float32), col.reshape(-1, 3).astype(np.float32), idx


def error_code(GL, call, *args):
    """The GL error ``call(*args)`` leaves: glGetError's, or the code of the GLError PyOpenGL
    raises for it on Mesa."""
    try:
        call(*args)
    except Exception as e:          # PyOpenGL's GLError
        if not hasattr(e, "err"):
            raise
        return int(e.err)
    return int(GL.glGetError())


def answers_on_both(mesa, answers, width=4, height=4, api=None):
    """``(Mesa's, softgl's)`` results of ``answers(GL)``, each run on a fresh context of its
    side: PyOpenGL on Mesa, and ``api`` (default ``softgl.gl``) on softgl."""
    from softgl import gl
    got = {}
    mesa.render(lambda GL: got.setdefault("mesa", answers(GL)), width, height)
    gl.create_context(width, height)
    return got["mesa"], answers(api if api is not None else gl)
