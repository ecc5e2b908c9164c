"""Texture objects, images, parameters, the texture environment and texture-coordinate
generation (GL 2.1 sections 2.12.4, 3.8; ARB_multitexture, ARB_texture_env_combine,
EXT_texture_filter_anisotropic). State only: sampling lives in :mod:`softgl.core`.
"""
import functools
import math

import numpy as np

from ..core import texture as T
from . import _enums as E
from . import pixels
from .pixel_transfer import copied_block
from .context import CURRENT, MAX_TEXTURE_UNITS, TEXTURE_TARGETS, current
from .dispatch import glfunc, invalid_enum, invalid_value, invalid_operation

MAX_TEXTURE_SIZE = T.MAX_TEXTURE_SIZE
MAX_LEVELS = int(math.log2(MAX_TEXTURE_SIZE)) + 1
MAX_3D_TEXTURE_SIZE = T.MAX_3D_TEXTURE_SIZE
MAX_3D_LEVELS = int(math.log2(MAX_3D_TEXTURE_SIZE)) + 1
MAX_ANISOTROPY = 16.0

CUBE_FACES = {E.GL_TEXTURE_CUBE_MAP_POSITIVE_X + k: k for k in range(6)}
PROXIES = {E.GL_PROXY_TEXTURE_1D: E.GL_TEXTURE_1D, E.GL_PROXY_TEXTURE_2D: E.GL_TEXTURE_2D,
           E.GL_PROXY_TEXTURE_CUBE_MAP: E.GL_TEXTURE_CUBE_MAP, E.GL_PROXY_TEXTURE_3D: E.GL_TEXTURE_3D}

WRAPS = {E.GL_REPEAT: T.WRAP_REPEAT, E.GL_MIRRORED_REPEAT: T.WRAP_MIRRORED_REPEAT,
         E.GL_CLAMP_TO_EDGE: T.WRAP_CLAMP_TO_EDGE, E.GL_CLAMP_TO_BORDER: T.WRAP_CLAMP_TO_BORDER,
         E.GL_CLAMP: T.WRAP_CLAMP}
MIN_FILTERS = {E.GL_NEAREST: T.NEAREST, E.GL_LINEAR: T.LINEAR,
               E.GL_NEAREST_MIPMAP_NEAREST: T.NEAREST_MIPMAP_NEAREST,
               E.GL_LINEAR_MIPMAP_NEAREST: T.LINEAR_MIPMAP_NEAREST,
               E.GL_NEAREST_MIPMAP_LINEAR: T.NEAREST_MIPMAP_LINEAR,
               E.GL_LINEAR_MIPMAP_LINEAR: T.LINEAR_MIPMAP_LINEAR}
MAG_FILTERS = {E.GL_NEAREST: T.NEAREST, E.GL_LINEAR: T.LINEAR}
ENV_MODES = {E.GL_REPLACE: T.ENV_REPLACE, E.GL_MODULATE: T.ENV_MODULATE, E.GL_DECAL: T.ENV_DECAL,
             E.GL_BLEND: T.ENV_BLEND, E.GL_ADD: T.ENV_ADD, E.GL_COMBINE: T.ENV_COMBINE}
COMBINE_RGB = {E.GL_REPLACE: T.C_REPLACE, E.GL_MODULATE: T.C_MODULATE, E.GL_ADD: T.C_ADD,
               E.GL_ADD_SIGNED: T.C_ADD_SIGNED, E.GL_INTERPOLATE: T.C_INTERPOLATE,
               E.GL_SUBTRACT: T.C_SUBTRACT, E.GL_DOT3_RGB: T.C_DOT3_RGB, E.GL_DOT3_RGBA: T.C_DOT3_RGBA}
COMBINE_ALPHA = {k: v for k, v in COMBINE_RGB.items() if k not in (E.GL_DOT3_RGB, E.GL_DOT3_RGBA)}
SOURCES = {E.GL_TEXTURE: T.SRC_TEXTURE, E.GL_CONSTANT: T.SRC_CONSTANT, E.GL_PRIMARY_COLOR: T.SRC_PRIMARY_COLOR,
           E.GL_PREVIOUS: T.SRC_PREVIOUS, **{E.GL_TEXTURE0 + n: T.SRC_TEXTURE0 + n for n in range(MAX_TEXTURE_UNITS)}}
