"""Texturing and blending checked against formulas: the texture-environment table (GL 2.1
table 3.22, as piglit's texture-env test), every blend factor pair, the texel each wrap mode
picks, LINEAR at 1:1, and the level of detail with its clamps and bias."""
import math

import numpy as np
import pytest

from softgl import gl

CF = (0.3, 0.6, 0.9, 0.5)          # fragment colour
CC = (0.1, 0.5, 0.7, 0.25)         # environment colour
TEXEL = (204, 102, 51, 153)        # the one texel, 8-bit


def _unorm(v):
    return np.array(v, np.float64) / 255.0


def _unit_square_context(width, height):
    """A context whose window shows the unit square [0, 1] x [0, 1]."""
    gl.create_context(width, height)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, 1, 0, 1, -1, 1)


def _textured_unit_square():
    """The unit square with texture coordinates equal to its positions; no GL error."""
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((0, 0), (1, 0), (1, 1), (0, 1)):
        gl.glTexCoord2f(x, y)
        gl.glVertex2f(x, y)
    gl.glEnd()
    assert gl.glGetError() == gl.GL_NO_ERROR


def _draw_one_colour(setup):
    _unit_square_context(4, 4)
    setup()
    _textured_unit_square()
    return gl.read_image()[2, 2] / 255.0


def _texenv_expected(base, mode):
    """GL 2.1 table 3.22 with f = fragment, t = texel, c = environment colour."""
    t = _unorm(TEXEL)
    cf, af = np.array(CF[:3]), CF[3]
    cc, ac = np.array(CC[:3]), CC[3]
    L = I = t[0]
    ct = {"GL_LUMINANCE": np.full(3, L), "GL_LUMINANCE_ALPHA": np.full(3, L), "GL_INTENSITY": np.full(3, I),
          "GL_RGB": t[:3], "GL_RGBA": t[:3]}.get(base)
    at = {"GL_ALPHA": t[3], "GL_LUMINANCE_ALPHA": t[3], "GL_INTENSITY": I, "GL_RGBA": t[3]}.get(base)
    if mode == "GL_REPLACE":
        rgb, a = (cf if ct is None else ct), (af if at is None else at)
    elif mode == "GL_MODULATE":
        rgb, a = (cf if ct is None else cf * ct), (af if at is None else af * at)
    elif mode == "GL_DECAL":
        rgb = ct if base == "GL_RGB" else cf * (1 - at) + ct * at
        a = af
    elif mode == "GL_BLEND":
        rgb = cf if ct is None else cf * (1 - ct) + cc * ct
        a = af if at is None else (af * (1 - at) + ac * at if base == "GL_INTENSITY" else af * at)
    else:  # ADD
        rgb = cf if ct is None else np.minimum(cf + ct, 1)
        a = af if at is None else (min(af + at, 1) if base == "GL_INTENSITY" else af * at)
    return np.append(rgb, a)


BASES = ["GL_ALPHA", "GL_LUMINANCE", "GL_LUMINANCE_ALPHA", "GL_INTENSITY", "GL_RGB", "GL_RGBA"]
MODES = ["GL_REPLACE", "GL_MODULATE", "GL_DECAL", "GL_BLEND", "GL_ADD"]


# GL 2.1 table 3.22 leaves DECAL undefined for the formats without colour and alpha
DEFINED = [(b, m) for m in MODES for b in BASES if m != "GL_DECAL" or b in ("GL_RGB", "GL_RGBA")]


@pytest.mark.parametrize("base,mode", DEFINED)
def test_texture_environment_table(base, mode):
    def setup():
        gl.glColor4f(*CF)
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, getattr(gl, base), 1, 1, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(TEXEL))
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, getattr(gl, mode))
        gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, CC)
    got = _draw_one_colour(setup)
    want = _texenv_expected(base, mode)
    assert np.abs(got - want).max() <= 1.0 / 255 + 1e-9, (got * 255, want * 255)


def test_combine_scale_four_and_dot3():
    def setup(mode, scale):
        def s():
            gl.glColor4f(*CF)
            gl.glEnable(gl.GL_TEXTURE_2D)
            gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
            gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 1, 1, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(TEXEL))
            gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
            gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_COMBINE)
            gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_COMBINE_RGB, mode)
            gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_SOURCE1_RGB, gl.GL_PRIMARY_COLOR)
            gl.glTexEnvf(gl.GL_TEXTURE_ENV, gl.GL_RGB_SCALE, scale)
        return s
    t, f = _unorm(TEXEL), np.array(CF)
    got = _draw_one_colour(setup(gl.GL_SUBTRACT, 4.0))
    assert np.allclose(got[:3], np.clip(4 * (t[:3] - f[:3]), 0, 1), atol=1 / 255)
    got = _draw_one_colour(setup(gl.GL_DOT3_RGB, 1.0))
    dot = np.clip(4 * np.sum((t[:3] - 0.5) * (f[:3] - 0.5)), 0, 1)
    assert np.allclose(got[:3], dot, atol=1 / 255)


