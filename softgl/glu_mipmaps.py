"""GLU's mipmap builders and image scaling (GLU 1.3 sections 3.1-3.2).

``gluBuild{1,2,3}DMipmaps`` scale an image whose sides are not powers of two down to the
nearest ones, then upload it and every level below it, each the 2x2 (2x2x2) box filter of
the one above. The ``...MipmapLevels`` forms take an image whose sides are powers of two
already, say which level it is (``level``), and upload only the levels ``base`` to ``max``.
Each returns 0 or a GLU error code, as libGLU does, after the same checks in the same order.
"""
import numpy as np

from . import gl
from . import _glu_enums as GE
from .core.texture import MAX_TEXTURE_SIZE


def resize(img, width, height):
    """Resample ``(h, w, c)`` values to ``(height, width, c)`` as libGLU's scale_internal
    does: each output pixel the area-weighted mean of the input it covers (its footprint
    ``h / height`` by ``w / width`` input pixels, or one input pixel wide when enlarging,
    wrapping round at the edges)."""
    h, w = img.shape[:2]
    rows = _weights(h, height)
    cols = _weights(w, width)
    out = np.einsum("ai,ijc,bj->abc", rows, img, cols)
    return out / (rows.sum(1)[:, None, None] * cols.sum(1)[None, :, None])


def _weights(n_in, n_out):
    """``(n_out, n_in)`` overlap of each output pixel's footprint with each input pixel."""
    conv = n_in / n_out
    half = conv / 2 if n_in > n_out else 0.5
    wts = np.zeros((n_out, n_in))
    for i in range(n_out):
        centre = conv * (i + 0.5)
        lo, hi = centre - half, centre + half
        x = lo
        k = int(np.floor(x))
        while x < hi - 1e-12:
            part = min(hi, k + 1) - x
            wts[i, k % n_in] += part
            k += 1
            x = k
    return wts


