"""GLSL 1.10 / 1.20 to Numba: type checking and code generation in one walk of the tree.

A stage's code is one straight Python function, every user function inlined (GLSL has no
recursion) and every value split into scalar components, each held once per *lane*: a
vertex shader runs one lane per vertex, a fragment shader four, the 2x2 quad whose
differences are ``dFdx``/``dFdy`` and the texture LOD (llvmpipe shades quads the same way).
Control flow runs under lane masks as a SIMD machine's does: an ``if`` executes the branch
for the lanes whose condition holds (skipped when none does), ``break``/``continue``/
``return``/``discard`` turn lanes off, and a loop goes on while any lane is on, at most
:data:`LOOP_LIMIT` times (gallivm's limit, so no shader hangs the process).

Names in the generated code: ``U`` the uniform array (float64; ints and bools as floats),
``IN`` the per-lane input rows (vertex attributes or interpolated varyings), ``v*`` locals,
``t*`` temporaries, ``m*`` masks. :class:`Compiler` records what the stage reads and writes
(:class:`Interface`) for the linker (:mod:`softgl.glsl.program`).
"""
import math
from dataclasses import dataclass, field

from .syntax import named, text
from .types import BOOL, BUILTIN_TYPES, FLOAT, INT, VOID, Type, with_base

LOOP_LIMIT = 65535
MAX_LOCAL_ARRAY = 64       # elements of a local array: each is a local per lane, chosen among by index
MAX_UNIFORM_COMPONENTS = 4096   # per stage, as GL_MAX_*_UNIFORM_COMPONENTS
MAX_TEXTURE_COORDS = 8
MAX_LIGHTS = 8
MAX_CLIP_PLANES = 6
MAX_DRAW_BUFFERS = 8
MAX_VERTEX_ATTRIBS = 16


class GLSLError(Exception):
    """A compile error at 0-based ``line`` of the preprocessed text (1-based ``col``)."""

    def __init__(self, node_or_line, message, col=None):
        super().__init__(message)
        if isinstance(node_or_line, int):
            self.line, self.col = node_or_line, 1 if col is None else col
        else:
            self.line, self.col = node_or_line.start_point[0], node_or_line.start_point[1] + 1
        self.message = message


@dataclass
class Val:
    """A value: ``comps[c][lane]`` atoms (names or constants) of its scalar components;
    ``const`` their Python values when known at compile time; ``lv`` where it can be
    written (``lv[c][lane]`` = ``[(name, condition or None), ...]``); ``mem`` where it is
    stored in an array (``(arrays per lane, base offset per lane)``) for dynamic indexing."""
    type: Type
    comps: list
    const: list = None
    lv: list = None
    mem: tuple = None
    readonly: str = None       # why it can't be written (a uniform, an input, a constant)


@dataclass
class Variable:
    name: str
    type: Type
    val: Val
    qualifier: str = ""


@dataclass
class Function:
    name: str
    ret: Type
    params: list             # [(name, Type, qualifier)]
    body: object = None      # the compound_statement node; None for a prototype
    node: object = None

    @property
    def signature(self):
        return tuple(t for _, t, _ in self.params)


@dataclass
class Interface:
    """What one stage reads and writes, for the linker.

    ``inputs``: name -> (Type, column) of the per-lane input rows (attributes, varyings);
    ``outputs``: name -> Val of the locals holding what a vertex shader writes (varyings,
    gl_Position, ...) or a fragment shader's results; ``uniforms`` / ``builtin_uniforms``:
    name -> (Type, offset into ``U``); ``samplers``: uniform name -> sampler Type."""
    inputs: dict = field(default_factory=dict)
    input_width: int = 0
    outputs: dict = field(default_factory=dict)
    uniforms: dict = field(default_factory=dict)
    builtin_uniforms: dict = field(default_factory=dict)
    uniform_width: int = 0
    written: set = field(default_factory=set)       # outputs the stage assigns
    used: set = field(default_factory=set)          # uniforms and inputs the stage's code reads or writes
    discards: bool = False
    has_main: bool = False
    derivatives: bool = False


class Code:
    """Lines of Python at an indentation."""

    def __init__(self, depth=1):
        self.lines, self.depth = [], depth

    def emit(self, line):
        self.lines.append("    " * self.depth + line)


def _and(*atoms):
    parts = [a for a in atoms if a is not None and a != "True"]
    if any(a == "False" for a in parts):
        return "False"
    if not parts:
        return "True"
    return parts[0] if len(parts) == 1 else "(" + " and ".join(parts) + ")"


def _literal(base, value):
    if base == "float":
        v = float(value)
        if math.isnan(v):
            return "math.nan"
        if math.isinf(v):
            return "math.inf" if v > 0 else "-math.inf"
        return repr(v)
    if base == "int":
        return repr(int(value))
    return "True" if value else "False"


def _zero(base):
    return {"float": "0.0", "int": "0", "bool": "False"}.get(base, "0.0")


