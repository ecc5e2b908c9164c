"""Texture-coordinate generation: glTexGen's mode and planes per coordinate and texture
unit, and glGetTexGen (GL 2.1 section 2.12.4). The coordinates are computed in
:mod:`softgl.core.texgen`."""
import numpy as np

from .. import _enums as E
from ..dispatch import glfunc, invalid_enum, invalid_value
from .values import scalar_or_vector

GEN_COORDS = {E.GL_S: 0, E.GL_T: 1, E.GL_R: 2, E.GL_Q: 3}


def _inverse(m):
    if not np.isfinite(m).all():          # pinv of NaN or inf does not converge
        return np.eye(4)
    try:
        return np.linalg.inv(m)
    except np.linalg.LinAlgError:
        return np.linalg.pinv(m)


def _tex_gen(c, coord, pname, param):
    k = GEN_COORDS.get(coord)
    if k is None:
        return invalid_enum(c)
    st = c.units[c.active_texture]
    value, vector = scalar_or_vector(param)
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


__all__ = [n for n in dir() if n.startswith("gl")]
