"""Time from a fresh process to its first frame: ``python benchmarks/first_frame.py [--cold]``.

Each case runs in a new Python process: import softgl, make a context, draw a textured
quad (then textured lines), read the image. ``--cold`` first deletes the Numba cache
(:func:`softgl.kernel_cache_dir`), so the kernels compile as on the first run after installing.
"""
import argparse
import pathlib
import subprocess
import sys

CASE = r"""
import time
t0 = time.perf_counter()
from softgl import gl
gl.create_context(320, 240)
gl.glEnable(gl.GL_TEXTURE_2D)
gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 4, 4, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(range(64)))
gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR)
for mode in (gl.GL_QUADS, gl.GL_LINE_LOOP):
    gl.glBegin(mode)
    for x, y in ((0, 0), (1, 0), (1, 1), (0, 1)):
        gl.glTexCoord2f(x, y)
        gl.glVertex2f(x * 1.8 - 0.9, y * 1.8 - 0.9)
    gl.glEnd()
    gl.read_image()
    print("textured quad" if mode == gl.GL_QUADS else "then textured lines", "%.2f s" % (time.perf_counter() - t0))
"""


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--cold", action="store_true", help="delete the Numba cache first")
    args = p.parse_args()
    if args.cold:
        import softgl
        import numba
        root = pathlib.Path(numba.config.CACHE_DIR or pathlib.Path(softgl.__file__).parent)
        for f in list(root.rglob("*.nbi")) + list(root.rglob("*.nbc")):
            f.unlink()
    subprocess.run([sys.executable, "-c", CASE], check=True)


if __name__ == "__main__":
    main()
