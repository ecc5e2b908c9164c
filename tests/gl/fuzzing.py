"""Property-based GL fuzzing (issue 14, Proof): hypothesis strategies for GL call sequences and
a runner that plays one sequence on softgl and on Mesa llvmpipe (PyOpenGL + OSMesa, in this
process) and compares them.

A sequence is plain data, a list of ``(name, args)`` calls, so hypothesis prints and shrinks it.
Three special names group calls: ``("begin", (mode, [calls]))`` runs glBegin, the calls and
glEnd as one step (GL forbids glGetError inside; the step's code is the first error of the
group), ``("texImage", ...)`` and ``("pointer", ...)`` build their client data the same way on
both sides. The comparison, per sequence:

* ``glGetError`` after every call (after every step);
* the state after the sequence: every ``glGetIntegerv``/``glGetFloatv``/``glGetBooleanv`` name
  softgl answers, ``glIsEnabled`` of every capability (and client state), every light, material,
  clip-plane, texture-environment, texgen, texture-parameter and level-parameter query;
* the framebuffer, when the sequence drew: >= 99.5% of the pixels either side draws within 2/255.

ALLOWED lists the differences kept on purpose, each with its reason. tools/fuzz_gl.py runs the
long version of the suite's fixed set.
"""
import math
import os

import numpy as np
from hypothesis import strategies as st

from softgl.gl import _enums as E

from ..pixel_agreement import agreement

SIZE = 16                       # framebuffer width and height of every sequence
VERTICES = 64                   # client-array elements: every draw reads fewer
UNITS = 8                       # texture units fuzzed: Mesa llvmpipe's and softgl's
CLIP_PLANES = 8

# --- values -------------------------------------------------------------------------------

ODD = (math.nan, math.inf, -math.inf, -1.0, 0.0, 0.5, 1.0, 2.0, 90.0, 128.0, 180.0, 1e30, -1e30, 1e-30)
odd_float = st.sampled_from(ODD)
plain_float = st.floats(-2.0, 2.0, allow_nan=False, width=32)
any_float = st.one_of(plain_float, plain_float, odd_float)
small_int = st.sampled_from((-1, 0, 1, 2, 3, 4, 8, 16, 255, 256, 1 << 20, -(1 << 20)))
wrong_enum = st.sampled_from((0, 0x1234, 0xFFFF, E.GL_TRIANGLES + 100))


def floats(n):
    return st.tuples(*[any_float] * n)


def enum(*names):
    """One of the named GL enums, now and then a wrong one."""
    return st.one_of(st.sampled_from([getattr(E, n) for n in names]), wrong_enum)


CAPS = ("GL_LIGHTING", "GL_DEPTH_TEST", "GL_CULL_FACE", "GL_FOG", "GL_NORMALIZE", "GL_RESCALE_NORMAL",
        "GL_COLOR_MATERIAL", "GL_SCISSOR_TEST", "GL_BLEND", "GL_ALPHA_TEST", "GL_STENCIL_TEST",
        "GL_POLYGON_OFFSET_FILL", "GL_POLYGON_OFFSET_LINE", "GL_POLYGON_OFFSET_POINT", "GL_DITHER",
        "GL_LINE_SMOOTH", "GL_POINT_SMOOTH", "GL_POLYGON_SMOOTH", "GL_LINE_STIPPLE", "GL_POLYGON_STIPPLE",
        "GL_MULTISAMPLE", "GL_COLOR_LOGIC_OP", "GL_AUTO_NORMAL", "GL_COLOR_SUM", "GL_POINT_SPRITE",
        "GL_TEXTURE_1D", "GL_TEXTURE_2D", "GL_TEXTURE_CUBE_MAP", "GL_TEXTURE_GEN_S", "GL_TEXTURE_GEN_T",
        "GL_TEXTURE_GEN_R", "GL_TEXTURE_GEN_Q") + tuple(f"GL_LIGHT{i}" for i in range(8)) \
    + tuple(f"GL_CLIP_PLANE{i}" for i in range(6))
MORE_PLANES = tuple(E.GL_CLIP_PLANE0 + i for i in range(6, CLIP_PLANES))     # no GL_CLIP_PLANE6 name
CLIENT = ("GL_VERTEX_ARRAY", "GL_NORMAL_ARRAY", "GL_COLOR_ARRAY", "GL_TEXTURE_COORD_ARRAY")
PRIMITIVES = ("GL_POINTS", "GL_LINES", "GL_LINE_STRIP", "GL_LINE_LOOP", "GL_TRIANGLES", "GL_TRIANGLE_STRIP",
              "GL_TRIANGLE_FAN", "GL_QUADS", "GL_QUAD_STRIP", "GL_POLYGON")
LIGHT_VECTORS = ("GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_POSITION", "GL_SPOT_DIRECTION")
LIGHT_SCALARS = ("GL_SPOT_EXPONENT", "GL_SPOT_CUTOFF", "GL_CONSTANT_ATTENUATION", "GL_LINEAR_ATTENUATION",
                 "GL_QUADRATIC_ATTENUATION")
MATERIAL_VECTORS = ("GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_EMISSION", "GL_AMBIENT_AND_DIFFUSE")
FACES = ("GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK")
FUNCS = ("GL_NEVER", "GL_LESS", "GL_EQUAL", "GL_LEQUAL", "GL_GREATER", "GL_NOTEQUAL", "GL_GEQUAL", "GL_ALWAYS")
BLEND_FACTORS = ("GL_ZERO", "GL_ONE", "GL_SRC_COLOR", "GL_ONE_MINUS_SRC_COLOR", "GL_DST_COLOR",
                 "GL_ONE_MINUS_DST_COLOR", "GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA", "GL_DST_ALPHA",
                 "GL_ONE_MINUS_DST_ALPHA", "GL_SRC_ALPHA_SATURATE", "GL_CONSTANT_COLOR", "GL_CONSTANT_ALPHA")
STENCIL_OPS = ("GL_KEEP", "GL_ZERO", "GL_REPLACE", "GL_INCR", "GL_DECR", "GL_INVERT", "GL_INCR_WRAP",
               "GL_DECR_WRAP")
TEX_TARGETS = ("GL_TEXTURE_1D", "GL_TEXTURE_2D", "GL_TEXTURE_CUBE_MAP")
TEX_PARAMS = {
    "GL_TEXTURE_MIN_FILTER": ("GL_NEAREST", "GL_LINEAR", "GL_NEAREST_MIPMAP_NEAREST", "GL_LINEAR_MIPMAP_NEAREST",
                              "GL_NEAREST_MIPMAP_LINEAR", "GL_LINEAR_MIPMAP_LINEAR"),
    "GL_TEXTURE_MAG_FILTER": ("GL_NEAREST", "GL_LINEAR"),
    "GL_TEXTURE_WRAP_S": ("GL_REPEAT", "GL_CLAMP", "GL_CLAMP_TO_EDGE", "GL_CLAMP_TO_BORDER", "GL_MIRRORED_REPEAT"),
    "GL_TEXTURE_WRAP_T": ("GL_REPEAT", "GL_CLAMP", "GL_CLAMP_TO_EDGE", "GL_CLAMP_TO_BORDER", "GL_MIRRORED_REPEAT"),
    "GL_TEXTURE_WRAP_R": ("GL_REPEAT", "GL_CLAMP_TO_EDGE"),
    "GL_GENERATE_MIPMAP": ("GL_TRUE", "GL_FALSE"),
}
TEX_FLOAT_PARAMS = ("GL_TEXTURE_MIN_LOD", "GL_TEXTURE_MAX_LOD", "GL_TEXTURE_BASE_LEVEL", "GL_TEXTURE_MAX_LEVEL",
                    "GL_TEXTURE_PRIORITY", "GL_TEXTURE_LOD_BIAS")
