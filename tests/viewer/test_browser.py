"""End to end in headless Chromium (Debian's, driven by Playwright): the page loads and
shows frames, dragging orbits the camera, a slider changes the picture, keys reach a GLUT
program. ./run-tests installs Chromium and Playwright; a missing one is a failure."""
import io
import time

import numpy as np
import pytest
from PIL import Image

import softgl
from softgl.gallery.models import data_path
from softgl.viewer.server import GlutApp, SceneApp, start
from softgl.viewer.session import Session



def shown(page):
    """The image the page shows now, as an array."""
    return np.asarray(Image.open(io.BytesIO(page.locator("#frame").screenshot()))).astype(int)[..., :3]


def frames(page):
    return int(page.locator("#status").get_attribute("data-frames") or 0)


def wait_for_new_frames(page, since, timeout=60, settle=True):
    """Until the page has shown a frame after count ``since``, and then (``settle``) until
    no more come (a scene page asks for frames only after input; a GLUT page always does)."""
    deadline = time.time() + timeout
    while frames(page) <= since:
        if time.time() > deadline:
            raise AssertionError("the page got no new frame")
        page.wait_for_timeout(50)
    last = -1
    while settle and frames(page) != last and time.time() < deadline:   # trailing frames of the same action
        last = frames(page)
        page.wait_for_timeout(300)


@pytest.fixture
def scene_page(browser):
    session = Session(softgl.load(data_path("torus_knot.ply")), source=data_path("torus_knot.ply"),
                      width=320, height=240)
    srv = start(SceneApp(session))
    page = browser.new_page(viewport={"width": 900, "height": 600})
    page.goto(f"http://127.0.0.1:{srv.server_address[1]}/")
    wait_for_new_frames(page, 0)
    yield page, session
    page.close()
    srv.shutdown()
    srv.server_close()


def test_drag_orbits_the_camera(scene_page):
    page, session = scene_page
    before, yaw, n = shown(page), session.yaw, frames(page)
    box = page.locator("#frame").bounding_box()
    page.mouse.move(box["x"] + 100, box["y"] + 100)
    page.mouse.down()
    page.mouse.move(box["x"] + 180, box["y"] + 110, steps=5)
    page.mouse.up()
    wait_for_new_frames(page, n)
    assert session.yaw != yaw
    assert np.abs(shown(page) - before).max() > 50


def test_slider_changes_the_picture(scene_page):
    page, session = scene_page
    before, n = shown(page), frames(page)
    page.select_option("select[data-param='shading']", "flat")
    page.locator("input[data-param='material.shininess']").fill("100")
    page.locator("input[data-param='material.shininess']").dispatch_event("input")
    wait_for_new_frames(page, n)
    assert session.values()["shading"] == "flat"
    assert np.abs(shown(page) - before).max() > 20


def test_keys_reach_a_glut_program(browser):
    from .glut_program import key_window
    srv = start(GlutApp(key_window()))
    page = browser.new_page()
    try:
        page.goto(f"http://127.0.0.1:{srv.server_address[1]}/")
        wait_for_new_frames(page, 1, settle=False)
        assert shown(page)[5, 5, 0] < 10
        page.keyboard.press("r")
        deadline = time.time() + 30
        while shown(page)[5, 5, 0] < 245 and time.time() < deadline:
            page.wait_for_timeout(100)
        assert shown(page)[5, 5, 0] > 245
    finally:
        page.close()
        srv.shutdown()
        srv.server_close()


def test_each_slider_shows_its_value_live(scene_page):
    page, session = scene_page
    shininess = page.locator("input[data-param='material.shininess']")
    label = page.locator("output[data-value-of='material.shininess']")
    assert float(label.inner_text()) == pytest.approx(session.values()["material.shininess"], abs=0.1)
    n = frames(page)
    shininess.fill("100")
    shininess.dispatch_event("input")
    # at once, before the frame comes back: the slider's value (100 on its 0.64 steps)
    assert float(label.inner_text()) == pytest.approx(float(shininess.input_value()), abs=0.05)
    assert float(label.inner_text()) == pytest.approx(100, abs=0.7)
    wait_for_new_frames(page, n)
    assert session.values()["material.shininess"] == pytest.approx(100, abs=0.7)
    # a vec3 shows its three values; every range slider on the page has a label
    position = page.locator("span[data-param='light.direction'] input").nth(1)
    position.fill("0.5")
    position.dispatch_event("input")
    shown = [float(v) for v in page.locator("output[data-value-of='light.direction']").inner_text().split(",")]
    assert len(shown) == 3 and shown[1] == 0.5
    for name in page.eval_on_selector_all("[data-param]", "els => els.filter(e => e.type === 'range' || "
                                          "e.tagName === 'SPAN').map(e => e.dataset.param)"):
        assert page.locator(f"output[data-value-of='{name}']").count() == 1, name


def test_choosing_a_spot_light_adds_its_sliders(scene_page):
    page, session = scene_page
    assert page.locator("input[data-param='light.spot_cutoff']").count() == 0
    page.select_option("select[data-param='light.type']", "spot")
    page.wait_for_selector("input[data-param='light.spot_cutoff']", timeout=30000)
    assert session.values()["light.type"] == "spot"
    assert page.locator("output[data-value-of='light.spot_cutoff']").inner_text() != ""


