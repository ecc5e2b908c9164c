"""GLU for softgl: camera helpers, projection of points, and quadrics.

``from softgl import glu`` gives the PyOpenGL ``OpenGL.GLU`` names that course
programs use. Everything here is built on :mod:`softgl.gl` calls.
"""
import math

import numpy as np

from . import gl
from .shapes import quadrics
from ._glu_enums import *  # noqa: F401,F403
from . import _glu_enums as GE
from .gl.transforms import frustum, ortho, matrix_from_gl
from .glu_tess import (GLUtesselator, gluNewTess, gluDeleteTess, gluTessBeginPolygon,  # noqa: F401
                       gluTessBeginContour, gluTessVertex, gluTessEndContour, gluTessEndPolygon,
                       gluTessCallback, gluTessProperty, gluGetTessProperty, gluTessNormal,
                       gluBeginPolygon, gluNextContour, gluEndPolygon)
from .glu_nurbs import (GLUnurbs, gluNewNurbsRenderer, gluDeleteNurbsRenderer, gluNurbsProperty,  # noqa: F401
                        gluGetNurbsProperty, gluLoadSamplingMatrices, gluNurbsCallback, gluNurbsCallbackData,
                        gluNurbsCallbackDataEXT, gluBeginCurve, gluEndCurve, gluNurbsCurve, gluBeginSurface,
                        gluEndSurface, gluNurbsSurface, gluBeginTrim, gluEndTrim, gluPwlCurve)
from .glu_struct import GLUStruct
from .glu_strings import gluErrorString, gluGetString, gluCheckExtension  # noqa: F401
from .glu_mipmaps import (gluBuild1DMipmaps, gluBuild2DMipmaps, gluBuild1DMipmapLevels,  # noqa: F401
                          gluBuild2DMipmapLevels, gluBuild3DMipmaps, gluBuild3DMipmapLevels, gluScaleImage)


def gluPerspective(fovy, aspect, z_near, z_far):
    """Multiply the current matrix by a perspective projection (``fovy`` in degrees)."""
    ymax = z_near * math.tan(math.radians(fovy) / 2.0)
    xmax = ymax * aspect
    gl.glFrustum(-xmax, xmax, -ymax, ymax, z_near, z_far)


def gluOrtho2D(left, right, bottom, top):
    gl.glOrtho(left, right, bottom, top, -1.0, 1.0)


def gluLookAt(eye_x, eye_y, eye_z, center_x, center_y, center_z, up_x, up_y, up_z):
    """Multiply the current matrix by a viewing transform looking from eye to center."""
    eye = np.array([eye_x, eye_y, eye_z], np.float64)
    f = np.array([center_x, center_y, center_z], np.float64) - eye
    up = np.array([up_x, up_y, up_z], np.float64)
    fn = np.linalg.norm(f)
    if fn == 0:
        return
    f /= fn
    s = np.cross(f, up)
    sn = np.linalg.norm(s)
    if sn > 0:
        s /= sn
    u = np.cross(s, f)
    m = np.eye(4)
    m[0, :3], m[1, :3], m[2, :3] = s, u, -f
    m[:3, 3] = -m[:3, :3] @ eye
    gl.glMultMatrixd(m.T.reshape(-1))


def _matrices(model, proj, view):
    c = gl.context.current()
    m = c.modelview if model is None else matrix_from_gl(model)
    p = c.projection if proj is None else matrix_from_gl(proj)
    v = c.viewport if view is None else tuple(np.asarray(view).reshape(-1)[:4])
    return m, p, v


def gluProject(obj_x, obj_y, obj_z, model=None, proj=None, view=None):
    """Window coordinates ``(x, y, z)`` of an object-space point (current matrices by default)."""
    m, p, v = _matrices(model, proj, view)
    clip = p @ m @ np.array([obj_x, obj_y, obj_z, 1.0])
    if clip[3] == 0:
        raise ValueError("gluProject: the point projects to infinity (w = 0)")
    ndc = clip[:3] / clip[3]
    return (v[0] + v[2] * (ndc[0] + 1) / 2, v[1] + v[3] * (ndc[1] + 1) / 2, (ndc[2] + 1) / 2)


