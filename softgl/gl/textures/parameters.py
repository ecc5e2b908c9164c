"""Texture parameters: wrap modes, filters, border colour, levels of detail, anisotropy and
mipmap generation, set by glTexParameter and read by glGetTexParameter (GL 2.1 section
3.8.4, EXT_texture_filter_anisotropic)."""
import math

import numpy as np

from ...core import texture as T
from .. import _enums as E
from ..context import TEXTURE_TARGETS
from ..dispatch import glfunc, invalid_enum, invalid_value
from .values import as_enum, clamped_rgba, query_answer, scalar_or_vector

MAX_ANISOTROPY = 16.0

WRAPS = {E.GL_REPEAT: T.WRAP_REPEAT, E.GL_MIRRORED_REPEAT: T.WRAP_MIRRORED_REPEAT,
         E.GL_CLAMP_TO_EDGE: T.WRAP_CLAMP_TO_EDGE, E.GL_CLAMP_TO_BORDER: T.WRAP_CLAMP_TO_BORDER,
         E.GL_CLAMP: T.WRAP_CLAMP}
MIN_FILTERS = {E.GL_NEAREST: T.NEAREST, E.GL_LINEAR: T.LINEAR,
               E.GL_NEAREST_MIPMAP_NEAREST: T.NEAREST_MIPMAP_NEAREST,
               E.GL_LINEAR_MIPMAP_NEAREST: T.LINEAR_MIPMAP_NEAREST,
               E.GL_NEAREST_MIPMAP_LINEAR: T.NEAREST_MIPMAP_LINEAR,
               E.GL_LINEAR_MIPMAP_LINEAR: T.LINEAR_MIPMAP_LINEAR}
MAG_FILTERS = {E.GL_NEAREST: T.NEAREST, E.GL_LINEAR: T.LINEAR}
# ARB_shadow's comparison functions and ARB_depth_texture's depth modes
COMPARE_FUNCS = {E.GL_NEVER + k: k for k in range(8)}
DEPTH_MODES = {E.GL_LUMINANCE: T.BASE_LUMINANCE, E.GL_INTENSITY: T.BASE_INTENSITY, E.GL_ALPHA: T.BASE_ALPHA}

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
    value, vector = scalar_or_vector(param)
    enum = as_enum(value)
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
        rgba = clamped_rgba(vector)
        if rgba is None:
            return invalid_value(c)
        s.border_color = rgba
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
    elif pname == E.GL_TEXTURE_COMPARE_MODE:
        if enum not in (E.GL_NONE, E.GL_COMPARE_R_TO_TEXTURE):
            return invalid_enum(c)
        s.compare = s.compare_func if enum == E.GL_COMPARE_R_TO_TEXTURE else -1
    elif pname == E.GL_TEXTURE_COMPARE_FUNC:
        if enum not in COMPARE_FUNCS:
            return invalid_enum(c)
        s.compare_func = COMPARE_FUNCS[enum]
        if s.compare >= 0:
            s.compare = s.compare_func
    elif pname == E.GL_DEPTH_TEXTURE_MODE:
        if enum not in DEPTH_MODES:
            return invalid_enum(c)
        s.depth_mode = DEPTH_MODES[enum]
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
        E.GL_TEXTURE_COMPARE_MODE: (E.GL_COMPARE_R_TO_TEXTURE if s.compare >= 0 else E.GL_NONE,),
        E.GL_TEXTURE_COMPARE_FUNC: (E.GL_NEVER + s.compare_func,),
        E.GL_DEPTH_TEXTURE_MODE: ({v: k for k, v in DEPTH_MODES.items()}[s.depth_mode],),
    }
    return table.get(pname)


@glfunc(listable=False)
def glGetTexParameteriv(c, target, pname):
    return query_answer(c, _tex_parameter_values(c, target, pname), True, pname == E.GL_TEXTURE_BORDER_COLOR)


@glfunc(listable=False)
def glGetTexParameterfv(c, target, pname):
    return query_answer(c, _tex_parameter_values(c, target, pname), False, False)


__all__ = [n for n in dir() if n.startswith("gl")]
