"""Separate stencil state for front- and back-facing polygons (GL 2.0 section 4.1.5:
glStencilFuncSeparate, glStencilOpSeparate, glStencilMaskSeparate) against Mesa llvmpipe:
a one-pass stencil shadow volume (front faces increment, back faces decrement, depth-pass
and depth-fail), separate references, masks and write masks, the primitives that use the
front state (lines, points, polygons drawn as lines), the same drawn by a GLSL program,
and the state's queries, errors and attribute stack."""
import math

import pytest

from softgl.glsl import link_program

from .texture_programs import ortho

SHOW = ((0x01, (0, 1, 0)), (0x02, (0, 0, 1)), (0x80, (1, 1, 0)), (0xFF, (1, 0, 1)))


def show_stencil(gl):
    """Paint the pixels of stencil 1, 2, 128 and 255 each in a colour (0 left as drawn)."""
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, 1, 0, 1, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glDisable(gl.GL_DEPTH_TEST)
    gl.glDisable(gl.GL_CULL_FACE)
    gl.glColorMask(True, True, True, True)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_KEEP)
    gl.glStencilMask(0xFF)
    gl.glEnable(gl.GL_STENCIL_TEST)
    for value, colour in SHOW:
        gl.glStencilFunc(gl.GL_EQUAL, value, 0xFF)
        gl.glColor3f(*colour)
        gl.glRectf(0, 0, 1, 1)
    gl.glDisable(gl.GL_STENCIL_TEST)


def box(gl, lo, hi):
    """A closed box as 12 counter-clockwise (outward) triangles."""
    x0, y0, z0 = lo
    x1, y1, z1 = hi
    v = [(x0, y0, z0), (x1, y0, z0), (x1, y1, z0), (x0, y1, z0), (x0, y0, z1), (x1, y0, z1), (x1, y1, z1),
         (x0, y1, z1)]
    faces = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (2, 3, 7, 6), (1, 2, 6, 5), (0, 4, 7, 3)]
    gl.glBegin(gl.GL_TRIANGLES)
    for a, b, c, d in faces:
        for k in (a, b, c, a, c, d):
            gl.glVertex3f(*v[k])
    gl.glEnd()


