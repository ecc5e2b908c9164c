"""PyOpenGL's convenience names over softgl.gl's entry points.

PyOpenGL adds names the C API does not have, and tutorials use them:

- short aliases (``OpenGL/GL/__init__.py``, ``OpenGL/GL/exceptional.py``): ``glRotate``
  is glRotated, ``glTranslate``, ``glScale``, ``glNormal`` (glNormal3d), ``glTexCoord``
  (glTexCoord2d), ``glLight`` (glLightfv), ``glGetFloat`` ... (the glGet*v), and the
  dispatchers ``glVertex``/``glRasterPos`` (by argument count), ``glColor`` (3 or 4
  numbers, or one sequence), ``glMaterial`` (one sequence: fv, else f) and
  ``glTexParameter`` (float: f, int: i, else fv);
- typed pointer calls (``OpenGL/GL/pointers.py``): ``glVertexPointerd(array)`` is
  ``glVertexPointer(size, GL_DOUBLE, 0, array)`` with ``size`` the array's last dimension,
  and likewise ``f``, ``i``, ``s``, ``b`` (PyOpenGL gives GL_INT to glVertexPointerb) for
  vertex, colour (also ``ub``, ``ui``, ``us``), normal and texture-coordinate arrays;
  ``glDrawElementsub/us/ui(mode, indices)``;
- typed image calls (``OpenGL/GL/images.py``): ``glReadPixelsf(x, y, w, h, format)`` is
  glReadPixels with GL_FLOAT (``b d f i s ub ui us``), ``glGetTexImagef(target, level,
  format)`` likewise, and ``glTexImage2Dub(target, level, internalformat, border, format,
  pixels)`` with the size taken from the array as PyOpenGL takes it (width = its first
  dimension, height its second) and the type from the suffix (also 1D and SubImage forms);
- ctypes' integer conversion (``OpenGL/raw/GL/VERSION/GL_1_0.py`` declares ``glColor3ub``'s
  arguments ``GLubyte``): the integer-typed attribute calls (``glColor3ub``, ``glNormal3b``,
  ``glIndexs``, ``glVertex2s``, ``glRecti``, ``glEdgeFlag`` ...) wrap an out-of-range
  integer to the type as C does (``glColor3ub(300, 0, 0)`` is ``glColor3ub(44, 0, 0)``,
  ``-1`` as ``ub`` is 255) and refuse a float or None with ``ctypes.ArgumentError``; their
  ``v`` forms wrap a list's integers the same way and take a NumPy array through
  ``astype`` (floats truncate);
- the ARB and EXT names of what GL 1.0-1.5 promoted (``GL_TEXTURE0_ARB``,
  ``glActiveTextureARB``, ``glMultiTexCoord2fARB``, ``GL_FUNC_ADD_EXT``, ...), each the
  core entry point or value; see :mod:`softgl.gl._extension_names`.

A name is only defined where softgl has the call it stands for.
"""
import ctypes
import re

import numpy as np

from . import _enums as E
from ._extension_names import EXTENSIONS

# (suffix, GL type, NumPy dtype) of PyOpenGL's typed calls
TYPED = [("b", E.GL_BYTE, np.int8), ("d", E.GL_DOUBLE, np.float64), ("f", E.GL_FLOAT, np.float32),
         ("i", E.GL_INT, np.int32), ("s", E.GL_SHORT, np.int16), ("ub", E.GL_UNSIGNED_BYTE, np.uint8),
         ("ui", E.GL_UNSIGNED_INT, np.uint32), ("us", E.GL_UNSIGNED_SHORT, np.uint16)]
DTYPES = {gltype: dtype for _, gltype, dtype in TYPED}
SUFFIX_TYPES = {suffix: gltype for suffix, gltype, _ in TYPED}

