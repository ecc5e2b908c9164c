"""Texture objects and units: names, binding, deletion, the active unit, priority and
residency (GL 2.1 section 3.8.12, ARB_multitexture), and the glGet values of bindings and
texture limits."""
import numpy as np

from ...core import texture as T
from .. import _enums as E
from ..context import MAX_TEXTURE_UNITS, TEXTURE_TARGETS, current
from ..dispatch import glfunc, invalid_enum, invalid_value, invalid_operation
from .images import MAX_3D_TEXTURE_SIZE, MAX_TEXTURE_SIZE
from .parameters import MAX_ANISOTROPY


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
            tex = c.textures.pop(name)
            if c.fbo is not None and tex is not None:
                from ..framebuffer_objects import texture_deleted
                texture_deleted(c, tex)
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
