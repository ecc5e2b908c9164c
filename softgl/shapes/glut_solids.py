"""GLUT's geometric shapes as freeglut 3 (``src/fg_geometry.c``, ``fg_teapot.c``) makes them.

Each function returns the :class:`~softgl.shapes.primitive.Primitive` list freeglut
draws with its client arrays, in its order: the vertices, normals (per face for the
polyhedra, so flat and smooth shading agree), winding and primitive kinds (triangle
strips round the round shapes, indexed triangles for the polyhedra and the teapot,
line loops and strips for the wire forms). Arrays are single precision, as freeglut's.
"""
import math

import numpy as np

from . import teapot_data
from .primitive import Primitive, LINES, LINE_LOOP, LINE_STRIP, TRIANGLES, TRIANGLE_STRIP

TEAPOT_SOLID_SUBDIVISIONS = 8     # vertices along each side of a patch, solid
TEAPOT_WIRE_SUBDIVISIONS = 10     # and wire

_F = np.float32


def _arrays(mode, positions, normals, parts, texcoords=None):
    """One primitive per row of ``parts`` (vertex indices), all over the same arrays, as
    freeglut's one glDrawElements call per part."""
    p, n = np.asarray(positions, _F), np.asarray(normals, _F)
    t = None if texcoords is None else np.asarray(texcoords, _F)
    return [Primitive(mode, p, n, t, np.ascontiguousarray(part, np.int32)) for part in parts]


def _circle(n, half=False):
    """freeglut's circle table: ``|n| + 1`` (sin, cos) pairs round the circle (or half of it),
    the last repeating the first; a negative ``n`` runs the other way."""
    size = abs(n)
    angle = _F((1 if half else 2) * _F(math.pi) / _F(n if n else 1))
    i = np.arange(size + 1)
    s = np.sin((angle * i.astype(_F)).astype(np.float64)).astype(_F)
    c = np.cos((angle * i.astype(_F)).astype(np.float64)).astype(_F)
    s[0], c[0] = 0.0, 1.0
    if half:
        s[size], c[size] = 0.0, -1.0
    else:
        s[size], c[size] = s[0], c[0]
    return s, c


# --- round shapes -------------------------------------------------------------------

def sphere(radius, slices, stacks, wire=False):
    """glutSolidSphere / glutWireSphere: poles on z, +z first."""
    slices, stacks = int(slices), int(stacks)
    if slices <= 0 or stacks < 2:
        return []
    s1, c1 = _circle(-slices)
    s2, c2 = _circle(stacks, half=True)
    ring = np.stack([np.outer(s2[1:stacks], c1[:slices]), np.outer(s2[1:stacks], s1[:slices]),
                     np.repeat(c2[1:stacks, None], slices, 1)], -1).reshape(-1, 3)
    n = np.concatenate([[[0, 0, 1]], ring, [[0, 0, -1]]]).astype(_F)
    p = (n * _F(radius)).astype(_F)
    last = len(p) - 1
    j = np.arange(slices)
    if wire:
        meridians = [[0] + list(1 + i + slices * np.arange(stacks - 1)) + [last] for i in range(slices)]
        rings = [1 + i * slices + j for i in range(stacks - 1)]
        return _arrays(LINE_STRIP, p, n, meridians) + _arrays(LINE_LOOP, p, n, rings)
    strips = [_interleave(j + 1, np.zeros_like(j))]
    for i in range(stacks - 2):
        off = 1 + i * slices
        strips.append(_interleave(off + j + slices, off + j))
    off = 1 + (stacks - 2) * slices
    strips.append(_interleave(np.full_like(j, last), off + j))
    return _arrays(TRIANGLE_STRIP, p, n, strips)


def _interleave(a, b):
    """a0 b0 a1 b1 ... and the first pair again, closing the strip round the axis."""
    pairs = np.stack([a, b], 1).reshape(-1)
    return np.concatenate([pairs, pairs[:2]])