# pointers.py's POINTER_FUNCTION_DATA: call -> suffixes, and the size argument (None: no size)
POINTER_SUFFIXES = {
    "glColorPointer": ("d", "f", "i", "s", "ub", "b", "ui", "us"),
    "glVertexPointer": ("d", "f", "i", "b", "s"),
    "glNormalPointer": ("d", "f", "i", "b", "s"),
    "glTexCoordPointer": ("d", "f", "i", "b", "s"),
    "glIndexPointer": ("d", "f", "i", "ub", "s", "b"),
    "glEdgeFlagPointer": ("b",),
}
SIZED_POINTERS = ("glColorPointer", "glVertexPointer", "glTexCoordPointer")


def _array(data, dtype):
    """``data`` (nested lists, a NumPy array of any dtype, a ctypes array, bytes) as a NumPy
    array of ``dtype``; bytes are read as that type's raw values."""
    if isinstance(data, (bytes, bytearray, memoryview)):
        return np.frombuffer(bytes(data), dtype)
    return np.ascontiguousarray(np.asarray(data), dtype=dtype)


def _unit_size(arr):
    """PyOpenGL's ``unitSize``: the last dimension of the array (1 for a scalar)."""
    return int(arr.shape[-1]) if arr.ndim else 1


def _pointer_call(base, gltype, dtype, sized):
    """``glXxxPointer<suffix>(array)``: the array converted to the suffix's type, set with
    stride 0; returns the converted array as PyOpenGL does."""
    def vbo(array):
        # PyOpenGL's VBO or VBOOffset (OpenGL.arrays.vbo): the bound buffer at its offset, the
        # size its array's last dimension, the data never converted
        return hasattr(array, "_as_parameter_") and hasattr(array, "data")
    if sized:
        def typed(array):
            arr = array if vbo(array) else _array(array, dtype)
            base(_unit_size(np.asarray(arr.data) if vbo(arr) else arr), gltype, 0, arr)
            return arr
    else:
        def typed(array):
            arr = array if vbo(array) else _array(array, dtype)
            base(gltype, 0, arr)
            return arr
    return typed


def _draw_elements_call(base, gltype, dtype):
    def typed(mode, indices):
        arr = _array(indices, dtype)
        base(mode, arr.size, gltype, arr)
        return arr
    return typed


def read_back(result, gltype, shape, array=None, outputType=bytes, bytes_into_array=False):
    """A read-back's result (``bytes`` for GL_UNSIGNED_BYTE, else an array of ``shape``) as
    PyOpenGL's images.py returns it for its ``array`` and ``outputType`` arguments.

    With ``array`` (a NumPy array, converted to the type's dtype as PyOpenGL's ``asArray``
    converts it; a ctypes array; a list, for which a ctypes array of the type is made, as
    PyOpenGL makes one; or an int address) the values are written into it and it is
    returned (``bytes_into_array``: untyped glGetTexImage, which returns its bytes again
    when ``outputType`` is bytes); without, ``outputType=bytes`` keeps ``result`` and any
    other value gives GL_UNSIGNED_BYTE's values as a uint8 array of ``shape`` too.
    """
    if result is None:
        return None
    values = np.frombuffer(result, np.uint8) if isinstance(result, bytes) else np.asarray(result)
    if array is None:
        if outputType is bytes or not isinstance(result, bytes):
            return result
        return values.copy().reshape(shape) if values.size == int(np.prod(shape)) else values.copy()
    flat = np.ascontiguousarray(values).reshape(-1)
    if isinstance(array, int):
        ctypes.memmove(array, flat.ctypes.data, flat.nbytes)
        return array
    from .pixels import TYPE_DTYPES
    dtype = np.dtype(TYPE_DTYPES.get(gltype, values.dtype))
    if isinstance(array, (list, tuple)):      # PyOpenGL's list handler: a ctypes array of the type
        array = (np.ctypeslib.as_ctypes_type(dtype) * int(np.asarray(array).size))()
    target = np.ctypeslib.as_array(array) if isinstance(array, ctypes.Array) else \
        np.ascontiguousarray(np.asarray(array, dtype=dtype))
    n = min(target.size, flat.size)
    target.reshape(-1)[:n] = flat[:n].astype(target.dtype, copy=False)
    if isinstance(array, ctypes.Array):
        return array
    if bytes_into_array and outputType is bytes and gltype == E.GL_UNSIGNED_BYTE:
        return target.tobytes()
    return target


