"""GLSL 1.20's built-in variables, uniforms, constants (sections 7.1-7.5) and functions
(section 8), for the compatibility profile.

Built-in state uniforms (``gl_ModelViewMatrix``, ``gl_LightSource[]``, ...) take slots in
the program's uniform array like the user's; :mod:`softgl.glsl.state` fills them from GL's
state at each draw. Functions are generated inline, component by component.
"""
from .types import BOOL, FLOAT, INT, Type, with_base

VEC2, VEC3, VEC4 = Type("float", 2), Type("float", 3), Type("float", 4)
MAT3, MAT4 = Type("float", 3, 3), Type("float", 4, 4)


def _struct(name, *fields):
    return Type("struct", name=name, fields=tuple(fields))


DEPTH_RANGE = _struct("gl_DepthRangeParameters", ("near", FLOAT), ("far", FLOAT), ("diff", FLOAT))
POINT = _struct("gl_PointParameters", ("size", FLOAT), ("sizeMin", FLOAT), ("sizeMax", FLOAT),
                ("fadeThresholdSize", FLOAT), ("distanceConstantAttenuation", FLOAT),
                ("distanceLinearAttenuation", FLOAT), ("distanceQuadraticAttenuation", FLOAT))
MATERIAL = _struct("gl_MaterialParameters", ("emission", VEC4), ("ambient", VEC4), ("diffuse", VEC4),
                   ("specular", VEC4), ("shininess", FLOAT))
LIGHT = _struct("gl_LightSourceParameters", ("ambient", VEC4), ("diffuse", VEC4), ("specular", VEC4),
                ("position", VEC4), ("halfVector", VEC4), ("spotDirection", VEC3), ("spotExponent", FLOAT),
                ("spotCutoff", FLOAT), ("spotCosCutoff", FLOAT), ("constantAttenuation", FLOAT),
                ("linearAttenuation", FLOAT), ("quadraticAttenuation", FLOAT))
LIGHT_MODEL = _struct("gl_LightModelParameters", ("ambient", VEC4))
LIGHT_MODEL_PRODUCTS = _struct("gl_LightModelProducts", ("sceneColor", VEC4))
LIGHT_PRODUCTS = _struct("gl_LightProducts", ("ambient", VEC4), ("diffuse", VEC4), ("specular", VEC4))
FOG = _struct("gl_FogParameters", ("color", VEC4), ("density", FLOAT), ("start", FLOAT), ("end", FLOAT),
              ("scale", FLOAT))


def _state_uniforms():
    u = {"gl_NormalMatrix": MAT3, "gl_NormalScale": FLOAT, "gl_DepthRange": DEPTH_RANGE,
         "gl_ClipPlane": VEC4.of_array(6), "gl_Point": POINT, "gl_FrontMaterial": MATERIAL,
         "gl_BackMaterial": MATERIAL, "gl_LightSource": LIGHT.of_array(8), "gl_LightModel": LIGHT_MODEL,
         "gl_FrontLightModelProduct": LIGHT_MODEL_PRODUCTS, "gl_BackLightModelProduct": LIGHT_MODEL_PRODUCTS,
         "gl_FrontLightProduct": LIGHT_PRODUCTS.of_array(8), "gl_BackLightProduct": LIGHT_PRODUCTS.of_array(8),
         "gl_TextureEnvColor": VEC4.of_array(8), "gl_Fog": FOG}
    for m in ("ModelView", "Projection", "ModelViewProjection", "Texture"):
        for suffix in ("", "Inverse", "Transpose", "InverseTranspose"):
            u[f"gl_{m}Matrix{suffix}"] = MAT4.of_array(8) if m == "Texture" else MAT4
    for p in "STRQ":
        u[f"gl_EyePlane{p}"] = VEC4.of_array(8)
        u[f"gl_ObjectPlane{p}"] = VEC4.of_array(8)
    return u


STATE_UNIFORMS = _state_uniforms()

