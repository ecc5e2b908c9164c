"""Zoomed glDrawPixels and glCopyPixels against Mesa llvmpipe, exact at every pixel.

At zooms like 1.5, 2.5, -2.3 or 0.7 rows and columns of pixel centres fall exactly on the
edges between zoomed source pixels; Mesa draws the image as a textured quad and its float32
arithmetic decides which source pixel such a centre shows
(:func:`softgl.gl.drawpixels.llvmpipe_sources`). These compare with ``min_share=1.0``.
"""
import struct

import pytest

W, H = 97, 73


def _image(w, h):
    return bytes(b for j in range(h) for i in range(w) for b in ((13 * i + 20) % 256, (33 * j + 20) % 256,
                                                                   (40 * i + 70 * j) % 256, 255))


def _ortho(gl):
    gl.glClearColor(0, 0, 0, 1); gl.glClearStencil(0); gl.glClearDepth(1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION); gl.glLoadIdentity(); gl.glOrtho(0, W, 0, H, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW); gl.glLoadIdentity()
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)


# (zoom x, zoom y, raster position, image size); the last two reach past the window's
# edges, where Mesa's clipper makes the quad's corners
ZOOMS = [(1.5, 1.5, (41, 31), (9, 7)), (2.5, -1.5, (37, 41), (9, 7)), (-2.3, 0.7, (58, 34), (9, 7)),
         (0.7, -2.3, (45, 44), (9, 7)), (-1.5, -1.5, (55, 41), (9, 7)), (-2.25, -3.3, (23, 29), (14, 11)),
         (-1.25, -3.3, (51, 36), (9, 13))]


@pytest.mark.parametrize("zx, zy, pos, size", ZOOMS)
def test_zoomed_draw_pixels_pick_mesas_source_pixels(compare, zx, zy, pos, size):
    """An image of distinct colours; softgl's floor/ceil rules put 0.3% to 3% of the
    pixels on the neighbouring source pixel."""
    def draw(gl):
        _ortho(gl)
        gl.glPixelZoom(zx, zy)
        gl.glRasterPos2i(*pos)
        gl.glDrawPixels(*size, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, _image(*size))
    compare(draw, W, H, min_share=1.0)


@pytest.mark.parametrize("zx, zy", [(1.5, 1.5), (-2.3, 0.7), (0.75, 1.25)])
def test_zoomed_copy_pixels_pick_mesas_source_pixels(compare, zx, zy):
    """glCopyPixels of a drawn block: Mesa copies it to a texture and draws the same quad."""
    def draw(gl):
        _ortho(gl)
        gl.glRasterPos2i(2, 2)
        gl.glDrawPixels(9, 7, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, _image(9, 7))
        gl.glPixelZoom(zx, zy)
        gl.glRasterPos2i(48, 36)
        gl.glCopyPixels(2, 2, 9, 7, gl.GL_COLOR)
    compare(draw, W, H, min_share=1.0)


def test_zoomed_stencil_and_depth_images_pick_mesas_source_pixels(compare):
    """Stencil and depth images take the same sources as colour ones: each value is shown
    in its own colour through the stencil test and through depth planes."""
    colours = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0), (1, 0, 1), (0, 1, 1), (1, 1, 1), (0.5, 0.5, 0.5)]
    values = [(i + 3 * j) % 8 for j in range(7) for i in range(9)]

    def draw(gl):
        _ortho(gl)
        gl.glPixelZoom(2.5, 1.5)
        gl.glRasterPos2i(3, 30)
        gl.glDrawPixels(9, 7, gl.GL_STENCIL_INDEX, gl.GL_UNSIGNED_BYTE, bytes(v + 1 for v in values))
        gl.glEnable(gl.GL_DEPTH_TEST); gl.glDepthFunc(gl.GL_ALWAYS); gl.glColorMask(0, 0, 0, 0)
        gl.glRasterPos2i(60, 40)
        gl.glDrawPixels(9, 7, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT, struct.pack("63f", *[(v + 0.5) / 8 for v in values]))
        gl.glColorMask(1, 1, 1, 1)
        gl.glEnable(gl.GL_STENCIL_TEST)
        for k in range(8):
            gl.glStencilFunc(gl.GL_EQUAL, k + 1, 0xFF)
            gl.glColor3f(*colours[k]); gl.glRecti(0, 0, 50, H)
        gl.glDisable(gl.GL_STENCIL_TEST)
        gl.glDepthFunc(gl.GL_LESS)
        for k in range(8):     # a plane at depth (k + 1) / 8 covers where the image is deeper
            gl.glColor3f(*colours[7 - k]); z = 2 * (k + 1) / 8.0 - 1
            gl.glBegin(gl.GL_QUADS)
            for x, y in ((50, 0), (W, 0), (W, H), (50, H)):
                gl.glVertex3f(x, y, z)
            gl.glEnd()
    compare(draw, W, H, min_share=1.0)
