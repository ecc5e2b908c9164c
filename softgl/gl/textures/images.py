"""Texture images of 1D, 2D and cube-map textures: glTexImage, glTexSubImage, glCopyTexImage,
glCopyTexSubImage, glGetTexImage, glGetTexLevelParameter and mipmap generation (GL 2.1
sections 3.8.1-3.8.3, 3.8.8 and the queries of 6.1.3-6.1.4); proxy targets answer for an
image without storing it."""
import functools
import math

import numpy as np

from ...core import texture as T
from .. import _enums as E
from .. import pixels
from ..pixel_transfer import copied_block, transfer
from ..context import CURRENT, TEXTURE_TARGETS, current
from ..dispatch import glfunc, invalid_enum, invalid_value, invalid_operation, record

MAX_TEXTURE_SIZE = T.MAX_TEXTURE_SIZE
MAX_LEVELS = int(math.log2(MAX_TEXTURE_SIZE)) + 1
MAX_3D_TEXTURE_SIZE = T.MAX_3D_TEXTURE_SIZE
MAX_3D_LEVELS = int(math.log2(MAX_3D_TEXTURE_SIZE)) + 1

CUBE_FACES = {E.GL_TEXTURE_CUBE_MAP_POSITIVE_X + k: k for k in range(6)}
PROXIES = {E.GL_PROXY_TEXTURE_1D: E.GL_TEXTURE_1D, E.GL_PROXY_TEXTURE_2D: E.GL_TEXTURE_2D,
           E.GL_PROXY_TEXTURE_CUBE_MAP: E.GL_TEXTURE_CUBE_MAP, E.GL_PROXY_TEXTURE_3D: E.GL_TEXTURE_3D}


def image_target(target, dims):
    """(texture target, cube face, is proxy) for a glTexImage target, or None."""
    if dims == 1:
        table = {E.GL_TEXTURE_1D: E.GL_TEXTURE_1D, E.GL_PROXY_TEXTURE_1D: E.GL_TEXTURE_1D}
    elif dims == 3:
        table = {E.GL_TEXTURE_3D: E.GL_TEXTURE_3D, E.GL_PROXY_TEXTURE_3D: E.GL_TEXTURE_3D}
    else:
        table = {E.GL_TEXTURE_2D: E.GL_TEXTURE_2D, E.GL_PROXY_TEXTURE_2D: E.GL_TEXTURE_2D,
                 E.GL_PROXY_TEXTURE_CUBE_MAP: E.GL_TEXTURE_CUBE_MAP,
                 **{f: E.GL_TEXTURE_CUBE_MAP for f in CUBE_FACES}}
    if target not in table:
        return None
    return table[target], CUBE_FACES.get(target, 0), target in PROXIES


def _level_limit(level, border):
    """The largest side of ``level`` (level k of a texture of the largest size is
    MAX_TEXTURE_SIZE >> k texels wide, as Mesa checks), borders included."""
    return (MAX_TEXTURE_SIZE >> level) + 2 * border


def _check_image(level, width, height, border, dims, cube):
    """GL's INVALID_VALUE rules for a level's size; True when they hold."""
    if level < 0 or level >= MAX_LEVELS or border not in (0, 1):
        return False
    limit = _level_limit(level, border)
    if not (0 <= width <= limit and 0 <= height <= limit):
        return False
    if border and (width < 2 or (dims == 2 and height < 2)):
        return False
    return not (cube and width != height)


# ARB_depth_texture's internal formats: 24-bit depths, as Mesa stores them (T.depth_texels)
DEPTH_INTERNAL_FORMATS = (E.GL_DEPTH_COMPONENT, E.GL_DEPTH_COMPONENT16, E.GL_DEPTH_COMPONENT24,
                          E.GL_DEPTH_COMPONENT32)


def _new_level(c, tex_target, internalformat, level, width, height, border, dims):
    """``(base format, level, width, height, border)`` as ints for a level about to be
    specified, or None (and GL_INVALID_VALUE) when the format or size breaks GL's rules."""
    base = pixels.INTERNAL_FORMATS.get(int(internalformat))
    if int(internalformat) in DEPTH_INTERNAL_FORMATS:
        base = T.BASE_DEPTH
    level, width, height, border = int(level), int(width), int(height), int(border)
    if base is None or not _check_image(level, width, height, border, dims, tex_target == E.GL_TEXTURE_CUBE_MAP):
        invalid_value(c)
        return None
    return base, level, width, height, border


