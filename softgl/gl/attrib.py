"""The server and client attribute stacks: glPushAttrib/glPopAttrib, glPushClientAttrib/glPopClientAttrib
(GL 2.1 section 6.1.14, table 6.3 onwards).

Each attribute group is a list of :class:`Context` fields and the enables that belong to it;
pushing copies them, popping puts the copies back. Where GL's tables name state softgl does
not have (the accumulation clear value, pixel transfer), the group saves what there is.
"""
import copy

from . import _enums as E
from .context import MAX_LIGHTS, MAX_CLIP_PLANES
from .dispatch import glfunc
from .queries import EXTRA_STATE

MAX_ATTRIB_STACK_DEPTH = 16          # as Mesa
MAX_CLIENT_ATTRIB_STACK_DEPTH = 16

LIGHTS = tuple(E.GL_LIGHT0 + i for i in range(MAX_LIGHTS))
CLIP_PLANES = tuple(E.GL_CLIP_PLANE0 + i for i in range(MAX_CLIP_PLANES))
MAPS = tuple(range(E.GL_MAP1_COLOR_4, E.GL_MAP1_VERTEX_4 + 1)) + tuple(range(E.GL_MAP2_COLOR_4, E.GL_MAP2_VERTEX_4 + 1))

# bit -> (Context fields, enables kept with them)
GROUPS = {
    E.GL_CURRENT_BIT: (("color", "normal", "texcoord", "edge_flag", "raster_pos", "current_index"), ()),
    E.GL_POINT_BIT: (("point_size", "point_size_min", "point_size_max", "point_fade_threshold", "point_attenuation",
                      "point_sprite_origin"), (E.GL_POINT_SMOOTH, E.GL_POINT_SPRITE)),
    E.GL_LINE_BIT: (("line_width", "line_stipple"), (E.GL_LINE_SMOOTH, E.GL_LINE_STIPPLE)),
    E.GL_POLYGON_BIT: (("cull_face_mode", "front_face", "polygon_mode", "polygon_offset"),
                       (E.GL_CULL_FACE, E.GL_POLYGON_SMOOTH, E.GL_POLYGON_STIPPLE, E.GL_POLYGON_OFFSET_FILL,
                        E.GL_POLYGON_OFFSET_LINE, E.GL_POLYGON_OFFSET_POINT)),
    E.GL_POLYGON_STIPPLE_BIT: (("polygon_stipple",), ()),
    E.GL_PIXEL_MODE_BIT: (("pixel_transfer", "pixel_zoom", "read_buffer"), ()),
    E.GL_LIGHTING_BIT: (("lights", "material", "scene_ambient", "local_viewer", "two_side", "color_control",
                         "color_material_face", "color_material_mode", "shade_model"),
                        (E.GL_LIGHTING, E.GL_COLOR_MATERIAL) + LIGHTS),
    E.GL_FOG_BIT: (("fog_mode", "fog_density", "fog_start", "fog_end", "fog_color", "fog_index"), (E.GL_FOG,)),
    E.GL_DEPTH_BUFFER_BIT: (("depth_func", "clear_depth", "depth_mask"), (E.GL_DEPTH_TEST,)),
    E.GL_ACCUM_BUFFER_BIT: (("clear_accum",), ()),
    E.GL_STENCIL_BUFFER_BIT: (("stencil_func", "stencil_op", "stencil_writemask", "stencil_back_func",
                               "stencil_back_op", "stencil_back_writemask", "clear_stencil"),
                              (E.GL_STENCIL_TEST,)),
    E.GL_VIEWPORT_BIT: (("viewport", "depth_range"), ()),
    E.GL_TRANSFORM_BIT: (("matrix_mode", "clip_planes"), (E.GL_NORMALIZE, E.GL_RESCALE_NORMAL) + CLIP_PLANES),
    E.GL_ENABLE_BIT: ((), None),     # every enable: see _enables
    E.GL_COLOR_BUFFER_BIT: (("alpha_func", "blend_func", "blend_equation", "blend_color", "clear_color",
                             "color_mask", "draw_buffer", "more_draw_buffers", "logic_op", "index_writemask",
                             "clear_index"),
                            (E.GL_ALPHA_TEST, E.GL_BLEND, E.GL_DITHER, E.GL_COLOR_LOGIC_OP, E.GL_INDEX_LOGIC_OP)),
    E.GL_HINT_BIT: (("hints",), ()),
    E.GL_EVAL_BIT: (("map_grid1", "map_grid2"), MAPS + (E.GL_AUTO_NORMAL,)),
    E.GL_LIST_BIT: (("list_base",), ()),
    E.GL_TEXTURE_BIT: (("active_texture",), ()),  # and the units: see _push_textures
    E.GL_SCISSOR_BIT: (("scissor_box",), (E.GL_SCISSOR_TEST,)),
    E.GL_MULTISAMPLE_BIT: (("sample_coverage",), (E.GL_MULTISAMPLE, E.GL_SAMPLE_COVERAGE,
                                                  E.GL_SAMPLE_ALPHA_TO_COVERAGE, E.GL_SAMPLE_ALPHA_TO_ONE)),
}
CLIENT_GROUPS = {
    E.GL_CLIENT_PIXEL_STORE_BIT: ("pack_alignment", "unpack_alignment", "pixel_store"),
    E.GL_CLIENT_VERTEX_ARRAY_BIT: ("client_state", "pointers", "client_active_texture"),
}
# the buffer bindings each client group keeps, as Mesa keeps them (the vertex-array
# group: GL_ARRAY_BUFFER and GL_ELEMENT_ARRAY_BUFFER; the pixel-store group: the pixel
# pack and unpack buffers)
CLIENT_BUFFERS = {
    E.GL_CLIENT_PIXEL_STORE_BIT: (E.GL_PIXEL_PACK_BUFFER, E.GL_PIXEL_UNPACK_BUFFER),
    E.GL_CLIENT_VERTEX_ARRAY_BIT: (E.GL_ARRAY_BUFFER, E.GL_ELEMENT_ARRAY_BUFFER),
}


