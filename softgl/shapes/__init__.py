"""Mesh generators for the shapes GLU, GLUT and the scene API draw.

Each returns a :class:`Shape`: flat arrays ``positions (N, 3)``, ``normals (N, 3)``,
``texcoords (N, 2)``, ``triangles (T, 3) int32`` (counter-clockwise seen from outside)
and ``edges (E, 2) int32`` (the wireframe a GLUT/GLU "wire" shape draws: grid lines,
not triangle diagonals).
"""
from dataclasses import dataclass

import numpy as np

from . import teapot_data


@dataclass
class Shape:
    positions: np.ndarray
    normals: np.ndarray
    texcoords: np.ndarray
    triangles: np.ndarray
    edges: np.ndarray


def _grid(nu, nv, wrap_u=False):
    """Triangles and grid edges of an (nu + 1) x (nv + 1) vertex grid, u-major."""
    i, j = np.meshgrid(np.arange(nu), np.arange(nv), indexing="ij")
    a = i * (nv + 1) + j
    b = a + (nv + 1)
    tris = np.stack([np.stack([a, b, b + 1], -1), np.stack([a, b + 1, a + 1], -1)], 2).reshape(-1, 3)
    ii, jj = np.meshgrid(np.arange(nu + 1), np.arange(nv + 1), indexing="ij")
    v = ii * (nv + 1) + jj
    along_v = np.stack([v[:, :-1], v[:, 1:]], -1).reshape(-1, 2)
    along_u = np.stack([v[:-1, :], v[1:, :]], -1).reshape(-1, 2)
    return tris.astype(np.int32), np.concatenate([along_u, along_v]).astype(np.int32)


def _unit(v):
    n = np.linalg.norm(v, axis=-1, keepdims=True)
    return np.divide(v, n, out=np.zeros_like(v), where=n > 0)


def sphere(radius=1.0, slices=32, stacks=16):
    """A sphere about the origin with its poles on the z axis, as gluSphere makes it.

    Texture s runs with the longitude from +x, t from 0 at the -z pole to 1 at +z.
    """
    _check_counts(slices=(slices, 3), stacks=(stacks, 2))
    t = np.linspace(0.0, 1.0, stacks + 1)          # from the -z pole up
    s = np.linspace(0.0, 1.0, slices + 1)
    theta = np.pi * (1.0 - t)                       # polar angle from +z
    phi = 2 * np.pi * s
    th, ph = np.meshgrid(theta, phi, indexing="ij")
    n = np.stack([np.sin(th) * np.cos(ph), np.sin(th) * np.sin(ph), np.cos(th)], -1).reshape(-1, 3)
    tt, ss = np.meshgrid(t, s, indexing="ij")
    tris, edges = _grid(stacks, slices)
    tris = tris[:, [0, 2, 1]]
    return Shape(radius * n, n.copy(), np.stack([ss, tt], -1).reshape(-1, 2), tris, edges)


def cylinder(base=1.0, top=1.0, height=1.0, slices=32, stacks=1):
    """A (possibly tapered) tube along +z from z = 0 to ``height``, open at both ends (gluCylinder)."""
    _check_counts(slices=(slices, 3), stacks=(stacks, 1))
    t = np.linspace(0.0, 1.0, stacks + 1)
    s = np.linspace(0.0, 1.0, slices + 1)
    tt, ss = np.meshgrid(t, s, indexing="ij")
    r = base + (top - base) * tt
    ph = 2 * np.pi * ss
    pos = np.stack([r * np.cos(ph), r * np.sin(ph), height * tt], -1).reshape(-1, 3)
    slope = (base - top) / height if height else 0.0
    nrm = _unit(np.stack([np.cos(ph), np.sin(ph), np.full_like(ph, slope)], -1)).reshape(-1, 3)
    tris, edges = _grid(stacks, slices)
    tris = tris[:, [0, 2, 1]]
    return Shape(pos, nrm, np.stack([ss, tt], -1).reshape(-1, 2), tris, edges)


def disk(inner=0.0, outer=1.0, slices=32, loops=1):
    """A flat ring in the z = 0 plane facing +z (gluDisk); texture coordinates map the outer circle to [0, 1]²."""
    _check_counts(slices=(slices, 3), loops=(loops, 1))
    rr = np.linspace(outer, inner, loops + 1)
    s = np.linspace(0.0, 1.0, slices + 1)
    r, ss = np.meshgrid(rr, s, indexing="ij")
    ph = 2 * np.pi * ss
    x, y = r * np.cos(ph), r * np.sin(ph)
    pos = np.stack([x, y, np.zeros_like(x)], -1).reshape(-1, 3)
    tex = np.stack([0.5 + x / (2 * outer), 0.5 + y / (2 * outer)], -1).reshape(-1, 2) if outer else np.zeros((len(pos), 2))
    tris, edges = _grid(loops, slices)
    # rows run from the outer ring inwards; flip the winding so the disk faces +z
    tris = tris[:, [0, 2, 1]]
    return Shape(pos, np.tile([0.0, 0.0, 1.0], (len(pos), 1)), tex, tris, edges)


def cone(base=1.0, height=1.0, slices=32, stacks=8):
    """A cone along +z with its base disk at z = 0 (glutSolidCone), base closed."""
    side = cylinder(base, 0.0, height, slices, stacks)
    cap = disk(0.0, base, slices, 1)
    cap.triangles = cap.triangles[:, [0, 2, 1]]       # the base faces -z
    cap.normals = -cap.normals
    return merge(side, cap)


