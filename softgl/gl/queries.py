"""State queries: glGetError, glGetString, glGet*v, glGetLight*, glGetMaterial* (GL 2.1 chapter 6)."""
import numpy as np

from .. import __version__
from ..core.lighting import M_AMBIENT, M_DIFFUSE, M_SPECULAR, M_EMISSION, M_SHININESS
from . import _enums as E
from .context import MAX_LIGHTS, MAX_CLIP_PLANES, MAX_TEXTURE_UNITS, STACK_DEPTHS, CURRENT, current
from .dispatch import glfunc, invalid_enum
from .transforms import MAX_VIEWPORT


def glGetError():
    """Return and clear the first error recorded since the last call (GL_NO_ERROR if none)."""
    c = CURRENT.ctx or current()
    if c.prim_mode is not None:
        c.set_error(E.GL_INVALID_OPERATION)
        return E.GL_NO_ERROR
    err, c.error = c.error, E.GL_NO_ERROR
    return err


STRINGS = {
    E.GL_VENDOR: b"softgl",
    E.GL_RENDERER: b"softgl (NumPy + Numba CPU rasterizer)",
    E.GL_VERSION: f"2.1 softgl {__version__}".encode(),
    E.GL_SHADING_LANGUAGE_VERSION: b"1.20",
    E.GL_EXTENSIONS: b"GL_ARB_multitexture GL_EXT_blend_color GL_EXT_blend_minmax GL_EXT_blend_subtract "
                     b"GL_ARB_depth_texture GL_ARB_shadow GL_EXT_framebuffer_object GL_EXT_framebuffer_blit "
                     b"GL_EXT_packed_depth_stencil GL_ARB_shader_objects GL_ARB_vertex_shader GL_ARB_fragment_shader "
                     b"GL_ARB_shading_language_100 GL_WIN_phong_shading",
}


@glfunc(listable=False)
def glGetString(c, name):
    s = STRINGS.get(name)
    if s is None:
        invalid_enum(c)
    return s


PIXEL_STORE_NAMES = {E.GL_UNPACK_ROW_LENGTH, E.GL_UNPACK_SKIP_ROWS, E.GL_UNPACK_SKIP_PIXELS,
                     E.GL_PACK_ROW_LENGTH, E.GL_PACK_SKIP_ROWS, E.GL_PACK_SKIP_PIXELS,
                     E.GL_UNPACK_SWAP_BYTES, E.GL_UNPACK_LSB_FIRST, E.GL_PACK_SWAP_BYTES, E.GL_PACK_LSB_FIRST,
                     E.GL_UNPACK_IMAGE_HEIGHT, E.GL_UNPACK_SKIP_IMAGES, E.GL_PACK_IMAGE_HEIGHT, E.GL_PACK_SKIP_IMAGES}
UNSUPPORTED_STATE = {
    E.GL_EDGE_FLAG: (1,), E.GL_ATTRIB_STACK_DEPTH: (0,), E.GL_CLIENT_ATTRIB_STACK_DEPTH: (0,),
    E.GL_RENDER_MODE: (E.GL_RENDER,), E.GL_INDEX_MODE: (0,), E.GL_SAMPLE_BUFFERS: (0,),
}


# Functions ``f(ctx, pname)`` giving the values of the state a module keeps, or None;
# each such module adds its own (softgl.gl.attrib, feedback, stipple, evaluators).
EXTRA_STATE = []


