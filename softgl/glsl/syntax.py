"""GLSL's syntax tree, from tree-sitter's GLSL grammar (``tree-sitter-glsl``).

The grammar is C's with GLSL's keywords; :func:`parse` returns its tree and the first
syntax error as Mesa words it (``syntax error, unexpected ...``), with the line and column
of the preprocessed text. Two GLSL forms the grammar does not take are rewritten first,
column for column: ``const in`` parameter qualifiers (``const`` only forbids writes) and
nothing else yet; ``float[3] a`` declarations of GLSL 1.20 are not parsed.
"""
import re
import warnings

import tree_sitter
import tree_sitter_glsl

with warnings.catch_warnings():
    warnings.simplefilter("ignore", DeprecationWarning)      # Language(int) in tree-sitter 0.23-0.25
    LANGUAGE = tree_sitter.Language(tree_sitter_glsl.language())

_CONST_IN = re.compile(r"\bconst(\s+)(in|out|inout)\b")


class SyntaxProblem(Exception):
    def __init__(self, line, col, message):
        super().__init__(message)
        self.line, self.col, self.message = line, col, message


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
    tree = tree_sitter.Parser(LANGUAGE).parse(text.encode("utf-8", "replace"))
    bad = _first_error(tree.root_node)
    if bad is not None:
        line, col = bad.start_point
        if bad.is_missing:
            raise SyntaxProblem(line, col + 1, f"syntax error, unexpected token, expecting {bad.type}")
        first = bad.children[0] if bad.children else bad
        while first.children:
            first = first.children[0]
        token = first.text.decode("utf-8", "replace") or "end of file"
        line, col = first.start_point
        raise SyntaxProblem(line, col + 1, f"syntax error, unexpected {token!r}" if token != "end of file"
                            else "syntax error, unexpected end of file")
    return tree


def text(node):
    return node.text.decode("utf-8", "replace")


def named(node):
    """The named children of ``node`` (no punctuation)."""
    return [c for c in node.children if c.is_named]
