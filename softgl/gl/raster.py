"""Capabilities, rasterization and per-fragment state, clearing and reading pixels (GL 2.1 chapters 3-4)."""
import math
import numpy as np

from . import _enums as E
from . import pixels
from .context import (CAPABILITIES, UNIT_CAPABILITIES, COMPARE_FUNCS, FOG_MODES, BLEND_FACTORS, BLEND_EQUATIONS, STENCIL_OPS,
                      CULL_MODES, POLYGON_MODES)
from .dispatch import glfunc, invalid_enum, invalid_value, invalid_operation
from .draw_buffers import read_color_plane, reads_nothing
from .pixel_transfer import transfer
from ..core.framebuffer import depth_to_z24, z24_to_depth


@glfunc()
def glEnable(c, cap):
    if cap in UNIT_CAPABILITIES:
        return c.units[c.active_texture].enabled.add(cap)
    if cap not in CAPABILITIES:
        return invalid_enum(c)
    c.enabled.add(cap)
    if cap == E.GL_COLOR_MATERIAL:
        c.track_color_material(c.color)


@glfunc()
def glDisable(c, cap):
    if cap in UNIT_CAPABILITIES:
        return c.units[c.active_texture].enabled.discard(cap)
    if cap not in CAPABILITIES:
        return invalid_enum(c)
    c.enabled.discard(cap)


@glfunc(listable=False)
def glIsEnabled(c, cap):
    if cap in UNIT_CAPABILITIES:
        return cap in c.units[c.active_texture].enabled
    if cap in CAPABILITIES:
        return cap in c.enabled
    from .client_arrays import ARRAY_KINDS, _array_key
    if cap in ARRAY_KINDS:
        return _array_key(c, ARRAY_KINDS[cap]) in c.client_state
    invalid_enum(c)
    return False


def _clamp01(v):
    """GL's clamp to [0, 1]; NaN becomes 0, as Mesa's clamp gives it."""
    v = float(v)
    return 0.0 if v != v else min(max(v, 0.0), 1.0)


@glfunc()
def glClearColor(c, r, g, b, a):
    c.clear_color = tuple(_clamp01(v) for v in (r, g, b, a))


@glfunc()
def glClearDepth(c, depth):
    c.clear_depth = _clamp01(depth)


glClearDepthf = glClearDepth


@glfunc()
def glClearStencil(c, s):
    c.clear_stencil = int(s)


CLEAR_BITS = E.GL_COLOR_BUFFER_BIT | E.GL_DEPTH_BUFFER_BIT | E.GL_STENCIL_BUFFER_BIT | E.GL_ACCUM_BUFFER_BIT


@glfunc()
def glClear(c, mask):
    mask = int(mask)
    if mask & ~CLEAR_BITS:
        return invalid_value(c)
    if c.render_mode != E.GL_RENDER:
        return          # selection and feedback touch no pixels (Mesa clears only when rendering)
    if c.fbo is not None and c.drawing_nowhere():
        return
    rect = (0, 0, c.fb.width, c.fb.height)
    if E.GL_SCISSOR_TEST in c.enabled:
        sx, sy, sw, sh = c.scissor_box
        rect = (max(sx, 0), max(sy, 0), min(sx + sw, c.fb.width), min(sy + sh, c.fb.height))
    if mask & E.GL_ACCUM_BUFFER_BIT:
        from .accum import clear_accum
        clear_accum(c)
    from .draw_buffers import each_draw_plane
    each_draw_plane(c, lambda: c.fb.clear(
        rect, color=c.clear_color if mask & E.GL_COLOR_BUFFER_BIT else None,
        color_mask=c.color_mask if c.fb.has_alpha else c.color_mask[:3] + (False,),
        depth=c.clear_depth if mask & E.GL_DEPTH_BUFFER_BIT and c.depth_mask else None,
        stencil=c.clear_stencil if mask & E.GL_STENCIL_BUFFER_BIT else None,
        stencil_mask=c.stencil_writemask & 0xFF))


