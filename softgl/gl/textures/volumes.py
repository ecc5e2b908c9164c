"""3D textures (GL 1.2; GL 2.1 section 3.8.1): glTexImage3D, glTexSubImage3D,
glCopyTexSubImage3D and PyOpenGL's typed glTexImage3D* calls. A volume's level is stored as
``(depth, height, width, 4) uint8``; glGetTexImage and glGetTexLevelParameter read it back
(:mod:`.images`)."""
import numpy as np

from ...core import texture as T
from .. import _enums as E
from .. import pixels
from ..dispatch import glfunc, invalid_enum, invalid_value, invalid_operation
from .images import MAX_3D_LEVELS, MAX_3D_TEXTURE_SIZE, after_base_change, image_target, reads_client_image


def _new_volume(c, internalformat, level, width, height, depth, border):
    """``(base format, level, width, height, depth, border)`` as ints for a 3D level about to
    be specified, or None (and GL_INVALID_VALUE) when the format or size breaks GL's rules
    (each side at most MAX_3D_TEXTURE_SIZE >> level plus the borders, as Mesa checks)."""
    base = pixels.INTERNAL_FORMATS.get(int(internalformat))
    level, width, height, depth, border = int(level), int(width), int(height), int(depth), int(border)
    if base is None or not (0 <= level < MAX_3D_LEVELS and border in (0, 1)):
        invalid_value(c)
        return None
    limit = (MAX_3D_TEXTURE_SIZE >> level) + 2 * border
    if not all(0 <= n <= limit for n in (width, height, depth)) or (border and min(width, height, depth) < 2):
        invalid_value(c)
        return None
    return base, level, width, height, depth, border


# llvmpipe refuses a texture whose levels, as it stores them, reach 2 GiB (its texel sizes
# below; the slack stands for its per-level alignment): a proxy then reads all zero and
# glTexImage3D sets GL_OUT_OF_MEMORY, as Mesa checks
MAX_3D_TEXTURE_BYTES = (1 << 31) - (1 << 20)
_MESA_TEXEL_BYTES = {T.BASE_ALPHA: 1, T.BASE_LUMINANCE: 1, T.BASE_INTENSITY: 1, T.BASE_LUMINANCE_ALPHA: 2,
                     T.BASE_RGB: 4, T.BASE_RGBA: 4}


