"""Implementation limits at least Mesa llvmpipe's, and the eight texture units they give
working in the rasterizer (differential against Mesa: 99.5% of pixels within 2/255)."""
import numpy as np
import pytest

from .texture_programs import pattern, checker, make_texture, ortho

LIMITS = ["GL_MAX_TEXTURE_UNITS", "GL_MAX_TEXTURE_SIZE", "GL_MAX_CLIP_PLANES", "GL_MAX_LIGHTS",
          "GL_MAX_TEXTURE_COORDS", "GL_MAX_CUBE_MAP_TEXTURE_SIZE"]
UNITS = 8


def _mesa_limits(mesa):
    out = {}

    def draw(GL):
        for name in LIMITS:
            out[name] = int(GL.glGetIntegerv(getattr(GL, name)))
    mesa.render(draw, 4, 4)
    return out


def test_limits_are_at_least_mesas(mesa):
    from softgl import gl
    theirs = _mesa_limits(mesa)
    gl.create_context(4, 4)
    ours = {name: int(gl.glGetIntegerv(getattr(gl, name))) for name in LIMITS}
    assert gl.glGetError() == gl.GL_NO_ERROR
    low = {name: (ours[name], theirs[name]) for name in LIMITS if ours[name] < theirs[name]}
    assert not low, f"softgl's limits below Mesa's (ours, Mesa's): {low}"
    assert theirs["GL_MAX_TEXTURE_UNITS"] >= UNITS    # the tests below use all of Mesa's units


def test_every_unit_is_accepted_and_the_next_is_not():
    from softgl import gl
    gl.create_context(4, 4)
    n = gl.glGetIntegerv(gl.GL_MAX_TEXTURE_UNITS)
    gl.glActiveTexture(gl.GL_TEXTURE0 + n - 1)
    gl.glClientActiveTexture(gl.GL_TEXTURE0 + n - 1)
    assert gl.glGetError() == gl.GL_NO_ERROR
    assert gl.glGetIntegerv(gl.GL_ACTIVE_TEXTURE) == gl.GL_TEXTURE0 + n - 1
    gl.glActiveTexture(gl.GL_TEXTURE0 + n)
    assert gl.glGetError() == gl.GL_INVALID_ENUM
    gl.glClientActiveTexture(gl.GL_TEXTURE0 + n)
    assert gl.glGetError() == gl.GL_INVALID_ENUM


def _unit_texture(gl, u):
    """Unit u's texture: bright (modulating) on even units, dim (added) on odd ones, each of
    its own size and filter so that a unit reading another's texture shows."""
    if u % 2 == 0:
        img = checker(8 + 4 * u, 2 + u // 2, a=(255, 250, 240, 255), b=(170, 200, 215, 255))
    else:
        img = (pattern(3 + u, 2 + u, seed=u) // 6).astype(np.uint8)
    gl.glActiveTexture(gl.GL_TEXTURE0 + u)
    gl.glEnable(gl.GL_TEXTURE_2D)
    filt = gl.GL_LINEAR if u % 3 == 1 else gl.GL_NEAREST
    make_texture(gl, img, filt, filt)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE if u % 2 == 0 else gl.GL_ADD)
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glLoadIdentity()
    gl.glRotatef(11.0 * u, 0, 0, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)


CORNERS = ((0, 0, 0.05, 0.05), (1, 0, 0.95, 0.05), (1, 1, 0.95, 0.95), (0, 1, 0.05, 0.95))


def _uv(u, s, t):
    return s * (1.0 + 0.25 * u), t * (1.6 - 0.1 * u)


def test_eight_units_at_once_in_immediate_mode(compare):
    def draw(gl):
        ortho(gl)
        gl.glColor3f(0.95, 0.9, 0.85)
        for u in range(UNITS):
            _unit_texture(gl, u)
        gl.glBegin(gl.GL_QUADS)
        for s, t, x, y in CORNERS:
            for u in range(UNITS):
                gl.glMultiTexCoord2f(gl.GL_TEXTURE0 + u, *_uv(u, s, t))
            gl.glVertex2f(x, y)
        gl.glEnd()
    compare(draw)


@pytest.mark.parametrize("unit", range(UNITS))
def test_each_unit_alone_with_arrays(compare, unit):
    """Only ``unit`` enabled, its coordinates from its own array (glClientActiveTexture);
    the other units' arrays hold coordinates that would show if read instead."""
    n = 8
    xy = np.array([(x, y) for y in np.linspace(0.05, 0.95, n) for x in np.linspace(0.05, 0.95, n)], np.float32)
    idx = np.array([[i * n + j, i * n + j + 1, (i + 1) * n + j + 1, (i + 1) * n + j]
                    for i in range(n - 1) for j in range(n - 1)], np.uint32).reshape(-1)

    def draw(gl):
        ortho(gl)
        gl.glColor3f(0.9, 0.8, 0.7)
        _unit_texture(gl, unit)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, xy)
        for u in range(UNITS):
            gl.glClientActiveTexture(gl.GL_TEXTURE0 + u)
            gl.glEnableClientState(gl.GL_TEXTURE_COORD_ARRAY)
            gl.glTexCoordPointer(2, gl.GL_FLOAT, 0, np.ascontiguousarray(xy * (1.0 + 0.5 * u) + 0.1 * u))
        gl.glDrawElements(gl.GL_QUADS, len(idx), gl.GL_UNSIGNED_INT, idx)
    compare(draw)


