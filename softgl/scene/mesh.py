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

A mesh is triangles (``mode="triangles"``) or a point cloud (``mode="points"``, made by
:meth:`Mesh.from_points`): GL_POINTS through the core, ``point_size`` pixels square, with no
indices (``indices`` is ``(0, 3)``) and zero normals unless given.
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
        Per vertex. ``colors`` may have 3 (RGB) or 4 columns, floats in [0, 1] or integers 0-255
        (integers all 0 or 1 read as the same floats).
    material : :class:`Material` or None
        None: the default material (GL's).
    mode : str
        ``"triangles"`` (default) or ``"points"`` (GL_POINTS; no indices).
    point_size : float or (N,) array_like or None
        Points only: the side of each point's square in pixels (GL's aliased points, rounded to
        a whole number, at least 1), one for all or one per point. Default 1.
    """

    def __init__(self, positions, indices=None, normals=None, texcoords=None, colors=None, tangents=None,
                 material=None, name=None, mode="triangles", point_size=None):
        self.positions = _float_array(positions, "positions", 3)
        n = len(self.positions)
        if mode not in MODES:
            raise ValueError(f"mesh mode must be one of {MODES}, got {mode!r}")
        self.mode = mode
        if mode == "points":
            if indices is not None:
                raise ValueError("a point mesh has no indices: every position is a point")
            indices = np.zeros((0, 3), np.int32)
            self.point_size = _point_sizes(1.0 if point_size is None else point_size, n)
            if normals is None:
                normals = np.zeros((n, 3))          # no surface: the normals output stays 0 there
        elif point_size is not None:
            raise ValueError("point_size is for point meshes (mode='points', Mesh.from_points)")
        else:
            self.point_size = None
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
        if normals is None:
            self.normals = vertex_normals(self.positions, self.indices)
        elif mode == "points":                  # a zero normal is no normal, not +z
            nrm = _float_array(normals, "normals", 3, n)
            length = np.linalg.norm(nrm, axis=1, keepdims=True)
            self.normals = np.divide(nrm, length, out=np.zeros_like(nrm), where=length > 0)
        else:
            self.normals = _unit_rows(_float_array(normals, "normals", 3, n))
        self.texcoords = None if texcoords is None else _float_array(texcoords, "texcoords", 2, n)
        self.colors = None if colors is None else _colors(colors, n)
        self.tangents = None if tangents is None else _float_array(tangents, "tangents", 4, n)
        if material is not None and not isinstance(material, Material):
            raise ValueError(f"mesh material must be a softgl Material, got {type(material).__name__}")
        self.material = material if material is not None else Material()
        self.name = name

    def __repr__(self):
        if self.mode == "points":
            return f"Mesh({self.name!r}, {len(self.positions)} points)"
        return f"Mesh({self.name!r}, {len(self.positions)} vertices, {len(self.indices)} triangles)"

    @property
    def primitive_count(self):
        """Triangles, or points for a point mesh: what the id pass numbers."""
        return len(self.positions) if self.mode == "points" else len(self.indices)

    @property
    def bounds(self):
        """``(2, 3)``: the smallest and largest corner of the box around the positions."""
        if len(self.positions) == 0:
            return np.zeros((2, 3))
        return np.stack([self.positions.min(0), self.positions.max(0)])

    # --- from other data ------------------------------------------------------------
    @classmethod
    def from_points(cls, points, colors=None, point_size=1.0, normals=None, material=None, name=None):
        """A point cloud drawn as GL points (GL_POINTS): ``point_size`` pixels square each.

        Parameters
        ----------
        points : (N, 3) array_like
            Object-space positions.
        colors : (N, 3) or (N, 4) array_like or None
            Per-point colour, floats in [0, 1] or integers 0-255; None: the material's diffuse colour.
        point_size : float or (N,) array_like
            Side of each point's square in pixels (rounded to a whole number, at least 1), one
            for all points or one per point. Rendering with ``supersample=k`` or
            ``multisample=k`` scales it by k, so the size holds in output pixels. Default 1.
        normals : (N, 3) array_like or None
            Optional; without them the normals output is 0 on the points.
        material : Material or None
            None: ``Material(lit=False)`` (the points show their colours, as pyrender's do);
            a lit material lights them per vertex with their normals.

        Points are drawn by the core as GL draws aliased points (GL 2.1 section 3.4); depth,
        ids and primitive_ids (the point's index) cover them. They cast no shadows and are not
        relit by the per-pixel path.
        """
        return cls(points, colors=colors, normals=normals, name=name, mode="points", point_size=point_size,
                   material=material if material is not None else Material(lit=False))

    @classmethod
    def from_trimesh(cls, tm, material=None, pbr=False, smooth=True):
        """Meshes from trimesh: a ``Trimesh``, a ``PointCloud``, a list of them, or a ``Scene``.

        Kept from the mesh: vertices, faces, vertex normals and, from its visual,

        - ``ColorVisuals``: vertex colours, or face colours (the faces then get their own
          vertices); a colour with alpha below 1 makes the material blended;
        - ``TextureVisuals`` with a ``SimpleMaterial``: its diffuse, ambient and specular
          colours, glossiness as shininess, and its image as the diffuse texture over the uv;
        - ``TextureVisuals`` with a ``PBRMaterial``: baseColorFactor, metallicFactor,
          roughnessFactor (glTF's default 1 where trimesh has None), emissiveFactor, alpha
          mode and cutoff, doubleSided, and the base-colour, metallic-roughness, normal,
          occlusion and emissive textures, through :meth:`Material.from_metallic_roughness`
          (``pbr=True``: the ``gltf_pbr`` model per pixel, as ``softgl.load(..., pbr=True)``).

        Parameters
        ----------
        tm : trimesh.Trimesh, trimesh.PointCloud, list of them, or trimesh.Scene
        material : Material or None
            Replaces the material read from the visual.
        pbr : bool
            Keep PBR materials physically based (see above). Default False: GL's Phong.
        smooth : bool
            False: flat faces, each with its face normal (its own vertices), as pyrender's
            ``smooth=False``. Default True.

        Returns
        -------
        Mesh
            For a Trimesh or PointCloud (a point mesh, :meth:`from_points`).
        list of Mesh
            For a list or tuple (softgl meshes have one material each, so a list stays a list).
        list of Node
            For a ``trimesh.Scene``: one :class:`~softgl.scene.Node` per instance with its
            world transform (``scene.graph[node]``), meshes shared between instances of one
            geometry; ``Scene.add`` takes each. :meth:`Scene.from_trimesh_scene` makes a
            whole scene.
        """
        from . import trimesh_import
        return trimesh_import.convert(cls, tm, material, pbr, smooth)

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
MODES = ("triangles", "points")


def _point_sizes(size, n):
    """A point size in pixels, or ``(n,)`` of them, checked positive and finite."""
    a = np.asarray(size, np.float64)
    if a.ndim == 0:
        a = a.reshape(1)
        scalar = True
    else:
        scalar = False
        if a.shape != (n,):
            raise ValueError(f"point_size must be one number or one per point ({n}), got shape {a.shape}")
    if not np.all(np.isfinite(a)) or np.any(a <= 0):
        raise ValueError(f"point_size must be positive and finite (pixels), got {size!r}")
    return float(a[0]) if scalar else a


def _unit_rows(n):
    """Rows scaled to unit length; a zero row becomes +z."""
    length = np.linalg.norm(n, axis=1, keepdims=True)
    return np.divide(n, length, out=np.tile([0.0, 0.0, 1.0], (len(n), 1)), where=length > 0)


def _colors(colors, n):
    """Colours as (n, 4) floats in [0, 1]: floats as they are, integers (uint8 or any other
    integer type, a list of ints included) as 0-255 values; integers that are all 0 or 1
    (``[[1, 0, 0]]``) mean what the same floats mean, as no one means 1/255."""
    c = np.asarray(colors)
    scale = 1.0
    if c.dtype.kind in "iu" and (c.dtype == np.uint8 or (c.size and c.max() > 1) or (c.size and c.min() < 0)):
        if c.size and (c.min() < 0 or c.max() > 255):
            raise ValueError(f"integer colors must be 0 to 255, got values from {c.min()} to {c.max()} "
                             "(or give floats in [0, 1])")
        scale = 255.0
    c = _float_array(c, "colors", (3, 4), n) / scale
    if c.shape[1] == 3:
        c = np.concatenate([c, np.ones((n, 1))], 1)
    return np.clip(c, 0.0, 1.0)
