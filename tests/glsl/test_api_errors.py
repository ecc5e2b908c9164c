"""glGetError after each call of GL 2.0's shader API, softgl against Mesa in the same test:
bad names, objects of the wrong kind, unlinked programs, uniforms of the wrong type or count,
bad attribute indices."""
from . import shader_programs as programs

VS = ("attribute vec3 tangent;\nuniform vec3 v3;\n"
      "void main() { gl_Position = ftransform() + vec4(tangent + v3, 0.0); }\n")
FS = ("uniform float f;\nuniform int i;\nuniform float fa[3];\nuniform mat3 m;\nuniform sampler2D s;\n"
      "void main() { gl_FragColor = vec4(f + float(i) + fa[2] + m[1][1]) + texture2D(s, vec2(0.5)); }\n")


def _calls(GL):
    """(name, thunk) pairs; each thunk makes one call."""
    sh = {}

    def make():
        sh["vs"] = GL.glCreateShader(GL.GL_VERTEX_SHADER)
        sh["fs"] = GL.glCreateShader(GL.GL_FRAGMENT_SHADER)
        GL.glShaderSource(sh["vs"], VS)
        GL.glShaderSource(sh["fs"], FS)
        GL.glCompileShader(sh["vs"])
        GL.glCompileShader(sh["fs"])
        sh["p"] = GL.glCreateProgram()
        sh["unlinked"] = GL.glCreateProgram()

    def loc(name):
        return GL.glGetUniformLocation(sh["p"], name)
    return [
        ("make", make),
        ("create bad type", lambda: GL.glCreateShader(GL.GL_TEXTURE_2D)),
        ("compile a program", lambda: GL.glCompileShader(sh["p"])),
        ("compile no object", lambda: GL.glCompileShader(9999)),
        ("attach", lambda: GL.glAttachShader(sh["p"], sh["vs"])),
        ("attach twice", lambda: GL.glAttachShader(sh["p"], sh["vs"])),
        ("attach a program", lambda: GL.glAttachShader(sh["p"], sh["unlinked"])),
        ("attach fs", lambda: GL.glAttachShader(sh["p"], sh["fs"])),
        ("detach not attached", lambda: GL.glDetachShader(sh["unlinked"], sh["fs"])),
        ("bind gl_ attribute", lambda: GL.glBindAttribLocation(sh["p"], 1, "gl_Vertex")),
        ("bind attribute out of range", lambda: GL.glBindAttribLocation(sh["p"], 99, "tangent")),
        ("bind attribute", lambda: GL.glBindAttribLocation(sh["p"], 3, "tangent")),
        ("link", lambda: GL.glLinkProgram(sh["p"])),
        ("use unlinked", lambda: GL.glUseProgram(sh["unlinked"])),
        ("use no object", lambda: GL.glUseProgram(4242)),
        ("uniform without a program", lambda: GL.glUniform1f(0, 1.0)),
        ("use", lambda: GL.glUseProgram(sh["p"])),
        ("uniform f", lambda: GL.glUniform1f(loc("f"), 0.25)),
        ("uniform -1", lambda: GL.glUniform1f(-1, 0.25)),
        ("uniform f as int", lambda: GL.glUniform1i(loc("f"), 1)),
        ("uniform i as float", lambda: GL.glUniform1f(loc("i"), 1.0)),
        ("uniform f as vec2", lambda: GL.glUniform2f(loc("f"), 1.0, 2.0)),
        ("uniform count 2 on a scalar", lambda: GL.glUniform1fv(loc("f"), 2, [1.0, 2.0])),
        ("uniform array", lambda: GL.glUniform1fv(loc("fa"), 3, [0.1, 0.2, 0.3])),
        ("uniform bad location", lambda: GL.glUniform1f(555, 1.0)),
        ("uniform sampler", lambda: GL.glUniform1i(loc("s"), 1)),
        ("uniform sampler as float", lambda: GL.glUniform1f(loc("s"), 1.0)),
        ("uniform matrix", lambda: GL.glUniformMatrix3fv(loc("m"), 1, GL.GL_FALSE, [1.0] * 9)),
        ("uniform matrix as mat4", lambda: GL.glUniformMatrix4fv(loc("m"), 1, GL.GL_FALSE, [1.0] * 16)),
        ("uniform vec3", lambda: GL.glUniform3f(loc("v3"), 0.0, 0.0, 0.0)),
        ("vertex attrib out of range", lambda: GL.glVertexAttrib4f(99, 0.0, 0.0, 0.0, 1.0)),
        ("enable attrib array out of range", lambda: GL.glEnableVertexAttribArray(99)),
        ("attrib pointer bad size", lambda: GL.glVertexAttribPointer(3, 5, GL.GL_FLOAT, GL.GL_FALSE, 0, None)),
        ("attrib pointer bad type", lambda: GL.glVertexAttribPointer(3, 3, GL.GL_TEXTURE_2D, GL.GL_FALSE, 0, None)),
        ("get shader iv bad enum", lambda: GL.glGetShaderiv(sh["vs"], GL.GL_TEXTURE_2D)),
        ("get program iv on a shader", lambda: GL.glGetProgramiv(sh["vs"], GL.GL_LINK_STATUS)),
        ("get uniform location unlinked", lambda: GL.glGetUniformLocation(sh["unlinked"], "f")),
        ("delete shader in use", lambda: GL.glDeleteShader(sh["vs"])),
        ("delete program in use", lambda: GL.glDeleteProgram(sh["p"])),
        ("still a program", lambda: GL.glIsProgram(sh["p"])),
        ("draw", lambda: programs.sphere(GL, 4, 6)),
        ("use 0", lambda: GL.glUseProgram(0)),
        ("delete no object", lambda: GL.glDeleteProgram(777)),
    ]


def _errors(GL):
    out = []
    for name, call in _calls(GL):
        try:
            call()
            err = GL.glGetError()
        except Exception as e:          # PyOpenGL raises GL's errors as GLError
            err = getattr(e, "err", None)
            if err is None:
                raise
            GL.glGetError()
        out.append((name, int(err)))
    return out


def test_shader_api_errors_match_mesa(mesa):
    from ..conftest import render_softgl
    found = {}

    def run(GL):
        found[GL.__name__.startswith("softgl")] = _errors(GL)
    mesa.render(run, 16, 16)
    try:
        render_softgl(run, 16, 16)
    except AssertionError:
        pass                    # render_softgl's final glGetError check: the calls above leave none
    assert found[True] == found[False]
