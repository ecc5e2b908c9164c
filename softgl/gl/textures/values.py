"""How the texture calls read their ``param`` (a scalar, an enum or a vector) and answer
glGet*iv / glGet*fv queries; shared by :mod:`.parameters`, :mod:`.texenv` and :mod:`.texgen`."""
import math

import numpy as np

from ..dispatch import invalid_enum


def scalar_or_vector(param):
    if isinstance(param, (int, float, np.integer, np.floating)):
        return float(param), None
    v = tuple(float(x) for x in np.asarray(param, np.float64).reshape(-1))
    return (v[0] if v else 0.0), v


def clamped_rgba(vector):
    """A colour parameter (GL_TEXTURE_BORDER_COLOR, GL_TEXTURE_ENV_COLOR) as four floats in
    [0, 1], NaN as 0 (as Mesa), or None when it has fewer than three components. PyOpenGL
    passes three on, and Mesa reads a 0 after them."""
    if vector is not None and len(vector) == 3:
        vector = tuple(vector) + (0.0,)
    if vector is None or len(vector) < 4:
        return None
    return tuple(0.0 if v != v else min(max(v, 0.0), 1.0) for v in vector[:4])


def as_enum(value):
    """``value`` as the enum it names, or None where it is no whole number (NaN, inf, 0.5)."""
    return int(value) if math.isfinite(value) and value == int(value) else None


def _get_answer(values, dtype):
    a = np.array(values, dtype)
    return a[0].item() if a.size == 1 else a


def query_answer(c, values, as_int, colour):
    """A glGet*iv / glGet*fv answer, or GL_INVALID_ENUM for None; the integer form maps a
    colour's [0, 1] to the whole int range, as GL does."""
    if values is None:
        return invalid_enum(c)
    if not as_int:
        return _get_answer(values, np.float32)
    if colour:
        values = tuple(round(x * 2147483647.0) for x in values)
    return _get_answer(values, np.int32)