def cone(base, height, slices, stacks, wire=False):
    """glutSolidCone / glutWireCone: base disk at z = 0, apex at z = ``height``."""
    slices, stacks = int(slices), int(stacks)
    if slices <= 0 or stacks < 1:
        return []
    s, c = _circle(-slices)
    s, c = s[:slices], c[:slices]
    base, height = _F(base), _F(height)
    z_step, r_step = _F(height / _F(stacks)), _F(base / _F(stacks))
    hyp = math.sqrt(float(height) ** 2 + float(base) ** 2)
    cos_n, sin_n = _F(height / hyp), _F(base / hyp)
    p, n = [(0, 0, 0)], [(0, 0, -1)]
    p += [(c[k] * base, s[k] * base, 0) for k in range(slices)]
    n += [(0, 0, -1)] * slices
    z, r = _F(0), base
    for _ in range(stacks + 1):
        p += [(c[k] * r, s[k] * r, z) for k in range(slices)]
        n += [(c[k] * cos_n, s[k] * cos_n, sin_n) for k in range(slices)]
        z, r = _F(z + z_step), _F(r - r_step)
    j = np.arange(slices)
    if wire:
        lines = np.stack([1 + j + slices, 1 + j + (stacks + 1) * slices], 1).reshape(1, -1)
        rings = [1 + (i + 1) * slices + j for i in range(stacks)]
        return _arrays(LINES, p, n, lines) + _arrays(LINE_LOOP, p, n, rings)
    strips = [_interleave(np.zeros_like(j), j + 1)]
    for i in range(stacks):
        off = 1 + (i + 1) * slices
        strips.append(_interleave(off + j, off + j + slices))
    return _arrays(TRIANGLE_STRIP, p, n, strips)


def cylinder(radius, height, slices, stacks, wire=False):
    """glutSolidCylinder / glutWireCylinder (freeglut): z from 0 to ``height``, both ends closed."""
    slices, stacks = int(slices), int(stacks)
    if slices <= 0 or stacks < 1:
        return []
    s, c = _circle(-slices)
    s, c = s[:slices], c[:slices]
    radius = _F(radius)
    z_step = _F(_F(height) / _F(stacks))
    p, n = [(0, 0, 0)], [(0, 0, -1)]
    p += [(c[k] * radius, s[k] * radius, 0) for k in range(slices)]
    n += [(0, 0, -1)] * slices
    z = _F(0)
    for _ in range(stacks + 1):
        p += [(c[k] * radius, s[k] * radius, z) for k in range(slices)]
        n += [(c[k], s[k], 0) for k in range(slices)]
        z = _F(z + z_step)
    z = _F(z - z_step)
    p += [(c[k] * radius, s[k] * radius, z) for k in range(slices)]
    n += [(0, 0, 1)] * slices
    p.append((0, 0, _F(height)))
    n.append((0, 0, 1))
    last = len(p) - 1
    j = np.arange(slices)
    if wire:
        lines = np.stack([1 + j + slices, 1 + j + (stacks + 1) * slices], 1).reshape(1, -1)
        rings = [1 + (i + 1) * slices + j for i in range(stacks + 1)]
        return _arrays(LINES, p, n, lines) + _arrays(LINE_LOOP, p, n, rings)
    strips = [_interleave(np.zeros_like(j), j + 1)]
    for i in range(stacks):
        off = 1 + (i + 1) * slices
        strips.append(_interleave(off + j, off + j + slices))
    off = 1 + (stacks + 2) * slices
    strips.append(_interleave(off + j, np.full_like(j, last)))
    return _arrays(TRIANGLE_STRIP, p, n, strips)


