"""softgl.core.sampling against GL's texture lookup (GL 2.1 sections 3.8.7-3.8.9, the wrap
of texel indices as GL 4.6 section 8.14.2 writes it): wrap modes at chosen coordinates,
NEAREST and LINEAR values from the texel formula, and the level of detail and mip level
for known screen-space derivatives. The kernels are called as the fragment stage calls
them, on a texture packed by softgl.core.texture.pack_units."""
import math

import numpy as np
import pytest

from softgl.core import sampling, texture as T

N = 4                               # texels a side of the wrap texture


def _wrap_texture(wrap, min_filter=T.NEAREST, mag_filter=T.NEAREST):
    """A 4 x 4 RGBA texture whose texel (i, j) is (40 i + 10, 40 j + 10, 7, 255)."""
    j, i = np.mgrid[0:N, 0:N]
    img = np.stack([40 * i + 10, 40 * j + 10, np.full_like(i, 7), np.full_like(i, 255)], -1).astype(np.uint8)
    tex = T.Texture(T.TEX_2D)
    tex.set_level(0, img, T.BASE_RGBA)
    tex.sampler.wrap = (wrap, wrap, wrap)
    tex.sampler.min_filter, tex.sampler.mag_filter = min_filter, mag_filter
    return T.pack_units([T.TextureUnit(texture=tex)])[:4]


def _sample(packed, s, t, lam=0.0):
    texels, levels, ui, uf = packed
    return np.array(sampling.sample(texels, levels, float(s), float(t), 0.0, (float(lam), 1.0, 0.0, 0.0), 0, ui, uf))


def _wrap_index(mode, i, n=N):
    """GL's wrap of an integer texel index (GL 4.6 eq. 8.9 and table 8.20)."""
    if mode == T.WRAP_REPEAT:
        return i % n
    if mode == T.WRAP_CLAMP_TO_EDGE:
        return min(max(i, 0), n - 1)
    m = (i % (2 * n)) - n                                  # MIRRORED_REPEAT
    return (n - 1) - (m if m >= 0 else -(1 + m))


def _red(i):
    return (40 * i + 10) / 255


MODES = {"REPEAT": T.WRAP_REPEAT, "CLAMP_TO_EDGE": T.WRAP_CLAMP_TO_EDGE, "MIRRORED_REPEAT": T.WRAP_MIRRORED_REPEAT}
S_VALUES = [0.1, 0.3, 0.55, 0.9, 1.1, 1.3, 1.6, -0.1, -0.3, -0.6, -1.3, 2.3, 2.6, 3.3]


@pytest.mark.parametrize("mode", list(MODES))
def test_nearest_wraps_as_gl(mode):
    """NEAREST at s: texel floor(s N), wrapped. t at texel row 2's centre."""
    packed = _wrap_texture(MODES[mode])
    t = 2.5 / N
    for s in S_VALUES:
        i = _wrap_index(MODES[mode], math.floor(s * N))
        got = _sample(packed, s, t)
        assert got[0] == pytest.approx(_red(i)), (mode, s, i)
        assert got[1] == pytest.approx(_red(2))


@pytest.mark.parametrize("mode", list(MODES))
def test_linear_wraps_as_gl(mode):
    """LINEAR at s: u = s N - 1/2, texels floor(u) and floor(u) + 1 each wrapped, the
    second weighted frac(u)."""
    packed = _wrap_texture(MODES[mode], T.LINEAR, T.LINEAR)
    t = 1.5 / N
    for s in S_VALUES + [0.0, 1.0]:
        u = s * N - 0.5
        i0 = math.floor(u)
        a = u - i0
        want = (1 - a) * _red(_wrap_index(MODES[mode], i0)) + a * _red(_wrap_index(MODES[mode], i0 + 1))
        got = _sample(packed, s, t)
        assert got[0] == pytest.approx(want, abs=1e-9), (mode, s)
        assert got[1] == pytest.approx(_red(1), abs=1e-9)


def test_nearest_and_linear_differ_as_their_formulas():
    """At (s, t) = ((1.75 + 0.5) / 4, (2.1 + 0.5) / 4), between texel centres: NEAREST is
    texel (2, 2); LINEAR the bilinear blend of (1..2, 2..3) with weights 0.75 / 0.1 (of the
    texel centres' distances)."""
    s, t = 2.25 / N, 2.6 / N
    near = _sample(_wrap_texture(T.WRAP_REPEAT), s, t)
    assert near[:2] == pytest.approx([_red(2), _red(2)])
    lin = _sample(_wrap_texture(T.WRAP_REPEAT, T.LINEAR, T.LINEAR), s, t)
    a, b = 0.75, 0.1                              # u = 2.25 - 0.5 = 1.75, v = 2.6 - 0.5 = 2.1
    assert lin[0] == pytest.approx((1 - a) * _red(1) + a * _red(2), abs=1e-9)
    assert lin[1] == pytest.approx((1 - b) * _red(2) + b * _red(3), abs=1e-9)
    assert lin[2] == pytest.approx(7 / 255) and lin[3] == pytest.approx(1.0)


