"""Gallery figures for clipping and the per-fragment tests: user clip planes, polygon offset
and the stencil buffer, drawn through the GL facade as a course program would."""
import math

from .. import glu
from . import Figure
from .lighting import _begin, _material, _panels, _sphere
from .texturing import _box

SECTION = "Clip planes, polygon offset and stencil"


def _torus(gl, r_tube=0.3, r_ring=0.9, sides=24, rings=48):
    """A torus about the z axis from quad strips, counter-clockwise seen from outside."""
    for i in range(rings):
        gl.glBegin(gl.GL_QUAD_STRIP)
        for j in range(sides + 1):
            b = 2 * math.pi * j / sides
            for a in (2 * math.pi * i / rings, 2 * math.pi * (i + 1) / rings):
                nx, ny, nz = math.cos(a) * math.cos(b), math.sin(a) * math.cos(b), math.sin(b)
                gl.glNormal3f(nx, ny, nz)
                gl.glVertex3f((r_ring + r_tube * math.cos(b)) * math.cos(a),
                              (r_ring + r_tube * math.cos(b)) * math.sin(a), r_tube * nz)
        gl.glEnd()


def _back_material(gl):
    gl.glMaterialfv(gl.GL_BACK, gl.GL_AMBIENT, (0.3, 0.25, 0.05, 1.0))
    gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, (0.95, 0.75, 0.15, 1.0))
    gl.glMaterialfv(gl.GL_BACK, gl.GL_SPECULAR, (0.0, 0.0, 0.0, 1.0))


CLIP_PLANES = ((), ((-1.0, 0.0, 0.0, 0.2),), ((-1.0, 0.0, 0.0, 0.2), (0.0, 0.0, -1.0, 0.1)))


def clip_planes(gl):
    """A torus round a sphere with no, one and two user clip planes; two-sided lighting shows
    the cut-open insides in the back material."""
    _begin(gl)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.1, 0.1, 0.1, 1.0))
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
    for i in _panels(gl, len(CLIP_PLANES)):
        gl.glLoadIdentity()
        glu.gluLookAt(1.5, 2.5, 5.5, 0, 0, 0, 0, 1, 0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 2.0, 3.0, 0.0))
        for k, plane in enumerate(CLIP_PLANES[i]):      # (a, b, c, d): keep a x + b y + c z + d >= 0
            gl.glClipPlane(gl.GL_CLIP_PLANE0 + k, plane)
            gl.glEnable(gl.GL_CLIP_PLANE0 + k)
        _material(gl, (0.15, 0.2, 0.25), (0.3, 0.55, 0.85), (0.7, 0.7, 0.7), 40.0)
        _back_material(gl)
        gl.glPushMatrix()
        gl.glRotatef(-70.0, 1.0, 0.0, 0.0)
        _torus(gl)
        gl.glPopMatrix()
        _material(gl, (0.25, 0.1, 0.1), (0.85, 0.3, 0.25), (0.7, 0.7, 0.7), 40.0)
        _sphere(gl, 0.45, 32, 24)
        for k in range(2):
            gl.glDisable(gl.GL_CLIP_PLANE0 + k)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 0)


def polygon_offset(gl):
    """A lit sphere with its wireframe drawn over it: the lines at the fill's own depth
    z-fight; glPolygonOffset pushes the fill back; filled in the background colour it
    hides the lines behind (hidden-line removal)."""
    _begin(gl)
    for i in _panels(gl, 3):
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (2.0, 2.0, 3.0, 0.0))
        if i > 0:
            gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
            gl.glPolygonOffset(1.0, 1.0)
        if i == 2:
            gl.glDisable(gl.GL_LIGHTING)
            gl.glColor3f(0.08, 0.08, 0.1)              # the clear colour
        _material(gl, (0.1, 0.1, 0.1), (0.85, 0.6, 0.2), (0.5, 0.5, 0.5), 30.0)
        gl.glPushMatrix()
        gl.glRotatef(25.0, 1.0, 0.0, 0.0)
        _sphere(gl, 1.25, 18, 12)
        gl.glDisable(gl.GL_POLYGON_OFFSET_FILL)
        gl.glDisable(gl.GL_LIGHTING)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        gl.glColor3f(0.95, 0.95, 1.0) if i == 2 else gl.glColor3f(0.1, 0.1, 0.1)
        _sphere(gl, 1.25, 18, 12)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)
        gl.glPopMatrix()
        gl.glEnable(gl.GL_LIGHTING)


MIRROR = 1.3          # half the side of the square mirror at y = -1