def _save_fields(c, names):
    return {n: copy.deepcopy(getattr(c, n)) for n in names if hasattr(c, n)}


def _restore_fields(c, saved):
    for n, v in saved.items():
        setattr(c, n, v)


def _push_textures(c):
    """Per unit its enables, bindings, environment and texgen; per bound texture object its
    sampler parameters (GL 2.1 table 6.20: the bound textures' parameters are texture state)."""
    samplers = {}
    for st in c.units:
        for target, name in st.bound.items():
            tex = c.textures.get(name) if name else c.default_textures[target]
            if tex is not None:
                samplers[id(tex)] = (tex, copy.copy(tex.sampler), tex.priority)
    return copy.deepcopy(c.units), list(samplers.values())


def _pop_textures(c, saved):
    units, samplers = saved
    for st, old in zip(c.units, units):
        # the bindings come back only for textures that still exist (Mesa binds 0 otherwise)
        old.bound = {t: (n if n == 0 or n in c.textures else 0) for t, n in old.bound.items()}
    c.units = units
    for tex, sampler, priority in samplers:
        tex.sampler, tex.priority = sampler, priority
        tex.touch()


@glfunc()
def glPushAttrib(c, mask):
    """Push the attribute groups of ``mask`` (GL_*_BIT, GL_ALL_ATTRIB_BITS) on the attribute stack.

    GL_STACK_OVERFLOW when :data:`MAX_ATTRIB_STACK_DEPTH` (16, as Mesa) groups are pushed.
    """
    if len(c.attrib_stack) >= MAX_ATTRIB_STACK_DEPTH:
        return c.set_error(E.GL_STACK_OVERFLOW)
    mask = int(mask)
    entry = []
    for bit, (fields, enables) in GROUPS.items():
        if not mask & bit:
            continue
        if enables is None:          # GL_ENABLE_BIT
            saved = (set(c.enabled) - set(LIGHTS), [set(u.enabled) for u in c.units])
        else:
            saved = (_save_fields(c, fields), {cap: cap in c.enabled for cap in enables})
        if bit == E.GL_TEXTURE_BIT:
            saved = saved + (_push_textures(c),)
        entry.append((bit, saved))
    c.attrib_stack.append(entry)


