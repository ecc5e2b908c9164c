"""Triangle meshes: flat arrays (structure of arrays) and a material.

=============  ==========================  ==============================================
array          shape, dtype                meaning
=============  ==========================  ==============================================
positions      (N, 3) float64              object space
indices        (F, 3) int32                counter-clockwise triangles seen from outside
normals        (N, 3) float64              unit normals; computed (area-weighted) if not given
texcoords      (N, 2) float64 or None      (s, t), (0, 0) the image's lower-left corner
colors         (N, 4) float64 or None      vertex colours in [0, 1]; with lighting they stand
                                           for the ambient and diffuse colours (glColorMaterial)
tangents       (N, 4) float64 or None      xyz and handedness w = +-1 (glTF's TANGENT)
=============  ==========================  ==============================================
"""
import numpy as np

from .. import shapes
from .material import Material

# shapes.* are GLU's z-up; the scene API is y-up (OBJ's and glTF's convention): (x, y, z) -> (x, z, -y)
_Z_UP_TO_Y_UP = np.array([[1.0, 0, 0], [0, 0, 1.0], [0, -1.0, 0]])


def _float_array(value, name, width, n=None):
    try:
        a = np.array(value, np.float64)
    except (TypeError, ValueError):
        raise ValueError(f"mesh {name} must be numbers, got {type(value).__name__}") from None
    if a.ndim != 2 or a.shape[1] not in ((width,) if isinstance(width, int) else width):
        want = width if isinstance(width, int) else " or ".join(map(str, width))
        raise ValueError(f"mesh {name} must have shape (N, {want}), got {a.shape}")
    if n is not None and len(a) != n:
        raise ValueError(f"mesh {name} has {len(a)} rows but there are {n} positions")
    if not np.all(np.isfinite(a)):
        bad = int(np.flatnonzero(~np.all(np.isfinite(a), axis=1))[0])
        raise ValueError(f"mesh {name} row {bad} is not finite: {a[bad].tolist()}")
    return np.ascontiguousarray(a)          # the kernels are compiled for C-ordered arrays


def face_normals(positions, indices):
    """Unnormalised triangle normals ``(F, 3)``: twice the area times the unit normal."""
    a, b, c = positions[indices[:, 0]], positions[indices[:, 1]], positions[indices[:, 2]]
    return np.cross(b - a, c - a)


def vertex_normals(positions, indices):
    """Smooth normals: the area-weighted mean of the faces around each vertex."""
    n = np.zeros_like(positions)
    fn = face_normals(positions, indices)
    for k in range(3):
        np.add.at(n, indices[:, k], fn)
    return _unit_rows(n)


