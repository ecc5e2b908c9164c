"""Compressed textures (softgl.gl.compressed): S3TC and RGTC decoded as Mesa llvmpipe decodes
them, drawn as it draws them, and its errors."""
import numpy as np
import pytest

from softgl import gl
from softgl.gl import compressed as C

from .programs import error_code, setup_2d

FORMATS = {
    "DXT1 RGB": C.GL_COMPRESSED_RGB_S3TC_DXT1_EXT, "DXT1 RGBA": C.GL_COMPRESSED_RGBA_S3TC_DXT1_EXT,
    "DXT3": C.GL_COMPRESSED_RGBA_S3TC_DXT3_EXT, "DXT5": C.GL_COMPRESSED_RGBA_S3TC_DXT5_EXT,
    "RGTC1": C.GL_COMPRESSED_RED_RGTC1, "signed RGTC1": C.GL_COMPRESSED_SIGNED_RED_RGTC1,
    "RGTC2": C.GL_COMPRESSED_RG_RGTC2, "signed RGTC2": C.GL_COMPRESSED_SIGNED_RG_RGTC2,
}


def random_blocks(fmt, width, height, seed=1):
    """Random compressed data, with both orderings of each block's two end points (the
    4-colour and 3-colour DXT1 modes, the 8- and 6-value alpha ramps)."""
    rng = np.random.default_rng(seed)
    return rng.integers(0, 256, C.image_size(fmt, width, height), dtype=np.uint8).tobytes()


def _upload(GL, fmt, width, height, data):
    tex = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
    GL.glCompressedTexImage2D(GL.GL_TEXTURE_2D, 0, fmt, width, height, 0, data)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST)


def read_back(GL, fmt, width, height, data):
    _upload(GL, fmt, width, height, data)
    GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
    img = GL.glGetTexImage(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
    return np.frombuffer(bytes(img) if not isinstance(img, np.ndarray) else img.tobytes(),
                         np.uint8).reshape(height, width, 4)


@pytest.mark.parametrize("name", FORMATS)
def test_decoded_texels_match_mesa(mesa, name):
    fmt = FORMATS[name]
    data = random_blocks(fmt, 16, 12)
    expected = []
    mesa.render(lambda GL: expected.append(read_back(GL, fmt, 16, 12, data)), 4, 4)
    gl.create_context(4, 4)
    got = read_back(gl, fmt, 16, 12, data)
    d = np.abs(got.astype(int) - expected[0].astype(int))
    # llvmpipe reads a compressed image back through its sampler, whose fixed-point
    # interpolation is off the exact ramp by up to 1/255, and by up to 2/255 for the
    # signed formats (a step of the -127..127 scale)
    assert d.max() <= (2 if name.startswith("signed") else 1), (name, d.max(), int((d > 1).sum()))
    assert len(np.unique(got.reshape(-1, 4), axis=0)) > 20


def test_a_compressed_texture_draws_as_mesa_draws_it(compare):
    fmt = C.GL_COMPRESSED_RGBA_S3TC_DXT5_EXT
    data = random_blocks(fmt, 8, 8, seed=5)

    def draw(GL):
        setup_2d(GL, clear=(0.2, 0.2, 0.3))
        _upload(GL, fmt, 8, 8, data)
        GL.glEnable(GL.GL_TEXTURE_2D)
        GL.glEnable(GL.GL_BLEND)
        GL.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA)
        GL.glBegin(GL.GL_QUADS)
        for s, t, x, y in ((0, 0, 8, 4), (1, 0, 88, 4), (1, 1, 88, 68), (0, 1, 8, 68)):
            GL.glTexCoord2f(s, t)
            GL.glVertex2f(x, y)
        GL.glEnd()
        GL.glDisable(GL.GL_TEXTURE_2D)
        GL.glDisable(GL.GL_BLEND)
    compare(draw)