class Compiler:
    """Compiles one stage (``"vertex"`` or ``"fragment"``) of one or more translation units.

    ``lanes``: 1 for a vertex shader, 4 for a fragment shader. ``uniform_layout``: the
    program's uniforms so far (name -> (Type, offset)), shared by its stages;
    ``input_layout``: the columns fixed already (a vertex shader gets the varyings'
    columns from the fragment shader's interface).
    """

    def __init__(self, stage, version=110, lanes=None, uniform_layout=None, input_layout=None, depth=1):
        from . import builtins
        self.stage, self.version = stage, version
        self.L = lanes or (1 if stage == "vertex" else 4)
        self.code = Code(depth)
        self.prologue = Code(depth)      # outputs' initial values, before any branch that writes them
        self.counter = 0
        self.globals = {}
        self.scopes = [self.globals]
        self.functions = {}
        self.factors = []
        self._mask = None
        self.loops = []
        self.calls = []
        self.returns = []           # per inlined function: (return Val or None, ret factor or None)
        self.interface = Interface()
        self.uniform_layout = uniform_layout if uniform_layout is not None else {}
        self.input_layout = input_layout or {}
        self.builtins = builtins.Builtins(self)
        self.alive = None               # per-lane flags of the fragments not discarded
        self.checking = False       # checking a function's body where it is defined: nothing used yet
        self.recover = False        # report every error, statement by statement (a compile's log)
        self.errors = []

    # ----- names, temporaries and masks -----
    def fresh(self, prefix="t"):
        self.counter += 1
        return f"{prefix}{self.counter}"

    def emit(self, line):
        self.code.emit(line)

    def lanes(self, f):
        return tuple(f(l) for l in range(self.L))

    def temp(self, type_, comps, const=None):
        """A Val whose components are new temporaries set to the expressions ``comps[c][l]``."""
        name = self.fresh()
        out = []
        for c, lanes in enumerate(comps):
            row = []
            for l, expr in enumerate(lanes):
                if l > 0 and expr == lanes[0]:       # the same in every lane (a uniform, a constant)
                    row.append(row[0])
                    continue
                v = f"{name}_{c}_{l}"
                self.emit(f"{v} = {expr}")
                row.append(v)
            out.append(tuple(row))
        return Val(type_, out, const)

    def constant(self, type_, values):
        comps = [tuple(_literal(_base_of(type_, c), v) for _ in range(self.L)) for c, v in enumerate(values)]
        return Val(type_, comps, list(values))

    def local(self, type_, prefix="v"):
        """A new local variable of ``type_``, zeroed (GLSL leaves it undefined)."""
        name = self.fresh(prefix)
        comps, lv = [], []
        for c in range(type_.size):
            base = _base_of(type_, c)
            row = tuple(f"{name}_{c}_{l}" for l in range(self.L))
            for v in row:
                self.emit(f"{v} = {_zero(base)}")
            comps.append(row)
            lv.append([[(v, None)] for v in row])
        return Val(type_, comps, None, lv)

    def mask(self):
        """The lanes that execute here: the conjunction of the active factors."""
        if self._mask is None:
            if not self.factors:
                self._mask = ("True",) * self.L
            else:
                atoms = [_and(*(f[l] for f in self.factors)) for l in range(self.L)]
                if all(_is_name(a) or a in ("True", "False") for a in atoms):
                    self._mask = tuple(atoms)
                else:
                    m = self.fresh("m")
                    names = []
                    for l, a in enumerate(atoms):
                        self.emit(f"{m}_{l} = {a}")
                        names.append(f"{m}_{l}")
                    self._mask = tuple(names)
        return self._mask

    def invalidate(self):
        self._mask = None

    def push_factor(self, lanes):
        self.factors.append(tuple(lanes))
        self.invalidate()

    def pop_factor(self):
        self.factors.pop()
        self.invalidate()

    def any_lane(self, lanes):
        return " or ".join(lanes) if len(lanes) > 1 else lanes[0]

    def flag(self, value="True"):
        """New per-lane booleans, set to ``value`` (an atom or a lane tuple)."""
        name = self.fresh("f")
        vals = value if isinstance(value, tuple) else (value,) * self.L
        out = []
        for l in range(self.L):
            self.emit(f"{name}_{l} = {vals[l]}")
            out.append(f"{name}_{l}")
        return tuple(out)

    def turn_off(self, factor):
        """Switch off the executing lanes in ``factor`` (break, continue, return, discard)."""
        m = self.mask()
        for l in range(self.L):
            if m[l] == "True":
                self.emit(f"{factor[l]} = False")
            else:
                self.emit(f"{factor[l]} = {factor[l]} and not {m[l]}")
        self.invalidate()

    def store(self, lv, val, node=None):
        """Write ``val`` to the lvalue ``lv`` in the executing lanes."""
        if val.lv is not None:
            val = self.temp(val.type, val.comps)
        m = self.mask()
        for c, lanes in enumerate(lv):
            for l, alts in enumerate(lanes):
                v = val.comps[c][l]
                for name, cond in alts:
                    g = _and(m[l], cond)
                    if g == "True":
                        self.emit(f"{name} = {v}")
                    elif g != "False":
                        self.emit(f"{name} = {v} if {g} else {name}")
        # a write to a mask factor (none are GLSL variables) cannot happen; masks stay valid

    # ----- scopes -----
    def lookup(self, name):
        for scope in reversed(self.scopes):
            if name in scope:
                return scope[name]
        return None

    def declare(self, node, name, item, decl=None):
        """Declare ``name`` in the innermost scope; ``node`` its identifier, ``decl`` its
        declaration (Mesa places the reserved-prefix error there)."""
        scope = self.scopes[-1]
        if name in scope and not (isinstance(scope[name], list)):
            raise GLSLError(node, f"`{name}' redeclared")
        if name.startswith("gl_") and not isinstance(item, list):
            raise GLSLError(decl or node, f"identifier `{name}' uses reserved `gl_' prefix")
        if "__" in name:
            pass                                   # reserved, Mesa warns only
        scope[name] = item

    # ----- translation units -----
    def compile_unit(self, tree):
        """Check and compile the top level of one translation unit; with ``recover``, an error
        is noted in ``errors`` and the next declaration or function goes on, as Mesa's do."""
        for node in named(tree.root_node):
            self.attempt(self.external, node)
        if self.stage == "fragment" and {"gl_FragColor", "gl_FragData"} <= self.interface.written:
            error = GLSLError(0, "fragment shader writes to both `gl_FragColor' and `gl_FragData'", col=0)
            if not self.recover:
                raise error
            self.errors.append(error)

    def attempt(self, step, node):
        """``step(node)``; with ``recover``, a GLSLError is kept and the state put back."""
        if not self.recover:
            return step(node)
        saved = len(self.factors), len(self.loops), len(self.scopes), self.code.depth, self.calls[:], self.returns[:]
        try:
            step(node)
        except GLSLError as e:
            self.errors.append(e)
            del self.factors[saved[0]:]
            del self.loops[saved[1]:]
            del self.scopes[saved[2]:]
            self.code.depth, self.calls[:], self.returns[:] = saved[3], saved[4], saved[5]
            self.invalidate()

    def external(self, node):
        kind = node.type
        if kind == "function_definition":
            self.function_definition(node)
        elif kind == "declaration":
            self.declaration(node, top=True)
        elif kind == "struct_specifier":
            self.struct_type(node)
        elif kind in ("comment", "preproc_call", "preproc_directive"):
            pass
        elif kind == "ERROR":
            raise GLSLError(node, "syntax error")
        else:
            raise GLSLError(node, f"syntax error, unexpected {text(node)[:20]!r}")

    def run_main(self, node=None):
        """Generate the stage's body: ``main`` inlined."""
        overloads = self.globals.get("main")
        fn = None
        if isinstance(overloads, list):
            fn = next((f for f in overloads if f.body is not None and not f.params), None)
        if fn is None:
            raise GLSLError(0, "main() not defined")
        self.interface.has_main = True
        if self.stage == "fragment" and self.interface.discards:
            self.alive = self.flag("True")
            self.push_factor(self.alive)
        self.call_function(fn, [], fn.node)

    # ----- types -----
    def type_of(self, node, allow_void=False):
        kind = node.type
        if kind == "struct_specifier":
            return self.struct_type(node)
        name = text(node)
        t = BUILTIN_TYPES.get(name)
        if t is None:
            found = self.lookup(name)
            if isinstance(found, Type):
                t = found
        if t is None:
            raise GLSLError(node, f"syntax error, unexpected IDENTIFIER `{name}'" if kind == "identifier"
                            else f"type `{name}' unknown")
        if t == VOID and not allow_void:
            raise GLSLError(node, "`void' type is not allowed here")
        if self.version < 120 and t.cols > 1 and t.cols != t.rows:
            raise GLSLError(node, "non-square matrices require GLSL 1.20")
        return t

    def struct_type(self, node):
        name_node = node.child_by_field_name("name")
        body = node.child_by_field_name("body")
        if body is None:
            found = self.lookup(text(name_node)) if name_node is not None else None
            if not isinstance(found, Type):
                raise GLSLError(node, f"struct `{text(name_node) if name_node else ''}' undeclared")
            return found
        fields = []
        for f in named(body):
            if f.type != "field_declaration":
                continue
            ft = self.type_of(f.child_by_field_name("type"))
            for d in f.children_by_field_name("declarator"):
                fname, fty = self.declarator_name(d, ft)
                if any(n == fname for n, _ in fields):
                    raise GLSLError(d, f"duplicate field `{fname}'")
                if fty.is_sampler:
                    raise GLSLError(d, "samplers cannot be struct members")
                fields.append((fname, fty))
        name = text(name_node) if name_node is not None else self.fresh("anon")
        t = Type("struct", name=name, fields=tuple(fields))
        if name_node is not None:
            self.declare(name_node, name, t)
        return t

    def declarator_name(self, node, base):
        """``(name, Type)`` of an identifier or array declarator."""
        if node.type in ("identifier", "field_identifier"):
            return text(node), base
        if node.type == "array_declarator":
            inner = node.child_by_field_name("declarator")
            size = node.child_by_field_name("size")
            if base.is_array:
                raise GLSLError(node, "arrays of arrays are not allowed")
            if size is None:
                name, _ = self.declarator_name(inner, base)
                return name, base.of_array(0)            # unsized: sized by its initializer or use
            n = self.const_int(size, "array size")
            if n <= 0:
                raise GLSLError(size, "array size must be > 0")
            name, _ = self.declarator_name(inner, base)
            return name, base.of_array(n)
        raise GLSLError(node, "syntax error")

    def const_int(self, node, what):
        v = self.expr(node)
        if v.const is None or not v.type.is_scalar or v.type.base != "int":
            raise GLSLError(node, f"{what} must be a constant valued expression" if v.const is None
                            else f"{what} must be an integer")
        return int(v.const[0])

    # ----- declarations -----
    def qualifiers(self, node):
        quals = []
        for c in node.children:
            if c.type in ("uniform", "varying", "attribute", "const", "invariant", "centroid", "in", "out",
                          "inout", "highp", "mediump", "lowp", "precision"):
                quals.append(c.type)
            elif c.type == "type_qualifier":
                quals.extend(text(x) for x in c.children)
        return quals

    def declaration(self, node, top=False):
        quals = self.qualifiers(node)
        type_node = node.child_by_field_name("type")
        declarators = node.children_by_field_name("declarator")
        if type_node is None:
            if "invariant" in quals:
                return                                   # `invariant gl_Position;`: no effect on one device
            raise GLSLError(node, "syntax error")
        if any(d.type == "function_declarator" for d in declarators):
            for d in declarators:
                self.function_prototype(node, d, type_node)
            return
        base = self.type_of(type_node, allow_void=not declarators and type_node.type == "struct_specifier")
        storage = next((q for q in quals if q in ("uniform", "varying", "attribute", "const")), "")
        if storage and not top and storage != "const":
            raise GLSLError(node, f"`{storage}' qualifier is only allowed at global scope" if storage != "attribute"
                            else "`attribute' variables must be declared at global scope")
        for d in declarators:
            init = None
            if d.type == "init_declarator":
                init = d.child_by_field_name("value")
                d = d.child_by_field_name("declarator")
            name, t = self.declarator_name(d, base)
            self.variable(node, d, name, t, storage, init, top)

    def variable(self, node, dnode, name, t, storage, init, top):
        if t.is_sampler and storage != "uniform":
            raise GLSLError(dnode, "sampler variables must be declared uniform" if top else
                            "samplers must be declared uniform")
        if storage == "attribute":
            if self.stage != "vertex":
                raise GLSLError(node, "`attribute' variables may not be declared in the fragment shader")
            if t.base != "float" or t.is_array:
                raise GLSLError(dnode, f"attribute variables of type `{t}' are not allowed")
        if storage == "varying" and (t.base != "float" or t.is_struct):
            raise GLSLError(dnode, f"varying variables of type `{t}' are not allowed")
        if t.is_array and t.array == 0:
            if init is None and storage in ("", "const"):
                raise GLSLError(dnode, f"unsized array `{name}' declared without size")
            if init is None:
                raise GLSLError(dnode, f"unsized array `{name}' is not supported")
        if init is not None and storage in ("uniform", "varying", "attribute"):
            raise GLSLError(init, f"cannot initialize {storage}s" if storage != "uniform" or self.version < 120
                            else "uniform initializers are not supported")
        if storage == "const" and init is None:
            raise GLSLError(node, f"const declaration of `{name}' must be initialized")
        if t.is_array and storage in ("", "const") and t.array > MAX_LOCAL_ARRAY:
            raise GLSLError(dnode, f"array `{name}' of {t.array} elements is too large (softgl keeps at most "
                                   f"{MAX_LOCAL_ARRAY} elements in a variable)")
        if storage == "uniform" and t.size > MAX_UNIFORM_COMPONENTS:
            raise GLSLError(dnode, f"uniform `{name}' has {t.size} components; at most {MAX_UNIFORM_COMPONENTS} "
                                   "are allowed")
        if storage == "uniform":
            val = self.uniform(dnode, name, t)
        elif storage == "attribute":
            val = self.input(name, t, readonly="attribute")
        elif storage == "varying":
            if self.stage == "vertex":
                val = self.output(name, t)
            else:
                val = self.input(name, t, readonly="varying")
        else:
            value = None
            if init is not None:
                try:
                    value = self.expr(init)
                except GLSLError:
                    if self.recover and not t.is_array:     # declared all the same, as Mesa: no follow-on errors
                        self.declare(dnode, name, Variable(name, t, self.local(t), storage), node)
                    raise
                if t.is_array and t.array == 0:
                    t = value.type if value.type.is_array and value.type.element == t.element else t
                value = self.convert(node, value, t, f"initializer of type {value.type} cannot be assigned to "
                                                     f"variable of type {t}")
            if storage == "const":
                if value.const is None:
                    raise GLSLError(init, f"initializer of const variable `{name}' must be a constant expression")
                val = Val(t, value.comps, value.const, None, readonly="const")
            else:
                val = self.local(t)
                if value is not None:
                    self.store(val.lv, value, init)
        self.declare(dnode, name, Variable(name, t, val, storage), node)

    def uniform(self, node, name, t):
        layout = self.uniform_layout
        if name in layout:
            ut, off = layout[name]
            if ut != t:
                e = GLSLError(node, f"uniform `{name}' declared as type `{ut}' and type `{t}'")
                e.at_link = True                    # a link error, reported without a place
                raise e
        else:
            off = max([o + ut.size for ut, o in layout.values()], default=0)
            layout[name] = (t, off)
        self.interface.uniforms[name] = (t, off)
        return self.memory(t, off, "U", "uniform")

    def memory(self, t, off, array, readonly, per_lane=False):
        arrays = tuple(f"{array}{l}" if per_lane else array for l in range(self.L))
        comps = [tuple(_typed_load(_base_of(t, c), f"{arrays[l]}[{off + c}]") for l in range(self.L))
                 for c in range(t.size)]
        return Val(t, comps, mem=(arrays, (str(off),) * self.L), readonly=readonly)

    def input(self, name, t, readonly):
        """A per-lane input (attribute or varying), at the column the layout gives or the next."""
        if name in self.interface.inputs:
            t0, col = self.interface.inputs[name]
        else:
            col = self.input_layout.get(name)
            if col is None:
                col = self.interface.input_width
            self.interface.inputs[name] = (t, col)
            self.interface.input_width = max(self.interface.input_width, col + t.size)
        return self.memory(t, col, "IN", readonly, per_lane=True)

    def output(self, name, t):
        if name in self.interface.outputs:
            return self.interface.outputs[name]
        saved, self.code = self.code, self.prologue
        try:
            val = self.local(t, prefix="o")
        finally:
            self.code = saved
        self.interface.outputs[name] = val
        return val

    # ----- functions -----
    def params(self, decl):
        out = []
        plist = decl.child_by_field_name("parameters")
        for p in named(plist):
            if p.type != "parameter_declaration":
                if p.type == "ERROR":
                    raise GLSLError(p, "syntax error")
                continue
            quals = self.qualifiers(p)
            q = next((x for x in quals if x in ("in", "out", "inout")), "in")
            t = self.type_of(p.child_by_field_name("type"), allow_void=True)
            d = p.child_by_field_name("declarator")
            if t == VOID:
                if d is None and len(named(plist)) == 1:
                    continue                     # f(void)
                raise GLSLError(p, "parameter of type void")
            if d is None:
                out.append((None, t, q))
                continue
            name, t = self.declarator_name(d, t)
            if t.is_sampler and q != "in":
                raise GLSLError(p, "samplers cannot be out or inout parameters")
            out.append((name, t, q))
        return out

    def function_prototype(self, node, decl, type_node):
        ret = self.type_of(type_node, allow_void=True)
        name_node = decl.child_by_field_name("declarator")
        fn = Function(text(name_node), ret, self.params(decl), None, node)
        self.add_function(name_node, fn)
        return fn

    def add_function(self, node, fn):
        if fn.name in BUILTIN_TYPES:
            raise GLSLError(node, f"`{fn.name}' is a type name")
        if self.builtins.is_builtin(fn.name) and self.version >= 120:
            raise GLSLError(node, f"`{fn.name}' redeclared: built-in functions can't be redefined in GLSL 1.20")
        overloads = self.globals.get(fn.name)
        if overloads is None:
            overloads = []
            self.globals[fn.name] = overloads
        elif not isinstance(overloads, list):
            raise GLSLError(node, f"function name `{fn.name}' conflicts with a variable")
        for other in overloads:
            if other.signature == fn.signature:
                if other.ret != fn.ret:
                    raise GLSLError(node, f"function `{fn.name}' return type doesn't match prototype")
                if fn.body is not None:
                    if other.body is not None:
                        raise GLSLError(node, f"function `{fn.name}' redefined")
                    other.body, other.node, other.params = fn.body, fn.node, fn.params
                return other
        if fn.name == "main" and (fn.params or fn.ret != VOID):
            raise GLSLError(node, "main() must return void" if fn.ret != VOID
                            else "main() must not take any parameters")
        overloads.append(fn)
        return fn

    def function_definition(self, node):
        decl = node.child_by_field_name("declarator")
        if decl is None or decl.type != "function_declarator":
            raise GLSLError(node, "syntax error")
        ret = self.type_of(node.child_by_field_name("type"), allow_void=True)
        name_node = decl.child_by_field_name("declarator")
        params = self.params(decl)
        if any(n is None for n, _, _ in params):
            raise GLSLError(decl, "parameter names are required in a function definition")
        fn = self.add_function(name_node, Function(text(name_node), ret, params,
                                                   node.child_by_field_name("body"), node))
        if fn.name == "main" and self.stage == "fragment" and _contains(fn.body, "discard"):
            self.interface.discards = True
        # check the body now, where its errors belong, into code that is thrown away
        saved = self.code, self.factors, self._mask, self.checking
        self.code, self.factors, self._mask, self.checking = Code(), [], None, True
        try:
            self.call_function(fn, None, node)
        finally:
            self.code, self.factors, self._mask, self.checking = saved

    def call_function(self, fn, args, node):
        """Inline ``fn``'s body; ``args`` None checks it with its parameters unset."""
        if fn in self.calls:
            raise GLSLError(0, f"function `{fn.ret} {fn.name}({', '.join(str(t) for t in fn.signature)})' has "
                               "static recursion", col=0)
        if fn.body is None:
            raise GLSLError(node, f"no function with name '{fn.name}' defined (only a prototype)")
        if _contains(fn.body, "discard") and self.stage == "fragment":
            self.interface.discards = True
            if self.alive is None and args is not None:
                self.alive = self.flag("True")
                self.push_factor(self.alive)
        self.calls.append(fn)
        scope = {}
        locals_ = []
        for (name, t, q), arg in zip(fn.params, args if args is not None else [None] * len(fn.params)):
            var = self.local(t)
            if arg is not None and q in ("in", "inout"):
                self.store(var.lv, arg)
            scope[name] = Variable(name, t, var, "param")
            locals_.append(var)
        saved = self.scopes, self.loops
        self.scopes, self.loops = [self.globals, scope], []
        ret = self.local(fn.ret) if fn.ret != VOID else None
        ret_factor = None
        if _early_return(fn.body):
            ret_factor = self.flag("True")
            self.push_factor(ret_factor)
        self.returns.append((fn, ret, ret_factor))
        try:
            self.block(fn.body, new_scope=False)
        finally:
            self.returns.pop()
            if ret_factor is not None:
                self.factors.remove(ret_factor)
                self.invalidate()
            self.scopes, self.loops = saved
            self.calls.pop()
        if fn.ret != VOID and not _returns_value(fn.body):
            raise GLSLError(fn.node, f"function `{fn.name}' has non-void return type {fn.ret}, "
                                     "but no return statement")
        if args is not None:
            for (name, t, q), arg, var in zip(fn.params, args, locals_):
                if q in ("out", "inout"):
                    self.store(arg.lv, var)
        return ret if ret is not None else Val(VOID, [])

    # ----- statements -----
    def block(self, node, new_scope=True):
        if new_scope:
            self.scopes.append({})
        try:
            for s in named(node):
                self.attempt(self.statement, s)
        finally:
            if new_scope:
                self.scopes.pop()

    def statement(self, node):
        kind = node.type
        if kind == "compound_statement":
            self.block(node)
        elif kind == "declaration":
            self.declaration(node)
        elif kind == "expression_statement":
            kids = named(node)
            if not kids:
                return
            if len(kids) == 1 and kids[0].type == "identifier" and text(kids[0]) == "discard":
                self.discard(kids[0])
            else:
                self.expr(kids[0])
        elif kind == "if_statement":
            self.if_statement(node)
        elif kind in ("for_statement", "while_statement", "do_statement"):
            self.loop(node)
        elif kind == "return_statement":
            self.return_statement(node)
        elif kind == "break_statement":
            if not self.loops:
                raise GLSLError(node, "break may only appear in a loop or a switch")
            self.turn_off(self.loops[-1][0])
        elif kind == "continue_statement":
            if not self.loops:
                raise GLSLError(node, "continue may only appear in a loop")
            self.turn_off(self.loops[-1][1])
        elif kind == "struct_specifier":
            self.struct_type(node)
        elif kind == "comment":
            pass
        elif kind == "function_definition":
            raise GLSLError(node, "function definitions are only allowed at global scope")
        else:
            raise GLSLError(node, f"syntax error, unexpected {text(node)[:20]!r}")

    def discard(self, node):
        if self.stage != "fragment":
            raise GLSLError(node, "`discard' may only appear in a fragment shader")
        self.interface.discards = True
        if self.alive is None:                     # a function only checked, not inlined
            self.alive = self.flag("True")
            self.push_factor(self.alive)
        self.turn_off(self.alive)

    def condition(self, node, what="loop condition"):
        v = self.expr(node)
        if v.type != BOOL:
            raise GLSLError(node, f"{what} must be scalar boolean")
        return v.comps[0]

    def if_statement(self, node):
        cond_node = node.child_by_field_name("condition")
        if cond_node.type == "parenthesized_expression":
            cond_node = named(cond_node)[0]
        cond = self.condition(cond_node, "if-statement condition")
        m = self.mask()
        then_lanes = self.flag(tuple(_and(m[l], cond[l]) for l in range(self.L)))
        alt = node.child_by_field_name("alternative")
        else_lanes = None
        if alt is not None:
            else_lanes = self.flag(tuple(_and(m[l], f"not {cond[l]}") for l in range(self.L)))
        self.branch(then_lanes, node.child_by_field_name("consequence"))
        if alt is not None:
            body = named(alt)[0] if alt.type == "else_clause" else alt
            self.branch(else_lanes, body)

    def branch(self, lanes, body):
        self.emit(f"if {self.any_lane(lanes)}:")
        self.code.depth += 1
        self.emit("pass")
        self.push_factor(("True",) if self.L == 1 else lanes)
        self.scopes.append({})
        try:
            self.statement(body)
        finally:
            self.scopes.pop()
            self.pop_factor()
            self.code.depth -= 1
            self.invalidate()

    def loop(self, node):
        kind = node.type
        self.scopes.append({})
        try:
            if kind == "for_statement":
                init = node.child_by_field_name("initializer")
                if init is not None:
                    if init.type == "declaration":
                        self.declaration(init)
                    else:
                        self.expr(init)
            brk = self.flag(self.mask())
            cont = self.flag("True")
            counter = self.fresh("n")
            self.emit(f"{counter} = 0")
            self.push_factor(brk)
            self.loops.append((brk, cont))
            self.emit("while True:")
            self.code.depth += 1
            self.invalidate()
            cond_node = node.child_by_field_name("condition")
            if cond_node is not None and cond_node.type == "parenthesized_expression":
                cond_node = named(cond_node)[0]
            if kind != "do_statement":
                if cond_node is not None:
                    self.loop_condition(cond_node, brk)
                self.emit(f"if not ({self.any_lane(self.mask())}):")
                self.emit("    break")
            for l in range(self.L):
                self.emit(f"{cont[l]} = True")
            self.push_factor(cont)
            self.scopes.append({})
            try:
                self.statement(node.child_by_field_name("body"))
            finally:
                self.scopes.pop()
                self.pop_factor()
            if kind == "for_statement":
                step = node.child_by_field_name("update")
                if step is not None:
                    self.expr(step)
            if kind == "do_statement":
                self.loop_condition(cond_node, brk)
                self.emit(f"if not ({self.any_lane(self.mask())}):")
                self.emit("    break")
            self.emit(f"{counter} += 1")
            self.emit(f"if {counter} >= {LOOP_LIMIT}:")
            self.emit("    break")
            self.code.depth -= 1
            self.loops.pop()
            self.pop_factor()
        finally:
            self.scopes.pop()
        self.invalidate()

    def loop_condition(self, cond_node, brk):
        if cond_node.type == "declaration":
            raise GLSLError(cond_node, "declarations in loop conditions are not supported")
        cond = self.condition(cond_node)
        for l in range(self.L):
            self.emit(f"{brk[l]} = {brk[l]} and {cond[l]}")
        self.invalidate()

    def return_statement(self, node):
        if not self.returns:
            raise GLSLError(node, "return outside a function")
        fn, ret, factor = self.returns[-1]
        kids = named(node)
        if kids:
            v = self.expr(kids[0])
            if fn.ret == VOID:
                raise GLSLError(node, f"`return` with a value, in function `{fn.name}' returning void")
            v = self.convert(node, v, fn.ret, f"`return' with wrong type {v.type}, in function `{fn.name}' "
                                                   f"returning {fn.ret}")
            self.store(ret.lv, v)
        elif fn.ret != VOID:
            raise GLSLError(node, f"`return' with no value, in function {fn.name} returning non-void")
        if factor is not None:
            self.turn_off(factor)

    # ----- expressions -----
    def expr(self, node):
        method = getattr(self, "x_" + node.type, None)
        if method is None:
            if node.type == "ERROR":
                raise GLSLError(node, "syntax error")
            raise GLSLError(node, f"syntax error, unexpected {text(node)[:20]!r}")
        return method(node)

    def x_parenthesized_expression(self, node):
        return self.expr(named(node)[0])

    def x_number_literal(self, node):
        s = text(node)
        lower = s.lower()
        try:
            if lower.startswith("0x"):
                return self.constant(INT, [_int32(int(lower[2:], 16))])
            if any(ch in lower for ch in ".e") or lower.endswith("f"):
                if lower.endswith("f"):
                    if self.version < 120:
                        raise GLSLError(node, "floating-point suffixes require GLSL 1.20")
                    lower = lower[:-1]
                return self.constant(FLOAT, [float(_float32(float(lower)))])
            if len(lower) > 1 and lower.startswith("0"):
                return self.constant(INT, [_int32(int(lower, 8))])
            return self.constant(INT, [_int32(int(lower))])
        except ValueError:
            raise GLSLError(node, f"invalid number `{s}'") from None

    def x_true(self, node):
        return self.constant(BOOL, [True])

    def x_false(self, node):
        return self.constant(BOOL, [False])

    def x_identifier(self, node):
        name = text(node)
        found = self.lookup(name)
        if found is None:
            found = self.builtins.variable(node, name)
        if found is None or isinstance(found, list):
            raise GLSLError(node, f"`{name}' undeclared")
        if isinstance(found, Type):
            raise GLSLError(node, f"syntax error, unexpected TYPE_NAME `{name}'")
        if not self.checking and found.qualifier in ("uniform", "varying", "attribute", "builtin"):
            self.interface.used.add(name)
        return found.val

    def x_field_expression(self, node):
        base = self.expr(node.child_by_field_name("argument"))
        field_node = node.child_by_field_name("field")
        name = text(field_node)
        t = base.type
        if t.is_struct:
            found = t.field(name)
            if found is None:
                raise GLSLError(field_node, f"cannot access field `{name}' of structure")
            off, ft = found
            return _slice(base, off, ft)
        if t.is_vector or t.is_scalar:
            return self.swizzle(node, base, name)
        raise GLSLError(node, f"cannot access field `{name}' of non-structure / non-vector")

    def swizzle(self, node, base, name):
        sets = ("xyzw", "rgba", "stpq")
        which = next((s for s in sets if name[0] in s), None)
        if which is None or len(name) > 4 or any(ch not in which for ch in name):
            raise GLSLError(node, f"invalid swizzle / mask `{name}'")
        idx = [which.index(ch) for ch in name]
        if any(i >= base.type.rows for i in idx):
            raise GLSLError(node, f"invalid swizzle / mask `{name}'")
        t = Type(base.type.base, len(idx))
        lv = None
        if base.lv is not None and len(set(idx)) == len(idx):
            lv = [base.lv[i] for i in idx]
        const = [base.const[i] for i in idx] if base.const is not None else None
        return Val(t, [base.comps[i] for i in idx], const, lv,
                   readonly=base.readonly or ("swizzle with repeated components" if lv is None else None))

    def x_subscript_expression(self, node):
        arg_node = node.child_by_field_name("argument")
        base = self.expr(arg_node)
        index_node = node.child_by_field_name("index")
        index = self.expr(index_node)
        if not (index.type.is_scalar and index.type.base == "int"):
            raise GLSLError(index_node, "array index must be integer type")
        t = base.type
        if t.is_array:
            et, count = t.element, t.array
        elif t.is_matrix:
            et, count = t.column, t.cols
        elif t.is_vector:
            et, count = Type(t.base), t.rows
        else:
            raise GLSLError(arg_node, "cannot dereference non-array / non-matrix / non-vector")
        size = et.size
        if index.const is not None:
            k = int(index.const[0])
            if not 0 <= k < count:
                raise GLSLError(node, f"array index must be < {count}" if k >= 0 else "array index must be >= 0")
            return _slice(base, k * size, et)
        # a dynamic index: from memory by offset, from locals by a choice of elements
        if base.mem is not None:
            arrays, offs = base.mem
            idx = self.temp(INT, [tuple(f"min(max({index.comps[0][l]}, 0), {count - 1}) * {size} + {offs[l]}"
                                        for l in range(self.L))])
            ks = idx.comps[0]
            comps = [tuple(_typed_load(_base_of(et, c), f"{arrays[l]}[{ks[l]} + {c}]") for l in range(self.L))
                     for c in range(size)]
            return Val(et, comps, mem=(arrays, ks), readonly=base.readonly)
        comps = []
        for c in range(size):
            row = []
            for l in range(self.L):
                i = index.comps[0][l]
                expr = base.comps[(count - 1) * size + c][l]
                for k in range(count - 2, -1, -1):
                    expr = f"({base.comps[k * size + c][l]} if {i} == {k} else {expr})"
                row.append(expr)
            comps.append(tuple(row))
        val = self.temp(et, comps)
        if base.lv is not None:
            lv = []
            for c in range(size):
                lv.append([[(name, _and(cond, f"{index.comps[0][l]} == {k}"))
                            for k in range(count) for name, cond in base.lv[k * size + c][l]]
                           for l in range(self.L)])
            val.lv = lv
        val.readonly = base.readonly
        return val

    def x_comma_expression(self, node):
        self.expr(node.child_by_field_name("left"))
        return self.expr(node.child_by_field_name("right"))

    def x_conditional_expression(self, node):
        cond_node = node.child_by_field_name("condition")
        c = self.expr(cond_node)
        if c.type != BOOL:
            raise GLSLError(cond_node, "?: condition must be scalar boolean")
        a_node, b_node = node.child_by_field_name("consequence"), node.child_by_field_name("alternative")
        a, b = self.expr(a_node), self.expr(b_node)
        if a.type != b.type:
            a, b = self.balance(node, a, b, "?:")
            if a.type != b.type:
                raise GLSLError(node, "second and third operands of ?: operator must have matching types")
        if c.const is not None and a.const is not None and b.const is not None:
            return a if c.const[0] else b
        comps = [tuple(f"({a.comps[k][l]} if {c.comps[0][l]} else {b.comps[k][l]})" for l in range(self.L))
                 for k in range(a.type.size)]
        return self.temp(a.type, comps)

    def x_assignment_expression(self, node):
        left_node, right_node = node.child_by_field_name("left"), node.child_by_field_name("right")
        op = text(node.child_by_field_name("operator"))
        left = self.expr(left_node)
        self.writable(left_node, left)
        self.note_write(left_node)
        right = self.expr(right_node)
        if op != "=":
            right = self.binary(node, op[:-1], left, right)
        right = self.convert(right_node, right, left.type,
                             f"value of type {right.type} cannot be assigned to variable of type {left.type}")
        self.store(left.lv, right, node)
        return self.temp(left.type, right.comps)

    def note_write(self, node):
        """Record that the code writes the output ``node`` names (through fields and indices)."""
        while node.type in ("field_expression", "subscript_expression", "parenthesized_expression"):
            node = node.child_by_field_name("argument") or named(node)[0]
        if node.type == "identifier" and not self.checking and text(node) in self.interface.outputs:
            self.interface.written.add(text(node))

    def writable(self, node, v):
        if v.lv is None:
            what = v.readonly or "non-lvalue"
            if what in ("uniform", "attribute", "varying", "const"):
                raise GLSLError(node, f"assignment to read-only variable '{text(node)}'")
            raise GLSLError(node, "non-lvalue in assignment")

    def x_update_expression(self, node):
        arg_node = node.child_by_field_name("argument")
        op = text(node.child_by_field_name("operator"))
        v = self.expr(arg_node)
        if not v.type.is_numeric or v.type.is_array:
            raise GLSLError(node, f"operand of {op} must be a numeric type")
        if v.lv is None:
            raise GLSLError(arg_node, f"assignment to read-only variable `{text(arg_node)}'" if v.readonly
                            else "non-lvalue in assignment")
        self.note_write(arg_node)
        old = self.temp(v.type, v.comps)
        one = "1.0" if v.type.base == "float" else "1"
        sign = "+" if op == "++" else "-"
        new = self.temp(v.type, [tuple(f"{old.comps[c][l]} {sign} {one}" for l in range(self.L))
                                 for c in range(v.type.size)])
        self.store(v.lv, new)
        postfix = node.children[0] == arg_node
        return old if postfix else new

    def x_unary_expression(self, node):
        op = text(node.child_by_field_name("operator"))
        arg_node = node.child_by_field_name("argument")
        v = self.expr(arg_node)
        if op == "!":
            if v.type != BOOL:
                raise GLSLError(node, "operand of `!' must be scalar boolean")
            const = [not v.const[0]] if v.const is not None else None
            return self.temp(BOOL, [tuple(f"not {a}" for a in v.comps[0])], const)
        if op in ("-", "+"):
            if not v.type.is_numeric:
                raise GLSLError(node, f"operand of unary {op} must be a numeric type")
            if op == "+":
                return v
            const = [-x for x in v.const] if v.const is not None else None
            return self.temp(v.type, [tuple(f"-{a}" for a in lanes) for lanes in v.comps], const)
        if op == "~":
            raise GLSLError(node, "bit-wise operations are not supported in GLSL 1.20" if self.version >= 120
                            else "bit-wise operations are reserved in GLSL 1.10")
        raise GLSLError(node, f"syntax error, unexpected {op!r}")

    def x_binary_expression(self, node):
        op = text(node.child_by_field_name("operator"))
        left = self.expr(node.child_by_field_name("left"))
        right = self.expr(node.child_by_field_name("right"))
        return self.binary(node, op, left, right)

    def balance(self, node, a, b, op):
        """GLSL 1.20's implicit int -> float conversions between two operands."""
        if self.version < 120:
            return a, b
        if a.type.base == "int" and b.type.base == "float":
            a = self.convert(node, a, with_base(a.type, "float"), "")
        elif b.type.base == "int" and a.type.base == "float":
            b = self.convert(node, b, with_base(b.type, "float"), "")
        return a, b

    def binary(self, node, op, a, b):
        from .operators import binary
        return binary(self, node, op, a, b)

    def convert(self, node, v, t, message):
        """``v`` as type ``t``: the same, or int -> float under GLSL 1.20; else the error."""
        if v.type == t:
            return v
        if (self.version >= 120 and v.type.base == "int" and t.base == "float" and v.type.rows == t.rows
                and v.type.cols == t.cols and not v.type.is_array and not t.is_array):
            const = [float(x) for x in v.const] if v.const is not None else None
            return self.temp(t, [tuple(f"float({a})" for a in lanes) for lanes in v.comps], const)
        raise GLSLError(node, message)

    def x_call_expression(self, node):
        fnode = node.child_by_field_name("function")
        arg_nodes = named(node.child_by_field_name("arguments"))
        if fnode.type == "field_expression" and text(fnode.child_by_field_name("field")) == "length":
            base = self.expr(fnode.child_by_field_name("argument"))
            if not base.type.is_array or arg_nodes:
                raise GLSLError(node, "length called on non-array" if not base.type.is_array else
                                "length() takes no arguments")
            if self.version < 120:
                raise GLSLError(node, "length() requires GLSL 1.20")
            return self.constant(INT, [base.type.array])
        if fnode.type == "subscript_expression":
            # an array constructor, float[3](...) (GLSL 1.20)
            et = self.type_of(fnode.child_by_field_name("argument"))
            n_node = fnode.child_by_field_name("index")
            n = self.const_int(n_node, "array size")
            args = [self.expr(a) for a in arg_nodes]
            from .constructors import array_constructor
            return array_constructor(self, node, et.of_array(n), args)
        if fnode.type not in ("identifier", "primitive_type", "type_identifier"):
            raise GLSLError(fnode, "syntax error")
        name = text(fnode)
        args = [self.expr(a) for a in arg_nodes]
        t = BUILTIN_TYPES.get(name)
        found = self.lookup(name)
        if t is None and isinstance(found, Type):
            t = found
        if t is not None:
            from .constructors import construct
            return construct(self, node, t, args)
        if isinstance(found, list):
            fn = self.resolve(node, name, found, args)
            if fn is not None:
                for (pname, pt, q), a, an in zip(fn.params, args, arg_nodes):
                    if q in ("out", "inout") and a.lv is None:
                        raise GLSLError(an, f"function parameter '{q} {pname}' references a non-lvalue")
                    if q in ("out", "inout"):
                        self.note_write(an)
                converted = [a if q != "in" else self.convert(an, a, pt, "") for (pname, pt, q), a, an
                             in zip(fn.params, args, arg_nodes)]
                return self.call_function(fn, converted, node)
        elif found is not None:
            raise GLSLError(fnode, f"`{name}' is not a function")
        out = self.builtins.call(node, name, args)
        if out is not None:
            return out
        raise GLSLError(node, f"no function with name '{name}'" if not isinstance(found, list) else
                        f"no matching function for call to `{name}({', '.join(str(a.type) for a in args)})'")

    def resolve(self, node, name, overloads, args):
        exact = [f for f in overloads if f.signature == tuple(a.type for a in args)]
        if exact:
            return exact[0]
        if self.version >= 120:
            loose = [f for f in overloads if len(f.params) == len(args) and all(
                a.type == pt or (q == "in" and a.type.base == "int" and pt.base == "float" and a.type.rows == pt.rows
                                 and a.type.cols == pt.cols and not pt.is_array)
                for (_, pt, q), a in zip(f.params, args))]
            if len(loose) == 1:
                return loose[0]
        if self.builtins.is_builtin(name) and self.version < 120:
            return None                                 # a user overload of a built-in name: try the built-in
        raise GLSLError(node, f"no matching function for call to `{name}({', '.join(str(a.type) for a in args)})'")


