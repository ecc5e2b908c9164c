"""PyOpenGL's module tree answered by softgl: an unmodified PyOpenGL program runs on softgl.

:func:`install` puts a finder first on ``sys.meta_path`` that answers ``import OpenGL``
and every ``OpenGL.*`` module a fixed-function program imports with softgl's modules, so
the real PyOpenGL (and any libGL) is never loaded:

=============================================  ============================================
``OpenGL``                                      the package, with PyOpenGL's flags
                                                (``ERROR_CHECKING`` ...) and ``__version__``
``OpenGL.GL`` (and ``.VERSION.GL_1_0`` ...      :mod:`softgl.gl`: every call, enum, alias,
``GL_2_1``, ``.exceptional``, ``.pointers``,    typed call and ctypes type, checked for GL
``.images``, ``.glget``)                        errors (below)
``OpenGL.GL.ARB.x``, ``OpenGL.GL.EXT.x``        the extension's names that GL 1.0-1.5
                                                promoted and its ``glInitXxxARB()``
``OpenGL.GLU``, ``OpenGL.GLUT`` (``.freeglut``, :mod:`softgl.glu`, :mod:`softgl.glut`, with
``.special``, ``.fonts``)                       what PyOpenGL's ``import *`` brings
                                                (``sys``, ``as_8_bit``, the ctypes types)
``OpenGL.raw.GL`` (``.VERSION.*``, ``._types``) softgl.gl unchecked, and the ctypes types
``OpenGL.constants``                            the ctypes types (PyOpenGL's older ``_types``)
``OpenGL.error``, ``OpenGL.arrays``,            PyOpenGL's exceptions, array helpers,
``OpenGL.constant``, ``OpenGL._bytes``          ``Constant`` and bytes helpers
``OpenGL.arrays.vbo``                           the VBO class over softgl's buffer objects
                                                (:mod:`softgl.pyopengl.vbo`)
=============================================  ============================================

Any other ``OpenGL.*`` name (``OpenGL.GL.shaders``, other
vendors' extensions) raises ``ModuleNotFoundError`` saying softgl has no such module,
so ``try: import ... except ImportError`` fallbacks work.

Errors: as in PyOpenGL, each ``OpenGL.GL`` call raises ``OpenGL.error.GLError`` for the
GL error it records (:mod:`softgl.pyopengl.errors`; GLU calls check none, and raise
``OpenGL.error.GLUError`` only from PyOpenGL's NURBS checks, :mod:`.glunurbs`), unless
``OpenGL.ERROR_CHECKING = False`` is set before ``OpenGL.GL`` is first imported (or
``PYOPENGL_ERROR_CHECKING=0`` is in the environment); ``softgl.gl`` itself keeps GL's
rule and only records the code for glGetError.
"""
import ctypes
import functools
import importlib.abc
import importlib.machinery
import os
import sys
import types

from . import errors

PREFIX = "OpenGL"
VERSION = "3.1.10"           # the PyOpenGL whose names softgl follows

# PyOpenGL's OpenGL/__init__.py flags, read (as there) from PYOPENGL_<NAME> when set
FLAGS = {
    "ERROR_CHECKING": True, "ERROR_LOGGING": False, "ERROR_ON_COPY": False, "ARRAY_SIZE_CHECKING": True,
    "STORE_POINTERS": True, "WARN_ON_FORMAT_UNAVAILABLE": False, "FORWARD_COMPATIBLE_ONLY": False,
    "SIZE_1_ARRAY_UNPACK": True, "USE_ACCELERATE": False, "CONTEXT_CHECKING": False, "FULL_LOGGING": False,
    "ALLOW_NUMPY_SCALARS": False, "UNSIGNED_BYTE_IMAGES_AS_STRING": True, "MODULE_ANNOTATIONS": False,
    "TYPE_ANNOTATIONS": False,
}

# the promoted extensions softgl does, whose names are only enums (so having the names
# proves nothing): checked against softgl.gl's sources
ENUM_ONLY_SUPPORTED = {
    "GL_ARB_texture_env_combine", "GL_EXT_texture_env_combine", "GL_ARB_texture_env_dot3",
    "GL_ARB_texture_cube_map", "GL_EXT_texture_cube_map", "GL_ARB_texture_mirrored_repeat",
    "GL_ARB_texture_border_clamp", "GL_EXT_bgra", "GL_EXT_stencil_wrap", "GL_EXT_separate_specular_color",
    "GL_EXT_rescale_normal", "GL_EXT_texture_lod_bias",
}

