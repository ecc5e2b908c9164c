"""The span path (softgl.core.spans): the same pixels as the scalar fragment loop, in vector
instructions, and the same as Mesa's on the draws it takes."""
import math
import re

import numba
import numpy as np
import pytest
from numba import types

from softgl import gl
from softgl.core import spans, triangles
from softgl.core.texture import Textures

W, H = 120, 90


def _texture(GL, min_filter, mag_filter, wrap, fmt="GL_RGBA"):
    """A 32x32 texture of random texels (RGBA, RGB or luminance) with hand-made mip levels
    (each random on its own, so that a wrong level shows)."""
    tex = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
    size, level = 32, 0
    rng = np.random.default_rng(7)
    while size >= 1:
        img = rng.integers(0, 256, (size, size, 4), dtype=np.uint8)
        img[..., 3] = rng.integers(96, 256, (size, size), dtype=np.uint8)
        channels = {"GL_RGBA": 4, "GL_RGB": 3, "GL_LUMINANCE": 1}[fmt]
        data = np.ascontiguousarray(img[..., :channels])
        GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
        GL.glTexImage2D(GL.GL_TEXTURE_2D, level, getattr(GL, fmt), size, size, 0, getattr(GL, fmt),
                        GL.GL_UNSIGNED_BYTE, data)
        size //= 2
        level += 1
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, min_filter)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, mag_filter)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_S, wrap[0])
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_T, wrap[1])


def scene(GL, textured=True, min_filter=None, mag_filter=None, wrap=None, env=None, fog=None, depth=True,
          two_sided=False, projective=False, extra=None, fmt="GL_RGBA"):
    """A lit, textured floor in perspective (magnified near, minified far, texture
    coordinates well outside [0, 1]) and a tilted quad seen from both sides."""
    GL.glClearColor(0.2, 0.25, 0.3, 1)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    if depth:
        GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glFrustum(-0.8, 0.8, -0.6, 0.6, 1.0, 60)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (0.3, 1.0, 0.6, 0.0))
    GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, 1 if two_sided else 0)
    GL.glMaterialfv(GL.GL_BACK, GL.GL_DIFFUSE, (0.9, 0.2, 0.2, 1))
    if fog is not None:
        GL.glEnable(GL.GL_FOG)
        GL.glFogi(GL.GL_FOG_MODE, fog)
        GL.glFogf(GL.GL_FOG_DENSITY, 0.06)
        GL.glFogf(GL.GL_FOG_START, 2.0)
        GL.glFogf(GL.GL_FOG_END, 40.0)
        GL.glFogfv(GL.GL_FOG_COLOR, (0.5, 0.6, 0.7, 1))
    if textured:
        GL.glEnable(GL.GL_TEXTURE_2D)
        _texture(GL, min_filter, mag_filter, wrap, fmt)
        GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, env)
    if extra is not None:
        extra(GL)
    n = 12
    GL.glBegin(GL.GL_TRIANGLES)
    for i in range(n):
        for j in range(n):
            for a, b in ((i, j), (i + 1, j), (i + 1, j + 1), (i, j), (i + 1, j + 1), (i, j + 1)):
                x, z = -12 + 24 * a / n, -1.5 - 45 * b / n
                GL.glNormal3f(0.1 * math.sin(x), 1, 0)
                s, t = x / 1.7, z / 1.7
                if projective:
                    q = 0.5 + 0.05 * b
                    GL.glTexCoord4f(s * q, t * q, 0, q)
                else:
                    GL.glTexCoord2f(s, t)
                GL.glVertex3f(x, -1.6 + 0.3 * math.sin(0.7 * x + 0.3 * z), z)
    GL.glEnd()
    GL.glTranslatef(0.6, 0.2, -4)
    GL.glRotatef(65 if two_sided else 25, 0, 1, 0)
    GL.glBegin(GL.GL_QUADS)
    for s, t, x, y in ((0, 0, -1, -1), (3.3, 0, 1, -1), (3.3, 2.2, 1, 1), (0, 2.2, -1, 1)):
        GL.glNormal3f(0, 0, 1)
        GL.glTexCoord2f(s - 0.4, t + 0.7)
        GL.glVertex3f(x, y, 0)
    GL.glEnd()


