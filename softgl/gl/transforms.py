"""Coordinate transforms: matrix stacks, viewport, depth range, user clip planes (GL 2.1 section 2.11-2.12)."""
import math

import numpy as np

from . import _enums as E
from .context import STACK_DEPTHS
from .dispatch import glfunc, invalid_enum, invalid_value, invalid_operation

MATRIX_MODES = (E.GL_MODELVIEW, E.GL_PROJECTION, E.GL_TEXTURE)


def matrix_from_gl(m):
    """A GL matrix argument (16 values in column-major order, or PyOpenGL's 4x4) as a 4x4 math matrix."""
    a = np.asarray(m, np.float64).reshape(-1)
    if a.size != 16:
        raise ValueError(f"a GL matrix has 16 values, got {a.size}")
    return a.reshape(4, 4).T.copy()


def float32_product(a, b):
    """``a @ b`` as Mesa's ``matmul4`` computes it: in float32, each element summed left to right
    (``a[i, 0] * b[0, j] + a[i, 1] * b[1, j] + ...``), returned as float64 holding float32 values."""
    a, b = np.asarray(a, np.float32), np.asarray(b, np.float32)
    p = a[:, 0:1] * b[0:1, :]
    for k in range(1, 4):
        p = p + a[:, k:k + 1] * b[k:k + 1, :]
    return p.astype(np.float64)


# Mesa keeps its matrix stacks in float32 and multiplies them in float32, and so does softgl,
# every stack. Where a pixel centre falls on a texel edge the last bit of the texture matrix
# decides the texel (cos 90 degrees is -4.4e-8 in float32, not 0); where a line lies within a
# rounding error of 45 degrees, or an end point on a pixel's diamond, the last bit of the
# modelview decides its pixels: glutStrokeCharacter's text sums one glTranslatef per glyph,
# and float64 sums put a rotated page's lines elsewhere than freeglut's on llvmpipe.
def _load(c, m):
    c.stack()[-1] = np.asarray(m, np.float32).astype(np.float64)


def _mult(c, m):
    s = c.stack()
    s[-1] = float32_product(s[-1], m)


@glfunc()
def glMatrixMode(c, mode):
    if mode not in MATRIX_MODES:
        return invalid_enum(c)
    c.matrix_mode = mode


@glfunc()
def glLoadIdentity(c):
    _load(c, np.eye(4))


@glfunc()
def glLoadMatrixf(c, m):
    _load(c, matrix_from_gl(m))


@glfunc()
def glMultMatrixf(c, m):
    _mult(c, matrix_from_gl(m))


@glfunc()
def glLoadTransposeMatrixf(c, m):
    _load(c, matrix_from_gl(m).T.copy())


@glfunc()
def glMultTransposeMatrixf(c, m):
    _mult(c, matrix_from_gl(m).T.copy())


glLoadMatrixd, glMultMatrixd = glLoadMatrixf, glMultMatrixf
glLoadTransposeMatrixd, glMultTransposeMatrixd = glLoadTransposeMatrixf, glMultTransposeMatrixf


@glfunc()
def glPushMatrix(c):
    s = c.stack()
    if len(s) >= STACK_DEPTHS[c.matrix_mode]:
        return c.set_error(E.GL_STACK_OVERFLOW)
    s.append(s[-1].copy())


@glfunc()
def glPopMatrix(c):
    s = c.stack()
    if len(s) <= 1:
        return c.set_error(E.GL_STACK_UNDERFLOW)
    s.pop()


def translation(x, y, z):
    m = np.eye(4)
    m[:3, 3] = x, y, z
    return m


def scaling(x, y, z):
    return np.diag([float(x), float(y), float(z), 1.0])


def inverse_or_identity(m):
    """``m``'s inverse; for a singular or non-finite ``m`` the identity, as Mesa's
    ``_math_matrix_analyse`` gives (GL leaves the result undefined and sets no error)."""
    try:
        inv = np.linalg.inv(m)
    except np.linalg.LinAlgError:
        return np.eye(4)
    return inv if np.isfinite(inv).all() else np.eye(4)


