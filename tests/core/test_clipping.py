"""softgl.core.clipping.clip_triangles against the geometry of GL 2.1 section 2.12: a
triangle that crosses one plane becomes the polygon of its inside part, its new vertices
where the edges meet the plane in clip coordinates (t from the plane distances) and its
varyings interpolated by the same t; a triangle wholly outside is dropped, one wholly
inside passes unchanged."""
import numpy as np
import pytest

from softgl.core import clipping

NO_PLANES = np.zeros((0, 4))


def _clip(p_clip, var, tris=((0, 1, 2),), planes=NO_PLANES, p_eye=None):
    """clip_triangles on vertices ``p_clip (N, 4)`` with varyings ``var (N, K)``, drawn to
    the view volume itself (no guard band), as the pipeline calls it."""
    p_clip = np.asarray(p_clip, np.float64)
    p_eye = p_clip.copy() if p_eye is None else np.asarray(p_eye, np.float64)
    tris = np.asarray(tris, np.int32)
    prov = tris[:, 2].copy()
    eflags = np.full(len(tris), 7, np.uint8)
    return clipping.clip_triangles(p_clip, p_eye, np.asarray(var, np.float64), tris, prov, eflags,
                                   np.asarray(planes, np.float64), clipping.NO_GUARD_BAND)


def _signed_area(p, tri):
    """Twice the signed area of a triangle in normalised device x, y."""
    a, b, c = (p[k, :2] / p[k, 3] for k in tri)
    return float((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]))


def _polygon(p, var, tris):
    """The distinct vertices (clip position and varyings) of the output triangles."""
    rows = {tuple(np.round(np.concatenate([p[k], var[k]]), 6)) for t in tris for k in t}
    return sorted(rows)


def test_a_triangle_crossing_the_right_plane_becomes_its_inside_quadrilateral():
    """Vertex B is outside x <= w; the edges A-B and C-B meet x = w at t = 1/3 from their
    inside ends (t = d_in / (d_in - d_out), d = w - x), in homogeneous coordinates: B has
    w = 2, so the cut point of A-B is (4/3, 0, 0, 4/3), which NDC's straight line from
    (0, 0) to (2, 0) would put at its midpoint, t = 1/2."""
    p = [[0, 0, 0, 1], [4, 0, 0, 2], [0, 1, 0, 1]]           # A, B (x/w = 2), C
    var = [[0.0, 10.0], [3.0, 40.0], [6.0, 70.0]]
    p2, var2, tris, prov, eflags = _clip(p, var)
    # A-B: d_A = 1, d_B = 2 - 4 = -2, t = 1/3 from A
    ab = np.array([4 / 3, 0, 0, 4 / 3]), np.array([1.0, 20.0])
    # B-C: d_B = -2, d_C = 1, t = 1/3 from C towards B
    bc = np.array([4 / 3, 2 / 3, 0, 4 / 3]), np.array([5.0, 60.0])
    expected = sorted({tuple(np.round(np.concatenate(v), 6)) for v in
                       [(np.array(p[0], float), np.array(var[0])), ab, bc,
                        (np.array(p[2], float), np.array(var[2]))]})
    assert _polygon(p2, var2, tris) == expected
    assert len(tris) == 2                                     # the quadrilateral as a fan of two
    # the two triangles keep the facing and the provoking vertex, and cover the inside part:
    # the area in NDC of A, the two cut points (x/w = 1) and C
    assert all(_signed_area(p2, t) > 0 for t in tris)
    assert list(prov) == [2, 2]
    ndc = np.array([[0, 0], [1, 0], [1, 0.5], [0, 1]])
    inside = 0.5 * abs(sum(ndc[k, 0] * ndc[k - 1, 1] - ndc[k - 1, 0] * ndc[k, 1] for k in range(4)))
    assert sum(_signed_area(p2, t) for t in tris) / 2 == pytest.approx(inside, abs=1e-6)
    # every vertex is inside the view volume
    assert (p2[np.unique(tris)][:, 0] <= p2[np.unique(tris)][:, 3] + 1e-6).all()


