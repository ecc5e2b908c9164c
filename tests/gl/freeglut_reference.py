"""Draw shape programs with freeglut on Mesa llvmpipe and save their pixels.

    xvfb-run -a python tests/gl/freeglut_reference.py [--programs MODULE] OUT.npz NAME [NAME ...]

Run by tests/gl/test_shapes.py in a subprocess: freeglut's shapes need glutInit and a
current GLUT window, hence an X display (Xvfb), and LIBGL_ALWAYS_SOFTWARE=1 makes its GL
llvmpipe. Each program (tests/gl/shape_programs.GLUT) gets a fresh window and context
and draws into a framebuffer object of its size (no pixel-ownership test to fail),
turned y-down as a window's buffer is (flip_window_y); the
pixels are saved as ``(h, w, 4) uint8``, top row first, under the program's name.
``--programs text_programs`` draws tests/gl/text_programs.GLUT instead and also saves
its font metrics (``metrics`` there) under ``metric:NAME``; ``--state MODULE`` runs
``MODULE.probe(glut)`` instead and prints its answers as JSON.
"""
import os
import sys
from pathlib import Path

import numpy as np

os.environ["PYOPENGL_PLATFORM"] = "glx"
sys.path.insert(0, str(Path(__file__).resolve().parent))

from OpenGL import GL, GLU, GLUT  # noqa: E402

import importlib  # noqa: E402


def _ubytes(s):
    """A NUL-terminated ``unsigned char *`` for bytes ``s`` (PyOpenGL's glutBitmapLength and
    glutStrokeLength take only that)."""
    import ctypes
    return ctypes.cast(ctypes.create_string_buffer(bytes(s)), ctypes.POINTER(ctypes.c_ubyte))


class FreeGLUT:
    """PyOpenGL's GLUT, plus freeglut's shapes it does not wrap (glutSolidTeacup and
    glutSolidTeaspoon, one double each) called through ctypes; glutBitmapLength and
    glutStrokeLength take bytes."""

    def __getattr__(self, name):
        if name in ("glutBitmapLength", "glutStrokeLength"):
            return lambda font, s: getattr(GLUT, name)(font, _ubytes(s))
        if hasattr(GLUT, name):
            return getattr(GLUT, name)
        import ctypes
        from OpenGL.platform import PLATFORM
        func = getattr(PLATFORM.GLUT, name)
        func.argtypes, func.restype = [ctypes.c_double], None
        return func


sys.path.insert(0, str(Path(__file__).resolve().parent.parent))   # tests/, for mesa_window
from mesa_window import flip_window_y  # noqa: E402
del sys.path[0]                          # the program run later sees its own path only


def render(draw, width, height):
    GLUT.glutInitWindowSize(width, height)
    window = GLUT.glutCreateWindow(b"softgl reference")
    try:
        fbo = GL.glGenFramebuffers(1)
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, fbo)
        colour, depth = GL.glGenRenderbuffers(2)
        GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, colour)
        GL.glRenderbufferStorage(GL.GL_RENDERBUFFER, GL.GL_RGBA8, width, height)
        GL.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, GL.GL_COLOR_ATTACHMENT0, GL.GL_RENDERBUFFER, colour)
        GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, depth)
        GL.glRenderbufferStorage(GL.GL_RENDERBUFFER, GL.GL_DEPTH24_STENCIL8, width, height)
        GL.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, GL.GL_DEPTH_STENCIL_ATTACHMENT, GL.GL_RENDERBUFFER, depth)
        if GL.glCheckFramebufferStatus(GL.GL_FRAMEBUFFER) != GL.GL_FRAMEBUFFER_COMPLETE:
            raise RuntimeError("the reference framebuffer is incomplete")
        flip_window_y(GL)
        GL.glViewport(0, 0, width, height)
        draw(GL, GLU, FreeGLUT())
        GL.glFinish()
        GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
        px = GL.glReadPixels(0, 0, width, height, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
        image = np.frombuffer(bytes(px), np.uint8).reshape(height, width, 4)[::-1].copy()
        return image, GL.glGetString(GL.GL_RENDERER)
    finally:
        GLUT.glutDestroyWindow(window)


def main(out, names, module="shape_programs"):
    programs = importlib.import_module(module)
    GLUT.glutInit([b"freeglut_reference"])
    GLUT.glutInitDisplayMode(GLUT.GLUT_RGBA | GLUT.GLUT_DEPTH | GLUT.GLUT_SINGLE)
    images, renderer = {}, b""
    for name in names:
        draw, width, height = programs.GLUT[name]
        images[name], renderer = render(draw, width, height)
    if hasattr(programs, "metrics"):
        images.update({f"metric:{k}": v for k, v in programs.metrics(FreeGLUT()).items()})
    np.savez(out, renderer=np.array(renderer.decode()), **images)


if __name__ == "__main__":
    args = sys.argv[1:]
    if args[:1] == ["--state"]:                # a state probe: {step: answer} as JSON on stdout
        import json
        print(json.dumps(importlib.import_module(args[1]).probe(FreeGLUT())))
        raise SystemExit(0)
    module = "shape_programs"
    if args[:1] == ["--programs"]:
        module, args = args[1], args[2:]
    main(args[0], args[1:], module)
