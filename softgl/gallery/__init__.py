"""The course gallery: each figure is a GL program drawn by softgl, with its caption.

``softgl demo`` writes every figure as a PNG and an ``index.html`` that shows them
with their captions. A figure is a :class:`Figure` whose ``draw(gl)`` uses only the
facade, so the same code runs on PyOpenGL, or, for the model-file section, whose
``render(width, height)`` draws through the scene API. Each figure's panels are named
in its image (:mod:`.label`), and the page scales every figure down to the window's
width, so no figure covers another however narrow the window.
"""
import html
from dataclasses import dataclass
from pathlib import Path
from typing import Callable



@dataclass
class Figure:
    """One gallery figure: a picture of ``width`` x ``height`` px made by ``draw(gl)`` (a GL
    program on a fresh context) or ``render(width, height) -> (H, W, 4) uint8`` (the scene
    API), and named in its image by ``labels`` (one per equal-width panel, left to right)
    and ``row_labels`` (one per equal-height row, top to bottom). A ``render`` may return
    ``(image, labels)`` to name its panels with what only the rendering knows (its times)."""
    name: str
    section: str
    caption: str
    draw: Callable = None
    width: int = 480
    height: int = 240
    render: Callable = None
    labels: tuple = ()
    row_labels: tuple = ()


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
    from . import buffers, lighting, models, precomputed, programmable, shading, texturing
    return (list(lighting.FIGURES) + list(texturing.FIGURES) + list(buffers.FIGURES) + list(shading.FIGURES)
            + list(programmable.FIGURES) + list(models.FIGURES) + list(precomputed.FIGURES))


def render_picture(fig, scale=1.0):
    """Draw one figure's picture in a fresh context, ``scale`` times its size; returns an
    (H, W, 4) uint8 image, top row first, without labels."""
    width, height = max(1, round(fig.width * scale)), max(1, round(fig.height * scale))
    if fig.render is not None:
        return fig.render(width, height)
    from .. import gl
    gl.create_context(width, height)
    gl.glViewport(0, 0, width, height)
    fig.draw(gl)
    return gl.read_image()


def render_figure(fig, scale=1.0):
    """One figure's image as the gallery shows it: its picture (:func:`render_picture`) with
    its panel labels in strips under and left of it (:func:`.label.label_panels`)."""
    from .label import LABEL_SIZE, label_panels
    picture, labels = render_picture(fig, scale), fig.labels
    if isinstance(picture, tuple):
        picture, labels = picture
    return label_panels(picture, labels, fig.row_labels, size=max(1, round(LABEL_SIZE * scale)))


PAGE_STYLE = """
body{font-family:sans-serif;max-width:1560px;margin:0 auto;padding:0 16px;color:#111;line-height:1.35}
.figures{display:flex;flex-wrap:wrap;gap:28px 24px;align-items:flex-start}
figure{margin:0;min-width:0;max-width:100%}
figure img{display:block;width:100%;height:auto}
figcaption{font-size:16px;margin-top:6px;overflow-wrap:anywhere}
figcaption a{color:inherit;font-weight:bold;text-decoration:none}
"""


