"""Lights, materials, the light model and the shading model (GL 2.1 section 2.14)."""
import math
import numpy as np

from ..core.lighting import M_AMBIENT, M_DIFFUSE, M_SPECULAR, M_EMISSION, M_SHININESS
from . import _enums as E
from .context import MAX_LIGHTS
from .dispatch import glfunc, invalid_enum, invalid_value

FACES = {E.GL_FRONT: (0,), E.GL_BACK: (1,), E.GL_FRONT_AND_BACK: (0, 1)}
MATERIAL_SLOTS = {E.GL_AMBIENT: (M_AMBIENT,), E.GL_DIFFUSE: (M_DIFFUSE,), E.GL_SPECULAR: (M_SPECULAR,),
                  E.GL_EMISSION: (M_EMISSION,), E.GL_AMBIENT_AND_DIFFUSE: (M_AMBIENT, M_DIFFUSE)}


def _vec(params, n):
    """``n`` floats from ``params``. Three where four are read (a colour without alpha, a
    position without w) get a 0 fourth: PyOpenGL passes the three on and Mesa reads the 0
    that follows them, so PyOpenGL programs rely on it."""
    a = np.asarray(params, np.float64).reshape(-1)
    if n == 4 and a.size == 3:
        return np.append(a, 0.0)
    if a.size < n:
        raise ValueError(f"expected {n} values, got {a.size}")
    return a[:n].copy()


def _light(c, light):
    i = int(light) - E.GL_LIGHT0
    return c.lights[i] if 0 <= i < MAX_LIGHTS else None


@glfunc()
def glLightfv(c, light, pname, params):
    L = _light(c, light)
    if L is None:
        return invalid_enum(c)
    if pname in (E.GL_AMBIENT, E.GL_DIFFUSE, E.GL_SPECULAR):
        v = _vec(params, 4)
        setattr(L, {E.GL_AMBIENT: "ambient", E.GL_DIFFUSE: "diffuse", E.GL_SPECULAR: "specular"}[pname], v)
    elif pname == E.GL_POSITION:
        L.position = c.modelview @ _vec(params, 4)
    elif pname == E.GL_SPOT_DIRECTION:
        L.spot_direction = c.modelview[:3, :3] @ _vec(params, 3)
    else:
        v = np.asarray(params, np.float64).reshape(-1)
        if v.size < 1:
            return invalid_value(c)
        return glLightf.impl(c, light, pname, float(v[0]))


LIGHT_SCALARS = (E.GL_SPOT_EXPONENT, E.GL_SPOT_CUTOFF, E.GL_CONSTANT_ATTENUATION, E.GL_LINEAR_ATTENUATION,
                 E.GL_QUADRATIC_ATTENUATION)


@glfunc()
def glLightf(c, light, pname, param):
    L = _light(c, light)
    if L is None:
        return invalid_enum(c)
    param = float(param)
    if math.isnan(param) and pname in LIGHT_SCALARS:   # no error, as in Mesa; the value stays
        return None
    if pname == E.GL_SPOT_EXPONENT:
        if not 0 <= param <= 128:
            return invalid_value(c)
        L.spot_exponent = param
    elif pname == E.GL_SPOT_CUTOFF:
        if not (0 <= param <= 90 or param == 180):
            return invalid_value(c)
        L.spot_cutoff = param
    elif pname in (E.GL_CONSTANT_ATTENUATION, E.GL_LINEAR_ATTENUATION, E.GL_QUADRATIC_ATTENUATION):
        if param < 0:
            return invalid_value(c)
        L.attenuation = L.attenuation.copy()
        L.attenuation[pname - E.GL_CONSTANT_ATTENUATION] = param
    else:
        return invalid_enum(c)


glLighti, glLightiv = glLightf, glLightfv


def _set_material(c, faces, pname, values):
    """Write a material parameter; inside glBegin/glEnd it starts a new per-vertex material."""
    if c.prim_mode is not None:
        if c.materials_in_begin is None:
            c.materials_in_begin = [c.material.copy()]
            c.v_mat = [0] * (len(c.v_pos) // 4)
            c.v_rare = True
    for f in faces:
        if pname == E.GL_SHININESS:
            c.material[f, M_SHININESS] = values
        else:
            for s in MATERIAL_SLOTS[pname]:
                c.material[f, s:s + 4] = values
    if c.prim_mode is not None:
        c.materials_in_begin.append(c.material.copy())


@glfunc(inside_begin=True)
def glMaterialfv(c, face, pname, params):
    faces = FACES.get(face)
    if faces is None:
        return invalid_enum(c)
    if pname == E.GL_SHININESS:
        return glMaterialf.impl(c, face, pname, np.asarray(params, np.float64).reshape(-1)[0])
    if pname not in MATERIAL_SLOTS:
        return invalid_enum(c)
    _set_material(c, faces, pname, _vec(params, 4))


@glfunc(inside_begin=True)
def glMaterialf(c, face, pname, param):
    faces = FACES.get(face)
    if faces is None or pname != E.GL_SHININESS:
        return invalid_enum(c)
    if math.isnan(float(param)):        # no error, as in Mesa; the shininess stays
        return None
    if not 0 <= float(param) <= 128:
        return invalid_value(c)
    _set_material(c, faces, pname, float(param))


glMateriali, glMaterialiv = glMaterialf, glMaterialfv


@glfunc()
def glLightModelfv(c, pname, params):
    if pname == E.GL_LIGHT_MODEL_AMBIENT:
        c.scene_ambient = _vec(params, 4)
    elif pname in (E.GL_LIGHT_MODEL_LOCAL_VIEWER, E.GL_LIGHT_MODEL_TWO_SIDE, E.GL_LIGHT_MODEL_COLOR_CONTROL):
        return glLightModelf.impl(c, pname, np.asarray(params, np.float64).reshape(-1)[0])
    else:
        return invalid_enum(c)


@glfunc()
def glLightModelf(c, pname, param):
    if pname == E.GL_LIGHT_MODEL_LOCAL_VIEWER:
        c.local_viewer = bool(param)
    elif pname == E.GL_LIGHT_MODEL_TWO_SIDE:
        c.two_side = bool(param)
    elif pname == E.GL_LIGHT_MODEL_COLOR_CONTROL:
        if int(param) not in (E.GL_SINGLE_COLOR, E.GL_SEPARATE_SPECULAR_COLOR):
            return invalid_enum(c)
        c.color_control = int(param)
    else:
        return invalid_enum(c)


glLightModeli, glLightModeliv = glLightModelf, glLightModelfv


@glfunc()
def glColorMaterial(c, face, mode):
    if face not in FACES or mode not in MATERIAL_SLOTS:
        return invalid_enum(c)
    c.color_material_face, c.color_material_mode = face, mode
    if E.GL_COLOR_MATERIAL in c.enabled:
        c.track_color_material(c.color)


# GL_PHONG_WIN (GL_WIN_phong_shading): normals interpolated and GL's equation per fragment
SHADE_MODELS = (E.GL_FLAT, E.GL_SMOOTH, E.GL_PHONG_WIN)


@glfunc()
def glShadeModel(c, mode):
    if mode not in SHADE_MODELS:
        return invalid_enum(c)
    c.shade_model = mode