def _store_level(c, tex_target, face, level, img, base, border, dims, internal=None):
    """Make ``img`` (borders included) the level of the bound texture; ``internal`` is the
    internal format as the caller gave it (GL_TEXTURE_INTERNAL_FORMAT reads it back)."""
    tex = c.bound_texture(tex_target)
    tex.set_level(level, np.ascontiguousarray(_strip_border(img, border, dims)), base, face)
    requested = tex.__dict__.setdefault("requested_formats", {})
    if internal is None:
        requested.pop((face, level), None)
    else:
        requested[(face, level)] = int(internal)
    after_base_change(tex, level)


def _strip_border(img, border, dims):
    """Mesa drops texture borders (as llvmpipe has none): keep the inner image."""
    if not border:
        return img
    return img[border:-border, border:-border] if dims == 2 else img[:, border:-border]


def after_base_change(tex, level):
    if tex.sampler.generate_mipmap and level == tex.sampler.base_level:
        tex.generate_mipmaps()


def _copied(data):
    if data is None:
        return None
    if isinstance(data, (bytes, bytearray, memoryview)):
        return bytes(data)
    return np.array(data, copy=True)


def _replay_unpacked(entry, args, unpack):
    c = CURRENT.ctx
    saved = c.pixel_store, c.unpack_alignment
    c.pixel_store, c.unpack_alignment = dict(unpack[0]), unpack[1]
    try:
        entry(*args)
    finally:
        c.pixel_store, c.unpack_alignment = saved


def reads_client_image(entry):
    """For calls whose last argument is client pixel data: in a display list, GL reads the
    data, under the unpack state of that moment, when the list is compiled (GL 2.1
    section 5.4); so the data and the state are copied then."""
    @functools.wraps(entry)
    def call(*args):
        c = CURRENT.ctx or current()
        # a proxy target's glTexImage is executed, never compiled (GL 2.1 section 5.4)
        if c.compiling is not None and not (args and args[0] in PROXIES):
            args = args[:-1] + (_copied(args[-1]),)
            if record(c, _replay_unpacked, (entry, args, (dict(c.pixel_store), c.unpack_alignment))):
                return None
        return entry(*args)
    return call


def _synced(c):
    """Texture images as drawn into, when a framebuffer object is bound."""
    if c.fbo is not None:
        from ..framebuffer_objects import sync_textures
        sync_textures(c)


def _reads_incomplete(c):
    """A copy from an incomplete read framebuffer: GL_INVALID_FRAMEBUFFER_OPERATION."""
    if c.fbo is not None:
        from ..framebuffer_objects import read_incomplete
        if read_incomplete(c):
            c.set_error(E.GL_INVALID_FRAMEBUFFER_OPERATION)
            return True
    return False


def _tex_image(c, dims, target, level, internalformat, width, height, border, fmt, gltype, data):
    _synced(c)
    spec = image_target(target, dims)
    if spec is None:
        return invalid_enum(c)
    tex_target, face, proxy = spec
    if not 0 <= int(level) < MAX_LEVELS or int(width) < 0 or int(height) < 0 or int(border) not in (0, 1):
        return invalid_value(c)         # Mesa checks the level and sizes before the format and type
    error = pixels.format_type_error(fmt, gltype, _IMAGE_FORMATS)
    if error:
        return c.set_error(error)
    # a depth image only for a depth internal format, and that only in 1D, 2D and cube maps
    depth = int(internalformat) in DEPTH_INTERNAL_FORMATS
    if (fmt == E.GL_DEPTH_COMPONENT) != depth or (depth and (dims == 3 or gltype in pixels.PACKED_TYPES)):
        return invalid_operation(c)
    if proxy:
        return _proxy_image(c, target, tex_target, level, internalformat, width, height, border, dims)
    checked = _new_level(c, tex_target, internalformat, level, width, height, border, dims)
    if checked is None:
        return None
    base, level, width, height, border = checked
    if depth:
        try:
            img = T.depth_texels(_client_depths(c, width, height, gltype, data))
        except pixels.ShortData:
            return invalid_operation(c)
    elif data is None:
        img = T.expand_to_rgba(np.zeros((height, width, 4), np.uint8), base)
    else:
        try:
            img = pixels.client_to_texels(c, width, height, fmt, gltype, data, base)
        except pixels.ShortData:
            return invalid_operation(c)
    _store_level(c, tex_target, face, level, img, base, border, dims, internalformat)