CONSTANTS = {"gl_MaxLights": 8, "gl_MaxClipPlanes": 6, "gl_MaxTextureUnits": 8, "gl_MaxTextureCoords": 8,
             "gl_MaxVertexAttribs": 16, "gl_MaxVertexUniformComponents": 4096, "gl_MaxVaryingFloats": 64,
             "gl_MaxVertexTextureImageUnits": 16, "gl_MaxCombinedTextureImageUnits": 32,
             "gl_MaxTextureImageUnits": 16, "gl_MaxFragmentUniformComponents": 4096, "gl_MaxDrawBuffers": 8}

VERTEX_ATTRIBUTES = {"gl_Vertex": VEC4, "gl_Normal": VEC3, "gl_Color": VEC4, "gl_SecondaryColor": VEC4,
                     "gl_FogCoord": FLOAT, **{f"gl_MultiTexCoord{i}": VEC4 for i in range(8)}}
VERTEX_OUTPUTS = {"gl_Position": VEC4, "gl_PointSize": FLOAT, "gl_ClipVertex": VEC4, "gl_FrontColor": VEC4,
                  "gl_BackColor": VEC4, "gl_FrontSecondaryColor": VEC4, "gl_BackSecondaryColor": VEC4,
                  "gl_TexCoord": VEC4.of_array(8), "gl_FogFragCoord": FLOAT}
FRAGMENT_INPUTS = {"gl_Color": VEC4, "gl_SecondaryColor": VEC4, "gl_TexCoord": VEC4.of_array(8),
                   "gl_FogFragCoord": FLOAT, "gl_PointCoord": VEC2}
FRAGMENT_OUTPUTS = {"gl_FragColor": VEC4, "gl_FragData": VEC4.of_array(8), "gl_FragDepth": FLOAT}

_UNARY = {
    "radians": "({x} * 0.017453292519943295)", "degrees": "({x} * 57.29577951308232)",
    "sin": "math.sin({x})", "cos": "math.cos({x})", "tan": "math.tan({x})",
    "asin": "_asin({x})", "acos": "_acos({x})", "exp": "math.exp({x})", "log": "_log({x})",
    "exp2": "(2.0 ** {x})", "log2": "_log2({x})", "sqrt": "_sqrt({x})", "inversesqrt": "_inversesqrt({x})",
    "abs": "abs({x})", "sign": "_sign({x})", "floor": "math.floor({x})", "ceil": "math.ceil({x})",
    "fract": "({x} - math.floor({x}))",
}
_BINARY = {"pow": "_pow({x}, {y})", "mod": "({x} - {y} * math.floor({x} / {y}))", "min": "min({x}, {y})",
           "max": "max({x}, {y})", "step": "(0.0 if {y} < {x} else 1.0)", "atan": "math.atan2({x}, {y})"}
_RELATIONAL = {"lessThan": "<", "lessThanEqual": "<=", "greaterThan": ">", "greaterThanEqual": ">=",
               "equal": "==", "notEqual": "!="}
# name -> (sampler types, coordinate sizes, projective, explicit LOD)
_TEXTURE = {}
for _dim, _sampler, _size in (("1D", "sampler1D", 1), ("2D", "sampler2D", 2), ("3D", "sampler3D", 3),
                              ("Cube", "samplerCube", 3)):
    _TEXTURE[f"texture{_dim}"] = (_sampler, (_size,), False, False)
    _TEXTURE[f"texture{_dim}Lod"] = (_sampler, (_size,), False, True)
    if _dim != "Cube":
        proj = (2, 4) if _dim == "1D" else ((3, 4) if _dim == "2D" else (4,))
        _TEXTURE[f"texture{_dim}Proj"] = (_sampler, proj, True, False)
        _TEXTURE[f"texture{_dim}ProjLod"] = (_sampler, proj, True, True)