GL_SUBMODULES = ("exceptional", "pointers", "images", "glget") + tuple(
    f"GL_{v}" for v in ("1_0", "1_1", "1_2", "1_3", "1_4", "1_5", "2_0", "2_1"))
GLUT_SUBMODULES = ("freeglut", "special", "fonts")


def _env_flag(name, default):
    text = os.environ.get(f"PYOPENGL_{name}")
    if text is None:
        return default
    return text.strip().lower() not in ("0", "false", "no", "off", "")


def _checking():
    top = sys.modules.get(PREFIX)
    return bool(getattr(top, "ERROR_CHECKING", True))


def _public(module):
    return {n: v for n, v in vars(module).items() if not n.startswith("_") and not isinstance(v, types.ModuleType)}


def _error_names():
    return {n: getattr(errors, n) for n in ("Error", "GLError", "GLUError", "GLUTError", "GLerror", "GLUerror",
                                            "GLUTerror", "ArgumentError", "NullFunctionError")}


# the image calls before which PyOpenGL's images.setupDefaultTransferMode and rankPacking set
# the pack state: no byte swapping, rows packed tight (so glReadPixels' bytes are w * h * n)
IMAGE_CALLS = ("glReadPixels", "glGetTexImage", "glTexImage1D", "glTexImage2D", "glTexSubImage1D",
               "glTexSubImage2D", "glDrawPixels")


def with_pyopengl_packing(func):
    """``func`` setting GL_PACK_SWAP_BYTES 0, GL_PACK_LSB_FIRST 0 and GL_PACK_ALIGNMENT 1 first,
    as PyOpenGL's image calls do (the state stays so afterwards, as there)."""
    from .. import gl

    def call(*args, **kwargs):
        gl.glPixelStorei(gl.GL_PACK_SWAP_BYTES, 0)
        gl.glPixelStorei(gl.GL_PACK_LSB_FIRST, 0)
        gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
        return func(*args, **kwargs)
    call.__name__ = call.__qualname__ = func.__name__
    call.__doc__ = func.__doc__
    return call


READ_CALLS = ("glReadPixels", "glGetTexImage")


def with_image_flag(func):
    """A read-back (``func``) returning arrays for GL_UNSIGNED_BYTE too while
    ``OpenGL.UNSIGNED_BYTE_IMAGES_AS_STRING`` is False, read at the call as PyOpenGL's
    ``images.returnFormat`` reads it."""
    def call(*args, **kwargs):
        top = sys.modules.get(PREFIX)
        if not getattr(top, "UNSIGNED_BYTE_IMAGES_AS_STRING", True) and kwargs.get("outputType", bytes) is bytes:
            kwargs["outputType"] = None
        return func(*args, **kwargs)
    call.__name__ = call.__qualname__ = func.__name__
    call.__doc__ = func.__doc__
    return call


GET_CALLS = ("glGetBooleanv", "glGetIntegerv", "glGetFloatv", "glGetDoublev", "glGetBoolean", "glGetInteger",
             "glGetFloat", "glGetDouble")


def with_output_array(func):
    """``func(pname)`` also taking PyOpenGL's ``func(pname, params)``: the values are written
    into ``params`` (a ctypes or NumPy array, or a list) and ``params`` is returned."""
    import numpy as np

    def call(pname, params=None):
        values = func(pname)
        if params is None or values is None:
            return values
        flat = np.asarray(values).reshape(-1)
        if isinstance(params, list):
            params[:flat.size] = flat.tolist()
            return params
        target = np.ctypeslib.as_array(params) if isinstance(params, ctypes.Array) else np.asarray(params)
        target.reshape(-1)[:flat.size] = flat
        return params
    call.__name__ = call.__qualname__ = func.__name__
    call.__doc__ = func.__doc__
    return call


def gl_namespace(checked):
    """A copy of :func:`_gl_namespace` (built once: OpenGL.GL and its VERSION modules share
    their function objects, as in PyOpenGL)."""
    return dict(_gl_namespace(bool(checked)))


