"""What :func:`softgl.render` returns: the colour image and, on first access, per-pixel
linear depth, normals and object ids."""
import io
import os

import numpy as np

from ..core.kernel_lock import KERNELS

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

    ``depth``, ``normals``, ``ids``, ``primitive_ids`` and ``mask`` come from the G-buffer
    that the colour's pass records (:mod:`softgl.core.gbuffer`): the perspective-correct
    eye-space position and normal of the fragment each pixel kept, the mesh and its
    triangle (or point). With ``supersample``, whose colour is drawn larger, a G-buffer pass
    at the output size makes them on first access.
    """

    def __init__(self, color, frame, depth_empty=np.inf, gbuffer=None):
        self.color = color
        self._frame = frame
        self._gbuffer = gbuffer             # a GBuffer, or a function that makes one
        self._visible = None
        self.depth_empty = float(depth_empty)

    @property
    def width(self):
        return self.color.shape[1]

    @property
    def height(self):
        return self.color.shape[0]

    # --- the visible point per pixel ------------------------------------------------------
    def _planes(self):
        """The G-buffer's planes top row first: attributes, object slots, primitive indices."""
        if self._visible is None:
            gb = self._gbuffer
            if callable(gb):
                with KERNELS:
                    gb = gb()
            self._visible = (gb.attrs[::-1], gb.ids[::-1, :, 0], gb.ids[::-1, :, 1])
            self._cache = {}
        return self._visible

    def _cached(self, name, make):
        attrs, slots, prims = self._planes()
        if name not in self._cache:
            self._cache[name] = make(attrs, slots, prims)
        return self._cache[name]

    @property
    def mask(self):
        return self._cached("mask", lambda attrs, slots, prims: slots > 0)

    @property
    def depth(self):
        return self._cached("depth", lambda attrs, slots, prims: np.where(
            slots > 0, -attrs[..., 2], np.float32(self.depth_empty)).astype(np.float32))

    @property
    def normals(self):
        def make(attrs, slots, prims):
            world_from_eye = np.linalg.inv(self._frame.eye_from_world)[:3, :3].astype(np.float32)
            n = np.ascontiguousarray(attrs[..., 3:6]) @ world_from_eye.T
            n /= np.maximum(np.linalg.norm(n, axis=-1, keepdims=True), np.float32(1e-30))
            n[slots == 0] = 0.0
            return n
        return self._cached("normals", make)

    @property
    def ids(self):
        return self._cached("ids", lambda attrs, slots, prims: self._frame.object_ids[slots])

    @property
    def primitive_ids(self):
        return self._cached("primitive_ids", lambda attrs, slots, prims: np.where(slots > 0, prims, -1).astype(np.int32))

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
        others), ``.npy`` (the array itself) or, for the colour, ``.exr`` (32-bit float: the
        path tracer's linear radiance, HDR; a rasterized frame's colour / 255). Returns the path.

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
        elif ext == ".exr":
            if output != "color":
                raise ValueError(f"save: an .exr file holds the colour (linear), not {output!r}; use .npy")
            from ..exr import exr_bytes
            radiance = getattr(self, "radiance", None)
            data = exr_bytes(radiance if radiance is not None else self.color[..., :3] / np.float32(255))

            def write(tmp):
                with open(tmp, "wb") as f:
                    f.write(data)
        elif ext in (".png", ".jpg", ".jpeg", ".bmp", ".tga", ".tif", ".tiff"):
            img = self.preview(output)
            if ext in (".jpg", ".jpeg") and img.ndim == 3 and img.shape[2] == 4:
                img = img[..., :3]

            def write(tmp):
                Image.fromarray(img).save(tmp)
        else:
            raise ValueError(f"save: {path!r} should end in .png (or another image type), .exr or .npy")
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
