"""Shaders and programs: compiling a shader's source, linking a program's stages, and the
Numba module of a linked program's two stages.

:func:`compile_shader` preprocesses, parses and checks one shader (its info log names
``0:LINE(COLUMN)`` as Mesa's does). :func:`link` compiles a program's stages together: the
fragment shader first, so that its varyings fix the columns the vertex shader writes;
then it generates Python source for both, as the two C-callable functions of the shader
seam (:mod:`softgl.core.programmable`, whose drivers call them), writes it into the kernel
cache (one file per program text, so a second run, or a second program with the same
shaders, compiles nothing) and imports it.
"""
import hashlib
import re
import importlib.util
import os
import sys
import threading

import numpy as np
from dataclasses import dataclass

from ..core.programmable import OUT_WIDTH, output_column
from . import syntax
from .compiler import Compiler, GLSLError, MAX_VERTEX_ATTRIBS
from .preprocessor import preprocess
from .types import Type

HERE = os.path.dirname(os.path.abspath(__file__))
_SPACES = re.compile(r"[ \t\r\f\v]+")

# what a fragment shader's built-in inputs read of the vertex shader's outputs
FRAGMENT_FROM_VERTEX = {"gl_Color": "gl_FrontColor", "gl_SecondaryColor": "gl_FrontSecondaryColor"}
CLAMPED_OUTPUTS = ("gl_FrontColor", "gl_BackColor", "gl_FrontSecondaryColor", "gl_BackSecondaryColor")

# A program without a vertex (or fragment) shader runs GL's fixed-function vertex (or fragment)
# processing (GL 2.0 section 2.15): these stand-ins give the varying layout the two meet in, and
# write (or read) every built-in varying; their code never runs (softgl.core.programmable)
DEFAULT_VERTEX = """
void main() {
    gl_Position = ftransform();
    gl_FrontColor = gl_Color;
    gl_BackColor = gl_Color;
    gl_FrontSecondaryColor = gl_SecondaryColor;
    gl_BackSecondaryColor = gl_SecondaryColor;
    for (int i = 0; i < 8; i++)
        gl_TexCoord[i] = vec4(0.0);
    gl_FogFragCoord = 0.0;
}
"""
DEFAULT_FRAGMENT = """
void main() {
    gl_FragColor = gl_Color + gl_SecondaryColor + gl_TexCoord[0] * gl_FogFragCoord;
}
"""


@dataclass
class Unit:
    """One compiled shader: its tree, GLSL version and the preprocessed text's line numbers."""
    stage: str
    tree: object
    version: int
    lines: list
    uniforms: dict = None      # the uniforms it declares: name -> Type


def _message(lines, line, col, message, kind="error"):
    if line == 0 and col == 0:                  # no place in the source (Mesa's 0:0(0))
        return f"0:0(0): {kind}: {message}"
    number = lines[line] if 0 <= line < len(lines) else (lines[-1] if lines else line + 1)
    return f"0:{number}({col}): {kind}: {message}"


def compile_shader(stage, source):
    """Compile one shader. Returns ``(unit or None, info log)``; a unit is the shader's
    checked tree, linked later with the program's other shaders."""
    pre = preprocess(source, stage)
    log = list(pre.log)
    if not pre.ok:
        return None, "\n".join(log) + "\n"
    # glcpp writes each run of white space as one space: Mesa's columns count in its output
    text = "\n".join(_SPACES.sub(" ", line) for line in pre.text.split("\n"))
    try:
        tree = syntax.parse(text)
    except syntax.SyntaxProblem as e:
        log.append(_message(pre.lines, e.line, e.col, e.message))
        return None, "\n".join(log) + "\n"
    for name, behaviour in pre.extensions.items():
        if behaviour in ("require",):
            log.append(f"0:1(1): error: extension `{name}' unsupported in {stage} shader")
            return None, "\n".join(log) + "\n"
    unit = Unit(stage, tree, pre.version, pre.lines)
    try:
        c = Compiler(stage, pre.version)
        c.recover = True
        c.compile_unit(tree)
        if c.errors:
            log += [_message(pre.lines, e.line, e.col, e.message) for e in c.errors]
            return None, "\n".join(log) + "\n"
        unit.uniforms = {name: t for name, (t, _) in c.uniform_layout.items()}
    except GLSLError as e:
        log.append(_message(pre.lines, e.line, e.col, e.message))
        return None, "\n".join(log) + "\n"
    except RecursionError:
        log.append("0:1(1): error: expression nesting too deep")
        return None, "\n".join(log) + "\n"
    return unit, ("\n".join(log) + "\n") if log else ""


class LinkError(Exception):
    pass