@functools.lru_cache(maxsize=None)
def _gl_namespace(checked):
    """OpenGL.GL's names: softgl.gl's, its image calls packing as PyOpenGL's
    (:func:`with_pyopengl_packing`), glGet*v taking an output array
    (:func:`with_output_array`), its calls wrapped by :func:`errors.checked` when
    ``checked``."""
    from .. import gl
    from ..gl import ctypes_types
    from . import arrays
    ns = _public(gl)
    ns.pop("glfunc", None)                    # softgl's decorator, not a GL call
    ns.update(_public(ctypes_types))
    ns.update(ctypes=ctypes, arrays=arrays, error=errors, GLintArray=arrays.GLintArray,
              GLenumArray=arrays.GLenumArray)
    for name, value in list(ns.items()):
        if name.startswith(IMAGE_CALLS) and callable(value):
            ns[name] = with_pyopengl_packing(with_image_flag(value) if name.startswith(READ_CALLS) else value)
        elif name in GET_CALLS:
            ns[name] = with_output_array(value)
    wrap = errors.checked if checked else errors.taking_ctypes_scalars
    for name, value in list(ns.items()):
        if name.startswith("gl") and callable(value) and name != "glGetError":
            if errors.takes_numbers_only(name):       # ctypes' ArgumentError for a str, None ...
                value = errors.refusing_non_numbers(value, name)
            ns[name] = wrap(value, name)
    if checked:
        ns["glBegin"] = errors.checked_begin(gl.glBegin)
        ns["glEnd"] = errors.checked_end(gl.glEnd)
    ns.update(_error_names())
    return ns


def glu_namespace(raw=False):
    """OpenGL.GLU's names (``raw``: OpenGL.raw.GLU's): softgl.glu's calls taking ctypes
    scalars. As in PyOpenGL, no GLU call checks glGetError (a GL error a GLU call records
    is raised by the next checked GL call) and only gluNurbsCurve/gluNurbsSurface raise
    GLUError, from PyOpenGL's own checks (:mod:`softgl.pyopengl.glunurbs`; not in raw)."""
    from .. import glu
    from . import glunurbs
    names = getattr(glu, "__all__", None) or [n for n in vars(glu) if n.startswith(("glu", "GLU"))]
    ns = {n: getattr(glu, n) for n in names}
    for name, value in list(ns.items()):
        if name.startswith("glu") and callable(value) and name not in ("gluErrorString", "gluGetString"):
            ns[name] = errors.taking_ctypes_scalars(value, name)
    if not raw:
        ns["gluNurbsCurve"] = glunurbs.checked_curve(ns["gluNurbsCurve"], _checking)
        ns["gluNurbsSurface"] = glunurbs.checked_surface(ns["gluNurbsSurface"], _checking)
    ns.update(_error_names())
    return ns


def glut_namespace():
    """OpenGL.GLUT's names: softgl.glut's and what PyOpenGL's ``from OpenGL.GLUT import *``
    also brings (programs use its ``sys``)."""
    from .. import glut
    from ..gl import ctypes_types
    names = getattr(glut, "__all__", None) or [n for n in vars(glut) if n.startswith(("glut", "GLUT"))]
    ns = dict(_public(ctypes_types))
    ns.update({n: getattr(glut, n) for n in names})
    ns.update(sys=sys, os=os, ctypes=ctypes, HAVE_FREEGLUT=True, INITIALIZED=False, GLUTError=errors.GLUTError,
              GLUTerror=errors.GLUTError, error=errors)
    import logging
    import traceback
    ns.update(logging=logging, traceback=traceback)
    return ns


def extension_supported(ext):
    """Whether softgl has extension ``ext`` (``"GL_ARB_multitexture"``): named in its
    GL_EXTENSIONS string, or one GL 1.0-1.5 promoted whose calls softgl.gl all has."""
    from .. import gl
    from ..gl._extension_names import EXTENSIONS
    from ..gl.queries import STRINGS
    if ext.encode() in STRINGS[gl.GL_EXTENSIONS].split() or ext in ENUM_ONLY_SUPPORTED:
        return True
    if ext not in EXTENSIONS:
        return False
    _, complete, aliases = EXTENSIONS[ext]
    vendor = ext.split("_")[1]
    calls = [a[:-len(vendor)] for a in aliases if a.startswith("gl")]
    return complete and bool(calls) and all(hasattr(gl, c) for c in calls)