@glfunc()
def glColorMask(c, r, g, b, a):
    c.color_mask = (bool(r), bool(g), bool(b), bool(a))


@glfunc()
def glDepthMask(c, flag):
    c.depth_mask = bool(flag)


@glfunc()
def glDepthFunc(c, func):
    if func not in COMPARE_FUNCS:
        return invalid_enum(c)
    c.depth_func = func


@glfunc()
def glCullFace(c, mode):
    if mode not in CULL_MODES:
        return invalid_enum(c)
    c.cull_face_mode = mode


@glfunc()
def glFrontFace(c, mode):
    if mode not in (E.GL_CW, E.GL_CCW):
        return invalid_enum(c)
    c.front_face = mode


@glfunc()
def glPolygonMode(c, face, mode):
    if face not in (E.GL_FRONT, E.GL_BACK, E.GL_FRONT_AND_BACK) or mode not in POLYGON_MODES:
        return invalid_enum(c)
    if face in (E.GL_FRONT, E.GL_FRONT_AND_BACK):
        c.polygon_mode[0] = mode
    if face in (E.GL_BACK, E.GL_FRONT_AND_BACK):
        c.polygon_mode[1] = mode


@glfunc()
def glPolygonOffset(c, factor, units):
    c.polygon_offset = (float(factor), float(units))


@glfunc()
def glScissor(c, x, y, width, height):
    if not all(math.isfinite(v) for v in (x, y, width, height)) or width < 0 or height < 0:
        return invalid_value(c)
    c.scissor_box = tuple(min(max(int(v), -1 << 31), (1 << 31) - 1) for v in (x, y, width, height))  # GLint


@glfunc()
def glPointSize(c, size):
    if math.isnan(size):                # no error, as in Mesa; a NaN size would mean nothing to draw
        return None
    if not size > 0:
        return invalid_value(c)
    c.point_size = float(size)


@glfunc()
def glLineWidth(c, width):
    if math.isnan(width):                # no error, as in Mesa; a NaN width would mean nothing to draw
        return None
    if not width > 0:
        return invalid_value(c)
    c.line_width = float(width)


HINT_TARGETS = {E.GL_FOG_HINT, E.GL_LINE_SMOOTH_HINT, E.GL_POINT_SMOOTH_HINT, E.GL_POLYGON_SMOOTH_HINT,
                E.GL_PERSPECTIVE_CORRECTION_HINT, E.GL_GENERATE_MIPMAP_HINT, E.GL_TEXTURE_COMPRESSION_HINT,
                E.GL_FRAGMENT_SHADER_DERIVATIVE_HINT}


@glfunc()
def glHint(c, target, mode):
    if target not in HINT_TARGETS or mode not in (E.GL_FASTEST, E.GL_NICEST, E.GL_DONT_CARE):
        return invalid_enum(c)
    c.hints[target] = mode


# --- fog ------------------------------------------------------------------------

@glfunc()
def glFogf(c, pname, param):
    if pname == E.GL_FOG_MODE:
        if int(param) not in FOG_MODES:
            return invalid_enum(c)
        c.fog_mode = int(param)
    elif pname == E.GL_FOG_DENSITY:
        if param < 0:
            return invalid_value(c)
        c.fog_density = float(param)
    elif pname == E.GL_FOG_START:
        c.fog_start = float(param)
    elif pname == E.GL_FOG_END:
        c.fog_end = float(param)
    elif pname == E.GL_FOG_INDEX:
        c.fog_index = float(param)
    elif pname == E.GL_FOG_COORD_SRC:
        if int(param) not in (E.GL_FRAGMENT_DEPTH, E.GL_FOG_COORD):
            return invalid_enum(c)
        c.fog_coord_src = int(param)
    else:
        return invalid_enum(c)