def _halve(img):
    """libGLU's halveImage: the mean of each 2 x 2 block (of each pair, for an image one
    pixel high or wide); an odd last row or column is left out."""
    h, w = img.shape[:2]
    if h > 1 and w > 1:
        return img[:h // 2 * 2, :w // 2 * 2].reshape(h // 2, 2, w // 2, 2, -1).mean(axis=(1, 3))
    if w > 1:
        return img[:, :w // 2 * 2].reshape(h, w // 2, 2, -1).mean(axis=2)
    if h > 1:
        return img[:h // 2 * 2].reshape(h // 2, 2, w, -1).mean(axis=1)
    return img


def _floor_pow2(n):
    return 1 << (max(int(n), 1).bit_length() - 1)


def _nearest_power(n):
    """libGLU's nearestPower: ``n`` rounded to a power of two, up when its two leading bits
    are both set (3 -> 4, 6 -> 8, 5 -> 4); the 3D builder sizes its base level with it."""
    n, power = max(int(n), 1), 1
    while n not in (1, 3):
        n >>= 1
        power *= 2
    return power * (4 if n == 3 else 1)


def _log2(n):
    """log2 of a power of two, -1 for anything else (libGLU's computeLog)."""
    n = int(n)
    return n.bit_length() - 1 if n > 0 and n & (n - 1) == 0 else -1


def _check_args(fmt, gltype):
    from .gl import pixels
    if fmt not in pixels.FORMAT_COMPONENTS or gltype not in pixels.TYPE_DTYPES:
        return GE.GLU_INVALID_ENUM
    return 0


def _legal_levels(level, base, max_level, total):
    return 0 <= base and level <= base <= max_level <= total


def _int(v):
    try:
        return int(v)
    except (TypeError, ValueError, OverflowError):
        return None


def _unpacked(width, height, fmt, gltype, data, depth=1):
    """The client image as float ``(depth * height, width, c)`` values in [0, 1], or None
    when ``data`` is shorter than the unpack state needs."""
    from .gl.context import current
    from .gl import pixels
    try:
        values = pixels.unpack(current(), width, height * depth, fmt, gltype, data)
    except (pixels.ShortData, ValueError, TypeError):
        return None
    return pixels.to_unit_float(values, gltype).astype(np.float64)


def _upload_chain(target, internal_format, img, w, h, fmt, dims, level, base, max_level):
    """glTexImage1D/2D every level from ``level`` down to 1x1, keeping those in [base, max]."""
    from .gl.context import current
    c = current()
    store = dict(c.pixel_store), c.unpack_alignment
    c.pixel_store, c.unpack_alignment = {}, 1
    try:
        while True:
            if base <= level <= max_level:
                block = np.ascontiguousarray(img, np.float32)
                if dims == 2:
                    gl.glTexImage2D(target, level, internal_format, w, h, 0, fmt, gl.GL_FLOAT, block)
                else:
                    gl.glTexImage1D(target, level, internal_format, w, 0, fmt, gl.GL_FLOAT, block)
            if (w == 1 and h == 1) or level >= max_level:
                break
            w, h = max(w // 2, 1), max(h // 2, 1)
            img = _halve(img)
            level += 1
    finally:
        c.pixel_store, c.unpack_alignment = store
    return 0


def _build(target, internal_format, width, height, fmt, gltype, data, dims):
    err = _check_args(fmt, gltype)
    if err:
        return err
    width, height = _int(width), _int(height)
    if width is None or height is None or width < 1 or height < 1:
        return GE.GLU_INVALID_VALUE
    values = _unpacked(width, height, fmt, gltype, data)
    if values is None:
        return GE.GLU_INVALID_VALUE
    w = min(_floor_pow2(width), MAX_TEXTURE_SIZE)
    h = min(_floor_pow2(height), MAX_TEXTURE_SIZE) if dims == 2 else 1
    img = resize(values, w, h) if (w, h) != (width, height) else values
    return _upload_chain(target, internal_format, img, w, h, fmt, dims, 0, 0, 1 << 30)


def _build_levels(target, internal_format, width, height, fmt, gltype, level, base, max_level, data, dims):
    err = _check_args(fmt, gltype)
    if err:
        return err
    width, height, level, base, max_level = map(_int, (width, height, level, base, max_level))
    if None in (width, height, level, base, max_level) or width < 1 or height < 1:
        return GE.GLU_INVALID_VALUE
    # libGLU's computeLog gives -1 for a side that is not a power of two; the larger log
    # decides, so such a side only matters when it is the larger one
    total = max(_log2(width), _log2(height) if dims == 2 else -1) + level
    if not _legal_levels(level, base, max_level, total):
        return GE.GLU_INVALID_VALUE
    values = _unpacked(width, height, fmt, gltype, data)
    if values is None:
        return GE.GLU_INVALID_VALUE
    return _upload_chain(target, internal_format, values, width, height, fmt, dims, level, base, max_level)


def gluBuild2DMipmaps(target, internalFormat, width, height, format, type, data):
    """Upload ``data`` and every mip level below it, as GLU does: an image whose sides are
    not powers of two is first scaled down to the nearest ones, then each level is the
    2x2 box filter of the one above. Returns 0, or a GLU error code."""
    return _build(target, internalFormat, width, height, format, type, data, 2)


def gluBuild1DMipmaps(target, internalFormat, width, format, type, data):
    """The 1D form of :func:`gluBuild2DMipmaps`."""
    return _build(target, internalFormat, width, 1, format, type, data, 1)


def gluBuild2DMipmapLevels(target, internalFormat, width, height, format, type, level, base, max, data):
    """Upload levels ``base`` .. ``max`` of the chain whose level ``level`` is ``data``.

    ``0 <= level <= base <= max <= level + log2(max(width, height))``, else
    GLU_INVALID_VALUE (libGLU's checks; a side that is not a power of two counts as -1
    there and is halved, rounding down, like the others).
    """
    return _build_levels(target, internalFormat, width, height, format, type, level, base, max, data, 2)


def gluBuild1DMipmapLevels(target, internalFormat, width, format, type, level, base, max, data):
    """The 1D form of :func:`gluBuild2DMipmapLevels`."""
    return _build_levels(target, internalFormat, width, 1, format, type, level, base, max, data, 1)


def _resize_3d(vol, width, height, depth):
    """:func:`resize` in three dimensions: ``(d, h, w, c)`` -> ``(depth, height, width, c)``,
    each output texel the volume-weighted mean of the input it covers (libGLU's box scale)."""
    d, h, w = vol.shape[:3]
    planes = _weights(d, depth)
    rows = _weights(h, height)
    cols = _weights(w, width)
    out = np.einsum("ak,kijc,bi,gj->abgc", planes, vol, rows, cols)
    return out / (planes.sum(1)[:, None, None, None] * rows.sum(1)[None, :, None, None]
                  * cols.sum(1)[None, None, :, None])


def _halve_3d(vol):
    """libGLU's halveImage3D: the mean of each 2 x 2 x 2 block; an axis one texel long is not
    halved (the mean is over the others), an odd last plane, row or column is left out."""
    for axis in range(3):
        n = vol.shape[axis]
        if n > 1:
            even = np.take(vol, range(0, n - n % 2), axis)
            shape = vol.shape[:axis] + (n // 2, 2) + vol.shape[axis + 1:]
            vol = even.reshape(shape).mean(axis=axis + 1)
    return vol


def _build_3d(target, internal_format, width, height, depth, fmt, gltype, data, levels=None):
    """libGLU's checks for the 3D builders, then the upload of levels ``base`` .. ``max``
    (every level when ``levels`` is None, after scaling each side down to a power of two)."""
    err = _check_args(fmt, gltype)
    if err:
        return err
    dims = tuple(map(_int, (width, height, depth)))
    if None in dims or min(dims) < 1:
        return GE.GLU_INVALID_VALUE
    level, base, max_level = 0, 0, 1 << 30
    if levels is not None:
        level, base, max_level = map(_int, levels)
        if None in (level, base, max_level):
            return GE.GLU_INVALID_VALUE
        total = max(_log2(d) for d in dims) + level
        if not _legal_levels(level, base, max_level, total) or min(_log2(d) for d in dims) < 0:
            return GE.GLU_INVALID_VALUE
    values = _unpacked(dims[0], dims[1], fmt, gltype, data, dims[2])
    if values is None:
        return GE.GLU_INVALID_VALUE
    w, h, d = dims
    vol = values.reshape(d, h, w, -1)
    if levels is None:
        from .core.texture import MAX_3D_TEXTURE_SIZE
        w, h, d = (min(_nearest_power(n), MAX_3D_TEXTURE_SIZE) for n in dims)
        if (w, h, d) != dims:
            vol = _resize_3d(vol, w, h, d)
    from .gl.context import current
    c = current()
    store = dict(c.pixel_store), c.unpack_alignment
    c.pixel_store, c.unpack_alignment = {}, 1
    try:
        while True:
            if base <= level <= max_level:
                gl.glTexImage3D(target, level, internal_format, w, h, d, 0, fmt, gl.GL_FLOAT,
                                np.ascontiguousarray(vol, np.float32))
            if (w, h, d) == (1, 1, 1) or level >= max_level:
                break
            w, h, d = max(w // 2, 1), max(h // 2, 1), max(d // 2, 1)
            vol = _halve_3d(vol)
            level += 1
    finally:
        c.pixel_store, c.unpack_alignment = store
    return 0


def gluBuild3DMipmaps(target, internalFormat, width, height, depth, format, type, data):
    """The 3D form of :func:`gluBuild2DMipmaps`: each level the 2x2x2 box filter of the one above."""
    return _build_3d(target, internalFormat, width, height, depth, format, type, data)


def gluBuild3DMipmapLevels(target, internalFormat, width, height, depth, format, type, level, base, max, data):
    """The 3D form of :func:`gluBuild2DMipmapLevels`."""
    return _build_3d(target, internalFormat, width, height, depth, format, type, data, (level, base, max))


def gluScaleImage(format, width_in, height_in, type_in, data_in, width_out, height_out, type_out, data_out=None):
    """Resample an image to another size (box filter when shrinking by whole factors).

    With ``data_out`` (a writable buffer, as PyOpenGL's gluScaleImage takes) the result
    is written there and 0 returned; without it the result is returned as an array of
    ``type_out``. Bad arguments return a GLU error code.
    """
    out = _scale(format, width_in, height_in, type_in, data_in, width_out, height_out, type_out)
    if data_out is None or isinstance(out, int):
        return out
    raw = np.ascontiguousarray(out).view(np.uint8).reshape(-1)
    view = np.frombuffer(memoryview(data_out).cast("B"), np.uint8) if not isinstance(data_out, np.ndarray) \
        else data_out.reshape(-1).view(np.uint8)
    if view.size < raw.size:
        return GE.GLU_INVALID_VALUE
    view[:raw.size] = raw
    return 0


def _scale(format, width_in, height_in, type_in, data_in, width_out, height_out, type_out):
    from .gl import pixels
    if _check_args(format, type_in) or _check_args(format, type_out):
        return GE.GLU_INVALID_ENUM
    sizes = tuple(map(_int, (width_in, height_in, width_out, height_out)))
    if None in sizes or min(sizes) < 0:
        return GE.GLU_INVALID_VALUE
    w_in, h_in, w_out, h_out = sizes
    if min(sizes) == 0:
        return pixels.from_unit_float(np.zeros((h_out, w_out, pixels.FORMAT_COMPONENTS[format])), type_out)
    values = _unpacked(w_in, h_in, format, type_in, data_in)
    if values is None:
        return GE.GLU_INVALID_VALUE
    return pixels.from_unit_float(resize(values, w_out, h_out), type_out)
