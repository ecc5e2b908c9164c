"""What :func:`softgl.render` returns: the colour image and, on first access, per-pixel
linear depth, normals and object ids."""
import io
import os

import numpy as np

OUTPUTS = ("color", "depth", "normals", "ids")


class RenderResult:
    """One rendered frame; every array is top row first.

    Attributes
    ----------
    color : (H, W, 4) uint8
        RGBA.
    depth : (H, W) float32
        Linear depth: the distance of the visible point along the camera's view axis
        (``-z_eye``), in world units; ``inf`` where no mesh is.
    normals : (H, W, 3) float32
        World-space unit normal of the visible point, interpolated from the mesh's vertex
        normals as Gouraud shading does (perspective-correct); 0 where no mesh is.
    ids : (H, W) int32
        Object id of the visible mesh (``Node.id``, or 1, 2, ... in scene order); 0 for none.
    primitive_ids : (H, W) int32
        The visible triangle's index within its mesh; -1 for none.
    mask : (H, W) bool
        Where a mesh is.

    ``depth``, ``normals``, ``ids``, ``primitive_ids`` and ``mask`` come from one extra pass
    that records the triangle seen at each pixel centre and solves for the point exactly
    (float64), so they are exact where the colour is an 8-bit image of the same coverage.
    It runs on the first access, with the meshes as they are then.
    """

    def __init__(self, color, frame):
        self.color = color
        self._frame = frame
        self._visible = None

    @property
    def width(self):
        return self.color.shape[1]

    @property
    def height(self):
        return self.color.shape[0]

    # --- the visible point per pixel ------------------------------------------------------
    def _solve(self):
        from .render import triangle_buffer
        if self._visible is not None:
            return self._visible
        frame = self._frame
        H, W = frame.height, frame.width
        key = triangle_buffer(frame)
        depth = np.full((H, W), np.inf, np.float32)
        normals = np.zeros((H, W, 3), np.float32)
        ids = np.zeros((H, W), np.int32)
        prims = np.full((H, W), -1, np.int32)
        ys, xs = np.nonzero(key)
        tri = key[ys, xs] - 1
        # pixel centres in NDC (row 0 is the top row)
        px = (xs + 0.5) * (2.0 / W) - 1.0
        py = 1.0 - (ys + 0.5) * (2.0 / H)
        first = 0
        for mesh, world, oid in frame.instances:
            f = len(mesh.indices)
            sel = np.flatnonzero((tri >= first) & (tri < first + f))
            if len(sel):
                local = tri[sel] - first
                d, n = _visible_points(mesh, world, frame, local, px[sel], py[sel])
                y, x = ys[sel], xs[sel]
                depth[y, x], normals[y, x], ids[y, x], prims[y, x] = d, n, oid, local
            first += f
        self._visible = depth, normals, ids, prims
        return self._visible

    @property
    def depth(self):
        return self._solve()[0]

    @property
    def normals(self):
        return self._solve()[1]

    @property
    def ids(self):
        return self._solve()[2]

    @property
    def primitive_ids(self):
        return self._solve()[3]

    @property
    def mask(self):
        return self._solve()[2] != 0

    def output(self, name):
        """One output by name: ``"color"``, ``"depth"``, ``"normals"`` or ``"ids"``."""
        if name not in OUTPUTS:
            raise ValueError(f"unknown output {name!r}; outputs are {', '.join(OUTPUTS)}")
        return getattr(self, name)

    # --- files and notebooks ------------------------------------------------------------
    def preview(self, name="color"):
        """An 8-bit (H, W, 3 or 4) image of an output: depth near-white to far-black, normals
        as ``0.5 n + 0.5``, ids as distinct colours."""
        if name == "color":
            return self.color
        if name == "depth":
            d = self.depth
            img = np.zeros(d.shape, np.uint8)
            hit = np.isfinite(d)
            if hit.any():
                lo, hi = d[hit].min(), d[hit].max()
                img[hit] = np.rint(255 - 200 * (d[hit] - lo) / max(hi - lo, 1e-12)).astype(np.uint8)
            return img
        if name == "normals":
            n = self.normals
            img = np.rint((n * 0.5 + 0.5) * 255).astype(np.uint8)
            img[~self.mask] = 0
            return img
        if name == "ids":
            ids = self.ids.astype(np.uint32)
            h = (ids * np.uint32(2654435761)) >> np.uint32(8)
            img = np.stack([h & 255, (h >> 8) & 255, (h >> 16) & 255], -1).astype(np.uint8)
            img[ids == 0] = 0
            return img
        raise ValueError(f"unknown output {name!r}; outputs are {', '.join(OUTPUTS)}")

    def save(self, path, output="color"):
        """Write an output to ``path``: ``.png`` (the colour image, or :meth:`preview` of the
        others) or ``.npy`` (the array itself). Returns the path."""
        from PIL import Image
        path = os.fspath(path)
        ext = os.path.splitext(path)[1].lower()
        if ext == ".npy":
            np.save(path, self.output(output))
        elif ext in (".png", ".jpg", ".jpeg", ".bmp", ".tga", ".tif", ".tiff"):
            img = self.preview(output)
            if ext in (".jpg", ".jpeg") and img.ndim == 3 and img.shape[2] == 4:
                img = img[..., :3]
            Image.fromarray(img).save(path)
        else:
            raise ValueError(f"save: {path!r} should end in .png (or another image type) or .npy")
        return path

    def _repr_png_(self):
        from PIL import Image
        buf = io.BytesIO()
        Image.fromarray(self.color).save(buf, format="PNG")
        return buf.getvalue()

    def __repr__(self):
        return f"RenderResult({self.width}x{self.height})"


def _visible_points(mesh, world, frame, local, px, py):
    """Linear depth and world normal where pixel centres ``(px, py)`` (NDC) see triangles
    ``local`` of ``mesh``.

    The point is ``P = sum_i b_i V_i`` over the triangle's clip-space corners with
    ``P.x = px P.w`` and ``P.y = py P.w``; with ``sum b_i = 1`` that fixes the barycentrics
    ``b`` (perspective-correct, and valid for corners behind the eye).
    """
    eye_from_object = frame.eye_from_world @ world
    p = np.concatenate([mesh.positions, np.ones((len(mesh.positions), 1))], 1)
    p_eye = p @ eye_from_object.T
    p_clip = p_eye @ frame.clip_from_eye.T
    corners = mesh.indices[local]                               # (P, 3)
    c = p_clip[corners]                                         # (P, 3, 4)
    a = c[..., 0] - px[:, None] * c[..., 3]
    e = c[..., 1] - py[:, None] * c[..., 3]
    b = np.cross(a, e)
    total = b.sum(1, keepdims=True)
    b = np.divide(b, total, out=np.full_like(b, 1.0 / 3), where=np.abs(total) > 1e-300)
    depth = -(b * p_eye[corners][..., 2]).sum(1)
    normal_matrix = np.linalg.inv(world[:3, :3]).T
    n_world = mesh.normals @ normal_matrix.T
    n = (b[..., None] * n_world[corners]).sum(1)
    length = np.linalg.norm(n, axis=1, keepdims=True)
    n = np.divide(n, length, out=np.zeros_like(n), where=length > 0)
    return depth.astype(np.float32), n.astype(np.float32)