FACTORS = ["GL_ZERO", "GL_ONE", "GL_SRC_COLOR", "GL_ONE_MINUS_SRC_COLOR", "GL_DST_COLOR", "GL_ONE_MINUS_DST_COLOR",
           "GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA", "GL_DST_ALPHA", "GL_ONE_MINUS_DST_ALPHA", "GL_CONSTANT_COLOR",
           "GL_ONE_MINUS_CONSTANT_COLOR", "GL_CONSTANT_ALPHA", "GL_ONE_MINUS_CONSTANT_ALPHA", "GL_SRC_ALPHA_SATURATE"]


def _factor(name, s, d, c):
    """GL 2.1 table 4.2, (rgb factor, alpha factor)."""
    table = {
        "GL_ZERO": (np.zeros(3), 0.0), "GL_ONE": (np.ones(3), 1.0),
        "GL_SRC_COLOR": (s[:3], s[3]), "GL_ONE_MINUS_SRC_COLOR": (1 - s[:3], 1 - s[3]),
        "GL_DST_COLOR": (d[:3], d[3]), "GL_ONE_MINUS_DST_COLOR": (1 - d[:3], 1 - d[3]),
        "GL_SRC_ALPHA": (np.full(3, s[3]), s[3]), "GL_ONE_MINUS_SRC_ALPHA": (np.full(3, 1 - s[3]), 1 - s[3]),
        "GL_DST_ALPHA": (np.full(3, d[3]), d[3]), "GL_ONE_MINUS_DST_ALPHA": (np.full(3, 1 - d[3]), 1 - d[3]),
        "GL_CONSTANT_COLOR": (c[:3], c[3]), "GL_ONE_MINUS_CONSTANT_COLOR": (1 - c[:3], 1 - c[3]),
        "GL_CONSTANT_ALPHA": (np.full(3, c[3]), c[3]), "GL_ONE_MINUS_CONSTANT_ALPHA": (np.full(3, 1 - c[3]), 1 - c[3]),
        "GL_SRC_ALPHA_SATURATE": (np.full(3, min(s[3], 1 - d[3])), 1.0),
    }
    return table[name]


def test_every_blend_factor_pair():
    """All 15 x 14 source/destination pairs (SRC_ALPHA_SATURATE is a source factor only),
    one pixel each, against C = Cs * S + Cd * D within 1/255."""
    src_c = np.array([0.8, 0.3, 0.55, 0.6])
    dst_c = np.round(np.array([0.2, 0.7, 0.4, 0.35]) * 255) / 255     # the framebuffer holds 8 bits
    const = np.array([0.25, 0.5, 0.9, 0.7])
    n_dst = len(FACTORS) - 1
    gl.create_context(len(FACTORS), n_dst)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, len(FACTORS), 0, n_dst, -1, 1)
    gl.glClearColor(*dst_c)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendColor(*const)
    gl.glColor4f(*src_c)
    for i, s in enumerate(FACTORS):
        for j, d in enumerate(FACTORS[:-1]):
            gl.glBlendFunc(getattr(gl, s), getattr(gl, d))
            gl.glRectf(i, j, i + 1, j + 1)
    assert gl.glGetError() == gl.GL_NO_ERROR
    img = gl.CURRENT.ctx.fb.color / 255.0          # rows bottom first: row j, column i
    worst = 0.0
    for i, s in enumerate(FACTORS):
        for j, d in enumerate(FACTORS[:-1]):
            fs, fsa = _factor(s, src_c, dst_c, const)
            fd, fda = _factor(d, src_c, dst_c, const)
            want = np.clip(np.append(src_c[:3] * fs + dst_c[:3] * fd, src_c[3] * fsa + dst_c[3] * fda), 0, 1)
            worst = max(worst, np.abs(img[j, i] - want).max())
    assert worst <= 1.0 / 255 + 1e-9, worst * 255


