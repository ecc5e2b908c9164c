"""What the freeglut and PyOpenGL reference harnesses do to draw as a window does on Mesa.

Imported by tests/gl/freeglut_reference.py and tests/pyopengl/pyopengl_reference.py (both
run as scripts, with this folder put on the path); it imports no OpenGL module itself, so a
harness sets PyOpenGL's switches before OpenGL.GL is first imported."""

FRAMEBUFFER_FLIP_Y_MESA = 0x8BBB      # GL_MESA_framebuffer_flip_y


def flip_window_y(GL):
    """Make the bound framebuffer object draw as a window does on Mesa.

    llvmpipe rasterizes a window-system buffer (a GLUT window, an OSMesa buffer) y-down, with
    the viewport flipped, and a framebuffer object y-up: the same program then puts ties (a
    pixel centre on an edge, a line end on a pixel edge, equal depths) on other pixels.
    GL_MESA_framebuffer_flip_y gives the object a window's orientation, so the pixels are
    the ones a real freeglut window on llvmpipe shows (checked: identical to OSMesa's)."""
    if b"GL_MESA_framebuffer_flip_y" not in GL.glGetString(GL.GL_EXTENSIONS):
        raise RuntimeError("the reference needs GL_MESA_framebuffer_flip_y (Mesa 18.3 or later)")
    GL.glFramebufferParameteri(GL.GL_FRAMEBUFFER, FRAMEBUFFER_FLIP_Y_MESA, 1)
