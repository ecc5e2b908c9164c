"""The GLUT programs of PyOpenGL-Demo 3.1.1 (``pip install PyOpenGL-Demo``; other authors'
NeHe lessons, redbook and GLUT examples), unmodified, run by ``softgl run --offscreen`` and
by real PyOpenGL + freeglut on Mesa llvmpipe: both exit 0 with the same frames, each
>= 99.5% of the pixels either side draws within 2/255.

The suite runs IN_SUITE, one program of each kind (NeHe, Red Book, GLUT, proesch, da), so
that it stays within its ten minutes: the 51 that pass take about 5 minutes on two cores.
``python tests/pyopengl/demo_corpus.py`` runs every one and prints the table. The programs of
the package not run, and why, are demo_corpus.LEFT_OUT and NOT_PASSING;
test_every_program_is_run_or_listed keeps the lists whole.
"""
import numpy as np
import pytest

from .demo_corpus import BLANK, DEMOS, LEFT_OUT, NOT_PASSING, compare, demo_root


IN_SUITE = ("NeHe/lesson5.py", "NeHe/lesson16.py", "NeHe/lesson45.py", "redbook/teapots.py", "redbook/fog.py",
            "redbook/lines.py", "GLUT/gears.py", "GLUT/tom/lorentz.py", "proesch/bezier/bezier.py",
            "proesch/simpleTexture/texturedQuad.py", "proesch/stereo/stereoDemo.py", "NeHe/lesson48/NeHeGL.py",
            "proesch/nurbsCurve/nurbsCurve.py", "GLUT/shader_test.py", "proesch/shaderProg/torusShader.py")


@pytest.mark.parametrize("program", IN_SUITE)
def test_demo_frames_match_mesa(program):
    r = compare(program)
    assert r["codes"] == (0, 0), f"exit codes softgl/mesa {r['codes']}:\n{r['err'][-2000:]}\n{r['ref_err'][-2000:]}"
    assert "llvmpipe" in r["renderer"]
    assert r["frames"][0] == r["frames"][1] >= 1, f"frames softgl/mesa {r['frames']}"
    for k, (a, b, (share, worst)) in enumerate(zip(r["ref"], r["ours"], r["shares"])):
        if program in BLANK:
            assert worst <= 2, f"frame {k}: softgl draws where Mesa's frame is flat (max difference {worst})"
            continue
        assert len(np.unique(a[..., :3].reshape(-1, 3), axis=0)) > 1, f"frame {k} of the reference is blank"
        assert share >= 0.995, f"frame {k}: {share:.4%} of the pixels either side draws within 2/255 (max difference {worst})"


def test_every_program_is_run_or_listed():
    """Each GLUT or Tk program of the installed package is run, or left out with a reason."""
    root = demo_root()
    programs = {p.relative_to(root).as_posix() for p in root.rglob("*.py")
                if any(w in p.read_text(errors="replace") for w in ("glutMainLoop", "OpenGL.Tk", "tkinter"))}
    listed = set(DEMOS) | {p for p in LEFT_OUT if "*" not in p}
    wild = [p.split("*")[0] for p in LEFT_OUT if "*" in p]
    missing = sorted(p for p in programs if p not in listed and not any(p.startswith(w) for w in wild))
    assert not missing, f"programs neither run nor left out: {missing}"
    assert all(p in DEMOS for p in NOT_PASSING)
    assert all(p in DEMOS and p not in NOT_PASSING for p in IN_SUITE)