@glfunc()
def glFogfv(c, pname, params):
    if pname == E.GL_FOG_COLOR:
        v = np.asarray(params, np.float64).reshape(-1)
        if v.size == 3:                 # PyOpenGL passes 3 on; Mesa reads the 0 after them
            v = np.append(v, 0.0)
        if v.size < 4:
            raise ValueError(f"GL_FOG_COLOR needs 4 values, got {v.size}")
        c.fog_color = np.nan_to_num(np.clip(v[:4], 0.0, 1.0), nan=0.0)   # NaN: 0, as Mesa
    else:
        return glFogf.impl(c, pname, np.asarray(params, np.float64).reshape(-1)[0])


glFogi, glFogiv = glFogf, glFogfv


# --- fragment tests and blending -------------------------------------------------------

@glfunc()
def glAlphaFunc(c, func, ref):
    if func not in COMPARE_FUNCS:
        return invalid_enum(c)
    ref = float(ref)
    c.alpha_func = (func, 0.0 if ref != ref else min(max(ref, 0.0), 1.0))     # NaN: 0, as Mesa


@glfunc()
def glBlendFunc(c, sfactor, dfactor):
    if sfactor not in BLEND_FACTORS or dfactor not in BLEND_FACTORS:
        return invalid_enum(c)
    c.blend_func = (sfactor, dfactor, sfactor, dfactor)


@glfunc()
def glBlendFuncSeparate(c, src_rgb, dst_rgb, src_alpha, dst_alpha):
    if any(f not in BLEND_FACTORS for f in (src_rgb, dst_rgb, src_alpha, dst_alpha)):
        return invalid_enum(c)
    c.blend_func = (src_rgb, dst_rgb, src_alpha, dst_alpha)


@glfunc()
def glBlendEquation(c, mode):
    if mode not in BLEND_EQUATIONS:
        return invalid_enum(c)
    c.blend_equation = (mode, mode)


@glfunc()
def glBlendEquationSeparate(c, mode_rgb, mode_alpha):
    if mode_rgb not in BLEND_EQUATIONS or mode_alpha not in BLEND_EQUATIONS:
        return invalid_enum(c)
    c.blend_equation = (mode_rgb, mode_alpha)


@glfunc()
def glBlendColor(c, r, g, b, a):
    c.blend_color = tuple(_clamp01(v) for v in (r, g, b, a))


STENCIL_FACES = {E.GL_FRONT: ("",), E.GL_BACK: ("back_",), E.GL_FRONT_AND_BACK: ("", "back_")}


def _stencil_faces(c, face):
    """The prefixes of the context's stencil state of ``face`` (GL_FRONT, GL_BACK or
    GL_FRONT_AND_BACK; anything else sets GL_INVALID_ENUM and gives none)."""
    faces = STENCIL_FACES.get(face)
    if faces is None:
        invalid_enum(c)
        return ()
    return faces


@glfunc()
def glStencilFuncSeparate(c, face, func, ref, mask):
    """The stencil test of front-facing polygons and every other primitive (GL_FRONT), of
    back-facing polygons (GL_BACK) or of both (GL 2.0 section 4.1.5)."""
    faces = _stencil_faces(c, face)
    if not faces:
        return
    if func not in COMPARE_FUNCS:
        return invalid_enum(c)
    for prefix in faces:
        setattr(c, f"stencil_{prefix}func", (func, min(max(int(ref), 0), 255), int(mask) & 0xFFFFFFFF))


@glfunc()
def glStencilOpSeparate(c, face, sfail, dpfail, dppass):
    faces = _stencil_faces(c, face)
    if not faces:
        return
    if any(o not in STENCIL_OPS for o in (sfail, dpfail, dppass)):
        return invalid_enum(c)
    for prefix in faces:
        setattr(c, f"stencil_{prefix}op", (sfail, dpfail, dppass))


@glfunc()
def glStencilMaskSeparate(c, face, mask):
    for prefix in _stencil_faces(c, face):
        # kept whole for glGet, as Mesa; 8 bits are used
        setattr(c, f"stencil_{prefix}writemask", int(mask) & 0xFFFFFFFF)


