"""The fragment stage: colour sum, fog, then GL's per-fragment operations in order.

GL 2.1 sections 3.9-3.10 and 4.1: colour sum -> fog -> (scissor, applied by the
rasterizer's clip rectangle) -> alpha test -> stencil test -> depth test -> blending
-> colour mask. A fragment that fails a test changes nothing after it, except the
stencil operations that GL runs on a stencil or depth failure.

Every function here is a Numba device function called per fragment by the
rasterizer kernels; they take the packed state of :mod:`softgl.core.state`.
"""
import math

import numpy as np
from numba import njit

from .state import (
    NEVER, LESS, EQUAL, LEQUAL, GREATER, NOTEQUAL, GEQUAL,
    FOG_OFF, FOG_LINEAR, FOG_EXP, FOG_EXP2,
    BF_ZERO, BF_ONE, BF_SRC_COLOR, BF_ONE_MINUS_SRC_COLOR, BF_DST_COLOR, BF_ONE_MINUS_DST_COLOR,
    BF_SRC_ALPHA, BF_ONE_MINUS_SRC_ALPHA, BF_DST_ALPHA, BF_ONE_MINUS_DST_ALPHA,
    BF_CONSTANT_COLOR, BF_ONE_MINUS_CONSTANT_COLOR, BF_CONSTANT_ALPHA, BF_ONE_MINUS_CONSTANT_ALPHA,
    BF_SRC_ALPHA_SATURATE, BE_ADD, BE_SUBTRACT, BE_REVERSE_SUBTRACT, BE_MIN,
    SO_KEEP, SO_ZERO, SO_REPLACE, SO_INCR, SO_DECR, SO_INVERT, SO_INCR_WRAP,
    I_FOG, I_ALPHA_TEST, I_ALPHA_FUNC, I_STENCIL_TEST, I_STENCIL_FUNC, I_STENCIL_REF,
    I_STENCIL_VALUE_MASK, I_STENCIL_WRITE_MASK, I_STENCIL_FAIL, I_STENCIL_ZFAIL, I_STENCIL_ZPASS,
    I_DEPTH_TEST, I_DEPTH_FUNC, I_DEPTH_WRITE, I_BLEND, I_BLEND_SRC_RGB, I_BLEND_DST_RGB,
    I_BLEND_SRC_A, I_BLEND_DST_A, I_BLEND_EQ_RGB, I_BLEND_EQ_A, I_COLOR_MASK, I_LOGIC_OP,
    STENCIL_BACK, F_FOG_R, F_FOG_START, F_FOG_END, F_FOG_DENSITY, F_ALPHA_REF, F_BLEND_R, F_COUNT,
)


@njit(cache=True, forceinline=True)
def compare(func, a, b):
    """GL's comparison functions: does ``a func b`` pass?"""
    if func == LESS:
        return a < b
    if func == LEQUAL:
        return a <= b
    if func == GREATER:
        return a > b
    if func == GEQUAL:
        return a >= b
    if func == EQUAL:
        return a == b
    if func == NOTEQUAL:
        return a != b
    if func == NEVER:
        return False
    return True


@njit(cache=True)
def fog_factor(mode, c, start, end, density):
    """GL 2.1 eq. 3.16-3.18: the fraction of the fragment colour kept at distance c."""
    if mode == FOG_LINEAR:
        f = (end - c) / (end - start) if end != start else 1.0
    elif mode == FOG_EXP:
        f = math.exp(-density * c)
    elif mode == FOG_EXP2:
        dc = density * c
        f = math.exp(-dc * dc)
    else:
        f = 1.0
    return min(max(f, 0.0), 1.0)


@njit(cache=True, forceinline=True)
def _stencil_op(op, s, ref):
    if op == SO_KEEP:
        return s
    if op == SO_ZERO:
        return 0
    if op == SO_REPLACE:
        return ref
    if op == SO_INCR:
        return min(s + 1, 255)
    if op == SO_DECR:
        return max(s - 1, 0)
    if op == SO_INVERT:
        return (~s) & 255
    if op == SO_INCR_WRAP:
        return (s + 1) & 255
    return (s - 1) & 255


@njit(cache=True)
def _stencil_update(op, stencil, x, y, ist, face):
    s = np.int64(stencil[y, x])
    new = _stencil_op(op, s, ist[I_STENCIL_REF + face] & 255)
    wm = ist[I_STENCIL_WRITE_MASK + face]
    stencil[y, x] = np.uint8((s & ~wm) | (new & wm))


