"""The GLSL preprocessor (softgl.glsl.preprocessor): its messages and compile status against
Mesa's glcpp, compiling the same sources through OSMesa in the same test, and its output
checked against what the GLSL 1.20 specification says it must be."""
import random

import pytest

from softgl.glsl.preprocessor import preprocess

# sources Mesa's preprocessor (or, for #extension, its compiler's first pass) accepts or
# refuses with a message; each is a fragment shader that compiles when the preprocessor
# lets it through
MESA_CASES = {
    "plain": "#version 110\nvoid main(){ gl_FragColor = vec4(1.0); }\n",
    "no version": "void main(){ gl_FragColor = vec4(1.0); }\n",
    "error directive": "#version 110\n#error hello there\nvoid main(){}\n",
    "version twice": "#version 110\n#version 110\nvoid main(){}\n",
    "version late": "void f(){}\n#version 110\nvoid main(){}\n",
    "version 120": "#version 120\nvoid main(){ gl_FragColor = vec4(float(__VERSION__) / 200.0); }\n",
    "unterminated if": "#version 110\n#if 1\nvoid main(){}\n",
    "unterminated ifdef": "#version 110\n#ifdef A\nvoid main(){}\n",
    "else without if": "#version 110\n#else\nvoid main(){}\n",
    "endif without if": "#version 110\n#endif\nvoid main(){}\n",
    "function macro": "#version 110\n#define C(a, b) vec4(a, b, a, b)\nvoid main(){ gl_FragColor = C(0.5, 1.0); }\n",
    "too few arguments": "#version 110\n#define C(a, b) vec4(a, b, a, b)\nvoid main(){ gl_FragColor = C(0.5); }\n",
    "too many arguments": "#version 110\n#define C(a) vec4(a)\nvoid main(){ gl_FragColor = C(0.5, 1.0); }\n",
    "if expression": "#version 110\n#if defined(FOO) || (3 * 4 == 12 && !0)\nvoid main(){ gl_FragColor = vec4(1.0); }\n"
                     "#else\n#error no\n#endif\n",
    "elif chain": "#version 110\n#define N 3\n#if N == 1\n#error one\n#elif N == 3\nvoid main(){ gl_FragColor = vec4(1.0); }\n"
                  "#else\n#error other\n#endif\n",
    "skipped garbage": "#version 110\n#if 0\n#foo bar\n#error never\n@@@\n#endif\nvoid main(){ gl_FragColor = vec4(1.0); }\n",
    "division by zero": "#version 110\n#if 1 / 0\n#endif\nvoid main(){}\n",
    "modulo by zero": "#version 110\n#if 5 % (2 - 2)\n#endif\nvoid main(){}\n",
    "line": "#version 110\n#line 40\n#error here\n",
    "__LINE__": "#version 110\nvoid main(){ gl_FragColor = vec4(float(__LINE__)); }\n",
    "extension require": "#version 110\n#extension GL_FOO_bar : require\nvoid main(){}\n",
    "extension warn": "#version 110\n#extension GL_FOO_bar : warn\nvoid main(){ gl_FragColor = vec4(1.0); }\n",
    "extension disable": "#version 110\n#extension GL_FOO_bar : disable\nvoid main(){ gl_FragColor = vec4(1.0); }\n",
    "redefinition": "#version 110\n#define A 1\n#define A 2\nvoid main(){}\n",
    "same redefinition": "#version 110\n#define A 1\n#define A 1\nvoid main(){ gl_FragColor = vec4(float(A)); }\n",
    "GL_ reserved": "#version 110\n#define GL_FOO 1\nvoid main(){}\n",
    "__ reserved": "#version 110\n#define A__B 1\nvoid main(){ gl_FragColor = vec4(1.0); }\n",
    "unknown directive": "#version 110\n#foo\nvoid main(){}\n",
    "null directive": "#version 110\n#\nvoid main(){ gl_FragColor = vec4(1.0); }\n",
    "pragma": "#version 110\n#pragma optimize(off)\nvoid main(){ gl_FragColor = vec4(1.0); }\n",
    "continuation": "#version 110\n#define X 1.0 \\\n  + 1.0\nvoid main(){ gl_FragColor = vec4(X); }\n",
    "comments": "#version 110 /* c */\n#define A /* x */ 1 // y\n/* a\nlong comment */\n"
                "void main(){ gl_FragColor = vec4(float(A)); }\n",
    "undefined name in if": "#version 110\n#if FOO\n#error yes\n#endif\nvoid main(){ gl_FragColor = vec4(1.0); }\n",
    "undef": "#version 110\n#define A 1\n#undef A\n#ifdef A\n#error still\n#endif\nvoid main(){ gl_FragColor = vec4(1.0); }\n",
    "nested macros": "#version 110\n#define A B\n#define B(x) (x * 2.0)\nvoid main(){ gl_FragColor = vec4(A(0.25)); }\n",
    "hex and octal": "#version 110\n#if 0x10 != 16 || 010 != 8\n#error radix\n#endif\nvoid main(){ gl_FragColor = vec4(1.0); }\n",
    "no ternary": "#version 110\n#if (1 ? 2 : 0) != 2\n#error ternary\n#endif\nvoid main(){}\n",
    "expression cut short": "#version 110\n#if 1 +\n#endif\nvoid main(){}\n",
    "parenthesis open": "#version 110\n#if (1\n#endif\nvoid main(){}\n",
    "empty if": "#version 110\n#if\n#endif\nvoid main(){}\n",
    "line then a directive": "#version 110\n#line 40\n#if 1 / 0\n#endif\n",
    "elif after else": "#version 110\n#if 1\n#else\n#elif 1\n#endif\nvoid main(){}\n",
    "define without name": "#version 110\n#define\nvoid main(){}\n",
    "ifdef without name": "#version 110\n#ifdef\n#endif\nvoid main(){}\n",
    "shifts and bits": "#version 110\n#if ((1 << 4) | 3) != 19 || (~0 & 255) != 255\n#error bits\n#endif\n"
                       "void main(){ gl_FragColor = vec4(1.0); }\n",
}
# where softgl's message differs on purpose: it lists the versions it has
DIFFERENT_TEXT = {"bad version": "#version 999\nvoid main(){}\n"}