def scene(gl):
    """A floor and a block in perspective, depth written; the stencil cleared to 0."""
    gl.glClearColor(0.0, 0.0, 0.0, 1.0)
    gl.glClearStencil(0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-0.6, 0.6, -0.45, 0.45, 1.0, 20.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0.0, -0.6, -4.0)
    gl.glRotatef(25.0, 1.0, 0.0, 0.0)
    gl.glRotatef(-30.0, 0.0, 1.0, 0.0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glColor3f(0.3, 0.3, 0.3)
    gl.glBegin(gl.GL_QUADS)
    for x, z in ((-2, -2), (-2, 2), (2, 2), (2, -2)):
        gl.glVertex3f(x, 0.0, z)
    gl.glEnd()
    gl.glColor3f(0.6, 0.6, 0.6)
    box(gl, (-0.3, 0.0, -0.3), (0.3, 0.8, 0.3))


def shadow_volume(gl, depth_fail):
    """The block's shadow volume in one pass: back faces and front faces each with their
    own operation (depth-pass: front +1, back -1; depth-fail: back +1, front -1)."""
    gl.glColorMask(False, False, False, False)
    gl.glDepthMask(False)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilFunc(gl.GL_ALWAYS, 0, 0xFF)
    if depth_fail:
        gl.glStencilOpSeparate(gl.GL_BACK, gl.GL_KEEP, gl.GL_INCR_WRAP, gl.GL_KEEP)
        gl.glStencilOpSeparate(gl.GL_FRONT, gl.GL_KEEP, gl.GL_DECR_WRAP, gl.GL_KEEP)
    else:
        gl.glStencilOpSeparate(gl.GL_FRONT, gl.GL_KEEP, gl.GL_KEEP, gl.GL_INCR_WRAP)
        gl.glStencilOpSeparate(gl.GL_BACK, gl.GL_KEEP, gl.GL_KEEP, gl.GL_DECR_WRAP)
    box(gl, (0.1, -0.5, -0.9), (1.6, 0.5, 0.9))      # crosses the block and the floor
    gl.glDepthMask(True)


@pytest.mark.parametrize("depth_fail", [False, True])
def test_one_pass_shadow_volume(compare, depth_fail):
    def draw(gl):
        scene(gl)
        shadow_volume(gl, depth_fail)
        show_stencil(gl)
    compare(draw, 96, 72)


@pytest.mark.parametrize("front_ccw", [True, False])
def test_separate_references_masks_and_write_masks(compare, front_ccw):
    """A fan of triangles of both windings over one another: each face tests its own
    reference through its own value mask and writes through its own write mask."""
    def draw(gl):
        ortho(gl, clear=(0.0, 0.0, 0.0))
        gl.glClearStencil(0x81)
        gl.glClear(gl.GL_STENCIL_BUFFER_BIT)
        gl.glFrontFace(gl.GL_CCW if front_ccw else gl.GL_CW)
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilFuncSeparate(gl.GL_FRONT, gl.GL_EQUAL, 0x01, 0x0F)
        gl.glStencilFuncSeparate(gl.GL_BACK, gl.GL_NOTEQUAL, 0x03, 0xF0)
        gl.glStencilOpSeparate(gl.GL_FRONT, gl.GL_ZERO, gl.GL_KEEP, gl.GL_INVERT)
        gl.glStencilOpSeparate(gl.GL_BACK, gl.GL_REPLACE, gl.GL_KEEP, gl.GL_INCR)
        gl.glStencilMaskSeparate(gl.GL_FRONT, 0x7E)
        gl.glStencilMaskSeparate(gl.GL_BACK, 0x03)
        gl.glColorMask(False, False, False, False)
        for k in range(6):
            a0, a1 = k * math.pi / 3, (k + 1.4) * math.pi / 3
            p0 = (0.5 + 0.45 * math.cos(a0), 0.5 + 0.45 * math.sin(a0))
            p1 = (0.5 + 0.45 * math.cos(a1), 0.5 + 0.45 * math.sin(a1))
            gl.glBegin(gl.GL_TRIANGLES)
            gl.glVertex2f(0.5, 0.5)
            for p in ((p0, p1) if k % 2 else (p1, p0)):
                gl.glVertex2f(*p)
            gl.glEnd()
        show_stencil(gl)
    compare(draw, 64, 64)


def test_lines_points_and_unfilled_polygons_use_the_front_state(compare):
    def draw(gl):
        ortho(gl, clear=(0.0, 0.0, 0.0))
        gl.glClear(gl.GL_STENCIL_BUFFER_BIT)
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilFunc(gl.GL_ALWAYS, 0, 0xFF)
        gl.glStencilOpSeparate(gl.GL_FRONT, gl.GL_KEEP, gl.GL_KEEP, gl.GL_INCR)
        gl.glStencilOpSeparate(gl.GL_BACK, gl.GL_KEEP, gl.GL_KEEP, gl.GL_INVERT)
        gl.glColorMask(False, False, False, False)
        gl.glLineWidth(3.0)
        gl.glBegin(gl.GL_LINES)
        gl.glVertex2f(0.05, 0.1); gl.glVertex2f(0.95, 0.2)
        gl.glEnd()
        gl.glPointSize(5.0)
        gl.glBegin(gl.GL_POINTS)
        gl.glVertex2f(0.2, 0.4); gl.glVertex2f(0.8, 0.4)
        gl.glEnd()
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        gl.glBegin(gl.GL_TRIANGLES)            # clockwise: back-facing
        gl.glVertex2f(0.1, 0.55); gl.glVertex2f(0.5, 0.95); gl.glVertex2f(0.9, 0.55)
        gl.glEnd()
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)
        show_stencil(gl)
    compare(draw, 64, 64)


