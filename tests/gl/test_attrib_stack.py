"""glPushAttrib/glPopAttrib and glPushClientAttrib/glPopClientAttrib against Mesa's glGet answers.

Each round trip sets state A, pushes one group, sets state B everywhere, pops, then queries
everything on Mesa and on softgl: the group's state must be A again and the rest B, as Mesa has it.
"""
import numpy as np
import pytest

GROUPS = ["GL_CURRENT_BIT", "GL_POINT_BIT", "GL_LINE_BIT", "GL_POLYGON_BIT", "GL_POLYGON_STIPPLE_BIT",
          "GL_PIXEL_MODE_BIT", "GL_LIGHTING_BIT", "GL_FOG_BIT", "GL_DEPTH_BUFFER_BIT", "GL_ACCUM_BUFFER_BIT",
          "GL_STENCIL_BUFFER_BIT", "GL_VIEWPORT_BIT", "GL_TRANSFORM_BIT", "GL_ENABLE_BIT", "GL_COLOR_BUFFER_BIT",
          "GL_HINT_BIT", "GL_EVAL_BIT", "GL_LIST_BIT", "GL_TEXTURE_BIT", "GL_SCISSOR_BIT", "GL_MULTISAMPLE_BIT",
          "GL_ALL_ATTRIB_BITS"]

CAPS = ["GL_POINT_SMOOTH", "GL_LINE_SMOOTH", "GL_LINE_STIPPLE", "GL_CULL_FACE", "GL_POLYGON_OFFSET_FILL",
        "GL_POLYGON_OFFSET_LINE", "GL_POLYGON_STIPPLE", "GL_POLYGON_SMOOTH", "GL_LIGHTING", "GL_LIGHT1", "GL_FOG",
        "GL_DEPTH_TEST", "GL_STENCIL_TEST", "GL_NORMALIZE", "GL_RESCALE_NORMAL", "GL_CLIP_PLANE0", "GL_ALPHA_TEST",
        "GL_BLEND", "GL_DITHER", "GL_COLOR_LOGIC_OP", "GL_MAP1_VERTEX_3", "GL_MAP2_COLOR_4", "GL_AUTO_NORMAL",
        "GL_TEXTURE_2D", "GL_TEXTURE_GEN_S", "GL_SCISSOR_TEST", "GL_MULTISAMPLE", "GL_COLOR_MATERIAL"]

VALUES = ["GL_CURRENT_COLOR", "GL_CURRENT_NORMAL", "GL_CURRENT_TEXTURE_COORDS", "GL_EDGE_FLAG", "GL_POINT_SIZE",
          "GL_LINE_WIDTH", "GL_LINE_STIPPLE_PATTERN", "GL_LINE_STIPPLE_REPEAT", "GL_CULL_FACE_MODE", "GL_FRONT_FACE",
          "GL_POLYGON_MODE", "GL_POLYGON_OFFSET_FACTOR", "GL_POLYGON_OFFSET_UNITS", "GL_LIGHT_MODEL_AMBIENT",
          "GL_LIGHT_MODEL_TWO_SIDE", "GL_LIGHT_MODEL_LOCAL_VIEWER", "GL_SHADE_MODEL", "GL_COLOR_MATERIAL_FACE",
          "GL_COLOR_MATERIAL_PARAMETER", "GL_FOG_MODE", "GL_FOG_DENSITY", "GL_FOG_START", "GL_FOG_END",
          "GL_FOG_COLOR", "GL_DEPTH_FUNC", "GL_DEPTH_CLEAR_VALUE", "GL_DEPTH_WRITEMASK", "GL_STENCIL_FUNC",
          "GL_STENCIL_REF", "GL_STENCIL_VALUE_MASK", "GL_STENCIL_FAIL", "GL_STENCIL_PASS_DEPTH_FAIL",
          "GL_STENCIL_PASS_DEPTH_PASS", "GL_STENCIL_WRITEMASK", "GL_STENCIL_CLEAR_VALUE", "GL_VIEWPORT",
          "GL_DEPTH_RANGE", "GL_MATRIX_MODE", "GL_ALPHA_TEST_FUNC", "GL_ALPHA_TEST_REF", "GL_BLEND_SRC",
          "GL_BLEND_DST", "GL_BLEND_COLOR", "GL_COLOR_CLEAR_VALUE", "GL_COLOR_WRITEMASK", "GL_FOG_HINT",
          "GL_PERSPECTIVE_CORRECTION_HINT", "GL_MAP1_GRID_DOMAIN", "GL_MAP1_GRID_SEGMENTS", "GL_MAP2_GRID_DOMAIN",
          "GL_MAP2_GRID_SEGMENTS", "GL_LIST_BASE", "GL_TEXTURE_BINDING_2D", "GL_SCISSOR_BOX",
          "GL_ATTRIB_STACK_DEPTH"]


