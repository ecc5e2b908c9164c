"""The G-buffer: what the rasterizer records at each pixel for a later stage to shade.

A draw with ``RasterState.gbuffer`` set writes, at every pixel its filled triangles win,
the perspective-correct varyings it is asked for and two integers: the draw's object id
and the index of the triangle among the draw's assembled primitives (before clipping).
With ``GB_ONLY`` and a draw whose pixels the depth test alone decides, no colour is
computed: :mod:`softgl.core.deferred` shades each pixel once, after every draw.

A layout names the varyings, one :class:`Channel` each: where it comes from (``SRC_*``)
and how many components. The pipeline turns it into varying columns once the vertex
stage has laid the varyings out (:func:`varying_columns`).
"""
from collections import namedtuple

import numpy as np

from .varyings import PHONG_NORMAL, PHONG_POSITION, V_FRONT

# Varying sources: the eye-space position and normal (the vertex stage's Phong block), the
# primary colour, texture unit 0's coordinates and the draw's extra vertex attributes.
SRC_POSITION, SRC_NORMAL, SRC_COLOR, SRC_TEXCOORD, SRC_ATTRIBUTE = range(5)

Channel = namedtuple("Channel", "source size")

# id planes
ID_OBJECT, ID_PRIMITIVE = 0, 1
NO_OBJECT = 0


class GBuffer:
    """``attrs (H, W, C) float32`` and ``ids (H, W, 2) int32`` (object id, primitive index),
    rows bottom first, as the framebuffer's; object id 0 where nothing was drawn."""

    def __init__(self, width, height, layout):
        self.layout = tuple(layout)
        self.channels = sum(ch.size for ch in self.layout)
        self.attrs = np.zeros((height, width, max(self.channels, 1)), np.float32)
        self.ids = np.zeros((height, width, 2), np.int32)

    @property
    def width(self):
        return self.ids.shape[1]

    @property
    def height(self):
        return self.ids.shape[0]

    def needs_eye_space(self):
        return any(ch.source in (SRC_POSITION, SRC_NORMAL) for ch in self.layout)


def varying_columns(layout, phong_col, tex_column, attribute_col, n_attributes):
    """``(C,) int64``: the varying column of each G-buffer channel, -1 where the draw has no
    such varying (the channel is written 0)."""
    cols = []
    for ch in layout:
        if ch.source == SRC_POSITION:
            base = phong_col + PHONG_POSITION if phong_col else -1
        elif ch.source == SRC_NORMAL:
            base = phong_col + PHONG_NORMAL if phong_col else -1
        elif ch.source == SRC_COLOR:
            base = V_FRONT
        elif ch.source == SRC_TEXCOORD:
            base = tex_column
        else:
            base = attribute_col if n_attributes else -1
        cols.extend(base + k if base >= 0 and (ch.source != SRC_ATTRIBUTE or k < n_attributes) else -1
                    for k in range(ch.size))
    return np.array(cols, np.int64)


# what a draw without a G-buffer passes the kernels: one version of them for both
NO_ATTRS = np.zeros((1, 1, 1), np.float32)
NO_IDS = np.zeros((1, 1, 2), np.int32)
NO_COLUMNS = np.zeros(0, np.int64)
NO_ORIGIN = np.zeros(0, np.int32)

Target = namedtuple("Target", "attrs ids columns origin")
NO_TARGET = Target(NO_ATTRS, NO_IDS, NO_COLUMNS, NO_ORIGIN)