TEX_ENV_MODES = ("GL_MODULATE", "GL_DECAL", "GL_BLEND", "GL_REPLACE", "GL_ADD", "GL_COMBINE")
FORMATS = ("GL_RGBA", "GL_RGB", "GL_LUMINANCE", "GL_ALPHA", "GL_LUMINANCE_ALPHA", "GL_BGRA", "GL_RED")
TYPES = ("GL_UNSIGNED_BYTE", "GL_FLOAT", "GL_BYTE", "GL_UNSIGNED_SHORT", "GL_UNSIGNED_SHORT_5_6_5",
         "GL_UNSIGNED_SHORT_4_4_4_4", "GL_UNSIGNED_INT_8_8_8_8", "GL_UNSIGNED_INT_2_10_10_10_REV",
         "GL_UNSIGNED_BYTE_3_3_2")
INTERNAL = ("GL_RGBA", "GL_RGB", "GL_LUMINANCE", "GL_ALPHA", "GL_LUMINANCE_ALPHA", "GL_INTENSITY",
            "GL_RGBA8", "GL_RGB8")
TEX_SIZES = st.sampled_from((0, 1, 2, 4, 8, 16, 3, -1, 1 << 20))     # never 17..16384: data is 64 KiB
ARRAY_TYPES = ("GL_FLOAT", "GL_DOUBLE", "GL_SHORT", "GL_INT", "GL_UNSIGNED_BYTE", "GL_BYTE")


def _call(name, *arg_strategies):
    return st.tuples(st.just(name), st.tuples(*arg_strategies))


small_pos = st.sampled_from((0, 1, 4, -1))
ATTRIB_MASKS = (E.GL_ALL_ATTRIB_BITS, E.GL_CURRENT_BIT, E.GL_ENABLE_BIT, E.GL_LIGHTING_BIT, E.GL_TEXTURE_BIT,
                E.GL_COLOR_BUFFER_BIT | E.GL_DEPTH_BUFFER_BIT, E.GL_TRANSFORM_BIT | E.GL_VIEWPORT_BIT,
                E.GL_POLYGON_BIT | E.GL_POLYGON_STIPPLE_BIT | E.GL_LINE_BIT | E.GL_POINT_BIT, E.GL_FOG_BIT,
                E.GL_PIXEL_MODE_BIT | E.GL_LIST_BIT | E.GL_HINT_BIT | E.GL_EVAL_BIT | E.GL_SCISSOR_BIT, 0)


light = st.one_of(st.integers(E.GL_LIGHT0, E.GL_LIGHT0 + 7), wrong_enum)
unit = st.one_of(st.integers(E.GL_TEXTURE0, E.GL_TEXTURE0 + UNITS - 1), wrong_enum)
texture_name = st.integers(0, 3)
list_name = st.integers(0, 4)
vertex = st.tuples(st.floats(-1.5, 1.5, width=32), st.floats(-1.5, 1.5, width=32), st.floats(-1.5, 1.5, width=32))


def _tex_param():
    pname = st.sampled_from(sorted(TEX_PARAMS))
    return st.one_of(
        pname.flatmap(lambda p: _call("glTexParameteri", enum(*TEX_TARGETS), st.just(getattr(E, p)),
                                      enum(*TEX_PARAMS[p]))),
        _call("glTexParameterf", enum(*TEX_TARGETS), enum(*TEX_FLOAT_PARAMS), any_float),
        _call("glTexParameterfv", enum(*TEX_TARGETS), st.just(E.GL_TEXTURE_BORDER_COLOR), floats(4)),
        _call("glTexParameteri", enum(*TEX_TARGETS), wrong_enum, small_int),
    )


byte = st.integers(-128, 127)
ubyte = st.integers(0, 255)
short = st.sampled_from((-32768, -1, 0, 1, 100, 32767))
ushort = st.sampled_from((0, 1, 1000, 65535))
uint = st.sampled_from((0, 1, 1 << 31, (1 << 32) - 1))
coord_int = st.sampled_from((-2, -1, 0, 1, 2))
coord = st.floats(-1.5, 1.5, width=32)
# the typed variants of the per-vertex calls (PyOpenGL's names; ints in the type's range)
TYPED = (
    _call("glColor3b", byte, byte, byte), _call("glColor4ub", ubyte, ubyte, ubyte, ubyte),
    _call("glColor3s", short, short, short), _call("glColor3us", ushort, ushort, ushort),
    _call("glColor4ui", uint, uint, uint, uint), _call("glColor3d", plain_float, plain_float, plain_float),
    _call("glVertex2i", coord_int, coord_int), _call("glVertex3d", coord, coord, coord),
    _call("glVertex4s", coord_int, coord_int, coord_int, st.sampled_from((1, 2))),
    _call("glNormal3b", byte, byte, byte), _call("glNormal3i", coord_int, coord_int, coord_int),
    _call("glTexCoord1f", plain_float), _call("glTexCoord3f", plain_float, plain_float, plain_float),
    _call("glTexCoord4d", plain_float, plain_float, plain_float, plain_float),
    _call("glMultiTexCoord1f", unit, plain_float),
)

# calls allowed between glBegin and glEnd, and a few that are not
INSIDE = st.one_of(
    _call("glVertex3f", *[st.floats(-1.5, 1.5, width=32)] * 3),
    _call("glVertex3f", *[st.floats(-1.5, 1.5, width=32)] * 3),
    _call("glVertex2f", *[st.floats(-1.5, 1.5, width=32)] * 2),
    _call("glVertex4f", *[st.floats(-1.5, 1.5, width=32)] * 3, st.sampled_from((1.0, 0.5, 2.0, 0.0, -1.0))),
    _call("glColor4f", *[st.floats(0, 1, width=32)] * 4),
    _call("glColor3ub", *[st.integers(0, 255)] * 3),
    _call("glNormal3f", plain_float, plain_float, plain_float),
    _call("glTexCoord2f", plain_float, plain_float),
    _call("glMultiTexCoord2f", unit, plain_float, plain_float),
    _call("glMaterialfv", enum(*FACES), enum(*MATERIAL_VECTORS), floats(4)),
    _call("glMaterialf", enum(*FACES), st.just(E.GL_SHININESS), any_float),
    _call("glArrayElement", st.integers(0, VERTICES - 1)),
    _call("glCallList", list_name),
    _call("glEdgeFlag", st.integers(0, 1)),
    *TYPED,
    # not allowed inside: GL_INVALID_OPERATION
    _call("glEnable", enum(*CAPS)),
    _call("glMatrixMode", enum("GL_MODELVIEW")),
    _call("glRectf", plain_float, plain_float, plain_float, plain_float),
    _call("glLightf", light, enum(*LIGHT_SCALARS), any_float),
    _call("glBindTexture", enum(*TEX_TARGETS), texture_name),
)