def set_state(gl, k, tex):
    """Two full sets of non-default state, k = 0 or 1."""
    a, b = (0.25, 0.75) if k == 0 else (0.6, 0.1)
    on = gl.glEnable if k == 0 else gl.glDisable
    off = gl.glDisable if k == 0 else gl.glEnable
    for cap in ("GL_POINT_SMOOTH", "GL_LINE_STIPPLE", "GL_CULL_FACE", "GL_POLYGON_OFFSET_FILL", "GL_LIGHTING",
                "GL_FOG", "GL_STENCIL_TEST", "GL_NORMALIZE", "GL_CLIP_PLANE0", "GL_BLEND", "GL_MAP1_VERTEX_3",
                "GL_AUTO_NORMAL", "GL_TEXTURE_2D", "GL_SCISSOR_TEST", "GL_POLYGON_STIPPLE"):
        on(getattr(gl, cap))
    for cap in ("GL_LINE_SMOOTH", "GL_POLYGON_OFFSET_LINE", "GL_LIGHT1", "GL_DEPTH_TEST", "GL_RESCALE_NORMAL",
                "GL_ALPHA_TEST", "GL_DITHER", "GL_MAP2_COLOR_4", "GL_TEXTURE_GEN_S", "GL_MULTISAMPLE",
                "GL_POLYGON_SMOOTH", "GL_COLOR_LOGIC_OP"):
        off(getattr(gl, cap))
    # current
    gl.glColor4f(a, b, a * b, 0.5 + a / 2)
    gl.glNormal3f(a, -b, 1.0)
    gl.glTexCoord4f(a, b, 0.5, 1.0 + a)
    gl.glEdgeFlag(k == 0)
    # point, line, polygon
    gl.glPointSize(2.0 + 3 * k)
    gl.glLineWidth(3.0 - k)
    gl.glLineStipple(2 + k, 0xF0F0 ^ (0x0FF0 * k))
    gl.glCullFace((gl.GL_FRONT, gl.GL_FRONT_AND_BACK)[k])
    gl.glFrontFace((gl.GL_CW, gl.GL_CCW)[k])
    gl.glPolygonMode(gl.GL_FRONT, (gl.GL_LINE, gl.GL_POINT)[k])
    gl.glPolygonMode(gl.GL_BACK, (gl.GL_POINT, gl.GL_FILL)[k])
    gl.glPolygonOffset(a, b * 4)
    gl.glPolygonStipple(bytes((i * (3 + 2 * k)) & 0xFF for i in range(128)))
    # lighting
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE, (a, b, 0.5, 1.0))
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, (1.0, a, b, 0.0))
    gl.glLightf(gl.GL_LIGHT1, gl.GL_SPOT_CUTOFF, 30.0 + 20 * k)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (b, a, 0.3, 1.0))
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 10.0 + 50 * k)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (a, a, b, 1.0))
    gl.glLightModelf(gl.GL_LIGHT_MODEL_TWO_SIDE, float(k == 0))
    gl.glLightModelf(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, float(k == 1))
    gl.glShadeModel((gl.GL_FLAT, gl.GL_SMOOTH)[k])
    gl.glColorMaterial((gl.GL_BACK, gl.GL_FRONT)[k], (gl.GL_SPECULAR, gl.GL_EMISSION)[k])
    # fog
    gl.glFogf(gl.GL_FOG_MODE, (gl.GL_LINEAR, gl.GL_EXP2)[k])
    gl.glFogf(gl.GL_FOG_DENSITY, 0.5 + k)
    gl.glFogf(gl.GL_FOG_START, a)
    gl.glFogf(gl.GL_FOG_END, 5.0 + b)
    gl.glFogfv(gl.GL_FOG_COLOR, (a, b, 0.5, 1.0))
    # depth, stencil
    gl.glDepthFunc((gl.GL_GREATER, gl.GL_LEQUAL)[k])
    gl.glClearDepth(a)
    gl.glDepthMask(k == 1)
    gl.glStencilFunc((gl.GL_EQUAL, gl.GL_GEQUAL)[k], 3 + k, 0x0F | (k << 6))
    gl.glStencilOp((gl.GL_INCR, gl.GL_ZERO)[k], (gl.GL_DECR, gl.GL_INVERT)[k], (gl.GL_REPLACE, gl.GL_INCR)[k])
    gl.glStencilMask(0x3C + k)
    gl.glClearStencil(5 + k)
    # viewport, transform
    gl.glViewport(1 + k, 2, 20 - k, 10 + k)
    gl.glDepthRange(a / 2, 1.0 - b / 4)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glClipPlane(gl.GL_CLIP_PLANE0, (a, 1.0, b, -0.5))
    gl.glMatrixMode((gl.GL_PROJECTION, gl.GL_TEXTURE)[k])
    # colour buffer
    gl.glAlphaFunc((gl.GL_GREATER, gl.GL_NOTEQUAL)[k], a)
    gl.glBlendFunc((gl.GL_SRC_ALPHA, gl.GL_ONE)[k], (gl.GL_ONE_MINUS_SRC_ALPHA, gl.GL_DST_COLOR)[k])
    gl.glBlendColor(a, b, 0.5, 1.0)
    gl.glClearColor(b, a, 0.25, 1.0)
    gl.glColorMask(True, k == 0, True, k == 1)
    # hints, evaluators, lists
    gl.glHint(gl.GL_FOG_HINT, (gl.GL_NICEST, gl.GL_FASTEST)[k])
    gl.glHint(gl.GL_PERSPECTIVE_CORRECTION_HINT, (gl.GL_FASTEST, gl.GL_NICEST)[k])
    gl.glMapGrid1f(4 + k, a, 2.0 + b)
    gl.glMapGrid2f(3 + k, a, 1.0, 5 - k, 0.0, b)
    gl.glListBase(7 + 3 * k)
    # texture: binding, object parameters, environment, texgen
    gl.glBindTexture(gl.GL_TEXTURE_2D, tex[k])
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, (gl.GL_NEAREST, gl.GL_LINEAR)[k])
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_S, (gl.GL_CLAMP_TO_EDGE, gl.GL_MIRRORED_REPEAT)[k])
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, (gl.GL_DECAL, gl.GL_ADD)[k])
    gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, (a, b, 0.0, 1.0))
    gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, (gl.GL_OBJECT_LINEAR, gl.GL_SPHERE_MAP)[k])
    # scissor
    gl.glScissor(3 - k, 4, 10 + k, 12 - k)