@njit(cache=True, forceinline=True)
def _factor(f, sc, sa, dc, da, cc, ca):
    """One channel's blend factor (GL 2.1 table 4.2); sc/dc/cc are that channel's values."""
    if f == BF_ZERO:
        return 0.0
    if f == BF_ONE:
        return 1.0
    if f == BF_SRC_COLOR:
        return sc
    if f == BF_ONE_MINUS_SRC_COLOR:
        return 1.0 - sc
    if f == BF_DST_COLOR:
        return dc
    if f == BF_ONE_MINUS_DST_COLOR:
        return 1.0 - dc
    if f == BF_SRC_ALPHA:
        return sa
    if f == BF_ONE_MINUS_SRC_ALPHA:
        return 1.0 - sa
    if f == BF_DST_ALPHA:
        return da
    if f == BF_ONE_MINUS_DST_ALPHA:
        return 1.0 - da
    if f == BF_CONSTANT_COLOR:
        return cc
    if f == BF_ONE_MINUS_CONSTANT_COLOR:
        return 1.0 - cc
    if f == BF_CONSTANT_ALPHA:
        return ca
    if f == BF_ONE_MINUS_CONSTANT_ALPHA:
        return 1.0 - ca
    return min(sa, 1.0 - da)  # SRC_ALPHA_SATURATE


@njit(cache=True, forceinline=True)
def _equation(eq, s, d, fs, fd):
    if eq == BE_ADD:
        v = s * fs + d * fd
    elif eq == BE_SUBTRACT:
        v = s * fs - d * fd
    elif eq == BE_REVERSE_SUBTRACT:
        v = d * fd - s * fs
    elif eq == BE_MIN:
        v = min(s, d)
    else:
        v = max(s, d)
    return min(max(v, 0.0), 1.0)


@njit(cache=True, forceinline=True)
def blend(sr, sg, sb, sa, dr, dg, db, da, ist, fst):
    """GL 2.1 section 4.1.8: blend a source colour (clamped to [0, 1]) with the destination's.

    Returns the blended ``(r, g, b, a)``.
    """
    ca = fst[F_BLEND_R + 3]
    src_rgb, dst_rgb, eq_rgb = ist[I_BLEND_SRC_RGB], ist[I_BLEND_DST_RGB], ist[I_BLEND_EQ_RGB]
    cr, cg, cb = fst[F_BLEND_R], fst[F_BLEND_R + 1], fst[F_BLEND_R + 2]
    r = _equation(eq_rgb, sr, dr, _factor(src_rgb, sr, sa, dr, da, cr, ca), _factor(dst_rgb, sr, sa, dr, da, cr, ca))
    g = _equation(eq_rgb, sg, dg, _factor(src_rgb, sg, sa, dg, da, cg, ca), _factor(dst_rgb, sg, sa, dg, da, cg, ca))
    b = _equation(eq_rgb, sb, db, _factor(src_rgb, sb, sa, db, da, cb, ca), _factor(dst_rgb, sb, sa, db, da, cb, ca))
    sfa = ist[I_BLEND_SRC_A]
    sfa = BF_ONE if sfa == BF_SRC_ALPHA_SATURATE else sfa   # its alpha factor is 1
    a = _equation(ist[I_BLEND_EQ_A], sa, da, _factor(sfa, sa, sa, da, da, ca, ca),
                  _factor(ist[I_BLEND_DST_A], sa, sa, da, da, ca, ca))
    return r, g, b, a


@njit(cache=True, forceinline=True)
def logic_op(op, s, d):
    """GL's logic op ``op`` (GL_CLEAR + op) on 8-bit values: bit k of ``op`` says whether the
    result bit is set where (s, d) is (1, 1), (1, 0), (0, 1), (0, 0) for k = 0 .. 3."""
    v = 0
    if op & 1:
        v |= s & d
    if op & 2:
        v |= s & ~d
    if op & 4:
        v |= ~s & d
    if op & 8:
        v |= ~s & ~d
    return v & 255


@njit(cache=True, forceinline=True)
def to_unorm8(c):
    """Float -> 8-bit as llvmpipe converts: clamp, multiply by 255 in float32, round half to
    even (0.3 -> 76, 0.5 -> 128, 0.7 -> 178); NaN gives 0."""
    if not c > 0.0:
        return np.uint8(0)
    return np.uint8(int(np.rint(np.float32(min(c, 1.0)) * np.float32(255.0))))


@njit(cache=True, forceinline=True)
def _clamp01(v):
    return min(max(v, 0.0), 1.0)


@njit(cache=True, forceinline=True)
def final_colour(r, g, b, a, sr, sg, sb, fog_c, ist, fst):
    """The colour sum (GL 2.1 section 3.9), then fog (3.10; alpha is not fogged).

    As llvmpipe does, the sum is clamped after fog, not before: a highlight over a bright
    texel (sum above 1) stays brighter than the fog would leave a white one.
    """
    r, g, b = r + sr, g + sg, b + sb
    mode = ist[I_FOG]
    if mode != FOG_OFF:
        f = fog_factor(mode, fog_c, fst[F_FOG_START], fst[F_FOG_END], fst[F_FOG_DENSITY])
        r = f * r + (1.0 - f) * fst[F_FOG_R]
        g = f * g + (1.0 - f) * fst[F_FOG_R + 1]
        b = f * b + (1.0 - f) * fst[F_FOG_R + 2]
    return _clamp01(r), _clamp01(g), _clamp01(b), _clamp01(a)