@dataclass
class Leaf:
    """One uniform location: a scalar, vector or matrix (or one element of an array of them)."""
    name: str            # as glGetUniformLocation takes it: "light.color", "weights[2]"
    type: Type           # the element's type
    offset: int          # into U
    array_name: str      # the whole array's name ("weights") or the name itself
    index: int           # element index in its array (0 when not an array)
    length: int          # the array's length (1 when not an array)


@dataclass
class Linked:
    """A linked program: its uniform layout, attributes, varying layout and kernels."""
    uniform_width: int
    uniforms: dict               # name -> (Type, offset), the user's
    builtin_uniforms: dict       # name -> (Type, offset), GL state
    leaves: list                 # [Leaf], index = uniform location
    attributes: dict             # name -> (Type, column in ATTR)
    attribute_width: int
    locations: dict              # attribute name -> generic location
    var_width: int
    samplers: dict               # uniform offset -> sampler Type
    writes_depth: bool
    module: object = None
    source: str = ""
    vertex: object = None        # the stages as cfuncs of softgl.core.programmable's signatures
    fragment: object = None
    point_size_column: int = None    # the varying column of gl_PointSize, when the vertex shader writes it
    point_coord_column: int = None   # of gl_PointCoord, when the fragment shader reads it
    two_side: object = None          # (k, 3) int64: front column, back column, width (two-sided colour)
    discards: bool = False           # the fragment shader may discard
    clip_vertex_column: int = None   # of gl_ClipVertex, when the vertex shader writes it (user clip planes)
    fragment_inputs: dict = None     # the fragment shader's inputs: name -> varying column
    writes_data: bool = False        # the fragment shader writes gl_FragData[], one colour per draw buffer,
                                     # not gl_FragColor, one for all
    fixed_vertex: bool = False       # no vertex shader: GL's fixed-function vertex processing runs
    fixed_fragment: bool = False     # no fragment shader: GL's texturing, colour sum and fog run
    columns: dict = None             # varying name (the vertex stage's, gl_FrontColor ...) -> column

    def output_column(self, k):
        """The fragment shader's output column (:data:`softgl.core.programmable.OUT_WIDTH`)
        of draw buffer k's colour."""
        return output_column(k) if self.writes_data else 0


def _leaves(name, t, offset, out):
    if t.is_struct and not t.is_array:
        for fname, ft in t.fields:
            off, _ = t.field(fname)
            _leaves(f"{name}.{fname}", ft, offset + off, out)
        return
    if t.is_array:
        et = t.element
        for k in range(t.array):
            if et.is_struct:
                _leaves(f"{name}[{k}]", et, offset + k * et.size, out)
            else:
                out.append(Leaf(f"{name}[{k}]", et, offset + k * et.size, name, k, t.array))
        return
    out.append(Leaf(name, t, offset, name, 0, 1))


def _stage(stage, units, uniform_layout, input_layout=None):
    version = max(u.version for u in units)
    c = Compiler(stage, version, uniform_layout=uniform_layout, input_layout=input_layout,
                 depth=2 if stage == "vertex" else 1)
    for u in units:
        try:
            c.compile_unit(u.tree)
        except GLSLError as e:
            if getattr(e, "at_link", False):
                raise LinkError(f"error: {e.message}") from None
            raise LinkError(_message(u.lines, e.line, e.col, e.message)) from None
    try:
        c.run_main()
    except GLSLError as e:
        if "main() not defined" in e.message:
            raise LinkError(f"error: {stage} shader lacks `main'") from None
        raise LinkError(_message(units[-1].lines, e.line, e.col, e.message)) from None
    return c


