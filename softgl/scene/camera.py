"""Cameras: where the scene is seen from (``world_from_camera``) and its projection (``clip_from_eye``).

The camera looks down its -z axis with +y up, GL's eye space; ``eye_from_world`` is the
inverse of its pose. Every camera gives GL's projection matrix, so a scene drawn through
the scene API and a GL program with the same gluPerspective / glOrtho / glFrustum agree.
"""
import math

import numpy as np

from .transform import as_matrix, look_at as _look_at


def _positive(value, name):
    v = float(value)
    if not math.isfinite(v) or v <= 0:
        raise ValueError(f"{name} must be a positive number, got {value!r}")
    return v


def _depth_range(near, far):
    near, far = _positive(near, "near"), _positive(far, "far")
    if far <= near:
        raise ValueError(f"far ({far}) must be greater than near ({near})")
    return near, far


class Camera:
    """What every camera has: a pose and the near and far planes."""

    def __init__(self, near, far, pose=None, name=None):
        self.near, self.far = _depth_range(near, far)
        self.pose = np.eye(4) if pose is None else as_matrix(pose, "camera pose")
        self.name = name

    def posed(self, pose):
        """A copy of the camera with ``pose`` (``world_from_camera``; it looks down its -z)."""
        import copy
        out = copy.copy(self)
        out.pose = as_matrix(pose, "camera pose")
        return out

    @property
    def eye_from_world(self):
        """The view matrix: the inverse of the pose."""
        return np.linalg.inv(self.pose)

    @property
    def position(self):
        return self.pose[:3, 3].copy()

    def look_at(self, eye, target=(0.0, 0.0, 0.0), up=(0.0, 1.0, 0.0)):
        """Place the camera at ``eye`` looking at ``target`` (gluLookAt); returns the camera."""
        self.pose = _look_at(eye, target, up)
        return self

    def clip_from_eye(self, aspect):
        """The projection matrix for an image of width / height ``aspect``."""
        raise NotImplementedError


class PerspectiveCamera(Camera):
    """A pinhole camera with GL's perspective projection (gluPerspective).

    Parameters
    ----------
    fov : float
        Vertical field of view in degrees, in (0, 180). Default 45.
    near, far : float
        Distances of the clipping planes, 0 < near < far. Defaults 0.1 and 100.
    aspect : float or None
        Width / height; None (default) takes the image's.
    pose : (4, 4) array or None
        ``world_from_camera``; see :meth:`look_at`.
    """

    def __init__(self, fov=45.0, near=0.1, far=100.0, aspect=None, pose=None):
        super().__init__(near, far, pose)
        self.fov = float(fov)
        if not 0 < self.fov < 180:
            raise ValueError(f"fov must be in (0, 180) degrees, got {fov!r}")
        self.aspect = None if aspect is None else _positive(aspect, "aspect")

    def clip_from_eye(self, aspect):
        a = self.aspect or aspect
        f = 1.0 / math.tan(math.radians(self.fov) / 2)
        n, fa = self.near, self.far
        return np.array([[f / a, 0, 0, 0], [0, f, 0, 0],
                         [0, 0, (fa + n) / (n - fa), 2 * fa * n / (n - fa)], [0, 0, -1, 0]])


class OrthographicCamera(Camera):
    """A parallel projection (glOrtho) showing ``height`` world units vertically.

    Parameters
    ----------
    height : float
        Visible height in world units (glTF's ``2 * ymag``). Default 2.
    width : float or None
        Visible width; None (default) follows the image's aspect ratio.
    near, far : float
        Clipping planes along the view direction; defaults 0.1 and 100.
    """

    def __init__(self, height=2.0, width=None, near=0.1, far=100.0, pose=None):
        super().__init__(near, far, pose)
        self.height = _positive(height, "height")
        self.width = None if width is None else _positive(width, "width")

    def clip_from_eye(self, aspect):
        w = self.width or self.height * aspect
        h, n, f = self.height, self.near, self.far
        return np.array([[2 / w, 0, 0, 0], [0, 2 / h, 0, 0],
                         [0, 0, -2 / (f - n), -(f + n) / (f - n)], [0, 0, 0, 1]])


class IntrinsicsCamera(Camera):
    """A camera from pinhole intrinsics, OpenCV's convention.

    A point ``(X, Y, Z)`` in OpenCV camera space (x right, y down, z forward) lands on pixel
    ``u = fx X / Z + cx``, ``v = fy Y / Z + cy``, counted from the top-left pixel's centre,
    in an image of ``width`` x ``height`` pixels. The pose is still GL's (the camera looks
    down -z, y up): OpenCV's ``camera_from_world`` ``[R | t]`` is
    ``diag(1, -1, -1) @ eye_from_world``.

    Parameters
    ----------
    fx, fy : float
        Focal lengths in pixels.
    cx, cy : float
        Principal point in pixels.
    width, height : int
        The image size the intrinsics are for; rendering at another size scales them.
    near, far : float
        Clipping planes; defaults 0.1 and 100.
    """

    def __init__(self, fx, fy, cx, cy, width, height, near=0.1, far=100.0, pose=None):
        super().__init__(near, far, pose)
        self.fx, self.fy = _positive(fx, "fx"), _positive(fy, "fy")
        self.cx, self.cy = float(cx), float(cy)
        if not (math.isfinite(self.cx) and math.isfinite(self.cy)):
            raise ValueError("cx and cy must be finite")
        self.width, self.height = int(_positive(width, "width")), int(_positive(height, "height"))

    def clip_from_eye(self, aspect):
        W, H, n, f = self.width, self.height, self.near, self.far
        # NDC x = 2 (u + 1/2) / W - 1 with u = fx x_e / -z_e + cx; likewise y, flipped
        return np.array([[2 * self.fx / W, 0, 1 - 2 * (self.cx + 0.5) / W, 0],
                         [0, 2 * self.fy / H, 2 * (self.cy + 0.5) / H - 1, 0],
                         [0, 0, (f + n) / (n - f), 2 * f * n / (n - f)], [0, 0, -1, 0]])