def _read_pixels_call(base, gltype):
    def typed(x, y, width, height, format, type=gltype, array=None, outputType=bytes):
        return base(x, y, width, height, format, type, array=array, outputType=outputType)
    return typed


def _get_tex_image_call(base, gltype):
    def typed(target, level, format, type=gltype, array=None, outputType=bytes):
        # the typed forms return a given array itself, never its bytes
        return base(target, level, format, type, array=array, outputType=outputType if array is None else None)
    return typed


def _image_dims(pixels, dtype, rank):
    """PyOpenGL's ``dimensions`` of the pixel array, which its typed image calls take the
    width (first) and height (second) from."""
    arr = _array(pixels, dtype)
    if arr.ndim < rank:
        raise ValueError(f"the typed image calls take the size from the pixel array's shape; got a "
                         f"{arr.ndim}-dimensional array where {rank} dimensions (width, height, ...) are needed")
    return arr, arr.shape


def _tex_image_call(name, base, gltype, dtype):
    if name == "glTexImage2D":
        def typed(target, level, internalformat, border, format, pixels):
            arr, dims = _image_dims(pixels, dtype, 2)
            return base(target, level, internalformat, dims[0], dims[1], border, format, gltype, arr)
    elif name == "glTexImage1D":
        def typed(target, level, internalformat, border, format, pixels):
            arr, dims = _image_dims(pixels, dtype, 1)
            return base(target, level, internalformat, dims[0], border, format, gltype, arr)
    elif name == "glTexSubImage2D":
        def typed(target, level, xoffset, yoffset, format, pixels):
            arr, dims = _image_dims(pixels, dtype, 2)
            return base(target, level, xoffset, yoffset, dims[0], dims[1], format, gltype, arr)
    elif name == "glTexSubImage1D":
        def typed(target, level, xoffset, format, pixels):
            arr, dims = _image_dims(pixels, dtype, 1)
            return base(target, level, xoffset, dims[0], format, gltype, arr)
    else:  # glDrawPixels
        def typed(format, pixels):
            arr, dims = _image_dims(pixels, dtype, 2)
            return base(dims[0], dims[1], format, gltype, arr)
    return typed


def pyopengl_call_lists(base):
    """glCallLists taking PyOpenGL's one-argument form as well as GL's three: ``glCallLists(b"...")``
    calls the lists named by the bytes, ``glCallLists([1, 2])`` those of the sequence
    (``OpenGL/GL/exceptional.py``); bytes given with a type are read as that type's values."""
    def glCallLists(lists, *args):
        if not args:
            if isinstance(lists, str):
                lists = lists.encode("utf-8")
            if isinstance(lists, (bytes, bytearray)):
                names = np.frombuffer(bytes(lists), np.uint8)
                return base(names.size, E.GL_UNSIGNED_BYTE, names)
            names = np.asarray(lists, np.uint32).reshape(-1)
            return base(names.size, E.GL_UNSIGNED_INT, names)
        if len(args) != 2:
            raise TypeError(f"glCallLists takes (lists) or (n, type, lists), got {1 + len(args)} arguments")
        n, gltype, data = lists, args[0], args[1]
        if isinstance(data, (bytes, bytearray)) and gltype in DTYPES:
            data = np.frombuffer(bytes(data), DTYPES[gltype])
        return base(n, gltype, data)
    glCallLists.__doc__ = pyopengl_call_lists.__doc__
    return glCallLists


def _by_count(name, forms):
    """A dispatcher on the number of arguments (one sequence counts as its items)."""
    def dispatch(*args):
        if len(args) == 1 and np.ndim(args[0]) > 0:
            args = tuple(args[0])
        if len(args) not in forms:
            raise ValueError(f"{name} takes {' or '.join(str(n) for n in sorted(forms))} coordinates, "
                             f"got {len(args)}")
        return forms[len(args)](*args)
    dispatch.__name__ = dispatch.__qualname__ = name
    return dispatch


