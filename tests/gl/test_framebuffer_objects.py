"""Framebuffer objects (softgl.gl.framebuffer_objects) against Mesa's llvmpipe in the same
test: drawing into textures and renderbuffers, reading them back, completeness and errors."""
import numpy as np
import pytest

from ..conftest import render_softgl
from .programs import answers_on_both

W, H = 96, 72


def _both(mesa, answers):
    """``(Mesa's, softgl's)`` results of ``answers(gl)``, each run in a new 8x8 context."""
    return answers_on_both(mesa, answers, 8, 8)


def _error_of(gl, function, *args):
    """``(result, the GL error)`` of a call: glGetError after it, or the code of PyOpenGL's GLError."""
    from OpenGL import error
    try:
        result = function(*args)
        return result, int(gl.glGetError())
    except error.GLError as e:
        return None, int(e.err)


def _recorder(gl, out):
    """``call(name, *args)``: calls ``gl.name``, appends (name, its GL error) to ``out``."""
    def call(name, *args):
        value, err = _error_of(gl, getattr(gl, name), *args)
        out.append((name, err))
        return value
    return call


def _assert_same(theirs, mine):
    assert [(a, b) for a, b in zip(mine, theirs) if a != b] == [] and len(mine) == len(theirs)


def _scene(gl, size):
    """Two intersecting smooth-shaded triangles, depth tested, in a ``size`` square viewport."""
    gl.glViewport(0, 0, size, size)
    gl.glClearColor(0.2, 0.3, 0.5, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-1, 1, -1, 1, 1, 10)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0, 0, -3)
    gl.glRotatef(30, 1, 1, 0)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1, 0, 0)
    gl.glVertex3f(-1, -1, 0.5)
    gl.glColor3f(0, 1, 0)
    gl.glVertex3f(1, -1, -0.5)
    gl.glColor3f(0, 0, 1)
    gl.glVertex3f(0, 1, 0)
    gl.glColor4f(1, 1, 0, 0.5)
    gl.glVertex3f(-1, 0.8, -0.5)
    gl.glVertex3f(1, 0.8, 0.5)
    gl.glVertex3f(0, -1, 0)
    gl.glEnd()
    gl.glDisable(gl.GL_DEPTH_TEST)


def _window_pixels_replace(gl):
    """A W x H glOrtho in pixels, 2D texturing on under GL_REPLACE."""
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, W, 0, H, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)


def _window_quads(gl, quads):
    """Back in the window: clear, and draw the bound 2D texture (REPLACE) on each
    ``(x0, y0, x1, y1)`` rectangle of a W x H glOrtho."""
    gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, 0)
    gl.glViewport(0, 0, W, H)
    gl.glClearColor(0, 0, 0, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    _window_pixels_replace(gl)
    for x0, y0, x1, y1 in quads:
        gl.glBegin(gl.GL_QUADS)
        for (x, y), (s, t) in zip(((x0, y0), (x1, y0), (x1, y1), (x0, y1)), ((0, 0), (1, 0), (1, 1), (0, 1))):
            gl.glTexCoord2f(s, t)
            gl.glVertex2f(x, y)
        gl.glEnd()
    gl.glDisable(gl.GL_TEXTURE_2D)


def _texture(gl, size, internal=None, min_filter=None):
    tex = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, internal or gl.GL_RGBA, size, size, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, None)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, min_filter or gl.GL_LINEAR)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_LINEAR)
    return tex


def _depth_renderbuffer(gl, size, internal=None):
    rb = gl.glGenRenderbuffers(1)
    gl.glBindRenderbuffer(gl.GL_RENDERBUFFER, rb)
    gl.glRenderbufferStorage(gl.GL_RENDERBUFFER, internal or gl.GL_DEPTH_COMPONENT24, size, size)
    return rb


def _object_with(gl, texture=None, color_renderbuffer=None, depth=None):
    """A new framebuffer object, bound, with a 2D texture or a renderbuffer at colour
    attachment 0 and a depth renderbuffer, as given."""
    fbo = gl.glGenFramebuffers(1)
    gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, fbo)
    if texture is not None:
        gl.glFramebufferTexture2D(gl.GL_FRAMEBUFFER, gl.GL_COLOR_ATTACHMENT0, gl.GL_TEXTURE_2D, texture, 0)
    if color_renderbuffer is not None:
        gl.glFramebufferRenderbuffer(gl.GL_FRAMEBUFFER, gl.GL_COLOR_ATTACHMENT0, gl.GL_RENDERBUFFER,
                                     color_renderbuffer)
    if depth is not None:
        gl.glFramebufferRenderbuffer(gl.GL_FRAMEBUFFER, gl.GL_DEPTH_ATTACHMENT, gl.GL_RENDERBUFFER, depth)
    return fbo


def _texture_object(gl, internal=None, size=8):
    """A ``size`` square texture at colour attachment 0 of a new bound object, and the
    viewport on it: ``(texture, object)``."""
    tex = _texture(gl, size, internal=internal)
    fbo = _object_with(gl, texture=tex)
    gl.glViewport(0, 0, size, size)
    return tex, fbo


def render_to_texture(gl):
    """The scene into a 64x64 texture with a depth renderbuffer, then the texture on two
    quads (magnified and minified)."""
    tex = _texture(gl, 64)
    rb = _depth_renderbuffer(gl, 64)
    _object_with(gl, texture=tex, depth=rb)
    assert gl.glCheckFramebufferStatus(gl.GL_FRAMEBUFFER) == gl.GL_FRAMEBUFFER_COMPLETE
    _scene(gl, 64)
    _window_quads(gl, [(4, 4, 60, 60), (64, 40, 92, 68)])


def test_render_to_texture_matches_mesa(compare):
    # (the window's linear magnification rounds some texels 1/255 off llvmpipe's)
    compare(render_to_texture, W, H, tol=1, min_share=1.0)


