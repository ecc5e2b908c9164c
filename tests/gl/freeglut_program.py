"""Run a PyOpenGL GLUT program on freeglut (Mesa llvmpipe, under Xvfb) and save its frames.

    xvfb-run -a python tests/gl/freeglut_program.py PROGRAM.py OUT.npz FRAMES

glutMainLoop is replaced by FRAMES calls of glutMainLoopEvent, and glutSwapBuffers reads
the back buffer before swapping; the frames are saved as ``frame0``, ``frame1``, ...
(``(h, w, 4) uint8``, top row first), the renderer's name as ``renderer``.
"""
import os
import runpy
import sys

import numpy as np

os.environ["PYOPENGL_PLATFORM"] = "glx"

from OpenGL import GL, GLUT  # noqa: E402


def main(program, out, frames):
    shown = []
    swap = GLUT.glutSwapBuffers

    def read_and_swap():
        GL.glFinish()
        w, h = GLUT.glutGet(GLUT.GLUT_WINDOW_WIDTH), GLUT.glutGet(GLUT.GLUT_WINDOW_HEIGHT)
        GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
        GL.glReadBuffer(GL.GL_BACK)
        px = GL.glReadPixels(0, 0, w, h, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
        shown.append(np.frombuffer(bytes(px), np.uint8).reshape(h, w, 4)[::-1].copy())
        swap()

    def loop():
        for _ in range(frames):
            GLUT.glutMainLoopEvent()

    GLUT.glutSwapBuffers = read_and_swap
    GLUT.glutMainLoop = loop
    runpy.run_path(program, run_name="__main__")
    np.savez(out, renderer=np.array(GL.glGetString(GL.GL_RENDERER).decode()),
             **{f"frame{k}": f for k, f in enumerate(shown)})


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], int(sys.argv[3]))