def _render(draw, spans_on):
    old = triangles.SPAN_SHADING
    triangles.SPAN_SHADING = spans_on
    try:
        gl.create_context(W, H)
        draw(gl)
        gl.glFinish()
        return gl.read_image().copy()
    finally:
        triangles.SPAN_SHADING = old


def _took_spans(draw):
    """Whether the draw's triangles went through shade_spans (seen by a wrapper of the
    rasterizer's choice)."""
    seen = []
    original = triangles.span_shadable

    def spy(*args):
        seen.append(original(*args))
        return seen[-1]
    triangles.span_shadable = spy
    try:
        _render(draw, True)
    finally:
        triangles.span_shadable = original
    return any(seen)


FILTERS = {
    "nearest": ("GL_NEAREST", "GL_NEAREST"),
    "linear": ("GL_LINEAR", "GL_LINEAR"),
    "nearest_mipmap_nearest": ("GL_NEAREST_MIPMAP_NEAREST", "GL_NEAREST"),
    "nearest_mipmap_linear": ("GL_NEAREST_MIPMAP_LINEAR", "GL_NEAREST"),
    "linear_mipmap_nearest": ("GL_LINEAR_MIPMAP_NEAREST", "GL_LINEAR"),
    "linear_mipmap_linear": ("GL_LINEAR_MIPMAP_LINEAR", "GL_LINEAR"),
}
WRAPS = {"repeat": ("GL_REPEAT", "GL_REPEAT"), "clamp_to_edge": ("GL_CLAMP_TO_EDGE", "GL_CLAMP_TO_EDGE"),
         "mixed": ("GL_REPEAT", "GL_CLAMP_TO_EDGE")}


def _draw(filters="linear_mipmap_linear", wrap="repeat", env="GL_MODULATE", fog="GL_EXP", **kw):
    mn, mg = FILTERS[filters]
    ws, wt = WRAPS[wrap]
    return lambda GL: scene(GL, min_filter=getattr(GL, mn), mag_filter=getattr(GL, mg),
                            wrap=(getattr(GL, ws), getattr(GL, wt)), env=getattr(GL, env),
                            fog=None if fog is None else getattr(GL, fog), **kw)


CASES = {
    **{f"filter {name}": dict(filters=name) for name in FILTERS},
    **{f"wrap {name}": dict(wrap=name) for name in WRAPS},
    "replace": dict(env="GL_REPLACE"),
    "rgb texture": dict(fmt="GL_RGB"),
    "rgb texture, replace": dict(fmt="GL_RGB", env="GL_REPLACE"),
    "luminance texture": dict(fmt="GL_LUMINANCE", fog=None),
    "no fog": dict(fog=None),
    "linear fog": dict(fog="GL_LINEAR"),
    "exp2 fog": dict(fog="GL_EXP2"),
    "two-sided lighting": dict(two_sided=True),
    "projective texture coordinates": dict(projective=True),
    "no depth test": dict(depth=False),
    "untextured": dict(textured=False),
}


@pytest.mark.parametrize("case", CASES)
def test_span_path_draws_the_scalar_paths_pixels(case):
    draw = _draw(**CASES[case])
    assert _took_spans(draw), "the draw did not take the span path"
    a, b = _render(draw, True), _render(draw, False)
    assert len(np.unique(a.reshape(-1, 4), axis=0)) > 50
    diff = (a != b).any(-1)
    assert not diff.any(), f"{int(diff.sum())} pixels differ, by up to {np.abs(a.astype(int) - b).max()}"


@pytest.mark.parametrize("case", ["filter linear_mipmap_linear", "filter nearest_mipmap_nearest", "wrap clamp_to_edge",
                                  "two-sided lighting", "no depth test", "rgb texture"])
