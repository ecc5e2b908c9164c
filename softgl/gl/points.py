"""Point parameters (GL 1.4 section 3.4, ARB/EXT_point_parameters): glPointParameter*.

With GL_POINT_DISTANCE_ATTENUATION (a, b, c) other than (1, 0, 0) each point's size is
``clamp(size / sqrt(a + b d + c d^2), GL_POINT_SIZE_MIN, GL_POINT_SIZE_MAX)`` with d the
eye-space distance |z_eye|, as Mesa computes it (:func:`softgl.core.points.point_sizes`).
With GL_POINT_SPRITE enabled a point is a window-aligned square of its size, and texture
units with GL_COORD_REPLACE (glTexEnv(GL_POINT_SPRITE, ...)) get (s, t) across it, from
the corner GL_POINT_SPRITE_COORD_ORIGIN names (:func:`softgl.core.points._rasterize_sprites`).
GL_POINT_FADE_THRESHOLD_SIZE is kept and queried and changes nothing drawn: the fade
applies to multisampled points only, as in Mesa's single-sample context.
"""
import numpy as np

from . import _enums as E
from .dispatch import glfunc, invalid_enum, invalid_value
from .queries import EXTRA_STATE, STRINGS

SCALARS = (E.GL_POINT_SIZE_MIN, E.GL_POINT_SIZE_MAX, E.GL_POINT_FADE_THRESHOLD_SIZE)


def _set(c, pname, values):
    if pname in SCALARS:
        v = float(values[0])
        if v < 0.0:                 # NaN is not below zero: Mesa keeps it
            return invalid_value(c)
        if pname == E.GL_POINT_SIZE_MIN:
            c.point_size_min = v
        elif pname == E.GL_POINT_SIZE_MAX:
            c.point_size_max = v
        else:
            c.point_fade_threshold = v
    elif pname == E.GL_POINT_DISTANCE_ATTENUATION:
        a = [float(x) for x in values][:3]
        if len(a) < 3:
            a += [0.0] * (3 - len(a))   # a scalar form: Mesa reads past it; the rest as zero
        c.point_attenuation = tuple(a)
    elif pname == E.GL_POINT_SPRITE_COORD_ORIGIN:
        if int(values[0]) not in (E.GL_LOWER_LEFT, E.GL_UPPER_LEFT):
            return invalid_value(c)
        c.point_sprite_origin = int(values[0])
    else:
        return invalid_enum(c)


def _vector(params):
    return np.asarray(params, np.float64).reshape(-1)


@glfunc()
def glPointParameterf(c, pname, param):
    _set(c, pname, (param,))


@glfunc()
def glPointParameterfv(c, pname, params):
    v = _vector(params)
    if len(v) < (3 if pname == E.GL_POINT_DISTANCE_ATTENUATION else 1):
        raise ValueError(f"glPointParameterfv: {len(v)} values given for {pname:#x}")
    _set(c, pname, v)


glPointParameteri, glPointParameteriv = glPointParameterf, glPointParameterfv
glPointParameterfARB = glPointParameterfEXT = glPointParameterf
glPointParameterfvARB = glPointParameterfvEXT = glPointParameterfv


def point_state_values(c, pname):
    values = {E.GL_POINT_SIZE_MIN: (c.point_size_min,), E.GL_POINT_SIZE_MAX: (c.point_size_max,),
              E.GL_POINT_FADE_THRESHOLD_SIZE: (c.point_fade_threshold,),
              E.GL_POINT_DISTANCE_ATTENUATION: c.point_attenuation,
              E.GL_POINT_SPRITE_COORD_ORIGIN: (c.point_sprite_origin,),
              E.GL_POINT_SIZE_GRANULARITY: (0.1,)}
    return values.get(pname)


EXTRA_STATE.append(point_state_values)
# advertised, so that extension checks (glInitXxxARB, GL_EXTENSIONS) find it
STRINGS[E.GL_EXTENSIONS] += b" GL_ARB_point_parameters GL_EXT_point_parameters"

__all__ = [n for n in dir() if n.startswith("gl")]
