"""GL 2.0's shader and program objects, uniforms and generic vertex attributes, with the
ARB_shader_objects names PyOpenGL programs also use (GL 2.1 section 2.15).

The GLSL work is :mod:`softgl.glsl`: glCompileShader compiles and checks one shader,
glLinkProgram links a program's shaders into kernels; a draw with a program current goes
through :func:`softgl.core.programmable.draw_program`. Objects live in the context's
``glsl_objects`` (shaders and programs share one name space, as in GL).
"""
import dataclasses
from dataclasses import dataclass, field

import numpy as np

from ..glsl import program as glsl_program
from ..glsl.compiler import MAX_VERTEX_ATTRIBS
from . import _enums as E
from .dispatch import glfunc, invalid_enum, invalid_operation, invalid_value
from .queries import EXTRA_STATE

STAGES = {E.GL_VERTEX_SHADER: "vertex", E.GL_FRAGMENT_SHADER: "fragment"}
MAX_COMBINED_TEXTURE_IMAGE_UNITS = 8      # samplers address the context's 8 texture units
# GL 2.0's implementation limits, as glGet gives them (the compiler holds shaders to them)
LIMITS = {E.GL_MAX_VERTEX_ATTRIBS: MAX_VERTEX_ATTRIBS, E.GL_MAX_VARYING_FLOATS: 64,
          E.GL_MAX_VERTEX_UNIFORM_COMPONENTS: 4096, E.GL_MAX_FRAGMENT_UNIFORM_COMPONENTS: 4096,
          E.GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS: MAX_COMBINED_TEXTURE_IMAGE_UNITS,
          E.GL_MAX_VERTEX_TEXTURE_IMAGE_UNITS: MAX_COMBINED_TEXTURE_IMAGE_UNITS,
          E.GL_MAX_TEXTURE_IMAGE_UNITS: MAX_COMBINED_TEXTURE_IMAGE_UNITS}


@dataclass
class ShaderObject:
    kind: int
    source: str = None
    unit: object = None
    compiled: bool = False
    log: str = ""
    delete_pending: bool = False
    attached_to: set = field(default_factory=set)


@dataclass
class ProgramObject:
    shaders: list = field(default_factory=list)
    linked: object = None            # softgl.glsl.program.Linked, once linked
    link_status: bool = False
    validate_status: bool = False
    log: str = ""
    bindings: dict = field(default_factory=dict)
    uniforms: np.ndarray = None      # the user's uniform values, float64
    delete_pending: bool = False


def _objects(c):
    return c.glsl_objects


def _name(value):
    try:
        n = int(value)
    except (TypeError, ValueError, OverflowError):
        return None
    return n


def _object(c, name, kind):
    """The object ``name`` of ``kind`` (ShaderObject or ProgramObject); GL_INVALID_VALUE for no
    object, GL_INVALID_OPERATION for one of the other kind, and None then."""
    obj = _objects(c).get(_name(name))
    if obj is None:
        invalid_value(c)
        return None
    if not isinstance(obj, kind):
        invalid_operation(c)
        return None
    return obj


def _shader(c, name):
    return _object(c, name, ShaderObject)


def _program(c, name):
    return _object(c, name, ProgramObject)


def _text(value):
    if isinstance(value, bytes):
        return value.decode("utf-8", "replace")
    if isinstance(value, str):
        return value
    if isinstance(value, (list, tuple)):
        return "".join(_text(v) for v in value)
    raise TypeError(f"shader source must be str, bytes or a sequence of them, not {type(value).__name__}")


def _new(c, obj):
    objs = _objects(c)
    name = c.glsl_next
    c.glsl_next += 1
    objs[name] = obj
    return name


@glfunc(listable=False)
def glCreateShader(c, shader_type):
    if shader_type not in STAGES:
        invalid_enum(c)
        return 0
    return _new(c, ShaderObject(int(shader_type)))


@glfunc(listable=False)
def glShaderSource(c, shader, *args):
    """PyOpenGL's ``glShaderSource(shader, source)`` (a string or a list of strings) or C's
    ``glShaderSource(shader, count, strings, lengths)``."""
    if len(args) == 1:
        strings = args[0]
    elif len(args) in (2, 3):
        count, strings = args[0], args[1]
        if _name(count) is None or int(count) < 0:
            return invalid_value(c)
        if isinstance(strings, (list, tuple)):
            strings = list(strings)[:int(count)]
            lengths = args[2] if len(args) == 3 else None
            if lengths is not None:
                strings = [s[:int(n)] if n is not None and int(n) >= 0 else s for s, n in zip(strings, lengths)]
    else:
        raise TypeError("glShaderSource(shader, source) or glShaderSource(shader, count, strings, lengths)")
    obj = _shader(c, shader)
    if obj is None:
        return None
    try:
        obj.source = _text(strings)
    except TypeError:
        return invalid_value(c)
    return None


@glfunc(listable=False)
def glCompileShader(c, shader):
    obj = _shader(c, shader)
    if obj is None:
        return
    unit, log = glsl_program.compile_shader(STAGES[obj.kind], obj.source or "")
    obj.unit, obj.compiled, obj.log = unit, unit is not None, log


@glfunc(listable=False)
def glCreateProgram(c):
    return _new(c, ProgramObject())


def _program_and_shader(c, program, shader):
    """``(program, shader)`` objects, or None after GL's error for a bad name or kind."""
    p = _program(c, program)
    if p is None:
        return None
    s = _shader(c, shader)
    return None if s is None else (p, s)


