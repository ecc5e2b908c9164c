"""The notebook widget: frames as PNG, the page's messages orbiting the camera, parameters,
and bad messages ignored."""
import base64
import io

import numpy as np
from PIL import Image

import softgl
from softgl.gallery.models import data_path
from softgl.viewer.widget import Viewer


def pixels(widget):
    return np.asarray(Image.open(io.BytesIO(widget.frame))).astype(int)


def test_widget_frames_and_messages():
    w = Viewer(softgl.load(data_path("gear.stl")), width=96, height=72)
    first = pixels(w)
    assert first.shape == (72, 96, 4) and w.frame_ms > 0
    w._on_message(w, {"orbit": [45, 0]}, [])
    assert np.abs(pixels(w) - first).max() > 50
    turned = pixels(w)
    w._on_message(w, {"teleport": 1}, [])                 # ignored
    w._on_message(w, {"zoom": "near"}, [])
    assert np.array_equal(pixels(w), turned)
    w.set("light.diffuse", [1.0, 0.1, 0.1])
    red = pixels(w)
    assert (red[..., 0] - red[..., 2]).mean() > (turned[..., 0] - turned[..., 2]).mean() + 5


def test_widget_has_the_page_panels():
    from softgl.viewer.session import PARAMETERS
    w = Viewer(softgl.load(data_path("brick_cube.obj")), width=64, height=48)
    assert {"light.diffuse", "material.shininess", "shading", "fog.mode", "texture.wrap"} <= set(w.params)
    assert all(p["kind"] == PARAMETERS[name][0] and p["value"] is not None for name, p in w.params.items())
    # the page's panel code runs in the widget: controls, value labels, their styles
    assert "function buildPanels" in w._esm and "buildPanels(box, p, send)" in w._esm
    assert "dataset.valueOf" in w._esm and ".softgl-panels" in w._css
    before = w.params["material.shininess"]["value"]
    w._on_message(w, {"set": {"material.shininess": 77.0}}, [])          # what a slider sends
    assert w.params["material.shininess"]["value"] == 77.0 != before
    assert "light.spot_cutoff" not in w.params
    w._on_message(w, {"set": {"light.type": "spot"}}, [])
    assert w.params["light.spot_cutoff"]["kind"] == "number"


def test_widget_mimebundle_has_a_png_for_saved_notebooks():
    w = Viewer(softgl.load(data_path("gear.stl")), width=80, height=60)
    data, metadata = w._repr_mimebundle_()
    assert data["application/vnd.jupyter.widget-view+json"]["model_id"] == w.model_id
    png = base64.b64decode(data["image/png"])
    assert png == w.frame and Image.open(io.BytesIO(png)).size == (80, 60)
    assert metadata["image/png"] == {"width": 80, "height": 60}
    # what IPython's display machinery stores in the notebook
    from IPython.core.formatters import DisplayFormatter
    formatted, _ = DisplayFormatter().format(w)
    assert {"image/png", "application/vnd.jupyter.widget-view+json", "text/plain"} <= set(formatted)