def gluUnProject(win_x, win_y, win_z, model=None, proj=None, view=None):
    """Object coordinates of a window-space point: the inverse of :func:`gluProject`."""
    m, p, v = _matrices(model, proj, view)
    ndc = np.array([2 * (win_x - v[0]) / v[2] - 1, 2 * (win_y - v[1]) / v[3] - 1, 2 * win_z - 1, 1.0])
    try:
        obj = np.linalg.inv(p @ m) @ ndc
    except np.linalg.LinAlgError:
        raise ValueError("gluUnProject: the modelview-projection matrix is singular") from None
    if obj[3] == 0:
        raise ValueError("gluUnProject: the point is at infinity")
    return tuple(obj[:3] / obj[3])


def gluUnProject4(win_x, win_y, win_z, clip_w, model=None, proj=None, view=None, near=0.0, far=1.0):
    """Object coordinates ``(x, y, z, w)`` of a window point with clip-space ``w`` and depth
    range ``near``..``far`` (libGLU's gluUnProject4: the result is not divided by w)."""
    m, p, v = _matrices(model, proj, view)
    if far == near:
        raise ValueError("gluUnProject4: the depth range is empty (near == far)")
    p_ndc = np.array([2 * (win_x - v[0]) / v[2] - 1, 2 * (win_y - v[1]) / v[3] - 1,
                      2 * (win_z - near) / (far - near) - 1, clip_w])
    try:
        obj = np.linalg.inv(p @ m) @ p_ndc
    except np.linalg.LinAlgError:
        raise ValueError("gluUnProject4: the modelview-projection matrix is singular") from None
    return tuple(float(x) for x in obj)


def gluPickMatrix(x, y, delX, delY, viewport=None):
    """Multiply the current matrix so that the ``delX`` x ``delY`` box centred on window
    point ``(x, y)`` fills the viewport (for picking with glRenderMode(GL_SELECT)).
    A non-positive box size changes nothing, as in libGLU. ``viewport`` defaults to the
    current one."""
    v = gl.context.current().viewport if viewport is None else tuple(np.asarray(viewport).reshape(-1)[:4])
    if delX <= 0 or delY <= 0:
        return
    gl.glTranslatef((v[2] - 2 * (x - v[0])) / delX, (v[3] - 2 * (y - v[1])) / delY, 0)
    gl.glScalef(v[2] / delX, v[3] / delY, 1.0)


class GLUquadric(GLUStruct):
    """Drawing options of a quadric (gluQuadricDrawStyle, Normals, Orientation, Texture)
    and its GLU_ERROR callback."""

    def __init__(self):
        self.draw_style = GE.GLU_FILL
        self.normals = GE.GLU_SMOOTH
        self.orientation = GE.GLU_OUTSIDE
        self.texture = False
        self.error_callback = None

    def error(self, code):
        """libGLU's gluQuadricError: the GLU_ERROR callback, if one is set, gets ``code``."""
        if self.error_callback is not None:
            self.error_callback(code)


GLUQuadric = GLUquadric


def gluNewQuadric():
    return GLUquadric()


def gluDeleteQuadric(quad):
    pass


def _quadric(quad):
    if not isinstance(quad, GLUquadric):
        raise TypeError(f"expected a quadric from gluNewQuadric, got {type(quad).__name__}")
    return quad


def gluQuadricCallback(quad, which=GE.GLU_ERROR, function=None):
    """Set the quadric's GLU_ERROR callback, ``function(error_code)`` (None removes it); it
    hears GLU_INVALID_ENUM for a bad draw style, normal mode or orientation and
    GLU_INVALID_VALUE for a negative size or too few slices, stacks or loops. Returns
    ``function``. Another ``which`` is refused with ValueError, as PyOpenGL does."""
    quad = _quadric(quad)
    if which != GE.GLU_ERROR:
        raise ValueError(f"Don't have a registered callback type for {which!r}")
    if function is not None and not callable(function):
        raise TypeError(f"gluQuadricCallback: the callback must be callable, got {function!r}")
    quad.error_callback = function
    return function