def mirrored_state(gl):
    """What depends on which way up the rows run, drawn into a 64x48 texture: a scissor box
    off the middle, back faces culled under glFrontFace(GL_CW), two-sided lighting, the
    polygon stipple, wide points and lines, and point sprites with an upper-left origin."""
    tex = _texture(gl, 64)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 64, 48, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, None)
    _object_with(gl, texture=tex)
    gl.glViewport(3, 5, 58, 41)
    gl.glClearColor(0.1, 0.1, 0.1, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-1, 1, -1, 1, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glScissor(6, 9, 50, 30)
    gl.glEnable(gl.GL_CULL_FACE)
    gl.glFrontFace(gl.GL_CW)
    gl.glBegin(gl.GL_TRIANGLES)                       # clockwise: front, drawn
    gl.glColor3f(0.9, 0.2, 0.2)
    gl.glVertex2f(-0.9, -0.9)
    gl.glVertex2f(-0.6, 0.9)
    gl.glVertex2f(-0.1, -0.7)
    gl.glColor3f(0.2, 0.9, 0.2)                       # counter-clockwise: back, culled
    gl.glVertex2f(-0.9, 0.9)
    gl.glVertex2f(-0.9, 0.5)
    gl.glVertex2f(-0.5, 0.9)
    gl.glEnd()
    gl.glDisable(gl.GL_CULL_FACE)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, gl.GL_TRUE)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.9, 0.7, 0.1, 1))
    gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, (0.1, 0.4, 0.9, 1))
    gl.glNormal3f(0, 0, 1)
    gl.glBegin(gl.GL_TRIANGLES)
    for x, y in ((0.0, -0.9), (0.0, 0.2), (0.4, -0.9), (0.45, 0.9), (0.05, 0.3), (0.45, 0.3)):
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glDisable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_POLYGON_STIPPLE)
    gl.glPolygonStipple(bytes((0xF0, 0x0F, 0x33, 0xCC) * 8 + (0x81, 0x42, 0x24, 0x18) * 24))
    gl.glColor3f(0.3, 0.8, 0.9)
    gl.glRectf(0.5, -0.9, 0.95, 0.9)
    gl.glDisable(gl.GL_POLYGON_STIPPLE)
    gl.glPointSize(5)
    gl.glLineWidth(3)
    gl.glBegin(gl.GL_POINTS)
    gl.glColor3f(1, 1, 1)
    gl.glVertex2f(-0.3, 0.6)
    gl.glVertex2f(0.7, 0.55)
    gl.glEnd()
    gl.glBegin(gl.GL_LINES)
    gl.glColor3f(1, 0.5, 0)
    gl.glVertex2f(-0.95, 0.0)
    gl.glVertex2f(0.9, 0.7)
    gl.glEnd()
    _texture(gl, 4, min_filter=gl.GL_NEAREST)        # the sprite, bound
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                    bytes((255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 0, 255)))
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glEnable(gl.GL_POINT_SPRITE)
    gl.glTexEnvi(gl.GL_POINT_SPRITE, gl.GL_COORD_REPLACE, gl.GL_TRUE)
    gl.glPointSize(12)
    gl.glBegin(gl.GL_POINTS)
    gl.glVertex2f(-0.2, -0.2)
    gl.glEnd()
    gl.glDisable(gl.GL_POINT_SPRITE)
    gl.glDisable(gl.GL_TEXTURE_2D)
    gl.glDisable(gl.GL_SCISSOR_TEST)
    gl.glPointSize(1)
    gl.glLineWidth(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    _window_quads(gl, [(0, 0, 64, 48)])


def test_what_depends_on_row_order_matches_mesa_exactly(compare):
    compare(mirrored_state, W, H, tol=0, min_share=1.0)


def _ext(gl):
    """EXT_framebuffer_object's names: PyOpenGL's OpenGL.GL.EXT.framebuffer_object module,
    softgl.gl itself."""
    if gl.__name__.startswith("OpenGL"):
        from OpenGL.GL.EXT import framebuffer_object
        return framebuffer_object
    return gl


def render_to_texture_ext_names(gl):
    """The same through EXT_framebuffer_object's names, with mipmaps generated from the
    drawn level and a minifying trilinear quad."""
    tex = _texture(gl, 64, min_filter=gl.GL_LINEAR_MIPMAP_LINEAR)
    x = _ext(gl)
    rb = x.glGenRenderbuffersEXT(1)
    x.glBindRenderbufferEXT(x.GL_RENDERBUFFER_EXT, rb)
    x.glRenderbufferStorageEXT(x.GL_RENDERBUFFER_EXT, gl.GL_DEPTH_COMPONENT, 64, 64)
    fbo = x.glGenFramebuffersEXT(1)
    x.glBindFramebufferEXT(x.GL_FRAMEBUFFER_EXT, fbo)
    x.glFramebufferTexture2DEXT(x.GL_FRAMEBUFFER_EXT, x.GL_COLOR_ATTACHMENT0_EXT, gl.GL_TEXTURE_2D, tex, 0)
    x.glFramebufferRenderbufferEXT(x.GL_FRAMEBUFFER_EXT, x.GL_DEPTH_ATTACHMENT_EXT, x.GL_RENDERBUFFER_EXT, rb)
    _scene(gl, 64)
    x.glBindFramebufferEXT(x.GL_FRAMEBUFFER_EXT, 0)
    gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
    x.glGenerateMipmapEXT(gl.GL_TEXTURE_2D)
    _window_quads(gl, [(2, 2, 66, 66), (70, 4, 86, 20), (70, 30, 78, 38)])


def test_ext_names_and_generated_mipmaps_match_mesa(compare):
    compare(render_to_texture_ext_names, W, H)


def rgb_texture_and_blending(gl):
    """An RGB texture drawn into with blending on: its alpha is 1 for blending and sampling
    alike (an RGB image has no alpha to write)."""
    tex = _texture(gl, 32, internal=gl.GL_RGB)
    _object_with(gl, texture=tex)
    gl.glViewport(0, 0, 32, 32)
    gl.glClearColor(0.6, 0.2, 0.1, 0.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_DST_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor4f(0.1, 0.9, 0.4, 0.3)
    gl.glVertex2f(-0.9, -0.9)
    gl.glVertex2f(0.9, -0.6)
    gl.glVertex2f(0.0, 0.9)
    gl.glEnd()
    gl.glDisable(gl.GL_BLEND)
    _window_quads(gl, [(4, 4, 68, 68)])
    # the texture's alpha, sampled under MODULATE against a half-transparent colour, blended
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    gl.glColor4f(1, 1, 1, 0.5)
    gl.glBegin(gl.GL_QUADS)
    for (x, y), (s, t) in zip(((70, 10), (94, 10), (94, 60), (70, 60)), ((0, 0), (1, 0), (1, 1), (0, 1))):
        gl.glTexCoord2f(s, t)
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glDisable(gl.GL_BLEND)
    gl.glDisable(gl.GL_TEXTURE_2D)


def test_rgb_texture_keeps_alpha_one_as_mesa(compare):
    compare(rgb_texture_and_blending, W, H)


def renderbuffers_and_read_binding(gl):
    """A colour renderbuffer drawn into without a depth buffer (the depth test is then off),
    read back with glReadPixels through GL_READ_FRAMEBUFFER while the window is drawn into,
    and copied to a texture with glCopyTexSubImage2D."""
    color = gl.glGenRenderbuffers(1)
    gl.glBindRenderbuffer(gl.GL_RENDERBUFFER, color)
    gl.glRenderbufferStorage(gl.GL_RENDERBUFFER, gl.GL_RGBA8, 40, 40)
    _object_with(gl, color_renderbuffer=color)
    gl.glDepthFunc(gl.GL_NEVER)      # no depth buffer: as if the test were off
    _scene(gl, 40)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1, 1, 1)
    gl.glVertex2f(-1, -1)
    gl.glVertex2f(-0.5, -1)
    gl.glVertex2f(-1, -0.5)
    gl.glEnd()
    gl.glDisable(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(gl.GL_LESS)
    gl.glBindFramebuffer(gl.GL_DRAW_FRAMEBUFFER, 0)
    gl.glViewport(0, 0, W, H)
    gl.glClearColor(0, 0, 0, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    pixels = gl.glReadPixels(0, 0, 40, 40, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)   # from the object
    gl.glWindowPos2i(2, 2)
    gl.glDrawPixels(40, 40, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, pixels)
    _texture(gl, 32)                                                   # bound: the copy goes here
    gl.glCopyTexSubImage2D(gl.GL_TEXTURE_2D, 0, 0, 0, 4, 4, 32, 32)         # from the object too
    gl.glBindFramebuffer(gl.GL_READ_FRAMEBUFFER, 0)
    _window_pixels_replace(gl)
    gl.glBegin(gl.GL_QUADS)
    for (x, y), (s, t) in zip(((50, 10), (90, 10), (90, 50), (50, 50)), ((0, 0), (1, 0), (1, 1), (0, 1))):
        gl.glTexCoord2f(s, t)
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glDisable(gl.GL_TEXTURE_2D)


def test_renderbuffer_and_read_binding_match_mesa(compare):
    compare(renderbuffers_and_read_binding, W, H)


def depth_values(gl):
    """Depths drawn into a depth renderbuffer with no colour drawn (glDrawBuffer(GL_NONE)),
    read back as floats."""
    rb = _depth_renderbuffer(gl, 32)
    _object_with(gl, depth=rb)
    gl.glDrawBuffer(gl.GL_NONE)
    gl.glReadBuffer(gl.GL_NONE)
    _scene(gl, 32)
    depths = np.asarray(gl.glReadPixels(0, 0, 32, 32, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT), np.float64)
    gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, 0)
    return depths


def test_depth_only_framebuffer_depths_match_mesa(mesa):
    theirs, mine = _both(mesa, depth_values)
    assert (mine < 1).sum() > 50                    # the triangles are there
    assert np.array_equal(mine, theirs)             # drawn as llvmpipe draws an object: bottom row first


def _answers(gl):
    """Per API case: the error it sets and what it answers, PyOpenGL's GLError caught."""
    out = []
    call = _recorder(gl, out)

    def status():
        out.append(("status", hex(int(gl.glCheckFramebufferStatus(gl.GL_FRAMEBUFFER)))))

    fbo = call("glGenFramebuffers", 1)
    out.append(("is before bind", bool(gl.glIsFramebuffer(fbo))))
    call("glBindFramebuffer", gl.GL_FRAMEBUFFER, fbo)
    out.append(("is after bind", bool(gl.glIsFramebuffer(fbo))))
    status()
    tex = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
    for fmt in (gl.GL_RGBA, gl.GL_RGB, gl.GL_RGBA8):
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, fmt, 16, 16, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, None)
        call("glFramebufferTexture2D", gl.GL_FRAMEBUFFER, gl.GL_COLOR_ATTACHMENT0, gl.GL_TEXTURE_2D, tex, 0)
        status()
    rb = call("glGenRenderbuffers", 1)
    call("glBindRenderbuffer", gl.GL_RENDERBUFFER, rb)
    for fmt in (gl.GL_DEPTH_COMPONENT, gl.GL_DEPTH_COMPONENT24, gl.GL_DEPTH24_STENCIL8, gl.GL_RGBA):
        call("glRenderbufferStorage", gl.GL_RENDERBUFFER, fmt, 16, 16)
        call("glFramebufferRenderbuffer", gl.GL_FRAMEBUFFER, gl.GL_DEPTH_ATTACHMENT, gl.GL_RENDERBUFFER, rb)
        status()
        out.append(("rb size", int(gl.glGetRenderbufferParameteriv(gl.GL_RENDERBUFFER, gl.GL_RENDERBUFFER_WIDTH))))
    call("glRenderbufferStorage", gl.GL_RENDERBUFFER, gl.GL_DEPTH_COMPONENT24, 16, 16)
    call("glFramebufferTexture2D", gl.GL_FRAMEBUFFER, gl.GL_COLOR_ATTACHMENT0, gl.GL_TEXTURE_2D, 0, 0)
    status()                                                          # depth alone is complete
    call("glFramebufferTexture2D", gl.GL_FRAMEBUFFER, gl.GL_COLOR_ATTACHMENT0, gl.GL_TEXTURE_2D, 12345, 0)
    call("glFramebufferTexture2D", gl.GL_FRAMEBUFFER, gl.GL_COLOR_ATTACHMENT0 + 9, gl.GL_TEXTURE_2D, tex, 0)
    call("glFramebufferTexture2D", gl.GL_FRAMEBUFFER, gl.GL_COLOR_ATTACHMENT0, gl.GL_TEXTURE_2D, tex, 1)
    status()                                                          # level 1 has no image
    call("glFramebufferTexture2D", gl.GL_FRAMEBUFFER, gl.GL_COLOR_ATTACHMENT0, gl.GL_TEXTURE_2D, tex, 0)
    status()
    out.append(("attachment type", int(gl.glGetFramebufferAttachmentParameteriv(
        gl.GL_FRAMEBUFFER, gl.GL_DEPTH_ATTACHMENT, gl.GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE))))
    out.append(("attachment name", int(gl.glGetFramebufferAttachmentParameteriv(
        gl.GL_FRAMEBUFFER, gl.GL_COLOR_ATTACHMENT0, gl.GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME))))
    call("glBindFramebuffer", gl.GL_FRAMEBUFFER, 0)
    call("glBindFramebuffer", gl.GL_FRAMEBUFFER, 777)               # an unused name makes an object
    out.append(("is 777", bool(gl.glIsFramebuffer(777))))
    call("glBindFramebuffer", gl.GL_TEXTURE_2D, 0)
    call("glClear", gl.GL_COLOR_BUFFER_BIT)                          # 777 has no attachment
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex2f(0, 0)
    gl.glVertex2f(1, 0)
    gl.glVertex2f(0, 1)
    call("glEnd")
    call("glReadPixels", 0, 0, 1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    call("glDrawBuffer", gl.GL_BACK)
    call("glDrawBuffer", gl.GL_COLOR_ATTACHMENT0 + 1)
    out.append(("draw buffer", hex(int(gl.glGetIntegerv(gl.GL_DRAW_BUFFER)))))
    out.append(("bindings", int(gl.glGetIntegerv(gl.GL_FRAMEBUFFER_BINDING)),
                int(gl.glGetIntegerv(gl.GL_READ_FRAMEBUFFER_BINDING)),
                int(gl.glGetIntegerv(gl.GL_RENDERBUFFER_BINDING))))
    out.append(("limits", int(gl.glGetIntegerv(gl.GL_MAX_COLOR_ATTACHMENTS)),
                int(gl.glGetIntegerv(gl.GL_MAX_RENDERBUFFER_SIZE))))
    call("glDeleteFramebuffers", 1, [777])
    out.append(("binding after delete", int(gl.glGetIntegerv(gl.GL_FRAMEBUFFER_BINDING))))
    out.append(("draw buffer after delete", hex(int(gl.glGetIntegerv(gl.GL_DRAW_BUFFER)))))
    status()
    call("glCheckFramebufferStatus", gl.GL_TEXTURE_2D)
    call("glRenderbufferStorage", gl.GL_RENDERBUFFER, gl.GL_DEPTH_COMPONENT, -1, 4)
    call("glRenderbufferStorage", gl.GL_RENDERBUFFER, gl.GL_DEPTH_COMPONENT, 100000, 4)
    call("glRenderbufferStorage", gl.GL_RENDERBUFFER, gl.GL_TEXTURE_2D, 4, 4)
    call("glBindRenderbuffer", gl.GL_RENDERBUFFER, 0)
    call("glRenderbufferStorage", gl.GL_RENDERBUFFER, gl.GL_DEPTH_COMPONENT, 4, 4)
    call("glFramebufferTexture2D", gl.GL_FRAMEBUFFER, gl.GL_COLOR_ATTACHMENT0, gl.GL_TEXTURE_2D, tex, 0)
    call("glGenerateMipmap", gl.GL_TEXTURE_2D)
    call("glGenerateMipmap", gl.GL_RGBA)
    return out


def test_api_answers_and_errors_match_mesa(mesa):
    _assert_same(*_both(mesa, _answers))


def test_restrictions_are_reported_unsupported():
    """What softgl does not draw into, and Mesa does: GL_FRAMEBUFFER_UNSUPPORTED, which GL
    allows, and drawing then sets GL_INVALID_FRAMEBUFFER_OPERATION."""
    from softgl import gl
    gl.create_context(8, 8)
    tex = _texture(gl, 16, internal=gl.GL_LUMINANCE)
    _object_with(gl, texture=tex)
    assert gl.glCheckFramebufferStatus(gl.GL_FRAMEBUFFER) == gl.GL_FRAMEBUFFER_UNSUPPORTED
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    assert gl.glGetError() == gl.GL_INVALID_FRAMEBUFFER_OPERATION
    rgba = _texture(gl, 16)
    gl.glFramebufferTexture2D(gl.GL_FRAMEBUFFER, gl.GL_COLOR_ATTACHMENT0, gl.GL_TEXTURE_2D, rgba, 0)
    _depth_renderbuffer(gl, 32)
    gl.glFramebufferRenderbuffer(gl.GL_FRAMEBUFFER, gl.GL_DEPTH_ATTACHMENT, gl.GL_RENDERBUFFER,
                                 gl.glGetIntegerv(gl.GL_RENDERBUFFER_BINDING))
    assert gl.glCheckFramebufferStatus(gl.GL_FRAMEBUFFER) == gl.GL_FRAMEBUFFER_UNSUPPORTED   # 16 and 32
    gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, 0)
    assert gl.glGetError() == gl.GL_NO_ERROR


def test_the_window_is_kept_while_an_object_is_bound():
    """read_image shows the window whatever is bound, and the window's pixels come back
    when the object is unbound; a texture drawn into has the drawn texels."""
    from softgl import gl
    gl.create_context(16, 16)
    gl.glClearColor(0, 1, 0, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    tex = _texture(gl, 8)
    fbo = _object_with(gl, texture=tex)
    gl.glClearColor(1, 0, 0, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    assert (gl.read_image()[..., :3] == (0, 255, 0)).all()
    gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, 0)
    assert (render_readback(gl, 16) == (0, 255, 0, 255)).all()
    gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
    texels = np.frombuffer(gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE), np.uint8)
    assert (texels.reshape(-1, 4) == (255, 0, 0, 255)).all()
    gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, fbo)
    gl.glDeleteTextures([tex])                                         # bound: its image is detached
    assert gl.glCheckFramebufferStatus(gl.GL_FRAMEBUFFER) == gl.GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT
    gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, 0)
    assert gl.glGetError() == gl.GL_NO_ERROR


