"""The image comparison every differential test uses (tests/pixel_agreement.py and
conftest.assert_images_match), on images built in NumPy: it must catch what a share over
the whole image lets through."""
import numpy as np
import pytest

from . import conftest
from .conftest import assert_images_match
from .pixel_agreement import agreement, clear_colour_bytes, corner_background

BACKGROUND = (26, 26, 38)          # glClearColor(0.1, 0.1, 0.15) as llvmpipe writes it


def _cleared(width=96, height=72, rgb=BACKGROUND):
    image = np.zeros((height, width, 4), np.uint8)
    image[..., :3] = rgb
    image[..., 3] = 255
    return image


def _points(image, n, seed=7):
    """``n`` one-pixel white points at distinct places away from the corners."""
    rng = np.random.default_rng(seed)
    h, w = image.shape[:2]
    places = rng.choice((h - 2) * (w - 2), size=n, replace=False)
    for p in places:
        image[1 + p // (w - 2), 1 + p % (w - 2), :3] = 255
    return image


@pytest.fixture
def failures_in(tmp_path, monkeypatch):
    """save_failure writes into a temporary folder, not test-failures/."""
    monkeypatch.setattr(conftest, "FAILURES", tmp_path)
    return tmp_path


def test_seventeen_missing_points_fail(failures_in):
    """Mesa draws 17 one-pixel points at 96x72 and softgl none: over the whole image 99.75%
    of the pixels still match (the old count passed it); over the pixels either draws, none."""
    mesa, ours = _points(_cleared(), 17), _cleared()
    d = np.abs(mesa[..., :3].astype(int) - ours[..., :3].astype(int)).max(axis=2)
    assert (d <= 2).mean() >= 0.995, "the case the union count exists for: the whole-image share passes it"
    a = agreement(mesa, ours, background=BACKGROUND)
    assert (a.share, a.drawn, a.mismatched) == (0.0, 17, 17)
    with pytest.raises(pytest.fail.Exception, match=r"0\.0000% of the 17 pixels either image draws"):
        assert_images_match("seventeen_points", mesa, ours, background=BACKGROUND)
    # the default background, the reference's corners, finds the same union
    assert agreement(mesa, ours) == a
    assert sorted(p.name for p in failures_in.iterdir()) == [
        "seventeen_points.actual.png", "seventeen_points.diff.png", "seventeen_points.expected.png"]


def test_one_point_of_seventeen_missing_fails(failures_in):
    """16 of 17 points drawn is 94% of the drawn pixels: below 99.5%."""
    mesa = _points(_cleared(), 17)
    ours = mesa.copy()
    y, x = np.argwhere((mesa[..., :3] != BACKGROUND).any(axis=2))[5]
    ours[y, x, :3] = BACKGROUND
    assert agreement(mesa, ours).share == pytest.approx(16 / 17)
    with pytest.raises(pytest.fail.Exception):
        assert_images_match("sixteen_points", mesa, ours)


def test_pixels_only_softgl_draws_count():
    """Points softgl draws where Mesa draws none are in the union too."""
    mesa, ours = _cleared(), _points(_cleared(), 17)
    assert agreement(mesa, ours).share == 0.0


def test_matching_sparse_drawing_passes():
    mesa = _points(_cleared(), 17)
    ours = mesa.copy()
    ours[..., :3][(mesa[..., :3] != BACKGROUND).any(axis=2)] -= 2       # within 2/255
    assert assert_images_match("points_within_tolerance", mesa, ours) == 1.0


def test_an_image_neither_draws_on_fails_loudly():
    blank = _cleared()
    with pytest.raises(pytest.fail.Exception, match="neither image draws anything"):
        assert_images_match("blank", blank, blank.copy(), background=BACKGROUND)
    assert agreement(blank, blank.copy()).share == 0.0
    # where drawing nothing is the point, both must be blank
    assert assert_images_match("blank", blank, blank.copy(), allow_blank=True) == 1.0


def test_every_mismatch_is_in_the_union_whatever_the_background():
    """A pixel on which the images differ differs from any background in one of them: the
    mismatches counted over the union are those over the whole image."""
    rng = np.random.default_rng(3)
    mesa = rng.integers(0, 4, (40, 50, 3)).astype(np.uint8) * 60
    ours = mesa.copy()
    flip = rng.random((40, 50)) < 0.1
    ours[flip] = rng.integers(0, 4, (int(flip.sum()), 3)).astype(np.uint8) * 60
    d = np.abs(mesa.astype(int) - ours.astype(int)).max(axis=2)
    for background in [(0, 0, 0), (60, 120, 180), (255, 255, 255), None]:
        a = agreement(mesa, ours, background=background)
        assert a.mismatched == int((d > 2).sum())
        assert a.drawn * (1 - a.share) == pytest.approx(a.mismatched)


def test_corner_background():
    image = _cleared(rgb=(10, 20, 30))
    image[0, 0, :3] = 200
    assert corner_background(image) == (10, 20, 30)
    for y, x, v in ((0, 95, 50), (71, 0, 100), (71, 95, 150)):
        image[y, x, :3] = v
    assert corner_background(image) is None                       # all four corners differ
    assert agreement(image, image).drawn == image.shape[0] * image.shape[1]


def test_clear_colour_bytes_are_llvmpipes(mesa):
    """The background taken from a program's clear colour is the byte llvmpipe clears to,
    its half-way values (2.5/255 -> 2, 4.5/255 -> 4) and clamping included."""
    values = [0.1, 0.15, 0.5, 1 / 3, 0.75, 2.5 / 255, 4.5 / 255, 0.999, -0.2, 1.3]
    for v in values:
        state = {}

        def draw(GL):
            GL.glClearColor(v, 1 - v, 0.5 * v, 1)
            GL.glClear(GL.GL_COLOR_BUFFER_BIT)
            state["clear"] = GL.glGetFloatv(GL.GL_COLOR_CLEAR_VALUE)

        image = mesa.render(draw, 4, 4)
        assert clear_colour_bytes(state["clear"]) == tuple(int(c) for c in image[0, 0, :3]), v


def test_shapes_must_match():
    with pytest.raises(ValueError, match="shapes differ"):
        agreement(_cleared(96, 72), _cleared(72, 96))