def torus(inner_radius, outer_radius, sides, rings, wire=False):
    """glutSolidTorus / glutWireTorus: about the z axis, tube radius ``inner_radius``."""
    sides, rings = int(sides), int(rings)
    if sides < 2 or rings < 2:
        return []
    spsi, cpsi = _circle(rings)
    sphi, cphi = _circle(-sides)
    r_in, r_out = _F(inner_radius), _F(outer_radius)
    ring_r = (r_out + cphi[None, :sides] * r_in)                      # (1, sides)
    p = np.stack([cpsi[:rings, None] * ring_r, spsi[:rings, None] * ring_r,
                  np.broadcast_to(sphi[None, :sides] * r_in, (rings, sides))], -1).reshape(-1, 3)
    n = np.stack([cpsi[:rings, None] * cphi[None, :sides], spsi[:rings, None] * cphi[None, :sides],
                  np.broadcast_to(sphi[None, :sides], (rings, sides))], -1).reshape(-1, 3)
    grid = np.arange(rings * sides).reshape(rings, sides)
    if wire:
        return _arrays(LINE_LOOP, p, n, list(grid)) + _arrays(LINE_LOOP, p, n, list(grid.T))
    strips = []
    for i in range(sides):
        step = 1 if i < sides - 1 else -i
        strips.append(_interleave(grid[:, i], grid[:, i] + step))
    return _arrays(TRIANGLE_STRIP, p, n, strips)


# --- polyhedra ----------------------------------------------------------------------

_PHI = (1 + math.sqrt(5)) / 2          # the golden ratio
_IPHI = _PHI - 1

# Vertices, faces (counter-clockwise from outside) and face normals, in freeglut's order.
_CUBE = (
    [(.5, .5, .5), (-.5, .5, .5), (-.5, -.5, .5), (.5, -.5, .5),
     (.5, -.5, -.5), (.5, .5, -.5), (-.5, .5, -.5), (-.5, -.5, -.5)],
    [(0, 1, 2, 3), (0, 3, 4, 5), (0, 5, 6, 1), (1, 6, 7, 2), (7, 4, 3, 2), (4, 7, 6, 5)],
    [(0, 0, 1), (1, 0, 0), (0, 1, 0), (-1, 0, 0), (0, -1, 0), (0, 0, -1)],
)
_DODECAHEDRON = (
    [(0, _PHI, _IPHI), (-1, 1, 1), (-_IPHI, 0, _PHI), (_IPHI, 0, _PHI), (1, 1, 1),
     (0, _PHI, -_IPHI), (1, 1, -1), (_IPHI, 0, -_PHI), (-_IPHI, 0, -_PHI), (-1, 1, -1),
     (0, -_PHI, _IPHI), (1, -1, 1), (-1, -1, 1), (0, -_PHI, -_IPHI), (-1, -1, -1),
     (1, -1, -1), (_PHI, -_IPHI, 0), (_PHI, _IPHI, 0), (-_PHI, _IPHI, 0), (-_PHI, -_IPHI, 0)],
    [(0, 1, 2, 3, 4), (5, 6, 7, 8, 9), (10, 11, 3, 2, 12), (13, 14, 8, 7, 15),
     (3, 11, 16, 17, 4), (2, 1, 18, 19, 12), (7, 6, 17, 16, 15), (8, 14, 19, 18, 9),
     (17, 6, 5, 0, 4), (16, 11, 10, 13, 15), (18, 1, 0, 5, 9), (19, 14, 13, 10, 12)],
    None,
)
_ICOSAHEDRON = (
    [(1, 0, 0)]
    + [(1 / math.sqrt(5), 2 / math.sqrt(5) * math.cos(2 * math.pi * k / 5),
        2 / math.sqrt(5) * math.sin(2 * math.pi * k / 5)) for k in range(5)]
    + [(-1 / math.sqrt(5), -2 / math.sqrt(5) * math.cos(2 * math.pi * k / 5),
        2 / math.sqrt(5) * math.sin(2 * math.pi * k / 5)) for k in range(5)]
    + [(-1, 0, 0)],
    [(0, 1, 2), (0, 2, 3), (0, 3, 4), (0, 4, 5), (0, 5, 1), (1, 8, 2), (2, 7, 3), (3, 6, 4),
     (4, 10, 5), (5, 9, 1), (1, 9, 8), (2, 8, 7), (3, 7, 6), (4, 6, 10), (5, 10, 9),
     (11, 9, 10), (11, 8, 9), (11, 7, 8), (11, 6, 7), (11, 10, 6)],
    None,
)
_OCTAHEDRON = (
    [(1, 0, 0), (0, 1, 0), (0, 0, 1), (-1, 0, 0), (0, -1, 0), (0, 0, -1)],
    [(0, 1, 2), (0, 5, 1), (0, 2, 4), (0, 4, 5), (3, 2, 1), (3, 1, 5), (3, 4, 2), (3, 5, 4)],
    None,
)
_R2 = math.sqrt(0.5)
_RHOMBIC_DODECAHEDRON = (
    [(0, 0, 1), (_R2, 0, .5), (0, _R2, .5), (-_R2, 0, .5), (0, -_R2, .5), (_R2, _R2, 0), (-_R2, _R2, 0),
     (-_R2, -_R2, 0), (_R2, -_R2, 0), (_R2, 0, -.5), (0, _R2, -.5), (-_R2, 0, -.5), (0, -_R2, -.5), (0, 0, -1)],
    [(0, 1, 5, 2), (0, 2, 6, 3), (0, 3, 7, 4), (0, 4, 8, 1), (5, 10, 6, 2), (6, 11, 7, 3), (7, 12, 8, 4),
     (8, 9, 5, 1), (5, 9, 13, 10), (6, 10, 13, 11), (7, 11, 13, 12), (8, 12, 13, 9)],
    None,
)
_TETRAHEDRON = (
    [(1, 0, 0), (-1 / 3, 2 * math.sqrt(2) / 3, 0), (-1 / 3, -math.sqrt(2) / 3, math.sqrt(6) / 3),
     (-1 / 3, -math.sqrt(2) / 3, -math.sqrt(6) / 3)],
    [(1, 3, 2), (0, 2, 3), (0, 3, 1), (0, 1, 2)],
    None,
)
# how freeglut splits a face into triangles (quads along the first diagonal)
_SPLITS = {4: (0, 1, 2, 0, 2, 3), 5: (0, 1, 2, 0, 2, 4, 4, 2, 3)}