def render_readback(gl, size):
    return np.frombuffer(gl.glReadPixels(0, 0, size, size, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE), np.uint8).reshape(-1, 4)


@pytest.mark.parametrize("draw", [render_to_texture, rgb_texture_and_blending])
def test_framebuffer_programs_draw_without_errors(draw):
    img = render_softgl(draw, W, H)
    assert len(np.unique(img.reshape(-1, 4), axis=0)) > 10


def blits(gl):
    """The scene drawn into a 48x48 renderbuffer, blitted to the window 1:1, scaled up 1.5x
    and 2x (nearest), mirrored, and scaled down by 2 and by 3 (linear), with the scissor on
    for one."""
    color = gl.glGenRenderbuffers(1)
    gl.glBindRenderbuffer(gl.GL_RENDERBUFFER, color)
    gl.glRenderbufferStorage(gl.GL_RENDERBUFFER, gl.GL_RGBA8, 48, 48)
    depth = _depth_renderbuffer(gl, 48)
    _object_with(gl, color_renderbuffer=color, depth=depth)
    _scene(gl, 48)
    gl.glBindFramebuffer(gl.GL_DRAW_FRAMEBUFFER, 0)
    gl.glClearColor(0, 0, 0, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    blit = gl.glBlitFramebuffer
    blit(0, 0, 48, 48, 0, 0, 48, 48, gl.GL_COLOR_BUFFER_BIT, gl.GL_NEAREST)
    blit(8, 8, 32, 32, 48, 0, 84, 36, gl.GL_COLOR_BUFFER_BIT, gl.GL_NEAREST)
    blit(0, 0, 48, 48, 95, 71, 47, 23, gl.GL_COLOR_BUFFER_BIT, gl.GL_NEAREST)
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glScissor(0, 48, 20, 20)
    blit(0, 0, 48, 48, 0, 48, 24, 72, gl.GL_COLOR_BUFFER_BIT, gl.GL_LINEAR)
    gl.glDisable(gl.GL_SCISSOR_TEST)
    blit(0, 0, 48, 48, 24, 56, 40, 72, gl.GL_COLOR_BUFFER_BIT, gl.GL_LINEAR)
    gl.glBindFramebuffer(gl.GL_READ_FRAMEBUFFER, 0)


def test_blits_match_mesa(compare):
    compare(blits, W, H)


def _blit_errors(gl):
    out = []
    fbo = gl.glGenFramebuffers(1)
    for args in ((0x10, gl.GL_NEAREST), (gl.GL_COLOR_BUFFER_BIT, gl.GL_RGBA),
                 (gl.GL_DEPTH_BUFFER_BIT, gl.GL_LINEAR), (gl.GL_COLOR_BUFFER_BIT, gl.GL_LINEAR)):
        out.append(_error_of(gl, gl.glBlitFramebuffer, 0, 0, 4, 4, 0, 0, 8, 8, *args)[1])
    gl.glBindFramebuffer(gl.GL_READ_FRAMEBUFFER, fbo)                 # incomplete: nothing attached
    out.append(_error_of(gl, gl.glBlitFramebuffer, 0, 0, 4, 4, 0, 0, 8, 8, gl.GL_COLOR_BUFFER_BIT,
                         gl.GL_NEAREST)[1])
    gl.glBindFramebuffer(gl.GL_READ_FRAMEBUFFER, 0)
    return out


def test_blit_errors_match_mesa(mesa):
    _assert_same(*_both(mesa, _blit_errors))


def dynamic_cube_map(gl):
    """An environment map drawn into each face of a cube map (one framebuffer object, its
    colour attachment moved from face to face), then a reflective quad sampling it."""
    cube = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_CUBE_MAP, cube)
    for face in range(6):
        gl.glTexImage2D(gl.GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, gl.GL_RGBA, 16, 16, 0, gl.GL_RGBA,
                        gl.GL_UNSIGNED_BYTE, None)
    for pname in (gl.GL_TEXTURE_MIN_FILTER, gl.GL_TEXTURE_MAG_FILTER):
        gl.glTexParameteri(gl.GL_TEXTURE_CUBE_MAP, pname, gl.GL_NEAREST)
    fbo = gl.glGenFramebuffers(1)
    gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, fbo)
    gl.glViewport(0, 0, 16, 16)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    for face in range(6):
        gl.glFramebufferTexture2D(gl.GL_FRAMEBUFFER, gl.GL_COLOR_ATTACHMENT0, gl.GL_TEXTURE_CUBE_MAP_POSITIVE_X + face,
                                  cube, 0)
        gl.glClearColor(0.15 * face, 1 - 0.15 * face, 0.5, 1)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glBegin(gl.GL_TRIANGLES)                 # a mark in each face's lower left
        gl.glColor3f(1, 1, 0.2 * face)
        gl.glVertex2f(-1, -1)
        gl.glVertex2f(0.2, -1)
        gl.glVertex2f(-1, 0.3)
        gl.glEnd()
    gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, 0)
    gl.glViewport(0, 0, W, H)
    gl.glClearColor(0, 0, 0, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glFrustum(-0.8, 0.8, -0.6, 0.6, 1, 10)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glTranslatef(0, 0, -2.2)
    gl.glRotatef(35, 1, 0.6, 0)
    gl.glEnable(gl.GL_TEXTURE_CUBE_MAP)
    for coord in (gl.GL_S, gl.GL_T, gl.GL_R):
        gl.glTexGeni(coord, gl.GL_TEXTURE_GEN_MODE, gl.GL_REFLECTION_MAP)
    for gen in (gl.GL_TEXTURE_GEN_S, gl.GL_TEXTURE_GEN_T, gl.GL_TEXTURE_GEN_R):
        gl.glEnable(gen)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        gl.glNormal3f(0.4 * x, 0.4 * y, 1)
        gl.glVertex3f(x, y, 0)
    gl.glEnd()
    for gen in (gl.GL_TEXTURE_GEN_S, gl.GL_TEXTURE_GEN_T, gl.GL_TEXTURE_GEN_R):
        gl.glDisable(gen)
    gl.glDisable(gl.GL_TEXTURE_CUBE_MAP)


def test_dynamic_cube_map_matches_mesa(compare):
    compare(dynamic_cube_map, W, H)


def _pixel_calls_into_incomplete(gl):
    """glDrawPixels, glBitmap, glCopyPixels and glBlitFramebuffer with an incomplete object
    bound: the error each sets, and the raster position after glBitmap."""
    out = []
    fbo = gl.glGenFramebuffers(1)
    gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, fbo)
    gl.glWindowPos2i(1, 1)
    for name, args in (("glDrawPixels", (1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(4))),
                       ("glBitmap", (8, 1, 0, 0, 3, 2, bytes(4))),
                       ("glCopyPixels", (0, 0, 1, 1, gl.GL_COLOR)),
                       ("glCopyPixels", (0, 0, 1, 1, gl.GL_DEPTH))):
        out.append((name, _error_of(gl, getattr(gl, name), *args)[1]))
    out.append(("raster position", [float(v) for v in gl.glGetFloatv(gl.GL_CURRENT_RASTER_POSITION)][:2]))
    gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, 0)
    return out