def link(vertex_units, fragment_units, bindings=None):
    """Link a program. ``bindings``: glBindAttribLocation's name -> location. Returns a
    :class:`Linked`; raises :class:`LinkError` with the log's text."""
    bindings = bindings or {}
    fixed_vertex, fixed_fragment = not vertex_units, not fragment_units
    if fixed_vertex:
        vertex_units = [compile_shader("vertex", DEFAULT_VERTEX)[0]]
    if fixed_fragment:
        fragment_units = [compile_shader("fragment", DEFAULT_FRAGMENT)[0]]
    for units, stage in ((vertex_units, "vertex"), (fragment_units, "fragment")):
        if len({u.version for u in units}) > 1:
            raise LinkError(f"error: {stage} shaders of different GLSL versions")
    uniform_layout = {}
    try:
        frag = _stage("fragment", fragment_units, uniform_layout)
        # the varyings' columns: the fragment shader's inputs; a vertex output feeds the input
        # it names (gl_FrontColor feeds gl_Color)
        var_columns = {FRAGMENT_FROM_VERTEX.get(name, name): col for name, (t, col) in frag.interface.inputs.items()}
        vert = _stage("vertex", vertex_units, uniform_layout)
    except RecursionError:
        raise LinkError("error: expression nesting too deep") from None
    for name, (t, col) in frag.interface.inputs.items():
        if name.startswith("gl_"):
            continue
        out = vert.interface.outputs.get(name)
        # as Mesa: a varying the fragment shader reads must be one the vertex shader writes
        if name in frag.interface.used and (out is None or name not in vert.interface.written):
            raise LinkError(f"error: fragment shader varying {name} not written by vertex shader\n.")
        if out is not None and out.type != t:
            raise LinkError(f"error: vertex shader output `{name}' declared as type `{out.type}', but fragment "
                            f"shader input declared as type `{t}'")
    var_width = max(frag.interface.input_width, 1)
    clip_vertex_column = None
    if "gl_ClipVertex" in vert.interface.written:
        clip_vertex_column = var_width
        var_columns["gl_ClipVertex"] = var_width
        var_width += 4
    point_size_column = None
    if "gl_PointSize" in vert.interface.outputs:
        point_size_column = var_width
        var_columns["gl_PointSize"] = var_width
        var_width += 1
    # GL_VERTEX_PROGRAM_TWO_SIDE: back faces read the back colours in the front colours' place
    two_side = []
    for front, back, reads in (("gl_FrontColor", "gl_BackColor", "gl_Color"),
                               ("gl_FrontSecondaryColor", "gl_BackSecondaryColor", "gl_SecondaryColor")):
        if back in vert.interface.outputs and reads in frag.interface.inputs:
            var_columns[back] = var_width
            two_side.append((var_columns[front], var_width, 4))
            var_width += 4
    point_coord = frag.interface.inputs.get("gl_PointCoord")
    attributes = vert.interface.inputs
    locations = _attribute_locations(attributes, bindings)
    uniforms = {**frag.interface.uniforms, **vert.interface.uniforms}
    used = frag.interface.used | vert.interface.used
    builtin = {name: v for name, v in {**frag.interface.builtin_uniforms, **vert.interface.builtin_uniforms}.items()
               if name in used}
    width = max([off + t.size for t, off in uniform_layout.values()], default=0)
    leaves = []
    for name, (t, off) in uniforms.items():
        if name in used:                # as Mesa, a uniform the code never reads is not active
            _leaves(name, t, off, leaves)
    samplers = {}
    for leaf in leaves:
        if leaf.type.is_sampler:
            samplers[leaf.offset] = leaf.type
    source = _source(vert, frag, var_columns)
    linked = Linked(width, uniforms, builtin, leaves, attributes, vert.interface.input_width, locations,
                    var_width, samplers, "gl_FragDepth" in frag.interface.written, source=source,
                    writes_data="gl_FragData" in frag.interface.outputs,
                    fixed_vertex=fixed_vertex, fixed_fragment=fixed_fragment, columns=dict(var_columns),
                    point_size_column=point_size_column,
                    point_coord_column=point_coord[1] if point_coord is not None else None,
                    two_side=np.array(two_side, np.int64).reshape(-1, 3), discards=frag.interface.discards,
                    clip_vertex_column=clip_vertex_column,
                    fragment_inputs={name: col for name, (t, col) in frag.interface.inputs.items()})
    try:
        linked.module = _load(source)
        linked.vertex, linked.fragment = linked.module.vertex_shader, linked.module.fragment_shader
        from ..core.programmable import compile_kernels
        compile_kernels(linked)
    except Exception as e:          # a shader the code generator got wrong: a log, never a crash
        raise LinkError(f"error: internal compiler error: {type(e).__name__}: {str(e)[:2000]}") from None
    return linked


def _attribute_locations(attributes, bindings):
    """Generic locations of the user's attributes: glBindAttribLocation's, else the lowest free
    from 1 (0 is gl_Vertex's alias)."""
    locations = {}
    used = {0} if "gl_Vertex" in attributes else set()
    for name in attributes:
        if name.startswith("gl_"):
            continue
        if name in bindings:
            locations[name] = bindings[name]
            used.add(bindings[name])
    for name in attributes:
        if name.startswith("gl_") or name in locations:
            continue
        loc = next((k for k in range(MAX_VERTEX_ATTRIBS) if k not in used), None)
        if loc is None:
            raise LinkError("error: too many vertex attributes")
        locations[name] = loc
        used.add(loc)
    return locations


HEADER = """\
import math
import numpy as np
from numba import carray, cfunc
from softgl.core.programmable import VERTEX_SIGNATURE, FRAGMENT_SIGNATURE
from softgl.core.texture import U_I_COUNT, U_F_COUNT, MAX_TEXTURE_UNITS
from softgl.glsl.runtime import (_idiv, _to_int, _sqrt, _inversesqrt, _inv, _div, _log, _log2, _asin, _acos, _pow,
                                 _sign, _smoothstep, _quad_lod, _fixed_lod, _texel)
"""