def _face_normals(vertices, faces):
    """Unit normals of planar faces, wound counter-clockwise from outside."""
    v = np.asarray(vertices, np.float64)
    n = np.array([np.cross(v[f[1]] - v[f[0]], v[f[2]] - v[f[0]]) for f in faces])
    return n / np.linalg.norm(n, axis=1, keepdims=True)


def _polyhedron(solid, scale=1.0, wire=False):
    vertices, faces, normals = solid
    normals = _face_normals(vertices, faces) if normals is None else np.asarray(normals, np.float64)
    v = np.asarray(vertices, np.float64)
    corners = len(faces[0])
    p = (v[np.concatenate(faces)] * scale).astype(_F)        # each face its own vertices
    n = np.repeat(normals, corners, axis=0).astype(_F)
    if wire:
        return [Primitive(LINE_LOOP, p[k:k + corners], n[k:k + corners]) for k in range(0, len(p), corners)]
    if corners == 3:
        return [Primitive(TRIANGLES, p, n)]
    split = np.asarray(_SPLITS[corners])
    elements = (np.arange(len(faces))[:, None] * corners + split).reshape(-1)
    return [Primitive(TRIANGLES, p, n, elements=elements.astype(np.int32))]


def cube(size=1.0, wire=False):
    """glutSolidCube / glutWireCube: edge ``size`` about the origin."""
    return _polyhedron(_CUBE, _F(size), wire)


def dodecahedron(wire=False):
    """glutSolidDodecahedron: corners at (+-1, +-1, +-1) and the golden-ratio cyclic points."""
    return _polyhedron(_DODECAHEDRON, 1.0, wire)


def icosahedron(wire=False):
    """glutSolidIcosahedron: unit circumradius, corners on the x axis."""
    return _polyhedron(_ICOSAHEDRON, 1.0, wire)


