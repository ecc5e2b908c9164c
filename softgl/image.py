"""Image files to texture data: ``softgl.image.load(path)`` reads PNG, JPEG, TGA and BMP.

The array it returns goes straight to glTexImage2D: rows bottom first (GL's texture
origin is the lower-left corner), uint8, 3 or 4 channels::

    img = softgl.image.load("brick.tga")
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, img.shape[1], img.shape[0], 0,
                 GL_RGBA if img.shape[2] == 4 else GL_RGB, GL_UNSIGNED_BYTE, img)
"""
import os

import numpy as np

FORMATS = {"PNG", "JPEG", "TGA", "BMP"}


def load(path, alpha=None, flip=True):
    """Read an image file into a ``(height, width, channels) uint8`` array.

    Parameters
    ----------
    path : str or os.PathLike
        A PNG, JPEG, TGA or BMP file.
    alpha : bool or None
        True: always 4 channels (RGBA); False: always 3 (RGB); None (default): 4 when the
        file has transparency, else 3.
    flip : bool
        Rows bottom first, as glTexImage2D expects (default). False keeps the file's order.

    Raises
    ------
    FileNotFoundError
        No file at ``path``.
    ValueError
        The file is not a readable PNG, JPEG, TGA or BMP image; the message names it.
    """
    from PIL import Image, UnidentifiedImageError
    path = os.fspath(path)
    if not os.path.isfile(path):
        raise FileNotFoundError(f"softgl.image.load: no image file at {path!r}")
    try:
        with Image.open(path) as im:
            if im.format not in FORMATS:
                raise ValueError(f"softgl.image.load: {path!r} is a {im.format} image; "
                                 f"PNG, JPEG, TGA and BMP are read")
            has_alpha = im.mode in ("RGBA", "LA", "PA") or "transparency" in im.info
            want_alpha = has_alpha if alpha is None else bool(alpha)
            data = np.asarray(im.convert("RGBA" if want_alpha else "RGB"))
    except Image.DecompressionBombError:
        raise ValueError(f"softgl.image.load: {path!r} claims more than {Image.MAX_IMAGE_PIXELS * 2} pixels "
                         f"(a decompression bomb?)") from None
    except (UnidentifiedImageError, OSError, SyntaxError) as e:
        raise ValueError(f"softgl.image.load: {path!r} is not a readable PNG, JPEG, TGA or BMP image ({e})") from None
    if flip:
        data = data[::-1]
    return np.ascontiguousarray(data)