OPERANDS_RGB = {E.GL_SRC_COLOR: T.OP_SRC_COLOR, E.GL_ONE_MINUS_SRC_COLOR: T.OP_ONE_MINUS_SRC_COLOR,
                E.GL_SRC_ALPHA: T.OP_SRC_ALPHA, E.GL_ONE_MINUS_SRC_ALPHA: T.OP_ONE_MINUS_SRC_ALPHA}
OPERANDS_ALPHA = {E.GL_SRC_ALPHA: T.OP_SRC_ALPHA, E.GL_ONE_MINUS_SRC_ALPHA: T.OP_ONE_MINUS_SRC_ALPHA}
# glTexEnv combine pnames -> (TexEnv field, index or None, value table)
COMBINE_PNAMES = {
    E.GL_COMBINE_RGB: ("combine_rgb", None, COMBINE_RGB),
    E.GL_COMBINE_ALPHA: ("combine_alpha", None, COMBINE_ALPHA),
    **{E.GL_SOURCE0_RGB + k: ("source_rgb", k, SOURCES) for k in range(3)},
    **{E.GL_SOURCE0_ALPHA + k: ("source_alpha", k, SOURCES) for k in range(3)},
    **{E.GL_OPERAND0_RGB + k: ("operand_rgb", k, OPERANDS_RGB) for k in range(3)},
    **{E.GL_OPERAND0_ALPHA + k: ("operand_alpha", k, OPERANDS_ALPHA) for k in range(3)},
}
GEN_COORDS = {E.GL_S: 0, E.GL_T: 1, E.GL_R: 2, E.GL_Q: 3}
# glGetTexEnv: the GL enum of each stored value (every table above is one-to-one)
_ENV_MODE_ENUMS = {v: k for k, v in ENV_MODES.items()}
_COMBINE_ENUMS = {pname: (field, index, {v: k for k, v in table.items()})
                  for pname, (field, index, table) in COMBINE_PNAMES.items()}


def _inverse(m):
    if not np.isfinite(m).all():          # pinv of NaN or inf does not converge
        return np.eye(4)
    try:
        return np.linalg.inv(m)
    except np.linalg.LinAlgError:
        return np.linalg.pinv(m)


def _scalar_or_vector(param):
    if isinstance(param, (int, float, np.integer, np.floating)):
        return float(param), None
    v = tuple(float(x) for x in np.asarray(param, np.float64).reshape(-1))
    return (v[0] if v else 0.0), v


# --- texture objects ---------------------------------------------------------------

@glfunc(listable=False)
def glGenTextures(c, n):
    """``n`` unused texture names: one int for n = 1, else a uint32 array (as PyOpenGL)."""
    n = int(n)
    if n < 0:
        invalid_value(c)
        return None
    names = []
    while len(names) < n:
        name = c.next_texture_name
        c.next_texture_name += 1
        if name not in c.textures:
            names.append(name)
            c.textures[name] = None        # reserved; the object is made by glBindTexture
    if n == 1:
        return np.uint32(names[0])
    return np.array(names, np.uint32)


@glfunc()
def glBindTexture(c, target, texture):
    if target not in TEXTURE_TARGETS:
        return invalid_enum(c)
    name = int(texture)
    if name:
        tex = c.textures.get(name)
        if tex is None:
            c.textures[name] = T.Texture(TEXTURE_TARGETS[target])
        elif tex.target != TEXTURE_TARGETS[target]:
            return invalid_operation(c)
    c.units[c.active_texture].bound[target] = name


def _names(args):
    """glDeleteTextures(textures) or (n, textures): the names as ints."""
    textures = args[-1]
    if isinstance(textures, (int, np.integer)):
        names = [int(textures)]
    else:
        names = [int(x) for x in np.asarray(textures).reshape(-1)]
    if len(args) == 2:
        names = names[:int(args[0])]
    return names


@glfunc(listable=False)
def glDeleteTextures(c, *args):
    for name in _names(args):
        if name and name in c.textures:
            del c.textures[name]
            for st in c.units:            # a deleted bound texture reverts to the default
                for target, bound in st.bound.items():
                    if bound == name:
                        st.bound[target] = 0