def query(gl, stipple_getter):
    out = {}
    for name in VALUES:
        out[name] = np.atleast_1d(np.asarray(gl.glGetFloatv(getattr(gl, name)), np.float64)).reshape(-1)
    for name in CAPS:
        out["enabled " + name] = bool(gl.glIsEnabled(getattr(gl, name)))
    for pname in ("GL_DIFFUSE", "GL_POSITION", "GL_SPOT_CUTOFF"):
        out["light1 " + pname] = np.atleast_1d(np.asarray(gl.glGetLightfv(gl.GL_LIGHT1, getattr(gl, pname)), float))
    out["clip plane 0"] = np.asarray(gl.glGetClipPlane(gl.GL_CLIP_PLANE0), float).reshape(-1)
    out["env mode"] = np.atleast_1d(np.asarray(gl.glGetTexEnviv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE), float))
    out["env colour"] = np.asarray(gl.glGetTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR), float).reshape(-1)
    out["texgen s"] = np.atleast_1d(np.asarray(gl.glGetTexGeniv(gl.GL_S, gl.GL_TEXTURE_GEN_MODE), float))
    for pname in ("GL_TEXTURE_MIN_FILTER", "GL_TEXTURE_WRAP_S"):
        out["tex " + pname] = np.atleast_1d(np.asarray(
            gl.glGetTexParameteriv(gl.GL_TEXTURE_2D, getattr(gl, pname)), float))
    out["polygon stipple"] = stipple_getter(gl)
    out["error"] = int(gl.glGetError())
    return out


def _mesa_stipple(gl):
    import ctypes
    from OpenGL.raw.GL.VERSION.GL_1_0 import glGetPolygonStipple   # PyOpenGL's wrapper fails on it
    buf = (ctypes.c_ubyte * 128)()
    glGetPolygonStipple(buf)
    return bytes(buf)


def _softgl_stipple(gl):
    return gl.glGetPolygonStipple().tobytes()


