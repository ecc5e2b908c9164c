"""The shapes GLU, GLUT and the scene API draw.

:mod:`.quadrics` and :mod:`.glut_solids` give GLU's and GLUT's shapes as the GL
primitives their libraries send (:class:`~.primitive.Primitive`). The functions here give
triangle meshes for the scene API: a :class:`Shape` of flat arrays ``positions (N, 3)``,
``normals (N, 3)`` (unit, outward), ``texcoords (N, 2)`` and ``triangles (T, 3) int32``,
counter-clockwise seen from outside. They are z-up, as GLU's; the teapot is y-up, as GLUT's.
"""
from dataclasses import dataclass

import numpy as np

from . import glut_solids
from .primitive import Primitive, triangles as primitive_triangles  # noqa: F401 - Primitive re-exported


@dataclass
class Shape:
    positions: np.ndarray
    normals: np.ndarray
    texcoords: np.ndarray
    triangles: np.ndarray


def signed_volume(positions, triangles):
    """The volume a closed triangle mesh encloses: positive when its triangles wind
    counter-clockwise seen from outside (the divergence theorem over the faces)."""
    a, b, c = (np.asarray(positions, np.float64)[triangles[:, k]] for k in range(3))
    return float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0)


def _grid(nu, nv):
    """Triangles of an (nu + 1) x (nv + 1) vertex grid, u-major: counter-clockwise when
    u x v points out of the surface."""
    i, j = np.meshgrid(np.arange(nu), np.arange(nv), indexing="ij")
    a = i * (nv + 1) + j
    b = a + (nv + 1)
    return np.stack([np.stack([a, b, b + 1], -1), np.stack([a, b + 1, a + 1], -1)], 2).reshape(-1, 3).astype(np.int32)


def _unit(v):
    n = np.linalg.norm(v, axis=-1, keepdims=True)
    return np.divide(v, n, out=np.zeros_like(v), where=n > 0)


def sphere(radius=1.0, slices=32, stacks=16):
    """A sphere about the origin with its poles on the z axis.

    Texture s runs with the longitude from +x (counter-clockwise seen from +z), t from 0
    at the -z pole to 1 at +z.
    """
    _check_counts(slices=(slices, 3), stacks=(stacks, 2))
    t = np.linspace(0.0, 1.0, stacks + 1)          # from the -z pole up
    s = np.linspace(0.0, 1.0, slices + 1)
    theta = np.pi * (1.0 - t)                       # polar angle from +z
    phi = 2 * np.pi * s
    th, ph = np.meshgrid(theta, phi, indexing="ij")
    n = np.stack([np.sin(th) * np.cos(ph), np.sin(th) * np.sin(ph), np.cos(th)], -1).reshape(-1, 3)
    tt, ss = np.meshgrid(t, s, indexing="ij")
    # rows go up (+z), columns counter-clockwise: up x round points inwards, so reverse
    tris = _grid(stacks, slices)[:, [0, 2, 1]]
    return Shape(radius * n, n.copy(), np.stack([ss, tt], -1).reshape(-1, 2), tris)


def cylinder(base=1.0, top=1.0, height=1.0, slices=32, stacks=1):
    """A (possibly tapered) tube along +z from z = 0 to ``height``, open at both ends."""
    _check_counts(slices=(slices, 3), stacks=(stacks, 1))
    t = np.linspace(0.0, 1.0, stacks + 1)
    s = np.linspace(0.0, 1.0, slices + 1)
    tt, ss = np.meshgrid(t, s, indexing="ij")
    r = base + (top - base) * tt
    ph = 2 * np.pi * ss
    pos = np.stack([r * np.cos(ph), r * np.sin(ph), height * tt], -1).reshape(-1, 3)
    slope = (base - top) / height if height else 0.0
    nrm = _unit(np.stack([np.cos(ph), np.sin(ph), np.full_like(ph, slope)], -1)).reshape(-1, 3)
    tris = _grid(stacks, slices)[:, [0, 2, 1]]
    return Shape(pos, nrm, np.stack([ss, tt], -1).reshape(-1, 2), tris)


def disk(inner=0.0, outer=1.0, slices=32, loops=1):
    """A flat ring in the z = 0 plane facing +z; texture coordinates map the outer circle to [0, 1]²."""
    _check_counts(slices=(slices, 3), loops=(loops, 1))
    rr = np.linspace(outer, inner, loops + 1)
    s = np.linspace(0.0, 1.0, slices + 1)
    r, ss = np.meshgrid(rr, s, indexing="ij")
    ph = 2 * np.pi * ss
    x, y = r * np.cos(ph), r * np.sin(ph)
    pos = np.stack([x, y, np.zeros_like(x)], -1).reshape(-1, 3)
    tex = np.stack([0.5 + x / (2 * outer), 0.5 + y / (2 * outer)], -1).reshape(-1, 2) if outer else np.zeros((len(pos), 2))
    # rows run inwards, columns counter-clockwise: inwards x round is -z, so reverse
    tris = _grid(loops, slices)[:, [0, 2, 1]]
    return Shape(pos, np.tile([0.0, 0.0, 1.0], (len(pos), 1)), tex, tris)