_IMAGE_FORMATS = {*pixels.FORMAT_COMPONENTS, E.GL_DEPTH_COMPONENT}


def _client_depths(c, width, height, gltype, data):
    """A depth image's values in [0, 1] from client data (None: zeros), through the unpack
    state, GL_DEPTH_SCALE and GL_DEPTH_BIAS."""
    if data is None:
        return np.zeros((height, width))
    values = pixels.unpack(c, width, height, E.GL_RED, gltype, data)[..., 0]
    return transfer(c).apply_depth(pixels.to_unit_float(values, gltype))


def _proxy_image(c, target, tex_target, level, internalformat, width, height, border, dims):
    """glTexImage on a proxy target: the level's state (glGetTexLevelParameter) becomes
    the image's, or all zero when the image is too large, with no error; the errors of
    other bad arguments are those of the real target (GL 2.1 section 3.8.1, as Mesa)."""
    level, width, height, border = int(level), int(width), int(height), int(border)
    if (0 <= level < MAX_LEVELS and border in (0, 1) and int(internalformat) in pixels.INTERNAL_FORMATS
            and min(width, height) >= 0 and max(width, height) > _level_limit(level, border)):
        c.proxy_levels.pop((target, level), None)
        return None
    checked = _new_level(c, tex_target, internalformat, level, width, height, border, dims)
    if checked is None:
        return None
    base, level, width, height, border = checked
    # a proxy keeps the border Mesa strips from a real level (so its size includes it)
    c.proxy_levels[(target, level)] = (width, height if dims == 2 else 1, base, border)
    return None


@reads_client_image
@glfunc(listable=False)
def glTexImage1D(c, target, level, internalformat, width, border, format, type, pixels_=None):
    _tex_image(c, 1, target, level, internalformat, width, 1, border, format, type, pixels_)


@reads_client_image
@glfunc(listable=False)
def glTexImage2D(c, target, level, internalformat, width, height, border, format, type, pixels_=None):
    """Specify a level of a 2D or cube-face texture from client data (bytes, arrays, None).

    Data shorter than the size and GL_UNPACK_* state need sets GL_INVALID_OPERATION
    (GL's rule for reads past the end of a pixel buffer) and changes nothing.
    """
    _tex_image(c, 2, target, level, internalformat, width, height, border, format, type, pixels_)


def _level_for_update(c, dims, target, level):
    spec = image_target(target, dims)
    if spec is None or spec[2]:
        invalid_enum(c)
        return None
    tex_target, face, _ = spec
    tex = c.bound_texture(tex_target)
    img = tex.level(int(level), face) if int(level) >= 0 else None
    if img is None:
        invalid_value(c) if int(level) < 0 else invalid_operation(c)
        return None
    return tex, face, img


def _replace_block(c, dims, target, level, xoff, yoff, width, height, block_of):
    """Overwrite a width x height block of an existing level with ``block_of(base_format)``
    (GL's INVALID_VALUE / INVALID_OPERATION rules for sub-image updates)."""
    found = _level_for_update(c, dims, target, level)
    if found is None:
        return None
    tex, face, img = found
    xoff, yoff, width, height = int(xoff), int(yoff), int(width), int(height)
    h, w = img.shape[:2]
    if xoff < 0 or yoff < 0 or width < 0 or height < 0 or xoff + width > w or yoff + height > h:
        return invalid_value(c)
    base = tex.base_formats[face][int(level)]
    try:
        block = block_of(base, width, height)
    except pixels.ShortData:
        return invalid_operation(c)
    img = img.copy()
    img[yoff:yoff + height, xoff:xoff + width] = block
    tex.set_level(int(level), img, base, face)
    after_base_change(tex, int(level))


