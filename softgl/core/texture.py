"""Texture objects: mip levels, sampler parameters, GL's completeness rule, and their
packing into the flat arrays the sampling kernels read (GL 2.1 section 3.8).

A :class:`Texture` stores every level as ``uint8 (h, w, 4)`` RGBA (``(d, h, w, 4)`` for a
3D texture) already expanded
from its base format the way the texture environment sees it (GL 2.1 table 3.20):
ALPHA -> (0, 0, 0, A), LUMINANCE -> (L, L, L, 1), LUMINANCE_ALPHA -> (L, L, L, A),
INTENSITY -> (I, I, I, I), RGB -> (R, G, B, 1). So the kernels need no format logic.
"""
from collections import namedtuple
from dataclasses import dataclass, field

import numpy as np

# Targets
TEX_1D, TEX_2D, TEX_CUBE, TEX_3D = 1, 2, 3, 4
CUBE_FACES = 6          # +x, -x, +y, -y, +z, -z, GL's order

# Base formats
(BASE_ALPHA, BASE_LUMINANCE, BASE_LUMINANCE_ALPHA, BASE_INTENSITY, BASE_RGB, BASE_RGBA, BASE_DEPTH) = range(7)

# Depth textures (ARB_depth_texture) store each texel's 24-bit depth k (Mesa's Z24) in its
# R, G and B bytes, most significant first (A is 255), so that they share the RGBA8 texel
# array; the sampler reads k / (2**24 - 1). Comparison functions (ARB_shadow), GL's order
# from GL_NEVER:
(COMPARE_NEVER, COMPARE_LESS, COMPARE_EQUAL, COMPARE_LEQUAL, COMPARE_GREATER, COMPARE_NOTEQUAL,
 COMPARE_GEQUAL, COMPARE_ALWAYS) = range(8)


def depth_texels(depth, of_plane=False):
    """``(h, w, 4) uint8`` depth texels of ``depth`` ((h, w) in [0, 1], clamped) as Mesa
    stores a Z24 texture: ``trunc(float32 depth * (2**24 - 1))`` in double
    (z24_unorm_pack_z_float); ``of_plane``: values of a depth plane, each one of the 2**24
    depths it holds, stored as that depth (:func:`softgl.core.framebuffer.depth_to_z24`)."""
    if of_plane:
        from .framebuffer import depth_to_z24
        k = depth_to_z24(depth)
    else:
        d = np.clip(np.nan_to_num(np.asarray(depth, np.float32).astype(np.float64)), 0.0, 1.0)
        k = np.floor(d * 0xFFFFFF).astype(np.uint32)
    out = np.empty(k.shape + (4,), np.uint8)
    out[..., 0], out[..., 1], out[..., 2], out[..., 3] = k >> 16, (k >> 8) & 0xFF, k & 0xFF, 255
    return out


def texel_depths(texels):
    """The depths ((h, w) float32, k / (2**24 - 1)) that :func:`depth_texels` stored."""
    t = np.asarray(texels).astype(np.uint32)
    k = (t[..., 0] << 16) | (t[..., 1] << 8) | t[..., 2]
    return (k.astype(np.float64) * (1.0 / 0xFFFFFF)).astype(np.float32)

# Wrap modes
WRAP_REPEAT, WRAP_MIRRORED_REPEAT, WRAP_CLAMP_TO_EDGE, WRAP_CLAMP_TO_BORDER, WRAP_CLAMP = range(5)

# Filters; the mipmap ones are >= NEAREST_MIPMAP_NEAREST
(NEAREST, LINEAR, NEAREST_MIPMAP_NEAREST, LINEAR_MIPMAP_NEAREST,
 NEAREST_MIPMAP_LINEAR, LINEAR_MIPMAP_LINEAR) = range(6)

# Mesa llvmpipe's limits (GL_MAX_TEXTURE_SIZE, GL_MAX_TEXTURE_UNITS); the kernels carry one
# entry per unit in fixed-size tuples (softgl.core.texenv), so a change of the unit count
# is a change there too
MAX_TEXTURE_SIZE = 16384
MAX_TEXTURE_UNITS = 8
MAX_3D_TEXTURE_SIZE = 2048      # llvmpipe's GL_MAX_3D_TEXTURE_SIZE
# glTexGen's default object and eye planes, rows s, t, r, q: (1,0,0,0), (0,1,0,0), 0, 0
DEFAULT_TEXGEN_PLANES = np.array([[1.0, 0, 0, 0], [0, 1.0, 0, 0], [0, 0, 0, 0], [0, 0, 0, 0]])
MAX_TEXTURE_LOD_BIAS = 16.0