def test_pixel_calls_into_an_incomplete_object_match_mesa(mesa):
    _assert_same(*_both(mesa, _pixel_calls_into_incomplete))


def pixels_into_an_object(gl):
    """glDrawPixels (zoomed too), glBitmap and glCopyPixels drawn into a texture, then shown."""
    tex = _texture(gl, 48)
    _object_with(gl, texture=tex)
    gl.glClearColor(0.1, 0.1, 0.3, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    ramp = np.zeros((6, 9, 4), np.uint8)
    ramp[..., 0] = np.arange(9) * 28
    ramp[..., 1] = (np.arange(6) * 40)[:, None]
    ramp[..., 3] = 255
    gl.glWindowPos2i(2, 3)
    gl.glDrawPixels(9, 6, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, ramp.tobytes())
    gl.glPixelZoom(1.5, -2.0)
    gl.glWindowPos2i(20, 40)
    gl.glDrawPixels(9, 6, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, ramp.tobytes())
    gl.glPixelZoom(1, 1)
    gl.glColor3f(1, 1, 0)
    gl.glWindowPos2i(5, 30)
    gl.glBitmap(8, 3, 0, 0, 10, 1, bytes((0xA5, 0, 0, 0, 0xFF, 0, 0, 0, 0x3C, 0, 0, 0)))
    gl.glBitmap(8, 3, 0, 0, 10, 1, bytes((0xA5, 0, 0, 0, 0xFF, 0, 0, 0, 0x3C, 0, 0, 0)))
    gl.glWindowPos2i(30, 2)
    gl.glCopyPixels(2, 3, 9, 6, gl.GL_COLOR)
    _window_quads(gl, [(0, 0, 48, 48)])


def test_pixel_rectangles_into_an_object_match_mesa(compare):
    compare(pixels_into_an_object, W, H)


def _shadow_scene(gl):
    """A floor and a box above it, world coordinates."""
    gl.glBegin(gl.GL_QUADS)
    gl.glColor3f(0.8, 0.8, 0.8)
    for x, z in ((-2, -2), (2, -2), (2, 2), (-2, 2)):
        gl.glVertex3f(x, 0, z)
    gl.glColor3f(0.9, 0.4, 0.2)
    for y in (0.8, 1.2):                                   # the box's top and bottom
        for x, z in ((-0.5, -0.5), (-0.5, 0.5), (0.5, 0.5), (0.5, -0.5)):
            gl.glVertex3f(x, y, z)
    for x0, z0, x1, z1 in ((-0.5, -0.5, 0.5, -0.5), (0.5, -0.5, 0.5, 0.5), (0.5, 0.5, -0.5, 0.5),
                           (-0.5, 0.5, -0.5, -0.5)):
        gl.glVertex3f(x0, 0.8, z0)
        gl.glVertex3f(x1, 0.8, z1)
        gl.glVertex3f(x1, 1.2, z1)
        gl.glVertex3f(x0, 1.2, z0)
    gl.glEnd()


def _light_view(gl):
    """The light's projection and view, multiplied onto the current matrix."""
    gl.glOrtho(-2.5, 2.5, -2.5, 2.5, 0.5, 8)
    gl.glTranslatef(0, 0, -4)
    gl.glRotatef(60, 1, 0, 0)
    gl.glRotatef(20, 0, 1, 0)


def shadow_map(gl, compare=True, copy=False):
    """Fixed-function shadow mapping (ARB_depth_texture, ARB_shadow): the scene's depths from
    the light drawn into a depth texture attached to a framebuffer object (or, with
    ``copy``, into the window and copied with glCopyTexSubImage2D), then the scene from the
    camera with the texture compared against each fragment's depth from the light
    (GL_COMPARE_R_TO_TEXTURE, linear filtering), through object-linear texgen and the texture
    matrix. ``compare=False`` shows the depths themselves, as luminance."""
    size = 64
    depth = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, depth)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_DEPTH_COMPONENT24, size, size, 0, gl.GL_DEPTH_COMPONENT,
                    gl.GL_FLOAT, None)
    for pname in (gl.GL_TEXTURE_MIN_FILTER, gl.GL_TEXTURE_MAG_FILTER):
        gl.glTexParameteri(gl.GL_TEXTURE_2D, pname, gl.GL_LINEAR)
    for pname in (gl.GL_TEXTURE_WRAP_S, gl.GL_TEXTURE_WRAP_T):
        gl.glTexParameteri(gl.GL_TEXTURE_2D, pname, gl.GL_CLAMP_TO_EDGE)
    if not copy:
        fbo = gl.glGenFramebuffers(1)
        gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, fbo)
        gl.glFramebufferTexture2D(gl.GL_FRAMEBUFFER, gl.GL_DEPTH_ATTACHMENT, gl.GL_TEXTURE_2D, depth, 0)
        gl.glDrawBuffer(gl.GL_NONE)
        gl.glReadBuffer(gl.GL_NONE)
        assert gl.glCheckFramebufferStatus(gl.GL_FRAMEBUFFER) == gl.GL_FRAMEBUFFER_COMPLETE
    gl.glViewport(0, 0, size, size)
    gl.glClear(gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
    gl.glPolygonOffset(2.0, 4.0)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    _light_view(gl)
    _shadow_scene(gl)
    gl.glDisable(gl.GL_POLYGON_OFFSET_FILL)
    if copy:
        gl.glCopyTexSubImage2D(gl.GL_TEXTURE_2D, 0, 0, 0, 0, 0, size, size)
    else:
        gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, 0)
    gl.glViewport(0, 0, W, H)
    gl.glClearColor(0.1, 0.1, 0.2, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-0.8, 0.8, -0.6, 0.6, 1.5, 12)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0, -0.6, -5)
    gl.glRotatef(30, 1, 0, 0)
    gl.glRotatef(-30, 0, 1, 0)
    gl.glMatrixMode(gl.GL_TEXTURE)                          # object -> light clip -> [0, 1]
    gl.glLoadIdentity()
    gl.glTranslatef(0.5, 0.5, 0.5)
    gl.glScalef(0.5, 0.5, 0.5)
    _light_view(gl)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    for coord, gen, plane in ((gl.GL_S, gl.GL_TEXTURE_GEN_S, (1, 0, 0, 0)),
                              (gl.GL_T, gl.GL_TEXTURE_GEN_T, (0, 1, 0, 0)),
                              (gl.GL_R, gl.GL_TEXTURE_GEN_R, (0, 0, 1, 0)),
                              (gl.GL_Q, gl.GL_TEXTURE_GEN_Q, (0, 0, 0, 1))):
        gl.glTexGeni(coord, gl.GL_TEXTURE_GEN_MODE, gl.GL_OBJECT_LINEAR)
        gl.glTexGenfv(coord, gl.GL_OBJECT_PLANE, plane)
        gl.glEnable(gen)
    if compare:
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_COMPARE_MODE, gl.GL_COMPARE_R_TO_TEXTURE)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_COMPARE_FUNC, gl.GL_LEQUAL)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_DEPTH_TEXTURE_MODE, gl.GL_LUMINANCE)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    _shadow_scene(gl)
    for gen in (gl.GL_TEXTURE_GEN_S, gl.GL_TEXTURE_GEN_T, gl.GL_TEXTURE_GEN_R, gl.GL_TEXTURE_GEN_Q):
        gl.glDisable(gen)
    gl.glDisable(gl.GL_TEXTURE_2D)
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glLoadIdentity()
    gl.glMatrixMode(gl.GL_MODELVIEW)