def _state_values(c, pname):
    """Every gettable value as a flat tuple of numbers, or None for an unknown pname."""
    en = c.enabled
    if c.fbo is not None and c.fbo.installed is not None:
        from .framebuffer_objects import buffer_bits
        bits = buffer_bits(c, pname)
        if bits is not None:
            return bits
    fixed = {
        E.GL_MAX_LIGHTS: (MAX_LIGHTS,), E.GL_MAX_CLIP_PLANES: (MAX_CLIP_PLANES,),
        E.GL_MAX_MODELVIEW_STACK_DEPTH: (STACK_DEPTHS[E.GL_MODELVIEW],),
        E.GL_MAX_PROJECTION_STACK_DEPTH: (STACK_DEPTHS[E.GL_PROJECTION],),
        E.GL_MAX_TEXTURE_STACK_DEPTH: (STACK_DEPTHS[E.GL_TEXTURE],),
        E.GL_MAX_LIST_NESTING: (64,), E.GL_MAX_VIEWPORT_DIMS: (MAX_VIEWPORT, MAX_VIEWPORT),
        E.GL_MAX_TEXTURE_UNITS: (MAX_TEXTURE_UNITS,),
        E.GL_RED_BITS: (8,), E.GL_GREEN_BITS: (8,), E.GL_BLUE_BITS: (8,), E.GL_ALPHA_BITS: (8,),
        E.GL_DEPTH_BITS: (24,), E.GL_STENCIL_BITS: (8,), E.GL_SUBPIXEL_BITS: (8,),
        E.GL_POINT_SIZE_RANGE: (1.0, 255.0), E.GL_LINE_WIDTH_RANGE: (1.0, 255.0),
        E.GL_ALIASED_POINT_SIZE_RANGE: (1.0, 255.0), E.GL_ALIASED_LINE_WIDTH_RANGE: (1.0, 255.0),
        E.GL_RGBA_MODE: (1,),
    }
    if pname in fixed:
        return fixed[pname]
    if pname in PIXEL_STORE_NAMES:
        return (c.pixel_store.get(pname, 0),)
    for extra in EXTRA_STATE:              # the modules that keep their own state: attrib, feedback, ...
        v = extra(c, pname)
        if v is not None:
            return v
    if pname in UNSUPPORTED_STATE:          # state softgl has no calls to change: GL's initial value
        return UNSUPPORTED_STATE[pname]
    matrices = {E.GL_MODELVIEW_MATRIX: c.stacks[E.GL_MODELVIEW], E.GL_PROJECTION_MATRIX: c.stacks[E.GL_PROJECTION],
                E.GL_TEXTURE_MATRIX: c.texture_stacks[c.active_texture]}
    if pname in matrices:
        return tuple(matrices[pname][-1].T.reshape(-1))   # column-major, as GL returns it
    depths = {E.GL_MODELVIEW_STACK_DEPTH: E.GL_MODELVIEW, E.GL_PROJECTION_STACK_DEPTH: E.GL_PROJECTION}
    if pname in depths:
        return (len(c.stacks[depths[pname]]),)
    if pname == E.GL_TEXTURE_STACK_DEPTH:
        return (len(c.texture_stacks[c.active_texture]),)
    table = {
        E.GL_MATRIX_MODE: (c.matrix_mode,), E.GL_VIEWPORT: c.viewport, E.GL_DEPTH_RANGE: c.depth_range,
        E.GL_CURRENT_COLOR: c.color, E.GL_CURRENT_NORMAL: c.normal,
        E.GL_CURRENT_TEXTURE_COORDS: c.texcoord[c.active_texture],
        E.GL_COLOR_CLEAR_VALUE: c.clear_color, E.GL_DEPTH_CLEAR_VALUE: (c.clear_depth,),
        E.GL_STENCIL_CLEAR_VALUE: (c.clear_stencil,), E.GL_COLOR_WRITEMASK: c.color_mask,
        E.GL_DEPTH_WRITEMASK: (c.depth_mask,), E.GL_DEPTH_FUNC: (c.depth_func,),
        E.GL_CULL_FACE_MODE: (c.cull_face_mode,), E.GL_FRONT_FACE: (c.front_face,),
        E.GL_POLYGON_MODE: tuple(c.polygon_mode), E.GL_POLYGON_OFFSET_FACTOR: (c.polygon_offset[0],),
        E.GL_POLYGON_OFFSET_UNITS: (c.polygon_offset[1],), E.GL_SCISSOR_BOX: c.scissor_box,
        E.GL_POINT_SIZE: (c.point_size,), E.GL_LINE_WIDTH: (c.line_width,), E.GL_SHADE_MODEL: (c.shade_model,),
        E.GL_LIGHT_MODEL_AMBIENT: tuple(c.scene_ambient), E.GL_LIGHT_MODEL_LOCAL_VIEWER: (c.local_viewer,),
        E.GL_LIGHT_MODEL_TWO_SIDE: (c.two_side,), E.GL_LIGHT_MODEL_COLOR_CONTROL: (c.color_control,),
        E.GL_COLOR_MATERIAL_FACE: (c.color_material_face,), E.GL_COLOR_MATERIAL_PARAMETER: (c.color_material_mode,),
        E.GL_FOG_MODE: (c.fog_mode,), E.GL_FOG_DENSITY: (c.fog_density,), E.GL_FOG_START: (c.fog_start,),
        E.GL_FOG_END: (c.fog_end,), E.GL_FOG_COLOR: tuple(c.fog_color), E.GL_FOG_INDEX: (c.fog_index,),
        E.GL_FOG_COORD_SRC: (c.fog_coord_src,), E.GL_CURRENT_FOG_COORD: (c.fog_coord,),
        E.GL_CURRENT_SECONDARY_COLOR: c.secondary_color,
        E.GL_BLEND_SRC: (c.blend_func[0],), E.GL_BLEND_DST: (c.blend_func[1],),
        E.GL_BLEND_SRC_RGB: (c.blend_func[0],), E.GL_BLEND_DST_RGB: (c.blend_func[1],),
        E.GL_BLEND_SRC_ALPHA: (c.blend_func[2],), E.GL_BLEND_DST_ALPHA: (c.blend_func[3],),
        E.GL_BLEND_EQUATION_RGB: (c.blend_equation[0],), E.GL_BLEND_EQUATION_ALPHA: (c.blend_equation[1],),
        E.GL_BLEND_COLOR: c.blend_color, E.GL_ALPHA_TEST_FUNC: (c.alpha_func[0],),
        E.GL_ALPHA_TEST_REF: (c.alpha_func[1],), E.GL_STENCIL_FUNC: (c.stencil_func[0],),
        E.GL_STENCIL_REF: (c.stencil_func[1],), E.GL_STENCIL_VALUE_MASK: (c.stencil_func[2],),
        E.GL_STENCIL_WRITEMASK: (c.stencil_writemask,), E.GL_STENCIL_FAIL: (c.stencil_op[0],),
        E.GL_STENCIL_PASS_DEPTH_FAIL: (c.stencil_op[1],), E.GL_STENCIL_PASS_DEPTH_PASS: (c.stencil_op[2],),
        E.GL_STENCIL_BACK_FUNC: (c.stencil_back_func[0],), E.GL_STENCIL_BACK_REF: (c.stencil_back_func[1],),
        E.GL_STENCIL_BACK_VALUE_MASK: (c.stencil_back_func[2],),
        E.GL_STENCIL_BACK_WRITEMASK: (c.stencil_back_writemask,),
        E.GL_STENCIL_BACK_FAIL: (c.stencil_back_op[0],), E.GL_STENCIL_BACK_PASS_DEPTH_FAIL: (c.stencil_back_op[1],),
        E.GL_STENCIL_BACK_PASS_DEPTH_PASS: (c.stencil_back_op[2],),
        E.GL_LIST_INDEX: (c.compile_index if c.compiling is not None else 0,),
        E.GL_LIST_MODE: (c.compile_mode if c.compiling is not None else 0,), E.GL_LIST_BASE: (c.list_base,),
        E.GL_ACTIVE_TEXTURE: (E.GL_TEXTURE0 + c.active_texture,),
        E.GL_CLIENT_ACTIVE_TEXTURE: (E.GL_TEXTURE0 + c.client_active_texture,),
        E.GL_PACK_ALIGNMENT: (c.pack_alignment,), E.GL_UNPACK_ALIGNMENT: (c.unpack_alignment,),
    }
    if pname in table:
        return tuple(table[pname])
    from .context import CAPABILITIES, UNIT_CAPABILITIES
    if pname in CAPABILITIES:
        return (pname in en,)
    if pname in UNIT_CAPABILITIES:
        return (pname in c.units[c.active_texture].enabled,)
    from .textures.objects import texture_state_values
    v = texture_state_values(c, pname)
    if v is not None:
        return v
    from .bitmap import raster_state_values
    from .pixel_transfer import transfer_state_values
    from .drawpixels import zoom_state_values
    from .accum import accum_state_values
    from .draw_buffers import buffer_state_values
    for values in (raster_state_values, transfer_state_values, zoom_state_values, accum_state_values,
                   buffer_state_values):
        v = values(c, pname)
        if v is not None:
            return v
    if pname in c.hints or pname in (E.GL_FOG_HINT, E.GL_PERSPECTIVE_CORRECTION_HINT, E.GL_LINE_SMOOTH_HINT,
                                     E.GL_FRAGMENT_SHADER_DERIVATIVE_HINT):
        return (c.hints.get(pname, E.GL_DONT_CARE),)
    return None