Z24_MAX = 16777215.0     # 2**24 - 1, the largest value of a 24-bit unsigned normalised depth


@njit(cache=True, forceinline=True)
def z24_depth(z):
    """The depth ``z`` in [0, 1] as Mesa's 24-bit depth buffer holds it, as a float32.

    llvmpipe converts a fragment's float32 z to unorm24 by a float32 multiply by 2**24 - 1
    rounded to the nearest integer k (ties to even; lp_build_clamped_float_to_unsigned_norm,
    gallivm/lp_bld_conv.c) and compares the integers. The float32 k / (2**24 - 1) (as Mesa
    computes it, times the double reciprocal: what glReadPixels(GL_FLOAT) returns) is one
    to one with k and in its order, so comparing these floats is comparing the integers.
    """
    k = np.rint(np.float32(z) * np.float32(Z24_MAX))
    return np.float32(k * (1.0 / Z24_MAX))


@njit(cache=True, forceinline=True)
def process_fragment(x, y, z, r, g, b, a, sr, sg, sb, fog_c, ist, fst, color, depth, stencil, back=False):
    """Run one fragment through the colour sum, fog and the per-fragment operations.

    ``(r, g, b, a)`` is the primary colour after texturing, ``(sr, sg, sb)`` the secondary
    colour (zero unless separate specular), ``fog_c`` the fog distance, ``z`` the window
    depth; ``back``: the fragment is a back-facing polygon's, tested against the back stencil
    state. Writes ``color`` / ``depth`` / ``stencil`` at (y, x). Returns whether the fragment
    passed the alpha, stencil and depth tests.
    """
    r, g, b, a = final_colour(r, g, b, a, sr, sg, sb, fog_c, ist, fst)
    # Alpha test, in the colour buffer's 8 bits: llvmpipe converts both alpha and the
    # reference to unorm8 before comparing (lp_build_alpha_test, llvmpipe/lp_bld_alpha.c)
    if ist[I_ALPHA_TEST]:
        if not compare(ist[I_ALPHA_FUNC], np.int64(to_unorm8(a)), np.int64(to_unorm8(fst[F_ALPHA_REF]))):
            return False
    # Stencil test
    face = STENCIL_BACK if back else 0
    if ist[I_STENCIL_TEST]:
        vm = ist[I_STENCIL_VALUE_MASK + face]
        if not compare(ist[I_STENCIL_FUNC + face], ist[I_STENCIL_REF + face] & vm & 255, np.int64(stencil[y, x]) & vm):
            _stencil_update(ist[I_STENCIL_FAIL + face], stencil, x, y, ist, face)
            return False
    # Depth test
    zf = z24_depth(_clamp01(z))
    if ist[I_DEPTH_TEST]:
        if not compare(ist[I_DEPTH_FUNC], zf, depth[y, x]):
            if ist[I_STENCIL_TEST]:
                _stencil_update(ist[I_STENCIL_ZFAIL + face], stencil, x, y, ist, face)
            return False
        if ist[I_DEPTH_WRITE]:
            depth[y, x] = zf
    if ist[I_STENCIL_TEST]:
        _stencil_update(ist[I_STENCIL_ZPASS + face], stencil, x, y, ist, face)
    if fst.shape[0] > F_COUNT:
        # an occlusion query counts the fragments that got here (GL 1.5 section 4.1.7), per
        # row: a row is drawn by one thread
        fst[F_COUNT + y] += 1.0
    mask = ist[I_COLOR_MASK]
    if ist[I_LOGIC_OP]:
        # the logic op replaces blending, on the 8-bit values (GL 2.1 section 4.1.10)
        op = ist[I_LOGIC_OP] - 1
        src = (to_unorm8(r), to_unorm8(g), to_unorm8(b), to_unorm8(a))
        for k in range(4):
            if mask & (1 << k):
                color[y, x, k] = np.uint8(logic_op(op, np.int64(src[k]), np.int64(color[y, x, k])))
        return True
    # Blending
    if ist[I_BLEND]:
        r, g, b, a = blend(r, g, b, a, color[y, x, 0] / 255.0, color[y, x, 1] / 255.0,
                           color[y, x, 2] / 255.0, color[y, x, 3] / 255.0, ist, fst)
    # Colour mask
    if mask & 1:
        color[y, x, 0] = to_unorm8(r)
    if mask & 2:
        color[y, x, 1] = to_unorm8(g)
    if mask & 4:
        color[y, x, 2] = to_unorm8(b)
    if mask & 8:
        color[y, x, 3] = to_unorm8(a)
    return True
