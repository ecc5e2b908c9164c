"""softgl.core.fragment against GL's formulas, through rasterize_triangles on a Framebuffer:
blend equations and factors (GL 2.1 section 4.1.8, table 4.2), fog factors (eq. 3.16-3.18,
per fragment), the depth comparisons (section 4.1.6) and the float -> 8-bit conversion
(llvmpipe's: clamp, times 255 in float32, rounded half to even)."""
import math

import numpy as np
import pytest

from softgl.core import framebuffer, fragment, rasterizer, state as S, varyings as V
from softgl.core.texture import pack_units

W, H = 8, 6
NO_TEXTURES = pack_units([])[:4]
QUAD = np.array([[0, 1, 2], [0, 2, 3]], np.int32)


def _unorm8(v):
    """The 8-bit value of ``v`` as GL's conversion with llvmpipe's rounding gives it."""
    v = np.clip(np.nan_to_num(np.asarray(v, np.float64)), 0.0, 1.0)
    return np.rint(v.astype(np.float32) * np.float32(255.0)).astype(int)


def _draw(fb, raster, colour=(1.0, 1.0, 1.0, 1.0), z=0.5, fog=(0.0, 0.0)):
    """A quad over the whole framebuffer in ``colour`` at window depth ``z``; its fog
    distance runs from fog[0] at x = 0 to fog[1] at x = W."""
    win = np.array([[0, 0, z, 1], [W, 0, z, 1], [W, H, z, 1], [0, H, z, 1]], np.float64)
    var = np.zeros((4, V.varying_width(False, 0)[0]))
    var[:, V.V_FRONT:V.V_FRONT + 4] = colour
    var[:, V.V_FOG] = [fog[0], fog[1], fog[1], fog[0]]
    raster.clip_rect = (0, 0, W, H)
    ist, fst = raster.pack()
    rasterizer.rasterize_triangles(fb, win, var, QUAD, np.full(2, 3, np.int32), ist, fst, NO_TEXTURES)


def _filled(rgba8):
    fb = framebuffer.Framebuffer(W, H)
    fb.color[...] = rgba8
    return fb


SRC = np.array([0.62, 0.27, 0.81, 0.35])
DST8 = np.array([40, 200, 120, 180])
CONST = np.array([0.3, 0.6, 0.9, 0.45])


def _factor(f, s, d, c):
    """GL 2.1 table 4.2: the RGBA factor ``f`` for source s, destination d, constant c."""
    one = np.ones(4)
    table = {
        S.BF_ZERO: 0 * one, S.BF_ONE: one, S.BF_SRC_COLOR: s, S.BF_ONE_MINUS_SRC_COLOR: 1 - s,
        S.BF_DST_COLOR: d, S.BF_ONE_MINUS_DST_COLOR: 1 - d, S.BF_SRC_ALPHA: s[3] * one,
        S.BF_ONE_MINUS_SRC_ALPHA: (1 - s[3]) * one, S.BF_DST_ALPHA: d[3] * one,
        S.BF_ONE_MINUS_DST_ALPHA: (1 - d[3]) * one, S.BF_CONSTANT_COLOR: c, S.BF_ONE_MINUS_CONSTANT_COLOR: 1 - c,
        S.BF_CONSTANT_ALPHA: c[3] * one, S.BF_ONE_MINUS_CONSTANT_ALPHA: (1 - c[3]) * one,
        S.BF_SRC_ALPHA_SATURATE: np.array([min(s[3], 1 - d[3])] * 3 + [1.0]),
    }
    return table[f]


def _blended(eq, src_f, dst_f, s=SRC, d8=DST8, c=CONST):
    d = d8 / 255.0
    fs, fd = _factor(src_f, s, d, c), _factor(dst_f, s, d, c)
    out = {S.BE_ADD: s * fs + d * fd, S.BE_SUBTRACT: s * fs - d * fd, S.BE_REVERSE_SUBTRACT: d * fd - s * fs,
           S.BE_MIN: np.minimum(s, d), S.BE_MAX: np.maximum(s, d)}[eq]
    return _unorm8(out)


EQUATIONS = {"ADD": S.BE_ADD, "SUBTRACT": S.BE_SUBTRACT, "REVERSE_SUBTRACT": S.BE_REVERSE_SUBTRACT,
             "MIN": S.BE_MIN, "MAX": S.BE_MAX}
FACTOR_PAIRS = [(S.BF_SRC_ALPHA, S.BF_ONE_MINUS_SRC_ALPHA), (S.BF_ONE, S.BF_ONE), (S.BF_DST_COLOR, S.BF_SRC_COLOR),
                (S.BF_CONSTANT_COLOR, S.BF_ONE_MINUS_CONSTANT_ALPHA), (S.BF_SRC_ALPHA_SATURATE, S.BF_DST_ALPHA),
                (S.BF_ONE_MINUS_DST_ALPHA, S.BF_CONSTANT_ALPHA)]