CALLS = st.one_of(
    # enables
    _call("glEnable", enum(*CAPS)), _call("glEnable", enum(*CAPS)), _call("glDisable", enum(*CAPS)),
    _call("glEnable", st.sampled_from(MORE_PLANES)), _call("glDisable", st.sampled_from(MORE_PLANES)),
    _call("glIsEnabled", enum(*CAPS, *CLIENT)),
    _call("glEnableClientState", enum(*CLIENT)), _call("glDisableClientState", enum(*CLIENT)),
    # matrices
    _call("glMatrixMode", enum("GL_MODELVIEW", "GL_PROJECTION", "GL_TEXTURE")),
    _call("glLoadIdentity"), _call("glPushMatrix"), _call("glPopMatrix"),
    _call("glTranslatef", *[any_float] * 3), _call("glRotatef", *[any_float] * 4),
    _call("glScalef", *[any_float] * 3), _call("glFrustum", *[any_float] * 6), _call("glOrtho", *[any_float] * 6),
    _call("glLoadMatrixf", floats(16)), _call("glMultMatrixf", floats(16)),
    _call("glLoadTransposeMatrixf", floats(16)),
    _call("glViewport", small_int, small_int, small_int, small_int),
    _call("glScissor", small_int, small_int, small_int, small_int),
    _call("glDepthRange", any_float, any_float),
    # lighting and materials
    _call("glLightfv", light, enum(*LIGHT_VECTORS), floats(4)),
    _call("glLightf", light, enum(*LIGHT_SCALARS), any_float),
    _call("glLighti", light, enum(*LIGHT_SCALARS), small_int),
    _call("glLightModelfv", enum("GL_LIGHT_MODEL_AMBIENT"), floats(4)),
    _call("glLightModeli", enum("GL_LIGHT_MODEL_LOCAL_VIEWER", "GL_LIGHT_MODEL_TWO_SIDE"), st.integers(0, 1)),
    _call("glLightModeli", enum("GL_LIGHT_MODEL_COLOR_CONTROL"),
          enum("GL_SINGLE_COLOR", "GL_SEPARATE_SPECULAR_COLOR")),
    _call("glMaterialfv", enum(*FACES), enum(*MATERIAL_VECTORS), floats(4)),
    _call("glMaterialf", enum(*FACES), enum("GL_SHININESS"), any_float),
    _call("glColorMaterial", enum(*FACES), enum(*MATERIAL_VECTORS)),
    _call("glShadeModel", enum("GL_FLAT", "GL_SMOOTH")),
    _call("glColor4f", *[any_float] * 4), _call("glNormal3f", *[any_float] * 3),
    _call("glTexCoord2f", any_float, any_float), _call("glMultiTexCoord4f", unit, *[any_float] * 4),
    # fog
    _call("glFogf", enum("GL_FOG_DENSITY", "GL_FOG_START", "GL_FOG_END"), any_float),
    _call("glFogi", enum("GL_FOG_MODE"), enum("GL_LINEAR", "GL_EXP", "GL_EXP2")),
    _call("glFogfv", enum("GL_FOG_COLOR"), floats(4)),
    # textures
    _call("glBindTexture", enum(*TEX_TARGETS), texture_name), _call("glBindTexture", enum(*TEX_TARGETS), texture_name),
    _tex_param(), _tex_param(),
    _call("texImage", st.sampled_from((1, 2)), enum("GL_TEXTURE_1D", "GL_TEXTURE_2D", "GL_TEXTURE_CUBE_MAP_POSITIVE_X"),
          st.sampled_from((0, 0, 1, -1, 40)), st.one_of(enum(*INTERNAL), st.sampled_from((1, 2, 3, 4))),
          TEX_SIZES, TEX_SIZES, st.sampled_from((0, 0, 0, 1, 2)), enum(*FORMATS), enum(*TYPES)),
    _call("glTexSubImage", enum("GL_TEXTURE_2D"), st.sampled_from((0, 1)), st.sampled_from((0, 1, -1, 20)),
          st.sampled_from((0, 2, -1)), TEX_SIZES, TEX_SIZES, enum(*FORMATS), enum(*TYPES)),
    _call("glCopyTexImage2D", enum("GL_TEXTURE_2D"), st.sampled_from((0, 1)), enum(*INTERNAL), small_int,
          small_int, TEX_SIZES, TEX_SIZES, st.sampled_from((0, 1))),
    _call("glTexEnvi", enum("GL_TEXTURE_ENV"), enum("GL_TEXTURE_ENV_MODE"), enum(*TEX_ENV_MODES)),
    _call("glTexEnvfv", enum("GL_TEXTURE_ENV"), enum("GL_TEXTURE_ENV_COLOR"), floats(4)),
    _call("glTexGeni", enum("GL_S", "GL_T", "GL_R", "GL_Q"), enum("GL_TEXTURE_GEN_MODE"),
          enum("GL_OBJECT_LINEAR", "GL_EYE_LINEAR", "GL_SPHERE_MAP", "GL_REFLECTION_MAP", "GL_NORMAL_MAP")),
    _call("glTexGenfv", enum("GL_S", "GL_T", "GL_R", "GL_Q"), enum("GL_OBJECT_PLANE", "GL_EYE_PLANE"), floats(4)),
    _call("glDeleteTextures", st.lists(texture_name, min_size=1, max_size=3)),
    _call("glActiveTexture", unit), _call("glClientActiveTexture", unit),
    _call("glPixelStorei", enum("GL_UNPACK_ALIGNMENT"), st.sampled_from((1, 2, 4, 8, 3, 0, -1))),
    _call("glPixelStorei", enum("GL_UNPACK_ROW_LENGTH", "GL_UNPACK_SKIP_ROWS", "GL_UNPACK_SKIP_PIXELS"),
          st.sampled_from((0, 1, 4, -1))),
    # fragment operations
    _call("glBlendFunc", enum(*BLEND_FACTORS), enum(*BLEND_FACTORS)),
    _call("glBlendFuncSeparate", *[enum(*BLEND_FACTORS)] * 4),
    _call("glBlendEquation", enum("GL_FUNC_ADD", "GL_FUNC_SUBTRACT", "GL_FUNC_REVERSE_SUBTRACT", "GL_MIN", "GL_MAX")),
    _call("glBlendColor", *[any_float] * 4),
    _call("glDepthFunc", enum(*FUNCS)), _call("glDepthMask", st.integers(0, 1)),
    _call("glStencilFunc", enum(*FUNCS), small_int, small_int),
    _call("glStencilOp", *[enum(*STENCIL_OPS)] * 3), _call("glStencilMask", small_int),
    _call("glStencilFuncSeparate", enum(*FACES, "GL_LEFT"), enum(*FUNCS), small_int, small_int),
    _call("glStencilOpSeparate", enum(*FACES, "GL_NONE"), *[enum(*STENCIL_OPS)] * 3),
    _call("glStencilMaskSeparate", enum(*FACES, "GL_FRONT_LEFT"), small_int),
    _call("glDrawBuffers", st.sampled_from((1, 2, -1, 9)),
          st.lists(enum("GL_NONE", "GL_FRONT_LEFT", "GL_BACK_LEFT", "GL_BACK", "GL_FRONT", "GL_COLOR_ATTACHMENT0"),
                   min_size=2, max_size=2)),
    _call("glAlphaFunc", enum(*FUNCS), any_float),
    _call("glColorMask", *[st.integers(0, 1)] * 4),
    _call("glCullFace", enum(*FACES)), _call("glFrontFace", enum("GL_CW", "GL_CCW")),
    _call("glPolygonMode", enum(*FACES), enum("GL_POINT", "GL_LINE", "GL_FILL")),
    _call("glPolygonOffset", any_float, any_float),
    _call("glPointSize", any_float), _call("glLineWidth", any_float),
    _call("glHint", enum("GL_FOG_HINT", "GL_PERSPECTIVE_CORRECTION_HINT", "GL_LINE_SMOOTH_HINT"),
          enum("GL_FASTEST", "GL_NICEST", "GL_DONT_CARE")),
    _call("glClipPlane", st.one_of(st.integers(E.GL_CLIP_PLANE0, E.GL_CLIP_PLANE0 + CLIP_PLANES - 1), wrong_enum), floats(4)),
    # clearing
    _call("glClearColor", *[any_float] * 4), _call("glClearDepth", any_float), _call("glClearStencil", small_int),
    _call("glClear", st.sampled_from((E.GL_COLOR_BUFFER_BIT, E.GL_DEPTH_BUFFER_BIT | E.GL_COLOR_BUFFER_BIT,
                                      E.GL_STENCIL_BUFFER_BIT, 0, 0x1, 0x80000000))),
    # display lists
    _call("glNewList", list_name, enum("GL_COMPILE", "GL_COMPILE_AND_EXECUTE")), _call("glEndList"),
    _call("glEndList"), _call("glCallList", list_name),
    _call("glCallLists", st.sampled_from((0, 1, 3, -1)), enum("GL_UNSIGNED_BYTE", "GL_INT", "GL_FLOAT"),
          st.lists(list_name, min_size=3, max_size=3)),
    _call("glDeleteLists", list_name, st.sampled_from((0, 1, 2, -1))), _call("glGenLists", st.sampled_from((0, 1, 2, -1))),
    _call("glListBase", st.sampled_from((0, 1, -1))), _call("glIsList", list_name),
    # vertex arrays
    _call("pointer", enum("GL_VERTEX_ARRAY", "GL_COLOR_ARRAY", "GL_NORMAL_ARRAY", "GL_TEXTURE_COORD_ARRAY"),
          st.sampled_from((2, 3, 4, 1, 5)), enum(*ARRAY_TYPES), st.sampled_from((0, 0, 4, 8, 16, 32, -4))),
    _call("glDrawArrays", enum(*PRIMITIVES), st.sampled_from((0, 1, 2, 5)), st.sampled_from((0, 3, 4, 6, 12, -1))),
    _call("glDrawElements", enum(*PRIMITIVES), st.sampled_from((0, 3, 6, -1)),
          enum("GL_UNSIGNED_BYTE", "GL_UNSIGNED_SHORT", "GL_UNSIGNED_INT"),
          st.lists(st.integers(0, VERTICES - 1), min_size=6, max_size=6)),
    # drawing
    _call("begin", enum(*PRIMITIVES), st.lists(INSIDE, max_size=10)),
    _call("begin", enum(*PRIMITIVES), st.lists(INSIDE, max_size=10)),
    _call("glRectf", *[st.floats(-1.5, 1.5, width=32)] * 4),
    # queries
    # names softgl answers, and wrong ones: Mesa also answers legacy state softgl keeps none of
    # (colour index, raster position, accumulation, selection; ALLOWED_DIFFERENCES)
    _call("glGetFloatv", st.one_of(st.deferred(lambda: st.sampled_from(_state_names())), wrong_enum)),
    _call("glGetIntegerv", st.one_of(enum("GL_VIEWPORT", "GL_MATRIX_MODE", "GL_CURRENT_COLOR",
                                          "GL_UNPACK_ROW_LENGTH", "GL_EDGE_FLAG"))),
    _call("glGetLightfv", light, enum(*LIGHT_VECTORS, *LIGHT_SCALARS)),
    _call("glGetMaterialfv", enum(*FACES), enum(*MATERIAL_VECTORS, "GL_SHININESS")),
    _call("glGetTexParameterfv", enum(*TEX_TARGETS), enum(*TEX_PARAMS, *TEX_FLOAT_PARAMS, "GL_TEXTURE_BORDER_COLOR")),
    _call("glGetError"), _call("glFlush"), _call("glFinish"),
    _call("glGetString", enum("GL_VENDOR", "GL_RENDERER", "GL_VERSION", "GL_EXTENSIONS")),
    _call("glReadPixels", small_pos, small_pos, TEX_SIZES.filter(lambda n: n <= 16), TEX_SIZES.filter(lambda n: n <= 16),
          enum("GL_RGBA", "GL_RGB", "GL_RED", "GL_ALPHA", "GL_LUMINANCE", "GL_DEPTH_COMPONENT", "GL_STENCIL_INDEX",
               "GL_BGRA"), enum(*TYPES, "GL_INT", "GL_UNSIGNED_INT", "GL_SHORT")),
    _call("glGetTexImage", enum(*TEX_TARGETS[:2], "GL_TEXTURE_CUBE_MAP_POSITIVE_X"), st.sampled_from((0, 1, -1, 40)),
          enum(*FORMATS), enum(*TYPES)),
    # later entry points: lighting model scalars, pack state, raster position and bitmaps,
    # attribute stacks, stipple and edge flags, selection and feedback
    _call("glLightModelf", enum("GL_LIGHT_MODEL_LOCAL_VIEWER", "GL_LIGHT_MODEL_TWO_SIDE",
                                "GL_LIGHT_MODEL_COLOR_CONTROL"), any_float),
    _call("glLightModeli", enum("GL_LIGHT_MODEL_LOCAL_VIEWER", "GL_LIGHT_MODEL_TWO_SIDE",
                                "GL_LIGHT_MODEL_COLOR_CONTROL"), small_int),
    _call("glPixelStorei", enum("GL_PACK_ALIGNMENT"), st.sampled_from((1, 2, 4, 8, 3, 0, -1))),
    _call("glPixelStorei", enum("GL_PACK_ROW_LENGTH", "GL_PACK_SKIP_ROWS", "GL_PACK_SKIP_PIXELS", "GL_PACK_SWAP_BYTES",
                                "GL_PACK_LSB_FIRST", "GL_UNPACK_SWAP_BYTES", "GL_UNPACK_LSB_FIRST"),
          st.sampled_from((0, 1, 4, -1))),
    _call("glRasterPos3f", *[any_float] * 3), _call("glRasterPos2i", coord_int, coord_int),
    _call("glRasterPos4f", coord, coord, coord, st.sampled_from((1.0, 0.0, -1.0, 2.0))),
    _call("glWindowPos2i", small_int, small_int), _call("glWindowPos3f", any_float, any_float, any_float),
    _call("glBitmap", st.sampled_from((0, 1, 8, 16, -1)), st.sampled_from((0, 1, 8, -1)), any_float, any_float,
          any_float, any_float),
    _call("glPushAttrib", st.sampled_from(ATTRIB_MASKS)), _call("glPopAttrib"),
    _call("glPushClientAttrib", st.sampled_from((E.GL_CLIENT_PIXEL_STORE_BIT, E.GL_CLIENT_VERTEX_ARRAY_BIT,
                                                 E.GL_CLIENT_ALL_ATTRIB_BITS, 0))), _call("glPopClientAttrib"),
    _call("glLineStipple", st.sampled_from((0, 1, 3, 256, 300, -1)), st.sampled_from((0, 0xFFFF, 0x0F0F, 0xAAAA))),
    _call("glPolygonStipple", st.sampled_from((0x00, 0xFF, 0x55, 0x0F))),
    _call("glEdgeFlag", st.integers(0, 1)),
    _call("glRenderMode", enum("GL_RENDER", "GL_SELECT", "GL_FEEDBACK")),
    _call("glSelectBuffer", st.sampled_from((0, 4, 64, -1))),
    _call("glFeedbackBuffer", st.sampled_from((0, 8, 256, -1)),
          enum("GL_2D", "GL_3D", "GL_3D_COLOR", "GL_3D_COLOR_TEXTURE", "GL_4D_COLOR_TEXTURE")),
    _call("glInitNames"), _call("glPushName", small_int), _call("glPopName"), _call("glLoadName", small_int),
    _call("glPassThrough", any_float),
    *TYPED,
)


