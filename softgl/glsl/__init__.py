"""GLSL 1.10 / 1.20 for softgl's programmable pipeline (the issue "The programmable pipeline").

Built so far: :mod:`softgl.glsl.preprocessor`, the preprocessor with Mesa's messages. The
parser, the type checker, the code generator and the GL 2.0 shader API are still to come;
nothing in ``softgl.gl`` uses this package yet.
"""
