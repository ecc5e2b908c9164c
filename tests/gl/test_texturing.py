"""Texturing against Mesa llvmpipe: objects, images, wrap and filter modes, mipmaps and
LOD, the texture environment, multitexturing, texgen, cube maps and render-to-texture.

Each test draws the same GL program on both and needs 99.5% of pixels within 2/255.
"""
import numpy as np
import pytest

from .texture_programs import (pattern, checker, make_texture, mip_levels, ortho, quad, floor,
                               textured_sphere, cube_faces)

W, H = 96, 72
WRAPS = ["GL_REPEAT", "GL_MIRRORED_REPEAT", "GL_CLAMP_TO_EDGE", "GL_CLAMP_TO_BORDER", "GL_CLAMP"]
MIN_FILTERS = ["GL_NEAREST", "GL_LINEAR", "GL_NEAREST_MIPMAP_NEAREST", "GL_LINEAR_MIPMAP_NEAREST",
               "GL_NEAREST_MIPMAP_LINEAR", "GL_LINEAR_MIPMAP_LINEAR"]


def replace_env(gl):
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)


# --- wrap modes and filters ----------------------------------------------------------

@pytest.mark.parametrize("wrap", WRAPS)
@pytest.mark.parametrize("filt", ["GL_NEAREST", "GL_LINEAR"])
def test_wrap_modes_on_a_non_power_of_two_texture(compare, wrap, filt):
    def draw(gl):
        ortho(gl)
        gl.glEnable(gl.GL_TEXTURE_2D)
        make_texture(gl, pattern(5, 3), getattr(gl, filt), getattr(gl, filt), getattr(gl, wrap))
        gl.glTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BORDER_COLOR, (1.0, 0.5, 0.0, 1.0))
        replace_env(gl)
        quad(gl, 0.03, 0.04, 0.97, 0.95, uv=(-1.13, -0.87, 2.21, 1.93))
    compare(draw)


def test_wrap_s_and_t_differ(compare):
    def draw(gl):
        ortho(gl)
        gl.glEnable(gl.GL_TEXTURE_2D)
        make_texture(gl, pattern(4, 4, 3), gl.GL_LINEAR, gl.GL_LINEAR)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_S, gl.GL_MIRRORED_REPEAT)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_T, gl.GL_CLAMP_TO_EDGE)
        replace_env(gl)
        quad(gl, 0.02, 0.02, 0.98, 0.98, uv=(-1.07, -0.61, 2.13, 1.77))
    compare(draw)


@pytest.mark.parametrize("min_filter", MIN_FILTERS)
@pytest.mark.parametrize("mag_filter", ["GL_NEAREST", "GL_LINEAR"])
def test_min_and_mag_filters_on_a_receding_floor(compare, min_filter, mag_filter):
    def draw(gl):
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
        img = checker(64, 8)
        size, level = 64, 0
        while size >= 1:   # a checker that fades level by level, so the level shows
            k = 1.0 - 0.12 * level
            lvl = (img[::64 // size, ::64 // size] * k).astype(np.uint8)
            gl.glTexImage2D(gl.GL_TEXTURE_2D, level, gl.GL_RGBA, size, size, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                            np.ascontiguousarray(lvl))
            size //= 2
            level += 1
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, getattr(gl, min_filter))
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, getattr(gl, mag_filter))
        replace_env(gl)
        floor(gl, uv_scale=(1.7, 9.0))
    compare(draw, 128, 96)


def _mip_floor(min_filter, set_lod):
    """The hand-made mip chain (one colour per level) on a receding floor, with ``set_lod(gl)``."""
    def draw(gl):
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
        mip_levels(gl, 64)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, getattr(gl, min_filter))
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
        set_lod(gl)
        replace_env(gl)
        floor(gl, uv_scale=(8.0, 80.0), far=-90.0)
    return draw


@pytest.mark.parametrize("param,value", [
    ("GL_TEXTURE_MIN_LOD", 2.0), ("GL_TEXTURE_MAX_LOD", 1.5), ("GL_TEXTURE_BASE_LEVEL", 2),
    ("GL_TEXTURE_MAX_LEVEL", 2), ("GL_TEXTURE_LOD_BIAS", 1.5), ("GL_TEXTURE_LOD_BIAS", -2.0)])
def test_lod_parameters(compare, param, value):
    def set_lod(gl):
        if isinstance(value, int):
            gl.glTexParameteri(gl.GL_TEXTURE_2D, getattr(gl, param), value)
        else:
            gl.glTexParameterf(gl.GL_TEXTURE_2D, getattr(gl, param), value)
    compare(_mip_floor("GL_NEAREST_MIPMAP_NEAREST", set_lod), 128, 96)