def init_name(vendor, name):
    """PyOpenGL's glInit name for an extension module: ``texture_env_combine`` ->
    ``glInitTextureEnvCombineARB``."""
    return "glInit" + "".join(p[:1].upper() + p[1:] for p in name.split("_")) + vendor


def extension_namespace(vendor, name, checked):
    """``OpenGL.GL.<vendor>.<name>``: its promoted names and glInit, or None if PyOpenGL has no such module."""
    from .. import gl
    from ..gl import aliases, ctypes_types
    from ..gl._extension_names import EXTENSIONS
    ext = f"GL_{vendor}_{name}"
    if ext not in EXTENSIONS:
        return None
    from ..gl.framebuffer_objects import EXTENSION_NAMES
    ns = dict(_public(ctypes_types))
    names = aliases.extension_aliases(gl, [ext])
    names.update({n: getattr(gl, n) for n in EXTENSION_NAMES.get(ext, ()) if hasattr(gl, n)})
    from ..gl.shaders import arb_module_names
    names.update({n: getattr(gl, n) for n in arb_module_names(ext) if hasattr(gl, n)})
    for alias, value in names.items():
        ns[alias] = errors.checked(value, alias) if checked and alias.startswith("gl") else value
    init = EXTENSIONS[ext][0]

    def glInit():
        """Whether softgl has this extension (see softgl.pyopengl.extension_supported)."""
        return extension_supported(ext)
    glInit.__name__ = glInit.__qualname__ = init
    ns[init] = glInit
    ns["_EXTENSION_NAME"] = ext
    return ns


def _framebufferobjects_namespace(checked):
    """``OpenGL.GL.framebufferobjects``: the core and EXT names of framebuffer objects and
    PyOpenGL's ``checkFramebufferStatus()``, which raises GLError unless the bound
    framebuffer is complete."""
    from .. import gl
    ns = {}
    for ext in ("GL_ARB_framebuffer_object", "GL_EXT_framebuffer_object", "GL_EXT_framebuffer_blit"):
        ns.update(extension_namespace(ext.split("_")[1], ext.split("_", 2)[2], checked))

    def checkFramebufferStatus():
        """True when the bound framebuffer is complete, else GLError with its status."""
        status = gl.glCheckFramebufferStatus(gl.GL_FRAMEBUFFER)
        if status == gl.GL_FRAMEBUFFER_COMPLETE:
            return True
        raise errors.GLError(err=int(status), result=int(status), baseOperation=gl.glCheckFramebufferStatus,
                             description=str(int(status)))
    ns["checkFramebufferStatus"] = checkFramebufferStatus
    return ns


def _shaders_namespace(checked):
    """``OpenGL.GL.shaders``: GL 2.0's shader calls (and their ARB names) and PyOpenGL's
    ``compileShader``, ``compileProgram`` and ``ShaderProgram``, which raise on a compile, link
    or validation failure with the info log."""
    ns = dict(gl_namespace(checked))
    from .. import gl

    class ShaderCompilationError(RuntimeError):
        """A shader failed to compile: ``args`` = (message, source, shader type)."""

    class ShaderValidationError(RuntimeError):
        """A program failed glValidateProgram."""

    class ShaderLinkError(RuntimeError):
        """A program failed to link."""

    class ShaderProgram(int):
        """A linked program's name, with PyOpenGL's checks."""
        def check_validate(self):
            gl.glValidateProgram(self)
            if not gl.glGetProgramiv(self, gl.GL_VALIDATE_STATUS):
                raise ShaderValidationError(f"Validation failure ({0!r}): {gl.glGetProgramInfoLog(self)!r}")
            return self

        def check_linked(self):
            if not gl.glGetProgramiv(self, gl.GL_LINK_STATUS):
                raise ShaderLinkError(f"Link failure ({0!r}): {gl.glGetProgramInfoLog(self)!r}")
            return self

        def retrieve(self):
            raise NotImplementedError("softgl keeps no program binaries (GL_ARB_get_program_binary)")

        def load(self, format, binary, validate=True):
            raise NotImplementedError("softgl keeps no program binaries (GL_ARB_get_program_binary)")

    def compileShader(source, shaderType):
        """Compile ``source`` (a string or a list of strings) as a ``shaderType`` shader; its name."""
        if isinstance(source, (bytes, str)):
            source = [source]
        shader = gl.glCreateShader(shaderType)
        gl.glShaderSource(shader, source)
        gl.glCompileShader(shader)
        if not gl.glGetShaderiv(shader, gl.GL_COMPILE_STATUS):
            log = gl.glGetShaderInfoLog(shader)
            raise ShaderCompilationError(f"Shader compile failure ({0}): {log}", source, shaderType)
        return shader

    def compileProgram(*shaders, **named):
        """Link ``shaders`` into a program, validate it (``validate=False`` to skip) and
        delete the shaders, as PyOpenGL's does; a :class:`ShaderProgram`."""
        program = ShaderProgram(gl.glCreateProgram())
        for shader in shaders:
            gl.glAttachShader(program, shader)
        gl.glLinkProgram(program)
        if named.get("validate", True):
            program.check_validate()
        program.check_linked()
        for shader in shaders:
            gl.glDeleteShader(shader)
        return program

    for cls in (ShaderCompilationError, ShaderValidationError, ShaderLinkError, ShaderProgram):
        cls.__module__, cls.__qualname__ = "OpenGL.GL.shaders", cls.__name__    # as PyOpenGL's print
    ns.update(ShaderCompilationError=ShaderCompilationError, ShaderValidationError=ShaderValidationError,
              ShaderLinkError=ShaderLinkError, ShaderProgram=ShaderProgram, compileShader=compileShader,
              compileProgram=compileProgram)
    return ns