def sequences(max_size=30):
    return st.lists(CALLS, min_size=1, max_size=max_size)


# --- running a sequence -------------------------------------------------------------------

def _type_dtype(gltype):
    return {E.GL_FLOAT: np.float32, E.GL_DOUBLE: np.float64, E.GL_SHORT: np.int16, E.GL_INT: np.int32,
            E.GL_UNSIGNED_BYTE: np.uint8, E.GL_BYTE: np.int8, E.GL_UNSIGNED_SHORT: np.uint16,
            E.GL_UNSIGNED_INT: np.uint32}.get(gltype, np.float32)


def client_bytes(gltype, n_values, seed=1):
    """The same client data on both sides: values in GL's sense of the type (floats in [-1, 1])."""
    rng = np.random.default_rng(seed + int(gltype))
    dtype = np.dtype(_type_dtype(gltype))
    if dtype.kind == "f":
        return rng.uniform(-1, 1, n_values).astype(dtype).tobytes()
    info = np.iinfo(dtype)
    return rng.integers(info.min, int(info.max) + 1, n_values, dtype=np.int64).astype(dtype).tobytes()


TEX_BYTES = 1 << 16


class Player:
    """Plays calls on one implementation (``G`` is softgl.gl or PyOpenGL's GL module)."""

    def __init__(self, G, mesa):
        self.G, self.mesa = G, mesa
        self.keep = []            # client data GL may still read (pointers)
        self.drew = False
        self.answers = []         # what each query in the sequence answered: (key, (error, values), context)
        self.compiling = False    # between a glNewList and a glEndList that succeeded

    def prelude(self):
        """Pointers at client data big enough for every draw, in GL's initial sizes and types,
        so that enabling an array never makes Mesa read address 0."""
        G = self.G
        data = client_bytes(E.GL_FLOAT, VERTICES * 4 * 8)
        self.keep.append(data)
        G.glVertexPointer(4, G.GL_FLOAT, 0, data)
        G.glColorPointer(4, G.GL_FLOAT, 0, data)
        G.glNormalPointer(G.GL_FLOAT, 0, data)
        for u in range(UNITS):
            G.glClientActiveTexture(G.GL_TEXTURE0 + u)
            G.glTexCoordPointer(4, G.GL_FLOAT, 0, data)
        G.glClientActiveTexture(G.GL_TEXTURE0)

    def reset_pack(self):
        """GL's initial pack state and render mode: the image read after the sequence (PyOpenGL sizes
        its buffer by width and height alone, so skipped rows would write past it)."""
        G = self.G
        self.gl("glRenderMode")(E.GL_RENDER)      # PyOpenGL's wrapper fails leaving GL_SELECT
        for pname in ("GL_PACK_ROW_LENGTH", "GL_PACK_SKIP_ROWS", "GL_PACK_SKIP_PIXELS", "GL_PACK_SWAP_BYTES",
                      "GL_PACK_LSB_FIRST"):
            G.glPixelStorei(getattr(E, pname), 0)
        G.glPixelStorei(E.GL_PACK_ALIGNMENT, 4)
        G.glGetError()

    def gl(self, name):
        """The entry point ``name``; on Mesa its C function, without PyOpenGL's conveniences
        (a KeyError for a pname or type it has no size for, pixel-store changes around images)."""
        if not self.mesa:
            return getattr(self.G, name)
        import importlib
        for v in ("1_0", "1_1", "1_2", "1_3", "1_4"):
            f = getattr(importlib.import_module(f"OpenGL.raw.GL.VERSION.GL_{v}"), name, None)
            if f is not None:
                return f
        raise LookupError(name)

    def call(self, name, args):
        G = self.G
        if name == "pointer":
            array, size, gltype, stride = args
            data = client_bytes(gltype, VERTICES * 4 * 8 // np.dtype(_type_dtype(gltype)).itemsize)
            self.keep.append(data)
            if array == E.GL_NORMAL_ARRAY:
                return self.gl("glNormalPointer")(gltype, stride, data)
            f = {E.GL_VERTEX_ARRAY: "glVertexPointer", E.GL_COLOR_ARRAY: "glColorPointer",
                 E.GL_TEXTURE_COORD_ARRAY: "glTexCoordPointer"}.get(array, "glVertexPointer")
            return self.gl(f)(size, gltype, stride, data)
        if name == "texImage":
            dims, target, level, internal, w, h, border, fmt, gltype = args
            data = client_bytes(E.GL_UNSIGNED_BYTE, TEX_BYTES)
            if dims == 1:
                return self.gl("glTexImage1D")(target, level, internal, w, border, fmt, gltype, data)
            return self.gl("glTexImage2D")(target, level, internal, w, h, border, fmt, gltype, data)
        if name == "glTexSubImage":
            target, level, x, y, w, h, fmt, gltype = args
            return self.gl("glTexSubImage2D")(target, level, x, y, w, h, fmt, gltype,
                                              client_bytes(E.GL_UNSIGNED_BYTE, TEX_BYTES))
        # both read into an array of the caller's: PyOpenGL overruns one of its own where the
        # pack state pads rows, and one it makes sets GL_PACK_ALIGNMENT to 1 first (as softgl's
        # does: tests/pyopengl/test_read_back.py)
        if name == "glReadPixels":
            return self.gl(name)(*args, np.zeros(TEX_BYTES, np.uint8)) if self.mesa else \
                G.glReadPixels(*args, np.zeros(TEX_BYTES, np.uint8))
        if name == "glGetTexImage":
            return self.gl(name)(*args, np.zeros(TEX_BYTES * 4, np.uint8)) if self.mesa else \
                G.glGetTexImage(*args, np.zeros(TEX_BYTES * 4, np.uint8))
        if name == "glGetString":
            return self.gl(name)(*args)
        if name == "glBitmap":
            w, h, *rest = args
            if w > 0 or h > 0:
                self.drew = True
            return self.gl(name)(w, h, *rest, client_bytes(E.GL_UNSIGNED_BYTE, 256))
        if name == "glPolygonStipple":
            return self.gl(name)(bytes([args[0]]) * 4096)       # 128 bytes and what unpack skips
        if name == "glSelectBuffer":
            if not self.mesa:
                return G.glSelectBuffer(*args)
            buffer = np.zeros(256, np.uint32)
            self.keep.append(buffer)
            return self.gl(name)(args[0], buffer)
        if name == "glFeedbackBuffer":
            if not self.mesa:
                return G.glFeedbackBuffer(*args)
            buffer = np.zeros(256, np.float32)
            self.keep.append(buffer)
            return self.gl(name)(*args, buffer)
        if name == "glRenderMode" and self.mesa:
            return self.gl(name)(*args)
        if name == "glDrawElements":
            mode, count, gltype, indices = args
            self.drew = True
            data = np.array(indices, _type_dtype(gltype))
            self.keep.append(data)
            return self.gl("glDrawElements")(mode, count, gltype, data)
        if name == "glCallLists":
            n, gltype, lists = args
            return self.gl("glCallLists")(n, gltype, np.array(lists, _type_dtype(gltype)).tobytes())
        if name == "glDeleteTextures":
            return G.glDeleteTextures(np.array(args[0], np.uint32))
        if name in ("glLoadMatrixf", "glMultMatrixf", "glLoadTransposeMatrixf"):
            return getattr(G, name)(np.array(args[0], np.float32))
        if name.startswith("glGet") and name != "glGetError" and self.mesa:
            return self.gl(name)(*args, np.zeros(256, np.int32 if name.endswith(("iv", "Integerv")) else np.float32))
        if name.endswith("fv") and not name.startswith("glGet"):
            *head, v = args
            return getattr(G, name)(*head, np.array(v, np.float32))
        if name in ("glDrawArrays", "glRectf", "glClear", "glCallList"):
            self.drew = True
        return getattr(G, name)(*args)

    def step(self, name, args):
        """One step; the GL error code after it (the first of a glBegin group)."""
        G = self.G
        if name in ANSWERED:
            code, values = (_read_get if name in GETTERS else _read)(self, name, *args)
            key = (name,) + tuple(ENUM_NAMES.get(a, a) for a in args)
            self.answers.append((key, (code, values), {k: _read_get(self, "glGetFloatv", getattr(E, k[1]))
                                                       for k in CONTEXT_KEYS}))
            return code
        if name != "begin":
            try:
                self.call(name, args)
                code = int(G.glGetError())
            except Exception as e:            # PyOpenGL raises the code it read, then clears it
                if not hasattr(e, "err"):
                    raise
                code = int(e.err)
            if name in ("glNewList", "glEndList") and not code:
                self.compiling = name == "glNewList"
            return code
        mode, inner = args
        if self.compiling:
            inner = [(n, a) for n, a in inner if n != "glCallList"]     # MESA_CRASH
        self.drew = True
        first = 0
        for n, a in [("glBegin", (mode,))] + list(inner) + [("glEnd", ())]:
            try:
                self.call(n, a)
            except Exception as e:
                if not hasattr(e, "err"):
                    raise
                first = first or int(e.err)
        code = int(G.glGetError())
        return first or code


# MESA_CRASH: calls Mesa crashes on, never played (on either side). Mesa 22's display-list
# compiler segfaults at glEnd after glBegin, glCallList(n) of a list not yet defined and no
# vertex, while compiling (GL_COMPILE or GL_COMPILE_AND_EXECUTE): tools/fuzz_gl.py --seed 2026
# died on it after 1,958 sequences. So no glCallList is played inside a glBegin group while a
# list is being compiled; outside compilation, and outside glBegin, glCallList stays fuzzed.
MESA_CRASH = "glCallList inside glBegin/glEnd while a display list is compiled (Mesa segfaults)"

# queries whose answers inside a sequence are compared, not only their errors; with each, the
# state allowed() consults, read at the same moment
GETTERS = ("glGetFloatv", "glGetIntegerv", "glGetBooleanv")
ANSWERED = GETTERS + ("glGetLightfv", "glGetMaterialfv", "glGetTexParameterfv", "glIsEnabled")
CONTEXT_KEYS = [("glGetFloatv", m) for m in ("GL_MODELVIEW_MATRIX", "GL_PROJECTION_MATRIX", "GL_TEXTURE_MATRIX",
                                             "GL_POINT_SIZE", "GL_LINE_WIDTH", "GL_CURRENT_RASTER_POSITION")]

_NAMES = []


def _state_names():
    """Every pname softgl's glGet answers on a fresh context, with the known allowances removed."""
    if _NAMES:
        return list(_NAMES)
    from softgl import gl
    from softgl.gl.queries import _state_values
    c = gl.Context(4, 4)
    names = sorted({v for k, v in vars(E).items() if k.startswith("GL_") and isinstance(v, int)
                    and _state_values(c, v) is not None})
    _NAMES.extend(n for n in names if n not in ALLOWED_STATE)
    return list(_NAMES)


# Differences kept on purpose: the name and why.
ALLOWED = {
    "GL_MAX_VIEWPORT_DIMS": "an implementation limit, not behaviour",
    "GL_POINT_SIZE_RANGE": "an implementation limit", "GL_LINE_WIDTH_RANGE": "an implementation limit",
    "GL_ALIASED_POINT_SIZE_RANGE": "an implementation limit",
    "GL_ALIASED_LINE_WIDTH_RANGE": "an implementation limit",
    "GL_SUBPIXEL_BITS": "an implementation limit (Mesa 4 bits, softgl 8)",
    "GL_MAX_TEXTURE_IMAGE_UNITS": "an implementation limit: softgl's samplers read its 8 texture units "
                                  "(GL_MAX_TEXTURE_UNITS, the same as Mesa's), Mesa's 32",
    "GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS": "an implementation limit (softgl 8, Mesa 192)",
    "GL_MAX_VERTEX_TEXTURE_IMAGE_UNITS": "an implementation limit (softgl 8, Mesa 32)",
    "GL_MAX_VARYING_FLOATS": "an implementation limit (softgl 64, Mesa 128)",
    "GL_MAX_VERTEX_UNIFORM_COMPONENTS": "an implementation limit (softgl 4096, Mesa 16384)",
    "GL_MAX_FRAGMENT_UNIFORM_COMPONENTS": "an implementation limit (softgl 4096, Mesa 16384)",
    "GL_DOUBLEBUFFER": "OSMesa's buffer is single; an implementation property",
    "GL_NUM_COMPRESSED_TEXTURE_FORMATS": "the formats each decodes: softgl DXT1/3/5 (RGTC is not listed, as on "
                                         "Mesa), Mesa also FXT1, ETC2 and ASTC, which softgl refuses",
    "GL_COMPRESSED_TEXTURE_FORMATS": "see GL_NUM_COMPRESSED_TEXTURE_FORMATS",
    "GL_MAX_DRAW_BUFFERS": "an implementation limit: softgl writes fragments to one colour buffer, Mesa to 8",
    "GL_MAX_SAMPLES": "an implementation limit: softgl has no multisample renderbuffers, Mesa 4 samples",
}
ALLOWED_STATE = {getattr(E, n) for n in ALLOWED if hasattr(E, n)}

SENTINEL = -98765
ENUM_NAMES = {}
for _k, _v in sorted(vars(E).items(), reverse=True):
    if _k.startswith("GL_") and isinstance(_v, int):
        ENUM_NAMES[_v] = _k


def _read_get(player, getter, pname):
    """``(error, values)`` of one glGet*v on one side, values flat float64."""
    G = player.G
    try:
        if player.mesa:
            dtype = {"glGetFloatv": np.float32, "glGetIntegerv": np.int32, "glGetBooleanv": np.uint8}[getter]
            out = np.full(256, SENTINEL if getter != "glGetBooleanv" else 77, dtype)
            getattr(G, getter)(pname, out)
            n = int(np.argmax(out == out[-1])) if (out == out[-1]).any() else 256
            v = out[:n]
        else:
            v = getattr(G, getter)(pname)
    except Exception as e:
        if not hasattr(e, "err"):
            raise
        return int(e.err), ()
    err = int(G.glGetError())
    if err:
        return err, ()
    return 0, tuple(np.asarray(v, np.float64).reshape(-1).tolist())


def _read(player, f, *args):
    G = player.G
    try:
        if player.mesa and f != "glIsEnabled":
            out = np.full(64, SENTINEL, np.float64 if f == "glGetClipPlane" else
                          np.int32 if f.endswith("iv") else np.float32)
            player.gl(f)(*args, out)
            v = out[:int(np.argmax(out == SENTINEL))]
        else:
            v = getattr(G, f)(*args)
    except Exception as e:
        if not hasattr(e, "err"):
            raise
        return int(e.err), ()
    err = int(G.glGetError())
    if err:
        return err, ()
    if isinstance(v, bytes):
        return 0, (v,)
    return 0, tuple(np.asarray(v, np.float64).reshape(-1).tolist())


def snapshot(player, names):
    """The state after a sequence: ``{query: (error, values)}``."""
    G = player.G
    s = {}
    for getter in ("glGetFloatv", "glGetIntegerv", "glGetBooleanv"):
        for p in names:
            s[(getter, ENUM_NAMES.get(p, hex(p)))] = _read_get(player, getter, p)
    for cap in CAPS + CLIENT:
        s[("glIsEnabled", cap)] = _read(player, "glIsEnabled", getattr(E, cap))
    for cap in MORE_PLANES:
        s[("glIsEnabled", cap)] = _read(player, "glIsEnabled", cap)
    for i in range(8):
        for p in LIGHT_VECTORS + LIGHT_SCALARS:
            s[("glGetLightfv", i, p)] = _read(player, "glGetLightfv", E.GL_LIGHT0 + i, getattr(E, p))
    for face in ("GL_FRONT", "GL_BACK"):
        for p in MATERIAL_VECTORS[:4] + ("GL_SHININESS",):
            s[("glGetMaterialfv", face, p)] = _read(player, "glGetMaterialfv", getattr(E, face), getattr(E, p))
    for i in range(CLIP_PLANES):
        s[("glGetClipPlane", i)] = _read(player, "glGetClipPlane", E.GL_CLIP_PLANE0 + i)
    for u in range(UNITS):
        G.glActiveTexture(E.GL_TEXTURE0 + u)
        for p in ("GL_TEXTURE_ENV_MODE", "GL_TEXTURE_ENV_COLOR"):
            s[("glGetTexEnvfv", u, p)] = _read(player, "glGetTexEnvfv", E.GL_TEXTURE_ENV, getattr(E, p))
        for coord in ("GL_S", "GL_T", "GL_R", "GL_Q"):
            s[("glGetTexGeniv", u, coord)] = _read(player, "glGetTexGeniv", getattr(E, coord), E.GL_TEXTURE_GEN_MODE)
            for p in ("GL_OBJECT_PLANE", "GL_EYE_PLANE"):
                s[("glGetTexGenfv", u, coord, p)] = _read(player, "glGetTexGenfv", getattr(E, coord), getattr(E, p))
        for t in TEX_TARGETS:
            for p in list(TEX_PARAMS) + list(TEX_FLOAT_PARAMS) + ["GL_TEXTURE_BORDER_COLOR"]:
                if p == "GL_TEXTURE_WRAP_R" and t != "GL_TEXTURE_2D":
                    continue
                s[("glGetTexParameterfv", u, t, p)] = _read(player, "glGetTexParameterfv", getattr(E, t),
                                                            getattr(E, p))
        for t in ("GL_TEXTURE_1D", "GL_TEXTURE_2D"):
            for p in ("GL_TEXTURE_WIDTH", "GL_TEXTURE_HEIGHT", "GL_TEXTURE_BORDER", "GL_TEXTURE_INTERNAL_FORMAT"):
                s[("glGetTexLevelParameteriv", u, t, p)] = _read(player, "glGetTexLevelParameteriv", getattr(E, t), 0,
                                                                 getattr(E, p))
    G.glActiveTexture(E.GL_TEXTURE0)
    return s


MATRICES = ("GL_MODELVIEW0_MATRIX_EXT", "GL_MODELVIEW_MATRIX", "GL_PROJECTION_MATRIX", "GL_TEXTURE_MATRIX",
            "GL_TRANSPOSE_MODELVIEW_MATRIX", "GL_TRANSPOSE_PROJECTION_MATRIX", "GL_TRANSPOSE_TEXTURE_MATRIX")


def allowed(key, got, want, states=()):
    """The reason a state difference is kept, or None (see ALLOWED_DIFFERENCES); ``states`` are
    both sides' whole snapshots."""
    if key[0] == "glGetIntegerv" and key[1] in MATRICES:
        return ALLOWED_DIFFERENCES["integer matrices"]
    (_, vg), (_, vw) = got, want
    if key[1] in MATRICES and any(not math.isfinite(x) for s in states
                                  for x in s.get(("glGetFloatv", key[1]), (0, ()))[1]):
        return ALLOWED_DIFFERENCES["non-finite matrices"]
    if key[0] == "glGetBooleanv" and key[1] in MATRICES and len(states) == 2 and _same(
            *(s.get(("glGetFloatv", key[1]), (0, ())) for s in states)):
        return ALLOWED_DIFFERENCES["matrix booleans"]
    if key[1] in ("GL_POINT_SIZE", "GL_LINE_WIDTH") and len(states) == 2 and any(
            math.isnan(x) for x in states[1].get(("glGetFloatv", key[1]), (0, ()))[1]):
        return ALLOWED_DIFFERENCES["NaN sizes"]
    if key[0] == "glGetMaterialfv" and key[2] == "GL_SHININESS" and all(math.isnan(x) for x in vw):
        return ALLOWED_DIFFERENCES["NaN shininess"]
    if key[1] == "GL_CURRENT_TEXTURE_COORDS" and len(vg) == len(vw) == 4 and _same((0, vg[:1]), (0, vw[:1])) \
            and (tuple(vg[1:]) == (0.0, 0.0, 1.0) or tuple(vg[2:]) == (0.0, 1.0)):
        return ALLOWED_DIFFERENCES["shorter texture coordinates"]
    if key[0] == "glGetLightfv" and key[2] in LIGHT_SCALARS and vw and all(math.isnan(x) for x in vw):
        return ALLOWED_DIFFERENCES["NaN light scalars"]
    if key[0] == "glGetClipPlane" and not all(math.isfinite(x) for x in vw):
        return ALLOWED_DIFFERENCES["non-finite planes"]
    if str(key[1]).startswith("GL_CURRENT_RASTER") and len(states) == 2 and not all(
            math.isfinite(x) for x in states[1].get(("glGetFloatv", "GL_CURRENT_RASTER_POSITION"), (0, ()))[1]):
        return ALLOWED_DIFFERENCES["non-finite raster position"]
    if key[0] == "glGetTexLevelParameteriv" and key[3] == "GL_TEXTURE_INTERNAL_FORMAT" and vg == (1.0,):
        return ALLOWED_DIFFERENCES["empty level format"]
    return None


ALLOWED_DIFFERENCES = {
    "integer matrices": "glGetIntegerv of a matrix: GL 2.1 section 6.1.2 rounds matrix entries to the nearest "
                        "integer; Mesa maps them like colours (1.0 -> 2**31 - 1). softgl follows the spec.",
    "non-finite matrices": "a matrix holding NaN or inf: Mesa's affine fast paths skip the products that give "
                           "NaN (its bottom row stays 0 0 0 1), softgl multiplies every entry as GL 2.1 "
                           "section 2.11.2 writes it; GL defines no result for non-finite matrices.",
    "matrix booleans": "glGetBooleanv of a matrix whose glGetFloatv agrees within rounding: an entry ~1e-9 "
                       "in one and exactly 0 in the other reads TRUE against FALSE.",
    "non-finite planes": "a clip plane through a non-finite modelview inverse: Mesa's NaN or inf entries "
                         "against softgl's inf, NaN, or (where no inverse exists) the plane as given; GL "
                         "defines no result.",
    "negative first": "glDrawArrays with first < 0 is not fuzzed: Mesa sets no error and reads before the "
                      "array; softgl sets GL_INVALID_VALUE (GL 3.1's rule) rather than read outside client data.",
    "NaN sizes": "glPointSize(NaN) and glLineWidth(NaN): Mesa sets no error and stores NaN; softgl sets no "
                 "error and keeps the old size, so that no NaN reaches the rasterizer.",
    "NaN shininess": "glMaterialf(GL_SHININESS, NaN): Mesa stores NaN (its range check lets NaN through); "
                     "softgl keeps the old exponent so that no NaN reaches the lighting kernel.",
    "NaN light scalars": "glLightf(GL_CONSTANT_ATTENUATION (or another scalar), NaN): Mesa stores NaN (its "
                         "range checks let NaN through); softgl sets no error either and keeps the old value, "
                         "so that no NaN reaches the lighting kernel.",
    "shorter texture coordinates": "glTexCoord2f, glTexCoord1f, glTexCoord2f, glTexCoord1f: Mesa 22.3's "
                                   "immediate mode keeps the second call's t after the last (its attribute "
                                   "size, once grown back, is not shrunk); GL 2.1 section 2.7 sets t = 0, r = 0, "
                                   "q = 1 for glTexCoord1, as softgl does.",
    "legacy state": "glGet names Mesa answers that softgl does not keep (colour index, raster position, "
                    "accumulation buffer, selection and feedback, maps, pixel maps) are not fuzzed: softgl has "
                    "no calls that set them.",
    "non-finite raster position": "a raster position through a NaN or inf transform: Mesa's clip tests let "
                                  "NaN through and keep a valid NaN position; softgl marks it invalid (GL 2.1 "
                                  "section 2.13 defines no result) so that no NaN reaches glBitmap or "
                                  "glDrawPixels.",
    "empty level format": "GL_TEXTURE_INTERNAL_FORMAT of a level never specified: GL 2.1 table 6.19 gives 1, "
                          "Mesa answers GL_RGBA; softgl follows the spec.",
}


def _with_context(context):
    """The context of an answer as allowed() reads a snapshot: transposed matrices as well."""
    out = dict(context)
    for m in ("MODELVIEW", "PROJECTION", "TEXTURE"):
        out[("glGetFloatv", f"GL_TRANSPOSE_{m}_MATRIX")] = context[("glGetFloatv", f"GL_{m}_MATRIX")]
    out[("glGetFloatv", "GL_MODELVIEW0_MATRIX_EXT")] = context[("glGetFloatv", "GL_MODELVIEW_MATRIX")]
    return out


def _same(a, b):
    (ea, va), (eb, vb) = a, b
    if ea != eb or len(va) != len(vb):
        return False
    if va and isinstance(va[0], bytes):
        return va == vb
    x, y = np.array(va, np.float64), np.array(vb, np.float64)
    both_nan = np.isnan(x) & np.isnan(y)
    scale = max(1.0, float(np.nanmax(np.abs(np.where(np.isfinite(x), x, 0)), initial=0)))
    with np.errstate(invalid="ignore"):
        close = (x == y) | (np.abs(x - y) <= 1e-4 * scale)
    return bool(np.all(close | both_nan))


def play(impl, calls, names):
    """Play ``calls`` on ``impl`` ("softgl" or a conftest ``Mesa``): codes, snapshot, image, drew."""
    out = {}

    def draw(G, mesa):
        p = Player(G, mesa)
        p.prelude()
        codes = [p.step(n, a) for n, a in list(calls) + [("glEndList", ())]]
        out.update(codes=codes, state=snapshot(p, names), drew=p.drew, answers=p.answers, player=p)
        p.reset_pack()

    if impl == "softgl":
        from softgl import gl
        gl.create_context(SIZE, SIZE)
        gl.glViewport(0, 0, SIZE, SIZE)
        draw(gl, False)
        gl.glFinish()
        out["image"] = gl.read_image()
    else:
        out["image"] = impl.render(lambda G: draw(G, True), SIZE, SIZE)
    return out


def compare(calls, mesa, names):
    """The differences between softgl and Mesa on one sequence, as lines of text (none: agree).
    An exception leaving softgl propagates."""
    want = play(mesa, calls, names)
    got = play("softgl", calls, names)
    diffs = []
    steps = list(calls) + [("glEndList", ())]
    for i, (g, w) in enumerate(zip(got["codes"], want["codes"])):
        if g != w:
            diffs.append(f"call {i} {steps[i]}: softgl {hex(g)}, mesa {hex(w)}")
    for (k, g, cg), (_, w, cw) in zip(got["answers"], want["answers"]):
        if not _same(g, w) and not allowed(k, g, w, (_with_context(cg), _with_context(cw))):
            diffs.append(f"answer {k}: softgl {g}, mesa {w}")
    for k, w in want["state"].items():
        g = got["state"][k]
        if not _same(g, w) and not allowed(k, g, w, (got["state"], want["state"])):
            diffs.append(f"state {k}: softgl {g}, mesa {w}")
    if want["drew"]:
        # over the pixels either side draws; a random sequence may draw nothing visible
        # (degenerate or clipped primitives), and then both images are the background alone
        a = agreement(want["image"], got["image"])
        if a.drawn and a.share < 0.995:
            diffs.append(f"image: {a.share:.1%} of the {a.drawn} drawn pixels within 2/255, "
                         f"max difference {a.max_difference}")
    return diffs


def quiet():
    """NaN arithmetic is the point: keep numpy's warnings out of the output."""
    import warnings
    warnings.simplefilter("ignore", RuntimeWarning)
    os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")
