"""GL state of one offscreen context, and the translation of that state into core draws.

The facade's functions (the other modules of this package) read and write a
:class:`Context`; :meth:`Context.submit` packs the state into the core pipeline's
``Geometry``, ``Lighting`` and ``RasterState`` and draws. No rendering happens here.
"""
import threading

import numpy as np

from ..core import lighting as core_lighting
from ..core import state as cs
from ..core.framebuffer import Framebuffer
from ..core.kernel_lock import KERNELS
from ..core.assembly import kind_of
from ..core.pipeline import Geometry, draw, merge_draws, CULL_FRONT, CULL_BACK, CULL_FRONT_AND_BACK, FILL, LINE, POINT
from ..core.vertex import Lighting
from ..core import texture as core_texture
from ..core import texgen as core_texgen
from . import _enums as E

MAX_LIGHTS = 8
MAX_CLIP_PLANES = 8   # as Mesa
MAX_TEXTURE_UNITS = core_texture.MAX_TEXTURE_UNITS   # 8, as Mesa llvmpipe
STACK_DEPTHS = {E.GL_MODELVIEW: 32, E.GL_PROJECTION: 32, E.GL_TEXTURE: 10}



class _Current(threading.local):
    """The calling thread's current context (``CURRENT.ctx``), as GL's current context is per
    thread: a context made current in one thread is invisible to the others. ``ctx`` is set
    per thread, not a class attribute: read through the class, it cost every GL call 14 ns more."""
    def __init__(self):
        self.ctx = None


CURRENT = _Current()


class GLError(RuntimeError):
    """Raised only for misuse no GL error code describes (no current context)."""


def current():
    ctx = CURRENT.ctx
    if ctx is None:
        raise GLError("no current softgl context: call softgl.gl.create_context(width, height) first")
    return ctx


class Light:
    """One light's parameters as glLight stores them (position and direction in eye space)."""

    def __init__(self, index):
        on = 1.0 if index == 0 else 0.0
        self.ambient = np.array([0.0, 0.0, 0.0, 1.0])
        self.diffuse = np.array([on, on, on, 1.0])
        self.specular = np.array([on, on, on, 1.0])
        self.position = np.array([0.0, 0.0, 1.0, 0.0])
        self.spot_direction = np.array([0.0, 0.0, -1.0])
        self.spot_exponent = 0.0
        self.spot_cutoff = 180.0
        self.attenuation = np.array([1.0, 0.0, 0.0])   # constant, linear, quadratic

    def packed(self):
        return core_lighting.pack_light(self.ambient, self.diffuse, self.specular, self.position,
                                        self.spot_direction, self.spot_exponent, self.spot_cutoff,
                                        *self.attenuation)


