"""Compressed textures (GL 1.3 section 3.8.3, EXT_texture_compression_s3tc,
ARB_texture_compression_rgtc): glCompressedTexImage*, glCompressedTexSubImage*,
glGetCompressedTexImage.

In a display list the two image calls are compiled with a copy of their data, as
glTexImage2D is. The formats Mesa llvmpipe takes from a GL 1.x program are decoded here to RGBA8 texels and
stored as glTexImage2D would store them; the compressed bytes are kept too, for
glGetCompressedTexImage. Decoded: S3TC DXT1 (RGB, RGBA), DXT3, DXT5 and RGTC1/RGTC2 (unsigned
and signed; signed values below zero are stored as 0, as an 8-bit texture holds them). As in
Mesa: these formats are 2D (and cube map) only, 1D and 3D targets give GL_INVALID_ENUM; a
border gives GL_INVALID_OPERATION; an image size that is not the format's gives
GL_INVALID_VALUE; generic and uncompressed formats give GL_INVALID_ENUM. Mesa's other
compressed formats (FXT1, ETC2/EAC, ASTC, BPTC) are not decoded: GL_INVALID_ENUM here.
"""
import ctypes

import numpy as np

from . import _enums as E
from .textures import images
from .dispatch import glfunc, invalid_enum, invalid_operation, invalid_value
from .queries import EXTRA_STATE, STRINGS

GL_COMPRESSED_RGB_S3TC_DXT1_EXT = 0x83F0
GL_COMPRESSED_RGBA_S3TC_DXT1_EXT = 0x83F1
GL_COMPRESSED_RGBA_S3TC_DXT3_EXT = 0x83F2
GL_COMPRESSED_RGBA_S3TC_DXT5_EXT = 0x83F3
GL_COMPRESSED_RED_RGTC1 = 0x8DBB
GL_COMPRESSED_SIGNED_RED_RGTC1 = 0x8DBC
GL_COMPRESSED_RG_RGTC2 = 0x8DBD
GL_COMPRESSED_SIGNED_RG_RGTC2 = 0x8DBE

# format -> (bytes per 4x4 block, base internal format of the decoded texels)
FORMATS = {
    GL_COMPRESSED_RGB_S3TC_DXT1_EXT: (8, E.GL_RGB), GL_COMPRESSED_RGBA_S3TC_DXT1_EXT: (8, E.GL_RGBA),
    GL_COMPRESSED_RGBA_S3TC_DXT3_EXT: (16, E.GL_RGBA), GL_COMPRESSED_RGBA_S3TC_DXT5_EXT: (16, E.GL_RGBA),
    GL_COMPRESSED_RED_RGTC1: (8, E.GL_RGB), GL_COMPRESSED_SIGNED_RED_RGTC1: (8, E.GL_RGB),
    GL_COMPRESSED_RG_RGTC2: (16, E.GL_RGB), GL_COMPRESSED_SIGNED_RG_RGTC2: (16, E.GL_RGB),
}
# the formats glGetIntegerv(GL_COMPRESSED_TEXTURE_FORMATS) lists (DXT1 RGBA and RGTC are
# accepted without being listed, as in Mesa)
LISTED = (GL_COMPRESSED_RGB_S3TC_DXT1_EXT, GL_COMPRESSED_RGBA_S3TC_DXT3_EXT, GL_COMPRESSED_RGBA_S3TC_DXT5_EXT)


# --- decoding ------------------------------------------------------------------------

def _expand565(c):
    """(..., 3) uint8-range int64 RGB of 5:6:5 colours, bits replicated."""
    r, g, b = (c >> 11) & 31, (c >> 5) & 63, c & 31
    return np.stack([(r << 3) | (r >> 2), (g << 2) | (g >> 4), (b << 3) | (b >> 2)], -1)


