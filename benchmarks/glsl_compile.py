"""How long a course shader pair takes from glCompileShader to a linked program, in fresh
processes: ``python benchmarks/glsl_compile.py``.

- cold: an empty kernel cache (softgl's drivers compile too, once per machine);
- new program: the drivers cached, a shader pair never seen (a student's edit);
- cached: the same pair again (its stages load from the kernel cache).
"""
import os
import random
import subprocess
import sys
import tempfile
import time

CHILD = r"""
import sys, time
t0 = time.perf_counter()
from softgl import gl
gl.create_context(64, 64)
t1 = time.perf_counter()
sys.path.insert(0, {bench!r})
from bench_glsl_phong import VERTEX, FRAGMENT
prog = gl.glCreateProgram()
for src, kind in ((VERTEX, gl.GL_VERTEX_SHADER), (FRAGMENT.replace("0.0)", "0.0) + {salt}"), gl.GL_FRAGMENT_SHADER)):
    sh = gl.glCreateShader(kind)
    gl.glShaderSource(sh, src)
    gl.glCompileShader(sh)
    assert gl.glGetShaderiv(sh, gl.GL_COMPILE_STATUS), gl.glGetShaderInfoLog(sh)
    gl.glAttachShader(prog, sh)
gl.glLinkProgram(prog)
assert gl.glGetProgramiv(prog, gl.GL_LINK_STATUS), gl.glGetProgramInfoLog(prog)
print(time.perf_counter() - t1)
"""


def _run(cache, salt):
    env = dict(os.environ, SOFTGL_CACHE_DIR=cache, SOFTGL_QUIET_COMPILE="1")
    env.pop("NUMBA_CACHE_DIR", None)
    code = CHILD.format(bench=os.path.dirname(os.path.abspath(__file__)), salt=salt)
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True)
    return float(out.stdout.strip().splitlines()[-1])


def main():
    with tempfile.TemporaryDirectory() as cache:
        salt = f"0.0{random.randrange(10**6)}"
        cold = _run(cache, salt)
        new = _run(cache, f"0.0{random.randrange(10**6)}")
        cached = _run(cache, salt)
    print(f"shader pair compile + link: cold cache {cold:.1f} s, new program {new:.2f} s, cached {cached:.2f} s")


if __name__ == "__main__":
    main()
