"""The GLSL preprocessor (GLSL 1.20 section 3.3), with Mesa's glcpp for behaviour and messages.

:func:`preprocess` takes a shader's source (the strings of glShaderSource, joined) and
returns the text the compiler parses and the info log so far. The output keeps the
source's lines: a directive becomes an empty line, a macro expands on the line that names
it, and :attr:`Preprocessed.lines` gives each output line the number a message reports
(``#line`` changes it). Messages read as Mesa writes them,
``0:LINE(COLUMN): preprocessor error: ...``, with 1-based lines and columns.

What it does:
- comments (``//``, ``/* */``) become a space; a backslash before a newline joins the lines
  (as glcpp does), the lines after keeping their numbers;
- ``#version`` (110 or 120; only before anything but comments and space), ``#extension``
  (no extension is supported: ``require`` and ``enable`` are the compiler's error and
  warning), ``#pragma`` (ignored), ``#line``, ``#error``, the null directive ``#``;
- ``#define`` of object-like and function-like macros, ``#undef``, names starting with
  ``GL_`` refused and names with ``__`` warned about, as Mesa;
- ``#if``, ``#ifdef``, ``#ifndef``, ``#elif``, ``#else``, ``#endif`` with C's integer
  expressions and ``defined``; an unknown name in ``#if`` is 0;
- ``__LINE__``, ``__FILE__`` (the source string number) and ``__VERSION__``.

A function-like macro's arguments must be on the line of its name.
"""
import re
from dataclasses import dataclass, field

SUPPORTED_VERSIONS = (110, 120)

_TOKEN = re.compile(r"""
    (?P<space>[ \t\r\f\v]+)
  | (?P<ident>[A-Za-z_][A-Za-z0-9_]*)
  | (?P<number>\.?[0-9](?:[eE][+-]|[A-Za-z0-9_.])*)
  | (?P<punct><<=|>>=|\+\+|--|<<|>>|<=|>=|==|!=|&&|\|\||\^\^|\+=|-=|\*=|/=|%=|&=|\^=|\|=|\#\#|[-+*/%<>=!&|^~?:;,.(){}\[\]\#])
  | (?P<other>.)
""", re.VERBOSE | re.DOTALL)


@dataclass
class Token:
    kind: str           # space, ident, number, punct, other
    text: str
    col: int            # 1-based column in its line
    hide: frozenset = frozenset()   # macros not to expand again inside this token's expansion


def tokens(line):
    return [Token(m.lastgroup, m.group(), m.start() + 1) for m in _TOKEN.finditer(line)]


@dataclass
class Macro:
    name: str
    params: tuple = None        # None: object-like
    body: tuple = ()            # token texts, spaces kept as one " "


class PreprocessorError(Exception):
    """Stops preprocessing: its message is in the log already."""


@dataclass
class Preprocessed:
    text: str
    lines: list                  # per output line (0-based index): the line number messages report
    version: int
    log: list = field(default_factory=list)    # "0:L(C): ..." lines, errors and warnings
    ok: bool = True
    extensions: dict = field(default_factory=dict)   # name -> behaviour, as #extension set them


class _Log:
    def __init__(self, source_number=0):
        self.lines, self.ok, self.source = [], True, source_number

    def error(self, line, col, message, prefix="preprocessor error"):
        self.lines.append(f"{self.source}:{line}({col}): {prefix}: {message}")
        self.ok = False
        raise PreprocessorError(message)

    def warning(self, line, col, message, prefix="preprocessor warning"):
        self.lines.append(f"{self.source}:{line}({col}): {prefix}: {message}")


def _physical_lines(source):
    """The source's lines with comments blanked and backslash-newlines joined, each line
    keeping its number (a joined line leaves an empty one after it per newline removed)."""
    out, i, n = [], 0, len(source)
    current, pending_blank = [], 0
    while i < n:
        ch = source[i]
        if ch == "\\" and source.startswith("\n", i + 1):
            pending_blank += 1
            i += 2
        elif ch == "\\" and source.startswith("\r\n", i + 1):
            pending_blank += 1
            i += 3
        elif ch == "\n":
            out.append("".join(current))
            out.extend([""] * pending_blank)
            current, pending_blank = [], 0
            i += 1
        elif source.startswith("//", i):
            j = source.find("\n", i)
            i = n if j < 0 else j
        elif source.startswith("/*", i):
            j = source.find("*/", i + 2)
            end = n if j < 0 else j + 2
            newlines = source.count("\n", i, end)
            current.append(" ")
            if newlines:
                out.append("".join(current))
                out.extend([""] * (newlines - 1 + pending_blank))
                current, pending_blank = [], 0
            i = end
        else:
            current.append(ch)
            i += 1
    out.append("".join(current))
    out.extend([""] * pending_blank)
    return out


