"""Client pixel data to and from GL images: glPixelStore unpacking, external formats and
types, and the conversion to a texture's base format (GL 2.1 sections 3.6 and 3.8.1).
"""
import numpy as np

from ..core import texture as T
from . import _enums as E

# External formats -> components per pixel
FORMAT_COMPONENTS = {
    E.GL_RGB: 3, E.GL_RGBA: 4, E.GL_BGR: 3, E.GL_BGRA: 4, E.GL_LUMINANCE: 1, E.GL_ALPHA: 1,
    E.GL_LUMINANCE_ALPHA: 2, E.GL_RED: 1, E.GL_GREEN: 1, E.GL_BLUE: 1,
}
TYPE_DTYPES = {
    E.GL_UNSIGNED_BYTE: np.uint8, E.GL_BYTE: np.int8, E.GL_UNSIGNED_SHORT: np.uint16, E.GL_SHORT: np.int16,
    E.GL_UNSIGNED_INT: np.uint32, E.GL_INT: np.int32, E.GL_FLOAT: np.float32,
}

# Packed types (GL 1.2; GL 2.1 tables 3.5 - 3.8): one element of ``dtype`` per pixel holds every
# component. ``widths`` are the components' bits in the format's order; the first component
# is in the most significant bits, or in the least significant ones for a _REV type.
PACKED_TYPES = {
    E.GL_UNSIGNED_BYTE_3_3_2: (np.uint8, (3, 3, 2), False),
    E.GL_UNSIGNED_BYTE_2_3_3_REV: (np.uint8, (3, 3, 2), True),
    E.GL_UNSIGNED_SHORT_5_6_5: (np.uint16, (5, 6, 5), False),
    E.GL_UNSIGNED_SHORT_5_6_5_REV: (np.uint16, (5, 6, 5), True),
    E.GL_UNSIGNED_SHORT_4_4_4_4: (np.uint16, (4, 4, 4, 4), False),
    E.GL_UNSIGNED_SHORT_4_4_4_4_REV: (np.uint16, (4, 4, 4, 4), True),
    E.GL_UNSIGNED_SHORT_5_5_5_1: (np.uint16, (5, 5, 5, 1), False),
    E.GL_UNSIGNED_SHORT_1_5_5_5_REV: (np.uint16, (5, 5, 5, 1), True),
    E.GL_UNSIGNED_INT_8_8_8_8: (np.uint32, (8, 8, 8, 8), False),
    E.GL_UNSIGNED_INT_8_8_8_8_REV: (np.uint32, (8, 8, 8, 8), True),
    E.GL_UNSIGNED_INT_10_10_10_2: (np.uint32, (10, 10, 10, 2), False),
    E.GL_UNSIGNED_INT_2_10_10_10_REV: (np.uint32, (10, 10, 10, 2), True),
}
for _t, (_dtype, _, _) in PACKED_TYPES.items():
    TYPE_DTYPES[_t] = _dtype
# the formats each packed type's component count allows (others: GL_INVALID_OPERATION, as Mesa)
PACKED_FORMATS = {3: (E.GL_RGB,), 4: (E.GL_RGBA, E.GL_BGRA)}


def format_type_error(fmt, gltype, formats=None):
    """The GL error of an external format and type, or None when they go together:
    GL_INVALID_ENUM for an unknown one, GL_INVALID_OPERATION for a packed type whose
    component count is not the format's (GL 2.1 section 3.6.4), whatever the format: Mesa
    checks a packed type's format before it checks that the format is one at all."""
    if gltype in PACKED_TYPES and fmt not in PACKED_FORMATS[len(PACKED_TYPES[gltype][1])]:
        return E.GL_INVALID_OPERATION
    if fmt not in (FORMAT_COMPONENTS if formats is None else formats) or gltype not in TYPE_DTYPES:
        return E.GL_INVALID_ENUM
    return None


def _field_shifts(gltype):
    dtype, widths, rev = PACKED_TYPES[gltype]
    bits = 8 * np.dtype(dtype).itemsize
    if rev:
        return widths, [sum(widths[:k]) for k in range(len(widths))]
    return widths, [bits - sum(widths[:k + 1]) for k in range(len(widths))]


