"""The notebook widget: frames as PNG, the page's messages orbiting the camera, parameters,
and bad messages ignored."""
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
