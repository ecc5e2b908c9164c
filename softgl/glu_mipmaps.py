"""GLU's mipmap builders and image scaling (GLU 1.3 sections 3.1-3.2).

``gluBuild{1,2,3}DMipmaps`` scale an image whose sides are not powers of two to the
nearest ones (libGLU's nearestPower: 3 -> 4, 5 -> 4, 6 -> 8), then upload it and every
level below it, each the 2x2 (2x2x2) box filter of the one above. The ``...MipmapLevels``
forms take an image whose sides are powers of two already, say which level it is
(``level``), and upload only the levels ``base`` to ``max``. Each returns 0 or a GLU error
code, as libGLU does, after the same checks in the same order.

The arithmetic is libGLU's, so the texels are its texels: 2D images are scaled from the
origin and halved in the client's type (scale_internal_<type>, halveImage_<type>: integer
``(sum + 2) / 4``); 1D images of bytes and shorts in GLushort (fill_image, scale_internal,
each level scaled from the one above); volumes halved in the client's type (halveImage3D,
truncated means) and scaled in GLushort (scaleInternal3D). Packed types, and 1D images of
other types, use the centred box filter on [0, 1] values.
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


def _origin_box_weights(n_in, n_out, clamp):
    """``(n_out, n_in)`` float32 weights of libGLU's scale_internal_<type> (the 2D builders'
    scaling): output pixel ``i`` covers input ``[i * conv, (i + 1) * conv)`` from the
    origin, ``conv = n_in / n_out``, its ends stepped in float32 as there. With ``clamp``
    (rows) an end past the last pixel is moved back to it, as libGLU does; without
    (columns) a weight past it, which libGLU reads from beyond the row, is left out."""
    conv = np.float32(n_in) / np.float32(n_out)
    conv_int = int(np.floor(conv))
    conv_frac = np.float32(conv - np.float32(conv_int))
    one = np.float32(1)
    wts = np.zeros((n_out, n_in + conv_int + 2), np.float32)
    lo_i, lo_f, hi_i, hi_f = 0, np.float32(0), conv_int, conv_frac
    for i in range(n_out):
        if clamp:
            hi_i = min(hi_i, n_in - 1)
        if hi_i > lo_i:
            wts[i, lo_i] += one - lo_f
            wts[i, lo_i + 1:hi_i] = one
            wts[i, hi_i] += hi_f
        else:
            wts[i, lo_i] += hi_f - lo_f
        lo_i, lo_f = hi_i, hi_f
        hi_i, hi_f = hi_i + conv_int, np.float32(hi_f + conv_frac)
        if hi_f > one:
            hi_f, hi_i = np.float32(hi_f - one), hi_i + 1
    return wts[:, :n_in], conv


def resize_from_origin(values, width, height, gltype):
    """``(h, w, c)`` client values (of ``gltype``'s dtype) scaled to ``(height, width, c)``
    as libGLU's gluBuild2DMipmaps scales them (scale_internal_ubyte ...): a box filter
    from the origin in float32, the sum over the box's area truncated to the type."""
    h, w = values.shape[:2]
    if (w, h) == (2 * width, 2 * height):              # halveImage_<type>: (sum + 2) / 4 in integers
        sums = values.astype(np.float64).reshape(height, 2, width, 2, -1).sum(axis=(1, 3))
        return sums / 4 if gltype == gl.GL_FLOAT else np.trunc((sums + 2) / 4)
    rows, conv_y = _origin_box_weights(h, height, True)
    cols, conv_x = _origin_box_weights(w, width, False)
    totals = np.einsum("ai,ijc,bj->abc", rows, values.astype(np.float32), cols)
    out = totals / np.float32(conv_x * conv_y)
    return out if gltype == gl.GL_FLOAT else np.trunc(out)


# fill_image's widening to GLushort, which libGLU's 1D builders work in
USHORT_SCALE = {gl.GL_UNSIGNED_BYTE: 257, gl.GL_UNSIGNED_SHORT: 1}


def _as_ushort(values, gltype):
    return values.astype(np.float64) * USHORT_SCALE[gltype]


def resize_ushort(img, width):
    """``(1, w, c)`` GLushort values scaled to ``width`` as libGLU's scale_internal does:
    the centred box filter's sum over its area, ``(total + 0.5) / area`` truncated."""
    cols = _weights(img.shape[1], width)
    totals = np.einsum("ijc,bj->ibc", img, cols)
    return np.trunc((totals + 0.5) / cols.sum(1)[None, :, None])


def _halve_typed(img, gltype):
    """libGLU's halveImage_<type> on the client's values: ``(sum + 2) / 4`` of each 2 x 2
    block in integers (halve1Dimage_<type>: ``(a + b) / 2`` of each pair, for an image one
    pixel high or wide), the plain mean for GL_FLOAT; an odd last row or column is left out."""
    h, w = img.shape[:2]
    v = img.astype(np.float64)
    if h > 1 and w > 1:
        sums = v[:h // 2 * 2, :w // 2 * 2].reshape(h // 2, 2, w // 2, 2, -1).sum(axis=(1, 3))
        return sums / 4 if gltype == gl.GL_FLOAT else np.trunc((sums + 2) / 4)
    if w > 1:
        sums = v[:, :w // 2 * 2].reshape(h, w // 2, 2, -1).sum(axis=2)
    elif h > 1:
        sums = v[:h // 2 * 2].reshape(h // 2, 2, w, -1).sum(axis=1)
    else:
        return v
    return sums / 2 if gltype == gl.GL_FLOAT else np.trunc(sums / 2)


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


def _nearest_power(n):
    """libGLU's nearestPower: ``n`` rounded to a power of two, up when its two leading bits
    are both set (3 -> 4, 6 -> 8, 5 -> 4); every builder sizes its base level with it."""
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


def _unpacked(width, height, fmt, gltype, data, depth=1, unit=True):
    """The client image as float ``(depth * height, width, c)`` values in [0, 1] (``unit``
    False: of the type's dtype, as unpacked), or None when ``data`` is shorter than the
    unpack state needs."""
    from .gl.context import current
    from .gl import pixels
    try:
        values = pixels.unpack(current(), width, height * depth, fmt, gltype, data)
    except (pixels.ShortData, ValueError, TypeError):
        return None
    return pixels.to_unit_float(values, gltype).astype(np.float64) if unit else values


def _upload_chain(target, internal_format, img, w, h, fmt, dims, level, base, max_level, gltype=None):
    """glTexImage1D/2D every level from ``level`` down to 1x1, keeping those in [base, max].
    ``img`` is [0, 1] values halved by box filter, or with ``gltype`` the client's values of
    that type, halved as libGLU halves them (:func:`_halve_typed`)."""
    from .gl import pixels
    from .gl.context import current
    c = current()
    store = dict(c.pixel_store), c.unpack_alignment
    c.pixel_store, c.unpack_alignment = {}, 1
    try:
        while True:
            if base <= level <= max_level:
                unit = img if gltype is None else pixels.to_unit_float(img, gltype)
                block = np.ascontiguousarray(unit, np.float32)
                if dims == 2:
                    gl.glTexImage2D(target, level, internal_format, w, h, 0, fmt, gl.GL_FLOAT, block)
                else:
                    gl.glTexImage1D(target, level, internal_format, w, 0, fmt, gl.GL_FLOAT, block)
            if (w == 1 and h == 1) or level >= max_level:
                break
            w, h = max(w // 2, 1), max(h // 2, 1)
            img = _halve(img) if gltype is None else _halve_typed(img, gltype)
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
    from .gl import pixels
    values = _unpacked(width, height, fmt, gltype, data, unit=False)
    if values is None:
        return GE.GLU_INVALID_VALUE
    # libGLU's closestFit: each side to its nearestPower (up or down), halved while too big
    w = min(_nearest_power(width), MAX_TEXTURE_SIZE)
    h = min(_nearest_power(height), MAX_TEXTURE_SIZE) if dims == 2 else 1
    if dims == 2 and gltype not in pixels.PACKED_TYPES:
        # 2D: scale_internal_<type> and halveImage_<type> in the client's type
        img = resize_from_origin(values, w, h, gltype) if (w, h) != (width, height) else values
        return _upload_chain(target, internal_format, img, w, h, fmt, dims, 0, 0, 1 << 30, gltype)
    if dims == 1 and gltype in USHORT_SCALE:
        # 1D: libGLU works in GLushort (fill_image), scaling with scale_internal and halving
        # each level from the one above, (a + b) / 2 in integers
        img = _as_ushort(values, gltype)
        img = resize_ushort(img, w) if w != width else img
        return _upload_chain(target, internal_format, img, w, h, fmt, dims, 0, 0, 1 << 30, gl.GL_UNSIGNED_SHORT)
    # packed types (and 1D of other types): the centred box filter on [0, 1] values
    img = pixels.to_unit_float(values, gltype).astype(np.float64)
    img = resize(img, w, h) if (w, h) != (width, height) else img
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
    from .gl import pixels
    typed = (dims == 2 and gltype not in pixels.PACKED_TYPES) or (dims == 1 and gltype in USHORT_SCALE)
    values = _unpacked(width, height, fmt, gltype, data, unit=not typed)
    if values is None:
        return GE.GLU_INVALID_VALUE
    if dims == 1 and typed:
        values, gltype = _as_ushort(values, gltype), gl.GL_UNSIGNED_SHORT
    return _upload_chain(target, internal_format, values, width, height, fmt, dims, level, base, max_level,
                         gltype if typed else None)


def gluBuild2DMipmaps(target, internalFormat, width, height, format, type, data):
    """Upload ``data`` and every mip level below it, as GLU does: an image whose sides are
    not powers of two is first scaled to the nearest ones (libGLU's nearestPower), then
    each level is the 2x2 box filter of the one above, in the client's type with libGLU's
    integer rounding. Returns 0, or a GLU error code."""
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


def _scale_ushort_3d(vol, width, height, depth):
    """libGLU's scaleInternal3D on GLushort values: the centred box's total over its volume,
    ``(total + 0.5) / volume``, truncated."""
    d, h, w = vol.shape[:3]
    planes, rows, cols = _weights(d, depth), _weights(h, height), _weights(w, width)
    totals = np.einsum("ak,kijc,bi,gj->abgc", planes, vol, rows, cols)
    volume = planes.sum(1)[:, None, None, None] * rows.sum(1)[None, :, None, None] * cols.sum(1)[None, None, :, None]
    return np.trunc((totals + 0.5) / volume)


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


def _halve_typed_3d(vol, gltype):
    """libGLU's halving of a volume in the client's type: one plane deep, halveImage_<type>
    (:func:`_halve_typed`); deeper, halveImage3D's mean of each 2 x 2 x 2 block (of 2 x 2 or 2
    for a slice one texel wide or high) truncated to the type (shoveUbyte ...)."""
    if vol.shape[0] == 1:
        return _halve_typed(vol[0], gltype)[None]
    mean = _halve_3d(vol.astype(np.float64))
    return mean if gltype == gl.GL_FLOAT else np.trunc(mean)


def _build_3d(target, internal_format, width, height, depth, fmt, gltype, data, levels=None):
    """libGLU's checks for the 3D builders, then the upload of levels ``base`` .. ``max``
    (every level when ``levels`` is None, after scaling each side to its nearestPower)."""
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
    from .gl import pixels
    typed = gltype not in pixels.PACKED_TYPES        # halved in the client's type, as libGLU halves
    values = _unpacked(dims[0], dims[1], fmt, gltype, data, dims[2], unit=not typed)
    if values is None:
        return GE.GLU_INVALID_VALUE
    w, h, d = dims
    vol = values.reshape(d, h, w, -1)
    if levels is None:
        from .core.texture import MAX_3D_TEXTURE_SIZE
        w, h, d = (min(_nearest_power(n), MAX_3D_TEXTURE_SIZE) for n in dims)
        if (w, h, d) != dims:
            if gltype == gl.GL_UNSIGNED_BYTE:
                # gluScaleImage3D: in GLushort (a byte times 257), (total + 0.5) / volume
                # truncated, back to bytes as the high byte
                vol = np.floor(_scale_ushort_3d(vol * 257.0, w, h, d) / 256)
            else:
                unit = pixels.to_unit_float(vol, gltype).astype(np.float64) if typed else vol
                vol = _resize_3d(unit, w, h, d)
                if typed:       # back to the client's type
                    vol = pixels.from_unit_float(vol, gltype).astype(np.float64)
    from .gl.context import current
    c = current()
    store = dict(c.pixel_store), c.unpack_alignment
    c.pixel_store, c.unpack_alignment = {}, 1
    try:
        while True:
            if base <= level <= max_level:
                unit = pixels.to_unit_float(vol, gltype) if typed else vol
                gl.glTexImage3D(target, level, internal_format, w, h, d, 0, fmt, gl.GL_FLOAT,
                                np.ascontiguousarray(unit, np.float32))
            if (w, h, d) == (1, 1, 1) or level >= max_level:
                break
            w, h, d = max(w // 2, 1), max(h // 2, 1), max(d // 2, 1)
            vol = _halve_typed_3d(vol, gltype) if typed else _halve_3d(vol)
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