@glfunc()
def glStencilFunc(c, func, ref, mask):
    glStencilFuncSeparate.impl(c, E.GL_FRONT_AND_BACK, func, ref, mask)


@glfunc()
def glStencilOp(c, sfail, dpfail, dppass):
    glStencilOpSeparate.impl(c, E.GL_FRONT_AND_BACK, sfail, dpfail, dppass)


@glfunc()
def glStencilMask(c, mask):
    glStencilMaskSeparate.impl(c, E.GL_FRONT_AND_BACK, mask)


# --- whole-frame calls ----------------------------------------------------------------

@glfunc(listable=False)
def glFinish(c):
    pass  # every draw has completed when its call returns


@glfunc(listable=False)
def glFlush(c):
    pass


# What PyOpenGL's reads set before reading into an array of their own (OpenGL.images'
# SetupPixelRead: setupDefaultTransferMode, then rankPacking(rank) for an image of rank - 1
# dimensions); the state stays so after
_PYOPENGL_RANK_PACKING = {
    2: ((E.GL_PACK_ROW_LENGTH, 0), (E.GL_PACK_SKIP_ROWS, 0), (E.GL_PACK_ALIGNMENT, 1)),
    3: ((E.GL_PACK_SKIP_IMAGES, 0), (E.GL_PACK_IMAGE_HEIGHT, 0), (E.GL_PACK_ALIGNMENT, 1)),
    4: ((E.GL_PACK_ALIGNMENT, 1),),
}


def pyopengl_pack_state(type, rank=3):
    """Set the pack state as PyOpenGL's glReadPixels and glGetTexImage do when they make the
    array they return (for a ``type`` PyOpenGL has an array type for): rows tightly packed
    (GL_PACK_ALIGNMENT 1, which the program then reads back), as PyOpenGL returns 3 x 2 RGB
    pixels in 18 bytes."""
    if type not in pixels.TYPE_DTYPES and type not in pixels.PACKED_TYPES:
        return
    for pname, value in ((E.GL_PACK_SWAP_BYTES, 0), (E.GL_PACK_LSB_FIRST, 0)) + _PYOPENGL_RANK_PACKING[rank]:
        glPixelStorei(pname, value)


@glfunc(listable=False)
def glPixelStorei(c, pname, param):
    if pname in (E.GL_PACK_ALIGNMENT, E.GL_UNPACK_ALIGNMENT):
        if int(param) not in (1, 2, 4, 8):
            return invalid_value(c)
        setattr(c, "pack_alignment" if pname == E.GL_PACK_ALIGNMENT else "unpack_alignment", int(param))
    elif pname in (E.GL_UNPACK_SWAP_BYTES, E.GL_UNPACK_LSB_FIRST, E.GL_PACK_SWAP_BYTES, E.GL_PACK_LSB_FIRST):
        c.pixel_store[pname] = int(param != 0)      # booleans: any value, as Mesa
    elif pname in (E.GL_UNPACK_ROW_LENGTH, E.GL_UNPACK_SKIP_ROWS, E.GL_UNPACK_SKIP_PIXELS,
                   E.GL_PACK_ROW_LENGTH, E.GL_PACK_SKIP_ROWS, E.GL_PACK_SKIP_PIXELS,
                   E.GL_UNPACK_IMAGE_HEIGHT, E.GL_UNPACK_SKIP_IMAGES, E.GL_PACK_IMAGE_HEIGHT, E.GL_PACK_SKIP_IMAGES):
        if int(param) < 0:
            return invalid_value(c)
        c.pixel_store[pname] = int(param)
    else:
        return invalid_enum(c)


glPixelStoref = glPixelStorei

READ_FORMATS = {E.GL_RGBA: 4, E.GL_RGB: 3, E.GL_RED: 1, E.GL_GREEN: 1, E.GL_BLUE: 1, E.GL_ALPHA: 1,
                E.GL_LUMINANCE: 1, E.GL_LUMINANCE_ALPHA: 2, E.GL_DEPTH_COMPONENT: 1, E.GL_STENCIL_INDEX: 1,
                E.GL_BGRA: 4, E.GL_BGR: 3}