def constant_namespace():
    class Constant:
        """A named GL value (PyOpenGL's ``OpenGL.constant.Constant``): ``Constant('GL_X', 1)``."""
        def __new__(cls, name, value):
            base = IntConstant if isinstance(value, int) else FloatConstant
            return base(name, value)

    class IntConstant(int):
        def __new__(cls, name, value):
            self = super().__new__(cls, value)
            self.name = name
            return self

        def __repr__(self):
            return self.name

    class FloatConstant(float):
        def __new__(cls, name, value):
            self = super().__new__(cls, value)
            self.name = name
            return self

        def __repr__(self):
            return self.name
    return {"Constant": Constant, "IntConstant": IntConstant, "FloatConstant": FloatConstant}


def _bytes_namespace():
    from ..gl import ctypes_types as t
    return {n: getattr(t, n) for n in ("as_8_bit", "as_str", "unicode", "long", "integer_types", "STR_IS_BYTES",
                                       "STR_IS_UNICODE")} | {"bytes": bytes}


def _types_namespace():
    """``OpenGL.raw.GL._types`` (and ``OpenGL.constants``): the ctypes types and GL's type enums."""
    from .. import gl
    from ..gl import ctypes_types
    enums = ("GL_BYTE", "GL_UNSIGNED_BYTE", "GL_SHORT", "GL_UNSIGNED_SHORT", "GL_INT", "GL_UNSIGNED_INT",
             "GL_FLOAT", "GL_DOUBLE", "GL_TRUE", "GL_FALSE")
    return _public(ctypes_types) | {"ctypes": ctypes} | {n: getattr(gl, n) for n in enums}


def _top_namespace():
    ns = {name: _env_flag(name, default) for name, default in FLAGS.items()}
    ns.update(__version__=VERSION, softgl=True)
    return ns