def test_unit_lod_bias(compare):
    def set_lod(gl):
        gl.glTexEnvf(gl.GL_TEXTURE_FILTER_CONTROL, gl.GL_TEXTURE_LOD_BIAS, 1.0)
    compare(_mip_floor("GL_NEAREST_MIPMAP_LINEAR", set_lod), 128, 96)


def test_generated_mipmaps(compare):
    def draw(gl):
        gl.glEnable(gl.GL_TEXTURE_2D)
        t = make_texture(gl, checker(64, 16), gl.GL_LINEAR_MIPMAP_LINEAR, gl.GL_LINEAR)
        gl.glBindTexture(gl.GL_TEXTURE_2D, t)
        gl.glGenerateMipmap(gl.GL_TEXTURE_2D)
        replace_env(gl)
        floor(gl, uv_scale=(3.0, 20.0))
    compare(draw, 128, 96)


def test_generate_mipmap_parameter(compare):
    def draw(gl):
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_GENERATE_MIPMAP, gl.GL_TRUE)
        img = pattern(32, 32, 5, alpha=False)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 32, 32, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR_MIPMAP_NEAREST)
        replace_env(gl)
        floor(gl, uv_scale=(2.0, 12.0))
    compare(draw, 128, 96)


def test_incomplete_texture_disables_the_unit(compare):
    def draw(gl):
        ortho(gl)
        gl.glColor3f(0.2, 0.7, 0.4)
        gl.glEnable(gl.GL_TEXTURE_2D)
        # the default min filter needs mipmaps: one level only is incomplete
        gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 4, 4, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, pattern(4, 4))
        quad(gl, 0.1, 0.1, 0.5, 0.9)
        # a chain with a wrongly sized level is incomplete too
        gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 4, 4, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, pattern(4, 4))
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 1, gl.GL_RGBA, 1, 1, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, pattern(1, 1))
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 2, gl.GL_RGBA, 1, 1, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, pattern(1, 1))
        quad(gl, 0.55, 0.1, 0.95, 0.9)
    compare(draw)


def _aniso_floor(aniso):
    def draw(gl):
        gl.glEnable(gl.GL_TEXTURE_2D)
        t = make_texture(gl, checker(64, 16), gl.GL_LINEAR_MIPMAP_LINEAR, gl.GL_LINEAR)
        gl.glBindTexture(gl.GL_TEXTURE_2D, t)
        gl.glGenerateMipmap(gl.GL_TEXTURE_2D)
        gl.glTexParameterf(gl.GL_TEXTURE_2D, 0x84FE, aniso)   # GL_TEXTURE_MAX_ANISOTROPY_EXT
        replace_env(gl)
        floor(gl, uv_scale=(3.0, 20.0))
    return draw


def test_anisotropy_one_is_trilinear(compare):
    compare(_aniso_floor(1.0), 128, 96)


@pytest.mark.parametrize("aniso", [4.0, 16.0])
def test_anisotropic_filtering_sharpens_like_mesa(mesa, aniso):
    """llvmpipe weights its anisotropic probes with its own filter table and softgl takes
    the EXT spec's evenly spaced samples, so the images differ in detail (softgl's is
    about 3/255 from Mesa's on average in the far rows); both move the same way from
    trilinear: softgl's anisotropic image is closer to Mesa's anisotropic image than to
    Mesa's trilinear one, and keeps more contrast in the distance than trilinear."""
    from ..conftest import render_softgl
    mesa_aniso, mesa_tri = mesa.render(_aniso_floor(aniso), 128, 96), mesa.render(_aniso_floor(1.0), 128, 96)
    ours = render_softgl(_aniso_floor(aniso), 128, 96).astype(int)
    ours_tri = render_softgl(_aniso_floor(1.0), 128, 96).astype(int)
    far = slice(49, 66)   # rows of the far floor, where the footprint is most anisotropic
    d_aniso = np.abs(ours[far] - mesa_aniso[far]).mean()
    assert d_aniso < np.abs(ours[far] - mesa_tri[far]).mean()
    assert ours[far, :, :3].std() > ours_tri[far, :, :3].std()