def test_a_triangle_crossing_the_near_plane_loses_its_tip():
    """C is in front of the near plane (z < -w): the polygon is A, B and the two points
    where B-C and C-A meet z = -w, the varyings interpolated by t = d_in / (d_in - d_out)
    with d = w + z, and A and B as they were."""
    p = [[-0.5, -0.5, 0.0, 1.0], [0.5, -0.5, 0.0, 1.0], [0.0, 0.5, -3.0, 1.0]]
    var = [[1.0], [2.0], [5.0]]
    p2, var2, tris, _, _ = _clip(p, var)
    # d = w + z: A 1, B 1, C -2: t = 1/3 along A-C and B-C
    t = 1 / 3
    cut_a = np.array(p[0]) + t * (np.array(p[2]) - np.array(p[0]))
    cut_b = np.array(p[1]) + t * (np.array(p[2]) - np.array(p[1]))
    got = _polygon(p2, var2, tris)
    want = sorted(tuple(np.round(np.concatenate([q, [v]]), 6)) for q, v in
                  [(np.array(p[0]), 1.0), (np.array(p[1]), 2.0), (cut_a, 1 + t * 4), (cut_b, 2 + t * 3)])
    assert got == want
    assert np.allclose([p2[k, 2] for k in np.unique(tris) if k >= 3], -1.0)   # on z = -w


def test_a_user_plane_cuts_in_eye_space():
    """glClipPlane's plane (1, 0, 0, -0.25) keeps x_eye >= 0.25: the triangle (0,0) (1,0)
    (0,1) in eye space keeps the part right of x = 0.25, cut at t = 1/4 along both edges
    from the left vertices."""
    p = np.array([[0, 0, 0, 1], [1, 0, 0, 1], [0, 1, 0, 1]], np.float64)
    var = [[0.0], [4.0], [8.0]]
    p2, var2, tris, _, _ = _clip(p, var, planes=[[1, 0, 0, -0.25]], p_eye=p)
    got = _polygon(p2, var2, tris)
    want = sorted(tuple(np.round(np.concatenate([q, [v]]), 6)) for q, v in
                  [(np.array([0.25, 0, 0, 1]), 1.0), (np.array([1.0, 0, 0, 1]), 4.0),
                   (np.array([0.25, 0.75, 0, 1]), 0.25 * 4 + 0.75 * 8)])
    assert got == want and len(tris) == 1


def test_a_triangle_wholly_outside_is_dropped():
    p = [[2, 0, 0, 1], [3, 0, 0, 1], [2, 1, 0, 1],          # right of x = w
         [0, 0, 2, 1], [1, 0, 2, 1], [0, 1, 2, 1]]          # beyond the far plane
    var = np.arange(6.0)[:, None]
    p2, var2, tris, prov, eflags = _clip(p, var, tris=[(0, 1, 2), (3, 4, 5)])
    assert len(tris) == len(prov) == len(eflags) == 0


def test_a_triangle_wholly_inside_is_unchanged():
    p = np.array([[-0.5, -0.5, 0.2, 1], [0.5, -0.5, -0.3, 1], [0, 0.9, 0.9, 1]], np.float64)
    var = np.array([[1.0, 2.0], [3.0, 4.0], [5.0, 6.0]])
    p2, var2, tris, prov, eflags = _clip(p, var)
    assert np.array_equal(p2, p) and np.array_equal(var2, var)
    assert tris.tolist() == [[0, 1, 2]] and prov.tolist() == [2] and eflags.tolist() == [7]


def test_only_the_outside_triangle_of_two_changes():
    """Submission order holds: the triangle inside comes out first and as it was, then the
    pieces of the cut one; the vertices clipping makes are appended after the input's."""
    p = [[-0.5, -0.5, 0, 1], [0.5, -0.5, 0, 1], [0, 0.5, 0, 1], [3, 0, 0, 1]]
    var = np.arange(4.0)[:, None]
    p2, var2, tris, prov, eflags = _clip(p, var, tris=[(0, 1, 2), (1, 3, 2)])
    assert tris[0].tolist() == [0, 1, 2]
    assert len(p2) > 4 and np.array_equal(p2[:4], np.asarray(p, float))
    assert (tris[1:] != 3).all()                              # the outside vertex is gone
