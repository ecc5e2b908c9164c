"""3D textures against Mesa llvmpipe (GL 1.2): images and sub-images, unpack image height and
skipped images, NEAREST / LINEAR with every wrap mode along r, mipmapped volumes sampled
with GL 2.1's 3D level of detail, texgen R, the target's priority and gluBuild3DMipmaps;
and their state and errors, exact.
"""
import numpy as np
import pytest

from .texture_programs import ortho, MIP_COLOURS
from .programs import answers_on_both

W, H = 96, 72
WRAPS = ["GL_REPEAT", "GL_MIRRORED_REPEAT", "GL_CLAMP_TO_EDGE", "GL_CLAMP_TO_BORDER", "GL_CLAMP"]


def volume(w, h, d, seed=0):
    """A ``(d, h, w, 4)`` uint8 volume whose texels differ along every axis."""
    rng = np.random.default_rng(seed)
    z, y, x = np.mgrid[0:d, 0:h, 0:w]
    img = np.stack([255 * x // max(w - 1, 1), 255 * y // max(h - 1, 1), 255 * z // max(d - 1, 1),
                    rng.integers(64, 256, (d, h, w))], -1)
    return np.ascontiguousarray(img.astype(np.uint8))


def upload(gl, vol, min_filter, mag_filter, wrap=None, level=0):
    d, h, w = vol.shape[:3]
    gl.glBindTexture(gl.GL_TEXTURE_3D, gl.glGenTextures(1))
    gl.glTexImage3D(gl.GL_TEXTURE_3D, level, gl.GL_RGBA, w, h, d, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, vol)
    gl.glTexParameteri(gl.GL_TEXTURE_3D, gl.GL_TEXTURE_MIN_FILTER, min_filter)
    gl.glTexParameteri(gl.GL_TEXTURE_3D, gl.GL_TEXTURE_MAG_FILTER, mag_filter)
    if wrap is not None:
        for pname in (gl.GL_TEXTURE_WRAP_S, gl.GL_TEXTURE_WRAP_T, gl.GL_TEXTURE_WRAP_R):
            gl.glTexParameteri(gl.GL_TEXTURE_3D, pname, wrap)


def slice_quad(gl, x0, y0, x1, y1, corners):
    """A quad whose corners have the (s, t, r) of ``corners`` (a slanted slice of the volume)."""
    gl.glBegin(gl.GL_QUADS)
    for (x, y), str_ in zip(((x0, y0), (x1, y0), (x1, y1), (x0, y1)), corners):
        gl.glTexCoord3f(*str_)
        gl.glVertex2f(x, y)
    gl.glEnd()


SLANTED = ((-0.31, -0.22, -0.43), (1.27, -0.11, 0.38), (1.19, 1.33, 1.41), (-0.18, 1.21, 0.62))


@pytest.mark.parametrize("wrap", WRAPS)
@pytest.mark.parametrize("filt", ["GL_NEAREST", "GL_LINEAR"])
def test_wrap_modes_and_filters_through_a_slanted_slice(compare, wrap, filt):
    def draw(gl):
        ortho(gl)
        gl.glEnable(gl.GL_TEXTURE_3D)
        upload(gl, volume(5, 3, 4), getattr(gl, filt), getattr(gl, filt), getattr(gl, wrap))
        gl.glTexParameterfv(gl.GL_TEXTURE_3D, gl.GL_TEXTURE_BORDER_COLOR, (1.0, 0.5, 0.0, 1.0))
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
        slice_quad(gl, 0.03, 0.04, 0.97, 0.95, SLANTED)
    compare(draw)


def test_wrap_r_alone_differs_from_s_and_t(compare):
    def draw(gl):
        ortho(gl)
        gl.glEnable(gl.GL_TEXTURE_3D)
        upload(gl, volume(4, 4, 4, 2), gl.GL_LINEAR, gl.GL_LINEAR, gl.GL_REPEAT)
        gl.glTexParameteri(gl.GL_TEXTURE_3D, gl.GL_TEXTURE_WRAP_R, gl.GL_CLAMP_TO_EDGE)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
        slice_quad(gl, 0.0, 0.0, 1.0, 1.0, ((-0.5, -0.5, -0.7), (1.5, -0.5, 0.2), (1.5, 1.5, 1.7), (-0.5, 1.5, 0.9)))
    compare(draw)