def _sub_image(c, dims, target, level, xoff, yoff, width, height, fmt, gltype, data):
    _synced(c)
    # Mesa's order: sizes, then the level, then format and type
    if int(level) >= 0 and image_target(target, dims) is not None and (int(width) < 0 or int(height) < 0):
        return invalid_value(c)
    found = _level_for_update(c, dims, target, level)
    if found is None:
        return None
    error = pixels.format_type_error(fmt, gltype, _IMAGE_FORMATS)
    if error:
        return c.set_error(error)
    tex, face, _ = found
    if (fmt == E.GL_DEPTH_COMPONENT) != (tex.base_formats[face][int(level)] == T.BASE_DEPTH):
        return invalid_operation(c)

    def block(base, w, h):
        if base == T.BASE_DEPTH:
            return T.depth_texels(_client_depths(c, w, h, gltype, data))
        return pixels.client_to_texels(c, w, h, fmt, gltype, data, base)
    _replace_block(c, dims, target, level, xoff, yoff, width, height, block)


@reads_client_image
@glfunc(listable=False)
def glTexSubImage1D(c, target, level, xoffset, width, format, type, pixels_):
    _sub_image(c, 1, target, level, xoffset, 0, width, 1, format, type, pixels_)


@reads_client_image
@glfunc(listable=False)
def glTexSubImage2D(c, target, level, xoffset, yoffset, width, height, format, type, pixels_):
    _sub_image(c, 2, target, level, xoffset, yoffset, width, height, format, type, pixels_)


def _copy_image(c, dims, target, level, internalformat, x, y, width, height, border):
    _synced(c)
    if _reads_incomplete(c):
        return None
    spec = image_target(target, dims)
    if spec is None or spec[2]:
        return invalid_enum(c)
    tex_target, face, _ = spec
    # Mesa: a copy's unknown internal format is a bad enum, and so are the component
    # counts 1-4 glTexImage takes (GL 2.1 section 3.8.2 names only the format enums)
    depth = int(internalformat) in DEPTH_INTERNAL_FORMATS
    if int(level) >= 0 and not depth and (int(internalformat) not in pixels.INTERNAL_FORMATS
                                          or int(internalformat) in (1, 2, 3, 4)):
        return invalid_enum(c)
    checked = _new_level(c, tex_target, internalformat, level, width, height, border, dims)
    if checked is None:
        return None
    base, level, width, height, border = checked
    if depth:
        img = T.depth_texels(*_copied_depths(c, int(x), int(y), width, height))
    else:
        img = T.expand_to_rgba(copied_block(c, int(x), int(y), width, height), base)
    _store_level(c, tex_target, face, level, img, base, border, dims, internalformat)


def _copied_depths(c, x, y, width, height):
    """The read framebuffer's depths in a block (glCopyTexImage of a depth texture: the
    shadow map of a program without framebuffer objects) through GL_DEPTH_SCALE and _BIAS,
    and whether they are the buffer's own (:func:`softgl.core.texture.depth_texels`)."""
    fb = c.fb
    if c.fbo is not None:
        from ..framebuffer_objects import read_framebuffer
        fb = read_framebuffer(c)
    block = pixels.read_block(fb.depth, x, y, width, height)
    t = transfer(c)
    if t.params[E.GL_DEPTH_SCALE] == 1.0 and t.params[E.GL_DEPTH_BIAS] == 0.0:
        return block, True              # the buffer's own 24-bit depths
    return t.apply_depth(block), False


@glfunc()
def glCopyTexImage1D(c, target, level, internalformat, x, y, width, border):
    _copy_image(c, 1, target, level, internalformat, x, y, width, 1, border)


@glfunc()
def glCopyTexImage2D(c, target, level, internalformat, x, y, width, height, border):
    """Render to texture: a block of the colour buffer becomes a texture level."""
    _copy_image(c, 2, target, level, internalformat, x, y, width, height, border)


def _copy_sub_image(c, dims, target, level, xoff, yoff, x, y, width, height):
    _synced(c)
    if _reads_incomplete(c):
        return
    def block(base, w, h):
        if base == T.BASE_DEPTH:
            return T.depth_texels(*_copied_depths(c, int(x), int(y), w, h))
        return T.expand_to_rgba(copied_block(c, int(x), int(y), w, h), base)
    _replace_block(c, dims, target, level, xoff, yoff, width, height, block)