@glfunc(listable=False)
def glIsTexture(c, texture):
    return bool(c.textures.get(int(texture)) is not None)


@glfunc()
def glPrioritizeTextures(c, *args):
    """glPrioritizeTextures(textures, priorities) or (n, textures, priorities)."""
    if len(args) == 3:
        n, names, priorities = int(args[0]), args[1], args[2]
    else:
        names, priorities = args
        n = None
    names = [int(x) for x in np.asarray(names).reshape(-1)][:n]
    priorities = np.asarray(priorities, np.float64).reshape(-1)
    if len(priorities) < len(names):
        return invalid_value(c)
    for name, p in zip(names, priorities):
        tex = c.textures.get(name)
        if tex is not None:
            tex.priority = min(max(float(p), 0.0), 1.0)


@glfunc(listable=False)
def glAreTexturesResident(c, *args):
    """Every texture lives in memory here: one GL_TRUE per name (PyOpenGL returns the array)."""
    names = _names(args[:2] if len(args) == 3 else args)
    if any(name == 0 or c.textures.get(name) is None for name in names):
        invalid_value(c)
    return np.ones(len(names), np.uint8)


def texture_memory(c=None):
    """Bytes that the texture images of context ``c`` (the current one) take, all levels."""
    from .context import current
    c = c or current()
    objects = [t for t in c.textures.values() if t is not None] + list(c.default_textures.values())
    return sum(t.memory_bytes() for t in objects)


@glfunc()           # compiled into display lists (GL 2.1 section 5.4 does not except it), as in Mesa
def glActiveTexture(c, texture):
    u = int(texture) - E.GL_TEXTURE0
    if not 0 <= u < MAX_TEXTURE_UNITS:
        return invalid_enum(c)
    c.active_texture = u


glActiveTextureARB = glActiveTexture


# --- images ------------------------------------------------------------------------

def _image_target(target, dims):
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


def _new_level(c, tex_target, internalformat, level, width, height, border, dims):
    """``(base format, level, width, height, border)`` as ints for a level about to be
    specified, or None (and GL_INVALID_VALUE) when the format or size breaks GL's rules."""
    base = pixels.INTERNAL_FORMATS.get(int(internalformat))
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
    _after_base_change(tex, level)


def _strip_border(img, border, dims):
    """Mesa drops texture borders (as llvmpipe has none): keep the inner image."""
    if not border:
        return img
    return img[border:-border, border:-border] if dims == 2 else img[:, border:-border]


def _after_base_change(tex, level):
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
            c.compiling.append((_replay_unpacked, (entry, args, (dict(c.pixel_store), c.unpack_alignment))))
            if c.compile_mode == E.GL_COMPILE:
                return None
        return entry(*args)
    return call


def _tex_image(c, dims, target, level, internalformat, width, height, border, fmt, gltype, data):
    spec = _image_target(target, dims)
    if spec is None:
        return invalid_enum(c)
    tex_target, face, proxy = spec
    if not 0 <= int(level) < MAX_LEVELS or int(width) < 0 or int(height) < 0 or int(border) not in (0, 1):
        return invalid_value(c)         # Mesa checks the level and sizes before the format and type
    error = pixels.format_type_error(fmt, gltype)
    if error:
        return c.set_error(error)
    if proxy:
        return _proxy_image(c, target, tex_target, level, internalformat, width, height, border, dims)
    checked = _new_level(c, tex_target, internalformat, level, width, height, border, dims)
    if checked is None:
        return None
    base, level, width, height, border = checked
    if data is None:
        img = T.expand_to_rgba(np.zeros((height, width, 4), np.uint8), base)
    else:
        try:
            img = pixels.client_to_texels(c, width, height, fmt, gltype, data, base)
        except pixels.ShortData:
            return invalid_operation(c)
    _store_level(c, tex_target, face, level, img, base, border, dims, internalformat)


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
    spec = _image_target(target, dims)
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
    _after_base_change(tex, int(level))