def _mip_volume(gl, size=32, colours=MIP_COLOURS):
    """A hand-made chain of cubes, one flat colour per level, so the level shows."""
    level = 0
    while size >= 1:
        c = colours[level % len(colours)]
        gl.glTexImage3D(gl.GL_TEXTURE_3D, level, gl.GL_RGBA, size, size, size, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                        bytes(c + (255,)) * size ** 3)
        size //= 2
        level += 1


def _receding_slice(gl):
    """A floor going into the distance whose r runs along it: lambda grows with distance,
    and with r's derivative in it, faster than s and t alone would say."""
    gl.glClearColor(0.05, 0.05, 0.05, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-1, 1, -0.75, 0.75, 1, 80)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glBegin(gl.GL_QUADS)
    for (s, t, r), (x, z) in zip(((0, 0, 0), (2, 0, 0), (2, 9, 7), (0, 9, 7)), ((-3, -1), (3, -1), (3, -60), (-3, -60))):
        gl.glTexCoord3f(s, t, r)
        gl.glVertex3f(x, -1.0, z)
    gl.glEnd()


@pytest.mark.parametrize("min_filter", ["GL_NEAREST_MIPMAP_NEAREST", "GL_LINEAR_MIPMAP_NEAREST",
                                        "GL_NEAREST_MIPMAP_LINEAR", "GL_LINEAR_MIPMAP_LINEAR"])
def test_mipmapped_volume_levels_follow_the_3d_level_of_detail(compare, min_filter):
    def draw(gl):
        gl.glEnable(gl.GL_TEXTURE_3D)
        gl.glBindTexture(gl.GL_TEXTURE_3D, gl.glGenTextures(1))
        _mip_volume(gl)
        gl.glTexParameteri(gl.GL_TEXTURE_3D, gl.GL_TEXTURE_MIN_FILTER, getattr(gl, min_filter))
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
        _receding_slice(gl)
    compare(draw, 128, 96)


def test_trilinear_mipmapped_volume_with_detail(compare):
    """A patterned volume and its box-filtered levels (glGenerateMipmap), minified."""
    def draw(gl):
        gl.glEnable(gl.GL_TEXTURE_3D)
        upload(gl, volume(16, 16, 16, 4), gl.GL_LINEAR_MIPMAP_LINEAR, gl.GL_LINEAR)
        gl.glGenerateMipmap(gl.GL_TEXTURE_3D)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
        _receding_slice(gl)
    compare(draw, 128, 96)


def test_glu_build_3d_mipmaps(compare):
    """gluBuild3DMipmaps scales a 6x5x3 volume to 8x4x4 (libGLU rounds to the nearest power) and builds its chain (the reference
    runs libGLU), drawn minified with trilinear filtering and modulated by the colour."""
    def draw(gl):
        from softgl import glu as softglu
        if gl.__name__.startswith("softgl"):
            glu = softglu
        else:
            from OpenGL import GLU as glu
        gl.glEnable(gl.GL_TEXTURE_3D)
        gl.glBindTexture(gl.GL_TEXTURE_3D, gl.glGenTextures(1))
        vol = volume(6, 5, 3, 5)
        assert glu.gluBuild3DMipmaps(gl.GL_TEXTURE_3D, gl.GL_RGBA, 6, 5, 3, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                                     vol) == 0
        gl.glTexParameteri(gl.GL_TEXTURE_3D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR_MIPMAP_LINEAR)
        gl.glColor3f(0.9, 0.8, 1.0)
        _receding_slice(gl)
    compare(draw, 128, 96)


