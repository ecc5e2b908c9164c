"""The per-fragment operations against Mesa llvmpipe: alpha test, stencil, blending
(every factor, equation, constant colour, separate functions), in GL's order."""
import pytest

from .texture_programs import pattern, make_texture, ortho, quad

FACTORS = ["GL_ZERO", "GL_ONE", "GL_SRC_COLOR", "GL_ONE_MINUS_SRC_COLOR", "GL_DST_COLOR", "GL_ONE_MINUS_DST_COLOR",
           "GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA", "GL_DST_ALPHA", "GL_ONE_MINUS_DST_ALPHA", "GL_CONSTANT_COLOR",
           "GL_ONE_MINUS_CONSTANT_COLOR", "GL_CONSTANT_ALPHA", "GL_ONE_MINUS_CONSTANT_ALPHA", "GL_SRC_ALPHA_SATURATE"]
FUNCS = ["GL_NEVER", "GL_LESS", "GL_EQUAL", "GL_LEQUAL", "GL_GREATER", "GL_NOTEQUAL", "GL_GEQUAL", "GL_ALWAYS"]


def background(gl):
    """A destination with varying colour and alpha to blend onto."""
    ortho(gl, clear=(0.0, 0.0, 0.0))
    gl.glBegin(gl.GL_QUADS)
    gl.glColor4f(0.9, 0.1, 0.2, 0.1); gl.glVertex2f(0, 0)
    gl.glColor4f(0.1, 0.8, 0.3, 0.5); gl.glVertex2f(1, 0)
    gl.glColor4f(0.2, 0.3, 0.9, 0.9); gl.glVertex2f(1, 1)
    gl.glColor4f(0.7, 0.7, 0.1, 1.0); gl.glVertex2f(0, 1)
    gl.glEnd()


def source_quad(gl):
    gl.glBegin(gl.GL_QUADS)
    gl.glColor4f(0.2, 0.9, 0.6, 0.0); gl.glVertex2f(0.05, 0.05)
    gl.glColor4f(0.8, 0.4, 0.1, 0.7); gl.glVertex2f(0.95, 0.05)
    gl.glColor4f(0.5, 0.1, 0.9, 1.0); gl.glVertex2f(0.95, 0.95)
    gl.glColor4f(0.9, 0.9, 0.9, 0.3); gl.glVertex2f(0.05, 0.95)
    gl.glEnd()


@pytest.mark.parametrize("src", FACTORS)
def test_blend_source_factors(compare, src):
    def draw(gl):
        background(gl)
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendColor(0.3, 0.6, 0.9, 0.4)
        gl.glBlendFunc(getattr(gl, src), gl.GL_ONE_MINUS_SRC_ALPHA)
        source_quad(gl)
    compare(draw, 64, 48)


@pytest.mark.parametrize("dst", FACTORS[:-1])
def test_blend_destination_factors(compare, dst):
    def draw(gl):
        background(gl)
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendColor(0.3, 0.6, 0.9, 0.4)
        gl.glBlendFunc(gl.GL_SRC_ALPHA, getattr(gl, dst))
        source_quad(gl)
    compare(draw, 64, 48)


@pytest.mark.parametrize("eq", ["GL_FUNC_ADD", "GL_FUNC_SUBTRACT", "GL_FUNC_REVERSE_SUBTRACT", "GL_MIN", "GL_MAX"])
def test_blend_equations(compare, eq):
    def draw(gl):
        background(gl)
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendEquation(getattr(gl, eq))
        gl.glBlendFunc(gl.GL_ONE, gl.GL_ONE)
        source_quad(gl)
    compare(draw, 64, 48)


def test_blend_func_and_equation_separate(compare):
    def draw(gl):
        background(gl)
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFuncSeparate(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA, gl.GL_ONE, gl.GL_ZERO)
        gl.glBlendEquationSeparate(gl.GL_FUNC_ADD, gl.GL_MAX)
        source_quad(gl)
        # the framebuffer's alpha, made visible
        gl.glBlendFuncSeparate(gl.GL_DST_ALPHA, gl.GL_ZERO, gl.GL_ZERO, gl.GL_ONE)
        gl.glBlendEquation(gl.GL_FUNC_ADD)
        gl.glColor4f(1, 1, 1, 1)
        gl.glRectf(0.5, 0.0, 1.0, 1.0)
    compare(draw, 64, 48)