class Mesh:
    """A triangle mesh; see the module's table for the arrays.

    Parameters
    ----------
    positions : (N, 3) array_like
    indices : (F, 3) array_like of int, or None
        None: consecutive triples of positions are triangles.
    normals, texcoords, colors, tangents : array_like or None
        Per vertex. ``colors`` may have 3 (RGB) or 4 columns, floats in [0, 1] or uint8.
    material : :class:`Material` or None
        None: the default material (GL's).
    """

    def __init__(self, positions, indices=None, normals=None, texcoords=None, colors=None, tangents=None,
                 material=None, name=None):
        self.positions = _float_array(positions, "positions", 3)
        n = len(self.positions)
        if indices is None:
            if n % 3:
                raise ValueError(f"mesh without indices needs a multiple of 3 positions, got {n}")
            indices = np.arange(n).reshape(-1, 3)
        idx = np.asarray(indices)
        if idx.size == 0:
            idx = idx.reshape(0, 3)
        if idx.ndim != 2 or idx.shape[1] != 3 or not (np.issubdtype(idx.dtype, np.integer) or idx.size == 0):
            raise ValueError(f"mesh indices must be an (F, 3) integer array, got shape {idx.shape} of {idx.dtype}")
        if idx.size and (idx.min() < 0 or idx.max() >= n):
            bad = int(np.flatnonzero((idx < 0).any(1) | (idx >= n).any(1))[0])
            raise ValueError(f"mesh triangle {bad} has index {idx[bad].tolist()} outside 0..{n - 1}")
        self.indices = np.ascontiguousarray(idx, dtype=np.int32)
        self.normals = (vertex_normals(self.positions, self.indices) if normals is None
                        else _unit_rows(_float_array(normals, "normals", 3, n)))
        self.texcoords = None if texcoords is None else _float_array(texcoords, "texcoords", 2, n)
        self.colors = None if colors is None else _colors(colors, n)
        self.tangents = None if tangents is None else _float_array(tangents, "tangents", 4, n)
        if material is not None and not isinstance(material, Material):
            raise ValueError(f"mesh material must be a softgl Material, got {type(material).__name__}")
        self.material = material if material is not None else Material()
        self.name = name

    def __repr__(self):
        return f"Mesh({self.name!r}, {len(self.positions)} vertices, {len(self.indices)} triangles)"

    @property
    def bounds(self):
        """``(2, 3)``: the smallest and largest corner of the box around the positions."""
        if len(self.positions) == 0:
            return np.zeros((2, 3))
        return np.stack([self.positions.min(0), self.positions.max(0)])

    # --- from other data ------------------------------------------------------------
    @classmethod
    def from_trimesh(cls, tm, material=None):
        """A mesh from a ``trimesh.Trimesh``: its vertices, faces and vertex normals, UVs and
        vertex colours where its visual has them, and its material mapped onto Phong."""
        if not (hasattr(tm, "vertices") and hasattr(tm, "faces")):
            raise ValueError(f"from_trimesh needs a trimesh.Trimesh, got {type(tm).__name__}")
        visual = getattr(tm, "visual", None)
        uv = getattr(visual, "uv", None) if visual is not None and getattr(visual, "kind", None) == "texture" else None
        colors = None
        if visual is not None and getattr(visual, "kind", None) == "vertex":
            colors = np.asarray(visual.vertex_colors)[:, :4]
        if material is None and visual is not None and getattr(visual, "kind", None) == "texture":
            material = _material_from_trimesh(getattr(visual, "material", None))
        return cls(np.asarray(tm.vertices), np.asarray(tm.faces), normals=np.asarray(tm.vertex_normals),
                   texcoords=None if uv is None else np.asarray(uv), colors=colors, material=material,
                   name=getattr(tm, "metadata", {}).get("name"))

    @classmethod
    def _from_shape(cls, shape, material, name, y_up=True):
        p, n = shape.positions, shape.normals
        if y_up:
            p, n = p @ _Z_UP_TO_Y_UP.T, n @ _Z_UP_TO_Y_UP.T
        return cls(p, shape.triangles, normals=n, texcoords=shape.texcoords, material=material, name=name)

    # --- primitives (y up) ----------------------------------------------------------
    @classmethod
    def sphere(cls, radius=1.0, slices=48, stacks=24, material=None):
        """A sphere about the origin with its poles on the y axis; s follows the longitude."""
        return cls._from_shape(shapes.sphere(radius, slices, stacks), material, "sphere")

    @classmethod
    def cube(cls, size=1.0, material=None):
        """An axis-aligned cube of edge ``size`` about the origin, each face textured [0, 1]^2."""
        return cls._from_shape(shapes.cube(size), material, "cube", y_up=False)

    @classmethod
    def plane(cls, size=2.0, divisions=1, material=None):
        """A square of side ``size`` in the y = 0 plane facing +y, ``divisions`` x ``divisions``."""
        return cls._from_shape(shapes.plane(size, divisions), material, "plane")

    @classmethod
    def torus(cls, inner=0.25, outer=1.0, sides=24, rings=48, material=None):
        """A torus about the y axis: tube radius ``inner``, ring radius ``outer``."""
        return cls._from_shape(shapes.torus(inner, outer, sides, rings), material, "torus")

    @classmethod
    def cylinder(cls, radius=0.5, height=1.0, slices=48, material=None):
        """A closed cylinder along y, from y = -height/2 to height/2."""
        side = shapes.cylinder(radius, radius, height, slices, 1)
        side.positions = side.positions - [0.0, 0.0, height / 2]
        top, bottom = shapes.disk(0.0, radius, slices, 1), shapes.disk(0.0, radius, slices, 1)
        top.positions = top.positions + [0.0, 0.0, height / 2]
        bottom.positions = bottom.positions - [0.0, 0.0, height / 2]
        bottom.triangles, bottom.normals = bottom.triangles[:, [0, 2, 1]], -bottom.normals
        return cls._from_shape(shapes.merge(side, top, bottom), material, "cylinder")

    @classmethod
    def teapot(cls, size=1.0, grid=8, material=None):
        """The Utah teapot as freeglut tessellates it (y up, about ``2 * size`` across),
        each Bezier patch a ``grid`` x ``grid`` vertex grid, wound counter-clockwise."""
        return cls._from_shape(shapes.teapot(size, grid), material, "teapot", y_up=False)


PRIMITIVES = ("sphere", "cube", "plane", "torus", "cylinder", "teapot")


def _unit_rows(n):
    """Rows scaled to unit length; a zero row becomes +z."""
    length = np.linalg.norm(n, axis=1, keepdims=True)
    return np.divide(n, length, out=np.tile([0.0, 0.0, 1.0], (len(n), 1)), where=length > 0)


def _colors(colors, n):
    c = np.asarray(colors)
    scale = 255.0 if c.dtype == np.uint8 else 1.0
    c = _float_array(c, "colors", (3, 4), n) / scale
    if c.shape[1] == 3:
        c = np.concatenate([c, np.ones((n, 1))], 1)
    return np.clip(c, 0.0, 1.0)


def _material_from_trimesh(mat):
    """trimesh's SimpleMaterial (OBJ-like) or PBRMaterial (glTF-like) as a Phong material."""
    from .texture import Texture
    if mat is None:
        return None
    image = getattr(mat, "image", None) or getattr(mat, "baseColorTexture", None)
    out = Material(name=getattr(mat, "name", None))
    if hasattr(mat, "diffuse") and getattr(mat, "diffuse", None) is not None:
        out.update(diffuse=np.asarray(mat.diffuse, np.float64) / 255.0,
                   ambient=np.asarray(mat.ambient, np.float64) / 255.0,
                   specular=np.asarray(mat.specular, np.float64) / 255.0,
                   shininess=min(float(getattr(mat, "glossiness", 0.0) or 0.0), 128.0))
    if image is not None:
        out.diffuse_texture = Texture(np.asarray(image.convert("RGBA")))
    return out