def _sub_image(c, dims, target, level, xoff, yoff, width, height, fmt, gltype, data):
    # Mesa's order: sizes, then the level, then format and type
    if int(level) >= 0 and _image_target(target, dims) is not None and (int(width) < 0 or int(height) < 0):
        return invalid_value(c)
    if _level_for_update(c, dims, target, level) is None:
        return None
    error = pixels.format_type_error(fmt, gltype)
    if error:
        return c.set_error(error)
    _replace_block(c, dims, target, level, xoff, yoff, width, height,
                   lambda base, w, h: pixels.client_to_texels(c, w, h, fmt, gltype, data, base))


@reads_client_image
@glfunc(listable=False)
def glTexSubImage1D(c, target, level, xoffset, width, format, type, pixels_):
    _sub_image(c, 1, target, level, xoffset, 0, width, 1, format, type, pixels_)


@reads_client_image
@glfunc(listable=False)
def glTexSubImage2D(c, target, level, xoffset, yoffset, width, height, format, type, pixels_):
    _sub_image(c, 2, target, level, xoffset, yoffset, width, height, format, type, pixels_)


def _copy_image(c, dims, target, level, internalformat, x, y, width, height, border):
    spec = _image_target(target, dims)
    if spec is None or spec[2]:
        return invalid_enum(c)
    tex_target, face, _ = spec
    # Mesa: a copy's unknown internal format is a bad enum, and so are the component
    # counts 1-4 glTexImage takes (GL 2.1 section 3.8.2 names only the format enums)
    if int(level) >= 0 and (int(internalformat) not in pixels.INTERNAL_FORMATS or int(internalformat) in (1, 2, 3, 4)):
        return invalid_enum(c)
    checked = _new_level(c, tex_target, internalformat, level, width, height, border, dims)
    if checked is None:
        return None
    base, level, width, height, border = checked
    rgba = copied_block(c, int(x), int(y), width, height)
    _store_level(c, tex_target, face, level, T.expand_to_rgba(rgba, base), base, border, dims, internalformat)


@glfunc()
def glCopyTexImage1D(c, target, level, internalformat, x, y, width, border):
    _copy_image(c, 1, target, level, internalformat, x, y, width, 1, border)


@glfunc()
def glCopyTexImage2D(c, target, level, internalformat, x, y, width, height, border):
    """Render to texture: a block of the colour buffer becomes a texture level."""
    _copy_image(c, 2, target, level, internalformat, x, y, width, height, border)


def _copy_sub_image(c, dims, target, level, xoff, yoff, x, y, width, height):
    _replace_block(c, dims, target, level, xoff, yoff, width, height,
                   lambda base, w, h: T.expand_to_rgba(copied_block(c, int(x), int(y), w, h), base))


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
    from .aliases import read_back
    result = _get_tex_image(target, level, format, type)
    if result is None:
        return None
    shape = result.shape if not isinstance(result, bytes) else _level_shape(target, level, len(result))
    return read_back(result, type, shape, array, outputType, bytes_into_array=True)


def _level_shape(target, level, nbytes):
    """PyOpenGL's shape for a level's GL_UNSIGNED_BYTE texels (``nbytes`` of them)."""
    c = current()
    dims = {E.GL_TEXTURE_1D: 1, E.GL_TEXTURE_3D: 3}.get(target, 2)
    tex_target, face, _ = _image_target(target, dims)
    img = c.bound_texture(tex_target).level(int(level), face)
    sides = (img.shape[1],) if dims == 1 else (img.shape[1], img.shape[0]) if dims == 2 else img.shape[:3][::-1]
    ncomp = nbytes // int(np.prod(sides))
    return tuple(sides) + ((ncomp,) if ncomp > 1 else ())


@glfunc(listable=False)
def _get_tex_image(c, target, level, format, type):
    dims = {E.GL_TEXTURE_1D: 1, E.GL_TEXTURE_3D: 3}.get(target, 2)
    spec = _image_target(target, dims)
    if spec is None or spec[2]:             # Mesa: the target, the level, then format and type
        return invalid_enum(c)
    if not 0 <= int(level) < (MAX_3D_LEVELS if dims == 3 else MAX_LEVELS):
        return invalid_value(c)
    error = pixels.format_type_error(format, type)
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
    out = pixels.texels_to_client(img, tex.base_formats[face][int(level)], format, type)
    if type == E.GL_UNSIGNED_BYTE:
        return out.tobytes()
    ncomp = 1 if type in pixels.PACKED_TYPES else pixels.FORMAT_COMPONENTS[format]
    shape = {1: (img.shape[1],), 2: (img.shape[1], img.shape[0])}.get(dims, volume[::-1])
    return np.ascontiguousarray(out).reshape(shape + ((ncomp,) if ncomp > 1 else ()))


