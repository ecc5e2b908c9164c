"""GLU for softgl: camera helpers, projection of points, and quadrics.

``from softgl import glu`` gives the PyOpenGL ``OpenGL.GLU`` names that course
programs use. Everything here is built on :mod:`softgl.gl` calls.
"""
import math

import numpy as np

from . import gl
from .shapes import quadrics
from .core.texture import MAX_TEXTURE_SIZE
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


_STYLES = {GE.GLU_FILL: "fill", GE.GLU_LINE: "line", GE.GLU_SILHOUETTE: "silhouette", GE.GLU_POINT: "point"}
_NORMALS = {GE.GLU_SMOOTH: "smooth", GE.GLU_FLAT: "flat", GE.GLU_NONE: "none"}


def _draw_quadric(quad, make, *args):
    """Draw a quadric as libGLU does: the glBegin/glEnd sequence of :mod:`softgl.shapes.quadrics`."""
    quad = _quadric(quad)
    opts = quadrics.Options(_STYLES[quad.draw_style], _NORMALS[quad.normals],
                            quad.orientation == GE.GLU_INSIDE, quad.texture)
    gl.draw_primitives(make(opts, *args), immediate=True)


def gluSphere(quad, radius, slices, stacks):
    """A sphere about the origin, poles on the z axis, libGLU's tessellation: triangle fans
    round the poles (quad strips throughout when textured), quad strips between, s = 1 at
    +y falling clockwise seen from +z, t = 1 at the +z pole."""
    _draw_quadric(quad, quadrics.sphere, float(radius), int(slices), int(stacks))


def gluCylinder(quad, base, top, height, slices, stacks):
    """A tube along +z from 0 to ``height``, radius ``base`` at z = 0 and ``top`` at the end:
    one quad strip per stack, s = 1 at +y falling clockwise seen from +z, t = z / height."""
    _draw_quadric(quad, quadrics.cylinder, float(base), float(top), float(height), int(slices), int(stacks))


def gluDisk(quad, inner, outer, slices, loops):
    """A disk (or ring) in the z = 0 plane facing +z: a triangle fan in the middle when
    ``inner`` is 0, quad strips outside it; texture coordinates map the outer circle onto [0, 1]²."""
    _draw_quadric(quad, quadrics.disk, float(inner), float(outer), int(slices), int(loops))


def gluPartialDisk(quad, inner, outer, slices, loops, start, sweep):
    """A sector of :func:`gluDisk` from ``start`` degrees (0 at +y, clockwise seen from +z)
    through ``sweep`` degrees."""
    _draw_quadric(quad, quadrics.partial_disk, float(inner), float(outer), int(slices), int(loops),
                  float(start), float(sweep))


def _resize(img, width, height):
    """Resample ``(h, w, c)`` values to ``(height, width, c)`` (gluScaleImage): a box filter
    when shrinking by whole factors, else the nearest sample."""
    h, w = img.shape[:2]
    if height <= h and width <= w and h % height == 0 and w % width == 0:
        return img.reshape(height, h // height, width, w // width, -1).mean(axis=(1, 3))
    ys = np.minimum(((np.arange(height) + 0.5) * h / height).astype(int), h - 1)
    xs = np.minimum(((np.arange(width) + 0.5) * w / width).astype(int), w - 1)
    return img[ys][:, xs]


def _floor_pow2(n):
    return 1 << (max(int(n), 1).bit_length() - 1)


def _build_mipmaps(target, internal_format, width, height, fmt, gltype, data, dims):
    from .gl.context import current
    from .gl import pixels
    c = current()
    if fmt not in pixels.FORMAT_COMPONENTS or gltype not in pixels.TYPE_DTYPES:
        return GE.GLU_INVALID_ENUM
    if width < 1 or height < 1:
        return GE.GLU_INVALID_VALUE
    try:
        values = pixels.to_unit_float(pixels.unpack(c, width, height, fmt, gltype, data), gltype)
    except pixels.ShortData:
        return GE.GLU_INVALID_VALUE
    w = min(_floor_pow2(width), MAX_TEXTURE_SIZE)
    h = min(_floor_pow2(height), MAX_TEXTURE_SIZE) if dims == 2 else 1
    img = _resize(values.astype(np.float64), w, h) if (w, h) != (width, height) else values.astype(np.float64)
    level = 0
    store = dict(c.pixel_store), c.unpack_alignment
    c.pixel_store, c.unpack_alignment = {}, 1
    try:
        while True:
            block = np.ascontiguousarray(img, np.float32)
            if dims == 2:
                gl.glTexImage2D(target, level, internal_format, w, h, 0, fmt, gl.GL_FLOAT, block)
            else:
                gl.glTexImage1D(target, level, internal_format, w, 0, fmt, gl.GL_FLOAT, block)
            if w == 1 and h == 1:
                break
            w, h = max(w // 2, 1), max(h // 2, 1)
            img = _resize(img, w, h)
            level += 1
    finally:
        c.pixel_store, c.unpack_alignment = store
    return 0


def gluBuild2DMipmaps(target, internalFormat, width, height, format, type, data):
    """Upload ``data`` and every mip level below it, as GLU does: an image whose sides are
    not powers of two is first scaled down to the nearest ones, then each level is the
    2x2 box filter of the one above. Returns 0, or a GLU error code."""
    return _build_mipmaps(target, internalFormat, int(width), int(height), format, type, data, 2)


def gluBuild1DMipmaps(target, internalFormat, width, format, type, data):
    """The 1D form of :func:`gluBuild2DMipmaps`."""
    return _build_mipmaps(target, internalFormat, int(width), 1, format, type, data, 1)


def gluScaleImage(format, width_in, height_in, type_in, data_in, width_out, height_out, type_out):
    """Resample an image to another size (box filter when shrinking by whole factors);
    returns the data as an array of ``type_out``."""
    from .gl.context import current
    from .gl import pixels
    c = current()
    values = pixels.to_unit_float(pixels.unpack(c, int(width_in), int(height_in), format, type_in, data_in), type_in)
    return pixels.from_unit_float(_resize(values.astype(np.float64), int(width_out), int(height_out)), type_out)


__all__ = [n for n in dir() if n.startswith(("glu", "GLU"))]
