"""The course gallery renders every figure without GL errors, names its panels, and writes
its index."""
import numpy as np
import pytest

from softgl import gl
from softgl.gallery import figures, render_figure, write_gallery
from softgl.gallery.label import STRIP_RGBA, label_panels


@pytest.mark.parametrize("fig", figures(), ids=lambda f: f.name)
def test_figure_renders(fig):
    # the path-traced figures at a quarter of their size (16 times fewer paths): the session's
    # softgl demo (the gallery fixture, tests/test_gallery_page.py) draws them at full size
    scale = 0.25 if fig.section == "Real-time and pre-computed" else 1.0
    img = render_figure(fig, scale)
    if fig.draw is not None:                 # a GL program; the others use the scene API
        assert gl.glGetError() == gl.GL_NO_ERROR
    height, width = img.shape[:2]
    fh, fw = round(fig.height * scale), round(fig.width * scale)
    assert (height > fh) == bool(fig.labels) and (width > fw) == bool(fig.row_labels)
    picture = img[:fh, width - fw:]
    # a figure shows something: several colours, not a cleared screen (the nearest-filtered
    # wrap-mode figure has six)
    assert len(np.unique(picture[..., :3].reshape(-1, 3), axis=0)) >= 6


def test_every_multi_panel_figure_is_labelled():
    unlabelled = {"coloured_lights", "texture_projective", "models_still_life", "models_gltf",
                  "models_shininess"}          # one picture each, described by the caption
    assert [f.name for f in figures() if not f.labels and f.name not in unlabelled] == []


def test_labels_sit_under_their_panels():
    img = np.zeros((60, 300, 4), np.uint8)
    img[..., 3] = 255
    out = label_panels(img, ["a", "bb", "ccc"], size=16)
    assert out.shape[1] == 300 and out.shape[0] > 60
    assert (out[:60] == img).all()                          # the picture is untouched
    strip = out[60:, :, :3].astype(int)
    ink = np.abs(strip - STRIP_RGBA[:3]).sum(-1).max(0) > 100
    for i in range(3):                                      # text in every column, centred
        columns = np.nonzero(ink[i * 100:(i + 1) * 100])[0]
        assert len(columns) and abs((columns.min() + columns.max()) / 2 - 50) < 6


def test_labels_shrink_to_fit_their_panel():
    img = np.zeros((40, 200, 4), np.uint8)
    out = label_panels(img, ["GL_NEAREST_MIPMAP_NEAREST"] * 2, size=40)
    ink = np.abs(out[40:, :, :3].astype(int) - STRIP_RGBA[:3]).sum(-1).max(0) > 100
    columns = np.nonzero(ink[:100])[0]
    assert columns.min() > 0 and columns.max() < 100        # the first label stays in its panel


def test_row_labels_go_left_of_the_picture():
    img = np.full((90, 100, 4), 255, np.uint8)
    out = label_panels(img, row_labels=["one", "two", "three"])
    left = out.shape[1] - 100
    assert left > 0 and out.shape[0] == 90 and (out[:, left:] == img).all()


@pytest.mark.parametrize("n, size", [(4, (320, 80)), (2, (240, 120)), (3, (240, 80))])
def test_shading_spheres_are_round(n, size):
    """The sphere rows of the shading section (4, 2 and 3 spheres at those figures' aspect):
    the orthographic view's width follows the image's, so a sphere lit head-on is as wide as
    it is tall."""
    from softgl.gallery.shading import _row
    from softgl.scene import DirectionalLight, Material
    img = _row([Material(diffuse=(1, 1, 1))] * n, *size, light=DirectionalLight((0, 0, -1))).astype(int)
    lit = np.abs(img[..., :3] - img[0, 0, :3]).sum(-1) > 30
    first = lit[:, :size[0] // n]
    rows, cols = np.nonzero(first.any(1))[0], np.nonzero(first.any(0))[0]
    assert abs((cols.max() - cols.min()) - (rows.max() - rows.min())) <= 1


def test_write_gallery(tmp_path):
    names = [f.name for f in figures()][:2]
    written = write_gallery(tmp_path, only=names)
    assert sorted(p.name for p in written) == sorted([f"{n}.png" for n in names] + ["index.html"])
    index = (tmp_path / "index.html").read_text()
    assert all(f"{n}.png" in index for n in names)


def test_rendering_some_figures_keeps_the_others_on_the_page(tmp_path):
    first, second = [f.name for f in figures()][:2]
    write_gallery(tmp_path, only=[second])
    write_gallery(tmp_path, only=[first])
    index = (tmp_path / "index.html").read_text()
    assert f"{first}.png" in index and f"{second}.png" in index
    assert index.index(f"{first}.png") < index.index(f"{second}.png")      # in the course's order
