"""Shaders that don't compile or programs that don't link: the status, and the info log's
first message as Mesa writes it (``0:LINE(COLUMN): error: ...``), from Mesa in the same test;
and a corpus of bad sources, each a log and a clean GL error, never an exception or a hang."""
import random

import pytest

from . import shader_programs as programs

# name -> (stage, source); Mesa's first message is matched in full unless the case gives the
# part softgl writes (Mesa lists a call's candidates and the versions it supports)
CASES = {
    "undeclared": ("fragment", "void main() {\n  gl_FragColor = vec4(x);\n}\n"),
    "type_mismatch": ("fragment", "void main() {\n  vec3 a = vec4(1.0);\n  gl_FragColor = vec4(a, 1.0);\n}\n"),
    "int_to_float_in_110": ("fragment", "void main() {\n  float a = 1;\n  gl_FragColor = vec4(a);\n}\n"),
    "missing_semicolon": ("fragment", "void main() {\n  gl_FragColor = vec4(1.0)\n}\n"),
    "bad_swizzle": ("fragment", "void main() {\n  vec2 a = vec2(1.0);\n  gl_FragColor = vec4(a.xyz, 1.0);\n}\n"),
    "no_matching_function": ("fragment", "void main() {\n  gl_FragColor = vec4(dot(1.0, vec2(1.0)));\n}\n"),
    "assign_to_uniform": ("fragment", "uniform float u;\nvoid main() {\n  u = 1.0;\n  gl_FragColor = vec4(u);\n}\n"),
    "recursion": ("fragment", "float f(float x) { return f(x); }\nvoid main() {\n  gl_FragColor = vec4(f(1.0));\n}\n"),
    "redeclared": ("fragment", "void main() {\n  float a;\n  float a;\n  gl_FragColor = vec4(1.0);\n}\n"),
    "if_not_bool": ("fragment", "void main() {\n  if (1.0) discard;\n  gl_FragColor = vec4(1.0);\n}\n"),
    "wrong_return_type": ("fragment",
                          "float f() { return vec2(1.0); }\nvoid main() {\n  gl_FragColor = vec4(f());\n}\n"),
    "no_return": ("fragment", "float f() { }\nvoid main() {\n  gl_FragColor = vec4(f());\n}\n"),
    "discard_in_vertex": ("vertex", "void main() {\n  discard;\n  gl_Position = vec4(0.0);\n}\n"),
    "attribute_in_fragment": ("fragment", "attribute vec4 a;\nvoid main() {\n  gl_FragColor = a;\n}\n"),
    "const_without_value": ("fragment", "const float c;\nvoid main() {\n  gl_FragColor = vec4(c);\n}\n"),
    "index_out_of_range": ("fragment",
                           "void main() {\n  float a[2];\n  a[3] = 1.0;\n  gl_FragColor = vec4(a[0]);\n}\n"),
    "break_outside_loop": ("fragment", "void main() {\n  break;\n  gl_FragColor = vec4(1.0);\n}\n"),
    "too_few_components": ("fragment", "void main() {\n  gl_FragColor = vec4(1.0, 2.0);\n}\n"),
    "too_many_arguments": ("fragment",
                           "void main() {\n  vec2 a = vec2(1.0, 2.0, 3.0);\n  gl_FragColor = vec4(a, 0., 1.);\n}\n"),
    "reserved_prefix": ("fragment", "float gl_x;\nvoid main() {\n  gl_FragColor = vec4(1.0);\n}\n"),
    "modulo_reserved": ("fragment", "void main() {\n  int a = 5 % 2;\n  gl_FragColor = vec4(1.0);\n}\n"),
    "unsupported_version": ("fragment", "#version 300\nvoid main() {\n  gl_FragColor = vec4(1.0);\n}\n"),
    "empty": ("fragment", ""),
    "tabs_and_spaces": ("fragment", "void main() {\n\t\t  gl_FragColor =   vec4(  y);\n}\n"),
    "frag_color_and_data": ("fragment",
                            "void main() {\n  gl_FragColor = vec4(1.0);\n  gl_FragData[1] = vec4(0.5);\n}\n"),
    "frag_data_out_of_range": ("fragment", "void main() {\n  gl_FragData[gl_MaxDrawBuffers] = vec4(1.0);\n}\n"),
}
PREFIX_ONLY = {"no_matching_function": "; candidates are:", "unsupported_version": " Supported versions are:"}