def unpack_fields(elements, gltype):
    """``(h, w)`` packed elements -> ``(h, w, components)`` float32 in [0, 1]."""
    widths, shifts = _field_shifts(gltype)
    e = elements.astype(np.uint32)
    return np.stack([((e >> s) & ((1 << n) - 1)).astype(np.float32) / np.float32((1 << n) - 1)
                     for n, s in zip(widths, shifts)], axis=-1)


def pack_fields(values, gltype):
    """``(h, w, components)`` values in [0, 1] (of 8-bit images) -> ``(h, w)`` packed
    elements: each component rounded to its bits, or, wider than 8, its 8 bits repeated
    (Mesa's widening, exact for 0 and 1)."""
    widths, shifts = _field_shifts(gltype)
    out = np.zeros(values.shape[:2], np.uint64)
    for k, (n, s) in enumerate(zip(widths, shifts)):
        v = np.clip(values[..., k], 0.0, 1.0)
        if n > 8:
            v8 = np.rint(v * 255.0).astype(np.uint64)
            field = (v8 << np.uint64(n - 8)) | (v8 >> np.uint64(16 - n))
        else:
            field = np.rint(v * float((1 << n) - 1)).astype(np.uint64)
        out |= field << np.uint64(s)
    return out.astype(PACKED_TYPES[gltype][0])


# Internal formats (base, sized and the numeric 1-4) -> base format
_BASE = {
    E.GL_ALPHA: T.BASE_ALPHA, E.GL_LUMINANCE: T.BASE_LUMINANCE, E.GL_LUMINANCE_ALPHA: T.BASE_LUMINANCE_ALPHA,
    E.GL_INTENSITY: T.BASE_INTENSITY, E.GL_RGB: T.BASE_RGB, E.GL_RGBA: T.BASE_RGBA,
    1: T.BASE_LUMINANCE, 2: T.BASE_LUMINANCE_ALPHA, 3: T.BASE_RGB, 4: T.BASE_RGBA,
}
for _names, _base in (
        (("ALPHA4", "ALPHA8", "ALPHA12", "ALPHA16"), T.BASE_ALPHA),
        (("LUMINANCE4", "LUMINANCE8", "LUMINANCE12", "LUMINANCE16"), T.BASE_LUMINANCE),
        (("LUMINANCE4_ALPHA4", "LUMINANCE6_ALPHA2", "LUMINANCE8_ALPHA8", "LUMINANCE12_ALPHA4",
          "LUMINANCE12_ALPHA12", "LUMINANCE16_ALPHA16"), T.BASE_LUMINANCE_ALPHA),
        (("INTENSITY4", "INTENSITY8", "INTENSITY12", "INTENSITY16"), T.BASE_INTENSITY),
        (("R3_G3_B2", "RGB4", "RGB5", "RGB8", "RGB10", "RGB12", "RGB16"), T.BASE_RGB),
        (("RGBA2", "RGBA4", "RGB5_A1", "RGBA8", "RGB10_A2", "RGBA12", "RGBA16"), T.BASE_RGBA)):
    for _n in _names:
        _BASE[getattr(E, "GL_" + _n)] = _base
INTERNAL_FORMATS = _BASE
BASE_ENUMS = {T.BASE_ALPHA: E.GL_ALPHA, T.BASE_LUMINANCE: E.GL_LUMINANCE,
              T.BASE_LUMINANCE_ALPHA: E.GL_LUMINANCE_ALPHA, T.BASE_INTENSITY: E.GL_INTENSITY,
              T.BASE_RGB: E.GL_RGB, T.BASE_RGBA: E.GL_RGBA}


# External formats -> the RGBA channels they hold, in order
CHANNELS = {E.GL_RGBA: [0, 1, 2, 3], E.GL_RGB: [0, 1, 2], E.GL_BGRA: [2, 1, 0, 3], E.GL_BGR: [2, 1, 0],
            E.GL_LUMINANCE: [0], E.GL_ALPHA: [3], E.GL_LUMINANCE_ALPHA: [0, 3], E.GL_RED: [0],
            E.GL_GREEN: [1], E.GL_BLUE: [2]}


def read_block(plane, x, y, width, height):
    """The ``width`` x ``height`` block at (x, y) of a framebuffer plane (``(H, W)`` or
    ``(H, W, C)``, rows bottom first), zero where the block lies outside it."""
    out = np.zeros((height, width) + plane.shape[2:], plane.dtype)
    x0, y0 = max(x, 0), max(y, 0)
    x1, y1 = min(x + width, plane.shape[1]), min(y + height, plane.shape[0])
    if x1 > x0 and y1 > y0:
        out[y0 - y:y1 - y, x0 - x:x1 - x] = plane[y0:y1, x0:x1]
    return out


