"""GLU's strings: error messages, the version and extension strings, extension lookup.

The texts are Mesa libGLU's (``src/libutil/error.c``, ``src/libnurbs/interface``), byte
for byte, and like PyOpenGL's ``OpenGL.GLU`` the answers are ``bytes`` (``None`` for a
code GLU does not know).
"""
from . import _glu_enums as GE

VERSION = b"1.3"
EXTENSIONS = b"GLU_EXT_nurbs_tessellator GLU_EXT_object_space_tess "

_GL_ERRORS = {
    0x0: b"no error", 0x500: b"invalid enumerant", 0x501: b"invalid value", 0x502: b"invalid operation",
    0x503: b"stack overflow", 0x504: b"stack underflow", 0x505: b"out of memory",
    0x506: b"invalid framebuffer operation", 0x8031: b"table too large",
}
_GLU_ERRORS = {
    GE.GLU_INVALID_ENUM: b"invalid enumerant", GE.GLU_INVALID_VALUE: b"invalid value",
    GE.GLU_OUT_OF_MEMORY: b"out of memory", GE.GLU_INCOMPATIBLE_GL_VERSION: b"incompatible gl version",
    GE.GLU_INVALID_OPERATION: b"invalid operation",
}
# GLU_NURBS_ERROR1 ... GLU_NURBS_ERROR37 (100251 ...)
_NURBS_ERRORS = [
    b"spline order un-supported", b"too few knots", b"valid knot range is empty",
    b"decreasing knot sequence knot", b"knot multiplicity greater than order of spline",
    b"gluEndCurve() must follow gluBeginCurve()", b"gluBeginCurve() must precede gluEndCurve()",
    b"missing or extra geometric data", b"can't draw piecewise linear trimming curves",
    b"missing or extra domain data", b"missing or extra domain data",
    b"gluEndTrim() must precede gluEndSurface()", b"gluBeginSurface() must precede gluEndSurface()",
    b"curve of improper type passed as trim curve", b"gluBeginSurface() must precede gluBeginTrim()",
    b"gluEndTrim() must follow gluBeginTrim()", b"gluBeginTrim() must precede gluEndTrim()",
    b"invalid or missing trim curve", b"gluBeginTrim() must precede gluPwlCurve()",
    b"piecewise linear trimming curve referenced twice",
    b"piecewise linear trimming curve and nurbs curve mixed", b"improper usage of trim data type",
    b"nurbs curve referenced twice", b"nurbs curve and piecewise linear trimming curve mixed",
    b"nurbs surface referenced twice", b"invalid property", b"gluEndSurface() must follow gluBeginSurface()",
    b"intersecting or misoriented trim curves", b"intersecting trim curves", b"UNUSED",
    b"unconnected trim curves", b"unknown knot error", b"negative vertex count encountered",
    b"negative byte-stride encounteed", b"unknown type descriptor", b"null control point reference",
    b"duplicate point on piecewise linear trimming curve",
]
NURBS_ERROR_BASE = GE.GLU_NURBS_ERROR1 - 1      # error k is NURBS_ERROR_BASE + k
# GLU_TESS_ERROR1 ... GLU_TESS_ERROR6 (100151 ...)
_TESS_ERRORS = [
    b"gluTessBeginPolygon() must precede a gluTessEndPolygon()",
    b"gluTessBeginContour() must precede a gluTessEndContour()",
    b"gluTessEndPolygon() must follow a gluTessBeginPolygon()",
    b"gluTessEndContour() must follow a gluTessBeginContour()",
    b"a coordinate is too large", b"need combine callback",
]


def gluErrorString(error):
    """The message for a GL or GLU error code, as ``bytes``; ``None`` for an unknown code.

    Parameters
    ----------
    error : int
        A ``glGetError`` code, a ``GLU_INVALID_*`` code, or a NURBS or tessellator error
        (``GLU_NURBS_ERROR1..37``, ``GLU_TESS_ERROR1..6``) passed to an error callback.
    """
    try:
        error = int(error)
    except (TypeError, ValueError):
        return None
    if error in _GL_ERRORS:
        return _GL_ERRORS[error]
    if error in _GLU_ERRORS:
        return _GLU_ERRORS[error]
    if 1 <= error - NURBS_ERROR_BASE <= len(_NURBS_ERRORS):
        return _NURBS_ERRORS[error - NURBS_ERROR_BASE - 1]
    if 1 <= error - GE.GLU_TESS_ERROR1 + 1 <= len(_TESS_ERRORS):
        return _TESS_ERRORS[error - GE.GLU_TESS_ERROR1]
    return None


def gluGetString(name):
    """``GLU_VERSION`` gives ``b"1.3"``, ``GLU_EXTENSIONS`` the extension list; anything
    else ``None`` (libGLU's NULL)."""
    return {GE.GLU_VERSION: VERSION, GE.GLU_EXTENSIONS: EXTENSIONS}.get(name)


def _as_bytes(s):
    if s is None:
        return b""
    if isinstance(s, str):
        return s.encode("latin-1", "replace")
    return bytes(s)


def gluCheckExtension(extName, extString):
    """1 (GL_TRUE) when ``extName`` is one of the space-separated names of ``extString`` (a whole
    name, not a prefix), as libGLU's ``gluCheckExtension``, else 0; ``str`` or ``bytes``."""
    try:
        name, names = _as_bytes(extName), _as_bytes(extString)
    except TypeError:
        return False
    return int(bool(name) and name in names.split(b" "))
