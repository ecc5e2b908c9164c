"""GL programs using the accumulation buffer, for tests/gl/test_accum.py: the course's
motion blur, depth of field and antialiasing jitter, and each glAccum operation.
``PROGRAMS`` maps names to ``draw(gl)`` programs that run on softgl and on Mesa."""
import math

WIDTH, HEIGHT = 80, 64


def _scene(gl, dx=0.0, dy=0.0, angle=0.0):
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-1, 1, -1, 1, -1, 1)
    gl.glTranslatef(dx, dy, 0.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glRotatef(angle, 0, 0, 1)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1.0, 0.2, 0.1)
    gl.glVertex2f(-0.7, -0.6)
    gl.glColor3f(0.1, 0.9, 0.3)
    gl.glVertex2f(0.6, -0.4)
    gl.glColor3f(0.2, 0.3, 1.0)
    gl.glVertex2f(-0.1, 0.7)
    gl.glEnd()


def motion_blur(gl):
    gl.glClearColor(0.1, 0.1, 0.1, 1.0)
    n = 8
    for i in range(n):
        _scene(gl, angle=i * 4.0)
        gl.glAccum(gl.GL_LOAD if i == 0 else gl.GL_ACCUM, 1.0 / n)
    gl.glAccum(gl.GL_RETURN, 1.0)


def jitter_antialias(gl):
    jitter = [(0.375, 0.25), (0.125, 0.75), (0.875, 0.375), (0.625, 0.875)]
    gl.glClearAccum(0.0, 0.0, 0.0, 0.0)
    gl.glClear(gl.GL_ACCUM_BUFFER_BIT)
    for jx, jy in jitter:
        _scene(gl, dx=2 * (jx - 0.5) / WIDTH, dy=2 * (jy - 0.5) / HEIGHT, angle=17.0)
        gl.glAccum(gl.GL_ACCUM, 1.0 / len(jitter))
    gl.glAccum(gl.GL_RETURN, 1.0)


def depth_of_field(gl):
    gl.glClearColor(0.3, 0.3, 0.35, 1.0)
    gl.glClear(gl.GL_ACCUM_BUFFER_BIT)
    for k in range(6):
        a = 2 * math.pi * k / 6
        _scene(gl, dx=0.03 * math.cos(a), dy=0.03 * math.sin(a), angle=5.0)
        gl.glAccum(gl.GL_ACCUM, 1.0 / 6)
    gl.glAccum(gl.GL_RETURN, 1.0)


def operations(gl):
    gl.glClearColor(0.2, 0.4, 0.6, 0.8)
    gl.glClearAccum(0.5, -0.25, 0.1, 1.0)
    gl.glClear(gl.GL_ACCUM_BUFFER_BIT)
    _scene(gl, angle=30.0)
    gl.glAccum(gl.GL_ACCUM, 0.7)
    gl.glAccum(gl.GL_MULT, 0.9)
    gl.glAccum(gl.GL_ADD, -0.05)
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glScissor(10, 10, 40, 30)
    gl.glAccum(gl.GL_ADD, 0.2)
    gl.glAccum(gl.GL_MULT, 1.3)
    gl.glDisable(gl.GL_SCISSOR_TEST)
    gl.glAccum(gl.GL_RETURN, 1.25)
    gl.glColorMask(1, 0, 1, 1)
    gl.glAccum(gl.GL_LOAD, 0.5)
    gl.glAccum(gl.GL_RETURN, 1.5)
    gl.glColorMask(1, 1, 1, 1)


def clear_values(gl):
    gl.glClearAccum(1.0, 0.5, 0.25, 0.75)
    gl.glClear(gl.GL_ACCUM_BUFFER_BIT)
    gl.glAccum(gl.GL_RETURN, 1.0)
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glScissor(5, 5, 30, 20)
    gl.glClearAccum(0.2, 0.9, 0.0, 1.0)
    gl.glClear(gl.GL_ACCUM_BUFFER_BIT)
    gl.glDisable(gl.GL_SCISSOR_TEST)
    gl.glAccum(gl.GL_RETURN, 0.5)


PROGRAMS = {f.__name__: f for f in (motion_blur, jitter_antialias, depth_of_field, operations, clear_values)}