@pytest.mark.parametrize("eq", list(EQUATIONS))
@pytest.mark.parametrize("factors", range(len(FACTOR_PAIRS)))
def test_blending_is_the_equation_of_its_factors(eq, factors):
    """Every pixel is eq(S * f_s, D * f_d) (MIN and MAX take no factors), clamped and
    converted to 8 bits; the alpha factor of SRC_ALPHA_SATURATE is 1."""
    src_f, dst_f = FACTOR_PAIRS[factors]
    fb = _filled(DST8)
    raster = S.RasterState(blend=True, blend_eq_rgb=EQUATIONS[eq], blend_eq_alpha=EQUATIONS[eq],
                           blend_src_rgb=src_f, blend_dst_rgb=dst_f, blend_src_alpha=src_f, blend_dst_alpha=dst_f,
                           blend_color=tuple(CONST))
    _draw(fb, raster, tuple(SRC))
    want = _blended(EQUATIONS[eq], src_f, dst_f)
    got = fb.color.reshape(-1, 4).astype(int)
    assert (got == want).all(), f"{eq} {FACTOR_PAIRS[factors]}: got {got[0]}, the formula gives {want}"


def test_separate_alpha_factors_blend_alpha_alone():
    """glBlendFuncSeparate: RGB with (SRC_ALPHA, ONE_MINUS_SRC_ALPHA), alpha with (ZERO, ONE)."""
    fb = _filled(DST8)
    raster = S.RasterState(blend=True, blend_src_rgb=S.BF_SRC_ALPHA, blend_dst_rgb=S.BF_ONE_MINUS_SRC_ALPHA,
                           blend_src_alpha=S.BF_ZERO, blend_dst_alpha=S.BF_ONE)
    _draw(fb, raster, tuple(SRC))
    rgb = _blended(S.BE_ADD, S.BF_SRC_ALPHA, S.BF_ONE_MINUS_SRC_ALPHA)[:3]
    assert (fb.color[..., :3].reshape(-1, 3) == rgb).all()
    assert (fb.color[..., 3] == DST8[3]).all()


FOG_COLOUR = np.array([0.2, 0.5, 0.9, 1.0])
COLOUR = np.array([0.9, 0.3, 0.1, 0.6])


def _fog(mode, c, start, end, density):
    if mode == S.FOG_LINEAR:
        f = (end - c) / (end - start)
    elif mode == S.FOG_EXP:
        f = math.exp(-density * c)
    else:
        f = math.exp(-(density * c) ** 2)
    return min(max(f, 0.0), 1.0)


@pytest.mark.parametrize("mode, start, end, density", [
    (S.FOG_LINEAR, 1.0, 7.0, 1.0), (S.FOG_LINEAR, -2.0, 12.0, 1.0),
    (S.FOG_EXP, 0.0, 1.0, 0.35), (S.FOG_EXP2, 0.0, 1.0, 0.3)])
def test_fog_is_applied_per_fragment_with_the_factor_of_its_mode(mode, start, end, density):
    """The fog distance runs from 0 at the left edge to 8 at the right: at the centre of
    pixel column x it is x + 0.5 (w = 1: the interpolation is affine), and each pixel is
    f C + (1 - f) C_fog (alpha unfogged) with f of GL 2.1 eq. 3.16-3.18 at that distance,
    not the interpolation of the vertices' factors."""
    fb = framebuffer.Framebuffer(W, H)
    raster = S.RasterState(fog=mode, fog_start=start, fog_end=end, fog_density=density,
                           fog_color=tuple(FOG_COLOUR))
    _draw(fb, raster, tuple(COLOUR), fog=(0.0, float(W)))
    for x in range(W):
        f = _fog(mode, x + 0.5, start, end, density)
        want = _unorm8(np.concatenate([f * COLOUR[:3] + (1 - f) * FOG_COLOUR[:3], COLOUR[3:]]))
        column = fb.color[:, x].astype(int)
        assert (column == want).all(), (x, f, column[0], want)
    # the test can tell per-fragment fog from per-vertex fog: the exponential modes bend
    if mode != S.FOG_LINEAR:
        f0, f1 = _fog(mode, 0.0, start, end, density), _fog(mode, W, start, end, density)
        linear = f0 + (f1 - f0) * (W / 2 + 0.5) / W
        bent = _fog(mode, W / 2 + 0.5, start, end, density)
        assert abs(_unorm8(linear * COLOUR[0] + (1 - linear) * FOG_COLOUR[0])
                   - _unorm8(bent * COLOUR[0] + (1 - bent) * FOG_COLOUR[0])) > 2