MOUNT_WIDGET = """async ([esm, css, params, frame]) => {
  // anywidget's contract: render({model, el}) with model.get / model.on / model.send
  const style = document.createElement("style"); style.textContent = css; document.head.appendChild(style);
  const mod = await import(URL.createObjectURL(new Blob([esm], {type: "text/javascript"})));
  const state = {params, frame: Uint8Array.from(atob(frame), c => c.charCodeAt(0))}, handlers = {};
  window.sent = [];
  window.model = {get: k => state[k], on: (event, f) => { handlers[event] = f; }, send: m => window.sent.push(m),
                  change: (k, v) => { state[k] = v; handlers["change:" + k](); }};
  mod.default.render({model: window.model, el: document.getElementById("cell")});
}"""


def test_the_widget_shows_the_page_panels_in_a_browser(browser, tmp_path):
    import base64
    from softgl.viewer.widget import Viewer
    w = Viewer(softgl.load(data_path("brick_cube.obj")), width=240, height=180)
    page = browser.new_page(viewport={"width": 700, "height": 560})
    try:
        page.set_content('<div id="cell"></div>')
        page.evaluate(MOUNT_WIDGET, [w._esm, w._css, w.params, base64.b64encode(w.frame).decode()])
        for legend in ("light", "material", "shading", "fog", "texture"):
            assert page.locator(f"legend:text-is('{legend}')").count() == 1, legend
        shininess = page.locator("input[data-param='material.shininess']")
        shininess.fill("64")
        shininess.dispatch_event("input")
        assert float(page.locator("output[data-value-of='material.shininess']").inner_text()) == \
            pytest.approx(64, abs=0.7)
        sent = page.evaluate("window.sent")
        assert sent[-1]["set"]["material.shininess"] == pytest.approx(64, abs=0.7)
        page.select_option("select[data-param='light.type']", "spot")
        w._on_message(w, page.evaluate("window.sent")[-1], [])               # the kernel's side
        page.evaluate("p => window.model.change('params', p)", w.params)
        assert page.locator("input[data-param='light.spot_cutoff']").count() == 1
        assert page.locator("img").evaluate("i => i.naturalWidth") == 240    # the frame shows
        page.screenshot(path=str(tmp_path / "widget.png"))
    finally:
        page.close()


def test_a_glut_menu_opens_on_its_button_and_picks(browser):
    from .test_glut_menu import menu_window
    srv = start(GlutApp(menu_window()))
    page = browser.new_page()
    try:
        page.goto(f"http://127.0.0.1:{srv.server_address[1]}/")
        wait_for_new_frames(page, 1, settle=False)
        assert shown(page)[5, 5, 1] < 10
        page.locator("#frame").click(button="right", position={"x": 10, "y": 10})
        page.locator("#glut-menu").get_by_text("Colour").click()
        page.locator("#glut-menu").get_by_text("Green").click()
        deadline = time.time() + 30
        while shown(page)[5, 5, 1] < 245 and time.time() < deadline:
            page.wait_for_timeout(100)
        assert shown(page)[5, 5, 1] > 245 and not page.locator("#glut-menu").is_visible()
    finally:
        page.close()
        srv.shutdown()
        srv.server_close()


RED = "void main() { gl_FragColor = vec4(0.9, 0.1, 0.1, 1.0); }\n"
GREEN = "void main() { gl_FragColor = vec4(0.1, 0.9, 0.1, 1.0); }\n"


def test_a_watched_shader_file_reloads_with_its_log_in_the_page(browser, tmp_path):
    """softgl view --shader: editing the file recompiles it; the picture follows a shader that
    compiles, the page shows the compiler's log of one that does not (the last good one stays)."""
    import os
    from softgl.viewer.shader_watch import ShaderWatch
    path = tmp_path / "toon.frag"
    path.write_text(RED)
    session = Session(softgl.load(data_path("torus_knot.ply")), source=data_path("torus_knot.ply"),
                      width=160, height=120)
    session.shader = ShaderWatch(path)
    srv = start(SceneApp(session))
    page = browser.new_page(viewport={"width": 900, "height": 600})
    try:
        page.goto(f"http://127.0.0.1:{srv.server_address[1]}/")
        wait_for_new_frames(page, 0)
        page.wait_for_function("document.getElementById('shader-log').textContent.includes('compiled')")
        red = shown(page)
        assert (np.abs(red - [230, 26, 26]).max(axis=-1) <= 2).sum() > 500
        n = frames(page)
        path.write_text(GREEN)
        os.utime(path, ns=(time.time_ns() + 10**9, time.time_ns() + 10**9))    # a new mtime, whatever the clock
        wait_for_new_frames(page, n, timeout=30)
        assert (np.abs(shown(page) - [26, 230, 26]).max(axis=-1) <= 2).sum() > 500
        path.write_text("void main() { gl_FragColor = vec4(colr); }\n")
        os.utime(path, ns=(time.time_ns() + 2 * 10**9, time.time_ns() + 2 * 10**9))
        page.wait_for_function("document.getElementById('shader-log').textContent.includes('undeclared')",
                               timeout=30000)
        log = page.locator("#shader-log")
        assert "0:1(35): error: `colr' undeclared" in log.text_content()
        assert log.get_attribute("class") == "failed"
        assert (np.abs(shown(page) - [26, 230, 26]).max(axis=-1) <= 2).sum() > 500     # the last good shader
    finally:
        page.close()
        srv.shutdown()
        srv.server_close()