def run_both(mesa, program):
    """``program(gl)`` on Mesa and on softgl; returns both results."""
    from softgl import gl as sgl
    got = {}
    mesa.render(lambda GL: got.__setitem__("mesa", program(GL, _mesa_stipple)), 24, 24)
    sgl.create_context(24, 24)
    got["softgl"] = program(sgl, _softgl_stipple)
    return got["mesa"], got["softgl"]


def assert_same_state(ref, mine):
    assert ref.keys() == mine.keys()
    wrong = []
    for key in ref:
        a, b = ref[key], mine[key]
        if isinstance(a, np.ndarray):
            same = a.shape == b.shape and np.allclose(a, b, atol=1e-6)
        else:
            same = a == b
        if not same:
            wrong.append(f"{key}: Mesa {a}, softgl {b}")
    assert not wrong, "state differs from Mesa's:\n" + "\n".join(wrong)


@pytest.mark.parametrize("group", GROUPS)
def test_push_pop_round_trip(mesa, group):
    def program(gl, stipple):
        tex = list(gl.glGenTextures(2))
        for t in tex:
            gl.glBindTexture(gl.GL_TEXTURE_2D, t)
        set_state(gl, 0, tex)
        gl.glPushAttrib(getattr(gl, group))
        set_state(gl, 1, tex)
        gl.glPopAttrib()
        return query(gl, stipple)
    ref, mine = run_both(mesa, program)
    assert ref["error"] == 0
    assert_same_state(ref, mine)


def test_nested_groups_restore_in_order(mesa):
    # not GL_CURRENT_BIT: Mesa 22 restores the current values of the outer of two nested pushes
    # wrongly (its vbo module's copy of them wins), so neither side's answer would mean much
    def program(gl, stipple):
        tex = list(gl.glGenTextures(2))
        set_state(gl, 0, tex)
        gl.glPushAttrib(gl.GL_LIGHTING_BIT | gl.GL_FOG_BIT)
        set_state(gl, 1, tex)
        gl.glPushAttrib(gl.GL_ENABLE_BIT | gl.GL_POLYGON_BIT | gl.GL_TEXTURE_BIT)
        set_state(gl, 0, tex)
        gl.glPopAttrib()
        mid = query(gl, stipple)
        gl.glPopAttrib()
        return {**{"mid " + k: v for k, v in mid.items()}, **query(gl, stipple)}
    ref, mine = run_both(mesa, program)
    assert_same_state(ref, mine)


def test_material_and_enables(mesa):
    """GL_LIGHTING_BIT restores the material; GL_ENABLE_BIT leaves the lights' enables as they
    are, as Mesa 22 does (GL_LIGHTING_BIT restores those)."""
    def program(gl, stipple):
        out = []
        for mask in (gl.GL_LIGHTING_BIT, gl.GL_ALL_ATTRIB_BITS, gl.GL_POINT_BIT):
            gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 10.0)
            gl.glMaterialfv(gl.GL_BACK, gl.GL_AMBIENT, (0.1, 0.2, 0.3, 1.0))
            gl.glPushAttrib(mask)
            gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 60.0)
            gl.glMaterialfv(gl.GL_BACK, gl.GL_AMBIENT, (0.5, 0.6, 0.7, 1.0))
            gl.glPopAttrib()
            out += [float(gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_SHININESS))]
            out += [float(v) for v in gl.glGetMaterialfv(gl.GL_BACK, gl.GL_AMBIENT)]
        for mask in (gl.GL_ENABLE_BIT, gl.GL_LIGHTING_BIT, gl.GL_ENABLE_BIT | gl.GL_LIGHTING_BIT):
            for first in (True, False):
                for cap in (gl.GL_LIGHT0, gl.GL_LIGHT5, gl.GL_LIGHTING, gl.GL_CLIP_PLANE2):
                    (gl.glEnable if first else gl.glDisable)(cap)
                    gl.glPushAttrib(mask)
                    (gl.glDisable if first else gl.glEnable)(cap)
                    gl.glPopAttrib()
                    out.append(bool(gl.glIsEnabled(cap)))
        return out
    ref, mine = run_both(mesa, program)
    assert mine == ref


def error_of(gl, name, *args):
    """The GL error a call sets (PyOpenGL raises it on Mesa; softgl records it)."""
    try:
        getattr(gl, name)(*args)
    except Exception as e:  # PyOpenGL's GLError
        return int(e.err)
    return int(gl.glGetError())