def test_one_d_texture(compare):
    def draw(gl):
        ortho(gl)
        gl.glEnable(gl.GL_TEXTURE_1D)
        make_texture(gl, pattern(7, 1, 2), gl.GL_LINEAR, gl.GL_LINEAR, gl.GL_MIRRORED_REPEAT, target=gl.GL_TEXTURE_1D)
        replace_env(gl)
        quad(gl, 0.05, 0.05, 0.95, 0.95, uv=(-0.9, 0.0, 2.3, 1.0))
    compare(draw)


# --- images and formats ----------------------------------------------------------------

@pytest.mark.parametrize("internal", ["GL_ALPHA", "GL_LUMINANCE", "GL_LUMINANCE_ALPHA", "GL_INTENSITY", "GL_RGB",
                                      "GL_RGBA", "GL_RGBA8", "GL_LUMINANCE8_ALPHA8", 1, 2, 3, 4])
def test_internal_formats(compare, internal):
    def draw(gl):
        ortho(gl, clear=(0.3, 0.1, 0.5))
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        gl.glColor4f(0.9, 0.6, 0.3, 0.8)
        gl.glEnable(gl.GL_TEXTURE_2D)
        fmt = getattr(gl, internal) if isinstance(internal, str) else internal
        make_texture(gl, pattern(6, 5, 7), internal=fmt)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
        quad(gl, 0.05, 0.05, 0.95, 0.95)
    compare(draw)


@pytest.mark.parametrize("fmt", ["GL_RGB", "GL_BGR", "GL_BGRA", "GL_LUMINANCE", "GL_ALPHA", "GL_LUMINANCE_ALPHA"])
@pytest.mark.parametrize("gltype", ["GL_UNSIGNED_BYTE", "GL_FLOAT"])
def test_external_formats_and_types(compare, fmt, gltype):
    comps = {"GL_RGB": 3, "GL_BGR": 3, "GL_BGRA": 4, "GL_LUMINANCE": 1, "GL_ALPHA": 1, "GL_LUMINANCE_ALPHA": 2}[fmt]
    data = pattern(5, 5, 9)[..., :comps]

    def draw(gl):
        ortho(gl)
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        pixels = data if gltype == "GL_UNSIGNED_BYTE" else (data / 255.0).astype(np.float32)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 5, 5, 0, getattr(gl, fmt), getattr(gl, gltype), pixels)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
        replace_env(gl)
        quad(gl, 0.05, 0.05, 0.95, 0.95)
    compare(draw)


def test_unpack_alignment_row_length_and_skips(compare):
    raw = np.random.default_rng(4).integers(0, 256, 4000).astype(np.uint8).tobytes()

    def draw(gl):
        ortho(gl)
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 8)
        gl.glPixelStorei(gl.GL_UNPACK_ROW_LENGTH, 9)
        gl.glPixelStorei(gl.GL_UNPACK_SKIP_ROWS, 2)
        gl.glPixelStorei(gl.GL_UNPACK_SKIP_PIXELS, 3)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 5, 3, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, raw)
        gl.glPixelStorei(gl.GL_UNPACK_ROW_LENGTH, 0)
        gl.glPixelStorei(gl.GL_UNPACK_SKIP_ROWS, 0)
        gl.glPixelStorei(gl.GL_UNPACK_SKIP_PIXELS, 0)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
        replace_env(gl)
        quad(gl, 0.05, 0.05, 0.95, 0.95)
    compare(draw)


def test_sub_image_and_copy_from_the_framebuffer(compare):
    def draw(gl):
        # render something, copy it into a texture, then draw the texture
        ortho(gl, clear=(0.0, 0.0, 0.3))
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor3f(1, 0, 0); gl.glVertex2f(0.1, 0.1)
        gl.glColor3f(0, 1, 0); gl.glVertex2f(0.9, 0.2)
        gl.glColor3f(1, 1, 0); gl.glVertex2f(0.4, 0.9)
        gl.glEnd()
        gl.glEnable(gl.GL_TEXTURE_2D)
        t = gl.glGenTextures(1)
        gl.glBindTexture(gl.GL_TEXTURE_2D, t)
        gl.glCopyTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 8, 4, 64, 48, 0)
        gl.glCopyTexSubImage2D(gl.GL_TEXTURE_2D, 0, 40, 30, 0, 0, 16, 12)
        gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 0, 2, 3, 6, 5, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, pattern(6, 5, 11))
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        replace_env(gl)
        gl.glColor3f(1, 1, 1)
        quad(gl, 0.043, 0.052, 0.951, 0.947)   # no pixel centre exactly on a texel edge
    compare(draw)