def _mirror(gl):
    gl.glBegin(gl.GL_QUADS)
    gl.glNormal3f(0.0, 1.0, 0.0)
    for x, z in ((-MIRROR, MIRROR), (MIRROR, MIRROR), (MIRROR, -MIRROR), (-MIRROR, -MIRROR)):
        gl.glVertex3f(x, -1.0, z)
    gl.glEnd()


def _still_life(gl):
    _material(gl, (0.2, 0.1, 0.1), (0.85, 0.3, 0.2), (0.8, 0.8, 0.8), 40.0)
    gl.glPushMatrix()
    gl.glTranslatef(-0.35, -0.25, 0.3)
    _sphere(gl, 0.6, 32, 24)
    gl.glPopMatrix()
    _material(gl, (0.1, 0.15, 0.2), (0.25, 0.5, 0.85), (0.3, 0.3, 0.3), 20.0)
    _box(gl, 0.35, -0.9, -0.9, 1.15, 0.5, -0.1)


def stencil_reflection(gl):
    """A planar reflection: the scene mirrored in y = -1 (glScalef(1, -1, 1), clockwise front
    faces), then the mirror blended over it. Without the stencil the reflection shows wherever
    it falls; with the mirror first written into the stencil buffer (colour and depth writes
    off) and glStencilFunc(GL_EQUAL, 1, 1) on the reflection, only inside the mirror."""
    _begin(gl)
    gl.glClearStencil(0)
    gl.glClear(gl.GL_STENCIL_BUFFER_BIT)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.35, 0.35, 0.35, 1.0))
    for i in _panels(gl, 2):
        gl.glLoadIdentity()
        glu.gluLookAt(0.8, 1.3, 5.5, 0, -0.9, 0, 0, 1, 0)
        if i == 1:
            gl.glEnable(gl.GL_STENCIL_TEST)
            gl.glColorMask(False, False, False, False)
            gl.glDepthMask(False)
            gl.glStencilFunc(gl.GL_ALWAYS, 1, 1)
            gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_REPLACE)
            _mirror(gl)
            gl.glColorMask(True, True, True, True)
            gl.glDepthMask(True)
            gl.glStencilFunc(gl.GL_EQUAL, 1, 1)
            gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_KEEP)
        gl.glPushMatrix()
        gl.glTranslatef(0.0, -2.0, 0.0)
        gl.glScalef(1.0, -1.0, 1.0)                 # reflect in y = -1
        gl.glFrontFace(gl.GL_CW)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.8, 0.7, 2.0, 0.0))   # the light mirrored too
        _still_life(gl)
        gl.glFrontFace(gl.GL_CCW)
        gl.glPopMatrix()
        gl.glDisable(gl.GL_STENCIL_TEST)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.8, 0.7, 2.0, 0.0))
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        gl.glDisable(gl.GL_LIGHTING)
        gl.glColor4f(0.55, 0.65, 0.8, 0.35)
        _mirror(gl)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glDisable(gl.GL_BLEND)
        _still_life(gl)


FIGURES = [
    Figure("clip_planes", SECTION, "User clip planes: a torus round a sphere with none, GL_CLIP_PLANE0 "
           "(keeps x <= 0.2) and GL_CLIP_PLANE1 too (keeps z <= 0.1); glClipPlane takes a plane through the "
           "modelview matrix of the moment, here the camera's, so these are fixed in the world. The cuts open "
           "the surfaces, and two-sided lighting shows their insides in the yellow back material.",
           clip_planes, 720, 240, labels=("no clip plane", "GL_CLIP_PLANE0", "GL_CLIP_PLANE0 and 1")),
    Figure("polygon_offset", SECTION, "A wireframe (glPolygonMode GL_LINE) drawn over the same filled sphere: at "
           "equal depth lines and fill z-fight, so the lines break up; glPolygonOffset(1, 1) on the fill pushes it "
           "back and the lines show whole; filling in the background colour with the offset hides the lines at "
           "the back (hidden-line removal).", polygon_offset, 720, 240,
           labels=("no offset: z-fighting", "glPolygonOffset(1, 1)", "hidden-line removal")),
    Figure("stencil_reflection", SECTION, "A planar mirror: the scene drawn mirrored (glScalef(1, -1, 1)) under a "
           "translucent mirror. Without the stencil test the reflection leaks out past the mirror's edges; with "
           "the mirror first written into the stencil buffer and glStencilFunc(GL_EQUAL, 1, 1), it stays inside.",
           stencil_reflection, 640, 240, labels=("reflection, no stencil", "stencil mask on the mirror")),
]