def torus(inner=0.25, outer=1.0, sides=16, rings=32):
    """A torus about the z axis: tube radius ``inner``, ring radius ``outer``."""
    _check_counts(sides=(sides, 3), rings=(rings, 3))
    u = np.linspace(0.0, 2 * np.pi, rings + 1)
    v = np.linspace(0.0, 2 * np.pi, sides + 1)
    uu, vv = np.meshgrid(u, v, indexing="ij")
    n = np.stack([np.cos(vv) * np.cos(uu), np.cos(vv) * np.sin(uu), np.sin(vv)], -1)
    centre = np.stack([outer * np.cos(uu), outer * np.sin(uu), np.zeros_like(uu)], -1)
    pos = (centre + inner * n).reshape(-1, 3)
    tex = np.stack([uu / (2 * np.pi), vv / (2 * np.pi)], -1).reshape(-1, 2)
    # round the ring x round the tube points out of the tube
    return Shape(pos, n.reshape(-1, 3), tex, _grid(rings, sides))


def cube(size=1.0):
    """An axis-aligned cube of edge ``size`` centred at the origin, 4 vertices per face."""
    h = size / 2.0
    faces = []
    for axis in range(3):
        for sign in (1.0, -1.0):
            n = np.zeros(3)
            n[axis] = sign
            u = np.zeros(3)
            u[(axis + 1) % 3] = 1.0
            v = np.cross(n, u)
            corners = [n * h + (-u - v) * h, n * h + (u - v) * h, n * h + (u + v) * h, n * h + (-u + v) * h]
            faces.append((np.array(corners), n))
    pos = np.concatenate([c for c, _ in faces])
    nrm = np.repeat(np.array([n for _, n in faces]), 4, axis=0)
    tex = np.tile([[0, 0], [1, 0], [1, 1], [0, 1]], (6, 1)).astype(np.float64)
    base = 4 * np.arange(6)[:, None]
    tris = np.concatenate([base + [0, 1, 2], base + [0, 2, 3]]).astype(np.int32)
    return Shape(pos, nrm, tex, tris)


def plane(size=2.0, n=1):
    """A square of side ``size`` in the z = 0 plane facing +z, tessellated n x n."""
    _check_counts(n=(n, 1))
    t = np.linspace(0.0, 1.0, n + 1)
    uu, vv = np.meshgrid(t, t, indexing="ij")
    pos = np.stack([(uu - 0.5) * size, (vv - 0.5) * size, np.zeros_like(uu)], -1).reshape(-1, 3)
    return Shape(pos, np.tile([0.0, 0.0, 1.0], (len(pos), 1)), np.stack([uu, vv], -1).reshape(-1, 2), _grid(n, n))


def teapot(size=1.0, subdivisions=glut_solids.TEAPOT_SOLID_SUBDIVISIONS):
    """The Utah teapot as freeglut's glutSolidTeapot tessellates it: y up, spout towards +x,
    about ``2 * size`` across, each patch sampled on a ``subdivisions`` square grid."""
    _check_counts(subdivisions=(subdivisions, 2))
    (prim,) = glut_solids.teapot(size, subdivisions=subdivisions)
    shape = from_primitives([prim])
    # freeglut's normals point out of the teapot but its triangles wind clockwise seen
    # from outside (as the original GLUT's did): wind them the other way
    shape.triangles = shape.triangles[:, [0, 2, 1]]
    return shape


def from_primitives(primitives):
    """The triangles of filled :class:`Primitive` s (with their own normals and texture
    coordinates) as one :class:`Shape`."""
    shapes = []
    for p in primitives:
        tex = np.zeros((len(p.positions), 2)) if p.texcoords is None else p.texcoords
        shapes.append(Shape(p.positions.astype(np.float64), p.normals.astype(np.float64),
                            np.asarray(tex, np.float64), primitive_triangles(p)))
    return merge(*shapes)


def merge(*shapes):
    """One shape holding all of ``shapes``."""
    offsets = np.cumsum([0] + [len(s.positions) for s in shapes])
    return Shape(
        np.concatenate([s.positions for s in shapes]),
        np.concatenate([s.normals for s in shapes]),
        np.concatenate([s.texcoords for s in shapes]),
        np.concatenate([s.triangles + o for s, o in zip(shapes, offsets)]).astype(np.int32),
    )


def _check_counts(**counts):
    for name, (value, least) in counts.items():
        if int(value) != value or value < least:
            raise ValueError(f"{name} must be an integer >= {least}, got {value!r}")