def test_texture_objects_rebind_and_delete(compare):
    def draw(gl):
        ortho(gl)
        gl.glEnable(gl.GL_TEXTURE_2D)
        a = make_texture(gl, checker(8, 2))
        b = make_texture(gl, pattern(4, 4, 1))
        replace_env(gl)
        gl.glBindTexture(gl.GL_TEXTURE_2D, a)
        quad(gl, 0.05, 0.05, 0.45, 0.95)
        gl.glBindTexture(gl.GL_TEXTURE_2D, b)
        quad(gl, 0.55, 0.05, 0.95, 0.45)
        gl.glDeleteTextures([b])   # unbinds: the default texture (no image) is incomplete
        quad(gl, 0.55, 0.55, 0.95, 0.95)
    compare(draw)


# --- texture environment -------------------------------------------------------------

@pytest.mark.parametrize("internal", ["GL_ALPHA", "GL_LUMINANCE", "GL_LUMINANCE_ALPHA", "GL_INTENSITY", "GL_RGB",
                                      "GL_RGBA"])
def test_texture_environment_modes_for_each_base_format(compare, internal):
    def draw(gl):
        ortho(gl, 0, 5, 0, 1, clear=(0.2, 0.2, 0.2))
        gl.glEnable(gl.GL_BLEND)   # so the result's alpha shows as well
        gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        gl.glEnable(gl.GL_TEXTURE_2D)
        make_texture(gl, pattern(4, 4, 2), internal=getattr(gl, internal))
        gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, (0.1, 0.8, 0.3, 0.6))
        for k, mode in enumerate(["GL_REPLACE", "GL_MODULATE", "GL_DECAL", "GL_BLEND", "GL_ADD"]):
            gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, getattr(gl, mode))
            gl.glBegin(gl.GL_QUADS)
            gl.glColor4f(0.9, 0.4, 0.2, 0.7); gl.glTexCoord2f(0, 0); gl.glVertex2f(k + 0.05, 0.05)
            gl.glColor4f(0.2, 0.5, 0.9, 0.9); gl.glTexCoord2f(1, 0); gl.glVertex2f(k + 0.95, 0.05)
            gl.glColor4f(0.5, 0.9, 0.4, 0.5); gl.glTexCoord2f(1, 1); gl.glVertex2f(k + 0.95, 0.95)
            gl.glColor4f(0.8, 0.8, 0.8, 1.0); gl.glTexCoord2f(0, 1); gl.glVertex2f(k + 0.05, 0.95)
            gl.glEnd()
    compare(draw, 160, 48)


def _coloured_textured_quad(gl):
    """A quad whose corners differ in colour and alpha, texture coordinates 0..1."""
    gl.glBegin(gl.GL_QUADS)
    gl.glColor4f(0.9, 0.3, 0.1, 0.2); gl.glTexCoord2f(0, 0); gl.glVertex2f(0.05, 0.05)
    gl.glColor4f(0.1, 0.6, 0.9, 0.6); gl.glTexCoord2f(1, 0); gl.glVertex2f(0.95, 0.05)
    gl.glColor4f(0.5, 0.9, 0.3, 1.0); gl.glTexCoord2f(1, 1); gl.glVertex2f(0.95, 0.95)
    gl.glColor4f(0.7, 0.7, 0.7, 0.4); gl.glTexCoord2f(0, 1); gl.glVertex2f(0.05, 0.95)
    gl.glEnd()


COMBINE_CASES = [
    ("GL_REPLACE", ("GL_TEXTURE", "GL_PREVIOUS", "GL_CONSTANT"), ("GL_SRC_COLOR",) * 3, 1.0),
    ("GL_MODULATE", ("GL_TEXTURE", "GL_PRIMARY_COLOR", "GL_CONSTANT"), ("GL_ONE_MINUS_SRC_COLOR", "GL_SRC_COLOR", "GL_SRC_ALPHA"), 2.0),
    ("GL_ADD", ("GL_TEXTURE", "GL_CONSTANT", "GL_PREVIOUS"), ("GL_SRC_COLOR", "GL_SRC_ALPHA", "GL_SRC_COLOR"), 1.0),
    ("GL_ADD_SIGNED", ("GL_TEXTURE", "GL_PREVIOUS", "GL_CONSTANT"), ("GL_SRC_COLOR", "GL_ONE_MINUS_SRC_ALPHA", "GL_SRC_COLOR"), 2.0),
    ("GL_INTERPOLATE", ("GL_TEXTURE", "GL_CONSTANT", "GL_PRIMARY_COLOR"), ("GL_SRC_COLOR", "GL_SRC_COLOR", "GL_SRC_ALPHA"), 1.0),
    # a scale of 4 would amplify llvmpipe's 8-bit filtering to 4/255; the analytic test checks 4
    ("GL_SUBTRACT", ("GL_TEXTURE", "GL_PRIMARY_COLOR", "GL_CONSTANT"), ("GL_SRC_COLOR", "GL_SRC_COLOR", "GL_SRC_COLOR"), 2.0),
    ("GL_DOT3_RGB", ("GL_TEXTURE", "GL_CONSTANT", "GL_PREVIOUS"), ("GL_SRC_COLOR",) * 3, 1.0),
    ("GL_DOT3_RGBA", ("GL_TEXTURE", "GL_PRIMARY_COLOR", "GL_PREVIOUS"), ("GL_SRC_COLOR",) * 3, 1.0),
]