# --- 3D textures (GL 1.2) -----------------------------------------------------------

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
    spec = _image_target(target, 3)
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
    _after_base_change(tex, level)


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
    _after_base_change(tex, level)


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


@glfunc()
def glGenerateMipmap(c, target):
    if target not in TEXTURE_TARGETS:
        return invalid_enum(c)
    tex = c.bound_texture(target)
    if tex.level(tex.sampler.base_level) is None:
        return invalid_operation(c)
    tex.generate_mipmaps()


glGenerateMipmapEXT = glGenerateMipmap


# --- parameters ---------------------------------------------------------------------

def _as_enum(value):
    """``value`` as the enum it names, or None where it is no whole number (NaN, inf, 0.5)."""
    return int(value) if math.isfinite(value) and value == int(value) else None


INT_MAX = 2 ** 31 - 1


def _float_level(value):
    """A texture level given as a float, converted as Mesa does: rounded half away from zero
    (-0.4 is 0, -0.5 is -1), anything above the float INT_MAX clamps to INT_MAX; NaN and
    what overflows an int (2**31 itself, -1e30) give INT_MIN, so None."""
    if isinstance(value, (int, np.integer)):           # glTexParameteri: taken as it is
        return int(value)
    v = float(np.float32(value))            # the GLfloat Mesa receives
    if math.isnan(v):
        return None
    if v > float(np.float32(INT_MAX)):
        return INT_MAX
    level = int(math.copysign(math.floor(abs(v) + 0.5), v)) if v > -2.0 ** 31 - 1 else None
    return None if level is None or level > INT_MAX else level


def _tex_parameter(c, target, pname, param):
    if target not in TEXTURE_TARGETS:
        return invalid_enum(c)
    tex = c.bound_texture(target)
    s = tex.sampler
    value, vector = _scalar_or_vector(param)
    enum = _as_enum(value)
    if pname in (E.GL_TEXTURE_WRAP_S, E.GL_TEXTURE_WRAP_T, E.GL_TEXTURE_WRAP_R):
        if enum not in WRAPS:
            return invalid_enum(c)
        k = (E.GL_TEXTURE_WRAP_S, E.GL_TEXTURE_WRAP_T, E.GL_TEXTURE_WRAP_R).index(pname)
        wrap = list(s.wrap)
        wrap[k] = WRAPS[enum]
        s.wrap = tuple(wrap)
    elif pname == E.GL_TEXTURE_MIN_FILTER:
        if enum not in MIN_FILTERS:
            return invalid_enum(c)
        s.min_filter = MIN_FILTERS[enum]
    elif pname == E.GL_TEXTURE_MAG_FILTER:
        if enum not in MAG_FILTERS:
            return invalid_enum(c)
        s.mag_filter = MAG_FILTERS[enum]
    elif pname == E.GL_TEXTURE_BORDER_COLOR:
        if vector is not None and len(vector) == 3:      # PyOpenGL passes 3 on; Mesa reads a 0 after them
            vector = tuple(vector) + (0.0,)
        if vector is None or len(vector) < 4:
            return invalid_value(c)
        s.border_color = tuple(0.0 if v != v else min(max(v, 0.0), 1.0) for v in vector[:4])  # NaN: 0, as Mesa
    elif pname == E.GL_TEXTURE_MIN_LOD:
        s.min_lod = value
    elif pname == E.GL_TEXTURE_MAX_LOD:
        s.max_lod = value
    elif pname in (E.GL_TEXTURE_BASE_LEVEL, E.GL_TEXTURE_MAX_LEVEL):
        level = _float_level(param if isinstance(param, (int, np.integer)) else value)
        if level is None or level < 0:
            return invalid_value(c)
        if pname == E.GL_TEXTURE_BASE_LEVEL:
            s.base_level = level
        else:
            s.max_level = level
    elif pname == E.GL_TEXTURE_LOD_BIAS:
        s.lod_bias = value
    elif pname == E.GL_TEXTURE_MAX_ANISOTROPY_EXT:
        if value < 1.0:
            return invalid_value(c)
        s.max_anisotropy = min(value, MAX_ANISOTROPY)
    elif pname == E.GL_GENERATE_MIPMAP:
        s.generate_mipmap = bool(value)
    elif pname == E.GL_TEXTURE_PRIORITY:
        tex.priority = min(max(value, 0.0), 1.0)
    elif pname in (E.GL_DEPTH_TEXTURE_MODE, E.GL_TEXTURE_COMPARE_MODE, E.GL_TEXTURE_COMPARE_FUNC):
        pass   # depth textures are not supported; accepted so programs run
    else:
        return invalid_enum(c)
    tex.touch()