CULL_MODES = {E.GL_FRONT: CULL_FRONT, E.GL_BACK: CULL_BACK, E.GL_FRONT_AND_BACK: CULL_FRONT_AND_BACK}
POLYGON_MODES = {E.GL_FILL: FILL, E.GL_LINE: LINE, E.GL_POINT: POINT}
COMPARE_FUNCS = {E.GL_NEVER + k: k for k in range(8)}
FOG_MODES = {E.GL_LINEAR: cs.FOG_LINEAR, E.GL_EXP: cs.FOG_EXP, E.GL_EXP2: cs.FOG_EXP2}
COLOR_MATERIAL_MODES = {
    E.GL_AMBIENT: core_lighting.CM_AMBIENT, E.GL_DIFFUSE: core_lighting.CM_DIFFUSE,
    E.GL_SPECULAR: core_lighting.CM_SPECULAR, E.GL_EMISSION: core_lighting.CM_EMISSION,
    E.GL_AMBIENT_AND_DIFFUSE: core_lighting.CM_AMBIENT_AND_DIFFUSE,
}
BLEND_FACTORS = {
    E.GL_ZERO: cs.BF_ZERO, E.GL_ONE: cs.BF_ONE, E.GL_SRC_COLOR: cs.BF_SRC_COLOR,
    E.GL_ONE_MINUS_SRC_COLOR: cs.BF_ONE_MINUS_SRC_COLOR, E.GL_DST_COLOR: cs.BF_DST_COLOR,
    E.GL_ONE_MINUS_DST_COLOR: cs.BF_ONE_MINUS_DST_COLOR, E.GL_SRC_ALPHA: cs.BF_SRC_ALPHA,
    E.GL_ONE_MINUS_SRC_ALPHA: cs.BF_ONE_MINUS_SRC_ALPHA, E.GL_DST_ALPHA: cs.BF_DST_ALPHA,
    E.GL_ONE_MINUS_DST_ALPHA: cs.BF_ONE_MINUS_DST_ALPHA, E.GL_CONSTANT_COLOR: cs.BF_CONSTANT_COLOR,
    E.GL_ONE_MINUS_CONSTANT_COLOR: cs.BF_ONE_MINUS_CONSTANT_COLOR, E.GL_CONSTANT_ALPHA: cs.BF_CONSTANT_ALPHA,
    E.GL_ONE_MINUS_CONSTANT_ALPHA: cs.BF_ONE_MINUS_CONSTANT_ALPHA,
    E.GL_SRC_ALPHA_SATURATE: cs.BF_SRC_ALPHA_SATURATE,
}
BLEND_EQUATIONS = {E.GL_FUNC_ADD: cs.BE_ADD, E.GL_FUNC_SUBTRACT: cs.BE_SUBTRACT,
                   E.GL_FUNC_REVERSE_SUBTRACT: cs.BE_REVERSE_SUBTRACT, E.GL_MIN: cs.BE_MIN, E.GL_MAX: cs.BE_MAX}
STENCIL_OPS = {E.GL_KEEP: cs.SO_KEEP, E.GL_ZERO: cs.SO_ZERO, E.GL_REPLACE: cs.SO_REPLACE,
               E.GL_INCR: cs.SO_INCR, E.GL_DECR: cs.SO_DECR, E.GL_INVERT: cs.SO_INVERT,
               E.GL_INCR_WRAP: cs.SO_INCR_WRAP, E.GL_DECR_WRAP: cs.SO_DECR_WRAP}

CAPABILITIES = {
    E.GL_LIGHTING, E.GL_DEPTH_TEST, E.GL_CULL_FACE, E.GL_FOG, E.GL_NORMALIZE, E.GL_RESCALE_NORMAL,
    E.GL_COLOR_MATERIAL, E.GL_SCISSOR_TEST, E.GL_BLEND, E.GL_ALPHA_TEST, E.GL_STENCIL_TEST,
    E.GL_POLYGON_OFFSET_FILL, E.GL_POLYGON_OFFSET_LINE, E.GL_POLYGON_OFFSET_POINT, E.GL_DITHER,
    E.GL_LINE_SMOOTH, E.GL_POINT_SMOOTH, E.GL_POLYGON_SMOOTH,
    E.GL_LINE_STIPPLE, E.GL_POLYGON_STIPPLE, E.GL_MULTISAMPLE, E.GL_COLOR_LOGIC_OP, E.GL_AUTO_NORMAL,
    E.GL_COLOR_SUM, E.GL_POINT_SPRITE, E.GL_VERTEX_PROGRAM_POINT_SIZE, E.GL_VERTEX_PROGRAM_TWO_SIDE,
    E.GL_INDEX_LOGIC_OP, E.GL_SAMPLE_COVERAGE, E.GL_SAMPLE_ALPHA_TO_COVERAGE, E.GL_SAMPLE_ALPHA_TO_ONE,
} | set(range(E.GL_MAP1_COLOR_4, E.GL_MAP1_VERTEX_4 + 1)) | set(range(E.GL_MAP2_COLOR_4, E.GL_MAP2_VERTEX_4 + 1)) | {E.GL_LIGHT0 + i for i in range(MAX_LIGHTS)} | {E.GL_CLIP_PLANE0 + i for i in range(MAX_CLIP_PLANES)}
# Enables that belong to the active texture unit
UNIT_CAPABILITIES = {E.GL_TEXTURE_1D, E.GL_TEXTURE_2D, E.GL_TEXTURE_3D, E.GL_TEXTURE_CUBE_MAP,
                     E.GL_TEXTURE_GEN_S, E.GL_TEXTURE_GEN_T, E.GL_TEXTURE_GEN_R, E.GL_TEXTURE_GEN_Q}