@pytest.mark.parametrize("compare_mode,copy", [(True, False), (False, False), (True, True)],
                         ids=["shadow through an object", "depths as luminance", "shadow copied from the window"])
def test_shadow_mapping_matches_mesa(compare, compare_mode, copy):
    compare(lambda gl: shadow_map(gl, compare_mode, copy), W, H)


def _depth_texture_answers(gl):
    """Depth textures' errors, parameters and texels read back, PyOpenGL's GLError caught."""
    out = []
    call = _recorder(gl, out)

    tex = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
    depths = np.linspace(0, 1, 12, dtype=np.float32).reshape(3, 4)
    call("glTexImage2D", gl.GL_TEXTURE_2D, 0, gl.GL_DEPTH_COMPONENT, 4, 3, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, None)
    call("glTexImage2D", gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 4, 3, 0, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT, None)
    call("glTexImage2D", gl.GL_TEXTURE_2D, 0, gl.GL_DEPTH_COMPONENT24, 4, 3, 0, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT,
         depths.tobytes())
    out.append(("depth size", int(gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, 0, gl.GL_TEXTURE_DEPTH_SIZE))))
    for kind in (gl.GL_FLOAT, gl.GL_UNSIGNED_SHORT, gl.GL_UNSIGNED_INT):
        values = call("glGetTexImage", gl.GL_TEXTURE_2D, 0, gl.GL_DEPTH_COMPONENT, kind)
        out.append(("texels", np.asarray(values).reshape(-1).tolist()))
    call("glGetTexImage", gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    call("glTexSubImage2D", gl.GL_TEXTURE_2D, 0, 1, 1, 2, 1, gl.GL_DEPTH_COMPONENT, gl.GL_UNSIGNED_SHORT,
         np.array([1000, 60000], np.uint16).tobytes())
    out.append(("after sub", np.asarray(gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_DEPTH_COMPONENT,
                                                         gl.GL_FLOAT)).reshape(-1).tolist()))
    call("glTexSubImage2D", gl.GL_TEXTURE_2D, 0, 0, 0, 1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(4))
    for pname, value in ((gl.GL_TEXTURE_COMPARE_MODE, gl.GL_COMPARE_R_TO_TEXTURE),
                         (gl.GL_TEXTURE_COMPARE_FUNC, gl.GL_GEQUAL),
                         (gl.GL_DEPTH_TEXTURE_MODE, gl.GL_ALPHA), (gl.GL_TEXTURE_COMPARE_MODE, gl.GL_RGBA),
                         (gl.GL_TEXTURE_COMPARE_FUNC, gl.GL_RGBA), (gl.GL_DEPTH_TEXTURE_MODE, gl.GL_RGB)):
        call("glTexParameteri", gl.GL_TEXTURE_2D, pname, value)
        out.append(("parameter", hex(int(gl.glGetTexParameteriv(gl.GL_TEXTURE_2D, pname)))))
    return out


