"""GL programs drawing with glDrawPixels, glCopyPixels, pixel transfer and zoom, for
tests/gl/test_pixels.py. Each is ``draw(gl)`` with only glXxx calls and GL_XXX names, so it
runs unchanged on softgl and on Mesa (PyOpenGL + OSMesa). ``PROGRAMS`` maps names to them.
"""
import numpy as np

WIDTH, HEIGHT = 96, 72


def image(w=20, h=14, channels=4, dtype=np.uint8):
    """A w x h test image whose rows and columns differ (a flip or shift shows)."""
    y, x = np.mgrid[0:h, 0:w]
    planes = [(x * 255) // max(w - 1, 1), (y * 255) // max(h - 1, 1), ((x + 2 * y) * 37) % 256, 128 + (x % 3) * 60]
    img = np.stack(planes[:channels], -1).astype(np.uint8)
    if dtype == np.float32:
        return (img / np.float32(255.0)).astype(np.float32)
    if dtype == np.uint16:
        return (img.astype(np.uint16) * 257)
    return img


def _setup(gl, clear=(0.1, 0.1, 0.15, 1.0)):
    gl.glClearColor(*clear)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, WIDTH, 0, HEIGHT, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)


def formats(gl):
    _setup(gl)
    img = image()
    gl.glRasterPos2i(2, 2)
    gl.glDrawPixels(20, 14, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img.tobytes())
    gl.glRasterPos2i(24, 2)
    gl.glDrawPixels(20, 14, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, np.ascontiguousarray(img[..., :3]).tobytes())
    gl.glRasterPos2i(46, 2)
    gl.glDrawPixels(20, 14, gl.GL_BGRA, gl.GL_UNSIGNED_BYTE, img.tobytes())
    gl.glRasterPos2i(68, 2)
    gl.glDrawPixels(20, 14, gl.GL_BGR, gl.GL_UNSIGNED_BYTE, np.ascontiguousarray(img[..., :3]).tobytes())
    gl.glRasterPos2i(2, 20)
    gl.glDrawPixels(20, 14, gl.GL_LUMINANCE, gl.GL_UNSIGNED_BYTE, np.ascontiguousarray(img[..., 0]).tobytes())
    gl.glRasterPos2i(24, 20)
    gl.glDrawPixels(20, 14, gl.GL_LUMINANCE_ALPHA, gl.GL_UNSIGNED_BYTE, np.ascontiguousarray(img[..., 1:3]).tobytes())
    gl.glRasterPos2i(46, 20)
    gl.glDrawPixels(20, 14, gl.GL_RED, gl.GL_UNSIGNED_BYTE, np.ascontiguousarray(img[..., 2]).tobytes())
    gl.glRasterPos2i(68, 20)
    gl.glDrawPixels(20, 14, gl.GL_GREEN, gl.GL_UNSIGNED_BYTE, np.ascontiguousarray(img[..., 0]).tobytes())
    gl.glRasterPos2i(2, 38)
    gl.glDrawPixels(20, 14, gl.GL_BLUE, gl.GL_UNSIGNED_BYTE, np.ascontiguousarray(img[..., 1]).tobytes())
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glRasterPos2i(24, 38)
    gl.glDrawPixels(20, 14, gl.GL_ALPHA, gl.GL_UNSIGNED_BYTE, np.ascontiguousarray(img[..., 0]).tobytes())
    gl.glRasterPos2i(46, 38)
    gl.glDrawPixels(20, 14, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img.tobytes())
    gl.glDisable(gl.GL_BLEND)
    gl.glRasterPos2i(68, 38)
    gl.glDrawPixels(20, 14, gl.GL_RGBA, gl.GL_FLOAT, image(dtype=np.float32).tobytes())
    gl.glRasterPos2i(2, 56)
    gl.glDrawPixels(20, 14, gl.GL_RGBA, gl.GL_UNSIGNED_SHORT, image(dtype=np.uint16).tobytes())


