"""GLU for softgl: camera helpers, projection of points, and quadrics.

``from softgl import glu`` gives the PyOpenGL ``OpenGL.GLU`` names that course
programs use. Everything here is built on :mod:`softgl.gl` calls.
"""
import math

import numpy as np

from . import gl, shapes
from ._glu_enums import *  # noqa: F401,F403
from . import _glu_enums as GE
from .gl.transforms import frustum, ortho, matrix_from_gl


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


class GLUquadric:
    """Drawing options of a quadric (gluQuadricDrawStyle, Normals, Orientation, Texture)."""

    def __init__(self):
        self.draw_style = GE.GLU_FILL
        self.normals = GE.GLU_SMOOTH
        self.orientation = GE.GLU_OUTSIDE
        self.texture = False


def gluNewQuadric():
    return GLUquadric()


def gluDeleteQuadric(quad):
    pass


def _quadric(quad):
    if not isinstance(quad, GLUquadric):
        raise ValueError(f"expected a quadric from gluNewQuadric, got {type(quad).__name__}")
    return quad


def gluQuadricDrawStyle(quad, draw):
    if draw not in (GE.GLU_FILL, GE.GLU_LINE, GE.GLU_POINT, GE.GLU_SILHOUETTE):
        raise ValueError(f"unknown GLU draw style {draw}")
    _quadric(quad).draw_style = draw


def gluQuadricNormals(quad, normal):
    if normal not in (GE.GLU_NONE, GE.GLU_FLAT, GE.GLU_SMOOTH):
        raise ValueError(f"unknown GLU normal mode {normal}")
    _quadric(quad).normals = normal


def gluQuadricOrientation(quad, orientation):
    if orientation not in (GE.GLU_OUTSIDE, GE.GLU_INSIDE):
        raise ValueError(f"unknown GLU orientation {orientation}")
    _quadric(quad).orientation = orientation


def gluQuadricTexture(quad, texture):
    _quadric(quad).texture = bool(texture)


def _draw_quadric(quad, shape):
    quad = _quadric(quad)
    style = {GE.GLU_FILL: "fill", GE.GLU_LINE: "line", GE.GLU_SILHOUETTE: "line", GE.GLU_POINT: "point"}[quad.draw_style]
    gl.draw_shape(shape, style, normals=quad.normals != GE.GLU_NONE, texcoords=quad.texture,
                  flip=quad.orientation == GE.GLU_INSIDE)


def gluSphere(quad, radius, slices, stacks):
    """A sphere about the origin, poles on the z axis."""
    _draw_quadric(quad, shapes.sphere(radius, slices, stacks))


def gluCylinder(quad, base, top, height, slices, stacks):
    """A tube along +z from 0 to ``height``, radius ``base`` at z = 0 and ``top`` at the end."""
    _draw_quadric(quad, shapes.cylinder(base, top, height, slices, stacks))


def gluDisk(quad, inner, outer, slices, loops):
    """A disk (or ring) in the z = 0 plane facing +z."""
    _draw_quadric(quad, shapes.disk(inner, outer, slices, loops))


__all__ = [n for n in dir() if n.startswith(("glu", "GLU"))]
