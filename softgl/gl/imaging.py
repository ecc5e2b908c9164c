"""The ARB imaging subset (colour tables, convolution, histogram, minmax), as Mesa llvmpipe
answers it: Mesa's compatibility profile has no entry points for it, so in PyOpenGL each of
these names is a null function, false as a boolean (``bool(glColorTable)``, PyOpenGL's
documented availability check), that raises ``NullFunctionError`` when called; and
glEnable(GL_COLOR_TABLE), GL_HISTOGRAM, ... are GL_INVALID_ENUM. softgl does the same.
glBlendColor and glBlendEquation, which GL 1.4 took out of the subset, are real calls.
"""
from .context import GLError


class NullFunctionError(GLError):
    """Calling a GL entry point the implementation does not have (PyOpenGL's
    ``OpenGL.error.NullFunctionError``)."""


class NullFunction:
    """A GL name with no implementation behind it: false, and calling it raises."""

    def __init__(self, name):
        self.__name__ = name

    def __bool__(self):
        return False

    def __call__(self, *args, **kwargs):
        raise NullFunctionError(f"Attempt to call an undefined function {self.__name__}, check for "
                                f"bool({self.__name__}) before calling")

    def __repr__(self):
        return f"<NullFunction {self.__name__}>"


NAMES = (
    "glColorTable", "glColorTableParameterfv", "glColorTableParameteriv", "glCopyColorTable", "glGetColorTable",
    "glGetColorTableParameterfv", "glGetColorTableParameteriv", "glColorSubTable", "glCopyColorSubTable",
    "glConvolutionFilter1D", "glConvolutionFilter2D", "glConvolutionParameterf", "glConvolutionParameterfv",
    "glConvolutionParameteri", "glConvolutionParameteriv", "glCopyConvolutionFilter1D",
    "glCopyConvolutionFilter2D", "glGetConvolutionFilter", "glGetConvolutionParameterfv",
    "glGetConvolutionParameteriv", "glSeparableFilter2D", "glGetSeparableFilter", "glHistogram",
    "glResetHistogram", "glGetHistogram", "glGetHistogramParameterfv", "glGetHistogramParameteriv", "glMinmax",
    "glResetMinmax", "glGetMinmax", "glGetMinmaxParameterfv", "glGetMinmaxParameteriv",
)
for _name in NAMES:
    globals()[_name] = NullFunction(_name)
del _name

__all__ = list(NAMES) + ["NullFunctionError"]