LINEAR_TO_INT = {E.GL_CURRENT_COLOR, E.GL_COLOR_CLEAR_VALUE, E.GL_FOG_COLOR, E.GL_LIGHT_MODEL_AMBIENT,
                 E.GL_BLEND_COLOR, E.GL_DEPTH_RANGE, E.GL_DEPTH_CLEAR_VALUE, E.GL_ALPHA_TEST_REF,
                 E.GL_CURRENT_NORMAL, E.GL_CURRENT_RASTER_COLOR, E.GL_ACCUM_CLEAR_VALUE,
                 E.GL_CURRENT_SECONDARY_COLOR}
UNSIGNED_STATE = {E.GL_STENCIL_WRITEMASK, E.GL_STENCIL_VALUE_MASK, E.GL_STENCIL_BACK_WRITEMASK,
                  E.GL_STENCIL_BACK_VALUE_MASK}


def _get(c, pname, dtype):
    v = _state_values(c, pname)
    if v is None:
        invalid_enum(c)
        return None
    a = np.array([float(x) for x in v], np.float64)
    if dtype is bool:
        a = a != 0
        return bool(a[0]) if a.size == 1 else a
    if pname in (E.GL_MODELVIEW_MATRIX, E.GL_PROJECTION_MATRIX, E.GL_TEXTURE_MATRIX):
        return a.reshape(4, 4).astype(dtype)
    if dtype is np.int32:
        # GL 2.1 section 6.1.2: colours, depths and normals map linearly to the integer range
        # (Mesa truncates), everything else rounds half away from zero; a value out of
        # int32's range gives what Mesa's C conversion gives on x86, INT_MIN
        if pname in LINEAR_TO_INT:      # (GLint)(x * (2**31 - 1)): x86 gives INT_MIN out of range
            a = np.trunc(a * 2147483647.0)
            a = np.where(np.isfinite(a) & (a >= -2147483648.0) & (a <= 2147483647.0), a, -2147483648.0)
        elif pname in UNSIGNED_STATE:   # Mesa clamps unsigned state to INT_MAX
            a = np.minimum(a, 2147483647.0)
        else:                           # (int) lroundf(x): 0 outside a long's range, else the low 32 bits
            a = np.where(a >= 0, np.floor(a + 0.5), np.ceil(a - 0.5))
            a = np.where(np.isfinite(a) & (np.abs(a) < 2.0 ** 63), a, 0.0)
            a = a.astype(np.int64).astype(np.uint64).astype(np.uint32).astype(np.float64)
            a = np.where(a >= 2.0 ** 31, a - 2.0 ** 32, a)
        a = a.astype(np.int32)
        return int(a[0]) if a.size == 1 else a
    a = a.astype(dtype)
    return dtype(a[0]) if a.size == 1 else a