def rotation(angle_degrees, x, y, z):
    """GL's glRotate matrix: ``angle`` degrees counter-clockwise about the axis (x, y, z)."""
    a = float(np.float32(float(np.float32(angle_degrees)) * math.pi / 180.0))
    s, co = (math.sin(a), math.cos(a)) if math.isfinite(a) else (math.nan, math.nan)
    axis = [float(x), float(y), float(z)]
    if sum(v == 0.0 for v in axis) == 2 and all(v == v for v in axis):
        # Mesa's exact paths for a coordinate axis: no normalisation, the sign of the axis
        i = next(k for k, v in enumerate(axis) if v != 0.0)
        s = s if axis[i] > 0 else -s
        j, k = (i + 1) % 3, (i + 2) % 3
        m = np.eye(4)
        m[j, j] = m[k, k] = co
        m[j, k], m[k, j] = -s, s
        return m
    # the axis normalised in float, as Mesa does it: an axis of length <= 1e-4 is no rotation,
    # and one whose squared length overflows normalises to (0, 0, 0)
    with np.errstate(all="ignore"):             # an infinite axis gives NaN, as in Mesa
        v = np.array([x, y, z], np.float32)
        n = np.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
        if n <= np.float32(1e-4):
            return np.eye(4)
        x, y, z = (float(a) for a in v / n)
    # Mesa takes the angle as a float and its radians as a float (so a huge angle gives Mesa's sin)
    a = float(np.float32(float(np.float32(angle_degrees)) * math.pi / 180.0))
    # sin and cos of inf or NaN are NaN, as in Mesa (which sets no error), not ValueError
    s, co = (math.sin(a), math.cos(a)) if math.isfinite(a) else (math.nan, math.nan)
    # the elements in float, as Mesa's _math_matrix_rotate computes them (sinf, cosf, then
    # (1 - c) * xy - zs and so on), so that the stacks hold Mesa's bits
    f = np.float32
    with np.errstate(all="ignore"):
        x, y, z, s, co = f(x), f(y), f(z), f(s), f(co)
        t = f(1) - co
        xs, ys, zs = x * s, y * s, z * s
        m = np.eye(4)
        m[:3, :3] = [[t * (x * x) + co, t * (x * y) - zs, t * (z * x) + ys],
                     [t * (x * y) + zs, t * (y * y) + co, t * (y * z) - xs],
                     [t * (z * x) - ys, t * (y * z) + xs, t * (z * z) + co]]
    return m


def frustum(l, r, b, t, n, f):
    m = np.zeros((4, 4))
    m[0, 0] = 2 * n / (r - l)
    m[1, 1] = 2 * n / (t - b)
    m[0, 2] = (r + l) / (r - l)
    m[1, 2] = (t + b) / (t - b)
    m[2, 2] = -(f + n) / (f - n)
    m[2, 3] = -2 * f * n / (f - n)
    m[3, 2] = -1
    return m


def ortho(l, r, b, t, n, f):
    m = np.eye(4)
    m[0, 0] = 2 / (r - l)
    m[1, 1] = 2 / (t - b)
    m[2, 2] = -2 / (f - n)
    m[0, 3] = -(r + l) / (r - l)
    m[1, 3] = -(t + b) / (t - b)
    m[2, 3] = -(f + n) / (f - n)
    return m


@glfunc()
def glTranslatef(c, x, y, z):
    _mult(c, translation(x, y, z))


@glfunc()
def glScalef(c, x, y, z):
    _mult(c, scaling(x, y, z))


@glfunc()
def glRotatef(c, angle, x, y, z):
    if float(angle) == 0.0:     # as Mesa: no rotation, whatever the axis (a NaN one included)
        return None
    _mult(c, rotation(angle, x, y, z))


glTranslated, glScaled, glRotated = glTranslatef, glScalef, glRotatef


@glfunc()
def glFrustum(c, left, right, bottom, top, near, far):
    if near <= 0 or far <= 0 or left == right or bottom == top or near == far:
        return invalid_value(c)
    _mult(c, frustum(left, right, bottom, top, near, far))


@glfunc()
def glOrtho(c, left, right, bottom, top, near, far):
    if left == right or bottom == top or near == far:
        return invalid_value(c)
    _mult(c, ortho(left, right, bottom, top, near, far))


MAX_VIEWPORT = 16384
VIEWPORT_BOUNDS = (-2 * MAX_VIEWPORT, 2 * MAX_VIEWPORT - 1)   # Mesa's GL_VIEWPORT_BOUNDS_RANGE


def _clamp(v, lo, hi):
    return min(max(int(v), lo), hi)


@glfunc()
def glViewport(c, x, y, width, height):
    # GLint arguments: PyOpenGL refuses a NaN or infinity; a bad value here
    if not all(math.isfinite(v) for v in (x, y, width, height)) or width < 0 or height < 0:
        return invalid_value(c)
    lo, hi = VIEWPORT_BOUNDS    # Mesa clamps the origin too, so window coordinates stay bounded
    c.viewport = (_clamp(x, lo, hi), _clamp(y, lo, hi), min(int(width), MAX_VIEWPORT), min(int(height), MAX_VIEWPORT))


@glfunc()
def glDepthRange(c, near, far):
    c.depth_range = (_clamp01(near), _clamp01(far))


def _clamp01(v):
    """GL's clamp to [0, 1]; NaN becomes 0, as Mesa's clamp gives it."""
    v = float(v)
    return 0.0 if v != v else min(max(v, 0.0), 1.0)


glDepthRangef = glDepthRange


@glfunc()
def glClipPlane(c, plane, equation):
    i = int(plane) - E.GL_CLIP_PLANE0
    if not 0 <= i < len(c.clip_planes):
        return invalid_enum(c)
    eq = np.asarray(equation, np.float64).reshape(-1)[:4]
    # stored in eye space: p_eye-plane = p_object-plane * (modelview)^-1
    c.clip_planes[i] = eq @ inverse_or_identity(c.modelview)
