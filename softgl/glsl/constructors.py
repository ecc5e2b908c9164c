"""Constructors (GLSL 1.20 section 5.4): conversions, vectors and matrices from components,
matrices from a scalar or a matrix, structs and arrays."""
from .types import Type


def _cast(base, src_base, atom):
    """One component converted to ``base`` (GLSL's conversions: float -> int truncates,
    anything -> bool is != 0)."""
    if base == src_base:
        return atom
    if base == "float":
        return f"(1.0 if {atom} else 0.0)" if src_base == "bool" else f"float({atom})"
    if base == "int":
        return f"_to_int({atom})" if src_base == "float" else f"(1 if {atom} else 0)"
    return f"({atom} != 0)"


def _cast_const(base, v):
    if base == "float":
        return float(v)
    if base == "int":
        return int(v)
    return bool(v)


def construct(c, node, t, args):
    from .compiler import GLSLError, _base_of
    if t.is_sampler or t.base == "void":
        raise GLSLError(node, f"cannot construct `{t}' type")
    if not args:
        raise GLSLError(node, f"too few components to construct `{t}'")
    if any(a.type.is_array or a.type.is_sampler or a.type.base == "void" for a in args) and not t.is_struct:
        raise GLSLError(node, f"cannot construct `{t}' from a non-numeric data type")
    if t.is_struct:
        if len(args) != len(t.fields):
            raise GLSLError(node, f"parameter count mismatch for structure `{t.name}' constructor")
        comps, const = [], []
        for (fname, ft), a in zip(t.fields, args):
            a = c.convert(node, a, ft, f"parameter type mismatch for structure `{t.name}' constructor: "
                                       f"field `{fname}' is {ft}, not {a.type}")
            comps.extend(a.comps)
            const = const + a.const if const is not None and a.const is not None else None
        return c.temp(t, comps, const)
    if any(a.type.is_struct for a in args):
        raise GLSLError(node, f"cannot construct `{t}' from a struct")
    base = t.base
    n = t.size
    # a matrix from a single matrix: its overlap, identity elsewhere
    if t.is_matrix and len(args) == 1 and args[0].type.is_matrix:
        m = args[0]
        comps, const = [], []
        for j in range(t.cols):
            for r in range(t.rows):
                if j < m.type.cols and r < m.type.rows:
                    k = j * m.type.rows + r
                    comps.append(m.comps[k])
                    const.append(m.const[k] if m.const is not None else None)
                else:
                    v = 1.0 if j == r else 0.0
                    comps.append((repr(v),) * c.L)
                    const.append(v)
        return c.temp(t, comps, None if None in const else const)
    # from a single scalar: a conversion, a vector's every component, a matrix's diagonal
    if len(args) == 1 and args[0].type.is_scalar:
        a = args[0]
        atom = tuple(_cast(base, a.type.base, x) for x in a.comps[0])
        cv = _cast_const(base, a.const[0]) if a.const is not None else None
        s = c.temp(Type(base), [atom], [cv] if cv is not None else None)
        if t.is_matrix:
            comps = [s.comps[0] if j == r else ("0.0",) * c.L for j in range(t.cols) for r in range(t.rows)]
            const = [cv if j == r else 0.0 for j in range(t.cols) for r in range(t.rows)] if cv is not None else None
            return Val_of(c, t, comps, const)
        return Val_of(c, t, [s.comps[0]] * n, [cv] * n if cv is not None else None)
    # from components, in order
    flat, flat_const, used = [], [], 0
    for i, a in enumerate(args):
        if used >= n:
            raise GLSLError(node, f"too many parameters to `{t}' constructor")
        for k in range(a.type.size):
            flat.append(tuple(_cast(base, _base_of(a.type, k), x) for x in a.comps[k]))
            flat_const.append(_cast_const(base, a.const[k]) if a.const is not None else None)
        used += a.type.size
    if t.is_matrix and len(args) > 1 and any(a.type.is_matrix for a in args):
        raise GLSLError(node, "cannot construct matrix from matrix and other arguments")
    if len(flat) < n:
        raise GLSLError(node, f"too few components to construct `{t}'")
    if t.is_scalar and len(args) == 1:
        pass
    comps, const = flat[:n], flat_const[:n]
    return c.temp(t, comps, None if None in const else const)


def Val_of(c, t, comps, const):
    from .compiler import Val
    return Val(t, list(comps), const)


def array_constructor(c, node, t, args):
    from .compiler import GLSLError
    if len(args) != t.array:
        raise GLSLError(node, f"array constructor must have {t.array} parameters, not {len(args)}")
    comps, const = [], []
    for a in args:
        a = c.convert(node, a, t.element, f"array constructor argument of type {a.type} cannot be {t.element}")
        comps.extend(a.comps)
        const = const + a.const if const is not None and a.const is not None else None
    return c.temp(t, comps, const)