class ShortData(ValueError):
    """The client data holds fewer bytes than the image size and unpack state need."""


def _as_bytes(data, dtype):
    """Client data as a flat uint8 view of values of ``dtype`` (PyOpenGL converts arrays
    and sequences to the type the call names; bytes are taken as they are, and a str as its
    UTF-8 bytes, as PyOpenGL's ``as_8_bit`` makes it)."""
    if isinstance(data, str):
        data = data.encode("utf-8")
    if isinstance(data, (bytes, bytearray, memoryview)):
        return np.frombuffer(data, np.uint8)
    arr = np.asarray(data)
    if arr.dtype != dtype:
        arr = arr.astype(dtype)
    return np.ascontiguousarray(arr).reshape(-1).view(np.uint8)


def unpack(c, width, height, fmt, gltype, data, skip_more_rows=0):
    """Read a client image under GL_UNPACK_* state (``skip_more_rows`` rows past
    GL_UNPACK_SKIP_ROWS: a 3D image's skipped images).

    Returns ``(height, width, components)`` values of the type's dtype (float32 in
    [0, 1] for a packed type), rows bottom first; raises :class:`ShortData` when ``data``
    is too short.
    """
    packed = gltype in PACKED_TYPES
    ncomp = 1 if packed else FORMAT_COMPONENTS[fmt]
    dtype = np.dtype(TYPE_DTYPES[gltype])
    raw = _as_bytes(data, dtype)
    store = c.pixel_store
    row_length = store.get(E.GL_UNPACK_ROW_LENGTH, 0) or width
    skip_rows = store.get(E.GL_UNPACK_SKIP_ROWS, 0) + skip_more_rows
    skip_pixels = store.get(E.GL_UNPACK_SKIP_PIXELS, 0)
    pixel_bytes = ncomp * dtype.itemsize
    align = c.unpack_alignment
    stride = row_length * pixel_bytes
    if dtype.itemsize < align:
        stride = -(-stride // align) * align
    if width == 0 or height == 0:
        return np.zeros((height, width, FORMAT_COMPONENTS[fmt]), np.float32 if packed else dtype)
    start = skip_rows * stride + skip_pixels * pixel_bytes
    need = start + (height - 1) * stride + width * pixel_bytes
    if raw.size < need:
        raise ShortData(f"pixel data holds {raw.size} bytes; a {width}x{height} image of this "
                        f"format and type needs {need}")
    rows = np.lib.stride_tricks.as_strided(raw[start:], shape=(height, width * pixel_bytes),
                                           strides=(stride, 1))
    out = np.ascontiguousarray(rows).view(dtype).reshape(height, width, ncomp)
    if store.get(E.GL_UNPACK_SWAP_BYTES, 0) and dtype.itemsize > 1:
        out = out.byteswap()
    if packed:
        return unpack_fields(out[..., 0], gltype)
    return out


def to_unit_float(values, gltype):
    """GL 2.1 table 2.9: fixed-point components to [0, 1] (signed types to [-1, 1])."""
    if gltype == E.GL_FLOAT or gltype in PACKED_TYPES:     # packed: already unpacked to [0, 1]
        return values.astype(np.float32)
    info = np.iinfo(TYPE_DTYPES[gltype])
    v = values.astype(np.float64)
    if info.min < 0:
        return ((2.0 * v + 1.0) / (2.0 ** info.bits - 1.0)).astype(np.float32)
    return (v / float(info.max)).astype(np.float32)


def to_rgba(values, fmt, one):
    """Components of an external format -> RGBA (GL 2.1 section 3.6.4: L gives R = G = B = L);
    a missing alpha is ``one``."""
    h, w = values.shape[:2]
    out = np.zeros((h, w, 4), values.dtype)
    out[..., 3] = one
    v = values
    if fmt in (E.GL_RGB, E.GL_RGBA):
        out[..., :v.shape[2]] = v
    elif fmt in (E.GL_BGR, E.GL_BGRA):
        out[..., :3] = v[..., 2::-1]
        if fmt == E.GL_BGRA:
            out[..., 3] = v[..., 3]
    elif fmt in (E.GL_LUMINANCE, E.GL_LUMINANCE_ALPHA):
        out[..., :3] = v[..., :1]
        if fmt == E.GL_LUMINANCE_ALPHA:
            out[..., 3] = v[..., 1]
    elif fmt == E.GL_ALPHA:
        out[..., 3] = v[..., 0]
    else:
        out[..., {E.GL_RED: 0, E.GL_GREEN: 1, E.GL_BLUE: 2}[fmt]] = v[..., 0]
    return out


def client_to_texels(c, width, height, fmt, gltype, data, base):
    """Client image -> ``(height, width, 4) uint8`` texels of ``base`` format, expanded."""
    from .pixel_transfer import transfer
    values = unpack(c, width, height, fmt, gltype, data)
    xfer = transfer(c)
    if gltype == E.GL_UNSIGNED_BYTE and not xfer.color_ops():
        return T.expand_to_rgba(to_rgba(values, fmt, 255), base)
    f = to_rgba(to_unit_float(values, gltype), fmt, 1.0)
    if xfer.color_ops():
        f = xfer.apply_color(f)             # pixel transfer (GL 2.1 section 3.8.1)
    rgba = np.rint(np.clip(f, 0.0, 1.0) * np.float32(255.0)).astype(np.uint8)
    return T.expand_to_rgba(rgba, base)


def client_to_volume(c, width, height, depth, fmt, gltype, data, base):
    """Client 3D image -> ``(depth, height, width, 4) uint8`` texels of ``base`` format: ``depth``
    images of ``height`` rows, each GL_UNPACK_IMAGE_HEIGHT rows (0: ``height``) after the one
    before, from image GL_UNPACK_SKIP_IMAGES on (GL 2.1 section 3.8.1)."""
    store = c.pixel_store
    image_height = store.get(E.GL_UNPACK_IMAGE_HEIGHT, 0) or height
    skip_images = store.get(E.GL_UNPACK_SKIP_IMAGES, 0)
    if min(width, height, depth) == 0:
        return T.expand_to_rgba(np.zeros((depth, height, width, 4), np.uint8), base)
    # the images as one tall image: image k's rows start k * image_height rows down
    rows = (depth - 1) * image_height + height
    values = unpack(c, width, rows, fmt, gltype, data, skip_images * image_height)
    picked = np.stack([values[k * image_height:k * image_height + height] for k in range(depth)])
    flat = picked.reshape(depth * height, width, -1)
    if gltype == E.GL_UNSIGNED_BYTE:
        rgba = to_rgba(flat, fmt, 255)
    else:
        f = to_rgba(to_unit_float(flat, gltype), fmt, 1.0)
        rgba = np.rint(np.clip(f, 0.0, 1.0) * np.float32(255.0)).astype(np.uint8)
    return T.expand_to_rgba(rgba, base).reshape(depth, height, width, 4)


def texels_to_client(texels, base, fmt, gltype):
    """Stored texels -> a client image of ``fmt`` / ``gltype`` (glGetTexImage: L and I read
    back as R, GL 2.1 table 6.1), rows bottom first, tightly packed."""
    rgba = texels.astype(np.float64) / 255.0          # float64: exact for the 32-bit integer types
    if base in (T.BASE_LUMINANCE, T.BASE_LUMINANCE_ALPHA, T.BASE_INTENSITY):
        rgba[..., 1:3] = 0.0
        if base != T.BASE_LUMINANCE_ALPHA:
            rgba[..., 3] = 1.0
    elif base == T.BASE_ALPHA:
        rgba[..., :3] = 0.0
    return from_unit_float(rgba[..., CHANNELS[fmt]], gltype)


def from_unit_float(values, gltype):
    """[0, 1] values -> ``gltype`` (float32 as they are, integer types clamped and scaled by
    their largest value, packed types to ``(h, w)`` elements)."""
    if gltype == E.GL_FLOAT:
        return values.astype(np.float32)
    if gltype in PACKED_TYPES:
        return pack_fields(values, gltype)
    dtype = TYPE_DTYPES[gltype]
    # in float64: float32 rounds 2**31 - 1 and 2**32 - 1 up, past the type's range
    return np.rint(np.clip(np.asarray(values, np.float64), 0.0, 1.0) * float(np.iinfo(dtype).max)).astype(dtype)