class _Preprocessor:
    def __init__(self, log):
        self.log = log
        self.macros = {}
        self.version = 110
        self.extensions = {}

    # --- macros -----------------------------------------------------------------------
    def expand(self, toks, line, depth=0):
        """``toks`` with every macro expanded (C's rescanning, a macro never inside its own
        expansion)."""
        if depth > 256:
            self.log.error(line, toks[0].col if toks else 1, "macro expansion too deep")
        out, i = [], 0
        while i < len(toks):
            t = toks[i]
            if t.kind != "ident" or t.text in t.hide:
                out.append(t)
                i += 1
                continue
            if t.text == "__LINE__":
                out.append(Token("number", str(line), t.col))
                i += 1
                continue
            if t.text == "__FILE__":
                out.append(Token("number", str(self.log.source), t.col))
                i += 1
                continue
            if t.text == "__VERSION__":
                out.append(Token("number", str(self.version), t.col))
                i += 1
                continue
            m = self.macros.get(t.text)
            if m is None:
                out.append(t)
                i += 1
                continue
            hide = t.hide | {m.name}
            if m.params is None:
                body = [Token(k, s, t.col, hide) for k, s in m.body]
                out.extend(self.expand(body, line, depth + 1))
                i += 1
                continue
            j = i + 1
            while j < len(toks) and toks[j].kind == "space":
                j += 1
            if j >= len(toks) or toks[j].text != "(":
                out.append(t)               # a function-like macro's name alone is a name
                i += 1
                continue
            args, j = self._arguments(toks, j, line, t)
            if len(args) != len(m.params) and not (len(m.params) == 0 and args == [[]]):
                self.log.error(line, t.col, f"Error: macro {m.name} invoked with {len(args)} arguments "
                                            f"(expected {len(m.params)})")
            expanded = [self.expand(a, line, depth + 1) for a in args]
            body = []
            for k, s in m.body:
                if k == "ident" and s in m.params:
                    body.extend(Token(x.kind, x.text, t.col, x.hide | hide) for x in expanded[m.params.index(s)])
                else:
                    body.append(Token(k, s, t.col, hide))
            out.extend(self.expand(body, line, depth + 1))
            i = j
        return out

    def _arguments(self, toks, j, line, name):
        """A function-like macro's arguments from the ``(`` at ``toks[j]``: ``(args, index
        after the ``)``)``; each argument's tokens, outer spaces dropped."""
        level, args, cur = 0, [], []
        j += 1
        while j < len(toks):
            t = toks[j]
            if t.text == "(":
                level += 1
            elif t.text == ")":
                if level == 0:
                    args.append(cur)
                    return [_strip(a) for a in args], j + 1
                level -= 1
            elif t.text == "," and level == 0:
                args.append(cur)
                cur = []
                j += 1
                continue
            cur.append(t)
            j += 1
        self.log.error(line, name.col, f"Error: macro {name.text} call is not closed on its line")

    def define(self, rest, line):
        toks = [t for t in rest]
        words = [t for t in toks if t.kind != "space"]
        if not words or words[0].kind != "ident":
            self.log.error(line, 1, "#define without macro name")
        name = words[0]
        self._check_name(name, line)
        k = toks.index(name) + 1
        params = None
        if k < len(toks) and toks[k].text == "(":       # function-like: "(" right after the name
            params, k = self._parameters(toks, k, line)
        body = tuple((t.kind, " " if t.kind == "space" else t.text) for t in _strip(toks[k:]))
        macro = Macro(name.text, params, body)
        old = self.macros.get(name.text)
        if old is not None and (old.params, old.body) != (macro.params, macro.body):
            self.log.error(line, name.col, f"Redefinition of macro {name.text}\n")
        self.macros[name.text] = macro

    def _parameters(self, toks, k, line):
        params, k, want_name = [], k + 1, True
        while k < len(toks):
            t = toks[k]
            k += 1
            if t.kind == "space":
                continue
            if t.text == ")" and (not want_name or not params):
                return tuple(params), k
            if want_name and t.kind == "ident":
                if t.text in params:
                    self.log.error(line, t.col, f"Duplicate macro parameter \"{t.text}\"")
                params.append(t.text)
                want_name = False
            elif not want_name and t.text == ",":
                want_name = True
            else:
                self.log.error(line, t.col, f"syntax error, unexpected {t.text!r} in macro parameters")
        self.log.error(line, toks[-1].col if toks else 1, "syntax error, unterminated macro parameters")

    def _check_name(self, name, line):
        if name.text in ("__LINE__", "__FILE__", "__VERSION__", "defined"):
            self.log.error(line, name.col, f"Cannot redefine or undefine the predefined name {name.text}")
        if name.text.startswith("GL_"):
            self.log.error(line, name.col, 'Macro names starting with "GL_" are reserved.\n')
        if "__" in name.text:
            self.log.warning(line, name.col, 'Macro names containing "__" are reserved for use by the '
                                             'implementation.\n')

    # --- #if expressions ----------------------------------------------------------------
    def condition(self, rest, line, end_col):
        """The value of an #if / #elif expression: ``defined`` first, then macros, then any
        name left is 0."""
        toks, out, i = [t for t in rest if t.kind != "space"], [], 0
        while i < len(toks):
            t = toks[i]
            if t.text == "defined":
                if i + 1 < len(toks) and toks[i + 1].kind == "ident":
                    out.append(Token("number", "1" if toks[i + 1].text in self.macros else "0", t.col))
                    i += 2
                    continue
                if (i + 3 < len(toks) and toks[i + 1].text == "(" and toks[i + 2].kind == "ident"
                        and toks[i + 3].text == ")"):
                    out.append(Token("number", "1" if toks[i + 2].text in self.macros else "0", t.col))
                    i += 4
                    continue
                self.log.error(line, t.col, "syntax error, unexpected use of defined")
            out.append(t)
            i += 1
        expanded = [t for t in self.expand(out, line) if t.kind != "space"]
        values = [Token("number", "0", t.col) if t.kind == "ident" else t for t in expanded]
        if not values:
            self.log.error(line, 1, "#if with no expression")
        return _Expression(values, line, end_col, self.log).value()


