"""Panel labels drawn into a gallery figure's image, so a projected figure names what each
panel shows ("shininess 5", "GL_LINEAR") without the page around it.

The labels go in strips outside the picture (under it for columns, left of it for rows),
never over it, in Pillow's built-in scalable font (``ImageFont.load_default(size=...)``,
Pillow >= 10.1), which needs no font file on the machine.
"""
import numpy as np

STRIP_RGBA = (28, 28, 32, 255)
TEXT_RGBA = (240, 240, 235, 255)
LABEL_SIZE = 17          # px at scale 1: about a caption's size when the page shows the figure whole
MIN_LABEL_SIZE = 9
PAD = 6                  # px kept free on each side of a label


def _font(size):
    from PIL import ImageFont
    try:
        return ImageFont.load_default(size=size)
    except TypeError as e:   # pragma: no cover - Pillow < 10.1 has no sized default font
        raise RuntimeError("gallery labels need Pillow >= 10.1 (ImageFont.load_default(size=...))") from e


def _text_width(font, text):
    left, _, right, _ = font.getbbox(text)
    return right - left


def _fitting_size(texts, room, size):
    """The largest font size <= ``size`` at which every text is at most ``room`` px wide."""
    while size > MIN_LABEL_SIZE and any(_text_width(_font(size), t) > room for t in texts):
        size -= 1
    return size


def label_panels(img, labels=(), row_labels=(), size=LABEL_SIZE):
    """The figure ``img`` with its panels named.

    Parameters
    ----------
    img : (H, W, 4) uint8
        The picture, top row first; its panels are ``len(labels)`` equal-width columns and
        ``len(row_labels)`` equal-height rows.
    labels : sequence of str
        One label per column, centred under it in a strip below the picture.
    row_labels : sequence of str
        One label per row, centred on it in a strip left of the picture.
    size : int
        Font size in px; one size for the whole figure, reduced until every label fits its
        column (and never below ``MIN_LABEL_SIZE``).

    Returns
    -------
    (H + strip, W + left strip, 4) uint8
        ``img`` itself when there are no labels.
    """
    from PIL import Image, ImageDraw
    if not labels and not row_labels:
        return img
    height, width = img.shape[:2]
    labels, row_labels = list(labels), list(row_labels)
    if labels:
        size = _fitting_size(labels, width / len(labels) - 2 * PAD, size)
    font = _font(size)
    left = max((_text_width(font, t) for t in row_labels), default=-2 * PAD) + 2 * PAD
    bottom = int(np.ceil(size * 1.6)) if labels else 0
    canvas = Image.new("RGBA", (left + width, height + bottom), STRIP_RGBA)
    canvas.paste(Image.fromarray(img, "RGBA"), (left, 0))
    draw = ImageDraw.Draw(canvas)
    column = width / max(len(labels), 1)
    for i, text in enumerate(labels):
        draw.text((left + (i + 0.5) * column, height + bottom / 2), text, font=font, fill=TEXT_RGBA, anchor="mm")
    row = height / max(len(row_labels), 1)
    for j, text in enumerate(row_labels):
        draw.text((left / 2, (j + 0.5) * row), text, font=font, fill=TEXT_RGBA, anchor="mm")
    return np.asarray(canvas)