LEVEL_RED = [20, 90, 160, 230]      # the solid red of mip levels 0 .. 3 of the 8 x 8 texture


def _mipmapped(min_filter, mag_filter=T.LINEAR):
    tex = T.Texture(T.TEX_2D)
    for k, red in enumerate(LEVEL_RED):
        size = 8 >> k
        img = np.zeros((size, size, 4), np.uint8)
        img[...] = (red, 0, 0, 255)
        tex.set_level(k, img, T.BASE_RGBA)
    tex.sampler.min_filter, tex.sampler.mag_filter = min_filter, mag_filter
    return T.pack_units([T.TextureUnit(texture=tex)])[:4]


def _lod(packed, dsdx, dtdx, dsdy, dtdy):
    texels, levels, ui, uf = packed
    return sampling.level_of_detail(levels, dsdx, dtdx, 0.0, dsdy, dtdy, 0.0, 0, ui, uf)


@pytest.mark.parametrize("dsdx, dtdx, dsdy, dtdy, rho", [
    (2 / 8, 0.0, 0.0, 1 / 8, 2.0),          # two texels a pixel along x
    (0.0, 4 / 8, 4 / 8, 0.0, 4.0),
    (3 / 8, 4 / 8, 0.0, 1 / 8, 5.0),        # |(3, 4)| texels along x
    (0.0, 1 / 8, 1 / 16, 1 / 16, 1.0),
    (1 / 16, 0.0, 0.0, 1 / 32, 0.5),        # magnified
])
def test_level_of_detail_is_log2_of_the_footprint(dsdx, dtdx, dsdy, dtdy, rho):
    """lambda = log2(rho), rho the longer of the pixel's x and y steps in base-level texels
    (GL 2.1 eq. 3.18-3.20). With a *_MIPMAP_NEAREST filter, as llvmpipe, the exact log2."""
    packed = _mipmapped(T.NEAREST_MIPMAP_NEAREST)
    lam = _lod(packed, dsdx, dtdx, dsdy, dtdy)[0]
    assert lam == pytest.approx(math.log2(rho), abs=1e-6)
    # the level is round(lambda), or the base level when magnified (lambda <= 0)
    level = min(max(math.floor(math.log2(rho) + 0.5), 0), 3)
    got = _sample(packed, 0.3, 0.6, lam)
    assert got[0] == pytest.approx(LEVEL_RED[level] / 255)


@pytest.mark.parametrize("rho", [2.0, 3.0, 5.0, 6.0])
def test_mipmap_linear_blends_the_two_levels_around_lambda(rho):
    """LINEAR_MIPMAP_LINEAR blends levels floor(lambda) and floor(lambda) + 1 by
    frac(lambda). lambda is llvmpipe's: half the piecewise-linear log2 of rho^2, log2(x)
    taken as k + (x - 2^k) / 2^k between 2^k and 2^(k+1) (exact at powers of two)."""
    packed = _mipmapped(T.LINEAR_MIPMAP_LINEAR)
    lam = _lod(packed, rho / 8, 0.0, 0.0, 1 / 8)[0]
    x = rho * rho
    k = math.floor(math.log2(x))
    assert lam == pytest.approx(0.5 * (k + (x - 2 ** k) / 2 ** k), abs=1e-6)
    d = math.floor(lam)
    f = lam - d
    got = _sample(packed, 0.3, 0.6, lam)
    assert got[0] == pytest.approx(((1 - f) * LEVEL_RED[d] + f * LEVEL_RED[d + 1]) / 255, abs=1e-9)


def test_magnification_uses_the_mag_filter_on_the_base_level():
    """lambda <= 0 magnifies: the mag filter (NEAREST here) on level 0, whatever the min
    filter; just above 0 the min filter takes over."""
    tex = T.Texture(T.TEX_2D)
    j, i = np.mgrid[0:8, 0:8]
    img = np.zeros((8, 8, 4), np.uint8)
    img[..., 0], img[..., 3] = 30 * (i % 8), 255
    tex.set_level(0, img, T.BASE_RGBA)
    tex.generate_mipmaps()
    tex.sampler.min_filter, tex.sampler.mag_filter = T.LINEAR, T.NEAREST
    packed = T.pack_units([T.TextureUnit(texture=tex)])[:4]
    s = (3 + 0.5 + 0.3) / 8                                  # 0.3 texel right of texel 3's centre
    assert _sample(packed, s, 0.5, -0.5)[0] == pytest.approx(90 / 255)
    assert _sample(packed, s, 0.5, 0.0)[0] == pytest.approx(90 / 255)
    assert _sample(packed, s, 0.5, 0.25)[0] == pytest.approx((0.7 * 90 + 0.3 * 120) / 255)
