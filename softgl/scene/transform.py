"""4x4 transforms for the scene API, column vectors (``p_world = world_from_object @ p``), as GL's.

Each returns a new ``(4, 4) float64`` matrix; compose them right to left:
``translate(0, 1, 0) @ rotate(30, (0, 1, 0)) @ scale(2)`` scales, then rotates, then moves.
"""
import numpy as np

from ._checks import vec as _vec3



def translate(x, y=None, z=None):
    """The translation by ``(x, y, z)`` (glTranslate); ``translate(v)`` takes a 3-vector."""
    t = _vec3(x if y is None and z is None else (x, y, z), "translate")
    m = np.eye(4)
    m[:3, 3] = t
    return m


def scale(x, y=None, z=None):
    """The scaling by ``(x, y, z)`` (glScale); one number scales uniformly."""
    if y is None and z is None:
        s = np.asarray(x, np.float64)
        s = np.full(3, float(s)) if s.ndim == 0 else s
    else:
        s = (x, y, z)
    s = _vec3(s, "scale")
    return np.diag([s[0], s[1], s[2], 1.0])


def rotate(angle, axis):
    """The rotation by ``angle`` degrees counter-clockwise about ``axis`` (glRotate's matrix)."""
    a = _vec3(axis, "rotation axis")
    norm = np.linalg.norm(a)
    if norm == 0:
        raise ValueError("rotation axis must not be zero")
    x, y, z = a / norm
    c, s = np.cos(np.radians(angle)), np.sin(np.radians(angle))
    m = np.eye(4)
    m[:3, :3] = [[x * x * (1 - c) + c, x * y * (1 - c) - z * s, x * z * (1 - c) + y * s],
                 [y * x * (1 - c) + z * s, y * y * (1 - c) + c, y * z * (1 - c) - x * s],
                 [x * z * (1 - c) - y * s, y * z * (1 - c) + x * s, z * z * (1 - c) + c]]
    return m


def quaternion(q):
    """The rotation of a unit quaternion ``(x, y, z, w)`` (glTF's order)."""
    q = np.asarray(q, np.float64)
    if q.shape != (4,) or not np.all(np.isfinite(q)) or np.linalg.norm(q) == 0:
        raise ValueError(f"quaternion must be 4 finite numbers (x, y, z, w), not all zero, got {q!r}")
    x, y, z, w = q / np.linalg.norm(q)
    m = np.eye(4)
    m[:3, :3] = [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                 [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                 [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]
    return m


def look_at(eye, target, up=(0.0, 1.0, 0.0)):
    """``world_from_camera`` for a camera at ``eye`` looking at ``target`` (gluLookAt's inverse).

    The camera looks down its -z axis with +y up, as GL's eye space does.
    """
    eye, target, up = _vec3(eye, "eye"), _vec3(target, "target"), _vec3(up, "up")
    f = target - eye
    if np.linalg.norm(f) == 0:
        raise ValueError("look_at: eye and target must differ")
    f /= np.linalg.norm(f)
    s = np.cross(f, up)
    if np.linalg.norm(s) < 1e-12:
        raise ValueError("look_at: up must not be parallel to the viewing direction")
    s /= np.linalg.norm(s)
    u = np.cross(s, f)
    m = np.eye(4)
    m[:3, 0], m[:3, 1], m[:3, 2], m[:3, 3] = s, u, -f, eye
    return m


def as_matrix(m, name="transform"):
    """``m`` checked as a finite (4, 4) matrix, as float64."""
    a = np.asarray(m, np.float64)
    if a.shape != (4, 4) or not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must be a finite 4x4 matrix, got shape {a.shape}")
    return a.copy()
