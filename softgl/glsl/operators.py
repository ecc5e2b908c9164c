"""GLSL's binary operators (GLSL 1.20 section 5.9): component-wise arithmetic with scalar
broadcasting, the linear-algebra products of matrices and vectors, relational, equality
and logical operators."""
from .types import BOOL, Type

ARITHMETIC = ("+", "-", "*", "/")


def _fold(op, a, b, base):
    if op == "+":
        return a + b
    if op == "-":
        return a - b
    if op == "*":
        return a * b
    if op == "/":
        if base == "int":
            if b == 0:
                return None
            q = abs(a) // abs(b)
            return q if (a >= 0) == (b >= 0) else -q
        if b == 0:
            return None
        return a / b
    return None


def _python(op, base, x, y):
    """The Python expression of one component of ``x op y``."""
    if op == "/" and base == "int":
        return f"_idiv({x}, {y})"
    return f"({x} {op} {y})"


def binary(c, node, op, a, b):
    from .compiler import GLSLError
    ta, tb = a.type, b.type
    if op in ARITHMETIC:
        if not (ta.is_numeric and tb.is_numeric) or ta.is_array or tb.is_array:
            raise GLSLError(node, "operands to arithmetic operators must be numeric")
        if ta.base != tb.base:
            a, b = c.balance(node, a, b, op)
            ta, tb = a.type, b.type
            if ta.base != tb.base:
                raise GLSLError(node, "arithmetic operands must have the same base type (int or float)")
        if op == "*" and (ta.is_matrix or tb.is_matrix) and not (ta.is_scalar or tb.is_scalar):
            return _linear_product(c, node, a, b)
        # component-wise, a scalar broadcast to the other's shape
        if ta == tb:
            t = ta
        elif ta.is_scalar:
            t = tb
        elif tb.is_scalar:
            t = ta
        else:
            raise GLSLError(node, "vector size mismatch for arithmetic operator")
        n = t.size
        comps, const = [], []
        for k in range(n):
            ka = 0 if ta.is_scalar else k
            kb = 0 if tb.is_scalar else k
            comps.append(tuple(_python(op, t.base, a.comps[ka][l], b.comps[kb][l]) for l in range(c.L)))
            if a.const is not None and b.const is not None:
                const.append(_fold(op, a.const[ka], b.const[kb], t.base))
        if not const or any(v is None for v in const):
            const = None
        elif t.base == "int":
            from .compiler import _int32
            const = [_int32(int(v)) for v in const]
        return c.temp(t, comps, const)
    if op == "%":
        raise GLSLError(node, f"operator '%' is reserved in GLSL {c.version // 100}.{c.version % 100:02d} "
                              "(GLSL 1.30 or GLSL ES 3.00 required)")
    if op in ("<", ">", "<=", ">="):
        if ta.base != tb.base:
            a, b = c.balance(node, a, b, op)
            ta, tb = a.type, b.type
        if not (ta.is_scalar and tb.is_scalar and ta.base in ("float", "int") and ta == tb):
            raise GLSLError(node, "operands to relational operators must be scalar and numeric")
        const = [_compare(op, a.const[0], b.const[0])] if a.const is not None and b.const is not None else None
        return c.temp(BOOL, [tuple(f"({a.comps[0][l]} {op} {b.comps[0][l]})" for l in range(c.L))], const)
    if op in ("==", "!="):
        if ta != tb:
            a, b = c.balance(node, a, b, op)
            ta, tb = a.type, b.type
        if ta != tb or ta.is_sampler:
            raise GLSLError(node, "operands of `==' must have the same type" if op == "==" else
                            "operands of `!=' must have the same type")
        lanes = []
        for l in range(c.L):
            parts = [f"({a.comps[k][l]} == {b.comps[k][l]})" for k in range(ta.size)]
            e = " and ".join(parts) if parts else "True"
            lanes.append(f"({e})" if op == "==" else f"(not ({e}))")
        const = None
        if a.const is not None and b.const is not None:
            same = a.const == b.const
            const = [same if op == "==" else not same]
        return c.temp(BOOL, [tuple(lanes)], const)
    if op in ("&&", "||", "^^"):
        if ta != BOOL or tb != BOOL:
            raise GLSLError(node, f"{'LHS' if ta != BOOL else 'RHS'} of `{op}' must be scalar boolean")
        py = {"&&": "and", "||": "or", "^^": "!="}[op]
        const = None
        if a.const is not None and b.const is not None:
            x, y = a.const[0], b.const[0]
            const = [x and y if op == "&&" else (x or y if op == "||" else x != y)]
        return c.temp(BOOL, [tuple(f"({a.comps[0][l]} {py} {b.comps[0][l]})" for l in range(c.L))], const)
    if op in ("&", "|", "^", "<<", ">>"):
        raise GLSLError(node, f"bit-wise operator `{op}' is reserved in GLSL {c.version / 100:.2f}")
    raise GLSLError(node, f"syntax error, unexpected {op!r}")


def _compare(op, x, y):
    return {"<": x < y, ">": x > y, "<=": x <= y, ">=": x >= y}[op]


def _product(c, a_at, b_at, rows, inner, cols):
    """Components (column-major) of the ``rows`` x ``cols`` product of A and B, ``a_at(r, k)``
    and ``b_at(k, j)`` their elements' lane atoms."""
    return [tuple(" + ".join(f"{a_at(r, k)[l]} * {b_at(k, j)[l]}" for k in range(inner)) for l in range(c.L))
            for j in range(cols) for r in range(rows)]


def _linear_product(c, node, a, b):
    """matrix * vector, vector * matrix, matrix * matrix (column-major components)."""
    from .compiler import GLSLError
    ta, tb = a.type, b.type
    if ta.is_matrix and tb.is_vector:
        if ta.cols != tb.rows:
            raise GLSLError(node, "matrix and vector sizes don't match for `*'")
        comps = _product(c, lambda r, k: a.comps[k * ta.rows + r], lambda k, j: b.comps[k], ta.rows, ta.cols, 1)
        return c.temp(Type("float", ta.rows), comps)
    if ta.is_vector and tb.is_matrix:
        if ta.rows != tb.rows:
            raise GLSLError(node, "vector and matrix sizes don't match for `*'")
        comps = _product(c, lambda r, k: a.comps[k], lambda k, j: b.comps[j * tb.rows + k], 1, tb.rows, tb.cols)
        return c.temp(Type("float", tb.cols), comps)
    if ta.is_matrix and tb.is_matrix:
        if ta.cols != tb.rows:
            raise GLSLError(node, "matrix sizes don't match for `*'")
        comps = _product(c, lambda r, k: a.comps[k * ta.rows + r], lambda k, j: b.comps[j * tb.rows + k],
                         ta.rows, ta.cols, tb.cols)
        return c.temp(Type("float", ta.rows, tb.cols), comps)
    raise GLSLError(node, "operands to `*' must be matrices, vectors or scalars")