@glfunc(listable=False)
def glGetBooleanv(c, pname):
    return _get(c, pname, bool)


@glfunc(listable=False)
def glGetIntegerv(c, pname):
    return _get(c, pname, np.int32)


@glfunc(listable=False)
def glGetFloatv(c, pname):
    return _get(c, pname, np.float32)


@glfunc(listable=False)
def glGetDoublev(c, pname):
    return _get(c, pname, np.float64)


glGetBoolean, glGetInteger, glGetFloat, glGetDouble = glGetBooleanv, glGetIntegerv, glGetFloatv, glGetDoublev


@glfunc(listable=False)
def glGetLightfv(c, light, pname):
    i = int(light) - E.GL_LIGHT0
    if not 0 <= i < MAX_LIGHTS:
        return invalid_enum(c)
    L = c.lights[i]
    values = {E.GL_AMBIENT: L.ambient, E.GL_DIFFUSE: L.diffuse, E.GL_SPECULAR: L.specular,
              E.GL_POSITION: L.position, E.GL_SPOT_DIRECTION: L.spot_direction,
              E.GL_SPOT_EXPONENT: L.spot_exponent, E.GL_SPOT_CUTOFF: L.spot_cutoff,
              E.GL_CONSTANT_ATTENUATION: L.attenuation[0], E.GL_LINEAR_ATTENUATION: L.attenuation[1],
              E.GL_QUADRATIC_ATTENUATION: L.attenuation[2]}
    if pname not in values:
        return invalid_enum(c)
    v = np.asarray(values[pname], np.float32)
    return v.copy() if v.ndim else np.float32(v)


@glfunc(listable=False)
def glGetMaterialfv(c, face, pname):
    if face not in (E.GL_FRONT, E.GL_BACK):
        return invalid_enum(c)
    if E.GL_COLOR_MATERIAL in c.enabled:      # the tracked parameters are the current colour now,
        c.track_color_material(c.color)       # not at the next draw
    m = c.material[0 if face == E.GL_FRONT else 1]
    slots = {E.GL_AMBIENT: M_AMBIENT, E.GL_DIFFUSE: M_DIFFUSE, E.GL_SPECULAR: M_SPECULAR, E.GL_EMISSION: M_EMISSION}
    if pname == E.GL_SHININESS:
        return np.float32(m[M_SHININESS])
    if pname not in slots:
        return invalid_enum(c)
    return m[slots[pname]:slots[pname] + 4].astype(np.float32)


glGetLightiv, glGetMaterialiv = glGetLightfv, glGetMaterialfv


@glfunc(listable=False)
def glGetClipPlane(c, plane):
    i = int(plane) - E.GL_CLIP_PLANE0
    if not 0 <= i < MAX_CLIP_PLANES:
        return invalid_enum(c)
    return c.clip_planes[i].astype(np.float64)