def _colour_block(blocks, four_always, punch_alpha):
    """S3TC colour blocks ``(..., 8) uint8`` -> ``(..., 16, 4)`` RGBA texels in row order."""
    b = blocks.astype(np.int64)
    c0, c1 = b[..., 0] | (b[..., 1] << 8), b[..., 2] | (b[..., 3] << 8)
    p0, p1 = _expand565(c0), _expand565(c1)
    four = np.ones(c0.shape, bool) if four_always else c0 > c1
    f = four[..., None]
    p2 = np.where(f, (2 * p0 + p1) // 3, (p0 + p1) // 2)
    p3 = np.where(f, (p0 + 2 * p1) // 3, 0)
    palette = np.stack([p0, p1, p2, p3], -2)                       # (..., 4, 3)
    alpha = np.full(c0.shape + (4,), 255, np.int64)
    if punch_alpha:
        alpha[..., 3] = np.where(four, 255, 0)
    bits = b[..., 4] | (b[..., 5] << 8) | (b[..., 6] << 16) | (b[..., 7] << 24)
    codes = (bits[..., None] >> (2 * np.arange(16))) & 3             # (..., 16)
    rgb = np.take_along_axis(palette, codes[..., None].repeat(3, -1), -2)
    a = np.take_along_axis(alpha, codes, -1)
    return np.concatenate([rgb, a[..., None]], -1)


def _ramp_block(blocks, signed=False):
    """DXT5-alpha / RGTC blocks ``(..., 8) uint8`` -> ``(..., 16)`` values (0..255, or
    -127..127 when ``signed``)."""
    b = blocks.astype(np.int64)
    if signed:
        # end points as signed bytes, -128 included (Mesa does not clamp them to -127)
        e0, e1 = b[..., 0].astype(np.int8).astype(np.int64), b[..., 1].astype(np.int8).astype(np.int64)
        lo, hi = -127, 127
    else:
        e0, e1, lo, hi = b[..., 0], b[..., 1], 0, 255
    k = np.arange(8)
    eight = (e0 > e1)[..., None]
    e0_, e1_ = e0[..., None], e1[..., None]
    ramp8 = ((8 - k) * e0_ + (k - 1) * e1_) // 7
    ramp6 = ((6 - k) * e0_ + (k - 1) * e1_) // 5
    ramp6 = np.where(k == 6, lo, np.where(k == 7, hi, ramp6))
    ramp = np.where(eight, ramp8, ramp6)
    ramp[..., 0], ramp[..., 1] = e0, e1
    bits = np.zeros(b.shape[:-1], np.int64)
    for i in range(6):
        bits |= b[..., 2 + i] << (8 * i)
    codes = (bits[..., None] >> (3 * np.arange(16))) & 7
    return np.take_along_axis(ramp, codes, -1)


def decode(fmt, data, width, height):
    """Decode compressed ``data`` (bytes of ``fmt``) to an ``(height, width, 4) uint8`` image,
    rows in GL's order (the first row of the data is row 0)."""
    bs = FORMATS[fmt][0]
    bw, bh = (width + 3) // 4, (height + 3) // 4
    blocks = np.frombuffer(data, np.uint8, bw * bh * bs).reshape(bh, bw, bs)
    if fmt in (GL_COMPRESSED_RGB_S3TC_DXT1_EXT, GL_COMPRESSED_RGBA_S3TC_DXT1_EXT):
        texels = _colour_block(blocks, False, fmt == GL_COMPRESSED_RGBA_S3TC_DXT1_EXT)
    elif fmt == GL_COMPRESSED_RGBA_S3TC_DXT3_EXT:
        texels = _colour_block(blocks[..., 8:], True, False)
        a = blocks[..., :8].astype(np.int64)
        nibbles = np.stack([a & 15, a >> 4], -1).reshape(bh, bw, 16)
        texels[..., 3] = nibbles * 17
    elif fmt == GL_COMPRESSED_RGBA_S3TC_DXT5_EXT:
        texels = _colour_block(blocks[..., 8:], True, False)
        texels[..., 3] = _ramp_block(blocks[..., :8])
    else:
        signed = fmt in (GL_COMPRESSED_SIGNED_RED_RGTC1, GL_COMPRESSED_SIGNED_RG_RGTC2)
        texels = np.zeros((bh, bw, 16, 4), np.int64)
        texels[..., 3] = 255
        for ch in range(bs // 8):
            v = _ramp_block(blocks[..., 8 * ch:8 * ch + 8], signed)
            # signed values map -127..127 to -1..1; an 8-bit texture keeps 0..1 of it
            texels[..., ch] = np.clip(np.rint(v * 255.0 / 127.0), 0, 255) if signed else v
    img = texels.reshape(bh, bw, 4, 4, 4).transpose(0, 2, 1, 3, 4).reshape(4 * bh, 4 * bw, 4)
    return np.ascontiguousarray(img[:height, :width]).astype(np.uint8)


def image_size(fmt, width, height):
    return ((width + 3) // 4) * ((height + 3) // 4) * FORMATS[fmt][0]


def _bytes_of(data):
    if isinstance(data, (bytes, bytearray, memoryview)):
        return bytes(data)
    if isinstance(data, ctypes.Array):
        return bytes(data)
    return np.ascontiguousarray(np.asarray(data)).tobytes()


# --- GL calls ------------------------------------------------------------------------

def _split_size(args):
    """PyOpenGL computes imageSize from the data (``..., border, data``); C passes it
    (``..., border, imageSize, data``). Either way: (imageSize or None, data)."""
    return (None, args[0]) if len(args) == 1 else (int(args[0]), args[1])


def _records(c):
    """(id(texture), face, level) -> (texture, format, bytes, width, height, level image): the
    compressed levels, valid while the level's image is the one they decoded to."""
    return c.compressed_levels


@images.reads_client_image
@glfunc(listable=False)
def glCompressedTexImage2D(c, target, level, internalformat, width, height, border, *size_and_data):
    """Specify a level from compressed data; see the module docstring for formats and errors."""
    size, data = _split_size(size_and_data)
    spec = images.image_target(target, 2)
    if spec is None or internalformat not in FORMATS:
        return invalid_enum(c)
    tex_target, face, proxy = spec
    if int(border) != 0:
        return invalid_operation(c)
    width, height, level = int(width), int(height), int(level)
    raw = _bytes_of(data)
    need = image_size(internalformat, width, height)
    if (size if size is not None else len(raw)) != need or len(raw) < need or width < 0 or height < 0:
        return invalid_value(c)
    if proxy:
        return None
    img = decode(internalformat, raw, width, height)
    images.glTexImage2D.impl(c, target, level, FORMATS[internalformat][1], width, height, 0,
                               E.GL_RGBA, E.GL_UNSIGNED_BYTE, img)
    tex = c.bound_texture(tex_target)
    _records(c)[(id(tex), face, level)] = (tex, int(internalformat), bytearray(raw[:need]), width, height,
                                          tex.level(level, face))


def _record(c, target, level):
    spec = images.image_target(target, 2)
    if spec is None:
        return None, None
    tex = c.bound_texture(spec[0])
    key = (id(tex), spec[1], int(level))
    rec = _records(c).get(key)
    # a level respecified since (glTexImage2D) is no longer compressed
    if rec is not None and rec[5] is not tex.level(int(level), spec[1]):
        _records(c).pop(key)
        rec = None
    return key, rec


@images.reads_client_image
@glfunc(listable=False)
def glCompressedTexSubImage2D(c, target, level, xoffset, yoffset, width, height, format, *size_and_data):
    """Replace 4x4-block-aligned texels of a compressed level (GL_INVALID_OPERATION when the
    region is not block aligned or the format is not the level's, as Mesa)."""
    size, data = _split_size(size_and_data)
    if images.image_target(target, 2) is None or format not in FORMATS:
        return invalid_enum(c)
    key, rec = _record(c, target, level)
    x, y, w, h = int(xoffset), int(yoffset), int(width), int(height)
    if rec is None or rec[1] != format:
        return invalid_operation(c)
    tex, fmt, blocks, lw, lh, _ = rec
    if x < 0 or y < 0 or w < 0 or h < 0 or x + w > lw or y + h > lh:
        return invalid_value(c)
    if x % 4 or y % 4 or (w % 4 and x + w != lw) or (h % 4 and y + h != lh):
        return invalid_operation(c)
    raw = _bytes_of(data)
    need = image_size(fmt, w, h)
    if (size if size is not None else len(raw)) != need or len(raw) < need:
        return invalid_value(c)
    img = decode(fmt, raw, w, h)
    images.glTexSubImage2D.impl(c, target, level, x, y, w, h, E.GL_RGBA, E.GL_UNSIGNED_BYTE, img)
    bs, bw = FORMATS[fmt][0], (lw + 3) // 4
    src = np.frombuffer(raw, np.uint8, need).reshape((h + 3) // 4, (w + 3) // 4, bs)
    dst = np.frombuffer(blocks, np.uint8).reshape(-1, bw, bs)
    dst[y // 4:y // 4 + src.shape[0], x // 4:x // 4 + src.shape[1]] = src
    _records(c)[key] = rec[:5] + (tex.level(int(level), key[1]),)


def level_parameters(c, target, level):
    """glGetTexLevelParameter's answers for what this module keeps: GL_TEXTURE_COMPRESSED of
    any 2D level, and for a compressed one its image size and internal format."""
    spec = images.image_target(target, 2)
    if spec is None or spec[2]:         # proxies: textures.images answers for them
        return {}
    _, rec = _record(c, target, level)
    if rec is None:
        return {E.GL_TEXTURE_COMPRESSED: 0}
    return {E.GL_TEXTURE_COMPRESSED: 1, E.GL_TEXTURE_COMPRESSED_IMAGE_SIZE: len(rec[2]),
            E.GL_TEXTURE_INTERNAL_FORMAT: rec[1]}


@glfunc(listable=False)
def glGetCompressedTexImage(c, target, level, img=None):
    """A compressed level's bytes as a uint8 array (GL_INVALID_OPERATION for a level that is
    not compressed)."""
    if images.image_target(target, 2) is None:
        return invalid_enum(c)
    _, rec = _record(c, target, level)
    if rec is None:
        return invalid_operation(c)
    return np.frombuffer(bytes(rec[2]), np.uint8).copy()


@glfunc(listable=False)
def glCompressedTexImage1D(c, target, level, internalformat, width, border, *size_and_data):
    """No 1D compressed format exists in Mesa llvmpipe: GL_INVALID_ENUM, as Mesa gives."""
    return invalid_enum(c)


@glfunc(listable=False)
def glCompressedTexImage3D(c, target, level, internalformat, width, height, depth, border, *size_and_data):
    """softgl has no 3D textures, and Mesa takes no S3TC/RGTC 3D image: GL_INVALID_ENUM."""
    return invalid_enum(c)


@glfunc(listable=False)
def glCompressedTexSubImage1D(c, target, level, xoffset, width, format, *size_and_data):
    return invalid_enum(c)


@glfunc(listable=False)
def glCompressedTexSubImage3D(c, target, level, xoffset, yoffset, zoffset, width, height, depth, format,
                              *size_and_data):
    return invalid_enum(c)


def compressed_state_values(c, pname):
    if pname == E.GL_NUM_COMPRESSED_TEXTURE_FORMATS:
        return (len(LISTED),)
    if pname == E.GL_COMPRESSED_TEXTURE_FORMATS:
        return LISTED
    return None


EXTRA_STATE.append(compressed_state_values)
# advertised, so that extension checks (glInitXxxARB, GL_EXTENSIONS) find it
STRINGS[E.GL_EXTENSIONS] += b" GL_ARB_texture_compression GL_EXT_texture_compression_s3tc GL_ARB_texture_compression_rgtc"

glCompressedTexImage1DARB, glCompressedTexImage2DARB = glCompressedTexImage1D, glCompressedTexImage2D
glCompressedTexImage3DARB, glCompressedTexSubImage1DARB = glCompressedTexImage3D, glCompressedTexSubImage1D
glCompressedTexSubImage2DARB, glCompressedTexSubImage3DARB = glCompressedTexSubImage2D, glCompressedTexSubImage3D
glGetCompressedTexImageARB = glGetCompressedTexImage

__all__ = [n for n in dir() if n.startswith(("gl", "GL_"))]