def _strip(toks):
    a, b = 0, len(toks)
    while a < b and toks[a].kind == "space":
        a += 1
    while b > a and toks[b - 1].kind == "space":
        b -= 1
    return toks[a:b]


_BINARY = {"||": 1, "&&": 2, "|": 3, "^": 4, "&": 5, "==": 6, "!=": 6, "<": 7, ">": 7, "<=": 7, ">=": 7,
           "<<": 8, ">>": 8, "+": 9, "-": 9, "*": 10, "/": 10, "%": 10}


class _Expression:
    """C's integer constant expressions over 32-bit signed integers, as glcpp evaluates them."""

    def __init__(self, toks, line, end_col, log):
        self.toks, self.i, self.line, self.end_col, self.log = toks, 0, line, end_col, log

    def value(self):
        v = self._binary(1)
        if self.i != len(self.toks):
            self._unexpected()
        return v

    def _peek(self):
        return self.toks[self.i].text if self.i < len(self.toks) else None

    def _binary(self, level):
        left = self._unary()
        while True:
            op = self._peek()
            prec = _BINARY.get(op)
            if prec is None or prec < level:
                return left
            self.i += 1
            right = self._binary(prec + 1)
            left = self._apply(op, left, right)

    def _apply(self, op, a, b):
        if op == "/" and b == 0:
            self.log.error(self.line, self.end_col, "division by 0 in preprocessor directive")
        if op == "%" and b == 0:
            self.log.error(self.line, self.end_col, "zero modulus in preprocessor directive")
        r = {"||": lambda: int(bool(a) or bool(b)), "&&": lambda: int(bool(a) and bool(b)),
             "|": lambda: a | b, "^": lambda: a ^ b, "&": lambda: a & b, "==": lambda: int(a == b),
             "!=": lambda: int(a != b), "<": lambda: int(a < b), ">": lambda: int(a > b),
             "<=": lambda: int(a <= b), ">=": lambda: int(a >= b), "<<": lambda: a << (b & 31),
             ">>": lambda: a >> (b & 31), "+": lambda: a + b, "-": lambda: a - b, "*": lambda: a * b,
             "/": lambda: _c_div(a, b), "%": lambda: a - _c_div(a, b) * b}[op]()
        return ((r + 2 ** 31) % 2 ** 32) - 2 ** 31

    def _unary(self):
        op = self._peek()
        if op in ("+", "-", "~", "!"):
            self.i += 1
            v = self._unary()
            return {"+": v, "-": -v, "~": ~v, "!": int(not v)}[op]
        if op == "(":
            self.i += 1
            v = self._binary(1)
            if self._peek() != ")":
                self._unexpected()
            self.i += 1
            return v
        if self.i < len(self.toks) and self.toks[self.i].kind == "number":
            t = self.toks[self.i]
            self.i += 1
            return _integer(t, self.line, self.log)
        self._unexpected()

    def _unexpected(self):
        """glcpp's bison message, at the directive's end as glcpp places it."""
        name = "NEWLINE" if self.i >= len(self.toks) else _token_name(self.toks[self.i])
        self.log.error(self.line, self.end_col, f"syntax error, unexpected {name}")