_ARRAYS = """\
    U = carray(U_p, (n_uniforms,))
    TX = carray(TX_p, (n_texels, 4))
    TL = carray(TL_p, (n_levels, 4))
    TUI = carray(TUI_p, (MAX_TEXTURE_UNITS, U_I_COUNT))
    TUF = carray(TUF_p, (MAX_TEXTURE_UNITS, U_F_COUNT))"""


def _source(vert, frag, var_columns):
    """The Python of a program's two stages, as cfuncs of the shader seam's signatures
    (:mod:`softgl.core.programmable`)."""
    lines = [HEADER, "", "@cfunc(VERTEX_SIGNATURE, cache=True, error_model=\"numpy\")",
             "def vertex_shader(lo, hi, n, ATTR_p, attr_width, U_p, n_uniforms, TX_p, n_texels, TL_p, n_levels, "
             "TUI_p, TUF_p, CLIP_p, VAR_p, var_width):",
             "    ATTR = carray(ATTR_p, (n, attr_width))", "    CLIP = carray(CLIP_p, (n, 4))",
             "    VAR = carray(VAR_p, (n, var_width))", _ARRAYS,
             "    for i in range(lo, hi):", "        IN0 = ATTR[i]"]
    lines += vert.prologue.lines + vert.code.lines
    outs = vert.interface.outputs
    pos = outs.get("gl_Position")
    for k in range(4):
        lines.append(f"        CLIP[i, {k}] = {pos.comps[k][0] if pos is not None else '0.0'}")
    for name, col in var_columns.items():
        val = outs.get(name)
        if val is None:
            continue
        for c in range(val.type.size):
            atom = val.comps[c][0]
            if name in CLAMPED_OUTPUTS:
                atom = f"min(max({atom}, 0.0), 1.0)"
            lines.append(f"        VAR[i, {col + c}] = {atom}")
    lines += ["", "", "@cfunc(FRAGMENT_SIGNATURE, cache=True, error_model=\"numpy\")",
              "def fragment_shader(IN_p, in_width, FC_p, front_facing, U_p, n_uniforms, TX_p, n_texels, TL_p, "
              "n_levels, TUI_p, TUF_p, OUT_p):",
              "    IN = carray(IN_p, (4, in_width))", "    FCS = carray(FC_p, (4, 4))",
              f"    OUT = carray(OUT_p, (4, {OUT_WIDTH}))", "    IN0, IN1, IN2, IN3 = IN[0], IN[1], IN[2], IN[3]",
              "    FC0, FC1, FC2, FC3 = FCS[0], FCS[1], FCS[2], FCS[3]",
              "    FF = front_facing != 0", _ARRAYS]
    lines += frag.prologue.lines + frag.code.lines
    fouts = frag.interface.outputs
    color = fouts.get("gl_FragColor") or fouts.get("gl_FragData")
    depth = fouts.get("gl_FragDepth")
    outputs = len(color.comps) // 4 if color is not None else 1
    for l in range(4):
        for o in range(outputs):
            for k in range(4):
                atom = color.comps[4 * o + k][l] if color is not None else '0.0'
                lines.append(f"    OUT[{l}, {output_column(o) + k}] = {atom}")
        lines.append(f"    OUT[{l}, 4] = {depth.comps[0][l] if depth is not None else f'FC{l}[2]'}")
        alive = frag.alive[l] if frag.alive is not None else "True"
        lines.append(f"    OUT[{l}, 5] = 1.0 if {alive} else 0.0")
    return "\n".join(lines) + "\n"


_MODULES = {}
_LOCK = threading.Lock()


def _runtime_hash():
    """A hash of what generated modules import (the helpers and the seam's signatures)."""
    from ..core.kernel_cache import _source_hash
    return _source_hash(os.path.join(HERE, "runtime.py")) + _source_hash(os.path.join(HERE, "..", "core",
                                                                                      "programmable.py"))


def _load(source):
    """Import ``source`` as a module filed in the kernel cache under its hash."""
    from .. import kernel_cache_dir
    key = hashlib.sha256((_runtime_hash() + source).encode()).hexdigest()[:20]
    with _LOCK:
        if key in _MODULES:
            return _MODULES[key]
        folder = os.path.join(kernel_cache_dir(), "glsl")
        os.makedirs(folder, exist_ok=True)
        path = os.path.join(folder, f"program_{key}.py")
        if not os.path.exists(path):
            tmp = f"{path}.{os.getpid()}.tmp"
            with open(tmp, "w") as f:
                f.write(source)
            os.replace(tmp, path)
        name = f"softgl_glsl_program_{key}"
        spec = importlib.util.spec_from_file_location(name, path)
        module = importlib.util.module_from_spec(spec)
        sys.modules[name] = module
        spec.loader.exec_module(module)
        _MODULES[key] = module
        return module
