"""softgl.gl, softgl.glu and softgl.glut have every name of PyOpenGL's GL 1.0-1.5, GLU and
GLUT namespaces (what ../shared/conformance/gl_coverage.py counts), read from the installed
PyOpenGL itself, so a name PyOpenGL adds shows here as missing."""
import importlib

import pytest

from softgl import gl, glu, glut

GL_VERSIONS = ["GL_1_0", "GL_1_1", "GL_1_2", "GL_1_3", "GL_1_4", "GL_1_5"]
PREFIXES = {"gl": ("gl", "GL_"), "glu": ("glu", "GLU_"), "glut": ("glut", "GLUT_")}


def pyopengl_names(module, prefixes):
    return sorted(n for n in dir(importlib.import_module(module)) if n.startswith(prefixes)
                  and not n.startswith("glInit"))


@pytest.mark.parametrize("version", GL_VERSIONS)
def test_every_name_of_a_gl_version_is_in_softgl_gl(version):
    names = pyopengl_names(f"OpenGL.GL.VERSION.{version}", PREFIXES["gl"])
    assert len(names) > 40
    assert [n for n in names if not hasattr(gl, n)] == []


@pytest.mark.parametrize("module, ours", [("OpenGL.GLU", glu), ("OpenGL.GLUT", glut)])
def test_every_glu_and_glut_name_is_in_softgl(module, ours):
    names = pyopengl_names(module, PREFIXES[ours.__name__.rsplit(".", 1)[1]])
    assert len(names) > 150
    assert [n for n in names if not hasattr(ours, n)] == []


def test_the_modules_import_star_brings_are_there_and_are_modules():
    """PyOpenGL's `import *` brings the glget, glunurbs and glustruct modules with the calls."""
    assert callable(gl.glget.glGetIntegerv) and gl.glget.glGetString is gl.glGetString
    assert glu.glunurbs.MAX_ORDER == 8
    for obj in (glu.gluNewQuadric(), glu.gluNewTess(), glu.gluNewNurbsRenderer()):
        assert isinstance(obj, glu.glustruct.GLUStruct)
    assert not isinstance(object(), glu.glustruct.GLUStruct)
