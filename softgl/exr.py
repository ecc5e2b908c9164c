"""OpenEXR output: linear float images for HDR work (the path tracer's radiance).

:func:`exr_bytes` makes a single-part scanline file, uncompressed, 32-bit float channels
(OpenEXR's file layout, "Technical Introduction" and "OpenEXR File Layout"): the magic
number and version, a header of attributes, the offset table, then one block per line.
"""
import struct

import numpy as np

MAGIC, VERSION = 20000630, 2
FLOAT = 2                   # the channel pixel type


def _attribute(name, kind, data):
    return name.encode() + b"\0" + kind.encode() + b"\0" + struct.pack("<i", len(data)) + data


def exr_bytes(image):
    """An ``(H, W, 3)`` or ``(H, W, 4)`` float image (top row first, linear) as EXR bytes."""
    a = np.asarray(image, np.float32)
    if a.ndim != 3 or a.shape[2] not in (3, 4) or a.shape[0] < 1 or a.shape[1] < 1:
        raise ValueError(f"an EXR image is (H, W, 3) or (H, W, 4), got shape {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ValueError("an EXR image must hold finite values")
    h, w, c = a.shape
    planes = {"R": a[..., 0], "G": a[..., 1], "B": a[..., 2], **({"A": a[..., 3]} if c == 4 else {})}
    names = sorted(planes)          # EXR lists channels in alphabetical order: (A,) B, G, R
    channels = b"".join(n.encode() + b"\0" + struct.pack("<iB3xii", FLOAT, 0, 1, 1) for n in names) + b"\0"
    box = struct.pack("<iiii", 0, 0, w - 1, h - 1)
    header = b"".join([
        _attribute("channels", "chlist", channels),
        _attribute("compression", "compression", b"\0"),
        _attribute("dataWindow", "box2i", box),
        _attribute("displayWindow", "box2i", box),
        _attribute("lineOrder", "lineOrder", b"\0"),
        _attribute("pixelAspectRatio", "float", struct.pack("<f", 1.0)),
        _attribute("screenWindowCenter", "v2f", struct.pack("<ff", 0.0, 0.0)),
        _attribute("screenWindowWidth", "float", struct.pack("<f", 1.0)),
    ]) + b"\0"
    start = 8 + len(header) + 8 * h
    line_bytes = 4 * w * len(names)
    offsets = struct.pack(f"<{h}Q", *(start + y * (8 + line_bytes) for y in range(h)))
    lines = []
    for y in range(h):
        data = b"".join(np.ascontiguousarray(planes[n][y], "<f4").tobytes() for n in names)
        lines.append(struct.pack("<ii", y, line_bytes) + data)
    return struct.pack("<ii", MAGIC, VERSION) + header + offsets + b"".join(lines)