def test_span_path_draws_as_mesa_draws(compare, case):
    compare(_draw(**CASES[case]), W, H)


def test_draws_the_span_path_does_not_take():
    """Anything outside its cases stays on the scalar loop: blending, flat shading, a
    GL_DECAL unit, a magnification filter of the other kind."""
    assert not _took_spans(_draw(extra=lambda GL: GL.glEnable(GL.GL_BLEND)))
    assert not _took_spans(_draw(extra=lambda GL: GL.glShadeModel(GL.GL_FLAT)))
    assert not _took_spans(_draw(env="GL_DECAL"))
    assert not _took_spans(lambda GL: scene(GL, min_filter=GL.GL_NEAREST_MIPMAP_NEAREST, mag_filter=GL.GL_LINEAR,
                                             wrap=(GL.GL_REPEAT, GL.GL_REPEAT), env=GL.GL_MODULATE))
    assert _took_spans(_draw())


def test_non_finite_texture_coordinates_read_inside_the_texture():
    """NaN and infinite texture coordinates give some colour, never a read outside the texels."""
    def draw(GL):
        scene(GL, min_filter=GL.GL_LINEAR_MIPMAP_LINEAR, mag_filter=GL.GL_LINEAR, wrap=(GL.GL_REPEAT, GL.GL_REPEAT),
              env=GL.GL_MODULATE, textured=True)
        GL.glLoadIdentity()
        GL.glBegin(GL.GL_TRIANGLES)
        for s, x, y in ((float("nan"), -1, -1), (float("inf"), 1, -1), (-float("inf"), 0, 1)):
            GL.glTexCoord2f(s, s)
            GL.glVertex3f(x, y, -3)
        GL.glEnd()
    assert _took_spans(draw)
    img = _render(draw, True)
    assert img.shape == (H, W, 4)


def _shade_spans_signature():
    """shade_spans' argument types for the draws of this module (as _raster_triangles_spans passes them)."""
    _render(_draw(), True)
    sig = triangles._raster_triangles_spans.signatures[-1]
    win, fix, var, tris, ist, fst, textures, words = sig[0], sig[1], sig[2], sig[3], sig[6], sig[7], sig[11], sig[12]
    assert isinstance(textures, types.NamedTuple) and textures.instance_class is Textures
    return (types.int64,) * 5 + (types.Array(types.int32, 2, "C"), win, fix, var, tris, ist, fst, words, textures)


def test_the_span_stages_compile_to_vector_instructions():
    """The interpolation, the level of detail, the bilinear blend and the 8-bit conversion
    are loops LLVM vectorises: their divisions, products and conversions appear in the
    kernel's LLVM IR as operations on vectors. A change that makes a stage scalar again
    (a division that raises on zero, a call in the loop, an aliasing store) fails here."""
    sig = _shade_spans_signature()
    fresh = numba.njit(spans.shade_spans.py_func)     # a copy compiled here, whose IR is kept
    fresh.compile(sig)
    ir = fresh.inspect_llvm(sig)
    ops = re.findall(r"= (fdiv|fmul|fadd|fptrunc|fpext|sitofp|fptosi) (?:\w+ )*<(\d+) x (float|double|i64)>", ir)
    counts = {}
    for op, width, kind in ops:
        counts[op, kind] = counts.get((op, kind), 0) + 1
    assert all(int(width) >= 2 for _, width, _ in ops)
    # 1/w and 1/q in float32 (the interpolation and the quad's texture coordinates)
    assert counts.get(("fdiv", "float"), 0) >= 4, counts
    # the float32 products of the planes and the level of detail
    assert counts.get(("fmul", "float"), 0) >= 8, counts
    # the float64 blends: colour, bilinear weights, fog
    assert counts.get(("fmul", "double"), 0) >= 40, counts
    # the float32 <-> float64 steps of llvmpipe's fused multiply-adds
    assert counts.get(("fptrunc", "double"), 0) >= 10 and counts.get(("fpext", "float"), 0) >= 10, counts
