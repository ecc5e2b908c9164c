"""softgl: the OpenGL 1.x fixed-function pipeline on the CPU, in NumPy and Numba.

``from softgl import gl`` is a PyOpenGL-compatible facade; ``softgl.glu`` and
``softgl.glut`` add the GLU and GLUT helpers a course's programs use.
"""
__version__ = "0.1.0"
