"""The file policy every reader follows: which files a model may name, and how much of them
is read.

A model or scene file names other files (MTL libraries, textures, glTF buffers and images,
scene-file objects and environments). A reference resolves inside the folder of the file
that names it, or inside a folder the caller allows (``softgl.load(path, allow=[...])``):
absolute paths, ``..``, backslashes (read as ``/``), percent-encoded URIs and symbolic
links are resolved first and refused when they land outside. Only regular files are read
(no devices, FIFOs or sockets: ``/dev/zero`` is refused before it is opened); sizes are
checked against the file before anything is allocated, and image dimensions before the
image is decoded.

=====================  ================================================================
limit                  value
=====================  ================================================================
``MAX_FILE_BYTES``     1 GiB: the largest model, buffer or image file read
``MAX_IMAGE_SIDE``     the texture size limit (:data:`softgl.core.texture.MAX_TEXTURE_SIZE`)
``MAX_IMAGE_PIXELS``   64 Mpx (8192 x 8192): a decoded RGBA image of at most 256 MiB
``MAX_NODE_DEPTH``     256 levels of a glTF node hierarchy or of scene files naming scene files
=====================  ================================================================

Errors are :class:`FileRefused` (a ValueError) whose message is one line about the
reference, never the content of the file it names; readers turn it into their
:class:`~softgl.io.LoadError` with the file and place.
"""
import io
import os
import stat

MAX_FILE_BYTES = 1 << 30
MAX_IMAGE_PIXELS = 8192 * 8192
MAX_NODE_DEPTH = 256


class FileRefused(ValueError):
    """A reference or file the policy does not read; ``str(e)`` is one line."""


def allowed_folders(base_dir, allow=()):
    """The real paths of ``base_dir`` and each folder in ``allow``, as a tuple."""
    folders = [os.path.realpath(base_dir or ".")]
    for a in allow or ():
        folders.append(os.path.realpath(os.fspath(a)))
    return tuple(dict.fromkeys(folders))


def _inside(path, folder):
    return path == folder or path.startswith(folder.rstrip(os.sep) + os.sep)


def resolve_reference(base_dir, ref, allowed=(), uri=False):
    """The real path a file's reference names, inside ``base_dir`` or a folder of ``allowed``.

    Parameters
    ----------
    base_dir : str
        The folder of the file holding the reference.
    ref : str
        The reference as written: a relative or absolute path, with ``/`` or ``\\``.
    allowed : sequence of str
        More folders references may reach (``softgl.load(..., allow=...)``).
    uri : bool
        ``ref`` is a URI (glTF): percent-encoding is decoded first, and a scheme other than
        a plain path (``file:``, ``http:`` ...) is refused.

    Raises
    ------
    FileRefused
        The reference is empty, has a NUL, is a URL, or resolves outside every allowed folder.
    """
    if not isinstance(ref, str) or not ref.strip():
        raise FileRefused(f"file reference must be a non-empty string, got {type(ref).__name__}")
    if uri:
        from urllib.parse import unquote, urlsplit
        if urlsplit(ref).scheme and len(urlsplit(ref).scheme) > 1:     # "C:" is a drive, not a scheme
            raise FileRefused(f"URI scheme {urlsplit(ref).scheme!r} is not read; only relative file paths are")
        ref = unquote(ref)
    if "\0" in ref:
        raise FileRefused("file reference has a NUL character")
    ref = ref.replace("\\", "/")
    folders = allowed_folders(base_dir, allowed)
    target = os.path.realpath(os.path.join(folders[0], ref))
    if not any(_inside(target, f) for f in folders):
        raise FileRefused(f"{_show(ref)} is outside the model's folder; pass allow=[folder] to softgl.load "
                          f"(--allow to the CLI) to read it")
    return target


def _show(ref):
    """A reference for an error message: quoted, one line, at most 80 characters."""
    text = ref if len(ref) <= 80 else ref[:77] + "..."
    return repr(text)


def check_regular_file(path, max_bytes=MAX_FILE_BYTES):
    """The size of ``path`` once it is known to be a regular file of at most ``max_bytes``.

    Raises FileNotFoundError when there is no file, FileRefused for a folder, device, FIFO
    or socket, or a file too large. Nothing is opened.
    """
    st = os.stat(path)
    _check_stat(st, max_bytes)
    return st.st_size


