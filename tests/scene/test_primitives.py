"""The scene API's primitives: y up as documented, triangles counter-clockwise seen from
outside (positive signed volume) and unit normals pointing out."""
import numpy as np
import pytest

from softgl.scene import Mesh
from softgl.shapes import signed_volume

CLOSED = {
    "sphere": lambda: Mesh.sphere(1.0, 24, 12),
    "cube": lambda: Mesh.cube(1.0),
    "torus": lambda: Mesh.torus(0.25, 1.0, 12, 24),
    "cylinder": lambda: Mesh.cylinder(0.5, 1.0, 24),
    "teapot": lambda: Mesh.teapot(1.0),
}


def _faces(mesh):
    """Triangles and their normals, slivers dropped: freeglut's teapot closes its lid knob
    and its bottom with rows of near-degenerate triangles (a hundredth of the median area)
    whose direction is rounding."""
    a, b, c = (mesh.positions[mesh.indices[:, k]] for k in range(3))
    n = np.cross(b - a, c - a)
    area = np.linalg.norm(n, axis=1)
    keep = area > 0.01 * np.median(area)
    return mesh.indices[keep], n[keep]


@pytest.mark.parametrize("name", list(CLOSED))
def test_closed_primitives_enclose_a_positive_volume(name):
    mesh = CLOSED[name]()
    assert signed_volume(mesh.positions, mesh.indices) > 0


@pytest.mark.parametrize("name", list(CLOSED))
def test_vertex_normals_agree_with_the_winding(name):
    """Each vertex normal points to the front of the triangles that use it."""
    mesh = CLOSED[name]()
    tris, face_n = _faces(mesh)
    for k in range(3):
        agree = np.einsum("ij,ij->i", face_n, mesh.normals[tris[:, k]])
        assert (agree > 0).mean() > 0.99, f"{name}: {(agree <= 0).sum()} of {len(agree)} disagree"


@pytest.mark.parametrize("name", ["sphere", "cube", "cylinder"])
def test_convex_primitives_have_outward_normals(name):
    mesh = CLOSED[name]()
    out = np.einsum("ij,ij->i", mesh.normals, mesh.positions - mesh.positions.mean(0))
    assert (out > 0).all()


def test_torus_normals_point_away_from_the_tube_centre():
    mesh = Mesh.torus(0.25, 1.0, 12, 24)
    p = mesh.positions
    ring = p * [1, 0, 1]
    centre = ring / np.linalg.norm(ring, axis=1, keepdims=True)
    assert (np.einsum("ij,ij->i", mesh.normals, p - centre) > 0).all()
    assert np.allclose(np.abs(p[:, 1]).max(), 0.25)          # about the y axis


def test_teapot_normals_point_out_where_the_body_is_convex():
    mesh = Mesh.teapot(1.0)
    p, n = mesh.positions, mesh.normals
    radius = np.hypot(p[:, 0], p[:, 2])
    body = (radius > 0.7) & (np.abs(p[:, 2]) > 0.35) & (np.abs(p[:, 1]) < 0.35)   # the pot's side, below the rim
    assert body.sum() > 100
    assert (np.einsum("ij,ij->i", n[body], p[body] * [1, 0, 1]) > 0).all()


def test_primitives_are_y_up():
    assert np.allclose(Mesh.sphere(1.0).bounds[:, 1], [-1, 1])
    assert np.allclose(Mesh.cylinder(0.5, 2.0).bounds[:, 1], [-1, 1])
    plane = Mesh.plane(2.0)
    assert np.allclose(plane.normals, [0, 1, 0])
    _, face_n = _faces(plane)
    assert (face_n[:, 1] > 0).all()
    lo, hi = Mesh.teapot(1.0).bounds
    assert hi[1] - lo[1] < hi[0] - lo[0]                       # wider (spout to handle) than tall