@pytest.mark.parametrize("mode,sources,operands,scale", COMBINE_CASES, ids=[c[0] for c in COMBINE_CASES])
def test_combine_rgb_modes(compare, mode, sources, operands, scale):
    def draw(gl):
        ortho(gl, clear=(0.2, 0.2, 0.2))
        gl.glEnable(gl.GL_TEXTURE_2D)
        make_texture(gl, pattern(4, 4, 8), gl.GL_LINEAR, gl.GL_LINEAR)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_COMBINE)
        gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, (0.7, 0.2, 0.45, 0.35))
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_COMBINE_RGB, getattr(gl, mode))
        for k in range(3):
            gl.glTexEnvi(gl.GL_TEXTURE_ENV, getattr(gl, f"GL_SOURCE{k}_RGB"), getattr(gl, sources[k]))
            gl.glTexEnvi(gl.GL_TEXTURE_ENV, getattr(gl, f"GL_OPERAND{k}_RGB"), getattr(gl, operands[k]))
        gl.glTexEnvf(gl.GL_TEXTURE_ENV, gl.GL_RGB_SCALE, scale)
        _coloured_textured_quad(gl)
    compare(draw)


@pytest.mark.parametrize("mode", ["GL_REPLACE", "GL_MODULATE", "GL_ADD", "GL_ADD_SIGNED", "GL_INTERPOLATE",
                                  "GL_SUBTRACT"])
def test_combine_alpha_modes(compare, mode):
    def draw(gl):
        ortho(gl, clear=(0.1, 0.3, 0.2))
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        gl.glEnable(gl.GL_TEXTURE_2D)
        make_texture(gl, pattern(4, 4, 6), gl.GL_LINEAR, gl.GL_LINEAR)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_COMBINE)
        gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, (0.7, 0.2, 0.45, 0.35))
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_COMBINE_RGB, gl.GL_MODULATE)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_COMBINE_ALPHA, getattr(gl, mode))
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_SOURCE0_ALPHA, gl.GL_TEXTURE)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_SOURCE1_ALPHA, gl.GL_PRIMARY_COLOR)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_SOURCE2_ALPHA, gl.GL_CONSTANT)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_OPERAND1_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        gl.glTexEnvf(gl.GL_TEXTURE_ENV, gl.GL_ALPHA_SCALE, 2.0)
        _coloured_textured_quad(gl)
    compare(draw)


# --- multitexturing --------------------------------------------------------------------

def test_four_units_with_their_own_environments_and_matrices(compare):
    def draw(gl):
        ortho(gl)
        gl.glColor3f(0.9, 0.85, 0.8)
        images = [checker(16, 4), pattern(4, 4, 1, alpha=False), pattern(8, 2, 3), pattern(3, 3, 4)]
        envs = ["GL_MODULATE", "GL_ADD", "GL_DECAL", "GL_BLEND"]
        for u in range(4):
            gl.glActiveTexture(gl.GL_TEXTURE0 + u)
            gl.glEnable(gl.GL_TEXTURE_2D)
            make_texture(gl, images[u], gl.GL_LINEAR if u % 2 else gl.GL_NEAREST, gl.GL_LINEAR if u % 2 else gl.GL_NEAREST)
            gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, getattr(gl, envs[u]))
            gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, (0.2, 0.3 * u, 0.9, 1.0))
            gl.glMatrixMode(gl.GL_TEXTURE)
            gl.glLoadIdentity()
            gl.glRotatef(15 * u, 0, 0, 1)
            gl.glScalef(1 + 0.3 * u, 1, 1)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glBegin(gl.GL_QUADS)
        for s, t, x, y in ((0, 0, 0.05, 0.05), (1, 0, 0.95, 0.05), (1, 1, 0.95, 0.95), (0, 1, 0.05, 0.95)):
            for u in range(4):
                gl.glMultiTexCoord2f(gl.GL_TEXTURE0 + u, s * (1 + u) * 0.7, t * (2 - 0.3 * u))
            gl.glVertex2f(x, y)
        gl.glEnd()
    compare(draw)


