"""The course gallery renders every figure without GL errors, and writes its index."""
import numpy as np
import pytest

from softgl import gl
from softgl.gallery import figures, render_figure, write_gallery


@pytest.mark.parametrize("fig", figures(), ids=lambda f: f.name)
def test_figure_renders(fig):
    img = render_figure(fig)
    if fig.draw is not None:                 # a GL program; the others use the scene API
        assert gl.glGetError() == gl.GL_NO_ERROR
    assert img.shape == (fig.height, fig.width, 4)
    # a figure shows something: several colours, not a cleared screen (the nearest-filtered
    # wrap-mode figure has six)
    assert len(np.unique(img[..., :3].reshape(-1, 3), axis=0)) >= 6


def test_write_gallery(tmp_path):
    names = [f.name for f in figures()][:2]
    written = write_gallery(tmp_path, only=names)
    assert sorted(p.name for p in written) == sorted([f"{n}.png" for n in names] + ["index.html"])
    index = (tmp_path / "index.html").read_text()
    assert all(f"{n}.png" in index for n in names)