def test_crossbar_reads_unit_seven_from_unit_zero(compare):
    """ARB_texture_env_crossbar names units up to GL_TEXTURE7."""
    def draw(gl):
        ortho(gl)
        for u in (0, 7):
            _unit_texture(gl, u)
        gl.glActiveTexture(gl.GL_TEXTURE0)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_COMBINE)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_COMBINE_RGB, gl.GL_REPLACE)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_SOURCE0_RGB, gl.GL_TEXTURE7)
        gl.glActiveTexture(gl.GL_TEXTURE7)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
        gl.glBegin(gl.GL_QUADS)
        for s, t, x, y in CORNERS:
            for u in (0, 7):
                gl.glMultiTexCoord2f(gl.GL_TEXTURE0 + u, *_uv(u, s, t))
            gl.glVertex2f(x, y)
        gl.glEnd()
    compare(draw)


def test_texture_of_the_largest_size_is_accepted():
    """A 16384-wide 1D level (Mesa's GL_MAX_TEXTURE_SIZE) is stored; one texel wider is
    GL_INVALID_VALUE."""
    from softgl import gl
    gl.create_context(4, 4)
    n = gl.glGetIntegerv(gl.GL_MAX_TEXTURE_SIZE)
    assert n >= 16384
    gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_RGBA, n, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, None)
    assert gl.glGetError() == gl.GL_NO_ERROR
    assert gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_1D, 0, gl.GL_TEXTURE_WIDTH) == n
    gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_RGBA, n + 1, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, None)
    assert gl.glGetError() == gl.GL_INVALID_VALUE


def test_the_file_policy_follows_the_texture_size_and_keeps_its_pixel_cap():
    """An image file as wide as the largest texture is read; one texel wider is refused, and
    so is a 16384 x 16384 image (past the 64 Mpx cap), all from the header alone."""
    from softgl.core.texture import MAX_TEXTURE_SIZE
    from softgl.io.files import MAX_IMAGE_PIXELS, FileRefused, check_image_size
    from tests.io.test_file_policy import png_header
    assert MAX_TEXTURE_SIZE == 16384 and MAX_IMAGE_PIXELS == 8192 * 8192
    assert check_image_size(png_header(MAX_TEXTURE_SIZE, 4)) == (MAX_TEXTURE_SIZE, 4)
    for w, h in ((MAX_TEXTURE_SIZE + 1, 4), (4, MAX_TEXTURE_SIZE + 1), (MAX_TEXTURE_SIZE, MAX_TEXTURE_SIZE)):
        with pytest.raises(FileRefused):
            check_image_size(png_header(w, h))
