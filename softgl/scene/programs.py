"""Materials with a GLSL fragment shader (``Material(fragment_shader=...)``): the program that
draws them, through the same shader seam as the GL facade's programs.

The vertex stage is :data:`VERTEX`: it hands the fragment shader the eye-space ``position``
and ``normal``, the texture coordinates ``uv`` and the vertex ``color``, whichever it
declares. GL's built-in state comes from the frame: the camera's matrices, the scene's
lights (``gl_LightSource[0..7]``, eye space), the material's colours as
``gl_FrontMaterial`` and the light products.
"""
import math
import re
import sys
from types import SimpleNamespace

import numpy as np

from ..core.lighting import (L_AMBIENT, L_DIFFUSE, L_SPECULAR, L_POSITION, L_SPOT_DIRECTION, L_SPOT_EXPONENT,
                             L_SPOT_COS_CUTOFF, L_CONSTANT_ATTENUATION, L_SPOT)
from ..glsl import program as glsl_program
from ..glsl.state import fill

VERTEX = """
varying vec3 position;
varying vec3 normal;
varying vec2 uv;
varying vec4 color;
void main() {
    position = vec3(gl_ModelViewMatrix * gl_Vertex);
    normal = gl_NormalMatrix * gl_Normal;
    uv = gl_MultiTexCoord0.st;
    color = gl_Color;
    gl_Position = ftransform();
}
"""
MAX_LIGHTS = 8
_PROGRAMS = {}


def check_fragment_shader(source):
    """Compile ``source`` as a fragment shader; a ValueError with the compiler's log if it fails."""
    unit, log = glsl_program.compile_shader("fragment", source)
    if unit is None:
        raise ValueError(f"material fragment_shader does not compile:\n{log.rstrip()}")
    return unit


def check_uniforms(source, uniforms):
    """A ValueError naming any of ``uniforms`` (name -> values) that the fragment shader
    ``source`` does not declare, or whose size is not its type's."""
    declared = check_fragment_shader(source).uniforms
    for name, value in uniforms.items():
        if name not in declared:
            raise ValueError(f"material uniform {name!r} is not declared by the fragment shader "
                             f"(it declares: {', '.join(sorted(declared)) or 'none'})")
        t = declared[name]
        if t.is_sampler:
            if value.size != 1 or value[0] != int(value[0]) or not 0 <= value[0] < 8:
                raise ValueError(f"material uniform {name!r} is a {t}: a texture unit 0-7, got {value.tolist()}")
        elif value.size != t.size:
            raise ValueError(f"material uniform {name!r} has {value.size} values; the shader's {t} takes {t.size}")


def program_for(source):
    """The linked program of the standard vertex stage and fragment shader ``source`` (cached)."""
    linked = _PROGRAMS.get(source)
    if linked is None:
        vertex, log = glsl_program.compile_shader("vertex", VERTEX)
        try:
            linked = glsl_program.link([vertex], [check_fragment_shader(source)])
        except glsl_program.LinkError as e:
            raise ValueError(f"material fragment_shader does not link:\n{e}") from None
        _PROGRAMS[source] = linked
    return linked


# a fragment shader that reads every varying of VERTEX: the layout a Python shading function gets
CARRIER = """
varying vec3 position;
varying vec3 normal;
varying vec2 uv;
varying vec4 color;
void main() { gl_FragColor = vec4(position + normal, 1.0) + vec4(uv, 0.0, 0.0) + color; }
"""
_FUNCTIONS = {}


def function_program(function):
    """A program whose fragment stage calls the Python ``function(position, normal, uv, color,
    lights) -> (r, g, b, a)`` (compiled by Numba) for each fragment: ``position`` and ``normal``
    eye-space 3-tuples, ``uv`` a 2-tuple, ``color`` a 4-tuple and ``lights`` the scene's lights
    as :func:`softgl.core.lighting.pack_light` rows, eye space, ``(L, L_COUNT)`` float64."""
    linked = _FUNCTIONS.get(function)
    if linked is not None:
        return linked
    import dataclasses
    from numba import carray, cfunc, njit
    from ..core.lighting import L_COUNT
    from ..core.programmable import FRAGMENT_SIGNATURE, OUT_WIDTH
    carrier = program_for(CARRIER)
    base = carrier.uniform_width           # the lights follow the vertex stage's built-in uniforms
    inputs = carrier.fragment_inputs
    pc, nc, uc, cc = (inputs[name] for name in ("position", "normal", "uv", "color"))
    shade = njit(function)

    def fragment(in_p, in_width, fc_p, front_facing, u_p, n_uniforms, tx_p, n_texels, tl_p, n_levels, tui_p, tuf_p,
                 out_p):
        inputs = carray(in_p, (4, in_width))
        frag_coord = carray(fc_p, (4, 4))
        out = carray(out_p, (4, OUT_WIDTH))
        u = carray(u_p, (n_uniforms,))
        n = int(u[base])
        lights = u[base + 1:base + 1 + n * L_COUNT].reshape((n, L_COUNT))
        for lane in range(4):
            v = inputs[lane]
            r, g, b, a = shade((v[pc], v[pc + 1], v[pc + 2]), (v[nc], v[nc + 1], v[nc + 2]), (v[uc], v[uc + 1]),
                               (v[cc], v[cc + 1], v[cc + 2], v[cc + 3]), lights)
            out[lane, 0], out[lane, 1], out[lane, 2], out[lane, 3] = r, g, b, a
            out[lane, 4], out[lane, 5] = frag_coord[lane, 2], 1.0
    try:
        compiled = cfunc(FRAGMENT_SIGNATURE, error_model="numpy")(fragment)
    except Exception as e:              # Numba's typing errors: the function does not fit
        text = re.sub(r"\x1b\[[0-9;]*m", "", str(e)).strip() or type(e).__name__
        raise ValueError(f"material fragment_function {function.__name__!r} does not compile with Numba "
                         f"(it takes position, normal, uv, color, lights and returns (r, g, b, a)):\n"
                         f"{text[:3000]}") from None
    linked = dataclasses.replace(carrier, fragment=compiled, uniform_width=base + 1 + MAX_LIGHTS * L_COUNT)
    _FUNCTIONS[function] = linked
    return linked