@glfunc()
def glCopyTexSubImage1D(c, target, level, xoffset, x, y, width):
    _copy_sub_image(c, 1, target, level, xoffset, 0, x, y, width, 1)


@glfunc()
def glCopyTexSubImage2D(c, target, level, xoffset, yoffset, x, y, width, height):
    _copy_sub_image(c, 2, target, level, xoffset, yoffset, x, y, width, height)


def glGetTexImage(target, level, format, type, array=None, outputType=bytes):
    """A level's texels as PyOpenGL returns them: bytes for GL_UNSIGNED_BYTE, else an
    array of the type holding the texels in GL's order (rows first to last, then slices)
    with PyOpenGL's shape (width, height, components), (width, components) for a 1D and
    (width, height, depth, components) for a 3D texture, less the last for one component
    or a packed type. ``array`` and ``outputType`` as PyOpenGL takes them
    (:func:`softgl.gl.aliases.read_back`; a given array's bytes come back for
    GL_UNSIGNED_BYTE, as PyOpenGL's untyped glGetTexImage returns them)."""
    from ..aliases import read_back
    if array is None:
        # PyOpenGL asks the level's size first (glGetTexLevelParameteriv: a bad target or level
        # raises there), then sets the pack state for an image of that many dimensions
        dims = {E.GL_TEXTURE_1D: 1, E.GL_TEXTURE_3D: 3}.get(target, 2)
        spec = image_target(target, dims)
        if spec is not None and not spec[2] and 0 <= int(level) < (MAX_3D_LEVELS if dims == 3 else MAX_LEVELS):
            from ..raster import pyopengl_pack_state
            pyopengl_pack_state(type, 2 if target == E.GL_TEXTURE_1D else 3 if target == E.GL_TEXTURE_2D else 4)
    result = _get_tex_image(target, level, format, type)
    if result is None:
        return None
    shape = result.shape if not isinstance(result, bytes) else _level_shape(target, level, len(result))
    return read_back(result, type, shape, array, outputType, bytes_into_array=True)


def _level_shape(target, level, nbytes):
    """PyOpenGL's shape for a level's GL_UNSIGNED_BYTE texels (``nbytes`` of them)."""
    c = current()
    dims = {E.GL_TEXTURE_1D: 1, E.GL_TEXTURE_3D: 3}.get(target, 2)
    tex_target, face, _ = image_target(target, dims)
    img = c.bound_texture(tex_target).level(int(level), face)
    sides = (img.shape[1],) if dims == 1 else (img.shape[1], img.shape[0]) if dims == 2 else img.shape[:3][::-1]
    ncomp = nbytes // int(np.prod(sides))
    return tuple(sides) + ((ncomp,) if ncomp > 1 else ())


@glfunc(listable=False)
def _get_tex_image(c, target, level, format, type):
    _synced(c)
    dims = {E.GL_TEXTURE_1D: 1, E.GL_TEXTURE_3D: 3}.get(target, 2)
    spec = image_target(target, dims)
    if spec is None or spec[2]:             # Mesa: the target, the level, then format and type
        return invalid_enum(c)
    if not 0 <= int(level) < (MAX_3D_LEVELS if dims == 3 else MAX_LEVELS):
        return invalid_value(c)
    error = pixels.format_type_error(format, type, _IMAGE_FORMATS)
    if error:
        c.set_error(error)
        return None
    tex_target, face, _ = spec
    tex = c.bound_texture(tex_target)
    img = tex.level(int(level), face)
    if img is None:                     # a level never specified: nothing, and no error (Mesa)
        return None
    volume = img.shape[:3]
    if dims == 3:      # a volume converts as one tall image: its slices' rows follow each other
        img = img.reshape(-1, *img.shape[2:])
    base = tex.base_formats[face][int(level)]
    if (format == E.GL_DEPTH_COMPONENT) != (base == T.BASE_DEPTH):
        return invalid_operation(c)
    if base == T.BASE_DEPTH:                # the depths as glReadPixels gives a depth buffer's
        from ..raster import _mesa_depth_values
        depths = T.texel_depths(img)
        if type == E.GL_UNSIGNED_INT:   # Mesa packs a texture's float depths, not its bits
            values = np.trunc(depths.astype(np.float64) * 4294967295.0).astype(np.uint32)
        else:
            values = _mesa_depth_values(c, depths, type)
        if type == E.GL_UNSIGNED_BYTE:
            return np.ascontiguousarray(values).tobytes()
        return np.ascontiguousarray(values).reshape(img.shape[1], img.shape[0])
    out = pixels.texels_to_client(img, base, format, type)
    if type == E.GL_UNSIGNED_BYTE:
        return out.tobytes()
    ncomp = 1 if type in pixels.PACKED_TYPES else pixels.FORMAT_COMPONENTS[format]
    shape = {1: (img.shape[1],), 2: (img.shape[1], img.shape[0])}.get(dims, volume[::-1])
    return np.ascontiguousarray(out).reshape(shape + ((ncomp,) if ncomp > 1 else ()))