def namespace(fullname):
    """The names of module ``fullname`` (``"OpenGL.GL"``), and whether it is a package;
    raises ModuleNotFoundError for a module softgl does not answer."""
    parts = fullname.split(".")
    rest = parts[1:]
    if not rest:
        return _top_namespace(), True
    head = rest[0]
    if rest == ["GL"]:
        return gl_namespace(_checking()), True
    if head == "GL" and len(rest) == 2 and rest[1] in ("ARB", "EXT", "VERSION"):
        return {}, True
    if head == "GL" and len(rest) == 2 and rest[1] in GL_SUBMODULES:
        return gl_namespace(_checking()), False
    if head == "GL" and len(rest) == 3 and rest[1] == "VERSION" and rest[2] in GL_SUBMODULES:
        return gl_namespace(_checking()), False
    if head == "GL" and len(rest) == 3 and rest[1] in ("ARB", "EXT"):
        ns = extension_namespace(rest[1], rest[2], _checking())
        if ns is not None:
            return ns, False
    if rest == ["GL", "framebufferobjects"]:
        return _framebufferobjects_namespace(_checking()), False
    if rest == ["GL", "shaders"]:
        return _shaders_namespace(_checking()), False
    if rest == ["GLU"]:
        return glu_namespace(), True
    if rest == ["GLUT"]:
        return glut_namespace(), True
    if head == "GLUT" and len(rest) == 2 and rest[1] in GLUT_SUBMODULES:
        return glut_namespace(), False
    if rest == ["raw", "GL"]:
        return gl_namespace(False), True
    if rest in (["raw"], ["raw", "GL", "VERSION"]):
        return {}, True
    if rest[:3] == ["raw", "GL", "VERSION"] and len(rest) == 4 and rest[3] in GL_SUBMODULES:
        return gl_namespace(False), False
    if rest in (["raw", "GL", "_types"], ["constants"]):    # constants: PyOpenGL's older name for _types
        return _types_namespace(), False
    if rest[:2] == ["raw", "GL"] and len(rest) == 4 and rest[2] in ("ARB", "EXT"):
        ns = extension_namespace(rest[2], rest[3], False)
        if ns is not None:
            return ns, False
    if rest[:2] == ["raw", "GL"] and len(rest) == 3 and rest[2] in ("ARB", "EXT"):
        return {}, True
    if rest == ["raw", "GLU"]:
        return glu_namespace(raw=True), False
    if rest == ["raw", "GLUT"]:
        return glut_namespace(), False
    if rest == ["error"]:
        return _public(errors) | {"GLError": errors.GLError}, False
    if rest == ["arrays", "vbo"]:
        from . import vbo
        return {n: getattr(vbo, n) for n in vbo.__all__}, False
    if rest in (["arrays"], ["arrays", "arraydatatype"]):
        from . import arrays
        return _public(arrays), rest == ["arrays"]
    if rest == ["constant"]:
        return constant_namespace(), False
    if rest == ["_bytes"]:
        return _bytes_namespace(), False
    if rest == ["version"]:
        return {"__version__": VERSION}, False
    raise ModuleNotFoundError(
        f"No module named {fullname!r} under softgl: softgl runs fixed-function OpenGL 1.x programs and "
        f"answers OpenGL.GL, OpenGL.GLU, OpenGL.GLUT, OpenGL.GL.ARB/EXT extensions of GL 1.x, OpenGL.raw.GL, "
        f"OpenGL.error, OpenGL.arrays (and .vbo) and OpenGL.constant(s); it has no {fullname}", name=fullname)


class Finder(importlib.abc.MetaPathFinder, importlib.abc.Loader):
    """Answers ``OpenGL`` and ``OpenGL.*`` imports with softgl's modules (see the module docstring)."""

    def find_spec(self, fullname, path=None, target=None):
        if fullname != PREFIX and not fullname.startswith(PREFIX + "."):
            return None
        ns, package = namespace(fullname)
        spec = importlib.machinery.ModuleSpec(fullname, self, is_package=package)
        spec._softgl_namespace = ns
        if package:
            spec.submodule_search_locations = []
        return spec

    def create_module(self, spec):
        return None

    def exec_module(self, module):
        module.__dict__.update(spec_namespace(module.__spec__))


def spec_namespace(spec):
    return getattr(spec, "_softgl_namespace", {})


FINDER = Finder()


def install():
    """Answer ``OpenGL`` imports with softgl from now on (see the module docstring).

    Raises RuntimeError if the real PyOpenGL is already imported in this process: its
    modules cannot be taken back from the code holding them.
    """
    real = [n for n, m in sys.modules.items() if (n == PREFIX or n.startswith(PREFIX + ".")) and m is not None
            and not isinstance(getattr(m, "__spec__", None) and m.__spec__.loader, Finder)]
    if real:
        raise RuntimeError(f"PyOpenGL is already imported ({real[0]}); softgl.pyopengl.install() must come "
                           f"before any import of OpenGL")
    if FINDER not in sys.meta_path:
        sys.meta_path.insert(0, FINDER)


def uninstall():
    """Stop answering ``OpenGL`` imports and forget the modules answered so far."""
    if FINDER in sys.meta_path:
        sys.meta_path.remove(FINDER)
    for name in [n for n, m in sys.modules.items() if n == PREFIX or n.startswith(PREFIX + ".")]:
        m = sys.modules[name]
        if m is None or isinstance(getattr(getattr(m, "__spec__", None), "loader", None), Finder):
            del sys.modules[name]
