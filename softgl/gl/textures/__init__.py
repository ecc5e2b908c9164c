"""Texture state of the GL facade, one concept a module (GL 2.1 sections 2.12.4, 3.8;
ARB_multitexture, ARB_texture_env_combine, EXT_texture_filter_anisotropic). State only:
sampling lives in :mod:`softgl.core`.

- :mod:`.objects`: names, binding, texture units, priority and residency (section 3.8.12).
- :mod:`.images`: 1D, 2D and cube-map levels: glTexImage, glTexSubImage, glCopyTex*,
  glGetTexImage, glGetTexLevelParameter, mipmap generation (sections 3.8.1-3.8.3).
- :mod:`.volumes`: 3D textures (GL 1.2).
- :mod:`.parameters`: glTexParameter and glGetTexParameter (section 3.8.4).
- :mod:`.texenv`: the texture environment and its combine functions (section 3.8.13).
- :mod:`.texgen`: texture-coordinate generation (section 2.12.4).
- :mod:`.values`: how these calls read a scalar-or-vector argument or a colour, and answer
  a query.
"""