_NAMED = {"<<": "LEFT_SHIFT", ">>": "RIGHT_SHIFT", "<=": "LESS_OR_EQUAL", ">=": "GREATER_OR_EQUAL",
          "==": "EQUAL", "!=": "NOT_EQUAL", "&&": "AND", "||": "OR", "##": "PASTE", "++": "PLUS_PLUS",
          "--": "MINUS_MINUS"}


def _token_name(tok):
    """A token as glcpp's grammar names it in a syntax error."""
    if tok.kind == "ident":
        return "IDENTIFIER"
    if tok.kind == "number":
        return "INTEGER" if tok.text.rstrip("uU").isalnum() and "." not in tok.text else "OTHER"
    if tok.text in _NAMED:
        return _NAMED[tok.text]
    if len(tok.text) == 1 and tok.text in "+-*/%<>&|^!~(),":
        return f"'{tok.text}'"
    return "OTHER"


def _c_div(a, b):
    """C's integer division: the quotient truncated toward zero."""
    q = abs(a) // abs(b)
    return q if (a < 0) == (b < 0) else -q


def _integer(tok, line, log):
    text = tok.text.rstrip("uU")
    try:
        if text.lower().startswith("0x"):
            v = int(text, 16)
        elif len(text) > 1 and text.startswith("0"):
            v = int(text, 8)
        else:
            v = int(text, 10)
    except ValueError:
        log.error(line, tok.col, f"invalid integer {tok.text!r} in #if expression")
    return ((v + 2 ** 31) % 2 ** 32) - 2 ** 31


_BEHAVIOURS = ("require", "enable", "warn", "disable")


def preprocess(source, stage="fragment"):
    """Preprocess GLSL ``source`` (str) for a ``stage`` ("vertex" or "fragment") shader.

    Returns a :class:`Preprocessed`; on an error its ``ok`` is False, its ``log`` holds
    Mesa's message and its ``text`` is what came before.
    """
    log = _Log()
    pp = _Preprocessor(log)
    out, numbers = [], []
    try:
        _run(pp, _physical_lines(source), stage, out, numbers)
    except PreprocessorError:
        pass
    return Preprocessed("\n".join(out) + "\n", numbers, pp.version, log.lines, log.ok, pp.extensions)