def _check_stat(st, max_bytes):
    if stat.S_ISDIR(st.st_mode):
        raise FileRefused("is a folder, not a file")
    if not stat.S_ISREG(st.st_mode):
        raise FileRefused("is not a regular file (a device, FIFO or socket); only regular files are read")
    if st.st_size > max_bytes:
        raise FileRefused(f"is {st.st_size} bytes; files of at most {max_bytes} bytes are read")


def open_regular_file(path, max_bytes=MAX_FILE_BYTES):
    """``(file, size)``: the regular file ``path`` open for reading in binary, and its size.

    The path is checked before it is opened and the open descriptor again (``fstat``), so
    what is read is the regular file of at most ``max_bytes`` that was checked, even if the
    path is swapped for a device or a larger file in between. Readers hand this file (or
    its bytes) to their parsing library, never the path. Close it (``with``) when done.
    """
    check_regular_file(path, max_bytes)
    fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_BINARY", 0))
    try:
        st = os.fstat(fd)
        _check_stat(st, max_bytes)
        if hasattr(os, "set_blocking"):
            os.set_blocking(fd, True)
        return os.fdopen(fd, "rb"), st.st_size
    except BaseException:
        os.close(fd)
        raise


def read_regular_file(path, max_bytes=MAX_FILE_BYTES):
    """The bytes of the regular file ``path`` (:func:`open_regular_file`), read no further
    than the size it had when its descriptor was checked."""
    f, size = open_regular_file(path, max_bytes)
    with f:
        return f.read(size)


def decoded_base64_size(encoded_length):
    """The most bytes ``encoded_length`` characters of base64 decode to (3 for every 4)."""
    return (encoded_length + 3) // 4 * 3


def check_image_size(source, max_pixels=MAX_IMAGE_PIXELS, max_side=None):
    """``(width, height)`` of an image file (a path or bytes), read from its header only.

    Raises FileRefused when the image is larger than ``max_side`` on a side (default: the
    texture size limit) or than ``max_pixels`` in all, or when Pillow calls it a
    decompression bomb; ValueError when it is not an image Pillow reads.
    """
    im = _open_image(source, max_pixels, max_side)
    im.close()
    return im.size


def _open_image(source, max_pixels, max_side):
    import warnings
    from PIL import Image, UnidentifiedImageError
    from ..core.texture import MAX_TEXTURE_SIZE
    max_side = MAX_TEXTURE_SIZE if max_side is None else max_side
    stream = io.BytesIO(source) if isinstance(source, (bytes, bytearray, memoryview)) else source
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error", Image.DecompressionBombWarning)
            im = Image.open(stream)
    except (Image.DecompressionBombError, Image.DecompressionBombWarning):
        raise FileRefused(f"image is larger than {max_pixels} pixels (a decompression bomb?)") from None
    except (UnidentifiedImageError, SyntaxError, OSError) as e:
        if isinstance(e, FileNotFoundError):
            raise
        raise ValueError(f"is not a readable image ({_one_line(e)})") from None
    w, h = im.size
    if w < 1 or h < 1 or max(w, h) > max_side or w * h > max_pixels:
        im.close()
        raise FileRefused(f"image is {w}x{h}; images of at most {max_side} texels on a side and "
                          f"{max_pixels} pixels are read")
    return im


def read_image(source, formats=("PNG", "JPEG", "TGA", "BMP"), max_pixels=MAX_IMAGE_PIXELS):
    """An image (a path, checked by :func:`read_regular_file`, or bytes) as an
    ``(h, w, 3 or 4) uint8`` array, top row first, its size checked before it is decoded."""
    import numpy as np
    data = source if isinstance(source, (bytes, bytearray, memoryview)) else read_regular_file(source)
    im = _open_image(bytes(data), max_pixels, None)
    try:
        if formats and im.format not in formats:
            raise ValueError(f"is a {im.format} image; {', '.join(formats)} are read")
        alpha = im.mode in ("RGBA", "LA", "PA") or "transparency" in im.info
        return np.asarray(im.convert("RGBA" if alpha else "RGB"))
    except (OSError, SyntaxError) as e:
        raise ValueError(f"is not a readable image ({_one_line(e)})") from None
    finally:
        im.close()


def _one_line(e):
    """An exception's message on one line, without the repr Pillow gives an image read from bytes."""
    import re
    text = re.sub(r"\s*<_io\.BytesIO object at 0x[0-9a-fA-F]+>", "", str(e))
    return " ".join(text.split())[:200]