def torus(inner=0.25, outer=1.0, sides=16, rings=32):
    """A torus about the z axis: tube radius ``inner``, ring radius ``outer`` (glutSolidTorus)."""
    _check_counts(sides=(sides, 3), rings=(rings, 3))
    u = np.linspace(0.0, 2 * np.pi, rings + 1)
    v = np.linspace(0.0, 2 * np.pi, sides + 1)
    uu, vv = np.meshgrid(u, v, indexing="ij")
    n = np.stack([np.cos(vv) * np.cos(uu), np.cos(vv) * np.sin(uu), np.sin(vv)], -1)
    centre = np.stack([outer * np.cos(uu), outer * np.sin(uu), np.zeros_like(uu)], -1)
    pos = (centre + inner * n).reshape(-1, 3)
    tex = np.stack([uu / (2 * np.pi), vv / (2 * np.pi)], -1).reshape(-1, 2)
    tris, edges = _grid(rings, sides)
    return Shape(pos, n.reshape(-1, 3), tex, tris, edges)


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
    edges = np.concatenate([base + [0, 1], base + [1, 2], base + [2, 3], base + [3, 0]]).astype(np.int32)
    return Shape(pos, nrm, tex, tris, edges)


def plane(size=2.0, n=1):
    """A square of side ``size`` in the z = 0 plane facing +z, tessellated n x n."""
    _check_counts(n=(n, 1))
    t = np.linspace(0.0, 1.0, n + 1)
    uu, vv = np.meshgrid(t, t, indexing="ij")
    pos = np.stack([(uu - 0.5) * size, (vv - 0.5) * size, np.zeros_like(uu)], -1).reshape(-1, 3)
    tris, edges = _grid(n, n)
    return Shape(pos, np.tile([0.0, 0.0, 1.0], (len(pos), 1)), np.stack([uu, vv], -1).reshape(-1, 2), tris, edges)


def _bezier_basis(t):
    """Bernstein basis and its derivative at parameters ``t (n,)``: two (n, 4) arrays."""
    mt = 1.0 - t
    b = np.stack([mt ** 3, 3 * t * mt ** 2, 3 * t ** 2 * mt, t ** 3], -1)
    db = np.stack([-3 * mt ** 2, 3 * mt ** 2 - 6 * t * mt, 6 * t * mt - 3 * t ** 2, 3 * t ** 2], -1)
    return b, db


def teapot(size=1.0, grid=10):
    """The Utah teapot as GLUT draws it: y up, about ``2 * size`` across, each patch ``grid`` x ``grid``."""
    _check_counts(grid=(grid, 1))
    cp = np.array(teapot_data.CONTROL_POINTS, np.float64)
    t = np.linspace(0.0, 1.0, grid + 1)
    b, db = _bezier_basis(t)
    parts = []
    for k, patch in enumerate(teapot_data.PATCHES):
        p = cp[list(patch)].reshape(4, 4, 3)
        flips = [(1, 1, False), (1, -1, True)]
        if k < teapot_data.MIRRORED_FOUR_WAYS:
            flips += [(-1, 1, True), (-1, -1, False)]
        for sx, sy, reverse in flips:
            q = p * np.array([sx, sy, 1.0])
            if reverse:
                q = q[:, ::-1]
            pos = np.einsum("ui,vj,ijk->uvk", b, b, q)
            du = np.einsum("ui,vj,ijk->uvk", db, b, q)
            dv = np.einsum("ui,vj,ijk->uvk", b, db, q)
            nrm = np.cross(du, dv)
            tris, edges = _grid(grid, grid)
            tex = np.stack(np.meshgrid(t, t, indexing="ij"), -1).reshape(-1, 2)
            parts.append(Shape(pos.reshape(-1, 3), nrm.reshape(-1, 3), tex, tris, edges))
    shape = merge(*parts)
    # GLUT: rotate -90 degrees about x (z up -> y up), scale by size / 2, centre the height
    x, y, z = shape.positions.T
    shape.positions = 0.5 * size * np.stack([x, z - 1.5, -y], -1)
    nx, ny, nz = shape.normals.T
    n = np.stack([nx, nz, -ny], -1)
    # degenerate patch corners (the lid's and bottom's centres) get the axis direction
    bad = np.linalg.norm(n, axis=1) < 1e-9
    n[bad] = np.where(shape.positions[bad, 1:2] > 0, [0.0, 1.0, 0.0], [0.0, -1.0, 0.0])
    shape.normals = _unit(n)
    return shape


def merge(*shapes):
    """One shape holding all of ``shapes``."""
    offsets = np.cumsum([0] + [len(s.positions) for s in shapes])
    return Shape(
        np.concatenate([s.positions for s in shapes]),
        np.concatenate([s.normals for s in shapes]),
        np.concatenate([s.texcoords for s in shapes]),
        np.concatenate([s.triangles + o for s, o in zip(shapes, offsets)]).astype(np.int32),
        np.concatenate([s.edges + o for s, o in zip(shapes, offsets)]).astype(np.int32),
    )


def _check_counts(**counts):
    for name, (value, least) in counts.items():
        if int(value) != value or value < least:
            raise ValueError(f"{name} must be an integer >= {least}, got {value!r}")
