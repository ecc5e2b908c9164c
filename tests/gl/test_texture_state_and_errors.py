"""Texture state, queries and bad input: GL's error codes, nothing changed by a failing
call, texturing disabled for an incomplete texture, clear errors for bad image files."""
import numpy as np
import pytest

from softgl import gl, glu
import softgl.image


@pytest.fixture
def ctx():
    c = gl.create_context(8, 8)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, 1, 0, 1, -1, 1)
    return c


def _error():
    return gl.glGetError()


def _upload(w=2, h=2, data=None, **kw):
    data = bytes(range(4 * w * h)) if data is None else data
    gl.glTexImage2D(gl.GL_TEXTURE_2D, kw.get("level", 0), kw.get("internal", gl.GL_RGBA), w, h, kw.get("border", 0),
                    kw.get("fmt", gl.GL_RGBA), kw.get("type", gl.GL_UNSIGNED_BYTE), data)


def test_names_objects_and_queries(ctx):
    one = gl.glGenTextures(1)
    many = gl.glGenTextures(3)
    assert isinstance(int(one), int) and len(many) == 3 and len({int(one), *map(int, many)}) == 4
    assert not gl.glIsTexture(one)                 # a name becomes a texture when first bound
    gl.glBindTexture(gl.GL_TEXTURE_2D, one)
    assert gl.glIsTexture(one)
    assert gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_2D) == one
    _upload(4, 2)
    assert gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, 0, gl.GL_TEXTURE_WIDTH) == 4
    assert gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, 0, gl.GL_TEXTURE_HEIGHT) == 2
    assert gl.glGetTexParameteriv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER) == gl.GL_NEAREST_MIPMAP_LINEAR
    assert gl.glGetTexEnviv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE) == gl.GL_MODULATE
    assert gl.texture_memory() == 4 * 2 * 4
    assert list(gl.glAreTexturesResident([one])) == [1]
    gl.glPrioritizeTextures([one], [0.25])
    assert gl.glGetTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_PRIORITY) == pytest.approx(0.25)
    back = np.frombuffer(gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE), np.uint8)
    assert bytes(back) == bytes(range(32))
    gl.glDeleteTextures([one])
    assert not gl.glIsTexture(one) and gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_2D) == 0
    assert gl.texture_memory() == 0
    assert _error() == gl.GL_NO_ERROR


def test_luminance_reads_back_as_red_like_gl(ctx):
    gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    _upload(2, 1, bytes([10, 20, 30, 40, 50, 60]), internal=gl.GL_LUMINANCE, fmt=gl.GL_RGB)
    back = gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    assert list(back) == [10, 0, 0, 255, 40, 0, 0, 255]


@pytest.mark.parametrize("kwargs,code", [
    (dict(fmt=0x1234), gl.GL_INVALID_ENUM),
    (dict(type=0x1234), gl.GL_INVALID_ENUM),
    (dict(internal=0x1234), gl.GL_INVALID_VALUE),
    (dict(level=-1), gl.GL_INVALID_VALUE),
    (dict(border=2), gl.GL_INVALID_VALUE),
    (dict(data=bytes(7)), gl.GL_INVALID_OPERATION),        # shorter than 2 x 2 RGBA
])
def test_bad_tex_image_sets_the_error_and_changes_nothing(ctx, kwargs, code):
    gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
    _upload(1, 1, bytes([1, 2, 3, 4]))
    _upload(2, 2, **kwargs)
    assert _error() == code
    assert gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, 0, gl.GL_TEXTURE_WIDTH) == 1


def test_sizes_over_the_maximum_and_bad_targets(ctx):
    limit = gl.glGetIntegerv(gl.GL_MAX_TEXTURE_SIZE)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, limit + 1, 1, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, None)
    assert _error() == gl.GL_INVALID_VALUE
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, -1, 1, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, None)
    assert _error() == gl.GL_INVALID_VALUE
    gl.glTexImage2D(gl.GL_TEXTURE_1D, 0, gl.GL_RGBA, 1, 1, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, None)
    assert _error() == gl.GL_INVALID_ENUM
    gl.glTexImage2D(gl.GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, gl.GL_RGBA, 2, 4, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, None)
    assert _error() == gl.GL_INVALID_VALUE                  # cube faces are square
    gl.glTexImage2D(gl.GL_PROXY_TEXTURE_2D, 0, gl.GL_RGBA, 64, 64, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, None)
    assert _error() == gl.GL_NO_ERROR and gl.texture_memory() == 0


def test_sub_image_errors(ctx):
    gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
    gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 0, 0, 0, 1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(4))
    assert _error() == gl.GL_INVALID_OPERATION              # no level 0 yet
    _upload(2, 2)
    gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 0, 1, 1, 2, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(16))
    assert _error() == gl.GL_INVALID_VALUE                  # outside the level
    gl.glCopyTexSubImage2D(gl.GL_TEXTURE_2D, 0, 0, 0, 0, 0, 3, 3)
    assert _error() == gl.GL_INVALID_VALUE


