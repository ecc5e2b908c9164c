"""Exact ties against Mesa llvmpipe: pixel centres that fall exactly on a texel edge.

NEAREST picks one side of a texel edge by the last bit of the texture coordinate, so these
programs put pixel centres on texel edges on purpose (quads on the pixel grid, texels an
odd number of half pixels wide, texture matrices rotated by multiples of 90 degrees, a
texture coordinate of 0 at a vertex on a pixel centre under GL_REPEAT). softgl must pick the
texel llvmpipe picks at every pixel: they compare with ``min_share=1.0``.
"""
import numpy as np
import pytest

W, H = 256, 128


def _texels(n, channels):
    out = bytearray()
    for y in range(n):
        for x in range(n):
            v = (37 * x + 91 * y + 17 * ((x * y) % 5)) % 256
            out += bytes((v + 85 * k) % 256 for k in range(channels))
    return bytes(out)


def _nearest(gl):
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)


def _pixel_ortho(gl, w, h):
    gl.glMatrixMode(gl.GL_PROJECTION); gl.glLoadIdentity(); gl.glOrtho(0, w, 0, h, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW); gl.glLoadIdentity()


def _quad(gl, x0, y0, size):
    gl.glBegin(gl.GL_QUADS)
    gl.glTexCoord2f(0, 0); gl.glVertex2f(x0, y0)
    gl.glTexCoord2f(1, 0); gl.glVertex2f(x0 + size, y0)
    gl.glTexCoord2f(1, 1); gl.glVertex2f(x0 + size, y0 + size)
    gl.glTexCoord2f(0, 1); gl.glVertex2f(x0, y0 + size)
    gl.glEnd()


@pytest.mark.parametrize("size", [60, 44])
def test_rotated_texture_matrix_on_luminance_alpha_intensity_rgb(compare, size):
    """Four formats under MODULATE and BLEND, each quad's texture matrix rotated by another
    multiple of 90 degrees about the texture's centre: 8 texels over 60 (or 44) pixels put
    every other texel edge on a row or column of pixel centres."""
    def draw(gl):
        gl.glClearColor(0.1, 0.1, 0.1, 1); gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        _pixel_ortho(gl, W, H)
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.glEnable(gl.GL_BLEND); gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, (0.2, 0.6, 0.9, 0.5))
        formats = [(gl.GL_LUMINANCE, 1), (gl.GL_ALPHA, 1), (gl.GL_INTENSITY, 1), (gl.GL_RGB, 3)]
        names = gl.glGenTextures(len(formats))
        for k, (fmt, channels) in enumerate(formats):
            gl.glBindTexture(gl.GL_TEXTURE_2D, names[k])
            src = gl.GL_LUMINANCE if fmt == gl.GL_INTENSITY else fmt
            gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, fmt, 8, 8, 0, src, gl.GL_UNSIGNED_BYTE, _texels(8, channels))
            _nearest(gl)
            for m, mode in enumerate((gl.GL_MODULATE, gl.GL_BLEND)):
                gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, mode)
                gl.glMatrixMode(gl.GL_TEXTURE); gl.glLoadIdentity()
                gl.glTranslatef(0.5, 0.5, 0); gl.glRotatef(90.0 * (k + m + 1), 0, 0, 1)
                gl.glTranslatef(-0.5, -0.5, 0)
                gl.glMatrixMode(gl.GL_MODELVIEW)
                gl.glColor4f(0.9, 0.7, 0.4, 0.8)
                _quad(gl, 64 * k, 64 * m, size)
    compare(draw, W, H, min_share=1.0)


def test_repeat_wraps_where_a_vertex_sits_a_float32_hair_off_a_pixel_centre(compare):
    """glOrtho(0, 5, 0, 2) on 250x100: x = 4.05 lands on 202.5 in float64 but 202.500015 in
    Mesa's float32, so at pixel column 202 s is a hair below 0 and GL_REPEAT takes the
    texture's last column; the coverage rule still draws the column."""
    def draw(gl):
        gl.glClearColor(0, 0, 0, 1); gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glMatrixMode(gl.GL_PROJECTION); gl.glLoadIdentity(); gl.glOrtho(0, 5, 0, 2, -1, 1)
        gl.glMatrixMode(gl.GL_MODELVIEW); gl.glLoadIdentity()
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 8, 8, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, _texels(8, 3))
        _nearest(gl)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
        for k in range(5):
            gl.glBegin(gl.GL_QUADS)
            gl.glTexCoord2f(0, 0); gl.glVertex3f(k + 0.05, 0.05, 0)
            gl.glTexCoord2f(1, 0); gl.glVertex3f(k + 0.95, 0.05, 0)
            gl.glTexCoord2f(1, 1); gl.glVertex3f(k + 0.95, 1.95, 0)
            gl.glTexCoord2f(0, 1); gl.glVertex3f(k + 0.05, 1.95, 0)
            gl.glEnd()
    compare(draw, 250, 100, min_share=1.0)