def octahedron(wire=False):
    """glutSolidOctahedron: corners on the axes at distance 1."""
    return _polyhedron(_OCTAHEDRON, 1.0, wire)


def rhombic_dodecahedron(wire=False):
    """glutSolidRhombicDodecahedron (freeglut): unit circumradius along z."""
    return _polyhedron(_RHOMBIC_DODECAHEDRON, 1.0, wire)


def tetrahedron(wire=False):
    """glutSolidTetrahedron: unit circumradius, a corner on +x."""
    return _polyhedron(_TETRAHEDRON, 1.0, wire)


def sierpinski_sponge(levels, offset=(0.0, 0.0, 0.0), scale=1.0, wire=False):
    """glutSolidSierpinskiSponge (freeglut): ``4 ** levels`` tetrahedra, each ``1 / 2 ** levels``
    the size of the whole, in freeglut's recursion order."""
    levels = int(levels)
    if levels < 0:
        return []
    v = np.asarray(_TETRAHEDRON[0], np.float64)
    centres, s = [np.asarray(offset, np.float64)], float(scale)
    for _ in range(levels):
        s /= 2.0
        centres = [c + s * v[k] for c in centres for k in range(4)]
    # each parent's four corners are consecutive: the order of freeglut's depth-first recursion
    order = range(len(centres))
    one = _polyhedron(_TETRAHEDRON, 1.0, wire=False)[0]
    p = np.concatenate([(centres[k] + s * one.positions.astype(np.float64)) for k in order]).astype(_F)
    n = np.tile(one.normals, (len(order), 1))
    if wire:
        return [Primitive(LINE_LOOP, p[k:k + 3], n[k:k + 3]) for k in range(0, len(p), 3)]
    return [Primitive(TRIANGLES, p, n)]


# --- the teapot ---------------------------------------------------------------------

def _bernstein(n):
    """Cubic Bernstein basis and its derivative at ``n`` evenly spaced parameters in [0, 1]."""
    x = (np.arange(n, dtype=_F) / _F(n - 1)).astype(_F)
    ix = _F(1) - x
    b = np.stack([ix * ix * ix, 3 * x * ix * ix, 3 * x * x * ix, x * x * x], -1).astype(_F)
    db = np.stack([-3 * ix * ix, 3 * ix * ix - 6 * x * ix, 6 * x * ix - 3 * x * x, 3 * x * x], -1).astype(_F)
    return b, db


def _teaset_patches(control_points, patches, scale, z_centre, n, repeat=True, fixes=()):
    """Positions and normals ``(P, n, n, 3)`` of every patch of a tea-set piece, in
    freeglut's order: each input patch, then (``repeat``) its copies turned a quarter,
    half and three quarters round y (the first six) or mirrored across z = 0 (the rest).
    ``fixes`` maps a patch to the y direction (+-1) of its first row's normals, which
    meet at a point where the derivatives vanish."""
    cp = np.asarray(control_points, _F)
    half = _F(scale) / _F(2)
    # freeglut folds its old glRotate(270, x), glScale and glTranslate into the control points
    cp = np.stack([cp[:, 0] * half, (cp[:, 2] - _F(z_centre)) * half, -cp[:, 1] * half], -1).astype(_F)
    b, db = _bernstein(n)
    fixes = dict(fixes)
    pos, nrm = [], []
    for k, patch in enumerate(patches):
        q = cp[list(patch)].reshape(4, 4, 3).astype(np.float64)
        p = np.einsum("ui,vj,ijk->uvk", b, b, q)
        d_dv = np.einsum("ui,vj,ijk->uvk", b, db, q)
        d_du = np.einsum("ui,vj,ijk->uvk", db, b, q)
        nn = np.cross(d_dv, d_du)
        with np.errstate(invalid="ignore", divide="ignore"):
            nn = nn / np.linalg.norm(nn, axis=-1, keepdims=True)
        if k in fixes:
            nn[0] = (0.0, fixes[k], 0.0)
        p, nn = p.astype(_F), nn.astype(_F)
        if not repeat:
            copies = [(p, nn)]
        elif k < teapot_data.ROTATED_PATCHES:
            copies = [(p, nn)] + [(_rotate_y(p, q_), _rotate_y(nn, q_)) for q_ in (1, 2, 3)]
        else:
            flip = np.array([1, 1, -1], _F)
            copies = [(p, nn), (p[::-1] * flip, nn[::-1] * flip)]
        for cp_, cn_ in copies:
            pos.append(cp_)
            nrm.append(cn_)
    return np.stack(pos), np.stack(nrm)