@glfunc()
def glTexParameterf(c, target, pname, param):
    _tex_parameter(c, target, pname, param)


glTexParameteri = glTexParameterf
glTexParameterfv = glTexParameterf
glTexParameteriv = glTexParameterf


_INV_WRAPS = {v: k for k, v in WRAPS.items()}
_INV_MIN = {v: k for k, v in MIN_FILTERS.items()}
_INV_MAG = {v: k for k, v in MAG_FILTERS.items()}


def _tex_parameter_values(c, target, pname):
    if target not in TEXTURE_TARGETS:
        return None
    tex = c.bound_texture(target)
    s = tex.sampler
    table = {
        E.GL_TEXTURE_WRAP_S: (_INV_WRAPS[s.wrap[0]],), E.GL_TEXTURE_WRAP_T: (_INV_WRAPS[s.wrap[1]],),
        E.GL_TEXTURE_WRAP_R: (_INV_WRAPS[s.wrap[2]],), E.GL_TEXTURE_MIN_FILTER: (_INV_MIN[s.min_filter],),
        E.GL_TEXTURE_MAG_FILTER: (_INV_MAG[s.mag_filter],), E.GL_TEXTURE_BORDER_COLOR: s.border_color,
        E.GL_TEXTURE_MIN_LOD: (s.min_lod,), E.GL_TEXTURE_MAX_LOD: (s.max_lod,),
        E.GL_TEXTURE_BASE_LEVEL: (s.base_level,), E.GL_TEXTURE_MAX_LEVEL: (s.max_level,),
        E.GL_TEXTURE_LOD_BIAS: (s.lod_bias,), E.GL_TEXTURE_MAX_ANISOTROPY_EXT: (s.max_anisotropy,),
        E.GL_GENERATE_MIPMAP: (int(s.generate_mipmap),), E.GL_TEXTURE_PRIORITY: (tex.priority,),
        E.GL_TEXTURE_RESIDENT: (1,),
    }
    return table.get(pname)


def _get_answer(values, dtype):
    a = np.array(values, dtype)
    return a[0].item() if a.size == 1 else a


def _query_answer(c, values, as_int, colour):
    """A glGet*iv / glGet*fv answer, or GL_INVALID_ENUM for None; the integer form maps a
    colour's [0, 1] to the whole int range, as GL does."""
    if values is None:
        return invalid_enum(c)
    if not as_int:
        return _get_answer(values, np.float32)
    if colour:
        values = tuple(round(x * 2147483647.0) for x in values)
    return _get_answer(values, np.int32)


@glfunc(listable=False)
def glGetTexParameteriv(c, target, pname):
    return _query_answer(c, _tex_parameter_values(c, target, pname), True, pname == E.GL_TEXTURE_BORDER_COLOR)


@glfunc(listable=False)
def glGetTexParameterfv(c, target, pname):
    return _query_answer(c, _tex_parameter_values(c, target, pname), False, False)


_R, _G, _B, _A = E.GL_TEXTURE_RED_SIZE, E.GL_TEXTURE_GREEN_SIZE, E.GL_TEXTURE_BLUE_SIZE, E.GL_TEXTURE_ALPHA_SIZE
_L, _I = E.GL_TEXTURE_LUMINANCE_SIZE, E.GL_TEXTURE_INTENSITY_SIZE
# the GL_TEXTURE_*_SIZE queries that are non-zero for each base format
COMPONENT_SIZES = {None: set(), T.BASE_ALPHA: {_A}, T.BASE_LUMINANCE: {_L}, T.BASE_LUMINANCE_ALPHA: {_L, _A},
                   T.BASE_INTENSITY: {_I}, T.BASE_RGB: {_R, _G, _B}, T.BASE_RGBA: {_R, _G, _B, _A}}