# Slots of a unit's packed integer row (UNIT_I) and float row (UNIT_F)
(U_ENABLED, U_TARGET, U_WRAP_S, U_WRAP_T, U_WRAP_R, U_MIN_FILTER, U_MAG_FILTER,
 U_LAST_LEVEL,                        # levels base..q are packed from row 0: the last one's index
                                      # (a cube map's faces follow each other, U_LAST_LEVEL + 1 rows each)
 U_LEVEL_ROW,                         # the unit's first row in the shared level table
 U_SHORTCUT,                          # SHORTCUT_*: a combiner setup with a direct formula
 U_NEEDS_LOD,                         # the filter depends on lambda
 U_COMBINE_RGB, U_COMBINE_ALPHA,
 U_SRC_RGB, U_SRC_RGB1, U_SRC_RGB2, U_OP_RGB, U_OP_RGB1, U_OP_RGB2,
 U_SRC_ALPHA, U_SRC_ALPHA1, U_SRC_ALPHA2, U_OP_ALPHA, U_OP_ALPHA1, U_OP_ALPHA2,
 U_DEPTH,                             # a depth texture: texels hold 24-bit depths (see DEPTH_TEXELS)
 U_COMPARE,                           # with U_DEPTH: the GL_TEXTURE_COMPARE_FUNC (COMPARE_*), or -1 for none
 U_DEPTH_MODE,                        # with U_DEPTH: GL_DEPTH_TEXTURE_MODE as a base format (L, I or A)
 U_I_COUNT) = range(29)
(UF_BORDER, UF_BORDER_G, UF_BORDER_B, UF_BORDER_A,
 UF_ENV, UF_ENV_G, UF_ENV_B, UF_ENV_A,
 UF_LOD_BIAS, UF_MIN_LOD, UF_MAX_LOD, UF_RGB_SCALE, UF_ALPHA_SCALE, UF_MAX_ANISOTROPY,
 U_F_COUNT) = range(15)

# Texture-environment combiners (GL 2.1 table 3.21), sources and operands
(C_REPLACE, C_MODULATE, C_ADD, C_ADD_SIGNED, C_INTERPOLATE, C_SUBTRACT,
 C_DOT3_RGB, C_DOT3_RGBA) = range(8)
SRC_PREVIOUS, SRC_PRIMARY_COLOR, SRC_CONSTANT, SRC_TEXTURE = range(4)
SRC_TEXTURE0 = 4        # + n: the texel of unit n
OP_SRC_COLOR, OP_ONE_MINUS_SRC_COLOR, OP_SRC_ALPHA, OP_ONE_MINUS_SRC_ALPHA = range(4)

# Combiner setups the kernel computes directly (the common legacy modes)
# (the *_RGB ones: colour modulated or replaced, the previous alpha kept, as GL_MODULATE and
# GL_REPLACE treat RGB and luminance textures; the scalar loop runs them as combiners)
SHORTCUT_NONE, SHORTCUT_MODULATE, SHORTCUT_REPLACE, SHORTCUT_MODULATE_RGB, SHORTCUT_REPLACE_RGB = range(5)

# Legacy environment modes
ENV_REPLACE, ENV_MODULATE, ENV_DECAL, ENV_BLEND, ENV_ADD, ENV_COMBINE = range(6)


def expand_to_rgba(rgba, base):
    """``(..., 4) uint8`` RGBA -> the texel the environment sees for ``base`` (table 3.20)."""
    out = np.empty(rgba.shape, np.uint8)
    if base == BASE_ALPHA:
        out[..., :3] = 0
        out[..., 3] = rgba[..., 3]
    elif base in (BASE_LUMINANCE, BASE_LUMINANCE_ALPHA, BASE_INTENSITY):
        out[..., :3] = rgba[..., :1]
        if base == BASE_LUMINANCE:
            out[..., 3] = 255
        elif base == BASE_LUMINANCE_ALPHA:
            out[..., 3] = rgba[..., 3]
        else:
            out[..., 3] = rgba[..., 0]
    else:
        out[..., :3] = rgba[..., :3]
        out[..., 3] = 255 if base == BASE_RGB else rgba[..., 3]
    return out


