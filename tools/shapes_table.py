"""Print how closely softgl's GLUT and GLU shapes match freeglut's and libGLU's on Mesa,
and write side-by-side pictures (reference | softgl | difference x8).

    python tools/shapes_table.py [OUT_DIR]      (default /tmp/shapes-look; needs xvfb-run)

The programs are tests/gl/shape_programs.py's; tests/gl/test_shapes.py asserts the same
comparison (>= 99.5% of pixels within 2/255).
"""
import os
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
os.environ["PYOPENGL_PLATFORM"] = "osmesa"

from tests.conftest import Mesa, render_softgl  # noqa: E402
from tests.gl import shape_programs  # noqa: E402
from softgl import glu as sglu, glut as sglut  # noqa: E402


def freeglut_images():
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "reference.npz"
        env = dict(os.environ, LIBGL_ALWAYS_SOFTWARE="1", PYOPENGL_PLATFORM="glx")
        subprocess.run(["xvfb-run", "-a", sys.executable, str(ROOT / "tests/gl/freeglut_reference.py"), str(out),
                        *shape_programs.GLUT], env=env, check=True)
        data = np.load(out)
        return {k: data[k] for k in shape_programs.GLUT}


def main(out_dir):
    from PIL import Image
    out_dir.mkdir(parents=True, exist_ok=True)
    refs = freeglut_images()
    mesa = Mesa()
    from OpenGL import GLU
    rows = []
    for table, name in [("glut", n) for n in shape_programs.GLUT] + [("glu", n) for n in shape_programs.GLU]:
        draw, w, h = (shape_programs.GLUT if table == "glut" else shape_programs.GLU)[name]
        ref = refs[name] if table == "glut" else mesa.render(lambda gl: draw(gl, GLU, None), w, h)
        got = render_softgl(lambda gl: draw(gl, sglu, sglut), w, h)
        d = np.abs(ref[..., :3].astype(int) - got[..., :3].astype(int)).max(axis=2)
        rows.append((f"{table}:{name}", float((d <= 2).mean()), int(d.max())))
        diff = np.repeat(np.clip(d * 8, 0, 255).astype(np.uint8)[..., None], 3, 2)
        Image.fromarray(np.concatenate([ref[..., :3], got[..., :3], diff], 1)).save(out_dir / f"{table}_{name}.png")
    print(f"{'program':40s} {'within 2/255':>12s} {'max diff':>8s}")
    for name, share, worst in rows:
        print(f"{name:40s} {share:12.4%} {worst:8d}")


if __name__ == "__main__":
    main(Path(sys.argv[1] if len(sys.argv) > 1 else "/tmp/shapes-look"))