TEXTURE_TARGETS = {E.GL_TEXTURE_1D: core_texture.TEX_1D, E.GL_TEXTURE_2D: core_texture.TEX_2D,
                   E.GL_TEXTURE_CUBE_MAP: core_texture.TEX_CUBE, E.GL_TEXTURE_3D: core_texture.TEX_3D}
GEN_ENABLES = (E.GL_TEXTURE_GEN_S, E.GL_TEXTURE_GEN_T, E.GL_TEXTURE_GEN_R, E.GL_TEXTURE_GEN_Q)
GEN_MODES = {E.GL_OBJECT_LINEAR: core_texgen.GEN_OBJECT_LINEAR, E.GL_EYE_LINEAR: core_texgen.GEN_EYE_LINEAR,
             E.GL_SPHERE_MAP: core_texgen.GEN_SPHERE_MAP, E.GL_REFLECTION_MAP: core_texgen.GEN_REFLECTION_MAP,
             E.GL_NORMAL_MAP: core_texgen.GEN_NORMAL_MAP}


class UnitState:
    """GL state of one texture unit: enables, bindings, environment and texgen."""

    def __init__(self):
        self.enabled = set()
        self.bound = {target: 0 for target in TEXTURE_TARGETS}     # texture names, 0 the default
        self.env = core_texture.TexEnv()
        self.gen_mode = [E.GL_EYE_LINEAR] * 4
        self.object_planes = core_texture.DEFAULT_TEXGEN_PLANES.copy()
        self.eye_planes = core_texture.DEFAULT_TEXGEN_PLANES.copy()
        self.coord_replace = False      # GL_COORD_REPLACE of GL_POINT_SPRITE
DEFAULT_ON = {E.GL_DITHER, E.GL_MULTISAMPLE}