def unpack_modes(gl):
    _setup(gl)
    img = image(31, 23)
    gl.glPixelStorei(gl.GL_UNPACK_ROW_LENGTH, 31)
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_ROWS, 3)
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_PIXELS, 5)
    gl.glRasterPos2i(3, 4)
    gl.glDrawPixels(20, 14, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img.tobytes())
    gl.glPixelStorei(gl.GL_UNPACK_ROW_LENGTH, 0)
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_ROWS, 0)
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_PIXELS, 0)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 4)
    rgb = image(13, 9, 3)
    padded = np.zeros((9, 40), np.uint8)
    padded[:, :39] = rgb.reshape(9, 39)
    gl.glRasterPos2i(40, 30)
    gl.glDrawPixels(13, 9, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, padded.tobytes())


def zoom(gl):
    _setup(gl)
    img = image(12, 8)
    for (x, y), (zx, zy) in (((3, 3), (2.0, 2.0)), ((40, 3), (1.5, 2.5)), ((90, 20), (-2.0, 1.0)),
                             ((30, 60), (1.0, -3.0)), ((50, 30), (0.5, 0.75)), ((70, 66), (-1.25, -1.5)),
                             ((10.4, 40.6), (1.0, 1.0)), ((20.5, 52.5), (1.0, 1.0))):
        gl.glPixelZoom(zx, zy)
        gl.glRasterPos2f(x, y)
        gl.glDrawPixels(12, 8, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img.tobytes())


def fragment_ops(gl):
    _setup(gl)
    img = image()
    # a quad at depth 0 hides the right half of the image drawn behind it
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glColor3f(0.3, 0.6, 0.3)
    gl.glRectf(30, 0, 96, 72)
    gl.glRasterPos3f(20, 10, 0.5)
    gl.glPixelZoom(2.0, 2.0)
    gl.glDrawPixels(20, 14, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img.tobytes())
    gl.glRasterPos3f(20, 45, -0.5)
    gl.glDrawPixels(20, 14, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img.tobytes())
    gl.glDisable(gl.GL_DEPTH_TEST)
    gl.glPixelZoom(1.0, 1.0)
    gl.glEnable(gl.GL_ALPHA_TEST)
    gl.glAlphaFunc(gl.GL_GREATER, 0.6)
    gl.glRasterPos2i(70, 40)
    gl.glDrawPixels(20, 14, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img.tobytes())
    gl.glDisable(gl.GL_ALPHA_TEST)
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glScissor(75, 5, 8, 30)
    gl.glRasterPos2i(70, 2)
    gl.glDrawPixels(20, 14, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img.tobytes())


