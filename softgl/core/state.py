"""Fixed-function state as two flat arrays that the Numba kernels read.

A kernel cannot take Python objects, so the raster and fragment state of one draw
is packed into an int64 array (``ISTATE``) and a float64 array (``FSTATE``); the
names below are the slots. :class:`RasterState` is the Python-side view that the
front ends fill in; :meth:`RasterState.pack` makes the arrays.
"""
from dataclasses import dataclass

import numpy as np

from .varyings import V_SHORT

# Comparison functions (depth, alpha, stencil): GL_NEVER + k.
NEVER, LESS, EQUAL, LEQUAL, GREATER, NOTEQUAL, GEQUAL, ALWAYS = range(8)

# Fog modes.
FOG_OFF, FOG_LINEAR, FOG_EXP, FOG_EXP2 = range(4)

# Blend factors.
(BF_ZERO, BF_ONE, BF_SRC_COLOR, BF_ONE_MINUS_SRC_COLOR, BF_DST_COLOR, BF_ONE_MINUS_DST_COLOR,
 BF_SRC_ALPHA, BF_ONE_MINUS_SRC_ALPHA, BF_DST_ALPHA, BF_ONE_MINUS_DST_ALPHA,
 BF_CONSTANT_COLOR, BF_ONE_MINUS_CONSTANT_COLOR, BF_CONSTANT_ALPHA, BF_ONE_MINUS_CONSTANT_ALPHA,
 BF_SRC_ALPHA_SATURATE) = range(15)

# Blend equations.
BE_ADD, BE_SUBTRACT, BE_REVERSE_SUBTRACT, BE_MIN, BE_MAX = range(5)

# Stencil operations.
SO_KEEP, SO_ZERO, SO_REPLACE, SO_INCR, SO_DECR, SO_INVERT, SO_INCR_WRAP, SO_DECR_WRAP = range(8)

# Integer slots.
(I_CLIP_X0, I_CLIP_Y0, I_CLIP_X1, I_CLIP_Y1,          # pixel rectangle: viewport ∩ scissor ∩ buffer
 I_DEPTH_TEST, I_DEPTH_FUNC, I_DEPTH_WRITE,
 I_FLAT, I_TWO_SIDED, I_FOG,
 I_COLOR_MASK,                                        # bit 0 red .. bit 3 alpha
 I_BLEND, I_BLEND_SRC_RGB, I_BLEND_DST_RGB, I_BLEND_SRC_A, I_BLEND_DST_A, I_BLEND_EQ_RGB, I_BLEND_EQ_A,
 I_ALPHA_TEST, I_ALPHA_FUNC,
 I_STENCIL_TEST, I_STENCIL_FUNC, I_STENCIL_REF, I_STENCIL_VALUE_MASK, I_STENCIL_WRITE_MASK,
 I_STENCIL_FAIL, I_STENCIL_ZFAIL, I_STENCIL_ZPASS,
 I_SEPARATE_SPECULAR,                                 # varyings carry a secondary colour
 I_OFFSET_FILL, I_OFFSET_LINE, I_OFFSET_POINT,
 I_CULL,                                              # bit 0 cull front faces, bit 1 back faces
 I_FRONT_CCW,
 I_VAR_TEX,                                           # first varying column of texture unit 0
 I_TEX_UNITS,                                         # texture units to run (one past the last enabled)
 I_PHONG_SHADING,                                     # 1: lighting per fragment (GL_PHONG_WIN)
 I_PHONG_COLUMN,                                      # its first varying column: the eye-space position,
                                                      # normal and material
 I_LOCAL_VIEWER, I_CM_MODE, I_CM_FACES,               # the light model, for lighting per fragment
 I_LOGIC_OP,                                          # GL_COLOR_LOGIC_OP: 1 + (op - GL_CLEAR), 0 off
 I_POINT_SPRITE,                                      # bit 0 GL_POINT_SPRITE on, bit 1 + u unit u's
                                                      # GL_COORD_REPLACE, bit 5 the origin upper left
 I_GBUFFER,                                           # GB_OFF, GB_WITH_COLOR or GB_ONLY (core.gbuffer)
 I_OBJECT,                                            # the object id a G-buffer write records
 I_STENCIL_BACK) = range(46)                          # 7 slots: the back faces' I_STENCIL_FUNC .. ZPASS
I_COUNT = I_STENCIL_BACK + 7

# Back-facing polygons test and update the stencil with the slots I_STENCIL_FUNC .. I_STENCIL_ZPASS
# moved by this much (GL 2.0 section 4.1.5: every other primitive uses the front's)
STENCIL_BACK = I_STENCIL_BACK - I_STENCIL_FUNC

# What a filled triangle's fragments write to a G-buffer (softgl.core.gbuffer): nothing; the
# G-buffer beside the colour; the G-buffer alone, where the depth test alone decides (the
# colour is then a later stage's, which shades each pixel once).
GB_OFF, GB_WITH_COLOR, GB_ONLY = 0, 1, 2