def short_aliases(gl):
    """PyOpenGL's short names, as a dict, for the calls ``gl`` (a namespace) has."""
    have = {n: getattr(gl, n) for n in dir(gl) if n.startswith("gl")}
    out = {}
    for alias, target in (("glRotate", "glRotated"), ("glTranslate", "glTranslated"), ("glScale", "glScaled"),
                          ("glLight", "glLightfv"), ("glTexCoord", "glTexCoord2d"), ("glNormal", "glNormal3d"),
                          ("glGetBoolean", "glGetBooleanv"), ("glGetDouble", "glGetDoublev"),
                          ("glGetFloat", "glGetFloatv"), ("glGetInteger", "glGetIntegerv"),
                          ("glGetPolygonStippleub", "glGetPolygonStipple")):
        if target in have:
            out[alias] = have[target]
    for name in ("glVertex", "glRasterPos"):
        forms = {n: have[f"{name}{n}d"] for n in (2, 3, 4) if f"{name}{n}d" in have}
        if forms:
            out[name] = _by_count(name, forms)

    def glColor(*args):
        """glColor3d/glColor4d by the number of arguments, or glColor3fv/4fv for one sequence."""
        if len(args) == 1:
            v = np.asarray(args[0], np.float64).reshape(-1)
            if v.size not in (3, 4):
                raise ValueError(f"glColor takes a sequence of 3 or 4 components, got {v.size}")
            return (have["glColor3fv"] if v.size == 3 else have["glColor4fv"])(v)
        if len(args) == 3:
            return have["glColor3d"](*args)
        if len(args) == 4:
            return have["glColor4d"](*args)
        raise ValueError(f"glColor takes 3 or 4 components or one sequence of them, got {len(args)} arguments")

    def glMaterial(faces, pname, *args):
        """glMaterialfv for one sequence, else glMaterialf."""
        if len(args) == 1 and np.ndim(args[0]) > 0:
            return have["glMaterialfv"](faces, pname, args[0])
        return have["glMaterialf"](faces, pname, *args)

    def glTexParameter(target, pname, parameter):
        """glTexParameterf for a float, glTexParameteri for an int, else glTexParameterfv."""
        if isinstance(parameter, float):
            return have["glTexParameterf"](target, pname, parameter)
        if isinstance(parameter, int):
            return have["glTexParameteri"](target, pname, parameter)
        return have["glTexParameterfv"](target, pname, parameter)

    out.update(glColor=glColor, glMaterial=glMaterial, glTexParameter=glTexParameter)
    return out


def typed_calls(gl):
    """PyOpenGL's typed pointer and image calls, as a dict, for the calls ``gl`` has."""
    have = {n: getattr(gl, n) for n in dir(gl) if n.startswith("gl")}
    out = {}
    for base, suffixes in POINTER_SUFFIXES.items():
        if base not in have:
            continue
        for suffix in suffixes:
            gltype = E.GL_INT if (base, suffix) == ("glVertexPointer", "b") else SUFFIX_TYPES[suffix]
            out[base + suffix] = _pointer_call(have[base], gltype, DTYPES[gltype], base in SIZED_POINTERS)
    if "glDrawElements" in have:
        for suffix in ("ub", "us", "ui"):
            gltype = SUFFIX_TYPES[suffix]
            out["glDrawElements" + suffix] = _draw_elements_call(have["glDrawElements"], gltype, DTYPES[gltype])
    for suffix, gltype, dtype in TYPED:
        if "glReadPixels" in have:
            out["glReadPixels" + suffix] = _read_pixels_call(have["glReadPixels"], gltype)
        if "glGetTexImage" in have:
            out["glGetTexImage" + suffix] = _get_tex_image_call(have["glGetTexImage"], gltype)
        if suffix == "d":
            continue                         # images.py has no double image uploads
        for name in ("glTexImage1D", "glTexImage2D", "glTexSubImage1D", "glTexSubImage2D", "glDrawPixels"):
            if name in have:
                out[name + suffix] = _tex_image_call(name, have[name], gltype, dtype)
    for name, f in out.items():
        f.__name__ = f.__qualname__ = name
    return out