def pixel_transfer(gl):
    _setup(gl)
    img = image()
    gl.glPixelTransferf(gl.GL_RED_SCALE, 0.5)
    gl.glPixelTransferf(gl.GL_GREEN_BIAS, 0.25)
    gl.glPixelTransferf(gl.GL_BLUE_SCALE, -1.0)
    gl.glPixelTransferf(gl.GL_BLUE_BIAS, 1.0)
    gl.glRasterPos2i(2, 2)
    gl.glDrawPixels(20, 14, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img.tobytes())
    for k in (gl.GL_RED_SCALE, gl.GL_BLUE_SCALE):
        gl.glPixelTransferf(k, 1.0)
    for k in (gl.GL_GREEN_BIAS, gl.GL_BLUE_BIAS):
        gl.glPixelTransferf(k, 0.0)
    # colour indices through the I_TO_* maps, shifted and offset
    gl.glPixelMapfv(gl.GL_PIXEL_MAP_I_TO_R, 8, np.linspace(0, 1, 8).astype(np.float32))
    gl.glPixelMapfv(gl.GL_PIXEL_MAP_I_TO_G, 8, np.linspace(1, 0, 8).astype(np.float32))
    gl.glPixelMapfv(gl.GL_PIXEL_MAP_I_TO_B, 4, np.array([0.0, 0.5, 1.0, 0.25], np.float32))
    gl.glPixelMapfv(gl.GL_PIXEL_MAP_I_TO_A, 1, np.array([1.0], np.float32))
    idx = (np.arange(20 * 14) % 13).astype(np.uint8).reshape(14, 20)
    gl.glRasterPos2i(60, 2)
    gl.glDrawPixels(20, 14, gl.GL_COLOR_INDEX, gl.GL_UNSIGNED_BYTE, idx.tobytes())
    gl.glPixelTransferi(gl.GL_INDEX_SHIFT, 1)
    gl.glPixelTransferi(gl.GL_INDEX_OFFSET, 3)
    gl.glRasterPos2i(60, 30)
    gl.glDrawPixels(20, 14, gl.GL_COLOR_INDEX, gl.GL_UNSIGNED_BYTE, idx.tobytes())
    gl.glPixelTransferi(gl.GL_INDEX_SHIFT, 0)
    gl.glPixelTransferi(gl.GL_INDEX_OFFSET, 0)
    bits = np.packbits(((np.arange(24 * 10) * 7) % 5 < 2).reshape(10, 24), axis=1)     # 3 bytes a row
    gl.glRasterPos2i(4, 40)
    gl.glPixelZoom(2.0, 2.0)
    gl.glDrawPixels(24, 10, gl.GL_COLOR_INDEX, gl.GL_BITMAP, bits.tobytes())       # indices 0 and 1
    gl.glPixelZoom(1.0, 1.0)


def copy_pixels(gl):
    _setup(gl)
    img = image()
    gl.glRasterPos2i(2, 2)
    gl.glDrawPixels(20, 14, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img.tobytes())
    gl.glRasterPos2i(30, 2)
    gl.glCopyPixels(2, 2, 20, 14, gl.GL_COLOR)
    gl.glRasterPos2i(8, 6)                           # overlapping the source
    gl.glCopyPixels(2, 2, 20, 14, gl.GL_COLOR)
    gl.glPixelZoom(2.0, -2.0)
    gl.glRasterPos2i(55, 60)
    gl.glCopyPixels(2, 2, 20, 14, gl.GL_COLOR)
    gl.glPixelZoom(1.0, 1.0)
    gl.glPixelTransferf(gl.GL_RED_SCALE, 0.25)
    gl.glRasterPos2i(2, 40)
    gl.glCopyPixels(30, 2, 20, 14, gl.GL_COLOR)
    gl.glPixelTransferf(gl.GL_RED_SCALE, 1.0)      # glReadPixels would scale too