def test_sub_images_copy_and_unpack_image_height(compare):
    """glTexSubImage3D under GL_UNPACK_IMAGE_HEIGHT / SKIP_IMAGES / SKIP_ROWS, and
    glCopyTexSubImage3D of the framebuffer into one slice, each slice drawn as a strip."""
    def draw(gl):
        ortho(gl, clear=(0.2, 0.3, 0.4))
        gl.glBegin(gl.GL_TRIANGLES)                       # something to copy
        gl.glColor3f(1, 0, 0); gl.glVertex2f(0, 0)
        gl.glColor3f(0, 1, 0); gl.glVertex2f(1, 0)
        gl.glColor3f(0, 0, 1); gl.glVertex2f(0, 1)
        gl.glEnd()
        gl.glColor3f(1, 1, 1)
        gl.glEnable(gl.GL_TEXTURE_3D)
        upload(gl, volume(8, 4, 4, 6), gl.GL_NEAREST, gl.GL_NEAREST, gl.GL_CLAMP_TO_EDGE)
        block = volume(3, 5, 4, 7)                         # 4 images of 5 rows; use rows 1..2 of images 1..2
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.glPixelStorei(gl.GL_UNPACK_IMAGE_HEIGHT, 5)
        gl.glPixelStorei(gl.GL_UNPACK_SKIP_IMAGES, 1)
        gl.glPixelStorei(gl.GL_UNPACK_SKIP_ROWS, 1)
        gl.glTexSubImage3D(gl.GL_TEXTURE_3D, 0, 2, 1, 1, 3, 2, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, block)
        for pname in (gl.GL_UNPACK_IMAGE_HEIGHT, gl.GL_UNPACK_SKIP_IMAGES, gl.GL_UNPACK_SKIP_ROWS):
            gl.glPixelStorei(pname, 0)
        gl.glCopyTexSubImage3D(gl.GL_TEXTURE_3D, 0, 1, 0, 3, 10, 10, 6, 3)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
        for k in range(4):
            r = (k + 0.5) / 4
            y0 = 0.5 + k * 0.12
            slice_quad(gl, 0.3, y0, 0.98, y0 + 0.1, ((0, 0, r), (1, 0, r), (1, 1, r), (0, 1, r)))
    compare(draw)


def test_texgen_r_and_the_texture_matrix_give_r(compare):
    def draw(gl):
        ortho(gl)
        gl.glEnable(gl.GL_TEXTURE_3D)
        upload(gl, volume(4, 4, 8, 8), gl.GL_LINEAR, gl.GL_LINEAR, gl.GL_MIRRORED_REPEAT)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
        gl.glTexGeni(gl.GL_R, gl.GL_TEXTURE_GEN_MODE, gl.GL_OBJECT_LINEAR)
        gl.glTexGenfv(gl.GL_R, gl.GL_OBJECT_PLANE, (1.3, 0.7, 0.0, -0.2))
        gl.glEnable(gl.GL_TEXTURE_GEN_R)
        gl.glMatrixMode(gl.GL_TEXTURE)
        gl.glRotatef(17.0, 0, 0, 1)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        slice_quad(gl, 0.05, 0.05, 0.95, 0.95, ((0, 0, 0), (1.5, 0, 0), (1.5, 1.2, 0), (0, 1.2, 0)))
    compare(draw)


def test_3d_target_has_priority_over_2d_and_an_incomplete_one_gives_way(compare):
    def draw(gl):
        ortho(gl)
        gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 1, 1, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes((255, 0, 0, 255)))
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glEnable(gl.GL_TEXTURE_2D)
        upload(gl, volume(4, 4, 4, 9), gl.GL_NEAREST, gl.GL_NEAREST)
        gl.glEnable(gl.GL_TEXTURE_3D)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
        slice_quad(gl, 0.0, 0.0, 0.5, 1.0, ((0, 0, 0.1), (1, 0, 0.4), (1, 1, 0.9), (0, 1, 0.6)))
        gl.glDisable(gl.GL_TEXTURE_3D)                     # back to the red 2D texture
        slice_quad(gl, 0.5, 0.0, 1.0, 0.5, ((0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)))
        gl.glEnable(gl.GL_TEXTURE_3D)
        gl.glBindTexture(gl.GL_TEXTURE_3D, 0)              # the default 3D texture is incomplete: 2D, as Mesa
        slice_quad(gl, 0.5, 0.5, 1.0, 1.0, ((0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)))
    compare(draw)