def _rotate_y(a, quarter_turns):
    x, y, z = a[..., 0], a[..., 1], a[..., 2]
    if quarter_turns == 1:
        return np.stack([z, y, -x], -1)
    if quarter_turns == 2:
        return np.stack([-x, y, -z], -1)
    return np.stack([-z, y, x], -1)


def _teaset(pos, nrm, wire):
    """The primitives freeglut draws for sampled patches: line strips along u then along v
    (wire), or two triangles per grid square with (u, v) texture coordinates (solid)."""
    count, n = pos.shape[:2]
    p, nn = pos.reshape(-1, 3), nrm.reshape(-1, 3)
    grid = np.arange(count * n * n, dtype=np.int32).reshape(count, n, n)    # patch, u row, v column
    if wire:
        along_u = [grid[k, :, c] for k in range(count) for c in range(n)]
        along_v = [grid[k, r, :] for k in range(count) for r in range(n)]
        return _arrays(LINE_STRIP, p, nn, along_u + along_v)
    t = np.arange(n, dtype=_F) / _F(n - 1)
    tex = np.tile(np.stack(np.meshgrid(t, t, indexing="ij"), -1).reshape(-1, 2), (count, 1))
    a = grid[:, :-1, :-1]
    b, c, d = a + n, a + n + 1, a + 1
    elements = np.stack([a, b, c, a, c, d], -1).reshape(-1)
    return [Primitive(TRIANGLES, p, nn, tex.astype(_F), elements.astype(np.int32))]


def _subdivisions(wire, subdivisions):
    return subdivisions or (TEAPOT_WIRE_SUBDIVISIONS if wire else TEAPOT_SOLID_SUBDIVISIONS)


def teapot(size=1.0, wire=False, subdivisions=None):
    """glutSolidTeapot / glutWireTeapot: the Utah teapot, y up, spout towards +x, about
    ``2 * size`` across; each Bezier patch sampled on a ``subdivisions`` square grid.
    Its triangles wind clockwise seen from outside, as freeglut's (and GLUT's) do."""
    fixes = {teapot_data.LID_TOP_PATCH: 1.0, teapot_data.BOTTOM_PATCH: -1.0}
    pos, nrm = _teaset_patches(teapot_data.CONTROL_POINTS, teapot_data.PATCHES, size, teapot_data.Z_CENTRE,
                               _subdivisions(wire, subdivisions), fixes=fixes)
    return _teaset(pos, nrm, wire)


def teacup(size=1.0, wire=False, subdivisions=None):
    """glutSolidTeacup / glutWireTeacup (freeglut): a cup to go with :func:`teapot`."""
    pos, nrm = _teaset_patches(teapot_data.TEACUP_CONTROL_POINTS, teapot_data.TEACUP_PATCHES,
                               _F(size) / _F(2.5), teapot_data.TEACUP_Z_CENTRE, _subdivisions(wire, subdivisions))
    return _teaset(pos, nrm, wire)


def teaspoon(size=1.0, wire=False, subdivisions=None):
    """glutSolidTeaspoon / glutWireTeaspoon (freeglut): its patches drawn as they are."""
    pos, nrm = _teaset_patches(teapot_data.TEASPOON_CONTROL_POINTS, teapot_data.TEASPOON_PATCHES,
                               _F(size) / _F(2.5), teapot_data.TEASPOON_Z_CENTRE, _subdivisions(wire, subdivisions),
                               repeat=False)
    return _teaset(pos, nrm, wire)