def depth_and_stencil(gl):
    _setup(gl)
    w, h = 40, 30
    y, x = np.mgrid[0:h, 0:w]
    depth = (x / (w - 1)).astype(np.float32)
    stencil = ((x // 5 + y // 5) % 2).astype(np.uint8)
    gl.glRasterPos3f(5, 5, 0.0)
    gl.glColor3f(1.0, 0.5, 0.0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDrawPixels(w, h, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT, depth.tobytes())
    gl.glDrawPixels(w, h, gl.GL_STENCIL_INDEX, gl.GL_UNSIGNED_BYTE, stencil.tobytes())
    # a quad at depth 0.5 (z = 0) shows only where the drawn depth is behind it,
    # and the stencil keeps it to the checkerboard
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilFunc(gl.GL_EQUAL, 1, 0xFF)
    gl.glColor3f(0.2, 0.4, 1.0)
    gl.glRectf(0, 0, 96, 72)
    gl.glDisable(gl.GL_STENCIL_TEST)
    gl.glDisable(gl.GL_DEPTH_TEST)
    gl.glRasterPos2i(50, 5)
    gl.glCopyPixels(5, 5, w, h, gl.GL_STENCIL)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilFunc(gl.GL_EQUAL, 0, 0xFF)
    gl.glColor3f(0.9, 0.9, 0.2)
    gl.glRectf(48, 0, 96, 72)


PROGRAMS = {f.__name__: f for f in (formats, unpack_modes, zoom, fragment_ops, pixel_transfer, copy_pixels,
                                    depth_and_stencil)}


def depth_untested(gl):
    """Depth images drawn with the depth test off (GL writes no depth then), then a quad
    tested against whatever depth is there."""
    _setup(gl)
    w, h = 40, 30
    depth = np.tile((np.arange(w) / (w - 1)).astype(np.float32), (h, 1))
    gl.glColor3f(1.0, 0.5, 0.0)
    # each draw its own buffer: Mesa caches a drawn image by its address (st_cb_drawpixels.c)
    # and would draw a freed and reused buffer as the image it cached, whatever the transfer
    first, half = depth.tobytes(), np.ascontiguousarray(depth[:h // 2]).tobytes()
    gl.glRasterPos3f(5, 5, 0.0)
    gl.glDrawPixels(w, h, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT, first)
    gl.glPixelTransferf(gl.GL_DEPTH_SCALE, 0.5)
    gl.glPixelTransferf(gl.GL_DEPTH_BIAS, 0.4)
    gl.glRasterPos3f(50, 35, 0.0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDrawPixels(w, h, gl.GL_DEPTH_COMPONENT, gl.GL_UNSIGNED_INT, (depth.astype(np.float64) * 4294967295.0).astype(np.uint32).tobytes())
    gl.glRasterPos3f(5, 40, 0.0)
    gl.glDrawPixels(w, h // 2, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT, half)
    gl.glPixelTransferf(gl.GL_DEPTH_SCALE, 1.0)
    gl.glPixelTransferf(gl.GL_DEPTH_BIAS, 0.0)
    gl.glColor3f(0.2, 0.4, 1.0)
    gl.glRectf(0, 0, 96, 72)


def textured_and_fogged(gl):
    """The fragments of an image take the raster position's texture coordinates and fog."""
    _setup(gl)
    tex = np.array([[255, 255, 255, 255], [255, 0, 0, 255], [0, 255, 0, 255], [0, 0, 255, 255]], np.uint8)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, tex.tobytes())
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    img = image()
    gl.glEnable(gl.GL_TEXTURE_2D)
    for k, (s, t) in enumerate(((0.25, 0.25), (0.75, 0.25), (0.25, 0.75))):
        gl.glTexCoord2f(s, t)
        gl.glRasterPos2i(4 + 30 * k, 4)
        gl.glDrawPixels(20, 14, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img.tobytes())
    gl.glDisable(gl.GL_TEXTURE_2D)
    gl.glEnable(gl.GL_FOG)
    gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINEAR)
    gl.glFogf(gl.GL_FOG_START, 0.0)
    gl.glFogf(gl.GL_FOG_END, 1.0)
    gl.glFogfv(gl.GL_FOG_COLOR, [1.0, 1.0, 1.0, 1.0])
    gl.glRasterPos3f(4, 40, -0.5)
    gl.glDrawPixels(20, 14, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img.tobytes())


def invalid_raster_position(gl):
    _setup(gl)
    gl.glRasterPos3f(10, 10, 5.0)                   # outside the view volume: invalid
    gl.glDrawPixels(20, 14, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, image().tobytes())
    gl.glCopyPixels(0, 0, 20, 14, gl.GL_COLOR)
    gl.glRasterPos2i(50, 30)
    gl.glDrawPixels(20, 14, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, image().tobytes())


PROGRAMS.update({f.__name__: f for f in (depth_untested, textured_and_fogged, invalid_raster_position)})


def _textured_quad(gl, x0, y0, x1, y1):
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glBegin(gl.GL_QUADS)
    for s, t, x, y in ((0, 0, x0, y0), (1, 0, x1, y0), (1, 1, x1, y1), (0, 1, x0, y1)):
        gl.glTexCoord2f(s, t)
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glDisable(gl.GL_TEXTURE_2D)


def texture_transfer(gl):
    """glTexImage2D and glTexSubImage2D under scale, bias and the colour maps, each texture
    shown texel for texel on a quad. (Mesa 22's glCopyTexImage under pixel transfer takes a
    software path that reads OSMesa's rows from the wrong place, so it is checked
    analytically in test_pixels.py.)"""
    _setup(gl)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    img = image(16, 16)
    gl.glPixelTransferf(gl.GL_RED_SCALE, 0.5)
    gl.glPixelTransferf(gl.GL_BLUE_BIAS, 0.3)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 16, 16, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img.tobytes())
    _textured_quad(gl, 2, 2, 34, 34)
    gl.glPixelMapfv(gl.GL_PIXEL_MAP_G_TO_G, 4, np.array([1.0, 0.0, 0.6, 0.3], np.float32))
    gl.glPixelTransferi(gl.GL_MAP_COLOR, 1)
    gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 0, 4, 4, 8, 8, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                       np.ascontiguousarray(img[:8, :8]).tobytes())
    _textured_quad(gl, 36, 2, 68, 34)
    gl.glPixelMapfv(gl.GL_PIXEL_MAP_R_TO_R, 2, np.array([0.25, 1.0], np.float32))
    gl.glPixelMapfv(gl.GL_PIXEL_MAP_B_TO_B, 3, np.array([0.0, 0.5, 1.0], np.float32))
    gl.glPixelMapfv(gl.GL_PIXEL_MAP_A_TO_A, 1, np.array([1.0], np.float32))
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_LUMINANCE_ALPHA, 16, 16, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                    img.tobytes())
    _textured_quad(gl, 2, 38, 34, 70)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 16, 16, 0, gl.GL_RGBA, gl.GL_FLOAT,
                    image(16, 16, dtype=np.float32).tobytes())
    _textured_quad(gl, 36, 38, 68, 70)
    gl.glPixelTransferi(gl.GL_MAP_COLOR, 0)
    gl.glPixelTransferf(gl.GL_BLUE_BIAS, 0.0)
    gl.glPixelTransferf(gl.GL_RED_SCALE, 1.0)


PROGRAMS.update({f.__name__: f for f in (texture_transfer,)})


def _show_stencil(gl, values, colors):
    """Paint each stencil value its colour, so the stencil buffer shows."""
    gl.glEnable(gl.GL_STENCIL_TEST)
    for v, rgb in zip(values, colors):
        gl.glStencilFunc(gl.GL_EQUAL, v, 0xFF)
        gl.glColor3f(*rgb)
        gl.glRectf(0, 0, WIDTH, HEIGHT)
    gl.glDisable(gl.GL_STENCIL_TEST)


def stencil_transfer(gl):
    """Stencil images through index shift and offset, GL_MAP_STENCIL and the write mask,
    drawn and copied with zoom."""
    _setup(gl)
    w, h = 24, 16
    y, x = np.mgrid[0:h, 0:w]
    idx = ((x // 4) + 2 * (y // 4)).astype(np.uint8)          # 0 .. 11
    first, second, third = idx.tobytes(), (idx + 0).tobytes(), idx.astype(np.uint16).tobytes()
    gl.glRasterPos2i(2, 2)
    gl.glDrawPixels(w, h, gl.GL_STENCIL_INDEX, gl.GL_UNSIGNED_BYTE, first)
    gl.glPixelTransferi(gl.GL_INDEX_SHIFT, 1)
    gl.glPixelTransferi(gl.GL_INDEX_OFFSET, 1)
    gl.glRasterPos2i(30, 2)
    gl.glDrawPixels(w, h, gl.GL_STENCIL_INDEX, gl.GL_UNSIGNED_BYTE, second)
    gl.glPixelTransferi(gl.GL_INDEX_SHIFT, 0)
    gl.glPixelTransferi(gl.GL_INDEX_OFFSET, 0)
    gl.glPixelMapuiv(gl.GL_PIXEL_MAP_S_TO_S, 8, np.array([7, 6, 5, 4, 3, 2, 1, 0], np.uint32))
    gl.glPixelTransferi(gl.GL_MAP_STENCIL, 1)
    gl.glStencilMask(0x0F)
    gl.glRasterPos2i(60, 2)
    gl.glDrawPixels(w, h, gl.GL_STENCIL_INDEX, gl.GL_UNSIGNED_SHORT, third)
    gl.glPixelTransferi(gl.GL_MAP_STENCIL, 0)
    gl.glStencilMask(0xFF)
    gl.glPixelZoom(1.5, -1.0)
    gl.glRasterPos2i(10, 60)
    gl.glCopyPixels(2, 2, w, h, gl.GL_STENCIL)
    gl.glPixelZoom(1.0, 1.0)
    values = list(range(24))
    colors = [((v * 53 % 256) / 255, (v * 97 % 256) / 255, (v * 31 % 256) / 255) for v in values]
    _show_stencil(gl, values, colors)


def depth_copy(gl):
    """glCopyPixels of depth, through depth scale and bias, tested against a quad."""
    _setup(gl)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(gl.GL_ALWAYS)
    gl.glBegin(gl.GL_QUADS)                      # a depth ramp from -1 to 1 across x
    for x, z in ((0, 1.0), (40, -1.0), (40, -1.0), (0, 1.0)):
        pass
    gl.glVertex3f(0, 0, 1.0)
    gl.glVertex3f(40, 0, -1.0)
    gl.glVertex3f(40, 30, -1.0)
    gl.glVertex3f(0, 30, 1.0)
    gl.glEnd()
    gl.glDepthFunc(gl.GL_LESS)
    gl.glColor3f(1.0, 0.5, 0.0)
    gl.glRasterPos2i(50, 0)
    gl.glCopyPixels(0, 0, 40, 30, gl.GL_DEPTH)
    gl.glPixelTransferf(gl.GL_DEPTH_SCALE, 0.5)
    gl.glPixelTransferf(gl.GL_DEPTH_BIAS, 0.3)
    gl.glPixelZoom(1.0, 1.0)
    gl.glRasterPos2i(50, 35)
    gl.glDisable(gl.GL_DEPTH_TEST)
    gl.glCopyPixels(0, 0, 40, 30, gl.GL_DEPTH)  # no depth test: colour only, no depth written
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glRasterPos2i(0, 35)
    gl.glCopyPixels(0, 0, 40, 30, gl.GL_DEPTH)
    gl.glPixelTransferf(gl.GL_DEPTH_SCALE, 1.0)
    gl.glPixelTransferf(gl.GL_DEPTH_BIAS, 0.0)
    gl.glColor3f(0.2, 0.4, 1.0)
    gl.glRectf(0, 0, 96, 72)


def display_list(gl):
    """glDrawPixels in a display list keeps the image it was compiled with, under the
    raster position, zoom and transfer state of when the list runs."""
    _setup(gl)
    data = bytearray(image().tobytes())
    gl.glNewList(1, gl.GL_COMPILE)
    gl.glDrawPixels(20, 14, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(data))
    gl.glEndList()
    data[:] = bytes(len(data))
    for k in range(3):
        gl.glRasterPos2i(4 + 30 * k, 10)
        gl.glPixelZoom((1.0, 1.6, 2.0)[k], 1.0 + k)      # no centre on a texel edge
        gl.glCallList(1)
    gl.glPixelZoom(1.0, 1.0)


PROGRAMS.update({f.__name__: f for f in (stencil_transfer, depth_copy, display_list)})