# --- state and errors, exact against Mesa --------------------------------------------

def _error_of(gl, call):
    """glGetError after ``call()`` (PyOpenGL raises the code it read, then clears it)."""
    try:
        call()
    except Exception as e:
        if not hasattr(e, "err"):
            raise
        return int(e.err)
    return int(gl.glGetError())


def _state_program(out):
    def draw(gl):
        def err(call):
            return _error_of(gl, call)
        ub, rgba, t3 = gl.GL_UNSIGNED_BYTE, gl.GL_RGBA, gl.GL_TEXTURE_3D
        out["max"] = int(gl.glGetIntegerv(gl.GL_MAX_3D_TEXTURE_SIZE))
        tex = gl.glGenTextures(1)
        gl.glBindTexture(t3, tex)
        out["binding"] = int(gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_3D)) == int(tex)
        out["wrap_r"] = int(gl.glGetTexParameteriv(t3, gl.GL_TEXTURE_WRAP_R))
        gl.glTexParameteri(t3, gl.GL_TEXTURE_WRAP_R, gl.GL_CLAMP_TO_EDGE)
        out["wrap_r set"] = int(gl.glGetTexParameteriv(t3, gl.GL_TEXTURE_WRAP_R))
        out["ok"] = err(lambda: gl.glTexImage3D(t3, 0, gl.GL_RGB, 4, 2, 3, 0, rgba, ub, None))
        out["size"] = [int(gl.glGetTexLevelParameteriv(t3, 0, p))
                       for p in (gl.GL_TEXTURE_WIDTH, gl.GL_TEXTURE_HEIGHT, gl.GL_TEXTURE_DEPTH)]
        out["2d depth"] = int(gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, 0, gl.GL_TEXTURE_DEPTH))
        out["border 2"] = err(lambda: gl.glTexImage3D(t3, 0, rgba, 4, 2, 3, 2, rgba, ub, None))
        out["2d target"] = err(lambda: gl.glTexImage3D(gl.GL_TEXTURE_2D, 0, rgba, 4, 2, 3, 0, rgba, ub, None))
        out["negative depth"] = err(lambda: gl.glTexImage3D(t3, 0, rgba, 4, 2, -1, 0, rgba, ub, None))
        out["too large"] = err(lambda: gl.glTexImage3D(t3, 0, rgba, 4096, 4, 4, 0, rgba, ub, None))
        out["level 12"] = err(lambda: gl.glTexImage3D(t3, 12, rgba, 1, 1, 1, 0, rgba, ub, None))
        out["bad format"] = err(lambda: gl.glTexImage3D(t3, 0, rgba, 4, 4, 4, 0, gl.GL_FLOAT, ub, None))
        out["sub outside"] = err(lambda: gl.glTexSubImage3D(t3, 0, 0, 0, 2, 4, 2, 2, rgba, ub, bytes(64)))
        out["sub no level"] = err(lambda: gl.glTexSubImage3D(t3, 3, 0, 0, 0, 1, 1, 1, rgba, ub, bytes(4)))
        out["sub 2d target"] = err(lambda: gl.glTexSubImage3D(gl.GL_TEXTURE_2D, 0, 0, 0, 0, 1, 1, 1, rgba, ub,
                                                              bytes(4)))
        out["copy outside"] = err(lambda: gl.glCopyTexSubImage3D(t3, 0, 0, 0, 3, 0, 0, 2, 2))
        out["copy ok"] = err(lambda: gl.glCopyTexSubImage3D(t3, 0, 1, 0, 2, 0, 0, 2, 2))
        out["proxy large"] = (err(lambda: gl.glTexImage3D(gl.GL_PROXY_TEXTURE_3D, 0, rgba, 4096, 4, 4, 0, rgba, ub,
                                                          None)),
                              int(gl.glGetTexLevelParameteriv(gl.GL_PROXY_TEXTURE_3D, 0, gl.GL_TEXTURE_WIDTH)))
        out["proxy fits"] = (err(lambda: gl.glTexImage3D(gl.GL_PROXY_TEXTURE_3D, 0, rgba, 64, 32, 16, 0, rgba, ub,
                                                         None)),
                             [int(gl.glGetTexLevelParameteriv(gl.GL_PROXY_TEXTURE_3D, 0, p))
                              for p in (gl.GL_TEXTURE_WIDTH, gl.GL_TEXTURE_HEIGHT, gl.GL_TEXTURE_DEPTH)])
        for dims in ((1024, 1024, 440), (1024, 1024, 448), (2048, 1024, 256)):   # llvmpipe's 2 GiB limit
            out[f"proxy {dims}"] = (err(lambda: gl.glTexImage3D(gl.GL_PROXY_TEXTURE_3D, 0, rgba, *dims, 0, rgba, ub,
                                                                None)),
                                    int(gl.glGetTexLevelParameteriv(gl.GL_PROXY_TEXTURE_3D, 0, gl.GL_TEXTURE_WIDTH)))
        out["luminance 1024^3 proxy"] = (
            err(lambda: gl.glTexImage3D(gl.GL_PROXY_TEXTURE_3D, 0, gl.GL_LUMINANCE, 1024, 1024, 1024, 0, rgba, ub,
                                        None)),
            int(gl.glGetTexLevelParameteriv(gl.GL_PROXY_TEXTURE_3D, 0, gl.GL_TEXTURE_WIDTH)))
        out["2 GiB"] = err(lambda: gl.glTexImage3D(t3, 0, rgba, 2048, 2048, 2048, 0, rgba, ub, None))
        out["2 GiB level"] = int(gl.glGetTexLevelParameteriv(t3, 0, gl.GL_TEXTURE_WIDTH))
        gl.glPixelStorei(gl.GL_UNPACK_IMAGE_HEIGHT, 7)
        gl.glPixelStorei(gl.GL_UNPACK_SKIP_IMAGES, 2)
        out["unpack"] = (int(gl.glGetIntegerv(gl.GL_UNPACK_IMAGE_HEIGHT)),
                         int(gl.glGetIntegerv(gl.GL_UNPACK_SKIP_IMAGES)))
        out["negative skip"] = err(lambda: gl.glPixelStorei(gl.GL_UNPACK_SKIP_IMAGES, -1))
        out["enabled"] = bool(gl.glIsEnabled(t3))
        gl.glEnable(t3)
        out["enabled after"] = bool(gl.glIsEnabled(t3))
        out["last"] = int(gl.glGetError())
    return draw