READ_TYPES = {E.GL_UNSIGNED_BYTE, E.GL_FLOAT, E.GL_BYTE, E.GL_SHORT, E.GL_UNSIGNED_SHORT, E.GL_INT,
              E.GL_UNSIGNED_INT}


def glReadPixels(x, y, width, height, format, type, array=None, outputType=bytes):
    """Read a block of pixels, as PyOpenGL returns it.

    GL_UNSIGNED_BYTE gives ``bytes`` (rows bottom first, tightly packed: without ``array``
    the call sets GL_PACK_ALIGNMENT to 1 first, as PyOpenGL's does); GL_FLOAT gives a float32 array, the other integer
    types (GL_BYTE ... GL_UNSIGNED_INT) an array of that type, each component
    ``round(c * max)`` for the type's largest value, and a packed type
    (GL_UNSIGNED_SHORT_5_6_5, ...) an array of its elements. As in PyOpenGL, an array holds
    the pixels in GL's order (rows bottom first) but has the shape (width, height,
    components), or (width, height) for one component or a packed type:
    ``a.reshape(height, width, -1)`` is the image. PyOpenGL's ``array`` (written into and
    returned) and ``outputType`` (not ``bytes``: GL_UNSIGNED_BYTE as a uint8 array too)
    are taken as there (:func:`softgl.gl.aliases.read_back`).
    """
    from .aliases import read_back
    if array is None:
        pyopengl_pack_state(type)
    result = _read_pixels(x, y, width, height, format, type)
    if result is None:
        return None
    ncomp = READ_FORMATS[format] if type not in pixels.PACKED_TYPES else 1
    shape = (int(width), int(height)) + ((ncomp,) if ncomp > 1 else ())
    return read_back(result, type, shape, array, outputType)


def _mesa_depth_values(c, depth, type):
    """The depth plane's values read back as ``type``, as Mesa reads its Z24 buffer.

    Without GL_DEPTH_SCALE / _BIAS, GL_UNSIGNED_INT copies the 24 bits with the top 8
    repeated below them (u_format_zs.c z24_unorm_to_z32_unorm). Otherwise each depth is
    unpacked to float32 k / (2**24 - 1), scaled, biased and clamped, and packed by
    _mesa_pack_depth_span's macros: truncating for GL_UNSIGNED_BYTE (X * 255.0F), GL_BYTE
    ((int(255.0F * X) - 1) / 2), GL_SHORT ((int(65535.0F * X) - 1) / 2), GL_UNSIGNED_INT
    (X * 4294967295.0) and GL_INT (2147483647.0 * X); GL_UNSIGNED_SHORT rounds to even.
    """
    k = depth_to_z24(depth).astype(np.int64)
    t = transfer(c)
    plain = t.params[E.GL_DEPTH_SCALE] == 1.0 and t.params[E.GL_DEPTH_BIAS] == 0.0
    if type == E.GL_UNSIGNED_INT and plain:
        return ((k << 8) | (k >> 16)).astype(np.uint32)
    f = z24_to_depth(k)
    if not plain:
        f = t.apply_depth(f).astype(np.float32)
    f32 = np.float32
    if type == E.GL_FLOAT:
        return f
    if type == E.GL_UNSIGNED_BYTE:
        return np.trunc(f * f32(255.0)).astype(np.uint8)
    if type == E.GL_UNSIGNED_SHORT:
        return np.rint(f * f32(65535.0)).astype(np.uint16)
    if type in (E.GL_BYTE, E.GL_SHORT):
        scaled = np.trunc(f * f32(255.0 if type == E.GL_BYTE else 65535.0)).astype(np.int64)
        return np.trunc((scaled - 1) / 2.0).astype(pixels.TYPE_DTYPES[type])    # C's division
    if type == E.GL_UNSIGNED_INT:
        return np.trunc(f.astype(np.float64) * 4294967295.0).astype(np.uint32)
    return np.trunc(f.astype(np.float64) * 2147483647.0).astype(np.int32)     # GL_INT