@glfunc(listable=False)
def glAttachShader(c, program, shader):
    found = _program_and_shader(c, program, shader)
    if found is None:
        return
    p, s = found
    if int(shader) in p.shaders:
        return invalid_operation(c)
    p.shaders.append(int(shader))
    s.attached_to.add(int(program))


@glfunc(listable=False)
def glDetachShader(c, program, shader):
    found = _program_and_shader(c, program, shader)
    if found is None:
        return
    p, s = found
    if int(shader) not in p.shaders:
        return invalid_operation(c)
    p.shaders.remove(int(shader))
    s.attached_to.discard(int(program))
    if s.delete_pending and not s.attached_to:
        del _objects(c)[int(shader)]


@glfunc(listable=False)
def glBindAttribLocation(c, program, index, name):
    p = _program(c, program)
    if p is None:
        return
    if _name(index) is None or not 0 <= int(index) < MAX_VERTEX_ATTRIBS:
        return invalid_value(c)
    name = _text(name)
    if name.startswith("gl_"):
        return invalid_operation(c)
    p.bindings[name] = int(index)


@glfunc(listable=False)
def glLinkProgram(c, program):
    p = _program(c, program)
    if p is None:
        return
    objs = _objects(c)
    shaders = [objs[s] for s in p.shaders]
    if any(not s.compiled for s in shaders):
        p.link_status, p.linked, p.log = False, None, "error: linking with uncompiled/unspecialized shader\n"
        return
    units = {"vertex": [s.unit for s in shaders if s.kind == E.GL_VERTEX_SHADER],
             "fragment": [s.unit for s in shaders if s.kind == E.GL_FRAGMENT_SHADER]}
    if not units["vertex"] and not units["fragment"]:
        # as Mesa's compatibility profile: it links, and draws with it use the fixed function
        p.link_status, p.linked, p.log = True, None, ""
        p.uniforms = np.zeros(1)
        return
    try:
        linked = glsl_program.link(units["vertex"], units["fragment"], p.bindings)
    except glsl_program.LinkError as e:
        p.link_status, p.linked, p.log = False, None, str(e).rstrip("\n") + "\n"
        return
    p.linked, p.link_status, p.log = linked, True, ""
    p.uniforms = np.zeros(max(linked.uniform_width, 1), np.float64)


@glfunc(listable=False)
def glUseProgram(c, program):
    _objects(c)
    if _name(program) is None:
        return invalid_value(c)
    if int(program) == 0:
        _release(c)
        c.program = 0
        return
    p = _program(c, program)
    if p is None:
        return
    if not p.link_status:
        return invalid_operation(c)
    _release(c)
    c.program = int(program)


def _release(c):
    old = _objects(c).get(c.program)
    if isinstance(old, ProgramObject) and old.delete_pending:
        _delete_program(c, c.program)


def _delete_program(c, name):
    objs = _objects(c)
    p = objs.pop(name)
    for s in p.shaders:
        sh = objs.get(s)
        if sh is not None:
            sh.attached_to.discard(name)
            if sh.delete_pending and not sh.attached_to:
                del objs[s]


@glfunc(listable=False)
def glDeleteShader(c, shader):
    if _name(shader) == 0:
        return
    s = _shader(c, shader)
    if s is None:
        return
    if s.attached_to:
        s.delete_pending = True
    else:
        del _objects(c)[int(shader)]


@glfunc(listable=False)
def glDeleteProgram(c, program):
    if _name(program) == 0:
        return
    p = _program(c, program)
    if p is None:
        return
    if c.program == int(program):
        p.delete_pending = True
    else:
        _delete_program(c, int(program))


@glfunc(listable=False)
def glIsShader(c, shader):
    return isinstance(_objects(c).get(_name(shader)), ShaderObject)


@glfunc(listable=False)
def glIsProgram(c, program):
    return isinstance(_objects(c).get(_name(program)), ProgramObject)


@glfunc(listable=False)
def glValidateProgram(c, program):
    p = _program(c, program)
    if p is None:
        return
    problem = _sampler_conflict(c, p) if p.link_status else "program not linked"
    p.validate_status = problem is None
    p.log = "" if problem is None else f"error: {problem}\n"


def _result(value, params):
    if params is not None:
        try:
            params[0] = value
        except (TypeError, IndexError):
            pass
        return None
    return value


@glfunc(listable=False)
def glGetShaderiv(c, shader, pname, params=None):
    s = _shader(c, shader)
    if s is None:
        return None
    values = {E.GL_SHADER_TYPE: s.kind, E.GL_DELETE_STATUS: int(s.delete_pending),
              E.GL_COMPILE_STATUS: int(s.compiled), E.GL_INFO_LOG_LENGTH: len(s.log) + 1 if s.log else 0,
              E.GL_SHADER_SOURCE_LENGTH: len(s.source) + 1 if s.source else 0}
    if pname not in values:
        return invalid_enum(c)
    return _result(values[pname], params)


def _active_uniforms(p):
    """[(name, size, GL type)] of the program's active uniforms, arrays as name[0]."""
    out, seen = [], set()
    if p.linked is None:
        return out
    for leaf in p.linked.leaves:
        if leaf.array_name in seen and leaf.length > 1:
            continue
        seen.add(leaf.array_name)
        name = f"{leaf.array_name}[0]" if leaf.length > 1 else leaf.name
        out.append((name, leaf.length, _gl_type(leaf.type)))
    for name, (t, _) in sorted(p.linked.builtin_uniforms.items()):     # GL's state the program reads
        if not t.is_struct and not (t.is_array and t.element.is_struct):
            out.append((f"{name}[0]" if t.is_array else name, t.array or 1, _gl_type(t.element)))
    return out