def _compile_all(GL, cases):
    out = {}
    for name, (stage, src) in cases.items():
        sh = GL.glCreateShader(GL.GL_VERTEX_SHADER if stage == "vertex" else GL.GL_FRAGMENT_SHADER)
        GL.glShaderSource(sh, src)
        GL.glCompileShader(sh)
        log = GL.glGetShaderInfoLog(sh)
        out[name] = (int(GL.glGetShaderiv(sh, GL.GL_COMPILE_STATUS)), log.decode() if isinstance(log, bytes) else log)
    return out


@pytest.fixture(scope="module")
def logs(mesa):
    from ..conftest import render_softgl
    found = {}

    def run(GL):
        found[GL.__name__.startswith("softgl")] = _compile_all(GL, CASES)
    mesa.render(run, 8, 8)
    render_softgl(run, 8, 8)
    return found[False], found[True]


@pytest.mark.parametrize("name", sorted(CASES))
def test_compile_status_and_message_match_mesa(logs, name):
    mesa, softgl = logs[0][name], logs[1][name]
    assert softgl[0] == mesa[0] == 0
    expected = mesa[1].splitlines()[0]
    if name in PREFIX_ONLY:
        expected = expected.split(PREFIX_ONLY[name])[0]
        assert softgl[1].splitlines()[0].startswith(expected)
    else:
        assert softgl[1].splitlines()[0] == expected


LINK_CASES = {
    "no_main": (None, "void f() {}\n"),
    "varying_not_written": ("varying vec3 a;\nvoid main() { gl_Position = ftransform(); }\n",
                            "varying vec3 b;\nvoid main() { gl_FragColor = vec4(b, 1.0); }\n"),
    "uniform_types_differ": ("uniform vec3 u;\nvoid main() { gl_Position = vec4(u, 1.0); }\n",
                             "uniform vec4 u;\nvoid main() { gl_FragColor = u; }\n"),
}


def _link_all(GL):
    out = {}
    for name, (vs, fs) in LINK_CASES.items():
        prog = GL.glCreateProgram()
        for src, kind in ((vs, GL.GL_VERTEX_SHADER), (fs, GL.GL_FRAGMENT_SHADER)):
            if src is not None:
                sh = GL.glCreateShader(kind)
                GL.glShaderSource(sh, src)
                GL.glCompileShader(sh)
                GL.glAttachShader(prog, sh)
        GL.glLinkProgram(prog)
        log = GL.glGetProgramInfoLog(prog)
        try:                                        # a program that did not link: GL_INVALID_OPERATION
            GL.glUseProgram(prog)
            err = GL.glGetError()
        except Exception as e:                      # PyOpenGL raises GL's errors
            err = e.err
        out[name] = (int(GL.glGetProgramiv(prog, GL.GL_LINK_STATUS)), log.decode() if isinstance(log, bytes) else log,
                     int(err))
    return out


def test_link_failures_match_mesa(mesa):
    from ..conftest import render_softgl
    found = {}

    def run(GL):
        found[GL.__name__.startswith("softgl")] = _link_all(GL)
    mesa.render(run, 8, 8)
    found_softgl = {}

    def run_softgl(GL):
        found_softgl.update(_link_all(GL))
        GL.glGetError()
    render_softgl(run_softgl, 8, 8)
    for name in LINK_CASES:
        m, s = found[False][name], found_softgl[name]
        assert s[0] == m[0] == 0, name
        assert s[2] == m[2], name
        assert s[1].strip().splitlines()[0] == m[1].strip().splitlines()[0], name