def _state(GL):
    out = {}
    _state_program(out)(GL)
    return out


def test_state_and_errors_as_mesa(mesa):
    ref, got = answers_on_both(mesa, _state, 8, 8)
    assert got == ref


def test_get_tex_image_reads_a_volume_back():
    """glGetTexImage of a 3D level: the data as given, in GL's order, in PyOpenGL's shape
    (width, height, depth, components)."""
    from softgl import gl
    gl.create_context(4, 4)
    vol = volume(3, 2, 5, 10)
    gl.glBindTexture(gl.GL_TEXTURE_3D, gl.glGenTextures(1))
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage3D(gl.GL_TEXTURE_3D, 0, gl.GL_RGBA, 3, 2, 5, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, vol)
    raw = gl.glGetTexImage(gl.GL_TEXTURE_3D, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    assert np.array_equal(np.frombuffer(raw, np.uint8).reshape(5, 2, 3, 4), vol)
    as_float = gl.glGetTexImage(gl.GL_TEXTURE_3D, 0, gl.GL_RGB, gl.GL_FLOAT)
    assert as_float.shape == (3, 2, 5, 3)
    assert np.allclose(as_float.reshape(5, 2, 3, 3), vol[..., :3] / 255.0)
    packed = gl.glGetTexImage(gl.GL_TEXTURE_3D, 0, gl.GL_RGBA, gl.GL_UNSIGNED_SHORT_4_4_4_4)
    assert packed.shape == (3, 2, 5)           # PyOpenGL's (width, height, depth) for packed types
    gl.glTexImage3D(gl.GL_TEXTURE_3D, 1, gl.GL_RGBA, 3, 2, 5, 0, gl.GL_RGBA, gl.GL_UNSIGNED_SHORT_4_4_4_4,
                    packed.tobytes())
    again = np.frombuffer(gl.glGetTexImage(gl.GL_TEXTURE_3D, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE), np.uint8)
    assert np.abs(again.reshape(5, 2, 3, 4).astype(int) - vol).max() <= 8     # 4 bits a channel
    assert gl.glGetError() == gl.GL_NO_ERROR


def test_display_lists_copy_the_volume_when_compiled(compare):
    """glTexImage3D in a display list reads the client volume when the list is compiled."""
    def draw(gl):
        ortho(gl)
        gl.glEnable(gl.GL_TEXTURE_3D)
        gl.glBindTexture(gl.GL_TEXTURE_3D, gl.glGenTextures(1))
        gl.glTexParameteri(gl.GL_TEXTURE_3D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glTexParameteri(gl.GL_TEXTURE_3D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
        vol = volume(4, 4, 2, 11)
        lst = gl.glGenLists(1)
        gl.glNewList(lst, gl.GL_COMPILE)
        gl.glTexImage3D(gl.GL_TEXTURE_3D, 0, gl.GL_RGBA, 4, 4, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, vol)
        gl.glEndList()
        vol[:] = 0
        gl.glCallList(lst)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
        slice_quad(gl, 0.0, 0.0, 0.5, 1.0, ((0, 0, 0.25), (1, 0, 0.25), (1, 1, 0.25), (0, 1, 0.25)))
        slice_quad(gl, 0.5, 0.0, 1.0, 1.0, ((0, 0, 0.75), (1, 0, 0.75), (1, 1, 0.75), (0, 1, 0.75)))
    compare(draw)


@pytest.mark.parametrize("suffix,dtype", [("ub", np.uint8), ("f", np.float32), ("us", np.uint16), ("b", np.int8)])
def test_typed_names_take_type_and_size_from_the_array(compare, suffix, dtype):
    """PyOpenGL's glTexImage3Dub(target, level, internalformat, border, format, pixels):
    width, height and depth are the array's first three dimensions, the type the suffix's."""
    def draw(gl):
        ortho(gl)
        gl.glEnable(gl.GL_TEXTURE_3D)
        gl.glBindTexture(gl.GL_TEXTURE_3D, gl.glGenTextures(1))
        gl.glTexParameteri(gl.GL_TEXTURE_3D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glTexParameteri(gl.GL_TEXTURE_3D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
        scale = {np.uint8: 1, np.float32: 1 / 255, np.uint16: 257, np.int8: 0.49}[dtype]
        vol = (volume(2, 3, 4, 12).astype(np.float64) * scale).astype(dtype)   # shape (4, 3, 2, 4)
        getattr(gl, "glTexImage3D" + suffix)(gl.GL_TEXTURE_3D, 0, gl.GL_RGBA, 0, gl.GL_RGBA, vol)
        patch = (np.full((1, 2, 1, 4), 180, np.float64) * scale).astype(dtype)
        getattr(gl, "glTexSubImage3D" + suffix)(gl.GL_TEXTURE_3D, 0, 1, 0, 0, gl.GL_RGBA, patch)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
        for k in range(2):
            r = (k + 0.5) / 2
            slice_quad(gl, 0.5 * k, 0.0, 0.5 * k + 0.5, 1.0, ((0, 0, r), (1, 0, r), (1, 1, r), (0, 1, r)))
    compare(draw)