@glfunc(listable=False)
def glGetTexLevelParameteriv(c, target, level, pname):
    dims = {E.GL_TEXTURE_1D: 1, E.GL_PROXY_TEXTURE_1D: 1, E.GL_TEXTURE_3D: 3, E.GL_PROXY_TEXTURE_3D: 3}.get(target, 2)
    spec = _image_target(target, dims)
    if spec is None:
        return invalid_enum(c)
    from .compressed import level_parameters        # GL_TEXTURE_COMPRESSED and its size, format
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
    return invalid_enum(c)


glGetTexLevelParameterfv = glGetTexLevelParameteriv


# --- texture environment ------------------------------------------------------------

def _tex_env(c, target, pname, param):
    st = c.units[c.active_texture]
    env = st.env
    value, vector = _scalar_or_vector(param)
    enum = _as_enum(value)
    if target == E.GL_TEXTURE_FILTER_CONTROL:
        if pname != E.GL_TEXTURE_LOD_BIAS:
            return invalid_enum(c)
        env.lod_bias = value
        return None
    if target == E.GL_POINT_SPRITE:
        if pname != E.GL_COORD_REPLACE:
            return invalid_enum(c)
        if enum not in (E.GL_TRUE, E.GL_FALSE):
            return invalid_value(c)
        st.coord_replace = enum == E.GL_TRUE    # point sprites' (s, t) across the point
        return None
    if target != E.GL_TEXTURE_ENV:
        return invalid_enum(c)
    if pname == E.GL_TEXTURE_ENV_MODE:
        if enum not in ENV_MODES:
            return invalid_enum(c)
        env.mode = ENV_MODES[enum]
    elif pname == E.GL_TEXTURE_ENV_COLOR:
        if vector is not None and len(vector) == 3:      # PyOpenGL passes 3 on; Mesa reads a 0 after them
            vector = tuple(vector) + (0.0,)
        if vector is None or len(vector) < 4:
            return invalid_value(c)
        env.color = tuple(0.0 if v != v else min(max(v, 0.0), 1.0) for v in vector[:4])   # NaN: 0, as Mesa
    elif pname in COMBINE_PNAMES:
        field, index, values = COMBINE_PNAMES[pname]
        if enum not in values:
            return invalid_enum(c)
        if index is None:
            setattr(env, field, values[enum])
        else:
            seq = list(getattr(env, field))
            seq[index] = values[enum]
            setattr(env, field, tuple(seq))
    elif pname in (E.GL_RGB_SCALE, E.GL_ALPHA_SCALE):
        if value not in (1.0, 2.0, 4.0):
            return invalid_value(c)
        setattr(env, "rgb_scale" if pname == E.GL_RGB_SCALE else "alpha_scale", value)
    else:
        return invalid_enum(c)


@glfunc()
def glTexEnvf(c, target, pname, param):
    _tex_env(c, target, pname, param)


glTexEnvi = glTexEnvf
glTexEnvfv = glTexEnvf
glTexEnviv = glTexEnvf


def _tex_env_values(c, target, pname):
    st = c.units[c.active_texture]
    env = st.env
    if target == E.GL_TEXTURE_FILTER_CONTROL and pname == E.GL_TEXTURE_LOD_BIAS:
        return (env.lod_bias,)
    if target == E.GL_POINT_SPRITE and pname == E.GL_COORD_REPLACE:
        return (int(st.coord_replace),)
    if target != E.GL_TEXTURE_ENV:
        return None
    if pname == E.GL_TEXTURE_ENV_MODE:
        return (_ENV_MODE_ENUMS[env.mode],)
    if pname == E.GL_TEXTURE_ENV_COLOR:
        return env.color
    if pname in _COMBINE_ENUMS:
        field, index, enums = _COMBINE_ENUMS[pname]
        value = getattr(env, field)
        return (enums[value if index is None else value[index]],)
    if pname == E.GL_RGB_SCALE:
        return (env.rgb_scale,)
    if pname == E.GL_ALPHA_SCALE:
        return (env.alpha_scale,)
    return None