def _wrap_reference(mode, s, n):
    """The texel index GL 2.1 section 3.8.8 picks with NEAREST (None: the border colour)."""
    if mode == "GL_REPEAT":
        return int(math.floor(s * n)) % n
    if mode == "GL_MIRRORED_REPEAT":
        period = math.floor(s)
        f = s - period
        m = f if period % 2 == 0 else 1 - f
        return min(max(int(math.floor(m * n)), 0), n - 1)
    if mode == "GL_CLAMP_TO_EDGE":
        return min(max(int(math.floor(s * n)), 0), n - 1)
    if mode == "GL_CLAMP":
        return min(int(math.floor(min(max(s, 0), 1) * n)), n - 1)
    i = int(math.floor(s * n))
    return i if 0 <= i < n else None


@pytest.mark.parametrize("mode", ["GL_REPEAT", "GL_MIRRORED_REPEAT", "GL_CLAMP_TO_EDGE", "GL_CLAMP_TO_BORDER",
                                  "GL_CLAMP"])
def test_wrap_modes_pick_the_expected_texels(mode):
    n, w = 5, 64
    colours = [(40 * k + 30, 200 - 35 * k, 17 * k, 255) for k in range(n)]
    border = (255, 0, 255, 255)
    s0, s1 = -2.13, 3.07
    gl.create_context(w, 1)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, w, 0, 1, -1, 1)
    gl.glEnable(gl.GL_TEXTURE_1D)
    gl.glBindTexture(gl.GL_TEXTURE_1D, gl.glGenTextures(1))
    gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_RGBA, n, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(np.ravel(colours).astype(np.uint8)))
    gl.glTexParameteri(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_WRAP_S, getattr(gl, mode))
    gl.glTexParameterfv(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_BORDER_COLOR, np.array(border) / 255)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glBegin(gl.GL_QUADS)
    gl.glTexCoord1f(s0); gl.glVertex2f(0, 0)
    gl.glTexCoord1f(s1); gl.glVertex2f(w, 0)
    gl.glTexCoord1f(s1); gl.glVertex2f(w, 1)
    gl.glTexCoord1f(s0); gl.glVertex2f(0, 1)
    gl.glEnd()
    row = gl.read_image()[0]
    for x in range(w):
        s = s0 + (s1 - s0) * (x + 0.5) / w
        k = _wrap_reference(mode, s, n)
        want = border if k is None else colours[k]
        assert tuple(row[x]) == want, (x, s, tuple(row[x]), want)


def test_linear_at_one_to_one_returns_the_texels():
    w, h = 13, 7
    img = np.random.default_rng(3).integers(0, 256, (h, w, 4)).astype(np.uint8)
    _unit_square_context(w, h)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, w, h, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_LINEAR)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    _textured_unit_square()
    assert np.array_equal(gl.CURRENT.ctx.fb.color, img)


def _level_shown(setup=lambda: None, size=64, pixels=16):
    """Draw a ``size``-texel mipmapped texture on ``pixels`` x ``pixels`` (lambda = log2(size
    / pixels)) and return the level whose colour shows."""
    colours = [(255, 0, 0), (0, 255, 0), (0, 0, 255), (255, 255, 0), (255, 0, 255), (0, 255, 255), (255, 255, 255)]
    _unit_square_context(pixels, pixels)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)    # tightly packed RGB rows
    n, level = size, 0
    while n >= 1:
        gl.glTexImage2D(gl.GL_TEXTURE_2D, level, gl.GL_RGB, n, n, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE,
                        bytes(colours[level]) * (n * n))
        n //= 2
        level += 1
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST_MIPMAP_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    setup()
    _textured_unit_square()
    got = tuple(int(v) for v in gl.read_image()[pixels // 2, pixels // 2, :3])
    return colours.index(got)


def test_lod_clamps_and_bias():
    tp = gl.glTexParameterf
    assert _level_shown() == 2                                          # lambda = log2(64 / 16)
    assert _level_shown(pixels=64) == 0                                 # 1:1
    assert _level_shown(lambda: tp(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_LOD_BIAS, 1.0)) == 3
    assert _level_shown(lambda: gl.glTexEnvf(gl.GL_TEXTURE_FILTER_CONTROL, gl.GL_TEXTURE_LOD_BIAS, -1.0)) == 1
    assert _level_shown(lambda: tp(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAX_LOD, 1.0)) == 1
    assert _level_shown(lambda: tp(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_LOD, 4.0)) == 4
    assert _level_shown(lambda: tp(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_LOD_BIAS, -5.0)) == 0   # magnified
    # lambda is measured from the base level: 32 texels on 16 pixels gives level 1 + 1
    assert _level_shown(lambda: gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BASE_LEVEL, 1)) == 2
    assert _level_shown(lambda: gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAX_LEVEL, 1)) == 1
    # bias beyond GL_MAX_TEXTURE_LOD_BIAS is clamped: the last level, not past it
    assert _level_shown(lambda: tp(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_LOD_BIAS, 100.0)) == 6