def test_multitexture_arrays_and_crossbar(compare):
    n = 12
    xy = np.array([(x, y) for y in np.linspace(0.05, 0.95, n) for x in np.linspace(0.05, 0.95, n)], np.float32)
    uv0 = (xy * 2.3).astype(np.float32)
    uv1 = (1 - xy).astype(np.float32)
    idx = np.array([[i * n + j, i * n + j + 1, (i + 1) * n + j + 1, (i + 1) * n + j]
                    for i in range(n - 1) for j in range(n - 1)], np.uint32).reshape(-1)

    def draw(gl):
        ortho(gl)
        for u, img in ((0, checker(8, 2)), (1, pattern(4, 4, 5))):
            gl.glActiveTexture(gl.GL_TEXTURE0 + u)
            gl.glEnable(gl.GL_TEXTURE_2D)
            make_texture(gl, img, gl.GL_LINEAR, gl.GL_LINEAR)
        # unit 1 combines unit 0's texel with its own (ARB_texture_env_crossbar)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_COMBINE)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_COMBINE_RGB, gl.GL_INTERPOLATE)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_SOURCE0_RGB, gl.GL_TEXTURE0)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_SOURCE1_RGB, gl.GL_TEXTURE)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_SOURCE2_RGB, gl.GL_TEXTURE1)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_OPERAND2_RGB, gl.GL_SRC_ALPHA)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, xy)
        for u, uv in ((0, uv0), (1, uv1)):
            gl.glClientActiveTexture(gl.GL_TEXTURE0 + u)
            gl.glEnableClientState(gl.GL_TEXTURE_COORD_ARRAY)
            gl.glTexCoordPointer(2, gl.GL_FLOAT, 0, uv)
        gl.glDrawElements(gl.GL_QUADS, len(idx), gl.GL_UNSIGNED_INT, idx)
    compare(draw)


# --- texture coordinates: texgen, projective, cube maps -------------------------------------

@pytest.mark.parametrize("mode", ["GL_OBJECT_LINEAR", "GL_EYE_LINEAR"])
def test_linear_texgen(compare, mode):
    def draw(gl):
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glRotatef(20, 0, 0, 1)          # the eye plane is taken through this matrix
        gl.glEnable(gl.GL_TEXTURE_2D)
        make_texture(gl, checker(8, 4), gl.GL_NEAREST, gl.GL_NEAREST)
        pname = gl.GL_OBJECT_PLANE if mode == "GL_OBJECT_LINEAR" else gl.GL_EYE_PLANE
        for coord, plane in ((gl.GL_S, (1.3, 0.2, 0.1, 0.05)), (gl.GL_T, (0.1, 0.9, 0.4, 0.1))):
            gl.glTexGeni(coord, gl.GL_TEXTURE_GEN_MODE, getattr(gl, mode))
            gl.glTexGenfv(coord, pname, plane)
        gl.glEnable(gl.GL_TEXTURE_GEN_S)
        gl.glEnable(gl.GL_TEXTURE_GEN_T)
        replace_env(gl)
        textured_sphere(gl)
    compare(draw)


def test_sphere_map(compare):
    def draw(gl):
        gl.glEnable(gl.GL_TEXTURE_2D)
        make_texture(gl, pattern(16, 16, 12, alpha=False), gl.GL_LINEAR, gl.GL_LINEAR)
        for coord in (gl.GL_S, gl.GL_T):
            gl.glTexGeni(coord, gl.GL_TEXTURE_GEN_MODE, gl.GL_SPHERE_MAP)
        gl.glEnable(gl.GL_TEXTURE_GEN_S)
        gl.glEnable(gl.GL_TEXTURE_GEN_T)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
        textured_sphere(gl)
    compare(draw)


