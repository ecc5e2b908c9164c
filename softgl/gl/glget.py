"""The namespace of PyOpenGL's ``OpenGL.GL.glget`` module, which ``from OpenGL.GL import *``
also brings (``glget``): the glGet* queries, here softgl.gl's own."""
from . import (glGetBooleanv, glGetDoublev, glGetFloatv, glGetIntegerv, glGetString,  # noqa: F401
               glGetLightfv, glGetLightiv, glGetMaterialfv, glGetMaterialiv, glGetTexEnvfv,
               glGetTexEnviv, glGetTexParameterfv, glGetTexParameteriv, glGetTexLevelParameterfv,
               glGetTexLevelParameteriv, glGetPolygonStipple, glGetClipPlane)
