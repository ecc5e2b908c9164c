"""Exact ties against Mesa llvmpipe at vertices that clipping makes and at mip-level boundaries.

Mesa's draw module clips in float32 (draw_pipe_clip.c) and llvmpipe takes the level of detail
from float32 derivatives (lp_bld_sample.c); where a pixel centre falls exactly on a texel edge
beside a clipped vertex, or rho^2 falls exactly on an odd power of two (lambda n + 0.5), the
last bit decides. These programs put such ties on purpose and compare with ``min_share=1.0``:
every pixel must come out as llvmpipe draws it.
"""
import pytest

COLOURS = [(255, 0, 0), (0, 255, 0), (0, 0, 255), (255, 255, 0), (255, 0, 255), (0, 255, 255), (255, 255, 255)]


def _checker(n, cell):
    return bytes(b for y in range(n) for x in range(n)
                 for b in ((255, 255, 255, 255) if ((x // cell) + (y // cell)) % 2 else (40, 40, 200, 255)))


def _mip_chain(gl, size, min_filter):
    """A texture whose every level has its own colour, so the picture shows the level."""
    gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
    level = 0
    while size >= 1:
        gl.glTexImage2D(gl.GL_TEXTURE_2D, level, gl.GL_RGBA, size, size, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                        bytes(COLOURS[level] + (255,)) * (size * size))
        size //= 2
        level += 1
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, min_filter)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glEnable(gl.GL_TEXTURE_2D)


def _pixel_ortho(gl, w, h):
    gl.glMatrixMode(gl.GL_PROJECTION); gl.glLoadIdentity(); gl.glOrtho(0, w, 0, h, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW); gl.glLoadIdentity()


def test_wall_through_the_near_plane_breaks_texel_ties_as_mesa(compare):
    """A wall from behind the eye to far away: the near plane cuts it, and at z = -16 a
    column of pixel centres falls exactly on a texel edge (s = 4.5 of a 16-texel checker).
    softgl's float64 clipper with a guard band put those 12 pixels on the other texel."""
    def draw(gl):
        gl.glClearColor(0, 0, 0, 1); gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glMatrixMode(gl.GL_PROJECTION); gl.glLoadIdentity(); gl.glFrustum(-0.5, 0.5, -0.375, 0.375, 1, 50)
        gl.glMatrixMode(gl.GL_MODELVIEW); gl.glLoadIdentity()
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 16, 16, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, _checker(16, 8))
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
        gl.glBegin(gl.GL_QUADS)
        for s, t, x, y, z in ((0, 0, -1, -1, 2), (8, 0, -1, -1, -30), (8, 1, -1, 1, -30), (0, 1, -1, 1, 2)):
            gl.glTexCoord2f(s, t); gl.glVertex3f(x, y, z)
        gl.glEnd()
    compare(draw, 200, 150, min_share=1.0)


@pytest.mark.parametrize("min_filter", ["GL_NEAREST_MIPMAP_NEAREST", "GL_LINEAR_MIPMAP_NEAREST"])
def test_lambda_exactly_half_picks_mesas_level(compare, min_filter):
    """Three bands of a texture running at 45 degrees: rho^2 = 2, 8 and 32 exactly (lambda
    0.5, 1.5, 2.5), where the float32 rounding of the derivatives picks one level or the
    next; float64 derivatives picked the lower level in 169 pixels."""
    def draw(gl):
        gl.glClearColor(0, 0, 0, 1); gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        _pixel_ortho(gl, 96, 96)
        _mip_chain(gl, 64, getattr(gl, min_filter))
        for band, k in enumerate((1, 2, 4)):
            y0, y1 = 32 * band, 32 * band + 32
            gl.glBegin(gl.GL_QUADS)
            for x, y in ((0, y0), (96, y0), (96, y1), (0, y1)):
                gl.glTexCoord2f(k * (x + y) / 64.0, k * (y - x) / 64.0); gl.glVertex2f(x, y)
            gl.glEnd()
    compare(draw, 96, 96, min_share=1.0)


def test_clipped_quad_splits_along_v1_v3_as_mesas_pipeline(compare):
    """A quad turned 45 degrees past the window's edges (rho^2 = 2 exactly): a draw that needs
    clipping goes through Mesa's draw pipeline, which splits quads along v1-v3; split along
    v0-v2, the pieces' planes put 1.4% of the pixels on the other level. The modelview is
    loaded as float32 numbers so both sides start from the same matrix."""
    def draw(gl):
        gl.glClearColor(0, 0, 0, 1); gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        _pixel_ortho(gl, 96, 96)
        gl.glLoadMatrixf([0.5, 0.5, 0, 0, -0.5, 0.5, 0, 0, 0, 0, 1, 0, 48, 48, 0, 1])
        _mip_chain(gl, 64, gl.GL_NEAREST_MIPMAP_NEAREST)
        gl.glBegin(gl.GL_QUADS)
        for x, y in ((-64, -64), (64, -64), (64, 64), (-64, 64)):
            gl.glTexCoord2f(x / 64.0, y / 64.0); gl.glVertex2f(x, y)
        gl.glEnd()
    compare(draw, 96, 96, min_share=1.0)


@pytest.mark.parametrize("min_filter", ["GL_NEAREST_MIPMAP_LINEAR", "GL_LINEAR_MIPMAP_LINEAR"])
def test_mipmap_blend_of_a_slanted_floor(compare, min_filter):
    """A floor receding in perspective and turned about y: lambda crosses every integer along
    curves, and the blend of two levels follows llvmpipe's float32 rho^2 (float64 put 0.04%
    of the pixels 3/255 off)."""
    def draw(gl):
        gl.glClearColor(0, 0, 0, 1); gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glMatrixMode(gl.GL_PROJECTION); gl.glLoadIdentity(); gl.glFrustum(-0.5, 0.5, -0.375, 0.375, 1, 100)
        gl.glMatrixMode(gl.GL_MODELVIEW); gl.glLoadIdentity(); gl.glRotatef(30, 0, 1, 0)
        _mip_chain(gl, 64, getattr(gl, min_filter))
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_LINEAR)
        gl.glBegin(gl.GL_QUADS)
        for s, t, x, z in ((0, 0, -6, -1.2), (6, 0, 6, -1.2), (6, 60, 6, -90), (0, 60, -6, -90)):
            gl.glTexCoord2f(s, t); gl.glVertex3f(x, -1, z)
        gl.glEnd()
    compare(draw, 200, 150, min_share=1.0)