def test_depth_texture_answers_match_mesa(mesa):
    _assert_same(*_both(mesa, _depth_texture_answers))


def _while_bound(gl):
    """What a newcomer's review found: textures read while their object is still bound,
    the buffers' bits, and more calls' errors and answers."""
    out = []
    call = _recorder(gl, out)
    tex, fbo = _texture_object(gl)
    gl.glClearColor(0, 0, 0, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glColor3f(1, 0, 0)
    gl.glRectf(-1, -1, 1, 1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
    out.append(("level 0 while bound", list(bytes(gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA,
                                                                    gl.GL_UNSIGNED_BYTE))[:4])))
    gl.glGenerateMipmap(gl.GL_TEXTURE_2D)
    out.append(("level 1 after", list(bytes(gl.glGetTexImage(gl.GL_TEXTURE_2D, 1, gl.GL_RGBA,
                                                              gl.GL_UNSIGNED_BYTE))[:4])))
    out.append(("bits", [int(gl.glGetIntegerv(p)) for p in (gl.GL_RED_BITS, gl.GL_ALPHA_BITS, gl.GL_DEPTH_BITS,
                                                            gl.GL_STENCIL_BITS, gl.GL_ACCUM_RED_BITS)]))
    out.append(("attachment sizes", [int(gl.glGetFramebufferAttachmentParameteriv(gl.GL_FRAMEBUFFER,
                                                                                  gl.GL_COLOR_ATTACHMENT0, p))
                                     for p in (gl.GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE,
                                               gl.GL_FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE)]))
    call("glAccum", gl.GL_ACCUM, 1.0)
    call("glReadPixels", 0, 0, 1, 1, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT)
    call("glDeleteFramebuffers", -1, [1])
    call("glFramebufferTexture2D", gl.GL_FRAMEBUFFER, gl.GL_COLOR_ATTACHMENT0, gl.GL_TEXTURE_1D, tex, 0)
    call("glGetFramebufferAttachmentParameteriv", gl.GL_FRAMEBUFFER, gl.GL_COLOR_ATTACHMENT1,
         gl.GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL)
    call("glDrawBuffers", 1, [gl.GL_COLOR_ATTACHMENT0])
    call("glDrawBuffers", 1, [gl.GL_BACK])
    call("glRenderbufferStorageMultisample", gl.GL_RENDERBUFFER, 0, gl.GL_RGBA8, 4, 4)
    gl.glBindFramebuffer(gl.GL_READ_FRAMEBUFFER, 0)                   # draw: the object, read: the window
    out.append(("read buffer", hex(int(gl.glGetIntegerv(gl.GL_READ_BUFFER)))))
    gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, 0)
    call("glDrawBuffer", gl.GL_COLOR_ATTACHMENT0)
    call("glDrawBuffers", 1, [gl.GL_FRONT_LEFT])
    depth = gl.glGenTextures(1)                                        # a depth texture: cleared while bound
    gl.glBindTexture(gl.GL_TEXTURE_2D, depth)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_DEPTH_COMPONENT24, 8, 8, 0, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT, None)
    gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, fbo)
    gl.glFramebufferTexture2D(gl.GL_FRAMEBUFFER, gl.GL_COLOR_ATTACHMENT0, gl.GL_TEXTURE_2D, depth, 0)
    out.append(("depth texture at a colour point", hex(int(gl.glCheckFramebufferStatus(gl.GL_FRAMEBUFFER)))))
    gl.glFramebufferTexture2D(gl.GL_FRAMEBUFFER, gl.GL_COLOR_ATTACHMENT0, gl.GL_TEXTURE_2D, 0, 0)
    gl.glFramebufferTexture2D(gl.GL_FRAMEBUFFER, gl.GL_DEPTH_ATTACHMENT, gl.GL_TEXTURE_2D, depth, 0)
    gl.glDrawBuffer(gl.GL_NONE)
    gl.glClearDepth(0.25)
    gl.glClear(gl.GL_DEPTH_BUFFER_BIT)
    out.append(("depth while bound", round(float(np.asarray(gl.glGetTexImage(
        gl.GL_TEXTURE_2D, 0, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT)).ravel()[0]), 6)))
    gl.glClearDepth(1.0)
    gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, 0)
    # glPopAttrib of a draw buffer saved under another framebuffer: left as it is
    gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, fbo)
    gl.glDrawBuffer(gl.GL_COLOR_ATTACHMENT0)
    gl.glPushAttrib(gl.GL_COLOR_BUFFER_BIT)
    gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, 0)
    gl.glPopAttrib()
    out.append(("window's draw buffer after the pop", hex(int(gl.glGetIntegerv(gl.GL_DRAW_BUFFER)))))
    gl.glPushAttrib(gl.GL_COLOR_BUFFER_BIT)
    gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, fbo)
    gl.glPopAttrib()
    out.append(("object's draw buffer after the pop", hex(int(gl.glGetIntegerv(gl.GL_DRAW_BUFFER)))))
    gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, 0)
    return out