def _run(pp, lines, stage, out, numbers):
    log = pp.log
    stack = []                  # per open #if: [taking this branch now, a branch was taken, #else seen, line, col]
    number = 1                  # the number of the current line in the preprocessor's messages
    shift = 0                   # what Mesa's compiler adds to it (1 after a #line)
    seen_code = False           # anything but space and comments before: #version is late
    for text in lines:
        active = all(frame[0] for frame in stack)
        toks = tokens(text)
        words = [t for t in toks if t.kind != "space"]
        numbers.append(number + shift)
        if words and words[0].text == "#":
            out.append("")
            rest = toks[toks.index(words[0]) + 1:]
            directive = next((t for t in rest if t.kind != "space"), None)
            name = directive.text if directive is not None else ""
            after = rest[rest.index(directive) + 1:] if directive is not None else []
            end_col = len(text.rstrip()) + 1
            if name in ("if", "ifdef", "ifndef"):
                if not active:
                    stack.append([False, True, False, number, end_col])
                elif name == "if":
                    taken = pp.condition(after, number, end_col) != 0
                    stack.append([taken, taken, False, number, end_col])
                else:
                    ident = next((t for t in after if t.kind != "space"), None)
                    if ident is None or ident.kind != "ident":
                        found = "NEWLINE" if ident is None else _token_name(ident)
                        log.error(number, end_col, f"syntax error, unexpected {found}, expecting IDENTIFIER")
                    taken = (ident.text in pp.macros) == (name == "ifdef")
                    stack.append([taken, taken, False, number, 1])      # glcpp: column 1 for these
            elif name in ("elif", "else", "endif"):
                if not stack:
                    log.error(number, words[0].col, f"#{name} without #if")
                frame = stack[-1]
                if name == "endif":
                    stack.pop()
                elif frame[2]:
                    log.error(number, words[0].col, f"#{name} after #else")
                else:
                    outer = all(f[0] for f in stack[:-1])
                    if name == "else":
                        frame[0], frame[2] = outer and not frame[1], True
                    else:
                        taken = outer and not frame[1] and pp.condition(after, number, end_col) != 0
                        frame[0] = taken
                    frame[1] = frame[1] or frame[0]
            elif not active:
                pass            # other directives in a skipped branch are not looked at
            elif name == "version":
                if seen_code:
                    log.error(number, words[0].col, "#version must appear on the first line")
                seen_code = True
                value = next((t for t in after if t.kind != "space"), None)
                if value is None or value.kind != "number" or not value.text.isdigit():
                    log.error(number, end_col, "syntax error, #version needs a number")
                v = int(value.text)
                if v not in SUPPORTED_VERSIONS:
                    log.error(number, value.col, f"GLSL {v // 100}.{v % 100:02d} is not supported. Supported "
                                                 f"versions are: 1.10 and 1.20", prefix="error")
                extra = [t for t in after[after.index(value) + 1:] if t.kind != "space"]
                if extra:
                    log.error(number, extra[0].col, f"syntax error, unexpected {extra[0].text!r} after #version")
                pp.version = v
            elif name == "define":
                pp.define(after, number)
            elif name == "undef":
                ident = next((t for t in after if t.kind != "space"), None)
                if ident is None or ident.kind != "ident":
                    log.error(number, end_col, "#undef without a macro name")
                pp._check_name(ident, number)
                pp.macros.pop(ident.text, None)
            elif name == "error":
                message = "".join(t.text for t in _strip(after))
                log.error(number, words[0].col, f"#error {message}")
            elif name == "pragma" or name == "":
                pass
            elif name == "extension":
                _extension(pp, after, number, end_col, stage)
            elif name == "line":
                values = [t for t in pp.expand(after, number) if t.kind != "space"]
                if not values or values[0].kind != "number" or not values[0].text.isdigit():
                    log.error(number, end_col, "#line needs a line number")
                if len(values) > 1:
                    log.source = int(values[1].text) if values[1].text.isdigit() else log.source
                # the next line is n in glcpp's messages, and n + 1 in those of Mesa's compiler
                # after it (the GLSL 1.10 reading of #line): ``lines`` keeps the compiler's
                number = int(values[0].text) - 1
                shift = 1
            else:
                log.error(number, words[0].col, "Illegal non-directive after #")
        elif active:
            if words:
                seen_code = True
            out.append("".join(t.text for t in pp.expand(toks, number)))
        else:
            out.append("")
        number += 1
    if stack:
        frame = stack[-1]
        log.error(frame[3], frame[4], "Unterminated #if\n")


def _extension(pp, after, number, end_col, stage):
    """``#extension name : behaviour``: no extension is supported; ``require`` is an error
    and any other behaviour a warning (Mesa's messages, from the compiler)."""
    words = [t for t in after if t.kind != "space"]
    if len(words) != 3 or words[0].kind != "ident" or words[1].text != ":" or words[2].text not in _BEHAVIOURS:
        pp.log.error(number, end_col, "syntax error in #extension")
    name, behaviour = words[0], words[2].text
    pp.extensions[name.text] = behaviour
    if name.text == "all":
        if behaviour in ("require", "enable"):
            pp.log.error(number, name.col, f"cannot {behaviour} all extensions", prefix="error")
        return
    if behaviour == "require":
        pp.log.error(number, name.col, f"extension `{name.text}' unsupported in {stage} shader", prefix="error")
    pp.log.warning(number, name.col, f"extension `{name.text}' unsupported in {stage} shader",
                       prefix="warning")