@glfunc(listable=False)
def _read_pixels(c, x, y, width, height, format, type):
    packed = type in pixels.PACKED_TYPES
    if width < 0 or height < 0:         # Mesa checks the size before the format and type
        return invalid_value(c)
    error = pixels.format_type_error(format, type, READ_FORMATS)
    if not error and not (type in READ_TYPES or packed):
        error = E.GL_INVALID_ENUM
    if error:
        return c.set_error(error)
    if c.fbo is not None:
        from .framebuffer_objects import read_framebuffer, read_incomplete, read_lacks
        if read_incomplete(c):
            return c.set_error(E.GL_INVALID_FRAMEBUFFER_OPERATION)
        if read_lacks(c, format):
            return invalid_operation(c)
    if format not in (E.GL_DEPTH_COMPONENT, E.GL_STENCIL_INDEX) and reads_nothing(c):
        return invalid_operation(c)
    x, y, width, height = int(x), int(y), int(width), int(height)
    fb = c.fb if c.fbo is None else read_framebuffer(c)
    ncomp = READ_FORMATS[format]
    # pixels outside the framebuffer read as zeros (undefined in GL)
    if format == E.GL_DEPTH_COMPONENT and not packed:
        values = _mesa_depth_values(c, pixels.read_block(fb.depth, x, y, width, height), type)
        if type != E.GL_UNSIGNED_BYTE:
            return values.reshape(width, height)
        return _pad_rows(values, width, 1, height, c.pack_alignment)
    if format == E.GL_DEPTH_COMPONENT:
        depth = pixels.read_block(fb.depth, x, y, width, height)
        out = transfer(c).apply_depth(depth)[..., None].astype(np.float64)
    elif format == E.GL_STENCIL_INDEX:
        stencil = transfer(c).apply_stencil(pixels.read_block(fb.stencil, x, y, width, height)) & 0xFF
        out = stencil[..., None].astype(np.float64)
    else:
        rgba = pixels.read_block(read_color_plane(c), x, y, width, height).astype(np.float64) / 255.0
        t = transfer(c)
        if t.color_ops():
            rgba = np.clip(t.apply_color(rgba), 0.0, 1.0).astype(np.float64)
        if format in (E.GL_LUMINANCE, E.GL_LUMINANCE_ALPHA):
            # GL 2.1 section 4.3.2: a read's luminance is R + G + B, clamped to [0, 1]
            rgba = rgba.copy()
            rgba[..., 0] = np.clip(rgba[..., 0] + rgba[..., 1] + rgba[..., 2], 0.0, 1.0)
        out = rgba[..., pixels.CHANNELS[format]]
    if packed:                  # one element per pixel: GL's order, in an array PyOpenGL shapes (width, height)
        return pixels.pack_fields(out, type).reshape(width, height)
    if type != E.GL_UNSIGNED_BYTE:
        if type == E.GL_FLOAT:
            arr = out.astype(np.float32)
        elif format == E.GL_STENCIL_INDEX:
            arr = out.astype(pixels.TYPE_DTYPES[type])
        else:
            arr = pixels.from_unit_float(out, type)
        return arr.reshape((width, height) if ncomp == 1 else (width, height, ncomp))
    if format == E.GL_STENCIL_INDEX:
        data = out.astype(np.uint8)
    else:
        data = np.round(out * 255.0).astype(np.uint8)
    return _pad_rows(data, width, ncomp, height, c.pack_alignment)


def _pad_rows(data, width, ncomp, height, alignment):
    """uint8 pixel rows as bytes, each padded to a multiple of GL_PACK_ALIGNMENT."""
    row = width * ncomp
    pad = (-row) % alignment
    if pad:
        data = np.concatenate([data.reshape(height, row), np.zeros((height, pad), np.uint8)], 1)
    return data.tobytes()