def test_textures_and_state_while_an_object_is_bound_match_mesa(mesa):
    _assert_same(*_both(mesa, _while_bound))


def other_texture_kinds(gl):
    """A 1D texture's level and a slice of a 3D texture drawn into, then shown."""
    one_d = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_1D, one_d)
    gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_RGBA, 32, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, None)
    gl.glTexParameteri(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    volume = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_3D, volume)
    gl.glTexImage3D(gl.GL_TEXTURE_3D, 0, gl.GL_RGBA, 16, 16, 4, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, None)
    for pname in (gl.GL_TEXTURE_MIN_FILTER, gl.GL_TEXTURE_MAG_FILTER):
        gl.glTexParameteri(gl.GL_TEXTURE_3D, pname, gl.GL_NEAREST)
    fbo = gl.glGenFramebuffers(1)
    gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, fbo)
    gl.glFramebufferTexture1D(gl.GL_FRAMEBUFFER, gl.GL_COLOR_ATTACHMENT0, gl.GL_TEXTURE_1D, one_d, 0)
    gl.glViewport(0, 0, 32, 1)
    gl.glBegin(gl.GL_LINES)
    gl.glColor3f(1, 0, 0)
    gl.glVertex2f(-1, 0)
    gl.glColor3f(0, 0, 1)
    gl.glVertex2f(1, 0)
    gl.glEnd()
    for layer in range(4):
        gl.glFramebufferTextureLayer(gl.GL_FRAMEBUFFER, gl.GL_COLOR_ATTACHMENT0, volume, 0, layer)
        gl.glViewport(0, 0, 16, 16)
        gl.glClearColor(0.2 * layer, 0.3, 1 - 0.2 * layer, 1)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glColor3f(1, 1, 0)
        gl.glRectf(-0.5 + 0.2 * layer, -0.5, 0.5, 0.2 * layer)
    _window_quads(gl, [])
    gl.glEnable(gl.GL_TEXTURE_1D)
    gl.glBegin(gl.GL_QUADS)
    for (x, y), s in zip(((4, 4), (92, 4), (92, 14), (4, 14)), (0, 1, 1, 0)):
        gl.glTexCoord1f(s)
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glDisable(gl.GL_TEXTURE_1D)
    gl.glEnable(gl.GL_TEXTURE_3D)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    for layer in range(4):
        gl.glBegin(gl.GL_QUADS)
        x0 = 4 + 22 * layer
        for (x, y), (s, t) in zip(((x0, 20), (x0 + 20, 20), (x0 + 20, 40), (x0, 40)), ((0, 0), (1, 0), (1, 1), (0, 1))):
            gl.glTexCoord3f(s, t, (layer + 0.5) / 4)
            gl.glVertex2f(x, y)
        gl.glEnd()
    gl.glDisable(gl.GL_TEXTURE_3D)


def test_1d_levels_and_3d_slices_drawn_into_match_mesa(compare):
    compare(other_texture_kinds, W, H)