@glfunc(listable=False)
def glGetTexEnviv(c, target, pname):
    return _query_answer(c, _tex_env_values(c, target, pname), True, pname == E.GL_TEXTURE_ENV_COLOR)


@glfunc(listable=False)
def glGetTexEnvfv(c, target, pname):
    return _query_answer(c, _tex_env_values(c, target, pname), False, False)


# --- texture-coordinate generation -------------------------------------------------

def _tex_gen(c, coord, pname, param):
    k = GEN_COORDS.get(coord)
    if k is None:
        return invalid_enum(c)
    st = c.units[c.active_texture]
    value, vector = _scalar_or_vector(param)
    if pname == E.GL_TEXTURE_GEN_MODE:
        mode = int(value)
        allowed = {E.GL_OBJECT_LINEAR, E.GL_EYE_LINEAR}
        if k < 2:
            allowed.add(E.GL_SPHERE_MAP)
        if k < 3:
            allowed |= {E.GL_REFLECTION_MAP, E.GL_NORMAL_MAP}
        if mode not in allowed:
            return invalid_enum(c)
        st.gen_mode[k] = mode
    elif pname in (E.GL_OBJECT_PLANE, E.GL_EYE_PLANE):
        if vector is None or len(vector) < 4:
            return invalid_value(c)
        plane = np.array(vector[:4])
        if pname == E.GL_OBJECT_PLANE:
            st.object_planes = st.object_planes.copy()
            st.object_planes[k] = plane
        else:
            # stored in eye space: p_eye . (plane M^-1) = p_object . plane
            st.eye_planes = st.eye_planes.copy()
            st.eye_planes[k] = plane @ _inverse(c.modelview)
    else:
        return invalid_enum(c)


@glfunc()
def glTexGeni(c, coord, pname, param):
    _tex_gen(c, coord, pname, param)


glTexGenf = glTexGend = glTexGeniv = glTexGenfv = glTexGendv = glTexGeni


@glfunc(listable=False)
def glGetTexGeniv(c, coord, pname):
    k = GEN_COORDS.get(coord)
    st = c.units[c.active_texture]
    if k is None:
        return invalid_enum(c)
    if pname == E.GL_TEXTURE_GEN_MODE:
        return int(st.gen_mode[k])
    if pname == E.GL_OBJECT_PLANE:
        return st.object_planes[k].astype(np.float64)
    if pname == E.GL_EYE_PLANE:
        return st.eye_planes[k].astype(np.float64)
    return invalid_enum(c)


glGetTexGenfv = glGetTexGendv = glGetTexGeniv


def texture_state_values(c, pname):
    """glGet values of texture state, or None for another pname."""
    st = c.units[c.active_texture]
    table = {
        E.GL_TEXTURE_BINDING_1D: (st.bound[E.GL_TEXTURE_1D],), E.GL_TEXTURE_BINDING_2D: (st.bound[E.GL_TEXTURE_2D],),
        E.GL_TEXTURE_BINDING_CUBE_MAP: (st.bound[E.GL_TEXTURE_CUBE_MAP],),
        E.GL_TEXTURE_BINDING_3D: (st.bound[E.GL_TEXTURE_3D],), E.GL_MAX_3D_TEXTURE_SIZE: (MAX_3D_TEXTURE_SIZE,),
        E.GL_MAX_TEXTURE_SIZE: (MAX_TEXTURE_SIZE,), E.GL_MAX_CUBE_MAP_TEXTURE_SIZE: (MAX_TEXTURE_SIZE,),
        E.GL_MAX_TEXTURE_LOD_BIAS: (T.MAX_TEXTURE_LOD_BIAS,),
        E.GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT: (MAX_ANISOTROPY,),
        E.GL_MAX_TEXTURE_COORDS: (MAX_TEXTURE_UNITS,), E.GL_MAX_TEXTURE_IMAGE_UNITS: (MAX_TEXTURE_UNITS,),
    }
    return table.get(pname)


__all__ = [n for n in dir() if n.startswith("gl")] + ["texture_memory"]