def _bad_sources(seed=7):
    """A few hundred bad shaders: every good program cut short, tokens swapped, random bytes,
    huge arrays, deep nesting, recursion, endless loops."""
    rnd = random.Random(seed)
    good = [programs.PHONG_FS, programs.TOON_FS, programs.BRICK_FS, programs.COOK_TORRANCE_FS, programs.BLUR_FS]
    out = []
    for src in good:
        for cut in range(7, len(src), max(1, len(src) // 24)):
            out.append(src[:cut])
        tokens = src.split()
        for _ in range(12):
            t = list(tokens)
            i, j = rnd.randrange(len(t)), rnd.randrange(len(t))
            t[i], t[j] = t[j], t[i]
            out.append(" ".join(t))
    for _ in range(40):
        out.append(bytes(rnd.randrange(256) for _ in range(rnd.randrange(1, 300))).decode("latin-1"))
    out += [
        "void main() { float a[100000000]; gl_FragColor = vec4(a[0]); }",
        "uniform float u[100000000];\nvoid main() { gl_FragColor = vec4(u[0]); }",
        "void main() { gl_FragColor = vec4(" + "(" * 3000 + "1.0" + ")" * 3000 + "); }",
        "void main() { float x = 1.0;" + "x = x + 1.0;" * 200 + "gl_FragColor = vec4(x); }",
        "float f(float x); float g(float x) { return f(x); } float f(float x) { return g(x); }\n"
        "void main() { gl_FragColor = vec4(f(1.0)); }",
        "void main() { while (true) { } gl_FragColor = vec4(1.0); }",
        "void main() { for (;;) { } }",
        "void main() { int i = 0; while (i >= 0) { i++; } gl_FragColor = vec4(1.0); }",
        "void main() { gl_FragColor = vec4(1.0) / 0.0 + vec4(sqrt(-1.0)) + vec4(log(0.0)); }",
        "void main() { int a = 1 / 0; gl_FragColor = vec4(float(a)); }",
        "#define A A A\nvoid main() { A; }",
        "#if\nvoid main() {}",
        "\x00\x01\x02",
        "void main() { gl_FragColor = texture2D(s, vec2(0.0)); }",
        "struct S { S s; }; void main() {}",
        "void main() { vec4 v; v.xx = vec2(1.0); gl_FragColor = v; }",
        "void main() { gl_FragColor.xyzw.x = 1.0; }",
        "void main() { mat4 m; m[4] = vec4(1.0); gl_FragColor = m[0]; }",
        "void main() { float a[2]; a = 1.0; }",
        "void f(out float x) {} void main() { f(1.0); }",
    ]
    return out


def test_bad_sources_give_a_log_and_never_an_exception():
    """Each bad source compiles or fails with a log; those that compile link and draw (an
    endless loop stops at the loop limit); no GL call raises, and glGetError is clean or GL's."""
    from softgl import gl
    gl.create_context(16, 16)
    failures = 0
    for src in _bad_sources():
        sh = gl.glCreateShader(gl.GL_FRAGMENT_SHADER)
        gl.glShaderSource(sh, src)
        gl.glCompileShader(sh)
        if not gl.glGetShaderiv(sh, gl.GL_COMPILE_STATUS):
            failures += 1
            log = gl.glGetShaderInfoLog(sh).decode()
            assert log.startswith("0:") and " error: " in log, (src[:80], log)
            continue
        prog = gl.glCreateProgram()
        gl.glAttachShader(prog, sh)
        gl.glLinkProgram(prog)
        if gl.glGetProgramiv(prog, gl.GL_LINK_STATUS):
            gl.glUseProgram(prog)
            gl.glBegin(gl.GL_TRIANGLES)
            for v in ((-1, -1), (1, -1), (0, 1)):
                gl.glVertex2f(*v)
            gl.glEnd()
            gl.glFinish()
            gl.glUseProgram(0)
        else:
            assert gl.glGetProgramInfoLog(prog)
        assert gl.glGetError() in (gl.GL_NO_ERROR, gl.GL_INVALID_OPERATION)
    assert failures > 200
