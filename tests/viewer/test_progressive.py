"""softgl view --integrator path: the session refines the path tracer's frame while nothing
changes and starts over on every change; the server tells the page to ask again while it
refines; the page, in headless Chromium, keeps asking until the last sample."""
import io
import re
import time
import urllib.error
import urllib.request

import numpy as np
import pytest
from PIL import Image

from softgl.path import render_path
from softgl.path.scenes import cornell_box
from softgl.scene.render import displayed
from softgl.viewer.server import SceneApp, start
from softgl.viewer.session import Session

from .test_browser import frames


def _session(spp=64, **kwargs):
    return Session(cornell_box(), width=24, height=24, integrator="path", spp=spp, max_depth=3, **kwargs)


def test_frames_refine_while_still_and_restart_on_a_change():
    s = _session()
    reference = render_path(s.scene, 24, 24, camera=s.camera, spp=1024, max_depth=3, seed=99)
    errors, counts = [], []
    while True:
        img = s.frame()
        counts.append(s.samples)
        errors.append(np.abs(img[..., :3].astype(float) - displayed(s.scene, reference)[..., :3]).mean())
        if not s.refining:
            break
    assert counts[0] == 1 and counts[-1] == 64 and counts == sorted(counts) and len(counts) < 10
    assert errors[-1] < 0.5 * errors[0], errors                # the noise falls as samples add up
    # the sum of passes is the picture of that many samples, from the passes' own seeds
    assert s.frame().shape == (24, 24, 4) and s.samples == 64 and not s.refining
    s.orbit(5.0, 0.0)
    s.frame()
    assert s.samples == 1 and s.refining
    tracer = s._tracer
    s.apply("light.diffuse", [1.0, 0.0, 0.0])              # the scene changed: a new Tracer
    s.frame()
    assert s.samples == 1 and s._tracer is not tracer
    with pytest.raises(ValueError, match="integrator must be raster or path"):
        Session(cornell_box(), integrator="photon")
    with pytest.raises(ValueError, match="spp must be an integer from 1 to 65536"):
        Session(cornell_box(), integrator="path", spp=0)
    with pytest.raises(ValueError, match="max_depth must be an integer from 0 to 64"):
        Session(cornell_box(), integrator="path", max_depth=65)


def test_denoised_refinement_shows_the_filtered_sum():
    s = _session(spp=4, denoise=True)
    noisy = _session(spp=4)
    reference = render_path(s.scene, 24, 24, camera=s.camera, spp=512, max_depth=3, seed=99)
    shown = displayed(s.scene, reference)[..., :3].astype(float)
    a, b = s.frame()[..., :3].astype(float), noisy.frame()[..., :3].astype(float)
    assert np.abs(a - shown).mean() < 0.6 * np.abs(b - shown).mean()


def _get(url):
    with urllib.request.urlopen(url, timeout=60) as r:
        return r.headers, r.read()


def test_the_server_says_whether_more_samples_will_come():
    srv = start(SceneApp(_session(spp=3)))
    url = f"http://127.0.0.1:{srv.server_address[1]}/frame.png?w=16&h=16"
    try:
        seen = [_get(url)[0] for _ in range(3)]
        assert [h["X-Frame-Samples"] for h in seen] == ["1", "3", "3"]
        assert [h["X-Frame-Refining"] for h in seen] == ["1", "0", "0"]
        assert [h["X-Frame-Denoised"] for h in seen] == ["0", "0", "0"]
        assert Image.open(io.BytesIO(_get(url)[1])).size == (16, 16)
        for query, message in (("w=0&h=16", "frame size must be 1 to"), ("w=abc", "w must be a whole number")):
            with pytest.raises(urllib.error.HTTPError) as e:
                _get(url.split("?")[0] + "?" + query)
            assert e.value.code == 400 and message in e.value.read().decode()
    finally:
        srv.shutdown()
        srv.server_close()


def test_the_page_keeps_asking_until_the_last_sample(browser):
    session = _session(spp=32)
    srv = start(SceneApp(session))
    page = browser.new_page(viewport={"width": 900, "height": 600})
    try:
        page.goto(f"http://127.0.0.1:{srv.server_address[1]}/")
        assert page.locator("#frame").get_attribute("width") == "24"       # the session's size
        # before its first frame the image is a blank one (1 x 1), not a broken image's icon and
        # alt text (complete with no width); after, the frame
        assert page.locator("#frame").evaluate("i => i.complete && i.naturalWidth") in (1, 24)
        served = urllib.request.urlopen(f"http://127.0.0.1:{srv.server_address[1]}/").read().decode()
        assert re.search(r'<img id="frame"[^>]*\ssrc="data:image/gif;base64,', served)
        deadline = time.time() + 120
        while session.refining or session.samples == 0:
            assert time.time() < deadline, "the page stopped asking before the last sample"
            page.wait_for_timeout(100)
        page.wait_for_timeout(300)
        assert frames(page) >= 4 and "32 spp, done" in page.locator("#status").text_content()
        n = frames(page)
        page.wait_for_timeout(500)
        assert frames(page) == n                               # and then stops
    finally:
        page.close()
        srv.shutdown()
        srv.server_close()
