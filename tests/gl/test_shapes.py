"""GLUT's and GLU's shapes against the libraries themselves: the same program drawn by
softgl and by freeglut 3 / Mesa's libGLU on llvmpipe, pixel for pixel (>= 99.5% within
2/255), lit, flat-shaded, textured, solid and wire; and the shapes' geometry (closed
solids enclose a positive volume, normals agree with the winding).

freeglut's shapes need a GLUT window, so its side runs in a subprocess under Xvfb
(Debian packages xvfb and xauth, with freeglut3 / libglut3.12 and PyOpenGL).
"""
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from softgl import glu as sglu, glut as sglut, shapes
from softgl.shapes import glut_solids, quadrics
from softgl.shapes.primitive import triangles

from ..conftest import assert_images_match, render_softgl
from . import shape_programs
from .programs import setup_3d

HERE = Path(__file__).resolve().parent


@pytest.fixture(scope="session")
def freeglut(tmp_path_factory):
    """Every program of shape_programs.GLUT drawn by freeglut: ``{name: (h, w, 4) uint8}``."""
    if shutil.which("xvfb-run") is None:
        pytest.fail("the freeglut reference needs an X server: install Debian's xvfb and xauth "
                    "(apt-get install -y xvfb xauth)")
    out = tmp_path_factory.mktemp("freeglut") / "reference.npz"
    env = dict(os.environ, LIBGL_ALWAYS_SOFTWARE="1", PYOPENGL_PLATFORM="glx")
    cmd = ["xvfb-run", "-a", "-s", "-screen 0 640x480x24", sys.executable,
           str(HERE / "freeglut_reference.py"), str(out), *shape_programs.GLUT]
    run = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=600)
    if run.returncode != 0 or not out.exists():
        pytest.fail(f"the freeglut reference failed (needs freeglut3 / libglut3.12, PyOpenGL, xvfb):\n"
                    f"{run.stdout[-2000:]}\n{run.stderr[-2000:]}")
    data = np.load(out)
    assert "llvmpipe" in str(data["renderer"]), f"freeglut drew on {data['renderer']}, not llvmpipe"
    return {name: data[name] for name in shape_programs.GLUT}


def _softgl(draw, width, height):
    return render_softgl(lambda gl: draw(gl, sglu, sglut), width, height)


@pytest.mark.parametrize("name", list(shape_programs.GLUT))
def test_glut_shape_matches_freeglut(freeglut, name):
    draw, width, height = shape_programs.GLUT[name]
    ref = freeglut[name]
    assert len(np.unique(ref[..., :3].reshape(-1, 3), axis=0)) > 1, "the reference image is blank"
    assert_images_match(f"glut_{name}", ref, _softgl(draw, width, height))


@pytest.mark.parametrize("name", list(shape_programs.GLU))
def test_glu_quadric_matches_libglu(mesa, name):
    from OpenGL import GLU
    draw, width, height = shape_programs.GLU[name]
    ref = mesa.render(lambda gl: draw(gl, GLU, None), width, height)
    assert len(np.unique(ref[..., :3].reshape(-1, 3), axis=0)) > 1, "the reference image is blank"
    assert_images_match(f"glu_{name}", ref, _softgl(draw, width, height))


# --- geometry -----------------------------------------------------------------------

def _faces(prims):
    """Positions, normals and triangles of filled primitives, degenerate triangles dropped."""
    shape = shapes.from_primitives(prims)
    a, b, c = (shape.positions[shape.triangles[:, k]] for k in range(3))
    area = np.linalg.norm(np.cross(b - a, c - a), axis=1)
    return shape, shape.triangles[area > 1e-6 * area.max()]


def _assert_outward(name, prims, convex=True, clockwise=False):
    shape, tris = _faces(prims)
    volume = shapes.signed_volume(shape.positions, tris)
    assert (volume < 0 if clockwise else volume > 0), f"{name}: signed volume {volume:.4f}"
    a, b, c = (shape.positions[tris[:, k]] for k in range(3))
    face_n = np.cross(b - a, c - a) * (-1 if clockwise else 1)
    for k in range(3):
        agree = np.einsum("ij,ij->i", face_n, shape.normals[tris[:, k]])
        assert (agree > 0).mean() >= 0.99, f"{name}: {(agree <= 0).sum()} vertex normals disagree with their faces"
    if convex:
        out = np.einsum("ij,ij->i", shape.normals, shape.positions - shape.positions.mean(0))
        assert (out > 0).all(), f"{name}: {(out <= 0).sum()} normals point inwards"


GLUT_SOLIDS = {
    "sphere": lambda: glut_solids.sphere(1.0, 16, 10),
    "cone": lambda: glut_solids.cone(1.0, 2.0, 12, 3),
    "cylinder": lambda: glut_solids.cylinder(1.0, 2.0, 12, 3),
    "cube": lambda: glut_solids.cube(1.5),
    "tetrahedron": glut_solids.tetrahedron,
    "octahedron": glut_solids.octahedron,
    "dodecahedron": glut_solids.dodecahedron,
    "icosahedron": glut_solids.icosahedron,
    "rhombic_dodecahedron": glut_solids.rhombic_dodecahedron,
}