@pytest.mark.parametrize("func", FUNCS)
def test_alpha_test_functions_on_texture_alpha(compare, func):
    def draw(gl):
        ortho(gl, clear=(0.2, 0.1, 0.3))
        gl.glEnable(gl.GL_ALPHA_TEST)
        # a texel alpha for EQUAL and NOTEQUAL, between the two alphas for the others
        gl.glAlphaFunc(getattr(gl, func), 64 / 255 if func in ("GL_EQUAL", "GL_NOTEQUAL") else 0.6)
        gl.glEnable(gl.GL_TEXTURE_2D)
        make_texture(gl, pattern(6, 6, 3))
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
        quad(gl, 0.05, 0.05, 0.95, 0.95)
    compare(draw, 64, 48, allow_blank=func == "GL_NEVER")


# alphas each side of where 0.5 and 0.3 round to 8 bits (x 255: 127.5 -> 128, 76.5 -> 76)
NEAR_THRESHOLD = (0.4990, 0.5, 0.5009, 0.5020, 0.5039, 0.5040, 0.2950, 0.2980, 0.2995, 0.3, 0.3010)


@pytest.mark.parametrize("func, ref", [("GL_GREATER", 0.5), ("GL_EQUAL", 0.5), ("GL_LESS", 0.3), ("GL_GEQUAL", 0.3)])
def test_alpha_test_compares_in_8_bits(compare, func, ref):
    """llvmpipe rounds the fragment's alpha and the reference to unorm8 (half to even) before
    comparing: alpha 0.5009 is not GREATER than 0.5 (both 128), 0.504 (129) is."""
    def draw(gl):
        ortho(gl, x1=len(NEAR_THRESHOLD), clear=(0.0, 0.0, 0.0))
        gl.glEnable(gl.GL_ALPHA_TEST)
        gl.glAlphaFunc(getattr(gl, func), ref)
        for k, alpha in enumerate(NEAR_THRESHOLD):
            gl.glColor4f(1.0, 1.0, 1.0, alpha)
            gl.glRectf(k, 0, k + 1, 1)
    compare(draw, 8 * len(NEAR_THRESHOLD), 8)


@pytest.mark.parametrize("func", FUNCS)
def test_stencil_functions(compare, func):
    def draw(gl):
        ortho(gl, clear=(0.0, 0.0, 0.0))
        gl.glClearStencil(3)
        gl.glClear(gl.GL_STENCIL_BUFFER_BIT)
        gl.glEnable(gl.GL_STENCIL_TEST)
        # write 5 into a disk-ish region, then draw where the test against 4 passes
        gl.glStencilFunc(gl.GL_ALWAYS, 5, 0xFF)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_REPLACE)
        gl.glColorMask(False, False, False, False)
        gl.glBegin(gl.GL_TRIANGLE_FAN)
        gl.glVertex2f(0.5, 0.5)
        for k in range(9):
            import math
            gl.glVertex2f(0.5 + 0.4 * math.cos(k * math.pi / 4), 0.5 + 0.4 * math.sin(k * math.pi / 4))
        gl.glEnd()
        gl.glColorMask(True, True, True, True)
        gl.glStencilFunc(getattr(gl, func), 4, 0x06)   # 5 & 6 == 4, 3 & 6 == 2
        gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_KEEP)
        source_quad(gl)
    compare(draw, 64, 48, allow_blank=func in ("GL_NEVER", "GL_LESS"))   # 4 < masked value: none


@pytest.mark.parametrize("op", ["GL_KEEP", "GL_ZERO", "GL_REPLACE", "GL_INCR", "GL_DECR", "GL_INVERT",
                                "GL_INCR_WRAP", "GL_DECR_WRAP"])