VERTEX = """
void main() { gl_Position = ftransform(); }
"""
FRAGMENT = """
void main() { gl_FragColor = vec4(gl_FrontFacing ? 1.0 : 0.0, 0.5, 0.25, 1.0); }
"""


@pytest.mark.parametrize("depth_fail", [False, True])
def test_shadow_volume_drawn_by_a_program(compare, depth_fail):
    def draw(gl):
        scene(gl)
        gl.glUseProgram(link_program(gl, VERTEX, FRAGMENT))
        shadow_volume(gl, depth_fail)
        gl.glUseProgram(0)
        show_stencil(gl)
    compare(draw, 96, 72)


def _state_answers(gl):
    """The back and front state through glGet after each call, the errors, and a
    glPushAttrib / glPopAttrib round trip."""
    from OpenGL import error
    names = ["GL_STENCIL_FUNC", "GL_STENCIL_REF", "GL_STENCIL_VALUE_MASK", "GL_STENCIL_WRITEMASK",
             "GL_STENCIL_FAIL", "GL_STENCIL_PASS_DEPTH_FAIL", "GL_STENCIL_PASS_DEPTH_PASS",
             "GL_STENCIL_BACK_FUNC", "GL_STENCIL_BACK_REF", "GL_STENCIL_BACK_VALUE_MASK",
             "GL_STENCIL_BACK_WRITEMASK", "GL_STENCIL_BACK_FAIL", "GL_STENCIL_BACK_PASS_DEPTH_FAIL",
             "GL_STENCIL_BACK_PASS_DEPTH_PASS"]

    def state():
        return [int(gl.glGetIntegerv(getattr(gl, n))) & 0xFFFFFFFF for n in names]

    def call(name, *args):
        try:
            getattr(gl, name)(*args)
            err = int(gl.glGetError())
        except error.GLError as e:
            err = int(e.err)
        out.append((name, err, state()))

    out = [("defaults", state())]
    call("glStencilFuncSeparate", gl.GL_BACK, gl.GL_GREATER, 7, 0x3C)
    call("glStencilOpSeparate", gl.GL_BACK, gl.GL_ZERO, gl.GL_INVERT, gl.GL_DECR_WRAP)
    call("glStencilMaskSeparate", gl.GL_BACK, 0x1F0)
    gl.glPushAttrib(gl.GL_STENCIL_BUFFER_BIT)
    call("glStencilFuncSeparate", gl.GL_FRONT, gl.GL_LEQUAL, 300, 0xF0F)
    call("glStencilOpSeparate", gl.GL_FRONT_AND_BACK, gl.GL_INCR, gl.GL_DECR, gl.GL_REPLACE)
    call("glStencilMaskSeparate", gl.GL_FRONT, 0x11)
    call("glStencilFunc", gl.GL_NOTEQUAL, -4, 0xFF)
    gl.glPopAttrib()
    out.append(("popped", state()))
    call("glStencilFuncSeparate", gl.GL_LEFT, gl.GL_LESS, 1, 1)           # not a face
    call("glStencilFuncSeparate", gl.GL_BACK, gl.GL_KEEP, 1, 1)           # not a function
    call("glStencilOpSeparate", gl.GL_TEXTURE_2D, gl.GL_KEEP, gl.GL_KEEP, gl.GL_KEEP)
    call("glStencilOpSeparate", gl.GL_FRONT, gl.GL_KEEP, gl.GL_LESS, gl.GL_KEEP)
    call("glStencilMaskSeparate", gl.GL_NONE, 0)
    call("glStencilMask", 0xABCDEF)
    return out


def test_state_errors_and_attrib_stack_match_mesa(mesa):
    got = {}
    mesa.render(lambda gl: got.setdefault("mesa", _state_answers(gl)), 8, 8)
    from softgl import gl
    gl.create_context(8, 8)
    assert _state_answers(gl) == got["mesa"]