@pytest.mark.parametrize("mode", [S.FOG_LINEAR, S.FOG_EXP, S.FOG_EXP2])
def test_fog_factor_is_the_formula_clamped(mode):
    for c in (-3.0, 0.0, 0.5, 2.0, 9.5, 40.0):
        assert fragment.fog_factor(mode, c, 1.0, 9.0, 0.4) == pytest.approx(_fog(mode, c, 1.0, 9.0, 0.4), abs=1e-12)
    assert fragment.fog_factor(S.FOG_LINEAR, 5.0, 3.0, 3.0, 1.0) == 1.0     # start == end: no fog


DEPTH_FUNCS = {"NEVER": S.NEVER, "LESS": S.LESS, "EQUAL": S.EQUAL, "LEQUAL": S.LEQUAL, "GREATER": S.GREATER,
               "NOTEQUAL": S.NOTEQUAL, "GEQUAL": S.GEQUAL, "ALWAYS": S.ALWAYS}
PASSES = {"NEVER": lambda a, b: False, "LESS": lambda a, b: a < b, "EQUAL": lambda a, b: a == b,
          "LEQUAL": lambda a, b: a <= b, "GREATER": lambda a, b: a > b, "NOTEQUAL": lambda a, b: a != b,
          "GEQUAL": lambda a, b: a >= b, "ALWAYS": lambda a, b: True}


@pytest.mark.parametrize("func", list(DEPTH_FUNCS))
@pytest.mark.parametrize("z", [0.25, 0.5, 0.75])
def test_depth_test_passes_by_its_comparison(func, z):
    """A quad at depth z over a buffer cleared to 0.5 (24-bit depths compared): drawn,
    and its depth written, exactly where ``z func 0.5``; with depth writes off, drawn but
    the depth kept."""
    for write in (True, False):
        fb = framebuffer.Framebuffer(W, H)
        fb.clear((0, 0, W, H), depth=0.5)
        stored = fb.depth.copy()
        _draw(fb, S.RasterState(depth_test=True, depth_func=DEPTH_FUNCS[func], depth_write=write), z=z)
        passed = PASSES[func](z, 0.5)
        assert (fb.color[..., 0] == (255 if passed else 0)).all(), (func, z, write)
        want = framebuffer.clear_depth_value(z) if passed and write else stored
        assert np.array_equal(fb.depth, np.broadcast_to(want, fb.depth.shape)), (func, z, write)


def test_depths_a_24_bit_step_apart_compare_as_integers():
    """One unit of the 24-bit buffer, 1 / (2^24 - 1), separates LESS from EQUAL."""
    step = 1.0 / ((1 << 24) - 1)
    k = (1 << 22) + 5                   # near 0.25, where float32 resolves a quarter step
    for z, func, passed in [((k - 1) * step, S.LESS, True), (k * step, S.LESS, False), (k * step, S.EQUAL, True),
                            ((k + 1) * step, S.GREATER, True), ((k + 1) * step, S.LEQUAL, False)]:
        fb = framebuffer.Framebuffer(W, H)
        fb.depth[...] = framebuffer.z24_to_depth(k)
        _draw(fb, S.RasterState(depth_test=True, depth_func=func), z=z)
        assert (fb.color[..., 0] == (255 if passed else 0)).all(), (z, func)


def test_colours_are_stored_with_llvmpipes_8_bit_rounding():
    """0.3 -> 76, 0.5 -> 128, 0.7 -> 178; (k + 1/2) / 255 rounds half to even in float32;
    out of range clamps, NaN is 0. The fragment stage and Framebuffer.clear agree."""
    known = {0.3: 76, 0.5: 128, 0.7: 178, 0.0: 0, 1.0: 255, -0.2: 0, 1.7: 255, math.nan: 0, 1 / 255: 1, 254 / 255: 254}
    for c, byte in known.items():
        assert int(fragment.to_unorm8(c)) == byte, c
    values = np.concatenate([(np.arange(256) + 0.5) / 255, np.linspace(-0.1, 1.1, 997)])
    ours = np.array([int(fragment.to_unorm8(float(v))) for v in values])
    assert np.array_equal(ours, _unorm8(values))
    assert np.array_equal(ours, framebuffer.unorm8(values).astype(int))
    # through the pipeline: a quad of a colour is stored as that conversion gives it
    for c in (0.3, 0.5, 0.7, 0.1234, 0.9876):
        fb = framebuffer.Framebuffer(W, H)
        _draw(fb, S.RasterState(), (c, c, c, c))
        assert (fb.color == _unorm8(c)).all(), c
