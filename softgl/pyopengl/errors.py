"""PyOpenGL's exceptions (``OpenGL.error``) and its error checking, over softgl.gl.

softgl.gl itself keeps GL's rule: a bad call records an error code for glGetError and
changes nothing. PyOpenGL instead checks glGetError after every call and raises
:class:`GLError` naming the call and its arguments, unless ``OpenGL.ERROR_CHECKING`` was
set False (or ``PYOPENGL_ERROR_CHECKING=0`` was in the environment) before ``OpenGL.GL``
was first imported. The ``OpenGL`` modules softgl answers (:mod:`softgl.pyopengl`) do the
same with :func:`checked`: the error is taken (glGetError then answers GL_NO_ERROR, as
after PyOpenGL's check) and raised. Between glBegin and glEnd nothing is checked, and
glEnd checks what the block recorded, as PyOpenGL's ``onBegin``/``onEnd`` do.
"""
import ctypes
import functools
import re
import threading
from ctypes import ArgumentError  # noqa: F401  (OpenGL.error exports it)

from ..gl import _enums as E
from ..gl.context import CURRENT

# gluErrorString's answers, which PyOpenGL's GLError shows as its description
DESCRIPTIONS = {
    E.GL_INVALID_ENUM: b"invalid enumerant", E.GL_INVALID_VALUE: b"invalid value",
    E.GL_INVALID_OPERATION: b"invalid operation", E.GL_STACK_OVERFLOW: b"stack overflow",
    E.GL_STACK_UNDERFLOW: b"stack underflow", E.GL_OUT_OF_MEMORY: b"out of memory",
    E.GL_INVALID_FRAMEBUFFER_OPERATION: b"invalid framebuffer operation",
}


class Error(Exception):
    """Base class of PyOpenGL's exceptions."""


class NoContext(Error):
    """A GL call with no current context (PyOpenGL raises it under CONTEXT_CHECKING)."""


class CopyError(Error):
    """An argument would need copying while ``OpenGL.ERROR_ON_COPY`` is set."""


class NullFunctionError(Error):
    """A call the implementation does not have."""


class GLError(Error):
    """A GL error, raised by the checked call that recorded it.

    Attributes as PyOpenGL's: ``err`` (the code, e.g. 1280 for GL_INVALID_ENUM),
    ``description`` (gluErrorString's text), ``baseOperation`` (the call),
    ``pyArgs`` and ``cArgs`` (its arguments), ``cArguments`` and ``result``.
    """

    def __init__(self, err=None, result=None, cArguments=None, baseOperation=None, pyArgs=None, cArgs=None,
                 description=None):
        super().__init__(err)
        self.err, self.result, self.cArguments = err, result, cArguments
        self.baseOperation, self.pyArgs, self.cArgs = baseOperation, pyArgs, cArgs
        self.description = description if description is not None else DESCRIPTIONS.get(err)

    def __str__(self):
        name = getattr(self.baseOperation, "__name__", self.baseOperation)
        parts = [f"err = {self.err}", f"description = {self.description!r}"]
        if self.baseOperation is not None:
            parts.append(f"baseOperation = {name}")
        if self.pyArgs is not None:
            parts.append(f"pyArgs = {_short(self.pyArgs)}")
        if self.cArgs is not None:
            parts.append(f"cArgs = {_short(self.cArgs)}")
        return "GLError(\n\t" + ",\n\t".join(parts) + "\n)"

    def __repr__(self):
        name = getattr(self.baseOperation, "__name__", self.baseOperation)
        return f"GLError( err={self.err}, description = {self.description!r}, baseOperation = {name} )"


class GLUError(Error):
    """A GLU error."""


class GLUTError(Error):
    """A GLUT error."""


GLerror, GLUerror, GLUTerror = GLError, GLUError, GLUTError


def _short(value):
    r = repr(value)
    return r if len(r) < 120 else r[:117] + "..."


class _BeginState(threading.local):
    inside = False


BEGIN = _BeginState()


CTYPES_SCALARS = ctypes._SimpleCData


def ctypes_values(args):
    """``args`` with ctypes scalars (``GLfloat(1.0)``) as their values, which PyOpenGL's
    calls take as ctypes does; None when there are none."""
    if not any(isinstance(a, CTYPES_SCALARS) for a in args):
        return None
    return tuple(a.value if isinstance(a, CTYPES_SCALARS) else a for a in args)


# the calls between glBegin and glEnd whose arguments softgl reads only when the block
# is drawn: their ctypes scalars are turned into values at once
QUEUED = ("glVertex", "glColor", "glNormal", "glTexCoord", "glMultiTexCoord", "glEvalCoord", "glIndex",
          "glEdgeFlag", "glSecondaryColor", "glFogCoord")