# Float slots.
(F_FOG_R, F_FOG_G, F_FOG_B, F_FOG_A, F_FOG_START, F_FOG_END, F_FOG_DENSITY,
 F_ALPHA_REF,
 F_BLEND_R, F_BLEND_G, F_BLEND_B, F_BLEND_A,
 F_OFFSET_FACTOR, F_OFFSET_UNITS,
 F_POINT_SIZE, F_LINE_WIDTH,
 F_POINT_SIZE_MIN, F_POINT_SIZE_MAX,                          # glPointParameter
 F_POINT_ATTENUATION, F_POINT_ATTENUATION_B, F_POINT_ATTENUATION_C,  # its distance attenuation a, b, c
 F_COUNT) = range(22)

# Smallest resolvable depth difference of a 24-bit depth buffer (glPolygonOffset's r), as
# gallium's util_get_depth_format_mrd gives it for a unorm24 depth: 1 / (2**24 - 1).
DEPTH_MRD = 1.0 / ((1 << 24) - 1)


@dataclass
class RasterState:
    """Everything the rasterizer and fragment stage need for one draw, GL's defaults."""
    clip_rect: tuple = (0, 0, 0, 0)          # x0, y0, x1, y1 in pixels, end exclusive
    depth_test: bool = False
    depth_func: int = LESS
    depth_write: bool = True
    flat: bool = False
    two_sided: bool = False
    separate_specular: bool = False
    color_sum: bool = False          # GL_COLOR_SUM: unlit, the secondary colour is added
    fog: int = FOG_OFF
    fog_coordinate: bool = False     # GL_FOG_COORDINATE_SOURCE is GL_FOG_COORDINATE
    fog_color: tuple = (0.0, 0.0, 0.0, 0.0)
    fog_start: float = 0.0
    fog_end: float = 1.0
    fog_density: float = 1.0
    color_mask: tuple = (True, True, True, True)
    blend: bool = False
    blend_src_rgb: int = BF_ONE
    blend_dst_rgb: int = BF_ZERO
    blend_src_alpha: int = BF_ONE
    blend_dst_alpha: int = BF_ZERO
    blend_eq_rgb: int = BE_ADD
    blend_eq_alpha: int = BE_ADD
    blend_color: tuple = (0.0, 0.0, 0.0, 0.0)
    alpha_test: bool = False
    alpha_func: int = ALWAYS
    alpha_ref: float = 0.0
    stencil_test: bool = False
    stencil_func: int = ALWAYS
    stencil_ref: int = 0
    stencil_value_mask: int = 0xFF
    stencil_write_mask: int = 0xFF
    stencil_ops: tuple = (SO_KEEP, SO_KEEP, SO_KEEP)   # sfail, dpfail, dppass
    stencil_back: tuple = None      # back faces' (func, ref, value mask, write mask, ops); None: the front's
    offset_enables: tuple = (False, False, False)    # FILL, LINE, POINT
    offset_factor: float = 0.0
    offset_units: float = 0.0
    point_size: float = 1.0
    line_width: float = 1.0
    point_size_min: float = 0.0
    point_size_max: float = 255.0
    point_attenuation: tuple = (1.0, 0.0, 0.0)   # GL_POINT_DISTANCE_ATTENUATION
    cull: int = 0
    front_ccw: bool = True
    var_tex: int = V_SHORT
    tex_units: int = 0
    phong: bool = False             # GL_PHONG_WIN asked for; the pipeline sets phong_col when it applies
    phong_col: int = 0
    local_viewer: bool = False
    cm_mode: int = 0
    cm_faces: int = 3
    logic_op: int = -1              # GL_COLOR_LOGIC_OP's op as 0 (CLEAR) .. 15 (SET), -1 off
    point_sprite: tuple = (False, (), True)   # enabled, GL_COORD_REPLACE per unit, origin upper left
    count_rows: int = 0             # an occlusion query is active: the framebuffer's height, else 0
    gbuffer: int = GB_OFF           # what filled triangles write to a G-buffer (GB_*)
    object_id: int = 0              # the object id they record there
    samples = None                  # after pack() with count_rows: the per-row sample counts

    def pack(self):
        """Return ``(istate int64[I_COUNT], fstate float64[F_COUNT])`` for the kernels."""
        i = np.zeros(I_COUNT, np.int64)
        # with count_rows the fragment stage counts the samples that pass, per row, after the state
        f = np.zeros(F_COUNT + self.count_rows, np.float64)
        i[I_CLIP_X0:I_CLIP_Y1 + 1] = self.clip_rect
        i[I_DEPTH_TEST], i[I_DEPTH_FUNC], i[I_DEPTH_WRITE] = self.depth_test, self.depth_func, self.depth_write
        i[I_FLAT], i[I_TWO_SIDED], i[I_FOG] = self.flat, self.two_sided, self.fog
        i[I_SEPARATE_SPECULAR] = self.separate_specular
        i[I_COLOR_MASK] = sum(1 << k for k, m in enumerate(self.color_mask) if m)
        i[I_BLEND] = self.blend
        i[I_BLEND_SRC_RGB], i[I_BLEND_DST_RGB] = self.blend_src_rgb, self.blend_dst_rgb
        i[I_BLEND_SRC_A], i[I_BLEND_DST_A] = self.blend_src_alpha, self.blend_dst_alpha
        i[I_BLEND_EQ_RGB], i[I_BLEND_EQ_A] = self.blend_eq_rgb, self.blend_eq_alpha
        i[I_ALPHA_TEST], i[I_ALPHA_FUNC] = self.alpha_test, self.alpha_func
        i[I_STENCIL_TEST], i[I_STENCIL_FUNC], i[I_STENCIL_REF] = self.stencil_test, self.stencil_func, self.stencil_ref
        i[I_STENCIL_VALUE_MASK], i[I_STENCIL_WRITE_MASK] = self.stencil_value_mask, self.stencil_write_mask
        i[I_STENCIL_FAIL:I_STENCIL_ZPASS + 1] = self.stencil_ops
        if self.stencil_back is None:
            i[I_STENCIL_BACK:I_STENCIL_BACK + 7] = i[I_STENCIL_FUNC:I_STENCIL_ZPASS + 1]
        else:
            func, ref, value_mask, write_mask, ops = self.stencil_back
            i[I_STENCIL_BACK:I_STENCIL_BACK + 7] = (func, ref, value_mask, write_mask, *ops)
        i[I_OFFSET_FILL:I_OFFSET_POINT + 1] = self.offset_enables
        i[I_CULL], i[I_FRONT_CCW], i[I_VAR_TEX] = self.cull, self.front_ccw, self.var_tex
        i[I_TEX_UNITS] = self.tex_units
        i[I_PHONG_SHADING], i[I_PHONG_COLUMN] = self.phong_col > 0, self.phong_col
        i[I_LOCAL_VIEWER], i[I_CM_MODE], i[I_CM_FACES] = self.local_viewer, self.cm_mode, self.cm_faces
        f[F_FOG_R:F_FOG_A + 1] = self.fog_color
        f[F_FOG_START], f[F_FOG_END], f[F_FOG_DENSITY] = self.fog_start, self.fog_end, self.fog_density
        f[F_ALPHA_REF] = self.alpha_ref
        f[F_BLEND_R:F_BLEND_A + 1] = self.blend_color
        f[F_OFFSET_FACTOR], f[F_OFFSET_UNITS] = self.offset_factor, self.offset_units
        f[F_POINT_SIZE], f[F_LINE_WIDTH] = raster_size(self.point_size), raster_size(self.line_width)
        f[F_POINT_SIZE_MIN], f[F_POINT_SIZE_MAX] = self.point_size_min, self.point_size_max
        f[F_POINT_ATTENUATION:F_POINT_ATTENUATION + 3] = self.point_attenuation
        i[I_LOGIC_OP] = self.logic_op + 1
        i[I_GBUFFER], i[I_OBJECT] = self.gbuffer, self.object_id
        on, replace, upper_left = self.point_sprite
        i[I_POINT_SPRITE] = (on | sum(2 << u for u, r in enumerate(replace) if r) | (upper_left << 5)) if on else 0
        self.samples = f[F_COUNT:] if self.count_rows else None
        return i, f

    def samples_passed(self):
        """Fragments that passed the depth and stencil tests in the draws packed so far (with
        ``count_rows``; GL 1.5 section 4.1.7's GL_SAMPLES_PASSED)."""
        return 0 if self.samples is None else int(self.samples.sum())


# GL_ALIASED_POINT_SIZE_RANGE and GL_ALIASED_LINE_WIDTH_RANGE (Mesa llvmpipe's): a size is
# clamped to them when drawn (GL 2.1 sections 3.4, 3.5), which also bounds the kernels' loops
MIN_RASTER_SIZE, MAX_RASTER_SIZE = 1.0, 255.0


def raster_size(size):
    """A point size or line width as drawn: clamped to [1, 255], 1 for NaN."""
    size = float(size)
    return MIN_RASTER_SIZE if not size >= MIN_RASTER_SIZE else min(size, MAX_RASTER_SIZE)


def sizes_as_drawn(fstate):
    """``fstate`` with the point size and line width as drawn (:func:`raster_size`), whoever
    packed it: the kernels loop over that many pixels."""
    size, width = raster_size(fstate[F_POINT_SIZE]), raster_size(fstate[F_LINE_WIDTH])
    # in place, not a copy: an occlusion query's counts (after F_COUNT) must reach the packer's array
    fstate[F_POINT_SIZE], fstate[F_LINE_WIDTH] = size, width
    return fstate