@pytest.mark.parametrize("mode", ["GL_REFLECTION_MAP", "GL_NORMAL_MAP"])
def test_cube_map_environment(compare, mode):
    def draw(gl):
        gl.glEnable(gl.GL_TEXTURE_CUBE_MAP)
        gl.glBindTexture(gl.GL_TEXTURE_CUBE_MAP, gl.glGenTextures(1))
        for k, img in enumerate(cube_faces(8)):
            gl.glTexImage2D(gl.GL_TEXTURE_CUBE_MAP_POSITIVE_X + k, 0, gl.GL_RGBA, 8, 8, 0, gl.GL_RGBA,
                            gl.GL_UNSIGNED_BYTE, img)
        gl.glTexParameteri(gl.GL_TEXTURE_CUBE_MAP, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glTexParameteri(gl.GL_TEXTURE_CUBE_MAP, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
        gl.glTexParameteri(gl.GL_TEXTURE_CUBE_MAP, gl.GL_TEXTURE_WRAP_S, gl.GL_CLAMP_TO_EDGE)
        gl.glTexParameteri(gl.GL_TEXTURE_CUBE_MAP, gl.GL_TEXTURE_WRAP_T, gl.GL_CLAMP_TO_EDGE)
        for coord in (gl.GL_S, gl.GL_T, gl.GL_R):
            gl.glTexGeni(coord, gl.GL_TEXTURE_GEN_MODE, getattr(gl, mode))
        for cap in (gl.GL_TEXTURE_GEN_S, gl.GL_TEXTURE_GEN_T, gl.GL_TEXTURE_GEN_R):
            gl.glEnable(cap)
        replace_env(gl)
        textured_sphere(gl)
    compare(draw)


def test_cube_map_with_explicit_directions_and_linear_filter(compare):
    def draw(gl):
        ortho(gl, -1, 1, -1, 1)
        gl.glEnable(gl.GL_TEXTURE_CUBE_MAP)
        gl.glBindTexture(gl.GL_TEXTURE_CUBE_MAP, gl.glGenTextures(1))
        for k, img in enumerate(cube_faces(4)):
            gl.glTexImage2D(gl.GL_TEXTURE_CUBE_MAP_POSITIVE_X + k, 0, gl.GL_RGB, 4, 4, 0, gl.GL_RGBA,
                            gl.GL_UNSIGNED_BYTE, img)
        gl.glTexParameteri(gl.GL_TEXTURE_CUBE_MAP, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR)
        gl.glTexParameteri(gl.GL_TEXTURE_CUBE_MAP, gl.GL_TEXTURE_MAG_FILTER, gl.GL_LINEAR)
        for wrap in (gl.GL_TEXTURE_WRAP_S, gl.GL_TEXTURE_WRAP_T):
            gl.glTexParameteri(gl.GL_TEXTURE_CUBE_MAP, wrap, gl.GL_CLAMP_TO_EDGE)
        replace_env(gl)
        n = 8
        for i in range(n):
            gl.glBegin(gl.GL_QUAD_STRIP)
            for j in range(n + 1):
                for k in (i, i + 1):
                    a, b = -1 + 2 * j / n, -1 + 2 * k / n
                    gl.glTexCoord3f(a * 1.7, b * 1.3, 0.6 - a * b)
                    gl.glVertex2f(a, b)
            gl.glEnd()
    compare(draw)


def test_projective_texturing_through_q(compare):
    def draw(gl):
        ortho(gl)
        gl.glEnable(gl.GL_TEXTURE_2D)
        make_texture(gl, checker(8, 4), gl.GL_NEAREST, gl.GL_NEAREST)
        replace_env(gl)
        gl.glBegin(gl.GL_QUADS)
        for s, t, q, x, y in ((0, 0, 1.0, 0.05, 0.05), (3.0, 0, 3.0, 0.95, 0.05), (3.0, 3.0, 3.0, 0.95, 0.95),
                              (0, 1.0, 1.0, 0.05, 0.95)):
            gl.glTexCoord4f(s, t, 0.0, q)
            gl.glVertex2f(x, y)
        gl.glEnd()
    compare(draw)


def test_texture_matrix_and_perspective_correction(compare):
    def draw(gl):
        gl.glMatrixMode(gl.GL_TEXTURE)
        gl.glLoadIdentity()
        gl.glTranslatef(0.5, 0.5, 0)
        gl.glRotatef(30, 0, 0, 1)
        gl.glScalef(2.0, 3.0, 1.0)
        gl.glEnable(gl.GL_TEXTURE_2D)
        make_texture(gl, checker(8, 4), gl.GL_NEAREST, gl.GL_NEAREST)
        replace_env(gl)
        floor(gl, uv_scale=(1.0, 4.0), far=-20.0)
    compare(draw, 128, 96)


def test_textured_lines_and_points(compare):
    def draw(gl):
        ortho(gl)
        gl.glEnable(gl.GL_TEXTURE_2D)
        make_texture(gl, pattern(8, 8, 13, alpha=False), gl.GL_NEAREST, gl.GL_NEAREST)
        replace_env(gl)
        gl.glLineWidth(3.0)
        gl.glBegin(gl.GL_LINES)
        for k in range(6):
            gl.glTexCoord2f(0.05, 0.1 * k); gl.glVertex2f(0.05, 0.1 + 0.13 * k)
            gl.glTexCoord2f(0.93, 0.1 * k + 0.4); gl.glVertex2f(0.95, 0.15 + 0.12 * k)
        gl.glEnd()
        gl.glPointSize(5.0)
        gl.glBegin(gl.GL_POINTS)
        for k in range(8):
            gl.glTexCoord2f(k / 8 + 0.03, 0.6); gl.glVertex2f(0.1 + 0.1 * k, 0.9)
        gl.glEnd()
    compare(draw)


def test_textured_lit_fogged_scene_with_separate_specular(compare):
    def draw(gl):
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (1, 1, 1, 1))
        gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 30)
        gl.glEnable(gl.GL_FOG)
        gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINEAR)
        gl.glFogf(gl.GL_FOG_START, 3.0)
        gl.glFogf(gl.GL_FOG_END, 6.0)
        gl.glFogfv(gl.GL_FOG_COLOR, (0.3, 0.3, 0.4, 1))
        gl.glEnable(gl.GL_TEXTURE_2D)
        t = make_texture(gl, checker(32, 8), gl.GL_LINEAR_MIPMAP_LINEAR, gl.GL_LINEAR)
        gl.glBindTexture(gl.GL_TEXTURE_2D, t)
        gl.glGenerateMipmap(gl.GL_TEXTURE_2D)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
        textured_sphere(gl)
    compare(draw)


