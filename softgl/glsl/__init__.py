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
