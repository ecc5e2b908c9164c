"""The texture environment: glTexEnv's mode, constant colour and combine functions per
texture unit, the unit's LOD bias and point sprites' coordinate replacement, and
glGetTexEnv (GL 2.1 section 3.8.13, ARB_texture_env_combine). The function a fragment
runs lives in :mod:`softgl.core.texenv`."""
from ...core import texture as T
from .. import _enums as E
from ..context import MAX_TEXTURE_UNITS
from ..dispatch import glfunc, invalid_enum, invalid_value
from .values import as_enum, clamped_rgba, query_answer, scalar_or_vector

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
# glGetTexEnv: the GL enum of each stored value (every table above is one-to-one)
_ENV_MODE_ENUMS = {v: k for k, v in ENV_MODES.items()}
_COMBINE_ENUMS = {pname: (field, index, {v: k for k, v in table.items()})
                  for pname, (field, index, table) in COMBINE_PNAMES.items()}


def _tex_env(c, target, pname, param):
    st = c.units[c.active_texture]
    env = st.env
    value, vector = scalar_or_vector(param)
    enum = as_enum(value)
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
        rgba = clamped_rgba(vector)
        if rgba is None:
            return invalid_value(c)
        env.color = rgba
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
    return query_answer(c, _tex_env_values(c, target, pname), True, pname == E.GL_TEXTURE_ENV_COLOR)


@glfunc(listable=False)
def glGetTexEnvfv(c, target, pname):
    return query_answer(c, _tex_env_values(c, target, pname), False, False)


__all__ = [n for n in dir() if n.startswith("gl")]