def page(entries):
    """The gallery's index.html: ``entries`` are (section, name, caption, (width, height)) in
    order, the size being the one to show the image at; sections must be contiguous. The
    page lists the sections and numbers the figures (each links to itself, ``#name``). A
    figure is as wide as its image but never wider than the page (``max-width: 100%``), and
    the image keeps its aspect (``height: auto``), so figures wrap to the next line, then
    shrink, rather than overlap."""
    parts = ["<!doctype html>", "<html lang='en'><meta charset='utf-8'>",
             "<meta name='viewport' content='width=device-width, initial-scale=1'>",
             "<title>softgl course gallery</title>", f"<style>{PAGE_STYLE}</style>",
             "<h1>softgl course gallery</h1>",
             "<p>Every picture is an OpenGL 1.x program (or a scene file) drawn by softgl on the CPU; "
             "the strip under a picture names its panels.</p>"]
    sections = list(dict.fromkeys(e[0] for e in entries))
    anchor = {sec: f"section-{k + 1}" for k, sec in enumerate(sections)}
    parts.append("<nav><ol>" + "".join(f"<li><a href='#{anchor[sec]}'>{html.escape(sec)}</a></li>"
                                       for sec in sections) + "</ol></nav>")
    section = None
    for number, (sec, name, caption, (width, height)) in enumerate(entries, 1):
        if sec != section:
            if section is not None:
                parts.append("</div>")
            parts += [f"<h2 id='{anchor[sec]}'>{html.escape(sec)}</h2>", "<div class='figures'>"]
            section = sec
        text = html.escape(caption)
        parts.append(f"<figure id='{name}' style='width:{width}px'><img src='{name}.png' width='{width}' "
                     f"height='{height}' alt='{text}'><figcaption><a href='#{name}'>Figure {number}.</a> "
                     f"{text}</figcaption></figure>")
    if section is not None:
        parts.append("</div>")
    return "\n".join(parts) + "\n"


def check_writable(out_dir, only=None, overwrite=False):
    """Raise :class:`FileExistsError` if ``out_dir`` holds a file :func:`write_gallery` would
    write (index.html, or the PNG of a figure in ``only``), unless ``overwrite``."""
    from ..files import refuse_existing
    out = Path(out_dir)
    names = [f.name for f in figures() if only is None or f.name in only]
    refuse_existing([out / "index.html"] + [out / f"{n}.png" for n in names], overwrite,
                    "the folder holds a gallery: add --force to replace it (with --only: only those figures "
                    "and index.html), or choose another --out")


def write_gallery(out_dir, only=None, progress=None, scale=1.0, overwrite=True):
    """Render the gallery into ``out_dir`` (PNG files and index.html); returns the paths written.

    ``only`` names the figures to render (default: all; the page still lists the other figures
    whose PNGs an earlier run left in ``out_dir``); ``scale`` renders each picture that
    many times its size (labels included), the page still showing it at its full size
    (a quick preview, or the page test's small gallery). ``overwrite`` (default True, the
    library's convention): replace the files already there; False raises
    :class:`FileExistsError` before rendering anything if index.html or a PNG to be
    rendered exists (``softgl demo`` without ``--force``). The pictures and the page are
    one :class:`~softgl.files.Batch`: renamed into place only once all are rendered, so an
    error or interrupt leaves the folder as it was."""
    from PIL import Image
    from ..files import Batch
    out = Path(out_dir)
    figs = [f for f in figures() if only is None or f.name in only]
    index = out / "index.html"
    check_writable(out, only, overwrite)
    out.mkdir(parents=True, exist_ok=True)
    entries = []
    with Batch() as batch:
        for i, fig in enumerate(figs):
            img = render_figure(fig, scale)
            batch.write(out / f"{fig.name}.png", lambda tmp: Image.fromarray(img).save(tmp))
            shown = (round(img.shape[1] / scale), round(img.shape[0] / scale))
            entries.append((fig.section, fig.name, fig.caption, shown))
            if progress:
                progress(i + 1, len(figs), fig.name)
        # the page keeps the figures an earlier run left in the folder (``only`` re-renders some)
        rendered, course = {f.name for f in figs}, [f.name for f in figures()]
        for fig in figures():
            earlier = out / f"{fig.name}.png"
            if fig.name not in rendered and earlier.is_file():
                with Image.open(earlier) as im:
                    entries.append((fig.section, fig.name, fig.caption,
                                    (round(im.width / scale), round(im.height / scale))))
        entries.sort(key=lambda e: course.index(e[1]))
        order = list(dict.fromkeys(e[0] for e in entries))      # sections in the course's order, each once
        entries.sort(key=lambda e: order.index(e[0]))
        text = page(entries)
        batch.write(index, lambda tmp: tmp.write_text(text))
        return batch.commit()