def _base_of(t, c):
    """The scalar base type of component ``c`` of ``t`` (structs mix them)."""
    if not t.is_struct:
        return t.base if not t.is_sampler else "int"
    c %= t.element_size
    for _, ft in t.fields:
        if c < ft.size:
            return _base_of(ft, c)
        c -= ft.size
    return "float"


def _typed_load(base, atom):
    """A component read from a float64 array as its GLSL type."""
    if base == "int":
        return f"int({atom})"
    if base == "bool":
        return f"({atom} != 0.0)"
    return atom


def _slice(base, off, t):
    """The part of ``base`` of type ``t`` at component offset ``off``."""
    n = t.size
    comps = base.comps[off:off + n]
    const = base.const[off:off + n] if base.const is not None else None
    lv = base.lv[off:off + n] if base.lv is not None else None
    mem = None
    if base.mem is not None:
        arrays, offs = base.mem
        mem = (arrays, tuple(f"{o} + {off}" if off else o for o in offs))
    return Val(t, comps, const, lv, mem, base.readonly)


def _is_name(atom):
    return atom.isidentifier()


def _contains(node, word):
    """Whether the tree under ``node`` has the identifier ``word``."""
    if node is None:
        return False
    if node.type == "identifier" and text(node) == word:
        return True
    return any(_contains(c, word) for c in node.children)


def _returns_value(body):
    if body.type == "return_statement":
        return bool(named(body))
    return any(_returns_value(c) for c in body.children)


def _early_return(body):
    """Whether a return statement comes anywhere but last in the body."""
    kids = named(body)
    for i, s in enumerate(kids):
        if _has_return(s) and not (i == len(kids) - 1 and s.type == "return_statement"):
            return True
    return False


def _has_return(node):
    if node.type == "return_statement":
        return True
    return any(_has_return(c) for c in node.children)


def _int32(v):
    v &= 0xFFFFFFFF
    return v - (1 << 32) if v >= 1 << 31 else v


def _float32(v):
    import numpy as np
    with np.errstate(over="ignore"):
        return float(np.float32(v))
