"""GLSL 1.20's types (section 4.1): scalars, vectors, matrices, samplers, structs and arrays.

A :class:`Type` flattens to scalar components, the order the code generator keeps them in:
a vector's x, y, z, w; a matrix column by column; a struct field by field; an array element
by element.
"""
from dataclasses import dataclass

SCALARS = ("float", "int", "bool")
SAMPLERS = ("sampler1D", "sampler2D", "sampler3D", "samplerCube", "sampler1DShadow", "sampler2DShadow")


@dataclass(frozen=True)
class Type:
    """``base``: float, int, bool, void, a sampler's name or "struct"; ``cols`` x ``rows``: a
    vector is one column of ``rows``, a matrix ``cols`` columns; ``array``: the length of an
    array of these, or None; ``fields``: a struct's ``((name, Type), ...)``."""
    base: str
    rows: int = 1
    cols: int = 1
    array: int = None
    name: str = None             # a struct's name
    fields: tuple = ()

    @property
    def element(self):
        """The type of one element of an array."""
        return Type(self.base, self.rows, self.cols, None, self.name, self.fields)

    def of_array(self, n):
        return Type(self.base, self.rows, self.cols, n, self.name, self.fields)

    @property
    def is_array(self):
        return self.array is not None

    @property
    def is_scalar(self):
        return self.base in SCALARS and self.rows == 1 and self.cols == 1 and not self.is_array

    @property
    def is_vector(self):
        return self.base in SCALARS and self.rows > 1 and self.cols == 1 and not self.is_array

    @property
    def is_matrix(self):
        return self.base == "float" and self.cols > 1 and not self.is_array

    @property
    def is_numeric(self):
        """A scalar, vector or matrix of float or int (what arithmetic takes)."""
        return self.base in ("float", "int") and not self.is_array

    @property
    def is_sampler(self):
        return self.base in SAMPLERS

    @property
    def is_struct(self):
        return self.base == "struct"

    @property
    def column(self):
        """The type of one column of a matrix, or one component of a vector."""
        if self.is_matrix:
            return Type("float", self.rows)
        return Type(self.base)

    @property
    def element_size(self):
        """Scalar components of one element (of the whole type when not an array)."""
        if self.is_struct:
            return sum(t.size for _, t in self.fields)
        if self.is_sampler or self.base == "void":
            return 1 if self.is_sampler else 0
        return self.rows * self.cols

    @property
    def size(self):
        return self.element_size * (self.array or 1)

    def field(self, name):
        """``(offset, Type)`` of a struct's field, or None."""
        offset = 0
        for n, t in self.fields:
            if n == name:
                return offset, t
            offset += t.size
        return None

    def __str__(self):
        if self.is_struct:
            text = self.name
        elif self.is_sampler or self.base == "void":
            text = self.base
        elif self.cols > 1:
            text = f"mat{self.cols}" if self.cols == self.rows else f"mat{self.cols}x{self.rows}"
        elif self.rows > 1:
            text = {"float": "", "int": "i", "bool": "b"}[self.base] + f"vec{self.rows}"
        else:
            text = self.base
        return f"{text}[{self.array}]" if self.is_array else text


FLOAT, INT, BOOL, VOID = Type("float"), Type("int"), Type("bool"), Type("void")


def vector(base, n):
    return Type(base, n)


def _named():
    names = {"float": FLOAT, "int": INT, "bool": BOOL, "void": VOID}
    for n in (2, 3, 4):
        names[f"vec{n}"], names[f"ivec{n}"], names[f"bvec{n}"] = Type("float", n), Type("int", n), Type("bool", n)
        names[f"mat{n}"] = Type("float", n, n)
        for r in (2, 3, 4):
            names[f"mat{n}x{r}"] = Type("float", r, n)
    for s in SAMPLERS:
        names[s] = Type(s)
    return names


BUILTIN_TYPES = _named()


def with_base(t, base):
    """``t``'s shape with components of ``base`` (vec3 -> ivec3)."""
    return Type(base, t.rows, t.cols)