def test_stencil_operations_and_masks(compare, op):
    def draw(gl):
        ortho(gl, clear=(0.0, 0.0, 0.0))
        gl.glClearStencil(0xFE)
        gl.glClear(gl.GL_STENCIL_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glStencilMask(0x7F)
        # overlapping quads: stencil pass, depth fail and depth pass all happen
        gl.glStencilFunc(gl.GL_ALWAYS, 0x2A, 0xFF)
        gl.glStencilOp(getattr(gl, op), getattr(gl, op), getattr(gl, op))
        gl.glColor3f(0.3, 0.3, 0.3)
        for k in range(3):
            gl.glRectf(0.1 + 0.2 * k, 0.1, 0.5 + 0.2 * k, 0.9)
        gl.glDisable(gl.GL_DEPTH_TEST)
        gl.glStencilMask(0xFF)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_KEEP)
        # show the stencil value: one band per value range
        for k, (lo, colour) in enumerate(((0x00, (1, 0, 0)), (0x40, (0, 1, 0)), (0x7E, (0, 0, 1)), (0xFD, (1, 1, 0)))):
            gl.glStencilFunc(gl.GL_LEQUAL, lo, 0xFF)
            gl.glColor3f(*colour)
            gl.glRectf(0, 0.25 * k, 1, 0.25 * k + 0.25)
    compare(draw, 64, 48)


def test_fragment_order_alpha_before_stencil_before_depth(compare):
    def draw(gl):
        ortho(gl, clear=(0.0, 0.0, 0.0))
        gl.glClear(gl.GL_STENCIL_BUFFER_BIT)
        gl.glEnable(gl.GL_ALPHA_TEST)
        gl.glAlphaFunc(gl.GL_GREATER, 0.5)
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilFunc(gl.GL_ALWAYS, 1, 0xFF)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_INCR)
        gl.glEnable(gl.GL_DEPTH_TEST)
        source_quad(gl)      # fragments that fail the alpha test leave the stencil alone
        gl.glDisable(gl.GL_ALPHA_TEST)
        gl.glDisable(gl.GL_DEPTH_TEST)
        gl.glStencilFunc(gl.GL_EQUAL, 1, 0xFF)
        gl.glColor3f(1, 1, 1)
        gl.glRectf(0, 0, 1, 1)
    compare(draw, 64, 48)


@pytest.mark.parametrize("func", ["GL_LEQUAL", "GL_EQUAL", "GL_LESS"])
@pytest.mark.parametrize("offset", [False, True])
def test_depth_pre_pass(compare, func, offset):
    """A depth-only pass (all colour channels masked: the rasterizer's depth-only mode) of two
    crossing tilted quads, then the colour drawn against that depth: EQUAL and LEQUAL draw the
    nearest surface, LESS nothing; with an offset pushing the pre-pass away, LESS and LEQUAL
    draw it and EQUAL nothing."""
    def quads(gl, c1, c2):
        gl.glBegin(gl.GL_QUADS)
        gl.glColor3f(*c1)
        gl.glVertex3f(0.05, 0.1, -0.2); gl.glVertex3f(0.9, 0.1, 0.6); gl.glVertex3f(0.9, 0.8, 0.6); gl.glVertex3f(0.05, 0.8, -0.2)
        gl.glColor3f(*c2)
        gl.glVertex3f(0.1, 0.2, 0.5); gl.glVertex3f(0.95, 0.2, -0.4); gl.glVertex3f(0.95, 0.95, -0.4); gl.glVertex3f(0.1, 0.95, 0.5)
        gl.glEnd()

    def draw(gl):
        ortho(gl, clear=(0.0, 0.0, 0.0))
        gl.glClear(gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glColorMask(False, False, False, False)
        if offset:
            gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
            gl.glPolygonOffset(2.0, 4.0)
        quads(gl, (1, 1, 1), (1, 1, 1))
        gl.glDisable(gl.GL_POLYGON_OFFSET_FILL)
        gl.glColorMask(True, True, True, True)
        gl.glDepthFunc(getattr(gl, func))
        quads(gl, (1.0, 0.5, 0.0), (0.0, 0.6, 1.0))
    compare(draw, 64, 48, allow_blank=func == ("GL_EQUAL" if offset else "GL_LESS"))
