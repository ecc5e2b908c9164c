"""The base class of the GLU objects, which PyOpenGL names ``OpenGL.GLU.glustruct.GLUStruct``.

PyOpenGL's quadric, tessellator and NURBS renderer derive from its ``GLUStruct``, and
``from OpenGL.GLU import *`` brings the ``glustruct`` module (and ``glunurbs``) with the
calls; :mod:`softgl.glu` offers both names the same way.
"""


class GLUStruct:
    """What softgl's GLUquadric, GLUtesselator and GLUnurbs have in common: nothing but the
    kind (``isinstance(obj, GLUStruct)`` tells a GLU object from anything else)."""