# the calls whose arguments are all C numbers in PyOpenGL (GLfloat, GLdouble, GLenum ...):
# the scalar f/d variants and these; ctypes refuses anything else (a str, None, a list)
NUMBER_CALLS = ("glClearColor", "glClearDepth", "glClearAccum", "glClearIndex", "glDepthRange", "glPolygonOffset",
                "glLineWidth", "glPointSize", "glAlphaFunc", "glBlendColor", "glPixelZoom", "glFrustum", "glOrtho",
                "glSampleCoverage", "glMinSampleShading")
_NUMBER_TYPES = (int, float, bool)


_NUMBER_CALL = re.compile(r"gl(?:(?:Vertex|Color|Normal|TexCoord|MultiTexCoord|RasterPos|WindowPos|EvalCoord|MapGrid"
                          r"|SecondaryColor)[1-4]|Fog|Light|LightModel|Material|TexEnv|TexGen|TexParameter"
                          r"|PixelTransfer|PointParameter|Index|FogCoord|Rect|Translate|Rotate|Scale)[fd]")


def takes_numbers_only(name):
    """Whether PyOpenGL's ``name`` takes C numbers only: the scalar f/d forms (glVertex3f,
    glTranslated, glFogf ...; not the v forms) and :data:`NUMBER_CALLS`."""
    return name in NUMBER_CALLS or _NUMBER_CALL.fullmatch(name) is not None


def refusing_non_numbers(func, name=None):
    """``func`` raising ctypes' ``ArgumentError`` ("argument 1: TypeError: wrong type") for
    an argument that is not a number, as PyOpenGL's ctypes call does (a str, None, a
    list); ints, floats, bools, NumPy and ctypes scalars pass."""
    @functools.wraps(func)
    def call(*args, **kwargs):
        for i, a in enumerate(args):
            if a.__class__ not in _NUMBER_TYPES and not _is_number(a):
                raise ArgumentError(f"argument {i + 1}: TypeError: wrong type")
        return func(*args, **kwargs)
    call.__name__ = call.__qualname__ = name or func.__name__
    return call


def _is_number(a):
    import numpy as np
    return isinstance(a, (int, float, np.number, np.bool_, CTYPES_SCALARS)) and not isinstance(a, (ctypes.c_char_p,
                                                                                                 ctypes.c_wchar_p))


def taking_ctypes_scalars(func, name=None):
    """``func`` also taking ctypes scalars for numbers: a call that fails on one is made again
    with the values (softgl.gl refuses bad arguments before changing any state); the
    :data:`QUEUED` calls convert them first."""
    if (name or func.__name__).startswith(QUEUED):
        @functools.wraps(func)
        def queued(*args, **kwargs):
            return func(*(ctypes_values(args) or args), **kwargs)
        queued.__name__ = queued.__qualname__ = name or func.__name__
        return queued

    @functools.wraps(func)
    def call(*args, **kwargs):
        try:
            return func(*args, **kwargs)
        except (TypeError, ValueError):
            values = ctypes_values(args)
            if values is None:
                raise
            return func(*values, **kwargs)
    call.__name__ = call.__qualname__ = name or func.__name__
    return call


def checked(func, name=None):
    """``func`` (a softgl.gl or softgl.glu call) raising :class:`GLError` for the error it
    records, and taking ctypes scalars as :func:`taking_ctypes_scalars` does."""
    name = name or func.__name__
    if name.startswith(QUEUED):
        func = taking_ctypes_scalars(func, name)

    @functools.wraps(func)
    def call(*args, **kwargs):
        try:
            result = func(*args, **kwargs)
        except (TypeError, ValueError):
            values = ctypes_values(args)
            if values is None:
                raise
            args = values
            result = func(*args, **kwargs)
        c = CURRENT.ctx
        if c is not None and c.error != E.GL_NO_ERROR and not BEGIN.inside:
            _raise(c, call, args, result)
        return result
    call.__name__ = call.__qualname__ = name
    call.baseFunction = func
    return call


def checked_begin(func):
    """glBegin: checking pauses until glEnd (PyOpenGL's ``onBegin``)."""
    @functools.wraps(func)
    def glBegin(mode):
        BEGIN.inside = True
        return func(mode)
    glBegin.baseFunction = func
    return glBegin


def checked_end(func):
    """glEnd: checking resumes and takes what the glBegin/glEnd block recorded (``onEnd``)."""
    @functools.wraps(func)
    def glEnd():
        BEGIN.inside = False
        result = func()
        c = CURRENT.ctx
        if c is not None and c.error != E.GL_NO_ERROR:
            _raise(c, glEnd, (), result)
        return result
    glEnd.baseFunction = func
    return glEnd


def _raise(c, call, args, result):
    from ..gl import glGetError
    err = glGetError()
    raise GLError(err=err, result=result, baseOperation=call, pyArgs=args, cArgs=args)
