"""GLSL's syntax tree, from tree-sitter's GLSL grammar (``tree-sitter-glsl``).

The grammar is C's with GLSL's keywords; :func:`parse` returns its tree and the first
syntax error as Mesa words it (``syntax error, unexpected ...``), with the line and column
of the preprocessed text. Two GLSL forms the grammar does not take are rewritten first,
column for column: ``const in`` parameter qualifiers (``const`` only forbids writes) and
GLSL 1.20's array types in declarations (``float[3] a`` becomes ``float a[3]``).
"""
import re
import warnings

import tree_sitter
import tree_sitter_glsl

with warnings.catch_warnings():
    warnings.simplefilter("ignore", DeprecationWarning)      # Language(int) in tree-sitter 0.23-0.25
    LANGUAGE = tree_sitter.Language(tree_sitter_glsl.language())

_CONST_IN = re.compile(r"\bconst(\s+)(in|out|inout)\b")
# GLSL 1.20's array types in declarations, ``float[3] a``: C's grammar takes ``float a[3]``
_ARRAY_TYPE = re.compile(r"\b([A-Za-z_][A-Za-z0-9_]*)(\s*)\[(\s*[A-Za-z0-9_]+\s*)\](\s+)([A-Za-z_][A-Za-z0-9_]*)"
                         r"(?=\s*[;=,)])")
_NOT_TYPES = {"return", "else", "case"}


class SyntaxProblem(Exception):
    def __init__(self, line, col, message):
        super().__init__(message)
        self.line, self.col, self.message = line, col, message


def _array_declarator(m):
    """``T[n] name`` as ``T name[n]``, the same length, so later columns stay where they were."""
    type_name, space, size, gap, name = m.groups()
    if type_name in _NOT_TYPES:
        return m.group(0)
    moved = f"{type_name}{space}{gap}{name}[{size}]"
    return moved + " " * (len(m.group(0)) - len(moved))


def _first_error(node):
    """The first ERROR or missing node in document order, or None."""
    if node.type == "ERROR" or node.is_missing:
        return node
    if not node.has_error:
        return None
    for child in node.children:
        found = _first_error(child)
        if found is not None:
            return found
    return None


def parse(text):
    """The tree of preprocessed GLSL ``text``; raises :class:`SyntaxProblem` (0-based line,
    1-based column) at its first syntax error."""
    text = _CONST_IN.sub(lambda m: " " * (len("const") + len(m.group(1))) + m.group(2), text)
    text = _ARRAY_TYPE.sub(_array_declarator, text)
    tree = tree_sitter.Parser(LANGUAGE).parse(text.encode("utf-8", "replace"))
    if not any(c.type != "comment" for c in tree.root_node.named_children) and not tree.root_node.has_error:
        raise SyntaxProblem(0, 1, "syntax error, unexpected end of file")
    bad = _first_error(tree.root_node)
    if bad is not None:
        line, col = bad.start_point
        if bad.is_missing:
            # bison reports the token after the gap: the next one in the text
            after = _next_token(tree.root_node, bad.end_byte)
            expecting = "',' or ';'" if bad.type == ";" else f"'{bad.type}'"
            if after is None:
                raise SyntaxProblem(line, col + 1, f"syntax error, unexpected end of file, expecting {expecting}")
            line, col = after.start_point
            raise SyntaxProblem(line, col + 1, f"syntax error, unexpected {_token_name(after)}, expecting {expecting}")
        first = bad.children[0] if bad.children else bad
        while first.children:
            first = first.children[0]
        line, col = first.start_point
        if not first.text:
            raise SyntaxProblem(line, col + 1, "syntax error, unexpected end of file")
        raise SyntaxProblem(line, col + 1, f"syntax error, unexpected {_token_name(first)}")
    return tree


def _token_name(node):
    """A token as bison's messages name it: IDENTIFIER, INTCONSTANT, FLOATCONSTANT or '{text}'."""
    t = node.text.decode("utf-8", "replace")
    if node.type in ("identifier", "field_identifier", "type_identifier"):
        return "IDENTIFIER"
    if node.type == "number_literal":
        return "FLOATCONSTANT" if any(ch in t.lower() for ch in ".ef") and not t.lower().startswith("0x") \
            else "INTCONSTANT"
    return repr(t) if len(t) <= 3 else t


def _next_token(root, offset):
    """The first leaf token starting at or after byte ``offset``."""
    best = None
    stack = [root]
    while stack:
        n = stack.pop()
        if n.end_byte <= offset and n.child_count:
            continue
        if n.child_count == 0:
            if n.start_byte >= offset and not n.is_missing and n.end_byte > n.start_byte:
                if best is None or n.start_byte < best.start_byte:
                    best = n
            continue
        stack.extend(n.children)
    return best


def text(node):
    return node.text.decode("utf-8", "replace")


def named(node):
    """The named children of ``node`` (no punctuation)."""
    return [c for c in node.children if c.is_named]
