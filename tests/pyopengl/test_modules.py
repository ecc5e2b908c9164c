"""OpenGL.* modules that PyOpenGL programs import, answered by softgl with the names and
values of the real PyOpenGL's modules (each side read in its own process)."""
import json
import os
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent.parent

# a module's ctypes types (as their ctypes name and size) and integer constants
DESCRIBE = """
import ctypes, json, sys
if sys.argv[1] == "softgl":
    from softgl import pyopengl
    pyopengl.install()
import importlib
module = importlib.import_module(sys.argv[2])
out = {}
for name in sys.argv[3].split(","):
    value = getattr(module, name)
    if isinstance(value, type) and issubclass(value, ctypes._SimpleCData):
        out[name] = ["type", value._type_, ctypes.sizeof(value)]
    elif isinstance(value, type) and issubclass(value, ctypes.Array):
        out[name] = ["array", value._type_._type_, value._length_]
    else:
        out[name] = ["value", int(value)]
print(json.dumps(out))
"""


def describe(side, module, names):
    env = dict(os.environ, PYTHONPATH=str(REPO))
    p = subprocess.run([sys.executable, "-c", DESCRIBE, side, module, ",".join(names)], capture_output=True,
                       text=True, env=env, timeout=300)
    assert p.returncode == 0, p.stderr[-2000:]
    return json.loads(p.stdout)


def test_opengl_constants_has_pyopengl_types_and_type_enums():
    """``from OpenGL.constants import GLfloat`` (PyOpenGL's older home of the types, which
    GLUT/gears.py of PyOpenGL-Demo uses)."""
    names = ["GLfloat", "GLdouble", "GLint", "GLuint", "GLenum", "GLubyte", "GLboolean", "GLsizei", "GLfloat_3",
             "GLfloat_4", "GLdouble_3", "GL_FLOAT", "GL_UNSIGNED_BYTE", "GL_INT", "GL_TRUE", "GL_FALSE"]
    assert describe("softgl", "OpenGL.constants", names) == describe("pyopengl", "OpenGL.constants", names)