for _dim in ("1D", "2D"):
    _TEXTURE[f"shadow{_dim}"] = (f"sampler{_dim}Shadow", (3,), False, False)
    _TEXTURE[f"shadow{_dim}Lod"] = (f"sampler{_dim}Shadow", (3,), False, True)
    _TEXTURE[f"shadow{_dim}Proj"] = (f"sampler{_dim}Shadow", (4,), True, False)
    _TEXTURE[f"shadow{_dim}ProjLod"] = (f"sampler{_dim}Shadow", (4,), True, True)

NAMES = (set(_UNARY) | set(_BINARY) | set(_RELATIONAL) | set(_TEXTURE) | {
    "clamp", "mix", "smoothstep", "length", "distance", "dot", "cross", "normalize", "ftransform",
    "faceforward", "reflect", "refract", "matrixCompMult", "outerProduct", "transpose", "any", "all", "not",
    "dFdx", "dFdy", "fwidth", "noise1", "noise2", "noise3", "noise4"})


class Builtins:
    def __init__(self, compiler):
        self.c = compiler

    def is_builtin(self, name):
        return name in NAMES

    # ----- variables -----
    def variable(self, node, name):
        """The built-in variable ``name`` as a :class:`Variable`, declared on first use; None if none."""
        from .compiler import Variable
        c = self.c
        if name in CONSTANTS:
            return Variable(name, INT, c.constant(INT, [CONSTANTS[name]]), "const")
        val = None
        if name in STATE_UNIFORMS:
            t = STATE_UNIFORMS[name]
            val = c.uniform(node, name, t)
            c.interface.builtin_uniforms[name] = c.interface.uniforms.pop(name)
        elif c.stage == "vertex":
            if name in VERTEX_ATTRIBUTES:
                val = c.input(name, VERTEX_ATTRIBUTES[name], readonly="attribute")
            elif name in VERTEX_OUTPUTS:
                val = c.output(name, VERTEX_OUTPUTS[name])
        else:
            if name == "gl_FragCoord":
                val = c.memory(VEC4, 0, "FC", "gl_FragCoord", per_lane=True)
            elif name == "gl_FrontFacing":
                from .compiler import Val
                val = Val(BOOL, [("FF",) * c.L], readonly="gl_FrontFacing")
            elif name in FRAGMENT_INPUTS and (name != "gl_PointCoord" or c.version >= 120):
                val = c.input(name, FRAGMENT_INPUTS[name], readonly="varying")
            elif name in FRAGMENT_OUTPUTS:
                val = c.output(name, FRAGMENT_OUTPUTS[name])
                c.interface.written.add(name)
        if val is None:
            return None
        var = Variable(name, val.type, val, "builtin")
        c.globals[name] = var
        return var

    # ----- functions -----
    def call(self, node, name, args):
        if name not in NAMES:
            return None
        c = self.c
        types = [a.type for a in args]
        if name in _TEXTURE:
            return self.texture(node, name, args)
        if name in ("dFdx", "dFdy", "fwidth"):
            if c.stage != "fragment":
                raise self.no_match(node, name, args)
            return self.derivative(node, name, self.floats(node, name, args, 1)[0])
        if name.startswith("noise"):
            a = self.floats(node, name, args, 1)[0]
            n = int(name[-1])
            return c.constant(Type("float", n) if n > 1 else FLOAT, [0.0] * n)
        if name in _UNARY:
            (x,) = self.floats(node, name, args, 1)
            return self.map(x.type, _UNARY[name], x)
        if name in _BINARY:
            if name == "atan" and len(args) == 1:
                (x,) = self.floats(node, name, args, 1)
                return self.map(x.type, "math.atan({x})", x)
            x, y = self.floats(node, name, args, 2)
            if name == "step":
                if x.type != y.type and not x.type.is_scalar:
                    raise self.no_match(node, name, args)
                return self.map(y.type, _BINARY[name], x, y)
            if x.type != y.type and not (y.type.is_scalar and name in ("mod", "min", "max")):
                raise self.no_match(node, name, args)
            return self.map(x.type, _BINARY[name], x, y)
        if name == "clamp":
            x, lo, hi = self.floats(node, name, args, 3)
            if not (lo.type == hi.type and (lo.type == x.type or lo.type.is_scalar)):
                raise self.no_match(node, name, args)
            return self.map(x.type, "min(max({x}, {y}), {z})", x, lo, hi)
        if name == "mix":
            x, y, a = self.floats(node, name, args, 3)
            if x.type != y.type or not (a.type == x.type or a.type.is_scalar):
                raise self.no_match(node, name, args)
            return self.map(x.type, "({x} * (1.0 - {z}) + {y} * {z})", x, y, a)
        if name == "smoothstep":
            e0, e1, x = self.floats(node, name, args, 3)
            if e0.type != e1.type or not (e0.type == x.type or e0.type.is_scalar):
                raise self.no_match(node, name, args)
            return self.map(x.type, "_smoothstep({x}, {y}, {z})", e0, e1, x)
        if name in ("length", "distance", "dot", "normalize"):
            n = 1 if name in ("length", "normalize") else 2
            vals = self.floats(node, name, args, n)
            if n == 2 and vals[0].type != vals[1].type:
                raise self.no_match(node, name, args)
            x = vals[0]
            if name == "distance":
                x = c.binary(node, "-", vals[0], vals[1])
            if name == "dot":
                return self.reduce(FLOAT, vals[0], vals[1])
            length = self.reduce(FLOAT, x, x, sqrt=True)
            if name == "normalize":
                inv = c.temp(FLOAT, [tuple(f"_inv({a})" for a in length.comps[0])])
                return self.map(x.type, "({x} * {y})", x, inv)
            return length
        if name == "cross":
            a, b = self.floats(node, name, args, 2)
            if a.type != VEC3 or b.type != VEC3:
                raise self.no_match(node, name, args)
            comps = []
            for i, j in ((1, 2), (2, 0), (0, 1)):
                comps.append(tuple(f"{a.comps[i][l]} * {b.comps[j][l]} - {b.comps[i][l]} * {a.comps[j][l]}"
                                   for l in range(c.L)))
            return c.temp(VEC3, comps)
        if name == "ftransform":
            if c.stage != "vertex" or args:
                raise self.no_match(node, name, args)
            mvp = self.variable(node, "gl_ModelViewProjectionMatrix").val
            if not c.checking:
                c.interface.used.update(("gl_ModelViewProjectionMatrix", "gl_Vertex"))
            return c.binary(node, "*", mvp, self.variable(node, "gl_Vertex").val)
        if name == "faceforward":
            n, i, nref = self.floats(node, name, args, 3)
            if not n.type == i.type == nref.type:
                raise self.no_match(node, name, args)
            d = self.reduce(FLOAT, nref, i)
            return self.map(n.type, "({x} if {y} < 0.0 else -{x})", n, d)
        if name == "reflect":
            i, n = self.floats(node, name, args, 2)
            if i.type != n.type:
                raise self.no_match(node, name, args)
            d = self.reduce(FLOAT, n, i)
            return self.map(i.type, "({x} - 2.0 * {z} * {y})", i, n, d)
        if name == "refract":
            i, n, eta = self.floats(node, name, args, 3)
            if i.type != n.type or not eta.type.is_scalar:
                raise self.no_match(node, name, args)
            d = self.reduce(FLOAT, n, i)
            k = c.temp(FLOAT, [tuple(f"1.0 - {eta.comps[0][l]} * {eta.comps[0][l]} * (1.0 - {d.comps[0][l]} * "
                                     f"{d.comps[0][l]})" for l in range(c.L))])
            comps = [tuple(f"(0.0 if {k.comps[0][l]} < 0.0 else {eta.comps[0][l]} * {i.comps[q][l]} - "
                           f"({eta.comps[0][l]} * {d.comps[0][l]} + _sqrt({k.comps[0][l]})) * {n.comps[q][l]})"
                           for l in range(c.L)) for q in range(i.type.size)]
            return c.temp(i.type, comps)
        if name == "matrixCompMult":
            a, b = self.floats(node, name, args, 2)
            if a.type != b.type or not a.type.is_matrix:
                raise self.no_match(node, name, args)
            return self.map(a.type, "({x} * {y})", a, b)
        if name in ("outerProduct", "transpose"):
            if c.version < 120:
                raise self.no_match(node, name, args)
            if name == "transpose":
                (m,) = self.floats(node, name, args, 1)
                if not m.type.is_matrix:
                    raise self.no_match(node, name, args)
                t = Type("float", m.type.cols, m.type.rows)
                return c.temp(t, [m.comps[r * m.type.rows + j] for j in range(t.cols) for r in range(t.rows)])
            a, b = self.floats(node, name, args, 2)
            if not (a.type.is_vector and b.type.is_vector):
                raise self.no_match(node, name, args)
            t = Type("float", a.type.rows, b.type.rows)
            return c.temp(t, [tuple(f"{a.comps[r][l]} * {b.comps[j][l]}" for l in range(c.L))
                              for j in range(t.cols) for r in range(t.rows)])
        if name in _RELATIONAL:
            if len(args) != 2 or types[0] != types[1] or not types[0].is_vector:
                raise self.no_match(node, name, args)
            if types[0].base == "bool" and name not in ("equal", "notEqual"):
                raise self.no_match(node, name, args)
            return self.map(with_base(types[0], "bool"), "({x} %s {y})" % _RELATIONAL[name], *args)
        if name in ("any", "all", "not"):
            if len(args) != 1 or not types[0].is_vector or types[0].base != "bool":
                raise self.no_match(node, name, args)
            x = args[0]
            if name == "not":
                return self.map(x.type, "(not {x})", x)
            join = " or " if name == "any" else " and "
            return c.temp(BOOL, [tuple("(" + join.join(x.comps[k][l] for k in range(x.type.size)) + ")"
                                       for l in range(c.L))])
        raise self.no_match(node, name, args)

    def no_match(self, node, name, args):
        from .compiler import GLSLError
        return GLSLError(node, f"no matching function for call to `{name}({', '.join(str(a.type) for a in args)})'")

    def floats(self, node, name, args, n):
        """``args``, ``n`` of them, as float scalars, vectors or matrices (ints converted under 1.20)."""
        if len(args) != n:
            raise self.no_match(node, name, args)
        out = []
        for a in args:
            t = a.type
            if t.base == "int" and self.c.version >= 120 and not t.is_array:
                a = self.c.convert(node, a, with_base(t, "float"), "")
            elif t.base != "float" or t.is_array:
                raise self.no_match(node, name, args)
            out.append(a)
        return out

    def map(self, t, template, *vals):
        """Component-wise ``template`` ({x}, {y}, {z}) over ``vals`` (scalars broadcast)."""
        c = self.c
        comps = []
        for k in range(t.size):
            lanes = []
            for l in range(c.L):
                parts = {}
                for key, v in zip("xyz", vals):
                    parts[key] = v.comps[0 if v.type.size == 1 else k][l]
                lanes.append(template.format(**parts))
            comps.append(tuple(lanes))
        return c.temp(t, comps)

    def reduce(self, t, a, b, sqrt=False):
        c = self.c
        lanes = []
        for l in range(c.L):
            s = " + ".join(f"{a.comps[k][l]} * {b.comps[k][l]}" for k in range(a.type.size))
            lanes.append(f"_sqrt({s})" if sqrt else f"({s})")
        return c.temp(t, [tuple(lanes)])

    def derivative(self, node, name, x):
        c = self.c
        c.interface.derivatives = True
        if name == "fwidth":
            dx, dy = self.derivative(node, "dFdx", x), self.derivative(node, "dFdy", x)
            return self.map(x.type, "(abs({x}) + abs({y}))", dx, dy)
        comps = []
        for k in range(x.type.size):
            v = x.comps[k]
            if name == "dFdx":       # lanes: 0 top-left, 1 top-right, 2 bottom-left, 3 bottom-right
                comps.append((f"{v[1]} - {v[0]}", f"{v[1]} - {v[0]}", f"{v[3]} - {v[2]}", f"{v[3]} - {v[2]}"))
            else:                    # GL's y goes up: the top row minus the bottom one
                comps.append((f"{v[0]} - {v[2]}", f"{v[1]} - {v[3]}", f"{v[0]} - {v[2]}", f"{v[1]} - {v[3]}"))
        return c.temp(x.type, comps)

    def texture(self, node, name, args):
        from .compiler import GLSLError
        c = self.c
        sampler, sizes, projective, explicit = _TEXTURE[name]
        if explicit and c.stage != "vertex":
            raise GLSLError(node, f"no matching function for call to `{name}' in a fragment shader "
                                  "(the Lod forms are the vertex shader's)")
        extra = 1 if explicit or c.stage == "fragment" else 0
        if not (2 <= len(args) <= 2 + extra) or args[0].type != Type(sampler):
            raise self.no_match(node, name, args)
        coord = args[1]
        if coord.type.base != "float" or coord.type.size not in sizes or not (coord.type.is_vector or
                                                                              coord.type.is_scalar):
            raise self.no_match(node, name, args)
        if explicit and len(args) != 3:
            raise self.no_match(node, name, args)
        extra_arg = self.floats(node, name, [args[2]], 1)[0] if len(args) == 3 else None
        if extra_arg is not None and not extra_arg.type.is_scalar:
            raise self.no_match(node, name, args)
        unit = c.temp(INT, [tuple(f"int({a})" for a in args[0].comps[0])])
        n = coord.type.size
        shadow = sampler.endswith("Shadow")
        dims = 3 if shadow else sizes[0] if not projective else {"sampler1D": 1, "sampler2D": 2,
                                                                  "sampler3D": 3}[sampler]
        # (s, t, r) per lane; the projective forms divide by the last component
        st = []
        for l in range(c.L):
            q = coord.comps[n - 1][l] if projective else None
            comp = [coord.comps[k][l] for k in range(min(dims, n))]
            if projective:
                comp = [f"_div({x}, {q})" for x in comp]
            while len(comp) < 3:
                comp.append("0.0")
            st.append(comp)
        coords = c.temp(VEC3, [tuple(st[l][k] for l in range(c.L)) for k in range(3)])
        s, t, r = coords.comps
        u = unit.comps[0][0]
        lod_name = c.fresh("lod")
        if c.stage == "fragment":
            bias = extra_arg.comps[0][0] if extra_arg is not None else "0.0"
            c.emit(f"{lod_name} = _quad_lod(TL, TUI, TUF, {u}, {s[0]}, {t[0]}, {r[0]}, {s[1]}, {t[1]}, {r[1]}, "
                   f"{s[2]}, {t[2]}, {r[2]}, {bias})")
            lods = (lod_name,) * c.L
        else:
            lod = extra_arg.comps[0][0] if explicit else "0.0"
            c.emit(f"{lod_name} = _fixed_lod(TUF, {u}, {lod})")
            lods = (lod_name,) * c.L
        out = c.fresh("tx")
        comps = [[], [], [], []]
        for l in range(c.L):
            names = [f"{out}_{k}_{l}" for k in range(4)]
            c.emit(f"{', '.join(names)} = _texel(TX, TL, TUI, TUF, {u}, {s[l]}, {t[l]}, {r[l]}, {lods[l]})")
            for k in range(4):
                comps[k].append(names[k])
        from .compiler import Val
        return Val(VEC4, [tuple(x) for x in comps])
