"""GLSL 1.10 / 1.20 for softgl's programmable pipeline.

From source to the shader seam (:mod:`softgl.core.programmable`):

- :mod:`.preprocessor`: glcpp's directives, macros and messages;
- :mod:`.syntax`: tree-sitter-glsl's tree and Mesa's syntax-error messages;
- :mod:`.types`, :mod:`.compiler`, :mod:`.operators`, :mod:`.constructors`, :mod:`.builtins`:
  type checking and code generation, one walk of the tree, values split into scalar
  components per lane;
- :mod:`.runtime`: the helpers generated code calls (GLSL's arithmetic, texture lookups);
- :mod:`.program`: compiling one shader, linking a program's stages into two cfuncs, cached;
- :mod:`.state`: GL's state as the built-in uniforms.

``softgl.gl.shaders`` is the GL 2.0 API over it.
"""


def link_program(gl, vertex=None, fragment=None):
    """Compile and link a program of GLSL ``vertex`` and ``fragment`` sources (either may be
    None) through the GL module ``gl`` (``softgl.gl``, or PyOpenGL's on Mesa): its name, or a
    RuntimeError with the failing shader's or the program's info log."""
    program = gl.glCreateProgram()
    for source, kind in ((vertex, gl.GL_VERTEX_SHADER), (fragment, gl.GL_FRAGMENT_SHADER)):
        if source is None:
            continue
        shader = gl.glCreateShader(kind)
        gl.glShaderSource(shader, source)
        gl.glCompileShader(shader)
        if not gl.glGetShaderiv(shader, gl.GL_COMPILE_STATUS):
            raise RuntimeError(gl.glGetShaderInfoLog(shader))
        gl.glAttachShader(program, shader)
    gl.glLinkProgram(program)
    if not gl.glGetProgramiv(program, gl.GL_LINK_STATUS):
        raise RuntimeError(gl.glGetProgramInfoLog(program))
    return program