def _volume_too_large(base, width, height, depth):
    """Whether llvmpipe would refuse a full mip chain from a ``width x height x depth`` level."""
    total, texel = 0, _MESA_TEXEL_BYTES[base]
    while True:
        total += width * height * depth * texel
        if (width, height, depth) == (1, 1, 1) or total >= MAX_3D_TEXTURE_BYTES:
            return total >= MAX_3D_TEXTURE_BYTES
        width, height, depth = max(width // 2, 1), max(height // 2, 1), max(depth // 2, 1)


def _volume_from_client(c, width, height, depth, fmt, gltype, data, base):
    """Client data -> ``(depth, height, width, 4) uint8`` texels (raises pixels.ShortData)."""
    if data is None:
        return T.expand_to_rgba(np.zeros((depth, height, width, 4), np.uint8), base)
    return pixels.client_to_volume(c, width, height, depth, fmt, gltype, data, base)


@reads_client_image
@glfunc(listable=False)
def glTexImage3D(c, target, level, internalformat, width, height, depth, border, format, type, pixels_=None):
    """Specify a level of a 3D texture from client data: ``depth`` images of ``height`` rows,
    GL_UNPACK_IMAGE_HEIGHT rows apart, after GL_UNPACK_SKIP_IMAGES (GL 2.1 section 3.8.1).

    The errors are glTexImage2D's; GL_PROXY_TEXTURE_3D only sets the proxy level's state.
    """
    spec = image_target(target, 3)
    if spec is None:
        return invalid_enum(c)
    error = pixels.format_type_error(format, type)
    if error:
        return c.set_error(error)
    if spec[2]:
        if (0 <= int(level) < MAX_3D_LEVELS and int(border) in (0, 1) and int(internalformat) in pixels.INTERNAL_FORMATS
                and min(int(width), int(height), int(depth)) >= 0
                and max(int(width), int(height), int(depth)) > (MAX_3D_TEXTURE_SIZE >> int(level)) + 2 * int(border)):
            c.proxy_levels.pop((target, int(level)), None)     # too large: the proxy's state is all zero
            return None
        checked = _new_volume(c, internalformat, level, width, height, depth, border)
        if checked is not None:
            base, level, width, height, depth, border = checked
            if _volume_too_large(base, width, height, depth):
                c.proxy_levels.pop((target, level), None)
            else:
                c.proxy_levels[(target, level)] = (width, height, base, border, depth)
        return None
    checked = _new_volume(c, internalformat, level, width, height, depth, border)
    if checked is None:
        return None
    base, level, width, height, depth, border = checked
    if _volume_too_large(base, width, height, depth):
        return c.set_error(E.GL_OUT_OF_MEMORY)
    try:
        img = _volume_from_client(c, width, height, depth, format, type, pixels_, base)
    except pixels.ShortData:
        return invalid_operation(c)
    if border:     # Mesa drops the border, as for 1D and 2D
        img = img[1:-1, 1:-1, 1:-1]
    tex = c.bound_texture(E.GL_TEXTURE_3D)
    tex.set_level(level, np.ascontiguousarray(img), base)
    after_base_change(tex, level)


def _replace_box(c, target, level, offset, size, box_of):
    """Overwrite a box of an existing 3D level with ``box_of(base_format, w, h, d)``: GL's
    INVALID_VALUE / INVALID_OPERATION rules for sub-image updates."""
    if target != E.GL_TEXTURE_3D:
        return invalid_enum(c)
    tex = c.bound_texture(E.GL_TEXTURE_3D)
    level = int(level)
    img = tex.level(level) if level >= 0 else None
    if img is None:
        return invalid_value(c) if level < 0 else invalid_operation(c)
    (x, y, z), (w, h, d) = (int(v) for v in offset), (int(v) for v in size)
    depth, height, width = img.shape[:3]
    if min(x, y, z, w, h, d) < 0 or x + w > width or y + h > height or z + d > depth:
        return invalid_value(c)
    base = tex.base_formats[0][level]
    try:
        box = box_of(base, w, h, d)
    except pixels.ShortData:
        return invalid_operation(c)
    img = img.copy()
    img[z:z + d, y:y + h, x:x + w] = box
    tex.set_level(level, img, base)
    after_base_change(tex, level)


@reads_client_image
@glfunc(listable=False)
def glTexSubImage3D(c, target, level, xoffset, yoffset, zoffset, width, height, depth, format, type, pixels_):
    error = pixels.format_type_error(format, type)
    if error:
        return c.set_error(error)
    _replace_box(c, target, level, (xoffset, yoffset, zoffset), (width, height, depth),
                 lambda base, w, h, d: pixels.client_to_volume(c, w, h, d, format, type, pixels_, base))


@glfunc()
def glCopyTexSubImage3D(c, target, level, xoffset, yoffset, zoffset, x, y, width, height):
    """A block of the colour buffer replaces part of slice ``zoffset`` of a 3D level."""
    _replace_box(c, target, level, (xoffset, yoffset, zoffset), (width, height, 1),
                 lambda base, w, h, d: T.expand_to_rgba(pixels.read_block(c.fb.color, int(x), int(y), w, h),
                                                        base)[None])


def _typed_volume(pixels, dtype, name):
    """PyOpenGL's typed image calls take the size from the pixel array's shape: width its
    first dimension, height its second, depth its third (OpenGL.GL.images)."""
    if isinstance(pixels, (bytes, bytearray, memoryview)):
        raise ValueError(f"{name}: the typed calls take the size from a pixel array's shape, not from bytes")
    arr = np.ascontiguousarray(np.asarray(pixels), dtype=dtype)
    if arr.ndim < 3:
        raise ValueError(f"{name}: the pixel array needs 3 dimensions (width, height, depth, ...), "
                         f"got shape {arr.shape}")
    return arr, arr.shape[:3]


def _typed_3d_calls():
    """glTexImage3Db/f/i/s/ub/ui/us(target, level, internalformat, border, format, pixels) and
    glTexSubImage3D...(target, level, xoffset, yoffset, zoffset, format, pixels), as PyOpenGL's
    OpenGL.GL.images makes them: the type from the suffix, the size from the array."""
    calls = {}
    for suffix, gltype, dtype in (("b", E.GL_BYTE, np.int8), ("f", E.GL_FLOAT, np.float32), ("i", E.GL_INT, np.int32),
                                  ("s", E.GL_SHORT, np.int16), ("ub", E.GL_UNSIGNED_BYTE, np.uint8),
                                  ("ui", E.GL_UNSIGNED_INT, np.uint32), ("us", E.GL_UNSIGNED_SHORT, np.uint16)):
        def image(target, level, internalformat, border, format, pixels, gltype=gltype, dtype=dtype,
                  name="glTexImage3D" + suffix):
            arr, (w, h, d) = _typed_volume(pixels, dtype, name)
            return glTexImage3D(target, level, internalformat, w, h, d, border, format, gltype, arr)

        def sub_image(target, level, xoffset, yoffset, zoffset, format, pixels, gltype=gltype, dtype=dtype,
                      name="glTexSubImage3D" + suffix):
            arr, (w, h, d) = _typed_volume(pixels, dtype, name)
            return glTexSubImage3D(target, level, xoffset, yoffset, zoffset, w, h, d, format, gltype, arr)
        for f, name in ((image, "glTexImage3D" + suffix), (sub_image, "glTexSubImage3D" + suffix)):
            f.__name__ = f.__qualname__ = name
            calls[name] = f
    return calls


globals().update(_typed_3d_calls())


__all__ = [n for n in dir() if n.startswith("gl")]