@pytest.mark.parametrize("call,code", [
    (lambda: gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_S, gl.GL_LINEAR), gl.GL_INVALID_ENUM),
    (lambda: gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_LINEAR_MIPMAP_LINEAR), gl.GL_INVALID_ENUM),
    (lambda: gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BASE_LEVEL, -1), gl.GL_INVALID_VALUE),
    (lambda: gl.glTexParameterf(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAX_ANISOTROPY_EXT, 0.5), gl.GL_INVALID_VALUE),
    (lambda: gl.glTexParameteri(gl.GL_TEXTURE_3D, gl.GL_TEXTURE_WRAP_R, gl.GL_NEAREST), gl.GL_INVALID_ENUM),
    (lambda: gl.glTexParameteri(gl.GL_TEXTURE_RECTANGLE, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST), gl.GL_INVALID_ENUM),
    (lambda: gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_LINEAR), gl.GL_INVALID_ENUM),
    (lambda: gl.glTexEnvf(gl.GL_TEXTURE_ENV, gl.GL_RGB_SCALE, 3.0), gl.GL_INVALID_VALUE),
    (lambda: gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_SOURCE0_RGB, gl.GL_ONE), gl.GL_INVALID_ENUM),
    (lambda: gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_OPERAND0_ALPHA, gl.GL_SRC_COLOR), gl.GL_INVALID_ENUM),
    (lambda: gl.glTexGeni(gl.GL_R, gl.GL_TEXTURE_GEN_MODE, gl.GL_SPHERE_MAP), gl.GL_INVALID_ENUM),
    (lambda: gl.glTexGeni(gl.GL_Q, gl.GL_TEXTURE_GEN_MODE, gl.GL_REFLECTION_MAP), gl.GL_INVALID_ENUM),
    (lambda: gl.glActiveTexture(gl.GL_TEXTURE0 + 9), gl.GL_INVALID_ENUM),
    (lambda: gl.glGenTextures(-1), gl.GL_INVALID_VALUE),
])
def test_bad_parameters(ctx, call, code):
    before = gl.glGetTexParameteriv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_S)
    call()
    assert _error() == code
    assert gl.glGetTexParameteriv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_S) == before
    assert gl.glGetTexEnviv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE) == gl.GL_MODULATE


def test_binding_a_name_to_another_target(ctx):
    t = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, t)
    gl.glBindTexture(gl.GL_TEXTURE_CUBE_MAP, t)
    assert _error() == gl.GL_INVALID_OPERATION
    assert gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_CUBE_MAP) == 0


def test_texture_calls_inside_begin_end(ctx):
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    gl.glEnd()
    assert _error() == gl.GL_INVALID_OPERATION


def _centre_after_drawing(setup):
    gl.create_context(8, 8)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, 1, 0, 1, -1, 1)
    gl.glColor3f(0.2, 0.4, 0.6)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
    setup()
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glRectf(0, 0, 1, 1)
    return tuple(gl.read_image()[4, 4])


def test_an_incomplete_mipmap_chain_disables_texturing():
    untextured = (51, 102, 153, 255)
    red = bytes([255, 0, 0, 255])
    # the default min filter wants mipmaps; levels 1.. are missing
    assert _centre_after_drawing(lambda: _upload(2, 2, red * 4)) == untextured
    # a level of the wrong size
    def wrong_size():
        _upload(2, 2, red * 4)
        _upload(2, 2, red * 4, level=1)
    assert _centre_after_drawing(wrong_size) == untextured
    # complete once the filter needs no mipmaps
    def no_mipmaps():
        _upload(2, 2, red * 4)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    assert _centre_after_drawing(no_mipmaps) == (255, 0, 0, 255)


def test_glu_build_mipmaps_scales_and_completes():
    def build():
        img = np.random.default_rng(1).integers(0, 256, (3, 5, 4)).astype(np.uint8)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        assert glu.gluBuild2DMipmaps(gl.GL_TEXTURE_2D, gl.GL_RGBA, 5, 3, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img) == 0
        sizes = [(gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, k, gl.GL_TEXTURE_WIDTH),
                  gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, k, gl.GL_TEXTURE_HEIGHT)) for k in range(4)]
        assert sizes == [(4, 4), (2, 2), (1, 1), (0, 0)]     # libGLU's nearestPower: 5 -> 4, 3 -> 4
    assert _centre_after_drawing(build) != (51, 102, 153, 255)     # complete: it textures
    assert glu.gluBuild2DMipmaps(gl.GL_TEXTURE_2D, gl.GL_RGBA, 4, 4, 0x1234, gl.GL_UNSIGNED_BYTE, bytes(64)) \
        == glu.GLU_INVALID_ENUM


def test_image_load_formats_and_orientation(tmp_path):
    from PIL import Image
    rgba = np.zeros((3, 5, 4), np.uint8)
    rgba[0] = (255, 0, 0, 128)          # top row of the file
    rgba[2] = (0, 0, 255, 255)
    for ext in ("png", "tga", "bmp"):
        p = tmp_path / f"t.{ext}"
        Image.fromarray(rgba if ext != "bmp" else rgba[..., :3]).save(p)
        got = softgl.image.load(p)
        assert got.shape[:2] == (3, 5)
        assert tuple(got[-1, 0, :3]) == (255, 0, 0)     # the file's top row is the texture's last
        assert tuple(got[0, 0, :3]) == (0, 0, 255)
        assert got.shape[2] == (3 if ext == "bmp" else 4)
    p = tmp_path / "t.jpg"
    Image.fromarray(rgba[..., :3]).save(p)
    assert softgl.image.load(p, alpha=True).shape == (3, 5, 4)


def test_image_load_bad_files(tmp_path):
    with pytest.raises(FileNotFoundError, match="nothere.png"):
        softgl.image.load(tmp_path / "nothere.png")
    bad = tmp_path / "notes.png"
    bad.write_text("not an image")
    with pytest.raises(ValueError, match="notes.png"):
        softgl.image.load(bad)
    from PIL import Image
    gif = tmp_path / "anim.gif"
    Image.new("RGB", (2, 2)).save(gif)
    with pytest.raises(ValueError, match="GIF"):
        softgl.image.load(gif)
    assert bad.read_text() == "not an image"     # the user's file is untouched