def _mesa_compile(gl, sources):
    out = {}
    for name, src in sources.items():
        shader = gl.glCreateShader(gl.GL_FRAGMENT_SHADER)
        gl.glShaderSource(shader, [src])
        gl.glCompileShader(shader)
        log = gl.glGetShaderInfoLog(shader)
        log = log.decode() if isinstance(log, bytes) else log
        out[name] = (bool(gl.glGetShaderiv(shader, gl.GL_COMPILE_STATUS)), _lines(log))
        gl.glDeleteShader(shader)
    return out


def _lines(log):
    return [line for line in log.splitlines() if line.strip()]


@pytest.fixture(scope="module")
def mesa_answers(mesa):
    got = {}
    mesa.render(lambda gl: got.setdefault("mesa", _mesa_compile(gl, {**MESA_CASES, **DIFFERENT_TEXT})), 8, 8)
    return got["mesa"]


@pytest.mark.parametrize("name", sorted(MESA_CASES))
def test_status_and_messages_match_mesa(mesa_answers, name):
    ok, log = mesa_answers[name]
    mine = preprocess(MESA_CASES[name])
    assert mine.ok == ok, "\n".join(mine.log)
    assert _lines("\n".join(mine.log)) == log


def test_an_unsupported_version_names_the_supported_ones(mesa_answers):
    ok, log = mesa_answers["bad version"]
    mine = preprocess(DIFFERENT_TEXT["bad version"])
    assert not mine.ok and not ok
    assert log[0].startswith("0:1(10): error: GLSL 9.99 is not supported.")
    assert mine.log == ["0:1(10): error: GLSL 9.99 is not supported. Supported versions are: 1.10 and 1.20"]


def test_expansion_keeps_lines_and_follows_the_rules():
    src = ("#version 120\n#define SQ(x) ((x) * (x))\n#define TWO 2.0\n/* two\nlines */ float a = SQ(TWO + 1.0);\n"
           "#define f(x) x + f\nfloat b = f(1.0);\n#line 100\nint c = __LINE__;\n")
    r = preprocess(src)
    assert r.ok and r.version == 120
    lines = r.text.split("\n")
    assert lines[4].strip() == "float a = ((2.0 + 1.0) * (2.0 + 1.0));"
    assert lines[6].strip() == "float b = 1.0 + f;"                 # no expansion inside its own
    assert lines[8].strip() == "int c = 100;"                       # glcpp: `#line 100`, then 100
    assert r.lines[:9] == [1, 2, 3, 4, 5, 6, 7, 8, 101]             # Mesa's compiler: `#line 100`, then 101


def test_expressions_are_c_integer_arithmetic():
    recursive = preprocess("#define f f + 1.0\nfloat x = f;\n")
    assert recursive.ok and recursive.text.split("\n")[1] == "float x = f + 1.0;"   # not expanded again
    for expr, value in (("-7 / 2", -3), ("-7 % 2", -1), ("1 + 2 * 3 - 4", 3), ("(1 << 31) < 0", 1),
                        ("!defined(X) && defined X == 0", 1), ("2 > 1 == 1", 1), ("0x7fffffff + 1 < 0", 1)):
        r = preprocess(f"#if ({expr}) == {value}\nok\n#else\nwrong\n#endif\n")
        assert r.ok and r.text.split("\n")[1] == "ok", (expr, r.log)


def test_any_bytes_give_a_result_or_a_message_never_an_exception():
    rng = random.Random(2026)
    pieces = ["#", "#if", "#define", "(", ")", ",", "A", "A(", "defined", "\\\n", "/*", "*/", "//", "\n",
              "#endif", "#else", "#elif", "1", "0x", "/", "%", " ", "__LINE__", "#line", "#version 110", "\x00", "é"]
    for _ in range(3000):
        src = "".join(rng.choice(pieces) for _ in range(rng.randint(0, 40)))
        r = preprocess(src)
        assert r.ok or r.log
    deep = "#define A0 1\n" + "".join(f"#define A{k} A{k - 1} + A{k - 1}\n" for k in range(1, 300)) + "A299\n"
    r = preprocess(deep)
    assert not r.ok and "too deep" in r.log[0] or len(r.text) < 10 ** 7