def box_downsample(img):
    """One mip level from the one above: 2x2 box filter, rounded (1-pixel axes halve alone)."""
    h, w = img.shape[:2]
    nh, nw = max(h // 2, 1), max(w // 2, 1)
    a = img[:nh * (2 if h > 1 else 1), :nw * (2 if w > 1 else 1)].astype(np.uint32)
    if h > 1:
        a = a[0::2] + a[1::2]
    else:
        a = a * 2
    if w > 1:
        a = a[:, 0::2] + a[:, 1::2]
    else:
        a = a * 2
    return ((a + 2) // 4).astype(np.uint8)


def _depth_downsample(texels):
    """One mip level of a depth texture: the 2x2 mean of the depths, stored again."""
    d = texel_depths(texels).astype(np.float64)
    h, w = d.shape
    d = d[:max(h // 2, 1) * (2 if h > 1 else 1), :max(w // 2, 1) * (2 if w > 1 else 1)]
    if h > 1:
        d = (d[0::2] + d[1::2]) / 2
    if w > 1:
        d = (d[:, 0::2] + d[:, 1::2]) / 2
    return depth_texels(d)


def box_downsample_3d(img):
    """One mip level of a volume ``(d, h, w, 4)`` from the one above: 2x2x2 box filter,
    rounded (an axis of one texel is not halved, as GL's level sizes say)."""
    a = img.astype(np.uint32)
    for axis in range(3):
        n = a.shape[axis]
        if n > 1:
            a = a.take(range(0, n - n % 2, 2), axis) + a.take(range(1, n, 2), axis)
        else:
            a = a * 2
    return ((a + 4) // 8).astype(np.uint8)


@dataclass
class Sampler:
    """Sampler parameters of a texture object (glTexParameter), GL's defaults."""
    wrap: tuple = (WRAP_REPEAT, WRAP_REPEAT, WRAP_REPEAT)     # s, t, r
    min_filter: int = NEAREST_MIPMAP_LINEAR
    mag_filter: int = LINEAR
    border_color: tuple = (0.0, 0.0, 0.0, 0.0)
    min_lod: float = -1000.0
    max_lod: float = 1000.0
    base_level: int = 0
    max_level: int = 1000
    lod_bias: float = 0.0
    max_anisotropy: float = 1.0
    generate_mipmap: bool = False
    compare: int = -1                   # GL_TEXTURE_COMPARE_MODE R_TO_TEXTURE: its COMPARE_* function
    compare_func: int = COMPARE_LEQUAL   # GL_TEXTURE_COMPARE_FUNC, kept while the mode is GL_NONE
    depth_mode: int = BASE_LUMINANCE     # GL_DEPTH_TEXTURE_MODE


class Texture:
    """A texture object: its target, levels (per face for cube maps), base format and sampler.

    ``levels[face][k]`` is the ``uint8 (h, w, 4)`` image of level k, or None where none was
    specified. 1D textures are stored as images one texel high, 3D textures as ``(d, h, w, 4)``
    volumes.
    """

    def __init__(self, target):
        self.target = target
        self.levels = [[] for _ in range(CUBE_FACES if target == TEX_CUBE else 1)]
        self.dims = 3 if target == TEX_3D else 2     # axes of a stored level image
        self.base_formats = [[] for _ in self.levels]
        self.sampler = Sampler()
        self.priority = 1.0
        self._packed = None
        self._complete = None

    # --- images ---------------------------------------------------------------
    def set_level(self, level, image, base_format, face=0):
        """Store ``image (h, w, 4) uint8`` (``(d, h, w, 4)`` in 3D, already expanded) as ``level`` of ``face``."""
        levels, formats = self.levels[face], self.base_formats[face]
        while len(levels) <= level:
            levels.append(None)
            formats.append(None)
        levels[level] = image
        formats[level] = base_format
        self.touch()

    def level(self, level, face=0):
        levels = self.levels[face]
        return levels[level] if 0 <= level < len(levels) else None

    def base_format(self, level=None, face=0):
        level = self.sampler.base_level if level is None else level
        formats = self.base_formats[face]
        return formats[level] if 0 <= level < len(formats) else None

    def touch(self):
        """Mark the images or parameters changed, so the packed copy is rebuilt."""
        self._packed = None
        self._complete = None

    def generate_mipmaps(self):
        """Fill levels base+1 .. q from the base level by 2x2 box filtering (glGenerateMipmap)."""
        base = self.sampler.base_level
        for face in range(len(self.levels)):
            img = self.level(base, face)
            if img is None:
                continue
            fmt = self.base_formats[face][base]
            k = base
            downsample = box_downsample_3d if self.dims == 3 else box_downsample
            if fmt == BASE_DEPTH:       # the depths averaged, not their bytes
                downsample = _depth_downsample
            while max(img.shape[:-1]) > 1 and k < self.sampler.max_level:
                img = downsample(img)
                k += 1
                self.set_level(k, img, fmt, face)

    def memory_bytes(self):
        """Bytes the stored images take (4 per texel)."""
        return sum(img.nbytes for face in self.levels for img in face if img is not None)

    # --- completeness (GL 2.1 section 3.8.10) ---------------------------------
    def last_level(self):
        """GL's q: the last level a complete mipmap chain needs (base + log2 of the largest side)."""
        base = self.level(self.sampler.base_level)
        if base is None:
            return self.sampler.base_level
        size = max(base.shape[:-1])
        q = self.sampler.base_level + int(np.floor(np.log2(size)))
        return min(q, self.sampler.max_level)

    def is_complete(self):
        """Whether sampling may use this texture with its current min filter (cached until
        the images or parameters change)."""
        if self._complete is None:
            self._complete = self._check_complete()
        return self._complete

    def _check_complete(self):
        s = self.sampler
        p = s.base_level
        if s.max_level < p:
            return False
        base = self.level(p)
        if base is None:
            return False
        fmt0 = self.base_format(p)
        for face in range(len(self.levels)):
            img = self.level(p, face)
            if img is None or img.shape != base.shape or self.base_format(p, face) != fmt0:
                return False
            if self.target == TEX_CUBE and img.shape[0] != img.shape[1]:
                return False
        if s.min_filter < NEAREST_MIPMAP_NEAREST:
            return True
        size = base.shape[:-1]
        for k in range(p + 1, self.last_level() + 1):
            size = tuple(max(n // 2, 1) for n in size)
            for face in range(len(self.levels)):
                img = self.level(k, face)
                if img is None or img.shape[:-1] != size or self.base_format(k, face) != fmt0:
                    return False
        return True

    # --- packing for the kernels ----------------------------------------------
    def packed(self):
        """``(texels (T, 4) uint8, level_table (F * nlev, 4) int64, nlev)`` for levels
        base..q of every face; a level table row is (first texel, width, height, depth),
        depth 1 but in 3D (whose texels run x, then y, then z)."""
        if self._packed is None:
            s = self.sampler
            p = s.base_level
            q = self.last_level() if s.min_filter >= NEAREST_MIPMAP_NEAREST else p
            nlev = q - p + 1
            images = [self.level(k, f) for f in range(len(self.levels)) for k in range(p, q + 1)]
            table = np.zeros((len(images), 4), np.int64)
            offset = 0
            for row, img in enumerate(images):
                depth = img.shape[0] if self.dims == 3 else 1
                table[row] = offset, img.shape[-2], img.shape[-3], depth
                offset += img.size // 4
            texels = np.concatenate([img.reshape(-1, 4) for img in images])   # complete: never empty
            self._packed = (texels, table, nlev)
        return self._packed


@dataclass
class TexEnv:
    """One unit's texture environment (glTexEnv), GL's defaults (MODULATE)."""
    mode: int = ENV_MODULATE
    color: tuple = (0.0, 0.0, 0.0, 0.0)
    combine_rgb: int = C_MODULATE
    combine_alpha: int = C_MODULATE
    source_rgb: tuple = (SRC_TEXTURE, SRC_PREVIOUS, SRC_CONSTANT)
    operand_rgb: tuple = (OP_SRC_COLOR, OP_SRC_COLOR, OP_SRC_ALPHA)
    source_alpha: tuple = (SRC_TEXTURE, SRC_PREVIOUS, SRC_CONSTANT)
    operand_alpha: tuple = (OP_SRC_ALPHA, OP_SRC_ALPHA, OP_SRC_ALPHA)
    rgb_scale: float = 1.0
    alpha_scale: float = 1.0
    lod_bias: float = 0.0

    def combiner(self, base):
        """The COMBINE setup equivalent to this environment for a texture of ``base`` format:
        ``(mode_rgb, mode_alpha, src_rgb, op_rgb, src_alpha, op_alpha)``, GL 2.1 tables 3.22-3.23
        written as combiners, so the kernel has one texture-environment implementation."""
        if self.mode == ENV_COMBINE:
            return (self.combine_rgb, self.combine_alpha, self.source_rgb, self.operand_rgb,
                    self.source_alpha, self.operand_alpha)
        T, P, K = SRC_TEXTURE, SRC_PREVIOUS, SRC_CONSTANT
        col, alpha = OP_SRC_COLOR, OP_SRC_ALPHA
        keep = (C_REPLACE, (P, P, P))
        has_color = base != BASE_ALPHA
        has_alpha = base in (BASE_ALPHA, BASE_LUMINANCE_ALPHA, BASE_INTENSITY, BASE_RGBA)
        if self.mode == ENV_REPLACE:
            rgb = (C_REPLACE, (T, P, K)) if has_color else keep
            a = (C_REPLACE, (T, P, K)) if has_alpha else keep
        elif self.mode == ENV_MODULATE:
            rgb = (C_MODULATE, (P, T, K)) if has_color else keep
            a = (C_MODULATE, (P, T, K)) if has_alpha else keep
        elif self.mode == ENV_DECAL:
            # undefined for formats without colour and alpha; Mesa keeps the fragment colour
            rgb = (C_INTERPOLATE, (T, P, T)) if base in (BASE_RGB, BASE_RGBA) else keep
            a = keep
        elif self.mode == ENV_BLEND:
            rgb = (C_INTERPOLATE, (K, P, T)) if has_color else keep
            if base == BASE_INTENSITY:
                a = (C_INTERPOLATE, (K, P, T))
            else:
                a = (C_MODULATE, (P, T, K)) if has_alpha else keep
        else:  # ADD
            rgb = (C_ADD, (P, T, K)) if has_color else keep
            if base == BASE_INTENSITY:
                a = (C_ADD, (P, T, K))
            else:
                a = (C_MODULATE, (P, T, K)) if has_alpha else keep
        op_rgb = (col, col, alpha) if self.mode == ENV_DECAL else (col, col, col)
        return rgb[0], a[0], rgb[1], op_rgb, a[1], (alpha, alpha, alpha)


@dataclass
class TextureUnit:
    """What one texture unit contributes to a draw: the bound complete texture of the
    highest-priority enabled target (or None), its environment and texture matrix."""
    texture: Texture = None
    env: TexEnv = field(default_factory=TexEnv)
    gen_modes: tuple = (0, 0, 0, 0)          # softgl.core.texgen GEN_* for s, t, r, q
    object_planes: np.ndarray = field(default_factory=lambda: DEFAULT_TEXGEN_PLANES.copy())
    eye_planes: np.ndarray = field(default_factory=lambda: DEFAULT_TEXGEN_PLANES.copy())
    matrix: np.ndarray = None               # the texture matrix; None is the identity


EMPTY_TEXELS = np.zeros((1, 4), np.uint8)
EMPTY_LEVELS = np.zeros((1, 4), np.int64)


def _shortcut(mode_rgb, mode_a, src_rgb, op_rgb, src_a, op_a, env):
    """SHORTCUT_MODULATE for previous x texel in all four channels, SHORTCUT_REPLACE for
    the texel in all four, SHORTCUT_MODULATE_RGB / SHORTCUT_REPLACE_RGB for the same in
    colour with the previous alpha kept, else SHORTCUT_NONE (the general combiner)."""
    if env.rgb_scale != 1.0 or env.alpha_scale != 1.0:
        return SHORTCUT_NONE
    colour_ops = op_rgb[:2] == (OP_SRC_COLOR, OP_SRC_COLOR) and op_a[:2] == (OP_SRC_ALPHA, OP_SRC_ALPHA)
    if (mode_rgb == mode_a == C_MODULATE and colour_ops and set(src_rgb[:2]) == {SRC_PREVIOUS, SRC_TEXTURE}
            and set(src_a[:2]) == {SRC_PREVIOUS, SRC_TEXTURE}):
        return SHORTCUT_MODULATE
    if mode_rgb == mode_a == C_REPLACE and colour_ops and src_rgb[0] == src_a[0] == SRC_TEXTURE:
        return SHORTCUT_REPLACE
    keeps_alpha = mode_a == C_REPLACE and src_a[0] == SRC_PREVIOUS and op_a[0] == OP_SRC_ALPHA
    if keeps_alpha and mode_rgb == C_MODULATE and op_rgb[:2] == (OP_SRC_COLOR, OP_SRC_COLOR) and set(
            src_rgb[:2]) == {SRC_PREVIOUS, SRC_TEXTURE}:
        return SHORTCUT_MODULATE_RGB
    if keeps_alpha and mode_rgb == C_REPLACE and op_rgb[0] == OP_SRC_COLOR and src_rgb[0] == SRC_TEXTURE:
        return SHORTCUT_REPLACE_RGB
    return SHORTCUT_NONE


# The packed textures as the kernels take them: the first four of :func:`pack_units`' results
Textures = namedtuple("Textures", "texels levels ui uf")


def pack_units(units, count=MAX_TEXTURE_UNITS):
    """Pack up to ``count`` (GL's MAX_TEXTURE_UNITS) :class:`TextureUnit` for the kernels.

    All units share one texel array and one level table (the kernels index them by the
    unit's U_LEVEL_ROW; a level row holds absolute texel offsets), so no per-unit array
    is selected at run time.

    Returns
    -------
    texels : (T, 4) uint8
    levels : (L, 4) int64, rows of (first texel, width, height, depth)
    unit_i : (count, U_I_COUNT) int64
    unit_f : (count, U_F_COUNT) float64
    n_units : int, one past the last enabled unit (0: no texturing)
    """
    n = count
    ui = np.zeros((n, U_I_COUNT), np.int64)
    uf = np.zeros((n, U_F_COUNT), np.float64)
    n_units = 0
    datas, tables = [], []
    texel_base = row_base = 0
    for u, unit in enumerate(units[:n]):
        tex = unit.texture
        if tex is None:
            continue
        data, table, nlev = tex.packed()
        if texel_base:
            table = table.copy()
            table[:, 0] += texel_base
        datas.append(data)
        tables.append(table)
        s = tex.sampler
        env = unit.env
        base = tex.base_format()
        depth = base == BASE_DEPTH
        if depth:                   # the texture environment sees a depth texture as its depth mode
            base = tex.sampler.depth_mode
        mode_rgb, mode_a, src_rgb, op_rgb, src_a, op_a = env.combiner(base)
        ui[u, U_ENABLED] = 1
        ui[u, U_TARGET] = tex.target
        ui[u, U_WRAP_S:U_WRAP_R + 1] = s.wrap
        ui[u, U_MIN_FILTER], ui[u, U_MAG_FILTER] = s.min_filter, s.mag_filter
        ui[u, U_LAST_LEVEL] = nlev - 1
        ui[u, U_LEVEL_ROW] = row_base
        ui[u, U_NEEDS_LOD] = s.min_filter != s.mag_filter or s.min_filter >= NEAREST_MIPMAP_NEAREST
        ui[u, U_COMBINE_RGB], ui[u, U_COMBINE_ALPHA] = mode_rgb, mode_a
        ui[u, U_SRC_RGB:U_SRC_RGB2 + 1] = src_rgb
        ui[u, U_OP_RGB:U_OP_RGB2 + 1] = op_rgb
        ui[u, U_SRC_ALPHA:U_SRC_ALPHA2 + 1] = src_a
        ui[u, U_OP_ALPHA:U_OP_ALPHA2 + 1] = op_a
        ui[u, U_SHORTCUT] = _shortcut(mode_rgb, mode_a, src_rgb, op_rgb, src_a, op_a, env)
        ui[u, U_DEPTH] = depth
        ui[u, U_COMPARE] = s.compare if depth else -1
        ui[u, U_DEPTH_MODE] = s.depth_mode
        uf[u, UF_BORDER:UF_BORDER_A + 1] = s.border_color
        uf[u, UF_ENV:UF_ENV_A + 1] = env.color
        bias = s.lod_bias + env.lod_bias
        uf[u, UF_LOD_BIAS] = min(max(bias, -MAX_TEXTURE_LOD_BIAS), MAX_TEXTURE_LOD_BIAS)
        # lambda is measured from the base level; the clamps are too
        uf[u, UF_MIN_LOD], uf[u, UF_MAX_LOD] = s.min_lod, s.max_lod
        uf[u, UF_RGB_SCALE], uf[u, UF_ALPHA_SCALE] = env.rgb_scale, env.alpha_scale
        uf[u, UF_MAX_ANISOTROPY] = s.max_anisotropy
        texel_base += len(data)
        row_base += len(table)
        n_units = u + 1
    if not datas:
        return EMPTY_TEXELS, EMPTY_LEVELS, ui, uf, 0
    texels = datas[0] if len(datas) == 1 else np.concatenate(datas)
    levels = tables[0] if len(tables) == 1 else np.concatenate(tables)
    return texels, levels, ui, uf, n_units