def _leaves(p):
    """The uniform locations of a linked program (none for one without shaders)."""
    return p.linked.leaves if p.linked is not None else []


def _active_attributes(p):
    if p.linked is None:
        return []
    return [(name, 1, _gl_type(t)) for name, (t, col) in p.linked.attributes.items()]


def _gl_type(t):
    if t.is_sampler:
        return {"sampler1D": E.GL_SAMPLER_1D, "sampler2D": E.GL_SAMPLER_2D, "sampler3D": E.GL_SAMPLER_3D,
                "samplerCube": E.GL_SAMPLER_CUBE, "sampler1DShadow": E.GL_SAMPLER_1D_SHADOW,
                "sampler2DShadow": E.GL_SAMPLER_2D_SHADOW}[t.base]
    if t.is_matrix:
        if t.cols == t.rows:
            return getattr(E, f"GL_FLOAT_MAT{t.cols}")
        return getattr(E, f"GL_FLOAT_MAT{t.cols}x{t.rows}")
    prefix = {"float": "GL_FLOAT", "int": "GL_INT", "bool": "GL_BOOL"}[t.base]
    return getattr(E, prefix if t.rows == 1 else f"{prefix}_VEC{t.rows}")


@glfunc(listable=False)
def glGetProgramiv(c, program, pname, params=None):
    p = _program(c, program)
    if p is None:
        return None
    uniforms, attributes = _active_uniforms(p), _active_attributes(p)
    values = {E.GL_DELETE_STATUS: int(p.delete_pending), E.GL_LINK_STATUS: int(p.link_status),
              E.GL_VALIDATE_STATUS: int(p.validate_status), E.GL_INFO_LOG_LENGTH: len(p.log) + 1 if p.log else 0,
              E.GL_ATTACHED_SHADERS: len(p.shaders), E.GL_ACTIVE_UNIFORMS: len(uniforms),
              E.GL_ACTIVE_UNIFORM_MAX_LENGTH: max([len(n) + 1 for n, _, _ in uniforms], default=0),
              E.GL_ACTIVE_ATTRIBUTES: len(attributes),
              E.GL_ACTIVE_ATTRIBUTE_MAX_LENGTH: max([len(n) + 1 for n, _, _ in attributes], default=0)}
    if pname not in values:
        return invalid_enum(c)
    return _result(values[pname], params)


def _log_result(log, max_length=None):
    if not log:
        return ""           # as PyOpenGL gives an empty log: a str
    data = log.encode()
    if max_length is not None and _name(max_length) is not None and int(max_length) > 0:
        data = data[:int(max_length) - 1]
    return data


@glfunc(listable=False)
def glGetShaderInfoLog(c, shader, max_length=None, *rest):
    s = _shader(c, shader)
    return b"" if s is None else _log_result(s.log, max_length)


@glfunc(listable=False)
def glGetProgramInfoLog(c, program, max_length=None, *rest):
    p = _program(c, program)
    return b"" if p is None else _log_result(p.log, max_length)


@glfunc(listable=False)
def glGetShaderSource(c, shader, max_length=None, *rest):
    s = _shader(c, shader)
    return b"" if s is None else _log_result(s.source or "", max_length)


@glfunc(listable=False)
def glGetAttachedShaders(c, program, *rest):
    p = _program(c, program)
    return [] if p is None else list(p.shaders)


def _active(c, program, index, listing):
    """Entry ``index`` of a program's ``listing`` (active uniforms or attributes) as PyOpenGL
    returns it, ``(name bytes, size, GL type)``."""
    p = _program(c, program)
    if p is None:
        return None
    entries = listing(p)
    if _name(index) is None or not 0 <= int(index) < len(entries):
        return invalid_value(c)
    name, size, gl_type = entries[int(index)]
    return name.encode(), size, gl_type


@glfunc(listable=False)
def glGetActiveUniform(c, program, index, *rest):
    return _active(c, program, index, _active_uniforms)


@glfunc(listable=False)
def glGetActiveAttrib(c, program, index, *rest):
    return _active(c, program, index, _active_attributes)


def _linked(c, program):
    """The program ``program`` if it linked; else None, after GL_INVALID_VALUE or
    GL_INVALID_OPERATION (the location queries' errors)."""
    p = _program(c, program)
    if p is not None and not p.link_status:
        invalid_operation(c)
        return None
    return p


@glfunc(listable=False)
def glGetAttribLocation(c, program, name):
    p = _linked(c, program)
    if p is None:
        return -1
    name = _text(name)
    if name.startswith("gl_") or p.linked is None:
        return -1
    return p.linked.locations.get(name, -1)


@glfunc(listable=False)
def glGetUniformLocation(c, program, name):
    p = _linked(c, program)
    if p is None:
        return -1
    name = _text(name).strip()
    if name.startswith("gl_"):
        return -1
    for loc, leaf in enumerate(_leaves(p)):
        if leaf.name == name or (leaf.index == 0 and leaf.length > 1 and leaf.array_name == name):
            return loc
    return -1


# ----- uniforms -----