def _matrix_after(gl, calls):
    gl.glMatrixMode(gl.GL_TEXTURE); gl.glLoadIdentity()
    for name, args in calls:
        getattr(gl, name)(*args)
    m = np.asarray(gl.glGetFloatv(gl.GL_TEXTURE_MATRIX), np.float32).reshape(-1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    return m


@pytest.mark.parametrize("calls", [
    [("glRotatef", (90.0, 0, 0, 1))],
    [("glRotatef", (180.0, 0, 0, -1))],
    [("glRotatef", (270.0, 1, 0, 0))],
    [("glRotatef", (30.0, 0, 1, 0))],
    [("glTranslatef", (0.5, 0.5, 0)), ("glRotatef", (90.0, 0, 0, 1)), ("glTranslatef", (-0.5, -0.5, 0))],
    [("glScalef", (0.3, 0.7, 1)), ("glRotatef", (45.0, 1, 1, 0)), ("glTranslatef", (0.1, 0.2, 0.3))],
], ids=["z90", "z-180", "x270", "y30", "about-centre", "scale-rotate-translate"])
def test_matrix_stack_holds_mesas_float32_values(mesa, calls):
    """The stacks hold what Mesa holds, bit for bit: float32 products, and sinf/cosf of the
    float32 angle (cos 90 degrees is -4.4e-8 there, not 0), which decide ties like the above."""
    from softgl import gl
    got = {}

    def record(key):
        def draw(g):
            got[key] = _matrix_after(g, calls)
        return draw

    mesa.render(record("mesa"), 4, 4)
    gl.create_context(4, 4)
    record("softgl")(gl)
    assert gl.glGetError() == gl.GL_NO_ERROR
    np.testing.assert_array_equal(got["softgl"], got["mesa"])   # exact float32 equality


POINT_OFFSETS = [(0.0, 0.0), (0.5, 0.5), (0.25, 0.75), (0.75, 0.25), (0.5, 0.0), (0.0, 0.5)]


@pytest.mark.parametrize("width,height", [(200, 120), (333, 217)])
def test_wide_points_on_whole_and_half_pixel_coordinates(compare, width, height):
    """Points of sizes 1-6 at whole, half and quarter window coordinates under
    glOrtho(0, w, 0, h): float64 puts x = 15 at 14.999999999999998, a pixel left of where
    Mesa's float32 puts an odd-size point; every pixel must agree."""
    def draw(gl):
        gl.glClearColor(0, 0, 0, 1); gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        _pixel_ortho(gl, width, height)
        for i, size in enumerate([1, 2, 3, 4, 5, 6]):
            gl.glPointSize(size)
            gl.glBegin(gl.GL_POINTS)
            for j, (ox, oy) in enumerate(POINT_OFFSETS):
                gl.glColor3f(1, 0.2 + 0.1 * j, 0.15 * i)
                gl.glVertex2f(15 + 30 * j + ox, 10 + 18 * i + oy)
            gl.glEnd()
    compare(draw, width, height, min_share=1.0)


@pytest.mark.parametrize("width,height,spec", [(400, 150, "1"), (333, 217, "1"), (256, 256, "2"),
                                               (401, 151, "3"), (320, 240, "1s"), (200, 100, "2s")])
def test_axis_aligned_lines_on_whole_half_and_quarter_pixels(mesa, width, height, spec):
    """Horizontal and vertical lines of width 1-3 at whole, half and quarter coordinates, under
    glOrtho(0, w, 0, h) or glOrtho(0, 1, 0, 1) with glScalef(1/w, 1/h): the ends fall on
    llvmpipe's diamond-exit ties, decided by Mesa's float32 window positions (y = 215 of 217
    is 2.0000036 from the top). Every pixel either side draws must agree."""
    from ..conftest import render_softgl, save_failure
    scaled = spec.endswith("s")

    def draw(gl):
        gl.glClearColor(0, 0, 0, 1); gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glMatrixMode(gl.GL_PROJECTION); gl.glLoadIdentity()
        gl.glOrtho(0, 1, 0, 1, -1, 1) if scaled else gl.glOrtho(0, width, 0, height, -1, 1)
        gl.glMatrixMode(gl.GL_MODELVIEW); gl.glLoadIdentity()
        if scaled:
            gl.glScalef(1.0 / width, 1.0 / height, 1)
        gl.glLineWidth(float(spec.rstrip("s")))
        gl.glBegin(gl.GL_LINES)
        k = 0
        for y in range(5, height - 5, 7):
            gl.glColor3f(1, (k % 5) / 4, 0.5); k += 1
            off = [0, 0.5, 0.25, 0.75][y % 4]
            gl.glVertex2f(3 + (y * 7) % 40 + off, y + off); gl.glVertex2f(width - 3 - (y % 13), y + off)
        for x in range(4, width - 4, 9):
            gl.glColor3f(0.3, 1, (k % 3) / 2); k += 1
            off = [0, 0.5, 0.25, 0.75][x % 4]
            gl.glVertex2f(x + off, 2 + x % 11); gl.glVertex2f(x + off, height - 2 - (x % 7))
        gl.glEnd()

    ref, got = mesa.render(draw, width, height), render_softgl(draw, width, height)
    drawn = (ref[..., :3].max(2) > 0) | (got[..., :3].max(2) > 0)
    assert drawn.sum() > 1000
    bad = (np.abs(ref[..., :3].astype(int) - got[..., :3].astype(int)).max(2) > 2) & drawn
    if bad.any():
        save_failure(f"lines_{width}x{height}_{spec}", ref, got)
        pytest.fail(f"{bad.sum()} of the {drawn.sum()} drawn pixels differ")