@pytest.mark.parametrize("name", list(GLUT_SOLIDS))
def test_glut_solids_wind_counter_clockwise_with_outward_normals(name):
    _assert_outward(name, GLUT_SOLIDS[name]())


def test_glut_torus_and_sponge_wind_counter_clockwise():
    _assert_outward("torus", glut_solids.torus(0.3, 1.0, 10, 16), convex=False)
    _assert_outward("sponge", glut_solids.sierpinski_sponge(2, (0, 0, 0), 1.0), convex=False)


def test_glut_teapot_normals_point_out_and_it_winds_as_freeglut_does():
    """freeglut's teapot triangles wind clockwise seen from outside (the culled test above
    shows Mesa agrees); its normals point out, each agreeing with the faces round it."""
    _assert_outward("teapot", glut_solids.teapot(1.0), convex=False, clockwise=True)


def test_glu_quadrics_face_outward():
    """A closed sphere from gluSphere encloses a positive volume with outward normals;
    GLU_INSIDE turns both round."""
    for texture in (False, True):
        prims = quadrics.sphere(quadrics.Options(texture=texture), 1.0, 12, 8)
        _assert_outward(f"sphere texture={texture}", prims)
        prims = quadrics.sphere(quadrics.Options(texture=texture, inside=True), 1.0, 12, 8)
        shape, tris = _faces(prims)
        assert shapes.signed_volume(shape.positions, tris) < 0
    side = quadrics.cylinder(quadrics.Options(), 1.0, 1.0, 1.0, 12, 2)
    shape, tris = _faces(side)
    a, b, c = (shape.positions[tris[:, k]] for k in range(3))
    radial = (a + b + c) / 3 * [1, 1, 0]
    assert (np.einsum("ij,ij->i", np.cross(b - a, c - a), radial) > 0).all()
    (fan, *strips) = quadrics.disk(quadrics.Options(), 0.0, 1.0, 12, 2)
    for p in [fan, *strips]:
        t = triangles(p)
        a, b, c = (p.positions[t[:, k]] for k in range(3))
        assert (np.cross(b - a, c - a)[:, 2] >= -1e-9).all()


@pytest.mark.parametrize("name", ["sphere", "cone", "cylinder", "torus", "sphere as stippled lines"])
def test_a_shapes_stacks_go_down_the_pipeline_as_one_draw(monkeypatch, name):
    """The stacks of a shape, each an indexed strip over the shape's one vertex array, are
    one draw call (the vertex stage and the pipeline run once), with the pixels of one draw
    per stack."""
    from softgl.gl import context, primitives

    def draw(GL):
        setup_3d(GL, distance=3.5)
        GL.glEnable(GL.GL_LIGHTING)
        GL.glEnable(GL.GL_LIGHT0)
        GL.glRotatef(35, 1, 1, 0)
        if name == "sphere as stippled lines":     # the edge and stipple-restart flags of each stack
            GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_LINE)
            GL.glEnable(GL.GL_LINE_STIPPLE)
            GL.glLineStipple(1, 0x0F0F)
            sglut.glutSolidSphere(1.0, 12, 9)
        else:
            {"sphere": lambda: sglut.glutSolidSphere(1.0, 16, 12), "cone": lambda: sglut.glutSolidCone(0.8, 1.5, 12, 5),
             "cylinder": lambda: sglut.glutSolidCylinder(0.7, 1.2, 12, 4),
             "torus": lambda: sglut.glutSolidTorus(0.3, 0.8, 10, 16)}[name]()

    draws = []
    real = context.draw

    def counted(*args, **kwargs):
        draws.append(1)
        return real(*args, **kwargs)
    monkeypatch.setattr(context, "draw", counted)
    merged = render_softgl(draw, 96, 72)
    n_merged = len(draws)
    real_runs = primitives._shared_vertex_runs
    monkeypatch.setattr(primitives, "_shared_vertex_runs", lambda prims, merge: real_runs(prims, False))
    draws.clear()
    apart = render_softgl(draw, 96, 72)
    assert len(draws) > n_merged
    assert np.array_equal(merged, apart)
    assert len(np.unique(merged.reshape(-1, 4), axis=0)) > 10


def test_a_shape_drawn_again_reuses_its_primitives_and_their_assembly():
    """A GLUT shape is made once per set of arguments and its stacks assembled once: the
    second frame draws from the same objects, and the same pixels, clipped by the near plane."""
    from softgl import gl
    from softgl.gl import primitives

    def frame():
        setup_3d(gl, distance=2.2)           # the sphere crosses the near plane: clipping runs
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        sglut.glutSolidSphere(1.0, 16, 12)
        gl.glFinish()
        return gl.read_image().copy()

    gl.create_context(96, 72)
    first = frame()
    made = sglut._shape(glut_solids.sphere, 1.0, 16, 12)
    assembled = primitives._ASSEMBLED[(id(made[0]), False)][1]
    again = frame()
    assert sglut._shape(glut_solids.sphere, 1.0, 16, 12) is made
    assert primitives._ASSEMBLED[(id(made[0]), False)][1] is assembled
    assert np.array_equal(first, again) and len(np.unique(first.reshape(-1, 4), axis=0)) > 10