def _buffers_of_this_framebuffer(c, fields):
    """``fields`` less a saved draw or read buffer the bound framebuffer cannot take (a colour
    attachment saved in an object, restored into the window, or the reverse): Mesa's
    glPopAttrib leaves the buffer as it is then."""
    fbo = c.fbo.installed is not None
    out = dict(fields)
    for name in ("draw_buffer", "read_buffer"):
        if name in out:
            value = out[name]
            attachment = E.GL_COLOR_ATTACHMENT0 <= value < E.GL_COLOR_ATTACHMENT0 + 8
            if value != E.GL_NONE and attachment != fbo:
                del out[name]
                if name == "draw_buffer":
                    out.pop("more_draw_buffers", None)
    return out


@glfunc()
def glPopAttrib(c):
    """Restore the groups the matching glPushAttrib saved; GL_STACK_UNDERFLOW on an empty stack."""
    if not c.attrib_stack:
        return c.set_error(E.GL_STACK_UNDERFLOW)
    for bit, saved in c.attrib_stack.pop():
        if bit == E.GL_ENABLE_BIT:
            # the light enables stay as they are: Mesa 22's glPopAttrib(GL_ENABLE_BIT) leaves
            # them (GL_LIGHTING_BIT restores them)
            enabled, units = saved
            c.enabled = set(enabled) | (c.enabled & set(LIGHTS))
            for u, en in zip(c.units, units):
                u.enabled = set(en)
            continue
        fields, enables = saved[0], saved[1]
        if c.fbo is not None:
            fields = _buffers_of_this_framebuffer(c, fields)
        _restore_fields(c, fields)
        for cap, on in enables.items():
            (c.enabled.add if on else c.enabled.discard)(cap)
        if bit == E.GL_TEXTURE_BIT:
            _pop_textures(c, saved[2])
        if bit == E.GL_COLOR_BUFFER_BIT:    # draw into the restored draw buffer
            if c.fbo is not None and c.fbo.installed is not None:
                from .framebuffer_objects import set_buffer
                set_buffer(c, "draw", (c.draw_buffer,) + c.more_draw_buffers)
            else:
                from .draw_buffers import select_buffers
                select_buffers(c)


@glfunc(listable=False)
def glPushClientAttrib(c, mask):
    """Push the client attribute groups of ``mask`` (GL_CLIENT_PIXEL_STORE_BIT,
    GL_CLIENT_VERTEX_ARRAY_BIT, GL_CLIENT_ALL_ATTRIB_BITS); never compiled into display lists."""
    if len(c.client_attrib_stack) >= MAX_CLIENT_ATTRIB_STACK_DEPTH:
        return c.set_error(E.GL_STACK_OVERFLOW)
    mask = int(mask)
    # the arrays' data are the client's: kept by reference, as GL keeps the pointer
    entry = [(bit, {n: copy.copy(getattr(c, n)) for n in names},
              {t: c.bound_buffers.get(t, 0) for t in CLIENT_BUFFERS[bit]})
             for bit, names in CLIENT_GROUPS.items() if mask & bit]
    c.client_attrib_stack.append(entry)


@glfunc(listable=False)
def glPopClientAttrib(c):
    if not c.client_attrib_stack:
        return c.set_error(E.GL_STACK_UNDERFLOW)
    for _bit, saved, bindings in c.client_attrib_stack.pop():
        _restore_fields(c, saved)
        for target, name in bindings.items():
            # rebound by name, as Mesa rebinds: a buffer deleted meanwhile is made again
            # (empty), as glBindBuffer makes any name in the compatibility profile
            if name and name not in c.buffers:
                from .buffers import BufferObject
                c.buffers[name] = BufferObject(name)
                c.buffer_names.add(name)
            c.bound_buffers[target] = name


def attrib_state_values(c, pname):
    """glGet values of the attribute stacks, or None for other names."""
    table = {E.GL_ATTRIB_STACK_DEPTH: (len(c.attrib_stack),),
             E.GL_CLIENT_ATTRIB_STACK_DEPTH: (len(c.client_attrib_stack),),
             E.GL_MAX_ATTRIB_STACK_DEPTH: (MAX_ATTRIB_STACK_DEPTH,),
             E.GL_MAX_CLIENT_ATTRIB_STACK_DEPTH: (MAX_CLIENT_ATTRIB_STACK_DEPTH,)}
    return table.get(pname)


EXTRA_STATE.append(attrib_state_values)

__all__ = ["glPushAttrib", "glPopAttrib", "glPushClientAttrib", "glPopClientAttrib"]