class Context:
    """An OpenGL 1.x context drawing into an offscreen RGBA8 + depth + stencil framebuffer."""

    def __init__(self, width, height):
        self._fb = Framebuffer(width, height)
        self.fbo = None             # softgl.gl.framebuffer_objects state, made on first use
        self.fbo_incomplete = False  # an incomplete framebuffer object is bound for drawing
        self.owner_thread = None    # the thread it is current in; see softgl.gl.make_current
        self.pending = []           # glBegin/glEnd draws not yet drawn; see queue()
        self.pending_vertices = 0
        self.error = E.GL_NO_ERROR
        self.enabled = set(DEFAULT_ON)
        # Transforms
        self.matrix_mode = E.GL_MODELVIEW
        self.stacks = {E.GL_MODELVIEW: [np.eye(4)], E.GL_PROJECTION: [np.eye(4)]}
        self.texture_stacks = [[np.eye(4)] for _ in range(MAX_TEXTURE_UNITS)]
        self.viewport = (0, 0, self.fb.width, self.fb.height)
        self.depth_range = (0.0, 1.0)
        self.clip_planes = [np.zeros(4) for _ in range(MAX_CLIP_PLANES)]
        # Current vertex attributes
        self.color = (1.0, 1.0, 1.0, 1.0)
        self.normal = (0.0, 0.0, 1.0)
        self.texcoord = [(0.0, 0.0, 0.0, 1.0)] * MAX_TEXTURE_UNITS
        self.secondary_color = (0.0, 0.0, 0.0, 1.0)
        self.fog_coord = 0.0
        self.fog_coord_src = E.GL_FRAGMENT_DEPTH
        self.multitex = False       # set once a unit other than 0 gets a texture coordinate
        self.active_texture = 0
        self.client_active_texture = 0
        # Texture objects and units; name 0 of each target is its default texture
        self.textures = {}
        self.default_textures = {t: core_texture.Texture(k) for t, k in TEXTURE_TARGETS.items()}
        self.proxy_levels = {}      # (proxy target, level) -> (width, height, base format, border) glTexImage accepted
        self.next_texture_name = 1
        self.compressed_levels = {}   # see softgl.gl.compressed
        self.units = [UnitState() for _ in range(MAX_TEXTURE_UNITS)]
        # Lighting
        self.lights = [Light(i) for i in range(MAX_LIGHTS)]
        self.material = np.stack([core_lighting.DEFAULT_MATERIAL.copy(), core_lighting.DEFAULT_MATERIAL.copy()])
        self.scene_ambient = np.array([0.2, 0.2, 0.2, 1.0])
        self.local_viewer = False
        self.two_side = False
        self.color_control = E.GL_SINGLE_COLOR
        self.color_material_face = E.GL_FRONT_AND_BACK
        self.color_material_mode = E.GL_AMBIENT_AND_DIFFUSE
        self.shade_model = E.GL_SMOOTH
        # Fog
        self.fog_mode = E.GL_EXP
        self.fog_density, self.fog_start, self.fog_end = 1.0, 0.0, 1.0
        self.fog_color = np.zeros(4)
        self.fog_index = 0.0
        self.hints = {}
        # Rasterization and fragments
        self.clear_color = (0.0, 0.0, 0.0, 0.0)
        self.clear_depth = 1.0
        self.clear_stencil = 0
        self.color_mask = (True, True, True, True)
        self.depth_mask = True
        self.depth_func = E.GL_LESS
        self.cull_face_mode = E.GL_BACK
        self.front_face = E.GL_CCW
        self.polygon_mode = [E.GL_FILL, E.GL_FILL]
        self.polygon_offset = (0.0, 0.0)
        self.scissor_box = (0, 0, self.fb.width, self.fb.height)
        self.point_size = 1.0
        self.line_width = 1.0
        self.blend_func = (E.GL_ONE, E.GL_ZERO, E.GL_ONE, E.GL_ZERO)   # src rgb, dst rgb, src a, dst a
        self.blend_equation = (E.GL_FUNC_ADD, E.GL_FUNC_ADD)
        self.blend_color = (0.0, 0.0, 0.0, 0.0)
        self.alpha_func = (E.GL_ALWAYS, 0.0)
        # the front faces' (and every primitive but a polygon's), and the back faces'
        self.stencil_func = self.stencil_back_func = (E.GL_ALWAYS, 0, 0xFF)
        self.stencil_op = self.stencil_back_op = (E.GL_KEEP, E.GL_KEEP, E.GL_KEEP)
        self.stencil_writemask = self.stencil_back_writemask = 0xFF
        # glDrawBuffers' buffers after the first (c.draw_buffer), and while a draw writes one of
        # them, the fragment shader output it takes (softgl.gl.draw_buffers.each_draw_plane)
        self.more_draw_buffers = ()
        self.draw_output = 0
        self.logic_op = E.GL_COPY
        self.point_size_min, self.point_size_max = 0.0, 255.0
        self.point_fade_threshold = 1.0
        self.point_attenuation = (1.0, 0.0, 0.0)
        self.point_sprite_origin = E.GL_UPPER_LEFT
        self.sample_coverage = (1.0, False)       # value, invert (softgl.gl.multisample)
        # Colour-index state, kept and queried only (softgl.gl.color_index)
        self.current_index, self.clear_index, self.index_writemask = 1.0, 0.0, 0xFFFFFFFF
        # Buffer objects (softgl.gl.buffers) and occlusion queries (softgl.gl.occlusion)
        self.buffers = {}           # name -> BufferObject
        self.buffer_names = set()   # names glGenBuffers handed out, bound or not
        self.bound_buffers = {}     # target -> name
        self.queries = {}           # name -> Query, once begun
        self.query_names = set()
        self.active_query = None    # the Query that GL_SAMPLES_PASSED counts into
        # Display lists
        self.lists = {}
        self.list_base = 0
        self.compiling = None       # the list being recorded, or None
        self.compile_index = 0
        self.compile_mode = 0
        self.call_depth = 0
        # Client arrays
        self.client_state = set()
        self.pointers = {}          # array kind -> (size, type, stride, data)
        self.pack_alignment = 4
        self.pixel_store = {}
        self.unpack_alignment = 4
        # Immediate mode
        self.prim_mode = None
        self.v_pos, self.v_normal, self.v_color, self.v_mat = [], None, None, None
        self.v_tex = [None] * MAX_TEXTURE_UNITS
        self.v_secondary = self.v_fog = None
        self.v_generic = None
        # GLSL (softgl.gl.shaders): shader and program objects, the current program, the
        # current values of the generic vertex attributes
        self.glsl_objects, self.glsl_next, self.program = {}, 1, 0
        self.generic_current = {}
        self.generic_arrays = {}        # location -> normalized, for glVertexAttribPointer's arrays
        self.v_rare = False         # a buffer other than position, normal and colour is started
        self.materials_in_begin = None
        # Attribute stacks (softgl.gl.attrib)
        self.attrib_stack = []
        self.client_attrib_stack = []
        # Stipples and edge flags (softgl.gl.stipple)
        self.edge_flag = True
        self.v_edge = None           # per-vertex edge flags inside glBegin/glEnd, once one is False
        self.line_stipple = (1, 0xFFFF)                 # repeat factor, pattern
        self.polygon_stipple = b"\xff" * 128           # 32 rows of 32 bits, as glPolygonStipple takes them
        # Evaluators (softgl.gl.evaluators): target -> map; grids as (n, u1, u2), (nu, u1, u2, nv, v1, v2)
        self.maps = {}
        self.map_grid1 = (1, 0.0, 1.0)
        self.map_grid2 = (1, 0.0, 1.0, 1, 0.0, 1.0)
        # Selection and feedback (softgl.gl.feedback)
        self.render_mode = E.GL_RENDER
        self.select = None           # softgl.gl.feedback.Selection while one is set up
        self.feedback = None         # softgl.gl.feedback.Feedback likewise

    # --- errors -------------------------------------------------------------
    def set_error(self, code):
        """Record ``code`` unless an earlier error is still pending (GL keeps the first)."""
        if self.error == E.GL_NO_ERROR:
            self.error = code

    # --- matrices -----------------------------------------------------------
    def stack(self, mode=None):
        mode = self.matrix_mode if mode is None else mode
        if mode == E.GL_TEXTURE:
            return self.texture_stacks[self.active_texture]
        return self.stacks[mode]

    @property
    def modelview(self):
        return self.stacks[E.GL_MODELVIEW][-1]

    @property
    def projection(self):
        return self.stacks[E.GL_PROJECTION][-1]

    # --- state -> core ------------------------------------------------------
    def lighting_state(self, materials=None):
        on = E.GL_LIGHTING in self.enabled
        lights = [l.packed() for i, l in enumerate(self.lights) if E.GL_LIGHT0 + i in self.enabled]
        cm = E.GL_COLOR_MATERIAL in self.enabled
        faces = {E.GL_FRONT: 1, E.GL_BACK: 2, E.GL_FRONT_AND_BACK: 3}[self.color_material_face]
        return Lighting(
            enabled=on,
            lights=np.array(lights) if lights else np.zeros((0, core_lighting.L_COUNT)),
            materials=self.material[None] if materials is None else materials,
            scene_ambient=tuple(self.scene_ambient),
            local_viewer=self.local_viewer,
            two_sided=on and self.two_side,
            separate_specular=on and self.color_control == E.GL_SEPARATE_SPECULAR_COLOR,
            color_material=COLOR_MATERIAL_MODES[self.color_material_mode] if cm else core_lighting.CM_OFF,
            color_material_faces=faces,
        )

    def geometry_state(self):
        planes = [self.clip_planes[i] for i in range(MAX_CLIP_PLANES) if E.GL_CLIP_PLANE0 + i in self.enabled]
        return Geometry(
            eye_from_object=self.modelview,
            clip_from_eye=self.projection,
            viewport=self.viewport,
            depth_range=self.depth_range,
            user_planes=np.array(planes) if planes else np.zeros((0, 4)),
            normalize=E.GL_NORMALIZE in self.enabled,
            rescale_normal=E.GL_RESCALE_NORMAL in self.enabled,
            cull=CULL_MODES[self.cull_face_mode] if E.GL_CULL_FACE in self.enabled else 0,
            front_ccw=self.front_face == E.GL_CCW,
            polygon_mode=(POLYGON_MODES[self.polygon_mode[0]], POLYGON_MODES[self.polygon_mode[1]]),
            line_stipple=self.line_stipple if E.GL_LINE_STIPPLE in self.enabled else None,
            polygon_stipple=self.stipple_mask() if E.GL_POLYGON_STIPPLE in self.enabled else None,
        )

    def stipple_mask(self):
        """glPolygonStipple's pattern as a (32, 32) bool array, [y % 32, x % 32]: row y is bytes
        4y..4y+3, most significant bit first (GL 2.1 section 3.6.2, default unpacking)."""
        return np.unpackbits(np.frombuffer(self.polygon_stipple, np.uint8)).reshape(32, 32).astype(bool)

    def draw_rect(self):
        """Pixels a draw may touch: viewport ∩ scissor box ∩ framebuffer, (x0, y0, x1, y1)."""
        vx, vy, vw, vh = self.viewport
        x0, y0, x1, y1 = max(vx, 0), max(vy, 0), min(vx + vw, self.fb.width), min(vy + vh, self.fb.height)
        if E.GL_SCISSOR_TEST in self.enabled:
            sx, sy, sw, sh = self.scissor_box
            x0, y0, x1, y1 = max(x0, sx), max(y0, sy), min(x1, sx + sw), min(y1, sy + sh)
        return (x0, y0, max(x0, x1), max(y0, y1))

    def raster_state(self):
        en = self.enabled
        lit = E.GL_LIGHTING in en
        sf, sref, smask = self.stencil_func
        return cs.RasterState(
            clip_rect=self.draw_rect(),
            depth_test=E.GL_DEPTH_TEST in en and (self.fbo is None or self._fbo_has("depth")),
            depth_func=COMPARE_FUNCS[self.depth_func],
            depth_write=self.depth_mask,
            flat=self.shade_model == E.GL_FLAT,
            phong=self.shade_model == E.GL_PHONG_WIN,
            two_sided=lit and self.two_side,
            separate_specular=lit and self.color_control == E.GL_SEPARATE_SPECULAR_COLOR,
            color_sum=E.GL_COLOR_SUM in en,
            fog_coordinate=self.fog_coord_src == E.GL_FOG_COORD,
            fog=FOG_MODES[self.fog_mode] if E.GL_FOG in en else cs.FOG_OFF,
            fog_color=tuple(self.fog_color), fog_start=self.fog_start, fog_end=self.fog_end,
            fog_density=self.fog_density,
            color_mask=self.color_mask if self._fb.has_alpha else self.color_mask[:3] + (False,),
            blend=E.GL_BLEND in en,
            blend_src_rgb=BLEND_FACTORS[self.blend_func[0]], blend_dst_rgb=BLEND_FACTORS[self.blend_func[1]],
            blend_src_alpha=BLEND_FACTORS[self.blend_func[2]], blend_dst_alpha=BLEND_FACTORS[self.blend_func[3]],
            blend_eq_rgb=BLEND_EQUATIONS[self.blend_equation[0]], blend_eq_alpha=BLEND_EQUATIONS[self.blend_equation[1]],
            blend_color=self.blend_color,
            alpha_test=E.GL_ALPHA_TEST in en, alpha_func=COMPARE_FUNCS[self.alpha_func[0]], alpha_ref=self.alpha_func[1],
            stencil_test=E.GL_STENCIL_TEST in en and (self.fbo is None or self._fbo_has("stencil")),
            stencil_func=COMPARE_FUNCS[sf], stencil_ref=sref,
            stencil_value_mask=smask & 0xFF, stencil_write_mask=self.stencil_writemask & 0xFF,
            stencil_ops=tuple(STENCIL_OPS[o] for o in self.stencil_op),
            stencil_back=(COMPARE_FUNCS[self.stencil_back_func[0]], self.stencil_back_func[1],
                          self.stencil_back_func[2] & 0xFF, self.stencil_back_writemask & 0xFF,
                          tuple(STENCIL_OPS[o] for o in self.stencil_back_op)),
            offset_enables=(E.GL_POLYGON_OFFSET_FILL in en, E.GL_POLYGON_OFFSET_LINE in en,
                            E.GL_POLYGON_OFFSET_POINT in en),
            offset_factor=self.polygon_offset[0], offset_units=self.polygon_offset[1],
            point_size=self.point_size, line_width=self.line_width,
            point_size_min=self.point_size_min, point_size_max=self.point_size_max,
            point_attenuation=self.point_attenuation,
            logic_op=self.logic_op - E.GL_CLEAR if E.GL_COLOR_LOGIC_OP in en else -1,
            point_sprite=(E.GL_POINT_SPRITE in en, tuple(u.coord_replace for u in self.units),
                          self.point_sprite_origin == E.GL_UPPER_LEFT),
            count_rows=self._fb.height if self.active_query is not None else 0,
        )

    def bound_texture(self, target, unit=None):
        """The texture object bound to ``target`` on ``unit`` (the active one by default)."""
        name = self.units[self.active_texture if unit is None else unit].bound[target]
        return self.textures[name] if name else self.default_textures[target]

    def texture_units(self):
        """Per unit, what it contributes to a draw: the texture of its highest enabled target
        (cube map > 3D > 2D > 1D) whose texture is complete, else nothing (GL 2.1 3.8.10). As
        Mesa does, an enabled target with an incomplete texture gives way to the next one."""
        units = []
        for u, st in enumerate(self.units):
            unit = core_texture.TextureUnit(env=st.env)
            for target in (E.GL_TEXTURE_CUBE_MAP, E.GL_TEXTURE_3D, E.GL_TEXTURE_2D, E.GL_TEXTURE_1D):
                if target in st.enabled and self.bound_texture(target, u).is_complete():
                    unit.texture = self.bound_texture(target, u)
                    break
            if unit.texture is not None:
                self.coordinate_state(u, unit)
            units.append(unit)
        while units and units[-1].texture is None:
            units.pop()
        return units

    def coordinate_state(self, u, unit):
        """Fill ``unit`` (a TextureUnit) with unit u's texture coordinate generation and matrix."""
        st = self.units[u]
        unit.gen_modes = tuple(GEN_MODES[st.gen_mode[k]] if GEN_ENABLES[k] in st.enabled else 0 for k in range(4))
        unit.object_planes, unit.eye_planes = st.object_planes, st.eye_planes
        m = self.texture_stacks[u][-1]
        unit.matrix = None if np.array_equal(m, np.eye(4)) else m
        return unit

    @property
    def fb(self):
        """The framebuffer, with every queued draw in it (a framebuffer object's planes
        bottom row first: see softgl.gl.framebuffer_objects)."""
        if self.pending:
            self.flush()
        if self.fbo is not None and self.fbo.installed is not None:
            from .framebuffer_objects import upright
            upright(self)
        return self._fb

    # Immediate mode draws many small primitives. As Mesa's vbo module does, glEnd queues
    # its draw, and consecutive queued draws go down the pipeline as one when anything
    # else happens: every GL call but glBegin/glEnd and the current-attribute calls flushes
    # the queue first, so each draw still sees the state it was issued under.
    MAX_QUEUED_VERTICES = 1 << 20

    def queue(self, call):
        """Queue an immediate-mode :class:`DrawCall` to be drawn, with the current state, at the next flush."""
        self.pending.append(call)
        self.pending_vertices += len(call.positions)
        if self.pending_vertices >= self.MAX_QUEUED_VERTICES:
            self.flush()

    def flush(self):
        """Draw the queued draws: each run of the same primitive kind as one draw call."""
        calls, self.pending, self.pending_vertices = self.pending, [], 0
        if self.render_mode != E.GL_RENDER:
            for call in calls:          # feedback reports each glBegin/glEnd's primitives as its own
                self.submit(call)
            return
        start = 0
        for i in range(1, len(calls) + 1):
            if i == len(calls) or kind_of(calls[i].mode) != kind_of(calls[start].mode):
                self.submit(merge_draws(calls[start:i], self.geometry_state().quads_v1_v3))
                start = i

    def submit(self, call, materials=None):
        """Draw a :class:`softgl.core.pipeline.DrawCall` with the current state."""
        if self.render_mode != E.GL_RENDER:
            # selection and feedback: the primitives are reported, not drawn
            from .feedback import record
            try:
                record(self, call, materials)
            except np.linalg.LinAlgError:
                pass        # a non-finite transform: every vertex is clipped away, nothing is reported
        elif self.fbo is not None and self.drawing_nowhere():
            return
        elif not (np.isfinite(self.modelview).all() and np.isfinite(self.projection).all()):
            # a NaN or inf in a transform makes every vertex's clip position non-finite, which
            # GL's clipping discards (Mesa draws nothing); the rasterizer is never given them
            return
        else:
            from .draw_buffers import each_draw_plane
            raster = self.raster_state()
            geometry = self.geometry_state()
            if self.fbo is not None and self.fbo.installed is not None:
                from .framebuffer_objects import as_drawn
                geometry, raster = as_drawn(self, geometry, raster)
            with KERNELS:
                try:
                    def draw_once():
                        from .shaders import current_program, draw_with_program
                        if self.program and current_program(self) is not None:
                            draw_with_program(self, call, geometry, raster)
                        else:
                            draw(self._fb, call, geometry, self.lighting_state(materials), raster,
                                 self.texture_units())
                        return raster.samples_passed()
                    samples = each_draw_plane(self, draw_once)     # GL_FRONT_AND_BACK: both buffers
                    if self.active_query is not None:
                        self.active_query.samples += samples
                except np.linalg.LinAlgError:
                    # a NaN or inf transform (its normal matrix has no inverse): every vertex is
                    # non-finite, which GL's clipping discards, so Mesa draws nothing either
                    return
        if E.GL_COLOR_MATERIAL in self.enabled and len(call.colors):
            self.track_color_material(call.colors[-1])

    def drawing_nowhere(self, code=E.GL_INVALID_FRAMEBUFFER_OPERATION):
        """With a framebuffer object bound: bring its planes up to date, and whether it is
        incomplete (then ``code`` is set, and nothing is drawn: Mesa sets
        GL_INVALID_OPERATION for glDrawPixels, glCopyPixels and glBitmap)."""
        from .framebuffer_objects import refresh
        refresh(self)
        if self.fbo_incomplete:
            self.set_error(code)
        return self.fbo_incomplete

    def _fbo_has(self, plane):
        from .framebuffer_objects import has_plane
        return has_plane(self, plane)

    def track_color_material(self, rgba):
        """GL_COLOR_MATERIAL: the chosen material parameter follows the current colour."""
        from ..core.lighting import M_AMBIENT, M_DIFFUSE, M_SPECULAR, M_EMISSION
        slots = {E.GL_AMBIENT: [M_AMBIENT], E.GL_DIFFUSE: [M_DIFFUSE], E.GL_SPECULAR: [M_SPECULAR],
                 E.GL_EMISSION: [M_EMISSION], E.GL_AMBIENT_AND_DIFFUSE: [M_AMBIENT, M_DIFFUSE]}[self.color_material_mode]
        faces = {E.GL_FRONT: [0], E.GL_BACK: [1], E.GL_FRONT_AND_BACK: [0, 1]}[self.color_material_face]
        for f in faces:
            for s in slots:
                self.material[f, s:s + 4] = rgba
