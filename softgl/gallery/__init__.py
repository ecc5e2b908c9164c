"""The course gallery: each figure is a GL program drawn by softgl, with its caption.

``softgl demo`` writes every figure as a PNG and an ``index.html`` that shows them
with their captions. A figure is a :class:`Figure` whose ``draw(gl)`` uses only the
facade, so the same code runs on PyOpenGL, or, for the model-file section, whose
``render(width, height)`` draws through the scene API.
"""
import html
from dataclasses import dataclass
from pathlib import Path
from typing import Callable



@dataclass
class Figure:
    name: str
    section: str
    caption: str
    draw: Callable = None
    width: int = 480
    height: int = 240
    render: Callable = None          # (width, height) -> (H, W, 4) uint8, instead of draw


def side_by_side(panels, width):
    """Equal-height images left to right in an (H, width, 4) uint8 figure: grey (H, W) and
    RGB panels made opaque RGBA; what they leave on the right stays transparent."""
    import numpy as np
    height = panels[0].shape[0]
    img = np.zeros((height, width, 4), np.uint8)
    x = 0
    for p in panels:
        if p.ndim == 2:
            p = np.repeat(p[..., None], 3, 2)
        if p.shape[2] == 3:
            p = np.concatenate([p, np.full(p.shape[:2] + (1,), 255, np.uint8)], 2)
        img[:, x:x + p.shape[1]] = p
        x += p.shape[1]
    return img


def figures():
    """Every figure of the gallery, in the course's order."""
    from . import lighting, models, shading, texturing
    return list(lighting.FIGURES) + list(texturing.FIGURES) + list(shading.FIGURES) + list(models.FIGURES)


def render_figure(fig):
    """Draw one figure in a fresh context; returns its (H, W, 4) uint8 image, top row first."""
    if fig.render is not None:
        return fig.render(fig.width, fig.height)
    from .. import gl
    gl.create_context(fig.width, fig.height)
    gl.glViewport(0, 0, fig.width, fig.height)
    fig.draw(gl)
    return gl.read_image()


def write_gallery(out_dir, only=None, progress=None):
    """Render the gallery into ``out_dir`` (PNG files and index.html); returns the paths written."""
    from PIL import Image
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    written = []
    sections = {}
    figs = [f for f in figures() if only is None or f.name in only]
    for i, fig in enumerate(figs):
        img = render_figure(fig)
        path = out / f"{fig.name}.png"
        Image.fromarray(img).save(path)
        written.append(path)
        sections.setdefault(fig.section, []).append(fig)
        if progress:
            progress(i + 1, len(figs), fig.name)
    parts = ["<!doctype html><meta charset='utf-8'><title>softgl course gallery</title>",
             "<style>body{font-family:sans-serif;max-width:1040px;margin:auto}figure{display:inline-block;"
             "margin:8px;vertical-align:top;width:480px}img{border:1px solid #ccc}"
             "figcaption{font-size:14px}</style>",
             "<h1>softgl course gallery</h1>",
             "<p>Every picture is an OpenGL 1.x program drawn by softgl on the CPU.</p>"]
    for section, figs_in in sections.items():
        parts.append(f"<h2>{html.escape(section)}</h2>")
        for fig in figs_in:
            parts.append(f"<figure><img src='{fig.name}.png' width='{fig.width}' height='{fig.height}' "
                         f"alt='{html.escape(fig.caption)}'><figcaption>{html.escape(fig.caption)}</figcaption></figure>")
    index = out / "index.html"
    index.write_text("\n".join(parts) + "\n")
    written.append(index)
    return written