def test_stack_depths_overflow_underflow_and_lists(mesa):
    def program(gl, stipple):
        out = [int(gl.glGetIntegerv(gl.GL_MAX_ATTRIB_STACK_DEPTH)),
               int(gl.glGetIntegerv(gl.GL_MAX_CLIENT_ATTRIB_STACK_DEPTH))]
        out.append(int(gl.glGetError()))
        out.append(error_of(gl, "glPopAttrib"))                                   # underflow
        out.append(error_of(gl, "glPopClientAttrib"))
        for _ in range(16):
            gl.glPushAttrib(gl.GL_CURRENT_BIT)
            gl.glPushClientAttrib(gl.GL_CLIENT_PIXEL_STORE_BIT)
        out.append(int(gl.glGetError()))
        out += [int(gl.glGetIntegerv(gl.GL_ATTRIB_STACK_DEPTH)), int(gl.glGetIntegerv(gl.GL_CLIENT_ATTRIB_STACK_DEPTH))]
        out.append(error_of(gl, "glPushAttrib", gl.GL_CURRENT_BIT))               # overflow
        out.append(error_of(gl, "glPushClientAttrib", gl.GL_CLIENT_PIXEL_STORE_BIT))
        for _ in range(16):
            gl.glPopAttrib()
            gl.glPopClientAttrib()
        # in a display list: push and pop are recorded and run when called
        lst = gl.glGenLists(1)
        gl.glColor3f(0.1, 0.2, 0.3)
        gl.glNewList(lst, gl.GL_COMPILE)
        gl.glPushAttrib(gl.GL_CURRENT_BIT)
        gl.glColor3f(0.9, 0.8, 0.7)
        gl.glEndList()
        out.append(int(gl.glGetIntegerv(gl.GL_ATTRIB_STACK_DEPTH)))
        gl.glCallList(lst)
        out.append(int(gl.glGetIntegerv(gl.GL_ATTRIB_STACK_DEPTH)))
        out += [float(v) for v in gl.glGetFloatv(gl.GL_CURRENT_COLOR)]
        gl.glPopAttrib()
        out += [float(v) for v in gl.glGetFloatv(gl.GL_CURRENT_COLOR)]
        out.append(int(gl.glGetError()))
        gl.glBegin(gl.GL_POINTS)
        gl.glPushAttrib(gl.GL_CURRENT_BIT)                 # not between glBegin and glEnd
        try:
            gl.glEnd()
        except Exception as e:                             # PyOpenGL checks at glEnd
            out.append(int(e.err))
        else:
            out.append(int(gl.glGetError()))
        return out
    ref, mine = run_both(mesa, program)
    assert np.allclose(mine, ref, atol=1e-6), (mine, ref)


def test_client_attrib_round_trip(mesa):
    verts = np.arange(12, dtype=np.float32)

    def program(gl, stipple):
        out = []

        def snapshot():
            out.extend([int(gl.glGetIntegerv(gl.GL_UNPACK_ALIGNMENT)), int(gl.glGetIntegerv(gl.GL_PACK_ALIGNMENT)),
                        int(gl.glGetIntegerv(gl.GL_UNPACK_ROW_LENGTH)), bool(gl.glIsEnabled(gl.GL_VERTEX_ARRAY)),
                        bool(gl.glIsEnabled(gl.GL_COLOR_ARRAY)), int(gl.glGetIntegerv(gl.GL_CLIENT_ACTIVE_TEXTURE)),
                        int(gl.glGetError())])
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 2)
        gl.glPixelStorei(gl.GL_UNPACK_ROW_LENGTH, 5)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, verts)
        for mask in ("GL_CLIENT_PIXEL_STORE_BIT", "GL_CLIENT_VERTEX_ARRAY_BIT", "GL_CLIENT_ALL_ATTRIB_BITS"):
            gl.glPushClientAttrib(getattr(gl, mask))
            gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 8)
            gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
            gl.glPixelStorei(gl.GL_UNPACK_ROW_LENGTH, 9)
            gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
            gl.glEnableClientState(gl.GL_COLOR_ARRAY)
            gl.glClientActiveTexture(gl.GL_TEXTURE1)
            snapshot()
            gl.glPopClientAttrib()
            snapshot()
            gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 4)
            gl.glDisableClientState(gl.GL_COLOR_ARRAY)
            gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
            gl.glClientActiveTexture(gl.GL_TEXTURE0)
            gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 2)
            gl.glPixelStorei(gl.GL_UNPACK_ROW_LENGTH, 5)
        return out
    ref, mine = run_both(mesa, program)
    assert mine == ref
