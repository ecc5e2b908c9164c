"""Rasterization (GL 2.1 sections 3.4-3.6), one module per primitive: the three entry points.

The work lives in :mod:`softgl.core.coverage` (triangle set-up, binning, coverage),
:mod:`softgl.core.triangles` (triangle shading), :mod:`softgl.core.lines` and
:mod:`softgl.core.points` (points and point sprites); softgl imports from those.
"""
from .lines import rasterize_lines
from .points import point_sizes, rasterize_points
from .triangles import rasterize_triangles

__all__ = ["rasterize_lines", "rasterize_points", "rasterize_triangles", "point_sizes"]