@glfunc()
def glGenerateMipmap(c, target):
    _synced(c)
    if target not in TEXTURE_TARGETS:
        return invalid_enum(c)
    tex = c.bound_texture(target)
    if tex.level(tex.sampler.base_level) is None:
        return invalid_operation(c)
    tex.generate_mipmaps()


glGenerateMipmapEXT = glGenerateMipmap


_R, _G, _B, _A = E.GL_TEXTURE_RED_SIZE, E.GL_TEXTURE_GREEN_SIZE, E.GL_TEXTURE_BLUE_SIZE, E.GL_TEXTURE_ALPHA_SIZE
_L, _I = E.GL_TEXTURE_LUMINANCE_SIZE, E.GL_TEXTURE_INTENSITY_SIZE
# the GL_TEXTURE_*_SIZE queries that are non-zero for each base format
COMPONENT_SIZES = {None: set(), T.BASE_ALPHA: {_A}, T.BASE_LUMINANCE: {_L}, T.BASE_LUMINANCE_ALPHA: {_L, _A},
                   T.BASE_INTENSITY: {_I}, T.BASE_RGB: {_R, _G, _B}, T.BASE_RGBA: {_R, _G, _B, _A},
                   T.BASE_DEPTH: set()}


@glfunc(listable=False)
def glGetTexLevelParameteriv(c, target, level, pname):
    dims = {E.GL_TEXTURE_1D: 1, E.GL_PROXY_TEXTURE_1D: 1, E.GL_TEXTURE_3D: 3, E.GL_PROXY_TEXTURE_3D: 3}.get(target, 2)
    spec = image_target(target, dims)
    if spec is None:
        return invalid_enum(c)
    from ..compressed import level_parameters        # GL_TEXTURE_COMPRESSED and its size, format
    compressed = level_parameters(c, target, level)
    if pname in compressed:
        return compressed[pname]
    tex_target, face, proxy = spec
    d = 1
    if proxy:
        w, h, base, border, *depth = c.proxy_levels.get((target, int(level)), (0, 0, None, 0))
        specified = base is not None
        d = depth[0] if depth else int(specified)
        requested = None
    else:
        tex = c.bound_texture(tex_target)
        img = tex.level(int(level), face)
        specified = img is not None
        h, w = img.shape[-3:-1] if specified else (0, 0)
        d = (img.shape[0] if dims == 3 else 1) if specified else 0
        base = tex.base_format(int(level), face) if specified else None
        border = 0
        requested = getattr(tex, "requested_formats", {}).get((face, int(level))) if specified else None
    table = {E.GL_TEXTURE_WIDTH: w, E.GL_TEXTURE_HEIGHT: h if dims >= 2 else int(specified),
             E.GL_TEXTURE_INTERNAL_FORMAT: requested or pixels.BASE_ENUMS.get(base, 1), E.GL_TEXTURE_BORDER: border,
             E.GL_TEXTURE_DEPTH: d}
    if pname in table:
        return int(table[pname])
    if pname in (_R, _G, _B, _A, _L, _I):
        return 8 if pname in COMPONENT_SIZES[base] else 0   # every component is stored in 8 bits
    if pname == E.GL_TEXTURE_DEPTH_SIZE:
        return 24 if base == T.BASE_DEPTH else 0
    return invalid_enum(c)


glGetTexLevelParameterfv = glGetTexLevelParameteriv


__all__ = [n for n in dir() if n.startswith("gl")]