def gluQuadricDrawStyle(quad, draw):
    quad = _quadric(quad)
    if draw not in (GE.GLU_FILL, GE.GLU_LINE, GE.GLU_POINT, GE.GLU_SILHOUETTE):
        return quad.error(GE.GLU_INVALID_ENUM)
    quad.draw_style = draw


def gluQuadricNormals(quad, normal):
    quad = _quadric(quad)
    if normal not in (GE.GLU_NONE, GE.GLU_FLAT, GE.GLU_SMOOTH):
        return quad.error(GE.GLU_INVALID_ENUM)
    quad.normals = normal


def gluQuadricOrientation(quad, orientation):
    quad = _quadric(quad)
    if orientation not in (GE.GLU_OUTSIDE, GE.GLU_INSIDE):
        return quad.error(GE.GLU_INVALID_ENUM)
    quad.orientation = orientation


def gluQuadricTexture(quad, texture):
    _quadric(quad).texture = bool(texture)


_STYLES = {GE.GLU_FILL: "fill", GE.GLU_LINE: "line", GE.GLU_SILHOUETTE: "silhouette", GE.GLU_POINT: "point"}
_NORMALS = {GE.GLU_SMOOTH: "smooth", GE.GLU_FLAT: "flat", GE.GLU_NONE: "none"}


def _draw_quadric(quad, make, *args, valid=True):
    """Draw a quadric as libGLU does: the glBegin/glEnd sequence of :mod:`softgl.shapes.quadrics`;
    arguments libGLU refuses (``valid`` False) go to the error callback and draw nothing."""
    quad = _quadric(quad)
    if not valid:
        return quad.error(GE.GLU_INVALID_VALUE)
    opts = quadrics.Options(_STYLES[quad.draw_style], _NORMALS[quad.normals],
                            quad.orientation == GE.GLU_INSIDE, quad.texture)
    gl.draw_primitives(make(opts, *args), immediate=True)


def gluSphere(quad, radius, slices, stacks):
    """A sphere about the origin, poles on the z axis, libGLU's tessellation: triangle fans
    round the poles (quad strips throughout when textured), quad strips between, s = 1 at
    +y falling clockwise seen from +z, t = 1 at the +z pole."""
    radius, slices, stacks = float(radius), int(slices), int(stacks)
    _draw_quadric(quad, quadrics.sphere, radius, slices, stacks, valid=slices >= 2 and stacks >= 1 and radius >= 0)


def gluCylinder(quad, base, top, height, slices, stacks):
    """A tube along +z from 0 to ``height``, radius ``base`` at z = 0 and ``top`` at the end:
    one quad strip per stack, s = 1 at +y falling clockwise seen from +z, t = z / height."""
    base, top, height, slices, stacks = float(base), float(top), float(height), int(slices), int(stacks)
    _draw_quadric(quad, quadrics.cylinder, base, top, height, slices, stacks,
                  valid=slices >= 2 and stacks >= 1 and min(base, top, height) >= 0)


def gluDisk(quad, inner, outer, slices, loops):
    """A disk (or ring) in the z = 0 plane facing +z: a triangle fan in the middle when
    ``inner`` is 0, quad strips outside it; texture coordinates map the outer circle onto [0, 1]²."""
    gluPartialDisk(quad, inner, outer, slices, loops, 0.0, 360.0)


def gluPartialDisk(quad, inner, outer, slices, loops, start, sweep):
    """A sector of :func:`gluDisk` from ``start`` degrees (0 at +y, clockwise seen from +z)
    through ``sweep`` degrees."""
    inner, outer, slices, loops = float(inner), float(outer), int(slices), int(loops)
    _draw_quadric(quad, quadrics.partial_disk, inner, outer, slices, loops, float(start), float(sweep),
                  valid=slices >= 2 and loops >= 1 and outer > 0 and 0 <= inner <= outer)


# modules PyOpenGL's GLU namespace has and its `import *` brings
from . import glu_struct as glustruct  # noqa: E402
from .pyopengl import glunurbs  # noqa: E402

__all__ = [n for n in dir() if n.startswith(("glu", "GLU"))]