def _current_program(c):
    _objects(c)
    p = _objects(c).get(c.program) if c.program else None
    if p is None:
        invalid_operation(c)
        return None
    return p


def _set_uniform(c, location, values, kind, size, count=1, columns=1, transpose=False):
    """Write ``count`` elements of ``size`` components (``columns`` of them for matrices)
    from ``values`` at ``location`` of the current program, with GL's checks."""
    p = _current_program(c)
    if p is None:
        return
    loc = _name(location)
    if loc is None:
        return invalid_value(c)
    if loc == -1:
        return
    if not 0 <= loc < len(_leaves(p)) or count < 0:
        return invalid_operation(c) if count >= 0 else invalid_value(c)
    leaf = p.linked.leaves[loc]
    t = leaf.type
    if kind == "matrix":
        ok = t.is_matrix and t.cols == columns and t.rows == size
    elif kind == "f":
        ok = t.base in ("float", "bool") and not t.is_matrix and t.rows == size and not t.is_sampler
    else:
        ok = (t.base in ("int", "bool") and t.rows == size) or (t.is_sampler and size == 1)
    if not ok or (count > 1 and leaf.length == 1):
        return invalid_operation(c)
    try:
        flat = np.asarray(values, np.float64).ravel()
    except (TypeError, ValueError):
        return invalid_value(c)
    per = size * columns
    n = min(count, leaf.length - leaf.index)
    if len(flat) < per * n:
        n = len(flat) // per
    if t.is_sampler and (flat[:n] < 0).any() | (flat[:n] >= MAX_COMBINED_TEXTURE_IMAGE_UNITS).any():
        return invalid_value(c)
    for k in range(n):
        v = flat[k * per:(k + 1) * per]
        if kind == "matrix" and transpose:
            v = v.reshape(size, columns).T.ravel()       # given row by row
        if t.base == "bool":
            v = (v != 0).astype(np.float64)
        elif t.base == "float":
            with np.errstate(over="ignore"):
                v = v.astype(np.float32).astype(np.float64)
        off = leaf.offset + k * t.size
        p.uniforms[off:off + per] = v


