"""The gallery page as a browser lays it out: in headless Chromium (Debian's, driven by
Playwright) at 800, 1280 and 1920 px, no figure overlaps another and every image is shown
whole, at its own aspect ratio. ./run-tests installs Chromium and Playwright; a missing one
is a failure, never a skip.

The page is the one ``softgl demo`` wrote for the session (the ``gallery`` fixture of
tests/conftest.py), as a user opens it.
"""

import pytest

from softgl.gallery import figures

WIDTHS = (800, 1280, 1920)

# Per figure: its box, and its image's box, natural size and the boxes of the ancestors
# that clip what overflows them.
LAYOUT = """() => Array.from(document.querySelectorAll('figure')).map(f => {
  const img = f.querySelector('img');
  const box = e => { const r = e.getBoundingClientRect();
                     return [r.left + scrollX, r.top + scrollY, r.right + scrollX, r.bottom + scrollY]; };
  const clips = [];
  for (let e = img.parentElement; e; e = e.parentElement) {
    const s = getComputedStyle(e);
    if (s.overflowX !== 'visible' || s.overflowY !== 'visible') clips.push([e.tagName, box(e)]);
  }
  return {id: f.id, figure: box(f), img: box(img), natural: [img.naturalWidth, img.naturalHeight],
          complete: img.complete, clips: clips};
})"""


@pytest.fixture(scope="module")
def index(gallery):
    return gallery.path / "index.html"


def _intersect(a, b):
    return a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]


@pytest.mark.parametrize("width", WIDTHS)
def test_figures_never_overlap_and_show_whole(index, browser, width):
    page = browser.new_page(viewport={"width": width, "height": 900})
    try:
        page.goto(index.as_uri())
        page.wait_for_function("Array.from(document.images).every(i => i.complete)", timeout=30000)
        layout = page.evaluate(LAYOUT)
        client_width = page.evaluate("document.documentElement.clientWidth")
        scroll_width = page.evaluate("document.documentElement.scrollWidth")
    finally:
        page.close()
    assert sorted(f["id"] for f in layout) == sorted(f.name for f in figures())
    assert scroll_width <= client_width, f"the page scrolls sideways at {width} px"
    for i, a in enumerate(layout):
        for b in layout[i + 1:]:
            assert not _intersect(a["figure"], b["figure"]), f"{a['id']} and {b['id']} overlap at {width} px"
    for f in layout:
        x0, y0, x1, y1 = f["img"]
        nw, nh = f["natural"]
        assert f["complete"] and nw > 0 and nh > 0, f"{f['id']}.png did not load"
        assert 0 <= x0 and x1 <= client_width, f"{f['id']} spills out of the {width} px window: {f['img']}"
        # the shown aspect is the image's (to within the half pixel each edge is rounded by)
        assert abs((y1 - y0) - (x1 - x0) * nh / nw) <= 1.0, f"{f['id']} is shown at the wrong aspect ratio"
        fx0, fy0, fx1, fy1 = f["figure"]
        assert fx0 <= x0 and x1 <= fx1 and fy0 <= y0 and y1 <= fy1, f"{f['id']}'s image leaves its figure"
        for tag, (cx0, cy0, cx1, cy1) in f["clips"]:
            assert cx0 <= x0 and x1 <= cx1 and cy0 <= y0 and y1 <= cy1, f"{f['id']} is clipped by a <{tag}>"


def test_wide_window_shows_figures_at_full_size(index, browser):
    """At 1920 px no figure needs shrinking: each image is shown at the size the page gives it
    (its picture's size at scale 1, labels included)."""
    page = browser.new_page(viewport={"width": 1920, "height": 900})
    try:
        page.goto(index.as_uri())
        page.wait_for_function("Array.from(document.images).every(i => i.complete)", timeout=30000)
        shown = page.evaluate("() => Array.from(document.images).map(i => [i.getAttribute('width'), i.width])")
    finally:
        page.close()
    assert all(abs(int(declared) - w) <= 1 for declared, w in shown)