# the integer-typed attribute calls whose arguments ctypes converts (glMultiTexCoord's
# target is left as it is)
INTEGER_CALLS = re.compile(r"^gl(Color[34]|Normal3|Index|SecondaryColor3|Vertex[234]|TexCoord[1-4]|MultiTexCoord[1-4]"
                           r"|RasterPos[234]|WindowPos[23]|Rect)(b|ub|s|us|i|ui)(v?)$")
CTYPES = {"b": ctypes.c_byte, "ub": ctypes.c_ubyte, "s": ctypes.c_short, "us": ctypes.c_ushort, "i": ctypes.c_int,
          "ui": ctypes.c_uint}
INTEGERS = (int, np.integer)


def _c_integer(value, ctype, position):
    """``value`` converted to ``ctype`` as ctypes converts a call's argument: an integer
    wraps (C's conversion), anything else is refused as ctypes refuses it."""
    if isinstance(value, ctypes._SimpleCData):
        value = value.value
    if not isinstance(value, INTEGERS):
        raise ctypes.ArgumentError(f"argument {position}: TypeError: wrong type")
    return ctype(int(value)).value


def _c_integers(values, ctype):
    """A ``v`` call's sequence as PyOpenGL's array conversion gives it: a NumPy array
    through ``astype`` (floats truncate, integers wrap), a list's integers through ctypes."""
    if isinstance(values, np.ndarray):
        return values.astype(np.dtype(ctype))
    if isinstance(values, (ctypes.Array, bytes, bytearray)):
        return [ctype(int(v)).value for v in values]
    out = []
    for v in values:
        if not isinstance(v, INTEGERS):
            raise TypeError(f"{type(v).__name__!r} object cannot be interpreted as an integer")
        out.append(ctype(int(v)).value)
    return out


def _integer_call(base, ctype, vector, skip):
    if vector:
        def call(*args):
            return base(*args[:skip], *(_c_integers(a, ctype) for a in args[skip:]))
    else:
        def call(*args):
            return base(*args[:skip], *(_c_integer(a, ctype, i + 1) for i, a in enumerate(args[skip:], skip)))
    call.__doc__ = base.__doc__
    return call


def integer_calls(gl):
    """The integer-typed attribute calls ``gl`` has, converting their arguments as ctypes
    does for PyOpenGL (see the module docstring), as a dict."""
    out = {}
    for name in dir(gl):
        m = INTEGER_CALLS.match(name)
        if m is not None:
            skip = 1 if m.group(1).startswith("MultiTexCoord") else 0
            suffix, vector = m.group(2), bool(m.group(3))
        elif name in ("glEdgeFlag", "glEdgeFlagv"):      # a GLboolean: an unsigned byte to ctypes
            skip, suffix, vector = 0, "ub", name.endswith("v")
        else:
            continue
        f = _integer_call(getattr(gl, name), CTYPES[suffix], vector, skip)
        f.__name__ = f.__qualname__ = name
        out[name] = f
    return out


def extension_aliases(gl, extensions=None):
    """The ARB/EXT names of promoted core calls and values, as a dict: each the core one
    ``gl`` has. ``extensions`` limits them to those extensions (default: all)."""
    out = {}
    for ext in (EXTENSIONS if extensions is None else extensions):
        vendor = ext.split("_")[1]
        for alias in EXTENSIONS[ext][2]:
            core = alias[:-len(vendor) - 1] if alias.startswith("GL_") else alias[:-len(vendor)]
            if hasattr(gl, core):
                out[alias] = getattr(gl, core)
    return out
