"""What :func:`softgl.render` returns: the colour image and, on first access, per-pixel
linear depth, normals and object ids."""
import io
import os

import numpy as np

from ..core.kernel_lock import KERNELS
from . import _kernels

OUTPUTS = ("color", "depth", "normals", "ids")


class RenderResult:
    """One rendered frame; every array is top row first.

    Attributes
    ----------
    color : (H, W, 4) uint8
        RGBA.
    depth : (H, W) float32
        Linear depth: the distance of the visible point along the camera's view axis
        (``-z_eye``), in world units; ``depth_empty`` where no mesh is (``render``'s
        argument: ``inf`` by default, ``0.0`` for pyrender's convention).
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

    def __init__(self, color, frame, depth_empty=np.inf):
        self.color = color
        self._frame = frame
        self._visible = None
        self.depth_empty = float(depth_empty)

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
        with KERNELS:
            self._visible = self._visible_points(triangle_buffer)
        return self._visible

    def _visible_points(self, triangle_buffer):
        frame = self._frame
        H, W = frame.height, frame.width
        key = triangle_buffer(frame)
        depth = np.full((H, W), np.inf, np.float32)     # the kernel writes where key > 0
        normals = np.zeros((H, W, 3), np.float32)
        ids = np.zeros((H, W), np.int32)
        prims = np.full((H, W), -1, np.int32)
        if frame.instances:
            _kernels.visible_points(key, W, H, *_frame_arrays(frame), depth, normals, ids, prims)
        depth[key == 0] = self.depth_empty
        return depth, normals, ids, prims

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
            hit = self.mask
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

    def save(self, path, output="color", overwrite=True):
        """Write an output to ``path``: ``.png`` (the colour image, or :meth:`preview` of the
        others) or ``.npy`` (the array itself). Returns the path.

        The file is written whole or not at all (through a temporary file beside it, renamed
        into place: :mod:`softgl.files`). ``overwrite`` (default True, as for ``open(path,
        "w")``, ``np.save`` and Pillow's ``Image.save``): replace an existing file; False
        raises :class:`FileExistsError` instead and leaves it untouched. The ``softgl``
        commands pass False unless ``--force`` is given."""
        from PIL import Image
        from ..files import refuse_existing, write_file
        path = os.fspath(path)
        ext = os.path.splitext(path)[1].lower()
        if ext == ".npy":
            data = self.output(output)

            def write(tmp):
                np.save(tmp, data)
        elif ext in (".png", ".jpg", ".jpeg", ".bmp", ".tga", ".tif", ".tiff"):
            img = self.preview(output)
            if ext in (".jpg", ".jpeg") and img.ndim == 3 and img.shape[2] == 4:
                img = img[..., :3]

            def write(tmp):
                Image.fromarray(img).save(tmp)
        else:
            raise ValueError(f"save: {path!r} should end in .png (or another image type) or .npy")
        refuse_existing([path], overwrite, "pass overwrite=True to replace it")
        write_file(path, write)
        return path

    def _repr_png_(self):
        from PIL import Image
        buf = io.BytesIO()
        Image.fromarray(self.color).save(buf, format="PNG")
        return buf.getvalue()

    def __repr__(self):
        return f"RenderResult({self.width}x{self.height})"


def _frame_arrays(frame, instances=None):
    """The frame's meshes end to end, numbered as :func:`triangle_buffer` numbers their triangles:
    clip-space positions, eye-space z and world normals per vertex; corners, object id and
    index within the mesh per triangle."""
    p_clip, z_eye, n_world, tris, tri_object, tri_local = [], [], [], [], [], []
    first = 0
    for mesh, world, oid in frame.instances if instances is None else instances:
        p = np.concatenate([mesh.positions, np.ones((len(mesh.positions), 1))], 1)
        p_eye = p @ (frame.eye_from_world @ world).T
        p_clip.append(p_eye @ frame.clip_from_eye.T)
        z_eye.append(p_eye[:, 2])
        n_world.append(mesh.normals @ np.linalg.inv(world[:3, :3]))     # the inverse transpose, applied to rows
        # a point is a triangle with three equal corners: it solves to its own vertex
        corners = np.repeat(np.arange(len(mesh.positions))[:, None], 3, 1) if mesh.mode == "points" else mesh.indices
        tris.append(corners + first)
        tri_object.append(np.full(len(corners), oid, np.int32))
        tri_local.append(np.arange(len(corners), dtype=np.int32))
        first += len(mesh.positions)
    return (np.concatenate(p_clip), np.concatenate(z_eye), np.concatenate(n_world),
            np.concatenate(tris).astype(np.int64), np.concatenate(tri_object), np.concatenate(tri_local))