def compressed_error_script(GL):
    dxt1, rgtc1 = C.GL_COMPRESSED_RGB_S3TC_DXT1_EXT, C.GL_COMPRESSED_RED_RGTC1
    block = bytes(8)
    GL.glBindTexture(GL.GL_TEXTURE_2D, GL.glGenTextures(1))
    steps = [
        ("dxt1", GL.glCompressedTexImage2D, GL.GL_TEXTURE_2D, 0, dxt1, 4, 4, 0, block),
        ("a size that is not the format's", GL.glCompressedTexImage2D, GL.GL_TEXTURE_2D, 0, dxt1, 4, 4, 0, block[:7]),
        ("a border", GL.glCompressedTexImage2D, GL.GL_TEXTURE_2D, 0, dxt1, 4, 4, 1, block),
        ("an uncompressed format", GL.glCompressedTexImage2D, GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, 4, 4, 0, block),
        ("a generic format", GL.glCompressedTexImage2D, GL.GL_TEXTURE_2D, 0, GL.GL_COMPRESSED_RGBA, 4, 4, 0, block),
        ("1D", GL.glCompressedTexImage1D, GL.GL_TEXTURE_1D, 0, dxt1, 4, 0, block),
        ("a bad target", GL.glCompressedTexImage2D, GL.GL_TEXTURE_1D, 0, dxt1, 4, 4, 0, block),
        ("rgtc1 8x8", GL.glCompressedTexImage2D, GL.GL_TEXTURE_2D, 0, rgtc1, 8, 8, 0, bytes(32)),
        ("sub image", GL.glCompressedTexSubImage2D, GL.GL_TEXTURE_2D, 0, 4, 0, 4, 4, rgtc1, block),
        ("sub image not block aligned", GL.glCompressedTexSubImage2D, GL.GL_TEXTURE_2D, 0, 1, 0, 2, 2, rgtc1, block),
        ("sub image of another format", GL.glCompressedTexSubImage2D, GL.GL_TEXTURE_2D, 0, 0, 0, 4, 4, dxt1, block),
        ("sub image outside", GL.glCompressedTexSubImage2D, GL.GL_TEXTURE_2D, 0, 8, 0, 4, 4, rgtc1, block),
    ]
    rows = [(label, error_code(GL, call, *args)) for label, call, *args in steps]
    for pname in ("GL_TEXTURE_COMPRESSED", "GL_TEXTURE_COMPRESSED_IMAGE_SIZE", "GL_TEXTURE_INTERNAL_FORMAT",
                  "GL_TEXTURE_WIDTH"):
        rows.append((pname, int(GL.glGetTexLevelParameteriv(GL.GL_TEXTURE_2D, 0, getattr(GL, pname)))))
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, 4, 4, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, bytes(64))
    rows.append(("uncompressed", int(GL.glGetTexLevelParameteriv(GL.GL_TEXTURE_2D, 0, GL.GL_TEXTURE_COMPRESSED))))
    for name in ("GL_TEXTURE_MIN_FILTER",):        # the texture is usable state afterwards
        rows.append((name, int(GL.glGetTexParameteriv(GL.GL_TEXTURE_2D, getattr(GL, name)))))
    return rows


def test_compressed_errors_match_mesa(mesa):
    expected = []
    mesa.render(lambda GL: expected.extend(compressed_error_script(GL)), 8, 8)
    gl.create_context(8, 8)
    got = compressed_error_script(gl)
    for e, g in zip(expected, got):
        assert g == e, f"{e[0]}: Mesa gives {e[1:]}, softgl {g[1:]}"
    assert len(got) == len(expected)


def test_sub_image_and_get_compressed_image():
    gl.create_context(4, 4)
    fmt = C.GL_COMPRESSED_RGBA_S3TC_DXT5_EXT
    data = random_blocks(fmt, 8, 8, seed=2)
    patch = random_blocks(fmt, 4, 4, seed=3)
    _upload(gl, fmt, 8, 8, data)
    gl.glCompressedTexSubImage2D(gl.GL_TEXTURE_2D, 0, 4, 4, 4, 4, fmt, patch)
    blocks = np.frombuffer(data, np.uint8).reshape(2, 2, 16).copy()
    blocks[1, 1] = np.frombuffer(patch, np.uint8)
    assert gl.glGetCompressedTexImage(gl.GL_TEXTURE_2D, 0).tobytes() == blocks.tobytes()
    expected = C.decode(fmt, blocks.tobytes(), 8, 8)
    got = gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    assert np.array_equal(np.frombuffer(got, np.uint8).reshape(8, 8, 4), expected)
    # respecified uncompressed, the level has no compressed image any more
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 4, 4, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(64))
    gl.glGetCompressedTexImage(gl.GL_TEXTURE_2D, 0)
    assert gl.glGetError() == gl.GL_INVALID_OPERATION


def test_dxt1_palette_by_hand():
    """One block: c0 pure red > c1 pure blue, so four colours: red, blue, 2/3 red + 1/3 blue,
    1/3 red + 2/3 blue (codes 0, 1, 2, 3 across each row)."""
    block = bytes([0x00, 0xF8, 0x1F, 0x00, 0b11100100] * 1 + [0b11100100] * 3)
    img = C.decode(C.GL_COMPRESSED_RGB_S3TC_DXT1_EXT, block, 4, 4)
    assert img[0].tolist() == [[255, 0, 0, 255], [0, 0, 255, 255], [170, 0, 85, 255], [85, 0, 170, 255]]