def _uniform_entry(kind, size):
    def scalar_form(c, location, *values):
        if len(values) != size:
            raise TypeError(f"expected {size} values")
        _set_uniform(c, location, values, kind, size)

    def vector_form(c, location, count, value=None):
        if value is None:
            # PyOpenGL also takes glUniform*v(location, array) with the count from the array
            value, count = count, max(len(np.asarray(count).ravel()) // size, 1)
        if _name(count) is None:
            return invalid_value(c)
        _set_uniform(c, location, value, kind, size, int(count))
    return scalar_form, vector_form


for _size in (1, 2, 3, 4):
    for _kind in ("f", "i"):
        _s, _v = _uniform_entry(_kind, _size)
        _s.__name__ = _s.__qualname__ = f"glUniform{_size}{_kind}"
        _v.__name__ = _v.__qualname__ = f"glUniform{_size}{_kind}v"
        globals()[_s.__name__] = glfunc(listable=False)(_s)
        globals()[_v.__name__] = glfunc(listable=False)(_v)


def _matrix_entry(cols, rows):
    def matrix_form(c, location, count, transpose, value=None):
        if value is None:
            value, transpose, count = transpose, count, None
            count = max(len(np.asarray(value).ravel()) // (cols * rows), 1)
        if _name(count) is None:
            return invalid_value(c)
        _set_uniform(c, location, value, "matrix", rows, int(count), cols, bool(transpose))
    return matrix_form


for _cols in (2, 3, 4):
    for _rows in (2, 3, 4):
        _m = _matrix_entry(_cols, _rows)
        _m.__name__ = _m.__qualname__ = (f"glUniformMatrix{_cols}fv" if _cols == _rows
                                         else f"glUniformMatrix{_cols}x{_rows}fv")
        globals()[_m.__name__] = glfunc(listable=False)(_m)


@glfunc(listable=False)
def glGetUniformfv(c, program, location, params=None):
    p = _program(c, program)
    if p is None:
        return None
    if not p.link_status or _name(location) is None or not 0 <= int(location) < len(_leaves(p)):
        return invalid_operation(c)
    leaf = p.linked.leaves[int(location)]
    v = p.uniforms[leaf.offset:leaf.offset + leaf.type.size].copy()
    if params is not None:
        params[:len(v)] = v
        return None
    return v.astype(np.float32)


@glfunc(listable=False)
def glGetUniformiv(c, program, location, params=None):
    v = glGetUniformfv.impl(c, program, location)
    if v is None:
        return None
    v = v.astype(np.int32)
    if params is not None:
        params[:len(v)] = v
        return None
    return v


# ----- generic vertex attributes -----

def _attrib(c, index, values):
    if _name(index) is None or not 0 <= int(index) < MAX_VERTEX_ATTRIBS:
        return invalid_value(c)
    v = [float(x) for x in values] + [0.0, 0.0, 0.0, 1.0][len(values):]
    if int(index) == 0:
        from .immediate import _emit
        return _emit(c, tuple(v))
    _objects(c)
    before = c.generic_current.get(int(index), (0.0, 0.0, 0.0, 1.0))
    c.generic_current[int(index)] = tuple(v)
    if c.prim_mode is not None:
        if c.v_generic is None:
            c.v_generic = {}
        if int(index) not in c.v_generic:
            c.v_generic[int(index)] = [before] * (len(c.v_pos) // 4)
        c.v_rare = True


def _attrib_entry(n, suffix):
    def scalar_form(c, index, *values):
        if len(values) != n:
            raise TypeError(f"expected {n} values")
        _attrib(c, index, values)

    def vector_form(c, index, values):
        _attrib(c, index, list(np.asarray(values, np.float64).ravel()[:n]))
    return scalar_form, vector_form


for _n in (1, 2, 3, 4):
    for _suffix in ("f", "d", "s"):
        _s, _v = _attrib_entry(_n, _suffix)
        _s.__name__ = _s.__qualname__ = f"glVertexAttrib{_n}{_suffix}"
        _v.__name__ = _v.__qualname__ = f"glVertexAttrib{_n}{_suffix}v"
        globals()[_s.__name__] = glfunc(inside_begin=True, queues=True)(_s)
        globals()[_v.__name__] = glfunc(inside_begin=True, queues=True)(_v)


GENERIC_TYPES = (E.GL_BYTE, E.GL_UNSIGNED_BYTE, E.GL_SHORT, E.GL_UNSIGNED_SHORT, E.GL_INT, E.GL_UNSIGNED_INT,
                 E.GL_FLOAT, E.GL_DOUBLE)


@glfunc(listable=False)
def glVertexAttribPointer(c, index, size, type, normalized, stride, pointer):
    """A generic attribute array: ``size`` (1-4) values of ``type`` per vertex, ``stride``
    bytes apart, from ``pointer`` (an array, or an offset into the GL_ARRAY_BUFFER buffer)."""
    from .buffers import source
    if _name(index) is None or not 0 <= int(index) < MAX_VERTEX_ATTRIBS:
        return invalid_value(c)
    if size not in (1, 2, 3, 4) or stride < 0:
        return invalid_value(c)
    if type not in GENERIC_TYPES:
        return invalid_enum(c)
    c.pointers[("generic", int(index))] = (int(size), type, int(stride), source(c, E.GL_ARRAY_BUFFER, pointer))
    c.generic_arrays[int(index)] = bool(normalized)


@glfunc(listable=False)
def glEnableVertexAttribArray(c, index):
    if _name(index) is None or not 0 <= int(index) < MAX_VERTEX_ATTRIBS:
        return invalid_value(c)
    c.client_state.add(("generic", int(index)))
    c.generic_arrays.setdefault(int(index), False)


@glfunc(listable=False)
def glDisableVertexAttribArray(c, index):
    if _name(index) is None or not 0 <= int(index) < MAX_VERTEX_ATTRIBS:
        return invalid_value(c)
    c.client_state.discard(("generic", int(index)))


def generic_arrays(c, n):
    """Location -> (n, 4) float64 rows of every enabled generic attribute array (GL's
    (0, 0, 0, 1) filling the components an array lacks; normalized integers to [0, 1] or [-1, 1])."""
    from .client_arrays import _read_array, GL_TYPES
    out = {}
    for loc, normalized in c.generic_arrays.items():
        rows = _read_array(c, ("generic", loc), n)
        if rows is None:
            continue
        rows = np.asarray(rows, np.float64)
        gltype = c.pointers[("generic", loc)][1]
        if normalized and gltype not in (E.GL_FLOAT, E.GL_DOUBLE):
            info = np.iinfo(GL_TYPES[gltype])
            rows = rows / float(info.max) if info.min == 0 else np.maximum(rows / float(info.max), -1.0)
        full = np.tile(np.array([0.0, 0.0, 0.0, 1.0]), (len(rows), 1))
        full[:, :rows.shape[1]] = rows
        out[loc] = full
    return out


_INTEGER_TYPES = {"b": np.int8, "ub": np.uint8, "s": np.int16, "us": np.uint16, "i": np.int32, "ui": np.uint32}


def _integer_attrib_entry(suffix, normalized):
    """glVertexAttrib4{b,ub,s,us,i,ui}v and their normalized N forms (to [0, 1] unsigned,
    [-1, 1] signed, as GL 2.0 table 2.9 converts them)."""
    dtype = _INTEGER_TYPES[suffix]

    def vector_form(c, index, values):
        v = np.asarray(values).ravel()[:4].astype(np.float64)
        if normalized:
            info = np.iinfo(dtype)
            v = v / float(info.max) if info.min == 0 else np.maximum(v / float(info.max), -1.0)
        _attrib(c, index, list(v))
    return vector_form


for _suffix in _INTEGER_TYPES:
    for _normalized in (False, True):
        _v = _integer_attrib_entry(_suffix, _normalized)
        _v.__name__ = _v.__qualname__ = f"glVertexAttrib4{'N' if _normalized else ''}{_suffix}v"
        globals()[_v.__name__] = glfunc(inside_begin=True, queues=True)(_v)


@glfunc(inside_begin=True, queues=True)
def glVertexAttrib4Nub(c, index, x, y, z, w):
    _attrib(c, index, [v / 255.0 for v in (x, y, z, w)])


def _attrib_state(c, index, pname):
    if _name(index) is None or not 0 <= int(index) < MAX_VERTEX_ATTRIBS:
        invalid_value(c)
        return None
    index = int(index)
    if pname == E.GL_CURRENT_VERTEX_ATTRIB:
        if index == 0:
            invalid_operation(c)         # attribute 0 is the vertex: it has no current value
            return None
        return np.array(c.generic_current.get(index, (0.0, 0.0, 0.0, 1.0)), np.float64)
    pointer = c.pointers.get(("generic", index))
    values = {E.GL_VERTEX_ATTRIB_ARRAY_ENABLED: int(("generic", index) in c.client_state),
              E.GL_VERTEX_ATTRIB_ARRAY_SIZE: pointer[0] if pointer else 4,
              E.GL_VERTEX_ATTRIB_ARRAY_STRIDE: pointer[2] if pointer else 0,
              E.GL_VERTEX_ATTRIB_ARRAY_TYPE: pointer[1] if pointer else E.GL_FLOAT,
              E.GL_VERTEX_ATTRIB_ARRAY_NORMALIZED: int(c.generic_arrays.get(index, False)),
              E.GL_VERTEX_ATTRIB_ARRAY_BUFFER_BINDING: getattr(pointer[3], "buffer", 0) if pointer else 0}
    if pname not in values:
        invalid_enum(c)
        return None
    return values[pname]


def _attrib_getter(dtype):
    def getter(c, index, pname, params=None):
        v = _attrib_state(c, index, pname)
        if v is None:
            return None
        v = np.atleast_1d(np.asarray(v)).astype(dtype)
        if params is not None:
            params[:len(v)] = v
            return None
        return v
    return getter


glGetVertexAttribfv = glfunc(listable=False)(_attrib_getter(np.float32))
glGetVertexAttribdv = glfunc(listable=False)(_attrib_getter(np.float64))
glGetVertexAttribiv = glfunc(listable=False)(_attrib_getter(np.int32))
for _g, _n in ((glGetVertexAttribfv, "glGetVertexAttribfv"), (glGetVertexAttribdv, "glGetVertexAttribdv"),
               (glGetVertexAttribiv, "glGetVertexAttribiv")):
    _g.__name__ = _g.__qualname__ = _n


@glfunc(listable=False)
def glGetVertexAttribPointerv(c, index, pname, *rest):
    if _name(index) is None or not 0 <= int(index) < MAX_VERTEX_ATTRIBS:
        return invalid_value(c)
    if pname != E.GL_VERTEX_ATTRIB_ARRAY_POINTER:
        return invalid_enum(c)
    pointer = c.pointers.get(("generic", int(index)))
    return None if pointer is None else getattr(pointer[3], "offset", pointer[3])


# ----- drawing -----

def _sampler_conflict(c, p):
    """Why a draw with ``p`` is invalid (two samplers of different types on one unit), or None."""
    targets = {}
    if p.linked is None:
        return None
    for off, t in p.linked.samplers.items():
        unit = int(p.uniforms[off])
        kind = t.base.replace("Shadow", "")
        if targets.setdefault(unit, kind) != kind:
            return f"samplers of different types use texture unit {unit}"
    return None


SAMPLER_TARGETS = {"sampler1D": E.GL_TEXTURE_1D, "sampler2D": E.GL_TEXTURE_2D, "sampler3D": E.GL_TEXTURE_3D,
                   "samplerCube": E.GL_TEXTURE_CUBE_MAP, "sampler1DShadow": E.GL_TEXTURE_1D,
                   "sampler2DShadow": E.GL_TEXTURE_2D}


def program_textures(c, p):
    """The texture units a program's samplers read, packed for the kernels: each unit's
    texture of the sampler's target, enabled or not (GL 2.0 section 3.8.10's samplers
    ignore the enables), if complete."""
    from ..core import texture as core_texture
    units = [core_texture.TextureUnit(env=st.env) for st in c.units]
    for off, t in p.linked.samplers.items():
        u = int(p.uniforms[off])
        tex = c.bound_texture(SAMPLER_TARGETS[t.base], u)
        if tex.is_complete():
            units[u].texture = tex
    while units and units[-1].texture is None:
        units.pop()
    return core_texture.pack_units(units)[:4] if units else core_texture.pack_units([])[:4]


def current_program(c):
    """The linked program draws use, or None for the fixed function."""
    if not c.program:
        return None
    p = _objects(c).get(c.program)
    return p if p is not None and p.linked is not None else None


# a texture unit whose coordinates the fixed-function vertex stage computes for a fragment
# shader, textured or not (softgl.core.pipeline.texture_coordinates skips a unit without one)
COORDINATES_ONLY = object()


def fixed_function(c, linked, geometry, raster):
    """The :class:`softgl.core.programmable.FixedFunction` stages a program without a vertex
    or fragment shader runs, from the context's state (None for a program with both)."""
    from ..core.pipeline import _vertex_stage
    from ..core.programmable import FixedFunction
    from ..core.texture import TextureUnit
    if not (linked.fixed_vertex or linked.fixed_fragment):
        return None
    coords = []
    if linked.fixed_vertex and "gl_TexCoord" in linked.columns:
        coords = [c.coordinate_state(u, TextureUnit(texture=COORDINATES_ONLY)) for u in range(min(len(c.units), 8))]

    def vertex(call):
        p_eye, p_clip, var, tex_column = _vertex_stage(call, geometry, c.lighting_state(), coords, len(coords),
                                                       raster=dataclasses.replace(raster))
        return p_eye, p_clip, var, tex_column, len(coords)

    return FixedFunction(vertex=vertex, units=c.texture_units() if linked.fixed_fragment else [])


def draw_with_program(c, call, geometry, raster):
    """Draw ``call`` with the current program; GL_INVALID_OPERATION where it can't validate."""
    from ..core.programmable import draw_program
    from ..glsl.state import fill
    p = current_program(c)
    if _sampler_conflict(c, p) is not None:
        return c.set_error(E.GL_INVALID_OPERATION)
    uniforms = fill(c, p.linked, p.uniforms.copy())
    upside_down = c.fbo is not None and c.fbo.installed is not None
    linked = p.linked
    two_side = raster.two_sided if linked.fixed_vertex else E.GL_VERTEX_PROGRAM_TWO_SIDE in c.enabled
    try:
        draw_program(c._fb, call, geometry, raster, linked, uniforms, program_textures(c, p), c.generic_current,
                     upside_down, E.GL_VERTEX_PROGRAM_POINT_SIZE in c.enabled, two_side, c.draw_output,
                     fixed_function(c, linked, geometry, raster))
    except Exception:           # an internal failure is GL's error, never a traceback out of a GL call
        c.set_error(E.GL_INVALID_OPERATION)


def shader_state_values(c, pname):
    """glGet of GL 2.0's program state and limits, or None for other names."""
    if pname == E.GL_CURRENT_PROGRAM:
        return (c.program,)
    if pname in LIMITS:
        return (LIMITS[pname],)
    return None


EXTRA_STATE.append(shader_state_values)


# ARB_shader_objects' own values (the others are GL 2.0's under an _ARB name)
GL_PROGRAM_OBJECT_ARB = 0x8B40
GL_SHADER_OBJECT_ARB = 0x8B48
GL_OBJECT_TYPE_ARB = 0x8B4E
GL_OBJECT_SUBTYPE_ARB = E.GL_SHADER_TYPE
GL_OBJECT_DELETE_STATUS_ARB = E.GL_DELETE_STATUS
GL_OBJECT_COMPILE_STATUS_ARB = E.GL_COMPILE_STATUS
GL_OBJECT_LINK_STATUS_ARB = E.GL_LINK_STATUS
GL_OBJECT_VALIDATE_STATUS_ARB = E.GL_VALIDATE_STATUS
GL_OBJECT_INFO_LOG_LENGTH_ARB = E.GL_INFO_LOG_LENGTH
GL_OBJECT_ATTACHED_OBJECTS_ARB = E.GL_ATTACHED_SHADERS
GL_OBJECT_ACTIVE_UNIFORMS_ARB = E.GL_ACTIVE_UNIFORMS
GL_OBJECT_ACTIVE_UNIFORM_MAX_LENGTH_ARB = E.GL_ACTIVE_UNIFORM_MAX_LENGTH
GL_OBJECT_SHADER_SOURCE_LENGTH_ARB = E.GL_SHADER_SOURCE_LENGTH
GL_OBJECT_ACTIVE_ATTRIBUTES_ARB = E.GL_ACTIVE_ATTRIBUTES
GL_OBJECT_ACTIVE_ATTRIBUTE_MAX_LENGTH_ARB = E.GL_ACTIVE_ATTRIBUTE_MAX_LENGTH


# ARB_shader_objects: one name space of "handles" for shaders and programs
def _arb(f):
    def entry(*args):
        return f(*args)
    return entry


glCreateShaderObjectARB = _arb(glCreateShader)
glShaderSourceARB = _arb(glShaderSource)
glCompileShaderARB = _arb(glCompileShader)
glCreateProgramObjectARB = _arb(glCreateProgram)
glAttachObjectARB = _arb(glAttachShader)
glDetachObjectARB = _arb(glDetachShader)
glLinkProgramARB = _arb(glLinkProgram)
glUseProgramObjectARB = _arb(glUseProgram)
glValidateProgramARB = _arb(glValidateProgram)
glGetUniformLocationARB = _arb(glGetUniformLocation)
glGetAttribLocationARB = _arb(glGetAttribLocation)
glBindAttribLocationARB = _arb(glBindAttribLocation)
glGetActiveUniformARB = _arb(glGetActiveUniform)
glGetActiveAttribARB = _arb(glGetActiveAttrib)
glGetShaderSourceARB = _arb(glGetShaderSource)
glGetUniformfvARB = _arb(glGetUniformfv)
glGetUniformivARB = _arb(glGetUniformiv)
glGetAttachedObjectsARB = _arb(glGetAttachedShaders)
glEnableVertexAttribArrayARB = _arb(glEnableVertexAttribArray)
glDisableVertexAttribArrayARB = _arb(glDisableVertexAttribArray)
glGetVertexAttribfvARB = _arb(glGetVertexAttribfv)
glGetVertexAttribdvARB = _arb(glGetVertexAttribdv)
glGetVertexAttribivARB = _arb(glGetVertexAttribiv)
glGetVertexAttribPointervARB = _arb(glGetVertexAttribPointerv)
for _name_ in [n for n in list(globals()) if n.startswith(("glUniform", "glVertexAttrib")) and not n.endswith("ARB")]:
    globals()[_name_ + "ARB"] = globals()[_name_]


@glfunc(listable=False)
def glDeleteObjectARB(c, obj):
    o = _objects(c).get(_name(obj))
    if isinstance(o, ShaderObject):
        return glDeleteShader.impl(c, obj)
    if isinstance(o, ProgramObject):
        return glDeleteProgram.impl(c, obj)
    if _name(obj) != 0:
        invalid_value(c)


@glfunc(listable=False)
def glGetObjectParameterivARB(c, obj, pname, params=None):
    o = _objects(c).get(_name(obj))
    if isinstance(o, ShaderObject):
        if pname == GL_OBJECT_TYPE_ARB:
            return _result(GL_SHADER_OBJECT_ARB, params)
        return glGetShaderiv.impl(c, obj, pname, params)
    if isinstance(o, ProgramObject):
        if pname == GL_OBJECT_TYPE_ARB:
            return _result(GL_PROGRAM_OBJECT_ARB, params)
        return glGetProgramiv.impl(c, obj, pname, params)
    return invalid_value(c)


@glfunc(listable=False)
def glGetObjectParameterfvARB(c, obj, pname, params=None):
    v = glGetObjectParameterivARB.impl(c, obj, pname)
    return None if v is None else _result(float(v), params)


@glfunc(listable=False)
def glGetInfoLogARB(c, obj, max_length=None, *rest):
    o = _objects(c).get(_name(obj))
    if o is None:
        invalid_value(c)
        return b""
    return _log_result(o.log, max_length)


@glfunc(listable=False)
def glGetHandleARB(c, pname):
    if pname != GL_PROGRAM_OBJECT_ARB:
        return invalid_enum(c)
    _objects(c)
    return c.program


__all__ = [n for n in globals() if n.startswith(("gl", "GL_"))]

# The names PyOpenGL's OpenGL.GL.ARB.shader_objects, vertex_shader and fragment_shader modules
# give: these modules' own, and GL 2.0's values under their _ARB names
_CORE_VALUES = {
    "GL_ARB_shader_objects": ("GL_BOOL", "GL_BOOL_VEC2", "GL_BOOL_VEC3", "GL_BOOL_VEC4", "GL_FLOAT_MAT2",
                              "GL_FLOAT_MAT3", "GL_FLOAT_MAT4", "GL_FLOAT_VEC2", "GL_FLOAT_VEC3", "GL_FLOAT_VEC4",
                              "GL_INFO_LOG_LENGTH", "GL_INT_VEC2", "GL_INT_VEC3", "GL_INT_VEC4", "GL_SAMPLER_1D",
                              "GL_SAMPLER_1D_SHADOW", "GL_SAMPLER_2D", "GL_SAMPLER_2D_SHADOW", "GL_SAMPLER_3D",
                              "GL_SAMPLER_CUBE"),
    "GL_ARB_vertex_shader": ("GL_CURRENT_VERTEX_ATTRIB", "GL_FLOAT_MAT2", "GL_FLOAT_MAT3", "GL_FLOAT_MAT4",
                             "GL_FLOAT_VEC2", "GL_FLOAT_VEC3", "GL_FLOAT_VEC4", "GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS",
                             "GL_MAX_TEXTURE_COORDS", "GL_MAX_TEXTURE_IMAGE_UNITS", "GL_MAX_VARYING_FLOATS",
                             "GL_MAX_VERTEX_ATTRIBS", "GL_MAX_VERTEX_TEXTURE_IMAGE_UNITS",
                             "GL_MAX_VERTEX_UNIFORM_COMPONENTS", "GL_VERTEX_ATTRIB_ARRAY_ENABLED",
                             "GL_VERTEX_ATTRIB_ARRAY_NORMALIZED", "GL_VERTEX_ATTRIB_ARRAY_POINTER",
                             "GL_VERTEX_ATTRIB_ARRAY_SIZE", "GL_VERTEX_ATTRIB_ARRAY_STRIDE",
                             "GL_VERTEX_ATTRIB_ARRAY_TYPE", "GL_VERTEX_PROGRAM_POINT_SIZE",
                             "GL_VERTEX_PROGRAM_TWO_SIDE", "GL_VERTEX_SHADER"),
    "GL_ARB_fragment_shader": ("GL_FRAGMENT_SHADER", "GL_FRAGMENT_SHADER_DERIVATIVE_HINT",
                               "GL_MAX_FRAGMENT_UNIFORM_COMPONENTS"),
}
for _names in _CORE_VALUES.values():
    for _core in _names:
        globals()[_core + "_ARB"] = getattr(E, _core)
        __all__.append(_core + "_ARB")


def arb_module_names(extension):
    """The names of PyOpenGL's module for ``extension`` (one of :data:`_CORE_VALUES`), or ()."""
    if extension not in _CORE_VALUES:
        return ()
    own = [n for n in __all__ if n.endswith("ARB")]
    if extension == "GL_ARB_shader_objects":
        return [n for n in own if not n.startswith(("glVertexAttrib", "glGetVertexAttrib", "glBindAttrib",
                                                     "glGetAttrib", "glGetActiveAttrib", "glEnableVertexAttrib",
                                                     "glDisableVertexAttrib"))
                and (n.startswith("gl") or n.startswith(("GL_OBJECT", "GL_PROGRAM_OBJECT", "GL_SHADER_OBJECT"))
                     or n[:-4] in _CORE_VALUES[extension])]
    if extension == "GL_ARB_vertex_shader":
        return [n for n in own if n.startswith(("glVertexAttrib", "glGetVertexAttrib", "glBindAttribLocation",
                                                "glGetAttribLocation", "glGetActiveAttrib", "glEnableVertexAttrib",
                                                "glDisableVertexAttrib", "glGetObjectParameteriv",
                                                "GL_OBJECT_ACTIVE_ATTRIBUTE"))
                or n[:-4] in _CORE_VALUES[extension]]
    return [n for n in own if n[:-4] in _CORE_VALUES[extension]]