@pytest.mark.parametrize("fog_mode", ["GL_LINEAR", "GL_EXP"])
def test_colour_sum_above_one_is_clamped_after_fog(compare, fog_mode):
    """Texel 0.8 x lit 1.0 plus a secondary colour of 0.6 sums to 1.4; llvmpipe fogs that
    sum and clamps afterwards, so half fog to black gives 0.7, not the 0.5 of clamping first."""
    def draw(gl):
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
        gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0, 0, 0, 1))
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, (0.6, 0.6, 0.6, 1))
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (1, 1, 1, 1))
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (1, 1, 1, 1))
        gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 0)
        gl.glEnable(gl.GL_FOG)
        gl.glFogi(gl.GL_FOG_MODE, getattr(gl, fog_mode))
        gl.glFogf(gl.GL_FOG_START, 0.0)
        gl.glFogf(gl.GL_FOG_END, 4.0)
        gl.glFogf(gl.GL_FOG_DENSITY, np.log(2) / 2)
        gl.glFogfv(gl.GL_FOG_COLOR, (0, 0, 0, 1))
        gl.glEnable(gl.GL_TEXTURE_2D)
        img = np.full((4, 4, 3), 204, np.uint8)
        img[0, 0] = 0                                       # the reference must not be one flat colour
        gl.glBindTexture(gl.GL_TEXTURE_2D, make_texture(gl, img, gl.GL_NEAREST, gl.GL_NEAREST, internal=gl.GL_RGB,
                                                        fmt=gl.GL_RGB))
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glFrustum(-1, 1, -1, 1, 1, 10)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glNormal3f(0, 0, 1)
        gl.glBegin(gl.GL_QUADS)                             # at z_eye = -2: f = 0.5 for both modes
        for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
            gl.glTexCoord2f(s, t)
            gl.glVertex3f(4 * s - 2, 4 * t - 2, -2)
        gl.glEnd()
    ref, got = compare(draw)
    assert abs(int(got[36, 60, 0]) - 179) <= 1              # (0.8 + 0.6) * 0.5 = 0.7


def test_display_lists_copy_texture_images_when_compiled(compare):
    def draw(gl):
        ortho(gl)
        img = pattern(4, 4, 21, alpha=False)
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
        replace_env(gl)
        lst = gl.glGenLists(1)
        gl.glNewList(lst, gl.GL_COMPILE)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 4, 4, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img)
        quad(gl, 0.05, 0.05, 0.95, 0.95)
        gl.glEndList()
        img[...] = 0                    # changes after compiling do not reach the list
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 8)
        gl.glCallList(lst)
    compare(draw)
