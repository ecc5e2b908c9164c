"""softgl.core.rasterizer.rasterize_triangles on a Framebuffer, against the coverage rule it
documents: a pixel is covered when its centre (x + 0.5, y + 0.5) is inside the triangle,
and a centre exactly on an edge belongs to the triangle when that edge is a left edge or a
bottom edge (window y up), so triangles sharing an edge cover every pixel on it once.
Coverage is counted with the stencil buffer: GL_INCR on every fragment, stencil test
GL_ALWAYS."""
import numpy as np
import pytest

from softgl.core import framebuffer, rasterizer, state, varyings
from softgl.core.texture import pack_units

W, H = 40, 32
NO_TEXTURES = pack_units([])[:4]


def _counts(xy, tris, width=W, height=H):
    """Fragments per pixel (H, W) of triangles ``tris`` over window positions ``xy``."""
    fb = framebuffer.Framebuffer(width, height)
    xy = np.asarray(xy, np.float64)
    win = np.zeros((len(xy), 4))
    win[:, :2], win[:, 2], win[:, 3] = xy, 0.5, 1.0
    var = np.zeros((len(xy), varyings.varying_width(False, 0)[0]))
    var[:, varyings.V_FRONT:varyings.V_FRONT + 4] = 1.0
    tris = np.asarray(tris, np.int32).reshape(-1, 3)
    raster = state.RasterState(clip_rect=(0, 0, width, height), stencil_test=True, stencil_func=state.ALWAYS,
                               stencil_ops=(state.SO_KEEP, state.SO_KEEP, state.SO_INCR))
    ist, fst = raster.pack()
    rasterizer.rasterize_triangles(fb, win, var, tris, tris[:, 2].copy(), ist, fst, NO_TEXTURES)
    return fb.stencil.astype(int)


def _centres(width=W, height=H):
    y, x = np.mgrid[0:height, 0:width]
    return x + 0.5, y + 0.5


def _rectangle(x0, y0, x1, y1):
    return [(x0, y0), (x1, y0), (x1, y1), (x0, y1)], [(0, 1, 2), (0, 2, 3)]


def test_a_triangulated_plane_covers_every_pixel_exactly_once():
    """A jittered grid of 8 x 6 cells over more than the window, each cell cut along a
    random diagonal, triangles in random winding; grid points on the 1/256-pixel grid, some
    of them exactly on pixel centres, so that edges pass through centres."""
    rng = np.random.default_rng(11)
    nx, ny = 8, 6
    gx, gy = np.meshgrid(np.linspace(-1.0, W + 1.0, nx + 1), np.linspace(-1.0, H + 1.0, ny + 1))
    jitter = rng.uniform(-1.5, 1.5, gx.shape + (2,))
    jitter[0], jitter[-1], jitter[:, 0], jitter[:, -1] = 0, 0, 0, 0
    xy = np.stack([gx, gy], -1) + jitter
    xy = np.round(xy * 256) / 256
    centre = rng.random(gx.shape) < 0.3                         # these on a pixel centre
    xy[centre] = np.floor(xy[centre]) + 0.5
    xy = xy.reshape(-1, 2)
    tris = []
    for j in range(ny):
        for i in range(nx):
            a, b = j * (nx + 1) + i, j * (nx + 1) + i + 1
            c, d = a + nx + 1, b + nx + 1
            pair = [(a, b, d), (a, d, c)] if rng.random() < 0.5 else [(a, b, c), (b, d, c)]
            for t in pair:
                tris.append(t if rng.random() < 0.5 else t[::-1])
    counts = _counts(xy, tris)
    assert counts.min() == counts.max() == 1, f"{(counts == 0).sum()} pixels uncovered, {(counts > 1).sum()} twice"


def test_a_fan_around_a_pixel_centre_covers_it_once():
    """Twelve triangles meeting at a vertex exactly on a pixel centre, and their edges
    running through other centres: each pixel of the fan is covered once."""
    cx, cy = 20.5, 16.5
    ring = [(cx + 10 * np.cos(a), cy + 10 * np.sin(a)) for a in np.linspace(0, 2 * np.pi, 13)[:-1]]
    ring[0], ring[3], ring[6], ring[9] = (30.5, 16.5), (20.5, 26.5), (10.5, 16.5), (20.5, 6.5)
    xy = [(cx, cy)] + [(round(x * 256) / 256, round(y * 256) / 256) for x, y in ring]
    tris = [(0, 1 + k, 1 + (k + 1) % 12) for k in range(12)]
    counts = _counts(xy, tris)
    assert counts.max() == 1
    assert counts[16, 20] == 1 and counts[16, 25] == 1 and counts[21, 20] == 1


def test_a_centre_on_a_left_or_bottom_edge_is_covered_and_on_a_right_or_top_edge_not():
    """The rectangle x 2.5 .. 6.5, y 1.5 .. 4.5 has every edge on pixel centres: the left
    column (centre x 2.5) and bottom row (y 1.5) are in, the right (6.5) and top (4.5) out."""
    counts = _counts(*_rectangle(2.5, 1.5, 6.5, 4.5))
    want = np.zeros((H, W), int)
    want[1:4, 2:6] = 1
    assert np.array_equal(counts, want)


def test_a_centre_on_a_diagonal_belongs_to_the_triangle_right_of_it():
    """The diagonal (0.5, 0.5) - (8.5, 8.5) through nine pixel centres: for the lower-right
    triangle it is a left edge (the triangle lies to its right), for the upper-left one a
    right edge, so its centres are the lower-right triangle's; together they cover each
    pixel of the square once."""
    xy = [(0.5, 0.5), (8.5, 0.5), (8.5, 8.5), (0.5, 8.5)]
    lower_right, upper_left = _counts(xy, [(0, 1, 2)]), _counts(xy, [(0, 2, 3)])
    for k in range(8):
        assert lower_right[k, k] == 1 and upper_left[k, k] == 0, k
    x, y = _centres()
    inside = (x >= 0.5) & (x < 8.5) & (y >= 0.5) & (y < 8.5)
    assert np.array_equal(lower_right + upper_left, inside.astype(int))
    assert np.array_equal(lower_right, (inside & (x >= y)).astype(int))


@pytest.mark.parametrize("seed", range(4))
def test_an_axis_aligned_rectangle_covers_exactly_its_pixels(seed):
    """Random rectangles on the 1/256-pixel grid, a third of their sides on pixel centres:
    covered are the pixels whose centre c has x0 <= c_x < x1 and y0 <= c_y < y1."""
    rng = np.random.default_rng(seed)
    x, y = _centres()
    for _ in range(6):
        x0, x1 = np.sort(np.round(rng.uniform(-3, W + 3, 2) * 256) / 256)
        y0, y1 = np.sort(np.round(rng.uniform(-3, H + 3, 2) * 256) / 256)
        x0, y1 = (np.floor(x0) + 0.5 if rng.random() < 0.33 else x0), (np.floor(y1) + 0.5 if rng.random() < 0.33 else y1)
        want = ((x >= x0) & (x < x1) & (y >= y0) & (y < y1)).astype(int)
        counts = _counts(*_rectangle(x0, y0, x1, y1))
        assert np.array_equal(counts, want), (x0, y0, x1, y1)


def test_both_windings_cover_the_same_pixels():
    xy = [(3.2, 2.7), (30.1, 5.5), (12.5, 28.25)]
    assert np.array_equal(_counts(xy, [(0, 1, 2)]), _counts(xy, [(0, 2, 1)]))
    assert _counts(xy, [(0, 1, 2)]).sum() > 200