def function_uniforms(linked, state, lights):
    """The uniform array a Python shading function's program reads: the vertex stage's built-in
    uniforms, then the light count and the lights' rows."""
    values = fill(state, linked, np.zeros(linked.uniform_width))
    base = linked.uniform_width - 1 - MAX_LIGHTS * lights.shape[1]
    lights = lights[:MAX_LIGHTS]
    values[base] = len(lights)
    values[base + 1:base + 1 + lights.size] = lights.ravel()
    return values


def _light(row):
    """A packed eye-space light (:func:`softgl.core.lighting.pack_light`) as glLight's parameters."""
    cutoff = math.degrees(math.acos(min(max(row[L_SPOT_COS_CUTOFF], -1.0), 1.0))) if row[L_SPOT] else 180.0
    return SimpleNamespace(ambient=row[L_AMBIENT:L_AMBIENT + 4], diffuse=row[L_DIFFUSE:L_DIFFUSE + 4],
                           specular=row[L_SPECULAR:L_SPECULAR + 4], position=row[L_POSITION:L_POSITION + 4],
                           spot_direction=row[L_SPOT_DIRECTION:L_SPOT_DIRECTION + 3],
                           spot_exponent=row[L_SPOT_EXPONENT], spot_cutoff=cutoff,
                           attenuation=row[L_CONSTANT_ATTENUATION:L_CONSTANT_ATTENUATION + 3])


_DARK = SimpleNamespace(ambient=np.array([0.0, 0, 0, 1]), diffuse=np.array([0.0, 0, 0, 1]),
                        specular=np.array([0.0, 0, 0, 1]), position=np.array([0.0, 0, 1, 0]),
                        spot_direction=np.array([0.0, 0, -1]), spot_exponent=0.0, spot_cutoff=180.0,
                        attenuation=np.array([1.0, 0, 0]))


def frame_state(frame, world, material):
    """The GL state :func:`softgl.glsl.state.state_values` reads, from a frame, an instance's
    world transform and its material."""
    unit = SimpleNamespace(env=SimpleNamespace(color=np.zeros(4)), eye_planes=np.zeros((4, 4)),
                           object_planes=np.zeros((4, 4)))
    lights = [_light(row) for row in frame.lights[:MAX_LIGHTS]]
    fog = frame.scene.fog
    return SimpleNamespace(
        modelview=frame.eye_from_world @ world, projection=frame.clip_from_eye,
        texture_stacks=[[np.eye(4)]] * 8, depth_range=(0.0, 1.0), clip_planes=[np.zeros(4)] * 6,
        point_size=1.0, point_size_min=0.0, point_size_max=255.0, point_fade_threshold=1.0,
        point_attenuation=(1.0, 0.0, 0.0), material=material.gl_rows(),
        lights=lights + [_DARK] * (MAX_LIGHTS - len(lights)),
        scene_ambient=np.asarray(frame.ambient, np.float64), units=[unit] * 8,
        fog_color=np.asarray(fog.color if fog else np.zeros(4), np.float64),
        fog_density=fog.density if fog else 1.0, fog_start=fog.start if fog else 0.0, fog_end=fog.end if fog else 1.0)


def draw(fb, call, geometry, raster, frame, world, material, textures):
    """Draw ``call`` with the material's program into ``fb``."""
    from ..core.programmable import draw_program
    if material.fragment_function is None:
        linked = program_for(material.fragment_shader)
        draw_program(fb, call, geometry, raster, linked, uniform_values(linked, material, frame_state(frame, world,
                     material)), textures, {})
        return
    linked = function_program(material.fragment_function)
    uniforms = function_uniforms(linked, frame_state(frame, world, material), frame.lights)
    # an exception the function raises can't leave Numba's compiled code: Python reports it as
    # "unraisable"; the first is kept here and raised once the draw is done
    raised = []
    hook = sys.unraisablehook
    sys.unraisablehook = lambda report: raised.append(report.exc_value) if not raised else None
    try:
        draw_program(fb, call, geometry, raster, linked, uniforms, textures, {})
    finally:
        sys.unraisablehook = hook
    if raised:
        raise ValueError(f"material fragment_function {material.fragment_function.__name__!r} raised "
                         f"{raised[0]!r} while shading")


def uniform_values(linked, material, state):
    """The program's uniform array: GL's state, then the material's ``uniforms`` by name (a
    name the shader does not read is left out; a wrong size is an error naming it)."""
    values = fill(state, linked, np.zeros(max(linked.uniform_width, 1)))
    for name, value in material.uniforms.items():
        if name not in linked.uniforms:
            continue
        t, off = linked.uniforms[name]
        if value.size != t.size:
            raise ValueError(f"material uniform {name!r} has {value.size} values; the shader's {t} takes {t.size}")
        values[off:off + t.size] = value.astype(np.float32)
    return values
